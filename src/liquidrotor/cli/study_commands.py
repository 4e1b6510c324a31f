"""``liquidrotor sweep``, ``reproduce``, ``bearing`` and ``preset``."""

from __future__ import annotations

import logging
import time
import warnings
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from ..errors import ParameterError
from ..model.parameters import Dimensional
from .app import app, set_verbosity
from .common import (
    BearingOpt,
    OutOpt,
    Output,
    RotorArg,
    _enum,
    above,
    add_row,
    checking,
    computing,
    console,
    fail,
    interruptible,
    load,
    say,
    table,
    value,
)

Cavitation = _enum("Cavitation", ("gumbel", "reynolds"))


# ---------------------------------------------------------------------------------- sweep
@app.command("sweep")
def sweep_cmd(
    spec: Annotated[Path, typer.Argument(help="Sweep specification (TOML).")],
    scheduler: Annotated[str | None, typer.Option(
        help="Address of an existing (trusted) Dask scheduler, e.g. tcp://host:8786.")] = None,
    resume: Annotated[bool, typer.Option(help="Continue the sweep in its store.")] = False,
    workers: Annotated[int | None, typer.Option(min=1, help="LocalCluster workers.")] = None,
    verbose: Annotated[bool, typer.Option(
        "--verbose", "-v", help="Show Dask's messages (quiet otherwise).")] = False,
    out: OutOpt = Path("results/sweep"),
) -> None:  # fmt: skip
    """Parameter study on Dask: results in the spec's Zarr store, NetCDF and maps in --out."""
    from ..io import prepare_output_dir
    from ..plots import plot_sweep_map
    from ..studies.sweeps import load_spec, sweep

    verbose = verbose or logging.getLogger("liquidrotor").level == logging.INFO
    set_verbosity(verbose)
    with checking():
        sp = load_spec(spec)
    store = Path(sp.store)
    if store.exists() and not resume:
        fail(f"the sweep store {store} exists: pass --resume to continue it, or remove it")
    with checking("sweep store: "):
        prepare_output_dir(store.parent)
    o = Output(out)
    with interruptible(o), warnings.catch_warnings():
        if not verbose:
            warnings.simplefilter("ignore")  # Dask's port and dashboard warnings
        ds = _run_sweep(sp, scheduler, resume, workers, verbose, sweep, sp.size)
        o.netcdf(ds, "sweep.nc")
        n_fail = int((ds["status"] == 2).sum())
        say(f"{int((ds['status'] == 1).sum())} points done, {n_fail} failed, "
            f"{ds.attrs['computed_this_run']} computed in this run; store {sp.store}")  # fmt: skip
        errs = ds["error"].values[ds["status"].values == 2]
        if n_fail:
            say(f"first failure: {errs[0]}", style="yellow")
        if len([d for d in ds["status"].dims if d != "variant"]) == 2:
            o.figure(plot_sweep_map(ds), "map")
    o.report()
    if n_fail and not (ds["status"] == 1).any():
        fail(f"every point of the sweep failed; the first: {errs[0]}", 1)


def _run_sweep(sp, scheduler, resume, workers, verbose, sweep, total):
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    t0 = time.perf_counter()
    cols = (
        TextColumn("sweep"), BarColumn(),
        TextColumn("{task.completed:.0f}/{task.total:.0f} done, {task.fields[failed]} failed, "
                   "{task.fields[rate]}", markup=False),
        TimeRemainingColumn(),
    )  # fmt: skip
    with Progress(*cols, console=console) as bar:
        task = bar.add_task("sweep", total=total, failed=0, rate="starting workers")

        def report(done, failed, total, computed):
            rate = computed / max(time.perf_counter() - t0, 1e-9)
            bar.update(task, completed=done + failed, total=total, failed=failed,
                       rate=f"{rate:.2f} points/s" if computed else "computing")  # fmt: skip

        try:
            level = logging.INFO if verbose else None
            return sweep(sp, scheduler=scheduler, resume=resume, progress=report,
                         n_workers=workers, log_level=level)  # fmt: skip
        except FileExistsError as exc:
            fail(f"{exc} (pass --resume to continue it)")
        except ConnectionError as exc:
            fail(exc)
        except ParameterError as exc:
            fail(exc)
        except (ValueError, RuntimeError, OSError) as exc:
            fail(exc, 1)


# ---------------------------------------------------------------------------------- reproduce
@app.command()
def reproduce(
    rotor: RotorArg = None,
    bearing: BearingOpt = None,
    quick: Annotated[bool, typer.Option(
        "--quick", help="Reduced version (run-up to 32 s), under a minute.")] = False,
    jobs: Annotated[int | None, typer.Option(
        min=1, help="Run-ups in parallel (default: one per core).")] = None,
    out: OutOpt = Path("results/reproduce"),
) -> None:  # fmt: skip
    """Reproduce the paper: eigenfrequencies, figures 2 to 4, and a report (report.md)."""
    from ..studies.reproduce import reproduce as run

    p = load(rotor, bearing)
    if not isinstance(p, Dimensional) or not p.is_filled:
        fail("reproduce needs a filled [dimensional] rotor")
    o = Output(out, expected_bytes=200_000_000 if not quick else 60_000_000)
    with interruptible(o), console.status("reproducing ...") as status, computing():
        res = run(p, o.path, quick=quick, jobs=jobs, progress=lambda s: status.update(str(s)))
    t = table(f"paper against reproduction ({res.tally()})",
              ("quantity", "paper", "reproduced", "residual", "agrees"))  # fmt: skip
    for r in res.rows:
        add_row(t, *r.cells())
    console.print(t)
    say(f"written to {o.path}: report.md, comparison.json, figures and NetCDF files")


# ---------------------------------------------------------------------------------- bearing
@app.command()
def bearing(
    b_over_r: Annotated[float, typer.Option(
        "--b-over-r", callback=above(0.0), help="Bearing width over radius.")] = 0.5,
    cavitation: Annotated[Cavitation, typer.Option(
        help="Cavitation condition: gumbel (pi film) or reynolds (Swift-Stieber).")] = "gumbel",
    eps: Annotated[float, typer.Option(
        callback=above(-1e-300, 1.0), help="Eccentricity of the pressure-field plot.")] = 0.6,
    out: OutOpt = Path("results/bearing"),
) -> None:  # fmt: skip
    """Bearing characteristics: static load curves, short against finite length, pressure field."""
    from ..bearings.film_solver import solve_reynolds, static_characteristics
    from ..plots import plot_bearing_characteristics

    cav = value(cavitation)
    o = Output(out)
    with interruptible(o), computing():
        short = static_characteristics(b_over_r, model="short")
        fin = static_characteristics(b_over_r, model="finite", cavitation=cav)
        field = solve_reynolds(eps, 0.0, 0.0, 0.0, B_over_R=b_over_r, cavitation=cav)
        t = table(
            f"Static load curve, B/R = {b_over_r:g} ({cav})",
            ("eps", "S short", "S finite", "attitude short [deg]", "attitude finite [deg]"),
        )
        for k in range(0, fin.sizes["eps"], 3):
            add_row(t, f"{float(fin['eps'][k]):.2f}", f"{float(short['sommerfeld'][k]):.4g}",
                    f"{float(fin['sommerfeld'][k]):.4g}",
                    f"{np.degrees(float(short['attitude'][k])):.1f}",
                    f"{np.degrees(float(fin['attitude'][k])):.1f}")  # fmt: skip
        console.print(t)
        o.netcdf(fin, "static_finite.nc")
        o.netcdf(short, "static_short.nc")
        fig = plot_bearing_characteristics({"short (closed form)": short, "finite length": fin},
                                           field)  # fmt: skip
        o.figure(fig, "characteristics")
    o.report()


# ---------------------------------------------------------------------------------- preset
@app.command()
def preset(
    path: Annotated[Path, typer.Argument(help="TOML file to write.")] = Path("paper.toml"),
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Write the built-in default rotor to a TOML file, as a starting point for your own."""
    from ..io import save_rotor
    from ..model import presets

    if path.is_dir():
        fail(f"{path} is a folder; give the name of the TOML file to write")
    if path.exists() and not force:
        fail(f"{path} exists: pass --force to overwrite it")
    with checking(f"{path}: "):
        save_rotor(presets.paper(), path, description="liquidrotor.presets.paper()")
    say(f"written: {path}")
