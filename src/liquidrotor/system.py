"""System assembly: the matrices of eqs. (12)-(14) and (16)-(18), and compiled right-hand sides.

Coordinates x = [x_B, y_B, x_D, y_D, x_R, y_R] (empty rotor: the first four).
The equations of motion, eq. (11a),

    M x'' + (D + G) x' + (K + Z) x = f(t, x, x'),   K + Z = K0 + omega K1,

are written as a first-order system z = [x, x'] (plus the ring spin
[phi_R, phi_R'] of eq. (11b) for a dimensional, filled rotor). One compiled
kernel, :func:`eom_kernel`, evaluates the accelerations and their analytic
Jacobian for both forms:

(a) dimensionless at constant omega_bar, time tau = omega t, states in clearance
    units, eq. (15a): M omega_bar^2 x'' + (D + G) omega_bar x' + (K0 + K1 omega_bar) x
    = [S_m f_B + m_B, ..., m_e rho omega_bar^2 (cos tau, sin tau) + m_D, ..., m_R, 0];
(b) dimensional with a prescribed rotor angle phi_D(t), speed omega and
    acceleration alpha, eqs. (1c,d): the imbalance m_e e_D (omega^2 cos phi +
    alpha sin phi, omega^2 sin phi - alpha cos phi) and F_B in newtons.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba as nb
import numpy as np

from .bearing import bearing_scale
from .bearings import bearing_eval, kernel_data, outside
from .liquid import ring_blocks
from .parameters import Dimensional, Dimensionless

__all__ = [
    "STATUS_CONTACT",
    "STATUS_OK",
    "ConstantSpeedSystem",
    "DimensionalSystem",
    "Matrices",
    "eom_kernel",
    "matrices",
]

STATUS_OK = 0
STATUS_CONTACT = 1

_DOFS_FILLED = ("x_B", "y_B", "x_D", "y_D", "x_R", "y_R")


@dataclass(frozen=True)
class Matrices:
    """M, D, G and K + Z = K0 + omega K1 of eqs. (12)-(14) (SI) or (16)-(18) (dimensionless).

    Attributes
    ----------
    M, D, G, K0, K1 : numpy.ndarray
        n x n with n = 6 (filled) or 4 (empty, equivalent mass); rows 1-2 (journal)
        of D and G are zero (ERRATA.md no. 6).
    gravity : numpy.ndarray
        The constant part of f: [m_B, 0, m_D, 0, m_R, 0] times g (SI) or times 1.
    dofs : tuple of str
        Names of the coordinates.
    """

    M: np.ndarray
    D: np.ndarray
    G: np.ndarray
    K0: np.ndarray
    K1: np.ndarray
    gravity: np.ndarray
    dofs: tuple[str, ...]

    def K(self, omega: float) -> np.ndarray:
        """Symmetric stiffness of eq. (14) with k~ = k_R + zeta L omega."""
        k1 = 0.5 * (self.K1 + self.K1.T)
        return self.K0 + omega * k1

    def Z(self, omega: float) -> np.ndarray:
        """Skew-symmetric circulatory matrix of eq. (14)."""
        return omega * 0.5 * (self.K1 - self.K1.T)


def _assemble(m_B, m_D, m_R, k_D, k_R, d_a, d_xi, d_zeta, g) -> Matrices:
    n = 6 if m_R > 0.0 else 4
    M = np.diag([m_B, m_B, m_D, m_D, m_R, m_R][:n])
    D = np.zeros((n, n))
    G = np.zeros((n, n))
    K0 = np.zeros((n, n))
    K1 = np.zeros((n, n))
    shaft = k_D * np.kron(np.array([[1.0, -1.0], [-1.0, 1.0]]), np.eye(2))
    K0[:4, :4] += shaft
    D[2, 2] += d_a
    D[3, 3] += d_a
    if n == 6:
        blocks = ring_blocks(k_R, d_xi, d_zeta)
        D[2:, 2:] += blocks["D"]
        G[2:, 2:] += blocks["G"]
        K0[2:, 2:] += blocks["K0"]
        K1[2:, 2:] += blocks["K1"]
    grav = g * np.array([m_B, 0.0, m_D, 0.0, m_R, 0.0][:n])
    return Matrices(M, D, G, K0, K1, grav, _DOFS_FILLED[:n])


def matrices(p: Dimensional | Dimensionless) -> Matrices:
    """The MDGKZ matrices of a rotor: eqs. (12)-(14) for :class:`Dimensional`, (16)-(18) otherwise.

    For a dimensionless rotor the entries are Table 1's groups and the
    equation reads M omega_bar^2 x'' + (D + G) omega_bar x' + (K0 + K1 omega_bar) x = f.
    """
    if isinstance(p, Dimensional):
        return _assemble(p.m_B, p.m_D, p.m_R, p.k_D, p.k_R or 0.0, p.d_a, p.d_xi, p.d_zeta, p.g)
    if isinstance(p, Dimensionless):
        return _assemble(
            p.m_B, p.m_D, p.m_R, p.k_D, p.k_R or 0.0, p.d_a, p.d_xi or 0.0, p.d_zeta or 0.0, 1.0
        )
    raise TypeError(f"expected Dimensional or Dimensionless, got {type(p).__name__}")


# ------------------------------------------------------------------ kernels
@nb.njit(cache=True, inline="always")
def eom_kernel(
    q, qd, minv, Cm, K0, K1, wk, fb, lscale, wb, bcode, bdata, fext, ex, ey, acc, jq, jqd, want_jac
):
    """Accelerations M^-1 (f - C x' - (K0 + wk K1) x) and their Jacobian (compiled).

    The bearing force fb * f(x_B/l, y_B/l, x_B'/l, y_B'/l; wb) of the model (bcode, bdata)
    (:func:`liquidrotor.bearings.bearing_eval`) acts on rows 0-1, the constant force
    ``fext`` on all rows and the imbalance (ex, ey) on the disk rows 2-3. A rigid bearing
    (code 3) pins the journal: x_B'' = -(x_B + 2 x_B'), which keeps x_B = 0 from rest.
    Returns STATUS_CONTACT (and leaves the outputs unset) outside the model's domain
    (eps_B >= 1, or beyond a finite-bearing table).
    """
    n = q.size
    X = q[0] / lscale
    Y = q[1] / lscale
    if outside(bcode, bdata, X, Y):
        return 1
    r = bearing_eval(bcode, bdata, X, Y, qd[0] / lscale, qd[1] / lscale, wb, want_jac)
    for i in range(n):
        s = fext[i]
        for j in range(n):
            s -= Cm[i, j] * qd[j] + (K0[i, j] + wk * K1[i, j]) * q[j]
        acc[i] = s
    acc[0] += fb * r[0]
    acc[1] += fb * r[1]
    acc[2] += ex
    acc[3] += ey
    for i in range(n):
        acc[i] *= minv[i]
    if want_jac:
        for i in range(n):
            for j in range(n):
                jq[i, j] = -minv[i] * (K0[i, j] + wk * K1[i, j])
                jqd[i, j] = -minv[i] * Cm[i, j]
        sc = fb / lscale
        jq[0, 0] += minv[0] * sc * r[2]
        jq[0, 1] += minv[0] * sc * r[3]
        jqd[0, 0] += minv[0] * sc * r[4]
        jqd[0, 1] += minv[0] * sc * r[5]
        jq[1, 0] += minv[1] * sc * r[6]
        jq[1, 1] += minv[1] * sc * r[7]
        jqd[1, 0] += minv[1] * sc * r[8]
        jqd[1, 1] += minv[1] * sc * r[9]
    if bcode == 3:
        for i in range(2):
            acc[i] = -(q[i] + 2.0 * qd[i])
            if want_jac:
                for j in range(n):
                    jq[i, j] = 0.0
                    jqd[i, j] = 0.0
                jq[i, i] = -1.0
                jqd[i, i] = -2.0
    return 0


@nb.njit(cache=True)
def rhs_dimensionless(tau, z, minv, Cm, K0, K1, wk, fb, grav, imb, bcode, bdata, dz, jac, want_jac):
    """First-order form (a): z = [x, x'] in clearance units, time tau (compiled).

    ``imb`` is the imbalance amplitude m_e rho omega_bar^2 / (m_D omega_bar^2) premultiplied;
    the forcing on the disk rows is imb * (cos tau, sin tau).
    """
    n = minv.size
    q = z[:n]
    qd = z[n:]
    ex = imb * math.cos(tau)
    ey = imb * math.sin(tau)
    acc = dz[n:]
    jq = jac[n:, :n]
    jqd = jac[n:, n:]
    st = eom_kernel(
        q, qd, minv, Cm, K0, K1, wk, fb, 1.0, 1.0, bcode, bdata, grav, ex, ey, acc, jq, jqd,
        want_jac,
    )  # fmt: skip
    if st != 0:
        return st
    dz[:n] = qd
    if want_jac:
        jac[:n, :] = 0.0
        for i in range(n):
            jac[i, n + i] = 1.0
    return 0


@nb.njit(cache=True, inline="always")
def rhs_dimensional(
    t, z, phi, om, al, minv, Cm, K0, K1, fb, lscale, grav, imb, spin, bcode, bdata, dz, jac,
    want_jac,
):  # fmt: skip
    """First-order form (b): SI states [x, x', (phi_R, phi_R')], prescribed phi_D(t) (compiled).

    ``phi, om, al`` are the rotor angle (rad), speed (rad/s) and angular
    acceleration (rad/s^2) at t; ``imb`` = m_e e_D; ``spin`` = xi L R_R^2 / J_R
    (0 for an empty rotor, whose state has no ring spin).
    """
    n = minv.size
    q = z[:n]
    qd = z[n : 2 * n]
    c = math.cos(phi)
    s = math.sin(phi)
    ex = imb * (om * om * c + al * s)
    ey = imb * (om * om * s - al * c)
    acc = dz[n : 2 * n]
    jq = jac[n : 2 * n, :n]
    jqd = jac[n : 2 * n, n : 2 * n]
    st = eom_kernel(
        q, qd, minv, Cm, K0, K1, om, fb, lscale, om, bcode, bdata, grav, ex, ey, acc, jq, jqd,
        want_jac,
    )  # fmt: skip
    if st != 0:
        return st
    dz[:n] = qd
    m = z.size
    if m > 2 * n:
        dz[2 * n] = z[2 * n + 1]
        dz[2 * n + 1] = spin * (om - z[2 * n + 1])
    if want_jac:
        jac[:n, :] = 0.0
        for i in range(n):
            jac[i, n + i] = 1.0
        for i in range(2 * n, m):
            for j in range(m):
                jac[i, j] = 0.0
            for j in range(2 * n):
                jac[j, i] = 0.0
        if m > 2 * n:
            jac[2 * n, 2 * n + 1] = 1.0
            jac[2 * n + 1, 2 * n + 1] = -spin
    return 0


@nb.njit(cache=True, inline="always")
def rhs_dimensional_dt(
    t, z, phi, om, al, jerk, minv, Cm, K0, K1, fb, lscale, grav, imb, spin, bcode, bdata, dt_out
):
    """Explicit time derivative d(dz/dt)/dt of :func:`rhs_dimensional` (compiled).

    The right-hand side depends on t through phi_D(t), omega(t), alpha(t): the
    imbalance of eqs. (1c,d), the speed in the bearing force and in K1, and the
    ring spin. ``jerk`` is alpha'. Needed by Rosenbrock methods. Returns the status.
    """
    n = minv.size
    X = z[0] / lscale
    Y = z[1] / lscale
    if outside(bcode, bdata, X, Y):
        return 1
    r = bearing_eval(bcode, bdata, X, Y, z[n] / lscale, z[n + 1] / lscale, om, False)
    for i in range(z.size):
        dt_out[i] = 0.0
    for i in range(n):
        s = 0.0
        for j in range(n):
            s -= K1[i, j] * z[j]
        dt_out[n + i] = s * al
    c = math.cos(phi)
    s_ = math.sin(phi)
    dt_out[n + 2] += imb * (3.0 * om * al * c + (jerk - om**3) * s_)
    dt_out[n + 3] += imb * (3.0 * om * al * s_ + (om**3 - jerk) * c)
    dt_out[n] += fb * r[10] * al
    dt_out[n + 1] += fb * r[11] * al
    for i in range(n):
        dt_out[n + i] *= minv[i]
    if z.size > 2 * n:
        dt_out[2 * n + 1] = spin * al
    return 0


def _contact_error(z: np.ndarray, lscale: float):
    from .bearing import BearingContactError

    eps = math.hypot(z[0], z[1]) / lscale
    return BearingContactError(
        f"journal eccentricity eps_B = {eps:.6g} >= 1: the journal touches the bearing wall"
    )


@dataclass(frozen=True)
class ConstantSpeedSystem:
    """Dimensionless first-order system (a) at constant omega_bar, time tau (eq. 15a).

    States z = [x_B, y_B, x_D, y_D, (x_R, y_R), x_B', ...] in clearance units;
    ``rhs`` and ``jac`` follow the ``solve_ivp`` convention ``f(tau, z)``.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> sys = ConstantSpeedSystem(presets.paper().to_dimensionless(), 3.0)
    >>> sys.n_states
    12
    """

    p: Dimensionless
    omega_bar: float
    minv: np.ndarray = field(init=False, repr=False)
    Cm: np.ndarray = field(init=False, repr=False)
    K0: np.ndarray = field(init=False, repr=False)
    K1: np.ndarray = field(init=False, repr=False)
    grav: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        p = self.p.to_dimensionless()
        object.__setattr__(self, "p", p)
        w = float(self.omega_bar)
        if not (math.isfinite(w) and w > 0.0):
            raise ValueError(f"omega_bar must be a finite number > 0, got {self.omega_bar!r}")
        mats = matrices(p)
        w2 = w * w
        object.__setattr__(self, "minv", 1.0 / (np.diag(mats.M) * w2))
        object.__setattr__(self, "Cm", (mats.D + mats.G) * w)
        object.__setattr__(self, "K0", mats.K0)
        object.__setattr__(self, "K1", mats.K1)
        object.__setattr__(self, "grav", mats.gravity.copy())

    @property
    def n_dof(self) -> int:
        return self.minv.size

    @property
    def n_states(self) -> int:
        return 2 * self.minv.size

    @property
    def state_labels(self) -> tuple[str, ...]:
        d = _DOFS_FILLED[: self.n_dof]
        return d + tuple(s + "'" for s in d)

    @property
    def imbalance(self) -> float:
        """Amplitude m_e rho omega_bar^2 of the imbalance forcing."""
        return self.p.m_e * self.p.rho * self.omega_bar**2

    def args(self, rho: float | None = None) -> tuple:
        """Arguments of :func:`rhs_dimensionless` after (tau, z)."""
        imb = self.imbalance if rho is None else self.p.m_e * rho * self.omega_bar**2
        w = float(self.omega_bar)
        fb = self.p.sigma * w
        code, data = kernel_data(self.p.bearing, force_scale=fb, lscale=1.0, velocity_scale=w)
        return (self.minv, self.Cm, self.K0, self.K1, w, fb, self.grav, imb, code, data)

    def _eval(self, tau, z, want_jac, rho=None):
        z = np.ascontiguousarray(z, dtype=float)
        dz = np.empty(self.n_states)
        jac = np.empty((self.n_states, self.n_states))
        st = rhs_dimensionless(float(tau), z, *self.args(rho), dz, jac, want_jac)
        if st != STATUS_OK:
            raise _contact_error(z, 1.0)
        return dz, jac

    def rhs(self, tau: float, z: np.ndarray) -> np.ndarray:
        """dz/dtau."""
        return self._eval(tau, z, False)[0]

    def jac(self, tau: float, z: np.ndarray) -> np.ndarray:
        """Analytic Jacobian d(dz/dtau)/dz."""
        return self._eval(tau, z, True)[1]


@dataclass(frozen=True)
class DimensionalSystem:
    """Dimensional first-order system (b) in SI units with a prescribed rotor angle.

    States z = [x (m), x' (m/s), (phi_R, phi_R')] with the ring spin of eq. (11b)
    for a filled rotor. ``rhs(t, z, phi, omega, alpha)`` takes the rotor angle,
    speed and angular acceleration at t.
    """

    p: Dimensional
    minv: np.ndarray = field(init=False, repr=False)
    Cm: np.ndarray = field(init=False, repr=False)
    K0: np.ndarray = field(init=False, repr=False)
    K1: np.ndarray = field(init=False, repr=False)
    grav: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if not isinstance(self.p, Dimensional):
            raise TypeError(
                "DimensionalSystem needs a Dimensional rotor (SI units); "
                f"got {type(self.p).__name__}"
            )
        mats = matrices(self.p)
        object.__setattr__(self, "minv", 1.0 / np.diag(mats.M))
        object.__setattr__(self, "Cm", mats.D + mats.G)
        object.__setattr__(self, "K0", mats.K0)
        object.__setattr__(self, "K1", mats.K1)
        object.__setattr__(self, "grav", mats.gravity.copy())

    @property
    def n_dof(self) -> int:
        return self.minv.size

    @property
    def n_states(self) -> int:
        return 2 * self.n_dof + (2 if self.p.is_filled else 0)

    @property
    def state_labels(self) -> tuple[str, ...]:
        d = _DOFS_FILLED[: self.n_dof]
        extra = ("phi_R", "phi_R'") if self.p.is_filled else ()
        return d + tuple(s + "'" for s in d) + extra

    @property
    def spin_rate(self) -> float:
        p = self.p
        return p.xi * p.L * p.R_R**2 / p.J_R if p.is_filled else 0.0

    def args(self) -> tuple:
        """Arguments of :func:`rhs_dimensional` after (t, z, phi, om, al)."""
        p = self.p
        fb = bearing_scale(p.R_B, p.B_B, p.C, p.eta_B)
        code, data = kernel_data(p.bearing, force_scale=fb, lscale=p.C, velocity_scale=1.0)
        return (
            self.minv, self.Cm, self.K0, self.K1, fb, p.C, self.grav, p.m_e * p.e_D,
            self.spin_rate, code, data,
        )  # fmt: skip

    def _eval(self, t, z, phi, omega, alpha, want_jac):
        z = np.ascontiguousarray(z, dtype=float)
        dz = np.empty(self.n_states)
        jac = np.empty((self.n_states, self.n_states))
        st = rhs_dimensional(
            float(t), z, float(phi), float(omega), float(alpha), *self.args(), dz, jac, want_jac
        )
        if st != STATUS_OK:
            raise _contact_error(z, self.p.C)
        return dz, jac

    def rhs(self, t, z, phi, omega, alpha) -> np.ndarray:
        """dz/dt in SI units."""
        return self._eval(t, z, phi, omega, alpha, False)[0]

    def jac(self, t, z, phi, omega, alpha) -> np.ndarray:
        """Analytic Jacobian d(dz/dt)/dz."""
        return self._eval(t, z, phi, omega, alpha, True)[1]
