#!/usr/bin/env python3
"""Speed of the pitch simulation: the DiPTE default run (exact source, kepler
forcing, 50 orbits from 2 deg, rtol 1e-10, atol 1e-12, 400 outputs per orbit) by dipte
(CVODE Adams in C++) beside scipy's solve_ivp DOP853 on the same equation (right-hand
side from the same engine coefficients, one call per evaluation), same tolerances.

    .venv/bin/python benchmarks/bench_pitch.py [--orbits 50] [--repeat 3]

Prints medians, the ratio, and how far apart the two final angles are.
"""
from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np
from scipy.integrate import solve_ivp

import dipte


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--orbits", type=float, default=50.0)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    model = dipte.make_model()
    times = dipte.orbit.orbit_time_grid(model.period, args.orbits, 400)
    y0 = [math.radians(2.0), 0.0]

    def ours():
        return dipte._core.simulate_pitch(model, y0[0], y0[1], times)

    def rhs(t, y):
        c = model.at_times(np.array([t]))
        return [y[1], c.damping[0] * y[1] + c.stiffness[0] * y[0] + c.forcing[0]]

    def scipy_run(rtol=1e-10, atol=1e-12):
        return solve_ivp(rhs, (times[0], times[-1]), y0, method="DOP853", t_eval=times,
                         rtol=rtol, atol=atol)

    t_ours, t_scipy = [], []
    for _ in range(args.repeat):
        t0 = time.perf_counter(); h = ours(); t_ours.append(time.perf_counter() - t0)
        t0 = time.perf_counter(); r = scipy_run(); t_scipy.append(time.perf_counter() - t0)
    a, b = statistics.median(t_ours), statistics.median(t_scipy)
    print(f"{args.orbits:g} orbits, {times.size} output times, rtol 1e-10, atol 1e-12 (medians of {args.repeat})")
    print(f"dipte simulate_pitch (CVODE Adams): {a:8.3f} s  ({h.stats.steps} steps)")
    print(f"scipy solve_ivp DOP853:             {b:8.3f} s  ({r.nfev} evaluations)")
    print(f"ratio scipy / dipte:                {b / a:8.1f}")
    # Accuracy at the same tolerances, against scipy at rtol 1e-13 (untimed): the forced
    # near-resonant response amplifies local errors, so the final angle is a strict test.
    ref = scipy_run(1e-13, 1e-15).y[0, -1]
    # The linear response grows by orders of magnitude (1e120 rad after 50 default orbits):
    # errors relative to the reference, angles in 4 significant digits.
    print(f"final alpha: dipte {h.alpha[-1]:.4e} rad, scipy {r.y[0, -1]:.4e} rad, "
          f"reference (DOP853 rtol 1e-13) {ref:.4e} rad")
    scale = max(abs(ref), 1.0)
    print(f"error of the final alpha relative to max(|reference|, 1 rad): dipte {abs(h.alpha[-1] - ref) / scale:.1e}, "
          f"scipy {abs(r.y[0, -1] - ref) / scale:.1e}")


if __name__ == "__main__":
    main()
