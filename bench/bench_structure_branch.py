"""Periodic orbits of finite-element rotors: cost against the number of states, and a branch
of a ~20-state reduced model against the Laval rotor's branch in the same run.

1. one monodromy (the RK4 flow over a period with its variational equations) and one
   evaluation of the LP/PD/NS test functions from its multipliers, for reduced models of
   8..64 states (medians of 3, per RK4 step and per period at the branch's step count);
2. a branch over the same relative speed span of the paper's rotor (8 states) and of a
   two-bearing rotor reduced to 20 states; the ratio of their times (target at most 10), like
   for like: both with the largest step a twentieth of the range (the structure's default; the
   Laval rotor's default steps give it about a quarter of the points, the old figure, printed
   too), whole branches and per point (medians of 3).

Run: ``PYTHONPATH=src python bench/bench_structure_branch.py`` (compiles once first).
"""

from __future__ import annotations

import statistics
import time
from types import SimpleNamespace

import numpy as np

import liquidrotor as lr
from liquidrotor.analyses.structure_periodic import structure_problem
from liquidrotor.continuation.kinds import Fold, NeimarkSacker, PeriodDoubling
from liquidrotor.continuation.shooting import shooting_residual, sorted_multipliers
from liquidrotor.structure import (
    Disk,
    FilmBearingStation,
    Imbalance,
    ShaftElement,
    Structure,
    reduce_structure,
)

B = dict(model=lr.ShortBearing(), R=0.03, B=0.02, C=1e-4, eta=0.02)


def rotor(n_el: int = 12) -> Structure:
    """A two-bearing rotor of n_el shaft elements with a disk at mid-span."""
    nodes = {f"n{i}": 0.8 * i / n_el for i in range(n_el + 1)}
    return Structure(nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.06)
                             for i in range(n_el)],
                     disks=[Disk(f"n{n_el // 2}", m=20.0, Id=0.06, Ip=0.12)],
                     films=[FilmBearingStation("n0", **B),
                            FilmBearingStation(f"n{n_el}", **B)])  # fmt: skip


def reduced(s: Structure, n_modes: int):
    n_el = len(s.positions) - 1
    return reduce_structure(s, ["n0", f"n{n_el // 2}", f"n{n_el}"], n_modes=n_modes,
                            boundary="translations")  # fmt: skip


def median(fn, k: int = 3) -> float:
    ts = []
    for _ in range(k):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def section_states() -> None:
    s = rotor(12)
    kinds = (Fold(), PeriodDoubling(), NeimarkSacker())
    print("states  steps/period  monodromy [s]  per step [us]  test functions [ms]")
    for n_modes in (1, 4, 10, 22):
        prob = structure_problem(reduced(s, n_modes), [Imbalance("n6", 1e-4)],
                                 speeds=(40.0, 40.0))  # fmt: skip
        z = prob.guess(40.0)
        ns = prob.choose_steps(40.0, z)
        shooting_residual(prob, z[None, :], 40.0, ns)  # compile / warm up
        tm = median(lambda p=prob, z=z, ns=ns: shooting_residual(p, z[None, :], 40.0, ns))
        M = shooting_residual(prob, z[None, :], 40.0, ns)[1][0]

        def tests(M=M):
            pt = SimpleNamespace(multipliers=sorted_multipliers(M), monodromy=M)
            for kd in kinds:
                kd.test(pt)

        tt = median(tests)
        print(f"{prob.n:6d}  {ns:12d}  {tm:13.4f}  {1e6 * tm / ns:13.2f}  {1e3 * tt:19.3f}")


def span_options(lo: float, hi: float) -> dict:
    """The structure branch's default steps (a twentieth of the range) for any range."""
    d = (hi - lo) / 20.0
    return dict(ds=min(d / 2, 0.05 * d + 0.05), ds_max=d, ds_min=min(1e-6, d / 4))


def timed_branch(fn, k: int = 3):
    """(median time, the last branch) of k runs."""
    ts, br = [], None
    for _ in range(k):
        t = time.perf_counter()
        br = fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts), br


def section_branch() -> None:
    paper = lr.presets.paper().variant("empty")
    s = rotor(12)
    red = reduced(s, 4)
    imb = [Imbalance("n6", 1e-4)]
    lr.continue_periodic(paper, 2.0, 2.05)  # compile
    lr.continue_periodic(red, 40.0, 40.5, imbalances=imb)
    n_red = structure_problem(red, imb, speeds=(40.0, 48.0)).n
    runs = {
        "Laval 2.0..2.4, its default steps": lambda: lr.continue_periodic(paper, 2.0, 2.4),
        "Laval 2.0..2.4, steps range/20": lambda: lr.continue_periodic(
            paper, 2.0, 2.4, **span_options(2.0, 2.4)),
        f"structure 40..48 Hz ({n_red} states), default (range/20)": lambda: lr.continue_periodic(
            red, 40.0, 48.0, imbalances=imb),
    }  # fmt: skip
    out = {}
    print(
        "branch                                              points  monodr.  steps/period"
        "  median [s]  per point [ms]"
    )
    for name, fn in runs.items():
        t, br = timed_branch(fn)
        out[name] = (t, len(br.points))
        print(f"{name:52s}  {len(br.points):6d}  {br.monodromy_evaluations:7d}  {br.nsteps:12d}"
              f"  {t:10.3f}  {1e3 * t / len(br.points):14.1f}")  # fmt: skip
    (t0, _), (tl, nl), (ts, ns) = out.values()
    print(f"old figure (whole branches, unequal resolution): {ts / t0:.1f}x")
    print(
        f"like for like (both steps range/20): whole branch {ts / tl:.1f}x, "
        f"per point {(ts / ns) / (tl / nl):.1f}x (target at most 10)"
    )


if __name__ == "__main__":
    np.set_printoptions(precision=4)
    section_states()
    section_branch()
