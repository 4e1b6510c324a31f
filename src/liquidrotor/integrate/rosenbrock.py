"""Rosenbrock (ROW) methods as tableaux: one class per method, the coefficients as class data.

A Rosenbrock method advances z' = f(t, z) from (t, y) by h with s linear stages, all with the
one matrix W = I/(h gamma) - J (J = df/dz at (t, y), dT = df/dt there). In the transformed
form of Hairer & Wanner (Solving ODEs II, sec. IV.7, eq. 7.4'; also OrdinaryDiffEq.jl's
``RodasTableau``), which needs no matrix-vector products:

    u_i = y + sum_{j<i} A_ij k_j
    W k_i = f(t + c_i h, u_i) + h d_i dT + (1/h) sum_{j<i} C_ij k_j
    y1  = y + sum_j b_j k_j,      error estimate  sum_j e_j k_j,
    y(t + theta h) = (1 - theta) y + theta (y1 + (1 - theta) (q_1 + theta (q_2 + ...))),
    q_r = sum_j H_rj k_j          (dense output of Shampine's form).

For the stiffly accurate methods of the RODAS family the last two rows of A end in ones,
y1 = u_s + k_s and the estimate is k_s: ``b`` and ``e`` default to that. Another method is one
more subclass with its coefficients (it registers itself under ``name``); the compiled
stepper (:mod:`.stepper`) loops over whatever stages the tableau has.
"""

from __future__ import annotations

from collections import namedtuple
from typing import ClassVar

import numpy as np

__all__ = ["METHODS", "Rodas4", "Rodas5P", "RosenbrockMethod", "Tableau", "method_named"]

#: The compiled form of a tableau (float64 arrays; see :meth:`RosenbrockMethod.tableau`).
#: ``expo`` = 1 / (error_order + 1), the exponent of the step-size control.
Tableau = namedtuple("Tableau", "gamma a cm c d b e dense expo")
Tableau.__doc__ = """The compiled form of a Rosenbrock method (float64 arrays).

Built and validated by :meth:`RosenbrockMethod.tableau`; the names are those of the module
docstring's transformed form.

Parameters
----------
gamma : float
    Diagonal coefficient of W = I/(h gamma) - J.
a, cm : numpy.ndarray
    The s x s strictly lower triangular A and C.
c, d : numpy.ndarray
    Stage times and time-derivative weights.
b, e : numpy.ndarray
    Solution and error-estimate weights.
dense : numpy.ndarray
    Dense-output rows H.
expo : float
    1 / (error_order + 1), the exponent of the step-size control.
"""

#: name -> method class (filled by subclassing :class:`RosenbrockMethod`).
METHODS: dict[str, type[RosenbrockMethod]] = {}


class RosenbrockMethod:
    """Base of the Rosenbrock tableaux (coefficients as class attributes).

    Attributes
    ----------
    name : str
        Registry name (lower case), e.g. "rodas4".
    order, error_order : int
        Order of the solution and of the embedded estimate.
    gamma : float
        Diagonal coefficient of W = I/(h gamma) - J.
    A, C : tuple of tuples
        s x s strictly lower triangular (row i, column j < i) in the transformed form.
    c, d : tuple
        Stage times c_i and the time-derivative weights d_i (length s).
    H : tuple of tuples
        Dense-output rows (each of length s).
    b, e : tuple or None
        Solution and error weights; None: stiffly accurate (b = last row of A plus k_s,
        e = k_s).
    reference : str
        Where the coefficients come from.
    """

    name: ClassVar[str] = ""
    order: ClassVar[int]
    error_order: ClassVar[int]
    gamma: ClassVar[float]
    A: ClassVar[tuple]
    C: ClassVar[tuple]
    c: ClassVar[tuple]
    d: ClassVar[tuple]
    H: ClassVar[tuple]
    b: ClassVar[tuple | None] = None
    e: ClassVar[tuple | None] = None
    reference: ClassVar[str] = ""

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        if cls.name:
            METHODS[cls.name] = cls

    @classmethod
    def stages(cls) -> int:
        """Number of stages s (right-hand sides per step: s, one of them at the step start).

        Returns
        -------
        int

        Examples
        --------
        >>> Rodas4.stages(), Rodas5P.stages()
        (6, 8)
        """
        return len(cls.c)

    @classmethod
    def tableau(cls) -> Tableau:
        """The coefficients as float64 arrays for the compiled stepper (validated).

        Returns
        -------
        Tableau
            b and e filled in for a stiffly accurate method.

        Raises
        ------
        ValueError
            If the arrays do not have the shapes of an s-stage method or A, C are not
            strictly lower triangular.

        Examples
        --------
        >>> tab = Rodas4.tableau()
        >>> tab.a.shape, tab.dense.shape, float(tab.b.sum() - tab.a[-1].sum())
        ((6, 6), (2, 6), 1.0)
        """
        s = cls.stages()
        a = np.array(cls.A, dtype=float)
        cm = np.array(cls.C, dtype=float)
        dense = np.atleast_2d(np.array(cls.H, dtype=float))
        for label, m in (("A", a), ("C", cm)):
            if m.shape != (s, s) or np.any(np.triu(m) != 0.0):
                raise ValueError(f"{cls.__name__}.{label} must be {s} x {s} strictly lower")
        if dense.shape[1] != s or len(cls.d) != s:
            raise ValueError(f"{cls.__name__}: H rows and d must have {s} entries")
        if cls.b is None:
            b = a[-1].copy()
            b[-1] = 1.0
        else:
            b = np.array(cls.b, dtype=float)
        if cls.e is None:
            e = np.zeros(s)
            e[-1] = 1.0
        else:
            e = np.array(cls.e, dtype=float)
        return Tableau(
            float(cls.gamma), a, cm, np.array(cls.c, dtype=float), np.array(cls.d, dtype=float),
            b, e, dense, 1.0 / (cls.error_order + 1),
        )  # fmt: skip


def method_named(name: str) -> type[RosenbrockMethod]:
    """The method class registered under ``name`` (case-insensitive).

    Parameters
    ----------
    name : str
        A key of :data:`METHODS`, e.g. "rodas4" or "Rodas5P".

    Returns
    -------
    type
        The :class:`RosenbrockMethod` subclass.

    Raises
    ------
    ValueError
        For an unknown name (the message lists the known ones).

    Examples
    --------
    >>> method_named("Rodas5P").order
    5
    """
    try:
        return METHODS[str(name).lower()]
    except KeyError:
        raise ValueError(
            f"unknown integrator method {name!r}; known: {', '.join(sorted(METHODS))}"
        ) from None


class Rodas4(RosenbrockMethod):
    """RODAS4: 6 stages, order 4 (embedded 3), L-stable, stiffly accurate.

    Hairer & Wanner, Solving ODEs II (2nd ed.), sec. IV.7 and the Fortran code RODAS; the
    transformed coefficients and the dense output as in OrdinaryDiffEq.jl
    (``Rodas4Tableau``, lib/OrdinaryDiffEqRosenbrock/src/rosenbrock_tableaus.jl).
    """

    name = "rodas4"
    order = 4
    error_order = 3
    gamma = 0.25
    A = (
        (0, 0, 0, 0, 0, 0),
        (1.544, 0, 0, 0, 0, 0),
        (0.9466785280815826, 0.2557011698983284, 0, 0, 0, 0),
        (3.314825187068521, 2.896124015972201, 0.9986419139977817, 0, 0, 0),
        (1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950, 0, 0),
        (1.221224509226641, 6.019134481288629, 12.53708332932087, -0.6878860361058950, 1, 0),
    )
    C = (
        (0, 0, 0, 0, 0, 0),
        (-5.6688, 0, 0, 0, 0, 0),
        (-2.430093356833875, -0.2063599157091915, 0, 0, 0, 0),
        (-0.1073529058151375, -9.594562251023355, -20.47028614809616, 0, 0, 0),
        (7.496443313967647, -10.24680431464352, -33.99990352819905, 11.70890893206160, 0, 0),
        (8.083246795921522, -7.981132988064893, -31.52159432874371, 16.31930543123136,
         -6.058818238834054, 0),
    )  # fmt: skip
    c = (0.0, 0.386, 0.21, 0.63, 1.0, 1.0)
    d = (0.25, -0.1043, 0.1035, -0.03620000000000023, 0.0, 0.0)
    H = (
        (10.12623508344586, -7.487995877610167, -34.80091861555747, -7.992771707568823,
         1.025137723295662, 0.0),
        (-0.6762803392801253, 6.087714651680015, 16.43084320892478, 24.76722511418386,
         -6.594389125716872, 0.0),
    )  # fmt: skip
    reference = "Hairer & Wanner, Solving ODEs II, sec. IV.7 (RODAS4)"


class Rodas5P(RosenbrockMethod):
    """Rodas5P: 8 stages, order 5 (embedded 4), L-stable, stiffly accurate, 4th-order dense.

    Steinebach, "Construction of Rosenbrock-Wanner method Rodas5P and numerical benchmarks
    within the Julia Differential Equations package", BIT Numer. Math. 63, 27 (2023).
    Coefficients from OrdinaryDiffEq.jl, ``Rodas5PTableau`` in
    lib/OrdinaryDiffEqRosenbrock/src/rosenbrock_tableaus.jl (commit 044194e0); checked by the
    order of convergence in tests/test_integrate.py.
    """

    name = "rodas5p"
    order = 5
    error_order = 4
    gamma = 0.21193756319429014
    _R6 = (-7.502846399306121, 2.561846144803919, -11.627539656261098, -0.18268767659942256,
           0.030198172008377946)  # fmt: skip
    A = (
        (0, 0, 0, 0, 0, 0, 0, 0),
        (3.0, 0, 0, 0, 0, 0, 0, 0),
        (2.849394379747939, 0.45842242204463923, 0, 0, 0, 0, 0, 0),
        (-6.954028509809101, 2.489845061869568, -10.358996098473584, 0, 0, 0, 0, 0),
        (2.8029986275628964, 0.5072464736228206, -0.3988312541770524, -0.04721187230404641,
         0, 0, 0, 0),
        (*_R6, 0, 0, 0),
        (*_R6, 1, 0, 0),
        (*_R6, 1, 1, 0),
    )  # fmt: skip
    C = (
        (0, 0, 0, 0, 0, 0, 0, 0),
        (-14.155112264123755, 0, 0, 0, 0, 0, 0, 0),
        (-17.97296035885952, -2.859693295451294, 0, 0, 0, 0, 0, 0),
        (147.12150275711716, -1.41221402718213, 71.68940251302358, 0, 0, 0, 0, 0),
        (165.43517024871676, -0.4592823456491126, 42.90938336958603, -5.961986721573306,
         0, 0, 0, 0),
        (24.854864614690072, -3.0009227002832186, 47.4931110020768, 5.5814197821558125,
         -0.6610691825249471, 0, 0, 0),
        (30.91273214028599, -3.1208243349937974, 77.79954646070892, 34.28646028294783,
         -19.097331116725623, -28.087943162872662, 0, 0),
        (37.80277123390563, -3.2571969029072276, 112.26918849496327, 66.9347231244047,
         -40.06618937091002, -54.66780262877968, -9.48861652309627, 0),
    )  # fmt: skip
    c = (0.0, 0.6358126895828704, 0.4095798393397535, 0.9769306725060716,
         0.4288403609558664, 1.0, 1.0, 1.0)  # fmt: skip
    d = (0.21193756319429014, -0.42387512638858027, -0.3384627126235924, 1.8046452872882734,
         2.325825639765069, 0.0, 0.0, 0.0)  # fmt: skip
    H = (
        (25.948786856663858, -2.5579724845846235, 10.433815404888879, -2.3679251022685204,
         0.524948541321073, 1.1241088310450404, 0.4272876194431874, -0.17202221070155493),
        (-9.91568850695171, -0.9689944594115154, 3.0438037242978453, -24.495224566215796,
         20.176138334709044, 15.98066361424651, -6.789040303419874, -6.710236069923372),
        (11.419903575922262, 2.8879645146136994, 72.92137995996029, 80.12511834622643,
         -52.072871366152654, -59.78993625266729, -0.15582684282751913, 4.883087185713722),
    )  # fmt: skip
    reference = "Steinebach, BIT 63, 27 (2023); OrdinaryDiffEq.jl Rodas5PTableau"
