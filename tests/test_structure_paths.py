"""Element parameters of a general rotor named by paths: get, replace, units, every refusal."""

import dataclasses
import math

import numpy as np
import pytest

import liquidrotor as lr
from liquidrotor.errors import ParameterError
from liquidrotor.structure import (
    BearingElement,
    Damper,
    Disk,
    FilmBearingStation,
    Material,
    PointMass,
    RingFilling,
    ShaftElement,
    Spring,
    Structure,
    Support,
    get,
    paths,
    replace,
)

FILM = dict(model=lr.ShortBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
AL = Material("al", E=70e9, rho=2700.0, poisson=0.33)


def _rotor(**kw):
    """A beam rotor with one of nearly every element (films on A and B, a bowl disk)."""
    parts = dict(
        shaft=[ShaftElement("A", "bowl", d_out=0.1), ShaftElement("bowl", "B", d_out=0.1),
               ShaftElement("B", "C", d_out=0.06, material=AL)],
        disks=[Disk("bowl", m=20.0, Id=0.1, Ip=0.2)],
        bearings=[BearingElement("C", kxx=1e6, cxx=50.0, link="ped"),
                  BearingElement("bowl", kxx=2e5, kyy=3e5, tag="seal")],
        supports=[Support("ped", m=10.0, kxx=1e8)],
        point_masses=[PointMass("C", 2.0)],
        films=[FilmBearingStation("A", **FILM, tag="journal_A"), FilmBearingStation("B", **FILM)],
    )  # fmt: skip
    parts.update(kw)
    return Structure({"A": 0.0, "bowl": 0.25, "B": 0.5, "C": 0.7}, **parts)


def _same(a: Structure, b: Structure) -> None:
    for f in dataclasses.fields(Structure):
        assert getattr(a, f.name) == getattr(b, f.name), f.name
    for x, y in zip(a.matrices(100.0), b.matrices(100.0), strict=True):
        np.testing.assert_array_equal(x, y)


def test_replace_equals_direct_construction_for_each_table():
    s = _rotor()
    new = replace(s, {"film.journal_A.C": "0.12 mm", "film.B.eta": lr.Q_(50, "mPa*s"),
                      "disk.bowl.m": 25.0, "bearing.seal.kxy": "-1 kN/mm",
                      "support.ped.cxx": 300.0, "point_mass.C.m": "3000 g",
                      "shaft.bowl-B.d_in": "20 mm", "node.C.z": "0.8 m"})  # fmt: skip
    ref = _rotor(
        shaft=[ShaftElement("A", "bowl", d_out=0.1),
               ShaftElement("bowl", "B", d_out=0.1, d_in=0.02),
               ShaftElement("B", "C", d_out=0.06, material=AL)],
        disks=[Disk("bowl", m=25.0, Id=0.1, Ip=0.2)],
        bearings=[BearingElement("C", kxx=1e6, cxx=50.0, link="ped"),
                  BearingElement("bowl", kxx=2e5, kyy=3e5, kxy=-1e6, tag="seal")],
        supports=[Support("ped", m=10.0, kxx=1e8, cxx=300.0)],
        point_masses=[PointMass("C", 3.0)],
        films=[FilmBearingStation("A", **{**FILM, "C": 1.2e-4}, tag="journal_A"),
               FilmBearingStation("B", **{**FILM, "eta": 0.05})],
    )  # fmt: skip
    ref = dataclasses.replace(ref, nodes=(*ref.nodes[:3], lr.structure.Node("C", 0.8)))
    _same(new, ref)
    assert s.films[0].C == 1e-4 and s.disks[0].m == 20.0  # the input is unchanged
    # get reads what replace wrote, in SI, by index, name or the dataclass's list name
    assert get(new, "film.0.C") == pytest.approx(1.2e-4)
    assert get(new, "films.journal_A.C") == get(new, "film.A.C")
    assert get(new, "disks.0.m") == 25.0 and get(new, "bearings.1.kxy") == -1e6
    assert get(new, "nodes.C.z") == 0.8


def test_a_field_that_defaults_to_another_follows_it_while_equal():
    s = _rotor()
    t = replace(s, {"bearing.0.kxx": 2e6, "bearing.seal.kxx": 4e5, "shaft.0.d_out": 0.12,
                    "point_mass.0.m": 4.0})  # fmt: skip
    assert (t.bearings[0].kxx, t.bearings[0].kyy) == (2e6, 2e6)  # isotropic stays isotropic
    assert (t.bearings[1].kxx, t.bearings[1].kyy) == (4e5, 3e5)  # given kyy is kept
    assert t.shaft[0] == ShaftElement("A", "bowl", d_out=0.12)  # cylindrical stays cylindrical
    assert t.point_masses[0].m_y == 4.0
    t = replace(s, {"bearing.0.kxx": 2e6, "bearing.0.kyy": 1e6})
    assert (t.bearings[0].kxx, t.bearings[0].kyy) == (2e6, 1e6)


def test_a_material_path_changes_every_element_made_of_it():
    s = _rotor()
    t = replace(s, {"material.steel.E": "200 GPa", "material.al.rho": 2800.0})
    steel = Material("steel", E=200e9, rho=7810.0, G_s=81.2e9)
    assert t.shaft[0].material == steel and t.shaft[1].material == steel
    assert t.shaft[2].material == Material("al", E=70e9, rho=2800.0, poisson=0.33)
    assert get(t, "material.1.rho") == 2800.0
    t = replace(s, {"material.al.poisson": 0.3})
    assert t.shaft[2].material.G_s == pytest.approx(70e9 / 2.6)


def test_a_new_film_geometry_completes_the_model_again():
    b = dict(model=lr.FiniteBearing(), R=0.05, B=0.03, C=1e-4, eta=0.1)
    s = _rotor(films=[FilmBearingStation("A", **b), FilmBearingStation("B", **b)])
    t = replace(s, {"film.0.B": 0.05})
    assert t.films[0].model.B_over_R == pytest.approx(1.0)
    assert t.films[1].model.B_over_R == pytest.approx(0.6)


def test_liquid_rings_springs_and_dampers_of_a_planar_rotor():
    s = Structure({"j": 0.0, "d": 1.0}, [], point_masses=[PointMass("j", 1.0), PointMass("d", 5.0)],
                  springs=[Spring("j", "d", k=1e6, tag="shaft")], dampers=[Damper("d", c=10.0)],
                  films=[FilmBearingStation("j", **FILM)],
                  rings=[RingFilling("d", m=0.5, k=1e5, xi=100.0, zeta=50.0, R=0.05)],
                  planar=True)  # fmt: skip
    t = replace(s, {"liquid.0.m": "700 g", "rings.d.xi": 120.0, "spring.shaft.k": 2e6,
                    "damper.d.c": 20.0})  # fmt: skip
    assert t.rings[0] == RingFilling("d", m=0.7, k=1e5, xi=120.0, zeta=50.0, R=0.05)
    assert (t.springs[0].k, t.dampers[0].c) == (2e6, 20.0)
    assert get(t, "liquid.ring_d.m") == pytest.approx(0.7)


def test_every_listed_path_reads_and_writes_back_to_the_same_structure():
    s = _rotor()
    listed = paths(s)
    assert "film.0.C" in listed and "disk.0.m" in listed and "material.al.E" in listed
    assert len(listed) == len(set(listed))
    for p in listed:
        _same(replace(s, {p: get(s, p)}), s)


def test_coefficient_tables_take_lists_of_their_length():
    s = _rotor(bearings=[BearingElement("C", kxx=[1e6, 2e6], speeds=[0.0, 100.0], link="ped")])
    t = replace(s, {"bearing.0.kxx": ["1 MN/m", 3e6]})
    assert t.bearings[0].kxx == (1e6, 3e6) and t.bearings[0].kyy == (1e6, 3e6)
    with pytest.raises(ParameterError, match=r"bearing.0.kxx: a table against speed \(2 values"):
        replace(s, {"bearing.0.kxx": 1e6})


@pytest.mark.parametrize(
    ("path", "value", "match"),
    [
        ("bearing.kxx", 1.0, r"path 'bearing.kxx' must read <table>.<index or name>.<field>"),
        ("bearing..kxx", 1.0, r"must read <table>"),
        ("baering.0.kxx", 1.0, r"baering.0.kxx: unknown table 'baering' \(did you mean "
                               r"'bearing'\?\); tables: node, material, shaft"),
        ("film.2.C", 1.0, r"film.2.C: index 2 is out of range: the rotor has 2 films \(0..1\)"),
        ("film.journal_B.C", 1.0, r"no film named 'journal_B' \(did you mean 'journal_A'\?\)"),
        ("film.0.CC", 1.0, r"film.0.CC: unknown field 'CC' \(did you mean 'C'\?\); the numeric "
                           r"fields of a film: R, B, C, eta"),
        ("disk.0.node", "B", r"unknown field 'node'.*fields of a disk: m, Id, Ip"),
        ("spring.0.k", 1.0, r"spring.0.k: the rotor has no spring elements \(springs is empty\)"),
        ("film.0.C", "0.1 kg", r"film.0.C.*kg.*m"),
        ("film.0.C", "0.1", r"film.0.C must be in units of m, got 0.1 \(dimensionless\)"),
        ("film.0.C", True, r"film.0.C: must be a number"),
        ("film.0.C", float("nan"), r"film.0.C.*finite"),
        ("film.0.C", -1e-4, r"film.0.C = -0.0001: .*C must be > 0 m"),
        ("shaft.0.d_in", 0.2, r"shaft.0.d_in = 0.2: .*inner diameter 0.2 m must be smaller"),
        ("node.bowl.z", 0.0, r"node.bowl.z = 0.0: .*zero length"),
    ],
)  # fmt: skip
def test_each_refusal_names_the_path_and_what_is_wrong(path, value, match):
    with pytest.raises(ParameterError, match=match):
        replace(_rotor(), {path: value})


def test_an_ambiguous_name_and_a_parameter_named_twice_are_refused():
    s = _rotor(films=[FilmBearingStation("A", **FILM), FilmBearingStation("A", **FILM, tag="x"),
                      FilmBearingStation("B", **FILM)])  # fmt: skip
    with pytest.raises(ParameterError, match=r"film.A.C: 'A' names 2 films \(film.0, film.1\): "
                                             r"give the index"):  # fmt: skip
        get(s, "film.A.C")
    with pytest.raises(ParameterError, match=r"film.x.C: the same parameter as film.1.C"):
        replace(s, {"film.1.C": 1e-4, "film.x.C": 2e-4})
    with pytest.raises(ParameterError, match="expected a Structure"):
        get(lr.presets.paper(), "film.0.C")
    with pytest.raises(ParameterError, match="must map paths to values"):
        replace(s, [("film.0.C", 1e-4)])


def test_unit_of_needs_no_rotor_and_fillings_have_paths():
    from liquidrotor.structure import LiquidFilling, unit_of

    assert unit_of("film.0.C") == "m" and unit_of("films.A.eta") == "Pa*s"
    assert unit_of("filling.bowl.filling_ratio") == ""
    with pytest.raises(ParameterError, match="names no table and field"):
        unit_of("film.0.X")
    s = Structure({"a": 0.0, "b": 1.0}, [ShaftElement("a", "b", d_out=0.05)],
                  bearings=[BearingElement("a", kxx=1e6), BearingElement("b", kxx=1e6)],
                  liquids=[LiquidFilling("b", radius=0.1, length=0.2, filling_ratio=0.5,
                                         viscosity=1e-3, density=1000.0)])
    t = replace(s, {"filling.b.filling_ratio": 0.8})
    assert t.liquids[0].filling_ratio == 0.8
    # the liquid's mass follows the new free surface: rho pi a^2 (1 - delta^2) L
    assert t.liquids[0].mass == pytest.approx(1000.0 * math.pi * 0.01 * (1 - 0.64) * 0.2)


def test_sweep_map_shows_small_lengths_in_micrometres():
    import numpy as np
    import xarray as xr

    from liquidrotor.plots import plot_sweep_map

    c = np.array([8e-5, 1e-4, 1.2e-4])
    ds = xr.Dataset({"onset_hz": (("variant", "film.0.C", "film.1.C"), np.ones((1, 3, 3))),
                     "status": (("variant", "film.0.C", "film.1.C"), np.ones((1, 3, 3)))},
                    coords={"variant": ["structure"], "film.0.C": c, "film.1.C": c},
                    attrs={"analysis": "onset"})
    for k in ("film.0.C", "film.1.C"):
        ds[k].attrs["units"] = "m"
    ax = plot_sweep_map(ds).axes[0]
    assert ax.get_xlabel() == "film.1.C [µm]" and ax.get_ylabel() == "film.0.C [µm]"
    assert ax.get_xlim()[1] == pytest.approx(130.0)
