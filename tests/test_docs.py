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
    "plot_08_liquid.py": [("n=20,", "n=8,"), ("max_evaluations=200", "max_evaluations=60"),
                          ("fit.plot()", "fit.plot(n_factors=2, n=12)")],
    "plot_09_contact.py": [("t_end=2.0", "t_end=0.1")],
    "plot_10_centrifuge.py": [("6000.0, 40)", "6000.0, 5)"),
                              ('9000, "rpm"), n=40)', '9000, "rpm"), n=8)'),
                              ("t_end=3.0, f0=80.0", "t_end=0.3, f0=80.0"),
                              ("rotor, n=40,", "rotor, n=10,"), ("n=12, model", "n=3, model"),
                              ("(0.2, 0.35, 0.5, 0.65, 0.8, 0.9)", "(0.2, 0.9)"), ("n=24)", "n=8)"),
                              ("REMEDIES.items():", "list(REMEDIES.items())[::4]:")],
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


# ------------------------------------------------------------------ the site stands on its own
#: Pages of the site that are hand-over notes for the developers, not user documentation.
DEVELOPER_NOTES = {"status.md"}
#: Generated or built output inside docs/ (not sources).
_BUILT = ("_build", "generated", "auto_examples", "jupyter_execute")
ISSUE_NUMBER = re.compile(r"\bissues?\s*(?:#|no\.?\s*)?\d+", re.I)


def _doc_sources() -> list[Path]:
    """The site's sources: pages, tutorials, the gallery header, extensions, templates, CSS."""
    exts = {".md", ".rst", ".py", ".txt", ".css", ".html", ".toml"}
    return sorted(p for p in DOCS.rglob("*") if p.suffix in exts and p.is_file()
                  and not set(p.relative_to(DOCS).parts) & set(_BUILT))  # fmt: skip


def _rendered_docstrings() -> list[tuple[str, str]]:
    """(where, text) of what the API pages render: module docstrings, docstrings of public
    classes, functions and methods, and ``#:`` attribute comments, from the source files."""
    import ast

    out = []
    for path in sorted((ROOT / "src" / "liquidrotor").rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        text = path.read_text()
        tree = ast.parse(text)
        out.append((rel, ast.get_docstring(tree) or ""))

        stack = [(tree, "")]
        while stack:
            node, prefix = stack.pop()
            for child in ast.iter_child_nodes(node):
                kinds = ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef
                if isinstance(child, kinds) and not child.name.startswith("_"):
                    name = f"{prefix}{child.name}"
                    out.append((f"{rel}:{name}", ast.get_docstring(child) or ""))
                    if isinstance(child, ast.ClassDef):
                        stack.append((child, name + "."))
        out += [(f"{rel}:{n}", line) for n, line in enumerate(text.splitlines(), 1)
                if line.lstrip().startswith("#:")]  # fmt: skip
    return out


def _cli_help_texts() -> list[tuple[str, str]]:
    """Every help string of the command line (commands and their options)."""
    import typer.main

    from liquidrotor.cli import app

    group = typer.main.get_command(app)
    out = [("liquidrotor", group.help or "")]
    for name, cmd in group.commands.items():
        out.append((name, cmd.help or ""))
        out += [(f"{name} {p.name}", getattr(p, "help", None) or "") for p in cmd.params]
    return out


def _user_texts() -> list[tuple[str, str]]:
    pages = [(p.relative_to(ROOT).as_posix(), p.read_text()) for p in _doc_sources()
             if p.name not in DEVELOPER_NOTES]  # fmt: skip
    validation = [(f"validation page: {r['file']}",
                   "\n".join([r["doc"], *(d for _, d in r["tests"])]))
                  for r in tables.validation_rows(ROOT / "tests")]  # fmt: skip
    return [*pages, ("README.md", (ROOT / "README.md").read_text()), *_rendered_docstrings(),
            *_cli_help_texts(), *validation]  # fmt: skip


def test_user_documentation_links_nothing_outside_the_repository():
    """The paper is cited by its reference and its corrections are the docs' own text, with
    no path to the directory beside the checkout (part of neither the repository nor the
    site)."""
    texts = [*_user_texts(), ("docs/status.md", (DOCS / "status.md").read_text())]
    bad = [where for where, text in texts if re.search(r"\.\./shared|\bshared/paper\b", text)]
    assert bad == []
    equations = (DOCS / "theory" / "equations.md").read_text()
    assert "(corrections)=\n## Corrections to the paper" in equations
    section = equations.split("## Corrections to the paper")[1].split("\n### ")[0]
    items = re.findall(r"^(\d+)\. (\*\*.+)$", section, flags=re.M)
    assert [int(n) for n, _ in items] == list(range(1, 10))  # the nine, each with its place
    assert all(re.search(r"Eqs?\. \(|Table 1|Coordinates|section 3", t) for _, t in items)
    title = "Vibrations of rotors partially filled with liquids in hydrodynamically lubricated"
    assert title in " ".join((DOCS / "model.md").read_text().split())


def test_user_documentation_names_no_issue_numbers():
    bad = [(where, m[0]) for where, text in _user_texts() for m in ISSUE_NUMBER.finditer(text)]
    assert bad == []


def _toctree_entries() -> list[tuple[str, str]]:
    """(page, docname) of every entry of every toctree in the site's reST and Markdown pages."""
    out = []
    for page in _doc_sources():
        if page.suffix not in {".rst", ".md"}:
            continue
        text = page.read_text()
        blocks = re.findall(r"^\.\. toctree::\n((?:[ \t]+.*\n|[ \t]*\n)*)", text, flags=re.M)
        blocks += re.findall(r"^```\{toctree\}.*\n((?:(?!```).*\n)*)```", text, flags=re.M)
        for block in blocks:
            for line in block.splitlines():
                entry = line.strip()
                if not entry or entry.startswith(":"):
                    continue
                entry = re.sub(r"^.*<(.+)>$", r"\1", entry)  # "title <doc>"
                base = page.parent.relative_to(DOCS)
                doc = entry[1:] if entry.startswith("/") else (base / entry).as_posix()
                out.append((page.relative_to(DOCS).as_posix(), doc.removeprefix("./")))
    return out


def _title(doc: str) -> str:
    path = next(p for p in (DOCS / f"{doc}.md", DOCS / f"{doc}.rst") if p.exists())
    text = path.read_text()
    m = re.search(r"^# (.+)$", text, flags=re.M) if path.suffix == ".md" else (
        re.search(r"^(\S.*)\n[=\-~#*]{3,}\s*$", text, flags=re.M))
    return m[1].strip()


def test_each_toctree_entry_is_listed_once():
    """No page in two toctree places, and the pages of one toctree have distinct titles that
    do not repeat each other (a page whose title is another's would read as listed twice)."""
    entries = _toctree_entries()
    assert ("theory/index.rst", "model") in entries and len(entries) > 10
    docs = [d for _, d in entries if not d.startswith("auto_examples")]
    assert sorted({d for d in docs if docs.count(d) > 1}) == []
    for tree in {t for t, _ in entries}:
        titles = [_title(d) for t, d in entries if t == tree and not d.startswith("auto_")]
        stems = [re.sub(r"\s*\(.*?\)", "", t).split(":")[0].strip().lower() for t in titles]
        assert len(set(stems)) == len(stems), (tree, titles)


def _public_docstrings() -> list[tuple[str, str]]:
    import inspect

    out = []
    for name in lr.__all__:
        obj = getattr(lr, name)
        home = getattr(obj, "__module__", None) or getattr(obj, "__name__", "")
        if home.startswith("liquidrotor") and (
            inspect.isclass(obj) or inspect.isroutine(obj) or inspect.ismodule(obj)
        ):
            out.append((name, inspect.getdoc(obj) or ""))
    for line in (DOCS / "reference" / "api.rst").read_text().splitlines():
        m = re.fullmatch(r"   ((?:\w+\.)+\w+)", line)  # dotted autosummary entries
        if m:
            obj = lr
            for part in m[1].split("."):
                obj = getattr(obj, part)
            out.append((m[1], inspect.getdoc(obj) or ""))
    return out


def test_api_index_summaries_are_whole_first_paragraphs():
    """autosummary's own rule ends a summary at the first ". " not after "e.g.", "i.e.",
    "et al." or "vs.", so "eq. (8)" cut the index's summaries; the site installs the rule of
    ``lrdocs_summary`` (the whole first paragraph) in its place."""
    import lrdocs_summary

    assert "lrdocs_summary.install()" in (DOCS / "_ext" / "lrdocs.py").read_text()
    cut = []
    for name, doc in _public_docstrings():
        lines = doc.splitlines()
        text = lrdocs_summary.summary(lines)
        paragraph = " ".join(" ".join(doc.split("\n\n")[0].split()).split())
        assert " ".join(text.split()) == paragraph.removesuffix("::") + (
            "." if paragraph.endswith("::") else ""), name
        if lrdocs_summary.ends_in_abbreviation(text) or not text:
            cut.append(name)
    assert cut == []
    # the docstrings do cite equations in their first paragraphs (what the default rule cut)
    firsts = [lrdocs_summary.summary(d.splitlines()) for _, d in _public_docstrings()]
    assert sum(bool(re.search(r"\beqs?\. ", f)) for f in firsts) >= 5


def test_the_summary_rule_keeps_abbreviations():
    import lrdocs_summary

    doc = ["", "Dimensionless short-bearing force, eqs. (6)-(8) with", "Gümbel's condition.", "",
           "More text. Even more."]  # fmt: skip
    assert lrdocs_summary.summary(doc) == (
        "Dimensionless short-bearing force, eqs. (6)-(8) with Gümbel's condition.")
    assert lrdocs_summary.ends_in_abbreviation("Short-bearing force in newtons, eq.")
    assert not lrdocs_summary.ends_in_abbreviation("Short-bearing force in newtons, eq. (8).")
    assert lrdocs_summary.summary(["Example::", "", "    code"]) == "Example."


GREEK = ("alpha|beta|gamma|delta|eps|epsilon|zeta|eta|theta|kappa|lambda|mu|nu|xi|rho|sigma|tau|"
         "phi|chi|psi|omega|Omega|Phi|Pi|Delta|Gamma")
#: Text that is maths written in ASCII: subscripts (m_B), powers, sqrt(, Greek letters spelt
#: out, primes (x'').
ASCII_MATH = re.compile(rf"[A-Za-z]_[A-Za-z0-9{{]|\^|\bsqrt\(|\b(?:{GREEK})(?:_\w+)?\b|[A-Za-z]''")


def _prose(text: str) -> list[tuple[int, str]]:
    """The lines of a Markdown page outside fenced blocks, display and inline maths and
    inline code (numbered as in the page)."""

    def blank(m):
        return "\n" * m[0].count("\n")

    text = re.sub(r"^\s*(`{3,}|~{3,}|:{3,}).*?^\s*\1\s*$", blank, text, flags=re.M | re.S)
    text = re.sub(r"\$\$.*?\$\$", blank, text, flags=re.S)
    text = re.sub(r"\\begin\{(\w+\*?)\}.*?\\end\{\1\}", blank, text, flags=re.S)
    text = re.sub(r"`[^`]*`", blank, text)
    text = re.sub(r"\$[^$]+\$", blank, text)
    return list(enumerate(text.splitlines(), 1))


@pytest.mark.parametrize("page", ["model.md", "theory/equations.md"])
def test_the_model_pages_write_equations_as_latex(page):
    bad = [(n, line.strip()) for n, line in _prose((DOCS / page).read_text())
           if ASCII_MATH.search(line)]  # fmt: skip
    assert bad == []


def test_the_ascii_math_check_finds_ascii_equations():
    sample = ("Text $m_B$ and `x_B`.\n\n    m_B x_B'' + k_D (x_B - x_D) = F_Bx\n\n"
              "H = 1 - eps cos(Phi)\n")
    assert [n for n, line in _prose(sample) if ASCII_MATH.search(line)] == [3, 5]


def test_long_display_equations_are_broken_or_scroll():
    """Eq. (11a) with its tag is broken over two aligned lines, and display maths that is
    still wider than the column scrolls inside its box instead of being clipped."""
    eq = (DOCS / "theory" / "equations.md").read_text()
    block = re.search(r"\\begin\{equation\*\}((?:(?!\\end\{equation).)*?\\tag\{11a\})", eq,
                      flags=re.S)[1]  # fmt: skip
    assert "\\begin{aligned}" in block and block.count("\\\\") >= 1
    # Sphinx wraps a $$ block that has line breaks in a split environment, where MathJax
    # refuses \tag: tagged multi-line equations are amsmath environments, not $$ blocks
    for page in ("model.md", "theory/equations.md"):
        for dollar in re.findall(r"\$\$(.*?)\$\$", (DOCS / page).read_text(), flags=re.S):
            assert not ("\\tag" in dollar and "\\\\" in dollar), (page, dollar)
    css = (DOCS / "_static" / "lrdocs.css").read_text()
    assert re.search(r"div\.math[^{]*\{[^}]*overflow-x:\s*auto", css)


def test_code_lines_of_100_characters_fit_the_column_at_1280_px():
    """At 1280 px (with a 15 px scroll bar) the stylesheet's side bars, paddings and code font
    leave room for 100 characters of a monospace font (0.6 em each, as DejaVu Sans Mono and
    Liberation Mono), and no tutorial has a longer line."""
    css = (DOCS / "_static" / "lrdocs.css").read_text()
    px = {k: float(v) for k, v in re.findall(r"--lr-([\w-]+):\s*([\d.]+)px;", css)}
    room = (1280 - 15 - px["sidebar-primary-width"] - px["sidebar-secondary-width"]
            - 3 * px["article-padding"] - 2 * px["code-padding"])  # fmt: skip
    assert 100 * 0.6 * px["code-font-size"] <= room
    for var in ("sidebar-primary-width", "sidebar-secondary-width", "article-padding",
                "code-font-size", "code-padding"):  # fmt: skip
        assert f"var(--lr-{var})" in css, var  # each is used, not only declared
    media = css.split("@media (min-width: 1200px)")[1]
    assert ".bd-sidebar-primary" in media and ".bd-sidebar-secondary" in media
    longest = max(len(line) for p in EXAMPLES for line in p.read_text().splitlines())
    assert longest <= 100
