r"""Craig-Bampton reduction of a structure that keeps the nonlinear degrees of freedom physical.

The degrees of freedom q split into the boundary b, kept physical (the bearing stations and
the supports they stand on, always, and any further named nodes: contact and liquid stations,
forced or observed nodes), and the interior i. The reduced coordinates are
q_r = (q_b, eta): the boundary dofs themselves, then the amplitudes eta of N fixed-interface
modes, and q = T q_r with

.. math::

    T = \begin{bmatrix} I & 0 \\ \Psi & \Phi \end{bmatrix}, \qquad
    \Psi = -K_{ii}^{-1} K_{ib}, \qquad
    K_{ii} \Phi = M_{ii} \Phi \Omega_N^2, \quad \Phi^T M_{ii} \Phi = I

(rows in the order b, i; in :attr:`ReducedModel.T` the rows are the structure's own dofs).
Psi are the static constraint modes (the interior's static shape when one boundary dof moves
by 1 and the others are held), Phi the lowest N modes of the interior with the whole boundary
held, of the non-rotating shaft **without the bearings**: the bearings act only on boundary
dofs, so K_ii, K_ib and M_ii never contain them, and the basis depends neither on the speed
nor on any bearing linearisation. N follows a frequency cut-off: every fixed-interface mode
with omega_j <= cut-off (default 3 x a given top speed), or a given number of modes.

Projected once: M_r = T^T M T, K_r = T^T K_s T (shaft and supports), G_r = T^T G T (speed
enters as Omega G_r), C_r = T^T C_s T. K_r is block-diagonal: K_bb - K_bi K_ii^{-1} K_ib (the
exact static condensation) and Omega_N^2. Forces map as f_r = T^T f, so a force on a boundary
dof enters its own row unchanged.

Bearings with speed-dependent (or nonlinear) coefficients: because T has identity rows on the
boundary and zero modal columns there, T^T K_bear(Omega) T is the physical 2 x 2 (or 4 x 4,
to a support) bearing block placed on the boundary rows: :meth:`ReducedModel.matrices`
assembles the bearings per speed directly on the reduced model, which is exactly the
projection of the full model's matrices at that speed. A nonlinear bearing force f(q_b, q_b')
likewise reads and writes the physical boundary coordinates.

Liquid rings (:class:`~liquidrotor.structure.RingFilling`) are boundary too, always: the ring's
own two translations and the x, y of the node it sits on. Their coupling to the node is all
speed-dependent or dissipative (k_R + k_R2 Omega^2, the circulatory Omega terms, the
friction), so it stays out of the static blocks like a bearing's, and a ring dof in the interior
would leave K_ii singular (a ring held by nothing once the bearings are left out); on the
boundary its blocks are placed per speed on physical rows like a bearing's, exactly the
projection, and a run-up reads the ring's displacement directly.

What is exact: the static response to loads on boundary dofs (whatever N), and the boundary
deflection under any static load (the reduced boundary stiffness is the exact Schur
complement and the modal equations decouple in K); the interior deflection under a
distributed load such as gravity is exact only up to the truncated modes
(sum over the dropped j of phi_j phi_j^T f_i / omega_j^2). Eigenvalues converge from the
Rayleigh-Ritz side as the cut-off rises; Guyan's reduction is the case N = 0.

The unreduced option (``method="none"``) gives T = I, every dof a boundary dof, so analyses
take a reduced or a full model through one interface.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.linalg
from threadpoolctl import threadpool_limits

from ..errors import ParameterError
from .assembly import Matrices, Structure, _unknown
from .modes import _first_order, speed_rad_s

__all__ = ["BOUNDARY_DOFS", "ReducedModel", "ReductionReport", "reduce_structure"]

#: The choices of the boundary dofs kept per boundary shaft node.
BOUNDARY_DOFS = ("all", "translations")
_METHODS = ("craig-bampton", "none")


def _speed(value, name: str) -> float:
    w = speed_rad_s(value, f"reduce_structure: {name}")
    if np.ndim(w):
        raise ParameterError(f"reduce_structure: {name} must be one value, got {value!r}")
    w = float(w)
    if w <= 0.0:
        raise ParameterError(f"reduce_structure: {name} must be > 0, got {w:g} rad/s")
    return w


def _static(structure: Structure) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """M, C, G, K of the structure without its bearings (shaft, disks, masses, supports)."""
    n = structure.n_dof
    mats = {k: np.zeros((n, n)) for k in "MCGK"}
    for key, idx, val in structure._static_blocks:
        mats[key][np.ix_(idx, idx)] += val
    return mats["M"], mats["C"], mats["G"], mats["K"]


def _oscillating(lam: np.ndarray) -> np.ndarray:
    scale = max(float(np.abs(lam).max()), 1e-300) if lam.size else 1.0
    osc = lam[lam.imag > 1e-7 * scale]
    return osc[np.argsort(osc.imag, kind="stable")]


def _eigenvalues(mats, speed: float) -> np.ndarray:
    """Oscillating eigenvalues (Im > 0, ascending) of the first-order system of ``mats``."""
    try:
        A = _first_order(mats, speed)
    except np.linalg.LinAlgError:
        raise ParameterError("reduced model: the mass matrix is not positive definite") from None
    with threadpool_limits(1, "blas"):
        return _oscillating(scipy.linalg.eigvals(A, check_finite=False, overwrite_a=True))


@dataclass(frozen=True, eq=False)
class ReductionReport:
    """The reduced model's eigenvalues against the full model's at one speed.

    Attributes
    ----------
    speed : float
        The rotor speed, rad/s (the bearings' coefficients are taken at it).
    full : numpy.ndarray
        The full model's oscillating eigenvalues (1/s), by ascending Im.
    reduced : numpy.ndarray
        The reduced model's, likewise (fewer).
    error : numpy.ndarray
        |lambda_r - lambda| / |lambda| of each reduced eigenvalue against the full one of the
        same rank.
    retained : numpy.ndarray
        Whether each compared mode lies below the cut-off (Im(lambda) < cut-off).
    in_range : numpy.ndarray
        Whether it lies in the range of interest, Im(lambda) <= the top speed (the cut-off
        over the factor): Craig-Bampton's errors grow towards the cut-off (about 1e-2 at
        half of it), so the accuracy of a reduction is stated in this range.
    cutoff : float
        The cut-off, rad/s (infinite for an unreduced model).
    top_speed : float
        The top of the range of interest, rad/s.
    states : tuple of int
        First-order states (full, reduced).
    status : str
        "ok".
    message : str
        The largest error in the retained range, in words.
    """

    speed: float
    full: np.ndarray
    reduced: np.ndarray
    error: np.ndarray
    retained: np.ndarray
    in_range: np.ndarray
    cutoff: float
    top_speed: float
    states: tuple[int, int]
    status: str = "ok"
    message: str = ""

    @property
    def max_error(self) -> float:
        """The largest relative eigenvalue error up to the top speed (0 if no mode is there)."""
        e = self.error[self.in_range]
        return float(e.max()) if e.size else 0.0

    def to_dataset(self):
        """The comparison as an xarray Dataset.

        Returns
        -------
        xarray.Dataset
            ``frequency_full``, ``frequency_reduced`` (Hz), ``growth_full``,
            ``growth_reduced`` (Re lambda, 1/s), ``error`` and ``retained`` on ``mode``; the
            speed, cut-off and top speed (rad/s) and the state counts as attributes.
        """
        import xarray as xr

        k = self.error.size
        f, r = self.full[:k], self.reduced[:k]
        tau = 2.0 * np.pi
        return xr.Dataset(
            {"frequency_full": ("mode", f.imag / tau, {"units": "Hz"}),
             "frequency_reduced": ("mode", r.imag / tau, {"units": "Hz"}),
             "growth_full": ("mode", f.real, {"units": "1/s"}),
             "growth_reduced": ("mode", r.real, {"units": "1/s"}),
             "error": ("mode", self.error, {"units": "1", "long_name":
                       "relative eigenvalue error |lambda_r - lambda| / |lambda|"}),
             "retained": ("mode", self.retained, {"long_name": "below the cut-off"}),
             "in_range": ("mode", self.in_range, {"long_name": "up to the top speed"})},
            coords={"mode": np.arange(1, k + 1)},
            attrs={"speed": self.speed, "speed_units": "rad/s", "cutoff": self.cutoff,
                   "cutoff_units": "rad/s", "top_speed": self.top_speed,
                   "states_full": self.states[0],
                   "states_reduced": self.states[1], "status": self.status,
                   "message": self.message},
        )  # fmt: skip


@dataclass(frozen=True, eq=False)
class ReducedModel:
    """A structure's reduced model: the basis T, the projected matrices, named coordinates.

    Made by :func:`reduce_structure`; the module docstring has the equations.

    Attributes
    ----------
    structure : Structure
        The full structure.
    T : numpy.ndarray
        The basis, full dofs x reduced coordinates: q = T q_r.
    dofs : tuple of str
        Names of the reduced coordinates: the boundary dofs (structure names such as
        ``"n3.x"``), then ``"mode1"`` ... ``"modeN"``.
    boundary : tuple of str
        The boundary dofs, kept physical: the first ``len(boundary)`` reduced coordinates.
    nodes : tuple of str
        The boundary nodes (bearing stations, their supports, and the named nodes), then the
        liquid rings (their names) with the nodes they sit on.
    omega : numpy.ndarray
        The kept fixed-interface modes' natural frequencies, rad/s, ascending.
    cutoff : float
        The frequency cut-off, rad/s: every fixed-interface mode below it is kept (with a
        number of modes asked, the frequency of the first mode left out; infinite for
        ``method="none"``).
    top_speed : float
        The top of the range of interest, rad/s: the cut-off over the factor (the given top
        speed); :meth:`report` states the accuracy up to it.
    method : str
        "craig-bampton" or "none".
    M, C, G, K : numpy.ndarray
        The projected matrices without the bearings (T^T M T, ...); :meth:`matrices` adds the
        bearings at a speed.
    """

    structure: Structure
    T: np.ndarray
    dofs: tuple[str, ...]
    boundary: tuple[str, ...]
    nodes: tuple[str, ...]
    omega: np.ndarray
    cutoff: float
    top_speed: float
    method: str
    M: np.ndarray = field(repr=False)
    C: np.ndarray = field(repr=False)
    G: np.ndarray = field(repr=False)
    K: np.ndarray = field(repr=False)

    @cached_property
    def _rows(self) -> np.ndarray:
        """Reduced index of each full dof (-1 for an interior one)."""
        rows = np.full(self.structure.n_dof, -1)
        for k, d in enumerate(self.boundary):
            rows[self.structure.dof_index(d)] = k
        return rows

    @property
    def n(self) -> int:
        """Number of reduced coordinates (boundary dofs + modes)."""
        return len(self.dofs)

    @property
    def n_modes(self) -> int:
        """Number of fixed-interface modes kept."""
        return self.n - len(self.boundary)

    @property
    def states(self) -> tuple[int, int]:
        """First-order state sizes (full 2 n_dof, reduced 2 n)."""
        return 2 * self.structure.n_dof, 2 * self.n

    def index(self, dof: str) -> int:
        """Position of a named reduced coordinate (a boundary dof or ``"modeK"``).

        Parameters
        ----------
        dof : str
            ``"n3.x"`` (a boundary dof) or ``"mode2"``.

        Returns
        -------
        int

        Raises
        ------
        ParameterError
            For a name that is no reduced coordinate (an interior dof, or unknown).
        """
        try:
            return self.dofs.index(dof)
        except ValueError:
            where = "an interior dof (not kept physical)" if dof in self.structure.dofs else (
                "unknown")  # fmt: skip
            raise ParameterError(f"ReducedModel: {dof!r} is no reduced coordinate: "
                                 f"{where}") from None  # fmt: skip

    def matrices(self, speed: float = 0.0) -> Matrices:
        """Reduced M, C, G, K with the bearings at a speed on their physical boundary dofs.

        Parameters
        ----------
        speed : float or pint.Quantity, optional
            The speed at which speed-dependent bearing coefficients are taken, rad/s (G is per
            rad/s: multiply it by the speed yourself).

        Returns
        -------
        Matrices
            ``(M, C, G, K)``, n x n in the order of :attr:`dofs`; equal to T^T X T of the full
            model's matrices at that speed.

        Raises
        ------
        ParameterError
            For a speed outside a bearing table that refuses it.
        """
        w = float(speed_rad_s(speed))
        K, C = self.K.copy(), self.C.copy()
        s = self.structure
        for key, idx, val in s._blocks(w)[len(s._static_blocks):]:
            r = self._rows[idx]
            (K if key == "K" else C)[np.ix_(r, r)] += val
        return Matrices(self.M, C, self.G, K)

    def expand(self, q_r: np.ndarray) -> np.ndarray:
        """Full dofs from reduced coordinates: q = T q_r.

        Parameters
        ----------
        q_r : array_like
            Reduced coordinates, shape (n,) or (n, k) (k columns: time steps, mode shapes).

        Returns
        -------
        numpy.ndarray
            Shape (n_dof,) or (n_dof, k), in the order of ``structure.dofs``.

        Raises
        ------
        ParameterError
            For a first axis that is not of length n.
        """
        q = np.asarray(q_r)
        if q.ndim not in (1, 2) or q.shape[0] != self.n:
            raise ParameterError(f"ReducedModel.expand: q_r must have {self.n} rows, got shape "
                                 f"{q.shape}")  # fmt: skip
        return self.T @ q

    def force(self, f: np.ndarray) -> np.ndarray:
        """Reduced force from a full one: f_r = T^T f (a boundary force keeps its row).

        Parameters
        ----------
        f : array_like
            Forces on the full dofs, shape (n_dof,) or (n_dof, k).

        Returns
        -------
        numpy.ndarray
            Shape (n,) or (n, k).

        Raises
        ------
        ParameterError
            For a first axis that is not of length n_dof.
        """
        a = np.asarray(f)
        if a.ndim not in (1, 2) or a.shape[0] != self.structure.n_dof:
            raise ParameterError(f"ReducedModel.force: f must have {self.structure.n_dof} "
                                 f"rows, got shape {a.shape}")  # fmt: skip
        return self.T.T @ a

    def eigenvalues(self, speed=0.0) -> np.ndarray:
        """The reduced model's oscillating eigenvalues at a speed, bearings attached.

        Parameters
        ----------
        speed : float or pint.Quantity, optional
            The rotor speed (plain numbers rad/s).

        Returns
        -------
        numpy.ndarray
            Complex eigenvalues, Im > 0, ascending, 1/s.

        Raises
        ------
        ParameterError
            For a bad speed.
        """
        w = float(speed_rad_s(speed))
        return _eigenvalues(self.matrices(w), w)

    def report(self, speed=0.0) -> ReductionReport:
        """The reduced eigenvalues against the full model's (dense) at a speed.

        Parameters
        ----------
        speed : float or pint.Quantity, optional
            The rotor speed (plain numbers rad/s); the bearings are linear at it.

        Returns
        -------
        ReductionReport
            Relative errors of the modes of equal rank, and which lie below the cut-off.

        Raises
        ------
        ParameterError
            For a bad speed.

        Examples
        --------
        >>> from liquidrotor.structure import Structure, ShaftElement, BearingElement
        >>> from liquidrotor.structure import reduce_structure
        >>> nodes = {f"n{i}": 0.1 * i for i in range(11)}
        >>> s = Structure(nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05)
        ...                       for i in range(10)],
        ...               bearings=[BearingElement("n0", kxx=1e7), BearingElement("n10", kxx=1e7)])
        >>> red = reduce_structure(s, top_speed=1000.0)
        >>> rep = red.report(500.0)
        >>> rep.states, bool(rep.max_error < 1e-3)
        ((88, 20), True)
        """
        w = float(speed_rad_s(speed))
        s = self.structure
        full = _eigenvalues(s.matrices(w), w)
        red = self.eigenvalues(w)
        k = min(full.size, red.size)
        err = np.abs(red[:k] - full[:k]) / np.maximum(np.abs(full[:k]), 1e-300)
        keep = full[:k].imag < self.cutoff
        span = full[:k].imag <= self.top_speed * (1.0 + 1e-12)

        def worst(sel):
            return float(err[sel].max()) if sel.any() else 0.0

        msg = (f"{self.n_modes} fixed-interface modes + {len(self.boundary)} boundary dofs: "
               f"{self.states[1]} states of {self.states[0]}; at {w:.6g} rad/s the largest "
               f"relative eigenvalue error is {worst(span):.3g} over {int(span.sum())} modes up "
               f"to {self.top_speed:.6g} rad/s, {worst(keep):.3g} over {int(keep.sum())} below "
               f"the cut-off {self.cutoff:.6g} rad/s")  # fmt: skip
        return ReductionReport(w, full, red, err, keep, span, self.cutoff, self.top_speed,
                               self.states, "ok", msg)  # fmt: skip


def _boundary_nodes(structure: Structure, nodes) -> tuple[str, ...]:
    if isinstance(nodes, str):
        nodes = (nodes,)
    try:
        nodes = tuple(nodes)
    except TypeError:
        raise ParameterError(f"reduce_structure: nodes must be a sequence of node names, "
                             f"got {nodes!r}") from None  # fmt: skip
    known = list(structure.node_order) + [s.name for s in structure.supports]
    for i, nd in enumerate(nodes):
        if nd not in known:
            raise _unknown(f"reduce_structure: nodes[{i}]", str(nd), known)
    want = set(nodes)
    for b in (*structure.bearings, *structure.films):  # linear and nonlinear stations
        want.add(b.node)
        if b.link is not None:
            want.add(b.link)
    want.update(f.node for f in structure.liquids)  # continuum fillings act on their node
    for r in structure.rings:  # the ring and its disk node: boundary (module docstring)
        want.update((r.node, r.name))
    known += [r.name for r in structure.rings]
    return tuple(nd for nd in known if nd in want)


def _basis(Ks, Ms, i, b, wc, n_modes, bnodes):
    """Static constraint modes Psi = -K_ii^-1 K_ib and the fixed-interface modes (w^2, Phi)
    below the cut-off ``wc`` (or the lowest ``n_modes``, the next one's frequency then being
    the cut-off): returns (Psi, w2, Phi, wc)."""
    Kii, Mii = Ks[np.ix_(i, i)], Ms[np.ix_(i, i)]
    with threadpool_limits(1, "blas"):
        try:
            cho = scipy.linalg.cho_factor(Kii, check_finite=False)
            # a free rigid-body motion leaves a pivot at round-off instead of failing
            pivots = np.diag(cho[0]) ** 2 / np.maximum(np.diag(Kii), 1e-300)
            if pivots.size and pivots.min() < 1e-10:
                raise np.linalg.LinAlgError
        except np.linalg.LinAlgError:
            raise ParameterError(
                f"reduce_structure: the boundary nodes {list(bnodes)} do not hold the shaft "
                "(with them fixed a rigid-body motion is left free: K_ii is singular); name "
                "more nodes, or keep the rotations (boundary='all')") from None
        Psi = -scipy.linalg.cho_solve(cho, Ks[np.ix_(i, b)], check_finite=False)
        try:
            if i.size == 0:
                w2, Phi = np.zeros(0), np.zeros((i.size, 0))
            elif wc is not None:
                w2, Phi = scipy.linalg.eigh(Kii, Mii, subset_by_value=(-np.inf, wc * wc),
                                            check_finite=False)  # fmt: skip
            else:  # one more: its frequency is the cut-off
                top = min(n_modes, i.size - 1)
                w2, Phi = scipy.linalg.eigh(Kii, Mii, subset_by_index=(0, top),
                                            check_finite=False)  # fmt: skip
                wc = float(np.sqrt(max(w2[-1], 0.0))) if n_modes < i.size else np.inf
                w2, Phi = w2[:n_modes], Phi[:, :n_modes]
        except np.linalg.LinAlgError:
            raise ParameterError("reduce_structure: the interior mass matrix M_ii is not "
                                 "positive definite (a dof without mass)") from None  # fmt: skip
    return Psi, w2, Phi, wc


def reduce_structure(structure: Structure, nodes: Sequence[str] = (), *, top_speed=None,
                     cutoff=None, factor: float = 3.0, n_modes: int | None = None,
                     boundary: str = "all", method: str = "craig-bampton",
                     ) -> ReducedModel:  # fmt: skip
    """Craig-Bampton reduction with the bearing stations and named nodes kept physical.

    Parameters
    ----------
    structure : Structure
        The full structure.
    nodes : sequence of str, optional
        Further boundary nodes (forced or observed nodes); the bearing stations (linear,
        film and contact) and their supports, the nodes of liquid fillings, and every liquid
        ring with its node, are always boundary nodes.
    top_speed : float or pint.Quantity, optional
        The top speed of the analyses (plain numbers rad/s): the cut-off is ``factor`` times it.
    cutoff : float or pint.Quantity, optional
        The cut-off itself (plain numbers rad/s; a quantity in Hz, rpm or rad/s); every
        fixed-interface mode at or below it is kept.
    factor : float, optional
        The cut-off over the top speed (default 3); with ``cutoff`` or ``n_modes`` the top
        speed of the range of interest is the cut-off over it.
    n_modes : int, optional
        Keep this many fixed-interface modes instead (0: Guyan's static condensation).
    boundary : {"all", "translations"}, optional
        The dofs kept per boundary shaft node: all four, or x and y only (the bearings act on
        translations; the rotations are then interior and reduced).
    method : {"craig-bampton", "none"}, optional
        "none" returns the identity reduction (all dofs physical, no modes).

    Returns
    -------
    ReducedModel

    Raises
    ------
    ParameterError
        For an unknown node (with the closest name), a cut-off, top speed or factor <= 0, a
        bad ``n_modes``, none or two of ``top_speed``/``cutoff``/``n_modes``, or a boundary that
        leaves the interior free to move rigidly (singular K_ii) or without mass.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, Disk, BearingElement
    >>> from liquidrotor.structure import reduce_structure
    >>> nodes = {f"n{i}": 0.05 * i for i in range(31)}
    >>> s = Structure(nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05)
    ...                       for i in range(30)], disks=[Disk("n10", m=20.0, Id=0.1, Ip=0.2)],
    ...               bearings=[BearingElement("n0", kxx=1e7), BearingElement("n30", kxx=1e7)])
    >>> red = reduce_structure(s, ["n10"], top_speed=lr.Q_(6000, "rpm"))
    >>> red.boundary[:4], red.dofs[-1], red.states
    (('n0.x', 'n0.y', 'n0.theta_x', 'n0.theta_y'), 'mode2', (248, 28))
    """
    if not isinstance(structure, Structure):
        raise ParameterError(f"reduce_structure: structure must be a Structure, "
                             f"got {type(structure).__name__}")  # fmt: skip
    structure._refuse_lumped("reduce_structure", allow=("rings",))
    if method not in _METHODS:
        raise ParameterError(f"reduce_structure: method must be one of {_METHODS}, "
                             f"got {method!r}")  # fmt: skip
    if boundary not in BOUNDARY_DOFS:
        raise ParameterError(f"reduce_structure: boundary must be one of {BOUNDARY_DOFS}, "
                             f"got {boundary!r}")  # fmt: skip
    bnodes = _boundary_nodes(structure, nodes)
    Ms, Cs, Gs, Ks = _static(structure)
    n = structure.n_dof
    if method == "none":
        return ReducedModel(structure, np.eye(n), structure.dofs, structure.dofs,
                            bnodes, np.zeros(0), np.inf, np.inf, "none", Ms, Cs, Gs, Ks)
    given = [k for k, v in (("top_speed", top_speed), ("cutoff", cutoff), ("n_modes", n_modes))
             if v is not None]  # fmt: skip
    if len(given) != 1:
        raise ParameterError("reduce_structure: give exactly one of top_speed, cutoff and "
                             f"n_modes, got {given or 'none'}")  # fmt: skip
    if isinstance(factor, bool) or not isinstance(factor, int | float) or not factor > 0.0:
        raise ParameterError(f"reduce_structure: factor must be > 0, got {factor!r}")
    wc = None
    if top_speed is not None:
        wc = float(factor) * _speed(top_speed, "top_speed")
    elif cutoff is not None:
        wc = _speed(cutoff, "cutoff")
    elif isinstance(n_modes, bool) or not isinstance(n_modes, int | np.integer) or n_modes < 0:
        raise ParameterError(f"reduce_structure: n_modes must be an integer >= 0, "
                             f"got {n_modes!r}")  # fmt: skip
    keep = ("x", "y") if boundary == "translations" else None
    bset = {nd for nd in bnodes}
    b = [i for i, d in enumerate(structure.dofs)
         if d.split(".")[0] in bset and (keep is None or d.split(".")[1] in keep)]
    b = np.array(b, dtype=int)
    i = np.setdiff1d(np.arange(n), b)
    if n_modes is not None and n_modes > i.size:
        raise ParameterError(f"reduce_structure: n_modes must be <= {i.size} (the interior "
                             f"dofs), got {n_modes}")  # fmt: skip
    Psi, w2, Phi, wc = _basis(Ks, Ms, i, b, wc, n_modes, bnodes)
    omega = np.sqrt(np.maximum(w2, 0.0))
    if wc is None:  # no interior dofs
        wc = np.inf
    nb, nm = b.size, omega.size
    T = np.zeros((n, nb + nm))
    T[b, np.arange(nb)] = 1.0
    T[np.ix_(i, np.arange(nb))] = Psi
    T[np.ix_(i, nb + np.arange(nm))] = Phi
    with threadpool_limits(1, "blas"):
        Mr, Cr, Gr, Kr = (T.T @ X @ T for X in (Ms, Cs, Gs, Ks))
    bdofs = tuple(structure.dofs[k] for k in b)
    names = bdofs + tuple(f"mode{k + 1}" for k in range(nm))
    return ReducedModel(structure, T, names, bdofs, bnodes, omega, float(wc),
                        float(wc) / float(factor), method,
                        (Mr + Mr.T) / 2, Cr, Gr, (Kr + Kr.T) / 2)  # fmt: skip
