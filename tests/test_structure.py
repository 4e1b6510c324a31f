"""The finite-element structure of general rotors against literature and closed forms.

* Friswell, Penny, Garvey and Lees, *Dynamics of Rotating Machines* (2010), Example 5.9.1 (two
  disks between bearings) and 5.9.9 (overhung disk): the lateral natural frequencies at 0 and
  4000 rpm to the printed digits. ROSS's test of 5.9.1 lists 650.41 rad/s, which is not
  lateral: it is the first torsional mode of the same shaft and disks (computed here with a
  torsional model of its own), speed-independent, and absent from the lateral model.
* The uniform element's matrices against the closed forms of Friswell et al. sec. 5.4
  (Przemieniecki's Timoshenko matrices); rigid-body identities of the gyroscopic matrix.
* A pinned-pinned Timoshenko beam against its closed-form frequency equation, converged with
  the element count.
* A rigid rotor on isotropic springs: the cylindrical frequency and the gyroscopic split of
  the conical mode (a quadratic in omega with I_p Omega), through a crossing in the Campbell
  diagram; the same rotor on pedestals against the closed form of the two-mass chain.
* Bad input: each a ParameterError naming the element, its index and key.
"""

import math

import numpy as np
import pytest
import scipy.linalg

import liquidrotor as lr
from liquidrotor.structure import (
    STEEL,
    BearingElement,
    Disk,
    Material,
    PointMass,
    ShaftElement,
    Structure,
    Support,
    campbell,
    modes,
    shear_coefficient,
)

RPM4000 = 4000.0 * math.pi / 30.0


def _shaft(n_el, length=1.5, **kw):
    nodes = {f"n{i}": length * i / n_el for i in range(n_el + 1)}
    return nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05, **kw) for i in range(n_el)]


def example_5_9_1():
    """6 elements, Ø50 mm x 1.5 m, disks Ø0.28 and Ø0.35 x 0.07 m at 0.5 and 1.0 m, 1 MN/m."""
    nodes, shaft = _shaft(6)
    disks = [Disk.from_geometry("n2", STEEL, 0.07, 0.05, 0.28),
             Disk.from_geometry("n4", STEEL, 0.07, 0.05, 0.35)]  # fmt: skip
    return Structure(nodes, shaft, disks, [BearingElement("n0", kxx=1e6),
                                           BearingElement("n6", kxx=1e6)])  # fmt: skip


def example_5_9_9():
    """The same shaft, one Ø0.35 m disk at the free end 1.5 m, bearings of 10 MN/m at 0 and 1 m."""
    nodes, shaft = _shaft(6)
    disks = [Disk.from_geometry("n6", STEEL, 0.07, 0.05, 0.35)]
    return Structure(nodes, shaft, disks, [BearingElement("n0", kxx=1e7),
                                           BearingElement("n4", kxx=1e7)])  # fmt: skip


# ---------------------------------------------------------------- Friswell's examples
@pytest.mark.parametrize(
    ("build", "speed", "book"),
    [
        (example_5_9_1, 0.0, [86.66, 86.66, 274.31, 274.31, 716.78, 716.78]),
        (example_5_9_1, RPM4000, [85.39, 87.80, 251.78, 294.71, 600.18]),
        (example_5_9_9, 0.0, [90.14, 90.14, 630.73, 630.73, 830.43, 830.43]),
        (example_5_9_9, RPM4000, [76.19, 103.91, 565.99, 634.23, 647.75, 1174.2]),
    ],
)
def test_friswell_examples_to_the_printed_digits(build, speed, book):
    m = modes(build(), speed)
    got = m.omega_d[: len(book)]
    # within one unit of the last printed digit (716.786 is printed 716.78)
    np.testing.assert_allclose(got, book, rtol=0, atol=0.01)
    assert np.all(m.log_dec[: len(book)] == pytest.approx(0.0, abs=1e-6))  # undamped
    # gyroscopic stiffening: each pair splits into a falling backward and a rising forward mode
    if speed > 0:
        assert m.whirl[:4] == ("backward", "forward", "backward", "forward")


def test_the_650_mode_of_ross_list_is_torsional_not_lateral():
    """ROSS's 6-dof model lists 650.41 rad/s at 0 and 4000 rpm: the torsional mode."""
    G, rho, d, n = STEEL.G_s, STEEL.rho, 0.05, 6
    J, L = math.pi * d**4 / 32.0, 1.5 / n
    K, M = np.zeros((n + 1, n + 1)), np.zeros((n + 1, n + 1))
    for i in range(n):  # linear torsion elements, consistent polar inertia
        K[i:i + 2, i:i + 2] += G * J / L * np.array([[1.0, -1.0], [-1.0, 1.0]])
        M[i:i + 2, i:i + 2] += rho * J * L / 6.0 * np.array([[2.0, 1.0], [1.0, 2.0]])
    for node, do in ((2, 0.28), (4, 0.35)):  # the disks' polar moments (annuli on a 50 mm bore)
        m = rho * math.pi * 0.07 * (do**2 - d**2) / 4.0
        M[node, node] += m * (do**2 + d**2) / 8.0
    w = np.sqrt(np.abs(scipy.linalg.eigh(K, M, eigvals_only=True)))
    assert w[1] == pytest.approx(650.41, abs=0.005)  # w[0]: free rotation
    for speed in (0.0, RPM4000):
        assert np.min(np.abs(modes(example_5_9_1(), speed).omega_d - 650.41)) > 20.0


def test_friswell_through_the_sparse_solver():
    m = modes(example_5_9_1(), RPM4000, n_modes=5, method="sparse")
    np.testing.assert_allclose(m.omega_d, [85.39, 87.80, 251.78, 294.71, 600.18], atol=0.01)


def test_speed_as_a_quantity():
    a = modes(example_5_9_9(), lr.Q_(4000, "rpm"), n_modes=2)
    np.testing.assert_allclose(a.omega_d, [76.19, 103.91], atol=0.01)
    assert a.frequency == pytest.approx(a.omega_d / (2 * math.pi))


# ---------------------------------------------------------------- the element
def _friswell_plane(rho, A, I, E, L, phi):
    """Friswell et al. sec. 5.4 / Przemieniecki: (w1, psi1, w2, psi2), psi = dw/dz."""
    a, b, c = 312 + 588 * phi + 280 * phi**2, (44 + 77 * phi + 35 * phi**2) * L, \
        108 + 252 * phi + 140 * phi**2  # fmt: skip
    d, e, f = (26 + 63 * phi + 35 * phi**2) * L, (8 + 14 * phi + 7 * phi**2) * L**2, \
        (6 + 14 * phi + 7 * phi**2) * L**2  # fmt: skip
    MT = rho * A * L / (840 * (1 + phi) ** 2) * np.array(
        [[a, b, c, -d], [b, e, d, -f], [c, d, a, -b], [-d, -f, -b, e]])
    g, h, k = (3 - 15 * phi) * L, (4 + 5 * phi + 10 * phi**2) * L**2, \
        (-1 - 5 * phi + 5 * phi**2) * L**2  # fmt: skip
    MR = rho * I / (30 * (1 + phi) ** 2 * L) * np.array(
        [[36, g, -36, g], [g, h, -g, k], [-36, -g, 36, -g], [g, k, -g, h]])
    K = E * I / ((1 + phi) * L**3) * np.array(
        [[12, 6 * L, -12, 6 * L], [6 * L, (4 + phi) * L**2, -6 * L, (2 - phi) * L**2],
         [-12, -6 * L, 12, -6 * L], [6 * L, (2 - phi) * L**2, -6 * L, (4 + phi) * L**2]])
    return MT, MR, K


@pytest.mark.parametrize(("d_in", "L"), [(0.0, 0.25), (0.03, 0.1)])
def test_uniform_element_against_the_closed_form_matrices(d_in, L):
    e = ShaftElement("a", "b", d_out=0.05, d_in=d_in)
    M, K, G = e.matrices(L)
    A, I = math.pi * (0.05**2 - d_in**2) / 4, math.pi * (0.05**4 - d_in**4) / 64
    kappa = shear_coefficient(d_in, 0.05, STEEL.E / (2 * STEEL.G_s) - 1)
    phi = 12 * STEEL.E * I / (kappa * STEEL.G_s * A * L**2)
    MT, MR, Kp = _friswell_plane(STEEL.rho, A, I, STEEL.E, L, phi)
    px, py = [0, 3, 4, 7], [1, 2, 5, 6]  # x-z plane: (x, theta_y); y-z plane: (y, -theta_x)
    sy = np.diag([1.0, -1.0, 1.0, -1.0])
    for Mat, ref in ((M, MT + MR), (K, Kp)):
        np.testing.assert_allclose(Mat[np.ix_(px, px)], ref, rtol=1e-12, atol=1e-9 * abs(ref).max())
        np.testing.assert_allclose(Mat[np.ix_(py, py)], sy @ ref @ sy, rtol=1e-12,
                                   atol=1e-9 * abs(ref).max())  # fmt: skip
        assert np.abs(Mat[np.ix_(px, py)]).max() < 1e-12 * abs(ref).max()  # planes uncoupled
    # gyroscopic: skew, and a rigid tilt rate about y drives the tilt about x with the polar
    # inertia rho J L of the element (rigid motions are interpolated exactly)
    np.testing.assert_allclose(G, -G.T, atol=1e-15)
    r_beta = np.array([0, 0, 0, 1, L, 0, 0, 1.0])  # theta_y = 1, x = z
    r_alpha = np.array([0, 0, 1, 0, 0, -L, 1, 0.0])  # theta_x = 1, y = -z
    assert r_alpha @ G @ r_beta == pytest.approx(2 * STEEL.rho * I * L, rel=1e-12)
    assert r_beta @ M @ r_beta == pytest.approx(STEEL.rho * (A * L**3 / 3 + I * L), rel=1e-12)


def test_hutchinson_and_cowper_coefficients():
    # solid circle: Cowper 6 (1 + nu) / (7 + 6 nu), Hutchinson 6 (1 + nu)^2 / (7 + 12 nu + 4 nu^2)
    nu = 0.3
    assert shear_coefficient(0, 1, nu) == pytest.approx(6 * 1.3 / (7 + 1.8))
    assert shear_coefficient(0, 1, nu, "hutchinson") == pytest.approx(
        6 * 1.3**2 / (7 + 3.6 + 0.36))
    # thin-walled tube: Cowper 2 (1 + nu) / (4 + 3 nu)
    assert shear_coefficient(0.99999, 1, nu) == pytest.approx(2 * 1.3 / (4 + 0.9), rel=1e-4)


def test_layers_add_up_and_conical_mass():
    """A solid core and a sleeve on one span weigh and bend like the full section."""
    core = ShaftElement("a", "b", d_out=0.03, shear=False)
    sleeve = ShaftElement("a", "b", d_out=0.05, d_in=0.03, shear=False)
    full = ShaftElement("a", "b", d_out=0.05, shear=False)
    m3, k3, g3 = full.matrices(0.2)
    s = Structure({"a": 0.0, "b": 0.2}, [core, sleeve])
    mats = s.matrices()
    for a, b in ((mats.M, m3), (mats.K, k3), (mats.G, g3)):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * abs(b).max())
    cone = ShaftElement("a", "b", d_out=0.04, d_out_right=0.06)
    L = 0.3  # truncated cone: pi L (R^2 + R r + r^2) / 3
    assert cone.mass(L) == pytest.approx(STEEL.rho * math.pi * L * (0.03**2 + 0.03 * 0.02
                                                                    + 0.02**2) / 3)  # fmt: skip


# ---------------------------------------------------------------- Timoshenko closed form
def _timoshenko_pinned(n, L, E, G, rho, kappa, A, I):
    """Lower root of the Timoshenko frequency equation of a simply supported beam, mode n."""
    k = n * math.pi / L
    a = rho**2 * I / (kappa * G)
    b = -(rho * A + rho * I * k**2 * (1 + E / (kappa * G)))
    c = E * I * k**4
    return math.sqrt((-b - math.sqrt(b * b - 4 * a * c)) / (2 * a))


def test_pinned_pinned_beam_against_the_timoshenko_closed_form():
    L, d = 0.6, 0.08  # stubby: shear and rotary inertia lower mode 3 by ~10 %
    A, I = math.pi * d**2 / 4, math.pi * d**4 / 64
    kappa = shear_coefficient(0.0, d, STEEL.nu)
    exact = [_timoshenko_pinned(n, L, STEEL.E, STEEL.G_s, STEEL.rho, kappa, A, I)
             for n in (1, 2, 3)]  # fmt: skip
    euler = [(n * math.pi / L) ** 2 * math.sqrt(STEEL.E * I / (STEEL.rho * A)) for n in (1, 2, 3)]
    assert exact[2] < 0.92 * euler[2]
    found = []
    for n_el in (8, 16, 32, 64):
        nodes = {f"n{i}": L * i / n_el for i in range(n_el + 1)}
        s = Structure(nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=d, gyroscopic=False)
                              for i in range(n_el)])  # fmt: skip
        M, _, _, K = s.matrices()
        fixed = [s.dof_index(f"{nd}.{q}") for nd in ("n0", f"n{n_el}") for q in ("x", "y")]
        keep = np.setdiff1d(np.arange(s.n_dof), fixed)
        w = np.sqrt(scipy.linalg.eigh(K[np.ix_(keep, keep)], M[np.ix_(keep, keep)],
                                      eigvals_only=True))  # fmt: skip
        np.testing.assert_allclose(w[0:6:2], w[1:6:2], rtol=1e-10)  # the two planes
        found.append(w[0:6:2])
    err = np.abs(np.array(found) / exact - 1.0)
    assert err[-1].max() < 2e-4
    # second order: with many elements phi ~ 1/h^2 grows and the displacement interpolation
    # tends to linear, so the consistent translational mass converges like h^2
    order = np.log2(err[:-1] / err[1:])
    assert np.all((order > 1.9) & (order < 2.1))
    richardson = (4.0 * found[-1] - found[-2]) / 3.0
    np.testing.assert_allclose(richardson, exact, rtol=2e-6)


# ---------------------------------------------------------------- gyroscopic splitting
def _rigid_rotor(supports=()):
    """Two disks on a massless, practically rigid shaft between two isotropic springs."""
    rigid = Material("rigid", E=1e16, rho=0.0, G_s=4e15)
    link = [s.name for s in supports] or [None, None]
    return Structure(
        {"a": 0.0, "b": 0.5},
        [ShaftElement("a", "b", d_out=0.05, material=rigid)],
        disks=[Disk("a", m=10.0, Id=0.05, Ip=0.1), Disk("b", m=10.0, Id=0.05, Ip=0.1)],
        bearings=[BearingElement("a", kxx=1e6, link=link[0]),
                  BearingElement("b", kxx=1e6, link=link[1])],
        supports=supports,
    )  # fmt: skip


def _conical(speed):
    Id, Ip, kt = 2 * (0.05 + 10.0 * 0.25**2), 0.2, 2 * 1e6 * 0.25**2
    root = math.sqrt((Ip * speed) ** 2 + 4 * Id * kt)
    return (root - Ip * speed) / (2 * Id), (root + Ip * speed) / (2 * Id)  # backward, forward


def test_gyroscopic_splitting_of_a_rigid_rotor():
    """Conical mode: Id w^2 -/+ Ip Omega w - k_t = 0; the cylindrical mode sqrt(2k / 2m)."""
    cyl = math.sqrt(2e6 / 20.0)
    for speed in (0.0, 500.0, 3000.0):
        m = modes(_rigid_rotor(), speed, n_modes=4)
        bw, fw = _conical(speed)
        want = sorted([(cyl, "?"), (cyl, "?"), (bw, "backward"), (fw, "forward")])
        np.testing.assert_allclose(m.omega_d, [w for w, _ in want], rtol=1e-5)
        for (_, kind), got in zip(want, m.whirl, strict=True):
            assert kind in ("?", got)
        assert set(m.whirl) <= {"forward", "backward"}


def test_campbell_follows_the_forward_mode_through_a_crossing():
    speeds = np.linspace(0.0, 3000.0, 31)
    cd = campbell(_rigid_rotor(), speeds, n_modes=4)
    closed = np.array([_conical(w) for w in speeds])
    fwd = [int(np.argmax(cd.omega_d[-1]))]
    assert cd.whirl[-1, fwd[0]] == "forward"
    # the forward conical mode starts below the cylindrical pair (304 < 316 rad/s), crosses it
    np.testing.assert_allclose(cd.omega_d[:, fwd[0]], closed[:, 1], rtol=1e-5)
    bwd = int(np.argmin(cd.omega_d[-1]))
    np.testing.assert_allclose(cd.omega_d[:, bwd], closed[:, 0], rtol=1e-5)
    assert cd.mac[1:, [fwd[0], bwd]].min() > 0.99
    ds = cd.to_dataset()
    assert ds["frequency"].attrs["units"] == "Hz" and ds.sizes == {"speed": 31, "track": 4}


def test_rotor_on_pedestals_against_the_two_mass_chain():
    """Cylindrical mode on pedestals: 2m x'' + 2k (x - u) = 0, m_s u'' + k (u - x) + k_s u = 0."""
    ms, ks = 5.0, 4e6
    s = _rigid_rotor((Support("pa", m=ms, kxx=ks), Support("pb", m=ms, kxx=ks)))
    k, m = 1e6, 10.0  # det [[2k - 2m w^2, -2k], [-k, k + ks - ms w^2]] = 0, a quadratic in w^2
    a, b, c = 2 * m * ms, -(2 * m * (k + ks) + 2 * k * ms), 2 * k * (k + ks) - 2 * k * k
    w2 = np.roots([a, b, c])
    got = modes(s, 0.0).omega_d
    for w in np.sqrt(w2):
        assert np.min(np.abs(got - w)) < 1e-6 * w
    assert s.dofs[-4:] == ("pa.x", "pa.y", "pb.x", "pb.y")


# ---------------------------------------------------------------- stations and results
def test_bearing_tables_interpolate_without_smoothing():
    b = BearingElement("n0", kxx=[1e6, 3e6, 4e6], kxy=[0.0, -2e5, 1e5], cxx=[10, 20, 20],
                       speeds=[100.0, 200.0, 400.0])  # fmt: skip
    K, C = b.at(150.0)
    assert K[0, 0] == 2e6 and K[0, 1] == -1e5 and C[0, 0] == 15 and K[1, 1] == 2e6
    assert b.at(50.0)[0][0, 0] == 1e6 and b.at(1e4)[0][0, 0] == 4e6  # held beyond the ends
    p = BearingElement("n0", kxx=[1e6, 3e6, 4e6], speeds=[100.0, 200.0, 400.0],
                       interpolation="pchip")  # fmt: skip
    vals = [p.at(w)[0][0, 0] for w in np.linspace(100, 400, 61)]
    assert p.at(200.0)[0][0, 0] == pytest.approx(3e6, rel=1e-15)
    assert np.all(np.diff(vals) >= 0) and max(vals) <= 4e6 * (1 + 1e-12)  # monotone: no overshoot
    strict = BearingElement("n0", kxx=[1e6, 2e6], speeds=[100.0, 200.0], outside="error")
    with pytest.raises(lr.ParameterError, match="outside its table"):
        strict.at(50.0)


def test_modes_results():
    m = modes(example_5_9_1(), RPM4000, n_modes=4)
    ds = m.to_dataset()
    assert ds["frequency"].attrs["units"] == "Hz" and ds.attrs["speed_units"] == "rad/s"
    assert list(ds["whirl"].values) == ["backward", "forward", "backward", "forward"]
    X, Y = m.node_shape(1)  # the forward mode: circular orbits, Y = -i X
    np.testing.assert_allclose(Y, -1j * X, atol=1e-9)
    fig = m.plot(n=2)
    assert len(fig.axes) == 2
    assert len(campbell(example_5_9_1(), [0.0, RPM4000], n_modes=2).plot().axes) == 2
    s = example_5_9_1()
    assert s.dofs[s.dof_index("n4.theta_y")] == "n4.theta_y"
    assert s.mass == pytest.approx(STEEL.rho * math.pi * (0.05**2 / 4 * 1.5 + 0.07 / 4 * (
        0.28**2 + 0.35**2 - 2 * 0.05**2)))  # fmt: skip


# ---------------------------------------------------------------- bad input
def _base(**kw):
    nodes, shaft = _shaft(2, 1.0)
    args = {"nodes": nodes, "shaft": shaft, "bearings": [BearingElement("n0", kxx=1e6)]}
    args.update(kw)
    return Structure(**args)


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda: _base(disks=[Disk("n1", 1, 0.1, 0.2), Disk("n7", 1, 0.1, 0.2)]),
         r"disks\[1\] \(Disk at node 'n7'\): unknown node 'n7'"),
        (lambda: _base(bearings=[BearingElement("n0", kxx=1), BearingElement("n22", kxx=1)]),
         r"bearings\[1\].*unknown node 'n22' \(did you mean 'n2'\?\)"),
        (lambda: _base(nodes={"n0": 0, "n1": 0.5, "n2": 1.0, "n3": 2.0},
                       bearings=[BearingElement("n3", kxx=1e6)]),
         r"bearings\[0\] \(BearingElement at node 'n3'\): node 'n3' is reached by no shaft"),
        (lambda: _base(nodes={"n0": 0, "n1": 0.5, "n2": 1.0, "n3": 2.0}),
         r"nodes\[3\]: node 'n3' is reached by no shaft element"),
        (lambda: _base(nodes=[lr.structure.Node("n0", 0), lr.structure.Node("n1", 0.5),
                              lr.structure.Node("n2", 1), lr.structure.Node("n1", 0.7)]),
         r"nodes\[3\]: duplicate node 'n1'"),
        (lambda: _base(nodes={"n0": 0, "n1": 0.0, "n2": 1.0}),
         r"shaft\[0\] \(ShaftElement 'n0'-'n1'\): zero length"),
        (lambda: _base(nodes={"n0": 0, "n1": 1.2, "n2": 1.0}),
         r"shaft\[1\] \(ShaftElement 'n1'-'n2'\): the right node lies before"),
        (lambda: BearingElement("n0", kxx=1e6, kyy=-5.0),
         r"BearingElement at node 'n0': kyy must be >= 0 N/m, got -5"),
        (lambda: BearingElement("n0", kxx=[1e6, 2e6], speeds=[0, 1, 2]),
         r"kxx has 2 values, speeds has 3"),
        (lambda: Disk("n1", m=-1.0, Id=0.1, Ip=0.2), r"Disk at node 'n1': m must be >= 0"),
        (lambda: PointMass("n1", m=-2.0), r"PointMass at node 'n1': m must be >= 0"),
        (lambda: Support("p", m=1.0, kxx=-1.0), r"Support 'p': kxx must be >= 0"),
        (lambda: ShaftElement("a", "b", d_out=0.05, d_in=0.06),
         r"ShaftElement 'a'-'b': the inner diameter 0.06 m must be smaller"),
        (lambda: ShaftElement("a", "a", d_out=0.05), r"ShaftElement 'a'-'a': .*zero length"),
        (lambda: _base(supports=[Support("ped", m=1.0, kxx=1.0)]),
         r"supports\[0\]: support 'ped' carries no bearing"),
        (lambda: _base(bearings=[BearingElement("n0", kxx=1.0, link="pde")],
                       supports=[Support("ped", m=1.0, kxx=1.0)]),
         r"bearings\[0\].*link 'pde' is no support \(did you mean 'ped'\?\)"),
        (lambda: Material("x", E=2e11, rho=7800.0), r"give exactly one of G_s and poisson"),
        (lambda: modes(example_5_9_9(), lr.Q_(3.0, "m")), r"speed must be a speed"),
    ],
)
def test_bad_input_names_the_element(make, match):
    with pytest.raises(lr.ParameterError, match=match):
        make()
