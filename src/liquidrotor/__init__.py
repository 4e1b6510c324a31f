"""liquidrotor: dynamics of liquid-filled rotors in hydrodynamic journal bearings.

The package is layered (``docs/architecture.md``); every name below is re-exported from the
subpackage that defines it:

* :mod:`liquidrotor.errors`, :mod:`liquidrotor.units` - exceptions; units at the edges (pint);
* :mod:`liquidrotor.bearings` - journal-bearing models and their compiled kernels;
* :mod:`liquidrotor.model` - the rotor's parameters, matrices and equations of motion;
* :mod:`liquidrotor.continuation` - generic shooting and continuation engines;
* :mod:`liquidrotor.analyses` - linear analysis, run-ups, periodic orbits and branches;
* :mod:`liquidrotor.studies` - sweeps, calibration, the paper's reproduction;
* :mod:`liquidrotor.io`, :mod:`liquidrotor.plots`, :mod:`liquidrotor.cli` - files, figures, CLI.
"""

from . import io
from ._version import __version__
from .analyses import postprocess
from .analyses.branches import continue_ns_curve, continue_period_doubled, continue_periodic
from .analyses.campbell import Campbell, StabilityMargin, campbell, stability_margin
from .analyses.coefficients import CoefficientTable, coefficient_table
from .analyses.hopf import HopfPoint, hopf_point
from .analyses.hysteresis import Hysteresis, hysteresis
from .analyses.linear import (
    balanced_stability,
    bearing_coefficients,
    equilibrium,
    fixed_bearing_frequencies,
    linear_eigenvalues,
)
from .analyses.liquid import ContinuumStability, continuum_stability
from .analyses.periodic import find_periodic_orbit
from .analyses.ring_fit import RingFit, fit_ring
from .analyses.runup import RunupOptions, runup
from .analyses.runup_views import centreline, full_spectrum
from .analyses.torus import TorusSection, torus_section
from .analyses.unbalance import UnbalanceResponse, order_tracking, unbalance_response
from .analyses.whirl import continue_whirl_cycle
from .bearings import (
    BearingModel,
    ContactBearing,
    FiniteBearing,
    LinearBearing,
    RigidBearing,
    ShortBearing,
    bearing_force,
    bearing_force_dimensional,
    short_bearing_force,
    short_bearing_jacobian,
)
from .continuation import (
    Bifurcation,
    Branch,
    Codim2Curve,
    ContinuationOptions,
    PeriodicOrbit,
    ShootingError,
    continue_bifurcation_curve,
)
from .errors import BearingContactError, ParameterError, ShortBearingWarning
from .io import load_rotor, read_ross, save_rotor, write_ross
from .model import presets
from .model.fill import DimensionlessFill, LiquidFill
from .model.matrices import matrices
from .model.parameters import VARIANTS, Dimensional, Dimensionless
from .model.profiles import SpeedProfile
from .model.ring import RingParameters
from .model.systems import ConstantSpeedSystem, DimensionalSystem
from .studies.calibrate import CalibrationResult, Target, calibrate
from .studies.parallel import runup_variants
from .studies.reproduce import ReproduceOptions, Reproduction, reproduce
from .studies.sweeps import SweepSpec, sweep
from .units import (
    Q_,
    Scales,
    hz_to_omega_bar,
    omega_bar_to_hz,
    omega_bar_to_rad_s,
    rad_s_to_omega_bar,
    ureg,
)

__all__ = [
    # engineering views and units (issue 14)
    "Q_",
    # the rest
    "VARIANTS",
    "BearingContactError",
    "BearingModel",
    "Bifurcation",
    "Branch",
    "CalibrationResult",
    "Campbell",
    "Codim2Curve",
    "CoefficientTable",
    "ConstantSpeedSystem",
    "ContactBearing",
    "ContinuationOptions",
    "ContinuumStability",
    "Dimensional",
    "DimensionalSystem",
    "Dimensionless",
    "DimensionlessFill",
    "FiniteBearing",
    "HopfPoint",
    "Hysteresis",
    "LinearBearing",
    "LiquidFill",
    "ParameterError",
    "PeriodicOrbit",
    "ReproduceOptions",
    "Reproduction",
    "RigidBearing",
    "RingFit",
    "RingParameters",
    "RunupOptions",
    "Scales",
    "ShootingError",
    "ShortBearing",
    "ShortBearingWarning",
    "SpeedProfile",
    "StabilityMargin",
    "SweepSpec",
    "Target",
    "TorusSection",
    "UnbalanceResponse",
    "__version__",
    "balanced_stability",
    "bearing_coefficients",
    "bearing_force",
    "bearing_force_dimensional",
    "calibrate",
    "campbell",
    "centreline",
    "coefficient_table",
    "continue_bifurcation_curve",
    "continue_ns_curve",
    "continue_period_doubled",
    "continue_periodic",
    "continue_whirl_cycle",
    "continuum_stability",
    "equilibrium",
    "find_periodic_orbit",
    "fit_ring",
    "fixed_bearing_frequencies",
    "full_spectrum",
    "hopf_point",
    "hysteresis",
    "hz_to_omega_bar",
    "io",
    "linear_eigenvalues",
    "load_rotor",
    "matrices",
    "omega_bar_to_hz",
    "omega_bar_to_rad_s",
    "order_tracking",
    "postprocess",
    "presets",
    "rad_s_to_omega_bar",
    "read_ross",
    "reproduce",
    "runup",
    "runup_variants",
    "save_rotor",
    "short_bearing_force",
    "short_bearing_jacobian",
    "stability_margin",
    "sweep",
    "torus_section",
    "unbalance_response",
    "ureg",
    "write_ross",
]
