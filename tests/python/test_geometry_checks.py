"""The geometry and flow checks of `dipte aero` and dipte.aero (docs/aero.md, "Geometry"), and
interruptions of the aerodynamics and of the probability sampling stopped at a chosen check of
the engine's interruption mechanism (never at a wall-clock time): exit 130 or 143, nothing
written."""
from __future__ import annotations

import os
import signal
import sys
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import _core, aero, cli

DATA = Path(__file__).resolve().parents[2] / "data"
CORPUS = Path(__file__).resolve().parents[1] / "bad_inputs"
EXAMPLE = DATA / "vehicle_3u_rear_panels.toml"


def _run(capsys, tmp_path, *argv):
    """cli.main in tmp_path: (exit code, stderr)."""
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        code = cli.main(list(argv))
    finally:
        os.chdir(cwd)
    return code, capsys.readouterr().err


def test_flow_options_have_the_profile_checks(tmp_path, capsys):
    code, err = _run(capsys, tmp_path, "aero", "--vehicle", str(EXAMPLE), "--molar-mass-kg-mol", "16", "--npz", "a.npz")
    assert code == 1
    assert err == ("dipte aero: error: --molar-mass-kg-mol must be finite and within [0.001, 1) kg/mol, got 16 "
                   "(the option is in kg/mol, not g/mol)\n")
    code, err = _run(capsys, tmp_path, "aero", "--vehicle", str(EXAMPLE), "--temperature-k", "-5", "--npz", "a.npz")
    assert code == 1 and "--temperature-k must be finite and within [1, 100000] K, got -5" in err
    assert os.listdir(tmp_path) == []
    # The same function in the API, as the profile reader uses it.
    with pytest.raises(dipte.InputError, match=r"mean molar mass must be finite and within \[0.001, 1\) kg/mol, got 16"):
        _core.aero.FlowConditions(molar_mass=16.0)


def test_a_centre_of_mass_off_the_body_is_refused_unless_stated(tmp_path, capsys):
    code, err = _run(capsys, tmp_path, "aero", "--vehicle", str(EXAMPLE), "--center-of-mass-m", "100", "0", "0",
                     "--npz", "a.npz", "--quiet")
    assert code == 1, err
    assert "--center-of-mass-m (100, 0, 0) m lies outside the bounding box of the mesh (x [" in err
    assert "center_of_mass_outside = true" in err
    assert os.listdir(tmp_path) == []
    code, err = _run(capsys, tmp_path, "aero", "--vehicle", str(EXAMPLE), "--center-of-mass-m", "100", "0", "0",
                     "--center-of-mass-outside", "--alpha-step-deg", "90", "--quiet", "--json")
    assert code == 0, err


def test_an_open_mesh_needs_an_explicit_mass_model(tmp_path):
    open_cube = str(CORPUS / "mesh_open_cube.obj")
    with pytest.raises(dipte.InputError, match="4 open edges"):
        aero.mesh_vehicle(open_cube)
    with pytest.raises(dipte.InputError, match="open_mesh.* encloses no solid"):
        aero.mesh_vehicle(open_cube, open_mesh=True)
    with pytest.raises(dipte.InputError, match="open_mesh.* encloses no solid"):
        aero.mesh_vehicle(open_cube, open_mesh=True, center_of_mass=[0.5, 0.5, 0.5], mass=1.0)
    v = aero.mesh_vehicle(open_cube, open_mesh=True, center_of_mass=[0.5, 0.5, 0.5])
    db = aero.aero_database(v, [0.0])  # aerodynamics only: the panels as given
    assert v.mass is None and db.inputs["open_mesh"] is True
    v = aero.mesh_vehicle(open_cube, open_mesh=True, center_of_mass=[0.5, 0.5, 0.5], mass=1.0,
                          inertia=[0.1, 0.1, 0.1])
    assert v.pitch_vehicle().inertia == pytest.approx(0.1)


def test_a_mesh_that_is_a_device_is_refused_before_reading(tmp_path, capsys):
    link = tmp_path / "zero.stl"
    link.symlink_to("/dev/zero")
    _core._signal_at_check(sys.maxsize, signal.SIGINT)  # counting only
    try:
        code, err = _run(capsys, tmp_path, "aero", "--vehicle", str(link), "--quiet")
    finally:
        checks = _core._signal_at_check(0, 0)
    assert code == 1
    assert err == f"dipte aero: error: mesh file '{link}' is a character device, not a regular file\n"
    assert checks == 0, "refused before a byte was read"


def test_geometry_options_are_refused_without_the_geometry(tmp_path, capsys):
    code, err = _run(capsys, tmp_path, "config", "--check", "--set", "aero.ray_cast_shadows=false")
    assert code == 1
    assert ("aero.ray_cast_shadows = false is set but aero.model = 'coefficients' does not use it" in err), err
    # A default value changes nothing: what `dipte config` writes parses back.
    written = tmp_path / "default.toml"
    written.write_text(_core.default_config_toml())
    assert _run(capsys, tmp_path, "config", "--check", str(written))[0] == 0


# --- interruptions at a chosen check ---------------------------------------------------------

def _vehicle(tmp_path, divisions: int) -> Path:
    path = tmp_path / "box.toml"
    path.write_text(f"[[box]]\nsize_m = [0.34, 0.1, 0.1]\nmass_kg = 3.6\ndivisions = {divisions}\n")
    return path


def _checks(capsys, tmp_path, *argv) -> int:
    """The interruption checks a whole run makes (counted by the test hook)."""
    _core._signal_at_check(sys.maxsize, signal.SIGINT)
    try:
        code, err = _run(capsys, tmp_path, *argv)
    finally:
        checks = _core._signal_at_check(0, 0)
    assert code == 0, err
    return checks


def _stopped(capsys, tmp_path, n: int, signum, *argv):
    _core._signal_at_check(n, signum)
    try:
        return _run(capsys, tmp_path, *argv)
    finally:
        _core._signal_at_check(0, 0)


@pytest.mark.parametrize("signum, code, word", [(signal.SIGINT, 130, "interrupted"),
                                                (signal.SIGTERM, 143, "terminated")])
def test_dipte_aero_stops_at_any_check(tmp_path, capsys, signum, code, word):
    # 24 x 24 squares a face (6912 triangles), 37 angles: reading, building, the closedness
    # check, the shadowing set-up and the curve all check; a stop at the first, a middle and
    # the last check leaves nothing behind.
    vehicle = _vehicle(tmp_path, 24)
    out = tmp_path / "out"
    out.mkdir()
    argv = ["aero", "--vehicle", str(vehicle), "--alpha-step-deg", "10", "--threads", "1", "--npz", str(out / "a.npz"),
            "--csv", str(out / "a.csv"), "--quiet"]
    total = _checks(capsys, tmp_path, *argv)
    for f in out.iterdir():
        f.unlink()
    assert total > 40
    for n in (1, total // 3, total // 2, total - 1):
        got, err = _stopped(capsys, tmp_path, n, signum, *argv)
        assert got == code and word in err and "Traceback" not in err, (n, err)
        assert list(out.iterdir()) == [], f"stopped at check {n} of {total}: nothing written"


def test_loading_a_large_vehicle_checks_in_proportion(tmp_path, capsys):
    # Building, matching the edges and setting up the panels check at least once per 65536
    # triangles of each loop: four times the triangles, at least three times the checks.
    small = _checks(capsys, tmp_path, "aero", "--vehicle", str(_vehicle(tmp_path, 32)), "--alpha-step-deg", "180",
                    "--threads", "1", "--quiet")
    large = _checks(capsys, tmp_path, "aero", "--vehicle", str(_vehicle(tmp_path, 128)), "--alpha-step-deg", "180",
                    "--threads", "1", "--quiet")
    assert large >= 3 * small, (small, large)


def test_uq_sampling_stops_at_a_check(tmp_path, capsys):
    config = tmp_path / "uq.toml"
    config.write_text("[uq]\nsamples = 262144\nindices = false\n[[uq.inputs]]\nname = 'cma'\n"
                      "distribution = 'truncated_normal'\nmean = -2.0\nstd = 0.3\nlow = -3.0\nhigh = -1.0\n")
    out = tmp_path / "out"
    out.mkdir()
    for n in (1, 3, 6):  # among the first checks: the model's set-up and the sampling
        got, err = _stopped(capsys, tmp_path, n, signal.SIGINT, "uq", str(config), "--npz", str(out / "u.npz"),
                            "--json-summary", str(out / "u.json"), "--quiet")
        assert got == 130 and "interrupted" in err and "Traceback" not in err, (n, err)
        assert list(out.iterdir()) == []


@pytest.mark.parametrize("method", ["sobol", "mc"])
def test_chunked_sampling_draws_the_one_call_points(method):
    # scipy and numpy drawn in one call, as the sampling did before it was cut into chunks.
    from scipy.stats import qmc

    from dipte import uq
    n = 4 * uq.SAMPLING_CHUNK
    options = _core.UqOptions(method=method, samples=n, scramblings=2 if method == "sobol" else 4, seed=7)
    u, replica = uq.unit_samples(3, options)
    if method == "sobol":
        blocks = []
        for child in np.random.SeedSequence(7).spawn(2):
            sobol = qmc.Sobol(3, scramble=True, bits=uq.SOBOL_BITS, seed=np.random.default_rng(child))
            blocks.append(sobol.random_base2(int(np.log2(n // 2))) + 2.0 ** -(uq.SOBOL_BITS + 1))
        expected = np.concatenate(blocks)
    else:
        expected = (np.random.default_rng(7).integers(0, 2 ** 52, size=(n, 3)) + 0.5) * 2.0 ** -52
    np.testing.assert_array_equal(u, expected)
    d = uq.distribution("cma", "truncated_normal", mean=-2.0, std=0.3, low=-3.0, high=-1.0)
    from scipy.stats import truncnorm
    np.testing.assert_array_equal(uq.transform(d, u[:, 0]),
                                  np.clip(truncnorm.ppf(u[:, 0], (-3.0 + 2.0) / 0.3, (-1.0 + 2.0) / 0.3, loc=-2.0, scale=0.3),
                                          -3.0, -1.0))
