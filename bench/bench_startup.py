"""Benchmark: start-up of ``import liquidrotor``, ``liquidrotor --version`` and ``--help``.

Each case runs in a fresh interpreter (``-c``, the console script's own two lines for the
command line), ``--repeats`` times, alternating the cases so that the machine's drift falls on
all of them alike; printed are every time, the median, its ratio against ``python -c pass``
measured in the same run (the interpreter's own start-up on this machine, this minute) and the
target: ``--version`` and ``--help`` under 0.5 s, ``import liquidrotor`` under 1 s. With
``--baseline SRC`` (e.g. ``git archive <rev> src | tar -x -C /tmp/base``, then
``--baseline /tmp/base/src``) another tree's cases run alternately with this tree's.

The times are wall times on a shared machine: compare ratios, and rerun when it is quiet.

Run:  python bench/bench_startup.py [--repeats 7] [--baseline /tmp/base/src]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

SRC = str(Path(__file__).resolve().parents[1] / "src")
CLI = "import sys; from liquidrotor.cli import main; sys.argv[0] = 'liquidrotor'; sys.exit(main())"
#: name -> (arguments after ``python``, target in s or None)
CASES = {
    "python -c pass": (["-c", "pass"], None),
    "import liquidrotor": (["-c", "import liquidrotor"], 1.0),
    "liquidrotor --version": (["-c", CLI, "--version"], 0.5),
    "liquidrotor --help": (["-c", CLI, "--help"], 0.5),
}


def run_once(args: list[str], src: str) -> float:
    """Wall time of one fresh interpreter running ``args`` with ``src`` first on the path.

    Bytecode is written and read as in a user's installation (``PYTHONDONTWRITEBYTECODE`` is
    dropped: without .pyc files every run would compile the package's source again).
    """
    env = dict(os.environ, PYTHONPATH=src)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    t = time.perf_counter()
    subprocess.run([sys.executable, *args], env=env, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - t


def measure(trees: dict[str, str], repeats: int) -> dict[tuple[str, str], list[float]]:
    """(tree, case) -> times, the cases and trees alternating within each round."""
    times: dict[tuple[str, str], list[float]] = {}
    for src in trees.values():  # a warm-up round: writes the .pyc files, fills the file cache
        for args, _ in CASES.values():
            run_once(args, src)
    for _ in range(repeats):
        for name, src in trees.items():
            for case, (args, _) in CASES.items():
                times.setdefault((name, case), []).append(run_once(args, src))
    return times


def report(times: dict[tuple[str, str], list[float]], trees: dict[str, str]) -> None:
    """Print each case's times, median, ratio to ``python -c pass`` and target."""
    for name, src in trees.items():
        base = statistics.median(times[(name, "python -c pass")])
        print(f"\n{name} ({src})")
        for case, (_, target) in CASES.items():
            ts = times[(name, case)]
            med = statistics.median(ts)
            verdict = "" if target is None else (
                f"  target < {target:g} s: {'met' if med < target else 'NOT met'}")  # fmt: skip
            print(f"  {case:24s} median {med:6.3f} s  {med / base:5.1f}x pass{verdict}")
            print(f"  {'':24s} runs   " + " ".join(f"{t:.3f}" for t in ts))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7, help="runs per case (default 7)")
    ap.add_argument("--baseline", help="another source tree (the folder holding liquidrotor/)")
    args = ap.parse_args()
    trees = {"this tree": SRC}
    if args.baseline:
        trees["baseline"] = str(Path(args.baseline).resolve())
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"start-up, {args.repeats} fresh processes per case, 1-min load {load:.1f}")
    report(measure(trees, args.repeats), trees)
    print("\nmedians; the ratio against `python -c pass` of the same run compares machines")


if __name__ == "__main__":
    main()
