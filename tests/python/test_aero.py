"""Geometry-based free-molecular aerodynamics through the Python API and `dipte aero`
(docs/aero.md): closed forms and an independent NumPy panel sum, files and errors."""
from __future__ import annotations

import json
import math
import struct
from pathlib import Path

import numpy as np
import pytest
from scipy.special import erf

import dipte
from dipte import aero, cli
from dipte._core import aero as core_aero

EXAMPLE = Path(__file__).resolve().parents[2] / "data" / "vehicle_3u_rear_panels.toml"
K_B, N_A = 1.380649e-23, 6.02214076e23


def numpy_sentman_moment(centroids, normals, areas, com, alpha, s, tau, S, l):
    """C_D and C_m by the textbook per-panel closed forms in the angle theta between the wind
    and the inward normal (Schaaf and Chambre with full accommodation, re-emission at
    sqrt(T_r / T) = tau), every panel exposed (no shadowing)."""
    u = np.array([np.cos(alpha), 0.0, np.sin(alpha)])
    wind = -u
    cos_t = normals @ u                      # gamma = cos theta
    tang = wind - np.outer(normals @ wind, np.ones(3)) * normals
    sin_t = np.linalg.norm(tang, axis=1)
    t_hat = np.divide(tang, sin_t[:, None], out=np.zeros_like(tang), where=sin_t[:, None] > 0)
    sg = s * cos_t
    g = np.exp(-sg**2) + np.sqrt(np.pi) * sg * (1 + erf(sg))
    cp = (sg / np.sqrt(np.pi) * np.exp(-sg**2) + (0.5 + sg**2) * (1 + erf(sg))) / s**2 + 0.5 * tau * g / s**2
    ct = sin_t / (s * np.sqrt(np.pi)) * g
    f = (areas / S)[:, None] * (-cp[:, None] * normals + ct[:, None] * t_hat)
    r = centroids - com
    m = np.cross(r, f)[:, 1].sum() / l
    return -f.sum(axis=0) @ u, m


@pytest.fixture(scope="module")
def example():
    return aero.load_vehicle(EXAMPLE)


def test_example_vehicle_database(example):
    db = aero.aero_database(example, threads=2)
    assert db.alpha_deg.size == 361 and db.alpha_deg[0] == -180 and db.alpha_deg[-1] == 180
    zero = np.flatnonzero(db.alpha_deg == 0)[0]
    # Symmetric under z -> -z: C_m(0) = 0 and C_m odd, to the rounding of O(10) sums.
    assert abs(db.moment[zero]) < 1e-13
    np.testing.assert_allclose(db.moment, -db.moment[::-1], rtol=0, atol=1e-12)
    np.testing.assert_allclose(db.drag, db.drag[::-1], rtol=0, atol=1e-12)
    stable = [t for t in db.trims if t["stable"]]
    assert len(stable) == 1 and stable[0]["alpha_deg"] == 0
    assert db.cma < 0 and db.cmq < 0 and db.cmadot == 0
    # The pitch model's vehicle from the mass model: 3.6 kg box and four 0.1 kg panels.
    v = example.pitch_vehicle()
    assert v.reference_area == 0.01 and v.reference_length == 0.1
    assert db.inputs["mass_kg"] == pytest.approx(4.0, abs=1e-15)
    assert db.inputs["speed_ratio"] == pytest.approx(7700 / math.sqrt(2 * K_B * N_A * 1000 / 0.016), rel=1e-14)


def test_against_numpy_panel_sum(example):
    """The engine without shadowing against the NumPy closed forms, at several angles."""
    flow = dict(speed=7700.0, temperature=800.0, molar_mass=0.016)
    db = aero.aero_database(example, np.linspace(-170, 170, 35), flow=flow, ray_cast_shadows=False)
    centroids, normals, areas = (np.asarray(x) for x in example.mesh.panels())
    s = 7700 / math.sqrt(2 * K_B * N_A * 800 / 0.016)
    tau = math.sqrt(300 / 800)  # alpha_E = 1: re-emission at the wall temperature
    for k, a in enumerate(np.radians(db.alpha_deg)):
        cd, cm = numpy_sentman_moment(centroids, normals, areas, example.center_of_mass, a, s, tau, 0.01, 0.1)
        # Two double-precision sums of the same closed forms over 4032 panels.
        assert db.drag[k] == pytest.approx(cd, rel=1e-12)
        assert db.moment[k] == pytest.approx(cm, rel=1e-11, abs=1e-12)


def test_flat_plate_from_arrays_matches_bird():
    """A unit plate built from arrays (both sides) against Bird's flat-plate closed form."""
    v = np.array([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]], dtype=float)
    t = np.array([[0, 1, 2], [0, 2, 3], [0, 2, 1], [0, 3, 2]])
    mesh = core_aero.TriangleMesh(v, t, "plate")
    vehicle = aero.AeroVehicle(mesh=mesh, mass=None, center_of_mass=np.zeros(3), reference_area=1.0,
                               reference_length=1.0)
    s = 2.0
    speed = s * math.sqrt(2 * K_B * N_A * 1000 / 0.016)
    db = aero.aero_database(vehicle, [-60, 0, 15, 45, 90],
                            flow=dict(speed=speed), surface=dict(wall_temperature=500.0))
    tau = math.sqrt(0.5)
    a = np.radians(db.alpha_deg)
    sa, ca = np.sin(a), np.cos(a)
    cd = 2 * np.exp(-s**2 * sa**2) / (np.sqrt(np.pi) * s) + sa * (1 + 2 * s**2) * erf(s * sa) / s**2 \
        + np.sqrt(np.pi) * sa**2 * tau / s
    cl = ca * erf(s * sa) / s**2 + np.sqrt(np.pi) * sa * ca * tau / s
    np.testing.assert_allclose(db.drag, cd, rtol=1e-13)
    np.testing.assert_allclose(db.lift, cl, rtol=1e-13, atol=1e-15)


def _binary_stl(triangles) -> bytes:
    out = bytearray(b"\0" * 80) + struct.pack("<I", len(triangles))
    for tri in triangles:
        out += struct.pack("<12fH", 0, 0, 0, *np.ravel(tri), 0)
    return bytes(out)


def _cube_triangles():
    mesh = core_aero.box_mesh(core_aero.Box(size=np.array([0.3, 0.1, 0.1])))
    return np.asarray(mesh.vertices)[np.asarray(mesh.triangles)]


def test_mesh_files_and_their_errors(tmp_path):
    good = tmp_path / "cube.stl"
    good.write_bytes(_binary_stl(_cube_triangles()))
    vehicle = aero.mesh_vehicle(good, mass=2.0)
    assert len(vehicle.mesh) == 12
    # Uniform solid: J = m (a^2 + c^2) / 12 with the box's float-rounded edges.
    assert vehicle.pitch_vehicle().inertia == pytest.approx(2 * (0.3**2 + 0.1**2) / 12, rel=1e-6)

    truncated = tmp_path / "t.stl"
    truncated.write_bytes(good.read_bytes()[:-10])
    with pytest.raises(dipte.InputError, match=r"declares 12 triangles.*\(truncated\)"):
        aero.mesh_vehicle(truncated)
    nan = tmp_path / "nan.obj"
    nan.write_text("v 0 0 0\nv 1 0 0\nv 0 NaN 0\nf 1 2 3\n")
    with pytest.raises(dipte.InputError, match=r"nan.obj', line 3: vertex .* is not finite"):
        aero.mesh_vehicle(nan)
    degenerate = tmp_path / "d.obj"
    degenerate.write_text("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")
    with pytest.raises(dipte.InputError, match="triangle 1 .* is degenerate"):
        aero.mesh_vehicle(degenerate)
    empty = tmp_path / "e.stl"
    empty.write_bytes(b"")
    with pytest.raises(dipte.InputError, match="is empty"):
        aero.mesh_vehicle(empty)
    open_mesh = tmp_path / "open.obj"
    open_mesh.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(dipte.InputError, match="not a closed surface wound consistently: 3 open edges"):
        aero.mesh_vehicle(open_mesh, mass=1.0)


def test_database_files_round_trip(example, tmp_path):
    db = aero.aero_database(example, np.arange(-180.0, 181.0, 10.0))
    npz, csv_path = db.save_npz(tmp_path / "a.npz"), db.save_csv(tmp_path / "a.csv")
    back = aero.AeroDatabase.load_npz(npz)
    np.testing.assert_array_equal(back.moment, db.moment)
    np.testing.assert_array_equal(back.force, db.force)
    assert back.trims == db.trims and back.inputs == db.inputs
    assert "vehicle_toml" in back.inputs and back.inputs["gas_surface_model"] == "sentman"
    lines = csv_path.read_text().splitlines()
    data = [line for line in lines if not line.startswith("#")]
    assert data[0].startswith("alpha_deg,C_D,C_L,C_m,C_ma_per_rad,C_mq")
    assert len(data) == 1 + 37
    assert float(data[19].split(",")[3]) == db.moment[18]
    cells = np.genfromtxt(csv_path, delimiter=",", names=True)  # as it is: the header row first
    np.testing.assert_array_equal(cells["C_m"], db.moment)
    assert not list(tmp_path.glob(".*"))  # no temporary files left


def test_cli_aero(tmp_path, capsys):
    npz, png = tmp_path / "db.npz", tmp_path / "cm.png"
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--alpha-step-deg", "5", "--json", "--quiet", "--npz", str(npz),
                     "--plot", str(png), "--plot-pressure", str(tmp_path / "cp.png")]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["angles"]["value"] == 73 and out["cma"]["value"] < 0
    assert any(t["stable"] and t["alpha"] == {"value": 0, "unit": "deg"} for t in out["trims"])
    assert npz.exists() and png.stat().st_size > 10000 and (tmp_path / "cp.png").exists()
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--alpha-step-deg", "0.3", "--json", "--quiet"]) == 0  # 0.3 is no binary fraction
    assert json.loads(capsys.readouterr().out)["angles"]["value"] == 1201
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--alpha-step-deg", "10", "--model", "specular"]) == 0
    text = capsys.readouterr().out
    assert "surface specular" in text and "stable" in text


def test_cli_aero_errors(tmp_path, capsys):
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--scale", "0.001"]) == 1
    assert "only for a mesh file" in capsys.readouterr().err
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--alpha-step-deg", "7"]) == 1
    assert "divides 360" in capsys.readouterr().err
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--alpha-step-deg", "0"]) == 1
    assert "divides 360" in capsys.readouterr().err
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--reference-area-m2", "0", "--quiet"]) == 1  # refused, not ignored
    capsys.readouterr()
    assert cli.main(["aero", "--vehicle", str(tmp_path / "v.ply")]) == 1
    assert "expected a vehicle file" in capsys.readouterr().err
    bad = tmp_path / "bad.stl"
    bad.write_bytes(_binary_stl(_cube_triangles())[:-1])
    assert cli.main(["aero", "--vehicle", str(bad), "--quiet"]) == 1
    assert "truncated" in capsys.readouterr().err
    assert cli.main(["aero", "--vehicle", str(EXAMPLE), "--energy-accommodation", "1.5", "--quiet"]) == 1
    assert "energy accommodation alpha_E must be in [0, 1], got 1.5" in capsys.readouterr().err
    assert not (tmp_path / "db.npz").exists()
