"""``liquidrotor campbell``, ``unbalance`` and ``coefficients``: the linear engineering views."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from ..errors import ParameterError
from ..units import number
from .app import app
from .common import (
    BearingName,
    BearingOpt,
    FormatOpt,
    LengthUnitOpt,
    OutOpt,
    Output,
    RotorArg,
    SpeedUnitOpt,
    Units,
    VariantOpt,
    _enum,
    add_row,
    checking,
    computing,
    console,
    fail,
    in_units,
    interruptible,
    load,
    say,
    sized,
    speed_cell,
    speed_help,
    start,
    table,
    value,
    variants,
)
from .linear_commands import speed_range
from .structure_commands import (
    campbell_general,
    coefficients_general,
    is_general,
    not_for_general,
    unbalance_general,
)

SpeedMin = Annotated[
    str | None, typer.Option("--speed-min", help=speed_help("Lowest speed", "omega_bar 0.5"))
]
SpeedMax = Annotated[
    str | None, typer.Option("--speed-max", help=speed_help("Highest speed", "omega_bar 10"))
]
PointsOpt = Annotated[int, typer.Option("--n", min=2, help="Speeds of the scan.")]
Method = _enum("Method", ("linear", "nonlinear", "both"))


@app.command()
def campbell(
    rotor: RotorArg = None,
    bearing: BearingOpt = None,
    variant: VariantOpt = None,
    speed_min: SpeedMin = None,
    speed_max: SpeedMax = None,
    n: PointsOpt = 60,
    at: Annotated[list[str] | None, typer.Option(
        "--at", help="Operating speed of a stability margin (repeatable): in --speed-unit or "
        "with a unit.")] = None,
    threshold: Annotated[float, typer.Option(
        help="Log decrement the margin is compared with (0.1: the screening level of API 684 "
        "and others; an option, not a compliance statement).")] = 0.1,
    speed_unit: SpeedUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/campbell"),
) -> None:  # fmt: skip
    """Campbell diagram with damping (log decrement, whirl direction) and stability margins."""
    from ..analyses.campbell import campbell as run
    from ..analyses.campbell import stability_margin

    n = sized("--n", n)
    if not np.isfinite(threshold):
        fail(f"--threshold must be a finite log decrement, got {threshold!r}")
    g = load(rotor, general=True)
    if is_general(g):
        not_for_general(**{"--bearing": (bearing, "a general rotor's stations are in its file"),
                           "--variant": (variant, "a general rotor has no variants")})
        return campbell_general(g, speed_min, speed_max, n, at, threshold, speed_unit, fmt, out)
    p, names, u = start(rotor, bearing, variant, speed_unit)
    lo, hi = speed_range(u, speed_min, speed_max, 0.5, 10.0)
    at_w = [u.omega_bar(a, "--at") for a in at] if at else []
    if not np.isfinite(threshold):
        fail(f"--threshold must be a finite log decrement, got {threshold!r}")
    o = Output(out, fmt)
    sc = u.scales
    t = table(
        f"stability margins (log dec threshold {threshold:g}, an option of this run)",
        ("variant", "speed", "least damped mode", "log dec", "stable", "vs threshold"),
    )
    with interruptible(o), computing():
        for name in names:
            pv = p.variant(name)
            cd = run(pv, np.linspace(lo, hi, n))
            say(f"{name}: {in_units(cd.message, sc)}",
                style="green" if cd.status == "completed" else "yellow")
            ds = cd.to_dataset()
            ds.attrs["variant"] = name
            o.netcdf(ds, f"campbell_{name}.nc")
            o.figure(cd.plot(units=u.figures, speed=at_w[0] if at_w else None, threshold=threshold,
                             title=f"Campbell diagram of {name} ({pv.bearing.model} bearing)"),
                     f"campbell_{name}")  # fmt: skip
            for w in at_w:
                m = stability_margin(pv, w, threshold)
                mode = "-"
                if m.frequency is not None:
                    f_text = number(float(sc.speed(m.frequency)))
                    f_unit = sc.frequency_label("")[2:-1]  # Hz, cpm, rad/s ("-": omega_bar)
                    f_unit = "" if f_unit == "-" else " " + f_unit
                    mode = f"{m.whirl}, {f_text}{f_unit} ({m.frequency / w:.3f}x)"
                add_row(t, name, speed_cell(sc, w), mode,
                        "-" if m.log_dec is None else f"{m.log_dec:.4g}",
                        "yes" if m.stable else "NO",
                        "above" if m.meets_threshold else "below")  # fmt: skip
    if at_w:
        console.print(t)
    o.report()


@app.command()
def unbalance(
    rotor: RotorArg = None,
    bearing: BearingOpt = None,
    variant: VariantOpt = None,
    speed_min: SpeedMin = None,
    speed_max: SpeedMax = None,
    n: PointsOpt = 200,
    method: Annotated[Method, typer.Option(
        help="linear (about the equilibrium), nonlinear (the periodic branch) or both.")] = "both",
    e_d: Annotated[str | None, typer.Option(
        "--e-D", help="Imbalance offset instead of the rotor's (a length: 2um, 0.002mm).")] = None,
    dof: Annotated[str, typer.Option(
        help="Coordinate of the figures (x_D, y_D, x_B, ...).")] = "x_D",
    runup_file: Annotated[list[Path] | None, typer.Option(
        "--runup", help="Run-up file (runup_<variant>.nc) whose 1x order tracking is drawn "
        "beside (repeatable).")] = None,
    imbalance: Annotated[list[str] | None, typer.Option(
        "--imbalance", help="General rotor: an imbalance NODE:ME, m e in kg m or with a unit "
        "(n2:1e-4, n2:'10 g*mm'; repeatable; default the disks' imbalances).")] = None,
    node: Annotated[str | None, typer.Option(
        "--node", help="General rotor: the node whose response is drawn (default the first "
        "imbalance's).")] = None,
    speed_unit: SpeedUnitOpt = None,
    length_unit: LengthUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/unbalance"),
) -> None:  # fmt: skip
    """Unbalance response: 1x amplitude and phase (Bode and polar) against speed."""
    from ..analyses.unbalance import order_tracking, unbalance_response
    from ..plots import plot_bode, plot_polar
    from ..units import parse_length

    n = sized("--n", n)
    g = load(rotor, general=True)
    if is_general(g):
        why = "a general rotor's imbalances are its disks' (or --imbalance)"
        not_for_general(**{"--bearing": (bearing, "a general rotor's stations are in its file"),
                           "--variant": (variant, "a general rotor has no variants"),
                           "--e-D": (e_d, why), "--runup": (runup_file, "not yet"),
                           "--method": (None if value(method) == "both" else method,
                                        "a general rotor's response is linear")})
        if dof != "x_D":
            fail("--dof applies to the paper's rotor: give --node for a general rotor")
        return unbalance_general(g, speed_min, speed_max, n, imbalance, node, speed_unit,
                                 fmt, out)  # fmt: skip
    not_for_general(**{"--imbalance": (imbalance, "the paper's rotor takes --e-D"),
                       "--node": (node, "the paper's rotor takes --dof")})
    p, names, u = start(rotor, bearing, variant, speed_unit, length_unit)
    lo, hi = speed_range(u, speed_min, speed_max, 0.5, 10.0)
    e = None
    if e_d is not None:
        with checking():
            e = parse_length(e_d, name="--e-D") if u.C is not None else float(e_d)
    tracked = _order_tracks(runup_file or [], order_tracking)
    methods = ("linear", "nonlinear") if value(method) == "both" else (value(method),)
    o = Output(out, fmt)
    with interruptible(o):
        for name in names:
            pv = p.variant(name)
            res = {}
            for m in methods:
                with console.status(f"{name}: {m} response ..."), computing(f"{name}, {m}: "):
                    r = unbalance_response(pv, np.linspace(lo, hi, n), method=m, e_D=e)
                say(f"{name} ({m}): {in_units(r.message, u.scales)}")
                ds = r.to_dataset()
                ds.attrs["variant"] = name
                o.netcdf(ds, f"unbalance_{name}_{m}.nc")
                res[m] = r
            res.update({f"run-up {k}": v for k, v in tracked.items() if k == name})
            with checking():
                dofs = res[methods[0]].dofs
                if dof not in dofs:
                    raise ParameterError(f"--dof must be one of {dofs}, got {dof!r}")
            o.figure(plot_bode(res, dof=dof, units=u.figures), f"bode_{name}")
            o.figure(plot_polar(res, dof=dof, units=u.figures), f"polar_{name}")
    o.report()


def _order_tracks(files, order_tracking) -> dict:
    import xarray as xr

    out = {}
    for f in files:
        with checking(f"--runup {f}: "):
            if not f.is_file():
                raise FileNotFoundError(f"run-up file not found: {f}")
            with xr.open_dataset(f) as ds:
                out[str(ds.attrs.get("variant", f.stem))] = order_tracking(ds.load())
    return out


@app.command()
def coefficients(
    rotor: RotorArg = None,
    bearing: Annotated[list[BearingName] | None, typer.Option(
        "--bearing", help="Bearing model(s) to tabulate (repeatable; default the rotor's): "
        "short, finite, finite-reynolds (rigid has no coefficients).")] = None,
    variant: VariantOpt = None,
    speed_min: SpeedMin = None,
    speed_max: SpeedMax = None,
    n: PointsOpt = 40,
    speed_unit: SpeedUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/coefficients"),
) -> None:  # fmt: skip
    """Bearing coefficient tables K(speed), D(speed) in SI: NetCDF, CSV and a figure."""
    from ..analyses.coefficients import coefficient_table

    n = sized("--n", n)
    g = load(rotor, general=True)
    if is_general(g):
        not_for_general(**{"--bearing": (bearing, "a general rotor's stations are in its file"),
                           "--variant": (variant, "a general rotor has no variants")})
        return coefficients_general(g, speed_min, speed_max, n, speed_unit, fmt, out)
    models = [value(b) for b in bearing] if bearing else [None]
    if "rigid" in models:
        fail("--bearing rigid: a rigid bearing holds the journal; it has no stiffness or "
             "damping coefficients")  # fmt: skip
    rotors = {m: load(rotor, m) for m in models}
    base = next(iter(rotors.values()))
    names = variants(base, variant)  # default every variant, as --variant says
    u = Units(base, speed_unit, default_speed="Hz" if base.__class__.__name__ == "Dimensional"
              else "omega_bar")  # fmt: skip
    lo, hi = speed_range(u, speed_min, speed_max, 0.5, 10.0)
    o = Output(out, fmt)
    with interruptible(o), computing():
        for p in rotors.values():
            for name in names:
                pv = p.variant(name)
                tab = coefficient_table(pv, np.linspace(lo, hi, n))
                stem = f"coefficients_{name}_{pv.bearing.model}"
                ds = tab.to_dataset()
                ds.attrs["variant"] = name
                o.netcdf(ds, f"{stem}.nc")
                o.csv(f"{stem}.csv", *tab.rows())
                units = u.figures if tab.K is not None and u.figures.is_si else "dimensionless"
                o.figure(tab.plot(units=units), stem)
                say(f"{name}, {pv.bearing.model} bearing: {in_units(tab.message, u.scales)}")
    o.report()
