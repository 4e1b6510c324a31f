"""Run-up views: shaft centreline, full-spectrum cascade, waterfall, time traces.

Conventions of :mod:`.style` (colour per variant, the end of a truncated run marked and
explained, units on every axis).
"""

from __future__ import annotations

import numpy as np

from ..units import omega_bar_series, series
from .style import convention_legend, mark_truncation, scales_of, style_of, subplots

__all__ = ["plot_centreline", "plot_full_spectrum", "plot_time_traces", "plot_waterfall"]


def plot_centreline(lines: dict, units="dimensionless", axes=None):
    """Journal-centre locus against speed in the clearance circle (left) and zoomed (right).

    x points down, y to the right (the rotor turns from x towards y). Dots mark speeds along each
    locus, labelled in the speed unit.

    Parameters
    ----------
    lines : dict
        name -> centreline Dataset of :func:`liquidrotor.centreline`.
    units : "dimensionless", "SI" or Scales
        Clearances or um, speeds in omega_bar or Hz.
    axes : pair of matplotlib Axes, optional
        Draw into them.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if axes is None:
        fig, axes = subplots(1, 2, figsize=(11.0, 5.4))
    else:
        fig = axes[0].figure
    sc = scales_of(dict(next(iter(lines.values())).attrs), units)
    th = np.linspace(0, 2 * np.pi, 361)
    r = float(sc.length(1.0))
    truncated = False
    for a in axes:
        a.plot(r * np.sin(th), r * np.cos(th), color="k", lw=0.8, label="clearance circle")
    axes[0].set_xlim(-1.1 * r, 1.1 * r)
    axes[0].set_ylim(1.1 * r, -1.1 * r)  # x points down
    _zoom(axes[1], [(sc.length(c["y"].values), sc.length(c["x"].values)) for c in lines.values()])
    placed: list = []  # label positions (axes fraction) already taken in the zoom
    for k, (name, cl) in enumerate(lines.items()):
        c = style_of(name, k)["color"]
        x, y = sc.length(cl["x"].values), sc.length(cl["y"].values)
        for a in axes:
            a.plot(y, x, color=c, lw=1.2, label=name)
        _label_speeds(axes[1], cl, x, y, sc, c, placed)
        if x.size and cl.attrs.get("status", "completed") != "completed":
            mark_truncation(axes[1], y[-1], x[-1], cl.attrs["status"], cl.attrs.get("message", ""),
                            label=name)
            truncated = True
    for a, title in zip(axes, ("in the clearance circle", "zoom on the locus"), strict=True):
        a.set_aspect("equal")
        a.set_xlabel(sc.length_label("mean y (horizontal)"))
        a.set_ylabel(sc.length_label("mean x (down)"))
        a.set_title(f"shaft centreline {title}", fontsize=9)
        a.grid(alpha=0.3)
    extra = [h for h in axes[0].get_lines() if not h.get_label().startswith("_")]
    convention_legend(axes[0], ("end",) if truncated else (), (), extra=extra, loc="upper right")
    axes[1].annotate(f"dots: {sc.speed_label()}", (0.02, 0.02), xycoords="axes fraction",
                     fontsize=7)  # fmt: skip
    return fig


def _label_speeds(ax, cl, x, y, sc, color, placed, n=7):
    """Dots with the speed at about n places spread along the locus (by path length).

    A label whose place (in axes fraction of the zoom's limits) is taken by an earlier one, of
    this locus or another, is left out (its dot stays), so labels never overlap.
    """
    s = np.r_[0.0, np.cumsum(np.hypot(np.diff(x), np.diff(y)))]
    if s[-1] <= 0:
        idx = np.array([0])
    else:
        idx = np.unique(np.searchsorted(s, np.linspace(0, s[-1], n)).clip(0, x.size - 1))
    ax.plot(y[idx], x[idx], "o", ms=3, color=color, label="_nolegend_")
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    for i in idx:
        text = f"{float(sc.speed(cl['omega_bar'].values[i])):.3g}"
        u, v = (y[i] - x0) / (x1 - x0), (x[i] - y0) / (y1 - y0)
        width = 0.015 * len(text) + 0.02
        if any(abs(u - pu) < max(width, pw) and abs(v - pv) < 0.045 for pu, pv, pw in placed):
            continue
        placed.append((u, v, width))
        ax.annotate(text, (y[i], x[i]), fontsize=6.5, color=color, xytext=(3, 2),
                    textcoords="offset points")  # fmt: skip


def _zoom(ax, loci) -> None:
    """Limits around the loci with a margin (x axis inverted: x points down)."""
    ys = np.concatenate([y for y, _ in loci])
    xs = np.concatenate([x for _, x in loci])
    half = max(np.ptp(ys), np.ptp(xs), 1e-12) * 0.6
    cy, cx = 0.5 * (ys.max() + ys.min()), 0.5 * (xs.max() + xs.min())
    ax.set_xlim(cy - half, cy + half)
    ax.set_ylim(cx + half, cx - half)


def _db(amp, floor_rel=1e-4):
    floor = max(float(np.nanmax(amp)) * floor_rel, 1e-300)
    return 20 * np.log10(np.maximum(amp, floor))


#: Guides (order lines, zero line) of the spectra: thin, light, behind the data.
GUIDE = {"color": "0.6", "lw": 0.5, "alpha": 0.8, "zorder": 0.5}


def _pooled(f, amp, lim, rows=120):
    """Frequencies within +/- lim, pooled to at most ``rows`` bands by their maximum.

    A narrow peak then stays a visible band of a few pixels instead of a sub-pixel row that
    the rendering thins out or drops.
    """
    keep = np.abs(f) <= lim
    f, amp = f[keep], amp[keep]
    k = max(1, int(np.ceil(f.size / rows)))
    n = f.size // k * k
    if k == 1 or n == 0:
        return f, amp
    f = f[:n].reshape(-1, k).mean(axis=1)
    return f, amp[:n].reshape(-1, k, amp.shape[1]).max(axis=1)


def content_extent(f, amp, floor_rel=1e-3) -> float:
    """Largest |frequency| whose amplitude reaches ``floor_rel`` of the largest (0 if none)."""
    amp = np.asarray(amp)
    top = float(np.nanmax(amp)) if amp.size else 0.0
    if not top > 0:
        return 0.0
    rows = np.nanmax(amp.reshape(amp.shape[0], -1), axis=1) >= floor_rel * top
    return float(np.abs(np.asarray(f)[rows]).max()) if rows.any() else 0.0


def plot_full_spectrum(da, units="dimensionless", ax=None, orders=(-1.0, -0.5, 0.5, 1.0)):
    """Full-spectrum cascade: forward (> 0) and backward (< 0) whirl against rotor speed.

    Colour is 20 log10 of the circle radius (dB re 1 C, or re 1 um in SI units), the maximum
    over bands of the frequency axis (at most 120 bands) so that narrow peaks stay visible;
    amplitudes 60 dB below the largest are left blank. The order lines are thin grey guides
    behind the data.

    Parameters
    ----------
    da : xarray.DataArray
        A full spectrum (:func:`liquidrotor.full_spectrum`).
    units : "dimensionless", "SI" or Scales
        Frequencies and amplitudes in omega_bar and C, or Hz and um.
    ax : matplotlib Axes, optional
        Draw into it.
    orders : tuple of float
        Order lines (signed multiples of the rotor speed).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(7.4, 4.8))
    else:
        fig = ax.figure
    sc = scales_of(dict(da.attrs), units)
    f_d = da["f_D"].values
    fmax = float(f_d.max())
    lim = min(float(np.abs(da["frequency"]).max()), 1.3 * fmax)
    f, amp = _pooled(da["frequency"].values, sc.length(np.asarray(da.values)), lim)
    db = _db(amp)
    shown = np.ma.masked_less(db, np.nanmax(db) - 60.0)
    ax.set_facecolor("white")
    im = ax.pcolormesh(f_d, f, shown, shading="nearest", cmap="magma_r", zorder=1)
    for o in orders:
        ax.plot(f_d, o * f_d, ls=":", **GUIDE)
        ax.text(fmax, o * fmax, f" {o:g}x", color="0.3", va="center", fontsize=7)
    ax.set_ylim(-lim, lim)
    ax.axhline(0.0, ls="-", **GUIDE)
    ax.set_xlabel("rotor speed f_D [Hz]")
    ax.set_ylabel("whirl frequency [Hz] (> 0 forward, < 0 backward)")
    ref = f"1 {sc.length_text()}"
    ax.set_title(f"full spectrum of station {da.attrs.get('station', '')}, "
                 f"{da.attrs.get('variant', '')}; dotted: order lines", fontsize=9)  # fmt: skip
    fig.colorbar(im, ax=ax, label=f"circle radius [dB re {ref}]")
    return fig


def _nice_below(v: float) -> float:
    """The largest 1, 2 or 5 times a power of ten not above v (v > 0)."""
    e = 10.0 ** np.floor(np.log10(v))
    return float(max(m * e for m in (1.0, 2.0, 5.0) if m * e <= v * (1 + 1e-12)))


def plot_waterfall(da, units="dimensionless", ax=None, n_lines=24, span=2.5, floor=1e-3):
    """Waterfall (cascade) of full spectra: one line per speed, offset by that speed.

    The frequency axis covers where the spectra have content (amplitudes above ``floor``
    times the largest, with a margin), at most +/- ``span`` times the highest rotor speed; a
    scale bar at the right gives the amplitude of a line's rise in length units.

    Parameters
    ----------
    da : xarray.DataArray
        A full spectrum (:func:`liquidrotor.full_spectrum`).
    units : "dimensionless", "SI" or Scales
        Frequencies and amplitudes in omega_bar and C, or Hz and um.
    ax : matplotlib Axes, optional
        Draw into it.
    n_lines : int
        Spectra drawn at most (evenly spaced windows).
    span : float
        The frequency axis spans at most +/- span times the highest rotor speed.
    floor : float
        Relative amplitude below which a frequency counts as empty.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(7.4, 6.0))
    else:
        fig = ax.figure
    sc = scales_of(dict(da.attrs), units)
    f = da["frequency"].values
    f_d = da["f_D"].values
    amp = sc.length(np.asarray(da.values))
    sel = np.unique(np.linspace(0, f_d.size - 1, min(n_lines, f_d.size)).astype(int))
    top = float(np.nanmax(amp[:, sel])) or 1.0
    step = (f_d[sel[-1]] - f_d[sel[0]]) / max(len(sel) - 1, 1) or 1.0
    extent = content_extent(f, amp[:, sel], floor)
    cap = min(span * float(f_d.max()), float(np.abs(f).max()))
    lim = min(cap, 1.1 * extent) if extent > 0 else cap
    keep = np.abs(f) <= lim
    colour = style_of(str(da.attrs.get("variant", "")), 0)["color"]
    gain = 2.5 * step / top
    for i in sel:
        ax.plot(f[keep], f_d[i] + gain * amp[keep, i], color=colour, lw=0.9, zorder=2)
    for o in (-1.0, -0.5, 0.5, 1.0):
        ax.plot(o * f_d, f_d, ls=":", **GUIDE)
    ax.set_xlim(-lim, lim)
    bar = _nice_below(top)
    x_bar, y_bar = 0.93 * lim, f_d[sel[0]]
    ax.plot([x_bar, x_bar], [y_bar, y_bar + gain * bar], color="k", lw=2.0, zorder=3,
            solid_capstyle="butt", label="_scale bar")  # fmt: skip
    ax.annotate(f"{bar:g} {sc.length_text()}", (x_bar, y_bar + 0.5 * gain * bar),
                xytext=(-4, 0), textcoords="offset points", ha="right", va="center",
                fontsize=8)  # fmt: skip
    ax.set_xlabel("whirl frequency [Hz] (> 0 forward, < 0 backward)")
    ax.set_ylabel("rotor speed f_D [Hz] (baseline of each spectrum)")
    ax.set_title(f"waterfall of {da.attrs.get('variant', '')}: circle radius against whirl "
                 "frequency (bar: amplitude scale); dotted: ±0.5x, ±1x", fontsize=9)  # fmt: skip
    ax.grid(alpha=0.3)
    return fig


def plot_time_traces(ds, units="dimensionless", t_range=None, axes=None):
    """Disk and journal positions, journal eccentricity and rotor speed against time.

    Parameters
    ----------
    ds : xarray.Dataset
        A run-up.
    units : "dimensionless", "SI" or Scales
        Clearances or um, speed in omega_bar or Hz.
    t_range : tuple of float, optional
        (t0, t1) in s (default the whole run).
    axes : sequence of matplotlib Axes, optional
        Draw into them.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if axes is None:
        fig, axes = subplots(3, 1, sharex=True, figsize=(8.0, 7.0))
    else:
        fig = axes[0].figure
    sc = scales_of(dict(ds.attrs), units)
    t = ds["t"].values
    sl = slice(None) if t_range is None else (t >= t_range[0]) & (t <= t_range[1])
    for name, c in (("x_D", "C0"), ("y_D", "C1")):
        axes[0].plot(t[sl], sc.length(series(ds, name, "C")[sl]), lw=0.5, color=c, label=name)
    for name, c in (("x_B", "C0"), ("y_B", "C1")):
        axes[1].plot(t[sl], sc.length(series(ds, name, "C")[sl]), lw=0.5, color=c, label=name)
    eps = np.hypot(series(ds, "x_B", "C"), series(ds, "y_B", "C"))
    axes[1].plot(t[sl], sc.length(eps[sl]), lw=0.8, color="k", label="radius |x_B|")
    axes[2].plot(t[sl], sc.speed(omega_bar_series(ds)[sl]), color="C2", label="rotor speed")
    axes[0].set_ylabel(sc.length_label("disk"))
    axes[1].set_ylabel(sc.length_label("journal"))
    axes[2].set_ylabel(sc.speed_label())
    axes[2].set_xlabel("time t [s]")
    truncated = ds.attrs.get("status", "completed") != "completed" and t[sl].size > 0
    if truncated:
        mark_truncation(axes[2], t[sl][-1], float(sc.speed(omega_bar_series(ds)[sl][-1])),
                        ds.attrs["status"], ds.attrs.get("message", ""))  # fmt: skip
    for a in axes:
        a.grid(alpha=0.3)
        curves = [h for h in a.get_lines() if not h.get_label().startswith("_")]
        kinds = ("end",) if truncated and a is axes[2] else ()
        convention_legend(a, kinds, (), extra=curves, loc="upper left")
    axes[0].set_title(f"time traces of {ds.attrs.get('variant', '')}", fontsize=9)
    return fig
