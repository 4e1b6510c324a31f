"""The whirl limit cycle, the period-doubled branch and the hysteresis loop, against direct
simulation (the compiled RODAS4 run-up: another integrator, in SI units) and closed forms."""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.analyses.periodic import rotor_problem
from liquidrotor.continuation import continue_problem
from liquidrotor.continuation.shooting import shooting_residual
from liquidrotor.continuation.switching import continue_period_doubled
from model_problems import flip
from rotors import whirl_rotor


@pytest.fixture(scope="module")
def rotor():
    return whirl_rotor().variant("empty")


@pytest.fixture(scope="module")
def whirl(rotor):
    return lr.continue_whirl_cycle(rotor, 2.4, 2.9)


def _stable_part(br, w, name):
    st = br.stable
    om = br.omega[st]
    order = np.argsort(om)
    return float(np.interp(w, om[order], getattr(br, name)[st][order]))


def _period_revolutions(ds, f, revs=40):
    """Whirl period in revolutions from interpolated upward zero crossings of x_B."""
    n = int(revs * ds.attrs["fs_out"] / f)
    x = ds.runup["x_B_bar"].values[-n:]
    t = ds["t"].values[-n:]
    x = x - x.mean()
    i = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    tz = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return float((tz[-1] - tz[0]) / (tz.size - 1) * f)


def test_whirl_cycle_starts_at_the_hopf_point(rotor, whirl):
    """The first cycle is small, at the Hopf speed, with the period 2 pi / w of the critical mode;
    the subcritical branch runs down in speed to its fold."""
    st = lr.balanced_stability(rotor, 2.0, 3.5, n=8)
    first = whirl.points[0]
    assert first.param == pytest.approx(st.omega, abs=2e-3)
    assert first.period == pytest.approx(2 * math.pi / st.hopf.frequency, rel=2e-3)
    assert first.max_eps < st.eps[0] + 0.1
    assert whirl.attrs["hopf_criticality"] == "subcritical"
    (fold,) = [b for b in whirl.bifurcations if b.kind == "LP"]
    assert fold.omega < st.omega
    assert fold.omega - 1e-9 <= whirl.omega.min() < fold.omega + 0.01  # the branch turns there
    assert not whirl.points[1].stable and whirl.points[-1].stable
    ds = whirl.to_dataset()
    assert "period" in ds and ds.attrs["status"] == "completed"


@pytest.mark.parametrize("f", [430.0, 445.0])
def test_whirl_cycle_agrees_with_a_long_constant_speed_run(rotor, whirl, f):
    """A run at constant speed (imbalance 1e-4 C only to leave the unstable equilibrium) settles
    on the continued stable cycle: largest journal eccentricity and period."""
    w = rotor.omega_bar(f)
    ds = lr.runup(rotor.replace(e_D=1e-4 * rotor.C), t_end=12.0, f0=f, rate=0.0, snapshots=(),
                  fs_out=16 * f)  # fmt: skip
    assert ds.attrs["status"] == "completed"
    eps_sim = float(ds["journal_max"].values[-40:].max())
    assert eps_sim == pytest.approx(_stable_part(whirl, w, "max_eps"), rel=3e-3)
    period = _period_revolutions(ds, f) * 2 * math.pi
    assert period == pytest.approx(_stable_part(whirl, w, "period"), rel=2e-4)


def test_whirl_cycle_ends_where_its_orbit_reaches_the_wall(rotor):
    """With eps_wall = 0.8 (on the stable part, past the fold) the branch stops at the located
    "wall" event, and a long run at that speed settles on an orbit whose largest journal
    eccentricity is 0.8 (direct simulation)."""
    br = lr.continue_whirl_cycle(rotor, 2.4, 2.9, eps_wall=0.8)
    (wall,) = [b for b in br.events if b.kind == "wall"]
    assert br.status == "completed" and br.message.startswith("wall at omega_bar")
    assert br.max_eps[-2] < 0.8 <= br.max_eps[-1]  # the last step crossed it, nothing after
    assert br.stable[-1] and [b.kind for b in br.bifurcations] == ["LP", "wall"]
    f = rotor.hz(wall.omega)  # below the Hopf speed: start on the cycle, above it, then slow down
    prof = lr.SpeedProfile.piecewise_linear([0.0, 6.0, 7.0, 16.0], [445.0, 445.0, f, f])
    ds = lr.runup(rotor.replace(e_D=1e-4 * rotor.C), t_end=16.0, profile=prof, snapshots=(),
                  fs_out=16 * f)  # fmt: skip
    assert ds.attrs["status"] == "completed"
    assert float(ds["journal_max"].values[-40:].max()) == pytest.approx(0.8, rel=5e-3)


def test_fold_speed_is_the_limit_of_slow_run_down_jumps(rotor, whirl):
    """Run-downs through the fold of the whirl cycle at 8 and 2 Hz/s: the whirl collapses late
    by a drift that scales like rate^(2/3) (slow passage through a saddle-node of cycles); the
    jump speeds extrapolated to rate 0 meet the continued fold."""
    (fold,) = [b for b in whirl.bifurcations if b.kind == "LP"]
    f_fold = rotor.hz(fold.omega)
    bal = rotor.replace(e_D=1e-4 * rotor.C)
    jumps = {}
    for rate in (8.0, 2.0):
        f_hi, f_lo, hold = 430.0, f_fold - 12.0, 2.0
        t1 = (f_hi - f_lo) / rate
        prof = lr.SpeedProfile.piecewise_linear([0, hold, hold + t1], [f_hi, f_hi, f_lo])
        ds = lr.runup(bal, t_end=hold + t1, profile=prof, snapshots=(), fs_out=64.0)
        e, fr, tt = ds["disk_max"].values, ds["rev_f_D"].values, ds["rev_t"].values
        down = tt > hold
        thr = 0.5 * (e[down].max() + e[down][-20:].mean())
        jumps[rate] = float(fr[np.flatnonzero(down & (e > thr))[-1]])
    d8, d2 = f_fold - jumps[8.0], f_fold - jumps[2.0]
    assert 0 < d2 < d8
    assert d8 / d2 == pytest.approx(4 ** (2 / 3), rel=0.1)
    # f_jump(r) = f0 - K r^(2/3): extrapolate to r = 0
    K = (jumps[2.0] - jumps[8.0]) / (8 ** (2 / 3) - 2 ** (2 / 3))
    f0 = jumps[2.0] + K * 2 ** (2 / 3)
    assert f0 == pytest.approx(f_fold, abs=0.2)


def test_period_doubled_branch_of_the_closed_form_flip():
    """xi_1' = mu xi_1 - xi_1^3 in the rotating frame: the doubled orbit has amplitude sqrt(mu),
    period 4 pi, and multipliers exp(-8 pi mu), exp(-4 pi (1 + mu)), exp(-4 pi)."""
    prob = flip()
    br = continue_problem(prob, -0.3, 0.3, start=np.array([0.0, 0.0, 0.5]))
    (pd,) = [b for b in br.bifurcations if b.kind == "PD"]
    d = continue_period_doubled(prob, br, pd, -0.3, 0.3)
    assert d.status == "completed" and len(d.points) > 4
    for pt in d.points:
        mu = pt.param
        assert pt.period == pytest.approx(4 * math.pi)
        assert math.hypot(*pt.zs[0][:2]) == pytest.approx(math.sqrt(mu), abs=1e-7)
        expected = np.sort([math.exp(-8 * math.pi * mu), math.exp(-4 * math.pi * (1 + mu)),
                            math.exp(-4 * math.pi)])  # fmt: skip
        np.testing.assert_allclose(np.sort(np.abs(pt.multipliers)), expected, atol=1e-7)


def test_period_doubled_branch_of_the_rotor_starts_at_the_pd_point():
    """Equivalent-mass rotor: the doubled orbit starts at the PD point, where the period-1
    multiplier passes -1; it has twice the period (a fixed point of P^2, not of P), and it
    leaves the period-1 orbit like the square root of the distance."""
    rotor = lr.presets.paper().variant("equivalent_mass")
    br = lr.continue_periodic(rotor, 3.8, 4.0)
    pd = br.bifurcations[0]
    assert pd.kind == "PD"
    assert np.min(np.abs(pd.multipliers + 1.0)) < 1e-7
    a, b = br.points[pd.index], br.points[pd.index + 1]
    assert (np.abs(a.multipliers) > 1).sum() != (np.abs(b.multipliers) > 1).sum()
    d = lr.continue_period_doubled(rotor, br, pd, 3.8, 4.0)
    assert d.status == "completed"
    first = d.points[0]
    assert first.period == pytest.approx(4 * math.pi)
    assert abs(first.param - pd.param) < 1e-3
    prob = rotor_problem(rotor)
    gaps = []
    for pt in d.points[1:6]:
        F1 = shooting_residual(prob, pt.zs[:1], pt.param, br.nsteps, False)[0]
        F2 = shooting_residual(prob.with_periods(2), pt.zs[:1], pt.param, d.nsteps, False)[0]
        assert np.abs(F2).max() < 1e-8 < np.abs(F1).max()
        gaps.append((pt.param - pd.param, np.abs(F1).max()))
    (x1, g1), (x2, g2) = gaps[0], gaps[-1]
    assert math.log(g2 / g1) / math.log(x2 / x1) == pytest.approx(0.5, abs=0.1)


def test_hysteresis_of_the_light_imbalance_rotor(rotor, tmp_path):
    """Up and down through the onset: the simulated loop contains the predicted one (the delays
    of a finite rate widen it), the figure draws both envelopes and the branches."""
    h = lr.hysteresis(rotor, 370.0, 440.0, rate=10.0, hold=1.0)
    assert h.status == "completed"
    assert h.predicted_up is not None and h.predicted_down is not None
    assert h.jump_up is not None and h.jump_down is not None
    assert h.jump_down < h.jump_up
    assert h.jump_up >= h.predicted_up - 1.0 and h.jump_down <= h.predicted_down + 1.0
    ds = h.to_dataset()
    assert ds.attrs["jump_up_hz"] == h.jump_up
    fig = h.plot()
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any("stable" in x for x in labels) and any("unstable" in x for x in labels)
    assert any("fold" in x for x in labels)
