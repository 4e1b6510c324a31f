"""Units at the edges: speeds and lengths as users give them, Table 1's groups inside.

The package computes in the dimensionless groups of Table 1 (omega_bar = omega sqrt(C/g),
lengths in clearances C) or in plain SI floats. Users think in Hz, rpm, um and N/m: every
public function that takes a speed accepts

* a plain number - omega_bar (the package's historical convention), or
* a pint quantity - ``300 * ureg.Hz``, ``ureg.Quantity(18000, "rpm")``, ``50 * ureg("rad/s")``
  or a dimensionless quantity (omega_bar),

and converts it here with the rotor's clearance and gravity. On the command line the same
forms are strings with a suffix (``300Hz``, ``18000rpm``, ``2.6``), see :func:`parse_speed`.

Hz versus rad/s: pint treats the radian as dimensionless, so it would convert 60 rpm into
2 pi Hz. Here a unit whose root units contain the radian (rad/s, rpm, deg/s) is an angular
speed and a unit without (Hz, kHz, 1/min) counts cycles: 60 rpm = 1 Hz = 2 pi rad/s.

:class:`Scales` turns dimensionless results back into SI for tables and figures (speeds in
Hz, rpm or rad/s, lengths in m, mm or um) and writes the axis labels ("ω̄ [-]",
"x_D [µm]").
"""

from __future__ import annotations

import math
import re
import tokenize
from dataclasses import dataclass

import numpy as np

from .errors import ParameterError, shown

__all__ = [
    "LENGTH_UNITS",
    "OMEGA_BAR_RANGE",
    "Q_",
    "SPEED_UNITS",
    "Scales",
    "check_scalar",
    "hz_to_omega_bar",
    "is_quantity",
    "length_to_m",
    "omega_bar_range",
    "omega_bar_to_hz",
    "omega_bar_to_rad_s",
    "parse_length",
    "parse_rate",
    "parse_speed",
    "rad_s_to_omega_bar",
    "rate_to_hz_s",
    "speed_to_hz",
    "speed_to_omega_bar",
    "ureg",
]


def _registry():
    """pint's application registry; pint is imported here, on first use (it takes ~1 s)."""
    import pint

    return pint.get_application_registry()


class _Registry:
    """``ureg``: stands for pint's application registry, which it loads when first used."""

    def __getattr__(self, name: str):
        return getattr(_registry(), name)

    def __call__(self, *args, **kwargs):
        return _registry()(*args, **kwargs)

    def __repr__(self) -> str:
        return repr(_registry())


class _Quantity:
    """``Q_``: stands for ``ureg.Quantity`` (a call makes one; ``isinstance(q, Q_)`` works)."""

    def __call__(self, *args, **kwargs):
        return _registry().Quantity(*args, **kwargs)

    def __instancecheck__(self, obj) -> bool:
        return isinstance(obj, _registry().Quantity)

    def __getattr__(self, name: str):
        return getattr(_registry().Quantity, name)


#: The unit registry (pint's application registry, so ``pint.Quantity`` works as well),
#: loaded when first used so that importing the package does not import pint.
ureg = _Registry()
#: Shorthand for ``ureg.Quantity``.
Q_ = _Quantity()

#: Speed units of tables and figures: name -> what a number in it means.
SPEED_UNITS = {
    "omega_bar": "dimensionless speed omega sqrt(C/g)",
    "Hz": "revolutions per second",
    "rpm": "revolutions per minute",
    "rad/s": "angular speed",
}
#: Length units of tables and figures: name -> metres per unit (None: the clearance C).
LENGTH_UNITS = {"C": None, "m": 1.0, "mm": 1e-3, "um": 1e-6}
_SPEED_ALIASES = {"hz": "Hz", "rpm": "rpm", "rad/s": "rad/s", "omega_bar": "omega_bar",
                  "ω̄": "omega_bar", "-": "omega_bar", "1": "omega_bar"}  # fmt: skip
_LENGTH_ALIASES = {"c": "C", "m": "m", "mm": "mm", "um": "um", "µm": "um", "μm": "um"}


def hz_to_omega_bar(f_hz: float, C: float, g: float = 9.81) -> float:
    """omega_bar = 2 pi f sqrt(C/g) (Table 1) of a speed f in Hz.

    Parameters
    ----------
    f_hz : float
        Rotor speed in Hz.
    C : float
        Radial bearing clearance, m.
    g : float, optional
        Gravity, m/s^2 (default 9.81).

    Returns
    -------
    float
        The dimensionless speed omega_bar.

    Examples
    --------
    >>> round(hz_to_omega_bar(410.0, C=10e-6), 2)
    2.6
    """
    return 2.0 * math.pi * f_hz * math.sqrt(C / g)


def omega_bar_to_hz(omega_bar: float, C: float, g: float = 9.81) -> float:
    """Speed in Hz of omega_bar.

    Parameters
    ----------
    omega_bar : float
        Dimensionless speed omega sqrt(C/g).
    C : float
        Radial bearing clearance, m.
    g : float, optional
        Gravity, m/s^2 (default 9.81).

    Returns
    -------
    float
        The speed in Hz.

    Examples
    --------
    >>> round(omega_bar_to_hz(2.6, C=10e-6), 1)
    409.9
    """
    return omega_bar / (2.0 * math.pi * math.sqrt(C / g))


def omega_bar_to_rad_s(omega_bar: float, C: float, g: float = 9.81) -> float:
    """Speed in rad/s of omega_bar.

    Parameters
    ----------
    omega_bar : float
        Dimensionless speed omega sqrt(C/g).
    C : float
        Radial bearing clearance, m.
    g : float, optional
        Gravity, m/s^2 (default 9.81).

    Returns
    -------
    float
        The speed in rad/s.

    Examples
    --------
    >>> round(omega_bar_to_rad_s(1.0, C=9.81e-6), 6)
    1000.0
    """
    return omega_bar / math.sqrt(C / g)


def rad_s_to_omega_bar(omega: float, C: float, g: float = 9.81) -> float:
    """omega_bar of a speed in rad/s.

    Parameters
    ----------
    omega : float
        Rotor speed in rad/s.
    C : float
        Radial bearing clearance, m.
    g : float, optional
        Gravity, m/s^2 (default 9.81).

    Returns
    -------
    float
        The dimensionless speed omega_bar.

    Examples
    --------
    >>> round(rad_s_to_omega_bar(1000.0, C=9.81e-6), 6)
    1.0
    """
    return omega * math.sqrt(C / g)


# ----------------------------------------------------------------- quantities in
def is_quantity(value) -> bool:
    """True for a pint quantity (of any registry).

    Parameters
    ----------
    value : object
        Anything.

    Returns
    -------
    bool
        Whether ``value`` has a magnitude and units (duck-typed, so quantities of another
        pint registry count too).

    Examples
    --------
    >>> is_quantity(Q_(3.0, "Hz")), is_quantity(3.0)
    (True, False)
    """
    return hasattr(value, "magnitude") and hasattr(value, "units") and hasattr(value, "to")


def _describe(q) -> str:
    dim = str(q.dimensionality)
    return {"[length]": "a length", "[time]": "a time", "[mass]": "a mass",
            "dimensionless": "dimensionless"}.get(dim, dim)  # fmt: skip


def _angular(q) -> bool:
    """Whether a quantity's unit measures angle per time (rad/s, rpm) rather than cycles (Hz)."""
    _, root = q._REGISTRY.get_root_units(q.units)
    return "radian" in str(root)


def _rad_s(q, name: str, power: int = 1):
    """An angular speed (power 1) or acceleration (power 2) of a quantity, in rad/s^power."""
    dim = "1/[time]" if power == 1 else "1/[time]**2"
    if not q.check(dim):
        what = "a speed (Hz, rpm, rad/s)" if power == 1 else "a speed per time (Hz/s, rpm/s)"
        raise ParameterError(f"{name} must be {what}, got {q:~} ({_describe(q)})")
    si = "rad/s" if power == 1 else "rad/s**2"
    cyc = "Hz" if power == 1 else "Hz/s"
    mag = q.to(si).magnitude if _angular(q) else 2.0 * math.pi * q.to(cyc).magnitude
    return _finite(name, mag)


def _number(name: str, x):
    """A number or an array of numbers as floats (text, None and bools refused), finite."""
    if isinstance(x, str | bytes | bool | np.bool_) or x is None:
        raise ParameterError(f"{name} must be a number, got {x!r}")
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(f"{name} must be a number or numbers, got {x!r}") from None
    return _finite(name, a if a.ndim else float(a))


def _finite(name: str, x, tidy: bool = False):
    a = np.asarray(x, dtype=float)
    if not np.all(np.isfinite(a)):
        raise ParameterError(f"{name} must be finite, got {x!r}")
    if tidy:  # a unit factor's last-digit noise: 10 um -> 1e-05, not 9.999999999999999e-06
        a = np.array([float(f"{v:.15g}") for v in a.ravel()]).reshape(a.shape)
    return float(a) if a.ndim == 0 else a


#: The speeds omega_bar = omega sqrt(C/g) the analyses are valid for. The paper's rotors run
#: at omega_bar 0.5..10; far outside, the film's equilibrium leaves the floats (below 1e-6 the
#: journal sits within 1e-6 clearances of the wall, above 1e6 the speed-squared terms of the
#: ring overflow the matrices).
OMEGA_BAR_RANGE = (1e-6, 1e6)


def _in_speed_range(name: str, w, value):
    a = np.abs(np.asarray(w, dtype=float))
    lo, hi = OMEGA_BAR_RANGE
    if np.any((a > 0.0) & ((a < lo) | (a > hi))):
        raise ParameterError(
            f"{name} = {value!r} lies outside the valid speeds omega_bar {lo:g}..{hi:g} "
            "(omega sqrt(C/g))"
        )
    return w


def check_scalar(value, name: str, *, lo: float | None = None, hi: float | None = None,
                 lo_open: bool = False, hi_open: bool = False, integer: bool = False,
                 unit: str | None = None):  # fmt: skip
    """One scalar option checked: a real, finite number (not a bool), in bounds, converted.

    Parameters
    ----------
    value : int, float, numpy scalar or pint.Quantity
        The option's value. A quantity is converted to ``unit`` (a plain number is taken to
        be in ``unit`` already); without ``unit`` only dimensionless quantities pass.
    name : str
        The option's name, for the messages.
    lo, hi : float, optional
        Bounds (inclusive unless ``lo_open`` / ``hi_open``).
    lo_open, hi_open : bool, optional
        Exclude the bound itself.
    integer : bool, optional
        Require a whole number (an int, or a float without a fractional part) and return an
        int.
    unit : str, optional
        The unit of a plain number (e.g. "Hz", "s"); quantities are converted to it.

    Returns
    -------
    float or int
        The value in ``unit`` (an int when ``integer``).

    Raises
    ------
    ParameterError
        Naming the option: not a real number (text, None, a bool, a complex or an array),
        not finite, too large for a float, not whole, outside the bounds, or a quantity of
        another kind.

    Examples
    --------
    >>> check_scalar(Q_(400, "Hz"), "f0", lo=0.0, unit="Hz")
    400.0
    >>> check_scalar(3, "max_points", lo=1, integer=True)
    3
    >>> try:
    ...     check_scalar(2.5, "max_points", lo=1, integer=True)
    ... except ParameterError as exc:
    ...     print(exc)
    max_points must be a whole number, got 2.5
    """
    if is_quantity(value):
        import pint

        try:
            value = value.to(unit or "").magnitude
        except pint.DimensionalityError:
            want = f"in units of {unit}" if unit else "a plain number"
            raise ParameterError(
                f"{name} must be {want}, got {value:~} ({_describe(value)})"
            ) from None
    if isinstance(value, bool | np.bool_) or not isinstance(
        value, int | float | np.integer | np.floating
    ):
        raise ParameterError(f"{name} must be a real number, got {shown(value)}")
    try:
        v = float(value)
    except OverflowError:
        raise ParameterError(f"{name} = {shown(value)} is too large for a float") from None
    if not math.isfinite(v):
        raise ParameterError(f"{name} must be a finite real number, got {shown(value)}")
    if integer and not v.is_integer():
        raise ParameterError(f"{name} must be a whole number, got {shown(value)}")
    got = shown(value)
    if lo is not None and (v < lo or (lo_open and v == lo)):
        raise ParameterError(f"{name} must be {'>' if lo_open else '>='} {lo:g}, got {got}")
    if hi is not None and (v > hi or (hi_open and v == hi)):
        raise ParameterError(f"{name} must be {'<' if hi_open else '<='} {hi:g}, got {got}")
    return int(v) if integer else v


def speed_to_omega_bar(value, C: float | None, g: float | None = 9.81, name: str = "speed"):
    """omega_bar of a speed given as a number (omega_bar) or a pint quantity.

    Parameters
    ----------
    value : float, array_like or pint.Quantity
        A plain number (or array) is omega_bar; a quantity in Hz, rpm, rad/s (or
        dimensionless, then omega_bar) is converted.
    C, g : float or None
        The rotor's clearance (m) and gravity (m/s^2); None for a dimensionless rotor, which
        accepts only omega_bar.
    name : str
        The argument's name, used in error messages.

    Returns
    -------
    float or numpy.ndarray

    Raises
    ------
    ParameterError
        For a quantity that is not a speed, a non-finite value, a speed outside the valid
        range :data:`OMEGA_BAR_RANGE` (omega_bar 1e-6..1e6; zero and negative values pass
        here, the analyses refuse them), or an SI speed for a rotor without a clearance.

    Examples
    --------
    >>> round(speed_to_omega_bar(410 * ureg.Hz, C=10e-6), 2)
    2.6
    >>> round(speed_to_omega_bar(Q_(24600, "rpm"), C=10e-6), 2)
    2.6
    >>> speed_to_omega_bar(2.6, C=10e-6)
    2.6
    """
    if not is_quantity(value):
        return _in_speed_range(name, _number(name, value), value)
    if value.check("[]"):
        return _in_speed_range(name, _finite(name, value.to("").magnitude), value)
    omega = _rad_s(value, name)
    if C is None:
        raise ParameterError(
            f"{name} = {value:~}: a Dimensionless rotor has no clearance to convert it; give "
            "omega_bar (a plain number) or use a Dimensional rotor"
        )
    return _in_speed_range(name, omega * math.sqrt(C / (g or 9.81)), value)


def speed_to_hz(value, name: str = "speed") -> float:
    """A speed quantity (Hz, rpm, rad/s) in revolutions per second; a plain number is Hz.

    Parameters
    ----------
    value : float, array_like or pint.Quantity
        A speed: a plain number is taken as Hz; rpm counts revolutions (60 rpm = 1 Hz).
    name : str, optional
        The argument's name, used in error messages.

    Returns
    -------
    float or numpy.ndarray
        The speed in Hz.

    Raises
    ------
    ParameterError
        For a quantity that is not a speed, or a non-finite value.

    Examples
    --------
    >>> speed_to_hz(Q_(600, "rpm"))
    10.0
    """
    if not is_quantity(value):
        return _finite(name, value)
    return _finite(name, _rad_s(value, name) / (2.0 * math.pi), tidy=True)


def rate_to_hz_s(value, name: str = "rate"):
    """A speed change per time (Hz/s, rpm/s, rad/s**2 quantity) in Hz/s; a number is Hz/s.

    Parameters
    ----------
    value : float or pint.Quantity
        The rate; rpm/s counts revolutions (60 rpm/s = 1 Hz/s).
    name : str, optional
        The argument's name, used in error messages.

    Returns
    -------
    float
        The rate in Hz/s.

    Raises
    ------
    ParameterError
        For a quantity that is not a speed per time, or a non-finite value.

    Examples
    --------
    >>> rate_to_hz_s(Q_(1200, "rpm/s"))
    20.0
    """
    if not is_quantity(value):
        return _number(name, value)
    return _finite(name, _rad_s(value, name, power=2) / (2.0 * math.pi), tidy=True)


def parse_rate(text: str, default: str = "Hz/s", name: str = "rate") -> float:
    """A speed change per time from text (``"20"`` in ``default``, ``"1200rpm/s"``), in Hz/s.

    Parameters
    ----------
    text : str
        A number with an optional unit of speed per time (Hz/s, rpm/s, rad/s**2).
    default : str, optional
        The unit of a plain number (default "Hz/s").
    name : str, optional
        The option's name, used in error messages.

    Returns
    -------
    float
        The rate in Hz/s.

    Raises
    ------
    ParameterError
        For text that is not a number with a unit of speed per time.

    Examples
    --------
    >>> parse_rate("1200rpm/s")
    20.0
    """
    num, unit = _split(text, name)
    return rate_to_hz_s(Q_(num, _unit(unit or default, name, text)), name)


def rotor_scales(rotor) -> tuple[float | None, float | None]:
    """(C, g) of a rotor: its clearance and gravity, (None, None) for a dimensionless one."""
    C = getattr(rotor, "C", None)
    return (None, None) if C is None else (float(C), float(getattr(rotor, "g", 9.81)))


def omega_bar_range(rotor, lo, hi, names=("omega_min", "omega_max")) -> tuple[float, float]:
    """Both ends of a speed range in omega_bar (numbers pass, quantities are converted).

    A one-line conversion for the edges of the analyses: the ends may be omega_bar numbers
    or pint speeds; the rotor gives C and g.

    Parameters
    ----------
    rotor : Dimensional or Dimensionless
        The rotor whose C and g convert SI speeds (a Dimensionless one accepts omega_bar only).
    lo, hi : float or pint.Quantity
        The ends of the range: omega_bar = omega sqrt(C/g), or speeds in Hz, rpm, rad/s.
    names : tuple of str, optional
        The arguments' names, used in error messages.

    Returns
    -------
    tuple of float
        (lo, hi) in omega_bar.

    Raises
    ------
    ParameterError
        For a quantity that is not a speed, or an SI speed with a Dimensionless rotor.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> lo, hi = omega_bar_range(presets.paper(), 300 * ureg.Hz, 3.0)
    >>> round(lo, 4), hi
    (1.9031, 3.0)
    """
    C, g = rotor_scales(rotor)
    return speed_to_omega_bar(lo, C, g, names[0]), speed_to_omega_bar(hi, C, g, names[1])


def length_to_m(value, name: str = "length", default: str = "m"):
    """A length in metres: a number in ``default`` units, or a pint length.

    Parameters
    ----------
    value : float, array_like or pint.Quantity
        The length.
    name : str, optional
        The argument's name, used in error messages.
    default : str, optional
        Unit of a plain number (default "m").

    Returns
    -------
    float or numpy.ndarray
        The length in m.

    Raises
    ------
    ParameterError
        For a quantity that is not a length, or a non-finite value.

    Examples
    --------
    >>> length_to_m(Q_(5, "um"))
    5e-06
    >>> length_to_m(2.0, default="mm")
    0.002
    """
    if is_quantity(value):
        if not value.check("[length]"):
            raise ParameterError(
                f"{name} must be a length (m, mm, um), got {value:~} ({_describe(value)})"
            )
        return _finite(name, value.to("m").magnitude, tidy=True)
    if default not in ("m", "mm", "um"):
        raise ParameterError(f"{name}: unknown length unit {default!r}; use m, mm or um")
    return _finite(name, np.asarray(value, dtype=float) * LENGTH_UNITS[default], tidy=True)


def to_si(value, unit: str, name: str) -> float:
    """A pint quantity as a float in the SI ``unit`` (a plain number passes unchanged).

    Examples
    --------
    >>> to_si(Q_(10, "um"), "m", "C")
    1e-05
    """
    if not is_quantity(value):
        return value
    import pint

    try:
        return _finite(name, value.to(unit).magnitude, tidy=True)
    except pint.DimensionalityError:
        raise ParameterError(
            f"{name} must be in units of {unit}, got {value:~} ({_describe(value)})"
        ) from None


# ------------------------------------------------------------- command-line text
_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


#: Characters a unit may be written with (names, powers, products, quotients, brackets).
_UNIT_CHARS = re.compile(r"^[\w\sµμ°*/^().+-]*$")
#: A power operator and what must follow it: a small number, not a further power.
_POWER = re.compile(r"\*\*|\^")
_EXPONENT = re.compile(r"\s*\(?\s*[-+]?\d{1,2}(?:\.\d{1,2})?\s*\)?(?!\s*(?:\*\*|\^|[\d.eE]))")
#: Largest power of a base dimension in a unit (rpm/s is 1/[time]^2; nothing needs more).
MAX_UNIT_POWER = 4
#: Longest unit text (``N*s/m**2`` is 8 characters).
MAX_UNIT_TEXT = 40
#: What pint's unit parser raises for text that is not a unit (it has no single error type:
#: an empty factor asserts, a bracket fails the tokenizer, a huge power loses a unit's name).
_UNIT_FAILURES = (AttributeError, ValueError, TypeError, SyntaxError, AssertionError,
                  KeyError, ArithmeticError, RecursionError, tokenize.TokenError)  # fmt: skip


def _split(text: str, name: str) -> tuple[float, str]:
    m = _NUMBER.match(str(text))
    if not m:
        raise ParameterError(f"{name}: {text!r} is not a number with an optional unit")
    value = float(m.group(1))
    if not math.isfinite(value):
        raise ParameterError(f"{name}: the number in {text!r} is too large for a float")
    return value, m.group(2)


def _unit(unit: str, name: str, text: str):
    """The pint unit of a unit's text, or a ParameterError naming the option (never another)."""
    bad = ParameterError(f"{name}: unknown unit {unit!r} in {text!r}")
    if len(unit) > MAX_UNIT_TEXT or not _UNIT_CHARS.match(unit):
        raise bad
    for m in _POWER.finditer(unit):
        if not _EXPONENT.match(unit, m.end()):
            raise ParameterError(
                f"{name}: {text!r}: a power in a unit must be a small number (e.g. s**2)"
            )
    import pint

    try:
        u = ureg.Unit(unit)
        powers = [float(e) for e in u.dimensionality.values()]
    except (pint.PintError, *_UNIT_FAILURES):
        raise bad from None
    if not all(math.isfinite(e) and abs(e) <= MAX_UNIT_POWER for e in powers):
        raise ParameterError(
            f"{name}: {text!r} has powers of {u.dimensionality} (at most {MAX_UNIT_POWER})"
        )
    return u


def parse_speed(text: str, default: str = "omega_bar", name: str = "speed"):
    """A speed from command-line text: ``"300Hz"``, ``"18000rpm"``, ``"50 rad/s"``, ``"2.6"``.

    Parameters
    ----------
    text : str
        A number with an optional unit; without a unit the number is in ``default``.
    default : {"omega_bar", "Hz", "rpm", "rad/s"}
        The unit of a plain number (default omega_bar).
    name : str
        The option's name for messages (e.g. ``"--speed-min"``).

    Returns
    -------
    float or pint.Quantity
        omega_bar as a float, or a quantity in the given unit (convert it with the rotor:
        :func:`speed_to_omega_bar`).

    Raises
    ------
    ParameterError
        For text that is not a number with a unit of speed.

    Examples
    --------
    >>> parse_speed("300Hz")
    <Quantity(300.0, 'hertz')>
    >>> parse_speed("2.6")
    2.6
    >>> parse_speed("600", default="rpm")
    <Quantity(600.0, 'revolutions_per_minute')>
    """
    value, unit = _split(text, name)
    unit = unit or default
    unit = _SPEED_ALIASES.get(unit.lower(), unit)
    if unit == "omega_bar":
        return value
    q = Q_(value, _unit(unit, name, text))
    if not q.check("1/[time]"):
        raise ParameterError(
            f"{name}: {text!r} is {_describe(q)}, not a speed (use Hz, rpm, rad/s or omega_bar)"
        )
    return q


def parse_length(text: str, default: str = "m", name: str = "length"):
    """A length from command-line text (``"5um"``, ``"0.01 mm"``, ``"1e-6"`` in ``default``).

    Parameters
    ----------
    text : str
        A number with an optional length unit (m, mm, um or µm).
    default : str, optional
        The unit of a plain number (default "m").
    name : str, optional
        The option's name, used in error messages.

    Returns
    -------
    pint.Quantity
        The length.

    Raises
    ------
    ParameterError
        For text that is not a number with a length unit.

    Examples
    --------
    >>> length_to_m(parse_length("5um"))
    5e-06
    """
    value, unit = _split(text, name)
    unit = _LENGTH_ALIASES.get((unit or default).lower(), unit or default)
    q = Q_(value, _unit(unit, name, text))
    if not q.check("[length]"):
        raise ParameterError(f"{name}: {text!r} is {_describe(q)}, not a length (m, mm, um)")
    return q


def check_unit(kind: str, unit: str, name: str) -> str:
    """The canonical name of a display unit (``kind`` "speed" or "length"), or ParameterError."""
    table, aliases = (SPEED_UNITS, _SPEED_ALIASES) if kind == "speed" else (
        LENGTH_UNITS, _LENGTH_ALIASES)  # fmt: skip
    u = aliases.get(str(unit).lower(), unit)
    if u not in table:
        raise ParameterError(f"{name} must be one of {tuple(table)}, got {unit!r}")
    return u


# ------------------------------------------------------------- results out
def number(v: float, digits: int = 4) -> str:
    """A number for a table: ``digits`` significant digits, integers up to 10^(digits+1).

    Examples
    --------
    >>> number(24591.2), number(2.61234), number(0.000123)
    ('24591', '2.612', '0.000123')
    """
    if v != 0 and 10 ** (digits - 1) <= abs(v) < 10 ** (digits + 1):
        return f"{v:.0f}"
    return f"{v:.{digits}g}"


_SPEED_SYMBOL = {"omega_bar": "ω̄", "Hz": "f", "rpm": "n", "rad/s": "Ω"}
_UNIT_TEXT = {"omega_bar": "-", "Hz": "Hz", "rpm": "rpm", "rad/s": "rad/s", "C": "-",
              "m": "m", "mm": "mm", "um": "µm"}  # fmt: skip


@dataclass(frozen=True)
class Scales:
    """Conversions of dimensionless results into the units of a table or figure.

    Parameters
    ----------
    C, g : float or None
        Clearance (m) and gravity (m/s^2) of the rotor; None for a dimensionless rotor
        (only omega_bar and C are then available).
    speed, length : str
        Display units: speed in :data:`SPEED_UNITS`, length in :data:`LENGTH_UNITS`.

    Examples
    --------
    >>> s = Scales(C=10e-6, g=9.81, speed="rpm", length="um")
    >>> round(float(s.speed(2.6))), round(float(s.length(0.5)), 12)
    (24591, 5.0)
    >>> s.speed_label(), s.length_label("x_D")
    ('rotor speed n [rpm]', 'x_D [µm]')
    >>> Scales(None, None).length_label("x_D")
    'x_D / C [-]'
    """

    C: float | None = None
    g: float | None = 9.81
    speed_unit: str = "omega_bar"
    length_unit: str = "C"

    def __init__(self, C=None, g=9.81, speed="omega_bar", length="C") -> None:
        speed = check_unit("speed", speed, "speed unit")
        length = check_unit("length", length, "length unit")
        if C is None and (speed != "omega_bar" or length != "C"):
            raise ParameterError(
                "SI units need the rotor's clearance: a Dimensionless rotor (or a result "
                "without rotor_C) is shown in omega_bar and clearances C"
            )
        object.__setattr__(self, "C", None if C is None else float(C))
        object.__setattr__(self, "g", None if g is None else float(g))
        object.__setattr__(self, "speed_unit", speed)
        object.__setattr__(self, "length_unit", length)

    @classmethod
    def of(cls, rotor_or_attrs, units: str = "dimensionless", speed=None, length=None) -> Scales:
        """Scales of a rotor or a result's ``attrs`` (``rotor_C``, ``rotor_g``).

        Parameters
        ----------
        rotor_or_attrs : Dimensional, Dimensionless or dict
            The rotor, or a result's attributes (a Dimensionless rotor and attributes without
            ``rotor_C`` allow only omega_bar and C).
        units : {"dimensionless", "SI"}, optional
            "SI" picks Hz and um, "dimensionless" (default) omega_bar and C.
        speed : str, optional
            Speed unit of :data:`SPEED_UNITS` overriding ``units``' choice.
        length : str, optional
            Length unit of :data:`LENGTH_UNITS` overriding ``units``' choice.

        Returns
        -------
        Scales

        Raises
        ------
        ParameterError
            For unknown units, or SI units without a clearance.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> sc = Scales.of(presets.paper(), "SI", speed="rpm")
        >>> sc.speed_unit, sc.length_unit, round(float(sc.speed(2.6)))
        ('rpm', 'um', 24591)
        """
        if isinstance(rotor_or_attrs, dict):
            C, g = rotor_or_attrs.get("rotor_C"), rotor_or_attrs.get("rotor_g", 9.81)
        else:
            C, g = rotor_scales(rotor_or_attrs)
        if units not in ("SI", "dimensionless"):
            raise ParameterError(f"units must be 'SI' or 'dimensionless', got {units!r}")
        si = units == "SI"
        return cls(C, g, speed or ("Hz" if si else "omega_bar"), length or ("um" if si else "C"))

    @property
    def is_si(self) -> bool:
        """True unless both units are the dimensionless ones (omega_bar and C)."""
        return self.speed_unit != "omega_bar" or self.length_unit != "C"

    def speed(self, omega_bar):
        """omega_bar in the display speed unit.

        Parameters
        ----------
        omega_bar : float or array_like
            Speeds omega sqrt(C/g).

        Returns
        -------
        numpy.ndarray
            The speeds in :attr:`speed_unit` (rpm counts revolutions: 60 rpm = 1 Hz).

        Examples
        --------
        >>> float(Scales(C=9.81e-6, speed="rad/s").speed(1.0))
        1000.0
        """
        w = np.asarray(omega_bar, dtype=float)
        if self.speed_unit == "omega_bar":
            return w
        rad_s = w / math.sqrt(self.C / self.g)
        return {"Hz": rad_s / (2 * math.pi), "rpm": rad_s * 30 / math.pi, "rad/s": rad_s}[
            self.speed_unit
        ]

    def rate(self, lam_bar):
        """A growth rate or frequency in units of sqrt(g/C) in 1/s (SI) or unchanged.

        Parameters
        ----------
        lam_bar : float or array_like
            Rates in units of sqrt(g/C) (e.g. real parts of the eigenvalues of
            :func:`liquidrotor.linear_eigenvalues`).

        Returns
        -------
        numpy.ndarray
            In 1/s with an SI speed unit, else unchanged.

        Examples
        --------
        >>> float(Scales(C=9.81e-6, speed="Hz").rate(-0.5))
        -500.0
        """
        x = np.asarray(lam_bar, dtype=float)
        return x / math.sqrt(self.C / self.g) if self.speed_unit != "omega_bar" else x

    def rate_label(self, what: str) -> str:
        """Axis label of a growth rate: "[1/s]" (SI) or "[√(g/C)]".

        Parameters
        ----------
        what : str
            The quantity's name.

        Returns
        -------
        str

        Examples
        --------
        >>> Scales().rate_label("growth rate")
        'growth rate [√(g/C)]'
        """
        return f"{what} [{'1/s' if self.speed_unit != 'omega_bar' else '√(g/C)'}]"

    def length(self, x_bar):
        """A length in clearances C in the display length unit.

        Parameters
        ----------
        x_bar : float or array_like
            Lengths in clearances C.

        Returns
        -------
        numpy.ndarray
            The lengths in :attr:`length_unit`.

        Examples
        --------
        >>> round(float(Scales(C=1e-5, length="um").length(0.5)), 12)
        5.0
        """
        x = np.asarray(x_bar, dtype=float)
        if self.length_unit == "C":
            return x
        return x * self.C / LENGTH_UNITS[self.length_unit]

    def speed_label(self, what: str | None = None) -> str:
        """Axis label of a speed, "rotor speed ω̄ [-]", "rotor speed n [rpm]" (or ``what``).

        Parameters
        ----------
        what : str, optional
            The label's text before the unit (default "rotor speed" and the symbol).

        Returns
        -------
        str

        Examples
        --------
        >>> Scales(C=1e-5, speed="Hz").speed_label("onset")
        'onset [Hz]'
        """
        sym = what or f"rotor speed {_SPEED_SYMBOL[self.speed_unit]}"
        return f"{sym} [{_UNIT_TEXT[self.speed_unit]}]"

    def speed_symbol(self) -> str:
        """The speed's symbol and unit for a table header, e.g. "ω̄ [-]", "n [rpm]".

        Returns
        -------
        str

        Examples
        --------
        >>> Scales(C=1e-5, speed="rpm").speed_symbol()
        'n [rpm]'
        """
        return f"{_SPEED_SYMBOL[self.speed_unit]} [{_UNIT_TEXT[self.speed_unit]}]"

    def speed_text(self, omega_bar: float) -> str:
        """A speed as text, e.g. "ω̄ = 3.87" or "f = 616 Hz".

        Parameters
        ----------
        omega_bar : float
            The speed omega sqrt(C/g).

        Returns
        -------
        str
            Symbol, value (4 significant digits) and unit.

        Examples
        --------
        >>> Scales(C=1e-5, speed="Hz").speed_text(2.6)
        'f = 409.9 Hz'
        """
        v = float(self.speed(omega_bar))
        unit = "" if self.speed_unit == "omega_bar" else " " + _UNIT_TEXT[self.speed_unit]
        return f"{_SPEED_SYMBOL[self.speed_unit]} = {number(v)}{unit}"

    def frequency_label(self, what: str = "frequency") -> str:
        """Axis label of a vibration frequency in the speed unit ("[-]": over sqrt(g/C)).

        Parameters
        ----------
        what : str, optional
            The label's text before the unit.

        Returns
        -------
        str
            With rpm the frequency is in cycles per minute (cpm).

        Examples
        --------
        >>> Scales(C=1e-5, speed="rpm").frequency_label()
        'frequency [cpm]'
        """
        unit = {"omega_bar": "-", "Hz": "Hz", "rpm": "cpm", "rad/s": "rad/s"}[self.speed_unit]
        return f"{what} [{unit}]"

    def length_text(self) -> str:
        """The length unit as text: "µm", "mm", "m" or "C" (clearances).

        Returns
        -------
        str

        Examples
        --------
        >>> Scales(C=1e-5, length="um").length_text()
        'µm'
        """
        return "C" if self.length_unit == "C" else _UNIT_TEXT[self.length_unit]

    def length_label(self, symbol: str) -> str:
        """Axis label of a length, e.g. "x_D [µm]" or "x_D / C [-]".

        Parameters
        ----------
        symbol : str
            The quantity's symbol.

        Returns
        -------
        str

        Examples
        --------
        >>> Scales(C=1e-5, length="mm").length_label("r_D")
        'r_D [mm]'
        """
        if self.length_unit == "C":
            return f"{symbol} / C [-]"
        return f"{symbol} [{_UNIT_TEXT[self.length_unit]}]"


# ------------------------------------------------------------- result files
def series(ds, name: str, unit: str = "m"):
    """A run-up series in metres (``unit="m"``) or clearances (``"C"``), whichever is stored.

    A file may store ``x_D`` (m) or ``x_D_bar`` (C); the other is a scale of it (the rotor's
    ``rotor_C`` attribute), so readers ask here instead of relying on the layout.

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up (:func:`liquidrotor.runup`) or a Dataset of the same layout.
    name : str
        The series, with or without ``_bar`` (``"x_D"`` and ``"x_D_bar"`` are the same).
    unit : {"m", "C"}, optional
        Metres (default) or clearances.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    ParameterError
        For another unit, or a series the Dataset does not hold.

    Examples
    --------
    >>> import xarray as xr
    >>> ds = xr.Dataset({"x_D": ("t", [2e-6, 4e-6])}, attrs={"rotor_C": 1e-5})
    >>> series(ds, "x_D_bar", "C").round(12).tolist()
    [0.2, 0.4]
    """
    if unit not in ("m", "C"):
        raise ParameterError(f"unit must be 'm' or 'C', got {unit!r}")
    base = name[:-4] if name.endswith("_bar") else name
    C = float(ds.attrs.get("rotor_C", math.nan))
    if base in ds.variables:
        v = ds[base].values
        return v if unit == "m" else v / C
    if base + "_bar" in ds.variables:
        v = ds[base + "_bar"].values
        return v if unit == "C" else v * C
    raise ParameterError(f"the run-up has no series {name!r}")


def omega_bar_series(ds):
    """omega_bar of every sample of a run-up (from ``f_D`` and the rotor's C, g if not stored).

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up with ``omega_bar``, or ``f_D`` (Hz) and the attributes ``rotor_C`` (m) and
        ``rotor_g`` (m/s^2).

    Returns
    -------
    numpy.ndarray
        omega_bar = 2 pi f_D sqrt(C/g).

    Raises
    ------
    KeyError
        If neither ``omega_bar`` nor ``f_D`` with the rotor's attributes are there.

    Examples
    --------
    >>> import xarray as xr
    >>> ds = xr.Dataset({"f_D": ("t", [0.0, 1000 / 6.283185307179586])},
    ...                 attrs={"rotor_C": 9.81e-6, "rotor_g": 9.81})
    >>> omega_bar_series(ds).round(12).tolist()
    [0.0, 1.0]
    """
    if "omega_bar" in ds.variables:
        return ds["omega_bar"].values
    C, g = float(ds.attrs["rotor_C"]), float(ds.attrs["rotor_g"])
    return 2.0 * math.pi * ds["f_D"].values * math.sqrt(C / g)


def with_si_speeds(ds, C: float | None = None, g: float | None = None):
    """A result Dataset with SI speeds (Hz) beside every 1-d ``omega_bar`` variable.

    For ``omega_bar`` or ``<prefix>omega_bar`` the coordinate ``f_D`` or ``<prefix>f_D`` in Hz
    is added unless present; C and g default to the attributes ``rotor_C`` and ``rotor_g``
    (a dimensionless rotor has none, and the Dataset is returned unchanged).

    Examples
    --------
    >>> import xarray as xr
    >>> ds = xr.Dataset({"bif_omega_bar": ("special", [2.6])}, attrs={"rotor_C": 1e-5})
    >>> round(float(with_si_speeds(ds)["bif_f_D"][0]), 1)
    409.9
    """
    C = ds.attrs.get("rotor_C") if C is None else C
    g = ds.attrs.get("rotor_g", 9.81) if g is None else g
    if not C or not g:
        return ds
    k = 1.0 / (2.0 * math.pi * math.sqrt(float(C) / float(g)))
    new = {}
    for name in list(ds.variables):
        if not str(name).endswith("omega_bar") or ds[name].ndim != 1:
            continue
        target = str(name)[: -len("omega_bar")] + "f_D"
        if target in ds.variables:
            continue
        new[target] = (ds[name].dims, ds[name].values * k,
                       {"units": "Hz", "long_name": f"{name} in Hz (rotor speed)"})  # fmt: skip
    return ds.assign_coords(new) if new else ds
