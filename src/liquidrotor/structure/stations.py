"""Linear bearing and seal stations, and the supports (pedestals) they may stand on.

A bearing station acts between a shaft node and the ground, or between a shaft node and a
support: with the relative displacement d = (x, y)_shaft - (x, y)_support and its velocity,
the force on the shaft is -K d - C d', K = [[kxx, kxy], [kyx, kyy]] and C likewise, in our axes
(x down, y horizontal, spin from x towards y). Coefficients may be constants or tables against
the rotor speed (rad/s); between table points they are interpolated linearly or by a monotone
cubic (PCHIP), never smoothed, so a table point is reproduced exactly. Outside the table the end
values hold (``outside="hold"``) or the speed is refused (``outside="error"``).

A support (pedestal) is an extra node with two translations, a mass and a stiffness and damping
to the ground: m x'' + c_x x' + k_x x = (bearing force on it), as ROSS's ``n_link`` to a point
mass on springs.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.interpolate import PchipInterpolator

from ..errors import ParameterError
from ._checks import name, number, table

__all__ = ["COEFFICIENTS", "BearingElement", "Support"]

#: The coefficient keys of a bearing station, in the order of :meth:`BearingElement.at`.
COEFFICIENTS = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")
_DIRECT = ("kxx", "kyy", "cxx", "cyy")
_INTERPOLATION = ("linear", "pchip")


@dataclass(frozen=True)
class BearingElement:
    """A linear bearing (or seal) station: stiffness and damping, constant or against speed.

    Parameters
    ----------
    node : str
        The shaft node it acts on.
    kxx : float or sequence of float
        Direct stiffness in x, N/m (>= 0).
    kyy : float or sequence of float, optional
        Direct stiffness in y, N/m (>= 0; default ``kxx``).
    kxy, kyx : float or sequence of float, optional
        Cross-coupled stiffness (force in x per y, in y per x), N/m (any sign).
    cxx : float or sequence of float, optional
        Direct damping in x, N s/m (>= 0).
    cyy : float or sequence of float, optional
        Direct damping in y, N s/m (>= 0; default ``cxx``).
    cxy, cyx : float or sequence of float, optional
        Cross-coupled damping, N s/m.
    speeds : sequence of float, optional
        The speeds of the tables, rad/s, strictly increasing; every coefficient is then a
        number (constant) or a list as long as ``speeds``.
    interpolation : {"linear", "pchip"}, optional
        Between table points: piecewise linear, or monotone cubic (PCHIP; no overshoot).
    outside : {"hold", "error"}, optional
        Beyond the table: keep the end values, or refuse the speed.
    link : str, optional
        The :class:`Support` it stands on (default: the ground).
    tag : str, optional
        A name for messages and tables (default ``"bearing@<node>"``).

    Raises
    ------
    ParameterError
        For a negative direct coefficient, a table of the wrong length, speeds that do not
        increase, or an unknown option; the message names the station and the key.

    Examples
    --------
    >>> from liquidrotor.structure import BearingElement
    >>> b = BearingElement("n0", kxx=[1e6, 2e6], cxx=100.0, speeds=[0.0, 100.0])
    >>> K, C = b.at(50.0)
    >>> K.tolist(), C.tolist()
    ([[1500000.0, 0.0], [0.0, 1500000.0]], [[100.0, 0.0], [0.0, 100.0]])
    """

    node: str
    kxx: float | tuple = 0.0
    kyy: float | tuple | None = None
    kxy: float | tuple = 0.0
    kyx: float | tuple = 0.0
    cxx: float | tuple = 0.0
    cyy: float | tuple | None = None
    cxy: float | tuple = 0.0
    cyx: float | tuple = 0.0
    speeds: tuple | None = None
    interpolation: str = "linear"
    outside: str = "hold"
    link: str | None = None
    tag: str | None = None

    def __post_init__(self) -> None:
        owner = f"BearingElement {self.tag or 'at node ' + repr(self.node)}"
        name(owner, "node", self.node)
        if self.link is not None:
            name(owner, "link", self.link)
        if self.tag is None:
            object.__setattr__(self, "tag", f"bearing@{self.node}")
        if self.interpolation not in _INTERPOLATION:
            raise ParameterError(f"{owner}: interpolation must be one of {_INTERPOLATION}, "
                                 f"got {self.interpolation!r}")  # fmt: skip
        if self.outside not in ("hold", "error"):
            raise ParameterError(f"{owner}: outside must be 'hold' or 'error', "
                                 f"got {self.outside!r}")  # fmt: skip
        n = None
        if self.speeds is not None:
            sp = table(owner, "speeds", self.speeds)
            if sp.size < 2 or np.any(np.diff(sp) <= 0.0):
                raise ParameterError(f"{owner}: speeds must be at least two strictly "
                                     f"increasing values (rad/s), got {sp.tolist()}")  # fmt: skip
            object.__setattr__(self, "speeds", tuple(sp.tolist()))
            n = sp.size
        if self.kyy is None:
            object.__setattr__(self, "kyy", self.kxx)
        if self.cyy is None:
            object.__setattr__(self, "cyy", self.cxx)
        for key in COEFFICIENTS:
            v = getattr(self, key)
            a = table(owner, key, v)
            if a.size > 1 and n is None:
                raise ParameterError(f"{owner}: {key} is a table of {a.size} values but no "
                                     "speeds are given")  # fmt: skip
            if a.size > 1 and a.size != n:
                raise ParameterError(f"{owner}: {key} has {a.size} values, speeds has {n}")
            if key in _DIRECT and np.any(a < 0.0):
                unit = "N/m" if key[0] == "k" else "N s/m"
                raise ParameterError(f"{owner}: {key} must be >= 0 {unit}, got "
                                     f"{a.min():g} {unit}")  # fmt: skip
            object.__setattr__(self, key, float(a[0]) if a.size == 1 else tuple(a.tolist()))

    @property
    def is_table(self) -> bool:
        """Whether any coefficient depends on the speed."""
        return any(isinstance(getattr(self, k), tuple) for k in COEFFICIENTS)

    def at(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """The stiffness and damping matrices at a speed.

        Parameters
        ----------
        speed : float
            The rotor speed, rad/s.

        Returns
        -------
        K, C : numpy.ndarray
            2 x 2 each, rows and columns (x, y): N/m and N s/m.

        Raises
        ------
        ParameterError
            For a speed outside the table with ``outside="error"``.
        """
        w = float(speed)
        if self.speeds is not None and self.outside == "error" and not (
                self.speeds[0] <= w <= self.speeds[-1]):  # fmt: skip
            raise ParameterError(
                f"BearingElement {self.tag}: speed {w:g} rad/s is outside its table "
                f"[{self.speeds[0]:g}, {self.speeds[-1]:g}] rad/s"
            )
        vals = {k: getattr(self, k) for k in COEFFICIENTS}
        keys, sp, Y, pchip = self._table
        if keys:
            w = min(max(w, sp[0]), sp[-1])
            got = pchip(w) if pchip is not None else [np.interp(w, sp, Y[:, i])
                                                      for i in range(len(keys))]  # fmt: skip
            vals.update(zip(keys, (float(v) for v in got), strict=True))
        v = [vals[k] for k in COEFFICIENTS]
        return np.array(v[:4]).reshape(2, 2), np.array(v[4:]).reshape(2, 2)

    @cached_property
    def _table(self) -> tuple:
        """The tabulated keys, speeds, values (speeds x keys) and PCHIP interpolant, built once.

        One PchipInterpolator on the stacked columns gives bitwise the values of one per
        column (its slopes are computed column by column); building it per call of :meth:`at`
        cost ~20 ms per station. ``cached_property`` writes the instance's ``__dict__``
        directly, which a frozen dataclass allows; the fields (eq, hash, repr) are untouched.
        """
        keys = tuple(k for k in COEFFICIENTS if isinstance(getattr(self, k), tuple))
        if not keys:
            return (), None, None, None
        sp = np.asarray(self.speeds, dtype=float)
        Y = np.column_stack([np.asarray(getattr(self, k), dtype=float) for k in keys])
        pchip = PchipInterpolator(sp, Y) if self.interpolation == "pchip" else None
        return keys, sp, Y, pchip


@dataclass(frozen=True)
class Support:
    """A support (pedestal): an extra node with a mass on springs and dampers to the ground.

    Parameters
    ----------
    name : str
        Its node name (bearings stand on it through ``link``); unique among all nodes.
    m : float
        Mass, kg (> 0; a massless support is a spring in series with the bearing).
    kxx : float
        Stiffness to the ground in x, N/m (>= 0).
    kyy : float, optional
        Stiffness to the ground in y, N/m (default ``kxx``).
    cxx : float, optional
        Damping to the ground in x, N s/m (>= 0).
    cyy : float, optional
        Damping to the ground in y, N s/m (default ``cxx``).
    m_y : float, optional
        Mass in y, kg (default ``m``).

    Raises
    ------
    ParameterError
        For a value out of range.

    Examples
    --------
    >>> from liquidrotor.structure import Support
    >>> Support("pedestal_A", m=50.0, kxx=1e8, cxx=1e3).kyy
    100000000.0
    """

    name: str
    m: float
    kxx: float
    kyy: float | None = None
    cxx: float = 0.0
    cyy: float | None = None
    m_y: float | None = None

    def __post_init__(self) -> None:
        owner = f"Support {self.name!r}"
        name(owner, "name", self.name)
        object.__setattr__(self, "m", number(owner, "m", self.m, lo=0.0, strict=True, unit="kg"))
        for key, dflt, unit in (("m_y", "m", "kg"), ("kxx", None, "N/m"), ("kyy", "kxx", "N/m"),
                                ("cxx", None, "N s/m"), ("cyy", "cxx", "N s/m")):  # fmt: skip
            v = getattr(self, key)
            if v is None:
                v = getattr(self, dflt)
            lo_strict = key == "m_y"
            object.__setattr__(self, key, number(owner, key, v, lo=0.0, strict=lo_strict,
                                                 unit=unit))  # fmt: skip
