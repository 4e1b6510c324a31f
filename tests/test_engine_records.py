"""The engines know no rotor: records, shooting settings and codim-2 events come from the
problem and the kind objects (closed-form model problems of ``model_problems``)."""

import dataclasses
import math

import numpy as np
import pytest

from liquidrotor.continuation import (
    ContinuationOptions,
    TwoParameterProblem,
    continue_bifurcation_curve,
    continue_problem,
)
from liquidrotor.continuation.kinds import NeimarkSacker
from model_problems import oscillator, oscillator_steady_state, torus, torus_rhs


def test_a_point_records_what_the_problem_supplies():
    """x'' + 2 zeta w0 x' + w0^2 x = F cos tau: the record's amplitude |A| and x(0) = Re A
    with A = F / (w0^2 - 1 + 2 i zeta w0) (closed form) at every point of the branch."""
    zeta, F = 0.05, 0.3

    def record(lam, zs, peaks):
        return {"x0": zs[0, 0], "amplitude": math.hypot(zs[0, 0], zs[0, 1])}

    prob = dataclasses.replace(oscillator(zeta, F), record=record)
    br = continue_problem(prob, 1.5, 2.0, start=oscillator_steady_state(1.5, zeta, F),
                          max_points=6, detect=())  # fmt: skip
    assert len(br.points) >= 3
    for pt in br.points:
        A = F / (pt.param**2 - 1.0 + 2j * zeta * pt.param)
        assert set(pt.record) == {"x0", "amplitude"}
        assert pt.record["x0"] == pytest.approx(A.real, abs=1e-6)
        assert pt.record["amplitude"] == pytest.approx(abs(A), abs=1e-6)
        # the rotor's names are not recorded by this problem
        assert math.isnan(pt.max_eps) and pt.omega_bar == pt.param
    ds = br.to_dataset()
    np.testing.assert_array_equal(ds["record_x0"].values, [q.record["x0"] for q in br.points])
    assert "record_amplitude" in ds and "max_eps_B" in ds


def test_shooting_settings_belong_to_the_problem():
    """segments on the ForcedProblem give a multiple-shooting branch; the older option still
    overrides it; its orbit is the closed form's at every segment start."""
    zeta, F = 0.05, 0.3
    prob = dataclasses.replace(oscillator(zeta, F), segments=3, nsteps=600)
    start = oscillator_steady_state(1.5, zeta, F)
    br = continue_problem(prob, 1.5, 1.7, start=start, max_points=3, detect=())
    assert br.points[0].zs.shape == (3, 2) and br.nsteps == 600
    w = br.points[-1].param
    A = F / (w * w - 1.0 + 2j * zeta * w)
    for j, z in enumerate(br.points[-1].zs):  # x(tau_j) = Re(A e^{i tau_j})
        tau = 2 * math.pi * j / 3
        assert z[0] == pytest.approx((A * np.exp(1j * tau)).real, abs=1e-6)
    over = continue_problem(prob, 1.5, 1.7, start=start, max_points=3, detect=(), segments=1)
    assert over.points[0].zs.shape == (1, 2)
    assert ContinuationOptions().segments is None  # the problem decides by default
    with pytest.raises(ValueError, match="segments"):
        dataclasses.replace(prob, segments=0)


class Torus(NeimarkSacker):
    """A Neimark-Sacker kind under another name (a user's subclass)."""

    name = "torus"


def test_codim2_curve_takes_its_resonances_from_the_kind_object():
    """The NS curve of the torus model is mu = 0 for every w, with angle 2 pi w: continued in
    w from 0.2 upwards it passes the 1:4 resonance at w = 1/4 (marked at the first point past
    it). A subclass of NeimarkSacker with its own name is still an NS kind (dispatch on the
    object, not on its name)."""
    br = continue_problem(torus(0.2), -0.3, 0.3, start=np.array([0.25, 0.0, 0.0, 0.0]),
                          detect=(Torus(),), criticality=False)  # fmt: skip
    bif = next(b for b in br.bifurcations if isinstance(b.event, Torus))
    assert abs(bif.param) < 1e-8
    two = TwoParameterProblem(torus_rhs, 4, lambda mu, w: (mu, w, -1.0), ("mu", "w"),
                              (0, 1, 2, 3))  # fmt: skip
    curve = continue_bifurcation_curve(two, bif, 0.2, (-0.3, 0.3, 0.15, 0.3), nsteps=br.nsteps,
                                       max_points=40)  # fmt: skip
    res = [e for e in curve.events if e[0] == "resonance 1:4"]
    assert len(res) == 1
    assert abs(res[0][1]) < 1e-6 and 0.25 <= res[0][2] <= 0.3 + 1e-12  # marked past it
