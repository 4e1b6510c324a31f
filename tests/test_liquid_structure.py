"""Liquid fillings on any disk of a general rotor: continuum and ring on the element model.

The references are independent of the liquid assembly: the quartic of a disk on a spring with
the inviscid liquid, derived here from eqs. (C2) and (C4) of model/continuum.py (two identical
disks with fillings split into an in-phase and an anti-phase disk on their own springs), and the
exact ring of eq. (C5) written out by hand as a RingFilling in the structure's matrices,
whose eigenvalues numpy computes from M, C + Omega G and K(Omega) (no liquid blocks at all).
"""

import itertools
import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.structure import (
    BearingElement,
    Disk,
    LiquidFilling,
    PointMass,
    RingFilling,
    ShaftElement,
    Spring,
    Structure,
)


def quartic_roots(m_D, k, mu, d, W):
    """Roots of ((m_D + m_F) l^2 + k) P(l) - m_F c kappa l^4, P = l^2 - 2 i W (1 + kappa) l
    - W^2 (1 + kappa) (z, u ~ exp(l t) in (C4): u = -c kappa l^2 z / P, and
    m_D z'' + k z = -m_F (z'' + u''))."""
    kap = (1 - d * d) / (1 + d * d)
    ck = d * d / (1 + d * d)
    poly = np.polymul([m_D + mu, 0.0, k], [1.0, -2j * W * (1 + kap), -W * W * (1 + kap)])
    poly[0] -= mu * ck
    return np.roots(poly)


FILL = dict(radius=0.05, length=0.2, filling_ratio=0.6, viscosity=0.0, density=1000.0)


def two_disks(kc):
    """Two 10 kg disks each on an isotropic 1 MN/m spring to ground, joined by kc."""
    return Structure(
        {"a": 0.0, "b": 1.0}, (),
        disks=[Disk("a", m=10.0, Id=0.0, Ip=0.0), Disk("b", m=10.0, Id=0.0, Ip=0.0)],
        bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)],
        springs=[Spring("a", "b", k=kc)],
        liquids=[LiquidFilling("a", **FILL), LiquidFilling("b", **FILL)],
        planar=True,
    )  # fmt: skip


def test_two_fillings_on_two_disks_split_into_in_phase_and_anti_phase_quartics():
    """In phase the coupling spring is idle (k); in anti-phase each disk feels k + 2 kc. The
    scan's eigenvalues are the union of both quartics' roots, and its growth the largest real
    part among them."""
    kc = 2e5
    s = two_disks(kc)
    mu = s.liquids[0].mass
    res = lr.continuum_stability(s, None, 20.0, 120.0, n=11)
    assert res.model == "inviscid" and res.unit == "Hz" and res.status == "ok"
    for i, hz in enumerate(res.speed):
        W = 2 * math.pi * hz
        ref = np.concatenate([quartic_roots(10.0, 1e6, mu, 0.6, W),
                              quartic_roots(10.0, 1e6 + 2 * kc, mu, 0.6, W)])  # fmt: skip
        lam = res.eigenvalues[i]
        assert lam.size == ref.size
        for r in ref:
            assert np.min(np.abs(lam - r)) < 1e-8 * abs(r)
        assert abs(res.growth[i] - ref.real.max()) < 1e-8 * np.abs(ref).max()
    assert res.bands, "the inviscid filling destabilises the disks above their critical speed"
    for lo, hi in res.bands:  # at a band edge the largest real part of the quartics is zero
        for edge in (lo, hi):
            if edge in (20.0, 120.0):
                continue
            W = 2 * math.pi * edge
            g = max(quartic_roots(10.0, k, mu, 0.6, W).real.max() for k in (1e6, 1e6 + 2 * kc))
            assert abs(g) < 1e-6 * W


def exact_ring_structure(s, node, f: LiquidFilling, W):
    """The structure with the filling at ``node`` replaced by eq. (C5)'s ring at speed W:
    rigid part m_F / (1 + d^2) on the node, ring m_R = m_F d^2 / (1 + d^2) on the spring
    2 m_R W^2 / (1 + d^2) (as k2 W^2) with d_zeta = -4 m_R W / (1 + d^2), d_xi = 0."""
    d, mF = f.filling_ratio, f.mass
    q = 1 + d * d
    m_R = mF * d * d / q
    R = 0.04
    ring = RingFilling(node, m=m_R, k=0.0, k2=2 * m_R / q, xi=0.0,
                       zeta=-4 * m_R * W / q / (2 * math.pi * R), R=R)  # fmt: skip
    liquids = tuple(x for x in s.liquids if x is not f)
    return Structure(s.nodes, s.shaft, disks=s.disks, bearings=s.bearings,
                     point_masses=(*s.point_masses, PointMass(node, mF / q)),
                     rings=(*s.rings, ring), liquids=liquids, planar=s.planar)  # fmt: skip


def numpy_eigenvalues(s, W):
    m = s.matrices(W)
    n = s.n_dof
    Minv = np.linalg.inv(m.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ m.K, -Minv @ (m.C + W * m.G)]])
    return np.linalg.eigvals(A)


def overhung():
    """A steel shaft on two anisotropic bearings with an overhung bowl (gyroscopic disk)."""
    nodes = {"A": 0.0, "m": 0.25, "B": 0.5, "c": 0.65, "bowl": 0.8}
    names = list(nodes)
    shaft = [ShaftElement(a, b, d_out=0.06) for a, b in itertools.pairwise(names)]
    return Structure(
        nodes, shaft, disks=[Disk("bowl", m=12.0, Id=0.09, Ip=0.15)],
        bearings=[BearingElement("A", kxx=3e7, kyy=2e7, cxx=800.0),
                  BearingElement("B", kxx=3e7, kyy=2e7, cxx=800.0)],
        liquids=[LiquidFilling("bowl", **FILL)],
    )  # fmt: skip


@pytest.mark.parametrize("hz", [40.0, 150.0])
def test_liquid_on_an_overhung_disk_equals_the_exact_ring_in_the_matrices(hz):
    """A beam rotor (rotations, gyroscopic disk, anisotropic bearings: the real form) with the
    inviscid filling in the overhung bowl has the eigenvalues of the same rotor with eq. (C5)'s
    ring at that speed, assembled as a RingFilling and solved by numpy."""
    s = overhung()
    W = 2 * math.pi * hz
    res = lr.continuum_stability(s, None, hz, 1.001 * hz, n=2)
    lam = res.eigenvalues[0]
    ref = numpy_eigenvalues(exact_ring_structure(s, "bowl", s.liquids[0], W), W)
    assert lam.size == ref.size
    scale = np.abs(ref).max()
    for r in ref:
        assert np.min(np.abs(lam - r)) < 1e-9 * scale
    assert res.attrs["eigenvalue_units"] == "1/s" and res.attrs["liquid_nodes"] == "bowl"


def test_two_fillings_one_of_them_a_ring_on_the_same_rotor():
    """One disk with a continuum, one with the exact ring: the continuum_stability of the mixed
    rotor equals numpy's eigenvalues of the rotor with both as exact rings (real form: the
    isotropic rotor's complex eigenvalues and their conjugates)."""
    s = two_disks(1e5)
    W = 2 * math.pi * 70.0
    mixed = exact_ring_structure(s, "b", s.liquids[1], W)
    res = lr.continuum_stability(mixed, None, 70.0, 70.1, n=2)
    lam = res.eigenvalues[0]
    ref = numpy_eigenvalues(exact_ring_structure(mixed, "a", mixed.liquids[0], W), W)
    assert 2 * lam.size == ref.size
    both = np.concatenate([lam, lam.conj()])
    for r in ref:
        assert np.min(np.abs(both - r)) < 1e-9 * np.abs(ref).max()


def test_ring_stability_of_a_structure_is_the_largest_real_part_of_its_matrices():
    """A disk with a paper-like ring (constant spring, viscous and skew friction) on an
    isotropic bearing: growth at each speed against numpy, band edges where it is zero."""
    s = Structure({"disk": 0.0}, (), point_masses=[PointMass("disk", 10.0)],
                  bearings=[BearingElement("disk", kxx=4e5, cxx=0.5)],
                  rings=[RingFilling("disk", m=1.0, k=2e5, xi=5.0, zeta=2.0, R=0.05)],
                  planar=True)  # fmt: skip
    res = lr.ring_stability(s, None, 5.0, 100.0, n=20)
    for hz, g in zip(res.speed, res.growth, strict=True):
        assert abs(g - numpy_eigenvalues(s, 2 * math.pi * hz).real.max()) < 1e-8
    assert res.bands
    for lo, hi in res.bands:
        for e in (lo, hi):
            if 5.0 < e < 100.0:
                assert abs(numpy_eigenvalues(s, 2 * math.pi * e).real.max()) < 1e-6


def test_bad_fillings_and_calls_are_refused_by_name():
    with pytest.raises(lr.ParameterError, match="filling_ratio"):
        LiquidFilling("a", **{**FILL, "filling_ratio": 1.0})
    with pytest.raises(lr.ParameterError, match=r"mass .* or its density"):
        LiquidFilling("a", radius=0.05, length=0.2, filling_ratio=0.5, viscosity=0.0)
    with pytest.raises(lr.ParameterError, match="disagree"):
        LiquidFilling("a", **FILL, mass=1.0)
    with pytest.raises(lr.ParameterError, match=r"liquids\[0\].*unknown node 'z'"):
        Structure({"a": 0.0}, (), point_masses=[PointMass("a", 1.0)],
                  bearings=[BearingElement("a", kxx=1.0)], liquids=[LiquidFilling("z", **FILL)],
                  planar=True)  # fmt: skip
    s = two_disks(1e5)
    with pytest.raises(lr.ParameterError, match="unit"):
        lr.continuum_stability(s, None, 1.0, 2.0, unit="omega_bar")
    with pytest.raises(lr.ParameterError, match="fill=None"):
        lr.continuum_stability(s, lr.DimensionlessFill(0.5, 0.1, 0.0), 1.0, 2.0)
    empty = Structure({"a": 0.0}, (), point_masses=[PointMass("a", 1.0)],
                      bearings=[BearingElement("a", kxx=1.0)], planar=True)
    with pytest.raises(lr.ParameterError, match="no LiquidFilling"):
        lr.continuum_stability(empty, None, 1.0, 2.0)


def test_the_filling_mass_is_in_the_statics_and_the_rigid_views():
    """The structure's mass and gravity load include the liquid (the weight on the bearings)."""
    s = two_disks(1e5)
    mF = s.liquids[0].mass
    assert math.isclose(s.mass, 20.0 + 2 * mF, rel_tol=1e-14)
    f = lr.structure.gravity_load(s, g=9.81)
    assert math.isclose(f[s.dof_index("a.x")], 9.81 * (10.0 + mF), rel_tol=1e-14)


def test_liquid_tables_round_trip_exactly_and_name_table_index_key():
    from liquidrotor.structure.toml_form import structure_from_dict, structure_to_dict

    s = overhung()
    s = Structure(s.nodes, s.shaft, disks=s.disks, bearings=s.bearings, liquids=s.liquids,
                  rings=[RingFilling("c", m=0.3, k=1e5, xi=2.0, zeta=1.0, R=0.04, k2=0.5,
                                     name="seal_ring")])  # fmt: skip
    d = structure_to_dict(s)
    kinds = [t["kind"] for t in d["liquid"]]
    assert kinds == ["ring", "continuum"]
    back = structure_from_dict(d)
    assert back.rings == s.rings and back.liquids == s.liquids
    assert structure_to_dict(back) == d
    text = {"nodes": {"a": 0.0, "b": "0.5 m"},
            "shaft": [{"left": "a", "right": "b", "d_out": "60 mm"}],
            "disk": [{"node": "b", "m": 5.0, "Id": 0.01, "Ip": 0.02}],
            "bearing": [{"node": "a", "kxx": "10 MN/m"}, {"node": "b", "kxx": 1e7}],
            "liquid": [{"kind": "continuum", "node": "b", "radius": "50 mm", "length": "20 cm",
                        "filling_ratio": 0.6, "viscosity": "1 mPa*s", "density": 1000.0}]}
    f = structure_from_dict(text).liquids[0]
    assert (f.radius, f.length, f.viscosity) == (0.05, 0.2, 1e-3)
    cases = [({"kind": "drop"}, r"r.toml: liquid\[0\].kind"),
             ({"viscocity": 0.0}, r"liquid\[0\]: unknown key 'viscocity' \(did you mean "
                                  r"'viscosity'\?\)"),
             ({"radius": "5 kg"}, r"liquid\[0\].radius"),
             ({"node": "q"}, r"r.toml: liquid\[0\]: .*unknown node 'q'"),
             ({"filling_ratio": 1.5}, r"liquid\[0\].*filling_ratio")]
    for change, match in cases:
        bad = {**text, "liquid": [{**text["liquid"][0], **change}]}
        with pytest.raises(lr.ParameterError, match=match):
            structure_from_dict(bad, "r.toml")


def test_the_drawing_shows_the_fillings():
    from matplotlib.patches import Rectangle

    s = overhung()
    fig = lr.structure.draw(s)
    hatched = [p for p in fig.axes[0].patches if isinstance(p, Rectangle) and p.get_hatch()]
    assert len(hatched) == 2  # the band above and below the axis
    assert math.isclose(hatched[0].get_width(), min(s.liquids[0].length, 0.2 * 0.8))

