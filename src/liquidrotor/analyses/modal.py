"""The rotor linearised about its static equilibrium: modes, whirl directions, forced response.

At constant speed omega_bar the balanced rotor rests at the equilibrium of
:func:`~liquidrotor.analyses.linear.equilibrium` (the journal where the film carries the weight,
eq. 15a with rho = 0). Linearised there, the first-order system of
:class:`~liquidrotor.model.ConstantSpeedSystem` (the equations of the rotor's structure,
:func:`~liquidrotor.model.structure_of` in Table 1's units) reads z' = A z (time tau = omega t):
the journal masses on the linearised film (the bearing model's stiffness and damping), the disk
on the shaft and, when filled, the ring with its circulatory coupling (eqs. 16-18). Its
eigenvalues, scaled to units of sqrt(g/C) (lambda_bar = omega_bar lambda_tau, as in
:func:`linear_eigenvalues`), give the damped natural frequency Im(lambda_bar), the damping
ratio -Re/|lambda| and the logarithmic decrement -2 pi Re/Im of every mode.

A bearing without a film (:class:`~liquidrotor.RigidBearing`) pins the journal: its states are
removed, leaving the rotor on rigid supports (the Laval rotor of section 3).

Whirl direction: a mode's coordinates (x_k, y_k) of each station (journal, disk, ring) split
into a forward circle (x + i y)/2 e^{i w t} turning with the rotor (from x towards y) and a
backward circle (x - i y)/2 e^{-i w t}; the mode's forward fraction is the forward part of the
sum of squares over the stations (1 forward, 0 backward). Without gyroscopic or anisotropic
terms forward and backward modes have equal frequencies; such a double eigenvalue's eigenspace
is rotated into its pure forward and backward members, so the direction is always defined.

Unbalance (1x) response: the imbalance m_e rho omega_bar^2 (cos tau, sin tau) on the disk is
Re(b e^{i tau}) with b = (1, -i) on the disk's accelerations; the steady response is
Re(Z e^{i tau}) with Z = (i I - A)^{-1} b.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.matrices import DOFS
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless
from ..model.systems import ConstantSpeedSystem
from .linear import equilibrium

__all__ = ["LinearisedRotor", "Modes", "linearise", "modes_of"]


@dataclass(frozen=True)
class LinearisedRotor:
    """z' = A z (+ b e^{i tau}) of the rotor at one speed, in tau = omega t and clearances.

    Attributes
    ----------
    omega_bar : float
    A : numpy.ndarray
        (2 n, 2 n) first-order matrix, states [x, x'] of ``dofs``.
    b : numpy.ndarray
        Complex forcing of the rotor's imbalance (zero for rho = 0).
    dofs : tuple of str
        Coordinates kept (the journal's are removed when a rigid bearing pins it).
    """

    omega_bar: float
    A: np.ndarray
    b: np.ndarray
    dofs: tuple[str, ...]

    @property
    def n_dof(self) -> int:
        return len(self.dofs)

    def unbalance(self) -> np.ndarray:
        """Complex 1x amplitudes of the coordinates (clearances): x = Re(X e^{i tau})."""
        n2 = self.A.shape[0]
        Z = np.linalg.solve(1j * np.eye(n2) - self.A, self.b)
        return Z[: self.n_dof]


def linearise(p: Dimensional | Dimensionless, omega_bar: float) -> LinearisedRotor:
    """The rotor linearised about its static equilibrium at omega_bar.

    Examples
    --------
    >>> from liquidrotor import presets, RigidBearing
    >>> lin = linearise(presets.paper().variant("empty").replace(bearing=RigidBearing()), 3.0)
    >>> lin.dofs, lin.A.shape
    (('x_D', 'y_D'), (4, 4))
    """
    q = as_dimensionless(p)
    eq = equilibrium(q, omega_bar)
    sys = ConstantSpeedSystem(q, eq.omega_bar)
    A = sys.jac(0.0, eq.state)
    n = sys.n_dof
    b = sys.imbalance_forcing()
    keep = np.arange(2 * n)
    dofs = DOFS[:n]
    if not q.bearing.has_film:  # journal pinned at the centre: the rotor on rigid supports
        keep = np.array([i for i in range(2 * n) if i % n >= 2])
        dofs = dofs[2:]
    return LinearisedRotor(eq.omega_bar, A[np.ix_(keep, keep)], b[keep], dofs)


@dataclass(frozen=True)
class Modes:
    """Eigen-solution of a :class:`LinearisedRotor`, oscillating modes by ascending frequency.

    Attributes
    ----------
    eigenvalues : numpy.ndarray
        Every eigenvalue, units sqrt(g/C), by descending real part.
    frequency : numpy.ndarray
        Damped natural frequencies Im(lambda_bar) > 0 of the oscillating modes, ascending.
    growth : numpy.ndarray
        Their real parts (negative: decaying).
    forward : numpy.ndarray
        Their forward fractions (1 forward whirl, 0 backward).
    shapes : numpy.ndarray
        Their mode shapes (positions of ``dofs``), normalised to unit length.
    """

    eigenvalues: np.ndarray
    frequency: np.ndarray
    growth: np.ndarray
    forward: np.ndarray
    shapes: np.ndarray

    @property
    def log_dec(self) -> np.ndarray:
        """Logarithmic decrement -2 pi Re(lambda) / Im(lambda) of each oscillating mode."""
        return -2.0 * np.pi * self.growth / self.frequency

    @property
    def damping_ratio(self) -> np.ndarray:
        """-Re(lambda) / |lambda| of each oscillating mode."""
        return -self.growth / np.hypot(self.growth, self.frequency)

    @property
    def max_growth(self) -> float:
        """Largest real part of all eigenvalues (oscillating or not)."""
        return float(self.eigenvalues.real.max())


def _circular(shape: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Forward and backward circle amplitudes (x + i y)/2, (x - i y)/2 of each station."""
    x, y = shape[0::2], shape[1::2]
    return (x + 1j * y) / 2.0, (x - 1j * y) / 2.0


def _forward_fraction(shape: np.ndarray) -> float:
    f, b = _circular(shape)
    sf, sb = float(np.sum(np.abs(f) ** 2)), float(np.sum(np.abs(b) ** 2))
    return sf / (sf + sb) if sf + sb > 0 else 0.5


def _split_directions(V: np.ndarray, n: int) -> np.ndarray:
    """Rotate the eigenvectors of one multiple eigenvalue into pure forward/backward members.

    Maximises and minimises the forward fraction v^H F v / v^H N v over span(V), a Hermitian
    generalized eigenproblem in the basis V (F: forward part of the positions, N: positions).
    """
    import scipy.linalg

    P = V[:n]
    f = (P[0::2] + 1j * P[1::2]) / 2.0
    b = (P[0::2] - 1j * P[1::2]) / 2.0
    F = f.conj().T @ f
    N = F + b.conj().T @ b
    _, c = scipy.linalg.eigh(F, N)
    return V @ c


def modes_of(lin: LinearisedRotor, cluster_tol: float = 1e-7) -> Modes:
    """Eigenvalues, damped frequencies, damping and whirl directions of a linearised rotor.

    Examples
    --------
    >>> from liquidrotor import presets, RigidBearing
    >>> p = presets.paper().variant("empty").replace(bearing=RigidBearing())
    >>> m = modes_of(linearise(p, 3.0))
    >>> m.frequency.round(3), m.forward.round(3)
    (array([4.52, 4.52]), array([0., 1.]))
    """
    lam, vec = np.linalg.eig(lin.A)
    lam = lam * lin.omega_bar
    n = lin.n_dof
    order = np.argsort(-lam.real, kind="stable")
    lam, vec = lam[order], vec[:, order]
    scale = max(float(np.abs(lam).max()), 1e-300)
    osc = np.flatnonzero(lam.imag > cluster_tol * scale)
    osc = osc[np.argsort(lam.imag[osc], kind="stable")]
    shapes = vec[:n, osc].copy()
    i = 0
    while i < osc.size:  # clusters of (numerically) equal eigenvalues
        j = i + 1
        while j < osc.size and abs(lam[osc[j]] - lam[osc[i]]) <= 1e-7 * scale:
            j += 1
        if j - i > 1:
            V = _split_directions(vec[:, osc[i:j]], n)
            shapes[:, i:j] = V[:n]
        i = j
    shapes = shapes / np.maximum(np.linalg.norm(shapes, axis=0), 1e-300)
    fwd = np.array([_forward_fraction(shapes[:, k]) for k in range(osc.size)])
    return Modes(lam, lam.imag[osc], lam.real[osc], fwd, shapes)
