"""Run-up and run-down through the oil-whirl onset: the hysteresis loop and its jump speeds.

:func:`hysteresis` runs one simulation (:func:`liquidrotor.runup`, the public API) with a speed
that rises from ``f_min`` to ``f_max`` at ``rate``, is held for ``hold`` seconds and falls back
at the same rate (:meth:`SpeedProfile.piecewise_linear`), so that the run-down starts from the
state the run-up reached. It continues, over the same speed range,

* the forced periodic orbit (imbalance response, :func:`~liquidrotor.continue_periodic`): its
  first loss of stability (NS, PD or LP point) is the predicted jump *up*;
* the whirl limit cycle of the balanced rotor (:func:`~liquidrotor.continue_whirl_cycle`): its
  fold is the predicted jump *down* - below it no whirl exists. For a subcritical onset the
  predicted loop is [fold, onset].

A jump is a discontinuity, not a threshold crossing. The run's per-revolution envelope of the
disk (its largest radius in each revolution), taken in time order and reduced to an upper
envelope over 200 equal groups of revolutions, *jumps* where, within a window of 1, 2, 4, 8 or
16 % of the run, it changes by more than a quarter of its level (the largest envelope over the
window and its two flanks) and by more than three times what the trend of either flank (a
window's length before and after) predicts for the window. A smooth rise, however far it
carries the envelope across any level, is no jump: its change over a window is what the
flanks' slope predicts. The jump speed is the first revolution past the middle of the change
(half way between the levels before and after). The run-up and the run-down are also compared
at equal speeds (upper envelopes over 100 bins of the range): where they differ by more than a
quarter of the larger over at least 2 % of the range, the sweeps form a *loop* (hysteresis).
The first increase is the jump up, the first decrease after it the jump down; either may fall
on the other sweep (an onset whose growth is delayed past the hold jumps up on the run-down).
A finite rate delays both jumps (the slow passage through a bifurcation: the motion needs some
revolutions to grow or decay), so the simulated loop is wider than the predicted one and
narrows as the rate falls.

A finite-element rotor (:class:`~liquidrotor.structure.Structure`) runs the same profile through
its own run-up engine, and the same tests judge each of its envelopes (:func:`measures`): the
largest eccentricity of every film station and the largest radius of every disk per
revolution. Each has its jumps and loop (``by_measure``); the simulated jump up is the first
jump up of any of them, the jump down the first jump down after it. Its forced orbit and
whirl cycle (``branches=True``) are continued by the same steps in the speed in Hz
(:func:`~liquidrotor.analyses.structure_periodic.continue_periodic_structure`,
:func:`~liquidrotor.analyses.structure_whirl.continue_whirl_cycle_structure`, the onset from
:func:`~liquidrotor.analyses.structure_stability.structure_balanced_stability` with the run's
gravity), and they predict the same jumps: the forced orbit loses stability at the Hopf onset
of the balanced rotor (an NS point: the whirl's frequency beside the speed's), and the whirl
cycle's fold is the lowest speed of a whirl. Speeds are in Hz (a structure has no single
clearance, so no omega_bar).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from ..continuation.results import Branch
from ..continuation.shooting import ShootingError
from ..errors import ParameterError
from ..model.parameters import Dimensional
from ..model.profiles import SpeedProfile
from ..units import check_scalar, is_quantity, rate_to_hz_s, speed_to_hz
from .branches import continue_periodic
from .linear import balanced_stability
from .runup import runup
from .whirl import continue_whirl_cycle

if TYPE_CHECKING:
    from ..structure import Structure

__all__ = ["Hysteresis", "default_range", "hysteresis"]

log = logging.getLogger(__name__)


@dataclass
class Hysteresis:
    """The run-up/run-down loop of a rotor with the continued branches (see the module).

    Attributes
    ----------
    rotor : Dimensional or Structure
        The rotor simulated.
    run : xarray.Dataset
        The whole simulation; ``up`` and ``down`` are its revolutions before and after ``turn``
        (s, the middle of the hold).
    turn : float
        Time at the middle of the hold, s.
    forced, whirl : Branch or None
        The continued forced orbit and balanced whirl cycle.
    predicted : (float or None, float or None)
        Predicted jump speeds up and down in Hz (first loss of stability of the forced orbit;
        fold of the whirl cycle, or the Hopf onset when the onset is supercritical).
    simulated : (float or None, float or None)
        Simulated jump speeds up and down in Hz.
    rate : float
        Hz/s.
    status, message : str
        How the run ended (the run-up's status, or "interrupted" when Ctrl-C stopped the run or
        the continuations) and in words, with the jumps found and how a jump was judged.
    notes : list of str
        Remarks on the comparison (e.g. no jump in the range).
    jumps : list of Jump
        Every discontinuity of the disk envelope, in time order (see the module).
    loop : Loop or None
        Where the run-up and the run-down differ (hysteresis), the widest such interval (over
        all measures on a structure).
    by_measure : dict of str to (list of Jump, Loop or None)
        The jumps and loop of each envelope judged (:func:`measures`): "disk" on the paper's
        rotor; ``"eps <station>"`` per film station and ``"disk <node>"`` per disk on a
        structure.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> h = lr.hysteresis(lr.presets.paper().variant("empty"), 400.0, 405.0, rate=10.0,
    ...                   hold=0.1, branches=False)
    >>> h.rows()[0][:3]  # direction, predicted and simulated jump (Hz): none in 400-405 Hz
    ('up', '-', '-')
    >>> h.up.sizes["revolution"] > 0, h.down.sizes["revolution"] > 0
    (True, True)
    """

    rotor: Dimensional | Structure
    run: object
    turn: float
    forced: Branch | None
    whirl: Branch | None
    predicted: tuple
    simulated: tuple
    rate: float
    status: str = "completed"
    message: str = ""
    notes: list = field(default_factory=list)
    jumps: list = field(default_factory=list)
    loop: Loop | None = None
    by_measure: dict = field(default_factory=dict)

    @property
    def up(self):
        """The run's revolutions up to ``turn`` (the run-up half, xarray.Dataset)."""
        return self.run.isel(revolution=np.flatnonzero(self.run["rev_t"].values <= self.turn))

    @property
    def down(self):
        """The run's revolutions after ``turn`` (the run-down half, xarray.Dataset)."""
        return self.run.isel(revolution=np.flatnonzero(self.run["rev_t"].values > self.turn))

    predicted_up = property(lambda self: self.predicted[0], doc="Predicted jump up, Hz.")
    predicted_down = property(lambda self: self.predicted[1], doc="Predicted jump down, Hz.")
    jump_up = property(lambda self: self.simulated[0], doc="Simulated jump up, Hz.")
    jump_down = property(lambda self: self.simulated[1], doc="Simulated jump down, Hz.")

    def hz(self, omega_bar):
        """Speeds in Hz of dimensionless speeds (the rotor's C and g).

        Parameters
        ----------
        omega_bar : float or array_like
            omega sqrt(C/g).

        Returns
        -------
        numpy.ndarray
            Hz.

        Raises
        ------
        ParameterError
            For a finite-element rotor (no single clearance: its speeds are in Hz already).
        """
        if _is_structure(self.rotor):
            raise ParameterError("a finite-element rotor has no omega_bar: its speeds are in Hz")
        return self.rotor.hz(np.asarray(omega_bar, dtype=float))

    @property
    def title(self) -> str:
        """The figure's title: variant and rate."""
        return (f"hysteresis ({self.run.attrs.get('variant', '')}): run-up and run-down at "
                f"{self.rate:g} Hz/s")  # fmt: skip

    def rows(self) -> list[tuple[str, str, str, str]]:
        """(direction, predicted Hz, simulated Hz, what predicts it) for the CLI table.

        Returns
        -------
        list of tuple of str
            Rows "up" and "down"; "-" where there is no value.
        """

        def f(x):
            return "-" if x is None else f"{x:.2f}"

        why = ((self._why_up, self._why_down) if self.forced is not None
               or not _is_structure(self.rotor) else
               ("not continued (branches=False)", "not continued (branches=False)"))  # fmt: skip
        return [
            ("up", f(self.predicted_up), f(self.jump_up), why[0]),
            ("down", f(self.predicted_down), f(self.jump_down), why[1]),
        ]

    _why_up = "first loss of stability of the forced orbit"
    _why_down = "fold of the whirl cycle of the balanced rotor"

    def to_dataset(self):
        """The run with the predicted and simulated jump speeds in its attributes.

        Returns
        -------
        xarray.Dataset
            The run-up Dataset; attributes ``predicted_up_hz``, ``predicted_down_hz``,
            ``jump_up_hz``, ``jump_down_hz`` (NaN where none), ``loop_low_hz``,
            ``loop_high_hz``, ``loop_difference`` (the loop's ends and largest difference of
            the sweeps, disk radius / C; NaN without a loop), rate, status, message and
            ``jump_criterion`` (how a jump was judged). A structure's run also has
            ``station_jump_up``, ``station_jump_down`` (Hz, x ``station``) and ``disk_jump_up``,
            ``disk_jump_down`` (Hz, x ``disk``): each envelope's first jump (NaN where none;
            the loop's difference is then in its measure's unit, ``loop_measure``).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> h = lr.hysteresis(lr.presets.paper().variant("empty"), 400.0, 405.0, rate=10.0,
        ...                   hold=0.1, branches=False)
        >>> h.to_dataset().attrs["hysteresis_rate"]
        10.0
        """
        ds = self.run.copy()
        for name in ("predicted_up", "predicted_down", "jump_up", "jump_down"):
            v = getattr(self, name)
            ds.attrs[f"{name}_hz"] = np.nan if v is None else v
        lp = self.loop or Loop(math.nan, math.nan, math.nan)
        ds.attrs.update(loop_low_hz=lp.f_low, loop_high_hz=lp.f_high,
                        loop_difference=lp.difference, hysteresis_rate=self.rate,
                        hysteresis_status=self.status, hysteresis_message=self.message,
                        jump_criterion=CRITERION)  # fmt: skip
        if "station" in ds.dims:
            ds.attrs["loop_measure"] = "" if self.loop is None else self.loop.measure
            _, _, ms = measures(self.run)
            for dim in ("station", "disk"):
                for d in ("up", "down"):
                    f = [_first(self.by_measure[m.name][0], d) for m in ms if m.dim == dim]
                    ds[f"{dim}_jump_{d}"] = (dim, np.array(f, dtype=float), {
                        "units": "Hz", "long_name": f"first jump {d} of the {dim}'s envelope"})
        return ds

    def sweep_curves(self, measure: str | None = None) -> tuple[str, str, dict]:
        """The sweeps' envelopes against speed, for the figure.

        Parameters
        ----------
        measure : str, optional
            "disk" (default on the paper's rotor: disk radius / C) or "journal" (eccentricity;
            default on a structure: every film station's); on a structure also one station's
            tag or one disk's node.

        Returns
        -------
        (str, str, dict)
            x and y labels, and for "up" and "down" a list of (tag, speeds in Hz, values).

        Raises
        ------
        ParameterError
            For an unknown measure.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> h = lr.hysteresis(lr.presets.paper().variant("empty"), 400.0, 405.0, rate=10.0,
        ...                   hold=0.1, branches=False)
        >>> h.sweep_curves()[1], len(h.sweep_curves("journal")[2]["up"])
        ('max disk radius / C', 1)
        """
        xlabel, label, fvar, sel = self._selection(measure)
        curves = {}
        for name in ("up", "down"):
            part = getattr(self, name)
            curves[name] = [] if not part.sizes.get("revolution", 0) else [
                (tag, part[fvar].values,
                 k * (part[var] if at is None else part[var].sel({at[0]: at[1]})).values)
                for tag, var, at, k in sel]  # fmt: skip
        return xlabel, label, curves

    def branch_keys(self, measure: str | None = None) -> list[tuple[str, float]]:
        """What the figure draws of the continued branches for a measure (:meth:`sweep_curves`).

        Parameters
        ----------
        measure : str, optional
            As for :meth:`sweep_curves`.

        Returns
        -------
        list of (str, float)
            The points' attribute (``max_disk``, ``max_eps``: the paper's rotor) or recorded
            name (``eps_<station>``, ``disk_<node>``: a structure) and its factor to the
            sweeps' unit.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> h = lr.hysteresis(lr.presets.paper().variant("empty"), 400.0, 405.0, rate=10.0,
        ...                   hold=0.1, branches=False)
        >>> h.branch_keys("journal")
        [('max_eps', 1.0)]
        """
        keys = {"disk_max": "max_disk", "journal_max": "max_eps"}
        return [(keys[var] if at is None else f"{var[:-4]}_{at[1]}", k)
                for _, var, at, k in self._selection(measure)[3]]  # fmt: skip

    def _selection(self, measure):
        """(x label, y label, speed variable, [(tag, variable, (dim, coord) or None, factor)])."""
        run = self.run
        if "station" not in run.dims:
            var, label = {"disk": ("disk_max", "max disk radius / C"),
                          "journal": ("journal_max", r"max journal eccentricity $\varepsilon_B$")
                          }.get(measure or "disk", (None, None))  # fmt: skip
            if var is None:
                raise ParameterError(f"measure must be 'disk' or 'journal', got {measure!r}")
            sel = [("", var, None, 1.0)]
            xlabel, fvar = "rotor speed f_D [Hz]", "rev_f_D"
        else:
            stations, disks = list(run["station"].values), list(run["disk"].values)
            measure = measure or "journal"
            if measure in ("journal", *stations):
                tags = stations if measure == "journal" else [measure]
                sel = [(f" {t}", "eps_max", ("station", t), 1.0) for t in tags]
                label = "max journal eccentricity"
            elif measure in ("disk", *disks) and disks:
                tags = disks if measure == "disk" else [measure]
                sel = [(f" {t}", "disk_max", ("disk", t), 1e6) for t in tags]
                label = "max disk radius [µm]"
            else:
                raise ParameterError(f"measure must be 'journal', 'disk', a station "
                                     f"{stations} or a disk {disks}, got {measure!r}")  # fmt: skip
            xlabel, fvar = "rotor speed [Hz]", "rev_f"
        return xlabel, label, fvar, sel

    def plot(self, ax=None, measure: str | None = None):
        """Both envelopes against speed, with the forced orbit and the whirl cycle.

        Solid stable, dashed unstable (:func:`liquidrotor.plots.plot_hysteresis`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Draw into it.
        measure : str, optional
            Whose envelope is drawn (:meth:`sweep_curves`).

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots import plot_hysteresis

        return plot_hysteresis(self, ax=ax, measure=measure)


#: A jump changes the envelope by more than this fraction of its level...
JUMP_LEVEL = 0.25
#: ... and by more than this many times what the trends on either side predict.
JUMP_FACTOR = 3.0
#: Window lengths of the jump test, fractions of the run (its revolutions).
JUMP_WINDOWS = (0.01, 0.02, 0.04, 0.08, 0.16)
#: Groups of revolutions (upper envelopes) of the jump test; speed bins of the loop test.
N_GROUPS, N_BINS = 200, 100
#: The loop test's shortest interval, fraction of the speed range.
LOOP_WIDTH = 0.02

CRITERION = (
    f"a jump is a change of a per-revolution envelope (the disk's; a structure's stations' "
    f"eccentricity and disks' radius) by more than "
    f"{JUMP_LEVEL:.0%} of its level within {JUMP_WINDOWS[0]:.0%}-{JUMP_WINDOWS[-1]:.0%} of the "
    f"run and more than {JUMP_FACTOR:g} x what the trend on either side predicts; a loop is "
    f"where the run-up and the run-down differ by more than {JUMP_LEVEL:.0%} over "
    f"{LOOP_WIDTH:.0%} of the speed range or more; crossing a level is neither"
)


class Jump(NamedTuple):
    """A discontinuity of the disk envelope (see :mod:`liquidrotor.analyses.hysteresis`).

    Attributes
    ----------
    direction : str
        "up" (the envelope grows) or "down".
    f_hz : float
        Speed at the first revolution past the middle of the change, Hz.
    t : float
        Its time, s.
    sweep : str
        "run-up" or "run-down" (before or after the middle of the hold).
    before, after : float
        The envelope before and after the change (the measure's values: disk radius / C on the
        paper's rotor; a station's eccentricity or a disk's radius in m on a structure).
    measure : str
        Whose envelope jumped: "disk" (the paper's rotor), ``"eps <station>"`` or
        ``"disk <node>"`` (a structure).
    """

    direction: str
    f_hz: float
    t: float
    sweep: str
    before: float
    after: float
    measure: str = "disk"


class Loop(NamedTuple):
    """Where the run-up and the run-down differ (hysteresis): the widest such interval.

    Attributes
    ----------
    f_low, f_high : float
        Its ends, Hz.
    difference : float
        The largest difference of the two sweeps' envelopes over it (in the measure's values).
    measure : str
        Whose envelopes differ (as :attr:`Jump.measure`).
    """

    f_low: float
    f_high: float
    difference: float
    measure: str = "disk"


class Measure(NamedTuple):
    """One per-revolution envelope the jump and loop tests read.

    Attributes
    ----------
    name : str
        "disk" (the paper's rotor), ``"eps <station>"`` or ``"disk <node>"`` (a structure).
    unit : str
        "C" (clearances), "1" (eccentricity ratio) or "m".
    values : numpy.ndarray
        The envelope per revolution.
    dim, coord : str or None
        The run's dimension and coordinate it was taken at (None on the paper's rotor).
    """

    name: str
    unit: str
    values: np.ndarray
    dim: str | None = None
    coord: str | None = None

    def _scaled(self) -> tuple[float, str]:
        return {"m": (1e6, " µm"), "1": (1.0, "")}.get(self.unit, (1.0, f" {self.unit}"))

    def change(self, before: float, after: float) -> str:
        """A change of the envelope in words: "0.1 -> 0.5 C", "eps film@A 0.02 -> 0.8".

        Parameters
        ----------
        before, after : float
            The envelope before and after.

        Returns
        -------
        str
        """
        k, unit = self._scaled()
        who = "" if self.dim is None else f"{self.name} "
        return f"{who}{before * k:.3g} -> {after * k:.3g}{unit}"

    def amount(self, v: float) -> str:
        """A difference of envelopes with its unit (and whose, on a structure).

        Parameters
        ----------
        v : float
            The difference.

        Returns
        -------
        str
        """
        k, unit = self._scaled()
        return f"{v * k:.3g}{unit}" + ("" if self.dim is None else f" ({self.name})")


def measures(run) -> tuple[np.ndarray, np.ndarray, list[Measure]]:
    """Speeds (Hz) and times (s) of the run's revolutions, and the envelopes judged.

    The paper's rotor: its disk radius / C. A structure's run (a ``station`` dimension): every
    film station's eccentricity and every disk's radius.

    Parameters
    ----------
    run : xarray.Dataset
        A run-up (:func:`liquidrotor.runup`) of the paper's rotor or of a structure.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, list of Measure)
        ``rev_f`` (Hz), ``rev_t`` (s), and the measures.

    Examples
    --------
    >>> import numpy as np, xarray as xr
    >>> r = ("revolution", [1.0, 2.0, 3.0])
    >>> run = xr.Dataset({"disk_max": r, "rev_f_D": r, "rev_t": r})
    >>> [m.name for m in measures(run)[2]]
    ['disk']
    """
    t = run["rev_t"].values
    if "station" not in run.dims:  # the paper's rotor
        return run["rev_f_D"].values, t, [Measure("disk", "C", run["disk_max"].values)]
    out = [Measure(f"eps {tag}", "1", run["eps_max"].values[:, i], "station", str(tag))
           for i, tag in enumerate(run["station"].values)]  # fmt: skip
    out += [Measure(f"disk {node}", "m", run["disk_max"].values[:, j], "disk", str(node))
            for j, node in enumerate(run["disk"].values)]  # fmt: skip
    return run["rev_f"].values, t, out


def _groups(a: np.ndarray) -> tuple[np.ndarray, int]:
    """Upper envelopes of consecutive groups of revolutions and the group size."""
    m = max(1, a.size // N_GROUPS)
    n = a.size // m
    return a[: n * m].reshape(n, m).max(axis=1), m


def _changes(env: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) group of every discontinuous change, merged over the windows."""
    n = env.size
    spans = []
    for frac in JUMP_WINDOWS:
        w = max(1, round(frac * n))
        need = max(1, w // 2)  # the shortest flank that still shows a trend
        for k in range(need, n - w - need):
            lo, hi = max(0, k - w), min(n - 1, k + 2 * w)
            change = env[k + w] - env[k]
            trend = max(abs(env[k] - env[lo]) / (k - lo), abs(env[hi] - env[k + w]) / (hi - k - w))
            level = float(env[lo : hi + 1].max())
            if abs(change) > JUMP_LEVEL * level and abs(change) > JUMP_FACTOR * w * trend:
                spans.append((k, k + w, 1 if change > 0 else -1))
    merged: list[list[int]] = []
    for a, b, sign in sorted(spans):
        if merged and merged[-1][2] == sign and a <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], b)
        else:
            merged.append([a, b, sign])
    return [(a, b) for a, b, _ in merged]


def _discontinuities(run, turn: float, var: str = "disk_max") -> list[Jump]:
    """The jumps of one envelope of a paper run (``var``), in time order."""
    m = Measure("disk", "C", run[var].values)
    return _jumps(m, run["rev_f_D"].values, run["rev_t"].values, turn)


def _jumps(measure: Measure, f: np.ndarray, t: np.ndarray, turn: float) -> list[Jump]:
    """A measure's jumps in time order (the module's test on its per-revolution envelope)."""
    if measure.values.size < 8:
        return []
    a, f, t = measure.values[1:], f[1:], t[1:]  # the first revolution: a transient
    env, m = _groups(a)
    out = []
    for g0, g1 in _changes(env):
        before, after = float(env[g0]), float(env[g1])
        mid = 0.5 * (before + after)
        i0, i1 = g0 * m, min(a.size, (g1 + 1) * m)
        seg = a[i0:i1]
        past = np.flatnonzero(seg > mid if after > before else seg < mid)
        i = i0 + int(past[0]) if past.size else (i0 + i1) // 2
        out.append(Jump("up" if after > before else "down", float(f[i]), float(t[i]),
                        "run-up" if t[i] <= turn else "run-down", before, after,
                        measure.name))  # fmt: skip
    return out


def _speed_envelope(f: np.ndarray, a: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Upper envelope of a sweep in speed bins (NaN where the sweep has no revolution)."""
    env = np.full(edges.size - 1, -np.inf)
    i = np.searchsorted(edges, f, side="right") - 1
    ok = (i >= 0) & (i < env.size)
    np.maximum.at(env, i[ok], a[ok])
    env[np.isinf(env)] = np.nan
    return env


def _loop(measure: Measure, f: np.ndarray, t: np.ndarray, turn: float, f_min: float,
          f_max: float) -> Loop | None:  # fmt: skip
    """The widest interval where the sweeps differ by more than JUMP_LEVEL of the larger."""
    edges = np.linspace(f_min, f_max, N_BINS + 1)
    up, a = t <= turn, measure.values
    eu, ed = _speed_envelope(f[up], a[up], edges), _speed_envelope(f[~up], a[~up], edges)
    diff = np.abs(ed - eu)
    with np.errstate(invalid="ignore"):
        apart = diff > JUMP_LEVEL * np.fmax(eu, ed)
    best = None
    need = max(2, math.ceil(LOOP_WIDTH * N_BINS))
    for lo, hi in _runs(apart):
        if hi - lo >= need and (best is None or hi - lo > best[1] - best[0]):
            best = (lo, hi)
    if best is None:
        return None
    lo, hi = best
    return Loop(float(edges[lo]), float(edges[hi]), float(np.nanmax(diff[lo:hi])), measure.name)


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, stop) of the runs of True."""
    d = np.diff(np.concatenate(([0], mask.astype(np.int8), [0])))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1), strict=True))


def _verdict(jumps: list[Jump], loop: Loop | None,
             known: dict[str, Measure]) -> tuple[float | None, float | None, str]:  # fmt: skip
    """Jump up and down (Hz) and the sentence that says what was found."""
    ups = [j for j in jumps if j.direction == "up"]
    up = ups[0] if ups else None
    downs = [j for j in jumps if j.direction == "down" and (up is None or j.t > up.t)]
    down = downs[0] if downs else None
    said = [f"jump {j.direction} at {j.f_hz:.1f} Hz on the {j.sweep} "
            f"({known[j.measure].change(j.before, j.after)})"
            for j in (up, down) if j is not None]  # fmt: skip
    if loop is not None:
        said.append(f"the sweeps differ by up to {known[loop.measure].amount(loop.difference)} "
                    f"over {loop.f_low:.1f}-{loop.f_high:.1f} Hz (hysteresis)")  # fmt: skip
    if not said:
        what = "disk" if all(m.dim is None for m in known.values()) else "station and disk"
        said.append(f"no jump: the {what} "
                    "envelope changed continuously and the run-up and run-down agree")  # fmt: skip
    return (None if up is None else up.f_hz, None if down is None else down.f_hz,
            "; ".join(said))  # fmt: skip


def _judge(out: Hysteresis, f_min: float, f_max: float) -> str:
    """Every measure's jumps and loop into ``out``; the verdict's sentence."""
    f, t, ms = measures(out.run)
    out.by_measure = {m.name: (_jumps(m, f, t, out.turn), _loop(m, f, t, out.turn, f_min, f_max))
                      for m in ms}  # fmt: skip
    out.jumps = sorted((j for js, _ in out.by_measure.values() for j in js), key=lambda j: j.t)
    loops = [lp for _, lp in out.by_measure.values() if lp is not None]
    out.loop = max(loops, key=lambda lp: lp.f_high - lp.f_low, default=None)
    f_up, f_down, verdict = _verdict(out.jumps, out.loop, {m.name: m for m in ms})
    out.simulated = (f_up, f_down)
    return verdict


def _first_loss(branch: Branch | None):
    if branch is None:
        return None
    for b in branch.bifurcations:
        i = b.index
        if i + 1 < len(branch.points) and branch.points[i].stable != branch.points[i + 1].stable:
            return b
    return None


def default_range(rotor: Dimensional) -> tuple[float, float]:
    """(f_min, f_max) in Hz around the loop: from 0.85 x the balanced onset to 1.1 x the first
    loss of stability of the forced orbit (or of the onset, whichever is higher).

    Raises
    ------
    ValueError
        If the balanced rotor is stable over omega_bar 0.5..10.
    KeyboardInterrupt
        If Ctrl-C stopped the continuation of the forced orbit.
    """
    st = balanced_stability(rotor, 0.5, 10.0, n=60)
    if st.omega is None:
        raise ValueError("the balanced rotor is stable over omega_bar 0.5..10: give f_min, f_max")
    top = st.omega
    forced = continue_periodic(rotor, 0.9 * st.omega, 3.0 * st.omega)
    if forced.status == "interrupted":  # Ctrl-C: no range from a partial branch
        raise KeyboardInterrupt
    first = _first_loss(forced)
    if first is not None:
        top = max(top, first.omega)
    return float(rotor.hz(0.85 * st.omega)), float(rotor.hz(1.1 * top))


def hysteresis(
    rotor: Dimensional,
    f_min: float,
    f_max: float,
    rate: float = 5.0,
    *,
    hold: float = 2.0,
    rtol: float = 1e-6,
    branches: bool | None = None,
    progress=None,
    label: str | None = None,
    stage=None,
    imbalances=None,
    gravity: str | None = None,
    reduction=None,
) -> Hysteresis:
    """Run up from f_min to f_max, hold, run down; predicted and simulated jump speeds.

    Ctrl-C (KeyboardInterrupt) stops the run or the continuations and returns what was
    computed, with status "interrupted"; the stages after it are not started.

    A finite-element rotor (:class:`~liquidrotor.structure.Structure` with film stations) runs
    through its own run-up engine (:func:`~liquidrotor.analyses.structure_runup.runup_structure`)
    on the same profile; the jumps are judged on every film station's eccentricity and every
    disk's radius (``by_measure``), and the simulated jumps are the first of them (see the
    module). With ``branches=True`` its forced orbit (the run's imbalances, gravity and
    reduction) and balanced whirl cycle are continued in Hz as the paper's rotor's are in
    omega_bar (see the module); the default is False there: on a small two-bearing rotor the
    whirl cycle's continuation to its fold and the wall took ~70 s, 6 to 20 times the run.

    Parameters
    ----------
    rotor : Dimensional, Structure or ReducedModel
        The rotor variant to simulate (SI units), or a finite-element rotor (a
        :class:`~liquidrotor.structure.ReducedModel` runs its structure on that reduction).
    f_min, f_max : float
        Speed range in Hz (0 < f_min < f_max).
    rate : float
        Ramp rate in Hz/s, up and down.
    hold : float
        Seconds at f_max between the ramps (lets the whirl settle).
    rtol : float
        Run-up tolerance.
    branches : bool, optional
        Continue the forced orbit and the whirl cycle for the predictions and the figure
        (default True for the paper's rotor, False for a structure: its whirl cycle costs
        far more than its run).
    progress : callable, optional
        ``progress(t, f_hz)`` of :func:`liquidrotor.runup`.
    label : str, optional
        The run's variant label (default the rotor's).
    stage : callable, optional
        ``stage(what)`` as each continuation starts (``what`` says which and over which range).
    imbalances : sequence of Imbalance, optional
        A structure's imbalances (default its disks' own).
    gravity : {"across", "along", "off"}, optional
        A structure's gravity (default the structure's own).
    reduction : ReducedModel or mapping, optional
        Run a structure on a Craig-Bampton reduction (as :func:`liquidrotor.runup`).

    Returns
    -------
    Hysteresis

    Raises
    ------
    ParameterError
        For a speed range, rate, hold or tolerance that is not a finite number in range
        (quantities in Hz, rpm, Hz/s, s are converted); for no film station on a structure,
        a structure's options given for the paper's rotor, or both a ReducedModel and a
        reduction.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> rotor = presets.paper().variant("empty")
    >>> h = hysteresis(rotor, 400.0, 405.0, rate=10.0, hold=0.1, branches=False)
    >>> h.status, h.jump_up is None
    ('completed', True)
    """
    from ..structure import ReducedModel

    if isinstance(rotor, ReducedModel):  # its structure, run on it
        if reduction is not None:
            raise ParameterError("reduction: the rotor is already a ReducedModel; give one "
                                 "or the other")  # fmt: skip
        rotor, reduction = rotor.structure, rotor
    structure = _is_structure(rotor)
    f_min, f_max, rate, hold, rtol = _checked(f_min, f_max, rate, hold, rtol)
    if branches is None:
        branches = not structure
    if not isinstance(branches, bool):
        raise ParameterError(f"branches must be True or False, got {branches!r}")
    given = _run_options(rotor, structure, dict(imbalances=imbalances, gravity=gravity,
                                                reduction=reduction))  # fmt: skip
    t1 = (f_max - f_min) / rate
    prof = SpeedProfile.piecewise_linear([0, t1, t1 + hold, 2 * t1 + hold],
                                         [f_min, f_max, f_max, f_min])  # fmt: skip
    ds = runup(rotor, t_end=2 * t1 + hold, profile=prof, rtol=rtol, fs_out=64.0,
               progress=progress, label=label, **given)  # fmt: skip
    out = Hysteresis(rotor, ds, t1 + 0.5 * hold, None, None, (None, None), (None, None),
                     float(rate), ds.attrs["status"], ds.attrs["message"])  # fmt: skip
    verdict = _judge(out, f_min, f_max)
    if branches and out.status != "interrupted":
        try:
            _predict(out, f_min, f_max, stage, given if structure else None)
        except KeyboardInterrupt:
            out.status = "interrupted"
        if out.status == "interrupted":
            out.message = f"{out.message}; interrupted in the continuations, what was computed kept"
    elif branches:
        out.message = f"{out.message}; the branches were not continued"
    out.message = f"{out.message}; {verdict} ({CRITERION})"
    _add_notes(out, structure)
    return out


def _checked(f_min, f_max, rate, hold, rtol) -> tuple[float, ...]:
    """The run's speeds (Hz), rate (Hz/s), hold (s) and rtol, checked; quantities converted."""
    f_min, f_max = (check_scalar(speed_to_hz(f, n) if is_quantity(f) else f, n, lo=0.0,
                                 lo_open=True, unit="Hz")
                    for n, f in (("f_min", f_min), ("f_max", f_max)))  # fmt: skip
    if not f_min < f_max:
        raise ParameterError(f"need f_min < f_max, got f_min={f_min!r}, f_max={f_max!r}")
    rate = check_scalar(rate_to_hz_s(rate) if is_quantity(rate) else rate, "rate", lo=0.0,
                        lo_open=True, unit="Hz/s")  # fmt: skip
    hold = check_scalar(hold, "hold", lo=0.0, unit="s")
    rtol = check_scalar(rtol, "rtol", lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    return f_min, f_max, rate, hold, rtol


def _run_options(rotor, structure: bool, structure_kw: dict) -> dict:
    """The run-up's options: a structure's imbalances (default its disks') and gravity
    (default its own); none of them for the paper's rotor (no orbit snapshots)."""
    from ..structure import disk_imbalances

    given = {k: v for k, v in structure_kw.items() if v is not None}
    if given and not structure:
        raise ParameterError(f"{', '.join(given)}: options of a finite-element rotor's run, "
                             "not of the paper's rotor")  # fmt: skip
    if not structure:
        return {"snapshots": ()}
    imb = given.get("imbalances")
    given.update(imbalances=disk_imbalances(rotor) if imb is None else imb,
                 gravity=given.get("gravity", rotor.gravity))  # fmt: skip
    return given


def _add_notes(out: Hysteresis, structure: bool) -> None:
    """What a reader should know about the jumps: a run-down far from the fold, a jump up that
    came late, no jump up at all."""
    f_up, f_down = out.simulated
    pred_down = out.predicted[1]
    if pred_down is not None and f_down is not None and abs(f_down - pred_down) > 0.05 * pred_down:
        out.notes.append(
            f"the run-down left the whirl at {f_down:.1f} Hz, not near the balanced whirl's fold "
            f"({pred_down:.1f} Hz): the imbalance changes the loop (the forced orbit captures "
            "or quenches the whirl); the fold prediction holds for a light imbalance"
        )
    late = [j for j in out.jumps[:1] if j.direction == "up" and j.sweep == "run-down"]
    if late:
        out.notes.append(f"the jump up came on the run-down ({late[0].f_hz:.1f} Hz): the growth "
                         "of the whirl outlasted the run-up and the hold (a lower rate or a "
                         "longer hold moves it onto the run-up)")  # fmt: skip
    if f_up is None:
        out.notes.append("no jump up in the simulated range (the "
                         f"{'envelopes' if structure else 'disk envelope'} changed "
                         "continuously)")  # fmt: skip


def _first(jumps: list[Jump], direction: str) -> float:
    """The speed of the first jump in a direction (NaN if none), Hz."""
    return next((j.f_hz for j in jumps if j.direction == direction), math.nan)


def _is_structure(rotor) -> bool:
    from ..structure import Structure

    return isinstance(rotor, Structure)


class _Axis(NamedTuple):
    """How the continuations of a rotor take and give speeds, and its own options for them."""

    param: Callable[[float], float]  # Hz -> the continuation's speed (omega_bar or Hz)
    hz: Callable[[float], float]  # the continuation's speed -> Hz
    onset: Callable[[float, float], tuple]  # (Hopf speed, criticality) over a range of param
    forced: dict  # options of continue_periodic
    whirl: dict  # options of continue_whirl_cycle


def _axis(rotor, run_kw: dict | None) -> _Axis:
    """The paper's rotor continues in omega_bar; a structure in Hz with its run's imbalances,
    gravity and reduction."""
    if run_kw is None:
        def onset(lo, hi):
            st = balanced_stability(rotor, lo, hi, n=60)
            return st.omega, st.criticality

        return _Axis(rotor.omega_bar, lambda w: float(rotor.hz(w)), onset, {}, {})
    from .structure_stability import structure_balanced_stability

    gravity, reduction = run_kw["gravity"], run_kw.get("reduction")

    def onset_hz(lo, hi):  # this rotor's full model, the run's gravity; speeds rad/s
        st = structure_balanced_stability(rotor, 2 * math.pi * lo, 2 * math.pi * hi, n=60,
                                          gravity=gravity)  # fmt: skip
        return st.onset_hz, st.criticality

    whirl = dict(gravity=gravity, reduction=reduction)
    return _Axis(float, float, onset_hz, dict(whirl, imbalances=list(run_kw["imbalances"])),
                 whirl)  # fmt: skip


def _predict(out: Hysteresis, f_lo: float, f_hi: float, stage=None,
             run_kw: dict | None = None) -> None:  # fmt: skip
    """The forced orbit's first loss of stability and the whirl cycle's fold (Hz).

    ``run_kw`` holds a structure's run options (None on the paper's rotor). A continuation
    that Ctrl-C stopped keeps its points and sets ``out.status`` to "interrupted"; the stages
    after it are not started (KeyboardInterrupt elsewhere propagates).
    """
    rotor = out.rotor
    ax = _axis(rotor, run_kw)
    w_lo, w_hi = ax.param(f_lo), ax.param(f_hi)
    span = f"{ax.hz(w_lo):.1f}-{ax.hz(w_hi):.1f} Hz"
    if stage is not None:
        stage(f"continuing the forced orbit (imbalance) over {span}")
    out.forced = continue_periodic(rotor, w_lo, w_hi, **ax.forced)
    first = _first_loss(out.forced)
    pred_up = None if first is None else ax.hz(first.omega)
    out.predicted = (pred_up, None)
    if out.forced.status == "interrupted":
        out.status = "interrupted"
        return
    pred_down = None
    if stage is not None:
        stage(f"continuing the whirl cycle (balanced) over {span}")
    w_hopf, criticality = ax.onset(0.5 * w_lo, 2.0 * w_hi)
    try:
        out.whirl = continue_whirl_cycle(rotor, w_lo, w_hi, omega_hopf=w_hopf, **ax.whirl)
    except (ShootingError, ValueError) as exc:
        out.notes.append(f"no whirl cycle: {exc}")
    if out.whirl is not None and out.whirl.status == "interrupted":
        out.status = "interrupted"
    if out.whirl is not None:
        folds = [b for b in out.whirl.bifurcations if b.kind == "LP"]
        if folds:
            pred_down = ax.hz(min(b.omega for b in folds))
        elif criticality == "supercritical":
            pred_down = ax.hz(w_hopf)
    out.predicted = (pred_up, pred_down)
