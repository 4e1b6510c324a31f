"""Bearing coefficient tables K(omega), D(omega): the linearised film against speed.

At each speed the balanced rotor's journal sits where the film carries the weight m g of one
half of the rotor (:func:`~liquidrotor.analyses.linear.equilibrium`); the film force is
linearised there, F = F_0 - K dx - D dx' (x down, y horizontal, the rotor turning from x
towards y), by :func:`~liquidrotor.analyses.linear.bearing_coefficients` (the model's analytic
Jacobian). The table is what codes such as ROSS take as a speed-dependent bearing element:
K in N/m and D in N s/m against the speed in Hz and rpm (a Dimensional rotor), beside the
dimensionless K C/W and D C omega/W (W = m g, the load of one bearing), the eccentricity and
the attitude angle. A linear bearing gives its constant matrices; a rigid bearing has no film
and no coefficients (refused).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..io import rotor_attrs, write_csv
from ..limits import check_scan
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless
from ..units import rotor_scales, speed_to_omega_bar, with_si_speeds
from .linear import bearing_coefficients, equilibrium

__all__ = ["CoefficientTable", "coefficient_table"]

_IJ = ("xx", "xy", "yx", "yy")


@dataclass(frozen=True)
class CoefficientTable:
    """Stiffness and damping of one bearing against speed.

    Attributes
    ----------
    omega_bar, eps, attitude : numpy.ndarray
        Speeds, static eccentricities and attitude angles (rad).
    K_bar, D_bar : numpy.ndarray
        (n, 2, 2) K C/W and D C omega/W.
    K, D : numpy.ndarray or None
        (n, 2, 2) in N/m and N s/m (None for a Dimensionless rotor).
    attrs : dict
        Rotor, bearing model, status and message.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> t = lr.coefficient_table(lr.presets.paper(), [2.0, 3.0])
    >>> t.status, t.K.shape, (t.K[:, 0, 1] / 1e6).round(2).tolist()  # K_xy in MN/m
    ('completed', (2, 2, 2), [20.46, 29.86])
    """

    omega_bar: np.ndarray
    eps: np.ndarray
    attitude: np.ndarray
    K_bar: np.ndarray
    D_bar: np.ndarray
    K: np.ndarray | None
    D: np.ndarray | None
    attrs: dict

    status = property(lambda self: self.attrs["status"], doc='"completed".')
    message = property(
        lambda self: self.attrs["message"], doc="The model and the speeds tabulated, in words."
    )

    def to_dataset(self):
        """The table as an xarray Dataset (speed in omega_bar and Hz, matrices (i, j)).

        Returns
        -------
        xarray.Dataset
            ``eps_B``, ``attitude`` (degree), ``K_bar``, ``D_bar`` and for a Dimensional rotor
            ``K`` (N/m), ``D`` (N s/m) on (omega_bar, i, j), with ``f_D`` (Hz) and ``rpm``.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> ds = lr.coefficient_table(lr.presets.paper(), [2.0, 3.0]).to_dataset()
        >>> ds["K"].attrs["units"], ds["K"].dims
        ('N/m', ('omega_bar', 'i', 'j'))
        """
        import xarray as xr

        d3 = ("omega_bar", "i", "j")
        v = {
            "eps_B": ("omega_bar", self.eps, {"units": "1", "long_name": "static eccentricity"}),
            "attitude": ("omega_bar", np.degrees(self.attitude), {"units": "degree"}),
            "K_bar": (d3, self.K_bar, {"units": "1", "long_name": "K C / W"}),
            "D_bar": (d3, self.D_bar, {"units": "1", "long_name": "D C omega / W"}),
        }
        if self.K is not None:
            v["K"] = (d3, self.K, {"units": "N/m", "long_name": "stiffness"})
            v["D"] = (d3, self.D, {"units": "N s/m", "long_name": "damping"})
        ds = xr.Dataset(v, coords={"omega_bar": ("omega_bar", self.omega_bar, {"units": "1"}),
                                   "i": ["x", "y"], "j": ["x", "y"]})  # fmt: skip
        ds.attrs.update(self.attrs, convention="F = F0 - K dx - D dx'; x down, y horizontal")
        ds = with_si_speeds(ds)
        if "f_D" in ds.coords:
            ds = ds.assign_coords(rpm=("omega_bar", ds["f_D"].values * 60.0, {"units": "rpm"}))
        return ds

    def rows(self) -> tuple[list[str], list[list[float]]]:
        """Header and rows of the CSV form (one row per speed; SI when available).

        Returns
        -------
        tuple
            (header, rows): the column names with units, and one list of numbers per speed
            (speed in Hz and rpm, omega_bar, eps, attitude in degrees, K and D entries).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> head, rows = lr.coefficient_table(lr.presets.paper(), [2.0, 3.0]).rows()
        >>> head[:3], head[5], len(rows)
        (['speed_Hz', 'speed_rpm', 'omega_bar'], 'K_xx [N/m]', 2)
        """
        si = self.K is not None
        head = (["speed_Hz", "speed_rpm"] if si else []) + ["omega_bar", "eps", "attitude_deg"]
        Km, Dm = (self.K, self.D) if si else (self.K_bar, self.D_bar)
        ku, du = ("N/m", "N s/m") if si else ("K C/W", "D C omega/W")
        head += [f"K_{ij} [{ku}]" for ij in _IJ] + [f"D_{ij} [{du}]" for ij in _IJ]
        C, g = self.attrs.get("rotor_C"), self.attrs.get("rotor_g")
        rows = []
        for k, w in enumerate(self.omega_bar):
            hz = [w / (2 * math.pi * math.sqrt(C / g))] if si else []
            row = [*hz, *[h * 60 for h in hz], w, self.eps[k], math.degrees(self.attitude[k])]
            rows.append(row + list(Km[k].ravel()) + list(Dm[k].ravel()))
        return head, rows

    def to_csv(self, path):
        """Write the table as CSV (header with units), atomically.

        Parameters
        ----------
        path : str or path
            The CSV file.

        Returns
        -------
        pathlib.Path
            The file written.

        Examples
        --------
        >>> import tempfile, pathlib
        >>> import liquidrotor as lr
        >>> t = lr.coefficient_table(lr.presets.paper(), [2.0, 3.0])
        >>> path = t.to_csv(pathlib.Path(tempfile.mkdtemp()) / "coefficients.csv")
        >>> len(path.read_text().splitlines())  # header and two speeds
        3
        """
        head, rows = self.rows()
        return write_csv(path, head, rows)

    def plot(self, units: str = "SI", **kw):
        """K and D (the four entries each) against speed.

        Parameters
        ----------
        units : {"SI", "dimensionless"} or Scales, optional
            "SI" (default) draws N/m and N s/m against Hz (a Dimensional rotor),
            "dimensionless" K C/W and D C omega/W against omega_bar.
        **kw
            ``axes``, ``label``, ``ls`` of :func:`liquidrotor.plots.plot_coefficients`.

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> import liquidrotor as lr
        >>> fig = lr.coefficient_table(lr.presets.paper(), [2.0, 3.0]).plot()
        >>> fig.axes[0].get_ylabel()
        'stiffness K [N/m]'
        """
        from ..plots import plot_coefficients

        return plot_coefficients(self, units=units, **kw)


def coefficient_table(p: Dimensional | Dimensionless, speeds) -> CoefficientTable:
    """Linearised stiffness and damping of the rotor's bearing over a speed scan.

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor; its ``bearing`` is the model tabulated (short, finite, linear ...).
    speeds : array_like or pint.Quantity
        Speeds > 0 (omega_bar numbers, or Hz, rpm, rad/s quantities).

    Returns
    -------
    CoefficientTable

    Raises
    ------
    ParameterError
        For a bearing without a film (rigid) or speeds <= 0.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> from liquidrotor.units import Q_
    >>> t = coefficient_table(presets.paper().variant("empty"), Q_([300.0, 600.0], "Hz"))
    >>> (t.K[:, 0, 1] / 1e6).round(1)  # cross-coupled stiffness grows with speed, MN/m
    array([18.9, 37.2])
    """
    q = as_dimensionless(p)
    if not q.bearing.has_film:
        raise ParameterError(
            f"a {q.bearing.model} bearing has no film: it has no stiffness or damping "
            "coefficients (the journal is held at the centre)"
        )
    C, g = rotor_scales(p)
    w = np.atleast_1d(speed_to_omega_bar(speeds, C, g, "speeds")).astype(float)
    if w.ndim != 1 or w.size == 0 or np.any(w <= 0):
        raise ParameterError("speeds must be a non-empty 1-d sequence of speeds > 0")
    check_scan("the number of speeds", w.size, minimum=1)
    bcs = [bearing_coefficients(p, wk) for wk in w]
    eqs = [equilibrium(q, wk) for wk in w]
    si = isinstance(p, Dimensional)
    attrs = {"title": "liquidrotor bearing coefficients", "status": "completed",
             "message": f"{q.bearing.model} bearing at {w.size} speeds, "
                        f"omega_bar {w.min():.4g}..{w.max():.4g}",
             "bearing": p.bearing.model, **rotor_attrs(p)}  # fmt: skip
    return CoefficientTable(
        w, np.array([e.eps for e in eqs]), np.array([e.gamma for e in eqs]),
        np.array([b.K_bar for b in bcs]), np.array([b.D_bar for b in bcs]),
        np.array([b.K for b in bcs]) if si else None,
        np.array([b.D for b in bcs]) if si else None, attrs,
    )  # fmt: skip
