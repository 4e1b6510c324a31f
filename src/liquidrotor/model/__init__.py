"""The Laval rotor of the paper: parameters, the liquid ring, matrices and compiled equations.

* :mod:`.parameters` - :class:`Dimensional`, :class:`Dimensionless` (Table 1), variants;
* :mod:`.ring` - the liquid reduced to a rigid ring (section 2.3, eqs. 9-10);
* :mod:`.fill` - the liquid filling from its physical data;
* :mod:`.continuum` - the continuous model of the filling: inviscid closed form, viscous
  collocation, the exact ring of the inviscid model;
* :mod:`.matrices` - M, D, G, K0, K1 of eqs. (12)-(14), (16)-(18);
* :mod:`.kernels` - compiled right-hand sides and analytic Jacobians;
* :mod:`.systems` - the first-order systems as Python objects;
* :mod:`.profiles` - prescribed speed profiles phi_D(t) (eq. 19);
* :mod:`.presets` - the built-in default rotor.
"""

from .matrices import DOFS, Matrices, matrices
from .parameters import IMBALANCES, VARIANTS, Dimensional, Dimensionless, as_dimensionless
from .profiles import SpeedProfile
from .systems import ConstantSpeedSystem, DimensionalSystem

__all__ = [
    "DOFS",
    "IMBALANCES",
    "VARIANTS",
    "ConstantSpeedSystem",
    "Dimensional",
    "DimensionalSystem",
    "Dimensionless",
    "Matrices",
    "SpeedProfile",
    "as_dimensionless",
    "matrices",
]
