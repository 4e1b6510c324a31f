"""The whirl limit cycle of the balanced rotor: from the Hopf point to its fold and the wall.

Without imbalance the constant-speed system (15a) is autonomous; beyond the oil-whirl onset
(:func:`~liquidrotor.balanced_stability`, a Hopf point) its attractor is a limit cycle - the
whirl - of unknown period T (in tau = omega t; the whirl ratio is 2 pi / T).
:func:`continue_whirl_cycle` switches onto the cycle branch at the Hopf point
(:mod:`liquidrotor.continuation.cycles`) and continues it in omega_bar with its period, Floquet
multipliers (of the Poincare map) and special points:

* LP - a fold of cycles. For a subcritical onset the unstable small cycle runs to lower speeds,
  folds and returns as the large stable whirl: the fold speed is the lower jump speed of the
  hysteresis loop (the speed below which the whirl dies out when the speed falls);
* PD, NS of the cycle;
* "wall" - where the journal orbit reaches ``eps_wall`` (the model ends at eps_B = 1): the
  branch stops there.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..continuation.arclength import run
from ..continuation.cycles import AutonomousProblem, CycleProblem, hopf_start
from ..continuation.iterator import Continuation, ContinuationOptions
from ..continuation.kinds import LP, NS, PD, Level
from ..continuation.results import Branch
from ..continuation.shooting import ShootingError
from ..io import rotor_attrs
from ..model.parameters import Dimensional, Dimensionless, as_dimensionless
from .hopf import hopf_point
from .linear import balanced_stability
from .periodic import OUTSIDE, PAPER_MEASURES, paper_setup
from .structure_periodic import _args_at, structure_forced_rhs
from .structure_whirl import structure_flow_radau

__all__ = ["continue_whirl_cycle", "whirl_problem"]


def whirl_problem(p: Dimensional | Dimensionless) -> AutonomousProblem:
    """The balanced rotor (rho = 0) at constant omega_bar as an autonomous problem.

    The rotor's structure on the general engine (:func:`~.periodic.paper_setup`) with the
    L-stable Radau IIA flow.

    Parameters
    ----------
    p : Dimensional or Dimensionless
        The rotor (its imbalance is ignored).

    Returns
    -------
    AutonomousProblem
        In omega_bar, clearance units and tau.

    Raises
    ------
    ParameterError
        For what :func:`~.periodic.paper_setup` refuses.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> auto = whirl_problem(presets.paper().variant("empty"))
    >>> auto.parameter, auto.n, auto.implicit
    ('omega_bar', 8, True)
    """
    setup = paper_setup(as_dimensionless(p), rho=0.0)

    def make(w):
        return _args_at(setup, w)

    return AutonomousProblem(structure_forced_rhs, 2 * setup.model.n, make, "omega_bar",
                             PAPER_MEASURES, OUTSIDE, structure_flow_radau, True,
                             implicit=True)  # fmt: skip


def continue_whirl_cycle(
    p: Dimensional | Dimensionless,
    omega_min: float | None = None,
    omega_max: float | None = None,
    *,
    omega_hopf: float | None = None,
    amplitude: float = 0.02,
    eps_wall: float = 0.99,
    options: ContinuationOptions | None = None,
    progress: Callable | None = None,
    **option_kw,
) -> Branch:
    """Continue the whirl limit cycle of the balanced rotor from its Hopf point in omega_bar.

    Parameters
    ----------
    p : Dimensional, Dimensionless, Structure or ReducedModel
        The rotor (its imbalance is ignored). A finite-element rotor runs through
        :func:`~liquidrotor.analyses.structure_whirl.continue_whirl_cycle_structure` (speeds
        in Hz, ``omega_hopf`` a speed near its onset; ``gravity``, ``g``, ``reduction`` among
        the keywords; a :class:`~.structure_periodic.StructureBranch`).
    omega_min, omega_max : float, optional
        Speed range (default 0.3 and 3 times the Hopf speed).
    omega_hopf : float, optional
        The Hopf speed (default: the first onset of ``balanced_stability`` over 0.5..10).
    amplitude : float
        |y| of the first cycle (clearance units, coordinate of the critical mode).
    eps_wall : float
        The branch ends where the journal's largest eccentricity on the cycle reaches it.
    options : ContinuationOptions, optional
        Keyword arguments override its fields (``ds_max``, ``max_points``, ...).
    progress : callable, optional
        Called with every new point.
    **option_kw
        Fields of :class:`~liquidrotor.ContinuationOptions` overriding ``options``.

    Returns
    -------
    Branch
        Points with ``period`` (tau) and the Poincare map's multipliers; ``bifurcations`` holds
        the fold(s) (LP), PD, NS and the wall; ``attrs["omega_hopf"]``, ``attrs["lyapunov"]``.

    Raises
    ------
    ShootingError
        If the rotor has no Hopf onset in the range or the first cycle cannot be found.
    ParameterError
        For a finite-element rotor's bad range or option.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> br = continue_whirl_cycle(presets.paper().variant("empty"), max_points=4)
    >>> round(br.points[0].period / (2 * 3.14159), 1), br.status  # period ~ 2 revolutions
    (2.0, 'max_points')
    """
    from ..structure import ReducedModel, Structure

    if isinstance(p, (Structure, ReducedModel)):  # a finite-element rotor: f in Hz
        from .structure_whirl import continue_whirl_cycle_structure

        return continue_whirl_cycle_structure(p, omega_min, omega_max, f_hopf=omega_hopf,
                                              amplitude=amplitude, eps_wall=eps_wall,
                                              options=options, progress=progress,
                                              **option_kw)  # fmt: skip
    q = as_dimensionless(p).replace(rho=0.0)
    if omega_hopf is None:
        st = balanced_stability(q, 0.5, 10.0, n=60)
        if st.omega is None or st.unstable_at_start:
            raise ShootingError("the balanced rotor has no Hopf onset over omega_bar 0.5..10")
        omega_hopf = st.omega
    h = hopf_point(q, omega_hopf)
    lo = 0.3 * h.omega_bar if omega_min is None else float(omega_min)
    hi = 3.0 * h.omega_bar if omega_max is None else float(omega_max)
    _, T0, w0 = h.cycle_guess(amplitude)
    auto = whirl_problem(q)
    nsteps = auto.steps_for(h.omega_bar, h.state, T0)
    X0, e = hopf_start(h.state, h.q, h.frequency, h.omega_bar, w0 - h.omega_bar, amplitude)
    opts = options or ContinuationOptions()
    events = (LP, PD, NS, Level("max_eps", eps_wall, terminal=True, label="wall"))
    opts = opts.replace(detect=events, criticality=False, **option_kw)
    prob = CycleProblem(auto, lo, hi, nsteps, X0[: auto.n])
    cont = Continuation(prob, X0, e, 1, opts)
    attrs = rotor_attrs(q)
    attrs.update(omega_hopf=h.omega_bar, lyapunov=h.lyapunov, hopf_criticality=h.criticality)
    branch = Branch("omega_bar", attrs)
    run(cont, branch, progress)
    branch.nsteps = prob.nsteps
    return branch


def whirl_ratio(branch: Branch) -> np.ndarray:
    """Whirl frequency over the rotor frequency along a cycle branch: 2 pi / T."""
    return 2.0 * math.pi / branch.period
