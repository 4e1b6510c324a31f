"""The bearing interface, compiled side: one dispatcher for every analysis.

A rotor's ``bearing`` parameter is one of the models of :mod:`.bearing_models`. Inside the
compiled kernels a model is a code and a float array (:func:`kernel_data`);
:func:`bearing_eval` dispatches on the code.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from .bearing import _kernel
from .bearing_models import (
    LINEAR,
    RIGID,
    SHORT,
    BearingModel,
    FiniteBearing,
    LinearBearing,
    RigidBearing,
    ShortBearing,
)
from .finite_bearing import finite_kernel, reynolds_kernel

__all__ = ["bearing_eval", "bearing_force", "kernel_data", "outside"]


def kernel_data(
    b: BearingModel, *, force_scale: float, lscale: float, velocity_scale: float
) -> tuple[int, np.ndarray]:
    """(code, data) of a model for the compiled kernels.

    ``force_scale`` is the kernels' fb (force = fb * r), ``lscale`` the length of one
    clearance in the state's units, ``velocity_scale`` converts a state velocity to the
    velocity of the linear model's units (1 for SI, omega_bar for Table 1 with d/dtau).
    """
    if isinstance(b, ShortBearing):
        return SHORT, np.zeros(1)
    if isinstance(b, FiniteBearing):
        return b.code, b.table()
    if isinstance(b, LinearBearing):
        # r = F / fb with F = -K x - D x', x = lscale X, x' = lscale X'
        K = np.array(b.K) * lscale / force_scale
        D = np.array(b.D) * lscale * velocity_scale / force_scale
        return LINEAR, np.concatenate([K.ravel(), D.ravel()])
    if isinstance(b, RigidBearing):
        return RIGID, np.zeros(1)
    raise TypeError(f"not a bearing model: {b!r}")


@nb.njit(cache=True, inline="always")
def bearing_eval(code, data, x, y, u, v, w, want_jac):
    """Journal force of the model ``code`` and its Jacobian: 12 values as ``bearing._kernel``.

    The short bearing (the hot path) is inlined; the other models are one out-of-line call
    (inlining their loops into every integrator stage multiplied the compile time). Returns all
    zeros for a rigid bearing (the equations pin the journal instead).
    """
    if code == 0:
        return _kernel(x, y, u, v, w, want_jac)
    return _other_models(code, data, x, y, u, v, w, want_jac)


@nb.njit(cache=True)
def _other_models(code, data, x, y, u, v, w, want_jac):
    if code == 1:
        return finite_kernel(data, x, y, u, v, w, want_jac)
    if code == 4:
        return reynolds_kernel(data, x, y, u, v, w, want_jac)
    if code == 2:
        fx = -(data[0] * x + data[1] * y + data[4] * u + data[5] * v)
        fy = -(data[2] * x + data[3] * y + data[6] * u + data[7] * v)
        return (fx, fy, -data[0], -data[1], -data[4], -data[5], -data[2], -data[3], -data[6],
                -data[7], 0.0, 0.0)  # fmt: skip
    return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0


@nb.njit(cache=True, inline="always")
def outside(code, data, x, y):
    """True where the kernel cannot evaluate: eps >= 1, or beyond a finite table's end."""
    e2 = x * x + y * y
    if code == 3:
        return False
    if code == 1 or code == 4:
        return e2 > data[6] * data[6]
    return e2 >= 1.0


@nb.njit(cache=True)
def _eval_many(code, data, X, Y, U, V, W, out):
    for i in range(X.size):
        r = bearing_eval(code, data, X[i], Y[i], U[i], V[i], W[i], True)
        for k in range(12):
            out[i, k] = r[k]


def bearing_force(
    b: BearingModel, x, y, u=0.0, v=0.0, w=1.0, *, with_jacobian=False, force_scale=1.0,
    velocity_scale=1.0,
):  # fmt: skip
    """A model's force in the kernels' units (numpy entry point, broadcasting).

    For short and finite models this is f of ``short_bearing_force`` (the scales do not enter);
    a linear model's force is divided by ``force_scale`` and its velocities multiplied by
    ``velocity_scale`` as in :func:`kernel_data` (Table 1's units: S_m and omega_bar).
    Returns (fx, fy), or the 12 values of the kernel on the last axis with ``with_jacobian``.
    Raises ValueError where the state is outside the model's domain.
    """
    code, data = kernel_data(b, force_scale=force_scale, lscale=1.0, velocity_scale=velocity_scale)
    arrs = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (x, y, u, v, w)))
    shape = arrs[0].shape
    flat = [np.ascontiguousarray(a.ravel()) for a in arrs]
    e = np.hypot(flat[0], flat[1])
    lim = b.eps_limit
    finite = isinstance(b, FiniteBearing)  # the table includes its end; a film has no wall
    bad = e > lim if finite else e >= lim
    if np.any(bad) and code != RIGID:
        raise ValueError(
            f"journal eccentricity {e[bad].max():.6g} outside the {b.model} bearing's domain "
            f"(eps {'<=' if finite else '<'} {lim:g})"
        )
    out = np.empty((flat[0].size, 12))
    _eval_many(code, data, *flat, out)
    out = out.reshape((*shape, 12))
    return out if with_jacobian else (out[..., 0], out[..., 1])
