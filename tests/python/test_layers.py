"""The package's structure, read from each module's imports (ast, nothing run): every module
takes each name from the module that defines it, never from the package's __init__, and the
modules form layers that read bottom to top (docs/contributing.md, "The package's layers").

A structure drawing (pydeps, import-linter, an IDE's) reads `from . import X` as an import of
the package, i.e. of __init__, which imports everything: so no module says it, not even for
a submodule X; `from .X import name` says where the name lives."""
from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

import pytest

import dipte
from dipte import _core

PACKAGE = Path(dipte.__file__).parent
ROOT = Path(__file__).resolve().parents[2]
MODULES = sorted(p.stem for p in PACKAGE.glob("*.py"))
#: Modules still to be converted to the rules; empty: every module follows them.
PENDING: set[str] = set()


def tree(module: str) -> ast.Module:
    return ast.parse((PACKAGE / f"{module}.py").read_text(), filename=f"dipte/{module}.py")


def imports(module: str):
    """(node, deferred) for every import in `module`; deferred: inside a function or class."""
    out = []

    def visit(node, deferred):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.Import, ast.ImportFrom)):
                out.append((child, deferred))
            visit(child, deferred or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)))

    visit(tree(module), False)
    return out


def target(node: ast.ImportFrom) -> str | None:
    """The dipte module an ImportFrom takes names from (None: not dipte's)."""
    if node.level == 1:
        return node.module or "__init__"
    if node.level == 0 and node.module and (node.module == "dipte" or node.module.startswith("dipte.")):
        return node.module[len("dipte."):] if "." in node.module else "__init__"
    return None


def defined(module: str) -> set:
    """The names `module` binds at its top level by def, class or assignment (not by import)."""
    names = set()
    for node in tree(module).body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, (ast.Assign, ast.AnnAssign, ast.AugAssign)):
            for t in (node.targets if isinstance(node, ast.Assign) else [node.target]):
                names.update(n.id for n in ast.walk(t) if isinstance(n, ast.Name))
    return names


def problems(module: str) -> list:
    """What `module`'s imports do against the rules, one line each (empty: none)."""
    out = []
    for node, deferred in imports(module):
        where = f"dipte/{module}.py:{node.lineno}"
        if isinstance(node, ast.Import):
            out += [f"{where}: import {a.name} (the package's __init__)" for a in node.names
                    if a.name == "dipte" or a.name.startswith("dipte.")]
            continue
        source = target(node)
        if source is None:
            continue
        if source == "__init__":
            out.append(f"{where}: from {'.' * node.level}{node.module or ''} import "
                       f"{', '.join(a.name for a in node.names)} (the package's __init__: name the module)")
        elif source == "_core":
            out += [f"{where}: {a.name} is not in dipte._core" for a in node.names if not hasattr(_core, a.name)]
        elif source in MODULES:
            here = defined(source)
            out += [f"{where}: {a.name} is not defined in dipte/{source}.py (only imported there: take it "
                    "from the module that defines it)" for a in node.names if a.name not in here]
        else:
            out.append(f"{where}: from {source}: no such module")
        if deferred and source != "plots":
            out.append(f"{where}: a deferred import of {source} (only dipte.plots is imported late, so that "
                       "matplotlib loads when a figure is asked for)")
    return out


@pytest.mark.parametrize("module", [m if m not in PENDING else pytest.param(m, marks=pytest.mark.xfail(
    reason="not yet converted", strict=False)) for m in MODULES])
def test_each_name_comes_from_the_module_that_defines_it(module):
    found = problems(module)
    assert not found, "\n".join(found)


def test_the_rules_catch_what_they_are_for(tmp_path, monkeypatch):
    """Each rule on a module written to break it (the checks above pass vacuously otherwise)."""
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", tmp_path)
    (tmp_path / "chart.py").write_text("from . import _core\nfrom dipte import Orbit\nimport dipte.chart\n"
                                       "from .pitch import np\nfrom ._core import no_such_name\n"
                                       "def f():\n    from .uq import run\n")
    (tmp_path / "pitch.py").write_text("import numpy as np\n")
    (tmp_path / "uq.py").write_text("def run():\n    pass\n")
    found = "\n".join(problems("chart"))
    for text in ("chart.py:1: from . import _core (the package's __init__", "chart.py:2: from dipte import Orbit",
                 "chart.py:3: import dipte.chart", "chart.py:4: np is not defined in dipte/pitch.py",
                 "chart.py:5: no_such_name is not in dipte._core", "chart.py:7: a deferred import of uq"):
        assert text in found, (text, found)


def graph(deferred: bool = False) -> dict:
    """module -> the dipte modules it imports at its top level (with deferred=True also those it
    imports inside functions, but for dipte.plots: the `plot` methods' one upward edge); _core
    left out (it is the bottom of every layer)."""
    out = {}
    for m in MODULES:
        out[m] = {target(node) for node, late in imports(m)
                  if isinstance(node, ast.ImportFrom) and target(node) not in (None, "_core", "__init__")
                  and (not late or (deferred and target(node) != "plots"))}
    return out


def layers(g: dict) -> list:
    """The modules in layers, bottom first: each module above every module it imports;
    AssertionError naming the modules of a cycle."""
    placed, out = set(), []
    while len(placed) < len(g):
        layer = sorted(m for m in g if m not in placed and g[m] <= placed)
        assert layer, f"import cycle among {sorted(set(g) - placed)}"
        out.append(layer)
        placed.update(layer)
    return out


def test_the_modules_form_layers():
    """No import cycle: neither among the top-level imports nor among all imports together
    once the `plot` methods' deferred imports of dipte.plots are set aside."""
    layers(graph())
    found = layers(graph(deferred=True))
    order = {m: k for k, layer in enumerate(found) for m in layer}
    # The bottom: the file helpers beside the compiled module; the top: the package's face.
    assert order["_files"] == 0 and order["__init__"] == len(found) - 1
    assert order["pitch"] < order["nonlinear"] < order["floquet"] < order["report"]
    assert order["chart"] < order["distributed"] < order["uq"] < order["plots"]
    # docs/contributing.md lists the same layers.
    text = " ".join((ROOT / "docs" / "contributing.md").read_text().split())
    listed = text.split("(the compiled module under them all): ", 1)[1].split(" at the top", 1)[0]
    assert [sorted(re.findall(r"`(\w+)`", layer)) for layer in listed.split(";")] == found
