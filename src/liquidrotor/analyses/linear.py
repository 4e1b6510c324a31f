"""Linear analysis: fixed-bearing frequencies, static equilibrium, balanced-rotor stability.

All speeds are omega_bar = omega sqrt(C/g) and all eigenvalues are returned in
units of sqrt(g/C) (lambda_bar = omega_bar * lambda_tau), so that a whirl at
frequency Omega has Im(lambda_bar) = Omega sqrt(C/g) and the whirl frequency
ratio is Im(lambda_bar) / omega_bar.

The linearisation is the rotor's structure's (:func:`~liquidrotor.model.structure_of` in
Table 1's units, through :class:`~liquidrotor.model.ConstantSpeedSystem`): its matrices at
omega_bar, K = K0 + omega_bar K1 + omega_bar^2 K2 of eqs. (16)-(18), with the film station's
analytic Jacobian at the static journal position, the journal's closed-form equilibrium
(the bearing model's ``static_journal``). A rigid bearing pins the journal (rows x_B'' =
-(x_B + 2 x_B') in tau, eigenvalue -omega_bar twice in sqrt(g/C)).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
from scipy.optimize import brentq

from ..bearings import bearing_force
from ..errors import ParameterError
from ..io import rotor_attrs
from ..limits import check_scan
from ..model.matrices import matrices
from ..model.paper_structure import structure_of
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless
from ..model.systems import ConstantSpeedSystem
from ..structure import StaticEquilibrium, StationCoefficients, Structure, station_coefficients
from ..structure import equilibrium as structure_equilibrium
from ..units import rotor_scales, speed_to_omega_bar, with_si_speeds

log = logging.getLogger(__name__)

__all__ = [
    "BalancedStability",
    "BearingCoefficients",
    "Equilibrium",
    "balanced_stability",
    "bearing_coefficients",
    "equilibrium",
    "fixed_bearing_frequencies",
    "linear_eigenvalues",
]


def paper_only(where: str, options: dict) -> None:
    """Refuse the options that only a general rotor's (:class:`Structure`) version takes."""
    if options:
        raise ParameterError(f"{where}: {', '.join(sorted(options))} apply only to a general "
                             "rotor (a liquidrotor.structure.Structure), not to the paper's "
                             "rotor")  # fmt: skip


def _check_speed(name: str, w, rotor=None) -> float:
    """omega_bar > 0 of a number or (with the rotor's C and g) of a Hz, rpm, rad/s quantity."""
    w = float(speed_to_omega_bar(w, *rotor_scales(rotor), name))
    if not (math.isfinite(w) and w > 0.0):
        raise ParameterError(f"{name} must be a finite number > 0, got {w!r}")
    return w


def fixed_bearing_frequencies(p: Dimensional | Dimensionless) -> np.ndarray:
    """Eigenfrequencies omega_bar of the rotor on fixed bearings (undamped, non-rotating).

    The journal is held at the bearing centre; what remains is the disk on the
    shaft spring k_D and, when filled, the ring on k_R (one direction; the other
    is identical). Empty: omega_bar^2 = k_D / m_D in Table 1's groups. The matrices are the
    rotor's structure's (:func:`~liquidrotor.model.paper_structure.structure_of` in Table 1's
    units) without the journal's dofs.

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor (converted to Table 1's groups).

    Returns
    -------
    numpy.ndarray
        Ascending omega_bar, one value (empty) or two (filled).

    Examples
    --------
    >>> from liquidrotor import Dimensionless
    >>> p = Dimensionless(m_B=0.1, m_D=0.9, k_D=0.9 * 4.52**2, d_a=0.0, rho=0.0, sigma=1.0)
    >>> fixed_bearing_frequencies(p).round(2)
    array([4.52])
    """
    s = structure_of(as_dimensionless(p))
    M, _, _, K = s.matrices(0.0)
    idx = [s.dof_index(d) for d in s.dofs if d.endswith(".x") and not d.startswith("journal.")]
    w2 = scipy.linalg.eigh(K[np.ix_(idx, idx)], M[np.ix_(idx, idx)], eigvals_only=True)
    return np.sqrt(np.sort(w2))


@dataclass(frozen=True)
class Equilibrium:
    """Static equilibrium of the balanced rotor at constant speed.

    Attributes
    ----------
    omega_bar : float
        Speed omega sqrt(C/g).
    x : numpy.ndarray
        Positions [x_B, y_B, x_D, y_D, (x_R, y_R)] in clearance units.
    eps, gamma : float
        Journal eccentricity and attitude (angle of the offset from the downward x axis, rad).
    S_m : float
        Modified Sommerfeld number sigma * omega_bar.
    """

    omega_bar: float
    x: np.ndarray
    eps: float
    gamma: float
    S_m: float

    @property
    def state(self) -> np.ndarray:
        """First-order state [x, 0] of :class:`~liquidrotor.system.ConstantSpeedSystem`."""
        return np.concatenate([self.x, np.zeros_like(self.x)])


def equilibrium(p: Dimensional | Dimensionless | Structure, omega_bar: float,
                **options) -> Equilibrium | StaticEquilibrium:  # fmt: skip
    """Static equilibrium of the balanced rotor (rho = 0) at omega_bar.

    The bearing carries the whole weight, S_m f(x_B, y_B, 0, 0) = (-1, 0): the journal
    position is the bearing model's ``static_journal`` (for the short bearing Ocvirk's closed
    form, the attitude from atan2(f_t, f_r)); the shaft and ring deflections follow from the
    linear rows of eq. (15a) (the ring lags behind under the circulatory terms).

    A general rotor (:class:`~liquidrotor.structure.Structure`) is solved by
    :func:`liquidrotor.structure.equilibrium` (one Newton problem with every film station).

    Parameters
    ----------
    p : Dimensional, Dimensionless or Structure
        The rotor; its imbalance is ignored.
    omega_bar : float or pint.Quantity
        Speed omega sqrt(C/g) (> 0), or a speed in Hz, rpm, rad/s for a Dimensional rotor;
        for a Structure the speed in rad/s (plain number) or a quantity.
    **options
        For a Structure only: ``gravity``, ``g``, ``start``, ``tol`` of
        :func:`liquidrotor.structure.equilibrium`.

    Returns
    -------
    Equilibrium or StaticEquilibrium
        The latter (per station position, eps, attitude, load, coefficients) for a Structure.

    Raises
    ------
    ParameterError
        For a speed that is not finite and > 0, or outside the valid range
        (:data:`liquidrotor.units.OMEGA_BAR_RANGE`).
    ParameterError
        If the bearing cannot carry the weight inside its domain, or the equilibrium is not
        finite.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> eq = equilibrium(presets.paper(), 3.0)
    >>> round(eq.eps, 4), round(eq.S_m, 3), eq.x.shape  # eccentricity, sigma omega_bar
    (0.0617, 10.225, (6,))
    >>> from liquidrotor.model import structure_of  # the same rotor as a structure
    >>> r = presets.paper()
    >>> round(float(equilibrium(structure_of(r), r.rad_s(3.0), g=r.g).eps[0]), 4)
    0.0617
    """
    if isinstance(p, Structure):
        return structure_equilibrium(p, omega_bar, **options)
    paper_only("equilibrium", options)
    q = as_dimensionless(p)
    w = _check_speed("omega_bar", omega_bar, p)
    S_m = q.S_m(w)
    xb, yb = q.bearing.static_journal(S_m)
    eps, gamma = math.hypot(xb, yb), math.atan2(yb, xb)
    mats = matrices(q)
    n = mats.M.shape[0]
    x = np.zeros(n)
    x[0], x[1] = xb, yb
    K = mats.K0 + w * mats.K1 + w * w * mats.K2
    rhs = mats.gravity[2:] - K[2:, :2] @ x[:2]
    try:
        x[2:] = np.linalg.solve(K[2:, 2:], rhs)
    except np.linalg.LinAlgError:
        x[2:] = math.nan
    if not np.all(np.isfinite(x)):
        raise ParameterError(
            f"omega_bar = {w!r}: the static equilibrium is not a finite state (the shaft and "
            "ring equations are singular or overflow at this speed)"
        )
    return Equilibrium(w, x, eps, gamma, S_m)


def linear_eigenvalues(p: Dimensional | Dimensionless, omega_bar: float) -> np.ndarray:
    """Eigenvalues of the balanced rotor linearised at its equilibrium, in units of sqrt(g/C).

    The Jacobian of eq. (15a) with rho = 0 at :func:`equilibrium`, times omega_bar (from
    d/dtau to d/dt sqrt(C/g)): a whirl at frequency Omega has Im(lambda) = Omega sqrt(C/g)
    and the whirl ratio is Im(lambda) / omega_bar.

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor.
    omega_bar : float or pint.Quantity
        Speed omega sqrt(C/g) (> 0), or a speed in Hz, rpm, rad/s for a Dimensional rotor.

    Returns
    -------
    numpy.ndarray
        Complex eigenvalues (2 n_dof), sorted by descending real part.

    Raises
    ------
    ParameterError
        For a speed that is not finite and > 0.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> lam = linear_eigenvalues(presets.paper().variant("empty"), 3.0)
    >>> bool(lam[0].real > 0), round(float(abs(lam[0].imag)) / 3.0, 3)  # oil whirl, 0.5x
    (True, 0.498)
    """
    q = as_dimensionless(p)
    eq = equilibrium(p, omega_bar)
    sys = ConstantSpeedSystem(q, eq.omega_bar)
    A = sys._eval(0.0, eq.state, True, rho=0.0)[1]
    lam = np.linalg.eigvals(A) * eq.omega_bar
    return lam[np.argsort(-lam.real, kind="stable")]


@dataclass(frozen=True)
class BalancedStability:
    """Stability of the balanced rotor's equilibrium over a speed range.

    Attributes
    ----------
    omega : float or None
        Onset speed omega_bar: the first loss of stability with a stable range below it; None
        when there is none in the range (stable throughout, or unstable from ``omega_min`` on
        without regaining stability - ``status`` says which).
    whirl_ratio : float or None
        Frequency of the critical mode over the rotor speed at the onset.
    crossings : list of (float, str)
        Every located change of stability, ("loss" or "gain").
    unstable_at_start : bool
        The equilibrium is already unstable at ``omega_min``.
    omega_grid, eigenvalues, eps : numpy.ndarray
        The scan: speeds, eigenvalues (units sqrt(g/C)) and static eccentricities.
    hopf : HopfPoint or None
        The critical mode at the onset and its first Lyapunov coefficient
        (:mod:`liquidrotor.analyses.hopf`); None without an onset inside the range.
    status : str
        "onset" (found), "stable" (stable throughout), "unstable_at_start" (unstable at
        omega_min; ``omega`` is a later onset after a regain of stability, if any).
    message : str
        What the scan found, in words.
    attrs : dict
        The rotor's parameters (``rotor_C`` and ``rotor_g`` convert speeds to Hz).

    Examples
    --------
    >>> from liquidrotor import balanced_stability, presets
    >>> st = balanced_stability(presets.paper().variant("empty"), 0.5, 10.0, n=40)
    >>> st.status, round(st.omega, 4), round(float(st.whirl_ratio), 3)
    ('onset', 2.6525, 0.5)
    """

    omega: float | None
    whirl_ratio: float | None
    crossings: list
    unstable_at_start: bool
    omega_grid: np.ndarray
    eigenvalues: np.ndarray
    eps: np.ndarray
    hopf: object = None
    status: str = "onset"
    message: str = ""
    attrs: dict = field(default_factory=dict)

    @property
    def criticality(self) -> str | None:
        """ "supercritical" (a small stable whirl grows from the onset), "subcritical" (the rotor
        jumps to a large whirl: hysteresis) or "degenerate"; None without a Hopf onset."""
        return None if self.hopf is None else self.hopf.criticality

    @property
    def lyapunov_coefficient(self) -> float | None:
        """First Lyapunov coefficient l1 at the onset (definition: :attr:`definition`)."""
        return None if self.hopf is None else self.hopf.lyapunov

    @property
    def definition(self) -> str:
        """The normal form l1 belongs to and its normalisation ("" without a Hopf onset)."""
        return "" if self.hopf is None else self.hopf.normal_form.definition

    def to_dataset(self):
        """The scan as an xarray Dataset with units.

        Returns
        -------
        xarray.Dataset
            ``eigenvalue_real``, ``eigenvalue_imag`` (sqrt(g/C)) on (omega_bar, mode),
            ``eps_B`` on omega_bar, ``f_D`` in Hz for a Dimensional rotor; onset, whirl ratio,
            status, message and the criticality in the attributes.

        Examples
        --------
        >>> from liquidrotor import balanced_stability, presets
        >>> ds = balanced_stability(presets.paper().variant("empty"), 2.0, 3.0, n=5).to_dataset()
        >>> ds["eigenvalue_real"].dims, ds.attrs["status"], "f_D" in ds.coords
        (('omega_bar', 'mode'), 'onset', True)
        """
        import xarray as xr

        ds = xr.Dataset(
            {
                "eigenvalue_real": (("omega_bar", "mode"), self.eigenvalues.real),
                "eigenvalue_imag": (("omega_bar", "mode"), self.eigenvalues.imag),
                "eps_B": ("omega_bar", self.eps),
            },
            coords={"omega_bar": self.omega_grid},
        )
        ds["eigenvalue_real"].attrs["units"] = "sqrt(g/C)"
        ds["eigenvalue_imag"].attrs["units"] = "sqrt(g/C)"
        ds["eps_B"].attrs["units"] = "1"
        ds["omega_bar"].attrs["units"] = "1"
        ds.attrs.update(self.attrs)
        ds.attrs["onset_omega_bar"] = np.nan if self.omega is None else self.omega
        ds.attrs["whirl_ratio"] = np.nan if self.whirl_ratio is None else self.whirl_ratio
        ds.attrs["status"] = self.status
        ds.attrs["message"] = self.message
        ds.attrs["unstable_at_start"] = int(self.unstable_at_start)
        if self.hopf is not None:
            nf = self.hopf.normal_form
            ds.attrs.update(
                onset_criticality=nf.criticality, first_lyapunov_coefficient=nf.coefficient,
                first_lyapunov_coefficient_error=nf.error, first_lyapunov_definition=nf.definition,
            )  # fmt: skip
        return with_si_speeds(ds)

    def plot(self, ax=None, units="dimensionless", **kw):
        """Growth rate and whirl ratio of the least stable mode against speed.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Draw the growth rate into it.
        units : {"dimensionless", "SI"} or Scales, optional
            Speeds in omega_bar or Hz (SI needs a Dimensional rotor).
        **kw
            Passed to :func:`liquidrotor.plots.plot_balanced_stability`.

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> from liquidrotor import balanced_stability, presets
        >>> fig = balanced_stability(presets.paper(), 2.0, 3.0, n=5).plot(units="SI")
        >>> len(fig.axes) >= 1
        True
        """
        from ..plots import plot_balanced_stability

        return plot_balanced_stability(self, ax=ax, units=units, **kw)


def _growth(q: Dimensionless, w: float) -> float:
    return float(linear_eigenvalues(q, w)[0].real)


def balanced_stability(
    p: Dimensional | Dimensionless,
    omega_min: float = 0.5,
    omega_max: float = 10.0,
    n: int = 200,
) -> BalancedStability:
    """Scan the balanced rotor's linear stability and locate the onset speed.

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor (its imbalance is ignored).
    omega_min, omega_max : float or pint.Quantity
        Speed range omega_bar (0 < omega_min < omega_max), or speeds in Hz, rpm, rad/s for a
        Dimensional rotor.
    n : int
        Number of scan points (>= 2); crossings are refined with Brent's method
        to about 1e-10 in omega_bar.

    Returns
    -------
    BalancedStability

    Raises
    ------
    ParameterError
        For speeds that are not finite and > 0, omega_max <= omega_min or n < 2.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> st = balanced_stability(presets.paper(), 1.0, 8.0, n=40)
    >>> st.omega is not None
    True
    """
    from ..structure import Structure

    if isinstance(p, Structure):  # a general rotor: its Hopf onset (speeds rad/s or quantities)
        from .structure_stability import structure_balanced_stability

        return structure_balanced_stability(p, omega_min, omega_max, n)
    q = as_dimensionless(p)
    lo = _check_speed("omega_min", omega_min, p)
    hi = _check_speed("omega_max", omega_max, p)
    if not hi > lo:
        raise ParameterError(f"omega_max = {hi!r} must be > omega_min = {lo!r}")
    n = check_scan("n", n)
    grid = np.linspace(lo, hi, n)
    lams = np.array([linear_eigenvalues(q, w) for w in grid])
    eps = np.array([equilibrium(q, w).eps for w in grid])
    growth = lams[:, 0].real
    crossings = []
    for i in range(len(grid) - 1):
        g0, g1 = growth[i], growth[i + 1]
        if (g0 < 0.0) != (g1 < 0.0):
            w = brentq(lambda s: _growth(q, s), grid[i], grid[i + 1], xtol=1e-12, rtol=1e-14)
            crossings.append((w, "loss" if g0 < 0.0 else "gain"))
    unstable_start = bool(growth[0] >= 0.0)
    onset = next((w for w, k in crossings if k == "loss"), None)
    ratio = hopf = None
    if onset is not None:
        lam = linear_eigenvalues(q, onset)[0]
        ratio = abs(lam.imag) / onset
        if abs(lam.imag) > 0:
            from .hopf import hopf_point

            try:
                hopf = hopf_point(q, onset)
            except (ValueError, np.linalg.LinAlgError) as exc:
                log.warning("no Lyapunov coefficient at omega_bar = %.8g: %s", onset, exc)
    status, message = _describe_scan(lo, hi, onset, ratio, unstable_start, crossings)
    return BalancedStability(onset, ratio, crossings, unstable_start, grid, lams, eps, hopf,
                             status=status, message=message, attrs=rotor_attrs(p))  # fmt: skip


def _describe_scan(lo, hi, onset, ratio, unstable_start, crossings) -> tuple[str, str]:
    span = f"omega_bar {lo:g}..{hi:g}"
    if unstable_start:
        gain = next((w for w, k in crossings if k == "gain"), None)
        msg = f"unstable already at omega_min = {lo:g}: no onset speed in {span}"
        if gain is not None:
            msg += f"; stable again from omega_bar {gain:.6g}"
            if onset is not None:
                msg += f", unstable again from {onset:.6g} (whirl ratio {ratio:.4f})"
        return "unstable_at_start", msg + " - lower omega_min to find where stability is lost"
    if onset is None:
        return "stable", f"stable throughout {span}"
    return "onset", f"onset of instability at omega_bar {onset:.6g}, whirl ratio {ratio:.4f}"


@dataclass(frozen=True)
class BearingCoefficients:
    """Linearised bearing coefficients at the static equilibrium.

    ``K`` (N/m) and ``D`` (N s/m) for a dimensional rotor, with F = -K dx - D dx'
    (rows/columns x, y); ``K_bar = K C / W`` and ``D_bar = D C omega / W`` with
    W = m g the bearing load, as design tables give them.

    Attributes
    ----------
    omega_bar : float
        Speed omega sqrt(C/g).
    eps : float
        Static journal eccentricity.
    K_bar, D_bar : numpy.ndarray
        2 x 2 dimensionless stiffness K C / W and damping D C omega / W.
    K, D : numpy.ndarray or None
        2 x 2 in N/m and N s/m; None for a Dimensionless rotor.
    """

    omega_bar: float
    eps: float
    K_bar: np.ndarray
    D_bar: np.ndarray
    K: np.ndarray | None
    D: np.ndarray | None


def bearing_coefficients(p: Dimensional | Dimensionless | Structure, omega_bar: float,
                         **options) -> BearingCoefficients | StationCoefficients:  # fmt: skip
    """Linearised stiffness and damping of one bearing at the balanced rotor's equilibrium.

    The Jacobian of the bearing force (eq. 8, or the rotor's bearing model) at the static
    journal position of :func:`equilibrium`, with zero journal velocity. A general rotor
    (:class:`~liquidrotor.structure.Structure`) gives the eight coefficients of every film
    station at its equilibrium (:func:`liquidrotor.structure.station_coefficients`).

    Parameters
    ----------
    p : Dimensional, Dimensionless or Structure
        The rotor.
    omega_bar : float or pint.Quantity
        Speed omega sqrt(C/g), or a speed in Hz, rpm, rad/s for a Dimensional rotor; for a
        Structure one or more speeds in rad/s (plain numbers) or a quantity.
    **options
        For a Structure only: ``gravity`` and ``g`` of the equilibrium.

    Returns
    -------
    BearingCoefficients or StationCoefficients
        The latter (per speed and station K and C, ``to_dataset``, ``plot``, ``table``) for a
        Structure.

    Raises
    ------
    ParameterError
        For a bearing without a film (RigidBearing).

    Examples
    --------
    >>> from liquidrotor import presets
    >>> bc = bearing_coefficients(presets.paper(), 3.0)
    >>> (bc.K / 1e6).round(2)  # MN/m: strong cross-coupling K_xy = -K_yx (oil whirl)
    array([[  2.35,  29.86],
           [-29.16,   4.61]])
    """
    if isinstance(p, Structure):
        return station_coefficients(p, omega_bar, **options)
    paper_only("bearing_coefficients", options)
    q = as_dimensionless(p)
    if not q.bearing.has_film:
        raise ParameterError(
            f"a {q.bearing.model} bearing has no film: no finite stiffness and damping coefficients"
        )
    eq = equilibrium(p, omega_bar)
    # in the units of ConstantSpeedSystem: F/(m g) = S_m f, velocities d/dtau
    r = bearing_force(
        q.bearing, eq.x[0], eq.x[1], with_jacobian=True, force_scale=eq.S_m,
        velocity_scale=eq.omega_bar,
    )  # fmt: skip
    jac = np.array(r[2:10]).reshape(2, 4)
    K_bar = -eq.S_m * jac[:, :2]
    D_bar = -eq.S_m * jac[:, 2:]
    K = D = None
    if isinstance(p, Dimensional):
        W = p.m * p.g
        omega = p.rad_s(eq.omega_bar)
        K = K_bar * W / p.C
        D = D_bar * W / (p.C * omega)
    return BearingCoefficients(eq.omega_bar, eq.eps, K_bar, D_bar, K, D)
