"""mypy over README's Python examples: each ```python block type-checks against dipte's
stubs (python/dipte/_core/*.pyi and the Python layer's annotations), so an example and the
types it shows a user cannot drift apart."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def readme_python_blocks() -> list[tuple[int, str]]:
    """(line number, code) of every ```python block in README.md."""
    text = (ROOT / "README.md").read_text()
    blocks = []
    for m in re.finditer(r"^```python\n(.*?)^```", text, flags=re.S | re.M):
        blocks.append((text[:m.start()].count("\n") + 2, m.group(1)))
    return blocks


def test_readme_has_python_examples():
    assert len(readme_python_blocks()) >= 8


def test_readme_python_examples_type_check(tmp_path):
    # The blocks read as one session, each building on the ones before it (as a user types
    # them into one notebook): one module, each block marked by its README line.
    path = tmp_path / "readme_examples.py"
    path.write_text("".join(f"# README.md line {line}\n{code}" for line, code in readme_python_blocks()))
    files = [str(path)]
    # The package from the source tree (its stubs beside it): an editable install's import
    # hook is invisible to mypy.
    env = {**os.environ, "MYPYPATH": str(ROOT / "python")}
    proc = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir", str(tmp_path / "cache"),
                           "--strict-equality", "--warn-redundant-casts", "--show-error-codes", *files],
                          capture_output=True, text=True, env=env, cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout[-6000:] + proc.stderr[-2000:]
