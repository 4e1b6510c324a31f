"""Materials of shaft elements and disks: Young's modulus, shear modulus, density.

An isotropic linear-elastic material has two independent elastic constants; the shaft needs E
(bending) and G (shear deformation, through phi = 12 E I / (kappa G A L^2)), and Poisson's ratio
nu = E / (2 G) - 1 enters the shear coefficient kappa. Give E with either G or nu.
:data:`STEEL` is the steel of Friswell, Penny, Garvey and Lees, *Dynamics of Rotating
Machines* (2010), ch. 5: E = 211 GPa, G = 81.2 GPa, rho = 7810 kg/m^3 (also ROSS's ``steel``).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import ParameterError
from ._checks import number

__all__ = ["STEEL", "Material"]


@dataclass(frozen=True)
class Material:
    """An isotropic linear-elastic material.

    Parameters
    ----------
    name : str
        A label (shown in tables and files).
    E : float
        Young's modulus, Pa (> 0).
    rho : float
        Density, kg/m^3 (>= 0; 0 gives a massless shaft, e.g. for closed-form checks).
    G_s : float, optional
        Shear modulus, Pa (> 0). Give it or ``poisson``.
    poisson : float, optional
        Poisson's ratio (-1 < nu < 0.5). Give it or ``G_s``.

    Raises
    ------
    ParameterError
        For a value out of range, or neither or both of ``G_s`` and ``poisson``.

    Examples
    --------
    >>> from liquidrotor.structure import Material
    >>> m = Material("steel", E=211e9, rho=7810.0, G_s=81.2e9)
    >>> round(m.nu, 4)
    0.2993
    >>> Material("al", E=70e9, rho=2700.0, poisson=0.33).G_s / 1e9  # doctest: +ELLIPSIS
    26.31...
    """

    name: str
    E: float
    rho: float
    G_s: float | None = None
    poisson: float | None = None

    def __post_init__(self) -> None:
        owner = f"Material {self.name!r}"
        if not isinstance(self.name, str) or not self.name:
            raise ParameterError(f"Material: name must be a non-empty string, got {self.name!r}")
        object.__setattr__(self, "E", number(owner, "E", self.E, lo=0.0, strict=True, unit="Pa"))
        object.__setattr__(self, "rho", number(owner, "rho", self.rho, lo=0.0, unit="kg/m^3"))
        if (self.G_s is None) == (self.poisson is None):
            raise ParameterError(f"{owner}: give exactly one of G_s and poisson")
        if self.G_s is None:
            nu = number(owner, "poisson", self.poisson)
            if not -1.0 < nu < 0.5:
                raise ParameterError(f"{owner}: poisson must lie in (-1, 0.5), got {nu:g}")
            object.__setattr__(self, "poisson", nu)
            object.__setattr__(self, "G_s", self.E / (2.0 * (1.0 + nu)))
        else:
            g = number(owner, "G_s", self.G_s, lo=0.0, strict=True, unit="Pa")
            object.__setattr__(self, "G_s", g)
            if not -1.0 < self.E / (2.0 * g) - 1.0 < 0.5:
                raise ParameterError(
                    f"{owner}: E / (2 G_s) - 1 = {self.E / (2.0 * g) - 1.0:g} is no Poisson "
                    "ratio in (-1, 0.5): check E and G_s"
                )

    @property
    def nu(self) -> float:
        """Poisson's ratio E / (2 G) - 1 (or the one given)."""
        return self.poisson if self.poisson is not None else self.E / (2.0 * self.G_s) - 1.0


#: Friswell et al.'s (and ROSS's) steel: E 211 GPa, G 81.2 GPa, rho 7810 kg/m^3.
STEEL = Material("steel", E=211e9, rho=7810.0, G_s=81.2e9)
