"""Benchmark: sweep throughput on 1 and 2 Dask workers, overhead per point.

1. The onset map: onset speed of the balanced rotor over (sigma, mass_ratio), 6 x 6 points for
   the three variants (108 points, ~55 ms each). Baseline, measured in the same run: the same
   points computed by calling ``evaluate_point`` directly in this process. Overhead per point
   = (wall on 1 worker - direct) / points, with warmed-up workers (compiled code loaded);
   cluster start-up shown apart. On 2 cores the worker shares its core with the client and
   the scheduler, so this difference also holds the slowdown of the computation itself.
2. The framework's own overhead: a quantity that costs almost nothing (the fixed-bearing
   eigenfrequency, ~0.1 ms) over 600 points, the same difference per point.

Run:  python bench/bench_sweep.py
"""

from __future__ import annotations

import shutil
import tempfile
import time
from pathlib import Path


def measure(analysis, params, opts, tmp, workers=(1, 2)):
    """Direct wall time and (workers, start-up, wall) rows of one sweep spec."""
    from dask.distributed import Client, LocalCluster

    from liquidrotor.studies.sweeps import SweepSpec, evaluate_point, sweep

    spec = SweepSpec(analysis, params, store=str(tmp / "x.zarr"), options=opts)
    _, points = spec.points()
    n = len(points) * len(spec.variants)
    evaluate_point(analysis, "paper", "filled", points[0], opts)  # compile / load cache
    t0 = time.perf_counter()
    for v in spec.variants:
        for pt in points:
            evaluate_point(analysis, "paper", v, pt, opts)
    direct = time.perf_counter() - t0
    rows = []
    for w in workers:
        t0 = time.perf_counter()
        with LocalCluster(n_workers=w, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster:  # fmt: skip
            with Client(cluster) as c:  # warm up: load the compiled kernels in every worker
                c.run(evaluate_point, analysis, "paper", "filled", points[0], opts)
            startup = time.perf_counter() - t0
            store = tmp / f"{analysis}_w{w}.zarr"
            shutil.rmtree(store, ignore_errors=True)
            s = SweepSpec(analysis, params, store=str(store), options=opts)
            t1 = time.perf_counter()
            ds = sweep(s, scheduler=cluster.scheduler_address)
            run = time.perf_counter() - t1
        assert int((ds["status"] == 1).sum()) == n
        rows.append((w, startup, run))
    return n, direct, rows


def main() -> None:
    tmp = Path(tempfile.mkdtemp())
    params = {"sigma": {"start": 1.0, "stop": 10.0, "num": 6, "scale": "log"},
              "mass_ratio": [0.25, 0.5, 0.75, 1.0, 1.25, 1.5]}  # fmt: skip
    opts = {"omega_min": 1.0, "omega_max": 8.0, "n": 80}
    n, direct, rows = measure("onset", params, opts, tmp)
    print(f"1. onset-speed map: {n} points (3 variants x 6 sigma x 6 mass ratios)")
    print(f"  direct calls in this process: {direct:6.2f} s  ({n / direct:6.1f} points/s)")
    for w, st, run in rows:
        print(
            f"  {w} worker(s): {run:6.2f} s + {st:4.1f} s cluster start ({n / run:6.1f} points/s)"
        )
    r1, r2 = rows[0][2], rows[1][2]
    over = (r1 - direct) / n
    print(f"  speed-up 2 workers vs 1: {r1 / r2:4.2f}x   (target: grows with the workers)")
    print(f"  difference per point, 1 warmed worker - direct: {over * 1e3:6.2f} ms "
          f"(per point direct: {direct / n * 1e3:6.1f} ms)")  # fmt: skip

    cheap = {"k_D": {"start": 1e7, "stop": 4e7, "num": 200}}
    n0, direct0, rows0 = measure("fixed_frequency", cheap, {}, tmp, workers=(1,))
    over0 = (rows0[0][2] - direct0) / n0
    print(f"\n2. framework overhead: {n0} points of a ~{direct0 / n0 * 1e3:.2f} ms quantity "
          f"(fixed-bearing eigenfrequency) on 1 warmed worker: {rows0[0][2]:.2f} s against "
          f"{direct0:.2f} s direct")  # fmt: skip
    print(f"  overhead per point: {over0 * 1e3:6.2f} ms   (target < 5 ms)")
    print(f"  expected on a cluster of W workers: W / ({direct / n * 1e3:.1f} ms + "
          f"{max(over0, 0) * 1e3:.2f} ms) points/s for the onset map, until the client's share "
          "per point (results, store writes) saturates it")
    shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
