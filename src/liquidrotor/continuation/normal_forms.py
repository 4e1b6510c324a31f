"""Normal-form coefficients of codimension-one bifurcations (criticality).

For a fixed point x0 of a map P (the stroboscopic map of a forced periodic orbit, or the
Poincare map of a cycle) with A = DP(x0), B = D^2 P(x0), C = D^3 P(x0), the critical normal forms
and their coefficients are (Kuznetsov 2013, *Elements of applied bifurcation theory*, 3rd ed.,
sec. 4.4-4.7 and 5.4; Kuznetsov and Meijer 2005, SIAM J. Sci. Comput. 26, 1932-1954; the same
formulas MATCONT/MatContM evaluate):

* fold (multiplier +1), A q = q, A^T p = p, p^T q = 1, |q| = 1::

      a = 1/2 p^T B(q, q)                      map  w -> w + a w^2 + ...

* flip / period doubling (multiplier -1), A q = -q, A^T p = -p, p^T q = 1, |q| = 1::

      c = 1/6 p^T [C(q,q,q) + 3 B(q, (I - A)^-1 B(q,q))]   map  w -> -w + c w^3 + ...

  c > 0: supercritical (a stable period-2 orbit is born where the fixed point loses
  stability), c < 0: subcritical.

* Neimark-Sacker (multipliers exp(+-i theta)), A q = e^{i theta} q, A^H p = e^{-i theta} p,
  p^H q = 1, |q| = 1::

      d = 1/2 Re{ e^{-i theta} p^H [C(q,q,qb) + 2 B(q, (I - A)^-1 B(q,qb))
                                    + B(qb, (e^{2 i theta} I - A)^-1 B(q,q))] }

  the modulus map |w| -> |w| (1 + beta + d |w|^2); d < 0: supercritical (a stable invariant
  curve of radius sqrt(-beta/d) in w, beta = |mu| - 1), d > 0: subcritical.

For an equilibrium of an ODE z' = f(z) with A = Df, the first Lyapunov coefficient of the Hopf
point (A q = i omega q, A^H p = -i omega p, p^H q = 1, |q| = 1; Kuznetsov 2013, eq. (3.20))::

    l1 = 1/(2 omega) Re{ p^H [C(q,q,qb) - 2 B(q, A^-1 B(q,qb))
                              + B(qb, (2 i omega I - A)^-1 B(q,q))] }

l1 < 0: supercritical (a stable cycle of amplitude ~ sqrt(-alpha/l1) where alpha = Re lambda),
l1 > 0: subcritical.

Higher derivatives. Only A is analytic (the exact monodromy of the discrete map, or the
analytic Jacobian of f); B and C are central differences of A along the critical directions,
which is all the formulas need because every B has q or qb as an argument and
C(q, q, qb) = (D_a^2 A + D_b^2 A) q with a = Re q, b = Im q:

    B(u, v) = (D_v A) u,  D_v A = (A(x0 + h v) - A(x0 - h v)) / (2 h),
    D_v^2 A = (A(x0 + h v) - 2 A(x0) + A(x0 - h v)) / h^2,

four evaluations of A (two for a real q). The truncation error is O(h^2); the coefficient is
computed at h and 2 h and their difference (Richardson: the error of the h value is about a
third of it) is reported as ``error``. A point is "degenerate" when |coefficient| does not exceed
three times that error.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg

__all__ = [
    "Derivatives",
    "NormalForm",
    "eigen_triplet",
    "flip_coefficient",
    "fold_coefficient",
    "hopf_coefficient",
    "neimark_sacker_coefficient",
    "normal_form",
]

#: Default relative step of the central differences of A (h = STEP * max(1, |x0|)).
STEP = 1e-4


@dataclass(frozen=True)
class NormalForm:
    """A normal-form coefficient with its meaning.

    Attributes
    ----------
    name : str
        "a" (fold), "c" (flip), "d" (Neimark-Sacker), "l1" (Hopf).
    coefficient : float
        The coefficient's value (its sign decides the criticality, see ``definition``).
    error : float
        Estimated absolute error (difference of the values at steps h and 2 h).
    criticality : str
        "supercritical" | "subcritical" | "degenerate" (a fold: "nondegenerate" | "degenerate").
    definition : str
        The normal form the coefficient belongs to and the normalisation of q.
    """

    name: str
    coefficient: float
    error: float
    criticality: str
    definition: str


class Derivatives:
    """Directional derivatives of a matrix function A(x) at x0 by central differences.

    Parameters
    ----------
    jacobian : callable
        x -> A(x) (n x n), e.g. the monodromy of the map at a perturbed state.
    x0 : numpy.ndarray
        The point of the derivatives.
    A0 : numpy.ndarray, optional
        A(x0) when the caller has it.
    h : float, optional
        Step (default ``STEP * max(1, |x0|_inf)``).
    """

    def __init__(self, jacobian: Callable, x0, A0=None, h: float | None = None) -> None:
        self.jacobian = jacobian
        self.x0 = np.asarray(x0, dtype=float)
        self.A0 = jacobian(self.x0) if A0 is None else np.asarray(A0)
        self.h = float(h) if h is not None else STEP * max(1.0, float(np.abs(self.x0).max()))
        self.evaluations = 0
        self._pairs: dict = {}

    def _pair(self, v: np.ndarray):
        key = v.tobytes()
        if key not in self._pairs:
            self._pairs[key] = (self.jacobian(self.x0 + self.h * v),
                                self.jacobian(self.x0 - self.h * v))  # fmt: skip
            self.evaluations += 2
        return self._pairs[key]

    def first(self, v: np.ndarray) -> np.ndarray:
        """D_v A for a real or complex direction v (complex: linear in Re v, Im v).

        Parameters
        ----------
        v : numpy.ndarray
            Direction (real or complex).

        Returns
        -------
        numpy.ndarray
            (A(x0 + h v) - A(x0 - h v)) / (2 h), n x n.

        Examples
        --------
        >>> import numpy as np
        >>> d = Derivatives(lambda x: np.diag(x**2), np.array([1.0, 2.0]))
        >>> np.round(d.first(np.array([1.0, 0.0])), 8).tolist()  # d/dx0 of diag(x0^2, x1^2)
        [[2.0, 0.0], [0.0, 0.0]]
        """
        v = np.asarray(v)
        if np.iscomplexobj(v):
            return self.first(v.real) + 1j * self.first(v.imag)
        Ap, Am = self._pair(v)
        return (Ap - Am) / (2.0 * self.h)

    def second(self, v: np.ndarray) -> np.ndarray:
        """D_v^2 A for a real direction v.

        Parameters
        ----------
        v : numpy.ndarray
            Real direction.

        Returns
        -------
        numpy.ndarray
            (A(x0 + h v) - 2 A(x0) + A(x0 - h v)) / h^2, n x n.

        Examples
        --------
        >>> import numpy as np
        >>> d = Derivatives(lambda x: np.diag(x**2), np.array([1.0, 2.0]))
        >>> np.round(d.second(np.array([0.0, 1.0])), 6).tolist()
        [[0.0, 0.0], [0.0, 2.0]]
        """
        Ap, Am = self._pair(np.asarray(v, dtype=float))
        return (Ap - 2.0 * self.A0 + Am) / self.h**2

    def with_step(self, h: float) -> Derivatives:
        """The same derivatives with another step (for the error estimate at 2 h).

        Parameters
        ----------
        h : float
            The new step.

        Returns
        -------
        Derivatives
        """
        return Derivatives(self.jacobian, self.x0, self.A0, h)


def eigen_triplet(A: np.ndarray, target: complex):
    """(mu, q, p): the eigenvalue of A nearest ``target``, right vector q (|q| = 1) and the
    adjoint vector p with A^H p = conj(mu) p and p^H q = 1."""
    w, vl, vr = scipy.linalg.eig(A, left=True, right=True)
    k = int(np.argmin(np.abs(w - target)))
    mu = complex(w[k])
    q = vr[:, k] / np.linalg.norm(vr[:, k])
    p = vl[:, k]  # vl^H A = mu vl^H, i.e. A^H vl = conj(mu) vl
    p = p / np.conj(np.vdot(p, q))  # p^H q = 1
    if abs(mu.imag) < 1e-12 * max(1.0, abs(mu)):
        q, p = _real_pair(q, p)
        mu = complex(mu.real)
    return mu, q, p


def _real_pair(q, p):
    """Real vectors for a real eigenvalue (remove the arbitrary complex phase)."""
    k = int(np.argmax(np.abs(q)))
    ph = q[k] / abs(q[k])
    q = (q / ph).real
    q /= np.linalg.norm(q)
    p = (p * np.conj(ph)).real
    p /= float(p @ q)
    return q, p


def fold_coefficient(d: Derivatives, q, p) -> float:
    """a = 1/2 p^T B(q, q) of the fold of a map (real q, p)."""
    return 0.5 * float(p @ (d.first(q) @ q))


def flip_coefficient(d: Derivatives, q, p) -> float:
    """c = 1/6 p^T [C(q,q,q) + 3 B(q, (I - A)^-1 B(q,q))] of the flip of a map."""
    A = d.A0
    n = A.shape[0]
    Dq = d.first(q)
    bqq = Dq @ q
    h2 = np.linalg.solve(np.eye(n) - A, bqq)
    cqqq = d.second(q) @ q
    return float(p @ (cqqq + 3.0 * (Dq @ h2))) / 6.0


def _cubic_terms(d: Derivatives, q):
    """C(q,q,qb), B(q, .) as D_q A and B(qb, .) as D_qb A."""
    a, b = q.real, q.imag
    Dq = d.first(a) + 1j * d.first(b)
    Dqb = np.conj(Dq)
    cqqqb = (d.second(a) + d.second(b)) @ q
    return cqqqb, Dq, Dqb


def neimark_sacker_coefficient(d: Derivatives, mu: complex, q, p) -> float:
    """d = 1/2 Re{e^{-i theta} p^H [...]} of the Neimark-Sacker point of a map (|mu| = 1)."""
    A = d.A0
    n = A.shape[0]
    I = np.eye(n)
    cqqqb, Dq, Dqb = _cubic_terms(d, q)
    h11 = np.linalg.solve(I - A, (Dq @ np.conj(q)).real)
    h20 = np.linalg.solve(mu * mu * I - A, Dq @ q)
    g = np.vdot(p, cqqqb + 2.0 * (Dq @ h11) + Dqb @ h20)
    return 0.5 * float((np.conj(mu) / abs(mu) * g).real)


def hopf_coefficient(d: Derivatives, omega: float, q, p) -> float:
    """First Lyapunov coefficient l1 of an ODE's Hopf point (A q = i omega q)."""
    A = d.A0
    n = A.shape[0]
    cqqqb, Dq, Dqb = _cubic_terms(d, q)
    h11 = np.linalg.solve(A, (Dq @ np.conj(q)).real)
    h20 = np.linalg.solve(2j * omega * np.eye(n) - A, Dq @ q)
    g = np.vdot(p, cqqqb - 2.0 * (Dq @ h11) + Dqb @ h20)
    return float(g.real) / (2.0 * omega)


DEFINITIONS = {
    "a": "fold of the period map, w -> w + a w^2 (|q| = 1, p^T q = 1)",
    "c": "flip of the period map, w -> -w + c w^3 (|q| = 1, p^T q = 1); c > 0 supercritical",
    "d": "Neimark-Sacker of the period map, |w| -> |w| (1 + beta + d |w|^2) (|q| = 1, "
    "p^H q = 1); d < 0 supercritical",
    "l1": "first Lyapunov coefficient of the Hopf point, r' = r (alpha + l1 r^2) in the "
    "amplitude of q (|q| = 1, p^H q = 1); l1 < 0 supercritical",
}


def normal_form(name: str, value: Callable[[Derivatives], float], d: Derivatives) -> NormalForm:
    """Evaluate a coefficient at steps h and 2 h; error estimate and criticality from both."""
    c1 = value(d)
    c2 = value(d.with_step(2.0 * d.h))
    err = abs(c1 - c2)
    if not np.isfinite(c1):
        crit = "degenerate"
    elif abs(c1) <= 3.0 * err:
        crit = "degenerate"
    elif name == "a":
        crit = "nondegenerate"
    else:
        supercritical = c1 > 0 if name == "c" else c1 < 0
        crit = "supercritical" if supercritical else "subcritical"
    return NormalForm(name, float(c1), float(err), crit, DEFINITIONS[name])
