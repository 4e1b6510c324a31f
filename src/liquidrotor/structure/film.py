r"""Nonlinear film-bearing stations: any journal-bearing model with its own geometry at a node.

A station holds a :class:`~liquidrotor.bearings.base.BearingModel` (short bearing with the
Guembel condition in closed form, finite-length tables, linear, contact, rigid) with its own
radius R, width B, radial clearance C and lubricant viscosity eta. With the journal centre
(x, y) relative to the bearing centre (m; x down, y horizontal, spin from x towards y) and its
velocity (x', y') (m/s), the film force on the journal is

.. math::

    F = \frac{\eta R B^3}{2 C^2}\, f\!\left(\frac{x}{C}, \frac{y}{C}, \frac{x'}{C},
        \frac{y'}{C};\ \Omega\right)\quad[\mathrm{N}],

f the model's dimensionless force (for the short bearing eqs. 6-8 of the paper, in
:mod:`liquidrotor.bearings.short`), Omega the rotor speed in rad/s. The force and its analytic
Jacobian come from the package's compiled dispatcher
(:func:`liquidrotor.bearings.dispatch.bearing_force`, the same code the run-ups integrate), so
d F / d(x, y) = (eta R B^3 / 2 C^3) d f / d(x/C, y/C) and likewise for the velocities. The
linearised coefficients about a journal state are K = -dF/d(x, y) (N/m) and
C = -dF/d(x', y') (N s/m), the convention of
:class:`~liquidrotor.structure.BearingElement` (force -K d - C d').

The eccentricity ratio is eps = |(x, y)| / C, the attitude angle the angle of the journal
centre from the load line +x (down) towards +y (the rotation), and the minimum film
h_min = C (1 - eps). A station may stand on a :class:`~liquidrotor.structure.Support`
(``link``): then (x, y) is the journal relative to the support.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..bearings.base import BearingModel
from ..bearings.dispatch import bearing_force
from ..bearings.short import bearing_scale
from ..errors import ParameterError
from ._checks import name, number

__all__ = ["FilmBearingStation"]


@dataclass(frozen=True)
class FilmBearingStation:
    """A nonlinear journal bearing at a shaft node: a bearing model with its own geometry.

    Parameters
    ----------
    node : str
        The shaft node of the journal.
    model : BearingModel
        The film model (e.g. :class:`liquidrotor.ShortBearing`, :class:`liquidrotor.FiniteBearing`;
        a finite bearing takes B / R from this station).
    R : float
        Bearing (journal) radius, m (> 0).
    B : float
        Bearing width (axial length), m (> 0).
    C : float
        Radial clearance, m (> 0).
    eta : float
        Lubricant dynamic viscosity, Pa s (> 0).
    link : str, optional
        The :class:`~liquidrotor.structure.Support` the bearing housing stands on (default:
        the ground).
    tag : str, optional
        A name for messages and tables (default ``"film@<node>"``).

    Raises
    ------
    ParameterError
        For a geometry or viscosity that is not finite and > 0, or a model that is not a
        :class:`~liquidrotor.bearings.base.BearingModel`; the message names the station.

    Examples
    --------
    Friswell's short bearing (D 100 mm, L 30 mm, c 0.1 mm, 0.1 Pa s) at 1500 rpm, journal
    at eps = 0.5 straight down:

    >>> import math, liquidrotor as lr
    >>> from liquidrotor.structure import FilmBearingStation
    >>> st = FilmBearingStation("n0", lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> Fx, Fy = st.force(0.5e-4, 0.0, speed=1500 * math.pi / 30)
    >>> round(Fx, 1), round(Fy, 1)  # 0.1 * 0.05 * 0.03**3 / 2e-8 * w * (-8/9, 1.2092)
    (-942.5, 1282.1)
    """

    node: str
    model: BearingModel
    R: float
    B: float
    C: float
    eta: float
    link: str | None = None
    tag: str | None = None

    def __post_init__(self) -> None:
        owner = f"FilmBearingStation {self.tag or 'at node ' + repr(self.node)}"
        name(owner, "node", self.node)
        if self.link is not None:
            name(owner, "link", self.link)
        if self.tag is None:
            object.__setattr__(self, "tag", f"film@{self.node}")
        if not isinstance(self.model, BearingModel):
            raise ParameterError(f"{owner}: model must be a BearingModel (e.g. ShortBearing()), "
                                 f"got {type(self.model).__name__}")  # fmt: skip
        for key, unit in (("R", "m"), ("B", "m"), ("C", "m"), ("eta", "Pa s")):
            v = number(owner, key, getattr(self, key), lo=0.0, strict=True, unit=unit)
            object.__setattr__(self, key, v)
        try:
            model = self.model.complete(units="SI", B_over_R=self.B / self.R,
                                        R_over_C=self.R / self.C)  # fmt: skip
        except ParameterError as exc:
            raise ParameterError(f"{owner}: {exc}") from None
        object.__setattr__(self, "model", model)

    @property
    def scale(self) -> float:
        """The force scale eta R B^3 / (2 C^2), N s (F = scale * f with f at w = Omega)."""
        return bearing_scale(self.R, self.B, self.C, self.eta)

    @property
    def pinned(self) -> bool:
        """Whether the model has no film and pins the journal at the centre (rigid bearing)."""
        return not self.model.has_film

    def _kernel(self, x, y, u, v, speed) -> np.ndarray:
        if self.pinned:
            raise ParameterError(f"FilmBearingStation {self.tag}: a {self.model.model} bearing "
                                 "has no film force (it pins the journal)")  # fmt: skip
        c = self.C
        fb = self.scale
        return bearing_force(self.model, x / c, y / c, u / c, v / c, float(speed),
                             with_jacobian=True, force_scale=fb, lscale=c)  # fmt: skip

    def force(self, x: float, y: float, u: float = 0.0, v: float = 0.0, *,
              speed: float) -> tuple[float, float]:  # fmt: skip
        """The film force on the journal, N.

        Parameters
        ----------
        x, y : float
            Journal centre relative to the bearing centre, m (x down).
        u, v : float, optional
            Journal velocity, m/s.
        speed : float
            Rotor speed Omega, rad/s.

        Returns
        -------
        Fx, Fy : float
            N.

        Raises
        ------
        BearingContactError
            Where the journal is outside the model's domain (eps >= 1 for the short bearing).
        ParameterError
            For a model without a film (rigid) or a non-finite input.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> st = FilmBearingStation("n0", lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
        >>> st.force(0.0, 0.0, speed=100.0)  # centred and at rest: no force
        (0.0, 0.0)
        """
        r = self._kernel(x, y, u, v, speed)
        fb = self.scale
        return float(fb * r[0]), float(fb * r[1])

    def jacobian(self, x: float, y: float, u: float = 0.0, v: float = 0.0, *,
                 speed: float) -> np.ndarray:  # fmt: skip
        """The analytic Jacobian d(Fx, Fy)/d(x, y, x', y') of :meth:`force`.

        Parameters
        ----------
        x, y : float
            Journal centre, m.
        u, v : float, optional
            Journal velocity, m/s.
        speed : float
            Rotor speed, rad/s.

        Returns
        -------
        numpy.ndarray
            2 x 4: rows Fx, Fy; columns x, y (N/m), x', y' (N s/m).

        Raises
        ------
        BearingContactError
            Outside the model's domain.
        ParameterError
            For a model without a film.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> st = FilmBearingStation("n0", lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
        >>> st.jacobian(0.0, 0.0, speed=100.0)[:, 2:].round(1).tolist()  # -pi scale / C
        [[-212057.5, 0.0], [0.0, -212057.5]]
        """
        r = self._kernel(x, y, u, v, speed)
        return (self.scale / self.C) * np.asarray(r[2:10], dtype=float).reshape(2, 4)

    def coefficients(self, x: float, y: float, *, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """Linearised stiffness and damping about a static journal position.

        Parameters
        ----------
        x, y : float
            Journal centre, m.
        speed : float
            Rotor speed, rad/s.

        Returns
        -------
        K, C : numpy.ndarray
            2 x 2 each (N/m, N s/m), with the force -K d - C d' as a
            :class:`~liquidrotor.structure.BearingElement`.

        Raises
        ------
        BearingContactError
            Outside the model's domain.
        ParameterError
            For a model without a film.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> st = FilmBearingStation("n0", lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
        >>> K, C = st.coefficients(0.0, 0.0, speed=100.0)
        >>> (K / 1e6 + 0.0).round(3).tolist()  # centred: pure cross-coupling pi/2 scale w / C
        [[0.0, 10.603], [-10.603, 0.0]]
        """
        J = self.jacobian(x, y, speed=speed)
        return -J[:, :2], -J[:, 2:]

    def describe(self, x: float, y: float) -> dict:
        """Eccentricity ratio, attitude angle and minimum film of a journal position.

        Parameters
        ----------
        x, y : float
            Journal centre, m.

        Returns
        -------
        dict
            ``eps`` (1), ``attitude`` (deg, from +x towards +y), ``h_min`` (m).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> st = FilmBearingStation("n0", lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
        >>> st.describe(0.0, 0.5e-4)
        {'eps': 0.5, 'attitude': 90.0, 'h_min': 5e-05}
        """
        e = math.hypot(x, y) / self.C
        return {"eps": e, "attitude": math.degrees(math.atan2(y, x)) if e > 0 else 0.0,
                "h_min": self.C * (1.0 - e)}  # fmt: skip
