"""General (finite-element) rotors on the command line: ``modes``, ``stability``,
``equilibrium``, ``draw``, ``example``, and the general-rotor halves of ``campbell``,
``unbalance``, ``coefficients`` and ``runup``.

A general rotor is a file of element tables (our TOML form, ``[[shaft]]``, ``[[disk]]``,
``[[bearing]]``, ``[[film]]`` ...), a ROSS rotor file, or a shipped example
(``example:friswell``). Its speeds are in Hz, rpm or rad/s (plain numbers in ``--speed-unit``,
Hz by default; it has no single clearance, so no omega_bar); results show in ``--speed-unit``
or in the unit of the first speed typed with a suffix. Film stations are linearised at each
speed's static equilibrium under the file's gravity.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from ..errors import ParameterError
from ..units import number
from .app import app
from .common import (
    EXIT_FAILED,
    FormatOpt,
    OutOpt,
    Output,
    RotorArg,
    SpeedUnitOpt,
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

#: Symbols and frequency units of the display units.
_FREQ = {"Hz": ("Hz", 1.0), "rpm": ("cpm", 60.0), "rad/s": ("rad/s", 2.0 * math.pi)}
_PER_RAD_S = {"Hz": 1.0 / (2.0 * math.pi), "rpm": 30.0 / math.pi, "rad/s": 1.0}
_SUFFIX = {"hertz": "Hz", "revolutions_per_minute": "rpm"}


def is_general(rotor) -> bool:
    """Whether a loaded rotor is a general (element) rotor."""
    from ..structure import Structure

    return isinstance(rotor, Structure)


def not_for_general(**given) -> None:
    """Refuse options of the paper's rotor given for a general one (exit 2 naming the first)."""
    for flag, (v, why) in given.items():
        if v not in (None, False, [], ()):
            fail(f"{flag} applies to the paper's rotor only: {why}")


class GeneralUnits:
    """Speeds of a general rotor: read in rad/s, shown in the user's unit (Hz by default)."""

    def __init__(self, speed_unit=None) -> None:
        unit = value(speed_unit)
        if unit == "omega_bar":
            fail("--speed-unit omega_bar: a general rotor has no single clearance to scale "
                 "speeds with; use Hz, rpm or rad/s")  # fmt: skip
        self.explicit = unit is not None
        self.unit = unit or "Hz"
        self.display = self.unit
        self._suffixed = False

    def rad_s(self, text, name: str, default=None, zero: bool = False) -> float:
        """A speed option in rad/s (``default`` when absent); > 0 (>= 0 with ``zero``)."""
        from ..units import parse_speed, speed_to_hz

        if text is None:
            return default
        with checking():
            q = parse_speed(str(text), default=self.unit, name=name)
            if not hasattr(q, "units"):
                raise ParameterError(f"{name} takes Hz, rpm or rad/s, got {text!r}")
            w = 2.0 * math.pi * float(speed_to_hz(q, name))
            if not (w >= 0.0 if zero else w > 0.0):
                raise ParameterError(f"{name} must be a speed > 0, got {text!r}")
        if not self.explicit and not self._suffixed and not _plain(text):
            u = str(q.units)
            self.display = _SUFFIX.get(u, "rad/s" if "radian" in u else "Hz")
            self._suffixed = True
        return w

    def speed(self, w: float) -> str:
        """A speed (rad/s) in the display unit with its unit."""
        return f"{number(w * _PER_RAD_S[self.display])} {self.display}"

    def frequency(self, f_hz) -> str:
        """A frequency (Hz) in the display unit's frequency unit (cpm for rpm)."""
        unit, k = _FREQ[self.display]
        return f"{number(float(f_hz) * k)} {unit}"

    @property
    def frequency_unit(self) -> str:
        """The frequency unit of tables (Hz, cpm, rad/s)."""
        return _FREQ[self.display][0]

    def range(self, lo_text, hi_text, s, n: int) -> np.ndarray:
        """n speeds (rad/s) from --speed-min to --speed-max (both checked, lo < hi)."""
        if hi_text is None:
            fail("--speed-max: give the top speed for a general rotor (e.g. 6000rpm)")
        hi = self.rad_s(hi_text, "--speed-max")
        lo = self.rad_s(lo_text, "--speed-min", default=None, zero=not s.films)
        if lo is None:
            lo = hi / n if s.films else 0.0
        if not hi > lo:
            fail(f"--speed-max must be above --speed-min ({self.speed(hi)} <= {self.speed(lo)})")
        return np.linspace(lo, hi, n)


def _plain(text) -> bool:
    try:
        float(str(text))
    except ValueError:
        return False
    return True


def _gravity(s, given):
    """The gravity of the statics: --gravity, else the file's."""
    return value(given) or s.gravity


GravityOpt = Annotated[
    str | None,
    typer.Option("--gravity", help="Gravity of the statics of a general rotor: across (a "
                 "horizontal rotor), along (a vertical one) or off; default the file's."),
]  # fmt: skip


def _check_gravity(given) -> None:
    from ..structure import GRAVITY

    if given is not None and given not in GRAVITY:
        with checking("--gravity: "):
            from ..errors import check_keys

            check_keys("--gravity", [given], GRAVITY, noun="gravity")


def general(path, command: str):
    """The general rotor of a file (exit 2 with a pointer for the paper's rotor)."""
    p = load(path, general=True)
    if not is_general(p):
        fail(f"{command} takes a general rotor file (element tables or a ROSS file, or "
             "example:friswell); for the paper's rotor use linear, campbell or unbalance")
    return p


# ---------------------------------------------------------------------------- modes
@app.command()
def modes(
    rotor: RotorArg = None,
    speed: Annotated[str, typer.Option(
        "--speed", help="Rotor speed: a number in --speed-unit (Hz by default) or with a unit "
        "(4000rpm).")] = "0",
    n_modes: Annotated[int, typer.Option("--modes", min=1, help="How many modes.")] = 8,
    plot: Annotated[bool, typer.Option("--plot", help="Draw the mode shapes.")] = False,
    gravity: GravityOpt = None,
    speed_unit: SpeedUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/modes"),
) -> None:  # fmt: skip
    """Damped modes of a general rotor at a speed: frequency, log dec, damping ratio, whirl."""
    from ..structure import modes as run

    _check_gravity(gravity)
    s = general(rotor, "modes")
    u = GeneralUnits(speed_unit)
    w = u.rad_s(speed, "--speed", zero=not s.films)
    n_modes = min(n_modes, s.n_dof)
    o = Output(out, fmt, figures=1 if plot else 0)
    with interruptible(o), computing():
        m = run(s, w, n_modes=n_modes, gravity=_gravity(s, gravity))
        t = table(f"damped modes at {u.speed(w)}", ("mode", f"frequency [{u.frequency_unit}]",
                  "log dec", "damping ratio", "whirl"))  # fmt: skip
        for k in range(len(m)):
            add_row(t, k + 1, number(float(m.frequency[k]) * _FREQ[u.display][1], 5),
                    f"{m.log_dec[k]:.4g}", f"{m.damping_ratio[k]:.4g}", m.whirl[k])
        console.print(t)
        say(m.message)
        o.netcdf(m.to_dataset(), "modes.nc")
        if plot and len(m):
            o.figure(m.plot(n=min(4, len(m))), "mode_shapes")
    o.report()


# ------------------------------------------------------------------------ stability
@app.command()
def stability(
    rotor: RotorArg = None,
    speed_min: Annotated[str | None, typer.Option(
        "--speed-min", help="Lowest speed (default the top speed / n).")] = None,
    speed_max: Annotated[str | None, typer.Option(
        "--speed-max", help="Top speed: in --speed-unit (Hz by default) or with a unit.")] = None,
    n: Annotated[int, typer.Option("--n", min=2, help="Speeds of the scan.")] = 20,
    gravity: GravityOpt = None,
    speed_unit: SpeedUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/stability"),
) -> None:  # fmt: skip
    """Onset of instability of a general rotor: the least damped mode's log dec over speed."""
    from ..structure import stability_margin

    _check_gravity(gravity)
    n = sized("--n", n)
    s = general(rotor, "stability")
    u = GeneralUnits(speed_unit)
    w = u.range(speed_min, speed_max, s, n)
    if w[0] <= 0.0:
        w = w[1:]
    o = Output(out, fmt, figures=1)
    with interruptible(o), computing():
        sm = stability_margin(s, w, gravity=_gravity(s, gravity))
        if sm.status == "onset":
            say(f"onset of instability at {u.speed(sm.onset)} (whirl ratio "
                f"{sm.whirl_ratio:.3f})", style="yellow")  # fmt: skip
        elif sm.status == "unstable":
            say(f"unstable from the lowest speed {u.speed(w[0])} (whirl ratio "
                f"{sm.whirl_ratio:.3f})", style="yellow")  # fmt: skip
        else:
            say(f"stable from {u.speed(w[0])} to {u.speed(w[-1])}: smallest log dec "
                f"{sm.log_dec.min():.3g}", style="green")  # fmt: skip
        say(sm.message)
        o.netcdf(sm.to_dataset(), "stability.nc")
        o.figure(sm.plot(), "stability")
    o.report()


# ---------------------------------------------------------------------- equilibrium
@app.command()
def equilibrium(
    rotor: RotorArg = None,
    speed: Annotated[str | None, typer.Option(
        "--speed", help="Rotor speed: in --speed-unit (Hz by default) or with a unit.")] = None,
    gravity: GravityOpt = None,
    speed_unit: SpeedUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/equilibrium"),
) -> None:  # fmt: skip
    """Static equilibrium of a general rotor per film station: position, eps, load, K and C."""
    from ..structure import equilibrium as solve

    _check_gravity(gravity)
    s = general(rotor, "equilibrium")
    if not s.films:
        fail("equilibrium: the rotor has no film station ([[film]]); its linear bearings "
             "have no equilibrium of their own")  # fmt: skip
    if speed is None:
        fail("--speed: give the rotor speed (e.g. 1500rpm)")
    u = GeneralUnits(speed_unit)
    w = u.rad_s(speed, "--speed")
    o = Output(out, fmt, figures=1)
    with interruptible(o), computing():
        eq = solve(s, w, gravity=_gravity(s, gravity))
        _station_table(eq, f"static equilibrium at {u.speed(w)}")
        say(eq.message)
        o.netcdf(eq.to_dataset(), "equilibrium.nc")
        o.figure(eq.plot(), "equilibrium")
    o.report()


def _station_table(eq, title: str) -> None:
    t = table(title, ("station", "x [um]", "y [um]", "eps", "attitude [deg]", "h_min [um]",
                      "load [N]", "K [N/m]", "C [N s/m]"))  # fmt: skip
    from .linear_commands import _matrix

    for i, row in enumerate(eq.table()):
        add_row(t, row["station"], number(row["x_um"]), number(row["y_um"]),
                f"{row['eps']:.4f}", f"{row['attitude_deg']:.2f}", number(row["h_min_um"]),
                number(row["load_N"]), _matrix(eq.K[i]), _matrix(eq.C[i]))
    console.print(t)


# ----------------------------------------------------------------------------- draw
@app.command()
def draw(
    rotor: RotorArg = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/draw"),
) -> None:  # fmt: skip
    """Drawing of a general rotor: shaft sections, disks, bearings, film stations, supports."""
    from ..structure import draw as run

    s = general(rotor, "draw")
    o = Output(out, fmt, figures=1)
    with interruptible(o), computing():
        o.figure(run(s, title=str(rotor)), "rotor")
    say(f"{len(s.node_order)} nodes, {len(s.shaft)} shaft elements, {len(s.disks)} disks, "
        f"{len(s.bearings)} linear bearings, {len(s.films)} film stations")  # fmt: skip
    o.report()


# -------------------------------------------------------------------------- example
@app.command()
def example(
    name: Annotated[str | None, typer.Argument(help="The example's name (omit to list).")] = None,
    path: Annotated[Path | None, typer.Argument(help="TOML file to write it to.")] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:  # fmt: skip
    """List the example general rotors, or write one to a file as a start for your own."""
    from ..model.presets import EXAMPLES, example_toml

    if name is None:
        t = table("example rotors (give example:<name> as a rotor file)", ("name", "rotor"))
        for k, (_, what) in EXAMPLES.items():
            add_row(t, k, what)
        console.print(t)
        return
    with checking():
        src = example_toml(name)
    if path is None:
        path = Path(EXAMPLES[name][0])
    if path.is_dir():
        fail(f"{path} is a folder; give the name of the TOML file to write")
    if path.exists() and not force:
        fail(f"{path} exists: pass --force to overwrite it")
    from ..files import atomic_write

    text = src.read_text(encoding="utf-8")
    try:
        atomic_write(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
    except OSError as exc:
        fail(f"could not write {path}: {exc}", EXIT_FAILED)
    say(f"written: {path}")


# ------------------------------------------------------- general halves of the views
def campbell_general(s, speed_min, speed_max, n, at, threshold, speed_unit, fmt, out,
                     n_modes: int = 6) -> None:
    """``campbell`` on a general rotor: the diagram with log dec, margins at --at speeds."""
    from ..structure import campbell, modes

    u = GeneralUnits(speed_unit)
    w = u.range(speed_min, speed_max, s, n)
    at_w = [u.rad_s(a, "--at") for a in at] if at else []
    o = Output(out, fmt, figures=1)
    t = table(f"least damped mode (log dec threshold {threshold:g}, an option of this run)",
              ("speed", "least damped mode", "log dec", "stable", "vs threshold"))  # fmt: skip
    with interruptible(o), computing():
        cd = campbell(s, w, n_modes=min(n_modes, s.n_dof), gravity=s.gravity)
        say(cd.message, style="green")
        o.netcdf(cd.to_dataset(), "campbell.nc")
        o.figure(cd.plot(orders=(0.5, 1.0)), "campbell")
        for a in at_w:
            m = modes(s, a, gravity=s.gravity)
            k = int(np.argmin(m.log_dec))
            add_row(t, u.speed(a), f"{m.whirl[k]}, {u.frequency(m.frequency[k])} "
                    f"({m.omega_d[k] / a:.3f}x)", f"{m.log_dec[k]:.4g}",
                    "yes" if m.log_dec[k] > -1e-9 else "NO",  # round-off of undamped modes
                    "above" if m.log_dec[k] >= threshold else "below")  # fmt: skip
    if at_w:
        console.print(t)
    o.report()


def _imbalances(s, given):
    from ..structure import Imbalance, disk_imbalances
    from ..units import Q_

    if not given:
        return disk_imbalances(s)
    out = []
    for text in given:
        with checking(f"--imbalance {text}: "):
            node, sep, me = str(text).partition(":")
            if not sep:
                raise ParameterError("write NODE:MASS*ECCENTRICITY, e.g. n2:1e-4 (kg m) or "
                                     "n2:'10 g*mm'")  # fmt: skip
            if node not in s.positions:
                s.dof_index(f"{node}.x")  # the unknown node, with the closest name
            try:
                v = float(me)
            except ValueError:
                v = float(Q_(me).to("kg*m").magnitude)
            out.append(Imbalance(node, v))
    return out


def unbalance_general(s, speed_min, speed_max, n, imbalance, node, speed_unit, fmt,
                      out) -> None:  # fmt: skip
    """``unbalance`` on a general rotor: the response at a node to the imbalances."""
    from ..structure import unbalance_response

    u = GeneralUnits(speed_unit)
    w = u.range(speed_min, speed_max, s, n)
    w = w[w > 0.0]
    imb = _imbalances(s, imbalance)
    if not imb:
        fail("the rotor's disks carry no imbalance: give --imbalance NODE:ME (kg m)")
    node = node or imb[0].node
    if node not in s.positions:
        with checking("--node: "):
            s.dof_index(f"{node}.x")
    o = Output(out, fmt, figures=1)
    with interruptible(o), computing():
        r = unbalance_response(s, w, imb, gravity=s.gravity)
        amp = np.abs(r.major_axis(node))
        k = int(np.argmax(amp))
        say(f"{r.message}; at node {node} the largest amplitude is {number(1e6 * amp[k])} um "
            f"at {u.speed(w[k])}")  # fmt: skip
        o.netcdf(r.to_dataset(), "unbalance.nc")
        o.figure(r.plot(nodes=[node]), "unbalance")
    o.report()


def coefficients_general(s, speed_min, speed_max, n, speed_unit, fmt, out) -> None:
    """``coefficients`` on a general rotor: K and C of every film station against speed."""
    import xarray as xr

    from ..structure import equilibrium as solve

    if not s.films:
        fail("the rotor has no film station ([[film]]): its bearings' coefficients are the "
             "file's own")  # fmt: skip
    u = GeneralUnits(speed_unit)
    w = u.range(speed_min, speed_max, s, n)
    w = w[w > 0.0]
    o = Output(out, fmt, figures=0)
    names = [f"{a}{r}{c}" for a in "kc" for r in "xy" for c in "xy"]
    with interruptible(o), computing():
        eqs, last = [], None
        for x in w:
            last = solve(s, x, gravity=s.gravity, start=None if last is None else last.q)
            eqs.append(last)
        K = np.array([e.K for e in eqs])  # speed x station x 2 x 2
        C = np.array([e.C for e in eqs])
        eps = np.array([e.eps for e in eqs])
        ds = xr.Dataset(
            {"K": (("speed", "station", "row", "col"), K, {"units": "N/m"}),
             "C": (("speed", "station", "row", "col"), C, {"units": "N s/m"}),
             "eps": (("speed", "station"), eps, {"units": "1"})},
            coords={"speed": ("speed", w, {"units": "rad/s"}),
                    "station": list(eqs[0].stations), "row": ["x", "y"], "col": ["x", "y"]},
            attrs={"gravity": s.gravity})  # fmt: skip
        o.netcdf(ds, "coefficients.nc")
        rows = []
        for i, x in enumerate(w):
            for j, tag in enumerate(eqs[0].stations):
                rows.append([x * _PER_RAD_S[u.display], tag, eps[i, j],
                             *K[i, j].ravel(), *C[i, j].ravel()])  # fmt: skip
        o.csv("coefficients.csv", [f"speed_{u.display.replace('/', '_')}", "station", "eps",
                                   *[f"{k}_{'N_m' if k[0] == 'k' else 'Ns_m'}" for k in names]],
              rows)  # fmt: skip
        from .linear_commands import _matrix

        t = table("film coefficients: F = F0 - K d - C d' (x down, y horizontal)",
                  ("speed", "station", "eps", "K [N/m]", "C [N s/m]"))  # fmt: skip
        for i in sorted({0, len(w) // 2, len(w) - 1}):
            for j, tag in enumerate(eqs[0].stations):
                add_row(t, u.speed(w[i]), tag, f"{eps[i, j]:.4f}", _matrix(K[i, j]),
                        _matrix(C[i, j]))
        console.print(t)
    o.report()


def runup_general(s, t_end: float, f0: float, rate: float, rtol: float, fs_out: float, fmt,
                  out) -> None:  # fmt: skip
    """``runup`` on a general rotor: one run, its NetCDF file, envelopes and station orbits."""
    from ..analyses.runup import runup
    from ..plots import plot_station_envelopes, plot_station_orbit
    from ..structure import disk_imbalances

    if not s.films:
        fail("a run-up of a general rotor needs film stations ([[film]]): a rotor on linear "
             "bearings only has no nonlinear dynamics to integrate")  # fmt: skip
    size = int((t_end * fs_out + 1) * (4 * len(s.films) + 2 * len(s.disks) + 2) * 8)
    o = Output(out, fmt, expected_bytes=size, figures=1 + len(s.films))
    imb = disk_imbalances(s)
    with interruptible(o), computing():
        with console.status("run-up of the general rotor (first run compiles its engine, "
                            "about a minute) ..."):  # fmt: skip
            ds = runup(s, t_end, f0, rate, rtol, imbalances=imb, gravity=s.gravity,
                       fs_out=fs_out, label="structure")  # fmt: skip
        status = ds.attrs["status"]
        say(ds.attrs["message"], style="green" if status == "completed" else "yellow")
        o.netcdf(ds, "runup_structure.nc")
        if ds.sizes.get("revolution", 0):
            o.figure(plot_station_envelopes(ds), "envelopes")
        if ds.sizes["t"] > 1:
            for tag in ds["station"].values:
                o.figure(plot_station_orbit(ds, str(tag)), f"orbit_{tag}".replace("@", "_"))
    o.report()
    if status != "completed" and ds.sizes["t"] == 0:
        raise typer.Exit(EXIT_FAILED)
