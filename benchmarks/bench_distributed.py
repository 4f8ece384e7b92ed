#!/usr/bin/env python3
"""Charts in chunks on Dask (docs/distributed.md) against the OpenMP path, in one run:

 (1) throughput [cells/s] of one chart (C_ma x w, --cells cells, the default fast path):
     the OpenMP engine in one call on this machine's threads; the same chart in chunks here
     (the grid-bound pass and the chunking, no Dask); on a LocalCluster of 1 and of 2 worker
     processes of one thread each;
 (2) the per-task overhead of Dask: --tasks tiny tasks (one chart cell each) on one worker,
     their wall time less the same tasks' time in this process, per task (median of 3);
 (3) (run first, so that no other child process is measured) the peak memory of a --zarr-cells chart written to Zarr (`dipte sweep --zarr`, a child
     process: its maximum resident set), on the elliptic-basis fit (smooth coefficients, no
     profile breakpoints) with a coarse grid (theta 1, 16 steps per period at least, no error
     estimate), about 80 steps per period, so that 10^8 cells take minutes: the memory does
     not depend on the grid, only on the chunks in flight (skipped by default: the test suite's
     tests/python/test_zarr_large.py checks a 10^8-cell store's memory);
 (3') the client's cost of writing a chunk to Zarr, per cell (a --zarr run's serial part);
 (3'') the cost of a probability point on one worker thread (bench_uq.py's run (1) in chunks);
 (4) an extrapolation, printed as one, to --nodes nodes of --cores worker threads, from the
     measured cost per cell c (1-worker run, both passes and each chunk's own fit and grid
     design included; its CPU time, and its wall time on this loaded machine), the measured
     Dask overhead per task o and the client's writing w, for N cells in tasks of `chunk`:
     T = ceil(tasks / threads) x chunk x c + 2 x tasks x o + N x w, tasks = ceil(N / chunk)
     (Dask's overhead counted as serial on the scheduler: the pessimistic reading).
All bit-for-bit comparisons with the one-call chart are made and printed, and the machine's
load average with every figure (its cores are shared with other jobs); the workers' CPU time
per cell shows whether a second worker added work, which the wall time under load hides.

    .venv/bin/python benchmarks/bench_distributed.py [--cells 262144] [--chunk 16384] [--tasks 200]
                                                     [--zarr-cells 100000000] [--nodes 100] [--cores 32]
"""
from __future__ import annotations

import argparse
import math
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from dipte import _core, distributed
from dipte.chart import FIELDS


def axes(cells: int):
    n = int(round(cells ** 0.5))
    return [(a.name, np.array(a.values)) for a in (_core.linear_axis("cma", -10, 0, n),
                                                   _core.linear_axis("damping_sum", -50, 0, n))]


def same(a, b) -> bool:
    return all(np.array_equal(np.asarray(getattr(a, k)), np.asarray(getattr(b, k)), equal_nan=True) for k in FIELDS)


def timed(fn):
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cells", type=int, default=1 << 18)
    ap.add_argument("--chunk", type=int, default=1 << 14, help="cells per task in (1)")
    ap.add_argument("--tasks", type=int, default=200)
    ap.add_argument("--zarr-cells", type=int, default=0,
                    help="cells of (3), e.g. 100000000 (0, the default: skip it; tests/python/test_zarr_large.py "
                         "checks a 10^8-cell store in the test suite)")
    ap.add_argument("--nodes", type=int, default=100, help="nodes of the extrapolated cluster in (4)")
    ap.add_argument("--cores", type=int, default=32, help="worker threads per node in (4)")
    args = ap.parse_args()
    import distributed as dd

    if args.zarr_cells:  # first: the children measured must be only this one
        n = int(round(args.zarr_cells ** 0.5))
        with tempfile.TemporaryDirectory() as tmp:
            store = Path(tmp) / "big.zarr"
            cmd = [sys.executable, "-m", "dipte.cli", "sweep", "--quiet", "--zarr", str(store), "--json",
                   "--set", f'sweep.axes=[{{name="cma",start=-10,stop=0,num={n}}},'
                            f'{{name="damping_sum",start=-50,stop=0,num={n}}}]',
                   "--set", 'model.source="fit"', "--set", "sweep.theta=1.0", "--set", "sweep.min_steps=16",
                   "--set", "sweep.error_estimate=false"]
            start = time.perf_counter()
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            t = time.perf_counter() - start
            peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # kB -> MiB (Linux)
            size = sum(f.stat().st_size for f in store.rglob("*") if f.is_file()) / 2 ** 20
        print(f"(3) {n * n:,} cells to Zarr: {t:.0f} s, peak resident memory {peak:.0f} MiB "
              f"(the chart's arrays: {n * n * 26 / 2 ** 20:,.0f} MiB; the store on disk {size:,.0f} MiB)")


    config = _core.Config()
    ax = axes(args.cells)
    cells = len(ax[0][1]) * len(ax[1][1])
    tasks = len(distributed._indices(distributed.chunk_grid((len(ax[0][1]), len(ax[1][1])),
                                                           distributed.chunk_shape((len(ax[0][1]), len(ax[1][1])),
                                                                                   args.chunk))))
    spec = _core.chart_spec(config)
    spec.axes = [_core.SweepAxis(n, list(v)) for n, v in ax]
    from dipte.chart import Chart
    print(f"(1) chart of {cells} cells, {args.chunk} cells per task ({tasks} tasks per pass); {load()}")
    (one, t_omp), cpu_omp = cpu_timed(lambda: timed(lambda: Chart.from_result(_core.sweep_dipte(spec))))
    print(f"    OpenMP, one call, {one.threads} threads: {t_omp:.2f} s, {cells / t_omp:,.0f} cells/s; "
          f"{1e6 * cpu_omp / cells:.2f} CPU-us per cell ({load()})")
    (local, t_local), cpu_local = cpu_timed(lambda: timed(lambda: distributed.chart(config, axes=ax, chunk=args.chunk)))
    print(f"    in chunks here ({local.threads} threads):   {t_local:.2f} s, {cells / t_local:,.0f} cells/s; "
          f"{1e6 * cpu_local / cells:.2f} CPU-us per cell; bit for bit: {same(one, local)} ({load()})")
    rates, cpu_per_cell = {}, {}
    for workers in (1, 2):
        with dd.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                             dashboard_address=":0") as cluster, dd.Client(cluster) as client:
            distributed.chart(config, axes=[(n, v[:2]) for n, v in ax], client=client)  # warm the workers up
            before = worker_cpu(client)
            c, t = timed(lambda: distributed.chart(config, axes=ax, chunk=args.chunk, client=client))
            cpu = worker_cpu(client) - before
            rates[workers], cpu_per_cell[workers] = cells / t, cpu / cells
            print(f"    Dask, {workers} worker(s) x 1 thread:     {t:.2f} s, {cells / t:,.0f} cells/s; workers' "
                  f"{1e6 * cpu / cells:.2f} CPU-us per cell; bit for bit: {same(one, c)} ({load()})")
            if workers == 1:
                tiny = [("cma", ax[0][1][:args.tasks]), ("damping_sum", ax[1][1][:1])]
                overheads = []
                for _ in range(3):  # the median of three: other jobs' load makes single runs noisy
                    _, t_here = timed(lambda: distributed.chart(config.override("sweep.threads=1"), axes=tiny,
                                                                chunk=1))
                    _, t_dask = timed(lambda: distributed.chart(config, axes=tiny, chunk=1, client=client))
                    overheads.append((t_dask - t_here) / (2 * args.tasks))  # two passes: grid bounds, then cells
                overhead = sorted(overheads)[1]
    print(f"    speed-up, 2 workers / 1 worker (wall): {rates[2] / rates[1]:.2f}; 2 workers / OpenMP one call: "
          f"{rates[2] / (cells / t_omp):.2f}; CPU per cell, 2 workers / 1 worker: "
          f"{cpu_per_cell[2] / cpu_per_cell[1]:.2f} (1.00: no work added by the second worker)")
    print(f"(2) Dask per-task overhead: {1e3 * overhead:.2f} ms per task, the median of "
          f"{', '.join(f'{1e3 * o:.2f}' for o in overheads)} ({args.tasks} one-cell chunks, two passes, on 1 worker, "
          f"less the same tasks here; {load()})")
    # The cost of one cell on one worker thread, both passes and its chunk's share of the
    # chunk's own fit and grid design included: the 1-worker run over its cells, wall time
    # (this loaded machine) and CPU time (what a worker pays on a free core).
    per_cell_wall, per_cell_cpu = 1 / rates[1], cpu_per_cell[1]
    print(f"    per cell on one worker thread ({args.chunk}-cell tasks, both passes): {1e6 * per_cell_wall:.2f} us "
          f"wall, {1e6 * per_cell_cpu:.2f} us CPU")
    write = zarr_write_cost(one, distributed.CHUNK_CELLS)
    print(f"(3') the client's Zarr writing: {1e6 * write:.3f} CPU-us per cell (the one-call chart written into a "
          f"store here in chunks of {distributed.CHUNK_CELLS} cells, the default; {load()})")
    sample = uq_sample_cost(dd)
    print(f"(3'') a probability point (C_ma, J, density scale uncertain, one tabulation) on one worker thread: "
          f"{1e6 * sample:.2f} CPU-us ({load()})")
    extrapolate(args.nodes * args.cores, args.nodes, overhead, per_cell_cpu, per_cell_wall, write, sample)


def cluster_seconds(n: int, chunk: int, threads: int, cost: float, overhead: float, write: float) -> float:
    """The extrapolated time [s] of n cells (points) in tasks of `chunk` on `threads` worker
    threads: rounds of tasks (ceil(tasks / threads), each chunk x cost) + Dask's overhead of
    both passes' tasks, counted as serial on the scheduler (2 tasks x overhead: the pessimistic
    reading of a per-task latency measured on one worker) + the client's writing (n x write)."""
    tasks = math.ceil(n / chunk)
    return math.ceil(tasks / threads) * chunk * cost + 2 * tasks * overhead + n * write


def best_chunk(n: int, threads: int, cost: float, overhead: float) -> int:
    """The power-of-two chunk of the least cluster_seconds (without the writing)."""
    return min((1 << k for k in range(4, 31) if (1 << k) <= max(16, n)),
               key=lambda c: cluster_seconds(n, c, threads, cost, overhead, 0.0))


def extrapolate(threads, nodes, overhead, per_cell_cpu, per_cell_wall, write, sample) -> None:
    """(4): printed as an extrapolation, with its formula and inputs."""
    print(f"(4) EXTRAPOLATION (not measured): {nodes} nodes x {threads // nodes} worker threads = {threads} threads, "
          f"T = ceil(tasks / threads) x chunk x c + 2 x tasks x o + N x w, tasks = ceil(N / chunk), "
          f"o = {1e3 * overhead:.1f} ms (2)")
    for label, n, cost, w in (("10^8-cell chart to Zarr, c from CPU", 10 ** 8, per_cell_cpu, write),
                              ("10^8-cell chart to Zarr, c from wall (loaded)", 10 ** 8, per_cell_wall, write),
                              ("10^6-sample probability run, c from CPU", 10 ** 6, sample, 0.0)):
        rows = []
        for chunk in sorted({1 << 14, distributed.CHUNK_CELLS, best_chunk(n, threads, cost, overhead)}):
            rows.append(f"chunk {chunk}: {cluster_seconds(n, chunk, threads, cost, overhead, w):.1f} s")
        print(f"    {label} = {1e6 * cost:.2f} us, w = {1e6 * w:.3f} us: " + "; ".join(rows)
              + f" (one thread here: {n * cost:.0f} s)")


def zarr_write_cost(chart, chunk: int) -> float:
    """CPU seconds per cell [s] of ChunkStore.write, the client's part of a --zarr run."""
    shape = chart.phi.shape
    chunks = distributed.chunk_shape(shape, chunk)
    grid = distributed.chunk_grid(shape, chunks)
    arrays = {k: (shape, chunks, distributed.DTYPES[k], 0) for k in FIELDS}
    with tempfile.TemporaryDirectory() as tmp:
        store = distributed.ChunkStore(Path(tmp) / "w.zarr", {"kind": "bench"}, arrays, grid)
        _, cpu = cpu_timed(lambda: [store.write(i, s, {k: getattr(chart, k)[s] for k in FIELDS})
                                    for i in distributed._indices(grid)
                                    for s in [distributed.chunk_slices(i, shape, chunks)]])
    return cpu / chart.phi.size


def uq_sample_cost(dd) -> float:
    """CPU seconds per point [s] on one worker of a probability run in chunks (65,536 points
    of bench_uq.py's run (1), 16,384 per task)."""
    from dipte import uq
    inputs = [uq.distribution("cma", "normal", mean=-1.635, std=0.2),
              uq.distribution("inertia", "truncated_normal", mean=0.042, std=0.0042, low=0.03, high=0.055),
              uq.distribution("density_scale", "lognormal", median=1.0, log_std=0.3)]
    with dd.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                         dashboard_address=":0") as cluster, dd.Client(cluster) as client:
        engine = distributed.points_engine(_core.Config(), client=client, chunk=1 << 14)
        uq.probability_of_stability(inputs, samples=64, indices=False, seed=1, engine=engine)  # warm-up
        before = worker_cpu(client)
        r = uq.probability_of_stability(inputs, samples=1 << 16, indices=False, seed=1, engine=engine)
        return (worker_cpu(client) - before) / len(r.values)

def load() -> str:
    """The 1, 5 and 15 min load averages: other jobs share this machine's cores."""
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def cpu_timed(fn):
    """fn() and the CPU time [s] of this process (every thread) it took."""
    r0 = resource.getrusage(resource.RUSAGE_SELF)
    out = fn()
    r1 = resource.getrusage(resource.RUSAGE_SELF)
    return out, (r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime)


def _own_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def worker_cpu(client) -> float:
    """CPU time [s] used so far by every worker process of the client's cluster."""
    return float(sum(client.run(_own_cpu).values()))

if __name__ == "__main__":
    main()
