"""Linear whirl stability of the balanced rotor with a liquid: continuous model or ring.

The rotor's structure (Table 1 groups of its *empty* variant, time in sqrt(C/g), lengths in C)
is joined to a liquid given as complex descriptor blocks (:mod:`liquidrotor.model.continuum`:
inviscid potential flow or viscous collocation; :func:`liquidrotor.model.ring.ring_liquid_blocks`:
the discrete ring). In complex coordinates z = x + i y (inertial frame) and v = z',

    z' = v
    m_B v_B' = -k_D (z_B - z_D) + F_B            (journal; absent on rigid supports)
    m_D v_D' = -d_a v_D - k_D (z_D - z_B) + F    (disk; F of the liquid, eq. C2)
    E y' + e_v v_D' = A y                        (liquid)

The bearing force is the film's linearisation at the balanced rotor's static equilibrium
(:func:`liquidrotor.bearing_coefficients`: F_B/(m g) = -K_bar x - D_bar x'/omega_bar, real
2 x 2, anisotropic under the load), so with a film bearing the system is written in real
coordinates (the complex blocks realified); on rigid supports it stays complex and the sign of
Im(lambda) is the whirl direction. Gravity enters only through the journal's static
eccentricity; the liquid does not feel it (section 2.3: "the balanced rotor without external
force fields"). Eigenvalues are in units of sqrt(g/C) as in :mod:`.linear`; the whirl ratio is
Im(lambda)/omega_bar, positive for forward whirl.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from scipy.optimize import brentq
from threadpoolctl import threadpool_limits

from ..errors import ParameterError
from ..limits import check_scan, check_size
from ..model.continuum import LiquidBlocks, LiquidModel, liquid_model
from ..model.fill import DimensionlessFill, LiquidFill
from ..model.parameters import Dimensional, Dimensionless
from ..model.ring import ring_liquid_blocks
from .linear import bearing_coefficients

__all__ = [
    "ContinuumStability",
    "RingLiquid",
    "Structure",
    "continuum_stability",
    "eigenvalues",
    "ring_stability",
]

UNITS = ("Hz", "rpm", "omega_bar")


@dataclass(frozen=True)
class Structure:
    """The empty rotor's linear structure (Table 1 groups) and its bearing linearisation.

    ``load`` is the liquid's mass in the empty rotor's units (m_F / (m_B + m_D)): the bearing
    carries the weight of the filled rotor, so the film is linearised at the static
    equilibrium of the rotor of mass m_B + m_D + m_F (and rescaled to the empty rotor's
    units, K and D times (1 + load)).
    """

    q: Dimensionless
    rigid: bool
    load: float = 0.0

    @classmethod
    def of(cls, rotor: Dimensional | Dimensionless, load: float = 0.0) -> Structure:
        q = rotor.variant("empty").to_dimensionless()
        return cls(q, not q.bearing.has_film, float(load))

    @cached_property
    def loaded(self) -> Dimensionless:
        """The rotor with the liquid's mass on the disk, in its own Table 1 groups."""
        q, s = self.q, 1.0 / (1.0 + self.load)
        return dataclasses.replace(
            q, m_B=q.m_B * s, m_D=1.0 - q.m_B * s, k_D=q.k_D * s, d_a=q.d_a * s,
            sigma=q.sigma * s, m_e=None, bearing=q.bearing.rescaled(s),
        )  # fmt: skip

    @cached_property
    def _bearing_cache(self) -> dict:
        return {}

    def bearing(self, w: float) -> tuple[np.ndarray, np.ndarray]:
        """(K_bar, D_bar / omega_bar) of the journal film at omega_bar = w (empty rotor's units;
        cached per speed: scans, edge searches and fits revisit the same speeds)."""
        cache = self._bearing_cache
        if w not in cache:
            bc = bearing_coefficients(self.loaded, w)
            f = 1.0 + self.load
            cache[w] = (bc.K_bar * f, bc.D_bar * f / w)
        return cache[w]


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


def _assemble(st: Structure, lb: LiquidBlocks, w: float) -> tuple[np.ndarray, np.ndarray]:
    """(E, A) of the coupled system at omega_bar = w (complex on rigid supports, else real)."""
    q = st.q
    nd = 1 if st.rigid else 2
    nl = lb.E.shape[0]
    n = 2 * nd + nl
    E = np.zeros((n, n), dtype=complex)
    A = np.zeros((n, n), dtype=complex)
    for i in range(nd):
        E[i, i] = 1.0
        A[i, nd + i] = 1.0
    jd, vd = nd - 1, 2 * nd - 1  # disk position and velocity
    L = slice(2 * nd, n)
    if not st.rigid:
        E[2, 2] = q.m_B
        A[2, 0], A[2, 1] = -q.k_D, q.k_D
        A[vd, 0] = q.k_D
    E[vd, vd] = q.m_D + lb.mass
    A[vd, jd] = -q.k_D
    A[vd, vd] = -q.d_a
    E[vd, L] = lb.f_E
    A[vd, L] = lb.f_A
    E[L, L] = lb.E
    E[L, vd] = lb.e_v
    A[L, L] = lb.A
    if st.rigid:
        return E, A
    Er = np.block([[E.real, -E.imag], [E.imag, E.real]])
    Ar = np.block([[A.real, -A.imag], [A.imag, A.real]])
    K, D = st.bearing(w)
    rows = [2, n + 2]  # journal velocity rows (x, y)
    Ar[np.ix_(rows, [0, n])] -= K
    Ar[np.ix_(rows, [2, n + 2])] -= D
    return Er, Ar


def _disk_index(st: Structure, n_complex: int) -> tuple[int, int | None]:
    i = 0 if st.rigid else 1
    return i, (None if st.rigid else n_complex + i)


def eigenvalues(st: Structure, model: LiquidModel, w: float, vectors: bool = False):
    """All eigenvalues (units sqrt(g/C)), sorted by descending real part, at omega_bar = w.

    With ``vectors``, also the signed whirl ratio of the least stable mode (forward > 0).
    """
    E, A = _assemble(st, model.blocks(w), w)
    M = np.linalg.solve(E, A)
    lam = np.linalg.eigvals(M)
    lam = lam[np.argsort(-lam.real, kind="stable")]
    if model.name == "viscous":
        for i in range(min(REFINED, lam.size)):
            lam[i] = _refine(E, A, lam[i])
        lam = lam[np.argsort(-lam.real, kind="stable")]
    if not vectors:
        return lam
    return lam, _whirl_ratio(st, M, lam, w)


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


def _whirl_ratio(st: Structure, M: np.ndarray, lam: np.ndarray, w: float) -> float:
    top = lam[0]
    if st.rigid:
        return float(top.imag / w)
    # real system: pick the member with Im > 0 and read the direction off its eigenvector
    if top.imag < 0.0 and lam.size > 1 and abs(lam[1] - np.conj(top)) < 1e-8 * abs(top):
        top = lam[1]
    lam0 = complex(top.real, abs(top.imag))
    n = M.shape[0]
    shift = lam0 + 1e-10 * max(1.0, abs(lam0))
    x = np.linalg.solve(M - shift * np.eye(n), np.ones(n))
    nc = n // 2
    i, j = _disk_index(st, nc)
    X, Y = x[i], x[j]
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
    for name, v in (("f_min", f_min), ("f_max", f_max)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0.0):
            raise ParameterError(f"{name} must be a finite number > 0, got {v!r}")
    if not f_max > f_min:
        raise ParameterError(f"f_max = {f_max!r} must be > f_min = {f_min!r}")
    speed = np.linspace(f_min, f_max, check_scan("n", n))
    if unit == "omega_bar":
        return speed, speed
    if not isinstance(rotor, Dimensional):
        raise ParameterError(f"unit = {unit!r} needs a Dimensional rotor; use unit='omega_bar'")
    hz = speed / 60.0 if unit == "rpm" else speed
    return speed, np.array([rotor.omega_bar(f) for f in hz])


def _to_unit(rotor, w: float, unit: str) -> float:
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


def _check_resolution(st, fill, model, grid) -> tuple[str, str, float | None]:
    """Status, message and the estimated relative error of the least stable eigenvalue at the
    highest speed (N against 1.5 N + 1; None for the closed-form models)."""
    if model.name != "viscous":
        return "ok", "", None
    w = grid[-1]
    ref = liquid_model(fill, "viscous", n=int(1.5 * model.n) + 1)
    a = eigenvalues(st, model, w)[0]
    b = eigenvalues(st, ref, w)[0]
    err = abs(a.real - b.real) / max(abs(b), 1e-12)
    if err > 1e-3:
        return "unresolved", (
            f"viscous collocation with N = {model.n} not converged at omega_bar = {w:.4g}: the "
            f"largest growth rate changes by {err:.2e} of the eigenvalue's modulus with "
            f"N = {ref.n} (Stokes layers thinner than the collocation resolves)"
        ), err
    return "ok", (f"collocation N = {model.n}; largest growth rate converged to {err:.1e} "
                  f"(against N = {ref.n})"), err  # fmt: skip


def continuum_stability(
    rotor: Dimensional | Dimensionless,
    fill: LiquidFill | DimensionlessFill,
    f_min: float,
    f_max: float,
    n: int = 200,
    *,
    unit: str = "Hz",
    model: str = "auto",
    n_cheb: int | None = None,
    min_growth: float = 0.0,
) -> ContinuumStability:
    """Linear whirl stability of the balanced rotor with the continuous liquid (section 2.3).

    Parameters
    ----------
    rotor : Dimensional or Dimensionless
        The rotor (a filled one counts without its ring). Its bearing decides the supports:
        RigidBearing -> rigid supports; a film or linear bearing -> linearised at the
        balanced rotor's static equilibrium at each speed.
    fill : LiquidFill or DimensionlessFill
        The liquid (a DimensionlessFill with a Dimensionless rotor).
    f_min, f_max : float
        Speed range in ``unit``.
    n : int
        Scan points (>= 2); band edges are refined between them.
    unit : {"Hz", "rpm", "omega_bar"}
        Unit of the speeds and bands (a Dimensionless rotor needs "omega_bar").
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

    Returns
    -------
    ContinuumStability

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
    speed, grid = _grid(rotor, f_min, f_max, n, unit)
    fq = _dimensionless_fill(rotor, fill)
    st = Structure.of(rotor, load=fq.mass)
    lm = liquid_model(fq, model, n=n_cheb, omega_bar=grid[-1])
    return _result(rotor, st, lm, speed, grid, unit, fq, _floor(min_growth))


def _floor(min_growth) -> float:
    g = float(min_growth)
    if not (math.isfinite(g) and g >= 0.0):
        raise ParameterError(f"min_growth must be a finite number >= 0, got {min_growth!r}")
    return g


def ring_stability(rotor, ring: RingLiquid, f_min, f_max, n=200, *, unit="Hz", min_growth=0.0):
    """The scan of :func:`continuum_stability` for the discrete ring (empty rotor's groups)."""
    speed, grid = _grid(rotor, f_min, f_max, n, unit)
    st = Structure.of(rotor, ring.m_0 + ring.m_R)
    return _result(rotor, st, ring, speed, grid, unit, ring.fill, _floor(min_growth))


def _result(rotor, st, lm, speed, grid, unit, fq, min_growth=0.0) -> ContinuumStability:
    with threadpool_limits(1, "blas"):  # small dense problems: one BLAS thread is fastest
        lams, ratios = _scan(st, lm, grid)
        bands_w = find_bands(st, lm, grid, lams, min_growth)
        status, message, err = _check_resolution(st, fq, lm, grid)
    bands = [(_to_unit(rotor, a, unit), _to_unit(rotor, b, unit)) for a, b in bands_w]
    if not bands_w:
        message = ("stable throughout; " + message).rstrip("; ")
    attrs = {"min_growth": min_growth}
    if fq is not None:
        attrs = {"filling_ratio": fq.filling_ratio, "mass_ratio": fq.mass,
                 "viscosity_group": fq.viscosity}  # fmt: skip
    if getattr(lm, "n", None):
        attrs["n_cheb"] = lm.n
    if err is not None:
        attrs["resolution_error"] = err
    return ContinuumStability(
        grid, speed, unit, lams, lams[:, 0].real, ratios, bands, bands_w, lm.name, st.rigid,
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
