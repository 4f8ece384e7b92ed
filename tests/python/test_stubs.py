"""The committed type stubs of the compiled module match what pybind11-stubgen generates from
it now (so they cannot go stale), and name every public object of dipte._core."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_committed_stubs_are_current():
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "make_stubs.py"), "--check"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr


def test_stubs_name_every_public_object():
    import ast
    import dipte._core as core
    tree = ast.parse((ROOT / "python" / "dipte" / "_core" / "__init__.pyi").read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    declared |= {a.asname or a.name for n in tree.body if isinstance(n, ast.ImportFrom) and n.level == 1
                 for a in n.names}  # submodules (aero), each with its own stub file
    declared |= {t.id for n in tree.body if isinstance(n, (ast.Assign, ast.AnnAssign))
                 for t in (n.targets if isinstance(n, ast.Assign) else [n.target]) if isinstance(t, ast.Name)}
    public = {name for name in dir(core) if not name.startswith("_")}
    assert public <= declared, sorted(public - declared)
