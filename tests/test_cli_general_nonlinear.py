"""``bifurcation``, ``ns-curve``, ``hysteresis`` and ``liquid`` on general rotor files.

The evidence is independent of the commands: the balanced rotor's Hopf onset from its
eigenvalues (``balanced_stability``), the onset of the liquid's instability from the
eigenvalues of the filled rotor, and the speed ranges typed.
"""


import numpy as np
import pytest
import xarray as xr

import liquidrotor as lr
from test_cli_structure import one_error_line, run

JOURNAL = "example:friswell-journal"
FILM = 'R = "50 mm"\nB = "30 mm"\nC = "0.1 mm"\neta = "0.1 Pa*s"\n'
#: A rigid 0.5 m shaft (d 100 mm) with a 5 kg disk (imbalance 1e-5 kg m) and a 5 kg mass at
#: its ends, on two of Friswell's short journal bearings: its oil-whirl onset is near 137 Hz.
ROTOR = ('[nodes]\na = 0.0\nb = "0.5 m"\n\n[[shaft]]\nleft = "a"\nright = "b"\n'
         'd_out = "100 mm"\n\n[[disk]]\nnode = "a"\nm = 5.0\nId = 0.01\nIp = 0.02\n'
         'imbalance = 1e-5\n\n[[point_mass]]\nnode = "b"\nm = 5.0\n\n'
         f'[[film]]\nnode = "a"\n{FILM}\n[[film]]\nnode = "b"\n{FILM}')  # fmt: skip


@pytest.fixture(scope="module")
def rotor_file(tmp_path_factory):
    f = tmp_path_factory.mktemp("rotor") / "rotor.toml"
    f.write_text(ROTOR)
    return f


@pytest.fixture(scope="module")
def onset_hz(rotor_file):
    st = lr.balanced_stability(lr.load_rotor(rotor_file), lr.Q_(60, "Hz"), lr.Q_(250, "Hz"))
    assert st.status == "onset"
    return st.onset_hz


def test_bifurcation_of_a_general_rotor_finds_the_whirl_near_the_onset(rotor_file, onset_hz,
                                                                       tmp_path):  # fmt: skip
    """The forced orbit loses stability where the balanced rotor's whirl sets in: the oil whirl
    at half the speed makes its multiplier -1 (PD points) within 1 % of the Hopf onset."""
    res = run("bifurcation", rotor_file, "--speed-min", "7200rpm", "--speed-max", "160",
              "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    assert "speed [rpm]" in res.output  # shown in the unit typed first
    with xr.open_dataset(tmp_path / "branch_structure.nc") as ds:
        assert ds["f"].min() == pytest.approx(120.0) and ds["f"].max() == pytest.approx(160.0)
        kinds = list(ds["bif_kind"].values)
        f_pd = ds["bif_f"].values[[k == "PD" for k in kinds]]
        assert ds.sizes["station"] == 2 and ds.sizes["disk"] == 1
    assert f_pd.size >= 1
    np.testing.assert_allclose(f_pd, onset_hz, rtol=0.01)
    assert (tmp_path / "branches.png").exists()


def test_ns_curve_of_a_general_rotor_in_a_film_clearance(rotor_file, tmp_path):
    res = run("ns-curve", rotor_file, "--kind", "PD", "--param", "film.0.C", "--factor", "1.2",
              "--speed-min", "120", "--speed-max", "160", "--max-points", "3", "--out",
              tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    with xr.open_dataset(tmp_path / "curve_structure.nc") as ds:
        assert ds.attrs["parameter"] == "film.0.C" and ds.attrs["parameter_units"] == "m"
        c = ds["film.0.C"].values
        assert 1e-4 / 1.2 <= c.min() < 1e-4 < c.max() <= 1.2e-4  # both ways from the file's C
        assert np.all((ds["f"].values > 120.0) & (ds["f"].values < 160.0))
    assert (tmp_path / "curves.png").exists()


def test_general_rotor_options_are_one_line_errors(rotor_file, tmp_path):
    o = tmp_path / "o"
    assert "--speed-min: give the speed range" in one_error_line(
        run("bifurcation", rotor_file, "--speed-max", "160", "--out", o))
    assert "--variant applies to the paper's rotor only" in one_error_line(
        run("bifurcation", rotor_file, "-v", "empty", "--speed-min", "1", "--speed-max", "2",
            "--out", o))  # fmt: skip
    assert "--param: name the element parameter" in one_error_line(
        run("ns-curve", rotor_file, "--speed-min", "120", "--speed-max", "160", "--out", o))
    line = one_error_line(run("ns-curve", rotor_file, "--param", "film.0.CC", "--speed-min",
                              "120", "--speed-max", "160", "--out", o))  # fmt: skip
    assert "film.0.CC" in line
    assert "--param names an element of a general rotor" in one_error_line(
        run("ns-curve", "--param", "film.0.C", "--out", o))
    assert "no liquid" in one_error_line(
        run("liquid", rotor_file, "--f-min", "10", "--f-max", "20", "--out", o))
    assert not o.exists()


def test_hysteresis_of_a_general_rotor(tmp_path):
    """Friswell's rotor on two short journal bearings, run up and down well below its oil-whirl
    onset (1500-3000 rpm, ``balanced_stability``): no jump at any station or disk, a file with
    one jump speed per station and disk, and the figure."""
    res = run("hysteresis", JOURNAL, "--f-min", "1200rpm", "--f-max", "22", "--rate", "10",
              "--hold", "0.1", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    assert "film@n0" in res.output and "no jump" in res.output
    with xr.open_dataset(tmp_path / "hysteresis_structure.nc") as ds:
        assert ds.sizes["station"] == 2 and ds.sizes["disk"] == 2
        assert np.isnan(ds["station_jump_up"].values).all()
        assert float(ds["rev_f"].min()) == pytest.approx(20.0, abs=0.5)
        assert ds.attrs["hysteresis_status"] == "completed"
    assert (tmp_path / "hysteresis.png").exists()
    assert "--f-max: give the speed range" in one_error_line(
        run("hysteresis", JOURNAL, "--f-min", "20", "--out", tmp_path / "o"))
    assert "--variant applies to the paper's rotor only" in one_error_line(
        run("hysteresis", JOURNAL, "-v", "empty", "--f-min", "20", "--f-max", "21",
            "--out", tmp_path / "o"))  # fmt: skip


def test_liquid_of_a_general_rotor_scans_its_fillings(tmp_path):
    """The centrifuge bowl's water ([[liquid]] of the example file): the command's band is the
    scan of the same rotor through the API, over the range typed (rpm converted); a bad
    option is refused by name, also --model for the paper's liquid."""
    res = run("liquid", "example:centrifuge", "--f-min", "1000rpm", "--f-max", "6000rpm",
              "--n", "6", "--model", "inviscid", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    s = lr.load_rotor(lr.presets.example_toml("centrifuge"))
    api = lr.continuum_stability(s, None, 1000 / 60, 100.0, 6, min_growth=1e-3,
                                 gravity=s.gravity, model="inviscid")  # fmt: skip
    with xr.open_dataset(tmp_path / "continuum.nc") as ds:
        np.testing.assert_allclose(ds["speed"].values, np.linspace(1000 / 60, 100.0, 6))
    assert api.bands and f"{api.bands[0][0]:.1f}-{api.bands[0][1]:.1f}" in res.output
    assert (tmp_path / "stability_continuum.png").exists()
    assert "--factor applies to the paper's rotor only" in one_error_line(
        run("liquid", "example:centrifuge", "--factor", "1", "--f-min", "10", "--f-max", "20",
            "--out", tmp_path / "o"))  # fmt: skip
    fill = tmp_path / "fill.toml"
    fill.write_text("[liquid]\nradius = 0.05\n")
    assert "--model applies to a general rotor" in one_error_line(
        run("liquid", fill, "--model", "viscous", "--out", tmp_path / "o"))


def test_a_general_rotor_file_with_a_typo_is_reported_as_a_rotor_file(tmp_path):
    """``liquid`` reads a file without a ``[liquid]`` table as a rotor: a misspelt element key
    is named as such (before: the rotor's error was swallowed and the file was read as a
    liquid file, whose message named keys the user never wrote)."""
    bad = tmp_path / "bad.toml"
    bad.write_text(ROTOR.replace('left = "a"', 'lef = "a"'))
    line = one_error_line(run("liquid", bad, "--f-min", "10", "--f-max", "20"))
    assert "shaft[0]" in line and "lef" in line and "liquid_dimensionless" not in line
