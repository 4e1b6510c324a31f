"""
An overhung centrifuge bowl on journal bearings
===============================================

A machine someone could own: a horizontal laboratory centrifuge. A steel bowl (300 mm
outside, 150 mm long, 29 kg with its base plate) overhangs a stepped spindle by 250 mm; the
spindle runs in two plain journal bearings (D 50 mm, L 20 mm, radial clearance 40 µm, ISO VG 32
oil at about 50 °C, 18 mPa s) 300 mm apart. The bowl holds water (6 kg at the shipped fill).
It is to run at 4000 rpm and be tested at 5400 rpm. The machine ships with the package as
``example:centrifuge`` (``liquidrotor example centrifuge my_centrifuge.toml`` writes a copy).

What this tutorial finds, step by step: the rotor's modes and the Campbell diagram, the onset
of oil whirl of the balanced rotor, a run-up through it that shows the whirl at about half
the speed, what the water does and how that depends on how full the bowl is, and which
changes make the machine stable, each measured by a computed number. The model of the liquid
(the rotating annulus of the paper's appendix: Kollmann's continuum) and of the bearings (the
short-bearing theory with Gümbel's condition) is that of :doc:`/model`, after Bucher and
Bernhard, *Vibrations of rotors partially filled with liquids in hydrodynamically lubricated
journal bearings*.

Shortened where it is expensive: the run-up covers **3 s** (about 280 revolutions) on a
Craig-Bampton reduction of the spindle; the scans use 40 speeds (24 for the onsets of the
studies). The script takes a couple of minutes, longer than the other tutorials: the first
run-up of a finite-element rotor compiles its engine, and the studies scan 15 rotors.
"""

# %%
# The machine
# -----------
# The file has five Timoshenko shaft elements (journals 50 mm, 60 mm between the bearings,
# 35 mm overhang), two disks built from their geometry (the bowl's shell and its base plate),
# the water as a continuous filling of the bowl's cavity and the two film bearings. The
# filling ratio is the inner radius of the spinning water over the cavity's radius: 0.5 means
# the free surface stands at half the radius, the bowl three quarters full.
import dataclasses

import matplotlib.pyplot as plt
import numpy as np

import liquidrotor as lr
from liquidrotor.structure import Imbalance, campbell, draw, equilibrium, replace

machine = lr.load_rotor(lr.presets.example_toml("centrifuge"))
water = machine.liquids[0]
for d in machine.disks:
    print(f"{d.tag:5s}: {d.m:6.2f} kg, Ip {d.Ip:.4f} kg m², Id {d.Id:.4f} kg m²")
print(f"water: {water.mass:.2f} kg at filling ratio {water.filling_ratio} "
      f"({100 * (1 - water.filling_ratio**2):.0f} % of the cavity)")
print(f"whole rotor: {machine.mass:.2f} kg")
fig_machine = draw(machine, title="Centrifuge: spindle, bowl with water, journal bearings")

# %%
# Static load on the bearings
# ---------------------------
# The bowl overhangs bearing B: B carries more than the weight and A is pulled up (a negative
# load, its journal rides in the upper half). At 4000 rpm:
OPERATING, TOP = lr.Q_(4000, "rpm"), lr.Q_(5400, "rpm")
eq = equilibrium(machine, OPERATING)
for tag, load, eps, h in zip(eq.stations, eq.load[:, 0], eq.eps, eq.h_min, strict=True):
    print(f"{tag}: load {load:7.1f} N (down), eps {eps:.2f}, minimum film {1e6 * h:.1f} µm")
print(f"sum of the loads {eq.load[:, 0].sum():.1f} N = weight {eq.weight:.1f} N")

# %%
# Campbell diagram
# ----------------
# The damped natural frequencies of the six lowest modes from 500 to 6000 rpm, with their
# whirl direction and log decrement; the bearings are linearised at the equilibrium at each
# speed. The water counts here as a rigid mass turning with the bowl (the Campbell diagram
# does not know its surface waves; they come below). The two modes that rise with the speed
# and have log decs above 2 are the journals floating in their films. The bowl's rocking
# modes near 40 Hz split with speed (a short bowl: Ip > Id): the backward one falls, the
# forward one rises slowly and crosses 1x near 2500 rpm, a well damped critical speed. Its log
# dec falls to zero as 0.5x approaches it: that is the oil whirl.
rpm = np.linspace(500.0, 6000.0, 40)
cd = campbell(machine, lr.Q_(rpm, "rpm"), n_modes=6)
print(cd.status, "-", cd.message)
fig_campbell = cd.plot(orders=(0.5, 1.0), title="Centrifuge: Campbell diagram (rigid water)")

# %%
# The onset of oil whirl
# ----------------------
# The balanced rotor's equilibrium branch and its Hopf point: the speed where the least damped
# mode's log decrement crosses zero, solved on the augmented system.
st = lr.balanced_stability(machine, lr.Q_(1000, "rpm"), lr.Q_(9000, "rpm"), n=40)
print(st.message)
print(f"onset {st.onset_rpm:.0f} rpm ({st.onset_hz:.2f} Hz), whirl at {st.whirl_frequency:.1f} Hz "
      f"= {st.whirl_ratio:.3f}x, {st.criticality}")
fig_onset = st.plot(title="Centrifuge: balanced rotor, least damped mode")

# %%
# The onset lies inside the test range: at 5400 rpm the bearings drive a forward whirl of the
# bowl's rocking mode at about half the speed. Criticality: supercritical, so a small stable
# whirl grows from the onset (no jump, no hysteresis); it grows quickly with the speed.
#
# A run-up through the onset
# --------------------------
# From 4800 to 6600 rpm in 3 s with a bowl imbalance of balance grade G 6.3 at 4000 rpm
# (m e = 29 kg x 15 µm = 4.4e-4 kg m). The spindle is reduced (Craig-Bampton: the bearings'
# and disks' nodes kept physical, fixed-interface modes up to 3x the top speed); the
# reduction reports its eigenvalues against the full model's. This spindle's fixed-interface
# modes all lie above the cut-off, so the reduced model keeps the 16 dofs of its four
# stations: 32 states instead of 48. In the ramp the whirl needs time to grow: it appears
# near 5700 rpm, and by 6000 rpm both journals orbit close to their clearance.
ds = lr.runup(machine, t_end=3.0, f0=80.0, rate=10.0, fs_out=1024.0,
              imbalances=[Imbalance("bowl", 4.4e-4)], reduction={})
print(ds.attrs["status"], "-", ds.attrs["message"])
print(ds.attrs["reduction_report"])
fig_envelopes = lr.plots.plot_station_envelopes(ds)
fig_envelopes.axes[0].axvline(st.onset_hz, color="k", ls=":", lw=0.9)
fig_envelopes.axes[0].annotate("oil whirl onset", (st.onset_hz, 0.02), fontsize=8)
fig_orbit = lr.plots.plot_station_orbit(ds, "bearing B", revs=12)

# %%
# The spectrum of bearing B's journal over the last second shows what the envelopes open on:
# a line at about half the speed beside the synchronous one (the imbalance).
t = ds.t.values
last = t >= t[-1] - 1.0
x = ds["x"].sel(station="bearing B").values[last]
x = x - np.polyval(np.polyfit(t[last], x, 2), t[last])  # the equilibrium drifts with speed
spec = 2 * np.abs(np.fft.rfft(x * np.hanning(x.size))) / (0.5 * x.size)
order = np.fft.rfftfreq(x.size, t[1] - t[0]) / ds["f"].values[last].mean()
fig_spectrum, ax = plt.subplots(figsize=(7.0, 3.6), layout="constrained")
ax.semilogy(order, 1e6 * spec + 1e-6, lw=1.0)
ax.set(xlim=(0, 2.0), xlabel="frequency / running speed", ylabel="amplitude [µm]",
       title="Bearing B, last second of the run-up")
band = (order > 0.3) & (order < 0.8)
peak = order[band][np.argmax(spec[band])]
ax.axvline(peak, color="C3", ls=":", lw=0.9)
ax.annotate(f"{peak:.2f}x", (peak, 1e6 * spec[band].max()), fontsize=8)
sync = spec[np.argmin(abs(order - 1))]
print(f"subsynchronous peak at {peak:.2f}x the speed: "
      f"{1e6 * spec[band].max():.2f} µm against {1e6 * sync:.2f} µm at 1x")

# %%
# What the water does, and how full the bowl is
# ---------------------------------------------
# The water's surface waves are the continuum of the rotating annulus: ``continuum_stability``
# adds them to the linearised rotor at each speed. Potential flow (``model="inviscid"``) is
# fast; water's viscosity (1 mPa s) makes it weakly unstable at every speed above the critical
# speed with a growth of order of its kinematic viscosity, so the strongly unstable band is the
# one that matters: growth above ``min_growth`` = 0.005 per radian of rotation (an amplitude
# that grows by 3 % per revolution). The viscous model at the shipped fill confirms the band.
FLOOR = 5e-3


def with_fill(rotor, filling_ratio):
    """The machine with the water at another filling ratio (same density: its mass follows)."""
    f = dataclasses.replace(rotor.liquids[0], filling_ratio=filling_ratio, mass=None)
    return dataclasses.replace(rotor, liquids=(f,))


def first_unstable_rpm(rotor, n=40, model="inviscid"):
    """The lowest speed (rpm) of the first unstable band with the water, or None."""
    cs = lr.continuum_stability(rotor, None, 1000.0, 9000.0, n=n, unit="rpm", model=model,
                                min_growth=FLOOR)
    return (cs.bands[0][0] if cs.bands else None), cs


lo_inv, cs_inv = first_unstable_rpm(machine)
lo_visc, cs_visc = first_unstable_rpm(machine, n=12, model="viscous")
print(f"unstable with the water from {lo_inv:.0f} rpm (inviscid), {lo_visc:.0f} rpm (viscous,"
      " 12 speeds)")

fills = (0.2, 0.35, 0.5, 0.65, 0.8, 0.9)
fig_fill, (ax_g, ax_b) = plt.subplots(1, 2, figsize=(10.0, 4.2), layout="constrained")
rows = []
for k, delta in enumerate(fills):
    r = with_fill(machine, delta)
    lo, cs = first_unstable_rpm(r)
    whirl = lr.balanced_stability(r, lr.Q_(1000, "rpm"), lr.Q_(9000, "rpm"), n=24)
    rows.append((delta, r.liquids[0].mass, lo, whirl.onset_rpm))
    ax_g.plot(cs.speed, cs.growth / (2 * np.pi * cs.speed / 60), color=f"C{k}",
              label=f"{delta:g} ({r.liquids[0].mass:.1f} kg)")
ax_g.plot(st.speeds * 30 / np.pi, st.growth / st.speeds, "k--", lw=1.0, label="rigid water")
ax_g.axhline(FLOOR, color="0.5", lw=0.7, ls=":")
ax_g.set(ylim=(-0.03, 0.06), xlabel="speed [rpm]", ylabel="growth per radian  Re λ / Ω",
         title="Least stable mode with the water")
ax_g.legend(title="filling ratio", fontsize=7)
d, mass, lo, onset = (np.array(c, dtype=float) for c in zip(*rows, strict=True))
ax_b.plot(d, lo, "o-", color="C3", label="water: first unstable speed")
ax_b.plot(d, onset, "s--", color="k", label="oil whirl onset (rigid water)")
for s_, txt in ((OPERATING, "operating"), (TOP, "test")):
    ax_b.axhline(s_.magnitude, color="0.5", lw=0.8, ls=":")
    ax_b.annotate(f"{txt} {s_.magnitude:.0f} rpm", (d[0], s_.magnitude + 40), fontsize=7)
ax_b.set(xlabel="filling ratio (inner radius of the water / cavity radius)",
         ylabel="speed [rpm]", title="Where the machine loses stability")
ax_b.legend(fontsize=7)
print(" ratio   water   water unstable from   oil whirl onset")
for delta, m_, a, b in rows:
    print(f" {delta:5.2f} {m_:6.2f} kg   {a:8.0f} rpm        {b:8.0f} rpm")

# %%
# The water's band starts above the bowl's rocking mode and runs into the oil whirl: at the
# shipped fill the machine is unstable from about 3400 rpm, below its operating speed. Less
# water does not help: a thin layer (filling ratio 0.8, 0.9) is unstable from lower speeds
# still (2400, 2150 rpm). A nearly full bowl (0.2) is stable up to about 4100 rpm. More water
# also lowers the oil whirl onset a little (the heavier bowl loads its rocking mode).
#
# What to change
# --------------
# Each remedy is one change of the file's parameters by its path (``film.0.C``: the first
# film station's clearance; ``node.B.z``: the position of bearing B), measured by the oil
# whirl onset and by the first unstable speed with the water at the shipped fill. (Bearings
# 30 mm long have L/D 0.6: the short-bearing theory is stretched there, and says so.)
both = ("film.0", "film.1")
REMEDIES = {
    "as shipped": {},
    "clearance 30 µm": {f"{b}.C": "30 um" for b in both},
    "ISO VG 68 oil (35 mPa s)": {f"{b}.eta": "35 mPa*s" for b in both},
    "bearings 30 mm long": {f"{b}.B": "30 mm" for b in both},
    "bearings 15 mm long": {f"{b}.B": "15 mm" for b in both},
    "bearing B 50 mm outboard": {"node.B.z": "350 mm"},
    "overhang 45 mm": {"shaft.3.d_out": "45 mm", "shaft.4.d_out": "45 mm"},
    "B outboard + overhang 45 mm": {"node.B.z": "350 mm", "shaft.3.d_out": "45 mm",
                                    "shaft.4.d_out": "45 mm"},
    "B outboard + overhang 45 mm, fill 0.2": {"node.B.z": "350 mm", "shaft.3.d_out": "45 mm",
                                              "shaft.4.d_out": "45 mm"},
}
table = []
for name, changes in REMEDIES.items():
    r = replace(machine, changes)
    if name.endswith("fill 0.2"):
        r = with_fill(r, 0.2)
    onset = lr.balanced_stability(r, lr.Q_(1000, "rpm"), lr.Q_(9000, "rpm"), n=24).onset_rpm
    lo, _ = first_unstable_rpm(r)
    table.append((name, onset, lo))
print(f"{'change':40s} {'oil whirl':>10s} {'water':>10s}  stable at 4000 / 5400 rpm")
for name, onset, lo in table:
    stable = [min(onset, lo) > s_.magnitude for s_ in (OPERATING, TOP)]
    print(f"{name:40s} {onset:10.0f} {lo:10.0f}  {'yes' if stable[0] else 'no':>5s} / "
          f"{'yes' if stable[1] else 'no'}")

# %%
# Conclusions
# -----------
# * **Oil whirl** begins at about 5100 rpm, inside the test range. The bearing changes that
#   raise it above 5400 rpm: a smaller clearance (30 µm: about 5800 rpm), longer bearings
#   (30 mm: about 5600 rpm), a thicker oil (VG 68: about 5500 rpm); moving bearing B 50 mm
#   towards the bowl does most (about 7100 rpm). Shorter bearings (15 mm) make it worse
#   (about 4300 rpm, the whirl no longer at half the speed).
# * **The water** is the harder problem: its band follows the bowl's rocking mode and starts
#   near 3400 rpm at the shipped fill, below the operating speed. The bearing changes barely
#   move it (3300-3600 rpm). The overhang does: bearing B outboard lifts it to about
#   4300 rpm, with a 45 mm overhang to about 4500 rpm, so that the machine runs at 4000 rpm.
# * **Stable at 5400 rpm** with water in the bowl takes the redesign and the fill together:
#   bearing B outboard, a 45 mm overhang and the bowl filled to ratio 0.2 keep the machine
#   stable to about 6100 rpm (water) and 7600 rpm (oil whirl). Less water is the wrong way.
# * The tables above are the computed numbers; the words here round them.
