"""Journal-bearing models: the paper's short bearing, finite-length bearings, linear and rigid.

Every model derives from :class:`BearingModel` (the protocol, :mod:`.base`); the compiled
kernels dispatch on its code (:mod:`.dispatch`). Modules:

* :mod:`.short` - closed-form short bearing with the Guembel condition (eqs. 6-8);
* :mod:`.finite`, :mod:`.finite_tables` - finite-length bearing, eq. (5b), fast tables;
* :mod:`.film_solver` - direct finite-volume solver of eq. (5b), static characteristics;
* :mod:`.linear`, :mod:`.rigid` - constant K, D; journal pinned at the centre.
"""

from __future__ import annotations

from .._lazy import lazy_exports
from .base import BearingModel, bearing_from_dict, bearing_to_dict, registered_models

#: Public name -> module that defines it, imported on first use (PEP 562): the models' modules
#: import numba and scipy, which the command line's --help does not need.
_WHERE = {
    "ContactBearing": ".contact",
    "bearing_force": ".dispatch",
    "kernel_data": ".dispatch",
    "FiniteBearing": ".finite",
    "LinearBearing": ".linear",
    "RigidBearing": ".rigid",
    **dict.fromkeys(
        ("ShortBearing", "bearing_force_dimensional", "bearing_scale", "short_bearing_force",
         "short_bearing_jacobian", "static_bearing_force"),
        ".short",
    ),
}  # fmt: skip

__all__ = [
    "CHOICES",
    "BearingModel",
    "ContactBearing",
    "FiniteBearing",
    "LinearBearing",
    "RigidBearing",
    "ShortBearing",
    "bearing_force",
    "bearing_force_dimensional",
    "bearing_from_dict",
    "bearing_scale",
    "bearing_to_dict",
    "choose_bearing",
    "kernel_data",
    "registered_models",
    "short_bearing_force",
    "short_bearing_jacobian",
    "static_bearing_force",
]

#: Names of the models on the command line (``--bearing``) and what each builds.
CHOICES = {
    "short": "the paper's closed-form short bearing (eqs. 6-8, Guembel condition)",
    "finite": "finite length, eq. (5b), Guembel condition (fast reduced-basis table)",
    "finite-reynolds": "finite length, eq. (5b), Swift-Stieber condition (fast table)",
    "rigid": "journals held at the bearing centre (no film)",
}


def choose_bearing(name: str, like: BearingModel | None = None) -> BearingModel:
    """The model of a command-line name of :data:`CHOICES`.

    ``like`` is the rotor's current model: a finite bearing keeps its ``B_over_R`` from it
    (a Dimensional rotor fills it from B_B / R_B anyway).

    Parameters
    ----------
    name : str
        A key of :data:`CHOICES`.
    like : BearingModel, optional
        The rotor's current model.

    Returns
    -------
    BearingModel

    Raises
    ------
    ParameterError
        For an unknown name.

    Examples
    --------
    >>> choose_bearing("finite-reynolds").cavitation
    'reynolds'
    """
    if name not in CHOICES:
        from ..errors import ParameterError

        raise ParameterError(f"bearing must be one of {tuple(CHOICES)}, got {name!r}")
    from .finite import FiniteBearing
    from .rigid import RigidBearing
    from .short import ShortBearing

    if name in ("short", "rigid"):
        return ShortBearing() if name == "short" else RigidBearing()
    b_over_r = like.to_dict().get("B_over_R") if like is not None else None
    cav = "reynolds" if name == "finite-reynolds" else "gumbel"
    return FiniteBearing(B_over_R=b_over_r, cavitation=cav)


__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
