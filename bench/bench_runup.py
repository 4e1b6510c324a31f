"""Benchmark: the paper's run-ups, the cost per revolution against named baselines, compile time.

Prints, in one run (medians; the targets of issue 18 beside the figures):

1. the paper's run-up (eq. 19, 10 -> 1410 Hz in 70 s, rtol 1e-6) of the three variants on two
   worker processes as ``liquidrotor runup`` runs them: wall time, status, steps, rejected
   steps, us per revolution; target: the three under 10 s wall on 2 cores; then the same
   with the wall (``ContactBearing`` around the film, issue 15): all three must reach 70 s;
2. a constant-speed segment (empty rotor, 600 Hz from the equilibrium, 0.1 s, oil whirl
   building up; error = max position error against scipy Radau rtol 1e-10) for the compiled
   Rosenbrock integrator against
   - scipy ``solve_ivp(method="LSODA")`` on the same compiled right-hand side and Jacobian
     (called back from Python, how public Python codes run this model),
   - the compiled peer: LSODA from numbalsoda with the right-hand side compiled as a numba
     cfunc (no Python in the loop; set-up: ``apt-get install gfortran`` then
     ``pip install '.[peer]'``; skipped with a note when missing),
   - optionally SUNDIALS CVODE through scikit-sundae (Python callbacks; ``pip install '.[bench]'``),
   each at the loosest rtol of 1e-6 .. 1e-10 that reaches the Rosenbrock run's accuracy, and
   the ratio of the cost per revolution; target >= 40x LSODA;
3. how the cost grows: us/rev against rtol 1e-4 .. 1e-9 (work-precision, both methods) and
   against the simulated revolutions (it must be flat: the cost is linear);
4. the cold compile time: a fresh process with an empty numba cache directory runs the first
   run-up (median of ``--compile-repeats``, default 3); target < 15 s on 2 cores. With
   ``--baseline SRC`` (e.g. ``git archive <rev> src | tar -x -C /tmp/base``, then
   ``--baseline /tmp/base/src``) the ratio to another tree's compile comes from
   :mod:`bench_compile`'s pairs (both trees started together, one per core): the machine's
   speed drifts by 20-50 % within minutes, so runs one after the other cannot compare trees.

Run:  python bench/bench_runup.py [--t-end 70] [--method rodas4] [--skip-full] [--skip-compile]
      [--compile-repeats 3] [--baseline /tmp/base/src]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numba as nb
import numpy as np
from scipy.integrate import solve_ivp

import bench_compile  # the paired cold-compile rounds (a sibling script)
import liquidrotor as lr
from liquidrotor.analyses.runup import initial_state
from liquidrotor.model.kernels import first_order_dimensional

VARIANTS = ("empty", "filled", "equivalent_mass")
F_SEG, T_SEG = 600.0, 0.1
REVS = F_SEG * T_SEG


def full_runup(args):
    name, t_end, method, contact = args
    rotor = lr.presets.paper().variant(name)
    if contact:  # the wall of issue 15 around the paper's film, the README's settings
        rotor = rotor.replace(bearing=lr.ContactBearing(film=rotor.bearing))
    lr.runup(rotor, t_end=0.01, f0=100.0, rate=0.0, method=method)  # compile / load cache
    t0 = time.perf_counter()
    ds = lr.runup(rotor, t_end=t_end, rtol=1e-6, fs_out=1024, method=method)
    a = ds.attrs
    return (name, time.perf_counter() - t0, a["status"], a["steps"], a["rejected_steps"],
            a["revolutions"], a["t_final"])  # fmt: skip


def print_full(t_end: float, method: str, contact: bool = False) -> None:
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(full_runup, [(v, t_end, method, contact) for v in VARIANTS]))
    total = time.perf_counter() - t0
    head = "1b. the same with the wall (ContactBearing defaults)" if contact else "1. paper run-up"
    print(f"\n{head}, 10 Hz + 20 Hz/s * t to t = {t_end:g} s, rtol 1e-6, {method}")
    print(f"{'variant':16s}{'wall [s]':>9s}{'status':>20s}{'steps':>10s}{'rejected':>10s}"
          f"{'t_end':>8s}{'revs':>8s}{'us/rev':>9s}")  # fmt: skip
    for name, wall, status, steps, rej, revs, t in rows:
        print(f"{name:16s}{wall:9.1f}{status:>20s}{steps:10d}{rej:10d}{t:8.2f}{revs:8.0f}"
              f"{wall / revs * 1e6:9.1f}")  # fmt: skip
    if contact:
        reached = sum(r[2] == "completed" for r in rows)
        print(f"   three run-ups through contact: {total:.1f} s wall; {reached} of 3 reach "
              f"t = {t_end:g} s (issue 15: all three)")  # fmt: skip
    else:
        print(f"   three run-ups on 2 worker processes: {total:.1f} s wall (target < 10 s; "
              "started after the workers compiled)")


def segment():
    rotor = lr.presets.paper().variant("empty")
    sys_ = lr.DimensionalSystem(rotor)
    w = 2 * np.pi * F_SEG
    y0 = initial_state(rotor, w)
    n = sys_.n_dof
    scale = np.r_[[rotor.C] * n, [rotor.C * w] * n]

    def fun(t, y):
        return sys_.rhs(t, y, w * t, w, 0.0)

    def jac(t, y):
        return sys_.jac(t, y, w * t, w, 0.0)

    t_eval = np.linspace(0.0, T_SEG, 2001)
    ref = solve_ivp(fun, (0, T_SEG), y0, method="Radau", rtol=1e-10, atol=1e-10 * scale, jac=jac,
                    t_eval=t_eval)  # fmt: skip

    def err(y):
        return float(np.max(np.abs(y[:n] - ref.y[:n]))) / rotor.C

    return rotor, sys_, y0, scale, fun, jac, t_eval, err


def rosenbrock(rotor, sys_, err, method, rtol, t_seg=T_SEG, repeat=5):
    """Median wall time per revolution and error of the compiled integrator on the segment."""
    lr.runup(rotor, t_end=0.001, f0=F_SEG, rate=0.0, method=method)
    times = []
    for _ in range(repeat):
        ds = lr.runup(rotor, t_end=t_seg, f0=F_SEG, rate=0.0, rtol=rtol, fs_out=2000 / t_seg,
                      snapshots=(), method=method)  # fmt: skip
        times.append(ds.attrs["wall_time_s"])
    y = np.array([ds[v].values for v in sys_.state_labels[: sys_.n_dof]])
    e = err(y) if t_seg == T_SEG else float("nan")
    return float(np.median(times)) / (F_SEG * t_seg) * 1e6, e, ds.attrs["steps"]


def lsoda_scipy(y0, scale, fun, jac, t_eval, rtol):
    walls = []
    for _ in range(3):  # median of 3: single timings on a shared machine vary by 30 %
        t0 = time.perf_counter()
        sol = solve_ivp(fun, (0, T_SEG), y0, method="LSODA", rtol=rtol, atol=rtol * scale,
                        jac=jac, t_eval=t_eval)  # fmt: skip
        walls.append(time.perf_counter() - t0)
    return float(np.median(walls)) / REVS * 1e6, sol.y


def peer_rhs(sys_, w, scale):
    """The rotor's right-hand side as a numba cfunc for numbalsoda, in scaled states y/scale."""
    from numbalsoda import lsoda_sig

    model = sys_.args()
    n = scale.size
    sc = scale.copy()

    @nb.cfunc(lsoda_sig)
    def rhs(t, u, du, data):
        uu = nb.carray(u, (n,))
        dd = nb.carray(du, (n,))
        work = nb.carray(data, (2 * n,))  # scratch: z and dz in SI
        z = work[:n]
        dz = work[n:]
        nojac = nb.carray(data, (0, 0))  # no Jacobian wanted (LSODA differences it itself)
        for i in range(n):
            z[i] = uu[i] * sc[i]
        first_order_dimensional(t, z, w * t, w, 0.0, model, dz, nojac, nojac.size > 0)
        for i in range(n):
            dd[i] = dz[i] / sc[i]

    return rhs


def lsoda_compiled(sys_, y0, scale, t_eval, rtol):
    from numbalsoda import lsoda

    w = 2 * np.pi * F_SEG
    rhs = peer_rhs(sys_, w, scale)
    work = np.zeros(2 * y0.size)
    u0 = y0 / scale
    lsoda(rhs.address, u0, t_eval[:20], data=work, rtol=rtol, atol=rtol)  # warm-up
    walls = []
    for _ in range(3):
        t0 = time.perf_counter()
        usol, ok = lsoda(rhs.address, u0, t_eval, data=work, rtol=rtol, atol=rtol,
                         mxstep=10**7)  # fmt: skip
        walls.append(time.perf_counter() - t0)
    return float(np.median(walls)) / REVS * 1e6, (usol * scale).T, ok


def cvode(y0, scale, fun, jac, t_eval, rtol):
    from sksundae.cvode import CVODE

    def rhs(t, y, yp):
        yp[:] = fun(t, y)

    def jf(t, y, yp, JJ):
        JJ[:, :] = jac(t, y)

    solver = CVODE(rhs, method="BDF", rtol=rtol, atol=rtol * scale, jacfn=jf)
    solver.solve(t_eval[:50], y0)  # warm-up
    t0 = time.perf_counter()
    sol = solver.solve(t_eval, y0)
    return (time.perf_counter() - t0) / REVS * 1e6, np.asarray(sol.y).T


def equal_accuracy(label, runs, e_target, t_ref):
    """Print each rtol's cost and error; return the ratio at the loosest rtol reaching e_target."""
    best = None
    for rtol, us, e in runs:
        print(f"   {label:28s} rtol {rtol:.0e}: {us:9.1f} us/rev, max position error {e:.2e} C")
        if best is None and e <= e_target:
            best = (rtol, us)
    if best is None:
        print(f"   {label}: did not reach {e_target:.2e} C")
        return None
    return best[1] / t_ref, best[0]


def print_segment(method: str) -> None:
    rotor, sys_, y0, scale, fun, jac, t_eval, err = segment()
    us_r, e_r, steps = rosenbrock(rotor, sys_, err, method, 1e-6)
    print(f"\n2. segment: empty rotor, constant {F_SEG:g} Hz for {T_SEG:g} s "
          f"({REVS:g} revolutions)")  # fmt: skip
    print(f"   {method + ' (compiled) rtol 1e-6':28s}          {us_r:9.1f} us/rev, max position "
          f"error {e_r:.2e} C ({steps} steps)")  # fmt: skip
    rtols = (1e-6, 1e-7, 1e-8, 1e-9, 1e-10)
    runs = []
    for rtol in rtols:
        us, y = lsoda_scipy(y0, scale, fun, jac, t_eval, rtol)
        runs.append((rtol, us, err(y)))
        if runs[-1][2] <= e_r:
            break
    r_lsoda = equal_accuracy("scipy LSODA (Python calls)", runs, e_r, us_r)
    try:
        import numbalsoda  # noqa: F401
    except ImportError:
        r_peer = None
        print("   (compiled peer skipped: numbalsoda not installed; apt-get install gfortran, then "
              "pip install '.[peer]')")  # fmt: skip
    else:
        runs = []
        for rtol in rtols:
            us, y, ok = lsoda_compiled(sys_, y0, scale, t_eval, rtol)
            runs.append((rtol, us, err(y) if ok else float("inf")))
            if runs[-1][2] <= e_r:
                break
        r_peer = equal_accuracy("numbalsoda LSODA (compiled)", runs, e_r, us_r)
    try:
        import sksundae  # noqa: F401
    except ImportError:
        print("   (CVODE row skipped: scikit-sundae not installed, pip install '.[bench]')")
    else:
        runs = [(r, *cvode(y0, scale, fun, jac, t_eval, r)) for r in (1e-7, 1e-8)]
        runs = [(r, us, err(y)) for r, us, y in runs]
        equal_accuracy("CVODE BDF (Python calls)", runs, e_r, us_r)
    for label, r in (("scipy LSODA", r_lsoda), ("compiled LSODA (numbalsoda)", r_peer)):
        if r is not None:
            target = " (target >= 40x)" if label == "scipy LSODA" else ""
            print(f"   at equal accuracy ({label} rtol {r[1]:.0e}): {method} is {r[0]:.0f}x "
                  f"faster per revolution{target}")  # fmt: skip


def print_growth() -> None:
    rotor, sys_, _, _, _, _, _, err = segment()
    print("\n3. cost against rtol (segment above; us/rev, error / C, steps)")
    print(f"   {'rtol':>6s}" + "".join(f"{m:>34s}" for m in ("rodas4", "rodas5p")))
    for rtol in (1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9):
        cells = []
        for m in ("rodas4", "rodas5p"):
            us, e, steps = rosenbrock(rotor, sys_, err, m, rtol, repeat=3)
            cells.append(f"{us:10.1f} {e:10.2e} {steps:9d}   ")
        print(f"   {rtol:6.0e}" + "".join(f"{c:>34s}" for c in cells))
    print("   cost against simulated revolutions (rodas4, rtol 1e-6, 600 Hz): us/rev stays flat")
    for t_seg in (0.025, 0.05, 0.1, 0.2, 0.4):
        us, _, steps = rosenbrock(rotor, sys_, err, "rodas4", 1e-6, t_seg=t_seg, repeat=3)
        print(f"   {F_SEG * t_seg:6.0f} revolutions: {us:8.1f} us/rev, {steps:7d} steps")


COLD = (
    "import time; t = time.perf_counter(); import liquidrotor as lr; t1 = time.perf_counter(); "
    "lr.runup(lr.presets.paper().variant('empty'), t_end=0.01, f0=100.0, rate=0.0, method='{m}'); "
    "print(t1 - t, time.perf_counter() - t1)"
)


def _cold_once(method: str, src: str | None) -> tuple[float, float, float, float]:
    """(first run-up s, import s, all with the interpreter s, again from the cache s)."""
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache}
        if src:
            env.update(PYTHONPATH=src, PYTHONDONTWRITEBYTECODE="1")
        t0 = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", COLD.format(m=method)], env=env,
                             capture_output=True, text=True, check=True)  # fmt: skip
        wall = time.perf_counter() - t0
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", COLD.format(m=method)], env=env, check=True,
                       capture_output=True)  # fmt: skip
        warm = time.perf_counter() - t0
    imp, first = (float(v) for v in out.stdout.split()[-2:])
    return first, imp, wall, warm


def print_compile(method: str, repeats: int = 3, baseline: str | None = None) -> None:
    """Cold compile, medians of ``repeats`` runs; against a baseline tree in paired rounds."""
    runs = [_cold_once(method, None) for _ in range(repeats)]
    first, imp, wall, warm = np.median(np.array(runs), axis=0)
    spread = ", ".join(f"{r[0]:.1f}" for r in runs)
    print(f"\n4. cold start ({method}): first run-up (its compile) in a fresh process with an "
          f"empty numba cache {first:.1f} s (median of {repeats}: {spread}; target < 15 s on 2 "
          f"cores); import liquidrotor {imp:.1f} s, the process in all {wall:.1f} s; the same "
          f"process again from the cache {warm:.1f} s")
    if baseline:
        ratios = [a / b for a, b in (bench_compile.one_round(Path(baseline).resolve(), "empty",
                                                             k % 2 == 0)
                                     for k in range(repeats))]  # fmt: skip
        print(f"   against {baseline}, both started together (CPU, empty rotor): this / "
              f"baseline {', '.join(f'{r:.3f}' for r in ratios)}, median "
              f"{statistics.median(ratios):.3f}")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=70.0)
    ap.add_argument("--method", default="rodas4")
    ap.add_argument("--skip-full", action="store_true")
    ap.add_argument("--skip-growth", action="store_true")
    ap.add_argument("--skip-compile", action="store_true")
    ap.add_argument("--skip-contact", action="store_true")
    ap.add_argument("--compile-repeats", type=int, default=3)
    ap.add_argument("--baseline", help="source tree (the folder holding liquidrotor/) whose cold "
                    "compile is compared with this one's in pairs started together")
    args = ap.parse_args()
    if not args.skip_compile:
        print_compile(args.method, args.compile_repeats, args.baseline)
    if not args.skip_full:
        print_full(args.t_end, args.method)
    if not args.skip_contact:
        print_full(args.t_end, args.method, contact=True)
    print_segment(args.method)
    if not args.skip_growth:
        print_growth()
    print("\nbaselines measured in this run; medians; on a shared machine rerun when quiet")


if __name__ == "__main__":
    main()
