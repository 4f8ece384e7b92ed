"""The co-rotating atmosphere (docs/model.md, "The co-rotating atmosphere").

Independent references: v_rel built in 3-D from the position and velocity vectors of the
orbit (numpy, the perifocal frame rotated by the orbit's node, inclination and argument of
perigee) and the air's omega_E z x r, independent of the engine's in-plane formulas; finite
differences for the rates; sympy for the nu-derivatives; the closed form of an equatorial
orbit; and the engine's own numbers before the option existed (tests/golden/still_air_bits.json,
from commit 434da4b, compared bit for bit).
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

import dipte
from dipte import _core
from still_air_cases import GOLDEN, still_air_values

OMEGA_E = 7.2921159e-5  # [rad/s], as SPEC/docs give it
MU = 3.986004415e14
PROFILE = _core.DensityProfile.embedded()


def orbit(i_deg=51.6, w_deg=0.0, apogee=700.0, perigee=200.0):
    return _core.Orbit.from_altitudes_km(apogee, perigee).with_orientation(i_deg, w_deg)


def rot(axis, angle):
    c, s = math.cos(angle), math.sin(angle)
    if axis == 1:
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def vectors(o, t, node=0.7):
    """Position [m], velocity [m/s] in an Earth-centred inertial frame (z the Earth's axis)
    and the perifocal axes, from Kepler's orbit; `node` [rad] is any right ascension (the
    flow relative to the air cannot depend on it)."""
    st = o.states(t)
    e, p = o.eccentricity, o.semi_latus_rectum
    nu, r = st.true_anomaly, st.radius
    R = rot(3, node) @ rot(1, o.inclination) @ rot(3, o.argument_of_perigee)
    k = math.sqrt(MU / p)
    pos_pf = np.stack([r * np.cos(nu), r * np.sin(nu), 0 * nu])
    vel_pf = np.stack([-k * np.sin(nu), k * (e + np.cos(nu)), 0 * nu])
    return R @ pos_pf, R @ vel_pf, R[:, 0], R[:, 1], R[:, 2]


def flow_from_vectors(o, t):
    """|v_rel|, the inertial in-plane direction of v_rel from the perigee axis (continuous),
    its radial, transverse and normal components [m/s]."""
    pos, vel, xp, yp, h = vectors(o, t)
    air = OMEGA_E * np.cross(np.array([0.0, 0.0, 1.0]), pos.T).T
    vrel = vel - air
    speed = np.linalg.norm(vrel, axis=0)
    direction = np.unwrap(np.arctan2(yp @ vrel, xp @ vrel))
    rhat = pos / np.linalg.norm(pos, axis=0)
    that = np.cross(h, rhat.T).T
    return speed, direction, np.sum(vrel * rhat, axis=0), np.sum(vrel * that, axis=0), h @ vrel


def envs(source, t):
    e = [source.at(float(x)) for x in t]
    return {k: np.array([getattr(x, k) for x in e]) for k in (
        "speed", "speed_rate", "true_anomaly", "flow_direction", "flow_direction_rate", "flow_direction_accel",
        "flow_radial", "flow_transverse", "crossflow", "sideslip", "air_turn_rate", "density")}


ORIENTATIONS = [(51.6, 0.0), (0.0, 0.0), (90.0, 0.0), (137.2, 250.0), (28.5, 359.0)]


@pytest.mark.parametrize("i_deg,w_deg", ORIENTATIONS)
def test_flow_against_the_vector_formula_at_every_node(i_deg, w_deg):
    o = orbit(i_deg, w_deg)
    t = np.arange(502) * (o.period / 502)
    speed, direction, radial, transverse, normal = flow_from_vectors(o, t)
    env = envs(_core.ExactSource(o, PROFILE), t)
    np.testing.assert_allclose(env["speed"], speed, rtol=1e-13)
    # phi_rel from the perigee axis, continuous; both start at apogee (nu = pi)
    offset = 2 * np.pi * np.round((env["flow_direction"][0] - direction[0]) / (2 * np.pi))
    np.testing.assert_allclose(env["flow_direction"], direction + offset, rtol=0, atol=1e-13)
    np.testing.assert_allclose(env["flow_radial"], radial, rtol=0, atol=1e-9)
    np.testing.assert_allclose(env["flow_transverse"], transverse, rtol=1e-13)
    np.testing.assert_allclose(env["crossflow"], normal, rtol=0, atol=1e-9)
    inplane = np.hypot(radial, transverse)
    np.testing.assert_allclose(env["sideslip"], np.arctan2(normal, inplane), rtol=0, atol=1e-14)
    np.testing.assert_allclose(env["air_turn_rate"], OMEGA_E * math.cos(math.radians(i_deg)), rtol=1e-15)


def test_sideslip_size_at_the_default_orbit():
    """omega_E r sin i cos u / |v|: 3.5 deg sin i at perigee, 4.0 deg sin i at apogee
    (omega_p = 0: u = nu, cos u = +-1 there), from vis-viva."""
    o = orbit(90.0, 0.0)
    s = _core.ExactSource(o, PROFILE)
    for t, r in ((0.0, o.apogee_radius), (o.period / 2, o.perigee_radius)):
        v = math.sqrt(MU * (2 / r - 1 / o.semi_major_axis))
        w = OMEGA_E * r
        assert abs(abs(s.at(t).sideslip) - math.atan2(w, v)) < 1e-12
    assert abs(math.degrees(abs(s.at(o.period / 2).sideslip)) - 3.47) < 0.01
    assert abs(math.degrees(abs(s.at(0.0).sideslip)) - 4.01) < 0.01


@pytest.mark.parametrize("i_deg,w_deg", [(51.6, 0.0), (0.0, 0.0), (137.2, 250.0)])
def test_rates_against_finite_differences(i_deg, w_deg):
    s = _core.ExactSource(orbit(i_deg, w_deg), PROFILE)
    h = 1.0  # [s]: fourth-order central differences, error ~ h^4 f^(5) / 30 (1e-14 relative here)

    def d(t, key):
        f = [getattr(s.at(t + j * h), key) for j in (-2, -1, 1, 2)]
        return (f[0] - 8 * f[1] + 8 * f[2] - f[3]) / (12 * h)

    for t in np.linspace(3.0, 5600.0, 23):
        b = s.at(t)
        assert abs(d(t, "flow_direction") - b.flow_direction_rate) < 1e-10 * abs(b.flow_direction_rate)
        scale = np.max(np.abs([s.at(x).flow_direction_accel for x in (0.0, 2807.6)]))
        assert abs(d(t, "flow_direction_rate") - b.flow_direction_accel) < 1e-6 * scale
        assert abs(d(t, "speed") - b.speed_rate) < 1e-6 * max(abs(b.speed_rate), 1e-3)


def test_nu_derivatives_symbolically():
    """The flow direction and |v_rel| as sympy functions of nu, differentiated by sympy and
    chained with nu', nu'' from the orbit, against the engine's rates."""
    import sympy as sp
    nu, e, p, W, Ws, wp = sp.symbols("nu e p W W_s omega_p", real=True)
    k = sp.sqrt(MU / p)
    u = 1 + e * sp.cos(nu)
    r = p / u
    x = k * u - W * r
    y = k * e * sp.sin(nu)
    w = Ws * r * sp.cos(wp + nu)
    phi = nu - sp.atan2(y, x) + sp.pi / 2
    speed = sp.sqrt(x ** 2 + y ** 2 + w ** 2)
    funcs = [sp.lambdify((nu, e, p, W, Ws, wp), f, "math")
             for f in (sp.diff(phi, nu), sp.diff(phi, nu, 2), sp.diff(speed, nu))]
    for i_deg, w_deg in ORIENTATIONS:
        o = orbit(i_deg, w_deg)
        s = _core.ExactSource(o, PROFILE)
        args = (o.eccentricity, o.semi_latus_rectum, OMEGA_E * math.cos(o.inclination),
                OMEGA_E * math.sin(o.inclination), o.argument_of_perigee)
        for t in np.linspace(0.0, o.period, 13):
            st, env = o.state(t), s.at(t)
            d1, d2, v1 = (f(st.true_anomaly, *args) for f in funcs)
            n1, n2 = st.true_anomaly_rate, st.true_anomaly_accel
            assert abs(env.flow_direction_rate - d1 * n1) <= 1e-13 * abs(d1 * n1)
            ref2 = d1 * n2 + d2 * n1 ** 2
            assert abs(env.flow_direction_accel - ref2) <= 1e-11 * abs(ref2) + 1e-25
            assert abs(env.speed_rate - v1 * n1) <= 1e-10 * abs(v1 * n1) + 1e-12


def test_equatorial_dynamic_pressure_closed_form():
    """i = 0: |v_rel|^2 = v^2 - 2 omega_E r v_theta + omega_E^2 r^2 (v_theta = r nu'), so P
    drops by that factor at every time; at the 200 km perigee by about 12 %."""
    o = orbit(0.0, 0.0)
    t = np.linspace(0.0, o.period, 41)
    on = dipte.make_model(o, PROFILE).at_times(t)
    off = dipte.make_model(o, PROFILE, co_rotating=False).at_times(t)
    st = o.states(t)
    vt = st.radius * st.true_anomaly_rate
    factor = (st.speed ** 2 - 2 * OMEGA_E * st.radius * vt + (OMEGA_E * st.radius) ** 2) / st.speed ** 2
    np.testing.assert_allclose(on.alpha_moment / off.alpha_moment, factor, rtol=1e-12)
    np.testing.assert_allclose(on.damping / off.damping, np.sqrt(factor), rtol=1e-12)
    perigee = (on.alpha_moment / off.alpha_moment)[20]
    assert abs(t[20] - o.period / 2) < 1e-9
    assert 0.87 < perigee < 0.89  # (1 - 479.7 / 7925.5)^2 = 0.8826


def test_polar_orbit_changes_pitch_only_through_the_speed():
    """i = 90 deg: no in-plane wind, so the flow direction, its rates and the gravity-gradient
    terms are still air's; the aerodynamic terms scale with |v_rel| = sqrt(v^2 + w^2)."""
    o = orbit(90.0, 30.0)
    t = np.linspace(0.0, o.period, 37)
    on_src, off_src = _core.ExactSource(o, PROFILE), _core.ExactSource(o, PROFILE, co_rotating=False)
    on, off = envs(on_src, t), envs(off_src, t)
    # cos(90 deg) in double precision is 6e-17: the in-plane wind is 3e-21 rad/s, not 0
    for k in ("flow_direction", "flow_direction_rate", "flow_direction_accel"):
        np.testing.assert_allclose(on[k], off[k], rtol=1e-13, atol=1e-13 * np.max(np.abs(off[k])))
    st = o.states(t)
    w = OMEGA_E * st.radius * np.cos(math.radians(30.0) + st.true_anomaly)
    np.testing.assert_allclose(on["speed"], np.sqrt(st.speed ** 2 + w ** 2), rtol=1e-14)
    assert np.max(np.abs(on["speed"] / off["speed"] - 1)) > 1e-3
    m_on = dipte.make_model(o, PROFILE, rate_coupling=True).at_times(t)
    m_off = dipte.make_model(o, PROFILE, rate_coupling=True, co_rotating=False).at_times(t)
    for k in ("gravity_stiffness", "gravity_forcing"):
        np.testing.assert_allclose(getattr(m_on, k), getattr(m_off, k), rtol=1e-12,
                                   atol=1e-12 * np.max(np.abs(getattr(m_off, k))))
    ratio = np.sqrt(st.speed ** 2 + w ** 2) / st.speed
    np.testing.assert_allclose(m_on.alpha_moment / m_off.alpha_moment, ratio ** 2, rtol=1e-12)
    np.testing.assert_allclose(m_on.damping / m_off.damping, ratio, rtol=1e-12)


def test_the_fit_source_fits_the_air_speed():
    """fit: |v_rel| samples fitted (held out near rounding), flow direction from the fitted nu."""
    o = orbit()
    fit = _core.FitSource(o, PROFILE)
    exact = _core.ExactSource(o, PROFILE)
    assert fit.co_rotating and exact.co_rotating
    t = _core.held_out_times(o.period, 502)
    f, x = envs(fit, t), envs(exact, t)
    np.testing.assert_allclose(f["speed"], x["speed"], rtol=1e-13)
    np.testing.assert_allclose(f["flow_direction_rate"], x["flow_direction_rate"], rtol=1e-10)
    np.testing.assert_allclose(f["flow_direction_accel"], x["flow_direction_accel"], rtol=0,
                               atol=1e-9 * np.max(np.abs(x["flow_direction_accel"])))
    assert fit.speed.held_out.max_abs < 1e-9  # [m/s]


def test_everything_stays_periodic():
    o = orbit(63.4, 120.0)
    s = _core.ExactSource(o, PROFILE)
    for t in (0.0, 1234.5, 4000.0):
        a, b = s.at(t), s.at(t + o.period)
        for k in ("speed", "speed_rate", "flow_direction_rate", "flow_direction_accel", "crossflow", "sideslip"):
            assert abs(getattr(a, k) - getattr(b, k)) <= 1e-9 * (abs(getattr(a, k)) + 1e-12), k
        assert abs(b.flow_direction - a.flow_direction - 2 * math.pi) < 1e-9


def _bits(values):
    return {k: [x.hex() for x in v] for k, v in values.items()}


def test_regression_off_gives_the_bits_of_the_engine_before_co_rotation():
    """Co-rotation off reproduces the numbers of commit 434da4b (the last without it) on every
    path: coefficients of both sources, both Floquet paths, the linear and nonlinear pitch,
    a margin and points over an orbit axis. A regression test against the engine itself."""
    golden = json.loads(GOLDEN.read_text())
    now = _bits(still_air_values(dipte, co_rotating=False))
    assert now.keys() == golden.keys()
    differ = [k for k in golden if now[k] != golden[k]]
    assert not differ, differ


def test_orientation_changes_nothing_in_still_air():
    base = _bits(still_air_values(dipte, co_rotating=False))
    o = orbit(97.0, 123.0)
    for source in ("exact", "fit"):
        a = dipte.make_model(o, PROFILE, source=source, co_rotating=False, rate_coupling=True).at_times(
            np.linspace(0, 5600, 9))
        assert [x.hex() for x in a.hill] == base[f"{source}_rc1_hill"]
        assert [x.hex() for x in a.forcing] == base[f"{source}_rc1_forcing"]


def test_on_changes_the_default_point():
    on = _core.floquet_fast(_core.ModelSystem(dipte.make_model()))
    off = _core.floquet_fast(_core.ModelSystem(dipte.make_model(co_rotating=False)))
    assert on.phi != off.phi
    assert abs(on.phi / off.phi - 1) < 0.5


def test_config_cli_and_spec_agree():
    cfg = _core.parse_config("[atmosphere]\nco_rotating = false\n[orbit]\ninclination_deg = 10\n"
                             "argument_of_perigee_deg = 45\n", "test.toml")
    spec = _core.model_from_config(cfg)
    assert not spec.co_rotating and spec.inclination_deg == 10 and spec.argument_of_perigee_deg == 45
    default = _core.model_from_config(_core.parse_config("", "empty.toml"))
    assert default.co_rotating and default.inclination_deg == 51.6 and default.argument_of_perigee_deg == 0
    o = _core.spec_orbit(spec)
    assert o.inclination_deg == 10 and abs(o.argument_of_perigee - math.radians(45)) < 1e-15
    m = _core.make_pitch_model(spec)
    assert not m.source.co_rotating
    ref = _core.ModelSpec(co_rotating=False, inclination_deg=10, argument_of_perigee_deg=45)
    t = np.linspace(0, 5600, 5)
    assert list(m.at_times(t).hill) == list(_core.make_pitch_model(ref).at_times(t).hill)


@pytest.mark.parametrize("text,needle", [
    ("[orbit]\ninclination_deg = 180.5\n", "orbit.inclination_deg = 180.5 is out of range"),
    ("[orbit]\ninclination_deg = -1\n", "orbit.inclination_deg = -1 is out of range"),
    ("[orbit]\nargument_of_perigee_deg = 360\n", "orbit.argument_of_perigee_deg = 360 is out of range"),
    ("[atmosphere]\nco_rotating = 1\n", "atmosphere.co_rotating"),
])
def test_bad_orientation_and_switch_are_refused(text, needle):
    with pytest.raises(_core.InputError, match=needle.replace(".", r"\.").replace("(", r"\(")):
        _core.parse_config(text, "bad.toml")


def test_orientation_errors_in_the_api():
    o = _core.Orbit.from_altitudes_km(700, 200)
    with pytest.raises(_core.InputError, match="inclination must be in"):
        o.with_orientation(200.0, 0.0)
    with pytest.raises(_core.InputError, match="argument of perigee must be in"):
        o.with_orientation(10.0, -5.0)
    with pytest.raises(_core.InputError, match="inclination_deg"):
        _core.ModelSpec(inclination_deg=float("nan"))


def test_registry_axes_and_margins():
    names = [p.name for p in _core.parameters()]
    assert "inclination_deg" in names and "argument_of_perigee_deg" in names
    p = _core.parameter("inclination_deg")
    assert (p.low, p.high, p.low_open, p.high_open, p.retabulates) == (0, 180, False, False, True)
    q = _core.parameter("argument_of_perigee_deg")
    assert (q.low, q.high, q.low_open, q.high_open) == (0, 360, False, True)
    spec = _core.ModelSpec()
    pts = _core.evaluate_points_dipte(spec, ["inclination_deg"], np.array([[0.0], [51.6], [90.0], [180.0]]))
    assert np.all(np.isfinite(pts["phi"]))
    # each point is the model at that inclination
    for x, phi in zip((0.0, 90.0), (pts["phi"][0], pts["phi"][2])):
        ref = _core.floquet_fast(_core.ModelSystem(_core.make_pitch_model(_core.ModelSpec(inclination_deg=x))))
        assert abs(ref.phi - phi) <= 1e-9 * abs(phi)
    still = _core.evaluate_points_dipte(_core.ModelSpec(co_rotating=False), ["inclination_deg"],
                                        np.array([[0.0], [90.0]]))
    assert still["phi"][0] == still["phi"][1]


def test_cli_options(capsys):
    from dipte.cli import main
    assert main(["floquet", "--json", "--no-co-rotation", "--inclination-deg", "10"]) == 0
    off = json.loads(capsys.readouterr().out)
    assert main(["floquet", "--json", "--inclination-deg", "10", "--argument-of-perigee-deg", "90"]) == 0
    on = json.loads(capsys.readouterr().out)
    assert off != on
