"""The paper's rotor through the general structural model gives today's results to round-off.

``structure_of(rotor)`` builds the paper's half rotor from elements (journal point mass in a
film station, shaft spring, disk with damper, liquid ring). Its linear results are compared with
the paper's functions, which take the same structure's matrices and film station by another
route (the bearing's closed-form static journal and the film's Jacobian in eq. 15a's
first-order form, against the structure's Newton equilibrium and its linearised
BearingElement): the fixed-bearing frequencies (also against the preset's closed form
k_D C / (m_D g) = 4.52^2), the matrices of eqs. (16)-(18), the static equilibrium (the
bearing's closed-form static journal position against the structure's Newton solution), the
eigenvalues of the linearisation and the balanced onset of oil whirl.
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
    M, C, _, K = s.matrices(3.0)  # the speed is omega_bar
    assert M[0, 0] == q.m_B and M[2, 2] == q.m_D and M[4, 4] == q.m_R
    assert C[2, 2] == pytest.approx(q.d_a + q.d_xi, rel=1e-15)
    assert C[2, 3] == pytest.approx(-q.d_zeta, rel=1e-15)  # the ring's skew "G" term
    assert K[0, 0] == q.k_D and K[4, 4] == pytest.approx(q.k_R + 3.0 * q.d_zeta, rel=1e-15)
    assert K[4, 5] == pytest.approx(3.0 * q.d_xi, rel=1e-15)  # circulatory: F_x = -d_xi w y
    assert s.films[0].scale == pytest.approx(q.sigma, rel=1e-15)  # film force S_m f
    linear = q.replace(bearing=lr.LinearBearing(K=[[4.0, 0], [0, 4.0]], units="dimensionless"))
    st = structure_of(linear).films[0]  # Table 1's coefficients are the structure's own
    assert st.force(0.25, 0.0, speed=3.0) == pytest.approx((-1.0, 0.0), rel=1e-15)  # -K x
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


# ------------------------------------------------------------------ one path
def test_the_papers_functions_run_through_the_structure(paper, monkeypatch):
    """The matrices of every paper analysis are assembled by Structure (spied on)."""
    calls = {"matrices": 0, "stiffness_terms": 0}
    for name in calls:
        original = getattr(Structure, name)

        def spy(self, *a, _f=original, _n=name, **kw):
            calls[_n] += 1
            return _f(self, *a, **kw)

        monkeypatch.setattr(Structure, name, spy)
    views = {
        "matrices": lambda: lr.matrices(paper),
        "fixed_bearing_frequencies": lambda: lr.fixed_bearing_frequencies(paper),
        "equilibrium": lambda: lr.equilibrium(paper, 3.0),
        "linear_eigenvalues": lambda: lr.linear_eigenvalues(paper, 3.0),
        "campbell": lambda: lr.campbell(paper, [2.0, 3.0]),
        "stability_margin": lambda: lr.stability_margin(paper, 3.0),
        "unbalance_response": lambda: lr.unbalance_response(paper, [3.0]),
        "runup system": lambda: lr.DimensionalSystem(paper),
    }
    for what, call in views.items():
        before = dict(calls)
        call()
        assert calls["matrices"] > before["matrices"], what
        if what != "fixed_bearing_frequencies":  # which needs no speed: matrices(0) alone
            assert calls["stiffness_terms"] > before["stiffness_terms"], what


def test_no_module_keeps_a_laval_assembly():
    """Outside the structure package nothing writes the rotor's stiffness into a matrix.

    A private assembly shows as Kronecker blocks of eqs. (13)-(14), a diagonal mass matrix of
    the Laval masses, or the shaft stiffness k_D put into matrix entries.
    """
    import re
    from pathlib import Path

    root = Path(lr.__file__).parent
    patterns = [re.compile(r"np\.kron\("), re.compile(r"np\.diag\(\[\s*\w*\.?m_B\b"),
                re.compile(r"^\s*\w+\[[^\]]+\](\s*,\s*\w+\[[^\]]+\])*\s*[-+]?=.*\bk_D\b"),
                re.compile(r"\bring_blocks\b")]  # fmt: skip
    found = set()
    for path in root.rglob("*.py"):
        rel = path.relative_to(root).as_posix()
        if rel.startswith("structure/"):
            continue
        for line in path.read_text().splitlines():
            if any(p.search(line) for p in patterns):
                found.add(rel)
    assert not found, sorted(found)


def test_paper_rotor_options_of_general_rotors_are_refused(paper):
    with pytest.raises(ParameterError, match="campbell: n_modes apply only to a general rotor"):
        lr.campbell(paper, [2.0], n_modes=3)
    with pytest.raises(ParameterError, match="equilibrium: g apply only"):
        lr.equilibrium(paper, 3.0, g=9.81)


# ------------------------------------------------------------------ the top level on any rotor
def _jeffcott(m=12.0, k=3.0e6, c=0.0, me=None):
    """One node with a mass on isotropic springs (and dampers): the Jeffcott rotor."""
    from liquidrotor.structure import BearingElement

    return Structure({"a": 0.0}, (), point_masses=[PointMass("a", m)],
                     bearings=[BearingElement("a", kxx=k, cxx=c)], planar=True)  # fmt: skip


def test_top_level_campbell_of_a_jeffcott_rotor_is_the_closed_form():
    m, k, c = 12.0, 3.0e6, 240.0
    wn = math.sqrt(k / m)
    zeta = c / (2.0 * math.sqrt(k * m))
    cd = lr.campbell(_jeffcott(m, k, c), lr.Q_([0.0, 3000.0, 6000.0], "rpm"), n_modes=2)
    np.testing.assert_allclose(cd.frequency * 2 * np.pi, wn * math.sqrt(1 - zeta**2),
                               rtol=1e-12)  # fmt: skip
    np.testing.assert_allclose(cd.log_dec, 2 * np.pi * zeta / math.sqrt(1 - zeta**2), rtol=1e-9)
    sm = lr.stability_margin(_jeffcott(m, k, c), [100.0, 200.0])
    assert sm.status == "stable" and sm.onset is None
    np.testing.assert_allclose(sm.log_dec, 2 * np.pi * zeta / math.sqrt(1 - zeta**2), rtol=1e-9)
    with pytest.raises(ParameterError, match="without a threshold"):
        lr.stability_margin(_jeffcott(m, k, c), [100.0, 200.0], threshold=0.2)


def test_top_level_unbalance_response_of_a_jeffcott_rotor_is_the_closed_form():
    from liquidrotor.structure import Imbalance

    m, k, c, me = 12.0, 3.0e6, 240.0, 1.0e-4
    w = np.array([100.0, 500.0, 800.0])
    r = lr.unbalance_response(_jeffcott(m, k, c), w, imbalances=[Imbalance("a", me)])
    X = me * w**2 / (k - m * w**2 + 1j * c * w)  # force me w^2 e^{i w t} along x
    np.testing.assert_allclose(r.at("a.x"), X, rtol=1e-12)
    np.testing.assert_allclose(r.at("a.y"), -1j * X, rtol=1e-12)  # forward circle
    with pytest.raises(ParameterError, match="linear response only"):
        lr.unbalance_response(_jeffcott(), w, method="nonlinear")


def _short_bearing_eps(load, eta, speed, R, B, C):
    """Ocvirk's short bearing: eps of a load W = eta w R B^3/(4 C^2) eps sqrt(pi^2 (1 - eps^2)
    + 16 eps^2) / (1 - eps^2)^2 (Guembel condition), by bisection."""
    from scipy.optimize import brentq

    s = eta * speed * R * B**3 / (4 * C**2)

    def excess(e):
        return s * e * math.sqrt(math.pi**2 * (1 - e * e) + 16 * e * e) / (1 - e * e) ** 2 - load

    return brentq(excess, 1e-12, 1 - 1e-9, xtol=1e-15, rtol=1e-15)


def test_top_level_equilibrium_and_coefficients_of_a_rotor_on_two_short_bearings():
    """A symmetric rotor on two short bearings: each carries half the weight (Ocvirk's eps and
    attitude); the coefficients are the finite-difference slopes of the film force."""
    b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    s = Structure({"A": 0.0, "M": 0.3, "B": 0.6},
                  [ShaftElement("A", "M", d_out=0.1), ShaftElement("M", "B", d_out=0.1)],
                  disks=[Disk("M", m=30.0, Id=0.2, Ip=0.4)],
                  films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])  # fmt: skip
    speed = 3000 * math.pi / 30
    eq = lr.equilibrium(s, lr.Q_(3000, "rpm"))
    W = s.mass * 9.80665
    eps = _short_bearing_eps(W / 2, b["eta"], speed, b["R"], b["B"], b["C"])
    np.testing.assert_allclose(eq.eps, eps, rtol=1e-9)
    phi = math.degrees(math.atan(math.pi * math.sqrt(1 - eps**2) / (4 * eps)))
    np.testing.assert_allclose(eq.attitude, phi, rtol=1e-8)
    assert eq.load[:, 0].sum() == pytest.approx(W, rel=1e-10)
    sc = lr.bearing_coefficients(s, [speed, 1.5 * speed])
    assert sc.status == "ok" and sc.stations == ("film@A", "film@B")
    st = s.films[0]
    x, y = eq.position[0]
    h = 1e-7 * st.C
    for j, (dx, dy) in enumerate(((h, 0.0), (0.0, h))):
        fp = np.array(st.force(x + dx, y + dy, speed=speed))
        fm = np.array(st.force(x - dx, y - dy, speed=speed))
        np.testing.assert_allclose(sc.K[0, 0][:, j], -(fp - fm) / (2 * h), rtol=1e-6)
    for j, (du, dv) in enumerate(((h, 0.0), (0.0, h))):
        fp = np.array(st.force(x, y, du, dv, speed=speed))
        fm = np.array(st.force(x, y, -du, -dv, speed=speed))
        np.testing.assert_allclose(sc.C[0, 0][:, j], -(fp - fm) / (2 * h), rtol=1e-6,
                                   atol=1e-9 * np.abs(sc.C[0, 0]).max())  # fmt: skip
    ds = sc.to_dataset()
    assert ds["kxy"].dims == ("speed", "station") and ds["cyy"].attrs["units"] == "N s/m"
    assert float(ds["kxy"][0, 1]) == sc.coefficient("film@B", "kxy")[0]
    assert len(sc.table()) == 4 and len(sc.plot().axes) == 2
    with pytest.raises(ParameterError, match="no film stations"):
        lr.bearing_coefficients(_jeffcott(), 100.0)


def test_papers_bearing_coefficients_through_its_structure(paper):
    """The paper's one bearing as a structure's film station: the same eight coefficients."""
    ref = lr.bearing_coefficients(paper, 3.0)
    sc = lr.bearing_coefficients(structure_of(paper), paper.rad_s(3.0), g=paper.g)
    np.testing.assert_allclose(sc.K[0, 0], ref.K, rtol=0, atol=1e-8 * np.abs(ref.K).max())
    np.testing.assert_allclose(sc.C[0, 0], ref.D, rtol=0, atol=1e-8 * np.abs(ref.D).max())


def test_papers_periodic_problems_run_on_the_structure_engine():
    """One path: the paper's forced, two-parameter and whirl problems are its structure's on
    the general engine (no Laval kernel beside it), and a rigid bearing's pinned journal is
    refused where a consistent mass matrix couples it."""
    from liquidrotor.analyses import periodic
    from liquidrotor.analyses.branches import rotor_problem2
    from liquidrotor.analyses.structure_periodic import structure_forced_rhs
    from liquidrotor.analyses.whirl import whirl_problem
    from liquidrotor.structure import FilmBearingStation, ShaftElement, Structure

    eqm = lr.presets.paper().variant("equivalent_mass")
    for prob in (periodic.rotor_problem(eqm), periodic.rotor_problem(eqm, "sigma", 3.0),
                 rotor_problem2(eqm), whirl_problem(eqm)):  # fmt: skip
        assert prob.rhs is structure_forced_rhs
    assert not any(hasattr(periodic, k) for k in ("rotor_rhs", "rotor_flow", "system_args"))
    s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
                  films=[FilmBearingStation("A", lr.RigidBearing(), R=0.05, B=0.03, C=1e-4,
                                            eta=0.1)])  # fmt: skip
    with pytest.raises(ParameterError, match="coupled by the mass matrix"):
        lr.find_periodic_orbit(s, 30.0)
