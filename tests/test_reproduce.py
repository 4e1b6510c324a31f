"""Reproduction of the paper: `liquidrotor reproduce --quick` end to end, its run-up measures."""

import json

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor.analyses.postprocess import departure_time, exceed_ratio_speed, whirl_onset
from liquidrotor.cli import app
from liquidrotor.studies.report_text import FIGURES


def test_reproduce_quick_writes_every_figure_and_the_report(tmp_path, monkeypatch):
    """The command end to end with --quick's run-ups (32 s: fig. 3's snapshot at omega_bar
    3.87 needs 30 s), its continuations shortened as the README's reproduce block's are
    (omega_bar 2.0-2.4, sigma x 1.05): every file and figure, a report row for every number
    of ERRATA.md, the eigenfrequencies."""
    import functools

    from liquidrotor.studies import reproduce as study

    short = functools.partial(study.reproduce, omega_range=(2.0, 2.4), sigma_factor_quick=1.05)
    monkeypatch.setattr(study, "reproduce", short)  # the command imports it when it runs
    out = tmp_path / "rep"
    res = CliRunner().invoke(app, ["reproduce", "--quick", "--jobs", "1", "--out", str(out)])
    assert res.exit_code == 0, res.output
    for fname, _ in FIGURES:
        assert (out / fname).stat().st_size > 10_000, fname
    for name in ("empty", "filled", "equivalent_mass"):
        assert (out / f"runup_{name}.nc").exists() and (out / f"branch_{name}.nc").exists()
    report = (out / "report.md").read_text()
    rows = json.loads((out / "comparison.json").read_text())
    # every reported number of ERRATA.md has a row, in the report too
    assert len(rows) >= 25
    for r in rows:
        assert r["quantity"] in report
    eig = [r for r in rows if r["quantity"].startswith("fixed-bearing")]
    assert len(eig) == 4 and all(r["agrees"] for r in eig)
    assert "Why some targets conflict" in report
    assert not list(out.glob("*.part"))


def _synthetic_runup(t_whirl):
    """1x motion throughout, plus a 0.5x whirl of twice the amplitude from t_whirl on."""
    fs = 4096.0
    t = np.arange(0.0, 8.0, 1.0 / fs)
    f_D = 100.0 + 20.0 * t
    phi = 2 * np.pi * (100.0 * t + 10.0 * t**2)
    x = np.cos(phi) + np.where(t >= t_whirl, 2.0 * np.cos(0.5 * phi), 0.0)
    return xr.Dataset(
        {"x_D_bar": ("t", x), "f_D": ("t", f_D), "omega_bar": ("t", f_D / 100.0)},
        coords={"t": t},
    )


def test_whirl_onset_finds_the_half_speed_line():
    ds = _synthetic_runup(4.0)
    w = whirl_onset(ds)
    # the first 1-s window reaching past t = 4 s with the whirl dominating ends before ~4.6 s
    assert 1.0 + 0.2 * 3.5 <= w <= 1.0 + 0.2 * 4.6
    assert whirl_onset(_synthetic_runup(99.0)) is None


def _envelopes(spread):
    w = np.linspace(1.0, 5.0, 401)
    return xr.Dataset({
        "rev_omega_bar": ("revolution", w), "rev_t": ("revolution", 10.0 * w),
        "disk_max": ("revolution", 3.0 + spread(w)), "disk_min": ("revolution", 3.0 + 0 * w),
    })  # fmt: skip


def test_departure_and_rise_measures_compare_orbit_sizes_not_positions():
    a = _envelopes(lambda w: np.ones_like(w))
    b = _envelopes(lambda w: np.where(w > 3.0, 1.0 + (w - 3.0), 1.0))
    # the static position (3.0) is the same; the orbit size of b grows from omega 3 on
    assert departure_time(b, a, rel=0.25) == pytest.approx(10.0 * 3.34, abs=0.15)
    assert exceed_ratio_speed(b, a, 2.0) == pytest.approx(4.0, abs=0.02)
    assert departure_time(a, a) is None and exceed_ratio_speed(a, a) is None


def test_bad_options_and_rotors_are_refused(tmp_path):
    with pytest.raises(ValueError, match="t_end"):
        lr.ReproduceOptions(t_end=-1.0)
    with pytest.raises(ValueError, match="omega_range"):
        lr.ReproduceOptions(omega_range=(3.0, 2.0))
    with pytest.raises(ValueError, match="filled"):
        lr.reproduce(lr.presets.paper().variant("empty"), tmp_path)
