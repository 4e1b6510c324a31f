"""Bounds on sizes: a scan, a grid or a run that the machine cannot hold is refused up front.

Every option that sets a size (scan points, shooting segments, Chebyshev intervals, chunks of a
run-up, samples of a result) goes through :func:`check_size` before anything is allocated. A
size is refused with a :class:`~liquidrotor.errors.ParameterError` naming the option when

* it is not a whole number >= its minimum, or above the option's count bound (a run that
  would take days, whatever the memory), or
* its estimated memory (``memory``: bytes per unit, or a function of the size) exceeds
  :data:`MEMORY_FRACTION` of the machine's physical memory (``os.sysconf``; 16 GiB is assumed
  where the system does not say).

The estimates are lower bounds of what the computation holds at once (its result arrays): a
refused size would certainly not fit, an accepted one may still be slow.
"""

from __future__ import annotations

import math
import numbers
import os
from collections.abc import Callable

from .errors import ParameterError

__all__ = [
    "MAX_COUNT",
    "MAX_SCAN",
    "MAX_SEGMENTS",
    "MEMORY_FRACTION",
    "SCAN_BYTES",
    "check_scan",
    "check_size",
    "format_bytes",
    "physical_memory",
]

#: Fraction of the physical memory a single result may take.
MEMORY_FRACTION = 0.5
#: Default count bound of a size option (scan points and the like).
MAX_COUNT = 1_000_000
#: Scan points (speeds) of one scan: a linear scan solves an eigenproblem per point.
MAX_SCAN = 100_000
#: Bytes a scan holds per point at least (eigenvalues, vectors and the result's series).
SCAN_BYTES = 4096
#: Shooting segments of a periodic orbit (a dense Jacobian of segments x n blocks).
MAX_SEGMENTS = 1000
_ASSUMED_MEMORY = 16 * 2**30


def physical_memory() -> int:
    """The machine's physical memory in bytes (``os.sysconf``; 16 GiB if it cannot tell).

    Returns
    -------
    int
        Page size times the number of physical pages.

    Examples
    --------
    >>> physical_memory() > 2**20
    True
    """
    try:
        pages, size = os.sysconf("SC_PHYS_PAGES"), os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return _ASSUMED_MEMORY
    return int(pages * size) if pages > 0 and size > 0 else _ASSUMED_MEMORY


def format_bytes(n: float) -> str:
    """A byte count as text with a binary prefix ("7.45 GiB").

    Parameters
    ----------
    n : float
        Bytes.

    Returns
    -------
    str

    Examples
    --------
    >>> format_bytes(8e9)
    '7.45 GiB'
    """
    for k, prefix in enumerate(("B", "KiB", "MiB", "GiB", "TiB", "PiB")):
        if abs(n) < 1024.0 ** (k + 1) or prefix == "PiB":
            return f"{n / 1024.0**k:.3g} {prefix}" if k else f"{n:.0f} B"
    return f"{n:.3g} B"  # pragma: no cover


def check_size(
    name: str,
    value,
    *,
    minimum: int = 1,
    maximum: int = MAX_COUNT,
    memory: float | Callable[[int], float] = 0.0,
    what: str = "",
) -> int:
    """A size option checked against its bounds and the machine's memory.

    Parameters
    ----------
    name : str
        The option's name for the message (``"n"``, ``"--segments"``).
    value : int or float
        The size; a float must be a whole number (``1e3`` is 1000).
    minimum, maximum : int, optional
        Admissible range of the count (default 1 and :data:`MAX_COUNT`).
    memory : float or callable, optional
        Estimated bytes per unit of the size, or a function of the size giving the bytes
        (e.g. ``lambda m: (8 * m) ** 2 * 8`` for a dense Jacobian of m blocks).
    what : str, optional
        What the memory holds, for the message ("the eigenvalues of the scan").

    Returns
    -------
    int
        The size as an int.

    Raises
    ------
    ParameterError
        For a size that is not a whole number in ``[minimum, maximum]`` or whose estimate
        exceeds :data:`MEMORY_FRACTION` of :func:`physical_memory`.

    Examples
    --------
    >>> check_size("n", 200, minimum=2)
    200
    >>> try:
    ...     check_size("n", 10**9, maximum=10**12, memory=64)
    ... except ParameterError as exc:
    ...     print(str(exc).split(";")[0])
    n = 1000000000 needs about 59.6 GiB of memory
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ParameterError(f"{name} must be a whole number, got {value!r}")
    v = float(value)
    if not (math.isfinite(v) and v == math.floor(v)):
        raise ParameterError(f"{name} must be a whole number, got {value!r}")
    if v < minimum:
        raise ParameterError(f"{name} must be >= {minimum}, got {value!r}")
    need = float(memory(min(v, 1e30)) if callable(memory) else memory * v)
    if v > maximum:
        est = f", about {format_bytes(need)} of memory" if need > 0 else ""
        raise ParameterError(f"{name} must be <= {maximum}, got {value!r}{est}")
    limit = MEMORY_FRACTION * physical_memory()
    if need > limit:
        held = f" for {what}" if what else ""
        raise ParameterError(
            f"{name} = {int(v)} needs about {format_bytes(need)} of memory{held}; this machine "
            f"has {format_bytes(physical_memory())} and a result may take at most "
            f"{MEMORY_FRACTION:.0%} of it: use a smaller {name}"
        )
    return int(v)


def check_scan(name: str, value, minimum: int = 2) -> int:
    """The number of points of a speed scan, checked (:data:`MAX_SCAN`, :data:`SCAN_BYTES`).

    Parameters
    ----------
    name : str
        The option's name (``"n"``, ``"--n"``, ``"speeds"``).
    value : int or float
        The number of points.
    minimum : int, optional
        The fewest points (default 2).

    Returns
    -------
    int

    Raises
    ------
    ParameterError
        See :func:`check_size`.

    Examples
    --------
    >>> check_scan("n", 60)
    60
    """
    return check_size(name, value, minimum=minimum, maximum=MAX_SCAN, memory=SCAN_BYTES,
                      what="the scan's results")  # fmt: skip
