"""Compiled Radau IIA flow (3 stages, order 5, L-stable) with exact discrete sensitivities.

For orbits whose stiffness grows without bound (the whirl cycle of a journal approaching the
bearing wall: the film-damped journal modes reach |lambda| ~ 1e4..1e5 in tau units, and the
explicit RK4 of :mod:`.flow` would need 1e4..1e5 steps per revolution), the shooting needs an
L-stable implicit method whose step is set by accuracy alone. Radau IIA with s = 3 stages

    Z_i = h sum_j a_ij f(t + c_j h, z0 + Z_j),   z1 = z0 + Z_3   (stiffly accurate)

is solved by simplified Newton with J(z0) (one 3n x 3n LU per step). Its derivative is exact for
the discrete map and needs no second derivatives of f: differentiating the stage equations,

    (I - h [a_ij J_j]) dZ = h [sum_j a_ij J_j],   dz1/dz0 = I + dZ_3,   J_j = Df(z0 + Z_j),

one more LU with the Jacobians at the converged stages and n right-hand sides. As for RK4, Newton
on the shooting equations then converges quadratically and the multipliers are those of the map
that is solved. L-stability makes the multipliers of the stiff modes ~0, as they are for the
flow (an A-stable Gauss method would map them near +1 and fake bifurcations).

Same signature as :func:`.flow.flow` (``half`` is accepted and unused); a cached specialisation
wraps it like the RK4 flow. Returns 1 when an accepted state leaves the right-hand side's domain,
2 when the stage Newton does not converge (the step is too long: take more steps).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .flow import copy_matrix, peaks_start, peaks_update

__all__ = ["flow_radau", "generic_radau_flow"]

_S6 = math.sqrt(6.0)
C_RADAU = np.array([(4.0 - _S6) / 10.0, (4.0 + _S6) / 10.0, 1.0])
A_RADAU = np.array(
    [
        [(88.0 - 7.0 * _S6) / 360.0, (296.0 - 169.0 * _S6) / 1800.0, (-2.0 + 3.0 * _S6) / 225.0],
        [(296.0 + 169.0 * _S6) / 1800.0, (88.0 + 7.0 * _S6) / 360.0, (-2.0 - 3.0 * _S6) / 225.0],
        [(16.0 - _S6) / 36.0, (16.0 + _S6) / 36.0, 1.0 / 9.0],
    ]
)

#: Stage Newton: tolerance on max |dZ| relative to max(1, |z|), iterations at most.
NEWTON_TOL = 1e-13
NEWTON_MAX = 12


@nb.njit(cache=True)
def lu_factor(W, piv):
    """In-place LU with partial pivoting (Doolittle); returns False when singular."""
    m = W.shape[0]
    for k in range(m):
        p = k
        big = abs(W[k, k])
        for i in range(k + 1, m):
            if abs(W[i, k]) > big:
                big = abs(W[i, k])
                p = i
        piv[k] = p
        if big == 0.0:
            return False
        if p != k:
            for j in range(m):
                W[k, j], W[p, j] = W[p, j], W[k, j]
        inv = 1.0 / W[k, k]
        for i in range(k + 1, m):
            W[i, k] *= inv
            f = W[i, k]
            if f != 0.0:
                for j in range(k + 1, m):
                    W[i, j] -= f * W[k, j]
    return True


@nb.njit(cache=True)
def lu_solve(W, piv, b):
    """Solve in place with the factors of :func:`lu_factor` (b: vector)."""
    m = W.shape[0]
    for k in range(m):
        p = piv[k]
        if p != k:
            b[k], b[p] = b[p], b[k]
    for i in range(m):
        s = b[i]
        for j in range(i):
            s -= W[i, j] * b[j]
        b[i] = s
    for i in range(m - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, m):
            s -= W[i, j] * b[j]
        b[i] = s / W[i, i]


@nb.njit(cache=True)
def _block_matrix(W, h, Js):
    """W = I - h [a_ij J_j] (3n x 3n) from the stage Jacobians Js[j] (or J0 three times).

    Called, not inlined (arrays only, once per step): each inlined copy cost every Radau flow
    about 0.5 s of compilation.
    """
    A = A_RADAU
    n = Js.shape[1]
    for i in range(3):
        for j in range(3):
            for r in range(n):
                for s in range(n):
                    W[i * n + r, j * n + s] = -h * A[i, j] * Js[j, r, s]
    for k in range(3 * n):
        W[k, k] += 1.0


@nb.njit(cache=True)
def _shifted(Y, z, Z):
    """Y[i] = z + Z[i]: the stages' states."""
    for i in range(3):
        for r in range(z.size):
            Y[i, r] = z[r] + Z[i, r]


@nb.njit(cache=True)
def _start(h, z, Z, Y, jac, Js, W, piv):
    """W = I - h [a_ij J(z0)] factored (simplified Newton) and the first iterate's stage
    states Y; returns the Newton tolerance's scale max(1, |z|_inf), or -1 when W is
    singular."""
    for j in range(3):
        copy_matrix(jac, Js[j])
    _block_matrix(W, h, Js)
    if not lu_factor(W, piv):
        return -1.0
    _shifted(Y, z, Z)
    scale = 1.0
    for i in range(z.size):
        scale = max(scale, abs(z[i]))
    return scale


@nb.njit(cache=True)
def _newton_update(h, z, Z, F, Y, W, piv, rvec):
    """One simplified Newton step on the stage equations: Z += dZ and Y = z + Z (the next
    iterate's stage states, or the converged ones); returns max |dZ|."""
    A = A_RADAU
    n = Z.shape[1]
    for i in range(3):
        for r in range(n):
            s = Z[i, r]
            for j in range(3):
                s -= h * A[i, j] * F[j, r]
            rvec[i * n + r] = -s
    lu_solve(W, piv, rvec)
    big = 0.0
    for i in range(3):
        for r in range(n):
            Z[i, r] += rvec[i * n + r]
            big = max(big, abs(rvec[i * n + r]))
    _shifted(Y, z, Z)
    return big


@nb.njit(cache=False, inline="always")
def _stages(rhs, tau, h, z, args, work):
    """Simplified Newton for the stage increments Z (status 0, or 1 outside, 2 no convergence).

    Only the right-hand side's calls are inlined here: the loops live in called helpers
    (numba copies an inlined function's IR block by block with its whole scope, which made
    the inlined loops most of the flow's own compile time).
    """
    Z, F, Y, jac, Js, W, piv, rvec = work[0], work[1], work[2], work[3], work[4], work[5], \
        work[6], work[7]  # fmt: skip
    yes = z.size >= 0  # True typed bool: a literal True/False compiled the rhs once more each
    if rhs(tau, z, args, F[0], jac, yes) != 0:
        return 1
    scale = _start(h, z, Z, Y, jac, Js, W, piv)
    if scale < 0.0:
        return 2
    last = np.inf
    for _it in range(NEWTON_MAX):
        # Z starts from the previous step's increments (the orbit is smooth)
        for i in range(3):
            if rhs(tau + C_RADAU[i] * h, Y[i], args, F[i], jac, not yes) != 0:
                return 2  # a Newton iterate outside the domain: the step is too long
        big = _newton_update(h, z, Z, F, Y, W, piv, rvec)
        # converged, or stalled at the round-off of a stiff step (|F| h large)
        if big < NEWTON_TOL * scale or (big < 1e-9 * scale and big > 0.3 * last):
            return 0
        last = big
    return 2


@nb.njit(cache=True)
def _propagate(h, Js, W, piv, col, D, Pn, Phi):
    """Phi <- (I + dZ_3) Phi from the stage Jacobians Js (status 0, or 2 singular)."""
    A = A_RADAU
    n = Js.shape[1]
    _block_matrix(W, h, Js)
    if not lu_factor(W, piv):
        return 2
    for q in range(n):  # column q of dZ
        for i in range(3):
            for r in range(n):
                s = 0.0
                for j in range(3):
                    s += h * A[i, j] * Js[j, r, q]
                col[i * n + r] = s
        lu_solve(W, piv, col)
        for r in range(n):
            D[r, q] = col[2 * n + r] + (1.0 if r == q else 0.0)
    for r in range(n):
        for q in range(n):
            s = 0.0
            for k in range(n):
                s += D[r, k] * Phi[k, q]
            Pn[r, q] = s
    copy_matrix(Pn, Phi)
    return 0


@nb.njit(cache=False, inline="always")
def _sensitivity(rhs, tau, h, z, args, work, Phi):
    """Phi <- (I + dZ_3) Phi with (I - h [a_ij J_j]) dZ = h [sum_j a_ij J_j] (exact)."""
    F, Y, jac, Js, W, piv = work[1], work[2], work[3], work[4], work[5], work[6]
    yes = z.size >= 0  # as in _stages
    for i in range(3):  # Y: the converged stages' states (_newton_update)
        if rhs(tau + C_RADAU[i] * h, Y[i], args, F[i], jac, yes) != 0:
            return 1
        copy_matrix(jac, Js[i])
    return _propagate(h, Js, W, piv, work[8], work[9], work[10], Phi)


@nb.njit(cache=True)
def _advance(z, Z, measures, midx, last, Phi, want_M, z_out, M_out):
    """z += Z_3 (stiffly accurate) and the peaks at the new state; after the last step
    z_out = z and (if want_M) M_out = Phi."""
    for r in range(z.size):
        z[r] += Z[2, r]
    peaks_update(z, measures, midx)
    if last:
        for i in range(z.size):
            z_out[i] = z[i]
        if want_M:
            copy_matrix(Phi, M_out)


@nb.njit(cache=False, inline="always")
def flow_radau(rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
    """Radau IIA flow z(tau1) of z(tau0) = z0 and (if want_M) M = dz(tau1)/dz0 (see module)."""
    n = z0.size
    m3 = 3 * n
    h = (tau1 - tau0) / nsteps
    z = z0.copy()
    m = n if want_M else 1
    work = (np.zeros((3, n)), np.empty((3, n)), np.empty((3, n)), np.zeros((n, n)),
            np.empty((3, n, n)), np.empty((m3, m3)), np.empty(m3, dtype=np.int64), np.empty(m3),
            np.empty(m3), np.empty((m, m)), np.empty((m, m)))  # fmt: skip
    Phi = np.eye(m)
    peaks_start(z, measures, midx)
    tau = tau0
    for k in range(nsteps):
        st = _stages(rhs, tau, h, z, args, work)
        if st != 0:
            return st
        if want_M:
            st = _sensitivity(rhs, tau, h, z, args, work, Phi)
            if st != 0:
                return st
        _advance(z, work[0], measures, midx, k == nsteps - 1, Phi, want_M, z_out, M_out)
        tau += h
    return 0


class generic_radau_flow:  # noqa: N801 - used like a function
    """The Radau flow of one right-hand side through the generic kernel (compiled per process),
    for problems without a cached specialisation (model problems written in a test)."""

    __slots__ = ("rhs",)

    def __init__(self, rhs) -> None:
        self.rhs = rhs

    def __call__(self, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
        return flow_radau(self.rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out,
                          measures, midx, half)  # fmt: skip

    def __reduce__(self):
        return (generic_radau_flow, (self.rhs,))
