"""The paper's rotor through the general structural model gives today's results to round-off.

``structure_of(rotor)`` builds the paper's half rotor from elements (journal point mass in a
film station, shaft spring, disk with damper, liquid ring). Its linear results are compared with
today's paper-specific functions, which stay independent of the new path: the fixed-bearing
frequencies (also against the preset's closed form k_D C / (m_D g) = 4.52^2), the matrices of
eqs. (16)-(18), the static equilibrium (the bearing's closed-form static journal position
against the structure's Newton solution), the eigenvalues of the linearisation and the balanced
onset of oil whirl.
"""

import math

import numpy as np
import pytest
import scipy.linalg

import liquidrotor as lr
from liquidrotor.errors import ParameterError
from liquidrotor.model import structure_of
from liquidrotor.structure import (
    Damper,
    Disk,
    FilmBearingStation,
    Node,
    PointMass,
    RingFilling,
    ShaftElement,
    Spring,
    Structure,
    campbell,
    equilibrium,
    linearised,
    modes,
    stability_margin,
    unbalance_response,
)
from liquidrotor.structure.modes import _first_order

VARIANTS = ("empty", "filled", "equivalent_mass")


@pytest.fixture(scope="module")
def paper():
    return lr.presets.paper()


def _fixed_frequencies(rotor):
    """omega_bar of the structure with the journal node held (its dofs removed)."""
    s = structure_of(rotor)
    keep = [i for i, d in enumerate(s.dofs) if not d.startswith("journal.")]
    M, _, _, K = s.matrices(0.0)
    w2 = scipy.linalg.eigh(K[np.ix_(keep, keep)], M[np.ix_(keep, keep)], eigvals_only=True)
    return np.sqrt(np.sort(w2)) * rotor.time_scale


@pytest.mark.parametrize("variant", VARIANTS)
def test_fixed_bearing_frequencies_through_the_structure(paper, variant):
    r = paper.variant(variant)
    w = _fixed_frequencies(r)
    ref = lr.fixed_bearing_frequencies(r)
    assert np.allclose(w[0::2], ref, rtol=1e-9, atol=0.0)  # x and y: each value twice
    assert np.allclose(w[1::2], ref, rtol=1e-9, atol=0.0)
    if variant == "filled":
        assert np.round(w[0::2], 3).tolist() == [3.365, 17.585]
    if variant == "empty":  # the preset's closed form, omega_bar^2 = k_D C / (m_D g)
        assert math.isclose(w[0], 4.52, rel_tol=1e-9)


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("omega_bar", [0.7, 3.0, 8.5])
def test_assembled_matrices_are_eqs_16_to_18(paper, variant, omega_bar):
    r = paper.variant(variant)
    s = structure_of(r)
    q = lr.matrices(r.to_dimensionless())
    names = ("journal.x", "journal.y", "disk.x", "disk.y", "ring.x", "ring.y")  # x_B ... y_R
    assert s.dofs == names[: len(q.dofs)]
    m, C, g = r.m, r.C, r.g
    M, D, G, K = s.matrices(r.rad_s(omega_bar))
    K_bar = q.K0 + omega_bar * q.K1 + omega_bar**2 * q.K2
    np.testing.assert_allclose(M / m, q.M, rtol=0, atol=1e-12 * np.abs(q.M).max())
    np.testing.assert_allclose(D * math.sqrt(C / g) / m, q.D + q.G, rtol=0,
                               atol=1e-12 * max(1.0, np.abs(q.D + q.G).max()))  # fmt: skip
    np.testing.assert_allclose(K * C / (m * g), K_bar, rtol=0, atol=1e-12 * np.abs(K_bar).max())
    assert not G.any()  # the planar model has no gyroscopic (per-spin) part
    # and the SI matrices of eqs. (12)-(14) directly
    si = lr.matrices(r)
    w = r.rad_s(omega_bar)
    np.testing.assert_allclose(K, si.K0 + w * si.K1 + w * w * si.K2, rtol=0,
                               atol=1e-12 * np.abs(si.K0).max())  # fmt: skip
    np.testing.assert_allclose(g * M @ np.resize([1.0, 0.0], M.shape[0]), si.gravity, rtol=1e-14)


@pytest.mark.parametrize("variant", VARIANTS)
def test_static_equilibrium_through_the_structure(paper, variant):
    r = paper.variant(variant)
    eq = equilibrium(structure_of(r), r.rad_s(3.0), g=r.g)
    ref = lr.equilibrium(r, 3.0)
    np.testing.assert_allclose(eq.q / r.C, ref.x, rtol=0, atol=1e-9 * np.abs(ref.x).max())
    assert math.isclose(eq.eps[0], ref.eps, rel_tol=1e-9)
    assert math.isclose(math.radians(eq.attitude[0]), ref.gamma, rel_tol=1e-9)
    assert math.isclose(eq.load[0, 0], r.m * r.g, rel_tol=1e-9)  # the half rotor's weight
    assert abs(eq.load[0, 1]) < 1e-9 * r.m * r.g


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("omega_bar", [1.0, 3.0, 6.0])
def test_linearised_eigenvalues_through_the_structure(paper, variant, omega_bar):
    r = paper.variant(variant)
    w = r.rad_s(omega_bar)
    lin, _ = linearised(structure_of(r), w, g=r.g)
    lam = np.linalg.eigvals(_first_order(lin.matrices(w), w)) * r.time_scale  # sqrt(g/C)
    ref = lr.linear_eigenvalues(r, omega_bar)
    assert lam.size == ref.size
    # pair every reference eigenvalue with its nearest one of the structure
    err = [np.abs(lam - z).min() for z in ref]
    assert max(err) <= 1e-8 * np.abs(ref).max(), (max(err), np.abs(ref).max())
    assert math.isclose(lam.real.max(), ref[0].real, rel_tol=0, abs_tol=1e-8 * abs(ref).max())


def test_balanced_onset_through_the_structure(paper):
    r = paper.variant("empty")
    grid = np.array([r.rad_s(w) for w in np.linspace(0.5, 10.0, 20)])
    sm = stability_margin(structure_of(r), grid, g=r.g)
    ref = lr.balanced_stability(r, 0.5, 10.0)
    assert sm.status == "onset" and ref.status == "onset"
    assert math.isclose(sm.onset * r.time_scale, ref.omega, rel_tol=1e-6)
    assert math.isclose(sm.whirl_ratio, ref.whirl_ratio, rel_tol=1e-6)
    assert "oil whirl" in sm.message


@pytest.mark.parametrize("variant", VARIANTS)
def test_campbell_diagram_through_the_structure(paper, variant):
    """Every oscillating mode: damped frequency, log dec and whirl equal the paper's Campbell."""
    r = paper.variant(variant)
    s = structure_of(r)
    wb = np.linspace(0.5, 8.0, 6)
    ref = lr.campbell(r, wb)
    for i, w in enumerate(wb):
        m = modes(s, r.rad_s(w), g=r.g)
        k = np.argsort(ref.frequency[i])[: len(m)]  # NaN (unused slots) sort last
        assert np.isfinite(ref.frequency[i]).sum() == len(m)
        f = m.omega_d * r.time_scale  # sqrt(g/C), as the paper's
        np.testing.assert_allclose(f, ref.frequency[i][k], rtol=1e-10, atol=0.0)
        np.testing.assert_allclose(m.log_dec, ref.log_dec[i][k], rtol=0,
                                   atol=1e-8 * np.abs(ref.log_dec[i][k]).max())  # fmt: skip
        assert list(m.whirl) == ref.whirl[i][k].tolist()
    # the tracked diagram's modes are the paper's modes at every speed (tracking by shape
    # may follow other members where a real pair turns into a mode: the empty rotor at 8)
    n = int(np.isfinite(ref.frequency).sum(axis=1).min())
    cd = campbell(s, [r.rad_s(w) for w in wb], n_modes=n, g=r.g)
    got = cd.frequency * 2 * np.pi * r.time_scale
    for i in range(wb.size):
        err = [np.nanmin(np.abs(ref.frequency[i] - f)) / f for f in got[i]]
        assert max(err) < 1e-10


@pytest.mark.parametrize("variant", VARIANTS)
def test_linear_unbalance_response_through_the_structure(paper, variant):
    r = paper.variant(variant)
    wb = np.array([1.0, 3.0, 4.4, 6.0])
    ref = lr.unbalance_response(r, wb)  # complex 1x amplitudes in clearances
    u = unbalance_response(structure_of(r), [r.rad_s(w) for w in wb], g=r.g)
    np.testing.assert_allclose(u.Q / r.C, ref.X, rtol=0, atol=1e-12 * np.abs(ref.X).max())


def test_what_cannot_take_a_planar_structure_says_so(paper):
    from liquidrotor.structure import draw, reduce_structure
    from liquidrotor.structure.ross import structure_to_ross
    from liquidrotor.structure.toml_form import structure_to_dict

    s = structure_of(paper)
    for fn, where in ((structure_to_dict, "rotor file"), (structure_to_ross, "ROSS"),
                      (lambda x: reduce_structure(x, ["journal"]), "reduce_structure"),
                      (draw, "draw")):  # fmt: skip
        with pytest.raises(ParameterError, match=rf"{where}: springs\[0\] \(Spring 'shaft'\)"):
            fn(s)


def test_imbalance_and_half_rotor(paper):
    s = structure_of(paper)
    (disk,) = s.disks
    assert disk.imbalance == pytest.approx(paper.m_D * paper.e_D, rel=1e-15)
    eqm = paper.variant("equivalent_mass")
    assert structure_of(eqm).disks[0].imbalance == pytest.approx(eqm.m_e * eqm.e_D, rel=1e-15)
    assert len(s.films) == 1 and s.films[0].tag == "bearing"  # the half rotor: one bearing
    assert s.mass == pytest.approx(paper.m, rel=1e-15)


def test_a_dimensionless_rotor_gets_its_structure_in_table_1_units(paper):
    """In units of m, C and sqrt(C/g) the structure's entries are Table 1's groups."""
    q = paper.to_dimensionless()
    s = structure_of(q)
    M, C, G, K = s.matrices(3.0)  # the speed is omega_bar
    assert M[0, 0] == q.m_B and M[2, 2] == q.m_D and M[4, 4] == q.m_R
    assert C[2, 2] == pytest.approx(q.d_a + q.d_xi, rel=1e-15)
    assert C[2, 3] == pytest.approx(-q.d_zeta, rel=1e-15)  # the ring's skew "G" term
    assert K[0, 0] == q.k_D and K[4, 4] == pytest.approx(q.k_R + 3.0 * q.d_zeta, rel=1e-15)
    assert K[4, 5] == pytest.approx(3.0 * q.d_xi, rel=1e-15)  # circulatory: F_x = -d_xi w y
    assert s.films[0].scale == pytest.approx(q.sigma, rel=1e-15)  # film force S_m f
    linear = q.replace(bearing=lr.LinearBearing(K=[[4.0, 0], [0, 4.0]], units="dimensionless"))
    with pytest.raises(ParameterError, match="Dimensionless rotor on a linear bearing"):
        structure_of(linear)
    assert lr.matrices(linear).K0[2, 2] == q.k_D + q.k_R  # its matrices need no film
    with pytest.raises(ParameterError, match="Dimensional or Dimensionless"):
        structure_of("rotor")


# ------------------------------------------------------------------ the lumped elements alone
def test_spring_between_two_masses_closed_form():
    """Two masses on a spring, one on a stiff spring to ground: the closed form of 2 dof."""
    k, k0, m1, m2 = 3.0e5, 1.0e6, 2.0, 5.0
    s = Structure([Node("a", 0.0), Node("b", 1.0)], (),
                  point_masses=[PointMass("a", m1), PointMass("b", m2)],
                  springs=[Spring("a", "b", k=k)],
                  bearings=[lr.structure.BearingElement("a", kxx=k0)], planar=True)  # fmt: skip
    M, _, _, K = s.matrices()
    w2 = np.sort(scipy.linalg.eigh(K, M, eigvals_only=True))[::2]
    a, b, c = m1 * m2, -(m1 * k + m2 * (k + k0)), k * k0  # det(K - w^2 M) in one direction
    ref = np.sort(np.roots([a, b, c]).real)
    np.testing.assert_allclose(w2, ref, rtol=1e-12)


def test_ring_blocks_act_on_the_relative_motion():
    r = RingFilling("disk", m=1.0, k=10.0, xi=2.0, zeta=1.0, R=0.1, k2=0.5)
    C, K = r.blocks(7.0)
    rigid = np.array([1.0, 0.3, 1.0, 0.3])  # ring moving with the disk: no force
    assert np.allclose(C @ rigid, 0.0) and np.allclose(K @ rigid, 0.0)
    L = 2 * math.pi * 0.1
    assert K[0, 0] == pytest.approx(10.0 + 0.5 * 49.0 + 7.0 * 1.0 * L)
    assert K[0, 1] == pytest.approx(7.0 * 2.0 * L)  # circulatory d_xi Omega
    assert C[0, 1] == pytest.approx(-1.0 * L)  # the "gyroscopic" d_zeta J


@pytest.mark.parametrize(
    ("build", "match"),
    [
        (lambda: Spring("a", "b", k=-1.0), r"Spring 'a'-'b': k must be >= 0"),
        (lambda: Spring("a", "a", k=1.0), r"Spring 'a'-'a': left and right are the same"),
        (lambda: Spring("a", "b", k=1.0, c=float("nan")), r"Spring 'a'-'b': c must be finite"),
        (lambda: Damper("d", c=-2.0), r"Damper at node 'd': c must be >= 0"),
        (lambda: RingFilling("d", m=0.0, k=1.0, xi=0.0, zeta=0.0, R=0.1),
         r"RingFilling at node 'd': m must be > 0"),
        (lambda: RingFilling("d", m=1.0, k=0.0, xi=0.0, zeta=0.0, R=0.1),
         r"RingFilling at node 'd': k must be > 0"),
        (lambda: RingFilling("d", m=1.0, k=1.0, xi=-1.0, zeta=0.0, R=0.1),
         r"RingFilling at node 'd': xi must be >= 0"),
    ],
)  # fmt: skip
def test_bad_elements_name_themselves(build, match):
    with pytest.raises(ParameterError, match=match):
        build()


def _planar(**kw):
    base = dict(nodes={"a": 0.0, "b": 1.0}, shaft=(),
                point_masses=[PointMass("a", 1.0), PointMass("b", 1.0)],
                springs=[Spring("a", "b", k=1.0)], planar=True)  # fmt: skip
    base.update(kw)
    return Structure(**base)


def test_bad_planar_structures_name_the_element():
    with pytest.raises(ParameterError, match=r"springs\[0\].*unknown node 'c'"):
        _planar(springs=[Spring("a", "c", k=1.0)])
    with pytest.raises(ParameterError, match=r"dampers\[0\].*unknown node 'bb'.*'b'"):
        _planar(dampers=[Damper("bb", c=1.0)])
    with pytest.raises(ParameterError, match=r"disks\[0\].*planar.*Id and Ip must be 0"):
        _planar(disks=[Disk("b", m=1.0, Id=0.1, Ip=0.0)])
    with pytest.raises(ParameterError, match=r"shaft\[0\]: a planar structure has no shaft"):
        _planar(shaft=[ShaftElement("a", "b", d_out=0.05)])
    with pytest.raises(ParameterError, match=r"nodes\[2\]: node 'c' carries no element"):
        _planar(nodes={"a": 0.0, "b": 1.0, "c": 2.0})
    ring = RingFilling("b", m=1.0, k=1.0, xi=0.0, zeta=0.0, R=0.1, name="a")
    with pytest.raises(ParameterError, match=r"rings\[0\].*name 'a' is already a node"):
        _planar(rings=[ring])
    with pytest.raises(ParameterError, match="film@a"):  # a station keeps its own messages
        FilmBearingStation("a", lr.ShortBearing(), R=0.01, B=0.005, C=-1e-5, eta=0.01,
                           tag="film@a")  # fmt: skip


def test_planar_dofs_and_ring_dofs():
    s = _planar(rings=[RingFilling("b", m=0.5, k=1.0, xi=0.0, zeta=0.0, R=0.1)])
    assert s.dofs == ("a.x", "a.y", "b.x", "b.y", "ring_b.x", "ring_b.y")
    assert s.mass == pytest.approx(2.5)
