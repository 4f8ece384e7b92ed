#!/usr/bin/env python3
"""Speed of the geometry-based aerodynamics: the full C_m(alpha) curve (361 angles,
-180..180 deg) of a 3U body with four rear panels meshed into about 100,000 triangles, by
dipte (C++, BVH ray-cast shadowing, OpenMP over the angles) beside a straightforward NumPy
implementation of the same Sentman panel sums (vectorised over the panels, one angle at a
time), without shadowing and with dipte's shadow masks given to it.

    .venv/bin/python benchmarks/bench_aero.py [--divisions 60] [--threads 2] [--repeat 3]

Prints medians, the ratios, how far apart the two C_m curves are, and the machine's load
average before and after (a shared machine stretches wall time: compare CPU times then).
"""
from __future__ import annotations

import argparse
import math
import os
import time

import numpy as np
from scipy.special import erfc

from dipte import aero
from dipte._core import aero as core


def vehicle(divisions: int) -> aero.AeroVehicle:
    body = core.Box(size=np.array([0.34, 0.1, 0.1]), divisions=divisions)
    mesh = core.box_mesh(body)
    panels = core.RearPanels(4, 0.2, 0.1, math.radians(30), divisions)
    for plate in core.rear_panel_plates(body, panels):
        mesh = mesh.merged(core.plate_mesh(plate))
    return aero.AeroVehicle(mesh=mesh, mass=None, center_of_mass=np.array([0.02, 0.0, 0.0]))


def numpy_curve(centroids, normals, areas, com, alpha, s, tau, S, l, masks=None):
    """C_m over alpha [rad] by the Sentman closed forms (alpha_E = 1: re-emission at
    sqrt(T_w / T) = tau), one vectorised panel sum per angle; masks[i] hides panels."""
    r = centroids - com
    out = np.empty(alpha.size)
    sqrt_pi = math.sqrt(math.pi)
    for i, a in enumerate(alpha):
        w = s * np.array([math.cos(a), 0.0, math.sin(a)])
        an = normals @ w
        z = erfc(-an)
        g = np.exp(-an * an) + sqrt_pi * an * z
        p = an * np.exp(-an * an) / sqrt_pi + (0.5 + an * an) * z + 0.5 * tau * g
        f = -(p[:, None] * normals) - (g / sqrt_pi)[:, None] * (w[None, :] - an[:, None] * normals)
        f *= (areas / (S * s * s))[:, None]
        if masks is not None:
            f[masks[i]] = 0.0
        out[i] = (r[:, 2] * f[:, 0] - r[:, 0] * f[:, 2]).sum() / l
    return out


def median_time(fn, repeat):
    """Median wall time [s] and the result; the CPU time of all threads [s] of the median run
    goes to CPU[fn] (a shared machine stretches wall time, much less CPU time)."""
    runs, result = [], None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        result = fn()
        runs.append((time.perf_counter() - t0, time.process_time() - c0))
    runs.sort()
    wall, cpu = runs[len(runs) // 2]
    CPU.append(cpu)
    return wall, result


CPU: list = []


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--divisions", type=int, default=60, help="squares per face edge (60: 100,800 triangles)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    v = vehicle(args.divisions)
    alpha_deg = np.linspace(-180.0, 180.0, 361)
    alpha = np.radians(alpha_deg)
    shadowed = aero.make_panel_aero(v)
    plain = aero.make_panel_aero(v, ray_cast_shadows=False)
    flow = shadowed.options.flow
    s, tau = shadowed.speed_ratio, math.sqrt(shadowed.options.surface.wall_temperature / flow.temperature)
    centroids, normals, areas = (np.asarray(x) for x in v.mesh.panels())

    load_before = os.getloadavg()[0]
    print(f"{len(v.mesh)} triangles, {alpha.size} angles, speed ratio {s:.3f}, Sentman alpha_E = 1; "
          f"medians of {args.repeat}, {args.threads} threads for dipte")
    t_shadow, c_shadow = median_time(lambda: shadowed.curve(alpha, False, args.threads), args.repeat)
    t_deriv, _ = median_time(lambda: shadowed.curve(alpha, True, args.threads), args.repeat)
    t_plain, c_plain = median_time(lambda: plain.curve(alpha, False, args.threads), args.repeat)
    masks = [np.asarray(shadowed.shadow(a)).astype(bool) for a in alpha]
    t_np_plain, m_plain = median_time(lambda: numpy_curve(centroids, normals, areas, v.center_of_mass, alpha,
                                                          s, tau, 0.01, 0.1), args.repeat)
    t_np_mask, m_mask = median_time(lambda: numpy_curve(centroids, normals, areas, v.center_of_mass, alpha,
                                                        s, tau, 0.01, 0.1, masks), args.repeat)
    scale = np.abs(c_plain.moment).max()
    cpu = dict(zip(("shadow", "deriv", "plain", "np_plain", "np_mask"), CPU))
    print("wall time [s] (CPU time of all threads [s])")
    print(f"dipte, ray-cast shadows, C_m curve         : {t_shadow:8.3f} ({cpu['shadow']:7.3f})  "
          f"(up to {int(np.asarray(c_shadow.shadowed).max())} panels shadowed)")
    print(f"dipte, ray-cast shadows, with C_ma and C_mq : {t_deriv:8.3f} ({cpu['deriv']:7.3f})")
    print(f"dipte, no shadows                           : {t_plain:8.3f} ({cpu['plain']:7.3f})")
    print(f"NumPy, no shadows                           : {t_np_plain:8.3f} ({cpu['np_plain']:7.3f})  "
          f"ratio {t_np_plain / t_plain:6.1f}x  "
          f"max |dC_m| {np.abs(m_plain - c_plain.moment).max() / scale:.1e} of max |C_m|")
    print(f"NumPy, dipte's shadow masks given (no rays) : {t_np_mask:8.3f} ({cpu['np_mask']:7.3f})  "
          f"ratio {t_np_mask / t_shadow:6.1f}x "
          f"(against dipte with its ray casting)  max |dC_m| "
          f"{np.abs(m_mask - c_shadow.moment).max() / scale:.1e} of max |C_m|")
    print(f"load average (1 min): {load_before:.2f} before, {os.getloadavg()[0]:.2f} after, "
          f"on {os.cpu_count()} CPUs")
    if len(v.mesh) >= 100_000:
        print(f"target (100,000 triangles, shadowed curve <= 1 s on 2 cores): {'met' if t_shadow <= 1 else 'NOT met'}")


if __name__ == "__main__":
    main()
