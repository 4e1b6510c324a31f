"""Sweeps on Dask: equality with serial runs, killed workers and clients, failed points."""

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from dask.distributed import Client, LocalCluster

import liquidrotor as lr
from liquidrotor.plots import plot_sweep_map
from liquidrotor.studies.sweeps import SweepSpec, evaluate_point, load_spec, sweep
from rotors import whirl_rotor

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
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as c:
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


def test_killed_client_resumes_and_recomputes_only_missing(tmp_path):
    store = tmp_path / "c.zarr"
    spec_path = tmp_path / "spec.toml"
    spec_path.write_text(SPEC_TOML.format(store=store, n=4, npts=300))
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
    ds = sweep(load_spec(spec_path), resume=True, n_workers=2)
    assert ds.attrs["computed_this_run"] == total - done
    assert int((ds["status"] == 1).sum()) == total


def test_failing_point_is_recorded_and_does_not_stop_the_sweep(tmp_path, cluster):
    spec = SweepSpec("onset", {"sigma": [-1.0, 2.0]}, variants=("empty",),
                     store=str(tmp_path / "f.zarr"), options={"n": 10})  # fmt: skip
    ds = sweep(spec, scheduler=cluster.scheduler_address)
    bad = ds.sel(variant="empty", sigma=-1.0)
    assert int(bad["status"]) == 2
    assert "sigma must be > 0" in str(bad["error"].values)
    assert int(ds.sel(variant="empty", sigma=2.0)["status"]) == 1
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
