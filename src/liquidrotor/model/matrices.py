"""The matrices of the equations of motion, eqs. (12)-(14) (SI) and (16)-(18) (dimensionless).

Coordinates x = [x_B, y_B, x_D, y_D, x_R, y_R] (empty rotor: the first four). Eq. (11a),

    M x'' + (D + G) x' + (K + Z) x = f(t, x, x'),   K + Z = K0 + omega K1 + omega^2 K2,

with the ring coupling blocks of :mod:`.ring` (K2: the speed-dependent ring spring k_R2 of
the variant fitted to the continuous liquid model; zero in the paper's model). The matrices are
those of the rotor's structure (:func:`~liquidrotor.model.paper_structure.structure_of`): the
journal and disk masses, the shaft spring, the external damper and the
:class:`~liquidrotor.structure.RingFilling`, assembled by
:class:`~liquidrotor.structure.Structure`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..structure.statics import gravity_load
from .paper_structure import _structure
from .parameters import Dimensional, Dimensionless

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


def _from_structure(p: Dimensional | Dimensionless) -> Matrices:
    """The record of :func:`matrices` from the rotor's structure (no assembly of its own).

    The structure's damping C holds the paper's D as its symmetric part and G (the ring's
    constant skew d_zeta term) as its skew part; the two occupy different entries, so the
    split is exact. The stiffness comes as the polynomial K0 + omega K1 + omega^2 K2
    (:meth:`~liquidrotor.structure.Structure.stiffness_terms`), the gravity as g M r.
    """
    s = _structure(p, film=False)
    mats = s.matrices(0.0)
    C = mats.C
    D = 0.5 * (C + C.T)
    G = 0.5 * (C - C.T)
    K0, K1, K2 = s.stiffness_terms()
    g = p.g if isinstance(p, Dimensional) else 1.0
    return Matrices(mats.M, D, G, K0, K1, gravity_load(s, "across", g, M=mats.M),
                    DOFS[: s.n_dof], K2)  # fmt: skip


def matrices(p: Dimensional | Dimensionless) -> Matrices:
    """The MDGKZ matrices of a rotor: eqs. (12)-(14) for :class:`Dimensional`, (16)-(18) otherwise.

    They are the matrices of the rotor's structure
    (:func:`~liquidrotor.model.paper_structure.structure_of`, in SI units or Table 1's), split
    as the paper writes them: D and G the symmetric and skew parts of the damping, K0, K1, K2
    the stiffness's terms in the speed.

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
    if isinstance(p, Dimensional | Dimensionless):
        return _from_structure(p)
    raise TypeError(f"expected Dimensional or Dimensionless, got {type(p).__name__}")
