r"""The undamped critical-speed map: natural frequencies against the bearing stiffness.

Every bearing station (linear or film) is replaced by an isotropic spring k to its support or
the ground, without damping; the map gives, over a logarithmic range of k,

* the undamped natural frequencies of the rotor at rest, K(k) Q = omega^2 M Q, and
* the forward synchronous critical speeds, where a forward natural frequency meets the 1x line
  Omega = omega: with q = Re(Q e^{i omega t}) and Omega = omega the equations give
  (K(k) - omega^2 (M - i G)) Q = 0, a generalised eigenproblem for omega^2; its forward
  solutions (orbits turning with the spin) are the 1x intersections of the Campbell diagram.

At small k the rotor moves as a rigid body on the springs (frequencies grow as sqrt(k)); at large
k the bearings are pinned and the frequencies level off at those of the shaft on simple
supports.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..errors import ParameterError
from .assembly import Structure
from .modes import _forward_fraction, _translations
from .stations import BearingElement

__all__ = ["CriticalSpeedMap", "critical_speed_map"]


@dataclass(frozen=True, eq=False)
class CriticalSpeedMap:
    """Natural frequencies and 1x critical speeds against isotropic bearing stiffness.

    Attributes
    ----------
    stiffness : numpy.ndarray
        The bearing stiffness k, N/m.
    frequency : numpy.ndarray
        Undamped natural frequencies at rest, Hz, stiffness x modes (ascending; pairs of equal
        frequencies, x and y, count once).
    critical : numpy.ndarray
        Forward synchronous critical speeds, rpm, stiffness x modes (NaN where fewer exist).
    status : str
        "ok".
    message : str
        What was computed.
    """

    stiffness: np.ndarray
    frequency: np.ndarray
    critical: np.ndarray
    status: str = "ok"
    message: str = ""

    def to_dataset(self):
        """The map as an xarray Dataset.

        Returns
        -------
        xarray.Dataset
            ``frequency`` (Hz) and ``critical`` (rpm) on (stiffness, mode).
        """
        import xarray as xr

        dims = ("stiffness", "mode")
        return xr.Dataset(
            {"frequency": (dims, self.frequency, {"units": "Hz",
                           "long_name": "undamped natural frequency at rest"}),
             "critical": (dims, self.critical, {"units": "rpm",
                          "long_name": "forward synchronous critical speed"})},
            coords={"stiffness": ("stiffness", self.stiffness, {"units": "N/m"}),
                    "mode": np.arange(1, self.frequency.shape[1] + 1)},
            attrs={"status": self.status, "message": self.message},
        )  # fmt: skip

    def plot(self, title: str | None = None):
        """Critical speeds (rpm) against bearing stiffness, log-log.

        Parameters
        ----------
        title : str, optional
            The figure's title.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots.style import subplots

        fig, ax = subplots(figsize=(6.5, 4.5), layout="constrained")
        for j in range(self.frequency.shape[1]):
            c = f"C{j % 10}"
            ax.loglog(self.stiffness, 60 * self.frequency[:, j], "-", color=c, lw=1.0,
                      label="at rest" if j == 0 else None)  # fmt: skip
            ax.loglog(self.stiffness, self.critical[:, j], "--", color=c, lw=1.0,
                      label="1x forward critical" if j == 0 else None)  # fmt: skip
        ax.set_xlabel("bearing stiffness k [N/m]")
        ax.set_ylabel("critical speed [rpm]")
        ax.legend(fontsize=8)
        ax.set_title(title or "undamped critical-speed map", fontsize=10)
        return fig


def _on_springs(structure: Structure, k: float) -> Structure:
    beds = tuple(BearingElement(b.node, kxx=k, link=b.link, tag=b.tag)
                 for b in (*structure.bearings, *structure.films))  # fmt: skip
    return dataclasses.replace(structure, bearings=beds, films=())


def _distinct(v: np.ndarray) -> np.ndarray:
    """Sorted values with (numerically) equal neighbours counted once."""
    out: list[float] = []
    for x in np.sort(v):
        if not out or x > out[-1] * (1 + 1e-6):
            out.append(float(x))
    return np.array(out)


def critical_speed_map(structure: Structure, stiffness=None, n_modes: int = 4,
                       ) -> CriticalSpeedMap:  # fmt: skip
    """Undamped natural frequencies and 1x critical speeds on isotropic springs of stiffness k.

    Parameters
    ----------
    structure : Structure
        The rotor; its bearing and film stations give the spring positions.
    stiffness : sequence of float, optional
        Stiffness values, N/m (> 0; default ``numpy.logspace(5, 10, 31)``).
    n_modes : int, optional
        How many frequencies (and critical speeds) to report.

    Returns
    -------
    CriticalSpeedMap

    Raises
    ------
    ParameterError
        For a structure without bearing stations, or stiffness values that are not > 0.

    Examples
    --------
    A rigid 10 kg cylinder on two springs: the bounce frequency sqrt(2 k / m).

    >>> import numpy as np
    >>> from liquidrotor.structure import (Structure, ShaftElement, BearingElement,
    ...                                    critical_speed_map)
    >>> s = Structure({"a": 0.0, "b": 0.2}, [ShaftElement("a", "b", d_out=0.09)],
    ...               bearings=[BearingElement("a", kxx=1.0), BearingElement("b", kxx=1.0)])
    >>> cm = critical_speed_map(s, [1e5], n_modes=1)
    >>> float(cm.frequency[0, 0].round(2)), float(np.round(np.sqrt(2e5 / s.mass) / (2 * np.pi), 2))
    (22.58, 22.58)
    """
    if not (structure.bearings or structure.films):
        raise ParameterError("critical_speed_map: the structure has no bearing station")
    k = np.logspace(5, 10, 31) if stiffness is None else np.atleast_1d(
        np.asarray(stiffness, dtype=float))  # fmt: skip
    if k.ndim != 1 or not np.all(np.isfinite(k)) or np.any(k <= 0):
        raise ParameterError("critical_speed_map: stiffness must be finite values > 0 (N/m)")
    freq = np.full((k.size, n_modes), np.nan)
    crit = np.full((k.size, n_modes), np.nan)
    ix, iy = _translations(structure)
    for i, kk in enumerate(k):
        M, _, G, K = _on_springs(structure, kk).matrices(0.0)
        lam = scipy.linalg.eigh(K, M, eigvals_only=True)
        f = np.sqrt(np.clip(lam, 0.0, None)) / (2 * np.pi)
        f = f[f > 1e-9 * max(f.max(), 1e-300)]
        uniq = _distinct(f)  # x and y pairs count once
        m = min(n_modes, len(uniq))
        freq[i, :m] = uniq[:m]
        mu, V = scipy.linalg.eig(K, M - 1j * G)
        ok = np.isfinite(mu) & (np.abs(mu.imag) <= 1e-8 * np.abs(mu)) & (mu.real > 0)
        # a double eigenvalue (no gyroscopic splitting) may come as any x/y mixture (0.5)
        fwd = _forward_fraction(V[ix], V[iy]) > 0.5 - 1e-6
        c = _distinct(np.sqrt(mu.real[ok & fwd]) * 30 / np.pi)
        m = min(n_modes, c.size)
        crit[i, :m] = c[:m]
    msg = (f"{n_modes} natural frequencies and forward 1x critical speeds on isotropic springs "
           f"of {k.min():.3g}-{k.max():.3g} N/m at {k.size} values")  # fmt: skip
    return CriticalSpeedMap(k, freq, crit, "ok", msg)
