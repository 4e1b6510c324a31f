"""Step-size control: the controller as a record (its kind and constants), its memory an array.

After an accepted step with the error norm err (<= 1) the next step is h * fac with

* predictive (Gustafsson 1994, as in Hairer's RODAS; the default)::

      fac = safety err^-k,  fac = min(fac, safety (h / h_old) (err_old / err^2)^k)

* PI (Gustafsson 1991; Hairer & Wanner II, sec. IV.8, with OrdinaryDiffEq.jl's constants
  beta1 = 0.7 k, beta2 = 0.4 k)::

      fac = safety err^-beta1 err_old^beta2

where k = 1 / (error order + 1); fac is clipped to [fac_min, fac_max] and to <= 1 right after a
rejection, h to <= h_max. After a rejected step (err > 1), h * max(reject_min,
reject_safety err^-k). The memory (h_old, err_old) is kept across calls in a 2-array.
"""

from __future__ import annotations

from collections import namedtuple

import numba as nb

__all__ = ["PI", "PREDICTIVE", "Controller", "after_accept", "after_reject", "controller"]

PREDICTIVE = 0
PI = 1
KINDS = {"predictive": PREDICTIVE, "pi": PI}

Controller = namedtuple(
    "Controller", "kind expo safety fac_min fac_max reject_safety reject_min beta1 beta2 h_max"
)
Controller.__doc__ = """The step-size controller's kind and constants (built by :func:`controller`).

Parameters
----------
kind : int
    PREDICTIVE or PI.
expo : float
    k = 1 / (error order + 1).
safety : float
    Safety factor of the step after an accepted one.
fac_min, fac_max : float
    Bounds of the factor h_new / h.
reject_safety : float
    Safety factor after a rejection.
reject_min : float
    Smallest factor after a rejection.
beta1, beta2 : float
    Exponents of the PI controller.
h_max : float
    Largest step.
"""


def controller(
    kind: str = "predictive", expo: float = 0.25, *, fac_max: float = 1.5, h_max: float = 1e300
) -> Controller:
    """A controller record for the compiled stepper.

    Parameters
    ----------
    kind : {"predictive", "pi"}
        Gustafsson's predictive controller (default, as in Hairer's RODAS) or the PI one.
    expo : float
        1 / (error order + 1) of the method (``Tableau.expo``).
    fac_max : float
        Largest growth of h per step (1.5: growth beyond that made the error estimate erratic
        in oil whip, docs/decisions.md).
    h_max : float
        Largest step.

    Returns
    -------
    Controller

    Raises
    ------
    ValueError
        For an unknown kind or a growth limit <= 1.

    Examples
    --------
    >>> controller("pi", 0.2).beta1
    0.13999999999999999
    """
    if kind not in KINDS:
        raise ValueError(f"unknown step-size controller {kind!r}; known: {', '.join(KINDS)}")
    if not fac_max > 1.0:
        raise ValueError(f"fac_max must be > 1, got {fac_max!r}")
    return Controller(KINDS[kind], float(expo), 0.9, 0.2, float(fac_max), 0.8, 0.1,
                      0.7 * expo, 0.4 * expo, float(h_max))  # fmt: skip


@nb.njit(cache=True, inline="always")
def after_reject(ctl, h, err):
    """The step after a rejected one (err > 1)."""
    return h * max(ctl.reject_min, ctl.reject_safety * err**-ctl.expo)


@nb.njit(cache=True, inline="always")
def after_accept(ctl, memory, h, err, rejected):
    """The next step after an accepted one of size h with error norm err; updates ``memory``."""
    e_ = max(err, 1e-10)
    if ctl.kind == PI:
        fac = ctl.safety * e_**-ctl.beta1
        if memory[1] > 0.0:
            fac *= memory[1] ** ctl.beta2
    else:
        fac = ctl.safety * e_**-ctl.expo
        if memory[1] > 0.0:
            fac = min(fac, ctl.safety * (h / memory[0]) * (memory[1] / (e_ * e_)) ** ctl.expo)
    memory[0] = h
    memory[1] = max(1e-2, e_)
    fac = min(ctl.fac_max, max(ctl.fac_min, fac))
    if rejected:
        fac = min(fac, 1.0)
    return min(h * fac, ctl.h_max)
