"""Rotor files (TOML) and result files (NetCDF).

A rotor file holds exactly one of two tables::

    description = "optional free text"

    [dimensional]          # SI units, the fields of liquidrotor.Dimensional
    m_B = 0.1
    ...

or ``[dimensionless]`` with the fields of :class:`~liquidrotor.Dimensionless`, and
optionally a ``[bearing]`` table (``model = "short" | "finite" | "linear" | "rigid"`` and
the fields of that model, :mod:`liquidrotor.bearings`; short when absent) and a ``[contact]``
table that adds the bearing wall (:class:`~liquidrotor.bearings.ContactBearing`).
A file with arrays of element tables (``[nodes]``, ``[material.<name>]``, ``[[shaft]]``,
``[[disk]]``, ``[[bearing]]``, ``[[support]]``, ``[[point_mass]]``) is a general rotor and
loads as a :class:`~liquidrotor.structure.Structure` (:mod:`liquidrotor.structure.toml_form`);
:func:`read_ross` and :func:`write_ross` read and write ROSS's rotor files
(:mod:`liquidrotor.structure.ross`: the axis mapping and what is refused).
Unknown or missing keys are errors; floats are written with ``repr`` so that a
round trip is exact. Result files are written to a temporary name and renamed
when complete, so no half-written file is left behind.
"""

from __future__ import annotations

import dataclasses
import os
import shutil
import tempfile
import tomllib
from pathlib import Path
from typing import TYPE_CHECKING

import tomli_w

from .bearings import bearing_to_dict
from .bearings.base import bearing_from_tables
from .errors import OutputLocationError, OutputWriteError, ParameterError, check_keys, shown
from .files import PART, atomic_write, process_alive, remove_stale_temporaries
from .model.fill import DimensionlessFill, LiquidFill
from .model.parameters import Dimensional, Dimensionless, numeric_fields

if TYPE_CHECKING:  # the structure package (scipy) is imported when a structure is read
    from .structure import Structure

__all__ = [
    "fill_from_dict",
    "fill_to_dict",
    "load_fill",
    "load_rotor",
    "prepare_output_dir",
    "process_alive",
    "read_ross",
    "read_toml",
    "remove_stale_parts",
    "rotor_attrs",
    "rotor_from_dict",
    "rotor_to_dict",
    "save_fill",
    "save_rotor",
    "write_csv",
    "write_netcdf",
    "write_ross",
]

_TABLES = {"dimensional": Dimensional, "dimensionless": Dimensionless}
#: Largest TOML file read (a rotor file is ~1 kB, a sweep spec a few kB).
MAX_TOML_BYTES = 1_000_000


def _field_names(cls) -> tuple[set[str], set[str]]:
    names = set(numeric_fields(cls))
    required = {
        f.name
        for f in dataclasses.fields(cls)
        if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
    }
    return names, required


def rotor_to_dict(rotor: Dimensional | Dimensionless) -> dict:
    """The rotor as ``{"dimensional": {...}}`` or ``{"dimensionless": {...}}`` (no None values).

    Parameters
    ----------
    rotor : Dimensional or Dimensionless
        The rotor.

    Returns
    -------
    dict
        The tables of a rotor file: ``{"dimensional": {...}, "bearing": {...}}``.

    Raises
    ------
    TypeError
        For anything but a rotor.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> d = rotor_to_dict(presets.paper())
    >>> sorted(d), d["bearing"]
    (['bearing', 'dimensional'], {'model': 'short'})
    """
    for key, cls in _TABLES.items():
        if isinstance(rotor, cls):
            values = {
                n: getattr(rotor, n) for n in numeric_fields(cls) if getattr(rotor, n) is not None
            }
            return {key: values, **rotor.bearing.to_tables()}
    raise TypeError(f"expected Dimensional or Dimensionless, got {type(rotor).__name__}")


def rotor_attrs(rotor: Dimensional | Dimensionless) -> dict:
    """Flat ``rotor_<name>`` attributes for a result file (the bearing as a JSON string).

    Parameters
    ----------
    rotor : Dimensional or Dimensionless
        The rotor.

    Returns
    -------
    dict
        ``rotor_<field>`` -> value, and ``rotor_bearing`` as JSON.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> rotor_attrs(presets.paper())["rotor_bearing"]
    '{"model": "short"}'
    """
    import json

    d = rotor_to_dict(rotor)
    (values,) = (v for k, v in d.items() if k in _TABLES)
    out = {f"rotor_{k}": v for k, v in values.items()}
    out["rotor_bearing"] = json.dumps(bearing_to_dict(rotor.bearing))
    return out


def rotor_from_dict(data: dict, source: str = "rotor") -> Dimensional | Dimensionless:
    """Build a rotor from the dictionary form of a rotor file, checking every key.

    Parameters
    ----------
    data : dict
        ``{"dimensional": {...}}`` or ``{"dimensionless": {...}}``, optionally ``"bearing"``
        (a table) and ``"description"`` (text), as :func:`rotor_to_dict` gives.
    source : str
        Where the data came from (the file name), for the messages.

    Returns
    -------
    Dimensional or Dimensionless

    Raises
    ------
    ParameterError
        Naming the file, the table and the key, and what is allowed.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> rotor_from_dict(rotor_to_dict(presets.paper())) == presets.paper()
    True
    """
    if not isinstance(data, dict):
        raise ParameterError(f"{source}: a rotor file holds tables, got {type(data).__name__}")
    check_keys(source, data, [*_TABLES, "description", "bearing", "contact"])
    tables = [k for k in _TABLES if k in data]
    if len(tables) != 1:
        raise ParameterError(
            f"{source}: needs exactly one of the tables [dimensional] or [dimensionless], "
            f"found {tables or 'none'}"
        )
    if not isinstance(data.get("description", ""), str):
        raise ParameterError(f"{source}: description must be text")
    key = tables[0]
    cls = _TABLES[key]
    table = data[key]
    if not isinstance(table, dict):
        raise ParameterError(f"{source}: [{key}] must be a table")
    names, required = _field_names(cls)
    check_keys(f"{source}: [{key}]", table, names, required)
    kw = {}
    for k, v in table.items():
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise ParameterError(f"{source}: [{key}] {k} must be a number, got {shown(v)}")
        try:
            kw[k] = float(v)
        except OverflowError:
            raise ParameterError(f"{source}: [{key}] {k} = {shown(v)} is too large") from None
    bearing = bearing_from_tables(data, source)
    if bearing is not None:
        kw["bearing"] = bearing
    try:
        return cls(**kw)
    except ParameterError as exc:  # the wall's groups are checked with the rotor's m, C, g
        where = "[contact]" if "ContactBearing." in str(exc) else f"[{key}]"
        raise ParameterError(f"{source}: {where} {exc}") from None


def read_toml(path: str | os.PathLike, what: str = "file") -> dict:
    """Parse a TOML file; every way it can be unreadable is a ParameterError naming the file.

    Parameters
    ----------
    path : path
        The file.
    what : str
        What the file is, for the messages ("rotor file", "sweep spec", ...).

    Returns
    -------
    dict
        The parsed tables.

    Raises
    ------
    FileNotFoundError
        If there is no such file.
    ParameterError
        If it is too large, not UTF-8 text, not valid TOML or nested too deeply.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "x.toml"
    >>> _ = f.write_bytes(b"a = \\xff")
    >>> try:
    ...     read_toml(f)
    ... except ParameterError as exc:
    ...     print("refused:", "UTF-8" in str(exc))
    refused: True
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{what} not found: {path}")
    if path.stat().st_size > MAX_TOML_BYTES:
        raise ParameterError(f"{path}: {what} larger than {MAX_TOML_BYTES // 1000} kB")
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ParameterError(f"{path}: {what} is not UTF-8 text ({exc.reason})") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError(f"{path}: not valid TOML: {exc}") from None
    except RecursionError:
        raise ParameterError(f"{path}: not valid TOML: nested too deeply") from None


def _is_structure_dict(data) -> bool:
    """Whether a file's tables describe a structure (the structure package loads only then)."""
    if isinstance(data, dict) and ("dimensional" in data or "dimensionless" in data):
        return False
    from .structure.toml_form import is_structure_dict

    return is_structure_dict(data)


def _is_ross_dict(data) -> bool:
    """Whether a parsed file is a ROSS rotor file (``ross.Rotor.save``'s TOML).

    Parameters
    ----------
    data : dict
        The parsed file.

    Returns
    -------
    bool
        True when it names a ``ross_version`` or holds ROSS's element tables
        (``"ShaftElement_..."``, ``"DiskElement_..."``, ``"BearingElement_..."``).

    Examples
    --------
    >>> _is_ross_dict({"ross_version": "1.5.0"}), _is_ross_dict({"dimensional": {}})
    (True, False)
    """
    if not isinstance(data, dict) or "dimensional" in data or "dimensionless" in data:
        return False
    return "ross_version" in data or any(
        isinstance(k, str) and k.split("_", 1)[0].endswith("Element") for k in data)


def load_rotor(path: str | os.PathLike) -> Dimensional | Dimensionless | Structure:
    """Read a rotor from a TOML file.

    Parameters
    ----------
    path : str or path
        The TOML file (see the module docstring).

    Returns
    -------
    Dimensional, Dimensionless or Structure
        The paper's rotor (``[dimensional]`` / ``[dimensionless]``), or a general rotor
        (arrays of element tables, :mod:`liquidrotor.structure.toml_form`, or a ROSS rotor
        file, read as :func:`read_ross` reads it).

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    ParameterError
        On a TOML syntax error, an unknown or missing key, or an invalid value.

    Examples
    --------
    >>> from liquidrotor import presets
    >>> load_rotor(presets.paper_toml()).is_filled
    True
    """
    data = read_toml(path, "rotor file")
    if _is_ross_dict(data):
        from .structure.ross import structure_from_ross

        return structure_from_ross(data, str(path))
    if _is_structure_dict(data):
        from .structure.toml_form import structure_from_dict

        return structure_from_dict(data, source=str(path))
    return rotor_from_dict(data, source=str(path))


def remove_stale_parts(folder: str | os.PathLike) -> list[Path]:
    """Delete this package's temporary files whose writing process is gone (nothing else).

    The same as :func:`liquidrotor.files.remove_stale_temporaries`: only files named
    ``.<name>.lrtmp.<pid>.<random>.part`` by :func:`liquidrotor.files.atomic_write` are
    recognised; a user's ``.notes.part`` is kept.

    Parameters
    ----------
    folder : path
        The folder to clean (not recursive).

    Returns
    -------
    list of Path
        The files removed.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / ".runup.nc.lrtmp.999999999.abc12345.part").write_text("half")
    >>> [p.name for p in remove_stale_parts(d)]
    ['.runup.nc.lrtmp.999999999.abc12345.part']
    """
    return remove_stale_temporaries(folder)


def prepare_output_dir(path: str | os.PathLike, expected_bytes: int = 0) -> Path:
    """Make sure an output folder can take the results, before any computation starts.

    Creates the folder (and its parents), checks that it is a writable folder with room for
    ``expected_bytes`` (plus 10 %), and removes the temporary files that interrupted earlier
    runs left behind (so that they are never read as results).

    Parameters
    ----------
    path : path
        The output folder (relative paths resolve against the working directory).
    expected_bytes : int, optional
        Estimated size of what will be written.

    Returns
    -------
    Path
        The folder.

    Raises
    ------
    OutputLocationError
        If the path is a file, cannot be created or written, or has too little space left.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> prepare_output_dir(pathlib.Path(tempfile.mkdtemp()) / "results" / "runup").is_dir()
    True
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputLocationError(f"output location {path} exists and is not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=path, prefix=f".write-test.lrtmp.{os.getpid()}.",
                                     suffix=PART)  # fmt: skip
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise OutputLocationError(f"output folder {path} is not writable: {exc.strerror}") from None
    free = shutil.disk_usage(path).free
    if expected_bytes and free < 1.1 * expected_bytes:
        raise OutputLocationError(
            f"output folder {path} has {free / 1e6:.1f} MB free, the results need about "
            f"{expected_bytes / 1e6:.1f} MB"
        )
    remove_stale_parts(path)
    return path


def _atomic_write(path: Path, write) -> None:
    """Write ``path`` atomically; a failure says which file and why (:class:`OutputWriteError`)."""
    try:
        atomic_write(path, write)
    except OSError as exc:
        raise OutputWriteError(_write_failure(path, exc)) from None
    except RuntimeError as exc:  # netCDF4 reports a full disk as "NetCDF: HDF error"
        raise OutputWriteError(_write_failure(path, exc)) from None


def _write_failure(path: Path, exc: BaseException) -> str:
    reason = getattr(exc, "strerror", None) or str(exc)
    if "HDF error" in reason:  # netCDF4 does not say why
        reason += " (the file system refused the write: a full disk or a file size limit)"
    try:
        free = shutil.disk_usage(path.parent).free
        room = f"; {free / 1e3:.0f} kB free in {path.parent}"
    except OSError:
        room = ""
    return f"could not write {path}: {reason}{room}"


def save_rotor(
    rotor: Dimensional | Dimensionless | Structure, path: str | os.PathLike, description: str = ""
) -> Path:
    """Write a rotor to a TOML file (exact round trip with :func:`load_rotor`).

    Parameters
    ----------
    rotor : Dimensional, Dimensionless or Structure
        The rotor (a Structure is written in its TOML form of element tables).
    path : str or path
        The TOML file to write (its folder is created; written atomically).
    description : str, optional
        Free text stored as ``description``.

    Returns
    -------
    Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from liquidrotor import presets
    >>> f = save_rotor(presets.paper(), pathlib.Path(tempfile.mkdtemp()) / "r.toml", "mine")
    >>> load_rotor(f) == presets.paper()
    True
    """
    if not isinstance(rotor, Dimensional | Dimensionless):
        from .structure import Structure
        from .structure.toml_form import structure_to_dict

        if isinstance(rotor, Structure):
            return _write_toml(structure_to_dict(rotor), path, description)
    units = getattr(type(rotor), "SI_UNITS", None)
    if units is None:  # Dimensionless: Table 1's groups, numbers without units
        units = dict.fromkeys(rotor_to_dict(rotor)["dimensionless"], "dimensionless")
        table = "dimensionless"
    else:
        table = "dimensional"
    return _write_toml(rotor_to_dict(rotor), path, description, {table: units})


def read_ross(path_or_rotor, interpolation: str = "pchip") -> Structure:
    """A general rotor from a ROSS rotor file (``ross.Rotor.save``) or a ``ross.Rotor``.

    ROSS's axes (x horizontal, y up) become the package's (x down, y horizontal):
    x_ours = -y_ROSS, y_ours = x_ROSS, so kxx_ours = kyy_ROSS, kyy_ours = kxx_ROSS,
    kxy_ours = -kyx_ROSS, kyx_ours = -kxy_ROSS (and the same for damping). Bearing and seal
    tables are interpolated exactly through their points (ROSS 2.x smooths them with a
    spline, so its coefficients drift slightly). What cannot be mapped (couplings, gears,
    magnetic, ball, roller or thrust bearings, added mass, axial data, ...) is refused;
    :mod:`liquidrotor.structure.ross` has the details.

    Parameters
    ----------
    path_or_rotor : str, path or ross.Rotor
        The TOML file, or a ROSS rotor object (read by its attributes; ROSS need not be
        imported by this package).
    interpolation : {"pchip", "linear"}, optional
        How bearing and seal tables are interpolated between their points.

    Returns
    -------
    Structure
        Nodes ``n0``, ``n1``, ... numbered as ROSS numbers them.

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    ParameterError
        Naming the element's table for anything that cannot be mapped or is out of range.

    Examples
    --------
    >>> from pathlib import Path
    >>> import liquidrotor as lr
    >>> f = Path(lr.__file__).parents[2] / "tests" / "data" / "ross_compressor_example.toml"
    >>> s = read_ross(f) if f.exists() else None
    >>> s is None or (len(s.node_order), len(s.bearings)) == (56, 14)
    True
    """
    from .structure.ross import ross_rotor_to_dict, structure_from_ross

    if isinstance(path_or_rotor, str | os.PathLike):
        return structure_from_ross(read_toml(path_or_rotor, "ROSS rotor file"),
                                   str(path_or_rotor), interpolation)  # fmt: skip
    return structure_from_ross(ross_rotor_to_dict(path_or_rotor), "ross.Rotor", interpolation)


def write_ross(structure: Structure, path: str | os.PathLike) -> Path:
    """Write a general rotor as a ROSS rotor file that ``ross.Rotor.load`` reads.

    The axes are mapped back (:func:`read_ross`); a support becomes a PointMass on a link
    node with a BearingElement to the ground. ROSS will smooth bearing tables with its spline
    and extrapolate them beyond their ends, where this package holds the end values.

    Parameters
    ----------
    structure : Structure
        The rotor.
    path : str or path
        The TOML file (written atomically).

    Returns
    -------
    Path
        The file written.

    Raises
    ------
    ParameterError
        For what ROSS cannot hold (a shaft element that skips a node, Hutchinson's shear
        coefficient, a disk's imbalance).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from liquidrotor.structure import Structure, ShaftElement, BearingElement
    >>> s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
    ...               bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)])
    >>> f = write_ross(s, pathlib.Path(tempfile.mkdtemp()) / "ross.toml")
    >>> read_ross(f).bearings[1].kxx
    1000000.0
    """
    from .structure import Structure
    from .structure.ross import structure_to_ross

    if not isinstance(structure, Structure):
        raise ParameterError(f"write_ross: expected a Structure, got {type(structure).__name__}")
    return _write_toml(structure_to_ross(structure), path, "")


def _commented(text: str, comments: dict[str, dict[str, str]]) -> str:
    """TOML text with ``# unit`` after each key of the named tables (as a user's file has)."""
    out, table = [], None
    for line in text.splitlines():
        if line.startswith("[") and line.rstrip().endswith("]"):
            table = line.strip()[1:-1]
        key = line.split("=", 1)[0].strip() if "=" in line else None
        unit = comments.get(table, {}).get(key) if key else None
        out.append(f"{line}  # {unit}" if unit else line)
    return "\n".join(out) + "\n"


def _write_toml(data: dict, path: str | os.PathLike, description: str,
                comments: dict[str, dict[str, str]] | None = None) -> Path:  # fmt: skip
    if description:
        data = {"description": description, **data}
    path = Path(path)
    text = _commented(tomli_w.dumps(data), comments or {})

    def write(tmp):
        with open(tmp, "wb") as fh:
            fh.write(text.encode())

    _atomic_write(path, write)
    return path


def write_netcdf(ds, path: str | os.PathLike, complevel: int = 4) -> Path:
    """Save an xarray Dataset as NetCDF atomically (temporary file, then rename).

    Numeric variables are compressed (zlib level ``complevel`` with the byte shuffle; 0 turns
    it off); SI speeds are added beside 1-d ``omega_bar`` variables when the attributes carry
    the rotor's clearance (:func:`liquidrotor.units.with_si_speeds`).

    Parameters
    ----------
    ds : xarray.Dataset
        The result.
    path : str or path
        The file to write (its folder is created).
    complevel : int
        zlib compression level 0..9 of the numeric variables.

    Returns
    -------
    Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib, xarray as xr
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> f = write_netcdf(xr.Dataset({"a": ("x", [1.0, 2.0])}), folder / "a.nc")
    >>> float(xr.open_dataset(f)["a"].sum())
    3.0
    """
    from .units import with_si_speeds

    path = Path(path)
    ds = with_si_speeds(ds)
    enc = {}
    if complevel:
        for name, var in ds.variables.items():
            if var.dtype.kind in "fiucb" and var.ndim > 0:
                enc[name] = {"zlib": True, "complevel": int(complevel), "shuffle": True}
    _atomic_write(path, lambda tmp: ds.to_netcdf(tmp, engine="netcdf4", encoding=enc))
    return path


def write_csv(path: str | os.PathLike, header: list[str], rows) -> Path:
    """Write a table as CSV atomically (a header line, then one line per row; 15 digits).

    Parameters
    ----------
    path : str or path
        The file; written to a temporary file beside it and renamed when complete.
    header : list of str
        Column names (with units, e.g. ``"K_xx [N/m]"``).
    rows : iterable of sequence
        One sequence of values per row; floats are written with 15 significant digits.

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = write_csv(pathlib.Path(tempfile.mkdtemp()) / "t.csv", ["f [Hz]", "eps"],
    ...               [(100.0, 0.25), (200.0, 0.125)])
    >>> p.read_text().splitlines()
    ['f [Hz],eps', '100,0.25', '200,0.125']
    """
    import csv

    path = Path(path)

    def write(tmp):
        with open(tmp, "w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(header)
            for r in rows:
                w.writerow([f"{float(v):.15g}" if isinstance(v, float) else v for v in r])

    _atomic_write(path, write)
    return path


# ------------------------------------------------------------------ liquid fillings
_FILL_TABLES = {"liquid": LiquidFill, "liquid_dimensionless": DimensionlessFill}


def fill_to_dict(fill: LiquidFill | DimensionlessFill) -> dict:
    """The filling as ``{"liquid": {...}}`` or ``{"liquid_dimensionless": {...}}`` (no None).

    A LiquidFill is written with its mass and density (consistent: the round trip is exact).

    Parameters
    ----------
    fill : LiquidFill or DimensionlessFill
        The filling.

    Returns
    -------
    dict
        One table named by the filling's class, its fields without the None ones.

    Raises
    ------
    TypeError
        For anything but a filling.

    Examples
    --------
    >>> from liquidrotor import DimensionlessFill
    >>> fill_to_dict(DimensionlessFill(filling_ratio=0.5, mass=0.3, viscosity=0.0))
    {'liquid_dimensionless': {'filling_ratio': 0.5, 'mass': 0.3, 'viscosity': 0.0}}
    """
    for key, cls in _FILL_TABLES.items():
        if isinstance(fill, cls):
            d = {f.name: getattr(fill, f.name) for f in dataclasses.fields(cls)}
            return {key: {k: v for k, v in d.items() if v is not None}}
    raise TypeError(f"expected LiquidFill or DimensionlessFill, got {type(fill).__name__}")


def fill_from_dict(data: dict, source: str = "fill") -> LiquidFill | DimensionlessFill:
    """Build a filling from the dictionary form of a fill file, checking every key.

    Parameters
    ----------
    data : dict
        The parsed file: one table ``liquid`` or ``liquid_dimensionless``, optionally
        ``description``.
    source : str, optional
        Where the data came from, for messages (the file's name).

    Returns
    -------
    LiquidFill or DimensionlessFill

    Raises
    ------
    ParameterError
        Naming the file, the table and the key (unknown keys with a "did you mean").

    Examples
    --------
    >>> fill_from_dict({"liquid_dimensionless": {"filling_ratio": 0.5, "mass": 0.3,
    ...                                          "viscosity": 0.0}}).mass
    0.3
    >>> fill_from_dict({"liquid": {"radius": 0.05}}, "water.toml")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    liquidrotor.errors.ParameterError: water.toml: [liquid]: missing key(s) filling_ratio, ...y
    """
    if not isinstance(data, dict):
        raise ParameterError(f"{source}: a fill file holds tables, got {type(data).__name__}")
    check_keys(source, data, [*_FILL_TABLES, "description"])
    tables = [k for k in _FILL_TABLES if k in data]
    if len(tables) != 1:
        raise ParameterError(
            f"{source}: needs exactly one of the tables [liquid] (SI) or "
            f"[liquid_dimensionless], found {tables or 'none'}"
        )
    if not isinstance(data.get("description", ""), str):
        raise ParameterError(f"{source}: description must be text")
    key = tables[0]
    cls, table = _FILL_TABLES[key], data[key]
    if not isinstance(table, dict):
        raise ParameterError(f"{source}: [{key}] must be a table")
    required = {f.name for f in dataclasses.fields(cls) if f.default is dataclasses.MISSING}
    check_keys(f"{source}: [{key}]", table, [f.name for f in dataclasses.fields(cls)], required)
    try:
        return cls(**table)
    except ParameterError as exc:
        raise ParameterError(f"{source}: [{key}] {exc}") from None


def load_fill(path: str | os.PathLike) -> LiquidFill | DimensionlessFill:
    """Read a liquid filling from a TOML file.

    The file has a table ``[liquid]`` (SI, the fields of :class:`~liquidrotor.LiquidFill`)
    or ``[liquid_dimensionless]``, optionally ``description``.

    Parameters
    ----------
    path : str or path
        The TOML file (at most 1 MB).

    Returns
    -------
    LiquidFill or DimensionlessFill

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    ParameterError
        On a TOML syntax error, an unknown or missing key, or an invalid value (naming the
        field).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "oil.toml"
    >>> _ = path.write_text("[liquid]\\nradius = 0.05\\nlength = 0.25\\nfilling_ratio = 0.8\\n"
    ...                     "viscosity = 0.05\\ndensity = 900.0\\n")
    >>> round(load_fill(path).mass, 4)  # kg, from the density
    0.6362
    """
    return fill_from_dict(read_toml(path, "fill file"), source=str(path))


def save_fill(fill: LiquidFill | DimensionlessFill, path: str | os.PathLike,
              description: str = "") -> Path:  # fmt: skip
    """Write a liquid filling to a TOML file (exact round trip with :func:`load_fill`).

    Parameters
    ----------
    fill : LiquidFill or DimensionlessFill
        The filling.
    path : str or path
        The file (written atomically).
    description : str, optional
        A line of text stored as the file's ``description``.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    TypeError
        For anything but a filling.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from liquidrotor import LiquidFill
    >>> f = LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3, mass=0.75)
    >>> load_fill(save_fill(f, pathlib.Path(tempfile.mkdtemp()) / "water.toml")) == f
    True
    """
    return _write_toml(fill_to_dict(fill), path, description)
