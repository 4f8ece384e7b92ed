"""aero.model = "geometry" (docs/aero.md, "Coupling into the pitch model"): `dipte analyze` on the
shipped 3U vehicle end to end, the coefficients against the aero API computed independently at
the same flow, the inertias against the mass model, the C++ and Python names, the nonlinear
motion on the command line, and bad input."""
from __future__ import annotations

import contextlib
import io
import json
import math
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import _core, aero, cli

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "data" / "vehicle_3u_rear_panels.toml"
GEOMETRY = ["--set", "aero.model=geometry", "--set", f"aero.vehicle={json.dumps(str(EXAMPLE))}"]


def geometry_config(**overrides):
    config = dipte.Config().override("aero.model=geometry").override(f"aero.vehicle={json.dumps(str(EXAMPLE))}")
    for key, value in overrides.items():
        config = config.override(f"{key}={value}")
    return config


@pytest.fixture(scope="module")
def spec():
    return dipte.config.model_from_config(geometry_config())


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """`dipte analyze --quick` with the geometry, through the command line (one run: ~10 s)."""
    out = tmp_path_factory.mktemp("geometry") / "report"
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        assert cli.main(["analyze", "--quick", "--quiet", "-o", str(out), *GEOMETRY]) == 0
    return out, json.loads((out / "results.json").read_text()), printed.getvalue()


def test_analyze_reports_the_vehicle_its_verdict_and_its_nonlinear_motion(report, spec):
    out, R, printed = report
    g = R["geometry"]
    # The report's design point is the geometry's, and so is every number built from it.
    assert R["design_point"]["aero_model"] == "geometry"
    assert R["design_point"]["cma"]["value"] == spec.coefficients.cma == g["cma"]["value"]
    assert R["design_point"]["damping_sum"]["value"] == spec.coefficients.damping_sum == g["damping_sum"]["value"]
    assert R["design_point"]["inertia"]["value"] == spec.vehicle.inertia == g["inertia"]["value"]
    assert g["cmadot"]["value"] == 0.0 and g["trim_alpha"]["value"] == 0.0 and g["trim_stable"] is True
    fast = dipte.analyze_point(dipte.model.make_pitch_model(spec.with_options(forcing="none")))
    assert R["floquet"]["phi"]["value"] == fast.phi  # the Floquet result is the geometry model's
    assert R["floquet"]["hill_class"] == fast.hill.classification
    # The nonlinear motion is the engine's on the geometry's C_m(alpha), from the configured state.
    verdict = dipte.nonlinear.nonlinear_verdict(spec, 2.0, 0.0, 5.0, 400)
    run = verdict.run
    n = R["nonlinear"]
    assert n["moment_model"] == "curve" and n["chaotic"] == verdict.chaotic
    assert n["ftle"]["value"] == verdict.numbers()["ftle_per_orbit"]
    if verdict.chaotic:  # the ensemble's distribution
        assert n["ensemble"]["runs"]["value"] == 12
        assert n["ensemble"]["max_abs_alpha"]["max"]["value"] == pytest.approx(
            math.degrees(verdict.assessment.ensemble.max_abs.max), rel=1e-15)
    else:
        assert "ensemble" not in n
    if verdict.numbers()["beyond_horizon"]:  # no single-run figures
        assert n["motion"] == "chaotic" and "full_turns" not in n and "max_abs_alpha" not in n
    else:
        assert n["motion"] == run.history.motion
        assert n["full_turns"]["value"] == run.history.full_turns
        assert n["max_abs_alpha"]["value"] == pytest.approx(math.degrees(run.history.max_abs_alpha), rel=1e-15)
    assert n["summary"] == verdict.describe()
    # The variation along the orbit: perigee first, apogee last, each C_ma the engine's there.
    samples = g["along_orbit"]
    assert len(samples) == 9 and samples[0]["cma"]["value"] == g["cma"]["value"]
    assert samples[0]["altitude"]["value"] == pytest.approx(200, abs=1e-9)
    assert samples[-1]["altitude"]["value"] == pytest.approx(700, abs=1e-9)
    assert 0 < g["cma_variation"]["value"] < 0.01
    # The flow along the orbit is the atmosphere's, and the report says so: T and M at each point are
    # the profile's there, C_D at the trim is reported with its change.
    assert g["flow_source"] == "profile" and g["flow_origin"] == "the density profile 'embedded:mean'"
    profile = dipte.orbit.DensityProfile.embedded()
    for row, sample in zip(samples, spec.geometry.along_orbit):
        assert row["temperature"]["value"] == profile.temperature(sample.altitude) == sample.flow.temperature
        assert row["molar_mass"]["value"] == profile.molar_mass(sample.altitude)
        assert row["cd"]["value"] == sample.drag
    assert samples[-1]["temperature"]["value"] > samples[0]["temperature"]["value"]  # hotter at apogee
    assert 0 < g["cd_variation"]["value"] < 0.2
    # The command's own summary says it too.
    line = next(x for x in printed.splitlines() if x.startswith("geometry: "))
    assert f"C_ma = {g['cma']['value']:.6g} /rad" in line and "T and M from the density profile 'embedded:mean'" in line
    assert f"C_D by {100 * g['cd_variation']['value']:.2f} %" in line
    page = (out / "report.html").read_text()
    for part in ('id="geometry"', 'id="nonlinear"', "Trims at perigee", "Along the orbit", "Linear verdict",
                 verdict.describe(), "T and M from the density profile &#x27;embedded:mean&#x27;", "<th>C_D</th>"):
        assert part in page, part
    assert (out / "aero_curve.png").stat().st_size > 0 and (out / "nonlinear_pitch.png").stat().st_size > 0
    # inputs.toml reproduces the model from a copy of the vehicle file.
    inputs = dipte.load_config(str(out / "inputs.toml"))
    assert Path(inputs.aero_vehicle) == (out / "vehicle-vehicle_3u_rear_panels.toml").resolve()
    again = dipte.config.model_from_config(inputs)
    assert again.coefficients.cma == spec.coefficients.cma and again.vehicle.inertia == spec.vehicle.inertia


def _profile_row(h_km: float) -> tuple:
    """T [K] and M [kg/mol] of the embedded mean profile's data file at a node, read here."""
    text = (ROOT / "data" / "density_nrlmsise00_f107_150.txt").read_text().splitlines()
    row = next(line.split() for line in text if line[:1].isdigit() and float(line.split()[0]) == h_km)
    return float(row[2]), float(row[3])


def test_cma_and_cmq_equal_the_aero_api_at_the_same_flow(spec):
    """The aero API's database (the `dipte aero` path) at the perigee flow written out here, V from
    vis-viva and T, M from the profile's data file at 200 km, gives the coefficients the model
    took; the speed ratio s = V / sqrt(2 R T / M) by hand."""
    # The references take V from vis-viva: the atmosphere at rest.
    spec = dipte.config.model_from_config(geometry_config(**{"atmosphere.co_rotating": "false"}))
    mu, R = dipte.orbit.earth_mu, dipte.orbit.earth_radius
    rp, ra = R + 200e3, R + 700e3
    vp = math.sqrt(mu * (2 / rp - 1 / (0.5 * (ra + rp))))
    tp, mp = _profile_row(200.0)
    g = spec.geometry
    assert g.flow_source == "profile" and g.flow_origin == "the density profile 'embedded:mean'"
    # 200 km is a node: the interpolant gives the tabulated value, up to the slope times the
    # orbit altitude's ~1e-9 m of rounding (1e-13 relative at most).
    assert g.options.flow.temperature == pytest.approx(tp, rel=1e-13)
    assert g.options.flow.molar_mass == pytest.approx(mp, rel=1e-13)
    assert g.speed_ratio == pytest.approx(vp / math.sqrt(2 * 8.31446261815324 * tp / mp), rel=1e-13)
    db = aero.aero_database(aero.load_vehicle(EXAMPLE), flow=dict(speed=vp, temperature=tp, molar_mass=mp))
    # Kepler's state at perigee and vis-viva agree to rounding (1e-16 relative in V); C_ma moves
    # with V, T and M by about 1e-3 per 1 %: 1e-12 relative leaves room for nothing else.
    assert spec.coefficients.cma == pytest.approx(db.cma, rel=1e-12)
    assert spec.coefficients.cmq == pytest.approx(db.cmq, rel=1e-12)
    apogee = g.along_orbit[-1]
    va = math.sqrt(mu * (2 / ra - 1 / (0.5 * (ra + rp))))
    ta, ma = _profile_row(700.0)
    db_a = aero.aero_database(aero.load_vehicle(EXAMPLE), alpha_deg=[-1.0, 0.0, 1.0],
                              flow=dict(speed=va, temperature=ta, molar_mass=ma))
    assert apogee.trim.moment_slope == pytest.approx(db_a.cma, rel=1e-12)
    assert apogee.drag == pytest.approx(db_a.drag[1], rel=1e-12)
    # The Python layer's reading of the same curve: the same trims and the same C_ma.
    same = aero.coupling_database(spec.geometry)
    assert same.cma == spec.coefficients.cma and same.trims == db.trims
    np.testing.assert_allclose(same.moment, db.moment, rtol=0, atol=1e-12 * np.abs(db.moment).max())


def test_a_two_column_profile_leaves_the_vehicle_files_flow(tmp_path):
    """Without T and M columns the coupling takes the vehicle file's [flow] (1000 K, 0.016 kg/mol)
    and says so; the coefficients are then the aero API's at the vehicle file's T and M."""
    p = dipte.orbit.DensityProfile.embedded()
    f = tmp_path / "two.txt"
    f.write_text("".join(f"{h / 1e3:.1f} {r!r}\n" for h, r in zip(p.altitudes, p.densities)))
    g = dipte.config.model_from_config(geometry_config(**{"atmosphere.profile": json.dumps(str(f))})).geometry
    assert g.flow_source == "vehicle" and "has no temperature and molar mass columns" in g.flow_origin
    assert (g.options.flow.temperature, g.options.flow.molar_mass) == (1000.0, 0.016)
    db = aero.aero_database(aero.load_vehicle(EXAMPLE), flow=dict(speed=g.options.flow.speed))
    assert g.coefficients.cma == pytest.approx(db.cma, rel=1e-12)
    assert [s.flow.temperature for s in g.along_orbit] == [1000.0] * len(g.along_orbit)


def test_inertias_equal_the_mass_model(spec):
    v = aero.load_vehicle(EXAMPLE).pitch_vehicle()
    assert (spec.vehicle.inertia, spec.vehicle.inertia_xx, spec.vehicle.inertia_zz) == \
        (v.inertia, v.inertia_xx, v.inertia_zz)
    mass = spec.geometry.mass
    assert spec.vehicle.inertia == np.asarray(mass.inertia)[1, 1] and mass.mass == pytest.approx(4.0, rel=1e-15)
    assert (spec.vehicle.reference_area, spec.vehicle.reference_length) == (0.01, 0.1)


def test_the_cpp_and_python_layers_use_the_same_names():
    keys = dict(dipte.config.config_keys())
    config = geometry_config(**{"atmosphere.co_rotating": "false"})  # C_ma = -25.40 at the still-air V
    for key in ("aero.model", "aero.vehicle", "aero.ray_cast_shadows", "aero.back_face_flux", "aero.orbit_samples",
                "aero.moment_curve"):
        assert key in keys
        assert hasattr(config, key.replace(".", "_")), key
    # The keys the geometry supplies are the registry's [vehicle] and [coefficients] keys, and
    # the nonlinear model's moment curve (the vehicle's own).
    registry = sorted(p.config_key for p in dipte.model.parameters() if p.config_key.split(".")[0] in ("vehicle", "coefficients"))
    assert sorted(_core.geometry_keys()) == sorted(registry + ["aero.moment_curve"])
    g = dipte.config.model_from_config(config).geometry
    assert isinstance(g, _core.aero.GeometryCoupling) and g.coupling.orbit_samples == config.aero_orbit_samples
    assert dipte.config.model_from_config(dipte.Config()).geometry is None
    assert f"coefficients and inertias from the geometry of {EXAMPLE}" in repr(config) and "C_ma=" not in repr(config)
    assert "vehicle_3u_rear_panels.toml" in repr(g) and "C_ma=-25.40" in repr(g)


def test_nonlinear_run_is_the_engine_on_the_geometry_curve(spec):
    run = dipte.nonlinear.nonlinear_run(spec, 2.0, 0.0, 1.0, 200)
    model = dipte.model.make_pitch_model(spec.with_options(forcing="kepler"))
    curve = _core.MomentCurve(spec.geometry.curve.alpha, spec.geometry.curve.moment)
    direct = _core.simulate_nonlinear(model, math.radians(2.0), 0.0, 1.0, curve, 200, dipte.pitch.IntegratorOptions())
    np.testing.assert_array_equal(run.history.alpha, direct.alpha)  # the same bits
    assert run.history.moment_model == "curve"
    assert dipte.nonlinear.nonlinear_run(dipte.config.model_from_config(dipte.Config()), 2.0, 0.0, 0.2, 50).history.moment_model \
        == "small_angle"


def test_simulate_nonlinear_on_the_command_line(capsys, tmp_path, spec):
    assert cli.main(["simulate", "--nonlinear", "--orbits", "1", "--points-per-orbit", "200", "--json", *GEOMETRY]) == 0
    out = json.loads(capsys.readouterr().out)
    verdict = dipte.nonlinear.nonlinear_verdict(spec, 2.0, 0.0, 1.0, 200)
    run = verdict.run
    assert out["nonlinear"]["moment_model"] == "curve"
    assert out["nonlinear"]["predictability"]["chaotic"] == verdict.chaotic
    if not verdict.numbers()["beyond_horizon"]:  # beyond it, the single run's figures are not printed
        assert out["nonlinear"]["motion"] == run.history.motion
        assert out["nonlinear"]["max_abs_alpha"] == {"value": math.degrees(run.history.max_abs_alpha), "unit": "deg"}
    assert out["linear"][0]["label"] == "exact, kepler forcing"
    assert cli.main(["simulate", "--nonlinear", "--orbits", "0.5", "--quiet", "--plot-dir", str(tmp_path)]) == 0
    text = capsys.readouterr().out
    assert "nonlinear, C_m = C_ma alpha" in text and (tmp_path / "nonlinear_pitch.png").exists()


@pytest.mark.parametrize("argv, expected", [
    (["--set", "aero.model=wing"], "aero.model = 'wing' is not one of coefficients, geometry"),
    (["--set", "aero.model=geometry"], "aero.model = 'geometry' needs aero.vehicle"),
    (["--set", "aero.model=geometry", "--set", "aero.vehicle=missing.toml"],
     "aero.vehicle = 'missing.toml': cannot open vehicle file 'missing.toml'"),
    ([*GEOMETRY, "--cma", "-3"], "coefficients.cma is given (override 'coefficients.cma=-3.0')"),
    ([*GEOMETRY, "--set", "vehicle.inertia_kg_m2=0.05"], "vehicle.inertia_kg_m2 is given"),
    (["--set", f"aero.vehicle={json.dumps(str(EXAMPLE))}"], "aero.model = 'coefficients' does not use it"),
])
def test_bad_input_names_the_key_and_value(capsys, argv, expected):
    assert cli.main(["floquet", *argv]) == 1
    assert expected in capsys.readouterr().err


def test_a_vehicle_file_error_names_the_key_and_the_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[[box]]\nsize_m = [0.34, 0.1]\nmass_kg = 1.0\n")
    with pytest.raises(dipte.InputError, match=r"aero.vehicle = '.*bad.toml': .*bad.toml, line 2: \[\[box\]\].size_m "
                                               r"must be an array of 3 finite numbers"):
        dipte.config.check_config(dipte.Config().override("aero.model=geometry").override(f"aero.vehicle={json.dumps(str(bad))}"))


def test_a_chart_over_geometric_axes_is_the_engines(spec):
    """Chart axes in geometric quantities (docs/aero.md), through the Python API to the engine's
    GeometryFamily: the cell at the vehicle file's own hinge angle (30 deg), alpha_E (1) and no
    offset is the design point, bit for bit (the C++ tests compare other values with single runs)."""
    design = _core.sweep_dipte(_core.DipteChartSpec(axes=[dipte.chart.SweepAxis("cma", [spec.coefficients.cma])], model=spec))
    for name, value in (("hinge_angle_deg", 30.0), ("energy_accommodation", 1.0), ("com_offset_x_m", 0.0)):
        chart = _core.sweep_dipte(_core.DipteChartSpec(axes=[dipte.chart.SweepAxis(name, [value])], model=spec))
        assert chart["phi"][0] == design["phi"][0], name
    with pytest.raises(dipte.InputError, match="needs aero.model = 'geometry'"):
        _core.chart_spec(dipte.Config().override("sweep.axes=[{name='hinge_angle_deg', start=0, stop=60, num=3}]"))
    config = geometry_config(**{"sweep.axes": "[{name='com_offset_x_m', start=-0.02, stop=0.02, num=3}]"})
    chart = _core.sweep_dipte(_core.chart_spec(config, spec))
    assert len(chart["phi"]) == 3 and np.all(np.isfinite(chart["phi"]))
