"""A drawing of a rotor's structure: shaft sections, disks, bearings, film stations, supports,
liquid fillings.

The shaft is drawn in its axial section (z along the axis, radius across): each element as a
rectangle (a trapezoid for a conical one) between its inner and outer radius, layers on top of
each other; disks as tall bars whose height grows with the cube root of their mass (a rigid disk
carries no diameter); point masses as dots; linear bearings as springs (triangles to the
ground), film stations as journals in a housing, supports as blocks under their bearings, and
liquid fillings (continuous or rings) as hatched bands inside their disk, the continuum as wide
as its cavity's length.
"""

from __future__ import annotations

import numpy as np

from .assembly import Structure

__all__ = ["draw"]


def draw(structure: Structure, title: str | None = None):
    """Draw the rotor in its axial section.

    Parameters
    ----------
    structure : Structure
        The rotor.
    title : str, optional
        The figure's title.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ParameterError
        For a planar structure or lumped springs and dampers: not drawn yet.

    Examples
    --------
    >>> from liquidrotor.structure import Structure, ShaftElement, Disk, BearingElement, draw
    >>> s = Structure({"a": 0.0, "b": 0.5, "c": 1.0},
    ...               [ShaftElement("a", "b", d_out=0.05), ShaftElement("b", "c", d_out=0.05)],
    ...               disks=[Disk("b", m=20.0, Id=0.1, Ip=0.2)],
    ...               bearings=[BearingElement("a", kxx=1e6), BearingElement("c", kxx=1e6)])
    >>> type(draw(s)).__name__
    'Figure'
    """
    from matplotlib.patches import Circle, Polygon, Rectangle

    from ..plots.style import subplots

    structure._refuse_lumped("draw", allow=("rings",))
    z = structure.positions
    length = max(z.values()) - min(z.values())
    rmax = max(max(e.d_out, e.d_out_right) for e in structure.shaft) / 2.0
    fig, ax = subplots(figsize=(8.0, 3.2), layout="constrained")
    for e in structure.shaft:
        z0, z1 = z[e.left], z[e.right]
        for sgn in (1.0, -1.0):
            ax.add_patch(Polygon([(z0, sgn * e.d_in / 2), (z1, sgn * e.d_in_right / 2),
                                  (z1, sgn * e.d_out_right / 2), (z0, sgn * e.d_out / 2)],
                                 closed=True, fc="0.75", ec="0.25", lw=0.6))  # fmt: skip
    mref = max([d.m for d in structure.disks] + [1e-300])
    top = 1.3 * rmax
    for d in structure.disks:
        h = rmax * (1.2 + 2.0 * (d.m / mref) ** (1 / 3))
        top = max(top, h)
        w = 0.015 * length
        ax.add_patch(Rectangle((z[d.node] - w / 2, -h), w, 2 * h, fc="C0", ec="k", lw=0.6))
        ax.annotate(d.tag, (z[d.node], h), ha="center", va="bottom", fontsize=7)
    for p in structure.point_masses:
        ax.plot([z[p.node]], [0.0], "o", color="C1", ms=6)
    _fillings(ax, structure, z, length, rmax)
    base = -top * 1.2
    for b in (*structure.bearings, *structure.films):
        zb = z[b.node]
        w = 0.02 * length
        ybot = -rmax
        if b.link is not None:
            ax.add_patch(Rectangle((zb - 1.5 * w, base - 0.5 * rmax), 3 * w, 0.5 * rmax,
                                   fc="C2", ec="k", lw=0.6))  # fmt: skip
            ax.annotate(b.link, (zb, base - 0.55 * rmax), ha="center", va="top", fontsize=7)
        if hasattr(b, "model"):  # film station: a housing with the journal
            ax.add_patch(Rectangle((zb - w, -rmax * 1.35), 2 * w, 0.35 * rmax, fc="C3",
                                   ec="k", lw=0.6))  # fmt: skip
            ax.add_patch(Rectangle((zb - w, rmax), 2 * w, 0.35 * rmax, fc="C3", ec="k", lw=0.6))
            ax.add_patch(Circle((zb, -rmax * 1.6), 0.12 * rmax, fc="w", ec="C3"))
            ybot = -rmax * 1.35
        zz = np.linspace(ybot, base, 9)
        ax.plot(zb + w * 0.6 * np.array([0, 1, -1, 1, -1, 1, -1, 1, 0]), zz, color="k", lw=0.7)
        ax.add_patch(Polygon([(zb, base), (zb - w, base - 0.3 * rmax), (zb + w, base - 0.3 * rmax)],
                             closed=True, fc="w" if b.link else "0.4", ec="k", lw=0.6))
        ax.annotate(b.tag, (zb, -rmax * 1.9), ha="left", va="top", fontsize=6, rotation=0,
                    xytext=(3, 0), textcoords="offset points")  # fmt: skip
    ax.axhline(0.0, color="0.5", lw=0.5, ls="-.")
    ax.set_xlim(min(z.values()) - 0.05 * length, max(z.values()) + 0.05 * length)
    ax.set_ylim(base - rmax, top * 1.25)
    ax.set_xlabel("z [m]")
    ax.set_ylabel("radius [m] (disks and bearings not to scale)")
    n_st = len(structure.bearings) + len(structure.films)
    ax.set_title(title or f"{len(structure.shaft)} shaft elements, {len(structure.disks)} disks, "
                 f"{n_st} bearing stations ({len(structure.films)} film), "
                 f"{len(structure.supports)} supports", fontsize=9)  # fmt: skip
    return fig


def _fillings(ax, structure: Structure, z: dict, length: float, rmax: float) -> None:
    """Hatched bands inside the disks for the liquids (continuum as long as its cavity)."""
    from matplotlib.patches import Rectangle

    mref = max([d.m for d in structure.disks] + [1e-300])
    height = {d.node: rmax * (1.2 + 2.0 * (d.m / mref) ** (1 / 3)) for d in structure.disks}
    items = [(f.node, min(f.length, 0.2 * length), f.name) for f in structure.liquids]
    items += [(r.node, 0.03 * length, r.name) for r in structure.rings]
    for node, width, label in items:
        h = height.get(node, 1.5 * rmax)
        for lo in (0.35 * h, -0.75 * h):
            ax.add_patch(Rectangle((z[node] - width / 2, lo), width, 0.4 * h, fc="C9",
                                   alpha=0.5, hatch="////", ec="C9", lw=0.6))  # fmt: skip
        ax.annotate(label, (z[node], -0.8 * h), ha="center", va="top", fontsize=6, color="C9")
