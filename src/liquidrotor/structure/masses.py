"""Rigid disks and point masses at the nodes of a shaft.

A rigid disk at a node adds its mass m to x and y, its diametral moment of inertia I_d to
theta_x and theta_y, and its polar moment I_p to the gyroscopic matrix: the angular momentum
of the spinning, tilted disk, H = I_d (theta_x' e_x + theta_y' e_y) + I_p Omega n with the spin
axis n = (theta_y, -theta_x, 1), gives the moments I_d theta_x'' + I_p Omega theta_y' and
I_d theta_y'' - I_p Omega theta_x' (the equations M q'' + Omega G q' + K q = f with
G[theta_x, theta_y] = I_p = -G[theta_y, theta_x]). A disk built from its geometry is an annulus
of width w and diameters d_in, d_out (Friswell et al., *Dynamics of Rotating Machines*,
Appendix 1, as ROSS's ``DiskElement.from_geometry``): m = rho pi w (d_out^2 - d_in^2) / 4,
I_p = m (d_out^2 + d_in^2) / 8, I_d = I_p / 2 + m w^2 / 12.

An imbalance on a disk is its mass times eccentricity (kg m) and a phase (rad) from x towards y
at t = 0; it is stored for the unbalance response and run-ups.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ParameterError
from ._checks import name, number
from .material import Material

__all__ = ["Disk", "PointMass"]


@dataclass(frozen=True)
class Disk:
    """A rigid disk at a node: mass, diametral and polar moments of inertia, imbalance.

    Parameters
    ----------
    node : str
        The node it sits on (a node that a shaft element reaches).
    m : float
        Mass, kg (>= 0).
    Id : float
        Diametral moment of inertia about its centre, kg m^2 (>= 0).
    Ip : float
        Polar moment of inertia, kg m^2 (>= 0).
    imbalance : float, optional
        Mass times eccentricity, kg m (>= 0).
    phase : float, optional
        Angle of the imbalance from x towards y at t = 0, rad.
    tag : str, optional
        A name for messages and tables (default: ``"disk@<node>"``).

    Raises
    ------
    ParameterError
        For a negative or non-finite value.

    Examples
    --------
    >>> from liquidrotor.structure import Disk, STEEL
    >>> d = Disk.from_geometry("n2", STEEL, width=0.07, d_in=0.05, d_out=0.28)
    >>> round(d.m, 3), round(d.Id, 4), round(d.Ip, 4)
    (32.59, 0.1781, 0.3296)
    """

    node: str
    m: float
    Id: float
    Ip: float
    imbalance: float = 0.0
    phase: float = 0.0
    tag: str | None = None

    def __post_init__(self) -> None:
        owner = f"Disk at node {self.node!r}" if self.tag is None else (
            f"Disk {self.tag!r} at node {self.node!r}")
        name(owner, "node", self.node)
        for key, unit in (("m", "kg"), ("Id", "kg m^2"), ("Ip", "kg m^2"), ("imbalance", "kg m")):
            object.__setattr__(self, key, number(owner, key, getattr(self, key), lo=0.0,
                                                 unit=unit))  # fmt: skip
        object.__setattr__(self, "phase", number(owner, "phase", self.phase))
        if self.tag is None:
            object.__setattr__(self, "tag", f"disk@{self.node}")
        elif not isinstance(self.tag, str) or not self.tag:
            raise ParameterError(f"{owner}: tag must be a non-empty string, got {self.tag!r}")

    @classmethod
    def from_geometry(cls, node: str, material: Material, width: float, d_in: float,
                      d_out: float, imbalance: float = 0.0, phase: float = 0.0,
                      tag: str | None = None) -> Disk:  # fmt: skip
        """A disk from its geometry: an annulus of width ``width`` (Friswell et al., App. 1).

        Parameters
        ----------
        node : str
            The node it sits on.
        material : Material
            Its material (only the density is used).
        width : float
            Axial width, m (> 0).
        d_in, d_out : float
            Bore and outer diameter, m (0 <= d_in < d_out).
        imbalance, phase : float, optional
            As for :class:`Disk`.
        tag : str, optional
            As for :class:`Disk`.

        Returns
        -------
        Disk

        Raises
        ------
        ParameterError
            For a dimension out of range.
        """
        owner = f"Disk at node {node!r}"
        if not isinstance(material, Material):
            raise ParameterError(f"{owner}: material must be a Material, got {material!r}")
        w = number(owner, "width", width, lo=0.0, strict=True, unit="m")
        di = number(owner, "d_in", d_in, lo=0.0, unit="m")
        do = number(owner, "d_out", d_out, lo=0.0, strict=True, unit="m")
        if di >= do:
            raise ParameterError(f"{owner}: d_in = {di:g} m must be smaller than d_out = {do:g} m")
        m = material.rho * math.pi * w * (do**2 - di**2) / 4.0
        Ip = m * (do**2 + di**2) / 8.0
        Id = Ip / 2.0 + m * w**2 / 12.0
        return cls(node, m, Id, Ip, imbalance, phase, tag)


@dataclass(frozen=True)
class PointMass:
    """A point mass at a node (translations only), e.g. a coupling half or a sensor collar.

    Parameters
    ----------
    node : str
        The node (a node that a shaft element reaches).
    m : float
        Mass in x, kg (>= 0).
    m_y : float, optional
        Mass in y, kg (default ``m``; ROSS's ``mx``/``my``).

    Raises
    ------
    ParameterError
        For a negative or non-finite mass.

    Examples
    --------
    >>> from liquidrotor.structure import PointMass
    >>> PointMass("n3", 2.0).m_y
    2.0
    """

    node: str
    m: float
    m_y: float | None = None

    def __post_init__(self) -> None:
        owner = f"PointMass at node {self.node!r}"
        name(owner, "node", self.node)
        object.__setattr__(self, "m", number(owner, "m", self.m, lo=0.0, unit="kg"))
        my = self.m if self.m_y is None else number(owner, "m_y", self.m_y, lo=0.0, unit="kg")
        object.__setattr__(self, "m_y", my)
