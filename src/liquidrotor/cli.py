"""Command line interface ``liquidrotor ...`` (typer), a thin layer over the Python API."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from . import presets
from .io import load_rotor, save_rotor, write_netcdf
from .linear import balanced_stability, bearing_coefficients, equilibrium, fixed_bearing_frequencies
from .parameters import Dimensional, ParameterError

app = typer.Typer(
    help="Dynamics of liquid-filled rotors in hydrodynamic journal bearings.",
    no_args_is_help=True,
    add_completion=False,
)
console = Console()
log = logging.getLogger("liquidrotor")

VARIANTS = ("empty", "filled", "equivalent_mass")


def _rotor(path: Path | None):
    if path is None:
        return presets.paper()
    try:
        return load_rotor(path)
    except (FileNotFoundError, ParameterError) as exc:
        console.print(f"[red]error:[/red] {exc}")
        raise typer.Exit(2) from None


def _variants(rotor, names: list[str] | None) -> list[str]:
    names = names or (list(VARIANTS) if rotor.is_filled else ["empty"])
    for n in names:
        if n not in VARIANTS:
            console.print(f"[red]error:[/red] --variant must be one of {VARIANTS}, got {n!r}")
            raise typer.Exit(2)
        if n != "empty" and not rotor.is_filled:
            console.print(f"[red]error:[/red] variant {n!r} needs a filled rotor (m_R > 0)")
            raise typer.Exit(2)
    return names


RotorArg = Annotated[
    Path | None, typer.Argument(help="Rotor TOML file; the built-in default rotor if omitted.")
]
VariantOpt = Annotated[
    list[str] | None,
    typer.Option(
        "--variant", "-v", help="empty, filled, equivalent_mass (repeatable; default all)."
    ),
]
OutOpt = Annotated[Path, typer.Option("--out", "-o", help="Output folder.")]


@app.command()
def linear(
    rotor: RotorArg = None,
    variant: VariantOpt = None,
    omega_min: Annotated[float, typer.Option(help="Lowest omega_bar of the scan.")] = 0.5,
    omega_max: Annotated[float, typer.Option(help="Highest omega_bar of the scan.")] = 10.0,
    n: Annotated[int, typer.Option(help="Scan points.")] = 200,
    out: OutOpt = Path("results/linear"),
) -> None:
    """Linear analysis: fixed-bearing eigenfrequencies, balanced-rotor onset of instability."""
    from .plots import VARIANT_STYLE, plot_balanced_stability, save_figure

    p = _rotor(rotor)
    names = _variants(p, variant)
    out.mkdir(parents=True, exist_ok=True)
    table = Table(title="Linear analysis of the balanced rotor")
    for col in (
        "variant",
        "fixed-bearing omega_bar",
        "onset omega_bar",
        "onset [Hz]",
        "whirl ratio",
    ):
        table.add_column(col)
    fig = None
    try:
        for name in names:
            pv = p.variant(name)
            fb = fixed_bearing_frequencies(pv)
            st = balanced_stability(pv, omega_min, omega_max, n)
            hz = pv.hz(st.omega) if (st.omega is not None and isinstance(pv, Dimensional)) else None
            table.add_row(
                name,
                ", ".join(f"{w:.3f}" for w in fb),
                "stable" if st.omega is None else f"{st.omega:.4f}",
                "-" if hz is None else f"{hz:.1f}",
                "-" if st.whirl_ratio is None else f"{st.whirl_ratio:.4f}",
            )
            ds = st.to_dataset()
            ds.attrs["variant"] = name
            ds["fixed_bearing_omega_bar"] = ("fixed_mode", fb)
            write_netcdf(ds, out / f"linear_{name}.nc")
            fig = plot_balanced_stability(
                st, ax=None if fig is None else fig.axes, label=name, style=VARIANT_STYLE[name]
            )
    except ValueError as exc:
        console.print(f"[red]error:[/red] {exc}")
        raise typer.Exit(1) from None
    save_figure(fig, out / "balanced_stability.png")
    console.print(table)
    w_ref = 0.5 * (omega_min + omega_max)
    bc = bearing_coefficients(p.variant(names[0]), w_ref)
    eq = equilibrium(p.variant(names[0]), w_ref)
    console.print(
        f"bearing coefficients ({names[0]}, omega_bar = {w_ref:g}, eps = {eq.eps:.4f}):\n"
        f"  K_bar = {np.array2string(bc.K_bar, precision=4)}\n"
        f"  D_bar = {np.array2string(bc.D_bar, precision=4)}"
    )
    console.print(f"written: {out}/linear_*.nc, {out}/balanced_stability.png")


@app.command()
def preset(
    path: Annotated[Path, typer.Argument(help="TOML file to write.")] = Path("paper.toml"),
) -> None:
    """Write the built-in default rotor to a TOML file, as a starting point for your own."""
    save_rotor(presets.paper(), path, description="liquidrotor.presets.paper()")
    console.print(f"written: {path}")


def main() -> None:  # pragma: no cover - entry point
    logging.basicConfig(level=logging.WARNING)
    app()
