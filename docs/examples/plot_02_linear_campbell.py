"""
Linear analysis and the Campbell diagram
========================================

The rotor linearised at its static equilibrium: fixed-bearing eigenfrequencies, the onset of
oil whirl of the balanced rotor, bearing coefficients, and the damped natural frequencies of
every mode against speed with their log decrement (the Campbell diagram). These are cheap
(eigenvalues of a 12 x 12 matrix per speed); the tutorial uses 40 speeds where the README
uses 60.
"""

# %%
# Fixed-bearing eigenfrequencies and the onset of oil whirl
# ---------------------------------------------------------
# Speeds are omega_bar = omega sqrt(C/g) unless given as pint quantities (``lr.Q_``).
import numpy as np

import liquidrotor as lr

p = lr.presets.paper()
print(lr.fixed_bearing_frequencies(p))  # omega_bar, journals held: the paper's 3.37, 17.58
st = lr.balanced_stability(p.variant("empty"), 0.5, 10.0)
print(st.omega, st.whirl_ratio, st.status)  # onset of oil whirl, whirl ratio ~ 1/2
print(st.message)
fig_stability = st.plot(units="SI")

# %%
# Equilibrium and bearing coefficients
# ------------------------------------
# The journal's static position (eccentricity, attitude angle) and the linearised film's
# stiffness and damping matrices in N/m and N s/m at omega_bar 3.
eq = lr.equilibrium(p, 3.0)
print(eq.eps, np.degrees(eq.gamma), eq.S_m)
bc = lr.bearing_coefficients(p, 3.0)
print(np.array2string(bc.K, precision=3), np.array2string(bc.D, precision=3), sep="\n")

# %%
# Campbell diagram
# ----------------
# Damped natural frequencies of every mode against speed, with the whirl direction (forward:
# with the rotor) and the log decrement; a mode that grows is marked unstable, and the stability
# margin at one speed is the least damped mode there.
cd = lr.campbell(p.variant("empty"), lr.Q_(np.linspace(100.0, 1300.0, 40), "Hz"))
print(cd.status, "-", cd.message)
m = lr.stability_margin(p.variant("empty"), lr.Q_(400.0, "Hz"), threshold=0.1)
print(m.message)
fig_campbell = cd.plot(units="SI", speed=m.omega_bar, threshold=0.1)
