r"""The Campbell diagram of a structure: damped frequencies and log decrements against speed.

At each speed the modes come from :func:`liquidrotor.structure.modes`; they are followed from
one speed to the next by their shapes, not by sorting: the modal assurance criterion

.. math::

    \mathrm{MAC}_{jk} = \frac{|\phi_j^H M \psi_k|^2}{(\phi_j^H M \phi_j)(\psi_k^H M \psi_k)}

between the tracked shapes phi_j and the new ones psi_k (weighted by the mass matrix, so that
displacements and rotations count by their kinetic energy; translations alone cannot tell a
conical rigid-body mode from a bending mode on a coarse mesh) is
maximised by an optimal assignment (Hungarian algorithm, ``scipy.optimize.linear_sum_assignment``),
so that a forward mode that crosses a backward one keeps its line. Tracks are numbered by
their frequency at the first speed; a few more modes than asked are tracked so that a mode
entering from above does not steal a line.

With the sparse solver (large structures) the modes are *tracked* between full solutions: at
a speed Omega_{i+1} each mode's eigenvalue is extrapolated from the last speeds and corrected
by Newton's method on the quadratic eigenproblem T(lambda) v = (K + lambda (C + Omega G) +
lambda^2 M) v = 0 with the normalisation c^T v = 1 (c from the last shape). The bordered
Newton system reduces to one solve y = T(lambda)^-1 (2 lambda M + D) v per step,

.. math::

    \lambda \leftarrow \lambda - \frac{c^T v}{c^T y}, \qquad v \leftarrow \frac{y}{c^T y},

with T(lambda) factorised as a band matrix (the dofs renumbered by reverse Cuthill-McKee),
two or three steps per mode. A tracked mode is accepted when its backward error is below
1e-10, its MAC with the last shape at least 0.9, and no two tracks hold one eigenvalue;
otherwise, every sixteenth speed and at the last, a full solution (shift-invert Arnoldi,
:func:`~liquidrotor.structure.modes`) is assigned by MAC instead. A full solution also shows
the modes *born* inside the range (a pair of real, overdamped eigenvalues turning
oscillatory, as heavily damped seal modes do) or otherwise held by no track: each one below
the highest reported line (within the part the solver shows complete) and damped less than
zeta = 0.9 gets a line of its own after the first ``n_modes``, followed back by Newton's
method to where it stops being a mode (NaN before). docs/decisions.md has the measurements.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla
from scipy.linalg.lapack import zgbsv as _zgbsv
from scipy.optimize import linear_sum_assignment
from scipy.sparse.csgraph import reverse_cuthill_mckee

from ..errors import ParameterError
from .assembly import Structure
from .modes import (
    _CLUSTER,
    COMPLETE_ZETA,
    SPARSE_ABOVE,
    EigenQuantities,
    Modes,
    _backward_error,
    _normalise,
    _one_blas_thread,
    _translations,
    _whirl,
    solve,
    speed_rad_s,
)

__all__ = ["CampbellDiagram", "campbell"]


@dataclass(frozen=True, eq=False)
class CampbellDiagram(EigenQuantities):
    """Tracked modes against speed.

    Attributes
    ----------
    speeds : numpy.ndarray
        The rotor speeds, rad/s.
    (``omega_d``, ``frequency``, ``log_dec``, ``damping_ratio`` are speeds x tracks.)
    eigenvalues : numpy.ndarray
        lambda (1/s), speeds x tracks (NaN where a track has no mode).
    whirl : numpy.ndarray
        "forward", "backward" or "mixed", speeds x tracks.
    mac : numpy.ndarray
        The MAC of each tracked mode with the same track at the previous speed (1 at the
        first speed): low values flag an uncertain continuation.
    status : str
        "ok".
    message : str
        What was computed, in words.
    """

    speeds: np.ndarray
    eigenvalues: np.ndarray
    whirl: np.ndarray
    mac: np.ndarray
    status: str = "ok"
    message: str = ""

    def to_dataset(self):
        """The diagram as an xarray Dataset.

        Returns
        -------
        xarray.Dataset
            ``frequency`` (Hz), ``omega_d`` (rad/s), ``log_dec``, ``whirl``, ``mac`` on
            (``speed``, ``track``); ``speed`` in rad/s.
        """
        import xarray as xr

        dims = ("speed", "track")
        return xr.Dataset(
            {"frequency": (dims, self.frequency, {"units": "Hz"}),
             "omega_d": (dims, self.omega_d, {"units": "rad/s"}),
             "log_dec": (dims, self.log_dec, {"units": "1"}),
             "whirl": (dims, self.whirl.astype(str)),
             "mac": (dims, self.mac, {"units": "1", "long_name": "MAC with the previous speed"})},
            coords={"speed": ("speed", self.speeds, {"units": "rad/s"}),
                    "track": np.arange(1, self.eigenvalues.shape[1] + 1)},
            attrs={"status": self.status, "message": self.message},
        )  # fmt: skip

    def plot(self, orders=(0.5, 1.0), title: str | None = None):
        """Frequencies (top, with the speed lines) and log decrements (bottom) against speed.

        Parameters
        ----------
        orders : tuple of float, optional
            Multiples of the speed drawn as lines (0.5x, 1x).
        title : str, optional
            The figure's title.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots.style import subplots

        fig, (a0, a1) = subplots(2, 1, sharex=True, figsize=(7.2, 6.5), height_ratios=(2.2, 1),
                                 layout="constrained")  # fmt: skip
        rpm = self.speeds * 30.0 / np.pi
        marks = {"forward": "^", "backward": "v", "mixed": "D"}
        for j in range(self.eigenvalues.shape[1]):
            c = f"C{j % 10}"
            a0.plot(rpm, self.frequency[:, j], "-", color=c, lw=1.0)
            a1.plot(rpm, self.log_dec[:, j], "-", color=c, lw=1.0)
            for w, m in marks.items():
                sel = self.whirl[:, j] == w
                a0.plot(rpm[sel], self.frequency[sel, j], m, color=c, ms=3.5, ls="none")
        for o in orders:
            a0.plot(rpm, o * self.speeds / (2.0 * np.pi), ":", color="0.35", lw=0.9)
            a0.annotate(f"{o:g}x", (rpm[-1], o * self.speeds[-1] / (2 * np.pi)), fontsize=7)
        a1.axhline(0.0, color="k", lw=0.7)
        a0.set_ylabel("damped natural frequency [Hz]")
        a1.set_ylabel("log dec [-]")
        a1.set_xlabel("speed [rpm]")
        a0.set_title(title or "Campbell diagram (▲ forward, ▼ backward, ◆ mixed)", fontsize=10)
        return fig


def _mac(P: np.ndarray, Q: np.ndarray, M) -> np.ndarray:
    MQ = M @ Q
    num = np.abs(P.conj().T @ MQ) ** 2
    den = np.outer(np.real(np.sum(P.conj() * (M @ P), axis=0)),
                   np.real(np.sum(Q.conj() * MQ, axis=0)))  # fmt: skip
    return num / np.maximum(den, 1e-300)


class _Band:
    """T(lambda) = K + lambda D + lambda^2 M of one speed in LAPACK band storage.

    The dofs are renumbered once by reverse Cuthill-McKee (a shaft's matrices are banded in
    node order; support dofs numbered last are brought next to their bearing's node); a
    pattern too wide for a band (over a quarter of the size) is solved as a sparse LU. The
    entries of every part (:meth:`Structure._blocks`) form a fixed pattern: at each speed
    only the stations' blocks are added to the speed-independent sums, into vectors over
    that pattern, which are at once the band's entries and the data of CSR matrices for the
    products with complex vectors.
    """

    def __init__(self, structure: Structure, speed: float) -> None:
        n = structure.n_dof
        pattern = np.zeros((n, n), dtype=bool)
        for _, idx, _ in structure._blocks(speed):
            pattern[np.ix_(idx, idx)] = True
        perm = reverse_cuthill_mckee(sps.csr_matrix(pattern | pattern.T), symmetric_mode=True)
        iperm = np.argsort(perm)
        a, b = np.nonzero(pattern)  # sorted by row: CSR order
        i, j = iperm[a], iperm[b]
        self.n, self.perm, self.a, self.b = n, perm, a, b
        self.lower, self.upper = int(max(0, (i - j).max())), int(max(0, (j - i).max()))
        self.banded = self.lower + self.upper + 1 <= max(8, n // 4)
        self._dst = (self.lower + self.upper + i - j) * n + j  # gbsv: row kl + ku + i - j
        self._where = np.full((n, n), -1)
        self._where[a, b] = np.arange(a.size)
        self._indptr = np.concatenate([[0], np.cumsum(np.bincount(a, minlength=n))])
        self._static: tuple = (None, None)

    def load(self, structure: Structure, speed: float):
        """Take the matrices of a speed; returns CSR (M, D, K), D = C + Omega G.

        None when a part falls outside the pattern (a new band is then needed).
        """
        if self._static[0] is not structure:
            sums = structure._static_sums(False)
            self._static = (structure, {k: v[self.a, self.b] for k, v in sums.items()})
        parts = {k: v.copy() for k, v in self._static[1].items()}
        for key, idx, val in structure._blocks(speed)[len(structure._static_blocks):]:
            pos = self._where[idx[:, None], idx]
            if np.any(pos < 0):
                return None
            np.add.at(parts[key], pos.ravel(), val.ravel())
        self._mdk = (parts["M"], parts["C"] + speed * parts["G"], parts["K"])
        return tuple(sps.csr_matrix((v, self.b, self._indptr), shape=(self.n, self.n))
                     for v in self._mdk)  # fmt: skip

    def solve(self, lam: complex, rhs: np.ndarray) -> np.ndarray:
        """T(lam)^-1 rhs."""
        m, d, k = self._mdk
        vals = k + lam * d + (lam * lam) * m
        if not self.banded:
            return spla.spsolve(sps.csc_matrix((vals, (self.a, self.b)), (self.n, self.n)), rhs)
        lo, up, n = self.lower, self.upper, self.n
        ab = np.zeros((2 * lo + up + 1) * n, dtype=complex)  # LAPACK's gbsv: lo rows for fill
        ab[self._dst] = vals
        _, _, x, info = _zgbsv(lo, up, ab.reshape(-1, n), rhs[self.perm], overwrite_ab=1,
                               overwrite_b=1)  # fmt: skip
        if info != 0:
            raise np.linalg.LinAlgError("singular band matrix")
        out = np.empty_like(x)
        out[self.perm] = x
        return out


_CHECK = 16  # tracking: a full eigen-solution every this many speeds, and at the last
_NEWTON_STEPS = 8
_NEWTON_TOL = 1e-8  # relative Newton step of lambda after which a mode is converged
# (quadratic convergence: the error left is of the order of the step squared)
_MAC_LOST = 0.5  # a full solution's best match below this ends a track
_MAC_STEP = 0.9  # MAC of a tracked mode with its last shape below which tracking gives up


def _newton(band: _Band, M: np.ndarray, D: np.ndarray, lam: complex, v: np.ndarray):
    r"""Newton on T(lam) v = 0, c^T v = 1 (c = conj(v0) / |v0|^2); (lam, v) or None.

    The bordered Newton system [[T, T' v], [c^T, 0]] (dv, dlam) = -(T v, c^T v - 1) reduces
    to one solve y = T(lam)^-1 T'(lam) v, T' = 2 lam M + D: lam <- lam - c^T v / c^T y,
    v <- y / c^T y (quadratic convergence; inverse iteration with a Newton shift).
    """
    c = v.conj() / np.vdot(v, v).real
    for _ in range(_NEWTON_STEPS):
        try:
            y = band.solve(lam, (2.0 * lam) * (M @ v) + D @ v)
        except (np.linalg.LinAlgError, ValueError, RuntimeError):
            return None
        cy = c @ y
        if not (np.isfinite(cy) and cy != 0.0):
            return None
        step = (c @ v) / cy
        lam, v = lam - step, y / cy
        if abs(step) <= _NEWTON_TOL * abs(lam):
            return lam, v
    return None


def campbell(structure: Structure, speeds, n_modes: int = 6, method: str = "auto",
             gravity: str | None = None, g: float | None = None) -> CampbellDiagram:  # fmt: skip
    """The Campbell diagram: the lowest modes tracked by shape over a range of speeds.

    Parameters
    ----------
    structure : Structure
        The rotor's structure.
    speeds : sequence of float or pint.Quantity
        The speeds (plain numbers rad/s, or a quantity array in rpm, Hz, rad/s), increasing.
    n_modes : int, optional
        The number of tracks of the lowest modes at the first speed; modes born inside the
        range below them (module docstring) get lines of their own after these.
    method : {"auto", "dense", "sparse"}, optional
        The eigen-solver of :func:`liquidrotor.structure.modes`; with the sparse solver the
        modes are tracked from speed to speed by Newton's method (module docstring).
    gravity : {"across", "along", "off"}, optional
        For film stations: the gravity of the equilibrium, re-solved at every speed (each
        from the last), at which they are linearised.
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity of those equilibria, m/s^2 (default standard gravity, 9.80665).

    Returns
    -------
    CampbellDiagram

    Raises
    ------
    ParameterError
        For speeds that are not increasing, or a bad ``n_modes``.
    BearingContactError
        For film stations that cannot carry the load at a speed.

    Examples
    --------
    >>> import numpy as np, liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, Disk, BearingElement, campbell
    >>> nodes = {f"n{i}": 0.25 * i for i in range(5)}
    >>> s = Structure(nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(4)],
    ...               disks=[Disk("n4", m=20.0, Id=0.5, Ip=1.0)],
    ...               bearings=[BearingElement("n0", kxx=1e7), BearingElement("n2", kxx=1e7)])
    >>> cd = campbell(s, lr.Q_(np.linspace(0, 6000, 4), "rpm"), n_modes=2)
    >>> cd.frequency.round(1)[[0, -1]], cd.whirl[-1].tolist()
    (array([[23.8, 23.8],
           [15. , 32. ]]), ['backward', 'forward'])
    """
    w = np.atleast_1d(speed_rad_s(speeds, "speeds")).astype(float)
    if w.ndim != 1 or w.size == 0 or np.any(np.diff(w) <= 0.0):
        raise ParameterError("campbell: speeds must be one or more strictly increasing values")
    if isinstance(n_modes, bool) or not isinstance(n_modes, int | np.integer) or not (
            1 <= n_modes <= structure.n_dof):  # fmt: skip
        raise ParameterError(f"campbell: n_modes must be an integer in [1, {structure.n_dof}], "
                             f"got {n_modes!r}")  # fmt: skip
    with _one_blas_thread():
        return _Tracker(structure, w, int(n_modes), method, gravity, g).run()


class _Tracker:
    """The Campbell loop: full solutions, Newton tracking, lines of modes born on the way."""

    def __init__(self, structure, w, n_modes, method, gravity, g) -> None:
        self.structure, self.w, self.n_modes, self.method = structure, w, n_modes, method
        self.gravity, self.g = gravity, g
        n = structure.n_dof
        big = n > SPARSE_ABOVE and 2 * n_modes + 8 < 2 * n - 2
        self.tracking = method == "sparse" or (method == "auto" and big)
        self.n_track = min(n, n_modes + max(4, n_modes // 2))
        self.lam = np.full((w.size, self.n_track), complex(np.nan, np.nan))
        self.whirl = np.full((w.size, self.n_track), "", dtype=object)
        self.mac = np.ones((w.size, self.n_track))
        self.reported = list(range(n_modes))  # columns reported: the lowest, then the born
        self.shapes = None
        self.static = None
        self.lins: list = []
        self.band = None
        self.ix, self.iy = _translations(structure)
        self.newton_speeds = 0

    # -- the matrices of one speed ------------------------------------------------------
    def _linear(self, s: int):
        if s < len(self.lins):
            return self.lins[s]
        lin = self.structure
        if self.structure.films:
            from .linearise import linearised
            from .statics import G_STANDARD

            lin, self.static = linearised(self.structure, self.w[s], self.gravity,
                                          G_STANDARD if self.g is None else self.g,
                                          static=self.static)  # fmt: skip
        self.lins.append(lin)
        return lin

    def _load(self, s: int):
        lin = self._linear(s)
        got = None if self.band is None else self.band.load(lin, self.w[s])
        if got is None:
            self.band = _Band(lin, self.w[s])
            got = self.band.load(lin, self.w[s])
        return got

    def _whirl_of(self, v: np.ndarray) -> str:
        S = _normalise(v[:, None], self.ix, self.iy)
        return _whirl(S[self.ix, 0], S[self.iy, 0])

    def _grow(self) -> int:
        """A new column (a born mode's line)."""
        S = self.w.size
        self.lam = np.hstack([self.lam, np.full((S, 1), complex(np.nan, np.nan))])
        self.whirl = np.hstack([self.whirl, np.full((S, 1), "", dtype=object)])
        self.mac = np.hstack([self.mac, np.ones((S, 1))])
        self.shapes = np.hstack([self.shapes, np.zeros((self.shapes.shape[0], 1), complex)])
        self.reported.append(self.lam.shape[1] - 1)
        return self.lam.shape[1] - 1

    # -- one speed ------------------------------------------------------------------------
    def _predict(self, s: int, j: int, step: int = 1) -> complex:
        """lambda of column j at speed s, extrapolated (Lagrange) from up to three speeds before
        (after, for ``step = -1``) where it has one."""
        idx = [t for t in (s - step, s - 2 * step, s - 3 * step)
               if 0 <= t < self.w.size and np.isfinite(self.lam[t, j])]  # fmt: skip
        x, out = self.w[s], 0.0j
        for a in idx:
            c = np.prod([(x - self.w[b]) / (self.w[a] - self.w[b]) for b in idx if b != a])
            out += c * self.lam[a, j]
        return out

    def _track(self, s: int) -> bool:
        """Newton from the last speed for every live column; False: a full solution instead."""
        M, D, K = self._load(s)
        cols = np.flatnonzero(np.isfinite(self.lam[s - 1]))
        lam = np.empty(cols.size, complex)
        V = np.empty((self.structure.n_dof, cols.size), complex)
        for c, j in enumerate(cols):
            got = _newton(self.band, M, D, self._predict(s, j), self.shapes[:, j])
            if got is None:
                return False
            lam[c], V[:, c] = got
        scale = max(float(np.abs(lam).max()), 1e-300)
        if (_backward_error(M, D, K, lam, V) > 1e-10 or np.any(lam.imag <= _CLUSTER * scale)
                or np.any(np.diag(_mac(self.shapes[:, cols], V, M)) < _MAC_STEP)):  # fmt: skip
            return False
        far = np.abs(lam[:, None] - lam[None, :]) > 1e-7 * np.abs(lam)[:, None]
        if not np.all(far | np.eye(cols.size, dtype=bool)):
            return False  # two tracks on one mode
        V = _normalise(V, self.ix, self.iy)
        self._record(s, cols, lam, V, np.diag(_mac(self.shapes[:, cols], V, M)))
        self.newton_speeds += 1
        return True

    def _record(self, s, cols, lam, V, mac) -> None:
        self.lam[s, cols] = lam
        self.shapes[:, cols] = V
        self.mac[s, cols] = mac
        self.whirl[s, cols] = [self._whirl_of(V[:, c]) for c in range(len(cols))]

    def _full(self, s: int) -> None:
        """A full solution at speed s, assigned to the tracks by MAC; born modes get lines."""
        lin = self._linear(s)
        n_lines = len(self.reported)
        start = None
        if self.shapes is not None:
            live = np.flatnonzero(np.isfinite(self.lam[s - 1]))
            sh, lm = self.shapes[:, live], self.lam[s - 1, live]
            start = np.real(np.concatenate([sh.sum(axis=1), sh @ lm]))
            start = start if np.any(start) else None
        n_ask = min(self.structure.n_dof, self.n_track + n_lines)
        m: Modes = solve(lin, self.w[s], n_ask, self.method, start, complete=n_lines)
        mass = lin.matrices(self.w[s], sparse=self.structure.n_dof > 400).M
        cand = m.shapes
        if self.shapes is None:
            take = np.arange(min(self.n_track, len(m)))
            self.shapes = np.zeros((cand.shape[0], self.n_track), complex)
            got = take
        else:
            live = np.flatnonzero(np.isfinite(self.lam[s - 1]))
            mac = _mac(self.shapes[:, live], cand, mass)
            r, take = linear_sum_assignment(-mac)
            keep = mac[r, take] >= _MAC_LOST  # else the track has no mode here: it ends
            r, take = r[keep], take[keep]
            got = live[r]
            self.mac[s, got] = mac[r, take]
        self.lam[s, got] = m.eigenvalues[take]
        self.whirl[s, got] = np.array(m.whirl, dtype=object)[take]
        self.shapes[:, got] = cand[:, take]
        if s == 0:
            return
        # modes below the reported lines (and within the complete part) that no track holds
        top = np.nanmax(self.lam[s, self.reported].imag)
        top = min(top, m.eigenvalues.imag[min(n_lines, len(m)) - 1])
        free = np.setdiff1d(np.arange(len(m)), take)
        born = free[(m.eigenvalues[free].imag <= top)
                    & (m.damping_ratio[free] < COMPLETE_ZETA)]  # fmt: skip
        for b in born:
            j = self._grow()
            self.lam[s, j] = m.eigenvalues[b]
            self.whirl[s, j] = m.whirl[b]
            self.shapes[:, j] = cand[:, b]
            self._back(s, j)

    def _back(self, s: int, j: int) -> None:
        """Follow a born mode back towards the first speed by Newton, while it is a mode."""
        v = self.shapes[:, j]
        for t in range(s - 1, -1, -1):
            M, D, _ = self._load(t)
            got = _newton(self.band, M, D, self._predict(t, j, step=-1), v)
            if got is None:
                break
            lam, u = got
            scale = max(abs(lam), 1e-300)
            u = _normalise(u[:, None], self.ix, self.iy)[:, 0]
            mac = float(_mac(v[:, None], u[:, None], M)[0, 0])
            others = self.lam[t, np.arange(self.lam.shape[1]) != j]
            if (lam.imag <= _CLUSTER * scale or mac < _MAC_STEP
                    or np.any(np.abs(others - lam) <= 1e-7 * scale)):  # fmt: skip
                break
            self.lam[t, j], self.whirl[t, j], self.mac[t + 1, j] = lam, self._whirl_of(u), mac
            v = u

    def run(self) -> CampbellDiagram:
        last = self.w.size - 1
        for s in range(self.w.size):
            check = s == 0 or not self.tracking or s % _CHECK == 0 or s == last
            if check or not self._track(s):
                self._full(s)
        cols = self.reported
        lam, whirl, mac = self.lam[:, cols], self.whirl[:, cols], self.mac[:, cols]
        st = self.structure
        films = "; film stations linearised at each speed's equilibrium" if st.films else ""
        born = len(cols) - self.n_modes
        how = (f"; tracked by Newton's method at {self.newton_speeds} speeds" if self.tracking
               else "")  # fmt: skip
        msg = (f"{self.n_modes} modes tracked over {self.w.size} speeds from {self.w[0]:.6g} to "
               f"{self.w[-1]:.6g} rad/s"
               + (f", and {born} born inside the range (lines from where they appear)"
                  if born else "")
               + f"; lowest MAC between neighbouring speeds {np.nanmin(mac):.3f}{how}{films}")
        return CampbellDiagram(self.w, lam, whirl.astype(str), mac, "ok", msg)
