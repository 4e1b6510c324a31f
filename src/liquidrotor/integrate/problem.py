"""The problem interface of the engine: generic functions implemented per problem record type.

A problem is a record (a namedtuple class of its own, e.g. ``StructureRunupParams``) holding
its parameters. The engine calls the generic functions below with that record first; a problem
implements them for its record class with numba's ``@overload`` (see :func:`is_record` and
:mod:`liquidrotor.analyses.structure_integrator` for a rotor)::

    rhs(p, t, y, out) -> status          z' = f(t, y) into out; 0, or nonzero where f cannot be
                                          evaluated (the stage fails and the step is halved)
    rhs_jac_dt(p, t, y, f, J, dT) -> st  f, the Jacobian df/dz and the exact df/dt (step start)
    outside(p, y) -> bool                an end state the model cannot hold (step halved)
    second_order_dofs(p) -> int          nd of the layout of :mod:`.linalg` (0: dense LU)
    phase(p, t) -> (phase, rate)         a phase in rad and its rate (envelope periods, probes)
    measures(p, t, y, out)               the envelope's quantities (``out`` of its size)
    event_value(p, t, y) -> float        the threshold event's function
    channels(p, t, y, out)               output channels beyond the states (may write nothing)

Why overloads and not compiled functions passed as arguments: numba materialises a function
value as the address of a Python object, which makes the compiled caller uncachable (and its
cache entries refer to objects of one process). An overload is resolved by type at compile
time: the engine compiled for a record type is cached like any kernel.
"""

from __future__ import annotations

from numba.core import types

__all__ = [
    "channels", "event_value", "is_record", "measures", "outside", "phase", "rhs", "rhs_jac_dt",
    "second_order_dofs",
]  # fmt: skip


def is_record(p, record_class) -> bool:
    """True if the numba type ``p`` is the record (namedtuple) class ``record_class``."""
    return isinstance(p, types.BaseNamedTuple) and p.instance_class is record_class


def _interface(name):
    def stub(*args):
        raise TypeError(
            f"{name} is compiled only: implement it with numba's @overload for the problem's "
            "record class (liquidrotor.integrate.problem)"
        )

    stub.__name__ = stub.__qualname__ = name
    return stub


rhs = _interface("rhs")
rhs_jac_dt = _interface("rhs_jac_dt")
outside = _interface("outside")
second_order_dofs = _interface("second_order_dofs")
phase = _interface("phase")
measures = _interface("measures")
event_value = _interface("event_value")
channels = _interface("channels")
