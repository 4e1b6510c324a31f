"""
The paper's run-up (figs. 2 and 3)
==================================

The main job of the package: the default rotor (:func:`liquidrotor.presets.paper`) is run up
through its speed range and the journal and disk orbits are recorded, for the empty rotor,
the filled rotor and the rotor with the liquid's mass added rigidly to the disk
("equivalent mass"). The paper's run-up (eq. 19) starts at 10 Hz and rises by 20 Hz/s for
70 s; here each variant runs **3 s from 350 Hz** (350 to 410 Hz, omega_bar 2.2 to 2.6), the
stretch where the filled rotor leaves the others, so that the tutorial runs in seconds.
The full run-up is ``lr.runup(p, t_end=70.0)`` or, on the command line,
``liquidrotor runup --out results/runup`` (about a minute on two cores).
"""

# %%
# The rotor and its three variants
# --------------------------------
# ``presets.paper()`` is the filled rotor in SI units; ``variant`` derives the other two.
import liquidrotor as lr

p = lr.presets.paper()
rotors = {name: p.variant(name) for name in lr.VARIANTS}
print(p.omega_bar(350.0), p.omega_bar(410.0))  # the span in omega_bar = omega sqrt(C/g)

# %%
# Run-ups
# -------
# ``runup`` integrates the equations of motion (compiled RODAS4, analytic Jacobian) along the
# speed profile f(t) = f0 + rate t and returns an :class:`xarray.Dataset`. The first call in
# a fresh installation compiles the integrator (about 20 s, once; cached afterwards).
runs = {}
for name, rotor in rotors.items():
    runs[name] = lr.runup(rotor, t_end=3.0, f0=350.0, rate=20.0, snapshots=(2.3, 2.55))
    print(name, runs[name].attrs["status"], "-", runs[name].attrs["message"])

ds = runs["filled"]
print(ds)

# %%
# Envelopes (fig. 2)
# ------------------
# The largest and smallest radius per revolution of the journal and of the disk, here in um
# against Hz (``units="SI"``; C = 10 um). The filled rotor's forced orbit loses stability at
# omega_bar 2.33 (367 Hz, see the continuation tutorial); the whirl then takes some
# revolutions of the ramp to build up, and its disk orbit jumps near 390 Hz. The empty and
# equivalent-mass rotors stay on their small synchronous orbits (they lose stability at
# omega_bar 5.49 and 3.90, beyond this span).
from liquidrotor.plots import plot_envelopes, plot_orbits

fig_envelopes = plot_envelopes(runs, units="SI")

# %%
# Orbits (fig. 3)
# ---------------
# Orbit snapshots at the speeds given in ``snapshots`` (omega_bar): the disk centre over a few
# revolutions, in the clearance circle.
fig_orbits = plot_orbits(runs)

# %%
# The run-up accessor
# -------------------
# Every run-up Dataset has the ``.runup`` accessor: scaled series, envelopes, orbits,
# spectrograms and onset speeds. A file stores each quantity once (``x_D`` in m, ``f_D`` in
# Hz); the accessor derives the scaled forms.
print(ds.runup.onset_speed(0.2))  # first omega_bar where the disk envelope exceeds 0.2 C
print(float(ds.runup["omega_bar"].max()))
fig_spectrogram = ds.runup.plot_spectrogram()  # sub-synchronous whirl appears beside 1x

# %%
# Probe views: centreline, full spectrum, waterfall
# -------------------------------------------------
# What a proximity-probe pair would show. First the journal centre's mean position over
# windows of 10 revolutions against speed, in the clearance circle:
from liquidrotor.plots import plot_centreline, plot_full_spectrum, plot_waterfall

centrelines = {name: lr.centreline(d) for name, d in runs.items()}
fig_centreline = plot_centreline(centrelines, units="SI")

# %%
# The full spectrum of the disk's r = x + i y: forward whirl (with the rotor) at f > 0,
# backward whirl at f < 0, against speed ...
fs = lr.full_spectrum(ds, station="D")
fig_full_spectrum = plot_full_spectrum(fs, units="SI")

# %%
# ... and as a waterfall, one spectrum per speed.
fig_waterfall = plot_waterfall(fs)

# %%
# Saving the result
# -----------------
# ``lr.io.write_netcdf`` writes atomically and compressed, with SI speeds beside omega_bar;
# the variables and attributes of this file are listed in :doc:`/reference/files/runup`.
import tempfile
from pathlib import Path

path = lr.io.write_netcdf(ds, Path(tempfile.mkdtemp()) / "runup_filled.nc")
print(path.name, f"{path.stat().st_size / 1e3:.0f} kB")
