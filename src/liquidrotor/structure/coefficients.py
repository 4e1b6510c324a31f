r"""Per-station bearing coefficients of a rotor with film stations, at its static equilibrium.

At a speed Omega each film station's journal rests where the structure's equilibrium puts it
(:func:`~liquidrotor.structure.equilibrium`, one Newton problem on all degrees of freedom).
About that position the film force is, to first order in the journal's motion d relative to
its housing, F = F_0 - K d - C d': the eight coefficients

.. math::

    K = -\frac{\partial F}{\partial d} = \begin{bmatrix} k_{xx} & k_{xy} \\
        k_{yx} & k_{yy} \end{bmatrix},\qquad
    C = -\frac{\partial F}{\partial d'} = \begin{bmatrix} c_{xx} & c_{xy} \\
        c_{yx} & c_{yy} \end{bmatrix}

(N/m, N s/m; x down, y horizontal, spin from x towards y), the analytic Jacobian of the
station's model (:meth:`~liquidrotor.structure.FilmBearingStation.coefficients`) and the
convention of :class:`~liquidrotor.structure.BearingElement`, so that a table of them is a
linear bearing at that speed. Over several speeds each equilibrium starts from the last. A
pinned (rigid) station has no film and reports zeros.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .assembly import Structure
from .modes import speed_rad_s
from .statics import G_STANDARD, equilibrium
from .stations import COEFFICIENTS

__all__ = ["StationCoefficients", "station_coefficients"]


@dataclass(frozen=True, eq=False)
class StationCoefficients:
    """Linearised stiffness and damping of every film station against speed.

    Attributes
    ----------
    speeds : numpy.ndarray
        Rotor speeds, rad/s, (n_speed,).
    stations : tuple of str
        Tags of the film stations, in the structure's order.
    K, C : numpy.ndarray
        (n_speed, n_station, 2, 2): stiffness N/m and damping N s/m, force -K d - C d'.
    eps : numpy.ndarray
        (n_speed, n_station) eccentricity ratio of the equilibrium.
    load : numpy.ndarray
        (n_speed, n_station, 2): the load the journal puts on the film, N.
    status : str
        "ok".
    message : str
        What was computed, in words.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
    >>> from liquidrotor.structure.coefficients import station_coefficients
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> sc = station_coefficients(s, lr.Q_(3000, "rpm"))
    >>> sc.stations, sc.coefficient("film@A", "kxy").shape
    (('film@A', 'film@B'), (1,))
    """

    speeds: np.ndarray
    stations: tuple[str, ...]
    K: np.ndarray
    C: np.ndarray
    eps: np.ndarray
    load: np.ndarray
    status: str
    message: str

    def coefficient(self, station: str, key: str) -> np.ndarray:
        """One coefficient of one station against speed.

        Parameters
        ----------
        station : str
            The station's tag.
        key : {"kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"}
            The coefficient (force in the first axis per motion in the second).

        Returns
        -------
        numpy.ndarray
            (n_speed,), N/m or N s/m.

        Raises
        ------
        ParameterError
            For an unknown station or key.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> r = lr.presets.paper()
        >>> sc = lr.bearing_coefficients(lr.model.structure_of(r), r.rad_s(3.0), g=r.g)
        >>> float((sc.coefficient("bearing", "kxy") / 1e6).round(2)[0])  # MN/m
        29.86
        """
        if station not in self.stations:
            raise ParameterError(f"coefficient: unknown station {station!r} (stations: "
                                 f"{', '.join(self.stations)})")  # fmt: skip
        if key not in COEFFICIENTS:
            raise ParameterError(f"coefficient: key must be one of {COEFFICIENTS}, got {key!r}")
        j = self.stations.index(station)
        a = self.K if key[0] == "k" else self.C
        return a[:, j, "xy".index(key[1]), "xy".index(key[2])].copy()

    def table(self) -> list[dict]:
        """One row per speed and station: the speed, the station, eps and the eight coefficients.

        Returns
        -------
        list of dict
            Keys ``speed`` (rad/s), ``station``, ``eps`` and :data:`COEFFICIENTS` (SI).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> p = lr.presets.paper()
        >>> row = lr.bearing_coefficients(lr.model.structure_of(p), 3000.0, g=p.g).table()[0]
        >>> row["station"], sorted(row)[:3]
        ('bearing', ['cxx', 'cxy', 'cyx'])
        """
        rows = []
        for i, w in enumerate(self.speeds):
            for j, tag in enumerate(self.stations):
                row = {"speed": float(w), "station": tag, "eps": float(self.eps[i, j])}
                row.update({k: float(self.coefficient(tag, k)[i]) for k in COEFFICIENTS})
                rows.append(row)
        return rows

    def to_dataset(self):
        """The coefficients as an xarray Dataset.

        Returns
        -------
        xarray.Dataset
            ``kxx`` ... ``cyy`` (N/m, N s/m), ``eps`` and ``load_x``, ``load_y`` (N) on
            (speed, station); speeds in rad/s; status and message as attributes.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> s = lr.model.structure_of(lr.presets.paper())
        >>> ds = lr.bearing_coefficients(s, lr.Q_([300.0, 400.0], "Hz")).to_dataset()
        >>> ds["kxy"].dims, ds["kxy"].attrs["units"]
        (('speed', 'station'), 'N/m')
        """
        import xarray as xr

        dims = ("speed", "station")
        data = {}
        for k in COEFFICIENTS:
            unit = "N/m" if k[0] == "k" else "N s/m"
            vals = np.stack([self.coefficient(t, k) for t in self.stations], axis=1)
            data[k] = (dims, vals, {"units": unit, "long_name": f"film coefficient {k}"})
        data["eps"] = (dims, self.eps, {"units": "1", "long_name": "eccentricity ratio"})
        data["load_x"] = (dims, self.load[..., 0], {"units": "N"})
        data["load_y"] = (dims, self.load[..., 1], {"units": "N"})
        return xr.Dataset(data, coords={"speed": ("speed", self.speeds, {"units": "rad/s"}),
                                        "station": list(self.stations)},
                          attrs={"status": self.status, "message": self.message})  # fmt: skip

    def plot(self, title: str | None = None):
        """Direct and cross-coupled stiffness and damping of every station against speed.

        Parameters
        ----------
        title : str, optional
            The figure's title (default: the message).

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> import liquidrotor as lr
        >>> fig = lr.bearing_coefficients(lr.model.structure_of(lr.presets.paper()),
        ...                               [2000.0, 3000.0]).plot()
        >>> len(fig.axes)
        2
        """
        from ..plots.style import subplots

        fig, (a0, a1) = subplots(2, 1, sharex=True, figsize=(6.5, 5.0), layout="constrained")
        rpm = self.speeds * 30.0 / np.pi
        for j, tag in enumerate(self.stations):
            for n, key in enumerate(("xx", "xy", "yx", "yy")):
                style = dict(color=f"C{n}", ls=("-", "--", ":", "-.")[j % 4], marker="o", ms=3)
                a0.plot(rpm, self.coefficient(tag, "k" + key), label=f"{tag} k{key}", **style)
                a1.plot(rpm, self.coefficient(tag, "c" + key), label=f"{tag} c{key}", **style)
        a0.set_ylabel("stiffness [N/m]")
        a1.set_ylabel("damping [N s/m]")
        a1.set_xlabel("speed [rpm]")
        a0.legend(fontsize=7, ncol=2)
        a0.set_title(title or self.message, fontsize=8, wrap=True)
        return fig


def station_coefficients(structure: Structure, speeds, gravity: str | None = None,
                         g: float = G_STANDARD) -> StationCoefficients:  # fmt: skip
    """The linearised stiffness and damping of every film station at the equilibrium.

    Parameters
    ----------
    structure : Structure
        The rotor, with at least one :class:`~liquidrotor.structure.FilmBearingStation`.
    speeds : float, sequence of float or pint.Quantity
        Rotor speeds (> 0; plain numbers rad/s).
    gravity : {"across", "along", "off"}, optional
        The gravity of the equilibrium (:func:`~liquidrotor.structure.equilibrium`).
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity, m/s^2.

    Returns
    -------
    StationCoefficients

    Raises
    ------
    ParameterError
        For a structure without film stations, or speeds that are not finite and > 0.
    BearingContactError
        Where the films cannot carry the load.

    Examples
    --------
    The paper's rotor (its half on one bearing) at omega_bar = 3, as a structure:

    >>> import liquidrotor as lr
    >>> from liquidrotor.model import structure_of
    >>> r = lr.presets.paper()
    >>> sc = station_coefficients(structure_of(r), r.rad_s(3.0), g=r.g)
    >>> (sc.K[0, 0] / 1e6).round(2)  # MN/m: K_xy = -K_yx, the cross-coupling of oil whirl
    array([[  2.35,  29.86],
           [-29.16,   4.61]])
    """
    if not isinstance(structure, Structure):
        raise ParameterError(f"station_coefficients: structure must be a Structure, got "
                             f"{type(structure).__name__}")  # fmt: skip
    if not structure.films:
        raise ParameterError("station_coefficients: the structure has no film stations "
                             "(a BearingElement's coefficients are its own)")  # fmt: skip
    w = np.atleast_1d(speed_rad_s(speeds, "speeds")).astype(float)
    if w.ndim != 1 or w.size == 0 or np.any(w <= 0.0):
        raise ParameterError("station_coefficients: speeds must be one or more values > 0 "
                             "(a film carries no static load without rotation)")  # fmt: skip
    n, k = w.size, len(structure.films)
    K, C = np.empty((n, k, 2, 2)), np.empty((n, k, 2, 2))
    eps, load = np.empty((n, k)), np.empty((n, k, 2))
    start = None
    for i, speed in enumerate(w):
        eq = equilibrium(structure, speed, gravity, g, start=start)
        start = eq.q
        K[i], C[i], eps[i], load[i] = eq.K, eq.C, eq.eps, eq.load
    stations = tuple(st.tag for st in structure.films)
    msg = (f"coefficients of {k} film station(s) at {n} speed(s) from {w.min():.6g} to "
           f"{w.max():.6g} rad/s, linearised at each speed's static equilibrium")  # fmt: skip
    return StationCoefficients(w, stations, K, C, eps, load, "ok", msg)
