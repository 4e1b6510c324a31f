"""The ring fitted to the continuous model (section 2.3: "matching of the stability limits").

The paper obtains its ring (m_R, R_R, J_R, k_R, xi, zeta) by tuning the discrete model until its
stability domains coincide with the continuous model's, for the balanced rotor without gravity.
:func:`fit_ring` does that: for a set of rotors (the given rotor with its shaft stiffness k_D
scaled by ``stiffness_factors``, on rigid supports unless asked otherwise) it computes the
continuous model's unstable speed bands in [f_min, f_max] once (growth above ``min_growth`` per
radian of rotation), then minimises over the ring's parameters the measure of the symmetric
difference between the continuum's and the ring's unstable sets (over the speed range, summed
over the rotors): differential evolution (seeded) and Nelder-Mead. The residual reported is the
largest distance of a ring band edge from the continuum's, over the top speed, over all fitting
rotors (1 when a band count differs).

Parametrisation (Table 1 groups of the empty rotor, module :mod:`.liquid`): the mass split of
the exact inviscid ring (C5), m_R = m_F delta^2/(1 + delta^2) with m_0 = m_F - m_R riding on the
disk (exact at every speed; the equivalent-mass rotor keeps the liquid's mass), and three
fitted numbers relative to (C5) at the centre of the continuum's first band: the spring (k_R,
or k_R2 of k = k_R2 omega^2 in the speed-dependent variant), d_zeta = zeta L and
d_xi = xi L >= 0. R_R = a (the contact line is the cavity wall) and J_R = m_R (a^2 + R_F^2)/2
do not enter the translational stability (eq. 11b decouples); they only set the ring's
spin-up in run-ups.

Note: the filled rotor's disk carries m_0, so ``fit.filled.variant("empty")`` is not the
rotor without liquid; that is the rotor passed to :func:`fit_ring`.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import differential_evolution, minimize
from threadpoolctl import threadpool_limits

from ..errors import ParameterError
from ..limits import check_scan, check_size
from ..model.continuum import exact_ring, liquid_model
from ..model.fill import LiquidFill
from ..model.parameters import Dimensional
from ..model.ring import RingParameters
from .liquid import (
    RingLiquid,
    Structure,
    _dimensionless_fill,
    _floor,
    _threshold,
    eigenvalues,
    find_bands,
)

__all__ = ["RingFit", "fit_ring", "ring_parameters_si"]

VARIANTS = ("constant", "speed_squared")


@dataclass(frozen=True)
class _Point:
    """One fitting rotor: its structure, the continuum's bands (omega_bar) and the scan grid."""

    factor: float
    st: Structure
    bands: list
    grid: np.ndarray


def _bands(st, model, grid, min_growth) -> list:
    lams = [eigenvalues(st, model, w) for w in grid]
    return find_bands(st, model, grid, lams, min_growth)


def _sym_diff(b1, b2, lo, hi) -> float:
    """Measure of the symmetric difference of two unions of intervals, over (hi - lo)."""
    pts = sorted({lo, hi, *[e for b in b1 + b2 for e in b if lo <= e <= hi]})
    inside = lambda bands, x: any(a <= x <= b for a, b in bands)  # noqa: E731
    total = 0.0
    for a, b in itertools.pairwise(pts):
        mid = 0.5 * (a + b)
        if inside(b1, mid) != inside(b2, mid):
            total += b - a
    return total / (hi - lo)


def _edge_residual(b_ring, b_cont, hi) -> float:
    """Largest edge distance over hi when the band counts agree, else 1 (no match)."""
    if len(b_ring) != len(b_cont):
        return 1.0
    pairs = zip(b_ring, b_cont, strict=True)
    d = [abs(x - y) for br, bc in pairs for x, y in zip(br, bc, strict=True)]
    return max(d, default=0.0) / hi


@dataclass(frozen=True)
class RingFit:
    """The ring fitted to the continuous model.

    Attributes
    ----------
    ring : RingParameters
        SI ring parameters (m_R, R_R, J_R, k_R, xi, zeta, k_R2, m_0) for ``Dimensional.with_fill``.
    model : RingLiquid
        The same ring in the empty rotor's Table 1 groups.
    residual : float
        Largest band-edge distance over the top speed, over all fitting rotors (1 when a band
        count differs).
    mismatch : float
        Measure of the symmetric difference of the continuum's and the ring's unstable speed
        sets over the speed range, summed over the fitting rotors (0: identical domains).
    points : list of dict
        Per fitting rotor: stiffness factor, continuum and ring bands (in ``unit``).
    evaluations : int
        Evaluations of the residual vector by the optimiser (each a few ring eigenvalue
        problems per fitting rotor).
    wall_time : float
        Wall time of the fit, s.
    variant : str
        "constant" (the paper's spring) or "speed_squared" (k_R = k_R2 omega^2).
    unit : str
        Speed unit of ``points`` and ``speed_range`` ("Hz" or "rpm").
    rotor : Dimensional
        The rotor as given (a filled one counts without its ring).
    fill : LiquidFill
        The liquid.
    status : str
        "ok", or "bands_differ" when a fitting rotor's ring has another number of unstable bands.
    message : str
        The evaluations and the residual in words, or what went wrong.
    speed_range : tuple of float
        (f_min, f_max) of the match, in ``unit``.
    liquid : str
        The continuous model matched: "inviscid" or "viscous".
    min_growth : float
        Growth per radian of rotation below which a speed counted as stable.
    extra : dict
        The fit's internals (base rotor, fill groups, Chebyshev intervals, reference speed).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
    ...                      mass=0.7515)
    >>> fit = lr.fit_ring(lr.presets.paper(), fill, 300.0, 1500.0, stiffness_factors=(1.0,),
    ...                   n=12, max_evaluations=200)
    >>> fit.status, fit.unit, [round(f) for f in fit.speed_range]
    ('ok', 'Hz', [300, 1500])
    >>> "k_R2" in fit.report()
    True
    """

    ring: RingParameters
    model: RingLiquid
    residual: float
    mismatch: float
    points: list
    evaluations: int
    wall_time: float
    variant: str
    unit: str
    rotor: Dimensional
    fill: LiquidFill
    status: str
    message: str
    speed_range: tuple
    liquid: str = "inviscid"
    min_growth: float = 0.0
    extra: dict = field(default_factory=dict)

    @property
    def filled(self) -> Dimensional:
        """The filled rotor (ring from this fit) from the physical data."""
        return self.rotor.with_fill(self.fill, self.ring)

    @property
    def equivalent_mass(self) -> Dimensional:
        """The equivalent-mass rotor: the liquid's whole mass on the disk, no ring."""
        return self.filled.variant("equivalent_mass")

    def report(self) -> str:
        """The match as a Markdown text (parameters, bands, residual).

        Returns
        -------
        str
            Markdown: the SI ring parameters, each fitting rotor's bands of both models, the
            residual and the status.
        """
        return _report(self)

    def plot(self, n_factors: int = 9, n: int = 80):
        """Both stability charts (speed against the shaft-stiffness factor), continuum filled,
        ring as its stability limit.

        Parameters
        ----------
        n_factors : int
            Shaft-stiffness factors of the chart, spanning the fitting rotors' (x0.8..1.2 of a
            single one).
        n : int
            Speeds of the chart per factor.

        Returns
        -------
        matplotlib.figure.Figure
            One axes: speed in ``unit`` against k_D / k_D,0; dotted lines at the fitting rotors.
        """
        from ..plots import plot_stability_chart

        _lo, _hi = self.speed_range
        f = [p["factor"] for p in self.points]
        lo_f, hi_f = (min(f), max(f)) if len(f) > 1 else (0.8 * f[0], 1.2 * f[0])
        factors = np.linspace(lo_f, hi_f, max(int(n_factors), 2))
        cont, ring, speeds = _chart(self, factors, n)
        fig = plot_stability_chart(
            speeds, factors, cont, ring, f"speed [{self.unit}]", "shaft stiffness k_D / k_D,0",
            title=f"{self.liquid} liquid vs fitted ring ({self.variant} spring), "
            f"residual {self.residual:.3f}",
        )  # fmt: skip
        ax = fig.axes[0]
        for p in self.points:
            ax.axhline(p["factor"], color="0.5", lw=0.5, ls=":")
        return fig


def _chart(fit: RingFit, factors, n):
    rotor = fit.extra["base_rotor"]
    to_hz = (lambda f: f / 60.0) if fit.unit == "rpm" else (lambda f: f)
    lo, hi = (rotor.omega_bar(to_hz(f)) for f in fit.speed_range)
    grid = np.linspace(lo, hi, n)
    fq = fit.extra["fill_groups"]
    cont = np.zeros((len(factors), n))
    ring = np.zeros_like(cont)
    with threadpool_limits(1, "blas"):
        for i, f in enumerate(factors):
            st = Structure.of(rotor.replace(k_D=rotor.k_D * f), load=fq.mass)
            lm = liquid_model(fq, fit.liquid, n=fit.extra.get("n_cheb"), omega_bar=hi)
            for j, w in enumerate(grid):
                cont[i, j] = _margin(eigenvalues(st, lm, w), w, fit.min_growth)
                ring[i, j] = _margin(eigenvalues(st, fit.model, w), w, fit.min_growth)
    speeds = np.array([_unit(rotor, w, fit.unit) for w in grid])
    return cont, ring, speeds


def _margin(lam, w, min_growth) -> float:
    """Growth above the floor, per radian of rotation (> 0: unstable)."""
    return float(lam[0].real - _threshold(lam, w, min_growth)) / w


def _unit(rotor, w, unit):
    return rotor.hz(w) * (60.0 if unit == "rpm" else 1.0) if unit != "omega_bar" else w


def _ring_from(x, fq, variant, w_ref) -> RingLiquid:
    """Ring of the parameters x = (log k/k0, d_zeta/d_zeta0, d_xi/d_zeta0 scale) around the
    exact inviscid ring (C5) at w_ref; the mass split m_0, m_R is (C5)'s (exact at all speeds)."""
    ex = exact_ring(fq.filling_ratio, fq.mass, w_ref)
    k0 = ex["k_R"] / w_ref**2 if variant == "speed_squared" else ex["k_R"]
    k = k0 * math.exp(x[0])
    dz0 = abs(ex["d_zeta"])
    kw = {"k_R": 0.0, "k_R2": k} if variant == "speed_squared" else {"k_R": k, "k_R2": 0.0}
    return RingLiquid(m_0=ex["m_0"], m_R=ex["m_R"], d_xi=dz0 * x[2] * x[2],
                      d_zeta=-dz0 * x[1], **kw)  # fmt: skip


#: The smallest optimiser budget fit_ring accepts (two DE generations of 24 and a polish).
MIN_EVALUATIONS = 60
#: Largest budget of the fit (each evaluation scans every fitting rotor).
MAX_EVALUATIONS = 100_000


def fit_ring(
    rotor: Dimensional,
    fill: LiquidFill,
    f_min: float,
    f_max: float,
    *,
    stiffness_factors=(0.7, 1.0, 1.4),
    variant: str = "speed_squared",
    model: str = "auto",
    supports: str = "rigid",
    n: int = 60,
    n_cheb: int | None = None,
    unit: str = "Hz",
    max_evaluations: int = 600,
    min_growth: float = 1e-3,
) -> RingFit:
    """Fit the ring's parameters to the continuous model's stability domains.

    Parameters
    ----------
    rotor : Dimensional
        The rotor (a filled one counts without its ring).
    fill : LiquidFill
        The liquid.
    f_min, f_max : float
        Speed range of the match, in ``unit`` ("Hz" or "rpm").
    stiffness_factors : sequence of float
        The fitting rotors: the shaft stiffness k_D scaled by these factors (the stated range of
        rotor parameters; one factor fits the given rotor only).
    variant : {"speed_squared", "constant"}
        k_R = k_R2 omega^2 (the centrifugal field; default, it matches better, see
        docs/studies/liquid_fill.md), or the paper's constant spring k_R.
    model : {"auto", "inviscid", "viscous"}
        The continuous model (by the viscosity for "auto").
    supports : {"rigid", "rotor"}
        Fit on rigid supports (the liquid alone, the default), or on the rotor's own bearing
        linearised at each speed.
    n : int
        Scan points per rotor (band edges are refined between them).
    n_cheb : int, optional
        Chebyshev intervals of the viscous model.
    unit : {"Hz", "rpm"}
        Unit of ``f_min`` and ``f_max`` and of the bands in the result.
    max_evaluations : int
        Budget of objective evaluations of the optimiser (at least ``MIN_EVALUATIONS`` = 60).
    min_growth : float
        Growth per radian of rotation, Re(lambda)/omega, below which a speed counts as stable
        for both models (default 1e-3: an e-fold in 160 revolutions). With 0 the weak
        instabilities of order nu above Kollmann's critical speed count too.

    Returns
    -------
    RingFit

    Raises
    ------
    ParameterError
        For an unknown ``variant``, ``supports``, ``model`` or ``unit``, non-positive stiffness
        factors, f_min >= f_max, fewer than 4 scan points or a budget below
        ``MIN_EVALUATIONS``.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> p = lr.presets.paper().replace(d_a=0.0)
    >>> fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
    ...                      mass=0.7515)
    >>> fit = lr.fit_ring(p, fill, 300.0, 1500.0, stiffness_factors=(1.0,), n=20,
    ...                   max_evaluations=400)
    >>> fit.status, fit.residual < 0.02, fit.ring.k_R2 > 0.0
    ('ok', True, True)
    >>> filled = fit.filled  # = p.with_fill(fill, fit.ring); fit.equivalent_mass
    """
    factors = _check_fit_inputs(variant, supports, unit, stiffness_factors, f_min, f_max)
    _check_budget(n, max_evaluations)
    min_growth = _floor(min_growth)
    t0 = time.perf_counter()
    base = rotor.variant("empty")
    if supports == "rigid":
        from ..bearings import RigidBearing

        base = base.replace(bearing=RigidBearing())
    hz = (lambda f: f / 60.0) if unit == "rpm" else (lambda f: f)
    lo, hi = base.omega_bar(hz(f_min)), base.omega_bar(hz(f_max))
    fq = _dimensionless_fill(base, fill)
    lm = liquid_model(fq, model, n=n_cheb, omega_bar=hi)
    grid = np.linspace(lo, hi, int(n))
    with threadpool_limits(1, "blas"):
        points = [
            _Point(
                f,
                st := Structure.of(base.replace(k_D=base.k_D * f), load=fq.mass),
                _bands(st, lm, grid, min_growth),
                grid,
            )
            for f in factors
        ]
        x, evals, _, w_ref = _optimise(points, fq, variant, lo, hi, max_evaluations, min_growth)
        ring = _ring_from(x, fq, variant, w_ref)
        rbands = [_bands(p.st, ring, p.grid, min_growth) for p in points]
    residual = max(_edge_residual(rb, p.bands, hi) for rb, p in zip(rbands, points, strict=True))
    mismatch = sum(_sym_diff(rb, p.bands, lo, hi) for rb, p in zip(rbands, points, strict=True))
    status, message = _fit_verdict(residual, evals)
    return RingFit(
        ring_parameters_si(ring, base, fill), ring, residual, mismatch,
        _band_rows(base, points, rbands, unit), evals, time.perf_counter() - t0, variant, unit,
        rotor, fill, status, message, (f_min, f_max), lm.name, min_growth,
        {"base_rotor": base, "fill_groups": fq, "n_cheb": getattr(lm, "n", None), "w_ref": w_ref},
    )  # fmt: skip


def _check_fit_inputs(variant, supports, unit, stiffness_factors, f_min, f_max) -> tuple:
    """Refuse bad options of :func:`fit_ring` (ParameterError naming the option)."""
    if variant not in VARIANTS:
        raise ParameterError(f"variant must be one of {VARIANTS}, got {variant!r}")
    if supports not in ("rigid", "rotor"):
        raise ParameterError(f"supports must be 'rigid' or 'rotor', got {supports!r}")
    if unit not in ("Hz", "rpm"):
        raise ParameterError(f"unit must be 'Hz' or 'rpm', got {unit!r}")
    factors = tuple(float(f) for f in stiffness_factors)
    if not factors or min(factors) <= 0.0:
        raise ParameterError(
            f"stiffness_factors must be positive numbers, got {stiffness_factors!r}"
        )
    if not (0.0 < f_min < f_max):
        raise ParameterError(f"need 0 < f_min < f_max, got f_min = {f_min!r}, f_max = {f_max!r}")
    return factors


def _check_budget(n, max_evaluations) -> None:
    """Refuse scans too coarse to find a band and budgets below one optimiser generation."""
    if isinstance(n, bool) or not isinstance(n, int) or n < 4:
        raise ParameterError(f"n must be an integer >= 4 (scan points per rotor), got {n!r}")
    check_scan("n", n, minimum=4)
    if isinstance(max_evaluations, bool) or not isinstance(max_evaluations, int) or (
        max_evaluations < MIN_EVALUATIONS
    ):
        raise ParameterError(
            f"max_evaluations must be an integer >= {MIN_EVALUATIONS} (two generations of the "
            f"differential evolution and a local polish), got {max_evaluations!r}"
        )
    check_size("max_evaluations", max_evaluations, minimum=MIN_EVALUATIONS,
               maximum=MAX_EVALUATIONS)


def _band_rows(base, points, rbands, unit: str) -> list[dict]:
    """Per fitting rotor: its stiffness factor and both models' unstable bands in ``unit``."""
    return [
        {
            "factor": p.factor,
            "continuum": [tuple(_unit(base, w, unit) for w in b) for b in p.bands],
            "ring": [tuple(_unit(base, w, unit) for w in b) for b in rb],
        }
        for p, rb in zip(points, rbands, strict=True)
    ]


def _fit_verdict(residual: float, evals: int) -> tuple[str, str]:
    """Status and message of a fit with the largest band-edge distance ``residual``."""
    if residual < 1.0:
        edge = f"largest band-edge distance {residual * 100:.2f} % of f_max"
        return "ok", f"{evals} ring scans; {edge}"
    return "bands_differ", (
        "the fitted ring has a different number of unstable bands than the continuum "
        "at some fitting rotor (see points)"
    )


def _optimise(points, fq, variant, lo, hi, budget, min_growth):
    """Differential evolution, then Nelder-Mead, on the symmetric difference of the unstable
    sets; parameters relative to the exact inviscid ring at the centre of the first band, which
    is a member of the initial population (x = (0, 1, 0))."""
    counter = {"n": 0}
    bands0 = next((p.bands for p in points if p.bands), None)
    w_ref = 0.5 * sum(bands0[0]) if bands0 else 0.5 * (lo + hi)

    def objective(x):
        ring = _ring_from(x, fq, variant, w_ref)
        counter["n"] += 1
        return sum(
            _sym_diff(_bands(p.st, ring, p.grid, min_growth), p.bands, lo, hi) for p in points
        )

    bounds = [(-2.0, 2.0), (-0.5, 4.0), (0.0, 1.0)]
    pop = 8 * len(bounds)  # scipy's population: popsize times the number of parameters
    res = differential_evolution(
        objective, bounds, maxiter=max(int(0.7 * budget) // pop - 1, 1), popsize=8, seed=12,
        tol=1e-4, polish=False, init="latinhypercube", x0=np.array([0.0, 1.0, 0.0]),
    )  # fmt: skip
    x0 = res.x
    simplex = x0 + np.array([[0, 0, 0], [0.05, 0, 0], [0, 0.05, 0], [0, 0, 0.02]])
    left = max(budget - counter["n"], 10)
    res = minimize(
        objective, x0, method="Nelder-Mead",
        options={"initial_simplex": simplex, "maxfev": left, "xatol": 1e-5, "fatol": 1e-6},
    )  # fmt: skip
    return res.x, counter["n"], float(res.fun), w_ref


def ring_parameters_si(ring: RingLiquid, rotor: Dimensional, fill: LiquidFill) -> RingParameters:
    """SI ring parameters of a ring given in the empty rotor's Table 1 groups."""
    m = rotor.m_B + rotor.m_D
    ts = math.sqrt(rotor.C / rotor.g)
    R_R = fill.radius
    L = 2.0 * math.pi * R_R
    m_R = ring.m_R * m
    return RingParameters(
        m_0=ring.m_0 * m,
        m_R=m_R,
        R_R=R_R,
        J_R=0.5 * m_R * (fill.radius**2 + fill.inner_radius**2),
        k_R=ring.k_R * m * rotor.g / rotor.C,
        xi=ring.d_xi * m / ts / L,
        zeta=ring.d_zeta * m / ts / L,
        k_R2=ring.k_R2 * m,
    )


def _report(fit: RingFit) -> str:
    r = fit.ring
    lines = [
        f"# Ring fitted to the {fit.liquid} continuous model ({fit.variant} spring)",
        "",
        f"Speed range {fit.speed_range[0]:g}-{fit.speed_range[1]:g} {fit.unit}; fitting rotors: "
        f"shaft stiffness x {', '.join(format(p['factor'], 'g') for p in fit.points)}; "
        f"{fit.evaluations} objective evaluations, {fit.wall_time:.1f} s.",
        "",
        f"Status: {fit.status} - {fit.message}.",
        "",
        f"Residual (largest band-edge distance / f_max): {fit.residual:.4f}; "
        f"mismatch of the unstable sets (summed measure / range): {fit.mismatch:.4f}.",
        "",
        "| parameter | value | unit |",
        "|---|---|---|",
    ]
    units = {"m_0": "kg", "m_R": "kg", "R_R": "m", "J_R": "kg m^2", "k_R": "N/m",
             "xi": "N s/m^2", "zeta": "N s/m^2", "k_R2": "kg (k = k_R + k_R2 omega^2)"}  # fmt: skip
    lines += [f"| {k} | {v:.6g} | {units[k]} |" for k, v in r.as_dict().items()]
    lines += ["", f"| k_D factor | continuum bands [{fit.unit}] | ring bands [{fit.unit}] |",
              "|---|---|---|"]  # fmt: skip
    fmt = lambda bands: ", ".join(f"{a:.1f}-{b:.1f}" for a, b in bands) or "stable"  # noqa: E731
    lines += [f"| {p['factor']:g} | {fmt(p['continuum'])} | {fmt(p['ring'])} |" for p in fit.points]
    return "\n".join(lines) + "\n"
