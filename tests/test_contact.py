"""Contact at the bearing wall: the penalty-and-friction model against closed forms and physics.

Independent references: finite differences of the force for the analytic Jacobian; the static
balance of a journal sliding on the wall (closed form); an energy balance of the equations of
motion integrated by scipy's Radau (not the package's integrator).
"""

import math

import numpy as np
import pytest
import xarray as xr
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

import liquidrotor as lr
from liquidrotor.bearings import ContactBearing, bearing_force
from liquidrotor.errors import ParameterError


def _dimless(b: ContactBearing) -> ContactBearing:
    """The model in Table 1's units of the default rotor (as the analyses use it)."""
    return lr.presets.paper().variant("empty").replace(bearing=b).to_dimensionless().bearing


STATES = st.tuples(
    st.floats(0.0, 2 * math.pi),  # attitude
    st.floats(0.85, 1.3),  # eccentricity: film, clipped film, wall
    st.floats(-3.0, 3.0),
    st.floats(-3.0, 3.0),
)


@settings(max_examples=80, deadline=None)
@given(state=STATES, mu=st.sampled_from([0.0, 0.3]), dry=st.booleans())
def test_jacobian_matches_finite_differences(state, mu, dry):
    g, e, u, v = state
    b = _dimless(ContactBearing(film=None if dry else lr.ShortBearing(), stiffness=1e8,
                                damping=300.0, friction=mu, v_slip=0.5))  # fmt: skip
    x, y = e * math.cos(g), e * math.sin(g)
    if abs(e - 1.0) < 1e-4 or abs(e - b.eps_clip) < 1e-4:
        return  # the force is only piecewise smooth at the film clip and the wall
    sm = 3.0  # S_m: the force unit of Table 1's kernels
    r = bearing_force(b, x, y, u, v, 1.0, with_jacobian=True, force_scale=sm)
    z = np.array([x, y, u, v, 1.0])
    fd = np.empty((2, 5))
    for k in range(5):
        h = 1e-6 * max(1.0, abs(z[k]))
        zp, zm = z.copy(), z.copy()
        zp[k] += h
        zm[k] -= h
        fp = bearing_force(b, *zp, with_jacobian=True, force_scale=sm)[:2]
        fm = bearing_force(b, *zm, with_jacobian=True, force_scale=sm)[:2]
        fd[:, k] = (fp - fm) / (2 * h)
    analytic = np.array([[r[2], r[3], r[4], r[5], r[10]], [r[6], r[7], r[8], r[9], r[11]]])
    scale = max(1.0, np.abs(fd).max())
    if np.abs(analytic - fd).max() > 1e-4 * scale:
        # only at the kink F_n = 0 (separating as fast as the wall relaxes) may they differ
        ur = u * math.cos(g) + v * math.sin(g)
        fn = (b.stiffness * (e - 1.0) + b.damping * ur) / sm
        assert e > 1.0 and abs(fn) < 1e-3, (analytic, fd)


@settings(max_examples=100, deadline=None)
@given(state=STATES, w=st.floats(0.0, 2.0))
def test_friction_opposes_the_relative_surface_velocity(state, w):
    g, e, u, v = state
    b = _dimless(ContactBearing(film=None, stiffness=1e8, damping=0.0, friction=0.4,
                                v_slip=1e-3))  # fmt: skip
    if e <= 1.0:
        return
    fx, fy = bearing_force(b, e * math.cos(g), e * math.sin(g), u, v, w, force_scale=1.0)
    t = np.array([-math.sin(g), math.cos(g)])
    n = np.array([math.cos(g), math.sin(g)])
    vrel = float(t @ [u, v]) + b.R_over_C * w
    f_t, f_n = float(t @ [fx, fy]), float(n @ [fx, fy])
    assert f_n < 0  # the wall pushes the journal towards the centre
    vreg = b.v_slip  # the regularisation velocity in these units (velocity scale 1)
    if abs(vrel) > 1e-9:
        assert f_t * vrel < 0
    if abs(vrel) > 10 * vreg:  # full sliding: Coulomb's law
        assert abs(f_t) == pytest.approx(0.4 * abs(f_n), rel=1e-6)


def test_film_force_is_continuous_and_finite_at_the_clip_and_the_wall():
    b = _dimless(ContactBearing(stiffness=1e8, damping=0.0, friction=0.0))
    for eps in (b.eps_clip, 1.0):
        below = bearing_force(b, eps - 1e-9, 0.0, 0.1, -0.2)
        above = bearing_force(b, eps + 1e-9, 0.0, 0.1, -0.2)
        assert np.all(np.isfinite(below)) and np.allclose(below, above, rtol=1e-6, atol=1e-6)
    # beyond the clip the film keeps its value at the minimum film thickness
    held = bearing_force(lr.ShortBearing(), b.eps_clip, 0.0, 0.1, -0.2)
    assert np.allclose(bearing_force(b, 0.995, 0.0, 0.1, -0.2), held, rtol=1e-12)


def test_journal_resting_on_the_wall_has_the_closed_form_penetration_and_climb():
    """Dry clearance, rotating journal: F_n sqrt(1 + mu^2) = m g, tilted by atan(mu)."""
    k, mu = 2e8, 0.3
    p = lr.presets.paper().variant("empty")
    p = p.replace(bearing=ContactBearing(film=None, stiffness=k, damping=0.0, friction=mu,
                                         v_slip=1e-4))  # fmt: skip
    eq = lr.equilibrium(p, 3.0)
    delta = (eq.eps - 1.0) * p.C
    assert delta == pytest.approx(p.m * p.g / (k * math.sqrt(1 + mu * mu)), rel=1e-6)
    assert eq.gamma == pytest.approx(-math.atan(mu), abs=1e-6)  # against the rotation


def test_bad_contact_models_are_refused():
    with pytest.raises(ParameterError, match="stiffness must be finite and > 0"):
        ContactBearing(stiffness=0.0)
    with pytest.raises(ParameterError, match="friction must be finite and >= 0"):
        ContactBearing(friction=-0.1)
    with pytest.raises(ParameterError, match="h_min must be in"):
        ContactBearing(h_min=0.7)
    with pytest.raises(ParameterError, match="film must be a film model"):
        ContactBearing(film=lr.RigidBearing())
    with pytest.raises(ParameterError, match=r"needs ContactBearing\(R_over_C"):
        lr.presets.paper().to_dimensionless().replace(bearing=ContactBearing(units="dimensionless"))


def test_contact_model_in_a_rotor_file_round_trips(tmp_path):
    for film in (None, lr.ShortBearing(), lr.FiniteBearing(n_phi=24, n_z=5, n_eps=8)):
        p = lr.presets.paper().replace(bearing=ContactBearing(film=film, friction=0.25))
        back = lr.load_rotor(lr.save_rotor(p, tmp_path / "c.toml"))
        assert back == p


# ------------------------------------------------------------------ dynamics (scipy Radau)
def _energy(p, z):
    """Mechanical energy of the empty rotor: kinetic, shaft, wall penalty, gravity (x down)."""
    xb, yb, xd, yd, ub, vb, ud, vd = z
    kin = 0.5 * p.m_B * (ub**2 + vb**2) + 0.5 * p.m_D * (ud**2 + vd**2)
    shaft = 0.5 * p.k_D * ((xd - xb) ** 2 + (yd - yb) ** 2)
    pen = max(0.0, math.hypot(xb, yb) - p.C)
    wall = 0.5 * p.bearing.stiffness * pen**2
    return kin + shaft + wall - p.g * (p.m_B * xb + p.m_D * xd)


def _integrate(p, z0, t_end, omega, n=400, rtol=1e-9):
    sys_ = lr.DimensionalSystem(p)

    def f(t, z):
        return sys_.rhs(t, z, omega * t, omega, 0.0)

    def jac(t, z):
        return sys_.jac(t, z, omega * t, omega, 0.0)

    return solve_ivp(f, (0.0, t_end), z0, method="Radau", jac=jac, rtol=rtol, atol=1e-14,
                     t_eval=np.linspace(0.0, t_end, n))  # fmt: skip


def test_energy_is_dissipated_never_created_over_a_contact_episode():
    p = lr.presets.paper().variant("empty").replace(d_a=0.0)
    b = ContactBearing(
        film=None, stiffness=5e7, damping=50.0, friction=0.3, v_slip=1e-4, max_penetration=1e3
    )  # room for the implicit solver's trial stages
    p = p.replace(bearing=b)
    # journal and disk thrown sideways and down against the wall, rotor at rest (omega = 0)
    z0 = np.array([0.5 * p.C, 0.0, 0.5 * p.C, 0.0, 0.01, 0.005, 0.01, 0.005])
    sol = _integrate(p, z0, 0.003, omega=0.0, n=120)  # the first episode (0.4-1.6 ms) and after
    assert sol.success
    eps = np.hypot(sol.y[0], sol.y[1]) / p.C
    assert eps.max() > 1.0  # there was contact
    E = np.array([_energy(p, sol.y[:, k]) for k in range(sol.t.size)])
    scale = abs(E).max()
    assert np.all(np.diff(E) <= 1e-8 * scale)  # never created
    assert E[-1] < E[0] - 1e-3 * scale  # and dissipated


def test_journal_pressed_by_its_load_settles_at_the_predicted_penetration():
    k = 3e7
    p = lr.presets.paper().variant("empty")
    p = p.replace(d_a=0.6 * math.sqrt(p.k_D * p.m_D))  # a well damped disk settles quickly
    p = p.replace(bearing=ContactBearing(film=None, stiffness=k, damping=2000.0, friction=0.0))
    z0 = np.array([p.C, 0.0, p.C + p.m_D * p.g / p.k_D, 0.0, 0, 0, 0, 0])
    sol = _integrate(p, z0, 0.03, omega=1.0, n=50, rtol=1e-8)
    assert sol.success
    delta = math.hypot(sol.y[0, -1], sol.y[1, -1]) - p.C
    assert delta == pytest.approx(p.m * p.g / k, rel=1e-4)


def _dry_whirl(mu: float, omega: float = 2.0):
    """Empty rotor in a dry clearance at constant speed, the journal thrown at the wall: the
    run-up engine at constant speed from that state (scipy's Radau on the same equations took
    ~40 s of CPU here; the reference is Black's closed form either way)."""
    p = lr.presets.paper().variant("empty")
    b = ContactBearing(film=None, stiffness=1e8, damping=50.0, friction=mu, v_slip=1e-4,
                       max_penetration=1e3)  # fmt: skip
    p = p.replace(bearing=b)
    z0 = np.array([0.9 * p.C, 0.0, 0.9 * p.C, 0.0, 0.05, 0.0, 0.05, 0.0])
    ds = lr.runup(p, t_end=0.035, f0=omega / (2 * math.pi), rate=0.0, state0=z0,
                  fs_out=100_000.0, rtol=1e-6, snapshots=())  # fmt: skip
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    t = ds.t.values
    m = t >= 0.025
    x, y = ds["x_B"].values[m], ds["y_B"].values[m]
    eps = np.hypot(x, y) / p.C
    rate = np.polyfit(t[m], np.unwrap(np.arctan2(y, x)), 1)[0]
    return p, eps, rate


def test_dry_friction_backward_whirl_rolls_at_blacks_frequency():
    """Black (1968): rolling without slip, e gamma' + R_B omega = 0, gamma' = -(R_B/C) omega.

    The speed is low enough that (R_B/C) omega = 2000 rad/s stays below the disk's natural
    frequency sqrt(k_D/m_D) = 4477 rad/s (dry whirl, not dry whip). The penalty wall lets the
    journal sink a few per cent of C into it, so the rolling radius is e = eps C, not C.
    """
    omega = 2.0
    p, eps, rate = _dry_whirl(0.5, omega)
    assert eps.min() > 1.0  # in contact all the time
    black = -(p.R_B / p.C) * omega
    assert rate == pytest.approx(black / eps.mean(), rel=0.01)  # rolling without slip
    assert rate == pytest.approx(black, rel=0.08)  # Black's closed form, up to the penetration
    # without friction nothing drives the whirl: the journal bounces off the wall
    _p, eps0, _rate0 = _dry_whirl(0.0, omega)
    assert eps0.min() < 0.5


# ------------------------------------------------------------------ run-ups through contact
def test_runup_with_contact_agrees_with_the_paper_model_until_the_film_is_held():
    """Below the minimum film thickness both models are the same equations: the runs agree
    until the journal first reaches eps_clip = 1 - h_min; then the wall takes over."""
    p = lr.presets.paper().variant("filled")
    kw = dict(t_end=1.0, f0=950.0, rate=0.0, fs_out=8192.0, snapshots=())
    plain = lr.runup(p, **kw)
    wall = lr.runup(p.replace(bearing=ContactBearing(film=p.bearing)), **kw)
    assert plain.attrs["status"] == wall.attrs["status"] == "completed"
    eps = plain["eps_B"].values
    k = int(np.flatnonzero(eps >= 0.99)[0])  # the first sample at the clip (h_min = 0.01)
    assert 100 < k < eps.size - 100
    for v in ("x_B", "y_B", "x_D", "y_D"):  # (the step that reaches the clip differs a little)
        a, b = wall[v].values, plain[v].values
        np.testing.assert_allclose(a[: k - 5], b[: k - 5], rtol=0, atol=1e-9 * p.C)
        np.testing.assert_allclose(a[:k], b[:k], rtol=0, atol=1e-6 * p.C)
    # past it the paper's journal hovers below the wall, the contact model's rides on it
    assert eps.max() < 1.0 and float(wall["eps_B"].max()) > 1.0
    inc = wall["in_contact"].values.astype(bool)
    assert inc.any() and np.all(wall["eps_B"].values[inc] > 1.0)
    assert np.all(wall["contact_force"].values[~inc] == 0.0)
    assert np.all(wall["friction_torque"].values[inc] < 0.0)  # friction brakes the rotor
    # oil whip on the wall: the journal rides forward around it (forward rub)
    states = np.bincount(wall["rev_contact"].values, minlength=5)
    assert states[2] > 0.5 * states.sum()


def test_runup_without_a_wall_stops_at_it_and_says_so():
    p = lr.presets.paper().variant("filled")
    ds = lr.runup(p, t_end=0.3, f0=950.0, rate=0.0, fs_out=2048.0, snapshots=(),
                  eps_contact=0.99)  # fmt: skip
    assert ds.attrs["status"] == "contact" and "eps_contact = 0.99" in ds.attrs["message"]
    with pytest.raises(ParameterError, match="beyond the short bearing model's domain"):
        lr.runup(p, t_end=0.1, f0=950.0, rate=0.0, eps_contact=1.2)


def test_contact_on_the_command_line_and_in_a_rotor_file(tmp_path):
    from typer.testing import CliRunner

    from liquidrotor.cli import app

    args = ["runup", "-v", "filled", "--f0", "950", "--rate", "0", "--t-end", "0.6",
            "--fs-out", "2048", "--jobs", "1"]  # fmt: skip
    res = CliRunner().invoke(app, [*args, "--contact", "--friction", "0.2", "--out",
                                   str(tmp_path / "wall")])  # fmt: skip
    assert res.exit_code == 0, res.output
    ds = xr.open_dataset(tmp_path / "wall" / "runup_filled.nc")
    assert "contact_force" in ds and float(ds["eps_B"].max()) > 1.0
    assert "all variants reached t_end" in " ".join(res.output.split())
    # the same wall from a rotor file's [contact] table
    p = lr.presets.paper().replace(bearing=ContactBearing(friction=0.2))
    text = lr.save_rotor(p, tmp_path / "wall.toml").read_text()
    assert "[contact]" in text and "[bearing]" in text
    assert lr.load_rotor(tmp_path / "wall.toml") == p
    # a bad key in [contact] names the table and the key
    (tmp_path / "bad.toml").write_text(text.replace("friction =", "fricton ="))
    res = CliRunner().invoke(app, ["linear", str(tmp_path / "bad.toml"), "--out",
                                   str(tmp_path / "x")])  # fmt: skip
    assert (
        res.exit_code == 2 and "[contact]" in res.output and "did you mean 'friction'" in res.output
    )


# ------------------------------------------------------------------ contact state per revolution
def _envelope_of(motion, C, revs=3, n=4000):
    """Per-revolution max/min of the journal radius / C and of its swirl (x y' - y x') / C^2 =
    r^2 theta' / C^2 of a motion given as t -> (r, theta'), computed here from the motion
    (revolutions of length 1)."""
    rows = []
    for k in range(revs):
        r, thd = motion(np.linspace(k, k + 1, n, endpoint=False))
        swirl = r * r * thd / C**2
        rows.append([(r / C).max(), (r / C).min(), swirl.max(), swirl.min()])
    a = np.array(rows)
    names = ("journal_max", "journal_min", "journal_swirl_max", "journal_swirl_min")
    return xr.Dataset({n_: ("revolution", a[:, j]) for j, n_ in enumerate(names)})


def test_contact_states_of_synthetic_journal_motions():
    """Known answers: whirling on the wall with or against the rotation, rocking on it, bouncing
    radially without whirl, an orbit that touches once per cycle, and one inside the clearance."""
    from liquidrotor.analyses.runup_dataset import CONTACT_STATES, _contact_states

    C, w = 1e-5, 2 * math.pi * 7.0
    z0, a = 0.2 * C, 0.85 * C  # a forward orbit about 0.2 C: |z| from 0.65 C to 1.05 C

    def offset(t):
        z = z0 + a * np.exp(1j * w * t)
        return np.abs(z), (np.conj(z) * 1j * w * (z - z0)).imag / np.abs(z) ** 2

    def const(v, t):
        return np.full(t.size, v)

    motions = {
        "forward_whirl": lambda t: (const(1.03 * C, t), const(w, t)),
        "backward_whirl": lambda t: (const(1.03 * C, t), const(-w, t)),
        "mixed": lambda t: (const(1.02 * C, t), 1.2 * w * np.cos(3 * w * t)),  # rocking on it
        "bouncing": lambda t: (C * (1 + 0.05 * np.sin(11 * w * t)), const(0.0, t)),  # radial
        "none": lambda t: (const(0.5 * C, t), const(w, t)),
    }
    for want, motion in motions.items():
        states = _contact_states(_envelope_of(motion, C))
        assert [CONTACT_STATES[s] for s in states] == [want] * 3, want
    states = _contact_states(_envelope_of(offset, C))
    assert [CONTACT_STATES[s] for s in states] == ["bouncing"] * 3


def test_dry_runup_kicked_into_the_wall_whirls_backward():
    """A dry clearance with friction 0.5 at 0.5 Hz, the journal thrown at the wall: Black's dry
    whirl, rolling backwards at gamma' = -(R_B / C) omega / eps (rolling without slip on the
    penalty wall, closed form). Every revolution after the first impact is backward_whirl, and
    the series agree: on the wall all the revolution, the swirl negative (from the samples)."""
    from liquidrotor.analyses.runup_dataset import CONTACT_STATES

    p = lr.presets.paper().variant("empty")
    p = p.replace(bearing=ContactBearing(film=None, stiffness=1e8, damping=50.0, friction=0.5,
                                         v_slip=1e-4))  # fmt: skip

    kick = np.zeros(8)  # journal and disk at 0.9 C, moving towards the wall
    kick[0] = kick[2] = 0.9 * p.C
    kick[4] = kick[6] = 0.05
    f0 = 0.5
    ds = lr.runup(p, t_end=4.2, f0=f0, rate=0.0, fs_out=20000.0, snapshots=(), state0=kick)
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    states = [CONTACT_STATES[s] for s in ds["rev_contact"].values]
    assert states[0] == "bouncing" and states[1:] == ["backward_whirl"] * (len(states) - 1)
    assert len(states) == 3
    t, x, y = ds["t"].values, ds["x_B"].values, ds["y_B"].values
    eps = ds["eps_B"].values
    rev = np.floor(ds["phi_D"].values / (2 * math.pi)).astype(int)
    swirl = x * np.gradient(y, t) - y * np.gradient(x, t)
    for k in (1, 2):
        sel = (rev == k)[2:-2]
        assert np.all(eps[2:-2][sel] > 1.0) and np.all(swirl[2:-2][sel] < 0.0)
    late = t > 2.0
    rate = np.polyfit(t[late], np.unwrap(np.arctan2(y[late], x[late])), 1)[0]
    black = -(p.R_B / p.C) * 2 * math.pi * f0
    assert rate == pytest.approx(black / eps[late].mean(), rel=0.01)
