"""Periodic solutions of forced systems: (multiple) shooting, monodromy, Floquet multipliers.

A system forced with period 2 pi in tau (the rotor with imbalance, eq. 15a) has its stationary
response as a fixed point of the period map, x(2 pi) = x(0): no phase condition and no unknown
period. ``ForcedProblem.periods = k`` asks for a fixed point of the k-th iterate (a
period-doubled orbit: k = 2). The period map is the compiled RK4 flow of :mod:`.flow` with its
exact discrete variational equations, so Newton converges quadratically and the multipliers are
those of the map whose fixed point is computed. The step count is chosen from the spectral
radius of the Jacobian (stability of RK4: |h lambda| <= 2.2 with margin) and an accuracy floor,
and is kept fixed along a branch so that the discrete map is smooth in the parameters.

Multiple shooting splits the period into m segments with unknown states at their starts (for
strongly unstable orbits); the monodromy is the product of the segment matrices.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..limits import MAX_SEGMENTS, check_size
from .flow import generic_flow, measure_pairs

__all__ = [
    "ForcedProblem",
    "PeriodicOrbit",
    "ShootingError",
    "default_record",
    "monodromy_of",
    "shooting_jacobian",
    "shooting_residual",
    "solve_periodic",
    "sorted_multipliers",
]

TWO_PI = 2.0 * math.pi


#: Most RK4 steps per period the shooting takes (guards runaway step counts and hangs).
MAX_STEPS = 200_000


class ShootingError(RuntimeError):
    """Newton's method for the periodic orbit failed (message says where and why).

    Also raised where the orbit leaves the model's domain (the journal at the wall) and where
    one period would need more than :data:`MAX_STEPS` RK4 steps.

    Examples
    --------
    >>> from liquidrotor import ShootingError, find_periodic_orbit, presets
    >>> try:
    ...     find_periodic_orbit(presets.paper().variant("empty"), 2.0, max_iter=1)
    ... except ShootingError as exc:
    ...     print(str(exc)[:36])
    Newton did not converge in 1 iterati
    """


@dataclass(frozen=True)
class ForcedProblem:
    """A 2 pi-periodically forced system z' = f(tau, z; lambda) for shooting and continuation.

    Attributes
    ----------
    rhs : numba dispatcher
        ``rhs(tau, z, args, dz, jac, want_jac) -> status`` (0 = ok).
    n : int
        State dimension.
    make_args : callable
        lambda -> the ``args`` tuple of ``rhs``.
    parameter : str
        Name of lambda.
    measure_index : sequence of int pairs
        The flow's peaks over the orbit: per pair (i, j), max hypot(z[i], z[j]) (what
        :attr:`record` receives as ``peaks``); rows of four (i, j, k, l) measure
        hypot(z[i] - z[k], z[j] - z[l]) (-1: nothing subtracted). A flat tuple is read as
        pairs: (0, 1, 2, 3) is two peaks (the default None: that on four states or more, else
        the pair (0, 1)).
    omega_of : callable
        lambda -> the speed reported by the default record (``omega_bar``).
    guess : callable, optional
        lambda -> initial state for the shooting.
    outside_message : str
        What a nonzero status of ``rhs`` means (said in the ShootingError).
    flow : callable, optional
        A cached compiled specialisation of :func:`~liquidrotor.continuation.flow.flow` for
        ``rhs`` (see :mod:`.flow`); default the generic kernel, compiled once per process.
    second_order : bool
        z = (q, q') with dq/dtau = q' (the variational product skips the kinematic rows).
    periods : int
        Forcing periods per orbit: 1, or 2 for the period-doubled orbit.
    record : callable, optional
        What a point records (as BifurcationKit's ``record_from_solution``):
        ``record(lam, zs, peaks) -> dict`` of named floats, with ``zs`` the shooting states
        (segments, n) and ``peaks`` the flow's maxima (one per pair of ``measure_index``). Every
        branch point and bifurcation carries it (``BranchPoint.record``); default
        :func:`default_record`.
    segments : int
        Shooting segments of the branch (a shooting setting of the problem; 1: single
        shooting).
    nsteps : int, optional
        RK4 steps per orbit of the branch (default from the Jacobian's spectral radius,
        :meth:`choose_steps`, raised along the branch when the stiffness grows).

    Examples
    --------
    A forced linear oscillator x'' + 0.1 x' + 4 x = cos(tau) in the tests' model problems;
    here the rotor's (``liquidrotor.analyses.periodic.rotor_problem``):

    >>> from liquidrotor import presets
    >>> from liquidrotor.analyses.periodic import rotor_problem
    >>> prob = rotor_problem(presets.paper().variant("empty"))
    >>> prob.n, prob.parameter, prob.second_order
    (8, 'omega_bar', True)
    """

    rhs: object
    n: int
    make_args: object
    parameter: str = "lambda"
    measure_index: tuple | None = None
    omega_of: object = None
    guess: object = None
    outside_message: str = "the right-hand side left its domain"
    flow: object = None
    second_order: bool = False
    periods: int = 1
    record: object = None
    segments: int = 1
    nsteps: int | None = None

    def __post_init__(self) -> None:
        if self.flow is None:
            object.__setattr__(self, "flow", generic_flow(self.rhs))
        object.__setattr__(self, "_pairs", measure_pairs(self.measure_index, self.n))
        if int(self.periods) < 1:
            raise ValueError(f"periods must be >= 1, got {self.periods!r}")
        if int(self.segments) < 1:
            raise ValueError(f"segments must be >= 1, got {self.segments!r}")
        if self.nsteps is not None and not 1 <= int(self.nsteps) <= MAX_STEPS:
            raise ValueError(f"nsteps must be in 1..{MAX_STEPS} or None, got {self.nsteps!r}")
        if self.second_order and self.n % 2:
            raise ValueError(f"a second-order system needs an even n, got {self.n}")

    @property
    def half(self) -> int:
        """Number of coordinates q of a second-order system z = (q, q'); 0 otherwise."""
        return self.n // 2 if self.second_order else 0

    @property
    def measure_pairs(self) -> np.ndarray:
        """``measure_index`` as the flow's (m, 2) or (m, 4) int64 array of pairs."""
        return self._pairs

    @property
    def period(self) -> float:
        """Length of the orbit in tau: 2 pi times ``periods``."""
        return TWO_PI * self.periods

    def with_periods(self, periods: int) -> ForcedProblem:
        """The same system asked for orbits of ``periods`` forcing periods.

        Parameters
        ----------
        periods : int
            Forcing periods per orbit (2: the period-doubled orbit).

        Returns
        -------
        ForcedProblem

        Examples
        --------
        >>> from liquidrotor import presets
        >>> from liquidrotor.analyses.periodic import rotor_problem
        >>> prob = rotor_problem(presets.paper().variant("empty")).with_periods(2)
        >>> prob.periods, prob.period == 4 * 3.141592653589793
        (2, True)
        """
        return replace(self, periods=int(periods))

    def recorded(self, lam: float, zs: np.ndarray, peaks) -> dict:
        """What a point at ``lam`` records: :attr:`record`, else :func:`default_record`.

        Parameters
        ----------
        lam : float
            The parameter's value.
        zs : numpy.ndarray
            Shooting states, shape (segments, n).
        peaks : numpy.ndarray
            The flow's maxima over the orbit (one per pair of ``measure_index``).

        Returns
        -------
        dict
            Names to floats.

        Raises
        ------
        TypeError
            If the record is not a mapping of names to numbers.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> from liquidrotor.analyses.periodic import rotor_problem
        >>> prob = rotor_problem(presets.paper().variant("empty"))
        >>> sorted(prob.recorded(2.0, np.zeros((1, 8)), np.zeros(2)))
        ['max_disk', 'max_eps', 'omega_bar']
        """
        if self.record is None:
            return default_record(self.omega(lam), peaks)
        return checked_record(self.record(float(lam), zs, np.asarray(peaks, dtype=float)))

    def args(self, lam: float) -> tuple:
        """The right-hand side's ``args`` at parameter value ``lam`` (``make_args(lam)``).

        Parameters
        ----------
        lam : float
            The parameter's value.

        Returns
        -------
        tuple
        """
        return self.make_args(lam)

    def omega(self, lam: float) -> float:
        """omega_bar at parameter value ``lam`` (``lam`` itself without ``omega_of``).

        Parameters
        ----------
        lam : float
            The parameter's value.

        Returns
        -------
        float
        """
        return float(lam) if self.omega_of is None else float(self.omega_of(lam))

    def jacobian(self, lam: float, tau: float, z: np.ndarray) -> np.ndarray:
        """The right-hand side's Jacobian df/dz at (tau, z).

        Parameters
        ----------
        lam : float
            The parameter's value.
        tau : float
            Time (forcing phase), rad.
        z : numpy.ndarray
            State.

        Returns
        -------
        numpy.ndarray
            Shape (n, n).

        Raises
        ------
        ShootingError
            If the right-hand side fails there (nonzero status).
        """
        dz = np.empty(self.n)
        jac = np.zeros((self.n, self.n))
        st = self.rhs(
            float(tau), np.ascontiguousarray(z, dtype=float), self.args(lam), dz, jac, True
        )
        if st != 0:
            raise ShootingError(
                f"the right-hand side failed (status {st}) at {self.parameter}={lam}"
            )
        return jac

    def choose_steps(self, lam: float, z: np.ndarray, minimum: int = 256) -> int:
        """RK4 steps per orbit so that |h lambda_max| <= 2.2 at z, at least ``minimum``.

        Parameters
        ----------
        lam : float
            The parameter's value.
        z : numpy.ndarray
            A state on (or near) the orbit; the Jacobian is taken there at tau = 0 and pi.
        minimum : int, optional
            Accuracy floor of steps per forcing period (default 256).

        Returns
        -------
        int
            Steps per orbit (``periods`` times the steps per forcing period).

        Raises
        ------
        ShootingError
            Beyond :data:`MAX_STEPS` (the count grows like 1/omega_bar^2 for the rotor: at
            omega_bar 0.01 a period would need millions of steps and minutes).
        """
        rho = max(np.abs(np.linalg.eigvals(self.jacobian(lam, t, z))).max() for t in (0.0, math.pi))
        n = self.periods * max(minimum, math.ceil(TWO_PI * rho / 2.2))
        if n > MAX_STEPS:
            raise ShootingError(
                f"one period at {self.parameter} = {lam:.6g} needs {n:,} RK4 steps (the "
                f"stiffness over the forcing period), more than {MAX_STEPS:,}: the forced "
                "orbit is not computed there (for the rotor: the speed is too low; start the "
                "range higher)"
            )
        return n


def default_record(omega_bar: float, peaks) -> dict:
    """The record of a problem that defines none: its speed and the flow's two peaks under
    the names of the paper's rotor (``omega_bar``, ``max_eps``, ``max_disk``), which the
    branches' Datasets write.

    Parameters
    ----------
    omega_bar : float
        The speed (a model problem's parameter itself).
    peaks : sequence of float
        The flow's maxima over the orbit (the first two are recorded; NaN where missing).

    Returns
    -------
    dict

    Examples
    --------
    >>> default_record(2.0, [0.5, 0.1])
    {'omega_bar': 2.0, 'max_eps': 0.5, 'max_disk': 0.1}
    """
    first = [float(peaks[k]) if k < len(peaks) else math.nan for k in (0, 1)]
    return {"omega_bar": float(omega_bar), "max_eps": first[0], "max_disk": first[1]}


def checked_record(rec) -> dict:
    """A record as a plain dict of str -> float (TypeError naming what is wrong)."""
    try:
        return {str(k): float(v) for k, v in dict(rec).items()}
    except (TypeError, ValueError) as exc:
        raise TypeError(f"a problem's record must map names to floats, got {rec!r}") from exc


@dataclass(frozen=True)
class PeriodicOrbit:
    """A 2 pi-periodic solution at one parameter value.

    Attributes
    ----------
    param : float
        The problem's parameter (omega_bar for the rotor by default).
    omega_bar : float
        Speed omega sqrt(C/g) of the orbit.
    z0 : numpy.ndarray
        Shooting states, shape (segments, n); row 0 is the state at tau = 0.
    monodromy : numpy.ndarray
        dz(2 pi)/dz(0).
    multipliers : numpy.ndarray
        Floquet multipliers, by descending modulus.
    max_eps, max_disk : float
        Amplitude measures over the orbit (the first two peaks; rotor: journal eccentricity,
        disk radius / C; NaN for a problem with fewer).
    newton_iterations, nsteps : int
        Newton iterations and RK4 steps per period.
    residual : float
        max |x(2 pi) - x(0)| at convergence.
    record : dict
        What the problem records at the orbit (its ``record`` hook).
    peaks : numpy.ndarray
        The flow's maxima over the orbit, one per pair of ``measure_index``.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> orb = lr.find_periodic_orbit(lr.presets.paper().variant("empty"), 2.0)
    >>> orb.z0.shape, orb.stable, bool(abs(orb.multipliers).max() < 1)
    ((1, 8), True, True)
    """

    param: float
    omega_bar: float
    z0: np.ndarray
    monodromy: np.ndarray
    multipliers: np.ndarray
    max_eps: float
    max_disk: float
    newton_iterations: int
    nsteps: int
    residual: float
    record: dict = field(default_factory=dict, compare=False)
    peaks: np.ndarray = field(default_factory=lambda: np.zeros(0), compare=False, repr=False)

    @property
    def stable(self) -> bool:
        """All multipliers strictly inside the unit circle."""
        return bool(np.abs(self.multipliers).max() < 1.0)


def shooting_residual(problem: ForcedProblem, zs, lam, nsteps, want_M=True, args=None):
    """Residual F_j = phi_j(z_j) - z_{j+1} of (multiple) shooting, segment matrices and measures.

    ``args`` are the right-hand side's arguments at ``lam`` when the caller has them.
    """
    args = problem.args(lam) if args is None else args
    m, n = zs.shape
    F = np.empty((m, n))
    Ms = np.empty((m, n, n)) if want_M else np.empty((m, 1, 1))
    midx = problem.measure_pairs
    meas = np.zeros(midx.shape[0])
    worst = np.zeros(midx.shape[0])
    seg = max(1, nsteps // m)
    T = problem.period
    for j in range(m):
        zout = np.empty(n)
        t0, t1 = T * j / m, T * (j + 1) / m
        st = problem.flow(
            np.ascontiguousarray(zs[j]),
            t0,
            t1,
            seg,
            args,
            want_M,
            zout,
            Ms[j],
            meas,
            midx,
            problem.half,
        )
        if st != 0:
            raise ShootingError(
                f"{problem.outside_message} while shooting at {problem.parameter} = {lam:.10g}"
            )
        F[j] = zout - zs[(j + 1) % m]
        worst = np.maximum(worst, meas)
    return F, Ms, worst


def shooting_jacobian(Ms: np.ndarray) -> np.ndarray:
    """Block-cyclic Jacobian dF/dz of multiple shooting: M_j on the diagonal, -I to the right."""
    m, n, _ = Ms.shape
    A = np.zeros((m * n, m * n))
    for j in range(m):
        A[j * n : (j + 1) * n, j * n : (j + 1) * n] = Ms[j]
        k = (j + 1) % m
        A[j * n : (j + 1) * n, k * n : (k + 1) * n] -= np.eye(n)
    return A


def monodromy_of(Ms: np.ndarray) -> np.ndarray:
    """Product M_{m-1} ... M_0 of the segment matrices."""
    M = np.eye(Ms.shape[1])
    for Mj in Ms:
        M = Mj @ M
    return M


def sorted_multipliers(M: np.ndarray) -> np.ndarray:
    mu = np.linalg.eigvals(M)
    return mu[np.argsort(-np.abs(mu), kind="stable")]


def simulate_periods(problem: ForcedProblem, lam, z0, periods: int, nsteps: int,
                     record: bool = False):  # fmt: skip
    """State after an integer number of forcing periods (to settle onto a stable orbit).

    ``nsteps`` are RK4 steps per forcing period. With ``record`` the states at every period
    (the stroboscopic section, shape (periods + 1, n)) are returned instead.
    """
    args = problem.args(lam)
    z = np.array(z0, dtype=float)
    out = np.empty_like(z)
    midx = problem.measure_pairs
    meas = np.zeros(midx.shape[0])
    rows = [z.copy()] if record else None
    for k in range(periods):
        st = problem.flow(z, TWO_PI * k, TWO_PI * (k + 1), nsteps, args, False, out,
                          np.empty((1, 1)), meas, midx, problem.half)  # fmt: skip
        if st != 0:
            raise ShootingError(
                f"{problem.outside_message} in the simulation at "
                f"{problem.parameter} = {lam:.10g}, period {k + 1}"
            )
        z = out.copy()
        if record:
            rows.append(z)
    return np.array(rows) if record else z


def spread(problem: ForcedProblem, lam, z0, segments, nsteps) -> np.ndarray:
    """Multiple-shooting start: integrate a state at tau = 0 over the first segments."""
    zs = [np.array(z0, dtype=float)]
    args = problem.args(lam)
    midx = problem.measure_pairs
    meas = np.zeros(midx.shape[0])
    T = problem.period
    for j in range(segments - 1):
        out = np.empty_like(zs[0])
        t0, t1 = T * j / segments, T * (j + 1) / segments
        problem.flow(zs[-1], t0, t1, max(1, nsteps // segments), args, False, out,
                     np.empty((1, 1)), meas, midx, problem.half)  # fmt: skip
        zs.append(out)
    return np.array(zs)


def solve_periodic(
    problem: ForcedProblem,
    lam: float,
    z_guess=None,
    *,
    segments: int = 1,
    nsteps: int | None = None,
    settle_periods: int = 0,
    tol: float = 1e-10,
    max_iter: int = 25,
) -> PeriodicOrbit:
    """Newton's method for x(T) = x(0), T = 2 pi ``problem.periods`` (single/multiple shooting).

    Parameters
    ----------
    problem : ForcedProblem
        The forced system.
    lam : float
        The parameter's value.
    z_guess : numpy.ndarray, optional
        State at tau = 0, or (segments, n) shooting states; default ``problem.guess(lam)``.
    segments : int, optional
        Shooting segments (1: single shooting; more for strongly unstable orbits).
    nsteps : int, optional
        RK4 steps per orbit (default from the Jacobian's spectral radius,
        :meth:`ForcedProblem.choose_steps`).
    settle_periods : int, optional
        Forcing periods simulated from the guess first (onto a stable orbit).
    tol : float, optional
        Newton's tolerance on the correction and (times 1000) on the residual.
    max_iter : int, optional
        Most Newton iterations.

    Returns
    -------
    PeriodicOrbit

    Raises
    ------
    ShootingError
        If Newton does not converge or the right-hand side leaves its domain.
    ValueError
        For segments < 1, or no guess for a problem without a default guess.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> from liquidrotor.analyses.periodic import rotor_problem
    >>> orb = solve_periodic(rotor_problem(presets.paper().variant("empty")), 2.0, segments=2)
    >>> orb.z0.shape, orb.residual < 1e-10
    ((2, 8), True)
    """
    # the Newton system is a dense (segments n) x (segments n) matrix, with a few copies
    check_size("segments", segments, maximum=MAX_SEGMENTS,
               memory=lambda m: 4 * (m * problem.n) ** 2 * 8, what="the shooting Jacobian")
    if z_guess is None:
        if problem.guess is None:
            raise ValueError("z_guess is required for a problem without a default guess")
        z_guess = problem.guess(lam)
    zs = np.array(z_guess, dtype=float, copy=True)
    z0 = zs if zs.ndim == 1 else zs[0]
    if nsteps is None:
        nsteps = problem.choose_steps(lam, z0)
    nsteps = int(math.ceil(nsteps / segments) * segments)
    if settle_periods:
        z0 = simulate_periods(problem, lam, z0, settle_periods, nsteps // problem.periods)
        zs = z0
    if zs.ndim == 1:
        zs = spread(problem, lam, zs, segments, nsteps)
    m, n = zs.shape
    res = math.inf
    for it in range(1, max_iter + 1):
        F, Ms, meas = shooting_residual(problem, zs, lam, nsteps)
        res = float(np.abs(F).max())
        if not math.isfinite(res):
            raise ShootingError(f"non-finite shooting residual at {problem.parameter} = {lam:.10g}")
        dz = np.linalg.solve(shooting_jacobian(Ms), -F.ravel())
        zs = zs + dz.reshape(m, n)
        if float(np.abs(dz).max()) < tol and res < 1e3 * tol:
            F, Ms, meas = shooting_residual(problem, zs, lam, nsteps)
            M = monodromy_of(Ms)
            first = [float(meas[k]) if k < meas.size else math.nan for k in (0, 1)]
            return PeriodicOrbit(
                float(lam), problem.omega(lam), zs, M, sorted_multipliers(M), first[0],
                first[1], it, nsteps, float(np.abs(F).max()), problem.recorded(lam, zs, meas),
                meas.copy(),
            )  # fmt: skip
    raise ShootingError(
        f"Newton did not converge in {max_iter} iterations at {problem.parameter} = {lam:.10g} "
        f"(last residual {res:.3g})"
    )
