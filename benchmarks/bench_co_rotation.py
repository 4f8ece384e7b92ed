#!/usr/bin/env python3
"""The co-rotating atmosphere's cost (target: on at most 10 % slower than off):

 (1) the frozen-orbit chart cell (C_ma x w, 1 thread, the tabulation included in the chart's
     time), co-rotation on against off, runs alternating, medians of --repeat;
 (2) a chart over an orbit axis (apogee_km x C_ma), where every apogee re-tabulates the
     orbit's functions, on against off.

    .venv/bin/python benchmarks/bench_co_rotation.py [--n 400] [--repeat 7]
"""
from __future__ import annotations

import argparse
import statistics

import dipte


def chart_seconds(axes, co_rotating):
    return dipte.stability_chart(axes, threads=1, co_rotating=co_rotating).seconds


def compare(label, axes, cells, repeat):
    on, off = [], []
    for _ in range(repeat):  # alternating, so that a change of load hits both
        on.append(chart_seconds(axes, True))
        off.append(chart_seconds(axes, False))
    m_on, m_off = statistics.median(on), statistics.median(off)
    print(f"{label}: on {m_on / cells * 1e6:.3f} us/cell, off {m_off / cells * 1e6:.3f} us/cell, "
          f"on/off = {m_on / m_off:.3f} (target <= 1.10); medians of {repeat}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=400)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    n = args.n
    compare(f"frozen-orbit chart {n} x {n}", [dipte.axis("cma", -10, 0, n), dipte.axis("damping_sum", -50, 0, n)],
            n * n, args.repeat)
    m = max(n // 20, 4)
    compare(f"orbit-axis chart {m} apogees x {n} C_ma",
            [dipte.axis("apogee_km", 600, 800, m), dipte.axis("cma", -10, 0, n)], m * n, args.repeat)


if __name__ == "__main__":
    main()
