#!/usr/bin/env python3
"""The every-orbit timeline of a mission of about 10^4 orbits (docs/mission.md): the decay
integration and one fast Floquet evaluation per orbit, on the threads given (target: <= 5 s on
2 cores, median of several runs). Peer: the same averaged decay (Gauss's equations by the
trapezoid rule at N = 502 uniform times per orbit, J2, an atmosphere at rest) integrated with
scipy's solve_ivp (DOP853, the same rtol) with the rates in NumPy; the ratio of the decay
times is printed, and the two lifetimes side by side (matched accuracy).

    .venv/bin/python benchmarks/bench_mission.py [--repeat 5] [--threads 2] [--mass-kg 21]
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import time

import numpy as np

import dipte

MU, RE = dipte.orbit.earth_mu, dipte.orbit.earth_radius


def scipy_decay(model, options, nodes=502):
    """The averaged decay in the orbit count n with solve_ivp: y = (a, e, t); the drag of an
    atmosphere at rest changes only a and e, and J2 does not enter a, e or t."""
    from scipy.integrate import solve_ivp
    profile = model.profile
    B = options.drag_coefficient * model.vehicle.reference_area / options.mass_kg
    j = np.arange(nodes)
    h_floor, reentry = profile.min_altitude, options.reentry_altitude_km * 1e3
    density = profile.density  # vectorised

    def rates(_n, y):
        a, e = y[0], max(y[1], 0.0)
        n = math.sqrt(MU / a ** 3)
        T = 2 * math.pi / n
        M = math.pi + 2 * math.pi * j / nodes
        E = M.copy()
        for _ in range(30):  # Newton on Kepler's equation
            E -= (E - e * np.sin(E) - M) / (1 - e * np.cos(E))
        nu = 2 * np.arctan2(np.sqrt(1 + e) * np.sin(E / 2), np.sqrt(1 - e) * np.cos(E / 2))
        r = a * (1 - e * np.cos(E))
        v = np.sqrt(MU * (2 / r - 1 / a))
        p = a * (1 - e * e)
        rho = density(np.maximum(r - RE, h_floor))
        # Along-track drag only (at rest, along -v): F_S = F cos(gamma), F_R = F sin(gamma).
        F = -0.5 * rho * v * v * B
        sin_g = math.sqrt(MU / p) * e * np.sin(nu) / v
        cos_g = math.sqrt(MU / p) * (1 + e * np.cos(nu)) / v
        fr, fs = F * sin_g, F * cos_g
        eta = math.sqrt(1 - e * e)
        da = 2 / (n * eta) * (e * np.sin(nu) * fr + p / r * fs)
        de = eta / (n * a) * (np.sin(nu) * fr + (np.cos(nu) + np.cos(E)) * fs)
        return [T / nodes * da.sum(), T / nodes * de.sum(), T]

    def down(_n, y):
        return y[0] * (1 - y[1]) - RE - reentry
    down.terminal = True
    ap, pe = model.apogee_km * 1e3 + RE, model.perigee_km * 1e3 + RE
    y0 = [0.5 * (ap + pe), (ap - pe) / (ap + pe), 0.0]
    max_n = options.max_years * 365.25 * 86400 / (2 * math.pi * math.sqrt(y0[0] ** 3 / MU)) * 2
    sol = solve_ivp(rates, (0, max_n), y0, method="DOP853", rtol=options.rtol, atol=[1e-3, 1e-12, 1e-6],
                    events=down, max_step=100)
    return sol.t_events[0][0] if sol.t_events[0].size else sol.t[-1], sol.y_events[0][0][2] / 86400


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--mass-kg", type=float, default=21.0, help="vehicle mass [kg]: 21 kg gives about 10^4 orbits of the default orbit")
    args = ap.parse_args()
    model = dipte.ModelSpec()
    options = dipte.timeline.MissionOptions(mass_kg=args.mass_kg, threads=args.threads)
    load = os.getloadavg()[0]
    runs = [dipte.mission(model=model, options=options) for _ in range(args.repeat)]
    m = runs[0]
    total = statistics.median(r.seconds for r in runs)
    decay = statistics.median(r.decay_seconds for r in runs)
    print(f"mission: {m.orbits} orbits, {m.lifetime_days:.3f} days ({m.end_reason}), {args.threads} threads, "
          f"median of {args.repeat}: {total:.3f} s in all ({1e6 * total / m.orbits:.1f} us per orbit), "
          f"decay {decay:.4f} s ({m.steps} steps, {m.rate_evaluations} rate evaluations); target <= 5 s: "
          f"{'met' if total <= 5 else 'NOT met'} ({total / 5:.2f} x the target; load average {load:.1f} before, "
          f"{os.getloadavg()[0]:.1f} after, on {os.cpu_count()} CPUs: a shared machine's times vary)")
    peer = []
    for _ in range(max(1, args.repeat // 2)):
        start = time.perf_counter()
        orbits, days = scipy_decay(model, options)
        peer.append(time.perf_counter() - start)
    t_peer = statistics.median(peer)
    print(f"peer (scipy solve_ivp DOP853 on the same averaged equations, decay only): {t_peer:.3f} s, "
          f"re-entry after {orbits:.2f} orbits, {days:.4f} days (engine: {m.orbits_flown:.2f} orbits, "
          f"{m.lifetime_days:.4f} days; relative difference {abs(days - m.lifetime_days) / m.lifetime_days:.2e}"
          + (", most of it the engine's co-rotating atmosphere against the peer's at rest)" if model.co_rotating else ")"))
    print(f"ratio peer / engine decay: {t_peer / decay:.1f}x; engine's whole timeline (decay + {m.orbits} Floquet "
          f"evaluations) against the peer's decay alone: {t_peer / total:.2f}x")


if __name__ == "__main__":
    main()
