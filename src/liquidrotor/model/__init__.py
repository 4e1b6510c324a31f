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
* :mod:`.presets` - the built-in default rotor;
* :mod:`.paper_structure` - the paper's rotor as a planar structure of elements.
"""

from __future__ import annotations

from .._lazy import lazy_exports

#: Public name -> module that defines it, imported on first use (PEP 562): the systems import
#: the compiled kernels (numba) and the profiles scipy, which the parameters do not need.
_WHERE = {
    **dict.fromkeys(("DOFS", "Matrices", "matrices"), ".matrices"),
    **dict.fromkeys(
        ("IMBALANCES", "VARIANTS", "Dimensional", "Dimensionless", "as_dimensionless"),
        ".parameters",
    ),
    "SpeedProfile": ".profiles",
    "structure_of": ".paper_structure",
    **dict.fromkeys(("ConstantSpeedSystem", "DimensionalSystem"), ".systems"),
}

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
    "structure_of",
]


__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
