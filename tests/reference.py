"""Independent reference computations for the tests (adaptive quadrature of eq. 8)."""

from __future__ import annotations

import itertools
import math
import warnings

import numpy as np
from scipy.integrate import IntegrationWarning, quad
from scipy.optimize import brentq


def _kinks(g, extra=()):
    """Zeros of g on [0, 2 pi) found by sampling and Brent's method (not by the closed form)."""
    grid = np.linspace(0.0, 2.0 * math.pi, 257)
    vals = [g(t) for t in grid]
    pts = list(extra)
    for a, b, ga, gb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:], strict=True):
        if ga == 0.0:
            pts.append(a)
        elif ga * gb < 0.0:
            pts.append(brentq(g, a, b, xtol=1e-15))
    return sorted(p % (2 * math.pi) for p in pts)


def quad_force(x, y, u, v, w=1.0):
    """Dimensionless force integral of eq. (8) with the Guembel condition, by quadrature.

    Integrates max(Pi, 0) over the full circumference from the pressure of eq. (6) (ERRATA 2, 3):
    Pi ~ (dH/dphi + 2 dH/dtau)(zbar^2 - 1)/H^3, the zbar integral done analytically (-4/3).
    """

    def H(P):
        return 1.0 - x * math.cos(P) - y * math.sin(P)

    def dH_dphi(P):
        return x * math.sin(P) - y * math.cos(P)

    def dH_dtau(P):
        return -u * math.cos(P) - v * math.sin(P)

    def pressure(P):  # Pi integrated over zbar, divided by 3 (B/2R)^2, sign as eq. (6)
        return (-4.0 / 3.0) * (w * dH_dphi(P) + 2.0 * dH_dtau(P)) / H(P) ** 3

    def g(P):
        return w * dH_dphi(P) + 2.0 * dH_dtau(P)

    gamma = math.atan2(y, x)
    pts = _kinks(g, extra=[gamma % (2 * math.pi)])
    edges = [0.0, *pts, 2.0 * math.pi]
    fx = fy = 0.0
    for a, b in itertools.pairwise(edges):
        if b - a < 1e-14:
            continue
        mid = 0.5 * (a + b)
        if pressure(mid) <= 0.0:
            continue
        # F = -R int int p (cos, sin): with the prefactors of the text, f = -(3/4) int Pi_z
        kw = dict(epsabs=0.0, epsrel=2e-12, limit=400)
        # quad may flag round-off near its 2e-12 target; the tests assert the agreement itself
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", IntegrationWarning)
            fx += -0.75 * quad(lambda P: max(pressure(P), 0.0) * math.cos(P), a, b, **kw)[0]
            fy += -0.75 * quad(lambda P: max(pressure(P), 0.0) * math.sin(P), a, b, **kw)[0]
    return fx, fy
