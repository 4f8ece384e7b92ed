"""Moments, forcing and the CVODE pitch simulation (docs/model.md) against closed forms, finite
differences and spec_reference.py (the model's formulas in numpy/scipy, integrated by a
fixed-step RK4 written there); both layers against the shared golden values."""
from __future__ import annotations

import math

import numpy as np
import pytest
import dipte

from spec_reference import Reference


def tight():
    return dipte.pitch.IntegratorOptions("adams", 1e-12, 1e-15)


def test_damped_oscillator_closed_form():
    d, k, a0 = -2e-3, -4e-4, 0.035
    t = np.linspace(0, 5000, 201)
    h = dipte.pitch.simulate_linear(lambda _t: (d, k, 0.0), a0, 0.0, t, tight())
    sigma, omega = d / 2, math.sqrt(-k - d * d / 4)
    ref = np.exp(sigma * t) * (a0 * np.cos(omega * t) - sigma * a0 / omega * np.sin(omega * t))
    # CVODE's global error at rtol 1e-12: measured 6e-11 of the amplitude; allow 2e-9.
    np.testing.assert_allclose(h.alpha, ref, atol=2e-9 * a0)


def test_sinusoidally_forced_oscillator_closed_form():
    d, k, F, W, a0, a1 = -1e-3, -3e-4, 2e-7, 2 * math.pi / 5615.19, 0.035, -1e-4
    t = np.linspace(0, 20000, 401)
    h = dipte.pitch.simulate_linear(lambda s: (d, k, F * math.cos(W * s)), a0, a1, t, tight())
    X = F / complex(-W * W - k, -W * d)
    p0, p1 = X.real, -W * X.imag
    sigma, omega = d / 2, math.sqrt(-k - d * d / 4)
    c0, c1 = a0 - p0, a1 - p1
    ref = (np.exp(sigma * t) * (c0 * np.cos(omega * t) + (c1 - sigma * c0) / omega * np.sin(omega * t))
           + (X * np.exp(1j * W * t)).real)
    np.testing.assert_allclose(h.alpha, ref, atol=2e-9 * a0)


@pytest.mark.parametrize("co_rotating", [True, False], ids=["co_rotating", "at_rest"])
@pytest.mark.parametrize("gravity_gradient", [True, False], ids=["gg", "aero"])
def test_coefficients_against_the_formulas(co_rotating, gravity_gradient):
    """d, d', k, the forcing and Hill's b over one orbit against tests/python/spec_reference.py,
    which computes them from the model's formulas with numpy and scipy's PchipInterpolator
    (vector derivation of the flow angle, not the engine's scalar g formulas). Both evaluate
    the same closed forms in double precision: agreement to 1e-13 relative (measured) is
    rounding; 1e-10 of each row's own scale catches any wrong term of d, d', k or the forcing
    (the co-rotation moves them by a few per cent). In b the d^2/4 term is ~1e-11 of b at the
    design point, below the tolerance: the d row checks it."""
    ref = Reference(co_rotating=co_rotating, gravity_gradient=gravity_gradient)
    model = dipte.make_model(co_rotating=co_rotating, gravity_gradient=gravity_gradient)
    assert model.period == pytest.approx(ref.period, rel=1e-14)
    t = np.linspace(0, ref.period, 1001)
    got, want = model.at_times(t), ref.coefficients(t)
    for name in ("damping", "damping_rate", "stiffness", "forcing", "hill", "gravity_stiffness", "gravity_forcing"):
        scale = np.max(np.abs(want[name])) if name not in ("gravity_stiffness", "gravity_forcing") or gravity_gradient else 1.0
        np.testing.assert_allclose(getattr(got, name), want[name], rtol=0, atol=1e-10 * scale, err_msg=name)
    np.testing.assert_allclose(got.alpha_moment, want["aero_stiffness"], rtol=1e-10)


def test_damping_rate_is_the_derivative_of_damping():
    """d'(t) against an eighth-order central difference of the engine's own d(t) (co-rotating
    air: the speed's derivative has the out-of-plane wind's term). d is only C1 in t (the
    profile's PCHIP has a jump of its second derivative at every 2 km node), so the times are
    those whose stencil (+- 4 h) stays inside one altitude interval of the table, where d is
    smooth: the truncation, h^8 |d^(9)| / 630, and the rounding, ~eps |d| / h, are then far
    below 1e-9 of max |d'|."""
    model = dipte.make_model()
    ref = Reference()
    h = 1.0
    t = np.linspace(0, model.period, 2001)
    node = lambda s: np.floor((ref.states(s)[1] - 6378.1363e3) / 2e3)  # the 2 km table interval
    t = t[node(t - 4 * h) == node(t + 4 * h)]
    assert t.size > 500
    weights = {1: 4 / 5, 2: -1 / 5, 3: 4 / 105, 4: -1 / 280}
    fd = sum(w * (model.at_times(t + j * h).damping - model.at_times(t - j * h).damping) for j, w in weights.items()) / h
    dd = model.at_times(t).damping_rate
    np.testing.assert_allclose(fd, dd, rtol=0, atol=1e-9 * np.max(np.abs(dd)))


def test_pitch_history_against_an_independent_integration():
    """The default model (co-rotating air, gravity gradient) over 2 orbits: CVODE Adams at
    rtol 1e-12 against a fixed-step RK4 written in spec_reference.py on the formulas'
    coefficients (not the engine's). alpha grows to ~1.5e3 rad (the gravity gradient's
    instability), so errors are relative to max |alpha|: RK4 at 512 steps per output agrees
    with 256 to 2e-10 of it, CVODE's global error is ~1e-10; 1e-8 leaves room for both. (The
    coefficients themselves are checked row by row in test_coefficients_against_the_formulas;
    this checks the integration of the engine's own right-hand side against them.)"""
    ref = Reference()
    model = dipte.make_model()
    t, alpha, rate = ref.pitch(math.radians(2), 0.0, 2 * ref.period, 80, 512)
    ours = dipte._core.simulate_pitch(model, math.radians(2), 0.0, t, tight())
    scale = np.max(np.abs(alpha))
    np.testing.assert_allclose(ours.alpha, alpha, rtol=0, atol=1e-8 * scale)
    np.testing.assert_allclose(ours.alpha_rate, rate, rtol=0, atol=1e-8 * np.max(np.abs(rate)))


def test_forcing_against_finite_differences(dipte_orbit):
    """kepler: -(d^2/dt^2) phi_v, phi_v = nu - gamma + pi/2; paper: (d^2/dt^2) of the
    paper's printed theta(nu) = arctan(-(cos nu + e cos 2nu) / (sin nu + e sin 2nu)),
    unwrapped (it is nu + gamma - pi/2 modulo pi)."""
    o, e, h = dipte_orbit, dipte_orbit.eccentricity, 2.0
    t = np.linspace(50, 3 * o.period, 301)
    grid = np.concatenate([t - 2 * h, t - h, t, t + h, t + 2 * h])
    nu = o.states(grid).true_anomaly
    phi = dipte.orbit.velocity_direction(e, nu).reshape(5, -1)
    theta = np.unwrap(np.arctan(-(np.cos(nu) + e * np.cos(2 * nu)) / (np.sin(nu) + e * np.sin(2 * nu))),
                      period=np.pi).reshape(5, -1)
    second = lambda f: (-f[0] + 16 * f[1] - 30 * f[2] + 16 * f[3] - f[4]) / (12 * h * h)
    s = o.states(t)
    kepler = dipte.model.forcing_acceleration("kepler", e, s.true_anomaly, s.true_anomaly_rate, s.true_anomaly_accel)
    paper = dipte.model.forcing_acceleration("paper", e, s.true_anomaly, s.true_anomaly_rate, s.true_anomaly_accel)
    # Stencil rounding ~ 16 eps |angle| / h^2 ~ 1e-14 rad/s^2 for angles up to 20 rad.
    np.testing.assert_allclose(-second(phi), kepler, atol=3e-14)
    np.testing.assert_allclose(second(theta), paper, atol=3e-14)
    assert np.max(np.abs(paper)) / np.max(np.abs(kepler)) == pytest.approx(3.0, abs=0.1)
    assert np.dot(kepler, paper) / np.dot(kepler, kepler) == pytest.approx(-3.0, abs=0.1)


def test_moments_follow_the_paper_equations(dipte_orbit):
    v, c = dipte.model.Vehicle(0.01, 0.1, 0.042), dipte.model.AeroCoefficients(-7.0, -3.0, -1.635)
    model = dipte.make_model(dipte_orbit, vehicle=v, coefficients=c)
    t = np.linspace(0, model.period, 101)
    m = model.at_times(t)
    env = dipte.orbit.sample_exact(dipte_orbit, dipte.orbit.DensityProfile.embedded(), t)
    Q = 0.5 * env.density * env.speed**2
    np.testing.assert_allclose(m.pitch_rate_moment, Q * 0.01 * 0.1**2 * -7.0 / (2 * 0.042 * env.speed), rtol=1e-13)
    np.testing.assert_allclose(m.alpha_rate_moment, Q * 0.01 * 0.1**2 * -3.0 / (2 * 0.042 * env.speed), rtol=1e-13)
    np.testing.assert_allclose(m.alpha_moment, Q * 0.01 * 0.1 * -1.635 / 0.042, rtol=1e-13)
    np.testing.assert_allclose(m.hill, -m.stiffness + m.damping_rate / 2 - m.damping**2 / 4, rtol=1e-12)


def test_fit_and_exact_sources_agree_on_coefficients(dipte_orbit):
    # Aerodynamics only: with the gravity gradient k crosses zero and a relative test of k
    # would measure the cancellation, not the fit.
    exact = dipte.make_model(dipte_orbit, source="exact", gravity_gradient=False)
    fit = dipte.make_model(dipte_orbit, source="fit", gravity_gradient=False)
    t = np.linspace(0, exact.period, 997)
    a, b = exact.at_times(t), fit.at_times(t)
    np.testing.assert_allclose(b.stiffness, a.stiffness, rtol=1e-4)
    np.testing.assert_allclose(b.forcing, a.forcing, atol=1e-6 * np.abs(a.forcing).max())


def test_golden_default_runs_same_as_cpp(golden):
    """The cross-layer regression values (the engine's own, as GoogleTest asserts them) and the
    independent *_reference values (tools/make_golden_values.py: the formulas by numpy/scipy,
    RK4) with the engine's accuracy at rtol 1e-10 as their tolerance."""
    for forcing, key in (("kepler", "pitch_kepler_final_alpha_rad"), ("none", "pitch_homogeneous_final_alpha_rad")):
        # The golden values are the atmosphere at rest's (tests/golden/values.txt).
        run = dipte.run_pitch(dipte.make_model(forcing=forcing, gravity_gradient=False, co_rotating=False))
        for name in (key, key + "_reference"):
            value, tol = golden(name)
            assert abs(run.alpha[-1] - value) <= tol, name
        assert run.history.stats.steps > 1000
    numbers = run.numbers()
    assert numbers["pointing_limit_deg"] == pytest.approx(1.0)
    assert len(numbers["max_abs_alpha_per_orbit_deg"]) == 50
    with pytest.warns(DeprecationWarning, match=r"PitchRun.figures\(\) is deprecated.*numbers\(\)"):
        assert run.figures() == numbers  # the old name, kept for a while


def test_fit_source_run_is_close_to_exact():
    exact = dipte.run_pitch(dipte.make_model(forcing="none", gravity_gradient=False), orbits=10)
    fit = dipte.run_pitch(dipte.make_model(forcing="none", source="fit", gravity_gradient=False), orbits=10)
    # Density fit error 4e-5 relative moves alpha by a small fraction of its 2-deg scale.
    assert np.max(np.abs(fit.alpha - exact.alpha)) < 1e-3 * math.radians(2) * 10


def test_bad_pitch_input(dipte_orbit):
    with pytest.raises(dipte.InputError, match=r"moment of inertia J \[kg m\^2\] must be > 0, got 0"):
        dipte.make_model(vehicle=dipte.model.Vehicle(inertia=0.0))
    with pytest.raises(dipte.InputError, match="C_ma must be finite"):
        dipte.make_model(coefficients=dipte.model.AeroCoefficients(cma=float("nan")))
    model = dipte.make_model()
    with pytest.raises(dipte.InputError, match="strictly increasing"):
        dipte._core.simulate_pitch(model, 0.03, 0.0, np.array([0.0, 10.0, 5.0]))
    with pytest.raises(dipte.InputError, match="number of orbits must be > 0"):
        dipte.run_pitch(model, orbits=0)
    with pytest.raises(dipte.InputError, match="relative tolerance rtol must be > 0"):
        dipte.pitch.IntegratorOptions(rtol=0.0)
    with pytest.raises(dipte.InputError, match="forcing must be 'kepler', 'paper' or 'none'"):
        dipte.make_model(forcing="gravity")
    with pytest.raises(dipte.errors.SolverError, match="CV_TOO_MUCH_WORK"):
        dipte.run_pitch(model, orbits=1, points_per_orbit=4, options=dipte.pitch.IntegratorOptions(max_steps=10))
    with pytest.raises(dipte.errors.SolverError):
        dipte.run_pitch(model, orbits=1, options=dipte.pitch.IntegratorOptions(rtol=1e-300, atol=1e-300))


def test_python_exception_in_coefficients_propagates():
    def bad(t):
        if t > 10:
            raise ZeroDivisionError("boom")
        return (0.0, -1e-3, 0.0)
    with pytest.raises(ZeroDivisionError, match="boom"):
        dipte.pitch.simulate_linear(bad, 0.01, 0.0, np.linspace(0, 100, 11))


def test_simulate_cli(tmp_path, capsys):
    from dipte import cli
    assert cli.main(["simulate", "--orbits", "2", "--compare", "--plot-dir", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "exact, kepler forcing" in out and "fit, kepler forcing" in out and "homogeneous" in out
    assert (tmp_path / "pitch_history.png").stat().st_size > 10_000
    assert (tmp_path / "phase_plane.png").stat().st_size > 10_000
    assert cli.main(["simulate", "--orbits", "1", "--inertia-kg-m2", "-1"]) == 1
