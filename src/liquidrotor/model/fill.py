"""The liquid filling from its physical data (section 2.3): what a user knows of the liquid.

A cylindrical cavity of radius a (``radius``) coaxial with the rotor holds liquid that, in the
rotating state, forms an annulus delta_F a < r < a (``filling_ratio`` delta_F = R_F / a, the
paper's ratio of the liquid's inner radius to the cavity's radius: delta_F -> 0 is a completely
filled cavity, delta_F -> 1 an empty one). The liquid has a density rho_F (or the mass it
follows from) and a dynamic viscosity eta_F (0 allowed: inviscid).

**Mass convention.** :class:`~liquidrotor.Dimensional` models one half of the symmetric rotor
(its disk mass m_D is half the disk, ERRATA.md no. 7). A :class:`LiquidFill` describes the
liquid in that same half: ``length`` is the axial length of the cavity in the modelled half
(half the cavity) and ``mass`` the liquid in it (half the liquid of the whole rotor),
m_F = rho_F pi a^2 (1 - delta_F^2) length. Ratios such as m_F / m_D are then the whole rotor's
ratios too, and the ring mass m_R of the discrete model compares with m_F directly.

Two unit systems, as for the rotor:

* :class:`LiquidFill` in SI units (m, kg, kg/m^3, Pa s);
* :class:`DimensionlessFill` with the groups of the continuous model, for a
  :class:`~liquidrotor.Dimensionless` rotor: ``mass`` = m_F / (m_B + m_D) (the empty half-rotor's
  mass, Table 1's m of the empty rotor), ``filling_ratio`` and ``viscosity`` =
  nu_F sqrt(C/g) / a^2 (nu_F = eta_F / rho_F). The Ekman number of the filling at speed
  omega_bar is E = nu_F / (omega a^2) = viscosity / omega_bar.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, fields

from ..errors import ParameterError
from ..units import is_quantity, to_si
from .parameters import MAGNITUDE, Dimensional, _finite

__all__ = ["DimensionlessFill", "LiquidFill"]


def _number(name: str, value, *, positive: bool = False, allow_zero: bool = True,
            unit: str = "") -> float:  # fmt: skip
    """The rotor's rule for a number (:func:`.parameters._finite`): a real number (not text,
    not a bool) within the magnitudes the scalings carry; a pint quantity is converted to the
    SI ``unit``."""
    if is_quantity(value):
        value = to_si(value, unit, name)
    v = _finite(name, value)
    if positive and v <= 0.0:
        raise ParameterError(f"{name} must be > 0, got {value!r}")
    if not allow_zero and v < 0.0:
        raise ParameterError(f"{name} must be >= 0, got {value!r}")
    return v


def _derived(name: str, v: float, unit: str) -> float:
    """A quantity computed from the fields: finite and within the magnitudes carried."""
    lo, hi = MAGNITUDE
    if not (math.isfinite(v) and (v == 0.0 or lo <= abs(v) <= hi)):
        raise ParameterError(
            f"the filling's {name} comes out at {v!r} {unit}, outside the magnitudes "
            f"{lo:g}..{hi:g}: check radius, length, mass and density"
        )
    return v


def _ratio(value) -> float:
    d = _number("filling_ratio", value)  # a dimensionless quantity passes
    if not 0.0 < d < 1.0:
        raise ParameterError(
            f"filling_ratio (delta_F = inner radius of the liquid / cavity radius) must lie in "
            f"(0, 1), got {value!r}"
        )
    return d


@dataclass(frozen=True)
class LiquidFill:
    """The liquid in the cavity of one half of the rotor, SI units.

    Parameters
    ----------
    radius : float
        Cavity (outer) radius a, m.
    length : float
        Axial length of the cavity in the modelled half of the rotor (half the cavity), m.
    filling_ratio : float
        delta_F = R_F / a in (0, 1): inner radius of the rotating liquid over the cavity radius.
    viscosity : float
        Dynamic viscosity eta_F, Pa s (0: inviscid).
    mass : float, optional
        Liquid in the modelled half (half the rotor's liquid), kg.
    density : float, optional
        Liquid density rho_F, kg/m^3. Give ``mass`` or ``density``; the other follows from
        m_F = rho_F pi a^2 (1 - delta_F^2) length (both may be given if they agree to 1e-9).
    rotor_radius : float, optional
        Outer radius of the rotor body around the cavity, m; the cavity must fit inside it.

    Raises
    ------
    ParameterError
        Naming the field: not a real number (text, a bool), outside the magnitudes
        1e-30..1e30 the rotor's scalings carry (:data:`~liquidrotor.model.parameters.MAGNITUDE`;
        the volume, mass, density and kinematic viscosity that follow too), delta_F outside
        (0, 1), a negative viscosity or mass, neither or inconsistent mass and density, a
        cavity larger than ``rotor_radius``. Pint quantities of the field's kind (mm, g, ...)
        are converted to SI.

    Examples
    --------
    >>> f = LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3,
    ...                density=1000.0)
    >>> round(f.mass, 4), round(f.inner_radius, 3)
    (0.7069, 0.04)
    >>> LiquidFill(radius=0.05, length=0.25, filling_ratio=1.2, viscosity=0.0, mass=1.0)
    ... # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    liquidrotor.errors.ParameterError: filling_ratio (delta_F = ...) must lie in (0, 1), got 1.2
    """

    radius: float
    length: float
    filling_ratio: float
    viscosity: float
    mass: float | None = None
    density: float | None = None
    rotor_radius: float | None = None

    def __post_init__(self) -> None:
        set_ = lambda n, v: object.__setattr__(self, n, v)  # noqa: E731
        set_("radius", _number("radius", self.radius, positive=True, unit="m"))
        set_("length", _number("length", self.length, positive=True, unit="m"))
        set_("filling_ratio", _ratio(self.filling_ratio))
        set_("viscosity", _number("viscosity", self.viscosity, allow_zero=False, unit="Pa*s"))
        if self.mass is None and self.density is None:
            raise ParameterError("give the liquid's mass (kg) or its density (kg/m^3)")
        volume = _derived(
            "liquid volume", math.pi * self.radius**2 * (1.0 - self.filling_ratio**2)
            * self.length, "m^3",
        )  # fmt: skip
        if self.mass is not None:
            set_("mass", _number("mass", self.mass, positive=True, unit="kg"))
        if self.density is not None:
            set_("density", _number("density", self.density, positive=True, unit="kg/m**3"))
        if self.mass is None:
            set_("mass", _derived("mass", self.density * volume, "kg"))
        elif self.density is None:
            set_("density", _derived("density", self.mass / volume, "kg/m^3"))
        elif abs(self.density * volume - self.mass) > 1e-9 * self.mass:
            raise ParameterError(
                f"mass = {self.mass!r} kg and density = {self.density!r} kg/m^3 disagree: the "
                f"cavity's liquid volume {volume:.6g} m^3 holds {self.density * volume:.6g} kg"
            )
        _derived("kinematic viscosity", self.viscosity / self.density, "m^2/s")
        if self.rotor_radius is not None:
            set_("rotor_radius",
                 _number("rotor_radius", self.rotor_radius, positive=True, unit="m"))  # fmt: skip
            if self.radius >= self.rotor_radius:
                raise ParameterError(
                    f"radius = {self.radius!r} m: the cavity must lie inside the rotor "
                    f"(rotor_radius = {self.rotor_radius!r} m)"
                )

    @property
    def inner_radius(self) -> float:
        """R_F = delta_F a, the liquid's free-surface radius in the rotating state, m."""
        return self.filling_ratio * self.radius

    @property
    def kinematic_viscosity(self) -> float:
        """nu_F = eta_F / rho_F, m^2/s."""
        return self.viscosity / self.density

    @property
    def full_mass(self) -> float:
        """Mass of the completely filled cavity, m_F / (1 - delta_F^2), kg (Kollmann 1962)."""
        return self.mass / (1.0 - self.filling_ratio**2)

    def ekman(self, omega: float) -> float:
        """Ekman number nu_F / (omega a^2) at a rotor speed omega.

        Parameters
        ----------
        omega : float
            Rotor speed, rad/s.

        Returns
        -------
        float
            E = nu_F / (omega a^2), dimensionless.

        Examples
        --------
        >>> f = LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3,
        ...                density=1000.0)
        >>> f"{f.ekman(1000.0):.1e}"
        '4.0e-07'
        """
        return self.kinematic_viscosity / (omega * self.radius**2)

    def replace(self, **changes) -> LiquidFill:
        """A copy with some fields changed (validated again).

        The mass follows the density if only the density or the geometry changes, unless
        ``mass`` is given.

        Parameters
        ----------
        **changes
            Field names and their new values (SI).

        Returns
        -------
        LiquidFill

        Raises
        ------
        ParameterError
            If the changed filling is not valid (see the class).

        Examples
        --------
        >>> f = LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3,
        ...                density=1000.0)
        >>> round(f.replace(length=0.5).mass / f.mass, 12)
        2.0
        """
        d = {f.name: getattr(self, f.name) for f in fields(self)}
        d.update(changes)
        if "mass" not in changes:
            d["mass"] = None if d.get("density") is not None else d["mass"]
        return LiquidFill(**d)

    def to_dimensionless(self, rotor) -> DimensionlessFill:
        """The groups of the continuous model for a rotor (its empty variant's m, C and g).

        Parameters
        ----------
        rotor : Dimensional
            The rotor the filling goes into (a filled one counts without its ring).

        Returns
        -------
        DimensionlessFill
            delta_F, m_F / (m_B + m_D) and nu_F sqrt(C/g) / a^2.

        Raises
        ------
        ParameterError
            For a rotor that is not Dimensional, or groups outside the magnitudes carried.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> f = LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3,
        ...                mass=0.7515)
        >>> round(f.to_dimensionless(lr.presets.paper()).mass, 4)  # m_F / (m_B + m_D)
        0.6832
        """
        if not isinstance(rotor, Dimensional):
            raise ParameterError(
                f"a LiquidFill (SI) needs a Dimensional rotor to form its groups, got "
                f"{type(rotor).__name__}; give a DimensionlessFill for a Dimensionless rotor"
            )
        empty = rotor.variant("empty")
        m = empty.m_B + empty.m_D
        nu_bar = self.kinematic_viscosity * math.sqrt(rotor.C / rotor.g) / self.radius**2
        try:
            return DimensionlessFill(
                filling_ratio=self.filling_ratio, mass=self.mass / m, viscosity=nu_bar
            )
        except ParameterError as exc:
            raise ParameterError(f"the filling's groups for this rotor: {exc}") from None


@dataclass(frozen=True)
class DimensionlessFill:
    """The filling's groups for the continuous model (see the module docstring).

    Parameters
    ----------
    filling_ratio : float
        delta_F in (0, 1).
    mass : float
        m_F / (m_B + m_D): liquid mass over the empty half-rotor's mass (> 0).
    viscosity : float
        nu_F sqrt(C/g) / a^2 (>= 0); the Ekman number at omega_bar is viscosity / omega_bar.

    Examples
    --------
    >>> DimensionlessFill(filling_ratio=0.5, mass=0.3, viscosity=0.0).mass
    0.3
    """

    filling_ratio: float
    mass: float
    viscosity: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "filling_ratio", _ratio(self.filling_ratio))
        object.__setattr__(self, "mass", _number("mass", self.mass, positive=True))
        object.__setattr__(
            self, "viscosity", _number("viscosity", self.viscosity, allow_zero=False)
        )

    def to_dimensionless(self, rotor=None) -> DimensionlessFill:
        """Itself (so that analyses accept either class).

        Parameters
        ----------
        rotor : Dimensional or Dimensionless, optional
            Ignored (the groups are already dimensionless).

        Returns
        -------
        DimensionlessFill
            This filling.

        Examples
        --------
        >>> f = DimensionlessFill(filling_ratio=0.5, mass=0.3, viscosity=0.0)
        >>> f.to_dimensionless() is f
        True
        """
        return self

    def replace(self, **changes) -> DimensionlessFill:
        """A copy with some fields changed (validated again).

        Parameters
        ----------
        **changes
            Field names and their new values.

        Returns
        -------
        DimensionlessFill

        Raises
        ------
        ParameterError
            If a changed field is out of range.

        Examples
        --------
        >>> DimensionlessFill(filling_ratio=0.5, mass=0.3, viscosity=0.0).replace(mass=0.4).mass
        0.4
        """
        return dataclasses.replace(self, **changes)
