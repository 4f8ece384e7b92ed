#!/usr/bin/env python3
"""The forced periodic motion with its Floquet multipliers (dipte.nonlinear.periodic_motion), one core,
at the default point (gravity gradient on, kepler forcing, rate coupling: the nonlinear
equation's damping) and at C_ma = -80:

 (1) the engine's fast path (Gauss-Legendre collocation on a fixed grid, Richardson from the
     2h grid): median of --repeat runs (target <= 20 ms), wall and process CPU time;
 (2) the engine's CVODE path (Adams, rtol 1e-12): median of --repeat runs;
 (3) the peer doing the same work: Newton shooting in Python with scipy solve_ivp DOP853 on the
     motion and its variational equation (6 states), the coefficients from the engine's
     PitchModel.at_times([t]) at every right-hand-side call, started like the engine from rest, at
     matched accuracy: the loosest rtol of 1e-8 ... 1e-12 (atol rtol / 1e4) whose phi is at
     least as close to the reference as the fast path's;
 (4) the accuracy of each against one tight reference: the CVODE path at rtol 1e-13;
 (5) the continuation of docs/model.md (still air, C_ma from -1.84 to -1.9: a period doubling
     and a fold), median wall and CPU time, with its shots (three per corrector iteration).

OMP_NUM_THREADS=1 is set before dipte is imported. The machine may be shared: the load
average is printed beside the figures.

    .venv/bin/python benchmarks/bench_periodic_motion.py [--repeat 7]
"""
from __future__ import annotations

import os

os.environ["OMP_NUM_THREADS"] = "1"

import argparse  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

import dipte  # noqa: E402
from dipte import _core  # noqa: E402


CPU = {}  # label -> median process CPU time [s]: what a shared machine inflates least


def timed(fn, repeat, label=None):
    """Median wall time [s] of `repeat` runs and the last result; the median CPU time under CPU[label]."""
    times, cpu, out = [], [], None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    if label is not None:
        CPU[label] = statistics.median(cpu)
    return statistics.median(times), out


def scipy_periodic_motion(model, rtol):
    """Newton shooting with DOP853: alpha'' = M_a alpha + d alpha' + (k_g/2) sin 2 alpha +
    f_g cos 2 alpha + theta'' + M_q phi_v' (docs/model.md, "Beyond small angles"), from the
    coefficients of a model with rate coupling (its forcing is theta'' + f_g + M_q phi_v')."""
    T = model.period
    scale = T / (2 * math.pi)

    def rhs(t, y):
        c = model.at_times(np.array([t]))
        ma, d, kg, fg, f = c.alpha_moment[0], c.damping[0], c.gravity_stiffness[0], c.gravity_forcing[0], c.forcing[0]
        a, r = y[0], y[1]
        s2, c2 = math.sin(2 * a), math.cos(2 * a)
        acc = ma * a + d * r + 0.5 * kg * s2 + fg * c2 + (f - fg)
        k = ma + kg * c2 - 2 * fg * s2
        return [r, acc, y[3], k * y[2] + d * y[3], y[5], k * y[4] + d * y[5]]

    x = np.zeros(2)
    for _ in range(30):
        sol = solve_ivp(rhs, (0, T), [x[0], x[1], 1, 0, 0, 1], method="DOP853", rtol=rtol, atol=rtol * 1e-4)
        end = sol.y[:, -1]
        F = end[:2] - x
        M = np.array([[end[2], end[4]], [end[3], end[5]]])
        if max(abs(F[0]), abs(F[1]) * scale) <= 1e-10 * max(1.0, abs(x[0])):
            break
        x = x - np.linalg.solve(M - np.eye(2), F)
    # phi = tr(Phi_H) / 2 = tr(Phi_D) / (2 sqrt(det Phi_D)) (Phi_H = Phi_D / sqrt(det) up to similarity).
    return x, 0.5 * np.trace(M) / math.sqrt(np.linalg.det(M))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--continuation-only", action="store_true", help="only (5)")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f} (2-core machine); medians of {args.repeat} runs, one thread")
    spec = _core.ModelSpec(co_rotating=False)
    t_branch, branch = timed(lambda: dipte.nonlinear.continue_periodic_motion(spec, "cma", -1.84, -1.9), args.repeat, "branch")
    print(f"\ncontinuation in C_ma from -1.84 to -1.9 (still air): {t_branch:.3f} s (CPU {CPU['branch']:.3f} s), "
          f"{branch.values.size} points, {[b['kind'] for b in branch.bifurcations]}")
    if args.continuation_only:
        return
    for cma in (None, -80.0):
        spec = _core.ModelSpec(rate_coupling=True)
        if cma is not None:
            spec = spec.with_values(cma=cma)
        model = _core.make_pitch_model(spec)
        ref = dipte.nonlinear.periodic_motion(model, fast=False,
                                    integrator=_core.IntegratorOptions("adams", 1e-13, 1e-16, 1000000))
        t_fast, fast = timed(lambda: dipte.nonlinear.periodic_motion(model), args.repeat, "fast")
        t_cvode, cvode = timed(lambda: dipte.nonlinear.periodic_motion(model, fast=False), max(1, args.repeat // 2))
        err_fast = abs(fast.floquet.phi - ref.floquet.phi)
        peer, matched = None, False
        for rtol in (1e-8, 1e-9, 1e-10, 1e-11, 1e-12):
            t_peer, (x, phi) = timed(lambda: scipy_periodic_motion(model, rtol), 1)
            peer = (rtol, t_peer, x, phi)
            if abs(phi - ref.floquet.phi) <= max(err_fast, 1e-15):
                matched = True
                break
        label = "default point" if cma is None else f"C_ma = {cma}"
        print(f"\n{label}: phi about the motion {ref.floquet.phi:.10g} (reference, CVODE rtol 1e-13), "
              f"max |alpha| {math.degrees(ref.max_abs_alpha):.3f} deg")
        print(f"  fast path   {t_fast * 1e3:8.2f} ms (CPU {CPU['fast'] * 1e3:.2f} ms)  |phi - ref| {err_fast:.1e} (estimate "
              f"{fast.floquet.error_estimate:.1e}), {fast.steps} steps, {fast.iterations} Newton iterations")
        print(f"  CVODE path  {t_cvode * 1e3:8.2f} ms  |phi - ref| {abs(cvode.floquet.phi - ref.floquet.phi):.1e}"
              f"   ratio CVODE / fast {t_cvode / t_fast:.1f}")
        rtol, t_peer, x, phi = peer
        note = "" if matched else "  (no rtol down to 1e-12 reached the fast path's accuracy: at its tightest)"
        print(f"  scipy DOP853 shooting (rtol {rtol:.0e}) {t_peer * 1e3:8.1f} ms  |phi - ref| "
              f"{abs(phi - ref.floquet.phi):.1e}   ratio scipy / fast {t_peer / t_fast:.0f}{note}")


if __name__ == "__main__":
    main()
