"""The engines on a model problem of 60 states: a chain of 30 uncoupled oscillators.

The monodromy of an uncoupled chain is block diagonal, so its period doubling or
Neimark-Sacker point is that of its critical block, computed here independently: the damped
Mathieu block's by scipy's DOP853 on its 2 x 2 variational equations at rtol 1e-13 and a root
of tr M + 1 + det M (det M = exp(-2 pi c) by Liouville), the negatively damped block's in closed
form. The other 29 blocks are forced Duffing oscillators with nontrivial orbits, so the shooting
Newton and the test functions see all 60 states. The old test functions (det(M - I) and the
bialternate product of dimension 1770) are not needed for any of this.
"""

import math
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from liquidrotor.continuation import LP, NS, PD, continue_problem
from model_problems import chain

N = 30  # blocks: 2N = 60 states
STEPS = 256  # RK4 steps per period: the discrete map's PD lies within 1e-9 of the flow's


def mathieu_pd(c: float, e: float, lo: float, hi: float) -> float:
    """The period doubling of x'' + c x' + (lam + e cos tau) x = 0 on x = 0, from scipy."""

    def trace_plus(lam):
        def f(t, y):
            P = y.reshape(2, 2)
            A = np.array([[0.0, 1.0], [-(lam + e * math.cos(t)), -c]])
            return (A @ P).ravel()

        sol = solve_ivp(f, (0.0, 2 * math.pi), np.eye(2).ravel(), method="DOP853",
                        rtol=1e-13, atol=1e-14)  # fmt: skip
        M = sol.y[:, -1].reshape(2, 2)
        # multiplier -1: det(M + I) = 1 + tr M + det M, det M = exp(-2 pi c)
        return np.trace(M) + 1.0 + math.exp(-2 * math.pi * c)

    return brentq(trace_plus, lo, hi, xtol=1e-14)


def test_period_doubling_of_a_60_state_chain_is_its_mathieu_blocks():
    """The damped Mathieu block x'' + 0.05 x' + (lam + 0.3 cos tau) x + x^3 = 0 leaves the
    first instability tongue at lam ~ 0.386 (multiplier -1); the chain's PD is located there
    to 1e-8 and it is the only bifurcation (the Duffing blocks stay stable)."""
    expected = mathieu_pd(0.05, 0.3, 0.3, 0.5)
    prob = chain(N)
    assert prob.n == 60
    br = continue_problem(prob, 0.3, 0.5, start=np.zeros(2 * N), nsteps=STEPS,
                          criticality=False, corrector="chord", ds=0.05, ds_max=0.1)  # fmt: skip
    assert br.status == "completed", br.message
    assert [b.kind for b in br.bifurcations] == ["PD"]
    pd = br.bifurcations[0]
    assert abs(pd.param - expected) < 1e-8
    # the critical multiplier at the point is -1, the others are inside the unit circle
    mu = pd.multipliers
    assert np.min(np.abs(mu + 1.0)) < 1e-7
    assert np.sort(np.abs(mu))[-2] < 0.9
    # one multiplier outside before, none after; the Duffing blocks' orbits are not trivial
    assert br.points[0].unstable == 1 and br.points[-1].unstable == 0
    assert np.abs(br.points[-1].zs[0][1:N]).max() > 0.03
    # the test function at the 60-state points is of order one away from the zero
    assert abs(PD.test(br.points[0])) > 1e-2 and abs(PD.test(br.points[-1])) > 1e-2


def test_neimark_sacker_of_a_60_state_chain_in_closed_form():
    """The block x'' - 2 lam x' + 0.09 x + x^2 x' = 0 has on x = 0 the multipliers
    exp(2 pi (lam +- i sqrt(0.09 - lam^2))): a Neimark-Sacker point at lam = 0 exactly, with
    arg(mu) = 2 pi 0.3 there."""
    prob = chain(N, critical={"c1": -2.0, "d0": 0.09, "g": 1.0})
    br = continue_problem(prob, -0.05, 0.05, start=np.zeros(2 * N), nsteps=STEPS,
                          criticality=False, corrector="chord", ds=0.02, ds_max=0.05)  # fmt: skip
    assert br.status == "completed", br.message
    ns = [b for b in br.bifurcations if b.kind == "NS"]
    assert len(ns) == 1 and len(br.bifurcations) == 1
    assert abs(ns[0].param) < 1e-8
    assert ns[0].frequency_ratio == pytest.approx(0.3, abs=1e-8)
    assert br.points[0].unstable == 0 and br.points[-1].unstable == 2
    assert abs(NS.test(br.points[0])) > 1e-2


def rotated_blocks(radii, angles, seed=0):
    """A dense real matrix with the multipliers r_k exp(+-i phi_k) (2 x 2 blocks r R(phi),
    conjugated by a random orthogonal matrix): the spectrum is known exactly."""
    n = 2 * len(radii)
    D = np.zeros((n, n))
    for k, (r, phi) in enumerate(zip(radii, angles, strict=True)):
        c, s = r * math.cos(phi), r * math.sin(phi)
        D[2 * k : 2 * k + 2, 2 * k : 2 * k + 2] = [[c, -s], [s, c]]
    Q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(n, n)))
    return Q @ D @ Q.T


@pytest.mark.parametrize("gap", [1e-4, -1e-4])
def test_neimark_sacker_test_at_120_states_is_the_critical_pairs_distance(gap):
    """59 pairs 0.5 exp(+-i phi_k) and one pair with |mu|^2 = 1 - gap: det(M (.) M - I) has
    its sign (the 60 real factors |mu_k|^2 - 1 < 0 of the pairs) and the NS test its smallest
    factor in modulus, |gap| (the bialternate matrix of 7140 x 7140 is not built)."""
    radii = [0.5] * 59 + [math.sqrt(1.0 - gap)]
    angles = [*np.linspace(0.3, 2.8, 59), 1.1]
    M = rotated_blocks(radii, angles)
    psi = NS.test(SimpleNamespace(monodromy=M))
    assert psi == pytest.approx(gap, rel=1e-8)


def test_fold_and_flip_tests_do_not_underflow_at_320_states():
    """159 lightly damped slow pairs 0.99 exp(+-i phi), phi in [0.02, 0.1], and a real pair
    1 - 1e-3, -0.5: det(M - I), the product of the |mu - 1| <= 0.1, underflows to 0; the LP
    test is +1e-3 (two real factors -1e-3 and -1.5, the complex ones pair up positively), the
    PD test +0.5 (mu = -0.5 is the nearest to -1)."""
    n = 320
    D = np.zeros((n, n))
    D[:-2, :-2] = rotated_blocks([0.99] * 159, np.linspace(0.02, 0.1, 159))
    D[-2, -2], D[-1, -1] = 1.0 - 1e-3, -0.5
    point = SimpleNamespace(monodromy=D)
    assert abs(np.linalg.det(D - np.eye(n))) < 1e-300  # the old test: no usable value
    assert LP.test(point) == pytest.approx(1e-3, rel=1e-9)
    assert PD.test(point) == pytest.approx(0.5, rel=1e-9)
