"""The package's namespace: the top level holds the entry points (dipte.__all__) and the
public submodules, nothing else; every name that used to be at the top level still works
there, with a DeprecationWarning that names its new place (or, for a duplicate, what to use
instead), and is the object its new place holds."""
from __future__ import annotations

import importlib
import re
import subprocess
import sys
from pathlib import Path

import pytest

import dipte

#: The curated top level: what a study starts from (README.md, docs/getting_started.md).
ENTRY_POINTS = ["Config", "load_config", "ModelSpec", "Orbit", "make_model", "analyze", "analyze_point",
                "stability_margin", "stability_chart", "axis", "run_pitch", "simulate_nonlinear", "mission", "Error",
                "InputError"]

SUBMODULES = ["aero", "attitude", "chart", "cli", "config", "distributed", "errors", "fit", "floquet", "model",
              "nonlinear", "orbit", "pitch", "plots", "report", "summary", "timeline", "uq"]

#: The top level before it was curated (its __all__ less __version__, which stays): each must still resolve.
OLD_TOP_LEVEL = """
AeroCoefficients AffineSystem AttitudeHistory AttitudeInitial AttitudeRun BasisFit BasisOptions BasisSeries Cancelled
Chart CoefficientSource Config ConvergenceError DensityProfile DipteChartSpec EnsembleOptions Environment Error
ExactSource FastOptions FitSource FiveNumberSummary FloquetResult HillSpectrum InputError IntegratorOptions
IntegratorStats LyapunovReduction MathieuChartSpec MathieuSystem Mission MissionOptions MissionResult ModelSpec
ModelSystem MomentCurve NonlinearAssessment NonlinearEnsemble NonlinearLyapunov NonlinearPitchHistory NonlinearRun
NonlinearVerdict Orbit OrbitSamples OrbitState OrbitStates Parameter PeriodicBranch PeriodicMotion PeriodicSpline
PeriodicSystem PitchCoefficientArrays PitchHistory PitchModel PitchRun PitchSummary Predictability
PredictabilityOptions ROLL_YAW_CLASSES Report ResidualStats Results RollYawGrid RollYawResult RollYawSpectrum
SeriesSystem SolverError StabilityMargin StableBand StableBands SweepAxis TabulatedSystem UntrustedEstimateWarning
Vehicle analyze analyze_point assess_nonlinear attitude_run axis chart_spec check_config compute config_keys
continue_periodic_motion default_config_toml density_fit_table earth_mu earth_radius ellipj ellipk evaluate_points
fast_path_isa fit_basis five_number_summary flight_path_angle floquet_cvode floquet_fast forcing_acceleration
format_fit_table held_out_times hill_spectrum linear_axis load_config log_axis lyapunov_reduction make_model
make_pitch_model make_source mathieu_chart mission model_from_config moment_curve nonlinear_ensemble
nonlinear_lyapunov nonlinear_predictability nonlinear_run nonlinear_verdict orbit_summary orbit_time_grid parameter
parameters parse_config periodic_motion render residual_stats roll_yaw roll_yaw_chart roll_yaw_spectrum run_pitch
sample_exact sample_orbit simulate_attitude simulate_linear simulate_nonlinear simulate_pitch solve_kepler
spec_orbit stability_chart stability_margin stability_margin_about_motion stable_bands summarize_pitch sweep_system
velocity_direction with_parameter
""".split()

API = (Path(__file__).resolve().parents[2] / "docs" / "api.rst").read_text()


def _listed_members(module: str) -> set:
    """The names docs/api.rst's ``.. automodule:: module`` lists in its :members: option."""
    block = API.split(f".. automodule:: {module}\n", 1)[1].split("\n\n", 1)[0]
    members = re.search(r":members:(.*?)(?=\n\s*:|\Z)", block, re.S)
    return {m.strip() for m in members.group(1).split(",")} if members else set()


#: The modules without an __all__ whose documented members docs/api.rst lists.
EXPLICIT = {m: _listed_members(m) for m in ("dipte.chart", "dipte.report")}

MOVED = [n for n, (_, instead) in dipte._MOVED.items() if instead is None]
DUPLICATES = [n for n, (_, instead) in dipte._MOVED.items() if instead is not None]


def test_the_top_level_is_the_curated_list():
    assert dipte.__all__ == ENTRY_POINTS
    assert all(callable(getattr(dipte, n)) for n in dipte.__all__)


def test_dir_shows_only_the_entry_points_the_submodules_and_dunders():
    public = [n for n in dir(dipte) if not n.startswith("__")]
    assert sorted(public) == sorted(ENTRY_POINTS + SUBMODULES)
    assert "annotations" not in dir(dipte) and not any(n.startswith("_") and not n.startswith("__")
                                                       for n in dir(dipte))
    assert "__version__" in dir(dipte)


@pytest.mark.parametrize("name", SUBMODULES)
def test_every_submodule_is_reachable_as_an_attribute(name):
    assert getattr(dipte, name) is importlib.import_module(f"dipte.{name}")


def test_every_old_name_is_an_entry_point_or_in_the_table():
    assert len(OLD_TOP_LEVEL) == 145
    assert set(OLD_TOP_LEVEL) - set(ENTRY_POINTS) == set(dipte._MOVED)
    assert not set(ENTRY_POINTS) & set(dipte._MOVED)


@pytest.mark.parametrize("name", MOVED)
def test_a_moved_name_warns_and_is_its_new_place(name):
    module, _ = dipte._MOVED[name]
    with pytest.warns(DeprecationWarning, match=rf"dipte\.{name} is deprecated: use {re.escape(module)}\.{name}\b"):
        old = getattr(dipte, name)
    assert old is getattr(importlib.import_module(module), name)
    # Its place documents it: through the module's __all__, or (dipte.chart, dipte.report, which
    # have none) by the names docs/api.rst lists for them.
    if module in EXPLICIT:
        assert name in EXPLICIT[module]
    else:
        assert name in importlib.import_module(module).__all__


@pytest.mark.parametrize("name", DUPLICATES)
def test_a_duplicate_warns_says_what_to_use_and_still_works(name):
    with pytest.warns(DeprecationWarning, match=rf"dipte\.{name} is deprecated: use dipte\.(analyze_point|axis|run_pitch)\("):
        old = getattr(dipte, name)
    assert old is getattr(dipte._core, name)


def test_from_import_of_an_old_name_warns_too():
    with pytest.warns(DeprecationWarning, match="use dipte.orbit.DensityProfile"):
        from dipte import DensityProfile  # noqa: F401


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        dipte.no_such_name  # noqa: B018


def test_the_duplicates_give_what_their_replacements_give():
    """floquet_fast / floquet_cvode against analyze_point on a system that is not a model (a
    Mathieu equation); linear_axis / log_axis against axis: the same numbers (regression: the
    replacements call the same engine functions)."""
    system = dipte.floquet.MathieuSystem(1.0, 0.5)
    options = dipte.pitch.IntegratorOptions(rtol=1e-12, atol=1e-14)
    with pytest.warns(DeprecationWarning):
        fast, cvode = dipte.floquet_fast(system), dipte.floquet_cvode(system, options)
    assert dipte.analyze_point(system, "fast").phi == fast.phi
    assert dipte.analyze_point(system, "cvode", cvode=options).phi == cvode.phi
    with pytest.warns(DeprecationWarning):
        lin, log = dipte.linear_axis("cma", -2.0, -1.0, 3), dipte.log_axis("density_scale", 0.1, 10.0, 3)
    assert list(dipte.axis("cma", -2.0, -1.0, 3).values) == list(lin.values)
    assert list(dipte.axis("density_scale", 0.1, 10.0, 3, scale="log").values) == list(log.values)


def test_importing_dipte_warns_about_nothing():
    """A fresh interpreter with every warning an error imports dipte and its submodules."""
    code = "import dipte, importlib; [importlib.import_module('dipte.' + m) for m in dipte._SUBMODULES]"
    subprocess.run([sys.executable, "-W", "error", "-c", code], check=True)
