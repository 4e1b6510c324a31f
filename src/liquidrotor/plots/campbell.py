"""Campbell diagram with damping: frequencies (colour: log decrement) and log decrement.

Markers: ▲ forward whirl, ▼ backward, ◆ mixed; colour the log decrement (red unstable,
green well damped); a black ring marks an unstable mode (log dec < 0). The dotted lines are
the 1x and 0.5x speed lines; in the lower panel the dashed line is the threshold asked for.
"""

from __future__ import annotations

import numpy as np
from matplotlib.colors import Normalize
from matplotlib.lines import Line2D

from .style import scales_of, subplots

__all__ = ["plot_campbell"]

_WHIRL_MARK = {"forward": "^", "backward": "v", "mixed": "D"}


def _scatter(ax, x, y, cd, whirl, norm, ms=18):
    sc = None
    for name, m in _WHIRL_MARK.items():
        sel = (whirl == name) & np.isfinite(y)
        if not sel.any():
            continue
        sc = ax.scatter(x[sel], y[sel], c=cd.log_dec[sel], cmap="RdYlGn", norm=norm, marker=m,
                        s=ms, edgecolors="0.25", linewidths=0.3, zorder=3)  # fmt: skip
    bad = (cd.log_dec < 0) & np.isfinite(y)
    if bad.any():
        ax.scatter(x[bad], y[bad], s=ms * 3.2, facecolors="none", edgecolors="k", lw=0.8,
                   zorder=4)  # fmt: skip
    return sc


def plot_campbell(cd, units="dimensionless", speed=None, ax=None, threshold=None,
                  orders=(0.5, 1.0), title=None):  # fmt: skip
    """Campbell diagram (top) and log decrement (bottom) of a :class:`Campbell` result.

    Parameters
    ----------
    cd : Campbell
        The diagram (:func:`liquidrotor.campbell`).
    units : "dimensionless", "SI" or :class:`liquidrotor.units.Scales`
        SI draws speeds in Hz (or the Scales' unit) and frequencies in the same unit.
    speed : float, optional
        An operating speed (omega_bar) drawn as a vertical line.
    ax : pair of Axes, optional
        Draw into them.
    threshold : float, optional
        Log decrement threshold drawn in the lower panel.
    orders : tuple of float
        Speed lines (multiples of the rotor speed) in the upper panel.
    title : str, optional
        The figure's title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(2, 1, sharex=True, figsize=(7.2, 7.0), height_ratios=(2.2, 1))
    else:
        fig = ax[0].figure
    sc = scales_of(cd.attrs, units)
    W = np.repeat(cd.omega_bar[:, None], cd.frequency.shape[1], axis=1)
    x = sc.speed(W)
    f = sc.speed(cd.frequency)
    ld = cd.log_dec
    whirl = cd.whirl
    norm = Normalize(-1.0, 2.0, clip=True)
    mappable = _scatter(ax[0], x, f, cd, whirl, norm)
    _scatter(ax[1], x, ld, cd, whirl, norm)
    xs = sc.speed(cd.omega_bar)
    for o in orders:
        ax[0].plot(xs, o * xs, ":", color="0.35", lw=0.9)
        ax[0].annotate(f"{o:g}x", (xs[-1], o * xs[-1]), fontsize=7, color="0.25",
                       xytext=(2, 0), textcoords="offset points", va="center")  # fmt: skip
    top = np.nanmax(f) if np.isfinite(f).any() else 1.0
    ax[0].set_ylim(0, 1.08 * max(top, max(orders) * xs.max() if orders else 0))
    ax[0].set_ylabel(sc.frequency_label("damped natural frequency"))
    ax[1].set_ylabel("log decrement [-]")
    ax[1].axhline(0.0, color="k", lw=0.6)
    finite = ld[np.isfinite(ld)]
    if finite.size:
        hi = min(max(finite.max() * 1.05 + 0.1, 0.5), 5.0)  # heavily damped modes above 5 cut
        ax[1].set_ylim(min(-0.2, finite.min() * 1.1 - 0.05), hi)
    handles = [Line2D([], [], marker=m, ls="none", color="0.3", label=f"{k} whirl")
               for k, m in _WHIRL_MARK.items() if (whirl == k).any()]  # fmt: skip
    if (finite < 0.0).any():
        handles.append(Line2D([], [], marker="o", ls="none", mfc="none", mec="k", ms=8,
                              label="unstable (log dec < 0)"))  # fmt: skip
    lines = ", ".join(f"{o:g}x" for o in sorted(orders, reverse=True))
    handles.append(Line2D([], [], ls=":", color="0.35", label=f"speed lines ({lines})"))
    if threshold is not None:
        ax[1].axhline(threshold, color="0.3", ls="--", lw=0.9)
        handles.append(Line2D([], [], ls="--", color="0.3",
                              label=f"log dec threshold {threshold:g} (option)"))  # fmt: skip
    if speed is not None:
        for a in ax:
            a.axvline(float(sc.speed(speed)), color="C0", lw=1.0, ls="-.")
        handles.append(Line2D([], [], ls="-.", color="C0", label="operating speed"))
    # above the upper panel, outside the axes: it never covers a marker
    ax[0].legend(handles=handles, fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.01),
                 ncol=3, borderaxespad=0.0, frameon=False)  # fmt: skip
    ax[1].set_xlabel(sc.speed_label())
    for a in ax:
        a.grid(alpha=0.3)
    if mappable is not None:
        fig.colorbar(mappable, ax=list(ax), label="log decrement [-] (colour clipped to -1..2)",
                     shrink=0.8)  # fmt: skip
    rows = -(-len(handles) // 3)  # the legend's rows above the panel, under the title
    ax[0].set_title(title or f"Campbell diagram ({cd.attrs.get('bearing', '')} bearing)",
                    fontsize=9, pad=6 + 11 * rows)  # fmt: skip
    return fig
