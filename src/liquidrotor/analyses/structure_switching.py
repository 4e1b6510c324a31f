r"""Past a PD or NS point of a finite-element rotor's imbalance response.

The imbalance response of a :class:`~liquidrotor.structure.Structure` (or of its
:class:`~liquidrotor.structure.ReducedModel`) is the fixed point of the period map of the
scaled constant-speed equations of :mod:`.structure_periodic` (tau = Omega t, speed f in Hz).
Where it loses stability the motion goes on in one of two ways, each computed by the generic
engines on that same forced problem:

* at a period doubling (a multiplier through -1) a branch of orbits of twice the period is
  born: :func:`continue_period_doubled_structure` switches onto it with the flip normal form's
  predictor and continues the fixed points of the second iterate
  (``structure_problem(...).with_periods(2)``, :mod:`liquidrotor.continuation.switching`);
* past a Neimark-Sacker point (a complex pair through the unit circle) the motion lies on an
  invariant torus: :func:`torus_section_structure` samples it once per revolution
  (:func:`~liquidrotor.analyses.torus.section_of_orbit`), with its rotation number - the torus
  frequency over the rotor frequency modulo 1, theta / 2 pi of the critical pair at the NS
  point - and whether the section is quasi-periodic, phase locked or back on the orbit.

Both take the rotor with the same imbalances, gravity and reduction as the branch they start
from; the speeds are in Hz.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields

from ..continuation.arclength import Branch
from ..continuation.shooting import ShootingError, solve_periodic
from ..continuation.switching import continue_period_doubled as _switch_pd
from ..errors import ParameterError
from ..structure import Imbalance, ReducedModel, Structure
from ..structure.statics import G_STANDARD
from .structure_periodic import StructureBranch, _speed, structure_problem
from .torus import TorusSection, section_of_orbit

__all__ = ["StructureTorusSection", "continue_period_doubled_structure",
           "torus_section_structure"]  # fmt: skip


def as_structure_branch(branch: Branch, stations: tuple, disks: tuple) -> StructureBranch:
    """A :class:`StructureBranch` of an engine's :class:`Branch` (its points and attributes).

    Parameters
    ----------
    branch : Branch
        A branch in the speed f (Hz) of a structure's problem.
    stations, disks : tuple of str
        The station tags and disk nodes its points record.

    Returns
    -------
    StructureBranch

    Examples
    --------
    >>> as_structure_branch(Branch("f"), ("A",), ()).stations
    ('A',)
    """
    out = StructureBranch(**{f.name: getattr(branch, f.name) for f in fields(Branch)},
                          stations=tuple(stations), disks=tuple(disks))  # fmt: skip
    return out


def continue_period_doubled_structure(
    rotor: Structure | ReducedModel,
    branch: StructureBranch,
    bif=None,
    f_min=None,
    f_max=None,
    *,
    imbalances: Sequence[Imbalance] = (),
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    **kw,
) -> StructureBranch:
    """The period-doubled orbit born at a PD point of a finite-element rotor's branch.

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor of ``branch``.
    branch : StructureBranch
        A branch of :func:`~liquidrotor.continue_periodic` on ``rotor`` (or a doubled branch,
        for the next step of a cascade).
    bif : Bifurcation, optional
        Its PD point (default its first).
    f_min, f_max : float or pint.Quantity, optional
        The new branch's speed range (plain numbers Hz; default the range of ``branch``).
    imbalances, gravity, g, reduction :
        As for the branch (:func:`~.structure_periodic.structure_problem`).
    **kw
        ``amplitude``, ``options``, ``progress`` and continuation options of
        :func:`liquidrotor.continuation.switching.continue_period_doubled`.

    Returns
    -------
    StructureBranch
        Orbits of twice the period of ``branch`` (``period`` 4 pi in tau for a first
        doubling), with the multipliers of the doubled period map and their bifurcations.

    Raises
    ------
    ParameterError
        For a branch that is not a structure's, or a bad rotor or range.
    ShootingError
        If ``branch`` has no PD point or the first doubled orbit is not found.

    Examples
    --------
    See ``tests/test_structure_switching.py`` (the paper's rotor through its structure).
    """
    if not isinstance(branch, StructureBranch):
        raise ParameterError(f"branch must be a StructureBranch of continue_periodic on the "
                             f"structure, got {type(branch).__name__}")  # fmt: skip
    if bif is None:
        pds = [b for b in branch.bifurcations if b.kind == "PD"]
        if not pds:
            raise ShootingError(f"no PD point on the branch (found "
                                f"{[b.kind for b in branch.bifurcations]})")  # fmt: skip
        bif = pds[0]
    lo = float(branch.param.min()) if f_min is None else _speed(f_min, "f_min")
    hi = float(branch.param.max()) if f_max is None else _speed(f_max, "f_max")
    if not hi > lo:
        raise ParameterError(f"need f_max > f_min, got {lo!r} and {hi!r} Hz")
    prob = structure_problem(rotor, imbalances, gravity=gravity, g=g, reduction=reduction,
                             speeds=(lo, hi))  # fmt: skip
    periods = round(branch.points[0].period / (2 * math.pi))
    out = _switch_pd(prob.with_periods(periods), branch, bif, lo, hi, **kw)
    return as_structure_branch(out, branch.stations, branch.disks)


@dataclass
class StructureTorusSection(TorusSection):
    """The stroboscopic section of a finite-element rotor (speed in Hz, scaled states).

    A :class:`~liquidrotor.analyses.torus.TorusSection` whose ``omega_bar`` field holds the
    speed f in Hz (a general rotor has no one clearance to make it dimensionless), as
    :attr:`f_hz` says; its states are the scaled ones of :mod:`.structure_periodic`
    (q / L, q' / (Omega L)).

    Examples
    --------
    >>> import numpy as np
    >>> sec = StructureTorusSection(35.0, np.zeros((0, 2)), np.zeros(2), np.zeros(0, complex),
    ...                             math.nan, "escaped", "escaped", "")
    >>> sec.f_hz
    35.0
    """

    @property
    def f_hz(self) -> float:
        """The speed, Hz."""
        return float(self.omega_bar)

    def to_dataset(self):
        """The section as an xarray Dataset (speed ``f_hz`` in the attributes).

        Returns
        -------
        xarray.Dataset
            As :meth:`TorusSection.to_dataset`, with ``f_hz`` in place of ``omega_bar``.

        Examples
        --------
        >>> import numpy as np
        >>> sec = StructureTorusSection(35.0, np.zeros((0, 2)), np.zeros(2),
        ...                             np.zeros(0, complex), math.nan, "escaped", "escaped", "")
        >>> sec.to_dataset().attrs["f_hz"]
        35.0
        """
        ds = TorusSection.to_dataset(self)
        ds.attrs.pop("omega_bar", None)
        ds.attrs.update(f_hz=self.f_hz, speed_units="Hz")
        return ds


def torus_section_structure(
    rotor: Structure | ReducedModel,
    speed,
    *,
    imbalances: Sequence[Imbalance] = (),
    gravity: str | None = None,
    g: float = G_STANDARD,
    reduction: ReducedModel | Mapping[str, object] | None = None,
    periods: int = 2000,
    settle: int = 2000,
    start=None,
    amplitude: float = 1e-3,
    orbit_guess=None,
    max_lock: int = 40,
    lock_tol: float = 1e-7,
) -> StructureTorusSection:
    """The stroboscopic section of a finite-element rotor at a constant speed past an NS point.

    Parameters
    ----------
    rotor : Structure or ReducedModel
        The rotor (or a reduction of it).
    speed : float or pint.Quantity
        The speed (plain numbers Hz), past a Neimark-Sacker point of the imbalance response.
    imbalances, gravity, g, reduction :
        As for :func:`~.structure_periodic.structure_problem`.
    periods, settle : int, optional
        Revolutions recorded, and revolutions of transient dropped before.
    start : numpy.ndarray, optional
        Scaled state at tau = 0 (default next to the unstable orbit along the critical
        eigenvector).
    amplitude : float, optional
        Offset of the default start along the critical eigenvector (scaled units, L the
        smallest clearance).
    orbit_guess : numpy.ndarray, optional
        A guess of the periodic orbit (e.g. a branch point's ``zs[0]``).
    max_lock, lock_tol :
        As for :func:`~liquidrotor.analyses.torus.torus_section`.

    Returns
    -------
    StructureTorusSection

    Raises
    ------
    ParameterError
        For a bad speed or rotor.
    ShootingError
        If the periodic orbit is not found or has no complex multiplier pair outside the unit
        circle (not past an NS point).

    Examples
    --------
    See ``tests/test_structure_switching.py`` (Friswell's rotor past its NS point).
    """
    f = _speed(speed, "speed")
    prob = structure_problem(rotor, imbalances, gravity=gravity, g=g, reduction=reduction,
                             speeds=(f, f))  # fmt: skip
    orb = solve_periodic(prob, f, orbit_guess)
    sec = section_of_orbit(prob, orb, f, periods=periods, settle=settle, start=start,
                           amplitude=amplitude, max_lock=max_lock, lock_tol=lock_tol)
    out = StructureTorusSection(**{k.name: getattr(sec, k.name) for k in fields(TorusSection)})
    out.message = out.message.replace(f"omega_bar {f:.6g}", f"{f:.6g} Hz")
    out.attrs["speed_units"] = "Hz"
    return out
