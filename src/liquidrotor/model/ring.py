"""The liquid filling reduced to a rigid ring (section 2.3, Derendyaev et al. 2006).

The ring of mass m_R is tied to the disk centre by a spring k_R and slides over
the disk with the friction law of eq. (9),

    f_eta = -xi (v_R - v_D) - zeta e_z x (v_R - v_D),

integrated over the contact line L = 2 pi R_R. Written in the rotating
relative velocity this gives the interaction force on the ring, eq. (10)
(ERRATA.md no. 5: the disk receives -F_F). In the coordinates
x = [x_B, y_B, x_D, y_D, x_R, y_R] its contributions are the blocks of eqs.
(13)-(14) acting on the relative coordinates (disk, ring), assembled from
:class:`~liquidrotor.structure.RingFilling` (its ``damping`` and ``stiffness_terms``):

    D:  d_xi  [[ I, -I], [-I,  I]]        (symmetric)
    G:  d_zeta[[ J, -J], [-J,  J]]        J = [[0, -1], [1, 0]] (skew)
    K:  (k_R + d_zeta omega) [[ I, -I], [-I,  I]]
    Z:  d_xi omega [[ J, -J], [-J,  J]]   (circulatory, skew)

Speed-dependent variant (fitted to the continuous liquid model): the spring k_R + k_R2 omega^2
adds omega^2 K2 to K + Z, K2 = k_R2 [[I, -I], [-I, I]]; with k_R2 = 0 (the default) it is the
paper's model.

The ring spin obeys eq. (11b), J_R phi_R'' + xi L R_R^2 phi_R' = xi L R_R^2 omega,
which does not couple back into the translations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .continuum import LiquidBlocks

__all__ = ["RingParameters", "ring_force", "ring_liquid_blocks"]


def ring_force(k_R, xi, zeta, L, r_rel, v_rel, omega) -> np.ndarray:
    """Interaction force on the ring, eq. (10), in N.

    Parameters
    ----------
    k_R, xi, zeta, L : float
        Ring stiffness (N/m), friction coefficients (N s/m^2), contact line (m).
    r_rel, v_rel : array_like, shape (2,)
        Ring position and velocity relative to the disk, (x_R - x_D, y_R - y_D), m and m/s.
    omega : float
        Rotor speed phi_D', rad/s.

    Returns
    -------
    numpy.ndarray
        (F_x, F_y) on the ring in N (the disk receives the opposite, ERRATA no. 5).

    Examples
    --------
    >>> ring_force(1e4, 0.0, 0.0, 0.3, [1e-6, 0.0], [0.0, 0.0], 100.0).tolist()
    [-0.01, 0.0]
    """
    dx, dy = np.asarray(r_rel, dtype=float)
    du, dv = np.asarray(v_rel, dtype=float)
    fx = -k_R * dx - xi * L * (du + dy * omega) + zeta * L * (dv - dx * omega)
    fy = -k_R * dy - xi * L * (dv - dx * omega) - zeta * L * (du + dy * omega)
    return np.array([fx, fy])


def ring_liquid_blocks(m_0, m_R, k_R, d_xi, d_zeta, omega, k_R2=0.0):
    """The ring of eqs. (9)-(10) as complex descriptor blocks (inertial frame, time in sqrt(C/g)).

    The same form as the continuous model's liquids (:class:`.continuum.LiquidBlocks`), so that
    one assembly serves both. States (r, r'), r = z_R - z_D; with the complex friction
    coefficient d = d_xi + i d_zeta eq. (10) reads F_ring = -k r - d (r' - i omega r) with
    k = k_R + k_R2 omega^2 (k_R2 = 0: the paper's constant spring), so

        m_R (v' + r'') = -(k - i omega d) r - d r',   F_disk = -(m_0 + m_R) v' - m_R r''

    (m_0: liquid mass carried rigidly by the disk; 0 in the paper's model).
    """
    d = complex(d_xi, d_zeta)
    k = k_R + k_R2 * omega * omega
    E = np.diag([1.0, m_R]).astype(complex)
    A = np.array([[0.0, 1.0], [-(k - 1j * omega * d), -d]], dtype=complex)
    e_v = np.array([0.0, m_R], dtype=complex)
    f_E = np.array([0.0, m_R], dtype=complex)
    return LiquidBlocks(E, A, e_v, f_E, np.zeros(2, dtype=complex), m_0 + m_R, ("r", "r'"))


@dataclass(frozen=True)
class RingParameters:
    """The discrete model's liquid in SI units, as :func:`liquidrotor.fit_ring` returns it.

    Attributes
    ----------
    m_0 : float
        Liquid mass carried rigidly by the disk, kg (m_0 + m_R = the liquid's mass).
    m_R, R_R, J_R, k_R, xi, zeta : float
        The ring of eqs. (9)-(11): kg, m, kg m^2, N/m, N s/m^2, N s/m^2.
    k_R2 : float
        Speed-squared spring of the speed-dependent variant, k = k_R + k_R2 omega^2, kg
        (0: the paper's constant spring).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> ring = lr.RingParameters(m_0=0.25, m_R=0.75, R_R=0.05, J_R=0.0018, k_R=1.2e8,
    ...                          xi=3100.0, zeta=1550.0)
    >>> ring.m_0 + ring.m_R  # the liquid's mass, kg
    1.0
    """

    m_0: float
    m_R: float
    R_R: float
    J_R: float
    k_R: float
    xi: float
    zeta: float
    k_R2: float = 0.0

    def as_dict(self) -> dict[str, float]:
        """The fields as a dictionary.

        Returns
        -------
        dict of str to float
            Field name -> value (SI units as in the class's attributes).

        Examples
        --------
        >>> RingParameters(m_0=0.25, m_R=0.75, R_R=0.05, J_R=0.0018, k_R=1.2e8, xi=3100.0,
        ...                zeta=1550.0).as_dict()["k_R2"]
        0.0
        """
        return {f: getattr(self, f) for f in self.__dataclass_fields__}
