"""Command line messages, quiet non-results, empty results and runaway sizes.

Every usage error is one ``error: ...`` line on stderr with exit code 2; results show in the
user's speed unit; a run that finds nothing says why and exits 1; a size the machine cannot
hold is refused before anything is allocated. Expected values are computed independently
(decimal arithmetic, unit factors), not taken from the code under test.
"""

from __future__ import annotations

import math
import re
import time
import tomllib
from decimal import Decimal

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor import presets
from liquidrotor.cli import app
from liquidrotor.errors import ParameterError
from liquidrotor.limits import MAX_SCAN, check_scan, check_size, physical_memory

runner = CliRunner()


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def flat(text: str) -> str:
    return " ".join(text.split())


def one_error_line(res) -> str:
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    assert "Usage:" not in res.output and "Try '" not in res.output
    return lines[0]


# ------------------------------------------------------------------ one error style
@pytest.mark.parametrize("args, words", [
    (("linear", "--bogus"), "No such option: --bogus"),
    (("linear", "--n", "1"), "--n"),
    (("bogus",), "bogus"),
    (("campbell", "--n", "x"), "--n"),
    (("campbell", "--speed-unit", "furlong"), "--speed-unit"),
])  # fmt: skip
def test_usage_errors_are_one_error_line_with_exit_2(tmp_path, args, words):
    res = run(*args, "--out", tmp_path / "o")
    assert res.exit_code == 2
    assert words in one_error_line(res)
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("unit", ["hz", "HZ", "Hz", "rpm", "RPM", "rad/s", "OMEGA_BAR"])
def test_speed_unit_is_case_insensitive(tmp_path, unit):
    res = run("coefficients", "-v", "empty", "--n", "2", "--speed-min", "300Hz", "--speed-max",
              "400Hz", "--speed-unit", unit, "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output


def test_t_end_takes_time_units_and_names_itself_when_wrong(tmp_path):
    from liquidrotor.cli.common import seconds

    assert seconds("1s", "--t-end") == 1.0
    assert seconds("500ms", "--t-end") == 0.5
    assert seconds("2min", "--t-end") == 120.0
    assert seconds("70", "--t-end") == 70.0
    for bad in ("1kg", "soon", "nan"):
        res = run("runup", "--t-end", bad, "--out", tmp_path / "o")
        assert res.exit_code == 2
        assert "--t-end must be a time" in one_error_line(res)


@pytest.mark.parametrize("unit", ["Hz", "rpm"])
def test_a_unit_left_as_rotor_file_is_named(tmp_path, unit):
    res = run("runup", "--f0", "300", unit, "--out", tmp_path / "o")
    assert res.exit_code == 2
    line = one_error_line(res)
    assert "looks like a unit" in line and f"300{unit}" in line


# ------------------------------------------------------------------ the user's speed unit
def test_stability_margin_and_summary_in_the_users_unit(tmp_path):
    res = run("campbell", "-v", "empty", "--n", "3", "--at", "24000rpm", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    out = flat(res.stdout)
    w = presets.paper().omega_bar(400.0)  # 24000 rpm = 400 Hz
    assert f"n = 24000 rpm (ω̄ = {w:.4g})" in out
    m = re.search(r"forward, (\d+) cpm \((\d\.\d+)x\)", out)
    assert m, out  # the whirl frequency in cycles per minute: ratio times 24000 rpm
    assert abs(float(m.group(1)) - float(m.group(2)) * 24000) <= 0.0005 * 24000 + 1
    assert "rpm (ω̄ 0.5..10)" in out  # the scan's range in rpm first


def test_linear_onset_line_in_the_speed_unit(tmp_path):
    res = run("linear", "-v", "empty", "--n", "5", "--speed-unit", "hz", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    m = re.search(r"onset of instability at ([\d.]+) Hz \(ω̄ ([\d.]+)\)", res.stdout)
    assert m, res.stdout
    hz, w = float(m.group(1)), float(m.group(2))
    assert hz == pytest.approx(w / (2 * math.pi * math.sqrt(1e-5 / 9.81)), rel=1e-3)


# ------------------------------------------------------------------ quiet non-results
def test_snapshot_outside_the_run_is_refused_up_front(tmp_path):
    res = run("runup", "-v", "empty", "--snapshot", "3000Hz", "--out", tmp_path / "o")
    assert res.exit_code == 2
    line = one_error_line(res)
    assert "--snapshot" in line and "3000 Hz" in line and "10 to 1410 Hz" in line
    assert not (tmp_path / "o").exists()


def test_reproduce_counts_rows_it_cannot_measure_apart():
    from liquidrotor.studies.reproduce import Comparison, ReproduceOptions, Reproduction

    rows = [Comparison("a", 2.6, 2.6, "x"), Comparison("b", 2.6, 3.5, "x"),
            Comparison("c", 2.6, None, "x", note="beyond the quick run"),
            Comparison("d", 2.6, math.nan, "x")]  # fmt: skip
    res = Reproduction(None, ReproduceOptions(quick=True), rows=rows)
    assert (res.agreeing, res.disagreeing, res.not_measured) == (1, 1, 2)
    assert res.tally() == "1 of 4 agree, 1 disagree, 2 not measured"
    assert [r.cells()[-1] for r in rows] == ["yes", "no", "not measured", "not measured"]


def test_coefficients_does_every_variant(tmp_path):
    res = run("coefficients", "--n", "2", "--speed-max", "1000Hz", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    for name in lr.VARIANTS:
        assert (tmp_path / f"coefficients_{name}_short.nc").is_file()


def test_preset_has_unit_comments_and_the_exact_stiffness(tmp_path):
    """Unit comments on every key; k_D is 4.52^2 m_D g / C to within the binary product's
    rounding (the preset keeps the product's last bit: stored results depend on it)."""
    f = tmp_path / "p.toml"
    res = run("preset", f)
    assert res.exit_code == 0, res.output
    text = f.read_text()
    k_D = Decimal("4.52") ** 2 * Decimal("1.0") * Decimal("9.81") / Decimal("1e-5")
    written = Decimal(re.search(r"^k_D = (\S+)  # N/m$", text, re.M).group(1))
    assert abs(written - k_D) <= Decimal("1e-8")
    body = text.split("[dimensional]")[1].split("[")[0]
    keys = [ln for ln in body.splitlines() if "=" in ln]
    assert keys and all(re.search(r" {2}# \S+$", ln) for ln in keys), keys
    assert "m_D = 1.0  # kg" in text and re.search(r"^J_R = 0\.0018787\d*  # kg\*m\*\*2$",
                                                   text, re.M)  # fmt: skip
    assert lr.load_rotor(f) == presets.paper() and tomllib.loads(text)["dimensional"]


def _empty_branch(*args, **kwargs):
    from liquidrotor.continuation.results import Branch

    return Branch("omega_bar", status="failed", message="no periodic orbit found")


def test_bifurcation_without_points_says_so_and_exits_1(tmp_path, monkeypatch):
    import liquidrotor.analyses.branches as branches

    monkeypatch.setattr(branches, "continue_periodic", _empty_branch)
    res = run("bifurcation", "-v", "empty", "--out", tmp_path)
    assert res.exit_code == 1, res.output
    assert "no bifurcation points between" in flat(res.stdout)
    assert (tmp_path / "branch_empty.nc").is_file() and (tmp_path / "branches.png").is_file()


def test_ns_curve_that_finds_nothing_exits_1(tmp_path, monkeypatch):
    import liquidrotor.analyses.branches as branches

    monkeypatch.setattr(branches, "continue_periodic", _empty_branch)
    res = run("ns-curve", "-v", "empty", "--out", tmp_path)
    assert res.exit_code == 1, res.output
    assert "no NS point on the branch" in flat(res.stdout)
    assert "no NS curve" in one_error_line(res)


# ------------------------------------------------------------------ empty results
def test_an_empty_branch_is_a_dataset_and_a_figure_with_a_note(tmp_path):
    from liquidrotor.continuation.results import Branch
    from liquidrotor.io import write_netcdf
    from liquidrotor.plots import plot_branch

    br = _empty_branch()
    ds = br.to_dataset()
    assert ds.sizes["point"] == 0 and ds.attrs["status"] == "failed"
    write_netcdf(ds, tmp_path / "b.nc")
    fig = plot_branch(br, label="empty")
    assert any("no points" in t.get_text() for t in fig.axes[0].texts)
    assert isinstance(br, Branch)


def test_centreline_of_a_run_without_samples_says_so():
    ds = lr.runup(presets.paper().variant("empty"), t_end=0.01, f0=400.0, rate=0.0,
                  snapshots=())  # fmt: skip
    with pytest.raises(ParameterError, match="too short for a centreline window"):
        lr.centreline(ds.isel(t=slice(0, 0)))


@pytest.mark.slow
def test_runup_without_samples_writes_its_file_and_exits_1(tmp_path):
    res = run("runup", "-v", "empty", "--f0", "400", "--rate", "0", "--t-end", "1e-300",
              "--jobs", "1", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 1, res.output
    assert "recorded no samples" in res.stderr
    assert (tmp_path / "runup_empty.nc").is_file()
    assert "Traceback" not in res.output


# ------------------------------------------------------------------ runaway sizes
HUGE = 1_000_000_000


@pytest.mark.parametrize("command", ["campbell", "linear", "coefficients", "unbalance"])
def test_scan_points_beyond_the_machine_are_refused(tmp_path, command):
    res = run(command, "--n", HUGE, "--out", tmp_path / "o")
    assert res.exit_code == 2
    line = one_error_line(res)
    assert "--n" in line and "memory" in line
    assert not (tmp_path / "o").exists()


def test_liquid_points_and_segments_are_refused(tmp_path):
    fill = tmp_path / "fill.toml"
    fill.write_text("[liquid]\nradius = 0.05\nlength = 0.25\nfilling_ratio = 0.8\n"
                    "viscosity = 0.0\nmass = 0.7515\n")  # fmt: skip
    res = run("liquid", fill, "--n", HUGE, "--out", tmp_path / "o")
    assert res.exit_code == 2 and "--n" in one_error_line(res)
    res = run("bifurcation", "--segments", 1_000_000, "--out", tmp_path / "o")
    assert res.exit_code == 2
    line = one_error_line(res)
    assert "--segments" in line and "PiB" in line  # (8e6 states)^2 doubles


def test_api_sizes_are_refused_before_any_work():
    p = presets.paper()
    fill = lr.LiquidFill(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=0.0,
                         mass=0.7515)  # fmt: skip
    calls = [
        (lambda: lr.balanced_stability(p, n=1e10), "n"),
        (lambda: lr.continuum_stability(p.replace(bearing=lr.RigidBearing()), fill, 300.0,
                                        1500.0, n=10**9), "n"),
        (lambda: lr.fit_ring(p, fill, 300.0, 1500.0, n=10**8), "n"),
        (lambda: lr.runup(p.variant("empty"), t_end=1.0, chunk=1e-9), "chunk"),
        (lambda: lr.continue_periodic(p.variant("empty"), 2.0, 2.2, segments=10**6),
         "segments"),
        (lambda: lr.campbell(p, np.ones(MAX_SCAN + 1)), "speeds"),
    ]
    for call, name in calls:
        t0 = time.perf_counter()
        with pytest.raises(ParameterError, match=name):
            call()
        assert time.perf_counter() - t0 < 60  # refused, not computed (a generous bound)


def test_a_sweep_with_a_runaway_option_is_refused():
    from liquidrotor.studies.sweeps import SweepSpec

    with pytest.raises(ParameterError, match="option n"):
        SweepSpec("onset", {"sigma": [1.0, 2.0]}, options={"n": 2147483647})


def test_memory_estimate_against_the_machine():
    mem = physical_memory()
    assert mem > 2**26
    assert check_size("m", 10, memory=mem / 100) == 10  # 10 % of the memory: accepted
    with pytest.raises(ParameterError, match="needs about"):
        check_size("m", 10, memory=mem / 10)  # all of it: refused
    with pytest.raises(ParameterError, match="whole number"):
        check_size("m", 2.5)
    with pytest.raises(ParameterError, match="whole number"):
        check_size("m", True)


SIZES = st.one_of(st.integers(-3, 4), st.integers(MAX_SCAN + 1, 2**70),
                  st.floats(allow_nan=True, allow_infinity=True),
                  st.sampled_from([1e9, 1e10, 2147483647, 2.5, -1e300]))  # fmt: skip


@settings(max_examples=60, deadline=None)
@given(n=SIZES)
def test_scan_sizes_either_pass_or_raise_parameter_error(n):
    try:
        k = check_scan("n", n)
    except ParameterError:
        return
    assert isinstance(k, int) and 2 <= k <= MAX_SCAN and k == n


@settings(max_examples=12, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])  # fmt: skip
@given(n=st.one_of(st.integers(-3, 3), st.integers(MAX_SCAN + 1, 2**62)),
       command=st.sampled_from(["campbell", "coefficients", "linear"]))  # fmt: skip
def test_cli_size_options_run_or_exit_2(tmp_path, n, command):
    res = run(command, "-v", "empty", "--n", n, "--speed-min", "300Hz", "--speed-max", "400Hz",
              "--out", tmp_path / f"o{n}")  # fmt: skip
    if 2 <= n <= 3:
        assert res.exit_code == 0, res.output
    else:
        assert res.exit_code == 2, res.output
        assert one_error_line(res)
