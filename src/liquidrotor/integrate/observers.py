"""Observers of accepted steps, each a small record of arrays (built in Python, filled compiled).

After every accepted step [t, t + h] the driver calls :func:`observe` with the dense output:

* the **probe grid**: the dense output is sampled at n_sub = min(max_per_step,
  ceil(h rate per_period / 2 pi)) points theta = 1/n_sub .. 1 (``rate`` = d phase / dt of the
  problem's ``phase(p, t) -> (phase, rate)`` at the step start), at least one per step;
* a **threshold event** (:data:`ThresholdEvent`): the first probe where the problem's
  ``event_value(p, t, y)`` reaches ``level`` is bracketed and bisected on the dense output; the
  step ends there (the driver stops with EVENT);
* the **envelope** (:data:`Envelope`): per period of the phase (phase / 2 pi, e.g. per rotor
  revolution) the max and min of each of the problem's ``measures(p, t, y, out)`` over
  the probes, with the time and rate of the last probe;
* the **output streams** (:data:`Streams`): stream k samples the dense output every dt[k]
  from t0[k], n[k] samples into rows off[k] + j of ``buf`` (times in ``tbuf``); the columns
  beyond the states are the problem's ``channels(p, t, y, out)`` (forces, contact state,
  ...), so a model adds an output channel in its own function, not here.

A new kind of observer is one record in :data:`Observers` and one call in :func:`observe`; the
stepper does not change.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba as nb
import numpy as np

from . import problem as pb
from .dense import dense_eval

__all__ = [
    "Envelope", "Observers", "Sampling", "Streams", "ThresholdEvent", "envelope", "observe",
    "streams",
]  # fmt: skip

TWO_PI = 2.0 * math.pi

Sampling = namedtuple("Sampling", "per_period max_per_step")
Sampling.__doc__ = """The probe grid on the dense output of each accepted step.

Parameters
----------
per_period : float
    Probes per period of the problem's phase (e.g. per rotor revolution).
max_per_step : int
    Most probes in one step.
"""
ThresholdEvent = namedtuple("ThresholdEvent", "level bisections")
ThresholdEvent.__doc__ = """Stop where the problem's ``event_value`` first reaches a level.

Parameters
----------
level : float
    The threshold (e.g. the journal eccentricity where a run-up stops as contact).
bisections : int
    Bisections of the dense output that locate the crossing.
"""
#: period index, time and rate of the period's last probe, max/min of measure q in
#: vals[:, 2q], vals[:, 2q + 1]; ``current`` = [period, t, rate, max_0, min_0, ...] (period
#: -1 before the first probe), ``count`` = [completed periods stored].
Envelope = namedtuple("Envelope", "period t rate vals current count mbuf")
Envelope.__doc__ = """Per period of the phase, the max and min of each of the problem's measures.

Built empty by :func:`envelope`, filled by the compiled observers, closed by
:func:`close_envelope`.

Parameters
----------
period : numpy.ndarray of int64
    Period index (floor of phase / 2 pi) of each stored period.
t : numpy.ndarray
    Time of the period's last probe.
rate : numpy.ndarray
    Phase rate (e.g. rotor speed) at that probe.
vals : numpy.ndarray
    Shape (periods, 2 measures): max of measure q in column 2q, min in 2q + 1.
current : numpy.ndarray
    The period being filled: [period, t, rate, max_0, min_0, ...] (period -1 before the
    first probe).
count : numpy.ndarray of int64
    [number of completed periods stored].
mbuf : numpy.ndarray
    Scratch for the measures of one probe.
"""
Streams = namedtuple("Streams", "t0 dt n next off buf tbuf")
Streams.__doc__ = """Output streams sampled from the dense output at fixed spacings.

Stream k samples every dt[k] from t0[k], n[k] samples, into rows off[k] + j of ``buf``; the
columns beyond the states are the problem's ``channels``. Built by :func:`streams`.

Parameters
----------
t0 : numpy.ndarray
    Start time of each stream.
dt : numpy.ndarray
    Sample spacing of each stream.
n : numpy.ndarray of int64
    Number of samples of each stream.
next : numpy.ndarray of int64
    Index of each stream's next sample.
off : numpy.ndarray of int64
    First row of each stream in ``buf``.
buf : numpy.ndarray
    Samples: states, then channels.
tbuf : numpy.ndarray
    Time of each row of ``buf``.
"""
Observers = namedtuple("Observers", "sampling event envelope streams")
Observers.__doc__ = """All observers of a run, passed to :func:`~.driver.integrate`.

Parameters
----------
sampling : Sampling
    The probe grid.
event : ThresholdEvent
    The stopping event.
envelope : Envelope
    Per-period max and min of the measures.
streams : Streams
    The sampled output.
"""


def envelope(n_periods: int, n_measures: int) -> Envelope:
    """An empty envelope for up to n_periods periods of n_measures measures.

    Parameters
    ----------
    n_periods : int
        Capacity: periods stored at most (later ones are dropped).
    n_measures : int
        Number of the problem's measures per probe.

    Returns
    -------
    Envelope

    Examples
    --------
    >>> env = envelope(100, 3)
    >>> env.vals.shape, int(env.count[0])
    ((100, 6), 0)
    """
    cur = np.zeros(3 + 2 * n_measures)
    cur[0] = -1.0
    cur[3::2] = -1e300  # a measure may be negative all the period (a backward whirl's swirl)
    cur[4::2] = 1e300
    return Envelope(
        np.zeros(n_periods, dtype=np.int64), np.zeros(n_periods), np.zeros(n_periods),
        np.zeros((n_periods, 2 * n_measures)), cur, np.zeros(1, dtype=np.int64),
        np.zeros(n_measures),
    )  # fmt: skip


def streams(t0, dt, n, width: int) -> Streams:
    """Output streams (start times, spacings, sample counts) of ``width`` columns each.

    Parameters
    ----------
    t0 : array_like
        Start time of each stream.
    dt : array_like
        Sample spacing of each stream.
    n : array_like of int
        Number of samples of each stream.
    width : int
        Columns per sample: the states and the problem's channels.

    Returns
    -------
    Streams
        With every buffer allocated (sum(n) rows).

    Examples
    --------
    >>> st = streams([0.0, 1.0], [0.1, 0.01], [10, 5], width=4)
    >>> st.buf.shape, st.off.tolist()
    ((15, 4), [0, 10])
    """
    t0 = np.asarray(t0, dtype=float)
    n = np.asarray(n, dtype=np.int64)
    off = np.concatenate([[0], np.cumsum(n)[:-1]]).astype(np.int64)
    total = int(n.sum())
    return Streams(t0, np.asarray(dt, dtype=float), n, np.zeros(n.size, dtype=np.int64), off,
                   np.zeros((total, width)), np.zeros(total))  # fmt: skip


def close_envelope(env: Envelope) -> int:
    """Store the last, possibly partial period; returns the number of periods stored.

    Parameters
    ----------
    env : Envelope
        The envelope after the run (modified in place).

    Returns
    -------
    int
        Number of periods stored.

    Examples
    --------
    >>> close_envelope(envelope(10, 1))  # nothing was probed
    0
    """
    c = int(env.count[0])
    if env.current[0] >= 0 and c < env.period.size:
        env.period[c] = int(env.current[0])
        env.t[c], env.rate[c] = env.current[1], env.current[2]
        env.vals[c] = env.current[3:]
        env.count[0] += 1
    return int(env.count[0])


@nb.njit(cache=True, inline="always")
def envelope_sample(p, env, ts, ys):
    """Add the probe (ts, ys) to the envelope (a new period stores the finished one)."""
    cur = env.current
    mbuf = env.mbuf
    ph, rate = pb.phase(p, ts)
    period = int(math.floor(ph / TWO_PI))  # noqa: RUF046 (numba)
    m = mbuf.size
    if period != cur[0]:
        c = env.count[0]
        if cur[0] >= 0 and c < env.period.size:
            env.period[c] = cur[0]
            env.t[c] = cur[1]
            env.rate[c] = cur[2]
            vals = env.vals
            for q in range(2 * m):
                vals[c, q] = cur[3 + q]
            env.count[0] += 1
        cur[0] = period
        for q in range(m):
            cur[3 + 2 * q] = -1e300
            cur[4 + 2 * q] = 1e300
    pb.measures(p, ts, ys, mbuf)
    cur[1] = ts
    cur[2] = rate
    for q in range(m):
        v = mbuf[q]
        cur[3 + 2 * q] = max(cur[3 + 2 * q], v)
        cur[4 + 2 * q] = min(cur[4 + 2 * q], v)


@nb.njit(cache=True, inline="always")
def locate(p, ev, ws, t, h, y, lo, hi):
    """Bisect theta in [lo, hi] for the first event(t + theta h) >= level; returns hi."""
    ys = ws.ys
    y1 = ws.y1
    kd = ws.kd
    level = ev.level
    for _ in range(ev.bisections):
        mid = 0.5 * (lo + hi)
        dense_eval(mid, y, y1, kd, ys)
        if pb.event_value(p, t + mid * h, ys) >= level:
            hi = mid
        else:
            lo = mid
    return hi


@nb.njit(cache=True, inline="always")
def probe_step(p, obs, ws, t, h, y):
    """The probe grid of one step: event check, then envelope; returns (theta_end, hit)."""
    _, rate = pb.phase(p, t)
    per = obs.sampling.per_period
    n_sub = min(obs.sampling.max_per_step, max(1, int(math.ceil(h * rate * per / TWO_PI))))  # noqa: RUF046
    level = obs.event.level
    ys = ws.ys
    y1 = ws.y1
    kd = ws.kd
    th_prev = 0.0
    for m in range(1, n_sub + 1):
        th = m / n_sub
        dense_eval(th, y, y1, kd, ys)
        if pb.event_value(p, t + th * h, ys) >= level:
            return locate(p, obs.event, ws, t, h, y, th_prev, th), True
        th_prev = th
        envelope_sample(p, obs.envelope, t + th * h, ys)
    return 1.0, False


@nb.njit(cache=True, inline="always")
def sample_streams(p, st, ws, t, h, y, t_hi):
    """Record every stream sample in [t, t_hi] from the dense output of the step."""
    n = y.size
    t0 = st.t0
    dt = st.dt
    nk = st.n
    nxt = st.next
    off = st.off
    buf = st.buf
    tbuf = st.tbuf
    ys = ws.ys
    y1 = ws.y1
    kd = ws.kd
    for k in range(t0.size):
        while nxt[k] < nk[k]:
            ts = t0[k] + nxt[k] * dt[k]
            if ts > t_hi:
                break
            if ts >= t - 1e-12 * h:
                row = off[k] + nxt[k]
                dense_eval((ts - t) / h, y, y1, kd, ys)
                for i in range(n):
                    buf[row, i] = ys[i]
                if buf.shape[1] > n:
                    pb.channels(p, ts, ys, buf[row, n:])
                tbuf[row] = ts
            nxt[k] += 1


@nb.njit(cache=True, inline="always")
def observe(p, obs, ws, t, h, y):
    """All observers of the accepted step [t, t + h]; returns (theta_end, hit)."""
    theta_end, hit = probe_step(p, obs, ws, t, h, y)
    sample_streams(p, obs.streams, ws, t, h, y, t + theta_end * h)
    return theta_end, hit
