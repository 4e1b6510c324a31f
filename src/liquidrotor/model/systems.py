"""The rotor's first-order systems as Python objects: ``rhs`` and ``jac`` in solve_ivp's convention.

* :class:`ConstantSpeedSystem` - dimensionless, constant omega_bar, time tau (eq. 15a);
* :class:`DimensionalSystem` - SI units with a prescribed rotor angle (eqs. 11a,b).

Both wrap the compiled kernels of :mod:`.kernels`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..bearings import bearing_scale
from ..bearings.dispatch import kernel_data
from ..errors import BearingContactError
from .kernels import STATUS_OK, rhs_dimensional, rhs_dimensionless
from .matrices import DOFS, matrices
from .parameters import Dimensional, Dimensionless

__all__ = ["ConstantSpeedSystem", "DimensionalSystem"]


def _contact_error(z: np.ndarray, lscale: float, bearing):
    eps = math.hypot(z[0], z[1]) / lscale
    rel = "<=" if bearing.eps_inclusive else "<"
    return BearingContactError(
        f"journal eccentricity eps_B = {eps:.6g} outside the {bearing.model} bearing model's "
        f"domain (eps_B {rel} {bearing.eps_limit:g})"
        + (": the journal touches the bearing wall" if bearing.eps_limit == 1.0 else "")
    )


@dataclass(frozen=True)
class ConstantSpeedSystem:
    """Dimensionless first-order system (a) at constant omega_bar, time tau (eq. 15a).

    States z = [x_B, y_B, x_D, y_D, (x_R, y_R), x_B', ...] in clearance units;
    ``rhs`` and ``jac`` follow the ``solve_ivp`` convention ``f(tau, z)``.

    Parameters
    ----------
    p : Dimensionless or Dimensional
        The rotor (converted to Table 1's groups).
    omega_bar : float
        Constant dimensionless speed (> 0).

    Raises
    ------
    ValueError
        For a speed that is not finite and > 0.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> sys = ConstantSpeedSystem(presets.paper().to_dimensionless(), 3.0)
    >>> sys.n_states
    12
    """

    p: Dimensionless
    omega_bar: float
    minv: np.ndarray = field(init=False, repr=False)
    Cm: np.ndarray = field(init=False, repr=False)
    K0: np.ndarray = field(init=False, repr=False)
    K1: np.ndarray = field(init=False, repr=False)
    grav: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        p = self.p.to_dimensionless()
        object.__setattr__(self, "p", p)
        w = float(self.omega_bar)
        if not (math.isfinite(w) and w > 0.0):
            raise ValueError(f"omega_bar must be a finite number > 0, got {self.omega_bar!r}")
        mats = matrices(p)
        w2 = w * w
        object.__setattr__(self, "minv", 1.0 / (np.diag(mats.M) * w2))
        object.__setattr__(self, "Cm", (mats.D + mats.G) * w)
        object.__setattr__(self, "K0", mats.K0 + w2 * mats.K2)  # speed-dependent ring spring
        object.__setattr__(self, "K1", mats.K1)
        object.__setattr__(self, "grav", mats.gravity.copy())

    @property
    def n_dof(self) -> int:
        """Number of coordinates: 6 (filled) or 4 (empty, equivalent mass)."""
        return self.minv.size

    @property
    def n_states(self) -> int:
        """Length of the state z = [x, x'], twice :attr:`n_dof`."""
        return 2 * self.minv.size

    @property
    def state_labels(self) -> tuple[str, ...]:
        """Names of the states: the coordinates of :data:`~liquidrotor.model.DOFS`, then their
        tau-derivatives (``"x_B'"``)."""
        d = DOFS[: self.n_dof]
        return d + tuple(s + "'" for s in d)

    @property
    def imbalance(self) -> float:
        """Amplitude m_e rho omega_bar^2 of the imbalance forcing."""
        return self.p.m_e * self.p.rho * self.omega_bar**2

    def args(self, rho: float | None = None) -> tuple:
        """Arguments of the compiled ``rhs_dimensionless`` after (tau, z).

        Parameters
        ----------
        rho : float, optional
            Imbalance e_D / C to use instead of the rotor's (0 for the balanced rotor).

        Returns
        -------
        tuple
            (minv, C, K0, K1, omega_bar, S_m, gravity, imbalance, bearing code, bearing
            data), in the kernel's order (:mod:`liquidrotor.model.kernels`).

        Examples
        --------
        >>> from liquidrotor import presets
        >>> sys = ConstantSpeedSystem(presets.paper(), 3.0)
        >>> a = sys.args(rho=0.0)
        >>> a[4], a[7]  # omega_bar and the imbalance amplitude m_e rho omega_bar^2
        (3.0, 0.0)
        """
        imb = self.imbalance if rho is None else self.p.m_e * rho * self.omega_bar**2
        w = float(self.omega_bar)
        fb = self.p.sigma * w
        code, data = kernel_data(self.p.bearing, force_scale=fb, lscale=1.0, velocity_scale=w)
        return (self.minv, self.Cm, self.K0, self.K1, w, fb, self.grav, imb, code, data)

    def _eval(self, tau, z, want_jac, rho=None):
        z = np.ascontiguousarray(z, dtype=float)
        dz = np.empty(self.n_states)
        jac = np.empty((self.n_states, self.n_states))
        st = rhs_dimensionless(float(tau), z, *self.args(rho), dz, jac, want_jac)
        if st != STATUS_OK:
            raise _contact_error(z, 1.0, self.p.bearing)
        return dz, jac

    def rhs(self, tau: float, z: np.ndarray) -> np.ndarray:
        """Right-hand side dz/dtau of eq. (15a) with the imbalance forcing at angle tau.

        Parameters
        ----------
        tau : float
            Dimensionless time omega t (the rotor angle), rad.
        z : numpy.ndarray
            State [x, x'] in clearance units (velocities d/dtau).

        Returns
        -------
        numpy.ndarray
            dz/dtau, shape (:attr:`n_states`,).

        Raises
        ------
        BearingContactError
            If the journal lies outside the bearing model's domain (eps_B >= 1).

        Examples
        --------
        >>> import numpy as np
        >>> from liquidrotor import presets
        >>> sys = ConstantSpeedSystem(presets.paper(), 3.0)
        >>> sys.rhs(0.0, np.zeros(sys.n_states)).shape
        (12,)
        """
        return self._eval(tau, z, False)[0]

    def jac(self, tau: float, z: np.ndarray) -> np.ndarray:
        """Analytic Jacobian d(dz/dtau)/dz of :meth:`rhs`.

        Parameters
        ----------
        tau : float
            Dimensionless time omega t, rad.
        z : numpy.ndarray
            State [x, x'] in clearance units.

        Returns
        -------
        numpy.ndarray
            Shape (:attr:`n_states`, :attr:`n_states`).

        Raises
        ------
        BearingContactError
            If the journal lies outside the bearing model's domain.

        Examples
        --------
        >>> import numpy as np
        >>> from liquidrotor import presets
        >>> sys = ConstantSpeedSystem(presets.paper(), 3.0)
        >>> sys.jac(0.0, np.zeros(sys.n_states)).shape
        (12, 12)
        """
        return self._eval(tau, z, True)[1]


@dataclass(frozen=True)
class DimensionalSystem:
    """Dimensional first-order system (b) in SI units with a prescribed rotor angle.

    States z = [x (m), x' (m/s), (phi_R, phi_R')] with the ring spin of eq. (11b)
    for a filled rotor. ``rhs(t, z, phi, omega, alpha)`` takes the rotor angle,
    speed and angular acceleration at t.

    Parameters
    ----------
    p : Dimensional
        The rotor in SI units.

    Raises
    ------
    TypeError
        For a rotor that is not :class:`~liquidrotor.Dimensional`.

    Examples
    --------
    >>> import numpy as np
    >>> from liquidrotor import presets
    >>> sys = DimensionalSystem(presets.paper())
    >>> sys.n_states, sys.state_labels[-1]
    (14, "phi_R'")
    >>> z = np.zeros(sys.n_states)
    >>> bool(sys.rhs(0.0, z, 0.0, 100.0, 0.0)[6] > 0)  # at rest the journal falls (x down)
    True
    """

    p: Dimensional
    minv: np.ndarray = field(init=False, repr=False)
    Cm: np.ndarray = field(init=False, repr=False)
    K0: np.ndarray = field(init=False, repr=False)
    K1: np.ndarray = field(init=False, repr=False)
    K2: np.ndarray = field(init=False, repr=False)
    grav: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if not isinstance(self.p, Dimensional):
            raise TypeError(
                "DimensionalSystem needs a Dimensional rotor (SI units); "
                f"got {type(self.p).__name__}"
            )
        mats = matrices(self.p)
        object.__setattr__(self, "minv", 1.0 / np.diag(mats.M))
        object.__setattr__(self, "Cm", mats.D + mats.G)
        object.__setattr__(self, "K0", mats.K0)
        object.__setattr__(self, "K1", mats.K1)
        object.__setattr__(self, "K2", mats.K2)
        object.__setattr__(self, "grav", mats.gravity.copy())

    @property
    def n_dof(self) -> int:
        """Number of coordinates: 6 (filled) or 4 (empty, equivalent mass)."""
        return self.minv.size

    @property
    def n_states(self) -> int:
        """Length of the state: 2 :attr:`n_dof`, plus the ring's spin angle and rate if filled."""
        return 2 * self.n_dof + (2 if self.p.is_filled else 0)

    @property
    def state_labels(self) -> tuple[str, ...]:
        """Names of the states: coordinates, their time derivatives, (``"phi_R"``,
        ``"phi_R'"``)."""
        d = DOFS[: self.n_dof]
        extra = ("phi_R", "phi_R'") if self.p.is_filled else ()
        return d + tuple(s + "'" for s in d) + extra

    @property
    def spin_rate(self) -> float:
        """Relaxation rate xi L R_R^2 / J_R of the ring's spin towards the rotor's (eq. 11b),
        1/s (0 for an empty rotor)."""
        p = self.p
        return p.xi * p.L * p.R_R**2 / p.J_R if p.is_filled else 0.0

    def args(self) -> tuple:
        """Arguments of the compiled ``rhs_dimensional`` after (t, z, phi, omega, alpha).

        Returns
        -------
        tuple
            (minv, C, K0, K1, K2, bearing force scale, C, gravity, m_e e_D, spin rate,
            bearing code, bearing data), in the kernel's order (:mod:`liquidrotor.model.kernels`).

        Examples
        --------
        >>> from liquidrotor import presets
        >>> a = DimensionalSystem(presets.paper()).args()
        >>> a[6]  # the clearance C, m
        1e-05
        """
        p = self.p
        fb = bearing_scale(p.R_B, p.B_B, p.C, p.eta_B)
        code, data = kernel_data(p.bearing, force_scale=fb, lscale=p.C, velocity_scale=1.0)
        return (
            self.minv, self.Cm, self.K0, self.K1, self.K2, fb, p.C, self.grav, p.m_e * p.e_D,
            self.spin_rate, code, data,
        )  # fmt: skip

    def _eval(self, t, z, phi, omega, alpha, want_jac):
        z = np.ascontiguousarray(z, dtype=float)
        dz = np.empty(self.n_states)
        jac = np.empty((self.n_states, self.n_states))
        st = rhs_dimensional(
            float(t), z, float(phi), float(omega), float(alpha), *self.args(), dz, jac, want_jac
        )
        if st != STATUS_OK:
            raise _contact_error(z, self.p.C, self.p.bearing)
        return dz, jac

    def rhs(self, t, z, phi, omega, alpha) -> np.ndarray:
        """Right-hand side dz/dt of eqs. (11a, b) in SI units.

        Parameters
        ----------
        t : float
            Time, s.
        z : numpy.ndarray
            State: positions (m), velocities (m/s), and for a filled rotor the ring's spin
            angle (rad) and rate (rad/s).
        phi : float
            Rotor angle phi_D at t, rad (the imbalance direction).
        omega : float
            Rotor speed phi_D' at t, rad/s.
        alpha : float
            Angular acceleration phi_D'' at t, rad/s^2.

        Returns
        -------
        numpy.ndarray
            dz/dt, shape (:attr:`n_states`,).

        Raises
        ------
        BearingContactError
            If the journal lies outside the bearing model's domain.

        Examples
        --------
        >>> import numpy as np
        >>> from liquidrotor import presets
        >>> sys = DimensionalSystem(presets.paper())
        >>> float(sys.rhs(0.0, np.zeros(sys.n_states), 0.0, 0.0, 0.0)[6])  # x_B'' = g at rest
        9.81
        """
        return self._eval(t, z, phi, omega, alpha, False)[0]

    def jac(self, t, z, phi, omega, alpha) -> np.ndarray:
        """Analytic Jacobian d(dz/dt)/dz of :meth:`rhs`.

        Parameters
        ----------
        t : float
            Time, s.
        z : numpy.ndarray
            State in SI units (see :meth:`rhs`).
        phi : float
            Rotor angle, rad.
        omega : float
            Rotor speed, rad/s.
        alpha : float
            Angular acceleration, rad/s^2.

        Returns
        -------
        numpy.ndarray
            Shape (:attr:`n_states`, :attr:`n_states`).

        Raises
        ------
        BearingContactError
            If the journal lies outside the bearing model's domain.

        Examples
        --------
        >>> import numpy as np
        >>> from liquidrotor import presets
        >>> sys = DimensionalSystem(presets.paper())
        >>> sys.jac(0.0, np.zeros(sys.n_states), 0.0, 600.0, 0.0).shape
        (14, 14)
        """
        return self._eval(t, z, phi, omega, alpha, True)[1]
