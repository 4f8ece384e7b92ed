"""The README's and the docs' examples run and print what the page shows.

A fenced ```python or ```sh block preceded by the line `<!-- snippet: run -->` is run, in page
order, each on its own (a fresh interpreter or shell in an empty folder that holds links to
the repository's `data/` and a `.venv/bin/dipte` that runs the package under test), so every
example is self-contained. When a ```text block follows it directly, the snippet's stdout must
equal that block line by line, except where the block writes `...`: inside a line it stands
for any text (a timing, a path), on a line of its own for any number of lines.
`<!-- snippet: skip REASON -->` marks an example that is not run (too slow for the test
suite, or needing a cluster), with the reason; every ```python and ```sh block of README.md
carries one of the two markers, so no example of the README goes unchecked by accident.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = ["README.md", *sorted(str(p.relative_to(ROOT)) for p in (ROOT / "docs").glob("*.md"))]
_MARKER = re.compile(r"^<!-- snippet: (run|skip)(?: ([^\n]*?))? -->\n```(\w+)\n(.*?)^```\n", re.S | re.M)
_BLOCK = re.compile(r"^```(python|sh)\n", re.M)
_OUTPUT = re.compile(r"\s*```text\n(.*?)^```\n", re.S | re.M)  # matched where a block ends


def snippets(page: str) -> list[dict]:
    """Every marked block of a page: its line, mode, skip reason, language, code, expected output."""
    text = (ROOT / page).read_text()
    found = []
    for m in _MARKER.finditer(text):
        out = _OUTPUT.match(text, m.end())
        found.append(dict(page=page, line=text[:m.start()].count("\n") + 2, mode=m.group(1),
                          reason=m.group(2), lang=m.group(3), code=m.group(4),
                          expected=out.group(1) if out else None))
    return found


ALL = [s for page in PAGES for s in snippets(page)]
RUN = [s for s in ALL if s["mode"] == "run"]


def expected_pattern(expected: str) -> re.Pattern:
    parts = []
    for line in expected.rstrip("\n").split("\n"):
        if line.strip() == "...":
            parts.append(r"(?:[^\n]*\n)*?")
        else:
            parts.append(".*?".join(re.escape(p) for p in line.rstrip().split("...")) + r"\n")
    return re.compile("".join(parts) + r"\Z", re.S)


def test_expected_pattern_is_strict_but_for_ellipses():
    assert expected_pattern("a 1.5 b\n").match("a 1.5 b\n")
    assert not expected_pattern("a 1.5 b\n").match("a 1.6 b\n")
    assert not expected_pattern("a\n").match("a\nb\n")
    assert expected_pattern("took ... s\n").match("took 0.25 s\n")
    assert expected_pattern("a\n...\nz\n").match("a\nb\nc\nz\n")
    assert not expected_pattern("a\n...\nz\n").match("a\nb\nc\ny\n")


def test_every_readme_example_is_marked():
    text = (ROOT / "README.md").read_text()
    blocks = [text[:m.start()].count("\n") + 1 for m in _BLOCK.finditer(text)]
    marked = {s["line"] for s in ALL if s["page"] == "README.md"}
    assert blocks, "README.md has no examples"
    assert [line for line in blocks if line not in marked] == []
    assert all(s["reason"] for s in ALL if s["mode"] == "skip"), "a skipped example says why"


def test_the_readme_and_the_docs_have_runnable_examples():
    pages = {s["page"] for s in RUN}
    assert "README.md" in pages and "docs/getting_started.md" in pages
    assert all(s["expected"] is not None for s in RUN if s["page"] == "README.md")


@pytest.fixture(scope="module")
def sandbox(tmp_path_factory):
    """An empty working folder with data/ and a .venv/bin/dipte for the package under test."""
    d = tmp_path_factory.mktemp("snippets")
    (d / "data").symlink_to(ROOT / "data")
    bin_dir = d / ".venv" / "bin"
    bin_dir.mkdir(parents=True)
    (bin_dir / "dipte").write_text(f'#!/bin/sh\nexec "{sys.executable}" -c '
                                   '"import sys; from dipte.cli import entry; sys.exit(entry())" "$@"\n')
    (bin_dir / "dipte").chmod(0o755)
    (bin_dir / "python").symlink_to(sys.executable)
    return d


@pytest.mark.parametrize("snippet", RUN, ids=[f"{s['page']}:{s['line']}" for s in RUN])
def test_snippet_runs_and_prints_what_the_page_shows(snippet, sandbox, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    for name in ("data", ".venv"):
        (work / name).symlink_to(sandbox / name)
    env = {**os.environ, "PATH": f"{sandbox / '.venv' / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}",
           "MPLBACKEND": "Agg", "COLUMNS": "100"}
    cmd = [sys.executable, "-c", snippet["code"]] if snippet["lang"] == "python" else \
        ["bash", "-e", "-o", "pipefail", "-c", snippet["code"]]
    proc = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True, timeout=600)
    where = f"{snippet['page']} line {snippet['line']}"
    assert proc.returncode == 0, f"{where} failed:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    if snippet["expected"] is not None:
        assert expected_pattern(snippet["expected"]).match(proc.stdout), \
            f"{where} printed:\n{proc.stdout}\nthe page shows:\n{snippet['expected']}"


def test_the_readme_headline_table_is_what_a_run_at_the_defaults_gives():
    """README.md's table of the default design point, regenerated (tools/readme_headline.py:
    Floquet on both models, the forced periodic motion, three margins; about 2 CPU-s)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("readme_headline", ROOT / "tools" / "readme_headline.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    assert tool.headline() == tool.readme_table()
