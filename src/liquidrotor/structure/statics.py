r"""Statics of a general rotor: the equilibrium under gravity with nonlinear film bearings.

At a constant speed Omega the static equilibrium q of a :class:`Structure` with film stations
(:class:`FilmBearingStation`) solves one nonlinear system on all degrees of freedom,

.. math::

    R(q) = K q - \sum_j B_j\, F_j(B_j^T q;\ \Omega) - f_g = 0,

K the structure's stiffness (shaft, linear bearings, supports) at Omega, F_j the film force of
station j at its journal position d_j = B_j^T q (the journal node's x, y minus those of its
support, if any; B_j puts +F_j on the journal and -F_j on the support) and f_g = g M r the
gravity load, r the rigid translation along the gravity (consistent with the mass matrix, so
the loads add up to the weight). Gravity is ``"across"`` the axis (a horizontal rotor, +x
down), ``"along"`` it (a vertical rotor: no lateral load, the journals stay centred) or
``"off"``. Solving all dofs at once includes rotors on three or more bearings, which are
statically indeterminate: the bearing loads follow from the shaft's flexibility and the
films' stiffness together. A rigid station (a model without a film) pins its journal: the
constraint d_j = 0 enters with its reaction as a Lagrange multiplier.

Newton's method with the analytic Jacobian K - sum_j B_j (dF_j/dd) B_j^T starts from the
linear solution with every film replaced by its stiffness at the centred journal, and
backtracks any step that would take a journal out of its model's domain (eps >= 1) or raise
the residual. If that fails, the load is applied in steps (continuation in the gravity
fraction from 0 to 1, each step started from the last). When even a small step cannot be
taken the film cannot carry the load (e.g. at zero speed, where a film carries no static
load): :class:`~liquidrotor.errors.BearingContactError` names the station closest to the wall.

The top-level :func:`liquidrotor.equilibrium` dispatches here for a :class:`Structure`; for the
paper's rotor (one bearing carrying the weight) it keeps the bearing model's closed-form static
journal position, which this Newton solution reproduces to round-off.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import BearingContactError, ParameterError
from .assembly import Structure
from .modes import speed_rad_s

__all__ = ["GRAVITY", "G_STANDARD", "StaticEquilibrium", "equilibrium", "gravity_load",
           "own_gravity"]

#: The gravity options: across the axis (+x), along it, or none.
GRAVITY = ("across", "along", "off")
#: Standard gravity, m/s^2.
G_STANDARD = 9.80665
_MAX_NEWTON = 60


def own_gravity(structure, gravity: str | None) -> str | None:
    """``gravity``, or for None the structure's own (``Structure.gravity``; of a reduced
    model, its structure's), so that a rotor file's ``gravity = "along"`` holds everywhere."""
    if gravity is not None:
        return gravity
    return getattr(getattr(structure, "structure", structure), "gravity", "across")


def gravity_load(structure: Structure, gravity: str | None = None, g: float = G_STANDARD,
                 M: np.ndarray | None = None) -> np.ndarray:  # fmt: skip
    """The gravity load vector g M r on the structure's dofs, N (N m on rotations).

    Parameters
    ----------
    structure : Structure
        The rotor.
    gravity : {"across", "along", "off"}, optional
        Across the axis along +x (horizontal rotor), along the axis (no lateral load), off.
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity, m/s^2 (> 0).
    M : numpy.ndarray, optional
        The structure's mass matrix when assembled already (``matrices().M``).

    Returns
    -------
    numpy.ndarray
        Length :attr:`Structure.n_dof`; its x entries add up to the weight of the rotor and
        its supports.

    Raises
    ------
    ParameterError
        For an unknown option or a non-positive g.

    Examples
    --------
    >>> from liquidrotor.structure import Structure, ShaftElement, BearingElement, gravity_load
    >>> s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
    ...               bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)])
    >>> f = gravity_load(s)
    >>> x = [i for i, d in enumerate(s.dofs) if d.endswith(".x")]
    >>> float(round(f[x].sum() / 9.80665, 3)), round(s.mass, 3)  # the load is the weight
    (15.335, 15.335)
    """
    gravity = own_gravity(structure, gravity)
    if gravity not in GRAVITY:
        raise ParameterError(f"gravity must be one of {GRAVITY}, got {gravity!r}")
    if isinstance(g, bool) or not isinstance(g, int | float) or not (math.isfinite(g) and g > 0):
        raise ParameterError(f"g must be a finite number > 0 (m/s^2), got {g!r}")
    n = structure.n_dof
    if gravity != "across":
        return np.zeros(n)
    r = np.array([1.0 if d.endswith(".x") else 0.0 for d in structure.dofs])
    return g * ((structure.matrices(0.0).M if M is None else M) @ r)


def _selector(structure: Structure, st) -> np.ndarray:
    """Rows of the journal's (x, y) and of its support's, with signs: (idx, sign) arrays."""
    i = structure.dof_index(f"{st.node}.x")
    idx, sign = [i, i + 1], [1.0, 1.0]
    if st.link is not None:
        j = structure.dof_index(f"{st.link}.x")
        idx += [j, j + 1]
        sign += [-1.0, -1.0]
    return np.array(idx), np.array(sign)


@dataclass(frozen=True, eq=False)
class StaticEquilibrium:
    """The static equilibrium of a structure at a speed, with its film stations.

    Attributes
    ----------
    speed : float
        Rotor speed, rad/s.
    gravity : str
        "across", "along" or "off".
    q : numpy.ndarray
        All degrees of freedom at equilibrium (m, rad), in the order of :attr:`dofs`.
    dofs : tuple of str
        The names of the entries of :attr:`q`.
    stations : tuple of str
        Tags of the film stations, in the structure's order.
    position : numpy.ndarray
        Journal centre (x, y) relative to the bearing, m, stations x 2.
    eps : numpy.ndarray
        Eccentricity ratio |position| / C.
    attitude : numpy.ndarray
        Attitude angle, deg: the journal's direction from +x (down) towards +y (0 centred).
    h_min : numpy.ndarray
        Minimum film thickness C (1 - eps), m.
    load : numpy.ndarray
        The load the journal puts on the film, -F_film, N, stations x 2 (along +x for a
        bearing carrying weight).
    K, C : numpy.ndarray
        Linearised film coefficients at the equilibrium, stations x 2 x 2, N/m and N s/m
        (force -K d - C d'; zeros for a pinned journal).
    weight : float
        The gravity load in x, N (shaft, disks, masses, supports).
    iterations : int
        Newton iterations taken (all continuation steps together).
    status : str
        "ok".
    message : str
        What was found, in words.
    """

    speed: float
    gravity: str
    q: np.ndarray
    dofs: tuple[str, ...]
    stations: tuple[str, ...]
    position: np.ndarray
    eps: np.ndarray
    attitude: np.ndarray
    h_min: np.ndarray
    load: np.ndarray
    K: np.ndarray
    C: np.ndarray
    weight: float
    iterations: int
    status: str = "ok"
    message: str = ""

    @property
    def load_magnitude(self) -> np.ndarray:
        """|load| per station, N."""
        return np.hypot(self.load[:, 0], self.load[:, 1])

    def table(self) -> list[dict]:
        """One row per station: position (um), eps, attitude (deg), h_min (um), load (N).

        Returns
        -------
        list of dict
            Keys ``station, x_um, y_um, eps, attitude_deg, h_min_um, load_N``.
        """
        return [{"station": s, "x_um": 1e6 * self.position[i, 0],
                 "y_um": 1e6 * self.position[i, 1], "eps": float(self.eps[i]),
                 "attitude_deg": float(self.attitude[i]), "h_min_um": 1e6 * self.h_min[i],
                 "load_N": float(self.load_magnitude[i])}
                for i, s in enumerate(self.stations)]  # fmt: skip

    def to_dataset(self):
        """The equilibrium as an xarray Dataset with a ``station`` dimension.

        Returns
        -------
        xarray.Dataset
            ``x``, ``y`` (m), ``eps``, ``attitude`` (deg), ``h_min`` (m), ``load_x``,
            ``load_y``, ``load`` (N), ``K``, ``C`` on (station, row, col); ``q`` on ``dof``.
        """
        import xarray as xr

        st = ("station",)
        mat = ("station", "row", "col")
        return xr.Dataset(
            {"x": (st, self.position[:, 0], {"units": "m", "long_name": "journal x (down)"}),
             "y": (st, self.position[:, 1], {"units": "m", "long_name": "journal y"}),
             "eps": (st, self.eps, {"units": "1", "long_name": "eccentricity ratio"}),
             "attitude": (st, self.attitude, {"units": "deg", "long_name": "attitude angle"}),
             "h_min": (st, self.h_min, {"units": "m", "long_name": "minimum film"}),
             "load_x": (st, self.load[:, 0], {"units": "N"}),
             "load_y": (st, self.load[:, 1], {"units": "N"}),
             "load": (st, self.load_magnitude, {"units": "N", "long_name": "bearing load"}),
             "K": (mat, self.K, {"units": "N/m", "long_name": "film stiffness"}),
             "C": (mat, self.C, {"units": "N s/m", "long_name": "film damping"}),
             "q": (("dof",), self.q, {"units": "m or rad"})},
            coords={"station": list(self.stations), "row": ["x", "y"], "col": ["x", "y"],
                    "dof": list(self.dofs)},
            attrs={"speed": self.speed, "speed_units": "rad/s", "gravity": self.gravity,
                   "weight_N": self.weight, "status": self.status, "message": self.message},
        )  # fmt: skip

    def plot(self, title: str | None = None):
        """The journal positions in their clearance circles (eps, attitude), one per station.

        Parameters
        ----------
        title : str, optional
            The figure's title.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots.style import subplots

        n = max(1, len(self.stations))
        fig, axes = subplots(1, n, figsize=(2.6 * n + 0.6, 3.0), squeeze=False,
                             layout="constrained")  # fmt: skip
        t = np.linspace(0.0, 2.0 * np.pi, 200)
        for i, ax in enumerate(axes[0]):
            ax.plot(np.cos(t), np.sin(t), color="0.3", lw=1.0)
            if i < len(self.stations):
                ey, ex = self.eps[i] * np.sin(np.radians(self.attitude[i])), self.eps[i] * np.cos(
                    np.radians(self.attitude[i]))  # fmt: skip
                ax.plot([0, ey], [0, -ex], color="C0", lw=1.0)
                ax.plot([ey], [-ex], "o", color="C0")
                ax.set_title(f"{self.stations[i]}\neps {self.eps[i]:.3f}, "
                             f"{self.attitude[i]:.1f}°, {self.load_magnitude[i]:.4g} N",
                             fontsize=8)  # fmt: skip
            ax.set_aspect("equal")
            ax.set_xlim(-1.1, 1.1)
            ax.set_ylim(-1.1, 1.1)
            ax.set_xlabel("y / C [-]")
        axes[0, 0].set_ylabel("-x / C [-] (up)")
        fig.suptitle(title or f"journal positions at {self.speed * 30 / np.pi:.5g} rpm "
                     f"(gravity {self.gravity})", fontsize=10)  # fmt: skip
        return fig


class _Problem:
    """R(q, lambda) and its Jacobian for the Newton iteration (module docstring)."""

    def __init__(self, structure: Structure, speed: float, f: np.ndarray) -> None:
        self.s = structure
        self.w = speed
        self.K = structure.matrices(speed).K
        self.f = f
        self.films = [st for st in structure.films if not st.pinned]
        self.pins = [st for st in structure.films if st.pinned]
        self.sel = [_selector(structure, st) for st in self.films]
        self.pin_sel = [_selector(structure, st) for st in self.pins]
        self.n = structure.n_dof
        self.m = self.n + 2 * len(self.pins)

    def journal(self, q: np.ndarray, k: int) -> np.ndarray:
        idx, sg = self.sel[k]
        d = sg * q[idx]
        return d[:2] + (d[2:] if d.size > 2 else 0.0)

    def outside(self, z: np.ndarray) -> bool:
        for k, st in enumerate(self.films):
            d = self.journal(z, k)
            if st.model.outside_domain(math.hypot(*d) / st.C):
                return True
        return False

    def residual(self, z: np.ndarray, lam: float, jac: bool = True):
        n = self.n
        q = z[:n]
        R = np.zeros(self.m)
        R[:n] = self.K @ q - lam * self.f
        J = np.zeros((self.m, self.m)) if jac else None
        if jac:
            J[:n, :n] = self.K
        for k, st in enumerate(self.films):
            idx, sg = self.sel[k]
            d = self.journal(q, k)
            F = np.array(st.force(d[0], d[1], speed=self.w))
            R[idx] -= sg * np.tile(F, idx.size // 2)
            if jac:
                Jd = st.jacobian(d[0], d[1], speed=self.w)[:, :2]
                Bk = np.zeros((idx.size, 2))
                Bk[0::2, 0], Bk[1::2, 1] = sg[0::2], sg[1::2]
                J[np.ix_(idx, idx)] -= Bk @ Jd @ Bk.T
        for k in range(len(self.pins)):  # reaction L on the journal, constraint d = 0
            idx, sg = self.pin_sel[k]
            Bk = np.zeros((idx.size, 2))
            Bk[0::2, 0], Bk[1::2, 1] = sg[0::2], sg[1::2]
            r = slice(n + 2 * k, n + 2 * k + 2)
            L = z[r]
            R[idx] -= Bk @ L
            R[r] = Bk.T @ q[idx]
            if jac:
                J[idx, r] = -Bk
                J[r, idx] = Bk.T
        return R, J


def _newton(p: _Problem, z: np.ndarray, lam: float, tol: float):
    """Damped Newton from z at load fraction lam: (z, iterations) or (None, iterations)."""
    scale = max(float(np.abs(p.f).max()), float(np.abs(np.diag(p.K)).max()) * 1e-9, 1e-300)
    R, J = p.residual(z, lam)
    r0 = np.linalg.norm(R)
    for it in range(1, _MAX_NEWTON + 1):
        try:
            dz = np.linalg.solve(J, -R)
        except np.linalg.LinAlgError:
            return None, it
        if not np.all(np.isfinite(dz)):
            return None, it
        a = 1.0
        while a > 1e-6:
            zn = z + a * dz
            if not p.outside(zn):
                Rn, Jn = p.residual(zn, lam)
                rn = np.linalg.norm(Rn)
                if rn < r0 or rn <= tol * scale:
                    break
            a *= 0.5
        else:
            return None, it
        z, R, J, r0 = zn, Rn, Jn, rn
        if r0 <= tol * scale and a == 1.0:
            return z, it
    return (z, _MAX_NEWTON) if r0 <= 1e3 * tol * scale else (None, _MAX_NEWTON)


def equilibrium(structure: Structure, speed, gravity: str | None = None, g: float = G_STANDARD,
                start: np.ndarray | None = None, tol: float = 1e-12,
                ) -> StaticEquilibrium:  # fmt: skip
    """The static equilibrium of any rotor under gravity, with a nonlinear film at every station.

    Parameters
    ----------
    structure : Structure
        The rotor, with its film stations (``films``) and linear bearings.
    speed : float or pint.Quantity
        Rotor speed (plain number: rad/s).
    gravity : {"across", "along", "off"}, optional
        Gravity across the axis (+x, horizontal rotor), along it (vertical rotor: the
        bearings carry no lateral load) or off.
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity, m/s^2.
    start : numpy.ndarray, optional
        A first guess of all dofs (e.g. the equilibrium at a neighbouring speed, ``.q``).
    tol : float, optional
        Residual tolerance relative to the largest load.

    Returns
    -------
    StaticEquilibrium
        Per station the journal position, eps, attitude, minimum film, load and the
        linearised coefficients; ``to_dataset()``, ``table()`` and ``plot()``.

    Raises
    ------
    ParameterError
        For a bad speed, gravity option or start vector, or a structure that cannot carry a
        load (a singular stiffness: a rotor without bearings).
    BearingContactError
        When the films cannot carry the load: no equilibrium with every journal inside its
        clearance (the message names the station closest to the wall).

    Examples
    --------
    Friswell's short bearing (Example 5.5.1) under half of a rigid 107 kg rotor, 1500 rpm:

    >>> import numpy as np, liquidrotor as lr
    >>> from liquidrotor.structure import (Structure, ShaftElement, PointMass,
    ...                                    FilmBearingStation, equilibrium)
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5},
    ...               [ShaftElement("A", "B", d_out=0.4, d_in=0.39)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> eq = equilibrium(s, lr.Q_(1500, "rpm"))
    >>> eq.eps.round(3), bool(np.isclose(eq.load_magnitude.sum(), eq.weight))
    (array([0.071, 0.071]), True)
    """
    if not isinstance(structure, Structure):
        raise ParameterError(f"equilibrium: structure must be a Structure, "
                             f"got {type(structure).__name__}")  # fmt: skip
    w = speed_rad_s(speed)
    if w.ndim:
        raise ParameterError("equilibrium: speed must be one speed")
    w = float(w)
    gravity = own_gravity(structure, gravity)
    f = gravity_load(structure, gravity, g)
    p = _Problem(structure, w, f)
    if start is None:
        z = np.zeros(p.m)
        _, J0 = p.residual(z, 1.0)
        try:  # the linear solution with the films' stiffness at the centre
            z = np.linalg.solve(J0, p.f if p.m == p.n else np.concatenate(
                [p.f, np.zeros(p.m - p.n)]))  # fmt: skip
        except np.linalg.LinAlgError:
            raise ParameterError(
                "equilibrium: the stiffness is singular: the rotor needs bearings that carry "
                "it (at zero speed a film carries no static load)") from None  # fmt: skip
        if p.outside(z) or not np.all(np.isfinite(z)):
            z = np.zeros(p.m)
    else:
        z = np.asarray(start, dtype=float).ravel()
        if z.size != p.n or not np.all(np.isfinite(z)):
            raise ParameterError(f"equilibrium: start must be {p.n} finite numbers (the dofs), "
                                 f"got shape {z.shape}")  # fmt: skip
        z = np.concatenate([z, np.zeros(p.m - p.n)])
        if p.outside(z):
            z = np.zeros(p.m)
    sol, its = _newton(p, z, 1.0, tol)
    total = its
    how = "Newton from the linearised start"
    if sol is None:  # continuation in the load fraction
        lam, step, z = 0.0, 0.1, np.zeros(p.m)
        while lam < 1.0:
            trial = min(1.0, lam + step)
            zt, its = _newton(p, z, trial, tol)
            total += its
            if zt is None:
                step *= 0.5
                if step < 1e-4:
                    raise _no_solution(p, z, lam) from None
                continue
            z, lam, step = zt, trial, min(2.0 * step, 0.25)
        sol, how = z, "continuation in the load"
    return _result(p, sol, gravity, total, how)


def _no_solution(p: _Problem, z: np.ndarray, lam: float) -> BearingContactError:
    eps = [math.hypot(*p.journal(z, k)) / st.C for k, st in enumerate(p.films)]
    k = int(np.argmax(eps)) if eps else 0
    where = f"station {p.films[k].tag!r} at eps {eps[k]:.4g}" if eps else "no film station"
    return BearingContactError(
        f"equilibrium: the films cannot carry the load at {p.w:.6g} rad/s: no equilibrium "
        f"with every journal inside its clearance beyond {100 * lam:.3g} % of the gravity load "
        f"({where}; at zero or low speed a film carries little or no static load)")


def _result(p: _Problem, z: np.ndarray, gravity: str, its: int, how: str) -> StaticEquilibrium:
    s = p.s
    n = p.n
    q = z[:n]
    tags, pos, K, C, load = [], [], [], [], []
    pins = {id(st): k for k, st in enumerate(p.pins)}
    films = {id(st): k for k, st in enumerate(p.films)}
    for st in s.films:
        tags.append(st.tag)
        if id(st) in pins:
            k = pins[id(st)]
            pos.append(np.zeros(2))
            load.append(-np.array(z[n + 2 * k:n + 2 * k + 2]))  # the reaction on the journal
            K.append(np.zeros((2, 2)))
            C.append(np.zeros((2, 2)))
            continue
        d = p.journal(q, films[id(st)])
        pos.append(d)
        load.append(-np.array(st.force(d[0], d[1], speed=p.w)))
        k_, c_ = st.coefficients(d[0], d[1], speed=p.w)
        K.append(k_)
        C.append(c_)
    ns = len(tags)
    pos = np.array(pos).reshape(ns, 2)
    Cl = np.array([st.C for st in s.films])
    eps = np.hypot(pos[:, 0], pos[:, 1]) / Cl if ns else np.zeros(0)
    att = np.where(eps > 0, np.degrees(np.arctan2(pos[:, 1], pos[:, 0])), 0.0) if ns else eps
    weight = float(sum(p.f[i] for i, d in enumerate(s.dofs) if d.endswith(".x")))
    load = np.array(load).reshape(ns, 2)
    if gravity == "across":
        msg = (f"equilibrium at {p.w:.6g} rad/s under {weight:.6g} N ({how}, {its} iterations); "
               f"the films carry {np.hypot(load[:, 0], load[:, 1]).sum():.6g} N, largest eps "
               f"{eps.max() if ns else 0.0:.4g}")  # fmt: skip
    else:
        msg = (f"gravity {gravity}: no lateral load, the journals stay centred (eps 0); "
               "a centred film has no direct stiffness, only cross-coupling (see its modes "
               "for oil whirl)")  # fmt: skip
    return StaticEquilibrium(p.w, gravity, q.copy(), s.dofs, tuple(tags), pos, eps, att,
                             Cl * (1.0 - eps) if ns else eps, load, np.array(K).reshape(ns, 2, 2),
                             np.array(C).reshape(ns, 2, 2), weight, its, "ok", msg)  # fmt: skip

