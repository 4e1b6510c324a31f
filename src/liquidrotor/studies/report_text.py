"""The Markdown report of :func:`liquidrotor.reproduce` (text kept apart from the computation)."""

from __future__ import annotations

FIGURES = (
    ("fig2_envelopes.png", "Fig. 2: run-up envelopes of disk (left) and journal (right)"),
    ("fig3_orbits.png", "Fig. 3: disk orbits in the run-up at omega_bar 3.87 and 6.41"),
    ("fig4_left_branches.png", "Fig. 4 left: periodic solutions against omega_bar"),
    ("fig4_right_curves.png", "Fig. 4 right: first bifurcation in (omega_bar, sigma)"),
)

#: Why some of the paper's numbers cannot all be met by one parameter set of this model.
CONFLICTS = """\
* **Run-up whirl at 2.6 against the first NS point at 5.38 (empty rotor).** For a small
  imbalance the first torus bifurcation of the forced periodic solution tends to the Hopf
  point of the balanced rotor (tested in `tests/test_continuation.py`), and that Hopf point
  is where a slow run-up starts to whirl. The two numbers can only be pulled apart by a
  large imbalance, which stabilises the synchronous orbit; the preset uses that
  (rho = e_D / C = 0.175), so the balanced rotor's onset stays at 2.66 while the forced
  orbit's first bifurcation moves to about 5.5.
* **NS against PD.** Near the onset the short bearing whirls at almost exactly half the
  speed (whirl ratio 0.498-0.5 in this model for light loads), so the torus bifurcation
  of the forced orbit sits at the 1:2 resonance and the continuation meets period
  doublings (pairs of PD points) before, or instead of, the NS point. The paper reports NS
  points only; its MATCONT run may not have flagged the PD points, or its parameters put
  the whirl away from 1/2 (heavier load: then the balanced onset moves far above 2.6).
* **Filled against equivalent-mass rotor.** The paper has the filled rotor's first NS
  (5.23) above the equivalent-mass one (3.97). The ring spring k_R that the eigenfrequency
  17.58 fixes is so stiff that the ring follows the disk: the filled rotor acts as the
  equivalent-mass rotor with the imbalance on the disk only (ERRATA 9, "liquid_on_axis"),
  and the smaller imbalance lets its forced orbit lose stability earlier; ring friction
  (xi, zeta over 2.5 decades) changes that by less than 0.001. The calibration fits the
  empty and equivalent-mass values and leaves the filled one as a reported miss
  (docs/reproduction.md lists the scans).
"""


def report_markdown(res) -> str:
    """The report of a :class:`~liquidrotor.reproduce.Reproduction` as Markdown."""
    o = res.options
    lines = [
        "# liquidrotor: reproduction of the paper",
        "",
        f"Version: {'quick (--quick)' if o.quick else 'full'}; run-up of eq. (19) to "
        f"t = {o.run_time:g} s ({10.0 + 20.0 * o.run_time:.0f} Hz), rtol "
        f"{o.rtol:g}; continuation over omega_bar {o.omega_range[0]:g}..{o.omega_range[1]:g}; "
        f"first-bifurcation curves over sigma / {o.factor:g} .. sigma * {o.factor:g}.",
        "",
        "Rotor: `liquidrotor.presets.paper()` unless another rotor was given (where every value "
        "comes from: the docstring of `liquidrotor.presets`, and `docs/reproduction.md`).",
        "",
        f"**{res.tally()}** (reported quantities) within the tolerance "
        "of each row (eigenfrequencies: two decimals; speeds: 5 %; times: 10 %; orbit growth: "
        "30 %).",
        "",
        res.table(),
        "",
        "## Figures",
        "",
    ]
    names = {f.name for f in res.files}
    for fname, title in FIGURES:
        if fname in names:
            lines += [f"![{title}]({fname})", "", f"*{title}*", ""]
        else:
            lines += [f"*{title}: not produced (see the notes)*", ""]
    lines += ["## What agrees and what does not", ""]
    good = [r.quantity for r in res.rows if r.agrees]
    bad = [r for r in res.rows if r.measured and not r.agrees]
    missing = [r for r in res.rows if not r.measured]
    if good:
        lines.append("Agrees: " + "; ".join(good) + ".")
        lines.append("")
    for r in bad:
        lines.append(f"* {r.quantity}: paper {r.reported}, here {r.reproduced}. {r.note}".rstrip())
    if missing:
        lines += ["", "Not measured in this run (neither agreeing nor disagreeing):", ""]
        lines += [f"* {r.quantity}: paper {r.reported}. {r.note}".rstrip() for r in missing]
    lines += ["", *special_points(res)]
    lines += ["", "### Why some targets conflict", "", CONFLICTS, "## Notes of the run", ""]
    lines += [f"* {n}" for n in res.notes]
    return "\n".join(lines) + "\n"


def special_points(res) -> list[str]:
    """Every located point of fig. 4 left with our label, MATCONT's, and the criticality."""
    lines = [
        "## Special points: our labels and MATCONT's",
        "",
        "MATCONT detects cycle bifurcations with the same test functions; its NS test function "
        "det(M (.) M - I) also vanishes at a *neutral saddle* (two real multipliers with "
        "mu_1 mu_2 = 1, no bifurcation), which MATCONT reports under the label NS. The paper's "
        '"NS" numbers may be such points. Criticality: normal-form coefficient of the period '
        "map (c of a PD point: > 0 supercritical; d of an NS point: < 0 supercritical).",
        "",
        "| variant | omega_bar | ours | MATCONT | criticality | coefficient |",
        "|---|---|---|---|---|---|",
    ]
    for name, br in res.branches.items():
        for b in br.events:
            coef = "-" if b.coefficient is None else f"{b.coefficient_name} = {b.coefficient:.4g}"
            lines.append(f"| {name} | {b.omega:.4f} | {b.kind} | {b.matcont or '-'} | "
                         f"{b.criticality or '-'} | {coef} |")  # fmt: skip
    return lines
