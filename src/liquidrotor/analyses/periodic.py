"""The rotor joined to the shooting engine: its constant-speed system as a forced problem.

With imbalance the dimensionless system (15a) is 2 pi-periodic in tau, so its stationary
response is a fixed point of the period map: :func:`rotor_problem` wraps the compiled
right-hand side of :mod:`liquidrotor.model.kernels` as a
:class:`~liquidrotor.continuation.ForcedProblem` in one parameter (omega_bar or any Table 1
group), and :func:`find_periodic_orbit` solves it by (multiple) shooting.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..continuation.flow import flow
from ..continuation.radau import flow_radau
from ..continuation.shooting import ForcedProblem, PeriodicOrbit, solve_periodic
from ..errors import ParameterError
from ..model.kernels import rhs_dimensionless
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless, check_field
from ..model.systems import ConstantSpeedSystem
from ..units import rotor_scales, speed_to_omega_bar
from .linear import equilibrium

__all__ = [
    "find_periodic_orbit",
    "rotor_flow",
    "rotor_flow_radau",
    "rotor_problem",
    "rotor_record",
    "rotor_rhs",
    "system_args",
    "with_parameter",
]

#: What the rotor's status 1 means in the engines' messages.
OUTSIDE = "the journal reached the bearing wall (eps_B >= 1, or left a finite-bearing table)"


@nb.njit(cache=True)
def rotor_rhs(tau, z, args, dz, jac, want_jac):
    """The rotor's dimensionless right-hand side (a) in the generic signature of :func:`flow`."""
    minv, Cm, K0, K1, wk, fb, grav, imb, bcode, bdata = args
    return rhs_dimensionless(
        tau, z, minv, Cm, K0, K1, wk, fb, grav, imb, bcode, bdata, dz, jac, want_jac
    )


@nb.njit(cache=True)
def rotor_flow(z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
    """The generic RK4 flow of :mod:`liquidrotor.continuation.flow` specialised for
    :func:`rotor_rhs`: one compiled kernel, cached across processes (numba links the right-hand
    side in). After editing ``continuation/flow.py`` clear this module's numba cache."""
    return flow(rotor_rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx,
                half)  # fmt: skip


def rotor_record(omega_bar: float):
    """What a point of the rotor's branch records: the speed and the orbit's amplitudes.

    Parameters
    ----------
    omega_bar : float or None
        The fixed speed of a branch in another parameter; None: the parameter is omega_bar.

    Returns
    -------
    callable
        ``record(lam, zs, peaks) -> dict`` for :class:`ForcedProblem`: ``omega_bar``,
        ``max_eps`` (the journal's largest eccentricity over the orbit, the first peak of the
        flow over the journal's coordinates) and ``max_disk`` (the disk's largest radius / C).

    Examples
    --------
    >>> rotor_record(None)(2.0, np.zeros((1, 8)), np.array([0.3, 0.1]))
    {'omega_bar': 2.0, 'max_eps': 0.3, 'max_disk': 0.1}
    """

    def record(lam, zs, peaks):
        w = float(lam) if omega_bar is None else float(omega_bar)
        return {"omega_bar": w, "max_eps": float(peaks[0]), "max_disk": float(peaks[1])}

    return record


def with_parameter(p: Dimensionless, name: str, value: float) -> Dimensionless:
    """A copy of p with one parameter changed (any Dimensionless field)."""
    check_field(p, name)
    return p.replace(**{name: value})


def rotor_problem(
    p: Dimensional | Dimensionless, parameter: str = "omega_bar", omega_bar: float | None = None
) -> ForcedProblem:
    """The rotor's dimensionless system (a) as a :class:`ForcedProblem` in one parameter.

    ``parameter`` is "omega_bar" or any :class:`Dimensionless` field; then
    ``omega_bar`` fixes the speed.
    """
    q = as_dimensionless(p)
    n = ConstantSpeedSystem(q, 1.0).n_states
    if parameter == "omega_bar":

        def make(lam):
            return system_args(q, lam)

        def guess(lam):
            return equilibrium(q, lam).state

        return ForcedProblem(rotor_rhs, n, make, "omega_bar", (0, 1, 2, 3), None, guess, OUTSIDE,
                             rotor_flow, True, record=rotor_record(None))  # fmt: skip
    if omega_bar is None:
        raise ValueError(f"continuation in {parameter!r} needs a fixed omega_bar")
    w = float(omega_bar)
    check_field(q, parameter)

    def make_p(lam):
        return system_args(with_parameter(q, parameter, lam), w)

    def guess_p(lam):
        return equilibrium(with_parameter(q, parameter, lam), w).state

    return ForcedProblem(
        rotor_rhs, n, make_p, parameter, (0, 1, 2, 3), lambda lam: w, guess_p, OUTSIDE,
        rotor_flow, True, record=rotor_record(w),
    )  # fmt: skip


def system_args(p: Dimensionless, omega_bar: float) -> tuple:
    """Compiled-kernel arguments of the constant-speed system (a) at omega_bar."""
    return ConstantSpeedSystem(p, omega_bar).args()


def find_periodic_orbit(
    p: Dimensional | Dimensionless,
    omega_bar: float,
    z_guess: np.ndarray | None = None,
    **kw,
) -> PeriodicOrbit:
    """The rotor's periodic response at constant omega_bar (single or multiple shooting).

    The fixed point x(2 pi) = x(0) of the period map of eq. (15a) (the forcing is the
    imbalance, m_e rho omega_bar^2), by Newton's method on the compiled RK4 flow with its
    exact variational equations. A finite-element rotor (a
    :class:`~liquidrotor.structure.Structure` or a
    :class:`~liquidrotor.structure.ReducedModel`) runs through
    :func:`~liquidrotor.analyses.structure_periodic.find_periodic_orbit_structure` (speed in
    Hz, ``imbalances=[...]``).

    Parameters
    ----------
    p : Dimensional, Dimensionless, Structure or ReducedModel
        The rotor (with its imbalance).
    omega_bar : float or pint.Quantity
        Speed omega sqrt(C/g) (> 0), or Hz, rpm, rad/s for a Dimensional rotor (a structure:
        Hz, or a quantity).
    z_guess : array, optional
        State at tau = 0, or (segments, n) shooting states; default the balanced
        rotor's equilibrium (settled over ``settle_periods`` periods if given).
    **kw
        ``segments``, ``nsteps``, ``settle_periods``, ``tol``, ``max_iter`` of
        :func:`solve_periodic`.

    Returns
    -------
    PeriodicOrbit
        ``z0`` (clearance units, d/dtau), ``multipliers``, ``stable``, ``residual``.

    Raises
    ------
    ShootingError
        If Newton does not converge or the orbit leaves the model's validity.
    ValueError
        For a speed that is not finite and > 0.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> orb = find_periodic_orbit(presets.paper().variant("empty"), 2.0)
    >>> orb.stable, orb.residual < 1e-10
    (True, True)
    """
    from ..structure import ReducedModel, Structure

    if isinstance(p, (Structure, ReducedModel)):  # a finite-element rotor: speeds in Hz
        from .structure_periodic import find_periodic_orbit_structure

        return find_periodic_orbit_structure(p, omega_bar, z_guess=z_guess, **kw)
    w = float(speed_to_omega_bar(omega_bar, *rotor_scales(p), "omega_bar"))  # or Hz, rpm
    if not (math.isfinite(w) and w > 0):
        raise ParameterError(f"omega_bar must be a finite number > 0, got {omega_bar!r}")
    return solve_periodic(rotor_problem(p), w, z_guess, **kw)


@nb.njit(cache=True)
def rotor_flow_radau(z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
    """The L-stable Radau IIA flow of :mod:`liquidrotor.continuation.radau` specialised for
    :func:`rotor_rhs` (cached; the whirl cycle near the bearing wall)."""
    return flow_radau(rotor_rhs, z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures,
                      midx, half)  # fmt: skip
