"""Sweeps on Dask: equality with serial runs, killed workers and clients, failed points."""

import os
import signal
import socket
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr
from dask.distributed import Client
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor.cli import app
from liquidrotor.errors import ParameterError
from liquidrotor.plots import plot_sweep_map
from liquidrotor.studies.sweeps import (
    SweepSpec,
    _local_cluster,
    evaluate_point,
    load_spec,
    sweep,
)
from rotors import whirl_rotor

CLI = "from liquidrotor.cli import main; main()"

SPEC_TOML = """
[sweep]
analysis = "onset"
variants = ["empty", "filled"]
store = "{store}"

[parameters]
sigma = {{ start = 1.0, stop = 10.0, num = {n}, scale = "log" }}
mass_ratio = [0.5, 1.0]

[options]
omega_min = 1.0
omega_max = 6.0
n = {npts}
"""


@pytest.fixture(scope="module")
def cluster():
    with _local_cluster(2) as c:  # the library's own cluster: no dashboard on a fixed port
        yield c


def test_small_sweep_equals_serial(tmp_path, cluster):
    spec = SweepSpec(
        "onset", {"sigma": [1.5, 6.0], "mass_ratio": [0.5, 1.0]}, variants=("empty", "filled"),
        store=str(tmp_path / "s.zarr"), options={"omega_min": 1.0, "omega_max": 6.0, "n": 12},
    )  # fmt: skip
    ds = sweep(spec, scheduler=cluster.scheduler_address)
    assert int((ds["status"] == 1).sum()) == 8 and ds.attrs["computed_this_run"] == 8
    for v in ("empty", "filled"):
        for s in (1.5, 6.0):
            for m in (0.5, 1.0):
                ref = evaluate_point(
                    "onset", "paper", v, {"sigma": s, "mass_ratio": m}, spec.options
                )
                got = ds.sel(variant=v, sigma=s, mass_ratio=m)
                assert float(got["onset_omega_bar"]) == ref["onset_omega_bar"]
                assert float(got["whirl_ratio"]) == ref["whirl_ratio"]
    fig = plot_sweep_map(ds, "onset_omega_bar")
    assert len(fig.axes) == 3


def test_killed_worker_loses_no_point(tmp_path, cluster):
    spec = SweepSpec(
        "onset", {"sigma": list(np.geomspace(1, 10, 6))}, variants=("empty", "filled"),
        store=str(tmp_path / "k.zarr"), options={"n": 150},
    )  # fmt: skip
    client = Client(cluster)
    pids = client.run(os.getpid)
    killed = []

    def progress(done, failed, total, computed):
        if computed == 2 and not killed:
            pid = next(iter(pids.values()))
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    ds = sweep(spec, scheduler=cluster.scheduler_address, progress=progress)
    client.close()
    assert killed
    assert int((ds["status"] == 1).sum()) == 12
    assert np.isfinite(ds["onset_omega_bar"]).all()


def test_killed_client_resumes_and_recomputes_only_missing(tmp_path, cluster):
    store = tmp_path / "c.zarr"
    spec_path = tmp_path / "spec.toml"
    spec_path.write_text(SPEC_TOML.format(store=store, n=4, npts=100))
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    cli = "from liquidrotor.cli import main; main()"
    cmd = [sys.executable, "-c", cli, "sweep", str(spec_path), "--workers", "2",
           "--out", str(tmp_path / "out")]  # fmt: skip
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)  # fmt: skip
    import zarr

    deadline = time.time() + 240
    done = 0
    while time.time() < deadline:
        time.sleep(0.2)
        try:
            done = int(
                (np.asarray(zarr.open_group(str(store), mode="r")["status"][...]) == 1).sum()
            )
        except Exception:  # the store may not exist yet
            continue
        if done >= 4:
            break
    os.killpg(proc.pid, signal.SIGKILL)  # the client and its local cluster die
    proc.wait()
    status = np.asarray(zarr.open_group(str(store), mode="r")["status"][...])
    done = int((status == 1).sum())
    total = status.size
    assert 4 <= done < total
    # the resume on the module's running cluster (a new store reader, not new workers)
    ds = sweep(load_spec(spec_path), resume=True, scheduler=cluster.scheduler_address)
    assert ds.attrs["computed_this_run"] == total - done
    assert int((ds["status"] == 1).sum()) == total


def test_failing_point_is_recorded_and_does_not_stop_the_sweep(tmp_path, cluster):
    # the empty rotor has one fixed-bearing frequency, the filled one two: index 1 is valid
    # for the spec (checked up front) and fails at the empty rotor's points only
    spec = SweepSpec("fixed_frequency", {"k_D": [15.0, 25.0]}, variants=("empty", "filled"),
                     store=str(tmp_path / "f.zarr"), options={"index": 1})  # fmt: skip
    ds = sweep(spec, scheduler=cluster.scheduler_address)
    bad = ds.sel(variant="empty", k_D=15.0)
    assert int(bad["status"]) == 2
    assert "index must be an integer in 0..0" in str(bad["error"].values)
    assert (ds.sel(variant="filled")["status"] == 1).all()
    with pytest.raises(FileExistsError, match="resume"):
        sweep(spec, scheduler=cluster.scheduler_address)


def test_spec_validation(tmp_path):
    with pytest.raises(ValueError, match="unknown quantity 'speed'"):
        SweepSpec("speed", {"sigma": [1.0]})
    # a misspelt option is refused, not ignored (issue 16)
    with pytest.raises(ValueError, match="unknown option 'omgea_max'; did you mean 'omega_max'"):
        SweepSpec("onset", {"sigma": [1.0]}, options={"omgea_max": 5.0})
    with pytest.raises(ValueError, match="parameters: unknown key 'viscosity'"):
        SweepSpec("onset", {"viscosity": [1.0]})
    with pytest.raises(ValueError, match="equal length"):
        SweepSpec("onset", {"sigma": [1.0, 2.0], "rho": [0.1]}, mode="list")
    with pytest.raises(ValueError, match="log scale needs positive"):
        SweepSpec("onset", {"sigma": {"start": 0.0, "stop": 1.0, "num": 3, "scale": "log"}})
    spec = SweepSpec("onset", {"sigma": [1.0, 5.0], "rho": [0.0, 0.1]}, mode="random", samples=5)
    _coords, pts = spec.points()
    assert len(pts) == 5 and all(1.0 <= p["sigma"] <= 5.0 for p in pts)
    with pytest.raises(FileNotFoundError, match="sweep spec not found"):
        load_spec(tmp_path / "none.toml")


def test_other_analyses_per_point(tmp_path):
    path = lr.save_rotor(whirl_rotor(), tmp_path / "whirl.toml")
    res = evaluate_point(
        "first_bifurcation", str(path), "empty", {"rho": 1e-3}, {"omega_min": 2.0, "omega_max": 3.2}
    )
    assert res["error"] == "" and res["first_kind"] == "NS"
    assert res["first_omega_bar"] == pytest.approx(2.6639, abs=1e-3)
    res = evaluate_point("runup_onset", "paper", "empty", {"mass_ratio": 0.5},
                         {"t_end": 1.0, "threshold": 0.05})  # fmt: skip
    assert res["error"] == "" and res["runup_onset_omega_bar"] > 0
    res = evaluate_point("runup_onset", "paper", "empty", {"sigma": 1.0}, {"t_end": 1.0})
    assert "use mass_ratio only" in res["error"]


# ------------------------------------------------------------------ resumed in another order
def _cli(*args, **kw):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.run([sys.executable, "-c", CLI, *map(str, args)], env=env,
                          capture_output=True, text=True, **kw)  # fmt: skip


def _order_spec(path, store, first, second):
    lines = {"sigma": "sigma = [1.0, 2.0, 4.0]", "k_D": "k_D = [15.0, 25.0]"}
    path.write_text(
        f'[sweep]\nanalysis = "onset"\nvariants = ["empty", "filled"]\nstore = "{store}"\n'
        f"[parameters]\n{lines[first]}\n{lines[second]}\n[options]\nn = 30\n"
    )
    return path


def test_a_resume_with_the_parameters_in_another_order_keeps_each_value_at_its_point(
    tmp_path, cluster
):
    """The stored points follow the order of the parameters of the run that made the store; a
    resume that lists them in another order reads them at their true coordinates (before, 44
    of 48 values sat at the wrong coordinates). The store is made on the module's cluster, the
    resume is the command line's."""
    store = tmp_path / "o.zarr"
    a = _order_spec(tmp_path / "a.toml", store, "sigma", "k_D")
    b = _order_spec(tmp_path / "b.toml", store, "k_D", "sigma")
    first = sweep(load_spec(a), scheduler=cluster.scheduler_address)
    assert first["status"].dims == ("variant", "sigma", "k_D")  # the order of a.toml
    assert int((first["status"] == 1).sum()) == 12
    res = _cli("sweep", b, "--resume", "--workers", "1", "--out", tmp_path / "b", timeout=600)
    assert res.returncode == 0, res.stderr
    assert "0 computed in this run" in res.stdout
    with xr.open_dataset(tmp_path / "b" / "sweep.nc") as ds:
        assert ds["status"].dims == ("variant", "k_D", "sigma")  # the order of b.toml
        for v in ("empty", "filled"):
            for s in (1.0, 2.0, 4.0):
                for k in (15.0, 25.0):
                    ref = evaluate_point("onset", "paper", v, {"sigma": s, "k_D": k}, {"n": 30})
                    got = ds.sel(variant=v, sigma=s, k_D=k)
                    assert float(got["onset_omega_bar"]) == ref["onset_omega_bar"], (v, s, k)
                    assert float(got["whirl_ratio"]) == ref["whirl_ratio"], (v, s, k)


# ------------------------------------------------------------------ concurrent resumes
def test_a_second_run_on_a_store_in_use_is_refused_at_once(tmp_path):
    store = tmp_path / "busy.zarr"
    spec = tmp_path / "busy.toml"
    spec.write_text(
        f'[sweep]\nanalysis = "onset"\nvariants = ["empty"]\nstore = "{store}"\n'
        "[parameters]\nsigma = { start = 1.0, stop = 10.0, num = 40 }\n[options]\nn = 20000\n"
    )  # minutes of work: the first run is still computing when the second starts
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    first = subprocess.Popen(
        [sys.executable, "-c", CLI, "sweep", str(spec), "--workers", "1", "--out",
         str(tmp_path / "o1")], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        start_new_session=True,
    )  # fmt: skip
    try:
        lock = store / ".lock"
        deadline = time.time() + 300
        while time.time() < deadline and first.poll() is None:
            if lock.is_file() and lock.read_text().strip() == str(first.pid):
                break
            time.sleep(0.2)
        assert first.poll() is None and lock.read_text().strip() == str(first.pid)
        res = _cli("sweep", spec, "--resume", "--workers", "1", "--out", tmp_path / "o2",
                   timeout=300)  # fmt: skip
        assert first.poll() is None  # still computing: the refusal was the lock's
        assert res.returncode == 1, res.stderr
        assert "is in use by another sweep" in res.stderr and str(first.pid) in res.stderr
        assert not (tmp_path / "o2" / "sweep.nc").exists()
    finally:
        os.killpg(first.pid, signal.SIGKILL)
        first.wait()
    # the lock dies with its holder: the store can be resumed now (nothing computed here)
    fd = os.open(lock, os.O_RDWR)
    import fcntl

    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    os.close(fd)


def test_a_planted_symlink_as_lock_file_is_not_followed(tmp_path):
    from liquidrotor.studies.sweeps import _lock

    store = tmp_path / "s.zarr"
    store.mkdir()
    target = tmp_path / "user.txt"
    target.write_text("the user's")
    (store / ".lock").symlink_to(target)
    with pytest.raises(ParameterError, match="lock file"):
        _lock(store)
    assert target.read_text() == "the user's"


# ------------------------------------------------------------------ Dask's messages
def test_a_two_worker_sweep_prints_none_of_dask_s_messages(tmp_path):
    store = tmp_path / "q.zarr"
    spec = tmp_path / "q.toml"
    spec.write_text(
        f'[sweep]\nanalysis = "fixed_frequency"\nvariants = ["empty", "filled"]\n'
        f'store = "{store}"\n[parameters]\nk_D = [10.0, 20.0]\n'
    )
    busy = socket.socket()
    try:  # Dask's default HTTP port taken, as by another program (or another sweep)
        busy.bind(("127.0.0.1", 8787))
        busy.listen()
    except OSError:
        pass
    try:
        res = _cli("sweep", spec, "--workers", "2", "--out", tmp_path / "o", timeout=600)
    finally:
        busy.close()
    assert res.returncode == 0, res.stderr
    assert "4 points done, 0 failed" in res.stdout
    assert "/1 done" not in res.stdout  # the bar shows the real total from the start
    for bad in ("INFO", "Port", "still alive", "distributed", "Warning"):
        assert bad not in res.stderr, res.stderr


def test_progress_starts_with_the_real_total(tmp_path, cluster):
    calls = []
    spec = SweepSpec("fixed_frequency", {"k_D": [10.0, 20.0, 30.0]}, variants=("empty",),
                     store=str(tmp_path / "p.zarr"))  # fmt: skip
    sweep(spec, scheduler=cluster.scheduler_address, progress=lambda *a: calls.append(a))
    assert calls[0] == (0, 0, 3, 0) and calls[-1] == (3, 0, 3, 3)
    assert spec.size == 3


# ------------------------------------------------------------------ the spec checked up front
def _empty_rotor(tmp_path) -> str:
    path = tmp_path / "empty.toml"
    if not path.exists():
        lr.save_rotor(lr.presets.paper().variant("empty"), path)
    return str(path)


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"variants": ["filled"], "rotor": "EMPTY"}, r"variants: 'filled'.*needs a filled"),
        ({"parameters": {"k_D": [-1.0]}}, r"k_D = -1.*k_D must be > 0"),
        ({"parameters": {"sigma": [0.0]}}, r"sigma = 0.*sigma must be > 0"),
        ({"parameters": {"sigma": [1.0, 0.0, 2.0]}}, r"sigma must be > 0"),
        ({"options": {"omega_min": 5.0, "omega_max": 2.0}}, r"omega_max = 2.0 must be > omega_min"),
        ({"options": {"omega_min": -1.0}}, r"options.omega_min must be a finite number > 0"),
        ({"options": {"n": 2147483647}}, r"option n must be <= 100000|options.n .* 2..100,000"),
        ({"analysis": "first_bifurcation", "options": {"kind": "XX"}}, r"options.kind"),
        ({"analysis": "runup_onset", "parameters": {"mass_ratio": [0.5]},
          "options": {"t_end": 1e29}}, r"t_end = 1e\+29.*GB"),
        ({"analysis": "runup_onset", "parameters": {"sigma": [1.0]}}, r"use mass_ratio only"),
        ({"analysis": "fixed_frequency", "variants": ["empty"], "options": {"index": 1}},
         r"options.index must be in 0..0"),
        ({"variants": ["empty", "filled", "empty"]}, r"'empty' is listed twice"),
        ({"parameters": {"mass_ratio": [0.5]}, "rotor": "DIMLESS"}, r"mass_ratio needs"),
        ({"parameters": {"m_B": [0.2]}}, r"masses must sum to 1"),
        ({"rotor": "missing.toml"}, r"rotor: no rotor file 'missing.toml'"),
        ({"store": ""}, r"store must name"),
        ({"store": "."}, r"store must name"),
    ],
)  # fmt: skip
def test_bad_specs_are_refused_before_anything_runs(tmp_path, monkeypatch, kw, match):
    args = {"analysis": "onset", "parameters": {"sigma": [1.0, 2.0]},
            "variants": ["empty", "filled"], "store": str(tmp_path / "s.zarr")} | kw  # fmt: skip
    if args.get("rotor") == "EMPTY":
        args["rotor"] = _empty_rotor(tmp_path)
    elif args.get("rotor") == "DIMLESS":
        path = tmp_path / "q.toml"
        lr.save_rotor(lr.presets.paper().to_dimensionless(), path)
        args["rotor"] = str(path)
    elif args.get("rotor") == "missing.toml":
        monkeypatch.chdir(tmp_path)
    t0 = time.perf_counter()
    with pytest.raises(ParameterError, match=match):
        SweepSpec(**args)
    assert time.perf_counter() - t0 < 5.0


def test_cli_refuses_a_bad_spec_with_exit_2_and_an_all_failed_sweep_with_exit_1(tmp_path):
    runner = CliRunner()
    spec = tmp_path / "m.toml"
    spec.write_text('[sweep]\nanalysis = "onset"\nrotor = "nope.toml"\n'
                    f'store = "{tmp_path / "m.zarr"}"\n[parameters]\nsigma = [1.0]\n')  # fmt: skip
    res = runner.invoke(app, ["sweep", str(spec), "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and "no rotor file 'nope.toml'" in res.stderr
    spec.write_text('[sweep]\nanalysis = "onset"\nstore = ""\n[parameters]\nsigma = [1.0]\n')
    res = runner.invoke(app, ["sweep", str(spec), "--out", str(tmp_path / "o")])
    assert res.exit_code == 2 and "store must name" in res.stderr and "exists" not in res.stderr
    # valid input whose every point fails at run time: exit 1 with the reason
    spec.write_text(
        f'[sweep]\nanalysis = "onset"\nvariants = ["empty"]\nstore = "{tmp_path / "f.zarr"}"\n'
        "[parameters]\nsigma = [1.0]\n[options]\nomega_min = 1e-300\nomega_max = 2e-300\n"
        "n = 2\n"
    )
    res = runner.invoke(app, ["sweep", str(spec), "--workers", "1", "--out", str(tmp_path / "o")])
    assert res.exit_code == 1, res.output
    assert "every point of the sweep failed; the first:" in res.stderr
    assert (tmp_path / "o" / "sweep.nc").is_file()  # what exists is written


_NAMES = st.sampled_from(["sigma", "k_D", "rho", "m_B", "d_a", "mass_ratio", "k_R"])
_NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10**20), 10**20),
    st.sampled_from([0.0, -1.0, 1.0, 2.0, 20.0, 1e-40, 1e40]), st.text(max_size=3),
    st.booleans(),
)  # fmt: skip
_VALUES = st.one_of(
    st.lists(_NUMBERS, max_size=4),
    st.fixed_dictionaries({"start": _NUMBERS, "stop": _NUMBERS,
                           "num": st.integers(-2, 400)}),
    _NUMBERS,
)  # fmt: skip
_OPTIONS = st.dictionaries(
    st.sampled_from(["omega_min", "omega_max", "n", "kind", "index", "t_end", "fs_out",
                     "threshold", "omgea_max"]),
    st.one_of(_NUMBERS, st.sampled_from(["NS", "XX", None]), st.integers(-3, 300)),
    max_size=3,
)  # fmt: skip


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow,
          HealthCheck.function_scoped_fixture])  # fmt: skip
@given(
    analysis=st.sampled_from(["onset", "first_bifurcation", "runup_onset", "fixed_frequency"]),
    parameters=st.dictionaries(_NAMES, _VALUES, max_size=3),
    variants=st.lists(st.sampled_from(["empty", "filled", "equivalent_mass", "full"]),
                      max_size=4),
    options=_OPTIONS,
    rotor=st.sampled_from(["paper", "EMPTY", "missing.toml"]),
    mode=st.sampled_from(["grid", "list", "random", "zip"]),
    store=st.sampled_from(["s.zarr", "", "a/b.zarr", "."]),
)  # fmt: skip
def test_sweep_specs_are_accepted_and_run_or_refused_as_parameter_errors(
    tmp_path, analysis, parameters, variants, options, rotor, mode, store
):
    """Any sweep spec either loads and its points run, or is refused with ParameterError
    (exit 2 on the command line); nothing else, and quickly."""
    if rotor == "EMPTY":
        rotor = _empty_rotor(tmp_path)
    t0 = time.perf_counter()
    try:
        spec = SweepSpec(analysis, parameters, mode=mode, variants=variants, rotor=rotor,
                         store=str(tmp_path / store) if store else "", options=options)  # fmt: skip
    except ParameterError:
        assert time.perf_counter() - t0 < 5.0
        return
    assert time.perf_counter() - t0 < 5.0
    _coords, points = spec.points()
    assert 1 <= spec.size == len(points) * len(spec.variants) <= 1_000_000
    if analysis == "fixed_frequency":  # cheap enough to run: the first point works
        out = evaluate_point(analysis, rotor, spec.variants[-1], points[0], spec.options)
        assert out["error"] == "" or "index must be" in out["error"], out["error"]
