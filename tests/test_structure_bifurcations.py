"""Bifurcations of finite-element rotors: the Neimark-Sacker point of the imbalance response,
the NS curve in (speed, element parameter).

The rotor is Friswell et al.'s Example 5.9.1 shaft on their short journal bearings (D 100 mm,
L 30 mm, c 0.1 mm, 0.1 Pa s; ``test_structure_hopf.friswell_on_short_bearings``), reduced to
its bearing and disk translations and two fixed-interface modes (20 states). Its balanced
equilibrium loses stability by a supercritical Hopf bifurcation near 34.57 Hz (oil whirl at
about 0.504x); with an imbalance the synchronous orbit loses stability there by a
Neimark-Sacker bifurcation whose second frequency is the whirl's.

References computed here, independently of shooting and continuation:

* the Hopf onset of the *reduced* model: the speed where the rightmost eigenvalue of its
  equations linearised at the static equilibrium crosses the imaginary axis (Newton on the
  reduced statics with the films' force laws, eigenvalues of the first-order matrix, Brent's
  root in speed), and the full model's onset from ``structure_balanced_stability`` (the
  reduction's error, ~1e-4, is the tolerance there);
* at an NS point of the period map the critical multipliers are exp(+-i theta) with
  theta = 2 pi (1 - nu / Omega) modulo 2 pi for a whirl at nu;
* the NS speed depends on the imbalance e as f_H + c e^2 (the symmetry e -> -e), so halving e
  quarters the shift and Richardson's extrapolation gives f_H.
"""

import math

import numpy as np
import pytest
import scipy.optimize

import liquidrotor as lr
from liquidrotor.analyses.structure_stability import structure_balanced_stability
from liquidrotor.structure import Imbalance, get, gravity_load, reduce_structure, replace
from test_structure_hopf import friswell_on_short_bearings

NODES = ("n0", "n2", "n4", "n6")


@pytest.fixture(scope="module")
def friswell_reduced():
    s = friswell_on_short_bearings()
    return s, reduce_structure(s, NODES, n_modes=2, boundary="translations")


def reduced_rightmost(s, red, f_hz: float) -> complex:
    """The rightmost eigenvalue of the reduced model linearised at its static equilibrium."""
    w = 2 * math.pi * f_hz
    fg = red.T.T @ gravity_load(s, "across", 9.80665)
    idx = [[red.index(f"{st.node}.x"), red.index(f"{st.node}.y")] for st in s.films]
    q = np.zeros(red.n)
    for _ in range(60):
        R, J = red.K @ q - fg, red.K.copy()
        for st, ij in zip(s.films, idx, strict=True):
            R[ij] -= st.force(q[ij[0]], q[ij[1]], speed=w)
            J[np.ix_(ij, ij)] -= st.jacobian(q[ij[0]], q[ij[1]], speed=w)[:, :2]
        dq = np.linalg.solve(J, -R)
        q += dq
        if np.abs(dq).max() < 1e-16:
            break
    K, C = red.K.copy(), red.C + w * red.G
    for st, ij in zip(s.films, idx, strict=True):
        Jf = st.jacobian(q[ij[0]], q[ij[1]], speed=w)
        K[np.ix_(ij, ij)] -= Jf[:, :2]
        C[np.ix_(ij, ij)] -= Jf[:, 2:]
    n = red.n
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(red.M, K), -np.linalg.solve(red.M, C)]])  # fmt: skip
    lam = np.linalg.eigvals(A)
    return complex(lam[np.argmax(lam.real)])


def reduced_hopf(s, red, lo=33.0, hi=36.0) -> tuple[float, float]:
    """(onset Hz, whirl frequency Hz) of the reduced model."""
    f = scipy.optimize.brentq(lambda x: reduced_rightmost(s, red, x).real, lo, hi, xtol=1e-13)
    return f, abs(reduced_rightmost(s, red, f).imag) / (2 * math.pi)


def test_ns_point_of_the_imbalance_response_tends_to_the_hopf_onset(friswell_reduced):
    s, red = friswell_reduced
    f_h, nu = reduced_hopf(s, red)
    full = structure_balanced_stability(s, 2 * math.pi * 34.3, 2 * math.pi * 34.8, n=2)
    assert f_h == pytest.approx(full.onset_hz, rel=2e-4)  # the reduction's error
    ns = []
    for me in (2e-5, 1e-5):  # kg m: 0.5 and 0.25 um on the 45 kg disk
        br = lr.continue_periodic(red, 34.4, 34.8, imbalances=[Imbalance("n4", me)], ds_max=0.15)
        assert br.status == "completed", br.message
        (b,) = [b for b in br.bifurcations if b.kind == "NS"]
        assert b.criticality == "supercritical"  # as the balanced rotor's Hopf point (l1 < 0)
        assert abs(b.normal_form.coefficient) > 100 * b.normal_form.error
        # the second frequency of the torus is the whirl's
        theta = abs(b.angle)
        assert 1.0 - theta / (2 * math.pi) == pytest.approx(nu / f_h, rel=1e-5)
        # stable below, unstable above
        f = br.param
        assert br.stable[f < b.param - 1e-3].all() and not br.stable[f > b.param + 1e-3].any()
        ns.append(b.param)
    assert full.criticality == "supercritical"
    d1, d2 = ns[0] - f_h, ns[1] - f_h
    assert 0.0 < d2 < d1 and d1 / d2 == pytest.approx(4.0, rel=0.05)  # f_H + c e^2
    assert abs(d2) < 1e-7 * f_h
    assert (4.0 * ns[1] - ns[0]) / 3.0 == pytest.approx(f_h, rel=2e-9)


@pytest.mark.parametrize("path", ["film.0.C", "shaft.n2-n3.d_out"])
def test_ns_curve_in_speed_and_an_element_parameter(friswell_reduced, path):
    """The NS curve in (f, a film's clearance) and (f, a shaft element's diameter, which
    changes the reduction's interior modes, a pair of equal frequencies among them): its
    last point against the NS point of a one-parameter continuation in speed of the rotor
    rebuilt and reduced at that value."""
    s, red = friswell_reduced
    imb = [Imbalance("n4", 2e-5)]
    br = lr.continue_periodic(red, 34.4, 34.8, imbalances=imb, ds_max=0.15)
    v0 = get(s, path)
    curve = lr.continue_ns_curve(red, 34.0, 36.0, parameter=path, imbalances=imb, branch=br,
                                 parameter_range=(0.95 * v0, 1.05 * v0), both_directions=False,
                                 max_points=4, ds=0.01, ds_max=0.02)  # fmt: skip
    assert curve.names == ("f", path) and curve.kind == "NS"
    assert curve.status == "max_points" and len(curve.l1) == 4, curve.message
    assert curve.l2[0] == v0 and np.all(np.diff(curve.l2) > 0.0)  # SI, towards larger values
    assert curve.attrs["parameter_units"] == "m"
    for f, v in zip(curve.l1[-1:], curve.l2[-1:], strict=True):
        at = reduce_structure(replace(s, {path: v}), NODES, n_modes=2,
                              boundary="translations")  # fmt: skip
        one = lr.continue_periodic(at, f - 0.05, f + 0.05, imbalances=imb, ds_max=0.04)
        (b,) = [b for b in one.bifurcations if b.kind == "NS"]
        assert b.param == pytest.approx(f, rel=1e-6)


def test_analyses_not_yet_on_a_structure_refuse_it_by_name(friswell_reduced):
    _, red = friswell_reduced
    with pytest.raises(lr.ParameterError, match="StructureBranch"):
        lr.continue_period_doubled(red, None)
    with pytest.raises(lr.ParameterError, match=r"film\.0\.CC"):
        lr.continue_ns_curve(red, 34.0, 35.0, parameter="film.0.CC")
    with pytest.raises(lr.ParameterError, match="parameter_range"):
        lr.continue_ns_curve(red, 34.0, 35.0, parameter="film.0.C", parameter_range=(2e-4, 3e-4))
