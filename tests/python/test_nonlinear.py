"""dipte.simulate_nonlinear (docs/model.md, "Beyond small angles") through the bindings: the
same numbers as the engine's call, a closed-form pendulum period (scipy's K) and bad input."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import ellipk

import dipte
from dipte import _core


def _circular(sigma: float, **kwargs):
    vehicle = dipte.model.Vehicle()
    mean = 0.5 * (vehicle.inertia_xx + vehicle.inertia_zz)
    vehicle = dipte.model.Vehicle(inertia_xx=mean - 0.5 * sigma * vehicle.inertia, inertia_zz=mean + 0.5 * sigma * vehicle.inertia)
    # The atmosphere at rest: the references assume the circular orbit's constant q and phi_v' = n.
    return dipte.make_model(orbit=dipte.Orbit.from_altitudes_km(400, 400), vehicle=vehicle, co_rotating=False, **kwargs)


def test_wrapper_is_the_engine_and_matches_the_libration_period():
    sigma = 0.841269841
    model = _circular(sigma, coefficients=dipte.model.AeroCoefficients(cmq=0, cmadot=0, cma=0))
    amplitude = math.radians(40)
    options = dipte.pitch.IntegratorOptions(rtol=1e-12, atol=1e-15, max_steps=1000000)
    h = dipte.simulate_nonlinear(model, math.pi / 2 + amplitude, 0.0, 4, points_per_orbit=4000, options=options)
    direct = _core.simulate_nonlinear(model, math.pi / 2 + amplitude, 0.0, 4, None, 4000, options)
    np.testing.assert_array_equal(h.alpha, direct.alpha)  # a thin wrapper: the same bits
    assert h.motion == "other_attitude" and h.full_turns == 0 and h.moment_model == "small_angle"
    beta = np.asarray(h.alpha) - math.pi / 2
    t = np.asarray(h.time)
    i = np.flatnonzero((beta[:-1] < 0) & (beta[1:] >= 0))
    up = t[i] - beta[i] * (t[i + 1] - t[i]) / (beta[i + 1] - beta[i])
    omega0 = model.source.orbit.mean_motion * math.sqrt(3 * sigma)
    expected = 4 * ellipk(math.sin(amplitude) ** 2) / omega0
    # CVODE at rtol 1e-12 and interpolated crossings: 1e-9 in the C++ test; 1e-8 allowed.
    assert (up[-1] - up[0]) / (up.size - 1) == pytest.approx(expected, rel=1e-8)
    assert "other_attitude" in repr(h) and " deg" in repr(h)


def test_curve_from_a_database_like_object_and_tumbling():
    model = _circular(0.0, coefficients=dipte.model.AeroCoefficients(cmq=0, cmadot=0, cma=-1.635), gravity_gradient=False)

    class Database:  # what dipte.aero.aero_database returns: alpha_deg [deg] and moment [-]
        alpha_deg = np.linspace(-180, 180, 361)
        moment = -1.635 * np.sin(np.radians(alpha_deg))

    curve = dipte.nonlinear.moment_curve(Database())
    assert curve.value(0.3) == pytest.approx(-1.635 * math.sin(0.3), rel=1e-8)  # spline at 1 deg: 2e-10
    # A rate well above the pendulum's separatrix 2 omega_0: it tumbles forwards.
    ma = model.at_times(np.array([0.0])).alpha_moment[0]  # M_a [1/s^2], constant on a circular orbit
    omega0 = math.sqrt(-ma)
    options = dipte.pitch.IntegratorOptions(rtol=1e-12, atol=1e-15, max_steps=1000000)
    h = dipte.simulate_nonlinear(model, 0.0, 4 * omega0, 2, curve=Database(), options=options)
    assert h.motion == "tumbles" and h.moment_model == "curve" and h.full_turns > 0
    assert h.full_turns == round(h.alpha[-1] / (2 * math.pi))
    # alpha'' = M_a sin alpha conserves E = alpha'^2 / 2 + M_a cos alpha; the spline's 2e-10 error
    # in C_m and CVODE's ~1e-11 bound the drift well below 1e-8 of E.
    alpha, rate = np.asarray(h.alpha), np.asarray(h.alpha_rate)
    energy = 0.5 * rate**2 + ma * np.cos(alpha)
    assert np.max(np.abs(energy - energy[0])) < 1e-8 * abs(energy[0])


def test_bad_input():
    model = dipte.make_model()
    with pytest.raises(dipte.InputError, match="full circle"):
        dipte.nonlinear.moment_curve((np.radians(np.linspace(-170, 170, 35)), np.zeros(35)))
    with pytest.raises(dipte.InputError, match="number of orbits"):
        dipte.simulate_nonlinear(model, 0.01, 0.0, 0)
    with pytest.raises(dipte.InputError, match="kepler"):
        dipte.simulate_nonlinear(dipte.make_model(forcing="paper"), 0.01, 0.0, 1)
    with pytest.raises(dipte.InputError, match="moment curve must be"):
        dipte.simulate_nonlinear(model, 0.01, 0.0, 1, curve=3.0)


def test_moment_curve_choice():
    """aero.moment_curve: linear (C_ma alpha) or a plate behind the centre of mass, C_m =
    C_ma sin alpha max(cos alpha, 0), against its closed form; a geometry's own curve wins, and
    naming a curve with a geometry, or an unknown one, is an error."""
    import math
    from dipte import _core
    from dipte.nonlinear import curve_for
    cma = -1.635
    plate = _core.plate_moment_curve(cma)
    for a in np.linspace(-math.pi, math.pi, 97):
        assert plate.value(a) == pytest.approx(cma * math.sin(a) * max(math.cos(a), 0.0), abs=1e-6)
    assert plate.slope(0.0) == pytest.approx(cma, rel=1e-6)
    spec = _core.ModelSpec()
    assert curve_for(spec, "linear") == (None, "linear")
    assert curve_for(spec, "plate")[1] == "plate"
    with pytest.raises(dipte.InputError, match="moment curve must be 'linear' or 'plate'"):
        curve_for(spec, "sphere")
    assert _core.parse_config("[aero]\nmoment_curve = 'plate'\n").aero_moment_curve == "plate"
    assert _core.Config().aero_moment_curve == "linear"
    with pytest.raises(dipte.InputError, match="aero.moment_curve"):
        _core.parse_config("[aero]\nmoment_curve = 'sphere'\n")
    with pytest.raises(dipte.InputError, match="aero.moment_curve is given"):  # the vehicle has its own curve
        _core.check_config(_core.parse_config(
            "[aero]\nmodel = 'geometry'\nvehicle = 'data/vehicle_3u_rear_panels.toml'\nmoment_curve = 'plate'\n"))
    # Small amplitude: the two curves agree (C_m = C_ma alpha to second order).
    runs = [dipte.nonlinear.nonlinear_run(spec.with_values(cma=-100.0), 0.1, 0.0, 1.0, moment_curve=m) for m in ("linear", "plate")]
    assert np.max(np.abs(runs[0].history.alpha - runs[1].history.alpha)) < 1e-3 * np.max(np.abs(runs[0].history.alpha))
