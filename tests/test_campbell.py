"""Campbell diagram against the Laval rotor's closed form; the margin changes sign at the onset."""

import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.plots import save_figure

ZETA = 0.05


def laval(zeta=ZETA):
    """The empty default rotor on rigid supports with disk damping ratio zeta."""
    p = lr.presets.paper().variant("empty")
    return p.replace(bearing=lr.RigidBearing(), d_a=2 * zeta * math.sqrt(p.k_D * p.m_D))


def test_laval_rotor_on_rigid_supports_against_its_closed_form():
    p = laval()
    cd = lr.campbell(p, np.linspace(0.5, 12.0, 7))
    # independent: m x'' + d x' + k x = 0 in both directions, omega_d = omega_n sqrt(1 - zeta^2)
    w_n = math.sqrt(p.k_D / p.m_D) * math.sqrt(p.C / p.g)
    w_d = w_n * math.sqrt(1 - ZETA**2)
    assert np.all(cd.n_modes == 2)
    np.testing.assert_allclose(cd.frequency, w_d, rtol=1e-10)
    np.testing.assert_allclose(cd.log_dec, 2 * math.pi * ZETA / math.sqrt(1 - ZETA**2), rtol=1e-9)
    np.testing.assert_allclose(cd.damping_ratio, ZETA, rtol=1e-9)
    # no gyroscopic terms: a forward and a backward mode of equal frequency at every speed
    assert all(sorted(row) == ["backward", "forward"] for row in cd.whirl)
    np.testing.assert_allclose(cd.forward, np.tile([0.0, 1.0], (7, 1)), atol=1e-9)
    assert cd.status == "completed"


def test_least_damped_log_dec_changes_sign_at_the_balanced_onset():
    p = lr.presets.paper().variant("empty")
    onset = lr.balanced_stability(p, 1.0, 5.0, n=12).omega
    below = lr.stability_margin(p, onset * (1 - 2e-3))
    above = lr.stability_margin(p, onset * (1 + 2e-3))
    assert below.stable and 0 < below.log_dec < 0.01
    assert not above.stable and -0.01 < above.log_dec < 0
    # oil whirl: a forward mode at half the speed
    assert above.whirl == "forward"
    assert above.frequency / above.omega_bar == pytest.approx(0.5, abs=0.01)
    cd = lr.campbell(p, [onset * 0.9, onset * 1.1])
    assert cd.max_growth[0] < 0 < cd.max_growth[1] and cd.status == "unstable"


def test_threshold_is_an_option_and_the_message_says_so():
    p = lr.presets.paper().variant("empty")
    m = lr.stability_margin(p, 2.0, threshold=0.1)
    assert m.stable and m.meets_threshold and "not a statement of compliance" in m.message
    strict = lr.stability_margin(p, 2.0, threshold=10.0)
    assert strict.stable and not strict.meets_threshold
    with pytest.raises(lr.ParameterError, match="threshold"):
        lr.stability_margin(p, 2.0, threshold=float("nan"))
    with pytest.raises(lr.ParameterError, match="> 0"):
        lr.campbell(p, [0.0, 1.0])


def test_campbell_file_and_figure(tmp_path):
    p = lr.presets.paper()
    cd = lr.campbell(p, lr.Q_(np.linspace(200.0, 800.0, 6), "Hz"))
    ds = cd.to_dataset()
    np.testing.assert_allclose(ds["f_D"].values, np.linspace(200.0, 800.0, 6), rtol=1e-12)
    assert ds["log_dec"].attrs["units"] == "1" and "overdamped" in ds.attrs["nan_meaning"]
    assert int(ds["n_modes"].min()) >= 4  # disk, ring modes of the filled rotor
    lr.io.write_netcdf(ds, tmp_path / "c.nc")
    for fmt in ("png", "svg"):
        save_figure(cd.plot(units="SI", speed=3.0, threshold=0.1), tmp_path / f"c.{fmt}")
        assert (tmp_path / f"c.{fmt}").stat().st_size > 10_000


def _rings(ax):
    """Offsets of the hollow black rings that mark unstable modes (no face colour)."""
    rings = [c for c in ax.collections if len(c.get_facecolor()) == 0]
    return np.concatenate([c.get_offsets() for c in rings]) if rings else np.empty((0, 2))


def test_campbell_figure_draws_the_speed_lines_and_rings_the_unstable_modes():
    """A tiny scan of the empty rotor (100..800 Hz, oil whirl from ~470 Hz). Independent of the
    Campbell code: the unstable modes are the eigenvalues of lr.linear_eigenvalues (compiled
    Jacobian) with Re > 0, Im > 0, drawn at Im / (2 pi sqrt(C/g)) Hz and, in the lower panel,
    at the log decrement -2 pi Re / Im."""
    p = lr.presets.paper().variant("empty")
    hz = np.linspace(100.0, 800.0, 8)
    cd = lr.campbell(p, lr.Q_(hz, "Hz"))
    fig = cd.plot(units="SI")
    top, low = fig.axes[0], fig.axes[1]
    t_scale = math.sqrt(p.C / p.g)
    want_f, want_ld = [], []
    for f in hz:
        lam = lr.linear_eigenvalues(p, 2 * math.pi * f * t_scale)
        for x in lam[(lam.real > 0) & (lam.imag > 0)]:
            want_f.append((f, x.imag / (2 * math.pi * t_scale)))
            want_ld.append((f, -2 * math.pi * x.real / x.imag))
    assert 0 < len(want_f) < len(hz)  # stable at the low end, oil whirl at the high end
    for ax, want in ((top, want_f), (low, want_ld)):
        got = _rings(ax)
        assert len(got) == len(want)
        np.testing.assert_allclose(got[np.lexsort(got.T[::-1])], sorted(want), rtol=1e-6)
    # oil whirl: the ringed modes are forward whirl (triangles up) near half the speed
    fwd = np.concatenate([c.get_offsets() for c in top.collections
                          if c.get_paths() and len(c.get_facecolor())
                          and np.allclose(c.get_paths()[0].vertices,
                                          _marker_path("^").vertices)])  # fmt: skip
    for f, w in want_f:
        assert np.min(np.hypot(*(fwd - [f, w]).T)) < 1e-6 * w
        assert 0.45 < w / f < 0.5
    # the 1x and 0.5x speed lines over the scan, with their labels
    dotted = [ln for ln in top.lines if ln.get_linestyle() == ":"]
    slopes = sorted(float(np.mean(ln.get_ydata() / ln.get_xdata())) for ln in dotted)
    assert slopes == pytest.approx([0.5, 1.0], rel=1e-12)
    for ln in dotted:
        np.testing.assert_allclose(ln.get_xdata(), hz, rtol=1e-12)
    assert sorted(t.get_text() for t in top.texts) == ["0.5x", "1x"]
    legend = [t.get_text() for t in top.get_legend().get_texts()]
    assert "unstable (log dec < 0)" in legend and "speed lines (1x, 0.5x)" in legend
    assert "forward whirl" in legend and "backward whirl" in legend
    assert top.get_title() == "Campbell diagram (short bearing)"
    # on rigid supports the Laval rotor is stable everywhere: nothing is ringed
    stable = lr.campbell(laval(), np.linspace(0.5, 12.0, 8)).plot()
    assert len(_rings(stable.axes[0])) == 0 == len(_rings(stable.axes[1]))
    legend = [t.get_text() for t in stable.axes[0].get_legend().get_texts()]
    assert "unstable (log dec < 0)" not in legend  # no key for what is not drawn


def _marker_path(marker):
    from matplotlib.markers import MarkerStyle

    m = MarkerStyle(marker)
    return m.get_path().transformed(m.get_transform())
