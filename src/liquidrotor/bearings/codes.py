"""Kernel codes of the bearing models: the names the Python models and the compiled dispatcher
(:mod:`.dispatch`) share. Numba reads these module-level integers as compile-time constants.

A new compiled film model takes the next free code here, one branch in
:func:`.dispatch.bearing_eval` (and :func:`.dispatch.outside` if its domain is not eps < 1) and
its class (see ``docs/architecture.md``).

The compiled kernels receive a code wrapped in its *family* (:func:`kernel_code`): a
:data:`ClosedFormCode` for the closed-form models (:data:`CLOSED_FORM`), a :data:`KernelCode`
for any model. numba compiles per argument type, so a rotor on a closed-form bearing (the
default) compiles kernels without the finite-bearing tables and the contact model, which were
about a fifth of the first run-up's compile time (docs/decisions.md); a rotor on another model
compiles the general kernels once.
"""

from collections import namedtuple

SHORT = 0  #: closed-form short bearing, data [force factor]
FINITE_GUMBEL = 1  #: finite-length reduced-basis table, Guembel condition
LINEAR = 2  #: constant K, D, data [K (4), D (4)] in the kernel's units
RIGID = 3  #: journal pinned at the bearing centre (no film)
FINITE_SWIFT_STIEBER = 4  #: finite-length homogeneous table, Swift-Stieber condition
CONTACT = 5  #: penalty contact with Coulomb friction around a regularised film (:mod:`.contact`)
NO_FILM = -1  #: the contact model's film code for a dry clearance (no lubricant)

#: The codes :func:`.dispatch.bearing_eval` implements; anything else is refused.
DISPATCHED = (SHORT, FINITE_GUMBEL, LINEAR, RIGID, FINITE_SWIFT_STIEBER, CONTACT)

#: The codes of the closed-form models (no tables, no contact): their kernels compile small.
CLOSED_FORM = (SHORT, LINEAR, RIGID)

ClosedFormCode = namedtuple("ClosedFormCode", "code")
ClosedFormCode.__doc__ = """The kernel code of a closed-form model (:data:`CLOSED_FORM`).

Parameters
----------
code : int
    One of :data:`CLOSED_FORM`.
"""
KernelCode = namedtuple("KernelCode", "code")
KernelCode.__doc__ = """The kernel code of any model (the general dispatcher).

Parameters
----------
code : int
    One of :data:`DISPATCHED`.
"""


def kernel_code(code: int) -> ClosedFormCode | KernelCode:
    """The code in its family's wrapper, as the compiled kernels take it.

    Parameters
    ----------
    code : int
        A code of :data:`DISPATCHED`.

    Returns
    -------
    ClosedFormCode or KernelCode

    Examples
    --------
    >>> kernel_code(SHORT), kernel_code(FINITE_GUMBEL)
    (ClosedFormCode(code=0), KernelCode(code=1))
    """
    code = int(code)
    return ClosedFormCode(code) if code in CLOSED_FORM else KernelCode(code)
