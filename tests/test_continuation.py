"""Continuation, detection and location of bifurcations: known answers, and the rotor."""

import math
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

import liquidrotor as lr
from liquidrotor import presets
from liquidrotor.analyses.branches import rotor_problem2
from liquidrotor.continuation import (
    Classified,
    Continuation,
    ContinuationOptions,
    ContinuationProblem,
    Evaluation,
    Event,
    ShootingError,
    bialternate,
    continue_bifurcation_curve,
    continue_problem,
)
from model_problems import flip, fold, oscillator, saddle, torus
from rotors import whirl_rotor


def test_bialternate_product_eigenvalues():
    rng = np.random.default_rng(0)
    A = rng.normal(size=(5, 5))
    mu = np.linalg.eigvals(A)
    pairs = np.array([mu[i] * mu[j] for i in range(5) for j in range(i)])
    got = np.linalg.eigvals(bialternate(A))
    for p in pairs:
        assert np.min(np.abs(got - p)) < 1e-9


def test_neimark_sacker_located_on_known_problem():
    br = continue_problem(torus(0.3), -0.5, 0.5, start=np.array([0.25, 0.0, 0.0, 0.0]))
    ns = [b for b in br.bifurcations if b.kind == "NS"]
    assert len(ns) == 1
    assert abs(ns[0].param) < 1e-8
    assert ns[0].frequency_ratio == pytest.approx(0.3, abs=1e-6)
    assert ns[0].matcont == "NS"  # a true NS point: MATCONT's label is ours
    assert br.status == "completed"
    # stability changes at the NS point
    assert br.stable[br.param < -1e-3].all() and not br.stable[br.param > 1e-3].any()


def test_neutral_saddle_is_not_a_neimark_sacker_point():
    """Multipliers exp(2 pi mu), exp(2 pi (mu - 1)), exp(-2 pi): a real pair with product 1 at
    mu = 1/2 (closed form). det(M (.) M - I) vanishes there; it is no NS point, but MATCONT's
    cycle test function is the same and labels it "NS"."""
    br = continue_problem(saddle(), 0.1, 0.9, start=np.array([0.0, 0.0, 0.5]))
    assert not [b for b in br.bifurcations if b.kind == "NS"]
    assert len(br.neutral_saddles) == 1 and abs(br.neutral_saddles[0].param - 0.5) < 1e-8
    assert [
        b.kind for b in br.bifurcations
    ] == []  # the LP test function of u' = mu u vanishes at 0
    (ns,) = br.neutral_saddles
    assert np.abs(ns.multipliers.imag).max() < 1e-12
    mu = np.sort(ns.multipliers.real)[::-1]
    np.testing.assert_allclose(mu, np.exp([math.pi, -math.pi, -2 * math.pi]), rtol=1e-6)
    assert ns.kind == "neutral_saddle" and ns.matcont == "NS"
    ds = br.to_dataset()
    assert list(ds["bif_kind"].values) == ["neutral_saddle"]
    assert list(ds["bif_matcont"].values) == ["NS"]


def test_report_table_gives_our_label_and_matcont_s_for_every_kind():
    """The reproduction report's special-point table (studies.report_text.special_points) on
    branches with known points (closed forms): a period doubling at mu = 0 ("PD", MATCONT
    "PD"), a fold at lam = 0 ("LP", "LPC") and, on the fold's unstable half x = -sqrt(lam), a
    neutral saddle ("neutral_saddle", MATCONT "NS") where its multiplier exp(4 pi sqrt(lam))
    times that of y' = -y, exp(-2 pi), is 1: lam = 1/4."""
    from types import SimpleNamespace

    from liquidrotor.studies.report_text import special_points

    branches = {
        "flip": continue_problem(flip(), -0.3, 0.3, start=np.array([0.0, 0.0, 0.5])),
        "fold": continue_problem(fold(), -0.5, 1.0, start=np.array([1.0, 0.5]), direction=-1),
    }
    lines = special_points(SimpleNamespace(branches=branches))
    head = next(line for line in lines if line.startswith("| variant"))
    cols = [c.strip() for c in head.strip("|").split("|")]
    assert cols[:4] == ["variant", "omega_bar", "ours", "MATCONT"]
    rows = [[c.strip() for c in line.strip("|").split("|")] for line in lines
            if line.startswith("| ") and not line.startswith("| variant")]  # fmt: skip
    got = {(r[0], r[2], r[3]): float(r[1]) for r in rows}
    assert set(got) == {("flip", "PD", "PD"), ("fold", "LP", "LPC"),
                        ("fold", "neutral_saddle", "NS")}  # fmt: skip
    assert got["fold", "neutral_saddle", "NS"] == pytest.approx(0.25, abs=1e-4)
    assert got["flip", "PD", "PD"] == pytest.approx(0.0, abs=1e-4)
    assert got["fold", "LP", "LPC"] == pytest.approx(0.0, abs=1e-4)


def test_period_doubling_located_on_known_problem():
    br = continue_problem(flip(), -0.3, 0.3, start=np.array([0.0, 0.0, 0.5]))
    pd = [b for b in br.bifurcations if b.kind == "PD"]
    assert len(pd) == 1 and abs(pd[0].param) < 1e-8
    assert np.min(np.abs(pd[0].multipliers + 1.0)) < 1e-7


def test_fold_is_passed_and_located():
    br = continue_problem(fold(), -0.5, 1.0, start=np.array([1.0, 0.5]), direction=-1)
    lp = [b for b in br.bifurcations if b.kind == "LP"]
    assert len(lp) == 1 and abs(lp[0].param) < 1e-8
    x = np.array([q.zs[0][0] for q in br.points])
    assert x.max() > 0.9 and x.min() < -0.9  # both halves of the branch were traced
    assert br.status == "completed"


class LeadingRadius(Event):
    """A kind written here as one object: the leading multiplier crosses the radius r < 1."""

    def __init__(self, r: float) -> None:
        self.r = r
        self.name = f"radius {r:g}"

    def test(self, point) -> float:
        return float(np.abs(point.multipliers).max()) - self.r

    def classify(self, point) -> Classified:
        return Classified(self.name)


def test_a_new_kind_written_as_one_object_is_detected_and_located():
    """x'' + 2 zeta w0 x' + w0^2 x = F cos(tau): |mu| = exp(-2 pi zeta w0), so the leading
    multiplier crosses r at w0 = -ln(r) / (2 pi zeta) (closed form)."""
    zeta, r = 0.05, 0.5
    opts = ContinuationOptions(detect=("LP", "PD", "NS", LeadingRadius(r)), nsteps=2000)
    br = continue_problem(oscillator(zeta), 1.5, 3.0, start=np.zeros(2), options=opts)
    hits = [b for b in br.bifurcations if b.kind == f"radius {r:g}"]
    assert len(hits) == 1 and br.status == "completed"
    assert hits[0].param == pytest.approx(-math.log(r) / (2 * math.pi * zeta), abs=1e-8)
    assert np.abs(hits[0].multipliers).max() == pytest.approx(r, abs=1e-10)
    assert [b.kind for b in br.bifurcations] == [f"radius {r:g}"]  # nothing else on the way
    ds = br.to_dataset()
    assert list(ds["bif_kind"].values) == [f"radius {r:g}"]


def test_options_are_frozen_and_validated():
    o = ContinuationOptions()
    with pytest.raises(lr.ParameterError, match="ds_min <= ds <= ds_max"):
        o.replace(ds=1.0)
    with pytest.raises(lr.ParameterError, match="unknown continuation options"):
        o.replace(step=0.1)
    with pytest.raises(lr.ParameterError, match="unknown kind"):
        ContinuationOptions(detect=("LP", "Hopf"))
    with pytest.raises(lr.ParameterError, match="corrector"):
        ContinuationOptions(corrector="broyden")
    with pytest.raises(AttributeError):
        o.ds = 0.2


def test_hopf_point_is_small_imbalance_limit_of_first_ns():
    q = whirl_rotor().variant("empty").to_dimensionless()
    hopf = lr.balanced_stability(q, 2.0, 3.2, n=13)
    errs = []
    for rho in (1e-2, 1e-3):
        br = lr.continue_periodic(q.replace(rho=rho), 2.0, 3.2)
        first = br.bifurcations[0]
        assert first.kind == "NS"
        errs.append(abs(first.omega - hopf.omega))
        assert first.frequency_ratio == pytest.approx(hopf.whirl_ratio, abs=2e-3)
    assert errs[1] < errs[0] / 10 and errs[1] < 1e-4


def test_rotor_branch_results_netcdf_and_plot(tmp_path):
    p = whirl_rotor()
    br = lr.continue_periodic(p.variant("empty"), 2.0, 4.0)
    assert br.status == "completed" and br.points[0].stable
    assert br.bifurcations and br.bifurcations[0].kind in ("NS", "PD", "LP")
    kinds = [b.kind for b in br.bifurcations]
    oms = [b.omega for b in br.bifurcations]
    assert oms == sorted(oms) and set(kinds) <= {"NS", "PD", "LP"}
    ds = br.to_dataset()
    lr.io.write_netcdf(ds, tmp_path / "b.nc")
    back = xr.open_dataset(tmp_path / "b.nc")
    assert back.attrs["status"] == "completed" and back.sizes["point"] == len(br.points)
    back.close()
    fig = br.plot()
    assert fig.axes[0].lines


def test_failures_end_the_branch_with_a_message_and_keep_points():
    q = presets.paper().variant("empty").to_dimensionless()
    br = lr.continue_periodic(q, 2.0, 4.0, newton_max_iter=2, ds=0.25, ds_max=0.25, ds_min=0.1)
    assert br.status == "failed"
    assert "step size collapsed" in br.message and "omega_bar = 2" in br.message
    assert len(br.points) >= 1
    br = lr.continue_periodic(q, 2.0, 4.0, newton_max_iter=1)
    assert br.status == "failed" and "could not start the branch at omega_bar = 2" in br.message
    with pytest.raises(ValueError, match="hi > lo"):
        lr.continue_periodic(q, 4.0, 2.0)
    with pytest.raises(ValueError, match="unknown continuation parameter"):
        lr.continue_periodic(q, 1.0, 2.0, parameter="viscosity", omega_bar=3.0)


def test_continuation_in_another_parameter():
    q = presets.paper().variant("empty").to_dimensionless().replace(rho=1e-3)
    br = lr.continue_periodic(q, 0.5 * q.sigma, 2.0 * q.sigma, parameter="sigma", omega_bar=2.3)
    assert br.parameter == "sigma" and np.allclose(br.omega, 2.3)
    assert br.status == "completed", br.message
    assert br.points[-1].param == pytest.approx(2.0 * q.sigma, rel=1e-6)


def test_ns_curve_passes_through_one_parameter_ns_points():
    q = whirl_rotor().variant("empty").to_dimensionless().replace(rho=1e-3)
    br = lr.continue_periodic(q, 2.0, 3.2)
    ns = br.bifurcations[0]
    box = (2.0, 3.2, q.sigma / 2, q.sigma * 2)
    curve = continue_bifurcation_curve(rotor_problem2(q), ns, q.sigma, box, nsteps=br.nsteps)
    l1, l2, th = curve.arrays()
    assert l1[0] == pytest.approx(ns.omega, abs=1e-7) and l2[0] == pytest.approx(q.sigma)
    assert l2.max() > 1.9 * q.sigma * 0.99 or "left the box" in curve.message
    s2 = 1.5 * q.sigma
    other = lr.continue_periodic(q.replace(sigma=s2), 2.0, 3.2).bifurcations[0]
    order = np.argsort(l2)
    assert np.interp(s2, l2[order], l1[order]) == pytest.approx(other.omega, abs=2e-5)
    assert np.all((th > 0) & (th < math.pi))


@pytest.mark.parametrize(
    ("rhs_name", "start", "lo", "hi", "kind", "curve"),
    [
        ("flip2_rhs", [0.0, 0.0, 0.5], -0.3, 0.8, "PD", lambda c: c * c),
        ("fold2_rhs", [1.0, 0.5], -0.5, 1.5, "LP", lambda c: c),
    ],
)
def test_pd_and_fold_curves_follow_the_closed_form(rhs_name, start, lo, hi, kind, curve):
    import model_problems as mp
    from liquidrotor.continuation import ForcedProblem, TwoParameterProblem

    rhs = getattr(mp, rhs_name)
    c0 = 0.3
    one = ForcedProblem(rhs, len(start), lambda lam: (lam, c0), "mu")
    direction = -1 if kind == "LP" else 1
    # past the fold the unstable branch creeps (1900 points to mu = 1.5); the fold is point 17
    br = continue_problem(one, lo, hi, start=np.array(start), direction=direction, max_points=60)
    bif = next(b for b in br.bifurcations if b.kind == kind)
    assert bif.param == pytest.approx(curve(c0), abs=1e-8)
    two = TwoParameterProblem(rhs, len(start), lambda lam, c: (lam, c), ("mu", "c"), (0, 1, 0, 1))
    res = continue_bifurcation_curve(two, bif, c0, (lo, hi, 0.0, 0.8), nsteps=br.nsteps)
    l1, l2, _ = res.arrays()
    assert len(l1) > 5 and l2.max() > 0.6
    np.testing.assert_allclose(l1, curve(l2), atol=1e-7)


def _unstable_count(pt):
    return int(np.sum(np.abs(pt.multipliers) > 1.0))


@pytest.mark.parametrize("rho", [1e-3, 1e-2])
def test_every_change_of_stability_is_reported(rho):
    """At the 1:2 resonance two PD points can fall into one step (their det(M + I) sign changes
    cancel); the detection refines such steps. Independent reference: the balanced rotor's Hopf
    point, which the first bifurcation approaches for a small imbalance."""
    q = presets.paper().variant("empty").to_dimensionless().replace(rho=rho)
    hopf = lr.balanced_stability(q, 2.0, 3.2, n=13).omega
    br = lr.continue_periodic(q, 2.0, 3.2)
    assert br.bifurcations, "a loss of stability went unreported"
    assert abs(br.bifurcations[0].omega - hopf) < 0.06
    for a, b in zip(br.points[:-1], br.points[1:], strict=True):
        if _unstable_count(a) != _unstable_count(b):
            lo, hi = sorted((a.param, b.param))
            assert any(lo <= x.param <= hi for x in br.bifurcations), (a.param, b.param)


class _BadJacobian(ContinuationProblem):
    """The curve G(X) = x - lam^2 + 0.01 [lam > 1/2] = 0, X = (x, lam), whose Jacobian is
    reported 1e12 times too large for lam > 1/2: there Newton's steps are tiny (its step
    criterion |dX| < tol holds at once) while the residual stays near 0.01."""

    bounds = ((1, -1.0, 1.0),)

    def evaluate(self, X, jacobian=True):
        x, lam = X
        bad = lam > 0.5
        J = np.array([[1.0, -2.0 * lam]]) * (1e12 if bad else 1.0)
        return Evaluation(np.array([x - lam * lam + 0.01 * bad]), J if jacobian else None)

    def point(self, X, ev, tangent, iterations):
        return SimpleNamespace(X=X.copy(), tangent=tangent, residual=float(abs(ev.G[0])))

    def describe(self, X):
        return f"lam = {X[1]:.6g}"


def test_corrector_does_not_accept_a_tiny_step_that_leaves_a_residual(monkeypatch):
    """Past lam = 1/2 no step of the corrector solves G = 0: the continuation must not report
    points there. Every point it yields lies on x = lam^2 (closed form), none beyond 1/2, and
    the branch ends failed with the step-size collapse at lam = 0.5. Without the residual guard
    the same run accepts the predictors as "converged" points 0.01 off the curve."""
    from liquidrotor.continuation import iterator as it

    opts = ContinuationOptions(detect=(), ds=0.05, ds_max=0.05)

    def run_it():
        cont = Continuation(_BadJacobian(), np.zeros(2), np.array([0.0, 1.0]), 1, opts)
        return cont, list(cont)

    cont, pts = run_it()
    lam = np.array([q.X[1] for q in pts])
    np.testing.assert_allclose([q.X[0] for q in pts], lam**2, atol=1e-9)
    assert max(q.residual for q in pts) <= it.RESIDUAL_MAX
    assert lam.max() <= 0.5 and lam.max() > 0.49
    assert cont.status == "failed" and "step size collapsed" in cont.message
    assert "lam = 0.5" in cont.message
    # started in the bad region the branch cannot start at all
    bad = Continuation(_BadJacobian(), np.array([0.3, 0.7]), np.array([0.0, 1.0]), 1, opts)
    with pytest.raises(ShootingError, match=r"could not start the branch at lam = 0\.7"):
        bad.start()
    monkeypatch.setattr(it, "_solved", lambda G, X: True)  # the guard removed
    _, pts = run_it()
    assert max(q.residual for q in pts) > 1e-3 and max(q.X[1] for q in pts) > 0.5


class _Circle(ContinuationProblem):
    """The circle (x - 0.3)^2 + (lam - 0.2)^2 = 1, X = (x, lam): lam turns at x = 0.3 (its
    extremes 1.2 and -0.8), x turns at lam = 0.2."""

    bounds = ((1, -5.0, 5.0),)

    def evaluate(self, X, jacobian=True):
        x, lam = X
        J = np.array([[2.0 * (x - 0.3), 2.0 * (lam - 0.2)]])
        return Evaluation(np.array([(x - 0.3) ** 2 + (lam - 0.2) ** 2 - 1.0]),
                          J if jacobian else None)  # fmt: skip

    def point(self, X, ev, tangent, iterations):
        return SimpleNamespace(X=X.copy(), tangent=tangent.copy())

    def describe(self, X):
        return f"x = {X[0]:.6g}, lam = {X[1]:.6g}"


def test_turns_of_a_curve_are_located_at_the_extremes_of_the_parameter():
    """Turn events (the codim-2 curves' "turn") on a circle continued with coarse steps: each
    located where that coordinate is extreme (closed form), to the locating tolerance, not at
    the next point (steps of 0.3 along a circle of radius 1)."""
    from liquidrotor.continuation.codim2 import Turn

    opts = ContinuationOptions(detect=(Turn(0, "x"), Turn(1, "lam")), ds=0.3, ds_max=0.3,
                               max_points=22)  # fmt: skip
    cont = Continuation(_Circle(), np.array([1.3, 0.2]), np.array([0.0, 1.0]), 1, opts)
    list(cont)
    turns = [(x.event.name, x.point.X) for x in cont.located]
    assert len(turns) >= 4  # once round: two turns in each coordinate
    # the extreme value to ~1e-10 (flat there), where it is to the turn's arclength tolerance
    for name, X in turns:
        if name == "x":  # x extreme: x at 0.3 -/+ 1, lam at the centre's 0.2
            assert abs(abs(X[0] - 0.3) - 1) < 1e-9 and X[1] == pytest.approx(0.2, abs=2e-5)
        else:
            assert abs(abs(X[1] - 0.2) - 1) < 1e-9 and X[0] == pytest.approx(0.3, abs=2e-5)
