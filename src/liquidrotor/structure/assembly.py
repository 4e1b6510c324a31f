"""The structure of a general rotor: named nodes, elements, and its assembled matrices.

A :class:`Structure` holds shaft nodes at axial positions, the shaft elements between them
(several on one span are layers and add up), rigid disks and point masses at nodes, linear
bearing stations, and supports (pedestal nodes with two translations). It assembles the
equations of motion

    M q'' + (C + Omega G) q' + K q = f,

q the degrees of freedom named by :attr:`Structure.dofs` (``"n3.x"``, ``"n3.theta_y"``,
``"pedestal.y"``): four per shaft node (x, y, theta_x, theta_y, in the axes of
:mod:`liquidrotor.structure.shaft`) in the order of the nodes' positions, then two per support,
then two per liquid ring (``"ring_disk.x"``). M (consistent mass of the shaft, disks, point
masses, supports, rings) and G (gyroscopic, per rad/s of spin) do not depend on the speed; K
and C carry the bearings' coefficients and the rings' speed-dependent terms at the speed.

Planar structures (``planar=True``) have two dofs per node, x and y, and no shaft elements:
lumped models such as the paper's Laval rotor (journal and disk point masses joined by a
massless :class:`~liquidrotor.structure.Spring`, a :class:`~liquidrotor.structure.Damper`,
a :class:`~liquidrotor.structure.RingFilling`). A mode of the whole structure rather than a
dof set per node: a node of a beam model needs its rotations (the beam couples them), and a
planar model has none anywhere, so one flag keeps every node's layout (and every view that
walks the nodes) uniform. Node positions of a planar structure only order the nodes.

Dense or sparse: the structure assembles dense arrays (:meth:`Structure.matrices`) or
``scipy.sparse`` CSR matrices (``sparse=True``); both are built from the same element blocks.
At a few hundred degrees of freedom dense assembly and a dense eigen-solution are the faster
(docs/decisions.md has the measurement).
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np
import scipy.sparse as sps

from ..errors import ParameterError
from ._checks import name, number
from .film import FilmBearingStation
from .liquid import LiquidFilling
from .masses import Disk, PointMass
from .planar import Damper, RingFilling, Spring
from .shaft import ShaftElement
from .stations import BearingElement, Support

__all__ = ["NODE_DOFS", "PLANAR_DOFS", "SUPPORT_DOFS", "Matrices", "Node", "Structure"]

#: Degrees of freedom of a shaft node and of a support node, in their order.
NODE_DOFS = ("x", "y", "theta_x", "theta_y")
SUPPORT_DOFS = ("x", "y")
#: Degrees of freedom of a node of a planar structure (and of a liquid ring).
PLANAR_DOFS = ("x", "y")
#: The gravity of a structure (:data:`liquidrotor.structure.GRAVITY` of the statics).
GRAVITY_OPTIONS = ("across", "along", "off")


@dataclass(frozen=True)
class Node:
    """A shaft node: a name and an axial position.

    Parameters
    ----------
    name : str
        Its name (no dots: degrees of freedom are named ``"<node>.<dof>"``).
    z : float
        Axial position, m.

    Raises
    ------
    ParameterError
        For a name with a dot or a non-finite position.

    Examples
    --------
    >>> from liquidrotor.structure import Node
    >>> Node("bearing_A", 0.0)
    Node(name='bearing_A', z=0.0)
    """

    name: str
    z: float

    def __post_init__(self) -> None:
        name("Node", "name", self.name)
        object.__setattr__(self, "z", number(f"Node {self.name!r}", "z", self.z, unit="m"))


class Matrices(NamedTuple):
    """The structure's matrices at one speed (dense arrays or scipy.sparse CSR).

    Parameters
    ----------
    M : numpy.ndarray or scipy.sparse.csr_matrix
        Mass, kg (kg m^2 on rotations).
    C : numpy.ndarray or scipy.sparse.csr_matrix
        Damping of the bearings, supports, springs, dampers and rings, N s/m.
    G : numpy.ndarray or scipy.sparse.csr_matrix
        Gyroscopic matrix per rad/s of spin (skew-symmetric), kg m^2.
    K : numpy.ndarray or scipy.sparse.csr_matrix
        Stiffness of the shaft, bearings, supports, springs and rings, N/m.
    """

    M: np.ndarray
    C: np.ndarray
    G: np.ndarray
    K: np.ndarray


def _tuple(owner: str, items, kind) -> tuple:
    if isinstance(items, kind):
        items = (items,)
    try:
        out = tuple(items)
    except TypeError:
        raise ParameterError(f"Structure: {owner} must be a sequence of {kind.__name__}, "
                             f"got {items!r}") from None  # fmt: skip
    for i, e in enumerate(out):
        if not isinstance(e, kind):
            raise ParameterError(f"Structure: {owner}[{i}] must be a {kind.__name__}, "
                                 f"got {type(e).__name__}")  # fmt: skip
    return out


def _unknown(where: str, node: str, known) -> ParameterError:
    near = difflib.get_close_matches(node, list(known), n=1)
    hint = f" (did you mean {near[0]!r}?)" if near else ""
    return ParameterError(f"{where}: unknown node {node!r}{hint}")


@dataclass(frozen=True, eq=False)
class Structure:
    """A rotor's structure: shaft nodes and elements, disks, masses, bearings and supports.

    Parameters
    ----------
    nodes : sequence of Node, or mapping of name to position (m)
        The shaft nodes.
    shaft : sequence of ShaftElement
        The shaft elements between nodes; elements on the same span add up (layers).
    disks : sequence of Disk, optional
        Rigid disks at nodes.
    bearings : sequence of BearingElement, optional
        Linear bearing and seal stations at nodes, to the ground or to a support.
    supports : sequence of Support, optional
        Pedestal nodes; each must carry at least one bearing (``link``).
    point_masses : sequence of PointMass, optional
        Point masses at nodes.
    films : sequence of FilmBearingStation, optional
        Nonlinear film bearings at nodes (to the ground or to a support). They are not in
        :meth:`matrices`: :func:`~liquidrotor.structure.equilibrium` solves the statics with
        them, and the linear views linearise them at that equilibrium
        (:func:`~liquidrotor.structure.linearised`).
    springs : sequence of Spring, optional
        Massless lateral springs between nodes.
    dampers : sequence of Damper, optional
        Lateral dampers from nodes to the ground.
    rings : sequence of RingFilling, optional
        Liquid rings on nodes (each adds its own two translations).
    planar : bool, optional
        Nodes with x and y only, no shaft elements (a lumped model: module docstring).
    liquids : sequence of LiquidFilling, optional
        Continuous liquid fillings at nodes: their mass rides on the node's translations in
        M; :func:`liquidrotor.continuum_stability` adds their dynamics.
    gravity : {"across", "along", "off"}, optional
        The machine's gravity as its file states it: across the axis (a horizontal rotor,
        along +x), along it (a vertical rotor) or off. The command line solves the statics
        with it; the functions of this package take their own ``gravity`` argument.

    Raises
    ------
    ParameterError
        Naming the element by its list and index (``bearings[1]``) and what is wrong: an
        unknown node (with the closest name), a duplicate node, a zero-length element, a
        disk, mass or bearing at a node that no shaft element reaches, a support that no
        bearing links; for a planar structure a shaft element or a disk with rotary inertia,
        a node that no spring, mass or bearing uses.

    Examples
    --------
    >>> from liquidrotor.structure import Structure, ShaftElement, Disk, BearingElement
    >>> nodes = {f"n{i}": 0.25 * i for i in range(5)}
    >>> s = Structure(nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(4)],
    ...               disks=[Disk("n2", m=20.0, Id=0.1, Ip=0.2)],
    ...               bearings=[BearingElement("n0", kxx=1e6), BearingElement("n4", kxx=1e6)])
    >>> s.n_dof, s.dofs[:3], round(s.mass, 3)
    (20, ('n0.x', 'n0.y', 'n0.theta_x'), 35.335)
    """

    nodes: tuple[Node, ...]
    shaft: tuple[ShaftElement, ...]
    disks: tuple[Disk, ...] = ()
    bearings: tuple[BearingElement, ...] = ()
    supports: tuple[Support, ...] = ()
    point_masses: tuple[PointMass, ...] = ()
    films: tuple[FilmBearingStation, ...] = ()
    springs: tuple[Spring, ...] = ()
    dampers: tuple[Damper, ...] = ()
    rings: tuple[RingFilling, ...] = ()
    planar: bool = False
    liquids: tuple[LiquidFilling, ...] = ()
    gravity: str = "across"

    def __post_init__(self) -> None:
        nodes = self.nodes
        if isinstance(nodes, Mapping):
            nodes = tuple(Node(k, v) for k, v in nodes.items())
        nodes = _tuple("nodes", nodes, Node)
        put = object.__setattr__
        put(self, "nodes", nodes)
        put(self, "shaft", _tuple("shaft", self.shaft, ShaftElement))
        put(self, "disks", _tuple("disks", self.disks, Disk))
        put(self, "bearings", _tuple("bearings", self.bearings, BearingElement))
        put(self, "supports", _tuple("supports", self.supports, Support))
        put(self, "point_masses", _tuple("point_masses", self.point_masses, PointMass))
        put(self, "films", _tuple("films", self.films, FilmBearingStation))
        put(self, "springs", _tuple("springs", self.springs, Spring))
        put(self, "dampers", _tuple("dampers", self.dampers, Damper))
        put(self, "rings", _tuple("rings", self.rings, RingFilling))
        put(self, "liquids", _tuple("liquids", self.liquids, LiquidFilling))
        if not isinstance(self.planar, bool):
            raise ParameterError(f"Structure: planar must be True or False, got {self.planar!r}")
        if self.gravity not in GRAVITY_OPTIONS:
            raise ParameterError(f"Structure: gravity must be one of {GRAVITY_OPTIONS}, got "
                                 f"{self.gravity!r}")  # fmt: skip
        self._validate()

    def _validate(self) -> None:
        if self.planar and self.shaft:
            raise ParameterError("Structure: shaft[0]: a planar structure has no shaft "
                                 "elements (its nodes have no rotations; join them with "
                                 "Spring)")  # fmt: skip
        if not self.planar and not self.shaft:
            raise ParameterError("Structure: shaft must have at least one ShaftElement")
        z = {}
        for i, nd in enumerate(self.nodes):
            if nd.name in z:
                raise ParameterError(f"Structure: nodes[{i}]: duplicate node {nd.name!r}")
            z[nd.name] = nd.z
        reached = set()
        for i, e in enumerate(self.shaft):
            where = f"Structure: shaft[{i}] (ShaftElement {e.left!r}-{e.right!r})"
            for nd in (e.left, e.right):
                if nd not in z:
                    raise _unknown(where, nd, z)
            L = z[e.right] - z[e.left]
            if L == 0.0:
                raise ParameterError(f"{where}: zero length (both nodes at z = {z[e.left]:g} m)")
            if L < 0.0:
                raise ParameterError(f"{where}: the right node lies before the left one "
                                     f"(z = {z[e.right]:g} m < {z[e.left]:g} m)")  # fmt: skip
            reached.update((e.left, e.right))
        sup = {}
        for i, s in enumerate(self.supports):
            if s.name in z or s.name in sup:
                raise ParameterError(f"Structure: supports[{i}]: the name {s.name!r} is "
                                     "already a node")  # fmt: skip
            sup[s.name] = s
        taken = set(z) | set(sup)
        for i, r in enumerate(self.rings):
            if r.name in taken:
                raise ParameterError(f"Structure: rings[{i}] (RingFilling at node {r.node!r}): "
                                     f"its name {r.name!r} is already a node or a ring")
            taken.add(r.name)
        used = set(reached)
        for i, sp in enumerate(self.springs):
            where = f"Structure: springs[{i}] ({sp.tag})"
            for nd in sp.nodes:
                if nd not in z and nd not in sup:
                    raise _unknown(where, nd, list(z) + list(sup))
            used.update(sp.nodes)
        linked = set()
        for group, items in (("disks", self.disks), ("point_masses", self.point_masses),
                             ("bearings", self.bearings), ("films", self.films),
                             ("dampers", self.dampers), ("rings", self.rings),
                             ("liquids", self.liquids)):  # fmt: skip
            for i, e in enumerate(items):
                where = f"Structure: {group}[{i}] ({type(e).__name__} at node {e.node!r})"
                if e.node not in z:
                    raise _unknown(where, e.node, list(z) + list(sup))
                if not self.planar and e.node not in reached:
                    raise ParameterError(f"{where}: node {e.node!r} is reached by no shaft "
                                         "element")  # fmt: skip
                if self.planar and isinstance(e, Disk) and (e.Id or e.Ip):
                    raise ParameterError(f"{where}: a planar structure has no rotations: Id and "
                                         f"Ip must be 0 (got {e.Id:g}, {e.Ip:g} kg m^2)")
                used.add(e.node)
                link = getattr(e, "link", None)
                if link is not None:
                    if link not in sup:
                        near = difflib.get_close_matches(link, list(sup), n=1)
                        hint = f" (did you mean {near[0]!r}?)" if near else ""
                        raise ParameterError(f"{where}: link {link!r} is no support{hint}")
                    linked.add(link)
        for i, nd in enumerate(self.nodes):
            if not self.planar and nd.name not in reached:
                raise ParameterError(f"Structure: nodes[{i}]: node {nd.name!r} is reached by "
                                     "no shaft element")  # fmt: skip
            if self.planar and nd.name not in used:
                raise ParameterError(f"Structure: nodes[{i}]: node {nd.name!r} carries no "
                                     "element (no spring, mass or bearing)")  # fmt: skip
        for i, s in enumerate(self.supports):
            if s.name not in linked:
                raise ParameterError(f"Structure: supports[{i}]: support {s.name!r} carries "
                                     "no bearing (set a bearing's link)")  # fmt: skip

    def _refuse_lumped(self, where: str, allow: tuple[str, ...] = ()) -> None:
        """ParameterError naming the first lumped element (or planar layout) ``where`` lacks
        (the groups in ``allow`` pass)."""
        for group in ("springs", "dampers", "rings"):
            items = () if group in allow else getattr(self, group)
            if items:
                e = items[0]
                label = getattr(e, "tag", None) or e.name
                raise ParameterError(f"{where}: {group}[0] ({type(e).__name__} {label!r}) "
                                     "cannot be mapped yet (lumped elements of planar models)")
        if self.planar:
            raise ParameterError(f"{where}: a planar structure (no rotations) cannot be mapped")

    # ------------------------------------------------------------------ layout
    @cached_property
    def node_order(self) -> tuple[str, ...]:
        """Shaft node names by axial position (stable for equal positions)."""
        order = sorted(range(len(self.nodes)), key=lambda i: self.nodes[i].z)
        return tuple(self.nodes[i].name for i in order)

    @cached_property
    def positions(self) -> dict[str, float]:
        """Axial position (m) of each shaft node."""
        return {nd.name: nd.z for nd in self.nodes}

    @cached_property
    def dofs(self) -> tuple[str, ...]:
        """Names of the degrees of freedom, ``"<node>.<dof>"``, in the matrices' order."""
        per_node = PLANAR_DOFS if self.planar else NODE_DOFS
        out = [f"{n}.{d}" for n in self.node_order for d in per_node]
        out += [f"{s.name}.{d}" for s in self.supports for d in SUPPORT_DOFS]
        out += [f"{r.name}.{d}" for r in self.rings for d in PLANAR_DOFS]
        return tuple(out)

    @cached_property
    def _index(self) -> dict[str, int]:
        return {d: i for i, d in enumerate(self.dofs)}

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom."""
        return len(self.dofs)

    def dof_index(self, dof: str) -> int:
        """Position of a named degree of freedom in the matrices.

        Parameters
        ----------
        dof : str
            ``"<node>.<dof>"``, e.g. ``"n3.x"`` or ``"pedestal.y"``.

        Returns
        -------
        int

        Raises
        ------
        ParameterError
            For an unknown name (with the closest one).
        """
        try:
            return self._index[dof]
        except KeyError:
            near = difflib.get_close_matches(str(dof), self.dofs, n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else ""
            raise ParameterError(f"Structure: unknown degree of freedom {dof!r}{hint}") from None

    def _node_dofs(self, node: str) -> np.ndarray:
        i = self._index[f"{node}.x"]
        return np.arange(i, i + (4 if node in self.positions and not self.planar else 2))

    @cached_property
    def mass(self) -> float:
        """Total mass in x, kg: shaft elements, disks, point masses, rings, liquids (supports
        excluded)."""
        z = self.positions
        m = sum(e.mass(z[e.right] - z[e.left]) for e in self.shaft)
        m += sum(r.m for r in self.rings) + sum(f.mass for f in self.liquids)
        return float(m + sum(d.m for d in self.disks) + sum(p.m for p in self.point_masses))

    # ---------------------------------------------------------------- assembly
    @cached_property
    def _static_blocks(self) -> tuple:
        """(matrix, rows, values) of every speed-independent part (computed once)."""
        z = self.positions
        out = []
        for e in self.shaft:
            M, K, G = e.matrices(z[e.right] - z[e.left])
            idx = np.concatenate([self._node_dofs(e.left), self._node_dofs(e.right)])
            out += [("M", idx, M), ("K", idx, K), ("G", idx, G)]
        for d in self.disks:
            idx = self._node_dofs(d.node)
            if self.planar:
                out.append(("M", idx, np.diag([d.m, d.m])))
                continue
            G = np.zeros((4, 4))
            G[2, 3], G[3, 2] = d.Ip, -d.Ip
            out += [("M", idx, np.diag([d.m, d.m, d.Id, d.Id])), ("G", idx, G)]
        for p in self.point_masses:
            out.append(("M", self._node_dofs(p.node)[:2], np.diag([p.m, p.m_y])))
        for s in self.supports:
            idx = self._node_dofs(s.name)
            out += [("M", idx, np.diag([s.m, s.m_y])), ("K", idx, np.diag([s.kxx, s.kyy])),
                    ("C", idx, np.diag([s.cxx, s.cyy]))]  # fmt: skip
        for sp in self.springs:
            idx = np.concatenate([self._node_dofs(sp.left)[:2], self._node_dofs(sp.right)[:2]])
            K, C = sp.blocks()
            out += [("K", idx, K), ("C", idx, C)]
        for dm in self.dampers:
            out.append(("C", self._node_dofs(dm.node)[:2], dm.block()))
        for r in self.rings:
            out.append(("M", self._node_dofs(r.name), np.diag([r.m, r.m])))
        for f in self.liquids:
            out.append(("M", self._node_dofs(f.node)[:2], np.diag([f.mass, f.mass])))
        return tuple(out)

    def _blocks(self, speed: float, rings: bool = True):
        """(matrix, rows, values) of every part: the static ones, then the bearings at a speed
        (and the rings at it, unless ``rings`` is False)."""
        out = list(self._static_blocks)
        for b in self.bearings:
            K, C = b.at(speed)
            idx = self._node_dofs(b.node)[:2]
            if b.link is not None:
                idx = np.concatenate([idx, self._node_dofs(b.link)])
                K = np.block([[K, -K], [-K, K]])
                C = np.block([[C, -C], [-C, C]])
            out += [("K", idx, K), ("C", idx, C)]
        for r in self.rings if rings else ():
            C, K = r.blocks(speed)
            idx = np.concatenate([self._node_dofs(r.node)[:2], self._node_dofs(r.name)])
            out += [("K", idx, K), ("C", idx, C)]
        return out

    def matrices(self, speed: float = 0.0, sparse: bool = False) -> Matrices:
        """Mass, damping, gyroscopic and stiffness matrices at a speed.

        Parameters
        ----------
        speed : float, optional
            The rotor speed Omega, rad/s, at which speed-dependent bearing coefficients are
            taken (the matrices do not contain Omega G: multiply G by the speed yourself).
        sparse : bool, optional
            scipy.sparse CSR matrices instead of dense arrays.

        Returns
        -------
        Matrices
            ``(M, C, G, K)``, square of size :attr:`n_dof` in the order of :attr:`dofs`: kg
            (kg m^2 for rotations), N s/m, kg m^2 (per rad/s), N/m.

        Raises
        ------
        ParameterError
            For a speed outside a bearing's table that refuses it.
        """
        n = self.n_dof
        parts: dict[str, list] = {"M": [], "C": [], "G": [], "K": []}
        for key, idx, val in self._blocks(float(speed))[len(self._static_blocks):]:
            parts[key].append((idx, val))
        static = self._static_sums(sparse)
        out = []
        for key in ("M", "C", "G", "K"):
            if sparse:
                r0, c0, v0 = static[key]
                rows = [r0] + [np.repeat(i, i.size) for i, _ in parts[key]]
                cols = [c0] + [np.tile(i, i.size) for i, _ in parts[key]]
                vals = [v0] + [v.ravel() for _, v in parts[key]]
                out.append(sps.coo_matrix((np.concatenate(vals), (np.concatenate(rows),
                                           np.concatenate(cols))), shape=(n, n)).tocsr())
            else:
                A = static[key].copy()
                for idx, val in parts[key]:
                    A[idx[:, None], idx] += val  # as np.ix_(idx, idx), without its checks
                out.append(A)
        return Matrices(*out)

    def stiffness_terms(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The stiffness as a polynomial in the speed, K(Omega) = K0 + Omega K1 + Omega^2 K2.

        The shaft, springs, supports and constant bearings make K0; the liquid rings add
        their spring to K0, their speed-proportional terms (the circulatory d_xi and the
        d_zeta stiffness) to K1 and their speed-squared spring to K2
        (:meth:`RingFilling.stiffness_terms`). Each part is added in the order of
        :meth:`matrices`, so K0 is ``matrices(0.0).K`` entry by entry.

        Returns
        -------
        K0, K1, K2 : numpy.ndarray
            Dense, square of size :attr:`n_dof`: N/m, N s/m, kg.

        Raises
        ------
        ParameterError
            For a bearing whose coefficients are tables against the speed (no polynomial:
            take :meth:`matrices` at each speed), naming it.

        Examples
        --------
        >>> from liquidrotor.structure import Structure, PointMass, RingFilling, Spring
        >>> s = Structure({"a": 0.0, "b": 1.0}, (), point_masses=[PointMass("a", 1.0),
        ...               PointMass("b", 1.0)], springs=[Spring("a", "b", k=4.0)],
        ...               rings=[RingFilling("b", m=0.5, k=2.0, xi=0.0, zeta=0.3,
        ...                                  R=0.5 / 3.141592653589793)], planar=True)
        >>> K0, K1, K2 = s.stiffness_terms()
        >>> float(K0[2, 2]), round(float(K1[2, 2]), 12), float(K2.max())
        (6.0, 0.3, 0.0)
        """
        for i, b in enumerate(self.bearings):
            if b.is_table:
                raise ParameterError(f"Structure: bearings[{i}] ({b.tag}) has coefficients "
                                     "against the speed: its stiffness is no polynomial in "
                                     "the speed (take matrices(speed))")  # fmt: skip
        n = self.n_dof
        K0, K1, K2 = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        for key, idx, val in self._blocks(0.0, rings=False):
            if key == "K":
                K0[idx[:, None], idx] += val
        for r in self.rings:
            rows = np.concatenate([self._node_dofs(r.node)[:2], self._node_dofs(r.name)])
            idx = rows[:, None], rows
            k0, k1, k2 = r.stiffness_terms()
            K0[idx] += k0
            K1[idx] += k1
            K2[idx] += k2
        return K0, K1, K2

    def _static_sums(self, sparse: bool) -> dict:
        """The speed-independent blocks summed once per structure: dense arrays, or COO parts.

        The static blocks come first in :meth:`_blocks`, so adding the speed-dependent ones to
        this sum adds in the same order as summing all blocks at every speed (bitwise equal).
        """
        cache = self.__dict__.setdefault("_static_sums_cache", {})
        if sparse not in cache:
            n = self.n_dof
            parts: dict[str, list] = {"M": [], "C": [], "G": [], "K": []}
            for key, idx, val in self._static_blocks:
                parts[key].append((idx, val))
            out = {}
            for key, blocks in parts.items():
                if sparse:
                    out[key] = (np.concatenate([np.repeat(i, i.size) for i, _ in blocks]
                                               or [np.zeros(0, int)]),
                                np.concatenate([np.tile(i, i.size) for i, _ in blocks]
                                               or [np.zeros(0, int)]),
                                np.concatenate([v.ravel() for _, v in blocks]
                                               or [np.zeros(0)]))  # fmt: skip
                else:
                    A = np.zeros((n, n))
                    for idx, val in blocks:
                        A[np.ix_(idx, idx)] += val
                    A.flags.writeable = False
                    out[key] = A
            cache[sparse] = out
        return cache[sparse]

    def shaft_nodes(self) -> tuple[str, ...]:
        """Shaft node names by position (the nodes of mode shapes and drawings).

        Returns
        -------
        tuple of str
        """
        return self.node_order

