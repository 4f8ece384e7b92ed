#!/usr/bin/env python3
"""The fast path against its peers (heyoka's Taylor integrator, scipy's DOP853), at matched
accuracy: every side runs at the loosest setting whose error against one tight reference is
within the same bound, and each ratio is printed beside the error each side reached.

 (1) Mathieu chart, a in [0, 20] x q in [0, 10], 41 x 21 cells, 1 thread. Reference: scipy
     DOP853 at rtol 1e-13 (atol 1e-15) per cell, cross-checked against heyoka at tol 1e-15.
     dipte: the loosest theta of 0.4 ... 0.05 (min_steps 16, the Mathieu default) whose max
     |delta phi| over the grid is <= 5e-9, in each of its modes: without the error estimate
     (phi_h alone; the peers compute no estimate) and with it (phi extrapolated from the h and
     2h grids), the faster one for the ratios; heyoka: taylor_adaptive_batch (batch size 4, its recommended SIMD width on
     this CPU, and 8), the loosest tol of 1e-6 ... 1e-15 reaching it; scipy: the loosest rtol
     of 1e-9 ... 1e-12 reaching it. Target: dipte <= 1 us per cell.
 (2) DiPTE chart cells (default model, C_ma in [-10, 0] x w in [-50, 0]), 1 thread, with the
     error estimate: per-cell time at the default options (theta 0.25, min_steps 64) and the
     accuracy they reach on --samples random cells, |delta phi| / max(1, |phi|) against the
     fast path at theta / 8 and 8 x min_steps (itself checked against CVODE at rtol 1e-13 on
     4 cells); then the loosest of the defaults and finer settings reaching <= 1e-8 and its
     per-cell time. Target: <= 3 us per cell at <= 1e-8. scipy DOP853 on the same Hill monodromy (b(t)
     from the engine's coefficients) at the loosest rtol of 1e-10 ... 1e-13 whose error on 5 of
     the cells is <= 1e-8, for the ratio.
 (3) An --n x --n DiPTE chart with the error estimate on 2 threads (target <= 2 s at n = 1000)
     and on 1 thread (2-thread speedup, target >= 1.9). A smaller --n is said in the output;
     nothing is extrapolated to n = 1000.

Times are medians of --repeat runs (dipte: the engine's Chart.seconds; heyoka: a full pass
over the grid from Python, the JIT compilation excluded; scipy: per cell). The machine may
be shared: the figures are noisy, and the medians are the figures to quote.

heyoka is a peer, not a dipte dependency: it lives in its own virtual environment,
build/bench-venv, which holds numpy, scipy (the versions of the interpreter that runs this
script) and heyoka, and sees dipte through a .pth file naming the running interpreter's
site-packages (the worktree's .venv). Run with the dipte environment:

    .venv/bin/python benchmarks/bench_fast_path.py [--n 1000] [--repeat 5] [--samples 30]

which creates build/bench-venv on first use (pip, from the package index) and re-runs itself
there.
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import sysconfig
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BENCH_VENV = ROOT / "build" / "bench-venv"


def run_in_bench_venv():
    """Re-executes this script in build/bench-venv (creating it first if needed) unless
    heyoka is importable here already."""
    try:
        import heyoka  # noqa: F401
        return
    except ImportError:
        pass
    python = BENCH_VENV / "bin" / "python"
    if Path(sys.prefix).resolve() == BENCH_VENV.resolve():
        sys.exit(f"bench_fast_path: {BENCH_VENV} has no heyoka: delete it and run again with the dipte environment")
    if not python.exists():
        import numpy
        import scipy
        print(f"bench_fast_path: creating {BENCH_VENV} (numpy {numpy.__version__}, scipy {scipy.__version__}, heyoka)",
              file=sys.stderr)
        subprocess.run([sys.executable, "-m", "venv", str(BENCH_VENV)], check=True)
        # --prefer-binary: the newest heyoka may have no wheel for this Python yet, and its
        # source build needs fmt, LLVM and more that this machine lacks.
        subprocess.run([str(python), "-m", "pip", "install", "-q", "--prefer-binary", f"numpy=={numpy.__version__}",
                        f"scipy=={scipy.__version__}", "heyoka"], check=True)
        site = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                              check=True, capture_output=True, text=True).stdout.strip()
        # addsitedir (not a bare path) so that the dipte environment's own .pth files, among
        # them the editable install's loader, take effect; it comes after the venv's packages.
        Path(site, "dipte-environment.pth").write_text(
            f"import site; site.addsitedir({sysconfig.get_paths()['purelib']!r})\n")
    os.execv(str(python), [str(python), __file__, *sys.argv[1:]])


run_in_bench_venv()

import heyoka as hy  # noqa: E402
import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

import dipte  # noqa: E402

A_RANGE, Q_RANGE, MATHIEU_SHAPE = (0.0, 20.0), (0.0, 10.0), (41, 21)
MATHIEU_BOUND = 5e-9  # max |delta phi| over the Mathieu grid
CMA, W = (-10.0, 0.0), (-50.0, 0.0)
DIPTE_BOUND = 1e-8  # |delta phi| / max(1, |phi|) on the DiPTE cells


def median_time(run, repeat):
    return statistics.median(run() for _ in range(repeat))


def timed(f, *args):
    """(seconds, f(*args))."""
    t0 = time.perf_counter()
    value = f(*args)
    return time.perf_counter() - t0, value


def loosest(settings, error_of, bound):
    """The first of `settings` (loosest first) whose error is <= bound: (setting, error), or
    (last setting, its error) if none reaches it."""
    for s in settings:
        error = error_of(s)
        if error <= bound:
            break
    return s, error


def within(error, bound):
    return "" if error <= bound else f" (NOT within {bound:g}: the loosest setting tried did not reach it)"


def ratio(num, num_err, den, den_err, bound):
    """num / den, or why it is not given: a ratio only between runs within the same bound."""
    if max(num_err, den_err) > bound:
        return f"not given (a side is not within {bound:g})"
    return f"{num / den:.3g}"


def dop853_phi(b_of_t, period, rtol):
    """phi = tr(Phi_H) / 2 of x'' + b(t) x = 0 by DOP853 (atol = rtol / 100)."""
    def rhs(t, y):
        b = b_of_t(t)
        return [y[1], -b * y[0], y[3], -b * y[2]]
    r = solve_ivp(rhs, (0.0, period), [1.0, 0.0, 0.0, 1.0], method="DOP853", rtol=rtol, atol=rtol * 1e-2)
    if not r.success:
        raise RuntimeError(f"DOP853 at rtol {rtol:g}: {r.message}")
    return 0.5 * (r.y[0, -1] + r.y[3, -1])


# --- (1) Mathieu ------------------------------------------------------------------------

def mathieu_axes():
    return [dipte.axis("a", *A_RANGE, MATHIEU_SHAPE[0]), dipte.axis("q", *Q_RANGE, MATHIEU_SHAPE[1])]


def mathieu_cells():
    a, q = np.meshgrid(*(np.asarray(ax.values) for ax in mathieu_axes()), indexing="ij")
    return a.ravel(), q.ravel()


def scipy_mathieu(rtol):
    """(seconds per cell, phi on the grid) of DOP853 at rtol, cell by cell."""
    a, q = mathieu_cells()
    times, phi = [], []
    for ai, qi in zip(a, q):
        t, p = timed(dop853_phi, lambda t: ai - 2.0 * qi * np.cos(2.0 * t), np.pi, rtol)
        times.append(t)
        phi.append(p)
    return statistics.median(times), np.reshape(phi, MATHIEU_SHAPE)


class HeyokaMathieu:
    """The Hill monodromy of x'' + (a - 2q cos 2t) x = 0 over [0, pi], two solutions in one
    state, `batch` cells at a time with a and q as runtime parameters."""

    def __init__(self, tol, batch):
        x1, v1, x2, v2 = hy.make_vars("x1", "v1", "x2", "v2")
        b = hy.par[0] - 2.0 * hy.par[1] * hy.cos(2.0 * hy.time)
        self.batch = batch
        self.ta = hy.taylor_adaptive_batch([(x1, v1), (v1, -b * x1), (x2, v2), (v2, -b * x2)],
                                           np.zeros((4, batch)), pars=np.zeros((2, batch)), tol=tol)
        a, q = mathieu_cells()
        pad = -len(a) % batch  # the last batch repeats the last cell
        self.a, self.q = np.pad(a, (0, pad), mode="edge"), np.pad(q, (0, pad), mode="edge")
        self.start = np.zeros((4, batch))
        self.start[0] = self.start[3] = 1.0
        self.end = np.full(batch, np.pi)

    def phi(self):
        out = np.empty(len(self.a))
        ta, k = self.ta, self.batch
        for i in range(0, len(self.a), k):
            ta.set_time(np.zeros(k))
            ta.state[:] = self.start
            ta.pars[0] = self.a[i:i + k]
            ta.pars[1] = self.q[i:i + k]
            ta.propagate_until(self.end)
            if any(r[0] != hy.taylor_outcome.time_limit for r in ta.propagate_res):
                raise RuntimeError(f"heyoka stopped early: {ta.propagate_res}")
            out[i:i + k] = 0.5 * (ta.state[0] + ta.state[3])
        return out[:MATHIEU_SHAPE[0] * MATHIEU_SHAPE[1]].reshape(MATHIEU_SHAPE)


def bench_mathieu(repeat):
    cells = MATHIEU_SHAPE[0] * MATHIEU_SHAPE[1]
    _, ref = scipy_mathieu(1e-13)
    ref_check = np.max(np.abs(HeyokaMathieu(1e-15, 4).phi() - ref))
    print(f"(1) Mathieu chart a in {A_RANGE} x q in {Q_RANGE}, {MATHIEU_SHAPE[0]} x {MATHIEU_SHAPE[1]} cells, "
          f"1 thread; max |phi| {np.max(np.abs(ref)):.1f}. Reference DOP853 rtol 1e-13 (heyoka tol 1e-15 "
          f"agrees to {ref_check:.1e}); accuracy bound max |delta phi| <= {MATHIEU_BOUND:g}")

    def dipte_chart(theta, estimate):
        return dipte.chart.mathieu_chart(mathieu_axes(), threads=1, fast=dipte.floquet.FastOptions(theta, 16, estimate))
    # Both of dipte's modes: phi_h alone (error_estimate off) and phi extrapolated from the h
    # and 2h grids (on: 1.5 times the work per step, far fewer steps for the same error).
    modes = []
    for estimate in (False, True):
        theta, err = loosest((0.4, 0.35, 0.3, 0.25, 0.2, 0.15, 0.12, 0.1, 0.075, 0.05),
                             lambda th: np.max(np.abs(dipte_chart(th, estimate).phi - ref)), MATHIEU_BOUND)
        cell = median_time(lambda: dipte_chart(theta, estimate).seconds, repeat) / cells
        steps = dipte_chart(theta, estimate).steps_per_period
        name = "with the error estimate (phi extrapolated)" if estimate else "without the error estimate"
        print(f"    dipte {name}: theta {theta:g}, min_steps 16 ({steps} steps/period), {cell * 1e6:.2f} us per "
              f"cell, max |delta phi| {err:.1e}{within(err, MATHIEU_BOUND)}")
        modes.append((cell, err, name))
    d_cell, d_err, d_name = min(modes)
    print(f"    dipte's faster mode at the bound: {d_name}, {d_cell * 1e6:.2f} us per cell   (target <= 1 us)")

    best = None
    for batch in (4, 8):
        tol, h_err = loosest([10.0**-k for k in range(6, 16)],
                             lambda t: np.max(np.abs(HeyokaMathieu(t, batch).phi() - ref)), MATHIEU_BOUND)
        h = HeyokaMathieu(tol, batch)
        h_cell = median_time(lambda: timed(h.phi)[0], repeat) / cells
        print(f"    heyoka batch {batch}, tol {tol:g} (order {h.ta.order}): {h_cell * 1e6:.2f} us per cell, "
              f"max |delta phi| {h_err:.1e}{within(h_err, MATHIEU_BOUND)}")
        if best is None or h_cell < best[0]:
            best = (h_cell, batch, h_err)

    rtol, s_err = loosest((1e-9, 1e-10, 1e-11, 1e-12),
                          lambda r: np.max(np.abs(scipy_mathieu(r)[1] - ref)), MATHIEU_BOUND)
    s_cell = statistics.median(scipy_mathieu(rtol)[0] for _ in range(repeat))
    print(f"    scipy DOP853 rtol {rtol:g}: {s_cell * 1e6:.0f} us per cell, "
          f"max |delta phi| {s_err:.1e}{within(s_err, MATHIEU_BOUND)}")
    print(f"    ratios at max |delta phi| <= {MATHIEU_BOUND:g}: dipte / heyoka (batch {best[1]}) = "
          f"{ratio(d_cell, d_err, best[0], best[2], MATHIEU_BOUND)} (dipte {d_err:.1e}, heyoka {best[2]:.1e}); "
          f"dipte / scipy = {ratio(d_cell, d_err, s_cell, s_err, MATHIEU_BOUND)} "
          f"(dipte {d_err:.1e}, scipy {s_err:.1e})")


# --- (2) DiPTE cells --------------------------------------------------------------------

DEFAULTS = (dipte.floquet.FastOptions().theta, dipte.floquet.FastOptions().min_steps)
# The defaults first, then finer settings: (theta, min_steps), loosest first.
SETTINGS = (DEFAULTS, (0.2, 64), (0.15, 150), (0.1, 300))


def dipte_chart(axes, threads, setting=DEFAULTS, estimate=True):
    theta, min_steps = setting
    return dipte.stability_chart(axes, threads=threads, fast=dipte.floquet.FastOptions(theta, min_steps, estimate))


def square_axes(n):
    return [dipte.axis("cma", *CMA, n), dipte.axis("damping_sum", *W, n)]


def cell_model(cma, w):
    return dipte.make_model(coefficients=dipte.model.AeroCoefficients(cmq=w, cmadot=0.0, cma=cma), forcing="none")


def bench_dipte_cells(samples, repeat):
    rng = np.random.default_rng(2026)
    cells = np.column_stack([rng.uniform(*CMA, samples), rng.uniform(*W, samples)])
    # The random cells on one chart spanning the full range, so that its step grid (designed
    # for the largest |b| over the chart) is the one a full chart uses.
    axes = [dipte.chart.SweepAxis("cma", sorted(set(cells[:, 0]) | set(CMA))),
            dipte.chart.SweepAxis("damping_sum", sorted(set(cells[:, 1]) | set(W)))]
    index = [{v: i for i, v in enumerate(ax.values)} for ax in axes]

    def on_cells(chart):
        return np.array([chart.phi[index[0][c], index[1][w]] for c, w in cells])
    truth = (DEFAULTS[0] / 8, DEFAULTS[1] * 8)
    ref = on_cells(dipte_chart(axes, 2, truth, False))
    cvode_check = max(abs(p - dipte.analyze_point(dipte.floquet.ModelSystem(cell_model(c, w)), "cvode", cvode=dipte.pitch.IntegratorOptions(rtol=1e-13, atol=1e-15, max_steps=10**6)).phi)
                      / max(1.0, abs(p)) for p, (c, w) in zip(ref[:4], cells[:4]))

    def error(setting, estimate=True):
        return np.max(np.abs(on_cells(dipte_chart(axes, 2, setting, estimate)) - ref) / np.maximum(1.0, np.abs(ref)))
    timing_axes = square_axes(200)

    def per_cell(setting, estimate=True):
        return median_time(lambda: dipte_chart(timing_axes, 1, setting, estimate).seconds, repeat) / 200**2
    print(f"(2) DiPTE chart cells, C_ma in {CMA} x w in {W}, default model, 1 thread, 200 x 200 chart for "
          f"timing; accuracy on {samples} random cells, |delta phi| / max(1, |phi|) against the fast path at "
          f"theta {truth[0]:g}, min_steps {truth[1]} (within {cvode_check:.1e} of CVODE rtol 1e-13 on 4 cells)")
    setting, d_err = loosest(SETTINGS, error, DIPTE_BOUND)
    d_cell, d_plain, p_err = per_cell(setting), per_cell(setting, False), error(setting, False)
    name = "the defaults" if setting == DEFAULTS else "finer than the defaults"
    print(f"    theta {setting[0]:g}, min_steps {setting[1]} ({name}), with the error estimate: {d_cell * 1e6:.2f} us "
          f"per cell, error {d_err:.1e}{within(d_err, DIPTE_BOUND)}   (target <= 3 us at <= {DIPTE_BOUND:g}); "
          f"without it {d_plain * 1e6:.2f} us (phi_h alone, not extrapolated: error {p_err:.1e})")

    models = [cell_model(c, w) for c, w in cells[:5]]

    def scipy_cell(model, rtol):
        """(seconds, phi) by DOP853, b(t) from the engine's coefficients."""
        return timed(dop853_phi, lambda t: model.at_times(np.array([t])).hill[0], model.period, rtol)

    def scipy_error(rtol):
        phi = np.array([scipy_cell(m, rtol)[1] for m in models])
        return np.max(np.abs(phi - ref[:5]) / np.maximum(1.0, np.abs(ref[:5])))
    rtol, s_err = loosest((1e-10, 1e-11, 1e-12, 1e-13), scipy_error, DIPTE_BOUND)
    s_cell = statistics.median(scipy_cell(m, rtol)[0] for m in models)
    print(f"    scipy DOP853 rtol {rtol:g} on 5 of the cells: {s_cell * 1e3:.0f} ms per cell (median of the 5), "
          f"error {s_err:.1e}{within(s_err, DIPTE_BOUND)}")
    print(f"    ratios at <= {DIPTE_BOUND:g}: dipte (theta {setting[0]:g}, min_steps {setting[1]}) / scipy = "
          f"{ratio(d_cell, d_err, s_cell, s_err, DIPTE_BOUND)} with the estimate, "
          f"{ratio(d_plain, p_err, s_cell, s_err, DIPTE_BOUND)} without (dipte {d_err:.1e} with, {p_err:.1e} without, "
          f"scipy {s_err:.1e})")


# --- (3) threads ------------------------------------------------------------------------

def bench_threads(n, repeat):
    axes = square_axes(n)
    # 1- and 2-thread runs alternate, so that a slow spell of the machine hits both.
    t1s, t2s = [], []
    for _ in range(repeat):
        t1s.append(dipte_chart(axes, 1).seconds)
        t2s.append(dipte_chart(axes, 2).seconds)
    t1, t2 = statistics.median(t1s), statistics.median(t2s)
    note = "" if n == 1000 else f"; n = {n}, not 1000: the 2 s target is for 1000 x 1000 and is not checked"
    print(f"(3) {n} x {n} DiPTE chart, defaults with the error estimate: 2 threads {t2:.2f} s "
          f"(target <= 2 s at 1000 x 1000), 1 thread {t1:.2f} s, speedup {t1 / t2:.2f} (target >= 1.9){note}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000, help="chart size n x n for (3) (default 1000)")
    ap.add_argument("--repeat", type=int, default=5, help="timings per figure; the median is printed (>= 1)")
    ap.add_argument("--samples", type=int, default=30, help="random DiPTE cells for the accuracy in (2) (>= 5)")
    args = ap.parse_args()
    if args.n < 2 or args.repeat < 1 or args.samples < 5:
        ap.error(f"need --n >= 2, --repeat >= 1 and --samples >= 5 (got {args.n}, {args.repeat}, {args.samples})")
    print(f"dipte kernel {dipte.floquet.fast_path_isa()}, heyoka {hy.__version__} (recommended SIMD width "
          f"{hy.recommended_simd_size()}), medians of {args.repeat} timings; the machine is shared: noisy figures")
    bench_mathieu(args.repeat)
    bench_dipte_cells(args.samples, args.repeat)
    bench_threads(args.n, args.repeat)


if __name__ == "__main__":
    main()
