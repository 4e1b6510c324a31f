"""Matrices of eqs. (12)-(18) and the compiled right-hand sides."""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor import presets
from liquidrotor.model.kernels import rhs_dimensional
from liquidrotor.model.ring import ring_force


def speed_spring_rotor():
    """The default rotor with half its ring spring replaced by the speed-squared variant."""
    p = presets.paper()
    w_ref = p.rad_s(4.0)
    return p.replace(k_R=0.5 * p.k_R, k_R2=0.5 * p.k_R / w_ref**2)


@pytest.fixture(params=["empty", "filled", "equivalent_mass", "speed_spring"])
def variant(request):
    if request.param == "speed_spring":
        return speed_spring_rotor()
    return presets.paper().variant(request.param)


def test_matrix_structure(variant):
    for mats in (lr.matrices(variant), lr.matrices(variant.to_dimensionless())):
        n = 6 if variant.is_filled else 4
        assert mats.M.shape == mats.D.shape == mats.G.shape == mats.K0.shape == (n, n)
        np.testing.assert_array_equal(mats.D, mats.D.T)
        np.testing.assert_array_equal(mats.G, -mats.G.T)
        w = 123.0
        np.testing.assert_allclose(mats.K(w), mats.K(w).T)
        np.testing.assert_allclose(mats.Z(w), -mats.Z(w).T)
        np.testing.assert_allclose(mats.K(w) + mats.Z(w), mats.K0 + w * mats.K1 + w * w * mats.K2)
        assert not mats.D[:2].any() and not mats.G[:2].any()  # ERRATA 6


def test_entries_of_eqs_13_14():
    p = presets.paper()
    mats = lr.matrices(p)
    dx, dz, w = p.d_xi, p.d_zeta, 700.0
    # G row 3 (x_D): [0 0 0 -d_zeta 0 d_zeta]; Z row 3: [0 0 0 d_xi w 0 -d_xi w]
    np.testing.assert_allclose(mats.G[2], [0, 0, 0, -dz, 0, dz])
    np.testing.assert_allclose(mats.Z(w)[2], [0, 0, 0, dx * w, 0, -dx * w])
    kt = p.k_R + dz * w
    np.testing.assert_allclose(mats.K(w)[4], [0, 0, -kt, 0, kt, 0])
    np.testing.assert_allclose(mats.D[2], [0, 0, p.d_a + dx, 0, -dx, 0])


def _accelerations(system_args, z, t=0.0, phi=0.0, om=0.0, al=0.0):
    n = (z.size - 2) // 2 if z.size % 4 == 2 else z.size // 2
    dz = np.empty(z.size)
    jac = np.empty((z.size, z.size))
    st = rhs_dimensional(t, z, phi, om, al, *system_args, dz, jac, False)
    assert st == 0
    return dz[n : 2 * n]


def test_action_equals_reaction(variant):
    """With bearing, gravity and imbalance off the internal forces sum to zero.

    The external damper d_a acts against the ground, so it is switched off too.
    """
    sys = lr.DimensionalSystem(variant.replace(d_a=0.0))
    minv, Cm, K0, K1, K2, _fb, C, grav, _imb, spin, bc, bd = sys.args()
    args = (minv, Cm, K0, K1, K2, 0.0, C, 0.0 * grav, 0.0, spin, bc, bd)
    rng = np.random.default_rng(2)
    for _ in range(5):
        z = np.concatenate([rng.normal(0, 3e-6, sys.n_dof), rng.normal(0, 1e-2, sys.n_dof)])
        if variant.is_filled:
            z = np.concatenate([z, [0.3, 500.0]])
        acc = _accelerations(args, z, om=rng.uniform(100, 5000))
        force = acc / minv
        assert abs(force[0::2].sum()) < 1e-9 * np.abs(force).max()
        assert abs(force[1::2].sum()) < 1e-9 * np.abs(force).max()


@pytest.mark.parametrize("p", [presets.paper(), speed_spring_rotor()], ids=["paper", "k_R2"])
def test_ring_rows_reproduce_eq_10(p):
    sys = lr.DimensionalSystem(p)
    rng = np.random.default_rng(4)
    q = rng.normal(0, 2e-6, 6)
    qd = rng.normal(0, 1e-2, 6)
    om = 900.0
    minv, Cm, K0, K1, K2, _fb, C, grav, _imb, spin, bc, bd = sys.args()
    acc = _accelerations(
        (minv, Cm, K0, K1, K2, 0.0, C, 0 * grav, 0.0, spin, bc, bd), np.r_[q, qd, 0, 0], om=om
    )
    k = p.k_R + p.k_R2 * om**2  # the speed-dependent variant's spring (issue 12)
    F = ring_force(k, p.xi, p.zeta, p.L, q[4:6] - q[2:4], qd[4:6] - qd[2:4], om)
    np.testing.assert_allclose(acc[4:6] * p.m_R, F, rtol=1e-10)
    # the disk receives -F_F besides its shaft spring and damper (ERRATA 5)
    shaft = -p.k_D * (q[2:4] - q[0:2]) - p.d_a * qd[2:4]
    np.testing.assert_allclose(acc[2:4] * p.m_D, shaft - F, rtol=1e-10)


def test_dimensional_and_dimensionless_rhs_agree(variant):
    """At constant speed the SI right-hand side is the dimensionless one, scaled."""
    q = variant.to_dimensionless()
    wbar = 4.1
    omega = variant.rad_s(wbar)
    cs = lr.ConstantSpeedSystem(q, wbar)
    ds = lr.DimensionalSystem(variant)
    rng = np.random.default_rng(7)
    n = cs.n_dof
    C = variant.C
    for tau in (0.0, 1.3, 4.0):
        zbar = np.concatenate([rng.uniform(-0.3, 0.3, n), rng.uniform(-0.2, 0.2, n)])
        dzbar = cs.rhs(tau, zbar)
        z = np.concatenate([C * zbar[:n], C * omega * zbar[n:]])
        if variant.is_filled:
            z = np.concatenate([z, [0.0, omega]])
        dz = ds.rhs(tau / omega, z, tau, omega, 0.0)
        np.testing.assert_allclose(dz[n : 2 * n], C * omega**2 * dzbar[n:], rtol=1e-10, atol=1e-6)


def _fd_jac(f, z, h):
    J = np.empty((z.size, z.size))
    for k in range(z.size):
        e = np.zeros(z.size)
        e[k] = h[k]
        J[:, k] = (f(z + e) - f(z - e)) / (2 * h[k])
    return J


def test_jacobians_against_central_differences(variant):
    cs = lr.ConstantSpeedSystem(variant.to_dimensionless(), 5.0)
    rng = np.random.default_rng(11)
    n = cs.n_dof
    z = np.concatenate([rng.uniform(-0.3, 0.3, n), rng.uniform(-0.2, 0.2, n)])
    J = cs.jac(0.7, z)
    Jn = _fd_jac(lambda s: cs.rhs(0.7, s), z, np.full(z.size, 1e-6))
    np.testing.assert_allclose(J, Jn, rtol=1e-6, atol=1e-6 * np.abs(Jn).max())
    ds = lr.DimensionalSystem(variant)
    C, om = variant.C, 3000.0
    zd = np.concatenate([C * z[:n], C * om * z[n:]])
    h = np.concatenate([np.full(n, 1e-6 * C), np.full(n, 1e-6 * C * om)])
    if variant.is_filled:
        zd = np.concatenate([zd, [0.4, 2500.0]])
        h = np.concatenate([h, [1e-6, 1e-3]])
    J = ds.jac(0.1, zd, 0.3, om, 120.0)
    Jn = _fd_jac(lambda s: ds.rhs(0.1, s, 0.3, om, 120.0), zd, h)
    np.testing.assert_allclose(J, Jn, rtol=1e-5, atol=1e-6 * np.abs(Jn).max())


def test_imbalance_enters_as_eqs_1cd():
    p = presets.paper().variant("empty")
    sys = lr.DimensionalSystem(p)
    minv, Cm, K0, K1, K2, _fb, C, grav, imb, spin, bc, bd = sys.args()
    z = np.zeros(8)
    phi, om, al = 0.7, 2000.0, 125.0
    acc = _accelerations(
        (minv, Cm, K0, K1, K2, 0.0, C, 0 * grav, imb, spin, bc, bd), z, phi=phi, om=om, al=al
    )
    ex = p.m_D * p.e_D * (om**2 * math.cos(phi) + al * math.sin(phi))
    ey = p.m_D * p.e_D * (om**2 * math.sin(phi) - al * math.cos(phi))
    np.testing.assert_allclose(acc[2:4] * p.m_D, [ex, ey], rtol=1e-12)


def test_contact_is_reported_not_nan():
    cs = lr.ConstantSpeedSystem(presets.paper().to_dimensionless(), 3.0)
    z = np.zeros(cs.n_states)
    z[0] = 1.0
    with pytest.raises(lr.BearingContactError, match="eps_B = 1"):
        cs.rhs(0.0, z)
    dz = np.empty(z.size)
    jac = np.empty((z.size, z.size))
    # the structure path's compiled right-hand side (the periodic orbits') returns a status too
    from liquidrotor.analyses.periodic import paper_setup
    from liquidrotor.analyses.structure_periodic import _args_at, structure_forced_rhs

    args = _args_at(paper_setup(cs.p), cs.omega_bar)
    assert structure_forced_rhs(0.0, z, args, dz, jac, False) == 1


def _run_up_record(rotor, breaks, coefs):
    """The paper run-up's compiled problem: ``structure_of(rotor)`` on the structure engine."""
    from liquidrotor.analyses.runup import RunupOptions, _structure_record
    from liquidrotor.model.profiles import SpeedProfile

    prof = SpeedProfile(breaks, coefs, "test")
    return _structure_record(rotor, prof, RunupOptions())


def _eval_record(p, t, z):
    from structure_checks import _rhs_jac_dt

    f, J, dT = np.empty(z.size), np.empty((z.size, z.size)), np.empty(z.size)
    assert _rhs_jac_dt(p, t, z, f, J, dT) == 0
    return f, J, dT


def test_time_derivative_of_the_run_up_rhs_against_central_differences(variant):
    """The run-up's compiled problem (the structure engine on ``structure_of``): f and J as
    DimensionalSystem's eqs. (11a,b) (to round-off: dense premultiplied blocks against a
    diagonal M^-1), df/dt as a difference of DimensionalSystem.rhs along phi(t).

    The profile is a spline through a table, so speed, acceleration and jerk all vary.
    """
    ds = lr.DimensionalSystem(variant)
    prof = lr.SpeedProfile.table([0.0, 0.5, 1.0, 1.5], [300.0, 420.0, 380.0, 500.0])
    p = _run_up_record(variant, prof.breaks, prof.coefs)
    n = ds.n_dof
    rng = np.random.default_rng(5)
    C, om = variant.C, 2500.0
    z = np.concatenate([C * rng.uniform(-0.3, 0.3, n), C * om * rng.uniform(-0.2, 0.2, n)])
    if variant.is_filled:
        z = np.concatenate([z, [0.4, 2400.0]])

    def args(t):
        return float(prof.phi(t)), float(prof.omega(t)), float(prof.alpha(t))

    t0 = 0.7
    f, J, dT = _eval_record(p, t0, z)
    f_ref, J_ref = ds.rhs(t0, z, *args(t0)), ds.jac(t0, z, *args(t0))
    np.testing.assert_allclose(f, f_ref, rtol=1e-12, atol=1e-13 * np.abs(f_ref).max())
    row = np.abs(J_ref).max(axis=1, keepdims=True)
    assert np.all(np.abs(J - J_ref) <= 1e-13 * row)
    h = 2e-7  # omega h = 5e-4 rad: the difference's truncation error ~ (omega h)^2 / 6
    fd = (ds.rhs(t0 + h, z, *args(t0 + h)) - ds.rhs(t0 - h, z, *args(t0 - h))) / (2 * h)
    np.testing.assert_allclose(dT, fd, rtol=1e-6, atol=1e-8 * np.abs(fd).max())


def test_explicit_time_derivative_against_central_differences():
    """The run-up problem's df/dt along a speed profile (Rosenbrock methods need it),
    including the omega^2 K2 term of the speed-dependent ring spring, against a difference of
    the Laval equations (rhs_dimensional)."""
    p = speed_spring_rotor()
    sys = lr.DimensionalSystem(p)
    args = sys.args()
    rng = np.random.default_rng(11)
    z = np.concatenate([rng.normal(0, 2e-6, 6), rng.normal(0, 1e-2, 6), [0.2, 300.0]])
    phi0, om0, al, jerk = 0.4, 2500.0, 150.0, 3.0
    coefs = np.array([[0.0], [jerk / 6.0], [al / 2.0], [om0], [phi0]])
    rec = _run_up_record(p, np.array([0.0, 1.0]), coefs)

    def f(t):
        om = om0 + al * t + 0.5 * jerk * t * t
        phi = phi0 + om0 * t + 0.5 * al * t * t + jerk * t**3 / 6
        dz = np.empty(z.size)
        rhs_dimensional(t, z, phi, om, al + jerk * t, *args, dz, np.empty((z.size,) * 2), False)
        return dz

    h = 1e-6
    fd = (f(h) - f(-h)) / (2 * h)
    out = _eval_record(rec, 0.0, z)[2]
    np.testing.assert_allclose(out, fd, rtol=1e-5, atol=1e-7 * np.abs(fd).max())
