"""Reliability: every bad input a clear ParameterError, no silent wrong answer, no lost work.

Each defect found by the hostile-user review (issue 16) has a regression test here; the
property tests mutate valid rotor files and sweep specs and require that loading either gives a
physically valid rotor or raises ParameterError - nothing else, and never a hang.

"At once" is measured in CPU seconds of the process (``time.process_time``), which a loaded
machine does not stretch; waits on other processes poll a condition with a generous bound.
"""

import math
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
import tomllib
from pathlib import Path

import numpy as np
import pytest
import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor import presets
from liquidrotor.cli import app
from liquidrotor.errors import OutputLocationError, ParameterError
from liquidrotor.studies.sweeps import SweepSpec, load_spec, sweep


# ------------------------------------------------------------------ rotor files: regressions
def _write(tmp_path, name, content) -> Path:
    path = tmp_path / name
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    return path


def _paper_text(**changes) -> str:
    d = lr.io.rotor_to_dict(presets.paper())
    for key, value in changes.items():
        table, field = key.split(".")
        d[table][field] = value
    return tomli_w.dumps(d)


@pytest.mark.parametrize(
    ("content", "match"),
    [
        (b"[dimensional]\nm_B = 0.1\xff\n", "not UTF-8"),
        ("a = " + "[" * 5000 + "]" * 5000 + "\n", "nested too deeply|not valid TOML"),
        (lambda t: re.sub(r"m_B = \S+", "m_B = [1, 2]", t), "m_B must be a number"),
        (lambda t: re.sub(r"m_B = \S+", "m_B = 1" + "0" * 400, t), "too large"),
        ("description = 3\n[dimensionless]\n", "description must be text"),
        ("[dimensionall]\n", "did you mean 'dimensional'"),
    ],
)
def test_unreadable_rotor_files_are_parameter_errors(tmp_path, content, match):
    if callable(content):
        content = content(_paper_text())
    with pytest.raises(ParameterError, match=match):
        lr.load_rotor(_write(tmp_path, "bad.toml", content))


@pytest.mark.parametrize(
    ("bearing", "match"),
    [
        ({"model": ["short"]}, "model must be one of"),
        ({"model": "finite", "n_phi": math.inf}, "n_phi must be an integer"),
        ({"model": "finite", "n_z": 10**400}, "n_z must be an integer"),
        ({"model": "finite", "eps_max": "high"}, "eps_max must be in"),
        ({"model": "finite", "n_ph": 72}, "did you mean 'n_phi'"),
        ({"model": "linear", "K": "stiff"}, "K must be a"),
        ({"model": "shrot"}, "did you mean 'short'"),
    ],
)
def test_bad_bearing_tables_name_the_key(tmp_path, bearing, match):
    d = lr.io.rotor_to_dict(presets.paper())
    d["bearing"] = bearing
    text = tomli_w.dumps(d) if "n_z" not in bearing else _huge_int_toml(d)
    with pytest.raises(ParameterError, match=match):
        lr.load_rotor(_write(tmp_path, "bad.toml", text))


def _huge_int_toml(d):
    b = dict(d["bearing"])
    b["n_z"] = 11
    return tomli_w.dumps({**d, "bearing": b}).replace("n_z = 11", "n_z = 1" + "0" * 400)


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"dimensional.C": 0.02}, r"C = .* must be < R_B / 10"),
        ({"dimensional.R_F": 0.06}, r"R_F = .* must be < R_R"),
        ({"dimensional.J_R": 1.0}, r"J_R = .* must be <= m_R R_R\^2"),
        ({"dimensional.m_B": 1e308}, "outside the magnitudes"),
        ({"dimensional.eta_B": -0.01}, "eta_B must be > 0"),
    ],
)
def test_physically_impossible_rotors_are_refused(tmp_path, changes, match):
    with pytest.raises(ParameterError, match=match):
        lr.load_rotor(_write(tmp_path, "bad.toml", _paper_text(**changes)))


def test_dimensionless_replace_refuses_negative_ring_inertia_and_damping():
    q = presets.paper().to_dimensionless()
    with pytest.raises(ParameterError, match="J_R must be >= 0"):
        q.replace(J_R=-1.0)
    with pytest.raises(ParameterError, match="d_R must be >= 0"):
        q.replace(d_R=-0.5)
    with pytest.raises(ParameterError, match=r"m_e = .* must be <= 1"):
        q.replace(m_e=2.0)


# ------------------------------------------------------------------ bearing kernels
def test_force_kernels_refuse_non_finite_and_overflowing_input():
    with pytest.raises(ParameterError, match="non-finite"):
        lr.bearing_force(lr.ShortBearing(), math.nan, 0.0)
    with pytest.raises(ParameterError, match="non-finite"):
        lr.bearing_force(lr.FiniteBearing(B_over_R=0.5, n_phi=24, n_z=5, n_eps=8), 0.2, math.nan)
    with pytest.raises(ParameterError, match="overflows"):
        lr.short_bearing_force(0.3, 0.1, 1e308, 0.0)
    with pytest.raises(ParameterError, match="eta_B must be finite and > 0"):
        lr.bearing_force_dimensional(1e-6, 0, 0, 0, 100.0, R_B=0.01, B_B=0.01, C=1e-5, eta_B=-1)


def test_a_corrupt_table_cache_is_rebuilt_not_read(tmp_path, monkeypatch):
    from liquidrotor.bearings import finite_tables

    monkeypatch.setenv("LIQUIDROTOR_CACHE", str(tmp_path))
    args = (0.5, 24, 5, 0.9, 8)
    good = finite_tables.build_table(*args)
    (path,) = tmp_path.glob("finite_*.npz")
    # a table of the wrong length (the defect: forces of 8e295 and a segfault)
    np.savez(path, table=good[:100], meta=np.array('{"format": 3}'))
    again = finite_tables.build_table(*args)
    np.testing.assert_array_equal(again, good)
    # a flipped value with a stale checksum
    bad = good.copy()
    bad[-1] += 1.0
    with np.load(path) as z:
        meta = str(z["meta"])
    np.savez(path, table=bad, meta=np.array(meta))
    np.testing.assert_array_equal(finite_tables.build_table(*args), good)


# ------------------------------------------------------------------ sweeps
def _spec(tmp_path, sigma=(1.0, 2.0), **kw):
    return SweepSpec(
        "fixed_frequency", {"k_D": list(sigma)}, variants=("empty",),
        store=str(tmp_path / "s.zarr"), **kw,
    )  # fmt: skip


def test_a_resumed_sweep_with_a_changed_spec_is_refused(tmp_path):
    ds = sweep(_spec(tmp_path, (20.0, 30.0)), n_workers=1)
    assert (ds["status"] == 1).all()
    # other values of the same shape (the defect: they got the old points' results)
    with pytest.raises(ParameterError, match=r"different spec .*coordinates"):
        sweep(_spec(tmp_path, (20.0, 40.0)), resume=True, n_workers=1)
    other = lr.save_rotor(presets.paper().replace(m_B=0.2), tmp_path / "other.toml")
    with pytest.raises(ParameterError, match=r"different spec .*rotor"):
        sweep(_spec(tmp_path, (20.0, 30.0), rotor=str(other)), resume=True, n_workers=1)
    # the same spec, the default option spelt out: nothing left to compute
    ok = sweep(_spec(tmp_path, (20.0, 30.0), options={"index": 0}), resume=True, n_workers=1)
    assert ok.attrs["computed_this_run"] == 0
    np.testing.assert_array_equal(ok["fixed_omega_bar"], ds["fixed_omega_bar"])


def test_a_sweep_is_not_resumed_with_edited_analysis_code(tmp_path, monkeypatch):
    """The fingerprint holds a digest of the analysis layers' source, not only the version."""
    from liquidrotor.studies import sweeps as sw

    sweep(_spec(tmp_path, (20.0, 30.0)), n_workers=1)
    digest = sw.analysis_code_digest()
    assert len(digest) == 16 and digest == sw.analysis_code_digest()
    monkeypatch.setattr(sw, "analysis_code_digest", lambda: "0" * 16)  # as after an edit
    with pytest.raises(ParameterError, match=r"different spec .*analysis_code"):
        sweep(_spec(tmp_path, (20.0, 30.0)), resume=True, n_workers=1)


def test_a_store_cut_short_while_it_was_created_can_be_started_again(tmp_path):
    leftover = tmp_path / f".s.zarr.creating.{2**22 + 12345}"  # a pid that does not exist
    (leftover / "status").mkdir(parents=True)
    (leftover / "zarr.json").write_text("{half")
    ds = sweep(_spec(tmp_path, (20.0,)), n_workers=1)
    assert (ds["status"] == 1).all() and not leftover.exists()
    assert ds["fixed_omega_bar"].item() == pytest.approx(math.sqrt(20.0 / 0.9090909), rel=1e-4)


def test_sweep_specs_with_runaway_sizes_are_refused_at_once(tmp_path):
    t0 = time.process_time()
    with pytest.raises(ParameterError, match=r"num must be an integer in 1..100000"):
        SweepSpec("onset", {"sigma": {"start": 1, "stop": 2, "num": 10**9}})
    with pytest.raises(ParameterError, match="more than 1,000,000"):
        SweepSpec("onset", {"sigma": {"start": 1, "stop": 2, "num": 1000},
                            "rho": {"start": 0, "stop": 1, "num": 1000}})  # fmt: skip
    assert time.process_time() - t0 < 1.0


# ------------------------------------------------------------------ lost work
def test_unwritable_and_full_output_locations_are_refused_before_any_work(tmp_path):
    t0 = time.process_time()
    with pytest.raises(OutputLocationError, match="not writable"):
        lr.reproduce(out="/proc/liquidrotor-results")
    a_file = tmp_path / "file"
    a_file.write_text("x")
    with pytest.raises(OutputLocationError, match="not a folder"):
        lr.reproduce(out=a_file)
    with pytest.raises(OutputLocationError, match="MB free"):
        lr.io.prepare_output_dir(tmp_path / "big", expected_bytes=10**18)
    assert time.process_time() - t0 < 5.0  # no run-up or continuation was started


def test_stale_part_files_are_removed_and_never_read(tmp_path):
    stale = tmp_path / ".runup_empty.nc.lrtmp.999999999.ab12cd34.part"
    stale.write_text("half a file")
    mine = tmp_path / f".runup_filled.nc.lrtmp.{os.getpid()}.ab12cd34.part"
    mine.write_text("being written")
    lr.io.prepare_output_dir(tmp_path)
    assert not stale.exists() and mine.exists()


def _children(pid: int) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(d.name))
    return out


#: Bound (s) of every wait on another process below: generous, for a machine loaded 4-18 on
#: 2 cores, where a niced test process gets ~1 % of a core (``import liquidrotor`` in the
#: parent then took over 240 s); only a failure waits this long.
PATIENCE = 900.0


def _wait_for(condition, what: str, bound: float = PATIENCE, proc=None):
    """Poll ``condition()`` until it is true; fail naming ``what`` after ``bound`` seconds (or
    at once when ``proc`` ended meanwhile)."""
    deadline = time.monotonic() + bound
    while True:
        value = condition()
        if value:
            return value
        if proc is not None and proc.poll() is not None:
            pytest.fail(f"the process ended (code {proc.returncode}) before {what}")
        if time.monotonic() > deadline:
            pytest.fail(f"{what} did not happen within {bound:g} s")
        time.sleep(0.1)


def _alive(pid: int) -> bool:
    try:
        return "Z" not in Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False


_PARENT = """
import sys
if __name__ == "__main__":
    import liquidrotor as lr  # here, so that a spawned worker imports nothing heavy first

    def report(name, t, f_hz, seen=set()):
        if name not in seen:
            seen.add(name)
            print("RUNNING", name, flush=True)

    lr.runup_variants(lr.presets.paper(), ["empty", "filled"], jobs=2, t_end=600.0,
                      fs_out=64.0, snapshots=(), report=report)
"""


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs /proc to list processes")
@pytest.mark.parametrize("when", ["starting", "running"])
def test_sigkill_of_the_parent_alone_leaves_no_worker_behind(tmp_path, when):
    """SIGKILL of the parent while its two workers start (spawned interpreters, before or while
    they import anything: the guard is armed first and then looks whether the parent is still
    there) or while both run: every worker ends."""
    script = tmp_path / "parent.py"
    script.write_text(_PARENT)
    parent = subprocess.Popen([sys.executable, str(script)], cwd=tmp_path, text=True,
                              stdout=subprocess.PIPE)  # fmt: skip
    try:
        # two workers and the resource tracker
        workers = _wait_for(lambda: w if len(w := _children(parent.pid)) >= 3 else None,
                            "the start of the workers", proc=parent)  # fmt: skip
        if when == "running":
            lines = {parent.stdout.readline().strip() for _ in range(2)}
            assert lines == {"RUNNING empty", "RUNNING filled"}
        os.kill(parent.pid, signal.SIGKILL)
        parent.wait(PATIENCE)
        _wait_for(lambda: not any(_alive(w) for w in workers),
                  f"the end of the workers {workers} after their parent's")  # fmt: skip
    finally:
        if parent.poll() is None:
            parent.kill()
        for w in _children(parent.pid):
            os.kill(w, signal.SIGKILL)


def test_the_worker_guard_is_armed_before_any_heavy_import():
    """The pool's initializer is the stdlib's runpy.run_path of a file that imports only the
    standard library before the guard is armed (its own module docstring names the reason)."""
    from liquidrotor.studies import parallel

    code = textwrap.dedent(
        f"""
        import runpy, sys
        runpy.run_path({str(parallel.WORKER_START)!r})
        heavy = sorted(m for m in sys.modules if m.split(".")[0] in
                       ("liquidrotor", "numpy", "numba", "xarray", "scipy", "matplotlib"))
        print(heavy)
        """
    )  # fmt: skip
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=PATIENCE, check=True)  # fmt: skip
    assert out.stdout.strip() == "[]"
    init, args = parallel.worker_initializer(None, None)
    assert init.__module__ == "runpy" and args[0] == str(parallel.WORKER_START)


def test_ctrl_c_after_one_variant_finished_keeps_every_run_and_draws_the_figures(tmp_path):
    """``liquidrotor runup -v empty -v filled`` and SIGINT to its process group once the empty
    rotor's run is written while the filled one (slow near the wall from 940 Hz on) still
    runs: exit 130, both files, the filled one interrupted with what it computed, and the
    figures (the defect: a worker's KeyboardInterrupt broke the pool, exit 1, filled lost)."""
    out = tmp_path / "out"
    cmd = [sys.executable, "-c", "from liquidrotor.cli import main; main()", "runup",
           "-v", "empty", "-v", "filled", "--f0", "940", "--rate", "20", "--t-end", "3",
           "--fs-out", "256", "--jobs", "2", "--out", str(out)]  # fmt: skip
    log = (tmp_path / "log.txt").open("w")
    proc = subprocess.Popen(cmd, cwd=tmp_path, stdout=log, stderr=subprocess.STDOUT,
                            start_new_session=True)  # fmt: skip
    try:
        _wait_for((out / "runup_empty.nc").exists, "runup_empty.nc", proc=proc)
        os.killpg(proc.pid, signal.SIGINT)
        code = proc.wait(PATIENCE)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        log.close()
    text = (tmp_path / "log.txt").read_text()
    assert code == 130, text
    assert "Traceback" not in text and "terminated abruptly" not in text, text
    import xarray as xr

    with xr.open_dataset(out / "runup_empty.nc") as ds:
        assert ds.attrs["status"] == "completed" and ds.attrs["t_final"] == pytest.approx(3.0)
    with xr.open_dataset(out / "runup_filled.nc") as ds:
        assert ds.attrs["status"] == "interrupted", ds.attrs
        assert 0.0 < ds.attrs["t_final"] < 3.0
        assert float(ds["t"].max()) <= ds.attrs["t_final"] and np.isfinite(ds["x_D"]).all()
        long_enough = ds.sizes["t"] >= 64
    names = {p.name for p in out.iterdir()}
    assert {"envelopes.png", "centreline.png", "spectrogram_empty.png"} <= names, names
    assert ("spectrogram_filled.png" in names) == long_enough, names
    assert not [n for n in names if n.endswith(".part")], names


#: Points a continuation has computed when the test interrupts it.
_BEFORE = 50

_HEAD = f"""import signal
import time
import liquidrotor as lr

# Python leaves SIGINT ignored when it started ignored (a harness run as a background job):
# the default handler (KeyboardInterrupt), as in a terminal
signal.signal(signal.SIGINT, signal.default_int_handler)

def progress(pt, seen=[]):
    seen.append(pt)
    if len(seen) == {_BEFORE}:
        print("READY", flush=True)
    elif len(seen) > {_BEFORE}:
        time.sleep(0.02)  # the work outlasts any delay of the test's signal on a loaded machine
"""
_TAIL = 'print("STATUS", res.status, n, time.process_time(), res.message, flush=True)\n'
_BRANCH = """
res = lr.continue_periodic(lr.presets.paper().variant("empty"), 2.0, 7.0, progress=progress,
                           ds=0.0025, ds_max=0.0025)
n = len(res.points)
"""
_CURVE = """
from liquidrotor.analyses.branches import continue_ns_curve
res = continue_ns_curve(lr.presets.paper().variant("filled"), 2.0, 3.0, kind="PD",
                        both_directions=False, ds=0.001, ds_max=0.001, max_points=1000,
                        progress=progress)
n = len(res.l1)
"""


@pytest.mark.parametrize(("call", "total"), [(_BRANCH, 2000), (_CURVE, 1000)],
                         ids=["branch", "pd_curve"])  # fmt: skip
def _cpu_seconds(pid: int) -> float:
    """CPU time (user + system, all threads) the process has used, from /proc."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


@pytest.mark.skipif(not Path("/proc").is_dir(), reason="needs /proc for a process's CPU time")
@pytest.mark.parametrize(("call", "total"), [(_BRANCH, 2000), (_CURVE, 1000)],
                         ids=["branch", "pd_curve"])  # fmt: skip
def test_ctrl_c_stops_a_continuation_within_two_seconds_keeping_its_points(tmp_path, call, total):
    """A real SIGINT (the default handler: KeyboardInterrupt) to a process continuing, in small
    steps, the default empty rotor's branch over omega_bar 2..7 (2000 points, ~10 s of work) or
    the filled rotor's PD curve in (omega_bar, sigma) (1000 points, ~10 s), once it has 50
    points: the result comes back within 2 s of the process's CPU time (a measure the
    machine's load does not stretch) with status "interrupted" and the points so far. After
    the 50th point the progress callback sleeps 20 ms per point (no CPU), so that however late
    a loaded machine lets the test send its signal, the continuation is still running."""
    script = tmp_path / "continuation.py"
    script.write_text(_HEAD + call + _TAIL)
    child = subprocess.Popen([sys.executable, str(script)], cwd=tmp_path, text=True,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE)  # fmt: skip
    try:
        assert child.stdout.readline().strip() == "READY", child.stderr.read()
        sent = _cpu_seconds(child.pid)
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=PATIENCE)
    finally:
        if child.poll() is None:
            child.kill()
    assert child.returncode == 0, err
    _, status, n, stamp, message = out.split(maxsplit=4)
    assert status == "interrupted" and message.strip() == "interrupted; points so far kept"
    assert _BEFORE <= int(n) < 0.9 * total
    assert float(stamp) - sent < 2.0


# ------------------------------------------------------------------ property tests
_CLI = CliRunner()
_VALID = lr.io.rotor_to_dict(presets.paper())
_VALID_F = {**_VALID, "bearing": {"model": "finite", "n_phi": 24, "n_z": 5, "n_eps": 8}}
_WEIRD = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(10**30), 10**30),
    st.sampled_from([0, -1, 1e308, 5e-324, 1e-300, 10**400, "", "x", "[/x]", True]),
    st.lists(st.floats(0, 1), max_size=3),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
)


@st.composite
def _mutated_rotor(draw):
    d = tomllib.loads(tomli_w.dumps(draw(st.sampled_from([_VALID, _VALID_F]))))
    for _ in range(draw(st.integers(1, 3))):
        table = draw(st.sampled_from(sorted(d)))
        if not isinstance(d[table], dict):
            continue
        key = draw(st.one_of(st.sampled_from(sorted(d[table]) or ["x"]), st.text(max_size=6)))
        action = draw(st.sampled_from(["set", "delete", "scale"]))
        if action == "delete":
            d[table].pop(key, None)
        elif action == "scale" and isinstance(d[table].get(key), float):
            d[table][key] *= draw(st.sampled_from([-1.0, 0.0, 1e-20, 1e20, 0.5, 2.0]))
        else:
            d[table][key] = draw(_WEIRD)
    return d


def _to_bytes(d, draw_cut):
    try:
        text = tomli_w.dumps(d).encode()
    except (TypeError, ValueError):  # tomli_w cannot write NaN keys etc.: write by hand
        text = repr(d).encode()
    return text[: draw_cut(len(text))] if draw_cut else text


def _valid_rotor(p) -> None:
    q = p.to_dimensionless()
    for name in lr.model.parameters.numeric_fields(q):
        v = getattr(q, name)
        assert v is None or math.isfinite(v), name
    assert np.all(np.isfinite(lr.fixed_bearing_frequencies(q)))
    assert p.to_dimensionless().m_B + p.to_dimensionless().m_D <= 1.0 + 1e-9


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(d=_mutated_rotor(), cut=st.one_of(st.none(), st.floats(0.0, 1.0)))
def test_mutated_rotor_files_load_or_raise_parameter_error(tmp_path_factory, d, cut):
    raw = _to_bytes(d, None)
    if cut is not None:
        raw = raw[: int(cut * len(raw))]
    folder = tmp_path_factory.mktemp("fuzz")
    path = folder / "rotor.toml"
    path.write_bytes(raw)
    t0 = time.process_time()
    try:
        p = lr.load_rotor(path)
    except ParameterError as exc:
        assert time.process_time() - t0 < 2.0  # refused at once, whatever the file holds
        # the command line says the same on stderr, exits 2 and makes no output folder
        res = _CLI.invoke(app, ["linear", str(path), "--out", str(folder / "out")])
        assert res.exit_code == 2, res.output
        assert "Traceback" not in res.output and str(exc).split(":")[-1].strip()[:30] in (
            " ".join(res.stderr.split())
        )  # fmt: skip
        assert not (folder / "out").exists()
        return
    assert time.process_time() - t0 < 2.0
    _valid_rotor(p)


@settings(max_examples=60, deadline=None)
@given(junk=st.binary(max_size=200))
def test_random_bytes_load_or_raise_parameter_error(tmp_path_factory, junk):
    path = tmp_path_factory.mktemp("fuzz") / "rotor.toml"
    path.write_bytes(junk)
    with pytest.raises(ParameterError):
        lr.load_rotor(path)


_SPEC = {
    "sweep": {"analysis": "onset", "variants": ["empty", "filled"], "mode": "grid",
              "store": "results/x.zarr", "rotor": "paper"},
    "parameters": {"sigma": {"start": 1.0, "stop": 10.0, "num": 4, "scale": "log"},
                   "mass_ratio": [0.25, 0.5]},
    "options": {"omega_min": 0.5, "omega_max": 10.0},
}  # fmt: skip


@st.composite
def _mutated_spec(draw):
    d = tomllib.loads(tomli_w.dumps(_SPEC))
    for _ in range(draw(st.integers(1, 3))):
        table = draw(st.sampled_from(["sweep", "parameters", "options", "extra"]))
        t = d.setdefault(table, {})
        key = draw(st.one_of(st.sampled_from(sorted(t) or ["x"]), st.text(max_size=6)))
        if draw(st.booleans()):
            t.pop(key, None)
        else:
            t[key] = draw(
                st.one_of(
                    _WEIRD,
                    st.fixed_dictionaries(
                        {"start": _WEIRD, "stop": _WEIRD, "num": st.integers(-5, 10**10)}
                    ),
                )
            )
    return d


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(d=_mutated_spec(), cut=st.one_of(st.none(), st.floats(0.0, 1.0)))
def test_mutated_sweep_specs_load_or_raise_parameter_error(tmp_path_factory, d, cut):
    raw = _to_bytes(d, None)
    if cut is not None:
        raw = raw[: int(cut * len(raw))]
    path = tmp_path_factory.mktemp("fuzz") / "spec.toml"
    path.write_bytes(raw)
    t0 = time.process_time()
    try:
        spec = load_spec(path)
    except ParameterError as exc:
        assert time.process_time() - t0 < 2.0
        # the command line refuses it too: exit 2, the message on stderr, no output folder
        out = path.parent / "out"
        res = _CLI.invoke(app, ["sweep", str(path), "--out", str(out)])
        assert res.exit_code == 2, res.output
        assert "Traceback" not in res.output and str(exc).split(":")[-1].strip()[:30] in (
            " ".join(res.stderr.split())
        )  # fmt: skip
        assert not out.exists()
        return
    _coords, points = spec.points()
    assert 1 <= len(points) * len(spec.variants) <= 1_000_000
    assert time.process_time() - t0 < 2.0


# ------------------------------------------------------------------ models' validity and bounds
def test_a_run_whose_speed_falls_below_the_liquid_limit_stops_there():
    p = presets.paper()
    w_min = math.sqrt(p.g / p.R_F) / (2 * math.pi)  # Hz
    prof = lr.SpeedProfile.table([0.0, 0.2, 0.4], [3 * w_min, 3 * w_min, 0.5 * w_min])
    ds = lr.runup(p, t_end=0.4, profile=prof, snapshots=(), fs_out=2000.0)
    assert ds.attrs["status"] == "liquid_limit"  # the defect: it reported "completed"
    assert "sqrt(g/R_F)" in ds.attrs["message"]
    assert ds.attrs["f_D_final"] == pytest.approx(w_min, rel=1e-6)
    assert ds.attrs["t_final"] < 0.4


def test_runaway_work_is_refused_before_it_starts():
    p = presets.paper().variant("empty")
    t0 = time.process_time()
    with pytest.raises(ParameterError, match=r"GB.*lower fs_out or t_end"):
        lr.runup(p, t_end=1e6, fs_out=4096.0)  # the defect: MemoryError
    with pytest.raises(ParameterError, match=r"newton_tol must be in \(0, 0.0001\]"):
        lr.ContinuationOptions(newton_tol=1e10)  # the defect: an unconverged branch "completed"
    with pytest.raises(lr.ShootingError, match="RK4 steps"):
        lr.find_periodic_orbit(p, 0.01)  # the defect: 54 s per orbit, ignoring Ctrl-C
    br = lr.continue_periodic(p, 1e-4, 0.1)  # the defect: still running after 21 minutes
    assert br.status == "failed" and "RK4 steps" in br.message
    with pytest.raises(ParameterError, match=r"nsteps must be in 1\.\.200000"):
        lr.ContinuationOptions(nsteps=0)  # the defect: "journal reached the bearing wall"
    assert time.process_time() - t0 < 10.0


def test_option_records_and_analyses_refuse_bad_input_with_a_parameter_error():
    """Issue 16: a misspelt option gets a did-you-mean; bad values name the option."""
    p = lr.presets.paper()
    hint = r"unknown option 'rtoll' \(did you mean 'rtol'\?\)"
    with pytest.raises(lr.ParameterError, match=hint):
        lr.runup(p, t_end=0.1, rtoll=1e-6)
    with pytest.raises(lr.ParameterError, match=r"quikc.*did you mean 'quick'"):
        lr.reproduce(out="unused", quikc=True)
    with pytest.raises(lr.ParameterError, match="t_end"):
        lr.runup(p, t_end=float("nan"))
    with pytest.raises(lr.ParameterError, match="rtol"):
        lr.RunupOptions(rtol=-1.0)
    with pytest.raises(lr.ParameterError, match="fs_out"):
        lr.runup(p, t_end=0.1, fs_out=0.0)
    with pytest.raises(lr.ParameterError, match="omega_bar"):
        lr.equilibrium(p, -1.0)
    with pytest.raises(lr.ParameterError, match="table"):
        lr.SpeedProfile.table([0.0, 1.0], [-5.0, -5.0])
    fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0, mass=0.75)
    with pytest.raises(lr.ParameterError, match="max_evaluations"):
        lr.fit_ring(p, fill, 300.0, 1500.0, max_evaluations=0)
    with pytest.raises(lr.ParameterError, match="n must be"):
        lr.fit_ring(p, fill, 300.0, 1500.0, n=2)
