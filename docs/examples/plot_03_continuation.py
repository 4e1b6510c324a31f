"""
Periodic solutions, continuation and fig. 4
===========================================

The imbalance forces a periodic orbit at every speed. Shooting finds it with its Floquet
multipliers; pseudo-arclength continuation follows it over the speed and detects and locates
where it loses stability: Neimark-Sacker (NS), period-doubling (PD) and fold (LP) points,
each with its normal-form coefficient (sub- or supercritical). Continuing such a point in a
second parameter gives the curves of fig. 4 (right).

The paper continues omega_bar from 2 to 7 for all three variants. Here the **filled rotor is
continued over omega_bar 2.0 to 2.6**, which contains its first bifurcation (2.33), and its
curve in (omega_bar, sigma) is followed for **sigma within 10 %** of the rotor's value. The
full figure: ``liquidrotor bifurcation --out DIR`` and ``liquidrotor ns-curve --out DIR``.
The first call compiles the shooting flow (about 10 s, once per installation).
"""

# %%
# One periodic orbit
# ------------------
# Shooting in tau = omega t over one forcing period; ``stable`` when every multiplier lies
# inside the unit circle.
import numpy as np

import liquidrotor as lr

p = lr.presets.paper()
q = p.to_dimensionless()
orb = lr.find_periodic_orbit(q, 2.2)
print(orb.stable, np.abs(orb.multipliers).max())

# %%
# The branch over the speed (fig. 4, left)
# ----------------------------------------
# Every special point is reported in the order met along the branch, with the frequency ratio
# of the new motion and its criticality.
br = lr.continue_periodic(p, 2.0, 2.6)
print(br.status, "-", br.message)
for b in br.bifurcations:
    print(b.kind, round(b.omega, 4), b.frequency_ratio, b.criticality)
fig_branch = br.plot()

# %%
# The first bifurcation in two parameters (fig. 4, right)
# -------------------------------------------------------
# ``kind="first"`` continues whatever comes first on the branch (here a PD point) in
# (omega_bar, sigma); the curve's slope at the rotor's own sigma is one of the paper's
# findings (:doc:`/reproduction`).
curve = lr.continue_ns_curve(
    p, 2.0, 2.6, kind="first", second="sigma", second_range=(q.sigma / 1.1, q.sigma * 1.1)
)
print(curve.message)
fig_curve = curve.plot()
