"""The paper's run-up on the structure engine reproduces the Laval kernel it replaced.

tests/data/runup_reference.npz was written by tests/data/make_runup_reference.py on commit
83cce4e by the monolithic RODAS4 kernel of the Laval rotor (the run-up engine before the
split into :mod:`liquidrotor.integrate`, which took the same steps as it until the paper's
run-up moved onto the structure engine): for the paper's three variants a start of the
paper's ramp (10 Hz + 20 Hz/s, 0.3 s) and a stretch at 600 Hz + 200 Hz/s with an orbit
snapshot (0.1 s), both in several chunks, and a run that stops at contact.

The paper's run-up now integrates ``structure_of(rotor)`` (SI) on the structure engine, whose
right-hand side is the same equations with other round-off (dense premultiplied blocks
-M^-1 K, -M^-1 C from a Cholesky inverse instead of the Laval kernel's diagonal M^-1 applied
row by row; the event is eps / eps_stop instead of eps). What this test checks:

* the states of every case agree with the old engine's within the run-up tolerance: each step
  keeps its local error below rtol |y| + atol (atol = rtol times the state's scale, the run's
  own ``attrs["atol"]``); over these short runs 10 x that bound is allowed on the sampled
  positions and the final state (the differences measured are 1e-3 of it or less);
* where the step-size controller's decisions do not flip on the round-off (the whirl stretches
  and the contact run: the same step counts as the old engine, checked exactly), the envelope
  per revolution (its revolutions end at probes on the steps, so they exist only on equal
  steps), the snapshot and the contact time agree to round-off accumulated over ~3000 steps
  (rtol 1e-8);
* on the start of the ramp (a transient from rest where accept/reject decisions sit near the
  error bound) the steps differ from the old engine's: their counts are pinned to this
  engine's (``START_COUNTS``, measured when the paper's run-up moved), a regression pin that a
  change of round-off in the equations changes, as the old counts were.
"""

from pathlib import Path

import numpy as np
import pytest

import liquidrotor as lr

REF = np.load(Path(__file__).parent / "data" / "runup_reference.npz")
CASES = {
    "start": dict(t_end=0.3, f0=10.0, rate=20.0, chunk=0.1),
    "whirl": dict(t_end=0.1, f0=600.0, rate=200.0, snapshots=(3.87,), fs_out=8192, chunk=0.03),
}
ROWS = (0, 7, 100, -1)
#: steps, rejected steps, rhs evaluations, LU factorisations, domain rejections of the ramp's
#: start on the structure engine (the Laval kernel's are in the reference file)
START_COUNTS = {
    "empty": [266, 44, 2082, 310, 0],
    "filled": [310, 49, 2415, 359, 0],
    "equivalent_mass": [348, 58, 2726, 406, 0],
}


def _counts(ds):
    a = ds.attrs
    return [a["steps"], a["rejected_steps"], a["rhs_evaluations"], a["lu_factorisations"],
            a["domain_rejections"]]  # fmt: skip


def _check_states(ds, key):
    """Sampled positions and the final state within 10 x the run's error bound."""
    a = ds.attrs
    atol = np.asarray(a["atol"])
    rtol = a["rtol"]
    ref = REF[key + "/state_final"]
    assert a["t_final"] == pytest.approx(float(REF[key + "/t_final"]), rel=1e-13, abs=0.0)
    bound = 10.0 * (rtol * np.abs(ref) + atol)
    assert np.all(np.abs(a["state_final"] - ref) <= bound)
    rows = [r for r in ROWS if abs(r) < ds.sizes["t"]]
    np.testing.assert_array_equal(ds["t"].values[rows], REF[key + "/t"])
    x = np.stack([ds[v].values[rows] for v in ("x_B", "y_B", "x_D", "y_D")])
    xr_ = REF[key + "/x"]
    assert np.all(np.abs(x - xr_) <= 10.0 * (rtol * np.abs(xr_) + atol[:4, None]))


def _check_same_steps(ds, key):
    """Equal step counts, and the observers on them (envelope, snapshot) to round-off."""
    np.testing.assert_array_equal(_counts(ds), REF[key + "/counts"])
    for name in ("journal_max", "disk_min", "rev_t"):
        np.testing.assert_allclose(ds[name].values, REF[key + "/" + name], rtol=1e-8)
    if key + "/snap_x_D_bar" in REF:
        np.testing.assert_allclose(ds["snap_x_D_bar"].values, REF[key + "/snap_x_D_bar"],
                                   rtol=1e-8, atol=1e-8)  # fmt: skip


@pytest.mark.parametrize("variant", ["empty", "filled", "equivalent_mass"])
def test_three_variants_agree_with_the_laval_engine(variant):
    p = lr.presets.paper().variant(variant)
    for case, kw in CASES.items():
        key = f"{variant}/{case}"
        ds = lr.runup(p, method="rodas4", controller="predictive", **kw)
        _check_states(ds, key)
        if case == "start":
            assert _counts(ds) == START_COUNTS[variant]
        else:
            _check_same_steps(ds, key)


def test_contact_stop_is_located_as_before():
    rotor = lr.presets.paper().variant("empty").replace(e_D=1e-5, eta_B=1e-4)
    ds = lr.runup(rotor, t_end=0.3, f0=500.0, rate=0.0, eps_contact=0.95, method="rodas4")
    assert ds.attrs["status"] == "contact"
    _check_states(ds, "contact")
    _check_same_steps(ds, "contact")
