"""Figures of parameter studies: the stability map of a sweep."""

from __future__ import annotations

import numpy as np

from .style import subplots

__all__ = ["plot_sweep_map"]


def plot_sweep_map(ds, var: str | None = None, x: str | None = None, y: str | None = None):
    """Stability map: a result over two swept parameters, a panel per variant, one colour scale.

    Parameters
    ----------
    ds : xarray.Dataset
        A sweep's result (:func:`liquidrotor.sweep`) over (variant, two parameters).
    var : str, optional
        The result drawn (default the first one).
    x, y : str, optional
        The parameters on the axes (default the sweep's second and first).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        If the result does not have two swept dimensions and x, y are not given.
    """
    var = var or next(v for v in ds.data_vars if v not in ("status", "error", "seconds"))
    params = [d for d in ds[var].dims if d != "variant"]
    if len(params) != 2 and (x is None or y is None):
        raise ValueError(f"a map needs two swept dimensions, {var} has {params}")
    x = x or params[1]
    y = y or params[0]
    nv = ds.sizes["variant"]
    fig, axes = subplots(1, nv, figsize=(4.6 * nv, 4.0), squeeze=False, sharey=True)
    data = ds[var].where(ds["status"] == 1)
    vmin, vmax = float(data.min()), float(data.max())
    for k, name in enumerate(ds["variant"].values):
        ax = axes[0, k]
        d = data.sel(variant=name).transpose(y, x)
        xv, yv = _shown(ds, x)[0], _shown(ds, y)[0]
        im = ax.pcolormesh(xv, yv, d.values, shading="nearest",
                           vmin=vmin, vmax=vmax, cmap="viridis")  # fmt: skip
        if np.isfinite(d.values).sum() > 3 and d.shape[0] > 1 and d.shape[1] > 1:
            ax.contour(xv, yv, d.values, colors="w", linewidths=0.6)
        failed = ds["status"].sel(variant=name).transpose(y, x).values == 2
        if failed.any():
            yy, xx = np.nonzero(failed)
            ax.plot(xv[xx], yv[yy], "rx", ms=5, label="failed point")
            ax.legend(fontsize=7, loc="upper right")
        ax.set_title(ds.attrs.get("analysis", "") if name == "structure" else str(name))
        ax.set_xlabel(_label(ds, x))
        if k == 0:
            ax.set_ylabel(_label(ds, y))
        for axis, name_ in (("x", x), ("y", y)):
            v = _shown(ds, name_)[0]
            if v.size > 2 and np.all(v > 0) and v.max() / v.min() > 5:
                getattr(ax, f"set_{axis}scale")("log")
    fig.colorbar(im, ax=axes[0].tolist(), label=_label(ds, var))
    return fig


#: Small lengths shown as engineers read them (a clearance in um, a diameter in mm).
_LENGTHS = ((1e-2, 1e6, "µm"), (1.0, 1e3, "mm"))


def _shown(ds, name: str) -> tuple[np.ndarray, str]:
    """A variable's values and unit as drawn: lengths in m below 1 cm in um, below 1 m in mm."""
    v = np.asarray(ds[name].values)
    unit = ds[name].attrs.get("units", "1") if name in ds.variables else "1"
    if unit == "m" and v.size and np.all(np.isfinite(v)):
        top = float(np.max(np.abs(v)))
        for limit, factor, shown in _LENGTHS:
            if top < limit:
                return v * factor, shown
    return v, unit


def _label(ds, name: str) -> str:
    """A variable's name with its unit as drawn ("[-]" for Table 1's groups)."""
    unit = _shown(ds, name)[1]
    return f"{name} [{'-' if unit in ('1', '') else unit}]"
