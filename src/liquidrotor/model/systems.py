"""The rotor's first-order systems as Python objects: ``rhs`` and ``jac`` in solve_ivp's convention.

* :class:`ConstantSpeedSystem` - dimensionless, constant omega_bar, time tau (eq. 15a): the
  equations of the rotor's structure (:func:`~liquidrotor.model.structure_of` in Table 1's
  units: its matrices at the speed, its film station's force through the compiled bearing
  dispatcher), the ones the structure's linear views and forced orbits solve;
* :class:`DimensionalSystem` - SI units with a prescribed rotor angle (eqs. 11a,b).

:class:`DimensionalSystem` wraps the compiled kernels of :mod:`.kernels`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from ..bearings import bearing_scale
from ..bearings.dispatch import bearing_point, kernel_data
from ..errors import BearingContactError
from ..structure import Imbalance, Structure
from ..structure.statics import _selector, gravity_load
from .kernels import STATUS_OK, rhs_dimensional
from .matrices import DOFS, matrices
from .paper_structure import structure_of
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


class _Film(NamedTuple):
    """A film station of the system: its model's kernel data (built once: a model the compiled
    dispatcher does not know fails here), ``S`` (4 x 2 n) giving the journal's motion relative
    to its support in clearances, (X, Y, X', Y') = S z, ``gain`` = M^-1 B scale / omega_bar^2
    (n x 2: the accelerations of the film's force in its kernel's units) and ``cols`` scaling
    the kernel's Jacobian columns to d/dz (1 for positions, omega_bar for the velocities)."""

    model: object
    code: object
    data: np.ndarray
    S: np.ndarray
    gain: np.ndarray
    cols: np.ndarray

    @classmethod
    def of(cls, structure: Structure, st, minv: np.ndarray, w: float) -> _Film:
        n = structure.n_dof
        idx, sign = _selector(structure, st)
        B = np.zeros((sign.size, 2))
        B[0::2, 0], B[1::2, 1] = sign[0::2], sign[1::2]
        S = np.zeros((4, 2 * n))
        S[:2, idx] = S[2:, n + idx] = B.T / st.C
        code, data = kernel_data(st.model, force_scale=st.scale, lscale=st.C, velocity_scale=1.0)
        return cls(st.model, code, data, S, st.scale * (minv[:, idx] @ B),
                   np.array([1.0, 1.0, w, w]))  # fmt: skip


@dataclass(frozen=True)
class ConstantSpeedSystem:
    """Dimensionless first-order system (a) at constant omega_bar, time tau (eq. 15a).

    States z = [x_B, y_B, x_D, y_D, (x_R, y_R), x_B', ...] in clearance units, velocities
    d/dtau with tau = omega t (the rotor angle); ``rhs`` and ``jac`` follow the ``solve_ivp``
    convention ``f(tau, z)``.

    The equations are the rotor's structure's (:func:`~liquidrotor.model.structure_of` in
    Table 1's units, where the speed is omega_bar and the length C = 1): with its matrices at
    the speed, ``(M, C, G, K) = structure.matrices(omega_bar)``, its gravity load f_g, its
    film station's force F (the bearing model through the compiled dispatcher, as every view
    of a structure evaluates it) and the imbalance m_e rho on the disk,

        M w^2 x'' + (C + w G) w x' + K x = f_g + B F(x, w x'; w)
                                           + m_e rho w^2 (cos tau, sin tau) on the disk,

    w = omega_bar and ' = d/dtau: eq. (15a), whose K is K0 + w K1 + w^2 K2. The Jacobian is
    analytic (the film's from its kernel). A rigid bearing pins the journal with the rows
    x_B'' = -(x_B + 2 x_B'), as the structure's forced problem has them, so x_B = 0 from rest.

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
    >>> sys.n_states, sys.structure.dofs[:2]
    (12, ('journal.x', 'journal.y'))
    """

    p: Dimensionless
    omega_bar: float
    #: The rotor's structure in Table 1's units.
    structure: Structure = field(init=False, repr=False)
    #: M^-1 / omega_bar^2: forces (units m g) to accelerations d^2/dtau^2.
    minv: np.ndarray = field(init=False, repr=False)
    #: The linear part of dz/dtau = A z + c + ...: the structure's matrices at omega_bar.
    A: np.ndarray = field(init=False, repr=False)
    c: np.ndarray = field(init=False, repr=False)
    _films: tuple = field(init=False, repr=False)
    _pins: np.ndarray = field(init=False, repr=False)
    _disk: int = field(init=False, repr=False)
    _b: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        p = self.p.to_dimensionless()
        object.__setattr__(self, "p", p)
        w = float(self.omega_bar)
        if not (math.isfinite(w) and w > 0.0):
            raise ValueError(f"omega_bar must be a finite number > 0, got {self.omega_bar!r}")
        s = structure_of(p)
        M, C, G, K = s.matrices(w)
        n = s.n_dof
        minv = np.linalg.inv(M) / (w * w)
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -minv @ K
        A[n:, n:] = -w * (minv @ (C + w * G))
        c = np.concatenate([np.zeros(n), minv @ gravity_load(s, "across", 1.0, M=M)])
        films = tuple(_Film.of(s, st, minv, w) for st in s.films if not st.pinned)
        pins = [i for st in s.films if st.pinned for i in _selector(s, st)[0][:2]]
        for name, value in (("structure", s), ("minv", minv), ("A", A), ("c", c),
                            ("_films", films), ("_pins", np.array(pins, dtype=np.int64)),
                            ("_disk", s.dof_index("disk.x"))):  # fmt: skip
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_b", self.imbalance_forcing())

    @property
    def n_dof(self) -> int:
        """Number of coordinates: 6 (filled) or 4 (empty, equivalent mass)."""
        return self.structure.n_dof

    @property
    def n_states(self) -> int:
        """Length of the state z = [x, x'], twice :attr:`n_dof`."""
        return 2 * self.n_dof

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
        """The structure problem this system is: rotor structure, speed and imbalances.

        Parameters
        ----------
        rho : float, optional
            Imbalance e_D / C to use instead of the rotor's (0 for the balanced rotor).

        Returns
        -------
        tuple
            (:attr:`structure`, omega_bar, imbalances): the structure in Table 1's units, its
            speed (the structure's angular speed) and the
            :class:`~liquidrotor.structure.Imbalance` of the disk, m_e rho (none for rho = 0),
            as the structure's forced problem takes them.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> sys = ConstantSpeedSystem(presets.paper(), 3.0)
        >>> s, w, imbalances = sys.args(rho=0.0)
        >>> w, imbalances  # omega_bar and no imbalance
        (3.0, ())
        """
        me = self.p.m_e * (self.p.rho if rho is None else rho)
        imbs = (Imbalance("disk", me),) if me > 0.0 else ()
        return self.structure, float(self.omega_bar), imbs

    def imbalance_forcing(self, rho: float | None = None) -> np.ndarray:
        """The complex imbalance forcing b of dz/dtau = f(z) + Re(b e^{i tau}).

        Parameters
        ----------
        rho : float, optional
            Imbalance e_D / C to use instead of the rotor's.

        Returns
        -------
        numpy.ndarray
            Complex, shape (:attr:`n_states`,): m_e rho M^-1 (e_x - i e_y) on the accelerations
            d^2/dtau^2 (e_x, e_y the disk's coordinates), zero on the positions.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> q = presets.paper().variant("empty").to_dimensionless()
        >>> b = ConstantSpeedSystem(q, 3.0).imbalance_forcing()
        >>> bool(abs(b[6] - q.m_e * q.rho / q.m_D) < 1e-15), bool(abs(b[7] + 1j * b[6]) < 1e-15)
        (True, True)
        """
        me = self.p.m_e * (self.p.rho if rho is None else rho)
        n, i = self.n_dof, self._disk
        return np.concatenate([np.zeros(n), me * (self.minv[:, i] - 1j * self.minv[:, i + 1])]
                              ) * self.omega_bar**2  # fmt: skip

    def _eval(self, tau, z, want_jac, rho=None):
        z = np.ascontiguousarray(z, dtype=float)
        n, w = self.n_dof, float(self.omega_bar)
        b = self._b if rho is None else self.imbalance_forcing(rho)
        dz = self.A @ z + self.c + (b.real * math.cos(tau) - b.imag * math.sin(tau))
        jac = self.A.copy() if want_jac else np.empty((2 * n, 2 * n))
        for f in self._films:  # the journal relative to its support (if any), in clearances
            X, Y, U, V = f.S @ z
            if f.model.outside_domain(math.hypot(X, Y)):
                raise _contact_error(z, 1.0, self.p.bearing)
            r = bearing_point(f.code, f.data, X, Y, w * U, w * V, w)
            dz[n:] += f.gain @ r[:2]
            if want_jac:
                J = r[2:10].reshape(2, 4) * f.cols  # d/dx_tau = omega_bar d/du
                jac[n:] += f.gain @ (J @ f.S)
        for i in self._pins:  # a rigid bearing's journal: x'' = -(x + 2 x'), x = 0 from rest
            dz[n + i] = -(z[i] + 2.0 * z[n + i])
            if want_jac:
                jac[n + i] = 0.0
                jac[n + i, i], jac[n + i, n + i] = -1.0, -2.0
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
