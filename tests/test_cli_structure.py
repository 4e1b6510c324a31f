"""General rotor files on the command line, and the film stations of the TOML form.

* ``modes`` on the shipped Example 5.9.1 of Friswell, Penny, Garvey and Lees, *Dynamics of
  Rotating Machines* (2010): the printed lateral natural frequencies at 4000 rpm.
* ``equilibrium`` on the same rotor on two short journal bearings: the station loads add up
  to the weight of shaft and disks computed here from their geometry (rho pi/4 d^2 L).
* ``[[film]]`` tables and ``gravity`` read back exactly; bad keys, unknown nodes and paper-only
  commands refused with one ``error:`` line and exit code 2.
"""

import math
import re

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor.cli import app
from liquidrotor.structure.toml_form import structure_from_dict, structure_to_dict

runner = CliRunner()
FRISWELL = "example:friswell"
JOURNAL = "example:friswell-journal"
FILM = {"R": "50 mm", "B": "30 mm", "C": "0.1 mm", "eta": "0.1 Pa*s"}


def run(*args):
    return runner.invoke(app, [str(a) for a in args])


def one_error_line(res) -> str:
    assert res.exit_code == 2, res.output
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    assert "Traceback" not in res.output
    return lines[0]


def _rotor(tmp_path, extra: str) -> str:
    text = ('[nodes]\na = 0.0\nb = "0.5 m"\n\n[[shaft]]\nleft = "a"\nright = "b"\n'
            'd_out = "100 mm"\n' + extra)
    f = tmp_path / "rotor.toml"
    f.write_text(text)
    return f


# ------------------------------------------------------------------ the TOML form
def test_film_tables_and_gravity_read_back_exactly(tmp_path):
    d = {"nodes": {"a": 0.0, "b": "0.5 m"}, "gravity": "along",
         "shaft": [{"left": "a", "right": "b", "d_out": "100 mm"}],
         "film": [{"node": "a", **FILM},
                  {"node": "b", "model": "finite-reynolds", "tag": "right", **FILM}]}
    s = structure_from_dict(d)
    assert s.gravity == "along" and s.films[0].C == pytest.approx(1e-4, rel=1e-15)
    assert s.films[0].eta == pytest.approx(0.1) and s.films[1].model.cavitation == "reynolds"
    lr.save_rotor(s, tmp_path / "r.toml")
    back = lr.load_rotor(tmp_path / "r.toml")
    assert back.films == s.films and back.gravity == "along"
    assert structure_to_dict(back) == structure_to_dict(s)


@pytest.mark.parametrize(("extra", "words"), [
    ('[[film]]\nnode = "a"\nR = 0.05\nB = 0.03\nC = 1e-4\netta = 0.1\n',
     ["film[0]", "unknown key 'etta'", "did you mean 'eta'"]),
    ('[[film]]\nnode = "q"\nR = 0.05\nB = 0.03\nC = 1e-4\neta = 0.1\n',
     ["film[0]", "unknown node 'q'"]),
    ('[[film]]\nnode = "a"\nmodel = "shrot"\nR = 0.05\nB = 0.03\nC = 1e-4\neta = 0.1\n',
     ["film[0].model", "did you mean 'short'"]),
])
def test_bad_film_tables_are_one_line_errors(tmp_path, extra, words):
    line = one_error_line(run("modes", _rotor(tmp_path, extra), "--out", tmp_path / "o"))
    for w in words:
        assert w in line
    assert not (tmp_path / "o").exists()


def test_bad_gravity_names_the_closest(tmp_path):
    f = tmp_path / "r.toml"
    f.write_text('gravity = "alnog"\n' + _rotor(tmp_path, "").read_text()
                 + '[[bearing]]\nnode = "a"\nkxx = 1e6\n')
    assert "did you mean 'along'" in one_error_line(run("draw", f, "--out", tmp_path / "o"))


# ------------------------------------------------------------------ the commands
def test_modes_of_friswell_5_9_1_to_the_printed_digits(tmp_path):
    res = run("modes", FRISWELL, "--speed", "4000rpm", "--speed-unit", "rad/s", "--modes", "5",
              "--plot", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    rows = re.findall(r"│ (\d) +│ ([\d.]+) +│ (\S+) +│ (\S+) +│ (\w+)", res.stdout)
    got = [float(r[1]) for r in rows]
    np.testing.assert_allclose(got, [85.39, 87.80, 251.78, 294.71, 600.18], atol=0.01)
    assert [r[4] for r in rows[:4]] == ["backward", "forward", "backward", "forward"]
    with xr.open_dataset(tmp_path / "modes.nc") as ds:
        assert ds.sizes["mode"] == 5
    assert (tmp_path / "mode_shapes.png").stat().st_size > 10_000


def test_modes_in_hz_by_default_and_of_a_ross_file(tmp_path):
    res = run("modes", FRISWELL, "--modes", "2", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    assert "frequency [Hz]" in res.stdout and f"{86.66 / (2 * math.pi):.4f}"[:5] in res.stdout
    ross = "tests/data/ross_compressor_example.toml"
    res = run("modes", ross, "--speed", "0", "--modes", "2", "--out", tmp_path / "ross")
    assert res.exit_code == 0, res.output


def test_equilibrium_loads_add_up_to_the_weight(tmp_path):
    res = run("equilibrium", JOURNAL, "--speed", "1500rpm", "--out", tmp_path)
    assert res.exit_code == 0, res.output
    rho, g = 7810.0, 9.80665
    shaft = rho * math.pi / 4 * 0.05**2 * 1.5
    disks = sum(rho * math.pi / 4 * (d**2 - 0.05**2) * 0.07 for d in (0.28, 0.35))
    with xr.open_dataset(tmp_path / "equilibrium.nc") as ds:
        assert float(ds["load"].sum()) == pytest.approx((shaft + disks) * g, rel=1e-9)
        assert list(ds["station"].values) == ["film@n0", "film@n6"]
    assert "film@n0" in res.stdout and (tmp_path / "equilibrium.png").exists()


def test_draw_campbell_unbalance_coefficients_stability(tmp_path):
    for args, files in [
        (("draw", JOURNAL), ["rotor.png"]),
        (("campbell", FRISWELL, "--speed-max", "4000rpm", "--n", "4", "--at", "4000rpm"),
         ["campbell.nc", "campbell.png"]),
        (("unbalance", FRISWELL, "--imbalance", "n2:1e-4", "--speed-max", "3000rpm", "--n",
          "6"), ["unbalance.nc", "unbalance.png"]),
        (("coefficients", JOURNAL, "--speed-min", "1000rpm", "--speed-max", "2000rpm", "--n",
          "2"), ["coefficients.nc", "coefficients.csv"]),
        (("stability", JOURNAL, "--speed-min", "1000rpm", "--speed-max", "3000rpm", "--n", "2"),
         ["stability.nc", "stability.png"]),
    ]:  # fmt: skip
        out = tmp_path / args[0]
        res = run(*args, "--out", out)
        assert res.exit_code == 0, (args, res.output)
        for f in files:
            assert (out / f).stat().st_size > 0, (args, f)
    assert "onset of instability at" in res.stdout and "rpm" in res.stdout
    with xr.open_dataset(tmp_path / "stability" / "stability.nc") as ds:
        assert 1000 < ds.attrs["onset_speed"] * 30 / math.pi < 3000


def test_runup_of_a_general_rotor(tmp_path):
    res = run("runup", JOURNAL, "--t-end", "0.05", "--f0", "25", "--rate", "0", "--fs-out",
              "2000", "--out", tmp_path)  # fmt: skip
    assert res.exit_code == 0, res.output
    with xr.open_dataset(tmp_path / "runup_structure.nc") as ds:
        assert ds.attrs["status"] == "completed" and ds.sizes["station"] == 2
    assert (tmp_path / "orbit_film_n0.png").exists()


@pytest.mark.parametrize("command", ["linear", "reproduce"])
def test_paper_only_commands_refuse_a_general_rotor(tmp_path, command):
    line = one_error_line(run(command, FRISWELL, "--out", tmp_path / "o"))
    assert "cannot take a general rotor yet" in line and command in line


def test_paper_options_refused_on_a_general_rotor(tmp_path):
    line = one_error_line(run("campbell", FRISWELL, "--variant", "empty", "--speed-max",
                              "10Hz", "--out", tmp_path))  # fmt: skip
    assert "--variant applies to the paper's rotor only" in line
    line = one_error_line(run("modes", FRISWELL, "--speed-unit", "omega_bar"))
    assert "no single clearance" in line
    assert "unknown example rotor" in one_error_line(run("modes", "example:frisw"))

