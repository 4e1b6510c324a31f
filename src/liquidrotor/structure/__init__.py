"""Finite-element structures of general rotors and their linear analysis.

A :class:`Structure` is built from elements: Timoshenko :class:`ShaftElement` s between named
:class:`Node` s (hollow, stepped, conical; layers on one span add up), rigid :class:`Disk` s
and :class:`PointMass` es, linear :class:`BearingElement` stations (constant or tables against
speed) and :class:`Support` s (pedestals); lumped :class:`Spring` s, :class:`Damper` s and
liquid :class:`RingFilling` s build planar models; a continuous
:class:`LiquidFilling` sits in a disk's cavity at any node such as the paper's Laval rotor. It
assembles mass, damping, gyroscopic and stiffness matrices with named degrees of freedom;
:func:`modes` gives the damped modes at a speed and :func:`campbell` the Campbell diagram with
mode tracking. Nonlinear film bearings (:class:`FilmBearingStation`, any bearing model with
its own geometry) enter the statics (:func:`equilibrium`, one Newton problem on all dofs) and
are linearised at that equilibrium for the linear views (:func:`linearised`,
:func:`stability_margin`, :func:`unbalance_response`, :func:`critical_speed_map`,
:func:`station_coefficients`);
:func:`draw` draws the rotor. Element parameters are named by paths (``bearing.2.kxx``,
``disk.bowl.m``): :func:`get`, :func:`replace` and :func:`paths`. Units are SI, speeds rad/s
(or pint quantities). The axes are the package's: x down, y horizontal, spin from x towards y.
"""

from .assembly import NODE_DOFS, PLANAR_DOFS, SUPPORT_DOFS, Matrices, Node, Structure
from .campbell import CampbellDiagram, campbell
from .coefficients import StationCoefficients, station_coefficients
from .critical_map import CriticalSpeedMap, critical_speed_map
from .drawing import draw
from .film import FilmBearingStation
from .linearise import linearised
from .liquid import LiquidFilling
from .masses import Disk, PointMass
from .material import STEEL, Material
from .modes import Modes, modes
from .paths import get, paths, replace, unit_of
from .planar import Damper, RingFilling, Spring
from .reduction import ReducedModel, ReductionReport, reduce_structure
from .shaft import SHEAR_COEFFICIENTS, ShaftElement, shear_coefficient
from .stability import StabilityMargin, stability_margin
from .statics import GRAVITY, StaticEquilibrium, equilibrium, gravity_load
from .stations import COEFFICIENTS, BearingElement, Support
from .unbalance import Imbalance, UnbalanceResponse, disk_imbalances, unbalance_response

__all__ = [
    "COEFFICIENTS",
    "GRAVITY",
    "NODE_DOFS",
    "PLANAR_DOFS",
    "SHEAR_COEFFICIENTS",
    "STEEL",
    "SUPPORT_DOFS",
    "BearingElement",
    "CampbellDiagram",
    "CriticalSpeedMap",
    "Damper",
    "Disk",
    "FilmBearingStation",
    "Imbalance",
    "LiquidFilling",
    "Material",
    "Matrices",
    "Modes",
    "Node",
    "PointMass",
    "ReducedModel",
    "ReductionReport",
    "RingFilling",
    "ShaftElement",
    "Spring",
    "StabilityMargin",
    "StaticEquilibrium",
    "StationCoefficients",
    "Structure",
    "Support",
    "UnbalanceResponse",
    "campbell",
    "critical_speed_map",
    "disk_imbalances",
    "draw",
    "equilibrium",
    "get",
    "gravity_load",
    "linearised",
    "modes",
    "paths",
    "reduce_structure",
    "replace",
    "shear_coefficient",
    "stability_margin",
    "station_coefficients",
    "unbalance_response",
    "unit_of",
]
