"""Figures of continuation: branches (fig. 4 left) and two-parameter curves (fig. 4 right).

Conventions of :mod:`.style`: colour per variant, solid stable and dashed unstable, open
markers at NS (o), PD (s), LP (^), x at turns, * at strong resonances, a red X where a
branch or curve ended early, with the reason.
"""

from __future__ import annotations

import numpy as np

from .style import MARKERS, mark_truncation, marker, refresh_legend, runs_of, scales_of, subplots

__all__ = ["plot_branch", "plot_codim2", "plot_record", "runs_of"]


#: Statuses of a two-parameter curve that end it before its natural end (box, 1:1, 1:2).
TRUNCATED = ("stalled", "max_points", "interrupted", "failed")
_MEASURES = {"max_disk": ("max |x_D| on the orbit", True), "max_eps": ("max ε_B", False)}


def plot_branch(branch, ax=None, label=None, style=None, measure="max_disk",
                units="dimensionless"):  # fmt: skip
    """Fig. 4 left: amplitude against the parameter, stability by line style, special points.

    Parameters
    ----------
    branch : Branch
        A branch of :func:`liquidrotor.continue_periodic` (or of any forced problem).
    ax : matplotlib Axes, optional
        Draw into it (several variants on one axes).
    label : str, optional
        Legend name of the curve (its colour).
    style : dict, optional
        Line properties; ``color`` is used.
    measure : {"max_disk", "max_eps"}
        Max disk radius / C (default) or max journal eccentricity on the orbit.
    units : "dimensionless", "SI" or :class:`liquidrotor.units.Scales`
        SI needs the rotor's clearance in ``branch.attrs`` (a Dimensional rotor) or a Scales.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(6.4, 4.5))
    else:
        fig = ax.figure
    sc = scales_of(branch.attrs, units)
    color = dict(style or {}).get("color", "C0")
    speed = branch.parameter == "omega_bar"
    x = sc.speed(branch.param) if speed else np.asarray(branch.param)
    title, is_length = _MEASURES[measure]
    y = getattr(branch, measure)
    y = sc.length(y) if is_length else np.asarray(y)
    lines = _curve(ax, branch, x, y, color, label)
    kinds = []
    for bif in branch.bifurcations:
        bx = sc.speed(bif.param) if speed else bif.param
        yv = _measure_at(bif, branch, measure, y, sc if is_length else None)
        if bif.kind in MARKERS:
            marker(ax, bif.kind, bx, yv, color=color)
            kinds.append(bif.kind)
        else:  # a kind this module does not know: its own marker, named in the legend
            ax.plot(bx, yv, getattr(bif, "marker", "x"), mfc="none", ms=8, color=color,
                    label=str(bif.kind))  # fmt: skip
    if x.size and branch.status != "completed":
        mark_truncation(ax, x[-1], y[-1], branch.status, branch.message)
        kinds.append("end")
    ax.set_xlabel(sc.speed_label() if speed else f"{branch.parameter} [-]")
    ax.set_ylabel(sc.length_label(title) if is_length else f"{title} [-]")
    ax.grid(alpha=0.3)
    refresh_legend(ax, kinds, lines)
    return fig


def plot_record(branch, key, title, scale=1.0, xlabel=None, ax=None, label=None, style=None):
    """A recorded quantity of a branch against its parameter (a problem's own record).

    Parameters
    ----------
    branch : Branch
        A branch whose points record ``key``.
    key : str
        The recorded name drawn.
    title : str
        The vertical axis' label (with its unit).
    scale : float, optional
        Factor on the recorded values (e.g. 1e6: m to µm).
    xlabel : str, optional
        The horizontal axis' label (default the parameter's name).
    ax : matplotlib Axes, optional
        Draw into it.
    label : str, optional
        Legend name of the curve.
    style : dict, optional
        Line properties; ``color`` is used.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(6.4, 4.5))
    else:
        fig = ax.figure
    color = dict(style or {}).get("color", "C0")
    x = np.asarray(branch.param, dtype=float)
    y = scale * np.array([q.record.get(key, np.nan) for q in branch.points], dtype=float)
    lines = _curve(ax, branch, x, y, color, label)
    kinds = []
    for bif in branch.bifurcations:
        v = bif.record.get(key)
        yv = scale * v if v is not None else (float(np.interp(bif.param, x, y)) if x.size > 1
                                              else float(y[0]))  # fmt: skip
        marker(ax, bif.kind if bif.kind in MARKERS else "LP", bif.param, yv, color=color)
        kinds.append(bif.kind if bif.kind in MARKERS else "LP")
    if x.size and branch.status != "completed":
        mark_truncation(ax, x[-1], y[-1], branch.status, branch.message)
        kinds.append("end")
    ax.set_xlabel(xlabel or branch.parameter)
    ax.set_ylabel(title)
    ax.grid(alpha=0.3)
    refresh_legend(ax, kinds, lines)
    return fig


def _curve(ax, branch, x, y, color, label) -> set:
    """The branch's line, solid where stable and dashed where not (an empty branch: a note);
    the line styles drawn."""
    st = np.asarray(branch.stable, dtype=bool)
    lines = set()
    if not x.size:  # an empty branch is drawn as a note on an empty axis
        ax.text(0.5, 0.5, f"{label or 'branch'}: no points ({branch.status.replace('_', ' ')})",
                transform=ax.transAxes, ha="center", va="center", color=color)  # fmt: skip
    for a, b in runs_of(st) if st.size else ():
        sl = slice(a, min(b + 1, x.size))
        ax.plot(x[sl], y[sl], ls="-" if st[a] else "--", color=color, label="_nolegend_")
        lines.add("stable" if st[a] else "unstable")
    if label:
        ax.plot([], [], color=color, label=label)
    return lines


def _measure_at(bif, branch, measure, y, sc):
    """The amplitude measure at a special point: its own value, else interpolated."""
    v = getattr(bif, measure, None)
    if v is not None and np.isfinite(v):
        return float(sc.length(v)) if sc is not None else float(v)
    x = np.asarray(branch.param)
    return float(np.interp(bif.param, x, y)) if x.size > 1 else float(y[0])


def plot_codim2(curve, ax=None, label=None, style=None, units="dimensionless", attrs=None):
    """Fig. 4 right: a curve of bifurcation points in two parameters, events marked.

    Parameters
    ----------
    curve : Codim2Curve
        A curve of :func:`liquidrotor.continue_ns_curve`.
    ax : matplotlib Axes, optional
        Draw into it.
    label : str, optional
        Legend name of the curve.
    style : dict, optional
        Line properties; ``color`` is used.
    units : "dimensionless", "SI" or Scales
        With ``attrs`` (or a Scales) omega_bar is drawn in Hz or rpm; the second parameter
        stays a Table 1 group.
    attrs : dict, optional
        The rotor's ``rotor_C`` and ``rotor_g`` for SI units (e.g. ``curve.attrs``).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(6.4, 4.5))
    else:
        fig = ax.figure
    sc = scales_of(attrs or {}, units)
    l1, l2, _ = curve.arrays()
    speed = curve.names[0] == "omega_bar"
    x = sc.speed(l1) if speed else l1
    color = dict(style or {}).get("color", "C0")
    ax.plot(x, l2, color=color, label=label)
    kinds = []
    for name, a, b, _which in curve.events:
        kind = "turn" if name == "turn" else "resonance"
        marker(ax, kind, sc.speed(a) if speed else a, b, color="k", ms=6)
        kinds.append(kind)
    parts = str(curve.status).split(" / ")
    ends = [0, -1] if len(parts) == 2 else [-1]
    for status, k in zip(parts, ends, strict=False):
        if x.size and status in TRUNCATED:
            mark_truncation(ax, x[k], l2[k], status, curve.message)
            kinds.append("end")
    own = getattr(curve, "attrs", None) or {}  # a structure's curve: Hz and the path's unit
    ax.set_xlabel(sc.speed_label() if speed else
                  f"{curve.names[0]} [{own.get('speed_units', '-')}]")  # fmt: skip
    ax.set_ylabel(f"{'σ' if curve.names[1] == 'sigma' else curve.names[1]} "
                  f"[{own.get('parameter_units') or '-'}]")  # fmt: skip
    ax.set_title(f"curve of {curve.kind} points", fontsize=9)
    ax.grid(alpha=0.3)
    refresh_legend(ax, kinds, ())
    return fig
