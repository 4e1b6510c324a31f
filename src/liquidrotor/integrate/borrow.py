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

Since session 12 the loop itself is compiled without reference counting (``_nrt=False``,
:func:`~.driver.engine_for`); the borrowed views still spare the atomic updates in the
out-of-line callees that count (``dense_eval``, the bearing kernels' data, the profile's
bisection).
"""

from __future__ import annotations

from numba.core import cgutils, ir_utils, types
from numba.extending import intrinsic

__all__ = ["borrowed"]


def _view_value(context, builder, ty, val):
    """LLVM value of ``val`` (numba type ``ty``) with every array's owner pointer nulled.

    Arrays get their data, shape and strides without the memory-info (owner) pointer; tuples
    and named tuples are rebuilt element by element; any other value is passed on with a new
    reference (the result is a new value to numba, which releases it as its own).
    """
    if isinstance(ty, types.Array):
        src = context.make_array(ty)(context, builder, value=val)
        dst = context.make_array(ty)(context, builder)
        dst.meminfo = cgutils.get_null_value(dst.meminfo.type)
        dst.parent = cgutils.get_null_value(dst.parent.type)
        dst.nitems = src.nitems
        dst.itemsize = src.itemsize
        dst.data = src.data
        dst.shape = src.shape
        dst.strides = src.strides
        return dst._getvalue()
    if isinstance(ty, types.BaseTuple):
        out = cgutils.get_null_value(val.type)
        for i, item_ty in enumerate(ty):
            item = _view_value(context, builder, item_ty, builder.extract_value(val, i))
            out = builder.insert_value(out, item, i)
        return out
    if context.enable_nrt:
        context.nrt.incref(builder, ty, val)
    return val


@intrinsic
def borrowed(typingctx, x):
    """Compiled only: ``x`` (an array, a scalar or a nested (named) tuple) with borrowed arrays.

    One intrinsic for the whole nested record, generated in place: an overload compiled a
    function per nested tuple type and per array type (1.8 s of the first run-up's compile,
    measured, docs/decisions.md).
    """

    def codegen(context, builder, sig, args):
        return _view_value(context, builder, sig.args[0], args[0])

    return x(x), codegen


def _aliases_its_argument(lhs, args, alias_map, arg_aliases):
    # numba's dead-code elimination drops writes into arrays it believes are fresh: tell it
    # that a borrowed record is its argument (an inlined helper's stores were lost otherwise)
    ir_utils._add_alias(lhs, args[0].name, alias_map, arg_aliases)


ir_utils.alias_func_extensions[("borrowed", __name__)] = _aliases_its_argument
