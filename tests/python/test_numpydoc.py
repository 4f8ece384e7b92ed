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
dipte.aero.AeroVehicle dipte.aero.AeroDatabase dipte.chart.Chart dipte.chart.RefinedPair
dipte.distributed.RunStats dipte.distributed.ZarrChart dipte.fit.FitRow dipte.report.Results
dipte.summary.OrbitSummary dipte.uq.UqResult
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
