"""Pseudo-arclength continuation: one iterator over a problem, events detected on the way.

A :class:`ContinuationProblem` is a curve G(X) = 0 with G: R^{N+1} -> R^N (a branch of
periodic orbits in one parameter, a curve of bifurcation points in two, a branch of limit
cycles); :class:`Continuation` iterates over its points (Keller's pseudo-arclength method):

* predictor X + ds t along the unit tangent t, which solves [DG; t_prev^T] t = [0; 1];
* corrector: Newton (or chord Newton, reusing the last Jacobian while it contracts) on
  [G(X); t^T (X - X_pred)] = 0, so folds are passed;
* step control: ds grows after fast corrections and shrinks after slow ones, halves after a
  failure; the curve ends when ds falls below ds_min, when the point leaves the problem's
  bounds (landing exactly on them), after ``max_points``, or when the steps stay tiny
  (``stall_points``);
* events (:mod:`.kinds`): sign changes of every event's test function between consecutive
  points are located by the Illinois variant of regula falsi on a cubic Hermite arc through
  both points (the parameter alone stalls at a fold); a step is halved while the problem's
  index (multipliers outside the unit circle) changes by more than the events found explain.

The same iterator continues the one-parameter branches (:mod:`.arclength`) and the minimally
augmented codim-2 curves (:mod:`.codim2`).
"""

from __future__ import annotations

import dataclasses
import logging
import math
from abc import ABC, abstractmethod
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..limits import MAX_SEGMENTS, check_size
from ..units import check_scalar
from .kinds import Classified, Event, resolve
from .shooting import MAX_STEPS, ShootingError

__all__ = [
    "Continuation",
    "ContinuationOptions",
    "ContinuationProblem",
    "Evaluation",
    "Located",
]

log = logging.getLogger(__name__)

#: Corrector iterations below which ds grows and above which it shrinks, per corrector.
_FAST_SLOW = {"newton": (3, 6), "chord": (5, 9)}
#: Loosest corrector tolerance accepted (the step criterion |dX| < newton_tol).
MAX_NEWTON_TOL = 1e-4
#: Largest residual a converged point may leave, relative to max(1, |X|).
RESIDUAL_MAX = 1e-6


def _solved(G: np.ndarray, X: np.ndarray) -> bool:
    """A converged point must solve its equations, whatever the step criterion says."""
    return float(np.abs(G).max()) <= RESIDUAL_MAX * max(1.0, float(np.abs(X).max()))


@dataclass(frozen=True)
class ContinuationOptions:
    """Options of the pseudo-arclength continuation (frozen, validated).

    Parameters
    ----------
    ds, ds_min, ds_max : float
        Initial, smallest and largest arclength step.
    max_points : int
        Points at most.
    newton_tol : float
        Corrector tolerance (max |dX|), at most 1e-6.
    newton_max_iter : int
        Corrector iterations at most.
    segments : int, optional
        Shooting segments of a branch of periodic orbits. A shooting setting: set it on the
        problem (:class:`~.shooting.ForcedProblem` ``segments``); given here (the older
        place), it overrides the problem's (None: the problem's).
    nsteps : int, optional
        RK4 steps per period, likewise a setting of the problem (``ForcedProblem.nsteps``),
        overridden when given here (None: the problem's, else from the Jacobian's spectral
        radius, raised along the branch when the stiffness grows).
    locate_tol : float
        Tolerance in arclength of located events.
    detect : tuple of str or Event
        Events to detect: "LP", "PD", "NS" or :class:`~liquidrotor.continuation.kinds.Event`
        objects.
    corrector : str
        "newton" (fresh Jacobian every iteration) or "chord" (the last Jacobian while it
        contracts, refreshed when it does not).
    refine : int
        Halvings of a step at most when the index changes more than its events explain.
    growth : float
        Factor by which ds grows after a fast correction (> 1).
    criticality : bool
        Compute the normal-form coefficient of every located bifurcation.
    stall_points : int
        If > 0: stop ("stalled") after that many consecutive points with ds < 20 ds_min.

    Raises
    ------
    ParameterError
        For inconsistent steps, counts < 1, an unknown corrector or event.

    Examples
    --------
    >>> opts = ContinuationOptions(ds_max=0.2, detect=("PD", "NS"))
    >>> opts.replace(ds=0.1).ds
    0.1
    """

    ds: float = 0.05
    ds_min: float = 1e-6
    ds_max: float = 0.1
    max_points: int = 2000
    newton_tol: float = 1e-10
    newton_max_iter: int = 8
    segments: int | None = None
    nsteps: int | None = None
    locate_tol: float = 1e-10
    detect: tuple = ("LP", "PD", "NS")
    corrector: str = "newton"
    refine: int = 6
    growth: float = 1.5
    criticality: bool = True
    stall_points: int = 0

    def __post_init__(self) -> None:
        for name in ("ds", "ds_min", "ds_max", "newton_tol", "locate_tol"):  # real numbers only
            object.__setattr__(self, name, check_scalar(getattr(self, name), name))
        for name in ("max_points", "newton_max_iter", "segments", "nsteps"):  # whole numbers
            if getattr(self, name) is not None:  # segments, nsteps: None = the problem's own
                object.__setattr__(self, name, check_scalar(getattr(self, name), name,
                                                            integer=True))  # fmt: skip
        if not (0 < self.ds_min <= self.ds <= self.ds_max and math.isfinite(self.ds_max)):
            raise ParameterError(
                f"need 0 < ds_min <= ds <= ds_max, got {self.ds_min}, {self.ds}, {self.ds_max}"
            )
        for name in ("max_points", "newton_max_iter", "segments"):
            if name == "segments" and self.segments is None:
                continue
            if int(getattr(self, name)) < (2 if name == "max_points" else 1):
                raise ParameterError(f"{name} must be >= {2 if name == 'max_points' else 1}, "
                                     f"got {getattr(self, name)}")  # fmt: skip
        if self.segments is not None:
            check_size("segments", self.segments, maximum=MAX_SEGMENTS)
        if self.nsteps is not None and not 1 <= int(self.nsteps) <= MAX_STEPS:
            raise ParameterError(f"nsteps must be in 1..{MAX_STEPS} or None, got {self.nsteps}")
        if not (0 < self.newton_tol <= MAX_NEWTON_TOL and self.locate_tol > 0):
            raise ParameterError(
                f"newton_tol must be in (0, {MAX_NEWTON_TOL:g}] (a looser corrector accepts "
                f"points that are no solutions) and locate_tol > 0, got {self.newton_tol!r}, "
                f"{self.locate_tol!r}"
            )
        if self.corrector not in _FAST_SLOW:
            raise ParameterError(
                f"corrector must be one of {sorted(_FAST_SLOW)}, got {self.corrector!r}"
            )
        if not self.growth > 1.0 or self.refine < 0 or self.stall_points < 0:
            raise ParameterError("need growth > 1, refine >= 0, stall_points >= 0")
        try:
            object.__setattr__(self, "detect", resolve(tuple(self.detect)))
        except ValueError as exc:
            raise ParameterError(f"detect: {exc}") from None

    def replace(self, **changes) -> ContinuationOptions:
        """A copy with some fields changed (unknown names are refused).

        Parameters
        ----------
        **changes
            Option names and their new values (validated again).

        Returns
        -------
        ContinuationOptions

        Raises
        ------
        ParameterError
            For an unknown option or an invalid value.

        Examples
        --------
        >>> ContinuationOptions().replace(max_points=50, corrector="chord").corrector
        'chord'
        >>> ContinuationOptions().replace(step=0.1)  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        liquidrotor.errors.ParameterError: unknown continuation options ['step']; known: ...
        """
        known = {f.name for f in dataclasses.fields(self)}
        bad = sorted(set(changes) - known)
        if bad:
            raise ParameterError(f"unknown continuation options {bad}; known: {sorted(known)}")
        return dataclasses.replace(self, **changes)

    @property
    def events(self) -> tuple[Event, ...]:
        """The events to detect as objects (``detect`` with the names resolved)."""
        return self.detect


@dataclass
class Evaluation:
    """G(X) (and DG(X)) with what the problem needs to build a point (``data``).

    Attributes
    ----------
    G : numpy.ndarray
        The residual, length N.
    J : numpy.ndarray or None
        The Jacobian DG(X), N x (N + 1), when asked for.
    data : object
        Whatever the problem's :meth:`ContinuationProblem.point` needs (e.g. the monodromy).
    complete : bool
        Whether ``data`` suffices for a point (a cheap residual may not).
    """

    G: np.ndarray
    J: np.ndarray | None
    data: object = None
    complete: bool = True


@dataclass
class Located:
    """An event found between points ``index`` and ``index + 1`` of the curve."""

    event: Event
    point: object
    classified: Classified
    index: int
    s: float = 0.0


class ContinuationProblem(ABC):
    """A curve G(X) = 0 with G: R^{N+1} -> R^N, continued by :class:`Continuation`.

    Subclasses implement :meth:`evaluate`, :meth:`point` and :meth:`describe` and set
    ``bounds`` (coordinate index, lower, upper) - the curve ends where it leaves them.
    """

    bounds: tuple = ()
    #: What the curve is called in messages ("branch", "curve").
    what: str = "branch"
    #: Status when the step size collapses.
    collapse_status: str = "failed"

    @abstractmethod
    def evaluate(self, X: np.ndarray, jacobian: bool = True) -> Evaluation:
        """G(X), and DG(X) if ``jacobian``.

        Parameters
        ----------
        X : numpy.ndarray
            The continuation vector, length N + 1.
        jacobian : bool, optional
            Whether DG(X) is needed (the chord corrector asks for it less often).

        Returns
        -------
        Evaluation

        Raises
        ------
        ShootingError
            Where G is undefined (e.g. the orbit leaves the model's domain).
        """

    @abstractmethod
    def point(self, X: np.ndarray, ev: Evaluation, tangent: np.ndarray, iterations: int):
        """The point object of a converged X.

        Parameters
        ----------
        X : numpy.ndarray
            The converged continuation vector.
        ev : Evaluation
            Its evaluation (complete).
        tangent : numpy.ndarray
            The unit tangent at X.
        iterations : int
            Corrector iterations spent.

        Returns
        -------
        object
            The problem's point (e.g. :class:`~liquidrotor.continuation.results.BranchPoint`),
            which the events' test functions read.
        """

    @abstractmethod
    def describe(self, X: np.ndarray) -> str:
        """Where X is, for messages ("omega_bar = 2.5").

        Parameters
        ----------
        X : numpy.ndarray
            A continuation vector.

        Returns
        -------
        str
        """

    def refine(self, X: np.ndarray) -> bool:
        """Raise the problem's resolution at X if needed; True if it changed (re-correct).

        Parameters
        ----------
        X : numpy.ndarray
            A converged continuation vector.

        Returns
        -------
        bool
            False by default (nothing to refine).
        """
        return False

    def fixed(self) -> np.ndarray | None:
        """Unit vector of the constraint that holds the parameter(s) after :meth:`refine`.

        Returns
        -------
        numpy.ndarray or None
            None by default (a problem that refines returns one).
        """
        return None

    def index(self, point) -> int | None:
        """An integer that the events explain (unstable multipliers), or None.

        Parameters
        ----------
        point : object
            A point of the curve.

        Returns
        -------
        int or None
            When it changes between two points more than the located events explain, the
            step is refined (halved) to find the missed event.
        """
        return None

    def accepted(self, point) -> None:  # noqa: B027 - an optional hook
        """Called with every point of the curve (e.g. to move a phase condition).

        Parameters
        ----------
        point : object
            The point just accepted.
        """

    def inside(self, X: np.ndarray) -> bool:
        """Whether X lies within every one of :attr:`bounds`.

        Parameters
        ----------
        X : numpy.ndarray
            A continuation vector.

        Returns
        -------
        bool
        """
        return all(lo <= X[i] <= hi for i, lo, hi in self.bounds)


class Continuation:
    """Iterator over the points of a pseudo-arclength continuation of ``problem``.

    Parameters
    ----------
    problem : ContinuationProblem
        The curve G(X) = 0.
    X0 : numpy.ndarray
        An approximate first point, corrected under the constraint e^T (X - X0) = 0.
    e : numpy.ndarray
        Unit vector of that constraint (e.g. the parameter held fixed).
    direction : {1, -1}
        Orientation of the first tangent: sign of t^T e.
    options : ContinuationOptions, optional
        Steps, tolerances and the events to detect (default :class:`ContinuationOptions`).

    Attributes
    ----------
    located : list of Located
        The events found so far, in the order met.
    status, message : str
        How and where the curve ended ("running" while iterating).
    """

    def __init__(self, problem: ContinuationProblem, X0, e, direction: int = 1,
                 options: ContinuationOptions | None = None) -> None:  # fmt: skip
        if direction not in (1, -1):
            raise ValueError(f"direction must be +1 or -1, got {direction!r}")
        self.problem = problem
        self.X0 = np.asarray(X0, dtype=float)
        self.e = np.asarray(e, dtype=float)
        self.direction = direction
        self.opts = options or ContinuationOptions()
        self.located: list[Located] = []
        self.corrections = 0
        self.iterations = 0
        self.status = "running"
        self.message = ""
        self._J: np.ndarray | None = None
        self._J_fresh = False
        self._tests: dict = {}

    # ------------------------------------------------------------ corrector
    def correct(self, Xp: np.ndarray, t: np.ndarray, reuse: bool = True):
        """Newton (or chord) iteration on [G; t^T (X - Xp)] = 0.

        Parameters
        ----------
        Xp : numpy.ndarray
            The predictor.
        t : numpy.ndarray
            Normal of the constraint hyperplane through Xp (the tangent).
        reuse : bool, optional
            The chord corrector may start from the last converged point's Jacobian.

        Returns
        -------
        tuple
            (X, evaluation, iterations).

        Raises
        ------
        ShootingError
            If the residual is not finite or the corrector does not converge.
        """
        o = self.opts
        prob = self.problem
        chord = o.corrector == "chord"
        X = Xp.copy()
        # the chord starts from the Jacobian of the previous converged point if it was
        # evaluated there (it sets the tangent), else from a fresh one at the predictor
        J = self._J if (chord and reuse and self._J_fresh) else None
        ev = None
        last = math.inf
        self.corrections += 1
        for it in range(1, o.newton_max_iter + 1):
            if J is None:
                ev = prob.evaluate(X, True)
                J = ev.J
            else:
                ev = prob.evaluate(X, False)
            if not np.all(np.isfinite(ev.G)):
                raise ShootingError(f"non-finite residual at {prob.describe(X)}")
            dX = np.linalg.solve(np.vstack([J, t]), -np.r_[ev.G, t @ (X - Xp)])
            X = X + dX
            self.iterations += 1
            step = float(np.abs(dX).max())
            if step < o.newton_tol and _solved(ev.G, X):
                self._J_fresh = not ev.complete
                if not ev.complete:
                    ev = prob.evaluate(X, True)
                    J = ev.J
                elif ev.J is None:
                    ev.J = J
                self._J = J
                return X, ev, it
            if not chord or step > 0.3 * last:
                J = None  # Newton, or the chord does not contract: a fresh Jacobian
            last = step
        raise ShootingError(f"corrector did not converge in {o.newton_max_iter} iterations")

    def tangent(self, J: np.ndarray, t_prev: np.ndarray) -> np.ndarray:
        """The unit tangent: the null vector of J oriented along the previous tangent.

        Parameters
        ----------
        J : numpy.ndarray
            DG at the point, N x (N + 1).
        t_prev : numpy.ndarray
            The previous tangent (t^T t_prev > 0 fixes the orientation).

        Returns
        -------
        numpy.ndarray
            Unit vector, length N + 1.
        """
        t = np.linalg.solve(np.vstack([J, t_prev]), np.r_[np.zeros(J.shape[0]), 1.0])
        return t / np.linalg.norm(t)

    def _converged_point(self, X, ev, t, its):
        return self.problem.point(X, ev, t, its)

    # ------------------------------------------------------------ iteration
    def start(self):
        """The first point: X0 corrected with e fixed, tangent oriented by ``direction``.

        Returns
        -------
        tuple
            (X, tangent, point).

        Raises
        ------
        ShootingError
            If X0 cannot be corrected (the message says where).
        """
        try:
            X, ev, its = self.correct(self.X0, self.e, reuse=False)
        except (ShootingError, np.linalg.LinAlgError) as exc:
            raise ShootingError(
                f"could not start the {self.problem.what} at {self.problem.describe(self.X0)}: "
                f"{exc}"
            ) from None
        t = self.tangent(ev.J, self.e)
        if (t @ self.e) * self.direction < 0:
            t = -t
        return X, t, self._converged_point(X, ev, t, its)

    def __iter__(self) -> Iterator:
        o = self.opts
        prob = self.problem
        X, t, point = self.start()
        prob.accepted(point)
        yield point
        ds = o.ds
        count = 1
        small = 0
        landed = False
        while count < o.max_points:
            if landed or (count > 1 and not prob.inside(X)):
                self.status, self.message = "completed", f"reached {prob.describe(X)}"
                return
            step, landing = self._step_to_bounds(X, t, ds)
            try:
                Xn, ev, its = self.correct(X + step * t, t)
                tn = self.tangent(ev.J, t)
            except (ShootingError, np.linalg.LinAlgError, ValueError) as exc:
                ds *= 0.5
                if ds < o.ds_min:
                    self.status = prob.collapse_status
                    self.message = (f"step size collapsed below ds_min = {o.ds_min:g} at "
                                    f"{prob.describe(X)}: {exc}")  # fmt: skip
                    return
                continue
            if prob.refine(Xn):
                Xn, ev, its = self.correct(Xn, prob.fixed(), reuse=False)
                tn = self.tangent(ev.J, t)
            new = self._converged_point(Xn, ev, tn, its)
            done = len(self.located)
            self._detect(point, new, count - 1, 0)
            X, t, point = Xn, tn, new
            prob.accepted(point)
            landed = landing
            count += 1
            yield point
            ends = [x for x in self.located[done:] if x.event.terminal]
            if ends:
                self.status = "completed"
                self.message = f"{ends[0].classified.label} at {prob.describe(ends[0].point.X)}"
                return
            fast, slow = _FAST_SLOW[o.corrector]
            if its <= fast:
                ds = min(ds * o.growth, o.ds_max)
            elif its >= slow:
                ds = max(ds * 0.6, o.ds_min)
            small = small + 1 if ds < 20 * o.ds_min else 0
            if o.stall_points and small >= o.stall_points:
                self.status = "stalled"
                self.message = (f"stalled at {prob.describe(X)}: steps stay tiny near a "
                                "degenerate point")  # fmt: skip
                return
        self.status, self.message = "max_points", f"stopped after max_points = {o.max_points}"

    def _step_to_bounds(self, X, t, ds):
        """Shorten the step so that the predictor lands on the nearest bound it would cross."""
        best, landing = ds, False
        for i, lo, hi in self.problem.bounds:
            if abs(t[i]) <= 1e-3:
                continue
            bound = hi if t[i] > 0 else lo
            to_bound = (bound - X[i]) / t[i]
            if 0 < to_bound <= best:
                best, landing = to_bound, True
        return best, landing

    # ------------------------------------------------------------ events
    def test_value(self, event: Event, point) -> float:
        """The event's test function at a point (evaluated once per point and event).

        Parameters
        ----------
        event : Event
            The event.
        point : object
            A point of the curve.

        Returns
        -------
        float
            A sign change between consecutive points marks the event.
        """
        key = (id(point), id(event))
        if key not in self._tests:
            self._tests[key] = (point, float(event.test(point)))
        return self._tests[key][1]

    def arc(self, a, b):
        """Cubic Hermite arc H(s), s in [0, 1], through points a and b, and its chord.

        Parameters
        ----------
        a, b : object
            Consecutive points (with ``X`` and ``tangent``).

        Returns
        -------
        tuple
            (H, u, L): the arc as a function of s, the chord's unit vector and its length.
        """
        Xa, Xb = a.X, b.X
        u = Xb - Xa
        L = float(np.linalg.norm(u))
        u = u / L
        ta, tb = a.tangent, b.tangent

        def H(s):
            s2, s3 = s * s, s * s * s
            return ((2 * s3 - 3 * s2 + 1) * Xa + (s3 - 2 * s2 + s) * L * ta
                    + (3 * s2 - 2 * s3) * Xb + (s3 - s2) * L * tb)  # fmt: skip

        return H, u, L

    def point_at(self, H, u, s: float):
        """The converged point near H(s), corrected across the chord u.

        Parameters
        ----------
        H : callable
            The arc of :meth:`arc`.
        u : numpy.ndarray
            The chord's unit vector.
        s : float
            Position on the arc, in [0, 1].

        Returns
        -------
        object
            The problem's point.
        """
        X, ev, its = self.correct(H(s), u)
        # the point's own tangent (null vector of DG there), not the chord: events whose test
        # is a tangent component (a curve's turn) are located with it
        return self._converged_point(X, ev, self.tangent(ev.J, u), its)

    def midpoint(self, a, b):
        """The converged point half way along the arc between a and b.

        Parameters
        ----------
        a, b : object
            Consecutive points.

        Returns
        -------
        object
            The problem's point.
        """
        H, u, _ = self.arc(a, b)
        return self.point_at(H, u, 0.5)

    def locate(self, a, b, fn, tol: float | None = None):
        """Zero of fn between consecutive points a and b (Illinois regula falsi on the arc).

        Parameters
        ----------
        a, b : object
            Consecutive points with fn of opposite signs.
        fn : callable
            point -> float (an event's locator).
        tol : float, optional
            Arclength tolerance (default the options' ``locate_tol``).

        Returns
        -------
        tuple
            (point, s): the located point and its position on the arc.
        """
        H, u, L = self.arc(a, b)
        s0, s1, f0, f1 = 0.0, 1.0, fn(a), fn(b)
        best, sb = b, 1.0
        side = 0
        for _ in range(60):
            s = s1 - f1 * (s1 - s0) / (f1 - f0) if f1 != f0 else 0.5 * (s0 + s1)
            if not (min(s0, s1) < s < max(s0, s1)):
                s = 0.5 * (s0 + s1)
            pt = self.point_at(H, u, s)
            fs = fn(pt)
            best, sb = pt, s
            if fs == 0.0:
                break
            if (fs > 0) == (f1 > 0):
                s1, f1 = s, fs
                if side == -1:
                    f0 *= 0.5
                side = -1
            else:
                s0, f0 = s, fs
                if side == 1:
                    f1 *= 0.5
                side = 1
            if abs(s1 - s0) * L < (self.opts.locate_tol if tol is None else tol):
                break
        return best, sb

    def _events(self, a, b, index: int) -> list[Located]:
        found = []
        for event in self.opts.events:
            fa, fb = self.test_value(event, a), self.test_value(event, b)
            if not (np.isfinite(fa) and np.isfinite(fb)) or np.sign(fa) == np.sign(fb):
                continue
            pt, s = b, 1.0
            if event.locate:
                try:
                    pt, s = self.locate(a, b, event.locator(a, b), event.locate_tol)
                except (ShootingError, np.linalg.LinAlgError) as exc:
                    log.warning("could not locate %s between points %d and %d: %s",
                                event.name, index, index + 1, exc)  # fmt: skip
            found.append(Located(event, pt, event.classify(pt), index, s))
        return found

    def _detect(self, a, b, index: int, depth: int) -> None:
        """Locate the events between a and b; refine the step while the index is unexplained."""
        saved = self._J, self._J_fresh
        try:
            found = self._events(a, b, index)
            ia, ib = self.problem.index(a), self.problem.index(b)
            explained = sum(x.event.explains(x.classified.label) for x in found)
            if ia is not None and abs(ia - ib) > explained and depth < self.opts.refine:
                try:
                    m = self.midpoint(a, b)
                except (ShootingError, np.linalg.LinAlgError) as exc:
                    log.warning("could not refine between points %d and %d: %s",
                                index, index + 1, exc)  # fmt: skip
                else:
                    self._detect(a, m, index, depth + 1)
                    self._detect(m, b, index, depth + 1)
                    return
            self.located.extend(sorted(found, key=lambda x: x.s))
        finally:
            self._J, self._J_fresh = saved
            self._tests = {k: v for k, v in self._tests.items() if v[0] is b}
