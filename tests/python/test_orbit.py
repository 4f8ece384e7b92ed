"""Orbit (docs/model.md) against independent references: scipy root solves, conservation laws,
finite differences, and the golden values shared with the C++ tests."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

import dipte


def test_dipte_orbit_figures(dipte_orbit, golden):
    e, tol = golden("dipte_eccentricity")
    assert abs(dipte_orbit.eccentricity - e) <= tol
    T, tol = golden("dipte_period_s")
    assert abs(dipte_orbit.period - T) <= tol
    assert dipte_orbit.semi_major_axis == pytest.approx(6828136.3, abs=1e-6)


@pytest.mark.parametrize("e", [0.0, 1e-12, 0.0366, 0.5, 0.9, 0.99])
def test_true_anomaly_against_scipy_root_solve(e):
    """nu(t) to 1e-12 against brentq on Kepler's equation plus the textbook nu(E)."""
    orbit = dipte.Orbit.from_elements(7.0e6, e)
    T = orbit.period
    t = np.linspace(-3 * T, 7 * T, 397)
    s = orbit.states(t)
    for ti, nu in zip(t, s.true_anomaly):
        # The same mean anomaly dipte forms (t reduced to one period first): at e = 0.99
        # dnu/dM reaches 1400 at perigee, so a rounding-level difference in M alone
        # would move nu by 1e-11 and hide what this test checks, the root solve.
        tau = ti - math.floor(ti / T) * T
        M = math.pi + orbit.mean_motion * tau
        E = brentq(lambda x: x - e * math.sin(x) - M, M - 1.0, M + 1.0, xtol=1e-15, rtol=1e-15)
        # tan(nu/2) = sqrt((1+e)/(1-e)) tan(E/2): compare through sin and cos (branch-free).
        nu_ref = 2 * math.atan(math.sqrt((1 + e) / (1 - e)) * math.tan(E / 2))
        assert abs(math.sin(nu) - math.sin(nu_ref)) < 1e-12
        assert abs(math.cos(nu) - math.cos(nu_ref)) < 1e-12
    # Continuity: nu - M is the equation of centre, within (-pi, pi), and nu increases.
    assert np.all(np.abs(s.true_anomaly - s.mean_anomaly) < math.pi)
    assert np.all(np.diff(s.true_anomaly) > 0)


@pytest.mark.parametrize("e", [0.0, 0.0366132, 0.5, 0.9])
def test_energy_and_angular_momentum_constant(e):
    """Velocity from its kinematic components (r', r nu'), independent of vis-viva."""
    orbit = dipte.Orbit.from_elements(7.0e6, e)
    t = np.linspace(0, 12 * orbit.period, 5001)
    s = orbit.states(t)
    v2 = s.radius_rate**2 + (s.radius * s.true_anomaly_rate) ** 2
    energy = 0.5 * v2 - dipte.orbit.earth_mu / s.radius
    np.testing.assert_allclose(energy, -dipte.orbit.earth_mu / (2 * orbit.semi_major_axis), rtol=1e-12)
    h = s.radius**2 * s.true_anomaly_rate
    np.testing.assert_allclose(h, math.sqrt(dipte.orbit.earth_mu * orbit.semi_latus_rectum), rtol=1e-12)
    np.testing.assert_allclose(s.speed**2, v2, rtol=1e-12)


def test_rates_against_finite_differences(dipte_orbit):
    """Fourth-order central differences, h = 1 s: error ~ (n h)^4 + eps |f| / h, far below 1e-9."""
    o, h = dipte_orbit, 1.0
    t = np.linspace(100.0, 3 * o.period, 211)

    def d(attr):
        f = lambda x: getattr(o.states(x), attr)
        return (-f(t + 2 * h) + 8 * f(t + h) - 8 * f(t - h) + f(t - 2 * h)) / (12 * h)

    s = o.states(t)
    n = o.mean_motion
    np.testing.assert_allclose(d("true_anomaly"), s.true_anomaly_rate, atol=1e-9 * n)
    np.testing.assert_allclose(d("true_anomaly_rate"), s.true_anomaly_accel, atol=1e-9 * n * n)
    np.testing.assert_allclose(d("radius"), s.radius_rate, atol=1e-9 * n * 7e6)
    np.testing.assert_allclose(d("speed"), s.speed_rate, atol=1e-9 * n * 8e3)


def test_kepler_solution_full_precision():
    for e in (0.0, 1e-12, 0.0366, 0.5, 0.9, 0.99):
        for M in np.linspace(-40, 40, 801):
            E = dipte.orbit.solve_kepler(M, e)
            assert abs(E - e * math.sin(E) - M) <= 4e-15 * max(1.0, abs(M))


def test_states_reads_numpy_without_copy_and_matches_scalar(dipte_orbit):
    t = np.linspace(0, dipte_orbit.period, 11)
    s = dipte_orbit.states(t)
    assert isinstance(s.speed, np.ndarray) and s.speed.shape == (11,)
    for i, ti in enumerate(t):
        assert s.altitude[i] == dipte_orbit.state(ti).altitude
    assert dipte_orbit.state(0.0).altitude == pytest.approx(700e3, abs=1e-6)
    assert dipte_orbit.state(dipte_orbit.period / 2).altitude == pytest.approx(200e3, abs=1e-6)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: dipte.Orbit.from_altitudes_km(200, 700),
         "apogee altitude 200 km is below the perigee altitude 700 km"),
        (lambda: dipte.Orbit.from_altitudes_km(700, -5), "perigee altitude must be >= 0 km, got -5 km"),
        (lambda: dipte.Orbit.from_altitudes_km(float("nan"), 200), "apogee altitude [km] must be finite"),
        (lambda: dipte.Orbit.from_elements(7e6, 1.0), "eccentricity must be in [0, 1), got 1"),
        (lambda: dipte.Orbit.from_elements(0.0, 0.1), "semi-major axis [m] must be > 0, got 0"),
        (lambda: dipte.Orbit.from_altitudes_km(700, 200).state(float("inf")), "time t [s] must be finite"),
        (lambda: dipte.orbit.solve_kepler(1.0, -0.1), "eccentricity must be in [0, 1), got -0.1"),
    ],
)
def test_bad_orbit_input(call, message):
    with pytest.raises(dipte.InputError) as info:
        call()
    assert message in str(info.value)
    assert isinstance(info.value, ValueError) and isinstance(info.value, dipte.Error)
