"""Benchmark: the first run-up's cold compile against another tree, in pairs run at once.

Each round starts two fresh processes at the same moment, one per core: this tree and the
``--baseline`` tree (a ``src`` directory, e.g. ``git archive 03286d0 src | tar -x -C /tmp/b``),
each with an empty ``NUMBA_CACHE_DIR``, each running the first run-up of the default rotor
(``lr.runup(paper().variant(...), t_end=0.01)``: the compile, nearly no integration). It prints
each process's user+sys CPU (from ``os.wait4``) and the ratio this / baseline per round, then
the median ratio. Run one after the other, the same tree's compile spread 38.8-52.6 s within
ten minutes on the 2-core machine (other tenants); run at the same time both processes see the
same machine and the ratio holds to a few per cent (``docs/decisions.md``, session 12). Rounds
alternate which tree starts first.

Run:  python bench/bench_compile.py --baseline /tmp/b/src [--rounds 3] [--variant empty]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parents[1] / "src"
CASE = "import liquidrotor as lr; lr.runup(lr.presets.paper().variant({!r}), t_end=0.01)"


def _start(src: Path, variant: str, cache: str) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(src), NUMBA_CACHE_DIR=cache,
               PYTHONDONTWRITEBYTECODE="1", OPENBLAS_NUM_THREADS="1", MPLBACKEND="Agg")  # fmt: skip
    return subprocess.Popen([sys.executable, "-c", CASE.format(variant)], env=env,
                            cwd=tempfile.gettempdir())  # fmt: skip


def _cpu(proc: subprocess.Popen) -> float:
    """User+sys CPU seconds of the finished child (raises if it failed)."""
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise RuntimeError(f"the run-up failed (exit {proc.returncode})")
    return usage.ru_utime + usage.ru_stime


def one_round(base: Path, variant: str, this_first: bool) -> tuple[float, float]:
    """(this tree's CPU, the baseline's CPU) of one pair started together."""
    with tempfile.TemporaryDirectory() as c1, tempfile.TemporaryDirectory() as c2:
        order = [(HERE, c1), (base, c2)] if this_first else [(base, c2), (HERE, c1)]
        procs = {src: _start(src, variant, cache) for src, cache in order}
        return _cpu(procs[HERE]), _cpu(procs[base])


def main() -> None:
    """Print the pairs and the median ratio."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", type=Path, required=True, help="the other tree's src/")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--variant", default="empty", choices=["empty", "filled", "equivalent_mass"])
    args = ap.parse_args()
    if not (args.baseline / "liquidrotor" / "__init__.py").is_file():
        ap.error(f"--baseline {args.baseline}: no liquidrotor package there")
    print(f"first run-up ({args.variant}), cold, CPU s: this tree ({HERE}) / {args.baseline}")
    print("| round | this | baseline | this / baseline |")
    print("|---|---|---|---|")
    ratios = []
    for k in range(args.rounds):
        mine, theirs = one_round(args.baseline.resolve(), args.variant, k % 2 == 0)
        ratios.append(mine / theirs)
        print(f"| {k + 1} | {mine:.1f} | {theirs:.1f} | {ratios[-1]:.3f} |", flush=True)
    print(f"median ratio {statistics.median(ratios):.3f} (the bound: <= 1.10)")


if __name__ == "__main__":
    main()
