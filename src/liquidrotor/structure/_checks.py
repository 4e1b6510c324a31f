"""Validation of element inputs: numbers, signs and names, with messages that name the owner.

Every element of :mod:`liquidrotor.structure` checks its fields on construction with these
helpers; the owner is the element as the user would find it (``"ShaftElement 'n0'-'n1'"``), the
name the field (``d_out``). The structure adds the element's index when it checks references.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError

__all__ = ["name", "number", "table"]


def number(owner: str, key: str, value, *, lo: float | None = None, strict: bool = False,
           unit: str = "") -> float:  # fmt: skip
    """``value`` as a finite float, refusing non-numbers and values below ``lo``.

    ``strict`` refuses ``value == lo`` too; ``unit`` is written into the message.
    """
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise ParameterError(f"{owner}: {key} must be a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise ParameterError(f"{owner}: {key} must be finite, got {value!r}")
    if lo is not None and (v < lo or (strict and v == lo)):
        rel = ">" if strict else ">="
        u = f" {unit}" if unit else ""
        raise ParameterError(f"{owner}: {key} must be {rel} {lo:g}{u}, got {v:g}{u}")
    return v


def name(owner: str, key: str, value) -> str:
    """``value`` as a non-empty node or element name without dots (dots separate dof names)."""
    if not isinstance(value, str) or not value or "." in value or value != value.strip():
        raise ParameterError(
            f"{owner}: {key} must be a non-empty name without dots or surrounding spaces, "
            f"got {value!r}"
        )
    return value


def table(owner: str, key: str, value, n: int | None = None) -> np.ndarray:
    """``value`` as a read-only 1-D float array of finite numbers (of length ``n`` if given)."""
    try:
        a = np.array(value, dtype=float, ndmin=1)
    except (TypeError, ValueError):
        raise ParameterError(f"{owner}: {key} must be a number or a list of numbers, "
                             f"got {value!r}") from None  # fmt: skip
    if a.ndim != 1 or a.size == 0:
        raise ParameterError(f"{owner}: {key} must be a number or a 1-D list, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ParameterError(f"{owner}: {key} must be finite, got {value!r}")
    if n is not None and a.size != n:
        raise ParameterError(f"{owner}: {key} has {a.size} values, the speed table has {n}")
    a.setflags(write=False)
    return a
