"""Element parameters of a general rotor named by paths: ``bearing.2.kxx``, ``disk.bowl.m``.

A path reads ``<table>.<element>.<field>``:

* ``<table>`` is the name of the element's table in the rotor file (``node``, ``material``,
  ``shaft``, ``disk``, ``bearing``, ``support``, ``point_mass``, ``film``, ``spring``,
  ``damper``, ``liquid``) or the name of the :class:`~liquidrotor.structure.Structure`'s list
  (``nodes``, ``disks``, ``bearings``, ``supports``, ``point_masses``, ``films``, ``springs``,
  ``dampers``, ``rings``);
* ``<element>`` is its index in that list (from 0, in the order of the file) or a name: the
  node it sits on or its tag (disks, bearings, films, dampers), its name (nodes, materials,
  supports, liquid rings, also by their node), ``<left>-<right>`` for a shaft element, the tag
  of a spring. A name that fits several elements is refused: use the index;
* ``<field>`` is a numeric field of the element (its constructor's parameter of that name).

Values are SI numbers or text / pint quantities with units (``"0.12 mm"``,
``lr.Q_(80, "um")``), converted to the field's unit (:data:`TABLES` lists them). A material
path changes that material in every shaft element made of it. A field that defaults to another
follows it when the two are equal, as leaving it out of the file does: replacing ``kxx`` of an
isotropic bearing (``kyy == kxx``) replaces ``kyy`` too; likewise ``cyy``/``cxx``, ``m_y``/``m``
and a cylindrical shaft element's right-end diameters. Replacing a film's geometry completes its
model again for the new ratios (a finite bearing takes the new B / R).

:func:`replace` builds a new, validated structure (the input is unchanged); every refusal is a
:class:`~liquidrotor.errors.ParameterError` that names the path and what is wrong, with the
closest known table, name or field.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from ..bearings.base import BearingModel
from ..errors import ParameterError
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
from .material import Material
from .planar import Damper, RingFilling, Spring
from .shaft import ShaftElement
from .stations import BearingElement, Support

__all__ = ["TABLES", "PathTable", "get", "paths", "replace", "unit_of", "value"]


@dataclass(frozen=True)
class PathTable:
    """One table of element paths: its names, the elements and their numeric fields.

    Parameters
    ----------
    name : str
        The table's name in paths and rotor files (``bearing``).
    attr : str or None
        The :class:`~liquidrotor.structure.Structure` list it reads (``bearings``); None for
        materials, which are collected from the shaft elements.
    cls : type
        The element class.
    units : dict
        Numeric field -> SI unit (``""``: dimensionless).
    names : callable
        Element -> the names it may be called by in a path.

    Examples
    --------
    >>> TABLES["film"].attr, TABLES["film"].units["C"]
    ('films', 'm')
    """

    name: str
    attr: str | None
    cls: type
    units: dict
    names: Callable


_FILL_PATH_UNITS = {k: u for k, u in FILL_UNITS.items() if k not in ("mass", "density")}
_TABLE_LIST = (
    PathTable("node", "nodes", Node, {"z": "m"}, lambda e: (e.name,)),
    PathTable("material", None, Material, MATERIAL_UNITS, lambda e: (e.name,)),
    PathTable("shaft", "shaft", ShaftElement, SHAFT_UNITS, lambda e: (f"{e.left}-{e.right}",)),
    PathTable("disk", "disks", Disk, DISK_UNITS, lambda e: (e.node, e.tag)),
    PathTable("bearing", "bearings", BearingElement, COEFF_UNITS, lambda e: (e.node, e.tag)),
    PathTable("support", "supports", Support, SUPPORT_UNITS, lambda e: (e.name,)),
    PathTable("point_mass", "point_masses", PointMass, POINT_UNITS, lambda e: (e.node,)),
    PathTable("film", "films", FilmBearingStation, FILM_UNITS, lambda e: (e.node, e.tag)),
    PathTable("spring", "springs", Spring, {"k": "N/m", "c": "N*s/m"}, lambda e: (e.tag,)),
    PathTable("damper", "dampers", Damper, {"c": "N*s/m"}, lambda e: (e.node, e.tag)),
    PathTable("liquid", "rings", RingFilling, RING_UNITS, lambda e: (e.node, e.name)),
    # a filling's mass follows its volume (the same density): not a path of its own
    PathTable("filling", "liquids", LiquidFilling, _FILL_PATH_UNITS, lambda e: (e.node, e.name)),
)  # fmt: skip
#: The tables of paths by name, with their elements' numeric fields and units.
TABLES: dict[str, PathTable] = {t.name: t for t in _TABLE_LIST}
_ALIASES = {t.attr: t.name for t in _TABLE_LIST if t.attr and t.attr != t.name}
_ALIASES["materials"] = "material"
#: Fields that default to another and follow it while they are equal (module docstring).
_FOLLOWERS = {"kyy": "kxx", "cyy": "cxx", "m_y": "m", "d_out_right": "d_out",
              "d_in_right": "d_in"}  # fmt: skip
#: Fields of a film's model that the station supplies (completed again on a new geometry).
_STATION_RATIOS = ("B_over_R", "R_over_C")


def _near(word: str, known) -> str:
    near = difflib.get_close_matches(str(word), [str(k) for k in known], n=1)
    return f" (did you mean {near[0]!r}?)" if near else ""


def _materials(structure: Structure) -> list[Material]:
    out: list[Material] = []
    for e in structure.shaft:
        if e.material not in out:
            out.append(e.material)
    return out


def _elements(structure: Structure, table: PathTable) -> list:
    return _materials(structure) if table.attr is None else list(getattr(structure, table.attr))


@dataclass(frozen=True)
class _Target:
    path: str
    table: PathTable
    index: int
    element: object
    field: str


def _resolve(structure: Structure, path) -> _Target:
    """The table, element and field a path names (ParameterError naming it otherwise)."""
    if not isinstance(structure, Structure):
        raise ParameterError(f"expected a Structure, got {type(structure).__name__}")
    if not isinstance(path, str):
        raise ParameterError(f"a parameter path must be text, got {path!r}")
    parts = path.split(".")
    if len(parts) < 3 or not all(parts):
        raise ParameterError(
            f"parameter path {path!r} must read <table>.<index or name>.<field> "
            "(e.g. 'bearing.0.kxx', 'film.0.C', 'disk.bowl.m')"
        )
    key, token, field = parts[0], ".".join(parts[1:-1]), parts[-1]
    name = _ALIASES.get(key, key)
    if name not in TABLES:
        raise ParameterError(f"{path}: unknown table {key!r}{_near(key, TABLES)}; tables: "
                             f"{', '.join(TABLES)}")  # fmt: skip
    table = TABLES[name]
    items = _elements(structure, table)
    plural = table.attr or "materials"
    if not items:
        raise ParameterError(f"{path}: the rotor has no {name} elements ({plural} is empty)")
    if token.isdigit():
        index = int(token)
        if index >= len(items):
            raise ParameterError(f"{path}: index {index} is out of range: the rotor has "
                                 f"{len(items)} {plural} (0..{len(items) - 1})")  # fmt: skip
    else:
        hits = [i for i, e in enumerate(items) if token in table.names(e)]
        if not hits:
            known = sorted({n for e in items for n in table.names(e)})
            raise ParameterError(f"{path}: no {name} named {token!r}{_near(token, known)}; "
                                 f"names: {', '.join(known)}")  # fmt: skip
        if len(hits) > 1:
            where = ", ".join(f"{name}.{i}" for i in hits)
            raise ParameterError(f"{path}: {token!r} names {len(hits)} {plural} ({where}): "
                                 "give the index")  # fmt: skip
        index = hits[0]
    if field not in table.units:
        raise ParameterError(f"{path}: unknown field {field!r}{_near(field, table.units)}; the "
                             f"numeric fields of a {name}: {', '.join(table.units)}")  # fmt: skip
    return _Target(path, table, index, items[index], field)


def unit_of(path: str) -> str:
    """The SI unit of a path's field, from the path alone (no rotor needed).

    Parameters
    ----------
    path : str
        ``<table>.<index or name>.<field>``.

    Returns
    -------
    str
        The pint unit of the field (``""`` for a dimensionless one).

    Raises
    ------
    ParameterError
        For a path that does not name a known table and field.

    Examples
    --------
    >>> unit_of("film.0.C"), unit_of("bearing.journal_A.kxy"), unit_of("filling.bowl.filling_ratio")
    ('m', 'N/m', '')
    """
    parts = str(path).split(".")
    table = TABLES.get(_ALIASES.get(parts[0], parts[0])) if len(parts) >= 3 else None
    if table is None or parts[-1] not in table.units:
        raise ParameterError(f"{path!r} names no table and field of a general rotor "
                             "(<table>.<index or name>.<field>, e.g. 'film.0.C')")  # fmt: skip
    return table.units[parts[-1]]


def _si(where: str, v, unit: str) -> float:
    from .toml_form import _value  # one conversion of numbers with units for files and paths

    return _value(where, v, unit)


def value(structure: Structure, path: str, v) -> float | tuple:
    """A value for a path in SI: a number, a text or pint quantity with units, or a list.

    Parameters
    ----------
    structure : Structure
        The rotor (the path is checked against it).
    path : str
        The parameter's path (module docstring).
    v : float, str, pint.Quantity or list
        The value; a list for a bearing coefficient given as a table against speed (as many
        values as its speeds).

    Returns
    -------
    float or tuple of float
        In the field's SI unit.

    Raises
    ------
    ParameterError
        For a path that names nothing, or a value that is not a number in the field's unit.

    Examples
    --------
    >>> from liquidrotor.structure import Structure, ShaftElement, BearingElement
    >>> s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
    ...               bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)])
    >>> value(s, "bearing.b.kxx", "2 MN/m"), value(s, "shaft.0.d_out", "60 mm")
    (2000000.0, 0.06)
    """
    return _value_of(_resolve(structure, path), v)


def _value_of(t: _Target, v) -> float | tuple:
    unit = t.table.units[t.field]
    current = getattr(t.element, t.field)
    if isinstance(current, tuple):  # a coefficient table against speed
        if not isinstance(v, list | tuple) or len(v) != len(current):
            raise ParameterError(
                f"{t.path}: a table against speed ({len(current)} values at the bearing's "
                f"speeds): give a list of {len(current)} values, got {v!r}"
            )
        return tuple(_si(f"{t.path}[{i}]", x, unit) for i, x in enumerate(v))
    out = _si(t.path, v, unit)
    if not math.isfinite(out):
        raise ParameterError(f"{t.path}: must be finite, got {v!r}")
    return out


def get(structure: Structure, path: str) -> float | tuple:
    """The value of an element parameter named by its path, in SI.

    Parameters
    ----------
    structure : Structure
        The rotor.
    path : str
        ``<table>.<index or name>.<field>`` (module docstring).

    Returns
    -------
    float or tuple of float
        The field's value (a tuple for a coefficient table against speed).

    Raises
    ------
    ParameterError
        Naming the path: an unknown table, an index out of range (with the count), a name
        that fits no element or several, an unknown field (with the fields listed).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation, Disk
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "bowl": 0.25, "B": 0.5},
    ...               [ShaftElement("A", "bowl", d_out=0.1), ShaftElement("bowl", "B", d_out=0.1)],
    ...               disks=[Disk("bowl", m=20.0, Id=0.1, Ip=0.2)],
    ...               films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    >>> get(s, "film.1.C"), get(s, "disk.bowl.m"), get(s, "material.steel.E")
    (0.0001, 20.0, 211000000000.0)
    >>> get(s, "film.2.C")
    Traceback (most recent call last):
    ...
    liquidrotor.errors.ParameterError: film.2.C: index 2 is out of range: the rotor has 2 \
films (0..1)
    """
    t = _resolve(structure, path)
    if isinstance(t.element, Material) and t.field == "poisson":
        return t.element.nu  # also of a material given by its shear modulus
    return getattr(t.element, t.field)


def _uncompleted(model: BearingModel) -> BearingModel:
    """The model without the ratios its station filled in (and so for a wrapped film)."""
    names = {f.name for f in dataclasses.fields(model)} if dataclasses.is_dataclass(model) else ()
    changes = {k: None for k in _STATION_RATIOS if k in names and getattr(model, k) is not None}
    inner = getattr(model, "film", None)
    if "film" in names and isinstance(inner, BearingModel):
        changes["film"] = _uncompleted(inner)
    return dataclasses.replace(model, **changes) if changes else model


def _rebuilt(element, fields: dict, where: str):
    """The element with new field values (followers follow, a film's model completes again)."""
    changes = dict(fields)
    for follower, leader in _FOLLOWERS.items():
        if (leader in changes and follower not in changes and hasattr(element, follower)
                and getattr(element, follower) == getattr(element, leader)):  # fmt: skip
            changes[follower] = None
    if isinstance(element, Material):  # given by one of G_s and poisson: keep that one
        if "G_s" in changes:
            changes["poisson"] = None
        elif "poisson" in changes or element.poisson is not None:
            changes["G_s"] = None
    if isinstance(element, FilmBearingStation) and {"R", "B", "C"} & set(changes):
        changes["model"] = _uncompleted(element.model)
    if isinstance(element, LiquidFilling) and {"radius", "length", "filling_ratio"} & set(changes):
        changes["mass"] = None  # the same liquid (its density) fills the new volume
    try:
        return dataclasses.replace(element, **changes)
    except ParameterError as exc:
        raise ParameterError(f"{where}: {exc}") from None


def _describe(changed: dict[str, object]) -> str:
    return ", ".join(f"{p} = {v!r}" for p, v in changed.items())


def replace(structure: Structure, changes: Mapping[str, object]) -> Structure:
    """A new structure with element parameters replaced, named by their paths.

    Parameters
    ----------
    structure : Structure
        The rotor (unchanged).
    changes : mapping of str to value
        Path -> new value: SI numbers, text or pint quantities with units (``"0.12 mm"``),
        lists for coefficient tables against speed.

    Returns
    -------
    Structure
        Validated as any structure is.

    Raises
    ------
    ParameterError
        Naming the path: what :func:`get` refuses, a value that is not a number in the
        field's unit, one field named by two paths, or a value the element or the structure
        refuses (a negative stiffness, an inner diameter above the outer one, ...).

    Examples
    --------
    >>> import liquidrotor as lr
    >>> from liquidrotor.structure import Structure, ShaftElement, FilmBearingStation
    >>> b = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    >>> s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
    ...               films=[FilmBearingStation("A", **b, tag="journal_A"),
    ...                      FilmBearingStation("B", **b)])
    >>> t = replace(s, {"film.journal_A.C": "0.12 mm", "film.B.eta": lr.Q_(50, "mPa s")})
    >>> t.films[0].C, t.films[1].eta, s.films[0].C
    (0.00012, 0.05, 0.0001)
    >>> replace(s, {"film.0.CC": 1e-4})
    Traceback (most recent call last):
    ...
    liquidrotor.errors.ParameterError: film.0.CC: unknown field 'CC' (did you mean 'C'?); \
the numeric fields of a film: R, B, C, eta
    """
    if not isinstance(changes, Mapping):
        raise ParameterError(f"replace: changes must map paths to values, got {changes!r}")
    grouped: dict[tuple[str, int], dict[str, float | tuple]] = {}
    where: dict[tuple[str, int], dict[str, object]] = {}
    seen: dict[tuple[str, int, str], str] = {}
    elements = {}
    for path, v in changes.items():
        t = _resolve(structure, path)
        key = (t.table.name, t.index)
        if (*key, t.field) in seen:
            raise ParameterError(f"{path}: the same parameter as {seen[(*key, t.field)]}: "
                                 "give it once")  # fmt: skip
        seen[(*key, t.field)] = path
        grouped.setdefault(key, {})[t.field] = _value_of(t, v)
        where.setdefault(key, {})[path] = v
        elements[key] = t.element
    lists = {t.attr: list(getattr(structure, t.attr)) for t in _TABLE_LIST if t.attr}
    swapped = {}
    for key, fields in grouped.items():
        new = _rebuilt(elements[key], fields, _describe(where[key]))
        if key[0] == "material":
            swapped[id(elements[key])] = (elements[key], new)
        else:
            lists[TABLES[key[0]].attr][key[1]] = new
    if swapped:
        for old, new in swapped.values():
            lists["shaft"] = [dataclasses.replace(e, material=new) if e.material == old else e
                              for e in lists["shaft"]]  # fmt: skip
    try:
        return dataclasses.replace(structure, **lists)
    except ParameterError as exc:
        raise ParameterError(f"{_describe(dict(changes))}: {exc}") from None


def paths(structure: Structure) -> tuple[str, ...]:
    """Every numeric element parameter of a structure as a path (for help texts).

    Parameters
    ----------
    structure : Structure
        The rotor.

    Returns
    -------
    tuple of str
        ``<table>.<index>.<field>`` (nodes and materials by name), in the order of the tables
        and of the elements; of a material the one of G_s and poisson it was given by.

    Raises
    ------
    ParameterError
        For something that is not a Structure.

    Examples
    --------
    >>> from liquidrotor.structure import Structure, ShaftElement, BearingElement
    >>> s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
    ...               bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)])
    >>> [p for p in paths(s) if p.startswith(("node", "shaft"))]
    ['node.a.z', 'node.b.z', 'shaft.0.d_out', 'shaft.0.d_in', 'shaft.0.d_out_right', \
'shaft.0.d_in_right']
    >>> len(paths(s))  # 2 nodes, E rho G_s of steel, 4 diameters, 2 x 8 coefficients
    25
    """
    if not isinstance(structure, Structure):
        raise ParameterError(f"expected a Structure, got {type(structure).__name__}")
    out = []
    for t in _TABLE_LIST:
        for i, e in enumerate(_elements(structure, t)):
            label = e.name if t.name in ("node", "material") else str(i)
            given = [f for f in t.units if getattr(e, f) is not None]
            if isinstance(e, Material) and e.poisson is not None:
                given.remove("G_s")  # derived from E and poisson
            out += [f"{t.name}.{label}.{f}" for f in given]
    return tuple(out)
