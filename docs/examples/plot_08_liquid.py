"""
The liquid from its physical data
=================================

The paper reduces the liquid to a rigid ring with a spring and a friction law whose
constants it does not give. :class:`liquidrotor.LiquidFill` describes the liquid by what can
be measured (cavity radius and length, filling ratio, viscosity, mass or density);
``continuum_stability`` computes the whirl stability of the continuous model (the rotating
annulus: potential flow or linearised Navier-Stokes) on the rotor's supports, and
``fit_ring`` finds the ring whose unstable speeds match it. The derivation is in
:doc:`/model`, the study of where the ring matches in :doc:`/studies/liquid_fill`.

Shortened here: **20 speeds** instead of 200 for the stability scan, one shaft stiffness
(``stiffness_factors=(1.0,)``) instead of three and at most **200 evaluations** of the fit
instead of 600 (the full fit takes about 10 s).
"""

# %%
# The filling
# -----------
# Water in a cavity of radius 50 mm, the modelled half of the rotor's liquid (like
# ``Dimensional.m_D``, a fill describes one half of the symmetric rotor).
import liquidrotor as lr

p = lr.presets.paper()
fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3, mass=0.7515)
print(fill)

# %%
# Stability of the continuous model
# ---------------------------------
# On rigid supports (the liquid alone, as the paper fits its ring) the classical band of
# strong instability lies above the critical speed (Kollmann).
rigid = p.replace(bearing=lr.RigidBearing())
st = lr.continuum_stability(rigid, fill, 200.0, 1600.0, n=20, min_growth=1e-3)
print(st.status, "-", st.message)
print(st.bands)  # unstable bands in Hz
fig_continuum = st.plot()

# %%
# The ring fitted to it
# ---------------------
# The mass split of the ring is exact (``m_0`` rides on the disk); spring and friction are
# fitted. The speed-squared spring (the default ``variant``) matches the continuum's band
# edges; the paper's constant spring does not.
fit = lr.fit_ring(p, fill, 200.0, 1600.0, stiffness_factors=(1.0,), n=20, max_evaluations=200)
print(fit.report())
fig_fit = fit.plot()

# %%
# The filled rotor
# ----------------
# ``with_fill`` builds the filled rotor from the fill and the fitted ring; every analysis takes
# it. A fill is saved and loaded as a ``[liquid]`` TOML table.
filled = p.with_fill(fill, fit.ring)
print(filled.m_R, filled.k_R2, filled.R_F)
