r"""Forced periodic orbits of a finite-element rotor and their branches in speed.

At a constant speed Omega the run-up equations of :mod:`.structure_integrator`

.. math::

    M q'' + (C + \Omega G) q' + K q = f_g + \sum_k B_k F_k(B_k^T q, B_k^T q';\ \Omega)
        + \sum_d m_d e_d \Omega^2 (\cos(\Omega t + \beta_d), \sin(\Omega t + \beta_d))

are 2 pi-periodic in tau = Omega t, so the imbalance response is a fixed point of the period
map, which the generic shooting and continuation engines of :mod:`liquidrotor.continuation`
compute and continue with their LP, PD and NS points and normal forms. The state the engines
see is scaled,

.. math::

    z = (q / L,\ q' / (\Omega L)),\qquad \frac{dz}{d\tau} = \Big(z_2,\ \frac{q''}{\Omega^2 L}\Big),

with L the smallest clearance of the film stations (1e-4 m without films): dq/dtau is the
second half of z (a second-order system, so the variational product skips the kinematic
rows), the orbit's size is of order one, and the Jacobian is the run-up's analytic one with
its blocks scaled, d(z_2')/dz_1 = J_qq / Omega^2 and d(z_2')/dz_2 = J_qv / Omega. The right-hand
side *is* the run-up's (:func:`~.structure_integrator.structure_eom`, its station loop and
film Jacobians) at the constant-speed profile phi = Omega t, evaluated at t = tau / Omega.

The continuation parameter is the speed f in Hz (the kernel gets Omega = 2 pi f in rad/s);
every point records ``f_hz``, the largest eccentricity over the orbit of every station
(``eps_<tag>``) and the largest radius of every disk (``disk_<node>``, m), from the flow's
peaks over index pairs (journal minus support for a station on a pedestal).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields

import numba as nb
import numpy as np

from ..continuation.arclength import Branch, BranchPoint, ContinuationOptions, continue_problem
from ..continuation.flow import flow
from ..continuation.shooting import ForcedProblem, PeriodicOrbit, solve_periodic
from ..errors import ParameterError
from ..integrate.borrow import borrowed
from ..structure import Imbalance, ReducedModel, Structure
from ..structure.statics import G_STANDARD
from ..units import check_scalar, is_quantity, speed_to_hz
from .structure_integrator import structure_eom
from .structure_runup import (
    RunupModel,
    _model_and_start,
    _model_equilibrium,
    _reduction,
    check_pins,
    pinned_coordinates,
    structure_params,
)

__all__ = [
    "StructureBranch",
    "continue_periodic_structure",
    "find_periodic_orbit_structure",
    "structure_forced_rhs",
    "structure_problem",
]

#: What the structure's status 1 means in the engines' messages.
OUTSIDE = "a journal reached its bearing's wall (left the film model's domain)"


@nb.njit(cache=True)
def structure_forced_rhs(tau, z, args, dz, jac, want_jac):
    """The scaled constant-speed equations in tau (the generic signature of the flows).

    ``args`` = (record, L, Omega, scratch of 2 n, pinned coordinates): the run-up's record at
    the constant profile phi = Omega t, the length scale, the speed (rad/s), a work vector and
    the coordinates of the journals a rigid bearing pins (their rows read
    x'' = -(x + 2 x') in tau, as the paper's rigid bearing: x = 0 from rest).
    """
    p, lscale, om, y, pins = args
    n = z.size // 2
    for i in range(n):
        y[i] = lscale * z[i]
        y[n + i] = om * lscale * z[n + i]
    st = structure_eom(p, tau / om, y, dz, jac, dz, want_jac, z.size < 0)
    if st != 0:
        return st
    a = 1.0 / (om * om * lscale)
    for i in range(n):
        dz[i] = z[n + i]
        dz[n + i] *= a
    if want_jac:
        b1 = 1.0 / (om * om)
        b2 = 1.0 / om
        for i in range(n):
            for j in range(n):
                jac[n + i, j] *= b1
                jac[n + i, n + j] *= b2
    for k in range(pins.size):
        i = pins[k]
        dz[n + i] = -(z[i] + 2.0 * z[n + i])
        if want_jac:
            for j in range(2 * n):
                jac[n + i, j] = 0.0
            jac[n + i, i] = -1.0
            jac[n + i, n + i] = -2.0
    return 0


@nb.njit(cache=True)
def structure_flow(z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx, half):
    """The generic RK4 flow specialised for :func:`structure_forced_rhs` (cached; after
    editing ``continuation/flow.py`` or the run-up kernels clear this module's numba cache).

    The record's arrays are borrowed for the call (:mod:`liquidrotor.integrate.borrow`):
    reference counting its twenty arrays at every access in the stage loops cost 20x the
    arithmetic (measured)."""
    return flow(structure_forced_rhs, z0, tau0, tau1, nsteps, borrowed(args), want_M, z_out,
                M_out, measures, midx, half)  # fmt: skip


@dataclass(frozen=True, eq=False)
class _Setup:
    """What the problem's hooks share: the model, its record, scales and measured names;
    what gives the matrices at every speed (``structure``: for a rotor with liquid rings,
    whose stiffness and damping change with the speed, the structure or its reduced model,
    each with ``matrices(speed)`` on the model's coordinates) and the coordinates pinned by
    rigid bearings."""

    model: RunupModel
    params: object
    lscale: float
    tags: tuple
    clear: np.ndarray
    disks: tuple
    structure: Structure | ReducedModel | None = None
    minv: np.ndarray | None = None
    pins: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))


def _as_structure(rotor, reduction):
    """(structure, reduction) of a Structure or a ReducedModel."""
    if isinstance(rotor, ReducedModel):
        if reduction is not None:
            raise ParameterError("reduction: the rotor is already a ReducedModel; give one "
                                 "or the other")  # fmt: skip
        return rotor.structure, rotor
    if not isinstance(rotor, Structure):
        raise ParameterError(f"expected a Structure or a ReducedModel, got {type(rotor).__name__}")
    return rotor, reduction


def _forced_model(structure, reduction, imbs, gravity, g, w0, w1) -> RunupModel:
    """The model of a forced problem: the reduction's (by :func:`_model_and_start`) or the
    structure's own matrices. With liquid rings the whole stiffness and damping are taken
    again at every speed from the structure or the reduction (:func:`_args_at`; the rings sit
    on the reduction's boundary, so its matrices at a speed are T^T K(Omega) T exactly), and
    the record carries no K1, K2 (the run-up's split): K at w0, as the guess has always used."""
    if reduction is not None or not structure.rings:  # state0 (): no equilibrium solved
        model = _model_and_start(structure, None, reduction, (), w0, w1, imbs, gravity, g)[0]
    else:
        model = RunupModel.from_structure(structure, w0, gravity, g)
    if not structure.rings:
        return model
    source = structure if reduction is None else reduction
    return dataclasses.replace(model, K=source.matrices(w0).K, K1=None, K2=None)


def _setup(rotor, imbalances, gravity, g, reduction, f_lo, f_hi, *, lscale=None,
           units=2 * math.pi) -> _Setup:  # fmt: skip
    """The shared setup of a forced or autonomous problem of ``rotor`` over speeds f_lo..f_hi
    (times ``units``: rad/s of Hz by default, 1 for speeds already angular); ``lscale``
    fixes the length scale (default the smallest clearance)."""
    structure, reduction = _as_structure(rotor, reduction)
    imbs = tuple(imbalances)
    for i, im in enumerate(imbs):
        if not isinstance(im, Imbalance):
            raise ParameterError(f"imbalances[{i}] must be an Imbalance, got {type(im).__name__}")
    w0, w1 = units * f_lo, units * f_hi
    if isinstance(reduction, Mapping):
        reduction = _reduction(structure, reduction, w1, imbs)
    model = _forced_model(structure, reduction, imbs, gravity, g, w0, w1)
    pinned, pins = pinned_coordinates(model)
    if pinned:
        check_pins(model, pinned, pins)
        model = dataclasses.replace(model, stations=tuple(st for st in model.stations
                                                          if not st.pinned))  # fmt: skip
    breaks, coefs = np.zeros(1), np.zeros((5, 1))
    params, _, disks = structure_params(structure, model, breaks, coefs, None, imbs)
    L = min((st.C for st in model.stations), default=1e-4) if lscale is None else lscale
    ring = (structure if reduction is None else reduction) if structure.rings else None
    minv = params.mats[0] if ring is not None else None
    return _Setup(model, params, float(L), tuple(st.tag for st in model.stations),
                  np.array([st.C for st in model.stations]), disks, ring, minv,
                  pins)  # fmt: skip


def _pairs(setup: _Setup) -> np.ndarray:
    """The flow's measures: per station journal minus support, per disk its x, y."""
    p = setup.params
    rows = [(p.jdof[k, 0], p.jdof[k, 1], p.sdof[k, 0], p.sdof[k, 1])
            for k in range(p.jdof.shape[0])]  # fmt: skip
    rows += [(p.ddof[d, 0], p.ddof[d, 1], -1, -1) for d in range(p.ddof.shape[0])]
    if not rows:
        rows = [(0, 1, -1, -1)]
    return np.array(rows, dtype=np.int64)


def _model_at(setup: _Setup, om: float) -> RunupModel:
    """The setup's model with its stiffness at the speed om: a ring rotor's K is taken again
    (its record carries no K1, K2: :func:`_forced_model`)."""
    if setup.structure is None:
        return setup.model
    return dataclasses.replace(setup.model, K=setup.structure.matrices(om).K)


def _equilibrium(setup: _Setup, om: float) -> np.ndarray:
    model = _model_at(setup, om)
    if not model.stations:
        return np.linalg.solve(model.stiffness(om), model.f_gravity)
    return _model_equilibrium(model, om)


def _linear_guess(setup: _Setup, om: float) -> np.ndarray:
    """The linearised imbalance response about the static equilibrium, scaled (tau = 0)."""
    model, p = _model_at(setup, om), setup.params
    q0 = _equilibrium(setup, om)
    K = model.stiffness(om).astype(complex)
    C = model.C + om * model.G
    for k, st in enumerate(model.stations):
        (jx, jy), (sx, sy) = p.jdof[k], p.sdof[k]
        d = q0[[jx, jy]] - (q0[[sx, sy]] if sx >= 0 else 0.0)
        Jf = st.jacobian(d[0], d[1], speed=om)
        for rows, sr in (((jx, jy), 1.0), ((sx, sy), -1.0)):
            for cols, sc in (((jx, jy), 1.0), ((sx, sy), -1.0)):
                if rows[0] >= 0 and cols[0] >= 0:
                    K[np.ix_(rows, cols)] -= sr * sc * Jf[:, :2]
                    C[np.ix_(rows, cols)] -= sr * sc * Jf[:, 2:]
    f = np.zeros(model.n, dtype=complex)
    for d in range(p.ime.size):
        a = p.ime[d] * om * om * np.exp(1j * p.iphase[d])
        f[p.idof[d, 0]] += a
        f[p.idof[d, 1]] += -1j * a
    u = np.linalg.solve(K - om * om * model.M + 1j * om * C, f)
    L = setup.lscale
    return np.concatenate([(q0 + u.real) / L, (-om * u.imag) / (om * L)])


def _args(setup: _Setup, f_hz: float) -> tuple:
    """The right-hand side's arguments at the speed f (Hz): :func:`_args_at` 2 pi f."""
    return _args_at(setup, 2 * math.pi * float(f_hz))


def _args_at(setup: _Setup, om: float) -> tuple:
    """The right-hand side's arguments at the angular speed Omega (the structure's units): the
    record at the constant profile (its stiffness and damping at Omega where a ring makes them
    depend on the speed), the length scale, Omega, a work vector and the pinned coordinates."""
    om = float(om)
    coefs = np.zeros((5, 1))
    coefs[3, 0] = om
    p = setup.params._replace(coefs=coefs)
    if setup.structure is not None:
        m = setup.structure.matrices(om)
        mats = p.mats.copy()
        mats[1], mats[2] = -setup.minv @ m.K, -setup.minv @ m.C
        p = p._replace(mats=mats)
    return (p, setup.lscale, om, np.empty(2 * setup.model.n), setup.pins)


def structure_problem(
    rotor: Structure | ReducedModel,
    imbalances: Sequence[Imbalance] = (),
    *,
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    speeds: tuple[float, float] = (1.0, 1.0),
) -> ForcedProblem:
    """A structure's constant-speed imbalance response as a :class:`ForcedProblem` in f (Hz).

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor with its film (and linear) stations, or a Craig-Bampton reduction of it.
    imbalances : sequence of Imbalance, optional
        The forcing (none: the orbit is the static equilibrium).
    gravity, g : {"across", "along", "off"} and float, optional
        Gravity (as for the run-up).
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    reduction : ReducedModel or mapping, optional
        A reduction of ``rotor`` or the keywords of
        :func:`~liquidrotor.structure.reduce_structure` (as for the run-up).
    speeds : (float, float), optional
        The speed range of interest, Hz (the default cut-off of a reduction by keywords, the
        check that linear bearings do not change with speed).

    Returns
    -------
    ForcedProblem
        Parameter ``"f"`` (Hz), second-order in the scaled state (module docstring), with the
        record ``f_hz``, ``eps_<station>``, ``disk_<node>`` (m) and a guess from the
        linearised response.

    Raises
    ------
    ParameterError
        For a bad rotor, imbalance or reduction, a speed-dependent linear bearing (except
        beside liquid rings, whose whole matrices are taken at every speed), or a rigid
        station on a support or coupled by the mass matrix.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation, Imbalance
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> prob = structure_problem(s, [Imbalance("A", 1e-5)])
    >>> prob.parameter, prob.n, prob.measure_pairs.shape
    ('f', 16, (2, 4))
    """
    setup = _setup(rotor, imbalances, gravity, g, reduction, *speeds)
    n = 2 * setup.model.n

    def make(f_hz):
        return _args(setup, f_hz)

    def guess(f_hz):
        return _linear_guess(setup, 2 * math.pi * float(f_hz))

    ns = len(setup.tags)

    def record(f_hz, zs, peaks):
        out = {"f_hz": float(f_hz)}
        for k, tag in enumerate(setup.tags):
            out[f"eps_{tag}"] = float(peaks[k] * setup.lscale / setup.clear[k])
        for d, node in enumerate(setup.disks):
            out[f"disk_{node}"] = float(peaks[ns + d] * setup.lscale)
        return out

    return ForcedProblem(structure_forced_rhs, n, make, "f", _pairs(setup), None, guess, OUTSIDE,
                         structure_flow, True, record=record)  # fmt: skip


def _speed(value, name: str) -> float:
    f = speed_to_hz(value, name) if is_quantity(value) else value
    return check_scalar(f, name, lo=0.0, lo_open=True, unit="Hz")


def find_periodic_orbit_structure(
    rotor: Structure | ReducedModel,
    speed,
    imbalances: Sequence[Imbalance] = (),
    z_guess: np.ndarray | None = None,
    *,
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    **kw,
) -> PeriodicOrbit:
    """The imbalance response of a finite-element rotor at a constant speed, by shooting.

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor (or a reduction of it).
    speed : float or pint.Quantity
        The speed: plain numbers Hz, or a quantity in Hz, rpm, rad/s.
    imbalances : sequence of Imbalance, optional
        The forcing.
    z_guess : numpy.ndarray, optional
        Scaled state (module docstring) at tau = 0; default the linearised response.
    gravity, g, reduction :
        As for :func:`structure_problem`.
    **kw
        ``segments``, ``nsteps``, ``settle_periods``, ``tol``, ``max_iter`` of
        :func:`~liquidrotor.continuation.shooting.solve_periodic`.

    Returns
    -------
    PeriodicOrbit
        ``param`` the speed in Hz, ``multipliers``, ``record`` (``f_hz``, ``eps_<station>``,
        ``disk_<node>`` in m).

    Raises
    ------
    ParameterError
        For a bad speed or rotor.
    ShootingError
        If Newton does not converge or a journal reaches the wall.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation, Imbalance
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> orb = lr.find_periodic_orbit(s, 30.0, imbalances=[Imbalance("A", 1e-5)])
    >>> orb.stable, 0.0 < orb.record["eps_film@A"] < 1.0
    (True, True)
    """
    f = _speed(speed, "speed")
    prob = structure_problem(rotor, imbalances, gravity=gravity, g=g, reduction=reduction,
                             speeds=(f, f))  # fmt: skip
    return solve_periodic(prob, f, z_guess, **kw)


@dataclass
class StructureBranch(Branch):
    """A branch of a finite-element rotor's imbalance response (speeds in Hz).

    A :class:`~liquidrotor.continuation.Branch` whose parameter is the speed ``f`` in Hz;
    :meth:`to_dataset` indexes the orbit's amplitudes by ``station`` and ``disk``, and
    :meth:`plot` draws a station's eccentricity or a disk's amplitude.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation, Imbalance
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> br = lr.continue_periodic(s, 30.0, 31.0, imbalances=[Imbalance("A", 1e-5)])
    >>> br.status, br.parameter, br.to_dataset()["eps_max"].dims
    ('completed', 'f', ('point', 'station'))
    """

    stations: tuple = ()
    disks: tuple = ()

    @property
    def f_hz(self) -> np.ndarray:
        """The speed of every point, Hz."""
        return self.param

    def _recorded(self, names) -> np.ndarray:
        return np.array([[q.record.get(k, np.nan) for k in names] for q in self.points]
                        ).reshape(len(self.points), len(names))  # fmt: skip

    def to_dataset(self):
        """The branch as an xarray Dataset on ``point`` x ``station`` / ``disk``.

        Returns
        -------
        xarray.Dataset
            ``f`` (Hz, the coordinate ``param``), ``stable``, the multipliers, ``eps_max``
            (point x station), ``disk_max`` (m, point x disk) and the special points
            (``bif_kind``, ``bif_f`` in Hz, criticality); status and message in the
            attributes. No omega_bar: a general rotor has no one clearance.

        Examples
        --------
        >>> StructureBranch("f").to_dataset().sizes["point"]
        0
        """
        ds = Branch.to_dataset(self)
        ds = ds.drop_vars([v for v in ("omega_bar", "max_eps_B", "max_disk", "bif_omega_bar")
                           if v in ds])  # fmt: skip
        ds = ds.drop_vars([v for v in ds.data_vars if str(v).startswith("record_")])
        ds["param"].attrs.update(units="Hz", long_name="rotor speed f")
        ds["f"] = ("point", np.asarray(self.param, dtype=float), {"units": "Hz"})
        ds = ds.assign_coords(station=("station", list(self.stations)),
                              disk=("disk", list(self.disks)))  # fmt: skip
        ds["eps_max"] = (("point", "station"),
                         self._recorded([f"eps_{t}" for t in self.stations]),
                         {"units": "1", "long_name": "max eccentricity over the orbit"})
        ds["disk_max"] = (("point", "disk"), self._recorded([f"disk_{d}" for d in self.disks]),
                          {"units": "m", "long_name": "max disk radius over the orbit"})
        if "bif_param" in ds:
            ds["bif_f"] = ("special", ds["bif_param"].values, {"units": "Hz"})
        return ds

    def plot(self, ax=None, label=None, style=None, measure=None):
        """Amplitude against speed (Hz); solid stable, dashed unstable, special points marked.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Draw into it.
        label : str, optional
            Legend name.
        style : dict, optional
            Line properties; ``color`` is used.
        measure : str, optional
            A station's tag (its eccentricity) or a disk's node (its amplitude, µm); default
            the first disk, else the first station.

        Returns
        -------
        matplotlib.figure.Figure

        Raises
        ------
        ParameterError
            For a name that is neither a station nor a disk.
        """
        from ..plots.branches import plot_record

        if measure is None:
            measure = self.disks[0] if self.disks else self.stations[0]
        if measure in self.disks:
            key, title, scale = f"disk_{measure}", f"max radius at {measure} [µm]", 1e6
        elif measure in self.stations:
            key, title, scale = f"eps_{measure}", f"max ε at {measure} [-]", 1.0
        else:
            raise ParameterError(f"measure must be a station {self.stations} or a disk "
                                 f"{self.disks}, got {measure!r}")  # fmt: skip
        return plot_record(self, key, title, scale, "f [Hz]", ax=ax, label=label, style=style)


def continue_periodic_structure(
    rotor: Structure | ReducedModel,
    f_min,
    f_max,
    *,
    imbalances: Sequence[Imbalance] = (),
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    start: np.ndarray | None = None,
    options: ContinuationOptions | None = None,
    progress: Callable[[BranchPoint], None] | None = None,
    direction: int = 1,
    **option_kw,
) -> StructureBranch:
    """Continue a finite-element rotor's imbalance response in speed; LP, PD, NS located.

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor (or a reduction of it).
    f_min, f_max : float or pint.Quantity
        The speed range: plain numbers Hz, or quantities in Hz, rpm, rad/s.
    imbalances, gravity, g, reduction :
        As for :func:`structure_problem`.
    start : numpy.ndarray, optional
        Scaled shooting state at the start (default the linearised response).
    options : ContinuationOptions, optional
        Steps, tolerances, events; keywords override its fields. The default largest step
        is a twentieth of the range (in Hz), so that a branch takes tens of points.
    progress : callable, optional
        Called with every new point.
    direction : {1, -1}, optional
        Start at f_min heading up (default) or at f_max heading down.
    **option_kw
        Fields of :class:`~liquidrotor.ContinuationOptions`.

    Returns
    -------
    StructureBranch
        Speeds in Hz; ``bifurcations`` with their ``criticality``; ``status``, ``message``.

    Raises
    ------
    ParameterError
        For a bad range or rotor.

    Examples
    --------
    See :class:`StructureBranch`.
    """
    lo, hi = _speed(f_min, "f_min"), _speed(f_max, "f_max")
    if not hi > lo:
        raise ParameterError(f"need f_max > f_min, got {lo!r} and {hi!r} Hz")
    prob = structure_problem(rotor, imbalances, gravity=gravity, g=g, reduction=reduction,
                             speeds=(lo, hi))  # fmt: skip
    if options is None:
        d = (hi - lo) / 20.0
        options = ContinuationOptions(ds=min(d / 2, 0.05 * d + 0.05), ds_max=d,
                                      ds_min=min(1e-6, d / 4))  # fmt: skip
    br = continue_problem(prob, lo, hi, start=start, options=options, progress=progress,
                          direction=direction, attrs={"speed_units": "Hz"}, **option_kw)
    rec = br.points[0].record if br.points else prob.recorded(lo, np.zeros((1, prob.n)),
                                                              np.zeros(prob.measure_pairs.shape[0]))
    stations = tuple(k[4:] for k in rec if k.startswith("eps_"))
    disks = tuple(k[5:] for k in rec if k.startswith("disk_"))
    out = StructureBranch(**{f.name: getattr(br, f.name) for f in fields(Branch)},
                          stations=stations, disks=disks)  # fmt: skip
    return out
