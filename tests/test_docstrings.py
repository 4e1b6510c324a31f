"""Every public name has a numpydoc docstring: summary, parameters, returns, examples.

Public names are those of ``liquidrotor.__all__`` (and of the modules listed there), the
``__all__`` of the subpackages and modules that define one (:data:`SUBPACKAGES`), and the public
methods and properties that the exported classes define themselves. Each is checked with
:func:`numpydoc.validate.validate` for the codes of :data:`ENFORCED`; the functions and classes
of ``liquidrotor.__all__`` must have an Examples section as well (EX01), whose doctests run
under ``pytest --doctest-modules``. The checker is tested once on a synthetic module with bad
docstrings.
"""

from __future__ import annotations

import ast
import functools
import importlib
import inspect
import sys
import textwrap
import types
import typing

import numpydoc.docscrape
import numpydoc.validate
import pytest

import liquidrotor

#: Subpackages and modules whose ``__all__`` is public besides ``liquidrotor.__all__``
#: (``analyses`` and ``studies`` export nothing of their own: their public names are those
#: re-exported by the package).
SUBPACKAGES = (
    "liquidrotor.bearings",
    "liquidrotor.model",
    "liquidrotor.structure",
    "liquidrotor.continuation",
    "liquidrotor.integrate",
    "liquidrotor.plots",
    "liquidrotor.io",
    "liquidrotor.units",
    "liquidrotor.errors",
    "liquidrotor.cli",
)

#: Public although no ``__all__`` lists them: the ``ds.runup`` accessor and the run-up measures
#: the README names in :mod:`liquidrotor.postprocess`.
EXTRA = (
    "liquidrotor.analyses.postprocess.RunupAccessor",
    "liquidrotor.analyses.postprocess.whirl_onset",
    "liquidrotor.analyses.postprocess.departure_time",
    "liquidrotor.analyses.postprocess.exceed_ratio_speed",
    "liquidrotor.analyses.postprocess.orbit_radius",
)

#: numpydoc's codes that every public name must pass.
ENFORCED = {
    "GL08": "no docstring",
    "SS01": "no one-line summary",
    "PR01": "a parameter of the signature is not documented",
    "PR02": "a documented parameter is not in the signature",
    "PR03": "parameters documented in another order than the signature's",
    "PR04": "a parameter has no type",
    "PR07": "a parameter has no description",
    "RT01": "a function that returns something has no Returns section",
    "YD01": "a generator has no Yields section",
}
#: Enforced for the functions and classes of ``liquidrotor.__all__`` only.
ENFORCED_TOP = {"EX01": "no Examples section"}
#: Checked here, beyond numpydoc: it has no check of Raises, and it skips the description of a
#: parameter whose type is a set of choices (``{"SI", "dimensionless"}``).
ENFORCED_HERE = {
    "RS01": "the function's own body raises, but there is no Raises section",
    "PR07": "a parameter has no description",
}

#: Names left out with their members, each with the reason (keep this short). An exemption
#: that is no longer needed fails :func:`test_exemptions_are_current`.
EXEMPT: dict[str, str] = {
}


def _defined_here(obj) -> bool:
    return (getattr(obj, "__module__", "") or "").startswith("liquidrotor")


def _is_api(obj) -> bool:
    return (inspect.isclass(obj) or inspect.isfunction(obj)) and _defined_here(obj)


def _path(obj) -> str:
    return f"{obj.__module__}.{obj.__qualname__}"


def _module_names(mod: types.ModuleType) -> list[str]:
    names = getattr(mod, "__all__", None)
    if names is None:
        names = [n for n, v in vars(mod).items() if not n.startswith("_")
                 and _is_api(v) and v.__module__ == mod.__name__]  # fmt: skip
    return list(names)


def _members(cls) -> list[tuple[str, object]]:
    """(import path, object) of the public methods and properties the package defines."""
    out = {}
    for klass in cls.__mro__:
        if not _defined_here(klass):
            continue
        for name, attr in vars(klass).items():
            if name.startswith("_") or name in out:
                continue
            if isinstance(attr, (staticmethod, classmethod)):
                attr = attr.__func__
            if isinstance(attr, property) or inspect.isfunction(attr):
                out[name] = (f"{_path(klass)}.{name}", attr)
    return list(out.values())


def _returned_classes(obj) -> list[type]:
    """Classes of the package named in a function's return annotation."""
    func = getattr(obj, "fget", obj)
    ann = getattr(func, "__annotations__", {}).get("return") if inspect.isfunction(func) else None
    if isinstance(ann, str):
        try:
            ann = eval(ann, func.__globals__)
        except (NameError, AttributeError, TypeError, SyntaxError):
            return []
    return [a for a in (ann, *typing.get_args(ann)) if inspect.isclass(a) and _defined_here(a)]


@functools.cache
def public_objects() -> dict[str, tuple[object, bool]]:
    """Import path -> (object, in ``liquidrotor.__all__`` directly) of every public name."""
    found: dict[str, tuple[object, bool]] = {}

    def add(obj, top: bool) -> None:
        if not _is_api(obj):
            return
        path = _path(obj)
        found[path] = (obj, top or found.get(path, (None, False))[1])
        if inspect.isclass(obj):
            for member_path, attr in _members(obj):
                found.setdefault(member_path, (attr, False))

    for name in liquidrotor.__all__:
        obj = getattr(liquidrotor, name)
        if inspect.ismodule(obj):
            for sub in _module_names(obj):
                add(getattr(obj, sub), False)
        else:
            add(obj, True)
    for modname in SUBPACKAGES:
        mod = importlib.import_module(modname)
        for name in _module_names(mod):
            add(getattr(mod, name), False)
    for path in EXTRA:
        add(numpydoc.validate.Validator._load_obj(path), False)
    for obj, _ in list(found.values()):
        for cls in _returned_classes(obj):
            add(cls, False)
    return found


class _Validator(numpydoc.validate.Validator):
    """numpydoc's validator with two conventions of the package.

    * An override without a docstring of its own has its base's (``inspect.getdoc``, as
      Sphinx's autodoc shows it): a protocol method is documented once, where it is defined,
      and the override's signature is checked against that documentation.
    * A dataclass's or named tuple's constructor parameters are its fields, which result
      objects document under Attributes (numpydoc's convention for what a user reads rather
      than passes): for a class, Attributes entries named like a constructor parameter count
      as documenting it (PR01). PR02 still flags Parameters entries not in the signature.
    * ``# numpydoc ignore=`` comments are not honoured: every exemption is in :data:`EXEMPT`.
    """

    def __init__(self, doc_object):
        super().__init__(doc_object)
        self.raw_doc = inspect.getdoc(self.obj) or ""

    @functools.cached_property
    def doc_all_parameters(self):
        params = super().doc_all_parameters
        if inspect.isclass(self.obj):
            sig = set(self.signature_parameters)
            for name, value in self._doc_parameters(["Attributes"]).items():
                if name in sig:
                    params.setdefault(name, value)
        return params

    # No "# numpydoc ignore=..." comments: exemptions are listed in EXEMPT (and numpydoc would
    # tokenize the whole source file again for every object to look for them).
    source_file_name = None

    # numpydoc recomputes these on every access (once per parameter): computed once here
    section_titles = functools.cached_property(numpydoc.validate.Validator.section_titles.fget)
    signature_parameters = functools.cached_property(
        numpydoc.validate.Validator.signature_parameters.fget
    )


@functools.cache
def _functions_of(filename: str) -> dict[int, ast.AST]:
    """The function definitions of a source file by first line (decorators included)."""
    with open(filename, encoding="utf-8") as fh:
        tree = ast.parse(fh.read())
    return {min([n.lineno, *(d.lineno for d in n.decorator_list)]): n for n in ast.walk(tree)
            if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)}  # fmt: skip


def _own_raises(func) -> bool:
    """Whether the function's own body (not a nested function) has a ``raise X``."""
    func = inspect.unwrap(func)
    node = _functions_of(func.__code__.co_filename).get(func.__code__.co_firstlineno)
    if node is None:
        return False
    todo = list(ast.iter_child_nodes(node))
    while todo:
        node = todo.pop()
        if isinstance(node, ast.Raise) and node.exc is not None:
            return True
        if not isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda | ast.ClassDef):
            todo.extend(ast.iter_child_nodes(node))
    return False


def _checks_here(obj, doc) -> list[tuple[str, str]]:
    errs = []
    if inspect.isfunction(obj) and _own_raises(obj) and not doc["Raises"]:
        errs.append(("RS01", ENFORCED_HERE["RS01"]))
    for sec in ("Parameters", "Other Parameters"):
        for prm in doc[sec]:
            if not "".join(prm.desc).strip():
                errs.append(("PR07", f"parameter {prm.name!r} has no description"))
    return errs


def docstring_errors(obj, top: bool) -> list[tuple[str, str]]:
    """The enforced errors of one object (a class, function or property)."""
    if isinstance(obj, property):
        doc = inspect.cleandoc(obj.__doc__ or "")
        summary = numpydoc.docscrape.NumpyDocString(doc)["Summary"] if doc else []
        return [] if summary else [("SS01" if doc else "GL08", "property")]
    doc = numpydoc.docscrape.get_doc_object(
        obj, doc=inspect.getdoc(obj) or "", config={"show_class_members": False}
    )
    res = numpydoc.validate.validate(doc, validator_cls=lambda obj_name: _Validator(obj_name))
    codes = ENFORCED | (ENFORCED_TOP if top else {})
    if inspect.isclass(obj):
        codes = {c: m for c, m in codes.items() if c != "PR03"}  # fields under two sections
    errs = [(code, msg) for code, msg in res["errors"] if code in codes]
    if not any(code == "GL08" for code, _ in errs):
        errs += [e for e in _checks_here(obj, doc) if e not in errs]
    return errs


def _exempt(path: str) -> bool:
    return any(path == e or path.startswith(e + ".") for e in EXEMPT)


@functools.cache
def _report() -> tuple[int, dict[str, list[tuple[str, str]]]]:
    objects = public_objects()
    bad = {}
    for path, (obj, top) in sorted(objects.items()):
        if _exempt(path):
            continue
        errs = docstring_errors(obj, top)
        if errs:
            bad[path] = errs
    return len(objects), bad


def test_every_public_name_has_a_complete_docstring():
    n, bad = _report()
    assert n > 400  # the collector found the API
    report = "\n".join(f"{p}: " + "; ".join(f"{c} {m}" for c, m in e) for p, e in bad.items())
    assert not bad, f"{len(bad)} public names with incomplete docstrings:\n{report}"


def test_exemptions_are_current():
    objects = public_objects()
    gone = set(EXEMPT) - set(objects)
    assert not gone, f"exempted names that are not public: {gone}"
    needed = {e for e in EXEMPT for p, (obj, top) in objects.items()
              if (p == e or p.startswith(e + ".")) and docstring_errors(obj, top)}  # fmt: skip
    assert needed == set(EXEMPT), f"remove the exemptions of {set(EXEMPT) - needed}"


BAD_MODULE = '''
def no_doc(x):
    return x


def bad(x, y, *, z=1):
    """

    Parameters
    ----------
    x : float
        Fine.
    w : float
        Not a parameter.
    """
    return x + y


def raises(x, unit="SI"):
    """Check a number.

    Parameters
    ----------
    x : float
        The number.
    unit : {"SI", "dimensionless"}

    Examples
    --------
    >>> raises(1.0)
    """
    if x < 0:
        raise ValueError("negative")


def good(x):
    """Double a number.

    Parameters
    ----------
    x : float
        The number.

    Returns
    -------
    float

    Raises
    ------
    TypeError
        For anything but a number.

    Examples
    --------
    >>> good(2.0)
    4.0
    """
    if not isinstance(x, float | int):
        raise TypeError("a number")
    return 2 * x
'''


def test_the_checker_fails_on_bad_docstrings(tmp_path, monkeypatch):
    (tmp_path / "liquidrotor_fake_docs.py").write_text(textwrap.dedent(BAD_MODULE))
    monkeypatch.syspath_prepend(str(tmp_path))
    mod = importlib.import_module("liquidrotor_fake_docs")
    try:
        codes = {n: {c for c, _ in docstring_errors(getattr(mod, n), True)}
                 for n in ("no_doc", "bad", "raises", "good")}  # fmt: skip
    finally:
        sys.modules.pop("liquidrotor_fake_docs", None)
    assert codes["no_doc"] == {"GL08"}
    assert codes["bad"] >= {"SS01", "PR01", "PR02", "RT01", "EX01"}
    assert codes["raises"] == {"RS01", "PR07"}
    assert codes["good"] == set()
    assert _is_api(mod.good)  # the collector would pick such a module up


@pytest.mark.parametrize("name", ["Campbell", "runup", "Dimensional"])
def test_the_collector_finds_classes_functions_and_methods(name):
    objects = public_objects()
    obj = getattr(liquidrotor, name)
    assert objects[_path(obj)][1]
    if inspect.isclass(obj):
        assert any(p.startswith(_path(obj) + ".") for p in objects)
