"""Campbell diagram with damping, and the stability margin at an operating speed.

For every speed of a scan the rotor is linearised about its static equilibrium
(:mod:`.modal`: the journal masses on the linearised film, the disk on the shaft, the ring) and
the damped natural frequencies Im(lambda), logarithmic decrements -2 pi Re/Im, damping ratios
and whirl directions (forward: with the rotor, from x towards y) of all oscillating modes are
recorded, ascending in frequency at each speed (the diagram draws points, so modes that cross
need no tracking). A mode that is overdamped at a speed has no point there; the file marks
those slots NaN and counts the oscillating modes in ``n_modes``. The largest real part of all
eigenvalues (``max_growth``) is kept as well: a real eigenvalue > 0 is an instability without
a frequency.

The stability margin at a speed is the log decrement of the least damped oscillating mode; a
threshold (default 0.1, the level many rotordynamic specifications use, e.g. API 684's level I
screening) is an option of the call and the result only says whether the computed value lies
above it - it is not a statement of compliance with any standard.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError
from ..io import rotor_attrs
from ..limits import check_scan
from ..model.parameters import Dimensional, Dimensionless
from ..structure import CampbellDiagram, Structure
from ..structure import StabilityMargin as StructureMargin
from ..structure import campbell as structure_campbell
from ..structure import stability_margin as structure_margin
from ..units import rotor_scales, speed_to_omega_bar, with_si_speeds
from .linear import paper_only
from .modal import linearise, modes_of

__all__ = ["Campbell", "StabilityMargin", "campbell", "stability_margin"]

WHIRL = {1: "forward", -1: "backward", 0: "mixed"}


def _direction(fwd: float) -> int:
    return 1 if fwd > 0.5 + 1e-6 else (-1 if fwd < 0.5 - 1e-6 else 0)


def _speeds(p, speeds, name="speeds") -> np.ndarray:
    C, g = rotor_scales(p)
    w = np.atleast_1d(speed_to_omega_bar(speeds, C, g, name)).astype(float)
    if w.ndim != 1 or w.size == 0:
        raise ParameterError(f"{name} must be a non-empty 1-d sequence of speeds")
    check_scan(f"the number of {name}", w.size, minimum=1)
    if np.any(w <= 0.0):
        raise ParameterError(
            f"{name} must all be > 0 (the film's equilibrium needs rotation), got {w.min():.4g}"
        )
    return w


@dataclass(frozen=True)
class Campbell:
    """Damped natural frequencies and damping of all modes against speed.

    Attributes
    ----------
    omega_bar : numpy.ndarray
        Speeds of the scan, (n_speed,).
    frequency, growth, log_dec, damping_ratio, forward : numpy.ndarray
        (n_speed, n_slot): per speed the oscillating modes by ascending frequency (units of
        sqrt(g/C); Im and Re of lambda_bar), their log decrements, damping ratios and forward
        fractions (1 forward, 0 backward); NaN in unused slots.
    n_modes : numpy.ndarray
        Number of oscillating modes at each speed.
    max_growth : numpy.ndarray
        Largest real part of all eigenvalues at each speed.
    attrs : dict
        The rotor (``rotor_C``, ``rotor_g`` convert to SI), bearing, status and message.

    Examples
    --------
    >>> import numpy as np
    >>> import liquidrotor as lr
    >>> cd = lr.campbell(lr.presets.paper().variant("empty"),
    ...                  lr.Q_(np.linspace(100.0, 400.0, 4), "Hz"))
    >>> cd.status, cd.frequency.shape, str(cd.whirl[0, 0])
    ('completed', (4, 3), 'forward')
    >>> cd.log_dec[:, 0].round(3)  # the oil-whirl mode loses damping with speed
    array([1.843, 0.799, 0.344, 0.046])
    """

    omega_bar: np.ndarray
    frequency: np.ndarray
    growth: np.ndarray
    forward: np.ndarray
    n_modes: np.ndarray
    max_growth: np.ndarray
    attrs: dict = field(default_factory=dict)

    status = property(
        lambda self: self.attrs["status"],
        doc='"completed", or "unstable" when a mode grows somewhere in the scan.',
    )
    message = property(
        lambda self: self.attrs["message"],
        doc="What the scan found, in words (from which speed a mode grows).",
    )

    @property
    def log_dec(self) -> np.ndarray:
        """Logarithmic decrement -2 pi Re(lambda) / Im(lambda) per speed and mode."""
        with np.errstate(invalid="ignore", divide="ignore"):
            return -2.0 * np.pi * self.growth / self.frequency

    @property
    def damping_ratio(self) -> np.ndarray:
        """Damping ratio -Re(lambda) / |lambda| per speed and mode."""
        with np.errstate(invalid="ignore"):
            return -self.growth / np.hypot(self.growth, self.frequency)

    @property
    def whirl(self) -> np.ndarray:
        """ "forward", "backward", "mixed" or "" (unused slot) per mode and speed."""
        out = np.full(self.forward.shape, "", dtype="<U8")
        ok = np.isfinite(self.forward)
        out[ok] = [WHIRL[_direction(f)] for f in self.forward[ok]]
        return out

    def to_dataset(self):
        """The diagram as an xarray Dataset (speeds in omega_bar and, for SI rotors, Hz).

        Returns
        -------
        xarray.Dataset
            ``frequency``, ``growth_rate`` (sqrt(g/C)), ``log_dec``, ``damping_ratio``,
            ``forward_fraction`` on (omega_bar, mode); ``n_modes``, ``max_growth`` on
            omega_bar; ``f_D`` (Hz) for a Dimensional rotor.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> ds = lr.campbell(lr.presets.paper(), [2.0, 3.0]).to_dataset()
        >>> ds["log_dec"].dims, "f_D" in ds.coords
        (('omega_bar', 'mode'), True)
        """
        import xarray as xr

        dims = ("omega_bar", "mode")
        ds = xr.Dataset(
            {
                "frequency": (dims, self.frequency, {
                    "units": "sqrt(g/C)", "long_name": "damped natural frequency Im(lambda)"}),
                "growth_rate": (dims, self.growth, {"units": "sqrt(g/C)",
                                                    "long_name": "Re(lambda)"}),
                "log_dec": (dims, self.log_dec, {"units": "1",
                                                 "long_name": "logarithmic decrement"}),
                "damping_ratio": (dims, self.damping_ratio, {"units": "1"}),
                "forward_fraction": (dims, self.forward, {
                    "units": "1", "long_name": "forward whirl fraction (1 forward, 0 backward)"}),
                "n_modes": ("omega_bar", self.n_modes, {"long_name": "oscillating modes"}),
                "max_growth": ("omega_bar", self.max_growth, {
                    "units": "sqrt(g/C)", "long_name": "largest Re(lambda) of all eigenvalues"}),
            },
            coords={"omega_bar": ("omega_bar", self.omega_bar, {"units": "1"}),
                    "mode": np.arange(self.frequency.shape[1])},
        )  # fmt: skip
        ds.attrs.update(self.attrs)
        ds.attrs["nan_meaning"] = "no oscillating mode in this slot at this speed (overdamped)"
        return with_si_speeds(ds)

    def plot(self, units: str = "dimensionless", speed=None, ax=None, threshold=None, **kw):
        """Campbell diagram (top) and log decrement (bottom).

        Parameters
        ----------
        units : {"dimensionless", "SI"} or Scales, optional
            SI draws speeds and frequencies in Hz (needs a Dimensional rotor).
        speed : float, optional
            An operating speed (omega_bar) drawn as a vertical line.
        ax : pair of matplotlib.axes.Axes, optional
            Draw into them.
        threshold : float, optional
            Log decrement threshold drawn in the lower panel.
        **kw
            ``orders`` (speed lines) and ``title`` of
            :func:`liquidrotor.plots.plot_campbell`.

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> import liquidrotor as lr
        >>> fig = lr.campbell(lr.presets.paper(), [2.0, 3.0]).plot(units="SI", threshold=0.1)
        >>> len(fig.axes) >= 2
        True
        """
        from ..plots import plot_campbell

        return plot_campbell(self, units=units, speed=speed, ax=ax, threshold=threshold, **kw)


def campbell(p: Dimensional | Dimensionless | Structure, speeds,
             **options) -> Campbell | CampbellDiagram:  # fmt: skip
    """The Campbell diagram of the linearised rotor over a speed scan.

    Every mode of the rotor linearised at its static equilibrium (journal masses on the
    linearised film, disk, ring: eqs. (15a)-(18) at rho = 0), its damped natural frequency,
    log decrement and whirl direction (forward: with the rotor). A general rotor
    (:class:`~liquidrotor.structure.Structure`) gets its lowest modes tracked by shape
    (:func:`liquidrotor.structure.campbell`).

    Parameters
    ----------
    p : Dimensional, Dimensionless or Structure
        The rotor.
    speeds : array_like or pint.Quantity
        Speeds (> 0): omega_bar numbers, or a quantity array in Hz, rpm or rad/s; for a
        Structure plain numbers are rad/s.
    **options
        For a Structure only: ``n_modes``, ``method``, ``gravity``, ``g`` of
        :func:`liquidrotor.structure.campbell`.

    Returns
    -------
    Campbell or CampbellDiagram
        ``status`` "completed" (or "unstable" when a mode grows somewhere in the scan, with
        the speeds in ``message``); a CampbellDiagram for a Structure.

    Raises
    ------
    ParameterError
        For an empty scan or speeds <= 0.

    Examples
    --------
    >>> import numpy as np
    >>> from liquidrotor import presets
    >>> from liquidrotor.units import ureg
    >>> cd = campbell(presets.paper().variant("empty"), np.linspace(300, 600, 4) * ureg.Hz)
    >>> cd.n_modes.tolist(), cd.status
    ([3, 3, 3, 3], 'unstable')
    """
    if isinstance(p, Structure):
        return structure_campbell(p, speeds, **options)
    paper_only("campbell", options)
    w = _speeds(p, speeds)
    rows = [modes_of(linearise(p, wk)) for wk in w]
    n_slot = max(1, max(m.frequency.size for m in rows))
    arr = {k: np.full((w.size, n_slot), np.nan) for k in ("frequency", "growth", "forward")}
    for i, m in enumerate(rows):
        k = m.frequency.size
        arr["frequency"][i, :k] = m.frequency
        arr["growth"][i, :k] = m.growth
        arr["forward"][i, :k] = m.forward
    max_growth = np.array([m.max_growth for m in rows])
    n_modes = np.array([m.frequency.size for m in rows])
    bad = w[max_growth >= 0.0]
    status = "unstable" if bad.size else "completed"
    message = (
        f"{w.size} speeds, omega_bar {w[0]:.4g}..{w[-1]:.4g}; "
        + (f"unstable (a mode grows) at {bad.size} of them, from omega_bar {bad[0]:.4g}"
           if bad.size else "every mode decays")
    )  # fmt: skip
    attrs = {"title": "liquidrotor Campbell diagram", "status": status, "message": message,
             "bearing": p.bearing.model, **rotor_attrs(p)}  # fmt: skip
    return Campbell(w, arr["frequency"], arr["growth"], arr["forward"], n_modes, max_growth, attrs)


@dataclass(frozen=True)
class StabilityMargin:
    """Log decrement of the least damped mode at one speed and whether it clears a threshold.

    Attributes
    ----------
    omega_bar : float
        The speed omega sqrt(C/g).
    log_dec : float or None
        Of the least damped oscillating mode (None: no oscillating mode).
    frequency : float or None
        Its damped natural frequency (units sqrt(g/C)).
    whirl : str
        Its direction ("forward", "backward", "mixed").
    stable : bool
        Every eigenvalue has a negative real part.
    threshold : float
        The log decrement asked for (an option, not a standard's requirement).
    meets_threshold : bool
        ``stable`` and ``log_dec >= threshold``.
    message : str
        The margin in words.
    status : str
        "completed".

    Examples
    --------
    >>> import liquidrotor as lr
    >>> m = lr.stability_margin(lr.presets.paper().variant("empty"), lr.Q_(300.0, "Hz"))
    >>> round(m.log_dec, 3), m.whirl, m.meets_threshold
    (0.344, 'forward', True)
    >>> m.message[:60]
    'at omega_bar 1.903 (300 Hz): least damped mode forward, freq'
    """

    omega_bar: float
    log_dec: float | None
    frequency: float | None
    whirl: str
    stable: bool
    threshold: float
    meets_threshold: bool
    message: str
    status: str = "completed"


def stability_margin(p: Dimensional | Dimensionless | Structure, speed, threshold: float = 0.1,
                     **options) -> StabilityMargin | StructureMargin:  # fmt: skip
    """Stability margin at an operating speed: the least damped mode's log decrement.

    A general rotor (:class:`~liquidrotor.structure.Structure`) is scanned over speeds for
    the onset of instability instead (:func:`liquidrotor.structure.stability_margin`: the
    least damped mode's log dec at each speed, the onset located between them).

    Parameters
    ----------
    p : Dimensional, Dimensionless or Structure
        The rotor.
    speed : float or pint.Quantity
        The operating speed (omega_bar, or Hz, rpm, rad/s); for a Structure two or more
        increasing speeds (plain numbers rad/s) to scan.
    threshold : float
        Log decrement the margin is compared with (default 0.1, the screening level used by
        many specifications such as API 684; stated as an option, not a compliance claim).
        The paper's rotor only.
    **options
        For a Structure only: ``gravity``, ``g``, ``n_modes`` of
        :func:`liquidrotor.structure.stability_margin`.

    Returns
    -------
    StabilityMargin
        The structure's :class:`liquidrotor.structure.StabilityMargin` for a Structure.

    Raises
    ------
    ParameterError
        For a threshold that is not finite or a speed <= 0; for a Structure, a threshold
        other than the default (its scan has none).

    Examples
    --------
    >>> from liquidrotor import presets
    >>> m = stability_margin(presets.paper().variant("empty"), 2.0)
    >>> m.stable, m.meets_threshold, m.whirl
    (True, True, 'forward')
    """
    if isinstance(p, Structure):
        if threshold != 0.1:
            raise ParameterError("stability_margin: a general rotor's margin is a scan over "
                                 "speeds (log dec and onset) without a threshold")  # fmt: skip
        return structure_margin(p, speed, **options)
    paper_only("stability_margin", options)
    thr = float(threshold)
    if not math.isfinite(thr):
        raise ParameterError(f"threshold must be a finite log decrement, got {threshold!r}")
    (w,) = _speeds(p, speed, "speed")
    m = modes_of(linearise(p, w))
    stable = m.max_growth < 0.0
    C, g = rotor_scales(p)
    at = f"omega_bar {w:.4g}"
    if C is not None:
        at += f" ({w / (2 * math.pi * math.sqrt(C / g)):.5g} Hz)"
    if m.frequency.size == 0:
        msg = f"at {at}: no oscillating mode; " + ("stable" if stable else "a real mode grows")
        return StabilityMargin(w, None, None, "", bool(stable), thr, False, msg)
    k = int(np.argmin(m.log_dec))
    ld, fr = float(m.log_dec[k]), float(m.frequency[k])
    whirl = WHIRL[_direction(float(m.forward[k]))]
    meets = bool(stable and ld >= thr)
    ratio = fr / w
    msg = (
        f"at {at}: least damped mode {whirl}, frequency {ratio:.3f}x the speed, log dec "
        f"{ld:.4g}: "
        + ("stable" if stable else "UNSTABLE")
        + (", above" if meets else ", below")
        + f" the threshold {thr:g} (the criterion is an "
        "option of this call, not a statement of compliance with a standard)"
    )
    return StabilityMargin(w, ld, fr, whirl, bool(stable), thr, meets, msg)
