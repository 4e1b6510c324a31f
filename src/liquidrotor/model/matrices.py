"""The matrices of the equations of motion, eqs. (12)-(14) (SI) and (16)-(18) (dimensionless).

Coordinates x = [x_B, y_B, x_D, y_D, x_R, y_R] (empty rotor: the first four). Eq. (11a),

    M x'' + (D + G) x' + (K + Z) x = f(t, x, x'),   K + Z = K0 + omega K1 + omega^2 K2,

with the ring coupling blocks of :mod:`.ring` (K2: the speed-dependent ring spring k_R2 of
the variant fitted to the continuous liquid model; zero in the paper's model).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .parameters import Dimensional, Dimensionless
from .ring import ring_blocks

__all__ = ["DOFS", "Matrices", "matrices"]

#: Names of the coordinates of a filled rotor (an empty one has the first four).
DOFS = ("x_B", "y_B", "x_D", "y_D", "x_R", "y_R")


@dataclass(frozen=True)
class Matrices:
    """M, D, G and K + Z = K0 + omega K1 of eqs. (12)-(14) (SI) or (16)-(18) (dimensionless).

    Attributes
    ----------
    M, D, G, K0, K1 : numpy.ndarray
        n x n with n = 6 (filled) or 4 (empty, equivalent mass); rows 1-2 (journal)
        of D and G are zero (ERRATA.md no. 6).
    K2 : numpy.ndarray
        The speed-squared stiffness (ring spring k_R2 omega^2; zero unless the variant is used).
    gravity : numpy.ndarray
        The constant part of f: [m_B, 0, m_D, 0, m_R, 0] times g (SI) or times 1.
    dofs : tuple of str
        Names of the coordinates.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> m = matrices(presets.paper())
    >>> m.M.shape, m.dofs[-1]
    ((6, 6), 'y_R')
    """

    M: np.ndarray
    D: np.ndarray
    G: np.ndarray
    K0: np.ndarray
    K1: np.ndarray
    gravity: np.ndarray
    dofs: tuple[str, ...]
    K2: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.K2 is None:
            object.__setattr__(self, "K2", np.zeros_like(self.K0))

    def K(self, omega: float) -> np.ndarray:
        """Symmetric stiffness of eq. (14) with k~ = k_R + k_R2 omega^2 + zeta L omega.

        Parameters
        ----------
        omega : float
            Rotor speed: rad/s for SI matrices, omega_bar for Table 1's (the speed the
            matrices were built for).

        Returns
        -------
        numpy.ndarray
            K(omega), n x n, symmetric (N/m, or units of m g / C).

        Examples
        --------
        >>> import numpy as np
        >>> from liquidrotor import presets
        >>> m = matrices(presets.paper().to_dimensionless())
        >>> bool(np.allclose(m.K(3.0) + m.Z(3.0), m.K0 + 3.0 * m.K1))
        True
        """
        k1 = 0.5 * (self.K1 + self.K1.T)
        return self.K0 + omega * k1 + omega * omega * self.K2

    def Z(self, omega: float) -> np.ndarray:
        """Skew-symmetric circulatory matrix of eq. (14) (from xi L omega).

        Parameters
        ----------
        omega : float
            Rotor speed (rad/s for SI matrices, omega_bar for Table 1's).

        Returns
        -------
        numpy.ndarray
            Z(omega), n x n, skew-symmetric; zero for an empty rotor.

        Examples
        --------
        >>> from liquidrotor import presets
        >>> z = matrices(presets.paper()).Z(100.0)
        >>> bool((z == -z.T).all()), bool(z.any())
        (True, True)
        """
        return omega * 0.5 * (self.K1 - self.K1.T)


def _assemble(m_B, m_D, m_R, k_D, k_R, d_a, d_xi, d_zeta, g, k_R2=0.0) -> Matrices:
    n = 6 if m_R > 0.0 else 4
    M = np.diag([m_B, m_B, m_D, m_D, m_R, m_R][:n])
    D = np.zeros((n, n))
    G = np.zeros((n, n))
    K0 = np.zeros((n, n))
    K1 = np.zeros((n, n))
    K2 = np.zeros((n, n))
    shaft = k_D * np.kron(np.array([[1.0, -1.0], [-1.0, 1.0]]), np.eye(2))
    K0[:4, :4] += shaft
    D[2, 2] += d_a
    D[3, 3] += d_a
    if n == 6:
        blocks = ring_blocks(k_R, d_xi, d_zeta, k_R2)
        D[2:, 2:] += blocks["D"]
        G[2:, 2:] += blocks["G"]
        K0[2:, 2:] += blocks["K0"]
        K1[2:, 2:] += blocks["K1"]
        K2[2:, 2:] += blocks["K2"]
    grav = g * np.array([m_B, 0.0, m_D, 0.0, m_R, 0.0][:n])
    return Matrices(M, D, G, K0, K1, grav, DOFS[:n], K2)


def matrices(p: Dimensional | Dimensionless) -> Matrices:
    """The MDGKZ matrices of a rotor: eqs. (12)-(14) for :class:`Dimensional`, (16)-(18) otherwise.

    For a dimensionless rotor the entries are Table 1's groups and the
    equation reads M omega_bar^2 x'' + (D + G) omega_bar x' + (K0 + K1 omega_bar + K2 omega_bar^2) x
    = f (K2 from the speed-dependent ring spring k_R2; zero for the paper's model).

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor.

    Returns
    -------
    Matrices

    Raises
    ------
    TypeError
        For anything but a rotor.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> mats = matrices(presets.paper().to_dimensionless())
    >>> float(mats.M.trace()) == 2.0  # the groups m_i / m sum to one, each appears twice
    True
    """
    if isinstance(p, Dimensional):
        return _assemble(
            p.m_B, p.m_D, p.m_R, p.k_D, p.k_R or 0.0, p.d_a, p.d_xi, p.d_zeta, p.g, p.k_R2 or 0.0
        )
    if isinstance(p, Dimensionless):
        return _assemble(
            p.m_B,
            p.m_D,
            p.m_R,
            p.k_D,
            p.k_R or 0.0,
            p.d_a,
            p.d_xi or 0.0,
            p.d_zeta or 0.0,
            1.0,
            p.k_R2 or 0.0,
        )
    raise TypeError(f"expected Dimensional or Dimensionless, got {type(p).__name__}")
