"""Craig-Bampton reduction of a finite-element rotor against the unreduced model.

The reference is an independent dense eigen-solution of the full first-order system
(numpy.linalg on the structure's own matrices, not the package's solvers), and the direct
static solution K q = f of the full model:

* Friswell et al.'s Example 5.9.1 shaft refined to 30 elements and their overhung rotor
  (Example 5.9.9 refined): the reduced eigenvalues within 1e-3 relative up to the top speed
  (a third of the default cut-off) at 0 and 4000 rpm, with all four or only the translations
  of the boundary nodes kept;
* convergence: at rest and undamped the reduction is a Rayleigh-Ritz method on nested bases,
  so each eigenvalue is an upper bound that falls monotonically as the cut-off rises;
* T has identity rows on the boundary dofs, the per-speed bearing assembly on the reduced
  model equals the projection of the full matrices (speed tables, cross-coupling, a support);
* static loads: a load on boundary dofs is reproduced exactly; under gravity the boundary
  deflection is exact whatever the truncation, the interior only up to the dropped modes;
* the unreduced option is the identity, and bad input raises ParameterError naming it.
"""

import math

import numpy as np
import pytest
from threadpoolctl import threadpool_limits

import liquidrotor as lr
from liquidrotor.structure import (
    STEEL,
    BearingElement,
    Disk,
    Material,
    ShaftElement,
    Structure,
    Support,
    reduce_structure,
)

RPM4000 = 4000.0 * math.pi / 30.0


def _shaft(n_el, length=1.5):
    nodes = {f"n{i}": length * i / n_el for i in range(n_el + 1)}
    return nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(n_el)]


def friswell_591(n_el=30, **bearing):
    """Example 5.9.1 refined: disks at 0.5 and 1.0 m, bearings (1 MN/m) at the ends."""
    nodes, shaft = _shaft(n_el)
    a, b = n_el // 3, 2 * n_el // 3
    disks = [Disk.from_geometry(f"n{a}", STEEL, 0.07, 0.05, 0.28),
             Disk.from_geometry(f"n{b}", STEEL, 0.07, 0.05, 0.35)]  # fmt: skip
    bearing = bearing or {"kxx": 1e6}
    s = Structure(nodes, shaft, disks, [BearingElement("n0", **bearing),
                                        BearingElement(f"n{n_el}", **bearing)])  # fmt: skip
    return s, [f"n{a}", f"n{b}"]


def overhung(n_el=30):
    """Example 5.9.9 refined: a disk at the free end 1.5 m, bearings of 10 MN/m at 0 and 1 m."""
    nodes, shaft = _shaft(n_el)
    disks = [Disk.from_geometry(f"n{n_el}", STEEL, 0.07, 0.05, 0.35)]
    s = Structure(nodes, shaft, disks, [BearingElement("n0", kxx=1e7, cxx=200.0),
                                        BearingElement(f"n{2 * n_el // 3}", kxx=1e7,
                                                       cxx=200.0)])  # fmt: skip
    return s, [f"n{n_el}"]


def dense_eigenvalues(M, C, G, K, speed):
    """Oscillating eigenvalues of the first-order system by numpy alone, ascending Im."""
    n = M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(M, K), -np.linalg.solve(M, C + speed * G)]])  # fmt: skip
    with threadpool_limits(1, "blas"):  # two BLAS threads on a loaded 2-core VM: ~10x slower
        lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 1e-6 * np.abs(lam).max()]
    return lam[np.argsort(lam.imag)]


def errors(red, speed, k=None, full=None):
    if full is None:
        full = dense_eigenvalues(*red.structure.matrices(speed), speed)
    got = dense_eigenvalues(*red.matrices(speed), speed)
    k = k or int(np.sum(full.imag <= red.top_speed))
    return np.abs(got[:k] / full[:k] - 1.0), full[:k], got[:k]


# ---------------------------------------------------------------- eigenvalues
@pytest.mark.parametrize("speed", [0.0, RPM4000])
@pytest.mark.parametrize(("build", "boundary", "factor"),
                         [(friswell_591, "all", 3.0), (friswell_591, "translations", 5.0),
                          (overhung, "all", 3.0), (overhung, "translations", 3.0)])  # fmt: skip
def test_reduced_eigenvalues_match_the_full_model_up_to_the_top_speed(build, boundary, factor,
                                                                      speed):  # fmt: skip
    s, disks = build()
    red = reduce_structure(s, disks, top_speed=lr.Q_(4000, "rpm"), factor=factor,
                           boundary=boundary)  # fmt: skip
    assert red.top_speed == pytest.approx(RPM4000) and red.cutoff == pytest.approx(
        factor * RPM4000)  # fmt: skip
    err, full, _ = errors(red, speed)
    assert full.size >= 2 and full[-1].imag <= RPM4000  # the modes up to the top speed
    assert err.max() < 1e-3
    assert red.states[1] <= 32 < red.states[0] / 7  # 248 states down to 32 or fewer
    rep = red.report(speed)
    np.testing.assert_allclose(rep.error[: err.size], err, rtol=0, atol=1e-9)
    assert rep.max_error < 1e-3 and rep.in_range.sum() == err.size


def test_the_error_falls_as_the_cut_off_rises():
    s, _ = friswell_591()
    full0 = dense_eigenvalues(*s.matrices(0.0), 0.0)[:6]
    full = dense_eigenvalues(*s.matrices(RPM4000), RPM4000)
    last0, last = np.full(6, np.inf), np.inf
    for wc in (1000.0, 2000.0, 4000.0, 8000.0, 16000.0):
        red = reduce_structure(s, cutoff=wc)
        assert np.all(red.omega <= wc) and red.cutoff == wc
        got0 = dense_eigenvalues(*red.matrices(0.0), 0.0)[:6]
        # Rayleigh-Ritz on nested bases: upper bounds, falling monotonically
        assert np.all(got0.imag >= full0.imag * (1 - 1e-12))
        assert np.all(got0.imag <= last0 * (1 + 1e-12))
        last0 = got0.imag
        e = errors(red, RPM4000, k=4, full=full)[0].max()
        assert e < last
        last = e
    assert last < 2e-6
    # every mode kept: the reduction is a change of basis, exact to round-off
    red = reduce_structure(s, n_modes=s.n_dof - 8)
    assert red.cutoff == np.inf and errors(red, RPM4000, k=20, full=full)[0].max() < 1e-9


def test_speed_dependent_bearings_enter_on_the_boundary_exactly():
    """The reduced matrices at a speed are T^T X(speed) T of the full model's, on a support."""
    sp = [0.0, 200.0, 600.0]
    s = Structure(*_shaft(12), disks=[Disk("n6", m=20.0, Id=0.2, Ip=0.4)],
                  bearings=[BearingElement("n0", kxx=[1e6, 3e6, 5e6], kxy=[0.0, 4e5, 9e5],
                                           kyx=[0.0, -4e5, -9e5], cxx=[300, 500, 800],
                                           cyx=[0, 20, 40], speeds=sp, link="ped"),
                            BearingElement("n12", kxx=2e6, kyy=3e6, cxx=400.0)],
                  supports=[Support("ped", m=30.0, kxx=5e7, cxx=1e3)])  # fmt: skip
    red = reduce_structure(s, ["n6"], cutoff=5000.0, boundary="translations")
    assert red.boundary == ("n0.x", "n0.y", "n6.x", "n6.y", "n12.x", "n12.y", "ped.x", "ped.y")
    assert red.nodes == ("n0", "n6", "n12", "ped")
    T = red.T
    for speed in (0.0, 150.0, 450.0):
        full = s.matrices(speed)
        for got, want in zip(red.matrices(speed), full, strict=True):
            ref = T.T @ want @ T
            np.testing.assert_allclose(got, ref, rtol=1e-10, atol=1e-10 * np.abs(ref).max())
    err, full, got = errors(red, 450.0, k=4)
    assert err.max() < 1e-3 and np.all(full.real < 0)  # damped, through the cross-coupling


# ---------------------------------------------------------------- the basis
def test_boundary_dofs_are_the_physical_dofs():
    s, disks = friswell_591(20)
    red = reduce_structure(s, disks, cutoff=20000.0)
    nb = len(red.boundary)
    assert red.boundary == tuple(f"{nd}.{q}" for nd in ("n0", "n6", "n13", "n20")
                                 for q in ("x", "y", "theta_x", "theta_y"))  # fmt: skip
    assert red.dofs[:nb] == red.boundary
    assert red.dofs[nb:] == tuple(f"mode{k}" for k in range(1, red.n_modes + 1))
    assert red.n_modes > 0
    rows = [s.dof_index(d) for d in red.boundary]
    assert np.array_equal(red.T[rows], np.eye(red.n)[:nb])  # exactly: ones and zeros
    # the modal columns are mass-normalised fixed-interface modes
    Mr, _, _, Kr = red.matrices(0.0)
    np.testing.assert_allclose(Mr[nb:, nb:], np.eye(red.n_modes), atol=1e-10)
    np.testing.assert_allclose(np.diag(Kr)[nb:], red.omega**2, rtol=1e-10)
    # expand and the force map
    q_r = np.zeros(red.n)
    q_r[red.index("n6.x")], q_r[red.index("mode2")] = 1e-3, 2e-4
    q = red.expand(q_r)
    assert q[s.dof_index("n6.x")] == 1e-3 and q[s.dof_index("n0.x")] == 0.0
    f = np.zeros(s.n_dof)
    f[s.dof_index("n13.y")] = 7.0
    f_r = red.force(f)
    assert f_r[red.index("n13.y")] == 7.0 and np.count_nonzero(f_r[:nb]) == 1


def test_unreduced_is_the_identity():
    s, _ = overhung(10)
    red = reduce_structure(s, method="none")
    assert np.array_equal(red.T, np.eye(s.n_dof)) and red.dofs == s.dofs and red.n_modes == 0
    for got, want in zip(red.matrices(RPM4000), s.matrices(RPM4000), strict=True):
        np.testing.assert_array_equal(got, want)
    rep = red.report(RPM4000)
    assert rep.max_error < 1e-12 and rep.states == (88, 88)


# ---------------------------------------------------------------- static loads
def _gravity(s):
    M = s.matrices(0.0).M
    return M @ np.array([9.81 if d.endswith(".x") else 0.0 for d in s.dofs])


def test_static_deflection_exact_on_the_boundary_and_for_boundary_loads():
    s, disks = friswell_591()
    K = s.matrices(0.0).K
    f_g = _gravity(s)
    q = np.linalg.solve(K, f_g)
    # total reaction of the bearings is the weight
    kb = 1e6
    assert kb * (q[s.dof_index("n0.x")] + q[s.dof_index("n30.x")]) == pytest.approx(
        9.81 * s.mass, rel=1e-9)  # fmt: skip
    b = [s.dof_index(d) for d in reduce_structure(s, disks, n_modes=0).boundary]
    interior = []
    for n_modes in (0, 4, 16, 60):
        red = reduce_structure(s, disks, n_modes=n_modes)
        q_red = red.expand(np.linalg.solve(red.matrices(0.0).K, red.force(f_g)))
        # the boundary deflection is the exact static condensation, whatever the truncation
        np.testing.assert_allclose(q_red[b], q[b], rtol=1e-9, atol=1e-12 * abs(q).max())
        interior.append(np.abs(q_red - q).max() / np.abs(q).max())
    # the interior under a distributed load: exact only up to the dropped modes
    assert interior[0] > 1e-4 and np.all(np.diff(interior) < 0) and interior[-1] < 1e-5
    # loads on boundary dofs only (the disks' weight, a force at a bearing): exact everywhere
    f_b = np.zeros(s.n_dof)
    f_b[s.dof_index(disks[0] + ".x")] = 300.0
    f_b[s.dof_index(disks[1] + ".y")] = -120.0
    f_b[s.dof_index("n0.theta_y")] = 5.0
    q = np.linalg.solve(K, f_b)
    red = reduce_structure(s, disks, n_modes=0)  # Guyan: no modes at all
    q_red = red.expand(np.linalg.solve(red.matrices(0.0).K, red.force(f_b)))
    np.testing.assert_allclose(q_red, q, rtol=1e-9, atol=1e-10 * abs(q).max())


# ---------------------------------------------------------------- results and bad input
def test_report_dataset():
    s, disks = overhung(12)
    ds = reduce_structure(s, disks, top_speed=RPM4000).report(RPM4000).to_dataset()
    assert ds["frequency_full"].attrs["units"] == "Hz" and ds.attrs["cutoff_units"] == "rad/s"
    assert set(ds) >= {"error", "retained", "in_range", "growth_reduced"}
    assert bool(ds["in_range"][0]) and not bool(ds["retained"][-1])
    assert ds.attrs["states_full"] == 104 and "largest relative eigenvalue error" in (
        ds.attrs["message"])  # fmt: skip


def _one_bearing():
    nodes, shaft = _shaft(4, 1.0)
    return Structure(nodes, shaft, bearings=[BearingElement("n0", kxx=1e6)])


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"nodes": ["n3", "n33"], "cutoff": 1e3},
         r"nodes\[1\]: unknown node 'n33' \(did you mean 'n3'\?\)"),
        ({"cutoff": 0.0}, r"cutoff must be > 0, got 0 rad/s"),
        ({"cutoff": -5.0}, r"cutoff must be > 0"),
        ({"top_speed": lr.Q_(-100, "rpm")}, r"top_speed must be > 0"),
        ({"top_speed": 100.0, "factor": 0.0}, r"factor must be > 0"),
        ({"n_modes": -1}, r"n_modes must be an integer >= 0"),
        ({"n_modes": 500}, r"n_modes must be <= "),
        ({}, r"give exactly one of top_speed, cutoff and n_modes, got none"),
        ({"cutoff": 1e3, "n_modes": 4}, r"give exactly one of .*\['cutoff', 'n_modes'\]"),
        ({"cutoff": 1e3, "boundary": "rotations"}, r"boundary must be one of"),
        ({"cutoff": 1e3, "method": "guyan"}, r"method must be one of"),
        ({"cutoff": lr.Q_(3.0, "m")}, r"cutoff"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, match):
    s, _ = overhung(6)
    nodes = kwargs.pop("nodes", ())
    with pytest.raises(lr.ParameterError, match=match):
        reduce_structure(s, nodes, **kwargs)


def test_a_boundary_that_leaves_a_rigid_motion_free_is_refused():
    with pytest.raises(lr.ParameterError, match=r"boundary nodes \['n0'\] do not hold the shaft"):
        reduce_structure(_one_bearing(), cutoff=1e3, boundary="translations")
    assert reduce_structure(_one_bearing(), cutoff=1e3).n_modes > 0  # clamped by the rotations
    massless = Material("massless", E=2e11, rho=0.0, G_s=8e10)
    s = Structure({"a": 0.0, "b": 0.5, "c": 1.0},
                  [ShaftElement("a", "b", d_out=0.05, material=massless),
                   ShaftElement("b", "c", d_out=0.05, material=massless)],
                  bearings=[BearingElement("a", kxx=1e6), BearingElement("c", kxx=1e6)])
    with pytest.raises(lr.ParameterError, match="M_ii is not positive definite"):
        reduce_structure(s, cutoff=1e3)
    red = reduce_structure(_one_bearing(), ["n4"], cutoff=1e3)
    with pytest.raises(lr.ParameterError, match=r"'n2\.x' is no reduced coordinate: an interior"):
        red.index("n2.x")
    with pytest.raises(lr.ParameterError, match="q_r must have"):
        red.expand(np.zeros(3))
