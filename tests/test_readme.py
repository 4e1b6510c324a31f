"""Every README code block runs as written (cheap ones fully, expensive ones with a short span).

The convention (README, "Contributing"; docs/architecture.md): ``python`` and ``bash`` blocks run,
each as a script of its own in a temporary folder with ``docs/`` linked in. A marker comment on the
line before a block shortens it,

    <!-- readme-test: sub "t_end=70.0" "t_end=0.3"; sub "2.0, 7.0" "2.0, 3.0" -->

(every substitution must match), or leaves it out: ``<!-- readme-test: skip "reason" -->``.
Bash blocks made only of ``liquidrotor ...`` lines run through the CLI in this process (one
interpreter start instead of one per line); other bash blocks run in ``bash -e``.
"""

from __future__ import annotations

import os
import re
import runpy
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
RUN = ("python", "bash")

_BLOCK = re.compile(
    r"(?:^<!--\s*readme-test:(?P<marker>.*?)-->\s*\n)?^```(?P<lang>\w*)\n(?P<code>.*?)^```",
    re.S | re.M,
)
_QUOTED = r'"((?:[^"\\]|\\.)*)"'
_SUB = re.compile(rf"sub\s+{_QUOTED}\s+{_QUOTED}")
_SKIP = re.compile(rf"skip\s+{_QUOTED}")


def _unquote(s: str) -> str:
    return s.replace('\\"', '"').replace("\\\\", "\\")


def blocks(text: str | None = None):
    """(line, lang, code, subs, skip) of every fenced block of the README."""
    text = README.read_text(encoding="utf-8") if text is None else text
    out = []
    for m in _BLOCK.finditer(text):
        marker = m.group("marker") or ""
        subs = [(_unquote(a), _unquote(b)) for a, b in _SUB.findall(marker)]
        skip = _SKIP.search(marker)
        if marker.strip() and not subs and not skip:
            raise ValueError(f"README line {text[: m.start()].count(chr(10)) + 1}: bad marker")
        line = text[: m.start("code")].count("\n")
        out.append((line, m.group("lang"), m.group("code"), subs, skip and _unquote(skip.group(1))))
    return out


BLOCKS = [b for b in blocks() if b[1] in RUN]


def test_the_parser_reads_markers_and_finds_every_block():
    text = (
        'a\n<!-- readme-test: sub "x=1" "x=2"; sub "say \\"hi\\"" "q" -->\n```python\nx=1\n```\n'
        '```text\nnot run\n```\n<!-- readme-test: skip "slow" -->\n```bash\nsleep 99\n```\n'
    )
    got = blocks(text)
    assert [(b[1], b[3], b[4]) for b in got] == [
        ("python", [("x=1", "x=2"), ('say "hi"', "q")], None), ("text", [], None),
        ("bash", [], "slow"),
    ]  # fmt: skip
    assert len(BLOCKS) >= 15  # the README's runnable blocks were found


def _apply(code: str, subs, line: int) -> str:
    for old, new in subs:
        assert old in code, f"README block at line {line}: the marker's {old!r} is not in it"
        code = code.replace(old, new)
    return code


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    (tmp_path / "docs").symlink_to(ROOT / "docs")
    (tmp_path / "tests").symlink_to(ROOT / "tests")  # data files the README reads
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("LIQUIDROTOR_CACHE", str(tmp_path.parent / "readme_tables"))
    return tmp_path


def _run_bash(code: str, cwd: Path, line: int) -> None:
    lines = [ln for ln in code.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if lines and all(shlex.split(ln)[0] == "liquidrotor" for ln in lines):
        from liquidrotor.cli import app

        runner = CliRunner()
        for ln in lines:
            res = runner.invoke(app, shlex.split(ln, comments=True)[1:])
            assert res.exit_code == 0, f"README line {line}: {ln}\n{res.output}"
        return
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}:{os.environ['PATH']}"}
    res = subprocess.run(["bash", "-e", "-c", code], cwd=cwd, env=env, capture_output=True,
                         text=True, timeout=600)  # fmt: skip
    assert res.returncode == 0, f"README line {line}:\n{res.stdout}\n{res.stderr}"


@pytest.mark.parametrize(("line", "lang", "code", "subs", "skip"), BLOCKS,
                         ids=[f"line{b[0]}-{b[1]}" for b in BLOCKS])  # fmt: skip
def test_readme_block_runs_as_written(workdir, line, lang, code, subs, skip):
    if skip:
        pytest.skip(f"README line {line}: {skip}")
    code = _apply(code, subs, line)
    if lang == "bash":
        _run_bash(code, workdir, line)
        return
    script = workdir / f"readme_line{line}.py"
    script.write_text(code, encoding="utf-8")
    runpy.run_path(str(script), run_name="__main__")
