r"""Unbalance response of a general rotor: complex amplitudes at a set of speeds.

An imbalance m e (kg m) at a node with phase beta (rad, from x towards y at t = 0) turns with
the rotor, Omega t + beta, and loads the node with m e Omega^2 (cos, sin)(Omega t + beta), i.e.
F = m e Omega^2 e^{i beta} (1, -i) as complex amplitudes of e^{i Omega t} on (x, y). The
steady synchronous response q(t) = Re(Q e^{i Omega t}) solves

.. math::

    (K - \Omega^2 M + i \Omega (C + \Omega G))\, Q = F,

with the film stations linearised at the equilibrium of each speed
(:func:`~liquidrotor.structure.linearised`); several imbalances add up (linear response). The
amplitude of x at a node is |Q_x| and its phase arg Q_x (the response lags the imbalance by
-arg); the orbit's major semi-axis is sqrt((|X|^2 + |Y|^2 + |X^2 + Y^2|) / 2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ._checks import number
from .assembly import Structure
from .linearise import linearised
from .modes import speed_rad_s
from .statics import G_STANDARD

__all__ = ["Imbalance", "UnbalanceResponse", "disk_imbalances", "unbalance_response"]


@dataclass(frozen=True)
class Imbalance:
    """An imbalance at a shaft node: mass times eccentricity and phase.

    Parameters
    ----------
    node : str
        The shaft node.
    me : float
        Mass times eccentricity, kg m (>= 0).
    phase : float, optional
        Angle at t = 0 from x towards y, rad.

    Raises
    ------
    ParameterError
        For a negative or non-finite value.

    Examples
    --------
    >>> Imbalance("disk", me=1e-4, phase=0.5).me
    0.0001
    """

    node: str
    me: float
    phase: float = 0.0

    def __post_init__(self) -> None:
        owner = f"Imbalance at node {self.node!r}"
        object.__setattr__(self, "me", number(owner, "me", self.me, lo=0.0, unit="kg m"))
        object.__setattr__(self, "phase", number(owner, "phase", self.phase, unit="rad"))


def disk_imbalances(structure: Structure) -> list[Imbalance]:
    """The imbalances the structure's disks carry (``Disk.imbalance`` > 0, with its phase).

    Parameters
    ----------
    structure : Structure
        The rotor.

    Returns
    -------
    list of Imbalance
        One per disk with an imbalance, in the disks' order (empty if none has one).

    Examples
    --------
    >>> from liquidrotor.structure import Disk, ShaftElement, Structure, disk_imbalances
    >>> s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
    ...               [Disk("a", m=5.0, Id=0.01, Ip=0.02, imbalance=1e-4), Disk("b", m=5.0,
    ...                Id=0.01, Ip=0.02)])
    >>> [(im.node, im.me) for im in disk_imbalances(s)]
    [('a', 0.0001)]
    """
    return [Imbalance(d.node, d.imbalance, d.phase) for d in structure.disks if d.imbalance > 0]


@dataclass(frozen=True, eq=False)
class UnbalanceResponse:
    """Complex amplitudes of all dofs against speed.

    Attributes
    ----------
    speeds : numpy.ndarray
        Rotor speeds, rad/s.
    Q : numpy.ndarray
        Complex amplitudes, speeds x dofs (m, rad): q(t) = Re(Q e^{i Omega t}).
    dofs : tuple of str
        The dof names of the columns of :attr:`Q`.
    nodes : tuple of str
        Shaft nodes by position.
    z : numpy.ndarray
        Their axial positions, m.
    status : str
        "ok".
    message : str
        What was computed.
    """

    speeds: np.ndarray
    Q: np.ndarray
    dofs: tuple[str, ...]
    nodes: tuple[str, ...]
    z: np.ndarray
    status: str = "ok"
    message: str = ""

    def at(self, dof: str) -> np.ndarray:
        """The complex amplitude of one dof at every speed (m or rad).

        Parameters
        ----------
        dof : str
            ``"<node>.x"`` etc.

        Returns
        -------
        numpy.ndarray

        Raises
        ------
        ParameterError
            For an unknown dof.
        """
        if dof not in self.dofs:
            raise ParameterError(f"UnbalanceResponse: unknown dof {dof!r}")
        return self.Q[:, self.dofs.index(dof)]

    def major_axis(self, node: str) -> np.ndarray:
        """The orbit's major semi-axis at a node against speed, m.

        Parameters
        ----------
        node : str
            A shaft node.

        Returns
        -------
        numpy.ndarray
        """
        X, Y = self.at(f"{node}.x"), self.at(f"{node}.y")
        return np.sqrt((np.abs(X) ** 2 + np.abs(Y) ** 2 + np.abs(X**2 + Y**2)) / 2.0)

    def shape(self, speed_index: int) -> tuple[np.ndarray, np.ndarray]:
        """The deflected shape at one speed: complex X, Y at the shaft nodes (by position).

        Parameters
        ----------
        speed_index : int
            Index into :attr:`speeds`.

        Returns
        -------
        X, Y : numpy.ndarray
            m.
        """
        return (np.array([self.at(f"{n}.x")[speed_index] for n in self.nodes]),
                np.array([self.at(f"{n}.y")[speed_index] for n in self.nodes]))  # fmt: skip

    def to_dataset(self):
        """The response as an xarray Dataset.

        Returns
        -------
        xarray.Dataset
            ``amplitude`` (|Q|, m or rad), ``phase`` (deg), ``real``, ``imag`` on
            (speed, dof).
        """
        import xarray as xr

        dims = ("speed", "dof")
        return xr.Dataset(
            {"amplitude": (dims, np.abs(self.Q), {"units": "m or rad"}),
             "phase": (dims, np.degrees(np.angle(self.Q)), {"units": "deg"}),
             "real": (dims, self.Q.real), "imag": (dims, self.Q.imag)},
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"}), "dof": list(self.dofs)},
            attrs={"status": self.status, "message": self.message},
        )  # fmt: skip

    def plot(self, nodes=None, speed=None, title: str | None = None):
        """Bode (amplitude and phase of x), polar plot, and the deflected shape at a speed.

        Parameters
        ----------
        nodes : sequence of str, optional
            The nodes of the Bode and polar plots (default: all shaft nodes, at most 4 spread
            along the shaft).
        speed : float, optional
            The speed of the deflected shape, rad/s (default: the one of the largest response).
        title : str, optional
            The figure's title.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots.style import subplots

        if nodes is None:
            k = np.unique(np.linspace(0, len(self.nodes) - 1, min(4, len(self.nodes))).astype(int))
            nodes = [self.nodes[i] for i in k]
        fig = subplots(1, 1, figsize=(10.0, 6.0), layout="constrained")[0]
        gs = fig.add_gridspec(2, 2)
        fig.axes[0].remove()
        a_amp, a_ph = fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[1, 0])
        a_pol, a_sh = fig.add_subplot(gs[0, 1], projection="polar"), fig.add_subplot(gs[1, 1])
        rpm = self.speeds * 30 / np.pi
        for j, n in enumerate(nodes):
            X = self.at(f"{n}.x")
            c = f"C{j % 10}"
            a_amp.semilogy(rpm, 1e6 * np.abs(X), color=c, label=n)
            a_ph.plot(rpm, np.degrees(np.angle(X)), color=c)
            a_pol.plot(np.angle(X), 1e6 * np.abs(X), color=c)
        a_amp.set_ylabel("|x| [µm]")
        a_amp.legend(fontsize=7)
        a_ph.set_ylabel("phase of x [deg]")
        a_ph.set_xlabel("speed [rpm]")
        a_pol.set_title("polar: x [µm]", fontsize=8)
        ax = np.array([self.major_axis(n) for n in self.nodes])
        i = int(np.argmax(ax.max(axis=0))) if speed is None else int(
            np.argmin(np.abs(self.speeds - float(speed))))  # fmt: skip
        X, Y = self.shape(i)
        a_sh.plot(self.z, 1e6 * X.real, "o-", ms=3, label="x (real part)")
        a_sh.plot(self.z, 1e6 * Y.real, "s--", ms=3, label="y (real part)")
        a_sh.plot(self.z, 1e6 * ax[:, i], ":", color="0.3", label="orbit major semi-axis")
        a_sh.axhline(0.0, color="0.6", lw=0.6)
        a_sh.set_xlabel("z [m]")
        a_sh.set_ylabel("deflection [µm]")
        a_sh.set_title(f"deflected shape at {rpm[i]:.5g} rpm", fontsize=8)
        a_sh.legend(fontsize=7)
        fig.suptitle(title or "unbalance response", fontsize=10)
        return fig


def unbalance_response(structure: Structure, speeds, imbalances=None, gravity: str | None = None,
                       g: float = G_STANDARD) -> UnbalanceResponse:  # fmt: skip
    """The synchronous response to one or more imbalances at a set of speeds.

    Parameters
    ----------
    structure : Structure
        The rotor (film stations are linearised at each speed's equilibrium).
    speeds : sequence of float or pint.Quantity
        Rotor speeds (plain numbers rad/s).
    imbalances : sequence of Imbalance, optional
        Default: the imbalances of the structure's disks (``Disk.imbalance``, ``phase``).
    gravity : {"across", "along", "off"}, optional
        The gravity of the equilibria (film stations only).
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity, m/s^2.

    Returns
    -------
    UnbalanceResponse

    Raises
    ------
    ParameterError
        For an imbalance at a node that is not a shaft node, no imbalance at all, or bad
        speeds.
    BearingContactError
        For films that cannot carry the load at a speed.

    Examples
    --------
    >>> import numpy as np
    >>> from liquidrotor.structure import (Structure, ShaftElement, BearingElement, Imbalance,
    ...                                    unbalance_response)
    >>> s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
    ...               bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)])
    >>> r = unbalance_response(s, [10.0, 100.0], [Imbalance("a", 1e-3)])
    >>> np.abs(r.at("a.x")).round(9)  # nearly static at 10 rad/s: m e w^2 / k
    array([1.0000e-07, 1.0554e-05])
    """
    w = np.atleast_1d(speed_rad_s(speeds, "speeds")).astype(float)
    if w.ndim != 1 or w.size == 0:
        raise ParameterError("unbalance_response: speeds must be one or more values")
    if imbalances is None:
        imbalances = disk_imbalances(structure)
    if isinstance(imbalances, Imbalance):
        imbalances = [imbalances]
    imbalances = list(imbalances)
    if not imbalances:
        raise ParameterError("unbalance_response: no imbalance (give imbalances, or a Disk "
                             "with imbalance > 0)")  # fmt: skip
    n = structure.n_dof
    F1 = np.zeros(n, dtype=complex)
    for i, u in enumerate(imbalances):
        if not isinstance(u, Imbalance):
            raise ParameterError(f"unbalance_response: imbalances[{i}] must be an Imbalance")
        if u.node not in structure.positions:
            raise ParameterError(f"unbalance_response: imbalances[{i}] (Imbalance at node "
                                 f"{u.node!r}): not a shaft node")  # fmt: skip
        j = structure.dof_index(f"{u.node}.x")
        F1[j] += u.me * np.exp(1j * u.phase)
        F1[j + 1] += -1j * u.me * np.exp(1j * u.phase)
    Q = np.empty((w.size, n), dtype=complex)
    static = None
    for k, s in enumerate(w):
        lin, static = linearised(structure, s, gravity, g, static=static)
        M, C, G, K = lin.matrices(s)
        A = K - s * s * M + 1j * s * (C + s * G)
        try:
            Q[k] = np.linalg.solve(A, s * s * F1)
        except np.linalg.LinAlgError:
            raise ParameterError(f"unbalance_response: singular dynamic stiffness at {s:g} "
                                 "rad/s (an undamped resonance or a free rotor)") from None
    nodes = structure.node_order
    z = np.array([structure.positions[nd] for nd in nodes])
    msg = (f"response to {len(imbalances)} imbalance(s) at {w.size} speeds from {w.min():.6g} "
           f"to {w.max():.6g} rad/s")  # fmt: skip
    return UnbalanceResponse(w, Q, structure.dofs, nodes, z, "ok", msg)
