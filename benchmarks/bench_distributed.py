#!/usr/bin/env python3
"""Charts in chunks on Dask (docs/distributed.md) against the OpenMP path, in one run:

 (1) throughput [cells/s] of one chart (C_ma x w, --cells cells, the default fast path):
     the OpenMP engine in one call on this machine's threads; the same chart in chunks here
     (the grid-bound pass and the chunking, no Dask); on a LocalCluster of 1 and of 2 worker
     processes of one thread each;
 (2) the per-task overhead of Dask: --tasks tiny tasks (one chart cell each) on one worker,
     their wall time less the same tasks' time in this process, per task;
 (3) (run first, so that no other child process is measured) the peak memory of a --zarr-cells chart written to Zarr (`dipte sweep --zarr`, a child
     process: its maximum resident set), on the elliptic-basis fit (smooth coefficients, no
     profile breakpoints) with a coarse grid (theta 1, 16 steps per period at least, no error
     estimate), about 80 steps per period, so that 10^8 cells take minutes: the memory does
     not depend on the grid, only on the chunks in flight.
All bit-for-bit comparisons with the one-call chart are made and printed.

    .venv/bin/python benchmarks/bench_distributed.py [--cells 262144] [--tasks 200] [--zarr-cells 100000000]
"""
from __future__ import annotations

import argparse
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
    ap.add_argument("--zarr-cells", type=int, default=10 ** 8, help="0: skip (3)")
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
    spec = _core.chart_spec(config)
    spec.axes = [_core.SweepAxis(n, list(v)) for n, v in ax]
    from dipte.chart import Chart
    one, t_omp = timed(lambda: Chart.from_result(_core.sweep_dipte(spec)))
    print(f"(1) chart of {cells} cells, {args.chunk} cells per task")
    print(f"    OpenMP, one call, {one.threads} threads: {t_omp:.2f} s, {cells / t_omp:,.0f} cells/s")
    local, t_local = timed(lambda: distributed.chart(config, axes=ax, chunk=args.chunk))
    print(f"    in chunks here ({local.threads} threads):   {t_local:.2f} s, {cells / t_local:,.0f} cells/s, "
          f"bit for bit: {same(one, local)}")
    rates = {}
    for workers in (1, 2):
        with dd.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                             dashboard_address=":0") as cluster, dd.Client(cluster) as client:
            distributed.chart(config, axes=[(n, v[:2]) for n, v in ax], client=client)  # warm the workers up
            c, t = timed(lambda: distributed.chart(config, axes=ax, chunk=args.chunk, client=client))
            rates[workers] = cells / t
            print(f"    Dask, {workers} worker(s) x 1 thread:     {t:.2f} s, {cells / t:,.0f} cells/s, "
                  f"bit for bit: {same(one, c)}")
            if workers == 1:
                tiny = [("cma", ax[0][1][:args.tasks]), ("damping_sum", ax[1][1][:1])]
                _, t_here = timed(lambda: distributed.chart(config.override("sweep.threads=1"), axes=tiny, chunk=1))
                _, t_dask = timed(lambda: distributed.chart(config, axes=tiny, chunk=1, client=client))
                overhead = (t_dask - t_here) / (2 * args.tasks)  # two passes: grid bounds, then cells
    print(f"    2 workers / 1 worker: {rates[2] / rates[1]:.2f}; 2 workers / OpenMP one call: "
          f"{rates[2] / (cells / t_omp):.2f}")
    print(f"(2) Dask per-task overhead: {1e3 * overhead:.2f} ms per task "
          f"({args.tasks} one-cell chunks, two passes, on 1 worker, less the same tasks here)")
    per_cell = 1 / rates[1]
    print(f"    per cell on one worker thread: {1e6 * per_cell:.2f} us")


if __name__ == "__main__":
    main()
