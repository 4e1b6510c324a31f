r"""Curves of NS, PD and LP points of a finite-element rotor in its speed and any element
parameter named by its path (``film.0.C``, ``bearing.2.kxx``, ``disk.bowl.m``).

The imbalance response of :mod:`.structure_periodic` at speed f (Hz) is a fixed point of the
period map P(z; f, v), where v is the value of one element parameter. Its codim-1 points
continue in (f, v) as the minimally augmented problem of :mod:`liquidrotor.continuation.codim2`:

.. math::

    P(z; f, v) - z = 0, \qquad g(M(z; f, v)) = 0

(g: |mu_c|^2 - 1 for NS, mu_r + 1 for PD, mu_r - 1 for LP, on the monodromy M). Every value v
the corrector asks for builds its rotor by :func:`liquidrotor.structure.paths.replace` and its
problem again; the state z keeps one meaning along the curve:

* the length scale L of the scaled state (z = (q / L, q' / (Omega L))) is the clearance of the
  rotor at the start, also when the parameter is a clearance;
* a Craig-Bampton reduction is built again for each v with the same boundary and the same
  number of modes, and its modal coordinates are rotated onto the starting basis: with the
  fixed-interface modes Phi(v) and Phi_0, the rotation R is the orthogonal polar factor of
  Phi(v)^T M Phi_0 (the nearest orthogonal matrix: a sign flip or a rotation within a pair of
  equal frequencies, the isotropic shaft's x and y, is undone; Phi(v) R stays mass-orthonormal
  and spans the same subspace, so the reduced model is the same model). A parameter that does
  not enter the structural matrices (a film's C, eta, B, R) gives R = I.

The parameter is continued scaled by its value at the start (the arclength mixes it with Hz
and the scaled state, so SI values of 1e-4 m or 1e7 N/m would make steps in it vanish or
explode); the curve reports it in SI.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence

import numpy as np

from ..continuation.arclength import Branch
from ..continuation.codim2 import Codim2Curve, TwoParameterProblem, continue_bifurcation_curve
from ..continuation.shooting import ShootingError
from ..errors import ParameterError
from ..structure import Imbalance, ReducedModel, Structure, reduce_structure
from ..structure.paths import _resolve as _resolve_path
from ..structure.paths import get as get_path
from ..structure.paths import replace as replace_paths
from ..structure.paths import value as path_value
from ..structure.statics import G_STANDARD
from .branches import joined
from .structure_periodic import (
    OUTSIDE,
    _args,
    _as_structure,
    _pairs,
    _setup,
    _speed,
    continue_periodic_structure,
    structure_flow,
    structure_forced_rhs,
)
from .structure_runup import _reduction

__all__ = ["continue_ns_curve_structure", "structure_problem2"]

#: Problems kept per parameter value (the corrector revisits a value a few times per point).
_CACHE = 8


def _boundary_kind(red: ReducedModel) -> str:
    return "translations" if all(d.rsplit(".", 1)[1] in ("x", "y") for d in red.boundary) else (
        "all")  # fmt: skip


def _rebased(base: ReducedModel, structure: Structure) -> ReducedModel:
    """``structure`` reduced as ``base`` is, its modal coordinates rotated onto ``base``'s."""
    if base.method == "none":
        return reduce_structure(structure, base.nodes, method="none")
    red = reduce_structure(structure, base.nodes, n_modes=base.n_modes,
                           boundary=_boundary_kind(base))  # fmt: skip
    if red.boundary != base.boundary:  # pragma: no cover - same nodes, same dofs
        raise ParameterError("the reduction's boundary changed with the parameter")
    nb = len(base.boundary)
    if red.n_modes == 0:
        return red
    M = structure.matrices(0.0).M
    U, _, Vt = np.linalg.svd(red.T[:, nb:].T @ M @ base.T[:, nb:])
    B = np.eye(red.n)
    B[nb:, nb:] = U @ Vt
    return dataclasses.replace(red, T=red.T @ B, M=B.T @ red.M @ B, C=B.T @ red.C @ B,
                               G=B.T @ red.G @ B, K=B.T @ red.K @ B)  # fmt: skip


def _check_path(structure: Structure, parameter) -> float:
    v0 = get_path(structure, parameter)
    if isinstance(v0, tuple):
        raise ParameterError(f"parameter {parameter!r} is a table against speed: continue a "
                             "scalar element parameter")  # fmt: skip
    return float(v0)


def structure_problem2(
    rotor: Structure | ReducedModel,
    parameter: str,
    imbalances: Sequence[Imbalance] = (),
    *,
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    speeds: tuple[float, float] = (1.0, 1.0),
    scale: float | None = None,
) -> TwoParameterProblem:
    """A structure's imbalance response in (speed f in Hz, an element parameter by path).

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor, or a Craig-Bampton reduction of it (rebuilt for each parameter value with
        the same boundary and number of modes, module docstring).
    parameter : str
        The element parameter's path (:mod:`liquidrotor.structure.paths`), e.g. ``"film.0.C"``.
    imbalances : sequence of Imbalance, optional
        The forcing.
    gravity, g, reduction, speeds :
        As for :func:`~.structure_periodic.structure_problem`.
    scale : float, optional
        The second parameter of the problem is the element parameter over ``scale``
        (default its value on ``rotor``, or 1 when that is 0).

    Returns
    -------
    TwoParameterProblem
        ``names`` ``("f", parameter)``; ``make_args(f, s)`` builds the rotor with the element
        parameter ``s * scale``.

    Raises
    ------
    ParameterError
        For a bad path (named, with the closest known name), a table-valued parameter, or
        what :func:`~.structure_periodic.structure_problem` refuses.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation, Imbalance
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> two = structure_problem2(s, "film.0.C", [Imbalance("A", 1e-5)])
    >>> two.names, two.n, len(two.make_args(30.0, 1.1))
    (('f', 'film.0.C'), 16, 5)
    """
    structure, red = _as_structure(rotor, reduction)
    v0 = _check_path(structure, parameter)
    scale = float(scale) if scale is not None else (v0 if v0 != 0.0 else 1.0)
    imbs = tuple(imbalances)
    if isinstance(red, Mapping):
        red = _reduction(structure, red, 2 * math.pi * speeds[1], imbs)
    base = _setup(structure if red is None else red, imbs, gravity, g, None, *speeds)
    cache: dict[float, object] = {}

    def setup_at(s: float):
        if s not in cache:
            if len(cache) >= _CACHE:
                cache.pop(next(iter(cache)))
            new = replace_paths(structure, {parameter: s * scale})
            rotor_s = new if red is None else _rebased(red, new)
            cache[s] = dataclasses.replace(_setup(rotor_s, imbs, gravity, g, None, *speeds),
                                           lscale=base.lscale)  # fmt: skip
        return cache[s]

    def make(f_hz, s):
        return _args(setup_at(float(s)), f_hz)

    return TwoParameterProblem(structure_forced_rhs, 2 * base.model.n, make, ("f", parameter),
                               _pairs(base), OUTSIDE, structure_flow, True)  # fmt: skip


def continue_ns_curve_structure(
    rotor: Structure | ReducedModel,
    f_min,
    f_max,
    *,
    parameter: str,
    parameter_range: tuple | None = None,
    imbalances: Sequence[Imbalance] = (),
    kind: str = "NS",
    which: int = 0,
    nsteps: int | None = None,
    both_directions: bool = True,
    branch: Branch | None = None,
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    **kw,
) -> Codim2Curve:
    """The curve of a structure's first NS (or PD, LP) point in (speed, element parameter).

    Continues the imbalance response over [f_min, f_max] at the rotor's parameter value (or
    takes ``branch``), picks its ``which``-th point of ``kind`` and continues it in the speed
    (Hz) and the element parameter named by ``parameter`` (module docstring). Also reached as
    :func:`liquidrotor.continue_ns_curve` with a structure.

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor (or a reduction of it).
    f_min, f_max : float or pint.Quantity
        The speed range of the branch and of the curve (plain numbers Hz; Hz, rpm, rad/s).
    parameter : str
        The element parameter's path, e.g. ``"film.0.C"``, ``"bearing.2.kxx"``,
        ``"disk.bowl.m"``.
    parameter_range : (lo, hi), optional
        Its range, SI numbers or values with units (default half to twice its value).
    imbalances : sequence of Imbalance, optional
        The forcing.
    kind : {"NS", "PD", "LP", "first"}, optional
        The kind of point continued.
    which : int, optional
        Which point of that kind on the branch (0: the first).
    nsteps : int, optional
        RK4 steps per period (default the branch's).
    both_directions : bool, optional
        Continue both ways from the point (default) or only towards larger values.
    branch : StructureBranch, optional
        The one-parameter branch when the caller has it already (at the rotor's value).
    gravity, g, reduction :
        As for :func:`~.structure_periodic.structure_problem`.
    **kw
        Options of :func:`~liquidrotor.continue_bifurcation_curve` (``max_points``, ``ds``,
        ``ds_max``, ``tol``, ...); steps are in the speed (Hz), the parameter over its
        starting value and the scaled state.

    Returns
    -------
    Codim2Curve
        ``names`` ``("f", parameter)``, ``l1`` in Hz and ``l2`` in the parameter's SI unit;
        both directions joined (``status`` "<one end> / <other end>").

    Raises
    ------
    ParameterError
        For a bad range, path or rotor.
    ShootingError
        If the branch has no such point.

    Examples
    --------
    See ``tests/test_structure_bifurcations.py`` (a curve takes tens of seconds).

    >>> continue_ns_curve_structure.__name__
    'continue_ns_curve_structure'
    """
    lo, hi = _speed(f_min, "f_min"), _speed(f_max, "f_max")
    if not hi > lo:
        raise ParameterError(f"need f_max > f_min, got {lo!r} and {hi!r} Hz")
    structure, red = _as_structure(rotor, reduction)
    v0 = _check_path(structure, parameter)
    if parameter_range is None:
        lo2, hi2 = sorted((0.5 * v0, 2.0 * v0))
    else:
        if not isinstance(parameter_range, Sequence) or len(parameter_range) != 2:
            raise ParameterError(f"parameter_range must be (lo, hi), got {parameter_range!r}")
        lo2, hi2 = (float(path_value(structure, parameter, v)) for v in parameter_range)
    if not lo2 <= v0 <= hi2 or not hi2 > lo2:
        raise ParameterError(f"parameter_range ({lo2:.6g}, {hi2:.6g}) must hold {parameter}'s "
                             f"value {v0:.6g} with lo < hi")  # fmt: skip
    imbs = tuple(imbalances)
    if isinstance(red, Mapping):
        red = _reduction(structure, red, 2 * math.pi * hi, imbs)
    model = structure if red is None else red
    br = branch if branch is not None else continue_periodic_structure(
        model, lo, hi, imbalances=imbs, gravity=gravity, g=g)  # fmt: skip
    pts = [b for b in br.bifurcations if kind in (None, "first", b.kind)]
    if len(pts) <= which:
        raise ShootingError(f"no {kind} point no. {which + 1} on the branch over f {lo:.6g}.."
                            f"{hi:.6g} Hz (found: {[b.kind for b in br.bifurcations]})")
    bif = pts[which]
    scale = v0 if v0 != 0.0 else 1.0
    prob = structure_problem2(model, parameter, imbs, gravity=gravity, g=g, speeds=(lo, hi),
                              scale=scale)  # fmt: skip
    box = (lo, hi, *sorted((lo2 / scale, hi2 / scale)))
    ns = nsteps or br.nsteps
    curves = [continue_bifurcation_curve(prob, bif, v0 / scale, box, nsteps=ns, direction=d, **kw)
              for d in ((1, -1) if both_directions else (1,))]  # fmt: skip
    for c in curves:
        c.l2 = [x * scale for x in c.l2]
        c.events = [(e[0], e[1], e[2] * scale, *e[3:]) for e in c.events]
    out = curves[0] if len(curves) == 1 else joined(curves[1], curves[0])
    unit = _resolve_path(structure, parameter).table.units[parameter.rsplit(".", 1)[1]]
    out.attrs.update(speed_units="Hz", parameter=parameter, parameter_units=unit,
                     parameter_scale=scale)  # fmt: skip
    return out
