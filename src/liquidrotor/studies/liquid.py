"""The liquid from its physical data as files: fit, charts, rotor file, report.

:func:`liquid_outputs` is what ``liquidrotor liquid FILL.toml [ROTOR.toml] --out DIR`` writes;
:func:`stability_chart` computes the stability charts of the study (speed against filling
ratio or liquid mass ratio, continuous model against a ring fitted for every value).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

from ..analyses.liquid import (
    Structure,
    _dimensionless_fill,
    _threshold,
    continuum_stability,
    eigenvalues,
    ring_stability,
)
from ..analyses.ring_fit import RingFit, fit_ring
from ..bearings import RigidBearing
from ..io import save_rotor, write_netcdf
from ..model.continuum import liquid_model
from ..model.fill import LiquidFill
from ..model.parameters import Dimensional
from ..plots import plot_liquid_stability, save_figure

__all__ = ["default_speed_range", "liquid_outputs", "stability_chart"]


def default_speed_range(rotor: Dimensional, fill: LiquidFill) -> tuple[float, float]:
    """(f_min, f_max) in Hz around the liquid's instability: half to four times the critical
    speed of the completely filled rotor on rigid supports (Kollmann's critical speed)."""
    empty = rotor.variant("empty")
    f_K = math.sqrt(empty.k_D / (empty.m_D + fill.full_mass)) / (2.0 * math.pi)
    return 0.5 * f_K, 4.0 * f_K


def liquid_outputs(
    rotor: Dimensional,
    fill: LiquidFill,
    out: str | Path,
    *,
    f_min: float | None = None,
    f_max: float | None = None,
    variant: str = "speed_squared",
    stiffness_factors=(0.7, 1.0, 1.4),
    n: int = 80,
    min_growth: float = 1e-3,
    max_evaluations: int = 400,
) -> dict:
    """Fit the ring to the filling and write the chart, the scans, the ring rotor and a report.

    Files in ``out``: ``chart.png`` (speed against shaft-stiffness factor: continuum unstable
    region and the fitted ring's limit), ``stability.png`` (growth rate and whirl ratio of both
    models on the rotor's bearing and on rigid supports), ``continuum.nc`` (the continuum scan
    on the rotor's bearing), ``ring_rotor.toml`` (the filled rotor with the fitted ring) and
    ``report.md``.

    Returns
    -------
    dict
        ``fit`` (RingFit), ``scans`` ({(model, supports): ContinuumStability}) and ``files``.
    """
    out = Path(out)
    lo, hi = default_speed_range(rotor, fill)
    f_min = lo if f_min is None else f_min
    f_max = hi if f_max is None else f_max
    fit = fit_ring(
        rotor, fill, f_min, f_max, stiffness_factors=stiffness_factors, variant=variant,
        n=max(20, n // 2), min_growth=min_growth, max_evaluations=max_evaluations,
    )  # fmt: skip
    supports = {"rigid": rotor.replace(bearing=RigidBearing())}
    if rotor.bearing.has_film:
        supports["bearing"] = rotor
    scans = {}
    for name, r in supports.items():
        scans[("continuum", name)] = continuum_stability(
            r, fill, f_min, f_max, n=n, min_growth=min_growth
        )
        scans[("ring", name)] = ring_stability(
            r, fit.model, f_min, f_max, n=n, min_growth=min_growth
        )
    files = {
        "chart": out / "chart.png",
        "stability": out / "stability.png",
        "continuum": out / "continuum.nc",
        "ring_rotor": out / "ring_rotor.toml",
        "report": out / "report.md",
    }
    save_figure(fit.plot(), files["chart"])
    fig = None
    for k, (key, res) in enumerate(scans.items()):
        style = {"color": f"C{k}", "linestyle": "-" if key[0] == "continuum" else "--"}
        fig = plot_liquid_stability(res, axes=None if fig is None else fig.axes,
                                    label=f"{key[0]}, {key[1]}", style=style)  # fmt: skip
    save_figure(fig, files["stability"])
    main = scans[("continuum", "bearing" if "bearing" in supports else "rigid")]
    write_netcdf(main.to_dataset(), files["continuum"])
    note = f"ring fitted to {fill!r} by liquidrotor.fit_ring ({variant})"
    save_rotor(fit.filled, files["ring_rotor"], description=note)
    files["report"].write_text(_report(fit, scans))
    return {"fit": fit, "scans": scans, "files": files}


def _report(fit: RingFit, scans: dict) -> str:
    lines = [fit.report(), "## The rotor itself", "",
             "| model | supports | unstable bands [Hz] | status |",
             "|---|---|---|---|"]  # fmt: skip
    for (model, sup), res in scans.items():
        bands = ", ".join(f"{a:.1f}-{b:.1f}" for a, b in res.bands) or "stable"
        lines.append(f"| {model} | {sup} | {bands} | {res.status} {res.message} |")
    lines += [
        "",
        f"Bands count growth above {fit.min_growth:g} per radian of rotation. The continuous "
        "model is 2-D (a long cavity, no end walls) and neglects gravity and surface tension; "
        "bearings are linearised at the balanced rotor's static equilibrium at each speed.",
    ]
    return "\n".join(lines) + "\n"


def _varied(fill: LiquidFill, axis: str, v: float, m_D: float) -> LiquidFill:
    """The filling with delta_F = v (same liquid mass) or m_F = v m_D (same delta_F); the
    cavity's length follows at the same density and radius."""
    if axis == "filling_ratio":
        delta, mass = v, fill.mass
    elif axis == "mass_ratio":
        delta, mass = fill.filling_ratio, v * m_D
    else:
        raise ValueError(f"axis must be 'filling_ratio' or 'mass_ratio', got {axis!r}")
    length = mass / (fill.density * math.pi * fill.radius**2 * (1.0 - delta * delta))
    return LiquidFill(radius=fill.radius, length=length, filling_ratio=delta,
                      viscosity=fill.viscosity, density=fill.density,
                      rotor_radius=fill.rotor_radius)  # fmt: skip


def stability_chart(
    rotor: Dimensional,
    fill: LiquidFill,
    speeds_hz,
    axis: str,
    values,
    *,
    variant: str = "speed_squared",
    min_growth: float = 1e-3,
    fit_range: tuple[float, float] | None = None,
    max_evaluations: int = 200,
    fit_supports: str = "rigid",
) -> dict:
    """Unstable regions over (value, speed) of the continuum and of a ring fitted per value.

    Parameters
    ----------
    axis : {"filling_ratio", "mass_ratio"}
        The varied quantity: delta_F at the same liquid mass, or m_F / m_D at the same delta_F
        (the cavity's length follows at the same density and radius).
    values : sequence of float
    fit_range : (f_min, f_max), optional
        Speed range of each fit (default the chart's).
    fit_supports : {"rigid", "rotor"}
        Fit each ring on rigid supports (the liquid alone, as the paper does; default) or on
        the rotor's own bearing; the chart is computed on the rotor's bearing either way.

    Returns
    -------
    dict
        ``continuum``, ``ring`` (stability margins (len(values), len(speeds)): growth above the
        floor per radian, > 0 unstable), ``fits`` (the rings), ``residual`` (per value).
    """
    speeds = np.asarray(speeds_hz, dtype=float)
    fr = fit_range or (float(speeds[0]), float(speeds[-1]))
    cont = np.zeros((len(values), speeds.size))
    ring = np.zeros_like(cont)
    fits, res = [], []
    m_D = rotor.variant("empty").m_D
    for i, v in enumerate(values):
        f = _varied(fill, axis, v, m_D)
        fit = fit_ring(rotor, f, *fr, stiffness_factors=(1.0,), variant=variant, n=30,
                       supports=fit_supports, min_growth=min_growth,
                       max_evaluations=max_evaluations)  # fmt: skip
        fits.append(fit)
        res.append(fit.residual)
        fq = _dimensionless_fill(rotor, f)
        st = Structure.of(rotor, fq.mass)
        lm = liquid_model(fq, "auto", omega_bar=rotor.omega_bar(speeds[-1]))
        with threadpool_limits(1, "blas"):
            for j, hz in enumerate(speeds):
                w = rotor.omega_bar(hz)
                for arr, model in ((cont, lm), (ring, fit.model)):
                    lam = eigenvalues(st, model, w)
                    arr[i, j] = (lam[0].real - _threshold(lam, w, min_growth)) / w
    return {"continuum": cont, "ring": ring, "fits": fits, "residual": np.array(res)}
