"""The rotor joined to the continuation engines: branches in one parameter, curves in two.

* :func:`continue_periodic` - the forced periodic solution over a speed (or Table 1 parameter)
  range with its NS, PD and LP points (section 3.2, fig. 4 left);
* :func:`continue_ns_curve` - the first NS (or PD, LP) point continued in (omega_bar, sigma)
  or another pair (fig. 4 right);
* :func:`continue_period_doubled` - branch switching at a PD point onto the period-doubled
  orbit, continued with its own bifurcations (a cascade where it exists);
* :func:`rotor_problem2` - the rotor as a two-parameter problem.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..continuation.arclength import Branch, BranchPoint, ContinuationOptions, continue_problem
from ..continuation.codim2 import Codim2Curve, TwoParameterProblem, continue_bifurcation_curve
from ..continuation.shooting import ShootingError
from ..continuation.switching import continue_period_doubled as _switch_pd
from ..errors import ParameterError
from ..io import rotor_attrs
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless, check_field
from ..units import omega_bar_range
from .periodic import OUTSIDE, PAPER_MEASURES, rotor_problem, rotor_record, setups_in
from .structure_periodic import _args_at, structure_flow, structure_forced_rhs

__all__ = ["continue_ns_curve", "continue_period_doubled", "continue_periodic", "rotor_problem2"]


def continue_periodic(
    p: Dimensional | Dimensionless,
    omega_min: float,
    omega_max: float,
    *,
    parameter: str = "omega_bar",
    omega_bar: float | None = None,
    start: np.ndarray | None = None,
    options: ContinuationOptions | None = None,
    progress: Callable[[BranchPoint], None] | None = None,
    direction: int = 1,
    **option_kw,
) -> Branch:
    """Continue the forced periodic solution over a parameter range and locate its bifurcations.

    The 2 pi-periodic response to the imbalance (eq. 15a) by shooting, continued by
    pseudo-arclength; LP, PD and NS points are located and their normal forms computed. A
    finite-element rotor (:class:`~liquidrotor.structure.Structure` or
    :class:`~liquidrotor.structure.ReducedModel`) runs through
    :func:`~liquidrotor.analyses.structure_periodic.continue_periodic_structure` (speeds in
    Hz, ``imbalances=[...]``; a :class:`~.structure_periodic.StructureBranch`).

    Parameters
    ----------
    p : Dimensional, Dimensionless, Structure or ReducedModel
        The rotor (with its imbalance).
    omega_min, omega_max : float or pint.Quantity
        Range of the continuation parameter (omega_bar by default; speeds may be Hz, rpm,
        rad/s quantities for a Dimensional rotor).
    parameter : str
        "omega_bar" or a :class:`Dimensionless` field (then ``omega_bar`` fixes the speed).
    omega_bar : float, optional
        The fixed speed when ``parameter`` is not "omega_bar".
    start : array, optional
        Shooting state at the start (default: the balanced rotor's equilibrium).
    options : ContinuationOptions, optional
        Steps, tolerances, events; keyword arguments override its fields.
    progress : callable, optional
        Called with every new point.
    direction : {1, -1}, optional
        Start at omega_min heading up (default) or at omega_max heading down.
    **option_kw
        Fields of :class:`~liquidrotor.ContinuationOptions` (``ds_max``, ``max_points``,
        ``detect``, ``segments``, ...).

    Returns
    -------
    Branch
        ``.bifurcations`` holds the located NS, PD and LP points in the order met;
        ``.status`` and ``.message`` say how the branch ended (points so far are kept
        when Newton fails or the step size collapses).

    Raises
    ------
    ValueError
        For omega_min <= 0 (continuing in omega_bar) or an unknown parameter.
    ShootingError
        If the first orbit cannot be found.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> br = continue_periodic(presets.paper().variant("equivalent_mass"), 3.8, 4.3)
    >>> br.status, [(b.kind, round(b.omega, 1)) for b in br.bifurcations]
    ('completed', [('PD', 3.9), ('PD', 4.2)])
    """
    from ..structure import ReducedModel, Structure

    if isinstance(p, (Structure, ReducedModel)):  # a finite-element rotor: speeds in Hz
        from .structure_periodic import continue_periodic_structure

        if parameter != "omega_bar" or omega_bar is not None:
            raise ParameterError("a structure's branch is continued in its speed (Hz) only")
        return continue_periodic_structure(p, omega_min, omega_max, start=start, options=options,
                                           progress=progress, direction=direction, **option_kw)
    omega_min, omega_max = omega_bar_range(p, omega_min, omega_max)  # Hz, rpm quantities too
    if parameter == "omega_bar" and not omega_min > 0:
        raise ParameterError(f"omega_min must be > 0, got {omega_min!r}")
    problem = rotor_problem(p, parameter, omega_bar)
    return continue_problem(
        problem, omega_min, omega_max, start=start, options=options, progress=progress,
        direction=direction, attrs=rotor_attrs(p), **option_kw,  # SI rotor: f_D in files
    )  # fmt: skip


def rotor_problem2(p: Dimensional | Dimensionless, second: str = "sigma") -> TwoParameterProblem:
    """The rotor in (omega_bar, ``second``), ``second`` any Dimensionless field (default sigma).

    The forced problem of the rotor's structure (:func:`~.periodic.rotor_problem`), rebuilt
    at each value of ``second``.

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor (with its imbalance).
    second : str, optional
        The second parameter, a :class:`~liquidrotor.Dimensionless` field.

    Returns
    -------
    TwoParameterProblem
        ``names`` ("omega_bar", ``second``), the record of :func:`~.periodic.rotor_record`.

    Raises
    ------
    ParameterError
        For a name that is not a field.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> two = rotor_problem2(presets.paper().variant("empty"))
    >>> two.names, two.n
    (('omega_bar', 'sigma'), 8)
    """
    q = as_dimensionless(p)
    check_field(q, second)
    setup_at = setups_in(q, second)

    def make(l1, l2):
        return _args_at(setup_at(l2), l1)

    return TwoParameterProblem(
        structure_forced_rhs, 2 * setup_at(getattr(q, second)).model.n, make,
        ("omega_bar", second), PAPER_MEASURES, outside_message=OUTSIDE, flow=structure_flow,
        second_order=True, record=rotor_record(None),
    )  # fmt: skip


def continue_ns_curve(
    p: Dimensional | Dimensionless,
    omega_min: float = 2.0,
    omega_max: float = 7.0,
    *,
    second: str = "sigma",
    second_range: tuple[float, float] | None = None,
    kind: str = "NS",
    which: int = 0,
    nsteps: int | None = None,
    both_directions: bool = True,
    branch=None,
    **kw,
) -> Codim2Curve:
    """The curve of the first NS (or PD, LP) point of the rotor in (omega_bar, ``second``).

    Runs :func:`~liquidrotor.continuation.continue_periodic` over [omega_min, omega_max],
    takes its ``which``-th point of ``kind`` ("NS", "PD", "LP", or "first" for whatever
    comes first) and continues it in both directions inside omega_min..omega_max and
    ``second_range`` (default a decade around the rotor's value). Fig. 4 right. A
    finite-element rotor (:class:`~liquidrotor.structure.Structure` or
    :class:`~liquidrotor.structure.ReducedModel`) runs through
    :func:`~liquidrotor.analyses.structure_bifurcations.continue_ns_curve_structure`: speeds
    in Hz, ``parameter="film.0.C"`` (any element path; ``second`` is read as one too),
    ``parameter_range`` (or ``second_range``) in SI or with units, ``imbalances=[...]``.

    Parameters
    ----------
    p : Dimensional, Dimensionless, Structure or ReducedModel
        The rotor (with its imbalance).
    omega_min, omega_max : float or pint.Quantity
        Speed range of the branch and of the curve (omega_bar, or Hz, rpm, rad/s; a
        structure's plain numbers are Hz).
    second : str, optional
        The second parameter, a :class:`~liquidrotor.Dimensionless` field (default sigma).
    second_range : tuple of float, optional
        Its range (default a decade around the rotor's value).
    kind : {"NS", "PD", "LP", "first"}, optional
        The kind of point continued.
    which : int, optional
        Which point of that kind on the branch (0: the first).
    nsteps : int, optional
        RK4 steps per period (default the branch's).
    both_directions : bool, optional
        Continue both ways from the point (default) or only towards larger ``second``.
    branch : Branch, optional
        The one-parameter branch when the caller has it already (it is not recomputed).
    **kw
        Options of :func:`~liquidrotor.continue_bifurcation_curve` (``max_points``, ``ds``,
        ``tol``, ...).

    Returns
    -------
    Codim2Curve
        With both directions joined: ``status`` "<one end> / <other end>".

    Raises
    ------
    ShootingError
        If the branch has no such point.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> eqm = lr.presets.paper().variant("equivalent_mass")
    >>> q = eqm.to_dimensionless()
    >>> curve = lr.continue_ns_curve(eqm, 3.8, 4.0, kind="PD", both_directions=False,
    ...                              second_range=(q.sigma, 1.05 * q.sigma), max_points=3)
    >>> curve.kind, curve.names, len(curve.l1)
    ('PD', ('omega_bar', 'sigma'), 3)
    """
    from ..structure import ReducedModel, Structure

    if isinstance(p, (Structure, ReducedModel)):  # a finite-element rotor: f in Hz, paths
        from .structure_bifurcations import continue_ns_curve_structure

        return continue_ns_curve_structure(
            p, omega_min, omega_max, parameter=kw.pop("parameter", second),
            parameter_range=kw.pop("parameter_range", second_range), kind=kind, which=which,
            nsteps=nsteps, both_directions=both_directions, branch=branch, **kw)  # fmt: skip
    omega_min, omega_max = omega_bar_range(p, omega_min, omega_max)  # Hz, rpm quantities too
    q = p.to_dimensionless()
    v2 = float(getattr(q, second))
    lo2, hi2 = second_range or (v2 / math.sqrt(10.0), v2 * math.sqrt(10.0))
    br = branch if branch is not None else continue_periodic(q, omega_min, omega_max)
    pts = [b for b in br.bifurcations if kind in (None, "first", b.kind)]
    if len(pts) <= which:
        raise ShootingError(
            f"no {kind} point no. {which + 1} on the branch over omega_bar {omega_min}..{omega_max}"
            f" (found: {[b.kind for b in br.bifurcations]})"
        )
    bif = pts[which]
    kind = bif.kind
    ns = nsteps or br.nsteps
    prob = rotor_problem2(q, second)
    box = (omega_min, omega_max, lo2, hi2)
    c1 = continue_bifurcation_curve(prob, bif, v2, box, nsteps=ns, direction=1, **kw)
    c1.attrs.update(rotor_attrs(p))  # a Dimensional rotor's clearance puts f_D in the files
    if not both_directions:
        return c1
    c2 = continue_bifurcation_curve(prob, bif, v2, box, nsteps=ns, direction=-1, **kw)
    out = joined(c2, c1)
    out.attrs.update(rotor_attrs(p))
    return out


def joined(back: Codim2Curve, ahead: Codim2Curve) -> Codim2Curve:
    """One curve of the two continued from a point: ``back`` reversed, then ``ahead``.

    Parameters
    ----------
    back, ahead : Codim2Curve
        The curves continued from the same point in the directions -1 and +1.

    Returns
    -------
    Codim2Curve
        ``status`` "<back's> / <ahead's>", the events in the order along the curve.

    Examples
    --------
    >>> a = Codim2Curve("NS", ("f", "v"), l1=[1.0, 2.0], l2=[0.0, 0.1], status="completed")
    >>> b = Codim2Curve("NS", ("f", "v"), l1=[1.0, 0.5], l2=[0.0, -0.1], status="ended")
    >>> c = joined(b, a)
    >>> c.l1, c.status
    ([0.5, 1.0, 2.0], 'ended / completed')
    """
    out = Codim2Curve(ahead.kind, ahead.names)
    out.l1 = back.l1[::-1] + ahead.l1[1:]
    out.l2 = back.l2[::-1] + ahead.l2[1:]
    out.angle = back.angle[::-1] + ahead.angle[1:]
    out.states = back.states[::-1] + ahead.states[1:]
    out.events = back.events[::-1] + ahead.events
    out.status = f"{back.status} / {ahead.status}"
    out.message = f"one end: {back.message}; other end: {ahead.message}"
    out.monodromy_evaluations = ahead.monodromy_evaluations + back.monodromy_evaluations
    return out


def continue_period_doubled(
    p: Dimensional | Dimensionless,
    branch: Branch,
    bif=None,
    omega_min: float | None = None,
    omega_max: float | None = None,
    **kw,
) -> Branch:
    """The period-doubled orbit born at a PD point of a branch of :func:`continue_periodic`.

    Parameters
    ----------
    p : Dimensional, Dimensionless, Structure or ReducedModel
        The rotor of ``branch``. A finite-element rotor runs through
        :func:`~liquidrotor.analyses.structure_switching.continue_period_doubled_structure`
        (speeds in Hz; ``imbalances=[...]``, ``gravity``, ``g``, ``reduction`` as for its
        branch).
    branch : Branch
        A branch in omega_bar (or the doubled branch itself, for the next step of a cascade).
    bif : Bifurcation, optional
        Its PD point (default the first PD point of ``branch``).
    omega_min, omega_max : float, optional
        Range of the new branch (default the range of ``branch``).
    **kw
        ``amplitude``, ``options`` and continuation options (see
        :func:`liquidrotor.continuation.switching.continue_period_doubled`).

    Returns
    -------
    Branch
        Orbits of twice the period of ``branch`` (``period``: 4 pi for the first doubling),
        with their multipliers (of the doubled period map) and bifurcations.

    Raises
    ------
    ShootingError
        If ``branch`` has no PD point or the first doubled orbit is not found.
    ParameterError
        For a finite-element rotor's bad range or a branch that is not its.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> eqm = presets.paper().variant("equivalent_mass")
    >>> br = continue_periodic(eqm, 3.8, 4.0)
    >>> d = continue_period_doubled(eqm, br, max_points=4)
    >>> round(d.points[0].period / 3.14159265, 3), d.points[0].param > br.bifurcations[0].param
    (4.0, True)
    """
    from ..structure import ReducedModel, Structure

    if isinstance(p, (Structure, ReducedModel)):  # a finite-element rotor: f in Hz
        from .structure_switching import continue_period_doubled_structure

        return continue_period_doubled_structure(p, branch, bif, omega_min, omega_max, **kw)
    if bif is None:
        pds = [b for b in branch.bifurcations if b.kind == "PD"]
        if not pds:
            kinds = [b.kind for b in branch.bifurcations]
            raise ShootingError(f"no PD point on the branch (found {kinds})")
        bif = pds[0]
    lo = float(branch.param.min()) if omega_min is None else float(omega_min)
    hi = float(branch.param.max()) if omega_max is None else float(omega_max)
    periods = round(branch.points[0].period / (2 * math.pi))
    forced = rotor_problem(p).with_periods(periods)
    return _switch_pd(forced, branch, bif, lo, hi, **kw)
