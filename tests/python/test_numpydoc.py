"""The Python layer's public docstrings follow numpydoc's layout (Summary, Parameters,
Returns, Raises, Examples), checked by numpydoc.validate: every public function, class,
method and property defined in a python/dipte/*.py library module is walked, so that a new
undocumented one fails here. What is not checked, and why, is listed below."""
from __future__ import annotations

import importlib
import inspect
import pytest

numpydoc_validate = pytest.importorskip("numpydoc.validate")

#: The codes every docstring in scope must be free of: GL08 no docstring; PR01 a parameter
#: not documented, PR02 a documented parameter that does not exist, PR10 "x:" without the
#: space before the colon; RT01 no Returns section; SS01 no summary, SS03 a summary without
#: a final period, SS06 a summary of more than one line.
CODES = frozenset({"GL08", "PR01", "PR02", "PR10", "RT01", "SS01", "SS03", "SS06"})

#: The entry points users meet first: these also need an Examples section (EX01).
ENTRY_POINTS = frozenset({
    "dipte.chart.stability_chart", "dipte.chart.axis", "dipte.chart.mathieu_chart", "dipte.chart.evaluate_points",
    "dipte.chart.refine_bands", "dipte.pitch.make_model", "dipte.pitch.run_pitch", "dipte.nonlinear.nonlinear_run",
    "dipte.nonlinear.simulate_nonlinear", "dipte.nonlinear.periodic_motion",
    "dipte.nonlinear.continue_periodic_motion", "dipte.nonlinear.stability_margin_about_motion",
    "dipte.attitude.simulate_attitude", "dipte.attitude.attitude_run", "dipte.timeline.mission",
    "dipte.uq.probability_of_stability", "dipte.uq.distribution", "dipte.aero.load_vehicle",
    "dipte.aero.aero_database", "dipte.report.analyze", "dipte.report.compute", "dipte.report.render",
    "dipte.plots.plot_chart", "dipte.plots.plot_pitch_history", "dipte.plots.plot_phase_plane",
    "dipte.plots.plot_moments", "dipte.plots.plot_density_fit", "dipte.plots.plot_density_profiles",
    "dipte.plots.plot_sensitivity", "dipte.plots.plot_uq_convergence", "dipte.plots.plot_uq_inputs",
    "dipte.plots.plot_aero_curve", "dipte.plots.plot_panel_pressure", "dipte.plots.plot_nonlinear_history",
    "dipte.plots.plot_continuation", "dipte.plots.plot_mission", "dipte.plots.plot_attitude_history",
})

#: Modules whose docstrings are not checked here, and why.
OUT_OF_SCOPE = {
    "dipte._core": "the compiled engine: its docstrings come from the C++ bindings "
                   "(cpp/bindings), whose signatures pybind11 writes; test_docstrings.py checks them "
                   "through the stubs",
    "dipte.cli": "not yet converted: the command line's own docstrings (its users read --help, docs/cli.md)",
    "dipte.floquet": "not yet converted",
}

#: The library modules walked (private modules, _files, _export, _signals, _pickling, are
#: implementation and not walked).
MODULES = ("aero", "attitude", "chart", "distributed", "fit", "nonlinear", "pitch", "plots", "report", "summary",
           "timeline", "uq")


def _names():
    """Qualified names of every public class and function defined in MODULES, and of the
    public methods and properties those classes define."""
    for module_name in MODULES:
        module = importlib.import_module(f"dipte.{module_name}")
        for name, obj in vars(module).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
                continue
            if not (inspect.isclass(obj) or inspect.isfunction(obj)):
                continue
            qualified = f"dipte.{module_name}.{name}"
            yield qualified
            if inspect.isclass(obj):
                for attr, member in vars(obj).items():
                    if not attr.startswith("_") and (isinstance(member, (property, classmethod, staticmethod))
                                                     or inspect.isfunction(member)):
                        yield f"{qualified}.{attr}"


NAMES = list(_names())

#: Docstrings not yet in numpydoc's layout (their content is there: test_docstrings.py checks
#: that each has one and that its properties say their units). Each is a strict xfail, so
#: one that is converted must leave this list; GL08 (no docstring) is checked for them too.
PENDING = frozenset("""
dipte.aero.AeroVehicle dipte.aero.AeroVehicle.pitch_vehicle dipte.aero.mesh_vehicle dipte.aero.AeroDatabase
dipte.aero.AeroDatabase.cma dipte.aero.AeroDatabase.to_xarray dipte.aero.AeroDatabase.to_dataframe
dipte.aero.AeroDatabase.as_dict dipte.aero.AeroDatabase.summary dipte.aero.AeroDatabase.save_npz
dipte.aero.AeroDatabase.save_csv dipte.aero.AeroDatabase.load_npz dipte.aero.make_panel_aero
dipte.aero.trim_dict dipte.aero.coupling_database dipte.aero.along_orbit dipte.attitude.AttitudeRun
dipte.chart.missing_fields dipte.chart.rotation_band dipte.chart.Chart dipte.chart.Chart.from_result
dipte.chart.Chart.to_xarray dipte.chart.Chart.to_dataframe dipte.chart.Chart.fraction
dipte.chart.Chart.save_npz dipte.chart.Chart.save_csv dipte.chart.Chart.load_npz dipte.chart.Chart.load_csv
dipte.chart.Chart.bands dipte.chart.Chart.axis_index dipte.chart.Chart.band_boundaries
dipte.chart.Chart.hidden_band_counts dipte.chart.Chart.hidden_bands dipte.chart.Chart.refine_bands
dipte.chart.RefinedPair dipte.chart.BandRefinement dipte.chart.BandRefinement.to_dataframe
dipte.chart.input_text dipte.chart.read_fields dipte.chart.known_names dipte.chart.run_sweep
dipte.distributed.ClusterError dipte.distributed.address_problem dipte.distributed.check_address
dipte.distributed.check_timeout dipte.distributed.connect dipte.distributed.active_client
dipte.distributed.add_scheduler_option dipte.distributed.add_store_options dipte.distributed.chunk_shape
dipte.distributed.chunk_grid dipte.distributed.chunk_slices dipte.distributed.chart_task
dipte.distributed.points_task dipte.distributed.ChunkStore dipte.distributed.RunStats
dipte.distributed.ZarrChart dipte.distributed.ZarrChart.load dipte.distributed.ZarrChart.to_xarray
dipte.distributed.ZarrChart.to_dataframe dipte.distributed.chart dipte.distributed.load_zarr
dipte.distributed.points_engine dipte.distributed.load_points_zarr dipte.distributed.describe dipte.fit.FitRow
dipte.nonlinear.moment_curve dipte.nonlinear.assess_nonlinear dipte.nonlinear.NonlinearVerdict
dipte.nonlinear.NonlinearVerdict.figures dipte.nonlinear.NonlinearVerdict.numbers
dipte.nonlinear.NonlinearVerdict.describe dipte.nonlinear.NonlinearRun dipte.nonlinear.NonlinearRun.describe
dipte.nonlinear.NonlinearRun.plot dipte.nonlinear.NonlinearRun.numbers dipte.nonlinear.curve_for
dipte.nonlinear.PeriodicBranch dipte.nonlinear.PeriodicBranch.bifurcations
dipte.nonlinear.PeriodicBranch.to_dict dipte.nonlinear.PeriodicBranch.plot
dipte.nonlinear.PeriodicBranch.to_xarray dipte.nonlinear.PeriodicBranch.to_dataframe
dipte.nonlinear.nonlinear_verdict dipte.pitch.HistoryViews dipte.pitch.PitchRun dipte.plots.SignedLogNorm
dipte.report.Figure dipte.report.Results dipte.report.Report dipte.summary.OrbitSummary dipte.timeline.Mission
dipte.timeline.Mission.amplification dipte.timeline.Mission.class_name dipte.timeline.Mission.to_xarray
dipte.timeline.Mission.to_dataframe dipte.timeline.Mission.columns dipte.timeline.Mission.save_csv
dipte.timeline.Mission.save_npz dipte.timeline.Mission.plot dipte.timeline.options_from_config
dipte.uq.transform dipte.uq.distribution_fields dipte.uq.unit_samples dipte.uq.wilson_interval
dipte.uq.replica_interval dipte.uq.probability dipte.uq.convergence_levels dipte.uq.convergence
dipte.uq.sobol_indices dipte.uq.rank_correlations dipte.uq.UqResult dipte.uq.UqResult.outcome
dipte.uq.UqResult.to_xarray dipte.uq.UqResult.to_dataframe dipte.uq.UqResult.save dipte.uq.UqResult.load_npz
dipte.uq.run_bytes dipte.uq.run dipte.uq.from_config dipte.uq.format_summary
""".split())


def _errors(name: str, codes) -> list:
    return [(code, message) for code, message in numpydoc_validate.validate(name)["errors"] if code in codes]


def test_the_walk_sees_the_python_layer():
    assert len(NAMES) > 200
    assert ENTRY_POINTS <= set(NAMES), sorted(ENTRY_POINTS - set(NAMES))
    assert not any(n.startswith(tuple(OUT_OF_SCOPE)) for n in NAMES)
    stale = PENDING - set(NAMES)
    assert not stale, f"PENDING lists names that no longer exist: {sorted(stale)}"


@pytest.mark.parametrize("name", NAMES)
def test_every_public_object_has_a_docstring(name):
    assert not _errors(name, {"GL08"})


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.xfail(reason="not yet converted", strict=True))
                                  if n in PENDING else n for n in NAMES])
def test_numpydoc_layout(name):
    codes = CODES | {"EX01"} if name in ENTRY_POINTS else CODES
    errors = _errors(name, codes)
    assert not errors, f"{name}: {errors}"


def test_entry_points_are_not_pending():
    assert not (ENTRY_POINTS & PENDING), sorted(ENTRY_POINTS & PENDING)
