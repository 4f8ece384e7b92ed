#!/usr/bin/env python3
"""The stability-chart targets, measured against peers in the same run:

 (1) per cell >= 10,000x faster than scipy solve_ivp (DOP853) on the same DiPTE Hill
     monodromy at the same accuracy: scipy's rtol is the loosest of 1e-10, 1e-11, 1e-12
     whose error (against CVODE at rtol 1e-12) is no larger than dipte's; dipte's time per
     cell is without the error estimate, which scipy does not compute (with it: 1.5x);
 (2) a 1000 x 1000 DiPTE chart in <= 30 s on this machine (2 threads);
 (3) 2-thread speedup >= 1.8;
 (4) max |delta phi| <= 1e-7 against the CVODE path at rtol 1e-12 on random cells.
Also the Mathieu chart's time per cell beside the DiPTE one.

    .venv/bin/python benchmarks/bench_sweep.py [--n 1000] [--repeat 5] [--samples 50]

Medians of --repeat runs where a timing is repeated; every figure is printed with its target.
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

import dipte

CMA, W = (-10.0, 0.0), (-50.0, 0.0)


def chart(n, threads, **kw):
    return dipte.stability_chart([dipte.axis("cma", *CMA, n), dipte.axis("damping_sum", *W, n)], threads=threads, **kw)


def per_cell_with_isa(isa, n, repeat):
    """Per-cell time (1 thread, with the error estimate) of the kernel built for `isa`, in a
    fresh process with DIPTE_SIMD set (the choice is made once per process)."""
    code = (f"import statistics, dipte; from bench_sweep import chart; "
            f"print(dipte.floquet.fast_path_isa(), statistics.median(chart({n}, 1).seconds for _ in range({repeat})) / {n * n})")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, "DIPTE_SIMD": isa}, cwd=os.path.dirname(os.path.abspath(__file__)))
    if out.returncode != 0:
        return None  # not supported by this CPU or build
    name, seconds = out.stdout.split()
    return float(seconds) if name == isa else None


def scipy_phi(model, rtol):
    """The same Hill monodromy by DOP853; b(t) from the engine's coefficients."""
    def rhs(t, y):
        b = model.at_times(np.array([t])).hill[0]
        return [y[1], -b * y[0], y[3], -b * y[2]]
    r = solve_ivp(rhs, (0, model.period), [1, 0, 0, 1], method="DOP853", rtol=rtol, atol=rtol * 1e-2)
    return 0.5 * (r.y[0, -1] + r.y[3, -1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000, help="chart size n x n for target (2)")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--samples", type=int, default=50, help="random cells for target (4)")
    args = ap.parse_args()
    rng = np.random.default_rng(2026)

    # (4) accuracy on random cells of the default chart range, against CVODE rtol 1e-12.
    cells = np.column_stack([rng.uniform(*CMA, args.samples), rng.uniform(*W, args.samples)])
    # The random cells on one chart that also spans the full range (so its step grid is
    # the one the full chart uses).
    axes = [dipte.chart.SweepAxis("cma", sorted(set(cells[:, 0]) | {CMA[0], CMA[1]})),
            dipte.chart.SweepAxis("damping_sum", sorted(set(cells[:, 1]) | {W[0], W[1]}))]
    fast = dipte.stability_chart(axes, threads=2)
    ci = {v: i for i, v in enumerate(axes[0].values)}
    wi = {v: i for i, v in enumerate(axes[1].values)}
    errors, t_cvode = [], []
    for c, w in cells:
        model = dipte.make_model(coefficients=dipte.model.AeroCoefficients(cmq=w, cmadot=0.0, cma=c), forcing="none")
        t0 = time.perf_counter()
        ref = dipte.analyze_point(model, "cvode").phi
        t_cvode.append(time.perf_counter() - t0)
        errors.append(abs(fast.phi[ci[c], wi[w]] - ref) / max(1.0, abs(ref)))
    max_err = max(errors)

    # (1) scipy DOP853 per cell at the accuracy dipte reaches, on a few of the same cells.
    for rtol in (1e-10, 1e-11, 1e-12):
        t_scipy, err_scipy = [], []
        for c, w in cells[:3]:
            model = dipte.make_model(coefficients=dipte.model.AeroCoefficients(cmq=w, cmadot=0.0, cma=c), forcing="none")
            ref = dipte.analyze_point(model, "cvode").phi
            t0 = time.perf_counter()
            phi = scipy_phi(model, rtol)
            t_scipy.append(time.perf_counter() - t0)
            err_scipy.append(abs(phi - ref) / max(1.0, abs(ref)))
        if max(err_scipy) <= max_err:
            break
    scipy_rtol = rtol

    # (3) threads, on a 500 x 500 chart (with the error estimate, as charts run by default);
    # 1- and 2-thread runs alternate so that a slow spell of the machine hits both.
    t1s, t2s = [], []
    for _ in range(args.repeat):
        t1s.append(chart(500, 1).seconds)
        t2s.append(chart(500, 2).seconds)
    t1, t2 = statistics.median(t1s), statistics.median(t2s)
    t1_plain = statistics.median(chart(500, 1, fast=dipte.floquet.FastOptions(error_estimate=False)).seconds
                                 for _ in range(args.repeat))

    # (2) the big chart.
    big = chart(args.n, 2)
    per_cell_1 = t1 / 500**2
    per_cell_plain = t1_plain / 500**2

    mathieu = statistics.median(
        dipte.chart.mathieu_chart([dipte.axis("a", 0, 20, 300), dipte.axis("q", 0, 10, 300)], threads=1).seconds
        for _ in range(args.repeat)) / 300**2
    m_est = np.nanmax(dipte.chart.mathieu_chart([dipte.axis("a", 0, 20, 300), dipte.axis("q", 0, 10, 300)]).error_estimate)

    isas = {isa: per_cell_with_isa(isa, 200, args.repeat) for isa in ("baseline", "avx2", "avx512")}

    s_cell = statistics.median(t_scipy)
    defaults = dipte.floquet.FastOptions()
    print(f"DiPTE chart, C_ma in {CMA} x w in {W}, fast path (theta {defaults.theta:g}, >= {defaults.min_steps} steps/orbit, "
          f"{big.steps_per_period} steps/orbit, with Richardson estimate), kernel {dipte.floquet.fast_path_isa()}")
    print(f"(1) per cell, 1 thread: dipte {per_cell_plain * 1e6:.1f} us (|dphi| <= {max_err:.1e}; "
          f"{per_cell_1 * 1e6:.1f} us with the error estimate); scipy DOP853 rtol {scipy_rtol:g}: "
          f"{s_cell * 1e3:.0f} ms (|dphi| <= {max(err_scipy):.1e}); CVODE rtol 1e-12: "
          f"{statistics.median(t_cvode) * 1e3:.1f} ms")
    print(f"    ratio scipy / dipte = {s_cell / per_cell_plain:,.0f}   (target >= 10,000; "
          f"{s_cell / per_cell_1:,.0f} counting dipte's error estimate)")
    print(f"(2) {args.n} x {args.n} chart on 2 threads: {big.seconds:.1f} s   (target <= 30 s)"
          f"; max error estimate {np.nanmax(big.error_estimate):.1e}")
    print(f"(3) 500 x 500 chart: 1 thread {t1:.3f} s, 2 threads {t2:.3f} s, speedup {t1 / t2:.2f}   (target >= 1.8)")
    print(f"(4) max |delta phi| vs CVODE rtol 1e-12 on {args.samples} random cells: {max_err:.1e}   (target <= 1e-7)")
    print(f"Mathieu chart (a in [0, 20] x q in [0, 10]): {mathieu * 1e6:.2f} us per cell on 1 thread "
          f"(DiPTE {per_cell_1 * 1e6:.1f} us); max error estimate {m_est:.1e}")
    print("Kernel per instruction set (same bits; 1 thread, with the estimate, 200 x 200): " + ", ".join(
        f"{isa} {t * 1e6:.2f} us" if t else f"{isa} not supported here" for isa, t in isas.items()))


if __name__ == "__main__":
    main()
