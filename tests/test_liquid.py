"""The liquid from its physical data (issue 12): filling, continuous model, fitted ring.

Every physics check is against an independent reference: closed forms of the literature
(Kollmann's critical speed, the potential-flow wave frequencies), an added mass from the kinetic
energy of a numerically solved Laplace problem, the exact Bessel-function solution of the
linearised Navier-Stokes problem, and the package's own linear analysis of the equivalent-mass
and ring rotors (a different code path: the Jacobian of ConstantSpeedSystem).
"""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import quad, solve_bvp
from scipy.optimize import brentq, newton
from scipy.special import digamma, factorial, ive, kve

import liquidrotor as lr
from liquidrotor.analyses.liquid import RingLiquid, Structure, eigenvalues
from liquidrotor.model.continuum import InviscidLiquid, ViscousLiquid, exact_ring

RIGID = lr.RigidBearing()


def rotor(k_over_m=16.0, d_a=0.0, bearing=RIGID):
    """A dimensionless rotor on rigid supports with omega_n^2 = k_D/m_D."""
    return lr.Dimensionless(
        m_B=0.1, m_D=0.9, k_D=0.9 * k_over_m, d_a=d_a, rho=0.0, sigma=1.0, bearing=bearing
    )


def liquid_eigenvalues(model, w):
    """Eigenvalues of the liquid alone (cavity held fixed), inertial frame."""
    b = model.blocks(w)
    return np.linalg.eigvals(np.linalg.solve(b.E, b.A))


# --------------------------------------------------------------------------- the filling
GOOD = dict(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3)


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"filling_ratio": 0.0}, "filling_ratio"),
        ({"filling_ratio": 1.0}, "filling_ratio"),
        ({"filling_ratio": -0.2}, "filling_ratio"),
        ({"filling_ratio": 1.3}, "filling_ratio"),
        ({"viscosity": -1e-3}, "viscosity"),
        ({"mass": -1.0}, "mass"),
        ({"mass": 0.0}, "mass"),
        ({"density": -5.0, "mass": None}, "density"),
        ({"radius": 0.0}, "radius"),
        ({"length": float("nan")}, "length"),
        ({"rotor_radius": 0.04}, "radius"),
        ({"mass": 1.0, "density": 1000.0}, "disagree"),
    ],
)
def test_bad_fillings_are_refused_naming_the_field(change, field):
    kw = {**GOOD, "mass": 0.75, **change}
    kw = {k: v for k, v in kw.items() if v is not None}
    with pytest.raises(lr.ParameterError, match=field):
        lr.LiquidFill(**kw)


def test_neither_mass_nor_density_is_refused():
    with pytest.raises(lr.ParameterError, match="mass"):
        lr.LiquidFill(**GOOD)


@given(
    a=st.floats(0.01, 1.0),
    ell=st.floats(0.01, 2.0),
    d=st.floats(0.01, 0.99),
    rho=st.floats(500.0, 2000.0),
)
def test_mass_is_the_annulus_of_the_half(a, ell, d, rho):
    f = lr.LiquidFill(radius=a, length=ell, filling_ratio=d, viscosity=0.0, density=rho)
    assert math.isclose(f.mass, rho * math.pi * (a * a - (d * a) ** 2) * ell, rel_tol=1e-12)
    assert math.isclose(f.full_mass, rho * math.pi * a * a * ell, rel_tol=1e-12)
    assert math.isclose(lr.LiquidFill(**{**GOOD, "mass": f.mass}).mass, f.mass)


def test_fill_toml_round_trip_both_unit_systems(tmp_path):
    f = lr.LiquidFill(**GOOD, density=998.0, rotor_radius=0.08)
    g = lr.io.load_fill(lr.io.save_fill(f, tmp_path / "f.toml", description="water"))
    assert g == f
    q = f.to_dimensionless(lr.presets.paper())
    assert lr.io.load_fill(lr.io.save_fill(q, tmp_path / "q.toml")) == q
    (tmp_path / "bad.toml").write_text("[liquid]\nradius = 0.05\nlength = 0.2\n"
                                       "filling_ratio = 1.5\nviscosity = 0.0\nmass = 1.0\n")
    with pytest.raises(lr.ParameterError, match="filling_ratio"):
        lr.io.load_fill(tmp_path / "bad.toml")
    (tmp_path / "typo.toml").write_text("[liquid]\nradius = 0.05\nlenght = 0.2\n")
    with pytest.raises(lr.ParameterError, match="lenght"):
        lr.io.load_fill(tmp_path / "typo.toml")


# --------------------------------------------------------------------------- inviscid limits
def test_completely_filled_cavity_is_rigid_added_mass():
    """delta -> 0: the liquid moves with the cavity; omega = sqrt(k / (m_D + m_F))."""
    q, mu = rotor(), 0.3
    fill = lr.DimensionlessFill(filling_ratio=1e-4, mass=mu, viscosity=0.0)
    expected = math.sqrt(q.k_D / (q.m_D + mu))
    for w in (0.5, 2.0, 6.0):
        lam = eigenvalues(Structure.of(q, mu), InviscidLiquid(fill), w)
        for whirl in (1j * expected, -1j * expected):  # forward and backward
            assert np.min(np.abs(lam - whirl)) < 1e-6 * expected
        assert lam.real.max() < 1e-6


def test_kollmann_synchronous_whirl_has_the_full_cavity_mass():
    """Kollmann (1962): the partially filled rotor has the critical speed of the completely
    filled one; the full cavity's mass comes from the geometry, rho pi a^2 length."""
    p = lr.presets.paper().variant("empty").replace(bearing=RIGID, d_a=0.0)
    fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.7, viscosity=0.0,
                         density=1000.0)  # fmt: skip
    m_full = 1000.0 * math.pi * 0.05**2 * 0.25
    w_K = math.sqrt(p.k_D / (p.m_D + m_full))  # rad/s
    f_K = w_K / (2 * math.pi)
    res = lr.continuum_stability(p, fill, f_K, 1.01 * f_K, n=2, model="inviscid")
    wbar = p.omega_bar(f_K)
    assert np.min(np.abs(res.eigenvalues[0] - 1j * wbar)) < 1e-9 * wbar


@pytest.mark.parametrize("delta", [0.3, 0.6, 0.9])
def test_waves_of_the_fixed_cavity_whirl_at_the_potential_flow_ratios(delta):
    """Cavity held fixed: 1 + k +- sqrt(k (1 + k)), k = (1 - d^2)/(1 + d^2) (Wolf 1968); the
    viscous model at small viscosity gives the same to O(sqrt(E))."""
    kap = (1 - delta**2) / (1 + delta**2)
    ref = sorted([1 + kap - math.sqrt(kap * (1 + kap)), 1 + kap + math.sqrt(kap * (1 + kap))])
    w = 3.0
    fill = lr.DimensionlessFill(filling_ratio=delta, mass=0.4, viscosity=0.0)
    lam = liquid_eigenvalues(InviscidLiquid(fill), w)
    np.testing.assert_allclose(sorted(lam.imag / w), ref, rtol=1e-12)
    assert np.abs(lam.real).max() < 1e-12
    visc = ViscousLiquid(fill.replace(viscosity=1e-6), n=96)
    lam = liquid_eigenvalues(visc, w)
    waves = [lam[np.argmin(np.abs(lam / w - 1j * r))] / w for r in ref]
    np.testing.assert_allclose([x.imag for x in waves], ref, rtol=3e-3)
    assert all(-1e-2 < x.real < 0.0 for x in waves)  # weakly damped by the Stokes layer


def test_non_rotating_limit_gives_the_annulus_added_mass():
    """Omega -> 0: the rotor whirls with the added mass 2T/U^2 of the annulus with a free inner
    surface (phi = 0 there), from a numerically solved Laplace problem and quadrature."""
    a, b = 1.0, 0.6  # mu is per unit of rho pi a^2 (1 - d^2) length
    sol = solve_bvp(
        lambda r, y: np.vstack([y[1], -y[1] / r + y[0] / r**2]),
        lambda ya, yb: np.array([ya[0], yb[1] - 1.0]),
        np.linspace(b, a, 50), np.zeros((2, 50)), tol=1e-10,
    )  # fmt: skip
    energy = quad(lambda r: (sol.sol(r)[1] ** 2 + (sol.sol(r)[0] / r) ** 2) * r, b, a,
                  epsabs=1e-13)[0] * math.pi  # fmt: skip
    fraction = energy / (math.pi * (a * a - b * b))  # added mass / liquid mass
    q, mu = rotor(), 0.5
    expected = math.sqrt(q.k_D / (q.m_D + fraction * mu))
    fill = lr.DimensionlessFill(filling_ratio=b, mass=mu, viscosity=0.0)
    lam = eigenvalues(Structure.of(q, mu), InviscidLiquid(fill), 1e-5)
    top = np.max(np.abs(lam.imag))
    assert abs(top - expected) < 1e-6 * expected


def test_exact_ring_reproduces_the_inviscid_continuum():
    """Eq. (C5): the ring with the rigid part m_0, k = 2 m_R W^2/(1 + d^2) and
    d_zeta = -4 m_R W/(1 + d^2) has the inviscid continuum's eigenvalues at W, on rigid supports
    and on the journal bearings."""
    fill = lr.DimensionlessFill(filling_ratio=0.7, mass=0.4, viscosity=0.0)
    for q in (rotor(d_a=0.05), lr.presets.paper().variant("empty").to_dimensionless()):
        for w in (1.5, 3.5, 6.0):
            ex = exact_ring(0.7, 0.4, w)
            ring = RingLiquid(ex["m_0"], ex["m_R"], ex["k_R"], 0.0, ex["d_zeta"])
            s = Structure.of(q, 0.4)
            a = np.sort_complex(eigenvalues(s, InviscidLiquid(fill), w))
            b = np.sort_complex(eigenvalues(s, ring, w))
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9)


def _inviscid_quartic(m_D, k, mu, d, W):
    """Roots lambda of the disk on a spring with the inviscid liquid, derived here from (C2) and
    (C4) of model/continuum.py: with z, u ~ exp(lambda t), (C4) gives
    u = -c kappa lambda^2 z / P(lambda), P = lambda^2 - 2 i W (1 + kappa) lambda
    - W^2 (1 + kappa), and m_D z'' + k z = -m_F (z'' + u'') becomes the quartic
    ((m_D + m_F) lambda^2 + k) P(lambda) - m_F c kappa lambda^4 = 0 (complex z = x + i y:
    Im lambda > 0 whirls forward)."""
    kap = (1 - d * d) / (1 + d * d)
    ck = d * d / (1 + d * d)
    poly = np.polymul([m_D + mu, 0.0, k], [1.0, -2j * W * (1 + kap), -W * W * (1 + kap)])
    poly[0] -= mu * ck
    return np.roots(poly)


def test_whirl_ratio_in_the_unstable_band_is_the_inviscid_closed_form_s():
    """Rigid supports, inviscid liquid: inside the band the growing mode is the rotor's forward
    whirl merged with the slow surface wave; its growth and whirl ratio are those of the root of
    the quartic with the largest real part, and the band's edges are where that root's real part
    leaves zero (Brent on the quartic). The fixed-cavity slow wave's ratio
    1 + kappa - sqrt(kappa (1 + kappa)) lies inside the range of the band's whirl ratios."""
    from scipy.optimize import brentq

    q, d, mu = rotor(), 0.6, 0.3
    res = lr.continuum_stability(q, lr.DimensionlessFill(d, mu, 0.0), 3.0, 8.0, n=21,
                                 unit="omega_bar", model="inviscid")  # fmt: skip
    ((lo, hi),) = res.bands
    lead = [max(_inviscid_quartic(q.m_D, q.k_D, mu, d, W), key=lambda x: x.real)
            for W in res.omega_bar]  # fmt: skip
    inside = (res.omega_bar > lo) & (res.omega_bar < hi)
    assert inside.sum() >= 8
    for W, g, r, x in zip(res.omega_bar[inside], res.growth[inside], res.whirl_ratio[inside],
                          np.array(lead)[inside], strict=True):  # fmt: skip
        assert g == pytest.approx(x.real, rel=1e-9) and g > 0
        assert r == pytest.approx(x.imag / W, rel=1e-9)
        assert 0 < r < 1  # forward, subsynchronous
    assert np.all(np.abs(res.growth[~inside]) < 1e-8)  # neutral outside

    def growth(W):
        return max(_inviscid_quartic(q.m_D, q.k_D, mu, d, W).real) - 1e-7

    mid = 0.5 * (lo + hi)
    assert brentq(growth, 3.0, mid, xtol=1e-12) == pytest.approx(lo, abs=1e-5)
    assert brentq(growth, mid, 8.0, xtol=1e-12) == pytest.approx(hi, abs=1e-5)
    kap = (1 - d * d) / (1 + d * d)
    slow = 1 + kap - math.sqrt(kap * (1 + kap))
    assert res.whirl_ratio[inside].min() < slow < res.whirl_ratio[inside].max()


# --------------------------------------------------------------------------- viscous model
_M = np.arange(40)
_P = 2.0 * _M + 1.0  # powers of r in the series
_EM = 1.0 / (factorial(_M) * factorial(_M + 1))  # I1(x) = (x/2) sum_m _EM[m] (x^2/4)^m
_FM = digamma(_M + 1.0) + digamma(_M + 2.0)  # A&S 9.6.11


def _rotational_parts(k, r, d, series=None):
    """Two solutions f of L1 f = k^2 f (the rotational part of psi): (f, f', L1 f, (L1 f)').

    |k| >= 1: I1(kr)/I1(k) and K1(kr)/K1(kd) (exponentially scaled). |k| < 1 (high viscosity):
    I1 and K1 approach the potential parts r and 1/r, so the series of
    g3 = 8 (2 I1(kr)/k - r)/k^2 -> r^3 and g4 = 2 (k K1(kr) - 1/r - ln(k/2) k I1(kr))/k^2
    = r e ln r - (r/2) sum F_m E_m (kr/2)^2m (A&S 9.6.11, e = 2 I1(kr)/(kr)), with
    L1 g3 = 8 r e and L1 g4 = 2/r + k^2 g4: no cancellation."""
    if not (abs(k) < 1.0 if series is None else series):
        x = k * r
        sI = np.exp(k.real * (r - 1.0)) / ive(1, k)
        sK = np.exp(-k * (r - d)) / kve(1, k * d)
        f = np.array([ive(1, x) * sI, kve(1, x) * sK])
        fp = k * np.array([(ive(0, x) - ive(1, x) / x) * sI, (-kve(0, x) - kve(1, x) / x) * sK])
        return f, fp, k * k * f, k * k * fp
    q = k * k / 4.0
    a, b = _EM * q**_M, 2.0 * _EM[1:] * q ** _M[:-1]
    rp, rp1, ln = r**_P, r ** (_P - 1.0), np.log(r)
    g3, g3p = (b * rp[1:]).sum(), (b * _P[1:] * rp1[1:]).sum()
    g4 = (a * rp).sum() * ln - (0.5 * _FM * a * rp).sum()
    g4p = (a * (_P * rp1 * ln + rp1)).sum() - (0.5 * _FM * a * _P * rp1).sum()
    return (np.array([g3, g4]), np.array([g3p, g4p]),
            np.array([8.0 * (a * rp).sum(), 2.0 / r + k * k * g4]),
            np.array([8.0 * (a * _P * rp1).sum(), -2.0 / r**2 + k * k * g4p]))  # fmt: skip


def _annulus_matrix(lam, W, nu, d, rotor=None, series=None):
    """The exact viscous annulus, derived here from the equations of model/continuum.py's
    docstring (not from the collocation): with e^{lam t} (inertial; sigma = lam - i W in the
    rotating frame), psi = A r + B/r + C f1 + D f2 solves sigma L1 psi = nu L1^2 psi exactly
    (k = sqrt(sigma/nu)). Rows: psi(1) = psi'(1) = 0; no shear at d; kinematic sigma H = u_r(d);
    normal stress W^2 d H + P(d) - d lam^2 Z - 2 nu u_r'(d) = 0 with
    P = -i r [sigma u_t + 2 W u_r - nu (L_v u_t - 2 i u_r/r^2)], u_t = -psi', u_r = -i psi/r,
    L_v u_t = -(L1 psi)' + 2 psi/r^3; and, with ``rotor`` = (m_D, k_D, d_a, m_F) on rigid
    supports, the disk (C2): (m_D + m_F) z'' + d_a z' + k_D z = m_F c H_I'', c = d^2/(1 - d^2).
    Unknowns (A, B, C, D, H[, Z])."""
    s = lam - 1j * W
    k = np.sqrt(s / nu)

    def fields(r):
        f, fp, lf, lfp = _rotational_parts(k, r, d, series)
        psi, dpsi = np.array([r, 1.0 / r, *f]), np.array([1.0, -1.0 / r**2, *fp])
        l1, dl1 = np.array([0.0, 0.0, *lf]), np.array([0.0, 0.0, *lfp])
        return psi, dpsi, l1 - dpsi / r + psi / r**2, dl1

    n = 5 if rotor is None else 6
    M = np.zeros((n, n), dtype=complex)
    M[0, :4], M[1, :4], _, _ = fields(1.0)
    p, dp, d2p, dl1 = fields(d)
    M[2, :4] = d2p - dp / d + p / d**2
    ur, ut, urp = -1j * p / d, -dp, -1j * (dp / d - p / d**2)
    P = -1j * d * (s * ut + 2.0 * W * ur - nu * (-dl1 + 2.0 * p / d**3 - 2j * ur / d**2))
    M[3, :4], M[3, 4] = -ur, s
    M[4, :4], M[4, 4] = P - 2.0 * nu * urp, W * W * d
    if rotor is not None:
        m_D, k_D, d_a, mu = rotor
        M[4, 5] = -d * lam**2
        M[5, 4] = -mu * d * d / (1.0 - d * d) * lam**2
        M[5, 5] = (m_D + mu) * lam**2 + d_a * lam + k_D
    return M


def _bessel_root(guess, W, nu, d, rotor=None, series=None):
    """The root of the exact determinant (rows equilibrated) nearest ``guess`` (secant)."""
    def det(lam):
        M = _annulus_matrix(lam, W, nu, d, rotor, series)
        return np.linalg.det(M / np.abs(M).max(axis=1, keepdims=True))

    return newton(det, complex(guess), tol=1e-14 * abs(guess), maxiter=100)


def test_viscous_collocation_against_the_exact_bessel_solution():
    """The surface waves of the viscous annulus (Hendricks & Morton 1979 solve the same
    problem with Bessel functions): collocation against the roots of the exact determinant."""
    d, nu, W = 0.5, 1e-3, 2.0
    fill = lr.DimensionlessFill(filling_ratio=d, mass=0.3, viscosity=nu)
    lam = liquid_eigenvalues(ViscousLiquid(fill, n=40), W)
    inv = liquid_eigenvalues(InviscidLiquid(fill.replace(viscosity=0.0)), W)
    for target in inv:  # the slow and the fast wave
        coll = lam[np.argmin(np.abs(lam - target))]
        exact = _bessel_root(coll, W, nu, d)
        assert abs(exact - coll) < 1e-6 * abs(coll)
        assert -0.2 < coll.real < 0.0


# the rotor of the band tests: rigid supports, disk damping, delta 0.6, m_F 0.3
BAND_ROTOR = dict(m_B=0.1, m_D=0.9, k_D=14.4, d_a=0.05, rho=0.0, sigma=1.0, bearing=RIGID)
BAND_DISK = (0.9, 14.4, 0.05, 0.3)  # (m_D, k_D, d_a, m_F) for _annulus_matrix


def test_exact_annulus_tends_to_the_inviscid_quartic_and_its_two_forms_agree():
    """The reference first: nu -> 0 its roots tend to the closed-form quartic's as sqrt(nu);
    the Bessel and the series forms of the rotational parts give the same roots."""
    d, (m_D, k_D, d_a, mu) = 0.6, BAND_DISK
    W = 5.0
    kap, ck = (1 - d * d) / (1 + d * d), d * d / (1 + d * d)
    poly = np.polymul([m_D + mu, d_a, k_D], [1.0, -2j * W * (1 + kap), -W * W * (1 + kap)])
    poly[0] -= mu * ck
    for x in np.roots(poly):
        errs = [abs(_bessel_root(x, W, nu, d, BAND_DISK) - x) / abs(x) for nu in (1e-6, 1e-8)]
        assert errs[1] < 0.13 * errs[0] and errs[1] < 1e-4
    for nu, W in ((0.3, 3.3), (1.0, 5.0)):  # |k| 0.4 and 1.2: both forms usable
        x = _bessel_root(3.25j, W, nu, d, BAND_DISK, series=False)
        y = _bessel_root(3.25j, W, nu, d, BAND_DISK, series=True)
        assert abs(x - y) < 1e-12 * abs(x)


def _exact_edge(a, b, g, nu):
    """Band edge of the exact annulus-rotor: Re lam(W) = g W, Brent in [a, b], the least stable
    root tracked from independent guesses (the quartic's roots, iW, the rigid filling's
    whirl) at a."""
    d, (m_D, k_D, d_a, mu) = 0.6, BAND_DISK
    kap, ck = (1 - d * d) / (1 + d * d), d * d / (1 + d * d)
    poly = np.polymul([m_D + mu, d_a, k_D], [1.0, -2j * a * (1 + kap), -a * a * (1 + kap)])
    poly[0] -= mu * ck
    w_rigid = math.sqrt(k_D / (m_D + mu / (1 - d * d)))
    roots = []
    for x in (*np.roots(poly), 1j * w_rigid, 1j * a):
        try:
            roots.append(_bessel_root(x, a, nu, d, BAND_DISK))
        except RuntimeError:
            pass
    last = [max(roots, key=lambda x: x.real)]

    def growth(W):
        last[0] = _bessel_root(last[0], W, nu, d, BAND_DISK)
        return last[0].real - g * W

    return brentq(growth, a, b, xtol=1e-12)


@pytest.mark.parametrize(
    ("nu", "min_growth", "brackets"),
    [
        (1e-2, 0.0, [(3.8, 4.0), (6.9, 7.0)]),
        (1e-2, 1e-3, [(3.8, 4.0), (6.8, 6.9)]),
        (10.0, 0.0, [(3.2, 3.3), (3.6, 3.65)]),
        (10.0, 1e-3, [(3.25, 3.3), (3.55, 3.65)]),
        (100.0, 0.0, [(3.2, 3.3), (3.47, 3.49)]),
        (100.0, 1e-3, [(3.38, 3.43), (3.45, 3.475)]),
        (1000.0, 0.0, [(3.2, 3.3), (3.455, 3.475)]),
    ],
)
def test_viscous_bands_against_the_exact_bessel_solution(nu, min_growth, brackets):
    """Band edges (omega_bar) of the viscous continuum on rigid supports against those of the
    exact annulus-rotor determinant, 1e-5 relative: strict bands (min_growth 0; at high
    viscosity the weak instability of the rotating damping above Kollmann's speed, growth
    ~1/nu, below the old floor 1e-9 max|Im lambda| ~ 4e-5 nu) and the floor 1e-3 per radian."""
    q = lr.Dimensionless(**BAND_ROTOR)
    span = (3.0, 8.0, 26) if nu < 1.0 else (3.0, 4.0, 41)  # the narrow bands need a finer scan
    res = lr.continuum_stability(q, lr.DimensionlessFill(0.6, 0.3, nu), *span,
                                 unit="omega_bar", min_growth=min_growth)  # fmt: skip
    assert res.status == "ok", res.message
    exact = [_exact_edge(a, b, min_growth, nu) for a, b in brackets]
    assert len(res.bands) == 1, res.bands
    np.testing.assert_allclose(res.bands[0], exact, rtol=1e-5)


@pytest.mark.parametrize("nu", [1e-2, 100.0])
def test_viscous_growth_does_not_degrade_as_the_collocation_is_refined(nu):
    """The least stable growth rate against the exact determinant's at N = 16, 32, 64: the
    round-off of the collocated nu L1^2 (order nu N^4) must not reach the slow mode's growth
    (before: 7e-5 at N = 64 for nu 1e-2, 0.18 for nu 100)."""
    s = Structure.of(lr.Dimensionless(**BAND_ROTOR), 0.3)
    W = 5.0 if nu < 1.0 else 3.3
    exact = None
    for n in (16, 32, 64):
        lam = eigenvalues(s, ViscousLiquid(lr.DimensionlessFill(0.6, 0.3, nu), n=n), W)[0]
        exact = exact or _bessel_root(lam, W, nu, 0.6, BAND_DISK)
        assert abs(lam.real - exact.real) < 1e-5 * abs(exact.real), n


def test_viscous_tends_to_inviscid_growth_and_strong_band():
    """nu -> 0: growth rates converge to the potential-flow ones, and so do the edges of the
    strongly unstable band (growth above 1e-3 per radian); a weak instability of order nu
    reaches down to Kollmann's critical speed (the limit is not uniform there)."""
    q, d, mu = rotor(), 0.6, 0.3
    kw = dict(unit="omega_bar", n=24, min_growth=1e-3)
    inv = lr.continuum_stability(q, lr.DimensionlessFill(d, mu, 0.0), 3.0, 8.0, **kw)
    (lo0, hi0), = inv.bands
    errors = []
    for nu in (1e-4, 1e-6):
        vis = lr.continuum_stability(q, lr.DimensionlessFill(d, mu, nu), 3.0, 8.0, **kw)
        assert vis.status == "ok", vis.message
        (lo, hi), = vis.bands
        errors.append((np.max(np.abs(vis.growth - inv.growth)), abs(lo - lo0), abs(hi - hi0)))
    assert all(e1 < e0 for e0, e1 in zip(errors[0], errors[1], strict=True))
    growth_err, lo_err, hi_err = errors[1]
    assert growth_err < 5e-3 * inv.growth.max()
    assert lo_err < 2e-3 * lo0 and hi_err < 2e-3 * hi0
    strict = lr.continuum_stability(q, lr.DimensionlessFill(d, mu, 1e-4), 3.0, 8.0,
                                    unit="omega_bar", n=24)  # fmt: skip
    w_K = math.sqrt(q.k_D / (q.m_D + mu / (1 - d * d)))
    assert abs(strict.bands[0][0] - w_K) < 1e-3 * w_K


def test_viscous_tends_to_rigid_rotation_of_the_whole_filling():
    """nu -> infinity: the liquid turns with the cavity like a rigid body: the eigenvalues tend
    to the equivalent-mass rotor's (the package's compiled linear analysis), on rigid supports
    and on the journal bearings."""
    p = lr.presets.paper()
    fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
                         mass=0.7515).to_dimensionless(p)  # fmt: skip
    w = 3.0
    for bearing in (RIGID, p.bearing):
        eqm = lr.linear_eigenvalues(p.variant("equivalent_mass").replace(bearing=bearing), w)
        eqm = eqm[(np.abs(eqm.imag) > 0.5) & (eqm.real > -5.0)]  # the whirl modes
        s = Structure.of(p.replace(bearing=bearing), fill.mass)
        errs = []
        for nu in (10.0, 1000.0):
            lam = eigenvalues(s, ViscousLiquid(fill.replace(viscosity=nu), n=20), w)
            errs.append(max(np.min(np.abs(lam - e)) for e in eqm))
        assert errs[1] < 0.3 * errs[0] and errs[1] < 1e-3


def test_ring_assembly_matches_the_compiled_linear_analysis_with_the_speed_spring():
    """The ring (with the speed-squared spring k_R2 of the variant) in the liquid assembly has
    the eigenvalues of lr.linear_eigenvalues of the same rotor (its structure's Jacobian)."""
    p = lr.presets.paper()
    pv = p.replace(k_R=0.3 * p.k_R, k_R2=0.7 * p.k_R / p.rad_s(4.0) ** 2)
    q = pv.to_dimensionless()
    s = 1.0 / (1.0 - q.m_R)  # empty rotor's units
    ring = RingLiquid(0.0, q.m_R * s, q.k_R * s, q.d_xi * s, q.d_zeta * s, q.k_R2 * s)
    for w in (2.0, 5.0):
        a = np.sort_complex(eigenvalues(Structure.of(pv, q.m_R * s), ring, w))
        b = np.sort_complex(lr.linear_eigenvalues(pv, w))
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9)


# --------------------------------------------------------------------------- the fitted ring
@pytest.fixture(scope="module")
def water_fit():
    p = lr.presets.paper()
    fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3,
                         mass=0.7515)  # fmt: skip
    return lr.fit_ring(p, fill, 250.0, 1600.0, stiffness_factors=(1.0,), n=30,
                       max_evaluations=250)  # fmt: skip


def test_fitted_ring_reproduces_the_band_edges_within_its_residual(water_fit):
    """The fitted ring's filled rotor, analysed by the package's own linear scan
    (lr.balanced_stability, compiled Jacobian), has the continuum's band edges (computed again
    by continuum_stability) within the residual the fit reports."""
    fit = water_fit
    assert fit.status == "ok" and fit.residual < 0.05, fit.message
    p = fit.rotor.replace(bearing=RIGID)
    cont = lr.continuum_stability(p, fit.fill, 250.0, 1600.0, n=30, min_growth=1e-3)
    filled = fit.filled.replace(bearing=RIGID)
    assert filled.k_R2 > 0.0 and math.isclose(filled.m_D + filled.m_R, p.m_D + fit.fill.mass)
    _assert_ring_edges_match(filled, cont, fit.residual, 250.0, 1600.0)


def _assert_ring_edges_match(filled, cont, residual, f_min, f_max):
    """Each band edge of the continuum inside (f_min, f_max) has a sign change of the ring
    rotor's growth (minus the fit's floor 1e-3 omega_bar) within residual * f_max."""
    from scipy.optimize import brentq

    ring_edges = []
    for lo, hi in cont.bands:
        for e in (lo, hi):
            if f_min < e < f_max:
                w = filled.omega_bar(e)
                g = lambda x: lr.linear_eigenvalues(filled, x)[0].real - 1e-3 * x  # noqa: E731
                ring_edges.append((e, filled.hz(brentq(g, w * 0.9, w * 1.1, xtol=1e-10))))
    assert ring_edges
    for e_cont, e_ring in ring_edges:
        assert abs(e_ring - e_cont) <= residual * f_max + 1e-6


def test_one_ring_fitted_over_a_range_of_rotors_matches_each_of_them():
    """Section 2.3's fit over a range of rotor parameters (shaft stiffness x 0.7 and x 1.4): the
    one ring found reproduces the continuum's band edges of each fitting rotor, computed
    independently for each (continuum_stability, then the ring rotor's eigenvalues)."""
    p = lr.presets.paper()
    fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
                         mass=0.7515)  # fmt: skip
    fit = lr.fit_ring(p, fill, 250.0, 1600.0, stiffness_factors=(0.7, 1.4), n=20,
                      max_evaluations=280)  # fmt: skip
    assert fit.status == "ok" and fit.residual < 0.01, fit.message
    assert [row["factor"] for row in fit.points] == [0.7, 1.4]
    for factor in (0.7, 1.4):
        rigid = fit.rotor.replace(bearing=RIGID, k_D=fit.rotor.k_D * factor)
        cont = lr.continuum_stability(rigid, fill, 250.0, 1600.0, n=20, min_growth=1e-3)
        filled = fit.filled.replace(bearing=RIGID, k_D=fit.filled.k_D * factor)
        _assert_ring_edges_match(filled, cont, fit.residual, 250.0, 1600.0)


def test_fit_report_figure_and_rotor_file(water_fit, tmp_path):
    text = water_fit.report()
    assert "k_R2" in text and "continuum bands" in text
    fig = water_fit.plot(n_factors=1, n=12)
    assert fig.axes
    path = lr.save_rotor(water_fit.filled, tmp_path / "ring.toml")
    assert lr.load_rotor(path) == water_fit.filled


def test_result_dataset_and_plot():
    q = rotor()
    res = lr.continuum_stability(q, lr.DimensionlessFill(0.6, 0.3, 0.0), 3.0, 8.0, n=12,
                                 unit="omega_bar")  # fmt: skip
    ds = res.to_dataset()
    assert ds["eigenvalue_real"].shape == (12, res.eigenvalues.shape[1])
    assert ds.attrs["status"] == "ok" and ds.sizes["band"] == len(res.bands) == 1
    assert res.plot().axes
    with pytest.raises(lr.ParameterError, match="unit"):
        lr.continuum_stability(q, lr.DimensionlessFill(0.6, 0.3, 0.0), 3.0, 8.0, unit="Hz")


def test_run_up_of_the_rotor_with_the_fitted_ring(water_fit):
    """The speed-dependent spring runs through the compiled run-up (K2 in the kernels): a short
    run-up completes, and at constant speed the ring's static lag under gravity agrees with the
    linear rows of eq. (15a) with k = k_R + k_R2 omega^2 (lr.equilibrium)."""
    rotor = water_fit.filled
    ds = lr.runup(rotor, t_end=0.01, f0=600.0, rate=0.0)
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    w = rotor.omega_bar(600.0)
    q = rotor.to_dimensionless()
    eq = lr.equilibrium(q, w)
    k = q.k_R + q.k_R2 * w * w  # ring spring at this speed, Table 1 units
    # ring row: (k - i w d) r = m_R g in complex form, r = ring offset from the disk
    d = complex(q.d_xi, q.d_zeta)
    r = q.m_R / (k - 1j * w * d)
    np.testing.assert_allclose(eq.x[4] - eq.x[2] + 1j * (eq.x[5] - eq.x[3]), r, rtol=1e-9)
