"""The integrator engine on model problems with exact solutions (tests/integrate_problems.py).

Checked against closed forms, not against the code's own output: the convergence order of each
tableau (4 for RODAS4, 5 for Rodas5P: the order conditions of the coefficients), the dense
output, L-stability on Prothero-Robinson's stiff problem, the event time against the exact
crossing, the envelope against the exact extrema, output streams and channels against the exact
solution, and both step-size controllers against the requested tolerance.
"""

import math

import numpy as np
import pytest

from integrate_problems import exact, mechanical, prothero_robinson
from liquidrotor import integrate as ig
from liquidrotor.errors import ParameterError


def _observers(t0=(), dt=(), n=(), width=3, level=1e300, n_periods=8, per_period=16.0):
    return ig.Observers(ig.Sampling(per_period, 64), ig.ThresholdEvent(level, 60),
                        ig.envelope(n_periods, 2), ig.streams(t0, dt, n, width))  # fmt: skip


def _solve(p, method_cls, t_end, *, rtol=1e-8, fixed=None, kind="predictive", obs=None):
    """Integrate problem p from its exact state at 0; ``fixed`` = number of equal steps."""
    tab = method_cls.tableau()
    y0 = exact(p, 0.0).ravel()
    if fixed:
        h = t_end / fixed
        ctl = ig.controller(kind, tab.expo, h_max=h)
        tol = ig.Tolerances(1.0, np.full(y0.size, 1e6))  # every step accepted
        h0 = h
    else:
        ctl = ig.controller(kind, tab.expo)
        tol = ig.Tolerances(rtol, np.full(y0.size, rtol))
        h0 = 1e-4
    method = ig.Method(tab, ctl, tol)
    run = ig.new_run(y0, h0, p.nd, method)
    obs = obs or _observers(width=y0.size + (1 if p.kind == 0 else 0))
    status = ig.integrate(p, method, run, obs, t_end, t_end)
    return status, run, obs


@pytest.mark.parametrize(("method", "order"), [(ig.Rodas4, 4), (ig.Rodas5P, 5)])
def test_convergence_order_of_each_tableau(method, order):
    p = mechanical()
    errs = []
    for n in (32, 64, 128):
        status, run, _ = _solve(p, method, 2.0, fixed=n)
        assert status == ig.DONE and run.stats[0] == n and run.stats[1] == 0
        errs.append(np.abs(run.y - exact(p, 2.0)).max())
    observed = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(observed > order - 0.4), observed


def test_l_stable_and_exact_time_derivative_on_a_stiff_problem():
    """Prothero-Robinson with lam = -1e6: ten steps of h = 0.1 (h lam = -1e5) stay on g(t)."""
    p = prothero_robinson(-1e6)
    for method in (ig.Rodas4, ig.Rodas5P):
        status, run, _ = _solve(p, method, 1.0, fixed=10)
        assert status == ig.DONE
        assert abs(run.y[0] - math.cos(1.0)) < 1e-7, method


def test_dense_output_streams_and_channels_match_the_exact_solution():
    p = mechanical()
    obs = _observers(t0=(0.0, 1.0), dt=(0.01, 0.003), n=(301, 50), width=4)
    status, _, obs = _solve(p, ig.Rodas5P, 3.0, rtol=1e-9, obs=obs)
    assert status == ig.DONE
    st = obs.streams
    assert list(st.next) == [301, 50]
    t = st.tbuf
    np.testing.assert_allclose(t[:301], np.arange(301) * 0.01, rtol=0, atol=1e-12)
    np.testing.assert_allclose(t[301:], 1.0 + np.arange(50) * 0.003, rtol=0, atol=1e-12)
    ex = exact(p, t)
    assert np.abs(st.buf[:, :3] - ex.T).max() < 1e-6  # dense output between the steps
    energy = 0.5 * ex[1] ** 2 + 0.5 * p.w**2 * ex[0] ** 2
    assert np.abs(st.buf[:, 3] - energy).max() < 1e-6  # the problem's output channel


def test_event_is_located_at_the_exact_crossing():
    """q = sin t + cos(2t)/2 (0.5 at t = 0, 0.75 at pi/6) first reaches 0.7 at that root."""
    p = mechanical()
    obs = _observers(level=0.7)
    status, run, _ = _solve(p, ig.Rodas4, 5.0, rtol=1e-9, obs=obs)
    assert status == ig.EVENT
    from scipy.optimize import brentq

    t_star = brentq(lambda s: math.sin(s) + 0.5 * math.cos(2 * s) - 0.7, 0.0, math.pi / 6)
    assert run.clock[0] == pytest.approx(t_star, abs=1e-7)
    assert run.y[0] == pytest.approx(0.7, abs=1e-7)


def test_envelope_per_period_holds_the_extrema_of_the_exact_solution():
    p = mechanical()
    obs = _observers(per_period=256.0, n_periods=4)
    status, _, obs = _solve(p, ig.Rodas5P, 4 * math.pi, rtol=1e-9, obs=obs)
    assert status == ig.DONE
    n = ig.close_envelope(obs.envelope)
    assert n == 3  # periods 0 and 1 complete, the last one opened at t = 4 pi
    env = obs.envelope
    assert list(env.period[:2]) == [0, 1]
    for k in range(2):
        ts = np.linspace(2 * math.pi * k, 2 * math.pi * (k + 1), 20001)
        q = np.abs(exact(p, ts)[0])
        # probes every <= 2 pi / 256: the sampled max is off by O(spacing^2), the min of |q|
        # (a kink at q = 0, |q'| <= 2) by at most half a spacing times 2
        assert env.vals[k, 0] == pytest.approx(q.max(), abs=3e-4)
        assert q.min() <= env.vals[k, 1] <= q.min() + 2 * math.pi / 256
        # a measure below zero all the period (q - 3 < 0): its max is not clipped at 0
        s = exact(p, ts)[0] - 3.0
        assert env.vals[k, 2] == pytest.approx(s.max(), abs=3e-4)
        assert env.vals[k, 3] == pytest.approx(s.min(), abs=3e-4)
        assert env.t[k] == pytest.approx(2 * math.pi * (k + 1), abs=0.05)


@pytest.mark.parametrize("kind", ["predictive", "pi"])
def test_both_controllers_meet_the_tolerance(kind):
    p = mechanical()
    for rtol in (1e-5, 1e-8):
        status, run, _ = _solve(p, ig.Rodas4, 5.0, rtol=rtol, kind=kind)
        assert status == ig.DONE
        err = np.abs(run.y - exact(p, 5.0)).max()
        assert err < 50 * rtol, (kind, rtol, err)
    assert run.stats[0] < 2000


def test_a_method_is_one_tableau_class():
    class Broken(ig.RosenbrockMethod):
        order, error_order, gamma = 1, 0, 1.0
        A = ((0.0, 1.0), (0.0, 0.0))  # not strictly lower triangular
        C = ((0.0, 0.0), (0.0, 0.0))
        c, d, H = (0.0, 1.0), (1.0, 0.0), ((0.0, 0.0),)

    with pytest.raises(ValueError, match="strictly lower"):
        Broken.tableau()
    assert ig.method_named("RODAS4") is ig.Rodas4
    with pytest.raises(ValueError, match="rodas5p"):
        ig.method_named("rodas9")
    with pytest.raises(ValueError, match="controller"):
        ig.controller("bang-bang")
    import liquidrotor as lr

    with pytest.raises(ValueError, match="unknown integrator method"):
        lr.RunupOptions(method="euler")
    with pytest.raises(ParameterError, match="controller"):
        lr.RunupOptions(controller="x")
