#!/usr/bin/env python3
"""Speed of the elliptic-basis fit: a 502-sample, 20-harmonic sncn fit of log
rho(t) with the m search, beside numpy.linalg.lstsq on the same design matrix.

    .venv/bin/python benchmarks/bench_fit.py [--repeat 7]

Prints medians of --repeat runs. The numpy figure is one least-squares solve (SVD) on Z
as the engine builds it at the chosen m; the engine's fixed-m figure builds Z (Jacobi
functions) and solves by column-pivoted QR, so the two fixed-m numbers compare the same
work plus Z's construction.
"""
from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import dipte


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    orbit = dipte.Orbit.from_altitudes_km(700, 200)
    s = dipte.orbit.sample_orbit(orbit, dipte.orbit.DensityProfile.embedded())
    T = orbit.period
    fit = dipte.fit.fit_basis(s.time, s.density, T)
    Z = fit.series.basis_matrix(s.time)
    g = np.log(s.density)

    search = median_time(lambda: dipte.fit.fit_basis(s.time, s.density, T), args.repeat)
    fixed = median_time(lambda: dipte.fit.fit_basis(s.time, s.density, T, m=fit.series.m, search_m=False),
                        args.repeat)
    lstsq = median_time(lambda: np.linalg.lstsq(Z, g, rcond=None), args.repeat * 5)
    print(f"design matrix {Z.shape[0]} x {Z.shape[1]} (sncn, H = 20, log target), best m = {fit.series.m:.6f}")
    print(f"dipte fit with m search ({fit.fits_evaluated} solves): {search * 1e3:8.2f} ms")
    print(f"dipte fit at fixed m (build Z + QR):       {fixed * 1e3:8.3f} ms")
    print(f"numpy.linalg.lstsq on the same Z:          {lstsq * 1e3:8.3f} ms")
    print(f"ratio numpy lstsq / dipte fixed-m fit:     {lstsq / fixed:8.2f}")


if __name__ == "__main__":
    main()
