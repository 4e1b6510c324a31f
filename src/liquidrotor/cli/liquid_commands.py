"""``liquidrotor liquid``: the liquid from its physical data, ring fitted and charted.

Given a general rotor file (element tables with ``[[liquid]]`` fillings, or ``example:<name>``)
in place of the liquid file, it scans the stability of that rotor with its fillings instead
(:func:`~.general_nonlinear.liquid_general`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import ParameterError
from ..model.parameters import Dimensional
from ..units import speed_to_hz
from .app import app
from .common import (
    OutOpt,
    Output,
    RotorArg,
    _enum,
    add_row,
    checking,
    computing,
    console,
    fail,
    interruptible,
    load,
    say,
    sized,
    table,
    value,
)

Spring = _enum("Spring", ("speed_squared", "constant"))
LiquidModelName = _enum("LiquidModelName", ("auto", "inviscid", "viscous"))


def _hz(text: str | None, name: str) -> float | None:
    """A speed option in Hz: plain numbers are Hz, suffixes convert (18000rpm)."""
    from ..units import parse_speed

    if text is None:
        return None
    q = parse_speed(text, default="Hz", name=name)
    if not hasattr(q, "to"):
        raise ParameterError(f"{name} takes Hz, rpm or rad/s, got {text!r}")
    return speed_to_hz(q, name)


@app.command()
def liquid(
    fill_file: Annotated[Path, typer.Argument(help="Liquid TOML file ([liquid] table, SI), or "
                                              "a general rotor file with [[liquid]] "
                                              "fillings.")],
    rotor: RotorArg = None,
    f_min: Annotated[str | None, typer.Option(
        help="Lowest speed: Hz, or with a unit (600rpm).")] = None,
    f_max: Annotated[str | None, typer.Option(
        help="Highest speed: Hz, or with a unit (90000rpm).")] = None,
    variant: Annotated[Spring | None, typer.Option(
        help="Ring spring: speed_squared (k_R2 omega^2, default) or constant.")] = None,
    factor: Annotated[list[float] | None, typer.Option(
        "--factor", help="Shaft-stiffness factors of the fitting rotors (repeat).")] = None,
    n: Annotated[int, typer.Option(min=2, help="Scan points.")] = 80,
    model: Annotated[LiquidModelName, typer.Option(
        "--model", help="A general rotor's continuum: potential flow (inviscid), linearised "
        "Navier-Stokes (viscous), or by the viscosity (auto).")] = "auto",
    min_growth: Annotated[float, typer.Option(
        help="Growth per radian of rotation counted as unstable.")] = 1e-3,
    evaluations: Annotated[int | None, typer.Option(
        min=60, help="Budget of the fit's evaluations (>= 60; default 400).")] = None,
    out: OutOpt = Path("results/liquid"),
) -> None:  # fmt: skip
    """The liquid from its physical data: ring fitted to the continuous model, charts, report."""
    from ..analyses.ring_fit import MAX_EVALUATIONS
    from ..io import load_fill
    from ..model.fill import LiquidFill
    from ..studies.liquid import liquid_outputs
    from .general_nonlinear import general_or_none, liquid_general

    n = sized("--n", n)
    general = general_or_none(fill_file)
    if general is not None:
        return liquid_general(general, locals())
    if value(model) != "auto":
        fail("--model applies to a general rotor's fillings; the paper's liquid is scanned "
             "with both models")  # fmt: skip
    evaluations = sized("--evaluations", 400 if evaluations is None else evaluations,
                        minimum=60, maximum=MAX_EVALUATIONS)  # fmt: skip
    p = load(rotor)
    with checking():
        fill = load_fill(fill_file)
        if not isinstance(fill, LiquidFill):
            raise ParameterError(f"{fill_file}: needs a [liquid] table in SI units")
        if not isinstance(p, Dimensional):
            raise ParameterError("the rotor must be given in SI units ([dimensional])")
        lo, hi = _hz(f_min, "--f-min"), _hz(f_max, "--f-max")
    o = Output(out)
    with interruptible(o), computing():
        res = liquid_outputs(
            p, fill, o.path, f_min=lo, f_max=hi, variant=value(variant) or "speed_squared",
            stiffness_factors=tuple(factor or (0.7, 1.0, 1.4)), n=n, min_growth=min_growth,
            max_evaluations=evaluations,
        )  # fmt: skip
    t = table(f"Unstable bands [Hz] (growth > {min_growth:g} per radian)",
              ("model", "supports", "bands"))  # fmt: skip
    for (model, sup), r in res["scans"].items():
        add_row(t, model, sup, ", ".join(f"{a:.0f}-{b:.0f}" for a, b in r.bands) or "stable")
    console.print(t)
    fit = res["fit"]
    say(f"fit: {fit.status} - {fit.message}")
    say(f"written to {o.path}: " + ", ".join(f.name for f in res["files"].values()))
