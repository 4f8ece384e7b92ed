"""Chaotic nonlinear pitch motion (docs/model.md, "Chaotic motion"): the engine's finite-time
Lyapunov exponent against scipy integrations written here from the model's formulas (the
gravity-gradient pitch equation on an eccentric orbit, psi'' = -(3 mu sigma / (2 r^3))
sin 2 (psi - nu), and a pendulum libration), the predictability horizon of the default run at
two tolerances on the command line, the verdict's figures and the report's section."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import dipte
from dipte import _core, cli

# The references below are written for the atmosphere at rest (the flow along the Kepler
# velocity, gamma its flight-path angle), as are the figures of docs/model.md's "Chaotic motion".
NO_AERO = dict(coefficients=dipte.model.AeroCoefficients(cmq=0, cmadot=0, cma=0), co_rotating=False)


def _reference_log_growth(orbit: dipte.Orbit, sigma: float, alpha0: float, orbits: int) -> np.ndarray:
    """ln |delta| at each orbit's end from t = 0 at apogee, delta(0) = (1, 0), norm
    sqrt(delta^2 + (delta' / n)^2): Kepler's nu' = n (1 + e cos nu)^2 / (1 - e^2)^(3/2),
    r = p / (1 + e cos nu), the pitch psi = alpha + phi_v (phi_v = nu - gamma + pi/2, phi_v' =
    nu' (1 + e cos nu) / (1 + e^2 + 2 e cos nu)) and M_gg / J = (3 mu sigma / (2 r^3)) sin 2 (alpha - gamma)
    = -(3 mu sigma / (2 r^3)) sin 2 (psi - nu)."""
    e, n, p, mu = orbit.eccentricity, orbit.mean_motion, orbit.semi_latus_rectum, _core.earth_mu

    def rhs(t, y):
        nu, psi, rate, d, drate = y
        r = p / (1 + e * math.cos(nu))
        g = 3 * mu * sigma / r ** 3
        return [n * (1 + e * math.cos(nu)) ** 2 / (1 - e * e) ** 1.5, rate, -0.5 * g * math.sin(2 * (psi - nu)),
                drate, -g * math.cos(2 * (psi - nu)) * d]

    nu_rate0 = n * (1 - e) ** 2 / (1 - e * e) ** 1.5
    y = [math.pi, alpha0 + 1.5 * math.pi, nu_rate0 * (1 - e) / (1 + e * e - 2 * e), 1.0, 0.0]
    out, total = [], 0.0
    for j in range(orbits):  # renormalised every orbit, as the engine does
        sol = solve_ivp(rhs, (j * orbit.period, (j + 1) * orbit.period), y, method="DOP853", rtol=1e-12, atol=1e-14)
        y = sol.y[:, -1].copy()
        norm = math.hypot(y[3], y[4] / n)
        total += math.log(norm)
        y[3:] /= norm
        out.append(total)
    return np.array(out)


def test_lyapunov_exponent_against_scipy_on_the_eccentric_gravity_gradient_equation():
    model = dipte.make_model(**NO_AERO)  # the default 700 x 200 km orbit and vehicle, no aerodynamics
    orbit = model.source.orbit
    sigma = (model.vehicle.inertia_zz - model.vehicle.inertia_xx) / model.vehicle.inertia
    options = dipte.pitch.IntegratorOptions(rtol=1e-12, atol=1e-14, max_steps=1000000)
    for alpha0, orbits in ((math.radians(2.0), 3), (math.radians(70.0), 4)):
        engine = dipte.nonlinear.nonlinear_lyapunov(model, alpha0, 0.0, orbits, options=options)
        reference = _reference_log_growth(orbit, sigma, alpha0, orbits)
        print(alpha0, engine.log_growth, reference)
        np.testing.assert_allclose(engine.end_orbits, np.arange(1, orbits + 1))
        # Two integrators at 1e-12 along the same motion (within its horizon): the logs agree to 1e-6.
        np.testing.assert_allclose(engine.log_growth, reference, rtol=1e-6, atol=1e-6)
        assert engine.exponent_per_orbit == pytest.approx(reference[-1] / orbits, rel=1e-6)


def test_regular_libration_against_scipy_and_its_log_t_over_t_decay():
    # Circular orbit, no aerodynamics: alpha'' = (3 sigma n^2 / 2) sin 2 alpha, a pendulum about the
    # radial attitude pi / 2; a 20 deg libration is regular.
    sigma = 0.841269841
    vehicle = dipte.model.Vehicle()
    mean = 0.5 * (vehicle.inertia_xx + vehicle.inertia_zz)
    vehicle = dipte.model.Vehicle(inertia_xx=mean - 0.5 * sigma * vehicle.inertia, inertia_zz=mean + 0.5 * sigma * vehicle.inertia)
    model = dipte.make_model(orbit=dipte.Orbit.from_altitudes_km(400, 400), vehicle=vehicle, **NO_AERO)
    n = model.source.orbit.mean_motion
    k = 3 * sigma * n * n
    alpha0, orbits = math.pi / 2 + math.radians(20), 30
    options = dipte.pitch.IntegratorOptions(rtol=1e-12, atol=1e-14, max_steps=1000000)
    engine = dipte.nonlinear.nonlinear_lyapunov(model, alpha0, 0.0, orbits, options=options)
    t_end = model.period * np.arange(1, orbits + 1)
    sol = solve_ivp(lambda t, y: [y[1], 0.5 * k * math.sin(2 * y[0]), y[3], k * math.cos(2 * y[0]) * y[2]],
                    (0, t_end[-1]), [alpha0, 0.0, 1.0, 0.0], t_eval=t_end, method="DOP853", rtol=1e-12, atol=1e-14)
    reference = np.log(np.hypot(sol.y[2], sol.y[3] / n))  # linear growth: no renormalisation needed
    np.testing.assert_allclose(engine.log_growth, reference, rtol=1e-7, atol=1e-7)
    # The exponent decays like ln(t) / t: ln |delta| - ln(t) stays below its first orbits' value.
    c = np.max(reference[:4] - np.log(np.arange(1, 5)))
    assert np.all(engine.log_growth[4:] <= np.log(np.arange(5, orbits + 1)) + c + 0.05)
    assert engine.exponent_per_orbit < (math.log(orbits) + c + 0.05) / orbits < 0.3


def _simulate_json(capsys, *extra) -> dict:
    assert cli.main(["simulate", "--nonlinear", "--no-co-rotation", "--orbits", "8", "--points-per-orbit", "100",
                     "--json", *extra]) == 0
    return _values(json.loads(capsys.readouterr().out)["nonlinear"])


def _values(node):
    """--json's {"value", "unit"} quantities (docs/cli.md) as their values."""
    if isinstance(node, dict):
        return node["value"] if set(node) == {"value", "unit"} else {k: _values(v) for k, v in node.items()}
    return [_values(v) for v in node] if isinstance(node, list) else node


def test_default_run_is_chaotic_and_its_horizon_reproducible_across_tolerances(capsys):
    coarse = _simulate_json(capsys, "--ensemble-perturbations", "1")
    fine = _simulate_json(capsys, "--rtol", "1e-12", "--atol", "1e-14", "--ensemble-perturbations", "1")
    a, b = coarse["predictability"], fine["predictability"]
    assert a["chaotic"] and b["chaotic"]
    assert a["horizon_orbits"] == pytest.approx(b["horizon_orbits"], rel=0.1)
    assert a["uncertainty"] == 1e-10 and a["threshold"] == 1.0 and a["fine_rtol"] == 1e-12
    assert a["horizon_s"] == pytest.approx(a["horizon_orbits"] * a["ftle_per_orbit"] / a["ftle_per_s"], rel=1e-12)
    # 8 orbits end within the horizon (about 16): the single run's figures are printed, and the
    # ensemble of a chaotic run beside them.
    assert not a["beyond_horizon"] and a["horizon_orbits"] > 8 and "full_turns" in coarse
    e = a["ensemble"]
    assert e["runs"] == 4 and e["rtols"] == [1e-9, 1e-10, 1e-11, 1e-12]
    t = e["full_turns"]
    assert t["min"] <= t["lower_quartile"] <= t["median"] <= t["upper_quartile"] <= t["max"]


def test_a_run_beyond_its_horizon_prints_the_ensemble_not_its_own_figures(capsys):
    assert cli.main(["simulate", "--nonlinear", "--no-co-rotation", "--orbits", "30", "--points-per-orbit", "50",
                     "--ensemble-perturbations", "1"]) == 0
    text = capsys.readouterr().out
    for part in ("FTLE", "predictability horizon", "separate by > 1 rad: at", "longer than its horizon",
                 "ensemble of 4 runs", "net full turns: min", "max |alpha| [deg]: min"):
        assert part in text, part
    nonlinear = text[text.index("nonlinear, C_m"):]
    assert "tumbles:" not in nonlinear and "librates about the flow" not in nonlinear
    # The same verdict from the API: a larger initial uncertainty (1e-4 rad) puts the horizon of an
    # 8-orbit run inside it.
    spec = dipte.config.model_from_config(dipte.Config().override("atmosphere.co_rotating=false"))
    v = dipte.nonlinear.nonlinear_verdict(spec, 2.0, 0.0, 8.0, 50, predictability=dipte.nonlinear.PredictabilityOptions(uncertainty=1e-4),
                                ensemble=dipte.nonlinear.EnsembleOptions(perturbations=1, rtols=[1e-9, 1e-10]))
    f = v.numbers()
    assert f["beyond_horizon"] and f["horizon_orbits"] < 8 and "single_run" not in f
    assert f["ensemble"]["runs"] == 2 and "over 2 nearby runs" in v.describe()


def test_verdict_of_a_regular_run_keeps_the_single_run_figures():
    config = dipte.Config()
    spec = dipte.config.model_from_config(config)
    v = dipte.nonlinear.nonlinear_verdict(spec.with_options(gravity_gradient=False), 2.0, 0.0, 3.0, 100)
    f = v.numbers()
    assert not v.chaotic and f["ensemble"] is None and f["separation_orbits"] is None
    assert f["single_run"] == v.run.numbers()
    assert "regular: FTLE" in v.describe() and "librates" in v.describe()
    assert "NonlinearVerdict(" in repr(v)
    # A wrapper of the engine's call: the same numbers.
    direct = _core.assess_nonlinear(v.run.model, math.radians(2.0), 0.0, 3.0, None, 100)
    assert direct.predictability.lyapunov.exponent_per_orbit == f["ftle_per_orbit"]
    assert "regular" in repr(direct) and "Predictability(regular" in repr(direct.predictability)


def test_ensemble_repr_and_bad_input():
    model = dipte.make_model()
    e = dipte.nonlinear.nonlinear_ensemble(model, 0.03, 0.0, 1.0, points_per_orbit=50,
                                 ensemble=dipte.nonlinear.EnsembleOptions(perturbations=2, rtols=[1e-9, 1e-10]))
    assert e.alpha0.shape == (4,) and "4 runs" in repr(e) and "EnsembleOptions(perturbations=2" in repr(e.options)
    assert dipte.nonlinear.five_number_summary(np.array([4.0, 1, 3, 2])).median == 2.5  # numpy's linear quantiles
    np.testing.assert_allclose([dipte.nonlinear.five_number_summary(e.max_abs_alpha).lower_quartile],
                               [np.quantile(e.max_abs_alpha, 0.25)], rtol=1e-15)
    with pytest.raises(dipte.InputError, match="uncertainty"):
        dipte.nonlinear.PredictabilityOptions(uncertainty=0.0)
    with pytest.raises(dipte.InputError, match="perturbations"):
        dipte.nonlinear.EnsembleOptions(perturbations=0)
    with pytest.raises(dipte.InputError, match="number of orbits"):
        dipte.nonlinear.nonlinear_lyapunov(model, 0.03, 0.0, 0.0)
    assert cli.main(["simulate", "--nonlinear", "--orbits", "1", "--ensemble-perturbations", "0"]) == 1
