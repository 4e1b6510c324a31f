"""Sweeps of a general rotor over element paths: trend against direct calls, resume, checks."""

import math

import numpy as np
import pytest
import xarray as xr

import liquidrotor as lr
from liquidrotor.errors import ParameterError
from liquidrotor.structure import (
    BearingElement,
    Disk,
    FilmBearingStation,
    PointMass,
    ShaftElement,
    Structure,
    modes,
    stability_margin,
)
from liquidrotor.studies.sweeps import (
    SweepSpec,
    _local_cluster,
    evaluate_point,
    load_spec,
    sweep,
)

FILM = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
OPTIONS = {"f_min": 20.0, "f_max": 300.0, "n": 8}
CLEARANCES = [8e-5, 1e-4, 1.2e-4, 1.4e-4]


def _two_film_rotor(c_a: float = 1e-4) -> Structure:
    """A short rigid shaft with 5 kg at each end on Friswell's short bearings (A's clearance)."""
    return Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.1)],
                     point_masses=[PointMass("A", 5.0), PointMass("B", 5.0)],
                     films=[FilmBearingStation("A", **{**FILM, "C": c_a}),
                            FilmBearingStation("B", **FILM)])  # fmt: skip


def _onset_hz(c_a: float) -> float:
    """The onset by a direct call on a rotor built with that clearance (no paths, no sweep)."""
    speeds = 2 * math.pi * np.linspace(OPTIONS["f_min"], OPTIONS["f_max"], OPTIONS["n"])
    sm = stability_margin(_two_film_rotor(c_a), speeds)
    assert sm.status == "onset", sm.message
    return sm.onset / (2 * math.pi)


@pytest.fixture(scope="module")
def cluster():
    with _local_cluster(2) as c:  # the library's own cluster: no dashboard on a fixed port
        yield c


def _spec(store, rotor=None, **kw) -> SweepSpec:
    args = dict(analysis="onset", parameters={"film.0.C": [f"{c * 1e6:g} um" for c in CLEARANCES]},
                rotor=_two_film_rotor() if rotor is None else rotor, store=str(store),
                options=OPTIONS) | kw  # fmt: skip
    return SweepSpec(**args)


def test_a_clearance_sweep_follows_direct_stability_margins_and_its_trend(tmp_path, cluster):
    spec = _spec(tmp_path / "c.zarr")
    assert spec.parameters == {"film.0.C": pytest.approx(CLEARANCES, rel=1e-12)}
    ds = sweep(spec, scheduler=cluster.scheduler_address)
    assert ds["onset_hz"].dims == ("variant", "film.0.C")
    assert ds["onset_hz"].attrs["units"] == "Hz"
    assert (ds["status"] == 1).all(), ds["error"].values
    onset = ds["onset_hz"].sel(variant="structure").values
    for i in (0, 3):  # two points against calls written here
        assert onset[i] == pytest.approx(_onset_hz(CLEARANCES[i]), rel=1e-8)
    assert np.all(np.diff(onset) < 0.0)  # a larger clearance of one bearing: an earlier onset
    # a short-bearing rotor whirls at half the speed at its onset
    np.testing.assert_allclose(ds["whirl_ratio"].values, 0.5, atol=0.01)
    assert (ds["min_log_dec"] < 0).all()


def test_an_interrupted_sweep_resumes_to_the_same_store(tmp_path, cluster):
    whole = sweep(_spec(tmp_path / "whole.zarr"), scheduler=cluster.scheduler_address)
    spec = _spec(tmp_path / "cut.zarr")
    total = len(CLEARANCES)

    def stop(done, failed, n, computed):
        if 1 <= computed < total:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        sweep(spec, scheduler=cluster.scheduler_address, progress=stop)
    import zarr

    done = int((np.asarray(zarr.open_group(spec.store, mode="r")["status"][...]) == 1).sum())
    assert 1 <= done < total
    ds = sweep(spec, scheduler=cluster.scheduler_address, resume=True)
    assert ds.attrs["computed_this_run"] == total - done
    for name in ("onset_hz", "whirl_ratio", "min_log_dec", "status"):
        xr.testing.assert_equal(ds[name], whole[name])
    # the fingerprint holds the structure: another rotor in the same store is refused
    other = _two_film_rotor()
    other = lr.structure.replace(other, {"film.1.eta": 0.2})
    with pytest.raises(ParameterError, match=r"made with a different spec \(rotor differ"):
        sweep(_spec(tmp_path / "cut.zarr", rotor=other), scheduler=cluster.scheduler_address,
              resume=True)  # fmt: skip


def test_a_structure_file_with_dotted_paths_and_units(tmp_path):
    rotor = tmp_path / "rotor.toml"
    rotor.write_text(
        '[nodes]\nA = 0.0\nbowl = "250 mm"\nB = 0.5\n'
        '[[shaft]]\nleft = "A"\nright = "bowl"\nd_out = "50 mm"\n'
        '[[shaft]]\nleft = "bowl"\nright = "B"\nd_out = "50 mm"\n'
        '[[disk]]\nnode = "bowl"\nm = 20.0\nId = 0.1\nIp = 0.2\n'
        '[[bearing]]\nnode = "A"\nkxx = "1 MN/m"\n[[bearing]]\nnode = "B"\nkxx = "1 MN/m"\n'
    )
    spec_path = tmp_path / "spec.toml"
    spec_path.write_text(
        f'[sweep]\nanalysis = "modes"\nrotor = "{rotor}"\nstore = "{tmp_path / "m.zarr"}"\n'
        '[parameters]\nbearing.0.kxx = ["1 MN/m", "2 MN/m"]\n'
        'disk.bowl.m = { start = 10.0, stop = 30.0, num = 3 }\n[options]\nspeed = 50.0\n'
    )
    spec = load_spec(spec_path)
    assert spec.variants == ("structure",)
    assert spec.parameters["bearing.0.kxx"] == [1e6, 2e6]
    assert spec.size == 6
    base = lr.load_rotor(rotor)
    got = evaluate_point("modes", str(rotor), "structure", {"bearing.0.kxx": 2e6,
                                                            "disk.bowl.m": 30.0}, spec.options)
    direct = Structure(base.nodes, base.shaft, disks=[Disk("bowl", m=30.0, Id=0.1, Ip=0.2)],
                       bearings=[BearingElement("A", kxx=2e6), BearingElement("B", kxx=1e6)])
    m = modes(direct, 2 * math.pi * 50.0)
    assert got["error"] == ""
    assert got["frequency_1"] == pytest.approx(m.frequency[0], rel=1e-12)
    assert got["frequency_4"] == pytest.approx(m.frequency[3], rel=1e-12)
    k = int(np.argmin(m.log_dec))
    assert got["least_log_dec"] == pytest.approx(m.log_dec[k], rel=1e-9)


def test_a_vertical_rotor_file_sweeps_as_a_vertical_rotor(tmp_path):
    """A sweep point of a ``gravity = "along"`` file without a gravity option: the journals
    are centred, so the short-bearing films are unstable from the lowest speed (a centred
    short-bearing journal whirls at half the speed: no onset, a negative log dec; before, the
    point loaded the films across the axis, where this rotor is stable up to ~137 Hz)."""
    film = 'R = "50 mm"\nB = "30 mm"\nC = "0.1 mm"\neta = "0.1 Pa*s"\n'
    rotor = tmp_path / "vertical.toml"
    rotor.write_text('gravity = "along"\n[nodes]\nA = 0.0\nB = 0.5\n'
                     '[[shaft]]\nleft = "A"\nright = "B"\nd_out = "100 mm"\n'
                     f'[[film]]\nnode = "A"\n{film}[[film]]\nnode = "B"\n{film}')  # fmt: skip
    got = evaluate_point("onset", str(rotor), "structure", {},
                         {"f_min": 5.0, "f_max": 50.0, "n": 4})  # fmt: skip
    assert got["error"] == ""
    assert math.isnan(got["onset_hz"]) and got["min_log_dec"] < 0.0


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"parameters": {"film.2.C": [1e-4]}}, r"parameters: film.2.C: index 2 is out of range: "
                                               r"the rotor has 2 films"),
        ({"parameters": {"flim.0.C": [1e-4]}}, r"unknown table 'flim' \(did you mean 'film'"),
        ({"parameters": {"film.0.CC": [1e-4]}}, r"unknown field 'CC' \(did you mean 'C'"),
        ({"parameters": {"film.0.C": ["80 kg"]}}, r"parameters.film.0.C\[0\]: .*units of m"),
        ({"parameters": {"film.0.C": [1e-4, -1e-4]}}, r"at film.0.C = -0.0001: .*C must be > 0"),
        ({"parameters": {"film.0.C": {"start": "80 um", "stop": 0.0, "num": 3}}},
         r"at film.0.C = 0: .*C must be > 0"),
        ({"variants": ["empty"]}, r"a general rotor has the one variant 'structure'"),
        ({"analysis": "first_bifurcation"}, r"unknown quantity 'first_bifurcation' for a general "
                                            r"rotor.*known: \['modes', 'onset'\]"),
        ({"options": {"omega_min": 1.0}}, r"onset: unknown option 'omega_min'"),
        ({"options": {"f_min": 50.0, "f_max": 10.0}}, r"options.f_max = 10.0 must be > f_min"),
        ({"options": {"gravity": "sideways"}}, r"options.gravity must be one of"),
        ({"analysis": "modes", "options": {}}, r"options.speed must be > 0 Hz for a rotor with "
                                               r"film bearings"),
        ({"rotor": 3.0}, r"rotor must be 'paper', a rotor file's path or a Structure"),
    ],
)  # fmt: skip
def test_bad_structure_specs_are_refused_before_anything_runs(tmp_path, kw, match):
    with pytest.raises(ParameterError, match=match):
        _spec(tmp_path / "s.zarr", **kw)
    assert not (tmp_path / "s.zarr").exists()


def test_onset_needs_film_bearings(tmp_path):
    s = Structure({"A": 0.0, "B": 0.5}, [ShaftElement("A", "B", d_out=0.05)],
                  bearings=[BearingElement("A", kxx=1e6), BearingElement("B", kxx=1e6)])
    with pytest.raises(ParameterError, match=r"onset needs a rotor with film bearings"):
        SweepSpec("onset", {"bearing.0.kxx": [1e6]}, rotor=s, store=str(tmp_path / "s.zarr"))
