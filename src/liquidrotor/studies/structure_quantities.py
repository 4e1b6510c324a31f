"""Named scalar quantities of a general rotor (a :class:`~liquidrotor.structure.Structure`).

The registry of a sweep whose rotor is a general rotor; its parameters are element paths
(:mod:`liquidrotor.structure.paths`). Each quantity is one class, as those of the paper's rotor
(:mod:`liquidrotor.analyses.quantities`, whose option checks and ``evaluate`` it shares), with
one more hook: :meth:`StructureQuantity.check` tests the options against the rotor before a
sweep starts. Speeds are in Hz.

=============  ===============================================  ===============================
name           outputs                                          analysis
=============  ===============================================  ===============================
``onset``      ``onset_hz``, ``whirl_ratio``, ``min_log_dec``   stability margin over ``n``
                                                                speeds in [f_min, f_max]
``modes``      ``frequency_1`` ... ``frequency_4``,              damped modes at ``speed``
               ``least_log_dec``, ``least_damped_hz``
=============  ===============================================  ===============================

The onset is the speed where the least damped mode's logarithmic decrement changes sign from
positive to negative (Brent's method between the grid speeds around the change); it is NaN
where the rotor is stable over the range or unstable from its lowest speed.
"""

from __future__ import annotations

import abc
import difflib
import math
from typing import ClassVar

import numpy as np

from ..analyses.quantities import Quantity
from ..errors import ParameterError

__all__ = ["STRUCTURE_QUANTITIES", "StructureQuantity", "get_structure_quantity"]

_GRAVITY = ("across", "along", "off")


class StructureQuantity(Quantity):
    """A named scalar quantity of a general rotor (see the module docstring).

    Examples
    --------
    >>> sorted(get_structure_quantity("onset").outputs)
    ['min_log_dec', 'onset_hz', 'whirl_ratio']
    """

    @abc.abstractmethod
    def compute(self, rotor, **options):
        """The underlying analysis of a general rotor.

        Parameters
        ----------
        rotor : Structure
            The rotor of one point of a sweep.
        **options
            The quantity's options, checked and completed (:meth:`check_options`).

        Returns
        -------
        object
            The analysis' result (a stability margin, modes).
        """

    @abc.abstractmethod
    def extract(self, result, **options) -> dict[str, float | str]:
        """The outputs read off a result of :meth:`compute`.

        Parameters
        ----------
        result : object
            What :meth:`compute` returned.
        **options
            The quantity's options.

        Returns
        -------
        dict
            Output name -> value (NaN where the number does not exist in the range).
        """

    def evaluate(self, rotor, options: dict | None = None) -> dict[str, float | str]:
        """Every output of the quantity for a general rotor.

        Parameters
        ----------
        rotor : Structure
            The rotor.
        options : dict, optional
            The quantity's options (defaults for those left out).

        Returns
        -------
        dict
            Output name -> value.

        Raises
        ------
        ParameterError
            For an unknown option or a value of the wrong type.
        """
        return super().evaluate(rotor, options)

    def value(self, rotor, options: dict | None = None, output: str | None = None) -> float:
        """One numeric output of the quantity for a general rotor.

        Parameters
        ----------
        rotor : Structure
            The rotor.
        options : dict, optional
            The quantity's options.
        output : str, optional
            The output's name (default the first).

        Returns
        -------
        float

        Raises
        ------
        ParameterError
            For an output that is not a number of this quantity.
        ValueError
            When the number does not exist for this rotor in the range.
        """
        return super().value(rotor, options, output)

    def check(self, structure, options: dict) -> dict:
        """The options with defaults, checked against the rotor without running the analysis.

        Parameters
        ----------
        structure : Structure
            The sweep's rotor.
        options : dict
            The spec's options.

        Returns
        -------
        dict
            Every option with the defaults filled in.

        Raises
        ------
        ParameterError
            For an unknown option or a value out of range, naming it.
        """
        opts = self.check_options(options)
        gravity = opts.get("gravity")
        if "gravity" in opts and gravity is not None and gravity not in _GRAVITY:
            raise ParameterError(f"options.gravity must be one of {_GRAVITY} (or left out: "
                                 f"the rotor's own), got {gravity!r}")  # fmt: skip
        return opts


def _positive(opts: dict, name: str) -> float:
    v = float(opts[name])
    if not (math.isfinite(v) and v > 0.0):
        raise ParameterError(f"options.{name} must be a finite number > 0 (Hz), got {v!r}")
    return v


class StructureOnset(StructureQuantity):
    """Onset speed of self-excited whirl (Hz), the whirl ratio there, the smallest log dec."""

    name = "onset"
    outputs: ClassVar = {"onset_hz": "Hz", "whirl_ratio": "1", "min_log_dec": "1"}
    options: ClassVar = {"f_min": 1.0, "f_max": 200.0, "n": 20, "gravity": None}

    def check(self, structure, options):
        opts = super().check(structure, options)
        lo, hi = _positive(opts, "f_min"), _positive(opts, "f_max")
        if not hi > lo:
            raise ParameterError(f"options.f_max = {hi!r} must be > f_min = {lo!r} (Hz)")
        if not structure.films:
            raise ParameterError("analysis onset needs a rotor with film bearings ([[film]]): "
                                 "its linear bearings have no speed of onset to find")
        return opts

    def compute(self, rotor, **o):
        from ..structure import stability_margin

        speeds = 2.0 * math.pi * np.linspace(float(o["f_min"]), float(o["f_max"]), int(o["n"]))
        return stability_margin(rotor, speeds, gravity=o.get("gravity"))

    def extract(self, result, **o):
        onset = math.nan if result.onset is None else result.onset / (2.0 * math.pi)
        ratio = result.whirl_ratio if result.status == "onset" else math.nan
        return {"onset_hz": onset, "whirl_ratio": float(ratio),
                "min_log_dec": float(np.min(result.log_dec))}  # fmt: skip


class StructureModes(StructureQuantity):
    """The first damped natural frequencies (Hz) at a speed and the least damped mode."""

    name = "modes"
    outputs: ClassVar = {**{f"frequency_{k}": "Hz" for k in range(1, 5)},
                         "least_log_dec": "1", "least_damped_hz": "Hz"}  # fmt: skip
    options: ClassVar = {"speed": 0.0, "gravity": None}

    def check(self, structure, options):
        opts = super().check(structure, options)
        speed = float(opts["speed"])
        if not (math.isfinite(speed) and speed >= 0.0):
            raise ParameterError(f"options.speed must be a finite number >= 0 (Hz), got {speed!r}")
        if structure.films and speed == 0.0:
            raise ParameterError("options.speed must be > 0 Hz for a rotor with film bearings "
                                 "(a film carries no load at rest)")  # fmt: skip
        return opts

    def compute(self, rotor, **o):
        from ..structure import modes

        w = 2.0 * math.pi * float(o["speed"])
        return modes(rotor, w, gravity=o.get("gravity"))

    def extract(self, result, **o):
        f = np.asarray(result.frequency, dtype=float)
        out = {f"frequency_{k}": float(f[k - 1]) if k <= f.size else math.nan
               for k in range(1, 5)}  # fmt: skip
        if not f.size:
            return {**out, "least_log_dec": math.nan, "least_damped_hz": math.nan}
        k = int(np.argmin(result.log_dec))
        return {**out, "least_log_dec": float(result.log_dec[k]), "least_damped_hz": float(f[k])}


#: The registry of general rotors: name -> quantity.
STRUCTURE_QUANTITIES: dict[str, StructureQuantity] = {
    q.name: q for q in (StructureOnset(), StructureModes())
}


def get_structure_quantity(name: str) -> StructureQuantity:
    """The quantity of a general rotor of that name (ParameterError with a suggestion otherwise).

    Parameters
    ----------
    name : str
        A key of :data:`STRUCTURE_QUANTITIES`.

    Returns
    -------
    StructureQuantity

    Raises
    ------
    ParameterError
        For an unknown name.

    Examples
    --------
    >>> get_structure_quantity("modes").options
    {'speed': 0.0, 'gravity': None}
    """
    if isinstance(name, str) and name in STRUCTURE_QUANTITIES:
        return STRUCTURE_QUANTITIES[name]
    near = difflib.get_close_matches(str(name), list(STRUCTURE_QUANTITIES), n=1)
    hint = f"; did you mean {near[0]!r}?" if near else ""
    raise ParameterError(f"unknown quantity {name!r} for a general rotor{hint} "
                         f"(known: {sorted(STRUCTURE_QUANTITIES)})")  # fmt: skip
