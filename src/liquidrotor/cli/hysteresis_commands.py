"""``liquidrotor hysteresis``: run up and down through the oil-whirl onset.

The paper's rotor (a variant, the forced orbit and whirl cycle continued for the predicted
jumps) or a general rotor file (element tables, a ROSS file, ``example:<name>``: its own run-up
engine, jumps per film station and disk, speeds in Hz; ``--f-min`` and ``--f-max`` required;
``--branches`` continues its forced orbit and whirl cycle for the predicted jumps).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import ParameterError
from ..model.parameters import Dimensional
from ..units import parse_rate
from .app import app
from .common import (
    EXIT_FAILED,
    EXIT_INTERRUPTED,
    BearingOpt,
    FormatOpt,
    OutOpt,
    Output,
    RotorArg,
    VariantName,
    add_row,
    checking,
    computing,
    console,
    err,
    fail,
    interruptible,
    load,
    say,
    table,
    variants,
)
from .liquid_commands import _hz
from .structure_commands import is_general, not_for_general


@app.command("hysteresis")
def hysteresis_cmd(
    rotor: RotorArg = None,
    bearing: BearingOpt = None,
    variant: Annotated[VariantName | None, typer.Option(
        "--variant", "-v", help="The variant run up and down (the paper's rotor; default "
        "empty).")] = None,
    f_min: Annotated[str | None, typer.Option(
        help="Lowest speed: Hz, or with a unit (default 0.85 x the balanced onset).")] = None,
    f_max: Annotated[str | None, typer.Option(
        help="Highest speed: Hz, or with a unit (default 1.1 x the first loss of "
        "stability).")] = None,
    rate: Annotated[str, typer.Option(
        help="Ramp rate, up and down: Hz/s, or with a unit (300rpm/s).")] = "5",
    hold: Annotated[float, typer.Option(help="Seconds at f_max between the ramps.")] = 2.0,
    rtol: Annotated[float, typer.Option(help="Relative tolerance of the run.")] = 1e-6,
    branches: Annotated[bool | None, typer.Option(
        "--branches/--no-branches", help="Continue the forced orbit and the whirl cycle for "
        "the predicted jumps (default on for the paper's rotor, off for a general rotor: its "
        "whirl cycle costs far more than the run).")] = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/hysteresis"),
) -> None:  # fmt: skip
    """Run up and down through the oil-whirl onset: envelopes, branches, jump speeds."""
    from ..analyses.hysteresis import default_range

    g = load(rotor, general=True)
    if is_general(g):
        not_for_general(**{"--bearing": (bearing, "a general rotor's stations are in its file"),
                           "--variant": (variant, "a general rotor has no variants")})  # fmt: skip
        for flag, given in (("--f-min", f_min), ("--f-max", f_max)):
            if given is None:
                fail(f"{flag}: give the speed range of a general rotor (e.g. 6000rpm); its "
                     "default comes from the paper rotor's continuations")  # fmt: skip
    p = g if is_general(g) else load(rotor, bearing)
    if is_general(p):
        name, pv = "structure", p
    else:
        (name,) = variants(p, [variant or "empty"])
        if not isinstance(p, Dimensional):
            fail("hysteresis needs a [dimensional] rotor (SI units)")
        pv = p.variant(name)
    with checking():
        lo, hi, r = _hz(f_min, "--f-min"), _hz(f_max, "--f-max"), parse_rate(rate, name="--rate")
        if not r > 0:
            raise ParameterError(f"--rate must be > 0, got {rate!r}")
        if lo is None or hi is None:
            with interruptible(None):  # Ctrl-C here: nothing computed yet, exit 130
                d_lo, d_hi = default_range(pv)
            lo = d_lo if lo is None else lo
            hi = d_hi if hi is None else hi
        if not hi > lo:
            raise ParameterError(f"--f-max must be above --f-min ({hi:.6g} <= {lo:.6g} Hz)")
    o = Output(out, fmt)
    interrupted = _run(pv, name, lo, hi, r, hold, rtol, o, branches)
    o.report()
    if interrupted:
        raise typer.Exit(EXIT_INTERRUPTED)


def _run(pv, name: str, lo: float, hi: float, r: float, hold: float, rtol: float, o,
         branches: bool | None = None) -> bool:  # fmt: skip
    """One run up and down with its progress, tables, files and figure; whether Ctrl-C came."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from ..analyses.hysteresis import hysteresis

    general = is_general(pv)
    t_end = 2 * (hi - lo) / r + hold
    cols = (TextColumn("{task.description}", markup=False), BarColumn(),
            TextColumn("t = {task.completed:6.2f} / {task.total:.2f} s  {task.fields[speed]}",
                       markup=False), TimeElapsedColumn())  # fmt: skip
    with interruptible(o):
        if general:
            say("the first run of a general rotor compiles its engine (about a minute)")
        with Progress(*cols, console=console) as bar, computing(f"{name}: "):
            task = bar.add_task(f"{name} up and down", total=t_end, speed="")
            h = hysteresis(pv, lo, hi, r, hold=hold, rtol=rtol, label=name, branches=branches,
                           progress=lambda t, f: bar.update(task, completed=t,
                                                            speed=f"{f:7.1f} Hz"),
                           stage=lambda what: say(f"{name}: {what}", con=bar.console))  # fmt: skip
        interrupted = h.status == "interrupted"
        if interrupted:
            say("interrupted: keeping what was computed", style="yellow", con=err)
        say(f"{name}: {h.status}: {h.message}",
            style="green" if h.status == "completed" else "yellow")  # fmt: skip
        for note in h.notes:
            say(note, style="yellow")
        t = table(
            f"Jump speeds of {name}, {lo:.1f}..{hi:.1f} Hz at {r:g} Hz/s",
            ("direction", "predicted [Hz]", "simulated [Hz]", "predicted by"),
        )
        for row in h.rows():
            add_row(t, *row)
        console.print(t)
        if general:
            t = table(f"Jumps per station and disk of {name}",
                      ("envelope", "jump up [Hz]", "jump down [Hz]", "loop [Hz]"))  # fmt: skip
            for key, (jumps, loop) in h.by_measure.items():
                first = {d: next((f"{j.f_hz:.2f} ({j.sweep})" for j in jumps
                                  if j.direction == d), "-") for d in ("up", "down")}  # fmt: skip
                add_row(t, key, first["up"], first["down"],
                        "-" if loop is None else f"{loop.f_low:.1f}-{loop.f_high:.1f}")
            console.print(t)
        o.netcdf(h.to_dataset(), f"hysteresis_{name}.nc")
        for key, br in (("forced", h.forced), ("whirl", h.whirl)):
            if br is not None and br.points:
                o.netcdf(br.to_dataset(), f"branch_{key}_{name}.nc")
        if h.run.sizes.get("revolution", 0):
            o.figure(h.plot(), "hysteresis")
    if not interrupted and not h.run.sizes.get("revolution", 0):
        fail(f"{name}: the run recorded no revolution ({h.message})", EXIT_FAILED)
    return interrupted
