"""Limit cycles of autonomous systems: unknown period, phase condition, branch switching at Hopf.

A cycle of z' = f(z; lambda) is a fixed point of the flow over its unknown period T:

    G(X) = ( phi_T(z0) - z0 ,  f_ref^T (z0 - z_ref) ),   X = (z0, T, lambda),

with the phase condition that z0 lies on the hyperplane through the previous point z_ref
orthogonal to the flow there (moved with every accepted point). The Jacobian is
[[M - I, f(phi_T(z0)), dF/dlambda], [f_ref^T, 0, 0]] with the exact monodromy M of the discrete
RK4 map (:mod:`.flow`), f at the end point for the period column and a forward difference in
lambda. M always has the trivial multiplier 1 (along f); the stability and the bifurcations of
the cycle are those of its Poincare map, whose Jacobian is P = Q^T M Q on an orthonormal basis Q
of f(z0)^perp (exact when M f(z0) = f(z0)): the points carry P as their ``monodromy``, so the
kinds of :mod:`.kinds` (LP: fold of cycles, PD, NS) apply unchanged.

:func:`hopf_start` turns a Hopf point into the first X of the cycle branch: amplitude eps along
Re q, the period 2 pi / omega and the parameter shift of the normal form; the first correction
holds the amplitude (Kuznetsov 2013, sec. 10.2.2; as BifurcationKit's branch switching from a
Hopf point to periodic orbits).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .flow import generic_flow, measure_pairs
from .iterator import ContinuationProblem, Evaluation
from .results import BranchPoint
from .shooting import ShootingError, checked_record, default_record, sorted_multipliers

__all__ = ["AutonomousProblem", "CycleProblem", "StepsTooLongError", "hopf_start"]

#: At most this many steps per 2 pi for an implicit flow.
MAX_STEPS_PER_2PI = 4096


class StepsTooLongError(ShootingError):
    """The implicit flow's stage Newton did not converge: the problem takes more steps."""


@dataclass(frozen=True)
class AutonomousProblem:
    """An autonomous system z' = f(z; lambda) in the signature of :class:`~.shooting.ForcedProblem`
    (the right-hand side's tau argument is not used).

    Attributes
    ----------
    rhs, n, make_args, parameter, measure_index, outside_message, flow, second_order :
        As in :class:`~.shooting.ForcedProblem`.
    """

    rhs: object
    n: int
    make_args: object
    parameter: str = "lambda"
    measure_index: tuple | None = None
    outside_message: str = "the right-hand side left its domain"
    flow: object = None
    second_order: bool = False
    #: The flow is L-stable implicit (:mod:`.radau`): steps set by accuracy, not stiffness.
    implicit: bool = False
    #: Steps per 2 pi of an implicit flow.
    steps_per_2pi: int = 64
    #: What a point records, ``record(lam, zs, peaks) -> dict`` (as
    #: :attr:`~.shooting.ForcedProblem.record`); default :func:`~.shooting.default_record`.
    record: object = None

    def recorded(self, lam: float, zs: np.ndarray, peaks) -> dict:
        """What a point of the cycle at ``lam`` records (see :class:`~.shooting.ForcedProblem`).

        Parameters
        ----------
        lam : float
            The parameter's value (the default record's ``omega_bar``).
        zs : numpy.ndarray
            The state at the section, shape (1, n).
        peaks : numpy.ndarray
            The flow's maxima over the cycle (one per pair of ``measure_index``).

        Returns
        -------
        dict
        """
        if self.record is None:
            return default_record(lam, peaks)
        return checked_record(self.record(float(lam), zs, np.asarray(peaks, dtype=float)))

    def __post_init__(self) -> None:
        if self.flow is None:
            object.__setattr__(self, "flow", generic_flow(self.rhs))

    @property
    def half(self) -> int:
        return self.n // 2 if self.second_order else 0

    def evaluate_rhs(self, lam: float, z: np.ndarray, jac: bool = False):
        """(f(z), Df(z) or None) at lam."""
        dz = np.empty(self.n)
        J = np.zeros((self.n, self.n))
        st = self.rhs(0.0, np.ascontiguousarray(z, dtype=float), self.make_args(lam), dz, J, jac)
        if st != 0:
            raise ShootingError(f"{self.outside_message} at {self.parameter} = {lam:.10g}")
        return dz, (J if jac else None)

    def orbit(self, z0, T, lam, nsteps, want_M=True, args=None):
        """(z(T), M, measures) of the flow from z0 over [0, T] in nsteps steps.

        Raises :class:`StepsTooLongError` when an implicit flow's stage Newton fails (status 2).
        """
        args = self.make_args(lam) if args is None else args
        out = np.empty(self.n)
        M = np.empty((self.n, self.n)) if want_M else np.empty((1, 1))
        midx = measure_pairs(self.measure_index, self.n)
        meas = np.zeros(midx.shape[0])
        st = self.flow(np.ascontiguousarray(z0, dtype=float), 0.0, float(T), int(nsteps), args,
                       want_M, out, M, meas, midx, self.half)  # fmt: skip
        if st == 2:
            raise StepsTooLongError(f"{nsteps} steps are too few at {self.parameter} = {lam:.10g}")
        if st != 0:
            raise ShootingError(
                f"{self.outside_message} on the cycle at {self.parameter} = {lam:.10g}"
            )
        return out, M, meas

    def steps_for(self, lam: float, z: np.ndarray, T: float, minimum: int = 256) -> int:
        """Steps over T: RK4 so that |h lambda_max| <= 2.2 at z (at least ``minimum`` per 2 pi);
        an implicit flow ``steps_per_2pi``."""
        if self.implicit:
            return math.ceil(self.steps_per_2pi * T / (2.0 * math.pi))
        rho = np.abs(np.linalg.eigvals(self.evaluate_rhs(lam, z, True)[1])).max()
        per = max(minimum, math.ceil(2.0 * math.pi * rho / 2.2))
        return math.ceil(per * T / (2.0 * math.pi))


def poincare_jacobian(M: np.ndarray, f0: np.ndarray) -> np.ndarray:
    """P = Q^T M Q on an orthonormal basis Q of f0^perp (the cycle's Poincare map)."""
    u = f0 / np.linalg.norm(f0)
    Q = scipy.linalg.null_space(u[None, :])
    return Q.T @ M @ Q


class CycleProblem(ContinuationProblem):
    """The branch of limit cycles of an :class:`AutonomousProblem` over lo <= lambda <= hi.

    Parameters
    ----------
    auto : AutonomousProblem
    lo, hi : float
    nsteps : int
        RK4 steps over one period (raised when the stiffness grows).
    z_ref : numpy.ndarray
        The first phase-condition point (the start guess).
    """

    what = "branch of cycles"

    def __init__(self, auto: AutonomousProblem, lo: float, hi: float, nsteps: int, z_ref):
        self.auto = auto
        self.parameter = auto.parameter
        self.n = auto.n
        self.lo, self.hi = float(lo), float(hi)
        self.nsteps = int(nsteps)
        self.bounds = ((self.n + 1, self.lo, self.hi),)
        self.monodromy_evaluations = 0
        self.step_changes: list[tuple[float, int]] = []
        self._phase(np.asarray(z_ref, dtype=float), None)

    def _phase(self, z_ref, lam):
        self.z_ref = z_ref.copy()
        self.lam_ref = lam

    def _f_ref(self, lam):
        return self.auto.evaluate_rhs(lam if self.lam_ref is None else self.lam_ref, self.z_ref)[0]

    def split(self, X):
        return X[: self.n], float(X[self.n]), float(X[self.n + 1])

    def _orbit(self, z0, T, lam, want_M, args=None):
        """The flow over T; an implicit flow doubles its steps until the stages converge."""
        while True:
            try:
                return self.auto.orbit(z0, T, lam, self.nsteps, want_M, args)
            except StepsTooLongError:
                if self.nsteps * 2 * math.pi / T >= MAX_STEPS_PER_2PI:
                    raise
                self.nsteps *= 2
                self.step_changes.append((lam, self.nsteps))

    def evaluate(self, X, jacobian=True) -> Evaluation:
        z0, T, lam = self.split(X)
        if not T > 0:
            raise ShootingError(f"non-positive period T = {T:g}")
        args = self.auto.make_args(lam)
        zT, M, meas = self._orbit(z0, T, lam, jacobian, args)
        fr = self._f_ref(lam)
        fr = fr / np.linalg.norm(fr)
        G = np.r_[zT - z0, fr @ (z0 - self.z_ref)]
        if not jacobian:
            return Evaluation(G, None, None, complete=False)
        self.monodromy_evaluations += 1
        n = self.n
        J = np.zeros((n + 1, n + 2))
        J[:n, :n] = M - np.eye(n)
        J[:n, n] = self.auto.evaluate_rhs(lam, zT)[0]
        d = 1e-7 * max(1.0, abs(lam))
        zd = self._orbit(z0, T, lam + d, False)[0]
        J[:n, n + 1] = (zd - zT) / d
        J[n, :n] = fr
        return Evaluation(G, J, (M, meas))

    def point(self, X, ev, tangent, iterations) -> BranchPoint:
        M, meas = ev.data
        z0, T, lam = self.split(X)
        P = poincare_jacobian(M, self.auto.evaluate_rhs(lam, z0)[0])
        return BranchPoint(lam, z0[None, :].copy(), sorted_multipliers(P), P, tangent.copy(),
                           iterations, X.copy(), T, self.auto.recorded(lam, z0[None, :], meas))

    def describe(self, X) -> str:
        return f"{self.parameter} = {float(X[self.n + 1]):.10g}"

    def index(self, point) -> int:
        return point.unstable

    def accepted(self, point) -> None:
        self._phase(point.zs[0], point.param)

    def fixed(self) -> np.ndarray:
        e = np.zeros(self.n + 2)
        e[-1] = 1.0
        return e

    def _coarsen(self, z0, T, lam) -> bool:
        """Halve an implicit flow's steps when the stages still converge (the doubling of
        :meth:`_orbit` only raises them); not below ``steps_per_2pi``."""
        floor = self.auto.steps_for(lam, z0, T)
        half = self.nsteps // 2
        if half < floor:
            return False
        try:
            self.auto.orbit(z0, T, lam, half, False)
        except ShootingError:
            return False
        self.nsteps = half
        self.step_changes.append((lam, half))
        return True

    def refine(self, X) -> bool:
        z0, T, lam = self.split(X)
        if self.auto.implicit:
            return self._coarsen(z0, T, lam)
        need = self.auto.steps_for(lam, z0, T, minimum=0)
        if need <= self.nsteps:
            return False
        self.nsteps = math.ceil(1.25 * need)
        return True


def hopf_start(z_eq, q, omega: float, lam_h: float, shift: float, amplitude: float):
    """(X0, e): the first guess of the cycle branch at a Hopf point and the constraint vector.

    ``z_eq`` the equilibrium, ``q`` the critical eigenvector (A q = i omega q, |q| = 1),
    ``shift`` the parameter shift of the cycle of |y| = ``amplitude`` (from the normal form),
    e holds the component of z0 along Re q (the amplitude) in the first correction.
    """
    n = z_eq.size
    a = q.real / np.linalg.norm(q.real)
    X0 = np.r_[z_eq + 2.0 * amplitude * q.real, 2.0 * math.pi / omega, lam_h + shift]
    e = np.r_[a, 0.0, 0.0]
    assert e.size == n + 2
    return X0, e
