"""Parameter studies at scale: sweeps of an analysis over a grid, a list or random samples, on Dask.

A sweep evaluates one named quantity of :mod:`liquidrotor.analyses.quantities` per point of a
parameter space for the chosen variants and stores all its outputs:

* ``onset``: the balanced rotor's onset speed and whirl ratio
  (:func:`~liquidrotor.balanced_stability`);
* ``first_bifurcation``: the first NS/PD/LP point of the periodic branch with its kind and
  frequency ratio (:func:`~liquidrotor.continue_periodic`);
* ``runup_onset``: the speed at which the run-up's disk envelope first exceeds a threshold;
* ``fixed_frequency``: an eigenfrequency on fixed bearings.

Points run as tasks on dask.distributed: by default a LocalCluster on this machine's cores,
or an existing cluster given by its scheduler address. The client writes every finished
point into a Zarr store at once (a single writer), with ``status`` (0 missing, 1 done,
2 failed) and the error message of failed points; ``resume=True`` computes only the points
that are not done. Killed workers are handled by Dask, which reruns their tasks elsewhere.
The store lays out a grid's points in the order its parameters were listed when it was made;
a resume that lists them in another order reads and writes them at their coordinates. One
sweep at a time computes into a store: it holds an ``flock`` on the store's ``.lock`` file.

A sweep is described by :class:`SweepSpec` or a TOML file::

    [sweep]
    analysis = "onset"                     # or first_bifurcation, runup_onset
    variants = ["empty", "filled", "equivalent_mass"]
    mode = "grid"                          # grid | list | random
    store = "results/sweep.zarr"
    rotor = "paper"                        # "paper" or the path of a rotor TOML file

    [parameters]                           # Dimensionless fields, or "mass_ratio" = m_R / m_D
    sigma = { start = 1.0, stop = 10.0, num = 8, scale = "log" }
    mass_ratio = [0.25, 0.5, 0.75, 1.0]

    [options]                              # passed to the analysis
    omega_min = 0.5
    omega_max = 10.0

A general rotor (a :class:`~liquidrotor.structure.Structure`: a structure file, or the object
itself through the API) is swept over its element parameters named by paths
(:mod:`liquidrotor.structure.paths`), with values in SI or with units; its analyses are those
of :mod:`liquidrotor.studies.structure_quantities` (``onset`` in Hz, ``modes``), and it has one
variant, ``structure``::

    [sweep]
    analysis = "onset"
    rotor = "bowl_rotor.toml"
    store = "results/clearance.zarr"

    [parameters]
    film.0.C = ["80 um", "100 um", "120 um"]   # dotted keys: a path per parameter
    "disk.bowl.m" = { start = 10.0, stop = 30.0, num = 5 }

    [options]
    f_min = 10.0                           # Hz
    f_max = 150.0
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import hashlib
import itertools
import json
import logging
import math
import os
import shutil
import stat
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

from ..analyses.quantities import QUANTITIES, Quantity, get_quantity
from ..errors import ParameterError, check_keys
from ..io import prepare_output_dir, read_toml
from ..model.parameters import VARIANTS, Dimensional, Dimensionless, numeric_fields

if TYPE_CHECKING:
    from ..structure import Structure

__all__ = ["STRUCTURE_VARIANT", "SweepSpec", "evaluate_batch", "evaluate_point", "load_spec",
           "sweep"]

log = logging.getLogger(__name__)

ERR_LEN = 300
#: Finished points are written to the store at least this often (s).
FLUSH_SECONDS = 0.5
#: Most points a sweep may have (variants x parameter points); beyond it the spec is refused.
MAX_POINTS = 1_000_000
#: Most values one parameter may take.
MAX_VALUES = 100_000
_MODES = ("grid", "list", "random")
#: The one variant of a general rotor (the structure as it is given).
STRUCTURE_VARIANT = "structure"


def _is_structure(rotor) -> bool:
    """Whether ``rotor`` is a general rotor (without importing the structure package first)."""
    assembly = sys.modules.get("liquidrotor.structure.assembly")  # no Structure without it
    return assembly is not None and isinstance(rotor, assembly.Structure)


def _quantity(analysis: str, general: bool) -> Quantity:
    """The named quantity of the paper's rotor or, ``general``, of a general rotor."""
    if general:
        from .structure_quantities import get_structure_quantity

        return get_structure_quantity(analysis)
    return get_quantity(analysis)


def _spec_quantity(spec: SweepSpec) -> Quantity:
    """The quantity a sweep evaluates (of the paper's rotor or of a general rotor)."""
    return _quantity(spec.analysis, _is_structure(_base_rotor(spec.rotor)))


def _si_values(base, path: str, spec):
    """A general rotor's parameter: its path checked, its values (or range ends) in SI."""
    from ..structure.paths import get, value
    from ..units import is_quantity

    try:
        get(base, path)
    except ParameterError as exc:
        raise ParameterError(f"parameters: {exc}") from None

    def si(where: str, v):
        if isinstance(v, bool) or not (isinstance(v, int | float | str) or is_quantity(v)):
            return v  # refused by _values with its own message
        try:
            return value(base, path, v)
        except ParameterError as exc:
            msg = str(exc).removeprefix(f"{path}: ")
            raise ParameterError(f"parameters.{path}{where}: {msg}") from None

    if isinstance(spec, dict):
        return {k: si(f".{k}", v) if k in ("start", "stop") else v for k, v in spec.items()}
    if isinstance(spec, list | tuple):
        return [si(f"[{i}]", v) for i, v in enumerate(spec)]
    return spec


@dataclass(frozen=True)
class SweepSpec:
    """A parameter study (validated on construction).

    Parameters
    ----------
    analysis : str
        A quantity of :mod:`liquidrotor.analyses.quantities` (``onset``,
        ``first_bifurcation``, ``runup_onset``, ``fixed_frequency``), or for a general rotor
        of :mod:`liquidrotor.studies.structure_quantities` (``onset``, ``modes``).
    parameters : dict
        name -> list of values, or {start, stop, num, scale} ("lin" or "log").
        Names are Dimensionless fields or ``mass_ratio`` (m_R / m_D of the dimensional rotor),
        or, for a general rotor, element paths.
    mode : str
        ``grid`` (outer product), ``list`` (equal-length lists zipped) or ``random``
        (``samples`` uniform draws within each parameter's [min, max], log-uniform for "log").
    variants : tuple of str, optional
        Names of :data:`liquidrotor.VARIANTS` to evaluate (default: all of them); a general
        rotor has the one variant ``"structure"`` (its default).
    rotor : str or Structure
        "paper" (the built-in default), a rotor TOML path (the paper's rotor or a general
        rotor's tables), or a :class:`~liquidrotor.structure.Structure`. The parameters of a
        general rotor are element paths (``film.0.C``, ``disk.bowl.m``;
        :mod:`liquidrotor.structure.paths`) with values in SI or with units (``"80 um"``,
        converted to SI in the spec and the store).
    store : str
        Zarr directory of the results.
    options : dict
        Options of the quantity (omega_min, omega_max, threshold, t_end, ...); an unknown
        option is refused.
    samples, seed : int
        For ``random`` mode.

    Raises
    ------
    ParameterError
        For an unknown quantity, option, parameter, element path or variant (with a suggestion),
        a value of the wrong type, or a sweep of more than ``MAX_POINTS`` points; and, checked
        against the rotor before anything runs: a missing or bad rotor file, a variant the
        rotor does not have or listed twice, a parameter value the rotor refuses (every point
        of a sweep of up to ``CHECK_ALL_POINTS`` points, a sample and the extremes of a larger
        one), options the analysis refuses (a speed range, scan size, kind, index, or run-up
        size).

    Examples
    --------
    >>> spec = SweepSpec("onset", {"sigma": {"start": 1, "stop": 10, "num": 3, "scale": "log"}},
    ...                  variants=["empty"])
    >>> [round(float(p["sigma"]), 3) for p in spec.points()[1]]
    [1.0, 3.162, 10.0]
    """

    analysis: str
    parameters: dict
    mode: str = "grid"
    variants: tuple | None = None
    rotor: str | Structure = "paper"
    store: str = "results/sweep.zarr"
    options: dict = field(default_factory=dict)
    samples: int = 16
    seed: int = 0

    def __post_init__(self) -> None:
        if not isinstance(self.analysis, str):
            raise ParameterError(f"analysis must be a quantity name, got {self.analysis!r}")
        for name in ("mode", "store"):
            if not isinstance(getattr(self, name), str):
                raise ParameterError(f"{name} must be text, got {getattr(self, name)!r}")
        general = _is_structure(self.rotor)
        if not general and not isinstance(self.rotor, str):
            raise ParameterError(f"rotor must be 'paper', a rotor file's path or a Structure, "
                                 f"got {type(self.rotor).__name__}")  # fmt: skip
        if not general and self.rotor != "paper":  # a file: read to tell its kind
            general = _is_structure(_base_rotor(self.rotor))
        quantity = _quantity(self.analysis, general)
        if not isinstance(self.options, dict):
            raise ParameterError(f"options must be a table, got {self.options!r}")
        quantity.check_options(self.options)
        if self.mode not in _MODES:
            raise ParameterError(f"mode must be one of {_MODES}, got {self.mode!r}")
        if not isinstance(self.parameters, dict) or not self.parameters:
            raise ParameterError("parameters: give at least one parameter to sweep (a table)")
        self._check_variants(general)
        if not self.store.strip() or Path(self.store).name in ("", ".", ".."):
            raise ParameterError(
                f"store must name the sweep's Zarr folder (e.g. 'results/sweep.zarr'), "
                f"got {self.store!r}"
            )
        for name in ("samples", "seed"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v <= 2**63 - 1:
                raise ParameterError(f"{name} must be a non-negative integer, got {v!r}")
        if general:  # element paths, their values in SI
            base = _base_rotor(self.rotor)
            object.__setattr__(self, "parameters", {
                k: _si_values(base, k, v) for k, v in self.parameters.items()})  # fmt: skip
        else:
            check_keys("parameters", self.parameters,
                       [*numeric_fields(Dimensionless), "mass_ratio"])  # fmt: skip
        sizes = [len(_values(k, v)) for k, v in self.parameters.items()]  # validates each
        if self.mode == "list" and len(set(sizes)) != 1:
            raise ParameterError("mode 'list' needs parameter lists of equal length")
        if self.mode == "random" and not 1 <= self.samples <= MAX_POINTS:
            raise ParameterError(f"samples must be in 1..{MAX_POINTS}, got {self.samples}")
        n = {"grid": math.prod(sizes), "list": sizes[0], "random": self.samples}[self.mode]
        if n * len(self.variants) > MAX_POINTS:
            raise ParameterError(
                f"the sweep has {n * len(self.variants):,} points, more than {MAX_POINTS:,}: "
                "split it or use mode = 'random'"
            )
        _check_against_rotor(self)

    def _check_variants(self, general: bool) -> None:
        """The variants: the paper's names, or the general rotor's one (``structure``)."""
        known = (STRUCTURE_VARIANT,) if general else VARIANTS
        if self.variants is None:
            object.__setattr__(self, "variants", known)
        if isinstance(self.variants, str) or not isinstance(self.variants, list | tuple):
            raise ParameterError(f"variants must be a list of names, got {self.variants!r}")
        object.__setattr__(self, "variants", tuple(self.variants))
        if not self.variants:
            raise ParameterError("variants: give at least one variant")
        for k, v in enumerate(self.variants):
            if not isinstance(v, str) or v not in known:
                if general:
                    raise ParameterError(f"variants: a general rotor has the one variant "
                                         f"{STRUCTURE_VARIANT!r}: leave variants out, "
                                         f"got {v!r}")  # fmt: skip
                raise ParameterError(f"variants: {v!r} is not one of {VARIANTS}")
            if v in self.variants[:k]:
                raise ParameterError(f"variants: {v!r} is listed twice")

    @property
    def size(self) -> int:
        """Number of points of the sweep: variants times parameter points.

        Returns
        -------
        int
            ``len(variants) * len(points()[1])``, without building the points.

        Examples
        --------
        >>> SweepSpec("onset", {"sigma": [1.0, 2.0], "k_D": [15.0, 20.0, 25.0]},
        ...           variants=["empty", "filled"]).size
        12
        """
        sizes = [len(_values(k, v)) for k, v in self.parameters.items()]
        n = {"grid": math.prod(sizes), "list": sizes[0], "random": self.samples}[self.mode]
        return n * len(self.variants)

    def points(self) -> tuple[dict[str, np.ndarray], list[dict]]:
        """Coordinates of the sweep and the list of parameter dictionaries, in store order.

        Returns
        -------
        tuple
            (coordinates: name -> values, points: one dict name -> value per point).

        Examples
        --------
        >>> spec = SweepSpec("onset", {"sigma": [1.0, 2.0], "mass_ratio": [0.5]},
        ...                  store="map.zarr")
        >>> coords, points = spec.points()
        >>> coords["sigma"].tolist(), len(points)
        ([1.0, 2.0], 2)
        """
        names = list(self.parameters)
        vals = {k: _values(k, v) for k, v in self.parameters.items()}
        if self.mode == "grid":
            combos = itertools.product(*(vals[k] for k in names))
            return vals, [dict(zip(names, c, strict=True)) for c in combos]
        if self.mode == "list":
            n = len(vals[names[0]])
            return {"sample": np.arange(n), **vals}, [
                {k: vals[k][i] for k in names} for i in range(n)
            ]
        rng = np.random.default_rng(self.seed)
        out = {}
        for k, v in self.parameters.items():
            lo, hi = float(np.min(vals[k])), float(np.max(vals[k]))
            log_ = isinstance(v, dict) and v.get("scale", "lin") == "log"
            u = rng.uniform(0.0, 1.0, self.samples)
            out[k] = lo * (hi / lo) ** u if log_ else lo + (hi - lo) * u
        return {"sample": np.arange(self.samples), **out}, [
            {k: out[k][i] for k in names} for i in range(self.samples)
        ]


def _number(where: str, v) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise ParameterError(f"{where} must be a number, got {v!r}")
    try:
        f = float(v)
    except OverflowError:
        raise ParameterError(f"{where} = {v} is too large") from None
    if not math.isfinite(f):
        raise ParameterError(f"{where} must be finite, got {v!r}")
    return f


def _values(name: str, spec) -> np.ndarray:
    where = f"parameters.{name}"
    if isinstance(spec, dict):
        check_keys(where, spec, ["start", "stop", "num", "scale"], ["start", "stop", "num"])
        scale = spec.get("scale", "lin")
        if scale not in ("lin", "log"):
            raise ParameterError(f"{where}: scale must be 'lin' or 'log', got {scale!r}")
        num = spec["num"]
        if isinstance(num, bool) or not isinstance(num, int) or not 1 <= num <= MAX_VALUES:
            raise ParameterError(f"{where}: num must be an integer in 1..{MAX_VALUES}, got {num!r}")
        a, b = _number(f"{where}.start", spec["start"]), _number(f"{where}.stop", spec["stop"])
        if scale == "log":
            if a <= 0 or b <= 0:
                raise ParameterError(f"{where}: a log scale needs positive start and stop")
            return np.geomspace(a, b, num)
        return np.linspace(a, b, num)
    if not isinstance(spec, list | tuple | np.ndarray):
        raise ParameterError(f"{where}: give a list of values or a table start/stop/num")
    if len(spec) == 0 or len(spec) > MAX_VALUES:
        raise ParameterError(f"{where}: needs 1..{MAX_VALUES} values, got {len(spec)}")
    return np.array([_number(f"{where}[{i}]", v) for i, v in enumerate(spec)])


def load_spec(path: str | os.PathLike) -> SweepSpec:
    """Read a sweep specification from TOML (see the module docstring).

    Parameters
    ----------
    path : path
        The TOML file.

    Returns
    -------
    SweepSpec

    Raises
    ------
    FileNotFoundError
        If there is no such file.
    ParameterError
        Naming the file, the table and the key of anything that is not allowed.

    Examples
    --------
    >>> spec = load_spec("docs/sweep_example.toml")
    >>> spec.analysis, spec.mode
    ('onset', 'grid')
    """
    path = Path(path)
    data = read_toml(path, "sweep spec")
    check_keys(str(path), data, ["sweep", "parameters", "options"])
    top = data.get("sweep", {})
    if not isinstance(top, dict):
        raise ParameterError(f"{path}: [sweep] must be a table")
    allowed = [
        f.name for f in dataclasses.fields(SweepSpec) if f.name not in ("parameters", "options")
    ]
    check_keys(f"{path}: [sweep]", top, allowed, ["analysis"])
    try:
        return SweepSpec(
            parameters=_flat(data.get("parameters", {})), options=data.get("options", {}), **top
        )
    except ParameterError as exc:
        raise ParameterError(f"{path}: {exc}") from None


_RANGE_KEYS = frozenset(("start", "stop", "num", "scale"))


def _flat(parameters, prefix: str = ""):
    """The ``[parameters]`` table with TOML's dotted keys joined again: ``film.0.C = [...]``
    parses as nested tables {film: {0: {C: [...]}}}, the path ``film.0.C``. A table whose keys
    are a range's (start, stop, num, scale) is a value."""
    if not isinstance(parameters, dict):
        return parameters
    out = {}
    for k, v in parameters.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict) and v and not set(v) <= _RANGE_KEYS:
            out.update(_flat(v, f"{name}."))
        else:
            out[name] = v
    return out


# ------------------------------------------------------------------ one point
def _base_rotor(spec_rotor):
    """The sweep's rotor: the default one, a rotor file (read once per file version), or the
    general rotor given as an object."""
    if not isinstance(spec_rotor, str):
        return spec_rotor  # a Structure (SweepSpec checked it)
    if spec_rotor == "paper":
        return _rotor_of("paper", 0.0)
    if spec_rotor.startswith("example:"):  # a shipped example rotor (liquidrotor example)
        from ..model import presets

        path = Path(str(presets.example_toml(spec_rotor[len("example:"):])))
    else:
        path = Path(spec_rotor)
    if not path.is_file():
        raise ParameterError(
            f"rotor: no rotor file {spec_rotor!r} (give 'paper', example:<name> or the path of "
            "a rotor TOML file)"
        )
    try:
        return _rotor_of(str(path.resolve()), path.stat().st_mtime)
    except ParameterError as exc:
        raise ParameterError(f"rotor {spec_rotor}: {exc}") from None
    except (OSError, ValueError, TypeError) as exc:
        raise ParameterError(f"rotor {spec_rotor}: {type(exc).__name__}: {exc}") from None


@functools.lru_cache(maxsize=8)
def _rotor_of(name: str, mtime: float):
    from ..io import load_rotor
    from ..model import presets

    return presets.paper() if name == "paper" else load_rotor(name)


def _apply(base, variant: str, params: dict):
    p = base
    if "mass_ratio" in params:
        if not isinstance(p, Dimensional):
            raise ParameterError("mass_ratio needs a dimensional rotor")
        p = p.with_ring(m_R=float(params["mass_ratio"]) * p.m_D)
    p = p.variant(variant)
    q = p.to_dimensionless()
    rest = {k: float(v) for k, v in params.items() if k != "mass_ratio"}
    if rest:
        q = q.replace(**rest)
    return p, q


#: Sweeps of at most this many points (variants x parameter points) are checked point by point
#: before they start; larger ones on an even sample of their points and at every parameter's
#: extremes (the rest is checked as each point runs, and a failure is recorded).
CHECK_ALL_POINTS = 200
#: Most scan points of the ``onset`` quantity's stability scan (option ``n``).
MAX_SCAN = 100_000


def _check_against_rotor(spec: SweepSpec) -> None:
    """The whole spec against its rotor, before anything runs: the rotor file, each variant,
    the parameter values through the rotor's own validation and the options through the
    analysis' own checks; ParameterError naming the key otherwise."""
    base = _base_rotor(spec.rotor)
    if _is_structure(base):
        _check_against_structure(spec, base)
        return
    quantity = QUANTITIES[spec.analysis]
    for v in spec.variants:
        try:
            base.variant(v)
        except ParameterError as exc:
            raise ParameterError(f"variants: {v!r}: {exc}") from None
    if "mass_ratio" in spec.parameters and not isinstance(base, Dimensional):
        raise ParameterError(
            "parameters.mass_ratio needs a [dimensional] rotor (m_R / m_D of its SI masses)"
        )
    if quantity.dimensional and set(spec.parameters) - {"mass_ratio"}:
        bad = sorted(set(spec.parameters) - {"mass_ratio"})
        raise ParameterError(
            f"parameters: {spec.analysis} sweeps dimensional rotors: use mass_ratio only, "
            f"not {', '.join(bad)}"
        )
    for variant in spec.variants:
        for params in _points_to_check(spec):
            try:
                _apply(base, variant, params)
            except ParameterError as exc:
                at = ", ".join(f"{k} = {float(x):g}" for k, x in params.items())
                raise ParameterError(f"parameters: at {at} ({variant}): {exc}") from None
    _check_options(spec, base)


def _check_against_structure(spec: SweepSpec, base) -> None:
    """A general rotor's spec: every point's structure built (its paths replaced, validated)
    and the options checked by the quantity against the rotor."""
    from ..structure.paths import replace

    for params in _points_to_check(spec):
        try:
            replace(base, params)
        except ParameterError as exc:
            at = ", ".join(f"{k} = {float(x):g}" for k, x in params.items())
            raise ParameterError(f"parameters: at {at}: {exc}") from None
    _spec_quantity(spec).check(base, spec.options)


def _points_to_check(spec: SweepSpec) -> list[dict]:
    """Every point of a small sweep; of a large one a sample and each parameter's extremes."""
    vals = {k: _values(k, v) for k, v in spec.parameters.items()}
    if spec.size <= CHECK_ALL_POINTS:
        return spec.points()[1]
    if spec.mode == "list":
        n = len(next(iter(vals.values())))
        step = max(1, n * len(spec.variants) // CHECK_ALL_POINTS)
        return [{k: v[i] for k, v in vals.items()} for i in range(0, n, step)]
    # grid, random: the points lie in the box of each parameter's [min, max]
    first = {k: v[0] for k, v in vals.items()}
    out = [first | {k: x} for k, v in vals.items() for x in (v.min(), v.max())]
    corners = itertools.product(*((v.min(), v.max()) for v in vals.values()))
    return out + [dict(zip(vals, c, strict=True)) for c in itertools.islice(corners, 64)]


def _check_options(spec: SweepSpec, base) -> None:
    """The quantity's options as its analysis would check them, without running it."""
    opts = QUANTITIES[spec.analysis].check_options(spec.options)

    def positive(name: str) -> float:
        v = float(opts[name])
        if not (math.isfinite(v) and v > 0.0):
            raise ParameterError(f"options.{name} must be a finite number > 0, got {v!r}")
        return v

    if "omega_min" in opts:
        lo, hi = positive("omega_min"), positive("omega_max")
        if not hi > lo:
            raise ParameterError(f"options.omega_max = {hi!r} must be > omega_min = {lo!r}")
    if spec.analysis == "onset":
        n = opts["n"]
        if not 2 <= n <= MAX_SCAN:
            raise ParameterError(f"options.n (scan points) must be in 2..{MAX_SCAN:,}, got {n!r}")
    elif spec.analysis == "first_bifurcation":
        from ..continuation.kinds import KINDS

        kind = opts["kind"]
        if kind is not None and (not isinstance(kind, str) or kind not in KINDS):
            raise ParameterError(
                f"options.kind must be one of {sorted(KINDS)} (or left out for the first), "
                f"got {kind!r}"
            )
    elif spec.analysis == "fixed_frequency":
        from ..analyses.linear import fixed_bearing_frequencies

        index = opts["index"]
        most = max(len(fixed_bearing_frequencies(base.variant(v))) for v in spec.variants)
        if not 0 <= index < most:
            raise ParameterError(
                f"options.index must be in 0..{most - 1} for these variants, got {index!r}"
            )
    elif spec.analysis == "runup_onset":
        _check_runup_options(spec, base, positive("t_end"), positive("fs_out"))
        positive("threshold")


def _check_runup_options(spec: SweepSpec, base, t_end: float, fs_out: float) -> None:
    """The run-up's own checks of ``runup_onset``'s t_end and fs_out (its options class, the
    speed profile and the size of its results), without integrating."""
    import inspect

    from ..analyses import runup as run

    defaults = inspect.signature(run.runup).parameters
    f0, rate = defaults["f0"].default, defaults["rate"].default
    try:
        opts = run.RunupOptions(fs_out=fs_out, snapshots=())
        prof = run._speed_profile(None, f0, rate, t_end)
        for v in spec.variants:
            run._check_size(run._setup(base.variant(v), prof, opts, t_end, v))
    except ParameterError as exc:
        raise ParameterError(f"options (t_end = {t_end:g}, fs_out = {fs_out:g}): {exc}") from None


def evaluate_point(analysis: str, rotor: str, variant: str, params: dict, options: dict) -> dict:
    """Run one analysis at one point; never raises: failures return {"error": message}.

    Parameters
    ----------
    analysis : str
        A quantity name.
    rotor : str or Structure
        "paper", a rotor TOML path, or a general rotor.
    variant : str
        One of :data:`liquidrotor.VARIANTS` (a general rotor's is ``"structure"``).
    params : dict
        Parameter values of the point (Dimensionless fields, ``mass_ratio``; element paths of
        a general rotor, values in SI).
    options : dict
        Options of the quantity.

    Returns
    -------
    dict
        The quantity's outputs, ``error`` ("" when it worked) and ``seconds``.

    Examples
    --------
    >>> r = evaluate_point("fixed_frequency", "paper", "empty", {"k_D": 20.0}, {})
    >>> r["error"], round(r["fixed_omega_bar"], 3)
    ('', 4.69)
    """
    t0 = time.perf_counter()
    try:
        base = _base_rotor(rotor)
        if _is_structure(base):
            from ..structure.paths import replace

            out = _quantity(analysis, True).evaluate(replace(base, params), options)
            out["error"] = ""
            out["seconds"] = time.perf_counter() - t0
            return out
        quantity = get_quantity(analysis)
        p, q = _apply(base, variant, params)
        if quantity.dimensional and params and set(params) - {"mass_ratio"}:
            raise ValueError(f"{analysis} sweeps dimensional rotors: use mass_ratio only")
        out = quantity.evaluate(p if quantity.dimensional else q, options)
        out["error"] = ""
    except Exception as exc:  # a sweep records every failure and goes on
        out = {"error": f"{type(exc).__name__}: {exc}"[:ERR_LEN]}
    out["seconds"] = time.perf_counter() - t0
    return out


# ------------------------------------------------------------------ the store
#: Layout version of the Zarr store; a store of another layout cannot be resumed.
STORE_FORMAT = 3


def _fingerprint(spec: SweepSpec, coords: dict) -> dict:
    """Everything a stored result depends on: a resumed sweep must match it exactly."""
    from .._version import __version__
    from ..io import rotor_to_dict

    quantity = _spec_quantity(spec)
    base = _base_rotor(spec.rotor)
    return {
        "store_format": STORE_FORMAT,
        "analysis": spec.analysis,
        "liquidrotor_version": __version__,
        "analysis_code": analysis_code_digest(),
        "variants": list(spec.variants),
        "mode": spec.mode,
        "coordinates": {k: np.asarray(v).tolist() for k, v in coords.items()},
        "options": quantity.check_options(spec.options),
        "rotor": _structure_dict(base) if _is_structure(base) else rotor_to_dict(base),
        "samples": spec.samples,
        "seed": spec.seed,
    }


def _structure_dict(obj):
    """A general rotor as plain data for the fingerprint: every field of every element (the
    bearing models and materials too), each dataclass named by its class; floats by repr."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {"class": type(obj).__name__,
                **{f.name: _structure_dict(getattr(obj, f.name))
                   for f in dataclasses.fields(obj)}}  # fmt: skip
    if isinstance(obj, list | tuple):
        return [_structure_dict(v) for v in obj]
    if isinstance(obj, dict):
        return {str(k): _structure_dict(v) for k, v in obj.items()}
    if isinstance(obj, np.ndarray):
        return _structure_dict(obj.tolist())
    if isinstance(obj, float | np.floating):
        return repr(float(obj))
    if obj is None or isinstance(obj, bool | int | str):
        return obj
    return repr(obj)


#: The layers a sweep's quantities are computed by (an edit in any of them changes results).
ANALYSIS_LAYERS = ("analyses", "bearings", "continuation", "integrate", "model", "structure",
                   "studies/structure_quantities.py", "units.py")


@functools.cache
def analysis_code_digest() -> str:
    """SHA-256 (16 hex digits) of the source of the layers that compute a sweep's quantities.

    Stored in a sweep's fingerprint, so that a sweep is not resumed with an edited analysis
    (the package version alone does not change with an edit).

    Returns
    -------
    str
        The digest.

    Examples
    --------
    >>> len(analysis_code_digest())
    16
    """
    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256()
    for layer in ANALYSIS_LAYERS:
        files = [root / layer] if layer.endswith(".py") else sorted((root / layer).rglob("*.py"))
        for f in files:
            h.update(f.relative_to(root).as_posix().encode())
            h.update(f.read_bytes())
    return h.hexdigest()[:16]


def _differences(stored: dict, now: dict) -> list[str]:
    keys = sorted(set(stored) | set(now))
    return [k for k in keys if stored.get(k) != now.get(k)]


def _open_store(spec: SweepSpec, coords: dict, n_points: int, resume: bool):
    """The existing store (resume, checked against the spec) or a new one, made atomically."""
    import zarr

    path = Path(spec.store)
    prepare_output_dir(path.parent, expected_bytes=200 * n_points * len(spec.variants))
    _remove_stale_creations(path)
    shape = (len(spec.variants), n_points)
    finger = json.loads(json.dumps(_fingerprint(spec, coords)))  # as stored: JSON types
    if path.exists():
        if not resume:
            raise FileExistsError(f"{path} exists: pass resume=True to continue it, or remove it")
        try:
            root = zarr.open_group(str(path), mode="r+")
            stored = json.loads(root.attrs["spec"])
            ok_shape = tuple(root["status"].shape) == shape
        except (KeyError, ValueError, TypeError, OSError, FileNotFoundError) as exc:
            raise ParameterError(
                f"{path} is not a sweep store of this version ({type(exc).__name__}: {exc}); "
                "remove it to start again"
            ) from None
        diff = _differences(stored, finger)
        if diff or not ok_shape:
            raise ParameterError(
                f"{path}: the stored sweep was made with a different spec ({', '.join(diff)} "
                "differ); resuming would mix results: use another store or remove this one"
            )
        return root
    tmp = path.with_name(f".{path.name}.creating.{os.getpid()}")
    shutil.rmtree(tmp, ignore_errors=True)
    root = zarr.open_group(str(tmp), mode="w")
    root.attrs.update(spec=json.dumps(finger), analysis=spec.analysis)
    root.create_array("status", shape=shape, dtype="i1", fill_value=0)
    root.create_array("seconds", shape=shape, dtype="f8", fill_value=0.0)
    # text as variable-length UTF-8 (zarr v3 has a specification for it, not for fixed <U)
    root.create_array("error", shape=shape, dtype=str, fill_value="")
    for name, unit in _spec_quantity(spec).outputs.items():
        dt, fill = (str, "") if unit == "" else ("f8", math.nan)
        root.create_array(name, shape=shape, dtype=dt, fill_value=fill)
    for k, v in coords.items():
        root.create_array(f"coord_{k}", data=np.asarray(v))
    path.parent.mkdir(parents=True, exist_ok=True)
    os.replace(tmp, path)  # a store exists complete or not at all
    return zarr.open_group(str(path), mode="r+")


def _remove_stale_creations(path: Path) -> None:
    """Delete half-created stores of processes that died while creating them."""
    from ..io import process_alive

    for d in path.parent.glob(f".{path.name}.creating.*"):
        pid = d.name.rsplit(".", 1)[-1]
        if not pid.isdigit() or not process_alive(int(pid)):
            shutil.rmtree(d, ignore_errors=True)


def _to_dataset(spec: SweepSpec, root, coords: dict, points: list) -> xr.Dataset:
    nv = len(spec.variants)
    if spec.mode == "grid":
        names = list(spec.parameters)
        shape = (nv, *(len(coords[k]) for k in names))
        dims = ("variant", *names)
        cds = {k: coords[k] for k in names}
    else:
        shape = (nv, len(points))
        dims = ("variant", "sample")
        cds = {"sample": coords["sample"]}
    ds = xr.Dataset(coords={"variant": list(spec.variants), **cds})
    for k in spec.parameters:  # a general rotor's element paths carry their SI unit
        if "." in k and k in ds.variables:
            from ..structure.paths import unit_of

            ds[k].attrs["units"] = unit_of(k) or "1"
    if spec.mode != "grid":
        for k in spec.parameters:
            ds[k] = ("sample", np.asarray(coords[k]))
    outputs = _spec_quantity(spec).outputs
    units = {k: u for k, u in outputs.items() if u} | {"seconds": "s"}
    for name in (*outputs, "status", "error", "seconds"):
        values = np.asarray(root[name][...])
        if values.dtype.kind == "T":  # numpy's variable-length strings: NetCDF takes str
            values = values.astype(object).astype(str)
        ds[name] = (dims, values.reshape(shape))
        if name in units:
            ds[name].attrs["units"] = units[name]
    ds["status"].attrs["flag_meanings"] = "0 missing, 1 done, 2 failed"
    rotor = spec.rotor if isinstance(spec.rotor, str) else "a Structure given to the sweep"
    ds.attrs.update(analysis=spec.analysis, mode=spec.mode, rotor=rotor, store=spec.store)
    return ds


#: Points per Dask task at most: a task of several cheap points pays the scheduler's per-task
#: cost once; the tasks stay many enough (TASKS_PER_WORKER each) to balance the workers.
MAX_BATCH = 32
TASKS_PER_WORKER = 8


def evaluate_batch(analysis: str, rotor: str, items: list, options: dict) -> list[dict]:
    """:func:`evaluate_point` for a list of (variant, params): one Dask task for several points.

    Parameters
    ----------
    analysis, rotor : str
        As for :func:`evaluate_point`.
    items : list of (str, dict)
        (variant, parameter values) of each point.
    options : dict
        Options of the quantity.

    Returns
    -------
    list of dict
        One :func:`evaluate_point` result per item, in order.

    Examples
    --------
    >>> [r["error"] for r in evaluate_batch("fixed_frequency", "paper",
    ...                                     [("empty", {"k_D": 20.0}), ("empty", {})], {})]
    ['', '']
    """
    return [evaluate_point(analysis, rotor, v, params, options) for v, params in items]


def _submit(client, spec: SweepSpec, points: list, todo: list):
    """The missing points as Dask tasks of up to MAX_BATCH points; {key: their (i, j)}."""
    workers = max(1, len(client.scheduler_info().get("workers", {})))
    size = max(1, min(MAX_BATCH, len(todo) // (TASKS_PER_WORKER * workers)))
    chunks = [todo[k : k + size] for k in range(0, len(todo), size)]
    stamp = time.time_ns()
    futs = client.map(
        evaluate_batch, [spec.analysis] * len(chunks), [spec.rotor] * len(chunks),
        [[(spec.variants[i], points[j]) for i, j in c] for c in chunks],
        [spec.options] * len(chunks), pure=False,
        key=[f"points-{c[0][0]}-{c[0][1]}-{len(c)}-{stamp}" for c in chunks],
    )  # fmt: skip
    return futs, {f.key: c for f, c in zip(futs, chunks, strict=True)}


class _Writer:
    """Finished points into the store in batches (a Zarr write rewrites whole chunks: one per
    point cost milliseconds). A flush writes each touched row's span of every output, then the
    status last, so a point counts as done only once all its values are stored."""

    def __init__(self, root, names: tuple[str, ...]) -> None:
        self.root = root
        self.names = names
        self.buf = {n: np.asarray(root[n][...]).copy() for n in (*names, "status")}
        self.dirty: dict[int, list[int]] = {}
        self.last = time.perf_counter()

    def add(self, i: int, j: int, res: dict, status: int) -> None:
        for n in self.names:
            if n in res:
                self.buf[n][i, j] = res[n]
        self.buf["status"][i, j] = status
        self.dirty.setdefault(i, []).append(j)
        if time.perf_counter() - self.last > FLUSH_SECONDS:
            self.flush()

    def flush(self) -> None:
        for i, js in self.dirty.items():
            sl = slice(min(js), max(js) + 1)
            for n in (*self.names, "status"):  # status last
                self.root[n][i, sl] = self.buf[n][i, sl]
        self.dirty.clear()
        self.last = time.perf_counter()


# ------------------------------------------------------------------ driver
#: Seconds to wait for an existing scheduler before giving up.
CONNECT_TIMEOUT = 5.0


def _local_cluster(n_workers: int | None, log_level: int | None = None):
    """A quiet LocalCluster of single-threaded worker processes (the tests' clusters too)."""
    from dask.distributed import LocalCluster

    # no dashboard; the scheduler's HTTP server on a free local port, not 8787
    return LocalCluster(
        n_workers=n_workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
        dashboard_address=None, scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
        silence_logs=log_level or logging.CRITICAL,
    )  # fmt: skip


def _connect(scheduler: str | None, n_workers: int | None, log_level: int | None):
    """(client, cluster): a LocalCluster, or a client of the scheduler at that address."""
    from dask.distributed import Client

    if scheduler is None:
        cluster = _local_cluster(n_workers, log_level)
        return Client(cluster), cluster
    try:
        return Client(scheduler, timeout=CONNECT_TIMEOUT), None
    except (OSError, TimeoutError) as exc:
        raise ConnectionError(
            f"cannot reach the Dask scheduler at {scheduler} within {CONNECT_TIMEOUT:g} s "
            f"({type(exc).__name__}: {exc})"
        ) from None


#: Seconds a LocalCluster's worker process may take to end once its work is done (Dask's
#: default kills it after 4 s with a warning; an interpreter holding this package takes
#: seconds to exit on a loaded machine).
CLOSE_SECONDS = 60.0


async def _close_workers(workers, timeout: float) -> None:
    import asyncio

    await asyncio.gather(*(w.close(timeout=timeout) for w in workers))


def _close(client, cluster, wait: bool = False) -> None:
    """Close the client and a LocalCluster; ``wait``: let its workers end by themselves."""
    if cluster is not None and wait:
        try:
            cluster.sync(_close_workers, list(cluster.workers.values()), CLOSE_SECONDS)
        except (OSError, TimeoutError, RuntimeError) as exc:  # closed below all the same
            log.debug("closing the workers: %s", exc)
    client.close()
    if cluster is not None:
        cluster.close()


def sweep(
    spec: SweepSpec | str | os.PathLike,
    scheduler: str | None = None,
    resume: bool = False,
    progress: Callable[[int, int, int, int], None] | None = None,
    n_workers: int | None = None,
    log_level: int | None = logging.WARNING,
) -> xr.Dataset:
    """Run a parameter study on dask.distributed and return its results.

    Parameters
    ----------
    spec : SweepSpec or path
        The study, or the path of a sweep TOML file.
    scheduler : str, optional
        Address of an existing Dask scheduler; default a LocalCluster on this machine's cores.
    resume : bool
        Continue the sweep in ``spec.store``: only points not done are computed.
    progress : callable, optional
        Called as progress(done, failed, total, computed_this_run) after every finished point.
    n_workers : int, optional
        Workers of the LocalCluster (default: the number of cores).
    log_level : int or None
        Level of Dask's log messages that are shown (None: none).

    Returns
    -------
    xarray.Dataset
        Results over ("variant", *parameters) for a grid, ("variant", "sample") otherwise;
        ``status`` and ``error`` per point; ``attrs["computed_this_run"]``.

    Raises
    ------
    ParameterError
        For a bad spec, or a store made with a different spec when resuming.
    FileExistsError
        If the store exists and ``resume`` is False.
    OutputLocationError
        If the store's folder cannot take the results.
    ConnectionError
        If the scheduler cannot be reached within a few seconds (no store is created).
    RuntimeError
        At once, if another sweep is computing into the store (it holds the store's lock).

    Examples
    --------
    Not run as a doctest (``+SKIP``): the call starts a Dask LocalCluster whose worker
    processes take seconds to start; ``tests/test_sweeps.py`` runs sweeps.

    >>> import tempfile, pathlib
    >>> store = str(pathlib.Path(tempfile.mkdtemp()) / "s.zarr")
    >>> ds = sweep(SweepSpec("fixed_frequency", {"k_D": [10.0, 20.0]}, variants=["empty"],
    ...                      store=store), n_workers=1)  # doctest: +SKIP
    """
    if not isinstance(spec, SweepSpec):
        spec = load_spec(spec)
    order = list(spec.parameters)
    spec = _in_store_order(spec)  # a resumed grid keeps its store's layout of the points
    coords, points = spec.points()
    lock = None
    try:
        # a stored sweep is checked before any worker starts; a new store is made only once
        # the scheduler answered, so that an unreachable one leaves nothing behind
        root = None
        if Path(spec.store).exists():
            root = _open_store(spec, coords, len(points), resume)
            lock = _lock(Path(spec.store))
        if root is not None and bool((np.asarray(root["status"][...]) == 1).all()):
            return _result(spec, root, coords, points, order, 0)  # nothing left to compute
        with _dask_logs(log_level):
            client, cluster = _connect(scheduler, n_workers, log_level)
            try:
                if root is None:
                    root = _open_store(spec, coords, len(points), resume)
                    lock = _lock(Path(spec.store))
            except BaseException:
                _close(client, cluster)
                raise
            computed = _compute(client, cluster, spec, root, points, progress)
        return _result(spec, root, coords, points, order, computed)
    finally:
        if lock is not None:
            os.close(lock)  # releases the lock


def _compute(client, cluster, spec: SweepSpec, root, points: list, progress) -> int:
    """The points of the store that are not done, on the cluster; the number computed."""
    from dask.distributed import as_completed

    status = np.asarray(root["status"][...])
    todo = [
        (i, j) for i in range(len(spec.variants)) for j in range(len(points)) if status[i, j] != 1
    ]
    total = status.size
    done = int((status == 1).sum())
    failed = 0
    computed = 0
    finished = False
    try:
        if progress is not None:
            progress(done, failed, total, computed)
        outputs = tuple(_spec_quantity(spec).outputs)
        writer = _Writer(root, (*outputs, "error", "seconds"))
        futs, where = _submit(client, spec, points, todo)
        # results travel in batches (one round trip for all that finished meanwhile)
        for batch in as_completed(futs, with_results=True).batches():
            for fut, results in batch:
                for (i, j), res in zip(where[fut.key], results, strict=True):
                    ok = not res["error"]
                    writer.add(i, j, res, 1 if ok else 2)
                    computed += 1
                    done += ok
                    failed += not ok
            if progress is not None:
                progress(done, failed, total, computed)
        finished = True
    finally:
        if "writer" in locals():
            writer.flush()  # what finished is kept, also on Ctrl-C or a lost worker
        _close(client, cluster, wait=finished)
    return computed


def _result(spec: SweepSpec, root, coords: dict, points: list, order: list, computed: int):
    """The store as a Dataset, its parameter dimensions in the order the caller listed them."""
    ds = _to_dataset(spec, root, coords, points)
    if spec.mode == "grid":
        ds = ds.transpose("variant", *order)
    ds.attrs["computed_this_run"] = computed
    return ds


def _in_store_order(spec: SweepSpec) -> SweepSpec:
    """A grid resumed with its parameters listed in another order: the spec in its store's
    order, in which the store lays out its points (the fingerprint compares coordinates as a
    mapping). Any other spec is returned as it is."""
    path = Path(spec.store)
    if spec.mode != "grid" or not (path / "zarr.json").is_file():
        return spec
    import zarr

    try:
        stored = json.loads(zarr.open_group(str(path), mode="r").attrs["spec"])["coordinates"]
    except (KeyError, ValueError, TypeError, OSError):
        return spec  # _open_store says what is wrong with it
    if not isinstance(stored, dict) or set(stored) != set(spec.parameters):
        return spec
    if list(stored) == list(spec.parameters):
        return spec
    return dataclasses.replace(spec, parameters={k: spec.parameters[k] for k in stored})


#: The lock file in a store: held (flock) by the sweep that computes into it.
LOCK_NAME = ".lock"


def _lock(store: Path) -> int | None:
    """Take the store's lock: flock on ``store/.lock``, created exclusively and opened without
    following a symlink. RuntimeError at once when another sweep holds it."""
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX: no lock
        return None
    path = store / LOCK_NAME
    flags = os.O_RDWR | os.O_NOFOLLOW | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0)
    try:
        try:
            fd = os.open(path, flags | os.O_CREAT | os.O_EXCL, 0o644)
        except FileExistsError:
            fd = os.open(path, flags)
    except OSError as exc:  # a symlink (ELOOP), no permission
        raise ParameterError(
            f"{path} cannot be opened as the sweep's lock file ({exc.strerror}): remove it"
        ) from None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            raise ParameterError(f"{path} is not a regular file: remove it")
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 32, 0).decode(errors="replace").strip() or "?"
            raise RuntimeError(
                f"the sweep store {store} is in use by another sweep (process {holder}): "
                "wait until it ends, or stop it, then resume"
            ) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, str(os.getpid()).encode(), 0)
    except BaseException:
        os.close(fd)
        raise
    return fd


@contextlib.contextmanager
def _dask_logs(level: int | None):
    """Dask's loggers at ``level`` (None: silent) while the sweep runs. Importing distributed
    sets its loggers' levels from Dask's configuration (INFO), after the command line set its
    own; the levels are restored afterwards."""
    import distributed  # noqa: F401 - its import sets the levels that are replaced here

    level = logging.CRITICAL + 1 if level is None else max(level, logging.DEBUG)
    loggers = [logging.getLogger("distributed")] + [
        lg for name, lg in logging.root.manager.loggerDict.items()
        if name.startswith("distributed.") and isinstance(lg, logging.Logger) and lg.level
    ]  # fmt: skip
    old = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(level)
    try:
        yield
    finally:
        for lg, lv in zip(loggers, old, strict=True):
            lg.setLevel(lv)
