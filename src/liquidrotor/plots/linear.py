"""Figures of the linear analysis: growth rate and whirl ratio of the balanced rotor."""

from __future__ import annotations

import numpy as np

from .style import refresh_legend, scales_of, subplots

__all__ = ["plot_balanced_stability"]


def plot_balanced_stability(result, ax=None, label=None, style=None, units="dimensionless"):
    """Growth rate (top) and whirl ratio (bottom) of the least stable mode against speed.

    The onset speed is a dash-dotted vertical line; a scan that is unstable from its lower end
    says so in the top panel.

    Parameters
    ----------
    result : BalancedStability
        The scan (:func:`liquidrotor.balanced_stability`).
    ax : pair of matplotlib Axes, optional
        Draw into them.
    label : str, optional
        Legend name.
    style : dict, optional
        Line properties.
    units : "dimensionless", "SI" or Scales
        Speeds in omega_bar or Hz, growth rates in sqrt(g/C) or 1/s.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(2, 1, sharex=True, figsize=(6.4, 5.2))
    else:
        fig = np.atleast_1d(ax)[0].figure
    ax = np.atleast_1d(ax)
    sc = scales_of(getattr(result, "attrs", {}), units)
    lam = result.eigenvalues[:, 0]
    w = result.omega_grid
    color = dict(style or {}).get("color", "C0")
    ax[0].plot(sc.speed(w), sc.rate(lam.real), color=color, label=label)
    ax[0].axhline(0.0, color="k", lw=0.5)
    ax[0].set_ylabel(sc.rate_label("max Re λ"))
    if len(ax) > 1:
        ax[1].plot(sc.speed(w), np.abs(lam.imag) / w, color=color)
        ax[1].set_ylabel("whirl ratio of that mode [-]")
        ax[1].set_xlabel(sc.speed_label())
    else:
        ax[0].set_xlabel(sc.speed_label())
    if result.omega is not None:
        for a in ax:
            a.axvline(sc.speed(result.omega), color=color, lw=0.8, ls="-.")
    if getattr(result, "unstable_at_start", False):
        ax[0].annotate("unstable from the lower end of the scan", (0.02, 0.92),
                       xycoords="axes fraction", fontsize=7, color=color)  # fmt: skip
    for a in ax:
        a.grid(alpha=0.3)
    refresh_legend(ax[0], (), ("onset",) if result.omega is not None else ())
    return fig
