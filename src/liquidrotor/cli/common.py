"""Shared pieces of the command line: consoles, exit codes, options, units and outputs.

Conventions of every command:

* results go to stdout, errors and warnings to stderr; messages are printed as text (never as
  rich markup), so ``[dimensional]`` or ``"[/x]"`` in a file name print as they are;
* exit code 2 for bad usage or input (an unknown option value, a rotor file that does not
  load, an unwritable ``--out``), 1 for a computation that failed, 130 for Ctrl-C;
* every input is checked, then the output folder is prepared
  (:func:`liquidrotor.io.prepare_output_dir`), then the computation starts;
* only files that were completely written are reported as written.
"""

from __future__ import annotations

import enum
import math
import re
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, NoReturn

import typer
from rich.console import Console
from rich.table import Table
from rich.text import Text

from ..bearings import CHOICES
from ..errors import OutputWriteError, ParameterError
from ..io import prepare_output_dir, write_csv, write_netcdf
from ..model.parameters import VARIANTS
from ..units import (
    LENGTH_UNITS,
    SPEED_UNITS,
    Scales,
    number,
    parse_speed,
    rotor_scales,
    speed_to_omega_bar,
)

#: Width of tables written to a file or pipe (a terminal gives its own): rich's default of 80
#: columns cut the bifurcation table's words ("supercri…", "equivale…").
PIPE_WIDTH = 140
console = Console(highlight=False, soft_wrap=True,
                  width=None if sys.stdout.isatty() else PIPE_WIDTH)  # fmt: skip
err = Console(stderr=True, highlight=False, soft_wrap=True)

EXIT_FAILED = 1
EXIT_INPUT = 2
EXIT_INTERRUPTED = 130


def _enum(name: str, values) -> type[enum.Enum]:
    return enum.Enum(name, {v: v for v in values}, type=str)


BearingName = _enum("BearingName", CHOICES)
VariantName = _enum("VariantName", VARIANTS)
SpeedUnit = _enum("SpeedUnit", SPEED_UNITS)
LengthUnit = _enum("LengthUnit", LENGTH_UNITS)
FigureFormat = _enum("FigureFormat", ("png", "pdf", "svg"))


def value(x):
    """The plain value of an option (an Enum member's value, or the value itself)."""
    return x.value if isinstance(x, enum.Enum) else x


# ------------------------------------------------------------------ messages
def say(text, style: str | None = None, con: Console | None = None) -> None:
    """Print text as text (no markup), optionally styled."""
    (con or console).print(Text(str(text), style=style or ""))


def warn(text) -> None:
    err.print(Text("warning: ", style="yellow") + Text(str(text)))


def fail(text, code: int = EXIT_INPUT) -> NoReturn:
    """Print ``error: text`` on stderr and exit with ``code``."""
    err.print(Text("error: ", style="bold red") + Text(str(text)))
    raise typer.Exit(code)


@contextmanager
def checking(what: str = "") -> Iterator[None]:
    """Input stage: any refusal of the input exits with code 2."""
    try:
        yield
    except (ValueError, TypeError, OSError, RecursionError, ArithmeticError) as exc:
        fail(f"{what}{exc}", EXIT_INPUT)


@contextmanager
def computing(what: str = "") -> Iterator[None]:
    """Computation stage: refused input exits with 2, a failed computation with 1."""
    try:
        yield
    except typer.Exit:  # a RuntimeError to click: an exit already decided and reported
        raise
    except ParameterError as exc:
        fail(f"{what}{exc}", EXIT_INPUT)
    except (RuntimeError, ValueError, ArithmeticError, OSError) as exc:
        fail(f"{what}{type(exc).__name__}: {exc}", EXIT_FAILED)


def table(title: str, columns) -> Table:
    """A rich table whose title and headers are text (no markup)."""
    t = Table(title=Text(title))
    for c in columns:
        t.add_column(Text(str(c)))
    return t


def add_row(t: Table, *cells) -> None:
    t.add_row(*(Text(str(c)) for c in cells))


# ------------------------------------------------------------------ options
RotorArg = Annotated[
    Path | None, typer.Argument(help="Rotor TOML file (or example:<name>, see `liquidrotor "
                                "example`); the built-in default rotor if omitted.")
]
VariantOpt = Annotated[
    list[VariantName] | None,
    typer.Option("--variant", "-v", help="Variant (repeatable; default all of the rotor's)."),
]
OutOpt = Annotated[Path, typer.Option("--out", "-o", help="Output folder (created if missing).")]
BearingOpt = Annotated[
    BearingName | None,
    typer.Option(
        "--bearing",
        help="Bearing model: short (closed form), finite (eq. 5b, Guembel, fast table), "
        "finite-reynolds (eq. 5b, Swift-Stieber condition) or rigid; default the rotor file's "
        "([bearing] table, short if absent).",
    ),
]
SpeedUnitOpt = Annotated[
    SpeedUnit | None,
    typer.Option(
        "--speed-unit",
        case_sensitive=False,
        help="Unit of speeds given without a suffix and of tables and figures (a suffix such "
        "as 300Hz or 18000rpm always wins).",
    ),
]
LengthUnitOpt = Annotated[
    LengthUnit | None,
    typer.Option("--length-unit", case_sensitive=False, help="Length unit of tables and "
                 "figures (C: clearances; default um with an SI speed unit, C with omega_bar)."),
]  # fmt: skip
FormatOpt = Annotated[FigureFormat, typer.Option("--format", help="File format of the figures.")]


def above(bound: float, upper: float | None = None):
    """An option callback: the value must be > ``bound`` (and < ``upper``), else usage error 2."""

    def check(v):
        if v is not None and not (v > bound and (upper is None or v < upper)):
            span = f"> {bound:g}" + ("" if upper is None else f" and < {upper:g}")
            raise typer.BadParameter(f"must be {span}, got {v!r}")
        return v

    return check


def seconds(text, name: str) -> float:
    """A time option's value in s: a number of seconds or a time with a unit (1s, 500ms, 2min).

    Raises ``typer.Exit(2)`` with one ``error:`` line naming the option for anything else.
    """
    from ..units import Q_, is_quantity

    try:
        t = float(text)
    except ValueError:
        try:
            q = Q_(str(text).strip())
            t = float(q.to("s").magnitude) if is_quantity(q) else float(q)
        except Exception:  # pint's parser raises many kinds; all mean "not a time"
            t = None
    if t is None or not math.isfinite(t):
        fail(f"{name} must be a time in s (70, 1s, 500ms, 2min), got {text!r}")
    return t


def sized(name: str, n, **bounds) -> int:
    """A size option checked before anything is allocated (exit 2 naming it, with the estimate).

    ``bounds`` are those of :func:`liquidrotor.limits.check_size`; without them the option is a
    speed scan's number of points (:func:`liquidrotor.limits.check_scan`).
    """
    from ..limits import check_scan, check_size

    with checking():
        return check_size(name, n, **bounds) if bounds else check_scan(name, n)


def speed_help(what: str, default: str) -> str:
    return f"{what}: a number in --speed-unit or with a unit (300Hz, 18000rpm); default {default}."


# ------------------------------------------------------------------ rotor and units
def load(path: Path | None, bearing=None, general: bool = False):
    """The rotor of the file (or the default rotor), with ``--bearing`` applied; exit 2 if bad.

    ``example:<name>`` names a shipped example rotor. A general rotor (element tables or a
    ROSS file) is returned only with ``general``; otherwise the command refuses it (exit 2).
    """
    from ..bearings import choose_bearing
    from ..io import load_rotor
    from ..model import presets

    if path is not None and str(path).startswith("example:"):
        with checking():
            path = presets.example_toml(str(path)[len("example:"):])
    if path is not None and not path.exists() and _looks_like_unit(str(path)):
        fail(f"rotor file not found: {path}; {str(path)!r} looks like a unit: write a number "
             f"and its unit together (300{path}, not 300 {path})")
    try:
        p = presets.paper() if path is None else load_rotor(path)
    except Exception as exc:  # any failure to read a user's file is an input error
        fail(exc if isinstance(exc, ParameterError | FileNotFoundError) else
             f"cannot read rotor file {path}: {type(exc).__name__}: {exc}")  # fmt: skip
    if not hasattr(p, "is_filled"):  # a general rotor (liquidrotor.structure.Structure)
        if not general:
            fail(f"{_command()} cannot take a general rotor yet ({path} holds element tables "
                 "or a ROSS model): it runs on the paper's Laval rotor ([dimensional] or "
                 "[dimensionless]) only; general rotors run through modes, campbell, "
                 "stability, unbalance, equilibrium, coefficients, draw, runup, bifurcation, "
                 "ns-curve, hysteresis and liquid")
        return p
    if bearing is None:
        return p
    with checking(f"--bearing {value(bearing)}: "):
        return p.replace(bearing=choose_bearing(value(bearing), like=p.bearing))


def _command() -> str:
    """The running command's name ("liquidrotor hysteresis"), for messages."""
    try:
        from typer._click.globals import get_current_context
    except ImportError:  # a typer that uses click itself
        from click import get_current_context
    ctx = get_current_context(silent=True)
    return ctx.command_path if ctx is not None else "this command"


def _looks_like_unit(text: str) -> bool:
    """Whether a missing rotor file's name is a unit (``--f0 300 Hz`` left "Hz" positional)."""
    from ..units import ureg

    if text in ("rad/s", "rpm/s", "Hz/s", "rad/s**2"):
        return True
    if any(c in text for c in "./\\") or len(text) > 12:
        return False
    try:
        ureg.Unit(text)
    except Exception:  # pint's parser raises many kinds; all mean "not a unit"
        return False
    return True


def variants(rotor, names) -> list[str]:
    """The variants asked for (default every variant of the rotor), checked against it."""
    names = [value(n) for n in names] if names else (
        list(VARIANTS) if rotor.is_filled else ["empty"])  # fmt: skip
    for n in names:
        if n != "empty" and not rotor.is_filled:
            fail(f"variant {n!r} needs a filled rotor (m_R > 0)")
    return names


#: Display units of speeds typed with a suffix (pint's unit names), for :class:`Units`.
_SUFFIX_UNITS = {"hertz": "Hz", "revolutions_per_minute": "rpm", "radian / second": "rad/s"}


class Units:
    """A command's units: how plain numbers in speed options are read, and how results show.

    Results show in ``--speed-unit``; without it, in the unit of the first speed the user
    typed with a suffix (``--at 24000rpm`` shows rpm), else in ``default_speed``.
    """

    def __init__(self, rotor, speed_unit=None, length_unit=None, default_speed="omega_bar"):
        self.C, self.g = rotor_scales(rotor)
        self.explicit = speed_unit is not None
        self.speed_unit = value(speed_unit) or default_speed
        self.length_unit = value(length_unit)
        self.display = self.speed_unit
        self._scales = None
        self.scales  # noqa: B018 (checks the units now: exit 2 before anything else)

    @property
    def scales(self) -> Scales:
        """The display units of tables, summary lines and figures."""
        if self._scales is None or self._scales.speed_unit != self.display:
            si = self.display != "omega_bar"
            length = self.length_unit or ("um" if si else "C")
            with checking():
                if self.C is None and (si or length != "C"):
                    raise ParameterError(
                        "a Dimensionless rotor has no clearance: use --speed-unit omega_bar and "
                        "--length-unit C"
                    )
                self._scales = Scales(self.C, self.g, self.display, length)
        return self._scales

    @property
    def figures(self) -> Scales:
        """The units of figures: one default for every figure of a run, Hz and µm when the
        rotor has a clearance (omega_bar stays on a secondary axis where a figure has one);
        --speed-unit / --length-unit, or the unit of a suffixed speed, decide when given."""
        if self.explicit or self.display != "omega_bar" or self.C is None:
            speed = self.display
        else:
            speed = "Hz"
        length = self.length_unit or ("C" if speed == "omega_bar" else "um")
        return Scales(self.C, self.g, speed, length)

    def omega_bar(self, text, name: str, default=None) -> float:
        """The omega_bar of a speed option's text (``default`` when the option is absent)."""
        if text is None:
            return default
        with checking():
            q = parse_speed(str(text), default=self.speed_unit, name=name)
            w = speed_to_omega_bar(q, self.C, self.g, name)
            if not w > 0:
                raise ParameterError(f"{name} must be a speed > 0, got {text!r}")
        if not self.explicit and self.display == "omega_bar" and hasattr(q, "units"):
            self.display = _SUFFIX_UNITS.get(str(q.units), "rad/s" if "radian" in str(
                q.units) else "Hz")  # fmt: skip
        return float(w)


def speed_cell(sc: Scales, omega_bar: float) -> str:
    """A speed in the display unit, omega_bar beside it: "n = 24000 rpm (ω̄ = 2.537)"."""
    text = sc.speed_text(omega_bar)
    return text if sc.speed_unit == "omega_bar" else f"{text} (ω̄ = {number(omega_bar)})"


_NUM = r"(\d+(?:\.\d+)?(?:e[-+]?\d+)?)"
_OMEGA_BAR = re.compile(rf"omega_bar {_NUM}(?:\.\.{_NUM})?")


def in_units(text: str, sc: Scales) -> str:
    """A result's message with its speeds ("omega_bar 2.65") in the display unit first.

    "onset of instability at omega_bar 2.65" reads "... at n = 25088 rpm (ω̄ 2.65)" with
    rpm; in omega_bar the text is unchanged.
    """
    if sc.speed_unit == "omega_bar":
        return str(text)
    unit = " " + {"Hz": "Hz", "rpm": "rpm", "rad/s": "rad/s"}[sc.speed_unit]

    def sub(m: re.Match) -> str:
        ends = [g for g in m.groups() if g is not None]
        shown = "..".join(number(float(sc.speed(float(e)))) for e in ends)
        return f"{shown}{unit} (ω̄ {m.group(0)[len('omega_bar '):]})"

    return _OMEGA_BAR.sub(sub, str(text))


def start(rotor_path, bearing, variant, speed_unit=None, length_unit=None, **units_kw):
    """The prologue of a rotor command: (rotor, variant names, units), every input checked."""
    p = load(rotor_path, bearing)
    return p, variants(p, variant), Units(p, speed_unit, length_unit, **units_kw)


# ------------------------------------------------------------------ outputs
#: Room a figure needs at most, by format (150-dpi views of this package: 60-300 kB as PNG).
FIGURE_BYTES = {"png": 500_000, "pdf": 800_000, "svg": 3_000_000}
#: Room every command needs besides its estimate (tables, reports, small result files).
OUTPUT_FLOOR = 1_000_000


class Output:
    """An output folder checked before the computation; it records what was written.

    The room checked for is ``expected_bytes`` (the data) plus ``figures`` times
    :data:`FIGURE_BYTES` of the format plus :data:`OUTPUT_FLOOR`. Raises ``typer.Exit(2)`` when
    the folder cannot take the results (a file, not writable, too little space), and
    ``typer.Exit(1)`` with the file and the reason when a write fails anyway (nothing
    half-written is left).
    """

    def __init__(self, path: Path, fmt=FigureFormat.png, expected_bytes: int = 0,
                 figures: int = 4):  # fmt: skip
        self.fmt = value(fmt)
        need = int(expected_bytes) + figures * FIGURE_BYTES.get(self.fmt, 500_000) + OUTPUT_FLOOR
        with checking("--out: "):
            self.path = prepare_output_dir(path, need)
        self.written: list[str] = []

    def _write(self, name: str, write, *args) -> None:
        try:
            write(*args)
        except OSError as exc:  # OutputWriteError names the file; a figure's OSError does not
            why = exc if isinstance(exc, OutputWriteError) else (
                f"could not write {self.path / name}: {exc.strerror or exc}")
            self.report()
            fail(why, EXIT_FAILED)
        self.written.append(name)

    def netcdf(self, ds, name: str) -> None:
        self._write(name, write_netcdf, ds, self.path / name)

    def csv(self, name: str, header, rows) -> None:
        self._write(name, write_csv, self.path / name, header, rows)

    def figure(self, fig, stem: str) -> None:
        from ..plots import save_figure

        name = f"{stem}.{self.fmt}"
        self._write(name, save_figure, fig, self.path / name)

    def report(self) -> None:
        if self.written:
            say(f"written to {self.path}: " + ", ".join(self.written))
        else:
            say(f"nothing written to {self.path}")


@contextmanager
def interruptible(out: Output | None) -> Iterator[None]:
    """Ctrl-C: say what was completely written (nothing half-written is left) and exit 130."""
    try:
        yield
    except KeyboardInterrupt:
        err.print(Text("interrupted", style="yellow"))
        if out is not None:
            out.report()
        raise typer.Exit(EXIT_INTERRUPTED) from None
