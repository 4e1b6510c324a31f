"""General rotors in files: our TOML form (exact round trip, checked input) and ROSS's files.

* ROSS's own compressor example (tests/data/ross_compressor_example.toml, from petrobras/ross)
  read with :func:`liquidrotor.read_ross` gives the damped natural frequencies and log decs
  that ROSS 2.3.0 computes for it at 8000 rpm (numbers stored below, with how they were made).
* A small rotor with anisotropic, cross-coupled bearings, a pedestal, a speed table and a
  point mass, written with :func:`liquidrotor.write_ross` and loaded by ROSS 2.3.0, gives the
  same modes in ROSS as here (ROSS's numbers stored below): this checks the axis mapping
  K_ours = R K_ROSS R^T and the pedestal mapping against an independent program.
* Live comparisons with ROSS run when ``ross`` is importable.
* Bad input: each a ParameterError naming the table, the index and the key.
"""

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import liquidrotor as lr
from liquidrotor.errors import ParameterError
from liquidrotor.io import load_rotor, read_ross, save_rotor, write_ross
from liquidrotor.structure import (
    BearingElement,
    Disk,
    Material,
    PointMass,
    ShaftElement,
    Structure,
    Support,
    modes,
)
from liquidrotor.structure.ross import structure_from_ross

COMPRESSOR = Path(__file__).parent / "data" / "ross_compressor_example.toml"
SPEED = 837.75804096  # rad/s = 8000 rpm

# ROSS 2.3.0 (pip install ross-rotordynamics, plotly<6), Python 3.11.7:
# rotor = ross.Rotor.load(COMPRESSOR); modal = rotor.run_modal(837.75804096, num_modes=40);
# (modal.wd, modal.log_dec) of the modes whose shape has mode_type "Lateral" (ROSS's list also
# holds torsional and axial modes). "table": every bearing and seal replaced by a
# ross.BearingElement with the constant coefficients of its table at 837.758 rad/s (a node of
# every table): what an exactly interpolating reader must give. "as_loaded": ROSS's own
# coefficients, which its UnivariateSpline smoothing moves slightly off the table.
ROSS_TABLE_WD = [1007.4836240167814, 1038.3577757912312, 1453.1697560036014, 1479.0650692436386,
                 1620.2853889883472, 1651.5261751842627, 2193.7431910608375, 2307.200403148698,
                 3747.5552405033086, 3917.18373792572, 6294.009199409713, 6707.964256026568]
ROSS_TABLE_LOGDEC = [1.7293812796277206, 0.8146270282326369, 5.519837667320977,
                     5.507927789412322, 3.8507822843404726, 3.9515052015958303,
                     0.8024236938882717, 0.6679619787396094, 1.0240279219008905,
                     0.9043637824934255, 1.512823601600876, 1.442473650747025]
ROSS_LOADED_WD = [1007.4684211056857, 1038.3788946567, 1453.1837570998287, 1479.0719828618378,
                  1620.285564289292, 1651.5272779945103, 2193.7428466032243, 2307.2068629079818,
                  3747.554895492728, 3917.1966020056916, 6294.013660032455, 6707.980391363449]
ROSS_LOADED_LOGDEC = [1.7292553280391403, 0.8144928635768628, 5.519732448132969,
                      5.507808545132166, 3.850714553296007, 3.9514422030421694,
                      0.8024054462927114, 0.6679574783188493, 1.0240025015075205,
                      0.90434082847739, 1.5127920698883122, 1.442443251116294]  # fmt: skip


def small_rotor():
    """Four elements, a disk, an anisotropic cross-coupled bearing on a pedestal, a table."""
    nodes = {f"n{i}": 0.25 * i for i in range(5)}
    return Structure(
        nodes, [ShaftElement(f"n{i}", f"n{i + 1}", d_out=0.05) for i in range(4)],
        disks=[Disk("n2", m=20.0, Id=0.1, Ip=0.2)],
        bearings=[BearingElement("n0", kxx=1e6, kyy=2e6, kxy=3e5, kyx=-1e5, cxx=100.0,
                                 cyy=200.0, cxy=10.0, link="ped"),
                  BearingElement("n4", kxx=[1e6, 2e6], cxx=[50.0, 60.0], speeds=[0.0, 1000.0])],
        supports=[Support("ped", m=30.0, kxx=5e7, kyy=6e7, cxx=1e3, cyy=2e3, m_y=35.0)],
        point_masses=[PointMass("n3", 2.0)],
    )  # fmt: skip


# write_ross(small_rotor(), f); r = ross.Rotor.load(f); m = r.run_modal(speed, num_modes=30):
# the lateral (wd, log_dec) of ROSS 2.3.0 at 0 and 500 rad/s.
ROSS_SMALL = {
    0.0: ([191.72773045, 207.17462981, 561.89279444, 652.35095405, 1239.61341152,
           1277.78114186], [0.02863554, 0.02621125, 0.11917515, 0.13372345, 0.07227111,
                            0.11569896]),
    500.0: ([204.04017468, 224.00197301, 599.7121169, 729.82762965, 1268.86682293,
             1291.77981059], [0.02983458, 0.02312797, 0.24757538, 0.01427944, 0.06982649,
                              0.116139]),
}  # fmt: skip


def same(a: Structure, b: Structure) -> bool:
    keys = ("nodes", "shaft", "disks", "bearings", "supports", "point_masses")
    return all(getattr(a, k) == getattr(b, k) for k in keys)


# ------------------------------------------------------------------------------ ROSS in
def test_ross_compressor_gives_ross_modes_on_the_table_values():
    s = read_ross(COMPRESSOR)
    assert (len(s.node_order), len(s.shaft), len(s.bearings), s.n_dof) == (56, 91, 14, 224)
    m = modes(s, SPEED)
    k = len(ROSS_TABLE_WD)
    np.testing.assert_allclose(m.omega_d[:k], ROSS_TABLE_WD, rtol=1e-4)
    np.testing.assert_allclose(m.log_dec[:k], ROSS_TABLE_LOGDEC, rtol=1e-3)
    # ROSS's own (spline-smoothed) coefficients: within the drift of its smoothing
    np.testing.assert_allclose(m.omega_d[:k], ROSS_LOADED_WD, rtol=1e-4)
    np.testing.assert_allclose(m.log_dec[:k], ROSS_LOADED_LOGDEC, rtol=1e-3)


def test_a_written_ross_file_gives_the_same_modes_in_ross(tmp_path):
    s = small_rotor()
    back = read_ross(write_ross(s, tmp_path / "small.toml"))
    for speed, (wd, ld) in ROSS_SMALL.items():
        for rotor in (s, back):
            m = modes(rotor, speed)
            np.testing.assert_allclose(m.omega_d[:6], wd, rtol=1e-7)
            np.testing.assert_allclose(m.log_dec[:6], ld, rtol=1e-5)


def test_axis_mapping_is_the_rotation_of_the_frames():
    """K_ours = R K_ROSS R^T with x_ours = -y_ROSS, y_ours = x_ROSS (R a proper rotation)."""
    kr = np.array([[1.0, 2.0], [3.0, 4.0]]) * 1e6
    cr = np.array([[5.0, 6.0], [7.0, 8.0]]) * 1e2
    data = {"ross_version": "2.3.0", "parameters": {},
            "ShaftElement_0": {"L": 1.0, "idl": 0.0, "odl": 0.05, "n": 0,
                               "material": {"name": "s", "rho": 7810.0, "E": 2e11,
                                            "G_s": 8e10}},
            "BearingElement_A": {"n": 0, "kxx": kr[0, 0], "kxy": kr[0, 1], "kyx": kr[1, 0],
                                 "kyy": kr[1, 1], "cxx": cr[0, 0], "cxy": cr[0, 1],
                                 "cyx": cr[1, 0], "cyy": cr[1, 1]}}  # fmt: skip
    R = np.array([[0.0, -1.0], [1.0, 0.0]])
    assert np.linalg.det(R) == 1.0
    K, C = structure_from_ross(data).bearings[0].at(0.0)
    np.testing.assert_array_equal(K, R @ kr @ R.T)
    np.testing.assert_array_equal(C, R @ cr @ R.T)


def test_ross_tables_interpolate_through_their_points():
    s = read_ross(COMPRESSOR, interpolation="linear")
    b = s.bearings[0]  # ROSS's "Bearing 0": its cxy at 8000 rpm is -75.18 N s/m (ROSS: -76.14)
    _, C = b.at(837.7580409572781)  # the table's node
    assert C[1, 0] == pytest.approx(75.18019910295988, rel=1e-12)  # cyx_ours = -cxy_ROSS
    K2, _ = b.at(0.5 * (418.87902047863906 + 523.5987755982989))
    assert K2[0, 0] == pytest.approx(0.5 * (122826957.16846871 + 141064665.79103678))


# ------------------------------------------------------------------------- live ROSS
def test_live_ross_agrees_on_its_file_and_on_ours(tmp_path):
    ross = pytest.importorskip("ross")
    rotor = ross.Rotor.load(str(COMPRESSOR))
    s = read_ross(rotor)
    assert same(s, read_ross(COMPRESSOR))
    f = write_ross(small_rotor(), tmp_path / "small.toml")
    r = ross.Rotor.load(str(f))
    m = r.run_modal(500.0, num_modes=30)
    lat = [i for i, sh in enumerate(m.shapes) if sh.mode_type == "Lateral"]
    np.testing.assert_allclose(np.asarray(m.wd)[lat][:6], ROSS_SMALL[500.0][0], rtol=1e-7)


# ------------------------------------------------------------------------ our TOML form
def test_compressor_round_trips_through_our_toml(tmp_path):
    s = read_ross(COMPRESSOR)
    back = load_rotor(save_rotor(s, tmp_path / "c.toml"))
    assert isinstance(back, Structure) and same(s, back)
    assert isinstance(load_rotor(lr.presets.paper_toml()), lr.Dimensional)


def test_units_in_our_toml(tmp_path):
    f = tmp_path / "r.toml"
    f.write_text('[nodes]\na = 0.0\nb = "500 mm"\n[material.al]\nE = "70 GPa"\nrho = 2700.0\n'
                 'poisson = 0.33\n[[shaft]]\nleft = "a"\nright = "b"\nd_out = "50 mm"\n'
                 'material = "al"\n[[bearing]]\nnode = "a"\nkxx = ["1 MN/m", "2 MN/m"]\n'
                 'cxx = "1 kN*s/m"\nspeeds = ["30 rpm", "1 Hz", 10.0]\n'
                 '[[bearing]]\nnode = "b"\nkxx = 1e6\n[[disk]]\nnode = "b"\nm = 1.0\n'
                 'Id = 0.01\nIp = 0.02\nphase = "90 deg"\n')  # fmt: skip
    with pytest.raises(ParameterError, match=r"bearing\[0\]: .*kxx has 2 values, speeds has 3"):
        load_rotor(f)
    f.write_text(f.read_text().replace('["30 rpm", "1 Hz", 10.0]', '["30 rpm", "1 Hz"]'))
    s = load_rotor(f)
    assert s.positions["b"] == 0.5 and s.shaft[0].d_out == 0.05
    assert s.shaft[0].material.G_s == pytest.approx(70e9 / 2.66)
    assert s.bearings[0].speeds == pytest.approx((math.pi, 2 * math.pi))
    assert s.bearings[0].cxx == 1000.0 and s.disks[0].phase == pytest.approx(math.pi / 2)


_pos = st.floats(1e-3, 1e3, allow_nan=False)
_d = st.floats(0.01, 0.2)


@st.composite
def structures(draw):
    n = draw(st.integers(1, 5))
    z = np.cumsum([0.0] + [draw(st.floats(0.01, 2.0)) for _ in range(n)])
    nodes = {f"p{i}": float(z[i]) for i in range(n + 1)}
    mats = [Material("m1", E=draw(st.floats(1e9, 2.5e11)), rho=draw(_pos), G_s=1e11),
            Material("m2", E=2e11, rho=draw(_pos), poisson=draw(st.floats(0.0, 0.49)))]
    shaft = []
    for i in range(n):
        d = draw(_d)
        shaft.append(ShaftElement(f"p{i}", f"p{i + 1}", d_out=d,
                                  d_in=draw(st.sampled_from([0.0, d / 2])),
                                  d_out_right=draw(st.sampled_from([None, d * 1.5])),
                                  material=draw(st.sampled_from([lr.structure.STEEL, *mats])),
                                  shear=draw(st.booleans()),
                                  shear_method=draw(st.sampled_from(["cowper", "hutchinson"]))))
        if draw(st.booleans()):  # a layer
            shaft.append(ShaftElement(f"p{i}", f"p{i + 1}", d_out=d * 2, d_in=d * 1.5))
    node = st.sampled_from(list(nodes))
    disks = [Disk(draw(node), draw(_pos), draw(_pos), draw(_pos), draw(st.floats(0, 1)),
                  draw(st.floats(-3, 3)), draw(st.sampled_from([None, "D"])))
             for _ in range(draw(st.integers(0, 2)))]
    sup = [Support("ped", m=draw(_pos), kxx=draw(_pos), cyy=draw(_pos))] if draw(
        st.booleans()) else []
    bearings = []
    for j in range(draw(st.integers(1, 3))):
        table = draw(st.booleans())
        co = (st.lists(st.floats(0, 1e9), min_size=3, max_size=3).map(tuple) if table
              else st.floats(0, 1e9))
        bearings.append(BearingElement(
            draw(node), kxx=draw(co), kyy=draw(st.one_of(st.none(), co)), kxy=draw(co),
            cxx=draw(co), cyx=-draw(st.floats(0, 1e3)), speeds=(0.0, 10.0, 100.0) if table
            else None, interpolation=draw(st.sampled_from(["linear", "pchip"])),
            outside=draw(st.sampled_from(["hold", "error"])),
            link="ped" if (sup and j == 0) else None, tag=draw(st.sampled_from([None, f"b{j}"]))))
    pm = [PointMass(draw(node), draw(_pos), draw(st.one_of(st.none(), _pos)))
          for _ in range(draw(st.integers(0, 2)))]
    return Structure(nodes, shaft, disks, bearings, sup, pm)  # fmt: skip


@settings(max_examples=40, deadline=None)
@given(structures())
def test_our_toml_round_trip_is_exact(tmp_path_factory, s):
    f = tmp_path_factory.mktemp("rt") / "s.toml"
    back = load_rotor(save_rotor(s, f))
    assert same(s, back)
    np.testing.assert_array_equal(back.matrices(5.0).K, s.matrices(5.0).K)


# ---------------------------------------------------------------------------- bad input
def _file(tmp_path, text):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    return f


BASE = '[nodes]\na = 0.0\nb = 1.0\n[[shaft]]\nleft = "a"\nright = "b"\nd_out = 0.05\n'


def test_unknown_key_in_our_toml_says_did_you_mean(tmp_path):
    f = _file(tmp_path, BASE + '[[bearing]]\nnode = "a"\nkxx = 1e6\n[[bearing]]\nnode = "b"\n'
              'kxx = 1e6\nkyx_ = 3.0\n')
    with pytest.raises(ParameterError, match=r"bad\.toml: bearing\[1\]: unknown key 'kyx_' "
                                             r"\(did you mean 'kyx'\?\)"):  # fmt: skip
        load_rotor(f)
    with pytest.raises(ParameterError, match=r"shaft\[0\]\.d_out must be in units of m, got 5"):
        load_rotor(_file(tmp_path, BASE.replace("d_out = 0.05", 'd_out = "5 kg"')))
    with pytest.raises(ParameterError, match=r"shaft\[0\]\.material: unknown material 'alu'"):
        load_rotor(_file(tmp_path, BASE + 'material = "alu"\n'))


def test_a_disk_at_a_node_no_shaft_reaches_names_table_and_index(tmp_path):
    f = _file(tmp_path, BASE.replace("b = 1.0", "b = 1.0\nc = 2.0") + '[[disk]]\nnode = "a"\n'
              'm = 1.0\nId = 0.0\nIp = 0.0\n[[disk]]\nnode = "c"\nm = 1.0\nId = 0.0\nIp = 0.0\n')
    with pytest.raises(ParameterError, match=r"bad\.toml: disk\[1\]: \(Disk at node 'c'\): node "
                                             r"'c' is reached by no shaft element"):  # fmt: skip
        load_rotor(f)


@pytest.mark.parametrize(("table", "body", "match"), [
    ("CouplingElement_C1", {"n": 0}, "CouplingElement is a coupling"),
    ("MagneticBearingElement_M", {"n": 0}, "magnetic bearing"),
    ("BallBearingElement_B", {"n": 0}, "ball bearing"),
    ("GearElement_G", {"n": 0}, "gear"),
    ("ThrustPad_T", {"n": 0}, "type 'ThrustPad' cannot be mapped"),
    ("BearingElement_K", {"n": 0, "kxx": 1e6, "cxx": 0.0, "kzz": 5.0}, "kzz is not zero"),
    ("BearingElement_K", {"n": 0, "kxx": 1e6, "cxx": 0.0, "mxx": 5.0}, "added mass"),
    ("BearingElement_K", {"n": 0, "kxx": 1e6, "cxx": 0.0, "n_link": 1}, "between shaft nodes"),
    ("BearingElement_K", {"n": 0, "kxx": 1e6, "cxx": 0.0, "foo": 1}, "key 'foo' has no"),
    ("DiskElement_D", {"n": 0, "m": 1.0, "Id": 0.0, "Ip": 0.0, "kind": "x"}, "key 'kind'"),
])  # fmt: skip
def test_ross_elements_that_cannot_be_mapped_are_refused_by_name(table, body, match):
    data = {"ross_version": "2.3.0", "parameters": {},
            "ShaftElement_0": {"L": 1.0, "idl": 0.0, "odl": 0.05, "n": 0,
                               "material": {"name": "s", "rho": 7810.0, "E": 2e11, "G_s": 8e10}},
            table: body}  # fmt: skip
    with pytest.raises(ParameterError, match=match) as exc:
        structure_from_ross(data, "r.toml")
    assert repr(table) in str(exc.value)


def test_ross_shaft_data_without_counterpart_is_refused():
    t = {"L": 1.0, "idl": 0.0, "odl": 0.05, "n": 0, "alpha": 1.0,
         "material": {"name": "s", "rho": 7810.0, "E": 2e11, "G_s": 8e10}}
    data = {"ross_version": "2.3.0", "ShaftElement_S": t}
    with pytest.raises(ParameterError, match=r"'ShaftElement_S'.*alpha = 1.0"):
        structure_from_ross(data)
    t.update(alpha=0.0, shear_method_calc="hutchinson")
    with pytest.raises(ParameterError, match="hutchinson"):
        structure_from_ross(data)


# --------------------------------------------------------------------------------- CLI
def test_convert_ross_command(tmp_path):
    from typer.testing import CliRunner

    from liquidrotor.cli import app

    runner = CliRunner()
    out = tmp_path / "compressor.toml"
    res = runner.invoke(app, ["convert-ross", str(COMPRESSOR), str(out)])
    assert res.exit_code == 0, res.output
    assert same(load_rotor(out), read_ross(COMPRESSOR))
    bad = tmp_path / "bad.toml"
    bad.write_text('ross_version = "2.3.0"\n["GearElement_g"]\nn = 0\n')
    res = runner.invoke(app, ["convert-ross", str(bad), str(tmp_path / "x.toml")])
    assert res.exit_code == 2
    lines = [x for x in res.output.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: ") and "GearElement" in lines[0]
    assert not (tmp_path / "x.toml").exists()
