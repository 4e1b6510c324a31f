"""``liquidrotor runup``: run-ups of the variants in parallel, NetCDF files and the run-up views."""

from __future__ import annotations

import math
import os
import time
from pathlib import Path
from typing import Annotated

import typer

from ..errors import ParameterError
from ..model.parameters import Dimensional
from .app import app
from .common import (
    EXIT_FAILED,
    EXIT_INTERRUPTED,
    BearingOpt,
    FormatOpt,
    LengthUnitOpt,
    OutOpt,
    Output,
    RotorArg,
    SpeedUnitOpt,
    Units,
    VariantOpt,
    checking,
    console,
    err,
    fail,
    interruptible,
    load,
    say,
    seconds,
    variants,
)
from .structure_commands import is_general, not_for_general, runup_general

#: Series per variant in a run-up file (positions, speeds, angles), for the size estimate.
SERIES = 16


def check_runup(p, names, kw) -> None:
    """Refuse what the run-up would refuse, before any folder is made or worker started."""
    from ..analyses.runup import RunupOptions
    from ..model.profiles import SpeedProfile

    with checking():
        opts = {k: v for k, v in kw.items() if k not in ("t_end", "f0", "rate")}
        RunupOptions(**opts)
        t_end = kw["t_end"]
        if not (math.isfinite(t_end) and t_end > 0):
            raise ParameterError(f"--t-end must be a time > 0 s, got {t_end!r}")
        prof = SpeedProfile.ramp(kw["f0"], kw["rate"])
        prof.check(t_end)
        omega0 = float(prof.omega(0.0))
        _check_snapshots(p, prof, t_end, kw.get("snapshots", ()))
        for name in names:
            pv = p.variant(name)
            if pv.is_filled and omega0 <= math.sqrt(pv.g / pv.R_F):
                w_min = math.sqrt(pv.g / pv.R_F)
                raise ParameterError(
                    f"start speed {kw['f0']:.4g} Hz is too low for the liquid ring ({name}): "
                    f"omega must exceed sqrt(g/R_F) = {w_min:.4g} rad/s "
                    f"({w_min / (2 * math.pi):.4g} Hz) for a circular liquid distribution"
                )


def _check_snapshots(p, prof, t_end: float, snapshots) -> None:
    """Refuse a --snapshot speed the run never passes (it would be silently missing)."""
    ends = [float(prof.omega(t)) for t in (0.0, t_end)]
    k = math.sqrt(p.C / p.g)  # omega_bar per rad/s
    lo, hi = min(ends) * k, max(ends) * k
    for w in snapshots:
        if not lo - 1e-9 * hi <= w <= hi + 1e-9 * hi:
            hz = [x / (2 * math.pi) for x in sorted(ends)]
            raise ParameterError(
                f"--snapshot at {w / k / (2 * math.pi):.4g} Hz (omega_bar {w:.4g}) is outside "
                f"the run, which goes from {hz[0]:.4g} to {hz[1]:.4g} Hz (omega_bar {lo:.4g} to "
                f"{hi:.4g}) over t_end = {t_end:g} s"
            )


def kernels_cached(module=None) -> bool | None:
    """Whether the compiled kernels a module uses are in numba's cache (None: cannot tell).

    Looks at the numba dispatchers among the module's names (default the run-up's engine) and
    whether their cache index files exist (numba writes them once per installation).
    """
    if module is None:  # the run-up's compiled engine (one dispatcher per problem record)
        from ..analyses.structure_integrator import StructureRunupParams
        from ..integrate.driver import engine_for

        objects = [engine_for(StructureRunupParams)]
    else:
        objects = list(vars(module).values())
    found = []
    for obj in objects:
        cache = getattr(getattr(obj, "_cache", None), "_cache_file", None)
        index = getattr(cache, "_index_path", None)
        if isinstance(index, str | os.PathLike):
            found.append(Path(index).exists())
    return all(found) if found else None


@app.command()
def runup(
    rotor: RotorArg = None,
    bearing: BearingOpt = None,
    variant: VariantOpt = None,
    t_end: Annotated[str, typer.Option(
        "--t-end", help="End time: s, or with a unit (1s, 500ms, 2min).")] = "70",
    f0: Annotated[str, typer.Option(
        help="Start speed (eq. 19): Hz, or with a unit (600rpm).")] = "10",
    rate: Annotated[str, typer.Option(
        help="Ramp rate (eq. 19): Hz/s, or with a unit (1200rpm/s).")] = "20",
    rtol: Annotated[float, typer.Option(help="Relative tolerance.")] = 1e-6,
    fs_out: Annotated[float, typer.Option(help="Output samples per second.")] = 4096.0,
    snapshot: Annotated[list[str] | None, typer.Option(
        help="Speed of an orbit snapshot (repeatable): in --speed-unit or with a unit.")] = None,
    eps_contact: Annotated[float | None, typer.Option(
        help="Journal eccentricity at which the run stops (default the bearing model's limit: "
             "the wall for a film, 1 + max penetration with --contact).")] = None,
    contact: Annotated[bool, typer.Option(
        "--contact", help="Add the bearing wall: penalty contact with Coulomb friction (the run "
                          "goes on through rub; off by default, the paper's model).")] = False,
    contact_stiffness: Annotated[float, typer.Option(
        help="Contact stiffness of the wall, N/m (with --contact).")] = 1e9,
    contact_damping: Annotated[float, typer.Option(
        help="Contact damping, N s/m (with --contact).")] = 2e3,
    friction: Annotated[float, typer.Option(
        help="Coulomb friction coefficient journal/bearing (with --contact).")] = 0.1,
    min_film: Annotated[float, typer.Option(
        help="Minimum film thickness over C at which the film force is held (with --contact).",
    )] = 0.01,
    jobs: Annotated[int | None, typer.Option(
        min=1, help="Variants run in parallel (default: one per core).")] = None,
    speed_unit: SpeedUnitOpt = None,
    length_unit: LengthUnitOpt = None,
    fmt: FormatOpt = "png",
    out: OutOpt = Path("results/runup"),
) -> None:  # fmt: skip
    """Run-up simulation: a NetCDF file per variant, envelopes, orbits and run-up views."""
    from ..units import check_scalar, parse_rate, parse_speed, speed_to_hz

    t_end = seconds(t_end, "--t-end")
    g = load(rotor, general=True)
    if is_general(g):
        return _runup_general(g, locals())
    p = load(rotor, bearing)
    names = variants(p, variant)
    if not isinstance(p, Dimensional):
        fail("a run-up needs a [dimensional] rotor (SI units)")
    u = Units(p, speed_unit, length_unit)
    with checking():
        wall = {"--contact-stiffness": (contact_stiffness, 1e9),
                "--contact-damping": (contact_damping, 2e3), "--friction": (friction, 0.1),
                "--min-film": (min_film, 0.01)}  # fmt: skip
        for name, (v, default) in wall.items():
            check_scalar(v, name)  # nan, inf refused even where they would not be used
            if not contact and v != default:
                raise ParameterError(f"{name} applies to the bearing wall: add --contact")
        if contact:
            p = with_contact(p, contact_stiffness, contact_damping, friction, min_film)
        q0 = parse_speed(f0, default="Hz", name="--f0")
        if not hasattr(q0, "to"):
            raise ParameterError(f"--f0 takes Hz, rpm or rad/s, got {f0!r}")
        kw = dict(t_end=t_end, f0=speed_to_hz(q0, "--f0"), rate=parse_rate(rate, name="--rate"),
                  rtol=rtol, fs_out=fs_out, eps_contact=eps_contact)  # fmt: skip
    if snapshot:
        kw["snapshots"] = tuple(u.omega_bar(s, "--snapshot") for s in snapshot)
    check_runup(p, names, kw)
    size = int(len(names) * (t_end * fs_out + 1) * SERIES * 8)
    o = Output(out, fmt, expected_bytes=size, figures=3 + 3 * len(names))
    jobs_n = max(1, min(jobs or (os.cpu_count() or 1), len(names)))
    runs: dict = {}
    with interruptible(o):
        cached = kernels_cached()
        if cached is False:
            say("first run: compiling the run-up kernels (numba), once per installation - "
                "about 40 s on 2 cores; later runs start at once", style="yellow")  # fmt: skip
        interrupted = run_variants(p, names, kw, jobs_n, o, runs, cached)
        summary(runs, kw["t_end"])
        empty = [name for name, ds in runs.items() if ds.sizes["t"] == 0]
        for name in empty:  # a result all the same: its file is written, it has nothing to draw
            err.print(f"{name}: the run recorded no samples (t_end = {kw['t_end']:g} s, one "
                      f"sample every {1 / kw['fs_out']:g} s; {runs[name].attrs['message']}): "
                      "no figures of it", markup=False, highlight=False)  # fmt: skip
        runup_figures({k: v for k, v in runs.items() if k not in empty}, o, u.figures)
    o.report()
    if interrupted:
        raise typer.Exit(EXIT_INTERRUPTED)
    if runs and len(empty) == len(runs):  # nothing asked for exists: a failed run
        raise typer.Exit(EXIT_FAILED)


def _runup_general(s, kw: dict) -> None:
    """The run-up of a general rotor: the paper's options refused, the speeds in Hz."""
    from ..units import parse_rate, parse_speed, speed_to_hz

    why = "a general rotor's stations are in its file"
    not_for_general(**{"--bearing": (kw["bearing"], why),
                       "--variant": (kw["variant"], "a general rotor has no variants"),
                       "--snapshot": (kw["snapshot"], "not yet (the orbits are drawn at the end)"),
                       "--contact": (kw["contact"], "not yet"),
                       "--eps-contact": (kw["eps_contact"], "not yet"),
                       "--jobs": (kw["jobs"], "a general rotor is one run")})  # fmt: skip
    with checking():
        q0 = parse_speed(kw["f0"], default="Hz", name="--f0")
        if not hasattr(q0, "to"):
            raise ParameterError(f"--f0 takes Hz, rpm or rad/s, got {kw['f0']!r}")
        f0 = speed_to_hz(q0, "--f0")
        rate = parse_rate(kw["rate"], name="--rate")
        t_end = kw["t_end"]
        if not (math.isfinite(t_end) and t_end > 0):
            raise ParameterError(f"--t-end must be a time > 0 s, got {t_end!r}")
    runup_general(s, t_end, f0, rate, kw["rtol"], kw["fs_out"], kw["fmt"], kw["out"])


def with_contact(p, stiffness, damping, friction, min_film):
    """The rotor with its bearing wrapped in a wall (--contact and its options)."""
    from ..bearings import ContactBearing

    film = p.bearing.film if hasattr(p.bearing, "film") else p.bearing
    if not film.has_film:
        raise ParameterError(f"--contact needs a bearing with a film, not {film.model!r}")
    wall = ContactBearing(film=film, stiffness=stiffness, damping=damping, friction=friction,
                          h_min=min_film)  # fmt: skip
    return p.replace(bearing=wall)


def summary(runs: dict, t_end: float) -> None:
    """One line: which variants reached t_end, which ended early and at which speed."""
    early = [f"{n} at {ds.attrs['f_D_final']:.0f} Hz ({ds.attrs['status'].replace('_', ' ')})"
             for n, ds in runs.items() if ds.attrs["status"] != "completed"]  # fmt: skip
    if not runs:
        return
    if early:
        say(f"ended before t_end = {t_end:g} s: " + "; ".join(early), style="yellow")
        if any(ds.attrs["status"] == "film_limit" for ds in runs.values()):
            say("the film model does not hold at the wall (film limit); --contact runs on "
                "through contact", style="yellow")
    else:
        say(f"all variants reached t_end = {t_end:g} s", style="green")


def run_variants(p, names, kw, jobs, o, runs, cached) -> bool:
    """Run the variants with a progress line each ("starting", "queued", then time and speed)."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from ..studies.parallel import runup_variants

    columns = (TextColumn("{task.description}", markup=False), BarColumn(),
               TextColumn("{task.fields[state]}", markup=False), TimeElapsedColumn())  # fmt: skip
    t0 = time.perf_counter()
    seen: set[str] = set()
    interrupted = False
    with Progress(*columns, console=console) as bar:
        tasks = {name: bar.add_task(f"{name:16s}", total=kw["t_end"],
                                    state="starting" if k < jobs else "queued")
                 for k, name in enumerate(names)}  # fmt: skip

        def report(name, t, f_hz):
            if not seen and cached is False:
                say(f"kernels compiled in {time.perf_counter() - t0:.0f} s (once per "
                    "installation)", con=bar.console)  # fmt: skip
            seen.add(name)
            bar.update(tasks[name], completed=t,
                       state=f"t = {t:7.2f} / {kw['t_end']:g} s  {f_hz:7.1f} Hz")  # fmt: skip

        writing = []

        def finished(name, ds):
            runs[name] = ds
            writing.append(name)
            o.netcdf(ds, f"runup_{name}.nc")
            writing.pop()
            style = "green" if ds.attrs["status"] == "completed" else "yellow"
            say(f"{name}: {ds.attrs['message']}", style=style, con=bar.console)

        try:
            runup_variants(p, names, jobs=jobs, report=report, finished=finished, **kw)
        except KeyboardInterrupt:
            if writing:  # Ctrl-C while a file was written: stop here (nothing half-written)
                raise
            interrupted = True
            say("interrupted: keeping what was computed", style="yellow", con=err)
        except ParameterError as exc:
            fail(exc)
        except (ValueError, RuntimeError) as exc:
            fail(exc, EXIT_FAILED)
    # a variant stopped before it computed anything (Ctrl-C) has no run
    stopped = len(runs) < len(names)
    return interrupted or stopped or any(ds.attrs.get("status") == "interrupted"
                                         for ds in runs.values())  # fmt: skip


def runup_figures(runs: dict, o: Output, sc) -> None:
    """Envelopes, orbits, centreline, and per variant spectrogram, full spectrum, waterfall."""
    from ..analyses.runup_views import centreline, full_spectrum
    from ..plots import (
        plot_centreline,
        plot_envelopes,
        plot_full_spectrum,
        plot_orbits,
        plot_spectrogram,
        plot_waterfall,
    )

    if not runs:
        return
    o.figure(plot_envelopes(runs, units=sc), "envelopes")
    try:
        o.figure(plot_orbits(runs, units=sc), "orbits")
    except ValueError as exc:
        say(f"no orbit figure: {exc}")
    lines = {}
    for name, ds in runs.items():
        try:
            lines[name] = centreline(ds)
        except ParameterError as exc:
            say(f"{name}: no centreline: {exc}")
    if lines:
        o.figure(plot_centreline(lines, units=sc), "centreline")
    for name, ds in runs.items():
        if ds.sizes["t"] < 64:
            say(f"{name}: too short for spectra ({ds.sizes['t']} samples)")
            continue
        o.figure(plot_spectrogram(ds.runup.spectrogram()), f"spectrogram_{name}")
        fs = full_spectrum(ds)
        o.figure(plot_full_spectrum(fs, units=sc), f"full_spectrum_{name}")
        o.figure(plot_waterfall(fs, units=sc), f"waterfall_{name}")
