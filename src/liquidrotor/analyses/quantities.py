"""Named scalar quantities of a rotor: one registry for sweeps, calibration and the reproduction.

A quantity is one class: its name, its named outputs (with units), its options (with defaults;
an unknown option is an error with a suggestion), how to compute the underlying analysis and how
to read the outputs off its result. Sweeps store every output of a quantity per point;
calibration matches one output; the reproduction report reads outputs off results it has
computed anyway (:meth:`Quantity.extract`).

=====================  ===========================================  ===========================
name                   outputs                                      analysis
=====================  ===========================================  ===========================
``fixed_frequency``    ``fixed_omega_bar``                          undamped, journals fixed
``onset``              ``onset_omega_bar``, ``whirl_ratio``          balanced rotor, eigenvalues
``first_bifurcation``  ``first_omega_bar``, ``first_kind``,          periodic branch (shooting,
                       ``first_frequency_ratio``                    continuation)
``runup_onset``        ``runup_onset_omega_bar``                    run-up envelope
=====================  ===========================================  ===========================

A number that does not exist in the range (a rotor stable throughout, a branch without
bifurcation) is NaN in :meth:`Quantity.evaluate`'s dictionary (a sweep's map shows it as a
gap) and an error in :meth:`Quantity.value` (calibration cannot match a missing number).
"""

from __future__ import annotations

import abc
import difflib
import math
from typing import Any, ClassVar

from ..errors import ParameterError
from ..limits import check_scan

__all__ = ["QUANTITIES", "Quantity", "get_quantity", "resolve_output"]


class Quantity(abc.ABC):
    """A named scalar quantity of a rotor (see the module docstring).

    Examples
    --------
    >>> from liquidrotor import presets
    >>> q = get_quantity("fixed_frequency")
    >>> round(q.value(presets.paper().variant("empty")), 2)
    4.52
    """

    name: ClassVar[str]
    #: output name -> unit ("1" for dimensionless numbers, "" for text)
    outputs: ClassVar[dict[str, str]]
    #: option name -> default
    options: ClassVar[dict[str, Any]] = {}
    #: True when the quantity needs a Dimensional rotor (SI units)
    dimensional: ClassVar[bool] = False

    @property
    def primary(self) -> str:
        """The output a calibration target matches by default (the first)."""
        return next(iter(self.outputs))

    def check_options(self, options: dict | None) -> dict:
        """The options with defaults filled in.

        Parameters
        ----------
        options : dict or None
            Option names and values.

        Returns
        -------
        dict
            Every option of the quantity, the given ones replacing the defaults.

        Raises
        ------
        ParameterError
            For an unknown name (with the closest known one) or a value of the wrong type
            (a number where the default is a number, an integer where it is an integer).
        """
        options = dict(options or {})
        for k, v in options.items():
            if k not in self.options:
                near = difflib.get_close_matches(str(k), list(self.options), n=1)
                hint = f"; did you mean {near[0]!r}?" if near else ""
                raise ParameterError(
                    f"{self.name}: unknown option {k!r}{hint} (allowed: {sorted(self.options)})"
                )
            _check_type(f"{self.name}: option {k}", v, self.options[k])
            if k == "n":  # scan points: bounded by what a run can hold
                check_scan(f"{self.name}: option n", v)
        return {**self.options, **options}

    @abc.abstractmethod
    def compute(self, rotor, **options):
        """The underlying analysis result for a rotor (options already checked)."""

    @abc.abstractmethod
    def extract(self, result, **options) -> dict[str, float | str]:
        """The outputs from a result of :meth:`compute` (NaN or "" where none exists)."""

    def evaluate(self, rotor, options: dict | None = None) -> dict[str, float | str]:
        """Every output of the quantity for a rotor."""
        opts = self.check_options(options)
        return self.extract(self.compute(rotor, **opts), **opts)

    def value(self, rotor, options: dict | None = None, output: str | None = None) -> float:
        """One numeric output; raises ValueError when it does not exist for this rotor."""
        out = output or self.primary
        if out not in self.outputs or self.outputs[out] == "":
            raise ParameterError(f"{self.name} has no numeric output {out!r}")
        v = self.evaluate(rotor, options)[out]
        if not math.isfinite(v):
            raise ValueError(f"{self.name}: {out} does not exist for this rotor in the range")
        return float(v)


def _check_type(where: str, value, default) -> None:
    if isinstance(default, bool) or default is None:
        ok = value is None or isinstance(value, str | bool)
    elif isinstance(default, int):
        ok = isinstance(value, int) and not isinstance(value, bool) and abs(value) < 2**31
    else:
        ok = (
            isinstance(value, int | float) and not isinstance(value, bool)
            and math.isfinite(value) and abs(value) < 1e30
        )  # fmt: skip
    if not ok:
        kind = "text" if default is None else type(default).__name__
        raise ParameterError(f"{where} must be a finite {kind}, got {value!r}")


class FixedFrequency(Quantity):
    """Eigenfrequency of the rotor on fixed bearings (undamped, non-rotating), ``index`` 0 or 1."""

    name = "fixed_frequency"
    outputs: ClassVar = {"fixed_omega_bar": "1"}
    options: ClassVar = {"index": 0}

    def compute(self, rotor, **o):
        from .linear import fixed_bearing_frequencies

        return fixed_bearing_frequencies(rotor)

    def extract(self, result, **o):
        i = o.get("index", 0)
        if isinstance(i, bool) or not isinstance(i, int) or not 0 <= i < len(result):
            raise ParameterError(
                f"fixed_frequency: index must be an integer in 0..{len(result) - 1}, got {i!r}"
            )
        return {"fixed_omega_bar": float(result[i])}


class Onset(Quantity):
    """Onset speed of the balanced rotor's instability and the whirl ratio there."""

    name = "onset"
    outputs: ClassVar = {"onset_omega_bar": "1", "whirl_ratio": "1"}
    options: ClassVar = {"omega_min": 0.5, "omega_max": 10.0, "n": 60}

    def compute(self, rotor, **o):
        from .linear import balanced_stability

        return balanced_stability(rotor, o["omega_min"], o["omega_max"], int(o["n"]))

    def extract(self, result, **o):
        if result.unstable_at_start:  # no onset: unstable from the lower end of the range
            return {"onset_omega_bar": math.nan, "whirl_ratio": math.nan}
        return {
            "onset_omega_bar": math.nan if result.omega is None else float(result.omega),
            "whirl_ratio": math.nan if result.whirl_ratio is None else float(result.whirl_ratio),
        }


class FirstBifurcation(Quantity):
    """First NS, PD or LP point (or of ``kind``) of the periodic branch over omega_bar."""

    name = "first_bifurcation"
    outputs: ClassVar = {"first_omega_bar": "1", "first_kind": "", "first_frequency_ratio": "1"}
    options: ClassVar = {"omega_min": 2.0, "omega_max": 7.0, "kind": None}

    def compute(self, rotor, **o):
        from .branches import continue_periodic

        return continue_periodic(rotor, o["omega_min"], o["omega_max"])

    def extract(self, result, **o):
        want = o.get("kind")
        pts = [b for b in result.bifurcations if want in (None, b.kind)]
        if not pts and result.status == "failed":
            raise RuntimeError(result.message)
        b = pts[0] if pts else None
        ratio = None if b is None else b.frequency_ratio
        return {
            "first_omega_bar": math.nan if b is None else float(b.omega),
            "first_kind": "" if b is None else b.kind,
            "first_frequency_ratio": math.nan if ratio is None else float(ratio),
        }


class RunupOnset(Quantity):
    """Speed at which the run-up's disk envelope first exceeds ``threshold`` clearances."""

    name = "runup_onset"
    outputs: ClassVar = {"runup_onset_omega_bar": "1"}
    options: ClassVar = {"t_end": 70.0, "fs_out": 64.0, "threshold": 1.0}
    dimensional = True

    def compute(self, rotor, **o):
        from .runup import runup

        return runup(rotor, t_end=float(o["t_end"]), fs_out=float(o["fs_out"]), snapshots=())

    def extract(self, result, **o):
        w = result.runup.onset_speed(float(o["threshold"]))
        return {"runup_onset_omega_bar": math.nan if w is None else float(w)}


#: The registry: name -> quantity.
QUANTITIES: dict[str, Quantity] = {
    q.name: q for q in (FixedFrequency(), Onset(), FirstBifurcation(), RunupOnset())
}


def get_quantity(name: str) -> Quantity:
    """The registered quantity of that name (ParameterError with a suggestion otherwise).

    Parameters
    ----------
    name : str
        A key of :data:`QUANTITIES`.

    Returns
    -------
    Quantity

    Raises
    ------
    ParameterError
        For an unknown name.

    Examples
    --------
    >>> get_quantity("onset").outputs
    {'onset_omega_bar': '1', 'whirl_ratio': '1'}
    """
    if name in QUANTITIES:
        return QUANTITIES[name]
    near = difflib.get_close_matches(str(name), list(QUANTITIES), n=1)
    hint = f"; did you mean {near[0]!r}?" if near else ""
    raise ParameterError(f"unknown quantity {name!r}{hint} (known: {sorted(QUANTITIES)})")


def resolve_output(name: str) -> tuple[Quantity, str]:
    """(quantity, output) of a quantity name (its primary output) or of an output name.

    Parameters
    ----------
    name : str
        A quantity name or the name of one of its outputs.

    Returns
    -------
    (Quantity, str)

    Raises
    ------
    ParameterError
        If no quantity has that name or output.

    Examples
    --------
    >>> q, out = resolve_output("whirl_ratio")
    >>> q.name, out
    ('onset', 'whirl_ratio')
    """
    if name in QUANTITIES:
        q = QUANTITIES[name]
        return q, q.primary
    for q in QUANTITIES.values():
        if name in q.outputs:
            return q, name
    get_quantity(name)  # raises with a suggestion
    raise AssertionError  # pragma: no cover
