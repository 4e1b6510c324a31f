"""Shooting and Floquet multipliers against closed forms and independent integrators."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import liquidrotor as lr
from liquidrotor import presets
from liquidrotor.analyses.periodic import find_periodic_orbit
from liquidrotor.continuation import ShootingError, solve_periodic
from model_problems import oscillator, oscillator_steady_state
from rotors import whirl_rotor


def test_forced_linear_oscillator_multipliers_and_orbit():
    zeta, F, w0 = 0.05, 0.3, 1.7
    orb = solve_periodic(oscillator(zeta, F), w0, np.zeros(2), nsteps=2000)
    lam = -zeta * w0 + 1j * w0 * math.sqrt(1 - zeta**2)
    expected = np.exp(2 * math.pi * np.array([lam, lam.conjugate()]))
    np.testing.assert_allclose(
        np.sort_complex(orb.multipliers), np.sort_complex(expected), atol=1e-9
    )
    np.testing.assert_allclose(orb.z0[0], oscillator_steady_state(w0, zeta, F), atol=1e-10)
    assert orb.stable


def test_laval_rotor_on_fixed_bearings_multipliers():
    """Disk on the shaft, journal held: m w^2 x'' + d w x' + k x = forcing (Table 1 groups)."""
    import numba as nb

    from liquidrotor.continuation import ForcedProblem

    m, d, k, rho = 0.9, 0.04, 18.4, 0.05

    @nb.njit
    def laval(tau, z, args, dz, jac, want):
        w = args[0]
        for i in range(2):
            dz[i] = z[2 + i]
        dz[2] = (-d * w * z[2] - k * z[0] + m * rho * w * w * math.cos(tau) + m) / (m * w * w)
        dz[3] = (-d * w * z[3] - k * z[1] + m * rho * w * w * math.sin(tau)) / (m * w * w)
        if want:
            for i in range(4):
                for j in range(4):
                    jac[i, j] = 0.0
            jac[0, 2] = jac[1, 3] = 1.0
            jac[2, 0] = jac[3, 1] = -k / (m * w * w)
            jac[2, 2] = jac[3, 3] = -d / (m * w)
        return 0

    w = 3.0
    orb = solve_periodic(ForcedProblem(laval, 4, lambda x: (x,)), w, np.zeros(4), nsteps=3000)
    lam = np.roots([m * w * w, d * w, k])
    expected = np.exp(2 * math.pi * np.r_[lam, lam])
    np.testing.assert_allclose(
        np.sort_complex(orb.multipliers), np.sort_complex(expected), atol=1e-9
    )
    amp = m * rho * w * w / (k - m * w * w + 1j * d * w)  # synchronous whirl
    assert orb.z0[0][0] == pytest.approx(m / k + amp.real, abs=1e-9)


def test_orbit_agrees_with_settled_runup_and_fd_monodromy():
    rotor = presets.paper().variant("empty")
    q = rotor.to_dimensionless()
    w = 2.2
    orb = find_periodic_orbit(q, w)
    assert orb.stable
    # 1. a long run-up at constant speed (RODAS4, SI units) settles onto the same orbit
    f = rotor.hz(w)
    periods = 250
    ds = lr.runup(rotor, t_end=periods / f, f0=f, rate=0.0, rtol=1e-9, snapshots=(), fs_out=2 * f)
    y = ds.attrs["state_final"]
    n = 4  # degrees of freedom of the empty rotor
    omega = rotor.rad_s(w)
    sim = np.r_[y[:n] / rotor.C, y[n : 2 * n] / (rotor.C * omega)]
    np.testing.assert_allclose(sim, orb.z0[0], atol=2e-6)
    # 2. multipliers against finite differences of scipy's LSODA (an independent integrator;
    #    its Radau gives the same to 1e-8 at 14x the CPU)
    sys = lr.ConstantSpeedSystem(q, w)

    def flow(z):
        sol = solve_ivp(sys.rhs, (0, 2 * math.pi), z, method="LSODA", jac=sys.jac,
                        rtol=1e-11, atol=1e-13)  # fmt: skip
        return sol.y[:, -1]

    h = 1e-5
    M = np.column_stack(
        [(flow(orb.z0[0] + h * e) - flow(orb.z0[0] - h * e)) / (2 * h) for e in np.eye(8)]
    )
    mu_fd = np.linalg.eigvals(M)
    for mu in orb.multipliers[:4]:
        assert np.min(np.abs(mu_fd - mu)) < 1e-5


def test_multiple_shooting_gives_the_same_orbit():
    q = whirl_rotor().variant("empty").to_dimensionless()
    a = find_periodic_orbit(q, 3.5)
    b = find_periodic_orbit(q, 3.5, segments=4, nsteps=a.nsteps)
    np.testing.assert_allclose(b.z0[0], a.z0[0], atol=1e-9)
    np.testing.assert_allclose(np.abs(b.multipliers), np.abs(a.multipliers), atol=1e-8)
    assert b.z0.shape == (4, 8) and not b.stable


def test_shooting_failure_is_reported():
    q = presets.paper().variant("empty").to_dimensionless()
    with pytest.raises(ShootingError, match="did not converge"):
        find_periodic_orbit(q, 3.0, max_iter=1)
    with pytest.raises(ValueError, match="omega_bar must be a finite number > 0"):
        find_periodic_orbit(q, -1.0)


def test_radau_flow_is_fifth_order_and_its_derivative_exact():
    """The L-stable implicit flow on the forced oscillator: the state after one period converges
    like h^5 to the closed form, and M is the exact derivative of the discrete map (against
    central differences of the map itself), so Newton stays quadratic."""
    from liquidrotor.continuation.radau import generic_radau_flow
    from model_problems import oscillator_rhs

    zeta, F, w0 = 0.05, 0.3, 1.7
    flow = generic_radau_flow(oscillator_rhs)
    args = (w0, zeta, F)
    z0 = np.array([0.2, -0.1])
    # closed form of the homogeneous flow over 2 pi: exp(2 pi A)
    from scipy.linalg import expm

    A = np.array([[0.0, 1.0], [-(w0**2), -2 * zeta * w0]])
    Phi = expm(2 * math.pi * A)
    xp = oscillator_steady_state(w0, zeta, F)
    z_exact = xp + Phi @ (z0 - xp)
    errs, errs_M = [], []
    midx = np.array([[0, 1], [0, 1]])
    for ns in (20, 40, 80):
        out, M, meas = np.empty(2), np.empty((2, 2)), np.zeros(2)
        assert flow(z0, 0.0, 2 * math.pi, ns, args, True, out, M, meas, midx, 0) == 0
        errs.append(np.abs(out - z_exact).max())
        errs_M.append(np.abs(M - Phi).max())
    for e in (errs, errs_M):  # order 5: 32 per halving of h
        assert e[0] / e[1] > 25 and e[1] / e[2] > 25
    h = 1e-6
    fd = np.empty((2, 2))
    for k in range(2):
        e = np.zeros(2)
        e[k] = h
        a, b = np.empty(2), np.empty(2)
        flow(z0 + e, 0.0, 2 * math.pi, 20, args, False, a, np.empty((1, 1)), meas, midx, 0)
        flow(z0 - e, 0.0, 2 * math.pi, 20, args, False, b, np.empty((1, 1)), meas, midx, 0)
        fd[:, k] = (a - b) / (2 * h)
    out, M = np.empty(2), np.empty((2, 2))
    flow(z0, 0.0, 2 * math.pi, 20, args, True, out, M, meas, midx, 0)
    np.testing.assert_allclose(M, fd, atol=1e-9)
