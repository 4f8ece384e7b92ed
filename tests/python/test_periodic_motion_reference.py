"""The forced periodic motion and its multipliers against an independent shooting solver written
here from the model's formulas (docs/model.md: the orbit, the atmosphere, the moments, the
gravity-gradient torque and the nonlinear pitch equation), with scipy's solve_ivp (DOP853) and
Newton's iteration on the one-period map: no part of the engine's model, orbit, atmosphere or shooting is called.
Inputs only (the vehicle's numbers, the density file, the geometry's moment-curve samples) are
read from the same places the engine reads them.

The equation, in the still air (the co-rotating atmosphere is off: the formulas below are the
frozen orbit's in an atmosphere at rest), alpha = psi - phi_v:
  alpha'' = (Q S l / J) C_m(alpha) + A rho v (C_mq (alpha' + phi_v') + C_madot alpha')
            + (3 sigma mu / (2 r^3)) sin(2 (alpha - gamma)) - phi_v'',
Q = rho v^2 / 2, A = S l^2 / (4 J), sigma = (I_zz - I_xx) / J, gamma the flight-path angle,
phi_v' = g nu', phi_v'' = g nu'' + g' nu'^2, g = (1 + e cos nu) / D, D = 1 + e^2 + 2 e cos nu.
It is integrated in the true anomaly nu (dt = dnu / nu'), so that no Kepler equation is solved:
apogee (t = 0) is nu = pi, one period nu in [pi, 3 pi].

The 3U rear-panel vehicle's C_m(alpha) is the geometry's curve, sampled by the engine's panel
model: over the full circle it needs Sentman's closed forms for every panel and the shadowing of
the hinged panels by the body found by ray casting, a model of its own with its own checks
(tests/python/test_aero.py, test_geometry_checks.py). Here the curve's samples are interpolated
by scipy's periodic cubic spline (the same interpolation, written independently).
"""
from __future__ import annotations

import bisect
import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline, PchipInterpolator

import dipte
from dipte import _core

ROOT = Path(__file__).resolve().parents[2]
PROFILE = ROOT / "data" / "density_nrlmsise00_f107_150.txt"
EXAMPLE = ROOT / "data" / "vehicle_3u_rear_panels.toml"
R_E = 6378.1363e3      # [m]
MU = 3.986004415e14    # [m^3/s^2]


class Reference:
    """The nonlinear pitch equation of one vehicle on the 700 x 200 km orbit, written from the
    formulas (the module docstring)."""

    def __init__(self, vehicle, coefficients, curve=None, apogee_km=700.0, perigee_km=200.0):
        ra, rp = R_E + 1e3 * apogee_km, R_E + 1e3 * perigee_km
        self.a, self.e = 0.5 * (ra + rp), (ra - rp) / (ra + rp)
        self.p = self.a * (1 - self.e ** 2)
        self.n = math.sqrt(MU / self.a ** 3)
        self.T = 2 * math.pi / self.n
        rows = _profile_rows(PROFILE)
        self.log_rho = _Piecewise(PchipInterpolator(rows[:, 0], np.log(rows[:, 1])))  # altitude [km]
        S, l, J = vehicle.reference_area, vehicle.reference_length, vehicle.inertia
        self.A = S * l * l / (4 * J)
        self.aero = S * l / J  # Q S l / J = (S l / J) rho v^2 / 2
        self.sigma = (vehicle.inertia_zz - vehicle.inertia_xx) / J
        self.cma, self.cmq, self.cmad = coefficients.cma, coefficients.cmq, coefficients.cmadot
        self.curve = curve  # (spline, its derivative) over alpha [rad], or None: C_ma alpha

    def moment(self, alpha):
        if self.curve is None:
            return self.cma * alpha, self.cma
        return self.curve.value_slope((alpha + math.pi) % (2 * math.pi) - math.pi)

    def rhs(self, nu, y):
        """d/dnu of (alpha, alpha' [rad/s], the 2 x 2 variational matrix's columns)."""
        e = self.e
        c, s = math.cos(nu), math.sin(nu)
        u = 1 + e * c
        nu_dot = self.n * u * u / (1 - e * e) ** 1.5
        nu_ddot = -2 * e * s * nu_dot ** 2 / u
        r = self.p / u
        v = math.sqrt(MU * (2 / r - 1 / self.a))
        rho = math.exp(self.log_rho.value_slope((r - R_E) / 1e3)[0])
        D = 1 + e * e + 2 * e * c
        g, g_nu = u / D, e * (1 - e * e) * s / D ** 2
        phi_rate, phi_acc = g * nu_dot, g * nu_ddot + g_nu * nu_dot ** 2
        gamma = math.atan2(e * s, u)
        alpha, rate = y[0], y[1]
        cm, cm_slope = self.moment(alpha)
        q = 0.5 * rho * v * v
        damping = self.A * rho * v
        gg = 3 * self.sigma * MU / r ** 3
        acc = (self.aero * q * cm + damping * (self.cmq * (rate + phi_rate) + self.cmad * rate)
               + 0.5 * gg * math.sin(2 * (alpha - gamma)) - phi_acc)
        k = self.aero * q * cm_slope + gg * math.cos(2 * (alpha - gamma))
        d = damping * (self.cmq + self.cmad)
        out = [rate, acc]
        for col in (2, 4):
            out += [y[col + 1], k * y[col] + d * y[col + 1]]
        return np.array(out) / nu_dot

    def shot(self, x):
        y0 = [x[0], x[1], 1.0, 0.0, 0.0, 1.0]
        sol = solve_ivp(self.rhs, (math.pi, 3 * math.pi), y0, method="DOP853", rtol=1e-12, atol=1e-14)
        assert sol.success, sol.message
        y = sol.y[:, -1]
        return y[:2], np.array([[y[2], y[4]], [y[3], y[5]]])

    def periodic_motion(self, start=(0.0, 0.0)):
        """Newton shooting with the variational Jacobian, in scaled units (alpha' T / (2 pi)),
        from `start`: x <- x - (Phi - I)^-1 (X(T; x) - x) until the step is below 1e-10 rad, or
        at most 8 steps more (the one-period map's noise at rtol 1e-12, measured 3e-11 to 7e-10
        rad with alpha' T / (2 pi) up to 2e-2 rad: below it Newton only wanders)."""
        scale = self.T / (2 * math.pi)
        S = np.diag([1.0, scale])
        z = np.array([start[0], start[1] * scale])
        for _ in range(12):
            end, M = self.shot([z[0], z[1] / scale])
            step = np.linalg.solve(S @ M @ np.linalg.inv(S) - np.eye(2), S @ end - z)
            z = z - step
            if np.max(np.abs(step)) < 1e-10:
                break
        end, M = self.shot([z[0], z[1] / scale])
        assert np.max(np.abs(S @ end - z)) < 1e-9  # periodic to the map's noise
        return z[0], z[1] / scale, M


class _Piecewise:
    """A scipy piecewise cubic (PchipInterpolator, CubicSpline) evaluated at one point with
    its slope, without scipy's per-call overhead (the integrator calls it 10^5 times)."""

    def __init__(self, spline):
        self.x = list(spline.x)
        self.c = spline.c.T.tolist()  # per interval: c0 (x - x_i)^3 + c1 (x - x_i)^2 + c2 (x - x_i) + c3

    def value_slope(self, x):
        i = min(max(bisect.bisect_right(self.x, x) - 1, 0), len(self.c) - 1)
        c0, c1, c2, c3 = self.c[i]
        d = x - self.x[i]
        return ((c0 * d + c1) * d + c2) * d + c3, (3 * c0 * d + 2 * c1) * d + c2


def _profile_rows(path):
    """(altitude [km], density [kg/m^3]) rows of a profile file: past its # comments and the
    line of column names."""
    rows = []
    for line in Path(path).read_text().splitlines():
        fields = line.replace(",", " ").split()
        if not fields or fields[0].startswith("#"):
            continue
        try:
            rows.append([float(fields[0]), float(fields[1])])
        except ValueError:
            continue  # the column names
    return np.array(rows)


def _compare(model_spec, reference, start=(0.0, 0.0), curve=None):
    motion = dipte.nonlinear.periodic_motion(_core.make_pitch_model(model_spec), curve)
    assert motion.converged
    alpha0, rate0, M = reference.periodic_motion(start)
    # The periodic state: both solvers converge to 1e-10 rad; DOP853 at rtol 1e-12.
    assert motion.alpha0 == pytest.approx(alpha0, abs=1e-9)
    assert motion.alpha_rate0 * reference.T == pytest.approx(rate0 * reference.T, abs=1e-8)
    # Phi_D entrywise (to its largest entry) and phi = tr / (2 sqrt(det)), the Hill multipliers'.
    D = np.array(motion.floquet.damped_monodromy)
    assert np.max(np.abs(D - M)) <= 1e-7 * np.max(np.abs(M))
    phi = 0.5 * np.trace(M) / math.sqrt(np.linalg.det(M))
    assert motion.floquet.phi == pytest.approx(phi, rel=1e-7, abs=1e-7)
    lam = np.sort_complex(np.linalg.eigvals(M))
    got = np.sort_complex(np.array(motion.floquet.damped_multipliers))
    assert np.max(np.abs(got - lam)) <= 1e-7 * max(1.0, np.max(np.abs(lam)))
    return motion, phi


@pytest.mark.parametrize("cma", [-100.0, -80.0])
def test_default_vehicle_against_the_formulas(cma):
    profile = _core.DensityProfile.from_file(str(PROFILE))
    spec = _core.ModelSpec(profile=profile, co_rotating=False).with_values(cma=cma)
    reference = Reference(spec.vehicle, spec.coefficients)
    motion, phi = _compare(spec, reference)
    # Not alpha = 0's multipliers: the motion's amplitude moves phi.
    about_zero = dipte.analyze_point(_core.make_pitch_model(spec.with_options(forcing="none")))
    assert abs(about_zero.phi - phi) > 1e-6


def test_rear_panel_vehicle_against_the_formulas():
    config = dipte.Config().override("aero.model=geometry").override(f"aero.vehicle={json.dumps(str(EXAMPLE))}")
    config = config.override("atmosphere.co_rotating=false").override(f"atmosphere.profile={json.dumps(str(PROFILE))}")
    spec = dipte.config.model_from_config(config)
    assert spec.geometry is not None and not spec.co_rotating
    samples = spec.geometry.curve
    alpha, moment = np.asarray(samples.alpha, dtype=float), np.asarray(samples.moment, dtype=float)
    # Periodic: the +pi sample closes the curve (the engine checks it is C_m(-pi)).
    spline = _Piecewise(CubicSpline(alpha, np.append(moment[:-1], moment[0]), bc_type="periodic"))
    reference = Reference(spec.vehicle, spec.coefficients, curve=spline)
    _compare(spec, reference, curve=dipte.nonlinear.moment_curve(spec.geometry))
