"""Bearing models a rotor can run in (the choice; the compiled side is :mod:`.bearings`).

* :class:`ShortBearing` - the paper's closed-form short bearing with the Guembel condition
  (default);
* :class:`FiniteBearing` - Reynolds' equation (5b) with both terms for the rotor's B/R, Guembel
  condition, as the fast reduced-basis table of :mod:`.finite_bearing`;
* :class:`LinearBearing` - constant stiffness and damping matrices (as ROSS's bearing elements),
  F = -K x - D x' about the bearing centre;
* :class:`RigidBearing` - journals held at the bearing centre (the fixed-bearing rotor).

The TOML form is a ``[bearing]`` table with ``model = "short" | "finite" | "linear" |
"rigid"`` and the model's fields.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np

__all__ = [
    "BearingModel",
    "FiniteBearing",
    "LinearBearing",
    "RigidBearing",
    "ShortBearing",
    "bearing_from_dict",
    "bearing_to_dict",
]

SHORT, FINITE, LINEAR, RIGID, FINITE_REYNOLDS = 0, 1, 2, 3, 4


@dataclass(frozen=True)
class ShortBearing:
    """The paper's short bearing in closed form (eqs. 6-8, Guembel condition)."""

    code = SHORT
    model = "short"
    #: Largest journal eccentricity the model holds for (a run-up stops there as contact).
    eps_limit = 1.0


@dataclass(frozen=True)
class FiniteBearing:
    """Finite-length bearing, eq. (5b) with both terms (fast table).

    Parameters
    ----------
    B_over_R : float, optional
        Width over radius; a :class:`~liquidrotor.Dimensional` rotor fills it from B_B / R_B
        (and refuses a different value); a Dimensionless rotor needs it.
    n_phi, n_z : int
        Film grid: cells around the circumference, interior nodes across the width (odd).
    eps_max : float
        Largest tabulated eccentricity; beyond it the model stops like contact does.
    n_eps : int
        Table nodes, uniform in s = -log(1 - eps).
    cavitation : {"gumbel", "reynolds"}
        Guembel (the paper's; exact in the velocities, :func:`~liquidrotor.finite_bearing.\
finite_kernel`) or the Reynolds (Swift-Stieber) condition Pi >= 0 with a free boundary
        (a table over eps and the direction of the velocity combination,
        :func:`~liquidrotor.finite_bearing.reynolds_kernel`; ~n_eps x n_psi solves to build).
    n_psi : int
        Reynolds condition only: table nodes over the direction angle psi.
    """

    B_over_R: float | None = None
    n_phi: int = 72
    n_z: int = 15
    eps_max: float = 0.95
    n_eps: int = 48
    cavitation: str = "gumbel"
    n_psi: int = 64
    model = "finite"

    @property
    def code(self) -> int:
        return FINITE if self.cavitation == "gumbel" else FINITE_REYNOLDS

    @property
    def eps_limit(self) -> float:
        """The table's end eps_max: a run-up stops there as contact."""
        return self.eps_max

    def __post_init__(self) -> None:
        if self.B_over_R is not None and not (math.isfinite(self.B_over_R) and self.B_over_R > 0):
            raise ValueError(
                f"FiniteBearing.B_over_R must be finite and > 0, got {self.B_over_R!r}"
            )
        if int(self.n_phi) < 16 or int(self.n_z) < 3 or int(self.n_z) % 2 == 0:
            raise ValueError(
                f"FiniteBearing grid: need n_phi >= 16 and an odd n_z >= 3, got "
                f"n_phi={self.n_phi!r}, n_z={self.n_z!r}"
            )
        if not 0.0 < self.eps_max < 0.999:
            raise ValueError(f"FiniteBearing.eps_max must be in (0, 0.999), got {self.eps_max!r}")
        if int(self.n_eps) < 8:
            raise ValueError(f"FiniteBearing.n_eps must be >= 8, got {self.n_eps!r}")
        if self.cavitation not in ("gumbel", "reynolds"):
            raise ValueError(
                f"FiniteBearing.cavitation must be 'gumbel' or 'reynolds', got {self.cavitation!r}"
            )
        if int(self.n_psi) < 8:
            raise ValueError(f"FiniteBearing.n_psi must be >= 8, got {self.n_psi!r}")
        for n in ("n_phi", "n_z", "n_eps", "n_psi"):
            object.__setattr__(self, n, int(getattr(self, n)))

    def table(self) -> np.ndarray:
        """The kernel's table (built once per process and cached on disk)."""
        if self.B_over_R is None:
            raise ValueError(
                "FiniteBearing.B_over_R is not set (give it, or use a Dimensional rotor)"
            )
        return _table(
            self.B_over_R, self.n_phi, self.n_z, self.eps_max, self.n_eps, self.cavitation,
            self.n_psi,
        )  # fmt: skip


@lru_cache(maxsize=16)
def _table(B_over_R, n_phi, n_z, eps_max, n_eps, cavitation, n_psi):
    from .finite_bearing import build_reynolds_table, build_table

    if cavitation == "gumbel":
        t = build_table(B_over_R, n_phi, n_z, eps_max, n_eps)
    else:
        t = build_reynolds_table(B_over_R, n_phi, n_z, eps_max, n_eps, n_psi)
    t.setflags(write=False)
    return t


def _matrix(name, value) -> tuple:
    a = np.asarray(value, dtype=float)
    if a.shape != (2, 2) or not np.all(np.isfinite(a)):
        raise ValueError(f"LinearBearing.{name} must be a finite 2x2 matrix, got {value!r}")
    return tuple(tuple(float(x) for x in row) for row in a)


@dataclass(frozen=True)
class LinearBearing:
    """Constant stiffness and damping, F = -K x - D x' (x about the bearing centre).

    Parameters
    ----------
    K, D : 2x2 array_like
        [[k_xx, k_xy], [k_yx, k_yy]] in N/m and N s/m (``units="SI"``, for a Dimensional
        rotor) or in Table 1's units K C/(m g) and D sqrt(C/g)/m (``units="dimensionless"``).
        The bearing must carry the weight: K has to be invertible.
    """

    K: tuple = ((0.0, 0.0), (0.0, 0.0))
    D: tuple = ((0.0, 0.0), (0.0, 0.0))
    units: str = "SI"
    code = LINEAR
    model = "linear"
    eps_limit = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "K", _matrix("K", self.K))
        object.__setattr__(self, "D", _matrix("D", self.D))
        if self.units not in ("SI", "dimensionless"):
            raise ValueError(
                f"LinearBearing.units must be 'SI' or 'dimensionless', got {self.units!r}"
            )
        if abs(np.linalg.det(np.array(self.K))) <= 1e-300:
            raise ValueError("LinearBearing.K is singular: the bearing could not carry the weight")

    def to_dimensionless(self, m: float, C: float, g: float) -> LinearBearing:
        if self.units == "dimensionless":
            return self
        K = np.array(self.K) * C / (m * g)
        D = np.array(self.D) * math.sqrt(C / g) / m
        return LinearBearing(K, D, "dimensionless")

    def rescaled(self, s: float) -> LinearBearing:
        """The dimensionless groups for a rotor of mass m / s (K C/(m g), D sqrt(C/g)/m times s)."""
        if self.units != "dimensionless":
            raise ValueError("LinearBearing.rescaled: only dimensionless coefficients scale with m")
        return LinearBearing(np.array(self.K) * s, np.array(self.D) * s, "dimensionless")


@dataclass(frozen=True)
class RigidBearing:
    """Journals held at the bearing centre: the rotor of the fixed-bearing eigenfrequencies."""

    code = RIGID
    model = "rigid"
    eps_limit = 1.0


BearingModel = ShortBearing | FiniteBearing | LinearBearing | RigidBearing
_MODELS = {c.model: c for c in (ShortBearing, FiniteBearing, LinearBearing, RigidBearing)}


def bearing_to_dict(b: BearingModel) -> dict:
    """The TOML form: ``{"model": ..., fields}`` (None fields left out)."""
    d = {k: v for k, v in asdict(b).items() if v is not None}
    if isinstance(b, LinearBearing):
        d["K"] = [list(r) for r in b.K]
        d["D"] = [list(r) for r in b.D]
    return {"model": b.model, **d}


def bearing_from_dict(d: dict, source: str = "bearing") -> BearingModel:
    """Inverse of :func:`bearing_to_dict`, with messages naming the bad key."""
    d = dict(d)
    name = d.pop("model", "short")
    if name not in _MODELS:
        raise ValueError(f"{source}: model must be one of {sorted(_MODELS)}, got {name!r}")
    cls = _MODELS[name]
    allowed = set(cls.__dataclass_fields__)
    unknown = set(d) - allowed
    if unknown:
        raise ValueError(f"{source}: unknown key(s) {sorted(unknown)} for model {name!r}")
    return cls(**d)
