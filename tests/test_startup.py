"""Start-up: ``import liquidrotor`` and the command line's ``--help``/``--version`` stay light.

The package exposes its API on first use (PEP 562), the command modules import the analyses
inside their commands, and pint loads with the first quantity, so none of the heavy libraries
(numba, scipy, xarray, dask, matplotlib, netCDF4, pint) is imported before it is needed: they
cost seconds per process (``bench/bench_startup.py`` measures the times; no test here times
anything). Each check runs in a fresh interpreter, since this one has imported everything.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import liquidrotor

SRC = str(Path(liquidrotor.__file__).resolve().parents[1])
HEAVY = ("numba", "xarray", "dask", "distributed", "matplotlib", "scipy", "netCDF4", "pint")
REPORT = f"import json, sys; print(json.dumps(sorted(m for m in {HEAVY!r} if m in sys.modules)))"


def fresh(code: str) -> str:
    """Run ``code`` in a fresh interpreter with this tree first on the path; its last line."""
    env = dict(os.environ, PYTHONPATH=SRC + os.pathsep + os.environ.get("PYTHONPATH", ""))
    done = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr
    return done.stdout.strip().splitlines()[-1]


def test_import_liquidrotor_loads_no_heavy_library():
    assert json.loads(fresh(f"import liquidrotor\n{REPORT}")) == []


@pytest.mark.parametrize("flag", ["--help", "--version"])
def test_cli_help_and_version_load_no_heavy_library(flag):
    code = (
        f"import sys\nsys.argv = ['liquidrotor', {flag!r}]\nfrom liquidrotor.cli import main\n"
        f"try:\n    main()\nexcept SystemExit as e:\n    assert e.code in (0, None), e.code\n"
        f"{REPORT}"
    )
    assert json.loads(fresh(code)) == []


def test_every_public_name_resolves_in_a_fresh_process():
    """``lr.X`` for every name of ``__all__`` is the object its module defines; ``dir`` lists it."""
    code = """
import importlib, json
import liquidrotor as lr
from liquidrotor import Q_, ureg
bad = []
for name in lr.__all__:
    obj = getattr(lr, name)
    if name in lr._WHERE:
        home = importlib.import_module(lr._WHERE[name], "liquidrotor")
        if getattr(home, name) is not obj:
            bad.append(name)
    elif name in lr._MODULES:
        if obj is not importlib.import_module(lr._MODULES[name], "liquidrotor"):
            bad.append(name)
    else:
        bad.append(name)
bad += sorted(set(lr.__all__) - set(dir(lr)))
assert Q_(300, "Hz").to("kHz").magnitude == 0.3
assert isinstance(3 * ureg.Hz, Q_) and lr.bearings.ShortBearing is lr.ShortBearing
print(json.dumps(bad))
"""
    assert json.loads(fresh(code)) == []
    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        liquidrotor.not_a_name  # noqa: B018


def test_bearing_registry_has_every_model_before_their_modules_are_imported():
    """A rotor file names its model: the registry must hold the models the package imports late."""
    code = """
import json
from liquidrotor.bearings.base import bearing_from_dict, registered_models
b = bearing_from_dict({"model": "linear", "K": [[1.0, 0], [0, 1.0]], "D": [[0, 0], [0, 0]]})
print(json.dumps([sorted(registered_models()), type(b).__name__]))
"""
    names, built = json.loads(fresh(code))
    assert {"short", "finite", "linear", "rigid", "contact"} <= set(names)
    assert built == "LinearBearing"


def test_run_up_datasets_have_their_accessor_without_an_eager_package_import():
    """``ds.runup`` is registered by the modules that make run-up Datasets, not by the package."""
    code = """
import json, sys
import xarray as xr
import liquidrotor as lr
before = hasattr(xr.Dataset(), "runup")
lr.runup  # looking the function up imports the run-up's modules
print(json.dumps([before, hasattr(xr.Dataset(), "runup")]))
"""
    assert json.loads(fresh(code)) == [False, True]
