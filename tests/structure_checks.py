"""Finite-difference checks of the structure run-up's compiled right-hand side (shared by the
run-up tests): the analytic Jacobian and exact time derivative against central differences."""

import numba as nb
import numpy as np

from liquidrotor.integrate import problem as pb


@nb.njit
def _rhs(p, t, y, out):
    return pb.rhs(p, t, y, out)


@nb.njit
def _rhs_jac_dt(p, t, y, f, J, dT):
    return pb.rhs_jac_dt(p, t, y, f, J, dT)


def check_jacobian_and_time_derivative(p, t, z):
    """f(t, z) of the record ``p``, checked: equal with and without the Jacobian, J against
    central differences in z (1e-6 of each row's largest entry), df/dt against one in t
    (rtol 1e-5). Returns f."""
    m = z.size
    f, J, dT = np.zeros(m), np.zeros((m, m)), np.zeros(m)
    assert _rhs_jac_dt(p, t, z, f, J, dT) == 0
    f1 = np.zeros(m)
    assert _rhs(p, t, z, f1) == 0
    np.testing.assert_allclose(f1, f, rtol=1e-13, atol=1e-12 * np.abs(f).max())
    Jfd = np.zeros_like(J)
    for j in range(m):
        h = 1e-7 * max(abs(z[j]), 1e-6)
        zp, zm = z.copy(), z.copy()
        zp[j] += h
        zm[j] -= h
        fp, fm = np.zeros(m), np.zeros(m)
        _rhs(p, t, zp, fp)
        _rhs(p, t, zm, fm)
        Jfd[:, j] = (fp - fm) / (2 * h)
    scale = np.abs(J).max(axis=1, keepdims=True) + 1e-300
    assert np.max(np.abs(J - Jfd) / scale) < 1e-6
    h = 1e-6
    fp, fm = np.zeros(m), np.zeros(m)
    _rhs(p, t + h, z, fp)
    _rhs(p, t - h, z, fm)
    np.testing.assert_allclose(dT, (fp - fm) / (2 * h), rtol=1e-5, atol=1e-6 * np.abs(dT).max())
    return f
