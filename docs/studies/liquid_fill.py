"""Study: the liquid from its physical data, continuous model against fitted ring.

Set-up. The default rotor (``lr.presets.paper()``: C = 10 um, half-disk 1 kg, short journal
bearings) gets a physical filling instead of the preset's ring: a cavity of radius a = 50 mm
(the preset's R_R), filling ratio delta_F = 0.8 (R_F = 40 mm as in the preset), water
(rho = 998 kg/m^3, eta = 1 mPa s) of mass 0.7515 kg in the modelled half (the preset's ring
mass; the cavity length follows). Computed:

1. charts speed x filling ratio (same liquid mass) and speed x liquid mass ratio m_F/m_D (same
   delta_F), on rigid supports and on the journal bearings: the continuous (viscous) model's
   unstable region against a ring (speed-squared spring) fitted for every value on rigid
   supports (the liquid alone, as the paper fits it);
2. the spring variants: the paper's constant spring against k_R = k_R2 omega^2, fitted on
   rigid supports over the shaft-stiffness factors 0.7, 1, 1.4 (residual and mismatch);
3. the paper's claims, linear counterpart: balanced-rotor onset speed of the empty, filled
   (fitted ring) and equivalent-mass rotors on the journal bearings, and its slope against the
   load parameter sigma (fig. 4 right), for the preset's ring and for the fitted ring.

Growth below 1e-3 per radian of rotation counts as stable throughout (see docs/model.md).

Run:  python docs/studies/liquid_fill.py   (about 10 minutes on 2 cores)
Writes docs/figures/liquid_*.png and docs/studies/liquid_fill.md.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path

import numpy as np

import liquidrotor as lr
from liquidrotor.plots import plot_stability_chart, save_figure
from liquidrotor.studies.liquid import stability_chart

HERE = Path(__file__).resolve().parent
FIG = HERE.parent / "figures"
MIN_GROWTH = 1e-3
log = logging.getLogger("liquid_fill")


def the_fill() -> lr.LiquidFill:
    mass, rho, a, d = 0.7515, 998.0, 0.05, 0.8
    length = mass / (rho * np.pi * a * a * (1 - d * d))
    return lr.LiquidFill(radius=a, length=length, filling_ratio=d, viscosity=1e-3, density=rho)


def charts(rotor, fill, lines, lines_low):
    speeds = np.linspace(150.0, 1800.0, 56)  # speeds[1] = 180 Hz
    for sup, r in (("rigid", rotor.replace(bearing=lr.RigidBearing())), ("bearings", rotor)):
        for axis, values, label in (
            ("filling_ratio", np.linspace(0.3, 0.95, 14), "filling ratio delta_F"),
            ("mass_ratio", np.linspace(0.15, 1.2, 12), "liquid mass ratio m_F / m_D"),
        ):
            t = time.perf_counter()
            ch = stability_chart(r, fill, speeds, axis, values, min_growth=MIN_GROWTH,
                                 max_evaluations=400)  # rings fitted on rigid supports
            fig = plot_stability_chart(
                speeds, values, ch["continuum"], ch["ring"], "speed [Hz]", label,
                title=f"{sup}: continuous model vs ring fitted per value (on rigid supports)",
            )  # fmt: skip
            low = ch["continuum"][:, 1]  # margin at the second speed, per radian
            lines_low.append(f"| {sup} | {axis} | {np.min(low):.4f} - {np.max(low):.4f} |")
            name = f"liquid_{axis}_{sup}.png"
            save_figure(fig, FIG / name)
            agree = np.mean((ch["continuum"] > 0) == (ch["ring"] > 0))
            lines.append(
                f"| {sup} | {axis} | {agree * 100:.1f} % | {np.median(ch['residual']):.3f} | "
                f"{np.max(ch['residual']):.3f} | {time.perf_counter() - t:.0f} s |"
            )
            log.info(lines[-1])


def variants(rotor, fill, lines):
    for variant in ("constant", "speed_squared"):
        for factors in ((1.0,), (0.7, 1.0, 1.4)):
            fit = lr.fit_ring(rotor, fill, 200.0, 1600.0, stiffness_factors=factors,
                              variant=variant, min_growth=MIN_GROWTH)  # fmt: skip
            bands = "; ".join(
                f"x{p['factor']:g}: "
                + ", ".join(f"{a:.0f}-{b:.0f}" for a, b in p["continuum"])
                + " / "
                + (", ".join(f"{a:.0f}-{b:.0f}" for a, b in p["ring"]) or "stable")
                for p in fit.points
            )
            lines.append(
                f"| {variant} | {', '.join(f'{f:g}' for f in factors)} | {fit.residual:.4f} | "
                f"{fit.mismatch:.4f} | {fit.evaluations} | {fit.wall_time:.1f} s | {bands} |"
            )
            log.info(lines[-1])
            if variant == "speed_squared" and len(factors) == 3:
                save_figure(fit.plot(), FIG / "liquid_fit_chart.png")
                best = fit
    return best


def onsets(rotor, fit, lines):
    """Balanced-rotor onset (linear) of the three variants and d(onset)/d(sigma)."""
    for ring_name, filled in (("preset ring", rotor), ("fitted ring", fit.filled)):
        for v in ("empty", "filled", "equivalent_mass"):
            q = filled.variant(v).to_dimensionless()
            vals = []
            for s in (0.8, 1.0, 1.25):
                st = lr.balanced_stability(q.replace(sigma=q.sigma * s), 0.5, 10.0, n=80)
                vals.append(st.omega)
            slope = (vals[2] - vals[0]) / (q.sigma * (1.25 - 0.8))
            lines.append(
                f"| {ring_name} | {v} | {vals[1]:.3f} | {filled.variant(v).hz(vals[1]):.0f} | "
                f"{slope:+.3f} |"
            )
            log.info(lines[-1])


def main() -> None:
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    rotor = lr.presets.paper()
    fill = the_fill()
    out = ["# Tables of the liquid-fill study", "",
           "Generated by `docs/studies/liquid_fill.py` (set-up in its docstring).", ""]  # fmt: skip
    lines = ["| supports | axis | chart cells agreeing | median residual | max residual | time |",
             "|---|---|---|---|---|---|"]  # fmt: skip
    lines_low = [f"| supports | axis | continuum growth above the floor at {180.0:.0f} Hz, "
                 "per radian (min - max over the values) |", "|---|---|---|"]  # fmt: skip
    charts(rotor, fill, lines, lines_low)
    vlines = ["| spring | k_D factors | residual | mismatch | evaluations | time | bands "
              "continuum / ring [Hz] |", "|---|---|---|---|---|---|---|"]  # fmt: skip
    fit = variants(rotor, fill, vlines)
    olines = ["| ring | variant | onset omega_bar (sigma x1) | onset Hz | d onset / d sigma |",
              "|---|---|---|---|---|"]  # fmt: skip
    onsets(rotor, fit, olines)
    text = "\n".join(
        [*out, "## Charts", "", *lines, "", *lines_low, "",
         "## Spring variants (rigid supports)", "", *vlines, "",
         "## Onset of the balanced rotor on the journal bearings", "", *olines]
    )  # fmt: skip
    (HERE / "liquid_fill_tables.md").write_text(text + "\n")
    log.info(text)


if __name__ == "__main__":
    main()
