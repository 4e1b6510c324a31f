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

numba caches that wrapper with the right-hand side's specialisation linked in (the rotors' is
:func:`liquidrotor.analyses.structure_periodic.structure_flow`). Numba checks only the
wrapper's source file: after editing this module, clear the ``__pycache__/*.nbi, *.nbc`` files
of the wrappers.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

__all__ = ["flow", "generic_flow", "measure_pairs"]


@nb.njit(cache=False, inline="always")
def copy_matrix(src, dst):
    """dst[:, :] = src by loops (a slice assignment compiles numba's shape-error formatting)."""
    for r in range(src.shape[0]):
        for s in range(src.shape[1]):
            dst[r, s] = src[r, s]


@nb.njit(cache=False, inline="always")
def _peak_of(z, midx, r):
    """hypot of pair r of ``midx`` at z: (a, b), or (a, b, c, d) for hypot(z_a - z_c, z_b - z_d)
    (an index -1 in the last two columns: nothing subtracted)."""
    a = z[midx[r, 0]]
    b = z[midx[r, 1]]
    if midx.shape[1] >= 4:
        if midx[r, 2] >= 0:
            a -= z[midx[r, 2]]
        if midx[r, 3] >= 0:
            b -= z[midx[r, 3]]
    return math.hypot(a, b)


@nb.njit(cache=False, inline="always")
def peaks_start(z, measures, midx):
    """measures[r] = the peak of pair r at the first state (loops, no slice assignment)."""
    for r in range(midx.shape[0]):
        measures[r] = _peak_of(z, midx, r)


@nb.njit(cache=False, inline="always")
def peaks_update(z, measures, midx):
    """measures[r] = max(measures[r], the peak of pair r at z)."""
    for r in range(midx.shape[0]):
        v = _peak_of(z, midx, r)
        if v > measures[r]:
            measures[r] = v


@nb.njit(cache=False, inline="always")
def _stage(rhs, tau, z, Phi, args, dz, jac, dPhi, want_M, half):
    st = rhs(tau, z, args, dz, jac, want_M)
    if st != 0 or not want_M:
        return st
    n = z.size
    for i in range(half):
        for j in range(n):
            dPhi[i, j] = Phi[half + i, j]
    # row-wise (i, k, j): the inner loop runs along rows of Phi (contiguous, vectorised) and
    # zero entries of J are skipped; each dPhi[i, j] sums the same products in the same order
    # as the dot product over k did (adding the skipped 0 * Phi[k, j] changes no bit)
    for i in range(half, n):
        for j in range(n):
            dPhi[i, j] = 0.0
        for k in range(n):
            a = jac[i, k]
            if a != 0.0:
                for j in range(n):
                    dPhi[i, j] += a * Phi[k, j]
    return 0


@nb.njit(cache=False, inline="always")
def flow(rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
    """RK4 flow z(tau1) of z(tau0) = z0 and (if want_M) its derivative M = dz(tau1)/dz0.

    ``rhs(tau, z, args, dz, jac, want_jac) -> status`` is a compiled right-hand side.
    ``midx`` is an (m, 2) int64 array of index pairs (or (m, 4): a pair and the pair
    subtracted from it, -1 for none); ``measures`` (length m) receives for every pair r the
    max over the step points of hypot(z[midx[r, 0]], z[midx[r, 1]]) (for the paper's rotor:
    the journal's eccentricity and the disk's radius; for a structure: per station and disk).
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
    peaks_start(z, measures, midx)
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
        peaks_update(z, measures, midx)
    for i in range(n):
        z_out[i] = z[i]
    if want_M:
        for i in range(n):
            for j in range(n):
                M_out[i, j] = Phi[i, j]
    return 0


def measure_pairs(index, n: int | None = None) -> np.ndarray:
    """The flow's measure pairs as a C-contiguous (m, 2) or (m, 4) int64 array.

    Parameters
    ----------
    index : sequence of int or of pairs, or None
        Pairs of state indices ((i0, i1), (i2, i3), ...), rows of four (a pair and the pair
        subtracted from it, -1 for none), or a flat sequence of an even length read as pairs
        (the older form ``(0, 1, 2, 3)``: two pairs). None: (0, 1, 2, 3) on four states or
        more, else the pair (0, 1) (or (0, 0) on one state).
    n : int, optional
        The number of states: indices must lie below it.

    Returns
    -------
    numpy.ndarray
        Shape (m, 2) or (m, 4), m >= 1.

    Raises
    ------
    ValueError
        For an empty index, an odd flat length, rows that are not 2 or 4 long, or an index
        that is not a state.

    Examples
    --------
    >>> measure_pairs((0, 1, 2, 3)).tolist()
    [[0, 1], [2, 3]]
    >>> measure_pairs([(4, 5, 0, 1)]).shape
    (1, 4)
    """
    if index is None:
        m = 1 if n is None else int(n)
        index = (0, 1, 2, 3) if m >= 4 else (0, min(1, m - 1))
    a = np.array(index, dtype=np.int64)
    if a.ndim == 1:
        if a.size == 0 or a.size % 2:
            raise ValueError(f"measure index: need pairs of state indices, got {index!r}")
        a = a.reshape(-1, 2)
    if a.ndim != 2 or a.shape[0] < 1 or a.shape[1] not in (2, 4):
        raise ValueError(f"measure index: need rows of 2 (or 4) state indices, got {index!r}")
    low = a[:, :2].min() if a.shape[1] == 2 else min(a[:, :2].min(), a[:, 2:].min() + 1)
    if low < 0 or (n is not None and a.max() >= int(n)):
        raise ValueError(f"measure index {index!r}: not state indices of {n} states")
    return np.ascontiguousarray(a)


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
