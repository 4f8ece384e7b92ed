#!/usr/bin/env python3
"""How accurate the fast path is, and how far its error estimate can be trusted, at given
options: the README's "Floquet analysis" figures come from this script.

On --cells random cells of the default DiPTE chart's range (C_ma in [-10, 0], w in [-50, 0],
the gravity gradient on), for PCHIP and linear-in-log-rho density, with the error estimate
on (phi extrapolated from the h and 2h grids) and off (phi_h alone), it prints:
  - the steps per orbit;
  - max |delta phi| / max(1, |phi|) against the fast path at theta / 8 and 8 x min_steps
    without the estimate (a sixth-order method: ~2.6e5x smaller errors; itself within ~4e-11
    of CVODE at rtol 1e-13, bench_fast_path.py part 2);
  - with the estimate: the largest and the median of |delta phi| / estimate, and in how many
    cells the error exceeded the estimate.

    .venv/bin/python benchmarks/accuracy_fast_path.py [--theta 0.25] [--min-steps 64] [--cells 100]

No timing: this measures numbers, not speed (2 threads; about a second per setting).
"""
from __future__ import annotations

import argparse

import numpy as np

import dipte

CMA, W = (-10.0, 0.0), (-50.0, 0.0)


def main():
    defaults = dipte.floquet.FastOptions()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--theta", type=float, default=defaults.theta, help="max phase advance per step [rad]")
    parser.add_argument("--min-steps", type=int, default=defaults.min_steps, help="at least this many steps per orbit")
    parser.add_argument("--cells", type=int, default=100, help="random cells (seed 99)")
    args = parser.parse_args()
    if args.cells < 1:
        parser.error(f"--cells must be >= 1, got {args.cells}")
    rng = np.random.default_rng(99)
    cells = np.column_stack([rng.uniform(*CMA, args.cells), rng.uniform(*W, args.cells)])
    # The random cells on one chart spanning the full range, so that its step grid (designed
    # for the largest |b| over the chart) is the one a full chart uses.
    axes = [dipte.chart.SweepAxis("cma", sorted(set(cells[:, 0]) | set(CMA))),
            dipte.chart.SweepAxis("damping_sum", sorted(set(cells[:, 1]) | set(W)))]
    index = [{v: i for i, v in enumerate(ax.values)} for ax in axes]

    def on_cells(values):
        return np.array([values[index[0][c], index[1][w]] for c, w in cells])
    for interpolation in ("pchip", "linear"):
        profile = dipte.orbit.DensityProfile.embedded("mean", interpolation)

        def chart(theta, min_steps, estimate):
            return dipte.stability_chart(axes, threads=2, profile=profile,
                                         fast=dipte.floquet.FastOptions(theta, min_steps, estimate))
        ref = on_cells(chart(args.theta / 8, 8 * args.min_steps, False).phi)
        for estimate in (True, False):
            c = chart(args.theta, args.min_steps, estimate)
            err = np.abs(on_cells(c.phi) - ref)
            line = (f"{interpolation:6s} theta {args.theta:g}, min_steps {args.min_steps}, estimate "
                    f"{'on ' if estimate else 'off'}: {c.steps_per_period} steps, max |delta phi| / max(1, |phi|) "
                    f"{(err / np.maximum(1.0, np.abs(ref))).max():.2e}")
            if estimate:
                r = err / on_cells(c.error_estimate)
                line += (f", error / estimate max {r.max():.2f}, median {np.median(r):.3f}, "
                         f"above 1 in {(r > 1).sum()} of {args.cells}")
            print(line, flush=True)


if __name__ == "__main__":
    main()
