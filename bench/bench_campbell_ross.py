"""Benchmark: the Campbell diagram of ROSS's compressor example, here and in ROSS, same run.

* The compressor (tests/data/ross_compressor_example.toml: 91 shaft elements, 56 nodes, 224
  lateral degrees of freedom, 14 bearing and seal tables) read with ``liquidrotor.read_ross``;
  its Campbell diagram over 50 speeds across the bearing tables (418.9 .. 1151.9 rad/s) with
  all lateral modes below twice the top speed, by ``liquidrotor.structure.campbell`` (cold
  first call, then the median of 3), and by ROSS's ``Rotor.run_campbell`` on the same file with
  as many frequencies (plus the torsional and axial ones in range); target: at least 10x
  faster than ROSS's repeats (ours timed before and after ROSS; the slower counts).
  The count k is taken at the top speed. Our lines are the lowest k modes of the first speed,
  tracked by Newton's method between full solutions, plus a line for each mode born inside
  the range (the four heavily damped seal modes that turn oscillatory at ~600 rad/s); ROSS
  is asked for as many frequencies as we draw lines, plus two (its torsional and axial
  modes in range). ROSS's lines are its lowest modes at each speed.
* The modes at one speed (8000 rpm; median of 7): target at most 50 ms.
* The cost growth with the number of elements: a uniform shaft on two bearings refined from 10
  to 200 elements, all modes at one speed (dense), and the lowest 8 (sparse), with the fitted
  exponents of the time.

ROSS caches: ``Rotor.run_modal`` is wrapped in ``methodtools.lru_cache``, so a second
``run_campbell`` on the same speeds only reads the cache (0.28 s against 38 s for the first
call, measured). The cache is per rotor object: ``rotor.run_modal.cache_clear()`` empties it;
the class attribute ``ross.Rotor.run_modal.cache_clear`` exists too but empties another cache
and leaves the rotor's (checked below: a repeated ``run_modal`` after it takes microseconds).
So every timed repeat of ROSS is preceded by ``rotor.run_modal.cache_clear()``, the script
checks that it exists and that it works, and the cold first call (imports, first-use costs)
is printed beside the median of the cleared repeats, which is the figure compared.

Threads: our eigen-solutions run on one BLAS thread (faster on this shared 2-core machine,
docs/decisions.md); ROSS runs with ``OPENBLAS_NUM_THREADS`` etc. set to the same count
(``--ross-threads``, default 1), so both get the same cores.

ROSS runs in a subprocess of the Python given with ``--ross-python`` (a separate environment
with ``pip install ross-rotordynamics "plotly<6"``), or in this process's Python when ROSS is
importable here; without either only our figures are printed.

Run:  python bench/bench_campbell_ross.py [--ross-python /path/to/ross/env/bin/python]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
import timeit
from pathlib import Path

import numpy as np

import liquidrotor as lr
from liquidrotor.structure import BearingElement, ShaftElement, Structure, campbell, modes

FILE = Path(__file__).resolve().parents[1] / "tests" / "data" / "ross_compressor_example.toml"
SPEEDS = np.linspace(418.87902047863906, 1151.9173063162575, 50)  # rad/s: the tables' range

ROSS_SCRIPT = """
import json, statistics, sys, time, warnings
warnings.filterwarnings("ignore")
import numpy as np, ross
rotor = ross.Rotor.load(sys.argv[1])
speeds = np.array(json.loads(sys.argv[2]))
k, repeats = int(sys.argv[3]), int(sys.argv[4])
clear = getattr(rotor.run_modal, "cache_clear", None)
if clear is None:
    raise SystemExit("ROSS's run_modal has no cache_clear: the repeats would not be cold")
w_one = 837.75804096
times = []
for _ in range(1 + repeats):  # the first call is cold (imports, first use)
    clear()
    t0 = time.perf_counter()
    rotor.run_campbell(speeds, frequencies=k)
    times.append(time.perf_counter() - t0)
    if len(times) == 1:  # does cache_clear clear? a hit, then a call after clearing
        rotor.run_modal(w_one, num_modes=2 * k)
        t0 = time.perf_counter()
        rotor.run_modal(w_one, num_modes=2 * k)
        hit = time.perf_counter() - t0
        clear()
        t0 = time.perf_counter()
        rotor.run_modal(w_one, num_modes=2 * k)
        miss = time.perf_counter() - t0
        if not miss > 10 * hit:
            raise SystemExit(f"cache_clear did not clear: {miss:.3g} s after, {hit:.3g} s hit")
modal = []
for i in range(repeats):
    clear()
    t0 = time.perf_counter()
    rotor.run_modal(w_one, num_modes=2 * k)
    modal.append(time.perf_counter() - t0)
print(json.dumps({"cold": times[0], "campbell": statistics.median(times[1:]),
                  "repeats": times[1:], "modal": statistics.median(modal), "hit": hit,
                  "version": ross.__version__}))
"""

_THREAD_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def median_time(fn, repeats: int) -> float:
    return statistics.median(timeit.repeat(fn, number=1, repeat=repeats))


def ross_times(ross_python: str | None, k: int, repeats: int, threads: int) -> dict | None:
    """ROSS's run_campbell (cold, then the median of cache-cleared repeats) and run_modal."""
    args = [str(FILE), json.dumps(SPEEDS.tolist()), str(k), str(repeats)]
    if ross_python is None:
        try:
            import ross  # noqa: F401
        except ImportError:
            return None
        ross_python = sys.executable
    env = {**os.environ, **{v: str(threads) for v in _THREAD_VARS}}
    res = subprocess.run([ross_python, "-c", ROSS_SCRIPT, *args], capture_output=True,
                         text=True, timeout=7200, env=env)  # fmt: skip
    if res.returncode:
        raise SystemExit(f"ROSS failed: {res.stdout[-400:]}{res.stderr[-400:]}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def uniform(n_el: int) -> Structure:
    nodes = {f"n{i}": 1.5 * i / n_el for i in range(n_el + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(n_el)]
    return Structure(nodes, shaft, bearings=[BearingElement("n0", kxx=1e6, cxx=100.0),
                                             BearingElement(f"n{n_el}", kxx=1e6, cxx=100.0)])


def ours_fresh(k: int, repeats: int) -> float:
    """Median time of our Campbell diagram on a rotor just read (no cached interpolants)."""
    times = []
    for _ in range(repeats):
        f = lr.read_ross(FILE)
        t0 = time.perf_counter()
        campbell(f, SPEEDS, n_modes=k)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ross-python", help="a Python with ROSS installed (run in a subprocess)")
    ap.add_argument("--ross-threads", type=int, default=1, help="BLAS threads of ROSS (1)")
    ap.add_argument("--repeats", type=int, default=3, help="timed repeats after the cold call")
    a = ap.parse_args()

    s = lr.read_ross(FILE)
    top = SPEEDS[-1]
    m_top = modes(s, top)
    k = int(np.sum(m_top.omega_d < 2.0 * top))
    t0 = time.perf_counter()
    cd = campbell(s, SPEEDS, n_modes=k)  # the first call in this process (imports, first use)
    t_cold = time.perf_counter() - t0
    lines = cd.eigenvalues.shape[1]
    t_ours = ours_fresh(k, a.repeats)
    t_warm = median_time(lambda: campbell(s, SPEEDS, n_modes=k), a.repeats)
    t_modes = median_time(lambda: modes(s, 837.75804096), 7)
    t_modes_k = median_time(lambda: modes(s, 837.75804096, n_modes=k), 7)
    print(f"compressor: {s.n_dof} dof, {len(s.shaft)} shaft elements, {len(s.bearings)} "
          f"bearing/seal tables; {k} lateral modes below 2 x {top:.1f} rad/s at the top speed "
          f"({lines} lines: {lines - k} born inside the range)")  # fmt: skip
    print(f"campbell, 50 speeds, {k} modes (ours): cold {t_cold:.3f} s; median of {a.repeats} "
          f"on a freshly read rotor {t_ours:.3f} s, on the same rotor {t_warm:.3f} s")
    print(f"modes at 8000 rpm, all {s.n_dof} pairs (dense, median of 7): {1e3 * t_modes:7.1f} ms")
    print(f"modes at 8000 rpm, lowest {k} (auto: sparse, median of 7):   {1e3 * t_modes_k:7.1f} ms"
          " (target <= 50 ms)")
    r = ross_times(a.ross_python, lines + 2, a.repeats, a.ross_threads)
    if r is None:
        print("ROSS: not importable and no --ross-python given: no side-by-side figure")
    else:
        rep = ", ".join(f"{t:.2f}" for t in r["repeats"])
        print(f"ROSS {r['version']} run_campbell, 50 speeds, {lines + 2} frequencies, "
              f"{a.ross_threads} BLAS thread(s): cold {r['cold']:.3f} s; cache cleared before "
              f"each repeat: median {r['campbell']:.3f} s ({rep})")  # fmt: skip
        print(f"ROSS run_modal at 8000 rpm, cache cleared (median of {a.repeats}): "
              f"{1e3 * r['modal']:.1f} ms (a cache hit: {1e6 * r['hit']:.0f} us)")
        t_after = ours_fresh(k, a.repeats)  # the load may have changed while ROSS ran
        slow = max(t_ours, t_after)
        print(f"ours again after ROSS (median of {a.repeats}, fresh rotor): {t_after:.3f} s")
        print(f"ratio ROSS / ours (Campbell, medians, fresh rotor, the slower of ours before and "
              f"after): {r['campbell'] / slow:.1f}x (target >= 10x); cold calls "
              f"{r['cold'] / t_cold:.1f}x")  # fmt: skip

    print("cost growth, uniform shaft on two bearings, at one speed (median of 3):")
    ns, ts, tk = [], [], []
    for n_el in (10, 20, 50, 100, 150, 200):
        u = uniform(n_el)
        modes(u, 100.0)
        t = median_time(lambda u=u: modes(u, 100.0), 3)
        t8 = median_time(lambda u=u: modes(u, 100.0, n_modes=8, method="sparse"), 3)
        ns.append(u.n_dof)
        ts.append(t)
        tk.append(t8)
        print(f"  {n_el:4d} elements, {u.n_dof:4d} dof: all modes (dense) {1e3 * t:8.1f} ms, "
              f"lowest 8 (sparse) {1e3 * t8:7.1f} ms")
    p = np.polyfit(np.log(ns[2:]), np.log(ts[2:]), 1)[0]
    q = np.polyfit(np.log(ns[2:]), np.log(tk[2:]), 1)[0]
    print(f"  time ~ dof^{p:.2f} (dense, all) and dof^{q:.2f} (sparse, 8) from 50 to 200 elements")


if __name__ == "__main__":
    main()
