"""
Contact at the bearing wall (rub)
=================================

The paper's model ends where the journal touches the bearing (eps_B = 1): a run-up without a
wall stops there with status ``contact``. :class:`liquidrotor.ContactBearing` wraps
any film model and adds the wall: radial penalty contact (stiffness, damping, no adhesion),
regularised Coulomb friction against the sliding of the journal's surface, and the film force
held at a minimum film thickness. With it a run-up goes on through rub.

The README runs the paper's 70-s run-up with the wall (all three variants reach 70 s, about
47 s wall time). Here the **empty rotor runs 2 s from 1300 Hz** (omega_bar 8.2, deep in the
oil-whip range), where its whirl grows to the wall within a second, once without and once
with the wall.
"""

# %%
# Without and with the wall
# -------------------------
import numpy as np

import liquidrotor as lr
from liquidrotor.bearings import ContactBearing

p = lr.presets.paper().variant("empty")
wall = ContactBearing(film=p.bearing, stiffness=1e9, damping=2e3, friction=0.1, h_min=0.01)
plain = lr.runup(p, t_end=2.0, f0=1300.0)
rub = lr.runup(p.replace(bearing=wall), t_end=2.0, f0=1300.0)
for name, ds in (("without wall", plain), ("with wall", rub)):
    print(f"{name}: {ds.attrs['status']} - {ds.attrs['message']}")
    print(f"    largest journal eccentricity {float(ds['eps_B'].max()):.4f}")

# %%
# Without the wall the film force grows without bound as the gap closes: the journal whirls
# ever closer to the wall without touching it. With the wall
# the film force is held at the minimum film thickness (1 % of C) and the wall carries the
# journal, which penetrates it by a few percent of the clearance.

# %%
# Contact channels
# ----------------
# A run with a wall records the normal (contact) force, the friction force and torque, the
# contact flag on the time axis, and per revolution the contact state (none, bouncing,
# forward or backward whirl, mixed).
print(f"peak contact force {float(rub['contact_force'].max()):.0f} N")
print(f"in contact {100 * float(rub['in_contact'].mean()):.0f} % of the samples")
names = rub["rev_contact"].attrs["flag_meanings"].split()
states, counts = np.unique(rub["rev_contact"].values, return_counts=True)
print({names[s]: int(c) for s, c in zip(states, counts, strict=True)}, "revolutions")

# %%
# The envelopes shade the contact intervals; a run that ended early is marked with a red X and
# the reason.
from liquidrotor.plots import plot_envelopes

fig_envelopes = plot_envelopes({"without wall": plain, "with wall": rub}, units="SI")

# %%
# The journal's time traces over the last revolutions, where it rubs.
t1 = float(rub["t"][-1])
fig_traces = rub.runup.plot_time_traces(units="SI", t_range=(t1 - 0.01, t1))

# %%
# In a rotor file the wall is a ``[contact]`` table beside ``[bearing]`` (the film); see
# :doc:`/reference/rotor_toml`. A dry clearance without lubricant is
# ``ContactBearing(film=None, friction=0.5)`` (``dry = true`` in the file).
dry = ContactBearing(film=None, friction=0.5)
print(dry.to_tables())
