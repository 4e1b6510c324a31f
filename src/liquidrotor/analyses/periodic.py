"""The paper's rotor joined to the shooting engine through its structure.

With imbalance the dimensionless system (15a) is 2 pi-periodic in tau, so its stationary
response is a fixed point of the period map. :func:`rotor_problem` builds it as the forced
problem of the rotor's structure (:func:`~liquidrotor.model.paper_structure.structure_of` in
Table 1's units: mass m, length C, time sqrt(C/g)) on the general engine of
:mod:`.structure_periodic`: there the speed Omega *is* omega_bar, the length scale is C = 1
and the scaled state (q / C, dq/dtau / C) is the paper's state in clearance units, so the
orbits, multipliers and branches are those of eq. (15a). The parameter is omega_bar or any
Table 1 group (the structure rebuilt at each value); :func:`find_periodic_orbit` solves the
problem by (multiple) shooting.
"""

from __future__ import annotations

import math

import numpy as np

from ..continuation.shooting import ForcedProblem, PeriodicOrbit, solve_periodic
from ..errors import ParameterError
from ..model.paper_structure import structure_of
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless, check_field
from ..structure import Imbalance
from ..units import rotor_scales, speed_to_omega_bar
from .linear import equilibrium
from .structure_periodic import _args_at, _setup, structure_flow, structure_forced_rhs

__all__ = [
    "find_periodic_orbit",
    "paper_setup",
    "rotor_problem",
    "rotor_record",
    "with_parameter",
]

#: What the rotor's status 1 means in the engines' messages.
OUTSIDE = "the journal reached the bearing wall (eps_B >= 1, or left a finite-bearing table)"

#: The paper's measures: the journal's (x_B, y_B) and the disk's (x_D, y_D), clearance units.
PAPER_MEASURES = (0, 1, 2, 3)

#: Setups of a branch in a Table 1 group kept per parameter value.
_CACHE = 8


def paper_setup(p: Dimensionless, rho: float | None = None):
    """The forced problem's setup of the paper's rotor: its structure in Table 1's units.

    Parameters
    ----------
    p : Dimensionless
        The rotor.
    rho : float, optional
        Imbalance e_D / C instead of the rotor's (0: the balanced rotor).

    Returns
    -------
    object
        The setup of :mod:`.structure_periodic` (model, compiled record, length scale 1);
        :func:`~.structure_periodic._args_at` at omega_bar gives the right-hand side's
        arguments.

    Raises
    ------
    ParameterError
        For a bearing model with coefficients of its own that cannot be carried in Table 1's
        units (:func:`~liquidrotor.model.paper_structure.structure_of`; linear and contact
        bearings are carried).

    Examples
    --------
    >>> from liquidrotor import presets
    >>> setup = paper_setup(presets.paper().variant("empty").to_dimensionless())
    >>> setup.lscale, setup.model.dofs
    (1.0, ('journal.x', 'journal.y', 'disk.x', 'disk.y'))
    """
    me = p.m_e * (p.rho if rho is None else rho)
    imbs = (Imbalance("disk", me),) if me > 0.0 else ()
    return _setup(structure_of(p), imbs, "across", 1.0, None, 1.0, 1.0, lscale=1.0, units=1.0)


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
    """A copy of p with one parameter changed (any Dimensionless field).

    Parameters
    ----------
    p : Dimensionless
        The rotor.
    name : str
        A :class:`Dimensionless` field.
    value : float
        Its new value.

    Returns
    -------
    Dimensionless

    Raises
    ------
    ParameterError
        For a name that is not a field.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> with_parameter(presets.paper().to_dimensionless(), "sigma", 2.0).sigma
    2.0
    """
    check_field(p, name)
    return p.replace(**{name: value})


def setups_in(q: Dimensionless, name: str, rho: float | None = None):
    """``value -> paper_setup`` of the rotor with the Table 1 group ``name`` at ``value``
    (the last few kept: the engines ask for the same value in every Newton step).

    Parameters
    ----------
    q : Dimensionless
        The rotor.
    name : str
        A :class:`Dimensionless` field.
    rho : float, optional
        As for :func:`paper_setup`.

    Returns
    -------
    callable

    Raises
    ------
    ParameterError
        For a name that is not a field.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> at = setups_in(presets.paper().variant("empty").to_dimensionless(), "sigma")
    >>> at(2.0) is at(2.0)
    True
    """
    check_field(q, name)
    cache: dict[float, object] = {}

    def setup_at(value: float):
        v = float(value)
        if v not in cache:
            if len(cache) >= _CACHE:
                cache.pop(next(iter(cache)))
            cache[v] = paper_setup(with_parameter(q, name, v), rho)
        return cache[v]

    return setup_at


def rotor_problem(
    p: Dimensional | Dimensionless, parameter: str = "omega_bar", omega_bar: float | None = None
) -> ForcedProblem:
    """The rotor's dimensionless system (a) as a :class:`ForcedProblem` in one parameter.

    The forced problem of the rotor's structure on the general engine (module docstring).

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor (with its imbalance).
    parameter : str, optional
        "omega_bar" (default) or any :class:`Dimensionless` field; then ``omega_bar`` fixes
        the speed.
    omega_bar : float, optional
        The fixed speed of a branch in another parameter.

    Returns
    -------
    ForcedProblem
        In clearance units and tau, with the record of :func:`rotor_record` and the balanced
        rotor's equilibrium as its guess.

    Raises
    ------
    ValueError
        For a parameter other than omega_bar without ``omega_bar``.
    ParameterError
        For an unknown parameter or what :func:`paper_setup` refuses.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> prob = rotor_problem(presets.paper().variant("empty"))
    >>> prob.n, prob.parameter, prob.second_order
    (8, 'omega_bar', True)
    """
    q = as_dimensionless(p)
    if parameter == "omega_bar":
        setup = paper_setup(q)

        def make(lam):
            return _args_at(setup, lam)

        def guess(lam):
            return equilibrium(q, lam).state

        return ForcedProblem(structure_forced_rhs, 2 * setup.model.n, make, "omega_bar",
                             PAPER_MEASURES, None, guess, OUTSIDE, structure_flow, True,
                             record=rotor_record(None))  # fmt: skip
    if omega_bar is None:
        raise ValueError(f"continuation in {parameter!r} needs a fixed omega_bar")
    w = float(omega_bar)
    setup_at = setups_in(q, parameter)

    def make_p(lam):
        return _args_at(setup_at(lam), w)

    def guess_p(lam):
        return equilibrium(with_parameter(q, parameter, lam), w).state

    return ForcedProblem(
        structure_forced_rhs, 2 * setup_at(getattr(q, parameter)).model.n, make_p, parameter,
        PAPER_MEASURES, lambda lam: w, guess_p, OUTSIDE, structure_flow, True,
        record=rotor_record(w),
    )  # fmt: skip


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
