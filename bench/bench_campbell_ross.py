"""Benchmark: the Campbell diagram of ROSS's compressor example, here and in ROSS, same run.

* The compressor (tests/data/ross_compressor_example.toml: 91 shaft elements, 56 nodes, 224
  lateral degrees of freedom, 14 bearing and seal tables) read with ``liquidrotor.read_ross``;
  its Campbell diagram over 50 speeds across the bearing tables (418.9 .. 1151.9 rad/s) with
  all lateral modes below twice the top speed, by ``liquidrotor.structure.campbell`` (median of
  3), and by ROSS's ``Rotor.run_campbell`` on the same file with as many frequencies (plus the
  torsional and axial ones in range); target: at least 10x faster.
* The modes at one speed (8000 rpm; median of 7): target at most 50 ms.
* The cost growth with the number of elements: a uniform shaft on two bearings refined from 10
  to 200 elements, all modes at one speed (dense), with the fitted exponent of the time.

ROSS runs in this process when it is importable, or in a subprocess of the Python given with
``--ross-python`` (a separate environment with ``pip install ross-rotordynamics "plotly<6"``);
without either only our figures are printed.

Run:  python bench/bench_campbell_ross.py [--ross-python /path/to/ross/env/bin/python]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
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
k = int(sys.argv[3])
times = []
for _ in range(3):
    t0 = time.perf_counter()
    rotor.run_campbell(speeds, frequencies=k)
    times.append(time.perf_counter() - t0)
t0 = time.perf_counter()
rotor.run_modal(837.75804096, num_modes=2 * k)
print(json.dumps({"campbell": statistics.median(times), "modal": time.perf_counter() - t0,
                  "version": ross.__version__}))
"""


def median_time(fn, repeats: int) -> float:
    return statistics.median(timeit.repeat(fn, number=1, repeat=repeats))


def ross_times(ross_python: str | None, k: int) -> dict | None:
    """ROSS's run_campbell (median of 3) and one run_modal, in-process or in a subprocess."""
    args = [str(FILE), json.dumps(SPEEDS.tolist()), str(k)]
    try:
        import ross  # noqa: F401
    except ImportError:
        if ross_python is None:
            return None
        res = subprocess.run([ross_python, "-c", ROSS_SCRIPT, *args], capture_output=True,
                             text=True, timeout=3600, check=True)  # fmt: skip
        return json.loads(res.stdout.strip().splitlines()[-1])
    import sys

    saved = sys.argv
    try:
        sys.argv = ["ross", *args]
        out: dict = {}
        import contextlib
        import io

        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            exec(ROSS_SCRIPT, {})  # our own script, as the subprocess runs it
        out = json.loads(buf.getvalue().strip().splitlines()[-1])
        return out
    finally:
        sys.argv = saved


def uniform(n_el: int) -> Structure:
    nodes = {f"n{i}": 1.5 * i / n_el for i in range(n_el + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(n_el)]
    return Structure(nodes, shaft, bearings=[BearingElement("n0", kxx=1e6, cxx=100.0),
                                             BearingElement(f"n{n_el}", kxx=1e6, cxx=100.0)])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ross-python", help="a Python with ROSS installed (run in a subprocess)")
    a = ap.parse_args()

    s = lr.read_ross(FILE)
    top = SPEEDS[-1]
    m_top = modes(s, top)
    k = int(np.sum(m_top.omega_d < 2.0 * top))
    campbell(s, SPEEDS[:3], n_modes=k)  # warm-up (imports, caches)
    t_ours = median_time(lambda: campbell(s, SPEEDS, n_modes=k), 3)
    t_modes = median_time(lambda: modes(s, 837.75804096), 7)
    t_modes_k = median_time(lambda: modes(s, 837.75804096, n_modes=k), 7)
    print(f"compressor: {s.n_dof} dof, {len(s.shaft)} shaft elements, {len(s.bearings)} "
          f"bearing/seal tables; {k} lateral modes below 2 x {top:.1f} rad/s")
    print(f"campbell, 50 speeds, {k} modes (ours, median of 3): {t_ours:8.3f} s")
    print(f"modes at 8000 rpm, all {s.n_dof} pairs (dense, median of 7): {1e3 * t_modes:7.1f} ms")
    print(f"modes at 8000 rpm, lowest {k} (auto, median of 7):           {1e3 * t_modes_k:7.1f} ms")
    r = ross_times(a.ross_python, k + 2)
    if r is None:
        print("ROSS: not importable and no --ross-python given: no side-by-side figure")
    else:
        print(f"ROSS {r['version']} run_campbell, 50 speeds, {k + 2} frequencies (median of 3): "
              f"{r['campbell']:8.3f} s")
        print(f"ROSS run_modal at 8000 rpm: {1e3 * r['modal']:.1f} ms")
        print(f"ratio ROSS / ours (Campbell): {r['campbell'] / t_ours:.1f}x (target >= 10x)")

    print("cost growth, uniform shaft on two bearings, all modes at one speed (median of 3):")
    ns, ts = [], []
    for n_el in (10, 20, 50, 100, 150, 200):
        u = uniform(n_el)
        modes(u, 100.0)
        t = median_time(lambda u=u: modes(u, 100.0), 3)
        ns.append(u.n_dof)
        ts.append(t)
        print(f"  {n_el:4d} elements, {u.n_dof:4d} dof: {1e3 * t:8.1f} ms")
    p = np.polyfit(np.log(ns[2:]), np.log(ts[2:]), 1)[0]
    print(f"  time ~ dof^{p:.2f} from 50 to 200 elements")


if __name__ == "__main__":
    main()
