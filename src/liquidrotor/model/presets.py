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

Chosen (plausible)
    m_D = 1.0 kg (half disk), m_B = 0.1 kg (journal), R_B = 10 mm (C/R_B = 1e-3),
    B_B = 5 mm (B/D = 1/4, a short bearing), eta_B = 0.01 Pa s (a light oil): the
    empty rotor's balanced onset of oil whirl then lies at omega_bar 2.65 (paper:
    whirl near 2.6); ring radius R_R = 50 mm with J_R = m_R R_R^2 (thin ring);
    R_F = 40 mm (inner liquid radius, sqrt(g/R_F) = 2.5 Hz below the 10 Hz start);
    xi gives the ring coupling 5 % of critical damping; zeta = xi / 2.

Calibrated (``liquidrotor.calibrate``, free e_D and d_a; targets: first bifurcation
of the forced periodic solution at 5.38 for the empty and 3.97 for the
equivalent-mass rotor)
    e_D = 1.75 um (rho = 0.175; balance quality about G 6.3 at 600 Hz) and d_a =
    0.25 % of critical damping of the disk on the shaft. They give 5.49 (empty) and
    3.90 (equivalent mass), both just past the rotor's resonance as in the paper;
    the filled rotor loses stability at 2.33 (paper 5.23) - see docs/reproduction.md
    for the table of reported against reproduced numbers and why some conflict.

The same rotor ships as a TOML file, :func:`paper_toml` (``liquidrotor preset`` writes
a copy).

Example general rotors ship as files of element tables too (:data:`EXAMPLES`,
:func:`example_toml`; ``liquidrotor example`` lists them, and every command that takes a
rotor file takes ``example:<name>``): Friswell et al.'s Example 5.9.1 on its springs and on
two short journal bearings, and an overhung centrifuge bowl partly filled with water on two
plain journal bearings (the centrifuge tutorial's machine).
"""

from __future__ import annotations

import math

from .parameters import Dimensional

__all__ = ["EXAMPLES", "PAPER_FACTS", "example_toml", "paper", "paper_toml"]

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

    Returns
    -------
    Dimensional
        The calibrated rotor of ``docs/reproduction.md`` (filled; use ``.variant(...)``).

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
    # the binary products of the paper's decimal facts, to the last bit (4.52^2 m_D g / C is
    # 20042222.399999995 N/m, not 20042222.4): every stored result of this rotor (run-up
    # steps, references) depends on these exact values
    k_D = PAPER_FACTS["omega_fixed_empty"] ** 2 * m_D * G / C
    k_R = PAPER_FACTS["ring_stiffness_group"] * m_R * G / C
    R_R = 0.05
    L = 2.0 * math.pi * R_R
    xi = 2.0 * 0.05 * math.sqrt(k_R * m_R) / L
    return Dimensional(
        m_B=m_B,
        m_D=m_D,
        k_D=k_D,
        d_a=2.0 * DAMPING_RATIO * math.sqrt(k_D * m_D),
        e_D=E_D,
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
#: Imbalance offset of the disk, m (calibrated).
E_D = 1.75e-6
#: Damping ratio of the disk on the shaft, d_a = 2 DAMPING_RATIO sqrt(k_D m_D) (calibrated).
DAMPING_RATIO = 0.0025


def paper_toml():
    """Path of the TOML file of :func:`paper` shipped with the package.

    Returns
    -------
    importlib.resources.abc.Traversable
        The file ``liquidrotor/data/paper.toml`` (read it with :func:`liquidrotor.load_rotor`).

    Examples
    --------
    >>> from liquidrotor import load_rotor
    >>> load_rotor(paper_toml()) == paper()
    True
    """
    from importlib.resources import files

    return files("liquidrotor") / "data" / "paper.toml"


#: The example general rotors shipped with the package: name -> (file, what it is).
EXAMPLES = {
    "friswell": ("friswell.toml", "Friswell et al., Example 5.9.1: two disks on a 1.5 m shaft "
                 "in six Timoshenko elements, bearings of 1 MN/m"),
    "friswell-journal": ("friswell_journal.toml", "the same rotor on two short journal "
                         "bearings (D 100 mm, L 30 mm, c 0.1 mm, 0.1 Pa s)"),
    "centrifuge": ("centrifuge.toml", "an overhung centrifuge bowl (300 mm, 6 kg of water) on "
                   "two plain journal bearings (D 50 mm, L 20 mm, c 40 um, ISO VG 32)"),
}


def example_toml(name: str):
    """Path of an example general rotor's TOML file shipped with the package.

    Parameters
    ----------
    name : str
        A key of :data:`EXAMPLES` ("friswell", "friswell-journal", "centrifuge").

    Returns
    -------
    importlib.resources.abc.Traversable
        The file in ``liquidrotor/data`` (read it with :func:`liquidrotor.load_rotor`).

    Raises
    ------
    ParameterError
        For an unknown name (with the closest one).

    Examples
    --------
    >>> from liquidrotor import load_rotor
    >>> s = load_rotor(example_toml("friswell"))
    >>> len(s.shaft), len(s.disks), round(s.mass, 1)
    (6, 2, 107.1)
    """
    from importlib.resources import files

    from ..errors import check_keys

    if name not in EXAMPLES:
        check_keys("example", [str(name)], EXAMPLES, noun="example rotor")
    return files("liquidrotor") / "data" / EXAMPLES[name][0]
