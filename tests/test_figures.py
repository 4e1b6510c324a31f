"""What the figures show, checked on the figure objects (not pixels): notes off the curves,
legends that match the curves, axes limited to the content, scales present, one unit."""

from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import QuadMesh

import liquidrotor as lr
from liquidrotor.plots import (
    plot_centreline,
    plot_envelopes,
    plot_full_spectrum,
    plot_liquid_stability,
    plot_orbits,
    plot_waterfall,
)
from test_campbell import laval
from test_views import constant_speed_run

MESSAGE = ("film 0.0161 µm thin at t = 48.3096 s, 976.192 Hz (eps_B = 0.99839): the journal "
           "touches the bearing")  # fmt: skip


def _drawn(fig):
    r = FigureCanvasAgg(fig).get_renderer()
    fig.draw(r)
    return r


def _stopped(status="film_limit", message=MESSAGE, **kw):
    ds = constant_speed_run(t_end=2.0, fs=1024.0, **kw)
    ds.attrs.update(status=status, message=message)
    return ds


def test_truncation_notes_lie_off_the_curves_with_rounded_numbers():
    fig = plot_envelopes({"filled": _stopped(), "equivalent_mass": _stopped()}, units="SI")
    r = _drawn(fig)
    for a in fig.axes:
        frame = a.get_window_extent(r)
        notes = [t for t in a.texts if t.get_bbox_patch() is not None]
        assert len(notes) == 2
        for t in notes:
            box = t.get_bbox_patch().get_window_extent(r)
            assert not box.overlaps(frame), t.get_text()  # outside the axes: no curve under it
        text = notes[0].get_text()
        assert "48.3 s, 976 Hz" in text and "0.016 µm" in text and "48.30" not in text


def test_legend_samples_have_the_curves_colours_and_are_visible():
    runs = {"empty": constant_speed_run(t_end=1.0, fs=512.0), "filled": _stopped()}
    fig = plot_envelopes(runs, units="SI")
    for a in fig.axes:
        curves = {ln.get_label(): ln for ln in a.get_lines() if ln.get_label() in runs}
        legend = a.get_legend()
        samples = dict(zip([t.get_text() for t in legend.get_texts()], legend.legend_handles,
                           strict=True))  # fmt: skip
        for name, ln in curves.items():
            assert samples[name].get_color() == ln.get_color()
            assert samples[name].get_linestyle() == ln.get_linestyle()
            assert samples[name].get_linewidth() >= 1.5


def test_centreline_uses_whole_windows_and_its_labels_do_not_overlap():
    ds = constant_speed_run(t_end=4.05)  # 405 revolutions: 40 windows of 10 and half a one
    cl = lr.centreline(ds, station="D", revs=10)
    assert cl.sizes["window"] == 40
    fig = plot_centreline({"a": cl, "b": cl, "c": cl}, units="SI")  # three identical loci
    r = _drawn(fig)
    boxes = [t.get_window_extent(r) for t in fig.axes[1].texts if t.get_text()[0].isdigit()]
    assert boxes
    for i in range(len(boxes)):
        for j in range(i):
            assert not boxes[i].overlaps(boxes[j])


def test_orbit_panel_names_the_variants_that_had_stopped():
    def run(speeds, status, final):
        ring = np.exp(1j * np.linspace(0, 6.3, 16)) + 0 * np.c_[speeds]
        return xr.Dataset(
            {"snap_x_D_bar": (("snapshot", "sample"), ring.real),
             "snap_y_D_bar": (("snapshot", "sample"), ring.imag)},
            coords={"snapshot": speeds},
            attrs={"rotor_C": 1e-5, "rotor_g": 9.81, "status": status, "omega_bar_final": final},
        )  # fmt: skip

    runs = {"empty": run([3.87, 6.41], "completed", 8.9), "filled": run([3.87], "film_limit", 6.19),
            "equivalent_mass": run([3.87], "film_limit", 6.32)}  # fmt: skip
    fig = plot_orbits(runs, units="SI")
    last = [t.get_text() for t in fig.axes[1].texts]
    assert "filled, equivalent mass: stopped before this speed" in last
    assert not fig.axes[0].texts


def test_full_spectrum_draws_guides_thin_and_behind_the_data():
    fig = plot_full_spectrum(lr.full_spectrum(constant_speed_run()), units="SI")
    ax = fig.axes[0]
    mesh = next(c for c in ax.collections if isinstance(c, QuadMesh))
    guides = [ln for ln in ax.get_lines() if ln.get_linestyle() in (":", "-")]
    assert guides
    for ln in guides:
        assert ln.get_zorder() < mesh.get_zorder() and ln.get_linewidth() <= 0.6
    # pooled: at most 120 bands of the frequency axis, each at least a few pixels high
    assert mesh.get_coordinates().shape[0] <= 121
    assert len(fig.axes) == 2  # the colour bar


def test_waterfall_spans_its_content_and_has_an_amplitude_scale():
    fs = lr.full_spectrum(constant_speed_run(), station="D")  # content at +100 and -50 Hz
    fig = plot_waterfall(fs, units="SI")
    ax = fig.axes[0]
    lo, hi = ax.get_xlim()
    assert -115.0 < lo < -100.0 and 100.0 < hi < 115.0  # Nyquist is 1024 Hz
    assert any(t.get_text().endswith(" µm") for t in ax.texts)  # scale bar label
    bar = next(ln for ln in ax.get_lines() if ln.get_label() == "_scale bar")
    top = float(fs.max()) * 10.0  # µm (C = 10 µm)
    value = float(next(t.get_text() for t in ax.texts if t.get_text().endswith(" µm")).split()[0])
    assert top / 5.01 < value <= top  # a 1-2-5 value of the largest peak
    spectra = [ln for ln in ax.get_lines() if ln.get_linewidth() == 0.9]
    f_d = fs["f_D"].values
    step = 1.0 if np.ptp(f_d) == 0 else np.ptp(f_d) / (len(spectra) - 1)
    # the bar's height is what a line rises for that amplitude (2.5 spacings for the peak)
    assert np.ptp(bar.get_ydata()) == pytest.approx(2.5 * step * value / top, rel=1e-9)
    assert spectra[0].get_color() == "C4"  # the variant's colour (not a variant: C4)


def test_campbell_legend_covers_no_marker():
    cd = lr.campbell(laval(), np.linspace(0.5, 12.0, 12))
    fig = cd.plot(units="SI", speed=6.0, threshold=0.1)
    r = _drawn(fig)
    top = fig.axes[0]
    box = top.get_legend().get_window_extent(r)
    assert not box.overlaps(top.get_window_extent(r))
    for c in top.collections:
        for x, y in c.get_offset_transform().transform(c.get_offsets()):
            assert not box.contains(x, y)


def test_liquid_stability_bands_are_apart_and_named():
    fig = None
    for k, bands in enumerate(([(300.0, 400.0)], [(350.0, 420.0)])):
        res = SimpleNamespace(speed=np.linspace(200, 500, 31), growth=np.zeros(31),
                              whirl_ratio=np.full(31, 0.5), bands=bands, model=f"m{k}", unit="Hz")
        fig = plot_liquid_stability(res, axes=None if fig is None else fig.axes,
                                    style={"color": f"C{k}"})  # fmt: skip
    low = fig.axes[1]
    spans = [p for p in low.patches if p.get_label().startswith("unstable band")]
    assert len(spans) == 2
    (a0, a1), (b0, b1) = ((p.get_y(), p.get_y() + p.get_height()) for p in spans)
    assert a0 >= b1 or b0 >= a1  # strips of their own: no overlap in height
    labels = [t.get_text() for t in low.get_legend().get_texts()]
    assert labels == ["unstable band, m0", "unstable band, m1"]


def test_a_default_cli_run_draws_every_figure_in_one_speed_unit():
    from liquidrotor.cli.common import Units
    from liquidrotor.cli.runup_commands import runup_figures

    p = lr.presets.paper()
    u = Units(p)
    ds = constant_speed_run(t_end=2.0, fs=1024.0)
    ds.attrs.update(rotor_C=p.C, rotor_g=p.g)
    figures = {}
    runup_figures({"empty": ds}, SimpleNamespace(figure=lambda f, n: figures.update({n: f})),
                  u.figures)  # fmt: skip
    assert {"envelopes", "centreline", "full_spectrum_empty", "waterfall_empty"} <= set(figures)
    speed_labels = [a.get_xlabel() for f in figures.values() for a in f.axes
                    if "speed" in a.get_xlabel() or "frequency" in a.get_xlabel()]
    assert speed_labels and all("[Hz]" in s for s in speed_labels)
    assert u.scales.speed_unit == "omega_bar"  # plain numbers in options are still omega_bar
    assert Units(p, "omega_bar").figures.speed_unit == "omega_bar"  # the option decides
