r"""A finite-element rotor joined to the integrator engine: its run-up equations, compiled.

The equations of motion of a structure (or of any model with matrices M, C, G, K on its own
coordinates q, e.g. a reduced one) with nonlinear film stations, at the prescribed rotor angle
phi(t) of a :class:`~liquidrotor.model.profiles.SpeedProfile`:

.. math::

    M q'' + (C + \phi' G) q' + (K + \phi' K_1 + \phi'^2 K_2) q
        = f_g + \sum_k B_k F_k(B_k^T q, B_k^T q';\ \phi') + \sum_d f_d(t),

with the consistent mass matrix M (not diagonal), the film force F_k of station k at its
journal position d_k = B_k^T q (journal node's x, y minus those of its support, if any; B_k
puts +F_k on the journal and -F_k on the support), F_k = s_k f(d_k / C_k, d_k' / C_k; phi'),
s_k = eta R B^3 / (2 C^2) as in :mod:`liquidrotor.structure.film`, and the imbalance of disk d
(mass times eccentricity m e, phase beta) on its x, y dofs

.. math::

    f_d = m e\,(\phi'^2 \cos(\phi + \beta) + \phi'' \sin(\phi + \beta),\
               \phi'^2 \sin(\phi + \beta) - \phi'' \cos(\phi + \beta)).

K_1 and K_2 are the speed-proportional and speed-squared stiffness of the liquid rings
(:meth:`~liquidrotor.structure.Structure.stiffness_terms`), zero without rings. A ring
(:class:`~liquidrotor.structure.RingFilling`) of mass m_R on its own translations r, tied to
its disk node's d, adds on (d, r), with P = [[1, -1], [-1, 1]] and J = [[0, -1], [1, 0]],

.. math::

    C \mathrel{+}= d_\xi P\otimes I + d_\zeta P\otimes J,\qquad
    K \mathrel{+}= k_R P\otimes I,\qquad
    K_1 \mathrel{+}= d_\zeta P\otimes I - d_\xi P\otimes J,\qquad
    K_2 \mathrel{+}= k_{R2} P\otimes I,

so that m_R r'' = -d_\xi (r - d)' - d_\zeta J (r - d)' - (k_R + k_{R2}\phi'^2)(r - d)
- \phi' (d_\zeta I - d_\xi J)(r - d), the disk taking the opposite force (the friction of
the liquid over the disk with the circulatory d_xi phi' term, at the prescribed speed
phi'). K_1 and K_2 act only on a few columns (a ring's two translations and its disk
node's), so the record holds the columns of -M^-1 K_1 and -M^-1 K_2 at those coordinates
(``kcol``): O(n) per column instead of two more dense n x n products; their time derivative
is phi'' (K_1 + 2 phi' K_2) q.

The first-order state is z = [q, q'] (the layout of :mod:`liquidrotor.integrate.linalg` with
nd = number of coordinates), followed by the spin (phi_R, phi_R') of every ring the record
gives a rate for (``spin``; eq. 11b of the paper: phi_R'' = s_R (phi' - phi_R'), s_R =
xi L R_R^2 / J_R): they enter no acceleration, so the layout's ne extra states hold them. A
station whose model is rigid (no film) pins its journal, q'' = -(q + 2 q') on its rows (q = 0
from rest), where M^-1 couples the journal to no other coordinate (checked in Python).

M is factorised once in Python: the record holds M^-1 and the
premultiplied constant blocks -M^-1 K, -M^-1 C, -M^-1 G, so that the Jacobian
d(q'')/d(q, q') is the constant structural part plus, per station, the 2 x 4 film Jacobian
spread through the two columns of M^-1 B_k at the journal's (and support's) dofs. The exact
time derivative (for the Rosenbrock methods) carries phi'' G q', the imbalance's phi''' terms
and the films' speed derivative dF/dOmega phi''.

This module is the record :data:`StructureRunupParams` and its implementation of the generic
functions of :mod:`liquidrotor.integrate.problem` (numba overloads): ``outside`` is any
journal outside its model's domain, ``phase`` the rotor angle (envelope per revolution),
``measures`` the eccentricity of every station, the radius of every disk (m), then the
swirl (x y' - y x') / C^2 of every station (1/s),
``event_value`` the largest eps_k / eps_stop_k (the run stops at 1), no ``channels``. All
stations share one kernel family (:func:`liquidrotor.bearings.codes.kernel_code`): the
record's ``family`` is a wrapper instance whose type chooses the compiled dispatcher.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba as nb
from numba.extending import overload

from ..bearings.codes import RIGID, ClosedFormCode, KernelCode
from ..bearings.dispatch import bearing_eval, outside
from ..integrate import DONE, EVENT, OUTSIDE, STEP_COLLAPSE
from ..integrate import problem as pb

__all__ = ["STATUS_NAMES", "StructureRunupParams"]

#: engine status -> run-up status (leaving the model's domain at an accepted state is contact)
STATUS_NAMES = {DONE: "completed", EVENT: "contact", OUTSIDE: "contact",
                STEP_COLLAPSE: "step_size_collapse"}  # fmt: skip

#: The compiled problem of a structure's run-up (all arrays float64 unless said):
#:
#: * ``breaks, coefs``: the speed profile (piecewise quartic of phi);
#: * ``mats`` (4 x n x n): M^-1, -M^-1 K, -M^-1 C, -M^-1 G in one array (each array of the
#:   record costs compile time at every out-of-line call site); ``ag`` (n): M^-1 f_g;
#: * ``kcol`` (m, int64): the coordinates on which the rings' speed-dependent stiffness acts;
#:   ``aK1, aK2`` (n x m): those columns of -M^-1 K_1 and -M^-1 K_2 (m = 0 without rings);
#: * per station k: ``jdof`` (ns x 2, int64) the journal's x, y coordinates, ``sdof``
#:   (ns x 2, int64) the support's (-1: the ground), ``codes`` (ns, int64) the model codes,
#:   ``bdata`` (ns x L, read-only) their kernel data (padded rows), ``scales`` (ns x 3) the
#:   force scale s_k (N s), the clearance C_k (m) and eps_stop_k, where the run stops (the
#:   model's domain limit or ``eps_contact``);
#: * ``family``: a :data:`~liquidrotor.bearings.codes.ClosedFormCode` or
#:   :data:`~liquidrotor.bearings.codes.KernelCode` instance (its type picks the dispatcher);
#: * per imbalance: ``idof`` (ni x 2, int64) its x, y coordinates, ``ime`` (ni) m e (kg m),
#:   ``iphase`` (ni) its phase (rad);
#: * ``ddof`` (nk x 2, int64): the x, y coordinates of the observed disks (measures);
#: * ``spin`` (nr): the relaxation rates (1/s) of the ring spin states after z = [q, q']
#:   (empty: none);
#: * ``nojac``: an unused (0, 0) matrix for the right-hand side without Jacobian.
StructureRunupParams = namedtuple(
    "StructureRunupParams",
    "breaks coefs mats ag kcol aK1 aK2 jdof sdof codes bdata scales family "
    "idof ime iphase ddof spin nojac",
)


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


def _wrap(family, c):
    raise TypeError("_wrap is compiled only")


@overload(_wrap, inline="always")
def _wrap_family(family, c):
    """The code c in the wrapper type of ``family`` (the kernels' family dispatch)."""
    if isinstance(family, nb.types.BaseNamedTuple) and family.instance_class is ClosedFormCode:
        return lambda family, c: ClosedFormCode(c)
    if isinstance(family, nb.types.BaseNamedTuple) and family.instance_class is KernelCode:
        return lambda family, c: KernelCode(c)
    return None


@nb.njit(cache=True, inline="always")
def _pair(jdof, sdof, k, y, off):
    """Journal coordinate pair (x, y) of station k from y[off + dof] (positions or velocities),
    minus the support's. Takes the index arrays, not the record: an inlined function that
    receives the whole record copies it, with a reference-count update per array, at every
    call (about 1 us: the former per-row helpers cost 90 % of a right-hand side)."""
    a = y[off + jdof[k, 0]]
    b = y[off + jdof[k, 1]]
    if sdof[k, 0] >= 0:
        a -= y[off + sdof[k, 0]]
        b -= y[off + sdof[k, 1]]
    return a, b


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True, _nrt=False)
def structure_eom(p, t, z, f, J, dT, want_jac, want_dt):
    """f = z', optionally J = df/dz and dT = df/dt; returns 0, or 1 outside a film's domain.

    One pass over the rows per term (the structure, each imbalance, each station) computes
    the force, its time derivative and its Jacobian columns together, each entry summed in
    the order of separate passes (the same values to the last bit): fewer loop nests to
    compile (docs/decisions.md, the structure run-up's cold compile). Then the rows of the
    journals a rigid bearing pins (:func:`_pin_and_spin`) and the ring spin states.

    Compiled without reference counting (``_nrt=False``): it allocates nothing, and the
    record's arrays, bound to new names in every inlined helper, then cost no counter updates
    (the caller owns them for the call).
    """
    mats = p.mats
    n = mats.shape[1]
    m = z.size
    phi, om, al, je = _profile(t, p.breaks, p.coefs)
    ns = p.codes.size
    minv, jdof, sdof, scales, codes, bdata = mats[0], p.jdof, p.sdof, p.scales, p.codes, p.bdata
    for k in range(ns):
        X, Y = _pair(jdof, sdof, k, z, 0)
        c = scales[k, 1]
        if outside(_wrap(p.family, codes[k]), bdata[k], X / c, Y / c):
            return 1
    ag, aK, aC, aG = p.ag, mats[1], mats[2], mats[3]
    kcol, aK1, aK2 = p.kcol, p.aK1, p.aK2
    om2 = om * om
    for i in range(n):
        s = ag[i]
        for j in range(n):
            s += aK[i, j] * z[j] + (aC[i, j] + om * aG[i, j]) * z[n + j]
        for c in range(kcol.size):
            s += (om * aK1[i, c] + om2 * aK2[i, c]) * z[kcol[c]]
        f[n + i] = s
        f[i] = z[n + i]
        if want_dt:
            s = 0.0
            for j in range(n):
                s += aG[i, j] * z[n + j]
            for c in range(kcol.size):
                s += (aK1[i, c] + 2.0 * om * aK2[i, c]) * z[kcol[c]]
            dT[i] = 0.0
            dT[n + i] = al * s
        if want_jac:
            for j in range(n):
                J[i, j] = 0.0
                J[i, n + j] = 0.0
                J[n + i, j] = aK[i, j]
                J[n + i, n + j] = aC[i, j] + om * aG[i, j]
            J[i, n + i] = 1.0
            for c in range(kcol.size):
                J[n + i, kcol[c]] += om * aK1[i, c] + om2 * aK2[i, c]
            for j in range(2 * n, m):  # the ring spin states enter no acceleration
                J[i, j] = 0.0
                J[n + i, j] = 0.0
    idof = p.idof
    for d in range(p.ime.size):
        me = p.ime[d]
        cs = math.cos(phi + p.iphase[d])
        sn = math.sin(phi + p.iphase[d])
        fx = me * (om * om * cs + al * sn)
        fy = me * (om * om * sn - al * cs)
        gx = me * (3.0 * om * al * cs + (je - om * om * om) * sn)
        gy = me * (3.0 * om * al * sn + (om * om * om - je) * cs)
        ix = idof[d, 0]
        iy = idof[d, 1]
        for i in range(n):
            f[n + i] += minv[i, ix] * fx + minv[i, iy] * fy
            if want_dt:
                dT[n + i] += minv[i, ix] * gx + minv[i, iy] * gy
    for k in range(ns):
        c = scales[k, 1]
        X, Y = _pair(jdof, sdof, k, z, 0)
        U, V = _pair(jdof, sdof, k, z, n)
        r = bearing_eval(_wrap(p.family, codes[k]), bdata[k], X / c, Y / c, U / c, V / c,
                         om, want_jac)  # fmt: skip
        s = scales[k, 0]
        g = s / c
        jx = jdof[k, 0]
        jy = jdof[k, 1]
        sx = sdof[k, 0]
        sy = sdof[k, 1]
        fx = s * r[0]
        fy = s * r[1]
        tx = s * r[10] * al
        ty = s * r[11] * al
        for i in range(n):
            # row i of M^-1 B_k applied to the force, its time derivative and the 2 x 4
            # film Jacobian dF/d(journal x, y, x', y') (the support's columns: opposite sign)
            f[n + i] += _row(minv, i, jx, jy, sx, sy, fx, fy)
            if want_dt:
                dT[n + i] += _row(minv, i, jx, jy, sx, sy, tx, ty)
            if want_jac:
                for a in range(4):
                    off = n if a >= 2 else 0
                    v = _row(minv, i, jx, jy, sx, sy, g * r[2 + a], g * r[6 + a])
                    J[n + i, off + jdof[k, a % 2]] += v
                    if sx >= 0:
                        J[n + i, off + sdof[k, a % 2]] -= v
    _pin_and_spin(z, f, J, dT, n, codes, jdof, p.spin, om, al, want_jac, want_dt)
    return 0


@nb.njit(cache=True, inline="always")
def _pin_and_spin(z, f, J, dT, n, codes, jdof, spin, om, al, want_jac, want_dt):
    """The rows of pinned journals and of the ring spin states (loops, no slices).

    A station whose model is rigid (:func:`~liquidrotor.bearings.dispatch.journal_pinned`)
    holds its journal: q'' = -(q + 2 q') on its x, y rows, which keeps q = 0 from rest (the
    caller checks that M^-1 couples those coordinates to nothing, so the other rows do not
    see the force that holds it). Ring r's spin (phi_R, phi_R') after z = [q, q'] (eq. 11b):
    phi_R'' = spin_r (Omega - phi_R'), Jacobian -spin_r, time derivative spin_r Omega'.
    """
    m = z.size
    for k in range(codes.size):
        if codes[k] == RIGID:
            for a in range(2):
                i = jdof[k, a]
                f[n + i] = -(z[i] + 2.0 * z[n + i])
                if want_dt:
                    dT[n + i] = 0.0
                if want_jac:
                    for j in range(m):
                        J[n + i, j] = 0.0
                    J[n + i, i] = -1.0
                    J[n + i, n + i] = -2.0
    for r in range(spin.size):
        a = 2 * n + 2 * r
        b = a + 1
        f[a] = z[b]
        f[b] = spin[r] * (om - z[b])
        if want_dt:
            dT[a] = 0.0
            dT[b] = spin[r] * al
        if want_jac:
            for j in range(m):
                J[a, j] = 0.0
                J[b, j] = 0.0
            J[a, b] = 1.0
            J[b, b] = -spin[r]


@nb.njit(cache=True, inline="always")
def _row(minv, i, jx, jy, sx, sy, fx, fy):
    """(M^-1 B_k)[i] (fx, fy): the journal's columns minus the support's (sx < 0: none)."""
    v = minv[i, jx] * fx + minv[i, jy] * fy
    if sx >= 0:
        v -= minv[i, sx] * fx + minv[i, sy] * fy
    return v


#: Options of the overloads' implementations: numba compiles each one to type it even though
#: it is inlined, and its Python and C wrappers (which would unbox the whole record) are never
#: called.
_NO_WRAPPERS = {"no_cpython_wrapper": True, "no_cfunc_wrapper": True}


def _is_structure(p):
    return pb.is_record(p, StructureRunupParams)


@overload(pb.rhs, inline="always", jit_options=_NO_WRAPPERS)
def _rhs(p, t, y, out):
    if _is_structure(p):
        return lambda p, t, y, out: structure_eom(p, t, y, out, p.nojac, out, y.size < 0,
                                                  y.size < 0)  # fmt: skip
    return None


@overload(pb.rhs_jac_dt, inline="always", jit_options=_NO_WRAPPERS)
def _rhs_jac_dt(p, t, y, f, J, dT):
    if _is_structure(p):
        return lambda p, t, y, f, J, dT: structure_eom_jac(p, t, y, f, J, dT)
    return None


@nb.njit(cache=True, inline="always")
def structure_eom_jac(p, t, y, f, J, dT):
    """Right-hand side, Jacobian and time derivative (flags computed, not literals)."""
    yes = y.size >= 0
    return structure_eom(p, t, y, f, J, dT, yes, yes)


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True, _nrt=False)
def structure_stations(p, y, out, what):
    """The per-station observers in one compiled function (one compile instead of three).

    ``what`` 0: 1.0 if any journal lies outside its model's domain, else 0.0; 1: the event
    value max_k eps_k / eps_stop_k (the run stops where it reaches 1); 2: eps of every
    station, then the radius (m) of every observed disk, then every station's swirl
    (x y' - y x') / C^2 (1/s, = eps^2 gamma': its sign is the instantaneous whirl direction),
    into ``out`` (returns 0.0). The
    callers pass ``what`` computed, not as a literal: numba compiles a function once per
    literal. Not inlined: loops through an inlined overload upset numba's SSA
    reconstruction.
    """
    v = 0.0
    jdof, sdof, scales = p.jdof, p.sdof, p.scales
    ns = p.codes.size
    for k in range(ns):
        X, Y = _pair(jdof, sdof, k, y, 0)
        c = scales[k, 1]
        if what == 0:
            if outside(_wrap(p.family, p.codes[k]), p.bdata[k], X / c, Y / c):
                return 1.0
        elif what == 1:
            e = math.sqrt(X * X + Y * Y) / (c * scales[k, 2])
            if e > v:
                v = e
        else:
            out[k] = math.sqrt(X * X + Y * Y) / c
            U, V = _pair(jdof, sdof, k, y, p.mats.shape[1])
            out[ns + p.ddof.shape[0] + k] = (X * V - Y * U) / (c * c)
    if what == 2:
        ddof = p.ddof
        for d in range(ddof.shape[0]):
            a = y[ddof[d, 0]]
            b = y[ddof[d, 1]]
            out[ns + d] = math.sqrt(a * a + b * b)
    return v


@overload(pb.outside, inline="always", jit_options=_NO_WRAPPERS)
def _outside(p, y):
    if _is_structure(p):
        return lambda p, y: structure_stations(p, y, y, y.size * 0) > 0.0
    return None


@overload(pb.second_order_dofs, inline="always", jit_options=_NO_WRAPPERS)
def _second_order_dofs(p):
    if _is_structure(p):
        return lambda p: p.mats.shape[1]
    return None


@overload(pb.phase, inline="always", jit_options=_NO_WRAPPERS)
def _phase(p, t):
    """Rotor angle (rad) and speed (rad/s): the envelope is per revolution."""
    if _is_structure(p):

        def impl(p, t):
            phi, om, _, _ = _profile(t, p.breaks, p.coefs)
            return phi, om

        return impl
    return None


@overload(pb.measures, inline="always", jit_options=_NO_WRAPPERS)
def _measures(p, t, y, out):
    if _is_structure(p):
        return lambda p, t, y, out: structure_stations(p, y, out, y.size * 0 + 2)
    return None


@overload(pb.event_value, inline="always", jit_options=_NO_WRAPPERS)
def _event_value(p, t, y):
    if _is_structure(p):
        return lambda p, t, y: structure_stations(p, y, y, y.size * 0 + 1)
    return None


@overload(pb.channels, inline="always", jit_options=_NO_WRAPPERS)
def _channels(p, t, y, out):
    """No output channels beyond the states."""
    if _is_structure(p):
        return lambda p, t, y, out: None
    return None
