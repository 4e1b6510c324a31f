"""Rigid bearing: the journals held at the bearing centre (the fixed-bearing rotor)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import codes
from .base import BearingModel

__all__ = ["RigidBearing"]


@dataclass(frozen=True)
class RigidBearing(BearingModel):
    """Journals held at the bearing centre: the rotor of the fixed-bearing eigenfrequencies.

    The compiled equations pin the journal (x_B'' = -(x_B + 2 x_B'), which keeps x_B = 0 from
    rest); there is no film, so no linearised coefficients.

    Examples
    --------
    >>> RigidBearing().static_journal(1.0)
    (0.0, 0.0)
    """

    model = "rigid"
    dimensional_parameters = False
    code = codes.RIGID
    has_film = False

    def kernel_data(self, *, force_scale, lscale, velocity_scale) -> np.ndarray:
        """No data (:meth:`BearingModel.kernel_data`): the kernel pins the journal.

        Parameters
        ----------
        force_scale : float
            Unused: there is no film force.
        lscale : float
            Unused.
        velocity_scale : float
            Unused.

        Returns
        -------
        numpy.ndarray
            One zero (the dispatcher's data array is never empty).

        Examples
        --------
        >>> RigidBearing().kernel_data(force_scale=1.0, lscale=1.0, velocity_scale=1.0)
        array([0.])
        """
        return np.zeros(1)

    def static_journal(self, S_m: float) -> tuple[float, float]:
        """The centre (:meth:`BearingModel.static_journal`): the journal does not move.

        Parameters
        ----------
        S_m : float
            Modified Sommerfeld number (unused).

        Returns
        -------
        tuple of float
            (0.0, 0.0).

        Examples
        --------
        >>> RigidBearing().static_journal(3.0)
        (0.0, 0.0)
        """
        return 0.0, 0.0
