"""The general-rotor halves of ``bifurcation``, ``ns-curve`` and ``liquid``.

A general rotor file (element tables, a ROSS file, ``example:<name>``) continues its imbalance
response (the disks' imbalances of the file) in speed with its LP, PD and NS points
(``bifurcation``), the curve of such a point in speed and an element parameter named by its
path (``ns-curve --param disk.bowl.m``), and scans the liquid-induced instability of its
``[[liquid]]`` fillings (``liquid``). Speeds are in Hz, rpm or rad/s (plain numbers in
``--speed-unit``, Hz by default); the statics use the file's gravity.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import typer

from ..errors import ParameterError
from . import common
from .common import EXIT_FAILED, Output, add_row, console, fail, interruptible, say, table, value
from .linear_commands import criticality_cell
from .structure_commands import GeneralUnits, _imbalances, not_for_general

#: Why the paper's options do not apply to a general rotor.
_NO_VARIANTS = "a general rotor has no variants"
_STATIONS = "a general rotor's stations are in its file"


def _speeds(u: GeneralUnits, lo_text, hi_text) -> tuple[float, float]:
    """(f_min, f_max) in Hz from --speed-min / --speed-max (both required, lo < hi)."""
    for flag, text in (("--speed-min", lo_text), ("--speed-max", hi_text)):
        if text is None:
            fail(f"{flag}: give the speed range of a general rotor (e.g. 6000rpm)")
    lo, hi = u.rad_s(lo_text, "--speed-min"), u.rad_s(hi_text, "--speed-max")
    if not hi > lo:
        fail(f"--speed-max must be above --speed-min ({u.speed(hi)} <= {u.speed(lo)})")
    return lo / (2 * math.pi), hi / (2 * math.pi)


def _at(u: GeneralUnits, f_hz: float) -> str:
    """A rotor speed given in Hz, in the display unit with its unit."""
    return u.speed(2 * math.pi * float(f_hz))


def _forcing(s) -> list:
    """The disks' imbalances of the file (exit 2 when there is none)."""
    imb = _imbalances(s, None)
    if not imb:
        fail("the rotor's disks carry no imbalance (a [[disk]] imbalance = m e in kg m): the "
             "periodic orbit of a balanced rotor is its equilibrium")  # fmt: skip
    return imb


def _branch(s, u: GeneralUnits, lo: float, hi: float, imb, segments: int = 1):
    """The imbalance response continued over lo..hi Hz with a spinner (status line shown)."""
    from ..analyses.branches import continue_periodic

    with console.status("continuing the periodic orbit (the first run compiles its shooting "
                        "engine, about a minute) ..") as st, common.computing():  # fmt: skip
        br = continue_periodic(s, lo, hi, imbalances=imb, gravity=s.gravity, segments=segments,
                               progress=lambda pt: st.update(
                                   f"periodic orbit at {_at(u, pt.param)}"))  # fmt: skip
    say(f"{len(br.points)} points, {br.status}: {br.message}",
        style="green" if br.status == "completed" else "yellow")  # fmt: skip
    return br


def bifurcation_general(s, kw: dict) -> None:
    """``bifurcation`` on a general rotor: the branch, its points, its file and figure."""
    not_for_general(**{"--bearing": (kw["bearing"], _STATIONS),
                       "--variant": (kw["variant"], _NO_VARIANTS),
                       "--length-unit": (kw["length_unit"], "its figures are in µm")})  # fmt: skip
    u = GeneralUnits(kw["speed_unit"])
    lo, hi = _speeds(u, kw["speed_min"], kw["speed_max"])
    imb = _forcing(s)
    o = Output(kw["out"], kw["fmt"], figures=1)
    t = table(f"Bifurcations of the periodic solution, {_at(u, lo)} to {_at(u, hi)}",
              ("kind", "MATCONT", f"speed [{u.display}]", "torus ratio", "|mu| max",
               "criticality (coefficient)"))  # fmt: skip
    with interruptible(o):
        br = _branch(s, u, lo, hi, imb, kw["segments"])
        for b in br.events:  # bifurcations, neutral saddles and user events, as met
            ratio = "-" if b.frequency_ratio is None else f"{b.frequency_ratio:.4f}"
            crit = criticality_cell(b.criticality, b.coefficient, b.coefficient_name)
            add_row(t, b.kind, b.matcont or "-", _at(u, b.param).split()[0], ratio,
                    f"{np.abs(b.multipliers).max():.4f}", crit)  # fmt: skip
        o.netcdf(br.to_dataset(), "branch_structure.nc")
        if br.points:
            o.figure(br.plot(label="structure"), "branches")
    if t.row_count:
        console.print(t)
    else:
        say(f"no bifurcation points between {_at(u, lo)} and {_at(u, hi)}",
            style="yellow")  # fmt: skip
    o.report()
    if not br.points:  # nothing asked for exists
        raise typer.Exit(EXIT_FAILED)


def ns_curve_general(s, kw: dict) -> None:
    """``ns-curve`` on a general rotor: the point's curve in speed and ``--param``."""
    from ..analyses.branches import continue_ns_curve
    from ..continuation import ShootingError
    from ..plots import plot_codim2
    from ..structure.paths import get, paths

    not_for_general(**{"--bearing": (kw["bearing"], _STATIONS),
                       "--variant": (kw["variant"], _NO_VARIANTS),
                       "--second": (kw["second"] != "sigma" or None,
                                    "name an element parameter with --param")})  # fmt: skip
    path = kw["param"]
    if path is None:
        fail("--param: name the element parameter of the curve (e.g. film.0.C, disk.n2.m; "
             "`liquidrotor.structure.paths(rotor)` lists them)")  # fmt: skip
    with common.checking("--param: "):
        if path not in paths(s):
            get(s, path)  # the unknown path, with the closest
        v0 = float(get(s, path))
    if not v0 > 0:
        fail(f"--param {path} is {v0!r}; a curve needs a value > 0")
    u = GeneralUnits(kw["speed_unit"])
    lo, hi = _speeds(u, kw["speed_min"], kw["speed_max"])
    imb, kind, factor = _forcing(s), kw["kind"], kw["factor"]
    o = Output(kw["out"], kw["fmt"], figures=1)
    with interruptible(o):
        br = _branch(s, u, lo, hi, imb)
        pts = [b for b in br.bifurcations if kind in ("first", b.kind)]
        found = ", ".join(f"{b.kind} at {_at(u, b.param)}" for b in br.bifurcations)
        if not pts:
            fail(f"no {kind} point on the branch over {_at(u, lo)} to {_at(u, hi)} "
                 f"(found: {found or 'none'})", EXIT_FAILED)  # fmt: skip
        say(f"continuing the {pts[0].kind} point at {_at(u, pts[0].param)} in (speed, "
            f"{path}); points on the branch: {found}")  # fmt: skip
        with console.status(f"the {pts[0].kind} curve ..."), common.computing():
            try:
                curve = continue_ns_curve(s, lo, hi, parameter=path, imbalances=imb,
                                          kind=pts[0].kind, branch=br, gravity=s.gravity,
                                          parameter_range=(v0 / factor, v0 * factor),
                                          max_points=kw["points"])  # fmt: skip
            except ShootingError as exc:
                fail(f"no curve: {exc}", EXIT_FAILED)
        unit = curve.attrs.get("parameter_units", "")
        say(f"{curve.kind} curve, {len(curve.l1)} points; {curve.message}")
        for ev in curve.events:
            say(f"   {ev[0]} at {_at(u, ev[1])}, {path} = {ev[2]:.5g} {unit}")
        o.netcdf(curve.to_dataset(), "curve_structure.nc")
        o.figure(plot_codim2(curve, label="structure"), "curves")
    o.report()


def general_or_none(path):
    """The general rotor a path holds (``example:<name>`` or element tables), else None."""
    from .common import load

    if str(path).startswith("example:"):
        return load(path, general=True)
    import tomllib

    from .structure_commands import is_general

    try:
        tables = tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
        return None  # the caller reads it as what it says it is, and reports why not
    if isinstance(tables.get("liquid"), dict) or "liquid_dimensionless" in tables:
        return None  # a liquid file ([liquid]; a rotor's fillings are [[liquid]] tables)
    p = load(Path(path), general=True)  # a rotor file: its own errors are the message (exit 2)
    return p if is_general(p) else None


def liquid_general(s, kw: dict) -> None:
    """``liquid`` on a general rotor: the scans of its ``[[liquid]]`` and ring fillings."""
    from ..analyses.liquid import continuum_stability, ring_stability

    why = "a general rotor carries its fillings ([[liquid]] at its disks)"
    not_for_general(**{"ROTOR": (kw["rotor"], why + "; give its file alone"),
                       "--variant": (kw["variant"], "the ring of a general rotor is in its file"),
                       "--factor": (kw["factor"], "no ring is fitted for a general rotor"),
                       "--evaluations": (kw["evaluations"],
                                         "no ring is fitted for a general rotor")})  # fmt: skip
    if not s.liquids and not s.rings:
        fail("the rotor has no liquid: add a [[liquid]] table (a filling at a disk's node)")
    for flag in ("--f-min", "--f-max"):
        if kw[flag.strip("-").replace("-", "_")] is None:
            fail(f"{flag}: give the speed range of a general rotor (e.g. 6000rpm)")
    from .liquid_commands import _hz

    with common.checking():
        lo, hi = _hz(kw["f_min"], "--f-min"), _hz(kw["f_max"], "--f-max")
        if not hi > lo:
            raise ParameterError(f"--f-max must be above --f-min ({hi:.6g} <= {lo:.6g} Hz)")
    n, floor = kw["n"], kw["min_growth"]
    o = Output(kw["out"], figures=2)
    t = table(f"Unstable bands [Hz] (growth > {floor:g} per radian)", ("model", "bands"))
    with interruptible(o), common.computing():
        scans = {}
        if s.liquids:
            with console.status("the continuum of the liquid fillings ..."):
                scans["continuum"] = continuum_stability(s, None, lo, hi, n, min_growth=floor,
                                                         gravity=s.gravity,
                                                         model=value(kw["model"]))  # fmt: skip
        if s.rings:
            scans["ring"] = ring_stability(s, None, lo, hi, n, min_growth=floor,
                                           gravity=s.gravity)  # fmt: skip
        for key, r in scans.items():
            add_row(t, r.model, ", ".join(f"{a:.1f}-{b:.1f}" for a, b in r.bands) or "stable")
            if r.status != "ok":
                say(f"{key}: {r.message}", style="yellow")
        if "continuum" in scans:
            o.netcdf(scans["continuum"].to_dataset(), "continuum.nc")
        if "ring" in scans:
            o.netcdf(scans["ring"].to_dataset(), "ring.nc")
        for key, r in scans.items():
            o.figure(r.plot(label=key), f"stability_{key}")
    console.print(t)
    o.report()
