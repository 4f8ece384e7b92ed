#!/usr/bin/env python3
"""What the rotation number costs a chart cell (target: at most 15 % more).

The fast path counts the zeros of beta in both columns of the Hill monodromy on every step
(docs/model.md, "Rotation number"); nothing switches that off, so the cost is measured
against a build from before the change: two dipte_sweep executables run the same chart on
one thread, alternately, and the medians of their CPU times (user seconds, less sensitive to
other work on the machine than wall time) are compared. Both build the same embedded
defaults, so the fixed cost (profile, fit, tables) is in both.

    git worktree add /tmp/base d47a009          # the commit before the rotation number
    cmake -S /tmp/base -B /tmp/base/build -G Ninja -DCMAKE_BUILD_TYPE=Release && \\
        cmake --build /tmp/base/build --target dipte_sweep
    .venv/bin/python benchmarks/bench_rotation_cost.py --base /tmp/base/build/cpp/apps/dipte_sweep \\
        --new build/cpp/cpp/apps/dipte_sweep [--n 600] [--repeat 7]
"""
from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import tempfile


def cpu_seconds(binary: str, n: int, out: str) -> float:
    """User CPU seconds of one dipte_sweep run of an n x n C_ma x w chart on one thread."""
    axes = (f"sweep.axes=[{{name='cma',start=-10.0,stop=0.0,num={n},scale='linear'}},"
            f"{{name='damping_sum',start=-50.0,stop=0.0,num={n},scale='linear'}}]")
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    subprocess.run([binary, "--quiet", "--threads", "1", "--set", axes, "--npz", out], check=True)
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", required=True, help="dipte_sweep built before the rotation number")
    ap.add_argument("--new", required=True, help="dipte_sweep built now")
    ap.add_argument("--n", type=int, default=600, help="cells per axis [-] (default 600)")
    ap.add_argument("--repeat", type=int, default=7, help="runs of each, alternating [-] (default 7)")
    args = ap.parse_args()
    times = {"base": [], "new": []}
    with tempfile.TemporaryDirectory() as scratch:
        for _ in range(args.repeat):
            for which in ("base", "new"):
                times[which].append(cpu_seconds(getattr(args, which), args.n, os.path.join(scratch, f"{which}.npz")))
    base, new = statistics.median(times["base"]), statistics.median(times["new"])
    cells = args.n ** 2
    print(f"{args.n} x {args.n} DiPTE chart, 1 thread, medians of {args.repeat} alternating runs (CPU seconds):")
    print(f"  before the rotation number: {base:.3f} s ({base / cells * 1e6:.2f} us per cell)")
    print(f"  with it:                    {new:.3f} s ({new / cells * 1e6:.2f} us per cell)")
    print(f"  cost of rho: {100 * (new / base - 1):+.1f} %   (target <= +15 %); load {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
