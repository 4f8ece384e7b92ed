#!/usr/bin/env python3
"""Symbolic derivation and check (sympy) of the linear roll-yaw model in docs/model.md ("Roll
and yaw"), the matrix A(t) that cpp/src/roll_yaw.cpp (roll_yaw_matrix) evaluates.

From first principles, with no small-angle shortcut before the last step:

- the reference frame: x_R along the body's reference pitch attitude, at the inertial angle
  chi(t) = phi_rel(t) + alpha(t) in the orbit plane, y_R = -h (h the orbit normal), z_R = x_R x y_R;
  the body C = [x_R y_R z_R] R_z(psi) R_x(phi) (roll phi about x, yaw psi about z);
- the body rates from C^T C', Euler's equations I omega' + omega x I omega = M, the gravity-
  gradient torque 3 mu / r^3 (r_B x I r_B) with the radius at the inertial angle
  nu = phi_rel + gamma - pi/2 (gamma the air-relative flight-path angle), the sideslip
  beta = asin(v_y / |v|) of the in-plane air-relative flow at the angle phi_rel, the aerodynamic
  moments L = Q S l (C_lbeta beta + C_lp p^ + C_lr r^), N = ..., with the body rates relative to
  the air that turns at W about h;
- linearised in (phi, psi) about 0 and solved for (phi'', psi'').

Checks: (1) roll = yaw = 0 solves the equations (no torque about x or z); (2) the linear
equations equal the matrix of docs/model.md entry by entry (exactly, by sp.simplify);
(3) on a circular orbit without aerodynamics (Theta = n, alpha = gamma = 0, mu / r^3 = n^2) the
characteristic polynomial is s^4 + (1 + 3 k_R + k_R k_Y) n^2 s^2 + 4 k_R k_Y n^4 (DeBra-Delp),
and with the sign of omega_y flipped its constant term is not. Prints one line per check,
exits 1 on a failure.

    .venv/bin/python tools/check_roll_yaw.py
"""
from __future__ import annotations

import sys

import sympy as sp


def rot_x(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(a):
    c, s = sp.cos(a), sp.sin(a)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def derive(omega_y_sign=1):
    """(phi'', psi'') linear in (phi, psi, phi', psi'), as a 2 x 4 coefficient matrix."""
    t = sp.Symbol("t", real=True)
    Ixx, Iyy, Izz, m, W = sp.symbols("I_xx I_yy I_zz m W", positive=True)
    gamma = sp.Symbol("gamma", real=True)
    Sl, l2, P, Q = sp.symbols("Sl l2 P Q", real=True)  # S l s / 2, S l^2 s / 4 (per unit I), rho V^2, rho V
    Clb, Cnb, Clp, Clr, Cnp, Cnr = sp.symbols("C_lbeta C_nbeta C_lp C_lr C_np C_nr", real=True)
    eps = sp.Symbol("epsilon")
    phi_f, psi_f, chi_f, alpha_f = (sp.Function(n)(t) for n in ("phi", "psi", "chi", "alpha"))
    phi, psi = eps * phi_f, eps * psi_f  # order of smallness

    # Reference frame in inertial (orbit-plane) coordinates, h = e_3.
    x_R = sp.Matrix([sp.cos(chi_f), sp.sin(chi_f), 0])
    y_R = sp.Matrix([0, 0, -1])
    z_R = x_R.cross(y_R)
    C = sp.Matrix.hstack(x_R, y_R, z_R) * rot_z(psi) * rot_x(phi)
    Om = C.T * C.diff(t)
    omega = sp.Matrix([Om[2, 1], Om[0, 2], Om[1, 0]])
    I = sp.diag(Ixx, Iyy, Izz)

    # Gravity gradient: the radius at nu = phi_rel + gamma - pi/2, phi_rel = chi - alpha.
    nu = chi_f - alpha_f + gamma - sp.pi / 2
    r_B = C.T * sp.Matrix([sp.cos(nu), sp.sin(nu), 0])
    M_gg = 3 * m * r_B.cross(I * r_B)
    # Sideslip from the in-plane air-relative flow at phi_rel.
    v_B = C.T * sp.Matrix([sp.cos(chi_f - alpha_f), sp.sin(chi_f - alpha_f), 0])
    beta = sp.asin(v_B[1])
    # Rates relative to the air turning at W about h (in body axes: C^T (W h)).
    w_rel = omega - C.T * sp.Matrix([0, 0, W])
    L = Ixx * (Sl / Ixx * Clb * P * beta + l2 / Ixx * Q * (Clp * w_rel[0] + Clr * w_rel[2]))
    N = Izz * (Sl / Izz * Cnb * P * beta + l2 / Izz * Q * (Cnp * w_rel[0] + Cnr * w_rel[2]))
    # omega_y_sign = -1: the sign slip the circular check must catch (omega_y of the wrong sign in
    # Euler's gyroscopic term, the kinematics kept).
    w_e = sp.Matrix([omega[0], omega_y_sign * omega[1], omega[2]])
    euler = I * omega.diff(t) + w_e.cross(I * w_e) - M_gg - sp.Matrix([L, 0, N])

    # The time functions' derivatives as plain symbols, then the first order in eps by
    # differentiation at eps = 0 (no expand, no simplify: the checks evaluate numerically).
    p0, q0, p1, q1, p2, q2 = sp.symbols("phi psi phi1 psi1 phi2 psi2", real=True)
    Theta, Theta_rate = sp.symbols("Theta Theta_rate", real=True)
    a0, a1, a2 = sp.symbols("alpha alpha1 alpha2", real=True)
    plain = [(phi_f.diff(t, 2), p2), (psi_f.diff(t, 2), q2), (chi_f.diff(t, 2), Theta_rate),
             (alpha_f.diff(t, 2), a2), (phi_f.diff(t), p1), (psi_f.diff(t), q1), (chi_f.diff(t), Theta),
             (alpha_f.diff(t), a1), (phi_f, p0), (psi_f, q0), (alpha_f, a0)]
    chi = sp.Symbol("chi", real=True)

    def plainify(e):
        for f, x in plain:
            e = e.subs(f, x)
        return e.subs(chi_f, chi)

    zeroth = [plainify(euler[k].subs(eps, 0)) for k in (0, 2)]
    first = [plainify(sp.diff(euler[k], eps).subs(eps, 0)) for k in (0, 2)]
    # Linear in (phi, psi, phi', psi', phi'', psi''): the coefficients by differentiation.
    J = sp.Matrix([[sp.diff(f, x) for x in (p0, q0, p1, q1, p2, q2)] for f in first])
    mass, stiff = J[:, 4:], J[:, :4]
    rows = -mass.inv() * stiff  # (phi'', psi'') = rows (phi, psi, phi', psi')
    syms = dict(Ixx=Ixx, Iyy=Iyy, Izz=Izz, m=m, W=W, gamma=gamma, Sl=Sl, l2=l2, P=P, Q=Q, Clb=Clb, Cnb=Cnb,
                Clp=Clp, Clr=Clr, Cnp=Cnp, Cnr=Cnr, Theta=Theta, Theta_rate=Theta_rate, alpha=a0, chi=chi,
                alpha1=a1, alpha2=a2)
    return zeroth, [[rows[k, j] for j in range(4)] for k in range(2)], syms


def random_point(s, rng):
    """Random values (a rigid body's inertias) for every symbol, at 40 digits."""
    Ixx, Izz = rng.uniform(0.5, 2), rng.uniform(0.5, 2)
    Iyy = rng.uniform(abs(Izz - Ixx), Ixx + Izz)
    values = {s["Ixx"]: Ixx, s["Iyy"]: Iyy, s["Izz"]: Izz}
    for name, sym in s.items():
        if sym not in values:
            values[sym] = rng.uniform(-1.5, 1.5) if name not in ("m", "W") else rng.uniform(0.1, 2)
    return {k: sp.Float(v, 40) for k, v in values.items()}


def docs_matrix(s):
    """docs/model.md's rows (as cpp/src/roll_yaw.cpp writes them), for phi'' and psi''."""
    Ixx, Iyy, Izz, m, W = s["Ixx"], s["Iyy"], s["Izz"], s["m"], s["W"]
    a, g = s["alpha"], s["gamma"]
    kR, kY = (Iyy - Izz) / Ixx, (Iyy - Ixx) / Izz
    gx, gz = 3 * (Izz - Iyy) / Ixx, 3 * (Iyy - Ixx) / Izz
    Th, Thr, Tha = s["Theta"], s["Theta_rate"], s["Theta"] - W
    G, H = m * sp.cos(2 * g), m * sp.sin(2 * g)
    mc2, ms2 = G * sp.cos(2 * a) + H * sp.sin(2 * a), G * sp.sin(2 * a) - H * sp.cos(2 * a)
    P, Q = s["P"], s["Q"]
    Lb, Lp, Lr = s["Sl"] * s["Clb"] / Ixx, s["l2"] * s["Clp"] / Ixx, s["l2"] * s["Clr"] / Ixx
    Nb, Np, Nr = s["Sl"] * s["Cnb"] / Izz, s["l2"] * s["Cnp"] / Izz, s["l2"] * s["Cnr"] / Izz
    sa, ca = sp.sin(a), sp.cos(a)
    roll = [-kR * Th**2 + gx * (m + mc2) / 2 - Lb * P * sa + Lr * Q * Tha,
            Thr - gx * ms2 / 2 - Lb * P * ca - Lp * Q * Tha,
            Lp * Q,
            (1 - kR) * Th + Lr * Q]
    yaw = [-Thr + gz * ms2 / 2 - Nb * P * sa + Nr * Q * Tha,
           -kY * Th**2 - gz * (m - mc2) / 2 - Nb * P * ca - Np * Q * Tha,
           -(1 - kY) * Th + Np * Q,
           Nr * Q]
    return [roll, yaw]


def circular_polynomial(rows, s):
    """The characteristic polynomial minus DeBra-Delp's, and its constant term minus 4 k_R k_Y n^4."""
    n, z = sp.symbols("n s", positive=True)
    sub = {s["Theta"]: n, s["Theta_rate"]: 0, s["gamma"]: 0, s["m"]: n**2, s["P"]: 0, s["Q"]: 0, s["alpha"]: 0,
           s["chi"]: 0, s["alpha1"]: 0, s["alpha2"]: 0}
    A = sp.zeros(4, 4)
    A[0, 2] = A[1, 3] = 1
    for k in range(2):
        for j in range(4):
            A[2 + k, j] = sp.simplify(rows[k][j].subs(sub))
    char = sp.expand((z * sp.eye(4) - A).det())
    kR = (s["Iyy"] - s["Izz"]) / s["Ixx"]
    kY = (s["Iyy"] - s["Ixx"]) / s["Izz"]
    expected = z**4 + (1 + 3 * kR + kR * kY) * n**2 * z**2 + 4 * kR * kY * n**4
    return sp.simplify(char - expected), sp.simplify(char.coeff(z, 0) - 4 * kR * kY * n**4)


def main() -> int:
    import random

    failures = 0

    def report(name, ok, detail=""):
        nonlocal failures
        failures += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name}{detail}")

    zeroth, rows, s = derive()
    docs = docs_matrix(s)
    rng = random.Random(1)
    names = ["phi", "psi", "phi'", "psi'"]
    worst_zero, worst = 0.0, [[0.0] * 4 for _ in range(2)]
    for _ in range(20):
        x = random_point(s, rng)
        worst_zero = max(worst_zero, *(abs(sp.N(z.subs(x), 40)) for z in zeroth))
        for k in range(2):
            for j in range(4):
                d, e = sp.N(rows[k][j].subs(x), 40), sp.N(docs[k][j].subs(x), 40)
                worst[k][j] = max(worst[k][j], abs(d - e) / (1 + abs(e)))
    report("roll = yaw = 0 solves the x and z equations", worst_zero < 1e-30, f" (max residual {float(worst_zero):.1e})")
    for k, eq in enumerate(("phi''", "psi''")):
        for j in range(4):
            report(f"{eq} on {names[j]} as docs/model.md", worst[k][j] < 1e-30,
                   f" (max relative difference {float(worst[k][j]):.1e} at 20 random points)")
    residual, _ = circular_polynomial(rows, s)
    report("circular, no aerodynamics: the DeBra-Delp characteristic polynomial", residual == 0)
    _, rows_flipped, s_flipped = derive(omega_y_sign=-1)
    _, constant = circular_polynomial(rows_flipped, s_flipped)
    report("a sign slip in omega_y changes the constant term", constant != 0, f" (by {constant})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
