"""dipte: pitch stability of satellites in low, eccentric Earth orbits.

SI units throughout (m, s, kg, rad); kilometres and degrees only where a name says so
(``Orbit.from_altitudes_km``) and in files, the command line and plots. Time t = 0 is
at apogee. See docs/model.md for every equation and convention.

The top level holds the entry points a study starts from (``dipte.__all__``):

- ``Config``, ``load_config``: a configuration (dipte.config);
- ``ModelSpec``, ``Orbit``, ``make_model``: a model (dipte.model, dipte.orbit, dipte.pitch);
- ``analyze``: the report (dipte.report);
- ``analyze_point``, ``stability_margin``: the Floquet analysis of one design point and its
  margin (dipte.floquet);
- ``stability_chart``, ``axis``: a stability chart (dipte.chart);
- ``run_pitch``, ``simulate_nonlinear``: the linear and the nonlinear pitch motion
  (dipte.pitch, dipte.nonlinear);
- ``mission``: the decay to re-entry and the verdict on the way (dipte.timeline);
- ``Error``, ``InputError``: what dipte raises (dipte.errors).

Everything else lives in its submodule: dipte.config, dipte.model, dipte.orbit, dipte.fit,
dipte.floquet, dipte.chart, dipte.pitch, dipte.nonlinear, dipte.attitude, dipte.timeline,
dipte.aero, dipte.uq, dipte.distributed, dipte.report, dipte.summary, dipte.plots,
dipte.errors and dipte.cli (docs/api.rst). A name that used to be at the top level still
works there, with a DeprecationWarning that names its place (_MOVED).
"""
# First: a signal while the console script imports the rest ends it with one line (_signals).
from ._signals import install_while_importing as _install_while_importing

_install_while_importing()

import importlib as _importlib  # noqa: E402
import warnings as _warnings  # noqa: E402

from ._core import Config, Error, InputError, ModelSpec, Orbit, __version__, load_config  # noqa: E402
from .chart import axis, stability_chart  # noqa: E402
from .floquet import analyze_point, stability_margin  # noqa: E402
from .nonlinear import simulate_nonlinear  # noqa: E402
from .pitch import make_model, run_pitch  # noqa: E402
from .report import analyze  # noqa: E402
from .timeline import mission  # noqa: E402
from ._pickling import _reduce_orbit  # noqa: E402,F401  (the import registers pickling of the engine objects)

__all__ = [
    "Config", "load_config", "ModelSpec", "Orbit", "make_model", "analyze", "analyze_point", "stability_margin",
    "stability_chart", "axis", "run_pitch", "simulate_nonlinear", "mission", "Error", "InputError",
]

#: The public submodules (dir(dipte) lists them; each is imported when first asked for).
_SUBMODULES = ("aero", "attitude", "chart", "cli", "config", "distributed", "errors", "fit", "floquet", "model",
               "nonlinear", "orbit", "pitch", "plots", "report", "summary", "timeline", "uq")

_AXIS = "dipte.axis(name, start, stop, n, scale={!r}): one function for an axis"
_FLOQUET = ("dipte.analyze_point(system, path={!r}, {}=options, boundary_tolerance=...): one function for a "
            "Floquet analysis, of a model or of any periodic system")

#: The names that were at the top level: old name -> (the module that holds it now, None where
#: it moved there, else what to use instead: the name is a duplicate of another function, kept
#: working with a warning).
_MOVED = {
    **{name: ("dipte.config", None) for name in (
        "check_config", "config_keys", "default_config_toml", "model_from_config", "parse_config")},
    **{name: ("dipte.model", None) for name in (
        "AeroCoefficients", "CoefficientSource", "Environment", "ExactSource", "FitSource", "Parameter",
        "PitchCoefficientArrays", "PitchModel", "Vehicle", "forcing_acceleration", "make_pitch_model", "parameter",
        "parameters", "spec_orbit", "with_parameter")},
    **{name: ("dipte.orbit", None) for name in (
        "DensityProfile", "OrbitSamples", "OrbitState", "OrbitStates", "earth_mu", "earth_radius",
        "flight_path_angle", "orbit_time_grid", "sample_exact", "sample_orbit", "solve_kepler", "velocity_direction")},
    **{name: ("dipte.fit", None) for name in (
        "BasisFit", "BasisOptions", "BasisSeries", "PeriodicSpline", "ResidualStats", "density_fit_table", "ellipj",
        "ellipk", "fit_basis", "format_fit_table", "held_out_times", "residual_stats")},
    **{name: ("dipte.floquet", None) for name in (
        "AffineSystem", "FastOptions", "FloquetResult", "HillSpectrum", "LyapunovReduction", "MathieuSystem",
        "ModelSystem", "PeriodicSystem", "ROLL_YAW_CLASSES", "RollYawGrid", "RollYawResult", "RollYawSpectrum",
        "SeriesSystem", "StabilityMargin", "StableBand", "StableBands", "TabulatedSystem", "fast_path_isa",
        "hill_spectrum", "lyapunov_reduction", "roll_yaw", "roll_yaw_chart", "roll_yaw_spectrum", "stable_bands")},
    **{name: ("dipte.chart", None) for name in (
        "Chart", "DipteChartSpec", "MathieuChartSpec", "SweepAxis", "chart_spec", "evaluate_points", "mathieu_chart",
        "sweep_system")},
    **{name: ("dipte.pitch", None) for name in (
        "IntegratorOptions", "IntegratorStats", "PitchHistory", "PitchRun", "PitchSummary", "make_source",
        "simulate_linear", "summarize_pitch")},
    **{name: ("dipte.nonlinear", None) for name in (
        "EnsembleOptions", "FiveNumberSummary", "MomentCurve", "NonlinearAssessment", "NonlinearEnsemble",
        "NonlinearLyapunov", "NonlinearPitchHistory", "NonlinearRun", "NonlinearVerdict", "PeriodicBranch",
        "PeriodicMotion", "Predictability", "PredictabilityOptions", "assess_nonlinear", "continue_periodic_motion",
        "five_number_summary", "moment_curve", "nonlinear_ensemble", "nonlinear_lyapunov", "nonlinear_predictability",
        "nonlinear_run", "nonlinear_verdict", "periodic_motion", "stability_margin_about_motion")},
    **{name: ("dipte.attitude", None) for name in (
        "AttitudeHistory", "AttitudeInitial", "AttitudeRun", "attitude_run", "simulate_attitude")},
    **{name: ("dipte.timeline", None) for name in ("Mission", "MissionOptions", "MissionResult")},
    **{name: ("dipte.report", None) for name in ("Report", "Results", "compute", "render")},
    **{name: ("dipte.summary", None) for name in ("orbit_summary",)},
    **{name: ("dipte.errors", None) for name in (
        "Cancelled", "ConvergenceError", "SolverError", "UntrustedEstimateWarning")},
    # Duplicates: the engine's functions that the entry points above wrap.
    "floquet_fast": ("dipte._core", _FLOQUET.format("fast", "fast")),
    "floquet_cvode": ("dipte._core", _FLOQUET.format("cvode", "cvode")
                      + " (its default options are the chart's, rtol 1e-12: pass cvode=IntegratorOptions() for "
                      "floquet_cvode's)"),
    "simulate_pitch": ("dipte._core", "dipte.run_pitch(model, alpha0_deg, alpha_rate0_deg_s, orbits, "
                       "points_per_orbit, options): degrees, whole orbits from apogee; its .history is the "
                       "PitchHistory"),
    "linear_axis": ("dipte._core", _AXIS.format("linear")),
    "log_axis": ("dipte._core", _AXIS.format("log")),
}


def __getattr__(name: str):
    """A public submodule, imported when first asked for, or a name that was at the top level,
    with a DeprecationWarning that says where it is now or what to use instead."""
    if name in _SUBMODULES:
        return _importlib.import_module(f"dipte.{name}")
    if name not in _MOVED:
        raise AttributeError(f"module 'dipte' has no attribute {name!r}")
    module, instead = _MOVED[name]
    if instead is None:
        message = (f"dipte.{name} is deprecated: use {module}.{name} (the top level keeps only the entry points, "
                   "dipte.__all__)")
    else:
        message = f"dipte.{name} is deprecated: use {instead}"
    _warnings.warn(message, DeprecationWarning, stacklevel=2)
    return getattr(_importlib.import_module(module), name)


def __dir__() -> list:
    """The entry points, the public submodules and the module's dunders: not the deprecated
    names, not the private helpers."""
    return sorted({*__all__, *_SUBMODULES, *(n for n in globals() if n.startswith("__") and n.endswith("__"))})


del _install_while_importing, _reduce_orbit
