"""``liquidrotor bifurcation`` and ``ns-curve``: periodic branches and curves of their points.

Both take the paper's rotor (its variants, speeds in omega_bar or with a unit) or a general
rotor file (:mod:`.general_nonlinear`: speeds in Hz, the curve's second parameter an element
path given with ``--param``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from ..io import rotor_attrs
from ..model.parameters import numeric_fields
from .app import app
from .common import (
    EXIT_FAILED,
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
    above,
    add_row,
    computing,
    console,
    fail,
    in_units,
    interruptible,
    load,
    say,
    sized,
    speed_help,
    start,
    table,
    value,
    variants,
)
from .general_nonlinear import bifurcation_general, ns_curve_general
from .linear_commands import criticality_cell, speed_range
from .structure_commands import is_general

PointKind = _enum("PointKind", ("NS", "PD", "LP", "first"))
SpeedMin = Annotated[
    str | None,
    typer.Option(
        "--speed-min", "--omega-min", help=speed_help("Start of the branch", "omega_bar 2")
    ),
]
SpeedMax = Annotated[
    str | None,
    typer.Option("--speed-max", "--omega-max", help=speed_help("End of the branch", "omega_bar 7")),
]


@app.command()
def bifurcation(
    rotor: RotorArg = None,
    bearing: BearingOpt = None,
    variant: VariantOpt = None,
    speed_min: SpeedMin = None,
    speed_max: SpeedMax = None,
    segments: Annotated[int, typer.Option(min=1, help="Shooting segments.")] = 1,
    speed_unit: SpeedUnitOpt = None,
    length_unit: LengthUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/bifurcation"),
) -> None:
    """Periodic solutions continued in speed, with their NS, PD and LP points (fig. 4 left)."""
    g = load(rotor, general=True)
    if is_general(g):
        return bifurcation_general(g, locals())
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    from ..analyses.branches import continue_periodic
    from ..limits import MAX_SEGMENTS
    from ..plots import VARIANT_STYLE, plot_branch

    # a dense Jacobian of (segments x 10 states)^2 doubles, a few copies
    segments = sized("--segments", segments, maximum=MAX_SEGMENTS,
                     memory=lambda m: 4 * (10 * m) ** 2 * 8, what="the shooting Jacobian")
    p, names, u = start(rotor, bearing, variant, speed_unit, length_unit)
    lo, hi = speed_range(u, speed_min, speed_max, 2.0, 7.0)
    o = Output(out, fmt)
    sc = u.scales
    t = table(f"Bifurcations of the periodic solution, {sc.speed_text(lo)} to {sc.speed_text(hi)}",
              ("variant", "kind", "MATCONT", sc.speed_symbol(), "torus ratio", "|mu| max",
               "criticality (coefficient)"))  # fmt: skip
    fig, points = None, 0
    cols = (SpinnerColumn(), TextColumn("{task.description}", markup=False), TimeElapsedColumn())
    with interruptible(o), Progress(*cols, console=console) as bar:
        for name in names:
            task = bar.add_task(name)
            pv = p.variant(name)

            def report(pt, task=task, name=name):
                bar.update(task, description=f"{name:16s} {sc.speed_text(pt.omega_bar)}")

            with computing(f"{name}: "):
                br = continue_periodic(pv, lo, hi, segments=segments, progress=report)
            style = "green" if br.status == "completed" else "yellow"
            say(f"{name}: {len(br.points)} points, {br.status}: {in_units(br.message, sc)}",
                style=style,
                con=bar.console)  # fmt: skip
            for b in br.events:  # bifurcations, neutral saddles and user events, as met
                ratio = "-" if b.frequency_ratio is None else f"{b.frequency_ratio:.4f}"
                crit = criticality_cell(b.criticality, b.coefficient, b.coefficient_name)
                add_row(t, name, b.kind, b.matcont or "-", f"{float(sc.speed(b.omega)):.6g}",
                        ratio, f"{np.abs(b.multipliers).max():.4f}", crit)  # fmt: skip
            ds = br.to_dataset()
            ds.attrs.update(rotor_attrs(pv), variant=name)  # SI scales: f_D beside omega_bar
            o.netcdf(ds, f"branch_{name}.nc")
            fig = plot_branch(br, ax=None if fig is None else fig.axes[0], label=name,
                              style=VARIANT_STYLE[name], units=u.figures)  # fmt: skip
            points += len(br.points)
        o.figure(fig, "branches")
    if t.row_count:
        console.print(t)
    else:
        say(f"no bifurcation points between {sc.speed_text(lo)} and {sc.speed_text(hi)}"
            + ("" if points else ": the branches have no points (see the lines above)"),
            style="yellow")  # fmt: skip
    o.report()
    if not points:  # nothing asked for exists
        raise typer.Exit(EXIT_FAILED)


@app.command("ns-curve")
def ns_curve(
    rotor: RotorArg = None,
    bearing: BearingOpt = None,
    variant: VariantOpt = None,
    kind: Annotated[PointKind, typer.Option(
        help="The point continued: the first NS point (default), PD, LP, or 'first' (whatever "
        "comes first on the branch).")] = "NS",
    second: Annotated[str, typer.Option(
        help="Second parameter (a Dimensionless field).")] = "sigma",
    speed_min: SpeedMin = None,
    speed_max: SpeedMax = None,
    factor: Annotated[float, typer.Option(
        callback=above(1.0), help="Range of the second parameter: value/f..value*f.")] = 3.1623,
    param: Annotated[str | None, typer.Option(
        "--param", help="A general rotor's second parameter: an element path (film.0.C, "
        "disk.n2.m).")] = None,
    max_points: Annotated[int, typer.Option(
        "--max-points", min=2, help="Most points of the curve, each way.")] = 400,
    speed_unit: SpeedUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/ns_curve"),
) -> None:  # fmt: skip
    """Curve of the first NS (or PD, LP) point in speed and a second parameter (fig. 4 right)."""
    g = load(rotor, general=True)
    if is_general(g):
        kind = value(kind)
        return ns_curve_general(g, {**locals(), "points": max_points})
    if param is not None:
        fail("--param names an element of a general rotor; the paper's rotor takes --second")
    from ..analyses.branches import continue_ns_curve, continue_periodic
    from ..continuation import ShootingError
    from ..plots import VARIANT_STYLE, plot_codim2

    p = load(rotor, bearing)
    names = variants(p, variant)
    kind = value(kind)
    allowed = numeric_fields(p.to_dimensionless())
    if second not in allowed:
        fail(f"--second must be a Dimensionless parameter, one of {allowed}, got {second!r}")
    u = Units(p, speed_unit)
    lo, hi = speed_range(u, speed_min, speed_max, 2.0, 7.0)
    o = Output(out, fmt)
    sc = u.scales
    fig = None
    with interruptible(o):
        for name in names:
            pv = p.variant(name)
            q = pv.to_dimensionless()
            v2 = getattr(q, second)
            if v2 is None or not v2 > 0:
                fail(f"{name}: --second {second} is {v2!r}; a curve needs a value > 0")
            with console.status(f"{name}: the periodic branch ..."), computing(f"{name}: "):
                br = continue_periodic(q, lo, hi)
            pts = [b for b in br.bifurcations if kind in ("first", b.kind)]
            found = ", ".join(f"{b.kind} at {sc.speed_text(b.omega)}" for b in br.bifurcations)
            if not pts:
                say(f"{name}: no {kind} point on the branch (found: {found or 'none'})",
                    style="yellow")  # fmt: skip
                continue
            say(f"{name}: continuing the {pts[0].kind} point at {sc.speed_text(pts[0].omega)} "
                f"in ({sc.speed_symbol()}, {second}); points on the branch: {found}")  # fmt: skip
            with console.status(f"{name}: the {pts[0].kind} curve ..."), computing(f"{name}: "):
                try:
                    curve = continue_ns_curve(
                        q,
                        lo,
                        hi,
                        second=second,
                        kind=pts[0].kind,
                        second_range=(v2 / factor, v2 * factor),
                        branch=br,
                        max_points=max_points,
                    )
                except ShootingError as exc:
                    say(f"{name}: no curve: {exc}", style="yellow")
                    continue  # fmt: skip
            say(f"{name}: {curve.kind} curve, {len(curve.l1)} points; "
                f"{in_units(curve.message, sc)}")
            for ev in curve.events:
                say(f"   {ev[0]} at {sc.speed_text(ev[1])}, {second} = {ev[2]:.5g} {ev[3]}")
            ds = curve.to_dataset()
            ds.attrs.update(rotor_attrs(pv), variant=name)
            o.netcdf(ds, f"curve_{name}.nc")
            fig = plot_codim2(curve, ax=None if fig is None else fig.axes[0], label=name,
                              style=VARIANT_STYLE[name], units=u.figures)  # fmt: skip
        if fig is not None:
            o.figure(fig, "curves")
    o.report()
    if fig is None:  # no variant gave a curve: nothing asked for exists
        fail(f"no {kind} curve: no variant has one to continue over {sc.speed_text(lo)} to "
             f"{sc.speed_text(hi)} (see the lines above)", EXIT_FAILED)
