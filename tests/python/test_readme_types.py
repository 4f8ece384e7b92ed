"""mypy over the Python examples of README.md, the docs pages and the gallery (docs/examples/): each ```python block
type-checks against dipte's stubs (python/dipte/_core/*.pyi and the Python layer's
annotations), so an example and the types it shows a user cannot drift apart."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


# In the order a user meets them: the README, getting started, then the topic pages.
PAGES = ["README.md", "docs/getting_started.md", "docs/usage.md", "docs/charts.md", "docs/uq.md",
         "docs/distributed.md", "docs/aero.md"]


def readme_python_blocks() -> list[tuple[str, str]]:
    """(page and line number, code) of every ```python block in the pages, but those marked
    `<!-- mypy: skip REASON -->` on the line before."""
    blocks = []
    for page in PAGES:
        text = (ROOT / page).read_text()
        for m in re.finditer(r"^```python\n(.*?)^```", text, flags=re.S | re.M):
            if text[:m.start()].endswith("-->\n") and "<!-- mypy: skip " in text[:m.start()].rsplit("\n", 2)[-2]:
                continue  # a block whose library has no usable types says so, with the reason
            blocks.append((f"{page} line {text[:m.start()].count(chr(10)) + 2}", m.group(1)))
    return blocks


def test_readme_has_python_examples():
    assert len(readme_python_blocks()) >= 8
    assert any(where.startswith("README.md") for where, _ in readme_python_blocks())


def test_readme_python_examples_type_check(tmp_path):
    # The blocks of a page read as one session, each building on the ones before it (as a user
    # types them into one notebook): one module per page, each block marked by its line; the
    # README's and getting started's blocks begin the usage page's session.
    sessions: dict[str, str] = {}
    for where, code in readme_python_blocks():
        page = where.split(" line ")[0]
        name = "usage" if page in ("README.md", "docs/getting_started.md", "docs/usage.md") else Path(page).stem
        sessions[name] = sessions.get(name, "") + f"# {where}\n{code}"
    files = []
    for name, text in sessions.items():
        path = tmp_path / f"examples_{name}.py"
        path.write_text(text)
        files.append(str(path))
    # The tutorial and gallery scripts, each a session of its own.
    files += [str(p) for p in sorted((ROOT / "docs" / "examples").glob("plot_*.py"))]
    # The package from the source tree (its stubs beside it): an editable install's import
    # hook is invisible to mypy.
    env = {**os.environ, "MYPYPATH": str(ROOT / "python")}
    proc = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", str(tmp_path / "cache"),
                           "--strict-equality", "--warn-redundant-casts", "--show-error-codes", *files],
                          capture_output=True, text=True, env=env, cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout[-6000:] + proc.stderr[-2000:]
