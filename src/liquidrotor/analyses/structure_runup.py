r"""Run-ups of finite-element rotors with nonlinear film stations (any number of bearings).

:func:`runup_structure` (also reached as :func:`liquidrotor.runup` with a
:class:`~liquidrotor.structure.Structure`) integrates

.. math::

    M q'' + (C + \phi' G) q' + (K + \phi' K_1 + \phi'^2 K_2) q = f_g + \sum_k B_k F_k
        + \sum_d f_d(t)

(:mod:`.structure_integrator` has the equations, the film forces F_k of the stations and the
imbalances f_d) with the compiled Rosenbrock engine of :mod:`liquidrotor.integrate`, at the
prescribed speed of a :class:`~liquidrotor.model.profiles.SpeedProfile` (the ramp f0 + rate t
by default), from the static equilibrium at the start speed
(:func:`liquidrotor.structure.equilibrium`), at rest. The matrices come from a
:class:`RunupModel`: by default the structure's own (every dof), or any model with its
matrices and the coordinates of its stations and nodes (a reduced model whose boundary keeps
the stations' journals physical).

The result is an xarray Dataset indexed by ``station`` (the film stations' tags), ``disk``
(the disks' nodes) and ``ring`` (the liquid rings' names,
:class:`~liquidrotor.structure.RingFilling`, on any node). On ``t`` x ``station``: ``x``,
``y`` (m), ``eps``, ``h_min`` (m); on ``t`` x ``disk``: ``disk_x``, ``disk_y`` (m); on ``t``
x ``ring``: ``ring_x``, ``ring_y``, ``ring_offset`` (m) of the liquid rings (coordinate
``ring_node``: the node each sits on); ``f`` (Hz) and ``phi`` (rad) on ``t``; per
``revolution``: ``eps_max``, ``eps_min`` (x ``station``), ``disk_max``, ``disk_min`` (m, x
``disk``), ``swirl_max``, ``swirl_min`` (1/s, x ``station``: (x y' - y x') / C^2, its sign
the whirl direction), ``rev_t``, ``rev_f``; at stations with a wall
(:class:`~liquidrotor.bearings.ContactBearing`) ``contact_force``, ``friction_force``,
``friction_torque``, ``in_contact`` on ``t`` x ``station`` and ``rev_contact`` per
revolution; orbit snapshots ``snap_t`` on ``snapshot`` (the requested speed, Hz) x
``sample``, ``snap_x``, ``snap_y`` (m, x ``station``) and ``snap_disk_x``, ``snap_disk_y``
(m, x ``disk``). ``attrs["status"]`` and ``attrs["message"]`` say how it ended;
``attrs["reduction"]`` is ``"none"`` or the reduction's method, with (reduced) the state
counts ``states_full`` and ``states_reduced``, ``n_modes``, ``cutoff`` (rad/s) and the
eigenvalue comparison at the start speed (``reduction_report``, ``reduction_max_error``).

A liquid ring's stiffness changes with the speed, k_R + k_R2 Omega^2 and the circulatory
Omega terms of its friction: the model carries the split K + Omega K_1 + Omega^2 K_2 of
:meth:`~liquidrotor.structure.Structure.stiffness_terms` (:class:`RunupModel`; the ring's
equations are in :mod:`.structure_integrator`), and the engine evaluates it at the prescribed
Omega(t). Linear bearings (:class:`~liquidrotor.structure.BearingElement`) whose coefficients
change with the speed are refused (as tables against the speed on a rotor with rings).

The status is ``completed``, ``contact`` (a journal reached its model's domain limit or
``eps_contact``), ``film_limit`` (the steps collapsed with a film thinner than
:data:`~liquidrotor.analyses.runup.FILM_VALIDITY_FRACTION` of its clearance),
``step_size_collapse`` or ``interrupted`` (Ctrl-C between chunks keeps what was computed).
"""

from __future__ import annotations

import dataclasses
import logging
import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from .. import integrate as ig
from ..bearings.codes import CLOSED_FORM, ClosedFormCode, KernelCode
from ..bearings.dispatch import kernel_data
from ..errors import ParameterError, replace_options
from ..model.profiles import SpeedProfile
from ..structure import (
    FilmBearingStation,
    Imbalance,
    ReducedModel,
    Structure,
    equilibrium,
    gravity_load,
    reduce_structure,
)
from ..structure.linearise import linearised
from ..structure.statics import G_STANDARD
from ..units import check_scalar, is_quantity, speed_to_hz
from .runup import FILM_VALIDITY_FRACTION, RunupOptions, _first_time_at, _speed_profile
from .runup_dataset import CONTACT_STATES, complete_snapshots, contact_states, wall_variables
from .structure_integrator import STATUS_NAMES, StructureRunupParams

__all__ = ["RunupModel", "runup_structure"]

log = logging.getLogger(__name__)


@dataclass(frozen=True, eq=False)
class RunupModel:
    """The equations a structure's run-up integrates: matrices, stations, node coordinates.

    Parameters
    ----------
    M, C, G, K : numpy.ndarray
        Mass (symmetric positive definite, any pattern), damping, gyroscopic (per rad/s) and
        stiffness matrices on the model's n coordinates.
    f_gravity : numpy.ndarray
        The constant load on the coordinates (gravity), N.
    stations : sequence of FilmBearingStation
        The nonlinear stations.
    node_dofs : mapping of str to (int, int)
        The coordinates of the physical x, y displacement of each node the model keeps
        (the stations' journals and supports, the disks and the imbalances' nodes).
    dofs : sequence of str
        Names of the n coordinates.
    q0 : numpy.ndarray, optional
        The static equilibrium at the start speed (default: solved on the model).
    T : numpy.ndarray, optional
        The basis to the structure's dofs (q = T q_model) of a reduced model: it scales the
        absolute tolerance of the modal coordinates (``"modeK"``) to the largest physical
        translation a unit of each moves.
    info : mapping, optional
        What the result's attributes say about the model (a reduction's summary).
    K1, K2 : numpy.ndarray, optional
        The stiffness per rad/s and per (rad/s)^2 of speed (the liquid rings' circulatory and
        speed-dependent terms): the stiffness at Omega is K + Omega K1 + Omega^2 K2, and K is
        its constant part (default zeros).

    Raises
    ------
    ParameterError
        For matrices of the wrong shape or not finite, or a station whose journal or support
        the model does not keep.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> m = RunupModel.from_structure(s)
    >>> m.M.shape, m.node_dofs["B"]
    ((8, 8), (4, 5))
    """

    M: np.ndarray
    C: np.ndarray
    G: np.ndarray
    K: np.ndarray
    f_gravity: np.ndarray
    stations: tuple[FilmBearingStation, ...]
    node_dofs: Mapping[str, tuple[int, int]]
    dofs: tuple[str, ...]
    q0: np.ndarray | None = field(default=None)
    T: np.ndarray | None = field(default=None, repr=False)
    info: Mapping[str, object] = field(default_factory=dict)
    K1: np.ndarray | None = field(default=None, repr=False)
    K2: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        n = np.asarray(self.M).shape[0]
        for key in ("K1", "K2"):
            if getattr(self, key) is None:
                object.__setattr__(self, key, np.zeros((n, n)))
        for key in ("M", "C", "G", "K", "K1", "K2"):
            a = np.array(getattr(self, key), dtype=float)
            if a.shape != (n, n) or not np.all(np.isfinite(a)):
                raise ParameterError(f"RunupModel: {key} must be a finite {n} x {n} matrix, "
                                     f"got shape {a.shape}")  # fmt: skip
            object.__setattr__(self, key, a)
        f = np.array(self.f_gravity, dtype=float).reshape(-1)
        if f.size != n or not np.all(np.isfinite(f)):
            raise ParameterError(f"RunupModel: f_gravity must be {n} finite numbers")
        object.__setattr__(self, "f_gravity", f)
        object.__setattr__(self, "stations", tuple(self.stations))
        object.__setattr__(self, "dofs", tuple(self.dofs))
        if len(self.dofs) != n:
            raise ParameterError(f"RunupModel: dofs must name the {n} coordinates")
        nd = {str(k): (int(v[0]), int(v[1])) for k, v in dict(self.node_dofs).items()}
        for k, (a, b) in nd.items():
            if not (0 <= a < n and 0 <= b < n):
                raise ParameterError(f"RunupModel: node_dofs[{k!r}] = {(a, b)} out of range")
        object.__setattr__(self, "node_dofs", nd)
        for st in self.stations:
            for node in (st.node, st.link):
                if node is not None and node not in nd:
                    raise ParameterError(f"RunupModel: station {st.tag!r}: node {node!r} is "
                                         "not kept by the model (node_dofs)")  # fmt: skip
        if self.q0 is not None:
            q = np.array(self.q0, dtype=float).reshape(-1)
            if q.size != n or not np.all(np.isfinite(q)):
                raise ParameterError(f"RunupModel: q0 must be {n} finite numbers")
            object.__setattr__(self, "q0", q)
        if self.T is not None:
            T = np.array(self.T, dtype=float)
            if T.ndim != 2 or T.shape[1] != n or not np.all(np.isfinite(T)):
                raise ParameterError(f"RunupModel: T must be a finite matrix of {n} columns, "
                                     f"got shape {T.shape}")  # fmt: skip
            object.__setattr__(self, "T", T)
        object.__setattr__(self, "info", dict(self.info))

    @property
    def n(self) -> int:
        """Number of coordinates."""
        return self.M.shape[0]

    def stiffness(self, speed: float) -> np.ndarray:
        """The stiffness at a speed, K + Omega K1 + Omega^2 K2.

        Parameters
        ----------
        speed : float
            Omega, rad/s.

        Returns
        -------
        numpy.ndarray
            n x n, N/m.

        Examples
        --------
        >>> import numpy as np
        >>> m = RunupModel(np.eye(2), np.zeros((2, 2)), np.zeros((2, 2)), np.eye(2),
        ...                np.zeros(2), (), {}, ("a", "b"), K2=np.eye(2))
        >>> float(m.stiffness(3.0)[0, 0])
        10.0
        """
        w = float(speed)
        return self.K + w * self.K1 + w * w * self.K2

    @classmethod
    def from_structure(cls, structure: Structure, speed: float = 0.0, gravity: str | None = None,
                       g: float = G_STANDARD) -> RunupModel:  # fmt: skip
        """The unreduced model of a structure: every dof, the matrices at ``speed``.

        Parameters
        ----------
        structure : Structure
            The rotor with its film stations.
        speed : float, optional
            Speed (rad/s) at which speed-dependent linear bearings are taken.
        gravity : {"across", "along", "off"}, optional
            The gravity load (:func:`~liquidrotor.structure.gravity_load`).
            None (the default) takes the structure's own ``gravity`` (its file's;
            "across" unless set).
        g : float, optional
            Gravity, m/s^2.

        Returns
        -------
        RunupModel

        Raises
        ------
        ParameterError
            For a bad gravity option.
        """
        w = float(speed)
        m = structure.matrices(w)
        nodes = {}
        for d in structure.dofs:
            node, _, ax = d.rpartition(".")
            if ax == "x":
                i = structure.dof_index(d)
                nodes[node] = (i, i + 1)
        K1, K2 = _ring_terms(structure)
        return cls(m.M, m.C, m.G, m.K - w * K1 - w * w * K2,
                   gravity_load(structure, gravity, g), structure.films, nodes, structure.dofs,
                   K1=K1, K2=K2)  # fmt: skip

    @classmethod
    def from_reduced(cls, reduced: ReducedModel, structure: Structure | None = None,
                     speed: float = 0.0, gravity: str | None = None, g: float = G_STANDARD,
                     ) -> RunupModel:  # fmt: skip
        """The run-up model of a reduction: its matrices, stations on its boundary coordinates.

        M, C, G, K are the reduced ones (G projected once with the basis, which does not depend
        on the speed; linear bearings at ``speed`` on their boundary rows), the gravity load is
        T^T f_g, and every station's journal (and support) reads the physical x, y of its
        boundary node. The reduction's eigenvalues against the full model's, with the films
        linearised at the equilibrium at ``speed``, are summarised in :attr:`info`.

        Parameters
        ----------
        reduced : ReducedModel
            A :func:`~liquidrotor.structure.reduce_structure` of the structure whose boundary
            holds every film station's node and support (and the disks to observe).
        structure : Structure, optional
            The reduced structure (default ``reduced.structure``; another one is refused).
        speed : float, optional
            Speed (rad/s) of the linear bearings and of the eigenvalue report.
        gravity : {"across", "along", "off"}, optional
            The gravity load (:func:`~liquidrotor.structure.gravity_load`).
            None (the default) takes the structure's own ``gravity`` (its file's;
            "across" unless set).
        g : float, optional
            Gravity, m/s^2.

        Returns
        -------
        RunupModel

        Raises
        ------
        ParameterError
            For another structure than the reduced one, or a film station's node or support
            that is not a boundary node with its x and y kept.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
        >>> from liquidrotor.structure import reduce_structure
        >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
        >>> nodes = {f"n{i}": 0.1 * i for i in range(7)}
        >>> s = Structure(nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.06)
        ...                       for i in range(6)],
        ...               films=[FilmBearingStation("n0", **b), FilmBearingStation("n6", **b)])
        >>> red = reduce_structure(s, ["n0", "n6"], n_modes=4)
        >>> m = RunupModel.from_reduced(red, speed=200.0)
        >>> m.n, m.node_dofs["n6"], m.info["states_full"]
        (12, (4, 5), 56)
        """
        if not isinstance(reduced, ReducedModel):
            raise ParameterError(f"RunupModel.from_reduced: reduced must be a ReducedModel, "
                                 f"got {type(reduced).__name__}")  # fmt: skip
        s = reduced.structure
        if structure is not None and structure is not s:
            raise ParameterError("RunupModel.from_reduced: structure is not the structure the "
                                 "model was reduced from")  # fmt: skip
        w = float(speed)
        m = reduced.matrices(w)
        bset = set(reduced.boundary)
        nodes = {nd: (reduced.index(f"{nd}.x"), reduced.index(f"{nd}.y"))
                 for nd in reduced.nodes if f"{nd}.x" in bset and f"{nd}.y" in bset}
        for st in s.films:
            for nd in (st.node, st.link):
                if nd is not None and nd not in nodes:
                    raise ParameterError(f"RunupModel.from_reduced: station {st.tag!r}: node "
                                         f"{nd!r} is not a boundary node of the reduction "
                                         "(name it in reduce_structure(nodes=...))")
        f_r = reduced.force(gravity_load(s, gravity, g))
        info = {"reduction": reduced.method, "states_full": reduced.states[0],
                "states_reduced": reduced.states[1], "n_modes": reduced.n_modes,
                "boundary_nodes": ", ".join(reduced.nodes), "cutoff": reduced.cutoff,
                "cutoff_units": "rad/s"}  # fmt: skip
        if reduced.method != "none" and s.films and w > 0.0:
            lin, _ = linearised(s, w, gravity, g)
            rep = dataclasses.replace(reduced, structure=lin).report(w)
            info.update({"reduction_report": rep.message,
                         "reduction_max_error": rep.max_error})  # fmt: skip
        K1, K2 = _ring_terms(s, reduced.T)
        return cls(m.M, m.C, m.G, m.K - w * K1 - w * w * K2, f_r, s.films, nodes, reduced.dofs,
                   T=reduced.T, info=info, K1=K1, K2=K2)  # fmt: skip


def _ring_terms(structure: Structure, T: np.ndarray | None = None,
                ) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """The liquid rings' K_1 and K_2 (:meth:`~liquidrotor.structure.Structure.stiffness_terms`),
    projected T^T K T when T is given; zeros without rings (whatever the bearings)."""
    if structure.rings:
        _, K1, K2 = structure.stiffness_terms()
        if T is not None:
            K1, K2 = T.T @ K1 @ T, T.T @ K2 @ T  # ring dofs are boundary: exact
        return K1, K2
    n = structure.n_dof if T is None else T.shape[1]
    return np.zeros((n, n)), np.zeros((n, n))


def _model_equilibrium(model: RunupModel, omega: float) -> np.ndarray:
    """Newton on K q - sum B_k F_k(B_k^T q) - f_g = 0 in the model's coordinates."""
    sel = _station_dofs(model)
    q = np.zeros(model.n)
    c_max = max(st.C for st in model.stations)
    K = model.stiffness(omega)
    for _ in range(100):
        R = K @ q - model.f_gravity
        J = K.copy()
        for k, st in enumerate(model.stations):
            (jx, jy), (sx, sy) = sel[k]
            if st.pinned:  # a rigid bearing holds its journal at the centre
                for i in (jx, jy):
                    R[i] = q[i]
                    J[i] = 0.0
                    J[i, i] = 1.0
                continue
            d = q[[jx, jy]] - (q[[sx, sy]] if sx >= 0 else 0.0)
            F = np.array(st.force(d[0], d[1], speed=omega))
            Jf = st.jacobian(d[0], d[1], speed=omega)[:, :2]
            for rows, sg in (((jx, jy), 1.0), ((sx, sy), -1.0)):
                if rows[0] < 0:
                    continue
                R[list(rows)] -= sg * F
                for cols, sc in (((jx, jy), 1.0), ((sx, sy), -1.0)):
                    if cols[0] >= 0:
                        J[np.ix_(rows, cols)] -= sg * sc * Jf
        dq = np.linalg.solve(J, -R)
        a = 1.0
        while any(np.hypot(*(q + a * dq)[list(sel[k][0])]) >= st.C
                  for k, st in enumerate(model.stations)) and a > 1e-6:  # fmt: skip
            a *= 0.5
        q = q + a * dq
        if np.max(np.abs(a * dq)) < 1e-13 * c_max:
            return q
    raise ParameterError("runup: no static equilibrium of the model at the start speed; "
                         "give RunupModel(q0=...)")  # fmt: skip


def _station_dofs(model: RunupModel) -> list:
    out = []
    for st in model.stations:
        j = model.node_dofs[st.node]
        s = model.node_dofs[st.link] if st.link is not None else (-1, -1)
        out.append((j, s))
    return out


@dataclass(frozen=True)
class _Setup:
    model: RunupModel
    prof: SpeedProfile
    opts: RunupOptions
    t_end: float
    atol: np.ndarray
    omega_max: float
    eps_stop: np.ndarray
    disks: tuple[str, ...]
    params: StructureRunupParams
    rings: tuple = ()
    snapshots: tuple = ()  # (speed in Hz, start time) of the orbit snapshots the run reaches
    skipped: tuple = ()  # the requested speeds it does not reach, Hz


def runup_structure(
    structure: Structure,
    t_end: float = 5.0,
    f0: float = 10.0,
    rate: float = 20.0,
    rtol: float | None = None,
    atol: float | Sequence[float] | None = None,
    *,
    profile: SpeedProfile | Callable[[float], float] | None = None,
    options: RunupOptions | None = None,
    progress: Callable[[float, float], None] | None = None,
    label: str | None = None,
    state0: Sequence[float] | None = None,
    imbalances: Sequence[Imbalance] = (),
    gravity: str | None = None,
    g: float = G_STANDARD,
    model: RunupModel | None = None,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    snapshot_speeds: Sequence[float] = (),
    **option_kw,
) -> xr.Dataset:
    """Simulate a run-up of a finite-element rotor with nonlinear film stations.

    Parameters
    ----------
    structure : Structure
        The rotor, with its :class:`~liquidrotor.structure.FilmBearingStation` s.
    t_end : float
        End time, s (> 0).
    f0, rate : float
        Start speed (Hz) and rate (Hz/s) of the ramp; ignored when ``profile`` is given.
    rtol, atol : float, optional
        Tolerances (default those of ``options``); ``atol`` in SI per state (default rtol
        times the smallest clearance for displacements, that over the shaft length for
        rotations, times the top speed for velocities).
    profile : SpeedProfile or callable, optional
        A speed profile; a callable f(t) in Hz is sampled on [0, t_end].
    options : RunupOptions, optional
        Numerical options (``snapshots`` are the paper rotor's omega_bar and are not used
        here: ``snapshot_speeds`` takes speeds in Hz).
    progress : callable, optional
        Called as progress(t, f_hz) after every chunk.
    label : str, optional
        Stored as ``attrs["variant"]``.
    state0 : sequence of float, optional
        The state [q, q'] at t = 0 in the model's coordinates (default: the static
        equilibrium at the start speed, at rest).
    imbalances : sequence of Imbalance, optional
        Imbalances at nodes (m e and phase, :class:`~liquidrotor.structure.Imbalance`).
    gravity, g : {"across", "along", "off"} and float, optional
        Gravity across the axis (+x), along it, or off; its value, m/s^2.
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    model : RunupModel, optional
        Other coordinates (e.g. a reduced model); default :meth:`RunupModel.from_structure`.
    reduction : ReducedModel or mapping, optional
        Run on a Craig-Bampton reduction (:meth:`RunupModel.from_reduced`): a
        :class:`~liquidrotor.structure.ReducedModel` of ``structure``, or the keywords of
        :func:`~liquidrotor.structure.reduce_structure` (``top_speed``, ``cutoff``, ``factor``,
        ``n_modes``, ``nodes``, ``boundary``; default ``top_speed`` the run's top speed, so the
        cut-off is 3 x it). The film stations, their supports, the disks and the imbalances'
        nodes are always boundary nodes, so their displacements stay physical.
    snapshot_speeds : sequence of float, optional
        Speeds (Hz, or quantities) at which orbits are recorded from the first time the
        profile reaches them: ``snapshot_revs`` revolutions of ``samples_per_rev`` points
        (:class:`~liquidrotor.analyses.runup.RunupOptions`); speeds the run does not reach
        are listed in ``attrs["snapshots_not_reached"]``.
    **option_kw
        Fields of :class:`~liquidrotor.analyses.runup.RunupOptions`.

    Returns
    -------
    xarray.Dataset
        Series per station, disk and ring, envelopes per revolution, contact channels and
        snapshots, indexed by ``station``, ``disk``, ``ring`` (the module docstring lists
        every variable); ``attrs["status"]`` and ``attrs["message"]`` say how it ended, and
        ``attrs["reduction"]`` what model ran.

    Raises
    ------
    ParameterError
        For a bad time, profile, speed, option, imbalance node, state0 or reduction, both
        ``model`` and ``reduction``, a rigid station whose journal the mass matrix couples
        to other coordinates or that sits on a support (use a stiff BearingElement), a
        snapshot speed that is not a finite number > 0, a linear bearing whose
        coefficients change with speed, or no film station.
    BearingContactError
        When the films cannot carry the load at the start speed.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> ds = runup_structure(s, t_end=0.02, f0=25.0, rate=0.0)
    >>> ds.attrs["status"], ds["eps"].sizes["station"]
    ('completed', 2)
    """
    if not isinstance(structure, Structure):
        raise ParameterError(f"runup_structure: structure must be a Structure, "
                             f"got {type(structure).__name__}")  # fmt: skip
    t_end = float(t_end)
    if not (math.isfinite(t_end) and t_end > 0.0):
        raise ParameterError(f"t_end must be a finite time > 0 s, got {t_end!r}")
    given = {k: v for k, v in (("rtol", rtol), ("atol", atol)) if v is not None}
    opts = replace_options(options or RunupOptions(), "runup", **given, **option_kw)
    prof, omega0, omega_max = _profile_speeds(profile, f0, rate, t_end)
    model, start = _model_and_start(structure, model, reduction, state0, omega0, omega_max,
                                    imbalances, gravity, g)  # fmt: skip
    setup = _setup(structure, model, prof, opts, t_end, omega_max, imbalances)
    setup = _with_snapshots(setup, snapshot_speeds)
    y0 = _initial_state(setup, model, start, state0, omega0)
    obs, run, status, wall, y = _run(setup, opts, y0, omega_max, progress)
    ds = _dataset(setup, obs, float(run.clock[0]), y, status, run.stats, wall)
    ds.attrs["start"] = "equilibrium" if state0 is None else "state0"
    ds.attrs["variant"] = label or "structure"
    ds.attrs.update({"reduction": "none", "states_full": 2 * structure.n_dof,
                     "states_reduced": 2 * model.n, **model.info})  # fmt: skip
    return ds


def _with_snapshots(setup: _Setup, speeds) -> _Setup:
    """The setup with the (speed, start time) of the orbit snapshots the profile reaches."""
    if isinstance(speeds, str | bytes) or not hasattr(speeds, "__iter__"):
        raise ParameterError(f"snapshot_speeds must be speeds in Hz, got {speeds!r}")
    snaps, skipped = [], []
    for f in speeds:
        f = check_scalar(speed_to_hz(f, "snapshot_speeds") if is_quantity(f) else f,
                         "snapshot_speeds", lo=0.0, lo_open=True, unit="Hz")  # fmt: skip
        tk = _first_time_at(setup.prof, 2 * math.pi * f, setup.t_end)
        (skipped if tk is None else snaps).append((f, tk))
    return dataclasses.replace(setup, snapshots=tuple(snaps),
                               skipped=tuple(f for f, _ in skipped))  # fmt: skip


def _profile_speeds(profile, f0, rate, t_end: float):
    """The speed profile, its start speed (> 0: a film carries no static load at rest) and its
    top speed over the run, rad/s."""
    prof = _speed_profile(profile, f0, rate, t_end)
    omega0 = float(prof.omega(0.0))
    if omega0 <= 0.0:
        raise ParameterError("the run-up must start at a speed > 0 (a film carries no static "
                             "load at rest)")  # fmt: skip
    return prof, omega0, float(np.max(prof.omega(np.linspace(0.0, t_end, 4001))))


def _model_and_start(structure, model, reduction, state0, omega0, omega_max, imbalances,
                     gravity, g):
    """The run-up model (given, of the structure, or of its reduction) and its start (the
    equilibrium at the start speed, or None to find it on the model)."""
    if model is not None and reduction is not None:
        raise ParameterError("runup: give a model or a reduction, not both")
    if model is None:  # the rings' Omega, Omega^2 terms are carried; bearings must be constant
        for i, b in enumerate(structure.bearings if structure.rings else ()):
            if b.is_table:
                raise ParameterError(f"runup: bearings[{i}] ({b.tag}): its coefficients "
                                     "change with speed (a table), which a run-up with liquid "
                                     "rings cannot take (their stiffness is carried as a "
                                     "polynomial in the speed; model the bearing as a "
                                     "FilmBearingStation)")  # fmt: skip
        m0, m1 = structure.matrices(omega0), structure.matrices(omega_max)
        R1, R2 = _ring_terms(structure)
        K0 = m0.K - omega0 * R1 - omega0**2 * R2
        K1 = m1.K - omega_max * R1 - omega_max**2 * R2
        tol = 1e-12 * max(float(np.abs(K0).max()), float(np.abs(m0.K).max()))
        if not (np.allclose(K1, K0, rtol=1e-12, atol=tol)
                and np.allclose(m1.C, m0.C, rtol=1e-12, atol=0.0)):  # fmt: skip
            raise ParameterError("runup: a linear bearing's coefficients change with speed; "
                                 "run-ups take constant BearingElement coefficients (model the "
                                 "bearing as a FilmBearingStation)")  # fmt: skip
    if model is None and reduction is not None:
        red = _reduction(structure, reduction, omega_max, imbalances)
        model = RunupModel.from_reduced(red, structure, omega0, gravity, g)
        start = None
    elif model is None:
        model = RunupModel.from_structure(structure, omega0, gravity, g)
        start = None if state0 is not None else equilibrium(structure, omega0, gravity, g).q
    elif not isinstance(model, RunupModel):
        raise ParameterError(f"model must be a RunupModel, got {type(model).__name__}")
    else:
        start = model.q0
    return model, start


def _initial_state(setup, model, start, state0, omega0) -> np.ndarray:
    """The first state: ``state0`` checked, or the static equilibrium at rest velocities."""
    n = model.n
    if state0 is None:
        q = start if start is not None else _model_equilibrium(model, omega0)
        return np.concatenate([q, np.zeros(n)])
    return _given_state(setup, state0)


def _run(setup, opts, y0, omega_max, progress):
    """Integrate on the compiled engine: (observers, run, status, wall time, final state);
    a collapse with a film under the validity limit is the film limit."""
    obs = _observers(setup)
    tab = ig.method_named(opts.method).tableau()
    method = ig.Method(tab, ig.controller(opts.controller, tab.expo, h_max=np.inf),
                       ig.Tolerances(opts.rtol, setup.atol))  # fmt: skip
    run = ig.new_run(y0, min(1e-6, 0.01 / max(omega_max, 1.0)), setup.model.n, method)
    status, wall = _integrate(setup, method, run, obs, progress)
    y = np.array(run.y)
    film = _films(setup, y)[2]
    plain = [k for k, st in enumerate(setup.model.stations)  # a wall goes on through contact
             if st.model.has_film and st.model.eps_limit <= 1.0]  # fmt: skip
    if status == "step_size_collapse" and any(film[k] < FILM_VALIDITY_FRACTION for k in plain):
        status = "film_limit"
    return obs, run, status, wall, y


def _reduction(structure: Structure, reduction, omega_max: float, imbalances) -> ReducedModel:
    """The ReducedModel a run-up's ``reduction`` asks for, stations and disks in its boundary."""
    if isinstance(reduction, ReducedModel):
        if reduction.structure is not structure:
            raise ParameterError("runup: reduction is a ReducedModel of another structure")
        return reduction
    if not isinstance(reduction, Mapping):
        raise ParameterError(f"runup: reduction must be a ReducedModel or a mapping of "
                             f"reduce_structure's keywords, got {type(reduction).__name__}")
    kw = dict(reduction)
    allowed = ("nodes", "top_speed", "cutoff", "factor", "n_modes", "boundary", "method")
    for k in kw:
        if k not in allowed:
            raise ParameterError(f"runup: reduction: unknown keyword {k!r} (one of {allowed})")
    given = kw.pop("nodes", ())
    given = (given,) if isinstance(given, str) else tuple(given)
    want = [*given]
    for st in structure.films:
        want += [st.node] + ([st.link] if st.link is not None else [])
    want += [d.node for d in structure.disks]
    want += [im.node for im in imbalances if isinstance(im, Imbalance)]
    if not any(kw.get(k) is not None for k in ("top_speed", "cutoff", "n_modes")):
        kw["top_speed"] = omega_max
    return reduce_structure(structure, tuple(dict.fromkeys(want)), **kw)


def _setup(structure, model, prof, opts, t_end, omega_max, imbalances) -> _Setup:
    stations = model.stations
    if not stations:
        raise ParameterError("runup: the structure has no FilmBearingStation (a linear rotor's "
                             "response is unbalance_response)")  # fmt: skip
    params, eps_stop, disks = structure_params(structure, model, prof.breaks, prof.coefs,
                                               opts.eps_contact, imbalances)  # fmt: skip
    n = model.n
    if opts.atol is None:
        c_min = min(st.C for st in stations)
        z = structure.positions.values()
        length = max(z) - min(z)
        scale = np.array([c_min / length if d.split(".")[-1].startswith("theta") else c_min
                          for d in model.dofs])  # fmt: skip
        if model.T is not None:  # a modal coordinate: per the largest translation it moves
            tr = [i for i, d in enumerate(structure.dofs) if d.split(".")[-1] in ("x", "y")]
            big = np.abs(model.T[tr]).max(axis=0)
            modal = np.array([d.startswith("mode") for d in model.dofs]) & (big > 0.0)
            scale[modal] = c_min / big[modal]
        spin = [1.0, max(omega_max, 1.0)] * params.spin.size  # ring angle (rad) and spin
        atol = opts.rtol * np.concatenate([scale, scale * max(omega_max, 1.0), spin])
    else:
        m = 2 * n + 2 * params.spin.size
        atol = np.broadcast_to(np.asarray(opts.atol, dtype=float), (m,)).copy()
    return _Setup(model, prof, opts, t_end, atol, omega_max, np.array(eps_stop), disks, params,
                  _ring_dofs(structure, model))  # fmt: skip


def check_pins(model: RunupModel, pinned, pins) -> None:
    """A rigid bearing pins its journal only where the mass matrix couples it to nothing (the
    paper's point mass on a rigid bearing); a link to a support is refused."""
    for st in pinned:
        if st.link is not None:
            raise ParameterError(f"station {st.tag!r}: a {st.model.model} bearing on a support "
                                 "pins nothing: use a stiff BearingElement")  # fmt: skip
    M = model.M
    owner = {i: st for st in pinned for i in model.node_dofs[st.node]}
    for i in pins:
        row = np.delete(M[i], i)
        if np.any(row != 0.0):
            st = owner[int(i)]
            raise ParameterError(f"station {st.tag!r}: the {st.model.model} bearing's journal "
                                 f"({model.dofs[i]}) is coupled by the mass matrix: pin it with "
                                 "a stiff BearingElement")  # fmt: skip


def pinned_coordinates(model: RunupModel) -> tuple[list, np.ndarray]:
    """The stations whose rigid bearing pins their journal, and those journals' coordinates."""
    pinned = [st for st in model.stations if st.pinned]
    pins = np.array([i for st in pinned for i in model.node_dofs[st.node]], dtype=np.int64)
    return pinned, pins


def ring_spin_rates(structure: Structure) -> np.ndarray:
    """The spin relaxation rate xi L R^2 / J (L = 2 pi R, 1/s) of every ring of a structure,
    eq. (11b): the ring's spin phi_R'' = rate (Omega - phi_R'), in the order of its rings."""
    return np.array([r.xi * (2.0 * math.pi * r.R) * r.R**2 / r.J for r in structure.rings],
                    dtype=float)  # fmt: skip


def structure_params(structure: Structure, model: RunupModel, breaks, coefs, eps_contact,
                     imbalances, spin=()) -> tuple[StructureRunupParams, list, tuple]:  # fmt: skip
    """The compiled record of a model's equations (stations, imbalances, observed disks) at
    the speed profile (breaks, coefs); (record, eps_stop per station, observed disk nodes).
    Stations with a rigid bearing pin their journals (refused where the mass matrix couples
    them, :func:`check_pins`); ``spin`` the rates of the ring spin states (none by default).
    Shared by the run-up and the forced periodic problem (:mod:`.structure_periodic`)."""
    stations = model.stations
    pinned, pins = pinned_coordinates(model)
    if pinned:
        check_pins(model, pinned, pins)
    codes, datas, eps_stop = [], [], []
    for st in stations:
        code, data = kernel_data(st.model, force_scale=st.scale, lscale=st.C, velocity_scale=1.0)
        codes.append(code.code)
        datas.append(data)
        lim = st.model.eps_limit
        if eps_contact is not None:
            if eps_contact > lim:
                raise ParameterError(f"eps_contact = {eps_contact:g} lies beyond the "
                                     f"domain of station {st.tag!r} ({st.model.model}, eps up "
                                     f"to {lim:g})")  # fmt: skip
            lim = eps_contact
        eps_stop.append(lim)
    family = ClosedFormCode(0) if all(c in CLOSED_FORM for c in codes) else KernelCode(0)
    width = max((d.size for d in datas), default=1)
    bdata = np.zeros((len(datas), width))
    for k, d in enumerate(datas):
        bdata[k, : d.size] = d
    bdata.setflags(write=False)
    sel = _station_dofs(model)
    jdof = np.array([j for j, _ in sel], dtype=np.int64).reshape(-1, 2)
    sdof = np.array([s for _, s in sel], dtype=np.int64).reshape(-1, 2)
    imbs = tuple(imbalances)
    for i, im in enumerate(imbs):
        if not isinstance(im, Imbalance):
            raise ParameterError(f"imbalances[{i}] must be an Imbalance, got {type(im).__name__}")
        if im.node not in model.node_dofs:
            raise ParameterError(f"imbalances[{i}]: node {im.node!r} is not a node of the model")
    idof = np.array([model.node_dofs[im.node] for im in imbs], dtype=np.int64).reshape(-1, 2)
    disks = tuple(d.node for d in structure.disks if d.node in model.node_dofs)
    ddof = np.array([model.node_dofs[d] for d in disks], dtype=np.int64).reshape(-1, 2)
    try:
        L = np.linalg.cholesky(model.M)
    except np.linalg.LinAlgError:
        raise ParameterError("runup: the mass matrix is not positive definite") from None
    Li = np.linalg.inv(L)
    minv = Li.T @ Li  # M^-1 from the Cholesky factor, once
    # the rings' speed-dependent stiffness: only the columns it acts on (empty without rings)
    kcol = np.flatnonzero(np.any(model.K1 != 0.0, axis=0) | np.any(model.K2 != 0.0, axis=0))
    params = StructureRunupParams(
        breaks=breaks, coefs=coefs,
        mats=np.stack([minv, -minv @ model.K, -minv @ model.C, -minv @ model.G]),
        ag=minv @ model.f_gravity, kcol=kcol.astype(np.int64),
        aK1=np.ascontiguousarray(-minv @ model.K1[:, kcol]),
        aK2=np.ascontiguousarray(-minv @ model.K2[:, kcol]), jdof=jdof, sdof=sdof,
        codes=np.array(codes, dtype=np.int64), bdata=bdata,
        scales=np.array([[st.scale, st.C, e] for st, e in zip(stations, eps_stop, strict=True)],
                        dtype=float).reshape(-1, 3),
        family=family, idof=idof,
        ime=np.array([im.me for im in imbs], dtype=float),
        iphase=np.array([im.phase for im in imbs], dtype=float), ddof=ddof,
        spin=np.array(spin, dtype=float).reshape(-1), nojac=np.empty((0, 0)),
    )  # fmt: skip
    return params, eps_stop, disks


def _ring_dofs(structure: Structure, model: RunupModel) -> tuple:
    """(name, node, (ring x, y), (node x, y)) of every liquid ring the model keeps."""
    nd = model.node_dofs
    return tuple((r.name, r.node, nd[r.name], nd[r.node]) for r in structure.rings
                 if r.name in nd and r.node in nd)  # fmt: skip


def _ring_variables(ds: xr.Dataset, rings: tuple, Y: np.ndarray) -> None:
    """The liquid rings' displacements on ``t`` x ``ring`` (named by the rings' names)."""
    names = [r[0] for r in rings]
    ds.coords["ring"] = ("ring", names, {"long_name": "liquid ring"})
    ds.coords["ring_node"] = ("ring", [r[1] for r in rings],
                              {"long_name": "the node the ring sits on"})  # fmt: skip
    rx = np.array([r[2][0] for r in rings], dtype=int)
    ry = np.array([r[2][1] for r in rings], dtype=int)
    hx = np.array([r[3][0] for r in rings], dtype=int)
    hy = np.array([r[3][1] for r in rings], dtype=int)
    tr = ("t", "ring")
    ds["ring_x"] = (tr, Y[:, rx], {"units": "m", "long_name": "ring displacement x (down)"})
    ds["ring_y"] = (tr, Y[:, ry], {"units": "m", "long_name": "ring displacement y"})
    ds["ring_offset"] = (tr, np.hypot(Y[:, rx] - Y[:, hx], Y[:, ry] - Y[:, hy]),
                         {"units": "m", "long_name": "ring centre's distance from its node"})


def _given_state(setup: _Setup, state0) -> np.ndarray:
    n = setup.model.n
    try:
        y = np.array(state0, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ParameterError(f"state0 must be {2 * n} numbers, got {state0!r}") from None
    if y.size != 2 * n or not np.all(np.isfinite(y)):
        raise ParameterError(f"state0 must be {2 * n} finite numbers ([q, q'] of the model), "
                             f"got {y.size}")  # fmt: skip
    eps = _films(setup, y)[1]
    for k, st in enumerate(setup.model.stations):
        if st.model.outside_domain(eps[k]):
            raise ParameterError(f"state0 puts the journal of station {st.tag!r} at eps "
                                 f"{eps[k]:.4g}, outside its {st.model.model} bearing's domain")
    return y


def _films(setup: _Setup, Y: np.ndarray):
    """Journal x, y (..., ns), eps and h_min / C of states Y (..., 2n)."""
    p = setup.params
    Y = np.asarray(Y)
    x = Y[..., p.jdof[:, 0]] - np.where(p.sdof[:, 0] >= 0, Y[..., p.sdof[:, 0]], 0.0)
    y = Y[..., p.jdof[:, 1]] - np.where(p.sdof[:, 1] >= 0, Y[..., p.sdof[:, 1]], 0.0)
    eps = np.hypot(x, y) / p.scales[:, 1]
    return (x, y), eps, 1.0 - eps


def _observers(setup: _Setup) -> ig.Observers:
    opts = setup.opts
    n = math.floor(setup.t_end * opts.fs_out + 1e-9) + 1
    m = 2 * setup.model.n + 2 * setup.params.spin.size  # the states
    size = n * m * 8
    if size > 2e9:
        raise ParameterError(f"the run-up's series would take {size / 1e9:.3g} GB: lower fs_out "
                             "or t_end")  # fmt: skip
    n_rev = int(float(setup.prof.phi(setup.t_end)) / (2 * math.pi)) + 4
    ns, nk = len(setup.model.stations), len(setup.disks)
    t0, dt, counts = [0.0], [1.0 / opts.fs_out], [n]
    for f, tk in setup.snapshots:  # streams 1..: the orbit snapshots
        t0.append(tk)
        dt.append(1.0 / (opts.samples_per_rev * f))
        counts.append(opts.snapshot_revs * opts.samples_per_rev)
    return ig.Observers(ig.Sampling(16.0, 8), ig.ThresholdEvent(1.0, 60),
                        ig.envelope(n_rev, 2 * ns + nk),
                        ig.streams(t0, dt, counts, m))  # fmt: skip


def _integrate(setup: _Setup, method, run, obs, progress) -> tuple[str, float]:
    """Chunks of simulated time through the compiled engine; Ctrl-C keeps what was computed."""
    status = ig.RUNNING
    wall0 = time.perf_counter()
    try:
        while status == ig.RUNNING:
            t_stop = min(run.clock[0] + setup.opts.chunk, setup.t_end)
            status = ig.integrate(setup.params, method, run, obs, t_stop, setup.t_end)
            if progress is not None:
                progress(float(run.clock[0]), float(setup.prof.f_hz(run.clock[0])))
    except KeyboardInterrupt:
        status = None
        log.warning("run-up interrupted at t = %.4g s; keeping what was computed", run.clock[0])
    name = "interrupted" if status is None else STATUS_NAMES.get(status, "unknown")
    return name, time.perf_counter() - wall0


def _station_walls(setup: _Setup, ds: xr.Dataset, Y: np.ndarray, tt: np.ndarray) -> None:
    """Per station with a wall (:class:`~liquidrotor.bearings.ContactBearing`): contact force,
    friction force and torque, contact flag on ``t`` x ``station`` (0 at stations without a
    wall) and the contact state per revolution (``rev_contact``); nothing without walls."""
    p, n = setup.params, setup.model.n
    (x, y), _, _ = _films(setup, Y)
    (u, v), _, _ = _films(setup, np.roll(Y[:, : 2 * n], -n, axis=1))  # velocities
    om = setup.prof.omega(tt)
    shape = (tt.size, len(setup.model.stations))
    out = {k: np.zeros(shape) for k in ("normal", "friction", "torque", "in_contact")}
    walls = []
    for k, st in enumerate(setup.model.stations):
        w = st.model.wall_forces(x[:, k], y[:, k], u[:, k], v[:, k], om, p.scales[k, 1])
        if w is not None:
            walls.append(k)
            for key in out:
                out[key][:, k] = w[key]
    if not walls:
        return
    wall_variables(ds, ("t", "station"), out)
    state = contact_states(ds["eps_max"].values, ds["eps_min"].values,
                           ds["swirl_max"].values, ds["swirl_min"].values)  # fmt: skip
    nowall = [k for k in range(shape[1]) if k not in walls]
    state[:, nowall] = 0
    ds["rev_contact"] = (("revolution", "station"), state, {
        "long_name": "contact with the bearing wall in the revolution",
        "flag_values": np.arange(len(CONTACT_STATES), dtype=np.int8),
        "flag_meanings": " ".join(CONTACT_STATES)})  # fmt: skip


def _structure_snapshots(setup: _Setup, obs, ds: xr.Dataset) -> xr.Dataset:
    """Orbit snapshots (streams 1..), complete ones only: journals per station, disks."""
    p = setup.params
    rows, tk, fs = complete_snapshots(obs, setup.snapshots)
    if setup.skipped:
        ds.attrs["snapshots_not_reached"] = np.array(setup.skipped)
    if not rows:
        return ds
    R = np.stack(rows)
    (x, y), _, _ = _films(setup, R)
    ds = ds.assign_coords(snapshot=("snapshot", np.array(fs), {
        "units": "Hz", "long_name": "requested rotor speed of the orbit"}))  # fmt: skip
    ss, sk = ("snapshot", "sample", "station"), ("snapshot", "sample", "disk")
    ds["snap_t"] = (("snapshot", "sample"), np.stack(tk), {"units": "s", "long_name": "time"})
    ds["snap_x"] = (ss, x, {"units": "m", "long_name": "journal displacement x on the orbit"})
    ds["snap_y"] = (ss, y, {"units": "m", "long_name": "journal displacement y on the orbit"})
    ds["snap_disk_x"] = (sk, R[:, :, p.ddof[:, 0]], {"units": "m",
                                                      "long_name": "disk displacement x on "
                                                      "the orbit"})  # fmt: skip
    ds["snap_disk_y"] = (sk, R[:, :, p.ddof[:, 1]], {"units": "m",
                                                      "long_name": "disk displacement y on "
                                                      "the orbit"})  # fmt: skip
    return ds


def _dataset(setup: _Setup, obs, t_final, y, status, stats, wall) -> xr.Dataset:
    model, prof, p = setup.model, setup.prof, setup.params
    tags = [st.tag for st in model.stations]
    st = obs.streams
    m0 = int(min(st.next[0], st.n[0]))
    tt = st.tbuf[:m0]
    Y = st.buf[:m0]
    (x, yy), eps, film = _films(setup, Y)
    ts, tk = ("t", "station"), ("t", "disk")
    ds = xr.Dataset(coords={"t": ("t", tt, {"units": "s", "long_name": "time"}),
                            "station": ("station", tags, {"long_name": "film station"}),
                            "disk": ("disk", list(setup.disks), {"long_name": "disk node"})})
    ds["f"] = ("t", prof.f_hz(tt), {"units": "Hz", "long_name": "rotor speed"})
    ds["phi"] = ("t", prof.phi(tt), {"units": "rad", "long_name": "rotor angle"})
    ds["x"] = (ts, x, {"units": "m", "long_name": "journal displacement x (down)"})
    ds["y"] = (ts, yy, {"units": "m", "long_name": "journal displacement y (horizontal)"})
    ds["eps"] = (ts, eps, {"units": "1", "long_name": "journal eccentricity ratio"})
    ds["h_min"] = (ts, film * p.scales[:, 1], {"units": "m", "long_name": "minimum film thickness"})
    ds["disk_x"] = (tk, Y[:, p.ddof[:, 0]], {"units": "m", "long_name": "disk displacement x"})
    ds["disk_y"] = (tk, Y[:, p.ddof[:, 1]], {"units": "m", "long_name": "disk displacement y"})
    _ring_variables(ds, setup.rings, Y)
    env = obs.envelope
    e = slice(0, ig.close_envelope(env))
    ns = len(tags)
    ds = ds.assign_coords(revolution=("revolution", env.period[e],
                                      {"long_name": "rotor revolution"}))  # fmt: skip
    ds["rev_t"] = ("revolution", env.t[e], {"units": "s", "long_name": "end of the revolution"})
    ds["rev_f"] = ("revolution", env.rate[e] / (2 * math.pi),
                   {"units": "Hz", "long_name": "rotor speed at the revolution's end"})
    vals = env.vals[e]
    rs, rk = ("revolution", "station"), ("revolution", "disk")
    ds["eps_max"] = (rs, vals[:, 0 : 2 * ns : 2], {"units": "1", "long_name": "max eps"})
    ds["eps_min"] = (rs, vals[:, 1 : 2 * ns : 2], {"units": "1", "long_name": "min eps"})
    nk = len(setup.disks)
    dk = slice(2 * ns, 2 * (ns + nk), 2)
    ds["disk_max"] = (rk, vals[:, dk], {"units": "m", "long_name": "max disk radius"})
    ds["disk_min"] = (rk, vals[:, 2 * ns + 1 : 2 * (ns + nk) : 2],
                      {"units": "m", "long_name": "min disk radius"})  # fmt: skip
    for j, name in enumerate(("swirl_max", "swirl_min")):
        ds[name] = (rs, vals[:, 2 * (ns + nk) + j :: 2], {
            "units": "1/s", "long_name": f"journal swirl (x y' - y x') / C^2, {name[-3:]} over "
            "the revolution: > 0 forward, < 0 backward whirl"})  # fmt: skip
    _station_walls(setup, ds, Y, tt)
    ds = _structure_snapshots(setup, obs, ds)
    _, eps_f, film_f = _films(setup, y)
    f_end = float(prof.f_hz(t_final))
    where = f"t = {t_final:.6g} s, {f_end:.6g} Hz"
    k = int(np.argmax(eps_f / setup.eps_stop))
    msg = {
        "completed": f"reached t_end = {t_final:.6g} s at {f_end:.6g} Hz",
        "contact": f"station {tags[k]!r} reached eps = {setup.eps_stop[k]:g} (its model's limit "
        f"or eps_contact) at {where}: stopped",
        "film_limit": f"film at station {tags[k]!r} {film_f[k] * p.scales[k, 1] * 1e6:.3g} µm thin "
        f"at {where} (eps = {eps_f[k]:.5g}): the film model does not hold there; stopped",
        "interrupted": f"interrupted at {where}; results up to there kept",
    }.get(status, f"step size collapsed at {where}, largest eps {eps_f.max():.6g}: the "
                  "integrator cannot proceed (try a smaller rtol or another method)")
    ds.attrs.update({
        "title": "liquidrotor run-up of a structure", "status": status, "message": msg,
        "t_final": t_final, "f_final": f_end, "state_final": y,
        "min_film_final": float(np.min(film_f * p.scales[:, 1])),
        "revolutions": float(prof.phi(t_final)) / (2 * math.pi), "profile": prof.description,
        "integrator": f"{setup.opts.method.upper()} (compiled, analytic Jacobian)",
        "rtol": setup.opts.rtol, "atol": setup.atol, "fs_out": setup.opts.fs_out,
        "eps_contact": setup.eps_stop, "steps": int(stats[0]), "rejected_steps": int(stats[1]),
        "rhs_evaluations": int(stats[2]), "wall_time_s": wall, "n_coordinates": model.n,
        "Conventions": "x down (gravity), y horizontal; lengths in m",
    })  # fmt: skip
    return ds
