"""Hysteresis of a finite-element rotor: a rigid shaft with two end masses on two short journal
bearings (Friswell's D 100 mm, L 30 mm, c 0.1 mm, 0.1 Pa s), run up through its oil-whirl onset
and down again.

The evidence is independent of the run: the balanced rotor's linear stability
(``balanced_stability`` of the same structure: eigenvalues at its static equilibria, another
computation than the simulation) gives the Hopf onset and its criticality. No whirl can grow
below a supercritical onset or from a small orbit below a subcritical one, so the jump up lies
above the onset; a subcritical onset (l1 > 0) carries a large whirl below it, so the run-down
leaves the whirl below the onset. Below the onset the films are nearly linear: no jump.
"""

import math

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor.analyses import hysteresis as hysteresis_module
from liquidrotor.cli import app
from liquidrotor.structure import FilmBearingStation, Imbalance, PointMass, ShaftElement, Structure

FRISWELL = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
IMBALANCE = [Imbalance("A", 2e-6), Imbalance("B", 2e-6)]


def _rotor():
    return Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
                     point_masses=[PointMass("A", 5.0), PointMass("B", 5.0)],
                     films=[FilmBearingStation("A", **FRISWELL),
                            FilmBearingStation("B", **FRISWELL)])  # fmt: skip


def test_the_run_up_jumps_above_the_onset_and_the_run_down_leaves_the_whirl_below_it():
    s = _rotor()
    st = lr.balanced_stability(s, lr.Q_(2000, "rpm"), lr.Q_(16000, "rpm"))
    assert st.status == "onset" and st.criticality == "subcritical"
    f_on = st.onset_hz  # ~137 Hz
    h = lr.hysteresis(s, 0.65 * f_on, 1.27 * f_on, rate=10.0, hold=1.0, imbalances=IMBALANCE)
    assert h.status == "completed", h.message
    # the evidence from the run itself: the small orbit below the onset, a large whirl after
    eps = h.run["eps_max"].values
    assert eps[5:40].max() < 0.1 and eps.max() > 0.6
    assert h.jump_up is not None and h.jump_down is not None
    assert f_on < h.jump_up <= 1.27 * f_on  # a whirl grows only past the onset (slow passage)
    assert h.jump_down < f_on - 5.0  # subcritical: the whirl outlives the onset going down
    assert h.loop is not None and h.loop.f_low < f_on < h.loop.f_high
    # per station: both journals jump together (a symmetric rotor), and the result says so
    assert set(h.by_measure) == {"eps film@A", "eps film@B"}
    ds = h.to_dataset()
    # each station jumps past the onset on the way up and leaves the whirl below it going down
    assert np.all(ds["station_jump_up"].values > f_on)
    assert np.all(ds["station_jump_down"].values < f_on - 5.0)
    assert np.ptp(ds["station_jump_up"].values) < 0.02 * f_on  # a symmetric rotor: together
    assert ds["station_jump_up"].attrs["units"] == "Hz" and ds.sizes["disk"] == 0
    assert "jump up" in h.message and "eps film@A" in h.message
    fig = h.plot()
    assert fig.axes[0].get_xlabel() == "rotor speed [Hz]"
    assert len(fig.axes[0].get_lines()) >= 4  # two stations, up and down


def test_below_the_onset_there_is_no_jump_and_speeds_may_be_rpm():
    s = _rotor()
    h = lr.hysteresis(s, lr.Q_(3600, "rpm"), lr.Q_(7200, "rpm"), rate=20.0, hold=0.3,
                      imbalances=IMBALANCE)  # fmt: skip
    assert h.status == "completed"
    assert h.jump_up is None and h.jump_down is None and h.loop is None and h.jumps == []
    assert "no jump" in h.message and h.notes
    assert float(h.run["rev_f"].max()) == pytest.approx(120.0, rel=1e-3)
    assert np.isnan(h.to_dataset()["station_jump_up"].values).all()


def test_structure_options_are_checked():
    s = _rotor()
    with pytest.raises(lr.ParameterError, match="branches"):
        lr.hysteresis(s, 100.0, 110.0, branches="yes")
    with pytest.raises(lr.ParameterError, match="imbalances"):
        lr.hysteresis(lr.presets.paper().variant("empty"), 400.0, 405.0, imbalances=IMBALANCE)
    with pytest.raises(lr.ParameterError, match="f_min"):
        lr.hysteresis(s, 110.0, 100.0)
    red = lr.structure.reduce_structure(s, ["A", "B"], top_speed=1000.0)
    with pytest.raises(lr.ParameterError, match="reduction: the rotor is already a ReducedModel"):
        lr.hysteresis(red, 100.0, 110.0, reduction={})


def _interrupting(runup):
    """The run-up with a progress callback that raises KeyboardInterrupt past 0.3 s (where a
    SIGINT lands as well)."""

    def run(*args, progress=None, **kw):
        def stop(t, f):
            if t > 0.3:
                raise KeyboardInterrupt

        return runup(*args, progress=stop, **kw)

    return run


def test_ctrl_c_keeps_the_run_of_a_structure_and_the_cli_exits_130(monkeypatch, tmp_path):
    monkeypatch.setattr(hysteresis_module, "runup", _interrupting(hysteresis_module.runup))
    h = lr.hysteresis(_rotor(), 100.0, 120.0, rate=20.0, hold=0.2, imbalances=IMBALANCE)
    assert h.status == "interrupted" and "interrupted" in h.message
    assert 0.3 < h.run.attrs["t_final"] < 2.2 and h.up.sizes["revolution"] > 0
    assert h.to_dataset().attrs["hysteresis_status"] == "interrupted"
    res = CliRunner().invoke(app, ["hysteresis", "example:friswell-journal", "--f-min", "20",
                                   "--f-max", "30", "--rate", "10", "--out", str(tmp_path)])
    assert res.exit_code == 130, res.output
    with xr.open_dataset(tmp_path / "hysteresis_structure.nc") as ds:
        assert ds.attrs["hysteresis_status"] == "interrupted" and ds.attrs["t_final"] < 2.2
    assert not list(tmp_path.glob(".*.part"))


@pytest.mark.slow
def test_the_continued_branches_predict_the_jumps_of_a_slow_run(monkeypatch, tmp_path):
    """The forced orbit's NS point is the balanced Hopf onset (an independent eigenvalue
    computation) and the whirl cycle's fold lies below it (subcritical); the slow run's jumps
    lie beside them, delayed by the sweep (bounds from the onset's growth rate, below).

    Up: past the onset the whirl mode grows at sigma = a (f - f_H), a = d Re(lambda)/df of
    ``balanced_stability``; at rate r its amplitude grows by exp(a r t^2 / 2), so it reaches
    the whirl from a seed A0 after f - f_H = sqrt(2 r ln(A1 / A0) / a); with any seed above
    round-off (ln(A1/A0) < ln 1e16) that is at most ~24 Hz at 2 Hz/s. Down: the stable whirl
    exists down to the fold, so the run-down leaves it below the fold; once it has left, the
    motion decays at least at a (f_H - f_LP) (the equilibrium's rate at the fold), e-folding
    within r / (a (f_H - f_LP)) Hz; the jump's middle and the fold's bottleneck take a few
    e-folds: at most 8.
    """
    s = _rotor()
    st = lr.balanced_stability(s, lr.Q_(6000, "rpm"), lr.Q_(10000, "rpm"), n=20)
    assert st.status == "onset" and st.criticality == "subcritical"
    f_h = st.onset_hz
    f = np.asarray(st.speeds) / (2 * math.pi)
    a = float(np.gradient(np.asarray(st.growth), f)[np.argmin(abs(f - f_h))])  # 1/s per Hz
    assert a > 0
    rate = 2.0
    h = lr.hysteresis(s, 0.85 * f_h, 1.2 * f_h, rate=rate, hold=1.0, imbalances=IMBALANCE,
                      branches=True)  # fmt: skip
    assert h.status == "completed", h.message
    up, down = h.predicted
    assert up == pytest.approx(f_h, rel=1e-3)  # the forced orbit's NS: the balanced onset
    assert [b.kind for b in h.forced.bifurcations][:1] == ["NS"]
    assert down is not None and 0.8 * f_h < down < f_h - 1.0  # subcritical: the fold below
    assert h.whirl.attrs["f_hopf"] == pytest.approx(f_h, rel=1e-6)
    assert 0.0 < h.jump_up - up < math.sqrt(2 * rate * math.log(1e16) / a)
    assert 0.0 < down - h.jump_down < 8 * rate / (a * (f_h - down))
    assert h.rows()[0][1] == f"{up:.2f}" and h.rows()[1][3].startswith("fold")
    ds = h.to_dataset()
    assert ds.attrs["predicted_up_hz"] == up and ds.attrs["predicted_down_hz"] == down
    fig = h.plot()  # two stations' sweeps and both branches at each station
    labels = [ln.get_label() for ln in fig.axes[0].get_lines()]
    assert any(lb.startswith("whirl cycle") for lb in labels)
    xs = np.concatenate([ln.get_xdata() for ln in fig.axes[0].get_lines()
                         if ln.get_color() == "C3"])  # fmt: skip
    assert xs.min() == pytest.approx(down, abs=0.5)  # the whirl drawn in Hz down to its fold
    # the CLI shows the predictions and writes the branches (the run above, not run again)
    seen = {}

    def again(*args, **kw):
        seen.update(kw)
        return h

    monkeypatch.setattr(hysteresis_module, "hysteresis", again)
    res = CliRunner().invoke(app, ["hysteresis", "example:friswell-journal", "--f-min", "20",
                                   "--f-max", "30", "--branches", "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    assert seen["branches"] is True
    assert f"{up:.2f}" in res.output and f"{down:.2f}" in res.output
    assert (tmp_path / "branch_whirl_structure.nc").exists()
    assert (tmp_path / "branch_forced_structure.nc").exists()
