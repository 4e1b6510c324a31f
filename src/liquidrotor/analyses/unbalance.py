"""Unbalance response: amplitude and phase of the synchronous (1x) motion against speed.

Three routes to the same quantity, the complex 1x amplitude X_k of every coordinate k with
x_k(tau) ~ Re(X_k e^{i tau}) (clearances C; tau = omega t, so tau is the rotor angle and the
imbalance force m_e rho omega_bar^2 (cos tau, sin tau) points along tau = 0 at t = 0):

* ``"linear"`` - the rotor linearised about its static equilibrium (:mod:`.modal`),
  X = (i I - A)^{-1} b: the classic unbalance response of a linear rotordynamics code.
* ``"nonlinear"`` - the stationary periodic solution of the full equations (15a) along the
  branch of :func:`~liquidrotor.continue_periodic`: each point's orbit is integrated over one
  period from its shooting state (scipy's Radau on the equations of the rotor's structure,
  :class:`~liquidrotor.model.ConstantSpeedSystem`, those the branch solved) and
  X_k = (1/pi) int_0^{2 pi} x_k e^{-i tau} d tau (the trapezoidal rule on equally spaced
  samples, spectrally accurate for a periodic orbit). The static offset and the harmonics are
  left out, so it tends to the linear X as rho -> 0 (the film's quadratic terms feed the offset
  and 2x; the relative difference falls like rho^2).
* ``"runup"`` - order tracking of a run-up: on windows of a few revolutions the decimated
  series is fitted by least squares with c0 + Re(X e^{i phi_D(t)}) (phi_D the rotor angle),
  weighted by a Hann window against the leakage of sub-synchronous whirl; it needs no
  resampling and tolerates few samples per revolution.

Phase: the lag of the response behind the imbalance, as a probe sees it: a probe along x
(angle 0) or y (angle pi/2 in the direction of rotation) reads lag = -(arg X_k) - angle_k,
in [0, 360) degrees; a forward circular orbit gives the same lag on both probes. The Laval
rotor on rigid supports has the closed form |X| = (m_e/m_D) rho r^2 / sqrt((1 - r^2)^2 +
(2 zeta r)^2), lag = atan2(2 zeta r, 1 - r^2) with r = omega/omega_n.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError
from ..io import rotor_attrs
from ..limits import check_scan
from ..model.matrices import DOFS
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless
from ..model.systems import ConstantSpeedSystem
from ..structure import Structure
from ..structure import UnbalanceResponse as StructureResponse
from ..structure import unbalance_response as structure_response
from ..units import length_to_m, rotor_scales, speed_to_omega_bar, with_si_speeds
from . import postprocess
from .linear import paper_only
from .modal import linearise, modes_of

__all__ = ["UnbalanceResponse", "order_tracking", "unbalance_response"]

METHODS = ("linear", "nonlinear")


@dataclass(frozen=True)
class UnbalanceResponse:
    """Complex 1x amplitudes of the coordinates against speed.

    Attributes
    ----------
    omega_bar : numpy.ndarray
        Speeds (n,).
    X : numpy.ndarray
        Complex amplitudes (n, n_dof) in clearances, x_k ~ Re(X_k e^{i phi_D}).
    dofs : tuple of str
        Names of the coordinates (columns of ``X``).
    method : str
        "linear", "nonlinear" or "runup".
    stable : numpy.ndarray
        Stability of the underlying solution at each speed (equilibrium eigenvalues, Floquet
        multipliers of the orbit; all True for a run-up, which has no such notion).
    attrs : dict
        Rotor, status and message.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> r = lr.unbalance_response(lr.presets.paper().variant("empty"), lr.Q_([300.0, 400.0], "Hz"))
    >>> r.dofs, r.amplitude("x_D").round(4), r.phase_lag("x_D").round(1)
    (('x_B', 'y_B', 'x_D', 'y_D'), array([0.0585, 0.1033]), array([56.4, 57.8]))
    """

    omega_bar: np.ndarray
    X: np.ndarray
    dofs: tuple[str, ...]
    method: str
    stable: np.ndarray
    attrs: dict = field(default_factory=dict)

    status = property(
        lambda self: self.attrs["status"],
        doc='"completed", or "truncated" when the nonlinear branch ended early.',
    )
    message = property(
        lambda self: self.attrs["message"],
        doc="How the response was computed and where it is not valid, in words.",
    )

    def _col(self, dof: str) -> int:
        if dof not in self.dofs:
            raise ParameterError(f"coordinate must be one of {self.dofs}, got {dof!r}")
        return self.dofs.index(dof)

    def amplitude(self, dof: str = "x_D") -> np.ndarray:
        """|X| of a coordinate, clearances C.

        Parameters
        ----------
        dof : str, optional
            A coordinate of :attr:`dofs` (default the disk's x).

        Returns
        -------
        numpy.ndarray
            One amplitude per speed.

        Raises
        ------
        ParameterError
            For a coordinate the response does not have.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> r = lr.unbalance_response(lr.presets.paper().variant("empty"), [2.0, 2.5])
        >>> r.amplitude("y_D").shape
        (2,)
        """
        return np.abs(self.X[:, self._col(dof)])

    def phase_lag(self, dof: str = "x_D") -> np.ndarray:
        """Lag behind the imbalance seen by a probe along the coordinate, degrees in [0, 360).

        Parameters
        ----------
        dof : str, optional
            A coordinate of :attr:`dofs` (a y probe sits 90 degrees after the x probe).

        Returns
        -------
        numpy.ndarray
            Degrees, one per speed.

        Raises
        ------
        ParameterError
            For a coordinate the response does not have.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> r = lr.unbalance_response(lr.presets.paper().variant("empty"), [2.0])
        >>> bool(0.0 <= r.phase_lag("x_D")[0] < 360.0)
        True
        """
        angle = 0.0 if dof.startswith("x") else math.pi / 2
        return np.degrees(np.mod(-np.angle(self.X[:, self._col(dof)]) - angle, 2 * math.pi))

    def major_axis(self, station: str = "D") -> np.ndarray:
        """Semi-major axis of the 1x orbit ellipse of a station ("B", "D", "R"), clearances.

        The sum of the forward and backward circle radii |x + i y| / 2 + |x - i y| / 2.

        Parameters
        ----------
        station : {"D", "B", "R"}, optional
            Disk (default), journal or ring.

        Returns
        -------
        numpy.ndarray
            One value per speed.

        Raises
        ------
        ParameterError
            For a station the response does not have.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> r = lr.unbalance_response(lr.presets.paper().variant("empty"), lr.Q_([300.0], "Hz"))
        >>> bool(r.major_axis("D")[0] >= r.amplitude("x_D")[0])
        True
        """
        x, y = self.X[:, self._col(f"x_{station}")], self.X[:, self._col(f"y_{station}")]
        fwd, bwd = np.abs(x + 1j * y) / 2, np.abs(x - 1j * y) / 2
        return fwd + bwd

    def to_dataset(self):
        """Amplitudes (C) and phase lags (degrees) per coordinate against speed.

        Returns
        -------
        xarray.Dataset
            ``amplitude`` and ``phase_lag`` on (omega_bar, dof), ``stable`` on omega_bar;
            ``f_D`` (Hz) for a Dimensional rotor; method, status, message in the attributes.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> ds = lr.unbalance_response(lr.presets.paper().variant("empty"), [2.0, 2.5]).to_dataset()
        >>> ds["phase_lag"].attrs["units"], ds.attrs["method"]
        ('degree', 'linear')
        """
        import xarray as xr

        ds = xr.Dataset(
            {
                "amplitude": (("omega_bar", "dof"), np.abs(self.X),
                              {"units": "1", "long_name": "1x amplitude / C"}),
                "phase_lag": (("omega_bar", "dof"),
                              np.stack([self.phase_lag(d) for d in self.dofs], axis=1),
                              {"units": "degree", "long_name": "phase lag behind the imbalance"}),
                "stable": ("omega_bar", self.stable.astype(np.int8)),
            },
            coords={"omega_bar": ("omega_bar", self.omega_bar, {"units": "1"}),
                    "dof": list(self.dofs)},
        )  # fmt: skip
        ds.attrs.update(self.attrs, method=self.method)
        return with_si_speeds(ds)

    def plot(self, kind: str = "bode", dof: str = "x_D", units: str = "dimensionless", **kw):
        """Bode (amplitude and phase against speed) or polar plot of one coordinate.

        Parameters
        ----------
        kind : {"bode", "polar"}, optional
            The figure.
        dof : str, optional
            The coordinate (default the disk's x).
        units : {"dimensionless", "SI"} or Scales, optional
            omega_bar and clearances, or Hz and um.
        **kw
            Passed to :func:`liquidrotor.plots.plot_bode` or
            :func:`~liquidrotor.plots.plot_polar`.

        Returns
        -------
        matplotlib.figure.Figure

        Raises
        ------
        ParameterError
            For another kind.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> r = lr.unbalance_response(lr.presets.paper().variant("empty"), [2.0, 2.5])
        >>> len(r.plot("bode", units="SI").axes)
        2
        """
        from ..plots import plot_bode, plot_polar

        if kind not in ("bode", "polar"):
            raise ParameterError(f"kind must be 'bode' or 'polar', got {kind!r}")
        f = plot_bode if kind == "bode" else plot_polar
        return f({self.method: self}, dof=dof, units=units, **kw)


def _with_imbalance(p, e_D):
    """The rotor with another imbalance offset (a length, or rho for a dimensionless rotor)."""
    if e_D is None:
        return p
    if isinstance(p, Dimensional):
        return p.replace(e_D=float(length_to_m(e_D, "e_D")))
    if not isinstance(e_D, int | float):
        raise ParameterError("e_D of a Dimensionless rotor is rho = e_D / C, a plain number")
    return p.replace(rho=float(e_D))


def _speed_grid(p, speeds) -> np.ndarray:
    C, g = rotor_scales(p)
    w = np.atleast_1d(speed_to_omega_bar(speeds, C, g, "speeds")).astype(float)
    if w.ndim != 1 or w.size == 0 or np.any(w <= 0):
        raise ParameterError("speeds must be a non-empty 1-d sequence of speeds > 0")
    check_scan("the number of speeds", w.size, minimum=1)
    return w


def _attrs(p, method, status, message) -> dict:
    return {"title": f"liquidrotor unbalance response ({method})", "status": status,
            "message": message, **rotor_attrs(p)}  # fmt: skip


def _linear(p, w) -> UnbalanceResponse:
    lins = [linearise(p, wk) for wk in w]
    X = np.array([lin.unbalance() for lin in lins])
    stable = np.array([modes_of(lin).max_growth < 0 for lin in lins])
    msg = f"linearised about the static equilibrium at {w.size} speeds"
    if not stable.all():
        msg += (f"; the equilibrium is unstable at {int((~stable).sum())} of them (the linear "
                "response is not what the rotor does there)")  # fmt: skip
    return UnbalanceResponse(w, X, lins[0].dofs, "linear", stable,
                             _attrs(p, "linear", "completed", msg))  # fmt: skip


def orbit_first_harmonic(q: Dimensionless, omega_bar: float, z0, samples: int = 128):
    """Complex 1x amplitudes of the positions on the periodic orbit through z0 at tau = 0."""
    from scipy.integrate import solve_ivp

    sys = ConstantSpeedSystem(q, omega_bar)
    tau = np.linspace(0.0, 2 * math.pi, samples + 1)
    sol = solve_ivp(sys.rhs, (0.0, 2 * math.pi), np.asarray(z0, dtype=float), method="Radau",
                    jac=sys.jac, t_eval=tau, rtol=1e-10, atol=1e-12)  # fmt: skip
    if not sol.success:
        raise RuntimeError(f"orbit integration failed at omega_bar {omega_bar:.6g}: {sol.message}")
    x = sol.y[: sys.n_dof, :-1]
    return 2.0 / samples * (x @ np.exp(-1j * tau[:-1]))


def _nonlinear(p, w, branch, samples) -> UnbalanceResponse:
    from .branches import continue_periodic

    q = as_dimensionless(p)
    if branch is None:
        branch = continue_periodic(p, float(w.min()), float(w.max()))
    pts = list(branch.points)
    if not pts:
        raise RuntimeError(f"the periodic branch has no points: {branch.message}")
    X = np.array([orbit_first_harmonic(q, pt.omega_bar, pt.zs[0], samples) for pt in pts])
    keep = list(range(X.shape[1]))
    dofs = DOFS[: X.shape[1]]
    if not q.bearing.has_film:
        keep, dofs = keep[2:], dofs[2:]
    ws = np.array([pt.omega_bar for pt in pts])
    stable = np.array([pt.stable for pt in pts])
    status = "completed" if branch.status == "completed" else "truncated"
    msg = f"{len(pts)} points of the periodic branch; branch {branch.status}: {branch.message}"
    return UnbalanceResponse(ws, X[:, keep], dofs, "nonlinear", stable,
                             _attrs(p, "nonlinear", status, msg))  # fmt: skip


def unbalance_response(
    p: Dimensional | Dimensionless,
    speeds,
    *,
    method: str = "linear",
    e_D=None,
    branch=None,
    samples: int = 128,
    **options,
) -> UnbalanceResponse | StructureResponse:
    """Amplitude and phase of the 1x response to the rotor's imbalance against speed.

    Linear: the response of the rotor linearised at its static equilibrium (eqs. 15a-18 with
    the film's coefficients); nonlinear: the first harmonic of each orbit of the periodic
    branch (exact). A general rotor (:class:`~liquidrotor.structure.Structure`) gets the
    linear response to its disks' imbalances, or to the ``imbalances`` given
    (:func:`liquidrotor.structure.unbalance_response`).

    Parameters
    ----------
    p : Dimensional, Dimensionless or Structure
        The rotor (it must have an imbalance, or ``e_D`` gives one).
    speeds : array_like or pint.Quantity
        Speeds (> 0) as omega_bar or a quantity array (Hz, rpm, rad/s). ``"nonlinear"`` uses
        their range and returns the branch's own points. For a Structure plain numbers are
        rad/s.
    method : {"linear", "nonlinear"}
        Linearised (default) or from the periodic branch.
    e_D : float or pint.Quantity, optional
        Another imbalance offset: a length (m, or a pint length) for a Dimensional rotor,
        rho = e_D / C for a Dimensionless one.
    branch : Branch, optional
        A branch of :func:`~liquidrotor.continue_periodic` of this rotor (``"nonlinear"``),
        when computed already.
    samples : int
        Samples per period of the orbit integral (``"nonlinear"``).
    **options
        For a Structure only: ``imbalances``, ``gravity``, ``g`` of
        :func:`liquidrotor.structure.unbalance_response`.

    Returns
    -------
    UnbalanceResponse
        The structure's :class:`liquidrotor.structure.UnbalanceResponse` (complex amplitudes
        of every dof, m) for a Structure.

    Raises
    ------
    ParameterError
        For an unknown method, samples < 16, a rotor without imbalance or bad speeds; for a
        Structure, a method other than "linear" or ``e_D`` / ``branch`` (give
        ``imbalances``).

    Examples
    --------
    >>> import numpy as np
    >>> from liquidrotor import presets, RigidBearing
    >>> p = presets.paper().variant("empty").replace(bearing=RigidBearing())
    >>> r = unbalance_response(p, [4.52])
    >>> round(float(r.phase_lag("x_D")[0]), 1)
    90.0
    """
    if isinstance(p, Structure):
        if method != "linear" or e_D is not None or branch is not None:
            raise ParameterError("unbalance_response: a general rotor has the linear response "
                                 "only (method='linear'); give its imbalances with "
                                 "imbalances=[Imbalance(node, m e, phase)]")  # fmt: skip
        return structure_response(p, speeds, **options)
    paper_only("unbalance_response", options)
    if method not in METHODS:
        raise ParameterError(f"method must be one of {METHODS}, got {method!r}")
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 16:
        raise ParameterError(f"samples must be an integer >= 16, got {samples!r}")
    p = _with_imbalance(p, e_D)
    if as_dimensionless(p).rho == 0.0:
        raise ParameterError(
            "the rotor has no imbalance (e_D = 0): give e_D=... (a length) for the response"
        )
    w = _speed_grid(p, speeds)
    return _linear(p, w) if method == "linear" else _nonlinear(p, w, branch, samples)


def order_tracking(ds, revs: float = 8.0, station: str = "D") -> UnbalanceResponse:
    """1x amplitude and phase of a run-up: least squares c0 + Re(X e^{i phi_D}) per window.

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up of :func:`liquidrotor.runup` (decimated series ``x_<station>``,
        ``y_<station>``, the rotor angle ``phi_D``).
    revs : float
        Revolutions per window (windows do not overlap).
    station : str
        "B" (journal), "D" (disk) or "R" (ring).

    Returns
    -------
    UnbalanceResponse
        method "runup", speeds at the window centres.

    Raises
    ------
    ParameterError
        For revs < 1, an unknown station or a run-up shorter than one window.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> ds = lr.runup(lr.presets.paper().variant("empty"), t_end=0.05, f0=400.0, rate=0.0)
    >>> tr = lr.order_tracking(ds, revs=5)
    >>> tr.method, tr.omega_bar.size, tr.dofs
    ('runup', 3, ('x_D', 'y_D'))
    """
    if not revs >= 1:
        raise ParameterError(f"revs must be >= 1 revolution per window, got {revs!r}")
    names = [f"x_{station}", f"y_{station}"]
    if station not in ("B", "D", "R"):
        raise ParameterError(f"station must be 'B', 'D' or 'R', got {station!r}")
    phi = ds["phi_D"].values
    speed = postprocess.omega_bar_series(ds)
    xy = [postprocess.series(ds, n, "C") for n in names]
    edges = np.arange(phi[0], phi[-1], 2 * math.pi * revs)
    idx = np.searchsorted(phi, edges)
    rows, ws = [], []
    for a, b in itertools.pairwise(idx):
        if b - a < 6:
            continue
        ph = phi[a:b]
        wt = np.sqrt(np.hanning(b - a + 2)[1:-1])[:, None]  # Hann weights (no zero rows)
        basis = np.column_stack([np.ones_like(ph), np.cos(ph), np.sin(ph)]) * wt
        rhs = np.column_stack([v[a:b] for v in xy]) * wt
        coef = np.linalg.lstsq(basis, rhs, rcond=None)[0]
        rows.append(coef[1] - 1j * coef[2])  # c cos + s sin = Re((c - i s) e^{i phi})
        ws.append(float(np.mean(speed[a:b])))
    if not rows:
        raise ParameterError("the run-up is too short for one window of order tracking")
    X = np.array(rows)
    attrs = {k: v for k, v in ds.attrs.items() if str(k).startswith("rotor_")}
    msg = (f"order tracking of the run-up ({ds.attrs.get('variant', '')}, "
           f"{ds.attrs.get('status', '')}) in windows of {revs:g} revolutions")  # fmt: skip
    attrs.update(title="liquidrotor unbalance response (runup)", status="completed", message=msg,
                 variant=ds.attrs.get("variant", ""))  # fmt: skip
    return UnbalanceResponse(np.array(ws), X, tuple(names), "runup", np.ones(len(ws), bool),
                             attrs)  # fmt: skip
