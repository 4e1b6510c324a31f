"""Dense output of an accepted Rosenbrock step (Shampine's form, see :mod:`.rosenbrock`).

    y(t + theta h) = (1 - theta) y0 + theta (y1 + (1 - theta) (q_1 + theta (q_2 + ...)))

with q_r = sum_j H_rj k_j; order 3 for RODAS4 (two rows), 4 for Rodas5P (three rows).
"""

from __future__ import annotations

import numba as nb

__all__ = ["dense_coefficients", "dense_eval"]


@nb.njit(cache=True, inline="always")
def dense_coefficients(tab, ws):
    """q_r = sum_j H_rj k_j into ``ws.kd`` (after an accepted step)."""
    H = tab.dense
    K = ws.K
    kd = ws.kd
    n = K.shape[1]
    for r in range(H.shape[0]):
        for q in range(n):
            acc = 0.0
            for j in range(H.shape[1]):
                c = H[r, j]
                if c != 0.0:
                    acc += c * K[j, q]
            kd[r, q] = acc
    return 0


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def dense_eval(theta, y0, y1, kd, out):
    """The dense output at t + theta h into ``out``."""
    th1 = 1.0 - theta
    m = kd.shape[0]
    for i in range(y0.size):
        inner = kd[m - 1, i]
        for r in range(m - 2, -1, -1):
            inner = kd[r, i] + theta * inner
        out[i] = th1 * y0[i] + theta * (y1[i] + th1 * inner)
