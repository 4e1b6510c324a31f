"""The TOML form of a general rotor: nodes, materials and arrays of element tables.

A structure file reads::

    description = "a rotor on two bearings"

    [nodes]                      # name = axial position (m, or a length with its unit)
    n0 = 0.0
    n1 = "250 mm"
    n2 = 0.5

    [material.steel]             # E with G_s or poisson; optional: steel is built in
    E = "211 GPa"
    rho = 7810.0
    G_s = 81.2e9

    [[shaft]]                    # left, right, d_out; optional d_in, d_out_right, d_in_right,
    left = "n0"                  # material (a name; default steel), shear, rotary_inertia,
    right = "n1"                 # gyroscopic, shear_method
    d_out = "50 mm"

    [[disk]]                     # node with m, Id, Ip, or with width, d_in, d_out (and material)
    node = "n1"
    m = 20.0
    Id = 0.1
    Ip = 0.2

    [[bearing]]                  # node; kxx ... cyy as numbers or lists against speeds
    node = "n0"
    kxx = "1 MN/m"
    speeds = ["1000 rpm", "8000 rpm"]   # optional; with interpolation, outside, link, tag

    [[support]]                  # name, m, kxx; optional kyy, cxx, cyy, m_y
    [[point_mass]]               # node, m; optional m_y

    [[liquid]]                   # a liquid on a node: the continuum (cavity radius, length,
    kind = "continuum"           # filling_ratio, viscosity, and mass or density; optional name)
    node = "n1"                  # or kind = "ring" with m, k, xi, zeta, R (optional J, k2,
    radius = "50 mm"             # name): RingFilling's fields
    length = "0.2 m"
    filling_ratio = 0.6
    viscosity = "1 mPa s"
    density = 1000.0

    [[film]]                     # a nonlinear film bearing: node, R, B, C, eta; optional
    node = "n0"                  # model (default "short"), link (a support), tag
    model = "short"              # or "finite", "finite-reynolds", or a table of the model's
    R = "50 mm"                  # fields: {model = "finite", cavitation = "reynolds"}
    B = "30 mm"
    C = "0.1 mm"
    eta = "0.1 Pa*s"

    gravity = "across"           # top level: "across" (default), "along" (vertical) or "off"

Every number is SI (m, kg, kg m^2, N/m, N s/m, Pa, kg/m^3, rad/s for speeds, rad for a phase)
or a string with its unit (``"10 um"``, ``"1 MN/m"``, ``"8000 rpm"``, ``"90 deg"``),
converted by pint as the package's rotor parameters are. The axes are the package's (x down,
y horizontal, spin from x towards y). Unknown keys are refused with the closest allowed one;
every message names the table, the index and the key (``rotor.toml: bearing[1].kxy``).
:func:`structure_to_dict` writes SI floats (``repr`` digits), so that reading gives back an
equal structure: the same nodes, elements and materials.
"""

from __future__ import annotations

import math
import re

import pint

from ..errors import ParameterError, check_keys
from ..units import Q_, is_quantity, speed_to_hz, to_si
from .assembly import Node, Structure
from .field_units import (
    COEFF_UNITS,
    DISK_UNITS,
    FILL_UNITS,
    FILM_UNITS,
    MATERIAL_UNITS,
    POINT_UNITS,
    RING_UNITS,
    SHAFT_UNITS,
    SUPPORT_UNITS,
)
from .film import FilmBearingStation
from .liquid import LiquidFilling
from .masses import Disk, PointMass
from .material import STEEL, Material
from .planar import RingFilling
from .shaft import ShaftElement
from .stations import COEFFICIENTS, BearingElement, Support

__all__ = ["TABLES", "is_structure_dict", "structure_from_dict", "structure_to_dict"]

#: The top-level keys of a structure file.
TABLES = ("description", "nodes", "material", "shaft", "disk", "bearing", "support",
          "point_mass",
          "liquid")  # fmt: skip
TABLES += ("film",)
TABLES += ("gravity",)

_SHAFT_UNITS = SHAFT_UNITS
_SHAFT_FLAGS = ("shear", "rotary_inertia", "gyroscopic")
_MATERIAL_UNITS = MATERIAL_UNITS
_DISK_UNITS = DISK_UNITS
_DISK_GEOMETRY = {"width": "m", "d_in": "m", "d_out": "m"}
_SUPPORT_UNITS = SUPPORT_UNITS
_POINT_UNITS = POINT_UNITS
_RING_UNITS = RING_UNITS
_FILL_UNITS = FILL_UNITS
_LIQUID_KINDS = {"ring": (RingFilling, _RING_UNITS, ("node", "m", "k", "xi", "zeta", "R")),
                 "continuum": (LiquidFilling, _FILL_UNITS,
                               ("node", "radius", "length", "filling_ratio", "viscosity"))}
_FILM_UNITS = FILM_UNITS
_COEFF_UNITS = COEFF_UNITS
#: Structure's list names -> the tables of the file.
_LISTS = {"shaft": "shaft", "disks": "disk", "bearings": "bearing", "supports": "support",
          "point_masses": "point_mass"}  # fmt: skip
_LISTS["films"] = "film"


def is_structure_dict(data) -> bool:
    """Whether the tables of a rotor file describe a structure (not the paper's rotor).

    Parameters
    ----------
    data : dict
        The parsed file.

    Returns
    -------
    bool
        True when it has no ``[dimensional]`` / ``[dimensionless]`` table and has nodes,
        shaft elements or any other element array (``[[bearing]]``, not a ``[bearing]`` table).

    Examples
    --------
    >>> is_structure_dict({"dimensional": {}}), is_structure_dict({"shaft": [{}]})
    (False, True)
    """
    if not isinstance(data, dict) or "dimensional" in data or "dimensionless" in data:
        return False
    if isinstance(data.get("bearing"), list):
        return True
    return any(k in data for k in ("nodes", "material", "shaft", "disk", "support",
                                   "point_mass"))  # fmt: skip


# ------------------------------------------------------------------------ values in
def _value(where: str, v, unit: str):
    """A number in SI: a plain number passes, a "number unit" string or quantity converts."""
    if isinstance(v, str):
        try:
            q = Q_(v)
        except (pint.errors.PintError, AttributeError, ValueError, TypeError, SyntaxError,
                AssertionError):  # fmt: skip
            raise ParameterError(f"{where}: {v!r} is not a number with a unit") from None
        if not is_quantity(q):  # a bare number written as text
            raise ParameterError(f"{where}: write the number {v!r} without quotes")
        v = q
    if is_quantity(v):
        if unit == "rad/s":
            return 2.0 * math.pi * speed_to_hz(v, name=where)
        if unit in ("", "rad"):
            try:
                return float(f"{v.to(unit or 'dimensionless').magnitude:.15g}")
            except pint.DimensionalityError:
                raise ParameterError(f"{where}: {v:~} is not dimensionless") from None
        return to_si(v, unit, where)
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise ParameterError(f"{where}: must be a number, got {v!r}")
    try:
        return float(v)
    except OverflowError:
        raise ParameterError(f"{where}: {v} is too large") from None


def _values(where: str, v, unit: str):
    """A number, or a list of numbers (a table), in SI."""
    if isinstance(v, list):
        if not v:
            raise ParameterError(f"{where}: an empty list")
        return [_value(f"{where}[{i}]", x, unit) for i, x in enumerate(v)]
    return _value(where, v, unit)


def _table(where: str, t) -> dict:
    if not isinstance(t, dict):
        raise ParameterError(f"{where}: must be a table, got {type(t).__name__}")
    return t


def _name(where: str, v) -> str:
    if not isinstance(v, str):
        raise ParameterError(f"{where}: must be a name (text), got {v!r}")
    return v


def _flag(where: str, v) -> bool:
    if not isinstance(v, bool):
        raise ParameterError(f"{where}: must be true or false, got {v!r}")
    return v


def _build(where: str, make):
    try:
        return make()
    except ParameterError as exc:
        raise ParameterError(f"{where}: {exc}") from None


def _materials(source: str, data) -> dict[str, Material]:
    out = {"steel": STEEL}
    for name, t in _table(f"{source}: [material]", data).items():
        w = f"{source}: material.{name}"
        _table(w, t)
        check_keys(w, t, _MATERIAL_UNITS, ("E", "rho"))
        kw = {k: _value(f"{w}.{k}", v, _MATERIAL_UNITS[k]) for k, v in t.items()}
        out[name] = _build(w, lambda kw=kw, name=name: Material(name, **kw))
    return out


def _material(where: str, mats: dict, v) -> Material:
    name = _name(where, v)
    if name not in mats:
        check_keys(where, [name], mats, noun="material")
    return mats[name]


def _elements(source: str, data: dict, key: str) -> list[tuple[str, dict]]:
    items = data.get(key, [])
    if not isinstance(items, list):
        raise ParameterError(f"{source}: {key} must be an array of tables [[{key}]]")
    return [(f"{source}: {key}[{i}]", _table(f"{source}: {key}[{i}]", t))
            for i, t in enumerate(items)]  # fmt: skip


def _shaft(where: str, t: dict, mats: dict) -> ShaftElement:
    allowed = ["left", "right", "material", "shear_method", *_SHAFT_UNITS, *_SHAFT_FLAGS]
    check_keys(where, t, allowed, ("left", "right", "d_out"))
    kw = {}
    for k, v in t.items():
        if k in _SHAFT_UNITS:
            kw[k] = _value(f"{where}.{k}", v, "m")
        elif k in _SHAFT_FLAGS:
            kw[k] = _flag(f"{where}.{k}", v)
        elif k == "material":
            kw[k] = _material(f"{where}.material", mats, v)
        else:
            kw[k] = _name(f"{where}.{k}", v)
    return _build(where, lambda: ShaftElement(**kw))


def _disk(where: str, t: dict, mats: dict) -> Disk:
    given = set(t)
    if "width" in given:
        check_keys(where, t, ["node", "material", "tag", "imbalance", "phase", *_DISK_GEOMETRY],
                   ("node", "width", "d_out"))  # fmt: skip
    else:
        check_keys(where, t, ["node", "tag", *_DISK_UNITS], ("node", "m", "Id", "Ip"))
    kw = {}
    for k, v in t.items():
        if k in ("node", "tag"):
            kw[k] = _name(f"{where}.{k}", v)
        elif k == "material":
            kw[k] = _material(f"{where}.material", mats, v)
        else:
            kw[k] = _value(f"{where}.{k}", v, {**_DISK_UNITS, **_DISK_GEOMETRY}[k])
    if "width" in given:
        kw.setdefault("material", STEEL)
        kw.setdefault("d_in", 0.0)
        return _build(where, lambda: Disk.from_geometry(**kw))
    return _build(where, lambda: Disk(**kw))


def _bearing(where: str, t: dict) -> BearingElement:
    check_keys(where, t, ["node", "speeds", "interpolation", "outside", "link", "tag",
                          *COEFFICIENTS], ("node",))  # fmt: skip
    kw = {}
    for k, v in t.items():
        if k in COEFFICIENTS:
            kw[k] = _values(f"{where}.{k}", v, _COEFF_UNITS[k])
        elif k == "speeds":
            if not isinstance(v, list):
                raise ParameterError(f"{where}.speeds: must be a list of speeds")
            kw[k] = _values(f"{where}.speeds", v, "rad/s")
        else:
            kw[k] = _name(f"{where}.{k}", v)
    return _build(where, lambda: BearingElement(**kw))


def _simple(where: str, t: dict, cls, units: dict, required: tuple[str, ...]):
    name_key = required[0]
    check_keys(where, t, [name_key, *units], required)
    kw = {k: (_name(f"{where}.{k}", v) if k == name_key else _value(f"{where}.{k}", v, units[k]))
          for k, v in t.items()}  # fmt: skip
    return _build(where, lambda: cls(**kw))


def _film_model(where: str, v):
    """A film model: a name (a registered model or a command-line name) or a table."""
    from ..bearings import CHOICES, choose_bearing
    from ..bearings.base import bearing_from_dict, registered_models

    if isinstance(v, str):
        if v in CHOICES and v not in registered_models():
            return choose_bearing(v)
        if v not in registered_models():
            check_keys(where, [v], sorted(set(registered_models()) | set(CHOICES)),
                       noun="bearing model")  # fmt: skip
        return bearing_from_dict({"model": v}, where)
    return bearing_from_dict(_table(where, v), where)


def _film(where: str, t: dict) -> FilmBearingStation:
    check_keys(where, t, ["node", "model", "link", "tag", *_FILM_UNITS], ("node", *_FILM_UNITS))
    kw = {}
    for k, v in t.items():
        if k in _FILM_UNITS:
            kw[k] = _value(f"{where}.{k}", v, _FILM_UNITS[k])
        elif k == "model":
            kw[k] = _film_model(f"{where}.model", v)
        else:
            kw[k] = _name(f"{where}.{k}", v)
    if "model" not in kw:
        kw["model"] = _film_model(f"{where}.model", "short")
    return _build(where, lambda: FilmBearingStation(**kw))


def _gravity(source: str, v) -> str:
    from .assembly import GRAVITY_OPTIONS

    if not isinstance(v, str) or v not in GRAVITY_OPTIONS:
        check_keys(f"{source}: gravity", [str(v)], GRAVITY_OPTIONS, noun="gravity")
    return v


_REF = re.compile(rf"^Structure: ({'|'.join([*_LISTS, 'rings', 'liquids'])})\[(\d+)\] ?")


def _liquid(where: str, t: dict):
    """A ``[[liquid]]`` table: a RingFilling (kind "ring") or a LiquidFilling ("continuum")."""
    t = _table(where, t)
    kind = t.get("kind")
    if kind not in _LIQUID_KINDS:
        raise ParameterError(f"{where}.kind: must be one of {sorted(_LIQUID_KINDS)}, "
                             f"got {kind!r}")  # fmt: skip
    cls, units, required = _LIQUID_KINDS[kind]
    check_keys(where, t, ["kind", "node", "name", *units], ("kind", *required))
    kw = {k: (_name(f"{where}.{k}", v) if k in ("node", "name")
              else _value(f"{where}.{k}", v, units[k]))
          for k, v in t.items() if k != "kind"}  # fmt: skip
    return _build(where, lambda: cls(**kw))


def structure_from_dict(data: dict, source: str = "rotor") -> Structure:
    """Build a structure from the tables of its TOML form, checking every key.

    Parameters
    ----------
    data : dict
        The parsed file (module docstring).
    source : str, optional
        Where the data came from (the file's name), for the messages.

    Returns
    -------
    Structure

    Raises
    ------
    ParameterError
        Naming the file, the table, its index and the key: an unknown key (with the closest
        allowed one), a missing one, a value of the wrong kind or unit, or an element the
        structure refuses (a disk at a node no shaft element reaches, ...).

    Examples
    --------
    >>> s = structure_from_dict({"nodes": {"a": 0.0, "b": "1 m"},
    ...                          "shaft": [{"left": "a", "right": "b", "d_out": "50 mm"}],
    ...                          "bearing": [{"node": "a", "kxx": "1 MN/m"},
    ...                                      {"node": "b", "kxx": 1e6}]})
    >>> s.n_dof, s.bearings[0].kxx
    (8, 1000000.0)
    >>> structure_from_dict({"nodes": {}, "shaft": [{"left": "a", "rigth": "b"}]}, "r.toml")
    Traceback (most recent call last):
    ...
    liquidrotor.errors.ParameterError: r.toml: shaft[0]: unknown key 'rigth' (did you mean \
'right'?); allowed: d_in, d_in_right, d_out, d_out_right, gyroscopic, left, material, \
right, rotary_inertia, shear, shear_method
    """
    if not isinstance(data, dict):
        raise ParameterError(f"{source}: a rotor file holds tables, got {type(data).__name__}")
    check_keys(source, data, TABLES, ("nodes", "shaft"))
    if not isinstance(data.get("description", ""), str):
        raise ParameterError(f"{source}: description must be text")
    nodes = []
    for name, z in _table(f"{source}: [nodes]", data["nodes"]).items():
        w = f"{source}: nodes.{name}"
        nodes.append(_build(w, lambda name=name, z=z, w=w: Node(name, _value(w, z, "m"))))
    mats = _materials(source, data.get("material", {}))
    shaft = [_shaft(w, t, mats) for w, t in _elements(source, data, "shaft")]
    disks = [_disk(w, t, mats) for w, t in _elements(source, data, "disk")]
    bearings = [_bearing(w, t) for w, t in _elements(source, data, "bearing")]
    supports = [_simple(w, t, Support, _SUPPORT_UNITS, ("name", "m", "kxx"))
                for w, t in _elements(source, data, "support")]  # fmt: skip
    points = [_simple(w, t, PointMass, _POINT_UNITS, ("node", "m"))
              for w, t in _elements(source, data, "point_mass")]  # fmt: skip
    liquids = [_liquid(w, t) for w, t in _elements(source, data, "liquid")]
    rings = [e for e in liquids if isinstance(e, RingFilling)]
    fills = [e for e in liquids if isinstance(e, LiquidFilling)]
    at = {"rings": [i for i, e in enumerate(liquids) if isinstance(e, RingFilling)],
          "liquids": [i for i, e in enumerate(liquids) if isinstance(e, LiquidFilling)]}
    films = [_film(w, t) for w, t in _elements(source, data, "film")]
    gravity = _gravity(source, data.get("gravity", "across"))
    try:
        return Structure(nodes, shaft, disks, bearings, supports, points, films=films,
                         rings=rings, liquids=fills, gravity=gravity)  # fmt: skip
    except ParameterError as exc:
        msg = str(exc)
        m = _REF.match(msg)
        if m and m.group(1) in at:
            msg = f"liquid[{at[m.group(1)][int(m.group(2))]}]: {msg[m.end():]}"
        elif m:
            msg = f"{_LISTS[m.group(1)]}[{m.group(2)}]: {msg[m.end():]}"
        elif msg.startswith("Structure: nodes["):
            msg = "nodes" + msg[len("Structure: nodes"):]
        raise ParameterError(f"{source}: {msg}") from None


# ------------------------------------------------------------------------ values out
def _material_dict(m: Material) -> dict:
    d = {"E": m.E, "rho": m.rho}
    if m.poisson is not None:
        d["poisson"] = m.poisson
    else:
        d["G_s"] = m.G_s
    return d


def _shaft_dict(e: ShaftElement) -> dict:
    d = {"left": e.left, "right": e.right, "d_out": e.d_out}
    if e.d_in != 0.0:
        d["d_in"] = e.d_in
    if e.d_out_right != e.d_out:
        d["d_out_right"] = e.d_out_right
    if e.d_in_right != e.d_in:
        d["d_in_right"] = e.d_in_right
    if e.material != STEEL:
        d["material"] = e.material.name
    for k in _SHAFT_FLAGS:
        if not getattr(e, k):
            d[k] = False
    if e.shear_method != "cowper":
        d["shear_method"] = e.shear_method
    return d


def _coefficient(v):
    return list(v) if isinstance(v, tuple) else v


def _bearing_dict(b: BearingElement) -> dict:
    d = {"node": b.node}
    for k in COEFFICIENTS:
        v = getattr(b, k)
        same = {"kyy": "kxx", "cyy": "cxx"}.get(k)
        if (same and v == getattr(b, same)) or (not same and k != "kxx" and v == 0.0):
            continue
        d[k] = _coefficient(v)
    if b.speeds is not None:
        d["speeds"] = list(b.speeds)
    if b.interpolation != "linear":
        d["interpolation"] = b.interpolation
    if b.outside != "hold":
        d["outside"] = b.outside
    if b.link is not None:
        d["link"] = b.link
    if b.tag != f"bearing@{b.node}":
        d["tag"] = b.tag
    return d


def _disk_dict(d: Disk) -> dict:
    out = {"node": d.node, "m": d.m, "Id": d.Id, "Ip": d.Ip}
    if d.imbalance != 0.0:
        out["imbalance"] = d.imbalance
    if d.phase != 0.0:
        out["phase"] = d.phase
    if d.tag != f"disk@{d.node}":
        out["tag"] = d.tag
    return out


def _support_dict(s: Support) -> dict:
    d = {"name": s.name, "m": s.m, "kxx": s.kxx}
    for k, same in (("kyy", "kxx"), ("cxx", None), ("cyy", "cxx"), ("m_y", "m")):
        v = getattr(s, k)
        if v != (getattr(s, same) if same else 0.0):
            d[k] = v
    return d


def structure_to_dict(structure: Structure) -> dict:
    """The tables of a structure's TOML form (SI floats; defaults left out).

    Parameters
    ----------
    structure : Structure
        The structure.

    Returns
    -------
    dict
        ``nodes``, ``material`` (when a shaft element is not of the built-in steel),
        ``shaft``, and ``disk``, ``bearing``, ``support``, ``point_mass``, ``film``,
        ``liquid`` (rings, then continuous fillings) when present, ``gravity`` when not
        "across".

    Raises
    ------
    ParameterError
        For two different materials of the same name (the file refers to them by name), or
        a material named "steel" that is not the built-in steel.

    Examples
    --------
    >>> from liquidrotor.structure import Structure, ShaftElement, BearingElement
    >>> s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
    ...               bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)])
    >>> structure_to_dict(s)["bearing"]
    [{'node': 'a', 'kxx': 1000000.0}, {'node': 'b', 'kxx': 1000000.0}]
    >>> structure_from_dict(structure_to_dict(s)).bearings == s.bearings
    True
    """
    if not isinstance(structure, Structure):
        raise ParameterError(f"expected a Structure, got {type(structure).__name__}")
    structure._refuse_lumped("the rotor file", allow=("rings",))
    mats: dict[str, Material] = {}
    for i, e in enumerate(structure.shaft):
        m = e.material
        if m == STEEL:
            continue
        if m.name == "steel" or (m.name in mats and mats[m.name] != m):
            raise ParameterError(
                f"shaft[{i}]: material {m.name!r} differs from another material of that name "
                "(the file names materials uniquely; rename one)"
            )
        mats[m.name] = m
    out: dict = {"nodes": {n.name: n.z for n in structure.nodes}}
    if mats:
        out["material"] = {k: _material_dict(m) for k, m in mats.items()}
    out["shaft"] = [_shaft_dict(e) for e in structure.shaft]
    for key, items, fn in (("disk", structure.disks, _disk_dict),
                           ("bearing", structure.bearings, _bearing_dict),
                           ("support", structure.supports, _support_dict),
                           ("point_mass", structure.point_masses, _point_dict),
                           ("film", structure.films, _film_dict)):  # fmt: skip
        if items:
            out[key] = [fn(e) for e in items]
    liquids = [_ring_dict(r) for r in structure.rings]
    liquids += [_fill_dict(f) for f in structure.liquids]
    if liquids:
        out["liquid"] = liquids
    if structure.gravity != "across":
        out["gravity"] = structure.gravity
    return out


def _ring_dict(r: RingFilling) -> dict:
    d = {"kind": "ring", "node": r.node, "m": r.m, "k": r.k, "xi": r.xi, "zeta": r.zeta,
         "R": r.R}  # fmt: skip
    d.update({k: getattr(r, k) for k in ("J", "k2") if getattr(r, k)})
    if r.name != f"ring_{r.node}":
        d["name"] = r.name
    return d


def _fill_dict(f: LiquidFilling) -> dict:
    d = {"kind": "continuum", "node": f.node}
    d.update({k: getattr(f, k) for k in _FILL_UNITS})
    if f.name != f"liquid_{f.node}":
        d["name"] = f.name
    return d


def _film_dict(st: FilmBearingStation) -> dict:
    d = {"node": st.node}
    model = _film_model_dict(st)
    if model != "short":
        d["model"] = model
    d.update({k: getattr(st, k) for k in _FILM_UNITS})
    if st.link is not None:
        d["link"] = st.link
    if st.tag != f"film@{st.node}":
        d["tag"] = st.tag
    return d


def _film_model_dict(st: FilmBearingStation):
    """The model's name, or its table with the fields that differ from its defaults."""
    m = st.model
    table = m.to_dict()
    try:  # the default instance, completed with this station's geometry
        base = type(m)().complete(units="SI", B_over_R=st.B / st.R, R_over_C=st.R / st.C)
        default = base.to_dict()
    except (TypeError, ValueError):  # a model without defaults: every field is written
        default = {"model": m.model}
    extra = {k: v for k, v in table.items() if k != "model" and default.get(k) != v}
    return {"model": m.model, **extra} if extra else m.model


def _point_dict(p: PointMass) -> dict:
    d = {"node": p.node, "m": p.m}
    if p.m_y != p.m:
        d["m_y"] = p.m_y
    return d
