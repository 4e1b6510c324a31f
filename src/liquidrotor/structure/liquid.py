r"""A continuous liquid filling on a disk node: the cavity's physical data at a node.

A :class:`LiquidFilling` is a coaxial cylindrical cavity of radius a (``radius``) and axial
length ``length`` in the rotor at a node, holding liquid that forms, in the rotating state, an
annulus delta a < r < a (``filling_ratio`` delta), of density rho (or the mass it follows from,
m_F = rho pi a^2 (1 - delta^2) length) and dynamic viscosity eta (0: inviscid). These are the
fields of :class:`liquidrotor.LiquidFill`, which describes the paper's half rotor; here the
filling belongs to one node of any rotor.

In the structure's matrices the filling is its mass m_F carried rigidly by the node's
translations (x, y): the statics see the filled rotor's weight, and the views that do not know
the liquid's dynamics (modes, Campbell diagram, run-ups) see the filling turning with the
cavity as a rigid body (the limit of a very viscous liquid). Its dynamics, the surface waves of
the continuum (inviscid potential flow or linearised Navier-Stokes), enter through
:func:`liquidrotor.continuum_stability`, which adds the continuum's first-order blocks
(:mod:`liquidrotor.model.continuum`) to the structure's linearised system at each speed,
coupled to the node's x and y: the force on the node is -m_F (z'' + u''), u the liquid's
centre-of-mass offset (eq. C2 there), of which the structure already holds -m_F z''.

Why the physical fields and not a :class:`~liquidrotor.LiquidFill` object: the structural
model sits below the paper's model (``structure`` imports nothing of ``model``), and a rotor
file's ``[[liquid]]`` table must build the element in this layer. The analysis builds the
``LiquidFill`` groups from these fields.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ParameterError
from ._checks import name, number

__all__ = ["LiquidFilling"]


@dataclass(frozen=True)
class LiquidFilling:
    """A continuous liquid filling in a cavity at a node (module docstring).

    Parameters
    ----------
    node : str
        The node (a disk's) whose cavity holds the liquid.
    radius : float
        Cavity radius a, m (> 0).
    length : float
        Axial length of the cavity, m (> 0).
    filling_ratio : float
        delta = inner radius of the rotating liquid / cavity radius, in (0, 1).
    viscosity : float
        Dynamic viscosity eta, Pa s (>= 0; 0 is inviscid).
    mass : float, optional
        The liquid's mass m_F, kg (> 0).
    density : float, optional
        Its density rho, kg/m^3 (> 0). Give ``mass`` or ``density`` (both if they agree to
        1e-9): the other follows from m_F = rho pi a^2 (1 - delta^2) length.
    name : str, optional
        A name for messages and drawings (default ``"liquid_<node>"``).

    Raises
    ------
    ParameterError
        Naming the filling and the field: a number that is not finite or out of range,
        neither or disagreeing mass and density.

    Examples
    --------
    >>> from liquidrotor.structure import LiquidFilling
    >>> f = LiquidFilling("bowl", radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3,
    ...                   density=1000.0)
    >>> round(f.mass, 4), f.name
    (0.7069, 'liquid_bowl')
    """

    node: str
    radius: float
    length: float
    filling_ratio: float
    viscosity: float
    mass: float | None = None
    density: float | None = None
    name: str | None = None

    def __post_init__(self) -> None:
        owner = f"LiquidFilling at node {self.node!r}"
        name(owner, "node", self.node)
        put = object.__setattr__
        put(self, "radius", number(owner, "radius", self.radius, lo=0.0, strict=True, unit="m"))
        put(self, "length", number(owner, "length", self.length, lo=0.0, strict=True, unit="m"))
        d = number(owner, "filling_ratio", self.filling_ratio, lo=0.0, strict=True)
        if d >= 1.0:
            raise ParameterError(f"{owner}: filling_ratio (inner radius of the liquid / cavity "
                                 f"radius) must lie in (0, 1), got {d:g}")  # fmt: skip
        put(self, "filling_ratio", d)
        put(self, "viscosity", number(owner, "viscosity", self.viscosity, lo=0.0, unit="Pa s"))
        volume = math.pi * self.radius**2 * (1.0 - d * d) * self.length
        given = {k: getattr(self, k) for k in ("mass", "density") if getattr(self, k) is not None}
        if not given:
            raise ParameterError(f"{owner}: give the liquid's mass (kg) or its density (kg/m^3)")
        for k, unit in (("mass", "kg"), ("density", "kg/m^3")):
            if k in given:
                put(self, k, number(owner, k, given[k], lo=0.0, strict=True, unit=unit))
        if self.mass is None:
            put(self, "mass", self.density * volume)
        elif self.density is None:
            put(self, "density", self.mass / volume)
        elif abs(self.density * volume - self.mass) > 1e-9 * self.mass:
            raise ParameterError(f"{owner}: mass = {self.mass:g} kg and density = "
                                 f"{self.density:g} kg/m^3 disagree: the liquid's volume "
                                 f"{volume:.6g} m^3 holds {self.density * volume:.6g} kg")
        put(self, "name", name(owner, "name", f"liquid_{self.node}" if self.name is None
                               else self.name))  # fmt: skip

    @property
    def kinematic_viscosity(self) -> float:
        """nu = eta / rho, m^2/s."""
        return self.viscosity / self.density
