"""Linear whirl stability of a balanced rotor with liquid fillings: continuous model or ring.

Any rotor's structure (:class:`liquidrotor.structure.Structure`) is joined to liquids given as
complex descriptor blocks (:mod:`liquidrotor.model.continuum`: inviscid potential flow or
viscous collocation; :func:`liquidrotor.model.ring.ring_liquid_blocks`: the discrete ring), one
per filled node. At a speed Omega the structure is linearised (:class:`LiquidSystem`): every
film station is replaced by its coefficients at the static equilibrium under the filled
rotor's weight (:func:`liquidrotor.structure.linearised`), a rigid station clamps its journal,
and the first-order system of M q'' + (C + Omega G) q' + K(Omega) q = F is, with v = q',

    q' = v,   M v' = -K q - (C + Omega G) v + sum_k B_k F_k,
    E_k y_k' + e_v v_k' = A_k y_k                    (liquid k on its node's v_k = v_x + i v_y)
    F_k = -(m_k - m_in) v_k' - f_E y_k' + f_A y_k    (eq. C2; m_in of the liquid already in M)

in complex coordinates z = x + i y when the linear structure is isotropic (its matrices act on
every (x, y) and (theta_x, theta_y) pair as complex numbers: rigid or isotropic supports; the
sign of Im(lambda) is then the whirl direction), and otherwise in real coordinates with the
liquid's blocks realified (anisotropic film coefficients under the load, or a beam's
rotations). Rings (:class:`~liquidrotor.structure.RingFilling`) are in the structure's
matrices; a :class:`~liquidrotor.structure.LiquidFilling` puts its mass in M (the statics and
the rigid views) and its continuum blocks here.

The paper's rotor is one such structure (:func:`liquidrotor.model.paper_structure.structure_of`
of its empty variant, the liquid's mass on the disk), in Table 1's units of the empty rotor
(masses in m_B + m_D, time in sqrt(C/g); a Dimensionless rotor is the Dimensional one of mass,
clearance and gravity 1): eigenvalues in units of sqrt(g/C), speeds omega_bar, the whirl ratio
Im(lambda)/omega_bar, positive for forward whirl. Gravity enters only through the journals'
static eccentricity; the liquid does not feel it (section 2.3: "the balanced rotor without
external force fields"). A general structure's eigenvalues are in 1/s, its speeds in rad/s
(Hz or rpm at the edges).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq
from threadpoolctl import threadpool_limits

from ..errors import ParameterError
from ..limits import check_scan, check_size
from ..model.continuum import LiquidBlocks, LiquidModel, liquid_model
from ..model.fill import DimensionlessFill, LiquidFill
from ..model.paper_structure import structure_of
from ..model.parameters import Dimensional, Dimensionless
from ..model.ring import ring_liquid_blocks
from ..structure import PointMass, linearised
from ..structure import Structure as GeneralStructure
from ..structure.statics import G_STANDARD
from ..units import is_quantity, speed_to_hz

__all__ = [
    "ContinuumStability",
    "LiquidSystem",
    "RingLiquid",
    "Structure",
    "continuum_stability",
    "eigenvalues",
    "ring_stability",
]

UNITS = ("Hz", "rpm", "omega_bar")


class _Linear(NamedTuple):
    """The linear structure at one speed in the system's units, ready for the liquids.

    ``M``, ``C`` (damping with the gyroscopic Omega G) and ``K`` on the free dofs (pinned
    journals removed), complex on the pairs z = x + i y when the structure is isotropic
    (``complex_``), else real; ``taps`` are the rows of each filling's node (one complex row,
    or the x and y rows), ``probe`` those of the node whose whirl direction is reported.
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    taps: tuple
    probe: tuple
    complex_: bool


@dataclass(frozen=True, eq=False)
class LiquidSystem:
    """A rotor's structure with its liquid fillings, linearised per speed (module docstring).

    Parameters
    ----------
    structure : liquidrotor.structure.Structure
        The rotor (its film stations are linearised at the static equilibrium at each speed,
        :func:`liquidrotor.structure.linearised`; rigid stations pin their journal).
    nodes : tuple of str
        The nodes that carry a liquid model, in the order of the models given to
        :func:`eigenvalues`.
    loads : tuple of float
        The liquid mass already in the structure's M at each of them (system units): the
        coupling adds only the rest of the liquid's rigid mass.
    mass, time : float
        Units of the system: M / mass, C time / mass, K time^2 / mass, speeds and eigenvalues
        in 1 / time (1 and 1: SI; the paper's rotor: Table 1's m and sqrt(C/g)).
    gravity : {"across", "along", "off"} or None
        The equilibrium's gravity; None takes the structure's own (``Structure.gravity``).
    g : float
        Gravity, m/s^2.
    paper : bool
        The paper's rotor (speeds omega_bar in messages).
    """

    structure: GeneralStructure
    nodes: tuple[str, ...] = ()
    loads: tuple[float, ...] = ()
    mass: float = 1.0
    time: float = 1.0
    gravity: str | None = None
    g: float = G_STANDARD
    paper: bool = False

    @classmethod
    def of(cls, rotor: Dimensional | Dimensionless, load: float = 0.0) -> LiquidSystem:
        """The paper's (half) rotor without its ring, the liquid's mass ``load`` (in the empty
        rotor's mass m_B + m_D) on the disk, in Table 1's units of the empty rotor: the film
        is linearised at the static equilibrium of the filled rotor's weight."""
        p = _si_rotor(rotor)
        m = p.m_B + p.m_D
        s = structure_of(p)
        s = dataclasses.replace(s, point_masses=(*s.point_masses,
                                                 PointMass("disk", float(load) * m)))
        return cls(s, ("disk",), (float(load),), m, math.sqrt(p.C / p.g), "across", p.g, True)

    @property
    def rigid(self) -> bool:
        """No film to linearise: every station pins its journal (or there is none)."""
        return all(st.pinned for st in self.structure.films)

    @cached_property
    def _cache(self) -> dict:
        return {}

    def linear(self, w: float) -> _Linear:
        """The linear structure at speed ``w`` (1 / time; cached per speed: scans, edge
        searches and fits revisit the same speeds)."""
        if w not in self._cache:
            self._cache[w] = self._linear(float(w))
        return self._cache[w]

    def _linear(self, w: float) -> _Linear:
        s, om = self.structure, w / self.time
        pins = [st for st in s.films if st.pinned]
        if pins and len(pins) < len(s.films):
            raise ParameterError(
                f"station {pins[0].tag!r} pins its journal ({pins[0].model.model} bearing) "
                "beside film stations: give it as a stiff BearingElement")  # fmt: skip
        if any(st.link is not None for st in pins):
            raise ParameterError("a rigid station on a support cannot pin its journal: give "
                                 "it as a stiff BearingElement")  # fmt: skip
        lin = dataclasses.replace(s, films=()) if pins else linearised(s, om, self.gravity,
                                                                        self.g)[0]
        mat = lin.matrices(om)
        clamped = {s.dof_index(f"{st.node}.{a}") for st in pins for a in "xy"}
        keep = [i for i in range(s.n_dof) if i not in clamped]
        sub = lambda X: X[np.ix_(keep, keep)]  # noqa: E731
        M = sub(mat.M) / self.mass
        C = sub(mat.C + om * mat.G) * self.time / self.mass
        K = sub(mat.K) * self.time**2 / self.mass
        row = {s.dofs[i]: r for r, i in enumerate(keep)}
        pairs = _pairs([s.dofs[i] for i in keep])
        probe_node = (self.nodes or tuple(d.node for d in s.disks) or (s.node_order[0],))[0]
        if pairs is not None and all(_isotropic(X, *pairs) for X in (M, C, K)):
            px, py = pairs
            cx = lambda X: X[np.ix_(px, px)] + 1j * X[np.ix_(py, px)]  # noqa: E731
            at = {i: k for k, i in enumerate(px)}
            taps = tuple((at[row[f"{nd}.x"]],) for nd in self.nodes)
            probe = (at[row[f"{probe_node}.x"]],)
            return _Linear(cx(M), cx(C), cx(K), taps, probe, True)
        taps = tuple((row[f"{nd}.x"], row[f"{nd}.y"]) for nd in self.nodes)
        probe = (row[f"{probe_node}.x"], row[f"{probe_node}.y"])
        return _Linear(M, C, K, taps, probe, False)


#: The name the paper's analyses and fits use for the coupled system.
Structure = LiquidSystem


def _si_rotor(rotor) -> Dimensional:
    """The empty variant of a paper rotor in SI units; a Dimensionless one as the Dimensional
    rotor of mass 1 kg, clearance 1 m and gravity 1 m/s^2, whose SI numbers are its Table 1
    groups (R_B = 1000 C, B_B from the bearing's B/R, eta_B from sigma)."""
    if isinstance(rotor, Dimensional):
        return rotor.variant("empty")
    if not isinstance(rotor, Dimensionless):
        raise ParameterError(f"expected a Dimensional or Dimensionless rotor or a Structure, "
                             f"got {type(rotor).__name__}")  # fmt: skip
    q = rotor.variant("empty")
    b = q.bearing
    if b.dimensional_parameters:  # Table 1's units are the SI numbers at m = C = g = 1
        b = dataclasses.replace(b, units="SI")
    R = 1000.0
    B = R * (getattr(b, "B_over_R", None) or 0.5)
    return Dimensional(m_B=q.m_B, m_D=q.m_D, k_D=q.k_D, d_a=q.d_a, e_D=q.rho, R_B=R, B_B=B,
                       C=1.0, eta_B=2.0 * q.sigma / (R * B**3), g=1.0, m_e=q.m_e,
                       bearing=b)  # fmt: skip


def _pairs(dofs: list[str]) -> tuple[list[int], list[int]] | None:
    """Rows of the x-like and y-like dof of every pair ((x, y), (theta_x, theta_y)), or None
    when a dof has no partner."""
    at = {d: i for i, d in enumerate(dofs)}
    px, py = [], []
    for d, i in at.items():
        base, _, ax = d.rpartition(".")
        if ax in ("x", "theta_x"):
            j = at.get(f"{base}.{ax[:-1]}y")
            if j is None:
                return None
            px.append(i)
            py.append(j)
    return (px, py) if 2 * len(px) == len(dofs) else None


def _isotropic(X: np.ndarray, px: list[int], py: list[int]) -> bool:
    """X acts on the pairs as a complex matrix (blocks [[A, -B], [B, A]])."""
    tol = 1e-12 * max(np.abs(X).max(), 1e-300)
    a, b = np.ix_(px, px), np.ix_(py, py)
    return (np.abs(X[a] - X[b]).max() <= tol
            and np.abs(X[np.ix_(px, py)] + X[np.ix_(py, px)]).max() <= tol)  # fmt: skip


@dataclass(frozen=True)
class RingLiquid(LiquidModel):
    """The discrete ring (eqs. 9-10, Table 1 groups of the empty rotor) as a liquid model.

    ``k_R2`` is the speed-squared spring of the speed-dependent variant, k = k_R + k_R2 omega^2;
    ``m_0`` the liquid mass carried rigidly by the disk.
    """

    m_0: float
    m_R: float
    k_R: float
    d_xi: float
    d_zeta: float
    k_R2: float = 0.0
    fill: DimensionlessFill | None = None

    @property
    def name(self) -> str:
        return "ring"

    def blocks(self, omega_bar: float) -> LiquidBlocks:
        return ring_liquid_blocks(
            self.m_0, self.m_R, self.k_R, self.d_xi, self.d_zeta, omega_bar, self.k_R2
        )


def _realified(Z: np.ndarray) -> np.ndarray:
    """A complex matrix acting on (Re, Im) parts: [[Re, -Im], [Im, Re]]."""
    return np.block([[Z.real, -Z.imag], [Z.imag, Z.real]])


def _assemble(lin: _Linear, blocks: list[LiquidBlocks], loads) -> tuple[np.ndarray, np.ndarray]:
    """(E, A) of the structure's first-order system [q, q'] with every liquid's states.

    The liquid k's states y obey E_k y' + e_v v' = A_k y on the velocity v of its node, which
    receives F = -(mass - load) v' - f_E y' + f_A y (the load is already in M). On a real
    (anisotropic) structure the complex blocks act on (Re y, Im y) and (v_x, v_y).
    """
    n = lin.M.shape[0]
    cplx = lin.complex_
    emb = (lambda Z: Z) if cplx else _realified
    sizes = [(1 if cplx else 2) * lb.E.shape[0] for lb in blocks]
    N = 2 * n + sum(sizes)
    E = np.zeros((N, N), dtype=complex if cplx else float)
    A = np.zeros_like(E)
    E[:n, :n] = np.eye(n)
    A[:n, n:2 * n] = np.eye(n)
    E[n:2 * n, n:2 * n] = lin.M
    A[n:2 * n, :n] = -lin.K
    A[n:2 * n, n:2 * n] = -lin.C
    o = 2 * n
    for lb, tap, size, load in zip(blocks, lin.taps, sizes, loads, strict=True):
        L, v = slice(o, o + size), n + np.array(tap)
        E[L, L] = emb(lb.E)
        A[L, L] = emb(lb.A)
        E[L, v] = emb(lb.e_v[:, None])
        E[v, L] += emb(lb.f_E[None, :])
        A[v, L] += emb(lb.f_A[None, :])
        E[v, v] += lb.mass - load
        o += size
    return E, A


def _models(model) -> tuple[LiquidModel, ...]:
    return (model,) if isinstance(model, LiquidModel) else tuple(model)


def eigenvalues(st: LiquidSystem, model, w: float, vectors: bool = False):
    """All eigenvalues (units 1 / ``st.time``), sorted by descending real part, at speed w.

    ``model`` is one LiquidModel, or one per node of ``st`` (in the system's units). With
    ``vectors``, also the signed whirl ratio of the least stable mode (forward > 0).
    """
    models = _models(model)
    lin = st.linear(w)
    E, A = _assemble(lin, [m.blocks(w) for m in models], st.loads)
    M = np.linalg.solve(E, A)
    lam = np.linalg.eigvals(M).astype(complex)
    lam = lam[np.argsort(-lam.real, kind="stable")]
    if any(m.name == "viscous" for m in models):
        for i in range(min(REFINED, lam.size)):
            lam[i] = _refine(E, A, lam[i])
        lam = lam[np.argsort(-lam.real, kind="stable")]
    if not vectors:
        return lam
    return lam, _whirl_ratio(lin, M, lam, w)


REFINED = 4  # least stable eigenvalues of the viscous model refined on the equilibrated pencil


def _refine(E: np.ndarray, A: np.ndarray, lam: complex, steps: int = 6) -> complex:
    """An eigenvalue of A x = lam E x refined by Newton's method on the row-equilibrated pencil.

    The viscous rows of A are of order nu_bar N^4 (the collocated L1^2), the rotor's and the
    surface's of order one, so the eigenvalues of E^-1 A carry an absolute round-off of about
    eps nu_bar N^4: relative 1e-6..1e-2 in the growth of the slow modes at nu_bar >= 10 or
    N >= 64, although the discretisation has converged. Scaled to rows of unit size, the
    pencil's residual (A - lam E) x has a relative round-off of eps in every row, and Newton's
    method on [(A - lam E) x = 0, c.x = 1] (bordered, quadratic convergence) finds the
    eigenvalue to that accuracy: against the exact Bessel solution, the growth error at
    nu_bar = 100, N = 32 fell from 3e-3 to 7e-9 (relative), at nu_bar = 1e-2, N = 64 from
    7e-5 to 7e-8. The result is kept only if the steps reached the round-off (1e-6 of |lam|
    at most) and stayed near the start (2e-2).
    """
    s = 1.0 / np.maximum(np.abs(A).max(axis=1), abs(lam) * np.abs(E).max(axis=1))
    As, Es = A * s[:, None], E * s[:, None]
    n = A.shape[0]
    try:
        x = np.linalg.solve(As - lam * Es, Es @ np.ones(n))
    except np.linalg.LinAlgError:
        return lam  # lam is an eigenvalue to working precision
    x /= np.linalg.norm(x)
    c, mu, B = x.conj(), complex(lam), np.zeros((n + 1, n + 1), dtype=complex)
    B[n, :n] = c
    step = np.inf  # smallest Newton step: it stalls at the round-off (1e-9 at N = 64)
    for _ in range(steps):
        B[:n, :n] = As - mu * Es
        B[:n, n] = -Es @ x
        rhs = -np.concatenate([B[:n, :n] @ x, [c @ x - 1.0]])
        try:
            dx = np.linalg.solve(B, rhs)
        except np.linalg.LinAlgError:
            break
        x, mu, step = x + dx[:n], mu + dx[n], min(step, abs(dx[n]))
        if not np.isfinite(mu):
            return lam
    ok = step < 1e-6 * max(1.0, abs(mu)) and abs(mu - lam) < 2e-2 * max(1.0, abs(lam))
    return mu if ok else lam


def _whirl_ratio(lin: _Linear, M: np.ndarray, lam: np.ndarray, w: float) -> float:
    top = lam[0]
    if lin.complex_:
        return float(top.imag / w)
    # real system: pick the member with Im > 0 and read the direction off its eigenvector
    if top.imag < 0.0 and lam.size > 1 and abs(lam[1] - np.conj(top)) < 1e-8 * abs(top):
        top = lam[1]
    lam0 = complex(top.real, abs(top.imag))
    n = M.shape[0]
    shift = lam0 + 1e-10 * max(1.0, abs(lam0))
    x = np.linalg.solve(M - shift * np.eye(n), np.ones(n))
    X, Y = x[lin.probe[0]], x[lin.probe[1]]
    forward = abs(X + 1j * Y) >= abs(X - 1j * Y)
    return float((1.0 if forward else -1.0) * lam0.imag / w)


@dataclass(frozen=True)
class ContinuumStability:
    """Stability of the balanced rotor with a liquid over a speed range.

    Attributes
    ----------
    omega_bar : numpy.ndarray
        Scan speeds omega_bar.
    speed : numpy.ndarray
        The same speeds in ``unit`` (Hz, rpm or omega_bar).
    eigenvalues : numpy.ndarray
        (speed, mode), units sqrt(g/C), descending real part.
    growth, whirl_ratio : numpy.ndarray
        Real part of the least stable eigenvalue (sqrt(g/C)) and its signed whirl ratio.
    bands, bands_omega_bar : list of (float, float)
        Unstable speed bands in ``unit`` and in omega_bar; an edge at the end of the range
        means the band continues beyond it.
    unit : str
        Unit of ``speed`` and ``bands``: "Hz", "rpm" or "omega_bar".
    model : str
        "inviscid", "viscous" or "ring".
    rigid : bool
        Rigid supports (RigidBearing) rather than the linearised film.
    status, message : str
        "ok", or "unresolved" when the viscous collocation's least stable eigenvalue changed by
        more than 1e-3 of its modulus on refinement (message: where and how much).
    attrs : dict
        Provenance: the rotor's parameters, the filling's groups, the collocation size
        (``n_cheb``) and its estimated relative error (``resolution_error``, viscous only).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> rotor = lr.presets.paper().replace(bearing=lr.RigidBearing(), d_a=0.0)
    >>> fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
    ...                      mass=0.7515)
    >>> st = lr.continuum_stability(rotor, fill, 300.0, 1500.0, n=8)
    >>> st.model, st.rigid, st.unit, st.eigenvalues.shape[0]
    ('inviscid', True, 'Hz', 8)
    """

    omega_bar: np.ndarray
    speed: np.ndarray
    unit: str
    eigenvalues: np.ndarray
    growth: np.ndarray
    whirl_ratio: np.ndarray
    bands: list
    bands_omega_bar: list
    model: str
    rigid: bool
    status: str
    message: str
    attrs: dict = field(default_factory=dict)

    def to_dataset(self):
        """The scan as an xarray Dataset (growth rate, whirl ratio, all eigenvalues).

        Returns
        -------
        xarray.Dataset
            ``growth_rate``, ``eigenvalue_real``, ``eigenvalue_imag`` (sqrt(g/C)),
            ``whirl_ratio`` and ``omega_bar`` on ``speed`` (in :attr:`unit`); the bands on
            ``band``; model, supports, status, message in the attributes.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> rotor = lr.presets.paper().replace(bearing=lr.RigidBearing(), d_a=0.0)
        >>> fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
        ...                      mass=0.7515)
        >>> ds = lr.continuum_stability(rotor, fill, 300.0, 1500.0, n=8).to_dataset()
        >>> ds["speed"].attrs["units"], ds.attrs["supports"]
        ('Hz', 'rigid')
        """
        import xarray as xr

        ds = xr.Dataset(
            {
                "growth_rate": ("speed", self.growth),
                "whirl_ratio": ("speed", self.whirl_ratio),
                "eigenvalue_real": (("speed", "mode"), self.eigenvalues.real),
                "eigenvalue_imag": (("speed", "mode"), self.eigenvalues.imag),
                "omega_bar": ("speed", self.omega_bar),
                "band_low": ("band", [b[0] for b in self.bands]),
                "band_high": ("band", [b[1] for b in self.bands]),
            },
            coords={"speed": self.speed},
        )
        for v in ("growth_rate", "eigenvalue_real", "eigenvalue_imag"):
            ds[v].attrs["units"] = "sqrt(g/C)"
        ds["whirl_ratio"].attrs["long_name"] = "Im(lambda)/omega_bar, forward > 0"
        ds["speed"].attrs["units"] = self.unit
        ds["band_low"].attrs["units"] = ds["band_high"].attrs["units"] = self.unit
        ds.attrs.update(
            {
                "model": self.model,
                "supports": "rigid" if self.rigid else "bearing film",
                "status": self.status,
                "message": self.message,
            }
        )
        ds.attrs.update({k: v for k, v in self.attrs.items() if isinstance(v, (int, float, str))})
        return ds

    def plot(self, axes=None, label=None, style=None):
        """Growth rate and whirl ratio of the least stable mode against speed, bands shaded.

        Parameters
        ----------
        axes : pair of matplotlib.axes.Axes, optional
            Draw into them (several models on one figure).
        label : str, optional
            Legend name (default the model).
        style : dict, optional
            Line properties (``color`` also shades the bands).

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> import liquidrotor as lr
        >>> rotor = lr.presets.paper().replace(bearing=lr.RigidBearing(), d_a=0.0)
        >>> fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
        ...                      mass=0.7515)
        >>> fig = lr.continuum_stability(rotor, fill, 300.0, 1500.0, n=8).plot()
        >>> fig.axes[1].get_xlabel()
        'speed [Hz]'
        """
        from ..plots import plot_liquid_stability

        return plot_liquid_stability(self, axes=axes, label=label, style=style)


def _grid(rotor, f_min, f_max, n, unit) -> tuple[np.ndarray, np.ndarray]:
    if unit not in UNITS:
        raise ParameterError(f"unit must be one of {UNITS}, got {unit!r}")
    speed = _speeds(f_min, f_max, n)
    if unit == "omega_bar":
        return speed, speed
    if not isinstance(rotor, Dimensional):
        raise ParameterError(f"unit = {unit!r} needs a Dimensional rotor; use unit='omega_bar'")
    hz = speed / 60.0 if unit == "rpm" else speed
    return speed, np.array([rotor.omega_bar(f) for f in hz])


def _speeds(f_min, f_max, n) -> np.ndarray:
    if is_quantity(f_min) or is_quantity(f_max):
        raise ParameterError("f_min, f_max: speeds with units (Hz, rpm, rad/s) are taken for "
                             "a general rotor; for the paper's rotor give numbers in `unit`")
    for name, v in (("f_min", f_min), ("f_max", f_max)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0.0):
            raise ParameterError(f"{name} must be a finite number > 0, got {v!r}")
    if not f_max > f_min:
        raise ParameterError(f"f_max = {f_max!r} must be > f_min = {f_min!r}")
    return np.linspace(f_min, f_max, check_scan("n", n))


def _to_unit(rotor, w: float, unit: str) -> float:
    if rotor is None:  # a structure: w in rad/s
        return w / RAD_S[unit]
    if unit == "omega_bar":
        return w
    hz = rotor.hz(w)
    return hz * 60.0 if unit == "rpm" else hz


def _scan(st: Structure, model: LiquidModel, grid: np.ndarray):
    lams, ratios = [], []
    for w in grid:
        lam, r = eigenvalues(st, model, w, vectors=True)
        lams.append(lam)
        ratios.append(r)
    return np.array(lams), np.array(ratios)


def _threshold(lam: np.ndarray, w: float, min_growth: float) -> float:
    """Growth counted as instability: min_growth per radian of rotation, and at least the
    round-off of a neutral mode, 1e-9 of the modulus of the eigenvalue under test (lam[0], the
    least stable one) or of the speed.

    The floor is relative to the physical mode tested, never to the largest frequency of the
    spectrum: the viscous collocation's fast modes (|lam| up to about 4e4 nu_bar at N = 16, and
    growing as N^4) are spurious and would lift the floor above the slow wave's growth (strict
    bands lost or shrunk at nu_bar >= 10).
    """
    return max(1e-9 * max(1.0, abs(complex(lam[0])), w), min_growth * w)


def _growth(st, model, w, min_growth=0.0) -> float:
    lam = eigenvalues(st, model, w)
    return float(lam[0].real) - _threshold(lam, w, min_growth)


def find_bands(st: Structure, model: LiquidModel, grid: np.ndarray, lams: np.ndarray,
               min_growth: float = 0.0) -> list:  # fmt: skip
    """Unstable bands (omega_bar) from a scan, edges refined by Brent's method (xtol 1e-9).

    A speed counts as unstable where the largest real part exceeds ``min_growth`` omega_bar
    (growth per radian of rotation; 0: strict linear instability).
    """
    pairs = zip(lams, grid, strict=True)
    g = np.array([lam[0].real - _threshold(lam, w, min_growth) for lam, w in pairs])
    unstable = g > 0.0
    bands, start = [], None
    edge = lambda a, b: _edge(st, model, a, b, min_growth)  # noqa: E731
    for i, u in enumerate(unstable):
        if u and start is None:
            start = grid[0] if i == 0 else edge(grid[i - 1], grid[i])
        if not u and start is not None:
            bands.append((start, edge(grid[i - 1], grid[i])))
            start = None
    if start is not None:
        bands.append((start, grid[-1]))
    return bands


def _edge(st, model, a, b, min_growth) -> float:
    f = lambda w: _growth(st, model, w, min_growth)  # noqa: E731
    return brentq(f, a, b, xtol=1e-9 * b, rtol=1e-12)


def _check_resolution(st, models, grid) -> tuple[str, str, float | None]:
    """Status, message and the estimated relative error of the least stable eigenvalue at the
    highest speed (each viscous liquid's N against 1.5 N + 1; None without a viscous one)."""
    models = _models(models)
    viscous = [m for m in models if m.name == "viscous"]
    if not viscous:
        return "ok", "", None
    w = grid[-1]
    refs = tuple(liquid_model(m.fill, "viscous", n=int(1.5 * m.n) + 1) if m.name == "viscous"
                 else m for m in models)  # fmt: skip
    n, n_ref = max(m.n for m in viscous), max(m.n for m in refs if m.name == "viscous")
    a = eigenvalues(st, models, w)[0]
    b = eigenvalues(st, refs, w)[0]
    err = abs(a.real - b.real) / max(abs(b), 1e-12)
    where = f"omega_bar = {w:.4g}" if st.paper else f"{w:.4g} rad/s"
    if err > 1e-3:
        return "unresolved", (
            f"viscous collocation with N = {n} not converged at {where}: the "
            f"largest growth rate changes by {err:.2e} of the eigenvalue's modulus with "
            f"N = {n_ref} (Stokes layers thinner than the collocation resolves)"
        ), err
    return "ok", (f"collocation N = {n}; largest growth rate converged to {err:.1e} "
                  f"(against N = {n_ref})"), err  # fmt: skip


def continuum_stability(
    rotor: Dimensional | Dimensionless | GeneralStructure,
    fill: LiquidFill | DimensionlessFill | None = None,
    f_min: float | None = None,
    f_max: float | None = None,
    n: int = 200,
    *,
    unit: str = "Hz",
    model: str = "auto",
    n_cheb: int | None = None,
    min_growth: float = 0.0,
    gravity: str | None = None,
    g: float = G_STANDARD,
) -> ContinuumStability:
    """Linear whirl stability of the balanced rotor with the continuous liquid (section 2.3).

    Parameters
    ----------
    rotor : Dimensional, Dimensionless or liquidrotor.structure.Structure
        The paper's rotor (a filled one counts without its ring; its bearing decides the
        supports: RigidBearing -> rigid supports; a film or linear bearing -> linearised at
        the balanced rotor's static equilibrium at each speed), or any rotor's structure with
        its :class:`~liquidrotor.structure.LiquidFilling` s on any nodes (its film stations
        linearised at the equilibrium at each speed, its rings in its matrices).
    fill : LiquidFill or DimensionlessFill, optional
        The paper rotor's liquid (a DimensionlessFill with a Dimensionless rotor); none for a
        structure (it carries its fillings).
    f_min, f_max : float
        Speed range in ``unit``.
    n : int
        Scan points (>= 2); band edges are refined between them.
    unit : {"Hz", "rpm", "omega_bar", "rad/s"}
        Unit of the speeds and bands (a Dimensionless rotor needs "omega_bar"; "omega_bar"
        for the paper's rotor only, "rad/s" for a structure only). A structure's
        eigenvalues and growth rates are in 1/s, the paper rotor's in sqrt(g/C).
    model : {"auto", "inviscid", "viscous"}
        Potential flow (closed form) or linearised Navier-Stokes; "auto" by the viscosity.
    n_cheb : int, optional
        Chebyshev intervals of the viscous model (default from the Ekman number at f_max: the
        fewest that resolve the Stokes layers; more only add round-off, see
        :mod:`liquidrotor.model.continuum`). The estimated error is ``attrs["resolution_error"]``.
    min_growth : float
        Growth per radian of rotation, Re(lambda)/omega, below which a speed counts as stable
        for ``bands`` (default 0: strict linear stability, up to the round-off of a neutral
        mode, 1e-9 of the tested eigenvalue's modulus). A viscous liquid without external
        damping is weakly unstable at every speed above Kollmann's critical speed (growth of
        order nu); a small floor such as 1e-3 isolates the strongly unstable band.
    gravity : {"across", "along", "off"}
        A structure's gravity for the equilibrium of its films (the paper's rotor: across,
        its own g).
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float
        A structure's gravity, m/s^2.

    Returns
    -------
    ContinuumStability

    Raises
    ------
    ParameterError
        For bad speeds, unit, model, sizes or floor, a fill that does not suit the rotor, a
        structure without a LiquidFilling (its rings: :func:`ring_stability`), a rigid
        station beside film stations.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> rotor = lr.presets.paper().replace(bearing=lr.RigidBearing(), d_a=0.0)
    >>> fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
    ...                      mass=0.7515)
    >>> st = lr.continuum_stability(rotor, fill, 300.0, 1500.0, n=40)
    >>> [(round(lo), round(hi)) for lo, hi in st.bands], st.status
    ([(460, 1152)], 'ok')
    """
    if n_cheb is not None:  # a dense complex pencil of about 4 (n_cheb + 1) rows, a few copies
        check_size("n_cheb", n_cheb, minimum=8, maximum=4096,
                   memory=lambda m: 8 * (4 * (m + 1)) ** 2 * 16, what="the viscous pencil")
    if isinstance(rotor, GeneralStructure):
        if fill is not None:
            raise ParameterError("continuum_stability: a structure carries its fillings "
                                 "(LiquidFilling at a node); give fill=None")  # fmt: skip
        if not rotor.liquids:
            raise ParameterError("continuum_stability: the structure has no LiquidFilling "
                                 "(for its rings use ring_stability)")  # fmt: skip
        speed, grid = _structure_grid(f_min, f_max, n, unit)
        st = LiquidSystem(rotor, tuple(f.node for f in rotor.liquids),
                          tuple(f.mass for f in rotor.liquids), gravity=gravity, g=g)
        lm = tuple(liquid_model(_groups(f), model, n=n_cheb, omega_bar=grid[-1])
                   for f in rotor.liquids)  # fmt: skip
        return _result(None, st, lm, speed, grid, unit, None, _floor(min_growth))
    speed, grid = _grid(rotor, f_min, f_max, n, unit)
    fq = _dimensionless_fill(rotor, fill)
    st = LiquidSystem.of(rotor, load=fq.mass)
    lm = liquid_model(fq, model, n=n_cheb, omega_bar=grid[-1])
    return _result(rotor, st, lm, speed, grid, unit, fq, _floor(min_growth))


def _groups(f) -> DimensionlessFill:
    """A LiquidFilling's groups for the continuum blocks in SI (mass kg, nu / a^2 in 1/s):
    with time in s and mass in kg the blocks are those of the Table 1 form."""
    return DimensionlessFill(filling_ratio=f.filling_ratio, mass=f.mass,
                             viscosity=f.kinematic_viscosity / f.radius**2)  # fmt: skip


STRUCTURE_UNITS = ("Hz", "rpm", "rad/s")
RAD_S = {"Hz": 2.0 * math.pi, "rpm": math.pi / 30.0, "rad/s": 1.0}  # rad/s per unit


def _structure_grid(f_min, f_max, n, unit) -> tuple[np.ndarray, np.ndarray]:
    """The scan of a structure: speeds in ``unit`` and in rad/s."""
    if unit not in STRUCTURE_UNITS:
        raise ParameterError(f"unit must be one of {STRUCTURE_UNITS} for a structure, "
                             f"got {unit!r}")  # fmt: skip
    # speeds with units are taken in any speed unit and read in ``unit``
    f_min, f_max = (speed_to_hz(v, k) * 2.0 * math.pi / RAD_S[unit] if is_quantity(v) else v
                    for k, v in (("f_min", f_min), ("f_max", f_max)))  # fmt: skip
    speed = _speeds(f_min, f_max, n)
    return speed, speed * RAD_S[unit]


def _floor(min_growth) -> float:
    g = float(min_growth)
    if not (math.isfinite(g) and g >= 0.0):
        raise ParameterError(f"min_growth must be a finite number >= 0, got {min_growth!r}")
    return g


def ring_stability(rotor, ring: RingLiquid | None = None, f_min=None, f_max=None, n=200, *,
                   unit="Hz", min_growth=0.0, gravity=None, g=G_STANDARD):
    """The scan of :func:`continuum_stability` for the discrete ring.

    Parameters
    ----------
    rotor : Dimensional, Dimensionless or liquidrotor.structure.Structure
        The paper's rotor (its empty variant), or a structure whose
        :class:`~liquidrotor.structure.RingFilling` s are in its matrices (continuous
        fillings count as their rigid mass).
    ring : RingLiquid, optional
        The paper rotor's ring in the empty rotor's groups; none for a structure.
    f_min, f_max : float
        Speed range in ``unit``.
    n : int
        Scan points (>= 2).
    unit : {"Hz", "rpm", "omega_bar", "rad/s"}
        As for :func:`continuum_stability`.
    min_growth : float
        Growth per radian of rotation counted as stable (>= 0).
    gravity : {"across", "along", "off"}
        A structure's gravity for its films' equilibrium.
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float
        A structure's gravity, m/s^2.

    Returns
    -------
    ContinuumStability
        With ``model`` "ring".

    Raises
    ------
    ParameterError
        For bad speeds, unit or floor, a ring with a structure (or none with a paper rotor).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import (Structure, PointMass, Spring, RingFilling,
    ...                                    BearingElement)
    >>> s = Structure({"disk": 0.0}, (), point_masses=[PointMass("disk", 10.0)],
    ...               bearings=[BearingElement("disk", kxx=4e5, cxx=20.0)],
    ...               rings=[RingFilling("disk", m=1.0, k=2e5, xi=5.0, zeta=0.0, R=0.05)],
    ...               planar=True)
    >>> r = ring_stability(s, None, 5.0, 60.0, n=12)
    >>> r.model, r.unit
    ('ring', 'Hz')
    """
    if isinstance(rotor, GeneralStructure):
        if ring is not None:
            raise ParameterError("ring_stability: a structure carries its rings (RingFilling "
                                 "at a node); give ring=None")  # fmt: skip
        speed, grid = _structure_grid(f_min, f_max, n, unit)
        st = LiquidSystem(rotor, gravity=gravity, g=g)
        return _result(None, st, (), speed, grid, unit, None, _floor(min_growth), "ring")
    if not isinstance(ring, RingLiquid):
        raise ParameterError(f"ring_stability: ring must be a RingLiquid for the paper's "
                             f"rotor, got {type(ring).__name__}")  # fmt: skip
    speed, grid = _grid(rotor, f_min, f_max, n, unit)
    st = LiquidSystem.of(rotor, ring.m_0 + ring.m_R)
    return _result(rotor, st, ring, speed, grid, unit, ring.fill, _floor(min_growth))


def _result(rotor, st, lm, speed, grid, unit, fq, min_growth=0.0, name=None
            ) -> ContinuumStability:  # fmt: skip
    with threadpool_limits(1, "blas"):  # small dense problems: one BLAS thread is fastest
        lams, ratios = _scan(st, lm, grid)
        bands_w = find_bands(st, lm, grid, lams, min_growth)
        status, message, err = _check_resolution(st, lm, grid)
    bands = [(_to_unit(rotor, a, unit), _to_unit(rotor, b, unit)) for a, b in bands_w]
    if not bands_w:
        message = ("stable throughout; " + message).rstrip("; ")
    attrs = {"min_growth": min_growth}
    if fq is not None:
        attrs = {"filling_ratio": fq.filling_ratio, "mass_ratio": fq.mass,
                 "viscosity_group": fq.viscosity}  # fmt: skip
    models = _models(lm)
    ns = [m.n for m in models if getattr(m, "n", None)]
    if ns:
        attrs["n_cheb"] = max(ns)
    if err is not None:
        attrs["resolution_error"] = err
    if rotor is None:
        attrs["eigenvalue_units"] = "1/s"
        attrs["liquid_nodes"] = ",".join(st.nodes)
    names = sorted({m.name for m in models})
    name = name or ("+".join(names) if names else "ring")
    return ContinuumStability(
        grid, speed, unit, lams, lams[:, 0].real, ratios, bands, bands_w, name, st.rigid,
        status, message, attrs,
    )  # fmt: skip


def _dimensionless_fill(rotor, fill) -> DimensionlessFill:
    if isinstance(fill, DimensionlessFill):
        return fill
    if isinstance(fill, LiquidFill):
        if not isinstance(rotor, Dimensional):
            raise ParameterError("a LiquidFill (SI) needs a Dimensional rotor; "
                                 "use DimensionlessFill with a Dimensionless rotor")  # fmt: skip
        return fill.to_dimensionless(rotor)
    raise ParameterError(f"expected LiquidFill or DimensionlessFill, got {type(fill).__name__}")
