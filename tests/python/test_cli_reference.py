"""docs/cli.md is the parser's own help text: regenerated, it does not change, and it names
every subcommand."""
from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _tool():
    spec = importlib.util.spec_from_file_location("make_cli_reference", ROOT / "tools" / "make_cli_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_cli_reference_is_current():
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "make_cli_reference.py"), "--check"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_the_cli_reference_has_every_subcommand_with_its_options():
    from dipte.cli import build_parser
    tool = _tool()
    page = (ROOT / "docs" / "cli.md").read_text()
    names = list(tool.subcommands(build_parser()))
    assert {"floquet", "sweep", "analyze", "uq", "mission", "aero"} <= set(names)
    for name in names:
        assert f"## dipte {name}\n" in page
    assert "--margins-about" in page and "--set" in page
