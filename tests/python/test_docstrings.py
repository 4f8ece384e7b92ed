"""Every public class, function, method and property of dipte has a docstring, and every
numeric property says its unit (the convention, README "Units and conventions": a unit in
square brackets, "[-]" for a dimensionless number or a count, "[the parameter's unit]"
where it is a registry parameter's). The compiled module is read from its stubs
(python/dipte/_core/*.pyi, which test_stubs.py keeps equal to what it exports); the Python
layer from the objects themselves."""
from __future__ import annotations

import ast
import inspect
import re
from pathlib import Path

import pytest

import dipte

ROOT = Path(__file__).resolve().parents[2]
STUBS = [ROOT / "python" / "dipte" / "_core" / "__init__.pyi", ROOT / "python" / "dipte" / "_core" / "aero.pyi"]
UNIT = re.compile(r"\[[^\]]+\]")
NUMERIC = re.compile(r"\b(float|int|complex|SupportsFloat|ndarray|NDArray|float64|int32|ArrayLike)\b")


def _stub_items():
    """(qualified name, kind, docstring, return annotation) of every public stub entry."""
    for path in STUBS:
        module = "_core" if path.stem == "__init__" else f"_core.{path.stem}"
        tree = ast.parse(path.read_text())
        for node in tree.body:
            if isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
                yield f"{module}.{node.name}", "class", ast.get_docstring(node), ""
                for f in node.body:
                    setter = any(isinstance(d, ast.Attribute) and d.attr == "setter" for d in getattr(f, "decorator_list", []))
                    if isinstance(f, ast.FunctionDef) and not f.name.startswith("_") and not setter:
                        prop = any(isinstance(d, ast.Name) and d.id == "property" for d in f.decorator_list)
                        yield (f"{module}.{node.name}.{f.name}", "property" if prop else "method",
                               ast.get_docstring(f), ast.unparse(f.returns) if f.returns else "")
            elif isinstance(node, ast.FunctionDef) and not node.name.startswith("_"):
                yield f"{module}.{node.name}", "function", ast.get_docstring(node), ""


#: The Python layer's library modules (the command line, dipte.cli, is documented by --help).
MODULES = ("aero", "attitude", "chart", "config", "errors", "fit", "floquet", "model", "nonlinear", "orbit", "pitch",
           "plots", "report", "summary", "timeline", "uq")


def _python_objects():
    """(name, object): dipte's exports that are not the compiled module's, and every public
    class and function defined in the Python layer's library modules."""
    import importlib
    for name in dipte.__all__:
        yield f"dipte.{name}", getattr(dipte, name)
    for module_name in MODULES:
        module = importlib.import_module(f"dipte.{module_name}")
        for name, obj in vars(module).items():
            if not name.startswith("_") and getattr(obj, "__module__", None) == module.__name__:
                yield f"dipte.{module_name}.{name}", obj


def _python_items():
    """The same for the Python layer."""
    seen = set()
    for name, obj in _python_objects():
        module = getattr(obj, "__module__", "") or ""
        if (module.startswith("dipte._core") or not (inspect.isclass(obj) or inspect.isfunction(obj))
                or id(obj) in seen):
            continue
        seen.add(id(obj))
        yield name, "class" if inspect.isclass(obj) else "function", inspect.getdoc(obj), ""
        if not inspect.isclass(obj):
            continue
        for attr, member in vars(obj).items():
            if attr.startswith("_"):
                continue
            if isinstance(member, property):
                ret = member.fget.__annotations__.get("return", "")
                yield f"{name}.{attr}", "property", member.fget.__doc__, str(ret)
            elif inspect.isfunction(member) or isinstance(member, (classmethod, staticmethod)):
                yield f"{name}.{attr}", "method", inspect.getdoc(member), ""


ITEMS = list(_stub_items()) + list(_python_items())


def test_the_walk_sees_the_api():
    names = {n for n, *_ in ITEMS}
    assert len(ITEMS) > 500
    assert {"_core.FloquetResult.damped_spectral_radius", "_core.aero.AeroCurve.drag", "dipte.chart.Chart.fraction",
            "dipte.pitch.PitchRun.numbers", "dipte.analyze", "dipte.plots.plot_chart", "dipte.uq.UqResult.probability"} <= names


def test_every_public_object_has_a_docstring():
    missing = [name for name, _, doc, _ in ITEMS if not (doc or "").strip()]
    assert not missing, f"{len(missing)} without a docstring: {missing}"


def test_every_numeric_property_names_its_unit():
    bare = [(name, ret) for name, kind, doc, ret in ITEMS
            if kind == "property" and NUMERIC.search(ret) and doc and not UNIT.search(doc)]
    assert not bare, f"{len(bare)} numeric properties without a [unit]: {bare}"


@pytest.mark.parametrize("doc, ok", [("T [s]", True), ("C_ma [-]", True), ("tr(Phi_H)/2", False),
                                     ("max |lambda_D| [-] per period", True)])
def test_the_unit_rule(doc, ok):
    assert bool(UNIT.search(doc)) is ok
