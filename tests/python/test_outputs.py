"""Outputs and stores that cannot lie (docs/charts.md, "Output files"): only regular files are
replaced, two outputs of one command never name one file, every write error names the path,
a file-size limit is an error and not a kill, .npz readers check sizes, headers and values,
Zarr stores are checked chunk by chunk against their checksums, and what a killed run left
is cleaned by the next. Each case: a dipte error naming the path (exit 1, 2 for usage),
nothing written, nothing left behind, the earlier good output untouched."""
from __future__ import annotations

import errno
import io
import json
import os
import resource
import shutil
import stat
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import _core, _files, cli

AXES = ("sweep.axes=[{name='cma',start=-2.0,stop=-1.0,num=4,scale='linear'},"
        "{name='damping_sum',start=-2.0,stop=-1.0,num=6,scale='linear'}]")
SWEEP = ["sweep", "--set", AXES, "--quiet"]


def _dipte_sweep():
    exe = shutil.which("dipte_sweep", path=str(Path(sys.executable).parent))
    assert exe, "dipte_sweep is installed beside the interpreter"
    return exe


def _run_cli(args, cwd, capsys):
    old = os.getcwd()
    os.chdir(cwd)
    try:
        code = cli.main(args)
    finally:
        os.chdir(old)
    return code, capsys.readouterr().err


def _listing(folder: Path) -> list:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


# ---- 2. only regular files are replaced --------------------------------------------------------

def _specials(tmp_path: Path) -> list:
    """A FIFO, a socket, a folder and (as root) a character device of our own: never /dev/null
    itself, so that a regression cannot replace the system's device."""
    import socket
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    sock = tmp_path / "sock"
    s = socket.socket(socket.AF_UNIX)
    s.bind(str(sock))
    s.close()
    folder = tmp_path / "folder"
    folder.mkdir()
    out = [(fifo, "a FIFO (named pipe)"), (sock, "a socket"), (folder, "a directory")]
    if os.geteuid() == 0:
        null = tmp_path / "mynull"
        os.mknod(null, stat.S_IFCHR | 0o666, os.makedev(1, 3))
        out.append((null, "a character device"))
    return out


def _kinds(paths) -> list:
    return [stat.S_IFMT(os.stat(p).st_mode) for p in paths]


def test_non_regular_outputs_are_refused_by_both_layers(tmp_path, capsys):
    specials = _specials(tmp_path)
    link = tmp_path / "link"
    link.symlink_to(specials[0][0])  # a symbolic link to the FIFO, as /dev/stdout is one to a device
    specials.append((link, "a FIFO (named pipe)"))
    before = _kinds(p for p, _ in specials)
    for path, kind in specials:
        for option in ("--csv", "--npz"):
            code, err = _run_cli([*SWEEP, option, str(path)], tmp_path, capsys)
            assert code == 1, err
            assert f"'{path}' is {kind}, not a regular file" in err, err
            run = subprocess.run([_dipte_sweep(), "--set", AXES, option, str(path), "--quiet"], cwd=tmp_path,
                                 capture_output=True, text=True, timeout=60)
            assert run.returncode == 1, run.stderr
            assert f"'{path}' is {kind}, not a regular file" in run.stderr, run.stderr
    assert _kinds(p for p, _ in specials) == before  # nothing replaced
    assert link.is_symlink()
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(p.name for p, _ in specials)


def test_atomic_target_refuses_a_device_that_appears_during_the_write(tmp_path):
    target = tmp_path / "out.bin"
    with pytest.raises(dipte.InputError, match="out.bin' is a FIFO"):
        with _files.atomic_target(target) as tmp:
            tmp.write_bytes(b"data")
            os.mkfifo(target)
    assert _listing(tmp_path) == ["out.bin"] and stat.S_ISFIFO(os.stat(target).st_mode)


# ---- 3. two outputs of one command are never one file --------------------------------------------

def test_sweep_outputs_naming_one_file_are_a_usage_error(tmp_path, capsys):
    (tmp_path / "keep.csv").write_text("earlier\n")
    os.link(tmp_path / "keep.csv", tmp_path / "hard.npz")
    (tmp_path / "sym.npz").symlink_to("keep.csv")
    cases = [
        (["--csv", "./a.csv", "--npz", "a.csv"], "--csv './a.csv' and --npz 'a.csv'"),
        (["--csv", str(tmp_path / "a.csv"), "--npz", "a.csv"], "and --npz 'a.csv' are the same file"),
        (["--csv", "keep.csv", "--npz", "hard.npz"], "--csv 'keep.csv' and --npz 'hard.npz' are the same file"),
        (["--csv", "keep.csv", "--npz", "sym.npz"], "--csv 'keep.csv' and --npz 'sym.npz' are the same file"),
        (["--npz", "x", "--zarr", "x"], "--npz 'x' and --zarr 'x' are the same file"),
        (["--csv", "p.png", "--plot", "p.png"], "--csv 'p.png' and --plot 'p.png' are the same file"),
        (["--set", "output.csv='o.csv'", "--npz", "o.csv"], "output.csv 'o.csv' and --npz 'o.csv'"),
    ]
    for args, message in cases:
        code, err = _run_cli([*SWEEP, *args], tmp_path, capsys)
        assert code == 2, (args, err)
        assert message in err, err
    for args, _ in cases[:4]:
        run = subprocess.run([_dipte_sweep(), "--set", AXES, *args, "--quiet"], cwd=tmp_path, capture_output=True,
                             text=True, timeout=60)
        assert run.returncode == 2, run.stderr
        assert "are the same file" in run.stderr and args[1] in run.stderr, run.stderr
    assert _listing(tmp_path) == ["hard.npz", "keep.csv", "sym.npz"]
    assert (tmp_path / "keep.csv").read_text() == "earlier\n"


def test_uq_and_aero_outputs_naming_one_file_are_a_usage_error(tmp_path, capsys):
    vehicle = str(Path(__file__).resolve().parents[2] / "data" / "vehicle_3u_rear_panels.toml")
    cases = [
        (["uq", "--npz", "X", "--plot-dir", "X"], "--npz 'X' and --plot-dir 'X' are the same file"),
        (["uq", "--npz", "D/uq_inputs.png", "--plot-dir", "D"],
         "--npz 'D/uq_inputs.png' and --plot-dir (uq_inputs.png) 'D/uq_inputs.png'"),
        (["uq", "--npz", "s.json", "--json-summary", "./s.json"], "--npz 's.json' and --json-summary './s.json'"),
        (["uq", "--zarr", "s.zarr", "--plot-dir", "s.zarr"], "--plot-dir 's.zarr' and --zarr 's.zarr'"),
        (["aero", "--vehicle", vehicle, "--npz", "same.out", "--csv", "same.out"], "--npz 'same.out' and --csv 'same.out'"),
        (["aero", "--vehicle", vehicle, "--plot", "X.png", "--plot-pressure", "./X.png"],
         "--plot 'X.png' and --plot-pressure './X.png'"),
    ]
    for args, message in cases:
        code, err = _run_cli([*args, "--quiet"], tmp_path, capsys)
        assert code == 2, (args, err)
        assert message in err, err
    assert _listing(tmp_path) == []


# ---- 4. a file-size limit is an error naming the file ---------------------------------------------

def _limited(limit_bytes: int):
    def preexec():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return preexec


def test_a_file_size_limit_fails_the_write_and_keeps_the_earlier_output(tmp_path):
    good = tmp_path / "c.csv"
    good.write_text("earlier good output\n")
    commands = [[_dipte_sweep(), "--set", AXES, "--csv", "c.csv", "--quiet"],
                [sys.executable, "-m", "dipte.cli", *SWEEP, "--csv", "c.csv"]]
    for cmd in commands:
        run = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=120,
                             preexec_fn=_limited(2000))
        assert run.returncode == 1, (cmd[0], run.returncode, run.stderr)
        assert "cannot write 'c.csv'" in run.stderr and "File too large" in run.stderr, run.stderr
        assert "Traceback" not in run.stderr
        assert good.read_text() == "earlier good output\n"
        assert _listing(tmp_path) == ["c.csv"], "the temporary file is removed"


# ---- 6. write errors name the path and what failed -------------------------------------------------

def test_write_errors_name_the_path(tmp_path, capsys, monkeypatch):
    (tmp_path / "file.txt").write_text("x")
    (tmp_path / "dangling").symlink_to(tmp_path / "missing")
    cases = [
        (["--csv", "file.txt/c.csv"], "cannot write --csv 'file.txt/c.csv':", "'" + str(tmp_path / "file.txt")
         + "' is not a folder"),
        (["--csv", "dangling/c.csv"], "cannot write --csv 'dangling/c.csv':", "is a symbolic link to a missing target"),
    ]
    for args, head, why in cases:
        code, err = _run_cli([*SWEEP, *args], tmp_path, capsys)
        assert code == 1 and head in err and why in err, err
    # The Python writer names the path and the errno whatever fails: no space, a read-only
    # file system, a file in the way of a folder.
    target = tmp_path / "out" / "a.bin"
    for number in (errno.ENOSPC, errno.EROFS, errno.EFBIG):
        def failing(self, data, number=number):
            raise OSError(number, os.strerror(number))
        monkeypatch.setattr(Path, "write_bytes", failing)
        with pytest.raises(dipte.InputError, match=rf"cannot write '{target}': {os.strerror(number)} "
                                                    rf"\({errno.errorcode[number]}\)"):
            _files.atomic_write_bytes(target, b"data")
        monkeypatch.undo()
    with pytest.raises(dipte.InputError, match=r"cannot create folder '.*dangling/sub' for output .*: '.*dangling' is "
                                               r"a symbolic link to a missing target"):
        _files.atomic_write_bytes(tmp_path / "dangling" / "sub" / "a.bin", b"data")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dangling", "file.txt", "out"]
    assert list((tmp_path / "out").iterdir()) == []


def test_an_interrupted_uq_leaves_no_plot_folder(tmp_path, capsys, monkeypatch):
    import dipte.cli

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt
    monkeypatch.setattr(dipte.cli, "from_config", interrupted)  # the name `dipte uq` calls
    code, err = _run_cli(["uq", "--plot-dir", "plots/sub", "--quiet"], tmp_path, capsys)
    assert code == 130, err
    assert _listing(tmp_path) == []


def test_a_killed_analyze_leaves_partials_the_next_run_removes(tmp_path, capsys, monkeypatch):
    """The staging folder a SIGKILLed run left is removed by the next run into OUTDIR as soon as
    it holds the folder's lock, before it computes (here the computation then fails at once:
    the removal does not wait for a success, and a full report takes tens of seconds)."""
    import dipte.report
    out = tmp_path / "report"
    stale = out / ".dipte-partial-abc123"
    stale.mkdir(parents=True)
    (stale / "report.html").write_text("half")
    (out / "report.html").write_text("earlier good report")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / "keep").write_text("k")
    (out / ".dipte-partial-link").symlink_to(elsewhere)  # not a staging folder: never followed

    def seen(*args, **kwargs):
        raise dipte.InputError("stopped after the clean-up")
    monkeypatch.setattr(dipte.report, "compute", seen)
    code, err = _run_cli(["analyze", "--quick", "--output-dir", str(out), "--quiet"], tmp_path, capsys)
    assert code == 1 and "stopped after the clean-up" in err, err
    assert sorted(p.name for p in out.iterdir()) == [".dipte-partial-link", "report.html"]
    assert (out / "report.html").read_text() == "earlier good report"
    assert (elsewhere / "keep").read_text() == "k"


class _Staged:
    """What analyze reads of render's result before publishing."""

    def __init__(self):
        self.figure_files = {}


def test_analyze_replaces_no_fifo_in_its_folder(tmp_path, capsys, monkeypatch):
    """A report file name taken by a FIFO: nothing is published, the FIFO stays (render is
    replaced by one that stages two files, as the real one does, to keep this fast)."""
    import dipte.report
    out = tmp_path / "report"
    out.mkdir()
    os.mkfifo(out / "results.json")

    def staged(results, staging, inputs_folder=None):
        for name in ("report.html", "results.json"):
            (staging / name).write_text(name)
        return _Staged()
    monkeypatch.setattr(dipte.report, "compute", lambda *a, **k: {})
    monkeypatch.setattr(dipte.report, "render", staged)
    code, err = _run_cli(["analyze", "--quick", "--output-dir", str(out), "--quiet"], tmp_path, capsys)
    assert code == 1 and "results.json' is a FIFO (named pipe), not a regular file" in err, err
    assert sorted(p.name for p in out.iterdir()) == ["results.json"]
    assert stat.S_ISFIFO(os.stat(out / "results.json").st_mode)


# ---- 5. npz readers ---------------------------------------------------------------------------------

def _chart_arrays() -> dict:
    corpus = Path(__file__).resolve().parents[1] / "fuzz" / "corpus" / "npz"
    with np.load(corpus / "chart.npz") as z:
        return {k: z[k] for k in z.files}


def _npz(arrays: dict, compressed: bool = False) -> io.BytesIO:
    buffer = io.BytesIO()
    (np.savez_compressed if compressed else np.savez)(buffer, **arrays)
    buffer.seek(0)
    buffer.name = "bad.npz"
    return buffer


def test_chart_npz_values_are_checked(tmp_path):
    good = _chart_arrays()
    assert dipte.chart.Chart.load_npz(_npz(good)).phi.shape == (3, 2)
    names = [str(n) for n in good["axis_names"]]
    cases = [
        ("hill_class", good["hill_class"] * 0 + 9, "has array 'hill_class' holding 9, expected one of 0, 1, 2, 3"),
        ("hill_class", good["hill_class"] * 0 - 1, "has array 'hill_class' holding -1"),
        ("lyapunov", good["lyapunov"] * 0 + 7, "has array 'lyapunov' holding 7, expected one of 0, 1"),
        ("phi", good["phi"].astype(np.float16), "has array 'phi' of dtype float16, expected kind 'f' of 8 bytes"),
        ("axis_names", np.array(["cmaa", names[1]]), "has array 'axis_names' naming 'cmaa', which is no parameter; "
                                                    "did you mean 'cma'?"),
        ("axis_names", np.array([names[0], names[0]]), f"has array 'axis_names' naming '{names[0]}' twice"),
        (f"axis_{names[0]}", np.array([0.0, np.nan, 1.0]), f"has array 'axis_{names[0]}' holding nan at index 1"),
        ("inputs_json", np.array("[" * 100000 + "]" * 100000), "has array 'inputs_json' whose JSON nests 100000 deep, more than the 32"),
    ]
    for key, value, message in cases:
        arrays = dict(good)
        arrays[key] = value
        if key == "axis_names" and value[0] == "cmaa":
            arrays["axis_cmaa"] = arrays[f"axis_{names[0]}"]
        with pytest.raises(dipte.InputError, match="chart file 'bad.npz' " + _re(message)):
            dipte.chart.Chart.load_npz(_npz(arrays))


def _re(text: str) -> str:
    import re
    return re.escape(text)


def test_npz_bombs_and_lying_headers_are_refused_before_reading():
    good = _chart_arrays()
    bomb = dict(good, padding=np.zeros(80 << 20, dtype=np.uint8))  # 80 MiB of zeros, ~80 KiB deflated
    data = _npz(bomb, compressed=True)
    assert len(data.getvalue()) < 1 << 20
    with pytest.raises(dipte.InputError, match=r"would decompress to \d+ bytes from \d+, more than the \d+ allowed "
                                               r"\(64 MiB \+ 16 x its size"):
        dipte.chart.Chart.load_npz(data)
    # A header that declares 10^12 cells over a member of 48 bytes: refused, nothing allocated.
    member = io.BytesIO()
    np.lib.format.write_array(member, good["phi"])
    raw = member.getvalue().replace(b"'shape': (3, 2)", b"'shape': (1000000, 1000000)")
    raw = raw[:8] + len(raw[10:raw.index(b"\n") + 1]).to_bytes(2, "little") + raw[10:]
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for k, v in good.items():
            if k != "phi":
                buf = io.BytesIO()
                np.lib.format.write_array(buf, v)
                z.writestr(f"{k}.npy", buf.getvalue())
        z.writestr("phi.npy", raw)
    out.seek(0)
    with pytest.raises(dipte.InputError, match=r"has array 'phi' whose header declares shape \(1000000, 1000000\) "
                                               r"of float64 \(8000000000000 bytes\) but holds 48 bytes"):
        dipte.chart.Chart.load_npz(out)


def test_uq_npz_names_and_blocks_are_checked(tmp_path):
    corpus = Path(__file__).resolve().parents[1] / "fuzz" / "corpus" / "npz"
    from dipte import uq
    with np.load(corpus / "uq.npz") as z:
        good = {k: z[k] for k in z.files}
    assert uq.UqResult.load_npz(_npz(good)).values.shape == good["values"].shape
    cases = [("names", np.array(["nope"] + [str(n) for n in good["names"][1:]]),
              "has array 'names' naming 'nope', which is no parameter"),
             ("block", good["block"] * 0 - 3, "has array 'block' holding -3, expected integers >= 0"),
             ("values", good["values"] * np.inf, "has array 'values' holding inf"),
             ("summary_json", np.array('{"a": ' * 50 + "1" + "}" * 50), "has array 'summary_json' whose JSON nests 50 deep")]
    for key, value, message in cases:
        with pytest.raises(dipte.InputError, match="probability run file 'bad.npz' " + _re(message)):
            uq.UqResult.load_npz(_npz(dict(good, **{key: value})))


# ---- 1. Zarr stores are checked against their checksums --------------------------------------------

import zarr  # noqa: E402  (in the test environment: missing, the run fails)

STORE_SET = ("sweep.axes=[{name='cma',start=-8.0,stop=-1.0,num=4,scale='linear'},"
             "{name='damping_sum',start=-20.0,stop=-1.0,num=6,scale='linear'}]")


def _store(tmp_path: Path):
    from dipte import distributed
    config = _core.Config().override(STORE_SET)
    path = tmp_path / "c.zarr"
    distributed.chart(config, zarr=path, chunk=6)  # 4 chunks of one row
    return config, path, distributed.load_zarr(path)


def _chunk_file(path: Path, name: str, index: tuple) -> Path:
    return path / name / "c" / Path(*map(str, index))


def _same(a, b):
    for k in ("phi", "rotation_number", "hill_class", "lyapunov"):
        np.testing.assert_array_equal(getattr(a, k), getattr(b, k), err_msg=k)


def test_a_missing_or_altered_chunk_is_refused_on_load_and_recomputed_on_resume(tmp_path, capsys):
    from dipte import distributed
    config, path, reference = _store(tmp_path)
    for damage in ("delete", "flip"):
        chunk = _chunk_file(path, "phi", (2, 0))
        if damage == "delete":
            chunk.unlink()
        else:
            data = bytearray(chunk.read_bytes())
            data[len(data) // 2] ^= 0x01
            chunk.write_bytes(bytes(data))
        with pytest.raises(dipte.InputError, match=r"c.zarr' is damaged: chunk \(2, 0\): "):
            distributed.load_zarr(path)
        with pytest.raises(dipte.InputError, match=r"chunk \(2, 0\)"):
            distributed.load_zarr(path, block=(slice(2, 3), slice(0, 2)))
        assert distributed.load_zarr(path, block=(slice(0, 2), slice(None))).phi.shape == (2, 6)  # others read
        # The same command again: that chunk recomputed, the others kept; the npz as before.
        code, err = _run_cli(["sweep", "--set", STORE_SET, "--zarr", str(path), "--chunk", "6",
                              "--npz", str(tmp_path / "c.npz")], tmp_path, capsys)
        assert code == 0, err
        assert "1 of 4 chunks computed, 3 already in the store, 1 damaged in the store and recomputed (chunk (2, 0))" \
            in err, err
        _same(reference, distributed.load_zarr(path))
        _same(reference, dipte.chart.Chart.load_npz(tmp_path / "c.npz"))


def test_damaged_store_metadata_is_a_clean_error(tmp_path, capsys):
    from dipte import distributed
    config, path, _ = _store(tmp_path)
    meta = path / "zarr.json"
    good = meta.read_bytes()
    array_meta = path / "phi" / "zarr.json"
    cases = [
        (meta, good[: len(good) // 2], "has metadata that cannot be read"),
        (meta, json.dumps({"zarr_format": 3, "node_type": "group", "attributes": {
            **json.loads(good)["attributes"], "inputs": 5}}).encode(), "has attributes that are missing or malformed"),
        (array_meta, b"{not json", "has array 'phi' whose metadata cannot be read"),
    ]
    for file, text, message in cases:
        saved = file.read_bytes()
        file.write_bytes(text)
        with pytest.raises(dipte.InputError, match=_re(message)):
            distributed.load_zarr(path)
        code, err = _run_cli(["sweep", "--set", STORE_SET, "--zarr", str(path), "--chunk", "6", "--quiet"],
                             tmp_path, capsys)
        assert code == 1, err
        assert message in err, err
        assert err.count("\n") == 1 and "Traceback" not in err, err
        file.write_bytes(saved)
