"""Figures of the liquid filling: continuum stability scans, stability charts."""

from __future__ import annotations

import numpy as np

from .style import subplots

__all__ = ["plot_liquid_stability", "plot_stability_chart"]


def plot_liquid_stability(result, axes=None, label=None, style=None):
    """Growth rate (top) and signed whirl ratio (bottom) of the least stable mode; bands shaded.

    The unstable bands of each scan are a strip of their own at the top of the lower panel
    (one strip per call, stacked downwards) in the scan's colour, named in that panel's legend.

    Parameters
    ----------
    result : ContinuumStability
        The scan (:func:`liquidrotor.continuum_stability`).
    axes : pair of matplotlib Axes, optional
        Draw into them.
    label : str, optional
        Legend name (default the model).
    style : dict, optional
        Line properties (``color`` also shades the bands).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if axes is None:
        fig, axes = subplots(2, 1, sharex=True, figsize=(6.4, 5.2))
    else:
        fig = np.atleast_1d(axes)[0].figure
    axes = np.atleast_1d(axes)
    style = dict(style or {})
    x = result.speed
    axes[0].plot(x, result.growth, label=label or result.model, **style)
    axes[0].axhline(0.0, color="k", lw=0.5)
    axes[0].set_ylabel(r"max Re $\bar\lambda$ [$\sqrt{g/C}$]")
    axes[1].plot(x, result.whirl_ratio, **style)
    axes[1].set_ylabel("whirl ratio (forward > 0)")
    axes[1].set_xlabel(f"speed [{result.unit}]")
    # each scan's unstable bands in a strip of its own along the top of the lower panel
    # (stacked, so that the bands of several scans do not hide each other), named in the legend
    k = getattr(axes[1], "_lr_band_strips", 0)
    axes[1]._lr_band_strips = k + 1
    colour = axes[0].get_lines()[-1].get_color()
    name = f"unstable band, {label or result.model}"
    for j, (lo, hi) in enumerate(result.bands):
        axes[1].axvspan(lo, hi, ymin=0.94 - 0.06 * k, ymax=0.99 - 0.06 * k, color=colour,
                        alpha=0.6, lw=0, label=name if j == 0 else "_nolegend_")  # fmt: skip
    axes[0].legend(fontsize="small")
    if any(not p.get_label().startswith("_") for p in axes[1].patches):
        axes[1].legend(handles=[p for p in axes[1].patches if not p.get_label().startswith("_")],
                       fontsize="x-small", loc="lower right")  # fmt: skip
    return fig


def plot_stability_chart(x, y, continuum, ring, xlabel, ylabel, title=None, ax=None):
    """Stability chart: unstable region of the continuous model (filled) and the ring's limit.

    Parameters
    ----------
    x, y : array_like
        The chart's axes (e.g. speed in Hz and shaft-stiffness factor).
    continuum, ring : array_like
        (len(y), len(x)) stability margins of the continuous model and of the ring (largest
        growth above the floor; > 0 unstable) or booleans (True: unstable).
    xlabel, ylabel : str
        Axis labels with units.
    title : str, optional
        The axes' title.
    ax : matplotlib Axes, optional
        Draw into it.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(6.4, 4.6))
    else:
        fig = ax.figure
    X, Y = np.meshgrid(x, y)
    c = np.asarray(continuum, dtype=float) - (0.5 if np.asarray(continuum).dtype == bool else 0)
    r = np.asarray(ring, dtype=float) - (0.5 if np.asarray(ring).dtype == bool else 0)
    if (c > 0).any():
        ax.contourf(X, Y, c, levels=[0.0, np.inf], colors=["C3"], alpha=0.35)
    if (r > 0).any() and (r < 0).any():
        ax.contour(X, Y, r, levels=[0.0], colors=["k"], linewidths=1.2)
    ax.plot([], [], color="C3", alpha=0.35, lw=8, label="continuous model unstable")
    ax.plot([], [], color="k", lw=1.2, label="fitted ring: stability limit")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize="medium")
    ax.legend(fontsize="small", loc="best")
    return fig
