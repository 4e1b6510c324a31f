"""The bearing-model protocol: what every journal bearing model provides to the rest of the package.

A model is a frozen dataclass deriving from :class:`BearingModel`. The rest of the package
never asks which model it has; it calls these methods:

* ``kernel_data(force_scale=, lscale=, velocity_scale=)`` -> float array for the compiled
  dispatcher, with the class attribute or property ``code`` (:mod:`.codes`);
* ``complete(B_over_R=, units=)`` -> the model completed and checked for a rotor (a finite
  bearing takes the rotor's width over radius, a linear bearing checks its unit system);
* ``to_dimensionless(m, C, g)`` and ``rescaled(s)`` -> the model in Table 1's units, and for a
  rotor whose normalising mass is m / s (the empty variant of a filled rotor); every model
  declares ``dimensional_parameters``: True and it defines both, False and it has no
  coefficients of its own in SI units (both return the model as it is);
* ``static_journal(S_m)`` -> journal centre (x, y) in clearance units where the film carries the
  weight m g of the balanced rotor at the modified Sommerfeld number S_m;
* ``eps_limit`` and ``eps_inclusive`` -> the domain eps < eps_limit (or <=);
* ``to_dict()`` / :func:`bearing_from_dict` -> the ``[bearing]`` table of a rotor file.

Subclasses register themselves by their ``model`` name; :func:`bearing_from_dict` builds any
registered model. A subclass that leaves out an abstract method cannot be instantiated, and
one that does not declare ``dimensional_parameters`` (or declares True without defining both
conversions) is refused when its class is defined, so a missing capability fails loudly instead
of borrowing another model's answer (a forgotten conversion would hand SI coefficients to the
dimensionless equations).
"""

from __future__ import annotations

import abc
import importlib
import math
from dataclasses import asdict, fields
from typing import ClassVar

import numpy as np

from ..errors import ParameterError, check_keys, shown

__all__ = ["BearingModel", "bearing_from_dict", "bearing_to_dict", "registered_models", "shaped"]

_REGISTRY: dict[str, type[BearingModel]] = {}
#: Modules of the package's own models: imported before the registry is read, since the
#: package imports them on first use only.
_BUILTIN = (".short", ".finite", ".linear", ".rigid", ".contact")


def _registry() -> dict[str, type[BearingModel]]:
    """The registry with the package's own models in it (and any other imported model)."""
    for module in _BUILTIN:
        importlib.import_module(module, __package__)
    return _REGISTRY


class BearingModel(abc.ABC):
    """Base class of the journal-bearing models (the protocol of this module's docstring).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> b = lr.ShortBearing()
    >>> isinstance(b, BearingModel), b.model, b.eps_limit
    (True, 'short', 1.0)
    """

    #: TOML name of the model (``model = "..."`` in a ``[bearing]`` table).
    model: ClassVar[str]
    #: Largest journal eccentricity the model holds for (a run-up stops there as contact).
    eps_limit: ClassVar[float] = 1.0
    #: Whether eps = eps_limit itself is inside the domain (a table that includes its end).
    eps_inclusive: ClassVar[bool] = False
    #: Whether the model has a film: linearised K, D exist (False for a pinned journal).
    has_film: ClassVar[bool] = True
    #: Whether the model has coefficients of its own in SI units (K in N/m, a wall stiffness):
    #: True requires ``to_dimensionless`` and ``rescaled``; False says there are none (the
    #: short bearing's film force is scaled by the rotor's sigma). No default: every model
    #: declares it, directly or through the model it derives from.
    dimensional_parameters: ClassVar[bool]

    def __init_subclass__(cls, **kw) -> None:
        super().__init_subclass__(**kw)
        _check_conversions(cls)
        name = cls.__dict__.get("model")
        if isinstance(name, str):
            _REGISTRY[name] = cls

    # ----------------------------------------------------------- compiled side
    @property
    @abc.abstractmethod
    def code(self) -> int:
        """Kernel code of :mod:`.codes` that evaluates this model."""

    @abc.abstractmethod
    def kernel_data(
        self, *, force_scale: float, lscale: float, velocity_scale: float
    ) -> np.ndarray:
        """Float array of the compiled kernel.

        Parameters
        ----------
        force_scale : float
            The kernels' force unit fb: force = fb * kernel value (N for SI systems, S_m in
            units of m g for Table 1's).
        lscale : float
            The length of one clearance in the state's units (C in m for SI, 1 for Table 1's).
        velocity_scale : float
            Converts a state velocity into the time unit of the model's coefficients (1 for
            SI, omega_bar for Table 1's d/dtau).

        Returns
        -------
        numpy.ndarray
            The model's data for the dispatcher (:mod:`liquidrotor.bearings.dispatch`), which
            selects the evaluation by :attr:`code`.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> lr.ShortBearing().kernel_data(force_scale=6.0, lscale=1.0, velocity_scale=3.0)
        array([1.])
        """

    # ------------------------------------------------------------ for a rotor
    def complete(
        self, *, units: str, B_over_R: float | None = None, R_over_C: float | None = None
    ) -> BearingModel:
        """The model checked and completed for a rotor (called when a rotor is constructed).

        Parameters
        ----------
        units : {"SI", "dimensionless"}
            The rotor's unit system.
        B_over_R : float, optional
            The rotor's bearing width over radius B_B / R_B (None for a dimensionless
            rotor, which carries neither ratio).
        R_over_C : float, optional
            The rotor's bearing radius over clearance R_B / C (None for a dimensionless rotor).

        Returns
        -------
        BearingModel
            The model to store in the rotor (this one unless the model takes a ratio from it).

        Raises
        ------
        ParameterError
            Where a model refuses the rotor (e.g. coefficients in the other unit system).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> b = lr.FiniteBearing().complete(units="SI", B_over_R=0.5, R_over_C=1000.0)
        >>> b.B_over_R
        0.5
        """
        return self

    def to_dimensionless(self, m: float, C: float, g: float) -> BearingModel:
        """The model in Table 1's units for a rotor of mass m, clearance C and gravity g.

        Parameters
        ----------
        m : float
            The rotor's normalising mass m = m_B + m_D (+ m_R), kg.
        C : float
            Radial clearance, m.
        g : float
            Gravity, m/s^2.

        Returns
        -------
        BearingModel
            The model with its coefficients in Table 1's units (this one for a model with
            ``dimensional_parameters = False``).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> b = lr.LinearBearing(K=[[1e7, 0], [0, 1e7]], D=[[0, 0], [0, 0]])
        >>> round(b.to_dimensionless(m=1.0, C=1e-5, g=10.0).K[0][0], 9)  # K C / (m g)
        10.0
        """
        return self

    def rescaled(self, s: float) -> BearingModel:
        """The dimensionless model for a rotor whose normalising mass is m / s.

        Parameters
        ----------
        s : float
            Mass ratio: the empty variant of a filled rotor has s = 1 / (1 - m_R).

        Returns
        -------
        BearingModel
            The model with its mass-normalised groups times s (this one for a model with
            ``dimensional_parameters = False``).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> lr.ShortBearing().rescaled(2.0)  # the film force scales with sigma instead
        ShortBearing()
        """
        return self

    @abc.abstractmethod
    def static_journal(self, S_m: float) -> tuple[float, float]:
        """Journal centre (x, y) in clearance units where the film carries the weight.

        In Table 1's units the film force S_m f(x, y, 0, 0) balances (-1, 0) (the weight m g
        acting along +x, downwards).

        Parameters
        ----------
        S_m : float
            Modified Sommerfeld number sigma omega_bar (Table 1).

        Returns
        -------
        tuple of float
            (x_B, y_B) in clearances.

        Raises
        ------
        ParameterError
            Where the model cannot carry the load inside its domain.

        Examples
        --------
        >>> import math
        >>> import liquidrotor as lr
        >>> x, y = lr.ShortBearing().static_journal(1.0)
        >>> round(math.hypot(x, y), 4)  # eccentricity at S_m = 1 (Ocvirk)
        0.4148
        """

    # ------------------------------------------------------------------- TOML
    def to_dict(self) -> dict:
        """The ``[bearing]`` table: ``{"model": ..., fields}`` (None fields left out).

        Returns
        -------
        dict
            ``{"model": name, field: value, ...}``, the form :func:`bearing_from_dict` reads.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> lr.FiniteBearing(B_over_R=0.5).to_dict()["model"]
        'finite'
        """
        return {"model": self.model, **{k: v for k, v in asdict(self).items() if v is not None}}

    @classmethod
    def from_dict(cls, d: dict, source: str = "bearing") -> BearingModel:
        """Inverse of :meth:`to_dict` (without the ``model`` key), naming a bad key.

        Parameters
        ----------
        d : dict
            The fields of the model.
        source : str, optional
            Where the table came from, for messages.

        Returns
        -------
        BearingModel
            An instance of this class.

        Raises
        ------
        ParameterError
            For an unknown key (with a "did you mean") or a bad value.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> lr.FiniteBearing.from_dict({"B_over_R": 0.5}).B_over_R
        0.5
        """
        check_keys(f"{source} (model {cls.model!r})", d, [f.name for f in fields(cls)])
        try:
            return cls(**d)
        except (TypeError, ValueError) as exc:
            raise ParameterError(f"{source}: {exc}") from None

    def wall_forces(self, x, y, u, v, omega, C: float) -> dict | None:
        """Contact at the bearing wall along a run (SI), or None for a model without a wall.

        A model with a wall (:class:`~liquidrotor.bearings.contact.ContactBearing`) returns
        the normal force, the friction force and torque and the contact flag at each state.

        Parameters
        ----------
        x, y : array_like
            Journal position, m.
        u, v : array_like
            Journal velocity, m/s.
        omega : array_like
            Rotor speed, rad/s.
        C : float
            Radial clearance, m.

        Returns
        -------
        dict or None
            For a wall: arrays ``normal`` (N), ``friction`` (N), ``torque`` (N m) and
            ``in_contact`` (bool); None without a wall.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> lr.ShortBearing().wall_forces(0.0, 0.0, 0.0, 0.0, 100.0, C=1e-5) is None
        True
        """
        return None

    def to_tables(self) -> dict:
        """The tables of a rotor file that describe the model: ``{"bearing": ...}``.

        A model with a wall adds a ``[contact]`` table (see :func:`bearing_from_tables`).

        Returns
        -------
        dict
            Table name -> table.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> lr.RigidBearing().to_tables()
        {'bearing': {'model': 'rigid'}}
        """
        return {"bearing": self.to_dict()}

    # ---------------------------------------------------------------- helpers
    def outside_domain(self, eps) -> np.ndarray:
        """True where a journal eccentricity lies outside the model's domain.

        Parameters
        ----------
        eps : float or array_like
            Journal eccentricities (clearances).

        Returns
        -------
        numpy.ndarray of bool
            eps >= :attr:`eps_limit` (or > when :attr:`eps_inclusive`).

        Examples
        --------
        >>> import liquidrotor as lr
        >>> lr.ShortBearing().outside_domain([0.5, 1.0]).tolist()
        [False, True]
        """
        e = np.asarray(eps, dtype=float)
        return e > self.eps_limit if self.eps_inclusive else e >= self.eps_limit


def _check_conversions(cls: type) -> None:
    """Refuse (TypeError) a model class that does not declare how it becomes dimensionless."""
    declared = getattr(cls, "dimensional_parameters", None)
    if not isinstance(declared, bool):
        raise TypeError(
            f"bearing model {cls.__qualname__} must declare dimensional_parameters: True, with "
            f"to_dimensionless(m, C, g) and rescaled(s) defined, for coefficients in SI units; "
            f"False if it has none (it is used in Table 1's units as it is)"
        )
    missing = [
        name for name in ("to_dimensionless", "rescaled")
        if getattr(cls, name) is getattr(BearingModel, name)
    ]  # fmt: skip
    if declared and missing:
        raise TypeError(
            f"bearing model {cls.__qualname__} declares dimensional_parameters = True but does "
            f"not define {' and '.join(missing)}: its SI coefficients would reach the "
            f"dimensionless equations unconverted"
        )


def registered_models() -> dict[str, type[BearingModel]]:
    """The model classes by TOML name (every imported :class:`BearingModel` subclass).

    Returns
    -------
    dict
        name -> class.

    Examples
    --------
    >>> {"contact", "finite", "linear", "rigid", "short"} <= set(registered_models())
    True
    """
    return dict(_registry())


def bearing_to_dict(b: BearingModel) -> dict:
    """The TOML form of a model: ``{"model": ..., fields}``.

    Parameters
    ----------
    b : BearingModel
        The model.

    Returns
    -------
    dict
        ``{"model": name, field: value, ...}``.

    Examples
    --------
    >>> from liquidrotor.bearings import RigidBearing
    >>> bearing_to_dict(RigidBearing())
    {'model': 'rigid'}
    """
    return b.to_dict()


def bearing_from_dict(d: dict, source: str = "bearing") -> BearingModel:
    """A model from its TOML form, with messages naming the bad key.

    Parameters
    ----------
    d : dict
        The ``[bearing]`` table; ``model`` names the class (default "short").
    source : str
        Where the table came from, for the messages.

    Returns
    -------
    BearingModel

    Raises
    ------
    ParameterError
        For an unknown model (with the closest name), an unknown key or a bad value.

    Examples
    --------
    >>> bearing_from_dict({"model": "finite", "B_over_R": 0.5}).B_over_R
    0.5
    """
    d = dict(d)
    name = d.pop("model", "short")
    registry = _registry()
    if not isinstance(name, str) or name not in registry:
        import difflib

        near = difflib.get_close_matches(str(name), list(registry), n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        raise ParameterError(
            f"{source}: model must be one of {sorted(registry)}, got {name!r}{hint}"
        )
    return registry[name].from_dict(d, source)


def shaped(a: np.ndarray, shape: tuple):
    """``a`` reshaped to ``shape``: a Python float for scalar input, else an array.

    Every force entry point returns the same types: floats for scalars, arrays otherwise.
    """
    a = np.asarray(a, dtype=float).reshape(shape)
    return float(a) if a.ndim == 0 else a


def bearing_from_tables(tables: dict, source: str = "rotor") -> BearingModel | None:
    """The model of a rotor file's ``[bearing]`` and ``[contact]`` tables (None: neither).

    ``[bearing]`` is the film (short when absent); a ``[contact]`` table wraps it in a wall
    (:class:`~liquidrotor.bearings.contact.ContactBearing`, its keys but ``film``; ``dry =
    true`` for a clearance without lubricant, then without ``[bearing]``).
    """
    film_t, wall_t = tables.get("bearing"), tables.get("contact")
    for name, t in (("bearing", film_t), ("contact", wall_t)):
        if t is not None and not isinstance(t, dict):
            raise ParameterError(f"{source}: [{name}] must be a table")
    film = None if film_t is None else bearing_from_dict(film_t, f"{source}: [bearing]")
    if wall_t is None:
        return film
    wall_t = dict(wall_t)
    dry = wall_t.pop("dry", False)
    if not isinstance(dry, bool):
        raise ParameterError(f"{source}: [contact] dry must be true or false, got {shown(dry)}")
    if dry and film is not None:
        raise ParameterError(f"{source}: [contact] dry = true leaves no room for a [bearing] film")
    if "model" in wall_t or "film" in wall_t:
        raise ParameterError(f"{source}: [contact] takes the wall's keys; the film is [bearing]")
    from .contact import ContactBearing
    from .short import ShortBearing

    film = None if dry else (film or ShortBearing())
    return ContactBearing.from_dict({**wall_t, "film": None}, f"{source}: [contact]").with_film(
        film
    )


def positive_finite(owner: str, name: str, value) -> float:
    """``value`` as a float, refusing non-numbers, non-finite values and values <= 0."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise ParameterError(f"{owner}.{name} must be a number, got {shown(value)}")
    try:
        v = float(value)
    except OverflowError:
        raise ParameterError(f"{owner}.{name} = {shown(value)} is too large for a float") from None
    if not (math.isfinite(v) and v > 0.0):
        raise ParameterError(f"{owner}.{name} must be finite and > 0, got {shown(value)}")
    return v
