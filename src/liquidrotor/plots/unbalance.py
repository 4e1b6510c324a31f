"""Unbalance response figures: Bode (amplitude and phase lag against speed) and polar plots.

Several responses (linear, nonlinear branch, run-up order tracking) share the axes, one colour
each; solid where the underlying solution is stable, dashed where it is not; a red X marks a
branch that ended early, with the reason.
"""

from __future__ import annotations

import numpy as np

from ..units import number
from .style import mark_truncation, refresh_legend, runs_of, scales_of, subplots

__all__ = ["plot_bode", "plot_polar"]

_COLOURS = {"linear": "C0", "nonlinear": "C3", "runup": "0.45"}
_METHOD = {"linear": "linearised", "nonlinear": "periodic branch", "runup": "order tracking"}


def _colour(name, resp, k):
    return _COLOURS.get(name, _COLOURS.get(resp.method, f"C{k + 4}"))


def _segments(ax, x, y, stable, color, lw=1.2):
    lines = set()
    for a, b in runs_of(stable):
        sl = slice(a, min(b + 1, x.size))
        ax.plot(x[sl], y[sl], ls="-" if stable[a] else "--", color=color, lw=lw,
                label="_nolegend_")  # fmt: skip
        lines.add("stable" if stable[a] else "unstable")
    return lines


def plot_bode(responses: dict, dof: str = "x_D", units="dimensionless", axes=None):
    """Amplitude (top) and phase lag (bottom) of one coordinate's 1x motion against speed.

    Parameters
    ----------
    responses : dict
        name -> :class:`~liquidrotor.analyses.unbalance.UnbalanceResponse`.
    dof : str
        Coordinate ("x_D", "y_D", "x_B", ...).
    units : "dimensionless", "SI" or Scales
        omega_bar and clearances, or Hz and um.
    axes : pair of matplotlib Axes, optional
        Draw into them.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if axes is None:
        fig, axes = subplots(2, 1, sharex=True, figsize=(7.0, 6.0))
    else:
        fig = axes[0].figure
    first = next(iter(responses.values()))
    sc = scales_of(first.attrs, units)
    lines, kinds = set(), []
    for k, (name, r) in enumerate(responses.items()):
        c = _colour(name, r, k)
        x = sc.speed(r.omega_bar)
        amp = sc.length(r.amplitude(dof))
        lag = r.phase_lag(dof)
        if r.method == "runup":
            axes[0].plot(x, amp, ".", ms=2.5, color=c, label="_nolegend_")
            axes[1].plot(x, lag, ".", ms=2.5, color=c, label="_nolegend_")
        else:
            lines |= _segments(axes[0], x, amp, r.stable, c)
            _segments(axes[1], x, _unwrap_deg(lag), r.stable, c)
        label = name if name == r.method else f"{name} ({_METHOD.get(r.method, r.method)})"
        style = {"marker": ".", "ls": "none"} if r.method == "runup" else {}
        axes[0].plot([], [], color=c, label=label, **style)
        if x.size and r.status not in ("completed",):
            mark_truncation(axes[0], x[-1], amp[-1], r.status, r.message)
            kinds.append("end")
    axes[0].set_ylabel(sc.length_label(f"1x amplitude of {dof}"))
    axes[1].set_ylabel("phase lag behind the imbalance [deg]")
    axes[1].set_xlabel(sc.speed_label())
    for a in axes:
        a.grid(alpha=0.3)
    refresh_legend(axes[0], kinds, lines)
    return fig


def _unwrap_deg(lag):
    """Phase lag without 360-degree jumps along a curve (the first value in [0, 360))."""
    return np.degrees(np.unwrap(np.radians(lag)))


def plot_polar(responses: dict, dof: str = "x_D", units="dimensionless", ax=None, labels=6):
    """Polar plot of the 1x vector (radius amplitude, angle phase lag, clockwise from the top).

    Parameters
    ----------
    responses : dict
        name -> :class:`~liquidrotor.analyses.unbalance.UnbalanceResponse`.
    dof : str
        Coordinate ("x_D", "y_D", "x_B", ...).
    units : "dimensionless", "SI" or Scales
        Amplitudes in clearances or um.
    ax : polar matplotlib Axes, optional
        Draw into it.
    labels : int
        Speeds written along each curve.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(6.2, 6.2), subplot_kw={"projection": "polar"})
    else:
        fig = ax.figure
    first = next(iter(responses.values()))
    sc = scales_of(first.attrs, units)
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)
    lines = set()
    for k, (name, r) in enumerate(responses.items()):
        c = _colour(name, r, k)
        th = np.radians(r.phase_lag(dof))
        amp = sc.length(r.amplitude(dof))
        if r.method == "runup":
            ax.plot(th, amp, ".", ms=2.5, color=c, label="_nolegend_")
        else:
            lines |= _segments(ax, np.unwrap(th), amp, r.stable, c)
        style = {"marker": ".", "ls": "none"} if r.method == "runup" else {}
        ax.plot([], [], color=c, label=name, **style)
        xs = sc.speed(r.omega_bar)
        for i in np.linspace(0, xs.size - 1, min(labels, xs.size)).astype(int):
            ax.annotate(number(float(xs[i]), 3), (th[i], amp[i]), fontsize=6, color=c)
    ax.set_title(f"1x vector of {dof}: radius {sc.length_label('amplitude')}, angle = phase lag"
                 f" [deg]; labels: {sc.speed_label()}", fontsize=8)  # fmt: skip
    refresh_legend(ax, (), lines, loc="lower left")
    ax.get_legend().set_bbox_to_anchor((-0.12, -0.12))
    return fig
