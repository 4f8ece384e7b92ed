"""Roll-yaw verdicts beyond one point (docs/model.md, "Roll-yaw margins"; docs/uq.md, "Roll and
yaw"; docs/attitude.md, "The panel moment"): margins against a bisection written here on the
classes dipte.floquet.roll_yaw gives point by point and against the circular orbit's closed form, the
probability of roll-yaw stability against a Monte Carlo count written here, the three-axis run
with the panel moment, and the CLI's output."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import cli, floquet, uq

EXAMPLE = Path(__file__).resolve().parents[2] / "data" / "vehicle_3u_rear_panels.toml"


def circular(ixx: float, izz: float) -> dipte.ModelSpec:
    """A circular 400 km orbit in still air without aerodynamics, I_yy = 1 kg m^2."""
    spec = dipte.ModelSpec(apogee_km=400, perigee_km=400, co_rotating=False)
    return spec.with_values(cma=0.0, damping_sum=0.0, inertia=1.0, inertia_xx=ixx, inertia_zz=izz)


def debra_delp_stable(ixx: float, iyy: float, izz: float) -> bool:
    """The SPEC's closed form for the circular orbit's roll-yaw."""
    kr, ky = (iyy - izz) / ixx, (iyy - ixx) / izz
    return kr * ky > 0 and 1 + 3 * kr + kr * ky > 4 * math.sqrt(kr * ky)


def test_margin_against_the_closed_form_and_a_pointwise_bisection():
    ixx, izz = 2.0, 1.05  # I_yy the least: the DeBra-Delp region near k_R = 0-, k_Y = -1
    spec = circular(ixx, izz)
    lo, hi = izz, izz + 0.3
    assert debra_delp_stable(ixx, 1, lo) and not debra_delp_stable(ixx, 1, hi)
    while hi - lo > 1e-13:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if debra_delp_stable(ixx, 1, mid) else (lo, mid)
    exact = 0.5 * (lo + hi)

    def unstable(z):  # the class of one point, by the public point function
        model = dipte._core.make_pitch_model(spec.with_values(inertia_zz=z))
        return floquet.roll_yaw(model, reference="alpha_zero").classification == "unstable"

    a, b = izz, izz + 0.3
    while b - a > 1e-9:
        mid = 0.5 * (a + b)
        a, b = (mid, b) if not unstable(mid) else (a, mid)
    m = floquet.roll_yaw_margin(spec, "inertia_zz", 0.3, reference="alpha_zero", xtol=1e-9)
    assert m.design_class == "stable" and m.class_above == "unstable" and m.below is None
    assert m.above == pytest.approx(exact, abs=1e-6)
    assert m.above == pytest.approx(0.5 * (a + b), abs=2e-9)
    d = floquet.roll_yaw_margin_dict(m, "kg m^2")
    assert d["above"] == {"value": m.above, "unit": "kg m^2"} and d["below"]["value"] is None
    json.dumps(d)


def test_neutral_default_is_a_knife_edge_in_inertia_zz():
    spec = dipte.ModelSpec()
    m = floquet.roll_yaw_margin(spec, "inertia_zz", None, **floquet.ROLL_YAW_QUICK)
    assert m.design_class == "neutral" and m.reference == "periodic_motion"
    assert m.span == pytest.approx(0.3 * spec.vehicle.inertia_zz)
    # I_zz above I_yy is unstable at once (SPEC: 0.05 % above is): the boundary within xtol above.
    assert m.above is not None and 0 <= m.above - m.value <= 2e-3 * m.value
    assert floquet.roll_yaw(dipte._core.make_pitch_model(spec.with_values(inertia_zz=m.value * 1.01))
                            ).classification == "unstable"


def test_margin_search_on_a_damped_vehicle_ends_at_its_step_floor():
    # Damped, every lateral derivative non-zero, in still air (tests/python/test_pickle.py's
    # spec): the monodromy is hugely unstable and its invariants change by more than
    # max_invariant_step across any small step, where the search used to crawl at the bracket's
    # tolerance (span / tol analyses: not ended within a minute). It ends where the step
    # reaches its floor (span / min_samples / 4096), unresolved, in a few analyses; the claim
    # checked here on the classes and invariants dipte.floquet.roll_yaw gives point by point.
    spec = dipte.ModelSpec(apogee_km=650.0, perigee_km=230.0, inclination_deg=97.5, argument_of_perigee_deg=33.0,
                           vehicle=dipte.model.Vehicle(0.011, 0.12, 0.043, 0.0081, 0.0461),
                           coefficients=dipte.model.AeroCoefficients(cmq=-4.5, cmadot=-5.25, cma=-1.7, clbeta=-0.1,
                                                                     cnbeta=0.3, clp=-0.2, clr=0.05, cnp=-0.01,
                                                                     cnr=-0.4),
                           forcing="kepler", density_scale=1.25, co_rotating=False)
    span = 0.004
    m = floquet.roll_yaw_margin(spec, "inertia_zz", span, reference="alpha_zero")
    assert m.evaluations <= 2 * 14 + 1 and m.below is None and m.above is None
    floor = max(span / 16 / 4096, 1e-6 * m.value)
    for side, end, searched in ((-1, m.unresolved_below, m.searched_below), (1, m.unresolved_above, m.searched_above)):
        assert end == m.value == searched  # the first step's invariants already change too fast
        here, there = (floquet.roll_yaw(dipte.model.make_pitch_model(spec.with_values(inertia_zz=x)),
                                        reference="alpha_zero") for x in (end, end + side * floor))
        assert here.classification == there.classification == m.design_class == "unstable"
        assert max(abs(a - b) for a, b in zip(here.spectrum.invariants[:2], there.spectrum.invariants[:2])) > m.max_invariant_step
    text = floquet.format_roll_yaw_margin(floquet.roll_yaw_margin_dict(m, "kg m^2"))
    assert "ended unresolved" in text, text


def test_probability_of_roll_yaw_stability_against_a_monte_carlo_count():
    spec = dipte.ModelSpec()
    J = spec.vehicle.inertia
    inputs = [uq.distribution("inertia_zz", "uniform", low=0.845 * J, high=0.89 * J)]  # stable and unstable cells
    r = uq.probability_of_stability(inputs, model=spec, method="mc", samples=24, scramblings=4, indices=False,
                                    roll_yaw=True)
    values = r.samples[:, 0]
    classes = [floquet.roll_yaw(dipte._core.make_pitch_model(spec.with_values(inertia_zz=z))).classification
               for z in values]
    stable = sum(c in ("stable", "asymptotically_stable") for c in classes)
    not_unstable = sum(c != "unstable" for c in classes)
    hill = r.outcome("hill_stable")
    both = sum(c in ("stable", "asymptotically_stable") and h for c, h in zip(classes, hill))
    p = r.probability
    assert p["roll_yaw_stable"]["estimate"] == stable / len(values)
    assert p["roll_yaw_not_unstable"]["estimate"] == not_unstable / len(values)
    assert p["all_axes_stable"]["estimate"] == both / len(values)
    lo, hi = uq.wilson_interval(stable, len(values), 0.95)
    assert (p["roll_yaw_stable"]["low"], p["roll_yaw_stable"]["high"]) == pytest.approx((lo, hi))
    assert 0 < stable < len(values)  # both classes sampled
    counts = r.summary["roll_yaw"]["class_counts"]
    assert sum(counts.values()) == len(values) and counts["unstable"] == len(values) - not_unstable
    assert "P(roll yaw stable)" in uq.format_summary(r.summary)
    with pytest.raises(dipte.InputError, match="roll_yaw=True"):
        uq.probability_of_stability(inputs, model=spec, method="mc", samples=8, scramblings=2,
                                    indices=False).outcome("roll_yaw_stable")


def test_roll_yaw_samples_round_trip(tmp_path):
    spec = dipte.ModelSpec()
    inputs = [uq.distribution("inertia_zz", "uniform", low=0.99 * spec.vehicle.inertia, high=1.01 * spec.vehicle.inertia)]
    r = uq.probability_of_stability(inputs, model=spec, method="mc", samples=4, scramblings=2, indices=False,
                                    roll_yaw=True)
    path = tmp_path / "run.npz"
    r.save(npz=path)
    back = uq.UqResult.load_npz(path)
    np.testing.assert_array_equal(back.roll_yaw["classes"], r.roll_yaw["classes"])
    np.testing.assert_array_equal(back.outcome("roll_yaw_stable"), r.outcome("roll_yaw_stable"))


def geometry_spec(tmp_path) -> dipte.ModelSpec:
    config = tmp_path / "geometry.toml"
    config.write_text(f'[aero]\nmodel = "geometry"\nvehicle = "{EXAMPLE}"\n')
    return dipte._core.model_from_config(dipte.load_config(str(config)))


def test_three_axis_run_of_a_geometry_takes_the_panel_moment(tmp_path):
    spec = geometry_spec(tmp_path)
    run = dipte.attitude.attitude_run(spec, orbits=0.2, roll0_deg=0.5, pitch0_deg=1.0, points_per_orbit=40)
    assert run.history.moment_model == "panels" and run.inputs["moment_curve"] == "panels"
    assert "panel moment" in run.label
    # The torque at a state is the panel model's with the geometry, the derivatives' without.
    model = dipte._core.make_pitch_model(spec.with_options(forcing="kepler"))
    y = np.concatenate([run.quaternion[5], np.radians(run.rate_deg_s[5])])
    _, panel = dipte._core.attitude_torque(model, None, run.time[5], y, spec.geometry)
    _, linear = dipte._core.attitude_torque(model, None, run.time[5], y)
    assert np.linalg.norm(panel - linear) < 0.2 * np.linalg.norm(linear)
    assert not np.array_equal(panel, linear)


def test_floquet_margins_json_and_text_carry_roll_yaw(capsys, monkeypatch):
    # The searches' cost is not this test's: one roll-yaw parameter at the quick settings, narrow pitch spans.
    monkeypatch.setattr(cli, "roll_yaw_margins", lambda spec, curve: floquet.roll_yaw_margins(spec, curve, ("inertia_zz",),
                                                                                              quick=True))
    spans = ["--cma-span", "0.05", "--damping-span", "1", "--inertia-span", "0.001"]
    assert cli.main(["floquet", "--margins", "--json", *spans]) == 0
    out = json.loads(capsys.readouterr().out)
    m = out["roll_yaw_margins"]["inertia_zz"]
    assert m["design_class"] == "neutral" and m["above"]["unit"] == "kg m^2" and m["above"]["value"] is not None
    assert "margin_cma" in out  # beside pitch's
    text = floquet.format_roll_yaw_margin(m)
    assert text.startswith("  roll-yaw margin in inertia_zz (about the periodic motion, neutral at 0.042 kg m^2)")
    assert "nearest unstable value below at" in text
