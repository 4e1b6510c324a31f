"""Past the first bifurcation on a finite-element rotor: PD branch switching and torus sections.

References, each independent of the structure's path (its scaled equations, the run-up
kernel's film loop, :mod:`liquidrotor.analyses.structure_periodic`):

* the paper's rotor through its structure (``model.paper_structure.structure_of``) against the
  paper's own path (``analyses.branches``, ``analyses.torus``: the Laval kernels of
  ``model.kernels``): the structure's scaled state (q / C, q' / (Omega C)) is the paper's
  (x / C, dx / dtau), so the PD points, the doubled orbits and the section's points agree
  to round-off;
* the doubled orbit is a fixed point of the second iterate of the period map and not of the
  map itself, and it leaves the period-1 orbit like the square root of the distance from the
  PD point (the flip normal form);
* past a Neimark-Sacker point the section turns by theta / 2 pi per revolution, theta the
  angle of the critical multipliers at the NS point: the rotation number measured from the
  simulated section, extrapolated to the NS speed located on the branch, equals it.
"""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.analyses.structure_periodic import StructureBranch, structure_problem
from liquidrotor.analyses.structure_switching import StructureTorusSection
from liquidrotor.continuation.shooting import shooting_residual
from liquidrotor.model.paper_structure import structure_of
from liquidrotor.structure import Imbalance

RIGID = lr.Dimensionless(m_B=0.2, m_D=0.8, k_D=200.0, d_a=0.0, rho=1e-3, sigma=1.0)


def test_period_doubled_branch_of_the_paper_rotor_through_its_structure():
    rotor = lr.presets.paper().variant("equivalent_mass")
    T = rotor.time_scale
    s = structure_of(rotor)
    kw = dict(imbalances=[Imbalance("disk", rotor.m_e * rotor.e_D)], g=rotor.g)
    lo, hi = 3.8 / (2 * math.pi * T), 4.0 / (2 * math.pi * T)  # Hz
    br = lr.continue_periodic(s, lo, hi, **kw)
    ref = lr.continue_periodic(rotor, 3.8, 4.0)
    (pd,) = [b for b in br.bifurcations if b.kind == "PD"]
    (pd_ref,) = [b for b in ref.bifurcations if b.kind == "PD"]
    assert pd.param * 2 * math.pi * T == pytest.approx(pd_ref.param, rel=1e-9)
    d = lr.continue_period_doubled(s, br, pd, max_points=6, **kw)
    d_ref = lr.continue_period_doubled(rotor, ref, pd_ref, max_points=6)
    assert isinstance(d, StructureBranch) and d.stations == ("bearing",)
    assert d.status == d_ref.status == "max_points"
    first = d.points[0]
    assert first.period == pytest.approx(4 * math.pi)
    assert first.param * 2 * math.pi * T == pytest.approx(d_ref.points[0].param, rel=1e-7)
    np.testing.assert_allclose(first.zs[0], d_ref.points[0].zs[0], atol=1e-6)
    prob = structure_problem(s, speeds=(lo, hi), **kw)
    gaps = []
    for pt in d.points[1:]:
        F1 = shooting_residual(prob, pt.zs[:1], pt.param, br.nsteps, False)[0]
        F2 = shooting_residual(prob.with_periods(2), pt.zs[:1], pt.param, d.nsteps, False)[0]
        assert np.abs(F2).max() < 1e-8 < np.abs(F1).max()
        gaps.append((pt.param - pd.param, np.abs(F1).max()))
    (x1, g1), (x2, g2) = gaps[0], gaps[-1]
    assert math.log(g2 / g1) / math.log(x2 / x1) == pytest.approx(0.5, abs=0.1)
    assert d.to_dataset()["eps_max"].dims == ("point", "station")


def test_torus_section_of_a_structure_past_its_ns_point():
    s = structure_of(RIGID)  # Table 1's units: lengths in C, g = 1, speeds omega_bar / 2 pi
    kw = dict(imbalances=[Imbalance("disk", RIGID.m_e * RIGID.rho)], g=1.0)
    w = 2.67
    sec = lr.torus_section(s, w / (2 * math.pi), periods=100, settle=100, **kw)
    ref = lr.torus_section(RIGID, w, periods=100, settle=100)
    assert isinstance(sec, StructureTorusSection)
    assert sec.kind == ref.kind == "quasi-periodic" and sec.status == "completed"
    assert sec.f_hz == pytest.approx(w / (2 * math.pi))
    np.testing.assert_allclose(sec.points, ref.points, atol=1e-10)
    assert sec.rotation_number == pytest.approx(ref.rotation_number, abs=1e-12)
    assert sec.to_dataset().attrs["speed_units"] == "Hz"
    # the rotation number tends to the NS angle theta / 2 pi at the NS point
    br = lr.continue_periodic(s, 2.4 / (2 * math.pi), 2.67 / (2 * math.pi), **kw)
    (ns,) = [b for b in br.bifurcations if b.kind == "NS"]
    f_ns, theta = ns.param, abs(ns.angle)
    fs = [f_ns * (1 + 5e-4), f_ns * (1 + 1e-3)]
    rho = [lr.torus_section(s, f, periods=200, settle=100, **kw).rotation_number for f in fs]
    limit = rho[0] - (rho[1] - rho[0]) / (fs[1] - fs[0]) * (fs[0] - f_ns)
    assert limit == pytest.approx(theta / (2 * math.pi), abs=2e-5)
    assert abs(rho[1] - theta / (2 * math.pi)) > 5 * abs(limit - theta / (2 * math.pi))
    with pytest.raises(lr.ParameterError, match="finite-element rotor only"):
        lr.torus_section(RIGID, w, imbalances=[])
