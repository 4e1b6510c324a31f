"""The linear structure of a rotor with film stations: each film linearised at the equilibrium.

About the static equilibrium at a speed (:func:`~liquidrotor.structure.equilibrium`) a film
station's force is, to first order in the journal's motion d (relative to its support),
F = F_0 - K d - C d', K = -dF/dd and C = -dF/dd' (N/m, N s/m; the analytic Jacobian of
:class:`~liquidrotor.structure.FilmBearingStation`). :func:`linearised` returns the structure
with every film station replaced by a :class:`~liquidrotor.structure.BearingElement` with these
coefficients, so that every linear view (modes, Campbell diagram, unbalance response) runs on
it unchanged. The coefficients depend on the speed through the equilibrium, so a view over
speeds re-linearises at each speed. A rigid station (no film) pins its journal and has no
coefficients: it is refused here with a message (model it as a stiff BearingElement).
"""

from __future__ import annotations

import dataclasses

from ..errors import ParameterError
from .assembly import Structure
from .statics import G_STANDARD, StaticEquilibrium, equilibrium
from .stations import BearingElement

__all__ = ["linearised"]


def linearised(structure: Structure, speed: float, gravity: str | None = None,
               g: float = G_STANDARD, static: StaticEquilibrium | None = None,
               ) -> tuple[Structure, StaticEquilibrium | None]:  # fmt: skip
    """The structure with its film stations replaced by their coefficients at the equilibrium.

    Parameters
    ----------
    structure : Structure
        The rotor.
    speed : float
        Rotor speed, rad/s.
    gravity : {"across", "along", "off"}, optional
        The gravity of the equilibrium (:func:`~liquidrotor.structure.equilibrium`).
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity, m/s^2.
    static : StaticEquilibrium, optional
        An equilibrium already solved at this speed (its start otherwise: none).

    Returns
    -------
    linear : Structure
        Without films; each one a BearingElement with the same node, link and tag.
    static : StaticEquilibrium or None
        The equilibrium used (None for a structure without films).

    Raises
    ------
    ParameterError
        For a rigid (pinned) station, or the errors of the equilibrium.
    BearingContactError
        When the films cannot carry the load.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import (Structure, ShaftElement, FilmBearingStation,
    ...                                    linearised)
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.4, d_in=0.39)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> lin, eq = linearised(s, 157.08)
    >>> [b.tag for b in lin.bearings], lin.films
    (['film@A', 'film@B'], ())
    """
    if not structure.films:
        return structure, None
    for st in structure.films:
        if st.pinned:
            raise ParameterError(
                f"FilmBearingStation {st.tag}: a {st.model.model} bearing pins its journal and "
                "has no linear coefficients; for the linear views give it as a stiff "
                "BearingElement")  # fmt: skip
    if static is None or static.speed != float(speed):
        static = equilibrium(structure, speed, gravity, g,
                             start=None if static is None else static.q)  # fmt: skip
    extra = []
    for k, st in enumerate(structure.films):
        K, C = static.K[k], static.C[k]
        extra.append(BearingElement(st.node, kxx=K[0, 0], kxy=K[0, 1], kyx=K[1, 0], kyy=K[1, 1],
                                    cxx=C[0, 0], cxy=C[0, 1], cyx=C[1, 0], cyy=C[1, 1],
                                    link=st.link, tag=st.tag))  # fmt: skip
    lin = dataclasses.replace(structure, bearings=structure.bearings + tuple(extra), films=())
    return lin, static
