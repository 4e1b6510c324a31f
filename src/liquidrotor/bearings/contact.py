"""Contact at the bearing wall (rub): penalty contact and Coulomb friction around a film.

The paper's model ends where the journal touches the wall (eps_B = 1: the film force diverges
and there is no wall). :class:`ContactBearing` wraps a film model and adds the wall:

* **film, regularised**: the film force is evaluated at the eccentricity min(eps, eps_clip)
  in the direction of the journal, eps_clip = 1 - h_min / C (a minimum film thickness h_min,
  default 1 % of the clearance; for a finite-bearing table eps_clip is at most its eps_max).
  Beyond eps_clip the film force stays finite and continuous: it keeps its value at the
  minimum film thickness, turned with the journal, and takes the velocities exactly; what
  carries the journal further is the wall;
* **wall**: radial penalty contact on the penetration delta = e - C > 0,
  F_n = max(0, k_c delta + c_c e'), acting towards the bearing centre (no adhesion: the
  damping cannot pull);
* **friction**: Coulomb's law F_t = -mu F_n sgn(v_rel) against the relative sliding velocity
  of the journal's surface on the wall, v_rel = e gamma' + R_B omega (the journal's centre
  moves tangentially at e gamma', its surface turns at R_B omega), regularised as
  tanh(v_rel / v_slip) so that the equations stay smooth (v_slip small against R_B omega).
  The friction torque on the rotor is -R_B F_t.

The contact force and its analytic Jacobian enter the compiled kernels through the same
12-value interface as the film models. ``film=None`` is a dry clearance (contact only), the
setting of Black (1968)'s dry-friction whirl: rolling without slip, v_rel = 0, gives backward
whirl at gamma' = -(R_B / C) omega / (1 + delta / C).

In a rotor file the model is ``[bearing] model = "contact"`` with the wrapped film as
``film = { model = "short" }`` (or omitted for a dry clearance).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numba as nb
import numpy as np
from scipy.optimize import fsolve

from ..errors import BearingContactError, ParameterError, shown
from . import codes
from .base import BearingModel, bearing_from_dict, positive_finite
from .film_dispatch import film_eval
from .short import ShortBearing, journal_frame

__all__ = ["MAX_FRICTION", "MAX_STIFFNESS", "ContactBearing", "contact_kernel"]

#: Largest Coulomb friction coefficient accepted (clean metals reach about 1.5).
MAX_FRICTION = 2.0
#: Largest contact stiffness group k_c C / (m g) accepted (a steel journal's line contact on
#: the paper's rotor is about 1e3; the integrators resolve wall frequencies up to 1e5 sqrt(g/C)).
MAX_STIFFNESS = 1e10
#: Magnitudes of the wall's parameters (SI or groups) that the scalings carry.
MAGNITUDE = (1e-30, 1e30)


@dataclass(frozen=True)
class ContactBearing(BearingModel):
    """A film model with a wall: penalty contact and Coulomb friction (module docstring).

    Parameters
    ----------
    film : BearingModel or None
        The lubricant film (default the paper's short bearing); None for a dry clearance.
    stiffness : float
        Contact stiffness k_c, N/m (or k_c C/(m g) with ``units="dimensionless"``); default
        1e9 N/m, the order of a steel journal's line contact.
    damping : float
        Contact damping c_c, N s/m (or c_c sqrt(C/g)/m); default 2e3 N s/m (about a tenth of
        critical for a 0.1 kg journal on the default stiffness).
    friction : float
        Coulomb friction coefficient mu >= 0 between journal and bearing.
    h_min : float
        Minimum film thickness over the clearance (0 < h_min < 0.5): the film force is held at
        eps_clip = 1 - h_min.
    v_slip : float
        Regularisation velocity of the friction law, m/s (or v / sqrt(C g)).
    max_penetration : float
        Largest penetration over the clearance the model is used for; beyond it a run-up stops
        as having left the model's domain.
    R_over_C : float, optional
        Bearing radius over clearance (the journal's surface speed R_B omega); a Dimensional
        rotor fills it from R_B / C, a Dimensionless rotor needs it.
    units : {"SI", "dimensionless"}
        The unit system of the wall's parameters (default "SI"); it must be the rotor's.

    Raises
    ------
    ParameterError
        For a film that is not a film model (or is another ContactBearing), negative or
        non-finite parameters, magnitudes outside 1e-30..1e30, a friction above
        :data:`MAX_FRICTION`, a stiffness group k_c C/(m g) above :data:`MAX_STIFFNESS`,
        h_min outside (0, 0.5) or unknown units.

    Examples
    --------
    >>> b = ContactBearing(stiffness=1e9, damping=2e3, friction=0.2)
    >>> b.eps_limit, b.film.model
    (1.5, 'short')
    """

    film: BearingModel | None = dataclasses.field(default_factory=ShortBearing)
    stiffness: float = 1e9
    damping: float = 2e3
    friction: float = 0.1
    h_min: float = 0.01
    v_slip: float = 0.01
    max_penetration: float = 0.5
    R_over_C: float | None = None
    units: str = "SI"
    model = "contact"
    dimensional_parameters = True
    code = codes.CONTACT

    def __post_init__(self) -> None:
        f = self.film
        if f is not None and (not isinstance(f, BearingModel) or not f.has_film):
            raise ParameterError(
                f"ContactBearing.film must be a film model or None (dry clearance), got {f!r}"
            )
        if isinstance(f, ContactBearing):
            raise ParameterError("ContactBearing.film cannot be another ContactBearing")
        for name in ("stiffness", "v_slip", "max_penetration"):
            v = positive_finite("ContactBearing", name, getattr(self, name))
            object.__setattr__(self, name, v)
        for name in ("damping", "friction"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | float | np.integer | np.floating):
                raise ParameterError(f"ContactBearing.{name} must be a number, got {shown(v)}")
            try:
                ok = 0 <= float(v) < math.inf
            except OverflowError:
                ok = False
            if not ok:
                raise ParameterError(
                    f"ContactBearing.{name} must be finite and >= 0, got {shown(v)}"
                )
            object.__setattr__(self, name, float(v))
        self._physical()
        if not (isinstance(self.h_min, int | float) and 0.0 < self.h_min < 0.5):
            raise ParameterError(f"ContactBearing.h_min must be in (0, 0.5), got {self.h_min!r}")
        if self.R_over_C is not None:
            positive_finite("ContactBearing", "R_over_C", self.R_over_C)
        if self.units not in ("SI", "dimensionless"):
            raise ParameterError(
                f"ContactBearing.units must be 'SI' or 'dimensionless', got {self.units!r}"
            )

    def _physical(self) -> None:
        """Bounds of a wall that the model and the floats can carry (module constants)."""
        if self.friction > MAX_FRICTION:
            raise ParameterError(
                f"ContactBearing.friction = {self.friction!r} exceeds {MAX_FRICTION:g}: Coulomb "
                "coefficients of solid pairs lie below about 1.5 (steel on steel 0.5-0.8)"
            )
        lo, hi = MAGNITUDE
        for name in ("stiffness", "damping", "v_slip", "max_penetration"):
            v = getattr(self, name)
            if v != 0.0 and not lo <= v <= hi:
                raise ParameterError(
                    f"ContactBearing.{name} = {v!r} is outside the magnitudes {lo:g}..{hi:g} "
                    "the scalings can carry"
                )
        if self.units == "dimensionless" and self.stiffness > MAX_STIFFNESS:
            raise ParameterError(
                f"ContactBearing.stiffness = {self.stiffness:.4g} m g / C (k_c C / (m g)) exceeds "
                f"{MAX_STIFFNESS:g}: the wall's natural frequency would be over "
                f"{math.sqrt(MAX_STIFFNESS):g} times sqrt(g/C), beyond what the integrators "
                "resolve; a rigid wall is a few 1e3"
            )

    @property
    def eps_limit(self) -> float:
        """1 + max_penetration: a run-up stops beyond it."""
        return 1.0 + self.max_penetration

    @property
    def eps_clip(self) -> float:
        """Eccentricity at which the film force is held (the minimum film thickness)."""
        lim = 1.0 - self.h_min
        if self.film is not None and self.film.eps_inclusive:  # a table ends before the wall
            lim = min(lim, self.film.eps_limit)
        return lim

    # ------------------------------------------------------------ compiled side
    def kernel_data(self, *, force_scale, lscale, velocity_scale) -> np.ndarray:
        """[film code, k, c, mu, v_reg, R/C, eps_clip, eps_limit, film data...] in kernel units.

        Parameters
        ----------
        force_scale : float
            The kernels' force unit fb (:meth:`BearingModel.kernel_data`).
        lscale : float
            One clearance in the state's length unit.
        velocity_scale : float
            State velocity to the coefficients' time unit.

        Returns
        -------
        numpy.ndarray
            The wall's eight numbers, then the film's own kernel data.

        Raises
        ------
        ParameterError
            If ``R_over_C`` is not set (a model not completed by a rotor).

        Examples
        --------
        >>> b = ContactBearing(film=None, stiffness=1e9, R_over_C=1000.0)
        >>> b.kernel_data(force_scale=10.0, lscale=1e-5, velocity_scale=1.0)[:3].tolist()
        [-1.0, 1000.0, 0.002]
        """
        if self.R_over_C is None:
            raise ParameterError("ContactBearing.R_over_C is not set (use a Dimensional rotor)")
        if self.film is None:
            fcode, fdata = codes.NO_FILM, np.zeros(1)
        else:
            fcode = self.film.code
            fdata = self.film.kernel_data(
                force_scale=force_scale, lscale=lscale, velocity_scale=velocity_scale
            )
        head = [
            fcode,
            self.stiffness * lscale / force_scale,
            self.damping * lscale * velocity_scale / force_scale,
            self.friction,
            self.v_slip / (lscale * velocity_scale),
            self.R_over_C,
            self.eps_clip,
            self.eps_limit,
        ]
        return np.concatenate([np.array(head, dtype=float), fdata])

    # ------------------------------------------------------------ for a rotor
    def complete(self, *, units, B_over_R=None, R_over_C=None) -> ContactBearing:
        """Complete the film; take R_B / C from a Dimensional rotor; check the unit system.

        Parameters
        ----------
        units : {"SI", "dimensionless"}
            The rotor's unit system; it must be :attr:`units`.
        B_over_R : float, optional
            B_B / R_B, passed on to the film.
        R_over_C : float, optional
            R_B / C of a Dimensional rotor (a Dimensionless one needs the field set).

        Returns
        -------
        ContactBearing
            With the completed film and ``R_over_C``.

        Raises
        ------
        ParameterError
            For the other unit system, an R_over_C that differs from the rotor's or none.

        Examples
        --------
        >>> b = ContactBearing().complete(units="SI", B_over_R=0.5, R_over_C=1000.0)
        >>> b.R_over_C
        1000.0
        """
        if self.units != units:
            raise ParameterError(
                f"bearing: a {'Dimensional' if units == 'SI' else 'Dimensionless'} rotor needs "
                f"ContactBearing(units={units!r})"
            )
        film = None if self.film is None else self.film.complete(
            units=units, B_over_R=B_over_R, R_over_C=R_over_C
        )  # fmt: skip
        roc = self.R_over_C
        if R_over_C is not None:
            if roc is not None and not math.isclose(roc, R_over_C, rel_tol=1e-9):
                raise ParameterError(
                    f"bearing: ContactBearing.R_over_C = {roc!r} differs from R_B / C = "
                    f"{R_over_C!r}; leave it out for a Dimensional rotor"
                )
            roc = R_over_C
        if roc is None:
            raise ParameterError(
                "bearing: a Dimensionless rotor needs ContactBearing(R_over_C=...)"
            )
        return dataclasses.replace(self, film=film, R_over_C=roc)

    def to_dimensionless(self, m: float, C: float, g: float) -> ContactBearing:
        """k_c C/(m g), c_c sqrt(C/g)/m, v_slip / sqrt(C g); the film converted as well.

        Parameters
        ----------
        m : float
            The rotor's normalising mass, kg.
        C : float
            Radial clearance, m.
        g : float
            Gravity, m/s^2.

        Returns
        -------
        ContactBearing
            With ``units="dimensionless"`` (this one if it is already).

        Examples
        --------
        >>> b = ContactBearing(stiffness=1e9).to_dimensionless(m=1.0, C=1e-5, g=10.0)
        >>> round(b.stiffness, 6), b.units
        (1000.0, 'dimensionless')
        """
        if self.units == "dimensionless":
            return self
        film = None if self.film is None else self.film.to_dimensionless(m, C, g)
        return dataclasses.replace(
            self, film=film, stiffness=self.stiffness * C / (m * g),
            damping=self.damping * math.sqrt(C / g) / m, v_slip=self.v_slip / math.sqrt(C * g),
            units="dimensionless",
        )  # fmt: skip

    def rescaled(self, s: float) -> ContactBearing:
        """Stiffness and damping groups times s for a rotor of mass m / s.

        Parameters
        ----------
        s : float
            Mass ratio (the empty variant of a filled rotor: 1 / (1 - m_R)).

        Returns
        -------
        ContactBearing
            The film rescaled too.

        Examples
        --------
        >>> b = ContactBearing(film=None, stiffness=1000.0, units="dimensionless")
        >>> b.rescaled(2.0).stiffness
        2000.0
        """
        film = None if self.film is None else self.film.rescaled(s)
        return dataclasses.replace(
            self, film=film, stiffness=self.stiffness * s, damping=self.damping * s
        )

    def static_journal(self, S_m: float) -> tuple[float, float]:
        """The film's equilibrium if it carries the weight before eps_clip, else on the wall.

        On the wall the rotating journal slides (v_rel = R_B omega > 0), so friction tilts the
        contact force: the journal climbs against the rotation until film, wall and friction
        together balance the weight.

        Parameters
        ----------
        S_m : float
            Modified Sommerfeld number sigma omega_bar.

        Returns
        -------
        tuple of float
            (x_B, y_B) in clearances (beyond 1 on the wall).

        Raises
        ------
        ParameterError
            If the journal needs the wall and the model is not dimensionless, or no
            equilibrium on the wall is found within ``max_penetration``.

        Examples
        --------
        >>> b = ContactBearing(film=None, friction=0.0, units="dimensionless", stiffness=1e4,
        ...                    R_over_C=1000.0)
        >>> x, y = b.static_journal(1.0)  # dry: on the wall, penetrating by 1 / k
        >>> round(float(x), 6), abs(round(float(y), 6))
        (1.0001, 0.0)
        """
        if self.film is not None:
            try:
                x, y = self.film.static_journal(S_m)
                if math.hypot(x, y) < self.eps_clip:
                    return x, y
            except ParameterError:  # the film alone cannot carry it within its table
                pass
        return self._wall_equilibrium(S_m)

    def _wall_equilibrium(self, S_m: float) -> tuple[float, float]:
        from .dispatch import bearing_force

        b = self if self.units == "dimensionless" else None
        if b is None:
            raise ParameterError("ContactBearing.static_journal needs the dimensionless model")
        mu = self.friction
        delta0 = 1.0 / (self.stiffness * math.sqrt(1.0 + mu * mu))
        g0 = -math.atan(mu)

        def resid(z):
            eps = 1.0 + z[0]
            fx, fy = bearing_force(self, eps * math.cos(z[1]), eps * math.sin(z[1]),
                                   force_scale=S_m)  # fmt: skip
            return [S_m * float(fx) + 1.0, S_m * float(fy)]

        try:
            sol, _info, ok, msg = fsolve(resid, [delta0, g0], full_output=True, xtol=1e-13)
        except BearingContactError:  # the iterates left the domain: the wall is too soft
            ok, msg, sol = 0, f"the iterates leave the domain eps < {self.eps_limit:g}", None
        if ok != 1 or not 0.0 <= sol[0] < self.max_penetration:
            raise ParameterError(f"no static equilibrium of the journal on the wall: {msg}")
        eps = 1.0 + sol[0]
        return eps * math.cos(sol[1]), eps * math.sin(sol[1])

    def wall_forces(self, x, y, u, v, omega, C: float) -> dict:
        """Wall contact along a run: normal and friction force, friction torque, contact flag.

        Parameters
        ----------
        x, y, u, v : array_like
            Journal position (m) and velocity (m/s), x down.
        omega : array_like
            Rotor speed, rad/s.
        C : float
            Radial clearance, m.

        Returns
        -------
        dict
            ``normal`` (N, >= 0, pushing the journal towards the centre), ``friction`` (N,
            along the direction of rotation; negative drags the journal against it),
            ``torque`` (N m on the rotor, R_B times the friction force: negative brakes it),
            ``in_contact`` (bool).

        Raises
        ------
        ParameterError
            For the dimensionless model, or one not completed by a Dimensional rotor.

        Examples
        --------
        >>> b = ContactBearing(film=None, stiffness=1e9, damping=0.0, friction=0.2,
        ...                    R_over_C=1000.0)
        >>> w = b.wall_forces(1.001e-5, 0.0, 0.0, 0.0, 100.0, C=1e-5)
        >>> round(float(w["normal"]), 6), round(float(w["friction"]), 6)
        (10.0, -2.0)
        """
        if self.units != "SI" or self.R_over_C is None:
            raise ParameterError("wall_forces needs the SI model of a Dimensional rotor")
        x, y, u, v, omega = np.broadcast_arrays(*(np.asarray(a, dtype=float)
                                                  for a in (x, y, u, v, omega)))  # fmt: skip
        e = np.hypot(x, y)
        safe = np.where(e > 0, e, 1.0)
        cg, sg = x / safe, y / safe
        ur, vt = cg * u + sg * v, -sg * u + cg * v
        fn = np.where(e > C, self.stiffness * (e - C) + self.damping * ur, 0.0)
        fn = np.maximum(fn, 0.0)
        vrel = vt + self.R_over_C * C * omega
        ft = -self.friction * fn * np.tanh(vrel / self.v_slip)
        return {"normal": fn, "friction": ft, "torque": self.R_over_C * C * ft,
                "in_contact": fn > 0.0}

    def with_film(self, film: BearingModel | None) -> ContactBearing:
        """The same wall around another film (None: a dry clearance).

        Parameters
        ----------
        film : BearingModel or None
            The film model inside the wall.

        Returns
        -------
        ContactBearing

        Raises
        ------
        ParameterError
            For a model without a film (RigidBearing) or another ContactBearing.

        Examples
        --------
        >>> import liquidrotor as lr
        >>> ContactBearing().with_film(lr.FiniteBearing()).film.model
        'finite'
        """
        return dataclasses.replace(self, film=film)

    def to_tables(self) -> dict:
        """``[bearing]`` (the film) and ``[contact]`` (the wall; ``dry = true`` without film).

        Returns
        -------
        dict
            Table name -> table, as a rotor file stores them.

        Examples
        --------
        >>> ContactBearing(film=None).to_tables()["contact"]["dry"]
        True
        """
        wall = {k: v for k, v in self.to_dict().items() if k not in ("model", "film")}
        if self.film is None:
            return {"contact": {**wall, "dry": True}}
        return {"bearing": self.film.to_dict(), "contact": wall}

    # ------------------------------------------------------------------- TOML
    def to_dict(self) -> dict:
        """The ``[bearing]`` table with the film as a sub-table.

        Returns
        -------
        dict
            ``{"model": "contact", field: value, ..., "film": {...}}`` (no ``film`` when dry).

        Examples
        --------
        >>> ContactBearing().to_dict()["film"]
        {'model': 'short'}
        """
        d = {f.name: getattr(self, f.name) for f in dataclasses.fields(self) if f.name != "film"}
        d = {k: v for k, v in d.items() if v is not None}
        if self.film is not None:
            d["film"] = self.film.to_dict()
        return {"model": self.model, **d}

    @classmethod
    def from_dict(cls, d: dict, source: str = "bearing") -> ContactBearing:
        """Inverse of :meth:`to_dict` (``film`` a table, absent for a dry clearance).

        Parameters
        ----------
        d : dict
            The fields; ``film`` a ``[bearing]``-like table.
        source : str, optional
            Where the table came from, for messages.

        Returns
        -------
        ContactBearing

        Raises
        ------
        ParameterError
            For a film that is not a table, an unknown key or a bad value.

        Examples
        --------
        >>> b = ContactBearing(friction=0.3)
        >>> ContactBearing.from_dict({k: v for k, v in b.to_dict().items() if k != "model"}) == b
        True
        """
        d = dict(d)
        film = d.pop("film", None)
        if film is not None:
            if not isinstance(film, dict):
                raise ParameterError(f"{source}: film must be a table (model = ...)")
            film = bearing_from_dict(film, f"{source}.film")
        return super().from_dict({**d, "film": film}, source)


# ------------------------------------------------------------------ compiled kernel
@nb.njit(cache=True, no_cpython_wrapper=True, no_cfunc_wrapper=True)
def contact_kernel(d, x, y, u, v, w, want_jac):
    """Film (held at eps_clip) plus wall contact and friction: the 12 kernel values."""
    eps, cg, sg, ur, vt = journal_frame(x, y, u, v)
    eps_c = d[6]
    fcode = int(d[0])
    if fcode == codes.NO_FILM:
        r = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    elif eps <= eps_c:
        r = film_eval(fcode, d[8:], x, y, u, v, w, want_jac)
    else:
        r = _clipped_film(fcode, d[8:], eps, eps_c, cg, sg, u, v, w, want_jac)
    if eps <= 1.0:
        return r
    return _add_wall(r, d, eps, cg, sg, ur, vt, w, want_jac)


@nb.njit(cache=True, inline="always")
def _clipped_film(fcode, fd, eps, eps_c, cg, sg, u, v, w, want_jac):
    """The film at eps_c in the journal's direction; position Jacobian through the projection."""
    r = film_eval(fcode, fd, eps_c * cg, eps_c * sg, u, v, w, want_jac)
    if not want_jac:
        return r
    s = eps_c / eps  # d(P)/d(x, y) = s (I - n n^T)
    p11 = s * (1.0 - cg * cg)
    p12 = -s * cg * sg
    p22 = s * (1.0 - sg * sg)
    return (r[0], r[1], r[2] * p11 + r[3] * p12, r[2] * p12 + r[3] * p22, r[4], r[5],
            r[6] * p11 + r[7] * p12, r[6] * p12 + r[7] * p22, r[8], r[9], r[10], r[11])  # fmt: skip


@nb.njit(cache=True, inline="always")
def _add_wall(r, d, eps, cg, sg, ur, vt, w, want_jac):
    """Add the penalty force and Coulomb friction (module docstring) and their Jacobian."""
    kk, cc, mu, vreg, roc = d[1], d[2], d[3], d[4], d[5]
    fn = kk * (eps - 1.0) + cc * ur
    if fn <= 0.0:  # separating faster than the wall relaxes: no pull
        return r
    vrel = vt + roc * w
    g = math.tanh(vrel / vreg)
    gp = (1.0 - g * g) / vreg
    # force on the journal: -fn n - mu fn g t, n = (cg, sg), t = (-sg, cg)
    ft = mu * fn * g
    fx = -fn * cg + ft * sg
    fy = -fn * sg - ft * cg
    if not want_jac:
        return (r[0] + fx, r[1] + fy, r[2], r[3], r[4], r[5], r[6], r[7], r[8], r[9],
                r[10] + mu * fn * gp * roc * sg, r[11] - mu * fn * gp * roc * cg)  # fmt: skip
    # local derivatives of (f_n-component a = -fn, f_t-component b = -mu fn g)
    a_e, a_ur = -kk, -cc
    b_e, b_ur, b_vt = -mu * kk * g, -mu * cc * g, -mu * fn * gp
    # d/dtheta at fixed Cartesian velocity: d ur = vt, d vt = -ur, dn = t, dt = -n
    a_th = -cc * vt
    b_th = -mu * (cc * vt * g + fn * gp * (-ur))
    # Cartesian f = a n + b t; derivatives of each component
    fa, fb = -fn, -mu * fn * g
    dfx_e = a_e * cg - b_e * sg
    dfy_e = a_e * sg + b_e * cg
    dfx_th = a_th * cg - b_th * sg + fa * (-sg) - fb * cg
    dfy_th = a_th * sg + b_th * cg + fa * cg + fb * (-sg)
    dfx_ur = a_ur * cg - b_ur * sg
    dfy_ur = a_ur * sg + b_ur * cg
    dfx_vt = -b_vt * sg
    dfy_vt = b_vt * cg
    ie = 1.0 / eps
    fx_x = dfx_e * cg - dfx_th * sg * ie
    fx_y = dfx_e * sg + dfx_th * cg * ie
    fy_x = dfy_e * cg - dfy_th * sg * ie
    fy_y = dfy_e * sg + dfy_th * cg * ie
    fx_u = dfx_ur * cg - dfx_vt * sg
    fx_v = dfx_ur * sg + dfx_vt * cg
    fy_u = dfy_ur * cg - dfy_vt * sg
    fy_v = dfy_ur * sg + dfy_vt * cg
    return (r[0] + fx, r[1] + fy, r[2] + fx_x, r[3] + fx_y, r[4] + fx_u, r[5] + fx_v,
            r[6] + fy_x, r[7] + fy_y, r[8] + fy_u, r[9] + fy_v,
            r[10] - b_vt * roc * sg, r[11] + b_vt * roc * cg)  # fmt: skip
