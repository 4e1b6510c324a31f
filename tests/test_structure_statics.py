"""Statics and linear views of general rotors with nonlinear film bearings.

Against literature and independent computations:

* Friswell, Penny, Garvey and Lees, *Dynamics of Rotating Machines*, Examples 5.5.1 / 5.9.6:
  the short bearing D 100 mm, L 30 mm, c 0.1 mm, mu 0.1 Pa s under 525 N at 1500 rpm has
  eps = 0.266 and (ROSS's axes, x horizontal, y up) K = [[12.81, 16.39], [-25.06, 8.815]] MN/m,
  C = [[232.9, -81.92], [-81.92, 294.9]] kN s/m. Our axes are x down, y horizontal, so
  x_ours = -y_R, y_ours = x_R: q_ours = P q_R with P = [[0, -1], [1, 0]] (a proper rotation),
  F_ours = P F_R = -P K_R P^T q_ours, i.e. K_ours = P K_R P^T and K_R = P^T K_ours P.
* The film Jacobian against central finite differences of the force.
* A steel shaft on three short bearings (statically indeterminate): the loads add up to the
  weight computed from the geometry; a small extra load gives the displacement of a linear
  solve with each film replaced by its linearised stiffness (numpy's solve).
* A vertical rotor: journals centred, oil whirl at half the speed from the lowest speed.
* A rigid disk on isotropic linear bearings: m e w^2 / |2k - m w^2 + 2 i c w|; a pinned-pinned
  Euler beam under a slowly turning imbalance at midspan: the static deflection
  P z (3 L^2 - 4 z^2) / (48 E I).
* Bad input: a ParameterError naming the element.
"""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.structure import (
    STEEL,
    BearingElement,
    Disk,
    FilmBearingStation,
    Imbalance,
    Material,
    PointMass,
    ShaftElement,
    Structure,
    critical_speed_map,
    draw,
    equilibrium,
    linearised,
    modes,
    stability_margin,
    unbalance_response,
)
from liquidrotor.structure.statics import G_STANDARD

FRISWELL = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
RPM1500 = 1500.0 * math.pi / 30.0
P = np.array([[0.0, -1.0], [1.0, 0.0]])  # q_ours = P q_ROSS


def _three_bearing_rotor(d=0.06, length=2.0, n=8):
    nodes = {f"n{i}": length * i / n for i in range(n + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=d) for i in range(n)]
    films = [FilmBearingStation(f"n{i}", **FRISWELL) for i in (0, n // 2, n)]
    return Structure(nodes, shaft, films=films)


def test_friswell_short_bearing_coefficients_to_the_printed_digits():
    sh = ShaftElement("A", "B", d_out=0.05)
    m = (2 * 525.0 / G_STANDARD - Structure({"A": 0.0, "B": 0.5}, [sh]).mass) / 2
    s = Structure({"A": 0.0, "B": 0.5}, [sh], point_masses=[PointMass("A", m), PointMass("B", m)],
                  films=[FilmBearingStation("A", **FRISWELL), FilmBearingStation("B", **FRISWELL)])
    eq = equilibrium(s, lr.Q_(1500, "rpm"))
    np.testing.assert_allclose(eq.load_magnitude, 525.0, rtol=1e-9)
    assert round(float(eq.eps[0]), 3) == 0.266
    K_R = P.T @ eq.K[0] @ P / 1e6
    C_R = P.T @ eq.C[0] @ P / 1e3
    K_book = np.array([[12.81, 16.39], [-25.06, 8.815]])
    C_book = np.array([[232.9, -81.92], [-81.92, 294.9]])
    half_digit = np.array([[0.005, 0.005], [0.005, 0.0005]])
    assert np.all(np.abs(K_R - K_book) <= half_digit), K_R
    assert np.all(np.abs(C_R - C_book) <= np.array([[0.05, 0.005], [0.005, 0.05]])), C_R
    # the journal sits below and to the side of the rotation (attitude towards +y)
    assert eq.position[0, 0] > 0 and eq.position[0, 1] > 0
    ds = eq.to_dataset()
    assert ds["eps"].attrs["units"] == "1" and ds.attrs["status"] == "ok"


@pytest.mark.parametrize("model", [lr.ShortBearing(),
                                   lr.LinearBearing(K=[[2e7, 3e6], [-1e6, 4e7]],
                                                    D=[[2e3, 1e2], [1e2, 3e3]])])
def test_film_jacobian_matches_finite_differences(model):
    st = FilmBearingStation("n0", model, R=0.05, B=0.03, C=1e-4, eta=0.1)
    x = np.array([3e-5, -2e-5, 1e-3, -2e-3])
    J = st.jacobian(*x, speed=RPM1500)
    Jn = np.zeros((2, 4))
    for k in range(4):
        h = np.zeros(4)
        h[k] = 1e-9 if k < 2 else 1e-6
        Jn[:, k] = (np.array(st.force(*(x + h), speed=RPM1500))
                    - np.array(st.force(*(x - h), speed=RPM1500))) / (2 * h[k])
    np.testing.assert_allclose(J, Jn, rtol=1e-6, atol=1e-7 * np.abs(J).max())
    if isinstance(model, lr.LinearBearing):  # F = -K x - D x' in newtons
        np.testing.assert_allclose(J[:, :2], -np.array(model.K), rtol=1e-12)
        np.testing.assert_allclose(J[:, 2:], -np.array(model.D), rtol=1e-12)


def test_three_short_bearings_carry_the_weight_and_match_the_linearised_solve():
    s = _three_bearing_rotor()
    w = 3000.0 * math.pi / 30.0
    eq = equilibrium(s, w)
    weight = STEEL.rho * math.pi / 4 * 0.06**2 * 2.0 * G_STANDARD
    assert eq.load[:, 0].sum() == pytest.approx(weight, rel=1e-9)
    assert abs(eq.load[:, 1].sum()) <= 1e-9 * weight
    assert eq.load[1, 0] > eq.load[0, 0]  # the middle bearing carries the most
    assert np.all(eq.h_min > 0) and np.all(eq.eps < 1)
    # a small extra load: nonlinear against the tangent linear solve (numpy)
    delta = 1e-4
    eq2 = equilibrium(s, w, g=G_STANDARD * (1 + delta), start=eq.q)
    M, _, _, K = s.matrices(w)
    Kt = K.copy()
    for k, st in enumerate(s.films):
        i = s.dof_index(f"{st.node}.x")
        Kt[i:i + 2, i:i + 2] += eq.K[k]
    r = np.array([1.0 if d.endswith(".x") else 0.0 for d in s.dofs])
    dq = np.linalg.solve(Kt, delta * G_STANDARD * (M @ r))
    np.testing.assert_allclose(eq2.q - eq.q, dq, rtol=0, atol=2e-3 * np.abs(dq).max())
    # the linearised structure: its K is the tangent stiffness
    lin, _ = linearised(s, w, static=eq)
    np.testing.assert_allclose(lin.matrices(w).K, Kt, rtol=1e-12, atol=1e-6)


def test_three_bearings_modes_campbell_and_drawing(tmp_path):
    s = _three_bearing_rotor()
    m = modes(s, lr.Q_(3000, "rpm"), n_modes=4)
    assert m.status == "ok" and "linearised" in m.message and len(m) == 4
    cd = lr.structure.campbell(s, lr.Q_([1000, 2000, 3000], "rpm"), n_modes=4)
    assert np.all(np.isfinite(cd.frequency)) and "linearised" in cd.message
    for fig, name in ((m.plot(), "modes"), (cd.plot(), "campbell"), (draw(s), "drawing"),
                      (equilibrium(s, 300.0).plot(), "statics")):
        fig.savefig(tmp_path / f"{name}.png")
        assert (tmp_path / f"{name}.png").stat().st_size > 1000


def test_vertical_rotor_is_unloaded_and_whirls_at_half_speed():
    s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
                  films=[FilmBearingStation("A", **FRISWELL), FilmBearingStation("B", **FRISWELL)])
    eq = equilibrium(s, 100.0, gravity="along")
    assert np.all(eq.eps == 0.0) and np.all(eq.load == 0.0)
    assert "no lateral load" in eq.message
    sm = stability_margin(s, lr.Q_([200, 1000, 3000], "rpm"), gravity="along")
    assert sm.status == "unstable" and sm.onset is None
    assert np.all(sm.log_dec < 0)
    assert sm.whirl_ratio == pytest.approx(0.5, abs=0.02)
    assert "unstable from the lowest speed" in sm.message and "oil whirl" in sm.message
    assert sm.to_dataset().attrs["status"] == "unstable"


def test_a_vertical_rotor_file_is_vertical_in_every_analysis_without_a_gravity_argument(
        tmp_path):  # fmt: skip
    """``gravity = "along"`` in the rotor (its file) holds where no ``gravity=`` is given: the
    journals are centred (no lateral load) and a centred short-bearing journal whirls at half
    the speed from the lowest speed on (the linearised film's closed form: K_xy / C_xx =
    Omega / 2 at eps = 0); an explicit argument still wins."""
    s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
                  films=[FilmBearingStation("A", **FRISWELL), FilmBearingStation("B", **FRISWELL)],
                  gravity="along")  # fmt: skip
    path = tmp_path / "vertical.toml"
    lr.save_rotor(s, path)
    s = lr.load_rotor(path)
    assert s.gravity == "along"
    eq = equilibrium(s, 100.0)
    assert np.all(eq.eps == 0.0) and eq.gravity == "along"
    sm = stability_margin(s, lr.Q_([200, 1000, 3000], "rpm"))
    assert sm.status == "unstable" and sm.whirl_ratio == pytest.approx(0.5, abs=0.02)
    st = lr.balanced_stability(s, lr.Q_(500, "rpm"), lr.Q_(2000, "rpm"), n=4)
    assert st.status == "unstable_at_start" and st.whirl_ratio == pytest.approx(0.5, abs=1e-3)
    assert st.gravity == "along"
    assert np.all(equilibrium(s, 100.0, gravity="across").eps > 0.0)


def test_horizontal_rotor_onset_is_a_sign_change_of_the_log_dec():
    s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
                  point_masses=[PointMass("A", 5.0), PointMass("B", 5.0)],
                  films=[FilmBearingStation("A", **FRISWELL), FilmBearingStation("B", **FRISWELL)])
    sm = stability_margin(s, lr.Q_([2000, 8000, 16000], "rpm"))
    assert sm.status == "onset", sm.message
    assert sm.whirl_ratio == pytest.approx(0.5, abs=0.01)  # short bearing: 0.5 at the onset
    assert "onset speed" in sm.message
    lo = stability_margin(s, [sm.onset * 0.99, sm.onset * 1.01])
    assert lo.log_dec[0] > 0 > lo.log_dec[1]


def _light(E=1e15):
    return Material("light", E=E, rho=1e-6, poisson=0.3)


def test_rigid_disk_unbalance_response_against_closed_form():
    k, c, md, me = 1e6, 200.0, 10.0, 1e-4
    s = Structure({"a": 0.0, "d": 0.1, "b": 0.2},
                  [ShaftElement("a", "d", d_out=0.1, material=_light()),
                   ShaftElement("d", "b", d_out=0.1, material=_light())],
                  disks=[Disk("d", m=md, Id=0.05, Ip=0.1)],
                  bearings=[BearingElement("a", kxx=k, cxx=c), BearingElement("b", kxx=k, cxx=c)])
    w = np.linspace(50.0, 900.0, 7)
    r = unbalance_response(s, w, [Imbalance("d", me, phase=0.3)])
    X = r.at("d.x")
    ref = me * w**2 / np.abs(2 * k - md * w**2 + 2j * c * w)
    np.testing.assert_allclose(np.abs(X), ref, rtol=1e-6)
    np.testing.assert_allclose(r.at("d.y"), -1j * X, rtol=1e-9)  # forward circular orbit
    assert r.to_dataset()["amplitude"].dims == ("speed", "dof")


def test_simple_beam_deflected_shape_against_closed_form(tmp_path):
    L, d, n = 1.0, 0.05, 8
    nodes = {f"n{i}": L * i / n for i in range(n + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=d, shear=False, rotary_inertia=False)
             for i in range(n)]
    s = Structure(nodes, shaft, bearings=[BearingElement("n0", kxx=1e14),
                                          BearingElement(f"n{n}", kxx=1e14)])
    me, w = 100.0, 1.0
    r = unbalance_response(s, [w], [Imbalance(f"n{n // 2}", me)])
    X, _ = r.shape(0)
    EI = STEEL.E * math.pi * d**4 / 64
    z = r.z
    zz = np.minimum(z, L - z)
    ref = me * w**2 * zz * (3 * L**2 - 4 * zz**2) / (48 * EI)
    np.testing.assert_allclose(X.real, ref, rtol=1e-4, atol=1e-6 * ref.max())
    fig = r.plot()
    fig.savefig(tmp_path / "ub.png")


def test_critical_speed_map_limits():
    L, d, n = 1.0, 0.05, 10
    nodes = {f"n{i}": L * i / n for i in range(n + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=d, shear=False, rotary_inertia=False,
                          gyroscopic=False) for i in range(n)]
    s = Structure(nodes, shaft, bearings=[BearingElement("n0", kxx=1.0),
                                          BearingElement(f"n{n}", kxx=1.0)])
    cm = critical_speed_map(s, [1e2, 1e13], n_modes=2)
    A, EI = math.pi * d**2 / 4, STEEL.E * math.pi * d**4 / 64
    assert cm.frequency[0, 0] == pytest.approx(math.sqrt(2e2 / s.mass) / (2 * math.pi), rel=1e-4)
    pinned = math.pi / (2 * L**2) * math.sqrt(EI / (STEEL.rho * A))
    assert cm.frequency[1, 0] == pytest.approx(pinned, rel=1e-4)
    assert cm.critical[1, 0] == pytest.approx(60 * pinned, rel=1e-4)  # no gyroscopics: same
    assert cm.to_dataset()["critical"].attrs["units"] == "rpm"


@pytest.mark.parametrize("kw, match", [
    (dict(eta=-0.1), r"FilmBearingStation at node 'n0': eta must be > 0"),
    (dict(C=0.0), r"FilmBearingStation at node 'n0': C must be > 0"),
    (dict(R=float("nan")), r"FilmBearingStation at node 'n0': R must be finite"),
    (dict(model="short"), r"model must be a BearingModel"),
])
def test_bad_station_values_name_the_station(kw, match):
    with pytest.raises(lr.ParameterError, match=match):
        FilmBearingStation("n0", **{**FRISWELL, **kw})


def test_bad_structures_and_calls_name_the_element():
    shaft = [ShaftElement("a", "b", d_out=0.05)]
    with pytest.raises(lr.ParameterError, match=r"films\[0\] \(FilmBearingStation at node 'c'\)"
                                                 r": unknown node 'c'"):
        Structure({"a": 0.0, "b": 1.0}, shaft, films=[FilmBearingStation("c", **FRISWELL)])
    s = Structure({"a": 0.0, "b": 1.0}, shaft,
                  films=[FilmBearingStation("a", **FRISWELL), FilmBearingStation("b", **FRISWELL)])
    with pytest.raises(lr.ParameterError, match="gravity must be one of"):
        equilibrium(s, 100.0, gravity="down")
    with pytest.raises(lr.ParameterError, match="at zero speed a film carries no static load"):
        equilibrium(s, 0.0)
    rigid = Structure({"a": 0.0, "b": 1.0}, shaft, bearings=[BearingElement("b", kxx=1e7)],
                      films=[FilmBearingStation("a", lr.RigidBearing(), R=0.05, B=0.03, C=1e-4,
                                                eta=0.1)])
    eq = equilibrium(rigid, 100.0)  # a pinned journal: the reaction carries half the weight
    assert eq.load[0, 0] == pytest.approx(eq.weight / 2, rel=1e-9) and eq.eps[0] == 0.0
    with pytest.raises(lr.ParameterError, match="film@a: a rigid bearing pins its journal"):
        modes(rigid, 100.0)
    with pytest.raises(lr.ParameterError, match=r"imbalances\[0\].*not a shaft node"):
        unbalance_response(s, [100.0], [Imbalance("x", 1e-3)])
