"""The tutorial and gallery (docs/examples/): every plot function of dipte.plots is shown
there with the code that makes it. The examples themselves run when the documentation is
built (scripts/test.sh: Sphinx with sphinx-gallery, warnings as errors, a failing example
fails the build); they are type-checked by tests/python/test_readme_types.py."""
from __future__ import annotations

import ast
from pathlib import Path

from dipte import plots

EXAMPLES = Path(__file__).resolve().parents[2] / "docs" / "examples"


def _examples() -> list[Path]:
    return sorted(EXAMPLES.glob("plot_*.py"))


def test_every_plot_function_is_in_the_gallery():
    called = set()
    for path in _examples():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "plots":
                called.add(node.attr)
    public = {n for n in dir(plots) if n.startswith("plot_") and callable(getattr(plots, n))}
    assert sorted(public - called) == []


def test_every_example_has_a_title_and_a_text():
    assert (EXAMPLES / "README.txt").read_text().splitlines()[1].startswith("====")
    assert _examples()[0].name == "plot_00_tutorial.py"
    for path in _examples():
        doc = ast.get_docstring(ast.parse(path.read_text()))
        assert doc, path.name
        lines = doc.splitlines()
        # sphinx-gallery's page title: a line underlined by '=' of at least its length
        assert len(lines) > 3 and set(lines[1]) == {"="} and len(lines[1]) >= len(lines[0]), path.name
