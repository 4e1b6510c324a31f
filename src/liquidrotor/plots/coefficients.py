"""Bearing coefficient figure: stiffness and damping entries against speed."""

from __future__ import annotations

from .style import scales_of, subplots

__all__ = ["plot_coefficients"]

_ENTRIES = {(0, 0): ("xx", "C0"), (0, 1): ("xy", "C1"), (1, 0): ("yx", "C2"), (1, 1): ("yy", "C3")}


def plot_coefficients(table, units="SI", axes=None, label=None, ls="-"):
    """K (left) and D (right), the four entries each (colour per entry), against speed.

    Parameters
    ----------
    table : CoefficientTable
        The table (:func:`liquidrotor.coefficient_table`).
    units : "SI", "dimensionless" or Scales
        "SI" draws N/m and N s/m against Hz (a Dimensional rotor), "dimensionless" K C/W and
        D C omega/W against omega_bar.
    axes : pair of matplotlib Axes, optional
        Draw into them (several models on one figure).
    label : str, optional
        Prefix of the legend entries.
    ls : str, optional
        Line style.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if axes is None:
        fig, axes = subplots(1, 2, figsize=(11, 4.2))
    else:
        fig = axes[0].figure
    sc = scales_of(table.attrs, units)
    si = sc.is_si and table.K is not None
    K, D = (table.K, table.D) if si else (table.K_bar, table.D_bar)
    x = sc.speed(table.omega_bar)
    for (i, j), (name, color) in _ENTRIES.items():
        tag = f"{label}: " if label else ""
        axes[0].plot(x, K[:, i, j], ls=ls, color=color, label=f"{tag}K_{name}")
        axes[1].plot(x, D[:, i, j], ls=ls, color=color, label=f"{tag}D_{name}")
    axes[0].set_ylabel("stiffness K [N/m]" if si else "K C / W [-]")
    axes[1].set_ylabel("damping D [N s/m]" if si else "D C ω / W [-]")
    for a in axes:
        a.set_xlabel(sc.speed_label())
        a.axhline(0.0, color="k", lw=0.5)
        a.grid(alpha=0.3)
        a.legend(fontsize=7, ncol=2)
        a.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))
    fig.suptitle(f"{table.attrs.get('bearing', '')} bearing: F = F0 - K dx - D dx' "
                 "(x down, y horizontal, rotation x -> y)", fontsize=9)  # fmt: skip
    fig.tight_layout()
    return fig
