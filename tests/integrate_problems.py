"""Model problems for the integrator engine, written through its problem interface only.

:data:`MP` is a problem record; this module implements the generic functions of
:mod:`liquidrotor.integrate.problem` for it with numba overloads, as a rotor adapter does. Two
problems share the record (one compiled engine for both), chosen by ``kind``:

* kind 0, a manufactured mechanical problem in the layout z = [q, q', e] (nd = 1, ne = 1):
  q'' = a(q, q') - a(Q, Q') + Q'',  e' = -k (e - E) + E',  a(q, q') = -w^2 q - c q' - q^3,
  whose exact solution is q = Q(t) = sin(t) + 0.5 cos(2t) (with q(0), q'(0) from Q), e = E(t)
  = exp(-t) sin(3t): nonlinear, explicitly time dependent (the exact df/dt matters);
* kind 1, Prothero-Robinson's y' = lam (y - g(t)) + g'(t), g = cos(t), exact y = g (nd = 0,
  dense LU): stiff for lam << 0.

Phase: t (rad), so a "period" is 2 pi of time. Measures: |q| and q - 3 (negative all the
time, as a backward whirl's swirl is). Event value: q.
Channels: the energy 0.5 q'^2 + 0.5 w^2 q^2 (one column), to test output channels.

Edits here are not seen by a cached engine (numba checks only the engine's own files): clear
src/liquidrotor/**/__pycache__/*.nbi *.nbc after changing an implementation.
"""

import math
from collections import namedtuple

import numba as nb
import numpy as np
from numba.extending import overload

from liquidrotor.integrate import problem as pb

MP = namedtuple("MP", "kind w c k lam nd")


def mechanical(w=1.3, c=0.2, k=2.0):
    return MP(0, w, c, k, 0.0, 1)


def prothero_robinson(lam=-1e6):
    return MP(1, 0.0, 0.0, 0.0, lam, 0)


def exact(p, t):
    """Exact solution of problem p at time t (numpy)."""
    t = np.asarray(t, dtype=float)
    if p.kind == 0:
        return np.stack([np.sin(t) + 0.5 * np.cos(2 * t), np.cos(t) - np.sin(2 * t),
                         np.exp(-t) * np.sin(3 * t)])  # fmt: skip
    return np.cos(t)[None]


def _is(p):
    return pb.is_record(p, MP)


@nb.njit
def _manufactured(t):
    """Q, Q', Q'', Q''', E, E', E''."""
    s, c, s2, c2 = math.sin(t), math.cos(t), math.sin(2 * t), math.cos(2 * t)
    q, qd, qdd, qddd = s + 0.5 * c2, c - s2, -s - 2 * c2, -c + 4 * s2
    ex, s3, c3 = math.exp(-t), math.sin(3 * t), math.cos(3 * t)
    e, ed = ex * s3, ex * (3 * c3 - s3)
    edd = ex * (-6 * c3 - 8 * s3)
    return q, qd, qdd, qddd, e, ed, edd


@nb.njit
def _accel(p, q, qd):
    return -p.w * p.w * q - p.c * qd - q * q * q


@nb.njit
def _rhs_impl(p, t, y, out):
    if p.kind == 0:
        q, qd, qdd, _, e, ed, _ = _manufactured(t)
        out[0] = y[1]
        out[1] = _accel(p, y[0], y[1]) - _accel(p, q, qd) + qdd
        out[2] = -p.k * (y[2] - e) + ed
    else:
        out[0] = p.lam * (y[0] - math.cos(t)) - math.sin(t)
    return 0


@overload(pb.rhs)
def _rhs(p, t, y, out):
    if _is(p):
        return lambda p, t, y, out: _rhs_impl(p, t, y, out)
    return None


@overload(pb.rhs_jac_dt)
def _rhs_jac_dt(p, t, y, f, J, dT):
    if _is(p):

        def impl(p, t, y, f, J, dT):
            _rhs_impl(p, t, y, f)
            if p.kind == 0:
                q, qd, qdd, qddd, _, ed, edd = _manufactured(t)
                for i in range(3):
                    for j in range(3):
                        J[i, j] = 0.0
                J[0, 1] = 1.0
                J[1, 0] = -p.w * p.w - 3.0 * y[0] * y[0]
                J[1, 1] = -p.c
                J[2, 2] = -p.k
                # d/dt of -a(Q, Q') + Q'' and of k E + E'
                da = -p.w * p.w * qd - p.c * qdd - 3.0 * q * q * qd
                dT[0] = 0.0
                dT[1] = -da + qddd
                dT[2] = p.k * ed + edd
            else:
                J[0, 0] = p.lam
                dT[0] = p.lam * math.sin(t) - math.cos(t)
            return 0

        return impl
    return None


@overload(pb.outside)
def _outside(p, y):
    if _is(p):
        return lambda p, y: abs(y[0]) > 1e6
    return None


@overload(pb.second_order_dofs)
def _nd(p):
    if _is(p):
        return lambda p: p.nd
    return None


@overload(pb.phase)
def _phase(p, t):
    if _is(p):
        return lambda p, t: (t, 1.0)
    return None


@overload(pb.measures)
def _measures(p, t, y, out):
    if _is(p):

        def impl(p, t, y, out):
            out[0] = abs(y[0])
            out[1] = y[0] - 3.0

        return impl
    return None


@overload(pb.event_value)
def _event_value(p, t, y):
    if _is(p):
        return lambda p, t, y: y[0]
    return None


@overload(pb.channels)
def _channels(p, t, y, out):
    if _is(p):

        def impl(p, t, y, out):
            if p.kind == 0:
                out[0] = 0.5 * y[1] * y[1] + 0.5 * p.w * p.w * y[0] * y[0]

        return impl
    return None
