"""Post-processing of run-up Datasets: envelopes (fig. 2), orbits (fig. 3), spectrograms.

The functions are also reachable as an xarray accessor on a run-up Dataset::

    ds.runup.envelope()              # per-revolution max/min radius against speed
    ds.runup.orbit(3.87)             # the orbit snapshot recorded at omega_bar 3.87
    ds.runup.spectrogram("x_D")      # frequency content against speed
    ds.runup.series("x_D", "C")      # a series in m or C, whichever the file stores
    ds.runup.centreline(); ds.runup.full_spectrum(); ds.runup.order_tracking()
    ds.runup.plot_envelope(units="SI"); ds.runup.plot_orbits(); ds.runup.plot_spectrogram()
    ds.runup.plot_centreline(); ds.runup.plot_full_spectrum(); ds.runup.plot_time_traces()
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from scipy import signal

from ..errors import ParameterError
from ..units import omega_bar_series, series

__all__ = ["envelope", "omega_bar_series", "onset_speed", "orbit", "series", "spectrogram"]


def _require(ds: xr.Dataset, *names: str) -> None:
    missing = [n for n in names if n not in ds.variables]
    if missing:
        raise ValueError(f"not a run-up Dataset: missing {missing}")


def envelope(ds: xr.Dataset) -> xr.Dataset:
    """Per-revolution max and min radius of journal and disk (clearance units) against speed.

    Fig. 2 of the paper draws these against the speed.

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up (:func:`liquidrotor.runup`).

    Returns
    -------
    xarray.Dataset
        On ``revolution``: ``rev_t`` (s), ``rev_f_D`` (Hz), ``rev_omega_bar``,
        ``journal_max``, ``journal_min``, ``disk_max``, ``disk_min`` (clearances).

    Raises
    ------
    ValueError
        If ``ds`` is not a run-up Dataset.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> ds = lr.runup(lr.presets.paper().variant("empty"), t_end=0.02, f0=400.0, rate=0.0)
    >>> env = envelope(ds)
    >>> env.sizes["revolution"], bool((env["disk_max"] >= env["disk_min"]).all())
    (9, True)
    """
    _require(ds, "rev_omega_bar", "disk_max", "journal_max")
    names = [
        "rev_t",
        "rev_f_D",
        "rev_omega_bar",
        "journal_max",
        "journal_min",
        "disk_max",
        "disk_min",
    ]
    return ds[names]


def onset_speed(ds: xr.Dataset, threshold: float, which: str = "disk_max") -> float | None:
    """First omega_bar at which the per-revolution amplitude ``which`` exceeds ``threshold``.

    A run-up summary for parameter studies (the sweeps' ``runup_onset``).

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up.
    threshold : float
        Amplitude, clearances.
    which : str, optional
        A variable of :func:`envelope` (default ``"disk_max"``).

    Returns
    -------
    float or None
        omega_bar of the first revolution above the threshold; None when it never is.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> ds = lr.runup(lr.presets.paper().variant("empty"), t_end=0.02, f0=400.0, rate=0.0)
    >>> onset_speed(ds, 1.0) is None, onset_speed(ds, 0.0, "journal_max") > 2.5
    (True, True)
    """
    env = envelope(ds)
    above = np.flatnonzero(env[which].values > threshold)
    return None if above.size == 0 else float(env["rev_omega_bar"].values[above[0]])


def orbit(ds: xr.Dataset, omega_bar: float, nearest: bool = False) -> xr.Dataset:
    """The orbit snapshot recorded at omega_bar (coordinates in clearance units).

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up with orbit snapshots (``RunupOptions.snapshots``).
    omega_bar : float
        A speed at which the run-up recorded a snapshot (within 0.5 %).
    nearest : bool
        Return the snapshot nearest to omega_bar, however far.

    Returns
    -------
    xarray.Dataset
        The ``snap_*`` variables of that snapshot (``snap_x_D_bar``, ... in clearances).

    Raises
    ------
    ParameterError
        If no snapshot was recorded at that speed (the message lists those that were, and
        those the run did not reach).
    """
    if "snapshot" not in ds.coords:
        raise ParameterError("this run-up recorded no orbit snapshots (option snapshots=...)")
    w = ds["snapshot"].values
    i = int(np.argmin(np.abs(w - omega_bar)))
    if not nearest and abs(w[i] - omega_bar) > 5e-3 * abs(omega_bar):
        missed = ds.attrs.get("snapshots_not_reached")
        note = "" if missed is None else f"; requested but not reached: {np.atleast_1d(missed)}"
        raise ParameterError(
            f"no orbit snapshot at omega_bar {omega_bar:g}: recorded at {w.tolist()}{note} "
            "(pass nearest=True for the nearest one)"
        )
    names = [v for v in ds.data_vars if v.startswith("snap_")]
    return ds[names].isel(snapshot=i)


def spectrogram(
    ds: xr.Dataset, var: str = "x_D_bar", segment: float = 1.0, overlap: float = 0.5
) -> xr.DataArray:
    """Amplitude spectrum of ``var`` over time windows, against frequency and rotor speed.

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up.
    var : str
        A variable of the decimated series (default the disk's x in clearance units).
    segment : float
        Window length in s (frequency resolution 1/segment Hz).
    overlap : float
        Fraction of overlap of consecutive windows.

    Returns
    -------
    xarray.DataArray
        Dimensions (frequency [Hz], window); coordinates ``f_D`` (Hz) and ``omega_bar``
        of each window's centre. Amplitude in the units of ``var``.

    Raises
    ------
    ValueError
        If the run-up is too short (fewer than 16 samples) or has no ``f_D``.
    """
    _require(ds, "f_D")
    unit = "C" if var.endswith("_bar") else "m"
    xv = series(ds, var, unit)
    t = ds["t"].values
    if t.size < 16:
        raise ValueError("the run-up is too short for a spectrogram")
    fs = 1.0 / float(np.median(np.diff(t)))
    nper = int(min(max(16, round(segment * fs)), t.size))
    nover = int(overlap * nper)
    x = xv - np.mean(xv)
    f, tw, S = signal.spectrogram(
        x, fs=fs, window="hann", nperseg=nper, noverlap=nover, mode="magnitude", scaling="spectrum"
    )
    tc = t[0] + tw
    f_D = np.interp(tc, t, ds["f_D"].values)
    w = np.interp(tc, t, omega_bar_series(ds))
    da = xr.DataArray(
        2.0 * S,
        dims=("frequency", "window"),
        coords={
            "frequency": f,
            "f_D": ("window", f_D),
            "omega_bar": ("window", w),
            "t": ("window", tc),
        },
        name=f"amplitude of {var}",
        attrs={"units": unit, "variant": ds.attrs.get("variant", ""), "dB_reference": f"1 {unit}"},
    )
    da["frequency"].attrs["units"] = "Hz"
    da["f_D"].attrs["units"] = "Hz"
    return da


@xr.register_dataset_accessor("runup")
class RunupAccessor:
    """``ds.runup``: analyses and plots of a run-up Dataset.

    Registered as an xarray accessor on import of :mod:`liquidrotor`: every Dataset has it;
    the methods need a run-up's variables.

    Parameters
    ----------
    ds : xarray.Dataset
        The Dataset (xarray passes it).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> ds = lr.runup(lr.presets.paper().variant("empty"), t_end=0.02, f0=400.0, rate=0.0)
    >>> ds.runup.envelope().sizes["revolution"], round(float(ds.runup["omega_bar"][0]), 3)
    (9, 2.537)
    """

    def __init__(self, ds: xr.Dataset) -> None:
        self._ds = ds

    def envelope(self) -> xr.Dataset:
        """Per-revolution max and min radius of journal and disk (:func:`envelope`).

        Returns
        -------
        xarray.Dataset
        """
        return envelope(self._ds)

    def orbit(self, omega_bar: float, nearest: bool = False) -> xr.Dataset:
        """The orbit snapshot recorded at omega_bar (:func:`orbit`).

        Parameters
        ----------
        omega_bar : float
            A speed at which a snapshot was recorded (within 0.5 %).
        nearest : bool, optional
            The nearest snapshot, however far.

        Returns
        -------
        xarray.Dataset

        Raises
        ------
        ParameterError
            If no snapshot was recorded at that speed.
        """
        return orbit(self._ds, omega_bar, nearest)

    def series(self, name: str, unit: str = "m") -> np.ndarray:
        """A coordinate's series in m (``unit="m"``) or clearances ("C"), whichever is stored.

        Parameters
        ----------
        name : str
            E.g. ``"x_D"`` or ``"x_D_bar"`` (the same series).
        unit : {"m", "C"}, optional
            Metres (default) or clearances.

        Returns
        -------
        numpy.ndarray

        Raises
        ------
        ParameterError
            For another unit or a series the run does not hold.
        """
        return series(self._ds, name, unit)

    def omega_bar(self) -> np.ndarray:
        """omega_bar of every sample (from f_D and the rotor's C and g).

        Returns
        -------
        numpy.ndarray
            omega sqrt(C/g) on ``t``.
        """
        return omega_bar_series(self._ds)

    def __getitem__(self, name: str) -> xr.DataArray:
        """A stored variable, or one derived from it: ``"omega_bar"``, ``"x_D_bar"`` (in C).

        Parameters
        ----------
        name : str
            A variable of the Dataset, ``"omega_bar"`` or ``<coordinate>_bar``.

        Returns
        -------
        xarray.DataArray

        Raises
        ------
        KeyError
            For a name the run-up neither stores nor derives.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> ds = lr.runup(lr.presets.paper().variant("empty"), t_end=0.01, f0=100.0, rate=0.0)
        >>> float(ds.runup["x_B_bar"][0]) == float(ds["x_B"][0]) / ds.attrs["rotor_C"]
        True
        """
        ds = self._ds
        if name in ds.variables:
            return ds[name]
        if name == "omega_bar":
            return xr.DataArray(self.omega_bar(), dims="t", coords={"t": ds["t"]}, name=name,
                                attrs={"units": "1", "long_name": "omega sqrt(C/g)"})  # fmt: skip
        if name.endswith("_bar") and name[:-4] in ds.variables:
            return xr.DataArray(series(ds, name, "C"), dims=ds[name[:-4]].dims,
                                coords=ds[name[:-4]].coords, name=name,
                                attrs={"units": "1", "long_name": f"{name[:-4]} / C"})  # fmt: skip
        raise KeyError(f"the run-up has no variable {name!r}")

    def spectrogram(self, var: str = "x_D_bar", **kw) -> xr.DataArray:
        """Amplitude spectrum of ``var`` over time windows (:func:`spectrogram`).

        Parameters
        ----------
        var : str, optional
            The series (default the disk's x in clearances).
        **kw
            ``segment`` (s) and ``overlap`` of :func:`spectrogram`.

        Returns
        -------
        xarray.DataArray
        """
        return spectrogram(self._ds, var, **kw)

    def onset_speed(self, threshold: float, which: str = "disk_max") -> float | None:
        """First omega_bar where the envelope ``which`` exceeds ``threshold`` (:func:`onset_speed`).

        Parameters
        ----------
        threshold : float
            Amplitude, clearances.
        which : str, optional
            A variable of the envelope (default ``"disk_max"``).

        Returns
        -------
        float or None
        """
        return onset_speed(self._ds, threshold, which)

    def centreline(self, station: str = "B", revs: float = 10.0) -> xr.Dataset:
        """Mean position over windows of ``revs`` revolutions (:func:`..runup_views.centreline`).

        Parameters
        ----------
        station : {"B", "D"}, optional
            Journal (default) or disk.
        revs : float, optional
            Window length in revolutions.

        Returns
        -------
        xarray.Dataset
        """
        from .runup_views import centreline

        return centreline(self._ds, station, revs)

    def full_spectrum(self, station: str = "D", **kw) -> xr.DataArray:
        """Forward and backward whirl spectra (:func:`..runup_views.full_spectrum`).

        Parameters
        ----------
        station : {"D", "B"}, optional
            Disk (default) or journal.
        **kw
            ``segment`` (s) and ``overlap`` of the windows.

        Returns
        -------
        xarray.DataArray
        """
        from .runup_views import full_spectrum

        return full_spectrum(self._ds, station, **kw)

    def order_tracking(self, revs: float = 8.0, station: str = "D"):
        """1x amplitude and phase against speed (:func:`..unbalance.order_tracking`).

        Parameters
        ----------
        revs : float, optional
            Window length in revolutions.
        station : {"D", "B"}, optional
            Disk (default) or journal.

        Returns
        -------
        UnbalanceResponse
        """
        from .unbalance import order_tracking

        return order_tracking(self._ds, revs, station)

    def _label(self, label):
        return label or self._ds.attrs.get("variant", "run-up")

    def plot_envelope(self, label: str | None = None, axes=None, units="dimensionless"):
        """Max and min per revolution of journal and disk against speed (fig. 2).

        Parameters
        ----------
        label : str, optional
            Legend name (default the variant).
        axes : matplotlib axes, optional
            Draw into them.
        units : {"dimensionless", "SI"} or Scales, optional
            omega_bar and clearances, or Hz and um.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_envelopes

        return plot_envelopes({self._label(label): self._ds}, axes, units=units)

    def plot_orbits(self, label: str | None = None, units="dimensionless"):
        """The orbit snapshots (fig. 3).

        Parameters
        ----------
        label : str, optional
            Legend name (default the variant).
        units : {"dimensionless", "SI"} or Scales, optional
            Clearances or um.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_orbits

        return plot_orbits({self._label(label): self._ds}, units=units)

    def plot_spectrogram(self, var: str = "x_D_bar", **kw):
        """The spectrogram of ``var`` against speed (names the variant and the dB reference).

        Parameters
        ----------
        var : str, optional
            The series.
        **kw
            ``segment`` and ``overlap`` of :func:`spectrogram`.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_spectrogram

        return plot_spectrogram(self.spectrogram(var, **kw))

    def plot_centreline(self, units="dimensionless", station: str = "B"):
        """The centreline in the clearance circle (:meth:`centreline`).

        Parameters
        ----------
        units : {"dimensionless", "SI"} or Scales, optional
            Clearances or um.
        station : {"B", "D"}, optional
            Journal (default) or disk.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_centreline

        return plot_centreline({self._label(None): self.centreline(station)}, units=units)

    def plot_full_spectrum(self, units="dimensionless", station: str = "D", waterfall=False):
        """The full spectrum against speed, or as a waterfall.

        Parameters
        ----------
        units : {"dimensionless", "SI"} or Scales, optional
            Frequencies and amplitudes in omega_bar and C, or Hz and um.
        station : {"D", "B"}, optional
            Disk (default) or journal.
        waterfall : bool, optional
            One spectrum per speed instead of the colour map.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_full_spectrum, plot_waterfall

        f = plot_waterfall if waterfall else plot_full_spectrum
        return f(self.full_spectrum(station), units=units)

    def plot_time_traces(self, units="dimensionless", t_range=None):
        """Time traces of the probes (x and y of journal and disk).

        Parameters
        ----------
        units : {"dimensionless", "SI"} or Scales, optional
            Clearances or um.
        t_range : tuple of float, optional
            (t0, t1) in s (default the whole run).

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_time_traces

        return plot_time_traces(self._ds, units=units, t_range=t_range)


# ------------------------------------------------ run-up measures used by the paper's comparison
def whirl_onset(
    ds: xr.Dataset, band: tuple[float, float] = (0.3, 0.7), level: float = 1.0,
    var: str = "x_D_bar",
) -> float | None:  # fmt: skip
    """omega_bar of the first spectrogram window where sub-synchronous motion dominates.

    The largest amplitude between ``band[0]`` and ``band[1]`` times the rotor frequency
    must exceed ``level`` times the amplitude at the rotor frequency (1x).

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up.
    band : tuple of float, optional
        The sub-synchronous band in multiples of the rotor frequency (default 0.3-0.7: oil
        whirl near 0.5x).
    level : float, optional
        How many times the 1x amplitude the band's largest must exceed.
    var : str, optional
        The series analysed (:func:`spectrogram`).

    Returns
    -------
    float or None
        omega_bar of that window's centre; None when no window qualifies.
    """
    sp = spectrogram(ds, var)
    f = sp["frequency"].values
    for j in range(sp.sizes["window"]):
        fd = float(sp["f_D"].values[j])
        col = sp.values[:, j]
        sub = (f >= band[0] * fd) & (f <= band[1] * fd)
        syn = np.abs(f - fd) <= max(0.03 * fd, 2.0 * (f[1] - f[0]))
        if sub.any() and syn.any() and col[sub].max() > level * col[syn].max():
            return float(sp["omega_bar"].values[j])
    return None


def _spread(ds: xr.Dataset) -> np.ndarray:
    """Per-revolution orbit size max - min radius of the disk (removes the static sag)."""
    return ds["disk_max"].values - ds["disk_min"].values


def _spread_on(ds: xr.Dataset, w: np.ndarray) -> np.ndarray:
    return np.interp(w, ds["rev_omega_bar"].values, _spread(ds), left=np.nan, right=np.nan)


def departure_time(a: xr.Dataset, b: xr.Dataset, rel: float = 0.25) -> float | None:
    """First time (s, of ``a``) at which the disk orbit sizes of two run-ups differ by ``rel``.

    The orbit size is the per-revolution spread max - min of the disk radius, so that the
    different static sag of rotors of different mass does not count. Both run-ups must
    follow the same speed profile; they are compared at the revolution speeds of ``a``.

    Parameters
    ----------
    a, b : xarray.Dataset
        Two run-ups of the same speed profile (e.g. filled and equivalent mass).
    rel : float, optional
        Relative difference that counts (default 0.25).

    Returns
    -------
    float or None
        Time in s; None when they never differ that much.
    """
    w = a["rev_omega_bar"].values
    ea, eb = _spread(a), _spread_on(b, w)
    ok = np.isfinite(eb)
    diff = np.abs(eb[ok] - ea[ok]) > rel * np.maximum(ea[ok], eb[ok])
    idx = np.flatnonzero(diff)
    return None if idx.size == 0 else float(a["rev_t"].values[ok][idx[0]])


def exceed_ratio_speed(a: xr.Dataset, b: xr.Dataset, factor: float = 2.0) -> float | None:
    """First omega_bar where the disk orbit size of ``a`` exceeds ``factor`` times that of ``b``.

    Orbit size as in :func:`departure_time`.

    Parameters
    ----------
    a, b : xarray.Dataset
        Two run-ups of the same speed profile.
    factor : float, optional
        Ratio that counts (default 2).

    Returns
    -------
    float or None
        omega_bar; None when it never happens.
    """
    w = a["rev_omega_bar"].values
    eb = _spread_on(b, w)
    idx = np.flatnonzero(np.isfinite(eb) & (_spread(a) > factor * eb))
    return None if idx.size == 0 else float(w[idx[0]])


def orbit_radius(ds: xr.Dataset, omega_bar: float, tol: float = 1e-6) -> float | None:
    """Largest distance of the disk from its mean position in the snapshot at omega_bar.

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up with orbit snapshots.
    omega_bar : float
        The snapshot's speed.
    tol : float, optional
        How close the snapshot's recorded speed must be.

    Returns
    -------
    float or None
        Radius in clearances; None when the run-up recorded no (finite) snapshot at that
        speed (e.g. it ended before).
    """
    if "snapshot" not in ds.coords:
        return None
    w = ds["snapshot"].values
    i = np.flatnonzero(np.abs(w - omega_bar) <= tol)
    if i.size == 0:
        return None
    o = ds.isel(snapshot=int(i[0]))
    x, y = o["snap_x_D_bar"].values, o["snap_y_D_bar"].values
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        return None
    return float(np.hypot(x - x.mean(), y - y.mean()).max())
