"""The paper's linear views solve the equations of its structure, the ones its orbits solve.

``ConstantSpeedSystem`` (eq. 15a at constant omega_bar, time tau = omega t), and through it
``linear_eigenvalues``, ``balanced_stability``, ``hopf_point`` and the modal views, is built
on the rotor's structure (``structure_of`` in Table 1's units). Two checks that would fail if
its equations differed from the structure's:

* its right-hand side equals the compiled right-hand side of the structure's forced problem
  (``structure_forced_rhs``, what the periodic orbits and branches integrate), and its Jacobian
  equals central differences of that right-hand side, for every bearing family the paper's
  rotor can carry and with the imbalance and the liquid ring;
* at the equilibrium, its Jacobian equals the linearisation of eq. (15a) written out from
  Table 1's groups (shaft spring k_D, external damper d_a, gravity m_i, S_m = sigma omega_bar)
  with the short bearing's stiffness and damping as central differences of eq. (8) by
  adaptive quadrature (``reference.quad_force``): no matrix or kernel of the package.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.analyses.periodic import paper_setup
from liquidrotor.analyses.structure_periodic import _args_at, structure_forced_rhs
from reference import quad_force

EMPTY = lr.presets.paper().variant("empty")
BEARINGS = {
    "short": None,
    "finite": lr.FiniteBearing(),
    "linear": lr.LinearBearing(K=[[4e7, 1e7], [-2e7, 3e7]], D=[[3e3, 5e2], [5e2, 2e3]]),
    "contact": lr.ContactBearing(),
    "rigid": lr.RigidBearing(),
}


def _structure_rhs(q, w):
    """dz/dtau of the structure's compiled forced problem (with the rotor's imbalance)."""
    args = _args_at(paper_setup(q), w)

    def f(tau, z):
        dz, jac = np.empty(z.size), np.empty((z.size, z.size))
        assert structure_forced_rhs(tau, np.ascontiguousarray(z), args, dz, jac, False) == 0
        return dz

    return f


@pytest.mark.parametrize("case", [*BEARINGS, "filled"])
def test_system_is_the_structure_forced_problem_and_its_jacobian_its_derivative(case):
    rotor = lr.presets.paper() if case == "filled" else EMPTY
    if BEARINGS.get(case) is not None:
        rotor = rotor.replace(bearing=BEARINGS[case])
    q = rotor.to_dimensionless()
    assert q.rho > 0.0  # the imbalance is in both
    w = 3.7
    cs = lr.ConstantSpeedSystem(q, w)
    f = _structure_rhs(q, w)
    rng = np.random.default_rng(17)
    n = cs.n_dof
    for tau in (0.0, 2.1):
        z = np.concatenate([rng.uniform(-0.3, 0.3, n), rng.uniform(-0.2, 0.2, n)])
        ref = f(tau, z)
        np.testing.assert_allclose(cs.rhs(tau, z), ref, rtol=0, atol=1e-12 * np.abs(ref).max())
        h = 1e-6
        fd = np.column_stack([(f(tau, z + h * e) - f(tau, z - h * e)) / (2 * h)
                              for e in np.eye(z.size)])  # fmt: skip
        np.testing.assert_allclose(cs.jac(tau, z), fd, rtol=0, atol=1e-6 * np.abs(fd).max())


def test_jacobian_at_the_equilibrium_is_eq_15a_with_the_short_bearings_coefficients():
    q = EMPTY.to_dimensionless()
    w = 3.0
    eq = lr.equilibrium(q, w)
    xB, yB = eq.x[:2]
    S_m = q.sigma * w
    # the short bearing's coefficients: central differences of eq. (8) by quadrature, in tau
    # (a small step: the Guembel condition's film edge moves with the velocities)
    h = 1e-6
    dF = np.column_stack([(np.array(quad_force(*(np.r_[xB, yB, 0, 0] + h * e)))
                           - np.array(quad_force(*(np.r_[xB, yB, 0, 0] - h * e)))) / (2 * h)
                          for e in np.eye(4)])  # fmt: skip
    # M w^2 x'' + d_a w x' + K x = S_m f(x, x') + gravity in tau (the film's velocities are
    # d/dtau already), states (x_B, y_B, x_D, y_D) and their tau-derivatives
    M = np.diag([q.m_B, q.m_B, q.m_D, q.m_D])
    D = np.diag([0.0, 0.0, q.d_a * w, q.d_a * w])
    k = q.k_D
    K = np.array([[k, 0, -k, 0], [0, k, 0, -k], [-k, 0, k, 0], [0, -k, 0, k]], dtype=float)
    K[:2, :2] -= S_m * dF[:, :2]
    D[:2, :2] -= S_m * dF[:, 2:]
    Minv = np.linalg.inv(M * w * w)
    ref = np.block([[np.zeros((4, 4)), np.eye(4)], [-Minv @ K, -Minv @ D]])
    A = lr.ConstantSpeedSystem(q, w).jac(0.0, eq.state)
    np.testing.assert_allclose(A, ref, rtol=0, atol=1e-7 * np.abs(ref).max())
    # and the eigenvalues in sqrt(g/C): the paper's oil whirl at about half the speed
    lam = np.linalg.eigvals(ref) * w
    np.testing.assert_allclose(np.sort_complex(lr.linear_eigenvalues(q, w)), np.sort_complex(lam),
                               rtol=0, atol=1e-6 * np.abs(lam).max())  # fmt: skip
    assert math.isclose(abs(lr.linear_eigenvalues(q, w)[0].imag) / w, 0.5, abs_tol=0.01)


def test_no_paper_view_keeps_the_laval_constant_speed_kernel():
    """One path: the constant-speed Laval kernel is called by no module of the package."""
    import re

    root = Path(lr.__file__).parent
    pat = re.compile(r"\brhs_dimensionless\b")
    users = sorted(p.relative_to(root).as_posix() for p in root.rglob("*.py")
                   if p.name != "kernels.py" and pat.search(p.read_text()))  # fmt: skip
    assert not users, users
