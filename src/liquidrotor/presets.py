"""Built-in rotors.

:func:`paper` is the default rotor: a filled rotor in SI units built from what
the paper's text pins down (ERRATA.md) with plausible values for the rest.
Its derivation, value by value:

Pinned by the text
    C = 10 um: the pairs (410 Hz, 2.6), (805 Hz, 5.1), (1210 Hz, 7.6) with
    omega_bar = 2 pi f sqrt(C/g).
    k_D C / (m_D g) = 4.52^2: empty rotor's fixed-bearing eigenfrequency 4.52.
    m_R / m_D = 0.7515 and k_R C / (m_R g) = 171.35: the best joint fit of the
    filled (3.37, 17.58) and equivalent-mass (3.41) eigenfrequencies.

Chosen (plausible, to be refined by calibration)
    m_D = 1.0 kg (half disk), m_B = 0.1 kg (journal), R_B = 10 mm (C/R_B = 1e-3),
    B_B = 5 mm (B/D = 1/4, a short bearing), eta_B chosen so that the empty
    rotor's balanced onset of oil whirl lies near omega_bar 2.6 (2.66 with
    eta_B = 0.01 Pa s, see ``liquidrotor linear``); e_D = 0.5 um (rho = 0.05,
    balance quality about G 2.5 at 700 Hz); d_a = 1 % of critical damping of the
    disk on the shaft; ring radius R_R = 50 mm with J_R = m_R R_R^2 (thin ring);
    R_F = 40 mm (inner liquid radius, sqrt(g/R_F) = 2.5 Hz below the 10 Hz start);
    xi gives the ring coupling 5 % of critical damping; zeta = xi / 2.
"""

from __future__ import annotations

import math

from .parameters import Dimensional

__all__ = ["PAPER_FACTS", "paper"]

G = 9.81
#: Numbers the text pins down (ERRATA.md), used by the preset and its tests.
PAPER_FACTS = {
    "C": 10e-6,
    "omega_fixed_empty": 4.52,
    "omega_fixed_filled": (3.37, 17.58),
    "omega_fixed_equivalent_mass": 3.41,
    "mass_ratio": 0.7515,
    "ring_stiffness_group": 171.35,
}


def paper() -> Dimensional:
    """The default rotor: a filled rotor after the paper, in SI units.

    Examples
    --------
    >>> p = paper()
    >>> round(p.C * 1e6, 3), p.is_filled
    (10.0, True)
    """
    C = PAPER_FACTS["C"]
    m_D = 1.0
    m_B = 0.1
    m_R = PAPER_FACTS["mass_ratio"] * m_D
    k_D = PAPER_FACTS["omega_fixed_empty"] ** 2 * m_D * G / C
    k_R = PAPER_FACTS["ring_stiffness_group"] * m_R * G / C
    R_R = 0.05
    L = 2.0 * math.pi * R_R
    xi = 2.0 * 0.05 * math.sqrt(k_R * m_R) / L
    return Dimensional(
        m_B=m_B,
        m_D=m_D,
        k_D=k_D,
        d_a=2.0 * 0.01 * math.sqrt(k_D * m_D),
        e_D=0.5e-6,
        R_B=0.01,
        B_B=0.005,
        C=C,
        eta_B=ETA_B,
        m_R=m_R,
        R_R=R_R,
        J_R=m_R * R_R**2,
        k_R=k_R,
        xi=xi,
        zeta=0.5 * xi,
        R_F=0.04,
        g=G,
    )


#: Oil viscosity of the default rotor, Pa s.
ETA_B = 0.01
