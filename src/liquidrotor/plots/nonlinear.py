"""Figures past the first bifurcation: torus sections and the hysteresis of oil whirl."""

from __future__ import annotations

import numpy as np

from .branches import runs_of
from .style import subplots

__all__ = ["plot_hysteresis", "plot_torus_section"]


def plot_torus_section(section, axes=None):
    """Stroboscopic section: disk plane (left) and the critical plane w with the orbit (right).

    Parameters
    ----------
    section : TorusSection
        The section (:func:`liquidrotor.torus_section`).
    axes : pair of matplotlib Axes, optional
        Draw into them.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if axes is None:
        fig, axes = subplots(1, 2, figsize=(10.5, 4.6))
    else:
        fig = axes[0].figure
    pts = section.points
    if pts.shape[0]:
        axes[0].plot(pts[:, 2], pts[:, 3], ".", ms=1.5, color="C0", label="section z(2 pi k)")
        axes[1].plot(section.w.real, section.w.imag, ".", ms=1.5, color="C0")
    axes[0].plot(section.center[2], section.center[3], "x", color="C3", ms=8,
                 label="periodic orbit (unstable)")  # fmt: skip
    axes[1].plot(0.0, 0.0, "x", color="C3", ms=8)
    axes[0].set_xlabel(r"$\bar x_D$ at $\tau = 2\pi k$")
    axes[0].set_ylabel(r"$\bar y_D$")
    axes[1].set_xlabel("Re w (critical mode)")
    axes[1].set_ylabel("Im w")
    axes[1].set_aspect("equal", adjustable="datalim")
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle(
        rf"$\bar\omega$ = {section.omega_bar:.5g}: {section.kind}, rotation number "
        f"{section.rotation_number:.5f} (NS angle / 2 pi = "
        f"{section.attrs.get('ns_angle_ratio', float('nan')):.5f})",
        fontsize=10,
    )
    for a in axes:
        a.grid(alpha=0.3)
    return fig


def _measured(point, key: str) -> float:
    """A point's measure: its attribute (``max_eps``, ``max_disk``) or what its problem
    recorded (a structure's ``eps_<station>``, ``disk_<node>``; NaN when not recorded)."""
    if key in ("max_eps", "max_disk"):
        return float(getattr(point, key))
    return float(point.record.get(key, np.nan))


def _branch_lines(ax, branch, x_of, label, color, measure="max_disk", lw=1.4, zorder=2,
                  scale=1.0):  # fmt: skip
    """A continued branch against speed: stable solid, unstable dashed, special points marked
    (no legend entries when ``label`` is None)."""
    x = x_of(branch.omega)
    y = scale * np.array([_measured(q, measure) for q in branch.points], dtype=float)
    st = branch.stable
    seen = set()
    for a, b in runs_of(st):
        sl = slice(a, min(b + 1, x.size))
        kind = "stable" if st[a] else "unstable"
        lab = f"{label}, {kind}" if kind not in seen and label is not None else None
        seen.add(kind)
        ax.plot(x[sl], y[sl], ls="-" if st[a] else "--", color=color, lw=lw, label=lab,
                zorder=zorder)  # fmt: skip
    marks = []
    for bif in branch.bifurcations:
        ax.plot(x_of(np.array([bif.omega]))[0], scale * _measured(bif, measure), bif.marker,
                mfc="none", ms=9, mew=1.5, color=color, zorder=zorder + 2)  # fmt: skip
        marks.append(bif)
    return marks


#: The sweeps of the hysteresis figure: (part, colour, marker, label), drawn under the branches.
_SWEEPS = (("up", "tab:orange", "^", "run-up"), ("down", "tab:purple", "v", "run-down"))


def plot_hysteresis(result, ax=None, measure: str | None = None):
    """Run-up and run-down envelopes with the continued branches (a :class:`Hysteresis`).

    The sweeps (per-revolution envelopes: broad translucent bands in their own colours, with
    direction markers) lie under the branches (thin lines), so that both show where the run
    follows a branch; the loop where the sweeps differ is shaded, the simulated jumps are
    vertical lines, and the legend stands beside the axes.

    Parameters
    ----------
    result : Hysteresis
        The loop (:func:`liquidrotor.hysteresis`).
    ax : matplotlib Axes, optional
        Draw into it.
    measure : str, optional
        "disk" (default on the paper's rotor: disk radius / C) or "journal" (eccentricity;
        default on a structure: every film station's); on a structure also a station's tag or
        a disk's node (:meth:`Hysteresis.sweep_curves`).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(10.5, 5.2), layout="constrained")
    else:
        fig = ax.figure
    xlabel, ylabel, curves = result.sweep_curves(measure)
    keys = result.branch_keys(measure)
    x_of = (lambda f: np.asarray(f, dtype=float)) if "station" in result.run.dims else result.hz
    specials = []
    for br, label, color in ((result.forced, "periodic orbit (imbalance)", "C0"),
                             (result.whirl, "whirl cycle (balanced)", "C3")):  # fmt: skip
        for i, (key, k) in enumerate(keys if br is not None and br.points else ()):
            specials += _branch_lines(ax, br, x_of, label if i == 0 else None, color, key,
                                      lw=1.0, zorder=4, scale=k)  # fmt: skip
    for name, color, marker, lab in _SWEEPS:
        for k, (tag, f, v) in enumerate(curves[name]):
            ax.plot(f, v, lw=2.6, color=color, alpha=0.7, marker=marker, ms=5,
                    markevery=max(1, f.size // 25), zorder=3, ls=("-", "--", ":", "-.")[k % 4],
                    label=f"{lab}{tag} ({result.rate:g} Hz/s)")  # fmt: skip
    seen = set()
    for bif in specials:
        if bif.kind in seen:
            continue
        seen.add(bif.kind)
        ax.plot([], [], bif.marker, mfc="none", color="k", label=_long(bif.kind))
    loop = getattr(result, "loop", None)
    if loop is not None:
        ax.axvspan(loop.f_low, loop.f_high, color="0.5", alpha=0.12, lw=0, zorder=0,
                   label=f"loop: sweeps differ, {loop.f_low:.1f}-{loop.f_high:.1f} Hz")  # fmt: skip
    for f, style, lab in ((result.jump_up, "-.", "jump up (simulated)"),
                          (result.jump_down, ":", "jump down (simulated)")):  # fmt: skip
        if f is not None:
            ax.axvline(f, color="k", lw=0.9, ls=style, zorder=2, label=f"{lab}: {f:.1f} Hz")
    if result.jump_up is None and result.jump_down is None:
        ax.plot([], [], " ", label="no jump (envelope continuous)")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    ax.set_title(result.title, fontsize=10)
    return fig


def _long(kind: str) -> str:
    return {
        "NS": "NS (torus) point",
        "PD": "period doubling",
        "LP": "fold (lower jump speed of the whirl)",
        "wall": "journal at the wall",
    }.get(kind, kind)
