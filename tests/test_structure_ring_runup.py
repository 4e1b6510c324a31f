"""Run-ups of finite-element rotors with liquid rings (RingFilling) on any disk.

A ring's stiffness changes with the speed (k_R + k_R2 Omega^2 and the circulatory Omega terms
of its friction law, eq. 9 of the paper). The references here write the ring's terms from the
paper's formulae, on the relative coordinates (disk, ring) with P = [[1, -1], [-1, 1]] and
J = [[0, -1], [1, 0]],

    C += d_xi P x I + d_zeta P x J,
    K(Omega) += (k_R + k_R2 Omega^2) P x I + Omega (d_zeta P x I - d_xi P x J),

independently of the package's split (Structure.stiffness_terms, RunupModel.K1/K2): a linear
rotor integrated by scipy's solve_ivp, the linearised imbalance response solved here as one
complex linear system, finite differences of the compiled right-hand side, and a nonlinear
rotor on short bearings written in numpy and integrated by scipy's LSODA.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import liquidrotor as lr
from liquidrotor.analyses.runup import RunupOptions
from liquidrotor.analyses.structure_runup import RunupModel, _setup
from liquidrotor.errors import ParameterError
from liquidrotor.model.profiles import SpeedProfile
from liquidrotor.structure import (
    BearingElement,
    Disk,
    FilmBearingStation,
    Imbalance,
    RingFilling,
    ShaftElement,
    Structure,
    equilibrium,
    gravity_load,
    reduce_structure,
)
from structure_checks import check_jacobian_and_time_derivative

FRISWELL = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
LINEAR = dict(model=lr.LinearBearing(K=[[4e6, 0.0], [0.0, 3e6]], D=[[800.0, 0.0],
                                                                       [0.0, 600.0]]),
              R=0.05, B=0.03, C=1e-3, eta=0.1)  # fmt: skip

_P = np.array([[1.0, -1.0], [-1.0, 1.0]])
_J = np.array([[0.0, -1.0], [1.0, 0.0]])


def _ring_terms(s, r):
    """(dofs, C, K0, K1, K2) of ring r from the paper's formulae (module docstring)."""
    idx = [s.dof_index(f"{nd}.{a}") for nd in (r.node, r.name) for a in "xy"]
    L = 2 * math.pi * r.R
    dx, dz = r.xi * L, r.zeta * L
    PI, PJ = np.kron(_P, np.eye(2)), np.kron(_P, _J)
    return idx, dx * PI + dz * PJ, r.k * PI, dz * PI - dx * PJ, r.k2 * PI


def _matrices(s, om):
    """M, C, G and K at Omega: the shaft and disks from the structure (no ring in them), the
    rings' blocks added here."""
    bare = Structure({nd.name: nd.z for nd in s.nodes}, s.shaft, disks=s.disks,
                     bearings=s.bearings)  # fmt: skip
    m = bare.matrices(0.0)
    n, nb_ = s.n_dof, bare.n_dof
    M, C, G, K = (np.zeros((n, n)) for _ in range(4))
    for A, B in ((M, m.M), (C, m.C), (G, m.G), (K, m.K)):
        A[:nb_, :nb_] = B  # the rings' dofs come after the shaft's
    for r in s.rings:
        idx, Cr, K0, K1, K2 = _ring_terms(s, r)
        ix = np.ix_(idx, idx)
        i = s.dof_index(f"{r.name}.x")
        M[i, i] = M[i + 1, i + 1] = r.m
        C[ix] += Cr
        K[ix] += K0 + om * K1 + om * om * K2
    return M, C, G, K


def _overhung(films, rings):
    """A 0.45 m shaft of d 50 mm in 3 elements, bearings at n0 and n2, a disk at mid-span n1
    and one overhung at n3."""
    nodes = {f"n{i}": 0.15 * i for i in range(4)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(3)]
    disks = [Disk("n1", m=6.0, Id=0.02, Ip=0.04), Disk("n3", m=4.0, Id=0.015, Ip=0.03)]
    return Structure(nodes, shaft, disks=disks, films=films, rings=rings)


def _ring(node, name, **kw):
    base = dict(m=0.6, k=4e5, xi=400.0, zeta=250.0, R=0.06)
    return RingFilling(node, name=name, **{**base, **kw})


def _ramp(f0, rate):
    """The ramp f = f0 + rate t in closed form: t -> (phi, Omega, Omega'), rad, rad/s, rad/s^2."""
    return lambda t: (2 * math.pi * (f0 * t + 0.5 * rate * t * t), 2 * math.pi * (f0 + rate * t),
                      2 * math.pi * rate)  # fmt: skip


def _reference(s, ramp, imb, K, C, films=()):
    """y' and its Jacobian of the equations written here, at the ramp's speed: M, G and the
    ring's Omega terms from the paper's formulae (:func:`_matrices`, :func:`_ring_terms`), the
    constant stiffness K (with k_R) and damping C given, the nonlinear force of each
    (station, x dof) in ``films`` and its analytic Jacobian, one imbalance ``imb``."""
    n = s.n_dof
    M, _, G, _ = _matrices(s, 0.0)
    Minv = np.linalg.inv(M)
    fg = gravity_load(s)
    idx, _, _, K1r, K2r = _ring_terms(s, s.rings[0])
    ix = np.ix_(idx, idx)
    i_d = s.dof_index(f"{imb.node}.x")
    Z, E = np.zeros((n, n)), np.eye(n)

    def f(t, y):
        q, v = y[:n], y[n:]
        phi, om, al = ramp(t)
        F = fg - C @ v - om * (G @ v) - K @ q
        F[idx] -= (om * K1r + om * om * K2r) @ q[idx]
        for st, i in films:
            F[i : i + 2] += st.force(q[i], q[i + 1], v[i], v[i + 1], speed=om)
        a = phi + imb.phase
        F[i_d] += imb.me * (om**2 * math.cos(a) + al * math.sin(a))
        F[i_d + 1] += imb.me * (om**2 * math.sin(a) - al * math.cos(a))
        return np.concatenate([v, Minv @ F])

    def jac(t, y):
        q, v = y[:n], y[n:]
        om = ramp(t)[1]
        Kt, Ct = K.copy(), C + om * G
        Kt[ix] += om * K1r + om * om * K2r
        for st, i in films:
            Jf = st.jacobian(q[i], q[i + 1], v[i], v[i + 1], speed=om)
            Kt[i : i + 2, i : i + 2] -= Jf[:, :2]
            Ct[i : i + 2, i : i + 2] -= Jf[:, 2:]
        return np.block([[Z, E], [-Minv @ Kt, -Minv @ Ct]])

    return f, jac


def test_linear_rotor_with_a_ring_runup_matches_solve_ivp():
    """Linear bearings, a ring with k2 on the overhung disk, a ramp: the run-up equals scipy's
    LSODA integration of the linear equations written here (bearing force -K x - D x'; the
    ramp's phi, Omega, Omega' in closed form)."""
    films = [FilmBearingStation("n0", **LINEAR), FilmBearingStation("n2", **LINEAR)]
    s = _overhung(films, [_ring("n3", "bowl", k2=2e-3)])
    imb = [Imbalance("n3", 2e-5, 0.4)]
    f0, rate, t_end = 30.0, 100.0, 0.03  # a revolution
    ds = lr.runup(s, t_end=t_end, f0=f0, rate=rate, rtol=1e-9, imbalances=imb, fs_out=2000.0)
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    assert list(ds["ring"].values) == ["bowl"] and ds["ring_node"].values.tolist() == ["n3"]
    assert ds["ring_x"].attrs["units"] == "m" and ds["ring_offset"].attrs["units"] == "m"
    n = s.n_dof
    ramp = _ramp(f0, rate)
    jb = [s.dof_index(f"{st.node}.x") for st in films]
    _, C, _, K = _matrices(s, 0.0)  # K holds k_R; the Omega terms are added in the reference
    for i in jb:
        K[i : i + 2, i : i + 2] += np.array(LINEAR["model"].K)
        C[i : i + 2, i : i + 2] += np.array(LINEAR["model"].D)
    f, jac = _reference(s, ramp, imb[0], K, C)
    idx, _, _, K1r, K2r = _ring_terms(s, s.rings[0])
    om0 = ramp(0.0)[1]
    K_start = K.copy()
    K_start[np.ix_(idx, idx)] += om0 * K1r + om0 * om0 * K2r
    y0 = np.concatenate([np.linalg.solve(K_start, gravity_load(s)), np.zeros(n)])
    tt = ds.t.values
    sol = solve_ivp(f, (0.0, tt[-1]), y0, method="LSODA", rtol=1e-9, atol=1e-14, t_eval=tt,
                    jac=jac)  # fmt: skip
    assert sol.success
    ir, i_d = s.dof_index("bowl.x"), s.dof_index("n3.x")
    for got, want in ((ds["ring_x"].sel(ring="bowl").values, sol.y[ir]),
                      (ds["ring_y"].sel(ring="bowl").values, sol.y[ir + 1]),
                      (ds["disk_x"].sel(disk="n3").values, sol.y[i_d]),
                      (ds["x"].sel(station="film@n2").values, sol.y[jb[1]])):  # fmt: skip
        amp = np.ptp(want) + 1e-9
        assert np.max(np.abs(got - want)) < 2e-5 * amp, np.max(np.abs(got - want)) / amp
    off = np.hypot(sol.y[ir] - sol.y[i_d], sol.y[ir + 1] - sol.y[i_d + 1])
    np.testing.assert_allclose(ds["ring_offset"].sel(ring="bowl").values, off,
                               atol=2e-5 * np.ptp(off) + 1e-12)  # fmt: skip


def _two_rings():
    films = [FilmBearingStation("n0", **FRISWELL), FilmBearingStation("n2", **FRISWELL)]
    rings = [_ring("n1", "inner"), _ring("n3", "outer", m=0.4, k2=1e-3, zeta=-100.0)]
    return _overhung(films, rings)


def test_two_rings_steady_orbit_is_the_linearised_unbalance_response():
    """Two rings on two disks, two short journal bearings, at a constant speed in the stable
    regime: started on the linearised imbalance orbit (solved here), the nonlinear run-up
    stays on it; both rings' displacements are in the Dataset."""
    s = _two_rings()
    om = 2 * math.pi * 40.0
    imb = [Imbalance("n1", 1e-6, 0.0), Imbalance("n3", 1e-6, 1.0)]
    n = s.n_dof
    q0 = equilibrium(s, om).q
    M, C, G, K = _matrices(s, om)
    K, C = K.astype(complex), (C + om * G).astype(complex)
    for st in s.films:
        i = s.dof_index(f"{st.node}.x")
        Jf = st.jacobian(q0[i], q0[i + 1], speed=om)
        K[i : i + 2, i : i + 2] -= Jf[:, :2]
        C[i : i + 2, i : i + 2] -= Jf[:, 2:]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    assert np.linalg.eigvals(A).real.max() < 0.0  # the linear-stable regime
    fu = np.zeros(n, dtype=complex)
    for im in imb:
        i = s.dof_index(f"{im.node}.x")
        fu[i] += im.me * om * om * np.exp(1j * im.phase)
        fu[i + 1] += -1j * im.me * om * om * np.exp(1j * im.phase)
    u = np.linalg.solve(K - om * om * M + 1j * om * C, fu)
    y0 = np.concatenate([q0 + u.real, (1j * om * u).real])
    revs = 12
    t_end = revs * 2 * math.pi / om
    ds = lr.runup(s, t_end=t_end, f0=40.0, rate=0.0, rtol=1e-9, imbalances=imb, state0=y0,
                  fs_out=4000.0)  # fmt: skip
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    assert list(ds["ring"].values) == ["inner", "outer"]
    assert ds["ring_node"].values.tolist() == ["n1", "n3"]
    t = ds.t.values
    for name in ("inner", "outer"):
        i = s.dof_index(f"{name}.x")
        for ax, var in enumerate(("ring_x", "ring_y")):
            want = q0[i + ax] + (u[i + ax] * np.exp(1j * om * t)).real
            got = ds[var].sel(ring=name).values
            amp = abs(u[i + ax])
            assert amp > 1e-9  # a visible synchronous orbit
            assert np.max(np.abs(got - want)) < 1e-3 * amp, (name, var)


def test_two_rings_reduced_runup_equals_unreduced():
    """A Craig-Bampton model keeps the rings and their disks physical (boundary): its run-up
    agrees with the unreduced one."""
    s = _two_rings()
    red = reduce_structure(s, ["n0", "n2"], n_modes=6, boundary="translations")
    for r in s.rings:
        for d in (f"{r.name}.x", f"{r.name}.y", f"{r.node}.x", f"{r.node}.y"):
            assert d in red.boundary
    # the rings' blocks at a speed sit on the boundary rows: exactly the projection T^T K T
    full_K = s.matrices(300.0).K
    np.testing.assert_allclose(red.matrices(300.0).K, red.T.T @ full_K @ red.T,
                               atol=1e-9 * np.abs(full_K).max())  # fmt: skip
    kw = dict(t_end=0.1, f0=30.0, rate=100.0, imbalances=[Imbalance("n3", 2e-5)], fs_out=2000.0)
    full = lr.runup(s, **kw)
    cut = lr.runup(s, reduction=red, **kw)
    assert full.attrs["status"] == cut.attrs["status"] == "completed"
    for var in ("ring_x", "ring_y", "ring_offset"):
        a, b = full[var].values, cut[var].values
        assert np.max(np.abs(a - b)) < 1e-3 * np.abs(a).max(), var


def test_ring_jacobian_and_time_derivative_match_finite_differences():
    s = _two_rings()
    prof = SpeedProfile.ramp(30.0, 400.0)
    model = RunupModel.from_structure(s, float(prof.omega(0.0)))
    p = _setup(s, model, prof, RunupOptions(), 1.0, float(prof.omega(1.0)), []).params
    assert p.kcol.size == 8  # two rings: their x, y and their disks' x, y
    n = s.n_dof
    rng = np.random.default_rng(2)
    z = np.concatenate([rng.normal(size=n) * 2e-6, rng.normal(size=n) * 1e-3])
    for st in s.films:
        i = s.dof_index(f"{st.node}.x")
        z[i], z[i + 1] = 3e-5, 2e-5
    t = 0.21
    f = check_jacobian_and_time_derivative(p, t, z)
    # the rings' stiffness at the speed: the right-hand side is M^-1 of the terms above
    om = float(prof.omega(t))
    M, C, G, K = _matrices(s, om)
    q, v = z[:n], z[n:]
    F = gravity_load(s) - K @ q - (C + om * G) @ v
    for st in s.films:
        i = s.dof_index(f"{st.node}.x")
        F[i : i + 2] += st.force(q[i], q[i + 1], v[i], v[i + 1], speed=om)
    np.testing.assert_allclose(f[n:], np.linalg.solve(M, F), rtol=1e-9,
                               atol=1e-9 * np.abs(f[n:]).max())  # fmt: skip


def test_overhung_ring_on_short_bearings_matches_scipy_lsoda():
    """A ring on the overhung disk of a rotor on two short journal bearings, a ramp: the
    nonlinear run-up equals the equations written here in numpy, integrated by scipy's LSODA.

    Over 0.01 s from 60 Hz (0.6 revolution; the 9 kHz shaft modes keep any integrator's steps
    short, so the span is what costs), with k2 large enough that k2 Omega^2 is ~10 % of k_R:
    leaving Omega K1 or Omega^2 K2 out of the reference moves the ring's orbit by 30-110 % of
    its amplitude, the two integrations agree to ~1e-9 of it."""
    films = [FilmBearingStation("n0", **FRISWELL), FilmBearingStation("n2", **FRISWELL)]
    s = _overhung(films, [_ring("n3", "bowl", k2=0.3)])
    imb = [Imbalance("n3", 5e-5, 0.2)]
    f0, rate, t_end = 60.0, 150.0, 0.01
    ds = lr.runup(s, t_end=t_end, f0=f0, rate=rate, rtol=1e-8, imbalances=imb, fs_out=4000.0)
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    ramp = _ramp(f0, rate)
    n = s.n_dof
    _, C, _, K = _matrices(s, 0.0)
    jb = [(st, s.dof_index(f"{st.node}.x")) for st in films]
    f, jac = _reference(s, ramp, imb[0], K, C, jb)
    y0 = np.concatenate([equilibrium(s, ramp(0.0)[1]).q, np.zeros(n)])
    tt = ds.t.values
    sol = solve_ivp(f, (0.0, tt[-1]), y0, method="LSODA", rtol=1e-7, atol=1e-12, t_eval=tt,
                    jac=jac)  # fmt: skip
    assert sol.success
    ir = s.dof_index("bowl.x")
    for got, want in ((ds["ring_x"].sel(ring="bowl").values, sol.y[ir]),
                      (ds["ring_y"].sel(ring="bowl").values, sol.y[ir + 1]),
                      (ds["x"].sel(station="film@n2").values, sol.y[jb[1][1]])):  # fmt: skip
        amp = np.ptp(want) + 1e-3 * FRISWELL["C"]
        assert np.max(np.abs(got - want)) < 1e-5 * amp


def test_speed_dependent_bearing_table_is_still_refused_beside_a_ring():
    films = [FilmBearingStation("n0", **FRISWELL)]
    table = BearingElement("n2", kxx=(1e7, 2e7), speeds=(10.0, 1000.0))
    s = Structure({f"n{i}": 0.15 * i for i in range(4)},
                  [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(3)],
                  disks=[Disk("n3", m=4.0, Id=0.015, Ip=0.03)], bearings=[table], films=films,
                  rings=[_ring("n3", "bowl")])  # fmt: skip
    with pytest.raises(ParameterError,
                       match=r"bearings\[0\] \(bearing@n2\).*change with speed.*liquid rings"):
        lr.runup(s, t_end=0.01, f0=20.0, rate=100.0)
