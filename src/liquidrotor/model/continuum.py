r"""The continuous model of the liquid filling: linear whirl of the rotating annulus (section 2.3).

Set-up (Kollmann 1962, Wolf 1968, Hendricks & Morton 1979). A long cylindrical cavity of radius a
turns at the constant speed Omega about its axis; its centre moves in the plane,
z(t) = x + i y (complex, inertial frame, x down, the rotor turning from x to y). In the
unperturbed state the liquid turns rigidly with the cavity and fills delta a < r < a
(delta = filling ratio). Gravity is neglected against the centrifugal field (Omega^2 a / g is of
order omega_bar^2 a / C, i.e. 1e4 and more); the flow is plane (no end walls: a long cavity) and
surface tension is neglected. Everything below is linear in the displacement.

Frame, fields, mode. In the frame that translates with the cavity centre and turns with it,
the base state is at rest with p_0 = rho Omega^2 (r^2 - b^2)/2 (b = delta a), and the frame's
acceleration A (the centre's, in rotating coordinates A_c = e^{-i Omega t} z'') is a body force
-A = -grad(A.r). Only the first circumferential harmonic couples to the translation; a field is
Re[F(r, t) e^{-i theta}] with A.r = Re[A_c r e^{-i theta}]. The free surface is
r = b + Re[H e^{-i theta}]; the liquid's centre of mass then lies at

    z_G = z + u,   u = -c H,   c = delta^2 / (1 - delta^2)                               (C1)

(first moment of the missing annulus; H and u in the inertial representation, below). The
only force on the liquid in the plane is the wall's, so the liquid acts on the rotor with

    F = -m_F (z'' + u'')                                                                  (C2)

(m_F: the liquid's mass), for the inviscid and the viscous liquid alike.

Inviscid liquid (potential flow, closed form). In plane flow the Coriolis force has no curl,
so the perturbation vorticity is constant: a flow started from rest stays irrotational,
u = grad phi with phi = Re[alpha (r + a^2/r) e^{-i theta}] (no flow through the wall). The
Coriolis force 2 Omega e_z x grad(phi) is the gradient of
chi = Re[i alpha (r - a^2/r) e^{-i theta}], so p'/rho = -phi_t - 2 Omega chi - A.r. The
kinematic condition H_t = phi_r(b) and the dynamic one p_0(b + eta) + p'(b) = 0, i.e.
rho Omega^2 b H + p'(b) = 0, give, with
kappa = (1 - delta^2)/(1 + delta^2),

    H'' - 2 i Omega kappa H' + Omega^2 kappa H = kappa A_c          (rotating frame).       (C3)

In the inertial representation (H_I = H e^{i Omega t}, d/dt -> d/dt - i Omega, A_c -> z'') and
with (C1),

    u'' - 2 i Omega (1 + kappa) u' - Omega^2 (1 + kappa) u = -c kappa z'',
    c kappa = delta^2 / (1 + delta^2).                                                   (C4)

Closed-form consequences (the tests check them against independent computations):

* rotor held fixed: the surface waves whirl at Omega (1 + kappa +- sqrt(kappa (1 + kappa)))
  in the inertial frame, the slow and the fast wave (both forward);
* synchronous whirl z = Z e^{i Omega t}: u = c z, so F = m_F Omega^2 z / (1 - delta^2): the
  effective mass is that of the completely filled cavity, rho pi a^2 length (Kollmann 1962);
* non-rotating (Omega -> 0): u = -c kappa z, F = -m_F z'' / (1 + delta^2): the added mass of
  the annulus with a free inner surface;
* completely filled (delta -> 0): c -> 0, F = -m_F z'': rigid added mass.

Exact ring. Eliminating u'' from (C2) with (C4) splits the force into a rigid part and an
oscillator: F = -m_0 z'' + (force of a ring of mass m_R on a spring and a gyroscopic friction),
with r = u / (c kappa) the ring's offset from the disk,

    m_0 = m_F / (1 + delta^2),   m_R = m_F delta^2 / (1 + delta^2)   (m_0 + m_R = m_F),
    k_R = 2 m_R Omega^2 / (1 + delta^2),   d_xi = 0,   d_zeta = -4 m_R Omega / (1 + delta^2)   (C5)

in eq. (10)'s notation. The inviscid continuum *is* the paper's ring model with this rigid part on
the disk, a spring proportional to Omega^2 (the centrifugal field) and a gyroscopic coefficient
proportional to Omega: the "gyroscopic" friction of eq. (9) corrects the ring's Coriolis
coefficient (1 for a rigid body) to the liquid's -kappa. Constant k_R, xi, zeta can match this
at one speed only; how well they match a band of speeds is measured by
:func:`liquidrotor.fit_ring`.

Viscous liquid (linearised Navier-Stokes, Chebyshev collocation). Stream function
psi (u_r = (1/r) d psi/d theta, u_theta = -d psi/dr), mode e^{-i theta}, radius in units of a,
rho in [delta, 1], nu_bar = nu sqrt(C/g) / a^2 (time in sqrt(C/g)), L1 = d^2 + d/rho - 1/rho^2:

    d/dt L1 psi = nu_bar L1^2 psi                                           (vorticity; the
                                                                           Coriolis term drops)
    psi = psi' = 0 at rho = 1                                              (no slip)
    psi'' - psi'/rho + psi/rho^2 = 0 at rho = delta                        (no shear stress)
    H_t = u_r(delta) = -i psi(delta) / delta                               (kinematic)
    Omega^2 delta H + P(delta) - delta A_c - 2 nu_bar u_r'(delta) = 0      (normal stress)

with the reduced pressure P = p'/rho + A.r from the theta-momentum equation,
P = -i rho [u_theta,t + 2 Omega u_r - nu_bar (L_v u_theta - 2 i u_r / rho^2)],
L_v = d^2 + d/rho - 2/rho^2 (all in the rotating frame; the inertial representation replaces
d/dt by d/dt - i Omega on the liquid's variables and A_c by z''). psi is collocated at the
N + 1 Chebyshev-Gauss-Lobatto points of [delta, 1]; the three boundary conditions without
time derivatives are eliminated exactly (psi = T xi, T a basis of their null space), the
vorticity equation is imposed at the N - 3 inner points away from the ends, and the normal
stress condition is the dynamic equation of the surface. (C2) needs u'' = -c H''; the kinematic
condition gives H'' = (u_r(delta))' + i Omega u_r(delta) - Omega^2 H. The viscous model tends to
(C4) as nu_bar -> 0 (boundary layers of width sqrt(nu / Omega)) and to a rigid body turning with
the cavity (F = -m_F z'') as nu_bar -> infinity.

Conditioning. The collocated nu_bar L1^2 has entries and fast (spurious) eigenvalues of order
nu_bar N^4 / (1 - delta)^4 (about 4e4 nu_bar at N = 16), the physical modes are of order
Omega, and the strict instability of a viscous filling is weak (growth ~ 1/nu_bar at high
viscosity). The eigenvalues of E^-1 A therefore carry an absolute round-off of about
eps nu_bar N^4, so more points make the physical growth rates *worse* once the Stokes layers
are resolved. :func:`liquidrotor.analyses.liquid.eigenvalues` refines the least stable
eigenvalues by Newton's method on the row-equilibrated pencil, which brings the round-off down
to that of each row (measured against the exact Bessel solution: growth rates to 1e-9 at
N = 16-32, 5e-7 at N = 64), and :func:`default_points` takes the fewest points that resolve
the layers: choose ``n`` by it, not larger.

Both liquids are :class:`LiquidModel` s: they return complex descriptor blocks for the
first-order system E y' = A y of the liquid's states, coupled to the disk's velocity v = z'
(:meth:`LiquidModel.blocks`); :mod:`liquidrotor.analyses.liquid` joins them to the rotor.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..errors import ParameterError
from .fill import DimensionlessFill

__all__ = [
    "InviscidLiquid",
    "LiquidBlocks",
    "LiquidModel",
    "ViscousLiquid",
    "added_mass_fraction",
    "chebyshev",
    "exact_ring",
    "kappa",
    "liquid_model",
    "synchronous_mass_fraction",
    "wave_whirl_ratios",
]


def kappa(delta: float) -> float:
    """kappa = (1 - delta^2) / (1 + delta^2) of eq. (C3)."""
    return (1.0 - delta * delta) / (1.0 + delta * delta)


def wave_whirl_ratios(delta: float) -> tuple[float, float]:
    """Whirl ratios (inertial frame) of the slow and fast surface wave, rotor held fixed.

    1 + kappa -+ sqrt(kappa (1 + kappa)) (inviscid, eq. C4 with z = 0).

    Examples
    --------
    >>> [round(r, 4) for r in wave_whirl_ratios(0.5)]
    [0.6202, 2.5798]
    """
    k = kappa(delta)
    s = math.sqrt(k * (1.0 + k))
    return 1.0 + k - s, 1.0 + k + s


def added_mass_fraction(delta: float) -> float:
    """Non-rotating added mass over the liquid's mass, 1 / (1 + delta^2)."""
    return 1.0 / (1.0 + delta * delta)


def synchronous_mass_fraction(delta: float) -> float:
    """Effective mass in synchronous whirl over the liquid's mass, 1 / (1 - delta^2) (Kollmann)."""
    return 1.0 / (1.0 - delta * delta)


def exact_ring(delta: float, mass: float, omega: float) -> dict[str, float]:
    """The ring of eq. (C5) that reproduces the inviscid liquid exactly at speed ``omega``.

    Parameters
    ----------
    delta, mass : float
        Filling ratio and liquid mass (any unit of mass).
    omega : float
        Rotor speed (any unit of frequency; k_R is returned in mass * omega^2 units).

    Returns
    -------
    dict
        ``m_0`` (rigid part on the disk), ``m_R``, ``k_R``, ``d_xi`` (0) and ``d_zeta``.
    """
    q = 1.0 + delta * delta
    m_R = mass * delta * delta / q
    return {
        "m_0": mass / q,
        "m_R": m_R,
        "k_R": 2.0 * m_R * omega * omega / q,
        "d_xi": 0.0,
        "d_zeta": -4.0 * m_R * omega / q,
    }


def chebyshev(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev-Gauss-Lobatto points x_j = cos(pi j / n) and the differentiation matrix.

    Trefethen, *Spectral Methods in MATLAB* (2000), program cheb; the diagonal by the
    negative-sum trick.
    """
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.ones(n + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    D = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    D -= np.diag(D.sum(axis=1))
    return x, D


@dataclass(frozen=True)
class LiquidBlocks:
    """Complex descriptor blocks of a liquid at one speed (time in sqrt(C/g)).

    The liquid's states y obey ``E y' + e_v v' = A y`` and act on the disk with the force
    ``F = -mass v' - f_E . y' + f_A . y`` (v: the disk's complex velocity, inertial frame).
    """

    E: np.ndarray
    A: np.ndarray
    e_v: np.ndarray
    f_E: np.ndarray
    f_A: np.ndarray
    mass: float
    labels: tuple[str, ...]


class LiquidModel(ABC):
    """A liquid filling as a linear system coupled to the disk (one class per model)."""

    fill: DimensionlessFill

    @abstractmethod
    def blocks(self, omega_bar: float) -> LiquidBlocks:
        """The descriptor blocks at the rotor speed omega_bar."""

    @property
    @abstractmethod
    def name(self) -> str:
        """Short name for results ("inviscid", "viscous")."""


@dataclass(frozen=True)
class InviscidLiquid(LiquidModel):
    """Potential-flow liquid, eq. (C4): states (u, u') of the centre-of-mass offset."""

    fill: DimensionlessFill

    @property
    def name(self) -> str:
        return "inviscid"

    def blocks(self, omega_bar: float) -> LiquidBlocks:
        d, mu, W = self.fill.filling_ratio, self.fill.mass, float(omega_bar)
        k = kappa(d)
        ck = d * d / (1.0 + d * d)
        E = np.eye(2, dtype=complex)
        A = np.array([[0.0, 1.0], [W * W * (1.0 + k), 2j * W * (1.0 + k)]], dtype=complex)
        e_v = np.array([0.0, ck], dtype=complex)
        f_E = np.array([0.0, mu], dtype=complex)
        f_A = np.zeros(2, dtype=complex)
        return LiquidBlocks(E, A, e_v, f_E, f_A, mu, ("u", "u'"))


def default_points(fill: DimensionlessFill, omega_bar: float) -> int:
    """Collocation intervals resolving the Stokes layers at omega_bar (16..128).

    The fewest that resolve them: beyond, round-off of order eps nu_bar N^4 grows (module
    docstring, "Conditioning"), so a larger N is not a safer one.

    The first Chebyshev interval, (1 - delta) pi^2 / (4 N^2), is made a third of the layer
    width sqrt(nu_bar / (3 omega_bar)) of a wave at three times the rotor speed in the rotating
    frame (the fast wave's frequency there is up to about 2.5 omega).
    """
    E = fill.viscosity / max(3.0 * float(omega_bar), 1e-12)
    if E <= 0.0:
        return 128
    n = math.pi / 2.0 * math.sqrt(3.0 * (1.0 - fill.filling_ratio) / math.sqrt(E))
    return int(min(128, max(16, math.ceil(n))))


@dataclass(frozen=True)
class ViscousLiquid(LiquidModel):
    """Linearised Navier-Stokes liquid, Chebyshev collocation in r (module docstring).

    Parameters
    ----------
    fill : DimensionlessFill
        Needs ``viscosity > 0``.
    n : int
        Chebyshev intervals (N + 1 points; N >= 8).
    """

    fill: DimensionlessFill
    n: int = 32

    def __post_init__(self) -> None:
        if not self.fill.viscosity > 0.0:
            raise ParameterError(
                "viscosity must be > 0 for the viscous liquid (use InviscidLiquid for 0)"
            )
        if int(self.n) < 8:
            raise ParameterError(f"n (Chebyshev intervals) must be >= 8, got {self.n!r}")
        object.__setattr__(self, "n", int(self.n))
        object.__setattr__(self, "_ops", _operators(self.fill.filling_ratio, self.n))

    @property
    def name(self) -> str:
        return "viscous"

    def blocks(self, omega_bar: float) -> LiquidBlocks:
        o = self._ops
        d, mu, nu, W = (self.fill.filling_ratio, self.fill.mass, self.fill.viscosity,
                        float(omega_bar))  # fmt: skip
        c = d * d / (1.0 - d * d)
        m = o["T"].shape[1]
        # rows on xi (psi = T xi): u_theta, u_r, u_r' and L_v u_theta at the free surface
        ut, ur, urp, lvut = o["ut"], o["ur"], o["urp"], o["lvut"]
        E = np.zeros((m + 1, m + 1), dtype=complex)
        A = np.zeros((m + 1, m + 1), dtype=complex)
        e_v = np.zeros(m + 1, dtype=complex)
        ni = o["L1"].shape[0]
        E[:ni, :m] = o["L1"]
        A[:ni, :m] = nu * o["L1L1"] + 1j * W * o["L1"]
        # normal stress: (-i d u_theta - d v)' = -[W^2 d H + (-i d)(-i W u_theta + 2 W u_r
        #                 - nu (L_v u_theta - 2 i u_r / d^2)) - 2 nu u_r']
        r = ni
        E[r, :m] = -1j * d * ut
        e_v[r] = -d
        A[r, :m] = -(-1j * d * (-1j * W * ut + 2.0 * W * ur - nu * (lvut - 2j * ur / d**2))
                     - 2.0 * nu * urp)  # fmt: skip
        A[r, m] = -W * W * d
        # kinematic: H' = i W H + u_r(delta)
        E[m, m] = 1.0
        A[m, m] = 1j * W
        A[m, :m] = ur
        # force: F = -mu v' + mu c [u_r(delta)' + i W u_r(delta) - W^2 H]
        f_E = np.zeros(m + 1, dtype=complex)
        f_A = np.zeros(m + 1, dtype=complex)
        f_E[:m] = -mu * c * ur
        f_A[:m] = mu * c * 1j * W * ur
        f_A[m] = -mu * c * W * W
        labels = (*tuple(f"xi{j}" for j in range(m)), "H")
        return LiquidBlocks(E, A, e_v, f_E, f_A, mu, labels)


def _operators(delta: float, n: int) -> dict[str, np.ndarray]:
    """Collocation operators on [delta, 1] with the static boundary conditions eliminated."""
    x, Dx = chebyshev(n)
    h = 0.5 * (1.0 - delta)
    rho = delta + h * (x + 1.0)  # rho[0] = 1 (wall), rho[n] = delta (free surface)
    D1 = Dx / h
    D2 = D1 @ D1
    D3 = D2 @ D1
    I = np.eye(n + 1)
    R1 = np.diag(1.0 / rho)
    R2 = np.diag(1.0 / rho**2)
    L1 = D2 + R1 @ D1 - R2
    L1L1 = L1 @ L1
    C = np.vstack([I[0], D1[0], D2[n] - D1[n] / delta + I[n] / delta**2])
    T = scipy.linalg.null_space(C)
    inner = slice(2, n - 1)
    return {
        "T": T,
        "L1": L1[inner] @ T,
        "L1L1": L1L1[inner] @ T,
        "ut": -D1[n] @ T,
        "ur": -1j / delta * I[n] @ T,
        "urp": -1j * (D1[n] / delta - I[n] / delta**2) @ T,
        "lvut": -(D3[n] + D2[n] / delta - 2.0 * D1[n] / delta**2) @ T,
        "rho": rho,
    }


def liquid_model(fill: DimensionlessFill, model: str = "auto", n: int | None = None,
                 omega_bar: float = 1.0) -> LiquidModel:  # fmt: skip
    """The liquid model of a filling: "inviscid", "viscous" or "auto" (by its viscosity).

    ``n`` (viscous only) defaults to :func:`default_points` at ``omega_bar`` (pass the
    highest speed of a scan: the boundary layers are thinnest there).
    """
    if model not in ("auto", "inviscid", "viscous"):
        raise ParameterError(f"model must be 'auto', 'inviscid' or 'viscous', got {model!r}")
    if model == "inviscid" or (model == "auto" and fill.viscosity == 0.0):
        return InviscidLiquid(fill)
    return ViscousLiquid(fill, n=n or default_points(fill, omega_bar))
