"""Benchmark: Craig-Bampton reduction time and reduced size against elements and cut-off.

Friswell et al.'s two-disk shaft (Example 5.9.1: 1.5 m, 50 mm, disks at 0.5 and 1.0 m,
bearings of 1 MN/m at the ends) refined to 20, 50, 100 and 200 elements. The boundary holds
the two bearing stations, all four dofs each (``--disks`` adds the two disk nodes, whose first
fixed-interface mode then lies above 10x the top speed, so that every cut-off keeps no mode).
The cut-off is 2, 3 (default), 5 and 10 times a top speed of 4000 rpm. Printed: the median of
``--repeats`` reduction times (one BLAS thread, as the package runs), the fixed-interface
modes kept, the first-order state size before and after, and the largest relative eigenvalue
error up to the top speed at 4000 rpm (the report's dense comparison, not timed; only up to
``--error-up-to`` full states). A Guyan row (no modes) closes each size.

Run:  python bench/bench_reduction.py [--repeats 3] [--elements 20 50 100 200] [--disks]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

from threadpoolctl import threadpool_limits

from liquidrotor.structure import (
    STEEL,
    BearingElement,
    Disk,
    ShaftElement,
    Structure,
    reduce_structure,
)

TOP = 4000.0 * math.pi / 30.0


def rotor(n_el: int) -> tuple[Structure, list[str]]:
    """Example 5.9.1 on ``n_el`` elements (a multiple of 3 puts the disks on nodes)."""
    n_el = 3 * round(n_el / 3)
    nodes = {f"n{i}": 1.5 * i / n_el for i in range(n_el + 1)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(n_el)]
    a, b = n_el // 3, 2 * n_el // 3
    disks = [Disk.from_geometry(f"n{a}", STEEL, 0.07, 0.05, 0.28),
             Disk.from_geometry(f"n{b}", STEEL, 0.07, 0.05, 0.35)]  # fmt: skip
    bearings = [BearingElement("n0", kxx=1e6), BearingElement(f"n{n_el}", kxx=1e6)]
    return Structure(nodes, shaft, disks, bearings), [f"n{a}", f"n{b}"]


def main() -> None:
    """Print the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--elements", type=int, nargs="+", default=[20, 50, 100, 200])
    ap.add_argument("--factors", type=float, nargs="+", default=[2.0, 3.0, 5.0, 10.0])
    ap.add_argument("--disks", action="store_true", help="the disk nodes in the boundary too")
    ap.add_argument("--error-up-to", type=int, default=900,
                    help="compare eigenvalues only up to this many full states")
    args = ap.parse_args()
    print("| elements | cut-off / top speed | modes | states full -> reduced | "
          "reduction ms (median) | max error up to top speed |")
    print("|---|---|---|---|---|---|")
    for n_el in args.elements:
        s, disks = rotor(n_el)
        disks = disks if args.disks else []
        s.matrices(0.0)  # element blocks cached, as in any second use of a structure
        cases = [(f"{f:g}", {"top_speed": TOP, "factor": f}) for f in args.factors]
        cases.append(("Guyan", {"n_modes": 0}))
        for label, kw in cases:
            times = []
            for _ in range(args.repeats):
                t = time.perf_counter()
                red = reduce_structure(s, disks, **kw)
                times.append(time.perf_counter() - t)
            full, small = red.states
            e = "-"
            if full <= args.error_up_to:  # a dense eigen-solution of the full model
                rep = red.report(TOP)
                span = rep.full[: rep.error.size].imag <= TOP * (1 + 1e-12)
                e = f"{rep.error[span].max():.2e}"
            print(f"| {len(s.shaft)} | {label} | {red.n_modes} | {full} -> {small} | "
                  f"{1e3 * statistics.median(times):.1f} | {e} |")


if __name__ == "__main__":
    with threadpool_limits(1, "blas"):
        main()
