"""
Calibration against reported numbers
====================================

``calibrate`` adjusts free rotor parameters within bounds so that named quantities (the same
registry as the sweeps: ``fixed_frequency``, ``onset``, ``whirl_ratio``,
``first_bifurcation``) of chosen variants meet target values, by bounded least squares, and
reports honestly what it could not meet.

Here the ring's mass and spring are fitted to the paper's four fixed-bearing eigenfrequencies
(empty 4.52, filled 3.37 and 17.58, equivalent mass 3.41), as the default rotor was
reconstructed (:doc:`/reproduction`). These quantities are eigenvalues of small undamped
problems, so the full calibration runs in about a second; nothing is shortened.
"""

# %%
# Targets and free parameters
# ---------------------------
import liquidrotor as lr
from liquidrotor import Target, calibrate

targets = [
    Target("fixed_frequency", 4.52, "empty"),
    Target("fixed_frequency", 3.37, "filled", options={"index": 0}),
    Target("fixed_frequency", 17.58, "filled", options={"index": 1}),
    Target("fixed_frequency", 3.41, "equivalent_mass"),
]
res = calibrate(lr.presets.paper(), {"m_R": (0.3, 1.5), "k_R": (1e7, 1e9)}, targets)

# %%
# The result
# ----------
# The report lists every target with what was achieved: the four printed values cannot all
# be met (the paper's rounding; the best joint fit misses each by at most 0.0054).
print(res.report())
print(res.success, "-", res.message)
print(res.parameters)

# %%
# The calibrated rotor
# --------------------
# ``res.rotor`` is the rotor with the fitted parameters, ready for every analysis.
print(lr.fixed_bearing_frequencies(res.rotor))
fig_stability = lr.balanced_stability(res.rotor, 0.5, 10.0, n=60).plot(units="SI")
