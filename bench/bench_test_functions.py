"""Benchmark: the cost of one monodromy and of one test-function evaluation against the states.

1. Test functions, per evaluation on a monodromy M with n states (8 ... 320), median of 5:
   the new multiplier-based LP, PD and NS tests (:mod:`liquidrotor.continuation.kinds`:
   sgn(det) min |.|, from the eigenvalues of M) with and without the eigenvalues themselves
   (a branch point carries them already: ``BranchPoint.multipliers``), against the old tests
   det(M - I), det(M + I) and det(M (.) M - I) with the n(n-1)/2-dimensional bialternate
   product. The old NS test is run up to ``--old-max`` states (its matrix has n^2 (n-1)^2 / 4
   entries: 8 GB at 190 states, and its cost grows like n^6); the ratio old / new is printed
   where both ran. Also |det(M - I)| and |psi_LP| of a damped chain, which show the underflow.
2. One monodromy (RK4 flow and its variational equations over one period, 256 steps, the
   compiled kernel of :mod:`liquidrotor.continuation.flow`) of the forced chain of Duffing
   oscillators of ``bench/chain.py`` against its states (8 ... 128), median of 3.

M of part 1 is the monodromy of that chain where it can be computed quickly (n <= 64), above
that a random matrix with the same spectral radius (the test functions' cost does not depend
on the entries).

Run:  python bench/bench_test_functions.py [--old-max 64] [--flow-max 128]
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from types import SimpleNamespace

sys.path.insert(0, str(Path(__file__).resolve().parent))
# one BLAS thread: on a shared, loaded machine threaded LAPACK calls thrash (12 s for the
# eigenvalues of a 128 x 128 matrix); set before numpy loads its BLAS
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from bench_continuation import median_time  # noqa: E402
from chain import chain_problem  # noqa: E402
from liquidrotor.continuation import LP, NS, PD, bialternate  # noqa: E402
from liquidrotor.continuation.shooting import shooting_residual  # noqa: E402

STATES = (8, 16, 32, 64, 128, 256, 320)


def monodromy(n: int, nsteps: int = 256) -> np.ndarray:
    prob = chain_problem(n // 2)
    return shooting_residual(prob, np.zeros((1, n)), 1.0, nsteps, True)[1][0]


def old_tests(M: np.ndarray, with_ns: bool):
    eye = np.eye(M.shape[0])
    out = [np.linalg.det(M - eye), np.linalg.det(M + eye)]
    if with_ns:
        B = bialternate(M)
        out.append(np.linalg.det(B - np.eye(B.shape[0])))
    return out


def new_tests(point):
    return [LP.test(point), PD.test(point), NS.test(point)]


def bench_tests(old_max: int) -> None:
    print("test functions per evaluation (LP + PD + NS), median of 5  [ms]")
    print(f"{'n':>5} {'new, mu given':>14} {'new + eigvals':>14} {'old LP+PD':>10} "
          f"{'old LP+PD+NS':>13} {'old/new':>8} {'|det(M-I)|':>11} {'|psi_LP|':>9}")  # fmt: skip
    rng = np.random.default_rng(1)
    for n in STATES:
        if n <= 64:
            M = monodromy(n)
        else:
            M = rng.normal(size=(n, n))
            M *= 0.95 / np.abs(np.linalg.eigvals(M)).max()
        mu = np.linalg.eigvals(M)
        given = SimpleNamespace(monodromy=M, multipliers=mu)
        t_given = median_time(lambda g=given: new_tests(g), 5)
        t_eig = median_time(lambda m=M: new_tests(SimpleNamespace(monodromy=m)), 5)
        t_old2 = median_time(lambda m=M: old_tests(m, False), 5)
        if n <= old_max:
            t_old3 = median_time(lambda m=M: old_tests(m, True), 5)
            old3, ratio = f"{1e3 * t_old3:13.3f}", f"{t_old3 / t_eig:8.0f}"
        else:
            old3, ratio = f"{'-':>13}", f"{'-':>8}"
        det = abs(np.linalg.det(M - np.eye(n)))
        print(f"{n:5d} {1e3 * t_given:14.3f} {1e3 * t_eig:14.3f} {1e3 * t_old2:10.3f} {old3} "
              f"{ratio} {det:11.2e} {abs(LP.test(given)):9.2e}")  # fmt: skip


def bench_flow(flow_max: int) -> None:
    print("\none monodromy (RK4 + variational equations, 256 steps), median of 3  [ms]")
    monodromy(8)  # compile
    prev = None
    for n in (8, 16, 32, 64, 128, 256):
        if n > flow_max:
            break
        t = median_time(lambda n=n: monodromy(n), 3)
        grow = "" if prev is None else f"  x{t / prev:.1f} per doubling"
        print(f"{n:5d} {1e3 * t:12.1f}{grow}")
        prev = t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old-max", type=int, default=64, help="largest n of the old NS test")
    ap.add_argument("--flow-max", type=int, default=128, help="largest n of the monodromy")
    a = ap.parse_args()
    bench_tests(a.old_max)
    bench_flow(a.flow_max)


if __name__ == "__main__":
    main()
