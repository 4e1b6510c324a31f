"""Benchmark: run-ups of a finite-element rotor on a Craig-Bampton reduction.

The rotor is Friswell et al.'s 1.5 m, 50 mm steel shaft (Example 5.9.1) in 20 elements (84
dofs, 168 states) with their 0.35 m disk at mid-span, on two short journal bearings (their
example: D 100 mm, L 30 mm, c 0.1 mm, mu 0.1 Pa s), an imbalance of 2e-4 kg m on the disk,
gravity across. The boundary holds the two journals and the disk (all four dofs each); the
reduction keeps 4, 8, 16 or 32 fixed-interface modes. Prints, in one run (medians of
``--repeats``; the machine is shared, so only figures of the same run compare):

1. the cost per revolution (integration wall time over the revolutions) of a run-up
   ``--f0`` -> ``--f0 + --rate * --t-end`` Hz at rtol 1e-6 against the modes kept, the unreduced
   model beside them, and the ratio to the Laval (paper) rotor's cost per revolution
   (``lr.presets.paper().variant("empty")``, a ramp of the same number of revolutions);
2. against scipy ``solve_ivp(method="LSODA")`` on the same reduced model (8 modes), with the
   same compiled right-hand side and Jacobian called back from Python: both against a tight
   reference (scipy Radau at rtol 1e-10 on that right-hand side), LSODA at the loosest rtol of
   1e-4 .. 1e-10 that reaches the compiled run's accuracy (max journal error over the
   clearance), and the ratio of the costs; target >= 20x. The compiled run is timed with the
   default RODAS4 (predictive control) and with Rodas5P (PI control), each against the LSODA
   run that first reaches its error.

Run:  python bench/bench_structure_runup.py [--repeats 3] [--t-end 0.5] [--modes 4 8 16 32]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numba as nb
import numpy as np
from scipy.integrate import solve_ivp

import liquidrotor as lr
from liquidrotor.analyses.runup import RunupOptions
from liquidrotor.analyses.structure_runup import RunupModel, _model_equilibrium, _setup
from liquidrotor.integrate import problem as pb
from liquidrotor.model.profiles import SpeedProfile
from liquidrotor.structure import (
    STEEL,
    Disk,
    FilmBearingStation,
    Imbalance,
    ShaftElement,
    Structure,
    reduce_structure,
)

FRISWELL = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
IMB = [Imbalance("n10", 2e-4)]
BOUNDARY = ["n0", "n10", "n20"]
#: The compiled runs of section 2: the default method and control, and Rodas5P with PI control
#: (order 5: fewer steps at rtol 1e-6 on this smooth run; docs/decisions.md on why RODAS4 and
#: the predictive controller stay the defaults).
CONFIGS = (("rodas4", "predictive"), ("rodas5p", "pi"))


def rotor(n_el: int = 20) -> Structure:
    """The shaft of Example 5.9.1 with the mid-span disk on two short bearings."""
    nodes = {f"n{i}": 1.5 * i / n_el for i in range(n_el + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(n_el)]
    disk = Disk.from_geometry(f"n{n_el // 2}", STEEL, 0.07, 0.05, 0.35)
    return Structure(nodes, shaft, disks=[disk],
                     films=[FilmBearingStation("n0", **FRISWELL),
                            FilmBearingStation(f"n{n_el}", **FRISWELL)])  # fmt: skip


def per_rev(run, repeats: int) -> tuple[float, object]:
    """Median integration wall time per revolution (us) of ``run()`` (a run-up Dataset)."""
    run()  # compile / warm
    walls, ds = [], None
    for _ in range(repeats):
        ds = run()
        walls.append(ds.attrs["wall_time_s"] / ds.attrs["revolutions"])
    return statistics.median(walls) * 1e6, ds


def table(s: Structure, args) -> None:
    kw = dict(t_end=args.t_end, f0=args.f0, rate=args.rate, rtol=1e-6, imbalances=IMB,
              fs_out=1000.0)  # fmt: skip
    revs = args.t_end * (args.f0 + 0.5 * args.rate * args.t_end)
    paper = lr.presets.paper().variant("empty")
    f_p, rate_p = 200.0, 20.0  # the paper rotor below its whirl onset
    t_p = revs / (f_p + 0.5 * rate_p * revs / f_p)
    us_lav, ds = per_rev(lambda: lr.runup(paper, t_end=t_p, f0=f_p, rate=rate_p, snapshots=(),
                                          fs_out=1000.0), args.repeats)  # fmt: skip
    print(f"1. run-up {args.f0:g} -> {args.f0 + args.rate * args.t_end:g} Hz in {args.t_end:g} s "
          f"({revs:.0f} rev), rtol 1e-6, medians of {args.repeats}")
    print(f"   Laval (paper, empty) rotor: {ds.attrs['revolutions']:.0f} rev, "
          f"{ds.attrs['steps']} steps, {us_lav:.0f} us/rev")
    print("| model | states | steps | us/rev (median) | / Laval |")
    print("|---|---|---|---|---|")
    rows = [(f"{m} modes", reduce_structure(s, BOUNDARY, n_modes=m)) for m in args.modes]
    rows.append(("unreduced", None))
    for name, red in rows:
        us, ds = per_rev(lambda red=red: lr.runup(s, reduction=red, **kw), args.repeats)
        assert ds.attrs["status"] == "completed", ds.attrs["message"]
        print(f"| {name} | {ds.attrs['states_reduced']} | {ds.attrs['steps']} | {us:.0f} | "
              f"{us / us_lav:.2f} |")


@nb.njit(cache=True)
def _rhs(p, t, y, out):
    return pb.rhs(p, t, y, out)


@nb.njit(cache=True)
def _rhs_jac_dt(p, t, y, f, J, dT):
    return pb.rhs_jac_dt(p, t, y, f, J, dT)


def lsoda(s: Structure, args) -> None:
    t_end = args.lsoda_t_end
    red = reduce_structure(s, BOUNDARY, n_modes=8)
    prof = SpeedProfile.ramp(args.f0, args.rate)
    w0, w1 = float(prof.omega(0.0)), float(prof.omega(t_end))
    model = RunupModel.from_reduced(red, s, w0)
    setup = _setup(s, model, prof, RunupOptions(rtol=1e-6), t_end, w1, IMB)
    p, n = setup.params, model.n
    y0 = np.concatenate([_model_equilibrium(model, w0), np.zeros(n)])
    scale = setup.atol / 1e-6  # the per-state scale of the compiled run's atol

    def fun(t, y):
        out = np.empty(2 * n)
        _rhs(p, t, y, out)
        return out

    def jac(t, y):
        f, J, dT = np.empty(2 * n), np.empty((2 * n, 2 * n)), np.empty(2 * n)
        _rhs_jac_dt(p, t, y, f, J, dT)
        return J

    fun(0.0, y0), jac(0.0, y0)  # compile
    kw = dict(t_end=t_end, f0=args.f0, rate=args.rate, imbalances=IMB, fs_out=2000.0)
    ds = lr.runup(s, reduction=red, rtol=1e-6, **kw)
    tt = ds.t.values
    jd = p.jdof.reshape(-1)
    t0 = time.perf_counter()
    ref = solve_ivp(fun, (0.0, t_end), y0, method="Radau", rtol=1e-10, atol=1e-10 * scale,
                    jac=jac, t_eval=tt)  # fmt: skip
    t_ref = time.perf_counter() - t0
    assert ref.success, ref.message
    C = FRISWELL["C"]

    def err_of(y_journal):  # (2 ns, m) journal x, y rows
        return float(np.max(np.abs(y_journal - ref.y[jd]))) / C

    revs = ds.attrs["revolutions"]
    print(f"\n2. LSODA on the reduced model ({n} coordinates, {2 * n} states), {revs:.1f} rev; "
          f"reference Radau rtol 1e-10 ({t_ref:.1f} s)")
    ours = {}
    for method, ctl in CONFIGS:
        us, ds = per_rev(lambda method=method, ctl=ctl: lr.runup(
            s, reduction=red, rtol=1e-6, method=method, controller=ctl, **kw), args.repeats)
        mine = np.array([ds[v].isel(station=k).values for k in range(p.jdof.shape[0])
                         for v in ("x", "y")])  # fmt: skip
        ours[method, ctl] = (us, err_of(mine))
        print(f"   compiled {method}, {ctl} control, rtol 1e-6: error {ours[method, ctl][1]:.2e} "
              f"C, {ds.attrs['steps']} steps, {ds.attrs['rhs_evaluations']} rhs, {us:.0f} us/rev")
    print("| LSODA rtol | error / C | rhs / Jacobians | us/rev (median) |")
    print("|---|---|---|---|")
    equal = {}
    for k in range(4, 11):
        r = 10.0**-k
        walls = []
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            sol = solve_ivp(fun, (0.0, t_end), y0, method="LSODA", rtol=r, atol=r * scale,
                            jac=jac, t_eval=tt)  # fmt: skip
            walls.append(time.perf_counter() - t0)
        us = statistics.median(walls) / revs * 1e6
        e = err_of(sol.y[jd]) if sol.success else math.inf
        print(f"| 1e-{k} | {e:.2e} | {sol.nfev} / {sol.njev} | {us:.0f} |")
        for cfg, (us_c, e_c) in ours.items():
            if cfg not in equal and e <= e_c:
                equal[cfg] = (k, us / us_c)
        if len(equal) == len(ours):
            break
    for cfg in ours:
        if cfg in equal:
            k, ratio = equal[cfg]
            print(f"   {cfg[0]} ({cfg[1]}): LSODA reaches its error at rtol 1e-{k}: "
                  f"{ratio:.1f}x faster than LSODA (target >= 20x)")
        else:
            print(f"   {cfg[0]} ({cfg[1]}): LSODA did not reach its error by rtol 1e-10")


def main() -> None:
    """Print the tables."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--t-end", type=float, default=0.5)
    ap.add_argument("--f0", type=float, default=30.0)
    ap.add_argument("--rate", type=float, default=200.0)
    ap.add_argument("--modes", type=int, nargs="+", default=[4, 8, 16, 32])
    ap.add_argument("--lsoda-t-end", type=float, default=0.2)
    ap.add_argument("--skip-table", action="store_true")
    args = ap.parse_args()
    s = rotor()
    if not args.skip_table:
        table(s, args)
    lsoda(s, args)


if __name__ == "__main__":
    main()
