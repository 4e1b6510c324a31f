"""Fast finite-length bearing for dynamics: a reduced basis of the Guembel solution in eps.

With the journal turned onto the x axis (H = 1 - eps cos theta), the right-hand side of
eq. (5b) is linear in two combinations of the journal's velocity,

    6 (w dH/dtheta + 2 dH/dtau) = 6 a sin theta - 12 b cos theta,
    a = w eps - 2 eps gamma',   b = eps',

and the operator on the left depends on eps only. So the uncavitated pressure is exactly

    Pi(theta, z) = a S(theta, z; eps) + b Q(theta, z; eps),
    A(eps) S = 6 sin theta,   A(eps) Q = -12 cos theta,

and the Guembel force is f' = -(R/B)^2 int int max(Pi, 0) (cos theta, sin theta), turned back
by gamma. The two fields S and Q are solved by the finite-volume solver of :mod:`.film_solver`
on a grid of s = -log(1 - eps) (uniform in s, which resolves the growth towards eps = 1) and
interpolated by cubic splines in s; their s-derivatives give the Jacobian. The only
approximation beyond the film grid is this interpolation in eps, measured against the direct
solve in the tests (``FiniteBearing.max_interpolation_error``). Velocities are exact and
unbounded; eccentricities above ``eps_max`` are outside the model's domain and refused (the
table itself reaches a little further, so that a run-up's integrator stages may overshoot while
the run stops at eps_max).

The table is cached on disk (``$LIQUIDROTOR_CACHE`` or ``~/.cache/liquidrotor``) per
B/R, grid and eps range: building one costs about a second. A cached file carries a header
(format version, the model's key, its length, a SHA-256 checksum); a file that does not match
is rebuilt, never read into the kernel.
"""

from __future__ import annotations

import hashlib
import json
import logging
import math
import os
from functools import lru_cache
from pathlib import Path

import numba as nb
import numpy as np
from scipy.interpolate import CubicSpline

from ..files import atomic_write
from .short import journal_frame

log = logging.getLogger(__name__)

# table header, 8 values: n_eps, n_phi (n_psi), n_half, s_max, h_s, scale (h_psi), eps_table,
# eps_max
#: The table extends this far beyond eps_max in s = -log(1 - eps) (eps 0.95 -> 0.963).
MARGIN = 0.3


def cache_dir() -> Path:
    """Folder of the cached tables (``$LIQUIDROTOR_CACHE`` or ``~/.cache/liquidrotor``)."""
    return Path(os.environ.get("LIQUIDROTOR_CACHE", Path.home() / ".cache" / "liquidrotor"))


def basis_fields(eps: float, B_over_R: float, n_phi: int, n_z: int):
    """The fields S and Q (n_z, n_phi) at eccentricity eps (journal on the x axis)."""
    import scipy.sparse.linalg as spla

    from .film_solver import assemble_film

    A, phi, _zbar = assemble_film(eps, 0.0, B_over_R, n_phi, n_z)
    lu = spla.splu(A.tocsc())
    S = lu.solve(np.broadcast_to(6.0 * np.sin(phi), (n_z, n_phi)).ravel().copy())
    Q = lu.solve(np.broadcast_to(-12.0 * np.cos(phi), (n_z, n_phi)).ravel().copy())
    return S.reshape(n_z, n_phi), Q.reshape(n_z, n_phi), phi


#: Version of the cached table files; a file of another version is rebuilt.
CACHE_FORMAT = 3


def _cache_path(kind: str, key: str) -> Path:
    return cache_dir() / f"{kind}_{hashlib.sha1(key.encode()).hexdigest()[:16]}.npz"


def _load_cached(path: Path, key: str, size: int) -> np.ndarray | None:
    """The cached table if its header matches (format, model key, size, checksum), else None."""
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            table = np.ascontiguousarray(z["table"], dtype=float)
    except (OSError, ValueError, KeyError, TypeError, json.JSONDecodeError) as exc:
        log.warning("cached bearing table %s unreadable (%s): rebuilding", path, exc)
        return None
    ok = (
        isinstance(meta, dict) and meta.get("format") == CACHE_FORMAT and meta.get("key") == key
        and table.ndim == 1 and table.size == size == meta.get("size")
        and meta.get("sha256") == hashlib.sha256(table.tobytes()).hexdigest()
    )  # fmt: skip
    if not ok:
        log.warning("cached bearing table %s does not match its model: rebuilding", path)
        return None
    return table


def guembel_table_size(n_phi: int, n_z: int, n_eps: int) -> int:
    """Length of the Guembel table: header, cos/sin of the grid, weights, spline coefficients."""
    n_half = (n_z + 1) // 2
    return 8 + 2 * n_phi + n_half + 4 * (n_eps - 1) * 2 * n_half * n_phi


def build_table(B_over_R: float, n_phi: int, n_z: int, eps_max: float, n_eps: int) -> np.ndarray:
    """The flat table the compiled kernel reads (see the module docstring), cached on disk."""
    key = f"gumbel-{B_over_R!r}-{n_phi}-{n_z}-{eps_max!r}-{n_eps}"
    path = _cache_path("finite", key)
    size = guembel_table_size(n_phi, n_z, n_eps)
    cached = _load_cached(path, key, size)
    if cached is not None:
        return cached
    # the table reaches a little beyond eps_max (s + MARGIN) so that integrator stages may
    # overshoot while a run stops at eps_max like contact
    s_max = -math.log1p(-eps_max) + MARGIN
    s = np.linspace(0.0, s_max, n_eps)
    n_half = (n_z + 1) // 2
    fields = np.empty((n_eps, 2, n_half, n_phi))
    phi = None
    for k, sk in enumerate(s):
        S, Q, phi = basis_fields(-math.expm1(-sk), B_over_R, n_phi, n_z)
        fields[k, 0] = S[:n_half]
        fields[k, 1] = Q[:n_half]
    coefs = CubicSpline(s, fields, axis=0).c  # (4, n_eps - 1, 2, n_half, n_phi)
    weights = np.full(n_half, 2.0)
    if n_z % 2 == 1:
        weights[-1] = 1.0  # the mid-plane row is not mirrored
    dphi = 2.0 * math.pi / n_phi
    dz = 2.0 / (n_z + 1)
    eps_table = -math.expm1(-s_max)
    head = np.array([n_eps, n_phi, n_half, s_max, s[1] - s[0], dphi * dz / B_over_R**2, eps_table,
                     eps_max])  # fmt: skip
    table = np.concatenate([head, np.cos(phi), np.sin(phi), weights, coefs.ravel()])
    _save(path, key, table)
    return table


def _save(path: Path, key: str, table: np.ndarray) -> None:
    meta = {"format": CACHE_FORMAT, "key": key, "size": int(table.size),
            "sha256": hashlib.sha256(table.tobytes()).hexdigest()}  # fmt: skip
    try:
        def write(tmp):  # a file object: np.savez would append ".npz" to a name
            with open(tmp, "wb") as fh:
                np.savez(fh, table=table, meta=np.array(json.dumps(meta)))

        atomic_write(path, write)  # created exclusively: a planted symlink is not followed
    except OSError as exc:  # a read-only home is no reason to fail
        log.warning("could not cache the bearing table in %s: %s", path.parent, exc)


# The two table kernels are not inlined: they cost microseconds anyway, and inlining their loops
# into every stage of the integrator nearly tripled its compile time (140 s instead of ~50 s).
@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def finite_kernel(d, x, y, u, v, w, want_jac):
    """Guembel force of the tabulated finite bearing and its Jacobian (compiled).

    Same arguments and 12 return values as :func:`liquidrotor.bearings.short._kernel`
    (fx, fy, d/dx, d/dy, d/du, d/dv of fx then of fy, d/dw of fx and fy), in the short
    bearing's units eta omega R B^3 / (2 C^2). The caller checks eps <= eps_max.
    """
    n_eps = int(d[0])
    n_phi = int(d[1])
    n_half = int(d[2])
    h_s = d[4]
    scale = d[5]
    eps, cg, sg, ur, vt = journal_frame(x, y, u, v)  # ur = eps', vt = eps gamma'
    a = w * eps - 2.0 * vt
    b = ur
    s = -math.log1p(-eps)
    k = min(int(s / h_s), n_eps - 2)
    t = s - k * h_s
    npts = n_half * n_phi
    o_cos = 8
    o_sin = o_cos + n_phi
    o_w = o_sin + n_phi
    o_c = o_w + n_half
    c_stride = (n_eps - 1) * 2 * npts
    base0 = o_c + k * 2 * npts
    fr = 0.0
    ft = 0.0
    sc = 0.0
    ss = 0.0
    qc = 0.0
    qs = 0.0
    dc = 0.0
    ds = 0.0
    for r in range(n_half):
        wr = d[o_w + r]
        for j in range(n_phi):
            i_s = base0 + r * n_phi + j
            i_q = i_s + npts
            S = ((d[i_s] * t + d[i_s + c_stride]) * t + d[i_s + 2 * c_stride]) * t + d[
                i_s + 3 * c_stride
            ]
            Q = ((d[i_q] * t + d[i_q + c_stride]) * t + d[i_q + 2 * c_stride]) * t + d[
                i_q + 3 * c_stride
            ]
            P = a * S + b * Q
            if P > 0.0:
                cw = wr * d[o_cos + j]
                sw = wr * d[o_sin + j]
                fr += P * cw
                ft += P * sw
                sc += S * cw
                ss += S * sw
                if want_jac:
                    dS = (3.0 * d[i_s] * t + 2.0 * d[i_s + c_stride]) * t + d[i_s + 2 * c_stride]
                    dQ = (3.0 * d[i_q] * t + 2.0 * d[i_q + c_stride]) * t + d[i_q + 2 * c_stride]
                    dP = a * dS + b * dQ
                    qc += Q * cw
                    qs += Q * sw
                    dc += dP * cw
                    ds += dP * sw
    fr *= -scale
    ft *= -scale
    fx = cg * fr - sg * ft
    fy = sg * fr + cg * ft
    # rotating-frame partials: by a, by b, by eps at fixed (a, b)
    ar, at = -scale * sc, -scale * ss
    if not want_jac:
        return _force_only(eps, cg, sg, fx, fy, ar, at)
    dsde = 1.0 / (1.0 - eps)
    return _cartesian(
        eps, cg, sg, w, ur, vt, fx, fy, ar, at, -scale * qc, -scale * qs, -scale * dsde * dc,
        -scale * dsde * ds,
    )  # fmt: skip


@nb.njit(cache=True, inline="always")
def _force_only(eps, cg, sg, fx, fy, ar, at):
    """The 12 kernel values without the Jacobian: force and d/dw = eps * d/da (turned)."""
    z = 0.0
    return fx, fy, z, z, z, z, z, z, z, z, eps * (cg * ar - sg * at), eps * (sg * ar + cg * at)


@nb.njit(cache=True, inline="always")
def _cartesian(eps, cg, sg, w, ur, vt, fx, fy, ar, at, br, bt, er, et):
    """Cartesian force Jacobian from the journal-frame partials (12 values as ``_kernel``).

    The journal-frame force f'(eps, a, b) with a = w eps - 2 vt, b = ur is turned by gamma;
    (ar, at), (br, bt), (er, et) are its (radial, tangential) partials by a, by b and by eps.
    """
    ur_, ut_ = 2.0 * sg * ar + cg * br, 2.0 * sg * at + cg * bt
    vr_, vt_ = -2.0 * cg * ar + sg * br, -2.0 * cg * at + sg * bt
    # d/deps (a moves with eps through w eps) and d/dgamma (the frame turns; a, b with it)
    e_r, e_t = er + w * ar, et + w * at
    g_r, g_t = 2.0 * ur * ar + vt * br, 2.0 * ur * at + vt * bt
    gx = -fy + cg * g_r - sg * g_t
    gy = fx + sg * g_r + cg * g_t
    ex = cg * e_r - sg * e_t
    ey = sg * e_r + cg * e_t
    inv = 1.0 / max(eps, 1e-300)
    fx_x = ex * cg - gx * sg * inv
    fx_y = ex * sg + gx * cg * inv
    fy_x = ey * cg - gy * sg * inv
    fy_y = ey * sg + gy * cg * inv
    fx_u = cg * ur_ - sg * ut_
    fy_u = sg * ur_ + cg * ut_
    fx_v = cg * vr_ - sg * vt_
    fy_v = sg * vr_ + cg * vt_
    fx_w = eps * (cg * ar - sg * at)
    fy_w = eps * (sg * ar + cg * at)
    return fx, fy, fx_x, fx_y, fx_u, fx_v, fy_x, fy_y, fy_u, fy_v, fx_w, fy_w


# ------------------------------------------------- Swift-Stieber (Reynolds) condition
def build_reynolds_table(
    B_over_R: float, n_phi: int, n_z: int, eps_max: float, n_eps: int, n_psi: int
) -> np.ndarray:
    """Table of the Reynolds-condition force for unit (a, b) = (cos psi, sin psi), cached.

    The complementarity problem Pi >= 0, A Pi - rhs >= 0, Pi (A Pi - rhs) = 0 is positively
    homogeneous in its right-hand side, so f'(eps, a, b) = r F(eps, psi) with
    (a, kappa b) = r (cos psi, sin psi): a table over (s, psi), interpolated by Catmull-Rom
    cubics (C1, derivatives for the Jacobian), is all the model needs. kappa(eps), the ratio
    of the short bearing's squeeze to rotation force, spreads the direction: near the wall the
    squeeze term is ~50 times stronger and F would otherwise change over a few degrees of psi.
    """
    from .film_solver import solve_reynolds
    from .short import _kernel

    key = f"swift-stieber-{B_over_R!r}-{n_phi}-{n_z}-{eps_max!r}-{n_eps}-{n_psi}"
    path = _cache_path("reynolds", key)
    size = 8 + n_eps + 2 * n_eps * n_psi
    cached = _load_cached(path, key, size)
    if cached is not None:
        return cached
    s_max = -math.log1p(-eps_max) + MARGIN
    s = np.linspace(0.0, s_max, n_eps)
    psi = np.arange(n_psi) * (2.0 * math.pi / n_psi)
    vals = np.empty((n_eps, n_psi, 2))
    kappa = np.empty(n_eps)
    for i, sk in enumerate(s):
        e = -math.expm1(-sk)
        rot = _kernel(e, 0.0, 0.0, 0.5 * (e - 1.0), 1.0, False)  # a = 1, b = 0
        sq = _kernel(e, 0.0, 1.0, 0.5 * e, 1.0, False)  # a = 0, b = 1
        kappa[i] = math.hypot(sq[0], sq[1]) / math.hypot(rot[0], rot[1])
        for j, pj in enumerate(psi):
            a, b = math.cos(pj), math.sin(pj) / kappa[i]
            # journal on the x axis, w = 1: a = eps - 2 v, b = u
            sol = solve_reynolds(e, 0.0, b, 0.5 * (e - a), B_over_R=B_over_R, n_phi=n_phi,
                                 n_z=n_z, cavitation="reynolds")  # fmt: skip
            vals[i, j] = sol.f
    head = np.array([n_eps, n_psi, 0.0, s_max, s[1] - s[0], psi[1], -math.expm1(-s_max), eps_max])
    table = np.concatenate([head, kappa, vals.ravel()])
    _save(path, key, table)
    return table


@nb.njit(cache=True, inline="always")
def _catmull_rom(t):
    t2 = t * t
    t3 = t2 * t
    w = (0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
         0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (t3 - t2))  # fmt: skip
    dw = (0.5 * (-3.0 * t2 + 4.0 * t - 1.0), 0.5 * (9.0 * t2 - 10.0 * t),
          0.5 * (-9.0 * t2 + 8.0 * t + 1.0), 0.5 * (3.0 * t2 - 2.0 * t))  # fmt: skip
    return w, dw


@nb.njit(cache=True, inline="always")
def _node(d, base, i, n, stride):
    """Table value at s-node i; ghost nodes beyond the ends by quadratic extrapolation."""
    if i < 0:
        return 3.0 * d[base] - 3.0 * d[base + stride] + d[base + 2 * stride]
    if i > n - 1:
        e = base + (n - 1) * stride
        return 3.0 * d[e] - 3.0 * d[e - stride] + d[e - 2 * stride]
    return d[base + i * stride]


@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def reynolds_kernel(d, x, y, u, v, w, want_jac):
    """Reynolds-condition force of the tabulated finite bearing and its Jacobian (compiled).

    Same arguments and return values as :func:`finite_kernel`.
    """
    n_eps = int(d[0])
    n_psi = int(d[1])
    h_s = d[4]
    h_p = d[5]
    eps, cg, sg, ur, vt = journal_frame(x, y, u, v)  # ur = eps', vt = eps gamma'
    a = w * eps - 2.0 * vt
    b = ur
    sv = -math.log1p(-eps)
    k = min(int(sv / h_s), n_eps - 2)
    ts = sv / h_s - k
    ws, dws = _catmull_rom(ts)
    kap = 0.0
    dkap = 0.0
    for p in range(4):
        kv = _node(d, 8, k - 1 + p, n_eps, 1)
        kap += ws[p] * kv
        dkap += dws[p] * kv
    dkap /= h_s
    bk = kap * b
    r = math.hypot(a, bk)
    psi = math.atan2(bk, a)
    if psi < 0.0:
        psi += 2.0 * math.pi
    j = int(psi / h_p) % n_psi
    tp = psi / h_p - int(psi / h_p)
    wp, dwp = _catmull_rom(tp)
    F0 = 0.0
    F1 = 0.0
    Fs0 = 0.0
    Fs1 = 0.0
    Fp0 = 0.0
    Fp1 = 0.0
    stride = 2 * n_psi
    for p in range(4):
        for q in range(4):
            o = 8 + n_eps + 2 * ((j - 1 + q) % n_psi)
            v0 = _node(d, o, k - 1 + p, n_eps, stride)
            v1 = _node(d, o + 1, k - 1 + p, n_eps, stride)
            c = ws[p] * wp[q]
            F0 += c * v0
            F1 += c * v1
            cp = ws[p] * dwp[q]
            Fp0 += cp * v0
            Fp1 += cp * v1
            if want_jac:
                cs = dws[p] * wp[q]
                Fs0 += cs * v0
                Fs1 += cs * v1
    fr = r * F0
    ft = r * F1
    fx = cg * fr - sg * ft
    fy = sg * fr + cg * ft
    cp_, sp_ = math.cos(psi), math.sin(psi)
    Fp0 /= h_p
    Fp1 /= h_p
    ar = cp_ * F0 - sp_ * Fp0
    at = cp_ * F1 - sp_ * Fp1
    if not want_jac:
        return _force_only(eps, cg, sg, fx, fy, ar, at)
    bkr = sp_ * F0 + cp_ * Fp0  # by kappa b
    bkt = sp_ * F1 + cp_ * Fp1
    dsde = 1.0 / (1.0 - eps)
    er = dsde * (r * Fs0 / h_s + bkr * b * dkap)
    et = dsde * (r * Fs1 / h_s + bkt * b * dkap)
    return _cartesian(eps, cg, sg, w, ur, vt, fx, fy, ar, at, kap * bkr, kap * bkt, er, et)


@lru_cache(maxsize=16)
def table(
    B_over_R: float, n_phi: int, n_z: int, eps_max: float, n_eps: int, cavitation: str, n_psi: int
) -> np.ndarray:
    """The kernel's read-only table of a finite bearing (built once per process, cached on disk).

    ``cavitation`` "gumbel" gives :func:`build_table`, "reynolds" :func:`build_reynolds_table`.
    """
    if cavitation == "gumbel":
        t = build_table(B_over_R, n_phi, n_z, eps_max, n_eps)
    else:
        t = build_reynolds_table(B_over_R, n_phi, n_z, eps_max, n_eps, n_psi)
    t.setflags(write=False)
    return t
