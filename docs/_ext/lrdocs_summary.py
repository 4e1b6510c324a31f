"""The one-line summaries of the API index: the whole first paragraph of a docstring.

Sphinx's autosummary cuts a docstring's first paragraph at its first sentence, found by a period
followed by a space, with a short list of abbreviations ("e.g.", "i.e.", "et al.", "vs.") as the
only exceptions. The package's first paragraphs cite the paper ("eq. (8)", "eqs. (12)-(14)",
"fig. 2", "section 2.3"), so that rule ends many summaries at "eq." or "fig.". A numpydoc
docstring's first paragraph *is* its summary (one or two lines, under 120 characters here), so
the index shows it whole. :func:`summary` is the rule; ``lrdocs.setup`` installs it in place of
autosummary's, and the tests apply it to every public docstring without Sphinx.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

#: Abbreviations after which a period does not end a sentence (what autosummary would cut at).
ABBREVIATIONS = ("eq.", "eqs.", "fig.", "figs.", "no.", "cf.", "sec.", "approx.", "resp.")


def first_paragraph(lines: Sequence[str]) -> list[str]:
    """The lines of the first paragraph (leading blank lines skipped, up to the next blank)."""
    out: list[str] = []
    for line in lines:
        if not line.strip():
            if out:
                break
            continue
        out.append(line)
    return out


def summary(lines: Sequence[str]) -> str:
    """The index summary of a docstring (given as lines): its whole first paragraph, on one line.

    A trailing ``::`` (a literal block follows) becomes a period, as in autosummary.
    """
    text = " ".join(s.strip() for s in first_paragraph(lines))
    return re.sub(r"::$", ".", text)


def ends_in_abbreviation(text: str) -> bool:
    """Whether ``text`` ends with one of :data:`ABBREVIATIONS` (a summary cut too early)."""
    words = text.rstrip().split()
    return bool(words) and words[-1].lower().lstrip("(") in ABBREVIATIONS


def install() -> None:
    """Make ``sphinx.ext.autosummary`` use :func:`summary` (called by ``lrdocs.setup``).

    autosummary's ``Autosummary.get_items`` looks ``extract_summary`` up in its module at each
    call, so replacing the module attribute changes every autosummary table of the build.
    """
    import sphinx.ext.autosummary as autosummary

    def extract_summary(doc: Sequence[str], settings: object) -> str:
        return summary(doc)

    extract_summary.__doc__ = summary.__doc__
    autosummary.extract_summary = extract_summary
