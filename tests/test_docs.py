"""The documentation site: the parts that could drift from the code without anyone noticing.

The site (``docs/``, built with ``sphinx-build -W -b html docs docs/_build/html``) generates its
reference tables from the code at build time (``docs/_ext/lrdocs_tables.py``,
``lrdocs_results.py``); these tests check, without Sphinx, that every public name of
``liquidrotor.__all__`` has an API entry, that every key a rotor or fill file accepts is
documented with a unit, a default and an allowed range, that each stated range is what the
validation enforces (probes against the real classes), that every result file the command line
writes has a reference page, and that every tutorial (``docs/examples/plot_*.py``) runs, with
its spans shortened by substitutions written here (as the README's blocks are in
``tests/test_readme.py``: every substitution must match).
"""

from __future__ import annotations

import dataclasses
import re
import runpy
import sys
from pathlib import Path

import pytest

import liquidrotor as lr

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
sys.path.insert(0, str(DOCS / "_ext"))

import lrdocs_results as results  # noqa: E402
import lrdocs_tables as tables  # noqa: E402


def test_every_public_name_has_an_api_entry():
    assert tables.missing_api_entries(DOCS / "reference" / "api.rst") == []
    listed = tables.api_entries(DOCS / "reference" / "api.rst")
    assert "runup" in listed and "model.presets" in listed and "ureg" in listed


def test_the_validation_page_names_existing_test_files():
    page = (DOCS / "theory" / "validation.rst").read_text()
    named = set(re.findall(r"``(test_\w+\.py)``", page))
    assert len(named) > 20
    assert sorted(n for n in named if not (ROOT / "tests" / n).exists()) == []


def test_a_missing_api_entry_is_noticed(tmp_path):
    api = (DOCS / "reference" / "api.rst").read_text()
    (tmp_path / "api.rst").write_text(api.replace("   runup\n", "").replace(".. data:: ureg", ""))
    assert tables.missing_api_entries(tmp_path / "api.rst") == ["runup", "ureg"]


def _accepted_keys() -> dict[str, set[str]]:
    """The keys the loaders accept, by table, from the classes (independently of the docs)."""
    from liquidrotor.bearings import ContactBearing, registered_models
    from liquidrotor.model.parameters import numeric_fields

    def names(cls, drop=()):
        return {f.name for f in dataclasses.fields(cls)} - set(drop)

    keys = {
        "dimensional": set(numeric_fields(lr.Dimensional)),
        "dimensionless": set(numeric_fields(lr.Dimensionless)),
        "bearing": {"model"},
        "contact": names(ContactBearing, ("film",)) | {"dry"},
        "liquid": names(lr.LiquidFill),
        "liquid_dimensionless": names(lr.DimensionlessFill),
    }
    for name, cls in registered_models().items():  # the package's (tests register others)
        if cls.__module__.startswith("liquidrotor.") and name != "contact" and (
            dataclasses.fields(cls)
        ):
            keys[f"bearing: {name}"] = names(cls)
    return keys


def test_every_rotor_and_fill_file_key_is_documented():
    rows = tables.rotor_file_rows()
    page = (DOCS / "reference" / "rotor_toml.rst").read_text()
    for table, keys in _accepted_keys().items():
        documented = {r["key"]: r for r in rows[table]}
        assert set(documented) == keys, table
        for key, r in documented.items():
            assert r["unit"] and r["default"] and r["range"] and len(r["description"]) > 5, key
        assert f".. lr-rotor-keys:: {table}\n" in page, f"no table for [{table}] on the page"
    # what a saved rotor file holds is documented
    for table, values in lr.io.rotor_to_dict(lr.presets.paper()).items():
        assert set(values) <= {r["key"] for r in rows[table]}
    models = rows["bearing"][0]["range"]
    assert all(f'"{m}"' in models for m in tables.models_without_keys())


def _valid(table: str):
    """A valid object of a table's class, and how to build one with a key changed."""
    from liquidrotor.bearings import ContactBearing

    p = lr.presets.paper()
    fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3,
                         mass=0.7515, rotor_radius=0.06)  # fmt: skip
    base = {
        "dimensional": p,
        "dimensionless": p.to_dimensionless(),
        "bearing: finite": lr.FiniteBearing(B_over_R=0.5),
        "bearing: linear": lr.LinearBearing(K=[[4e7, 0.0], [0.0, 3e7]], D=[[3e3, 0], [0, 3e3]]),
        "contact": ContactBearing(R_over_C=1000.0),
        "liquid": fill,
        "liquid_dimensionless": lr.DimensionlessFill(filling_ratio=0.5, mass=0.3, viscosity=0.0),
    }[table]
    if table == "liquid":
        return lambda **kw: lr.LiquidFill(**{**dataclasses.asdict(base), "density": None, **kw})
    return lambda **kw: dataclasses.replace(base, **kw)


@pytest.mark.parametrize("table", sorted(tables.PROBES))
def test_stated_ranges_are_what_the_validation_enforces(table):
    build = _valid(table)
    build()  # the base object is valid
    for key, probes in tables.PROBES[table].items():
        assert key in tables.RANGES[table], key
        for value, ok in probes:
            try:
                build(**{key: value})
                accepted = True
            except lr.ParameterError:
                accepted = False
            assert accepted is ok, f"[{table}] {key} = {value!r}: range {tables.RANGES[table][key]}"
    # every key with a numeric bound is probed
    bounded = [k for k, r in tables.RANGES[table].items() if re.match(r"(>|in \(|integer|odd)", r)]
    assert set(bounded) <= set(tables.PROBES[table]), table


def _cli_file_patterns() -> list[str]:
    """File names (f-strings) that ``o.netcdf``/``o.csv`` calls of the command line write."""
    pats = []
    for f in sorted((ROOT / "src" / "liquidrotor" / "cli").glob("*.py")):
        text = f.read_text()
        stems = dict(re.findall(r"(\w+) = f\"([^\"]+)\"", text))  # stem = f"coefficients_..."
        for p in re.findall(r"o\.(?:netcdf\([^,]+,|csv\()\s*f?\"([^\"]+)\"", text):
            pats.append(re.sub(r"\{(\w+)\}", lambda m, s=stems: s.get(m[1], m[0]), p))
    liquid = (ROOT / "src" / "liquidrotor" / "studies" / "liquid.py").read_text()
    pats += re.findall(r"out / \"([^\"]+\.(?:nc|csv))\"", liquid)
    return pats


def test_every_result_file_the_cli_writes_has_a_reference_page():
    pats = _cli_file_patterns()
    assert "sweep.nc" in pats and "runup_{name}.nc" in pats and "continuum.nc" in pats
    documented = [re.sub(r"<\w+>", r"\\w+", re.escape(p).replace("\\<", "<").replace("\\>", ">"))
                  for p in results.FILES]  # fmt: skip
    for pat in pats:
        name = re.sub(r"\{[^}]*\}", "x", pat)  # runup_{name}.nc -> runup_x.nc
        assert any(re.fullmatch(rx, name) for rx in documented), f"{pat}: no entry in FILES"
    pages = "".join(p.read_text() for p in (DOCS / "reference" / "files").glob("*.rst"))
    for pattern, (key, _name) in results.FILES.items():
        assert f".. lr-result-file:: {pattern}\n" in pages, pattern
        assert key in results.COMMANDS or key in results.API_RUNS


#: Substitutions that shorten each tutorial further for the test (every one must match); the
#: full tutorials run when the site is built.
SHORTEN: dict[str, list[tuple[str, str]]] = {
    "plot_01_runup.py": [("t_end=3.0", "t_end=0.4"),
                         ("snapshots=(2.3, 2.55)", "snapshots=(2.21,)")],
    "plot_02_linear_campbell.py": [("1300.0, 40)", "1300.0, 6)")],
    "plot_03_continuation.py": [("2.0, 2.6)", "2.0, 2.4)"), ("2.0, 2.6, kind", "2.0, 2.4, kind"),
                                ("q.sigma / 1.1, q.sigma * 1.1", "q.sigma / 1.02, q.sigma * 1.02")],
    "plot_04_reproduce.py": [],
    "plot_05_bearings.py": [("(0.25, 0.5, 1.0):\n", "(0.25, 1.0):\n"),
                            ("ratios = (0.25, 0.5, 1.0)", "ratios = (0.25, 1.0)")],
    "plot_06_sweeps.py": [("[0.5, 1.0]", "[0.5]")],
    "plot_07_calibration.py": [],
    "plot_08_liquid.py": [("n=20,", "n=8,"), ("max_evaluations=200", "max_evaluations=60")],
    "plot_09_contact.py": [("t_end=2.0", "t_end=0.1")],
}  # fmt: skip

EXAMPLES = sorted((DOCS / "examples").glob("plot_*.py"))


def test_every_tutorial_has_its_shortening():
    assert sorted(SHORTEN) == [p.name for p in EXAMPLES]


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_tutorial_runs(path, tmp_path, monkeypatch):
    src = path.read_text()
    for old, new in SHORTEN[path.name]:
        assert old in src, f"{path.name}: the substitution {old!r} no longer matches"
        src = src.replace(old, new)
    script = tmp_path / path.name
    script.write_text(src)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    ns = runpy.run_path(str(script), run_name="__main__")
    from matplotlib.figure import Figure

    figs = [v for v in ns.values() if isinstance(v, Figure)]
    assert figs, f"{path.name} makes no figure"
