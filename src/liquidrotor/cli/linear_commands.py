"""``liquidrotor linear``: eigenfrequencies on fixed bearings, onset of instability, K and D."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..model.parameters import Dimensional
from ..units import number
from .app import app
from .common import (
    BearingOpt,
    FormatOpt,
    LengthUnitOpt,
    OutOpt,
    Output,
    RotorArg,
    SpeedUnitOpt,
    VariantOpt,
    add_row,
    computing,
    console,
    fail,
    in_units,
    interruptible,
    say,
    sized,
    speed_cell,
    speed_help,
    start,
    table,
)

SpeedMin = Annotated[
    str | None,
    typer.Option(
        "--speed-min", "--omega-min", help=speed_help("Lowest speed of the scan", "omega_bar 0.5")
    ),
]
SpeedMax = Annotated[
    str | None,
    typer.Option(
        "--speed-max", "--omega-max", help=speed_help("Highest speed of the scan", "omega_bar 10")
    ),
]
AtOpt = Annotated[list[str] | None, typer.Option(
    "--at", help="Speed at which K and D are printed (N/m, N s/m; repeatable; default the middle "
    "of the scan): a number in --speed-unit or with a unit.")]  # fmt: skip


def speed_range(u, lo_text, hi_text, lo_default, hi_default) -> tuple[float, float]:
    """omega_bar ends of a command's speed range (exit 2 unless lo < hi)."""
    lo = u.omega_bar(lo_text, "--speed-min", lo_default)
    hi = u.omega_bar(hi_text, "--speed-max", hi_default)
    if not hi > lo:
        fail(f"--speed-max must be above --speed-min (omega_bar {hi:.6g} <= {lo:.6g})")
    return lo, hi


@app.command()
def linear(
    rotor: RotorArg = None,
    bearing: BearingOpt = None,
    variant: VariantOpt = None,
    speed_min: SpeedMin = None,
    speed_max: SpeedMax = None,
    n: Annotated[int, typer.Option(min=2, help="Scan points.")] = 200,
    at: AtOpt = None,
    speed_unit: SpeedUnitOpt = None,
    length_unit: LengthUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/linear"),
) -> None:
    """Linear analysis: fixed-bearing eigenfrequencies, onset of instability, K and D."""
    from ..analyses.linear import balanced_stability, fixed_bearing_frequencies
    from ..plots import VARIANT_STYLE, plot_balanced_stability

    n = sized("--n", n)
    p, names, u = start(rotor, bearing, variant, speed_unit, length_unit)
    lo, hi = speed_range(u, speed_min, speed_max, 0.5, 10.0)
    at_w = [u.omega_bar(a, "--at") for a in at] if at else [0.5 * (lo + hi)]
    o = Output(out, fmt)
    sc = u.scales
    t = table(f"Linear analysis of the balanced rotor ({p.bearing.model} bearing)",
              ("variant", sc.frequency_label("fixed-bearing frequencies"),
               f"onset {sc.speed_symbol()}", "whirl ratio", "criticality (l1)",
               "scan"))  # fmt: skip
    fig, notes = None, []
    with interruptible(o), computing():
        for name in names:
            pv = p.variant(name)
            fb = fixed_bearing_frequencies(pv)
            st = balanced_stability(pv, lo, hi, n)
            onset = "-" if st.omega is None else number(float(sc.speed(st.omega)), 5)
            ratio = "-" if st.whirl_ratio is None else f"{st.whirl_ratio:.4f}"
            freqs = ", ".join(number(float(sc.speed(w))) for w in fb)
            crit = criticality_cell(st.criticality, st.lyapunov_coefficient)
            add_row(t, name, freqs, onset, ratio, crit, st.status.replace("_", " "))
            notes.append(f"{name}: {in_units(st.message, sc)}")
            ds = st.to_dataset()
            ds.attrs["variant"] = name
            ds["fixed_bearing_omega_bar"] = ("fixed_mode", fb, {"units": "1"})
            o.netcdf(ds, f"linear_{name}.nc")
            fig = plot_balanced_stability(
                st, ax=None if fig is None else fig.axes[:2], label=name,
                style=VARIANT_STYLE[name], units=u.figures,
            )  # fmt: skip
        o.figure(fig, "balanced_stability")
        console.print(t)
        for note in notes:
            say(note)
        print_coefficients(p.variant(names[0]), names[0], at_w, sc)
    o.report()


def criticality_cell(criticality, coefficient, name="l1") -> str:
    """A table cell: "subcritical (l1 = 0.022)", or "-" without a normal form."""
    if criticality is None:
        return "-"
    return f"{criticality} ({name} = {coefficient:.4g})"


def print_coefficients(p, name, speeds, sc) -> None:
    """K and D of one bearing at the named speeds (N/m and N s/m for an SI rotor)."""
    from ..analyses.linear import bearing_coefficients, equilibrium

    if not p.bearing.has_film:
        say(f"{p.bearing.model} bearing: the journal is held at the centre; it has no film "
            "stiffness or damping")  # fmt: skip
        return
    si = isinstance(p, Dimensional)
    ku, du = ("K [N/m]", "D [N s/m]") if si else ("K C/W [-]", "D C omega/W [-]")
    t = table(f"bearing coefficients ({name}): F = F0 - K dx - D dx' (x down, y horizontal), "
              "rows and columns x, y", ("speed", "eps", ku, du))  # fmt: skip
    for w in speeds:
        bc = bearing_coefficients(p, w)
        K, D = (bc.K, bc.D) if si else (bc.K_bar, bc.D_bar)
        add_row(t, speed_cell(sc, w), f"{equilibrium(p, w).eps:.4f}", _matrix(K), _matrix(D))
    console.print(t)


def _matrix(A) -> str:
    """A 2x2 matrix as two lines of right-aligned numbers."""
    cells = [[number(v) for v in row] for row in A]
    width = max(len(c) for row in cells for c in row)
    return "\n".join("  ".join(c.rjust(width) for c in row) for row in cells)
