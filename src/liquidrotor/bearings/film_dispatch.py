"""Compiled evaluation of the film models (every code but the contact wrapper).

:func:`film_eval` is shared by the dispatcher (:mod:`.dispatch`) and the contact model
(:mod:`.contact`), which evaluates its film through it; keeping it apart avoids an import cycle.
"""

from __future__ import annotations

import numba as nb

from .codes import FINITE_GUMBEL, FINITE_SWIFT_STIEBER, LINEAR, RIGID, SHORT
from .finite_tables import finite_kernel, reynolds_kernel
from .short import _kernel

__all__ = ["closed_form_eval", "film_eval", "short_scaled"]


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def film_eval(code, data, x, y, u, v, w, want_jac):
    """Force and Jacobian (12 values) of the film model ``code`` with its ``data``."""
    if code == FINITE_GUMBEL:
        return finite_kernel(data, x, y, u, v, w, want_jac)
    if code == FINITE_SWIFT_STIEBER:
        return reynolds_kernel(data, x, y, u, v, w, want_jac)
    return closed_form_eval(code, data, x, y, u, v, w, want_jac)


@nb.njit(cache=True, inline="always")
def short_scaled(data, x, y, u, v, w, want_jac):
    """The short bearing's 12 values times its force factor ``data[0]``."""
    r = _kernel(x, y, u, v, w, want_jac)
    k = data[0]
    if k == 1.0:
        return r
    return (k * r[0], k * r[1], k * r[2], k * r[3], k * r[4], k * r[5], k * r[6],
            k * r[7], k * r[8], k * r[9], k * r[10], k * r[11])  # fmt: skip


@nb.njit(cache=True, inline="always")
def closed_form_eval(code, data, x, y, u, v, w, want_jac):
    """Force and Jacobian (12 values) of a closed-form model (short, linear, rigid)."""
    if code == SHORT:
        return short_scaled(data, x, y, u, v, w, want_jac)
    if code == LINEAR:
        fx = -(data[0] * x + data[1] * y + data[4] * u + data[5] * v)
        fy = -(data[2] * x + data[3] * y + data[6] * u + data[7] * v)
        return (fx, fy, -data[0], -data[1], -data[4], -data[5], -data[2], -data[3], -data[6],
                -data[7], 0.0, 0.0)  # fmt: skip
    if code == RIGID:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    raise ValueError("film_eval: unknown bearing kernel code")
