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

The names are imported on first use (PEP 562 ``__getattr__``): ``import liquidrotor`` loads
neither numba, scipy, xarray, dask nor matplotlib, and ``lr.runup`` imports the run-up's modules
when it is first looked up. The ``ds.runup`` accessor of run-up Datasets is registered with
:mod:`liquidrotor.analyses.postprocess`, which every run-up function imports (import it, or look
up ``lr.postprocess``, before reading a file with plain xarray).
"""

from __future__ import annotations

from ._lazy import lazy_exports

#: Defining module -> the public names it gives this package.
_EXPORTS: dict[str, tuple[str, ...]] = {
    ".analyses.branches": ("continue_ns_curve", "continue_period_doubled", "continue_periodic"),
    ".analyses.campbell": ("Campbell", "StabilityMargin", "campbell", "stability_margin"),
    ".analyses.coefficients": ("CoefficientTable", "coefficient_table"),
    ".analyses.hopf": ("HopfPoint", "hopf_point"),
    ".analyses.hysteresis": ("Hysteresis", "hysteresis"),
    ".analyses.linear": (
        "balanced_stability", "bearing_coefficients", "equilibrium", "fixed_bearing_frequencies",
        "linear_eigenvalues",
    ),
    ".analyses.liquid": ("ContinuumStability", "continuum_stability", "ring_stability"),
    ".analyses.periodic": ("find_periodic_orbit",),
    ".analyses.ring_fit": ("RingFit", "fit_ring"),
    ".analyses.runup": ("RunupOptions", "runup"),
    ".analyses.runup_views": ("centreline", "full_spectrum"),
    ".analyses.torus": ("TorusSection", "torus_section"),
    ".analyses.unbalance": ("UnbalanceResponse", "order_tracking", "unbalance_response"),
    ".analyses.whirl": ("continue_whirl_cycle",),
    "._version": ("__version__",),
    ".bearings": (
        "BearingModel", "ContactBearing", "FiniteBearing", "LinearBearing", "RigidBearing",
        "ShortBearing", "bearing_force", "bearing_force_dimensional", "short_bearing_force",
        "short_bearing_jacobian",
    ),
    ".continuation": (
        "Bifurcation", "Branch", "Codim2Curve", "ContinuationOptions", "PeriodicOrbit",
        "ShootingError", "continue_bifurcation_curve",
    ),
    ".errors": ("BearingContactError", "ParameterError", "ShortBearingWarning"),
    ".io": ("load_rotor", "read_ross", "save_rotor", "write_ross"),
    ".model.fill": ("DimensionlessFill", "LiquidFill"),
    ".model.matrices": ("matrices",),
    ".model.parameters": ("VARIANTS", "Dimensional", "Dimensionless"),
    ".model.profiles": ("SpeedProfile",),
    ".model.ring": ("RingParameters",),
    ".model.systems": ("ConstantSpeedSystem", "DimensionalSystem"),
    ".structure": ("modes",),
    ".studies.calibrate": ("CalibrationResult", "Target", "calibrate"),
    ".studies.parallel": ("runup_variants",),
    ".studies.reproduce": ("ReproduceOptions", "Reproduction", "reproduce"),
    ".studies.sweeps": ("SweepSpec", "sweep"),
    ".units": (
        "Q_", "Scales", "hz_to_omega_bar", "omega_bar_to_hz", "omega_bar_to_rad_s",
        "rad_s_to_omega_bar", "ureg",
    ),
}
#: Public names that are modules.
_MODULES = {"io": ".io", "postprocess": ".analyses.postprocess", "presets": ".model.presets"}
#: Public name -> defining module (the table above inverted).
_WHERE = {name: mod for mod, names in _EXPORTS.items() for name in names}
#: Subpackages and modules reachable as attributes (``lr.bearings.ShortBearing``).
_SUBMODULES = frozenset(
    ("analyses", "bearings", "cli", "continuation", "errors", "files", "integrate", "io",
     "model", "plots", "structure", "studies", "units")
)  # fmt: skip

__all__ = [
    # engineering views and units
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
    "modes",
    "omega_bar_to_hz",
    "omega_bar_to_rad_s",
    "order_tracking",
    "postprocess",
    "presets",
    "rad_s_to_omega_bar",
    "read_ross",
    "reproduce",
    "ring_stability",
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


__getattr__, __dir__ = lazy_exports(
    __name__, _WHERE, {**_MODULES, **{name: f".{name}" for name in _SUBMODULES}}
)
