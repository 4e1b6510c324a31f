"""Run-up views on synthetic run-ups with known answers; the figures' shared conventions."""

from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr
from matplotlib.backends.backend_agg import FigureCanvasAgg

import liquidrotor as lr
from liquidrotor.plots import (
    plot_branch,
    plot_centreline,
    plot_envelopes,
    plot_full_spectrum,
    plot_time_traces,
    plot_waterfall,
    save_figure,
)

C = 1e-5


def constant_speed_run(f=100.0, t_end=4.0, fs=2048.0, status="completed"):
    """Disk: a forward 1x circle of 0.3 C and a backward 50 Hz circle of 0.1 C about (0.2, 0.1)."""
    t = np.arange(0.0, t_end, 1.0 / fs)
    phi = 2 * np.pi * f * t
    b = 2 * np.pi * 50.0 * t
    x = 0.2 + 0.3 * np.cos(phi) + 0.1 * np.cos(b)
    y = 0.1 + 0.3 * np.sin(phi) - 0.1 * np.sin(b)
    rev = np.arange(int(f * t_end))
    return xr.Dataset(
        {"f_D": ("t", np.full(t.size, f)), "phi_D": ("t", phi), "x_D": ("t", x * C),
         "y_D": ("t", y * C), "x_B": ("t", 0.5 * x * C), "y_B": ("t", 0.5 * y * C),
         "rev_omega_bar": ("revolution", np.full(rev.size, 0.63)),
         "disk_max": ("revolution", np.full(rev.size, 0.6)),
         "disk_min": ("revolution", np.full(rev.size, 0.1)),
         "journal_max": ("revolution", np.full(rev.size, 0.3)),
         "journal_min": ("revolution", np.full(rev.size, 0.05))},
        coords={"t": t, "revolution": rev},
        attrs={"rotor_C": C, "rotor_g": 9.81, "variant": "synthetic", "status": status,
               "message": "journal reached the bearing wall at t = 4 s"},
    )  # fmt: skip


def test_full_spectrum_separates_forward_and_backward_whirl():
    fs = lr.full_spectrum(constant_speed_run(), station="D", segment=1.0)
    spec = fs.isel(window=0)
    f = fs["frequency"].values
    assert float(spec.sel(frequency=100.0)) == pytest.approx(0.3, rel=1e-9)  # forward, 1x
    assert float(spec.sel(frequency=-50.0)) == pytest.approx(0.1, rel=1e-9)  # backward
    assert float(spec.sel(frequency=-100.0)) < 1e-12 and float(spec.sel(frequency=50.0)) < 1e-12
    assert abs(f).max() >= 1000.0 and fs.attrs["dB_reference"] == "1 C"


def test_centreline_is_the_mean_position():
    cl = lr.centreline(constant_speed_run(), station="D", revs=10)
    np.testing.assert_allclose(cl["x"].values, 0.2, atol=1e-3)
    np.testing.assert_allclose(cl["y"].values, 0.1, atol=1e-3)
    np.testing.assert_allclose(cl["eccentricity"].values, np.hypot(0.2, 0.1), atol=1e-3)
    with pytest.raises(lr.ParameterError, match="station"):
        lr.centreline(constant_speed_run(), station="Q")


def test_orbit_refuses_a_speed_without_a_snapshot():
    ds = xr.Dataset(
        {"snap_x_D_bar": (("snapshot", "sample"), np.zeros((2, 8))),
         "snap_y_D_bar": (("snapshot", "sample"), np.ones((2, 8)))},
        coords={"snapshot": [2.0, 6.41]}, attrs={"snapshots_not_reached": [3.87]},
    )  # fmt: skip
    assert float(ds.runup.orbit(6.41)["snap_y_D_bar"][0]) == 1.0
    with pytest.raises(lr.ParameterError, match=r"no orbit snapshot at omega_bar 3\.87"):
        ds.runup.orbit(3.87)
    assert float(ds.runup.orbit(3.87, nearest=True)["snapshot"]) == 2.0


def test_series_reads_either_unit():
    ds = constant_speed_run()
    np.testing.assert_allclose(ds.runup.series("x_D_bar", "C"), ds["x_D"].values / C)
    bar = ds.rename({"x_D": "x_D_bar"}).assign(x_D_bar=lambda d: d["x_D_bar"] / C)
    np.testing.assert_allclose(bar.runup.series("x_D", "m"), ds["x_D"].values, rtol=1e-15)


def test_runup_view_figures_and_the_truncation_mark(tmp_path):
    ds = constant_speed_run(t_end=2.0, fs=1024.0, status="contact")
    fs = lr.full_spectrum(ds)
    figs = {
        "centreline": plot_centreline({"synthetic": lr.centreline(ds, station="B")}, units="SI"),
        "full": plot_full_spectrum(fs, units="SI"),
        "waterfall": plot_waterfall(fs),
        "traces": plot_time_traces(ds, units="SI"),
        "envelopes": plot_envelopes({"synthetic": ds}, units="SI"),
    }
    for name, fig in figs.items():
        save_figure(fig, tmp_path / f"{name}.png")
        assert (tmp_path / f"{name}.png").stat().st_size > 10_000
    texts = [t.get_text() for a in figs["envelopes"].axes for t in a.texts]
    assert any(t.startswith("synthetic: journal reached the bearing wall") for t in texts)
    labels = [t.get_text() for t in figs["envelopes"].axes[0].get_legend().get_texts()]
    assert {"max per revolution", "min per revolution", "end of a truncated run"} <= set(labels)
    assert figs["envelopes"].axes[0].get_xlabel() == "rotor speed f [Hz]"
    with pytest.raises(lr.ParameterError, match="format"):
        save_figure(figs["full"], tmp_path / "full.jpg")


def test_notes_of_several_truncated_runs_do_not_overlap():
    ds = constant_speed_run(t_end=2.0, fs=1024.0, status="contact")
    fig = plot_envelopes({"one": ds, "two": ds, "three": ds})
    r = FigureCanvasAgg(fig).get_renderer()
    fig.draw(r)
    for a in fig.axes:
        boxes = [t.get_bbox_patch().get_window_extent(r) for t in a.texts]
        assert len(boxes) == 3
        for i in range(3):
            for j in range(i):
                assert not boxes[i].overlaps(boxes[j]), (a.get_ylabel(), i, j)


def test_branch_figure_explains_its_line_styles_and_markers():
    bif = SimpleNamespace(kind="NS", param=2.5)
    br = SimpleNamespace(param=np.linspace(2, 3, 11), max_disk=np.linspace(0.1, 0.2, 11),
                         stable=np.arange(11) < 5, bifurcations=[bif], status="failed",
                         message="step size collapsed", parameter="omega_bar",
                         attrs={"rotor_C": C, "rotor_g": 9.81})  # fmt: skip
    fig = plot_branch(br, label="filled", units="SI")
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert labels[:3] == ["filled", "stable", "unstable"]
    assert "Neimark-Sacker (NS)" in labels and "end of a truncated run" in labels
    assert fig.axes[0].get_ylabel() == "max |x_D| on the orbit [µm]"
    styles = {ln.get_linestyle() for ln in fig.axes[0].get_lines() if ln.get_xdata().size > 1}
    assert styles == {"-", "--"}


def test_envelopes_shade_the_contact_intervals_and_say_so():
    """A synthetic ramp of 400 revolutions in contact in revolutions 100..199 (forward whirl on
    the wall) and 300..349 (bouncing): the shaded speed spans cover exactly those revolutions,
    on both axes, and the legend says "in contact with the wall"; a run that never touched the
    wall has neither."""
    n = 400
    w = np.linspace(0.5, 1.5, n)
    state = np.zeros(n, dtype=np.int8)
    state[100:200], state[300:350] = 2, 1
    levels = {"disk_max": 0.6, "disk_min": 0.1, "journal_max": 1.02, "journal_min": 0.5}
    env = {name: ("revolution", np.full(n, v)) for name, v in levels.items()}
    ds = constant_speed_run(t_end=1.0, fs=512.0).drop_dims("revolution")
    ds = ds.assign(rev_omega_bar=("revolution", w), rev_contact=("revolution", state), **env)
    fig = plot_envelopes({"synthetic": ds})
    for a in fig.axes[:2]:
        labels = [t.get_text() for t in a.get_legend().get_texts()]
        assert "in contact with the wall" in labels
        spans = sorted((p.get_x(), p.get_x() + p.get_width()) for p in a.patches)
        assert len(spans) == 2
        inside = np.array([any(lo <= x <= hi for lo, hi in spans) for x in w])
        np.testing.assert_array_equal(inside[state > 0], True)
        far = np.ones(n, dtype=bool)  # a span may end at the next revolution's speed
        far[[200, 350]] = False
        np.testing.assert_array_equal(inside[(state == 0) & far], False)
    dry = ds.assign(rev_contact=("revolution", np.zeros(n, dtype=np.int8)))
    fig = plot_envelopes({"synthetic": dry})
    for a in fig.axes[:2]:
        assert not a.patches
        assert "in contact with the wall" not in [t.get_text() for t in a.get_legend().get_texts()]
