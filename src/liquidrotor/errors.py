"""The package's exceptions and warnings (the lowest layer: every other module may raise them).

* :class:`ParameterError` - a parameter or input is missing, of the wrong type, not finite or
  outside its admissible range; the message names it.
* :class:`BearingContactError` - a journal state lies outside the bearing model's domain
  (eps >= 1: the journal touches the wall).
* :class:`OutputLocationError` - an output folder cannot take the results (not a folder, not
  writable, not enough space): found before any computation starts.
* :class:`OutputWriteError` - a result file could not be written after all (a full disk, a
  vanished folder): the message names the file and why; nothing half-written is left.
* :class:`ShortBearingWarning` - B_B >= R_B: the short-bearing assumption of eq. (6) is
  questionable.
"""

from __future__ import annotations

import dataclasses
import difflib
import reprlib
from collections.abc import Iterable

__all__ = [
    "BearingContactError",
    "OutputLocationError",
    "OutputWriteError",
    "ParameterError",
    "ShortBearingWarning",
    "check_keys",
    "replace_options",
    "shown",
]


class ParameterError(ValueError):
    """A parameter is missing, not finite, or outside its admissible range.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> try:
    ...     lr.Dimensionless(m_B=0.1, m_D=0.9, k_D=-1.0, d_a=0.0, rho=0.0, sigma=1.0)
    ... except lr.ParameterError as exc:
    ...     print(exc)
    k_D must be > 0, got -1.0
    """


class ShortBearingWarning(UserWarning):
    """B_B >= R_B: the short-bearing assumption (B_B < R_B, eq. 6) is questionable.

    Examples
    --------
    >>> import warnings, liquidrotor as lr
    >>> p = lr.presets.paper()
    >>> with warnings.catch_warnings(record=True) as w:
    ...     warnings.simplefilter("always")
    ...     _ = p.replace(B_B=1.2 * p.R_B)
    >>> w[0].category.__name__
    'ShortBearingWarning'
    """


class BearingContactError(ValueError):
    """The journal reached the bearing wall (eps >= 1): the film model no longer holds.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> try:
    ...     lr.short_bearing_force(1.0, 0.0, 0.0, 0.0)
    ... except lr.BearingContactError:
    ...     print("contact")
    contact
    """


class OutputLocationError(ParameterError):
    """An output location cannot take the results: refused before the computation starts.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> try:
    ...     lr.io.prepare_output_dir("/proc/version")
    ... except lr.errors.OutputLocationError as exc:
    ...     print("refused")
    refused
    """


class OutputWriteError(OSError):
    """A result file could not be written (no space left, a vanished folder ...).

    The message names the file and the reason; the temporary file is removed, so nothing
    half-written is left and an earlier file of that name is kept.

    Examples
    --------
    >>> import liquidrotor as lr, xarray as xr
    >>> try:
    ...     lr.io.write_netcdf(xr.Dataset({"a": ("x", [1.0])}), "/proc/x/a.nc")
    ... except lr.errors.OutputWriteError as exc:
    ...     print(str(exc).split(":")[0])
    could not write /proc/x/a.nc
    """


def check_keys(
    where: str,
    given: Iterable,
    allowed: Iterable[str],
    required: Iterable[str] = (),
    noun: str = "key",
) -> None:
    """Refuse unknown keys (with a "did you mean") and missing required keys.

    Parameters
    ----------
    where : str
        Where the keys are, for the message (e.g. ``"rotor.toml: [dimensional]"``).
    given, allowed, required : iterables of str
        The keys present, the keys allowed and the keys that must be present.
    noun : str, optional
        What a key is called in the message ("key", "option").

    Raises
    ------
    ParameterError
        Naming the first unknown key (with the closest allowed one) or the missing keys.

    Examples
    --------
    >>> try:
    ...     check_keys("[options]", ["omgea_max"], ["omega_min", "omega_max"])
    ... except ParameterError as exc:
    ...     print(exc)
    [options]: unknown key 'omgea_max' (did you mean 'omega_max'?); allowed: omega_max, omega_min
    """
    allowed = sorted(allowed)
    for k in given:
        if not isinstance(k, str) or k not in allowed:
            near = difflib.get_close_matches(str(k), allowed, n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            raise ParameterError(
                f"{where}: unknown {noun} {k!r}{hint}; allowed: {', '.join(allowed)}"
            )
    missing = sorted(set(required) - set(given))
    if missing:
        raise ParameterError(f"{where}: missing key(s) {', '.join(missing)}")


def replace_options(options, where: str, **changes):
    """``dataclasses.replace(options, **changes)``, refusing unknown option names first.

    Parameters
    ----------
    options : dataclass instance
        The option record (e.g. ``RunupOptions()``).
    where : str
        Where the options were given, for the message (e.g. ``"runup"``).
    **changes
        New values of its fields (the record's own validation checks them).

    Returns
    -------
    dataclass instance
        The new record.

    Raises
    ------
    ParameterError
        For a name that is not a field, with the closest field ("did you mean").

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Opts:
    ...     rtol: float = 1e-6
    >>> replace_options(Opts(), "runup", rtol=1e-8)
    Opts(rtol=1e-08)
    >>> try:
    ...     replace_options(Opts(), "runup", rtoll=1e-8)
    ... except ParameterError as exc:
    ...     print(exc)
    runup: unknown option 'rtoll' (did you mean 'rtol'?); allowed: rtol
    """
    check_keys(where, changes, (f.name for f in dataclasses.fields(options) if f.init),
               noun="option")  # fmt: skip
    return dataclasses.replace(options, **changes)


_SHOWN = reprlib.Repr()
_SHOWN.maxlevel, _SHOWN.maxlong, _SHOWN.maxstring, _SHOWN.maxother = 3, 30, 60, 60


def shown(value) -> str:
    """A value for a message: its repr, shortened (a 400-digit number, a long text) and safe
    for any nesting depth (a list nested 2000 deep).

    Parameters
    ----------
    value : object
        Anything a user gave.

    Returns
    -------
    str
        At most a few dozen characters.

    Examples
    --------
    >>> shown(0.5), shown("abc")
    ('0.5', "'abc'")
    >>> len(shown(10**400)) < 40
    True
    >>> nested = []
    >>> for _ in range(2000):
    ...     nested = [nested]
    >>> shown(nested)
    '[[[[...]]]]'
    """
    return _SHOWN.repr(value)
