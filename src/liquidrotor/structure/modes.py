r"""Damped modes of a structure at a speed: eigenvalues, frequencies, damping, whirl, shapes.

The equations M q'' + (C + Omega G) q' + K q = 0 become the first-order system z' = A z with
z = (q, q'),

.. math::

    A = \begin{bmatrix} 0 & I \\ -M^{-1} K & -M^{-1}(C + \Omega G) \end{bmatrix},

whose eigenvalues lambda = -zeta omega_n + i omega_d come in conjugate pairs. A mode is
oscillating when Im(lambda) > 0; it is reported with its damped natural frequency
omega_d = Im(lambda) (rad/s; ``frequency`` = omega_d / 2 pi in Hz), its logarithmic decrement
delta = -2 pi Re(lambda) / Im(lambda) (the log of the ratio of successive peaks; negative:
unstable) and damping ratio zeta = -Re(lambda) / |lambda|. Overdamped (real) eigenvalues and
rigid-body modes (lambda = 0) are not modes in this sense: they are counted in the message.

Whirl: a node's orbit x(t) = Re(X e^{i omega t}), y(t) = Re(Y e^{i omega t}) turns from x to y,
with the spin (forward), when Im(X conj(Y)) > 0, and against it (backward) when < 0. A mode is
forward or backward when every node that moves visibly (orbit area above 1e-3 of its size)
turns that way, and "mixed" otherwise (also for straight-line orbits). An isotropic rotor at
rest has double eigenvalues, whose eigenvectors any solver may return mixed; they are rotated
into the pure forward and backward members (the extrema of the forward fraction
|X + iY|^2 / (|X + iY|^2 + |X - iY|^2) over the eigenspace, a 2 x 2 Hermitian eigenproblem).

Dense or sparse: all modes come from a dense eigen-solution of A (LAPACK geev, O((2n)^3));
``n_modes`` with ``method="sparse"`` (or "auto" above :data:`SPARSE_ABOVE` degrees of freedom)
takes the lowest ones by shift-invert Arnoldi (ARPACK through scipy.sparse.linalg.eigs) on the
operator z = (A - sigma B)^{-1} B y, B = diag(I, M), applied through the second-order form
without building A: with Q = K + sigma D + sigma^2 M (D = C + Omega G, one sparse LU of n x n),

.. math::

    z_1 = -Q^{-1} (M y_2 + (D + \sigma M) y_1), \qquad z_2 = y_1 + \sigma z_1,

whose eigenvalues are 1 / (lambda - sigma) (sigma = 0; a small real shift when K is singular,
a free rotor). ARPACK returns the k = 2 n_modes + 8 eigenvalues nearest sigma, i.e. inside a
circle |lambda| < r. A mode of lower frequency than the n_modes-th but outside that circle must
be damped more than zeta = sqrt(1 - (omega_d / r)^2); k grows until that bound is at least
:data:`COMPLETE_ZETA` (or the dense solver takes over), so every mode with a damping ratio
below it is found. docs/decisions.md has the measured alternatives.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.sparse.linalg as spla
from threadpoolctl import ThreadpoolController

from ..errors import ParameterError
from ..units import is_quantity, speed_to_hz
from .assembly import Structure

__all__ = ["COMPLETE_ZETA", "SPARSE_ABOVE", "WHIRLS", "Modes", "modes"]

#: ``method="auto"`` uses the sparse solver for ``n_modes`` modes above this many dof.
SPARSE_ABOVE = 120
#: The sparse solver finds every mode below the n_modes-th frequency damped less than this.
COMPLETE_ZETA = 0.9
#: The whirl directions of a mode.
WHIRLS = ("forward", "backward", "mixed")
_CLUSTER = 1e-7  # relative distance of eigenvalues taken as one multiple eigenvalue
_AREA = 1e-3  # orbit area / orbit size below which a node's orbit counts as a line


def speed_rad_s(value, name: str = "speed"):
    """A speed in rad/s: a plain number (or array) is rad/s, a pint quantity is converted."""
    if is_quantity(value):
        return 2.0 * np.pi * np.asarray(speed_to_hz(value, name=name), dtype=float)
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a number (rad/s) or a speed quantity, "
                             f"got {value!r}") from None  # fmt: skip
    if not np.all(np.isfinite(a)):
        raise ParameterError(f"{name} must be finite, got {value!r}")
    return a


def _translations(structure: Structure) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the x and of the y dofs of every node (shaft nodes, then supports)."""
    xs = [i for i, d in enumerate(structure.dofs) if d.endswith(".x")]
    return np.array(xs), np.array(xs) + 1


def _forward_fraction(X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    f = np.sum(np.abs(X + 1j * Y) ** 2, axis=0)
    b = np.sum(np.abs(X - 1j * Y) ** 2, axis=0)
    return f / np.maximum(f + b, 1e-300)


def _pure_directions(V: np.ndarray, ix: np.ndarray, iy: np.ndarray) -> np.ndarray:
    """Combinations of the columns of V (one multiple eigenvalue) of extremal forward fraction."""
    F = (V[ix] + 1j * V[iy]) / 2.0
    N = V.conj().T @ V
    W = F.conj().T @ F
    _, c = scipy.linalg.eigh((W + W.conj().T) / 2.0, (N + N.conj().T) / 2.0)
    return V @ c


def _whirl(X: np.ndarray, Y: np.ndarray) -> str:
    area = np.imag(X * np.conj(Y))
    size = np.abs(X) ** 2 + np.abs(Y) ** 2
    moving = size > 1e-6 * size.max()
    seen = np.sign(area[moving & (np.abs(area) > _AREA * size)])
    if seen.size and np.all(seen > 0) and seen.size == moving.sum():
        return "forward"
    if seen.size and np.all(seen < 0) and seen.size == moving.sum():
        return "backward"
    return "mixed"


def _first_order(mats, speed: float):
    """The dense first-order matrix A of the module's docstring."""
    M, C, G, K = mats
    n = M.shape[0]
    cho = scipy.linalg.cho_factor(M, check_finite=False)
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -scipy.linalg.cho_solve(cho, K, check_finite=False)
    A[n:, n:] = -scipy.linalg.cho_solve(cho, C + speed * G, check_finite=False)
    return A


_BLAS: list = []  # one ThreadpoolController (building one costs milliseconds; limiting: 40 us)


def _one_blas_thread():
    """A context in which BLAS/LAPACK run on one thread (they gain nothing here: measured)."""
    if not _BLAS:
        _BLAS.append(ThreadpoolController())
    return _BLAS[0].limit(limits=1, user_api="blas")


def _eigen(structure: Structure, speed: float, n_modes: int | None, method: str,
           start: np.ndarray | None = None, complete: int | None = None):  # fmt: skip
    n = structure.n_dof
    big = n_modes is not None and n > SPARSE_ABOVE and 2 * n_modes + 8 < 2 * n - 2
    sparse = method == "sparse" or (method == "auto" and big)
    if sparse and n_modes is None:
        raise ParameterError("modes: method='sparse' needs n_modes (the lowest modes wanted)")
    if sparse:
        got = _lowest(structure, speed, n_modes, start, complete or n_modes)
        if got is not None:
            return got
    mats = structure.matrices(speed)
    try:
        A = _first_order(mats, speed)
    except np.linalg.LinAlgError:
        raise ParameterError("modes: the mass matrix is not positive definite (a degree "
                             "of freedom without mass)") from None  # fmt: skip
    with _one_blas_thread():
        lam, vec = scipy.linalg.eig(A, check_finite=False, overwrite_a=True)
    return lam, vec, max(float(np.abs(lam).max()), 1e-300) if lam.size else 1.0


def _complete(lam: np.ndarray, n_modes: int, sigma: float, scale: float) -> bool:
    """Whether no mode below the n_modes-th frequency damped less than COMPLETE_ZETA is missing.

    The eigenvalues not returned lie outside |lambda - sigma| < max |lam - sigma|, so their
    modulus is at least r = max |lam - sigma| - |sigma|.
    """
    r = float(np.abs(lam - sigma).max()) - abs(sigma)
    w = np.sort(lam.imag[lam.imag > _CLUSTER * scale])
    if w.size < n_modes:
        return False
    return w[n_modes - 1] <= r * np.sqrt(1.0 - COMPLETE_ZETA**2)


def _backward_error(M, D, K, lam: np.ndarray, X: np.ndarray) -> float:
    """Largest |(K + lam D + lam^2 M) x| relative to (|K| + |lam| |D| + |lam|^2 |M|) |x|."""
    nk, nd, nm = (float(abs(A).sum(axis=0).max()) for A in (K, D, M))
    R = K @ X + (D @ X) * lam + (M @ X) * lam**2
    scale = (nk + np.abs(lam) * nd + np.abs(lam) ** 2 * nm) * np.abs(X).sum(axis=0)
    return float(np.max(np.abs(R).sum(axis=0) / np.maximum(scale, 1e-300)))


def _lowest(structure: Structure, speed: float, n_modes: int, start: np.ndarray | None,
            complete: int):  # fmt: skip
    """The eigenpairs nearest 0 by shift-invert ARPACK (module docstring); None: use dense.

    At least ``n_modes`` modes, of which the lowest ``complete`` are checked to be all there.
    """
    n = structure.n_dof
    M, C, G, K = structure.matrices(speed, sparse=True)
    D = (C + speed * G).tocsr()
    k = min(2 * n_modes + 8, 2 * n - 2)  # ARPACK: k < 2 n - 1
    shift = 1e-3 * np.sqrt(abs(K.diagonal()).max() / M.diagonal().max())
    # the scale of all eigenvalues, as the dense solution has it (its largest is about
    # sqrt(max K_ii / M_ii)): rigid-body zeros and multiple eigenvalues are judged against it
    top = float(np.sqrt(np.max(np.abs(K.diagonal()) / M.diagonal())))
    while True:
        for sigma in (0.0, shift):
            Q, DM = (K, D) if sigma == 0.0 else (K + sigma * D + sigma * sigma * M, D + sigma * M)
            try:
                lu = spla.splu(Q.tocsc())
            except RuntimeError:  # exactly singular K (a free rotor): shift
                continue

            def op(y, lu=lu, DM=DM, sigma=sigma):
                z1 = -lu.solve(M @ y[n:] + DM @ y[:n])
                return np.concatenate([z1, y[:n] + sigma * z1])

            A = spla.LinearOperator((2 * n, 2 * n), matvec=op, dtype=float)
            try:
                with _one_blas_thread():
                    mu, vec = spla.eigs(A, k=k, which="LM", v0=start)
            except spla.ArpackError:
                continue
            lam = sigma + 1.0 / mu
            if _backward_error(M, D, K, lam, vec[:n]) > 1e-8:
                continue  # a numerically singular factor (free rotor at sigma = 0): shift
            scale = max(float(np.abs(lam).max()), top)
            if _complete(lam, complete, sigma, scale):
                return lam, vec, scale
            break
        else:
            raise ParameterError("modes: the sparse eigen-solution failed; use method='dense'")
        if k == 2 * n - 2:
            return None  # incomplete even so: the dense solver takes over
        k = min(2 * k, 2 * n - 2)


class EigenQuantities:
    """What the eigenvalues ``self.eigenvalues`` give: frequencies, log decrements, damping."""

    eigenvalues: np.ndarray

    @property
    def omega_d(self) -> np.ndarray:
        """Damped natural frequencies Im(lambda), rad/s."""
        return self.eigenvalues.imag

    @property
    def frequency(self) -> np.ndarray:
        """Damped natural frequencies, Hz."""
        return self.eigenvalues.imag / (2.0 * np.pi)

    @property
    def omega_n(self) -> np.ndarray:
        """Undamped natural frequencies |lambda|, rad/s."""
        return np.abs(self.eigenvalues)

    @property
    def log_dec(self) -> np.ndarray:
        """Logarithmic decrements -2 pi Re(lambda) / Im(lambda) (negative: unstable)."""
        return -2.0 * np.pi * self.eigenvalues.real / self.eigenvalues.imag

    @property
    def damping_ratio(self) -> np.ndarray:
        """Damping ratios -Re(lambda) / |lambda|."""
        return -self.eigenvalues.real / np.abs(self.eigenvalues)


@dataclass(frozen=True, eq=False)
class Modes(EigenQuantities):
    """The oscillating modes of a structure at one speed, by ascending damped frequency.

    Attributes
    ----------
    speed : float
        The rotor speed, rad/s.
    eigenvalues : numpy.ndarray
        lambda (complex, 1/s) of each mode, Im(lambda) > 0, ascending.
    shapes : numpy.ndarray
        Complex mode shapes, dofs x modes, normalised so that the largest displacement
        component is 1 (real).
    dofs : tuple of str
        Names of the rows of ``shapes``.
    z : numpy.ndarray
        Axial positions (m) of the shaft nodes, in the order of the shape rows' nodes.
    whirl : tuple of str
        "forward", "backward" or "mixed" per mode (module docstring).
    forward : numpy.ndarray
        Forward fraction of each mode (1 pure forward, 0 pure backward).
    status : str
        "ok", or "no modes" when nothing oscillates.
    message : str
        What was computed, in words.
    nodes : tuple of str
        The shaft nodes of :attr:`z`, by position.
    """

    speed: float
    eigenvalues: np.ndarray
    shapes: np.ndarray
    dofs: tuple[str, ...]
    z: np.ndarray
    whirl: tuple[str, ...]
    forward: np.ndarray
    status: str = "ok"
    message: str = ""
    nodes: tuple[str, ...] = field(default=(), repr=False)

    def __len__(self) -> int:
        return int(self.eigenvalues.size)

    def node_shape(self, mode: int) -> tuple[np.ndarray, np.ndarray]:
        """Complex x and y amplitudes of one mode at the shaft nodes (by position).

        Parameters
        ----------
        mode : int
            Index of the mode (0: the lowest).

        Returns
        -------
        X, Y : numpy.ndarray
            Amplitudes at the nodes of :attr:`z` (relative: see :attr:`shapes`).
        """
        idx = {d: i for i, d in enumerate(self.dofs)}
        ix = [idx[f"{n}.x"] for n in self.nodes]
        iy = [idx[f"{n}.y"] for n in self.nodes]
        return self.shapes[ix, mode], self.shapes[iy, mode]

    def to_dataset(self):
        """The modes as an xarray Dataset (units in attributes; shapes as real and imaginary parts).

        Returns
        -------
        xarray.Dataset
            Variables ``frequency`` (Hz), ``omega_d`` (rad/s), ``log_dec``, ``damping_ratio``,
            ``whirl``, ``growth`` (Re lambda, 1/s) on ``mode``; ``shape_real``, ``shape_imag``
            on (``dof``, ``mode``); the speed in rad/s as an attribute.
        """
        import xarray as xr

        mode = np.arange(1, len(self) + 1)
        one = {"units": "1"}
        ds = xr.Dataset(
            {
                "frequency": ("mode", self.frequency, {"units": "Hz",
                              "long_name": "damped natural frequency"}),
                "omega_d": ("mode", self.omega_d, {"units": "rad/s",
                            "long_name": "damped natural frequency"}),
                "growth": ("mode", self.eigenvalues.real, {"units": "1/s",
                           "long_name": "real part of the eigenvalue"}),
                "log_dec": ("mode", self.log_dec, {**one, "long_name": "logarithmic decrement"}),
                "damping_ratio": ("mode", self.damping_ratio, {**one,
                                  "long_name": "damping ratio"}),
                "whirl": ("mode", np.array(self.whirl, dtype=str), {
                    "long_name": "whirl direction (forward: with the spin, from x towards y)"}),
                "shape_real": (("dof", "mode"), self.shapes.real, {**one,
                               "long_name": "mode shape, real part"}),
                "shape_imag": (("dof", "mode"), self.shapes.imag, {**one,
                               "long_name": "mode shape, imaginary part"}),
            },
            coords={"mode": mode, "dof": list(self.dofs)},
            attrs={"speed": self.speed, "speed_units": "rad/s", "status": self.status,
                   "message": self.message},
        )  # fmt: skip
        return ds

    def plot(self, n: int = 4, title: str | None = None):
        """The lowest mode shapes along the shaft: x and y displacement and orbit size.

        Parameters
        ----------
        n : int, optional
            How many modes to draw (the lowest).
        title : str, optional
            The figure's title.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from ..plots.style import subplots

        k = max(1, min(int(n), len(self)))
        fig, axes = subplots(k, 1, sharex=True, figsize=(7.0, 1.9 * k + 0.8), squeeze=False,
                             layout="constrained")  # fmt: skip
        for j, ax in enumerate(axes[:, 0]):
            if j >= len(self):
                break
            X, Y = self.node_shape(j)
            ax.axhline(0.0, color="0.6", lw=0.6)
            ax.plot(self.z, X.real, "o-", ms=3, color="C0", label="x (real part)")
            ax.plot(self.z, Y.real, "s--", ms=3, color="C3", label="y (real part)")
            r = np.sqrt((np.abs(X) ** 2 + np.abs(Y) ** 2 + np.abs(X**2 + Y**2)) / 2.0)
            ax.fill_between(self.z, -r, r, color="0.85", zorder=0, label="orbit major axis")
            ax.set_ylabel("shape [-]")
            ax.set_title(f"mode {j + 1}: {self.frequency[j]:.4g} Hz, log dec "
                         f"{self.log_dec[j]:.3g}, {self.whirl[j]}", fontsize=9)  # fmt: skip
        axes[0, 0].legend(fontsize=7, loc="best")
        axes[-1, 0].set_xlabel("z [m]")
        rpm = self.speed * 30.0 / np.pi
        fig.suptitle(title or f"mode shapes at {self.speed:.4g} rad/s ({rpm:.4g} rpm)")
        return fig


def _normalise(S: np.ndarray, ix: np.ndarray, iy: np.ndarray) -> np.ndarray:
    trans = np.concatenate([ix, iy])
    big = trans[np.argmax(np.abs(S[trans]), axis=0)]
    ref = S[big, np.arange(S.shape[1])]
    ref = np.where(np.abs(ref) > 0.0, ref, 1.0)
    return S / ref


def solve(structure: Structure, speed: float, n_modes: int | None = None,
          method: str = "auto", start: np.ndarray | None = None,
          complete: int | None = None) -> Modes:  # fmt: skip
    """:func:`modes` with the speed in rad/s and checked arguments (the Campbell loop's call).

    ``start`` is a starting vector (2 n_dof, real) for the sparse solver: the Campbell loop
    passes the last speed's modes, which ARPACK then needs fewer restarts to refine.
    ``complete``: how many of the lowest modes the sparse solver must show to be all there
    (default ``n_modes``; the Campbell loop asks more candidates than it reports).
    """
    lam, vec, scale = _eigen(structure, speed, n_modes, method, start, complete)
    n = structure.n_dof
    ix, iy = _translations(structure)
    osc = np.flatnonzero(lam.imag > _CLUSTER * scale)
    osc = osc[np.argsort(lam.imag[osc], kind="stable")]
    lam_o = lam[osc]
    V = vec[:, osc]
    i = 0
    while i < osc.size:  # clusters of (numerically) equal eigenvalues
        j = i + 1
        while j < osc.size and abs(lam_o[j] - lam_o[i]) <= _CLUSTER * scale:
            j += 1
        if j - i > 1:
            V[:, i:j] = _pure_directions(V[:, i:j], ix, iy)
        i = j
    if n_modes is not None:
        lam_o, V = lam_o[:n_modes], V[:, :n_modes]
    S = _normalise(V[:n], ix, iy)
    fwd = _forward_fraction(S[ix], S[iy])
    whirl = tuple(_whirl(S[ix, k], S[iy, k]) for k in range(S.shape[1]))
    nodes = structure.node_order
    z = np.array([structure.positions[nd] for nd in nodes])
    other = lam.size - 2 * osc.size
    msg = (f"{len(lam_o)} oscillating modes at {speed:.6g} rad/s"
           + (f"; {other} real (overdamped or rigid-body) eigenvalues left out" if other else ""))
    status = "ok" if len(lam_o) else "no modes"
    return Modes(float(speed), lam_o, S, structure.dofs, z, whirl, fwd, status, msg, nodes)


def modes(structure: Structure, speed=0.0, n_modes: int | None = None,
          method: str = "auto", gravity: str | None = None, g: float | None = None,
          ) -> Modes:  # fmt: skip
    """Damped modes of a structure at a speed, by ascending damped natural frequency.

    Parameters
    ----------
    structure : Structure
        The rotor's structure.
    speed : float or pint.Quantity, optional
        The rotor speed: a plain number is rad/s; a quantity may be in rpm, Hz or rad/s
        (``lr.Q_(4000, "rpm")``).
    n_modes : int, optional
        Only the lowest ``n_modes`` modes (default: all).
    method : {"auto", "dense", "sparse"}, optional
        The eigen-solver (module docstring); "auto" is dense unless ``n_modes`` is given and
        the structure has more than :data:`SPARSE_ABOVE` degrees of freedom.
    gravity : {"across", "along", "off"}, optional
        For a structure with film stations: the gravity of the static equilibrium at which
        they are linearised (:func:`~liquidrotor.structure.linearised`).
        None (the default) takes the structure's own ``gravity`` (its file's; "across" unless set).
    g : float, optional
        Gravity of that equilibrium, m/s^2 (default standard gravity, 9.80665).

    Returns
    -------
    Modes
        Frequencies (``.frequency`` Hz, ``.omega_d`` rad/s), ``.log_dec``,
        ``.damping_ratio``, ``.whirl``, ``.shapes``, ``.to_dataset()``, ``.plot()``.

    Raises
    ------
    ParameterError
        For a speed that is not a number or speed quantity, a bad ``n_modes`` or ``method``,
        or a mass matrix that is not positive definite.
    BearingContactError
        For film stations that cannot carry the load at this speed.

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, Disk, BearingElement, modes
    >>> nodes = {f"n{i}": 0.25 * i for i in range(5)}
    >>> s = Structure(nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(4)],
    ...               disks=[Disk("n2", m=20.0, Id=0.1, Ip=0.2)],
    ...               bearings=[BearingElement("n0", kxx=1e6), BearingElement("n4", kxx=1e6)])
    >>> m = modes(s, lr.Q_(3000, "rpm"), n_modes=2)
    >>> m.frequency.round(2), m.whirl
    (array([31.23, 31.23]), ('backward', 'forward'))
    """
    if method not in ("auto", "dense", "sparse"):
        raise ParameterError(f"modes: method must be 'auto', 'dense' or 'sparse', got {method!r}")
    if not isinstance(structure, Structure):
        raise ParameterError(f"modes: structure must be a Structure, "
                             f"got {type(structure).__name__}")  # fmt: skip
    integer = isinstance(n_modes, int | np.integer) and not isinstance(n_modes, bool)
    if n_modes is not None and not (integer and 1 <= n_modes <= structure.n_dof):
        raise ParameterError(f"modes: n_modes must be an integer in [1, {structure.n_dof}], "
                             f"got {n_modes!r}")  # fmt: skip
    w = speed_rad_s(speed)
    if w.ndim:
        raise ParameterError("modes: speed must be one speed (use campbell for several)")
    if structure.films:  # linearise the films at the equilibrium of this speed
        from .linearise import linearised
        from .statics import G_STANDARD

        structure, static = linearised(structure, float(w), gravity,
                                       G_STANDARD if g is None else g)  # fmt: skip
        m = solve(structure, float(w), n_modes, method)
        return dataclasses.replace(m, message=m.message + "; films linearised at the "
                                   "equilibrium: " + static.message)  # fmt: skip
    return solve(structure, float(w), n_modes, method)
