"""Result objects of the continuation: points, located bifurcations, branches, codim-2 curves.

Every result has ``status`` and ``message`` (how and where it ended), ``to_dataset()`` (an
xarray Dataset with units and the provenance in its attributes) and ``plot()``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .kinds import unstable_count
from .normal_forms import DEFINITIONS, NormalForm

__all__ = ["Bifurcation", "Branch", "BranchPoint", "Codim2Curve", "CurvePoint"]

#: Recorded names that the Dataset of a branch writes under columns of their own.
_RECORDED = ("omega_bar", "max_eps", "max_disk")


@dataclass(frozen=True)
class BranchPoint:
    """One converged point of a branch of periodic orbits.

    Attributes
    ----------
    param : float
        The continuation parameter's value.
    zs : numpy.ndarray
        Shooting states, shape (segments, n); row 0 is the state at tau = 0 (clearance units).
    multipliers : numpy.ndarray
        Eigenvalues of ``monodromy``, by descending modulus (a cycle's trivial multiplier 1
        is left out).
    monodromy : numpy.ndarray
        Jacobian of the period (or Poincare) map.
    tangent : numpy.ndarray
        Unit tangent of the branch in the continuation vector's space.
    newton_iterations : int
        Corrector iterations of this point.
    X : numpy.ndarray
        The continuation vector: shooting states, then the parameter (a cycle also has its
        period).
    period : float
        Length of the orbit in tau (2 pi for the forced orbit).
    record : dict
        What the problem records at the point (its ``record`` hook, as BifurcationKit's
        ``record_from_solution``): names to floats. ``omega_bar``, ``max_eps`` and
        ``max_disk`` read it.
    """

    param: float
    zs: np.ndarray
    multipliers: np.ndarray
    monodromy: np.ndarray
    tangent: np.ndarray
    newton_iterations: int
    X: np.ndarray
    period: float = 2.0 * math.pi
    record: dict = field(default_factory=dict, compare=False)

    @property
    def omega_bar(self) -> float:
        """The recorded speed (``record["omega_bar"]``; the parameter when not recorded)."""
        return float(self.record.get("omega_bar", self.param))

    @property
    def max_eps(self) -> float:
        """The recorded ``max_eps`` (rotor: max journal eccentricity), NaN when not recorded."""
        return float(self.record.get("max_eps", math.nan))

    @property
    def max_disk(self) -> float:
        """The recorded ``max_disk`` (rotor: max disk radius / C), NaN when not recorded."""
        return float(self.record.get("max_disk", math.nan))

    @property
    def stable(self) -> bool:
        """All multipliers strictly inside the unit circle."""
        return bool(np.abs(self.multipliers).max() < 1.0)

    @property
    def unstable(self) -> int:
        """Multipliers outside the unit circle."""
        return unstable_count(self.multipliers)


@dataclass(frozen=True)
class Bifurcation:
    """A located special point: ``kind`` in {"NS", "PD", "LP"} (or "neutral_saddle", or the
    name of a user-defined kind).

    Attributes
    ----------
    kind : str
        The readable kind.
    omega, param : float
        omega_bar at the point and the continuation parameter's value.
    multipliers, state : numpy.ndarray
        Multipliers at the point and the state at tau = 0.
    index : int
        The point lies between branch points ``index`` and ``index + 1``.
    angle : float or None
        For NS, arg(mu) in (0, pi) of the critical pair; ``frequency_ratio`` = angle / (2 pi)
        is the torus frequency over the forcing frequency.
    normal_form : NormalForm or None
        The critical normal form; its ``criticality`` ("supercritical" | "subcritical" |
        "degenerate"; a fold "nondegenerate" | "degenerate"), ``coefficient`` ("c" for PD, "d"
        for NS, "a" for LP, see :mod:`liquidrotor.continuation.normal_forms`) and ``error`` are
        also attributes of the point (``criticality``, ``coefficient``, ``coefficient_name``,
        ``coefficient_error``); None when not computed.
    period : float
        Length of the orbit in tau.
    max_eps, max_disk : float
        The amplitude measures of the orbit at the point (from its record).
    record : dict
        What the problem records at the point (see :class:`BranchPoint`).
    event : Event
        The event object that located the point (its ``matcont`` label and ``marker``).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> br = lr.continue_periodic(lr.presets.paper().variant("equivalent_mass"), 3.8, 4.0)
    >>> b = br.bifurcations[0]
    >>> b.kind, round(b.omega, 3), b.criticality, b.coefficient_name
    ('PD', 3.9, 'supercritical', 'c')
    """

    kind: str
    omega: float
    param: float
    multipliers: np.ndarray
    state: np.ndarray
    index: int
    angle: float | None = None
    normal_form: NormalForm | None = None
    period: float = 2.0 * math.pi
    event: object = field(default=None, repr=False, compare=False)
    max_eps: float = math.nan
    max_disk: float = math.nan
    record: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def frequency_ratio(self) -> float | None:
        """NS: angle / (2 pi), the torus frequency over the forcing frequency; else None."""
        return None if self.angle is None else self.angle / (2 * math.pi)

    @property
    def criticality(self) -> str | None:
        """The normal form's verdict ("supercritical", "subcritical", "degenerate"; a fold
        "nondegenerate" or "degenerate"); None when not computed."""
        return None if self.normal_form is None else self.normal_form.criticality

    @property
    def coefficient(self) -> float | None:
        """The normal-form coefficient (c for PD, d for NS, a for LP; :attr:`definition`)."""
        return None if self.normal_form is None else self.normal_form.coefficient

    @property
    def coefficient_name(self) -> str | None:
        """Name of :attr:`coefficient`: "c", "d" or "a"."""
        return None if self.normal_form is None else self.normal_form.name

    @property
    def coefficient_error(self) -> float | None:
        """Estimated error of :attr:`coefficient` (from a second difference step)."""
        return None if self.normal_form is None else self.normal_form.error

    @property
    def matcont(self) -> str:
        """What MATCONT would have labelled this point ("NS" also for a neutral saddle)."""
        return getattr(self.event, "matcont", "")

    @property
    def marker(self) -> str:
        """Matplotlib marker of this kind in figures."""
        return getattr(self.event, "marker", "x")

    @property
    def definition(self) -> str:
        """What ``coefficient`` means."""
        return DEFINITIONS.get(self.coefficient_name or "", "")

    @property
    def stable_side(self) -> str:
        """Plain-language consequence of the criticality."""
        return {
            "supercritical": "a small stable orbit (torus / period-2) grows from the point",
            "subcritical": "an unstable orbit shrinks onto the point; beyond it the motion jumps",
            "degenerate": "the coefficient vanishes within its error: higher order decides",
            "nondegenerate": "a fold: two orbits meet and vanish",
        }.get(self.criticality or "", "")


@dataclass
class Branch:
    """A continued branch of periodic orbits with its special points.

    Attributes
    ----------
    parameter : str
        Name of the continuation parameter ("omega_bar" or a Table 1 group).
    attrs : dict
        Provenance written into the Dataset's attributes (the rotor's parameters, ...).
    points : list of BranchPoint
        The converged points in the order computed.
    events : list of Bifurcation
        Every located special point in the order met (bifurcations, neutral saddles, user
        events).
    status, message : str
        How and where the branch ended.
    newton_iterations, monodromy_evaluations, nsteps : int
        Work done; RK4 steps per orbit at the end.
    criticality_evaluations : int
        Monodromy evaluations spent on normal forms.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> br = lr.continue_periodic(lr.presets.paper().variant("empty"), 2.0, 2.2)
    >>> br.status, br.parameter, bool(br.stable.all()), round(float(br.omega[-1]), 3)
    ('completed', 'omega_bar', True, 2.2)
    >>> ds = br.to_dataset()  # to_netcdf("branch.nc")
    >>> fig = br.plot()  # fig. 4 left
    """

    parameter: str
    attrs: dict = field(default_factory=dict)
    points: list = field(default_factory=list)
    events: list = field(default_factory=list)
    status: str = "running"
    message: str = ""
    newton_iterations: int = 0
    monodromy_evaluations: int = 0
    nsteps: int = 0
    criticality_evaluations: int = 0

    @property
    def bifurcations(self) -> list:
        """The located bifurcation points (NS, PD, LP, user kinds), in the order met."""
        return [b for b in self.events if b.kind != "neutral_saddle"]

    @property
    def neutral_saddles(self) -> list:
        """Zeros of the NS test function with a real pair mu_1 mu_2 = 1 (not NS points)."""
        return [b for b in self.events if b.kind == "neutral_saddle"]

    def _column(self, name: str) -> np.ndarray:
        return np.array([getattr(q, name) for q in self.points])

    param = property(lambda self: self._column("param"), doc="Continuation parameter.")
    omega = property(lambda self: self._column("omega_bar"), doc="omega_bar of every point.")
    multipliers = property(lambda self: self._column("multipliers"), doc="Floquet multipliers.")
    stable = property(lambda self: self._column("stable"), doc="Stability of every point.")
    max_eps = property(lambda self: self._column("max_eps"), doc="Max journal eccentricity.")
    max_disk = property(lambda self: self._column("max_disk"), doc="Max disk radius / C.")
    period = property(lambda self: self._column("period"), doc="Orbit length in tau.")

    def to_dataset(self):
        """The branch as an xarray Dataset (special points in their own dimension).

        Returns
        -------
        xarray.Dataset
            On ``point``: ``omega_bar``, ``stable``, ``max_eps_B``, ``max_disk`` (clearances),
            ``period`` and the multipliers, and ``record_<name>`` for every other name the
            problem records; the special points on ``special`` (``bif_kind``,
            ``bif_omega_bar``, criticality, MATCONT's label); status, message and the rotor's
            parameters in the attributes.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> br = lr.continue_periodic(lr.presets.paper().variant("empty"), 2.0, 2.2)
        >>> ds = br.to_dataset()
        >>> ds.attrs["status"], ds["omega_bar"].dims
        ('completed', ('point',))
        """
        import xarray as xr

        mu = self.multipliers
        if mu.ndim != 2:  # a branch without points is a result too: empty (point, mode) arrays
            mu = np.zeros((len(self.points), 0), dtype=complex)
        z0 = np.array([q.zs[0] for q in self.points]).reshape(len(self.points), -1) if (
            self.points) else np.zeros((0, 0))  # fmt: skip
        ds = xr.Dataset(
            {
                "omega_bar": ("point", self.omega, {"units": "1"}),
                "stable": ("point", self.stable.astype(np.int8), {"units": "1"}),
                "max_eps_B": ("point", self.max_eps, {"units": "1"}),
                "max_disk": ("point", self.max_disk, {"units": "1", "long_name": "max |x_D| / C"}),
                "period": (
                    "point",
                    self.period,
                    {"units": "1", "long_name": "orbit length in tau"},
                ),
                "multiplier_real": (("point", "mode"), mu.real),
                "multiplier_imag": (("point", "mode"), mu.imag),
                "state0": (("point", "state"), z0),
            },
            coords={"param": ("point", self.param, {"long_name": self.parameter})},
        )
        extra = sorted({k for q in self.points for k in q.record} - set(_RECORDED))
        for k in extra:  # what the problem records beyond the columns above
            ds[f"record_{k}"] = ("point", np.array([q.record.get(k, np.nan) for q in self.points]))
        if self.events:
            _special(ds, self.events)
        ds.attrs.update(
            parameter=self.parameter, status=self.status, message=self.message,
            newton_iterations=self.newton_iterations,
            monodromy_evaluations=self.monodromy_evaluations,
        )  # fmt: skip
        ds.attrs.update(self.attrs)
        return ds

    def plot(self, ax=None, label=None, style=None, measure="max_disk"):
        """Fig. 4 left: amplitude against the parameter; solid stable, dashed unstable.

        The special points are marked (:func:`liquidrotor.plots.plot_branch`, which also takes
        ``units``).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Draw into it (several branches on one axes).
        label : str, optional
            Legend name of the curve.
        style : dict, optional
            Line properties; ``color`` is used.
        measure : {"max_disk", "max_eps"}, optional
            Amplitude on the vertical axis: max disk radius / C or max journal eccentricity.

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> import liquidrotor as lr
        >>> br = lr.continue_periodic(lr.presets.paper().variant("empty"), 2.0, 2.2)
        >>> br.plot(measure="max_eps").axes[0].get_ylabel()
        'max ε_B [-]'
        """
        from ..plots import plot_branch

        return plot_branch(self, ax=ax, label=label, style=style, measure=measure)


def _special(ds, events) -> None:
    """The special points as variables on a ``special`` dimension."""

    def col(fn, fill):
        return np.array([fill if fn(x) is None else fn(x) for x in events])

    ds["bif_kind"] = ("special", np.array([x.kind for x in events]))
    ds["bif_omega_bar"] = ("special", np.array([x.omega for x in events]))
    ds["bif_param"] = ("special", np.array([x.param for x in events]))
    ds["bif_angle"] = ("special", col(lambda x: x.angle, -1.0),
                       {"long_name": "arg of the critical pair (NS), -1 otherwise"})  # fmt: skip
    ds["bif_criticality"] = ("special", col(lambda x: x.criticality, ""))
    ds["bif_coefficient"] = (
        "special", col(lambda x: x.coefficient, np.nan),
        {"long_name": "normal-form coefficient (a: LP, c: PD, d: NS; see bif_coefficient_name)",
         "definition": "; ".join(f"{k}: {v}" for k, v in DEFINITIONS.items() if k != "l1")},
    )  # fmt: skip
    ds["bif_coefficient_name"] = ("special", col(lambda x: x.coefficient_name, ""))
    ds["bif_coefficient_error"] = ("special", col(lambda x: x.coefficient_error, np.nan))
    ds["bif_matcont"] = (
        "special",
        np.array([x.matcont for x in events]),
        {"long_name": "label MATCONT's cycle test functions would give"},
    )


@dataclass(frozen=True)
class CurvePoint:
    """One point of a codim-2 curve: parameters, state, multipliers, critical angle.

    Attributes
    ----------
    l1, l2 : float
        The two parameters (l1 usually omega_bar).
    state : numpy.ndarray
        State at tau = 0 of the orbit at the point.
    multipliers : numpy.ndarray
        Floquet multipliers, by descending modulus.
    monodromy : numpy.ndarray
        Jacobian of the period map.
    angle : float or None
        NS: arg of the critical pair, rad; None for PD and LP.
    tangent : numpy.ndarray
        Unit tangent of the curve.
    newton_iterations : int
        Corrector iterations of this point.
    X : numpy.ndarray
        The continuation vector.
    """

    l1: float
    l2: float
    state: np.ndarray
    multipliers: np.ndarray
    monodromy: np.ndarray
    angle: float | None
    tangent: np.ndarray
    newton_iterations: int
    X: np.ndarray

    @property
    def unstable(self) -> int:
        """Multipliers outside the unit circle."""
        return unstable_count(self.multipliers)


@dataclass
class Codim2Curve:
    """A curve of NS, PD or LP points in two parameters.

    Attributes
    ----------
    kind : str
        "NS", "PD" or "LP".
    names : tuple of str
        The two parameters' names, e.g. ("omega_bar", "sigma").
    l1, l2 : list of float
        The two parameters along the curve.
    angle : list of float
        NS angle theta (rad) along the curve (empty for PD/LP).
    states : list of numpy.ndarray
        The orbit's state at tau = 0 at every point.
    events : list of tuple
        ("turn", l1, l2, which parameter), ("resonance 1:k", l1, l2, "") in the order met.
    status, message : str
        How and where the curve ended.
    monodromy_evaluations : int
        Work done.
    attrs : dict
        Provenance written into the Dataset's attributes (the rotor's parameters, ...).

    Examples
    --------
    Built by :func:`liquidrotor.continue_ns_curve` (fig. 4 right); by hand:

    >>> c = Codim2Curve("NS", ("omega_bar", "sigma"), l1=[5.6, 5.7], l2=[1.0, 1.1],
    ...                 angle=[1.2, 1.25], status="completed")
    >>> w, s, th = c.arrays()
    >>> w.tolist(), list(c.to_dataset().data_vars)
    ([5.6, 5.7], ['omega_bar', 'sigma', 'angle', 'frequency_ratio'])
    """

    kind: str
    names: tuple
    l1: list = field(default_factory=list)
    l2: list = field(default_factory=list)
    angle: list = field(default_factory=list)
    states: list = field(default_factory=list)
    events: list = field(default_factory=list)
    status: str = "running"
    message: str = ""
    monodromy_evaluations: int = 0
    attrs: dict = field(default_factory=dict)

    def arrays(self):
        """The curve as arrays.

        Returns
        -------
        tuple of numpy.ndarray
            (l1, l2, angle); angle is empty for PD and LP curves.

        Examples
        --------
        >>> Codim2Curve("PD", ("omega_bar", "sigma"), l1=[4.0], l2=[2.0]).arrays()[2].size
        0
        """
        return np.array(self.l1), np.array(self.l2), np.array(self.angle)

    def to_dataset(self):
        """The curve as an xarray Dataset.

        Returns
        -------
        xarray.Dataset
            The two parameters (and for NS the angle, rad, and the frequency ratio) on
            ``point``, the events on ``event``; kind, status and message in the attributes.

        Examples
        --------
        >>> c = Codim2Curve("PD", ("omega_bar", "sigma"), l1=[4.0, 4.1], l2=[2.0, 2.2],
        ...                 events=[("turn", 4.1, 2.2, "omega_bar")])
        >>> ds = c.to_dataset()
        >>> ds.attrs["kind"], ds["event_name"].values.tolist()
        ('PD', ['turn'])
        """
        import xarray as xr

        l1, l2, th = self.arrays()
        ds = xr.Dataset(
            {self.names[0]: ("point", l1), self.names[1]: ("point", l2)},
            attrs={"kind": self.kind, "status": self.status, "message": self.message,
                   "monodromy_evaluations": self.monodromy_evaluations},
        )  # fmt: skip
        if th.size:
            ds["angle"] = ("point", th, {"units": "rad"})
            ds["frequency_ratio"] = ("point", th / (2 * np.pi), {"units": "1"})
        if self.events:
            ds["event_name"] = ("event", np.array([e[0] for e in self.events]))
            ds["event_" + self.names[0]] = ("event", np.array([e[1] for e in self.events]))
            ds["event_" + self.names[1]] = ("event", np.array([e[2] for e in self.events]))
        ds.attrs.update(self.attrs)
        return ds

    def plot(self, ax=None, label=None, style=None):
        """Fig. 4 right: the curve in its two parameters, turns and resonances marked.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Draw into it.
        label : str, optional
            Legend name of the curve.
        style : dict, optional
            Line properties; ``color`` is used.

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> c = Codim2Curve("NS", ("omega_bar", "sigma"), l1=[5.6, 5.7], l2=[1.0, 1.1],
        ...                 angle=[1.2, 1.25], status="completed")
        >>> c.plot().axes[0].get_title()
        'curve of NS points'
        """
        from ..plots import plot_codim2

        return plot_codim2(self, ax=ax, label=label, style=style)
