"""Finite-element structures of general rotors and their linear analysis.

A :class:`Structure` is built from elements: Timoshenko :class:`ShaftElement` s between named
:class:`Node` s (hollow, stepped, conical; layers on one span add up), rigid :class:`Disk` s
and :class:`PointMass` es, linear :class:`BearingElement` stations (constant or tables against
speed) and :class:`Support` s (pedestals). It assembles mass, damping, gyroscopic and stiffness
matrices with named degrees of freedom; :func:`modes` gives the damped modes at a speed and
:func:`campbell` the Campbell diagram with mode tracking. Units are SI, speeds rad/s (or pint
quantities). The axes are the package's: x down, y horizontal, spin from x towards y.
"""

from .assembly import NODE_DOFS, SUPPORT_DOFS, Matrices, Node, Structure
from .campbell import CampbellDiagram, campbell
from .masses import Disk, PointMass
from .material import STEEL, Material
from .modes import Modes, modes
from .reduction import ReducedModel, ReductionReport, reduce_structure
from .shaft import SHEAR_COEFFICIENTS, ShaftElement, shear_coefficient
from .stations import COEFFICIENTS, BearingElement, Support

__all__ = [
    "COEFFICIENTS",
    "NODE_DOFS",
    "SHEAR_COEFFICIENTS",
    "STEEL",
    "SUPPORT_DOFS",
    "BearingElement",
    "CampbellDiagram",
    "Disk",
    "Material",
    "Matrices",
    "Modes",
    "Node",
    "PointMass",
    "ReducedModel",
    "ReductionReport",
    "ShaftElement",
    "Structure",
    "Support",
    "campbell",
    "modes",
    "reduce_structure",
    "shear_coefficient",
]
