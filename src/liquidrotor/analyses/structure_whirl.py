r"""The whirl limit cycle of a balanced finite-element rotor: from its Hopf point to its fold.

Without imbalance the scaled constant-speed equations of :mod:`.structure_periodic`

.. math::

    \frac{dz}{d\tau} = f(z;\ f_\Omega),\qquad z = (q / L,\ q' / (\Omega L)),\quad
    \tau = \Omega t,\quad \Omega = 2 \pi f_\Omega,

do not depend on tau: the system is autonomous, and beyond the balanced onset of oil whirl or
whip (:func:`~.structure_stability.structure_balanced_stability`, a Hopf point) its attractor
is a limit cycle of unknown period T in tau (whirl ratio 2 pi / T).
:func:`continue_whirl_cycle_structure` switches onto the branch of cycles at the Hopf point
and continues it in the speed f (Hz) with the generic engine of
:mod:`liquidrotor.continuation.cycles` (phase condition, Poincare-map multipliers) and the
L-stable Radau IIA flow of :mod:`liquidrotor.continuation.radau` on the run-up's right-hand
side (:func:`~.structure_periodic.structure_forced_rhs`), as the paper's rotor does in
:mod:`.whirl`:

* the Hopf point is located again in the continued model's own coordinates (a reduction's
  onset differs from the full model's by the reduction's error): the equilibrium z_e(f), the
  eigenvalues of Df(z_e) and the secant in f on the real part of the critical pair, started
  from the onset of ``structure_balanced_stability``; its first Lyapunov coefficient l1 (the
  formula of :mod:`liquidrotor.continuation.normal_forms`, differences of the analytic
  Jacobian) and alpha' = d Re(lambda) / df give the first cycle, |y| = ``amplitude`` along the
  critical eigenvector at f_H - |y|^2 w l1 / alpha';
* LP - a fold of cycles: for a subcritical onset the small unstable cycle runs to lower
  speeds, folds and returns as the large stable whirl; the fold speed is the lowest speed at
  which a whirl exists (the jump down of a run-down);
* PD, NS of the cycle, and "wall" where a journal's largest eccentricity on the cycle reaches
  ``eps_wall`` (the branch stops there).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from dataclasses import replace

import numba as nb
import numpy as np

from ..continuation.arclength import run
from ..continuation.cycles import AutonomousProblem, CycleProblem, hopf_start
from ..continuation.iterator import Continuation, ContinuationOptions
from ..continuation.kinds import LP, NS, PD, Level
from ..continuation.normal_forms import Derivatives, eigen_triplet, hopf_coefficient, normal_form
from ..continuation.radau import flow_radau
from ..continuation.results import Branch
from ..continuation.shooting import ShootingError
from ..errors import ParameterError
from ..integrate.borrow import borrowed
from ..structure import ReducedModel, Structure
from ..structure.statics import G_STANDARD
from .structure_periodic import (
    OUTSIDE,
    StructureBranch,
    _args,
    _equilibrium,
    _pairs,
    _setup,
    _speed,
    structure_forced_rhs,
)
from .structure_runup import _reduction

__all__ = ["StructureCycleHopf", "continue_whirl_cycle_structure", "structure_whirl_problem"]


@nb.njit(cache=True)
def structure_flow_radau(z0, tau0, tau1, nsteps, args, want_M, z_out, M_out, measures, midx,
                         half):  # fmt: skip
    """The Radau IIA flow specialised for :func:`structure_forced_rhs` (cached; after editing
    ``continuation/radau.py`` or the run-up kernels clear this module's numba cache)."""
    return flow_radau(structure_forced_rhs, z0, tau0, tau1, nsteps, borrowed(args), want_M,
                      z_out, M_out, measures, midx, half)  # fmt: skip


def _record(setup, ref: float):
    ns = len(setup.tags)

    def record(lam, zs, peaks):
        out = {"f_hz": float(lam) * ref}
        eps = [float(peaks[k] * setup.lscale / setup.clear[k]) for k in range(ns)]
        for tag, e in zip(setup.tags, eps, strict=True):
            out[f"eps_{tag}"] = e
        for d, node in enumerate(setup.disks):
            out[f"disk_{node}"] = float(peaks[ns + d] * setup.lscale)
        out["max_eps"] = max(eps) if eps else math.nan
        return out

    return record


def structure_whirl_problem(
    rotor: Structure | ReducedModel,
    *,
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    speeds: tuple[float, float] = (1.0, 1.0),
    implicit: bool = True,
    unit: float = 1.0,
) -> tuple[AutonomousProblem, object]:
    """The balanced structure at a constant speed as an autonomous problem in f (Hz).

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor (its imbalances are not used: the system is autonomous).
    gravity, g, reduction, speeds :
        As for :func:`~.structure_periodic.structure_problem`.
    implicit : bool, optional
        The L-stable Radau IIA flow (default) or the explicit RK4 flow of the forced problem.
    unit : float, optional
        The problem's parameter is the speed in units of ``unit`` Hz (f / unit): the
        continuation of cycles takes f / f_H, so that its arclength weighs the speed as the
        scaled state (both of order one).

    Returns
    -------
    (AutonomousProblem, setup)
        The problem (parameter ``"f"``, scaled state of :mod:`.structure_periodic`, records
        ``f_hz``, ``eps_<station>``, ``disk_<node>`` and ``max_eps``) and the model's setup
        (its equilibria and length scale).

    Raises
    ------
    ParameterError
        For a bad rotor or reduction, or a rigid station.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> auto, _ = structure_whirl_problem(s)
    >>> auto.parameter, auto.n, auto.implicit
    ('f', 16, True)
    """
    setup = _setup(rotor, (), gravity, g, reduction, *speeds)
    if not setup.tags:
        raise ParameterError("a whirl cycle needs film stations: the structure has none")
    from .structure_periodic import structure_flow

    ref = float(unit)

    def make(lam):
        return _args(setup, lam * ref)

    flow = structure_flow_radau if implicit else structure_flow
    auto = AutonomousProblem(structure_forced_rhs, 2 * setup.model.n, make, "f", _pairs(setup),
                             OUTSIDE, flow, True, implicit=bool(implicit),
                             record=_record(setup, ref))  # fmt: skip
    return auto, setup


class StructureCycleHopf:
    """The Hopf point of the continued model in its scaled coordinates (module docstring).

    Attributes
    ----------
    f_hz : float
        The onset, Hz.
    state : numpy.ndarray
        The equilibrium z_e at the onset (scaled).
    frequency : float
        Im lambda of the critical pair in tau (the whirl ratio w / Omega).
    q, p : numpy.ndarray
        The critical eigenvector (|q| = 1) and its adjoint (p^H q = 1).
    alpha_prime : float
        d Re(lambda) / df, per Hz.
    normal_form : NormalForm
        l1 with its error and criticality.

    Examples
    --------
    See :func:`continue_whirl_cycle_structure`.
    """

    def __init__(self, f_hz, state, frequency, q, p, alpha_prime, nf) -> None:
        self.f_hz, self.state, self.frequency = float(f_hz), state, float(frequency)
        self.q, self.p, self.alpha_prime, self.normal_form = q, p, float(alpha_prime), nf

    @property
    def lyapunov(self) -> float:
        """The first Lyapunov coefficient l1 (|q| = 1, p^H q = 1)."""
        return self.normal_form.coefficient

    def shift(self, amplitude: float) -> float:
        """f - f_H of the predicted cycle of |y| = ``amplitude`` (Hz).

        Parameters
        ----------
        amplitude : float
            |y| along q (scaled units).

        Returns
        -------
        float
        """
        return -(amplitude**2) * self.frequency * self.lyapunov / self.alpha_prime


def _critical(auto, setup, f: float, target: complex | None):
    """(z_e, A, lambda) at f: the equilibrium, Df there, the critical eigenvalue (nearest
    ``target``, else the rightmost oscillating one)."""
    n = setup.model.n
    q0 = _equilibrium(setup, 2 * math.pi * f)
    z = np.concatenate([q0 / setup.lscale, np.zeros(n)])
    A = auto.evaluate_rhs(f, z, True)[1]
    lam = np.linalg.eigvals(A)
    if target is None:
        osc = lam[lam.imag > 1e-9 * max(1.0, float(np.abs(lam).max()))]
        if not osc.size:
            raise ShootingError(f"no oscillating mode at f = {f:.6g} Hz")
        mu = osc[np.argmax(osc.real)]
    else:
        mu = lam[np.argmin(np.abs(lam - target))]
    return z, A, complex(mu)


def locate_hopf(auto, setup, f0: float) -> StructureCycleHopf:
    """The Hopf point of ``auto`` near f0 (secant on Re lambda), with l1 and alpha'.

    Parameters
    ----------
    auto : AutonomousProblem
        From :func:`structure_whirl_problem`.
    setup : object
        Its setup.
    f0 : float
        A speed near the onset, Hz (e.g. ``structure_balanced_stability``'s onset).

    Returns
    -------
    StructureCycleHopf

    Raises
    ------
    ShootingError
        If the secant does not converge.
    """
    f1 = f0 * (1.0 + 1e-4)
    _, _, m0 = _critical(auto, setup, f0, None)
    _, _, m1 = _critical(auto, setup, f1, m0)
    for _ in range(30):
        if m1.real == m0.real:
            break
        f2 = f1 - m1.real * (f1 - f0) / (m1.real - m0.real)
        f0, m0 = f1, m1
        f1 = f2
        _, _, m1 = _critical(auto, setup, f1, m0)
        if abs(f1 - f0) < 1e-13 * f1:
            break
    else:
        raise ShootingError(f"the Hopf point near {f0:.6g} Hz did not converge")
    f_h = f1
    z, A, mu = _critical(auto, setup, f_h, m1)
    om = abs(mu.imag)
    _, qv, pv = eigen_triplet(A, 1j * om)
    h = 1e-6 * f_h
    re = [_critical(auto, setup, f_h + s, mu)[2].real for s in (h, -h)]
    n = setup.model.n
    move = float(np.abs(qv[:n]).max())

    def jac(zz):
        return auto.evaluate_rhs(f_h, zz, True)[1]

    d = Derivatives(jac, z, A, h=1e-4 / move)
    nf = normal_form("l1", lambda dd: hopf_coefficient(dd, om, qv, pv), d)
    return StructureCycleHopf(f_h, z, om, qv, pv, (re[0] - re[1]) / (2 * h), nf)


def continue_whirl_cycle_structure(
    rotor: Structure | ReducedModel,
    f_min=None,
    f_max=None,
    *,
    f_hopf=None,
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    amplitude: float = 0.02,
    eps_wall: float = 0.99,
    options: ContinuationOptions | None = None,
    progress: Callable | None = None,
    **option_kw,
) -> StructureBranch:
    """Continue the whirl limit cycle of a balanced finite-element rotor from its Hopf point.

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor with its film stations (imbalances are not used).
    f_min, f_max : float or pint.Quantity, optional
        The speed range (plain numbers Hz; default 0.3 and 3 times the onset).
    f_hopf : float or pint.Quantity, optional
        A speed near the onset (default: the first Hopf point of
        :func:`~.structure_stability.structure_balanced_stability` over ``f_min..f_max``, or
        over 1..1000 Hz without a range); the onset is located again in the continued model.
    gravity, g, reduction :
        As for :func:`~.structure_periodic.structure_problem`.
    amplitude : float, optional
        |y| of the first cycle along the critical eigenvector (scaled: L, the smallest film
        clearance).
    eps_wall : float, optional
        The branch ends where a journal's largest eccentricity on the cycle reaches it.
    options : ContinuationOptions, optional
        Keyword arguments override its fields.
    progress : callable, optional
        Called with every new point.
    **option_kw
        Fields of :class:`~liquidrotor.ContinuationOptions` (``max_points``, ``ds_max``, ...).

    Returns
    -------
    StructureBranch
        Points in f (Hz) with ``period`` (tau) and the Poincare map's multipliers;
        ``bifurcations`` the fold(s) (LP), PD, NS and the wall; ``attrs`` ``f_hopf`` (Hz),
        ``lyapunov``, ``hopf_criticality``, ``whirl_ratio`` at the onset.

    Raises
    ------
    ParameterError
        For a bad rotor, range or option.
    ShootingError
        If the rotor has no Hopf onset in the range or the Hopf point does not converge.

    Examples
    --------
    See ``tests/test_structure_whirl.py`` (the paper's rotor through its structure).
    """
    from .structure_stability import structure_balanced_stability

    structure = rotor.structure if isinstance(rotor, ReducedModel) else rotor
    if not isinstance(structure, Structure):
        raise ParameterError(f"expected a Structure or a ReducedModel, got {type(rotor).__name__}")
    lo = None if f_min is None else _speed(f_min, "f_min")
    hi = None if f_max is None else _speed(f_max, "f_max")
    if lo is not None and hi is not None and not hi > lo:
        raise ParameterError(f"need f_max > f_min, got {lo!r} and {hi!r} Hz")
    if not 0.0 < eps_wall < 1.0:
        raise ParameterError(f"eps_wall must lie in (0, 1), got {eps_wall!r}")
    if f_hopf is None:
        a, b = (lo or 1.0), (hi or 1000.0)
        st = structure_balanced_stability(structure, 2 * math.pi * a, 2 * math.pi * b, n=40,
                                          gravity=gravity, g=g)  # fmt: skip
        if st.hopf is None or st.status != "onset":
            raise ShootingError(f"the balanced rotor has no Hopf onset over {a:.6g}..{b:.6g} "
                                f"Hz ({st.message})")  # fmt: skip
        f0 = st.hopf.speed / (2 * math.pi)
    else:
        f0 = _speed(f_hopf, "f_hopf")
    lo = 0.3 * f0 if lo is None else lo
    hi = 3.0 * f0 if hi is None else hi
    kw = dict(gravity=gravity, g=g, reduction=reduction, speeds=(lo, hi))
    if isinstance(reduction, Mapping):  # one reduction for both problems
        kw["reduction"] = _reduction(structure, reduction, 2 * math.pi * hi, ())
    hz, setup = structure_whirl_problem(rotor, **kw)
    h = locate_hopf(hz, setup, f0)
    if not lo < h.f_hz < hi:
        raise ShootingError(f"the Hopf point at {h.f_hz:.6g} Hz lies outside {lo:.6g}..{hi:.6g} "
                            "Hz")  # fmt: skip
    f_h = h.f_hz
    auto, _ = structure_whirl_problem(rotor, unit=f_h, **kw)  # in f / f_H
    T0 = 2.0 * math.pi / h.frequency
    nsteps = auto.steps_for(1.0, h.state, T0)
    X0, e = hopf_start(h.state, h.q, h.frequency, 1.0, h.shift(amplitude) / f_h, amplitude)
    opts = options or ContinuationOptions()
    events = (LP, PD, NS, Level("max_eps", eps_wall, terminal=True, label="wall"))
    opts = opts.replace(detect=events, criticality=False, **option_kw)
    prob = CycleProblem(auto, lo / f_h, hi / f_h, nsteps, X0[: auto.n])
    cont = Continuation(prob, X0, e, 1, opts)
    attrs = {"speed_units": "Hz", "f_hopf": f_h, "lyapunov": h.lyapunov,
             "hopf_criticality": h.normal_form.criticality,
             "whirl_ratio": h.frequency}  # fmt: skip
    branch = Branch("f", attrs)
    run(cont, branch, progress)
    branch.nsteps = prob.nsteps
    branch.points = [replace(pt, param=pt.param * f_h) for pt in branch.points]  # f / f_H -> Hz
    branch.events = [replace(b, param=b.param * f_h, omega=b.param * f_h) for b in branch.events]
    branch.message = re.sub(r"f = ([-+0-9.eE]+)",
                            lambda m: f"f = {float(m.group(1)) * f_h:.10g} Hz", branch.message)
    from .structure_switching import as_structure_branch

    return as_structure_branch(branch, setup.tags, setup.disks)
