"""Two-parameter continuation of NS, PD and fold points of the periodic orbit (fig. 4 right).

A curve of codim-1 points is a minimally augmented *problem* (Kuznetsov 2013, sec. 10.3;
Govaerts 2000) continued by the same iterator as the branches (:mod:`.iterator`): the unknowns
X = (z, lambda_1, lambda_2) satisfy the shooting equations F = 0 and the kind's scalar
condition g(M) = 0 on the monodromy matrix (:meth:`.kinds.MultiplierKind.condition`),

    NS: g = |mu_c|^2 - 1   (mu_c the critical complex pair, angle theta = arg mu_c)
    PD: g = mu_r + 1       (the real multiplier nearest -1)
    LP: g = mu_r - 1       (the real multiplier nearest +1)

g is smooth in M while the critical multipliers are simple, with dg = Re(c w^H dM v) (w, v the
left and right eigenvectors). So its gradient in z needs no n perturbed monodromies: since the
second derivative of the map is symmetric, w^H (dM/dz_k) v = (w^H D_v M)_k with the single
directional derivative D_v M (one forward difference per real direction: two for NS, one for
PD/LP); the parameter columns are forward differences. The corrector is the chord Newton.

Along an NS curve the angle theta is tracked; events (marked at the first point past them) are
the turns of the curve in either parameter and the strong resonances the kind names
(:attr:`.kinds.MultiplierKind.resonances`: 1:3 and 1:4, theta = 2 pi/3, pi/2, for NS); the
curve ends at the 1:1 and 1:2 resonances where the pair becomes real.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .iterator import Continuation, ContinuationOptions, ContinuationProblem, Evaluation
from .kinds import KINDS, Classified, Event, MultiplierKind
from .results import Bifurcation, Codim2Curve, CurvePoint
from .shooting import (
    ForcedProblem,
    ShootingError,
    monodromy_of,
    shooting_residual,
    sorted_multipliers,
)

__all__ = [
    "CODIM2_DEFAULTS",
    "Codim2Curve",
    "MinimallyAugmentedProblem",
    "Resonance",
    "Turn",
    "TwoParameterProblem",
    "continue_bifurcation_curve",
]

#: Options of a codim-2 curve unless the caller says otherwise.
CODIM2_DEFAULTS = ContinuationOptions(
    ds=0.05, ds_min=1e-5, ds_max=0.3, max_points=400, newton_tol=1e-9, newton_max_iter=16,
    corrector="chord", detect=(), criticality=False, refine=0, growth=1.3, stall_points=25,
)  # fmt: skip


@dataclass(frozen=True)
class TwoParameterProblem:
    """A forced system with two parameters: ``make_args(l1, l2)`` -> rhs arguments.

    Attributes
    ----------
    rhs : numba dispatcher
        ``rhs(tau, z, args, dz, jac, want_jac) -> status`` (0 = ok), as for
        :class:`~.shooting.ForcedProblem`.
    n : int
        State dimension.
    make_args : callable
        (l1, l2) -> the ``args`` tuple of ``rhs``.
    names : tuple of str
        The two parameters' names (the first is continued on the branch).
    measure_index : sequence of int pairs
        The flow's amplitude measures (see :class:`~.shooting.ForcedProblem`).
    outside_message : str
        What a nonzero status of ``rhs`` means.
    flow : callable, optional
        A cached compiled flow for ``rhs`` (see :class:`~.shooting.ForcedProblem`).
    second_order : bool
        z = (q, q') with dq/dtau = q'.
    record : callable, optional
        What a point of the one-parameter problems records (see
        :class:`~.shooting.ForcedProblem`).
    """

    rhs: object
    n: int
    make_args: object
    names: tuple[str, str]
    measure_index: tuple | None = None
    outside_message: str = "the right-hand side left its domain"
    flow: object = None
    second_order: bool = False
    record: object = None

    def at(self, l2: float) -> ForcedProblem:
        """The one-parameter problem in lambda_1 at fixed lambda_2.

        Parameters
        ----------
        l2 : float
            The second parameter's value.

        Returns
        -------
        ForcedProblem
            Continued in ``names[0]``.
        """
        return ForcedProblem(
            self.rhs, self.n, lambda l1: self.make_args(l1, l2), self.names[0],
            self.measure_index, outside_message=self.outside_message, flow=self.flow,
            second_order=self.second_order, record=self.record,
        )  # fmt: skip


class Turn(Event):
    """The curve turns in coordinate ``k`` of X: dX_k/ds changes sign, located where the
    tangent's component vanishes (the extreme value of that parameter along the curve, e.g.
    the lowest speed of a stability boundary over the second parameter)."""

    locate = True
    #: A turn is an extreme of a parameter: flat there, so an arclength of 1e-5 places the
    #: parameter's value to ~1e-10 (the default 1e-10 cost a hundred corrections per turn).
    locate_tol = 1e-5

    def __init__(self, k: int, name: str) -> None:
        self.k, self.name = k, name

    def test(self, point) -> float:
        return float(point.tangent[self.k])

    def classify(self, point) -> Classified:
        return Classified("turn", False)


class Resonance(Event):
    """The NS angle passes 2 pi / k (strong resonance 1:k; marked, not located)."""

    locate = False

    def __init__(self, k: int) -> None:
        self.k = k
        self.name = f"resonance 1:{k}"

    def test(self, point) -> float:
        return math.nan if point.angle is None else point.angle - 2.0 * math.pi / self.k

    def classify(self, point) -> Classified:
        return Classified(self.name, False)


class MinimallyAugmentedProblem(ContinuationProblem):
    """Shooting equations plus one condition on the multipliers, in two parameters.

    Parameters
    ----------
    two : TwoParameterProblem
        The system in two parameters.
    kind : MultiplierKind
        Its :meth:`~.kinds.MultiplierKind.condition` is the defining equation.
    nsteps : int
        RK4 steps per period (take the branch's).
    box : tuple of float
        (l1_min, l1_max, l2_min, l2_max): the curve ends where it leaves the box.
    """

    what = "curve"
    collapse_status = "ended"

    def __init__(self, two: TwoParameterProblem, kind: MultiplierKind, nsteps: int, box) -> None:
        self.two, self.kind, self.nsteps = two, kind, int(nsteps)
        n = two.n
        self.n = n
        self.bounds = ((n, box[0], box[1]), (n + 1, box[2], box[3]))
        self.monodromy_evaluations = 0

    def _map(self, z, l1, l2):
        prob = self.two.at(l2)
        F, Ms, _ = shooting_residual(prob, z.reshape(1, self.n), l1, self.nsteps, True)
        self.monodromy_evaluations += 1
        return F.ravel(), monodromy_of(Ms)

    def evaluate(self, X, jacobian=True) -> Evaluation:
        n = self.n
        z, l1, l2 = X[:n], float(X[n]), float(X[n + 1])
        F, M = self._map(z, l1, l2)
        cond = self.kind.condition(M)
        G = np.r_[F, cond.g]
        if not jacobian:
            return Evaluation(G, None, (M, cond))
        J = np.empty((n + 1, n + 2))
        J[:n, :n] = M - np.eye(n)
        h = 1e-7 * max(1.0, float(np.abs(z).max()))
        DvM = np.zeros((n, n), dtype=complex)
        for part, unit in ((cond.v.real, 1.0), (cond.v.imag, 1j)):
            if np.any(part):
                DvM += unit * (self._map(z + h * part, l1, l2)[1] - M) / h
        J[n, :n] = (cond.c * (np.conj(cond.w) @ DvM)).real
        for k, (a, b) in enumerate(((1, 0), (0, 1))):
            d = 1e-7 * max(1.0, abs(X[n + k]))
            Fd, Md = self._map(z, l1 + a * d, l2 + b * d)
            J[:, n + k] = (np.r_[Fd, self.kind.condition(Md).g] - G) / d
        return Evaluation(G, J, (M, cond))

    def point(self, X, ev, tangent, iterations) -> CurvePoint:
        M, cond = ev.data
        n = self.n
        return CurvePoint(float(X[n]), float(X[n + 1]), X[:n].copy(), sorted_multipliers(M), M,
                          cond.angle, tangent.copy(), iterations, X.copy())  # fmt: skip

    def describe(self, X) -> str:
        a, b = self.two.names
        return f"{a}={X[self.n]:.8g}, {b}={X[self.n + 1]:.8g}"


def continue_bifurcation_curve(
    problem: TwoParameterProblem,
    bif: Bifurcation,
    l2_start: float,
    box: tuple[float, float, float, float],
    *,
    nsteps: int,
    options: ContinuationOptions | None = None,
    direction: int = 1,
    progress: Callable | None = None,
    tol: float | None = None,
    **option_kw,
) -> Codim2Curve:
    """Continue a located NS, PD or LP point in two parameters inside ``box``.

    Parameters
    ----------
    problem : TwoParameterProblem
        The system in two parameters.
    bif : Bifurcation
        The starting point (from :func:`~liquidrotor.continue_periodic`).
    l2_start : float
        Value of the second parameter at which ``bif`` was found.
    box : tuple of float
        (l1_min, l1_max, l2_min, l2_max): the curve ends where it leaves the box.
    nsteps : int
        RK4 steps per period (take the branch's).
    options : ContinuationOptions, optional
        Default :data:`CODIM2_DEFAULTS` (chord corrector); keyword arguments (``ds``,
        ``ds_min``, ``ds_max``, ``max_points``, ...) override its fields, ``tol`` is
        ``newton_tol``.
    direction : {1, -1}, optional
        Initial direction in the second parameter.
    progress : callable, optional
        Called with the curve after every new point.
    tol : float, optional
        The corrector's tolerance (``newton_tol``).
    **option_kw
        Fields of :class:`ContinuationOptions` overriding ``options``.

    Returns
    -------
    Codim2Curve
        Failures end the curve with ``status`` "ended" and a message; the points so far are
        kept.

    Raises
    ------
    ValueError
        If ``bif`` is not of a kind with a codim-2 condition.

    Examples
    --------
    The first PD point of the equivalent-mass rotor continued in (omega_bar, sigma) (the
    rotor's problem in two parameters; its compiled flow is cached):

    >>> import liquidrotor as lr
    >>> from liquidrotor.analyses.branches import rotor_problem2
    >>> eqm = lr.presets.paper().variant("equivalent_mass")
    >>> sigma = eqm.to_dimensionless().sigma
    >>> br = lr.continue_periodic(eqm, 3.8, 4.0)
    >>> pd = br.bifurcations[0]
    >>> curve = continue_bifurcation_curve(rotor_problem2(eqm), pd, sigma,
    ...                                    (3.8, 4.0, sigma, 1.05 * sigma), nsteps=br.nsteps,
    ...                                    max_points=3)
    >>> curve.kind, curve.names, len(curve.l1), curve.l2[-1] > sigma
    ('PD', ('omega_bar', 'sigma'), 3, True)
    """
    kind = bif.event if isinstance(bif.event, MultiplierKind) else KINDS.get(bif.kind)
    if kind is None:
        raise ValueError(f"cannot continue a {bif.kind!r} point; use NS, PD or LP")
    opts = options or CODIM2_DEFAULTS
    if tol is not None:
        option_kw["newton_tol"] = tol
    n = problem.n
    events = (Turn(n, problem.names[0]), Turn(n + 1, problem.names[1]))
    events += tuple(Resonance(k) for k in kind.resonances)
    opts = opts.replace(detect=events, **option_kw)
    aug = MinimallyAugmentedProblem(problem, kind, nsteps, box)
    l1 = bif.omega if problem.names[0] == "omega_bar" else bif.param
    X0 = np.r_[bif.state, l1, l2_start]
    fix = np.zeros(n + 2)
    fix[-1] = 1.0
    cont = Continuation(aug, X0, fix, direction, opts)
    curve = Codim2Curve(kind.name, problem.names)
    done = 0
    last = None
    try:
        for pt in cont:
            last = pt
            curve.l1.append(pt.l1)
            curve.l2.append(pt.l2)
            curve.states.append(pt.state)
            if pt.angle is not None:
                curve.angle.append(pt.angle)
            for loc in cont.located[done:]:
                p = loc.point
                which = loc.event.name if loc.classified.label == "turn" else ""
                curve.events.append((loc.classified.label, p.l1, p.l2, which))
            done = len(cont.located)
            if progress is not None:
                progress(curve)
    except KeyboardInterrupt:
        cont.status, cont.message = "interrupted", "interrupted; points so far kept"
    except (ShootingError, np.linalg.LinAlgError) as exc:
        cont.status, cont.message = "ended", f"{exc}"
    curve.status, curve.message = cont.status, cont.message
    if curve.status == "completed" and last is not None:
        curve.message = f"left the box at {aug.describe(last.X)}"
    curve.monodromy_evaluations = aug.monodromy_evaluations
    return curve
