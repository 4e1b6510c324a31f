"""Command line: the README's commands, every error path with its exit code and message on stderr.

Exit codes: 0 done, 2 bad usage or input (nothing computed, no output folder made), 1 a failed
computation, 130 Ctrl-C. Messages are text: square brackets print as they are.
"""

import re
import time

import pytest
import xarray as xr
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor.cli import app
from liquidrotor.units import number

runner = CliRunner()


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def flat(text: str) -> str:
    """Output with its line breaks and runs of spaces as single spaces (tables wrap)."""
    return " ".join(text.split())


def test_version():
    res = run("--version")
    assert res.exit_code == 0 and res.stdout.strip() == f"liquidrotor {lr.__version__}"


def test_linear_on_default_rotor_writes_results(tmp_path):
    res = run("linear", "--n", "20", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    assert "onset" in res.stdout
    for name in ("empty", "filled", "equivalent_mass"):
        with xr.open_dataset(tmp_path / f"linear_{name}.nc") as ds:
            assert ds.attrs["variant"] == name and ds.attrs["status"] == "onset"
            assert 2.0 < ds.attrs["onset_omega_bar"] < 3.5
            assert "f_D" in ds.coords  # SI speeds beside omega_bar
    assert (tmp_path / "balanced_stability.png").stat().st_size > 10_000
    assert not list(tmp_path.glob(".*part"))


def test_linear_prints_K_and_D_in_si_at_the_named_speeds(tmp_path):
    res = run("linear", "-v", "empty", "--n", "5", "--speed-min", "300Hz", "--speed-max",
              "30000rpm", "--at", "24000rpm", "--speed-unit", "Hz", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    bc = lr.bearing_coefficients(lr.presets.paper().variant("empty"), lr.Q_(400, "Hz"))
    assert "K [N/m]" in res.stdout and "D [N s/m]" in res.stdout and "f = 400 Hz" in res.stdout
    assert number(bc.K[0, 1]) in res.stdout and number(bc.D[1, 1]) in res.stdout


def test_linear_with_a_rigid_bearing_says_there_is_no_film(tmp_path):
    res = run("linear", "--bearing", "rigid", "--n", "5", "-v", "empty", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    assert "no film stiffness or damping" in res.stdout


def test_preset_round_trip_and_no_silent_overwrite(tmp_path):
    f = tmp_path / "paper.toml"
    assert run("preset", f).exit_code == 0
    res = run("preset", f)
    assert res.exit_code == 2 and "pass --force" in res.stderr
    assert run("preset", f, "--force").exit_code == 0
    res = run("linear", f, "-v", "empty", "--n", "5", "--out", tmp_path / "o")
    assert res.exit_code == 0, res.output


def _files(tmp_path):
    (tmp_path / "afile").write_text("x")
    (tmp_path / "unknown_key.toml").write_text("[dimensional]\nm_B = 0.1\nbogus = 3\n")
    (tmp_path / "water.toml").write_text(
        "[liquid]\nradius = 0.05\nlength = 0.25\nfilling_ratio = 0.8\nviscosity = 0.0\n"
        "mass = 0.75\n"
    )
    (tmp_path / "dimensionless.toml").write_text(
        "[dimensionless]\nm_B = 0.1\nm_D = 0.9\nk_D = 20.0\nd_a = 0.0\nrho = 0.1\nsigma = 1.0\n"
    )


ERRORS = [
    (("linear", "{tmp}/nope.toml"), "rotor file not found: {tmp}/nope.toml"),
    (("linear", "{tmp}/[/x].toml"), "[/x].toml"),  # markup in a file name: printed, no crash
    (("linear", "{tmp}/unknown_key.toml"), "[dimensional]: unknown key 'bogus'"),
    (("runup", "{tmp}/dimensionless.toml"), "needs a [dimensional] rotor"),
    (("linear", "-v", "half"), "'half' is not one of 'empty', 'filled', 'equivalent_mass'"),
    (("linear", "--bearing", "slick"), "is not one of 'short', 'finite', 'finite-reynolds'"),
    (("ns-curve", "--kind", "XY"), "is not one of 'NS', 'PD', 'LP', 'first'"),
    (("bearing", "--cavitation", "elrod"), "is not one of 'gumbel', 'reynolds'"),
    (("bearing", "--b-over-r", "0"), "must be > 0"),
    (("linear", "--speed-min", "3mm"), "--speed-min: '3mm' is a length, not a speed"),
    (("campbell", "--speed-max", "2 parsecs"), "--speed-max: '2 parsecs' is a length"),
    (("campbell", "--speed-max", "2 xyzzy"), "--speed-max: unknown unit 'xyzzy'"),
    (("linear", "--speed-min", "5", "--speed-max", "2"), "--speed-max must be above --speed-min"),
    (("runup", "--f0", "1", "--t-end", "1"), "too low for the liquid ring"),
    (("runup", "--rate", "3mm"), "--rate must be a speed per time"),
    (("linear", "--out", "{tmp}/afile"), "is not a folder"),
    (("campbell", "--threshold", "nan"), "--threshold must be a finite log decrement"),
    (("unbalance", "--e-D", "3Hz"), "--e-D: '3Hz' is"),
    (("coefficients", "--bearing", "rigid"), "has no stiffness or damping"),
    (("ns-curve", "--second", "sigmma"), "--second must be a Dimensionless parameter"),
    (("sweep", "{tmp}/nope.toml"), "sweep spec not found"),
    (("liquid", "{tmp}/water.toml", "--f-min", "3mm"), "--f-min: '3mm' is a length, not a speed"),
    (("liquid", "{tmp}/water.toml", "--variant", "cubic"), "is not one of 'speed_squared'"),
]


@pytest.mark.parametrize(("args", "message"), ERRORS)
def test_bad_input_exits_2_on_stderr_before_any_output_folder(tmp_path, args, message):
    _files(tmp_path)
    out = tmp_path / "out"
    args = [a.format(tmp=tmp_path) for a in args]
    res = run(*args) if "--out" in args else run(*args, "--out", out)
    assert res.exit_code == 2, res.output
    assert message.format(tmp=tmp_path) in flat(res.stderr), res.stderr
    assert "Traceback" not in res.output and not res.stdout.strip()
    assert not out.exists()


def test_a_failed_computation_exits_1(tmp_path, monkeypatch):
    from liquidrotor.analyses import linear

    def broken(*a, **k):
        raise RuntimeError("eigenvalue solver [did] not converge")

    monkeypatch.setattr(linear, "balanced_stability", broken)  # the command imports it late
    res = run("linear", "-v", "empty", "--out", tmp_path)
    assert res.exit_code == 1
    assert "error: RuntimeError: eigenvalue solver [did] not converge" in res.stderr


def test_ctrl_c_while_writing_reports_only_complete_files(tmp_path, monkeypatch):
    from liquidrotor.cli import common

    calls = []

    def write(ds, path):
        calls.append(path)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return lr.io.write_netcdf(ds, path)

    monkeypatch.setattr(common, "write_netcdf", write)
    res = run("linear", "-v", "empty", "-v", "filled", "--n", "4", "--out", tmp_path)
    assert res.exit_code == 130
    assert "interrupted" in res.stderr
    assert "linear_empty.nc" in res.stdout and "linear_filled.nc" not in res.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["linear_empty.nc"]


def test_runup_cli_writes_netcdf_and_figures(tmp_path):
    res = run("runup", "--t-end", "0.3", "--f0", "36000rpm", "--snapshot", "603Hz", "--jobs", "1",
              "-v", "empty", "-v", "filled", "--speed-unit", "Hz", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    assert "reached t_end" in res.stdout
    for name in ("empty", "filled"):
        with xr.open_dataset(tmp_path / f"runup_{name}.nc") as ds:
            assert ds.attrs["variant"] == name and ds.attrs["status"] == "completed"
            assert float(ds["f_D"][0]) == pytest.approx(600.0)
    for fig in ("envelopes", "orbits", "centreline", "spectrogram_filled", "full_spectrum_empty",
                "waterfall_filled"):  # fmt: skip
        assert (tmp_path / f"{fig}.png").stat().st_size > 10_000, fig


def test_bifurcation_and_ns_curve_cli(tmp_path):
    res = run("bifurcation", "-v", "filled", "--omega-max", "3.0", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    assert "PD" in res.stdout and "completed" in res.stdout
    # the table's row: variant, our kind, MATCONT's label (PD for a period doubling)
    assert re.search(r"│ filled\s*│ PD\s*│ PD\s*│ 2\.3\d*\s*│", res.stdout), res.stdout
    # written to a pipe the table keeps its words whole (rich's 80 columns cut them)
    assert "…" not in res.stdout and re.search(r"supercritical \(c = [\d.]+\)", res.stdout)
    with xr.open_dataset(tmp_path / "branch_filled.nc") as ds:
        assert ds.attrs["status"] == "completed" and "bif_kind" in ds and "bif_f_D" in ds
    assert (tmp_path / "branches.png").stat().st_size > 10_000
    # no NS point below omega_bar 3: the default kind says so, writes nothing and exits 1
    res = run("ns-curve", "-v", "filled", "--omega-max", "3.0", "--out", tmp_path / "ns")
    assert res.exit_code == 1 and "no NS point on the branch (found: PD at" in res.stdout
    assert "error: no NS curve" in res.stderr
    res = run("ns-curve", "-v", "filled", "--omega-max", "3.0", "--kind", "PD", "--factor", "1.3",
              "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    assert "continuing the PD point at" in res.stdout
    with xr.open_dataset(tmp_path / "curve_filled.nc") as ds:
        assert ds.sizes["point"] > 3 and "f_D" in ds.coords


def test_views_commands(tmp_path):
    res = run("campbell", "-v", "empty", "--n", "8", "--speed-min", "100Hz", "--speed-max",
              "800Hz", "--at", "400Hz", "--speed-unit", "rpm", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    assert "log dec threshold 0.1" in flat(res.stdout) and "│ below" in res.stdout
    res = run("unbalance", "-v", "empty", "--method", "linear", "--n", "20", "--speed-max",
              "1300Hz", "--speed-unit", "Hz", "--format", "pdf", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    assert (tmp_path / "bode_empty.pdf").stat().st_size > 5_000
    res = run("coefficients", "--n", "5", "--speed-max", "1000Hz", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    with xr.open_dataset(tmp_path / "coefficients_filled_short.nc") as ds:
        assert ds["K"].attrs["units"] == "N/m" and float(ds["f_D"].max()) == pytest.approx(1000)
    assert (tmp_path / "coefficients_filled_short.csv").read_text().startswith("speed_Hz,")


def test_bearing_cli(tmp_path):
    res = run("bearing", "--b-over-r", "0.5", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    assert "Static load curve" in res.stdout
    assert (tmp_path / "characteristics.png").stat().st_size > 10_000


def _spec(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text(
        '[sweep]\nanalysis = "fixed_frequency"\nvariants = ["empty"]\n'
        f'store = "{tmp_path / "store.zarr"}"\n[parameters]\nk_D = [10.0, 20.0]\n'
    )
    return spec


def test_sweep_unreachable_scheduler_one_line_within_seconds_and_no_store(tmp_path):
    spec = _spec(tmp_path)
    t0 = time.perf_counter()
    res = run("sweep", spec, "--scheduler", "tcp://127.0.0.1:9", "--out", tmp_path / "o")
    assert time.perf_counter() - t0 < 20
    assert res.exit_code == 2
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: cannot reach the Dask scheduler")
    assert not (tmp_path / "store.zarr").exists()


def test_sweep_progress_quiet_dask_and_resume_hint(tmp_path):
    spec = _spec(tmp_path)
    res = run("sweep", spec, "--workers", "1", "--out", tmp_path / "o")
    assert res.exit_code == 0, res.output
    assert "2 points done, 0 failed" in res.stdout
    assert "distributed" not in res.stderr and "Warning" not in res.stderr
    with xr.open_dataset(tmp_path / "o" / "sweep.nc") as ds:
        assert (ds["status"].values == 1).all()
    res = run("sweep", spec, "--out", tmp_path / "o")
    assert res.exit_code == 2 and "pass --resume" in res.stderr


def test_first_run_compile_is_detected_from_numba_s_cache_index(tmp_path):
    from types import SimpleNamespace

    from liquidrotor.cli.runup_commands import kernels_cached

    def kernel(index):
        cache_file = SimpleNamespace(_index_path=index)
        return SimpleNamespace(_cache=SimpleNamespace(_cache_file=cache_file))

    (tmp_path / "k.nbi").write_text("")
    assert kernels_cached(SimpleNamespace(a=kernel(str(tmp_path / "k.nbi")))) is True
    assert kernels_cached(SimpleNamespace(a=kernel(str(tmp_path / "none.nbi")))) is False
    assert kernels_cached(SimpleNamespace(a=1)) is None
    assert kernels_cached() in (True, False)  # the real run-up module has compiled kernels


def test_hysteresis_cli_prints_jump_speeds_and_writes_the_figure(tmp_path):
    res = runner.invoke(
        app,
        ["hysteresis", "--f-min", "405", "--f-max", "425", "--rate", "20", "--hold", "0.2",
         "--out", str(tmp_path)],
    )  # fmt: skip
    assert res.exit_code == 0, res.output
    assert "predicted" in res.output and "simulated" in res.output and "fold" in res.output
    ds = xr.open_dataset(tmp_path / "hysteresis_empty.nc")
    assert "jump_up_hz" in ds.attrs and ds.attrs["variant"] == "empty"
    ds.close()
    assert (tmp_path / "hysteresis.png").stat().st_size > 10_000
    assert (tmp_path / "branch_whirl_empty.nc").exists()
    res = run("hysteresis", "--f-min", "500", "--f-max", "24000rpm", "--out", tmp_path / "o")
    assert res.exit_code == 2 and "--f-max must be above --f-min" in res.stderr
    assert not (tmp_path / "o").exists()


def test_liquid_cli_writes_chart_ring_rotor_and_report(tmp_path):
    fill = tmp_path / "water.toml"
    fill.write_text(
        "[liquid]\nradius = 0.05\nlength = 0.25\nfilling_ratio = 0.8\nviscosity = 0.0\n"
        "mass = 0.7515\n"
    )
    res = run("liquid", fill, "--n", "16", "--factor", "1.0", "--evaluations", "60", "--out",
              tmp_path / "o")  # fmt: skip
    assert res.exit_code == 0, res.output
    for name in ("chart.png", "stability.png", "continuum.nc", "ring_rotor.toml", "report.md"):
        assert (tmp_path / "o" / name).stat().st_size > 200
    import liquidrotor as lr

    ring = lr.load_rotor(tmp_path / "o" / "ring_rotor.toml")
    assert ring.is_filled and abs(ring.m_D + ring.m_R - 1.7515) < 1e-9
    bad = tmp_path / "bad.toml"
    bad.write_text("[liquid]\nradius = 0.05\nlength = 0.25\nfilling_ratio = 1.4\n"
                   "viscosity = 0.0\nmass = 1.0\n")  # fmt: skip
    res = runner.invoke(app, ["liquid", str(bad), "--out", str(tmp_path / "o2")])
    assert res.exit_code == 2 and "filling_ratio" in res.output


def test_first_run_says_it_compiles_and_how_long_it_took(tmp_path, monkeypatch):
    """With an empty kernel cache the command says so before the wait and gives the compile
    time once the first variant reports (patched: the cache here is warm)."""
    from liquidrotor.cli import runup_commands

    monkeypatch.setattr(runup_commands, "kernels_cached", lambda *a: False)
    res = run("runup", "-v", "empty", "--t-end", "0.05", "--jobs", "1", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    out = flat(res.output)
    assert "first run: compiling the run-up kernels (numba), once per installation" in out
    assert "kernels compiled in" in out
    assert out.index("first run: compiling") < out.index("kernels compiled in")
    monkeypatch.setattr(runup_commands, "kernels_cached", lambda *a: True)
    res = run("runup", "-v", "empty", "--t-end", "0.05", "--jobs", "1", "--out", tmp_path / "b")
    assert res.exit_code == 0 and "compiling" not in res.output


def test_runup_summary_names_the_variants_that_ended_early(tmp_path):
    """At 950 Hz the filled rotor whips into eps_B = 0.99 within 0.2 s (contact), the empty one
    is still off it at 0.25 s: the summary line names the filled variant only, with its speed
    and its reason, as its file does."""
    res = run("runup", "-v", "filled", "-v", "empty", "--f0", "950", "--rate", "0", "--t-end",
              "0.25", "--fs-out", "2048", "--eps-contact", "0.99", "--jobs", "1", "--out",
              tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    lines = [ln.strip() for ln in res.stdout.splitlines() if ln.startswith("ended before")]
    assert lines == ["ended before t_end = 0.25 s: filled at 950 Hz (contact)"], res.stdout
    with xr.open_dataset(tmp_path / "runup_filled.nc") as ds:
        assert ds.attrs["status"] == "contact" and float(ds["eps_B"].max()) >= 0.99 - 1e-3
        assert float(ds["t"][-1]) < 0.25
    with xr.open_dataset(tmp_path / "runup_empty.nc") as ds:
        assert ds.attrs["status"] == "completed" and float(ds["eps_B"].max()) < 0.99
