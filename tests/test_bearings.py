"""The bearing interface: fast finite-length model against the direct solver, rigid and linear
bearings against closed forms, selection in Python, TOML and on the command line."""

import math

import numpy as np
import pytest
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor import presets
from liquidrotor.bearings import bearing_force
from liquidrotor.bearings.film_solver import solve_reynolds
from liquidrotor.cli import app
from liquidrotor.errors import ParameterError


@pytest.fixture(autouse=True)
def _cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("LIQUIDROTOR_CACHE", str(tmp_path_factory.getbasetemp() / "tables"))


def _random_states(n, seed, eps_max=0.94):
    rng = np.random.default_rng(seed)
    e = rng.uniform(0.0, eps_max, n)
    g = rng.uniform(0.0, 2 * np.pi, n)
    return e, g, rng.normal(0.0, 0.3, (n, 2))


def test_fast_model_interpolation_error_against_the_direct_solve_on_the_same_grid():
    """The only approximation beyond the film grid: the spline in eps (bound 1e-4)."""
    b = lr.FiniteBearing(B_over_R=0.8)
    e, g, uv = _random_states(25, 1)
    worst = 0.0
    for k in range(e.size):
        c, s = math.cos(g[k]), math.sin(g[k])
        u, v = uv[k]
        ur, vt = c * u + s * v, -s * u + c * v
        # the direct solve in the journal's frame (its grid is aligned with the offset there)
        fr, ft = solve_reynolds(e[k], 0.0, ur, vt, B_over_R=0.8, n_phi=72, n_z=15).f
        ref = np.array([c * fr - s * ft, s * fr + c * ft])
        got = np.array(bearing_force(b, e[k] * c, e[k] * s, u, v)).ravel()
        worst = max(worst, np.abs(got - ref).max() / np.abs(ref).max())
    assert worst < 1e-4


def test_fast_model_against_a_fine_direct_solve():
    """Film grid plus interpolation at the default grid: below 1 % of the force."""
    b = lr.FiniteBearing(B_over_R=1.0)
    e, g, uv = _random_states(8, 2)
    for k in range(e.size):
        x, y = e[k] * math.cos(g[k]), e[k] * math.sin(g[k])
        ref = solve_reynolds(x, y, *uv[k], B_over_R=1.0, n_phi=240, n_z=41).f
        got = np.array(bearing_force(b, x, y, *uv[k])).ravel()
        assert np.abs(got - ref).max() < 0.01 * np.abs(ref).max()


def test_fast_model_jacobian_against_central_differences():
    b = lr.FiniteBearing(B_over_R=0.5)
    e, g, uv = _random_states(10, 3, eps_max=0.9)
    h = 1e-6
    for k in range(e.size):
        s = np.array([e[k] * math.cos(g[k]), e[k] * math.sin(g[k]), *uv[k], 1.3])
        J = bearing_force(b, *s, with_jacobian=True)
        ana = np.array([[J[2], J[3], J[4], J[5], J[10]], [J[6], J[7], J[8], J[9], J[11]]])
        num = np.empty((2, 5))
        for i in range(5):
            d = np.zeros(5)
            d[i] = h
            num[:, i] = np.ravel(bearing_force(b, *(s + d))) - np.ravel(bearing_force(b, *(s - d)))
            num[:, i] /= 2 * h
        np.testing.assert_allclose(ana, num, atol=1e-6 * np.abs(num).max())


def test_short_limit_and_refusal_outside_the_table():
    b = lr.FiniteBearing(B_over_R=0.05, n_z=31)
    for state in [(0.5, 0.0, 0.0, 0.0), (0.2, -0.3, 0.1, 0.05)]:
        np.testing.assert_allclose(
            np.ravel(bearing_force(b, *state)), np.ravel(lr.short_bearing_force(*state)),
            rtol=0.01, atol=1e-3,
        )  # fmt: skip
    with pytest.raises(ValueError, match="outside the finite bearing's domain"):
        bearing_force(b, 0.96, 0.0)
    q = presets.paper().variant("empty").replace(bearing=lr.FiniteBearing()).to_dimensionless()
    z = np.zeros(8)
    z[0] = 0.97  # beyond the table's end (eps_max 0.95 plus the integrator's margin, 0.963)
    with pytest.raises(lr.BearingContactError):
        lr.ConstantSpeedSystem(q, 3.0).rhs(0.0, z)


def test_rigid_bearing_gives_the_laval_rotor():
    p = presets.paper().variant("empty").replace(bearing=lr.RigidBearing())
    # fixed-bearing eigenfrequency as the balanced rotor's eigenvalue (undamped part)
    lam = lr.linear_eigenvalues(p, 3.0)
    wn = presets.PAPER_FACTS["omega_fixed_empty"]
    assert np.min(np.abs(np.abs(lam) - wn)) < 0.01
    # constant speed: the disk converges to the analytic unbalance response, journals stay put
    q = p.to_dimensionless()
    w = 3.0
    orbit = lr.find_periodic_orbit(q, w)
    k, c, m_D = q.k_D, q.d_a, q.m_D
    amp = q.m_e * q.rho * w**2 / abs(k - m_D * w**2 + 1j * c * w)
    zD = orbit.z0[0][2:4] - np.array([m_D / k, 0.0])  # minus the static sag m_D g / k_D
    assert np.hypot(*zD) == pytest.approx(amp, rel=1e-6)
    assert np.abs(orbit.z0[0][:2]).max() < 1e-12


def test_linear_bearing_against_its_own_linear_system():
    K = np.array([[4e7, 1e7], [-2e7, 3e7]])
    D = np.array([[3e3, 5e2], [5e2, 2e3]])
    p = presets.paper().variant("empty").replace(bearing=lr.LinearBearing(K, D))
    eq = lr.equilibrium(p, 3.0)
    W = p.m * p.g
    np.testing.assert_allclose(eq.x[:2] * p.C, np.linalg.solve(K, [W, 0.0]), rtol=1e-12)
    bc = lr.bearing_coefficients(p, 3.0)
    np.testing.assert_allclose(bc.K, K, rtol=1e-12)
    np.testing.assert_allclose(bc.D, D, rtol=1e-12)
    # eigenvalues of the 4-DOF system assembled here by hand (SI), in units of sqrt(g/C)
    m_B, m_D, k, d = p.m_B, p.m_D, p.k_D, p.d_a
    Mm = np.diag([m_B, m_B, m_D, m_D])
    Km = np.block([[K + k * np.eye(2), -k * np.eye(2)], [-k * np.eye(2), k * np.eye(2)]])
    Dm = np.block([[D, np.zeros((2, 2))], [np.zeros((2, 2)), d * np.eye(2)]])
    A = np.block(
        [[np.zeros((4, 4)), np.eye(4)], [-np.linalg.solve(Mm, Km), -np.linalg.solve(Mm, Dm)]]
    )
    ref = np.linalg.eigvals(A) * math.sqrt(p.C / p.g)
    lam = lr.linear_eigenvalues(p, 3.0)  # in units of sqrt(g/C)
    for r in ref:
        assert np.min(np.abs(lam - r)) < 1e-6 * np.abs(r)


def test_bearing_in_toml_and_bad_input(tmp_path):
    for b in (lr.FiniteBearing(n_phi=48, n_z=11), lr.LinearBearing([[1e7, 0], [0, 1e7]]),
              lr.RigidBearing()):  # fmt: skip
        p = presets.paper().replace(bearing=b)
        back = lr.load_rotor(lr.save_rotor(p, tmp_path / "r.toml"))
        assert back == p
    assert lr.load_rotor(lr.save_rotor(presets.paper(), tmp_path / "s.toml")) == presets.paper()
    (tmp_path / "bad.toml").write_text(
        (tmp_path / "s.toml").read_text().replace('model = "short"', 'model = "magnetic"')
    )
    with pytest.raises(ParameterError, match="model must be one of"):
        lr.load_rotor(tmp_path / "bad.toml")
    with pytest.raises(ValueError, match="n_z"):
        lr.FiniteBearing(n_z=10)
    with pytest.raises(ValueError, match="singular"):
        lr.LinearBearing(K=[[1.0, 2.0], [2.0, 4.0]])
    with pytest.raises(ParameterError, match="differs from"):
        presets.paper().replace(bearing=lr.FiniteBearing(B_over_R=2.0))
    with pytest.raises(ParameterError, match="needs FiniteBearing"):
        presets.paper().to_dimensionless().replace(bearing=lr.FiniteBearing())


def test_bearing_on_the_command_line(tmp_path):
    res = CliRunner().invoke(app, ["linear", "--bearing", "finite", "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    assert "finite" in res.output
    res = CliRunner().invoke(app, ["linear", "--bearing", "magnetic", "--out", str(tmp_path)])
    assert res.exit_code == 2 and "--bearing" in res.output


def test_runup_with_the_finite_bearing_stops_at_the_table_end_and_says_so():
    p = presets.paper().variant("empty").replace(bearing=lr.FiniteBearing(), e_D=2e-5)
    ds = lr.runup(p, t_end=1.0, f0=705.0, rate=0.0)
    assert ds.attrs["status"] == "contact"
    assert "left the finite-bearing table (eps_B = eps_max = 0.95)" in ds.attrs["message"]
    assert float(ds["eps_B"].max()) <= 0.95 + 1e-6
    assert '"model": "finite"' in ds.attrs["rotor_bearing"]


def _direct_reynolds(e, a, b, B_over_R):
    """Journal-frame Reynolds-condition force of the direct solver for (a, b), w = 1."""
    return solve_reynolds(e, 0.0, b, 0.5 * (e - a), B_over_R=B_over_R, n_phi=48, n_z=11,
                          cavitation="reynolds").f  # fmt: skip


def test_fast_reynolds_condition_model_against_the_direct_complementarity_solve():
    """Error bound: 2 % of the largest force the same velocity magnitude gives in any direction
    (table 24 x 32 here; the default 48 x 64 reaches 2.5e-4 above eps 0.3 and 4e-3 at 0.02)."""
    b = lr.FiniteBearing(B_over_R=0.6, n_phi=48, n_z=11, cavitation="reynolds", n_eps=24,
                         n_psi=32)  # fmt: skip
    e_, g_, uv = _random_states(12, 5)
    kappa_dirs = np.linspace(0.0, 2 * np.pi, 9)[:-1]
    for k in range(e_.size):
        e, c, s = e_[k], math.cos(g_[k]), math.sin(g_[k])
        ur, vt = c * uv[k, 0] + s * uv[k, 1], -s * uv[k, 0] + c * uv[k, 1]
        a, bb = e - 2.0 * vt, ur
        fr, ft = _direct_reynolds(e, a, bb, 0.6)
        ref = np.array([c * fr - s * ft, s * fr + c * ft])
        got = np.ravel(bearing_force(b, e * c, e * s, *uv[k]))
        r = math.hypot(a, bb)
        scale = r * max(np.abs(_direct_reynolds(e, math.cos(p), math.sin(p), 0.6)).max()
                        for p in kappa_dirs)  # fmt: skip
        assert np.abs(got - ref).max() < 0.02 * scale, (e, a, bb)
    # the analytic Jacobian of the table against central differences
    J = bearing_force(b, 0.3, -0.4, 0.1, 0.2, 1.3, with_jacobian=True)
    h = 1e-6
    s0 = np.array([0.3, -0.4, 0.1, 0.2, 1.3])
    for i in range(5):
        d = np.zeros(5)
        d[i] = h
        num = (np.ravel(bearing_force(b, *(s0 + d))) - np.ravel(bearing_force(b, *(s0 - d)))) / (
            2 * h
        )
        ana = np.array([J[2 + i], J[6 + i]]) if i < 4 else np.array([J[10], J[11]])
        np.testing.assert_allclose(ana, num, atol=1e-6 * (1 + np.abs(num).max()))


def test_every_bearing_model_hands_the_kernels_one_array_type():
    """The kernels are compiled per argument type, read-only flag included: the finite
    bearing's cached table is read-only, so writable data of another model compiled the general
    run-up engine (~20 s) a second time in the same process (found in session 7)."""
    import numba as nb

    rotor = presets.paper().variant("empty")
    models = (lr.ShortBearing(), lr.FiniteBearing(), lr.LinearBearing([[1e7, 0], [0, 1e7]]),
              lr.RigidBearing(), lr.ContactBearing(film=lr.ShortBearing()),
              lr.ContactBearing(film=lr.FiniteBearing()))  # fmt: skip
    types = set()
    for b in models:
        bdata = lr.DimensionalSystem(rotor.replace(bearing=b)).args()[-1]
        assert not bdata.flags.writeable and bdata.flags.c_contiguous
        types.add(nb.typeof(bdata))
    assert len(types) == 1, types
    # a model's own arrays are not frozen on the way
    own = lr.ShortBearing().kernel_data(force_scale=1.0, lscale=1.0, velocity_scale=1.0)
    assert own.flags.writeable


def test_bearing_force_compiles_the_short_kernel_with_a_run_time_jacobian_flag(tmp_path):
    """bearing_force (the statics of a structure, before its run-up) passed the literal True
    to the kernels: numba compiled the short bearing's kernel and antiderivatives a second
    time as Literal[bool](True) beside the integrators' bool (2-3 s of a structure's cold
    run-up, found in session 10). Fresh process, empty numba cache: every compiled
    signature of the kernel takes a plain bool."""
    import os
    import subprocess
    import sys

    code = (
        "from liquidrotor.bearings import bearing_force, short\n"
        "import liquidrotor as lr\n"
        "out = bearing_force(lr.ShortBearing(), 0.3, 0.1, 0.2, -0.1, with_jacobian=True)\n"
        "assert out.shape == (12,)\n"
        "print(*(str(s) for s in short._kernel.signatures), sep='\\n')\n"
    )
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)}
    run = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         timeout=600)  # fmt: skip
    assert run.returncode == 0, run.stderr
    sigs = run.stdout.split("\n")
    assert any("bool" in s for s in sigs), sigs
    assert not any("Literal" in s for s in sigs), sigs
