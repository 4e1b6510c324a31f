"""Command line interface ``liquidrotor ...`` (typer), a thin layer over the Python API.

Every command checks its input first (exit code 2 and a message on stderr), then prepares its
output folder, then computes (exit code 1 when a computation fails, 130 on Ctrl-C); speeds
take units (``300Hz``, ``18000rpm``; plain numbers are in ``--speed-unit``). See
:mod:`.common` for the conventions. Commands by module:

* :mod:`.linear_commands` - ``linear``; :mod:`.views` - ``campbell``, ``unbalance``,
  ``coefficients``;
* :mod:`.runup_commands` - ``runup``;
* :mod:`.branch_commands` - ``bifurcation``, ``ns-curve``; :mod:`.hysteresis_commands` -
  ``hysteresis``;
* :mod:`.study_commands` - ``sweep``, ``reproduce``, ``bearing``, ``preset``;
* :mod:`.liquid_commands` - ``liquid`` (the liquid from its physical data);
* :mod:`.ross_commands` - ``convert-ross`` (a ROSS rotor file as our TOML form);
* :mod:`.structure_commands` - ``modes``, ``stability``, ``equilibrium``, ``draw``,
  ``example`` and the general-rotor halves of ``campbell``, ``unbalance``,
  ``coefficients``, ``runup`` (any rotor file: element tables, ROSS, ``example:<name>``);
  :mod:`.general_nonlinear` - the general-rotor halves of ``bifurcation``, ``ns-curve`` and
  ``liquid`` (``hysteresis`` runs both rotors through one path).

A new command is a function decorated with ``@app.command()`` (``from .app import app``) in
one of these modules or a new one imported below.
"""

from __future__ import annotations

import logging

from . import (  # noqa: F401  (they register their commands)
    branch_commands,
    hysteresis_commands,
    linear_commands,
    liquid_commands,
    ross_commands,
    runup_commands,
    structure_commands,
    study_commands,
    views,
)
from .app import app

__all__ = ["app", "main"]


def main() -> None:  # pragma: no cover - entry point
    """Run the ``liquidrotor`` command (the console script's entry point).

    Sets up logging of warnings to stderr and runs :data:`app` on ``sys.argv``; exits with
    the command's code (0 done, 1 failed computation, 2 bad input, 130 Ctrl-C).
    """
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s: %(message)s")
    app()
