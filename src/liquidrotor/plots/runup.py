"""Figures of run-ups: envelopes (fig. 2), orbits (fig. 3), spectrograms.

Variants by colour (:mod:`.style`); envelopes draw the per-revolution maximum (solid) and
minimum (thin) radius; a run that stopped early (contact, step-size collapse, interrupted)
ends in a red X with the reason. ``units="SI"`` draws Hz and um, ``"dimensionless"`` omega_bar
and clearances (with Hz on a secondary axis).
"""

from __future__ import annotations

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from .style import convention_legend, mark_truncation, runs_of, scales_of, style_of, subplots

__all__ = ["plot_envelopes", "plot_orbits", "plot_spectrogram"]


def _first_attrs(runs: dict) -> dict:
    return dict(next(iter(runs.values())).attrs)


def plot_envelopes(runs: dict, axes=None, units="dimensionless"):
    """Fig. 2: per-revolution max and min radius of disk (left) and journal (right).

    Parameters
    ----------
    runs : dict
        name (variant) -> run-up Dataset (:func:`liquidrotor.runup`).
    axes : pair of matplotlib Axes, optional
        Draw into them.
    units : "dimensionless", "SI" or Scales
        omega_bar and clearances, or Hz and um.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if axes is None:
        fig, axes = subplots(1, 2, figsize=(11, 4.4))
    else:
        fig = axes[0].figure
    sc = scales_of(_first_attrs(runs), units)
    truncated = contact = False
    for k, (name, ds) in enumerate(runs.items()):
        c = style_of(name, k)["color"]
        w = sc.speed(ds["rev_omega_bar"].values)
        contact |= _shade_contact(axes, w, ds, c)
        for a, part in zip(axes, ("disk", "journal"), strict=True):
            hi, lo = sc.length(ds[f"{part}_max"].values), sc.length(ds[f"{part}_min"].values)
            a.plot(w, hi, lw=1.0, color=c, label=name)
            a.plot(w, lo, lw=0.5, color=c, alpha=0.7, label="_nolegend_")
            if w.size and ds.attrs.get("status", "completed") != "completed":
                mark_truncation(a, w[-1], hi[-1], ds.attrs["status"], ds.attrs.get("message", ""),
                                label=name)
                truncated = True
    axes[0].set_ylabel(sc.length_label("disk radius |x_D|"))
    axes[1].set_ylabel(sc.length_label("journal radius |x_B|"))
    axes[1].axhline(float(sc.length(1.0)), color="k", lw=0.6, ls="-.")
    for a in axes:
        a.set_xlabel(sc.speed_label())
        a.grid(alpha=0.3)
        extra = [h for h in a.get_lines() if not h.get_label().startswith("_")]
        extra += [Line2D([], [], color="0.3", lw=1.0, label="max per revolution"),
                  Line2D([], [], color="0.3", lw=0.5, label="min per revolution")]  # fmt: skip
        if a is axes[1]:
            extra.append(Line2D([], [], color="k", lw=0.6, ls="-.", label="bearing wall (1 C)"))
        if contact:
            extra.append(Patch(color="0.5", alpha=0.25, label="in contact with the wall"))
        convention_legend(a, ("end",) if truncated else (), (), extra=extra)
    if not sc.is_si:
        top = ax_top_hz(axes[0], runs)
        if top is not None:
            top.set_xlabel("f_D [Hz]")
    elif sc.speed_unit == "Hz":
        top = ax_top_hz(axes[0], runs, omega_bar=True)
        if top is not None:
            top.set_xlabel("ω̄ [-]")
    fig.tight_layout()
    return fig


def _shade_contact(axes, w, ds, colour) -> bool:
    """Shade the speeds at which the journal touched the wall (revolutions with contact)."""
    if "rev_contact" not in ds or w.size == 0:
        return False
    touching = ds["rev_contact"].values > 0
    for i, j in runs_of(touching):
        if touching[i]:
            for a in axes:
                a.axvspan(w[i], w[min(j, w.size - 1)], color=colour, alpha=0.12, lw=0)
    return bool(touching.any())


def ax_top_hz(ax, runs, omega_bar=False):
    """A secondary x axis in Hz (or in omega_bar over Hz) when the runs carry the clearance."""
    ds = next(iter(runs.values()))
    C, g = ds.attrs.get("rotor_C"), ds.attrs.get("rotor_g")
    if not C or not g:
        return None
    k = 2 * np.pi * np.sqrt(C / g)
    k = 1.0 / k if omega_bar else k
    return ax.secondary_xaxis("top", functions=(lambda w: w / k, lambda f: f * k))


def plot_orbits(runs: dict, units="dimensionless"):
    """Fig. 3: disk orbits at each recorded speed, one panel per speed (x down).

    A panel names the variants without an orbit there: those that had stopped before that
    speed (a truncated run), and any other that recorded none.

    Parameters
    ----------
    runs : dict
        name (variant) -> run-up Dataset with orbit snapshots.
    units : "dimensionless", "SI" or Scales
        Clearances or um.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        If none of the run-ups recorded an orbit snapshot.
    """
    speeds = sorted(
        {float(w) for ds in runs.values() if "snapshot" in ds.coords for w in ds["snapshot"].values}
    )
    if not speeds:
        raise ValueError("no orbit snapshots recorded in these run-ups")
    sc = scales_of(_first_attrs(runs), units)
    fig, axes = subplots(1, len(speeds), figsize=(5.0 * len(speeds), 4.8), squeeze=False)
    for j, w in enumerate(speeds):
        ax = axes[0, j]
        stopped, missing = [], []
        for k, (name, ds) in enumerate(runs.items()):
            if "snapshot" not in ds.coords or w not in ds["snapshot"].values:
                final = ds.attrs.get("omega_bar_final", np.inf)
                early = ds.attrs.get("status", "completed") != "completed" and final < w
                (stopped if early else missing).append(name.replace("_", " "))
                continue
            o = ds.sel(snapshot=w)
            ax.plot(sc.length(o["snap_y_D_bar"]), sc.length(o["snap_x_D_bar"]), lw=1.0,
                    label=name, **style_of(name, k))  # fmt: skip
        also = f" (ω̄ = {w:.3g})" if sc.speed_unit != "omega_bar" else ""
        ax.set_title(f"disk orbit at {sc.speed_text(w)}{also}", fontsize=9)
        ax.set_xlabel(sc.length_label("y_D"))
        ax.set_ylabel(sc.length_label("x_D (down)"))
        ax.invert_yaxis()
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        absent = [f"{', '.join(v)}: {why}" for v, why in
                  ((stopped, "stopped before this speed"), (missing, "no snapshot here")) if v]
        if absent:
            ax.text(0.02, 0.02, "\n".join(absent), transform=ax.transAxes, fontsize=7.5,
                    color="0.2", va="bottom", ha="left",
                    bbox={"boxstyle": "round", "fc": "white", "ec": "0.6", "alpha": 0.9})
    fig.tight_layout()
    return fig


def plot_spectrogram(da, ax=None, orders=(0.5, 1.0)):
    """Frequency content against rotor speed (dB re 1 unit of the series), with order lines.

    Parameters
    ----------
    da : xarray.DataArray
        A spectrogram (:func:`liquidrotor.postprocess.spectrogram`).
    ax : matplotlib Axes, optional
        Draw into it.
    orders : tuple of float
        Order lines (multiples of the rotor speed).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        fig, ax = subplots(figsize=(7, 4.5))
    else:
        fig = ax.figure
    amp = np.asarray(da.values)
    floor = max(amp.max() * 1e-5, 1e-300)
    im = ax.pcolormesh(
        da["f_D"].values, da["frequency"].values, 20 * np.log10(np.maximum(amp, floor)),
        shading="nearest", cmap="magma",
    )  # fmt: skip
    fmax = float(da["f_D"].max())
    for o in orders:
        ax.plot(da["f_D"], o * da["f_D"], "w:", lw=0.8)
        ax.text(fmax, o * fmax, f" {o:g}x", color="k", va="center", fontsize=8)
    ax.set_ylim(0, min(float(da["frequency"].max()), 1.2 * fmax))
    ax.set_xlabel("rotor speed f_D [Hz]")
    ax.set_ylabel("vibration frequency [Hz]")
    unit = da.attrs.get("units", "")
    ref = da.attrs.get("dB_reference", f"1 {unit}")
    variant = da.attrs.get("variant", "")
    ax.set_title(f"spectrogram of {variant} (Hann window, amplitude spectrum)", fontsize=9)
    fig.colorbar(im, ax=ax, label=f"{da.name} [dB re {ref}]")
    return fig
