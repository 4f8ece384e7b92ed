"""Charts and probability runs in chunks (docs/distributed.md): here, on a LocalCluster, and on
`dask scheduler` / `dask worker` processes (loopback only), bit for bit the one-call run; Zarr
stores read back with dipte and with zarr; a killed worker and an interrupted run.

Bit for bit is the reference throughout: the chunked run is the same engine on the same points
with the same step grids, so any difference, even in the last bit, is a bug (a chunk's grid
designed from its own points instead of the whole run's groups)."""
from __future__ import annotations

import itertools
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import distributed as distributed_mod  # the dask extra is in the test environment: missing, the run fails
import numpy as np
import pytest
import zarr

from dipte import _core, cli, distributed
from dipte.chart import FIELDS

# An orbit axis: every apogee is its own group (its own basis and grid), and C_ma sets the
# weights whose maximum designs each group's grid: chunks that split a group must be given the
# group's bound to match.
# (The engine's linear_axis: the values of the configuration's [[sweep.axes]] to the bit.)
AXES = [(a.name, np.array(a.values)) for a in (_core.linear_axis("apogee_km", 300.0, 900.0, 6),
                                               _core.linear_axis("cma", -10.0, 0.0, 40))]
CHART_SET = ('sweep.axes=[{name="apogee_km",start=300,stop=900,num=6},'
             '{name="cma",start=-10,stop=0,num=40}]')
UQ_SETS = ["uq.samples=64", "uq.scramblings=2", "uq.indices=false",
           'uq.inputs=[{name="cma",distribution="uniform",low=-8.0,high=-1.0},'
           '{name="apogee_km",distribution="uniform",low=400.0,high=800.0}]']


def _config(*sets):
    config = _core.Config()
    for s in sets:
        config = config.override(s)
    return config


def _one_call_chart():
    spec = _core.chart_spec(_core.Config())
    spec.axes = [_core.SweepAxis(n, list(v)) for n, v in AXES]
    return _core.sweep_dipte(spec)


def _assert_same(reference, chart):
    for k in FIELDS:
        got = getattr(chart, k) if hasattr(chart, k) else chart[k]
        np.testing.assert_array_equal(np.asarray(got), np.asarray(reference[k]), err_msg=k)  # NaN == NaN here


def test_chunks_respect_groups():
    shape = (6, 40)
    assert distributed.chunk_shape(shape, 7) == (1, 7)
    assert distributed.chunk_shape(shape, 100) == (2, 40)
    assert distributed.chunk_shape(shape, 10**9) == shape
    with pytest.raises(_core.InputError, match="integer >= 1"):
        distributed.chunk_shape(shape, 0)


@pytest.mark.parametrize("chunk", [7, 100, 10**6])
def test_chunked_chart_is_the_one_call_chart(chunk):
    reference = _one_call_chart()
    chart = distributed.chart(_core.Config(), axes=AXES, chunk=chunk)
    _assert_same(reference, chart)
    assert chart.steps_per_period == reference["steps_per_period"]


def test_a_chunk_alone_would_differ():
    """Why the bounds are merged: the chunk of small |C_ma| evaluated on its own designs a
    coarser grid and gives other bits (the check above could otherwise not fail)."""
    reference = _one_call_chart()
    spec = _core.chart_spec(_core.Config())
    spec.axes = [_core.SweepAxis("apogee_km", list(AXES[0][1])), _core.SweepAxis("cma", list(AXES[1][1][-5:]))]
    alone = _core.sweep_dipte(spec)
    assert not np.array_equal(alone["phi"], reference["phi"][:, -5:])


def test_grid_bounds_checked():
    spec = _core.chart_spec(_core.Config())
    spec.axes = [_core.SweepAxis("cma", [-5.0])]
    o = spec.options
    spec.options = distributed._options(o, 1, [((), np.zeros(10))])
    with pytest.raises(_core.InputError, match="grid_bounds gives 0 for weight"):
        _core.sweep_dipte(spec)
    spec.axes = [_core.SweepAxis("apogee_km", [500.0])]
    spec.options = distributed._options(o, 1, [((600.0,), np.ones(10))])
    with pytest.raises(_core.InputError, match="no bound for the group"):
        _core.sweep_dipte(spec)


def test_a_roll_yaw_chart_in_chunks_is_refused_before_anything_is_written(tmp_path):
    """sweep.roll_yaw = true in chunks (Zarr, a cluster): a clear error before any cell or file,
    not a store without the roll-yaw verdict that was asked for."""
    config = _core.Config().override("sweep.roll_yaw=true")
    path = tmp_path / "chart.zarr"
    with pytest.raises(_core.InputError, match=r"sweep.roll_yaw = true: a chart in chunks .* does not carry "
                                               r"the roll-yaw fields yet"):
        distributed.chart(config, axes=AXES, chunk=40, zarr=path)
    assert not path.exists()
    r = _cli("sweep", "--set", "sweep.roll_yaw=true", "--zarr", str(path), "--quiet", cwd=tmp_path)
    assert r.returncode != 0 and "does not carry the roll-yaw fields yet" in r.stderr, r.stderr
    assert not path.exists()


def test_zarr_chart_read_back_and_resumed(tmp_path):
    reference = _one_call_chart()
    path = tmp_path / "chart.zarr"

    class Stop(Exception):
        pass

    def stop_after_three(index, stats):
        if len(stats.computed) == 3:
            raise Stop()

    with pytest.raises(Stop):
        distributed.chart(_core.Config(), axes=AXES, chunk=40, zarr=path, on_chunk=stop_after_three)
    with pytest.raises(_core.InputError, match="incomplete: 3 chunks not written"):
        distributed.load_zarr(path)
    done = zarr.open_group(str(path), mode="r")["chunk_done"][...]
    assert done.sum() == 3
    resumed = distributed.chart(_core.Config(), axes=AXES, chunk=40, zarr=path)
    # 6 chunks (one apogee each): the 3 written are not computed again.
    assert resumed.stats.chunks == 6 and resumed.stats.resumed == 3 and len(resumed.stats.computed) == 3
    assert not set(resumed.stats.computed) & {tuple(i) for i in np.argwhere(done)}
    _assert_same(reference, distributed.load_zarr(path))
    # A block of the store (what a store larger than memory is read by): the same cells.
    rows, cols = [0, 5, -1], slice(3, 30, 7)
    part = distributed.load_zarr(path, block=(rows, cols))
    _assert_same({k: reference[k][np.ix_(rows, np.arange(40)[cols])] for k in FIELDS}, part)
    np.testing.assert_array_equal(part.axes["apogee_km"], AXES[0][1][rows])
    np.testing.assert_array_equal(part.axes["cma"], AXES[1][1][cols])
    for block, match in (((slice(None),), "one slice or index array per axis"),
                         (([6], slice(None)), "axis 'apogee_km' \\(length 6\\)"),
                         (([0], [0.5]), "axis 'cma' \\(length 40\\)"),
                         ((slice(None), slice(5, 5)), "selects no cell")):
        with pytest.raises(_core.InputError, match=match):
            distributed.load_zarr(path, block=block)
    group = zarr.open_group(str(path), mode="r")  # zarr alone reads it
    _assert_same(reference, {k: group[k][...] for k in FIELDS})
    np.testing.assert_array_equal(group["axis_cma"][...], AXES[1][1])
    # Another run into the same store is refused, not mixed in.
    with pytest.raises(_core.InputError, match="holds another run"):
        distributed.chart(_core.Config(), axes=AXES, chunk=20, zarr=path)


def test_zarr_points_resumed(tmp_path):
    from dipte.uq import from_config, probability_of_stability
    config = _config(*UQ_SETS)
    reference = from_config(config)
    path = tmp_path / "uq.zarr"

    def stop_after_one(index, stats):
        if len(stats.computed) == 1:
            raise KeyboardInterrupt

    engine = distributed.points_engine(config, chunk=30, zarr=path, on_chunk=stop_after_one)
    with pytest.raises(KeyboardInterrupt):
        probability_of_stability(list(config.uq_inputs), model=_core.model_from_config(config),
                                 options=config.uq_options, sweep=_core.sweep_options(config), engine=engine)
    stats = distributed.RunStats()
    resumed = from_config(config, chunk=30, zarr=path, stats=stats)
    n = len(reference.values)
    assert stats.chunks == -(-n // 30) and stats.resumed == 1 and len(stats.computed) == stats.chunks - 1
    _assert_same(reference.results, resumed.results)
    assert resumed.summary["probability"] == reference.summary["probability"]
    stored = distributed.load_points_zarr(path)
    np.testing.assert_array_equal(stored["values"], reference.values)
    _assert_same(reference.results, stored)


def test_a_store_without_rotation_number_is_refused(tmp_path):
    """A store an older dipte wrote (no rotation_number array) is neither read with an
    invented rho nor resumed into: both name the store and the array."""
    import shutil
    path = tmp_path / "chart.zarr"
    distributed.chart(_core.Config(), axes=AXES, chunk=120, zarr=path)
    rho = distributed.load_zarr(path).rotation_number
    assert np.unique(rho).size > 10 and np.all(np.isfinite(rho))  # a real field, read back
    shutil.rmtree(path / "rotation_number")
    with pytest.raises(_core.InputError, match=r"chart.zarr' has no array 'rotation_number' \(written before dipte "
                                               r"recorded the rotation number"):
        distributed.load_zarr(path)
    with pytest.raises(_core.InputError, match=r"has no array 'rotation_number' .*: remove it or choose another path"):
        distributed.chart(_core.Config(), axes=AXES, chunk=120, zarr=path)


def test_local_cluster_two_workers():
    from dipte.uq import from_config
    reference = _one_call_chart()
    config = _config(*UQ_SETS)
    uq_reference = from_config(config)
    with distributed_mod.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                      dashboard_address=":0") as cluster, distributed_mod.Client(cluster) as client:
        chart = distributed.chart(_core.Config(), axes=AXES, chunk=17, client=client)
        _assert_same(reference, chart)
        assert chart.threads == 2
        result = from_config(config, chunk=10, client=client)
        _assert_same(uq_reference.results, result.results)
        assert result.summary["probability"] == uq_reference.summary["probability"]


# --- dask scheduler / dask worker processes -----------------------------------------------------

def _dask(*args, **kw):
    return subprocess.Popen([str(Path(sys.executable).parent / "dask"), *args], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, **kw)


@pytest.fixture
def cluster(tmp_path):
    """A `dask scheduler` and two `dask worker` processes (one thread, no nanny: a killed worker
    stays dead) on 127.0.0.1; yields (address, [worker processes])."""
    yield from _processes(tmp_path, 2)


@pytest.fixture
def one_worker(tmp_path):
    """As cluster, with one worker; yields (address, scheduler process, worker process)."""
    for address, workers, procs in _processes(tmp_path, 1, with_procs=True):
        yield address, procs[0], workers[0]


@pytest.fixture
def no_worker(tmp_path):
    """A `dask scheduler` alone; yields its address."""
    for address, _ in _processes(tmp_path, 0):
        yield address


def _processes(tmp_path, n_workers, with_procs=False):
    info = tmp_path / "scheduler.json"
    procs = [_dask("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", str(info))]
    try:
        deadline = time.monotonic() + 60
        while not info.exists() or not info.read_text().strip():
            assert time.monotonic() < deadline, "the dask scheduler did not start within 60 s"
            assert procs[0].poll() is None, "the dask scheduler exited"
            time.sleep(0.1)
        workers = [_dask("worker", "--scheduler-file", str(info), "--nthreads", "1", "--no-nanny",
                         "--no-dashboard", "--host", "127.0.0.1") for _ in range(n_workers)]
        procs += workers
        import json
        address = json.loads(info.read_text())["address"]
        if n_workers:
            with distributed_mod.Client(address, timeout="60s") as client:
                client.wait_for_workers(n_workers, timeout=60)
        yield (address, workers, procs) if with_procs else (address, workers)
    finally:
        for p in reversed(procs):  # the workers first: without their scheduler they would retry
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "dipte.cli", *args], cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def test_cli_on_dask_processes(cluster, tmp_path):
    address, _ = cluster
    for name, extra in (("local", []), ("cluster", ["--scheduler", address, "--chunk", "25"])):
        r = _cli("sweep", "--set", CHART_SET, "--npz", f"{name}.npz", "--quiet", *extra, cwd=tmp_path)
        assert r.returncode == 0, r.stderr
        r = _cli("uq", *[a for s in UQ_SETS for a in ("--set", s)], "--npz", f"{name}_uq.npz", "--quiet", *extra,
                 cwd=tmp_path)
        assert r.returncode == 0, r.stderr
    for stem in ("", "_uq"):
        with np.load(tmp_path / f"local{stem}.npz") as a, np.load(tmp_path / f"cluster{stem}.npz") as b:
            for k in FIELDS:
                np.testing.assert_array_equal(a[k], b[k], err_msg=f"{stem} {k}")


def test_worker_killed_mid_run(cluster, tmp_path):
    """One worker is killed after the first chunk is stored: Dask reruns its tasks on the other;
    the chart is the one-call chart and every chunk is written exactly once."""
    address, workers = cluster
    reference = _one_call_chart()
    killed = []

    def kill_one(index, stats):
        if not killed:
            workers[1].send_signal(signal.SIGKILL)
            killed.append(index)

    path = tmp_path / "chart.zarr"
    with distributed_mod.Client(address, timeout="60s") as client:
        chart = distributed.chart(_core.Config(), axes=AXES, chunk=10, client=client, zarr=path, on_chunk=kill_one)
    assert workers[1].wait(timeout=10) == -signal.SIGKILL
    assert chart.stats.chunks == 24 and len(chart.stats.computed) == 24
    assert len(set(chart.stats.computed)) == 24  # each stored once
    _assert_same(reference, distributed.load_zarr(path))


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_cli_interrupted_zarr_resumes(tmp_path, capsys, sig, code):
    """SIGINT or SIGTERM during `dipte sweep --zarr`: exit 130 or 143, the store keeps only
    whole chunks, and the same command finishes it without recomputing them. The signal comes
    from the engine's test hook at the interruption check half-way through the whole run's
    checks (counted on a first run into another store), not after a sleep."""
    args = ["sweep", "--set", CHART_SET, "--zarr", "c.zarr", "--chunk", "4", "--set", "sweep.threads=1"]

    def run(folder, n, signum):
        folder.mkdir(exist_ok=True)
        cwd = os.getcwd()
        os.chdir(folder)
        _core._signal_at_check(n, signum)
        try:
            result = cli.main(args)
        finally:
            checks = _core._signal_at_check(0, 0)
            os.chdir(cwd)
        return result, checks, capsys.readouterr().err

    result, total, err = run(tmp_path / "whole", sys.maxsize, sig)  # counting only
    assert result == 0 and total >= 60, err  # a check per chunk at least
    result, _, err = run(tmp_path, total // 2, sig)  # measured: 29 of 60 chunks kept
    assert result == code, err
    assert "chunks are complete in 'c.zarr'; the same command resumes from them" in err
    written = int(zarr.open_group(str(tmp_path / "c.zarr"), mode="r")["chunk_done"][...].sum())
    assert 5 <= written < 60
    r = _cli(*args, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert f"{60 - written} of 60 chunks computed, {written} already in the store" in r.stderr
    _assert_same(_one_call_chart(), distributed.load_zarr(tmp_path / "c.zarr"))


def test_analyze_charts_on_dask_processes(cluster, tmp_path, default_quick_report):
    """`dipte analyze --scheduler`: the report's charts of the configured model on the cluster,
    the same numbers in results.json as the local report (the shared default quick report of
    conftest.py, computed in this process)."""
    import json
    address, _ = cluster
    r = _cli("analyze", "--quick", "--quiet", "-o", "cluster", "--scheduler", address, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    local, remote = (json.loads((folder / "results.json").read_text())["charts"]
                     for folder in (default_quick_report[1], tmp_path / "cluster"))
    # The class shares and the largest error estimate (a last-bit change shows in it), not the times.
    assert local.pop("configured_axes") == remote.pop("configured_axes")
    for chart in local:
        for key, value in local[chart].items():
            if key != "seconds":
                assert remote[chart][key] == value, (chart, key)


# --- clusters that fail cleanly ---------------------------------------------------------------

@pytest.mark.parametrize("address, fragment", [
    ("127.0.0.1", "no scheme; expected tcp://HOST:PORT"),
    ("foo", "no scheme"),
    ("tcp://", "no host name (empty)"),
    ("", "no scheme"),
    ("http://127.0.0.1:8787", "scheme 'http' is not tcp (the dashboard's web address is not the scheduler's)"),
    ("tcp://127.0.0.1:99999", "port '99999' is not an integer in 1..65535"),
    ("tcp://127.0.0.1:0", "port '0' is not an integer"),
    ("tcp://127.0.0.1", "no port"),
    ("tcp://::1:8786", "an IPv6 host needs brackets, tcp://[::1]:8786"),
    ("tcp://host name:8786", "no host name in 'host name'"),
])
def test_malformed_address_is_refused_before_connecting(address, fragment, capsys):
    with pytest.raises(_core.InputError) as info:
        with distributed.connect(address):
            pass
    assert str(info.value) == f"scheduler '{address}': " + distributed.address_problem(address)
    assert fragment in str(info.value)
    from dipte import cli
    with pytest.raises(SystemExit) as exit_info:
        cli.main(["sweep", "--scheduler", address, "--quiet"])
    assert exit_info.value.code == 2  # a usage error
    err = capsys.readouterr().err
    assert f"dipte sweep: error: argument --scheduler: '{address}': " in err and fragment in err, err


def test_well_formed_addresses_pass():
    for address in ("tcp://127.0.0.1:8786", "tcp://[::1]:1", "tcp://scheduler.example:65535"):
        assert distributed.check_address(address) == address
    with pytest.raises(_core.InputError, match=r"timeout_s = 0: expected a finite number of seconds > 0"):
        with distributed.connect("tcp://127.0.0.1:8786", timeout_s=0):
            pass


class _Server:
    """A TCP server on 127.0.0.1 that is no Dask scheduler: "http" answers like an HTTP server
    (nothing until it has read a request, then a 400), "garbage" sends bytes at once, "close"
    hangs up at once."""

    def __init__(self, mode):
        import socket
        import threading
        self.mode, self.sock = mode, socket.create_server(("127.0.0.1", 0))
        self.address = f"tcp://127.0.0.1:{self.sock.getsockname()[1]}"
        self.thread = threading.Thread(target=self._serve, daemon=True)
        self.thread.start()

    def _serve(self):
        while True:
            try:
                conn, _ = self.sock.accept()
            except OSError:  # closed
                return
            with conn:
                try:
                    if self.mode == "garbage":
                        conn.sendall(b"\xffgarbage, not Dask's protocol\r\n" * 4)
                    if self.mode != "close":
                        if conn.recv(65536) and self.mode == "http":
                            conn.sendall(b"HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n")
                except OSError:
                    pass

    def close(self):
        self.sock.close()
        self.thread.join(timeout=10)


@pytest.mark.parametrize("mode, fragment", [
    ("http", "no Dask handshake within 2 s (something accepts connections there but does not speak Dask's protocol"),
    ("garbage", "the answer is not Dask's protocol (it starts with b'\\xffgarbage'): not a Dask scheduler"),
    ("close", "closed the connection without Dask's handshake"),
])
def test_a_server_that_is_no_scheduler(mode, fragment, capsys):
    server = _Server(mode)
    try:
        with pytest.raises(distributed.ClusterError) as info:
            with distributed.connect(server.address, timeout_s=2):
                pass
        assert str(info.value).startswith(f"scheduler {server.address}: ") and fragment in str(info.value)
        from dipte import cli
        code = cli.main(["sweep", "--set", CHART_SET, "--scheduler", server.address, "--scheduler-timeout", "2",
                         "--quiet"])
        err = capsys.readouterr().err
        assert code == 1 and err.count("\n") == 1 and fragment in err and "Traceback" not in err, err
    finally:
        server.close()


def test_refused_connection_is_bounded():
    import socket
    with socket.create_server(("127.0.0.1", 0)) as s:  # a port that was free a moment ago, now closed
        port = s.getsockname()[1]
    with pytest.raises(distributed.ClusterError, match=r"connection refused for 0.5 s \(no Dask scheduler listens"):
        with distributed.connect(f"tcp://127.0.0.1:{port}", timeout_s=0.5):
            pass


def test_cli_scheduler_without_workers(no_worker, tmp_path):
    """A scheduler with no worker: exit 1 after --scheduler-timeout, one line, no traceback, no
    log flood (the whole stderr of the process is the error), nothing written."""
    run = tmp_path / "run"
    run.mkdir()
    r = _cli("sweep", "--set", CHART_SET, "--npz", "c.npz", "--scheduler", no_worker, "--scheduler-timeout", "2",
             cwd=run)
    assert r.returncode == 1, r.stderr
    assert r.stderr == f"dipte sweep: error: scheduler {no_worker}: no Dask worker for 2 s (start workers with " \
                       "`dask worker ADDRESS`)\n"
    assert list(run.iterdir()) == []


def _kill_after_first_chunk(proc):
    killed = []

    def on_chunk(index, stats):
        if not killed:
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)
            killed.append(index)
    return on_chunk, killed


def test_only_worker_killed_mid_run(one_worker, tmp_path, capfd):
    """The only worker killed after the first stored chunk: no worker left, a ClusterError after
    timeout_s (not a hang); the store keeps the chunk, and the same run resumes from it."""
    address, _, worker = one_worker
    on_chunk, killed = _kill_after_first_chunk(worker)
    path = tmp_path / "chart.zarr"
    with pytest.raises(distributed.ClusterError, match=r"no Dask worker left for 2 s with \d+ tasks outstanding"):
        with distributed.connect(address, timeout_s=2, quiet=True) as client:
            distributed.chart(_core.Config(), axes=AXES, chunk=10, client=client, zarr=path, on_chunk=on_chunk)
    assert len(killed) == 1
    assert zarr.open_group(str(path), mode="r")["chunk_done"][...].sum() >= 1
    assert "Traceback" not in capfd.readouterr().err
    resumed = distributed.chart(_core.Config(), axes=AXES, chunk=10, zarr=path)  # here, from the store
    assert resumed.stats.resumed >= 1
    _assert_same(_one_call_chart(), distributed.load_zarr(path))


def test_a_result_lost_after_its_task_finished_is_bounded(monkeypatch):
    """A task seen finished whose worker is killed before its result is fetched (the race of
    the test above under load, made certain here with stand-ins for Dask's future and client):
    the fetch is bounded and the run ends with the no-worker ClusterError instead of waiting
    for the recomputation for ever."""
    fetches = []

    class Finished:  # `wait` says finished; the data died with its worker
        status = "finished"

        def result(self, timeout=None):
            fetches.append(timeout)
            assert timeout is not None, "an unbounded fetch of a lost result hangs on an empty cluster"
            raise TimeoutError

    class Client:
        status = "running"
        scheduler = type("Scheduler", (), {"address": "tcp://127.0.0.1:1"})

        def nthreads(self, callback_timeout=None):
            return {}  # the only worker is gone

    future = Finished()
    monkeypatch.setattr(distributed_mod, "wait", lambda futures, timeout, return_when: ({future}, set()))
    with pytest.raises(distributed.ClusterError, match=r"no Dask worker left for 0.05 s with 1 tasks outstanding"):
        # (at most 1000 results: code that yields the lost one again and again fails, not hangs)
        list(itertools.islice(distributed._completed(Client(), {future: 0}, 0.05), 1000))
    assert fetches and all(t == 0.05 for t in fetches)


def test_scheduler_killed_mid_run(one_worker, capfd):
    """The scheduler killed after the first finished chunk of a probability run: a ClusterError
    naming it, not distributed's FutureCancelledError."""
    from dipte.uq import from_config
    address, scheduler, _ = one_worker
    killed = []

    def progress(done, total):  # the progress callback, after each finished chunk
        if done and not killed:
            os.kill(scheduler.pid, signal.SIGKILL)
            scheduler.wait(timeout=10)
            killed.append(done)

    config = _config(*UQ_SETS)
    with pytest.raises(distributed.ClusterError, match=rf"scheduler {address}: the Dask scheduler stopped answering"):
        with distributed.connect(address, timeout_s=2, quiet=True) as client:
            from_config(config, chunk=8, client=client, progress=progress)
    assert len(killed) == 1
    assert "Traceback" not in capfd.readouterr().err
