"""The result Dataset of a run-up: series, envelope per revolution, orbit snapshots, attributes.

:func:`runup_dataset` turns what :func:`liquidrotor.runup` set up (:class:`Setup`), how the
integration ended (:class:`Outcome`) and what the observers recorded
(:data:`liquidrotor.integrate.Observers`) into the Dataset described in :mod:`.runup`.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from ..integrate import Observers, close_envelope
from ..io import rotor_attrs
from ..model.parameters import Dimensional
from ..model.profiles import SpeedProfile
from ..model.systems import DimensionalSystem
from . import postprocess  # noqa: F401  (registers the ds.runup accessor of these Datasets)

__all__ = ["Outcome", "Setup", "runup_dataset"]

log = logging.getLogger("liquidrotor.analyses.runup")


@dataclass(frozen=True)
class Setup:
    """What a run-up integrates: the rotor, its system and profile, options and derived data.

    ``snapshots`` are the (omega_bar, start time) of the orbit snapshots the profile reaches,
    ``skipped`` the requested omega_bar it does not; ``eps_stop`` the contact threshold (the
    smaller of eps_contact and the bearing model's domain limit).
    """

    rotor: Dimensional
    sys: DimensionalSystem
    prof: SpeedProfile
    opts: object
    t_end: float
    atol: np.ndarray
    omega_max: float
    eps_stop: float
    snapshots: tuple
    skipped: tuple
    label: str | None


@dataclass(frozen=True)
class Outcome:
    """How the integration ended: final time and state, status name, counters, wall time."""

    t: float
    y: np.ndarray
    status: str
    stats: np.ndarray
    wall: float


#: Contact states per revolution (``rev_contact``), a CF flag variable.
CONTACT_STATES = ("none", "bouncing", "forward_whirl", "backward_whirl", "mixed")


def runup_dataset(setup: Setup, out: Outcome, obs: Observers) -> xr.Dataset:
    """The run-up Dataset (see :mod:`liquidrotor.analyses.runup`); logs the outcome."""
    ds = _series(setup, obs)
    ds = _wall(setup, obs, ds)
    ds = _envelope(setup, obs, ds)
    ds = _snapshots(setup, obs, ds)
    msg = _message(setup, out)
    ds.attrs.update(_attrs(setup, out, msg))
    if out.status in ("completed", "contact", "liquid_limit", "film_limit"):
        log.info(msg)
    elif out.status == "step_size_collapse":
        log.warning(msg)
    return ds


def _time_scale(rotor: Dimensional) -> float:
    return math.sqrt(rotor.C / rotor.g)


def _series(setup: Setup, obs: Observers) -> xr.Dataset:
    """The decimated series (stream 0): speed, coordinates, eps_B, gamma_B, ring angle."""
    rotor, sys, prof = setup.rotor, setup.sys, setup.prof
    C, nd = rotor.C, sys.n_dof
    st = obs.streams
    m0 = int(min(st.next[0], st.n[0]))
    tt = st.tbuf[:m0]
    Y = st.buf[:m0]
    f_hz = prof.f_hz(tt)
    ds = xr.Dataset(coords={"t": ("t", tt, {"units": "s", "long_name": "time"})})
    # one copy per quantity: omega_bar and the coordinates in clearances (x_D_bar, ...) are
    # scales of f_D and x_D, given by the accessor (ds.runup.omega_bar(), ds.runup["x_D_bar"])
    ds["f_D"] = ("t", f_hz, {"units": "Hz", "long_name": "rotor speed"})
    ds["phi_D"] = ("t", prof.phi(tt), {"units": "rad", "long_name": "rotor angle"})
    for k, name in enumerate(sys.state_labels[:nd]):
        ds[name] = ("t", Y[:, k], {"units": "m", "long_name": _position_name(name)})
    ds["eps_B"] = ("t", np.hypot(Y[:, 0], Y[:, 1]) / C,
                   {"units": "1", "long_name": "journal eccentricity"})  # fmt: skip
    ds["gamma_B"] = ("t", np.arctan2(Y[:, 1], Y[:, 0]),
                     {"units": "rad", "long_name": "journal attitude"})  # fmt: skip
    if rotor.is_filled:
        ds["phi_R"] = ("t", Y[:, 2 * nd], {"units": "rad", "long_name": "ring angle"})
        ds["phi_R_dot"] = ("t", Y[:, 2 * nd + 1], {"units": "rad/s", "long_name": "ring spin"})
    return ds


_STATIONS = {"B": "journal", "D": "disk", "R": "ring"}
_AXES = {"x": "x (down, along gravity)", "y": "y (horizontal)"}


def _position_name(label: str) -> str:
    """Long name of a position state, e.g. "x_B" -> "journal displacement x (down, ...)"."""
    axis, _, station = label.partition("_")
    return f"{_STATIONS.get(station, station)} displacement {_AXES.get(axis, axis)}"


def _envelope(setup: Setup, obs: Observers, ds: xr.Dataset) -> xr.Dataset:
    """Max/min radius of journal and disk per rotor revolution (fig. 2)."""
    env = obs.envelope
    e = slice(0, close_envelope(env))
    rev_f = env.rate[e] / (2 * math.pi)
    ds = ds.assign_coords(revolution=("revolution", env.period[e],
                                      {"long_name": "rotor revolution"}))  # fmt: skip
    ds["rev_t"] = ("revolution", env.t[e], {"units": "s", "long_name": "end of the revolution"})
    ds["rev_f_D"] = ("revolution", rev_f, {"units": "Hz", "long_name": "mean rotor speed"})
    ds["rev_omega_bar"] = ("revolution", 2 * math.pi * rev_f * _time_scale(setup.rotor), {
        "units": "1", "long_name": "mean rotor speed omega sqrt(C/g)"})  # fmt: skip
    # the structure engine's measures of station 0 and disk 0: the journal's eps, the disk's
    # radius (m), the journal's swirl (:mod:`.structure_integrator`)
    for q, name in enumerate(("journal_max", "journal_min", "disk_max", "disk_min")):
        scale = 1.0 if q < 2 else 1.0 / setup.rotor.C
        ds[name] = ("revolution", env.vals[e, q] * scale,
                    {"units": "1", "long_name": f"{name} radius / C"})  # fmt: skip
    for q, name in ((4, "journal_swirl_max"), (5, "journal_swirl_min")):
        ds[name] = ("revolution", env.vals[e, q], {
            "units": "1/s", "long_name": f"{name[:-4]} (x_B y_B' - y_B x_B') / C^2, "
            f"{name[-3:]} over the revolution: > 0 forward, < 0 backward whirl"})  # fmt: skip
    if setup.rotor.bearing.eps_limit > 1.0:  # a wall: classify each revolution's contact
        ds["rev_contact"] = ("revolution", _contact_states(ds), {
            "long_name": "contact with the bearing wall in the revolution",
            "flag_values": np.arange(len(CONTACT_STATES), dtype=np.int8),
            "flag_meanings": " ".join(CONTACT_STATES)})  # fmt: skip
    return ds


def _contact_states(ds: xr.Dataset) -> np.ndarray:
    """The journal's contact state per revolution (:func:`contact_states`)."""
    return contact_states(ds["journal_max"].values, ds["journal_min"].values,
                          ds["journal_swirl_max"].values, ds["journal_swirl_min"].values)


def contact_states(jmax, jmin, smax, smin) -> np.ndarray:
    """Contact state per revolution (index into :data:`CONTACT_STATES`) from the extremes of
    eps and of the swirl over it (arrays of any shape): none: off the wall; bouncing: on and
    off it; forward/backward whirl: on it all the revolution, whirling with/against the
    rotation; mixed: on it, the direction changing."""
    jmax, jmin, smax, smin = (np.asarray(a) for a in (jmax, jmin, smax, smin))
    state = np.zeros(jmax.shape, dtype=np.int8)
    touch = jmax > 1.0
    full = touch & (jmin > 1.0)
    state[touch & ~full] = 1
    state[full] = 4
    state[full & (smin > 0.0)] = 2
    state[full & (smax < 0.0)] = 3
    return state


def _wall(setup: Setup, obs: Observers, ds: xr.Dataset) -> xr.Dataset:
    """Contact force, friction force and torque, contact flag on the series (with a wall)."""
    rotor, nd = setup.rotor, setup.sys.n_dof
    st = obs.streams
    Y = st.buf[: int(min(st.next[0], st.n[0]))]
    w = rotor.bearing.wall_forces(Y[:, 0], Y[:, 1], Y[:, nd], Y[:, nd + 1],
                                  2 * math.pi * ds["f_D"].values, rotor.C)  # fmt: skip
    if w is None:
        return ds
    wall_variables(ds, "t", w)
    return ds


def wall_variables(ds: xr.Dataset, dims, w: dict) -> None:
    """The wall's contact channels (:meth:`~liquidrotor.bearings.base.BearingModel.wall_forces`'
    arrays on ``dims``) as the run-up Dataset's variables ``contact_force``, ``friction_force``,
    ``friction_torque`` and ``in_contact``."""
    ds["contact_force"] = (dims, w["normal"], {
        "units": "N", "long_name": "normal force of the bearing wall on the journal"})
    ds["friction_force"] = (dims, w["friction"], {
        "units": "N", "long_name": "friction force on the journal, along the rotation"})
    ds["friction_torque"] = (dims, w["torque"], {
        "units": "N m", "long_name": "friction torque on the rotor (negative brakes it)"})
    ds["in_contact"] = (dims, np.asarray(w["in_contact"]).astype(np.int8), {
        "long_name": "journal in contact with the wall", "flag_values": np.array([0, 1], np.int8),
        "flag_meanings": "free in_contact"})  # fmt: skip


def complete_snapshots(obs: Observers, snapshots) -> tuple[list, list, list]:
    """The states, times and requested speeds of the complete orbit snapshots (streams 1..,
    one per (speed, start time) of ``snapshots``)."""
    st = obs.streams
    rows, ws, tk = [], [], []
    for j, (w, _) in enumerate(snapshots, start=1):
        if st.next[j] >= st.n[j]:
            sl = slice(st.off[j], st.off[j] + st.n[j])
            rows.append(st.buf[sl])
            tk.append(st.tbuf[sl])
            ws.append(w)
    return rows, tk, ws


def _snapshots(setup: Setup, obs: Observers, ds: xr.Dataset) -> xr.Dataset:
    """Orbit snapshots (streams 1..), complete ones only (fig. 3)."""
    rows, tk, ws = complete_snapshots(obs, setup.snapshots)
    if not rows:
        return ds
    R = np.stack(rows)
    ds = ds.assign_coords(snapshot=("snapshot", np.array(ws), {"long_name": "requested omega_bar"}))
    ds["snap_t"] = (("snapshot", "sample"), np.stack(tk), {"units": "s", "long_name": "time"})
    for k, name in enumerate(setup.sys.state_labels[: setup.sys.n_dof]):
        ds["snap_" + name + "_bar"] = (("snapshot", "sample"), R[:, :, k] / setup.rotor.C, {
            "units": "1", "long_name": f"{_position_name(name)} / C on the orbit"})  # fmt: skip
    return ds


def _message(setup: Setup, out: Outcome) -> str:
    """What happened, where (time, speed) and, for a stop, why."""
    rotor, t = setup.rotor, out.t
    f_end = float(setup.prof.f_hz(t))
    w_end = rotor.omega_bar(f_end)
    where = f"t = {t:.6g} s, {f_end:.6g} Hz"
    if out.status == "completed":
        return f"reached t_end = {t:.6g} s at {f_end:.6g} Hz (omega_bar {w_end:.4g})"
    if out.status == "contact":
        return f"{_stop_reason(setup)} at {where} (omega_bar {w_end:.4g}): stopped"
    if out.status == "interrupted":
        return f"interrupted at {where}; results up to there kept"
    if out.status == "liquid_limit":
        w_min = math.sqrt(rotor.g / rotor.R_F)
        return (f"the speed fell to sqrt(g/R_F) = {w_min / (2 * math.pi):.4g} Hz at {where}: "
                "below it the liquid is no ring (section 2.3) and the model does not hold; "
                "stopped")  # fmt: skip
    eps = math.hypot(out.y[0], out.y[1]) / rotor.C
    if out.status == "film_limit":
        film_um = (1.0 - eps) * rotor.C * 1e6
        return (f"film {film_um:.3g} µm thin at {where} (eps_B = {eps:.5g}): the journal "
                "touches the bearing, where the film model does not hold (section 3.1); "
                "stopped. A contact bearing goes on through contact (runup --contact, or "
                "bearing=ContactBearing(film=...))")  # fmt: skip
    return (f"step size collapsed at {where}, eps_B = {eps:.6g}: the integrator cannot "
            "proceed (a numerical failure: try a smaller rtol or another method)")  # fmt: skip


def _stop_reason(setup: Setup) -> str:
    """Why the run stopped at eps_stop: a threshold the user set, or the model's domain."""
    b, eps = setup.rotor.bearing, setup.eps_stop
    if setup.opts.eps_contact is not None and eps < b.eps_limit:
        return f"journal reached eps_contact = {eps:g}"
    if b.eps_limit > 1.0:
        return (f"journal went {eps - 1.0:g} C into the wall, the {b.model} model's limit "
                "(max_penetration)")  # fmt: skip
    if b.eps_inclusive:
        return (f"journal left the finite-bearing table (eps_B = eps_max = {eps:g}): the model "
                "does not hold beyond")  # fmt: skip
    return (f"journal reached the bearing wall (eps_B = {eps:g}): the film model does not hold "
            "beyond (a ContactBearing runs on through contact)")  # fmt: skip


def _attrs(setup: Setup, out: Outcome, msg: str) -> dict:
    rotor, opts, prof, t = setup.rotor, setup.opts, setup.prof, out.t
    f_end = float(prof.f_hz(t))
    w_end = rotor.omega_bar(f_end)
    s = out.stats
    attrs = {
        "title": "liquidrotor run-up",
        "status": out.status,
        "message": msg,
        "contact": int(out.status == "contact"),
        "min_film_final": (1.0 - math.hypot(out.y[0], out.y[1]) / rotor.C) * rotor.C,
        "t_final": t,
        "state_final": np.array(out.y),
        "f_D_final": f_end,
        "omega_bar_final": w_end,
        "revolutions": float(prof.phi(t)) / (2 * math.pi),
        "profile": prof.description,
        "integrator": f"{opts.method.upper()} (compiled, analytic Jacobian), "
        f"{opts.controller} step-size control",
        "rtol": opts.rtol,
        "atol": setup.atol,
        "fs_out": opts.fs_out,
        "eps_contact": setup.eps_stop,
        "steps": int(s[0]),
        "rejected_steps": int(s[1]),
        "rhs_evaluations": int(s[2]),
        "lu_factorisations": int(s[3]),
        "domain_rejections": int(s[4]),
        "wall_time_s": out.wall,
        "variant": setup.label or ("filled" if rotor.is_filled else "empty"),
        "Conventions": "x down (gravity), y horizontal; lengths in m, *_bar in clearance units C",
    }
    if out.status == "contact":
        attrs.update(contact_time=t, contact_f_D=f_end, contact_omega_bar=w_end)
    if setup.skipped:
        attrs["snapshots_not_reached"] = np.array(setup.skipped)
    attrs.update(rotor_attrs(rotor))
    return attrs
