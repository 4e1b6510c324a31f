"""Periodic orbits of finite-element rotors: cost against the number of states, and a branch
of a ~20-state reduced model against the Laval rotor's branch in the same run.

1. one monodromy (the RK4 flow over a period with its variational equations) and one
   evaluation of the LP/PD/NS test functions from its multipliers, for reduced models of
   8..64 states (medians of 3, per RK4 step and per period at the branch's step count);
2. a branch over the same relative speed span of the paper's rotor (8 states) and of a
   two-bearing rotor reduced to ~20 states; the ratio of their times (target at most 10).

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


def section_branch() -> None:
    paper = lr.presets.paper().variant("empty")
    s = rotor(12)
    red = reduced(s, 4)
    imb = [Imbalance("n6", 1e-4)]
    lr.continue_periodic(paper, 2.0, 2.05)  # compile
    lr.continue_periodic(red, 40.0, 40.5, imbalances=imb)
    tp = median(lambda: lr.continue_periodic(paper, 2.0, 2.4), 3)
    n_red = structure_problem(red, imb, speeds=(40.0, 48.0)).n
    ts = median(lambda: lr.continue_periodic(red, 40.0, 48.0, imbalances=imb), 3)
    print(f"Laval rotor branch omega_bar 2.0..2.4 (8 states): median {tp:.3f} s")
    print(f"reduced rotor branch 40..48 Hz ({n_red} states): median {ts:.3f} s")
    print(f"ratio {ts / tp:.2f} (target at most 10)")


if __name__ == "__main__":
    np.set_printoptions(precision=4)
    section_states()
    section_branch()
