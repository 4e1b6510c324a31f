r"""The balanced Hopf onset of oil whirl and whip on any rotor, and its criticality.

A :class:`~liquidrotor.structure.Structure` with film stations and no imbalance runs at a
constant speed Omega about its static equilibrium q_e(Omega), which solves

.. math::

    R(q, \Omega) = K(\Omega)\, q - \sum_j B_j F_j(B_j^T q;\ \Omega) - f_g = 0

(:mod:`liquidrotor.structure.statics`). Linearised about it the motion obeys
M q'' + C_e q' + K_e q = 0 with K_e = K - sum_j B_j dF_j/dd B_j^T and C_e = C + Omega G -
sum_j B_j dF_j/dd' B_j^T, the films' coefficients at the equilibrium. The equilibrium loses
stability where a complex pair lambda = +-i w of this system crosses the imaginary axis: a Hopf
point. Its speed is the onset of self-excited whirl; w / Omega, the whirl ratio, names the
mechanism: about 0.5 oil whirl (a mode driven by the films' cross-coupling, the lubricant
turning at half the journal speed), below it oil whip (a bending mode locked near its own
natural frequency).

The onset is located as a continuation does. The equilibrium branch is followed over a grid of
speeds (each equilibrium started from the last) with the rightmost oscillating eigenvalue of
the first-order matrix A = [[0, I], [-M^-1 K_e, -M^-1 C_e]]; where its real part changes sign
from - to +, the Hopf point is solved by Newton's method on the augmented system in the unknowns
(q, Omega, w, phi), phi the complex mode shape (3 n + 2 real unknowns and equations),

.. math::

    R(q, \Omega) = 0, \qquad (K_e(q, \Omega) + i w C_e(q, \Omega) - w^2 M)\, \phi = 0,
    \qquad c^H \phi = 1,

c the mode shape at the start, from the interpolated crossing. The Jacobian is analytic in
phi and w, and central differences of the films' analytic Jacobian in q and Omega (each step
1e-6 of the clearance or of the speed). This is independent of the log-decrement root of
:func:`~liquidrotor.structure.stability_margin`, which refines the least log dec by Brent's
method: the two agree to the solvers' tolerances.

Criticality: with z = (q, q') the state and f(z) the right-hand side (films with their
velocity terms), A = Df at the Hopf point, A q = i w q (|q| = 1) and A^H p = -i w p
(p^H q = 1), the first Lyapunov coefficient is Kuznetsov's (2013, eq. 3.20; the formula in
:mod:`liquidrotor.continuation.normal_forms`), its second and third derivatives central
differences of the analytic Jacobian along Re q and Im q, with a step that moves the journals
by 1e-4 of their clearance (and twice that for the error estimate). l1 < 0, supercritical: a
small stable whirl grows from the onset, |y|^2 = -alpha' (Omega - Omega_H) / (w l1), alpha' =
d Re lambda / d Omega; l1 > 0, subcritical: an unstable cycle of that size exists below the
onset, and above it the rotor jumps to a large whirl (hysteresis). The value of l1 depends on
the normalisation of q, its sign and the predicted journal orbit 2 |y| |q_journal| do not.

A rotor whose journals are centred (a vertical rotor, gravity along the axis) has films with
cross-coupling and no direct stiffness: it whirls at half the speed from the lowest speed on,
and the result says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from ..continuation.normal_forms import (
    Derivatives,
    NormalForm,
    eigen_triplet,
    hopf_coefficient,
    normal_form,
)
from ..errors import ParameterError
from ..limits import check_scan
from ..structure import Structure, equilibrium
from ..structure.modes import speed_rad_s
from ..structure.statics import G_STANDARD, GRAVITY, gravity_load, own_gravity

__all__ = ["WHIRL_BAND", "StructureHopf", "StructureStability", "structure_balanced_stability"]

#: Whirl ratios w / Omega called oil whirl (below the band: oil whip).
WHIRL_BAND = (0.4, 0.55)
_NEWTON_MAX = 40
_STEP = 1e-6  # relative central-difference step of the augmented Jacobian
_NF_STEP = 1e-4  # journal motion (in clearances) of the normal form's differences


class _Rotor:
    """The balanced rotor's equations with their film terms, station by station."""

    def __init__(self, structure: Structure, gravity: str, g: float) -> None:
        self.s = structure
        self.n = structure.n_dof
        m0 = structure.matrices(0.0)
        self.M, self.G = m0.M, m0.G
        self.Minv = scipy.linalg.cho_solve(scipy.linalg.cho_factor(self.M), np.eye(self.n))
        self.fg = gravity_load(structure, gravity, g)
        self.sel = []
        for st in structure.films:
            i = structure.dof_index(f"{st.node}.x")
            idx, B = [i, i + 1], [[1.0, 0.0], [0.0, 1.0]]
            if st.link is not None:
                j = structure.dof_index(f"{st.link}.x")
                idx += [j, j + 1]
                B += [[-1.0, 0.0], [0.0, -1.0]]
            self.sel.append((np.array(idx), np.array(B)))

    def journal(self, q: np.ndarray, k: int) -> np.ndarray:
        idx, B = self.sel[k]
        return B.T @ q[idx]

    def base(self, w: float) -> tuple[np.ndarray, np.ndarray]:
        """K(Omega) and C(Omega) + Omega G of the linear elements."""
        m = self.s.matrices(w)
        return m.K, m.C + w * self.G

    def films(self, z: np.ndarray, w: float, velocities: bool = False):
        """sum_j B_j dF_j/dd B_j^T and sum_j B_j dF_j/dd' B_j^T at q (or at z = (q, q'))."""
        n = self.n
        Kf, Cf = np.zeros((n, n)), np.zeros((n, n))
        for k, st in enumerate(self.s.films):
            idx, B = self.sel[k]
            d = B.T @ z[idx]
            v = B.T @ z[n + idx] if velocities else np.zeros(2)
            J = st.jacobian(d[0], d[1], v[0], v[1], speed=w)
            ix = np.ix_(idx, idx)
            Kf[ix] += B @ J[:, :2] @ B.T
            Cf[ix] += B @ J[:, 2:] @ B.T
        return Kf, Cf

    def forces(self, q: np.ndarray, w: float) -> np.ndarray:
        F = np.zeros(self.n)
        for k, st in enumerate(self.s.films):
            idx, B = self.sel[k]
            d = B.T @ q[idx]
            F[idx] += B @ np.array(st.force(d[0], d[1], speed=w))
        return F

    def effective(self, q: np.ndarray, w: float):
        """K_e and C_e of the module docstring at the static state q."""
        K, Cw = self.base(w)
        Kf, Cf = self.films(q, w)
        return K - Kf, Cw - Cf

    def first_order(self, q: np.ndarray, w: float) -> np.ndarray:
        Ke, Ce = self.effective(q, w)
        n = self.n
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -self.Minv @ Ke
        A[n:, n:] = -self.Minv @ Ce
        return A

    def state_jacobian(self, z: np.ndarray, w: float) -> np.ndarray:
        """Df of the nonlinear right-hand side at the state z = (q, q'), films moving."""
        K, Cw = self.base(w)
        Kf, Cf = self.films(z, w, velocities=True)
        n = self.n
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -self.Minv @ (K - Kf)
        A[n:, n:] = -self.Minv @ (Cw - Cf)
        return A


def _rightmost(A: np.ndarray):
    """(eigenvalue, eigenvector) of the oscillating pair with the largest real part."""
    lam, vec = scipy.linalg.eig(A)
    scale = max(float(np.abs(lam).max()), 1e-300)
    osc = np.flatnonzero(lam.imag > 1e-9 * scale)
    if not osc.size:
        raise ParameterError("balanced_stability: the linearised rotor has no oscillating mode")
    k = osc[np.argmax(lam.real[osc])]
    return complex(lam[k]), vec[:, k], lam[osc]


# ------------------------------------------------------------------ the augmented system
def _augmented(rot: _Rotor, x: np.ndarray, c: np.ndarray):
    """Residual and Jacobian of (R = 0, (K_e + i w C_e - w^2 M) phi = 0, c^H phi = 1)."""
    n = rot.n
    q, w, om = x[:n], x[n], x[n + 1]
    phi = x[n + 2:2 * n + 2] + 1j * x[2 * n + 2:]
    K, Cw = rot.base(w)
    Kf, Cf = rot.films(q, w)
    Ke, Ce = K - Kf, Cw - Cf
    Z = Ke + 1j * om * Ce - om**2 * rot.M
    E = Z @ phi
    N = np.vdot(c, phi) - 1.0
    R = np.concatenate([K @ q - rot.forces(q, w) - rot.fg, E.real, E.imag, [N.real, N.imag]])
    J = np.zeros((3 * n + 2, 3 * n + 2))
    J[:n, :n] = Ke
    rows_r, rows_i = slice(n, 2 * n), slice(2 * n, 3 * n)

    def put(col, dR, dE):
        if dR is not None:
            J[:n, col] = dR
        J[rows_r, col], J[rows_i, col] = dE.real, dE.imag

    h = _STEP * w  # speed: the linear elements' tables, the films and Omega G
    parts = []
    for s in (w + h, w - h):
        Ks, Cs = rot.base(s)
        Kfs, Cfs = rot.films(q, s)
        parts.append((Ks @ q - rot.forces(q, s), Ks - Kfs + 1j * om * (Cs - Cfs)))
    put(n, (parts[0][0] - parts[1][0]) / (2 * h), (parts[0][1] - parts[1][1]) @ phi / (2 * h))
    put(n + 1, None, (1j * Ce - 2.0 * om * rot.M) @ phi)
    J[rows_r, n + 2:2 * n + 2], J[rows_r, 2 * n + 2:] = Z.real, -Z.imag
    J[rows_i, n + 2:2 * n + 2], J[rows_i, 2 * n + 2:] = Z.imag, Z.real
    J[3 * n, n + 2:2 * n + 2], J[3 * n, 2 * n + 2:] = c.real, c.imag
    J[3 * n + 1, n + 2:2 * n + 2], J[3 * n + 1, 2 * n + 2:] = -c.imag, c.real
    cols = {}
    for k, st in enumerate(rot.s.films):  # the films' coefficients move with the journals
        for i in rot.sel[k][0]:
            cols[int(i)] = min(cols.get(int(i), math.inf), st.C)
    for i, C in cols.items():
        hq = _STEP * C
        qp, qm = q.copy(), q.copy()
        qp[i] += hq
        qm[i] -= hq
        (Kp, Cp), (Km, Cm) = rot.films(qp, w), rot.films(qm, w)
        put(i, None, -((Kp - Km) + 1j * om * (Cp - Cm)) @ phi / (2 * hq))
    return R, J


def _newton(rot: _Rotor, x: np.ndarray, c: np.ndarray, C_min: float):
    """Newton on the augmented system: (x, iterations, residual) or (None, iterations, r)."""
    n = rot.n
    scale = np.concatenate([np.full(n, C_min), [x[n], x[n + 1]], np.ones(2 * n)])
    r = math.inf
    for it in range(1, _NEWTON_MAX + 1):
        R, J = _augmented(rot, x, c)
        rs = np.abs(J).max(axis=1)
        rs[rs == 0.0] = 1.0
        r = float(np.max(np.abs(R) / rs))
        try:
            dy = np.linalg.solve(J * scale / rs[:, None], -R / rs)
        except np.linalg.LinAlgError:
            return None, it, r
        if not np.all(np.isfinite(dy)):
            return None, it, r
        x = x + scale * dy
        if x[n] <= 0.0 or x[n + 1] <= 0.0:
            return None, it, r
        if np.max(np.abs(dy)) < 1e-12:
            return x, it, r
    return None, _NEWTON_MAX, r


# ------------------------------------------------------------------------------ results
@dataclass(frozen=True, eq=False)
class StructureHopf:
    """The Hopf point of a balanced rotor: speed, critical mode and first Lyapunov coefficient.

    Attributes
    ----------
    speed : float
        The onset speed Omega_H, rad/s.
    frequency : float
        The whirl frequency w at the onset, rad/s (Im lambda).
    q : numpy.ndarray
        The static equilibrium at the onset, all dofs (m, rad).
    shape : numpy.ndarray
        The complex mode shape phi of the critical mode (dofs), normalised to its largest
        journal displacement.
    eigenvector, adjoint : numpy.ndarray
        The critical right vector of the state Jacobian (|q| = 1) and its adjoint (p^H q = 1).
    alpha_prime : float
        d Re(lambda) / d Omega at the onset, 1/s per rad/s (> 0: the pair crosses to the right).
    normal_form : NormalForm or None
        The first Lyapunov coefficient with its error estimate and criticality (None when it
        could not be computed).
    iterations : int
        Newton iterations of the augmented system.
    residual : float
        Its last scaled residual.
    journal_rows : tuple of (int, int)
        Rows of x and y of each station's journal in the state (relative to its support: the
        journal's own rows).
    """

    speed: float
    frequency: float
    q: np.ndarray
    shape: np.ndarray
    eigenvector: np.ndarray
    adjoint: np.ndarray
    alpha_prime: float
    normal_form: NormalForm | None
    iterations: int
    residual: float
    journal_rows: tuple = ()

    @property
    def lyapunov(self) -> float | None:
        """The first Lyapunov coefficient l1 (normalisation in ``normal_form.definition``)."""
        return None if self.normal_form is None else self.normal_form.coefficient

    @property
    def criticality(self) -> str | None:
        """ "supercritical" (l1 < 0), "subcritical" (l1 > 0), "degenerate" or None."""
        return None if self.normal_form is None else self.normal_form.criticality

    def amplitude(self, speed) -> float:
        """|y| of the critical mode's coordinate in the predicted whirl cycle at a speed.

        From the normal form, |y|^2 = -alpha' (Omega - Omega_H) / (w l1): the cycle exists
        above the onset when supercritical and below it when subcritical.

        Parameters
        ----------
        speed : float or pint.Quantity
            A speed near the onset (plain number: rad/s).

        Returns
        -------
        float
            |y| (state units along the eigenvector, |q| = 1), or NaN on the side without a
            cycle or without l1.

        Examples
        --------
        >>> import math, liquidrotor as lr
        >>> from liquidrotor.model.paper_structure import structure_of
        >>> r = lr.presets.paper().variant("empty")
        >>> st = structure_balanced_stability(structure_of(r), 2.0 / r.time_scale,
        ...                                   3.5 / r.time_scale, n=6, g=r.g)
        >>> h = st.hopf  # subcritical: the cycle lies below the onset
        >>> math.isnan(h.amplitude(1.01 * h.speed)), h.amplitude(0.99 * h.speed) > 0
        (True, True)
        """
        w = float(speed_rad_s(speed))
        if self.lyapunov is None:
            return math.nan
        r2 = -self.alpha_prime * (w - self.speed) / (self.frequency * self.lyapunov)
        return math.sqrt(r2) if r2 > 0 else math.nan

    def journal_amplitude(self, speed) -> np.ndarray:
        """Predicted whirl amplitudes of the journals, 2 |y| |q_x| and 2 |y| |q_y|, m.

        Parameters
        ----------
        speed : float or pint.Quantity
            A speed near the onset (plain number: rad/s).

        Returns
        -------
        numpy.ndarray
            stations x 2 (x, y amplitudes of the journal orbit), m; NaN where
            :meth:`amplitude` is.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> from liquidrotor.model.paper_structure import structure_of
        >>> r = lr.presets.paper().variant("empty")
        >>> st = structure_balanced_stability(structure_of(r), 2.0 / r.time_scale,
        ...                                   3.5 / r.time_scale, n=6, g=r.g)
        >>> st.hopf.journal_amplitude(0.999 * st.hopf.speed).shape
        (1, 2)
        """
        y = self.amplitude(speed)
        return np.array([[2.0 * y * abs(self.eigenvector[i]), 2.0 * y * abs(self.eigenvector[j])]
                         for i, j in self.journal_rows])  # fmt: skip


@dataclass(frozen=True, eq=False)
class StructureStability:
    """The balanced rotor's equilibrium branch over speed and its Hopf onset.

    Attributes
    ----------
    speeds : numpy.ndarray
        The grid of speeds, rad/s.
    growth : numpy.ndarray
        Re lambda of the rightmost oscillating eigenvalue at each speed, 1/s (> 0 unstable).
    frequency : numpy.ndarray
        Its damped frequency, Hz.
    log_dec : numpy.ndarray
        Its logarithmic decrement -2 pi Re / Im.
    eps : numpy.ndarray
        Static eccentricity ratio of each station at each speed (speeds x stations).
    stations : tuple of str
        The film stations' tags.
    onset : float or None
        The onset speed (the Hopf point's), rad/s; None without one in the range.
    whirl_ratio : float or None
        w / Omega at the onset (or at the lowest speed when unstable there).
    whirl_frequency : float or None
        The whirl frequency at the onset (or the lowest speed), Hz.
    mode : int or None
        The critical mode's place among the oscillating modes by ascending frequency (1: the
        lowest).
    whirl : str or None
        "forward", "backward" or "mixed": the critical mode's whirl direction.
    station : str or None
        The station whose journal moves most in the critical mode (relative to its clearance).
    crossings : tuple of (float, str)
        Every change of stability on the branch, (rad/s, "loss" or "gain"); the losses are
        Hopf points solved on the augmented system, the gains interpolated on the grid.
    hopf : StructureHopf or None
        The Hopf point of the onset.
    gravity : str
        The gravity of the equilibria.
    status : str
        "onset", "stable" or "unstable_at_start" (unstable from the lowest speed).
    message : str
        The finding in words (oil whirl or whip, the mode and station, the criticality).
    """

    speeds: np.ndarray
    growth: np.ndarray
    frequency: np.ndarray
    log_dec: np.ndarray
    eps: np.ndarray
    stations: tuple[str, ...]
    onset: float | None
    whirl_ratio: float | None
    whirl_frequency: float | None
    mode: int | None
    whirl: str | None
    station: str | None
    crossings: tuple = ()
    hopf: StructureHopf | None = None
    gravity: str | None = None
    status: str = "onset"
    message: str = ""
    attrs: dict = field(default_factory=dict)

    @property
    def onset_hz(self) -> float | None:
        """The onset speed in Hz (None without an onset)."""
        return None if self.onset is None else self.onset / (2.0 * math.pi)

    @property
    def onset_rpm(self) -> float | None:
        """The onset speed in rpm (None without an onset)."""
        return None if self.onset is None else 60.0 * self.onset_hz

    @property
    def onset_speed(self):
        """The onset speed as a pint quantity in rad/s (``.to("rpm")``), or None.

        pint takes 1 Hz as 1 rad/s (a revolution is 2 pi rad, a cycle is not): read Hz from
        :attr:`onset_hz`.
        """
        from ..units import Q_

        return None if self.onset is None else Q_(self.onset, "rad/s")

    @property
    def criticality(self) -> str | None:
        """The Hopf point's criticality ("supercritical", "subcritical", "degenerate") or None."""
        return None if self.hopf is None else self.hopf.criticality

    @property
    def lyapunov_coefficient(self) -> float | None:
        """The first Lyapunov coefficient l1 at the onset, or None."""
        return None if self.hopf is None else self.hopf.lyapunov

    def to_dataset(self):
        """The branch as an xarray Dataset with units.

        Returns
        -------
        xarray.Dataset
            ``growth`` (1/s), ``frequency`` (Hz), ``log_dec`` on ``speed`` (rad/s, with
            ``speed_hz``), ``eps`` on (speed, station); the onset in Hz and rpm, whirl
            ratio and frequency, mode, station, criticality, status and message as attributes.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> from liquidrotor.model.paper_structure import structure_of
        >>> r = lr.presets.paper().variant("empty")
        >>> st = structure_balanced_stability(structure_of(r), 2.0 / r.time_scale,
        ...                                   3.5 / r.time_scale, n=6, g=r.g)
        >>> ds = st.to_dataset()
        >>> ds["eps"].dims, ds.attrs["status"], round(ds.attrs["onset_speed_hz"], 3)
        (('speed', 'station'), 'onset', 418.134)
        """
        import xarray as xr

        attrs = {**self.attrs, "status": self.status, "message": self.message,
                 "gravity": self.gravity}  # fmt: skip
        if self.onset is not None:
            attrs.update(onset_speed=self.onset, onset_speed_units="rad/s",
                         onset_speed_hz=self.onset_hz, onset_speed_rpm=self.onset_rpm)
        for key in ("whirl_ratio", "whirl_frequency", "mode", "whirl", "station"):
            if getattr(self, key) is not None:
                attrs[key] = getattr(self, key)
        if self.whirl_frequency is not None:
            attrs["whirl_frequency_units"] = "Hz"
        if self.hopf is not None and self.hopf.normal_form is not None:
            nf = self.hopf.normal_form
            attrs.update(onset_criticality=nf.criticality,
                         first_lyapunov_coefficient=nf.coefficient,
                         first_lyapunov_coefficient_error=nf.error,
                         first_lyapunov_definition=nf.definition)  # fmt: skip
        return xr.Dataset(
            {"growth": ("speed", self.growth, {"units": "1/s",
                        "long_name": "real part of the rightmost oscillating eigenvalue"}),
             "frequency": ("speed", self.frequency, {"units": "Hz",
                           "long_name": "damped frequency of that mode"}),
             "log_dec": ("speed", self.log_dec, {"units": "1",
                         "long_name": "log dec of that mode"}),
             "eps": (("speed", "station"), self.eps, {"units": "1",
                     "long_name": "static eccentricity ratio"})},
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"}),
                    "speed_hz": ("speed", self.speeds / (2 * math.pi), {"units": "Hz"}),
                    "station": list(self.stations)},
            attrs=attrs,
        )  # fmt: skip

    def plot(self, title: str | None = None):
        """Growth rate and frequency of the rightmost mode against speed (Hz), onset marked.

        Parameters
        ----------
        title : str, optional
            The figure's title (default: the message).

        Returns
        -------
        matplotlib.figure.Figure

        Examples
        --------
        >>> import liquidrotor as lr
        >>> from liquidrotor.model.paper_structure import structure_of
        >>> r = lr.presets.paper().variant("empty")
        >>> st = structure_balanced_stability(structure_of(r), 2.0 / r.time_scale,
        ...                                   3.5 / r.time_scale, n=6, g=r.g)
        >>> len(st.plot().axes)
        2
        """
        from ..plots.style import subplots

        fig, (a0, a1) = subplots(2, 1, sharex=True, figsize=(6.5, 5.0), layout="constrained")
        hz = self.speeds / (2 * math.pi)
        a0.plot(hz, self.growth, "o-", ms=3, color="C0")
        a0.axhline(0.0, color="k", lw=0.7)
        # the least stable mode's frequency beside the 0.5x and 1x lines: below the onset the
        # least damped mode may be another one (a stiff bending mode): its ratio would dwarf
        # the whirl's 0.5
        a1.plot(hz, self.frequency, "o-", ms=3, color="C4", label="least stable mode")
        for k, ls in ((0.5, ":"), (1.0, "--")):
            a1.plot(hz, k * hz, color="0.4", ls=ls, lw=0.9, label=f"{k:g}x")
        top = max(float(np.max(self.frequency[hz >= (self.onset_hz or hz[0])], initial=0.0)),
                  float(hz.max()))
        a1.set_ylim(0.0, 1.15 * top)
        a1.legend(fontsize=7, loc="upper left")
        if self.onset is not None:
            for a in (a0, a1):
                a.axvline(self.onset_hz, color="C3", ls="--", lw=0.9)
        a0.set_ylabel("growth rate Re λ [1/s]")
        a1.set_ylabel("frequency [Hz]")
        a1.set_xlabel("speed [Hz]")
        a0.set_title(title or self.message, fontsize=8, wrap=True)
        return fig


# ------------------------------------------------------------------------- the analysis
def _check(structure, omega_min, omega_max, n, gravity, g):
    if not isinstance(structure, Structure):
        raise ParameterError(f"balanced_stability: structure must be a Structure, "
                             f"got {type(structure).__name__}")  # fmt: skip
    if not structure.films:
        raise ParameterError("balanced_stability: the structure has no film station (films): "
                             "a rotor on linear bearings has no equilibrium branch to lose "
                             "stability on; use structure.modes or campbell")  # fmt: skip
    for st in structure.films:
        if st.pinned:
            raise ParameterError(f"balanced_stability: films: station {st.tag!r} is a "
                                 f"{st.model.model} bearing without a film (it pins its journal; "
                                 "give it as a stiff BearingElement)")  # fmt: skip
    speeds = []
    for key, v in (("omega_min", omega_min), ("omega_max", omega_max)):
        w = speed_rad_s(v, key)
        if w.ndim or not float(w) > 0.0:
            raise ParameterError(f"balanced_stability: {key} must be one speed > 0 (a plain "
                                 f"number is rad/s), got {v!r}")  # fmt: skip
        speeds.append(float(w))
    if not speeds[1] > speeds[0]:
        raise ParameterError(f"balanced_stability: omega_max ({speeds[1]:.6g} rad/s) must be > "
                             f"omega_min ({speeds[0]:.6g} rad/s)")  # fmt: skip
    if gravity not in GRAVITY:
        raise ParameterError(f"balanced_stability: gravity must be one of {GRAVITY}, "
                             f"got {gravity!r}")  # fmt: skip
    return speeds[0], speeds[1], check_scan("n", n)


def _scan(rot: _Rotor, grid: np.ndarray, gravity: str, g: float):
    """The equilibrium branch over the grid: growth, frequency, eps, equilibria."""
    growth, freq, eps, qs = [], [], [], []
    q = None
    for w in grid:
        eq = equilibrium(rot.s, float(w), gravity, g, start=q)
        q = eq.q
        lam, _, _ = _rightmost(rot.first_order(q, float(w)))
        growth.append(lam.real)
        freq.append(lam.imag / (2 * math.pi))
        eps.append(eq.eps)
        qs.append(q)
    return np.array(growth), np.array(freq), np.array(eps), qs


def _start(rot: _Rotor, grid, growth, qs, i: int, gravity: str, g: float):
    """The augmented unknowns at the crossing interpolated between grid speeds i and i + 1."""
    t = growth[i] / (growth[i] - growth[i + 1])
    w = float(grid[i] + t * (grid[i + 1] - grid[i]))
    q = equilibrium(rot.s, w, gravity, g, start=qs[i]).q
    lam, vec, _ = _rightmost(rot.first_order(q, w))
    phi = vec[:rot.n]
    phi = phi / np.linalg.norm(phi)
    return np.concatenate([q, [w, lam.imag], phi.real, phi.imag]), phi


def _locate(rot: _Rotor, grid, growth, qs, i: int, gravity: str, g: float):
    """The Hopf point between grid speeds i and i + 1 (narrowing the bracket if Newton fails)."""
    C_min = min(st.C for st in rot.s.films)
    lo, hi = float(grid[i]), float(grid[i + 1])
    g_lo, g_hi, q_lo = growth[i], growth[i + 1], qs[i]
    for _ in range(8):
        x0, c = _start(rot, np.array([lo, hi]), np.array([g_lo, g_hi]), [q_lo], 0, gravity, g)
        x, its, r = _newton(rot, x0, c, C_min)
        if x is not None and lo - 0.5 * (hi - lo) <= x[rot.n] <= hi + 0.5 * (hi - lo):
            return x, its, r
        mid = 0.5 * (lo + hi)  # bisect the bracket on the growth rate and try again
        qm = equilibrium(rot.s, mid, gravity, g, start=q_lo).q
        gm = _rightmost(rot.first_order(qm, mid))[0].real
        if gm < 0.0:
            lo, g_lo, q_lo = mid, gm, qm
        else:
            hi, g_hi = mid, gm
    raise ParameterError(f"balanced_stability: the Hopf point between {grid[i]:.6g} and "
                         f"{grid[i + 1]:.6g} rad/s did not converge (residual {r:.3g})")


def _whirl_of(rot: _Rotor, phi: np.ndarray) -> tuple[str, str, float]:
    """(whirl direction, station moving most, its amplitude / C) of a mode shape."""
    s = rot.s
    ix = np.array([i for i, d in enumerate(s.dofs) if d.endswith(".x")])
    X, Y = phi[ix], phi[ix + 1]
    area = np.imag(X * np.conj(Y))
    size = np.abs(X) ** 2 + np.abs(Y) ** 2
    moving = size > 1e-6 * size.max()
    seen = np.sign(area[moving & (np.abs(area) > 1e-3 * size)])
    whirl = "mixed"
    if seen.size == moving.sum() and seen.size:
        whirl = "forward" if np.all(seen > 0) else "backward" if np.all(seen < 0) else "mixed"
    amp = [np.linalg.norm(rot.journal(phi, k)) / st.C for k, st in enumerate(s.films)]
    k = int(np.argmax(amp))
    return whirl, s.films[k].tag, amp[k]


def _hopf_point(rot: _Rotor, x: np.ndarray, its: int, r: float, gravity: str, g: float):
    n = rot.n
    q, w, om = x[:n], float(x[n]), float(x[n + 1])
    phi = x[n + 2:2 * n + 2] + 1j * x[2 * n + 2:]
    z0 = np.concatenate([q, np.zeros(n)])

    def jac(z):
        return rot.state_jacobian(z, w)

    A0 = jac(z0)
    _, qv, pv = eigen_triplet(A0, 1j * om)
    rows = tuple((int(rot.sel[k][0][0]), int(rot.sel[k][0][1])) for k in range(len(rot.sel)))
    move = max(max(abs(qv[i]), abs(qv[j])) / st.C
               for (i, j), st in zip(rows, rot.s.films, strict=True))
    nf = None
    if move > 0.0:
        d = Derivatives(jac, z0, A0, h=_NF_STEP / move)
        nf = normal_form("l1", lambda dd: hopf_coefficient(dd, om, qv, pv), d)
    h = _STEP * w * 10.0
    re = []
    for s in (w + h, w - h):
        qs = equilibrium(rot.s, s, gravity, g, start=q).q
        lam = np.linalg.eigvals(rot.first_order(qs, s))
        re.append(lam[np.argmin(np.abs(lam - 1j * om))].real)
    k = int(np.argmax(np.abs(phi[[i for pair in rows for i in pair]])))
    ref = phi[[i for pair in rows for i in pair][k]]
    return StructureHopf(w, om, q.copy(), phi / ref, qv, pv, (re[0] - re[1]) / (2 * h), nf,
                         its, r, rows)  # fmt: skip


def _mode_index(rot: _Rotor, q: np.ndarray, w: float, om: float) -> int:
    lam = np.linalg.eigvals(rot.first_order(q, w))
    scale = max(float(np.abs(lam).max()), 1e-300)
    osc = np.sort(lam.imag[lam.imag > 1e-9 * scale])
    return int(np.argmin(np.abs(osc - om))) + 1


def _kind(ratio: float) -> str:
    if WHIRL_BAND[0] <= ratio <= WHIRL_BAND[1]:
        return (f"oil whirl at {ratio:.2f}x (the films' cross-coupling drives a whirl at about "
                "half the speed)")  # fmt: skip
    if ratio < WHIRL_BAND[0]:
        return (f"oil whip at {ratio:.2f}x (a natural frequency locked below half the "
                "speed)")  # fmt: skip
    return f"a self-excited whirl at {ratio:.2f}x the speed"


def _hz(w: float) -> str:
    f = w / (2 * math.pi)
    return f"{f:.6g} Hz ({60 * f:.6g} rpm)"


def structure_balanced_stability(structure: Structure, omega_min, omega_max, n: int = 40, *,
                                 gravity: str | None = None, g: float = G_STANDARD,
                                 ) -> StructureStability:  # fmt: skip
    """The balanced Hopf onset of a general rotor: oil whirl or whip, mode, station, l1.

    Also reached as :func:`liquidrotor.balanced_stability` with a
    :class:`~liquidrotor.structure.Structure` (gravity across the axis, standard g).

    Parameters
    ----------
    structure : Structure
        The rotor with its :class:`~liquidrotor.structure.FilmBearingStation` s (its
        imbalances are ignored).
    omega_min, omega_max : float or pint.Quantity
        The speed range, 0 < omega_min < omega_max (a plain number is rad/s, as in
        :mod:`liquidrotor.structure`; ``lr.Q_(500, "rpm")``).
    n : int, optional
        Speeds of the equilibrium branch's grid (>= 2); the Hopf points between them are
        solved on the augmented system (module docstring) to round-off.
    gravity : {"across", "along", "off"}, optional
        Gravity across the axis (horizontal rotor), along it (vertical rotor: the journals
        centred) or off.
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity, m/s^2.

    Returns
    -------
    StructureStability
        The branch, the onset (``onset`` rad/s, ``onset_hz``, ``onset_rpm``, ``onset_speed``
        as a quantity), whirl frequency and ratio, the mode and station, the Hopf point with
        its first Lyapunov coefficient, status and message; ``to_dataset()``, ``plot()``.

    Raises
    ------
    ParameterError
        For a speed that is not > 0, omega_max <= omega_min, a bad n or gravity, a structure
        without film stations or with a rigid one, or a Hopf point that does not converge.
    BearingContactError
        When the films cannot carry the load at a speed of the grid.

    Examples
    --------
    A vertical rigid rotor on two short bearings: centred journals whirl at half the speed.

    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> st = structure_balanced_stability(s, lr.Q_(500, "rpm"), lr.Q_(2000, "rpm"), n=4,
    ...                                   gravity="along")
    >>> st.status, round(st.whirl_ratio, 3)
    ('unstable_at_start', 0.5)
    """
    gravity = own_gravity(structure, gravity)
    lo, hi, n = _check(structure, omega_min, omega_max, n, gravity, g)
    rot = _Rotor(structure, gravity, g)
    grid = np.linspace(lo, hi, n)
    growth, freq, eps, qs = _scan(rot, grid, gravity, g)
    crossings, hopf = [], None
    for i in range(n - 1):
        if growth[i] < 0.0 <= growth[i + 1]:
            x, its, r = _locate(rot, grid, growth, qs, i, gravity, g)
            if hopf is None:
                hopf = _hopf_point(rot, x, its, r, gravity, g)
            crossings.append((float(x[rot.n]), "loss"))
        elif growth[i] >= 0.0 > growth[i + 1]:
            t = growth[i] / (growth[i] - growth[i + 1])
            crossings.append((float(grid[i] + t * (grid[i + 1] - grid[i])), "gain"))
    unstable_start = bool(growth[0] >= 0.0)
    if hopf is not None and not unstable_start:
        at_q, at_w, om, phi = hopf.q, hopf.speed, hopf.frequency, hopf.shape
    else:
        at_q, at_w = (qs[0], grid[0]) if unstable_start else (qs[-1], grid[-1])
        lam, vec, _ = _rightmost(rot.first_order(at_q, at_w))
        om, phi = lam.imag, vec[:rot.n]
    whirl, station, _ = _whirl_of(rot, phi)
    mode = _mode_index(rot, at_q, at_w, om)
    ratio = om / at_w
    status, msg = _describe(lo, hi, hopf, ratio, om, mode, whirl, station, unstable_start,
                            crossings, eps)  # fmt: skip
    keep = hopf is not None or unstable_start
    ld = -2.0 * math.pi * growth / (2.0 * math.pi * freq)
    return StructureStability(
        grid, growth, freq, ld, eps, tuple(st.tag for st in structure.films),
        None if hopf is None else hopf.speed, float(ratio) if keep else None,
        float(om / (2 * math.pi)) if keep else None, mode if keep else None,
        whirl if keep else None, station if keep else None, tuple(crossings), hopf, gravity,
        status, msg, {"g": g, "n_dof": structure.n_dof})  # fmt: skip


def _describe(lo, hi, hopf, ratio, om, mode, whirl, station, unstable_start, crossings, eps):
    where = (f"mode {mode} ({whirl} whirl at {om / (2 * math.pi):.4g} Hz, largest at station "
             f"{station!r})")  # fmt: skip
    if unstable_start:
        msg = f"unstable from the lowest speed {_hz(lo)}: {_kind(ratio)}; {where}"
        if np.all(eps[0] == 0.0):
            msg += ("; the bearings are unloaded (centred journals: a film without load has "
                    "cross-coupling and no direct stiffness)")  # fmt: skip
        gain = next((w for w, k in crossings if k == "gain"), None)
        if gain is not None:
            msg += f"; stable again from about {_hz(gain)}"
            if hopf is not None:
                msg += f", unstable again from {_hz(hopf.speed)}"
        return "unstable_at_start", msg
    if hopf is None:
        return "stable", f"stable throughout {_hz(lo)} to {_hz(hi)} (no Hopf point)"
    msg = (f"stable up to the Hopf onset at {_hz(hopf.speed)}: {_kind(ratio)}; {where}")
    nf = hopf.normal_form
    if nf is not None:
        msg += {"subcritical": f"; subcritical (l1 = {nf.coefficient:.3g} > 0): an unstable "
                "whirl cycle below the onset, a jump to a large whirl above it (hysteresis)",
                "supercritical": f"; supercritical (l1 = {nf.coefficient:.3g} < 0): a small "
                "stable whirl grows from the onset",
                "degenerate": "; criticality undecided (l1 within its error)"}[nf.criticality]
    return "onset", msg
