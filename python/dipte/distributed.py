"""Charts and probability runs in chunks (docs/distributed.md): on this machine, or on a Dask
cluster (``client=``, or ``--scheduler ADDRESS``), and written to Zarr chunk by chunk as the
chunks finish, resumable after an interruption.

The work is split into tasks of whole chunks (a block of a chart's cells, a run of a point
list's rows); each task calls the engine (the GIL released, OpenMP inside) on its chunk. A
point's result depends on its step grid, which the engine designs per group of points (those
sharing the re-tabulating parameters' values, e.g. one orbit) from the largest weight over
the group. So a run in chunks first takes every chunk's bounds (weights only, no Floquet
analysis), merges them per group by their maximum (exact, in any order), and gives each chunk
the whole run's bounds: every point then gets the bits of the one-call run, for any chunking
and any number of workers.

A task is described by plain data (the configuration as TOML text, axes as arrays, points as
arrays), so that it pickles to any worker: files named in the configuration must be readable
at the same path on the workers.

Needs the ``dask`` extra (``pip install 'dipte[dask]'``: dask.distributed and zarr) for a
cluster or a Zarr store; a run in chunks on this machine without a store needs neither.
"""
from __future__ import annotations

import contextlib
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ._core import (
    Error, GridBound, InputError, SweepAxis, SweepOptions, chart_spec, check_interrupt, evaluate_points_dipte,
    model_from_config, parse_config, sweep_dipte, sweep_options,
)
from ._export import html_table, number, span
from .chart import CLASS_NAMES, FIELD_DTYPES, FIELDS, OLD_FILE_HINT, Chart, _Progress

#: Default cells (or points) per chunk: 2^18 cells are about 7 MiB of results and, at a few
#: microseconds per cell, a second or more of engine time, against Dask's milliseconds per task.
CHUNK_CELLS = 1 << 18

#: dtype of each result array (the engine's).
DTYPES = FIELD_DTYPES

#: Tasks in flight per worker thread: enough to keep the workers busy while the client writes,
#: few enough that finished results waiting for the client stay a few chunks per worker.
WINDOW_PER_THREAD = 2

_active_client = None  # the client of `connect`, for callers that take no client= (the report's charts)


def _require(module: str):
    """Imports dask.distributed or zarr, with the extra that brings them named."""
    try:
        if module == "distributed":
            import distributed
            return distributed
        import zarr
        return zarr
    except ImportError as exc:
        raise ImportError(f"{module} is not installed: pip install 'dipte[dask]' ({exc})") from exc


class ClusterError(Error):
    """A Dask cluster that cannot run the tasks (docs/distributed.md).

    Nothing answers at the scheduler's address, something that is no Dask scheduler answers,
    the scheduler is gone, or no worker is left while tasks are outstanding.
    """


#: Default bound [s] on connecting to a scheduler and on a run that makes no progress
#: without a worker (connect(timeout_s=...), --scheduler-timeout).
TIMEOUT_S = 30.0

#: A Dask server's first message on a new connection (its handshake) is a few hundred bytes;
#: a longer announced frame means the other end does not speak Dask's protocol.
_MAX_HANDSHAKE_BYTES = 1 << 20


def address_problem(address) -> str | None:
    """What is wrong with a scheduler address, or None for tcp://HOST:PORT.

    HOST a name, an IPv4 address or [an IPv6 address], PORT 1-65535. Only tcp: a TLS or UCX
    cluster needs a Client built with its security settings, which chart(client=...) and
    from_config(client=...) take.

    Parameters
    ----------
    address : str
        The scheduler's address.

    Returns
    -------
    str or None
        The problem, in words; None for a good address.
    """
    if not isinstance(address, str):
        return f"expected a string tcp://HOST:PORT, got a {type(address).__name__}"
    example = "expected tcp://HOST:PORT, e.g. tcp://127.0.0.1:8786 (the address `dask scheduler` prints)"
    scheme, sep, rest = address.partition("://")
    if not sep:
        return f"no scheme; {example}"
    if scheme != "tcp":
        hint = " (the dashboard's web address is not the scheduler's)" if scheme in ("http", "https") else ""
        return f"scheme '{scheme}' is not tcp{hint}; {example}"
    if rest.startswith("["):
        host, bracket, tail = rest[1:].partition("]")
        if not bracket:
            return f"an IPv6 host must be closed by ']'; {example}"
        colon, port = tail[:1], tail[1:]
    else:
        host, colon, port = rest.rpartition(":")
        if not colon:
            host, port = rest, ""
        elif ":" in host:
            return f"an IPv6 host needs brackets, tcp://[{host}]:{port}"
    if not host or any(c.isspace() or c in "/?#@" for c in host):
        return f"no host name{' (empty)' if not host else f' in {host!r}'}; {example}"
    if not colon or not port:
        return f"no port; {example}"
    if not (port.isascii() and port.isdigit()) or not 1 <= int(port) <= 65535:
        return f"port '{port}' is not an integer in 1..65535; {example}"
    return None


def check_address(address, option: str = "scheduler") -> str:
    """`address` if it is tcp://HOST:PORT, else InputError naming `option` and the value.

    Parameters
    ----------
    address : str
        The scheduler's address.
    option : str
        Where it came from, for the message.

    Returns
    -------
    str
        The address.

    Raises
    ------
    InputError
        Where address_problem finds a problem.
    """
    problem = address_problem(address)
    if problem is not None:
        raise InputError(f"{option} '{address}': {problem}")
    return address


def check_timeout(timeout_s, option: str = "timeout_s") -> float:
    """timeout_s as a float if finite and > 0, else InputError naming `option`.

    Parameters
    ----------
    timeout_s : float
        The timeout [s].
    option : str
        Where it came from, for the message.

    Returns
    -------
    float
        The timeout [s].

    Raises
    ------
    InputError
        Where it is not a finite number > 0.
    """
    try:
        value = float(timeout_s)
    except (TypeError, ValueError):
        value = math.nan
    if isinstance(timeout_s, bool) or not (math.isfinite(value) and value > 0):
        raise InputError(f"{option} = {timeout_s!r}: expected a finite number of seconds > 0")
    return value


def _host_port(address: str) -> tuple:
    rest = address.partition("://")[2]
    host, _, port = rest.rpartition(":")
    return host.strip("[]"), int(port)


def _probe(address: str, timeout_s: float) -> None:
    """ClusterError unless the server at `address` starts Dask's protocol within timeout_s:
    a Dask server sends its handshake first, an 8-byte frame length (the "Q" header of
    distributed.comm.tcp) and a short message. Read here with a plain socket, so that an HTTP
    server (silent until it gets a request) cannot hold the client, nor a stream of garbage
    make it allocate the length that garbage announces. A refused connection is retried up to
    timeout_s (a scheduler may be starting)."""
    import socket
    import struct
    host, port = _host_port(address)
    deadline = time.monotonic() + timeout_s
    pause = 0.05
    while True:
        left = deadline - time.monotonic()
        try:
            with socket.create_connection((host, port), timeout=max(left, 0.01)) as sock:
                head = b""
                while len(head) < 8:
                    sock.settimeout(max(deadline - time.monotonic(), 0.01))
                    part = sock.recv(8 - len(head))
                    if not part:
                        raise ClusterError(f"scheduler {address}: the other end closed the connection without "
                                           "Dask's handshake (not a Dask scheduler?)")
                    head += part
            break
        except socket.gaierror as exc:
            raise ClusterError(f"scheduler {address}: unknown host '{host}' ({exc.strerror})") from None
        except (socket.timeout, TimeoutError):
            raise ClusterError(f"scheduler {address}: no Dask handshake within {timeout_s:g} s (something accepts "
                               "connections there but does not speak Dask's protocol: an HTTP server such as the "
                               "dashboard, or a busy port?)") from None
        except ConnectionRefusedError:
            if time.monotonic() + pause >= deadline:
                raise ClusterError(f"scheduler {address}: connection refused for {timeout_s:g} s (no Dask scheduler "
                                   "listens there)") from None
            time.sleep(pause)  # a retry of a refused connection, not a synchronisation
            pause = min(2 * pause, 1.0)
        except OSError as exc:
            raise ClusterError(f"scheduler {address}: cannot connect ({exc.strerror or exc})") from None
    (length,) = struct.unpack("Q", head)
    if length > _MAX_HANDSHAKE_BYTES:
        raise ClusterError(f"scheduler {address}: the answer is not Dask's protocol (it starts with "
                           f"{head!r}): not a Dask scheduler")


@contextlib.contextmanager
def connect(address: str | None, timeout_s: float = TIMEOUT_S, quiet: bool = False):
    """A dask.distributed Client of the scheduler at `address`, or None without one.

    Everything then stays local. While open, it is the client of the runs that take none
    (active_client()).

    Parameters
    ----------
    address : str or None
        E.g. "tcp://127.0.0.1:8786"; None: no cluster.
    timeout_s : float
        Bounds the connection and, during a run, the time with tasks outstanding and no worker
        (or no scheduler): then ClusterError [s].
    quiet : bool
        distributed's own log messages (its reconnection attempts after a failure) are held back
        while the client is open; the ClusterError says what happened.

    Yields
    ------
    dask.distributed.Client or None
        The client (a context manager: closed on leaving).
    """
    global _active_client
    if address is None:
        yield None
        return
    check_address(address)
    timeout_s = check_timeout(timeout_s)
    distributed = _require("distributed")
    with _quiet_logs(quiet):
        _probe(address, timeout_s)
        try:
            client = distributed.Client(address, timeout=f"{timeout_s}s")
        except Exception as exc:  # noqa: BLE001 (whatever the other end did, the message says it)
            raise ClusterError(f"scheduler {address}: no Dask scheduler answered within {timeout_s:g} s "
                               f"({type(exc).__name__}: {exc})") from None
        client.dipte_timeout_s = timeout_s
        previous, _active_client = _active_client, client
        try:
            yield client
        finally:
            _active_client = previous
            with contextlib.suppress(Exception):
                client.close(timeout=min(timeout_s, 5.0))


@contextlib.contextmanager
def _quiet_logs(quiet: bool):
    """distributed's and tornado's loggers at CRITICAL while open, if quiet."""
    import logging
    loggers = [logging.getLogger(n) for n in ("distributed", "tornado", "asyncio")] if quiet else []
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels):
            lg.setLevel(level)


def active_client():
    """The client of the innermost open connect(), else None.

    Returns
    -------
    dask.distributed.Client or None
        The client.
    """
    return _active_client


def _scheduler_type(value: str) -> str:
    """argparse type of --scheduler: a usage error naming the value."""
    import argparse
    problem = address_problem(value)
    if problem is not None:
        raise argparse.ArgumentTypeError(f"'{value}': {problem}")
    return value


def _timeout_type(value: str) -> float:
    import argparse
    try:
        return check_timeout(value, "")
    except InputError:
        raise argparse.ArgumentTypeError(f"'{value}': expected a finite number of seconds > 0") from None


def add_scheduler_option(p) -> None:
    """--scheduler ADDRESS and --scheduler-timeout SECONDS on a subcommand.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser.
    """
    p.add_argument("--scheduler", metavar="ADDRESS", type=_scheduler_type,
                   help="run on the Dask cluster whose scheduler is at ADDRESS (tcp://HOST:PORT, e.g. "
                        "tcp://127.0.0.1:8786; needs pip install 'dipte[dask]'); without it everything runs on "
                        "this machine")
    p.add_argument("--scheduler-timeout", metavar="SECONDS", type=_timeout_type, default=TIMEOUT_S,
                   help=f"with --scheduler: give up after SECONDS (default {TIMEOUT_S:g}) connecting, or with "
                        "tasks outstanding and no worker left (or the scheduler gone)")


def add_store_options(p, what: str) -> None:
    """--zarr PATH and --chunk N on a subcommand.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser.
    what : str
        What is stored, for the options' help.
    """
    p.add_argument("--zarr", metavar="PATH",
                   help=f"write the {what} to a Zarr store chunk by chunk as chunks finish; an interrupted run "
                        "given the same PATH resumes from the chunks already written (docs/distributed.md)")
    p.add_argument("--chunk", type=int, metavar="N", default=None,
                   help=f"cells (points) per task and per Zarr chunk (default {CHUNK_CELLS})")


# --- chunks ---------------------------------------------------------------------------------

def chunk_shape(shape, cells: int) -> tuple:
    """Chunks of at most `cells` cells: the last axes whole as far as they fit, then a part of the next.

    C order, so a chunk is contiguous rows of the chart.

    Parameters
    ----------
    shape : tuple of int
        The chart's shape.
    cells : int
        Most cells per chunk [-].

    Returns
    -------
    tuple of int
        The chunk's shape.
    """
    if not (isinstance(cells, (int, np.integer)) and cells >= 1):
        raise InputError(f"chunk: cells per chunk must be an integer >= 1, got {cells!r}")
    out, room = [], int(cells)
    for n in reversed(shape):
        c = max(1, min(int(n), room))
        out.append(c)
        room = max(1, room // c)
    return tuple(reversed(out))


def chunk_grid(shape, chunks) -> tuple:
    """Chunks per axis.

    Parameters
    ----------
    shape : tuple of int
        The array's shape.
    chunks : tuple of int
        The chunk's shape.

    Returns
    -------
    tuple of int
        Chunks along each axis [-].
    """
    return tuple(math.ceil(n / c) for n, c in zip(shape, chunks))


def chunk_slices(index, shape, chunks) -> tuple:
    """The slices of chunk `index` (a tuple of chunk indices).

    Parameters
    ----------
    index : tuple of int
        The chunk's index in the chunk grid.
    shape : tuple of int
        The array's shape.
    chunks : tuple of int
        The chunk's shape.

    Returns
    -------
    tuple of slice
        One per axis.
    """
    return tuple(slice(i * c, min((i + 1) * c, n)) for i, c, n in zip(index, chunks, shape))


def _indices(grid):
    return list(np.ndindex(*grid))


# --- the tasks (module functions: a worker imports this module to run them) ------------------

def _options(o, threads: int, bounds=(), bounds_only: bool = False):
    """SweepOptions `o` with `threads`, the given groups' grid bounds or bounds_only."""
    return SweepOptions(path=o.path, fast=o.fast, cvode=o.cvode, boundary_tolerance=o.boundary_tolerance,
                        max_memory_bytes=o.max_memory_bytes, threads=threads,
                        progress_interval=o.progress_interval,
                        grid_bounds=[GridBound(list(k), list(b)) for k, b in bounds],
                        bounds_only=bounds_only)


def _plain(result: dict) -> dict:
    """An engine result with its grid bounds as (key tuple, bound array): picklable."""
    result = dict(result)
    result["grid_bounds"] = [(tuple(b.key), np.array(b.bound)) for b in result["grid_bounds"]]
    return result


def chart_task(config_toml: str, axes, threads: int, bounds=(), bounds_only: bool = False,
               progress=None) -> dict:
    """The engine on one block of a chart.

    Parameters
    ----------
    config_toml : str
        The configuration as TOML text.
    axes : list of tuple
        [(name, values)], the block's values.
    threads : int
        The engine's threads [-].
    bounds : sequence
        (key, bound) grid bounds of groups (SweepOptions.grid_bounds).
    bounds_only : bool
        Compute the grid bounds only.
    progress : callable, optional
        The engine's progress(done, total).

    Returns
    -------
    dict
        The engine's result, its grid bounds as (key tuple, bound array): picklable.
    """
    config = parse_config(config_toml, "chunk task")
    spec = chart_spec(config)
    spec.axes = [SweepAxis(name, list(map(float, values))) for name, values in axes]
    spec.options = _options(spec.options, threads, bounds, bounds_only)
    return _plain(sweep_dipte(spec, progress))


def points_task(config_toml: str, names, values, threads: int, bounds=(), bounds_only: bool = False,
                progress=None) -> dict:
    """The engine on a run of points.

    Parameters
    ----------
    config_toml : str
        The configuration as TOML text.
    names : list of str
        The parameters, one per column.
    values : array_like
        The points, (n, len(names)).
    threads : int
        The engine's threads [-].
    bounds : sequence
        (key, bound) grid bounds of groups (SweepOptions.grid_bounds).
    bounds_only : bool
        Compute the grid bounds only.
    progress : callable, optional
        The engine's progress(done, total).

    Returns
    -------
    dict
        The engine's result, its grid bounds as (key tuple, bound array): picklable.
    """
    config = parse_config(config_toml, "chunk task")
    options = _options(sweep_options(config), threads, bounds, bounds_only)
    return _plain(evaluate_points_dipte(model_from_config(config), list(names), values, options, progress))


# --- running tasks ----------------------------------------------------------------------------

def _run(client, fn, jobs: dict, on_result, label: str = "dipte", quiet: bool = True, sizes=None,
         progress=None) -> None:
    """fn(*jobs[i]) for every i, here in order (client None) or on the cluster; on_result(i,
    result) on this thread as each finishes (each once, even when Dask reran a task whose
    worker died). Progress on stderr unless quiet, or progress(done, total) when given."""
    total = sum(sizes.values()) if sizes else len(jobs)
    shown = _Progress(label, quiet, unit="cells" if sizes else "chunks")
    progress = progress if progress is not None else shown
    done = 0
    try:
        if client is None:
            for i, args in jobs.items():
                on_result(i, fn(*args))
                done += sizes[i] if sizes else 1
                progress(done, total)
            return
        timeout_s = getattr(client, "dipte_timeout_s", TIMEOUT_S)
        window = max(1, WINDOW_PER_THREAD * sum(_cluster_threads(client, timeout_s).values()))
        pending = list(jobs)
        futures = {}

        def submit():
            while pending and len(futures) < window:
                i = pending.pop(0)
                futures[client.submit(fn, *jobs[i], pure=False)] = i

        submit()
        for future, result in _completed(client, futures, timeout_s):
            i = futures.pop(future)
            future.release()
            on_result(i, result)
            done += sizes[i] if sizes else 1
            progress(done, total)
            submit()
    finally:
        shown.close()


def _cluster_threads(client, timeout_s: float) -> dict:
    """worker -> threads, asked of the scheduler within timeout_s; ClusterError when it does
    not answer or has no worker for timeout_s."""
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            threads = client.nthreads(callback_timeout=timeout_s)
        except Exception as exc:  # noqa: BLE001 (a timeout, a closed comm: the scheduler did not answer)
            raise _lost(client, timeout_s, exc) from None
        if threads:
            return threads
        if time.monotonic() >= deadline:
            raise ClusterError(f"scheduler {client.scheduler.address}: no Dask worker for {timeout_s:g} s "
                               "(start workers with `dask worker ADDRESS`)")
        time.sleep(min(0.2, timeout_s / 10))  # a poll of the scheduler's state, not a synchronisation


def _lost(client, timeout_s: float, exc=None) -> ClusterError:
    """The error of a scheduler that stopped answering."""
    why = f" ({type(exc).__name__}{': ' + str(exc) if str(exc) else ''})" if exc is not None else ""
    return ClusterError(f"scheduler {client.scheduler.address}: the Dask scheduler stopped answering within "
                        f"{timeout_s:g} s{why}; it was stopped or its machine is unreachable")


def _completed(client, futures: dict, timeout_s: float):
    """(future, result) for the futures (keys of `futures`, which the caller may extend while
    iterating) as they finish, in submission order among those finishing together; a task's
    error is raised with its message when its result is fetched. ClusterError when the
    cluster cannot finish them: a task cancelled (the scheduler gone), the scheduler not
    answering, or no worker, for timeout_s [s] with tasks outstanding (a worker that is busy
    on a long task is progress: only an empty cluster counts)."""
    distributed = _require("distributed")
    poll = min(1.0, timeout_s / 4)
    healthy_at = time.monotonic()
    while futures:
        try:
            done, _ = distributed.wait(list(futures), timeout=poll, return_when="FIRST_COMPLETED")
        except TimeoutError:
            done = ()
        except Exception:  # noqa: BLE001 (FuturesCancelledError: the client lost its scheduler and cancelled them)
            raise _lost(client, timeout_s) from None
        yielded = False
        if done:
            for future in sorted(done, key=lambda f: futures[f]):
                if future.status == "cancelled":
                    raise _lost(client, timeout_s, None)
                if future.status == "lost":
                    # Finished, then its worker died before the result was fetched: the
                    # scheduler computes it again (a worker killed mid-run), so it is waited for
                    # again, not an error.
                    continue
                try:
                    # Bounded: a worker killed after `wait` saw the task finish (while the
                    # caller handled an earlier result) leaves a fetch that would wait for the
                    # recomputation for ever on an empty cluster.
                    result = future.result(timeout=timeout_s)
                except TimeoutError:
                    continue  # lost meanwhile: waited for again, under the no-worker bound below
                yielded = True
                yield future, result
        if yielded:  # progress; a batch of lost results only is none: the cluster is checked
            healthy_at = time.monotonic()
            continue
        try:
            workers = len(client.nthreads(callback_timeout=poll)) if client.status == "running" else 0
        except Exception:  # noqa: BLE001 (no answer within poll: counted below)
            workers = 0
        if workers:
            healthy_at = time.monotonic()
        elif time.monotonic() - healthy_at >= timeout_s:
            if client.status != "running":
                raise _lost(client, timeout_s)
            raise ClusterError(f"scheduler {client.scheduler.address}: no Dask worker left for {timeout_s:g} s "
                               f"with {len(futures)} tasks outstanding (the workers stopped or were killed; "
                               "start workers with `dask worker ADDRESS`, then run the same command again)")


def _merge_bounds(per_chunk: dict) -> dict:
    """key -> the largest bound over every chunk (an elementwise max: exact, order-free)."""
    merged = {}
    for bounds in per_chunk.values():
        for key, bound in bounds:
            merged[key] = np.maximum(merged[key], bound) if key in merged else bound
    return merged


def _task_threads(client, config_threads: int) -> int:
    """Engine threads per task: the configuration's here, 1 on a cluster (a worker's threads
    run one task each)."""
    return 1 if client is not None else int(config_threads)


# --- Zarr stores ------------------------------------------------------------------------------

#: The per-chunk checksum array of a store: the CRC-32 of a chunk's decoded values, every
#: array of the chunk in CHECKSUM_FIELDS order, each as its store dtype in C order; -1 (the
#: fill value) where none was written. A chunk whose file is missing reads as the fill value
#: and one whose bytes were altered decodes to other values (or fails to decode): either way
#: the checksum differs, and the chunk is recomputed on resume and refused on load.
CHECKSUM = "chunk_crc32"


def _crc32(blocks: dict, names, dtypes: dict) -> int:
    import zlib
    crc = 0
    for name in names:
        crc = zlib.crc32(np.ascontiguousarray(blocks[name], dtype=dtypes[name]).data.cast("B"), crc)
    return crc


def _store_error(path, text: str):
    return InputError(f"Zarr store '{path}' {text}")


def _open_group(path, mode: str):
    """The store's group with its attributes read; an unreadable or damaged zarr.json (bad
    JSON, a wrong field) is an InputError naming the store, never zarr's traceback."""
    zarr = _require("zarr")
    try:
        group = zarr.open_group(str(path), mode=mode)
        attrs = dict(group.attrs.asdict())
    except Exception as exc:  # zarr raises JSON, key, value and type errors of its own for a damaged file
        raise _store_error(path, f"has metadata that cannot be read ({type(exc).__name__}: {exc}); "
                                 "remove the store and run again") from None
    return group, attrs


def _open_arrays(group, path, names, then: str = "") -> dict:
    """name -> zarr array for `names`; InputError naming the store and the array when one is
    missing (then: what to do, for _check_fields) or its metadata cannot be read."""
    _check_fields(group, path, [n for n in names if n != CHECKSUM], then)
    arrays = {}
    for name in names:
        try:
            arrays[name] = group[name]
        except KeyError:
            raise _store_error(path, f"has no array '{name}' (written by a dipte without chunk checksums? "
                                     "remove it and run again)") from None
        except Exception as exc:
            raise _store_error(path, f"has array '{name}' whose metadata cannot be read "
                                     f"({type(exc).__name__}: {exc}); remove the store and run again") from None
    return arrays


def _array_slices(index: tuple, array) -> tuple:
    """The slices of chunk `index` (an index over the store's chunk grid) in `array`, whose
    further dimensions (a point list's values) are whole."""
    full = tuple(index) + (0,) * (array.ndim - len(index))
    return chunk_slices(full, array.shape, array.chunks)


def _verified_chunk(arrays: dict, names, index: tuple, expected: int):
    """(blocks of chunk `index`, None) when they match checksum `expected`, else (None, why)."""
    blocks = {}
    for name in names:
        try:
            blocks[name] = arrays[name][_array_slices(index, arrays[name])]
        except Exception as exc:  # a damaged chunk file: a decompression or decoding error
            return None, f"array '{name}' cannot be decoded ({type(exc).__name__}: {exc})"
    if expected < 0:
        return None, "no checksum is recorded for it"
    if _crc32(blocks, names, {n: arrays[n].dtype for n in names}) != expected:
        return None, "its values do not match its checksum (a chunk file missing or altered)"
    return blocks, None


def _read_checksums(arrays: dict, path) -> np.ndarray:
    try:
        return np.asarray(arrays[CHECKSUM][...], dtype=np.int64)
    except Exception as exc:
        raise _store_error(path, f"has a checksum array that cannot be read ({type(exc).__name__}: {exc}); "
                                 "remove the store and run again") from None


class ChunkStore:
    """A Zarr group of result arrays written chunk by chunk.

    chunk_done (one uint8 per chunk, its own Zarr array) is set only after every array of the
    chunk and its checksum (CHECKSUM) are written, so a chunk is either recorded complete or
    rewritten on resume; a chunk recorded complete whose values no longer match its checksum (a
    file lost or altered) is recomputed too (damaged lists them). The attribute dipte_job
    identifies the run: a store of another run is refused, not mixed.

    Parameters
    ----------
    path : str or os.PathLike
        The store.
    job : dict
        What identifies the run (its configuration, axes and chunks).
    arrays : dict
        name -> (shape, chunks, dtype, fill value).
    grid : tuple of int
        Chunks per axis.
    """

    def __init__(self, path, job: dict, arrays: dict, grid: tuple):
        """arrays: name -> (shape, chunks, dtype, fill value)."""
        zarr = _require("zarr")
        self.path, self.grid = Path(path), tuple(grid)
        self.written = []  # chunk indices written by this process, in order (tests count them)
        self.damaged = []  # (chunk index, why) of chunks recorded complete that failed their checksum
        self.fields = [n for n in arrays if not n.startswith("axis_")]  # the arrays written chunk by chunk
        if (self.path / "zarr.json").exists():
            self.group, attrs = _open_group(self.path, "r+")
            if attrs.get("dipte_job") != job:
                raise InputError(f"Zarr store '{path}' holds another run (its configuration, axes or chunks "
                                 "differ): remove it or choose another path")
            self.arrays = _open_arrays(self.group, path, [*arrays, "chunk_done", CHECKSUM],
                                       "remove it or choose another path")
        else:
            if self.path.exists() and (not self.path.is_dir() or any(self.path.iterdir())):
                raise InputError(f"Zarr store '{path}': the path exists and is no Zarr store; "
                                 "remove it or choose another path")
            self.group = zarr.open_group(str(self.path), mode="w")
            for name, (shape, chunks, dtype, fill) in arrays.items():
                self.group.create_array(name, shape=shape, chunks=chunks, dtype=dtype, fill_value=fill)
            for name, dtype, fill in (("chunk_done", "u1", 0), (CHECKSUM, "i8", -1)):
                self.group.create_array(name, shape=self.grid, chunks=(1,) * len(self.grid), dtype=dtype,
                                        fill_value=fill)
            self.group.attrs.update({"dipte_job": job, "complete": False, "checksum_fields": self.fields})
            self.arrays = {name: self.group[name] for name in [*arrays, "chunk_done", CHECKSUM]}
        self.dtypes = {n: self.arrays[n].dtype for n in self.fields}
        try:
            self.done = np.asarray(self.arrays["chunk_done"][...]).astype(bool)
        except Exception:  # a damaged chunk_done chunk: every chunk is checked below anyway
            self.done = np.ones(self.grid, dtype=bool)
        crc = _read_checksums(self.arrays, path)
        for index in _indices(self.grid):
            if self.done[index]:
                check_interrupt("store check")  # a chunk's read and checksum each
                _, why = _verified_chunk(self.arrays, self.fields, index, int(crc[index]))
                if why is not None:
                    self.done[index] = False
                    self.damaged.append((index, why))

    def write(self, index: tuple, slices: tuple, blocks: dict) -> None:
        """Writes one chunk's blocks, then its checksum, then records it complete.

        Parameters
        ----------
        index : tuple of int
            The chunk's index in the chunk grid.
        slices : tuple of slice
            Where the chunk lies in the arrays.
        blocks : dict
            Array name -> the chunk's values.
        """
        for name, block in blocks.items():
            # Between arrays (a compressed chunk each): a stop here leaves the chunk recorded
            # incomplete, and it is computed again on resume.
            check_interrupt("store writing")
            self.arrays[name][slices] = block
        self.arrays[CHECKSUM][index] = _crc32(blocks, self.fields, self.dtypes)
        self.arrays["chunk_done"][index] = 1
        self.done[index] = True
        self.written.append(index)

    def finish(self, attrs: dict) -> None:
        """Marks the store complete, with `attrs` (the run's inputs and timing) beside.

        Parameters
        ----------
        attrs : dict
            Attributes added to the group's.
        """
        self.group.attrs.update({**attrs, "complete": True})


def _read_verified(path, group, attrs, picks, required) -> dict:
    """The CHECKSUM_FIELDS of a complete store at the indices `picks` (one index array per
    chunk-grid axis), read chunk by chunk, each chunk checked against its checksum first;
    InputError naming the chunk, the array and why for a damaged one."""
    import itertools
    try:
        names = [str(n) for n in attrs["checksum_fields"]]
    except (KeyError, TypeError):
        names = []
    if not set(required) <= set(names):
        raise _store_error(path, "records no chunk checksums of its arrays (written by an older dipte, or its "
                                 "zarr.json was altered): compute it again")
    arrays = _open_arrays(group, path, [*names, CHECKSUM])
    crc = _read_checksums(arrays, path)
    # The arrays' shapes and chunks against each other and the checksums' grid: metadata that
    # disagree (an altered zarr.json) are refused here, not met as an IndexError below.
    first = arrays[names[0]]
    layout = {n: (tuple(arrays[n].shape[:crc.ndim]), tuple(arrays[n].chunks[:crc.ndim])) for n in names}
    grid = tuple(math.ceil(n / c) if c > 0 else -1 for n, c in zip(*layout[names[0]]))
    if (len(first.shape) < crc.ndim or crc.shape != grid or any(v != layout[names[0]] for v in layout.values())
            or len(picks) != crc.ndim or any(p.size and p.max() >= n for p, n in zip(picks, first.shape))):
        raise _store_error(path, f"has metadata whose arrays disagree (shapes and chunks "
                                 f"{ {n: layout[n] for n in names} }, checksums {crc.shape}): remove the store and "
                                 "run again")
    chunks = [arrays[names[0]].chunks[k] for k in range(crc.ndim)]
    out = {n: np.empty(tuple(len(p) for p in picks) + arrays[n].shape[crc.ndim:], dtype=arrays[n].dtype)
           for n in names}
    touched = [np.unique(p // c) for p, c in zip(picks, chunks)]
    for index in itertools.product(*(map(int, t) for t in touched)):
        blocks, why = _verified_chunk(arrays, names, index, int(crc[index]))
        if why is not None:
            raise _store_error(path, f"is damaged: chunk {index}: {why}; nothing read (run the same command "
                                     "again to recompute the chunk)")
        where = [p // c == i for p, c, i in zip(picks, chunks, index)]
        into = np.ix_(*[np.flatnonzero(w) for w in where])
        local = np.ix_(*[p[w] - i * c for p, w, i, c in zip(picks, where, index, chunks)])
        for n in names:
            out[n][into] = blocks[n][local]
    return out


def _stored_summary(store) -> dict:
    """The run summary a complete store recorded (a resumed run with nothing left to compute
    reports it); InputError naming the store when an attribute is missing or malformed."""
    attrs = store.group.attrs
    try:
        return {"steps_per_period": int(attrs["steps_per_period"]),
                "error_estimate_trusted": bool(attrs["error_estimate_trusted"]), "inputs": dict(attrs["inputs"]),
                "threads": int(attrs["threads"])}
    except (KeyError, TypeError, ValueError) as exc:
        raise _store_error(store.path, f"has attributes that are missing or malformed ({type(exc).__name__}: "
                                       f"{exc}); remove the store and run again") from None


@contextlib.contextmanager
def _kept_on_interrupt(store, quiet: bool):
    """On any exception (Ctrl-C, SIGTERM, an error) says what the store keeps, unless quiet."""
    try:
        yield
    except BaseException:
        if store is not None and not quiet:
            import sys
            print(f"{int(store.done.sum())} of {store.done.size} chunks are complete in '{store.path}'; "
                  "the same command resumes from them", file=sys.stderr)
        raise


def _check_fields(group, path, names, then: str = "") -> None:
    """InputError when the store lacks an array of `names` (one an older dipte did not write:
    rotation_number), naming the store and the arrays."""
    def absent(name) -> bool:
        try:
            return name not in group
        except Exception:  # its metadata is damaged: present, and opening it says what is wrong
            return False
    missing = [k for k in names if absent(k)]
    if missing:
        hint = OLD_FILE_HINT if "rotation_number" in missing else "not a store dipte wrote?"
        raise InputError(f"Zarr store '{path}' has no array {', '.join(repr(k) for k in missing)} "
                         f"({hint}){': ' + then if then else ''}")


def _check_store_path(path) -> None:
    if path is not None and Path(path).suffix not in (".zarr", ""):
        raise InputError(f"--zarr '{path}': name a folder ending in .zarr (a Zarr store is a folder)")


# --- charts -----------------------------------------------------------------------------------

@dataclass
class RunStats:
    """What a run in chunks did: chunks in all, computed by this run, found complete in the store.

    Parameters
    ----------
    chunks : int
        Chunks in all [-].
    computed : list
        The chunks this run computed.
    resumed : int
        Chunks found complete in the store [-].
    damaged : list
        (chunk index, why): recorded complete, failed its checksum.
    """

    chunks: int = 0
    computed: list = field(default_factory=list)
    resumed: int = 0
    damaged: list = field(default_factory=list)  # (chunk index, why): recorded complete, failed its checksum


@dataclass
class ZarrChart:
    """A chart in a Zarr store: the arrays stay on disk (zarr arrays), the summary is here.

    Parameters
    ----------
    path : pathlib.Path
        The store.
    axes : dict
        name -> values [the parameter's unit].
    shape : tuple of int
        Cells along each axis [-].
    fractions : dict
        Hill class name -> share of cells [-].
    lyapunov_fraction : float
        Share of cells where Lyapunov's criterion holds [-].
    inputs : dict
        The inputs that made it.
    seconds : float
        Wall time [s].
    steps_per_period : int
        The engine's steps per period [-].
    threads : int
        The engine's threads [-].
    error_estimate_trusted : bool
        As Chart.error_estimate_trusted.
    stats : RunStats
        What the run in chunks did.
    """

    path: Path
    axes: dict
    shape: tuple
    fractions: dict
    lyapunov_fraction: float
    inputs: dict
    seconds: float
    steps_per_period: int
    threads: int
    error_estimate_trusted: bool
    stats: RunStats

    @property
    def cells(self) -> int:
        """Number of cells [-]."""
        return int(np.prod(self.shape))

    def fraction(self, name: str) -> float:
        """Share of cells in Hill class `name` [-] (0 to 1).

        Parameters
        ----------
        name : str
            stable, unstable, period_doubling or boundary.

        Returns
        -------
        float
            The share [-].
        """
        return self.fractions[name]

    def load(self) -> Chart:
        """The whole chart in memory (load_zarr).

        Returns
        -------
        Chart
            The chart.
        """
        return load_zarr(self.path)

    def __repr__(self) -> str:
        axes = " x ".join(f"{n} {v[0]:g}..{v[-1]:g} ({len(v)})" if len(v) else f"{n} (0)" for n, v in self.axes.items())
        shares = ", ".join(f"{n} {100 * s:.1f} %" for n, s in self.fractions.items() if s > 0)
        return f"ZarrChart({self.path}: {axes}: {self.cells} cells; {shares}; {self.seconds:.2f} s)"

    def _repr_html_(self) -> str:
        rows = [("store", str(self.path))] + [(f"axis {n}", span(v)) for n, v in self.axes.items()]
        rows += [("cells", number(self.cells))] + [(f"{n} share", f"{100 * s:.1f} %") for n, s in self.fractions.items()]
        rows += [("chunks", f"{self.stats.chunks} ({len(self.stats.computed)} computed, {self.stats.resumed} resumed)"),
                 ("time", number(self.seconds, "s"))]
        return html_table("ZarrChart", rows)

    def to_xarray(self):
        """The chart as an xarray Dataset (Chart.to_xarray of load(): the whole chart in memory).

        load_zarr(path, block).to_xarray() for a part.

        Returns
        -------
        xarray.Dataset
            As Chart.to_xarray.
        """
        return self.load().to_xarray()

    def to_dataframe(self):
        """The chart as a pandas DataFrame (Chart.to_dataframe of load(): in memory).

        Returns
        -------
        pandas.DataFrame
            As Chart.to_dataframe.
        """
        return self.load().to_dataframe()


def _chart_job(config, axes, chunks) -> dict:
    return {"kind": "chart", "config": config.to_toml(), "axes": {n: [float(x) for x in v] for n, v in axes},
            "chunks": list(chunks)}


def chart(config, axes=None, client=None, zarr=None, chunk: int | None = None, quiet: bool = True,
          label: str = "dipte sweep", on_chunk=None):
    """The chart of a configuration in chunks, on a cluster or here.

    Bit for bit the chart of one engine call.

    Parameters
    ----------
    config : Config
        The configuration (its [[sweep.axes]] unless `axes` is given).
    axes : list, optional
        SweepAxis or (name, values) pairs.
    client : dask.distributed.Client, optional
        The cluster's client; None: here.
    zarr : str or os.PathLike, optional
        A store path; the chart is written there chunk by chunk and a ZarrChart returned (an
        existing store of the same run is resumed); without it, a Chart in memory.
    chunk : int, optional
        Cells per chunk [-].
    quiet : bool
        No progress on stderr.
    label : str
        The progress line's name.
    on_chunk : callable, optional
        on_chunk(index, stats): called after each chunk is stored (tests stop a run with it).

    Returns
    -------
    Chart or ZarrChart
        The chart.
    """
    _check_store_path(zarr)
    spec = chart_spec(config)
    if spec.roll_yaw:
        # A roll-yaw chart designs one step grid from all its cells (docs/model.md, "Roll and yaw:
        # fast path", Charts), which chunks would have to share as they share the pitch fields'
        # grid bounds (step 1 below); until they do, refused, not stored without the verdict.
        raise InputError("sweep.roll_yaw = true: a chart in chunks (a Zarr store or a Dask cluster) does not carry "
                         "the roll-yaw fields yet; compute it in one call (dipte sweep --npz or --csv, without "
                         "--zarr and --scheduler)")
    axes = [(a.name, np.asarray(a.values, dtype=float)) if isinstance(a, SweepAxis)
            else (a[0], np.asarray(a[1], dtype=float)) for a in (axes if axes is not None else spec.axes)]
    shape = tuple(len(v) for _, v in axes)
    chunks = chunk_shape(shape, CHUNK_CELLS if chunk is None else chunk)
    grid = chunk_grid(shape, chunks)
    toml = config.to_toml()
    threads = _task_threads(client, spec.options.threads)
    indices = _indices(grid)
    sub = {i: [(n, v[s]) for (n, v), s in zip(axes, chunk_slices(i, shape, chunks))] for i in indices}
    store = None
    if zarr is not None:
        arrays = {k: (shape, chunks, DTYPES[k], np.nan if DTYPES[k] == "f8" else 0) for k in FIELDS}
        arrays.update({f"axis_{n}": ((len(v),), (len(v),), "f8", np.nan) for n, v in axes})
        store = ChunkStore(zarr, _chart_job(config, axes, chunks), arrays, grid)
        for n, v in axes:
            store.group[f"axis_{n}"][...] = v
    stats = RunStats(chunks=len(indices))
    start = time.perf_counter()

    # 1. Every chunk's grid bounds (weights only), merged per group.
    per_chunk = {}
    _run(client, chart_task, {i: (toml, sub[i], threads, (), True) for i in indices},
         lambda i, r: per_chunk.__setitem__(i, r["grid_bounds"]), f"{label} (grid bounds)", quiet)
    merged = _merge_bounds(per_chunk)

    # 2. The chunks not yet stored, each with the whole run's bounds of its groups.
    todo = [i for i in indices if store is None or not store.done[i]]
    stats.resumed = len(indices) - len(todo)
    stats.damaged = list(store.damaged) if store is not None else []
    result = {"steps_per_period": 0, "error_estimate_trusted": True, "inputs": None, "threads": 0}
    full = None if store is not None else {k: np.empty(shape, dtype=DTYPES[k]) for k in FIELDS}

    def stored(i, r):
        slices = chunk_slices(i, shape, chunks)
        blocks = {k: r[k] for k in FIELDS}
        if store is not None:
            store.write(i, slices, blocks)
        else:
            for k in FIELDS:
                full[k][slices] = blocks[k]
        result["steps_per_period"] = max(result["steps_per_period"], int(r["steps_per_period"]))
        result["error_estimate_trusted"] &= bool(r["error_estimate_trusted"])
        result["inputs"] = dict(r["inputs"])
        result["threads"] = int(r["threads"])
        stats.computed.append(i)
        if on_chunk is not None:
            on_chunk(i, stats)

    jobs = {i: (toml, sub[i], threads, [(k, merged[k]) for k, _ in per_chunk[i]]) for i in todo}
    sizes = {i: int(np.prod([len(v) for _, v in sub[i]])) for i in todo}
    with _kept_on_interrupt(store, quiet):
        _run(client, chart_task, jobs, stored, label, quiet, sizes)
    seconds = time.perf_counter() - start
    if result["inputs"] is None:  # every chunk was already stored: the summary is the store's
        result.update(_stored_summary(store))
    total_threads = sum(client.nthreads().values()) if client is not None else result["threads"]
    summary = {"steps_per_period": result["steps_per_period"],
               "error_estimate_trusted": bool(result["error_estimate_trusted"]), "inputs": result["inputs"],
               "tabulations": len(merged)}
    if store is None:
        c = Chart(axes=dict(axes), **full, inputs=summary["inputs"], seconds=seconds,
                  steps_per_period=summary["steps_per_period"], threads=total_threads,
                  error_estimate_trusted=summary["error_estimate_trusted"])
        c.stats = stats
        return c
    counts = np.zeros(4, dtype=np.int64)
    lyapunov = 0
    for i in indices:  # the class shares chunk by chunk: the chart need not fit in memory
        s = chunk_slices(i, shape, chunks)
        counts += np.bincount(store.group["hill_class"][s].ravel().astype(np.int64), minlength=4)[:4]
        lyapunov += int(store.group["lyapunov"][s].sum())
    cells = int(np.prod(shape))
    fractions = {name: float(counts[k] / cells) for k, name in enumerate(CLASS_NAMES)}
    store.finish({**summary, "axis_names": [n for n, _ in axes], "seconds": seconds, "threads": total_threads,
                  "fractions": fractions, "lyapunov_fraction": lyapunov / cells})
    return ZarrChart(path=Path(zarr), axes=dict(axes), shape=shape, fractions=fractions,
                     lyapunov_fraction=lyapunov / cells, inputs=summary["inputs"], seconds=seconds,
                     steps_per_period=summary["steps_per_period"], threads=total_threads,
                     error_estimate_trusted=summary["error_estimate_trusted"], stats=stats)


def load_zarr(path, block=None) -> Chart:
    """A complete chart store (chart(..., zarr=path)) as a Chart in memory.

    Every chunk read is checked against its checksum. Zarr itself reads the store as it is:
    zarr.open_group(path)["phi"], ... and the axes as axis_<name>.

    Parameters
    ----------
    path : str or os.PathLike
        The store.
    block : tuple, optional
        One slice or array of indices per axis, to read only that part of the chart (its axes
        restricted to it; the chunks it touches are read, nothing else), e.g. (slice(0, 100),
        [0, 5, 9]) for a store larger than memory.

    Returns
    -------
    Chart
        The chart (or its part).

    Raises
    ------
    InputError
        For an incomplete store, or a missing or altered chunk file naming the chunk (never the
        fill value).
    """
    group, attrs, job = _open_store(path, "chart", "chart")
    if not attrs.get("complete"):
        try:
            missing = int((np.asarray(group["chunk_done"][...]) == 0).sum())
        except Exception:
            missing = "some"
        raise InputError(f"Zarr store '{path}' is incomplete: {missing} chunks not written; "
                         "run the same command again to resume it")
    try:
        names = [str(n) for n in attrs["axis_names"]]
        recorded = {str(n): np.asarray(v, dtype=float) for n, v in job["axes"].items()}
        summary = dict(inputs=dict(attrs["inputs"]), seconds=float(attrs["seconds"]),
                       steps_per_period=int(attrs["steps_per_period"]), threads=int(attrs["threads"]),
                       error_estimate_trusted=bool(attrs["error_estimate_trusted"]))
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise _store_error(path, f"has attributes that are missing or malformed ({type(exc).__name__}: {exc}); "
                                 "compute it again") from None
    axes = {}
    for n in names:
        values = _open_arrays(group, path, [f"axis_{n}"])[f"axis_{n}"]
        try:
            axes[n] = np.asarray(values[...], dtype=float)
        except Exception as exc:
            raise _store_error(path, f"has axis array 'axis_{n}' that cannot be read ({type(exc).__name__}: "
                                     f"{exc})") from None
        if n not in recorded or not np.array_equal(axes[n], recorded[n]):
            raise _store_error(path, f"has axis array 'axis_{n}' that differs from the axis its run recorded "
                                     "(altered?): compute it again")
    picks = [np.arange(len(v)) for v in axes.values()] if block is None else _block_indices(path, block, axes)
    if block is not None:
        axes = {n: v[i] for (n, v), i in zip(axes.items(), picks)}
    _check_fields(group, path, list(FIELDS))
    fields = _read_verified(path, group, attrs, picks, FIELDS)
    return Chart(axes=axes, **{k: fields[k] for k in FIELDS}, **summary)


def _open_store(path, kind: str, what: str) -> tuple:
    """(group, attributes, dipte_job) of the store at `path` for reading, which must hold a
    dipte run of `kind` ("chart", "points"); InputError naming the store otherwise."""
    _require("zarr")
    if not (Path(path) / "zarr.json").exists():
        raise InputError(f"'{path}' is no Zarr store (no zarr.json)")
    group, attrs = _open_group(path, "r")
    job = attrs.get("dipte_job")
    if not isinstance(job, dict) or job.get("kind") != kind:
        raise InputError(f"Zarr store '{path}' holds no dipte {what}")
    return group, attrs, job


def _block_indices(path, block, axes: dict) -> list:
    """load_zarr's block as one array of indices per axis; InputError naming the axis and
    its length for a wrong count, an index outside an axis or an empty selection."""
    if not isinstance(block, (tuple, list)) or len(block) != len(axes):
        raise InputError(f"load_zarr('{path}'): block must give one slice or index array per axis "
                         f"({', '.join(axes)}: {len(axes)}), got {block!r}")
    picks = []
    for (name, values), b in zip(axes.items(), block):
        n = len(values)
        if isinstance(b, slice):
            picks.append(np.arange(n)[b])
        else:
            i = np.asarray(b)
            if i.ndim != 1 or i.dtype.kind not in "iu" or i.size and (i.min() < -n or i.max() >= n):
                raise InputError(f"load_zarr('{path}'): block for axis '{name}' (length {n}) must be a slice "
                                 f"or a 1-D array of integers in [-{n}, {n}), got {b!r}")
            picks.append(np.where(i < 0, i + n, i).astype(np.int64))
        if picks[-1].size == 0:
            raise InputError(f"load_zarr('{path}'): block for axis '{name}' (length {n}) selects no cell: {b!r}")
    return picks


# --- point lists (probability runs) ------------------------------------------------------------

def points_engine(config, client=None, zarr=None, chunk: int | None = None, quiet: bool = True, on_chunk=None,
                  stats: RunStats | None = None):
    """An engine(names, values, progress) for dipte.uq.probability_of_stability, in chunks.

    It evaluates the points of `config`'s model in chunks of `chunk` rows, on `client`'s cluster
    or here; bit for bit the one-call result.

    Parameters
    ----------
    config : Config
        The configuration.
    client : dask.distributed.Client, optional
        The cluster's client; None: here.
    zarr : str or os.PathLike, optional
        Every point and result written to that store chunk by chunk (values, and one array per
        result field); an existing store of the same run is resumed.
    chunk : int, optional
        Points per chunk [-].
    quiet : bool
        No progress on stderr.
    on_chunk : callable, optional
        on_chunk(index, stats): called after each chunk is stored.
    stats : RunStats, optional
        Receives what was computed.

    Returns
    -------
    callable
        engine(names, values, progress).
    """
    _check_store_path(zarr)
    toml = config.to_toml()
    threads = _task_threads(client, sweep_options(config).threads)
    stats = stats if stats is not None else RunStats()

    def engine(names, values, progress=None):
        values = np.ascontiguousarray(values, dtype=float)
        n, d = values.shape
        rows = min(n, CHUNK_CELLS if chunk is None else chunk)
        chunk_shape((n,), rows)  # checks rows
        grid = (math.ceil(n / rows),)
        indices = _indices(grid)
        part = {i: values[i[0] * rows:(i[0] + 1) * rows] for i in indices}
        store = None
        if zarr is not None:
            arrays = {k: ((n,), (rows,), DTYPES[k], np.nan if DTYPES[k] == "f8" else 0) for k in FIELDS}
            arrays["values"] = ((n, d), (rows, d), "f8", np.nan)
            job = {"kind": "points", "config": toml, "names": list(names), "chunks": [rows], "points": n,
                   "values_sha256": _digest(values)}
            store = ChunkStore(zarr, job, arrays, grid)
        per_chunk = {}
        _run(client, points_task, {i: (toml, names, part[i], threads, (), True) for i in indices},
             lambda i, r: per_chunk.__setitem__(i, r["grid_bounds"]), "dipte uq (grid bounds)", quiet)
        merged = _merge_bounds(per_chunk)
        out = {k: np.empty(n, dtype=DTYPES[k]) for k in FIELDS}
        todo = [i for i in indices if store is None or not store.done[i]]
        stats.chunks, stats.resumed = len(indices), len(indices) - len(todo)
        stats.damaged = list(store.damaged) if store is not None else []
        meta = {"inputs": {}, "steps_per_period": 0, "error_estimate_trusted": True, "threads": 0}
        if store is not None:
            for i in indices:
                if store.done[i]:
                    s = slice(i[0] * rows, (i[0] + 1) * rows)
                    for k in FIELDS:
                        check_interrupt("store reading")
                        out[k][s] = store.group[k][s]

        def stored(i, r):
            s = slice(i[0] * rows, (i[0] + 1) * rows)
            for k in FIELDS:
                out[k][s] = r[k]
            if store is not None:
                store.write(i, (s,), {**{k: r[k] for k in FIELDS}, "values": part[i]})
            meta["inputs"] = dict(r["inputs"])
            meta["threads"] = int(r["threads"])
            meta["steps_per_period"] = max(meta["steps_per_period"], int(r["steps_per_period"]))
            meta["error_estimate_trusted"] &= bool(r["error_estimate_trusted"])
            stats.computed.append(i)
            if on_chunk is not None:
                on_chunk(i, stats)

        jobs = {i: (toml, names, part[i], threads, [(k, merged[k]) for k, _ in per_chunk[i]]) for i in todo}
        with _kept_on_interrupt(store, quiet):
            _run(client, points_task, jobs, stored, "dipte uq", quiet, {i: len(part[i]) for i in todo}, progress)
        if not meta["inputs"] and store is not None:
            meta.update({k: v for k, v in _stored_summary(store).items() if k != "threads"})
        if store is not None:
            store.finish({**meta, "names": list(names)})
        if client is not None:
            meta["threads"] = sum(client.nthreads().values())
        return {**out, **meta, "names": list(names), "values": values, "tabulations": len(merged)}

    return engine


def _digest(values: np.ndarray) -> str:
    """SHA-256 of the points: a store is resumed only for the very same points."""
    import hashlib
    digest = hashlib.sha256()
    data = memoryview(np.ascontiguousarray(values)).cast("B")
    step = 1 << 23  # 8 MiB between interruption checks: a few milliseconds of hashing
    for start in range(0, len(data), step):
        check_interrupt("store check")
        digest.update(data[start:start + step])
    return digest.hexdigest()


def load_points_zarr(path) -> dict:
    """A complete point store (points_engine(..., zarr=path)).

    Every chunk checked against its checksum (as load_zarr).

    Parameters
    ----------
    path : str or os.PathLike
        The store.

    Returns
    -------
    dict
        names, values and the result arrays.
    """
    group, attrs, job = _open_store(path, "points", "point list")
    if not attrs.get("complete"):
        raise InputError(f"Zarr store '{path}' is incomplete; run the same command again to resume it")
    try:
        names, inputs, points = list(map(str, attrs["names"])), dict(attrs["inputs"]), int(job["points"])
    except (KeyError, TypeError, ValueError) as exc:
        raise _store_error(path, f"has attributes that are missing or malformed ({type(exc).__name__}: {exc}); "
                                 "compute it again") from None
    _check_fields(group, path, list(FIELDS))
    arrays = _read_verified(path, group, attrs, [np.arange(points)], [*FIELDS, "values"])
    return {"names": names, "values": arrays["values"], **{k: arrays[k] for k in FIELDS}, "inputs": inputs}


def describe(stats: RunStats) -> str:
    """One line on what a run in chunks did.

    Parameters
    ----------
    stats : RunStats
        The run's record.

    Returns
    -------
    str
        The line.
    """
    return (f"{len(stats.computed)} of {stats.chunks} chunks computed"
            + (f", {stats.resumed} already in the store" if stats.resumed else "")
            + (f", {len(stats.damaged)} damaged in the store and recomputed (chunk "
               + ", ".join(str(i) for i, _ in stats.damaged[:3]) + (", ..." if len(stats.damaged) > 3 else "")
               + ")" if stats.damaged else ""))


__all__ = ["CHUNK_CELLS", "ChunkStore", "ClusterError", "TIMEOUT_S", "check_address", "RunStats", "ZarrChart", "active_client", "chart", "chunk_shape",
           "connect", "load_points_zarr", "load_zarr", "points_engine"]
