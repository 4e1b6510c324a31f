"""Compiled RK4 flow with its exact discrete variational equations (the shooting kernel).

The flow and its variational equations

    z' = f(tau, z),   Phi' = J(tau, z) Phi,   Phi(0) = I,

are integrated together by the classical fourth-order Runge-Kutta method with a fixed number of
steps. For an explicit Runge-Kutta method the variational equations evaluated at the stage values
give *exactly* the derivative of the discrete flow map, so Newton converges quadratically and the
multipliers are those of the map whose fixed point is computed.

``half > 0`` declares a second-order system z = (q, q') with dq/dtau = q' (the first ``half``
rows of J are [0, I]): the variational product J Phi then copies those rows instead of
multiplying them, which halves its n^3 cost per stage.

One compiled specialisation per right-hand side
-----------------------------------------------
:func:`flow` takes the right-hand side as a first-class function, so numba compiles it once per
right-hand side and cannot cache it across processes (stale dispatcher references). A problem
whose flow is used often (the rotor) wraps it in its own cached function::

    @nb.njit(cache=True)
    def my_flow(z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
        return flow(my_rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures,
                    midx, half)

numba caches that wrapper with the right-hand side's specialisation linked in (the rotor's is
:func:`liquidrotor.analyses.periodic.rotor_flow`). Numba checks only the wrapper's source file:
after editing this module, clear the ``__pycache__/*.nbi, *.nbc`` files of the wrappers.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

__all__ = ["flow", "generic_flow"]


@nb.njit(cache=False, inline="always")
def copy_matrix(src, dst):
    """dst[:, :] = src by loops (a slice assignment compiles numba's shape-error formatting)."""
    for r in range(src.shape[0]):
        for s in range(src.shape[1]):
            dst[r, s] = src[r, s]


@nb.njit(cache=False, inline="always")
def _stage(rhs, tau, z, Phi, args, dz, jac, dPhi, want_M, half):
    st = rhs(tau, z, args, dz, jac, want_M)
    if st != 0 or not want_M:
        return st
    n = z.size
    for i in range(half):
        for j in range(n):
            dPhi[i, j] = Phi[half + i, j]
    for i in range(half, n):
        for j in range(n):
            s = 0.0
            for k in range(n):
                s += jac[i, k] * Phi[k, j]
            dPhi[i, j] = s
    return 0


@nb.njit(cache=False, inline="always")
def flow(rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
    """RK4 flow z(tau1) of z(tau0) = z0 and (if want_M) its derivative M = dz(tau1)/dz0.

    ``rhs(tau, z, args, dz, jac, want_jac) -> status`` is a compiled right-hand side.
    ``measures`` receives max hypot(z[midx[0]], z[midx[1]]) and max hypot(z[midx[2]],
    z[midx[3]]) over the step points (for the rotor: journal eccentricity and disk radius).
    ``half``: 0, or n/2 for a second-order system (see the module docstring). Returns 0, or the
    right-hand side's nonzero status (e.g. 1: the rotor's journal left the bearing model's
    domain). Inlined into its callers (a cached specialisation must not pass ``rhs`` on as a
    value); the four stages are one loop so that the stage is compiled once.
    """
    n = z0.size
    h = (tau1 - tau0) / nsteps
    z = z0.copy()
    K = np.empty((4, n))
    zt = np.empty(n)
    jac = np.zeros((n, n))
    m = n if want_M else 1
    Phi = np.eye(m)
    P = np.empty((4, m, m))
    Pt = np.empty((m, m))
    m_eps = math.hypot(z[midx[0]], z[midx[1]])
    m_disk = math.hypot(z[midx[2]], z[midx[3]])
    tau = tau0
    for _ in range(nsteps):
        for s in range(4):
            c = 0.0 if s == 0 else (1.0 if s == 3 else 0.5)
            if s == 0:  # loops: a slice assignment compiles numba's shape-error formatting
                for i in range(n):
                    zt[i] = z[i]
                if want_M:
                    copy_matrix(Phi, Pt)
            if _stage(rhs, tau + c * h, zt, Pt, args, K[s], jac, P[s], want_M, half) != 0:
                return 1
            if s < 3:
                a = h if s == 2 else 0.5 * h
                for i in range(n):
                    zt[i] = z[i] + a * K[s, i]
                if want_M:
                    for i in range(n):
                        for j in range(n):
                            Pt[i, j] = Phi[i, j] + a * P[s, i, j]
        for i in range(n):
            z[i] += h / 6.0 * (K[0, i] + 2.0 * K[1, i] + 2.0 * K[2, i] + K[3, i])
        if want_M:
            for i in range(n):
                for j in range(n):
                    Phi[i, j] += h / 6.0 * (P[0, i, j] + 2.0 * P[1, i, j] + 2.0 * P[2, i, j]
                                            + P[3, i, j])  # fmt: skip
        tau += h
        m_eps = max(m_eps, math.hypot(z[midx[0]], z[midx[1]]))
        m_disk = max(m_disk, math.hypot(z[midx[2]], z[midx[3]]))
    for i in range(n):
        z_out[i] = z[i]
    if want_M:
        for i in range(n):
            for j in range(n):
                M_out[i, j] = Phi[i, j]
    measures[0] = m_eps
    measures[1] = m_disk
    return 0


class generic_flow:  # noqa: N801 - used like a function
    """The flow of one right-hand side through the generic kernel (compiled once per process).

    A callable with the signature of a cached specialisation (see the module docstring), for
    problems that have none (model problems written in a test).
    """

    __slots__ = ("rhs",)

    def __init__(self, rhs) -> None:
        self.rhs = rhs

    def __call__(self, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
        return flow(self.rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx,
                    half)  # fmt: skip

    def __reduce__(self):
        return (generic_flow, (self.rhs,))
