"""A run-up that ends at the wall ends at the film model's validity limit, not in a numerical
failure: the paper (section 3.1) says its film model does not hold once the journal touches
the bearing, so a collapse of the step size there is reported as ``film_limit`` with the film
thickness in um and the way on (a contact bearing); "step size collapse" stays for real
numerical failures away from the wall."""

import math

import numpy as np

import liquidrotor as lr
from liquidrotor.analyses import runup as ru
from liquidrotor.analyses.runup_dataset import Outcome, _message


def _outcome_at(rotor, eps: float, status: str = "step_size_collapse") -> Outcome:
    y = np.zeros(2 * 6 + 2)
    y[0] = eps * rotor.C
    return Outcome(t=49.0, y=y, status=status, stats=np.zeros(5), wall=1.0)


def _setup(rotor):
    prof = ru._speed_profile(None, 10.0, 20.0, 60.0)
    return ru._setup(rotor, prof, ru.RunupOptions(), 60.0, "filled")


def test_a_collapse_at_the_wall_is_the_film_limit_with_the_film_in_um():
    rotor = lr.presets.paper()
    out = _outcome_at(rotor, 0.9984)
    assert ru._film_exhausted(rotor, out.y)
    msg = _message(_setup(rotor), Outcome(**{**out.__dict__, "status": "film_limit"}))
    film_um = (1 - 0.9984) * rotor.C * 1e6  # 0.016 um, computed here from the clearance
    assert f"film {film_um:.3g} µm" in msg
    assert "does not hold" in msg and "--contact" in msg
    assert "step size" not in msg


def test_a_collapse_away_from_the_wall_stays_a_numerical_failure():
    rotor = lr.presets.paper()
    out = _outcome_at(rotor, 0.5)
    assert not ru._film_exhausted(rotor, out.y)
    msg = _message(_setup(rotor), out)
    assert msg.startswith("step size collapsed") and "numerical failure" in msg


def test_a_contact_bearing_never_ends_at_the_film_limit():
    rotor = lr.presets.paper()
    wall = rotor.replace(bearing=lr.bearings.ContactBearing(film=rotor.bearing))
    assert not ru._film_exhausted(wall, _outcome_at(wall, 0.9999).y)


def test_the_limit_is_one_percent_of_the_clearance():
    rotor = lr.presets.paper()
    edge = 1.0 - ru.FILM_VALIDITY_FRACTION
    assert ru._film_exhausted(rotor, _outcome_at(rotor, edge + 1e-6).y)
    assert not ru._film_exhausted(rotor, _outcome_at(rotor, edge - 1e-6).y)
    assert math.isclose(ru.FILM_VALIDITY_FRACTION * rotor.C, 0.1e-6)  # 0.1 um at C = 10 um
