"""Run-ups of finite-element rotors with nonlinear film stations (analyses.structure_runup).

References are independent of the compiled problem: the same equations written here in numpy
(M^-1 (f - C v - Omega G v - K q) with the films' forces from FilmBearingStation.force) and
integrated by scipy's Radau at rtol 1e-10; finite differences of the compiled right-hand side;
the oil-whirl onset of the linearised rotor (structure.stability_margin) against the spectrum
of the simulated journal motion.
"""

import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import liquidrotor as lr
from liquidrotor.analyses.runup import RunupOptions
from liquidrotor.analyses.structure_integrator import StructureRunupParams
from liquidrotor.analyses.structure_runup import RunupModel, _setup
from liquidrotor.errors import ParameterError
from liquidrotor.integrate.driver import engine_for
from liquidrotor.model.profiles import SpeedProfile
from liquidrotor.structure import (
    STEEL,
    Disk,
    FilmBearingStation,
    Imbalance,
    PointMass,
    ShaftElement,
    Structure,
    gravity_load,
    stability_margin,
)
from structure_checks import check_jacobian_and_time_derivative

FRISWELL = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)


def _fe_rotor(n=2):
    """A 0.6 m shaft of d 60 mm in n elements with a disk at mid-span on two short bearings."""
    nodes = {f"n{i}": 0.6 * i / n for i in range(n + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.06) for i in range(n)]
    return Structure(nodes, shaft, disks=[Disk(f"n{n // 2}", m=15.0, Id=0.05, Ip=0.1)],
                     films=[FilmBearingStation("n0", **FRISWELL),
                            FilmBearingStation(f"n{n}", **FRISWELL)])  # fmt: skip


def _whirl_rotor():
    return Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
                     point_masses=[PointMass("A", 5.0), PointMass("B", 5.0)],
                     films=[FilmBearingStation("A", **FRISWELL),
                            FilmBearingStation("B", **FRISWELL)])  # fmt: skip


def _params(s, prof, imbalances):
    model = RunupModel.from_structure(s, float(prof.omega(0.0)))
    return _setup(s, model, prof, RunupOptions(), 1.0, float(prof.omega(1.0)), imbalances)


def test_jacobian_and_time_derivative_match_finite_differences():
    s = _fe_rotor(2)
    prof = SpeedProfile.ramp(30.0, 40.0)
    setup = _params(s, prof, [Imbalance("n1", 1e-4, 0.3)])
    p = setup.params
    n = s.n_dof
    rng = np.random.default_rng(1)
    q = rng.normal(size=n) * 1e-5
    jx = [s.dof_index("n0.x"), s.dof_index("n2.x")]
    for i in jx:  # journals at eps ~ 0.5, moving
        q[i], q[i + 1] = 4e-5, 3e-5
    z = np.concatenate([q, rng.normal(size=n) * 1e-3])
    check_jacobian_and_time_derivative(p, 0.37, z)


def _reference(s, prof, imbalances, y0, t_eval):
    """The same equations in numpy, integrated by scipy's LSODA at rtol 1e-10 (its Radau took
    ~2 min here for the same check)."""
    m = s.matrices(0.0)
    Minv = np.linalg.inv(m.M)
    fg = gravity_load(s)
    films = [(st, s.dof_index(f"{st.node}.x")) for st in s.films]
    imbs = [(im, s.dof_index(f"{im.node}.x")) for im in imbalances]
    n = s.n_dof

    def f(t, y):
        q, v = y[:n], y[n:]
        phi, om, al = float(prof.phi(t)), float(prof.omega(t)), float(prof.alpha(t))
        F = fg - m.C @ v - om * (m.G @ v) - m.K @ q
        for st, i in films:
            F[i : i + 2] += st.force(q[i], q[i + 1], v[i], v[i + 1], speed=om)
        for im, i in imbs:
            a = phi + im.phase
            F[i] += im.me * (om**2 * math.cos(a) + al * math.sin(a))
            F[i + 1] += im.me * (om**2 * math.sin(a) - al * math.cos(a))
        return np.concatenate([v, Minv @ F])

    sol = solve_ivp(f, (0.0, t_eval[-1]), y0, method="LSODA", rtol=1e-10,
                    atol=1e-14, t_eval=t_eval)  # fmt: skip
    assert sol.success
    return sol.y


def test_short_runup_agrees_with_scipy_on_the_same_equations():
    s = _fe_rotor(2)
    imb = [Imbalance("n1", 2e-4, 0.7)]
    ds = lr.runup(s, t_end=0.08, f0=25.0, rate=100.0, rtol=1e-8, imbalances=imb, fs_out=2000.0)
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    assert ds.attrs["start"] == "equilibrium"
    n = s.n_dof
    y0 = np.concatenate([lr.structure.equilibrium(s, 2 * math.pi * 25.0).q, np.zeros(n)])
    tt = ds.t.values
    ref = _reference(s, SpeedProfile.ramp(25.0, 100.0), imb, y0, tt)
    for k, st in enumerate(s.films):
        i = s.dof_index(f"{st.node}.x")
        for ax, name in enumerate(("x", "y")):
            got = ds[name].isel(station=k).values
            want = ref[i + ax]
            amp = np.ptp(want) + 1e-3 * FRISWELL["C"]
            assert np.max(np.abs(got - want)) < 1e-4 * amp + 1e-10, (st.tag, name)
    i = s.dof_index("n1.x")
    np.testing.assert_allclose(ds["disk_x"].sel(disk="n1").values, ref[i],
                               atol=1e-4 * np.ptp(ref[i]) + 1e-10)  # fmt: skip
    # the observers' per-revolution envelope holds the series' extremes
    assert ds["eps_max"].sizes["station"] == 2 and ds.revolution.size >= 2
    assert float(ds["eps_max"].max()) >= float(ds["eps"].max()) - 1e-9
    np.testing.assert_allclose(ds["h_min"], FRISWELL["C"] * (1 - ds["eps"]))


def _peak_ratio(ds, t0, t1, station="film@A"):
    t = ds.t.values
    m = (t >= t0) & (t <= t1)
    x = ds["x"].sel(station=station).values[m]
    x = x - x.mean()
    sp = np.abs(np.fft.rfft(x * np.hanning(x.size)))
    fr = np.fft.rfftfreq(x.size, t[1] - t[0])
    f_mean = float(ds["f"].values[m].mean())
    return fr[np.argmax(sp)] / f_mean, sp, fr / f_mean


def test_runup_through_the_oil_whirl_onset_shows_half_frequency_whirl():
    s = _whirl_rotor()
    sm = stability_margin(s, lr.Q_([2000, 8000, 16000], "rpm"))
    assert sm.status == "onset"
    f_on = sm.onset / (2 * math.pi)
    imb = [Imbalance("A", 2e-5), Imbalance("B", 2e-5)]
    t_end = 3.0
    ds = lr.runup(s, t_end=t_end, f0=0.6 * f_on, rate=0.3 * f_on, imbalances=imb, fs_out=2048.0)
    t_last = float(ds.t.values[-1])
    assert ds.attrs["status"] in ("completed", "film_limit", "contact"), ds.attrs["message"]
    # below the onset (first second, 0.6-0.9 of it): synchronous
    r_lo, sp_lo, fr_lo = _peak_ratio(ds, 0.0, 1.0)
    assert r_lo == pytest.approx(1.0, abs=0.05)
    half = (fr_lo > 0.4) & (fr_lo < 0.6)
    assert sp_lo[half].max() < 0.05 * sp_lo.max()
    # above it (last second): a subsynchronous whirl near 0.5x dominates
    assert float(ds["f"].values[-1]) > 1.2 * f_on
    r_hi, _, _ = _peak_ratio(ds, t_last - 1.0, t_last)
    assert 0.4 < r_hi < 0.6


def test_coupled_rigid_station_and_bad_imbalance_are_refused():
    """A rigid station pins its journal only where the mass matrix couples it to nothing: a
    shaft element's consistent mass couples its end node to the other one."""
    s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
                  films=[FilmBearingStation("A", **FRISWELL),
                         FilmBearingStation("B", **{**FRISWELL, "model": lr.RigidBearing()})])
    with pytest.raises(ParameterError, match=r"station 'film@B'.*coupled by the mass matrix"):
        lr.runup(s, t_end=0.01, f0=20.0, rate=0.0)
    s = _whirl_rotor()
    with pytest.raises(ParameterError, match="imbalances\\[0\\]: node 'C'"):
        lr.runup(s, t_end=0.01, f0=20.0, rate=0.0, imbalances=[Imbalance("C", 1e-4)])
    with pytest.raises(ParameterError, match="state0"):
        lr.runup(s, t_end=0.01, f0=20.0, rate=0.0, state0=[0.0] * 3)


def _friswell_shaft_rotor(n=20):
    """Friswell et al.'s 1.5 m, 50 mm steel shaft (Example 5.9.1) in n elements with their
    0.35 m disk at mid-span on their short bearings at the ends (each carries half the weight)."""
    nodes = {f"n{i}": 1.5 * i / n for i in range(n + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(n)]
    return Structure(nodes, shaft, disks=[Disk.from_geometry(f"n{n // 2}", STEEL, 0.07, 0.05,
                                                             0.35)],
                     films=[FilmBearingStation("n0", **FRISWELL),
                            FilmBearingStation(f"n{n}", **FRISWELL)])  # fmt: skip


def test_reduced_runup_agrees_with_the_unreduced_one():
    """A Craig-Bampton run-up (cut-off 3 x the top speed, the journals and the disk in the
    boundary with their translations) against the unreduced 168-state run over a span.

    Tolerance: each run keeps its local error to rtol |q| + atol with atol = rtol C
    (1e-10 m at rtol 1e-6), which accumulates over the span (10x allowed); the truncation of
    the fixed-interface modes changes the response by about the relative eigenvalue error of
    the retained range (the reduction's own report, ``reduction_max_error``, with the films
    linearised at the start) times the response: |reduced - full| <= 10 (rtol C +
    max_error max|q|).
    """
    s = _friswell_shaft_rotor(20)
    kw = dict(t_end=0.05, f0=50.0, rate=1000.0, rtol=1e-6, fs_out=4000.0,
              imbalances=[Imbalance("n10", 2e-4)])  # fmt: skip
    full = lr.runup(s, **kw)
    eng = engine_for(StructureRunupParams)
    n_sig = len(eng.signatures)
    red = lr.runup(s, reduction=dict(boundary="translations"), **kw)
    # one compiled engine for both: the records have the same types and layouts
    assert len(eng.signatures) == n_sig
    for ds in (full, red):
        assert ds.attrs["status"] == "completed", ds.attrs["message"]
    assert full.attrs["reduction"] == "none" and full.attrs["states_reduced"] == 168
    assert red.attrs["reduction"] == "craig-bampton"
    top = 2 * math.pi * 100.0
    assert red.attrs["cutoff"] == pytest.approx(3 * top)
    # the pinned-pinned half-span modes at 133 and 280 Hz lie below the 300 Hz cut-off
    assert red.attrs["n_modes"] == 4 and red.attrs["states_reduced"] == 2 * (6 + 4)
    err = red.attrs["reduction_max_error"]
    assert 0.0 < err < 1e-3, red.attrs["reduction_report"]
    np.testing.assert_array_equal(red.t.values, full.t.values)
    for name in ("x", "y", "disk_x", "disk_y"):
        a, b = full[name].values, red[name].values
        tol = 10 * (1e-6 * FRISWELL["C"] + err * np.abs(a).max())
        assert np.max(np.abs(b - a)) <= tol, name
        assert np.max(np.abs(b - a)) <= 1e-3 * np.ptp(a), name  # and small against the motion
    # (the per-revolution envelopes are sampled at each run's own steps: not compared)


def test_reduction_keeps_the_stations_physical():
    """The film stations' nodes are boundary whatever nodes are named; a reduced model without
    them (one whose boundary was cut by hand) is refused by station and node."""
    s = _friswell_shaft_rotor(4)
    red = lr.structure.reduce_structure(s, ["n2"], n_modes=2)
    for st in s.films:
        assert f"{st.node}.x" in red.boundary and f"{st.node}.y" in red.boundary
    model = RunupModel.from_reduced(red)
    assert set(model.node_dofs) >= {st.node for st in s.films}
    cut = dataclasses.replace(red, boundary=tuple(d for d in red.boundary
                                                  if not d.startswith("n0.")))  # fmt: skip
    with pytest.raises(ParameterError, match="station 'film@n0': node 'n0' is not a boundary"):
        RunupModel.from_reduced(cut)
    with pytest.raises(ParameterError, match="not both"):
        lr.runup(s, t_end=0.01, f0=20.0, rate=0.0, model=RunupModel.from_structure(s),
                 reduction={})  # fmt: skip
    with pytest.raises(ParameterError, match="unknown keyword 'modes'"):
        lr.runup(s, t_end=0.01, f0=20.0, rate=0.0, reduction={"modes": 3})


def test_station_views_draw_one_line_per_station_with_speeds_in_hz():
    from liquidrotor.plots import plot_station_envelopes, plot_station_orbit

    s = _whirl_rotor()
    ds = lr.runup(s, t_end=0.1, f0=25.0, rate=100.0, imbalances=[Imbalance("A", 2e-5)])
    ax = plot_station_envelopes(ds).axes[0]
    assert [ln.get_label().split()[0] for ln in ax.lines] == ["film@A", "film@B"]
    assert "[Hz]" in ax.get_xlabel()
    assert len(plot_station_envelopes(ds, stations="film@B").axes[0].lines) == 1
    ax = plot_station_orbit(ds, "film@A", revs=2).axes[0]
    assert "Hz" in ax.get_title() and ax.get_xlabel() == "y [µm]"
    # the orbit drawn is the last two revolutions of the journal, in µm
    line = next(ln for ln in ax.lines if ln.get_label().startswith("journal"))
    phi = ds["phi"].values
    keep = phi >= phi[-1] - 4 * math.pi
    np.testing.assert_allclose(line.get_xdata(), 1e6 * ds["y"].sel(station="film@A")[keep])
    with pytest.raises(ParameterError, match="neither a station"):
        plot_station_orbit(ds, "film@C")
    with pytest.raises(ParameterError, match="not a station"):
        plot_station_envelopes(ds, stations=["film@A", "C"])
