"""Calibration: identify unknown rotor parameters from measured or published behaviour.

:func:`calibrate` fits chosen free parameters of a rotor (fields of :class:`Dimensional` or
:class:`Dimensionless`) within bounds to target quantities by bounded least squares
(scipy ``least_squares``, trust-region reflective, in log coordinates for positive
parameters). Each target is one output of a named quantity of
:mod:`liquidrotor.analyses.quantities`, computed from a variant of the rotor; ``kind`` names the
quantity (its first output) or the output itself:

* ``fixed_frequency`` (``index`` 0 or 1): fixed-bearing eigenfrequency, omega_bar;
* ``onset``: onset speed of the balanced rotor (``omega_min``, ``omega_max`` options);
* ``whirl_ratio``: whirl frequency ratio at the balanced onset (an output of ``onset``);
* ``first_bifurcation``: omega_bar of the first NS (or ``kind``) point of the periodic branch.

The result reports every target's computed value and residual and says plainly which
targets are not met (relative miss above ``tolerance``) - targets can be inconsistent with
the model, as the paper's four eigenfrequencies are (ERRATA.md: at best 0.0054 off each).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import least_squares

from ..analyses.quantities import resolve_output
from ..model.parameters import VARIANTS, Dimensional, Dimensionless, numeric_fields

__all__ = ["CalibrationResult", "Target", "calibrate", "evaluate_target"]


@dataclass(frozen=True)
class Target:
    """One quantity to match.

    Parameters
    ----------
    kind : str
        A quantity (``fixed_frequency``, ``onset``, ``first_bifurcation``, ...) or an output of
        one (``whirl_ratio``, ...), see :mod:`liquidrotor.analyses.quantities`.
    value : float
        The target value.
    variant : str
        "empty", "filled" or "equivalent_mass".
    weight : float
        Weight of the (relative) residual.
    options : dict
        Options of the quantity: index (fixed_frequency), omega_min/omega_max (onset,
        first_bifurcation), kind ("NS"); unknown options are refused.

    Examples
    --------
    >>> t = Target("whirl_ratio", 0.48, "empty", options={"omega_max": 8.0})
    >>> t.label
    'whirl_ratio (empty)'
    """

    kind: str
    value: float
    variant: str = "filled"
    weight: float = 1.0
    options: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        quantity, _ = resolve_output(self.kind)
        quantity.check_options(self.options)
        if not (math.isfinite(self.value) and self.value > 0):
            raise ValueError(f"target value must be finite and > 0, got {self.value!r}")
        if self.variant not in VARIANTS:
            raise ValueError(f"target variant {self.variant!r} is not one of {VARIANTS}")
        if not self.weight > 0:
            raise ValueError(f"target weight must be > 0, got {self.weight!r}")

    @property
    def label(self) -> str:
        """The target's name in reports, e.g. "fixed_frequency[0] (filled)"."""
        extra = f"[{self.options['index']}]" if "index" in self.options else ""
        return f"{self.kind}{extra} ({self.variant})"


def evaluate_target(p: Dimensional | Dimensionless, t: Target) -> float:
    """The model's value of a target for rotor p (raises ValueError if it does not exist).

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor (its ``t.variant`` is taken).
    t : Target
        The target.

    Returns
    -------
    float
        The model's value of the target's output.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> round(evaluate_target(presets.paper(), Target("fixed_frequency", 4.5, "empty")), 2)
    4.52
    """
    quantity, output = resolve_output(t.kind)
    return quantity.value(p.variant(t.variant), t.options, output)


@dataclass
class CalibrationResult:
    """Outcome of :func:`calibrate`.

    Attributes
    ----------
    rotor : Dimensional or Dimensionless
        The calibrated rotor.
    parameters : dict
        The fitted values by name.
    table : list of tuple
        (label, target, achieved, relative residual, met) per target.
    success : bool
        All targets met within ``tolerance``.
    message : str
        "all targets met", or the targets that are not and why.
    cost : float
        Half the sum of squared weighted residuals.
    evaluations : int
        Model evaluations (each computes every target).

    Examples
    --------
    >>> from liquidrotor import presets
    >>> res = calibrate(presets.paper(), {"k_D": (1e5, 1e8)},
    ...                 [Target("fixed_frequency", 4.0, "empty")])
    >>> res.success, round(res.table[0][2], 4)
    (True, 4.0)
    """

    rotor: object
    parameters: dict
    table: list
    success: bool
    message: str
    cost: float
    evaluations: int

    def report(self) -> str:
        """A Markdown table of targets against achieved values.

        Returns
        -------
        str
            Columns target, value, achieved, relative residual, met.
        """
        lines = ["| target | value | achieved | rel. residual | met |", "|---|---|---|---|---|"]
        for label, v, a, r, ok in self.table:
            a_s = "n/a" if a is None else f"{a:.5g}"
            r_s = "n/a" if r is None else f"{r:+.2e}"
            lines.append(f"| {label} | {v:.5g} | {a_s} | {r_s} | {'yes' if ok else 'NO'} |")
        return "\n".join(lines)


def calibrate(
    rotor: Dimensional | Dimensionless,
    free: dict[str, tuple[float, float]],
    targets: list[Target],
    *,
    tolerance: float = 1e-3,
    max_evaluations: int = 200,
    penalty: float = 10.0,
) -> CalibrationResult:
    """Fit free parameters of ``rotor`` within bounds to the targets (bounded least squares).

    Parameters
    ----------
    rotor : Dimensional or Dimensionless
        Starting rotor; the free parameters start from its values (clipped into the bounds).
    free : dict
        name -> (lower, upper) bounds, names being fields of the rotor's class. Changing the
        ring's mass or radius keeps its shape (``Dimensional.with_ring``: J_R follows unless
        it is free too).
    targets : list of Target
        The quantities to match.
    tolerance : float
        Relative miss below which a target counts as met.
    max_evaluations : int
        Model evaluations at most (least_squares' max_nfev).
    penalty : float
        Residual used where a target cannot be computed (e.g. no NS point).

    Returns
    -------
    CalibrationResult
        With a per-target table and ``success`` False, plus a message naming the targets
        that are not met, when the model cannot match them.

    Raises
    ------
    ValueError
        For no free parameter or target, an unknown parameter or bounds not 0 < lower < upper.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> res = calibrate(presets.paper(), {"m_R": (0.3, 1.5), "k_R": (1e7, 1e9)},
    ...                 [Target("fixed_frequency", 3.37, "filled", options={"index": 0}),
    ...                  Target("fixed_frequency", 17.58, "filled", options={"index": 1})])
    >>> res.success
    True
    """
    if not free:
        raise ValueError("free: name at least one parameter to fit")
    if not targets:
        raise ValueError("targets: give at least one target")
    names = list(free)
    fields_ = set(numeric_fields(rotor))
    lo, hi, x0 = [], [], []
    for n in names:
        if n not in fields_:
            raise ValueError(f"free: {n!r} is not a parameter of {type(rotor).__name__}")
        a, b = (float(v) for v in free[n])
        if not (0 < a < b):
            raise ValueError(f"free: bounds of {n!r} must satisfy 0 < lower < upper, got {free[n]}")
        v = getattr(rotor, n)
        v = min(max(v if v else math.sqrt(a * b), a), b)
        lo.append(math.log(a))
        hi.append(math.log(b))
        x0.append(min(max(math.log(v), math.log(a) + 1e-12), math.log(b) - 1e-12))
    count = [0]

    def model(x):
        changes = {n: float(math.exp(v)) for n, v in zip(names, x, strict=True)}
        return rotor.with_ring(**changes)

    def residuals(x):
        count[0] += 1
        p = model(x)
        r = np.empty(len(targets))
        for k, t in enumerate(targets):
            try:
                r[k] = t.weight * (evaluate_target(p, t) - t.value) / t.value
            except (ValueError, RuntimeError, np.linalg.LinAlgError):
                r[k] = t.weight * penalty
        return r

    sol = least_squares(
        residuals, np.array(x0), bounds=(np.array(lo), np.array(hi)), method="trf",
        x_scale=1.0, diff_step=1e-6, max_nfev=max_evaluations,
    )  # fmt: skip
    p = model(sol.x)
    table = []
    missed = []
    for t in targets:
        try:
            a = evaluate_target(p, t)
            rel = (a - t.value) / t.value
        except (ValueError, RuntimeError, np.linalg.LinAlgError) as exc:
            a, rel = None, None
            missed.append(f"{t.label}: cannot be computed ({exc})")
        ok = rel is not None and abs(rel) <= tolerance
        if rel is not None and not ok:
            missed.append(f"{t.label}: {a:.5g} instead of {t.value:.5g} ({rel:+.2e})")
        table.append((t.label, t.value, a, rel, ok))
    success = not missed
    msg = "all targets met" if success else "targets not met: " + "; ".join(missed)
    params = {n: float(getattr(p, n)) for n in names}
    return CalibrationResult(p, params, table, success, msg, float(sol.cost), count[0])
