r"""Lumped lateral elements: springs, dampers and a liquid ring (the paper's Laval rotor).

These elements act on the lateral translations (x, y) of a node only, so they build planar
models (``Structure(..., planar=True)``: nodes without rotations) such as the paper's rotor,
and they may also be added to a beam model.

* :class:`Spring`: a massless isotropic lateral spring k between two nodes, optionally with a
  viscous damping c in parallel. On (x_a, y_a, x_b, y_b) it adds k [[I, -I], [-I, I]] to K and
  c [[I, -I], [-I, I]] to C (the paper's shaft spring k_D between journal and disk, eq. 12).
* :class:`Damper`: a viscous damper c from a node to the ground, c I on (x, y) (the paper's
  external damping d_a of the disk).
* :class:`RingFilling`: the liquid reduced to a rigid ring of mass m_R (section 2.3 of the
  paper, Derendyaev et al. 2006) with its own two translations ``<name>.x``, ``<name>.y``, tied
  to the disk node by the spring k_R (+ k_R2 Omega^2 in the speed-squared variant) and sliding
  over the disk with the friction law of eq. (9), f = -xi (v_R - v_D) - zeta e_z x (v_R - v_D),
  integrated over the contact line L = 2 pi R_R (d_xi = xi L, d_zeta = zeta L). On the
  relative coordinates (disk, ring), with P = [[1, -1], [-1, 1]] and J = [[0, -1], [1, 0]],
  it contributes (eqs. 13-14, :mod:`liquidrotor.model.ring`)

  .. math::

      C \mathrel{+}= d_\xi P\otimes I + d_\zeta P\otimes J,\qquad
      K(\Omega) \mathrel{+}= (k_R + k_{R2}\Omega^2) P\otimes I
          + \Omega\,(d_\zeta P\otimes I - d_\xi P\otimes J),

  the skew d_zeta term being the paper's "gyroscopic" G (a constant skew damping, not
  proportional to the speed) and the Omega terms its K1 (the circulatory d_xi Omega and the
  speed-proportional stiffness d_zeta Omega). The ring's spin (eq. 11b) does not couple back
  into the translations; J_R is stored for the nonlinear equations.

Each element validates its fields on construction: a ``ParameterError`` names the element
and the field.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ._checks import name, number

__all__ = ["Damper", "RingFilling", "Spring"]

_I = np.eye(2)
_J = np.array([[0.0, -1.0], [1.0, 0.0]])
_PAIR = np.array([[1.0, -1.0], [-1.0, 1.0]])
#: P x I and P x J on (x_a, y_a, x_b, y_b): the relative translation and its rotation.
_P = np.kron(_PAIR, _I)
_S = np.kron(_PAIR, _J)


def _tag(owner: str, tag, default: str) -> str:
    if tag is None:
        return default
    if not isinstance(tag, str) or not tag:
        raise ParameterError(f"{owner}: tag must be a non-empty string, got {tag!r}")
    return tag


@dataclass(frozen=True)
class Spring:
    """A massless isotropic lateral spring between two nodes, optionally with damping.

    Parameters
    ----------
    left, right : str
        The two nodes it joins (shaft nodes, planar nodes or supports).
    k : float
        Stiffness, N/m (>= 0), the same in x and y.
    c : float, optional
        Viscous damping in parallel, N s/m (>= 0).
    tag : str, optional
        A name for messages (default ``"spring <left>-<right>"``).

    Raises
    ------
    ParameterError
        For a negative or non-finite k or c, a bad node name, or both ends on one node.

    Examples
    --------
    >>> from liquidrotor.structure import Spring
    >>> Spring("journal", "disk", k=2.0e6).blocks()[0][0].tolist()
    [2000000.0, 0.0, -2000000.0, -0.0]
    """

    left: str
    right: str
    k: float
    c: float = 0.0
    tag: str | None = None

    def __post_init__(self) -> None:
        owner = f"Spring {self.left!r}-{self.right!r}"
        name(owner, "left", self.left)
        name(owner, "right", self.right)
        if self.left == self.right:
            raise ParameterError(f"{owner}: left and right are the same node")
        object.__setattr__(self, "k", number(owner, "k", self.k, lo=0.0, unit="N/m"))
        object.__setattr__(self, "c", number(owner, "c", self.c, lo=0.0, unit="N s/m"))
        object.__setattr__(self, "tag", _tag(owner, self.tag, f"spring {self.left}-{self.right}"))

    @property
    def nodes(self) -> tuple[str, str]:
        """The nodes it joins."""
        return self.left, self.right

    def blocks(self) -> tuple[np.ndarray, np.ndarray]:
        """Stiffness and damping on (x_left, y_left, x_right, y_right).

        Returns
        -------
        K, C : numpy.ndarray
            4 x 4 each, N/m and N s/m.

        Examples
        --------
        >>> K, C = Spring("a", "b", k=1.0, c=0.5).blocks()
        >>> float(K.sum()), float(C[0, 0])
        (0.0, 0.5)
        """
        return self.k * _P, self.c * _P


@dataclass(frozen=True)
class Damper:
    """A viscous lateral damper from a node to the ground, the same in x and y.

    Parameters
    ----------
    node : str
        The node.
    c : float
        Damping, N s/m (>= 0).
    tag : str, optional
        A name for messages (default ``"damper@<node>"``).

    Raises
    ------
    ParameterError
        For a negative or non-finite c or a bad node name.

    Examples
    --------
    >>> from liquidrotor.structure import Damper
    >>> Damper("disk", c=3.0).block().tolist()
    [[3.0, 0.0], [0.0, 3.0]]
    """

    node: str
    c: float
    tag: str | None = None

    def __post_init__(self) -> None:
        owner = f"Damper at node {self.node!r}"
        name(owner, "node", self.node)
        object.__setattr__(self, "c", number(owner, "c", self.c, lo=0.0, unit="N s/m"))
        object.__setattr__(self, "tag", _tag(owner, self.tag, f"damper@{self.node}"))

    def block(self) -> np.ndarray:
        """The damping on the node's (x, y), N s/m.

        Returns
        -------
        numpy.ndarray
            2 x 2.

        Examples
        --------
        >>> float(Damper("n0", c=2.0).block().trace())
        4.0
        """
        return self.c * _I


@dataclass(frozen=True)
class RingFilling:
    """A liquid filling reduced to a rigid ring on a disk node (the paper's section 2.3).

    Parameters
    ----------
    node : str
        The disk node the ring sits in.
    m : float
        Ring mass m_R, kg (> 0).
    k : float
        Ring spring k_R to the disk centre, N/m (> 0; >= 0 when ``k2`` > 0).
    xi, zeta : float
        Viscous and "gyroscopic" friction coefficients of eq. (9), N s/m^2 (xi >= 0).
    R : float
        Ring (contact line) radius R_R, m (> 0); the contact line is L = 2 pi R.
    J : float, optional
        Ring moment of inertia about the axis, kg m^2 (>= 0; the spin equation only).
    k2 : float, optional
        Speed-squared spring: the spring is k + k2 Omega^2, kg (>= 0; 0 is the paper's).
    name : str, optional
        The name of its two translations ``<name>.x``, ``<name>.y`` (default
        ``"ring@<node>"`` with the dot replaced: ``"ring_<node>"``).

    Raises
    ------
    ParameterError
        Naming the ring and the field: a mass or radius that is not > 0, a negative xi, J
        or k2, a spring that is not > 0 (without k2), a non-finite value.

    Examples
    --------
    >>> from liquidrotor.structure import RingFilling
    >>> r = RingFilling("disk", m=0.75, k=1.2e8, xi=3100.0, zeta=1550.0, R=0.05)
    >>> round(r.d_xi, 3), round(r.d_zeta, 3), r.name
    (973.894, 486.947, 'ring_disk')
    """

    node: str
    m: float
    k: float
    xi: float
    zeta: float
    R: float
    J: float = 0.0
    k2: float = 0.0
    name: str | None = None

    def __post_init__(self) -> None:
        owner = f"RingFilling at node {self.node!r}"
        name(owner, "node", self.node)
        put = object.__setattr__
        put(self, "m", number(owner, "m", self.m, lo=0.0, strict=True, unit="kg"))
        put(self, "k2", number(owner, "k2", self.k2, lo=0.0, unit="kg"))
        put(self, "k", number(owner, "k", self.k, lo=0.0, strict=self.k2 == 0.0, unit="N/m"))
        put(self, "xi", number(owner, "xi", self.xi, lo=0.0, unit="N s/m^2"))
        put(self, "zeta", number(owner, "zeta", self.zeta, unit="N s/m^2"))
        put(self, "R", number(owner, "R", self.R, lo=0.0, strict=True, unit="m"))
        put(self, "J", number(owner, "J", self.J, lo=0.0, unit="kg m^2"))
        put(self, "name", name(owner, "name", f"ring_{self.node}" if self.name is None
                               else self.name))  # fmt: skip

    @property
    def L(self) -> float:
        """Contact line length 2 pi R, m."""
        return 2.0 * math.pi * self.R

    @property
    def d_xi(self) -> float:
        """xi L, N s/m."""
        return self.xi * self.L

    @property
    def d_zeta(self) -> float:
        """zeta L, N s/m."""
        return self.zeta * self.L

    def blocks(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """Damping and stiffness at a speed on (x_disk, y_disk, x_ring, y_ring).

        Parameters
        ----------
        speed : float
            Rotor speed Omega, rad/s.

        Returns
        -------
        C, K : numpy.ndarray
            4 x 4 each (module docstring), N s/m and N/m; K is not symmetric (circulatory).

        Examples
        --------
        >>> r = RingFilling("disk", m=1.0, k=100.0, xi=1.0, zeta=0.0, R=0.5 / 3.141592653589793)
        >>> C, K = r.blocks(10.0)
        >>> float(C[0, 0]), float(K[0, 1]), float(K[0, 0])  # d_xi, d_xi Omega (skew), k_R
        (1.0, 10.0, 100.0)
        """
        w = float(speed)
        K0, K1, K2 = self.stiffness_terms()
        return self.damping(), K0 + w * K1 + w * w * K2

    def damping(self) -> np.ndarray:
        """The damping on (x_disk, y_disk, x_ring, y_ring): d_xi P x I + d_zeta P x J.

        Returns
        -------
        numpy.ndarray
            4 x 4, N s/m (symmetric part d_xi, skew part d_zeta: the paper's D and G).

        Examples
        --------
        >>> r = RingFilling("disk", m=1.0, k=1.0, xi=2.0, zeta=1.0, R=0.5 / 3.141592653589793)
        >>> r.damping()[0].tolist()
        [2.0, -1.0, -2.0, 1.0]
        """
        return self.d_xi * _P + self.d_zeta * _S

    def stiffness_terms(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The stiffness as a polynomial in the speed: K(Omega) = K0 + Omega K1 + Omega^2 K2.

        Returns
        -------
        K0, K1, K2 : numpy.ndarray
            4 x 4 each on (x_disk, y_disk, x_ring, y_ring): the spring k_R P x I (N/m), the
            speed-proportional d_zeta P x I - d_xi P x J (N s/m; the paper's K1) and the
            speed-squared spring k2 P x I (kg).

        Examples
        --------
        >>> r = RingFilling("disk", m=1.0, k=5.0, xi=2.0, zeta=1.0, R=0.5 / 3.141592653589793)
        >>> [float(K[0, 0]) for K in r.stiffness_terms()], float(r.stiffness_terms()[1][0, 1])
        ([5.0, 1.0, 0.0], 2.0)
        """
        return self.k * _P, self.d_zeta * _P - self.d_xi * _S, self.k2 * _P
