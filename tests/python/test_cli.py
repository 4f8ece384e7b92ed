"""The `dipte` command line: the orbit summary (README's first command today) and exit codes."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

from dipte import cli


def test_orbit_summary_text(capsys):
    assert cli.main(["orbit"]) == 0
    out = capsys.readouterr().out
    assert "eccentricity        0.0366132" in out
    assert "period              5615.19 s" in out
    assert "2.5434e-10 kg/m^3 at perigee" in out and "6.1893e-14 kg/m^3 at apogee" in out
    assert "NRLMSISE-00" in out


def test_orbit_summary_json(capsys, golden):
    assert cli.main(["orbit", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    value, tol = golden("dipte_period_s")
    assert abs(data["period_s"] - value) <= tol
    assert data["perigee_speed_m_s"] > data["apogee_speed_m_s"]


def test_errors_exit_1_usage_exits_2(capsys, tmp_path):
    assert cli.main(["orbit", "--apogee-km", "100", "--perigee-km", "200"]) == 1
    assert "apogee altitude 100 km is below the perigee altitude 200 km" in capsys.readouterr().err
    assert cli.main(["orbit", "--profile", str(tmp_path / "none.txt")]) == 1
    with pytest.raises(SystemExit) as info:
        cli.main(["orbit", "--apogee-km", "high"])
    assert info.value.code == 2


def test_console_script_runs():
    proc = subprocess.run([sys.executable, "-m", "dipte.cli", "orbit"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "5615.19 s" in proc.stdout
