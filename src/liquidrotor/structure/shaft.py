r"""Shaft elements: Timoshenko beams with shear, rotary inertia and gyroscopic terms.

Axes and degrees of freedom
---------------------------
z runs along the shaft, x points down (gravity +x), y completes a right-handed frame, and the
rotor spins about +z, i.e. from x towards y. Each node has four lateral degrees of freedom
``(x, y, theta_x, theta_y)``: two displacements (m) and two small rotations about the x and y
axes (rad). A rotation theta_y about y turns z towards x, so the slope in the x-z plane is
dx/dz = theta_y, while the slope in the y-z plane is dy/dz = -theta_x. (ROSS's frame has y up:
x_ours = -y_ROSS, y_ours = x_ROSS, theta_x,ours = -beta_ROSS, theta_y,ours = alpha_ROSS.)

The beam
--------
In each plane the element is the two-node Timoshenko beam of Nelson (1980) and Friswell, Penny,
Garvey and Lees, *Dynamics of Rotating Machines* (2010), sec. 5.4: a cubic displacement w and a
quadratic rotation psi (psi = dw/dz - gamma, gamma the constant shear strain), interpolated so
that the element is exact for a statically loaded uniform beam. With xi = s / L,

.. math::

    w = \frac{1}{1+\phi}\Big[(1+\phi-\phi\xi-3\xi^2+2\xi^3) w_1
        + L\big((1+\tfrac{\phi}{2})\xi-(2+\tfrac{\phi}{2})\xi^2+\xi^3\big)\psi_1
        + (\phi\xi+3\xi^2-2\xi^3) w_2
        + L\big(-\tfrac{\phi}{2}\xi-(1-\tfrac{\phi}{2})\xi^2+\xi^3\big)\psi_2\Big],

    \psi = \frac{1}{1+\phi}\Big[\tfrac{6}{L}(\xi^2-\xi) w_1 + (1+\phi-(4+\phi)\xi+3\xi^2)\psi_1
        + \tfrac{6}{L}(\xi-\xi^2) w_2 + ((\phi-2)\xi+3\xi^2)\psi_2\Big],

with phi = 12 E I / (kappa G A L^2) (phi = 0: Euler-Bernoulli). The matrices are the integrals

.. math::

    M = \int_0^L \rho A (N_x^T N_x + N_y^T N_y) + \rho I (P_x^T P_x + P_y^T P_y)\,dz,\qquad
    K = \int_0^L E I (P_x'^T P_x' + P_y'^T P_y') + \kappa G A (\Gamma_x^T \Gamma_x +
        \Gamma_y^T \Gamma_y)\,dz,

    G = \int_0^L 2\rho I\,(\Theta_x^T \Theta_y - \Theta_y^T \Theta_x)\,dz,

N the displacement rows, P the slope rows, Gamma = N' - P the shear strain, and
Theta_x = -P_y, Theta_y = P_x the rotation rows. For a uniform section they reproduce the
closed-form matrices of Friswell et al., eqs. (5.48)-(5.50) (tested); a conical section
(diameters linear along the element) is integrated with its varying A(z) and I(z) and phi of
the mid-section, as ROSS does (8-point Gauss-Legendre: exact for these polynomials). The
gyroscopic term comes from the spin of each slice (polar inertia 2 rho I per length): the
equations of motion read M q'' + (C + Omega G) q' + K q = f, and the forward whirl of a disk
on its own rises with Omega (its angular momentum I_p Omega stiffens it).

Shear coefficient
-----------------
kappa of a hollow circular section of diameter ratio r = d_in / d_out, m = (1 + r^2)^2:
Cowper (1966) kappa = 6 m (1 + nu) / (m (7 + 6 nu) + r^2 (20 + 12 nu)); Hutchinson (2001)
kappa = 6 m (1 + nu)^2 / (m (7 + 12 nu + 4 nu^2) + 4 r^2 (5 + 6 nu + 2 nu^2)) (solid: 6 (1 + nu)^2 /
(7 + 12 nu + 4 nu^2)). Cowper is the default, as in ROSS, and reproduces Friswell et al.'s
examples to their printed digits. (ROSS 2.x's "hutchinson" has (1 + nu) where Hutchinson has
(1 + nu)^2: a ROSS model read with that option should keep ROSS's value.)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from ..errors import ParameterError
from ._checks import name, number
from .material import STEEL, Material

__all__ = ["SHEAR_COEFFICIENTS", "ShaftElement", "shear_coefficient"]

#: The shear coefficient formulas of a hollow circular section.
SHEAR_COEFFICIENTS = ("cowper", "hutchinson")

#: Degrees of freedom of one element: (x, y, theta_x, theta_y) at the left, then the right node.
#: Plane x-z: (w, psi) = (x, theta_y); plane y-z: (w, psi) = (y, -theta_x).
_PLANE_X = (np.array([0, 3, 4, 7]), np.array([1.0, 1.0, 1.0, 1.0]))
_PLANE_Y = (np.array([1, 2, 5, 6]), np.array([1.0, -1.0, 1.0, -1.0]))


def shear_coefficient(d_in: float, d_out: float, nu: float, method: str = "cowper") -> float:
    """Timoshenko shear coefficient kappa of a hollow circular section.

    Parameters
    ----------
    d_in, d_out : float
        Inner and outer diameter, m (0 <= d_in < d_out).
    nu : float
        Poisson's ratio.
    method : {"cowper", "hutchinson"}
        Cowper (1966) or Hutchinson (2001); see the module's docstring.

    Returns
    -------
    float
        kappa (a solid section of nu = 0.3: 0.886 by Cowper, 0.925 by Hutchinson).

    Raises
    ------
    ParameterError
        For an unknown method.

    Examples
    --------
    >>> round(shear_coefficient(0.0, 0.05, 0.3), 4)
    0.8864
    >>> round(shear_coefficient(0.0, 0.05, 0.3, "hutchinson"), 4)
    0.9252
    """
    r2 = (d_in / d_out) ** 2
    m = (1.0 + r2) ** 2
    if method == "cowper":
        return 6.0 * m * (1.0 + nu) / (m * (7.0 + 6.0 * nu) + r2 * (20.0 + 12.0 * nu))
    if method == "hutchinson":
        return 6.0 * m * (1.0 + nu) ** 2 / (
            m * (7.0 + 12.0 * nu + 4.0 * nu**2) + 4.0 * r2 * (5.0 + 6.0 * nu + 2.0 * nu**2)
        )
    raise ParameterError(f"shear coefficient method must be one of {SHEAR_COEFFICIENTS}, "
                         f"got {method!r}")  # fmt: skip


@cache
def _gauss(n: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre points and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(n)
    return (x + 1.0) / 2.0, w / 2.0


def _plane_rows(xi: np.ndarray, L: float, phi: float):
    """Rows (points x 4) of w, psi, dpsi/dz and the shear strain dw/dz - psi of one plane."""
    q = 1.0 / (1.0 + phi)
    one = np.ones_like(xi)
    x2, x3 = xi**2, xi**3
    N = q * np.stack([1.0 + phi - phi * xi - 3.0 * x2 + 2.0 * x3,
                      L * ((1.0 + phi / 2) * xi - (2.0 + phi / 2) * x2 + x3),
                      phi * xi + 3.0 * x2 - 2.0 * x3,
                      L * (-phi / 2 * xi - (1.0 - phi / 2) * x2 + x3)], axis=1)  # fmt: skip
    P = q * np.stack([6.0 / L * (x2 - xi), 1.0 + phi - (4.0 + phi) * xi + 3.0 * x2,
                      6.0 / L * (xi - x2), (phi - 2.0) * xi + 3.0 * x2], axis=1)  # fmt: skip
    dP = q / L * np.stack([6.0 / L * (2.0 * xi - one), -(4.0 + phi) + 6.0 * xi,
                           6.0 / L * (one - 2.0 * xi), (phi - 2.0) + 6.0 * xi], axis=1)  # fmt: skip
    shear = q * phi * np.stack([-one / L, -one / 2.0, one / L, -one / 2.0], axis=1)
    return N, P, dP, shear


def _embed(rows: np.ndarray, plane) -> np.ndarray:
    """Plane rows (points x 4) as element rows (points x 8)."""
    idx, sign = plane
    out = np.zeros((rows.shape[0], 8))
    out[:, idx] = rows * sign
    return out


@dataclass(frozen=True)
class ShaftElement:
    """A Timoshenko shaft element between two named nodes, hollow, stepped or conical.

    Parameters
    ----------
    left, right : str
        The nodes at its ends (names of :class:`~liquidrotor.structure.Node`); its length is the
        distance between their positions. Several elements on the same span are layers whose
        matrices add (a sleeve, a mass-only layer).
    d_out : float
        Outer diameter at the left end, m (> 0).
    d_in : float, optional
        Inner diameter at the left end, m (0 <= d_in < d_out; 0: solid).
    material : Material, optional
        The material (default :data:`~liquidrotor.structure.STEEL`).
    d_out_right, d_in_right : float, optional
        The diameters at the right end (default: those of the left end); different values make
        a conical element.
    shear : bool, optional
        Shear deformation (Timoshenko); False gives Euler-Bernoulli (phi = 0).
    rotary_inertia : bool, optional
        Rotary inertia of the sections in the mass matrix.
    gyroscopic : bool, optional
        The gyroscopic matrix of the spinning sections.
    shear_method : {"cowper", "hutchinson"}, optional
        The shear coefficient formula (:func:`shear_coefficient`).

    Raises
    ------
    ParameterError
        For a diameter out of range, a name that is not a string, or an unknown method.

    Examples
    --------
    >>> from liquidrotor.structure import ShaftElement
    >>> e = ShaftElement("n0", "n1", d_out=0.05)
    >>> M, K, G = e.matrices(0.25)
    >>> M.shape, round(float(M[0, 0] + M[0, 4]), 4)  # translational mass of half the element
    ((8, 8), 1.9169)
    >>> round(e.phi(0.25), 4)
    0.088
    """

    left: str
    right: str
    d_out: float
    d_in: float = 0.0
    material: Material = STEEL
    d_out_right: float | None = None
    d_in_right: float | None = None
    shear: bool = True
    rotary_inertia: bool = True
    gyroscopic: bool = True
    shear_method: str = "cowper"

    def __post_init__(self) -> None:
        owner = f"ShaftElement {self.left!r}-{self.right!r}"
        name(owner, "left", self.left)
        name(owner, "right", self.right)
        if self.left == self.right:
            raise ParameterError(f"{owner}: left and right are the same node (zero length)")
        if not isinstance(self.material, Material):
            raise ParameterError(f"{owner}: material must be a Material, got {self.material!r}")
        do = number(owner, "d_out", self.d_out, lo=0.0, strict=True, unit="m")
        di = number(owner, "d_in", self.d_in, lo=0.0, unit="m")
        dor = do if self.d_out_right is None else number(
            owner, "d_out_right", self.d_out_right, lo=0.0, strict=True, unit="m")  # fmt: skip
        dir_ = di if self.d_in_right is None else number(
            owner, "d_in_right", self.d_in_right, lo=0.0, unit="m")  # fmt: skip
        for side, a, b in (("left", di, do), ("right", dir_, dor)):
            if a >= b:
                raise ParameterError(
                    f"{owner}: the inner diameter {a:g} m must be smaller than the outer "
                    f"{b:g} m at the {side} end"
                )
        for key, v in (("d_out", do), ("d_in", di), ("d_out_right", dor), ("d_in_right", dir_)):
            object.__setattr__(self, key, v)
        for key in ("shear", "rotary_inertia", "gyroscopic"):
            if not isinstance(getattr(self, key), bool):
                raise ParameterError(f"{owner}: {key} must be True or False")
        if self.shear_method not in SHEAR_COEFFICIENTS:
            raise ParameterError(f"{owner}: shear_method must be one of {SHEAR_COEFFICIENTS}, "
                                 f"got {self.shear_method!r}")  # fmt: skip

    def _section(self, xi):
        """Area (m^2) and second moment of area (m^4) at positions xi = s / L."""
        do = self.d_out + (self.d_out_right - self.d_out) * xi
        di = self.d_in + (self.d_in_right - self.d_in) * xi
        return np.pi * (do**2 - di**2) / 4.0, np.pi * (do**4 - di**4) / 64.0

    def mass(self, length: float) -> float:
        """The element's mass, kg.

        Parameters
        ----------
        length : float
            Its length L, m.

        Returns
        -------
        float
            rho times the volume (a truncated cone's for a conical element).
        """
        xi, wt = _gauss()
        return float(self.material.rho * length * np.sum(wt * self._section(xi)[0]))

    def phi(self, length: float) -> float:
        """Shear parameter phi = 12 E I / (kappa G A L^2) of the mid-section (0 without shear).

        Parameters
        ----------
        length : float
            The element's length L, m.

        Returns
        -------
        float
        """
        if not self.shear:
            return 0.0
        A, I = self._section(np.array([0.5]))
        di, do = (self.d_in + self.d_in_right) / 2, (self.d_out + self.d_out_right) / 2
        kappa = shear_coefficient(di, do, self.material.nu, self.shear_method)
        return float(12.0 * self.material.E * I[0] / (kappa * self.material.G_s * A[0]
                                                       * length**2))  # fmt: skip

    def matrices(self, length: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Mass, stiffness and gyroscopic matrices of the element (8 x 8).

        Parameters
        ----------
        length : float
            The element's length L, m (> 0).

        Returns
        -------
        M, K, G : numpy.ndarray
            In the order (x, y, theta_x, theta_y) of the left node, then the right node; SI
            (kg, kg m, kg m^2; N/m, N, N m; G in kg m^2 per rad/s of spin, to be multiplied by
            the speed Omega). M and K are symmetric, G skew-symmetric.

        Raises
        ------
        ParameterError
            For a length that is not > 0.
        """
        L = number(f"ShaftElement {self.left!r}-{self.right!r}", "length", length, lo=0.0,
                   strict=True, unit="m")  # fmt: skip
        return _element(self, L)


def _element(e: ShaftElement, L: float):
    mat = e.material
    phi = e.phi(L)
    xi, wt = _gauss()
    A, I = e._section(xi)
    N, P, dP, gam = _plane_rows(xi, L, phi)
    Nx, Ny = _embed(N, _PLANE_X), _embed(N, _PLANE_Y)
    Px, Py = _embed(P, _PLANE_X), _embed(P, _PLANE_Y)
    dPx, dPy = _embed(dP, _PLANE_X), _embed(dP, _PLANE_Y)
    gx, gy = _embed(gam, _PLANE_X), _embed(gam, _PLANE_Y)

    def integral(w, a, b):  # int w(z) a(z)^T b(z) dz over the Gauss points
        return np.einsum("p,pi,pj->ij", w * wt * L, a, b)

    rA, rI = mat.rho * A, mat.rho * I
    M = integral(rA, Nx, Nx) + integral(rA, Ny, Ny)
    if e.rotary_inertia:
        M += integral(rI, Px, Px) + integral(rI, Py, Py)
    K = integral(mat.E * I, dPx, dPx) + integral(mat.E * I, dPy, dPy)
    if e.shear and phi > 0.0:
        kappa = shear_coefficient((e.d_in + e.d_in_right) / 2, (e.d_out + e.d_out_right) / 2,
                                  mat.nu, e.shear_method)  # fmt: skip
        kGA = kappa * mat.G_s * A
        K += integral(kGA, gx, gx) + integral(kGA, gy, gy)
    G = np.zeros((8, 8))
    if e.gyroscopic:
        tx, ty = -Py, Px  # rotations about x and y
        G = integral(2.0 * rI, tx, ty)
        G = G - G.T
    M = (M + M.T) / 2.0
    K = (K + K.T) / 2.0
    return M, K, G

