"""The `dipte` command line: the orbit summary (README's first command today) and exit codes."""
from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest

import dipte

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


# ---- the convention every subcommand follows (README, "From the shell") ---------------------

def _subcommands():
    parser = cli.build_parser()
    action = next(a for a in parser._actions if a.dest == "command")
    return action.choices


def test_every_subcommand_takes_config_set_quiet_and_json():
    for name, sub in _subcommands().items():
        options = set(sub._option_string_actions)
        assert not sub.allow_abbrev, name
        if name == "aero":  # its input is a vehicle (a vehicle file or a mesh), not a configuration
            assert {"--quiet", "--json"} <= options
            assert [a.dest for a in sub._actions if not a.option_strings] == ["vehicle"]
            continue
        assert {"--set", "--quiet", "--json"} <= options, name
        assert [a.dest for a in sub._actions if not a.option_strings] == ["config"], name


def test_config_then_overrides_in_command_line_order(tmp_path, capsys):
    f = tmp_path / "c.toml"
    f.write_text("[orbit]\napogee_km = 800.0\n")
    # The summary's apogee comes back from a and e: a few ulps of rounding (1e-12 is ~1000 ulps).
    apogee = lambda: pytest.approx(json.loads(capsys.readouterr().out)["apogee_altitude_km"], rel=1e-12)
    assert cli.main(["orbit", str(f), "--json"]) == 0
    assert apogee() == 800
    # An option that stands for a key is an override like --set: the last one given wins.
    assert cli.main(["orbit", str(f), "--apogee-km", "900", "--set", "orbit.apogee_km=650.0", "--json"]) == 0
    assert apogee() == 650
    assert cli.main(["orbit", str(f), "--set", "orbit.apogee_km=650.0", "--apogee-km=900", "--json"]) == 0
    assert apogee() == 900


def test_options_and_their_configuration_keys_give_the_same_run(capsys):
    def run(*argv):
        assert cli.main(["simulate", "--json", *argv]) == 0
        return json.loads(capsys.readouterr().out)
    by_options = run("--orbits", "2", "--cma", "-3", "--forcing", "none", "--no-gravity-gradient")
    by_keys = run("--set", "pitch.orbits=2.0", "--set", "coefficients.cma=-3.0", "--set", "model.forcing=none",
                  "--set", "model.gravity_gradient=false")
    assert by_options == by_keys
    assert by_options[0]["inputs"]["orbits"] == 2 and by_options[0]["inputs"]["forcing"] == "none"


def test_no_abbreviations_and_did_you_mean(capsys):
    cases = [
        (["orbit", "--apog", "800"], "unrecognized arguments: --apog; did you mean '--apogee-km'?"),
        (["simulate", "--plot-di", "x"], "did you mean '--plot-dir'?"),   # no prefix matching (--plot is its own)
        (["orbit", "--apogee-kn=800"], "did you mean '--apogee-km'?"),
        (["analyse"], "invalid choice: 'analyse'"),
        (["simulate", "--forcing", "keplr"], "did you mean 'kepler'?"),
    ]
    for argv, message in cases:
        with pytest.raises(SystemExit) as info:
            cli.main(argv)
        assert info.value.code == 2, argv
        assert message in capsys.readouterr().err, argv
    with pytest.raises(SystemExit):
        cli.main(["analyse"])
    assert "did you mean 'analyze'?" in capsys.readouterr().err
    # Configuration keys and parameter names: the engine's suggestion, exit 1.
    assert cli.main(["orbit", "--set", "orbit.apogee=800"]) == 1
    assert "unknown key 'orbit.apogee'; did you mean 'orbit.apogee_km'?" in capsys.readouterr().err
    axes = "sweep.axes=[{name='cmaa',start=-2.0,stop=-1.0,num=2,scale='linear'}]"
    assert cli.main(["sweep", "--set", axes, "--quiet"]) == 1
    assert "did you mean 'cma'?" in capsys.readouterr().err


def test_json_everywhere(tmp_path, capsys):
    import tomllib  # Python >= 3.11, as `dipte config --json` needs
    axes = "sweep.axes=[{name='cma',start=-2.0,stop=-1.0,num=3,scale='linear'}]"
    assert cli.main(["sweep", "--set", axes, "--quiet", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["cells"] == 3 and sum(out["fractions"].values()) == pytest.approx(1.0, abs=1e-15)
    assert cli.main(["config", "--keys", "--json"]) == 0
    keys = json.loads(capsys.readouterr().out)
    assert "orbit.apogee_km" in keys and "[km]" in keys["orbit.apogee_km"]
    assert cli.main(["config", "--set", "orbit.apogee_km=750.0", "--json"]) == 0
    effective = json.loads(capsys.readouterr().out)
    assert effective["orbit"]["apogee_km"] == 750
    assert effective == tomllib.loads(dipte.Config().override("orbit.apogee_km=750.0").to_toml())
    f = tmp_path / "c.toml"
    f.write_text("[orbit]\napogee_km = 800.0\n")
    assert cli.main(["config", str(f), "--check", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"config": str(f), "valid": True}
    assert cli.main(["fit", "--harmonics", "5", "--json", "--quiet"]) == 0
    assert {r["family"] for r in json.loads(capsys.readouterr().out)} >= {"sncn", "fourier"}


def test_quiet_leaves_stderr_empty(tmp_path, capsys):
    assert cli.main(["fit", "--harmonics", "5", "--plot", str(tmp_path / "f.png"), "--quiet"]) == 0
    assert capsys.readouterr().err == "" and (tmp_path / "f.png").exists()
    assert cli.main(["fit", "--harmonics", "5", "--plot", str(tmp_path / "g.png")]) == 0
    assert f"wrote {tmp_path / 'g.png'}" in capsys.readouterr().err


def test_simulate_on_the_defaults_prints_short_numbers_and_says_where_the_linear_model_ends(capsys):
    # The default forced response leaves the linear model's range (|alpha| > 10 deg) and runs to
    # about 1e120 deg: printed with 4 significant digits, never as a 121-digit number.
    assert cli.main(["simulate", "--quiet"]) == 0
    out = capsys.readouterr().out
    numbers = re.findall(r"[-+]?(?:\d[\d,]*\.?\d*|\.\d+)(?:e[-+]?\d+)?", out, flags=re.I)
    assert numbers and max(len(n) for n in numbers) <= 12, sorted(numbers, key=len)[-3:]
    assert "beyond the linear model's range: |alpha| > 10 deg from" in out
    final = float(re.search(r"final alpha (\S+) deg", out).group(1))
    assert abs(final) > 1e100 and re.search(r"final alpha -?\d\.\d{3}e\+\d+ deg", out)


def test_simulate_within_the_linear_range_keeps_its_decimals(capsys):
    # The paper's homogeneous model in still air is Hill stable (phi = 0.987): |alpha| stays near 2 deg.
    assert cli.main(["simulate", "--quiet", "--no-gravity-gradient", "--no-co-rotation", "--set", "model.forcing=none",
                     "--set", "pitch.orbits=2"]) == 0
    out = capsys.readouterr().out
    assert "beyond the linear model's range" not in out
    assert re.search(r"final alpha -?\d+\.\d{4} deg", out)
