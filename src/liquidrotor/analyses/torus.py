"""Past a Neimark-Sacker point: the stroboscopic section of the torus and its rotation number.

Beyond an NS point of the forced periodic orbit (the rotor with imbalance) the motion at constant
speed is on an invariant torus: sampled once per revolution (tau = 2 pi k, the stroboscopic or
Poincare section) it fills a closed curve around the now unstable periodic orbit x*.
:func:`torus_section` simulates that section at constant omega_bar from a start near x* (or a
given state), drops a settling transient and reports

* the section points and their coordinate w_k = p^H (z_k - x*) in the plane of the critical
  multiplier pair (q, p its eigen- and adjoint vector at x*, p^H q = 1, |q| = 1), so |w| is the
  size of the invariant curve in the units of the normal form
  (:mod:`liquidrotor.continuation.normal_forms`: |w|^2 = -beta / d for a supercritical point);
* the rotation number rho = lim (arg w_K - arg w_0) / (2 pi K): the torus (whirl) frequency
  over the rotor frequency, modulo 1 (at the NS point it is theta / 2 pi of the critical pair);
* the kind: "quasi-periodic" (the points fill the curve), "phase-locked p/q" (they settle on a
  periodic orbit of the section map of period q <= ``max_lock``), "periodic" (back on x*: the
  orbit is stable there) or "escaped" (left the neighbourhood: a subcritical point, or the wall).

The simulation is the compiled RK4 flow at the orbit's step count (no variational equations).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..continuation.kinds import critical_pair
from ..continuation.normal_forms import eigen_triplet
from ..continuation.shooting import ShootingError, simulate_periods
from ..errors import ParameterError
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless
from .periodic import find_periodic_orbit, rotor_problem

__all__ = ["TorusSection", "section_of_orbit", "torus_section"]


@dataclass
class TorusSection:
    """The stroboscopic section of the motion at constant speed (see the module docstring).

    Attributes
    ----------
    omega_bar : float
        The speed omega sqrt(C/g).
    points : numpy.ndarray
        (K, n) states at tau = 2 pi k after the transient.
    center : numpy.ndarray
        The periodic orbit x* at tau = 0.
    w : numpy.ndarray
        Complex coordinate of every point in the critical plane.
    rotation_number : float
        In (0, 1): torus frequency over rotor frequency, modulo 1.
    kind : str
        "quasi-periodic", "phase-locked p/q", "periodic" or "escaped".
    status, message : str
        How the simulation ended, in a word and in words.
    state_labels : tuple of str
        Names of the states (columns of ``points``).
    attrs : dict
        Provenance for the Dataset's attributes.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> rigid = lr.Dimensionless(m_B=0.2, m_D=0.8, k_D=200.0, d_a=0.0, rho=1e-3, sigma=1.0)
    >>> sec = lr.torus_section(rigid, 2.67, periods=50, settle=50)
    >>> sec.points.shape[0], sec.status, sec.radius > 0
    (50, 'completed', True)
    """

    omega_bar: float
    points: np.ndarray
    center: np.ndarray
    w: np.ndarray
    rotation_number: float
    kind: str
    status: str
    message: str
    state_labels: tuple = ()
    attrs: dict = field(default_factory=dict)

    @property
    def radius(self) -> float:
        """Mean |w| of the invariant curve (0 on the periodic orbit)."""
        return float(np.abs(self.w).mean()) if self.w.size else math.nan

    @property
    def locked(self) -> bool:
        """True when the section is phase-locked (a periodic orbit of the map)."""
        return self.kind.startswith("phase-locked")

    def to_dataset(self):
        """The section as an xarray Dataset.

        Returns
        -------
        xarray.Dataset
            ``section`` on (k, state), the critical-plane coordinate ``w_real``,
            ``w_imag`` on k, the orbit ``center``; omega_bar, rotation number, kind, status,
            radius in the attributes.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> rigid = lr.Dimensionless(m_B=0.2, m_D=0.8, k_D=200.0, d_a=0.0, rho=1e-3, sigma=1.0)
        >>> ds = lr.torus_section(rigid, 2.67, periods=50, settle=50).to_dataset()
        >>> ds["section"].dims, ds.attrs["omega_bar"]
        (('k', 'state'), 2.67)
        """
        import xarray as xr

        ds = xr.Dataset(
            {
                "section": (("k", "state"), self.points),
                "w_real": ("k", self.w.real, {"long_name": "critical-plane coordinate, real"}),
                "w_imag": ("k", self.w.imag, {"long_name": "critical-plane coordinate, imag"}),
                "center": ("state", self.center),
            },
            coords={"state": list(self.state_labels) or np.arange(self.center.size)},
            attrs={"omega_bar": self.omega_bar, "rotation_number": self.rotation_number,
                   "kind": self.kind, "status": self.status, "message": self.message,
                   "radius": self.radius, **self.attrs},
        )  # fmt: skip
        return ds

    def plot(self, axes=None):
        """Section in the disk plane and in the critical plane, with the rotation number.

        Parameters
        ----------
        axes : pair of matplotlib.axes.Axes, optional
            Draw into them.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_torus_section

        return plot_torus_section(self, axes=axes)


def _lock(points: np.ndarray, max_lock: int, tol: float) -> int:
    """Smallest q <= max_lock with z_{k+q} = z_k on the recorded points (0 if none)."""
    scale = max(1.0, float(np.abs(points).max()))
    for q in range(1, max_lock + 1):
        if points.shape[0] <= 2 * q:
            break
        if np.abs(points[q:] - points[:-q]).max() < tol * scale:
            return q
    return 0


def torus_section(
    p: Dimensional | Dimensionless,
    omega_bar: float,
    *,
    periods: int = 2000,
    settle: int = 2000,
    start=None,
    amplitude: float = 1e-3,
    orbit_guess=None,
    max_lock: int = 40,
    lock_tol: float = 1e-7,
    **structure_kw,
) -> TorusSection:
    """The stroboscopic section of the rotor's motion at constant omega_bar (past an NS point).

    Parameters
    ----------
    p : Dimensional, Dimensionless, Structure or ReducedModel
        The rotor (with its imbalance). A finite-element rotor runs through
        :func:`~liquidrotor.analyses.structure_switching.torus_section_structure` (the speed
        in Hz; a :class:`~.structure_switching.StructureTorusSection`).
    omega_bar : float
        Speed omega sqrt(C/g), past a Neimark-Sacker point of the forced orbit.
    periods, settle : int
        Revolutions recorded, and revolutions of transient dropped before.
    start : numpy.ndarray, optional
        Initial state at tau = 0 (default: x* + 2 ``amplitude`` Re q, next to the unstable
        orbit).
    amplitude : float, optional
        Offset of the default start along the critical eigenvector, clearances.
    orbit_guess : numpy.ndarray, optional
        A guess for the periodic orbit x* (e.g. a branch point's state).
    max_lock : int, optional
        Phase locking is tested up to this period.
    lock_tol : float, optional
        Relative tolerance of the locking test.
    **structure_kw
        For a finite-element rotor: ``imbalances``, ``gravity``, ``g``, ``reduction`` (as for
        its branch); refused for the paper's rotor.

    Returns
    -------
    TorusSection

    Raises
    ------
    ShootingError
        If the periodic orbit at omega_bar is not found.
    ParameterError
        For keywords of a finite-element rotor given with the paper's rotor.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> rigid = lr.Dimensionless(m_B=0.2, m_D=0.8, k_D=200.0, d_a=0.0, rho=1e-3, sigma=1.0)
    >>> sec = torus_section(rigid, 2.67, periods=100, settle=100)
    >>> sec.kind, round(sec.rotation_number, 2)
    ('quasi-periodic', 0.49)
    """
    from ..structure import ReducedModel, Structure

    if isinstance(p, (Structure, ReducedModel)):  # a finite-element rotor: f in Hz
        from .structure_switching import torus_section_structure

        return torus_section_structure(p, omega_bar, periods=periods, settle=settle, start=start,
                                       amplitude=amplitude, orbit_guess=orbit_guess,
                                       max_lock=max_lock, lock_tol=lock_tol, **structure_kw)
    if structure_kw:
        raise ParameterError(f"torus_section: {sorted(structure_kw)} are options of a "
                             "finite-element rotor only")  # fmt: skip
    q = as_dimensionless(p)
    w = float(omega_bar)
    orb = find_periodic_orbit(q, w, orbit_guess)
    return section_of_orbit(rotor_problem(q), orb, w, periods=periods, settle=settle,
                            start=start, amplitude=amplitude, max_lock=max_lock,
                            lock_tol=lock_tol)  # fmt: skip


def section_of_orbit(
    problem,
    orbit,
    omega_bar: float,
    *,
    periods: int = 2000,
    settle: int = 2000,
    start=None,
    amplitude: float = 1e-3,
    max_lock: int = 40,
    lock_tol: float = 1e-7,
) -> TorusSection:
    """The stroboscopic section next to a periodic orbit past its NS point, for any problem.

    The generic part of :func:`torus_section` (which adds the rotor's problem and orbit): the
    motion started next to the orbit along the critical eigenvector, recorded once per period,
    projected on the critical mode; rotation number from the angle increments, phase locking
    up to period ``max_lock``.

    Parameters
    ----------
    problem : ForcedProblem
        The periodically forced system (its period 2 pi / omega_bar in its own time).
    orbit : PeriodicOrbit
        The unstable periodic orbit at ``omega_bar`` (``z0``, ``monodromy``, ``multipliers``,
        ``nsteps``), e.g. from :func:`liquidrotor.continuation.shooting.solve_periodic`.
    omega_bar : float
        The forcing parameter of ``problem`` at which ``orbit`` was found.
    periods, settle, start, amplitude, max_lock, lock_tol
        As for :func:`torus_section`.

    Returns
    -------
    TorusSection

    Raises
    ------
    ShootingError
        If the orbit has no complex multiplier pair outside the unit circle (not past an NS).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.analyses.periodic import rotor_problem
    >>> rigid = lr.Dimensionless(m_B=0.2, m_D=0.8, k_D=200.0, d_a=0.0, rho=1e-3, sigma=1.0)
    >>> orb = lr.find_periodic_orbit(rigid, 2.67)
    >>> sec = section_of_orbit(rotor_problem(rigid), orb, 2.67, periods=100, settle=100)
    >>> sec.kind
    'quasi-periodic'
    """
    w = float(omega_bar)
    orb = orbit
    mu = critical_pair(orb.multipliers)
    if mu is None:
        raise ShootingError(f"no complex multiplier pair at omega_bar = {w:.6g}: not past an NS")
    _, qv, pv = eigen_triplet(orb.monodromy, mu)
    x_star = orb.z0[0]
    z = x_star + 2.0 * amplitude * qv.real if start is None else np.asarray(start, dtype=float)
    prob = problem
    labels = ()
    status, message = "completed", f"{settle} + {periods} revolutions at omega_bar {w:.6g}"
    try:
        z = simulate_periods(prob, w, z, settle, orb.nsteps) if settle else z
        pts = simulate_periods(prob, w, z, periods, orb.nsteps, record=True)[1:]
    except ShootingError as exc:
        return TorusSection(w, np.empty((0, x_star.size)), x_star, np.empty(0, complex),
                            math.nan, "escaped", "escaped", f"{exc}", labels)  # fmt: skip
    wk = (pts - x_star) @ np.conj(pv)
    # angle increments taken on the branch around the NS angle (near pi an unwrap would alias)
    th0 = float(np.angle(mu))
    inc = np.mod(np.angle(wk[1:] / wk[:-1]) - th0 + math.pi, 2 * math.pi) - math.pi + th0
    rho = float(np.mean(inc) / (2 * math.pi)) % 1.0
    far = float(np.abs(wk).max()) > 0.5 * max(1.0, float(np.abs(x_star).max()))
    k = _lock(pts, max_lock, lock_tol)
    if far:
        kind = "escaped"
        message += "; the motion left the neighbourhood of the periodic orbit"
    elif np.abs(wk[-max(10, wk.size // 10) :]).max() < 1e3 * lock_tol:
        kind = "periodic"
    elif k:
        kind = f"phase-locked {round(rho * k) % k}/{k}"
    else:
        kind = "quasi-periodic"
    sec = TorusSection(w, pts, x_star, wk, float(rho), kind, status, message, labels)
    sec.attrs.update(ns_angle_ratio=float(np.angle(mu)) / (2 * math.pi), nsteps=orb.nsteps)
    return sec
