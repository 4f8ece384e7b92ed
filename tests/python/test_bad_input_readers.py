"""The aerodynamic database's .npz reader (AeroDatabase.load_npz) under bad files: the
decompressed-size limit and the header checks it shares with the chart and probability-run
readers (NpzReader), and its own schema on every array (dtype, shape, allowed values) and on
its JSON members. Each bad file is a dipte.InputError naming the file and the array."""
from __future__ import annotations

import json
import re

import numpy as np
import pytest

import dipte
from dipte import aero
from test_outputs import _npz  # the same in-memory file named bad.npz as the chart reader's tests


def _database(folder) -> dict:
    """The arrays save_npz writes, of a real (small) database: a 3U box every 45 degrees."""
    vehicle = folder / "box.toml"
    vehicle.write_text("[[box]]\nsize_m = [0.34, 0.1, 0.1]\nmass_kg = 3.6\n")
    db = aero.aero_database(aero.load_vehicle(vehicle), np.arange(-180.0, 181.0, 45.0))
    with np.load(db.save_npz(folder / "db.npz")) as z:
        return {k: z[k] for k in z.files}


def _refused(arrays: dict, message: str, compressed: bool = False):
    with pytest.raises(dipte.InputError, match="aerodynamic database file 'bad.npz' " + re.escape(message)):
        aero.AeroDatabase.load_npz(_npz(arrays, compressed))


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    return _database(tmp_path_factory.mktemp("aero"))


def test_a_database_reads_back_unchanged(good):
    db = aero.AeroDatabase.load_npz(_npz(good))
    for k in aero.AeroDatabase.ARRAYS:
        np.testing.assert_array_equal(getattr(db, k), good[k], err_msg=k)
    np.testing.assert_array_equal(db.force, good["force"])
    assert db.trims == json.loads(str(good["trims_json"]))


def test_every_array_has_its_dtype_shape_and_values(good):
    n = good["alpha_deg"].size
    cases = [
        ("alpha_deg", good["alpha_deg"].astype(np.float16), "has array 'alpha_deg' of dtype float16, expected kind 'f' of 8 bytes"),
        ("alpha_deg", good["alpha_deg"].astype(np.int64), "has array 'alpha_deg' of dtype int64"),
        ("alpha_deg", good["alpha_deg"][None, :], "has array 'alpha_deg' of 2 dimensions, expected 1"),
        ("alpha_deg", np.array([], dtype=float), "has an empty array 'alpha_deg'"),
        ("alpha_deg", np.where(np.arange(n) == 2, np.nan, good["alpha_deg"]), "has array 'alpha_deg' holding nan at index 2"),
        ("alpha_deg", good["alpha_deg"][::-1].copy(), "has array 'alpha_deg' not strictly increasing: 135.0 after 180.0 at index 1"),
        ("drag", good["drag"][:-1], f"has array 'drag' of shape ({n - 1},), expected ({n},)"),
        ("drag", good["drag"].astype(np.float32), "has array 'drag' of dtype float32, expected kind 'f' of 8 bytes"),
        ("moment_slope", np.where(np.arange(n) == 1, np.inf, good["moment_slope"]),
         "has array 'moment_slope' holding inf at index 1"),
        ("pitch_damping", good["pitch_damping"].astype(complex), "has array 'pitch_damping' of dtype complex128"),
        ("shadowed", good["shadowed"].astype(float), "has array 'shadowed' of dtype float64, expected kind 'iu'"),
        ("shadowed", np.full(n, -1, dtype=np.int64), "has array 'shadowed' holding -1, expected panel counts >= 0"),
        ("force", good["force"][:, :2], f"has array 'force' of shape ({n}, 2), expected ({n}, 3)"),
        ("moment_vector", np.full((n, 3), np.nan), "has array 'moment_vector' holding nan at index 0"),
        ("trims_json", np.array("[{\"alpha_deg\": 0}]"), "has array 'trims_json' whose trim 0 is {'alpha_deg': 0}"),
        ("trims_json", np.array(json.dumps([{"alpha_deg": float("nan"), "cma": -1.0, "cmq": -2.0, "stable": True}])),
         "has array 'trims_json' whose trim 0 is"),
        ("trims_json", np.array("{}"), "has array 'trims_json' holding a dict, expected a list"),
        ("inputs_json", np.array("[" * 100000 + "]" * 100000), "has array 'inputs_json' whose JSON nests 100000 deep"),
        ("inputs_json", np.array("{\"a\": "), "has array 'inputs_json' that is not JSON"),
    ]
    for key, value, message in cases:
        _refused(dict(good, **{key: value}), message)
    missing = dict(good)
    del missing["lift"]
    _refused(missing, "has no array 'lift'")
    _refused(dict(good, drag=np.array([object()] * n, dtype=object)), "has array 'drag' of Python objects")


def test_a_bomb_is_refused_before_it_is_inflated(good):
    bomb = dict(good, padding=np.zeros(80 << 20, dtype=np.uint8))  # 80 MiB of zeros, ~80 KiB deflated
    data = _npz(bomb, compressed=True)
    assert len(data.getvalue()) < 1 << 20
    with pytest.raises(dipte.InputError, match=r"aerodynamic database file 'bad.npz' would decompress to \d+ bytes"):
        aero.AeroDatabase.load_npz(data)


def test_a_file_on_disk_is_named_by_its_path(tmp_path, good):
    path = tmp_path / "db.npz"
    np.savez(path, **dict(good, shadowed=np.full(good["alpha_deg"].size, -3)))
    with pytest.raises(dipte.InputError, match=re.escape("aerodynamic database file 'db.npz' has array 'shadowed' "
                                                         "holding -3")):
        aero.AeroDatabase.load_npz(path)
