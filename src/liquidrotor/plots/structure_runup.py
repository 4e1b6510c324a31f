"""Views of a finite-element rotor's run-up: envelopes per station, orbits of a station or disk.

The Dataset is that of :func:`liquidrotor.analyses.structure_runup.runup_structure` (dims
``t`` x ``station``, ``t`` x ``disk``, ``revolution`` x ``station``). Speeds are in Hz; x points
down (gravity), y to the right, as in the other run-up views (:mod:`.style`).
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .style import mark_truncation, style_of, subplots

__all__ = ["plot_station_envelopes", "plot_station_orbit"]


def _stations(ds, stations) -> list[str]:
    tags = [str(s) for s in ds["station"].values]
    if stations is None:
        return tags
    chosen = [stations] if isinstance(stations, str) else list(stations)
    for s in chosen:
        if s not in tags:
            raise ParameterError(f"stations: {s!r} is not a station of the run-up ({tags})")
    return chosen


def plot_station_envelopes(ds, stations=None, axes=None):
    """Per-revolution band of each station's eccentricity ratio against the speed in Hz.

    Each station gets one colour: its line is the largest eps of every revolution, the shaded
    band reaches down to the smallest (a band that opens is a whirl orbit growing). A run that
    stopped early (contact, film limit, step-size collapse) has its end marked and explained.

    Parameters
    ----------
    ds : xarray.Dataset
        A structure run-up (``eps_max``, ``eps_min`` on ``revolution`` x ``station``).
    stations : str or sequence of str, optional
        The station tags to draw (default all).
    axes : matplotlib Axes, optional
        Draw into it.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ParameterError
        For a station the run-up does not have.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> ds = lr.runup(s, t_end=0.2, f0=25.0, rate=50.0)
    >>> fig = plot_station_envelopes(ds)
    >>> len(fig.axes[0].lines)
    2
    """
    chosen = _stations(ds, stations)
    if axes is None:
        fig, ax = subplots(figsize=(8.0, 4.8), layout="constrained")
    else:
        ax, fig = axes, axes.figure
    f = ds["rev_f"].values
    for k, tag in enumerate(chosen):
        c = style_of(tag, k)["color"]
        hi = ds["eps_max"].sel(station=tag).values
        lo = ds["eps_min"].sel(station=tag).values
        ax.fill_between(f, lo, hi, color=c, alpha=0.25, lw=0)
        ax.plot(f, hi, color=c, lw=1.2, label=f"{tag} (band: min to max)")
        status = ds.attrs.get("status", "completed")
        if f.size and status != "completed":
            mark_truncation(ax, f[-1], hi[-1], status, ds.attrs.get("message", ""), label=tag)
    ax.set_xlabel("rotor speed f [Hz]")
    ax.set_ylabel("journal eccentricity ratio eps per revolution")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize="small")
    ax.set_title(f"{ds.attrs.get('variant', 'structure')}: eps envelope per station")
    return fig


def plot_station_orbit(ds, station: str, revs: float = 5.0, axes=None):
    """Orbit of a station's journal (in its clearance circle) or of a disk, last revolutions.

    Parameters
    ----------
    ds : xarray.Dataset
        A structure run-up.
    station : str
        A station tag (the journal relative to its support, with the clearance circle) or a
        disk node (its absolute displacement).
    revs : float, optional
        How many of the last rotor revolutions to draw (> 0).
    axes : matplotlib Axes, optional
        Draw into it.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ParameterError
        For an unknown station or disk, or revs <= 0.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> ds = lr.runup(s, t_end=0.2, f0=25.0, rate=50.0)
    >>> fig = plot_station_orbit(ds, "film@B", revs=2)
    >>> fig.axes[0].get_xlabel()
    'y [µm]'
    """
    if not (isinstance(revs, int | float) and not isinstance(revs, bool) and revs > 0):
        raise ParameterError(f"revs must be a number of revolutions > 0, got {revs!r}")
    tags = [str(s) for s in ds["station"].values]
    disks = [str(d) for d in ds["disk"].values]
    if station in tags:
        x = ds["x"].sel(station=station).values
        y = ds["y"].sel(station=station).values
        e = ds["eps"].sel(station=station).values
        r = np.hypot(x, y)
        ok = e > 1e-9
        clear = float(np.median(r[ok] / e[ok])) if ok.any() else None
        what = f"journal at station {station}"
    elif station in disks:
        x = ds["disk_x"].sel(disk=station).values
        y = ds["disk_y"].sel(disk=station).values
        clear, what = None, f"disk at node {station}"
    else:
        raise ParameterError(f"station: {station!r} is neither a station ({tags}) nor a disk "
                             f"({disks}) of the run-up")  # fmt: skip
    phi, t, f = ds["phi"].values, ds["t"].values, ds["f"].values
    sel = phi >= phi[-1] - 2.0 * np.pi * float(revs) if phi.size else np.zeros(0, bool)
    if axes is None:
        fig, ax = subplots(figsize=(5.8, 5.6), layout="constrained")
    else:
        ax, fig = axes, axes.figure
    um = 1e6
    if clear is not None:
        th = np.linspace(0.0, 2.0 * np.pi, 361)
        ax.plot(um * clear * np.sin(th), um * clear * np.cos(th), color="k", lw=0.8,
                label="clearance circle")  # fmt: skip
    ax.plot(um * y[sel], um * x[sel], color="C0", lw=1.0, label=what)
    if sel.any():
        ax.plot(um * y[sel][-1], um * x[sel][-1], "o", color="C0", ms=5, label="end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.invert_yaxis()  # x points down
    ax.set_xlabel("y [µm]")
    ax.set_ylabel("x (down) [µm]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize="small")
    span = (f"{f[sel][0]:.4g} to {f[sel][-1]:.4g} Hz, t {t[sel][0]:.4g} to {t[sel][-1]:.4g} s"
            if sel.any() else "no samples")  # fmt: skip
    ax.set_title(f"orbit of the {what}: last {revs:g} rev\n({span})", fontsize="medium")
    return fig
