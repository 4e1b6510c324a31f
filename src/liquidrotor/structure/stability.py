"""Stability margin of a rotor with film bearings: the onset speed of self-excited whirl.

At each speed the films are linearised at that speed's equilibrium
(:func:`~liquidrotor.structure.linearised`) and the damped modes computed
(:func:`~liquidrotor.structure.modes`). The least damped mode has the smallest logarithmic
decrement delta(Omega); the rotor is stable while delta > 0. The onset speed is the first zero of
delta(Omega) on the given grid of speeds, refined by Brent's method between the two grid speeds
around its sign change (each evaluation re-solves the equilibrium). The whirl ratio
omega_d / Omega of the least damped mode at the onset tells the mechanism: about 0.5 for oil
whirl (a rigid-rotor mode driven by the films' cross-coupling, the fluid rotating at half the
journal speed), below 0.5 for oil whip (a bending mode locked near its natural frequency).
A centred journal (vertical rotor, or no load) has no direct film stiffness and is unstable at
every speed: oil whirl from the lowest speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ..errors import ParameterError
from .assembly import Structure
from .linearise import linearised
from .modes import solve, speed_rad_s
from .statics import G_STANDARD

__all__ = ["StabilityMargin", "stability_margin"]


@dataclass(frozen=True, eq=False)
class StabilityMargin:
    """The least damped mode against speed and the onset of instability.

    Attributes
    ----------
    speeds : numpy.ndarray
        The grid of speeds, rad/s.
    log_dec : numpy.ndarray
        Log decrement of the least damped mode at each speed (negative: unstable).
    frequency : numpy.ndarray
        Its damped natural frequency, Hz.
    whirl : tuple of str
        Its whirl direction at each speed.
    onset : float or None
        The speed where the least damped log dec changes sign from + to -, rad/s (None:
        stable over the grid, or unstable from its first speed).
    whirl_ratio : float
        omega_d / Omega of the least damped mode at the onset (or at the first unstable
        speed; at the last speed when stable).
    status : str
        "stable", "onset" (the rotor becomes unstable at :attr:`onset`) or "unstable" (from
        the lowest speed).
    message : str
        The finding in words, naming oil whirl when the whirl ratio is near 0.5.
    """

    speeds: np.ndarray
    log_dec: np.ndarray
    frequency: np.ndarray
    whirl: tuple[str, ...]
    onset: float | None
    whirl_ratio: float
    status: str
    message: str

    def to_dataset(self):
        """The margin as an xarray Dataset.

        Returns
        -------
        xarray.Dataset
            ``log_dec``, ``frequency`` (Hz), ``whirl`` on ``speed`` (rad/s); the onset
            (rad/s, when there is one), whirl ratio, status and message as attributes.
        """
        import xarray as xr

        attrs = {"whirl_ratio": self.whirl_ratio, "status": self.status,
                 "message": self.message}  # fmt: skip
        if self.onset is not None:
            attrs["onset_speed"] = self.onset
            attrs["onset_speed_units"] = "rad/s"
        return xr.Dataset(
            {"log_dec": ("speed", self.log_dec, {"units": "1",
                         "long_name": "log dec of the least damped mode"}),
             "frequency": ("speed", self.frequency, {"units": "Hz"}),
             "whirl": ("speed", np.array(self.whirl, dtype=str))},
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"})}, attrs=attrs,
        )  # fmt: skip

    def plot(self, title: str | None = None):
        """Log dec of the least damped mode against speed, with the onset marked.

        Parameters
        ----------
        title : str, optional
            The figure's title.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots.style import subplots

        fig, (a0, a1) = subplots(2, 1, sharex=True, figsize=(6.5, 5.0), layout="constrained")
        rpm = self.speeds * 30.0 / np.pi
        a0.plot(rpm, self.log_dec, "o-", ms=3, color="C0")
        a0.axhline(0.0, color="k", lw=0.7)
        a1.plot(rpm, self.frequency / (self.speeds / (2 * np.pi)), "o-", ms=3, color="C4")
        a1.axhline(0.5, color="0.4", ls=":", lw=0.9)
        if self.onset is not None:
            for a in (a0, a1):
                a.axvline(self.onset * 30 / np.pi, color="C3", ls="--", lw=0.9)
        a0.set_ylabel("least log dec [-]")
        a1.set_ylabel("whirl ratio ω_d/Ω [-]")
        a1.set_xlabel("speed [rpm]")
        a0.set_title(title or self.message, fontsize=8, wrap=True)
        return fig


def _least(structure: Structure, w: float, gravity: str, g: float, n_modes, static):
    lin, static = linearised(structure, w, gravity, g, static=static)
    m = solve(lin, w, n_modes, "auto")
    if not len(m):
        raise ParameterError(f"stability_margin: no oscillating mode at {w:g} rad/s")
    k = int(np.argmin(m.log_dec))
    return m.log_dec[k], m.frequency[k], m.whirl[k], static


def stability_margin(structure: Structure, speeds, gravity: str | None = None,
                     g: float = G_STANDARD, n_modes: int | None = None,
                     ) -> StabilityMargin:  # fmt: skip
    """The least damped mode over speeds and the onset speed of instability.

    Parameters
    ----------
    structure : Structure
        The rotor, usually with film stations.
    speeds : sequence of float or pint.Quantity
        Increasing speeds (> 0; plain numbers rad/s) on which the sign change is sought.
    gravity : {"across", "along", "off"}, optional
        The gravity of the equilibria.
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity, m/s^2.
    n_modes : int, optional
        Consider only the lowest modes (default: all).

    Returns
    -------
    StabilityMargin

    Raises
    ------
    ParameterError
        For speeds that are not increasing and positive.
    BearingContactError
        For films that cannot carry the load at a speed.

    Examples
    --------
    A vertical rigid rotor on two short bearings: centred journals whirl at half the speed.

    >>> import numpy as np, liquidrotor as lr
    >>> from liquidrotor.structure import (Structure, ShaftElement, FilmBearingStation,
    ...                                    stability_margin)
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> sm = stability_margin(s, lr.Q_([500, 1000, 2000], "rpm"), gravity="along")
    >>> sm.status, round(sm.whirl_ratio, 3)
    ('unstable', 0.5)
    """
    w = np.atleast_1d(speed_rad_s(speeds, "speeds")).astype(float)
    if w.ndim != 1 or w.size < 2 or np.any(np.diff(w) <= 0.0) or w[0] <= 0.0:
        raise ParameterError("stability_margin: speeds must be two or more strictly increasing "
                             "values > 0")  # fmt: skip
    ld, fr, wh = np.empty(w.size), np.empty(w.size), []
    static = None
    statics = []
    for i, s in enumerate(w):
        ld[i], fr[i], whirl, static = _least(structure, s, gravity, g, n_modes, static)
        wh.append(whirl)
        statics.append(static)
    onset, status = None, "stable"
    if ld[0] < 0.0:
        status = "unstable"
        ratio = fr[0] * 2 * np.pi / w[0]
    else:
        neg = np.flatnonzero(ld < 0.0)
        if neg.size:
            i = int(neg[0])
            onset = brentq(lambda s: _least(structure, s, gravity, g, n_modes, statics[i - 1])[0],
                           w[i - 1], w[i], xtol=1e-9 * w[i], rtol=1e-12)  # fmt: skip
            _, f_on, _, _ = _least(structure, onset, gravity, g, n_modes, statics[i - 1])
            ratio = f_on * 2 * np.pi / onset
            status = "onset"
        else:
            ratio = fr[-1] * 2 * np.pi / w[-1]
    kind = ""
    if status != "stable":
        kind = (" (oil whirl: the films' cross-coupling drives a whirl at about half the speed)"
                if 0.4 <= ratio <= 0.55 else
                " (oil whip: a natural frequency locked below half the speed)" if ratio < 0.4
                else "")  # fmt: skip
    if status == "unstable":
        msg = (f"unstable from the lowest speed {w[0]:.6g} rad/s: the least damped mode "
               f"({wh[0]} whirl) has log dec {ld[0]:.3g} and whirls at {ratio:.3f} x the "
               f"speed{kind}")  # fmt: skip
    elif status == "onset":
        msg = (f"stable up to the onset speed {onset:.6g} rad/s ({onset * 30 / np.pi:.6g} rpm), "
               f"where the least damped mode's log dec changes sign; whirl ratio "
               f"{ratio:.3f}{kind}")  # fmt: skip
    else:
        msg = (f"stable over {w[0]:.6g}-{w[-1]:.6g} rad/s: smallest log dec {ld.min():.3g} "
               f"(margin)")  # fmt: skip
    return StabilityMargin(w, ld, fr, tuple(wh), onset, float(ratio), status, msg)
