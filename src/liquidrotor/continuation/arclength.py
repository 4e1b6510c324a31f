"""One-parameter continuation of forced periodic orbits (section 3.2, fig. 4 left).

:class:`PeriodicProblem` is the branch of a :class:`~.shooting.ForcedProblem` as a
:class:`~.iterator.ContinuationProblem`: X = (z_0, ..., z_{m-1}, lambda) with G(X) the
(multiple) shooting residual. Its Jacobian has the analytic shooting block (the exact monodromy
of the discrete map) and a forward difference in lambda (one flow without variational
equations). The step count is raised along the branch when the stiffness grows.

:func:`continue_problem` runs the :class:`~.iterator.Continuation` iterator over it, turns the
located events into :class:`~.results.Bifurcation` objects and computes the criticality of
every bifurcation from the normal form of the period map (:mod:`.normal_forms`).
"""

from __future__ import annotations

import logging
import math

import numpy as np

from .iterator import Continuation, ContinuationOptions, ContinuationProblem, Evaluation, Located
from .kinds import MultiplierKind, bialternate, critical_pair
from .normal_forms import Derivatives
from .results import Bifurcation, Branch, BranchPoint
from .shooting import (
    ForcedProblem,
    ShootingError,
    monodromy_of,
    shooting_jacobian,
    shooting_residual,
    solve_periodic,
    sorted_multipliers,
)

__all__ = [
    "Bifurcation",
    "Branch",
    "BranchPoint",
    "ContinuationOptions",
    "PeriodicContinuation",
    "PeriodicProblem",
    "bialternate",
    "continue_problem",
    "critical_pair",
]

log = logging.getLogger(__name__)


class PeriodicProblem(ContinuationProblem):
    """The branch of periodic orbits of a forced problem over lo <= lambda <= hi.

    Parameters
    ----------
    forced : ForcedProblem
        The forced system.
    lo, hi : float
        Parameter range (the branch ends when it leaves it).
    shape : tuple of int
        (segments, n): shooting states per X.
    nsteps : int
        RK4 steps per orbit (raised by :meth:`refine` when the stiffness grows).
    """

    what = "branch"

    def __init__(self, forced: ForcedProblem, lo: float, hi: float, shape, nsteps: int) -> None:
        self.forced = forced
        self.parameter = forced.parameter
        self.lo, self.hi = float(lo), float(hi)
        self.shape = tuple(shape)
        self.nsteps = int(nsteps)
        self.bounds = ((self.size, self.lo, self.hi),)
        self.monodromy_evaluations = 0
        self.step_changes: list[tuple[float, int]] = []

    @property
    def size(self) -> int:
        """Number of shooting unknowns (segments times n); X has one more, the parameter."""
        return self.shape[0] * self.shape[1]

    def split(self, X):
        """The shooting states and the parameter of a continuation vector.

        Parameters
        ----------
        X : numpy.ndarray
            Continuation vector, length :attr:`size` + 1.

        Returns
        -------
        tuple
            (states of shape ``shape``, parameter value).
        """
        return X[: self.size].reshape(self.shape), float(X[self.size])

    def evaluate(self, X, jacobian=True) -> Evaluation:
        zs, lam = self.split(X)
        args = self.forced.args(lam)
        F, Ms, meas = shooting_residual(self.forced, zs, lam, self.nsteps, jacobian, args)
        F = F.ravel()
        if not jacobian:
            return Evaluation(F, None, None, complete=False)
        self.monodromy_evaluations += 1
        d = 1e-7 * max(1.0, abs(lam))
        Fd = shooting_residual(self.forced, zs, lam + d, self.nsteps, False)[0].ravel()
        J = np.column_stack([shooting_jacobian(Ms), (Fd - F) / d])
        return Evaluation(F, J, (Ms, meas))

    def point(self, X, ev, tangent, iterations) -> BranchPoint:
        Ms, meas = ev.data
        M = monodromy_of(Ms)
        zs, lam = self.split(X)
        return BranchPoint(
            lam, zs.copy(), sorted_multipliers(M), M, tangent.copy(), iterations, X.copy(),
            self.forced.period, self.forced.recorded(lam, zs, meas),
        )  # fmt: skip

    def describe(self, X) -> str:
        return f"{self.parameter} = {float(X[self.size]):.10g}"

    def index(self, point) -> int:
        return point.unstable

    def fixed(self) -> np.ndarray:
        """Unit vector along the parameter: it is held when the step count is refined.

        Returns
        -------
        numpy.ndarray
        """
        e = np.zeros(self.size + 1)
        e[-1] = 1.0
        return e

    def refine(self, X) -> bool:
        """Raise the RK4 step count where the stiffness has grown (RK4 must stay stable).

        Parameters
        ----------
        X : numpy.ndarray
            A converged continuation vector.

        Returns
        -------
        bool
            True if ``nsteps`` was raised (the point is corrected again).

        Raises
        ------
        ShootingError
            If the orbit would need more than ``MAX_STEPS`` steps.
        """
        zs, lam = self.split(X)
        need = self.forced.choose_steps(lam, zs[0], minimum=0)
        if need <= self.nsteps:
            return False
        m = self.shape[0]
        self.nsteps = int(math.ceil(1.25 * need / m) * m)
        self.step_changes.append((lam, self.nsteps))
        return True

    def map_jacobian(self, point):
        """x -> monodromy of the whole orbit from x at the point's parameter (single shooting).

        For the normal forms (:class:`~.normal_forms.Derivatives`).

        Parameters
        ----------
        point : BranchPoint
            A point of the branch.

        Returns
        -------
        callable
            x -> the monodromy (n x n) of the orbit started at x.
        """
        lam = point.param

        def jac(x):
            self.monodromy_evaluations += 1
            Ms = shooting_residual(self.forced, np.asarray(x)[None, :], lam, self.nsteps)[1]
            return Ms[0]

        return jac


def shooting_settings(forced: ForcedProblem, opts: ContinuationOptions) -> tuple[int, int | None]:
    """(segments, nsteps) of a branch: the problem's, unless the (older) options set them."""
    segments = forced.segments if opts.segments is None else int(opts.segments)
    nsteps = forced.nsteps if opts.nsteps is None else int(opts.nsteps)
    return segments, nsteps


def start_vector(forced: ForcedProblem, lam0: float, start, opts: ContinuationOptions):
    """Solve the first orbit; (X0, shape, nsteps) with the branch's step count."""
    segments, given = shooting_settings(forced, opts)
    orb = solve_periodic(forced, lam0, start, segments=segments, nsteps=given,
                         tol=opts.newton_tol)  # fmt: skip
    nsteps = given or math.ceil(1.25 * orb.nsteps)
    nsteps = int(math.ceil(nsteps / segments) * segments)
    return np.r_[orb.z0.ravel(), lam0], orb.z0.shape, nsteps


class PeriodicContinuation(Continuation):
    """Iterator over the points of the branch of a :class:`ForcedProblem` (see :mod:`.iterator`).

    Parameters
    ----------
    problem : ForcedProblem
        The forced system.
    lo, hi : float
        Parameter range; the branch starts at ``lo`` heading up (``direction=+1``) or at ``hi``
        heading down (``direction=-1``) and ends when it leaves the range.
    options : ContinuationOptions, optional
        Steps, tolerances, events (default :class:`ContinuationOptions`).
    start : numpy.ndarray, optional
        Shooting state(s) at the start (default: the problem's guess).
    direction : {1, -1}, optional
        Heading up from ``lo`` or down from ``hi``.

    Raises
    ------
    TypeError
        For a problem that is not a :class:`ForcedProblem`.
    ValueError
        For a range that is not finite with hi > lo.
    ShootingError
        If the first orbit cannot be found.
    """

    def __init__(self, problem: ForcedProblem, lo, hi, options=None, start=None, direction=1):
        if not isinstance(problem, ForcedProblem):
            raise TypeError(f"expected a ForcedProblem, got {type(problem).__name__}")
        if not (math.isfinite(lo) and math.isfinite(hi) and hi > lo):
            raise ValueError(f"need a finite range with hi > lo, got lo={lo!r}, hi={hi!r}")
        opts = options or ContinuationOptions()
        lam0 = float(lo) if direction > 0 else float(hi)
        X0, shape, nsteps = start_vector(problem, lam0, start, opts)
        branch = PeriodicProblem(problem, lo, hi, shape, nsteps)
        super().__init__(branch, X0, branch.fixed(), direction, opts)
        self.forced = problem
        self.parameter = problem.parameter

    @property
    def nsteps(self) -> int:
        """RK4 steps per orbit now (raised along the branch as the stiffness grows)."""
        return self.problem.nsteps

    @property
    def monodromy_evaluations(self) -> int:
        """Monodromy matrices computed so far."""
        return self.problem.monodromy_evaluations


def continue_problem(
    problem: ForcedProblem,
    lo: float,
    hi: float,
    *,
    start=None,
    options: ContinuationOptions | None = None,
    progress=None,
    direction: int = 1,
    attrs: dict | None = None,
    **option_kw,
) -> Branch:
    """Continue the periodic orbits of any :class:`ForcedProblem` over [lo, hi] and locate
    their bifurcations (the engine of :func:`liquidrotor.continue_periodic`).

    Parameters
    ----------
    problem : ForcedProblem
        The forced system.
    lo, hi : float
        Parameter range.
    start : numpy.ndarray, optional
        Shooting state(s) at the start.
    options : ContinuationOptions, optional
        Keyword arguments override its fields.
    progress : callable, optional
        Called with every new point.
    direction : {1, -1}, optional
        Start at lo heading up, or at hi heading down.
    attrs : dict, optional
        Provenance for the branch's Dataset.
    **option_kw
        Fields of :class:`ContinuationOptions` overriding ``options`` (``ds``, ``max_points``,
        ``detect``, ...).

    Returns
    -------
    Branch
        Failures end the branch with ``status`` "failed" and a message; the points so far are
        kept.

    Examples
    --------
    The rotor's forced orbit (what :func:`liquidrotor.continue_periodic` continues):

    >>> from liquidrotor import presets
    >>> from liquidrotor.analyses.periodic import rotor_problem
    >>> br = continue_problem(rotor_problem(presets.paper().variant("equivalent_mass")), 3.8, 4.0)
    >>> br.status, [(b.kind, round(b.param, 2), b.criticality) for b in br.bifurcations]
    ('completed', [('PD', 3.9, 'supercritical')])

    Any forced system works the same way, e.g. x' = mu - x^2 (a fold at mu = 0) beside a
    forced y' = -y + cos(tau) (``tests/model_problems.py``; a right-hand side of one's own is
    compiled into the RK4 flow on first use, which takes seconds)::

        @nb.njit
        def rhs(tau, z, args, dz, jac, want):
            dz[0] = args[0] - z[0] * z[0]
            dz[1] = -z[1] + math.cos(tau)
            jac[0, 0], jac[0, 1], jac[1, 0], jac[1, 1] = -2.0 * z[0], 0.0, 0.0, -1.0
            return 0

        prob = ForcedProblem(rhs, 2, lambda mu: (mu,), "mu", (0, 1, 0, 1))
        br = continue_problem(prob, -0.5, 1.0, start=np.array([1.0, 0.5]), direction=-1)
        br.bifurcations  # one LP point at mu = 0, "nondegenerate"
    """
    opts = options or ContinuationOptions()
    if option_kw:
        opts = opts.replace(**option_kw)
    branch = Branch(problem.parameter, dict(attrs or {}))
    try:
        cont = PeriodicContinuation(problem, lo, hi, opts, start, direction)
    except (ShootingError, np.linalg.LinAlgError) as exc:
        lam0 = lo if direction > 0 else hi
        branch.status = "failed"
        branch.message = f"could not start the branch at {problem.parameter} = {lam0:.10g}: {exc}"
        log.warning("branch ended: %s", branch.message)
        return branch
    run(cont, branch, progress)
    branch.nsteps = cont.problem.nsteps
    return branch


def run(cont: Continuation, branch: Branch, progress=None) -> Branch:
    """Iterate ``cont`` into ``branch``: points, events as Bifurcations, status, counters."""
    done = 0
    try:
        for pt in cont:
            branch.points.append(pt)
            done = _collect(cont, branch, done)
            if progress is not None:
                progress(pt)
    except KeyboardInterrupt:
        cont.status, cont.message = "interrupted", "interrupted; points so far kept"
    except (ShootingError, np.linalg.LinAlgError) as exc:
        cont.status, cont.message = "failed", f"{exc}"
    _collect(cont, branch, done)
    branch.status, branch.message = cont.status, cont.message
    branch.newton_iterations = cont.iterations
    branch.monodromy_evaluations = cont.problem.monodromy_evaluations
    if branch.status == "failed":
        log.warning("%s ended: %s", cont.problem.what, branch.message)
    return branch


def _collect(cont: Continuation, branch: Branch, done: int) -> int:
    crit = cont.opts.criticality
    for loc in cont.located[done:]:
        before = cont.problem.monodromy_evaluations
        branch.events.append(bifurcation_of(cont.problem, loc, crit))
        branch.criticality_evaluations += cont.problem.monodromy_evaluations - before
    return len(cont.located)


def bifurcation_of(problem: PeriodicProblem, loc: Located, criticality: bool = True):
    """A :class:`Bifurcation` from a located event, with its normal form when it has one."""
    pt, c, ev = loc.point, loc.classified, loc.event
    nf = None
    if criticality and c.bifurcation and isinstance(ev, MultiplierKind):
        try:
            d = Derivatives(problem.map_jacobian(pt), pt.zs[0], pt.monodromy)
            nf = ev.normal_form(d)
        except (ShootingError, np.linalg.LinAlgError) as exc:
            log.warning("no normal form of %s at %s: %s", c.label, problem.describe(pt.X), exc)
    return Bifurcation(
        c.label, pt.omega_bar, pt.param, pt.multipliers, pt.zs[0].copy(), loc.index, c.angle,
        normal_form=nf, period=pt.period, event=ev, max_eps=pt.max_eps, max_disk=pt.max_disk,
        record=dict(getattr(pt, "record", {})),
    )  # fmt: skip
