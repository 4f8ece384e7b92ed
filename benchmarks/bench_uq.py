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

    .venv/bin/python benchmarks/bench_uq.py [--samples 65536] [--solar-samples 1024] [--peer 200]
"""
from __future__ import annotations

import argparse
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=16 * 4096, help="samples of run (1), 16 x a power of two")
    ap.add_argument("--solar-samples", type=int, default=16 * 64, help="samples of run (2), 16 x a power of two")
    ap.add_argument("--peer", type=int, default=200, help="samples the peer loop evaluates")
    args = ap.parse_args()
    print(f"dipte {dipte.__version__}, fast-path kernel {dipte.fast_path_isa()}")
    measure(INPUTS, args.samples, args.peer, "(1) C_ma, J, density scale uncertain (one tabulation)")
    measure(INPUTS + [SOLAR], args.solar_samples, min(args.peer, 50),
            "(2) and solar activity F10.7 (one tabulation per sample)")
    measure(INPUTS + [SOLAR], args.solar_samples, min(args.peer, 50),
            "(2') the same without the error estimate (sweep.error_estimate = false: no 2h and 4h tables)",
            fast=_core.FastOptions(0.05, 1000, False))


if __name__ == "__main__":
    main()
