"""The bad-input corpus (tests/bad_inputs/cases.txt) through every entry point that takes
each input: the Python API (and the .npz loaders, entry "load"), the dipte commands and
dipte_sweep. Each must fail with a dipte error whose message holds the expected fragment
(file, line and value where there are ones), exit 1 from a command, print no traceback, and
write nothing."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import dipte
from dipte import _core, cli

CORPUS = Path(__file__).resolve().parents[1] / "bad_inputs"


def _cases():
    for line in (CORPUS / "cases.txt").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            name, entries, fragment = (part.strip() for part in line.split("|", 2))
            for entry in entries.split():
                yield pytest.param(name, entry, fragment, id=f"{entry}-{name}")


def _command(name: str, entry: str, out: Path) -> list[str]:
    """The command line of one entry point for one corpus file (out: a folder to write in)."""
    path = str(CORPUS / name)
    profile = ["--set", f"atmosphere.profile={path!r}"]
    is_profile = name.startswith("profile_")
    csv = ["--csv", str(out / "c.csv")]
    if entry == "config":
        return ["config", "--check", *(profile if is_profile else [path])]
    if entry == "orbit":
        return ["orbit", "--profile", path]
    if entry == "sweep":
        return ["sweep", *(profile if is_profile else [path]), *csv]
    if entry == "analyze":
        return ["analyze", *(profile if is_profile else [path]), "--quick", "--output-dir", str(out / "report")]
    if entry == "simulate":
        return ["simulate", path, "--plot-dir", str(out / "plots")]
    if entry == "dipte_sweep":
        return [*(profile if is_profile else [path]), *csv]
    if entry == "uq":
        return ["uq", *(profile if is_profile else [path]), "--npz", str(out / "u.npz")]
    if entry == "aero":
        return ["aero", "--vehicle", path, "--npz", str(out / "a.npz"), "--csv", str(out / "a.csv")]
    raise AssertionError(entry)


@pytest.mark.parametrize("name, entry, fragment", list(_cases()))
def test_bad_input_is_refused_everywhere(tmp_path, capsys, name, entry, fragment):
    assert (CORPUS / name).is_file(), name
    out = tmp_path / "out"
    out.mkdir()
    if entry == "load":  # a file dipte reads back (.npz), through its loader
        from dipte import uq
        load = dipte.chart.Chart.load_npz if name.startswith("chart_") else uq.UqResult.load_npz
        with pytest.raises(dipte.InputError) as info:
            load(str(CORPUS / name))
        message = str(info.value)
    elif entry == "api":
        with pytest.raises(dipte.InputError) as info:
            if name.startswith("profile_"):
                dipte.orbit.DensityProfile.from_file(str(CORPUS / name))
            else:
                config = dipte.load_config(str(CORPUS / name))
                _core.check_config(config)
                _core.chart_spec(config)
        message = str(info.value)
    elif entry == "aero_api":
        from dipte import aero
        with pytest.raises(dipte.InputError) as info:
            path = str(CORPUS / name)
            vehicle = aero.load_vehicle(path) if name.endswith(".toml") else aero.mesh_vehicle(path)
            aero.aero_database(vehicle, [0.0])
        message = str(info.value)
    elif entry == "dipte_sweep":
        exe = shutil.which("dipte_sweep", path=str(Path(sys.executable).parent))
        run = subprocess.run([exe, *_command(name, entry, out), "--quiet"], cwd=tmp_path,
                             capture_output=True, text=True, timeout=60)
        assert run.returncode == 1, run.stderr
        message = run.stderr
    else:
        cwd = os.getcwd()
        os.chdir(tmp_path)
        try:
            code = cli.main([*_command(name, entry, out), "--quiet"])
        finally:
            os.chdir(cwd)
        captured = capsys.readouterr()
        assert code == 1, captured.err
        message = captured.err
        assert captured.err.count("\n") == 1 and captured.err.startswith(f"dipte {entry}: error: "), captured.err
    assert fragment in message, message
    assert "Traceback" not in message
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["out"], "nothing written"
