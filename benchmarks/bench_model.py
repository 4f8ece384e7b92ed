#!/usr/bin/env python3
"""The one-model targets, measured in one run:

 (1) the fast chart cell with the gravity-gradient term against the same chart without it
     (the aerodynamics-only model), 1 thread, with and without the error estimate
     (targets from the previous engine on this machine's kind: 3.7 us without, 6.4 us with);
 (2) one stability-margin evaluation, one propagation on a table shared by the whole search
     (the cost per value: a stepped stable_bands search over w, time / its evaluations),
     against the way margins were evaluated before: a new model, step grid and table per
     evaluation (floquet_fast on with_parameter), at the same FastOptions (the margins'
     default). The whole C_ma margin both ways: the engine's search on the rotation number
     (guaranteed: bisection on rho's band, dipte/margin.hpp) against the old scan of |phi| - 1
     in 200 steps each way and bisection. The roots of both ways are printed with their
     difference (matched accuracy).

    .venv/bin/python benchmarks/bench_model.py [--n 500] [--repeat 5]
"""
from __future__ import annotations

import argparse
import statistics
import time

import dipte

FAST = dipte.floquet.FastOptions()  # the margins' default (MarginOptions.fast)


def cell_time(n, repeat, gravity_gradient, estimate):
    axes = [dipte.axis("cma", -10, 0, n), dipte.axis("damping_sum", -50, 0, n)]
    fast = dipte.floquet.FastOptions(0.05, 1000, estimate)
    runs = [dipte.stability_chart(axes, threads=1, fast=fast, gravity_gradient=gravity_gradient)
            for _ in range(repeat)]
    return statistics.median(r.seconds for r in runs) / n**2, runs[0].steps_per_period


def rebuilt_margin(model, parameter, span, steps, xtol=1e-12):
    """The search as the engine made it before: scan outwards for a sign change of |phi| - 1,
    then bisect, with a new model, step grid and table for every evaluation."""
    value = {"cma": model.coefficients.cma}[parameter]
    g = lambda x: abs(dipte.analyze_point(dipte.floquet.ModelSystem(dipte.model.with_parameter(model, parameter, x)), "fast", fast=FAST).phi) - 1
    g0, roots, evaluations = g(value), [], 1
    for direction in (-1, 1):
        prev_x, prev_g = value, g0
        for k in range(1, steps + 1):
            x = value + direction * span * k / steps
            gx = g(x)
            evaluations += 1
            if (gx > 0) != (prev_g > 0):
                lo, hi, glo = prev_x, x, prev_g
                while abs(hi - lo) > xtol * abs(value):
                    mid = 0.5 * (lo + hi)
                    gm = g(mid)
                    evaluations += 1
                    if (gm > 0) == (glo > 0):
                        lo, glo = mid, gm
                    else:
                        hi = mid
                roots.append(0.5 * (lo + hi))
                break
            prev_x, prev_g = x, gx
    return roots, evaluations


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()

    print(f"(1) DiPTE chart C_ma in [-10, 0] x w in [-50, 0], {args.n} x {args.n}, 1 thread, "
          f"kernel {dipte.floquet.fast_path_isa()}, medians of {args.repeat}")
    for estimate in (False, True):
        aero, s_aero = cell_time(args.n, args.repeat, False, estimate)
        gg, s_gg = cell_time(args.n, args.repeat, True, estimate)
        print(f"    error estimate {'on ' if estimate else 'off'}: aerodynamics only {aero * 1e6:.2f} us "
              f"({s_aero} steps/orbit), with gravity gradient {gg * 1e6:.2f} us ({s_gg} steps/orbit), "
              f"ratio {gg / aero:.2f}   (previous engine: {'6.4' if estimate else '3.7'} us)")

    model = dipte.make_model(forcing="none", gravity_gradient=False)
    steps = 200  # the old scan's steps each way
    # The cost per value: time / evaluations of stable_bands searches, over w (b quadratic in
    # it: a stepped search) and over C_ma (affine: bisection on rho's band).
    def per_value_of(parameter, lo, hi):
        runs = [_timed_result(lambda: dipte.floquet.stable_bands(model, parameter, lo, hi, fast=FAST))
                for _ in range(args.repeat)]
        return statistics.median(t / r.evaluations for t, r in runs), runs[0][1].evaluations
    per_value, w_evaluations = per_value_of("damping_sum", -60.0, 40.0)
    per_value_cma, cma_evaluations = per_value_of("cma", -12.0, -0.3)
    one_old = statistics.median(_timed(lambda k=k: dipte.analyze_point(dipte.floquet.ModelSystem(
        dipte.model.with_parameter(model, "cma", -1.635 + 1e-3 * k)), "fast", fast=FAST)) for k in range(4 * args.repeat))
    # The whole C_ma margin both ways (same FastOptions, same xtol).
    new_time = statistics.median(_timed(lambda: dipte.stability_margin(model, "cma", 1.0, fast=FAST))
                                 for _ in range(args.repeat))
    new = dipte.stability_margin(model, "cma", 1.0, fast=FAST)
    t0 = time.perf_counter()
    old_roots, evaluations = rebuilt_margin(model, "cma", 1.0, steps)
    old_time = time.perf_counter() - t0
    print(f"(2) margin: {per_value * 1e6:.1f} us per parameter value on the shared table (stepped search over w "
          f"in [-60, 40], {w_evaluations} evaluations) against {one_old * 1e3:.2f} ms per value rebuilt, "
          f"ratio {one_old / per_value:,.0f}   (target >= 100); C_ma in [-12, -0.3] (bisection, kLanes values per "
          f"round, {cma_evaluations} evaluations): {per_value_cma * 1e6:.1f} us per value, ratio {one_old / per_value_cma:,.0f}")
    print(f"    the whole C_ma margin (+-1, xtol 1e-12; guaranteed {new.guaranteed}): {new_time * 1e3:.1f} ms against "
          f"{old_time:.2f} s for the old scan ({steps} steps each way) and bisection, rebuilt per evaluation "
          f"({evaluations} evaluations), ratio {old_time / new_time:,.0f}")
    print(f"    roots: shared table {new.below:.12f} / {new.above:.12f}; rebuilt {old_roots[0]:.12f} / "
          f"{old_roots[1]:.12f}; |difference| <= {max(abs(new.below - old_roots[0]), abs(new.above - old_roots[1])):.1e}")


def _timed(fn):
    return _timed_result(fn)[0]


def _timed_result(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


if __name__ == "__main__":
    main()
