"""Rotor parameters: one half of the symmetric rotor, dimensional and dimensionless (Table 1).

Two frozen dataclasses describe a rotor:

* :class:`Dimensional` in SI units, as eqs. (1), (10)-(14) use them;
* :class:`Dimensionless` with the groups of Table 1, as eqs. (15)-(18) use them.

Both validate on construction and name the offending parameter. An empty rotor
has ``m_R = 0`` and its ring parameters omitted (``None``) or zero.
``.variant(...)`` turns a filled rotor into the three models of section 3.

Conventions (ERRATA.md): x points down (gravity +x), the rotor turns from x
towards y; m = m_B + m_D (+ m_R) is the mass of one half of the rotor, carried
by one bearing; sigma = eta_B R_B B_B^3 / (2 C^2 m sqrt(C g)) (B cubed, no. 4).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields
from typing import ClassVar, Literal

from ..bearings.base import BearingModel
from ..errors import ParameterError, ShortBearingWarning, shown
from ..units import (
    check_scalar,
    hz_to_omega_bar,
    is_quantity,
    omega_bar_to_hz,
    omega_bar_to_rad_s,
    rad_s_to_omega_bar,
    to_si,
)

__all__ = [
    "IMBALANCES",
    "VARIANTS",
    "Dimensional",
    "Dimensionless",
    "ParameterError",
    "ShortBearingWarning",
    "Variant",
    "as_dimensionless",
    "check_field",
    "hz_to_omega_bar",
    "numeric_fields",
    "omega_bar_to_hz",
    "omega_bar_to_rad_s",
    "rad_s_to_omega_bar",
]


def _short_bearing() -> BearingModel:
    """The default bearing, the paper's short bearing (imported when a rotor is made: numba)."""
    from ..bearings.short import ShortBearing

    return ShortBearing()


Variant = Literal["empty", "filled", "equivalent_mass"]
Imbalance = Literal["whole_disk", "liquid_on_axis"]
#: The three rotors of section 3, in the paper's order.
VARIANTS: tuple[str, ...] = ("empty", "filled", "equivalent_mass")
#: Readings of the equivalent-mass rotor's imbalance (ERRATA.md no. 9).
IMBALANCES: tuple[str, ...] = ("whole_disk", "liquid_on_axis")


#: Magnitudes a parameter may have: the scalings of Table 1 multiply and divide a few of
#: them, which must neither overflow nor underflow a float.
MAGNITUDE = (1e-30, 1e30)


def _finite(name: str, value) -> float:
    v = check_scalar(value, name)  # a real, finite number: not text, not a bool
    lo, hi = MAGNITUDE
    if v != 0.0 and not lo <= abs(v) <= hi:
        raise ParameterError(
            f"{name} = {shown(value)} is outside the magnitudes {lo:g}..{hi:g} the scaling can "
            "carry"
        )
    return v


def _strip_units(obj, units: dict) -> None:
    """Replace pint quantities by their magnitudes in the given units (refusing other kinds)."""
    for name, unit in units.items():
        v = getattr(obj, name)
        if is_quantity(v):
            object.__setattr__(obj, name, to_si(v, unit, name))


def _positive(obj, *names: str) -> None:
    for n in names:
        if getattr(obj, n) <= 0.0:
            raise ParameterError(f"{n} must be > 0, got {getattr(obj, n)!r}")


def _nonnegative(obj, *names: str) -> None:
    for n in names:
        if getattr(obj, n) < 0.0:
            raise ParameterError(f"{n} must be >= 0, got {getattr(obj, n)!r}")


def _geometry(p: Dimensional) -> None:
    """Physical consistency of the SI parameters (thin film, ring inside the cavity)."""
    if p.C >= 0.1 * p.R_B:
        raise ParameterError(
            f"C = {p.C!r} m must be < R_B / 10 = {p.R_B / 10!r} m: Reynolds' equation (4) "
            "holds for a thin film, C << R_B"
        )
    if not p.is_filled:
        return
    if p.R_F >= p.R_R:
        raise ParameterError(
            f"R_F = {p.R_F!r} m must be < R_R = {p.R_R!r} m: the liquid's free surface lies "
            "inside its ring"
        )
    if p.J_R > p.m_R * p.R_R**2 * (1.0 + 1e-12):
        raise ParameterError(
            f"J_R = {p.J_R!r} kg m^2 must be <= m_R R_R^2 = {p.m_R * p.R_R**2!r}: no body of "
            "mass m_R inside radius R_R has a larger moment of inertia"
        )


def numeric_fields(cls_or_rotor) -> tuple[str, ...]:
    """The number-valued parameters of a rotor class (all fields but the bearing model).

    Parameters
    ----------
    cls_or_rotor : type or rotor
        :class:`Dimensional`, :class:`Dimensionless` or an instance.

    Returns
    -------
    tuple of str

    Examples
    --------
    >>> numeric_fields(Dimensionless)[:4]
    ('m_B', 'm_D', 'k_D', 'd_a')
    """
    return tuple(f.name for f in fields(cls_or_rotor) if f.name != "bearing")


def _normalise_ring(obj, ring: tuple[str, ...], required: tuple[str, ...]) -> None:
    """Coerce numbers; ring parameters are None/0 for an empty rotor, required when filled."""
    for name in numeric_fields(obj):
        v = getattr(obj, name)
        if v is None:
            continue
        object.__setattr__(obj, name, _finite(name, v))
    filled = obj.m_R > 0.0
    for n in ring:
        v = getattr(obj, n)
        if filled and v is None:
            if n in required:
                raise ParameterError(f"{n} is required for a filled rotor (m_R = {obj.m_R!r} > 0)")
            object.__setattr__(obj, n, 0.0)
        elif not filled:
            if v not in (None, 0.0):
                raise ParameterError(
                    f"{n} = {v!r} is given but m_R = 0 (empty rotor): omit it or set it to 0"
                )
            object.__setattr__(obj, n, None)


def _ring_spring(p) -> None:
    """k_R > 0, or k_R >= 0 with a speed-dependent spring k_R2 > 0 (the fitted variant)."""
    _nonnegative(p, "k_R2")
    if p.k_R2 > 0.0:
        _nonnegative(p, "k_R")
    else:
        _positive(p, "k_R")


def _check_variant(p, name: str, imbalance: str) -> None:
    if name not in VARIANTS:
        raise ParameterError(f"variant must be one of {VARIANTS}, got {name!r}")
    if imbalance not in IMBALANCES:
        raise ParameterError(f"imbalance must be one of {IMBALANCES}, got {imbalance!r}")
    if name != "empty" and not p.is_filled:
        raise ParameterError(f"variant {name!r} needs a filled rotor (m_R > 0); this one is empty")


@dataclass(frozen=True)
class Dimensional:
    """One half of the symmetric rotor in SI units (section 2, fig. 1).

    Parameters
    ----------
    m_B : float
        Journal (bearing point) mass, kg.
    m_D : float
        Disk mass (one half), kg.
    k_D : float
        Shaft stiffness between disk and journal, N/m.
    d_a : float
        External damping of the disk, N s/m.
    e_D : float
        Imbalance: offset of the disk's centre of gravity, m.
    R_B : float
        Bearing (journal) radius, m.
    B_B : float
        Bearing width, m (B_B < R_B: the short-bearing theory of eq. 6).
    C : float
        Radial clearance of the bearing, m (the length scale of Table 1).
    eta_B : float
        Oil viscosity, Pa s.
    m_R : float
        Mass of the liquid ring, kg (0 for an empty rotor).
    R_R : float
        Ring (contact line) radius, m; L = 2 pi R_R.
    J_R : float
        Moment of inertia of the ring about the axis, kg m^2.
    k_R : float
        Ring spring stiffness, N/m.
    xi, zeta : float
        Viscous and "gyroscopic" friction coefficients of eq. (9), N s/m^2.
    k_R2 : float, optional
        Speed-dependent ring spring (the fitted variant): the spring is k_R + k_R2 omega^2, kg
        (default 0: the paper's constant spring). The free-surface waves it stands for scale
        with the centrifugal field; :func:`liquidrotor.fit_ring` with ``variant="speed_squared"``
        fits it.
    R_F : float
        Inner radius of the liquid in the rotationally symmetric state, m.
    g : float
        Gravity, m/s^2 (default 9.81).
    m_e : float, optional
        Mass that carries the imbalance offset e_D (default m_D); the imbalance
        force is m_e e_D omega^2. Set by the equivalent-mass variant.
    bearing : BearingModel, optional
        The journal bearing model (:mod:`liquidrotor.bearings`): the paper's
        :class:`ShortBearing` by default, or FiniteBearing, LinearBearing, RigidBearing.

    Raises
    ------
    ParameterError
        Naming the parameter that is missing, not a finite number, outside its range or
        physically inconsistent with the others.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> p = lr.presets.paper()
    >>> round(p.m, 3), round(p.omega_bar(410.0), 3), p.variant("empty").is_filled
    (1.852, 2.601, False)
    """

    m_B: float
    m_D: float
    k_D: float
    d_a: float
    e_D: float
    R_B: float
    B_B: float
    C: float
    eta_B: float
    m_R: float = 0.0
    R_R: float | None = None
    J_R: float | None = None
    k_R: float | None = None
    xi: float | None = None
    zeta: float | None = None
    R_F: float | None = None
    g: float = 9.81
    m_e: float | None = None
    bearing: BearingModel = field(default_factory=_short_bearing)
    k_R2: float | None = None

    _RING = ("R_R", "J_R", "k_R", "xi", "zeta", "R_F", "k_R2")
    #: SI unit of every number: pint quantities given for them are converted (10 * ureg.um).
    SI_UNITS: ClassVar[dict] = {
        "m_B": "kg", "m_D": "kg", "k_D": "N/m", "d_a": "N*s/m", "e_D": "m", "R_B": "m",
        "B_B": "m", "C": "m", "eta_B": "Pa*s", "m_R": "kg", "R_R": "m", "J_R": "kg*m**2",
        "k_R": "N/m", "xi": "N*s/m**2", "zeta": "N*s/m**2", "R_F": "m", "g": "m/s**2",
        "m_e": "kg", "k_R2": "N*s**2/m",
    }  # fmt: skip

    def __post_init__(self) -> None:
        _strip_units(self, self.SI_UNITS)
        if self.m_R is None:
            object.__setattr__(self, "m_R", 0.0)
        _normalise_ring(self, self._RING, ("R_R", "J_R", "k_R", "R_F"))
        _positive(self, "m_B", "m_D", "k_D", "R_B", "B_B", "C", "eta_B", "g")
        _nonnegative(self, "d_a", "e_D", "m_R")
        if self.is_filled:
            _positive(self, "R_R", "J_R", "R_F")
            _ring_spring(self)
            _nonnegative(self, "xi")
        if self.m_e is None:
            object.__setattr__(self, "m_e", self.m_D)
        _nonnegative(self, "m_e")
        if self.m_e > (self.m_D + self.m_R) * (1.0 + 1e-12):
            raise ParameterError(
                f"m_e = {self.m_e!r} kg must be <= m_D + m_R = {self.m_D + self.m_R!r} kg: the "
                "imbalance is carried by the disk (and the liquid)"
            )
        _geometry(self)
        b = _check_bearing(self.bearing)
        object.__setattr__(
            self, "bearing",
            b.complete(units="SI", B_over_R=self.B_B / self.R_B, R_over_C=self.R_B / self.C),
        )  # fmt: skip
        try:  # every Table 1 group must come out in range too
            self.to_dimensionless()
        except ParameterError as exc:
            raise ParameterError(f"the rotor's dimensionless groups (Table 1): {exc}") from None

    # ---------------------------------------------------------------- derived
    @property
    def is_filled(self) -> bool:
        """True when the rotor carries a liquid ring (m_R > 0)."""
        return self.m_R > 0.0

    @property
    def m(self) -> float:
        """Normalising mass m = m_B + m_D (+ m_R) of Table 1, kg."""
        return self.m_B + self.m_D + self.m_R

    @property
    def L(self) -> float:
        """Contact line length 2 pi R_R, m (0 for an empty rotor)."""
        return 2.0 * math.pi * self.R_R if self.is_filled else 0.0

    @property
    def d_xi(self) -> float:
        """xi L, N s/m."""
        return self.xi * self.L if self.is_filled else 0.0

    @property
    def d_zeta(self) -> float:
        """zeta L, N s/m."""
        return self.zeta * self.L if self.is_filled else 0.0

    @property
    def time_scale(self) -> float:
        """sqrt(C/g) in s: omega_bar = omega * time_scale."""
        return math.sqrt(self.C / self.g)

    def omega_bar(self, f_hz: float) -> float:
        """Dimensionless speed omega_bar = 2 pi f sqrt(C/g) of a speed in Hz.

        Parameters
        ----------
        f_hz : float or array_like
            Rotor speed f, Hz.

        Returns
        -------
        float or numpy.ndarray
            omega_bar = omega sqrt(C/g) with this rotor's C and g.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> round(presets.paper().omega_bar(410.0), 3)
        2.601
        """
        return hz_to_omega_bar(f_hz, self.C, self.g)

    def hz(self, omega_bar: float) -> float:
        """Rotor speed in Hz of a dimensionless speed.

        Parameters
        ----------
        omega_bar : float or array_like
            omega sqrt(C/g).

        Returns
        -------
        float or numpy.ndarray
            f = omega / (2 pi), Hz.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> p = presets.paper()
        >>> round(p.hz(p.omega_bar(410.0)), 9)
        410.0
        """
        return omega_bar_to_hz(omega_bar, self.C, self.g)

    def rad_s(self, omega_bar: float) -> float:
        """Rotor speed in rad/s of a dimensionless speed.

        Parameters
        ----------
        omega_bar : float or array_like
            omega sqrt(C/g).

        Returns
        -------
        float or numpy.ndarray
            omega = omega_bar sqrt(g/C), rad/s.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> p = presets.paper()
        >>> round(p.rad_s(1.0) * p.time_scale, 12)
        1.0
        """
        return omega_bar_to_rad_s(omega_bar, self.C, self.g)

    def replace(self, **changes) -> Dimensional:
        """A copy with some parameters changed (validated again).

        Parameters
        ----------
        **changes
            Field names and their new values.

        Returns
        -------
        Dimensional

        Examples
        --------
        >>> from liquidrotor import presets
        >>> presets.paper().replace(e_D=2e-6).e_D
        2e-06
        """
        return dataclasses.replace(self, **changes)

    def with_ring(self, **changes) -> Dimensional:
        """A copy with ring parameters changed and the ring's shape kept.

        The ring's inertia follows its mass and radius, J_R = kappa m_R R_R^2 with the
        rotor's kappa = J_R / (m_R R_R^2) <= 1 (1 for a thin ring), unless ``J_R`` is
        given: changing ``m_R`` or ``R_R`` alone with :meth:`replace` could ask for a ring
        with more inertia than its mass allows.

        Parameters
        ----------
        **changes
            Fields to change (typically ``m_R``, ``R_R``).

        Returns
        -------
        Dimensional

        Examples
        --------
        >>> from liquidrotor import presets
        >>> p = presets.paper()
        >>> q = p.with_ring(m_R=0.5 * p.m_R)
        >>> round(q.J_R / p.J_R, 12)
        0.5
        """
        if self.is_filled and "J_R" not in changes:
            kappa = self.J_R / (self.m_R * self.R_R**2)
            m_r = changes.get("m_R", self.m_R)
            r_r = changes.get("R_R", self.R_R)
            if m_r:
                changes["J_R"] = kappa * m_r * r_r**2
        return dataclasses.replace(self, **changes)

    def to_dimensionless(self) -> Dimensionless:
        """The groups of Table 1 (sigma as in ERRATA.md no. 4).

        Masses in m = m_B + m_D (+ m_R), stiffnesses in m g / C, damping in m sqrt(g/C),
        rho = e_D / C, sigma = eta_B R_B B_B^3 / (2 C^2 m sqrt(C g)); the bearing model is
        converted along (:meth:`BearingModel.to_dimensionless`).

        Returns
        -------
        Dimensionless
            The same rotor in Table 1's groups.

        Raises
        ------
        ParameterError
            If a group comes out of the magnitudes a float can carry.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> q = presets.paper().to_dimensionless()
        >>> round(q.m_B + q.m_D + q.m_R, 12)
        1.0
        """
        m, C, g = self.m, self.C, self.g
        ts = math.sqrt(C / g)
        kw = dict(
            m_B=self.m_B / m,
            m_D=self.m_D / m,
            m_R=self.m_R / m,
            k_D=C / (m * g) * self.k_D,
            d_a=self.d_a / m * ts,
            rho=self.e_D / C,
            sigma=self.eta_B * self.R_B * self.B_B**3 / (2.0 * C**2 * m * math.sqrt(C * g)),
            m_e=self.m_e / m,
            bearing=self.bearing.to_dimensionless(m, C, g),
        )
        if self.is_filled:
            kw.update(
                k_R=C / (m * g) * self.k_R,
                k_R2=self.k_R2 / m,
                d_xi=self.d_xi / m * ts,
                d_zeta=self.d_zeta / m * ts,
                J_R=self.J_R / (m * self.R_R * C),
                d_R=self.xi * self.L * self.R_R / (m * math.sqrt(C * g)),
            )
        return Dimensionless(**kw)

    def with_fill(self, fill, ring) -> Dimensional:
        """The filled rotor from the liquid's physical data and a ring fitted to it.

        Parameters
        ----------
        fill : LiquidFill
            The liquid in this half of the rotor (its mass is the half's, like m_D).
        ring : RingParameters
            The ring, e.g. ``liquidrotor.fit_ring(rotor, fill, ...).ring``: its m_0 (the
            liquid's part carried rigidly by the disk) is added to the disk, whose imbalance
            m_e e_D stays that of the rotor's own disk; m_R, R_R, J_R, k_R, xi, zeta, k_R2 go
            to the ring and R_F = delta_F a.

        Returns
        -------
        Dimensional
            The filled rotor (the ring replaces any ring this rotor had).

        Raises
        ------
        ParameterError
            If m_0 + m_R is not the liquid's mass, or the arguments are of the wrong types.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> p = lr.presets.paper()
        >>> fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3,
        ...                      mass=1.0)
        >>> ring = lr.RingParameters(m_0=0.25, m_R=0.75, R_R=0.05, J_R=0.0018, k_R=1.2e8,
        ...                          xi=3100.0, zeta=1550.0)
        >>> q = p.with_fill(fill, ring)
        >>> round(q.m_D - p.m_D, 12), q.m_R, round(q.R_F, 12)  # m_0 on the disk, m_R (kg), R_F (m)
        (0.25, 0.75, 0.04)
        """
        from .fill import LiquidFill
        from .ring import RingParameters

        if not isinstance(fill, LiquidFill) or not isinstance(ring, RingParameters):
            raise ParameterError(
                "with_fill needs a LiquidFill and RingParameters (fit_ring(...).ring)"
            )
        if abs(ring.m_0 + ring.m_R - fill.mass) > 1e-9 * fill.mass:
            raise ParameterError(
                f"ring: m_0 + m_R = {ring.m_0 + ring.m_R!r} kg must be the liquid's mass "
                f"{fill.mass!r} kg"
            )
        empty = self.variant("empty")
        return dataclasses.replace(
            empty, m_D=empty.m_D + ring.m_0, m_e=empty.m_e, m_R=ring.m_R, R_R=ring.R_R,
            J_R=ring.J_R, k_R=ring.k_R, xi=ring.xi, zeta=ring.zeta, k_R2=ring.k_R2,
            R_F=fill.inner_radius,
        )  # fmt: skip

    def variant(self, name: Variant, imbalance: Imbalance = "whole_disk") -> Dimensional:
        """The empty, filled or equivalent-mass rotor of section 3.

        Parameters
        ----------
        name : {"empty", "filled", "equivalent_mass"}
            "empty" removes the liquid; "filled" is the rotor itself; "equivalent_mass"
            adds the ring's mass to the disk and removes the liquid coupling.
        imbalance : {"whole_disk", "liquid_on_axis"}
            Equivalent-mass rotor only (ERRATA.md no. 9): the heavier disk keeps the
            offset e_D (force (m_D + m_R) e_D omega^2, default), or the added liquid mass
            sits on the axis (force m_D e_D omega^2, as for the filled rotor).

        Returns
        -------
        Dimensional
            The variant (this rotor itself for "filled", or "empty" of an empty rotor).

        Raises
        ------
        ParameterError
            For an unknown name or imbalance, or a filled variant of an empty rotor.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> p = presets.paper()
        >>> eqm = p.variant("equivalent_mass")
        >>> eqm.is_filled, round(eqm.m_D - p.m_D - p.m_R, 12), eqm.m == p.m
        (False, 0.0, True)
        """
        _check_variant(self, name, imbalance)
        if name == "filled" or (name == "empty" and not self.is_filled):
            return self
        ring = dict.fromkeys(self._RING)
        if name == "empty":
            return dataclasses.replace(self, m_R=0.0, m_e=None, **ring)
        m_d = self.m_D + self.m_R
        m_e = m_d if imbalance == "whole_disk" else self.m_D
        return dataclasses.replace(self, m_D=m_d, m_R=0.0, m_e=m_e, **ring)


@dataclass(frozen=True)
class Dimensionless:
    """The dimensionless groups of Table 1 for one half of the rotor.

    Parameters
    ----------
    m_B, m_D, m_R : float
        Masses m_i / m; they must sum to 1 (m_R = 0 for an empty rotor).
    k_D, k_R : float
        Stiffnesses k_i C / (m g).
    d_a, d_xi, d_zeta : float
        Damping/friction d_i / m sqrt(C/g) with d_xi = xi L, d_zeta = zeta L.
    rho : float
        Imbalance e_D / C.
    sigma : float
        Reciprocal load parameter sigma = S_m / omega_bar (ERRATA.md no. 4);
        sigma -> infinity is the unloaded bearing.
    J_R : float
        Ring inertia J_R / (m R_R C).
    d_R : float
        Rotational damping xi L R_R / (m sqrt(C g)).
    k_R2 : float, optional
        Speed-dependent ring spring k_R2 / m: the ring spring is k_R + k_R2 omega_bar^2 in
        Table 1's units (default 0).
    m_e : float, optional
        Mass fraction carrying the imbalance (default m_D); imbalance force m_e rho omega_bar^2.
    bearing : BearingModel, optional
        As for :class:`Dimensional`; a FiniteBearing needs its B_over_R here and a
        LinearBearing units="dimensionless".

    Raises
    ------
    ParameterError
        Naming the group that is missing, not finite or outside its range (masses must sum
        to 1).

    Examples
    --------
    >>> q = Dimensionless(m_B=0.1, m_D=0.9, k_D=18.4, d_a=0.01, rho=0.02, sigma=2.0)
    >>> q.S_m(3.0), q.is_filled
    (6.0, False)
    """

    m_B: float
    m_D: float
    k_D: float
    d_a: float
    rho: float
    sigma: float
    m_R: float = 0.0
    k_R: float | None = None
    d_xi: float | None = None
    d_zeta: float | None = None
    J_R: float | None = None
    d_R: float | None = None
    m_e: float | None = None
    bearing: BearingModel = field(default_factory=_short_bearing)
    k_R2: float | None = None

    _RING = ("k_R", "d_xi", "d_zeta", "J_R", "d_R", "k_R2")

    def __post_init__(self) -> None:
        _strip_units(self, dict.fromkeys(numeric_fields(self), ""))  # dimensionless quantities
        if self.m_R is None:
            object.__setattr__(self, "m_R", 0.0)
        _normalise_ring(self, self._RING, ("k_R",))
        _positive(self, "m_B", "m_D", "k_D", "sigma")
        _nonnegative(self, "d_a", "rho", "m_R")
        total = self.m_B + self.m_D + self.m_R
        if abs(total - 1.0) > 1e-9:
            raise ParameterError(f"dimensionless masses must sum to 1: m_B + m_D + m_R = {total!r}")
        if self.is_filled:
            _ring_spring(self)
            _nonnegative(self, "d_xi", "J_R", "d_R")
        if self.m_e is None:
            object.__setattr__(self, "m_e", self.m_D)
        _nonnegative(self, "m_e")
        if self.m_e > 1.0 + 1e-12:
            raise ParameterError(
                f"m_e = {self.m_e!r} must be <= 1: the mass carrying the imbalance is part of m"
            )
        b = _check_bearing(self.bearing)
        object.__setattr__(self, "bearing", b.complete(units="dimensionless"))

    @property
    def is_filled(self) -> bool:
        """True when the rotor carries a liquid ring (m_R > 0)."""
        return self.m_R > 0.0

    def S_m(self, omega_bar: float) -> float:
        """Modified Sommerfeld number S_m = sigma * omega_bar (Table 1, ERRATA.md no. 4).

        Parameters
        ----------
        omega_bar : float or array_like
            Speed omega sqrt(C/g).

        Returns
        -------
        float or numpy.ndarray
            S_m; the bearing force in units of m g is S_m f (eq. 8).

        Examples
        --------
        >>> Dimensionless(m_B=0.1, m_D=0.9, k_D=18.4, d_a=0.0, rho=0.0, sigma=2.0).S_m(3.0)
        6.0
        """
        return self.sigma * omega_bar

    def replace(self, **changes) -> Dimensionless:
        """A copy with some parameters changed (validated again).

        Parameters
        ----------
        **changes
            Field names and their new values.

        Returns
        -------
        Dimensionless

        Examples
        --------
        >>> from liquidrotor import presets
        >>> presets.paper().to_dimensionless().replace(sigma=2.0).sigma
        2.0
        """
        return dataclasses.replace(self, **changes)

    def with_ring(self, **changes) -> Dimensionless:
        """:meth:`replace`: the groups of Table 1 carry the ring's inertia as J_R / (m R_R C)
        already (see :meth:`Dimensional.with_ring`).

        Parameters
        ----------
        **changes
            Field names and their new values.

        Returns
        -------
        Dimensionless
        """
        return dataclasses.replace(self, **changes)

    def to_dimensionless(self) -> Dimensionless:
        """Itself (so that analyses accept either class).

        Returns
        -------
        Dimensionless
            This rotor.

        Examples
        --------
        >>> q = Dimensionless(m_B=0.1, m_D=0.9, k_D=18.4, d_a=0.0, rho=0.0, sigma=2.0)
        >>> q.to_dimensionless() is q
        True
        """
        return self

    def variant(self, name: Variant, imbalance: Imbalance = "whole_disk") -> Dimensionless:
        """The empty, filled or equivalent-mass rotor of section 3 in Table 1's groups.

        The empty rotor is normalised by its own mass m_B + m_D, so every group
        that contains m is rescaled by 1 / (1 - m_R). See :meth:`Dimensional.variant`.

        Parameters
        ----------
        name : {"empty", "filled", "equivalent_mass"}
            The variant (section 3).
        imbalance : {"whole_disk", "liquid_on_axis"}
            Equivalent-mass rotor only (ERRATA.md no. 9): the imbalance force is
            (m_D + m_R) rho omega_bar^2 (default) or m_D rho omega_bar^2.

        Returns
        -------
        Dimensionless
            The variant in its own Table 1 groups.

        Raises
        ------
        ParameterError
            For an unknown name or imbalance, or a filled variant of an empty rotor.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> q = presets.paper().to_dimensionless()
        >>> e = q.variant("empty")
        >>> round(e.m_B, 12) == round(q.m_B / (1 - q.m_R), 12), e.is_filled
        (True, False)
        """
        _check_variant(self, name, imbalance)
        if name == "filled" or (name == "empty" and not self.is_filled):
            return self
        ring = dict.fromkeys(self._RING)
        if name == "empty":
            s = 1.0 / (1.0 - self.m_R)
            return dataclasses.replace(
                self,
                m_B=self.m_B * s,
                m_D=1.0 - self.m_B * s,
                m_R=0.0,
                k_D=self.k_D * s,
                d_a=self.d_a * s,
                sigma=self.sigma * s,
                m_e=self.m_e * s,
                bearing=self.bearing.rescaled(s),
                **ring,
            )
        m_d = self.m_D + self.m_R
        m_e = m_d if imbalance == "whole_disk" else self.m_D
        return dataclasses.replace(self, m_D=m_d, m_R=0.0, m_e=m_e, **ring)


def _check_bearing(b) -> BearingModel:
    if not isinstance(b, BearingModel):
        raise ParameterError(
            f"bearing must be a bearing model (liquidrotor.bearings.BearingModel: ShortBearing, "
            f"FiniteBearing, LinearBearing, RigidBearing, ...), got {b!r}"
        )
    return b


def as_dimensionless(p) -> Dimensionless:
    """Table 1's groups of either parameter class (TypeError for anything else).

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor.

    Returns
    -------
    Dimensionless

    Raises
    ------
    TypeError
        For anything else.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> as_dimensionless(presets.paper()) == presets.paper().to_dimensionless()
    True
    """
    if isinstance(p, (Dimensional, Dimensionless)):
        return p.to_dimensionless()
    raise TypeError(f"expected Dimensional or Dimensionless, got {type(p).__name__}")


def check_field(p: Dimensionless, name: str) -> None:
    """Raise ValueError unless ``name`` is a parameter of the (dimensionless) rotor.

    Parameters
    ----------
    p : Dimensionless
        The rotor.
    name : str
        A parameter name (e.g. the continuation parameter).

    Raises
    ------
    ValueError
        If ``name`` is not a number-valued field.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> check_field(presets.paper().to_dimensionless(), "sigma")  # no error
    """
    if name not in numeric_fields(p):
        raise ValueError(f"unknown continuation parameter {name!r}")
