"""Forced model problems with known Floquet multipliers and bifurcations (closed form)."""

import math

import numba as nb
import numpy as np

from liquidrotor.continuation import ForcedProblem
from liquidrotor.continuation.flow import flow


@nb.njit
def oscillator_rhs(tau, z, args, dz, jac, want):
    """x'' + 2 zeta w0 x' + w0^2 x = F cos(tau)."""
    w0, zeta, F = args
    dz[0] = z[1]
    dz[1] = -2 * zeta * w0 * z[1] - w0 * w0 * z[0] + F * math.cos(tau)
    if want:
        jac[0, 0] = 0.0
        jac[0, 1] = 1.0
        jac[1, 0] = -w0 * w0
        jac[1, 1] = -2 * zeta * w0
    return 0


def oscillator(zeta=0.05, F=0.3):
    return ForcedProblem(oscillator_rhs, 2, lambda w0: (w0, zeta, F), "w0", (0, 1, 0, 1))


@nb.njit
def torus_rhs(tau, z, args, dz, jac, want):
    """Forced oscillator (x, x') plus an autonomous Hopf oscillator (u, v) with rate mu.

    The periodic orbit has u = v = 0; its multipliers are those of the oscillator and
    exp(2 pi (mu +- i w)): a Neimark-Sacker point at mu = 0 with angle 2 pi w. With the cubic
    term s r^2 (u, v) (s = -1 by default) the radius obeys r' = mu r + s r^3, so the period map
    at mu = 0 is r -> r + 2 pi s r^3: in w = (u + i v) / sqrt(2) (|q| = 1) the normal-form
    coefficient is d = 4 pi s.
    """
    mu, w, sgn = args
    dz[0] = z[1]
    dz[1] = -0.2 * z[1] - 2.0 * z[0] - z[0] ** 3 + 0.5 * math.cos(tau)
    r2 = z[2] * z[2] + z[3] * z[3]
    dz[2] = mu * z[2] - w * z[3] + sgn * r2 * z[2]
    dz[3] = w * z[2] + mu * z[3] + sgn * r2 * z[3]
    if want:
        for i in range(4):
            for j in range(4):
                jac[i, j] = 0.0
        jac[0, 1] = 1.0
        jac[1, 0] = -2.0 - 3.0 * z[0] ** 2
        jac[1, 1] = -0.2
        jac[2, 2] = mu + sgn * (r2 + 2 * z[2] * z[2])
        jac[2, 3] = -w + sgn * 2 * z[2] * z[3]
        jac[3, 2] = w + sgn * 2 * z[2] * z[3]
        jac[3, 3] = mu + sgn * (r2 + 2 * z[3] * z[3])
    return 0


def torus(w=0.3, sgn=-1.0):
    return ForcedProblem(torus_rhs, 4, lambda mu: (mu, w, sgn), "mu", (0, 1, 2, 3))


@nb.njit
def saddle_rhs(tau, z, args, dz, jac, want):
    """u' = mu u, v' = (mu - 1) v, x' = -x + cos tau: real pair with product 1 at mu = 1/2."""
    mu = args[0]
    dz[0] = mu * z[0]
    dz[1] = (mu - 1.0) * z[1]
    dz[2] = -z[2] + math.cos(tau)
    if want:
        for i in range(3):
            for j in range(3):
                jac[i, j] = 0.0
        jac[0, 0] = mu
        jac[1, 1] = mu - 1.0
        jac[2, 2] = -1.0
    return 0


def saddle():
    return ForcedProblem(saddle_rhs, 3, lambda mu: (mu,), "mu", (0, 1, 0, 1))


@nb.njit
def flip_rhs(tau, z, args, dz, jac, want):
    """w' = (J/2 + R(tau/2) diag(mu, -1) R(tau/2)^T) w + s |w|^2 w: multipliers -exp(2 pi mu),
    -exp(-2 pi).

    A period doubling at mu = 0. A forced scalar x' = -x + cos(tau) rides along. In the frame
    xi = R(tau/2)^T w the system is autonomous, xi_1' = mu xi_1 + s |xi|^2 xi_1, and
    w(tau + 2 pi) = -xi: for s = -1 (default) the period-2 orbit is xi = (+-sqrt(mu), 0)
    (amplitude sqrt(mu), period 4 pi) and at mu = 0 the period map is w -> -w + 2 pi (-s) w^3 on
    q = (1, 0, 0): the flip coefficient is c = -2 pi s.
    """
    mu, sgn = args
    c = math.cos(0.5 * tau)
    s = math.sin(0.5 * tau)
    # R D R^T with D = diag(mu, -1)
    a11 = mu * c * c - s * s
    a12 = (mu + 1.0) * c * s
    a22 = mu * s * s - c * c
    A00 = a11
    A01 = a12 - 0.5
    A10 = a12 + 0.5
    A11 = a22
    cub = z[0] * z[0] + z[1] * z[1]
    dz[0] = A00 * z[0] + A01 * z[1] + sgn * cub * z[0]
    dz[1] = A10 * z[0] + A11 * z[1] + sgn * cub * z[1]
    dz[2] = -z[2] + math.cos(tau)
    if want:
        jac[0, 0] = A00 + sgn * (cub + 2 * z[0] * z[0])
        jac[0, 1] = A01 + sgn * 2 * z[0] * z[1]
        jac[1, 0] = A10 + sgn * 2 * z[0] * z[1]
        jac[1, 1] = A11 + sgn * (cub + 2 * z[1] * z[1])
        jac[0, 2] = jac[1, 2] = jac[2, 0] = jac[2, 1] = 0.0
        jac[2, 2] = -1.0
    return 0


def flip(sgn=-1.0):
    return ForcedProblem(flip_rhs, 3, lambda mu: (mu, sgn), "mu", (0, 1, 2, 2))


@nb.njit
def fold_rhs(tau, z, args, dz, jac, want):
    """x' = lam - x^2, y' = -y + cos tau: equilibria x = +-sqrt(lam), a fold at lam = 0."""
    lam = args[0]
    dz[0] = lam - z[0] * z[0]
    dz[1] = -z[1] + math.cos(tau)
    if want:
        jac[0, 0] = -2.0 * z[0]
        jac[0, 1] = 0.0
        jac[1, 0] = 0.0
        jac[1, 1] = -1.0
    return 0


def fold():
    return ForcedProblem(fold_rhs, 2, lambda lam: (lam,), "lam", (0, 1, 0, 1))


def oscillator_steady_state(w0, zeta, F):
    """x = Re(A e^{i tau}), A = F / (w0^2 - 1 + 2 i zeta w0): state at tau = 0."""
    A = F / (w0 * w0 - 1.0 + 2j * zeta * w0)
    return np.array([A.real, (1j * A).real])


@nb.njit
def flip2_rhs(tau, z, args, dz, jac, want):
    """:func:`flip_rhs` with mu replaced by mu - c^2: a curve of PD points mu = c^2."""
    mu, c = args
    return flip_rhs(tau, z, (mu - c * c, -1.0), dz, jac, want)


@nb.njit
def fold2_rhs(tau, z, args, dz, jac, want):
    """:func:`fold_rhs` with lam replaced by lam - c: a curve of folds lam = c."""
    lam, c = args
    return fold_rhs(tau, z, (lam - c,), dz, jac, want)


@nb.njit
def adler_rhs(tau, z, args, dz, jac, want):
    """z' = (mu + i w) z - |z|^2 z - i eps z Im(z^5 e^{-i tau}), z = u + i v: a forced Hopf
    oscillator whose circle r = sqrt(mu) carries Adler's equation for phi = 5 theta - tau.

    The forcing term is normal to z, so r' = mu r - r^3 exactly and the circle r^2 = mu is
    invariant; on it theta' = w - eps mu^(5/2) sin(phi), i.e. phi' = D - A sin(phi) with the
    detuning D = 5 w - 1 and A = 5 eps mu^(5/2) (Adler 1946). For |D| < A phi locks: theta
    advances 2 pi / 5 per forcing period, the stroboscopic section is a period-5 orbit with
    rotation number exactly 1/5. For |D| > A phi drifts at the mean rate sign(D)
    sqrt(D^2 - A^2) and the rotation number of the section is (1 + sign(D) sqrt(D^2 - A^2)) / 5.
    The origin is the forced periodic orbit, with multipliers exp(2 pi (mu +- i w)).
    """
    mu, w, eps = args
    u, v = z[0], z[1]
    zc = complex(u, v)
    z4 = zc * zc * zc * zc
    rot = complex(math.cos(tau), -math.sin(tau))
    S = (z4 * zc * rot).imag
    r2 = u * u + v * v
    dz[0] = mu * u - w * v - r2 * u + eps * v * S
    dz[1] = w * u + mu * v - r2 * v - eps * u * S
    if want:
        h = 5.0 * z4 * rot  # d(z^5 e^{-i tau})/dz: dS/du = Im h, dS/dv = Re h
        jac[0, 0] = mu - r2 - 2 * u * u + eps * v * h.imag
        jac[0, 1] = -w - 2 * u * v + eps * S + eps * v * h.real
        jac[1, 0] = w - 2 * u * v - eps * S - eps * u * h.imag
        jac[1, 1] = mu - r2 - 2 * v * v - eps * u * h.real
    return 0


def adler(mu=0.04, eps=0.0):
    """:func:`adler_rhs` in the parameter w (the oscillator's frequency)."""
    return ForcedProblem(adler_rhs, 2, lambda w: (mu, w, eps), "w", (0, 1, 0, 1), None,
                         lambda w: np.zeros(2))  # fmt: skip


@nb.njit(cache=True)
def chain_rhs(tau, z, args, dz, jac, want):
    """N uncoupled oscillators in second-order form z = (x_1..x_N, x_1'..x_N'):

        x_k'' + c_k x_k' + (d_k + e_k cos tau) x_k + b_k x_k^3 + g_k x_k^2 x_k' = F_k cos tau

    with c_k = c0_k + c1_k lam and d_k = d0_k + d1_k lam (lam = args[0], the other entries of
    ``args`` arrays of length N). Uncoupled, so the monodromy is block diagonal and each block's
    multipliers are those of its own 2-state oscillator: the bifurcations of the 2N-state chain
    are those of its blocks (a damped Mathieu block has its period doubling on the trivial orbit,
    a block with c_k = -2 lam its Neimark-Sacker point at lam = 0 in closed form).
    """
    lam, c0, c1, d0, d1, e, b, g, F = args
    N = c0.size
    ct = math.cos(tau)
    for k in range(N):
        x = z[k]
        v = z[N + k]
        ck = c0[k] + c1[k] * lam
        dk = d0[k] + d1[k] * lam + e[k] * ct
        dz[k] = v
        dz[N + k] = -ck * v - dk * x - b[k] * x * x * x - g[k] * x * x * v + F[k] * ct
    if want:
        for i in range(2 * N):
            for j in range(2 * N):
                jac[i, j] = 0.0
        for k in range(N):
            x = z[k]
            v = z[N + k]
            jac[k, N + k] = 1.0
            stiff = d0[k] + d1[k] * lam + e[k] * ct
            jac[N + k, k] = -stiff - 3.0 * b[k] * x * x - 2.0 * g[k] * x * v
            jac[N + k, N + k] = -(c0[k] + c1[k] * lam) - g[k] * x * x
    return 0


@nb.njit(cache=True)
def chain_flow(z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
    """The RK4 flow specialised for :func:`chain_rhs` (cached across processes)."""
    return flow(chain_rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx,
                half)  # fmt: skip


def chain_blocks(N, critical, c=0.1, F=0.05, beta=0.5):
    """Arrays of :func:`chain_rhs` for N blocks: block 0 is ``critical`` (a dict of its
    coefficients), blocks 1..N-1 are forced, damped Duffing oscillators (c, F, beta) with
    d_k = 0.2 ... 0.3 + lam, away from resonances and tongues."""
    names = ("c0", "c1", "d0", "d1", "e", "b", "g", "F")
    cols = {k: np.zeros(N) for k in names}
    cols["c0"][1:] = c
    cols["d0"][1:] = np.linspace(0.2, 0.3, N - 1) if N > 1 else 0.0
    cols["d1"][1:] = 1.0
    cols["b"][1:] = beta
    cols["F"][1:] = F
    for k, v in critical.items():
        cols[k][0] = v
    return tuple(cols[k] for k in names)


def chain(N=30, critical=None, **kw):
    """The 2N-state chain of :func:`chain_rhs` as a ForcedProblem in lam."""
    crit = critical or {"c0": 0.05, "d1": 1.0, "e": 0.3, "b": 1.0}
    arrays = chain_blocks(N, crit)
    return ForcedProblem(chain_rhs, 2 * N, lambda lam: (float(lam), *arrays), "lam",
                         (0, N, 1, N + 1), flow=chain_flow, second_order=True, **kw)  # fmt: skip
