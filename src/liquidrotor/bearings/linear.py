"""Linear bearing: constant stiffness and damping matrices (as ROSS's bearing elements).

F = -K x - D x' about the bearing centre, with K and D in SI units or in Table 1's units.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from . import codes
from .base import BearingModel

__all__ = ["LinearBearing"]


def _matrix(name, value) -> tuple:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(
            f"LinearBearing.{name} must be a 2x2 matrix of numbers, got {value!r}"
        ) from None
    if a.shape != (2, 2) or not np.all(np.isfinite(a)):
        raise ParameterError(f"LinearBearing.{name} must be a finite 2x2 matrix, got {value!r}")
    return tuple(tuple(float(x) for x in row) for row in a)


@dataclass(frozen=True)
class LinearBearing(BearingModel):
    """Constant stiffness and damping, F = -K x - D x' (x about the bearing centre).

    Parameters
    ----------
    K, D : 2x2 array_like
        [[k_xx, k_xy], [k_yx, k_yy]] in N/m and N s/m (``units="SI"``, for a Dimensional
        rotor) or in Table 1's units K C/(m g) and D sqrt(C/g)/m (``units="dimensionless"``).
        The bearing must carry the weight: K has to be invertible.
    units : {"SI", "dimensionless"}
        The unit system of K and D (default "SI"); it must be the rotor's.

    Raises
    ------
    ParameterError
        For matrices that are not finite 2x2, a singular K or unknown units.

    Examples
    --------
    >>> b = LinearBearing(K=[[4e7, 0], [0, 4e7]], D=[[3e3, 0], [0, 3e3]])
    >>> round(b.to_dimensionless(m=1.0, C=1e-5, g=10.0).K[0][0], 9)
    40.0
    """

    K: tuple = ((0.0, 0.0), (0.0, 0.0))
    D: tuple = ((0.0, 0.0), (0.0, 0.0))
    units: str = "SI"
    model = "linear"
    dimensional_parameters = True
    code = codes.LINEAR

    def __post_init__(self) -> None:
        object.__setattr__(self, "K", _matrix("K", self.K))
        object.__setattr__(self, "D", _matrix("D", self.D))
        if self.units not in ("SI", "dimensionless"):
            raise ParameterError(
                f"LinearBearing.units must be 'SI' or 'dimensionless', got {self.units!r}"
            )
        if abs(np.linalg.det(np.array(self.K))) <= 1e-300:
            raise ParameterError(
                "LinearBearing.K is singular: the bearing could not carry the weight"
            )

    def kernel_data(self, *, force_scale, lscale, velocity_scale) -> np.ndarray:
        """[K (row-major), D] in kernel units: r = F / fb with x = lscale X, x' = lscale X'.

        Parameters
        ----------
        force_scale : float
            The kernels' force unit fb (:meth:`BearingModel.kernel_data`).
        lscale : float
            One clearance in the state's length unit.
        velocity_scale : float
            State velocity to the coefficients' time unit.

        Returns
        -------
        numpy.ndarray
            Eight numbers: K then D, row by row, scaled to the kernel's units.

        Examples
        --------
        >>> b = LinearBearing(K=[[2.0, 0], [0, 2.0]], D=[[1.0, 0], [0, 1.0]],
        ...                   units="dimensionless")
        >>> b.kernel_data(force_scale=1.0, lscale=1.0, velocity_scale=3.0).tolist()
        [2.0, 0.0, 0.0, 2.0, 3.0, 0.0, 0.0, 3.0]
        """
        K = np.array(self.K) * lscale / force_scale
        D = np.array(self.D) * lscale * velocity_scale / force_scale
        return np.concatenate([K.ravel(), D.ravel()])

    def complete(self, *, units, B_over_R=None, R_over_C=None) -> LinearBearing:
        """Refuse coefficients in the other unit system.

        Parameters
        ----------
        units : {"SI", "dimensionless"}
            The rotor's unit system; it must be :attr:`units`.
        B_over_R : float, optional
            Unused.
        R_over_C : float, optional
            Unused.

        Returns
        -------
        LinearBearing
            This model.

        Raises
        ------
        ParameterError
            If the coefficients are in the other unit system.

        Examples
        --------
        >>> b = LinearBearing(K=[[4e7, 0], [0, 4e7]], D=[[3e3, 0], [0, 3e3]])
        >>> b.complete(units="dimensionless")  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        liquidrotor.errors.ParameterError: bearing: a Dimensionless rotor needs LinearBearing(...
        """
        if self.units != units:
            hint = "" if units == "SI" else " (K C/(m g), D sqrt(C/g)/m)"
            raise ParameterError(
                f"bearing: a {'Dimensional' if units == 'SI' else 'Dimensionless'} rotor needs "
                f"LinearBearing(units={units!r}){hint}"
            )
        return self

    def to_dimensionless(self, m: float, C: float, g: float) -> LinearBearing:
        """K C/(m g) and D sqrt(C/g)/m.

        Parameters
        ----------
        m : float
            The rotor's normalising mass, kg.
        C : float
            Radial clearance, m.
        g : float
            Gravity, m/s^2.

        Returns
        -------
        LinearBearing
            With ``units="dimensionless"`` (this one if it is already).

        Examples
        --------
        >>> b = LinearBearing(K=[[4e7, 0], [0, 4e7]], D=[[3e3, 0], [0, 3e3]])
        >>> round(b.to_dimensionless(m=1.0, C=1e-5, g=10.0).D[0][0], 9)  # D sqrt(C/g) / m
        3.0
        """
        if self.units == "dimensionless":
            return self
        K = np.array(self.K) * C / (m * g)
        D = np.array(self.D) * math.sqrt(C / g) / m
        return LinearBearing(K, D, "dimensionless")

    def rescaled(self, s: float) -> LinearBearing:
        """The dimensionless groups for a rotor of mass m / s (K C/(m g), D sqrt(C/g)/m times s).

        Parameters
        ----------
        s : float
            Mass ratio (the empty variant of a filled rotor: 1 / (1 - m_R)).

        Returns
        -------
        LinearBearing

        Raises
        ------
        ParameterError
            For SI coefficients (they do not depend on the rotor's mass).

        Examples
        --------
        >>> b = LinearBearing(K=[[2.0, 0], [0, 2.0]], D=[[0, 0], [0, 0]], units="dimensionless")
        >>> b.rescaled(1.5).K[0][0]
        3.0
        """
        if self.units != "dimensionless":
            raise ParameterError(
                "LinearBearing.rescaled: only dimensionless coefficients scale with m"
            )
        return dataclasses.replace(self, K=np.array(self.K) * s, D=np.array(self.D) * s)

    def static_journal(self, S_m: float) -> tuple[float, float]:
        """-K x = (-1, 0) in units of m g: the static deflection (refused at the wall).

        Parameters
        ----------
        S_m : float
            Modified Sommerfeld number (unused: the deflection does not depend on speed).

        Returns
        -------
        tuple of float
            (x_B, y_B) in clearances.

        Raises
        ------
        ParameterError
            If the deflection reaches the wall (|x| >= 1).

        Examples
        --------
        >>> b = LinearBearing(K=[[4.0, 0], [0, 4.0]], D=[[0, 0], [0, 0]], units="dimensionless")
        >>> b.static_journal(1.0)
        (0.25, 0.0)
        """
        x = np.linalg.solve(np.array(self.K), [1.0, 0.0])
        if math.hypot(*x) >= 1.0:
            raise ParameterError(
                f"the linear bearing's static deflection {math.hypot(*x):.4g} C reaches the wall"
            )
        return float(x[0]), float(x[1])

    def to_dict(self) -> dict:
        """The ``[bearing]`` table with K and D as nested lists.

        Returns
        -------
        dict
            ``{"model": "linear", "K": [[...], [...]], "D": ..., "units": ...}``.

        Examples
        --------
        >>> LinearBearing(K=[[4e7, 0], [0, 4e7]], D=[[0, 0], [0, 0]]).to_dict()["K"]
        [[40000000.0, 0.0], [0.0, 40000000.0]]
        """
        return {"model": self.model, "K": [list(r) for r in self.K],
                "D": [list(r) for r in self.D], "units": self.units}  # fmt: skip
