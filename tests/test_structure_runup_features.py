"""Generic features of the structure run-up engine that the paper's run-up runs on: ring spin
states after z = [q, q'] (eq. 11b), journals pinned by a rigid bearing, the swirl measure.

References: central differences of the compiled right-hand side (the spin rows and the pinned
rows included); the exact solution of a pinned journal (it stays at the centre) and of the
disk on the shaft spring at rest (m_D g / k_D); the swirl (x y' - y x') / C^2 computed from the
series in numpy against the envelope's per-revolution extremes.
"""

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.analyses.structure_runup import (
    RunupModel,
    ring_spin_rates,
    structure_params,
)
from liquidrotor.model.paper_structure import structure_of
from liquidrotor.model.profiles import SpeedProfile
from liquidrotor.structure import Imbalance
from structure_checks import check_jacobian_and_time_derivative


def _record(rotor, prof, spin=True):
    s = structure_of(rotor)
    model = RunupModel.from_structure(s, float(prof.omega(0.0)), "across", rotor.g)
    rates = ring_spin_rates(s) if spin else ()
    imb = [Imbalance("disk", rotor.m_e * rotor.e_D)]
    return s, structure_params(s, model, prof.breaks, prof.coefs, None, imb, rates)[0]


def test_ring_spin_rows_match_finite_differences_and_eq_11b():
    """The filled paper rotor with its ring spin states: J and df/dt against differences; the
    spin rows are phi_R' and s (Omega - phi_R') with s = xi L R_R^2 / J_R."""
    rotor = lr.presets.paper()
    prof = SpeedProfile.ramp(30.0, 40.0)
    s, p = _record(rotor, prof)
    n = s.n_dof
    assert p.spin.size == 1
    assert p.spin[0] == pytest.approx(rotor.xi * rotor.L * rotor.R_R**2 / rotor.J_R, rel=1e-14)
    rng = np.random.default_rng(3)
    z = np.concatenate([rng.normal(size=n) * 3e-6, rng.normal(size=n) * 1e-3, [0.4, 150.0]])
    z[:2] = 4e-6, 3e-6  # the journal at eps 0.5
    t = 0.37
    f = check_jacobian_and_time_derivative(p, t, z)
    om = float(prof.omega(t))
    assert f[2 * n] == z[2 * n + 1]
    assert f[2 * n + 1] == pytest.approx(p.spin[0] * (om - z[2 * n + 1]), rel=1e-14)


def test_pinned_journal_rows_match_finite_differences():
    rotor = lr.presets.paper().replace(bearing=lr.RigidBearing())
    prof = SpeedProfile.ramp(30.0, 40.0)
    s, p = _record(rotor, prof)
    n = s.n_dof
    rng = np.random.default_rng(4)
    z = np.concatenate([rng.normal(size=n) * 3e-6, rng.normal(size=n) * 1e-3, [0.4, 150.0]])
    f = check_jacobian_and_time_derivative(p, 0.2, z)
    for i in (0, 1):
        assert f[n + i] == -(z[i] + 2.0 * z[n + i])


def test_pinned_journal_stays_at_the_centre_while_the_disk_moves():
    """The paper's empty rotor on a rigid bearing through the structure engine: the journal
    (a point mass, coupled by M to nothing) is held at 0 exactly; the disk starts at its
    static deflection m_D g / k_D on the shaft spring and whirls with its imbalance."""
    rotor = lr.presets.paper().variant("empty").replace(bearing=lr.RigidBearing())
    s = structure_of(rotor)
    ds = lr.runup(s, t_end=0.05, f0=20.0, rate=100.0, g=rotor.g,
                  imbalances=[Imbalance("disk", rotor.m_e * rotor.e_D)])  # fmt: skip
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    assert np.all(ds["x"].values == 0.0) and np.all(ds["y"].values == 0.0)
    x_D = ds["disk_x"].sel(disk="disk").values
    assert x_D[0] == pytest.approx(rotor.m_D * rotor.g / rotor.k_D, rel=1e-12)
    assert np.ptp(ds["disk_y"].sel(disk="disk").values) > 0.0


def test_swirl_envelope_holds_the_series_swirl_of_each_revolution():
    """swirl_max/min per revolution (on the engine's dense probes) bracket the swirl
    (x y' - y x') / C^2 of the output samples of the revolution (velocities from the states)."""
    rotor = lr.presets.paper().variant("empty")
    s = structure_of(rotor)
    ds = lr.runup(s, t_end=0.2, f0=400.0, rate=0.0, g=rotor.g, fs_out=20000.0,
                  imbalances=[Imbalance("disk", rotor.m_e * rotor.e_D)])  # fmt: skip
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    y = np.asarray(ds.attrs["state_final"])
    assert y.size == 8
    x, yy = ds["x"].sel(station="bearing").values, ds["y"].sel(station="bearing").values
    # velocities: central differences of the 20 kHz series (the swirl is smooth on that scale)
    t = ds["t"].values
    u, v = np.gradient(x, t), np.gradient(yy, t)
    sw = (x * v - yy * u) / rotor.C**2
    rev_t = ds["rev_t"].values
    smax = ds["swirl_max"].sel(station="bearing").values
    smin = ds["swirl_min"].sel(station="bearing").values
    scale = np.abs(sw).max()
    for r in range(1, rev_t.size):
        sel = (t > rev_t[r - 1]) & (t <= rev_t[r])
        sel[[0, -1]] = False
        if sel.sum() < 10:
            continue
        assert sw[sel].max() <= smax[r] + 2e-3 * scale
        assert sw[sel].min() >= smin[r] - 2e-3 * scale
    assert smax.max() > 0.0


def test_contact_channels_per_station_on_a_structure():
    """The paper's filled rotor on a contact bearing as a structure: the wall's channels per
    station (the journal in contact exactly where eps > 1, no force off the wall, friction
    braking the rotor) and the contact state per revolution (oil whip rides forward around
    the wall, as the paper model's run-up on the same bearing shows in test_contact)."""
    p = lr.presets.paper().variant("filled")
    rotor = p.replace(bearing=lr.ContactBearing(film=p.bearing))
    s = structure_of(rotor)
    ds = lr.runup(s, t_end=1.0, f0=950.0, rate=0.0, fs_out=2048.0, g=rotor.g,
                  imbalances=[Imbalance("disk", rotor.m_e * rotor.e_D)])  # fmt: skip
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    assert ds.attrs["eps_contact"][0] == pytest.approx(rotor.bearing.eps_limit)
    eps = ds["eps"].sel(station="bearing").values
    inc = ds["in_contact"].sel(station="bearing").values.astype(bool)
    assert inc.any() and np.array_equal(inc, eps > 1.0)
    assert np.all(ds["contact_force"].sel(station="bearing").values[~inc] == 0.0)
    assert np.all(ds["friction_torque"].sel(station="bearing").values[inc] < 0.0)
    states = np.bincount(ds["rev_contact"].sel(station="bearing").values, minlength=5)
    assert states[2] > 0.5 * states.sum()


def test_orbit_snapshots_per_station_and_disk_start_where_the_ramp_reaches_the_speed():
    """A snapshot at 22 Hz of the ramp 20 Hz + 100 Hz/s starts at t = (22 - 20) / 100 s, takes
    samples_per_rev points per revolution of 22 Hz, and holds the journal's and the disk's
    motion of the series there (linear interpolation of the 20 kHz series: error ~ (2 pi /
    900)^2 / 8 of the orbit); a speed the run does not reach is listed."""
    rotor = lr.presets.paper().variant("empty")
    s = structure_of(rotor)
    ds = lr.runup(s, t_end=0.2, f0=20.0, rate=100.0, g=rotor.g, fs_out=20000.0,
                  snapshot_speeds=[22.0, 80.0], snapshot_revs=2,
                  imbalances=[Imbalance("disk", rotor.m_e * rotor.e_D)])  # fmt: skip
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    assert list(ds["snapshot"].values) == [22.0]
    assert list(ds.attrs["snapshots_not_reached"]) == [80.0]
    ts = ds["snap_t"].values[0]
    assert ts.size == 2 * 64
    assert ts[0] == pytest.approx(0.02, rel=1e-9)
    np.testing.assert_allclose(np.diff(ts), 1.0 / (64 * 22.0), rtol=1e-9)
    t = ds["t"].values
    for snap, series, dim in (("snap_x", "x", "station"), ("snap_disk_y", "disk_y", "disk")):
        a = ds[snap].isel({dim: 0}).values[0]
        b = np.interp(ts, t, ds[series].isel({dim: 0}).values)
        assert np.max(np.abs(a - b)) < 1e-4 * np.ptp(b) + 1e-6 * rotor.C


def test_ring_spin_follows_its_closed_form_on_a_ramp():
    """Eq. (11b) on the ramp Omega = w0 + a t from phi_R' = w0: phi_R' = w0 + a t
    - (a / s)(1 - exp(-s t)) and phi_R = w0 t + a t^2 / 2 - (a / s)(t - (1 - exp(-s t)) / s),
    within 10 x the run's error bound (rtol |y| + atol, atol = rtol Omega_max for the spin)."""
    rotor = lr.presets.paper()
    f0, rate = 30.0, 200.0
    ds = lr.runup(rotor, t_end=0.5, f0=f0, rate=rate, fs_out=1000.0, snapshots=())
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    s = rotor.xi * rotor.L * rotor.R_R**2 / rotor.J_R
    w0, a = 2 * np.pi * f0, 2 * np.pi * rate
    t = ds["t"].values
    e = 1.0 - np.exp(-s * t)
    spin = w0 + a * t - (a / s) * e
    angle = w0 * t + 0.5 * a * t**2 - (a / s) * (t - e / s)
    rtol, atol = ds.attrs["rtol"], np.asarray(ds.attrs["atol"])
    assert np.all(np.abs(ds["phi_R_dot"].values - spin) <= 10 * (rtol * np.abs(spin) + atol[-1]))
    assert np.all(np.abs(ds["phi_R"].values - angle) <= 10 * (rtol * np.abs(angle) + atol[-2]))
    assert np.max(np.abs(spin - 2 * np.pi * ds["f_D"].values)) > 100 * atol[-1]  # it lags


def test_papers_runup_runs_on_the_structure_engine(monkeypatch):
    """One path: lr.runup of the paper's rotor integrates its structure's record on the
    structure engine; the Laval run-up problem and its time-derivative kernel are gone."""
    import importlib

    from liquidrotor import integrate
    from liquidrotor.analyses import runup as runup_module
    from liquidrotor.analyses.structure_integrator import StructureRunupParams
    from liquidrotor.model import kernels

    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("liquidrotor.analyses.runup_integrator")
    assert not hasattr(kernels, "rhs_dimensional_jac_dt")
    seen = []
    real = integrate.integrate

    def spy(p, *args):
        seen.append(p)
        return real(p, *args)

    monkeypatch.setattr(runup_module.ig, "integrate", spy)
    rotor = lr.presets.paper()
    ds = lr.runup(rotor, t_end=0.01, f0=30.0, rate=0.0, snapshots=())
    assert ds.attrs["status"] == "completed"
    assert seen and all(type(p) is StructureRunupParams for p in seen)
    p = seen[0]
    assert p.spin.size == 1 and p.codes.size == 1 and p.ddof.shape == (1, 2)
    assert len(ds.attrs["state_final"]) == 2 * 6 + 2
