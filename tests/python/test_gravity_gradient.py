"""The gravity-gradient torque (docs/model.md, "Gravity gradient") against references
computed here, independently of the engine: Kepler by scipy's root finder, the pitch
equation in the true anomaly and the variational equation of the exact inertial torque by
scipy's DOP853."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import dipte
from dipte import _core

from spec_reference import Reference

MU = 3.986004415e14  # [m^3/s^2]
RE = 6378.1363e3     # [m]


def _no_aero(apogee_km=700.0, perigee_km=200.0, sigma=None):
    # The references below take gamma and phi_v from Kepler: the atmosphere at rest.
    spec = _core.ModelSpec(apogee_km=apogee_km, perigee_km=perigee_km,
                           coefficients=dipte.model.AeroCoefficients(0.0, 0.0, 0.0), forcing="none", co_rotating=False)
    return spec if sigma is None else spec.with_values(sigma=sigma)


def _monodromy_trace(rhs, t_end):
    cols = [solve_ivp(rhs, (0, t_end), y0, method="DOP853", rtol=1e-12, atol=1e-14).y[:, -1]
            for y0 in ([1.0, 0.0], [0.0, 1.0])]
    return 0.5 * (cols[0][0] + cols[1][1])


@pytest.mark.parametrize("sigma", [0.841269841, 0.3, -0.5])
def test_true_anomaly_form_without_aerodynamics(sigma):
    """(1 + e cos nu) a'' - 2 e sin nu a' - 3 sigma cos(2 gamma) a = 0 over nu in [0, 2 pi]
    has the same monodromy trace as the engine's equation in time (nu is a reparametrisation
    of one orbit: the trace is invariant)."""
    spec = _no_aero(sigma=sigma)
    e = _core.spec_orbit(spec).eccentricity

    def rhs(nu, y):
        g = math.atan2(e * math.sin(nu), 1 + e * math.cos(nu))
        return [y[1], (2 * e * math.sin(nu) * y[1] + 3 * sigma * math.cos(2 * g) * y[0]) / (1 + e * math.cos(nu))]

    # Time starts at apogee (nu = pi); the trace does not depend on where the period starts.
    expected = _monodromy_trace(rhs, 2 * math.pi)
    model = _core.make_pitch_model(spec)
    for result in (dipte.analyze_point(model, "fast"), dipte.analyze_point(model, "cvode")):
        # Relative to max(1, |phi|): both sides' integration accuracy (rtol 1e-12 here).
        assert result.phi == pytest.approx(expected, rel=1e-7, abs=1e-7)


def test_variational_equation_of_the_exact_torque():
    """J psi'' = (3 mu / (2 r^3)) (I_zz - I_xx) sin(2 (psi - phi_v - gamma)), linearised about
    psi = phi_v (alpha = 0) by a central difference in psi, integrated over one period in
    time with an independent Kepler solution: its monodromy is the engine's (no aerodynamics)."""
    spec = _no_aero()
    orbit = _core.spec_orbit(spec)
    a, e, T = orbit.semi_major_axis, orbit.eccentricity, orbit.period
    n = 2 * math.pi / T
    sigma = spec.vehicle.sigma

    def kepler(t):
        M = math.pi + n * t
        E = brentq(lambda E: E - e * math.sin(E) - M, M - 1.1, M + 1.1, xtol=1e-15)
        nu = 2 * math.atan2(math.sqrt(1 + e) * math.sin(E / 2), math.sqrt(1 - e) * math.cos(E / 2))
        return nu, a * (1 - e * math.cos(E))

    def torque(psi, t):  # per unit J [1/s^2]
        nu, r = kepler(t)
        gamma = math.atan2(e * math.sin(nu), 1 + e * math.cos(nu))
        phi_v = nu - gamma + math.pi / 2
        return 1.5 * MU / r**3 * sigma * math.sin(2 * (psi - phi_v - gamma))

    def rhs(t, y):
        nu, r = kepler(t)
        gamma = math.atan2(e * math.sin(nu), 1 + e * math.cos(nu))
        psi0 = nu - gamma + math.pi / 2
        h = 1e-5
        k = (torque(psi0 + h, t) - torque(psi0 - h, t)) / (2 * h)  # d(torque)/d psi at alpha = 0
        return [y[1], k * y[0]]

    expected = _monodromy_trace(rhs, T)
    phi = dipte.analyze_point(_core.make_pitch_model(spec), "cvode").phi
    # The central difference's error is h^2/6 |f'''| ~ 2e-11 relative; the integrations 1e-10.
    assert phi == pytest.approx(expected, rel=1e-7)


@pytest.mark.parametrize("scale", [0.5, 2.0])
def test_density_scale_scaling_law(scale):
    """rho -> s rho: d, d' and the aerodynamic stiffness scale by s, the gravity gradient not at
    all, so b_s = -(s k_a + k_g) + s d'/2 - s^2 d^2/4 from the unscaled model's terms; and the
    engine's phi at s against the independent Hill monodromy of spec_reference.py at s (its
    density times s): measured 2.5e-9 (s = 0.5) and 8e-11 (s = 2) of max(1, |phi|) apart,
    within the fast path's own error estimate; tolerance 1e-8 of it."""
    one, scaled = dipte.make_model(forcing="none"), dipte.make_model(forcing="none", density_scale=scale)
    t = np.linspace(0, one.period, 501)
    c1, cs = one.at_times(t), scaled.at_times(t)
    for name in ("damping", "damping_rate", "alpha_moment", "pitch_rate_moment"):
        np.testing.assert_allclose(getattr(cs, name), scale * getattr(c1, name), rtol=1e-14, err_msg=name)
    np.testing.assert_array_equal(cs.gravity_stiffness, c1.gravity_stiffness)
    hill = -(scale * c1.alpha_moment + c1.gravity_stiffness) + scale * c1.damping_rate / 2 - scale**2 * c1.damping**2 / 4
    np.testing.assert_allclose(cs.hill, hill, rtol=0, atol=1e-13 * np.max(np.abs(hill)))
    X, err = Reference(density_scale=scale).hill_monodromy()
    phi = dipte.analyze_point(scaled).phi
    assert phi == pytest.approx(np.trace(X) / 2, abs=1e-8 * max(1.0, abs(phi)) + err)
    assert abs(phi - dipte.analyze_point(one).phi) > 1e-3 * abs(phi)  # the scale matters here


def test_regression_density_scale_is_honoured_on_every_path():
    """Regression (the engine against itself): the design-point phi at density_scale = 2 is
    the same from a chart cell, from the point path and in the report's configuration path
    (one model). The independent check is test_density_scale_scaling_law."""
    config = dipte.Config().override("atmosphere.density_scale=2")
    spec = _core.model_from_config(config)
    point = dipte.analyze_point(_core.make_pitch_model(spec.with_options(forcing="none"))).phi
    cell = dipte.stability_chart([dipte.chart.SweepAxis("cma", [-1.635]), dipte.chart.SweepAxis("damping_sum", [-10.0])],
                                 model=spec).phi[0, 0]
    scaled = dipte.analyze_point(dipte.make_model(forcing="none", density_scale=2.0)).phi
    assert point == scaled
    assert cell == pytest.approx(point, rel=2e-8)
    unscaled = dipte.analyze_point(dipte.make_model(forcing="none")).phi
    assert abs(point - unscaled) > 1e-3 * abs(unscaled)


def test_fast_and_cvode_agree_on_every_axis():
    axes = [dipte.axis("cma", -40, -1, 3), dipte.axis("sigma", -0.9, 0.9, 3), dipte.axis("perigee_km", 180, 260, 2),
            dipte.axis("inertia", 0.03, 0.06, 2)]
    fast = dipte.stability_chart(axes)
    ref = dipte.stability_chart(axes, path="cvode")
    assert np.max(np.abs(fast.phi - ref.phi) / np.maximum(1, np.abs(ref.phi))) < 1e-7


def test_margins_in_sigma_and_apogee_lie_on_the_boundary():
    spec = _core.ModelSpec(forcing="none").with_values(cma=-20.0)
    for p, span in (("sigma", 0.9), ("apogee_km", 300.0), ("cma", 10.0)):
        m = dipte.stability_margin(spec, p, span)
        roots = [(x, v) for x, v in ((m.below, m.phi_at_below), (m.above, m.phi_at_above)) if x is not None]
        assert roots, p
        for x, v in roots:
            assert abs(v - 1) < 1e-8, (p, x)
            # The CVODE path agrees that |phi| = 1 there, to the paths' difference.
            ref = dipte.analyze_point(_core.make_pitch_model(spec.with_values(**{p: x})), "cvode").phi
            assert abs(abs(ref) - 1) < 1e-6, (p, x, ref)


def test_registry_is_the_one_list():
    names = [p.name for p in dipte._core.parameters()]
    assert {"cma", "damping_sum", "inertia", "sigma", "density_scale", "perigee_km", "apogee_km"} <= set(names)
    keys = dict(dipte.config.config_keys())
    for p in dipte._core.parameters():
        if p.config_key:
            assert p.config_key in keys and p.range_text in keys[p.config_key], p.name
    with pytest.raises(dipte.InputError, match="sigma = 1.5 is out of range"):
        dipte.stability_chart([dipte.axis("sigma", 0, 1.5, 3)])


def test_parameter_reference_is_generated_from_the_registry():
    from pathlib import Path
    doc = (Path(__file__).resolve().parents[2] / "docs" / "parameters.md").read_text()
    assert dipte._core.parameters_markdown() in doc


def _kepler_state(orbit, t):
    """nu, r at t after apogee by scipy's root finder (independent of the engine's Kepler)."""
    a, e, n = orbit.semi_major_axis, orbit.eccentricity, 2 * math.pi / orbit.period
    M = math.pi + n * t
    E = brentq(lambda E: E - e * math.sin(E) - M, M - 1.1, M + 1.1, xtol=1e-15)
    nu = 2 * math.atan2(math.sqrt(1 + e) * math.sin(E / 2), math.sqrt(1 - e) * math.cos(E / 2))
    return nu, a * (1 - e * math.cos(E))


def test_gravity_gradient_coefficients_against_kepler():
    """k_g = 3 sigma (mu / r^3) cos 2 gamma and f_g = -(3 sigma / 2)(mu / r^3) sin 2 gamma at
    times across the orbit, from an independent Kepler solution; f_g vanishes at apogee and
    perigee and changes sign between (gamma > 0 after perigee)."""
    model = _core.make_pitch_model(_no_aero().with_options(forcing="kepler"))
    orbit, sigma = model.source.orbit, model.vehicle.sigma
    t = np.linspace(0, orbit.period, 41)
    c = model.at_times(t)
    for i, ti in enumerate(t):
        nu, r = _kepler_state(orbit, ti)
        gamma = math.atan2(orbit.eccentricity * math.sin(nu), 1 + orbit.eccentricity * math.cos(nu))
        assert c.gravity_stiffness[i] == pytest.approx(3 * sigma * MU / r**3 * math.cos(2 * gamma), rel=1e-10)
        assert c.gravity_forcing[i] == pytest.approx(-1.5 * sigma * MU / r**3 * math.sin(2 * gamma),
                                                     rel=1e-9, abs=1e-18)
    # forcing = theta''_kepler + f_g (no aerodynamics: nothing else)
    theta = dipte.model.forcing_acceleration("kepler", orbit.eccentricity, orbit.states(t).true_anomaly,
                                       orbit.states(t).true_anomaly_rate, orbit.states(t).true_anomaly_accel)
    np.testing.assert_allclose(c.forcing, theta + c.gravity_forcing, rtol=1e-12, atol=1e-24)


def test_forced_pitch_history_against_scipy():
    """The forced pitch equation without aerodynamics, alpha'' = k_g alpha + theta'' + f_g,
    integrated by DOP853 from an independent Kepler solution, over half an orbit."""
    spec = _no_aero().with_options(forcing="kepler")
    model = _core.make_pitch_model(spec)
    orbit, sigma, e = model.source.orbit, model.vehicle.sigma, model.source.orbit.eccentricity
    t_end = 0.5 * orbit.period
    times = np.linspace(0, t_end, 11)
    history = dipte._core.simulate_pitch(model, math.radians(2), 0.0, times,
                                   dipte.pitch.IntegratorOptions("adams", 1e-12, 1e-15))

    def rhs(t, y):
        nu, r = _kepler_state(orbit, t)
        st = orbit.states(np.array([t]))
        gamma = math.atan2(e * math.sin(nu), 1 + e * math.cos(nu))
        theta = dipte.model.forcing_acceleration("kepler", e, st.true_anomaly, st.true_anomaly_rate,
                                           st.true_anomaly_accel)[0]
        mu_r3 = MU / r**3
        return [y[1], 3 * sigma * mu_r3 * math.cos(2 * gamma) * y[0] + theta - 1.5 * sigma * mu_r3 * math.sin(2 * gamma)]

    ref = solve_ivp(rhs, (0, t_end), [math.radians(2), 0.0], method="DOP853", t_eval=times, rtol=1e-12, atol=1e-15)
    # The motion grows like exp(sqrt(3 sigma) n t) (a factor ~100 over half an orbit): relative.
    np.testing.assert_allclose(history.alpha, ref.y[0], rtol=1e-8, atol=1e-12)
