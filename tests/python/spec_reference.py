"""An independent implementation of the pitch model's coefficients (docs/model.md: orbit,
atmosphere, moments, forcing, gravity gradient, co-rotating air) in numpy/scipy, written
from the formulas and not from the engine: the reference the verification tests compare
the engine with.

Everything is derived here in vector form in the perifocal frame (x towards perigee), so
that it does not reuse the engine's scalar formulas: r = r (cos nu, sin nu),
v = sqrt(mu/p) (-sin nu, e + cos nu), a = -mu r / r^3, a' = -mu (v / r^3 - 3 r (r.v) / r^5);
the flow direction is the angle of the in-plane air-relative velocity u = v - w_c J r
(J turns by +90 deg, w_c = omega_E cos i), and its second derivative follows from
u' = a - w_c J v, u'' = a' - w_c J a. Only numpy, scipy and the profile's text file are used.
SI units inside (m, s, kg, rad); km only for the profile's altitude column."""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.interpolate import PchipInterpolator

ROOT = Path(__file__).resolve().parents[2]
R_E = 6378.1363e3          # equatorial Earth radius [m]
MU = 3.986004415e14        # Earth's gravitational parameter [m^3/s^2]
OMEGA_E = 7.2921159e-5     # Earth's rotation rate [rad/s]
MEAN_PROFILE = ROOT / "data" / "density_nrlmsise00_f107_150.txt"  # the embedded "mean" profile


def read_profile(path: Path = MEAN_PROFILE) -> tuple[np.ndarray, np.ndarray]:
    """(altitude [km], density [kg/m^3]) from a profile file's first two columns."""
    rows = [line.split() for line in path.read_text().splitlines()
            if line.strip() and not line.startswith("#")]
    data = np.array([[float(c) for c in r[:2]] for r in rows if r[0][0].isdigit()])
    return data[:, 0], data[:, 1]


def cross(a, b):
    """z component of the planar cross product a x b (arrays of shape (2, n))."""
    return a[0] * b[1] - a[1] * b[0]


def turn(a):
    """J a: a turned by +90 deg in the orbit plane (h x a for a in the plane)."""
    return np.array([-a[1], a[0]])


def angle_and_derivatives(u, du, ddu):
    """The direction angle of u(t), and its first two time derivatives, from u, u', u''."""
    q = np.sum(u * u, axis=0)
    c1 = cross(u, du)
    phi = np.arctan2(u[1], u[0])
    dphi = c1 / q
    ddphi = cross(u, ddu) / q - 2 * np.sum(u * du, axis=0) * c1 / q**2
    return phi, dphi, ddphi


@dataclass
class Reference:
    """The DiPTE case's defaults (docs/model.md, defaults table); any field can be changed."""
    apogee_km: float = 700.0
    perigee_km: float = 200.0
    inclination_deg: float = 51.6
    argument_of_perigee_deg: float = 0.0
    area_m2: float = 0.01
    length_m: float = 0.1
    inertia: float = 0.042        # J = I_yy [kg m^2]
    inertia_xx: float = 4 * (0.1**2 + 0.1**2) / 12
    inertia_zz: float = 0.042
    cmq: float = -10.0
    cmadot: float = 0.0
    cma: float = -1.635
    gravity_gradient: bool = True
    co_rotating: bool = True
    density_scale: float = 1.0
    forcing: str = "kepler"       # "kepler" or "none"
    profile: Path = MEAN_PROFILE

    def __post_init__(self):
        ra, rp = R_E + 1e3 * self.apogee_km, R_E + 1e3 * self.perigee_km
        self.a = (ra + rp) / 2
        self.e = (ra - rp) / (ra + rp)
        self.p = self.a * (1 - self.e**2)
        self.n = math.sqrt(MU / self.a**3)
        self.period = 2 * math.pi / self.n
        h_km, rho = read_profile(self.profile)
        self._log_rho = PchipInterpolator(h_km, np.log(rho), extrapolate=False)
        self._dlog_rho = self._log_rho.derivative()
        self.area_factor = self.area_m2 * self.length_m**2 / (4 * self.inertia)   # A [m^2/(kg m^2)]
        self.sigma = (self.inertia_zz - self.inertia_xx) / self.inertia

    def states(self, t):
        """Kepler's equation by Newton to convergence, from apogee at t = 0."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        M = math.pi + self.n * t
        E = M + self.e * np.sin(M)
        for _ in range(50):
            step = (E - self.e * np.sin(E) - M) / (1 - self.e * np.cos(E))
            E = E - step
            if np.max(np.abs(step)) < 1e-15 * max(1.0, np.max(np.abs(E))):
                break
        nu = 2 * np.arctan2(math.sqrt(1 + self.e) * np.sin(E / 2), math.sqrt(1 - self.e) * np.cos(E / 2))
        r = self.a * (1 - self.e * np.cos(E))
        rv = r * np.array([np.cos(nu), np.sin(nu)])
        vv = math.sqrt(MU / self.p) * np.array([-np.sin(nu), self.e + np.cos(nu)])
        av = -MU * rv / r**3
        radial_rate = np.sum(rv * vv, axis=0) / r
        jerk = -MU * (vv / r**3 - 3 * rv * (r * radial_rate) / r**5)
        return nu, r, rv, vv, av, jerk, radial_rate

    def coefficients(self, t):
        """dict of arrays at t [s]: density, speed (air-relative), damping d [1/s], damping_rate
        d' [1/s^2], aero_stiffness, gravity_stiffness, stiffness k [1/s^2], forcing (theta''
        plus the gravity-gradient forcing) [rad/s^2], hill b [1/s^2]."""
        nu, r, rv, vv, av, jerk, rdot = self.states(t)
        wc = OMEGA_E * math.cos(math.radians(self.inclination_deg)) if self.co_rotating else 0.0
        u, du, ddu = vv - wc * turn(rv), av - wc * turn(vv), jerk - wc * turn(av)
        phi, dphi, ddphi = angle_and_derivatives(u, du, ddu)
        if self.co_rotating:
            s, lat = OMEGA_E * math.sin(math.radians(self.inclination_deg)), math.radians(self.argument_of_perigee_deg) + nu
            nudot = cross(rv, vv) / r**2
            z, dz = s * r * np.cos(lat), s * (rdot * np.cos(lat) - r * np.sin(lat) * nudot)
        else:
            z = dz = np.zeros_like(r)
        speed = np.sqrt(np.sum(u * u, axis=0) + z * z)
        dspeed = (np.sum(u * du, axis=0) + z * dz) / speed
        h_km = (r - R_E) / 1e3
        log_rho = self._log_rho(h_km)
        if not np.all(np.isfinite(log_rho)):
            raise ValueError("altitude outside the profile")
        rho = self.density_scale * np.exp(log_rho)
        drho = rho * self._dlog_rho(h_km) * rdot / 1e3
        A, w = self.area_factor, self.cmq + self.cmadot
        d = A * w * rho * speed
        dd = A * w * (drho * speed + rho * dspeed)
        k_aero = 2 * A * self.cma / self.length_m * rho * speed**2
        gamma = nu + math.pi / 2 - phi   # the flight-path angle of the air-relative flow
        if self.gravity_gradient:
            k_g = 3 * self.sigma * MU / r**3 * np.cos(2 * gamma)
            f_g = -1.5 * self.sigma * MU / r**3 * np.sin(2 * gamma)
        else:
            k_g = f_g = np.zeros_like(r)
        theta2 = -ddphi if self.forcing == "kepler" else np.zeros_like(r)
        k = k_aero + k_g
        return dict(density=rho, speed=speed, damping=d, damping_rate=dd, aero_stiffness=k_aero,
                    gravity_stiffness=k_g, stiffness=k, forcing=theta2 + f_g, gravity_forcing=f_g,
                    hill=-k + dd / 2 - d * d / 4)

    def _propagators(self, t0: float, t1: float, steps: int, hill: bool) -> np.ndarray:
        """The classical RK4 step propagators (steps, m, m) of y' = A(t) y over [t0, t1]:
        Hill's [[0, 1], [-b, 0]] (m = 2), or the forced pitch equation with a constant third
        state, [[0, 1, 0], [k, d, forcing], [0, 0, 0]] (m = 3). A fixed-step method of
        another family than the engine's (CVODE's Adams, the Magnus steps of the fast path),
        evaluated on the whole grid at once."""
        h = (t1 - t0) / steps
        c = self.coefficients(t0 + 0.5 * h * np.arange(2 * steps + 1))
        m = 2 if hill else 3
        A = np.zeros((2 * steps + 1, m, m))
        A[:, 0, 1] = 1
        if hill:
            A[:, 1, 0] = -c["hill"]
        else:
            A[:, 1, 0], A[:, 1, 1], A[:, 1, 2] = c["stiffness"], c["damping"], c["forcing"]
        A0, Am, A1 = A[0:-1:2], A[1::2], A[2::2]
        eye = np.eye(m)
        K1 = A0
        K2 = Am @ (eye + 0.5 * h * K1)
        K3 = Am @ (eye + 0.5 * h * K2)
        K4 = A1 @ (eye + h * K3)
        return eye + h / 6 * (K1 + 2 * K2 + 2 * K3 + K4)

    @staticmethod
    def _product(P: np.ndarray) -> np.ndarray:
        """P[-1] @ ... @ P[0] over the first axis of (..., n, m, m) stacks (axis -3), by halving."""
        while P.shape[-3] > 1:
            if P.shape[-3] % 2:
                pad = np.broadcast_to(np.eye(P.shape[-1]), P.shape[:-3] + (1,) + P.shape[-2:])
                P = np.concatenate([P, pad], axis=-3)
            P = P[..., 1::2, :, :] @ P[..., 0::2, :, :]
        return P[..., 0, :, :]

    def hill_monodromy(self, steps: int = 1 << 14) -> tuple[np.ndarray, float]:
        """(X(T), bound on phi's error) for X' = [[0, 1], [-b, 0]] X, X(0) = I: RK4 on `steps`
        and on 2 `steps` uniform steps, Richardson-extrapolated (the fourth-order error
        cancels). The bound is the extrapolation's change of phi = tr X / 2,
        |phi_2N - phi_N| / 15, the fine run's error estimate: larger than the extrapolated
        value's own error."""
        coarse = self._product(self._propagators(0.0, self.period, steps, hill=True))
        fine = self._product(self._propagators(0.0, self.period, 2 * steps, hill=True))
        return (16 * fine - coarse) / 15, abs(float(np.trace(fine) - np.trace(coarse))) / 30

    def pitch(self, alpha0: float, rate0: float, t_end: float, outputs: int, steps_per_output: int = 1024):
        """(t, alpha, alpha') of alpha'' = d alpha' + k alpha + forcing on `outputs` + 1 uniform
        output times over [0, t_end] (RK4, steps_per_output steps between outputs)."""
        P = self._propagators(0.0, t_end, outputs * steps_per_output, hill=False)
        segments = self._product(P.reshape(outputs, steps_per_output, 3, 3))
        y = np.empty((outputs + 1, 3))
        y[0] = [alpha0, rate0, 1.0]
        for i in range(outputs):
            y[i + 1] = segments[i] @ y[i]
        return np.linspace(0.0, t_end, outputs + 1), y[:, 0], y[:, 1]


def fourier_fit(ref: Reference, harmonics: int = 10, samples: int = 502):
    """a_0 and S_r = sum (rho_i - exp(f(t_i)))^2 of the least-squares Fourier fit of log rho on
    `samples` uniform times t_i = i T / N (the fit's default sampling)."""
    t = np.arange(samples) * ref.period / samples
    rho = ref.coefficients(t)["density"]
    w = 2 * math.pi / ref.period
    # Column order of the engine's fourier family: a_0, then (sin, cos) per harmonic; only a_0
    # and S_r are compared, which do not depend on the order.
    Z = np.column_stack([np.ones_like(t)] + [f(j * w * t) for j in range(1, harmonics + 1) for f in (np.sin, np.cos)])
    coef, *_ = np.linalg.lstsq(Z, np.log(rho), rcond=None)
    return float(coef[0]), float(np.sum((rho - np.exp(Z @ coef)) ** 2))
