"""Figures of bearing characteristics: static load curves, attitude, pressure field."""

from __future__ import annotations

import numpy as np

from .style import subplots

__all__ = ["plot_bearing_characteristics"]


def plot_bearing_characteristics(curves: dict, field=None):
    """Static load curves (eps and attitude against Sommerfeld number), optional pressure field.

    Parameters
    ----------
    curves : dict
        name -> Dataset of ``liquidrotor.bearings.film_solver.static_characteristics``
        (``sommerfeld``, ``eps``, ``attitude`` in rad).
    field : object, optional
        A pressure field of ``liquidrotor.bearings.film_solver.solve_reynolds`` (``phi``,
        ``zbar``, ``pressure``), drawn in a third panel.

    Returns
    -------
    matplotlib.figure.Figure
    """
    n = 3 if field is not None else 2
    fig, axes = subplots(1, n, figsize=(4.8 * n, 4.2))
    for k, (name, ds) in enumerate(curves.items()):
        S = ds["sommerfeld"].values
        axes[0].semilogx(S, ds["eps"], label=name, color=f"C{k}")
        axes[1].semilogx(S, np.degrees(ds["attitude"]), label=name, color=f"C{k}")
    axes[0].set_ylabel(r"eccentricity $\varepsilon$ [-]")
    axes[1].set_ylabel("attitude angle [deg]")
    for a in axes[:2]:
        a.set_xlabel("Sommerfeld number S [-]")
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=8)
    if field is not None:
        im = axes[2].pcolormesh(np.degrees(field.phi), field.zbar, np.maximum(field.pressure, 0.0),
                                shading="nearest", cmap="viridis")  # fmt: skip
        axes[2].set_xlabel("phi [deg]")
        axes[2].set_ylabel("2 z / B [-]")
        fig.colorbar(im, ax=axes[2], label="Π = p C² / (η ω R²) [-] (positive part)")
    fig.tight_layout()
    return fig
