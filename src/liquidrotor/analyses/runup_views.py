"""Run-up views of rotordynamics practice: shaft centreline and full spectrum.

* :func:`centreline` - the journal (or disk) centre averaged (Hann-weighted) over windows of
  a few revolutions against speed: the shaft-centreline plot of a proximity-probe pair, which shows
  the journal rising and turning in its clearance circle as the speed grows.
* :func:`full_spectrum` - spectra of the complex signal r = x + i y of a station over time
  windows. With r = A_f e^{i W t} + A_b e^{-i W t}, positive frequencies are forward whirl
  (with the rotor, from x towards y) and negative ones backward whirl, and the amplitude at
  +/- W is the radius A_f or A_b of that circle (Hann window, amplitude-corrected). Drawn as a
  map against speed (full-spectrum cascade) or as stacked lines (waterfall).

Both read a run-up Dataset of :func:`liquidrotor.runup` through
:func:`~liquidrotor.analyses.postprocess.series`, whichever unit the file stores.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import xarray as xr
from scipy.signal import windows

from ..errors import ParameterError
from .postprocess import omega_bar_series, series

__all__ = ["centreline", "full_spectrum"]


def _station(station: str) -> tuple[str, str]:
    if station not in ("B", "D", "R"):
        raise ParameterError(f"station must be 'B' (journal), 'D' (disk) or 'R', got {station!r}")
    return f"x_{station}", f"y_{station}"


def centreline(ds: xr.Dataset, station: str = "B", revs: float = 10.0) -> xr.Dataset:
    """Mean position of a station over windows of ``revs`` revolutions, against speed.

    The shaft-centreline plot of a proximity-probe pair: Hann-weighted means over windows of
    the rotor angle ``phi_D``. Only whole windows count: the rest of a run that ends between
    window edges is left out.

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up (:func:`liquidrotor.runup`).
    station : {"B", "D", "R"}, optional
        Journal (default), disk or ring.
    revs : float, optional
        Window length in revolutions (>= 1, default 10).

    Returns
    -------
    xarray.Dataset
        Dimension ``window``: ``t`` (s), ``f_D`` (Hz), ``omega_bar``, ``x``, ``y`` (mean
        position, clearances, x down), ``eccentricity`` and ``attitude`` (degrees from the
        downward x axis towards y).

    Raises
    ------
    ParameterError
        For an unknown station, revs < 1 or a run-up shorter than one window.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> ds = lr.runup(lr.presets.paper().variant("empty"), t_end=0.05, f0=400.0, rate=0.0)
    >>> cl = lr.centreline(ds, revs=5)
    >>> cl.sizes["window"], bool((cl["x"] > 0).all())  # the journal sits below the centre
    (4, True)
    """
    if not revs >= 1:
        raise ParameterError(f"revs must be >= 1, got {revs!r}")
    xn, yn = _station(station)
    x, y = series(ds, xn, "C"), series(ds, yn, "C")
    phi, t, w, f = ds["phi_D"].values, ds["t"].values, omega_bar_series(ds), ds["f_D"].values
    if phi.size < 2:
        raise ParameterError(
            f"the run-up is too short for a centreline window ({phi.size} samples)"
        )
    edges = np.searchsorted(phi, np.arange(phi[0], phi[-1] + 1e-9, 2 * math.pi * revs))
    edges = np.unique(np.r_[edges, phi.size])
    # whole windows only: a run that stops mid-window (at the wall, whirling) would otherwise
    # end in the mean of a fraction of an orbit, a point far off the locus
    # (only the last window can be cut: the others end where the next one starts, however
    # coarsely the series is sampled)
    rows = [(a, b) for a, b in itertools.pairwise(edges) if b - a >= 2]
    if rows and phi[-1] - phi[rows[-1][0]] < 0.95 * 2 * math.pi * revs:
        rows.pop()
    if not rows:
        raise ParameterError("the run-up is too short for a centreline window")
    # Hann-weighted means: the whirl averages out although windows end between samples
    mean = np.array([[np.average(v[a:b], weights=windows.hann(b - a + 2)[1:-1])
                      for v in (t, f, w, x, y)] for a, b in rows])  # fmt: skip
    out = xr.Dataset(
        {
            "t": ("window", mean[:, 0], {"units": "s"}),
            "f_D": ("window", mean[:, 1], {"units": "Hz"}),
            "omega_bar": ("window", mean[:, 2], {"units": "1"}),
            "x": ("window", mean[:, 3], {"units": "C", "long_name": f"mean {xn} / C (down)"}),
            "y": ("window", mean[:, 4], {"units": "C", "long_name": f"mean {yn} / C"}),
        },
        attrs={"station": station, "revolutions_per_window": revs,
               **{k: v for k, v in ds.attrs.items() if k in ("variant", "status", "message")
                  or str(k).startswith("rotor_")}},
    )  # fmt: skip
    out["eccentricity"] = ("window", np.hypot(mean[:, 3], mean[:, 4]), {"units": "C"})
    out["attitude"] = ("window", np.degrees(np.arctan2(mean[:, 4], mean[:, 3])),
                       {"units": "degree"})  # fmt: skip
    return out


def full_spectrum(
    ds: xr.Dataset, station: str = "D", segment: float = 1.0, overlap: float = 0.5
) -> xr.DataArray:
    """Forward (f > 0) and backward (f < 0) whirl amplitudes of a station over time windows.

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up (:func:`liquidrotor.runup`).
    station : {"B", "D", "R"}
        Journal, disk (default) or ring.
    segment : float
        Window length in s (resolution 1/segment Hz).
    overlap : float
        Fraction of overlap of consecutive windows (0 <= overlap < 1).

    Returns
    -------
    xarray.DataArray
        (frequency [Hz, signed], window); coordinates ``f_D`` (Hz), ``omega_bar`` and ``t``
        of each window's centre; amplitudes (circle radii) in clearances C.

    Raises
    ------
    ParameterError
        For an unknown station, a segment <= 0, an overlap outside [0, 1) or a run-up too
        short for a window.

    Examples
    --------
    >>> import numpy as np
    >>> import liquidrotor as lr
    >>> ds = lr.runup(lr.presets.paper().variant("empty"), t_end=0.05, f0=400.0, rate=0.0)
    >>> fs = lr.full_spectrum(ds, station="D", segment=0.02)
    >>> fs.dims, fs.attrs["units"], bool((fs["frequency"] < 0).any())  # backward whirl too
    (('frequency', 'window'), 'C', True)
    """
    if not (segment > 0 and 0 <= overlap < 1):
        raise ParameterError("segment must be > 0 s and overlap in [0, 1)")
    xn, yn = _station(station)
    r = series(ds, xn, "C") + 1j * series(ds, yn, "C")
    t = ds["t"].values
    if t.size < 16:
        raise ParameterError("the run-up is too short for a spectrum")
    fs = 1.0 / float(np.median(np.diff(t)))
    nper = int(min(max(16, round(segment * fs)), t.size))
    step = max(1, round(nper * (1 - overlap)))
    win = windows.hann(nper, sym=False)  # periodic: exact amplitude of a bin-centred tone
    starts = np.arange(0, t.size - nper + 1, step)
    seg = np.stack([r[s : s + nper] for s in starts])
    seg = seg - seg.mean(axis=1, keepdims=True)  # the static offset is no whirl
    spec = np.abs(np.fft.fftshift(np.fft.fft(seg * win, axis=1), axes=1)) / win.sum()
    freq = np.fft.fftshift(np.fft.fftfreq(nper, 1.0 / fs))
    tc = t[starts + nper // 2]
    da = xr.DataArray(
        spec.T,
        dims=("frequency", "window"),
        coords={
            "frequency": ("frequency", freq, {"units": "Hz",
                                              "long_name": "whirl frequency (< 0 backward)"}),
            "f_D": ("window", np.interp(tc, t, ds["f_D"].values), {"units": "Hz"}),
            "omega_bar": ("window", np.interp(tc, t, omega_bar_series(ds))),
            "t": ("window", tc, {"units": "s"}),
        },
        name=f"full spectrum of station {station}",
        attrs={"units": "C", "dB_reference": "1 C", "station": station,
               "variant": ds.attrs.get("variant", ""), "rotor_C": ds.attrs.get("rotor_C", 0.0),
               "rotor_g": ds.attrs.get("rotor_g", 9.81)},
    )  # fmt: skip
    return da
