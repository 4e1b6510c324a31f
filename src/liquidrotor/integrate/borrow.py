"""Borrowed views of records: arrays without reference counting, for the engine's hot loop.

numba reference-counts every array of a tuple each time the tuple is bound to a new name - at
every call, inlined or not - with two atomic operations per array. The engine passes records
(a problem's parameters, the tableau, the scratch arrays, the observers: some fifty arrays)
through a handful of helpers per stage and per probe point, which made reference counting
three quarters of the run time (measured with perf, docs/decisions.md).

:func:`borrowed` returns the same record whose arrays are views without a memory-info
pointer: numba's increments and decrements on them test a null pointer and return. It is
safe for records owned by the caller for the duration of the compiled call (arguments passed
from Python are); a borrowed array must not be returned to Python or outlive its owner.
"""

from __future__ import annotations

from numba.core import cgutils, ir_utils, types
from numba.extending import intrinsic, overload

__all__ = ["borrowed"]


@intrinsic
def _view(typingctx, arr):
    """The array's data, shape and strides without its memory-info (owner) pointer."""
    if not isinstance(arr, types.Array):
        return None

    def codegen(context, builder, sig, args):
        src = context.make_array(arr)(context, builder, value=args[0])
        dst = context.make_array(arr)(context, builder)
        dst.meminfo = cgutils.get_null_value(dst.meminfo.type)
        dst.parent = cgutils.get_null_value(dst.parent.type)
        dst.nitems = src.nitems
        dst.itemsize = src.itemsize
        dst.data = src.data
        dst.shape = src.shape
        dst.strides = src.strides
        return dst._getvalue()

    return arr(arr), codegen


def borrowed(x):
    """Compiled only: ``x`` (an array, a scalar or a nested (named) tuple) with borrowed arrays."""
    raise TypeError("borrowed() is compiled only: call it inside a numba-compiled function")


@overload(borrowed)
def _borrowed(x):
    if isinstance(x, types.Array):
        return lambda x: _view(x)
    if isinstance(x, types.BaseTuple):
        items = ", ".join(f"borrowed(x[{i}])" for i in range(len(x)))
        if isinstance(x, types.BaseNamedTuple):
            src = f"def impl(x):\n    return cls({items})\n"
        else:
            src = f"def impl(x):\n    return ({items}{',' if len(x) == 1 else ''})\n"
        ns = {"cls": getattr(x, "instance_class", None), "borrowed": borrowed}
        exec(src, ns)
        return ns["impl"]
    return lambda x: x


def _aliases_its_argument(lhs, args, alias_map, arg_aliases):
    # numba's dead-code elimination drops writes into arrays it believes are fresh: tell it
    # that a borrowed record is its argument (an inlined helper's stores were lost otherwise)
    ir_utils._add_alias(lhs, args[0].name, alias_map, arg_aliases)


ir_utils.alias_func_extensions[("borrowed", __name__)] = _aliases_its_argument
