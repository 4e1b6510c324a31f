"""Linear algebra of a Rosenbrock step: W = c I - J factored through the system's layout.

A mechanical system in first-order form has z = [q, q', e] with nd coordinates q and ne
further states e whose Jacobian block does not couple to (q, q')::

    J = [[0,  I,   0  ],
         [Jq, Jqd, 0  ],
         [0,  0,   Jee]]

Eliminating the velocities from (c I - J) x = b leaves the nd x nd matrix R = c (c I - Jqd) - Jq
(for nd = 6 eight times cheaper to factor than the 12 x 12 W) and the ne x ne block
E = c I - Jee; both are factored by LU with partial pivoting. A general first-order system is
the layout nd = 0 (E = c I - J, a dense LU).
"""

from __future__ import annotations

import numba as nb

__all__ = ["lu_factor", "lu_solve", "w_factor", "w_solve"]


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True, _nrt=False)
def lu_factor(a, piv):
    """In-place LU with partial pivoting; returns False if singular.

    The elimination runs on row views whose loops start at 0: numba then emits no
    negative-index test per element and LLVM vectorises the update (the same operations on
    each element, so the same bits; 30-40 % faster at n = 20). Compiled without reference
    counting (``_nrt=False``): it allocates nothing, and the views cost no atomic updates.
    """
    n = a.shape[0]
    for k in range(n):
        p = k
        m = abs(a[k, k])
        for i in range(k + 1, n):
            v = abs(a[i, k])
            if v > m:
                m = v
                p = i
        if m == 0.0:
            return False
        piv[k] = p
        if p != k:
            for j in range(n):
                tmp = a[k, j]
                a[k, j] = a[p, j]
                a[p, j] = tmp
        inv = 1.0 / a[k, k]
        w = n - k - 1
        rk = a[k, k + 1 :]
        for i in range(k + 1, n):
            a[i, k] *= inv
            f = a[i, k]
            if f != 0.0:
                ri = a[i, k + 1 :]
                for j in range(w):
                    ri[j] -= f * rk[j]
    return True


@nb.njit(cache=True, inline="always")
def lu_solve(lu, piv, b):
    """Solve in place: b <- A^-1 b with the factors of :func:`lu_factor`."""
    n = lu.shape[0]
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for i in range(1, n):
        s = b[i]
        for j in range(i):
            s -= lu[i, j] * b[j]
        b[i] = s
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= lu[i, j] * b[j]
        b[i] = s / lu[i, i]


@nb.njit(cache=True, inline="always")
def w_factor(J, c, nd, ws):
    """Factor W = c I - J in the layout of the module docstring into ``ws`` (R, S, E).

    Returns False if a factor is singular.
    """
    R = ws.R
    S = ws.S
    for i in range(nd):
        for j in range(nd):
            S[i, j] = -J[nd + i, nd + j]
            R[i, j] = -J[nd + i, j]
        S[i, i] += c
    for i in range(nd):
        for j in range(nd):
            R[i, j] += c * S[i, j]
    if not lu_factor(R, ws.piv):
        return False
    E = ws.E
    o = 2 * nd
    ne = E.shape[0]
    for i in range(ne):
        for j in range(ne):
            E[i, j] = -J[o + i, o + j]
        E[i, i] += c
    return lu_factor(E, ws.pive)


@nb.njit(cache=True, inline="always")
def w_solve(ws, c, nd, b):
    """Solve (c I - J) x = b in place with the factors of :func:`w_factor`."""
    R = ws.R
    S = ws.S
    tmp = ws.tmp
    for i in range(nd):
        s = b[nd + i]
        for j in range(nd):
            s += S[i, j] * b[j]
        tmp[i] = s
    lu_solve(R, ws.piv, tmp)
    for i in range(nd):
        b[nd + i] = c * tmp[i] - b[i]
        b[i] = tmp[i]
    if ws.E.shape[0] > 0:
        lu_solve(ws.E, ws.pive, b[2 * nd :])
