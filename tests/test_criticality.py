"""Criticality: normal-form coefficients against closed forms and direct simulation."""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.analyses.hopf import hopf_point
from liquidrotor.analyses.periodic import rotor_problem
from liquidrotor.continuation import ShootingError, continue_problem
from liquidrotor.continuation.normal_forms import Derivatives, hopf_coefficient
from liquidrotor.continuation.shooting import simulate_periods
from model_problems import adler, flip, fold, torus

# --------------------------------------------------------------------------- closed forms


def _planar(c):
    """x' = -w y + f(x, y), y' = w x + g(x, y) with quadratic and cubic terms (coefficients c)."""
    w, a1, a2, a3, b1, b2, c1, c2, c3, d1, d2 = c

    def f(x, y):
        return a1 * x * x + a2 * x * y + a3 * y * y + b1 * x**3 + b2 * x * y * y

    def g(x, y):
        return c1 * x * x + c2 * x * y + c3 * y * y + d1 * x * x * y + d2 * y**3

    def jac(x, y):
        fx = 2 * a1 * x + a2 * y + 3 * b1 * x * x + b2 * y * y
        fy = a2 * x + 2 * a3 * y + 2 * b2 * x * y
        gx = 2 * c1 * x + c2 * y + 2 * d1 * x * y
        gy = c2 * x + 2 * c3 * y + d1 * x * x + 3 * d2 * y * y
        return np.array([[fx, -w + fy], [w + gx, gy]])

    # Guckenheimer & Holmes (1983), eq. (3.4.11): r' = a r^3 of the planar normal form
    fxx, fxy, fyy, fxxx, fxyy = 2 * a1, a2, 2 * a3, 6 * b1, 2 * b2
    gxx, gxy, gyy, gxxy, gyyy = 2 * c1, c2, 2 * c3, 2 * d1, 6 * d2
    a = (fxxx + fxyy + gxxy + gyyy) / 16 + (
        fxy * (fxx + fyy) - gxy * (gxx + gyy) - fxx * gxx + fyy * gyy
    ) / (16 * w)
    return f, g, jac, a


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_first_lyapunov_coefficient_against_the_planar_closed_form(seed):
    """A planar Hopf point with quadratic and cubic terms, a stable third direction, and all of
    it rotated by a random orthogonal matrix: l1 = 2 a / w with Guckenheimer and Holmes' a (the
    factor 2 is the normalisation |q| = 1: (x, y) = sqrt(2) (Re w, Im w))."""
    rng = np.random.default_rng(seed)
    c = np.r_[1.3, rng.normal(size=10)]
    _, _, jac2, a = _planar(c)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))

    def jac(x):
        xi = Q.T @ x
        J = np.zeros((3, 3))
        J[:2, :2] = jac2(xi[0], xi[1])
        J[2, 2] = -0.7
        return Q @ J @ Q.T

    A = jac(np.zeros(3))
    lam, vr = np.linalg.eig(A)
    k = int(np.argmax(lam.imag))
    q = vr[:, k] / np.linalg.norm(vr[:, k])
    lamT, vl = np.linalg.eig(A.conj().T)
    p = vl[:, int(np.argmin(np.abs(lamT - np.conj(lam[k]))))]
    p = p / np.conj(np.vdot(p, q))
    l1 = hopf_coefficient(Derivatives(jac, np.zeros(3), A), lam[k].imag, q, p)
    assert l1 == pytest.approx(2 * a / c[0], rel=1e-6, abs=1e-8)


@pytest.mark.parametrize("sgn", [-1.0, 1.0])
def test_neimark_sacker_coefficient_of_the_model_problem(sgn):
    """r' = mu r + s r^3: d = 4 pi s (|q| = 1); s < 0 supercritical."""
    br = continue_problem(torus(0.3, sgn), -0.3, 0.3, start=np.array([0.25, 0.0, 0.0, 0.0]))
    (ns,) = [b for b in br.bifurcations if b.kind == "NS"]
    assert ns.coefficient_name == "d"
    assert ns.coefficient == pytest.approx(4 * math.pi * sgn, rel=1e-5)
    assert ns.coefficient_error < 1e-4
    assert ns.criticality == ("supercritical" if sgn < 0 else "subcritical")


@pytest.mark.parametrize("sgn", [-1.0, 1.0])
def test_flip_coefficient_of_the_model_problem(sgn):
    """xi_1' = mu xi_1 + s xi_1^3 in the rotating frame: c = -2 pi s; s < 0 supercritical."""
    br = continue_problem(flip(sgn), -0.3, 0.3, start=np.array([0.0, 0.0, 0.5]))
    (pd,) = [b for b in br.bifurcations if b.kind == "PD"]
    assert pd.coefficient == pytest.approx(-2 * math.pi * sgn, rel=1e-5)
    assert pd.criticality == ("supercritical" if sgn < 0 else "subcritical")
    assert pd.matcont == "PD"


def test_fold_coefficient_of_the_model_problem():
    """x' = lam - x^2: the period map at lam = 0 is x -> x - 2 pi x^2 + ..., a = -2 pi."""
    br = continue_problem(fold(), -0.5, 1.0, start=np.array([1.0, 0.5]), direction=-1)
    (lp,) = [b for b in br.bifurcations if b.kind == "LP"]
    # q is +-e_x, so a is fixed up to the orientation of q
    assert abs(lp.coefficient) == pytest.approx(2 * math.pi, rel=1e-5)
    assert lp.criticality == "nondegenerate" and lp.matcont == "LPC"


# --------------------------------------------------------------------------- the rotor


def _rigid(sigma):
    """A rigid rotor in short bearings (stiff shaft, journal and disk move together)."""
    return lr.Dimensionless(m_B=0.2, m_D=0.8, k_D=200.0, d_a=0.0, rho=0.0, sigma=sigma)


def _critical_amplitude(rotor, h, w, y0, periods):
    """|y| = |p^H (z - z_eq)| after ``periods`` revolutions at omega_bar w, started at y0."""
    prob = rotor_problem(rotor)
    z_eq = lr.equilibrium(rotor, w).state
    z = z_eq + 2.0 * y0 * h.q.real
    ns = prob.choose_steps(w, z)
    zs = simulate_periods(prob, w, z, periods, ns, record=True)
    ys = np.abs((zs - z_eq) @ np.conj(h.p))
    return ys


def test_supercritical_hopf_of_a_rigid_rotor_grows_a_cycle_of_the_predicted_size():
    """sigma = 1 (eps ~ 0.21): l1 < 0. Just past the onset the whirl settles on a cycle of
    |y| = sqrt(-alpha / (w l1)), growing like the square root of the distance; just before, a
    perturbation dies out (direct simulation)."""
    rotor = _rigid(1.0)
    st = lr.balanced_stability(rotor, 2.0, 3.5, n=8)
    h = hopf_point(rotor, st.omega)
    assert st.criticality == "supercritical" and h.lyapunov < 0
    assert st.lyapunov_coefficient == pytest.approx(h.lyapunov)
    sizes = []
    # the O(|y|^2) terms grow with the distance; settling takes ~ 1 / alpha
    for frac, tol, periods in ((5e-4, 0.01, 2500), (2e-3, 0.03, 1000)):
        w = st.omega * (1 + frac)
        ys = _critical_amplitude(rotor, h, w, 0.9 * h.amplitude(w), periods)
        settled, before = ys[-100:], ys[-200:-100]
        # a cycle, not a transient (|y| varies by a few % along the cycle: higher harmonics)
        assert abs(settled.mean() - before.mean()) < 0.005 * settled.mean()
        sizes.append(settled.mean())
        assert settled.mean() == pytest.approx(h.amplitude(w), rel=tol)
    assert sizes[1] / sizes[0] == pytest.approx(2.0, rel=0.03)  # square root of the distance
    w = st.omega * (1 - 2e-3)
    ys = _critical_amplitude(rotor, h, w, 0.05, 600)
    assert ys[-1] < 0.5 * ys[0]


def test_subcritical_hopf_of_a_rigid_rotor_has_an_unstable_cycle_before_the_onset():
    """sigma = 10 (eps ~ 0.02): l1 > 0. Just before the onset the unstable cycle of the predicted
    size separates decaying from growing motion; just past it a small whirl does not settle but
    leaves (direct simulation)."""
    rotor = _rigid(10.0)
    st = lr.balanced_stability(rotor, 2.0, 3.5, n=8)
    h = hopf_point(rotor, st.omega)
    assert st.criticality == "subcritical"
    w = st.omega * (1 - 5e-3)
    y_star = h.amplitude(w)
    inside = _critical_amplitude(rotor, h, w, 0.7 * y_star, 500)
    outside = _critical_amplitude(rotor, h, w, 1.3 * y_star, 500)
    assert inside[-1] < 0.9 * inside[0]
    assert outside[-1] > 1.2 * outside[0]
    # past the onset no small cycle exists: a whirl of that size keeps growing beyond it
    w = st.omega * (1 + 5e-3)
    y, grown = 0.5 * y_star, False
    for _ in range(15):
        try:
            ys = _critical_amplitude(rotor, h, w, y, 200)
        except ShootingError:  # the whirl reached the bearing wall
            grown = True
            break
        assert ys[-1] > ys[0]
        y = ys[-1]
        if y > 3 * y_star:
            grown = True
            break
    assert grown


def _rigid_forced(sigma, rho=1e-3):
    return lr.Dimensionless(m_B=0.2, m_D=0.8, k_D=200.0, d_a=0.0, rho=rho, sigma=sigma)


def _modulus_slope(branch, bif):
    """d|mu_c|/d omega_bar of the critical pair at an NS point, from the branch points."""
    from liquidrotor.continuation.kinds import critical_pair

    pts = branch.points[max(bif.index - 1, 0) : bif.index + 3]
    lam = [p.param for p in pts]
    return float(np.polyfit(lam, [abs(critical_pair(p.multipliers)) for p in pts], 1)[0])


def test_ns_coefficient_near_a_hopf_point_is_2_pi_w_l1():
    """Small imbalance: the forced orbit's NS point tends to the balanced rotor's Hopf point and
    the period map (2 pi in tau) of r' = alpha r + w l1 r^3 has d = 2 pi w l1. Two independent
    computations: l1 from differences of the vector field's Jacobian at the equilibrium, d from
    differences of the monodromy of the forced orbit."""
    for sigma in (1.0, 10.0):  # one supercritical, one subcritical rigid rotor
        st = lr.balanced_stability(_rigid(sigma), 2.0, 3.5, n=8)
        br = lr.continue_periodic(_rigid_forced(sigma, 1e-4), st.omega - 0.05, st.omega + 0.05)
        (ns,) = [b for b in br.bifurcations if b.kind == "NS"]
        h = st.hopf
        assert ns.omega == pytest.approx(st.omega, abs=1e-4)
        assert ns.coefficient == pytest.approx(2 * math.pi * h.frequency * h.lyapunov, rel=2e-2)
        assert ns.criticality == st.criticality


def test_supercritical_ns_grows_an_invariant_curve_of_the_predicted_size():
    """Past a supercritical NS point a run started next to the (now unstable) orbit settles on a
    torus whose section has |w| = sqrt(beta / -d), beta = |mu_c| - 1, i.e. growing like the square
    root of the distance, with the rotation number of the critical pair; before the point it
    returns to the orbit (direct simulation)."""
    from liquidrotor.analyses.torus import torus_section

    rotor = _rigid_forced(1.0)
    br = lr.continue_periodic(rotor, 2.6, 2.7)
    (ns,) = [b for b in br.bifurcations if b.kind == "NS"]
    assert ns.criticality == "supercritical"
    slope = _modulus_slope(br, ns)
    radii = []
    for frac, tol in ((1e-3, 0.02), (4e-3, 0.06)):
        w = ns.omega * (1 + frac)
        predicted = math.sqrt(slope * (w - ns.omega) / -ns.coefficient)
        sec = torus_section(rotor, w, periods=300, settle=1500, amplitude=0.9 * predicted)
        assert sec.kind == "quasi-periodic" or sec.locked
        assert sec.radius == pytest.approx(predicted, rel=tol)
        assert sec.rotation_number == pytest.approx(ns.frequency_ratio, abs=5e-3)
        radii.append(sec.radius)
    assert radii[1] / radii[0] == pytest.approx(2.0, rel=0.06)
    before = torus_section(rotor, ns.omega * (1 - 2e-3), periods=100, settle=1500, amplitude=3e-4)
    assert before.kind == "periodic"
    ds = sec.to_dataset()
    assert ds.attrs["kind"] == sec.kind and ds.sizes["k"] == 300
    assert sec.plot().axes


def test_subcritical_ns_point_is_left_past_it_and_has_an_unstable_curve_before():
    """The rotor of the small-imbalance tests: subcritical NS. Before the point the unstable
    invariant curve of |w| = sqrt(beta / -d) (beta < 0) separates motions that return to the
    orbit from motions that leave; past it the motion leaves (direct simulation)."""
    from liquidrotor.analyses.torus import torus_section
    from rotors import whirl_rotor

    rotor = whirl_rotor().variant("empty").to_dimensionless().replace(rho=1e-3)
    br = lr.continue_periodic(rotor, 2.6, 2.7)
    (ns,) = [b for b in br.bifurcations if b.kind == "NS"]
    assert ns.criticality == "subcritical" and ns.coefficient > 0
    slope = _modulus_slope(br, ns)
    w = ns.omega * (1 - 2e-3)
    w_star = math.sqrt(slope * (w - ns.omega) / -ns.coefficient)
    inside = torus_section(rotor, w, periods=100, settle=2500, amplitude=0.7 * w_star)
    assert inside.radius < 0.7 * w_star  # back towards the orbit
    outside = torus_section(rotor, w, periods=100, settle=2500, amplitude=1.3 * w_star)
    assert outside.radius > 1.3 * w_star  # away, onto the large whirl
    # past the point there is no small curve: a start of the size a supercritical point would
    # have there (sqrt(beta / d), same |d|) does not stay but leaves for a larger attractor
    w = ns.omega * (1 + 5e-4)
    w_mirror = math.sqrt(slope * (w - ns.omega) / ns.coefficient)
    past = torus_section(rotor, w, periods=50, settle=1500, amplitude=w_mirror)
    assert past.kind == "escaped" or past.radius > 2 * w_mirror


def test_supercritical_period_doubling_of_the_rotor_settles_on_the_predicted_orbit():
    """Equivalent-mass rotor, first PD point (supercritical): just past it a run started next to
    the period-1 orbit settles on a period-2 orbit with |w| = sqrt(beta / c) (beta = -(mu + 1)),
    growing like the square root of the distance (direct simulation of the period map)."""
    from liquidrotor.analyses.periodic import find_periodic_orbit
    from liquidrotor.continuation.normal_forms import eigen_triplet

    rotor = lr.presets.paper().variant("equivalent_mass")
    br = lr.continue_periodic(rotor, 3.8, 4.0)
    pd = br.bifurcations[0]
    assert pd.kind == "PD" and pd.criticality == "supercritical"
    prob = rotor_problem(rotor)
    sizes = []
    for frac in (2e-4, 8e-4):
        w = pd.omega * (1 + frac)
        orb = find_periodic_orbit(rotor, w, pd.state)
        mu, q, p = eigen_triplet(orb.monodromy, -1.0)
        beta = -(mu.real + 1.0)
        predicted = math.sqrt(beta / pd.coefficient)
        z = orb.z0[0] + 0.9 * predicted * q
        # approach to the period-2 orbit ~ exp(-2 beta k): 2.5 / beta periods
        zs = simulate_periods(prob, w, z, int(2.5 / beta), orb.nsteps, record=True)[-200:]
        amp = np.abs((zs - orb.z0[0]) @ p)  # +-w alternating (shifted by O(w^2) terms)
        assert abs(amp[-100:].mean() - amp[:100].mean()) < 0.005 * amp.mean()  # settled
        assert np.sign((zs[1] - orb.z0[0]) @ p) != np.sign((zs[0] - orb.z0[0]) @ p)
        assert amp.mean() == pytest.approx(predicted, rel=0.03)
        sizes.append(amp.mean())
    assert sizes[1] / sizes[0] == pytest.approx(2.0, rel=0.05)


def _model_section(problem, w, **kw):
    """The section of a model problem: the generic part of torus_section, its own orbit."""
    from liquidrotor.analyses.torus import section_of_orbit
    from liquidrotor.continuation.shooting import solve_periodic

    return section_of_orbit(problem, solve_periodic(problem, w), w, **kw)


def test_torus_section_tells_phase_locked_from_quasi_periodic_on_adlers_equation():
    """A forced Hopf oscillator whose invariant circle carries Adler's equation
    phi' = D - A sin(phi), phi = 5 theta - tau, D = 5 w - 1, A = 5 eps mu^(5/2) (closed form,
    model_problems.adler_rhs): locked (|D| < A) the section is a period-5 orbit, rotation number
    exactly 1/5; drifting (|D| > A) its rotation number is (1 + sqrt(D^2 - A^2)) / 5; unforced
    (eps = 0) it is w itself. Radius sqrt(mu) on the circle, |w| = r / sqrt(2) (|q| = 1)."""
    mu, A = 0.04, 0.05
    eps = A / (5 * mu**2.5)
    locked = _model_section(adler(mu, eps), 0.2 + 0.02 / 5, periods=200, settle=400)
    assert locked.kind == "phase-locked 1/5" and locked.locked
    assert locked.rotation_number == pytest.approx(0.2, abs=1e-9)
    np.testing.assert_allclose(np.abs(locked.points[5:] - locked.points[:-5]), 0.0, atol=1e-9)
    np.testing.assert_allclose(np.hypot(*locked.points.T), math.sqrt(mu), rtol=1e-6)
    assert locked.radius == pytest.approx(math.sqrt(mu / 2), rel=1e-6)
    D = 0.1  # outside the locking range: phi drifts
    drift = _model_section(adler(mu, eps), (1 + D) / 5, periods=2000, settle=400)
    assert drift.kind == "quasi-periodic" and not drift.locked
    assert drift.rotation_number == pytest.approx((1 + math.sqrt(D * D - A * A)) / 5, abs=2e-5)
    w = (math.sqrt(5) - 1) / 4  # golden: no period up to 40 repeats the section
    free = _model_section(adler(mu, 0.0), w, periods=500, settle=400)
    assert free.kind == "quasi-periodic"
    assert free.rotation_number == pytest.approx(w, abs=1e-8)
