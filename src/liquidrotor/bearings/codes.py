"""Kernel codes of the bearing models: the names the Python models and the compiled dispatcher
(:mod:`.dispatch`) share. Numba reads these module-level integers as compile-time constants.

A new compiled film model takes the next free code here, one branch in
:func:`.dispatch.bearing_eval` (and :func:`.dispatch.outside` if its domain is not eps < 1) and
its class (see ``docs/architecture.md``).
"""

SHORT = 0  #: closed-form short bearing, data [force factor]
FINITE_GUMBEL = 1  #: finite-length reduced-basis table, Guembel condition
LINEAR = 2  #: constant K, D, data [K (4), D (4)] in the kernel's units
RIGID = 3  #: journal pinned at the bearing centre (no film)
FINITE_SWIFT_STIEBER = 4  #: finite-length homogeneous table, Swift-Stieber condition
CONTACT = 5  #: penalty contact with Coulomb friction around a regularised film (:mod:`.contact`)
NO_FILM = -1  #: the contact model's film code for a dry clearance (no lubricant)

#: The codes :func:`.dispatch.bearing_eval` implements; anything else is refused.
DISPATCHED = (SHORT, FINITE_GUMBEL, LINEAR, RIGID, FINITE_SWIFT_STIEBER, CONTACT)
