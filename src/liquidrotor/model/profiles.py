"""Prescribed speed profiles phi_D(t) for run-ups (eq. 19 and user profiles).

A profile is stored as a piecewise polynomial of the rotor angle phi_D(t) in
radians, so that the compiled integrator evaluates phi, omega = phi',
alpha = phi'' and phi''' (needed for the exact time derivative of the
right-hand side) with Horner's rule:

* :meth:`SpeedProfile.ramp`: f_D(t) = f0 + a t, eq. (19), one cubic piece;
* :meth:`SpeedProfile.constant`: a = 0;
* :meth:`SpeedProfile.table`: a table (t, f) interpolated by a C2 cubic spline
  (scipy ``CubicSpline``), integrated exactly to the angle;
* :meth:`SpeedProfile.piecewise_linear`: straight lines between (t, f) points, exactly (speeds
  that rise and fall, e.g. up - hold - down for hysteresis);
* :meth:`SpeedProfile.function`: a Python callable f(t) in Hz, sampled and
  splined (the compiled loop cannot call back into Python cheaply).

Beyond the last breakpoint a table profile is held at its last speed.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline, PPoly

from ..errors import ParameterError

__all__ = ["SpeedProfile"]

TWO_PI = 2.0 * math.pi


def _check_speeds(name: str, f: np.ndarray) -> None:
    if not np.all(np.isfinite(f)):
        raise ParameterError(f"{name}: the speed profile contains non-finite values")
    if np.any(f < 0.0):
        i = int(np.flatnonzero(f < 0.0)[0])
        raise ParameterError(f"{name}: the speed must be >= 0 Hz, got {float(f[i])!r} Hz")


def _check_points(name: str, t, f) -> tuple[np.ndarray, np.ndarray]:
    """(t, f) as float arrays of one length >= 2, t finite and increasing, f valid speeds."""
    t = np.asarray(t, dtype=float)
    f = np.asarray(f, dtype=float)
    if t.ndim != 1 or t.shape != f.shape or t.size < 2:
        raise ParameterError(f"{name}: t and f must be 1-d arrays of the same length >= 2")
    if not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0.0):
        raise ParameterError(f"{name}: times must be finite and strictly increasing")
    _check_speeds(name, f)
    return t, f


@dataclass(frozen=True)
class SpeedProfile:
    """Rotor angle phi_D(t) as a piecewise polynomial (local coordinate t - breaks[i]).

    Attributes
    ----------
    breaks : numpy.ndarray
        Breakpoints in s, ascending; the last piece extends to infinity.
    coefs : numpy.ndarray
        Shape (5, n_pieces): coefficients of (t - t_i)^4 ... (t - t_i)^0 of phi in rad.
    description : str
        What the profile is, for result files.

    Examples
    --------
    >>> p = SpeedProfile.ramp(10.0, 20.0)  # eq. (19)
    >>> float(p.f_hz(20.0)), round(float(p.phi(1.0)) / (2 * 3.141592653589793), 6)
    (410.0, 20.0)
    """

    breaks: np.ndarray
    coefs: np.ndarray
    description: str

    # ---------------------------------------------------------------- builders
    @classmethod
    def ramp(cls, f0: float = 10.0, rate: float = 20.0) -> SpeedProfile:
        """Linear run-up f_D(t) = f0 + rate t, eq. (19).

        Parameters
        ----------
        f0 : float
            Speed at t = 0, Hz (>= 0; the paper's 10 Hz by default).
        rate : float
            Acceleration, Hz/s (the paper's 20 Hz/s by default; may be negative for a
            run-down, which must not pass below 0 Hz within the run: :meth:`check`).

        Returns
        -------
        SpeedProfile
            One quadratic piece phi_D(t) = 2 pi (f0 t + rate t^2 / 2).

        Raises
        ------
        ParameterError
            For a non-finite f0 or rate, or f0 < 0.

        Examples
        --------
        >>> p = SpeedProfile.ramp(10.0, 20.0)
        >>> float(p.f_hz(3.0)), float(p.alpha(0.0)) == 2 * 3.141592653589793 * 20.0
        (70.0, True)
        """
        f0 = float(f0)
        rate = float(rate)
        if not (math.isfinite(f0) and math.isfinite(rate)):
            raise ParameterError(f"ramp: f0 and rate must be finite, got f0={f0!r}, rate={rate!r}")
        if f0 < 0.0:
            raise ParameterError(f"ramp: f0 must be >= 0 Hz, got {f0!r}")
        coefs = np.array([[0.0], [0.0], [TWO_PI * rate / 2.0], [TWO_PI * f0], [0.0]])
        desc = f"ramp f_D(t) = {f0:g} Hz + {rate:g} Hz/s * t"
        return cls(np.array([0.0]), coefs, desc)

    @classmethod
    def constant(cls, f: float) -> SpeedProfile:
        """Constant speed.

        Parameters
        ----------
        f : float
            Rotor speed, Hz (>= 0).

        Returns
        -------
        SpeedProfile
            phi_D(t) = 2 pi f t.

        Raises
        ------
        ParameterError
            For a negative or non-finite speed.

        Examples
        --------
        >>> float(SpeedProfile.constant(400.0).omega(5.0)) / (2 * 3.141592653589793)
        400.0
        """
        p = cls.ramp(f, 0.0)
        return cls(p.breaks, p.coefs, f"constant f_D = {float(f):g} Hz")

    @classmethod
    def table(cls, t, f) -> SpeedProfile:
        """A table of times and speeds, interpolated smoothly.

        The speed is a C2 cubic spline through the points (scipy ``CubicSpline``), integrated
        exactly to the angle; beyond the last point the last speed is held.

        Parameters
        ----------
        t : array_like
            Times, s, finite and strictly increasing (at least 2).
        f : array_like
            Speeds at those times, Hz (>= 0).

        Returns
        -------
        SpeedProfile

        Raises
        ------
        ParameterError
            For arrays of other shapes, times that do not increase, negative or non-finite
            speeds, or a spline that becomes negative between the points.

        Examples
        --------
        >>> prof = SpeedProfile.table([0, 5], [100, 600])
        >>> round(float(prof.f_hz(2.5)), 9), round(float(prof.f_hz(9.0)), 9)
        (350.0, 600.0)
        """
        t, f = _check_points("table", t, f)
        spline = CubicSpline(t, TWO_PI * f, bc_type="not-a-knot" if t.size > 3 else "natural")
        if np.any(spline(np.linspace(t[0], t[-1], 20 * t.size)) < -1e-9 * TWO_PI * f.max()):
            raise ParameterError("table: the interpolated speed becomes negative between points")
        phi = spline.antiderivative()
        c = np.zeros((5, t.size))
        c[:, :-1] = phi.c
        # hold the last speed beyond the table
        c[3, -1] = TWO_PI * f[-1]
        c[4, -1] = float(phi(t[-1]))
        return cls(t.copy(), c, f"table of {t.size} points, {t[0]:g}-{t[-1]:g} s")

    @classmethod
    def piecewise_linear(cls, t, f) -> SpeedProfile:
        """Speeds f (Hz) at times t (s) joined by straight lines, exactly (no spline overshoot).

        The speed is continuous and the acceleration jumps at the corners; beyond the last
        point the last speed is held. For run-ups that rise and fall (hysteresis).

        Parameters
        ----------
        t : array_like
            Times, s, finite and strictly increasing (at least 2).
        f : array_like
            Speeds at those times, Hz (>= 0).

        Returns
        -------
        SpeedProfile

        Raises
        ------
        ParameterError
            For arrays of other shapes, times that do not increase, negative or non-finite
            speeds.

        Examples
        --------
        >>> prof = SpeedProfile.piecewise_linear([0, 10, 12, 22], [300, 500, 500, 300])
        >>> [round(float(prof.f_hz(x)), 9) for x in (5.0, 11.0, 17.0, 30.0)]
        [400.0, 500.0, 400.0, 300.0]
        """
        t, f = _check_points("piecewise_linear", t, f)
        slope = np.r_[np.diff(f) / np.diff(t), 0.0]
        c = np.zeros((5, t.size))
        c[2] = np.pi * slope
        c[3] = TWO_PI * f
        c[4, 1:] = np.cumsum(TWO_PI * (f[:-1] * np.diff(t) + 0.5 * slope[:-1] * np.diff(t) ** 2))
        return cls(t.copy(), c, f"piecewise linear through {t.size} points, {t[0]:g}-{t[-1]:g} s")

    @classmethod
    def function(cls, fun: Callable[[float], float], t_end: float, n: int = 2001) -> SpeedProfile:
        """A callable f(t) in Hz on [0, t_end], sampled at n points and splined.

        The compiled integrator cannot call back into Python cheaply, hence the table.

        Parameters
        ----------
        fun : callable
            f(t): speed in Hz at time t in s.
        t_end : float
            End of the sampled interval, s (beyond it the last speed is held).
        n : int, optional
            Number of samples (default 2001).

        Returns
        -------
        SpeedProfile

        Raises
        ------
        ParameterError
            If a sampled speed is negative or not finite.

        Examples
        --------
        >>> prof = SpeedProfile.function(lambda t: 300 + 50 * t, t_end=2.0, n=21)
        >>> round(float(prof.f_hz(1.0)), 9)
        350.0
        """
        t = np.linspace(0.0, float(t_end), int(n))
        f = np.array([float(fun(s)) for s in t])
        _check_speeds("function", f)
        p = cls.table(t, f)
        return cls(p.breaks, p.coefs, f"callable sampled at {n} points on 0-{t_end:g} s")

    # --------------------------------------------------------------- evaluate
    def _piece(self, t: np.ndarray):
        i = np.clip(np.searchsorted(self.breaks, t, side="right") - 1, 0, self.breaks.size - 1)
        return i, t - self.breaks[i]

    def phi(self, t) -> np.ndarray:
        """Rotor angle phi_D(t).

        Parameters
        ----------
        t : float or array_like
            Time, s.

        Returns
        -------
        numpy.ndarray
            phi_D in rad (phi_D(0) = 0), shaped like ``t``.

        Examples
        --------
        >>> float(SpeedProfile.constant(1.0).phi(0.5)) == 3.141592653589793
        True
        """
        t = np.asarray(t, dtype=float)
        i, s = self._piece(t)
        c = self.coefs[:, i]
        return (((c[0] * s + c[1]) * s + c[2]) * s + c[3]) * s + c[4]

    def omega(self, t) -> np.ndarray:
        """Rotor speed omega = phi_D'(t).

        Parameters
        ----------
        t : float or array_like
            Time, s.

        Returns
        -------
        numpy.ndarray
            omega in rad/s, shaped like ``t``.

        Examples
        --------
        >>> float(SpeedProfile.constant(1.0).omega(3.0)) == 2 * 3.141592653589793
        True
        """
        t = np.asarray(t, dtype=float)
        i, s = self._piece(t)
        c = self.coefs[:, i]
        return ((4 * c[0] * s + 3 * c[1]) * s + 2 * c[2]) * s + c[3]

    def alpha(self, t) -> np.ndarray:
        """Angular acceleration alpha = phi_D''(t).

        Parameters
        ----------
        t : float or array_like
            Time, s.

        Returns
        -------
        numpy.ndarray
            alpha in rad/s^2, shaped like ``t``.

        Examples
        --------
        >>> float(SpeedProfile.constant(100.0).alpha(1.0))
        0.0
        """
        t = np.asarray(t, dtype=float)
        i, s = self._piece(t)
        c = self.coefs[:, i]
        return (12 * c[0] * s + 6 * c[1]) * s + 2 * c[2]

    def f_hz(self, t) -> np.ndarray:
        """Rotor speed f_D(t) = omega / (2 pi).

        Parameters
        ----------
        t : float or array_like
            Time, s.

        Returns
        -------
        numpy.ndarray
            f_D in Hz, shaped like ``t``.

        Examples
        --------
        >>> SpeedProfile.ramp(10.0, 20.0).f_hz([0.0, 70.0]).round(9).tolist()  # eq. (19)
        [10.0, 1410.0]
        """
        return self.omega(t) / TWO_PI

    def check(self, t_end: float, n: int = 2001) -> None:
        """Refuse a profile whose speed is negative or non-finite on [0, t_end].

        Parameters
        ----------
        t_end : float
            End of the run, s.
        n : int, optional
            Number of points checked (default 2001).

        Raises
        ------
        ParameterError
            Naming the first negative speed, or saying that one is not finite.

        Examples
        --------
        >>> SpeedProfile.ramp(100.0, -20.0).check(5.0)  # reaches 0 Hz at 5 s: accepted
        >>> SpeedProfile.ramp(100.0, -20.0).check(10.0)  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        liquidrotor.errors.ParameterError: ramp ...: the speed must be >= 0 Hz, got -0.09... Hz
        """
        ts = np.linspace(0.0, t_end, n)
        _check_speeds(self.description, self.f_hz(ts))

    def as_ppoly(self) -> PPoly:
        """The angle as a scipy PPoly (for plotting and checks).

        Returns
        -------
        scipy.interpolate.PPoly
            phi_D(t) in rad; its last piece extends to infinity.

        Examples
        --------
        >>> pp = SpeedProfile.ramp(10.0, 20.0).as_ppoly()
        >>> float(pp(1.0)) == float(SpeedProfile.ramp(10.0, 20.0).phi(1.0))
        True
        """
        return PPoly(self.coefs, np.append(self.breaks, np.inf))
