"""The hysteresis loop: a jump is a discontinuity of the disk envelope, not a level crossing;
Ctrl-C stops the run and the continuations, keeps what was computed and exits 130.

The evidence for and against a jump is computed here from the run itself (consecutive
revolutions, the two sweeps at equal speeds) and from the linear stability of the balanced
rotor (its Hopf onset and criticality: eigenvalues, another computation than the simulation).
"""

import os
import queue
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import liquidrotor as lr
from liquidrotor.analyses import hysteresis as hysteresis_module
from rotors import whirl_rotor


def _sweeps_at_equal_speeds(h, n=200, skip=30):
    """The run-up's (after its first ``skip`` revolutions: the start) and the run-down's
    envelopes interpolated onto common speeds."""
    up, down = h.up, h.down
    fu, eu = up["rev_f_D"].values[skip:], up["disk_max"].values[skip:]
    fd, ed = down["rev_f_D"].values[::-1], down["disk_max"].values[::-1]
    lo, hi = max(fu.min(), fd.min()), min(fu.max(), fd.max())
    f = np.linspace(lo, hi, n)[1:-1]
    return f, np.interp(f, fu, eu), np.interp(f, fd, ed)


def test_a_smooth_rise_across_the_old_threshold_is_no_jump():
    """355-450 Hz at 50 Hz/s on the default rotor: the disk envelope rises smoothly from 0.157
    to 0.206 C (every revolution within 1e-3 C of the last after the start, the two sweeps
    within 2 % at equal speeds) and crosses the old half-way threshold 0.181 C. No jump, no
    loop (the old test reported a jump down at 412.4 Hz)."""
    h = lr.hysteresis(lr.presets.paper().variant("empty"), 355.0, 450.0, rate=50.0, hold=0.2,
                      branches=False)  # fmt: skip
    assert h.status == "completed"
    e = h.run["disk_max"].values
    assert np.abs(np.diff(e[30:])).max() < 1e-3  # smooth, revolution by revolution
    assert e[30:].min() < 0.181 < e.max()  # it crosses the old threshold
    _, eu, ed = _sweeps_at_equal_speeds(h)
    assert np.abs(ed - eu).max() < 0.02 * eu.max()  # no hysteresis
    assert h.jump_up is None and h.jump_down is None
    assert h.jumps == [] and h.loop is None
    assert "no jump" in h.message and "a jump is a change" in h.message
    ds = h.to_dataset()
    assert np.isnan(ds.attrs["jump_down_hz"]) and np.isnan(ds.attrs["loop_low_hz"])
    assert "crossing a level is neither" in ds.attrs["jump_criterion"]


def test_the_whirl_cycles_fold_gives_a_jump_up_a_jump_down_and_a_loop():
    """The light-imbalance rotor (a subcritical onset: the whirl cycle folds back below the
    linear onset) run up through the onset and down again at 30 Hz/s: the envelope jumps up to
    the whirl on the run-up and falls back on the run-down below the linear onset, where only a
    subcritical (folded) whirl can carry it; the sweeps differ in between."""
    rotor = whirl_rotor().variant("empty")
    st = lr.balanced_stability(rotor, 1.0, 5.0, n=60)
    assert st.criticality == "subcritical"
    f_hopf = float(rotor.hz(st.omega))  # ~420 Hz
    h = lr.hysteresis(rotor, 350.0, 440.0, rate=30.0, hold=0.3, branches=False)
    assert h.status == "completed"
    # the evidence, from the run: at equal speeds the sweeps differ by more than five times
    # the small orbit's whole amplitude
    _, eu, ed = _sweeps_at_equal_speeds(h)
    assert np.abs(ed - eu).max() > 0.5 and eu.min() < 0.12
    assert h.jump_up is not None and h.jump_down is not None
    up = next(j for j in h.jumps if j.direction == "up")
    down = next(j for j in h.jumps if j.direction == "down")
    assert up.sweep == "run-up" and down.sweep == "run-down"
    assert up.before < 0.12 < 0.6 < up.after and down.after < 0.12 < 0.6 < down.before
    assert h.jump_down < f_hopf - 10.0 < h.jump_up - 10.0  # a loop around the onset
    assert h.loop is not None
    assert h.loop.f_low <= h.jump_down + 5.0 and h.loop.f_high >= h.jump_up - 5.0
    assert h.loop.difference > 0.5
    assert f"jump up at {h.jump_up:.1f} Hz" in h.message and "hysteresis" in h.message


def test_ctrl_c_in_the_run_up_starts_no_continuation(monkeypatch):
    """KeyboardInterrupt in the run (here from its progress callback, where a SIGINT lands as
    well) ends it "interrupted"; the continuations are not started and the result says so."""

    def no_continuation(*args, **kw):
        raise AssertionError("a continuation was started after Ctrl-C")

    monkeypatch.setattr(hysteresis_module, "continue_periodic", no_continuation)
    monkeypatch.setattr(hysteresis_module, "continue_whirl_cycle", no_continuation)

    def progress(t, f):
        if t > 0.3:
            raise KeyboardInterrupt

    h = lr.hysteresis(lr.presets.paper().variant("empty"), 405.0, 425.0, rate=20.0, hold=0.2,
                      progress=progress)  # fmt: skip
    assert h.status == "interrupted" and "not continued" in h.message
    assert 0.3 < h.run.attrs["t_final"] < 2.2 and h.up.sizes["revolution"] > 0
    assert h.to_dataset().attrs["hysteresis_status"] == "interrupted"


def _lines(stream, q):
    for line in stream:
        q.put(line)
    q.put(None)


#: Run before the command: SIGINT's default handler (a harness run as a background job starts
#: its processes with SIGINT ignored, and Python then keeps it ignored), and each continuation
#: point of the forced orbit sleeps 0.2 s (no CPU), so that the continuation is still running
#: however late a loaded machine lets the test send its signal (a real branch takes ~1 s).
_SLOW_CONTINUATIONS = (
    "import signal; signal.signal(signal.SIGINT, signal.default_int_handler); "
    "import time, liquidrotor.analyses.hysteresis as h; cp = h.continue_periodic; "
    "h.continue_periodic = lambda *a, **k: cp(*a, progress=lambda pt: time.sleep(0.2), **k); "
)


def test_sigint_during_the_continuations_exits_130_and_keeps_the_run(tmp_path):
    """The command as a process: once it says that it continues the forced orbit, a SIGINT
    stops it - exit 130, the run written (status "interrupted"), the figure drawn, the whirl
    cycle not started (before: the continuation stopped, the next one ran on, exit 0). The
    forced orbit's points are slowed down (``_SLOW_CONTINUATIONS``) so that the signal always
    arrives during the continuation."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(Path(lr.__file__).parents[1]), os.environ.get("PYTHONPATH", "")])}  # fmt: skip
    out = tmp_path / "out"
    child = subprocess.Popen(
        [sys.executable, "-c", _SLOW_CONTINUATIONS + "from liquidrotor.cli import main; main()",
         "hysteresis",
         "--f-min", "405", "--f-max", "425", "--rate", "20", "--hold", "0.2", "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
    )  # fmt: skip
    q: queue.Queue = queue.Queue()
    threading.Thread(target=_lines, args=(child.stdout, q), daemon=True).start()
    seen = []
    try:
        deadline = time.monotonic() + 600.0  # compiles, a loaded machine: a generous bound
        while not any("continuing the forced orbit" in s for s in seen):
            line = q.get(timeout=max(0.0, deadline - time.monotonic()))
            assert line is not None, "".join(seen) + child.stderr.read()
            seen.append(line)
        child.send_signal(signal.SIGINT)
        child.wait(timeout=300)
        err = child.stderr.read()
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    while (line := q.get(timeout=60)) is not None:
        seen.append(line)
    text = "".join(seen)
    assert child.returncode == 130, text + err
    assert "interrupted" in err and "continuing the whirl cycle" not in text
    with xr.open_dataset(out / "hysteresis_empty.nc") as ds:
        assert ds.attrs["hysteresis_status"] == "interrupted"
        assert ds.attrs["status"] == "completed" and ds.sizes["revolution"] > 100
    assert (out / "hysteresis.png").stat().st_size > 10_000
    assert not list(out.glob("*.part")) and not list(out.glob(".*.part"))


def _envelope(env, t):
    return xr.Dataset({"disk_max": ("revolution", env), "rev_f_D": ("revolution", 100.0 + t),
                       "rev_t": ("revolution", t)})  # fmt: skip


@pytest.mark.parametrize("frac", [0.01, 0.16])
def test_the_jump_test_on_a_step_a_ramp_and_noise(frac):
    """The criterion itself on synthetic envelopes (speed 100 Hz + t): a rise from 1 to 3 within
    a quarter of a window is one jump up, at the middle of the rise; a ramp from 1 to 3 over the
    whole run is none, whatever level it crosses; nor is noise of 5 % of the level."""
    n = 4000
    t = np.linspace(0.0, 10.0, n)
    width = max(2, int(frac * n / 4))
    step = np.where(t < 5.0, 1.0, 3.0) + 0.01 * t
    step[n // 2 : n // 2 + width] = np.linspace(1.05, 3.05, width)
    (jump,) = hysteresis_module._discontinuities(_envelope(step, t), turn=20.0)
    t_mid = t[n // 2 + width // 2]
    assert jump.direction == "up" and jump.sweep == "run-up"
    assert abs(jump.f_hz - (100.0 + t_mid)) <= 2 * (t[1] - t[0])
    assert jump.before == pytest.approx(1.05, abs=0.02)
    assert jump.after == pytest.approx(3.05, abs=0.1)
    assert hysteresis_module._discontinuities(_envelope(1.0 + 0.2 * t, t), turn=20.0) == []
    noise = 1.0 + 0.05 * np.random.default_rng(1).standard_normal(n)
    assert hysteresis_module._discontinuities(_envelope(noise, t), turn=20.0) == []


def test_ctrl_c_while_the_default_range_is_sought_exits_130(monkeypatch, tmp_path):
    """The default range continues the forced orbit first: a Ctrl-C there (the branch comes back
    "interrupted") stops the command with 130 instead of running on a range from a partial
    branch."""
    from types import SimpleNamespace

    from typer.testing import CliRunner

    from liquidrotor.cli import app

    def interrupted(*args, **kw):
        return SimpleNamespace(status="interrupted", bifurcations=[], points=[])

    monkeypatch.setattr(hysteresis_module, "continue_periodic", interrupted)
    with pytest.raises(KeyboardInterrupt):
        hysteresis_module.default_range(lr.presets.paper().variant("empty"))
    res = CliRunner().invoke(app, ["hysteresis", "--out", str(tmp_path / "o")])
    assert res.exit_code == 130, res.output
    assert not (tmp_path / "o").exists() or not list((tmp_path / "o").iterdir())
