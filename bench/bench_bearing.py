"""Benchmark of issue 7: direct Reynolds solve, fast finite-bearing model, short closed form.

Measured in the same run (medians of repeated timings):

* one direct finite-volume solve of eq. (5b) (``reynolds.solve_reynolds``, Guembel, the
  default grid 72 x 15 of the fast model and the fine 240 x 41);
* one evaluation of the fast finite model with its Jacobian (compiled loop), Guembel and
  Reynolds (Swift-Stieber) condition, and one direct complementarity (PSOR) solve;
* one evaluation of the short-bearing closed form with its Jacobian (compiled loop);
* the paper's run-up of the empty rotor over 0 .. 20 s (10 -> 410 Hz) with the short and the
  finite-length bearing (B/D = 1/4 of the default rotor): time per rotor revolution.

Run:  python bench/bench_bearing.py
"""

from __future__ import annotations

import statistics
import time

import numba as nb

import liquidrotor as lr
from liquidrotor.bearing import bearing_kernel
from liquidrotor.finite_bearing import finite_kernel, reynolds_kernel
from liquidrotor.reynolds import solve_reynolds


@nb.njit(cache=False)
def _loop_short(n, x, y, u, v):
    s = 0.0
    for i in range(n):
        r = bearing_kernel(x + 1e-12 * i, y, u, v, 1.0)
        s += r[0] + r[9]
    return s


@nb.njit(cache=False)
def _loop_finite(n, d, x, y, u, v):
    s = 0.0
    for i in range(n):
        r = finite_kernel(d, x + 1e-12 * i, y, u, v, 1.0, True)
        s += r[0] + r[9]
    return s


@nb.njit(cache=False)
def _loop_reynolds(n, d, x, y, u, v):
    s = 0.0
    for i in range(n):
        r = reynolds_kernel(d, x + 1e-12 * i, y, u, v, 1.0, True)
        s += r[0] + r[9]
    return s


def median_time(fn, repeats=7):
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    return statistics.median(samples)


def main() -> None:
    x, y, u, v = 0.45, 0.3, 0.05, -0.08
    p = lr.presets.paper().variant("empty")
    fb = lr.FiniteBearing(B_over_R=p.B_B / p.R_B)
    table = fb.table()
    table_r = lr.FiniteBearing(B_over_R=p.B_B / p.R_B, cavitation="reynolds").table()
    _loop_short(10, x, y, u, v)
    _loop_finite(10, table, x, y, u, v)
    _loop_reynolds(10, table_r, x, y, u, v)
    n_s, n_f = 200_000, 20_000
    t_short = median_time(lambda: _loop_short(n_s, x, y, u, v)) / n_s
    t_fast = median_time(lambda: _loop_finite(n_f, table, x, y, u, v)) / n_f
    t_rey = median_time(lambda: _loop_reynolds(n_s, table_r, x, y, u, v)) / n_s
    t_rey_direct = median_time(
        lambda: solve_reynolds(x, y, u, v, B_over_R=0.5, n_phi=72, n_z=15, cavitation="reynolds"), 5
    )
    t_direct = median_time(lambda: solve_reynolds(x, y, u, v, B_over_R=0.5, n_phi=72, n_z=15), 5)
    t_fine = median_time(lambda: solve_reynolds(x, y, u, v, B_over_R=0.5, n_phi=240, n_z=41), 3)
    print("bearing force (+ Jacobian where compiled), median per call")
    print(f"  short closed form, compiled:          {t_short * 1e9:10.0f} ns")
    print(f"  fast finite model 72x15, compiled:    {t_fast * 1e6:10.2f} us"
          f"   ({t_fast / t_short:.0f}x the closed form)")  # fmt: skip
    print(f"  direct solve 72x15 (scipy sparse LU): {t_direct * 1e3:10.2f} ms"
          f"   ({t_direct / t_fast:.0f}x the fast model)")  # fmt: skip
    print(f"  direct solve 240x41:                  {t_fine * 1e3:10.2f} ms")
    print(f"  Reynolds condition, fast table:       {t_rey * 1e9:10.0f} ns"
          f"   ({t_rey / t_short:.1f}x the closed form)")  # fmt: skip
    print(f"  Reynolds condition, direct (PSOR):    {t_rey_direct * 1e3:10.2f} ms"
          f"   ({t_rey_direct / t_rey:.0f}x the fast table)")  # fmt: skip

    kw = dict(t_end=20.0, snapshots=(), fs_out=1024.0)
    res = {}
    fr = lr.FiniteBearing(B_over_R=p.B_B / p.R_B, cavitation="reynolds")
    for name, b in (("short", lr.ShortBearing()), ("finite", fb), ("reynolds", fr)):
        rotor = p.replace(bearing=b)
        lr.runup(rotor, t_end=0.01)  # compile
        walls = []
        for _ in range(3):
            ds = lr.runup(rotor, **kw)
            walls.append(ds.attrs["wall_time_s"])
        wall = statistics.median(walls)
        res[name] = wall / ds.attrs["revolutions"]
        print(f"run-up 0..20 s ({name:6s}): {wall:6.2f} s, {ds.attrs['steps']} steps, "
              f"{res[name] * 1e6:7.1f} us per revolution, status {ds.attrs['status']}")  # fmt: skip
    print(f"finite / short per revolution: {res['finite'] / res['short']:.1f}x, "
          f"Reynolds condition / short: {res['reynolds'] / res['short']:.1f}x")  # fmt: skip


if __name__ == "__main__":
    main()
