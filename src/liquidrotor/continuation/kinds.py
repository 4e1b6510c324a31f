"""Detectable events along a continued curve; the bifurcation kinds of a periodic orbit.

An :class:`Event` is one object: a scalar test function of the curve's points (detected by its
sign changes), optionally a better-scaled local function for the location, the classification
of a located zero, how many unstable multipliers it explains (the detection refines a step when
the number of multipliers outside the unit circle changes by more than the events found explain)
and whether it is located at all or only marked. A :class:`MultiplierKind` is a bifurcation of
the fixed point of a map (the periodic orbit's period map, Kuznetsov 2013, ch. 10) and adds its
codimension-two defining condition (for the minimally augmented curves of :mod:`.codim2`) and
its normal form (criticality, :mod:`.normal_forms`).

The built-in kinds (the point's ``monodromy`` M is the Jacobian of the period map, mu_i its
multipliers, which every point carries):

    LP (fold, multiplier +1):           psi = sgn(det(M - I))           min_i |mu_i - 1|
    PD (period doubling, -1):           psi = sgn(det(M + I))           min_i |mu_i + 1|
    NS (Neimark-Sacker, complex pair):  psi = sgn(det(M (.) M - I))     min_{i<j} |mu_i mu_j - 1|

The signs are those of the classical determinants (det(M - I) = prod (mu_i - 1), and the
bialternate product M (.) M has the eigenvalues mu_i mu_j, i < j), so the zeros and sign changes
are the same; the modulus is the distance of the critical multiplier (pair product) from its
target instead of the product of all such distances. The test is continuous (its sign flips
only where its modulus is zero), equal to +-(mu_c - 1) near a simple zero (linear in the
arclength, so the regula falsi of the location converges as before), of order one elsewhere,
and it costs O(n) (LP, PD) and O(n^2) (NS) operations on the multipliers, against O(n^3) for
det(M - I) and O(n^6) for the n(n-1)/2-dimensional bialternate product (7.8 s per point at 80
states). The product of n distances underflows for large n (det(M - I) ~ 2e-15 at 320 states),
the minimum does not. See ``docs/decisions.md`` and ``bench/bench_test_functions.py``.

psi_NS also vanishes at neutral saddles (a real pair with mu_1 mu_2 = 1); these are told apart
by the multipliers at the zero and reported as "neutral_saddle", not as NS points. MATCONT's
cycle test functions have the same zeros and label such a zero "NS" (:attr:`Event.matcont`).

A new kind is one subclass (see ``tests/test_continuation.py``, "the leading multiplier crosses
a given radius"): pass it in ``ContinuationOptions(detect=(..., MyKind()))``.
"""

from __future__ import annotations

import abc
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .normal_forms import (
    Derivatives,
    NormalForm,
    eigen_triplet,
    flip_coefficient,
    fold_coefficient,
    neimark_sacker_coefficient,
    normal_form,
)
from .shooting import ShootingError

__all__ = [
    "KINDS",
    "LP",
    "NS",
    "PD",
    "Classified",
    "Condition",
    "Event",
    "Fold",
    "Level",
    "MultiplierKind",
    "NeimarkSacker",
    "PeriodDoubling",
    "bialternate",
    "critical_pair",
    "multipliers_of",
    "resolve",
    "signed_distance",
    "unstable_count",
]


def bialternate(A: np.ndarray) -> np.ndarray:
    """Bialternate product A (.) A (dimension n(n-1)/2), rows/columns (p, q) with p > q.

    (A (.) A)_{(p,q),(r,s)} = a_pr a_qs - a_ps a_qr; its eigenvalues are mu_i mu_j, i < j
    (the NS test function det(A (.) A - I) vanishes at a pair mu_1 mu_2 = 1).

    Parameters
    ----------
    A : numpy.ndarray
        Square matrix, n x n.

    Returns
    -------
    numpy.ndarray
        n(n-1)/2 square.

    Examples
    --------
    >>> import numpy as np
    >>> sorted(np.linalg.eigvals(bialternate(np.diag([1.0, 2.0, 3.0]))).real.tolist())
    [2.0, 3.0, 6.0]
    """
    n = A.shape[0]
    p, q = np.tril_indices(n, -1)
    return A[np.ix_(p, p)] * A[np.ix_(q, q)] - A[np.ix_(p, q)] * A[np.ix_(q, p)]


def multipliers_of(point) -> np.ndarray:
    """The multipliers of a point: its ``multipliers``, else the eigenvalues of its monodromy.

    Parameters
    ----------
    point : object
        A point with ``multipliers`` or ``monodromy``.

    Returns
    -------
    numpy.ndarray
        Complex multipliers (conjugate pairs exact for a real monodromy).

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> multipliers_of(SimpleNamespace(monodromy=np.diag([0.5, 2.0]))).real.tolist()
    [0.5, 2.0]
    """
    mu = getattr(point, "multipliers", None)
    if mu is None:
        mu = np.linalg.eigvals(point.monodromy)
    return np.asarray(mu, dtype=complex)


def signed_distance(f: np.ndarray) -> float:
    """sgn(prod f) min |f| for factors f that come in conjugate pairs (a real product).

    The scaled test function of :mod:`.kinds`: the sign of the determinant whose factors are
    ``f`` and the smallest factor's modulus. It is continuous wherever the factors are (the
    sign flips only when a factor passes zero, where the minimum is zero) and cannot under- or
    overflow.

    Parameters
    ----------
    f : numpy.ndarray
        Complex factors, e.g. mu_i - 1; complex ones in conjugate pairs.

    Returns
    -------
    float
        0.0 when a factor vanishes; 1.0 for no factors (an empty determinant).

    Examples
    --------
    >>> mu = np.array([0.5, 0.9 + 0.3j, 0.9 - 0.3j])
    >>> round(signed_distance(mu - 1.0), 12), float(np.sign(np.prod(mu - 1.0).real))
    (-0.316227766017, -1.0)
    """
    f = np.asarray(f, dtype=complex).ravel()
    if f.size == 0:
        return 1.0
    a = np.abs(f)
    least = float(a.min())
    if least == 0.0:
        return 0.0
    # the sign of the product from its phases (real factors count by their sign, a
    # conjugate pair contributes |f|^2 > 0); a product of unit numbers cannot underflow
    real = np.abs(f.imag) <= 1e-300
    negative = int(np.count_nonzero(f.real[real] < 0.0))
    cpx = f[~real]
    phase = np.prod(cpx / a[~real]) if cpx.size else 1.0 + 0.0j
    sign = (-1.0) ** negative * (1.0 if phase.real >= 0.0 else -1.0)
    return sign * least


def critical_pair(mu: np.ndarray) -> complex | None:
    """The complex multiplier (Im > 0) closest to the unit circle."""
    c = mu[mu.imag > 1e-9]
    if c.size == 0:
        return None
    return complex(c[np.argmin(np.abs(np.abs(c) - 1.0))])


@dataclass(frozen=True)
class Classified:
    """What a located zero of a test function is.

    Attributes
    ----------
    label : str
        The readable kind ("NS", "neutral_saddle", ...).
    bifurcation : bool
        Whether it counts among a branch's bifurcations.
    angle : float or None
        arg(mu) of a critical complex pair, rad.
    """

    label: str
    bifurcation: bool = True
    angle: float | None = None


@dataclass(frozen=True)
class Condition:
    """A codim-2 defining function g(M) = 0 with its derivative dg = Re(c w^H dM v).

    Attributes
    ----------
    g : float
        The defining function's value at M.
    c : complex
        Factor of its derivative.
    w, v : numpy.ndarray
        Left and right vectors of its derivative.
    angle : float or None
        arg(mu) of the critical pair (NS), else None.
    """

    g: float
    c: complex
    w: np.ndarray
    v: np.ndarray
    angle: float | None = None


class Event(abc.ABC):
    """A detectable event: a scalar test function of the points of a curve.

    Subclasses set ``name`` and implement :meth:`test`; the other methods have defaults.
    """

    name: str = "event"
    #: Locate the zero (True) or mark the first point past it (False, cheap).
    locate: bool = True
    #: What MATCONT labels this event (its cycle test functions), "" when it has no label.
    matcont: str = ""
    #: Matplotlib marker of the located points in figures.
    marker: str = "x"
    #: The curve ends at this event (e.g. where it reaches a wall).
    terminal: bool = False
    #: Arclength tolerance of its location (None: the options' ``locate_tol``).
    locate_tol: float | None = None

    @abc.abstractmethod
    def test(self, point) -> float:
        """The test function: its sign changes between consecutive points mark the event.

        Parameters
        ----------
        point : object
            A point of the curve (e.g. a :class:`~liquidrotor.continuation.BranchPoint`).

        Returns
        -------
        float
        """

    def locator(self, a, b) -> Callable:
        """The function whose zero between points a and b is located (default :meth:`test`).

        Parameters
        ----------
        a, b : object
            The consecutive points that bracket the event.

        Returns
        -------
        callable
            point -> float.
        """
        return self.test

    def classify(self, point) -> Classified:
        """What the located point is (default: this event's ``name``, a bifurcation).

        Parameters
        ----------
        point : object
            The located point.

        Returns
        -------
        Classified
        """
        return Classified(self.name)

    def explains(self, label: str) -> int:
        """Multipliers that cross the unit circle at an event classified as ``label``.

        Parameters
        ----------
        label : str
            A :attr:`Classified.label`.

        Returns
        -------
        int
            0 by default (LP and PD: 1, NS: 2).
        """
        return 0

    def __repr__(self) -> str:
        return f"{type(self).__name__}()"


class MultiplierKind(Event):
    """A codim-1 bifurcation of the fixed point of a map, seen in the multipliers of M."""

    #: The normal-form coefficient's name ("a", "c", "d"), None when there is none.
    coefficient: str | None = None
    #: Strong resonances 1:k marked along its codim-2 curve (NS: 1:3 and 1:4).
    resonances: tuple[int, ...] = ()

    def condition(self, M: np.ndarray) -> Condition:
        """The codim-2 defining condition at M (minimally augmented system).

        Parameters
        ----------
        M : numpy.ndarray
            The monodromy (period-map Jacobian).

        Returns
        -------
        Condition

        Raises
        ------
        TypeError
            For a kind without a codim-2 condition (it defines no two-parameter curve).
        """
        raise TypeError(f"{self.name} has no codim-2 condition: no two-parameter curve")

    def normal_form(self, derivatives: Derivatives) -> NormalForm | None:
        """The critical normal form at the located point (derivatives of the map there).

        Parameters
        ----------
        derivatives : Derivatives
            Directional derivatives of the monodromy at the located point.

        Returns
        -------
        NormalForm or None
            None for a kind without a normal form.
        """
        return None


def _real_condition(M: np.ndarray, target: float) -> Condition:
    w, vl, vr = scipy.linalg.eig(M, left=True, right=True)
    real = np.flatnonzero(np.abs(w.imag) <= 1e-9)
    if real.size == 0:
        raise ShootingError(f"no real multiplier left for the condition mu = {target:+g}")
    k = int(real[np.argmin(np.abs(w[real].real - target))])
    v = vr[:, k].real
    u = vl[:, k].real
    return Condition(float(w[k].real - target), 1.0 / float(u @ v), u, v)


class Fold(MultiplierKind):
    """Fold (limit point) of the periodic orbit: a multiplier passes +1."""

    name = "LP"
    matcont = "LPC"
    marker = "^"
    coefficient = "a"

    def test(self, point) -> float:
        return signed_distance(multipliers_of(point) - 1.0)

    def explains(self, label: str) -> int:
        return 1

    def condition(self, M):
        return _real_condition(M, 1.0)

    def normal_form(self, derivatives):
        _, q, p = eigen_triplet(derivatives.A0, 1.0)
        return normal_form("a", lambda d: fold_coefficient(d, q, p), derivatives)


class PeriodDoubling(MultiplierKind):
    """Period doubling (flip): a multiplier passes -1."""

    name = "PD"
    matcont = "PD"
    marker = "s"
    coefficient = "c"

    def test(self, point) -> float:
        return signed_distance(multipliers_of(point) + 1.0)

    def explains(self, label: str) -> int:
        return 1

    def condition(self, M):
        return _real_condition(M, -1.0)

    def normal_form(self, derivatives):
        _, q, p = eigen_triplet(derivatives.A0, -1.0)
        return normal_form("c", lambda d: flip_coefficient(d, q, p), derivatives)


class NeimarkSacker(MultiplierKind):
    """Neimark-Sacker (torus) bifurcation: a complex pair crosses the unit circle."""

    name = "NS"
    matcont = "NS"
    marker = "o"
    coefficient = "d"
    resonances = (3, 4)

    def test(self, point) -> float:
        mu = multipliers_of(point)
        i, j = np.triu_indices(mu.size, 1)
        return signed_distance(mu[i] * mu[j] - 1.0)

    def classify(self, point) -> Classified:
        """NS (complex pair on the unit circle) or neutral saddle (real pair with product 1)."""
        mu = point.multipliers
        c = critical_pair(mu)
        err_c = abs(abs(c) - 1.0) if c is not None else np.inf
        real = np.sort(mu[np.abs(mu.imag) <= 1e-9].real)
        err_r = np.inf
        for i in range(real.size):
            for j in range(i + 1, real.size):
                err_r = min(err_r, abs(real[i] * real[j] - 1.0))
        if err_c <= err_r:
            return Classified("NS", True, float(np.angle(c)))
        return Classified("neutral_saddle", False)

    def explains(self, label: str) -> int:
        return 2 if label == "NS" else 0

    def condition(self, M):
        w, vl, vr = scipy.linalg.eig(M, left=True, right=True)
        cpx = np.flatnonzero(w.imag > 1e-9)
        if cpx.size == 0:
            raise ShootingError("no complex multiplier pair left: the NS curve ended (1:1 or 1:2)")
        k = int(cpx[np.argmin(np.abs(np.abs(w[cpx]) - 1.0))])
        mu = complex(w[k])
        v, u = vr[:, k], vl[:, k]
        # d|mu|^2 = 2 Re(conj(mu) dmu), dmu = u^H dM v / (u^H v)
        c = 2.0 * np.conj(mu) / np.vdot(u, v)
        return Condition(abs(mu) ** 2 - 1.0, complex(c), u, v, float(np.angle(mu)))

    def normal_form(self, derivatives):
        A = derivatives.A0
        c = critical_pair(np.linalg.eigvals(A))
        if c is None:
            return None
        mu, q, p = eigen_triplet(A, c)
        return normal_form("d", lambda d: neimark_sacker_coefficient(d, mu, q, p), derivatives)


class Level(Event):
    """A scalar attribute of the points reaches a value (e.g. max_eps = 0.99: the wall).

    Parameters
    ----------
    attribute : str
        Name of a float attribute of the points.
    value : float
    terminal : bool
        End the curve there.
    label : str, optional
        The name reported (default "<attribute> = <value>").
    """

    marker = "*"

    def __init__(self, attribute: str, value: float, terminal: bool = False, label=None) -> None:
        self.attribute, self.value, self.terminal = attribute, float(value), bool(terminal)
        self.name = label or f"{attribute} = {value:g}"

    def test(self, point) -> float:
        return float(getattr(point, self.attribute)) - self.value

    def __repr__(self) -> str:
        return f"Level({self.attribute!r}, {self.value!r}, terminal={self.terminal})"


LP, PD, NS = Fold(), PeriodDoubling(), NeimarkSacker()
#: The built-in kinds by name.
KINDS = {"LP": LP, "PD": PD, "NS": NS}


def resolve(detect) -> tuple[Event, ...]:
    """Events from names ("LP", "PD", "NS") or :class:`Event` objects."""
    out = []
    for item in detect:
        if isinstance(item, Event):
            out.append(item)
        elif item in KINDS:
            out.append(KINDS[item])
        else:
            raise ValueError(f"unknown kind {item!r}: use {sorted(KINDS)} or an Event object")
    return tuple(out)


def unstable_count(multipliers: np.ndarray) -> int:
    """Multipliers strictly outside the unit circle."""
    return int(np.sum(np.abs(multipliers) > 1.0))
