"""Run-up and run-down through the oil-whirl onset: the hysteresis loop and its jump speeds.

:func:`hysteresis` runs one simulation (:func:`liquidrotor.runup`, the public API) with a speed
that rises from ``f_min`` to ``f_max`` at ``rate``, is held for ``hold`` seconds and falls back
at the same rate (:meth:`SpeedProfile.piecewise_linear`), so that the run-down starts from the
state the run-up reached. It continues, over the same speed range,

* the forced periodic orbit (imbalance response, :func:`~liquidrotor.continue_periodic`): its
  first loss of stability (NS, PD or LP point) is the predicted jump *up*;
* the whirl limit cycle of the balanced rotor (:func:`~liquidrotor.continue_whirl_cycle`): its
  fold is the predicted jump *down* - below it no whirl exists. For a subcritical onset the
  predicted loop is [fold, onset].

The simulated jump speeds are read from the per-revolution envelope of the disk: up, the first
revolution of the rising part whose envelope exceeds the threshold (half way between the
envelope at the start and the largest envelope); down, the last revolution of the falling part
above it. A finite rate delays both jumps (the slow passage through a bifurcation: the motion
needs some revolutions to grow or decay), so the simulated loop is wider than the predicted one
and narrows as the rate falls.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np

from ..continuation.results import Branch
from ..continuation.shooting import ShootingError
from ..errors import ParameterError
from ..model.parameters import Dimensional
from ..model.profiles import SpeedProfile
from ..units import check_scalar, is_quantity, rate_to_hz_s, speed_to_hz
from .branches import continue_periodic
from .linear import balanced_stability
from .runup import runup
from .whirl import continue_whirl_cycle

__all__ = ["Hysteresis", "default_range", "hysteresis"]

log = logging.getLogger(__name__)


@dataclass
class Hysteresis:
    """The run-up/run-down loop of a rotor with the continued branches (see the module).

    Attributes
    ----------
    rotor : Dimensional
        The rotor simulated.
    run : xarray.Dataset
        The whole simulation; ``up`` and ``down`` are its revolutions before and after ``turn``
        (s, the middle of the hold).
    turn : float
        Time at the middle of the hold, s.
    forced, whirl : Branch or None
        The continued forced orbit and balanced whirl cycle.
    predicted : (float or None, float or None)
        Predicted jump speeds up and down in Hz (first loss of stability of the forced orbit;
        fold of the whirl cycle, or the Hopf onset when the onset is supercritical).
    simulated : (float or None, float or None)
        Simulated jump speeds up and down in Hz.
    rate : float
        Hz/s.
    threshold : float
        The envelope level that counts as "jumped" (disk radius / C).
    status, message : str
        How the simulation ended (the run-up's status) and in words.
    notes : list of str
        Remarks on the comparison (e.g. no jump in the range).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> h = lr.hysteresis(lr.presets.paper().variant("empty"), 400.0, 405.0, rate=10.0,
    ...                   hold=0.1, branches=False)
    >>> h.rows()[0][:3]  # direction, predicted and simulated jump (Hz): none in 400-405 Hz
    ('up', '-', '-')
    >>> h.up.sizes["revolution"] > 0, h.down.sizes["revolution"] > 0
    (True, True)
    """

    rotor: Dimensional
    run: object
    turn: float
    forced: Branch | None
    whirl: Branch | None
    predicted: tuple
    simulated: tuple
    rate: float
    threshold: float
    status: str = "completed"
    message: str = ""
    notes: list = field(default_factory=list)

    @property
    def up(self):
        """The run's revolutions up to ``turn`` (the run-up half, xarray.Dataset)."""
        return self.run.isel(revolution=np.flatnonzero(self.run["rev_t"].values <= self.turn))

    @property
    def down(self):
        """The run's revolutions after ``turn`` (the run-down half, xarray.Dataset)."""
        return self.run.isel(revolution=np.flatnonzero(self.run["rev_t"].values > self.turn))

    predicted_up = property(lambda self: self.predicted[0], doc="Predicted jump up, Hz.")
    predicted_down = property(lambda self: self.predicted[1], doc="Predicted jump down, Hz.")
    jump_up = property(lambda self: self.simulated[0], doc="Simulated jump up, Hz.")
    jump_down = property(lambda self: self.simulated[1], doc="Simulated jump down, Hz.")

    def hz(self, omega_bar):
        """Speeds in Hz of dimensionless speeds (the rotor's C and g).

        Parameters
        ----------
        omega_bar : float or array_like
            omega sqrt(C/g).

        Returns
        -------
        numpy.ndarray
            Hz.
        """
        return self.rotor.hz(np.asarray(omega_bar, dtype=float))

    @property
    def title(self) -> str:
        """The figure's title: variant and rate."""
        return (f"hysteresis ({self.run.attrs.get('variant', '')}): run-up and run-down at "
                f"{self.rate:g} Hz/s")  # fmt: skip

    def rows(self) -> list[tuple[str, str, str, str]]:
        """(direction, predicted Hz, simulated Hz, what predicts it) for the CLI table.

        Returns
        -------
        list of tuple of str
            Rows "up" and "down"; "-" where there is no value.
        """

        def f(x):
            return "-" if x is None else f"{x:.2f}"

        return [
            ("up", f(self.predicted_up), f(self.jump_up), self._why_up),
            ("down", f(self.predicted_down), f(self.jump_down), self._why_down),
        ]

    _why_up = "first loss of stability of the forced orbit"
    _why_down = "fold of the whirl cycle of the balanced rotor"

    def to_dataset(self):
        """The run with the predicted and simulated jump speeds in its attributes.

        Returns
        -------
        xarray.Dataset
            The run-up Dataset; attributes ``predicted_up_hz``, ``predicted_down_hz``,
            ``jump_up_hz``, ``jump_down_hz`` (NaN where none), rate, threshold, status.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> h = lr.hysteresis(lr.presets.paper().variant("empty"), 400.0, 405.0, rate=10.0,
        ...                   hold=0.1, branches=False)
        >>> h.to_dataset().attrs["hysteresis_rate"]
        10.0
        """
        ds = self.run.copy()
        for name in ("predicted_up", "predicted_down", "jump_up", "jump_down"):
            v = getattr(self, name)
            ds.attrs[f"{name}_hz"] = np.nan if v is None else v
        ds.attrs.update(hysteresis_rate=self.rate, hysteresis_threshold=self.threshold,
                        hysteresis_status=self.status, hysteresis_message=self.message)  # fmt: skip
        return ds

    def plot(self, ax=None, measure: str = "disk"):
        """Both envelopes against speed, with the forced orbit and the whirl cycle.

        Solid stable, dashed unstable (:func:`liquidrotor.plots.plot_hysteresis`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Draw into it.
        measure : {"disk", "journal"}, optional
            Whose envelope is drawn.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_hysteresis

        return plot_hysteresis(self, ax=ax, measure=measure)


def _jumps(up, down, var: str = "disk_max"):
    """Simulated jump speeds (Hz) and the threshold from the envelopes."""
    if up.sizes.get("revolution", 0) < 4:
        return None, None, math.nan
    eu = up[var].values
    low = float(np.median(eu[: max(3, eu.size // 20)]))
    high = max(float(eu.max()), float(down[var].max()) if down.sizes.get("revolution") else 0.0)
    thr = 0.5 * (low + high)
    f_up = f_down = None
    above = np.flatnonzero(eu > thr)
    if above.size and high > 2.0 * low:
        f_up = float(up["rev_f_D"].values[above[0]])
    if down.sizes.get("revolution", 0):
        ed = down[var].values
        above = np.flatnonzero(ed > thr)
        if above.size and above[-1] < ed.size - 1:
            f_down = float(down["rev_f_D"].values[above[-1]])
    return f_up, f_down, thr


def _first_loss(branch: Branch | None):
    if branch is None:
        return None
    for b in branch.bifurcations:
        i = b.index
        if i + 1 < len(branch.points) and branch.points[i].stable != branch.points[i + 1].stable:
            return b
    return None


def default_range(rotor: Dimensional) -> tuple[float, float]:
    """(f_min, f_max) in Hz around the loop: from 0.85 x the balanced onset to 1.1 x the first
    loss of stability of the forced orbit (or of the onset, whichever is higher).

    Raises
    ------
    ValueError
        If the balanced rotor is stable over omega_bar 0.5..10.
    """
    st = balanced_stability(rotor, 0.5, 10.0, n=60)
    if st.omega is None:
        raise ValueError("the balanced rotor is stable over omega_bar 0.5..10: give f_min, f_max")
    top = st.omega
    forced = continue_periodic(rotor, 0.9 * st.omega, 3.0 * st.omega)
    first = _first_loss(forced)
    if first is not None:
        top = max(top, first.omega)
    return float(rotor.hz(0.85 * st.omega)), float(rotor.hz(1.1 * top))


def hysteresis(
    rotor: Dimensional,
    f_min: float,
    f_max: float,
    rate: float = 5.0,
    *,
    hold: float = 2.0,
    rtol: float = 1e-6,
    branches: bool = True,
    progress=None,
    label: str | None = None,
) -> Hysteresis:
    """Run up from f_min to f_max, hold, run down; predicted and simulated jump speeds.

    Parameters
    ----------
    rotor : Dimensional
        The rotor variant to simulate (SI units).
    f_min, f_max : float
        Speed range in Hz (0 < f_min < f_max).
    rate : float
        Ramp rate in Hz/s, up and down.
    hold : float
        Seconds at f_max between the ramps (lets the whirl settle).
    rtol : float
        Run-up tolerance.
    branches : bool
        Continue the forced orbit and the whirl cycle for the predictions and the figure.
    progress : callable, optional
        ``progress(t, f_hz)`` of :func:`liquidrotor.runup`.
    label : str, optional
        The run's variant label (default the rotor's).

    Returns
    -------
    Hysteresis

    Raises
    ------
    ParameterError
        For a speed range, rate, hold or tolerance that is not a finite number in range
        (quantities in Hz, rpm, Hz/s, s are converted).

    Examples
    --------
    >>> from liquidrotor import presets
    >>> rotor = presets.paper().variant("empty")
    >>> h = hysteresis(rotor, 400.0, 405.0, rate=10.0, hold=0.1, branches=False)
    >>> h.status, h.jump_up is None
    ('completed', True)
    """
    f_min, f_max = (check_scalar(speed_to_hz(f, n) if is_quantity(f) else f, n, lo=0.0,
                                 lo_open=True, unit="Hz")
                    for n, f in (("f_min", f_min), ("f_max", f_max)))  # fmt: skip
    if not f_min < f_max:
        raise ParameterError(f"need f_min < f_max, got f_min={f_min!r}, f_max={f_max!r}")
    rate = check_scalar(rate_to_hz_s(rate) if is_quantity(rate) else rate, "rate", lo=0.0,
                        lo_open=True, unit="Hz/s")  # fmt: skip
    hold = check_scalar(hold, "hold", lo=0.0, unit="s")
    rtol = check_scalar(rtol, "rtol", lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    if not isinstance(branches, bool):
        raise ParameterError(f"branches must be True or False, got {branches!r}")
    t1 = (f_max - f_min) / rate
    prof = SpeedProfile.piecewise_linear([0, t1, t1 + hold, 2 * t1 + hold],
                                         [f_min, f_max, f_max, f_min])  # fmt: skip
    ds = runup(rotor, t_end=2 * t1 + hold, profile=prof, rtol=rtol, snapshots=(), fs_out=64.0,
               progress=progress, label=label)  # fmt: skip
    out = Hysteresis(rotor, ds, t1 + 0.5 * hold, None, None, (None, None), (None, None),
                     float(rate), math.nan, ds.attrs["status"], ds.attrs["message"])  # fmt: skip
    f_up, f_down, out.threshold = _jumps(out.up, out.down)
    out.simulated = (f_up, f_down)
    if branches:
        _predict(out, rotor.omega_bar(f_min), rotor.omega_bar(f_max))
    pred_down = out.predicted[1]
    if pred_down is not None and f_down is not None and abs(f_down - pred_down) > 0.05 * pred_down:
        out.notes.append(
            f"the run-down left the whirl at {f_down:.1f} Hz, not near the balanced whirl's fold "
            f"({pred_down:.1f} Hz): the imbalance changes the loop (the forced orbit captures "
            "or quenches the whirl); the fold prediction holds for a light imbalance"
        )
    if f_up is None:
        out.notes.append("no jump up in the simulated range (the envelope stayed below the "
                         "threshold)")  # fmt: skip
    return out


def _predict(out: Hysteresis, w_lo: float, w_hi: float) -> None:
    """The forced orbit's first loss of stability and the whirl cycle's fold (Hz)."""
    rotor = out.rotor
    out.forced = continue_periodic(rotor, w_lo, w_hi)
    first = _first_loss(out.forced)
    pred_up = None if first is None else float(rotor.hz(first.omega))
    pred_down = None
    st = balanced_stability(rotor, 0.5 * w_lo, 2.0 * w_hi, n=60)
    try:
        out.whirl = continue_whirl_cycle(rotor, w_lo, w_hi, omega_hopf=st.omega)
    except (ShootingError, ValueError) as exc:
        out.notes.append(f"no whirl cycle: {exc}")
    if out.whirl is not None:
        folds = [b for b in out.whirl.bifurcations if b.kind == "LP"]
        if folds:
            pred_down = float(rotor.hz(min(b.omega for b in folds)))
        elif st.criticality == "supercritical":
            pred_down = float(rotor.hz(st.omega))
    out.predicted = (pred_up, pred_down)
