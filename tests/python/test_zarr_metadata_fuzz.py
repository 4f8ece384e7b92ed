"""A property test over damaged Zarr metadata, in place of a libFuzzer target: the metadata
of a store (the group's zarr.json with dipte's attributes, each array's zarr.json) is parsed
by the zarr package and dipte.distributed in Python, which libFuzzer does not reach. Random
and structured mutations of a real store's metadata (seeded: the same cases every run) must
each give the store's chart back unchanged or a dipte.InputError naming the store, on load and
on resume: never another exception, a wrong chart or a traceback from the command."""
from __future__ import annotations

import json
import random
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import _core, cli

zarr = pytest.importorskip("zarr")

AXES = ("sweep.axes=[{name='cma',start=-8.0,stop=-1.0,num=3,scale='linear'},"
        "{name='damping_sum',start=-20.0,stop=-1.0,num=4,scale='linear'}]")
FIELDS = ("phi", "rotation_number", "hill_class", "lyapunov")
# Values a mutation puts in place of a JSON value: every type, and the edge numbers.
ODD_VALUES = [None, True, False, 0, -1, 2 ** 63, 1e308, -0.0, "", "x", "nan", [], [1, 2], {}, {"a": 1},
              [[[[[[]]]]]], "\u0000", 3.5]


def _store(tmp_path: Path):
    from dipte import distributed
    path = tmp_path / "c.zarr"
    distributed.chart(_core.Config().override(AXES), zarr=path, chunk=4)  # 3 chunks of one row
    return path, distributed.load_zarr(path)


def _paths(node, prefix=()):
    """Every (path of keys, value) in a JSON document, the document itself first."""
    yield prefix, node
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        yield from _paths(v, prefix + (k,))


def _set(doc, path, value):
    if not path:
        return value
    node = doc
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    return doc


def _mutations(text: bytes, rng: random.Random, count: int):
    """`count` damaged versions of a metadata file: byte flips, truncations, insertions, and
    JSON edits (a value replaced by one of ODD_VALUES, a key removed, a key renamed)."""
    doc = json.loads(text)
    paths = [p for p, _ in _paths(doc)]
    for i in range(count):
        kind = i % 6
        if kind == 0:
            data = bytearray(text)
            for _ in range(rng.randint(1, 4)):
                data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
            yield bytes(data)
        elif kind == 1:
            yield text[: rng.randrange(len(text))]
        elif kind == 2:
            at = rng.randrange(len(text))
            yield text[:at] + bytes(rng.randrange(256) for _ in range(rng.randint(1, 8))) + text[at:]
        elif kind == 3:
            yield json.dumps(_set(json.loads(text), rng.choice(paths), rng.choice(ODD_VALUES))).encode()
        else:
            edited = json.loads(text)
            parents = [p for p, v in _paths(edited) if isinstance(v, dict) and v]
            parent = rng.choice(parents)
            node = edited
            for k in parent:
                node = node[k]
            key = rng.choice(sorted(node))
            value = node.pop(key)
            if kind == 5:
                node[key + "_"] = value
            yield json.dumps(edited).encode()


def _same(a, b) -> bool:
    return all(np.array_equal(getattr(a, k), getattr(b, k), equal_nan=True) for k in FIELDS)


# (chunk_done is read on resume only, where a damaged one means every chunk is checked.)
@pytest.mark.parametrize("member", ["zarr.json", "phi/zarr.json", "chunk_crc32/zarr.json", "axis_cma/zarr.json"])
def test_damaged_metadata_is_refused_cleanly_or_harmless_on_load(tmp_path, member):
    from dipte import distributed
    path, reference = _store(tmp_path)
    file = path / member
    good = file.read_bytes()
    rng = random.Random(f"dipte zarr metadata {member}")
    refused = 0
    for n, text in enumerate(_mutations(good, rng, 60)):
        file.write_bytes(text)
        try:
            chart = distributed.load_zarr(path)
        except dipte.InputError as exc:
            assert "c.zarr" in str(exc), (n, text, str(exc))
            refused += 1
        except Exception as exc:  # noqa: BLE001 (the finding this test is for)
            pytest.fail(f"mutation {n} of {member} ({text[:200]!r}): {type(exc).__name__}: {exc}")
        else:
            assert _same(chart, reference), f"mutation {n} of {member} gave another chart: {text[:200]!r}"
    file.write_bytes(good)
    assert refused > 0, "the mutations reach the checks"
    assert _same(distributed.load_zarr(path), reference)


def test_damaged_group_metadata_on_resume_is_one_line_or_a_resumed_run(tmp_path, capsys):
    # The same command again over a store whose group metadata is damaged: exit 1 with one line
    # naming the store, or (a harmless change) a run that gives the same chart.
    from dipte import distributed
    path, reference = _store(tmp_path)
    file = path / "zarr.json"
    good = file.read_bytes()
    rng = random.Random("dipte zarr resume")
    for n, text in enumerate(_mutations(good, rng, 12)):
        file.write_bytes(text)
        code = cli.main(["sweep", "--set", AXES, "--zarr", str(path), "--chunk", "4", "--quiet"])
        err = capsys.readouterr().err
        assert "Traceback" not in err, (n, err)
        if code == 1:
            assert err.count("\n") == 1 and "c.zarr" in err, (n, text, err)
        else:
            assert code == 0, (n, err)
            assert _same(distributed.load_zarr(path), reference), n
        file.write_bytes(good)
