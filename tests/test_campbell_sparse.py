"""The lowest modes of a large rotor by the sparse solver, and its Campbell diagram, checked
against an independent dense eigen-solution written here.

* ROSS's compressor example (224 lateral dof, 14 speed-dependent bearing and seal tables):
  at several speeds of the tables, every lateral mode below twice the top speed is found by
  ``modes(..., n_modes=k)`` (shift-invert Arnoldi) and equals the dense solution of the
  first-order system A z = lambda z, A = [[0, I], [-M^-1 K, -M^-1 (C + Omega G)]], built from
  the assembled matrices with numpy and ``scipy.linalg.eig`` in this file, to 1e-9.
* The Campbell diagram of the compressor over the tables' 50 speeds (modes tracked by
  Newton's method between full solutions): at every speed every value of every line is one
  of the dense eigenvalues, and every dense mode below twice the top speed damped less than
  zeta = 0.9 is on a line, also the seals' modes born inside the range from pairs of real
  (overdamped) eigenvalues (at ~600 rad/s with damping ratios 0.85-0.95, falling to
  0.34-0.5 at the top speed), which get lines of their own from where they appear.
* A constructed birth: a heavily damped pedestal under a bearing stiffening with the speed.
* A refined isotropic shaft at rest (double eigenvalues, forward and backward) and a free
  rotor (singular stiffness: the shifted factorisation) through the sparse solver: the same
  modes as the dense reference.
* Bearing tables: the PCHIP interpolant is built once per station, not per call, and gives
  scipy's PCHIP of each coefficient's table (built here), with the end values held beyond.
"""

import math
from pathlib import Path

import numpy as np
import pytest
import scipy.interpolate
import scipy.linalg

import liquidrotor as lr
from liquidrotor.errors import ParameterError
from liquidrotor.structure import (
    BearingElement,
    Disk,
    ShaftElement,
    Structure,
    Support,
    campbell,
    modes,
    stations,
)

COMPRESSOR = Path(__file__).parent / "data" / "ross_compressor_example.toml"
SPEEDS = np.linspace(418.87902047863906, 1151.9173063162575, 50)  # the tables' range, rad/s


def dense_modes(structure, speed):
    """Oscillating eigenvalues (Im > 0, ascending) of the first-order system (scipy eig)."""
    M, C, G, K = structure.matrices(speed)
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ (C + speed * G)]])
    lam = scipy.linalg.eigvals(A)
    lam = lam[lam.imag > 1e-7 * np.abs(lam).max()]
    return lam[np.argsort(lam.imag)]


@pytest.fixture(scope="module")
def compressor():
    return lr.read_ross(COMPRESSOR)


def test_sparse_modes_of_the_compressor_are_all_the_dense_ones_below_twice_the_top(compressor):
    top = SPEEDS[-1]
    for speed in (SPEEDS[0], 837.7580409572781, top):
        ref = dense_modes(compressor, speed)
        k = int(np.sum(ref.imag < 2.0 * top))
        assert k >= 4
        m = modes(compressor, speed, n_modes=k, method="sparse")
        assert len(m) == k
        np.testing.assert_allclose(m.eigenvalues, ref[:k], rtol=1e-9)
        auto = modes(compressor, speed, n_modes=k)  # "auto" takes the sparse solver here
        np.testing.assert_allclose(auto.eigenvalues, ref[:k], rtol=1e-9)


def _lines_are_the_dense_modes(cd, refs, cutoff, at=None):
    """Every value of every line is a dense eigenvalue of its speed (1e-9), and every dense
    mode below ``cutoff`` (rad/s) damped less than zeta = 0.9 is on a line (``refs`` at the
    speeds of index ``at``, default all)."""
    for s, ref in zip(range(len(refs)) if at is None else at, refs, strict=True):
        got = cd.eigenvalues[s][np.isfinite(cd.eigenvalues[s])]
        dist = np.abs(got[:, None] - ref[None, :]) / np.abs(ref[None, :])
        assert np.all(dist.min(axis=1) < 1e-9), s
        below = ref[(ref.imag < cutoff) & (-ref.real / np.abs(ref) < 0.9)]
        tracked = np.abs(below[:, None] - got[None, :]).min(axis=1) < 1e-9 * np.abs(below)
        assert np.all(tracked), (s, below[~tracked])


def test_campbell_of_the_compressor_tracks_every_mode_below_twice_the_top(compressor):
    """50 speeds (Newton tracking between full solutions every 16 speeds); the lines against
    dense eig at 11 of them, tracked ones between the full solutions included (a dense eig of
    the 448 states costs about a second: all 50 would double the file's time)."""
    top = SPEEDS[-1]
    at = [*range(1, 50, 5), 49]  # 1, 6, ..., 46: speeds reached by tracking; 49 the last
    refs = [dense_modes(compressor, SPEEDS[i]) for i in at]
    k = int(np.sum(refs[-1].imag < 2.0 * top))
    cd = campbell(compressor, SPEEDS, n_modes=k)
    assert cd.eigenvalues.shape[1] > k  # the seal modes born on the way have lines
    assert np.all(np.isfinite(cd.eigenvalues[:, :k]))
    _lines_are_the_dense_modes(cd, refs, 2.0 * top, at)
    assert "born inside the range" in cd.message
    assert np.nanmin(cd.mac) > 0.9


def test_a_mode_born_inside_the_range_gets_a_line():
    """A pedestal (4 kg, 2000 N s/m to the ground) under a bearing whose stiffness grows
    with the speed from 1e4 to 1e6 N/m: its mode is overdamped at low speed (zeta =
    c / (2 sqrt(k m)) > 1 for k < 2.5e5 N/m) and oscillates below the shaft's third pair at
    the top; it gets a line from where it appears, NaN before."""
    n_el = 40
    nodes = {f"n{i}": 1.5 * i / n_el for i in range(n_el + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(n_el)]
    beds = [BearingElement("n1", kxx=1e6, cxx=200.0),
            BearingElement(f"n{n_el - 1}", kxx=1e6, cxx=200.0),
            BearingElement("n10", kxx=[1e4, 1e6], speeds=[0.0, 1000.0], link="ped")]
    s = Structure(nodes, shaft, [Disk("n20", m=20.0, Id=0.1, Ip=0.2)], beds,
                  supports=[Support("ped", m=4.0, kxx=1e3, cxx=2000.0)])  # fmt: skip
    speeds = np.linspace(0.0, 1000.0, 41)
    cd = campbell(s, speeds, n_modes=6, method="sparse")
    # dense references every 4th speed and around the birth (~250 rad/s): 14 of the 41
    at = sorted({*range(0, 41, 4), 5, 6, 7})
    refs = [dense_modes(s, speeds[i]) for i in at]
    assert cd.eigenvalues.shape[1] == 8  # the pedestal's pair (x and y)
    top = np.nanmax(cd.omega_d[:, :6], axis=1)
    _lines_are_the_dense_modes(cd, refs, top.min(), at)
    born = cd.eigenvalues[:, 6:]
    assert np.all(np.isnan(born[:5])) and np.all(np.isfinite(born[-10:]))
    assert np.all(np.isnan(cd.frequency[:5, 6:]))  # no line at 0 Hz before the birth


def _uniform(n_el, bearings=True):
    nodes = {f"n{i}": 1.5 * i / n_el for i in range(n_el + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(n_el)]
    disks = [Disk("n0", m=5.0, Id=0.02, Ip=0.04), Disk(f"n{n_el // 2}", m=20.0, Id=0.1, Ip=0.2)]
    beds = [BearingElement("n1", kxx=1e6, cxx=200.0),
            BearingElement(f"n{n_el - 1}", kxx=1e6, cxx=200.0)] if bearings else []  # fmt: skip
    return Structure(nodes, shaft, disks, beds)


def test_double_eigenvalues_at_rest_through_the_sparse_solver():
    s = _uniform(40)  # 164 dof: above the sparse threshold
    ref = dense_modes(s, 0.0)
    m = modes(s, 0.0, n_modes=6, method="sparse")
    np.testing.assert_allclose(m.eigenvalues, ref[:6], rtol=1e-9)
    # the pairs are split into pure backward and forward members
    assert sorted(m.whirl[:2]) == ["backward", "forward"]
    np.testing.assert_allclose(np.sort(m.forward[:2]), [0.0, 1.0], atol=1e-6)


def test_free_rotor_through_the_sparse_solver():
    """No bearings: K is singular (rigid-body modes at 0), the solver factorises K shifted.

    The slow precession next to the rigid-body zeros is the dense reference's weak spot (its
    eigenvalue moves by 4e-8 relative with the round-off of M^-1 K): 1e-6 here.
    """
    s = _uniform(40, bearings=False)
    ref = dense_modes(s, 300.0)
    m = modes(s, 300.0, n_modes=4, method="sparse")
    np.testing.assert_allclose(m.eigenvalues, ref[:4], rtol=1e-6)
    np.testing.assert_allclose(m.eigenvalues[1:], ref[1:4], rtol=1e-9)


def test_pchip_table_is_built_once_and_interpolates_each_coefficient(monkeypatch):
    sp = [100.0, 200.0, 400.0, 700.0]
    tab = {"kxx": [1e6, 3e6, 3.5e6, 2e6], "kxy": [-1e5, 2e5, 0.0, 4e5],
           "cyy": [50.0, 80.0, 60.0, 90.0]}  # fmt: skip
    built = []
    real = stations.PchipInterpolator

    def counting(*a, **kw):
        built.append(1)
        return real(*a, **kw)

    monkeypatch.setattr(stations, "PchipInterpolator", counting)
    b = BearingElement("n0", speeds=sp, interpolation="pchip", cxx=70.0, **tab)
    keys = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")
    for w in (50.0, 100.0, 150.0, 333.0, 650.0, 700.0, 900.0):
        K, C = b.at(w)
        got = dict(zip(keys, np.concatenate([K.ravel(), C.ravel()]), strict=True))
        wc = min(max(w, sp[0]), sp[-1])  # the end values hold beyond the table
        for key, v in tab.items():
            ref = float(scipy.interpolate.PchipInterpolator(sp, v)(wc))
            assert got[key] == ref
        assert (got["kyy"], got["kyx"], got["cxx"], got["cxy"]) == (got["kxx"], 0.0, 70.0, 0.0)
    assert len(built) == 1  # one interpolant for the station, at its first use
    strict = BearingElement("n0", kxx=[1e6, 2e6], speeds=[0.0, 10.0], outside="error")
    with pytest.raises(ParameterError, match="outside its table"):
        strict.at(10.5)
    assert strict.at(5.0)[0][0, 0] == pytest.approx(1.5e6, rel=1e-15)
    assert math.isclose(strict.at(10.0)[0][1, 1], 2e6)
