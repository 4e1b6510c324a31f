"""Forced orbits of a reduced rotor with liquid rings (a Craig-Bampton model keeps the rings and
their disks on its boundary).

A ring's stiffness and damping change with the speed, so the forced problem takes the model's
whole matrices at every speed. For a reduced model they are the reduction's, T^T K(Omega) T
exactly (the rings sit on the boundary). The references are the unreduced structure's orbit
(the full model, whose ring path is the paper's filled rotor's) and, at a small imbalance, the
linearised imbalance response written out here with numpy.
"""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.structure import (
    Disk,
    FilmBearingStation,
    Imbalance,
    RingFilling,
    ShaftElement,
    Structure,
    equilibrium,
    reduce_structure,
)

FRISWELL = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)


def _two_rings() -> Structure:
    """A 0.45 m shaft of d 50 mm on two short journal bearings (n0, n2), a ring on the disk at
    mid-span n1 and one on the overhung disk n3."""
    nodes = {f"n{i}": 0.15 * i for i in range(4)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(3)]
    disks = [Disk("n1", m=6.0, Id=0.02, Ip=0.04), Disk("n3", m=4.0, Id=0.015, Ip=0.03)]
    base = dict(m=0.6, k=4e5, xi=400.0, zeta=250.0, R=0.06)
    rings = [RingFilling("n1", name="inner", **{**base, "k2": 2.0}),
             RingFilling("n3", name="outer", **{**base, "m": 0.4, "k2": 1e-3, "zeta": -100.0})]
    films = [FilmBearingStation("n0", **FRISWELL), FilmBearingStation("n2", **FRISWELL)]
    return Structure(nodes, shaft, disks=disks, films=films, rings=rings)


IMB = [Imbalance("n3", 1e-4, 0.0)]


@pytest.fixture(scope="module")
def orbits():
    """The unreduced orbits at 40 and 46 Hz and the reduced model's branch between them (two
    fixed-interface modes: the rotations are interior, the rings and bearings boundary)."""
    s = _two_rings()
    red = reduce_structure(s, [], n_modes=2, boundary="translations")
    full = [lr.find_periodic_orbit(s, f, imbalances=IMB) for f in (40.0, 46.0)]
    branch = lr.continue_periodic(red, 40.0, 46.0, imbalances=IMB)
    return s, red, full, branch


def test_reduced_ring_rotor_branch_agrees_with_the_unreduced_orbits(orbits):
    """At both ends of the reduced branch (the rings' stiffness taken at each speed) every
    recorded amplitude and the Floquet multipliers nearest the unit circle agree with the
    unreduced structure's orbits. The reduction's own error here is ~1e-10 (the modes left out
    are the shaft's rotations, stiff at these speeds); the rings' stiffness taken at 40 Hz all
    along the branch moves the end point by ~6e-7, so the tolerance 1e-7 tells them apart."""
    s, red, full, branch = orbits
    assert all(f"{r.name}.x" in red.boundary for r in s.rings)
    assert all(f"{st.node}.x" in red.boundary for st in s.films)  # always boundary
    assert branch.status == "completed", branch.message
    ends = (branch.points[0], branch.points[-1])
    assert [e.param for e in ends] == pytest.approx([40.0, 46.0], abs=1e-6)
    for want, got in zip(full, ends, strict=True):
        assert want.stable and got.stable
        for key, a in want.record.items():
            assert got.record[key] == pytest.approx(a, rel=1e-7), key
        top = np.sort(np.abs(want.multipliers))[-4:]
        np.testing.assert_allclose(np.sort(np.abs(got.multipliers))[-4:], top, rtol=1e-5)


def test_reduced_ring_rotor_orbit_is_the_linearised_response_at_a_small_imbalance(orbits):
    """The overhung disk's largest radius (static place plus orbit) equals that of the
    linearised imbalance response K(Omega) - Omega^2 M + i Omega (C + Omega G) - film
    Jacobians, solved here on the full structure's matrices (1e-4 kg m on the 4 kg disk: an
    orbit of ~0.5 um, 0.5 % of the clearance: linear), to 2 % of the orbit."""
    s, _, _, branch = orbits
    cut = branch.points[-1]
    om = 2 * math.pi * float(cut.param)
    q0 = equilibrium(s, om).q
    m = s.matrices(om)
    K, C = m.K.astype(complex), (m.C + om * m.G).astype(complex)
    for st in s.films:
        i = s.dof_index(f"{st.node}.x")
        Jf = st.jacobian(q0[i], q0[i + 1], speed=om)
        K[i : i + 2, i : i + 2] -= Jf[:, :2]
        C[i : i + 2, i : i + 2] -= Jf[:, 2:]
    f = np.zeros(s.n_dof, dtype=complex)
    i = s.dof_index("n3.x")
    f[i], f[i + 1] = IMB[0].me * om**2, -1j * IMB[0].me * om**2
    u = np.linalg.solve(K - om * om * m.M + 1j * om * C, f)
    phase = np.linspace(0.0, 2 * math.pi, 721)
    x = q0[i] + (u[i] * np.exp(1j * phase)).real
    y = q0[i + 1] + (u[i + 1] * np.exp(1j * phase)).real
    radius = float(np.max(np.hypot(x, y)))  # the record's: the largest radius, m
    amp = float(np.max(np.abs(u[i : i + 2])))
    assert amp > 2e-7  # a visible orbit, not the static sag alone
    assert abs(cut.record["disk_n3"] - radius) < 0.02 * amp
