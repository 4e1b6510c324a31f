"""Validation at the edges: unit text, fills, [contact]
tables, extreme speeds and the scalar options of the API.

Each family has a property test: an input either loads (and a cheap call runs) or raises
ParameterError, never another exception, never a hang. The regression tests are the audit's
concrete examples; each failed before with another exception or a silent acceptance.
"""

import math
import time

import pytest
import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

import liquidrotor as lr
from liquidrotor import Q_, presets
from liquidrotor.cli import app
from liquidrotor.errors import ParameterError
from liquidrotor.units import parse_length, parse_rate, parse_speed

_CLI = CliRunner()
_FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
_EMPTY = presets.paper().variant("empty")
_WATER = dict(radius=0.05, length=0.25, filling_ratio=0.8, viscosity=1e-3, density=1000.0)


# ------------------------------------------------------------------ unit text (24.2)
@pytest.mark.parametrize("text", ["300 Hz*", "300 ]]", "300 'h^1e-400", "300 Hz/0",
                                  "300 Hz**1e400", "1e400 Hz", "300 Hz**9**9**9"])  # fmt: skip
def test_malformed_speed_text_is_a_parameter_error_naming_the_option(text):
    with pytest.raises(ParameterError, match="--speed-min"):
        parse_speed(text, name="--speed-min")


def test_malformed_speed_on_the_command_line_exits_2_naming_the_option():
    res = _CLI.invoke(app, ["campbell", "--speed-min", "300 Hz*", "--n", "3"])
    assert res.exit_code == 2 and "--speed-min" in res.stderr and "Traceback" not in res.output


_UNIT_PIECES = st.sampled_from(["Hz", "rpm", "rad", "s", "m", "um", "min", "*", "/", "**", "^",
                                "(", ")", "0", "2", "-1", "1e-400", "e9", "'", "]", " ", "k",
                                "hour", ".", "+", "µ", "[", "%", "\\", "#"])  # fmt: skip


@_FAST
@given(num=st.sampled_from(["300", "1e400", "-1", "0", "2.5e-3"]),
       unit=st.lists(_UNIT_PIECES, max_size=8).map("".join))  # fmt: skip
def test_speed_length_and_rate_text_parse_or_raise_parameter_error(num, unit):
    for parse in (parse_speed, parse_length, parse_rate):
        t0 = time.perf_counter()
        try:
            q = parse(f"{num} {unit}", name="--opt")
        except ParameterError as exc:
            assert "--opt" in str(exc)
        else:
            assert math.isfinite(float(getattr(q, "magnitude", q)))
        assert time.perf_counter() - t0 < 5.0


# ------------------------------------------------------------------ fills (24.3)
@pytest.mark.parametrize(("changes", "match"), [
    ({"radius": 1e-200}, "radius"), ({"radius": 1e308}, "radius"),
    ({"radius": 10**400}, "radius"), ({"radius": 5e-324}, "radius"),
    ({"length": 1e308}, "length"), ({"radius": "0.05"}, "radius must be a real number"),
    ({"density": 1e29, "length": 1e29, "radius": 1e10}, "volume|mass"),
])  # fmt: skip
def test_fills_out_of_physical_bounds_are_refused_naming_the_field(changes, match):
    with pytest.raises(ParameterError, match=match):
        lr.LiquidFill(**{**_WATER, **changes})


def test_fills_accept_quantities_and_convert_them_to_si():
    f = lr.LiquidFill(radius=Q_(50, "mm"), length=Q_(25, "cm"), filling_ratio=0.8,
                      viscosity=Q_(1, "mPa*s"), density=Q_(1, "g/cm**3"))  # fmt: skip
    assert f.radius == pytest.approx(0.05) and f.density == pytest.approx(1000.0)
    assert f.mass == pytest.approx(1000.0 * math.pi * 0.05**2 * (1 - 0.64) * 0.25)
    with pytest.raises(ParameterError, match="radius"):
        lr.LiquidFill(**{**_WATER, "radius": Q_(1, "kg")})


def test_fill_groups_of_a_dimensionless_rotor_and_file_descriptions_are_checked(tmp_path):
    f = lr.LiquidFill(**_WATER)
    with pytest.raises(ParameterError, match="Dimensional rotor"):
        f.to_dimensionless(presets.paper().to_dimensionless())
    with pytest.raises(ParameterError, match="description must be text"):
        lr.io.fill_from_dict({"description": 5, "liquid": _WATER})
    path = tmp_path / "tiny.toml"
    path.write_text(tomli_w.dumps({"liquid": {**_WATER, "radius": 1e-200}}))
    res = _CLI.invoke(app, ["liquid", str(path), str(presets.paper_toml()),
                            "--out", str(tmp_path / "out")])  # fmt: skip
    assert res.exit_code == 2 and "radius" in res.stderr and "division" not in res.output


_NUMBERS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10**400), 10**400),
    st.sampled_from([1e-200, 5e-324, 1e308, 0.0, -1.0, 0.5, True, "0.05", None, [0.1]]),
    st.floats(1e-3, 1e3),
)  # fmt: skip


@_FAST
@given(values=st.fixed_dictionaries({k: _NUMBERS for k in _WATER}),
       keep=st.sets(st.sampled_from(sorted(_WATER))))  # fmt: skip
def test_fills_load_and_convert_or_raise_parameter_error(values, keep):
    table = {k: (_WATER[k] if k in keep else v) for k, v in values.items()}
    try:
        f = lr.io.fill_from_dict({"liquid": table}, "fill.toml")
        g = f.to_dimensionless(presets.paper())
    except ParameterError:
        return
    for v in (f.mass, f.density, f.kinematic_viscosity, g.mass, g.viscosity):
        assert math.isfinite(v) and v >= 0.0


# ------------------------------------------------------------------ [contact] (24.4)
def _with_contact(table):
    d = lr.io.rotor_to_dict(presets.paper())
    d["contact"] = table
    return lr.io.rotor_from_dict(d, "rotor.toml")


def test_contact_tables_out_of_bounds_are_refused_at_load_naming_the_key():
    deep = []
    for _ in range(2000):
        deep = [deep]
    for table, key in [({"stiffness": 10**400}, "stiffness"), ({"stiffness": 1e300}, "stiffness"),
                       ({"friction": 1e6}, "friction"), ({"stiffness": deep}, "stiffness"),
                       ({"dry": deep}, "dry"), ({"stiffness": 1e25}, "stiffness")]:  # fmt: skip
        with pytest.raises(ParameterError, match=rf"\[contact\].*{key}"):
            _with_contact(table)


def test_a_wall_too_soft_to_carry_the_weight_is_a_parameter_error():
    with pytest.raises(ParameterError, match="no static equilibrium of the journal on the wall"):
        lr.equilibrium(_with_contact({"stiffness": 1e3}), 1e-5)


_WALL = st.fixed_dictionaries({}, optional={
    k: _NUMBERS for k in ("stiffness", "damping", "friction", "h_min", "v_slip",
                          "max_penetration")})  # fmt: skip


@_FAST
@given(table=_WALL, speed=st.sampled_from([1e-5, 0.05, 3.0]))
def test_contact_tables_load_and_give_an_equilibrium_or_raise_parameter_error(table, speed):
    try:
        p = _with_contact(table)
        eq = lr.equilibrium(p, speed)
    except ParameterError:
        return
    assert math.isfinite(eq.eps) and eq.eps < p.bearing.eps_limit


# ------------------------------------------------------------------ extreme speeds (24.9)
@pytest.mark.parametrize("w", [1e300, 1e-300, 1e7, 1e-7])
def test_speeds_outside_the_valid_range_are_refused_naming_the_argument(w):
    with pytest.raises(ParameterError, match=r"omega_bar.*valid speeds"):
        lr.equilibrium(_EMPTY, w)
    with pytest.raises(ParameterError, match=r"speeds.*valid speeds"):
        lr.campbell(_EMPTY, [1.0, w])


def test_campbell_with_a_huge_speed_exits_2():
    res = _CLI.invoke(app, ["campbell", "--speed-max", "1e300", "--n", "3"])
    assert res.exit_code == 2 and "--speed-max" in res.stderr


@_FAST
@given(w=st.one_of(st.floats(), st.sampled_from([0.0, -1.0, 1e-6, 1e6, "3.0", True, None])))
def test_equilibrium_at_any_speed_is_finite_or_a_parameter_error(w):
    try:
        eq = lr.equilibrium(_EMPTY, w)
    except ParameterError:
        return
    assert 1e-6 <= eq.omega_bar <= 1e6
    assert all(math.isfinite(v) for v in eq.x) and 0.0 <= eq.eps < 1.0


# ------------------------------------------------------------------ the API's options (24.12)
@pytest.mark.parametrize(("call", "match"), [
    (lambda: lr.runup(_EMPTY, rtol="1e-6"), "rtol must be a real number"),
    (lambda: lr.runup(_EMPTY, t_end=True), "t_end must be a real number"),
    (lambda: lr.runup(_EMPTY, f0=Q_(400, "kg")), "f0"),
    (lambda: lr.runup(_EMPTY, rate="20"), "rate"),
    (lambda: lr.runup(_EMPTY, t_end=0.01, snapshots=(math.nan,)), "snapshots must be a finite"),
    (lambda: lr.runup(_EMPTY, t_end=0.01, samples_per_rev=64.5), "whole number"),
    (lambda: lr.runup(_EMPTY.to_dimensionless(), t_end=0.01), "Dimensional rotor"),
    (lambda: lr.hysteresis(_EMPTY, 405, 400), "f_min < f_max"),
    (lambda: lr.hysteresis(_EMPTY, 400, 405, rate=True), "rate"),
    (lambda: lr.hysteresis(_EMPTY, 400, 405, hold=math.nan), "hold"),
    (lambda: lr.ContinuationOptions(max_points=2.5), "max_points must be a whole number"),
    (lambda: lr.ContinuationOptions(nsteps=2.5), "nsteps must be a whole number"),
    (lambda: lr.continue_periodic(_EMPTY, 0.0, 3.0), "omega_min"),
    (lambda: lr.runup(_EMPTY, t_end=0.01, f0=400.0, rate=0.0,
                      state0=[0, 0, 0, 0, 1e300, 0, 0, 0]), "state0"),
])  # fmt: skip
def test_bad_api_input_is_a_parameter_error_not_a_bare_value_or_type_error(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


def test_quantities_are_accepted_where_they_are_documented():
    ds = lr.runup(_EMPTY, t_end=Q_(20, "ms"), f0=Q_(24000, "rpm"), rate=Q_(0, "Hz/s"),
                  snapshots=())  # fmt: skip
    assert ds.attrs["status"] == "completed"
    assert float(ds["f_D"][0]) == pytest.approx(400.0)  # 24000 rpm = 400 Hz
    assert 0.02 - 1.0 / 4096 <= float(ds["t"][-1]) <= 0.02  # t_end 20 ms, 4096 samples/s


def test_wall_options_without_contact_are_refused_on_the_command_line(tmp_path):
    for opt in (["--friction", "nan"], ["--friction", "0.3"], ["--contact-stiffness", "inf"]):
        res = _CLI.invoke(app, ["runup", "-v", "empty", "--t-end", "0.01", *opt,
                                "--out", str(tmp_path / "o")])  # fmt: skip
        assert res.exit_code == 2 and opt[0] in res.stderr, res.output
        assert not (tmp_path / "o").exists()


_SCALARS = st.one_of(_NUMBERS, st.just(Q_(1.0, "s")), st.just(Q_(2.0, "kHz")))


@_FAST
@given(name=st.sampled_from(["rtol", "fs_out", "chunk", "snapshot_revs", "samples_per_rev"]),
       value=_SCALARS)  # fmt: skip
def test_runup_options_are_valid_or_a_parameter_error(name, value):
    try:
        opts = lr.RunupOptions(**{name: value})
    except ParameterError:
        return
    v = getattr(opts, name)
    assert type(v) in (int, float) and math.isfinite(v) and v > 0


@_FAST
@given(name=st.sampled_from(["ds", "ds_min", "ds_max", "max_points", "newton_max_iter",
                             "segments", "newton_tol", "nsteps"]), value=_SCALARS)  # fmt: skip
def test_continuation_options_are_valid_or_a_parameter_error(name, value):
    try:
        opts = lr.ContinuationOptions(**{name: value})
    except ParameterError:
        return
    v = getattr(opts, name)
    assert type(v) in (int, float) and math.isfinite(v) and v > 0
