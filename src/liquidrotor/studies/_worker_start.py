"""The first code a spawned run-up worker runs: death with its parent, armed before any import.

The process pool of :func:`liquidrotor.runup_variants` runs this file as its initializer
through :func:`runpy.run_path`, a function of the standard library: unpickling that
initializer imports nothing of this package. ``import liquidrotor`` takes seconds (more on a
loaded machine), and a parent killed meanwhile must not leave its workers behind, so the
guard is armed first and the package is imported only then:

* on Linux the kernel sends the worker SIGKILL when its parent dies (``prctl(PR_SET_PDEATHSIG)``);
* the parent may have died before that was armed: the worker ends at once when its parent is
  no longer the process that started it (an orphan is adopted by another process);
* everywhere a watchdog thread ends the worker once its parent is gone.

Ctrl-C in a terminal reaches every process of the group. The parent starts its workers with
SIGINT blocked (the mask is inherited), so that a Ctrl-C while a worker starts does not kill
it (a killed worker breaks the whole pool); here SIGINT is ignored and unblocked, and
:func:`liquidrotor.studies.parallel.init_worker` installs the worker's own handler, which
stops the run and keeps what it computed.

This file imports only the standard library (``tests/test_reliability.py`` checks it).
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
import time

#: ``run_name`` under which the pool's initializer runs this file (imported, it does nothing).
RUN_NAME = "__liquidrotor_worker__"

#: How often (s) a worker's watchdog looks for its parent.
WATCHDOG_PERIOD = 0.5

#: prctl option: the signal sent to this process when its parent dies.
PR_SET_PDEATHSIG = 1


def die_with_parent(parent: int) -> None:
    """End this process when ``parent`` is gone (kernel signal on Linux, watchdog anywhere).

    Parameters
    ----------
    parent : int
        Process id of the process that started this one.
    """
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
        except (OSError, AttributeError):  # pragma: no cover - no prctl
            pass
    if os.getppid() != parent:  # the parent died before the guard was armed
        os._exit(1)

    def watch():
        while True:
            time.sleep(WATCHDOG_PERIOD)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="liquidrotor-watchdog", daemon=True).start()


def start(parent: int, queue, stop) -> None:
    """The worker's start: SIGINT ignored, the guard armed, then the package's set-up.

    Parameters
    ----------
    parent : int
        Process id of the parent.
    queue, stop
        The progress queue and the stop event, passed on to ``init_worker``.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})  # a pending one is dropped
    die_with_parent(parent)
    from liquidrotor.studies.parallel import init_worker

    init_worker(queue, stop)


if __name__ == RUN_NAME:
    start(**globals()["WORKER_ARGS"])
