"""The centrifuge tutorial's machine (``example:centrifuge``) against independent computations.

* The bowl's shell and base plate are thick-walled cylinders: m = rho pi L (r_o^2 - r_i^2),
  I_p = m (r_o^2 + r_i^2) / 2 and I_d = m (3 (r_o^2 + r_i^2) + L^2) / 12 about the centre
  (the textbook forms in radii, not the element's in diameters).
* The water is the annulus delta a < r < a of the cavity: m_F = rho pi a^2 (1 - delta^2) L.
* A shaft on two supports is statically determinate: the bearings' loads follow from the
  weights of the elements (each uniform, its weight at its middle), the disks and the water
  by the balance of forces and of moments about bearing A, whatever the shaft's stiffness.
* The balanced onset (Hopf point of the augmented system) equals Brent's root of the least
  damped mode's log decrement (``stability_margin``) to 1e-4, and the whirl is oil whirl.
"""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.structure import STEEL, equilibrium, stability_margin

G = 9.80665


@pytest.fixture(scope="module")
def machine():
    return lr.load_rotor(lr.presets.example_toml("centrifuge"))


def cylinder(rho, length, r_in, r_out):
    m = rho * math.pi * length * (r_out**2 - r_in**2)
    return m, m * (3 * (r_out**2 + r_in**2) + length**2) / 12, m * (r_out**2 + r_in**2) / 2


def test_bowl_and_water_from_their_geometry(machine):
    disks = {d.tag: d for d in machine.disks}
    for tag, (length, r_in, r_out) in {"bowl": (0.15, 0.13, 0.15),
                                       "base": (0.015, 0.0175, 0.15)}.items():  # fmt: skip
        m, Id, Ip = cylinder(STEEL.rho, length, r_in, r_out)
        d = disks[tag]
        assert (d.m, d.Id, d.Ip) == pytest.approx((m, Id, Ip), rel=1e-12), tag
    assert disks["bowl"].Ip > disks["bowl"].Id  # a short bowl: gyroscopically stiffening
    (water,) = machine.liquids
    assert water.node == "bowl" and water.filling_ratio == 0.5 and water.viscosity == 1e-3
    assert water.mass == pytest.approx(1000.0 * math.pi * 0.13**2 * (1 - 0.25) * 0.15, rel=1e-12)
    assert water.radius == pytest.approx(0.13) and water.radius < 0.15  # inside the shell
    films = {f.tag: f for f in machine.films}
    for f in films.values():  # D 50 mm, L 20 mm, c 40 um, 18 mPa s: as the tutorial says
        assert (f.R, f.B, f.C, f.eta) == pytest.approx((0.025, 0.02, 40e-6, 0.018))


def test_bearing_loads_are_the_statics_of_the_weights(machine):
    z = machine.positions
    weights = [(d.m, z[d.node]) for d in machine.disks]
    weights += [(f.mass, z[f.node]) for f in machine.liquids]
    for e in machine.shaft:  # uniform cylinders
        length = z[e.right] - z[e.left]
        weights.append((STEEL.rho * math.pi * e.d_out**2 / 4 * length,
                        (z[e.left] + z[e.right]) / 2))  # fmt: skip
    W = G * sum(m for m, _ in weights)
    assert W / G == pytest.approx(machine.mass, rel=1e-12)
    zA, zB = z["A"], z["B"]
    F_B = G * sum(m * (zi - zA) for m, zi in weights) / (zB - zA)
    F_A = W - F_B
    eq = equilibrium(machine, lr.Q_(4000, "rpm"))
    loads = dict(zip(eq.stations, eq.load[:, 0], strict=True))
    assert eq.weight == pytest.approx(W, rel=1e-12)
    assert loads["bearing A"] == pytest.approx(F_A, rel=1e-6)
    assert loads["bearing B"] == pytest.approx(F_B, rel=1e-6)
    assert F_A < 0 < F_B and F_B > W  # the overhung bowl lifts bearing A
    assert np.allclose(eq.load[:, 1], 0.0, atol=1e-9 * W)
    assert np.all(eq.eps < 0.6) and np.all(eq.h_min > 15e-6)


def test_onset_of_oil_whirl_equals_the_log_dec_root(machine):
    st = lr.balanced_stability(machine, lr.Q_(1000, "rpm"), lr.Q_(9000, "rpm"), n=16)
    assert st.status == "onset", st.message
    sm = stability_margin(machine, lr.Q_(np.linspace(1000, 9000, 9), "rpm"))
    assert sm.status == "onset"
    assert st.onset == pytest.approx(sm.onset, rel=1e-4)
    assert 4000 < st.onset_rpm < 5400  # between the operating and the test speed
    assert 0.4 <= st.whirl_ratio <= 0.55 and "oil whirl" in st.message
    assert st.whirl == "forward"


def test_the_example_is_registered():
    assert "centrifuge" in lr.presets.EXAMPLES
    assert lr.presets.example_toml("centrifuge").name == "centrifuge.toml"
