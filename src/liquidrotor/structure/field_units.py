"""The SI units of the elements' numeric fields, one table per element kind.

The rotor file form (:mod:`.toml_form`) converts a file's values with them and the parameter
paths (:mod:`.paths`) convert a swept value with them: one table, so that a field reads the
same in a file and in a sweep. Units are pint strings (``""``: dimensionless).
"""

from __future__ import annotations

from .stations import COEFFICIENTS

__all__ = [
    "COEFF_UNITS", "DISK_UNITS", "FILL_UNITS", "FILM_UNITS", "MATERIAL_UNITS", "POINT_UNITS",
    "RING_UNITS", "SHAFT_UNITS", "SUPPORT_UNITS",
]  # fmt: skip

SHAFT_UNITS = {"d_out": "m", "d_in": "m", "d_out_right": "m", "d_in_right": "m"}
MATERIAL_UNITS = {"E": "Pa", "rho": "kg/m**3", "G_s": "Pa", "poisson": ""}
DISK_UNITS = {"m": "kg", "Id": "kg*m**2", "Ip": "kg*m**2", "imbalance": "kg*m", "phase": "rad"}
SUPPORT_UNITS = {"m": "kg", "m_y": "kg", "kxx": "N/m", "kyy": "N/m", "cxx": "N*s/m",
                 "cyy": "N*s/m"}  # fmt: skip
POINT_UNITS = {"m": "kg", "m_y": "kg"}
RING_UNITS = {"m": "kg", "k": "N/m", "xi": "N*s/m**2", "zeta": "N*s/m**2", "R": "m",
              "J": "kg*m**2", "k2": "kg"}  # fmt: skip
#: A continuous filling: its geometry and liquid (mass and density: one follows the other).
FILL_UNITS = {"radius": "m", "length": "m", "filling_ratio": "", "viscosity": "Pa*s",
              "mass": "kg", "density": "kg/m**3"}  # fmt: skip
FILM_UNITS = {"R": "m", "B": "m", "C": "m", "eta": "Pa*s"}
COEFF_UNITS = {k: ("N/m" if k[0] == "k" else "N*s/m") for k in COEFFICIENTS}
