"""liquidrotor: dynamics of liquid-filled rotors in hydrodynamic journal bearings."""

from . import io, postprocess, presets
from .bearing import (
    BearingContactError,
    bearing_force_dimensional,
    short_bearing_force,
    short_bearing_jacobian,
)
from .bearing_models import FiniteBearing, LinearBearing, RigidBearing, ShortBearing
from .bearings import bearing_force
from .calibrate import CalibrationResult, Target, calibrate
from .codim2 import Codim2Curve, continue_bifurcation_curve, continue_ns_curve
from .continuation import Bifurcation, Branch, ContinuationOptions, continue_periodic
from .io import load_rotor, save_rotor
from .linear import (
    balanced_stability,
    bearing_coefficients,
    equilibrium,
    fixed_bearing_frequencies,
    linear_eigenvalues,
)
from .parallel import runup_variants
from .parameters import (
    Dimensional,
    Dimensionless,
    ParameterError,
    ShortBearingWarning,
    hz_to_omega_bar,
    omega_bar_to_hz,
    omega_bar_to_rad_s,
    rad_s_to_omega_bar,
)
from .periodic import PeriodicOrbit, ShootingError, find_periodic_orbit
from .profiles import SpeedProfile
from .reproduce import ReproduceOptions, Reproduction, reproduce
from .runup import RunupOptions, runup
from .system import ConstantSpeedSystem, DimensionalSystem, matrices

__all__ = [
    "BearingContactError",
    "Bifurcation",
    "Branch",
    "CalibrationResult",
    "Codim2Curve",
    "ConstantSpeedSystem",
    "ContinuationOptions",
    "Dimensional",
    "DimensionalSystem",
    "Dimensionless",
    "FiniteBearing",
    "LinearBearing",
    "ParameterError",
    "PeriodicOrbit",
    "ReproduceOptions",
    "Reproduction",
    "RigidBearing",
    "RunupOptions",
    "ShootingError",
    "ShortBearing",
    "ShortBearingWarning",
    "SpeedProfile",
    "Target",
    "balanced_stability",
    "bearing_coefficients",
    "bearing_force",
    "bearing_force_dimensional",
    "calibrate",
    "continue_bifurcation_curve",
    "continue_ns_curve",
    "continue_periodic",
    "equilibrium",
    "find_periodic_orbit",
    "fixed_bearing_frequencies",
    "hz_to_omega_bar",
    "io",
    "linear_eigenvalues",
    "load_rotor",
    "matrices",
    "omega_bar_to_hz",
    "omega_bar_to_rad_s",
    "postprocess",
    "presets",
    "rad_s_to_omega_bar",
    "reproduce",
    "runup",
    "runup_variants",
    "save_rotor",
    "short_bearing_force",
    "short_bearing_jacobian",
]
