"""The whirl limit cycle of a balanced finite-element rotor (analyses.structure_whirl).

References, independent of the structure's cycle continuation:

* the paper's rotor through its structure (``model.paper_structure.structure_of``) against the
  paper's own path (``analyses.whirl``: the Laval kernels of ``model.kernels``, continued in
  omega_bar): the Hopf speed, the fold of cycles (subcritical onset), and each cycle of the
  structure's branch is a cycle of the paper's equations (the structure's scaled state
  (q / C, q' / (Omega C)) is the paper's (x / C, dx / dtau));
* near the onset the cycle's journal orbit is the normal form's prediction of
  ``structure_balanced_stability`` (the Hopf point by Newton on the augmented system in SI
  units, l1 from its own differences: ``StructureHopf.journal_amplitude``), to the O(|y|^2)
  of the normal form.
"""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.analyses.structure_periodic import StructureBranch
from liquidrotor.analyses.structure_stability import structure_balanced_stability
from liquidrotor.analyses.structure_whirl import structure_whirl_problem
from liquidrotor.analyses.whirl import whirl_problem
from liquidrotor.continuation.cycles import StepsTooLongError
from liquidrotor.model.paper_structure import structure_of
from rotors import whirl_rotor


@pytest.fixture(scope="module")
def paper():
    r = whirl_rotor().variant("empty")
    T = r.time_scale
    s = structure_of(r)
    hz = 1.0 / (2 * math.pi * T)
    br = lr.continue_whirl_cycle(s, 2.4 * hz, 2.9 * hz, g=r.g)
    return r, s, hz, br


def _harmonic(auto, pt, lam, rows, N=32):
    """First-harmonic amplitudes of the state's rows over the cycle (N samples of the flow)."""
    z = pt.zs[0].copy()
    samples = []
    for _ in range(N):
        samples.append(z[list(rows)])
        z = auto.orbit(z, pt.period / N, lam, 4, want_M=False)[0]
    x = np.array(samples)
    return 2.0 * np.abs(np.fft.fft(x, axis=0)[1]) / N


def _flow(auto, pt, lam, nsteps):
    """The state after one period, with more steps where the implicit stages need them."""
    for k in range(5):
        try:
            return auto.orbit(pt.zs[0], pt.period, lam, nsteps * 2**k, want_M=False)[0]
        except StepsTooLongError:
            continue
    raise AssertionError(f"no step count up to {nsteps * 16} at {lam}")


def test_paper_whirl_cycle_through_its_structure(paper):
    r, _s, hz, br = paper
    ref = lr.continue_whirl_cycle(r, 2.4, 2.9)
    assert br.status == ref.status == "completed", br.message
    assert br.attrs["hopf_criticality"] == ref.attrs["hopf_criticality"] == "subcritical"
    assert br.attrs["f_hopf"] == pytest.approx(ref.attrs["omega_hopf"] * hz, rel=1e-9)
    (fold,) = [b for b in br.bifurcations if b.kind == "LP"]
    (fold_ref,) = [b for b in ref.bifurcations if b.kind == "LP"]
    assert fold.param == pytest.approx(fold_ref.param * hz, rel=1e-6)
    assert "Hz" in br.message and br.parameter == "f" and isinstance(br, StructureBranch)
    assert br.to_dataset()["eps_max"].dims == ("point", "station")
    # every cycle of the structure is a cycle of the paper's equations (within 1e-4)
    auto = whirl_problem(r)
    for k in (1, fold.index, fold.index + 1, len(br.points) - 1):
        pt = br.points[k]
        w = pt.param / hz
        zT = _flow(auto, pt, w, br.nsteps)
        assert np.abs(zT - pt.zs[0]).max() < 1e-4 * np.abs(pt.zs[0]).max()
    assert not br.points[1].stable and br.points[-1].stable


def test_whirl_cycle_near_onset_is_the_normal_form_prediction(paper):
    r, s, _hz, br = paper
    st = structure_balanced_stability(s, 2.0 / r.time_scale, 3.5 / r.time_scale, n=6, g=r.g)
    h = st.hopf
    assert br.attrs["f_hopf"] == pytest.approx(h.speed / (2 * math.pi), rel=1e-8)
    auto, setup = structure_whirl_problem(s, g=r.g)
    C = s.films[0].C
    for pt in br.points[:3]:
        assert pt.param < br.attrs["f_hopf"]  # subcritical: the cycle lies below the onset
        amp = _harmonic(auto, pt, pt.param, (0, 1)) * setup.lscale
        want = h.journal_amplitude(2 * math.pi * pt.param)[0]
        np.testing.assert_allclose(amp, want, rtol=0.03)
        assert amp.max() < 0.2 * C


def test_bad_input_is_refused(paper):
    r, s, _hz, _ = paper
    with pytest.raises(lr.ParameterError, match="eps_wall"):
        lr.continue_whirl_cycle(s, 380.0, 450.0, omega_hopf=420.0, eps_wall=1.5, g=r.g)
    with pytest.raises(lr.ParameterError, match="f_max > f_min"):
        lr.continue_whirl_cycle(s, 450.0, 380.0, g=r.g)
