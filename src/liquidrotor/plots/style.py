"""The figures' shared conventions, so that every figure reads without the README.

* **Variants** by colour: empty C0 (blue), filled C3 (red), equivalent mass C2 (green); other
  curves take C4, C5, ...
* **Line style** means stability, wherever it is known: solid stable, dashed unstable; a run-up
  or a table (no stability) is drawn solid.
* **Markers** of special points, in every figure: NS o, PD s, LP ^ (open), turn x,
  resonance *, end of a truncated run X (red) with the reason written beside it.
  :func:`convention_legend` adds a legend of the line styles and markers a figure uses.
* **Units on every axis** (:class:`liquidrotor.units.Scales`: "ω̄ [-]", "x_D [µm]"); the
  plot functions take ``units="SI"`` or ``"dimensionless"`` (or a :class:`Scales`).
* Figures are built without pyplot (:func:`subplots`) and saved as PNG, PDF or SVG by the
  suffix (:func:`save_figure`).
"""

from __future__ import annotations

import itertools
import re
import textwrap
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..errors import ParameterError
from ..files import atomic_write
from ..units import Scales

__all__ = [
    "FORMATS",
    "MARKERS",
    "VARIANT_COLOURS",
    "VARIANT_STYLE",
    "convention_legend",
    "mark_truncation",
    "refresh_legend",
    "runs_of",
    "save_figure",
    "scales_of",
    "style_of",
    "subplots",
]

VARIANT_COLOURS = {"empty": "C0", "filled": "C3", "equivalent_mass": "C2"}
#: Kept for callers that pass a variant's style: colour only (line style means stability).
VARIANT_STYLE = {k: {"color": c} for k, c in VARIANT_COLOURS.items()}
#: Marker of each kind of special point: (marker, filled, label).
MARKERS = {
    "NS": ("o", False, "Neimark-Sacker (NS)"),
    "PD": ("s", False, "period doubling (PD)"),
    "LP": ("^", False, "fold (LP)"),
    "turn": ("x", True, "turning point"),
    "resonance": ("*", True, "strong resonance 1:3, 1:4"),
    "end": ("X", True, "end of a truncated run"),
}
LINESTYLES = {
    "stable": ("-", "stable"),
    "unstable": ("--", "unstable"),
    "onset": ("-.", "onset of instability"),
    "order": (":", "1x, 0.5x speed lines"),
}
#: File formats of :func:`save_figure` (by suffix).
FORMATS = (".png", ".pdf", ".svg")


def runs_of(mask):
    """Index ranges (a, b) of consecutive equal values of a boolean mask."""
    mask = np.asarray(mask, dtype=bool)
    idx = np.flatnonzero(np.diff(mask.astype(int))) + 1
    edges = np.r_[0, idx, mask.size]
    return list(itertools.pairwise(edges))


def subplots(*args, figsize=None, **kw):
    """(figure, axes) like ``pyplot.subplots``, on a figure that belongs to no backend."""
    fig = Figure(figsize=figsize, layout=kw.pop("layout", None))
    return fig, fig.subplots(*args, **kw)


def save_figure(fig, path) -> Path:
    """Save a figure as PNG, PDF or SVG (by the suffix); another suffix is refused.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure (150 dpi for PNG, tight bounding box).
    path : str or path
        The file; its suffix picks the format (:data:`FORMATS`).

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ParameterError
        For another suffix.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from matplotlib.figure import Figure
    >>> fig = Figure()
    >>> _ = fig.add_subplot().plot([0, 1], [0, 1])
    >>> save_figure(fig, pathlib.Path(tempfile.mkdtemp()) / "line.svg").suffix
    '.svg'
    """
    path = Path(path)
    if path.suffix.lower() not in FORMATS:
        raise ParameterError(f"figure format must be one of {FORMATS}, got {path.suffix!r}")
    fmt = path.suffix.lower().lstrip(".")
    # atomic: a kill mid-figure leaves no 0-byte file, a symlink at path is replaced
    return atomic_write(path, lambda tmp: fig.savefig(tmp, format=fmt, dpi=150,
                                                      bbox_inches="tight"))  # fmt: skip


def style_of(name: str, k: int) -> dict:
    """Colour of a variant (or of the k-th other curve)."""
    return {"color": VARIANT_COLOURS.get(name, f"C{k + 4}")}


def scales_of(result_attrs: dict, units) -> Scales:
    """The display scales: a :class:`Scales` as given, or "SI"/"dimensionless" of a result."""
    if isinstance(units, Scales):
        return units
    return Scales.of(dict(result_attrs), units)


def marker(ax, kind: str, x, y, color="k", ms=8, **kw):
    """Draw the convention's marker of a special point."""
    m, filled, _ = MARKERS[kind]
    face = color if filled else "none"
    return ax.plot(x, y, m, mfc=face, mec=color, color=color, ms=ms, ls="none", **kw)


def convention_legend(ax, kinds=(), lines=("stable", "unstable"), loc="best", extra=()):
    """A legend of the line styles and markers used (grey samples), beside the curves' own.

    Parameters
    ----------
    kinds : iterable of str
        Keys of :data:`MARKERS` drawn in the figure.
    lines : iterable of str
        "stable", "unstable".
    extra : iterable of matplotlib artists
        Further handles (with labels) to list, e.g. the variants' colours.
    """
    handles = [_sample(h) for h in extra]
    for key in lines:
        ls, label = LINESTYLES[key]
        handles.append(Line2D([], [], color="0.3", ls=ls, label=label))
    for kind in dict.fromkeys(kinds):
        m, filled, label = MARKERS[kind]
        c = "C3" if kind == "end" else "0.2"
        handles.append(Line2D([], [], marker=m, ls="none", mfc=c if filled else "none", mec=c,
                              color=c, label=label))  # fmt: skip
    if handles:
        ax.legend(handles=handles, fontsize=7, loc=loc)
    return handles


def _sample(handle):
    """A legend sample of a drawn curve: its colour, line style, marker and alpha, at least
    1.5 pt wide so that the colour reads (a thin or light curve gives a faint sample)."""
    if not isinstance(handle, Line2D) or handle.axes is None:
        return handle
    return Line2D([], [], color=handle.get_color(), ls=handle.get_linestyle(),
                  lw=max(handle.get_linewidth(), 1.5), marker=handle.get_marker(),
                  mfc=handle.get_markerfacecolor(), mec=handle.get_markeredgecolor(),
                  alpha=handle.get_alpha(), label=handle.get_label())  # fmt: skip


def refresh_legend(ax, kinds=(), lines=(), loc="best") -> None:
    """Rebuild an axes' legend: its labelled curves, then the conventions used so far.

    Figures drawn in several calls (one variant each) accumulate the kinds of markers and line
    styles on the axes, so the final legend lists everything that was drawn.
    """
    used = getattr(ax, "_lr_conventions", {"kinds": [], "lines": []})
    used["kinds"] = list(dict.fromkeys([*used["kinds"], *kinds]))
    used["lines"] = [k for k in LINESTYLES if k in {*used["lines"], *lines}]
    ax._lr_conventions = used
    curves = [h for h in ax.get_lines() if not h.get_label().startswith("_")]
    convention_legend(ax, used["kinds"], used["lines"], loc=loc, extra=curves)


def variant_handles(names) -> list:
    """Legend entries of the variants' colours."""
    return [Line2D([], [], color=style_of(n, k)["color"], label=n) for k, n in enumerate(names)]


def short_numbers(text: str) -> str:
    """Numbers of a message rounded for a figure: 3 significant digits, at most 3 decimals.

    >>> short_numbers("film 0.0161 µm thin at t = 48.3096 s, 976.192 Hz (eps_B = 0.99839)")
    'film 0.016 µm thin at t = 48.3 s, 976 Hz (eps_B = 0.998)'
    """

    def short(m):
        v = round(float(f"{float(m.group(0)):.3g}"), 3)
        return f"{v:.6g}"

    return re.sub(r"(?<![\w.])\d+\.\d+(?![\w.])", short, text)


def mark_truncation(ax, x, y, status: str, message: str, color="C3", label: str = "") -> None:
    """Mark where a run ended early (not 'completed') at (x, y) and say why under the axes.

    The note is the message's first clause (where and what, e.g. "film 0.016 µm thin at
    t = 48.3 s, 976 Hz") with its numbers rounded, prefixed by ``label``. Notes are written
    below the axes' x label (notes of several runs stacked, each under the previous one), so
    they never cover a curve; the red X in the axes marks the point.
    """
    if status in ("completed", "", None):
        return
    marker(ax, "end", [x], [y], color=color, ms=9, zorder=5)
    head = (message or status.replace("_", " ")).split(": ")[0].split(" (")[0]
    text = "\n".join(textwrap.wrap(short_numbers(f"{label}: {head}" if label else head), 60)[:2])
    notes = getattr(ax, "_liquidrotor_truncations", [])
    below = notes[-1] if notes else ax.xaxis.label
    note = ax.annotate(text, (0.5, 0.0), xycoords=below, xytext=(0, -4), textcoords="offset points",
                       ha="center", va="top", fontsize=6.5, color=color, annotation_clip=False,
                       bbox={"boxstyle": "round", "fc": "white", "ec": color, "alpha": 0.85})
    ax._liquidrotor_truncations = [*notes, note]
