"""The Hopf point of the balanced rotor (the oil-whirl onset) and its criticality.

At the onset speed omega_H of :func:`~liquidrotor.balanced_stability` a complex pair of the
linearised constant-speed system (15a) without imbalance, z' = f(z) in tau = omega t, crosses the
imaginary axis: A q = i w q with w = the whirl ratio (the whirl frequency over the rotor
frequency). Its first Lyapunov coefficient l1 (Kuznetsov 2013, eq. 3.20, see
:func:`liquidrotor.continuation.normal_forms.hopf_coefficient`) decides what the rotor does there:

* l1 < 0, supercritical: a stable whirl cycle grows from zero amplitude above omega_H,
  |y| = sqrt(-alpha / (w l1)) in the coordinate y = p^H (z - z_eq) of the critical mode,
  alpha = Re lambda ~ alpha' (omega_bar - omega_H);
* l1 > 0, subcritical: an unstable cycle of that size exists *below* omega_H; above it the
  rotor jumps to a large whirl, and when the speed falls it stays there down to the fold of the
  whirl cycle (:func:`liquidrotor.continue_whirl_cycle`): the hysteresis loop of oil whirl.

f is the rotor's structure's (:class:`~liquidrotor.model.ConstantSpeedSystem`: the matrices of
:func:`~liquidrotor.model.structure_of` in Table 1's units at omega_bar and its film station's
force through the compiled bearing dispatcher, the equations its forced orbits and whirl cycles
solve). Its Jacobian is analytic (the film's from the bearing kernel); the second and third
derivatives are central differences of it along Re q and Im q (step 1e-4 in clearance units,
checked at twice the step: ``error``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..continuation.normal_forms import (
    Derivatives,
    NormalForm,
    eigen_triplet,
    hopf_coefficient,
    normal_form,
)
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless
from ..model.systems import ConstantSpeedSystem
from .linear import equilibrium

__all__ = ["HopfPoint", "hopf_point"]


@dataclass(frozen=True)
class HopfPoint:
    """The critical mode and the first Lyapunov coefficient at a Hopf point of the balanced rotor.

    Attributes
    ----------
    omega_bar : float
        The Hopf (onset) speed.
    frequency : float
        Im lambda in tau = omega t: the whirl frequency over the rotor frequency.
    state : numpy.ndarray
        The equilibrium z_eq (clearance units, d/dtau).
    q, p : numpy.ndarray
        Critical eigenvector (|q| = 1) and adjoint vector (p^H q = 1).
    alpha_prime : float
        d Re(lambda) / d omega_bar at the point (tau units).
    normal_form : NormalForm
        l1 with its error estimate and criticality.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> empty = lr.presets.paper().variant("empty")
    >>> h = lr.hopf_point(empty, lr.balanced_stability(empty, 2.0, 3.5, n=6).omega)
    >>> round(h.lyapunov, 4), h.criticality  # l1 > 0: an unstable cycle below the onset
    (0.0218, 'subcritical')
    """

    omega_bar: float
    frequency: float
    state: np.ndarray
    q: np.ndarray
    p: np.ndarray
    alpha_prime: float
    normal_form: NormalForm

    @property
    def lyapunov(self) -> float:
        """The first Lyapunov coefficient l1 (its definition in ``normal_form.definition``)."""
        return self.normal_form.coefficient

    @property
    def criticality(self) -> str:
        """ "supercritical" (l1 < 0), "subcritical" (l1 > 0) or "degenerate"."""
        return self.normal_form.criticality

    def amplitude(self, omega_bar: float) -> float:
        """Predicted |y| of the whirl cycle at omega_bar (NaN on the side without a cycle).

        From the normal form: |y|^2 = -alpha' (omega_bar - omega_H) / (omega l1).

        Parameters
        ----------
        omega_bar : float
            A speed near the Hopf point.

        Returns
        -------
        float
            Amplitude of the critical mode's coordinate (clearance units), or NaN.

        Examples
        --------
        >>> import math
        >>> import liquidrotor as lr
        >>> empty = lr.presets.paper().variant("empty")
        >>> h = lr.hopf_point(empty, lr.balanced_stability(empty, 2.0, 3.5, n=6).omega)
        >>> math.isnan(h.amplitude(h.omega_bar + 0.01)), h.amplitude(h.omega_bar - 0.01) > 0
        (True, True)
        """
        alpha = self.alpha_prime * (float(omega_bar) - self.omega_bar)
        r2 = -alpha / (self.frequency * self.lyapunov)
        return math.sqrt(r2) if r2 > 0 else math.nan

    def cycle_guess(self, amplitude: float):
        """(state at tau = 0, period in tau, omega_bar) of the predicted cycle, |y| = amplitude.

        The start of the whirl-cycle continuation (:func:`liquidrotor.continue_whirl_cycle`).

        Parameters
        ----------
        amplitude : float
            |y| of the critical mode, clearance units.

        Returns
        -------
        tuple
            (state z0, period 2 pi / frequency in tau, omega_bar of the cycle).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> empty = lr.presets.paper().variant("empty")
        >>> h = lr.hopf_point(empty, lr.balanced_stability(empty, 2.0, 3.5, n=6).omega)
        >>> z0, period, w = h.cycle_guess(0.1)
        >>> z0.shape, round(period / 6.283185307179586, 2), w < h.omega_bar
        ((8,), 2.0, True)
        """
        dw = -(amplitude**2) * self.frequency * self.lyapunov / self.alpha_prime
        z0 = self.state + 2.0 * amplitude * self.q.real
        return z0, 2.0 * math.pi / self.frequency, self.omega_bar + dw


def _system(q: Dimensionless, w: float) -> ConstantSpeedSystem:
    return ConstantSpeedSystem(q.replace(rho=0.0), w)


def _critical(A: np.ndarray) -> complex:
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    return complex(lam[np.argmax(lam.real)])


def hopf_point(p: Dimensional | Dimensionless, omega_bar: float) -> HopfPoint:
    """The critical mode and l1 of the balanced rotor at a Hopf point omega_bar.

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor (its imbalance is ignored).
    omega_bar : float
        The onset speed (e.g. ``balanced_stability(p).omega``).

    Returns
    -------
    HopfPoint

    Raises
    ------
    ValueError
        If the least stable eigenvalue at omega_bar is not a complex pair near the imaginary
        axis (not a Hopf point).

    Examples
    --------
    >>> from liquidrotor import presets, balanced_stability
    >>> st = balanced_stability(presets.paper().variant("empty"), 2.0, 3.5, n=6)
    >>> h = hopf_point(presets.paper().variant("empty"), st.omega)
    >>> h.criticality, round(h.frequency, 2)  # oil whirl at half the rotor speed
    ('subcritical', 0.5)
    """
    q = as_dimensionless(p).replace(rho=0.0)
    w = float(omega_bar)
    sys = _system(q, w)
    z0 = equilibrium(q, w).state

    def jac(z):
        return sys._eval(0.0, z, True)[1]

    A = jac(z0)
    lam = _critical(A)
    if abs(lam.real) > 1e-6 * abs(lam):
        raise ValueError(
            f"omega_bar = {w:.8g} is not a Hopf point: the least stable pair is {lam:.4g} "
            "(tau units); locate the onset first (balanced_stability)"
        )
    d = Derivatives(jac, z0, A)
    _, qv, pv = eigen_triplet(A, 1j * lam.imag)
    h = 1e-6 * max(1.0, w)
    up = _critical(_system(q, w + h)._eval(0.0, equilibrium(q, w + h).state, True)[1])
    dn = _critical(_system(q, w - h)._eval(0.0, equilibrium(q, w - h).state, True)[1])
    nf = normal_form("l1", lambda dd: hopf_coefficient(dd, lam.imag, qv, pv), d)
    return HopfPoint(w, lam.imag, z0, qv, pv, (up.real - dn.real) / (2 * h), nf)
