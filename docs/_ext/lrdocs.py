"""Local Sphinx extension: reference tables generated from the code at build time.

Directives (each renders reST from :mod:`lrdocs_tables` or :mod:`lrdocs_results`):

* ``.. lr-rotor-keys:: TABLE`` - the keys of one table of a rotor or fill file;
* ``.. lr-sweep-keys::`` and ``.. lr-sweep-analyses::`` - the sweep spec;
* ``.. lr-structure-paths::`` - the element paths of a general rotor's parameters;
* ``.. lr-result-file:: PATTERN`` - a result file type, produced by running the command;
* ``.. lr-validation::`` - the tests, what each checks, from their docstrings;
* ``.. lr-api-check::`` - fails the build when a name of ``liquidrotor.__all__`` has no entry
  in the API reference (``docs/reference/api.rst``).

It also makes autosummary's index show each docstring's whole first paragraph
(:mod:`lrdocs_summary`: the default rule cuts at the period of "eq.").
"""

from __future__ import annotations

import re
from pathlib import Path

import lrdocs_results as results
import lrdocs_summary
import lrdocs_tables as tables
from docutils import nodes
from docutils.parsers.rst import directives
from docutils.statemachine import StringList
from sphinx.util.docutils import SphinxDirective

ROOT = Path(__file__).resolve().parents[2]


class _RstDirective(SphinxDirective):
    """A directive whose output is reST text (parsed in place, titles allowed)."""

    def lines(self) -> list[str]:  # pragma: no cover - overridden
        raise NotImplementedError

    def run(self):
        from sphinx.util.nodes import nested_parse_with_titles

        node = nodes.container()
        flat = [line for item in self.lines() for line in item.split("\n")]
        text = StringList(flat, source=f"<{self.name} {' '.join(self.arguments)}>")
        nested_parse_with_titles(self.state, text, node)
        return node.children


class RotorKeys(_RstDirective):
    required_arguments = 1
    final_argument_whitespace = True

    def lines(self):
        table = self.arguments[0]
        rows = tables.rotor_file_rows()[table]
        note = tables.table_note(table)
        cols = [("key", "key"), ("unit", "unit"), ("default", "default"), ("range", "allowed"),
                ("description", "description")]  # fmt: skip
        shown = [{**r, "key": f"``{r['key']}``"} for r in rows]
        return ([note, ""] if note else []) + tables.list_table(shown, cols, (12, 12, 14, 22, 40))


class SweepKeys(_RstDirective):
    def lines(self):
        keys, _ = tables.sweep_spec_rows()
        shown = [{**r, "key": f"``{r['key']}``", "table": f"``[{r['table']}]``"} for r in keys]
        cols = [("table", "table"), ("key", "key"), ("default", "default"),
                ("description", "description")]  # fmt: skip
        return tables.list_table(shown, cols, (12, 14, 18, 56))


class SweepAnalyses(_RstDirective):
    def lines(self):
        _, analyses = tables.sweep_spec_rows()
        shown = [{**r, "analysis": f"``{r['analysis']}``"} for r in analyses]
        cols = [("analysis", "analysis"), ("description", "what"), ("options", "options"),
                ("outputs", "outputs (unit)"), ("rotor", "rotor")]  # fmt: skip
        return tables.list_table(shown, cols, (14, 28, 26, 22, 10))


class StructurePaths(_RstDirective):
    def lines(self):
        cols = [("table", "table"), ("element", "element"), ("fields", "numeric fields (unit)")]
        return tables.list_table(tables.structure_path_rows(), cols, (22, 22, 56))


class ResultFile(_RstDirective):
    """``.. lr-result-file:: runup_<variant>.nc``: the file as the command writes it."""

    required_arguments = 1
    option_spec = {"command": directives.unchanged}  # noqa: RUF012

    def lines(self):
        pattern = self.arguments[0]
        key, name = results.FILES[pattern]
        key = self.options.get("command", key)
        folder = results.produce(key)
        d = results.describe_file(folder / name)
        out = [
            f"Produced while these pages were built by ``{results.command_line(key)}``, "
            f"which wrote: {', '.join(f'``{n}``' for n in results.written(key))}.",
            "",
        ]
        if d["kind"] == "csv":
            cols = [{"i": str(i + 1), "column": f"``{c}``"} for i, c in enumerate(d["columns"])]
            return out + tables.list_table(cols, [("i", "#"), ("column", "column")], (5, 95))
        if d["kind"] == "json":
            keys = [{"key": f"``{k}``"} for k in d["keys"]]
            head = "A list of rows, one per compared quantity, each with the keys:"
            return [*out, head, "", *tables.list_table(keys, [("key", "key")])]
        dims = ", ".join(f"``{k}`` ({v})" for k, v in d["dims"].items()) or "none"
        out += [f"**Dimensions** (sizes of this tiny run): {dims}.", ""]
        cols = [("name", "name"), ("dims", "dimensions"), ("units", "units"),
                ("dtype", "type"), ("description", "description")]  # fmt: skip

        def named(rows):
            return [{**r, "name": f"``{r['name']}``", "units": _escape(r["units"]),
                     "description": _escape(r["description"])} for r in rows]  # fmt: skip

        widths = (18, 16, 14, 10, 42)
        if d["coords"]:
            out += ["**Coordinates**", "", *tables.list_table(named(d["coords"]), cols, widths)]
        out += ["**Variables**", "", *tables.list_table(named(d["data_vars"]), cols, widths)]
        if d["attrs"]:
            acols = [("name", "attribute"), ("type", "type"), ("example", "value in this run")]
            shown = [{**a, "name": f"``{a['name']}``", "example": _literal(a["example"])}
                     for a in d["attrs"]]  # fmt: skip
            out += ["**Attributes**", "", *tables.list_table(shown, acols, (25, 10, 65))]
        return out


def _literal(text: str) -> str:
    text = " ".join(text.replace("`", "'").split()).rstrip("\\")
    return f"``{text}``" if text else " "


def _escape(text: str) -> str:
    """Free text (a dataset's units or long_name) as reST that shows it as it is."""
    import re

    text = text.replace("\\", "\\\\")
    text = re.sub(r"([*|`])", r"\\\1", text)
    return re.sub(r"_(?=\W|$)", r"\\_", text)


class Validation(_RstDirective):
    def lines(self):
        rows = tables.validation_rows(ROOT / "tests")
        overview = [{"file": f"``tests/{r['file']}``", "summary": _text(r["summary"]),
                     "n": str(len(r["tests"]))} for r in rows]  # fmt: skip
        out = tables.list_table(overview, [("file", "file"), ("summary", "what it checks"),
                                           ("n", "tests")], (22, 70, 8))  # fmt: skip
        for r in rows:
            title = f"tests/{r['file']}"
            out += [title, "~" * len(title), ""]
            rest = r["doc"].split("\n\n", 1)[1] if "\n\n" in r["doc"] else ""
            if rest.strip():
                out += [_text(p) + "\n" for p in rest.split("\n\n")]
            t = [{"test": f"``{n}``", "doc": _text(d) or _humanised(n)} for n, d in r["tests"]]
            out += tables.list_table(t, [("test", "test"), ("doc", "what it checks")], (40, 60))
        return out


def _humanised(name: str) -> str:
    """A test's name as words (for tests without a docstring: the name says what they check)."""
    words = name.split(".")[-1].removeprefix("test_").replace("_", " ")
    return words[:1].upper() + words[1:] + "."


class ApiCheck(SphinxDirective):
    def run(self):
        missing = tables.missing_api_entries(Path(self.env.srcdir) / "reference" / "api.rst")
        if missing:
            raise self.error(f"names of liquidrotor.__all__ without an API entry: {missing}")
        return []


# ------------------------------------------------------------------ docstrings
_LITERAL = re.compile(r"(``.+?``|`[^`]+`_?)")
_PIPES = re.compile(r"(?<![\\\w|])\|(?=[^\s|])([^|`]*?[^\s|\\])\|(?![\w|])")
_STAR_OPEN = re.compile(r"(?<![\\*\w])\*(?=[^\s*])")
_STAR_CLOSE = re.compile(r"(?<=[^\s*\\])\*(?![\w*])")


def _plain_text(segment: str) -> str:
    """Absolute values |x| and a lone *args are text, not substitutions or emphasis."""
    segment = _PIPES.sub(r"\\|\1\\|", segment)
    out, pos = [], 0
    for m in _STAR_OPEN.finditer(segment):
        if m.start() < pos:
            continue
        close = _STAR_CLOSE.search(segment, m.end())
        if close is None:
            out.append(segment[pos:m.start()] + "\\*")
            pos = m.end()
        else:
            out.append(segment[pos:close.end()])
            pos = close.end()
    return "".join(out) + segment[pos:]


def _fix_line(line: str) -> str:
    s = line.strip()
    if s.startswith(("+-", "+=", ">>>", "...")) or (s.startswith("|") and s.endswith("|")):
        return line  # a grid table or a doctest
    parts = _LITERAL.split(line)
    return "".join(p if i % 2 else _plain_text(p) for i, p in enumerate(parts))


def _join_long_terms(lines: list[str]) -> list[str]:
    """Join a definition-list term written over several lines (docutils wants one line).

    A run of several lines followed directly by a more indented line is an error in reST
    unless it is a list item, a field, a directive or a doctest; as a term it means one line.
    """
    def indent(s):
        return len(s) - len(s.lstrip())

    res: list[str] = []
    i, n = 0, len(lines)
    while i < n:
        if not lines[i].strip():
            res.append(lines[i])
            i += 1
            continue
        ind, j = indent(lines[i]), i
        while j < n and lines[j].strip() and indent(lines[j]) == ind:
            j += 1
        para = lines[i:j]
        if (j < n and lines[j].strip() and indent(lines[j]) > ind and len(para) > 1
                and not para[-1].rstrip().endswith("::")
                and not re.match(r"\s*([*+-] |\d+\. |#\. |:|\.\. |>>>)", para[0])):
            para = [para[0].rstrip() + " " + " ".join(p.strip() for p in para[1:])]
        res += para
        i = j
    return res


def fix_docstring(app, what, name, obj, options, lines):
    """Make the package's plain-text docstrings valid reST without changing what they say.

    Docstrings write maths as text: ``|dX|`` (an absolute value, not a substitution), a lone
    ``*parameters`` (not emphasis), and sometimes a definition term over several lines.
    """
    fixed = _join_long_terms([_fix_line(s) for s in lines])
    lines[:] = fixed


def skip_top_level_names(app, what, name, obj, skip, options):
    """On a subpackage's page, leave out what has its own page as ``liquidrotor.<name>``."""
    import liquidrotor

    if what == "module" and any(obj is getattr(liquidrotor, n, None) for n in liquidrotor.__all__):
        return True
    return None


# ------------------------------------------------------------------ the command line
_ORDER = ("runup", "linear", "campbell", "unbalance", "coefficients", "bifurcation", "ns-curve",
          "hysteresis", "sweep", "reproduce", "bearing", "liquid", "preset")  # fmt: skip


def _text(s: str) -> str:
    """Help text as reST: options such as --speed-unit as literals (not en dashes)."""
    s = _fix_line(" ".join((s or "").split())).replace("_ ", "\\_ ")
    return re.sub(r"(?<![\w`-])(--[a-z][\w-]*)", r"``\1``", s)


class Cli(_RstDirective):
    """The ``liquidrotor`` command and every subcommand: usage, help and options, from the
    typer application itself (its click-compatible command objects)."""

    def lines(self):
        import typer._click as click  # typer >= 0.16 carries its own copy of click
        import typer.main

        from liquidrotor.cli import app

        group = typer.main.get_command(app)
        ctx = click.Context(group, info_name="liquidrotor")
        out = self._command(group, ctx, "liquidrotor", "-")
        names = sorted(group.commands, key=lambda n: (_ORDER.index(n) if n in _ORDER else 99, n))
        for name in names:
            cmd = group.commands[name]
            sub = click.Context(cmd, info_name=name, parent=ctx)
            out += self._command(cmd, sub, f"liquidrotor {name}", "~")
        return out

    @staticmethod
    def _command(cmd, ctx, title, underline):
        out = [f"``{title}``", underline * (len(title) + 4), ""]
        out += ["::", "", "    " + cmd.get_usage(ctx), ""]
        if cmd.help:
            out += [_text(p) + "\n" for p in cmd.help.split("\n\n")]
        rows = []
        for p in cmd.params:
            rec = p.get_help_record(ctx)
            if rec is None:
                continue
            opts, help_ = rec
            rows.append({"opt": f"``{opts}``", "help": _text(help_)})
        rows.append({"opt": "``--help``", "help": "Show the help and exit."})
        out += tables.list_table(rows, [("opt", "option or argument"), ("help", "meaning")],
                                 (35, 65))  # fmt: skip
        return out


def setup(app):
    lrdocs_summary.install()
    app.connect("autodoc-process-docstring", fix_docstring)
    app.connect("autodoc-skip-member", skip_top_level_names)
    app.add_directive("lr-cli", Cli)
    app.add_directive("lr-rotor-keys", RotorKeys)
    app.add_directive("lr-sweep-keys", SweepKeys)
    app.add_directive("lr-sweep-analyses", SweepAnalyses)
    app.add_directive("lr-structure-paths", StructurePaths)
    app.add_directive("lr-result-file", ResultFile)
    app.add_directive("lr-validation", Validation)
    app.add_directive("lr-api-check", ApiCheck)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
