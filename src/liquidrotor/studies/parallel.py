"""Run-ups of several variants in parallel processes (one per core), with live progress.

Used by ``liquidrotor runup`` and :func:`liquidrotor.reproduce`. Each variant runs in a
spawned worker process; progress travels through a queue and a shared event stops all of them
(Ctrl-C), each keeping what it computed. A worker never outlives its parent: on Linux the
kernel sends it SIGKILL when the parent dies (``prctl(PR_SET_PDEATHSIG)``), and everywhere a
watchdog thread ends it once its parent process is gone (SIGKILL of the parent alone leaves no
process behind).
"""

from __future__ import annotations

import ctypes
import logging
import multiprocessing as mp
import os
import queue as _queue
import signal
import sys
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, wait

import xarray as xr

from ..model.parameters import Dimensional

__all__ = ["runup_variants"]

log = logging.getLogger(__name__)


#: How often (s) a worker's watchdog looks for its parent.
WATCHDOG_PERIOD = 0.5

_WORKER: dict = {}


def _die_with_parent(parent: int) -> None:
    """End this process when ``parent`` is gone (kernel signal on Linux, watchdog anywhere)."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):  # pragma: no cover - no prctl
            pass

    def watch():
        while True:
            time.sleep(WATCHDOG_PERIOD)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="liquidrotor-watchdog", daemon=True).start()


def _init_worker(queue, stop, parent: int) -> None:
    """Pool initializer: the progress queue, the stop event, and death with the parent."""
    _WORKER.update(queue=queue, stop=stop)
    _die_with_parent(parent)
    # the parent reports each run's outcome; keep the workers' warnings off the terminal
    logging.getLogger("liquidrotor").addHandler(logging.NullHandler())


def _runup_worker(rotor, name, kw):
    """One variant's run-up in a worker process; progress goes to the parent's queue.

    The run stops (keeping its results) when the stop event is set, which is what Ctrl-C does.
    """
    from ..analyses.runup import runup as run

    queue, stop = _WORKER["queue"], _WORKER["stop"]

    def progress(t, f_hz):
        try:
            queue.put((name, t, f_hz))
            halt = stop.is_set()
        except (OSError, EOFError, BrokenPipeError, ConnectionError, ValueError):
            halt = True
        if halt:
            raise KeyboardInterrupt

    try:
        return name, run(rotor.variant(name), progress=progress, label=name, **kw), None
    except ValueError as exc:
        return name, None, str(exc)


def runup_variants(
    rotor: Dimensional,
    names: Sequence[str],
    *,
    jobs: int | None = None,
    report: Callable[[str, float, float], None] | None = None,
    finished: Callable[[str, xr.Dataset], None] | None = None,
    **kw,
) -> dict[str, xr.Dataset]:
    """Run-ups of ``rotor.variant(name)`` for every name, ``jobs`` at a time.

    Parameters
    ----------
    rotor : Dimensional
        A filled (or empty) rotor in SI units.
    names : sequence of str
        Variants ("empty", "filled", "equivalent_mass").
    jobs : int, optional
        Worker processes (default: one per core, at most one per variant); 1 runs in
        this process.
    report : callable, optional
        report(name, t, f_hz) after every integration chunk of a variant.
    finished : callable, optional
        finished(name, ds) as soon as a variant is done.
    **kw
        Passed to :func:`liquidrotor.runup` (t_end, f0, rate, rtol, fs_out, snapshots ...).

    Returns
    -------
    dict
        name -> Dataset, in the order of ``names`` (interrupted runs included, with
        ``attrs["status"] == "interrupted"``).

    Raises
    ------
    ValueError
        Naming every variant whose run-up refused its input.

    Notes
    -----
    The workers are spawned, so a script that calls this with ``jobs > 1`` needs the
    usual ``if __name__ == "__main__":`` guard.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> runs = lr.runup_variants(lr.presets.paper(), ["empty"], jobs=1, t_end=0.02, f0=200.0,
    ...                          rate=0.0, snapshots=())
    >>> runs["empty"].attrs["status"]
    'completed'
    """
    from ..analyses import postprocess  # noqa: F401  (the ds.runup accessor of the results)

    jobs = max(1, min(jobs or (os.cpu_count() or 1), len(names)))
    runs: dict[str, xr.Dataset] = {}

    def done(name, ds):
        runs[name] = ds
        if finished is not None:
            finished(name, ds)

    if jobs == 1:
        from ..analyses.runup import runup as run

        for name in names:
            prog = None if report is None else (lambda t, f, n=name: report(n, t, f))
            ds = run(rotor.variant(name), progress=prog, label=name, **kw)
            done(name, ds)
            if ds.attrs["status"] == "interrupted":
                break
    else:
        _in_processes(rotor, names, kw, jobs, report, done)
    return {n: runs[n] for n in names if n in runs}


def _in_processes(rotor, names, kw, jobs, report, done):
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    stop = ctx.Event()
    pool = ProcessPoolExecutor(
        jobs, mp_context=ctx, initializer=_init_worker, initargs=(q, stop, os.getpid())
    )
    with pool:
        pending = {pool.submit(_runup_worker, rotor, n, kw) for n in names}
        errors = []
        while pending:
            try:
                finished, pending = wait(pending, timeout=0.2)
                _drain(q, report)
                for f in finished:
                    if f.cancelled():
                        continue
                    name, ds, err = f.result()
                    if err:
                        errors.append(f"{name}: {err}")
                    else:
                        done(name, ds)
            except KeyboardInterrupt:
                # running variants stop and return what they computed; queued ones stop at once
                for f in pending:
                    f.cancel()
                stop.set()
                log.warning("interrupted: collecting what was computed")
        _drain(q, report)
    q.close()
    if errors:
        raise ValueError("; ".join(errors))


def _drain(q, report) -> None:
    while True:
        try:
            msg = q.get_nowait()
        except (_queue.Empty, EOFError, OSError, ValueError):
            return
        if report is not None:
            report(*msg)
