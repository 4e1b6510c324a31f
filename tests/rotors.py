"""Rotors shared by tests that need properties the (recalibrated) default rotor lacks."""

import math

from liquidrotor import presets


def whirl_rotor():
    """The default rotor with a light imbalance (e_D = 0.5 um) and 1 % damping of the disk.

    Its periodic solution loses stability where the balanced rotor does (Hopf point near
    omega_bar 2.66, whirl ratio ~0.498): the first rotor of session 1, kept for the tests
    of the small-imbalance limit, the NS curve and multiple shooting.
    """
    p = presets.paper()
    return p.replace(e_D=0.5e-6, d_a=2.0 * 0.01 * math.sqrt(p.k_D * p.m_D))
