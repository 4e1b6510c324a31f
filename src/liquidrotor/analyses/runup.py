"""Run-up simulation (section 3.1, figs. 2 and 3): dimensional equations, prescribed speed.

:func:`runup` starts, as the paper does, at the initial speed from the static
equilibrium of the balanced rotor, integrates eqs. (11a,b) with the compiled
Rosenbrock integrator of :mod:`liquidrotor.integrate` (RODAS4 by default; the rotor's side
is the structure engine of :mod:`.structure_integrator` on the rotor's
:func:`~liquidrotor.model.paper_structure.structure_of` in SI) in chunks of simulated time
(progress reports and Ctrl-C between chunks keep what was computed), and
returns an xarray Dataset with:

* ``t`` (s): decimated time series at ``fs_out`` samples per second: speed (Hz), rotor
  angle, every coordinate in m (the accessor derives clearance units: ``ds.runup["x_D_bar"]``),
  journal eps and gamma, ring angle and spin;
* ``revolution``: the envelope, max and min radius of journal and disk in every
  revolution of the rotor (on the dense output, at least 16 points per revolution);
* ``snapshot`` x ``sample``: orbits over a few revolutions at requested speeds
  (fig. 3), ``samples_per_rev`` points per revolution.

Attributes record the rotor, the profile, tolerances, counters and the status:
``completed``, ``contact`` (eps_B reached ``eps_contact`` or the bearing model's limit; time
and speed in ``contact_time``, ``contact_f_D``, ``contact_omega_bar``), ``liquid_limit`` (a
filled rotor's speed fell to sqrt(g/R_F), below which the liquid is no ring), ``film_limit``
(the journal came so close to the wall that the film is thinner than
:data:`FILM_VALIDITY_FRACTION` of the clearance and the integrator could go no further: the
film model does not hold there, the paper's "beyond this point the model is not valid";
``min_film_final`` gives the film in m, and a :class:`~liquidrotor.bearings.ContactBearing`
(``runup --contact``) goes on through contact), ``interrupted`` or ``step_size_collapse``
(a numerical failure away from the wall). With a
:class:`~liquidrotor.bearings.ContactBearing` the series also hold the wall's contact force,
friction force and torque and a contact flag, and the envelope a contact state per
revolution (``rev_contact``).
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
import xarray as xr

from .. import integrate as ig
from ..errors import ParameterError, replace_options
from ..limits import MAX_COUNT
from ..model.parameters import Dimensional
from ..model.profiles import SpeedProfile
from ..model.systems import DimensionalSystem
from ..units import OMEGA_BAR_RANGE, check_scalar, is_quantity, rate_to_hz_s, speed_to_hz
from .linear import equilibrium
from .runup_dataset import Outcome, Setup, runup_dataset
from .structure_integrator import STATUS_NAMES

__all__ = ["FILM_VALIDITY_FRACTION", "RunupOptions", "initial_state", "runup"]

#: A run-up whose steps collapse with the film thinner than this fraction of the clearance
#: (eps_B > 0.99: 0.1 um for C = 10 um) ends with status ``film_limit``, a physical limit
#: (the film model of eqs. 4-8 does not hold at contact), not a numerical failure.
FILM_VALIDITY_FRACTION = 0.01

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RunupOptions:
    """Numerical options of :func:`runup` (validated on construction).

    Parameters
    ----------
    rtol : float
        Relative tolerance of the error control (0 < rtol < 1).
    atol : float or sequence, optional
        Absolute tolerance in SI units of the states; default rtol times the
        state's scale: C for positions, C omega_max for velocities, 1 rad and
        omega_max for the ring spin.
    fs_out : float
        Output sampling rate in Hz of the decimated time series.
    snapshots : sequence of float
        omega_bar at which orbits are recorded (fig. 3).
    snapshot_revs, samples_per_rev : int
        Length and resolution of each orbit snapshot.
    eps_contact : float, optional
        Journal eccentricity at which the run stops as contact; default the bearing model's
        domain limit (``bearing.eps_limit``: 1, the wall, for a film; a finite table's end;
        1 + max_penetration for a :class:`~liquidrotor.bearings.ContactBearing`, which lets
        the run go on through contact). A smaller value stops earlier.
    chunk : float
        Simulated seconds per compiled call (progress granularity).
    method : str
        Rosenbrock method: "rodas4" (default) or "rodas5p"
        (:data:`liquidrotor.integrate.METHODS`).
    controller : str
        Step-size controller: "predictive" (default) or "pi"
        (:mod:`liquidrotor.integrate.control`).

    Raises
    ------
    ParameterError
        For tolerances, rates, snapshot sizes or a chunk out of range.
    ParameterError
        For an eps_contact <= 0 or an unknown controller.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> opts = lr.RunupOptions(rtol=1e-7, fs_out=8192.0, snapshots=(2.0,), method="Rodas5P")
    >>> opts.method, opts.snapshots
    ('rodas5p', (2.0,))
    """

    rtol: float = 1e-6
    atol: float | Sequence[float] | None = None
    fs_out: float = 4096.0
    snapshots: tuple[float, ...] = (3.87, 6.41)
    snapshot_revs: int = 6
    samples_per_rev: int = 64
    eps_contact: float | None = None
    chunk: float = 0.5
    method: str = "rodas4"
    controller: str = "predictive"

    def __post_init__(self) -> None:
        set_ = lambda n, v: object.__setattr__(self, n, v)  # noqa: E731
        set_("rtol", check_scalar(self.rtol, "rtol", lo=0.0, hi=1.0, lo_open=True, hi_open=True))
        set_("fs_out", check_scalar(self.fs_out, "fs_out", lo=0.0, lo_open=True, unit="Hz"))
        set_("chunk", check_scalar(self.chunk, "chunk", lo=0.0, lo_open=True, unit="s"))
        for name, least in (("snapshot_revs", 1), ("samples_per_rev", 8)):
            set_(name, check_scalar(getattr(self, name), name, lo=least, integer=True))
        if isinstance(self.snapshots, str | bytes) or not hasattr(self.snapshots, "__iter__"):
            raise ParameterError(f"snapshots must be omega_bar values, got {self.snapshots!r}")
        set_("snapshots", tuple(
            check_scalar(w, "snapshots", lo=OMEGA_BAR_RANGE[0], hi=OMEGA_BAR_RANGE[1])
            for w in self.snapshots
        ))  # fmt: skip
        if self.atol is not None:
            a = np.atleast_1d(np.asarray(self.atol, dtype=float))
            if not np.all(np.isfinite(a)) or np.any(a <= 0.0):
                raise ParameterError(f"atol must be finite and > 0, got {self.atol!r}")
        if self.eps_contact is not None and not (
            isinstance(self.eps_contact, int | float) and 0.0 < self.eps_contact < math.inf
        ):
            raise ParameterError(f"eps_contact must be > 0, got {self.eps_contact!r}")
        object.__setattr__(self, "method", ig.method_named(self.method).name)
        if self.controller not in ig.control.KINDS:
            raise ParameterError(
                f"controller must be one of {', '.join(ig.control.KINDS)}, got {self.controller!r}"
            )


def initial_state(rotor: Dimensional, omega: float) -> np.ndarray:
    """SI state at the static equilibrium of the balanced rotor at omega (rad/s), at rest."""
    eq = equilibrium(rotor, rotor.omega_bar(omega / (2.0 * math.pi)))
    n = eq.x.size
    y = np.zeros(2 * n + (2 if rotor.is_filled else 0))
    y[:n] = eq.x * rotor.C
    if rotor.is_filled:
        y[2 * n + 1] = omega
    return y


def _first_time_at(profile: SpeedProfile, omega: float, t_end: float) -> float | None:
    ts = np.linspace(0.0, t_end, 20001)
    w = profile.omega(ts)
    idx = np.flatnonzero(w >= omega)
    if idx.size == 0:
        return None
    i = int(idx[0])
    if i == 0:
        return 0.0
    from scipy.optimize import brentq

    return brentq(lambda s: float(profile.omega(s)) - omega, ts[i - 1], ts[i], xtol=1e-12)


def _default_atol(rotor: Dimensional, n_dof: int, rtol: float, omega_max: float) -> np.ndarray:
    """rtol times the state scales: C, C omega_max, 1 rad, omega_max."""
    scale = [rotor.C] * n_dof + [rotor.C * max(omega_max, 1.0)] * n_dof
    if rotor.is_filled:
        scale += [1.0, max(omega_max, 1.0)]
    return rtol * np.array(scale)


def runup(
    rotor: Dimensional,
    t_end: float = 70.0,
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
    **option_kw,
) -> xr.Dataset:
    """Simulate a run-up of a dimensional rotor (section 3.1).

    Parameters
    ----------
    rotor : Dimensional or Structure
        The rotor (use ``rotor.variant(...)`` for the empty or equivalent-mass model); a
        finite-element :class:`~liquidrotor.structure.Structure` with film stations runs
        through :func:`~liquidrotor.analyses.structure_runup.runup_structure` (its keywords
        ``imbalances``, ``gravity``, ``model`` pass through ``**option_kw``).
    t_end : float
        End time in s (> 0).
    f0, rate : float
        Start speed (Hz) and rate (Hz/s) of the linear ramp of eq. (19); ignored
        when ``profile`` is given.
    rtol, atol : float, optional
        Tolerances of the error control (see :class:`RunupOptions`); when not
        given, those of ``options`` (default rtol 1e-6) apply.
    profile : SpeedProfile or callable, optional
        A user speed profile; a callable f(t) in Hz is sampled on [0, t_end].
    options : RunupOptions, optional
        Further options; keyword arguments (fs_out, snapshots, method, ...) override them.
    progress : callable, optional
        Called as progress(t, f_hz) after every chunk.
    label : str, optional
        Name stored as ``attrs["variant"]`` (default "filled" or "empty").
    state0 : sequence of float, optional
        The state at t = 0 in SI, ordered as ``DimensionalSystem(rotor).state_labels``:
        positions x_B, y_B, x_D, y_D (m), their velocities (m/s) and, for a filled rotor, the
        ring's angle (rad) and spin (rad/s) - a kick, or a state taken from another run.
        Default: the balanced rotor's static equilibrium at the start speed, at rest (the
        ring spinning with the rotor). ``attrs["start"]`` says which.
    **option_kw
        Fields of :class:`RunupOptions` overriding ``options`` (``fs_out``, ``snapshots``,
        ``eps_contact``, ``method``, ``controller``, ...).

    Returns
    -------
    xarray.Dataset
        Series on ``t`` (s): ``f_D`` (Hz), ``phi_D``, the coordinates (m), ``eps_B``,
        ``gamma_B`` (and ring angle and spin); per ``revolution``: ``journal_max/min``,
        ``disk_max/min`` (clearances), swirl (and ``rev_contact`` with a wall); orbit snapshots
        on ``snapshot`` x ``sample``. Every variable with units and a long name (the site's
        reference lists them: Reference, Result files, Run-up). ``ds.attrs["status"]`` says how
        the run ended, ``ds.attrs["message"]`` where and why.

    Raises
    ------
    ParameterError
        If the rotor is not :class:`Dimensional`, or an option is not a finite number in its
        range (quantities in s, Hz, Hz/s are converted; bools, text are refused).
    ParameterError
        For an end time <= 0, a negative or non-finite speed profile, a start
        speed at or below sqrt(g / R_F) for a filled rotor, or a ``state0`` of the wrong
        length, not finite, beyond :data:`STATE0_LIMIT` times the state's scale, or with the
        journal outside the bearing model's domain.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> ds = runup(presets.paper().variant("empty"), t_end=0.05, f0=400.0, rate=0.0)
    >>> ds.attrs["status"], float(ds["eps_B"].max()) < 1
    ('completed', True)
    """
    from ..structure.assembly import Structure

    if isinstance(rotor, Structure):  # a finite-element rotor: its own run-up
        from .structure_runup import runup_structure

        return runup_structure(rotor, t_end, f0, rate, rtol, atol, profile=profile,
                               options=options, progress=progress, label=label, state0=state0,
                               **option_kw)  # fmt: skip
    _check_rotor(rotor)
    t_end = check_scalar(t_end, "t_end", lo=0.0, lo_open=True, unit="s")  # the run starts at 0
    if profile is None:  # the ramp's start speed and rate, as numbers (Hz, Hz/s) or quantities
        f0 = check_scalar(speed_to_hz(f0, "f0") if is_quantity(f0) else f0, "f0", unit="Hz")
        rate = check_scalar(rate_to_hz_s(rate, "rate") if is_quantity(rate) else rate, "rate",
                            unit="Hz/s")  # fmt: skip
    given = {k: v for k, v in (("rtol", rtol), ("atol", atol)) if v is not None}
    opts = replace_options(options or RunupOptions(), "runup", **given, **option_kw)
    prof = _speed_profile(profile, f0, rate, t_end)
    omega0 = _start_speed(rotor, prof)
    t_liquid = _liquid_limit(rotor, prof, t_end)  # the ring model ends where the speed falls
    setup = _setup(rotor, prof, opts, t_end if t_liquid is None else t_liquid, label)
    _check_size(setup)
    obs = _observers(setup)
    method = _method(opts, setup.atol)
    y0 = initial_state(rotor, omega0) if state0 is None else _given_state(setup, state0)
    run = ig.new_run(y0, _first_step(setup), setup.sys.n_dof, method)
    outcome = _integrate(setup, _structure_record(rotor, prof, opts), method, run, obs,
                         progress)  # fmt: skip
    if t_liquid is not None and outcome.status == "completed":
        outcome = replace(outcome, status="liquid_limit")
    if outcome.status == "step_size_collapse" and _film_exhausted(rotor, outcome.y):
        outcome = replace(outcome, status="film_limit")
    ds = runup_dataset(setup, outcome, obs)
    ds.attrs["start"] = "equilibrium" if state0 is None else "state0"
    return ds


def _given_state(setup, state0) -> np.ndarray:
    """``state0`` checked: its length, finite values, the journal inside the bearing's domain."""
    labels = setup.sys.state_labels
    try:
        y = np.array(state0, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise ParameterError(f"state0 must be {len(labels)} numbers, got {state0!r}") from None
    if y.size != len(labels):
        raise ParameterError(
            f"state0 must have {len(labels)} values ({', '.join(labels)}), got {y.size}"
        )
    if not np.all(np.isfinite(y)):
        raise ParameterError(f"state0 must be finite, got {y.tolist()}")
    _physical_state(setup, y, labels)
    b = setup.rotor.bearing
    eps = math.hypot(y[0], y[1]) / setup.rotor.C
    if b.outside_domain(eps):
        raise ParameterError(
            f"state0 puts the journal at eps_B = {eps:.4g}, outside the {b.model} "
            f"bearing's domain (eps_B {'<=' if b.eps_inclusive else '<'} {b.eps_limit:g})"
        )
    return y


#: Largest displacement (clearances) and velocity (clearances times the top speed or sqrt(g/C),
#: the larger) of a ``state0``: a rotor far beyond them is no state of the bearing model.
STATE0_LIMIT = 1e3


def _physical_state(setup, y: np.ndarray, labels) -> None:
    """Refuse a ``state0`` no bearing could hold: coordinates and speeds beyond STATE0_LIMIT."""
    n, C = setup.sys.n_dof, setup.rotor.C
    w = max(setup.omega_max, math.sqrt(setup.rotor.g / C))  # the top speed or sqrt(g/C)
    scale = [C] * n + [C * w] * n + ([math.inf, w] if setup.rotor.is_filled else [])
    for label, v, s in zip(labels, y, scale, strict=True):
        if abs(v) > STATE0_LIMIT * s:
            raise ParameterError(
                f"state0: {label} = {v:.4g} is not a state of the rotor (beyond "
                f"{STATE0_LIMIT:g} times its scale {s:.4g}: the clearance, the clearance times "
                "the top speed or sqrt(g/C), that speed)"
            )


#: Largest memory a run-up's results may take (series, snapshots, envelope), bytes.
MAX_RESULT_BYTES = 2_000_000_000


def _check_size(setup) -> None:
    """Refuse a run whose results would not fit in memory (a huge t_end or fs_out)."""
    opts = setup.opts
    samples = setup.t_end * opts.fs_out + 1 + len(setup.snapshots) * opts.snapshot_revs * (
        opts.samples_per_rev
    )
    revs = float(setup.prof.phi(setup.t_end)) / (2 * math.pi)
    size = samples * setup.sys.n_states * 8 + revs * 100
    if not size <= MAX_RESULT_BYTES:
        raise ParameterError(
            f"the run-up's results would take {size / 1e9:.3g} GB ({samples:.3g} samples at "
            f"fs_out = {opts.fs_out:g} Hz over t_end = {setup.t_end:g} s, {revs:.3g} "
            f"revolutions), more than {MAX_RESULT_BYTES / 1e9:g} GB: lower fs_out or t_end"
        )
    chunks = setup.t_end / opts.chunk  # each chunk returns to Python (progress, Ctrl-C)
    if not chunks <= MAX_COUNT:
        raise ParameterError(
            f"chunk = {opts.chunk!r} s splits t_end = {setup.t_end:g} s into {chunks:.3g} "
            f"chunks, more than {MAX_COUNT}: use chunk >= {setup.t_end / MAX_COUNT:.3g} s"
        )


def _film_exhausted(rotor: Dimensional, y: np.ndarray) -> bool:
    """Whether a plain film bearing's journal is within the film-validity limit of the wall."""
    b = rotor.bearing
    if not b.has_film or b.eps_limit > 1.0:  # a wall model goes on through contact
        return False
    return 1.0 - math.hypot(y[0], y[1]) / rotor.C < FILM_VALIDITY_FRACTION


def _liquid_limit(rotor: Dimensional, prof: SpeedProfile, t_end: float) -> float | None:
    """First time the speed falls to sqrt(g/R_F) (filled rotor), where the ring model ends."""
    if not rotor.is_filled:
        return None
    w_min = math.sqrt(rotor.g / rotor.R_F)
    ts = np.linspace(0.0, t_end, 20001)
    below = np.flatnonzero(prof.omega(ts) <= w_min)
    if below.size == 0:
        return None
    from scipy.optimize import brentq

    i = int(below[0])
    return float(brentq(lambda s: float(prof.omega(s)) - w_min, ts[i - 1], ts[i], xtol=1e-12))


def _check_rotor(rotor) -> None:
    if not isinstance(rotor, Dimensional):
        raise ParameterError(
            f"runup needs a Dimensional rotor (SI units), got {type(rotor).__name__}; "
            "a Dimensionless rotor has no clearance or gravity to set the time scale"
        )


def _speed_profile(profile, f0: float, rate: float, t_end: float) -> SpeedProfile:
    """The profile of the run: the ramp (f0, rate), a SpeedProfile, or a sampled callable."""
    if profile is None:
        prof = SpeedProfile.ramp(f0, rate)
    elif isinstance(profile, SpeedProfile):
        prof = profile
    elif callable(profile):
        prof = SpeedProfile.function(profile, t_end)
    else:
        raise ParameterError(f"profile must be a SpeedProfile or a callable, got {type(profile)!r}")
    prof.check(t_end)
    return prof


def _start_speed(rotor: Dimensional, prof: SpeedProfile) -> float:
    """omega(0) in rad/s, refused at 0 or, for a filled rotor, at or below sqrt(g/R_F)."""
    omega0 = float(prof.omega(0.0))
    if omega0 <= 0.0:
        raise ParameterError(
            "the run-up must start at a speed > 0 (the equilibrium needs rotation)"
        )
    if rotor.is_filled:
        w_min = math.sqrt(rotor.g / rotor.R_F)
        if omega0 <= w_min:
            raise ParameterError(
                f"start speed {omega0 / (2 * math.pi):.4g} Hz is too low for the liquid ring: "
                f"omega must exceed sqrt(g/R_F) = {w_min:.4g} rad/s "
                f"({w_min / (2 * math.pi):.4g} Hz) for a circular liquid distribution"
            )
    return omega0


def _setup(rotor, prof, opts, t_end, label) -> Setup:
    sys = DimensionalSystem(rotor)
    omega_max = float(np.max(prof.omega(np.linspace(0.0, t_end, 4001))))
    n = sys.n_states
    atol = (
        _default_atol(rotor, sys.n_dof, opts.rtol, omega_max)
        if opts.atol is None
        else np.broadcast_to(np.asarray(opts.atol, dtype=float), (n,)).copy()
    )
    snaps, skipped = [], []
    for w in opts.snapshots:
        tk = _first_time_at(prof, rotor.rad_s(w), t_end)
        (skipped if tk is None else snaps).append((w, tk))
    # the run stops where the bearing model's domain ends (the wall for a film, a finite
    # table's end, the penetration limit with contact), or earlier at eps_contact
    eps_stop = rotor.bearing.eps_limit
    if opts.eps_contact is not None:
        if opts.eps_contact > eps_stop:
            raise ParameterError(
                f"eps_contact = {opts.eps_contact:g} lies beyond the {rotor.bearing.model} "
                f"bearing model's domain (eps_B up to {eps_stop:g}); use a ContactBearing to "
                "run on through the wall"
            )
        eps_stop = opts.eps_contact
    return Setup(rotor, sys, prof, opts, t_end, atol, omega_max, eps_stop, tuple(snaps),
                 tuple(w for w, _ in skipped), label)  # fmt: skip


def _first_step(setup: Setup) -> float:
    return min(1e-6, 0.01 / max(setup.omega_max, 1.0))


def _observers(setup: Setup) -> ig.Observers:
    """Probe grid (16 per revolution), contact event, envelope, streams (series, snapshots)."""
    opts, rotor = setup.opts, setup.rotor
    t0, dt = [0.0], [1.0 / opts.fs_out]
    n = [math.floor(setup.t_end * opts.fs_out + 1e-9) + 1]
    for w, tk in setup.snapshots:
        t0.append(tk)
        dt.append(2.0 * math.pi / (opts.samples_per_rev * rotor.rad_s(w)))
        n.append(opts.snapshot_revs * opts.samples_per_rev)
    n_rev = int(float(setup.prof.phi(setup.t_end)) / (2 * math.pi)) + 4
    return ig.Observers(
        # the structure engine's event value is eps / eps_stop, its measures the journal's
        # eps, the disk's radius and the journal's swirl
        ig.Sampling(16.0, 8), ig.ThresholdEvent(1.0, 60), ig.envelope(n_rev, 3),
        ig.streams(t0, dt, n, setup.sys.n_states),
    )  # fmt: skip


def _method(opts: RunupOptions, atol: np.ndarray) -> ig.Method:
    tab = ig.method_named(opts.method).tableau()
    return ig.Method(tab, ig.controller(opts.controller, tab.expo, h_max=np.inf),
                     ig.Tolerances(opts.rtol, atol))  # fmt: skip


def _structure_record(rotor: Dimensional, prof: SpeedProfile, opts: RunupOptions):
    """The rotor's equations as the structure engine's record: :func:`structure_of` (SI) with
    its imbalance m_e e_D on the disk (phase 0), gravity ``rotor.g`` across, the ring's spin
    states (eq. 11b) and, on a rigid bearing, the journal pinned."""
    from ..model.paper_structure import structure_of
    from ..structure import Imbalance
    from .structure_runup import RunupModel, ring_spin_rates, structure_params

    s = structure_of(rotor)
    model = RunupModel.from_structure(s, 0.0, "across", rotor.g)
    imb = [Imbalance("disk", rotor.m_e * rotor.e_D)]
    return structure_params(s, model, prof.breaks, prof.coefs, opts.eps_contact, imb,
                            ring_spin_rates(s))[0]  # fmt: skip


def _integrate(setup: Setup, params, method: ig.Method, run: ig.Run, obs: ig.Observers,
               progress) -> Outcome:  # fmt: skip
    """Chunks of simulated time through the compiled engine; Ctrl-C keeps what was computed."""
    prof, opts, t_end = setup.prof, setup.opts, setup.t_end
    status = ig.RUNNING
    wall0 = time.perf_counter()
    try:
        while status == ig.RUNNING:
            t_stop = min(run.clock[0] + opts.chunk, t_end)
            status = ig.integrate(params, method, run, obs, t_stop, t_end)
            if progress is not None:
                progress(float(run.clock[0]), float(prof.f_hz(run.clock[0])))
    except KeyboardInterrupt:
        status = None
        log.warning("run-up interrupted at t = %.4g s; keeping what was computed", run.clock[0])
    name = "interrupted" if status is None else STATUS_NAMES.get(status, "unknown")
    return Outcome(float(run.clock[0]), run.y, name, run.stats, time.perf_counter() - wall0)
