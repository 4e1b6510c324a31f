"""Public names of a package imported on first use (PEP 562 module ``__getattr__``).

The package and its heavier subpackages list their names with the module defining each; a
name is imported when it is first looked up and then kept in the package, so ``import
liquidrotor`` (and the command line's ``--help``) loads neither numba, scipy, xarray nor
matplotlib until a function needs them.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable


def lazy_exports(
    package: str, names: dict[str, str], modules: dict[str, str] | None = None
) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for ``package``.

    ``names`` maps a public name to the module (relative to ``package``) that defines it,
    ``modules`` a public name to a module that is itself the value.
    """
    modules = modules or {}

    def getattr_(name: str) -> object:
        """Import a public name on first use and keep it in the package."""
        if name in names:
            value = getattr(importlib.import_module(names[name], package), name)
        elif name in modules:
            value = importlib.import_module(modules[name], package)
        else:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        setattr(sys.modules[package], name, value)
        return value

    def dir_() -> list[str]:
        """The package's names with those imported on first use."""
        own = vars(sys.modules[package])
        return sorted(set(own) | set(own.get("__all__", ())) | set(names) | set(modules))

    return getattr_, dir_
