"""``liquidrotor convert-ross``: a ROSS rotor file as this package's TOML form of a rotor."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import OutputWriteError
from ..io import read_ross, save_rotor
from .app import app
from .common import EXIT_FAILED, checking, fail, say


@app.command("convert-ross")
def convert_ross(
    ross_file: Annotated[Path, typer.Argument(help="ROSS rotor file (ross.Rotor.save's TOML).")],
    out: Annotated[Path, typer.Argument(help="The rotor file to write (our TOML form).")],
    linear: Annotated[bool, typer.Option(
        "--linear", help="Interpolate bearing tables linearly (default: monotone cubic).")] = False,
) -> None:  # fmt: skip
    """Convert a ROSS rotor file into a rotor file of element tables ([[shaft]], [[bearing]] ...).

    ROSS's axes (x horizontal, y up) become ours (x down, y horizontal); what cannot be mapped
    (couplings, gears, magnetic or rolling bearings, added mass, axial data) is refused.
    """
    with checking():
        s = read_ross(ross_file, interpolation="linear" if linear else "pchip")
    try:
        save_rotor(s, out, description=f"converted from the ROSS file {ross_file.name}")
    except OutputWriteError as exc:
        fail(exc, EXIT_FAILED)
    say(f"{out}: {len(s.node_order)} nodes, {len(s.shaft)} shaft elements, {len(s.disks)} "
        f"disks, {len(s.bearings)} bearings and seals, {len(s.supports)} supports")  # fmt: skip
