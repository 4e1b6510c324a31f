"""Tables of the reference pages, generated from the code (no Sphinx needed: the tests use it).

* :func:`rotor_file_rows` - every key of a rotor file and of a fill file: its table, unit,
  default, allowed range and description. Keys, defaults and SI units come from the
  dataclasses (:class:`~liquidrotor.Dimensional` and the registered bearing models), the
  descriptions from their numpydoc ``Parameters`` sections; the units of the bearing models'
  keys and the allowed ranges are written here (:data:`RANGES`, :data:`UNITS`) and checked
  against the validation by ``tests/test_docs.py`` (:data:`PROBES`).
* :func:`sweep_spec_rows` - the keys of a sweep spec, and the analyses with their options and
  outputs (:data:`liquidrotor.analyses.quantities.QUANTITIES`).
* :func:`validation_rows` - the tests: file, test, what it checks (from the docstrings).
* :func:`list_table` - reST ``list-table`` text of rows.
"""

from __future__ import annotations

import ast
import dataclasses
import re
from pathlib import Path

__all__ = [
    "DEFAULTS",
    "PROBES",
    "RANGES",
    "UNITS",
    "api_entries",
    "describe_dataset",
    "list_table",
    "missing_api_entries",
    "numpydoc_parameters",
    "rotor_file_rows",
    "structure_path_rows",
    "sweep_spec_rows",
    "validation_rows",
]

# ------------------------------------------------------------------ docstrings
_SECTION = re.compile(r"^\s*([A-Z][A-Za-z ]+)\n\s*-{3,}\s*$", re.M)


def numpydoc_parameters(doc: str | None) -> dict[str, tuple[str, str]]:
    """The ``Parameters`` section of a numpydoc docstring: name -> (type, description).

    ``a, b : float`` gives both names the entry. Descriptions are joined into one line.
    """
    import inspect

    doc = inspect.cleandoc(doc or "")
    lines = doc.splitlines()
    out: dict[str, tuple[str, str]] = {}
    try:
        start = next(
            i for i in range(len(lines) - 1)
            if lines[i].strip() == "Parameters" and set(lines[i + 1].strip()) == {"-"}
        )  # fmt: skip
    except StopIteration:
        return out
    names: list[str] = []
    kind = ""
    desc: list[str] = []

    def flush():
        for n in names:
            out[n] = (kind, " ".join(desc).strip())

    i = start + 2
    while i < len(lines):
        line = lines[i]
        nxt = lines[i + 1] if i + 1 < len(lines) else ""
        if line.strip() and not line.startswith(" ") and set(nxt.strip()) == {"-"}:
            break  # the next section
        if line.strip() and not line.startswith(" "):
            flush()
            head, _, kind = line.partition(" : ")
            names = [n.strip().lstrip("*") for n in head.split(",") if n.strip()]
            kind = kind.strip()
            desc = []
        elif line.strip():
            desc.append(line.strip())
        i += 1
    flush()
    return out


# ------------------------------------------------------------------ rotor files
#: Allowed values of each key, by table; a key of a table not listed here is an error of the
#: generator (the build fails), so a new parameter cannot go undocumented.
RANGES: dict[str, dict[str, str]] = {
    "dimensional": {
        "m_B": "> 0", "m_D": "> 0", "k_D": "> 0", "d_a": ">= 0", "e_D": ">= 0",
        "R_B": "> 0", "B_B": "> 0 (B_B >= R_B warns: not a short bearing)",
        "C": "> 0 and < R_B / 10 (thin film)", "eta_B": "> 0",
        "m_R": ">= 0 (0: an empty rotor, then omit the ring's keys or set them to 0)",
        "R_R": "> 0", "J_R": "> 0 and <= m_R R_R^2", "k_R": "> 0 (>= 0 when k_R2 > 0)",
        "xi": ">= 0", "zeta": "any", "R_F": "> 0 and < R_R", "g": "> 0",
        "m_e": ">= 0 and <= m_D + m_R", "k_R2": ">= 0",
    },
    "dimensionless": {
        "m_B": "> 0", "m_D": "> 0", "k_D": "> 0", "d_a": ">= 0", "rho": ">= 0",
        "sigma": "> 0", "m_R": ">= 0; m_B + m_D + m_R = 1",
        "k_R": "> 0 (>= 0 when k_R2 > 0)", "d_xi": ">= 0", "d_zeta": "any", "J_R": ">= 0",
        "d_R": ">= 0", "m_e": ">= 0 and <= 1", "k_R2": ">= 0",
    },
    "bearing": {"model": "one of the registered models (below); default short"},
    "bearing: finite": {
        "B_over_R": "> 0; a Dimensional rotor takes B_B / R_B (leave it out)",
        "n_phi": "integer 16 .. 4096", "n_z": "odd integer 3 .. 4095",
        "eps_max": "in (0, 0.999)", "n_eps": "integer 8 .. 4096",
        "cavitation": '"gumbel" or "reynolds"', "n_psi": "integer 8 .. 4096",
    },
    "bearing: linear": {
        "K": "finite 2 x 2, invertible (the film carries the weight)", "D": "finite 2 x 2",
        "units": '"SI" (Dimensional rotor) or "dimensionless"',
    },
    "contact": {
        "stiffness": "> 0", "damping": ">= 0", "friction": ">= 0", "h_min": "in (0, 0.5)",
        "v_slip": "> 0", "max_penetration": "> 0",
        "R_over_C": "> 0; a Dimensional rotor takes R_B / C (leave it out)",
        "units": '"SI" (Dimensional rotor) or "dimensionless"',
        "dry": "true or false (true: no film, then no [bearing] table)",
    },
    "liquid": {
        "radius": "> 0", "length": "> 0", "filling_ratio": "in (0, 1)", "viscosity": ">= 0",
        "mass": "> 0 (give mass or density)", "density": "> 0 (give mass or density)",
        "rotor_radius": "> radius",
    },
    "liquid_dimensionless": {"filling_ratio": "in (0, 1)", "mass": "> 0", "viscosity": ">= 0"},
}  # fmt: skip

#: Units of the keys whose class does not carry them (SI_UNITS); "1" is a pure number.
UNITS: dict[str, dict[str, str]] = {
    "bearing": {"model": "text"},
    "bearing: finite": {
        "B_over_R": "1", "n_phi": "1", "n_z": "1", "eps_max": "C (clearance)", "n_eps": "1",
        "cavitation": "text", "n_psi": "1",
    },
    "bearing: linear": {
        "K": "N/m, or K C/(m g)", "D": "N s/m, or D sqrt(C/g)/m", "units": "text",
    },
    "contact": {
        "stiffness": "N/m, or k C/(m g)", "damping": "N s/m, or c sqrt(C/g)/m", "friction": "1",
        "h_min": "C (clearance)", "v_slip": "m/s, or v / sqrt(C g)",
        "max_penetration": "C (clearance)", "R_over_C": "1", "units": "text", "dry": "boolean",
    },
    "liquid": {
        "radius": "m", "length": "m", "filling_ratio": "1", "viscosity": "Pa s", "mass": "kg",
        "density": "kg/m^3", "rotor_radius": "m",
    },
    "liquid_dimensionless": {"filling_ratio": "1", "mass": "1", "viscosity": "1"},
}  # fmt: skip

#: Values that the validation must accept (True) or refuse (False), per table and key, applied
#: to a valid object (``tests/test_docs.py``): the stated ranges are tested, not just written.
PROBES: dict[str, dict[str, list[tuple[object, bool]]]] = {
    "dimensional": {
        "m_B": [(0.0, False), (-0.1, False)], "m_D": [(0.0, False)], "k_D": [(0.0, False)],
        "d_a": [(0.0, True), (-1.0, False)], "e_D": [(0.0, True), (-1e-6, False)],
        "R_B": [(-0.01, False)], "B_B": [(0.0, False)], "C": [(0.0, False), (0.002, False)],
        "eta_B": [(0.0, False)], "m_R": [(-0.1, False)], "R_R": [(0.0, False)],
        "J_R": [(0.0, False), (1.0, False)], "k_R": [(0.0, False)], "xi": [(0.0, True),
        (-1.0, False)], "zeta": [(-1.0, True)], "R_F": [(0.0, False), (0.06, False)],
        "g": [(0.0, False)], "m_e": [(0.0, True), (-0.1, False), (2.0, False)],
        "k_R2": [(0.0, True), (-1.0, False)],
    },
    "dimensionless": {
        "k_D": [(0.0, False)], "d_a": [(0.0, True), (-0.1, False)], "rho": [(-0.1, False)],
        "sigma": [(0.0, False)], "k_R": [(0.0, False)], "d_xi": [(-0.1, False)],
        "d_zeta": [(-0.1, True)], "J_R": [(0.0, True), (-0.1, False)], "d_R": [(-0.1, False)],
        "m_e": [(0.0, True), (1.5, False)], "k_R2": [(-0.1, False)], "m_B": [(0.0, False)],
        "m_D": [(-0.1, False)], "m_R": [(-0.1, False)],
    },
    "bearing: finite": {
        "B_over_R": [(0.0, False)], "n_phi": [(15, False), (16, True)], "n_z": [(4, False),
        (1, False)], "eps_max": [(0.0, False), (0.999, False)], "n_eps": [(7, False)],
        "cavitation": [("elrod", False), ("reynolds", True)], "n_psi": [(7, False)],
    },
    "bearing: linear": {
        "K": [([[0.0, 0.0], [0.0, 0.0]], False), ([1.0, 2.0], False)],
        "D": [([[float("inf"), 0.0], [0.0, 0.0]], False)], "units": [("mks", False)],
    },
    "contact": {
        "stiffness": [(0.0, False)], "damping": [(0.0, True), (-1.0, False)],
        "friction": [(0.0, True), (-0.1, False)], "h_min": [(0.0, False), (0.5, False)],
        "v_slip": [(0.0, False)], "max_penetration": [(0.0, False)], "R_over_C": [(0.0, False)],
        "units": [("mks", False)],
    },
    "liquid": {
        "radius": [(0.0, False)], "length": [(0.0, False)],
        "filling_ratio": [(0.0, False), (1.0, False)], "viscosity": [(0.0, True),
        (-1e-3, False)], "mass": [(0.0, False)], "density": [(0.0, False)],
        "rotor_radius": [(0.05, False)],
    },
    "liquid_dimensionless": {
        "filling_ratio": [(1.0, False)], "mass": [(0.0, False)],
        "viscosity": [(0.0, True), (-0.1, False)],
    },
}  # fmt: skip

#: What a key means when it is left out, where the field's default does not say it (None).
DEFAULTS: dict[str, dict[str, str]] = {
    "dimensional": {"xi": "0", "zeta": "0", "k_R2": "0", "m_e": "m_D"},
    "dimensionless": {"d_xi": "0", "d_zeta": "0", "J_R": "0", "d_R": "0", "k_R2": "0",
                      "m_e": "m_D"},
    "bearing: finite": {"B_over_R": "the rotor's B_B / R_B"},
    "bearing: linear": {"K": "**required** (the zero default cannot carry the weight)",
                        "D": "zero"},
    "contact": {"R_over_C": "the rotor's R_B / C"},
    "liquid": {"mass": "from the density", "density": "from the mass",
               "rotor_radius": "not checked"},
}  # fmt: skip

_NOTES = {
    "dimensional": "SI units, the fields of :class:`liquidrotor.Dimensional` (one half of the "
    "symmetric rotor). Every number must be finite, and 0 or of magnitude 1e-30 .. 1e30; the "
    "rotor's Table 1 groups must come out in range too.",
    "dimensionless": "Table 1's groups, the fields of :class:`liquidrotor.Dimensionless`.",
    "bearing": "The film model; the paper's short bearing when the table is absent.",
    "contact": "The bearing wall around the film of ``[bearing]`` "
    "(:class:`liquidrotor.ContactBearing`); absent: no wall, a run-up stops at contact.",
    "liquid": "A fill file (``liquidrotor liquid FILL.toml``, :func:`liquidrotor.io.load_fill`): "
    "the liquid of the modelled half of the rotor in SI units (:class:`liquidrotor.LiquidFill`).",
    "liquid_dimensionless": "A fill file's groups for a Dimensionless rotor "
    "(:class:`liquidrotor.DimensionlessFill`).",
}


def _default(f: dataclasses.Field, required: set[str], table: str) -> str:
    if f.name in required:
        return "required for a filled rotor"
    if f.name in DEFAULTS.get(table, {}):
        return DEFAULTS[table][f.name]
    if f.default is not dataclasses.MISSING:
        if f.default is None:
            try:
                return DEFAULTS[table][f.name]
            except KeyError:
                raise KeyError(f"docs/_ext/lrdocs_tables.py: say in DEFAULTS what [{table}] "
                               f"{f.name} = None means") from None  # fmt: skip
        return f"``{f.default!r}``".replace("'", '"')
    if f.default_factory is not dataclasses.MISSING:
        return "see the description"
    return "**required**"


def _rows_of(cls, table: str, exclude=(), units=None, required_filled=()) -> list[dict]:
    params = numpydoc_parameters(cls.__doc__)
    rows = []
    for f in dataclasses.fields(cls):
        if f.name in exclude:
            continue
        try:
            rng = RANGES[table][f.name]
            unit = (units or UNITS[table])[f.name]
        except KeyError:
            raise KeyError(f"docs/_ext/lrdocs_tables.py: no range or unit for [{table}] "
                           f"{f.name}: add it to RANGES and UNITS") from None  # fmt: skip
        kind, desc = params.get(f.name, ("", ""))
        if not (desc or kind.startswith("{")):
            raise KeyError(f"{cls.__name__}.{f.name} has no description in the docstring's "
                           "Parameters section")  # fmt: skip
        rows.append({
            "table": table, "key": f.name, "unit": unit or "1",
            "default": _default(f, set(required_filled), table), "range": rng,
            "description": desc or f"One of {kind}.",
        })  # fmt: skip
    return rows


def package_models() -> dict:
    """The bearing models the package ships (models that tests or users register elsewhere,
    e.g. tests/test_architecture.py's, are not part of the file format's reference)."""
    from liquidrotor.bearings import registered_models

    return {n: c for n, c in registered_models().items() if c.__module__.startswith("liquidrotor.")}


def rotor_file_rows() -> dict[str, list[dict]]:
    """Every key of a rotor file and a fill file, by table (see the module docstring)."""
    from liquidrotor import Dimensional, Dimensionless, DimensionlessFill, LiquidFill
    from liquidrotor.bearings import ContactBearing

    si = {k: v.replace("**", "^").replace("*", " ") for k, v in Dimensional.SI_UNITS.items()}
    out = {
        "dimensional": _rows_of(Dimensional, "dimensional", ("bearing",), si,
                                ("R_R", "J_R", "k_R", "R_F")),
        "dimensionless": _rows_of(Dimensionless, "dimensionless", ("bearing",),
                                  dict.fromkeys(RANGES["dimensionless"], "1"), ("k_R",)),
    }  # fmt: skip
    models = sorted(package_models())
    out["bearing"] = [{
        "table": "bearing", "key": "model", "unit": "text", "default": '``"short"``',
        "range": ", ".join(f'``"{m}"``' for m in models if m != "contact")
        + ' (``"contact"`` is written as a ``[contact]`` table)',
        "description": "The bearing model; the other keys are that model's.",
    }]  # fmt: skip
    for name, cls in sorted(package_models().items()):
        if name == "contact" or not dataclasses.fields(cls):
            continue
        out[f"bearing: {name}"] = _rows_of(cls, f"bearing: {name}")
    rows = _rows_of(ContactBearing, "contact", ("film",))
    rows.append({
        "table": "contact", "key": "dry", "unit": "boolean", "default": "``false``",
        "range": RANGES["contact"]["dry"],
        "description": "A dry clearance: no lubricant film, the wall alone (dry-friction whirl).",
    })  # fmt: skip
    out["contact"] = rows
    out["liquid"] = _rows_of(LiquidFill, "liquid")
    out["liquid_dimensionless"] = _rows_of(DimensionlessFill, "liquid_dimensionless")
    return out


def models_without_keys() -> list[str]:
    """Registered bearing models that take no keys (``model = "short"`` alone)."""

    return sorted(n for n, c in package_models().items() if not dataclasses.fields(c))


def table_note(table: str) -> str:
    """One sentence on what a table holds."""
    return _NOTES.get(table, "")


# ------------------------------------------------------------------ sweep specs
def sweep_spec_rows() -> tuple[list[dict], list[dict]]:
    """The keys of a sweep spec's ``[sweep]`` table and the analyses with options and outputs."""
    from liquidrotor import SweepSpec
    from liquidrotor.analyses.quantities import QUANTITIES

    params = numpydoc_parameters(SweepSpec.__doc__)
    keys = []
    for f in dataclasses.fields(SweepSpec):
        table = f.name if f.name in ("parameters", "options") else "sweep"
        if f.default is None:
            default = "the rotor's (description)"
        elif f.default is not dataclasses.MISSING:
            value = list(f.default) if isinstance(f.default, tuple) else f.default
            default = f"``{value!r}``".replace("'", '"')
        elif f.default_factory is not dataclasses.MISSING:
            default = "``{}`` (an empty table)"
        else:
            default = "**required**"
        if f.name not in params:
            raise KeyError(f"SweepSpec.{f.name} has no description in the docstring")
        keys.append({"table": table, "key": f.name, "default": default,
                     "description": params[f.name][1]})  # fmt: skip
    from liquidrotor.studies.structure_quantities import STRUCTURE_QUANTITIES

    analyses = []
    registries = [(q, "general") for q in STRUCTURE_QUANTITIES.values()]
    for q, rotor in [(q, None) for q in QUANTITIES.values()] + registries:
        name = q.name
        analyses.append({
            "analysis": name,
            "description": (q.__class__.__doc__ or "").strip().splitlines()[0],
            "options": ", ".join(f"``{k} = {v!r}``".replace("'", '"').replace("None", "none")
                                 for k, v in q.options.items()) or "none",
            "outputs": ", ".join(f"``{k}`` ({u or 'text'})" for k, u in q.outputs.items()),
            "rotor": rotor or ("paper's, Dimensional" if q.dimensional else "paper's"),
        })  # fmt: skip
    return keys, analyses


def structure_path_rows() -> list[dict]:
    """The tables of a general rotor's element paths: names, elements, numeric fields, units."""
    from liquidrotor.structure.paths import TABLES

    names = {"node": "its name", "material": "its name", "shaft": "``<left>-<right>``",
             "support": "its name", "point_mass": "its node", "spring": "its tag",
             "liquid": "its node or name"}  # fmt: skip
    rows = []
    for t in TABLES.values():
        fields = ", ".join(f"``{k}`` ({u.replace('**', '^').replace('*', ' ') or '1'})"
                           for k, u in t.units.items())  # fmt: skip
        rows.append({"table": f"``{t.name}``" + (f" / ``{t.attr}``" if t.attr and t.attr != t.name
                                                 else ""),
                     "element": f"index or {names.get(t.name, 'its node or tag')}",
                     "fields": fields})  # fmt: skip
    return rows


# ------------------------------------------------------------------ the tests
def _first_paragraph(doc: str | None) -> str:
    if not doc:
        return ""
    import inspect

    para = inspect.cleandoc(doc).split("\n\n")[0]
    return " ".join(para.split())


_ISSUES = r"issues? \d+(?:(?:,| and) \d+)*(?:, item \d+)?"
_ISSUE_REF = re.compile(rf"\s*\({_ISSUES}\)|,\s*{_ISSUES}(?=\))", re.I)
_ISSUE_LEAD = re.compile(rf"\b{_ISSUES}:\s*(\w)", re.I)


def without_issue_references(text: str) -> str:
    """``text`` without the tracker's issue references that test docstrings carry for the
    developers ("(issue N)", ", issue N)", "(issue N, item M)", a leading "Issue N: "): the
    site does not name them."""
    text = _ISSUE_REF.sub("", text)
    return _ISSUE_LEAD.sub(lambda m: m[1].upper(), text)


def validation_rows(tests_dir: Path) -> list[dict]:
    """One row per test file: what it checks (module docstring) and its tests with docstrings
    (issue references removed, :func:`without_issue_references`)."""
    rows = []
    for f in sorted(Path(tests_dir).glob("test_*.py")):
        tree = ast.parse(without_issue_references(f.read_text(encoding="utf-8")))
        tests = []
        for node in tree.body:
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test"):
                tests.append((node.name, _first_paragraph(ast.get_docstring(node))))
            elif isinstance(node, ast.ClassDef) and node.name.startswith("Test"):
                for sub in node.body:
                    if isinstance(sub, ast.FunctionDef) and sub.name.startswith("test"):
                        tests.append((f"{node.name}.{sub.name}",
                                      _first_paragraph(ast.get_docstring(sub))))  # fmt: skip
        doc = ast.get_docstring(tree) or ""
        rows.append({"file": f.name, "summary": _first_paragraph(doc), "doc": doc,
                     "tests": tests})  # fmt: skip
    return rows


# ------------------------------------------------------------------ result files
def describe_dataset(ds) -> dict:
    """Dimensions, coordinates, variables (dims, dtype, units, description) and attributes."""
    def describe(name, var):
        a = var.attrs
        return {
            "name": name, "dims": ", ".join(var.dims) or "(scalar)", "dtype": str(var.dtype),
            "units": str(a.get("units", "")),
            "description": str(a.get("long_name", a.get("description", ""))),
        }  # fmt: skip

    import numpy as np

    attrs = []
    for k, v in ds.attrs.items():
        kind = type(v).__name__
        if isinstance(v, np.ndarray) and v.ndim:
            text = f"array of {v.size}: " + np.array2string(v.ravel()[:4], precision=4,
                                                            separator=", ")  # fmt: skip
        else:
            text = repr(v.item() if isinstance(v, np.generic | np.ndarray) else v)
        text = v if isinstance(v, str) else text
        if len(text) > 90:
            text = text[:87] + "..."
        attrs.append({"name": k, "type": kind, "example": text})
    return {
        "dims": dict(ds.sizes),
        "coords": [describe(k, v) for k, v in ds.coords.items()],
        "data_vars": [describe(k, v) for k, v in ds.data_vars.items()],
        "attrs": attrs,
    }


# ------------------------------------------------------------------ the API page
def api_entries(api_rst: Path) -> set[str]:
    """Names the API page documents: autosummary entries and ``.. data::`` directives."""
    names, inside = set(), False
    for line in Path(api_rst).read_text(encoding="utf-8").splitlines():
        s = line.strip()
        if s.startswith(".. data::"):
            names.add(s.removeprefix(".. data::").strip())
        if s.startswith(".. autosummary::"):
            inside = True
            continue
        if inside:
            if not s or s.startswith(":"):
                continue
            if line.startswith("   "):
                names.add(s.lstrip("~"))
                continue
            inside = False
    return names


def missing_api_entries(api_rst: Path) -> list[str]:
    """Names of ``liquidrotor.__all__`` without an entry (a module by its path in the package,
    ``model.presets``: entries are relative to ``liquidrotor``)."""
    import inspect

    import liquidrotor

    listed = api_entries(api_rst)
    missing = []
    for name in liquidrotor.__all__:
        obj = getattr(liquidrotor, name)
        want = obj.__name__.removeprefix("liquidrotor.") if inspect.ismodule(obj) else name
        if want not in listed:
            missing.append(name)
    return missing


# ------------------------------------------------------------------ reST
def _cell(text) -> str:
    text = str(text).replace("\n", " ").strip()
    return text if text else " "


def list_table(rows: list[dict], columns: list[tuple[str, str]], widths=None,
               title: str = "") -> list[str]:  # fmt: skip
    """reST lines of a ``list-table`` of ``rows`` (dicts) with (key, header) columns."""
    lines = [f".. list-table:: {title}".rstrip(), "   :header-rows: 1", "   :class: lr-table"]
    if widths:
        lines.append("   :widths: " + " ".join(str(w) for w in widths))
    lines.append("")
    lines.append("   * - " + "\n     - ".join(h for _, h in columns))
    for r in rows:
        cells = [_cell(r.get(k, "")) for k, _ in columns]
        lines.append("   * - " + "\n     - ".join(cells))
    lines.append("")
    return lines
