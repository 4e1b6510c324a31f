"""The integration loop: step (:mod:`.stepper`), observe (:mod:`.observers`), control.

:func:`integrate` advances a :data:`Run` (state y, clock [t, h], counters, controller memory)
towards min(t_stop, t_end) and returns a status. The problem is a record ``p`` for whose class the
generic functions of :mod:`.problem` are implemented; the engine is compiled (and cached) once
per record type.
"""

from __future__ import annotations

import hashlib
import inspect
import sys
import types
from collections import namedtuple

import numba as nb
import numpy as np

from . import problem as pb
from .borrow import borrowed
from .control import after_accept
from .dense import dense_coefficients, dense_eval
from .observers import observe
from .stepper import ACCEPTED, RHS, STEPS, accept_step, make_work

__all__ = ["DONE", "EVENT", "OUTSIDE", "RUNNING", "STEP_COLLAPSE", "Method", "Run", "Tolerances",
           "engine_for", "integrate", "new_run"]  # fmt: skip

RUNNING = 0
#: reached t_end
DONE = 1
#: the threshold event fired (the state is at the located time)
EVENT = 2
#: the step size fell below 1e-14 max(1, |t|)
STEP_COLLAPSE = 3
#: the problem could not be evaluated at an accepted state (rhs_jac_dt returned nonzero)
OUTSIDE = 4

Tolerances = namedtuple("Tolerances", "rtol atol")
Tolerances.__doc__ = """Tolerances of the error norm: component i is scaled by atol_i + rtol |y_i|.

Parameters
----------
rtol : float
    Relative tolerance.
atol : numpy.ndarray
    Absolute tolerance per state, in the states' units.
"""
#: tableau (:data:`~.rosenbrock.Tableau`), controller (:data:`~.control.Controller`), tolerances.
Method = namedtuple("Method", "tableau controller tolerances")
Method.__doc__ = """How the engine steps: the method's coefficients, step control and tolerances.

Parameters
----------
tableau : Tableau
    The compiled coefficients (:meth:`~.rosenbrock.RosenbrockMethod.tableau`).
controller : Controller
    The step-size controller (:func:`~.control.controller`).
tolerances : Tolerances
    rtol and atol of the error norm.
"""
#: What one call advances and the next continues: y (states, in place), clock = [t, h],
#: stats (counters of :mod:`.stepper`), memory = [h_old, err_old] of the controller, and the
#: scratch arrays (:data:`~.stepper.Work`); built by :func:`new_run`.
Run = namedtuple("Run", "y clock stats memory work")
Run.__doc__ = """What one call of :func:`integrate` advances and the next continues.

Parameters
----------
y : numpy.ndarray
    The state, advanced in place.
clock : numpy.ndarray
    [t, h]: the time and the next step size (the problem's time unit).
stats : numpy.ndarray of int64
    Counters of :mod:`.stepper` (steps, accepted steps, right-hand sides, ...).
memory : numpy.ndarray
    [h_old, err_old] of the step-size controller.
work : Work
    Scratch arrays of the stepper (:func:`~.stepper.make_work`).
"""


def new_run(y0, h0: float, nd: int, method: Method, t0: float = 0.0) -> Run:
    """A run from (t0, y0) with first step h0 for a problem with nd second-order coordinates.

    Parameters
    ----------
    y0 : array_like
        Initial state (copied).
    h0 : float
        First step size (the problem's time unit).
    nd : int
        Number of second-order coordinates of the layout z = [q, q', e]
        (:mod:`.linalg`; 0 for a dense first-order system).
    method : Method
        Tableau, controller and tolerances (the scratch arrays are sized by the tableau).
    t0 : float, optional
        Initial time (default 0).

    Returns
    -------
    Run

    Examples
    --------
    >>> import numpy as np
    >>> from liquidrotor.integrate import Rodas4, Tolerances, controller
    >>> m = Method(Rodas4.tableau(), controller(), Tolerances(1e-6, np.ones(3)))
    >>> new_run(np.zeros(3), 1e-3, 0, m).work.K.shape
    (6, 3)
    """
    y = np.array(y0, dtype=float)
    tab = method.tableau
    work = make_work(y.size, int(nd), tab.c.size, tab.dense.shape[0])
    return Run(y, np.array([float(t0), float(h0)]), np.zeros(5, dtype=np.int64), np.zeros(2),
               work)  # fmt: skip


@nb.njit(cache=True, inline="always")
def _finish(ws, y, t, h, theta_end, hit):
    """Move y to the end of the accepted step (or to the event); returns the new t."""
    y1 = ws.y1
    if hit:
        ys = ws.ys
        dense_eval(theta_end, y, y1, ws.kd, ys)
        for i in range(y.size):
            y[i] = ys[i]
        return t + theta_end * h
    for i in range(y.size):
        y[i] = y1[i]
    return t + h


def integrate(p, method: Method, run: Run, obs, t_stop: float, t_end: float) -> int:
    """Integrate problem ``p`` from ``run`` towards min(t_stop, t_end); returns the status.

    The compiled loop is :func:`engine_for` the record's class (compiled on first use per
    record class, then cached).

    Parameters
    ----------
    p : namedtuple
        A problem record for whose class the generic functions of :mod:`.problem` are
        implemented.
    method : Method
        Tableau, controller and tolerances.
    run : Run
        The state and clock, advanced in place (call again to continue).
    obs : Observers
        The observers (:data:`~.observers.Observers`), filled in place.
    t_stop : float
        Where this call stops (a chunk of the run, e.g. for progress reports).
    t_end : float
        The end of the whole integration.

    Returns
    -------
    int
        RUNNING when t_stop < t_end was reached, else DONE, EVENT, OUTSIDE or STEP_COLLAPSE.

    Notes
    -----
    Model problems with closed-form solutions drive the engine in ``tests/test_integrate.py``
    (``tests/integrate_problems.py``); the rotor's problem is
    :mod:`liquidrotor.analyses.structure_integrator`, run by :func:`liquidrotor.runup`.
    """
    return engine_for(type(p))(p, method, run, obs, float(t_stop), float(t_end))


_ENGINES: dict[type, object] = {}


def engine_for(record_class: type):
    """The compiled loop for problems whose record is ``record_class`` (built once, cached).

    Each record class gets a dispatcher of its own, named after the class and a digest of the
    source of the module that implements its interface, so that (a) its cache index holds only
    that class (a shared index would have to unpickle every problem's record class, also in a
    process that cannot import it) and (b) editing the problem's module compiles afresh (numba
    itself checks only the engine's file). Edits to kernels the problem calls in other modules
    still need the caches cleared (docs/architecture.md, "Numba notes").

    The loop is compiled without numba's reference counting (``_nrt=False``): it allocates
    nothing (every array is the caller's, borrowed for the call), and without it numba emits
    no counter update for the fifty-odd arrays of the records at each of the inlined helpers'
    bindings: 10-15 % less compile and run time of a first run-up (docs/decisions.md).
    """
    eng = _ENGINES.get(record_class)
    if eng is None:
        module = sys.modules[record_class.__module__]
        try:
            source = inspect.getsource(module)
        except (OSError, TypeError):  # no source file: a digest of the class name only
            source = record_class.__qualname__
        digest = hashlib.sha1(source.encode()).hexdigest()[:12]
        name = f"integrate_{record_class.__name__}_{digest}"
        code = _loop.__code__.replace(co_name=name, co_qualname=name)
        fn = types.FunctionType(code, _loop.__globals__, name)
        fn.__module__ = _loop.__module__
        eng = _ENGINES[record_class] = nb.njit(cache=True, _nrt=False)(fn)
    return eng


def _loop(p, method, run, obs, t_stop, t_end):
    """The integration loop (compiled per record class by :func:`engine_for`).

    The records are owned by the caller for the call: the loop works on borrowed views
    (:mod:`.borrow`).
    """
    p = borrowed(p)
    method = borrowed(method)
    run = borrowed(run)
    obs = borrowed(obs)
    y = run.y
    stats = run.stats
    t = run.clock[0]
    h = run.clock[1]
    tab = method.tableau
    ws = run.work
    t_goal = min(t_stop, t_end)
    status = RUNNING
    while status == RUNNING:
        if t >= t_goal - 1e-15 * max(1.0, abs(t_goal)):
            if t_goal >= t_end - 1e-15 * max(1.0, abs(t_end)):
                status = DONE
            break
        h = min(h, t_goal - t)
        if h < 1e-14 * max(1.0, abs(t)):
            status = STEP_COLLAPSE
            break
        st = pb.rhs_jac_dt(p, t, y, ws.f0, ws.J, ws.dT)
        stats[RHS] += 2
        if st != 0:
            status = OUTSIDE
            break
        code, h, err, rejected = accept_step(p, method, ws, t, y, h, stats)
        if code != ACCEPTED:
            status = STEP_COLLAPSE
            break
        dense_coefficients(tab, ws)
        theta_end, hit = observe(p, obs, ws, t, h, y)
        stats[STEPS] += 1
        t = _finish(ws, y, t, h, theta_end, hit)
        if hit:
            status = EVENT
            break
        h = after_accept(method.controller, run.memory, h, err, rejected)
    run.clock[0] = t
    run.clock[1] = h
    return status
