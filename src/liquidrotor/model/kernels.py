"""The paper's dimensional equations of motion, eqs. (11a,b), compiled: a reference form.

The equations are written as a first-order system z = [x, x'] plus the ring spin
[phi_R, phi_R'] of eq. (11b) for a filled rotor, with a prescribed rotor angle phi_D(t), speed
omega and acceleration alpha (eqs. 1c,d: the imbalance m_e e_D (omega^2 cos phi + alpha sin phi,
omega^2 sin phi - alpha cos phi), F_B in newtons); :func:`_eom` gives the accelerations
M^-1 (f - C x' - (K0 + omega K1 + omega^2 K2) x) and their analytic Jacobian.

No analysis runs on this module: the paper's run-up integrates the same equations on the
structure engine (:mod:`liquidrotor.analyses.structure_integrator`, on ``structure_of(rotor)``)
and its linear views take the structure's matrices (:class:`~liquidrotor.model.systems.
ConstantSpeedSystem`). It stays as :class:`~liquidrotor.model.systems.DimensionalSystem`'s
``rhs``/``jac`` - the paper's equations written out per term, which the tests compare the
structure's compiled record against - and as the compiled peer in ``bench/bench_runup.py``.

The bearing model enters as (code, data) through :func:`liquidrotor.bearings.dispatch.bearing_eval`.
Kernels return a status: STATUS_OK, or STATUS_OUTSIDE when the journal is outside the bearing
model's domain (eps_B >= 1, or beyond a finite-bearing table).
"""

from __future__ import annotations

import math

import numba as nb

from ..bearings.dispatch import bearing_eval, journal_pinned, outside

__all__ = ["STATUS_OK", "STATUS_OUTSIDE", "first_order_dimensional", "rhs_dimensional"]

STATUS_OK = 0
#: The journal is outside the bearing model's domain.
STATUS_OUTSIDE = 1


@nb.njit(cache=True, inline="always")
def _eom(q, qd, minv, Cm, K0, K1, K2, wk, wk2, fb, lscale, wb, bcode, bdata, fext, ex, ey, acc,
         jq, jqd, want_jac):  # fmt: skip
    """Accelerations M^-1 (f - C x' - (K0 + wk K1 + wk2 K2) x) and their Jacobian (compiled).

    K2 is the speed-dependent ring spring of the fitted ring's variant (wk2 = omega^2; callers at
    constant speed fold it into K0 and pass wk2 = 0).

    The bearing force fb * f(x_B/l, y_B/l, x_B'/l, y_B'/l; wb) of the model (bcode, bdata)
    (:func:`~liquidrotor.bearings.dispatch.bearing_eval`) acts on rows 0-1, the constant force
    ``fext`` on all rows and the imbalance (ex, ey) on the disk rows 2-3. A rigid bearing
    (:func:`journal_pinned`) pins the journal: x_B'' = -(x_B + 2 x_B'), which keeps x_B = 0
    from rest.
    Returns (status, fx_w, fy_w): STATUS_OUTSIDE (and leaves the outputs unset) outside the
    model's domain (eps_B >= 1, or beyond a finite-bearing table), and the derivatives of the
    bearing force (film units) with respect to the speed wb (for the time derivative).
    """
    n = q.size
    X = q[0] / lscale
    Y = q[1] / lscale
    if outside(bcode, bdata, X, Y):
        return STATUS_OUTSIDE, 0.0, 0.0
    r = bearing_eval(bcode, bdata, X, Y, qd[0] / lscale, qd[1] / lscale, wb, want_jac)
    for i in range(n):
        s = fext[i]
        for j in range(n):
            s -= Cm[i, j] * qd[j] + (K0[i, j] + wk * K1[i, j] + wk2 * K2[i, j]) * q[j]
        acc[i] = s
    acc[0] += fb * r[0]
    acc[1] += fb * r[1]
    acc[2] += ex
    acc[3] += ey
    for i in range(n):
        acc[i] *= minv[i]
    if want_jac:
        for i in range(n):
            for j in range(n):
                jq[i, j] = -minv[i] * (K0[i, j] + wk * K1[i, j] + wk2 * K2[i, j])
                jqd[i, j] = -minv[i] * Cm[i, j]
        sc = fb / lscale
        jq[0, 0] += minv[0] * sc * r[2]
        jq[0, 1] += minv[0] * sc * r[3]
        jqd[0, 0] += minv[0] * sc * r[4]
        jqd[0, 1] += minv[0] * sc * r[5]
        jq[1, 0] += minv[1] * sc * r[6]
        jq[1, 1] += minv[1] * sc * r[7]
        jqd[1, 0] += minv[1] * sc * r[8]
        jqd[1, 1] += minv[1] * sc * r[9]
    if journal_pinned(bcode):
        for i in range(2):
            acc[i] = -(q[i] + 2.0 * qd[i])
            if want_jac:
                for j in range(n):
                    jq[i, j] = 0.0
                    jqd[i, j] = 0.0
                jq[i, i] = -1.0
                jqd[i, i] = -2.0
    return STATUS_OK, r[10], r[11]


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def first_order_dimensional(t, z, phi, om, al, model, dz, jac, want_jac):
    """Form (b) of :func:`rhs_dimensional` on the kernel arguments ``model``.

    Returns (status, fx_w, fy_w) as :func:`_eom`. The paper's linear and Python-level views
    (:class:`~liquidrotor.model.systems.DimensionalSystem`'s ``rhs``/``jac``) evaluate it; the
    paper's run-up integrates the same equations on the structure engine
    (:mod:`liquidrotor.analyses.structure_integrator`, on ``structure_of(rotor)``).
    """
    minv, Cm, K0, K1, K2, fb, lscale, grav, imb, spin, bcode, bdata = model
    n = minv.size
    q = z[:n]
    qd = z[n : 2 * n]
    c = math.cos(phi)
    s = math.sin(phi)
    ex = imb * (om * om * c + al * s)
    ey = imb * (om * om * s - al * c)
    acc = dz[n : 2 * n]
    jq = jac[n : 2 * n, :n]
    jqd = jac[n : 2 * n, n : 2 * n]
    r = _eom(
        q, qd, minv, Cm, K0, K1, K2, om, om * om, fb, lscale, om, bcode, bdata, grav, ex, ey, acc,
        jq, jqd, want_jac,
    )  # fmt: skip
    if r[0] != 0:
        return r
    for i in range(n):  # loops, not slice assignment: its shape check compiles string formatting
        dz[i] = qd[i]
    m = z.size
    if m > 2 * n:
        dz[2 * n] = z[2 * n + 1]
        dz[2 * n + 1] = spin * (om - z[2 * n + 1])
    if want_jac:
        for i in range(n):
            for j in range(m):
                jac[i, j] = 0.0
            jac[i, n + i] = 1.0
        for i in range(2 * n, m):
            for j in range(m):
                jac[i, j] = 0.0
            for j in range(2 * n):
                jac[j, i] = 0.0
        if m > 2 * n:
            jac[2 * n, 2 * n + 1] = 1.0
            jac[2 * n + 1, 2 * n + 1] = -spin
    return r


@nb.njit(cache=True, inline="always")
def rhs_dimensional(
    t, z, phi, om, al, minv, Cm, K0, K1, K2, fb, lscale, grav, imb, spin, bcode, bdata, dz, jac,
    want_jac,
):  # fmt: skip
    """First-order form (b): SI states [x, x', (phi_R, phi_R')], prescribed phi_D(t) (compiled).

    ``phi, om, al`` are the rotor angle (rad), speed (rad/s) and angular
    acceleration (rad/s^2) at t; ``imb`` = m_e e_D; ``spin`` = xi L R_R^2 / J_R
    (0 for an empty rotor, whose state has no ring spin).
    """
    model = (minv, Cm, K0, K1, K2, fb, lscale, grav, imb, spin, bcode, bdata)
    return first_order_dimensional(t, z, phi, om, al, model, dz, jac, want_jac)[0]
