"""The reprs of the main classes show their key values with units, and no class of the public
API falls back to '<... object at 0x...>'."""
from __future__ import annotations

import re

import pytest

import dipte


@pytest.fixture(scope="module")
def objects():
    model = dipte.make_model(co_rotating=False)  # the numbers below are the atmosphere at rest's
    return {
        "spec": dipte.ModelSpec(),
        "parameter": dipte.model.parameter("inertia"),
        "orbit": dipte.Orbit.from_altitudes_km(700, 200),
        "profile": dipte.orbit.DensityProfile.embedded("mean"),
        "vehicle": dipte.model.Vehicle(),
        "coefficients": dipte.model.AeroCoefficients(),
        "model": model,
        "fast": dipte.floquet.FastOptions(),
        "cvode": dipte.pitch.IntegratorOptions(),
        "floquet": dipte.analyze_point(model),
        "floquet_aero": dipte.analyze_point(dipte.make_model(gravity_gradient=False, co_rotating=False)),
        "margin": dipte.stability_margin(model, "inertia", 0.01),
        "axis": dipte.axis("cma", -10, 0, 11),
        "config": dipte.Config(),
        "chart": dipte.stability_chart([dipte.axis("cma", -3, -1, 4), dipte.axis("inertia", 0.02, 0.06, 3)]),
        "run": dipte.run_pitch(model, orbits=1, points_per_orbit=50, label="exact, kepler"),
    }


EXPECTED = {
    "spec": ["inertia=0.042 kg m^2", "reference_area=0.01 m^2", "cma=-1.635", "apogee_km=700", "profile=embedded:mean",
             "gravity_gradient=True"],
    "parameter": ["inertia: J [kg m^2]", "> 0", "default 0.042 kg m^2"],
    "orbit": ["apogee 700 km", "perigee 200 km", "e = 0.0366132", "T = 5615.187"],
    "profile": ["embedded:mean", "100 to 1000 km", "451 points", "pchip in log rho"],
    "vehicle": ["J=0.042 kg m^2", "S_ref=0.01 m^2", "l_ref=0.1 m", "sigma=0.84126"],
    "coefficients": ["cma=-1.635", "cmq=-10"],
    "model": ["exact source", "T=5615.187", " s,", "J=0.042 kg m^2", "C_ma=-1.635"],
    "fast": ["FastOptions(theta=0.25, min_steps=64, error_estimate=True)"],
    "cvode": ["IntegratorOptions(method='adams', rtol=1e-10, atol=1e-12, max_steps=100000)"],
    "floquet": ["period_doubling", "phi = -128.4575", "max |lambda_D| = 256.909", "per period",
                "not asymptotically stable", "error estimate"],
    "floquet_aero": ["stable", "phi = 0.98689", "(asymptotically stable)"],
    "margin": ["inertia = 0.042 kg m^2", "below 0.03665", "kg m^2, above 0.04737", "within +- 0.01 kg m^2"],
    "axis": ["SweepAxis('cma', 11 values from -10 to 0)"],
    "config": ["orbit 700 x 200 km", "profile mean", "J=0.042 kg m^2", "axes cma (101) x damping_sum (101)"],
    "chart": ["cma [-] -3..-1 (4) x inertia [kg m^2] 0.02..0.06 (3)", "12 cells", " %", " threads"],
    "run": ["'exact, kepler'", "1 orbits", "final alpha", " deg", "pointing NOT met", "CVODE steps"],
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_repr_shows_key_values_with_units(objects, name):
    text = repr(objects[name])
    for part in EXPECTED[name]:
        assert part in text, (part, text)


def test_hill_spectrum_repr_by_class(objects):
    assert "elliptic" in repr(objects["floquet_aero"].hill)
    # The lifted rotation number of the aerodynamics-only point: 8 - arccos(phi) / pi with
    # phi = 0.98689 (in the band 7 < rho < 8), and the odd integer 7 where phi = -128.46.
    assert "rotation number 7.9484015" in repr(objects["floquet_aero"])
    assert "rotation number 7 half-turns" in repr(objects["floquet"])
    assert "exponent 0.000988164" in repr(objects["floquet"].hill)


def test_results_and_report_reprs(tmp_path):
    results = dipte.report.Results({"floquet": {"hill_class": "stable", "phi": {"value": 0.5, "unit": "-"},
                                         "damped_spectral_radius": {"value": 0.99, "unit": "per orbit"}}}, {}, None)
    assert repr(results) == "Results(stable, phi = 0.5, max |lambda_D| = 0.99 per orbit; 0 figures to draw)"
    report = dipte.report.Report(results.numbers, {"a": tmp_path / "a.png"}, tmp_path, tmp_path / "report.html", 1.25)
    assert repr(report) == (f"Report({tmp_path / 'report.html'}, stable, phi = 0.5, max |lambda_D| = 0.99 per orbit; "
                            "1 figures, 1.2 s)")


def test_no_public_object_falls_back_to_the_default_repr(objects):
    for name, obj in objects.items():
        assert not re.search(r"object at 0x[0-9a-f]+", repr(obj)), (name, repr(obj))
