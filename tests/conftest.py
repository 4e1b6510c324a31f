"""Test configuration: deterministic property tests.

Hypothesis draws the same examples on every run (``derandomize``), so CI does not fail on an edge
case found by chance; explore further with ``pytest --hypothesis-profile=explore``.
"""

import os

# BLAS/LAPACK on one thread in the tests and in the processes they start: with two xdist workers
# on two cores, OpenBLAS's spinning threads multiplied the CPU of a dense eig of 336 states by
# 17 at load 8 (1.3 s against 0.08 s). Set before numpy loads OpenBLAS; threadpoolctl covers
# a numpy imported earlier (by a plugin).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from hypothesis import settings  # noqa: E402
from threadpoolctl import threadpool_limits  # noqa: E402

threadpool_limits(1)

settings.register_profile("default", derandomize=True, deadline=None)
settings.register_profile("explore", derandomize=False, deadline=None, max_examples=2000)
settings.load_profile("default")


# typer's CliRunner.invoke rebuilds the click command tree from the Typer app on every call
# (~0.1-0.2 s: all of a refused command's time, and 50 of the 75 s of the two fuzz tests of
# test_reliability.py). The tree depends only on the app's registered commands, which no test
# changes: build it once per app. The command run is the same object typer would build.
import typer.testing  # noqa: E402

_typer_get_command = typer.testing._get_command
_built_commands: dict[int, tuple[object, object]] = {}


def _get_command_once(app):
    app_and_command = _built_commands.get(id(app))
    if app_and_command is None or app_and_command[0] is not app:
        app_and_command = _built_commands[id(app)] = (app, _typer_get_command(app))
    return app_and_command[1]


typer.testing._get_command = _get_command_once
