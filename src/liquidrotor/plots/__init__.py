"""Figures: one function per result type, behind the results' ``.plot`` methods.

Every function returns a :class:`matplotlib.figure.Figure` built without pyplot, so the library
never touches the user's backend or pyplot's figure list (a notebook shows the returned figure;
a script saves it with :func:`save_figure` or ``fig.savefig``). The conventions every figure
follows (colours, line styles, markers, units) are in :mod:`.style`.
"""

from .bearings import plot_bearing_characteristics
from .branches import plot_branch, plot_codim2
from .campbell import plot_campbell
from .coefficients import plot_coefficients
from .linear import plot_balanced_stability
from .liquid import plot_liquid_stability, plot_stability_chart
from .nonlinear import plot_hysteresis, plot_torus_section
from .runup import plot_envelopes, plot_orbits, plot_spectrogram
from .runup_views import plot_centreline, plot_full_spectrum, plot_time_traces, plot_waterfall
from .structure_runup import plot_station_envelopes, plot_station_orbit
from .style import FORMATS, MARKERS, VARIANT_STYLE, save_figure
from .sweeps import plot_sweep_map
from .unbalance import plot_bode, plot_polar

__all__ = [
    "FORMATS",
    "MARKERS",
    "VARIANT_STYLE",
    "plot_balanced_stability",
    "plot_bearing_characteristics",
    "plot_bode",
    "plot_branch",
    "plot_campbell",
    "plot_centreline",
    "plot_codim2",
    "plot_coefficients",
    "plot_envelopes",
    "plot_full_spectrum",
    "plot_hysteresis",
    "plot_liquid_stability",
    "plot_orbits",
    "plot_polar",
    "plot_spectrogram",
    "plot_stability_chart",
    "plot_station_envelopes",
    "plot_station_orbit",
    "plot_sweep_map",
    "plot_time_traces",
    "plot_torus_section",
    "plot_waterfall",
    "save_figure",
]
