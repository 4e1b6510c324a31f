"""The paper's Laval rotor as an instance of the general structural model.

:func:`structure_of` builds the planar :class:`~liquidrotor.structure.Structure` of a
:class:`~liquidrotor.model.parameters.Dimensional` rotor in SI units, element by element as
eqs. (12)-(14) read:

* node ``"journal"``: the journal point mass m_B (x_B, y_B) in a
  :class:`~liquidrotor.structure.FilmBearingStation` (tag ``"bearing"``) that carries the
  rotor's bearing model with its geometry R_B, B_B, C and viscosity eta_B;
* a massless :class:`~liquidrotor.structure.Spring` k_D (tag ``"shaft"``) from the journal to
* node ``"disk"``: the disk mass m_D (x_D, y_D) as a :class:`~liquidrotor.structure.Disk`
  without rotary inertia, with the imbalance m_e e_D (phase 0), and the external damping d_a
  to the ground (:class:`~liquidrotor.structure.Damper`);
* for a filled rotor the liquid ring (:class:`~liquidrotor.structure.RingFilling` named
  ``"ring"``, dofs x_R, y_R): m_R on the spring k_R (+ k_R2 Omega^2) with the friction law of
  eq. (9), xi and zeta over the contact line L = 2 pi R_R.

The degrees of freedom are, in this order, ``journal.x, journal.y, disk.x, disk.y`` and
``ring.x, ring.y`` when filled: those of :data:`liquidrotor.model.matrices.DOFS`. The node
positions (0 and 0.5 m) only order the nodes: the paper's model has no lengths.

Half rotor (ERRATA.md no. 7): the paper's rotor is symmetric, with two identical journals and
bearings each carrying half of it; :class:`Dimensional` describes one half (m = m_B + m_D + m_R
on one bearing, which carries m g). The structure is that half: one bearing station, under
the rotor's own gravity ``rotor.g`` (pass ``g=rotor.g`` to the structure's statics and linear
views, whose default is standard gravity).

A :class:`~liquidrotor.model.parameters.Dimensionless` rotor gets the same structure in the
units of Table 1: mass m, length C and time sqrt(C/g) (speeds are omega_bar, g = 1), so that
every entry of its matrices is a dimensionless group (m_B, k_D, d_a, ...) and the matrices are
those of eqs. (16)-(18). Its ring has the unit contact line (R = 1/(2 pi), L = 1), so that xi
and zeta are d_xi and d_zeta themselves; the ring's radius and inertia do not enter the
translations. Its film station has R = C = 1 and B = B/R (0.5 for a short bearing, whose
force does not depend on it) with eta = 2 sigma / B^3, so that the station's force scale is
sigma and its force S_m f. A model with coefficients of its own (linear, contact) has them in
Table 1's units already (``units="dimensionless"``), which are the coherent units of this
structure: the station takes them as its own (a linear bearing's force is -(K x + D x') in
m g, as the paper's Laval kernel had it), and a wall's R_B / C is the
station's R (C = 1, B = (B/R) R and eta = 2 sigma / (R B^3), so the force scale stays sigma)
for the journal's surface speed R_B omega in the friction law. A model with coefficients of
its own and no unit system to declare is refused by name.
:func:`~liquidrotor.model.matrices.matrices` takes the paper's M, D, G, K0, K1, K2 from this
structure (:meth:`~liquidrotor.structure.Structure.matrices` and
:meth:`~liquidrotor.structure.Structure.stiffness_terms`): the paper's rotor has no assembly of
its own.
"""

from __future__ import annotations

import dataclasses
import math

from ..bearings.base import BearingModel
from ..errors import ParameterError
from ..structure import Damper, Disk, FilmBearingStation, PointMass, RingFilling, Spring, Structure
from .parameters import Dimensional, Dimensionless

__all__ = ["structure_of"]

#: The ring radius of the unit contact line, 2 pi R = 1 exactly in floating point.
_UNIT_LINE_R = 1.0 / (2.0 * math.pi)


def structure_of(rotor: Dimensional | Dimensionless) -> Structure:
    """The planar structure of the paper's (half) rotor, in SI units or Table 1's.

    Parameters
    ----------
    rotor : Dimensional or Dimensionless
        The rotor: in SI units (its bearing model, geometry, masses, springs, damping,
        imbalance and ring), or its groups (the structure in units of m, C and sqrt(C/g):
        module docstring).

    Returns
    -------
    Structure
        Planar (x, y per node): journal point mass with the film bearing station, shaft
        spring, disk with imbalance and external damper, and the ring when filled (module
        docstring). Gravity is the rotor's ``g`` (1 in Table 1's units), to be passed to the
        statics.

    Raises
    ------
    ParameterError
        For anything that is not a rotor, or a Dimensionless rotor on a bearing model with
        coefficients of its own that are not declared in Table 1's units
        (``units="dimensionless"``).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.model.paper_structure import structure_of
    >>> s = structure_of(lr.presets.paper())
    >>> s.dofs
    ('journal.x', 'journal.y', 'disk.x', 'disk.y', 'ring.x', 'ring.y')
    >>> round(s.mass, 6) == round(lr.presets.paper().m, 6)  # the half rotor's mass
    True
    >>> round(structure_of(lr.presets.paper().to_dimensionless()).mass, 12)  # units of m
    1.0
    """
    return _structure(rotor, film=True)


def _structure(rotor: Dimensional | Dimensionless, film: bool) -> Structure:
    """The structure of :func:`structure_of`; without the film station for ``film=False``."""
    if isinstance(rotor, Dimensional):
        p = rotor
        m_B, m_D, k_D, d_a, imbalance = p.m_B, p.m_D, p.k_D, p.d_a, p.m_e * p.e_D
        ring = dict(m=p.m_R, k=p.k_R, xi=p.xi, zeta=p.zeta, R=p.R_R, J=p.J_R)
        station = dict(R=p.R_B, B=p.B_B, C=p.C, eta=p.eta_B) if film else None
    elif isinstance(rotor, Dimensionless):
        q = rotor
        m_B, m_D, k_D, d_a, imbalance = q.m_B, q.m_D, q.k_D, q.d_a, q.m_e * q.rho
        ring = dict(m=q.m_R, k=q.k_R, xi=q.d_xi, zeta=q.d_zeta, R=_UNIT_LINE_R, J=0.0)
        station = _table1_station(q) if film else None
    else:
        raise ParameterError(f"structure_of: rotor must be a Dimensional or Dimensionless "
                             f"rotor, got {type(rotor).__name__}")  # fmt: skip
    rings = ()
    if rotor.is_filled:
        rings = (RingFilling("disk", name="ring", k2=rotor.k_R2 or 0.0, **ring),)
    films = ()
    if station is not None:
        station.setdefault("model", rotor.bearing)
        films = (FilmBearingStation("journal", tag="bearing", **station),)
    return Structure(
        {"journal": 0.0, "disk": 0.5},
        (),
        disks=(Disk("disk", m=m_D, Id=0.0, Ip=0.0, imbalance=imbalance),),
        point_masses=(PointMass("journal", m_B),),
        films=films,
        springs=(Spring("journal", "disk", k=k_D, tag="shaft"),),
        dampers=(Damper("disk", c=d_a),),
        rings=rings,
        planar=True,
    )


def _table1_station(q: Dimensionless) -> dict:
    """Model, R, B, C, eta of the film station in Table 1's units: force scale sigma (module
    doc); a wall's R / C is the station's R (C = 1) for the journal's surface speed."""
    model = _in_structure_units(q.bearing)
    roc = getattr(model, "R_over_C", None) or 1.0
    film = getattr(model, "film", None)
    b_r = getattr(model, "B_over_R", None) or getattr(film, "B_over_R", None) or 0.5
    B = b_r * roc
    return dict(model=model, R=roc, B=B, C=1.0, eta=2.0 * q.sigma / (roc * B**3))


def _in_structure_units(b: BearingModel) -> BearingModel:
    """A Dimensionless rotor's bearing in its structure's units (mass m, length C, time
    sqrt(C/g)): a model whose coefficients are in Table 1's units (``units="dimensionless"``)
    has them in that structure's coherent units, which a station reads as its own ("SI");
    wrapped models (a wall's film) likewise. A model with coefficients of its own but no unit
    system to declare cannot be carried and is refused by name."""
    if not b.dimensional_parameters:
        return b
    if getattr(b, "units", None) != "dimensionless" or not dataclasses.is_dataclass(b):
        raise ParameterError(
            f"structure_of: the {b.model} bearing ({type(b).__name__}) of a Dimensionless "
            "rotor has coefficients of its own without units='dimensionless': they cannot be "
            "carried into the structure in Table 1's units; give the Dimensional rotor"
        )
    inner = {f.name: _in_structure_units(getattr(b, f.name)) for f in dataclasses.fields(b)
             if isinstance(getattr(b, f.name), BearingModel)}  # fmt: skip
    return dataclasses.replace(b, units="SI", **inner)
