#!/usr/bin/env python3
"""A probability-of-stability run on the default DiPTE case (docs/uq.md), against a plain
Python loop over the existing point API (ModelSpec.with_values -> make_pitch_model ->
analyze_point per sample) as the peer, in the same run:

 (1) fixed orbit and atmosphere: C_ma, J and the density scale uncertain (one tabulation for
     every sample): time per sample of dipte.uq (scrambled Sobol, no indices) and of the
     peer loop, their ratio, and the time 10^6 samples take (measured at --samples and
     extrapolated linearly: the cost per sample is constant once the table is built);
 (2) with solar activity F10.7 uncertain too: every sample has its own density profile and
     so its own orbit tabulation, which is the cost; the same figures.
Both methods evaluate the same samples; their phi agree to the fast path's accuracy (each
grid is designed for its own points), which is checked.

 (0) with --million: the run of (1) with 16 x 2^16 = 1,048,576 Sobol samples (the first
     16-scrambling balanced size >= 10^6), measured, not extrapolated: wall and CPU time,
     samples per second, P(Hill stable) with its interval; with --dask-workers N the same run
     again in chunks on a LocalCluster of N one-thread worker processes, checked bit for bit.
     The machine's load average is printed with every figure (it is shared with other jobs).

    .venv/bin/python benchmarks/bench_uq.py [--samples 65536] [--solar-samples 1024] [--peer 200]
    .venv/bin/python benchmarks/bench_uq.py --million [--dask-workers 2] [--skip-peer]
"""
from __future__ import annotations

import argparse
import os
import resource
import time

import numpy as np

import dipte
from dipte import _core, uq

INPUTS = [uq.distribution("cma", "normal", mean=-1.635, std=0.2),
          uq.distribution("inertia", "truncated_normal", mean=0.042, std=0.0042, low=0.03, high=0.055),
          uq.distribution("density_scale", "lognormal", median=1.0, log_std=0.3)]
SOLAR = uq.distribution("f107", "uniform", low=70.0, high=250.0)


def peer(names, values):
    """The point API one sample at a time: a spec per sample (with its solar profile when
    f107 is an input), its model, the fast Floquet result."""
    base = _core.ModelSpec()
    phi, estimate = np.empty(len(values)), np.empty(len(values))
    for i, row in enumerate(values):
        given = dict(zip(names, map(float, row)))
        spec = base
        if "f107" in given:
            spec = spec.with_options(profile=_core.solar_profile(given.pop("f107")))
        model = _core.make_pitch_model(spec.with_values(**given))
        f = dipte.analyze_point(model)
        phi[i], estimate[i] = f.phi, f.error_estimate
    return phi, estimate


def measure(inputs, samples, peer_samples, label, **sweep):
    r = uq.probability_of_stability(inputs, samples=samples, indices=False, seed=1, **sweep)
    s = r.summary
    per = s["seconds"] / samples
    take = r.samples[:peer_samples]
    start = time.perf_counter()
    phi, estimate = peer(r.names, take)
    per_peer = (time.perf_counter() - start) / len(take)
    dipte_phi = r.results["phi"][:peer_samples]
    # Each path has its own step grid (dipte.uq's is designed for all its samples, the peer's
    # for one), so they agree to their accuracy, not bit for bit: checked at 1e-6 of
    # max(1, |phi|) (a wrong sample is off by far more); how many differences lie within
    # twice the sum of the two Richardson estimates is printed beside it.
    diff = np.abs(dipte_phi - phi)
    bound = 2 * (r.results["error_estimate"][:peer_samples] + estimate)
    worst = float(np.max(diff / np.maximum(1.0, np.abs(phi))))
    p = s["probability"]["hill_stable"]
    print(f"{label}:")
    print(f"  dipte.uq: {samples} samples in {s['seconds']:.2f} s = {1e6 * per:.2f} us per sample "
          f"({s['tabulations']} tabulations, {s['threads']} threads); P(Hill stable) = {p['estimate']:.4f} "
          f"[{p['low']:.4f}, {p['high']:.4f}]")
    print(f"  10^6 samples: {per * 1e6:.0f} s = {per * 1e6 / 3600:.2f} h (extrapolated from {samples})")
    print(f"  peer (Python loop over analyze_point): {1e6 * per_peer:.1f} us per sample over {len(take)} samples")
    print(f"  ratio peer / dipte.uq: {per_peer / per:.1f}x")
    checked = np.isfinite(bound)
    print(f"  max |delta phi| / max(1, |phi|) against the peer: {worst:.1e} (must be <= 1e-6); within 2 x (sum "
          f"of the error estimates) at {int(np.sum(diff[checked] <= bound[checked]))} of {int(checked.sum())} samples")
    assert worst <= 1e-6, worst


def load() -> str:
    """The 1, 5 and 15 min load averages: other jobs share this machine's cores."""
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def cpu_seconds() -> float:
    """CPU time [s] of this process, every thread (the engine's OpenMP threads included)."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def million(dask_workers: int) -> None:
    """(0): 1,048,576 samples of run (1), measured."""
    samples = 16 * 2 ** 16
    print(f"(0) {samples:,} Sobol samples, C_ma, J, density scale uncertain, default DiPTE case "
          f"(before: {load()})")
    cpu = cpu_seconds()
    r = uq.probability_of_stability(INPUTS, samples=samples, indices=False, seed=1)
    cpu = cpu_seconds() - cpu
    s = r.summary
    p = s["probability"]["hill_stable"]
    a = s["probability"]["asymptotically_stable"]
    print(f"  wall {s['seconds']:.1f} s, CPU {cpu:.1f} s on {s['threads']} threads: {samples / s['seconds']:,.0f} "
          f"samples/s wall, {samples / cpu:,.0f} samples per CPU-second ({1e6 * cpu / samples:.2f} CPU-us per "
          f"sample); {s['tabulations']} tabulation(s) (after: {load()})")
    print(f"  P(Hill stable) = {p['estimate']:.5f} [{p['low']:.5f}, {p['high']:.5f}] ({p['interval']}); "
          f"P(asymptotically stable) = {a['estimate']:.5f} [{a['low']:.5f}, {a['high']:.5f}]")
    if dask_workers:
        import distributed as dd
        from dipte import distributed
        with dd.LocalCluster(n_workers=dask_workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                             dashboard_address=":0") as cluster, dd.Client(cluster) as client:
            engine = distributed.points_engine(_core.Config(), client=client)
            c = uq.probability_of_stability(INPUTS, samples=samples, indices=False, seed=1, engine=engine)
        same = all(np.array_equal(c.results[k], r.results[k], equal_nan=True) for k in r.results
                   if isinstance(r.results[k], np.ndarray))
        q = c.summary["probability"]["hill_stable"]
        print(f"  on a LocalCluster of {dask_workers} worker process(es) x 1 thread, chunks of "
              f"{distributed.CHUNK_CELLS} samples: wall {c.summary['seconds']:.1f} s "
              f"({samples / c.summary['seconds']:,.0f} samples/s), P(Hill stable) = {q['estimate']:.5f}; "
              f"bit for bit the one-call run: {same} ({load()})")
        assert same


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=16 * 4096, help="samples of run (1), 16 x a power of two")
    ap.add_argument("--solar-samples", type=int, default=16 * 64, help="samples of run (2), 16 x a power of two")
    ap.add_argument("--peer", type=int, default=200, help="samples the peer loop evaluates")
    ap.add_argument("--million", action="store_true", help="run (0), the measured 1,048,576-sample run")
    ap.add_argument("--dask-workers", type=int, default=0, help="with --million: repeat it on N local workers")
    ap.add_argument("--skip-peer", action="store_true", help="with --million: only run (0)")
    args = ap.parse_args()
    print(f"dipte {dipte.__version__}, fast-path kernel {dipte.floquet.fast_path_isa()}, {os.cpu_count()} CPUs, {load()}")
    if args.million:
        million(args.dask_workers)
        if args.skip_peer:
            return
    measure(INPUTS, args.samples, args.peer, "(1) C_ma, J, density scale uncertain (one tabulation)")
    measure(INPUTS + [SOLAR], args.solar_samples, min(args.peer, 50),
            "(2) and solar activity F10.7 (one tabulation per sample)")
    measure(INPUTS + [SOLAR], args.solar_samples, min(args.peer, 50),
            "(2') the same without the error estimate (sweep.error_estimate = false: no 2h and 4h tables)",
            fast=_core.FastOptions(0.05, 1000, False))


if __name__ == "__main__":
    main()
