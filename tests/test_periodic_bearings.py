"""The paper's rotor on bearings with coefficients of their own (linear, contact) through the
structure engine's periodic path: orbits, branches and what cannot be carried."""

import math
from dataclasses import dataclass

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor import presets
from liquidrotor.bearings import codes
from liquidrotor.bearings.base import BearingModel
from liquidrotor.errors import ParameterError

#: Bearing coefficients (SI) with cross-coupling, stable on the empty paper rotor at omega_bar 3.
K_SI = np.array([[4e7, 2e6], [-1e6, 3e7]])
D_SI = np.array([[3e3, 2e2], [2e2, 2e3]])


def _linear_response(p, K, D, omega_bar):
    """State at tau = 0 of the steady imbalance response, computed in SI here: the static
    deflection K q_s = m_i g and (K - W^2 M + i W C) X = m_e e_D W^2 (1, -i) on the disk, W =
    omega_bar sqrt(g/C); returned in clearances and d/dtau as the shooting state."""
    W = omega_bar * math.sqrt(p.g / p.C)
    k, I2, Z2 = p.k_D, np.eye(2), np.zeros((2, 2))
    M = np.diag([p.m_B, p.m_B, p.m_D, p.m_D])
    Kt = np.block([[K + k * I2, -k * I2], [-k * I2, k * I2]])
    Ct = np.block([[D, Z2], [Z2, p.d_a * I2]])
    qs = np.linalg.solve(Kt, [p.m_B * p.g, 0.0, p.m_D * p.g, 0.0])
    F = np.array([0.0, 0.0, 1.0, -1j]) * p.m_e * p.e_D * W**2
    X = np.linalg.solve(Kt - W**2 * M + 1j * W * Ct, F)
    q0 = qs + X.real  # q(t) = q_s + Re(X e^{i W t}) at t = 0
    v0 = (1j * W * X).real / W  # dq/dtau = dq/dt / W
    return np.concatenate([q0, v0]) / p.C


def test_orbit_on_a_linear_bearing_is_the_closed_form_forced_response():
    p = presets.paper().variant("empty").replace(bearing=lr.LinearBearing(K_SI, D_SI))
    for w in (1.5, 3.0):
        orb = lr.find_periodic_orbit(p, w)
        assert orb.stable and orb.residual < 1e-10
        np.testing.assert_allclose(orb.z0[0], _linear_response(p, K_SI, D_SI, w),
                                   rtol=1e-7, atol=1e-9)  # fmt: skip


def test_branch_on_a_linear_bearing_and_its_dimensionless_twin():
    """A branch (continue_periodic) of the same rotor given in Table 1's groups: its points are
    the closed-form response at their speeds."""
    p = presets.paper().variant("empty").replace(bearing=lr.LinearBearing(K_SI, D_SI))
    q = p.to_dimensionless()
    assert q.bearing.units == "dimensionless"
    br = lr.continue_periodic(q, 2.0, 2.6, ds_max=0.2)
    assert br.status == "completed" and len(br.points) >= 3
    for pt in br.points[:: max(1, len(br.points) // 3)]:
        ref = _linear_response(p, K_SI, D_SI, pt.param)
        np.testing.assert_allclose(pt.zs[0], ref, rtol=1e-6, atol=1e-8)


def test_contact_bearing_off_the_wall_is_the_plain_film():
    empty = presets.paper().variant("empty")
    walled = empty.replace(bearing=lr.ContactBearing(stiffness=1e9, friction=0.2))
    for w in (2.0, 3.0):
        plain = lr.find_periodic_orbit(empty, w)
        orb = lr.find_periodic_orbit(walled, w)
        assert orb.max_eps < walled.bearing.eps_clip  # neither held film nor wall
        np.testing.assert_allclose(orb.z0, plain.z0, rtol=0, atol=1e-12)
        np.testing.assert_allclose(np.sort_complex(orb.multipliers),
                                   np.sort_complex(plain.multipliers), atol=1e-10)  # fmt: skip
    # a branch in a Table 1 group (the codim-2 problems' setups): the film's branch too
    plain, walled = (lr.continue_periodic(r, 4.0, 5.0, parameter="sigma", omega_bar=2.5,
                                          ds_max=0.25) for r in (empty, walled))  # fmt: skip
    assert walled.status == plain.status == "completed"
    np.testing.assert_allclose(walled.param, plain.param, rtol=1e-12)
    np.testing.assert_allclose(walled.max_eps, plain.max_eps, rtol=1e-12)


def test_contact_bearing_on_the_wall_converges():
    """A film held at eps 0.7 that cannot carry the weight: the journal runs on the wall."""
    bearing = lr.ContactBearing(stiffness=1e8, friction=0.1, h_min=0.3)
    q = presets.paper().variant("empty").replace(bearing=bearing).to_dimensionless()
    q = q.replace(sigma=0.01)
    orb = lr.find_periodic_orbit(q, 1.0, nsteps=256, settle_periods=10)
    assert orb.residual < 1e-10 and orb.max_eps > 1.0  # on the wall
    br = lr.continue_periodic(q, 1.0, 1.2, ds_max=0.05, nsteps=256, start=orb.z0)
    assert br.status == "completed" and br.points[-1].param >= 1.2
    assert min(pt.record["max_eps"] for pt in br.points) > 1.0


@dataclass(frozen=True)
class _UnitlessSpring(BearingModel):
    """An isotropic spring with coefficients of its own and no unit system to declare."""

    k: float = 4.0
    model = "test_unitless_spring"
    dimensional_parameters = True
    code = codes.LINEAR

    def kernel_data(self, *, force_scale, lscale, velocity_scale):
        return np.array([self.k, 0.0, 0.0, self.k, 0.0, 0.0, 0.0, 0.0]) * lscale / force_scale

    def to_dimensionless(self, m, C, g):
        return self

    def rescaled(self, s):
        return self

    def static_journal(self, S_m):
        return 1.0 / self.k, 0.0


def test_a_bearing_that_cannot_be_carried_is_refused_by_name():
    q = presets.paper().variant("empty").to_dimensionless().replace(bearing=_UnitlessSpring())
    with pytest.raises(ParameterError, match=r"test_unitless_spring bearing.*without units="):
        lr.find_periodic_orbit(q, 2.0)
    with pytest.raises(ParameterError, match=r"test_unitless_spring bearing.*without units="):
        lr.continue_periodic(q, 2.0, 3.0)
