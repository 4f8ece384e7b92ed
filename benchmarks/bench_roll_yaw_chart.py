#!/usr/bin/env python3
"""The roll-yaw chart's cost per cell against a pitch chart's of the same cells, and the roll-yaw
fast path against scipy solving the same 4 x 4 variational system at matched accuracy.

 (1) Charts over inertia_zz x C_ma (--n x --n cells about the default vehicle, the DiPTE orbit)
     on 1 thread, in the same run: the pitch chart (dipte.stability_chart, the fast path at its
     defaults), the roll-yaw chart (dipte.floquet.roll_yaw_chart, the fast path at its defaults, about the
     periodic motion and about alpha = 0) and the chart with both (stability_chart(...,
     roll_yaw=True)). Per-cell times are medians of --repeat runs of the engine's own wall time
     (Chart.seconds, the roll-yaw chart's 'seconds'); the ratio roll-yaw / pitch is printed
     beside the target (at most 10).
 (2) A few cells about alpha = 0: scipy's DOP853 on x' = A(t) x with A(t) from the engine
     (dipte._core.roll_yaw_matrix_at: the same coefficients, so only the integration differs),
     at the loosest rtol of 1e-8 ... 1e-13 whose max entry error of the scaled monodromy against
     CVODE at rtol 1e-13 is within the fast path's own error there; time per cell against the
     fast path's (roll_yaw(model, path="fast")), both medians of --repeat runs.

The machine may be shared: the figures are noisy, and the medians are the figures to quote.

Measured (--n 12 --repeat 3, one thread, on a 2-core machine shared with other jobs, whose load
moved the absolute figures by up to 3 times between runs; the ratios are steadier):
  pitch cell 55 us (lightly loaded) / 170 us (loaded);
  roll-yaw about alpha = 0: 0.34 ms / 0.77 ms, ratio 6 / 4.5 (before the chart's shared grid and
  table: 6.3 ms, ratio 111);
  roll-yaw about the periodic motion: 30 ms / 76 ms, ratio 550 / 450 (before: 58.5 ms, ratio
  1034), about 90 % of it the per-cell Newton shooting of the periodic motion (perf);
  (2): the fast path 4.5 ms a point (its own grid; 13 ms loaded), scipy DOP853 at rtol 1e-12
  1.5 to 1.9 times that.

    .venv/bin/python benchmarks/bench_roll_yaw_chart.py [--n 8] [--repeat 5]
"""
from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np
from scipy.integrate import solve_ivp

import dipte
from dipte import _core


def axes(n: int, spec):
    izz = spec.vehicle.inertia_zz
    return [dipte.chart.SweepAxis("inertia_zz", list(np.linspace(0.95 * izz, 1.05 * izz, n))),
            dipte.chart.SweepAxis("cma", list(np.linspace(-6.0, -0.5, n)))]


def scaled(monodromy, period):
    w = 2 * math.pi / period
    d = np.array([1, 1, w, w])
    return monodromy / d[:, None] * d[None, :]


def scipy_monodromy(model, rtol):
    period = model.period

    def rhs(t, y):
        a = _core.roll_yaw_matrix_at(model, t)
        return (a @ y.reshape(4, 4)).ravel()

    sol = solve_ivp(rhs, (0, period), np.eye(4).ravel(), method="DOP853", rtol=rtol, atol=rtol * 1e-2)
    return sol.y[:, -1].reshape(4, 4)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=8, help="cells along each axis")
    parser.add_argument("--repeat", type=int, default=5, help="runs per timing (the median is printed)")
    args = parser.parse_args()
    spec = dipte.ModelSpec()
    chart_axes = axes(args.n, spec)
    cells = args.n * args.n

    pitch, both, roll = [], [], {"periodic_motion": [], "alpha_zero": []}
    for _ in range(args.repeat):
        pitch.append(dipte.stability_chart(chart_axes, model=spec, threads=1).seconds / cells)
        for reference in roll:
            roll[reference].append(dipte.floquet.roll_yaw_chart(chart_axes, spec, reference=reference, threads=1)["seconds"]
                                   / cells)
        both.append(dipte.stability_chart(chart_axes, model=spec, threads=1, roll_yaw=True).seconds / cells)
    p = statistics.median(pitch)
    print(f"(1) {args.n} x {args.n} cells over inertia_zz x cma, 1 thread, medians of {args.repeat} runs")
    print(f"    pitch chart (fast path):                 {1e6 * p:10.1f} us per cell")
    for reference, times in roll.items():
        r = statistics.median(times)
        print(f"    roll-yaw chart (fast, {reference:15s}): {1e6 * r:10.1f} us per cell, "
              f"ratio to pitch {r / p:8.1f} (target <= 10)")
    b = statistics.median(both)
    print(f"    stability_chart(roll_yaw=True):          {1e6 * b:10.1f} us per cell, ratio to pitch {b / p:8.1f}")

    print("(2) scipy DOP853 on the same 4 x 4 system about alpha = 0 (A(t) from the engine), matched accuracy")
    for izz_scale, cma in [(1.0, -1.635), (1.03, -4.0), (0.97, -0.8)]:
        s = dipte.ModelSpec(vehicle=dipte.model.Vehicle(inertia_zz=izz_scale * spec.vehicle.inertia_zz),
                            coefficients=dipte.model.AeroCoefficients(cma=cma))
        model = dipte.model.make_pitch_model(s)
        reference = dipte.floquet.roll_yaw(model, reference="alpha_zero",
                                   integrator=dipte.pitch.IntegratorOptions("adams", 1e-13, 1e-15, 1000000))
        fast_times, fast = [], None
        for _ in range(args.repeat):
            start = time.perf_counter()
            fast = dipte.floquet.roll_yaw(model, reference="alpha_zero", path="fast")
            fast_times.append(time.perf_counter() - start)
        error_fast = np.abs(scaled(fast.monodromy, model.period) - scaled(reference.monodromy, model.period)).max()
        target = max(error_fast, fast.error_estimate)
        chosen = None
        for rtol in [1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13]:
            m = scipy_monodromy(model, rtol)
            error = np.abs(scaled(m, model.period) - scaled(reference.monodromy, model.period)).max()
            if error <= target:
                chosen = (rtol, error)
                break
        f = statistics.median(fast_times)
        if chosen is None:
            print(f"    I_zz x {izz_scale}, C_ma {cma}: fast {1e3 * f:.2f} ms (error {error_fast:.1e}); "
                  f"scipy reached no rtol down to 1e-13 within {target:.1e}")
            continue
        times = []
        for _ in range(max(1, args.repeat // 2)):
            start = time.perf_counter()
            scipy_monodromy(model, chosen[0])
            times.append(time.perf_counter() - start)
        sc = statistics.median(times)
        print(f"    I_zz x {izz_scale}, C_ma {cma}: fast {1e3 * f:8.2f} ms (error {error_fast:.1e}, estimate "
              f"{fast.error_estimate:.1e}); scipy rtol {chosen[0]:.0e} {1e3 * sc:8.1f} ms (error {chosen[1]:.1e}); "
              f"scipy / fast {sc / f:6.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
