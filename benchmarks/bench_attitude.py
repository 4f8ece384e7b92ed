#!/usr/bin/env python3
"""Speed of the three-axis attitude simulation: 50 orbits of the DiPTE default vehicle (exact
source, co-rotating air, gravity gradient, C_ma alpha and C_mq) from 2 deg pitch and 1 mrad roll
and yaw at apogee, by dipte (CVODE Adams in C++, the default rtol 1e-10, atol 1e-12) beside
scipy's solve_ivp (DOP853) on the same equations written here in NumPy (the quaternion, Euler's
equations, the exact gravity gradient, the aerodynamic moments; only the environment, rho, v_rel
and nu from Kepler and the profile, is the engine's source.at(t), one call per evaluation).

Accuracy is matched against a tight reference (dipte at rtol 1e-13): scipy's rtol is lowered
until its error is no larger than dipte's. The error is the largest attitude difference (the
angle of the rotation between the two attitudes) over 20 samples an orbit. The default vehicle
tumbles in pitch within a few orbits and its motion is chaotic (docs/model.md, "Chaotic
motion"): over 50 orbits every run's error saturates at O(1 rad) and no tolerance "matches", so
the matched comparison runs over the first --compare-orbits (default 5) and the 50-orbit run is
timed for dipte alone.

    .venv/bin/python benchmarks/bench_attitude.py [--orbits 50] [--compare-orbits 5] [--repeat 3]

Prints medians of `repeat` runs, the errors and the ratio.
"""
from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np
from scipy.integrate import solve_ivp

import dipte

MU = 3.986004415e14
OMEGA_E = 7.2921159e-5


def equations(model):
    """The three-axis right-hand side in NumPy (docs/attitude.md), state (q_w, q_x, q_y, q_z, omega)."""
    v, c = model.vehicle, model.coefficients
    inertia = np.array([v.inertia_xx, v.inertia, v.inertia_zz])
    source = model.source
    orbit = source.orbit
    e, p = orbit.eccentricity, orbit.semi_latus_rectum
    i, w = orbit.inclination, orbit.argument_of_perigee
    air = OMEGA_E * np.array([math.sin(i) * math.sin(w), math.sin(i) * math.cos(w), math.cos(i)]) \
        if source.co_rotating else np.zeros(3)
    S, l, scale = v.reference_area, v.reference_length, model.density_scale

    def rotation(q):
        q = q / np.linalg.norm(q)
        a, b, cq, d = q
        return np.array([[a * a + b * b - cq * cq - d * d, 2 * (b * cq - a * d), 2 * (b * d + a * cq)],
                         [2 * (b * cq + a * d), a * a - b * b + cq * cq - d * d, 2 * (cq * d - a * b)],
                         [2 * (b * d - a * cq), 2 * (cq * d + a * b), a * a - b * b - cq * cq + d * d]])

    def rhs(t, y):
        q, om = y[:4], y[4:]
        C = rotation(q)
        env = source.at(t)
        nu = env.true_anomaly
        r_hat = np.array([math.cos(nu), math.sin(nu), 0.0])
        t_hat = np.array([-math.sin(nu), math.cos(nu), 0.0])
        u = 1 + e * math.cos(nu)
        rb = C.T @ r_hat
        torque = 3 * MU * (u / p) ** 3 * np.cross(rb, inertia * rb)
        vb = C.T @ (env.flow_radial * r_hat + env.flow_transverse * t_hat + np.array([0, 0, env.crossflow]))
        w_rel = om - C.T @ air
        alpha = math.atan2(-vb[2], vb[0])
        V = env.speed
        qsl = 0.5 * scale * env.density * V * V * S * l
        hat = l / (2 * V)
        pitch = qsl * (c.cma * alpha + c.cmq * hat * (-w_rel[1]))
        # The default's lateral derivatives and C_madot are zero (checked in main): pitch alone.
        torque = torque + np.array([0.0, -pitch, 0.0])
        qdot = 0.5 * np.array([-q[1] * om[0] - q[2] * om[1] - q[3] * om[2],
                               q[0] * om[0] + q[2] * om[2] - q[3] * om[1],
                               q[0] * om[1] + q[3] * om[0] - q[1] * om[2],
                               q[0] * om[2] + q[1] * om[1] - q[2] * om[0]])
        return np.concatenate([qdot, (torque - np.cross(om, inertia * om)) / inertia])

    return rhs


def attitude_error(qa: np.ndarray, qb: np.ndarray) -> float:
    """Largest rotation angle between two attitude histories (samples, 4) [rad]."""
    dots = np.abs(np.sum(qa * qb, axis=1)) / (np.linalg.norm(qa, axis=1) * np.linalg.norm(qb, axis=1))
    return float(np.max(2 * np.arccos(np.clip(dots, -1.0, 1.0))))


def median_seconds(fn, repeat: int) -> tuple[float, object]:
    seconds, out = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        out = fn()
        seconds.append(time.perf_counter() - start)
    return statistics.median(seconds), out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--orbits", type=float, default=50.0)
    ap.add_argument("--compare-orbits", type=float, default=5.0)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    model = dipte._core.make_pitch_model(dipte.ModelSpec())
    assert model.coefficients.cmadot == 0
    points = 20
    start = dict(roll0=1e-3, yaw0=1e-3, pitch0=math.radians(2.0))

    def ours(orbits, rtol=1e-10, atol=1e-12):
        options = dipte._core.IntegratorOptions("adams", rtol, atol, 1000000)
        return dipte.attitude.simulate_attitude(model, orbits, points_per_orbit=points, options=options, **start)

    seconds, run = median_seconds(lambda: ours(args.orbits), args.repeat)
    print(f"dipte (CVODE Adams, rtol 1e-10): {seconds:.3f} s for {args.orbits:g} orbits "
          f"(median of {args.repeat}), {run.history.stats.steps} steps; target: <= 1 s for 50 orbits")
    print(f"  final attitude: pitch {run.pitch_deg[-1]:.6g} deg, roll {run.roll_deg[-1]:.6g} deg, "
          f"yaw {run.yaw_deg[-1]:.6g} deg")

    orbits = min(args.orbits, args.compare_orbits)
    reference = ours(orbits, 1e-13, 1e-15)
    short_seconds, short = median_seconds(lambda: ours(orbits), args.repeat)
    ours_error = attitude_error(short.quaternion, reference.quaternion)
    print(f"matched accuracy over {orbits:g} orbits: dipte {short_seconds:.3f} s, error {ours_error:.3g} rad")

    rhs = equations(model)
    y0 = np.concatenate([reference.quaternion[0], np.asarray(reference.history.rate)[0]])
    times = np.asarray(reference.time)

    def scipy_run(rtol):
        return solve_ivp(rhs, (times[0], times[-1]), y0, method="DOP853", t_eval=times, rtol=rtol,
                         atol=rtol * 1e-2)

    # The scipy equations are the same as the engine's: at a tight tolerance they meet the reference.
    for rtol in (1e-8, 1e-9, 1e-10, 1e-11, 1e-12):
        sol = scipy_run(rtol)
        error = attitude_error(sol.y[:4].T, reference.quaternion)
        print(f"  scipy DOP853 rtol {rtol:g}: error {error:.3g} rad, {sol.nfev} evaluations")
        if error <= ours_error:
            break
    scipy_seconds, _ = median_seconds(lambda: scipy_run(rtol), args.repeat)
    print(f"scipy solve_ivp DOP853 at rtol {rtol:g} (error {error:.3g} rad; the first at most dipte's, or the "
          f"tightest tried): {scipy_seconds:.3f} s (median of {args.repeat})")
    print(f"ratio scipy / dipte at matched accuracy: {scipy_seconds / short_seconds:.1f}")


if __name__ == "__main__":
    main()
