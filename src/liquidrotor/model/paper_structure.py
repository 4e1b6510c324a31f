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
"""

from __future__ import annotations

from ..errors import ParameterError
from ..structure import Damper, Disk, FilmBearingStation, PointMass, RingFilling, Spring, Structure
from .parameters import Dimensional, Dimensionless

__all__ = ["structure_of"]


def structure_of(rotor: Dimensional) -> Structure:
    """The planar structure of the paper's (half) rotor, in SI units.

    Parameters
    ----------
    rotor : Dimensional
        The rotor in SI units (its bearing model, geometry, masses, springs, damping,
        imbalance and ring).

    Returns
    -------
    Structure
        Planar (x, y per node): journal point mass with the film bearing station, shaft
        spring, disk with imbalance and external damper, and the ring when filled (module
        docstring). Gravity is the rotor's ``g``, to be passed to the statics.

    Raises
    ------
    ParameterError
        For a :class:`Dimensionless` rotor (it has no clearance or gravity to give SI
        units) or anything that is not a rotor.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.model.paper_structure import structure_of
    >>> s = structure_of(lr.presets.paper())
    >>> s.dofs
    ('journal.x', 'journal.y', 'disk.x', 'disk.y', 'ring.x', 'ring.y')
    >>> round(s.mass, 6) == round(lr.presets.paper().m, 6)  # the half rotor's mass
    True
    """
    if isinstance(rotor, Dimensionless):
        raise ParameterError(
            "structure_of: rotor must be a Dimensional rotor (SI units); a "
            "Dimensionless one has no clearance C or gravity g to scale by"
        )
    if not isinstance(rotor, Dimensional):
        raise ParameterError(f"structure_of: rotor must be a Dimensional rotor, "
                             f"got {type(rotor).__name__}")  # fmt: skip
    p = rotor
    rings = ()
    if p.is_filled:
        rings = (RingFilling("disk", m=p.m_R, k=p.k_R, xi=p.xi, zeta=p.zeta, R=p.R_R, J=p.J_R,
                             k2=p.k_R2 or 0.0, name="ring"),)  # fmt: skip
    return Structure(
        {"journal": 0.0, "disk": 0.5},
        (),
        disks=(Disk("disk", m=p.m_D, Id=0.0, Ip=0.0, imbalance=p.m_e * p.e_D),),
        point_masses=(PointMass("journal", p.m_B),),
        films=(
            FilmBearingStation(
                "journal", p.bearing, R=p.R_B, B=p.B_B, C=p.C, eta=p.eta_B, tag="bearing"
            ),
        ),
        springs=(Spring("journal", "disk", k=p.k_D, tag="shaft"),),
        dampers=(Damper("disk", c=p.d_a),),
        rings=rings,
        planar=True,
    )
