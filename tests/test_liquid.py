"""The liquid from its physical data (issue 12): filling, continuous model, fitted ring.

Every physics check is against an independent reference: closed forms of the literature
(Kollmann's critical speed, the potential-flow wave frequencies), an added mass from the kinetic
energy of a numerically solved Laplace problem, the exact Bessel-function solution of the
linearised Navier-Stokes problem, and the package's own linear analysis of the equivalent-mass
and ring rotors (a different code path: the compiled Jacobian of ConstantSpeedSystem).
"""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.integrate import quad, solve_bvp
from scipy.optimize import newton
from scipy.special import iv, kv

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
def _bessel_conditions(sigma, nu, W, d):
    """5 x 5 matrix of the exact solution psi = A r + B/r + C I1(kr) + D K1(kr), surface H,
    fixed cavity, rotating frame, growth sigma (independent of the collocation code)."""
    k = np.sqrt(sigma / nu)

    def parts(r, c):
        A, B, C, D, _ = c
        x = k * r
        i1, k1 = iv(1, x), kv(1, x)
        i1p, k1p = iv(0, x) - i1 / x, -kv(0, x) - k1 / x
        psi = A * r + B / r + C * i1 + D * k1
        dpsi = A - B / r**2 + k * (C * i1p + D * k1p)
        l1 = k * k * (C * i1 + D * k1)
        dl1 = k**3 * (C * i1p + D * k1p)
        d2psi = l1 - dpsi / r + psi / r**2
        return psi, dpsi, d2psi, dl1

    def conds(c):
        H = c[4]
        p1, dp1, _, _ = parts(1.0, c)
        p, dp, d2p, dl1 = parts(d, c)
        ut, ur = -dp, -1j * p / d
        urp = -1j * (dp / d - p / d**2)
        lv_ut = -dl1 + 2 * p / d**3
        P = -1j * d * (sigma * ut + 2 * W * ur - nu * (lv_ut - 2j * ur / d**2))
        return [p1, dp1, d2p - dp / d + p / d**2, sigma * H - ur, W * W * d * H + P - 2 * nu * urp]

    return np.array([conds(e) for e in np.eye(5)]).T


def test_viscous_collocation_against_the_exact_bessel_solution():
    """The surface waves of the viscous annulus (Hendricks & Morton 1979 solve the same
    problem with Bessel functions): collocation against the roots of the exact determinant."""
    d, nu, W = 0.5, 1e-3, 2.0
    fill = lr.DimensionlessFill(filling_ratio=d, mass=0.3, viscosity=nu)
    lam = liquid_eigenvalues(ViscousLiquid(fill, n=40), W)
    inv = liquid_eigenvalues(InviscidLiquid(fill.replace(viscosity=0.0)), W)
    for target in inv:  # the slow and the fast wave
        coll = lam[np.argmin(np.abs(lam - target))]
        det = lambda s: np.linalg.det(_bessel_conditions(s, nu, W, d))  # noqa: E731
        sigma = newton(det, coll - 1j * W, tol=1e-13, maxiter=100)
        assert abs(sigma + 1j * W - coll) < 1e-6 * abs(coll)
        assert -0.2 < coll.real < 0.0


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
    the eigenvalues of lr.linear_eigenvalues of the same rotor (compiled Jacobian, K2 folded)."""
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
                      max_evaluations=400)  # fmt: skip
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
