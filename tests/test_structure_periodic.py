"""Forced periodic orbits and branches of finite-element rotors, against independent
computations: the linear unbalance response solved here, finite differences, a slow run-up."""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.analyses.structure_periodic import StructureBranch, structure_problem
from liquidrotor.errors import ParameterError
from liquidrotor.structure import (
    BearingElement,
    Disk,
    FilmBearingStation,
    Imbalance,
    ShaftElement,
    Structure,
    reduce_structure,
)


def _shaft(n=7, length=0.9):
    nodes = {f"n{i}": length * i / (n - 1) for i in range(n)}
    return nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.06) for i in range(n - 1)]


def test_linear_bearings_orbit_is_the_linear_unbalance_response():
    """Linear anisotropic bearings, no gravity: the orbit at tau = 0 is Re(u), Re(i Omega u)
    with (K - Omega^2 M + i Omega (C + Omega G)) u = f solved here, f = m e Omega^2 (1, -i)."""
    nodes, shaft = _shaft()
    s = Structure(nodes, shaft, disks=[Disk("n3", m=12.0, Id=0.05, Ip=0.1)],
                  bearings=[BearingElement("n0", kxx=2e7, kyy=1e7, kxy=2e6, cxx=2e3, cyy=3e3),
                            BearingElement("n6", kxx=1e7, cxx=2e3)])  # fmt: skip
    me, f_hz = 1e-4, 35.0
    orb = lr.find_periodic_orbit(s, f_hz, imbalances=[Imbalance("n3", me, phase=0.4)],
                                 gravity="off")  # fmt: skip
    w = 2 * math.pi * f_hz
    m = s.matrices(w)
    f = np.zeros(s.n_dof, dtype=complex)
    ix = s.dof_index("n3.x")
    f[ix] = me * w * w * np.exp(0.4j)
    f[ix + 1] = -1j * me * w * w * np.exp(0.4j)
    u = np.linalg.solve(m.K - w * w * m.M + 1j * w * (m.C + w * m.G), f)
    L = 1e-4  # the problem's length scale without film stations
    z = orb.z0[0]
    n = s.n_dof
    np.testing.assert_allclose(z[:n] * L, u.real, atol=1e-6 * np.abs(u).max())
    np.testing.assert_allclose(z[n:] * w * L, (1j * w * u).real, atol=1e-6 * w * np.abs(u).max())
    t = np.linspace(0.0, 2 * math.pi, 4001)
    radius = np.hypot((u[ix] * np.exp(1j * t)).real, (u[ix + 1] * np.exp(1j * t)).real).max()
    assert orb.record["disk_n3"] == pytest.approx(radius, rel=1e-4)
    assert orb.stable and orb.record["f_hz"] == f_hz


def test_jacobian_against_finite_differences():
    """The scaled right-hand side's analytic Jacobian (films on a pedestal-free rotor, one
    station on a support) against central differences."""
    nodes, shaft = _shaft(4, 0.6)
    b = dict(model=lr.ShortBearing(), R=0.03, B=0.02, C=1e-4, eta=0.02)
    s = Structure(nodes, shaft, disks=[Disk("n1", m=10.0, Id=0.04, Ip=0.08)],
                  films=[FilmBearingStation("n0", **b), FilmBearingStation("n3", **b)])
    prob = structure_problem(s, [Imbalance("n1", 1e-4)], speeds=(40.0, 40.0))
    z = prob.guess(40.0) + 0.05 * np.sin(np.arange(prob.n))
    J = prob.jacobian(40.0, 0.7, z)
    args = prob.args(40.0)
    fd = np.empty_like(J)
    h = 1e-7
    for k in range(prob.n):
        e = np.zeros(prob.n)
        e[k] = h
        a, b_ = np.empty(prob.n), np.empty(prob.n)
        prob.rhs(0.7, z + e, args, a, np.zeros_like(J), False)
        prob.rhs(0.7, z - e, args, b_, np.zeros_like(J), False)
        fd[:, k] = (a - b_) / (2 * h)
    np.testing.assert_allclose(J, fd, atol=1e-6 * np.abs(J).max())


def test_three_bearing_branch_agrees_with_a_slow_runup():
    """A statically indeterminate rotor on three short journal bearings (reduced, 2 modes):
    the branch's largest eccentricity per station and disk radius over the orbit equal the
    envelope of a slow run-up (1 Hz/s) at the same speeds within 1 %."""
    nodes, shaft = _shaft(7, 0.9)
    b = dict(model=lr.ShortBearing(), R=0.03, B=0.02, C=1e-4, eta=0.02)
    s = Structure(nodes, shaft, disks=[Disk("n2", m=15.0, Id=0.05, Ip=0.1),
                                       Disk("n4", m=15.0, Id=0.05, Ip=0.1)],
                  films=[FilmBearingStation(n, **b) for n in ("n0", "n3", "n6")])  # fmt: skip
    red = reduce_structure(s, ["n0", "n2", "n3", "n4", "n6"], n_modes=2,
                           boundary="translations")  # fmt: skip
    imb = [Imbalance("n2", 1e-3), Imbalance("n4", 1e-3, phase=1.0)]
    br = lr.continue_periodic(red, 40.0, 41.2, imbalances=imb)
    assert isinstance(br, StructureBranch) and br.status == "completed", br.message
    assert br.stable.all() and br.stations == ("film@n0", "film@n3", "film@n6")
    ds = lr.runup(s, t_end=1.2, f0=40.0, rate=1.0, imbalances=imb, reduction=red)
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    bd = br.to_dataset()
    rev = ds["rev_f"].values > 40.3  # the start's transient has died out
    for name, dim in (("eps_max", "station"), ("disk_max", "disk")):
        env = ds[name].values[rev]
        for j, key in enumerate(bd[dim].values):
            along = np.interp(ds["rev_f"].values[rev], bd["f"].values, bd[name].values[:, j])
            np.testing.assert_allclose(env[:, j], along, rtol=1e-2, err_msg=f"{name} {key}")
    fig = br.plot(measure="n2")
    assert fig.axes[0].get_xlabel() == "f [Hz]"


def test_bad_input_is_refused():
    nodes, shaft = _shaft(3, 0.4)
    s = Structure(nodes, shaft, bearings=[BearingElement("n0", kxx=1e7),
                                          BearingElement("n2", kxx=1e7)])  # fmt: skip
    with pytest.raises(ParameterError, match="imbalances"):
        structure_problem(s, ["n1"])
    with pytest.raises(ParameterError, match="f_max"):
        lr.continue_periodic(s, 30.0, 20.0)
    with pytest.raises(ParameterError, match="speed"):
        lr.find_periodic_orbit(s, -3.0)
