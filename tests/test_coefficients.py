"""Bearing coefficient tables in SI against finite differences of the quadrature force."""

import csv
import math

import numpy as np
import pytest

import liquidrotor as lr
from reference import quad_force


def si_coefficients(p, omega, x0, y0, h=1e-6, force=quad_force):
    """Independent: K, D in N/m, N s/m by central differences of a dimensionless film force
    f(x, y, x', y') (velocities d/dtau; default eq. (8) by quadrature), F = eta R B^3/(2 C^2) w f.
    """
    k = p.eta_B * p.R_B * p.B_B**3 / (2 * p.C**2)
    base = np.array([x0, y0, 0.0, 0.0])
    J = np.zeros((2, 4))
    for j in range(4):
        e = np.zeros(4)
        e[j] = h
        J[:, j] = (np.array(force(*(base + e))) - np.array(force(*(base - e)))) / (2 * h)
    K = -k * omega / p.C * J[:, :2]  # d/dx = (1/C) d/dX
    D = -k / p.C * J[:, 2:]  # d/dxdot = 1/(C omega) d/dU, times omega from w f
    return K, D, k * omega * np.array(force(x0, y0, 0.0, 0.0))


def _check_table(p, hz, force, rtol):
    """The table's K, D at each speed against central differences of ``force`` at the table's
    own static journal position, which must carry the load m g of one bearing."""
    tab = lr.coefficient_table(p, lr.Q_(hz, "Hz"))
    assert tab.status == "completed"
    for k, f in enumerate(hz):
        x0 = tab.eps[k] * math.cos(tab.attitude[k])
        y0 = tab.eps[k] * math.sin(tab.attitude[k])
        K, D, F0 = si_coefficients(p, 2 * math.pi * f, x0, y0, force=force)
        np.testing.assert_allclose(F0, [-p.m * p.g, 0.0], atol=1e-7 * p.m * p.g)
        np.testing.assert_allclose(tab.K[k], K, rtol=rtol, atol=rtol * np.abs(K).max())
        np.testing.assert_allclose(tab.D[k], D, rtol=rtol, atol=rtol * np.abs(D).max())
    return tab


def test_finite_bearing_table_against_differences_of_its_force():
    """The coarsest finite-length table the model allows (16 x 3 cells, 8 eccentricity nodes;
    built once, cached in ~/.cache/liquidrotor): the table's analytic Jacobian, converted to
    N/m and N s/m, against central differences of lr.bearing_force of the same model."""
    b = lr.FiniteBearing(n_phi=16, n_z=3, n_eps=8)
    p = lr.presets.paper().variant("empty").replace(bearing=b)
    fb = p.bearing  # completed with B/R of the rotor

    def force(x, y, u, v):
        return lr.bearing_force(fb, x, y, u, v, 1.0)

    tab = _check_table(p, np.array([40.0, 150.0, 600.0]), force, 1e-6)
    assert tab.eps.max() > 0.3  # a loaded journal, not only the centred one
    # a finite bearing carries less than the short-bearing theory at the same position
    short = lr.coefficient_table(p.replace(bearing=lr.ShortBearing()), lr.Q_([150.0], "Hz"))
    assert tab.eps[1] > short.eps[0]


def test_contact_bearing_table_away_from_the_wall_is_the_film_s():
    """A ContactBearing whose journal sits well inside the clearance (eps < 1 - h_min) is its
    film: K and D against central differences of eq. (8) by quadrature (independent of every
    kernel), and of lr.bearing_force of the contact model itself."""
    wall = lr.ContactBearing(stiffness=1e9, damping=2e3, friction=0.3)
    p = lr.presets.paper().variant("empty").replace(bearing=wall)
    hz = np.array([60.0, 300.0])
    tab = _check_table(p, hz, quad_force, 1e-6)
    assert tab.eps.max() < p.bearing.eps_clip
    cb = p.to_dimensionless().bearing

    def force(x, y, u, v):
        return lr.bearing_force(cb, x, y, u, v, 1.0)

    _check_table(p, hz, force, 1e-6)


def test_short_bearing_table_against_quadrature_in_si():
    p = lr.presets.paper().variant("empty")
    hz = np.array([150.0, 400.0, 900.0])
    tab = lr.coefficient_table(p, lr.Q_(hz, "Hz"))
    for k, f in enumerate(hz):
        omega = 2 * math.pi * f
        x0 = tab.eps[k] * math.cos(tab.attitude[k])
        y0 = tab.eps[k] * math.sin(tab.attitude[k])
        K, D, F0 = si_coefficients(p, omega, x0, y0)
        np.testing.assert_allclose(F0, [-p.m * p.g, 0.0], atol=1e-8 * p.m * p.g)  # carries W
        np.testing.assert_allclose(tab.K[k], K, rtol=1e-6, atol=1e-6 * np.abs(K).max())
        np.testing.assert_allclose(tab.D[k], D, rtol=1e-6, atol=1e-6 * np.abs(D).max())
    ds = tab.to_dataset()
    np.testing.assert_allclose(ds["f_D"].values, hz, rtol=1e-12)
    np.testing.assert_allclose(ds["rpm"].values, 60 * hz, rtol=1e-12)
    assert ds["K"].attrs["units"] == "N/m" and ds["D"].attrs["units"] == "N s/m"


def test_linear_bearing_gives_its_constant_matrices_and_rigid_is_refused():
    K = [[4e7, 1e7], [-2e7, 3e7]]
    D = [[3e3, 0.0], [0.0, 2e3]]
    p = lr.presets.paper().variant("empty").replace(bearing=lr.LinearBearing(K=K, D=D))
    tab = lr.coefficient_table(p, [1.0, 3.0, 6.0])
    np.testing.assert_allclose(tab.K, np.broadcast_to(K, (3, 2, 2)), rtol=1e-12)
    np.testing.assert_allclose(tab.D, np.broadcast_to(D, (3, 2, 2)), rtol=1e-12)
    rigid = p.replace(bearing=lr.RigidBearing())
    with pytest.raises(lr.ParameterError, match="no film"):
        lr.coefficient_table(rigid, [1.0])


def test_csv_has_units_in_its_header_and_the_table_values(tmp_path):
    p = lr.presets.paper()
    tab = lr.coefficient_table(p, lr.Q_([12000.0, 24000.0], "rpm"))
    tab.to_csv(tmp_path / "k.csv")
    rows = list(csv.reader(open(tmp_path / "k.csv")))
    head = rows[0]
    assert head[:3] == ["speed_Hz", "speed_rpm", "omega_bar"]
    assert "K_xy [N/m]" in head and "D_yy [N s/m]" in head
    assert float(rows[1][0]) == pytest.approx(200.0, rel=1e-12)
    assert float(rows[2][head.index("K_xy [N/m]")]) == pytest.approx(tab.K[1, 0, 1], rel=1e-14)
    assert len(rows) == 3
