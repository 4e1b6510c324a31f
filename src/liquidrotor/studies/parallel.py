"""Run-ups of several variants in parallel processes (one per core), with live progress.

Used by ``liquidrotor runup`` and :func:`liquidrotor.reproduce`. Each variant runs in a
spawned worker process; progress travels through a queue and a shared event stops all of them,
each keeping what it computed.

A worker never outlives its parent: its first code (``_worker_start.py``, run by the pool's
initializer before anything of this package is imported) makes the kernel send it SIGKILL
when the parent dies (``prctl(PR_SET_PDEATHSIG)`` on Linux), ends it at once if the parent
died before that, and starts a watchdog thread that ends it once the parent is gone anywhere.
(A spawned process first imports the caller's main module, without its ``__main__`` block:
what that module imports at its top comes before the guard, so a script should import
``liquidrotor`` inside its ``if __name__ == "__main__":`` block; the guard still ends a
worker whose parent died meanwhile.)

Ctrl-C (SIGINT to the terminal's process group, the parent and every worker) stops the run
and keeps every finished and partial run, whatever state each worker is in:

* the parent does not raise KeyboardInterrupt while the pool runs: its handler notes the
  interrupt, and the parent sets the stop event, cancels the variants still queued and goes
  on collecting (so a result arriving or being written is never cut);
* a worker that is running a variant stops it at its next progress report and returns what it
  computed (during the run's set-up and first chunk, which may include the kernels'
  compilation, SIGINT interrupts at once); an idle or starting worker ignores SIGINT, so
  that no worker dies and the pool is never broken.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
import queue as _queue
import runpy
import signal
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, wait
from contextlib import contextmanager
from pathlib import Path

import xarray as xr

from ..model.parameters import Dimensional
from . import _worker_start

__all__ = ["runup_variants"]

log = logging.getLogger(__name__)

#: The file a worker runs first (the parent-death guard; only the standard library).
WORKER_START = Path(_worker_start.__file__)

_WORKER: dict = {}


def worker_initializer(queue, stop) -> tuple[Callable, tuple]:
    """(initializer, initargs) of the pool: ``runpy.run_path`` of :data:`WORKER_START`.

    Parameters
    ----------
    queue, stop
        The progress queue and the stop event of the workers.

    Returns
    -------
    tuple
        The stdlib function and its arguments (path, globals with the parent's pid, run name).
    """
    args = {"parent": os.getpid(), "queue": queue, "stop": stop}
    return runpy.run_path, (str(WORKER_START), {"WORKER_ARGS": args}, _worker_start.RUN_NAME)


def init_worker(queue, stop) -> None:
    """Set-up of a worker once its guard is armed: queue, stop event, SIGINT handler, logging.

    Parameters
    ----------
    queue, stop
        The progress queue and the stop event.
    """
    _WORKER.update(queue=queue, stop=stop, sigint=False, starting=False)
    signal.signal(signal.SIGINT, _worker_sigint)
    # the parent reports each run's outcome; keep the workers' warnings off the terminal
    logging.getLogger("liquidrotor").addHandler(logging.NullHandler())


def _worker_sigint(signum, frame) -> None:
    """Ctrl-C in a worker: noted (the run stops at its next report); at once while it starts."""
    _WORKER["sigint"] = True
    if _WORKER["starting"]:
        _WORKER["starting"] = False
        raise KeyboardInterrupt


def _runup_worker(rotor, name, kw):
    """One variant's run-up in a worker process; progress goes to the parent's queue.

    The run stops (keeping its results) when the stop event is set or the worker had SIGINT;
    a run stopped before it computed anything returns no dataset and no error.
    """
    from ..analyses.runup import runup as run

    queue, stop = _WORKER["queue"], _WORKER["stop"]

    def progress(t, f_hz):
        _WORKER["starting"] = False
        try:
            queue.put((name, t, f_hz))
            halt = stop.is_set()
        except (OSError, EOFError, BrokenPipeError, ConnectionError, ValueError):
            halt = True
        if halt or _WORKER["sigint"]:
            raise KeyboardInterrupt

    if _WORKER["sigint"] or stop.is_set():
        return name, None, None
    _WORKER["starting"] = True
    try:
        return name, run(rotor.variant(name), progress=progress, label=name, **kw), None
    except KeyboardInterrupt:  # during the run's set-up, before the integration
        return name, None, None
    except ValueError as exc:
        return name, None, str(exc)
    finally:
        _WORKER["starting"] = False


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
    init, initargs = worker_initializer(q, stop)
    pool = ProcessPoolExecutor(jobs, mp_context=ctx, initializer=init, initargs=initargs)
    errors = []
    with pool, _sigint_noted() as interrupted:
        with _sigint_blocked():  # the workers start with it blocked (inherited)
            pending = {pool.submit(_runup_worker, rotor, n, kw) for n in names}
        stopping = False
        try:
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
                        elif ds is not None:
                            done(name, ds)
                except KeyboardInterrupt:  # a caller's own SIGINT handler raised
                    interrupted.append(True)
                if interrupted and not stopping:
                    # running variants stop and return what they computed; queued ones at once
                    stopping = True
                    _stop(pending, stop)
                    log.warning("interrupted: collecting what was computed")
        except BaseException:  # a failed worker or callback: the others stop too
            _stop(pending, stop)
            raise
        _drain(q, report)
    q.close()
    if errors:
        raise ValueError("; ".join(errors))


def _stop(pending, stop) -> None:
    for f in pending:
        f.cancel()
    stop.set()


@contextmanager
def _sigint_noted():
    """SIGINT appends to the yielded list instead of raising (in the main thread only)."""
    noted: list[bool] = []
    if threading.current_thread() is not threading.main_thread():
        yield noted
        return
    previous = signal.signal(signal.SIGINT, lambda signum, frame: noted.append(True))
    try:
        yield noted
    finally:  # None: a handler not set from Python, which cannot be put back
        signal.signal(signal.SIGINT, signal.default_int_handler if previous is None else previous)


@contextmanager
def _sigint_blocked():
    """SIGINT held back in this thread (and in the processes it starts) for the block."""
    if not hasattr(signal, "pthread_sigmask"):  # pragma: no cover - Windows
        yield
        return
    before = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, before)


def _drain(q, report) -> None:
    while True:
        try:
            msg = q.get_nowait()
        except (_queue.Empty, EOFError, OSError, ValueError):
            return
        if report is not None:
            report(*msg)
