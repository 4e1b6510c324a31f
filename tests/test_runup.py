"""Run-up simulation: accuracy against scipy (LSODA), the Laval limit, contact, refusals, output."""

import math

import numpy as np
import pytest
import xarray as xr
from scipy.integrate import solve_ivp

import liquidrotor as lr
from liquidrotor import presets
from liquidrotor.analyses.runup import initial_state


def _scipy_reference(rotor, prof, t_end, t_eval, rtol=1e-10, y0=None):
    """The same equations integrated by scipy's LSODA (its Radau agrees to 1e-9 C here at 5-8x
    the CPU)."""
    sys = lr.DimensionalSystem(rotor)
    y0 = initial_state(rotor, float(prof.omega(0.0))) if y0 is None else np.asarray(y0)

    def args(t):
        return float(prof.phi(t)), float(prof.omega(t)), float(prof.alpha(t))

    n = sys.n_dof
    w = float(prof.omega(t_end))
    scale = np.r_[[rotor.C] * n, [rotor.C * w] * n, [1.0, w]][: y0.size]
    sol = solve_ivp(
        lambda t, y: sys.rhs(t, y, *args(t)), (0.0, t_end), y0, method="LSODA",
        rtol=rtol, atol=rtol * scale, jac=lambda t, y: sys.jac(t, y, *args(t)), t_eval=t_eval,
    )  # fmt: skip
    assert sol.status == 0
    return sol


@pytest.mark.parametrize("name", ["empty", "filled"])
def test_short_run_agrees_with_scipy(name):
    rotor = presets.paper().variant(name)
    rtol = 1e-6
    ds = lr.runup(rotor, t_end=0.04, f0=300.0, rate=20.0, rtol=rtol, fs_out=20000)
    prof = lr.SpeedProfile.ramp(300.0, 20.0)
    ref = _scipy_reference(rotor, prof, 0.04, ds["t"].values)
    for k, v in enumerate(("x_B", "y_B", "x_D", "y_D")):
        err = np.abs(ds[v].values - ref.y[k]).max()
        # global error within the requested tolerance: atol = rtol C on positions
        assert err < 2.0 * rtol * rotor.C, (v, err / rotor.C)
    assert ds.attrs["status"] == "completed"


@pytest.mark.parametrize("name", ["empty", "filled"])
def test_a_run_from_a_given_state_agrees_with_scipy_from_it(name):
    """state0: a kick (journal and disk displaced and moving, the ring turned) integrated by
    the package and by scipy from the same state."""
    rotor = presets.paper().variant(name)
    labels = lr.DimensionalSystem(rotor).state_labels
    kick = {"x_B": 0.3 * rotor.C, "y_B": -0.2 * rotor.C, "x_D": 0.5 * rotor.C,
            "y_D": 0.1 * rotor.C, "x_R": 0.5 * rotor.C, "y_R": 0.1 * rotor.C,
            "x_B'": 0.02, "y_B'": 0.01, "x_D'": -0.03, "x_R'": -0.03,
            "phi_R": 0.4, "phi_R'": 2 * math.pi * 300.0}  # fmt: skip
    y0 = np.array([kick.get(name, 0.0) for name in labels])
    rtol = 1e-6
    ds = lr.runup(rotor, t_end=0.02, f0=300.0, rate=20.0, rtol=rtol, fs_out=20000,
                  snapshots=(), state0=y0)  # fmt: skip
    assert ds.attrs["start"] == "state0" and ds["x_B"].values[0] == y0[0]
    ref = _scipy_reference(rotor, lr.SpeedProfile.ramp(300.0, 20.0), 0.02, ds["t"].values,
                           y0=y0)  # fmt: skip
    for k, v in enumerate(("x_B", "y_B", "x_D", "y_D")):
        assert np.abs(ds[v].values - ref.y[k]).max() < 2.0 * rtol * rotor.C, v
    with pytest.raises(lr.ParameterError, match="state0 must have"):
        lr.runup(rotor, t_end=0.01, state0=y0[:4])
    with pytest.raises(lr.ParameterError, match="outside the short bearing's domain"):
        lr.runup(rotor, t_end=0.01, state0=np.r_[[1.2 * rotor.C], y0[1:]])


def test_constant_speed_converges_to_laval_unbalance_response():
    """Fixed-bearing limit (huge film capacity, no liquid): m z'' + d z' + k z = m e w^2 e^{iwt}."""
    base = presets.paper().variant("empty")
    rotor = base.replace(eta_B=base.eta_B * 1e6, d_a=2 * 0.1 * math.sqrt(base.k_D * base.m_D))
    f = 500.0
    w = 2 * math.pi * f
    ds = lr.runup(rotor, t_end=0.06, f0=f, rate=0.0, rtol=1e-8, fs_out=100_000, snapshots=())
    late = ds.where(ds["t"] > 0.05, drop=True)
    z = (late["x_D"] - late["x_B"]).values + 1j * (late["y_D"] - late["y_B"]).values
    m, k, d, e = rotor.m_D, rotor.k_D, rotor.d_a, rotor.e_D
    static = m * rotor.g / k
    amp = m * e * w**2 / (k - m * w**2 + 1j * d * w)
    expected = static + amp * np.exp(1j * w * late["t"].values)
    assert np.abs(z - expected).max() < 1e-3 * abs(amp)
    assert late["eps_B"].max() < 1e-4  # the journal hardly moves: the bearing acts as fixed


def test_contact_stops_cleanly_and_is_reported():
    rotor = presets.paper().variant("empty").replace(e_D=1e-5, eta_B=1e-4)
    ds = lr.runup(rotor, t_end=0.3, f0=500.0, rate=0.0, eps_contact=0.95)
    assert ds.attrs["status"] == "contact" and ds.attrs["contact"] == 1
    assert 0.0 < ds.attrs["contact_time"] < 0.3
    assert ds.attrs["contact_f_D"] == pytest.approx(500.0)
    assert "stopped" in ds.attrs["message"]
    assert ds["t"].values[-1] <= ds.attrs["contact_time"]
    assert np.hypot(*ds.attrs["state_final"][:2]) / rotor.C == pytest.approx(0.95, abs=1e-6)
    for v in ds.data_vars.values():
        assert np.all(np.isfinite(v.values))


def test_bad_input_is_refused():
    p = presets.paper()
    with pytest.raises(ValueError, match=r"t_end must be (a finite time )?> 0"):
        lr.runup(p, t_end=-1.0)
    with pytest.raises(ValueError, match="f0 must be >= 0"):
        lr.runup(p, t_end=1.0, f0=-5.0)
    with pytest.raises(ValueError, match="speed must be >= 0"):
        lr.runup(p, t_end=1.0, f0=10.0, rate=-20.0)
    with pytest.raises(ValueError, match="non-finite"):
        lr.runup(p, t_end=1.0, profile=lambda t: math.nan)
    with pytest.raises(ValueError, match=r"sqrt\(g/R_F\)"):
        lr.runup(p, t_end=1.0, f0=1.0)
    with pytest.raises(lr.ParameterError, match="Dimensional rotor"):
        lr.runup(p.to_dimensionless(), t_end=1.0)


def test_profiles_table_and_callable_reproduce_the_ramp():
    ramp = lr.SpeedProfile.ramp(10.0, 20.0)
    t = np.linspace(0.0, 5.0, 7)
    table = lr.SpeedProfile.table(t, 10.0 + 20.0 * t)
    fun = lr.SpeedProfile.function(lambda s: 10.0 + 20.0 * s, 5.0, n=50)
    ts = np.linspace(0.0, 5.0, 101)
    for prof in (table, fun):
        np.testing.assert_allclose(prof.phi(ts), ramp.phi(ts), rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(prof.alpha(ts[:-1]), ramp.alpha(ts[:-1]), rtol=1e-9)
    # beyond the table the last speed is held
    assert float(table.f_hz(9.0)) == pytest.approx(110.0)
    with pytest.raises(ValueError, match="strictly increasing"):
        lr.SpeedProfile.table([0, 1, 1], [1, 2, 3])


def test_dataset_contents_units_and_netcdf(tmp_path):
    p = presets.paper()
    ds = lr.runup(p, t_end=0.2, f0=600.0, rate=50.0, snapshots=(3.85,), fs_out=5000)
    for v in ("f_D", "x_B", "y_B", "x_D", "y_D", "x_R", "y_R", "eps_B", "gamma_B", "phi_R"):
        assert v in ds and "units" in ds[v].attrs
    assert ds["x_D"].attrs["units"] == "m" and ds.runup["x_D_bar"].attrs["units"] == "1"
    np.testing.assert_allclose(ds.runup["x_D_bar"], ds["x_D"] / p.C)
    # one copy per quantity in the file: clearances and omega_bar come from the accessor
    assert "x_D_bar" not in ds and "omega_bar" not in ds
    np.testing.assert_allclose(ds.runup["omega_bar"], p.omega_bar(ds["f_D"].values))
    np.testing.assert_allclose(np.diff(ds["t"].values), 1 / 5000, rtol=1e-9)
    assert ds.sizes["t"] == 1001
    assert ds.attrs["rotor_k_D"] == p.k_D and ds.attrs["contact"] == 0
    # envelope: one entry per completed revolution, bounds consistent with the series
    revs = float(ds.attrs["revolutions"])
    assert abs(ds.sizes["revolution"] - revs) <= 2
    assert float(ds["journal_max"].max()) == pytest.approx(float(ds["eps_B"].max()), abs=0.01)
    # snapshot at omega_bar 3.85: 6 revolutions x 64 samples
    o = ds.runup.orbit(3.85)
    assert o["snap_x_D_bar"].size == 6 * 64
    path = lr.io.write_netcdf(ds, tmp_path / "r.nc")
    back = xr.open_dataset(path)
    xr.testing.assert_allclose(back["x_D"], ds["x_D"])
    assert back.attrs["status"] == "completed"
    back.close()


def test_spectrogram_shows_the_synchronous_line():
    p = presets.paper().variant("empty")
    ds = lr.runup(p, t_end=0.5, f0=200.0, rate=0.0, fs_out=4096)
    sp = ds.runup.spectrogram("x_D_bar", segment=0.25)
    late = sp.isel(window=-1)
    assert float(late["frequency"][int(np.argmax(late.values))]) == pytest.approx(200.0, abs=4.0)


def test_ctrl_c_keeps_what_was_computed():
    calls = []

    def progress(t, f):
        calls.append(t)
        if len(calls) == 2:
            raise KeyboardInterrupt

    ds = lr.runup(presets.paper(), t_end=5.0, progress=progress, chunk=0.1, fs_out=1000)
    assert ds.attrs["status"] == "interrupted"
    assert ds["t"].values[-1] <= calls[-1] + 1e-9
    assert ds.sizes["t"] > 100


def test_tolerances_from_options_are_kept_unless_given_explicitly():
    rotor = presets.paper().variant("empty")
    kw = dict(t_end=0.01, f0=300.0, rate=0.0)
    ds = lr.runup(rotor, options=lr.RunupOptions(rtol=1e-8), **kw)
    assert ds.attrs["rtol"] == 1e-8
    both = lr.runup(rotor, rtol=1e-5, options=lr.RunupOptions(rtol=1e-8), **kw)
    assert both.attrs["rtol"] == 1e-5
    assert lr.runup(rotor, **kw).attrs["rtol"] == 1e-6


def test_every_variable_of_a_runup_file_says_what_it_is():
    """Long names on every variable and coordinate (the result-file reference lists them)."""
    p = lr.presets.paper()
    ds = lr.runup(p, t_end=0.2, f0=410.0, rate=0.0, snapshots=(2.6,))
    assert "snap_x_D_bar" in ds
    missing = [v for v in ds.variables if v != "sample" and not ds[v].attrs.get("long_name")]
    assert missing == []
    want = {"units": "m", "long_name": "journal displacement x (down, along gravity)"}
    assert ds["x_B"].attrs == want
