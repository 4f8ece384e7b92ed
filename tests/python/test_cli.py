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
    # Every number as {"value", "unit"} (docs/cli.md, "JSON"), as results.json holds them.
    assert data["period"]["unit"] == "s" and abs(data["period"]["value"] - value) <= tol
    assert data["perigee_speed"]["unit"] == "m/s"
    assert data["perigee_speed"]["value"] > data["apogee_speed"]["value"]
    assert data["eccentricity"]["unit"] == "-" and data["profile_source"] == "embedded:mean"
    assert not any(key.endswith(("_s", "_km", "_m_s", "_kg_m3")) for key in data)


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
        assert {"--set", "--quiet", "--json"} <= options, name
        assert [a.dest for a in sub._actions if not a.option_strings] == ["config"], name


def _help(sub, option):
    return sub._option_string_actions[option].help


def test_one_spelling_for_threads_and_outputs():
    commands = _subcommands()
    threaded = {name for name, sub in commands.items() if "--threads" in sub._option_string_actions}
    # Every command that can run parallel work (a geometry's aerodynamic tables included).
    assert threaded == {"simulate", "floquet", "continuation", "sweep", "uq", "mission", "analyze", "aero"}
    helps = {_help(commands[name], "--threads") for name in threaded}
    assert len(helps) == 1 and "same as --set sweep.threads=" in helps.pop()
    for name, sub in commands.items():
        for option, action in sub._option_string_actions.items():
            if action.help == "==SUPPRESS==":
                continue  # an old spelling (test_renamed_options_still_work)
            if option in ("--csv", "--npz", "--zarr", "--plot", "--plot-pressure", "--json-summary"):
                assert action.metavar == "PATH", (name, option)
            if option.endswith("-dir"):
                assert action.metavar == "DIR", (name, option)
            assert option not in ("--summary", "--output"), (name, option)


def test_renamed_options_still_work(tmp_path, capsys):
    from dipte.cli import RENAMED
    assert RENAMED["uq"] == {"--summary": "--json-summary"} and RENAMED["analyze"] == {"--output": "--output-dir"}
    parser = cli.build_parser()
    for argv, dest, value in ((["analyze", "--output", "d"], "output_dir", "d"),
                              (["uq", "--summary", "s.json"], "json_summary", "s.json")):
        args = parser.parse_args(argv)
        assert getattr(args, dest) == value
        err = capsys.readouterr().err
        assert f"warning: {argv[1]} is deprecated" in err and RENAMED[argv[0]][argv[1]] in err
    assert parser.parse_args(["analyze", "--output-dir", "d"]).output_dir == "d"
    assert capsys.readouterr().err == ""  # the new spelling: no warning
    # The old help does not list the old spelling.
    assert "--summary " not in _subcommands()["uq"].format_help()


def test_config_then_overrides_in_command_line_order(tmp_path, capsys):
    f = tmp_path / "c.toml"
    f.write_text("[orbit]\napogee_km = 800.0\n")
    # The summary's apogee comes back from a and e: a few ulps of rounding (1e-12 is ~1000 ulps).
    apogee = lambda: pytest.approx(json.loads(capsys.readouterr().out)["apogee_altitude"]["value"], rel=1e-12)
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
    assert by_options[0]["inputs"]["orbits"] == {"value": 2, "unit": "orbits"}
    assert by_options[0]["inputs"]["forcing"] == "none"


def test_no_abbreviations_and_did_you_mean(capsys):
    cases = [
        (["orbit", "--apog", "800"], "unrecognized arguments: --apog; did you mean '--apogee-km'?"),
        (["simulate", "--plot-di", "x"], "did you mean '--plot-dir'?"),   # no prefix matching (--plot is its own)
        (["orbit", "--apogee-kn=800"], "did you mean '--apogee-km'?"),
        (["analyse"], "invalid choice: 'analyse'"),
        (["simulate", "--forcing", "keplr"], "did you mean 'kepler'?"),
        (["simulate", "--nonlinaer"], "did you mean '--nonlinear'?"),
    ]
    for argv, message in cases:
        with pytest.raises(SystemExit) as info:
            cli.main(argv)
        assert info.value.code == 2, argv
        assert message in capsys.readouterr().err, argv
    with pytest.raises(SystemExit):
        cli.main(["analyse"])
    assert "did you mean 'analyze'?" in capsys.readouterr().err
    # A far typo gets no suggestion (difflib's ratio below SUGGESTION_CUTOFF), not the nearest name.
    for argv in (["nosuch"], ["orbit", "--frobnicate"], ["simulate", "--forcing", "zzz"]):
        with pytest.raises(SystemExit) as info:
            cli.main(argv)
        assert info.value.code == 2, argv
        err = capsys.readouterr().err
        assert "did you mean" not in err and ("invalid choice" in err or "unrecognized" in err), (argv, err)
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
    assert out["cells"] == {"value": 3, "unit": "-"} and out["seconds"]["unit"] == "s"
    assert out["time_per_cell"]["unit"] == "us" and out["written"] == []
    assert sum(f["value"] for f in out["fractions"].values()) == pytest.approx(1.0, abs=1e-15)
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
    rows = json.loads(capsys.readouterr().out)
    assert {r["family"] for r in rows} >= {"sncn", "fourier"}
    assert rows[0]["harmonics"] == {"value": 5, "unit": "-"} and rows[0]["held_out_rms"]["unit"] == "kg/m^3"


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


def test_quantities_moves_units_out_of_the_names():
    # Independent of any command: the rule of docs/cli.md's "JSON" on a made-up result.
    out = cli.quantities({"period_s": 1.5, "ftle_per_orbit": 0.1, "ftle_per_s": 2e-5, "inertia": 0.04,
                          "horizon_orbits": None, "stable": True, "name": "x", "count": 3,
                          "rows": [{"alpha_deg": 1.0}], "already": {"value": 2.0, "unit": "m"},
                          "multipliers": [[1.0, 0.0], [0.5, 0.0]], "written": ["a.csv"]})
    assert out == {"period": {"value": 1.5, "unit": "s"},
                   "ftle_per_orbit": {"value": 0.1, "unit": "per orbit"},  # one figure, two units: full names
                   "ftle_per_s": {"value": 2e-5, "unit": "1/s"},
                   "inertia": {"value": 0.04, "unit": "kg m^2"},  # the registry parameter's unit
                   "horizon": {"value": None, "unit": "orbits"}, "stable": True, "name": "x",
                   "count": {"value": 3, "unit": "-"}, "rows": [{"alpha": {"value": 1.0, "unit": "deg"}}],
                   "already": {"value": 2.0, "unit": "m"},
                   "multipliers": {"value": [[1.0, 0.0], [0.5, 0.0]], "unit": "-"}, "written": ["a.csv"]}


def test_aero_takes_a_configuration_and_the_vehicle_as_an_option(tmp_path, capsys):
    from pathlib import Path
    vehicle = Path(__file__).resolve().parents[2] / "data" / "vehicle_3u_rear_panels.toml"
    assert cli.main(["aero", "--vehicle", str(vehicle), "--alpha-step-deg", "90", "--json", "--quiet"]) == 0
    captured = capsys.readouterr()
    new = json.loads(captured.out)
    assert captured.err == ""
    config = tmp_path / "c.toml"
    config.write_text(f"[aero]\nvehicle = {json.dumps(str(vehicle))}\n")
    assert cli.main(["aero", str(config), "--alpha-step-deg", "90", "--json", "--quiet"]) == 0
    by_config = json.loads(capsys.readouterr().out)
    assert cli.main(["aero", str(vehicle), "--alpha-step-deg", "90", "--json", "--quiet"]) == 0  # the old spelling
    captured = capsys.readouterr()
    old = json.loads(captured.out)
    assert "the vehicle as the positional argument is deprecated" in captured.err
    for out in (by_config, old):
        assert out["cma"] == new["cma"] and out["inputs"]["source"] == new["inputs"]["source"]
    assert new["cma"]["value"] < 0 and new["trims"][0]["alpha"]["unit"] == "deg"
    assert cli.main(["aero", "--alpha-step-deg", "90"]) == 2
    assert "no vehicle: name a vehicle file or mesh with --vehicle PATH" in capsys.readouterr().err
