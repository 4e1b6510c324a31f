"""Short journal bearing with the Guembel (pi-film) condition, in closed form.

The dimensionless short-bearing pressure, eq. (6) with ERRATA.md no. 2 (the
bracket is linear), is

    Pi = (B/2R)^2 * 3/H^3 * (dH/dphi + 2 dH/dtau) * (zbar^2 - 1),

with the film height H = 1 - x cos(Phi) - y sin(Phi) (ERRATA.md no. 3; x, y the
journal centre in clearance units, x pointing down). Integrating over the
bearing width and over the half of the circumference where Pi >= 0 (Guembel),
eq. (8) becomes

    f = [f_x, f_y] = integral_{g < 0} g(Phi) / H^3 [cos Phi, sin Phi] dPhi,
    g(Phi) = (w x - 2 y') sin Phi - (w y + 2 x') cos Phi,

with F = eta_B R_B B_B^3 / (2 C^2) * f in SI units (velocities d/dt, w the
rotor speed in rad/s) or F / (m g) = S_m f in Table 1's units (w = 1,
velocities d/dtau). The region g < 0 is an interval of length pi whose ends are
the zeros of g, so the integrand vanishes there and the Jacobian needs no
boundary terms.

In the frame turned by the attitude angle gamma (H = 1 - eps cos theta) all
integrals have closed-form antiderivatives. They are written here in forms that
stay exact as eps -> 0 (no 1/eps cancellation):

    F1 = int 1/H     = 2/sqrt(1-eps^2) atan2(sqrt(1+eps) sin(t/2), sqrt(1-eps) cos(t/2))
    F2 = int 1/H^2   = (eps sin t / H + F1) / (1 - eps^2)
    F3 = int 1/H^3   = (eps sin t / H^2 + 3 F2 - F1) / (2 (1 - eps^2))
    Fcc = int cos^2/H^3 = (sin t (3 eps + cos t (1 - 4 eps^2)) / H^2
                          + (1 + 2 eps^2) F1) / (2 (1 - eps^2)^2)
    Fsc = int sin cos/H^3 = -cos^2 t / (2 H^2)
    Fss = F3 - Fcc
    S4 = int sin/H^4 = -cos t (1 + H + H^2) / (3 H^3)

and the integrals over H^4 the Jacobian needs follow from d/deps (int P/H^3)
= 3 int P cos/H^4. The kernels are compiled with numba; the numpy entry points
broadcast and refuse eps >= 1 (journal touching the bearing wall).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numba as nb
import numpy as np
from scipy.optimize import brentq

from ..errors import BearingContactError, ParameterError, ShortBearingWarning
from . import codes
from .base import BearingModel, positive_finite, shaped

__all__ = [
    "ShortBearing",
    "bearing_force_dimensional",
    "bearing_scale",
    "short_bearing_force",
    "short_bearing_jacobian",
    "static_bearing_force",
]


@nb.njit(cache=True)
def _antiderivatives(eps, s, c, sh, ch, want_d):
    """Antiderivatives at theta and (if want_d) their eps-derivatives.

    Parameters are eps, sin(theta), cos(theta), sin(theta/2), cos(theta/2) with
    theta in (-2 pi, 2 pi), where the atan2 form of F1 is continuous.
    Returns (Fcc, Fsc, Fss, dFcc, dFsc, dFss, S4), d = d/deps (zeros unless want_d).
    """
    e2 = eps * eps
    q = 1.0 - e2
    h = 1.0 - eps * c
    ih = 1.0 / h
    ih2 = ih * ih
    ih3 = ih2 * ih
    f1 = 2.0 / math.sqrt(q) * math.atan2(math.sqrt(1.0 + eps) * sh, math.sqrt(1.0 - eps) * ch)
    f2 = (eps * s * ih + f1) / q
    d3 = 2.0 * q
    f3 = (eps * s * ih2 + 3.0 * f2 - f1) / d3
    poly = 3.0 * eps + c * (1.0 - 4.0 * e2)
    dcc = 2.0 * q * q
    fcc = (s * poly * ih2 + (1.0 + 2.0 * e2) * f1) / dcc
    fsc = -0.5 * c * c * ih2
    if not want_d:
        return fcc, fsc, f3 - fcc, 0.0, 0.0, 0.0, 0.0
    df1 = (s * ih + eps * f1) / q
    df2 = (s * ih + eps * s * c * ih2 + df1 + 2.0 * eps * f2) / q
    df3 = (s * ih2 + 2.0 * eps * s * c * ih3 + 3.0 * df2 - df1 + 4.0 * eps * f3) / d3
    dn = (
        s * (3.0 - 8.0 * eps * c) * ih2
        + 2.0 * s * poly * c * ih3
        + 4.0 * eps * f1
        + (1.0 + 2.0 * e2) * df1
    )
    dfcc = (dn + 8.0 * eps * q * fcc) / dcc
    dfsc = -c * c * c * ih3
    s4 = -c * (1.0 + h + h * h) * ih3 / 3.0
    return fcc, fsc, f3 - fcc, dfcc, dfsc, df3 - dfcc, s4


@nb.njit(cache=True)
def journal_frame(x, y, u, v):
    """Offset eps, its direction (cos gamma, sin gamma) and the velocity in the frame turned
    by gamma: radial eps' and tangential eps gamma' (compiled; every film model starts here).

    eps by hypot: for offsets ~1e-158, x*x underflows and the direction would lose digits.
    """
    eps = math.hypot(x, y)
    if eps > 0.0:
        cg = x / eps
        sg = y / eps
    else:
        cg = 1.0
        sg = 0.0
    return eps, cg, sg, cg * u + sg * v, -sg * u + cg * v


@nb.njit(cache=True, inline="always")
def bearing_kernel(x, y, u, v, w):
    """Short-bearing force and Jacobian for one journal state (compiled).

    See :func:`_kernel`.
    """
    return _kernel(x, y, u, v, w, True)


@nb.njit(cache=True)
def _kernel(x, y, u, v, w, want_jac):
    """Short-bearing force and (if want_jac) Jacobian for one journal state (compiled).

    Parameters
    ----------
    x, y : float
        Journal centre in clearance units (x down). Must satisfy x^2 + y^2 < 1.
    u, v : float
        Journal velocity in clearance units per unit time.
    w : float
        Rotor angular speed in the same time unit (1 in tau units).

    Returns
    -------
    tuple
        (fx, fy, fx_x, fx_y, fx_u, fx_v, fy_x, fy_y, fy_u, fy_v, fx_w, fy_w):
        the force of the text above and its partial derivatives.
    """
    eps, cg, sg, ur, vt = journal_frame(x, y, u, v)
    # g(theta) = A sin(theta) + Bc cos(theta) in that frame
    a_ = w * eps - 2.0 * vt
    bc = -2.0 * ur
    beta = math.atan2(bc, a_)
    # g < 0 on theta in (pi - beta, 2 pi - beta); shift the start into [-pi, pi)
    t1 = math.pi - beta
    if t1 >= math.pi:
        t1 -= 2.0 * math.pi
    sh = math.sin(0.5 * t1)
    ch = math.cos(0.5 * t1)
    s1 = 2.0 * sh * ch
    c1 = ch * ch - sh * sh
    # theta2 = theta1 + pi: sin, cos change sign; half angles (ch, -sh)
    p_cc, p_sc, p_ss, p_dcc, p_dsc, p_dss, p_s4 = _antiderivatives(eps, -s1, -c1, ch, -sh, want_jac)
    m_cc, m_sc, m_ss, m_dcc, m_dsc, m_dss, m_s4 = _antiderivatives(eps, s1, c1, sh, ch, want_jac)
    jcc = p_cc - m_cc
    jsc = p_sc - m_sc
    jss = p_ss - m_ss
    fr = a_ * jsc + bc * jcc
    ft = a_ * jss + bc * jsc
    fx = cg * fr - sg * ft
    fy = sg * fr + cg * ft
    # derivative with respect to the speed w: dg/dw = eps sin(theta)
    fx_w = eps * (cg * jsc - sg * jss)
    fy_w = eps * (sg * jsc + cg * jss)
    if not want_jac:
        return fx, fy, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, fx_w, fy_w
    lccc = (p_dcc - m_dcc) / 3.0
    lccs = (p_dsc - m_dsc) / 3.0
    lcss = (p_dss - m_dss) / 3.0
    lsss = (p_s4 - m_s4) - lccs
    # local Jacobian: positions (xi, eta), velocities (xi', eta')
    r_x = w * jsc + 3.0 * (a_ * lccs + bc * lccc)
    t_x = w * jss + 3.0 * (a_ * lcss + bc * lccs)
    r_y = -w * jcc + 3.0 * (a_ * lcss + bc * lccs)
    t_y = -w * jsc + 3.0 * (a_ * lsss + bc * lcss)
    r_u = -2.0 * jcc
    t_u = -2.0 * jsc
    r_v = -2.0 * jsc
    t_v = -2.0 * jss
    # rotate back: J = R J_loc R^T with R = [[cg, -sg], [sg, cg]]
    # R J
    a11 = cg * r_x - sg * t_x
    a12 = cg * r_y - sg * t_y
    a21 = sg * r_x + cg * t_x
    a22 = sg * r_y + cg * t_y
    b11 = cg * r_u - sg * t_u
    b12 = cg * r_v - sg * t_v
    b21 = sg * r_u + cg * t_u
    b22 = sg * r_v + cg * t_v
    # (R J) R^T, R^T = [[cg, sg], [-sg, cg]]
    fx_x = a11 * cg - a12 * sg
    fx_y = a11 * sg + a12 * cg
    fy_x = a21 * cg - a22 * sg
    fy_y = a21 * sg + a22 * cg
    fx_u = b11 * cg - b12 * sg
    fx_v = b11 * sg + b12 * cg
    fy_u = b21 * cg - b22 * sg
    fy_v = b21 * sg + b22 * cg
    return fx, fy, fx_x, fx_y, fx_u, fx_v, fy_x, fy_y, fy_u, fy_v, fx_w, fy_w


@nb.njit(cache=True)
def _force_loop(x, y, u, v, w, out):
    for i in range(x.size):
        r = bearing_kernel(x[i], y[i], u[i], v[i], w[i])
        for k in range(12):
            out[i, k] = r[k]


def _check_contact(x: np.ndarray, y: np.ndarray) -> None:
    eps = np.hypot(x, y)
    bad = ~(eps < 1.0)
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        raise BearingContactError(
            f"journal eccentricity eps = {float(eps.flat[i])!r} >= 1 at state index {i} "
            f"(x={float(x.flat[i])!r}, y={float(y.flat[i])!r}): the journal touches the "
            "bearing wall, "
            "where the short-bearing film model does not hold"
        )


def _evaluate(x, y, dx, dy, w=1.0) -> tuple[np.ndarray, tuple[int, ...]]:
    arrs = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (x, y, dx, dy, w)))
    shape = arrs[0].shape
    flat = [np.ascontiguousarray(a).ravel() for a in arrs]
    for name, a in zip(("x", "y", "dx", "dy", "w"), flat, strict=True):
        if not np.all(np.isfinite(a)):
            raise ParameterError(f"short_bearing_force: {name} contains non-finite values")
    _check_contact(flat[0], flat[1])
    out = np.empty((flat[0].size, 12))
    _force_loop(*flat, out)
    bad = ~np.all(np.isfinite(out), axis=1)
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        raise ParameterError(
            f"short_bearing_force: the force overflows at state index {i} (x={flat[0][i]!r}, "
            f"y={flat[1][i]!r}, dx={flat[2][i]!r}, dy={flat[3][i]!r}, w={flat[4][i]!r}): "
            "velocities or speed too large for a float"
        )
    return out, shape


def short_bearing_force(x, y, dx, dy, w=1.0) -> tuple[np.ndarray, np.ndarray]:
    """Dimensionless short-bearing force, eqs. (6)-(8) with the Guembel condition.

    Parameters
    ----------
    x, y : array_like
        Journal centre in clearance units (x down, y horizontal); eps = hypot(x, y) < 1.
    dx, dy : array_like
        Journal velocity, derivatives with respect to tau = omega t.
    w : array_like, optional
        Rotor speed in the time unit of the velocities; 1 (default) in tau units.

    Returns
    -------
    fx, fy : float or numpy.ndarray
        The force with F / (m g) = S_m * f (Table 1), broadcast to a common shape (floats
        for scalar input).

    Raises
    ------
    BearingContactError
        If any state has eps >= 1 (journal touching the bearing).
    ValueError
        If any input is not finite.

    Examples
    --------
    >>> fx, fy = short_bearing_force(0.5, 0.0, 0.0, 0.0)
    >>> round(float(fx), 6), round(float(fy), 6)
    (-0.888889, 1.2092)
    """
    out, shape = _evaluate(x, y, dx, dy, w)
    return shaped(out[:, 0], shape), shaped(out[:, 1], shape)


def short_bearing_jacobian(x, y, dx, dy, w=1.0) -> np.ndarray:
    """Jacobian d(fx, fy)/d(x, y, dx, dy) of :func:`short_bearing_force` (analytic).

    Parameters
    ----------
    x, y, dx, dy, w : array_like
        As for :func:`short_bearing_force`.

    Returns
    -------
    numpy.ndarray
        Shape (..., 2, 4): rows fx, fy; columns x, y, dx, dy.

    Raises
    ------
    BearingContactError
        If any state has eps >= 1.

    Examples
    --------
    >>> J = short_bearing_jacobian(0.0, 0.0, 0.0, 0.0)  # centred journal: f = -pi (dx, dy)
    >>> J[:, 2:].round(6).tolist()
    [[-3.141593, 0.0], [0.0, -3.141593]]
    """
    out, shape = _evaluate(x, y, dx, dy, w)
    return out[:, 2:10].reshape((*shape, 2, 4))


def bearing_scale(R_B: float, B_B: float, C: float, eta_B: float) -> float:
    """Force scale eta_B R_B B_B^3 / (2 C^2) in N s, so that F = scale * f(w = omega).

    Parameters
    ----------
    R_B, B_B, C : float
        Bearing radius, width and radial clearance, m (> 0).
    eta_B : float
        Oil viscosity, Pa s (> 0).

    Returns
    -------
    float
        The scale in N s.

    Raises
    ------
    ParameterError
        If a value is not finite and > 0.

    Examples
    --------
    >>> bearing_scale(R_B=0.01, B_B=0.01, C=1e-5, eta_B=0.01)
    0.5
    """
    for name, v in (("R_B", R_B), ("B_B", B_B), ("C", C), ("eta_B", eta_B)):
        positive_finite("bearing", name, v)
    return eta_B * R_B * B_B**3 / (2.0 * C**2)


def bearing_force_dimensional(x, y, xdot, ydot, omega, *, R_B, B_B, C, eta_B):
    """Short-bearing force in newtons, eq. (8).

    Parameters
    ----------
    x, y : array_like
        Journal centre in m (x down).
    xdot, ydot : array_like
        Journal velocity in m/s.
    omega : array_like
        Rotor speed in rad/s.
    R_B, B_B, C, eta_B : float
        Bearing radius (m), width (m), radial clearance (m), viscosity (Pa s), all > 0.

    Returns
    -------
    Fx, Fy : float or numpy.ndarray
        Force on the journal in N (floats for scalar input).

    Raises
    ------
    ParameterError
        For a geometry or viscosity that is not finite and > 0, or a non-finite state.
    BearingContactError
        If the journal is at or beyond the wall (hypot(x, y) >= C).

    Examples
    --------
    >>> Fx, Fy = bearing_force_dimensional(5e-6, 0.0, 0.0, 0.0, 100.0,
    ...                                    R_B=0.01, B_B=0.01, C=1e-5, eta_B=0.01)
    >>> round(float(Fx), 3), round(float(Fy), 3)  # 0.5 N s * 100 rad/s * (f_r, f_t)(0.5)
    (-44.444, 60.46)
    """
    k = bearing_scale(R_B, B_B, C, eta_B)
    x, y, xdot, ydot = (np.asarray(a, dtype=float) / C for a in (x, y, xdot, ydot))
    out, shape = _evaluate(x, y, xdot, ydot, omega)
    return shaped(k * out[:, 0], shape), shaped(k * out[:, 1], shape)


def static_bearing_force(eps) -> tuple[np.ndarray, np.ndarray]:
    """Ocvirk's static short-bearing force (f_r, f_t) along and across the journal offset.

    f_r = -2 eps^2 / (1 - eps^2)^2, f_t = (pi/2) eps / (1 - eps^2)^(3/2) (ERRATA.md, the static
    case of eqs. 6-8).

    Parameters
    ----------
    eps : array_like
        Journal eccentricity, 0 <= eps < 1.

    Returns
    -------
    f_r, f_t : numpy.ndarray
        Radial (along the offset) and tangential force in the units of f (F = S_m f m g).

    Examples
    --------
    >>> fr, ft = static_bearing_force(0.5)
    >>> round(float(fr), 6), round(float(ft), 6)
    (-0.888889, 1.2092)
    """
    e = np.asarray(eps, dtype=float)
    q = 1.0 - e * e
    return -2.0 * e * e / q**2, 0.5 * math.pi * e / q**1.5


def _static_eccentricity(S_m: float) -> float:
    """Eccentricity at which S_m |f_static(eps)| = 1 (the bearing carries m g)."""

    def resid(e):
        fr, ft = static_bearing_force(e)
        return S_m * math.hypot(float(fr), float(ft)) - 1.0

    return brentq(resid, 0.0, 1.0 - 1e-15, xtol=1e-15, rtol=1e-15, maxiter=200)


@dataclass(frozen=True)
class ShortBearing(BearingModel):
    """The paper's short bearing in closed form (eqs. 6-8, Guembel condition).

    Examples
    --------
    >>> b = ShortBearing()
    >>> x, y = b.static_journal(1.0)
    >>> round(math.hypot(x, y), 4)  # eccentricity carrying the weight at S_m = 1
    0.4148
    """

    model = "short"
    dimensional_parameters = False
    code = codes.SHORT

    def kernel_data(self, *, force_scale, lscale, velocity_scale) -> np.ndarray:
        """[1.0]: the closed form needs no data (the factor 1 scales the force).

        Parameters
        ----------
        force_scale : float
            Unused: the closed form's force is in the kernel's unit already
            (:meth:`BearingModel.kernel_data`).
        lscale : float
            Unused.
        velocity_scale : float
            Unused.

        Returns
        -------
        numpy.ndarray
            ``array([1.])``.

        Examples
        --------
        >>> ShortBearing().kernel_data(force_scale=2.0, lscale=1.0, velocity_scale=1.0)
        array([1.])
        """
        return np.ones(1)

    def complete(self, *, units, B_over_R=None, R_over_C=None) -> ShortBearing:
        """Warn (:class:`ShortBearingWarning`) when B_B >= R_B.

        Parameters
        ----------
        units : {"SI", "dimensionless"}
            The rotor's unit system (either is accepted).
        B_over_R : float, optional
            B_B / R_B of a Dimensional rotor; eq. (6) assumes B_B < R_B.
        R_over_C : float, optional
            R_B / C (unused).

        Returns
        -------
        ShortBearing
            This model.

        Warns
        -----
        ShortBearingWarning
            When B_over_R >= 1.

        Examples
        --------
        >>> import warnings
        >>> with warnings.catch_warnings(record=True) as w:
        ...     warnings.simplefilter("always")
        ...     _ = ShortBearing().complete(units="SI", B_over_R=1.2)
        >>> w[0].category.__name__
        'ShortBearingWarning'
        """
        if B_over_R is not None and B_over_R >= 1.0:
            warnings.warn(
                f"B_B / R_B = {B_over_R!r} >= 1: the short-bearing assumption "
                "(B_B < R_B, eq. 6) is questionable",
                ShortBearingWarning,
                stacklevel=4,
            )
        return self

    def static_journal(self, S_m: float) -> tuple[float, float]:
        """Ocvirk's eccentricity for the load, attitude from atan2(f_t, f_r).

        Solves S_m |f_static(eps)| = 1 (:func:`static_bearing_force`, eq. 8 at rest).

        Parameters
        ----------
        S_m : float
            Modified Sommerfeld number sigma omega_bar (> 0).

        Returns
        -------
        tuple of float
            (x_B, y_B) in clearances: x down, the attitude angle towards +y (the rotation).

        Examples
        --------
        >>> x, y = ShortBearing().static_journal(10.0)  # light load: near the centre
        >>> round(math.hypot(x, y), 4), y > 10 * abs(x)  # attitude near 90 degrees
        (0.0631, True)
        """
        eps = _static_eccentricity(S_m)
        fr, ft = (float(v) for v in static_bearing_force(eps))
        gamma = math.pi - math.atan2(ft, fr)
        return eps * math.cos(gamma), eps * math.sin(gamma)
