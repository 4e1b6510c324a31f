"""Reproduce the paper: eigenfrequencies, figs. 2-4 and a comparison report.

:func:`reproduce` recomputes, for the empty, filled and equivalent-mass variants of a
rotor (the built-in :func:`~liquidrotor.presets.paper` by default),

* the fixed-bearing eigenfrequencies (section 3),
* the run-up of eq. (19) with envelopes (fig. 2) and disk orbits at omega_bar 3.87 and
  6.41 (fig. 3),
* the continuation of the periodic solutions over omega_bar 2..7 with their NS (PD, LP)
  points (fig. 4 left) and the curve of the first bifurcation in (omega_bar, sigma)
  (fig. 4 right),

and compares every number the paper reports (ERRATA.md, "The appendix is missing") with
the reproduced one in a Markdown report. How a run-up number is measured is part of the
table (the paper gives no definitions): see :mod:`liquidrotor.postprocess`.
"""

from __future__ import annotations

import json
import logging
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..analyses.quantities import get_quantity
from ..errors import replace_options
from ..files import atomic_write
from ..io import prepare_output_dir, write_netcdf
from ..model import presets
from ..model.parameters import VARIANTS, Dimensional

__all__ = ["Comparison", "ReproduceOptions", "Reproduction", "reproduce"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class ReproduceOptions:
    """What :func:`reproduce` computes.

    Parameters
    ----------
    quick : bool
        Reduced version (under a minute): run-up to ``t_end_quick``, a shorter
        two-parameter curve.
    t_end, t_end_quick : float
        Run-up end time in s (full: 70 s = 1,410 Hz as the paper; quick: 32 s = 650 Hz).
    omega_range : (float, float)
        omega_bar range of the one-parameter continuation (the paper's 2..7).
    sigma_factor, sigma_factor_quick : float
        The (omega_bar, sigma) curve spans sigma / f .. sigma * f around each variant's sigma.
    jobs : int, optional
        Run-ups in parallel (default one per core).
    rtol : float
        Run-up tolerance (the paper's 1e-6).

    Examples
    --------
    >>> ReproduceOptions(quick=True).run_time
    32.0
    """

    quick: bool = False
    t_end: float = 70.0
    t_end_quick: float = 32.0
    omega_range: tuple[float, float] = (2.0, 7.0)
    sigma_factor: float = 3.0
    sigma_factor_quick: float = 1.3
    jobs: int | None = None
    rtol: float = 1e-6

    def __post_init__(self) -> None:
        for name in ("t_end", "t_end_quick", "sigma_factor", "sigma_factor_quick", "rtol"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"ReproduceOptions.{name} must be finite and > 0, got {v!r}")
        if self.sigma_factor <= 1 or self.sigma_factor_quick <= 1:
            raise ValueError("ReproduceOptions.sigma_factor(_quick) must be > 1")
        lo, hi = self.omega_range
        if not 0 < lo < hi:
            raise ValueError(f"ReproduceOptions.omega_range must satisfy 0 < lo < hi, got {lo, hi}")

    @property
    def run_time(self) -> float:
        """Simulated time of each run-up, s (``t_end_quick`` when ``quick``)."""
        return self.t_end_quick if self.quick else self.t_end

    @property
    def factor(self) -> float:
        """Half-width factor of the sigma range of the first-bifurcation curves."""
        return self.sigma_factor_quick if self.quick else self.sigma_factor


@dataclass(frozen=True)
class Comparison:
    """One reported number against its reproduction.

    Parameters
    ----------
    quantity : str
        What is compared.
    reported : float or str
        The paper's value.
    reproduced : float or str or None
        Ours; None when the model does not produce the quantity (then ``note`` says why).
    how : str
        How ours is measured.
    tolerance : float
        Relative miss still counted as agreement.
    note : str
        Why a value is missing.

    Examples
    --------
    >>> c = Comparison("onset, omega_bar", 2.6, 2.55, "linear stability")
    >>> c.agrees, f"{c.residual:+.3f}"
    (True, '-0.019')
    """

    quantity: str
    reported: float | str
    reproduced: float | str | None
    how: str
    tolerance: float = 0.05
    note: str = ""

    @property
    def residual(self) -> float | None:
        """Relative residual (reproduced - reported) / reported for numbers, else None."""
        if isinstance(self.reported, str) or not isinstance(self.reproduced, float):
            return None
        return (self.reproduced - self.reported) / self.reported

    @property
    def measured(self) -> bool:
        """Whether the run produced the quantity (a missing or NaN value is "not measured")."""
        rep = self.reproduced
        return rep is not None and not (isinstance(rep, float) and math.isnan(rep))

    @property
    def agrees(self) -> bool:
        """Measured and within the tolerance (a row not measured neither agrees nor disagrees)."""
        if not self.measured:
            return False
        if isinstance(self.reported, str):
            return self.reproduced == self.reported
        r = self.residual
        return r is not None and abs(r) <= self.tolerance

    def cells(self) -> tuple[str, str, str, str, str]:
        """(quantity, paper, reproduced, residual, agrees) as text."""
        rep = self.reproduced
        rep_s = "n/a" if rep is None else (f"{rep:.4g}" if isinstance(rep, float) else str(rep))
        rs = "" if self.residual is None else f"{self.residual:+.1%}"
        reported = self.reported if isinstance(self.reported, str) else f"{self.reported:g}"
        ok = "not measured" if not self.measured else ("yes" if self.agrees else "no")
        return self.quantity, reported, rep_s, rs, ok

    def row(self) -> str:
        """The Markdown table row (a miss in bold)."""
        q, paper, rep, res, ok = self.cells()
        ok = ok if self.agrees or not self.measured else "**no**"
        return f"| {q} | {paper} | {rep} | {res} | {ok} | {self.how} |"


@dataclass
class Reproduction:
    """Result of :func:`reproduce`: the comparison table, the computed objects and the files.

    Attributes
    ----------
    rotor : Dimensional
        The rotor reproduced.
    options : ReproduceOptions
        What was computed.
    rows : list of Comparison
        The table.
    runs, branches, curves : dict
        Run-up Datasets, :class:`~liquidrotor.Branch` and :class:`~liquidrotor.Codim2Curve`
        objects by variant.
    files : list of Path
        Everything written.
    notes : list of str
        How each computation ended.

    Examples
    --------
    >>> res = Reproduction(None, ReproduceOptions(quick=True))
    >>> res.agreeing, res.options.run_time
    (0, 32.0)
    """

    rotor: Dimensional
    options: ReproduceOptions
    rows: list[Comparison] = field(default_factory=list)
    runs: dict = field(default_factory=dict)
    branches: dict = field(default_factory=dict)
    curves: dict = field(default_factory=dict)
    files: list[Path] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    @property
    def agreeing(self) -> int:
        """How many compared quantities agree within their tolerance."""
        return sum(r.agrees for r in self.rows)

    @property
    def not_measured(self) -> int:
        """How many quantities this run could not measure (e.g. beyond a --quick run-up)."""
        return sum(not r.measured for r in self.rows)

    @property
    def disagreeing(self) -> int:
        """How many measured quantities miss their tolerance."""
        return len(self.rows) - self.agreeing - self.not_measured

    def tally(self) -> str:
        """The three counts as text.

        Returns
        -------
        str
            "7 of 12 agree, 2 disagree, 3 not measured" (the last only when there are some).
        """
        text = f"{self.agreeing} of {len(self.rows)} agree, {self.disagreeing} disagree"
        return text + (f", {self.not_measured} not measured" if self.not_measured else "")

    def table(self) -> str:
        """The comparison as a Markdown table.

        Returns
        -------
        str
            One row per compared quantity: paper, reproduced, residual, agrees, how measured.
        """
        head = [
            "| quantity | paper | reproduced | residual | agrees | how it is measured |",
            "|---|---|---|---|---|---|",
        ]
        return "\n".join(head + [r.row() for r in self.rows])

    def report(self) -> str:
        """The Markdown report: setting, table, figures, what agrees and what does not.

        Returns
        -------
        str
            The text of ``report.md``.
        """
        from .report_text import report_markdown

        return report_markdown(self)


def _ratio_or_none(a, b):
    return None if a is None or b is None or b == 0 else float(a / b)


def _runup_rows(res: Reproduction) -> None:
    from ..analyses.postprocess import departure_time, exceed_ratio_speed, orbit_radius, whirl_onset

    runs = res.runs
    e, f = runs.get("empty"), runs.get("filled")
    rows = res.rows
    how_whirl = "run-up: first window with the 0.3-0.7x line above the 1x line (disk x)"
    rows.append(Comparison("oil whirl onset, run-up (empty), omega_bar", 2.6,
                           None if e is None else whirl_onset(e), how_whirl))  # fmt: skip
    how_whip = "run-up: first revolution with journal eps_B > 0.9"
    whip = None if e is None else e.runup.onset_speed(0.9, "journal_max")
    rows.append(Comparison("transition to oil whip (empty), omega_bar", 7.6, whip, how_whip))
    dep = None if e is None or f is None else departure_time(e, f, rel=0.25)
    how_dep = "run-up: first time the disk orbit sizes (max - min radius) differ by 25 %"
    rows.append(Comparison("filled leaves empty, t in s", 30.0, dep, how_dep, tolerance=0.1))
    rise = None if e is None or f is None else exceed_ratio_speed(f, e, 2.0)
    how_rise = "run-up: filled disk orbit size above twice the empty one's"
    rows.append(Comparison("steep rise of the filled rotor, omega_bar", 5.1, rise, how_rise))
    for name, ds in runs.items():
        r1, r2 = orbit_radius(ds, 3.87), orbit_radius(ds, 6.41)
        rows.append(Comparison(
            f"disk orbit growth 3.87 -> 6.41 ({name})", 10.0, _ratio_or_none(r2, r1),
            "run-up: ratio of the orbit radii (about their centre) at the two speeds",
            tolerance=0.3, note="" if r2 is not None else "no snapshot at 6.41 (run ended before)",
        ))  # fmt: skip


def _continuation_rows(res: Reproduction) -> None:
    reported_ns = {"empty": 5.38, "filled": 5.23, "equivalent_mass": 3.97}
    first_bif = get_quantity("first_bifurcation")
    for name, br in res.branches.items():
        first = first_bif.extract(br)
        ns = [b.omega for b in br.bifurcations if b.kind == "NS"]
        res.rows.append(Comparison(
            f"first bifurcation ({name}), omega_bar", reported_ns[name],
            first["first_omega_bar"] if first["first_kind"] else None,
            "continuation omega_bar 2..7, first NS/PD/LP point",
        ))  # fmt: skip
        res.rows.append(Comparison(
            f"kind of the first bifurcation ({name})", "NS",
            first["first_kind"] or None, "test functions det(M+I), det(M (.) M - I)",
        ))  # fmt: skip
        res.rows.append(Comparison(
            f"first NS point ({name}), omega_bar", reported_ns[name],
            float(ns[0]) if ns else None, "continuation omega_bar 2..7, first NS point",
        ))  # fmt: skip
        # MATCONT's cycle NS test function also vanishes at neutral saddles (real mu1 mu2 = 1)
        mc = [b.omega for b in br.events if b.matcont == "NS"]
        res.rows.append(Comparison(
            f"first point MATCONT labels NS ({name}), omega_bar", reported_ns[name],
            float(mc[0]) if mc else None,
            "first zero of det(M (.) M - I): NS or neutral saddle (MATCONT's label for both)",
        ))  # fmt: skip
        if name == "filled":
            res.rows.append(Comparison(
                "NS points of the filled rotor in 2..7", "4 (5.23, 5.23, 5.90, 5.98)",
                f"{len(ns)} ({', '.join(f'{w:.2f}' for w in ns)})", "count and positions",
            ))  # fmt: skip
    for name, curve in res.curves.items():
        want = "negative" if name == "filled" else "positive"
        sigma0 = res.rotor.variant(name).to_dimensionless().sigma
        res.rows.append(Comparison(
            f"slope of the first-bifurcation curve ({name})", want, _slope_sign(curve, sigma0),
            "sign of d sigma / d omega_bar at the rotor's sigma",
        ))  # fmt: skip


def _slope_sign(curve, sigma0: float) -> str | None:
    """Sign of d sigma / d omega_bar on the curve next to sigma0 (None for too short a curve)."""
    l1, l2, _ = curve.arrays()
    if l1.size < 3:
        return None
    k = int(np.argmin(np.abs(np.log(l2 / sigma0))))
    a, b = max(k - 2, 0), min(k + 2, l1.size - 1)
    d1, d2 = l1[b] - l1[a], l2[b] - l2[a]
    if d1 == 0:
        return "vertical"
    return "positive" if d2 / d1 > 0 else "negative"


def reproduce(
    rotor: Dimensional | None = None,
    out: str | Path = "results/reproduce",
    *,
    options: ReproduceOptions | None = None,
    progress: Callable[[str], None] | None = None,
    **option_kw,
) -> Reproduction:
    """Recompute figs. 2-4 and the eigenfrequencies and write the figures and a report.

    Parameters
    ----------
    rotor : Dimensional, optional
        A filled rotor (default :func:`liquidrotor.presets.paper`).
    out : path
        Output folder (created): ``report.md``, ``comparison.json``, ``fig2_envelopes.png``,
        ``fig3_orbits.png``, ``fig4_left_branches.png``, ``fig4_right_curves.png`` and the
        NetCDF files of every run-up, branch and curve.
    options : ReproduceOptions, optional
        What to compute.
    progress : callable, optional
        Called with a short text at every stage (and run-up chunk).
    **option_kw
        Override fields of ``options`` (quick=True, ...).

    Returns
    -------
    Reproduction

    Raises
    ------
    ValueError
        For a rotor that is not a filled Dimensional one.
    ParameterError
        For an unknown option (with a "did you mean").
    OutputLocationError
        If ``out`` cannot take the results (checked before any computation).

    Examples
    --------
    Not run by the doctests: even the quick version runs three run-ups and three continuations
    (15-30 s on 2 cores); ``tests/test_reproduce.py`` runs it end to end.

    >>> res = reproduce(out="results/reproduce", quick=True)  # doctest: +SKIP
    >>> print(res.table())  # doctest: +SKIP
    """
    rotor = presets.paper() if rotor is None else rotor
    if not isinstance(rotor, Dimensional) or not rotor.is_filled:
        raise ValueError(
            "reproduce needs a filled Dimensional rotor (the three variants and SI units)"
        )
    opts = replace_options(options or ReproduceOptions(), "reproduce", **option_kw)
    out = prepare_output_dir(out, expected_bytes=50_000_000)
    say = progress or (lambda s: log.info(s))
    res = Reproduction(rotor, opts)
    say("eigenfrequencies")
    _linear_rows(res)
    _runup_stage(res, out, say)
    _continuation_stage(res, out, say)
    _write_comparison(res, out)
    return res


def _linear_rows(res: Reproduction) -> None:
    """The fixed-bearing eigenfrequencies (section 3) and the oil-whirl onset."""
    rotor = res.rotor
    reported = {"empty": (4.52,), "filled": (3.37, 17.58), "equivalent_mass": (3.41,)}
    fixed = get_quantity("fixed_frequency")
    for name, vals in reported.items():
        for k, v in enumerate(vals):
            got = fixed.value(rotor.variant(name), {"index": k})
            res.rows.append(Comparison(
                f"fixed-bearing eigenfrequency {k + 1} ({name})", v, float(round(got, 4)),
                "undamped, non-rotating, journals fixed; within 0.0055 (ERRATA)",
                tolerance=0.0055 / v,
            ))  # fmt: skip
    onset = get_quantity("onset").evaluate(rotor.variant("empty"), {"n": 60})["onset_omega_bar"]
    res.rows.append(Comparison(
        "oil whirl onset, balanced rotor (empty), omega_bar", 2.6,
        onset if math.isfinite(onset) else None,
        "linear stability of the balanced rotor's equilibrium (Hopf point)",
    ))  # fmt: skip


def _runup_stage(res: Reproduction, out: Path, say: Callable[[str], None]) -> None:
    """The three run-ups of eq. (19): files, rows, figs. 2 and 3."""
    from ..plots import plot_envelopes, plot_orbits
    from ..plots import save_figure as save
    from .parallel import runup_variants

    opts = res.options

    def report(name, t, f_hz):
        say(f"run-up {name}: t = {t:.1f} s, {f_hz:.0f} Hz")

    res.runs = runup_variants(
        res.rotor, VARIANTS, jobs=opts.jobs, report=report, t_end=opts.run_time,
        rtol=opts.rtol, snapshots=(3.87, 6.41),
    )  # fmt: skip
    for name, ds in res.runs.items():
        res.files.append(write_netcdf(ds, out / f"runup_{name}.nc"))
        res.notes.append(f"run-up {name}: {ds.attrs['message']}")
    _runup_rows(res)
    save(plot_envelopes(res.runs), out / "fig2_envelopes.png")
    res.files.append(out / "fig2_envelopes.png")
    try:
        save(plot_orbits(res.runs), out / "fig3_orbits.png")
        res.files.append(out / "fig3_orbits.png")
    except ValueError as exc:
        res.notes.append(f"no fig. 3: {exc}")


def _continuation_stage(res: Reproduction, out: Path, say: Callable[[str], None]) -> None:
    """Fig. 4: the periodic branches (left) and the first-bifurcation curves (right)."""
    from ..plots import VARIANT_STYLE, plot_branch, plot_codim2
    from ..plots import save_figure as save

    fig = fig2 = None
    for name in VARIANTS:
        style = VARIANT_STYLE[name]
        br = _branch(res, name, out, say)
        fig = plot_branch(br, ax=None if fig is None else fig.axes[0], label=name, style=style)
        curve = _first_curve(res, name, br, out, say)
        if curve is not None:
            ax = None if fig2 is None else fig2.axes[0]
            fig2 = plot_codim2(curve, ax=ax, label=name, style=style)
    save(fig, out / "fig4_left_branches.png")
    res.files.append(out / "fig4_left_branches.png")
    if fig2 is not None:
        save(fig2, out / "fig4_right_curves.png")
        res.files.append(out / "fig4_right_curves.png")
    _continuation_rows(res)


def _branch(res: Reproduction, name: str, out: Path, say: Callable[[str], None]):
    """The periodic branch of variant ``name`` over the options' speed range (saved)."""
    from ..analyses.branches import continue_periodic

    say(f"continuation {name}")
    lo, hi = res.options.omega_range
    br = continue_periodic(res.rotor.variant(name), lo, hi)  # SI attributes: f_D in the file
    res.branches[name] = br
    res.notes.append(f"branch {name}: {br.message}")
    _save(res, br, out / f"branch_{name}.nc", name)
    return br


def _first_curve(res: Reproduction, name: str, br, out: Path, say: Callable[[str], None]):
    """The first-bifurcation curve in (omega_bar, sigma) of variant ``name``, None if none."""
    from ..analyses.branches import continue_ns_curve
    from ..continuation.shooting import ShootingError

    say(f"first-bifurcation curve {name}")
    opts = res.options
    lo, hi = opts.omega_range
    q = res.rotor.variant(name).to_dimensionless()
    try:
        span = (q.sigma / opts.factor, q.sigma * opts.factor)
        curve = continue_ns_curve(
            res.rotor.variant(name), lo, hi, kind="first", second_range=span, branch=br
        )
    except (ShootingError, ValueError) as exc:
        res.notes.append(f"curve {name}: none ({exc})")
        return None
    res.curves[name] = curve
    res.notes.append(f"curve {name}: {curve.kind}, {len(curve.l1)} points, {curve.message}")
    _save(res, curve, out / f"curve_{name}.nc", name)
    return curve


def _write_comparison(res: Reproduction, out: Path) -> None:
    """``comparison.json`` (one row per compared quantity) and ``report.md``, atomically."""
    rows = [
        {"quantity": r.quantity, "reported": r.reported, "reproduced": r.reproduced,
         "residual": r.residual, "agrees": r.agrees, "measured": r.measured, "how": r.how}
        for r in res.rows
    ]  # fmt: skip
    _atomic_text(out / "comparison.json", json.dumps(rows, indent=1))
    _atomic_text(out / "report.md", res.report())
    res.files += [out / "comparison.json", out / "report.md"]


def _save(res: Reproduction, obj, path: Path, variant: str) -> None:
    ds = obj.to_dataset()
    ds.attrs["variant"] = variant
    res.files.append(write_netcdf(ds, path))


def _atomic_text(path: Path, text: str) -> None:
    atomic_write(path, lambda tmp: Path(tmp).write_text(text))
