"""The rotor joined to the integrator engine: its run-up equations as a compiled problem.

The dimensional equations (11a,b) with a prescribed rotor angle phi_D(t) (a piecewise quartic
of :class:`~liquidrotor.model.profiles.SpeedProfile`) are the record :data:`RunupParams`, for
which this module implements the engine's problem interface (:mod:`liquidrotor.integrate.problem`,
numba overloads):

* ``rhs``/``rhs_jac_dt``: :func:`~liquidrotor.model.kernels.rhs_dimensional` (with the analytic
  Jacobian) and its exact time derivative
  (:func:`~liquidrotor.model.kernels.rhs_dimensional_jac_dt`, the bearing evaluated once)
  (which needs phi, phi', phi'', phi''' of the profile);
* ``outside``: a step's end state outside the bearing model's domain (eps_B >= 1 for a film,
  beyond a finite table, beyond the wall's penetration limit with contact);
* ``second_order_dofs``: the rotor's coordinates (4 or 6);
* ``phase``: the rotor angle and speed, so the envelope is per rotor revolution and the probe
  grid has 16 points per revolution;
* ``measures``: journal and disk radius (m) and the journal's swirl (x_B y_B' - y_B x_B') / C^2
  (1/s, = eps_B^2 gamma_B': its sign is the instantaneous whirl direction), the envelope's
  quantities;
* ``event_value``: eps_B, the contact threshold;
* ``channels``: none yet (a contact model would add its force and state here).

The layout of :mod:`liquidrotor.integrate.linalg` holds: the ring spin (phi_R, phi_R') of a
filled rotor does not enter the accelerations and depends on the speed only.
:func:`liquidrotor.integrate.integrate` called with a :data:`RunupParams` is compiled once for
this record type and cached.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba as nb
from numba.extending import overload

from ..bearings.dispatch import outside
from ..integrate import DONE, EVENT, OUTSIDE, STEP_COLLAPSE
from ..integrate import problem as pb
from ..model.kernels import first_order_dimensional, rhs_dimensional_jac_dt

__all__ = ["STATUS_NAMES", "RunupParams"]

#: The compiled run-up problem: profile (breaks, coefs) and the system's kernel arguments
#: (:meth:`~liquidrotor.model.systems.DimensionalSystem.args`); ``jac`` an unused (0, 0) matrix
#: for the right-hand side without Jacobian.
RunupParams = namedtuple("RunupParams", "breaks coefs model jac")

#: engine status -> run-up status (leaving the model's domain at an accepted state is contact)
STATUS_NAMES = {DONE: "completed", EVENT: "contact", OUTSIDE: "contact",
                STEP_COLLAPSE: "step_size_collapse"}  # fmt: skip


@nb.njit(cache=True)
def _segment(breaks, t):
    """The last i with breaks[i] <= t (0 before the first break), by bisection.

    The same as ``max(np.searchsorted(breaks, t, side="right") - 1, 0)``, whose generic
    implementation added 0.4 s to the first run-up's compile. Not inlined: numba's SSA
    reconstruction mishandles the loop's variables inlined through the ``phase`` overload.
    """
    lo = 0
    hi = breaks.size
    while lo < hi:
        mid = (lo + hi) // 2
        if breaks[mid] <= t:
            lo = mid + 1
        else:
            hi = mid
    return lo - 1 if lo > 0 else 0


@nb.njit(cache=True, inline="always")
def _profile(t, breaks, coefs):
    """phi, phi', phi'', phi''' of the piecewise quartic profile at t."""
    i = _segment(breaks, t)
    s = t - breaks[i]
    c0 = coefs[0, i]
    c1 = coefs[1, i]
    c2 = coefs[2, i]
    c3 = coefs[3, i]
    c4 = coefs[4, i]
    phi = (((c0 * s + c1) * s + c2) * s + c3) * s + c4
    om = ((4.0 * c0 * s + 3.0 * c1) * s + 2.0 * c2) * s + c3
    al = (12.0 * c0 * s + 6.0 * c1) * s + 2.0 * c2
    je = 24.0 * c0 * s + 6.0 * c1
    return phi, om, al, je


@nb.njit(cache=True, inline="always")
def rotor_f(p, t, y, out):
    """Right-hand side of eqs. (11a,b) at t (no Jacobian: ``p.jac`` is a 0 x 0 placeholder).

    The flag is computed (False), not a constant: numba compiles a kernel once per literal.
    """
    phi, om, al, _ = _profile(t, p.breaks, p.coefs)
    jac = p.jac
    return first_order_dimensional(t, y, phi, om, al, p.model, out, jac, jac.size > 0)[0]


@nb.njit(cache=True, inline="always")
def rotor_fjt(p, t, y, f, J, dT):
    """Right-hand side, analytic Jacobian and exact time derivative."""
    phi, om, al, je = _profile(t, p.breaks, p.coefs)
    return rhs_dimensional_jac_dt(t, y, phi, om, al, je, p.model, f, J, dT)


@nb.njit(cache=True, inline="always")
def rotor_eps(p, y):
    """Journal eccentricity eps_B."""
    return math.sqrt(y[0] * y[0] + y[1] * y[1]) / p.model[6]  # lscale = C


def _is_runup(p):
    return pb.is_record(p, RunupParams)


@overload(pb.rhs)
def _rhs(p, t, y, out):
    if _is_runup(p):
        return lambda p, t, y, out: rotor_f(p, t, y, out)
    return None


@overload(pb.rhs_jac_dt)
def _rhs_jac_dt(p, t, y, f, J, dT):
    if _is_runup(p):
        return lambda p, t, y, f, J, dT: rotor_fjt(p, t, y, f, J, dT)
    return None


@nb.njit(cache=True, inline="always")
def rotor_outside(p, y):
    """The journal outside the bearing model's domain (the model tuple's bcode, bdata)."""
    m = p.model
    return outside(m[10], m[11], y[0] / m[6], y[1] / m[6])


@overload(pb.outside, inline="always")
def _outside(p, y):
    if _is_runup(p):
        return lambda p, y: rotor_outside(p, y)
    return None


@overload(pb.second_order_dofs, inline="always")
def _second_order_dofs(p):
    if _is_runup(p):
        return lambda p: p.model[0].size
    return None


@overload(pb.phase, inline="always")
def _phase(p, t):
    """Rotor angle (rad) and speed (rad/s): the envelope is per revolution."""
    if _is_runup(p):

        def impl(p, t):
            phi, om, _, _ = _profile(t, p.breaks, p.coefs)
            return phi, om

        return impl
    return None


@overload(pb.measures, inline="always")
def _measures(p, t, y, out):
    """Journal and disk radius in m, journal swirl in 1/s (the envelope's measures)."""
    if _is_runup(p):

        def impl(p, t, y, out):
            out[0] = math.sqrt(y[0] * y[0] + y[1] * y[1]) / 1.0
            out[1] = math.sqrt(y[2] * y[2] + y[3] * y[3])
            nd = p.model[0].size
            c = p.model[6]
            out[2] = (y[0] * y[nd + 1] - y[1] * y[nd]) / (c * c)

        return impl
    return None


@overload(pb.event_value, inline="always")
def _event_value(p, t, y):
    """eps_B: the contact threshold."""
    if _is_runup(p):
        return lambda p, t, y: rotor_eps(p, y)
    return None


@overload(pb.channels, inline="always")
def _channels(p, t, y, out):
    """No output channels beyond the states yet."""
    if _is_runup(p):
        return lambda p, t, y, out: None
    return None
