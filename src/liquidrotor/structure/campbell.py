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
entering from above does not steal a line. A mode born inside the range (a pair of real,
overdamped eigenvalues turning oscillatory, as heavily damped seal modes do) has no line,
even when it ends below the reported ones.
With the sparse solver each speed's Arnoldi iteration starts from the last speed's modes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..errors import ParameterError
from .assembly import Structure
from .modes import EigenQuantities, Modes, _one_blas_thread, solve, speed_rad_s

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


def campbell(structure: Structure, speeds, n_modes: int = 6, method: str = "auto",
             gravity: str = "across", g: float | None = None) -> CampbellDiagram:  # fmt: skip
    """The Campbell diagram: the lowest modes tracked by shape over a range of speeds.

    Parameters
    ----------
    structure : Structure
        The rotor's structure.
    speeds : sequence of float or pint.Quantity
        The speeds (plain numbers rad/s, or a quantity array in rpm, Hz, rad/s), increasing.
    n_modes : int, optional
        The number of tracks reported (the lowest modes at the first speed).
    method : {"auto", "dense", "sparse"}, optional
        The eigen-solver of :func:`liquidrotor.structure.modes`.
    gravity : {"across", "along", "off"}, optional
        For film stations: the gravity of the equilibrium, re-solved at every speed (each
        from the last), at which they are linearised.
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
    mass = structure.matrices(float(w[0]), sparse=structure.n_dof > 400).M
    n_track = min(structure.n_dof, n_modes + max(4, n_modes // 2))
    lam = np.full((w.size, n_track), np.nan + 0j)
    whirl = np.full((w.size, n_track), "", dtype=object)
    mac = np.ones((w.size, n_track))
    shapes = None
    static = None
    start = None
    with _one_blas_thread():
        for s, speed in enumerate(w):
            lin = structure
            if structure.films:
                from .linearise import linearised
                from .statics import G_STANDARD

                lin, static = linearised(structure, speed, gravity,
                                         G_STANDARD if g is None else g, static=static)  # fmt: skip
            m: Modes = solve(lin, speed, min(structure.n_dof, n_track + n_modes), method,
                             start, complete=n_modes)  # fmt: skip
            cand = m.shapes
            # the next speed's sparse solution starts from these modes (z = (q, lambda q))
            start = np.real(np.concatenate([cand.sum(axis=1), cand @ m.eigenvalues]))
            start = start if np.any(start) else None
            if shapes is None:
                take = np.arange(min(n_track, len(m)))
                got = take
            else:
                M = _mac(shapes, cand, mass)
                got, take = linear_sum_assignment(-M)
                mac[s, got] = M[got, take]
            lam[s, got] = m.eigenvalues[take]
            whirl[s, got] = np.array(m.whirl, dtype=object)[take]
            if shapes is None:
                shapes = cand[:, take]
            else:
                shapes[:, got] = cand[:, take]
    lam, whirl, mac = lam[:, :n_modes], whirl[:, :n_modes], mac[:, :n_modes]
    films = "; film stations linearised at each speed's equilibrium" if structure.films else ""
    msg = (f"{n_modes} modes tracked over {w.size} speeds from {w[0]:.6g} to {w[-1]:.6g} rad/s; "
           f"lowest MAC between neighbouring speeds {mac.min():.3f}{films}")
    return CampbellDiagram(w, lam, whirl.astype(str), mac, "ok", msg)
