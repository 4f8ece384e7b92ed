"""The three-axis attitude simulation from Python and the CLI (docs/attitude.md), and the
lateral derivatives from the geometry in `dipte aero`'s result."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import aero, cli

EXAMPLE = Path(__file__).resolve().parents[2] / "data" / "vehicle_3u_rear_panels.toml"
TIGHT = dipte._core.IntegratorOptions("adams", 1e-12, 1e-14, 1000000)


def test_planar_three_axis_pitch_is_the_nonlinear_pitch():
    model = dipte._core.make_pitch_model(dipte.ModelSpec())
    run = dipte.attitude.simulate_attitude(model, 2, pitch0=math.radians(2), points_per_orbit=100, options=TIGHT)
    pitch = dipte.simulate_nonlinear(model, math.radians(2), 0.0, 2, points_per_orbit=100, options=TIGHT)
    np.testing.assert_allclose(run.pitch_deg, np.degrees(pitch.alpha), rtol=0, atol=1e-6)
    assert np.max(np.abs(run.roll_deg)) < 1e-10 and np.max(np.abs(run.yaw_deg)) < 1e-10
    q = run.quaternion
    np.testing.assert_allclose(np.sum(q * q, axis=1), 1.0, rtol=0, atol=1e-14)


def test_history_as_dict_and_plot(tmp_path):
    model = dipte._core.make_pitch_model(dipte.ModelSpec())
    run = dipte.attitude.simulate_attitude(model, 0.5, roll0=1e-3, yaw0=1e-3, points_per_orbit=40)
    d = run.to_dict()
    assert len(d["time_s"]) == 21 and len(d["quaternion"][0]) == 4 and len(d["rate_deg_s"][0]) == 3
    assert d["roll_deg"][0] == pytest.approx(math.degrees(1e-3), rel=1e-12)
    assert d["inputs"]["yaw0_deg"] == pytest.approx(math.degrees(1e-3))
    json.dumps(d)
    png = tmp_path / "attitude.png"
    run.plot(png)
    assert png.stat().st_size > 10000


def test_bad_initial_state_names_it():
    model = dipte._core.make_pitch_model(dipte.ModelSpec())
    with pytest.raises(dipte.InputError, match="initial yaw = 2"):
        dipte.attitude.simulate_attitude(model, 1, yaw0=2.0)
    with pytest.raises(dipte.InputError, match="initial roll rate"):
        dipte.attitude.simulate_attitude(model, 1, roll_rate0=float("nan"))


def test_cli_simulate_axes_3(tmp_path, capsys):
    png = tmp_path / "a.png"
    assert cli.main(["simulate", "--axes", "3", "--orbits", "0.5", "--points-per-orbit", "40",
                     "--roll0-deg", "0.05", "--yaw0-deg", "0.05", "--json", "--quiet", "--plot", str(png)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["inputs"]["roll0"]["value"] == pytest.approx(0.05) and out["max_abs_pitch"]["value"] > 1
    assert out["inputs"]["roll0"]["unit"] == out["max_abs_pitch"]["unit"] == "deg"
    assert png.exists()
    assert cli.main(["simulate", "--axes", "3", "--orbits", "0.5", "--points-per-orbit", "40"]) == 0
    assert "max |roll|" in capsys.readouterr().out
    assert cli.main(["simulate", "--axes", "3", "--orbits", "0.5", "--yaw0-deg", "95"]) == 1
    assert "--yaw0-deg" in capsys.readouterr().err
    assert cli.main(["simulate", "--axes", "3", "--orbits", "0.5", "--roll0-deg", "nan"]) == 1
    assert "--roll0-deg" in capsys.readouterr().err
    assert cli.main(["simulate", "--plot", str(tmp_path / "b.png")]) == 2  # --plot is the three-axis figure
    assert cli.main(["simulate", "--axes", "3", "--nonlinear"]) == 2
    with pytest.raises(SystemExit):
        cli.main(["simulate", "--axes", "2"])


def test_aero_reports_lateral_derivatives(capsys):
    """The example vehicle's four rear panels keep the square cross-section's quarter-turn symmetry
    about x, so C_nbeta = -C_ma and C_nr = C_mq (docs/attitude.md)."""
    db = aero.aero_database(aero.load_vehicle(EXAMPLE), [-10, 0, 10], threads=1)
    d = db.lateral
    assert set(d) == {"clbeta", "cnbeta", "clp", "clr", "cnp", "cnr"}
    assert d["cnbeta"] == pytest.approx(-db.cma, rel=1e-9) and d["cnbeta"] > 0
    assert d["cnr"] == pytest.approx(db.cmq, rel=1e-9)
    assert db.summary()["lateral"] == d and db.as_dict()["lateral"] == d
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--alpha-step-deg", "10", "--json", "--quiet"]) == 0
    assert json.loads(capsys.readouterr().out)["lateral"]["cnbeta"]["value"] == pytest.approx(d["cnbeta"], rel=1e-12)
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--alpha-step-deg", "10"]) == 0
    assert "C_nbeta" in capsys.readouterr().out
