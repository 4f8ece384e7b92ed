"""The Python layer's public docstrings follow numpydoc's layout (Summary, Parameters,
Returns, Raises, Examples), checked by numpydoc.validate: every public function, class,
method and property defined in a python/dipte/*.py library module is walked, so that a new
undocumented one fails here. What is not checked, and why, is listed below."""
from __future__ import annotations

import importlib
import importlib.util
import inspect
from pathlib import Path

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
    "dipte.chart.refine_bands", "dipte.floquet.analyze_point", "dipte.floquet.roll_yaw",
    "dipte.floquet.roll_yaw_chart", "dipte.pitch.make_model", "dipte.pitch.run_pitch", "dipte.nonlinear.nonlinear_run",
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

#: The compiled engine is not checked here: its docstrings come from the C++ bindings
#: (cpp/bindings), whose signatures pybind11 writes, and test_docstrings.py checks them
#: (through the stubs) for presence and units.
OUT_OF_SCOPE = {"dipte._core": "the compiled engine: docstrings from the C++ bindings"}

#: The library modules checked (the private modules _files, _export, _signals, _pickling are
#: implementation, not API, and not walked).
MODULES = ("aero", "attitude", "chart", "cli", "config", "distributed", "errors", "fit", "floquet", "model", "nonlinear",
           "orbit", "pitch", "plots", "report", "summary", "timeline", "uq")


def _names(modules):
    """Qualified names of every public class and function defined in `modules`, and of the
    public methods and properties those classes define."""
    for module_name in modules:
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


NAMES = list(_names(MODULES))


def _errors(name: str, codes) -> list:
    return [(code, message) for code, message in numpydoc_validate.validate(name)["errors"] if code in codes]


def test_the_walk_sees_the_python_layer():
    assert len(NAMES) > 200
    assert ENTRY_POINTS <= set(NAMES), sorted(ENTRY_POINTS - set(NAMES))
    assert not any(n.startswith(tuple(OUT_OF_SCOPE)) for n in NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_every_public_object_has_a_docstring(name):
    assert not _errors(name, {"GL08"})


def _check_layout(name):
    codes = CODES | {"EX01"} if name in ENTRY_POINTS else CODES
    errors = _errors(name, codes)
    assert not errors, f"{name}: {errors}"


@pytest.mark.parametrize("name", NAMES)
def test_numpydoc_layout(name):
    _check_layout(name)


def _docs_hook():
    """docs/conf.py's autodoc-process-docstring hook (_plain_text)."""
    pytest.importorskip("sphinx.ext.napoleon")
    path = Path(__file__).resolve().parents[2] / "docs" / "conf.py"
    spec = importlib.util.spec_from_file_location("dipte_docs_conf", path)
    conf = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(conf)
    return conf._plain_text


def test_the_docs_render_numpydoc_sections_and_keep_plain_text():
    """A function's sections become field lists whose markup survives the escaping of
    plain-text characters; a doctest is kept literal; a property's "meaning: detail" line
    is not read as "type: description"."""
    hook = _docs_hook()
    lines = ["Stable where |phi| < 1.", "", "Parameters", "----------", "alpha0_deg : float",
             "    Initial angle [deg] (*args untouched).", "", "Returns", "-------", "Chart",
             "    The chart.", "", "Examples", "--------", ">>> f(*[1], a_=2)", "3"]
    hook(None, "function", "f", None, {}, lines)
    text = "\n".join(lines)
    assert "Stable where \\|phi\\| < 1." in text
    assert ":param alpha0_deg: Initial angle [deg] (\\*args untouched)." in text
    assert ":type alpha0_deg: float" in text
    assert ":returns: *Chart* -- The chart." in text
    assert ".. rubric:: Examples" in text
    assert ">>> f(*[1], a_=2)" in lines and "3" in lines
    prop = ["The nonlinear model's C_m(alpha) without a geometry: 'linear' or 'plate'"]
    hook(None, "property", "p", None, {}, prop)
    assert prop == ["The nonlinear model's C_m(alpha) without a geometry: 'linear' or 'plate'"]
