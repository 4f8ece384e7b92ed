#!/usr/bin/env python3
"""Symbolic check (sympy) of the co-rotating atmosphere's formulas in docs/model.md ("The
co-rotating atmosphere"), the ones cpp/src/coefficient_source.cpp (air_flow) evaluates:

- the in-plane components x (transverse), y (radial) and the normal one w as the projections
  of v_rel = v - omega_E z x r, built from the 3-D vectors of the orbit;
- their nu-derivatives x_nu, x_nunu, y_nu, y_nunu, w_nu as written there;
- gamma_nu = N / D and gamma_nunu for gamma_rel = atan2(y, x);
- |v_rel|^2 = v^2 - 2 W r v_theta + W^2 r^2 + w^2 and d|v_rel|/dnu.

sympy differentiates; each identity (sympy's expression minus the docs' formula) is evaluated
at 20 random points of (nu, e, p, omega_E, i, omega_p, Omega) with 50 significant digits and
must vanish to 1e-35 of the scale of its terms (sp.simplify of gamma_nunu alone takes longer
than ten minutes). Prints one line per check, exits 1 on a failure.

    .venv/bin/python tools/check_co_rotation.py
"""
from __future__ import annotations

import random
import sys

import sympy as sp


def main() -> int:
    nu, e, p, mu, om, i, wp, node = sp.symbols("nu e p mu omega_E i omega_p Omega", real=True)
    k = sp.sqrt(mu / p)
    u = 1 + e * sp.cos(nu)
    r = p / u
    W, Ws = om * sp.cos(i), om * sp.sin(i)

    # The 3-D vectors: the perifocal frame rotated by the node, the inclination and omega_p.
    def rot(axis, a):
        c, s = sp.cos(a), sp.sin(a)
        return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]]) if axis == 1 else sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])

    R = rot(3, node) * rot(1, i) * rot(3, wp)
    pos = R * sp.Matrix([r * sp.cos(nu), r * sp.sin(nu), 0])
    vel = R * sp.Matrix([-k * sp.sin(nu), k * (e + sp.cos(nu)), 0])
    h = R * sp.Matrix([0, 0, 1])
    rhat = pos / r
    that = h.cross(rhat)
    vrel = vel - om * sp.Matrix([0, 0, 1]).cross(pos)

    x = k * u - W * p / u
    y = k * e * sp.sin(nu)
    w = Ws * r * sp.cos(wp + nu)
    r_nu = r * e * sp.sin(nu) / u
    D = x**2 + y**2
    N = x * sp.diff(y, nu) - y * sp.diff(x, nu)
    gamma = sp.atan2(y, x)
    v2 = mu * (2 / r - (1 - e**2) / p)  # vis-viva, 1/a = (1 - e^2) / p
    vt = k * u  # r nu'
    speed = sp.sqrt(D + w**2)

    checks = {
        "x = v_rel . (h x r)/r": vrel.dot(that) - x,
        "y = v_rel . r/r": vrel.dot(rhat) - y,
        "w = v_rel . h": vrel.dot(h) - w,
        "x_nu": sp.diff(x, nu) - (-e * sp.sin(nu) * (k + W * p / u**2)),
        "x_nunu": sp.diff(x, nu, 2) - (-e * sp.cos(nu) * (k + W * p / u**2) - 2 * W * p * e**2 * sp.sin(nu)**2 / u**3),
        "y_nu": sp.diff(y, nu) - k * e * sp.cos(nu),
        "y_nunu": sp.diff(y, nu, 2) + k * e * sp.sin(nu),
        "w_nu": sp.diff(w, nu) - Ws * (r_nu * sp.cos(wp + nu) - r * sp.sin(wp + nu)),
        "gamma_nu = N / D": sp.diff(gamma, nu) - N / D,
        "gamma_nunu": sp.diff(gamma, nu, 2) - ((x * sp.diff(y, nu, 2) - y * sp.diff(x, nu, 2)) * D
                                              - N * 2 * (x * sp.diff(x, nu) + y * sp.diff(y, nu))) / D**2,
        "|v_rel|^2": D + w**2 - (v2 - 2 * W * r * vt + W**2 * r**2 + w**2),
        "d|v_rel|/dnu": sp.diff(speed, nu) - (x * sp.diff(x, nu) + y * sp.diff(y, nu) + w * sp.diff(w, nu)) / speed,
        "W = 0: 1 - gamma_nu = g": (1 - N / D).subs(om, 0) - u / (1 + e**2 + 2 * e * sp.cos(nu)),
    }
    rng = random.Random(1)
    points = [{nu: rng.uniform(0, 7), e: rng.uniform(0, 0.9), p: rng.uniform(6.5e6, 8e6), mu: 3.986004415e14,
               om: rng.choice([7.2921159e-5, rng.uniform(1e-3, 0.1)]), i: rng.uniform(0, 3.1416),
               wp: rng.uniform(0, 6.3), node: rng.uniform(0, 6.3)} for _ in range(20)]
    failed = 0
    for name, expr in checks.items():
        worst = 0.0
        for pt in points:
            exact = {s_: sp.Float(v, 50) for s_, v in pt.items()}
            value = abs(expr.evalf(50, subs=exact))
            terms = sum(abs(t.evalf(50, subs=exact)) for t in sp.Add.make_args(sp.expand(expr))) or 1
            worst = max(worst, float(value / terms))
        ok = worst < 1e-35
        failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name} (largest relative residual {worst:.1e})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
