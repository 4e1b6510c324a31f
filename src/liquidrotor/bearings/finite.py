"""Finite-length journal bearing, eq. (5b) with both terms: the model's value object.

The fast kernels and their tables are in :mod:`.finite_tables` (reduced basis for the Guembel
condition, a homogeneous (eps, psi) table for the Swift-Stieber condition); the direct
finite-volume solver they are built from is :mod:`.film_solver`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ..errors import ParameterError
from . import codes
from .base import BearingModel

__all__ = ["FiniteBearing"]


@dataclass(frozen=True)
class FiniteBearing(BearingModel):
    """Finite-length bearing, eq. (5b) with both terms (fast table).

    Parameters
    ----------
    B_over_R : float, optional
        Width over radius; a :class:`~liquidrotor.Dimensional` rotor fills it from B_B / R_B
        (and refuses a different value); a Dimensionless rotor needs it.
    n_phi, n_z : int
        Film grid: cells around the circumference, interior nodes across the width (odd).
    eps_max : float
        Largest tabulated eccentricity; beyond it the model stops like contact does.
    n_eps : int
        Table nodes, uniform in s = -log(1 - eps).
    cavitation : {"gumbel", "reynolds"}
        Guembel (the paper's; exact in the velocities) or the Reynolds (Swift-Stieber)
        condition Pi >= 0 with a free boundary (a table over eps and the direction of the
        velocity combination; ~n_eps x n_psi solves to build).
    n_psi : int
        Reynolds condition only: table nodes over the direction angle psi.

    Examples
    --------
    >>> b = FiniteBearing(B_over_R=0.5)
    >>> b.model, b.eps_limit, b.cavitation
    ('finite', 0.95, 'gumbel')
    """

    B_over_R: float | None = None
    n_phi: int = 72
    n_z: int = 15
    eps_max: float = 0.95
    n_eps: int = 48
    cavitation: str = "gumbel"
    n_psi: int = 64
    model = "finite"
    dimensional_parameters = False
    eps_inclusive = True  # the table includes its end

    @property
    def code(self) -> int:
        """FINITE_GUMBEL or FINITE_SWIFT_STIEBER (:mod:`.codes`)."""
        return codes.FINITE_GUMBEL if self.cavitation == "gumbel" else codes.FINITE_SWIFT_STIEBER

    @property
    def eps_limit(self) -> float:
        """The table's end eps_max: a run-up stops there as contact."""
        return self.eps_max

    def __post_init__(self) -> None:
        if self.B_over_R is not None and not (
            isinstance(self.B_over_R, int | float) and math.isfinite(self.B_over_R)
            and self.B_over_R > 0
        ):  # fmt: skip
            raise ParameterError(
                f"FiniteBearing.B_over_R must be finite and > 0, got {self.B_over_R!r}"
            )
        for n in ("n_phi", "n_z", "n_eps", "n_psi"):
            v = getattr(self, n)
            if isinstance(v, bool) or not isinstance(v, int | np.integer) or not 0 < v <= 4096:
                raise ParameterError(f"FiniteBearing.{n} must be an integer in 1..4096, got {v!r}")
            object.__setattr__(self, n, int(v))
        if self.n_phi < 16 or self.n_z < 3 or self.n_z % 2 == 0:
            raise ParameterError(
                f"FiniteBearing grid: need n_phi >= 16 and an odd n_z >= 3, got "
                f"n_phi={self.n_phi!r}, n_z={self.n_z!r}"
            )
        if not (isinstance(self.eps_max, int | float) and 0.0 < self.eps_max < 0.999):
            raise ParameterError(
                f"FiniteBearing.eps_max must be in (0, 0.999), got {self.eps_max!r}"
            )
        if self.n_eps < 8:
            raise ParameterError(f"FiniteBearing.n_eps must be >= 8, got {self.n_eps!r}")
        if self.cavitation not in ("gumbel", "reynolds"):
            raise ParameterError(
                f"FiniteBearing.cavitation must be 'gumbel' or 'reynolds', got {self.cavitation!r}"
            )
        if self.n_psi < 8:
            raise ParameterError(f"FiniteBearing.n_psi must be >= 8, got {self.n_psi!r}")

    def table(self) -> np.ndarray:
        """The kernel's table (built once per process and cached on disk).

        Returns
        -------
        numpy.ndarray
            The flat table the compiled kernel reads (:mod:`.finite_tables`), cached in
            ``~/.cache/liquidrotor`` (``$LIQUIDROTOR_CACHE``).

        Raises
        ------
        ParameterError
            If ``B_over_R`` is not set.

        Examples
        --------
        >>> FiniteBearing(B_over_R=0.5, n_phi=16, n_z=3, n_eps=8).table().ndim  # a small grid
        1
        """
        from .finite_tables import table

        if self.B_over_R is None:
            raise ParameterError(
                "FiniteBearing.B_over_R is not set (give it, or use a Dimensional rotor)"
            )
        return table(
            self.B_over_R, self.n_phi, self.n_z, self.eps_max, self.n_eps, self.cavitation,
            self.n_psi,
        )  # fmt: skip

    def kernel_data(self, *, force_scale, lscale, velocity_scale) -> np.ndarray:
        """The table (in the short bearing's force units: the scales do not enter).

        Parameters
        ----------
        force_scale : float
            Unused (:meth:`BearingModel.kernel_data`).
        lscale : float
            Unused.
        velocity_scale : float
            Unused.

        Returns
        -------
        numpy.ndarray
            :meth:`table`.

        Raises
        ------
        ParameterError
            If ``B_over_R`` is not set.

        Examples
        --------
        >>> b = FiniteBearing(B_over_R=0.5, n_phi=16, n_z=3, n_eps=8)
        >>> d = b.kernel_data(force_scale=1.0, lscale=1.0, velocity_scale=1.0)
        >>> bool((d == b.table()).all())
        True
        """
        return self.table()

    def complete(self, *, units, B_over_R=None, R_over_C=None) -> FiniteBearing:
        """Take the rotor's B_B / R_B (refusing a different one).

        Parameters
        ----------
        units : {"SI", "dimensionless"}
            The rotor's unit system (either is accepted).
        B_over_R : float, optional
            B_B / R_B of a Dimensional rotor; None for a Dimensionless one, which then needs
            the field set.
        R_over_C : float, optional
            Unused.

        Returns
        -------
        FiniteBearing
            With ``B_over_R`` filled in.

        Raises
        ------
        ParameterError
            If the field differs from the rotor's ratio, or neither gives one.

        Examples
        --------
        >>> FiniteBearing().complete(units="SI", B_over_R=0.5).B_over_R
        0.5
        """
        if B_over_R is None:
            if self.B_over_R is None:
                raise ParameterError(
                    "bearing: a Dimensionless rotor needs FiniteBearing(B_over_R=...)"
                )
            return self
        if self.B_over_R is None:
            return _replace(self, B_over_R=B_over_R)
        if not math.isclose(self.B_over_R, B_over_R, rel_tol=1e-9):
            raise ParameterError(
                f"bearing: FiniteBearing.B_over_R = {self.B_over_R!r} differs from "
                f"B_B / R_B = {B_over_R!r}; leave it out for a Dimensional rotor"
            )
        return self

    def static_journal(self, S_m: float) -> tuple[float, float]:
        """Eccentricity where S_m |f(eps, 0)| = 1 on the table, attitude from the force.

        Parameters
        ----------
        S_m : float
            Modified Sommerfeld number sigma omega_bar.

        Returns
        -------
        tuple of float
            (x_B, y_B) in clearances.

        Raises
        ------
        ParameterError
            If the film cannot carry the load within the table (eps <= eps_max).

        Examples
        --------
        >>> import math
        >>> x, y = FiniteBearing(B_over_R=0.5, n_phi=16, n_z=3, n_eps=8).static_journal(1.0)
        >>> round(math.hypot(x, y), 2)  # coarse grid; the short bearing's is 0.41
        0.44
        """
        from .dispatch import bearing_force

        def force(e):
            fx, fy = bearing_force(self, e, 0.0)
            return float(fx), float(fy)

        lim = self.eps_limit
        if S_m * math.hypot(*force(lim)) < 1.0:
            raise ParameterError(
                f"the finite bearing cannot carry the load within its table (eps <= {lim}): "
                f"S_m = {S_m:.4g} is too small; raise FiniteBearing.eps_max"
            )
        eps = brentq(lambda e: S_m * math.hypot(*force(e)) - 1.0, 0.0, lim, xtol=1e-14)
        fr, ft = force(eps)
        gamma = math.pi - math.atan2(ft, fr)
        return eps * math.cos(gamma), eps * math.sin(gamma)


def _replace(b, **kw):
    import dataclasses

    return dataclasses.replace(b, **kw)
