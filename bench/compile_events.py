"""What a test run compiles: a pytest plugin logging numba's compile events, and its summary.

numba fires ``numba:compile`` only on a cache miss, so with an empty cache directory the log is
every compilation of the run, each charged to the test that triggered it and to its xdist
worker (outermost compiles only; callees are inside their caller's time)::

    NUMBA_CACHE_DIR=$(mktemp -d) PYTHONPATH=bench pytest -n 2 -p compile_events
    python bench/compile_events.py            # the summary of the logs

A kernel compiled by both workers, or twice with different signatures, is the thing to look
for (session 7 found the general run-up engine compiled twice because one bearing's data
was a read-only array: ``docs/decisions.md``). Logs go to ``$COMPILE_EVENTS_DIR`` (default
``/tmp/compile_events``), one JSON-lines file per worker.
"""

from __future__ import annotations

import collections
import glob
import json
import os
import sys
import time
from pathlib import Path

from numba.core import event

LOG_DIR = Path(os.environ.get("COMPILE_EVENTS_DIR", "/tmp/compile_events"))
_current = {"test": "<collection>"}
_log = None


class _Outermost(event.Listener):
    """Writes one line per outermost compile: worker, test, function, signature, seconds."""

    def __init__(self) -> None:
        self.starts: list[float] = []

    def on_start(self, ev) -> None:
        self.starts.append(time.perf_counter())

    def on_end(self, ev) -> None:
        dt = time.perf_counter() - self.starts.pop()
        if self.starts or _log is None:
            return
        func = ev.data["dispatcher"].py_func
        row = {"worker": os.environ.get("PYTEST_XDIST_WORKER", "main"), "test": _current["test"],
               "function": f"{func.__module__}.{func.__qualname__}",
               "signature": str(ev.data["args"]), "seconds": dt, "at": time.time()}  # fmt: skip
        _log.write(json.dumps(row) + "\n")
        _log.flush()


def pytest_configure(config) -> None:
    """Open this worker's log and listen to numba's compile events."""
    global _log
    LOG_DIR.mkdir(parents=True, exist_ok=True)
    worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
    _log = open(LOG_DIR / f"{worker}.jsonl", "w")  # open for the whole run
    event.register("numba:compile", _Outermost())


def pytest_runtest_logstart(nodeid, location) -> None:
    """Charge what follows to this test."""
    _current["test"] = nodeid


def summary(rows: list[dict], top: int = 20) -> str:
    """Compile seconds per worker, kernels compiled more than once, and the largest compiles."""
    lines = []
    per_worker = collections.Counter()
    for r in rows:
        per_worker[r["worker"]] += r["seconds"]
    lines.append("compile seconds per worker: " + ", ".join(
        f"{w} {s:.1f}" for w, s in sorted(per_worker.items())))  # fmt: skip
    by_function = collections.defaultdict(list)
    for r in rows:
        by_function[r["function"]].append(r)
    lines.append("\ncompiled more than once (workers or signatures):")
    for name, rs in sorted(by_function.items(), key=lambda kv: -sum(r["seconds"] for r in kv[1])):
        if len(rs) > 1 and sum(r["seconds"] for r in rs) > 1.0:
            where = "; ".join(f"{r['worker']} {r['seconds']:.1f} s ({r['test']})" for r in rs)
            same = len({r["signature"] for r in rs}) < len(rs)
            lines.append(f"  {name}{' [same signature twice]' if same else ''}: {where}")
    lines.append(f"\nlargest {top} compiles:")
    for r in sorted(rows, key=lambda r: -r["seconds"])[:top]:
        lines.append(f"  {r['seconds']:6.1f} s  {r['worker']:5s} {r['function']}  <- {r['test']}")
    return "\n".join(lines)


def main() -> None:
    """Print the summary of the logs in ``LOG_DIR``."""
    rows = [json.loads(line) for f in sorted(glob.glob(str(LOG_DIR / "*.jsonl")))
            for line in open(f)]  # fmt: skip
    if not rows:
        sys.exit(f"no compile events logged in {LOG_DIR} (run pytest -p compile_events first)")
    print(summary(rows))


if __name__ == "__main__":
    main()
