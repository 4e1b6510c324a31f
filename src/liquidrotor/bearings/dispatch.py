"""The bearing interface, compiled side: one dispatcher for every analysis.

Inside the compiled kernels a model is its code (:mod:`.codes`, wrapped in its family:
:func:`~.codes.kernel_code`) and a float array (``model.kernel_data(...)``, see :mod:`.base`);
:func:`bearing_eval` dispatches on the code and :func:`outside` tells where a model cannot be
evaluated. The family is a type, so numba compiles the table and contact kernels only into the
kernels of rotors that use them. :func:`kernel_data` is the Python side: it refuses a model
whose code the dispatcher does not implement, so an unknown model never gets another model's
answer.
"""

from __future__ import annotations

import numba as nb
import numpy as np
from numba.core import types
from numba.extending import overload

from ..errors import BearingContactError, ParameterError
from . import codes
from .base import BearingModel, shaped
from .codes import (
    CONTACT,
    FINITE_GUMBEL,
    FINITE_SWIFT_STIEBER,
    RIGID,
    SHORT,
    ClosedFormCode,
    KernelCode,
    kernel_code,
)
from .contact import contact_kernel
from .film_dispatch import closed_form_eval, film_eval, short_scaled

__all__ = ["bearing_eval", "bearing_force", "journal_pinned", "kernel_data", "outside"]


def kernel_data(
    b: BearingModel, *, force_scale: float, lscale: float, velocity_scale: float
) -> tuple[int, np.ndarray]:
    """(code, data) of a model for the compiled kernels (see :meth:`BearingModel.kernel_data`).

    Raises
    ------
    TypeError
        If ``b`` is not a :class:`BearingModel` or its code is not one the dispatcher knows.

    Parameters
    ----------
    b : BearingModel
        The model.
    force_scale, lscale, velocity_scale : float
        The kernels' force unit, the clearance in the state's length unit, and the factor from a
        state velocity to the model's time unit.

    Returns
    -------
    code : ClosedFormCode or KernelCode
        The model's code in its family (:func:`~.codes.kernel_code`).
    data : numpy.ndarray
        Contiguous, read-only float array (one array type for all models).

    Examples
    --------
    >>> from liquidrotor.bearings import ShortBearing
    >>> kernel_data(ShortBearing(), force_scale=1.0, lscale=1.0, velocity_scale=1.0)
    (ClosedFormCode(code=0), array([1.]))
    """
    if not isinstance(b, BearingModel):
        raise TypeError(f"not a bearing model: {b!r}")
    code = int(b.code)
    if code not in codes.DISPATCHED:
        raise TypeError(
            f"{type(b).__name__}.code = {code} is not implemented by the compiled dispatcher "
            f"(known codes {codes.DISPATCHED}); see docs/architecture.md"
        )
    data = np.ascontiguousarray(
        b.kernel_data(force_scale=force_scale, lscale=lscale, velocity_scale=velocity_scale),
        dtype=float,
    )
    if data.ndim != 1 or data.size == 0:
        raise TypeError(f"{type(b).__name__}.kernel_data must return a non-empty 1-d array")
    if data.flags.writeable:
        # one array type for every model: numba compiles a kernel once per read-only flag, and
        # the finite bearing's cached table is read-only (a second 20-s run-up engine otherwise)
        data = data.copy()
        data.setflags(write=False)
    return kernel_code(code), data


@nb.njit(cache=True, inline="always")
def bearing_eval(code, data, x, y, u, v, w, want_jac):
    """Journal force of the model ``code`` and its Jacobian: 12 values as ``short._kernel``.

    (fx, fy, fx_x, fx_y, fx_u, fx_v, fy_x, fy_y, fy_u, fy_v, fx_w, fy_w); ``code`` is a
    :data:`~.codes.ClosedFormCode` or :data:`~.codes.KernelCode`. The short bearing (the hot
    path) is inlined; the other models are one out-of-line call (inlining their loops into
    every integrator stage multiplied the compile time), compiled only for a
    :data:`~.codes.KernelCode`. A rigid bearing returns zeros (the equations pin the journal
    instead, :func:`journal_pinned`).
    """
    if code.code == SHORT:
        return short_scaled(data, x, y, u, v, w, want_jac)
    return _beyond_short(code, data, x, y, u, v, w, want_jac)


def _beyond_short(code, data, x, y, u, v, w, want_jac):
    raise TypeError("_beyond_short is compiled only")


@overload(_beyond_short, inline="always")
def _beyond_short_family(code, data, x, y, u, v, w, want_jac):
    """The models but the short bearing, as far as the code's family can hold them.

    Inlined, so that each family's one out-of-line function is compiled once per signature:
    an overload's own implementation compiled twice with the same signature (once for the
    statics' :func:`bearing_force`, once inside the run-up engine).
    """
    if isinstance(code, types.BaseNamedTuple) and code.instance_class is ClosedFormCode:
        return lambda code, data, x, y, u, v, w, want_jac: _closed_form_models(
            code.code, data, x, y, u, v, w, want_jac
        )
    if isinstance(code, types.BaseNamedTuple) and code.instance_class is KernelCode:
        return lambda code, data, x, y, u, v, w, want_jac: _other_models(
            code.code, data, x, y, u, v, w, want_jac
        )
    return None


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _closed_form_models(code, data, x, y, u, v, w, want_jac):
    return closed_form_eval(code, data, x, y, u, v, w, want_jac)


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def _other_models(code, data, x, y, u, v, w, want_jac):
    if code == CONTACT:
        return contact_kernel(data, x, y, u, v, w, want_jac)
    return film_eval(code, data, x, y, u, v, w, want_jac)


@nb.njit(cache=True, inline="always")
def journal_pinned(code):
    """True for a model without a film whose journal the equations hold at the centre."""
    return code.code == RIGID


@nb.njit(cache=True, inline="always")
def outside(code, data, x, y):
    """True where the kernel cannot evaluate: eps >= 1, or beyond a finite table's end."""
    e2 = x * x + y * y
    c = code.code
    if c == RIGID:
        return False
    if c == FINITE_GUMBEL or c == FINITE_SWIFT_STIEBER:
        return e2 > data[6] * data[6]
    if c == CONTACT:
        return e2 >= data[7] * data[7]
    return e2 >= 1.0


@nb.njit(cache=True)
def _eval_many(code, data, X, Y, U, V, W, want_jac, out):
    # want_jac is an argument, not the literal True: a literal would compile the bearing
    # kernels a second time (Literal[bool](True) beside the integrators' bool), 2-3 s cold
    for i in range(X.size):
        r = bearing_eval(code, data, X[i], Y[i], U[i], V[i], W[i], want_jac)
        for k in range(12):
            out[i, k] = r[k]


def bearing_force(
    b: BearingModel, x, y, u=0.0, v=0.0, w=1.0, *, with_jacobian=False, force_scale=1.0,
    velocity_scale=1.0, lscale=1.0,
):  # fmt: skip
    """A model's force in the kernels' units (numpy entry point, broadcasting).

    Parameters
    ----------
    b : BearingModel
        The model (any subclass of :class:`~liquidrotor.bearings.base.BearingModel`).
    x, y, u, v : array_like
        Journal centre and velocity in clearance units (velocities in the time unit of ``w``).
    w : array_like
        Rotor speed (1 in tau units).
    with_jacobian : bool
        Return the 12 kernel values on the last axis instead of (fx, fy).
    force_scale, velocity_scale : float
        For a linear model, its force is divided by ``force_scale`` and its velocities
        multiplied by ``velocity_scale`` as in :func:`kernel_data` (Table 1's units: S_m and
        omega_bar); film models are in the short bearing's units f and ignore them.
    lscale : float
        One clearance in the length unit of a linear model's coefficients (C in m for SI
        coefficients with x, y in clearances; 1 for Table 1's), as in :func:`kernel_data`.

    Returns
    -------
    (fx, fy) : float or numpy.ndarray
        Arrays of the broadcast shape (Python floats for scalar input, as every force entry
        point returns), or the (..., 12) array with ``with_jacobian``.

    Raises
    ------
    BearingContactError
        Where the state is outside the model's domain (eps >= 1, beyond a finite table).
    ParameterError
        If an input is not finite.

    Examples
    --------
    >>> from liquidrotor.bearings import ShortBearing
    >>> fx, fy = bearing_force(ShortBearing(), 0.5, 0.0)
    >>> round(float(fx), 6), round(float(fy), 6)
    (-0.888889, 1.2092)
    """
    code, data = kernel_data(
        b, force_scale=force_scale, lscale=lscale, velocity_scale=velocity_scale
    )
    arrs = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (x, y, u, v, w)))
    shape = arrs[0].shape
    flat = [np.ascontiguousarray(a.ravel()) for a in arrs]
    for name, a in zip(("x", "y", "u", "v", "w"), flat, strict=True):
        if not np.all(np.isfinite(a)):
            raise ParameterError(f"bearing_force: {name} contains non-finite values")
    e = np.hypot(flat[0], flat[1])
    bad = b.outside_domain(e)
    if np.any(bad) and not journal_pinned(code):
        rel = "<=" if b.eps_inclusive else "<"
        raise BearingContactError(
            f"journal eccentricity {e[bad].max():.6g} outside the {b.model} bearing's domain "
            f"(eps {rel} {b.eps_limit:g})"
        )
    if flat[0].size == 1:
        out = bearing_point(code, data, *(float(a[0]) for a in flat))
    else:
        out = np.empty((flat[0].size, 12))
        _eval_many(code, data, *flat, True, out)
    out = out.reshape((*shape, 12))
    return out if with_jacobian else (shaped(out[..., 0], shape), shaped(out[..., 1], shape))


def bearing_point(code, data, x: float, y: float, u: float, v: float, w: float) -> np.ndarray:
    """The kernel's 12 values at one state, from its kernel data (no checks).

    For callers that evaluate one model many times (a right-hand side in Python): the
    ``(code, data)`` of :func:`kernel_data` built once, the state inside the model's domain
    (checked by the caller; :func:`bearing_force` checks it).

    Parameters
    ----------
    code, data :
        The model's kernel data (:func:`kernel_data`).
    x, y, u, v, w : float
        Journal centre and velocity in clearance units, rotor speed.

    Returns
    -------
    numpy.ndarray
        Shape (12,): force (fx, fy), its Jacobian d(fx, fy)/d(x, y, u, v) by rows, and its
        derivatives with respect to w.

    Examples
    --------
    >>> from liquidrotor.bearings import ShortBearing
    >>> code, data = kernel_data(ShortBearing(), force_scale=1.0, lscale=1.0, velocity_scale=1.0)
    >>> r = bearing_point(code, data, 0.5, 0.0, 0.0, 0.0, 1.0)
    >>> round(float(r[0]), 6), round(float(r[1]), 6)
    (-0.888889, 1.2092)
    """
    out = np.empty((1, 12))
    if code.code == SHORT:
        # the short bearing (a Newton step of the statics, a linear view): the kernel every
        # run-up engine inlines, without compiling the loop of _eval_many (~1 s cold)
        out[0] = short_scaled(data, x, y, u, v, w, True)
    else:
        _eval_many(code, data, np.array([x]), np.array([y]), np.array([u]), np.array([v]),
                   np.array([w]), True, out)  # fmt: skip
    return out[0]
