"""
Bearing models and the B/D study
================================

The paper uses the short-bearing closed form (eqs. 6-8). The package has four film models
behind one interface (:class:`liquidrotor.BearingModel`): the short bearing, the
finite-length bearing of Reynolds' eq. (5b) with Gümbel's or Swift-Stieber's cavitation
condition (fast tables), a linear bearing with constant K and D, and a rigid support.
Every analysis takes the rotor's ``bearing``.

The study :doc:`/studies/bearing_length` asks whether the short-bearing results hold for
B/D = 0.25, 0.5 and 1 (continuation and run-ups, about six minutes). This tutorial does its
cheap part: the static load curves and the **balanced rotor's onset of oil whirl** for each
width, with the finite bearing on a **coarse table** (``n_phi=36, n_z=7, n_eps=16``; the
default table is 72 x 15 x 48). Tables are built once per geometry and cached in
``~/.cache/liquidrotor``.
"""

# %%
# Static load curves
# ------------------
# Eccentricity against the classical Sommerfeld number from the direct finite-volume solution
# of eq. (5b) (a coarse 48 x 9 grid here) and from the short-bearing closed form.
import warnings

import liquidrotor as lr
from liquidrotor.bearings.film_solver import solve_reynolds, static_characteristics
from liquidrotor.plots import plot_bearing_characteristics

short = static_characteristics(1.0, model="short")
finite = static_characteristics(1.0, model="finite", n_phi=48, n_z=9)
field = solve_reynolds(0.6, 0.0, 0.0, 0.0, B_over_R=1.0, n_phi=48, n_z=9)
fig_static = plot_bearing_characteristics(
    {"short (closed form)": short, "finite length": finite}, field
)

# %%
# The same rotor on each model
# ----------------------------
# A model is a parameter of the rotor: ``p.replace(bearing=...)``. A linear bearing without
# cross-coupling is stable at every speed; a rigid one pins the journals (the fixed-bearing
# rotor).
p = lr.presets.paper()
pl = p.replace(bearing=lr.LinearBearing(K=[[4e7, 0.0], [0.0, 3e7]], D=[[3e3, 0.0], [0.0, 3e3]]))
print(lr.balanced_stability(pl.variant("empty"), 0.5, 10.0).status)
coarse_1 = lr.FiniteBearing(B_over_R=1.0, n_phi=36, n_z=7, n_eps=16)
print(lr.bearing_force(coarse_1, 0.5, 0.0, 0.1, 0.0))  # force in the short bearing's units

# %%
# Onset of oil whirl for B/D = 0.25, 0.5 and 1
# --------------------------------------------
# As in the study, the width is B = (B/D) 2 R_B and the viscosity is scaled so that Table 1's
# sigma stays that of the default rotor: the short bearing then gives the same answer for
# every width, and the finite bearing shows what the short-bearing assumption leaves out.


def rotor(ratio: float, bearing) -> lr.Dimensional:
    B = ratio * 2.0 * p.R_B
    return p.replace(B_B=B, eta_B=p.eta_B * (p.B_B / B) ** 3, bearing=bearing)


# B/D = 1 is outside the short-bearing assumption (B_B < R_B): the rotor warns, we know
warnings.simplefilter("ignore", lr.ShortBearingWarning)


coarse = lr.FiniteBearing(n_phi=36, n_z=7, n_eps=16)
results = {}
for ratio in (0.25, 0.5, 1.0):
    for name, model in (("short", lr.ShortBearing()), ("finite", coarse)):
        st = lr.balanced_stability(rotor(ratio, model).variant("empty"), 1.0, 8.0, n=40)
        results[(ratio, name)] = st
        print(f"B/D = {ratio:4}  {name:6}  onset omega_bar {st.omega:.3f}  "
              f"whirl ratio {st.whirl_ratio:.3f}")

# %%
# The narrower the bearing, the closer the two models: at B/D = 0.25 (the default rotor) the
# finite-length film moves the onset down by about 1 %, at B/D = 1 by about 7 % (on this
# coarse table; the study's continuation and run-ups show the same trend, larger).
from matplotlib.figure import Figure

fig_onset = Figure(figsize=(6, 3.5), layout="constrained")
ax = fig_onset.add_subplot()
for name, marker in (("short", "o"), ("finite", "s")):
    ratios = (0.25, 0.5, 1.0)
    ax.plot(ratios, [results[(r, name)].omega for r in ratios], marker=marker, label=name)
ax.set(xlabel="B/D", ylabel="onset of oil whirl, omega_bar",
       title="Balanced empty rotor, same sigma for every width")  # fmt: skip
_ = ax.legend()
