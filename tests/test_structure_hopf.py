"""The balanced Hopf onset of general rotors (analyses.structure_stability).

References, each computed here independently of the Hopf point's augmented Newton system:

* Friswell, Penny, Garvey and Lees, *Dynamics of Rotating Machines* (2010): the shaft of
  Example 5.9.1 (six Timoshenko elements, steel Ø50 mm x 1.5 m, disks Ø280 and Ø350 mm x
  70 mm at 0.5 and 1.0 m) on two of their short journal bearings (D 100 mm, L 30 mm, radial
  clearance 0.1 mm, 0.1 Pa s), each carrying its share of the weight. The onset against the
  speed where the least damped mode's log dec changes sign: Brent's root of
  ``stability_margin`` and a cubic through the Campbell diagram's log decs on a grid of
  speeds. A run-up through the onset against the whirl at half the speed, from an FFT of the
  journal motion written here.
* A vertical rotor: centred journals, whose films have cross-coupling k = pi/2 s Omega / C and
  damping c = pi s / C and no direct stiffness, so the tangential film force on a forward
  circular whirl at nu is proportional to Omega / 2 - nu: unstable from the lowest speed at
  about half the speed.
* The paper's rotor through the general model against the paper-specific path
  (``balanced_stability`` of the Laval rotor and ``analyses.hopf``): the onset, the
  criticality and the whirl orbit the normal form predicts (independent of how the critical
  eigenvector is normalised).
"""

import math

import numpy as np
import pytest
import scipy.interpolate

import liquidrotor as lr
from liquidrotor.analyses.structure_stability import structure_balanced_stability
from liquidrotor.errors import ParameterError
from liquidrotor.model.paper_structure import structure_of
from liquidrotor.structure import (
    STEEL,
    BearingElement,
    Disk,
    FilmBearingStation,
    Imbalance,
    ShaftElement,
    Structure,
    campbell,
    stability_margin,
)

SHORT = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
RANGE = (lr.Q_(500, "rpm"), lr.Q_(8000, "rpm"))


def friswell_on_short_bearings() -> Structure:
    """Example 5.9.1's shaft and disks on Friswell's short bearings at both ends."""
    nodes = {f"n{i}": 1.5 * i / 6 for i in range(7)}
    shaft = [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(6)]
    disks = [Disk.from_geometry("n2", STEEL, 0.07, 0.05, 0.28),
             Disk.from_geometry("n4", STEEL, 0.07, 0.05, 0.35)]  # fmt: skip
    return Structure(nodes, shaft, disks, films=[FilmBearingStation("n0", **SHORT),
                                                 FilmBearingStation("n6", **SHORT)])  # fmt: skip


@pytest.fixture(scope="module")
def friswell():
    s = friswell_on_short_bearings()
    return s, lr.balanced_stability(s, *RANGE, n=16)


def test_friswell_onset_equals_the_log_dec_sign_change(friswell):
    s, st = friswell
    assert st.status == "onset", st.message
    # Brent's root of the least log dec (stability_margin), on a grid of its own
    sm = stability_margin(s, lr.Q_(np.linspace(500, 8000, 11), "rpm"))
    assert sm.status == "onset"
    assert st.onset == pytest.approx(sm.onset, rel=1e-4)
    # the Campbell diagram's least log dec on a 25 rpm grid, a cubic through the four
    # speeds around its sign change
    rpm = np.arange(1900.0, 2250.0, 25.0)
    cd = campbell(s, lr.Q_(rpm, "rpm"), n_modes=6)
    least = np.nanmin(cd.log_dec, axis=1)
    i = int(np.flatnonzero((least[:-1] > 0) & (least[1:] <= 0))[0])
    k = slice(i - 1, i + 3)
    cubic = scipy.interpolate.CubicSpline(rpm[k], least[k])
    root = [r for r in cubic.roots(extrapolate=False) if rpm[i] <= r <= rpm[i + 1]]
    assert len(root) == 1
    assert st.onset * 30 / math.pi == pytest.approx(root[0], rel=1e-4)
    # in Hz and rpm, and oil whirl in words
    assert st.onset_hz == pytest.approx(st.onset / (2 * math.pi))
    assert st.onset_rpm == pytest.approx(60.0 * st.onset_hz)
    assert st.onset_speed.to("rpm").magnitude == pytest.approx(st.onset_rpm)
    assert 0.4 <= st.whirl_ratio <= 0.55 and "oil whirl" in st.message
    assert st.whirl_frequency == pytest.approx(st.whirl_ratio * st.onset_hz)
    assert st.whirl == "forward" and st.station in ("film@n0", "film@n6")
    # the Hopf point: the pair on the imaginary axis, crossing to the right
    h = st.hopf
    assert h.residual < 1e-10 and h.alpha_prime > 0.0
    assert h.criticality in ("supercritical", "subcritical") and h.criticality in st.message
    assert abs(h.normal_form.coefficient) > 10 * h.normal_form.error
    ds = st.to_dataset()
    assert ds.attrs["onset_speed_hz"] == pytest.approx(st.onset_hz)
    assert ds["eps"].dims == ("speed", "station") and ds["eps"].sizes["speed"] == 16
    assert len(st.plot().axes) == 2


def _subsynchronous_ratio(ds, station, t0, t1):
    """The dominant frequency of a journal's x motion between 0.1x and 0.9x over the speed."""
    t = ds.t.values
    m = (t >= t0) & (t <= t1)
    x, tm = ds["x"].sel(station=station).values[m], t[m]
    x = x - np.polyval(np.polyfit(tm, x, 2), tm)  # the equilibrium drifts with the speed
    sp = np.abs(np.fft.rfft(x * np.hanning(x.size)))
    fr = np.fft.rfftfreq(x.size, t[1] - t[0])
    f_run = float(ds["f"].values[m].mean())
    band = (fr > 0.1 * f_run) & (fr < 0.9 * f_run)
    k = int(np.argmax(np.where(band, sp, 0.0)))
    sync = sp[int(np.argmin(np.abs(fr - f_run)))]
    return fr[k] / f_run, sp[k], sync, float(np.median(sp[band]))


def test_runup_through_the_friswell_onset_whirls_at_half_the_speed(friswell):
    s, st = friswell
    f_on, t_end = st.onset_hz, 1.0
    f0, f1 = 0.98 * f_on, 1.1 * f_on
    ds = lr.runup(s, t_end=t_end, f0=f0, rate=(f1 - f0) / t_end, fs_out=512.0,
                  imbalances=[Imbalance("n4", 1e-5)])  # fmt: skip
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    t_on = (f_on - f0) / ((f1 - f0) / t_end)
    for station in ("film@n0", "film@n6"):
        ratio, peak, sync, floor = _subsynchronous_ratio(ds, station, t_on, t_end)
        assert 0.4 < ratio < 0.55, (station, ratio)
        assert peak > 10 * floor and peak > sync  # a line, above the imbalance response


def test_vertical_rotor_whirls_at_half_the_speed_from_the_lowest_speed():
    s = friswell_on_short_bearings()
    st = structure_balanced_stability(s, *RANGE, n=6, gravity="along")
    assert st.status == "unstable_at_start" and st.onset is None
    assert np.all(st.eps == 0.0)  # the bearings are unloaded
    assert np.all(st.growth > 0.0)
    assert st.whirl_ratio == pytest.approx(0.5, abs=0.05)
    for words in ("unstable from the lowest speed", "oil whirl at 0.50x", "unloaded"):
        assert words in st.message, st.message
    assert st.to_dataset().attrs["status"] == "unstable_at_start"


@pytest.mark.parametrize("variant", ["empty", None])
def test_paper_rotor_through_the_structure(variant):
    r = lr.presets.paper() if variant is None else lr.presets.paper().variant(variant)
    T = r.time_scale
    ref = lr.balanced_stability(r, 0.5, 10.0)
    st = structure_balanced_stability(structure_of(r), 0.5 / T, 10.0 / T, n=40, g=r.g)
    assert st.status == ref.status == "onset"
    assert st.onset * T == pytest.approx(ref.omega, rel=1e-6)
    assert st.whirl_ratio == pytest.approx(ref.whirl_ratio, rel=1e-6)
    # l1: the same criticality, and the same journal orbit predicted below the onset
    h, hr = st.hopf, ref.hopf
    assert h.criticality == hr.criticality
    wb = 0.999 * ref.omega
    y = hr.amplitude(wb)
    want = 2.0 * y * r.C * np.abs(hr.q[:2])
    np.testing.assert_allclose(h.journal_amplitude(wb / T)[0], want, rtol=1e-4)


def test_bad_input_names_the_parameter():
    s = friswell_on_short_bearings()
    with pytest.raises(ParameterError, match=r"omega_max .* must be > omega_min"):
        lr.balanced_stability(s, lr.Q_(3000, "rpm"), lr.Q_(3000, "rpm"))
    with pytest.raises(ParameterError, match=r"omega_max .* must be > omega_min"):
        lr.balanced_stability(s, 400.0, 100.0)
    with pytest.raises(ParameterError, match="omega_min must be one speed > 0"):
        lr.balanced_stability(s, -10.0, 100.0)
    with pytest.raises(ParameterError, match="omega_max must be one speed > 0"):
        lr.balanced_stability(s, lr.Q_(500, "rpm"), lr.Q_(-800, "rpm"))
    linear = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
                       bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)])
    with pytest.raises(ParameterError, match=r"no film station \(films\)"):
        lr.balanced_stability(linear, 10.0, 100.0)
    with pytest.raises(ParameterError, match="gravity"):
        structure_balanced_stability(s, 10.0, 100.0, gravity="sideways")
    with pytest.raises(ParameterError, match="n "):
        structure_balanced_stability(s, 10.0, 100.0, n=1)
