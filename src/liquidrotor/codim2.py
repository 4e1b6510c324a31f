"""Two-parameter continuation of NS, PD and fold points of the periodic orbit (fig. 4 right).

Minimally augmented system (cf. Kuznetsov 2013, sec. 10.3; Govaerts 2000): the
unknowns Y = (z_0, ..., z_{m-1}, lambda_1, lambda_2) satisfy the shooting
equations F = 0 and one scalar condition g = 0 on the monodromy matrix,

    NS: g = |mu_c|^2 - 1   (mu_c the critical complex pair, angle theta = arg mu_c)
    PD: g = mu_r + 1       (the real multiplier nearest -1)
    LP: g = mu_r - 1       (the real multiplier nearest +1)

continued by pseudo-arclength. g is a smooth function of M while the critical
multipliers are simple; its derivatives are taken by central differences of
the (analytic) monodromy. Along an NS curve the angle theta is tracked; the
curve is reported to turn where d lambda_1/ds or d lambda_2/ds changes sign, to
pass the strong resonances 1:3 and 1:4 where theta = 2 pi/3, pi/2, and to end at
the 1:1 and 1:2 resonances where the pair becomes real (theta -> 0 or pi).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .continuation import Bifurcation, _critical_pair
from .parameters import Dimensional, Dimensionless, as_dimensionless, check_field
from .periodic import (
    ForcedProblem,
    ShootingError,
    monodromy_of,
    rotor_problem,
    rotor_rhs,
    shooting_jacobian,
    shooting_residual,
    sorted_multipliers,
    system_args,
    with_parameter,
)

__all__ = [
    "Codim2Curve",
    "TwoParameterProblem",
    "continue_bifurcation_curve",
    "continue_ns_curve",
    "rotor_problem2",
]  # fmt: skip


@dataclass(frozen=True)
class TwoParameterProblem:
    """A forced system with two parameters: ``make_args(l1, l2)`` -> rhs arguments."""

    rhs: object
    n: int
    make_args: object
    names: tuple[str, str]
    measure_index: tuple = (0, 1, 2, 3)

    def at(self, l2: float) -> ForcedProblem:
        """The one-parameter problem in lambda_1 at fixed lambda_2."""
        return ForcedProblem(
            self.rhs, self.n, lambda l1: self.make_args(l1, l2), self.names[0], self.measure_index
        )


def rotor_problem2(p: Dimensional | Dimensionless, second: str = "sigma") -> TwoParameterProblem:
    """The rotor in (omega_bar, ``second``), ``second`` any Dimensionless field (default sigma)."""
    q = as_dimensionless(p)
    check_field(q, second)

    def make(l1, l2):
        return system_args(with_parameter(q, second, l2), l1)

    return TwoParameterProblem(rotor_rhs, rotor_problem(q).n, make, ("omega_bar", second))


def _g(kind: str, M: np.ndarray) -> tuple[float, float | None]:
    mu = sorted_multipliers(M)
    if kind == "NS":
        c = _critical_pair(mu)
        if c is None:
            raise ShootingError("no complex multiplier pair left: the NS curve ended (1:1 or 1:2)")
        return abs(c) ** 2 - 1.0, float(np.angle(c))
    r = mu[np.abs(mu.imag) <= 1e-9].real
    if r.size == 0:
        raise ShootingError("no real multiplier left for the PD/LP condition")
    target = -1.0 if kind == "PD" else 1.0
    return float(r[np.argmin(np.abs(r - target))] - target), None


@dataclass
class Codim2Curve:
    """A curve of NS, PD or LP points in two parameters.

    Attributes
    ----------
    kind : str
    names : (str, str)
    l1, l2 : numpy.ndarray
        The two parameters along the curve.
    angle : numpy.ndarray
        NS angle theta (rad) along the curve (NaN-free: empty for PD/LP).
    events : list of (str, float, float, str)
        ("turn", l1, l2, which parameter) , ("resonance 1:k", l1, l2, "") in the order met.
    status, message : how and where the curve ended.
    """

    kind: str
    names: tuple
    l1: list = field(default_factory=list)
    l2: list = field(default_factory=list)
    angle: list = field(default_factory=list)
    states: list = field(default_factory=list)
    events: list = field(default_factory=list)
    status: str = "running"
    message: str = ""
    monodromy_evaluations: int = 0

    def arrays(self):
        return np.array(self.l1), np.array(self.l2), np.array(self.angle)

    def to_dataset(self):
        import xarray as xr

        l1, l2, th = self.arrays()
        ds = xr.Dataset(
            {self.names[0]: ("point", l1), self.names[1]: ("point", l2)},
            attrs={"kind": self.kind, "status": self.status, "message": self.message},
        )
        if th.size:
            ds["angle"] = ("point", th, {"units": "rad"})
            ds["frequency_ratio"] = ("point", th / (2 * np.pi), {"units": "1"})
        return ds

    def plot(self, ax=None, label=None, style=None):
        from .plots import plot_codim2

        return plot_codim2(self, ax=ax, label=label, style=style)


def continue_bifurcation_curve(
    problem: TwoParameterProblem,
    bif: Bifurcation,
    l2_start: float,
    box: tuple[float, float, float, float],
    *,
    nsteps: int,
    ds: float = 0.05,
    ds_min: float = 1e-5,
    ds_max: float = 0.3,
    max_points: int = 400,
    tol: float = 1e-9,
    direction: int = 1,
    progress: Callable | None = None,
) -> Codim2Curve:
    """Continue a located NS, PD or LP point in two parameters inside ``box``.

    Parameters
    ----------
    problem : TwoParameterProblem
    bif : Bifurcation
        The starting point (from :func:`~liquidrotor.continuation.continue_periodic`).
    l2_start : float
        Value of the second parameter at which ``bif`` was found.
    box : (l1_min, l1_max, l2_min, l2_max)
        The curve ends when it leaves the box.
    nsteps : int
        RK4 steps per period (take the branch's).
    direction : +1 or -1
        Initial direction in the second parameter.
    """
    kind = bif.kind
    if kind not in ("NS", "PD", "LP"):
        raise ValueError(f"cannot continue a {kind!r} point; use NS, PD or LP")
    n = problem.n
    curve = Codim2Curve(kind, problem.names)

    def model(Y):
        return problem.at(Y[-1]), Y[-2]

    def F_and_g(Y, want=True):
        prob, l1 = model(Y)
        F, Ms, _meas = shooting_residual(prob, Y[:n].reshape(1, n), l1, nsteps, True)
        curve.monodromy_evaluations += 1
        M = monodromy_of(Ms)
        g, th = _g(kind, M)
        return np.r_[F.ravel(), g], Ms, th

    def jac(Y, base, g0):
        """[dF/dY; dg/dY]: shooting block analytic, F_lambda and dg/dY by forward differences."""
        J = np.empty((n + 1, n + 2))
        J[:n, :n] = shooting_jacobian(base)
        G0 = None
        for k in range(n + 2):
            h = 1e-7 * max(1.0, abs(Y[k]))
            Yp = Y.copy()
            Yp[k] += h
            if k < n:
                # only g needs the perturbed monodromy; F's z-derivatives are the shooting block
                J[n, k] = (F_and_g(Yp)[0][n] - g0) / h
            else:
                if G0 is None:
                    G0 = F_and_g(Y)[0]
                J[:, k] = (F_and_g(Yp)[0] - G0) / h
        return J

    def correct(Yp, t):
        """Chord Newton (Jacobian at the predictor), refreshed once if it stalls."""
        Y = Yp.copy()
        G, Ms, th = F_and_g(Y)
        J = jac(Y, Ms, G[n])
        refreshed = False
        for it in range(16):
            dY = np.linalg.solve(np.vstack([J, t]), -np.r_[G, t @ (Y - Yp)])
            Y = Y + dY
            G, Ms, th = F_and_g(Y)
            if np.abs(dY).max() < tol:
                return Y, J, th
            if it == 7 and not refreshed:
                J = jac(Y, Ms, G[n])
                refreshed = True
        raise ShootingError("corrector of the codim-2 curve did not converge")

    Y = np.r_[bif.state, bif.omega if problem.names[0] == "omega_bar" else bif.param, l2_start]
    e = np.zeros(n + 2)
    e[-2] = 1.0
    # first solve at fixed lambda_2 (hyperplane lambda_2 = const), then the tangent
    fix = np.zeros(n + 2)
    fix[-1] = 1.0
    Y, J, th = correct(Y, fix)
    t = np.linalg.solve(np.vstack([J, fix]), np.r_[np.zeros(n + 1), 1.0])
    t *= direction / np.linalg.norm(t)
    l1min, l1max, l2min, l2max = box
    step = ds
    resonances = {3: 2 * math.pi / 3, 4: math.pi / 2}

    def record(Y, th):
        curve.l1.append(float(Y[-2]))
        curve.l2.append(float(Y[-1]))
        curve.states.append(Y[:n].copy())
        if th is not None:
            curve.angle.append(th)
        if progress is not None:
            progress(curve)

    record(Y, th)
    t_prev = t
    stalled = 0
    while len(curve.l1) < max_points:
        if not (l1min <= Y[-2] <= l1max and l2min <= Y[-1] <= l2max):
            curve.status = "completed"
            curve.message = (
                f"left the box at {problem.names[0]}={Y[-2]:.6g}, {problem.names[1]}={Y[-1]:.6g}"
            )
            return curve
        try:
            Yn, J, thn = correct(Y + step * t, t)
        except (ShootingError, np.linalg.LinAlgError, ValueError) as exc:
            step *= 0.5
            if step < ds_min:
                curve.status = "ended"
                curve.message = (
                    f"ended at {problem.names[0]}={Y[-2]:.8g}, "
                    f"{problem.names[1]}={Y[-1]:.8g}: {exc}"
                )
                return curve
            continue
        if not (l1min <= Yn[-2] <= l1max and l2min <= Yn[-1] <= l2max):
            curve.status = "completed"
            curve.message = (
                f"left the box after {problem.names[0]}={Y[-2]:.6g}, {problem.names[1]}={Y[-1]:.6g}"
            )
            return curve
        tn = np.linalg.solve(np.vstack([J, t]), np.r_[np.zeros(n + 1), 1.0])
        tn /= np.linalg.norm(tn)
        for k, name in ((-2, problem.names[0]), (-1, problem.names[1])):
            if np.sign(tn[k]) != np.sign(t_prev[k]) and t_prev[k] != 0:
                curve.events.append(("turn", float(Yn[-2]), float(Yn[-1]), name))
        if kind == "NS" and curve.angle:
            for k, r in resonances.items():
                if (curve.angle[-1] - r) * (thn - r) < 0:
                    curve.events.append((f"resonance 1:{k}", float(Yn[-2]), float(Yn[-1]), ""))
        Y, t, t_prev = Yn, tn, tn
        record(Y, thn)
        stalled = stalled + 1 if step < 20 * ds_min else 0
        if stalled >= 25:
            curve.status = "stalled"
            curve.message = (
                f"stalled at {problem.names[0]}={Y[-2]:.8g}, {problem.names[1]}={Y[-1]:.8g}: "
                "steps stay tiny near a degenerate point (e.g. a 1:2 resonance, where PD and "
                "NS curves meet)"
            )
            return curve
        step = min(step * 1.3, ds_max)
    curve.status, curve.message = "max_points", f"stopped after {max_points} points"
    return curve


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
    ``second_range`` (default a decade around the rotor's value). ``branch`` is that
    one-parameter branch when the caller has it already (it is not recomputed).
    """
    from .continuation import continue_periodic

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
    if not both_directions:
        return c1
    c2 = continue_bifurcation_curve(prob, bif, v2, box, nsteps=ns, direction=-1, **kw)
    out = Codim2Curve(kind, prob.names)
    out.l1 = c2.l1[::-1] + c1.l1[1:]
    out.l2 = c2.l2[::-1] + c1.l2[1:]
    out.angle = c2.angle[::-1] + c1.angle[1:]
    out.states = c2.states[::-1] + c1.states[1:]
    out.events = c2.events[::-1] + c1.events
    out.status = f"{c2.status} / {c1.status}"
    out.message = f"one end: {c2.message}; other end: {c1.message}"
    out.monodromy_evaluations = c1.monodromy_evaluations + c2.monodromy_evaluations
    return out
