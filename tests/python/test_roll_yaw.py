"""The linear roll-yaw model (docs/model.md, "Roll and yaw"): the circular orbit's closed form
(DeBra-Delp) at points and over a chart, the default's neutral roll, the monodromy at e > 0 with
aerodynamics against finite differences of an independent nonlinear rigid-body model written
here (quaternions, Euler's equations, scipy DOP853), the point output and bad input."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import dipte
from dipte import cli

MU, R_E, OMEGA_E = 3.986004415e14, 6378.1363e3, 7.2921159e-5  # SPEC's constants [m^3/s^2], [m], [rad/s]


def inertias(k_r, k_y, j=1.0):
    """(I_xx, I_zz) [kg m^2] for I_yy = j from k_R = (I_yy - I_zz) / I_xx, k_Y = (I_yy - I_xx) / I_zz."""
    return j * (1 - k_y) / (1 - k_r * k_y), j * (1 - k_r) / (1 - k_r * k_y)


def debra_delp_multipliers(k_r, k_y, n, period):
    roots = np.roots([1, 0, (1 + 3 * k_r + k_r * k_y) * n**2, 0, 4 * k_r * k_y * n**4])
    return np.exp(roots * period)


def debra_delp_stable(k_r, k_y):
    return k_r * k_y > 0 and 1 + 3 * k_r + k_r * k_y > 4 * math.sqrt(k_r * k_y)


def circular_spec(k_r=0.5, k_y=2 / 3):
    ixx, izz = inertias(k_r, k_y)
    vehicle = dipte.model.Vehicle(inertia=1.0, inertia_xx=ixx, inertia_zz=izz)
    return dipte.ModelSpec(apogee_km=400, perigee_km=400, vehicle=vehicle,
                           coefficients=dipte.model.AeroCoefficients(0, 0, 0))


@pytest.mark.parametrize("k_r, k_y", [(0.5, 2 / 3), (-0.05, -0.9), (-0.5, 0.25)])
def test_circular_orbit_multipliers_are_exp_sT(k_r, k_y):
    spec = circular_spec(k_r, k_y)
    model = dipte.model.make_pitch_model(spec)
    n = dipte.model.spec_orbit(spec).mean_motion
    expected = list(debra_delp_multipliers(k_r, k_y, n, model.period))
    r = dipte.floquet.roll_yaw(model)
    for m in r.multipliers:  # greedy matching, relative to max(1, |expected|)
        best = min(expected, key=lambda x: abs(x - m))
        assert abs(best - m) <= 1e-7 * max(1, abs(best)), (m, best)
        expected.remove(best)
    assert r.classification == ("stable" if debra_delp_stable(k_r, k_y) else "unstable")
    assert r.reference_label == "periodic motion"


@pytest.mark.parametrize("path", ["fast", "cvode"])
def test_chart_over_the_inertias_is_debra_delps_region_cell_for_cell(path):
    # A chart over the registry's inertia_xx and inertia_zz at I_yy = J = 1 kg m^2: each cell's
    # (k_R, k_Y) decides DeBra-Delp's verdict; cells whose multipliers nearly coincide (a
    # resonance) are boundaries and are not compared. On both paths (fast: the default).
    ixx = np.linspace(0.5, 1.4, 6)  # every cell a rigid body's: |I_zz - I_xx| <= 1 <= I_xx + I_zz
    izz = np.linspace(0.6, 1.45, 6)
    spec = circular_spec()
    chart = dipte.floquet.roll_yaw_chart([dipte.chart.SweepAxis("inertia_xx", list(ixx)), dipte.chart.SweepAxis("inertia_zz", list(izz))],
                                 spec, reference="alpha_zero", path=path)
    assert chart["path"] == path and (chart["steps_per_period"] > 0) == (path == "fast")
    n, period = dipte.model.spec_orbit(spec).mean_motion, dipte.model.make_pitch_model(spec).period
    compared = 0
    for a, x in enumerate(ixx):
        for b, z in enumerate(izz):
            k_r, k_y = (1 - z) / x, (1 - x) / z
            lam = debra_delp_multipliers(k_r, k_y, n, period)
            if min(abs(lam[i] - lam[j]) for i in range(4) for j in range(i + 1, 4)) < 1e-3:
                continue
            assert (chart["class_names"][a, b] == "stable") == debra_delp_stable(k_r, k_y), (x, z, chart["class_names"][a, b])
            compared += 1
    assert compared >= 20


def scaled(monodromy, period):
    """The monodromy with the rates in rad per T / (2 pi): the matrix the error estimates are of."""
    w = 2 * math.pi / period
    d = np.array([1, 1, w, w])
    return np.asarray(monodromy) / d[:, None] * d[None, :]


def bauer_fike(m, e):
    """A bound on the eigenvalues' error of m from an entry bound e: cond_2(V) ||E||_2 <= cond_2(V) 4 e."""
    _, v = np.linalg.eig(m)
    return np.linalg.cond(v) * 4 * e


@pytest.mark.parametrize("reference", ["periodic_motion", "alpha_zero"])
@pytest.mark.parametrize("k_r, k_y", [(0.5, 2 / 3), (-0.05, -0.9), (-0.5, 0.25), (0.3, -0.5)])
def test_fast_path_circular_orbit_multipliers_are_exp_sT(k_r, k_y, reference):
    # The fast path against the closed form, within the Bauer-Fike bound of its own estimate.
    spec = circular_spec(k_r, k_y)
    model = dipte.model.make_pitch_model(spec)
    n = dipte.model.spec_orbit(spec).mean_motion
    expected = list(debra_delp_multipliers(k_r, k_y, n, model.period))
    r = dipte.floquet.roll_yaw(model, reference=reference, path="fast")
    assert r.path == "fast" and r.steps > 0
    bound = bauer_fike(scaled(r.monodromy, model.period), r.error_estimate)
    for m in r.multipliers:
        best = min(expected, key=lambda x: abs(x - m))
        assert abs(best - m) <= bound, (m, best, bound)
        expected.remove(best)
    assert r.classification == ("stable" if debra_delp_stable(k_r, k_y) else "unstable")


def test_fast_path_against_scipy_on_the_same_coefficients():
    # An independent integrator (scipy's DOP853) on x' = A(t) x with the engine's A(t) about
    # alpha = 0 (roll_yaw_matrix_at), on the eccentric orbit with aerodynamics: every scaled entry
    # within the fast path's estimate plus scipy's (its change from rtol 1e-11 to 1e-13).
    from dipte import _core
    spec = dipte.ModelSpec(vehicle=dipte.model.Vehicle(inertia_zz=1.03 * dipte.ModelSpec().vehicle.inertia_zz),
                           coefficients=dipte.model.AeroCoefficients(cma=-4.0, cnbeta=1.635, cnr=-10.0))
    model = dipte.model.make_pitch_model(spec)

    def rhs(t, y):
        return (_core.roll_yaw_matrix_at(model, t) @ y.reshape(4, 4)).ravel()

    def monodromy(rtol):
        sol = solve_ivp(rhs, (0, model.period), np.eye(4).ravel(), method="DOP853", rtol=rtol, atol=rtol * 1e-2)
        return scaled(sol.y[:, -1].reshape(4, 4), model.period)

    tight, loose = monodromy(1e-13), monodromy(1e-11)
    fast = dipte.floquet.roll_yaw(model, reference="alpha_zero", path="fast")
    allowed = fast.error_estimate + np.abs(tight - loose).max()
    assert np.abs(scaled(fast.monodromy, model.period) - tight).max() <= allowed
    # Liouville: int tr A dt, which the yaw damping C_nr makes non-zero, against scipy's quadrature.
    from scipy.integrate import quad
    trace = quad(lambda t: np.trace(_core.roll_yaw_matrix_at(model, t)), 0, model.period, limit=400, epsabs=1e-12)[0]
    assert fast.damping_integral == pytest.approx(trace, rel=1e-8, abs=1e-10)


def test_fast_path_agrees_with_cvode_within_the_estimates():
    # Points of the eccentric orbit about the periodic motion, against CVODE at rtol 1e-13.
    tight = dipte.pitch.IntegratorOptions("adams", 1e-13, 1e-15, 1000000)
    v = dipte.ModelSpec().vehicle
    for ixx, izz, cma in [(1.0, 1.0, -1.635), (1.2, 0.95, -5.0), (2.0, 0.85, -1.0)]:
        spec = dipte.ModelSpec(vehicle=dipte.model.Vehicle(inertia_xx=ixx * v.inertia_xx, inertia_zz=izz * v.inertia_zz),
                               coefficients=dipte.model.AeroCoefficients(cma=cma))
        model = dipte.model.make_pitch_model(spec)
        fast = dipte.floquet.roll_yaw(model, path="fast")
        slow = dipte.floquet.roll_yaw(model, integrator=tight)
        difference = np.abs(scaled(fast.monodromy, model.period) - scaled(slow.monodromy, model.period)).max()
        assert difference <= fast.error_estimate + slow.error_estimate, (ixx, izz, cma)
        if "boundary" not in (fast.classification, slow.classification):
            assert fast.classification == slow.classification, (ixx, izz, cma)


def test_stability_chart_holds_the_roll_yaw_verdict_and_its_files_round_trip(tmp_path):
    axes = [dipte.chart.SweepAxis("inertia_zz", [0.97 * dipte.ModelSpec().vehicle.inertia_zz,
                                           1.03 * dipte.ModelSpec().vehicle.inertia_zz]),
            dipte.chart.SweepAxis("cma", [-3.0, -1.0])]
    plain = dipte.stability_chart(axes, threads=1)
    assert plain.roll_yaw_class is None and "roll_yaw" not in plain.inputs
    chart = dipte.stability_chart(axes, threads=1, roll_yaw=True)
    np.testing.assert_array_equal(chart.phi, plain.phi)
    alone = dipte.floquet.roll_yaw_chart(axes, threads=1)
    np.testing.assert_array_equal(chart.roll_yaw_class, alone["classes"])
    np.testing.assert_array_equal(chart.roll_yaw_spectral_radius, alone["spectral_radius"])
    assert chart.inputs["roll_yaw"] is True and chart.inputs["roll_yaw_reference"] == "periodic_motion"
    assert 0 <= chart.roll_yaw_fraction("unstable") <= 1
    for save, load, name in [(chart.save_npz, dipte.chart.Chart.load_npz, "c.npz"),
                             (chart.save_csv, dipte.chart.Chart.load_csv, "c.csv")]:
        back = load(save(tmp_path / name))
        for k in ("roll_yaw_class", "roll_yaw_spectral_radius", "roll_yaw_error_estimate", "phi", "hill_class"):
            np.testing.assert_array_equal(getattr(back, k), getattr(chart, k), err_msg=f"{name} {k}")
        assert back.roll_yaw_class.dtype == np.int8
    # The pitch chart's files stay as they were: no roll-yaw column or array.
    back = dipte.chart.Chart.load_csv(plain.save_csv(tmp_path / "plain.csv"))
    assert back.roll_yaw_class is None and "roll_yaw" not in (tmp_path / "plain.csv").read_text()
    # The engine's writer (dipte_sweep's, sweep.roll_yaw = true) and the Python reader agree.
    import subprocess
    import sys
    from pathlib import Path
    izz = dipte.ModelSpec().vehicle.inertia_zz
    axes_toml = (f"sweep.axes=[{{name='inertia_zz',start={0.97 * izz!r},stop={1.03 * izz!r},num=2,scale='linear'}},"
                 "{name='cma',start=-3.0,stop=-1.0,num=2,scale='linear'}]")
    run = subprocess.run([str(Path(sys.executable).parent / "dipte_sweep"), "--set", axes_toml, "--set",
                          "sweep.roll_yaw=true", "--threads", "1", "--npz", "e.npz", "--csv", "e.csv"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0 and "roll-yaw (about the periodic motion)" in run.stderr, run.stderr
    engine = dipte.stability_chart([dipte.chart.SweepAxis("inertia_zz", [0.97 * izz, 1.03 * izz]),
                                    dipte.chart.SweepAxis("cma", [-3.0, -1.0])], threads=1, roll_yaw=True)
    for back in (dipte.chart.Chart.load_npz(tmp_path / "e.npz"), dipte.chart.Chart.load_csv(tmp_path / "e.csv")):
        np.testing.assert_array_equal(back.roll_yaw_class, engine.roll_yaw_class)
        np.testing.assert_array_equal(back.roll_yaw_spectral_radius, engine.roll_yaw_spectral_radius)
        np.testing.assert_array_equal(back.roll_yaw_error_estimate, engine.roll_yaw_error_estimate)
    with pytest.raises(dipte.InputError, match="alpha_one"):
        dipte.stability_chart(axes, threads=1, roll_yaw=True, roll_yaw_reference="alpha_one")


def test_default_is_neutral_and_the_knife_edge_unstable():
    r = dipte.floquet.roll_yaw(dipte.model.make_pitch_model(dipte.ModelSpec()))
    assert r.classification == "neutral" and r.spectrum.repeated == 1
    edge = dipte.ModelSpec().with_values(inertia_zz=0.042 * 1.0005)
    assert dipte.floquet.roll_yaw(dipte.model.make_pitch_model(edge)).classification == "unstable"
    zero = dipte.floquet.roll_yaw(dipte.model.make_pitch_model(dipte.ModelSpec()), reference="alpha_zero")
    assert zero.reference_label == "alpha = 0" and zero.reference_max_abs_alpha == 0


# ----- an independent nonlinear rigid-body model (no engine model code) -----

def kepler(t, a, e):
    """r [m], nu [rad], position and velocity in the orbit plane (h = +z) at t [s] after apogee."""
    n = math.sqrt(MU / a**3)
    M = math.pi + n * t
    E = M
    for _ in range(50):
        step = (E - e * math.sin(E) - M) / (1 - e * math.cos(E))
        E -= step
        if abs(step) < 1e-15:
            break
    nu = 2 * math.atan2(math.sqrt(1 + e) * math.sin(E / 2), math.sqrt(1 - e) * math.cos(E / 2))
    p = a * (1 - e * e)
    r = p / (1 + e * math.cos(nu))
    k = math.sqrt(MU / p)
    pos = np.array([r * math.cos(nu), r * math.sin(nu), 0.0])
    vel = np.array([-k * math.sin(nu), k * (e + math.cos(nu)), 0.0])
    return r, pos, vel


def quat_matrix(q):
    """Body-to-inertial rotation matrices (K, 3, 3) of unit quaternions q (K, 4), scalar first."""
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)


def matrix_quat(C):
    w = math.sqrt(max(0.0, 1 + C[0, 0] + C[1, 1] + C[2, 2])) / 2
    if w > 1e-3:
        return np.array([w, (C[2, 1] - C[1, 2]) / (4 * w), (C[0, 2] - C[2, 0]) / (4 * w), (C[1, 0] - C[0, 1]) / (4 * w)])
    x = math.sqrt(max(0.0, 1 + C[0, 0] - C[1, 1] - C[2, 2])) / 2
    return np.array([(C[2, 1] - C[1, 2]) / (4 * x), x, (C[0, 1] + C[1, 0]) / (4 * x), (C[0, 2] + C[2, 0]) / (4 * x)])


class RigidBody:
    """Attitude (quaternion) and body rates of K copies of the vehicle on a Kepler orbit, in the
    co-rotating air of an equatorial orbit (the air turns at omega_E about the orbit normal, no
    crossflow): Euler's equations with the gravity-gradient torque 3 mu / r^3 r_B x I r_B and the
    aerodynamic moments L, M, N from the derivatives (SPEC's conventions: beta = asin(v_y / V),
    alpha = atan2(-v_z, v_x) about +h = -y, rates relative to the air over l / (2 V))."""

    def __init__(self, a, e, I, S, l, rho0, h0, scale_height, c):
        self.a, self.e, self.I, self.S, self.l = a, e, np.asarray(I), S, l
        self.rho0, self.h0, self.H, self.c = rho0, h0, scale_height, c

    def air(self, t):
        r, pos, vel = kepler(t, self.a, self.e)
        v_rel = vel - OMEGA_E * np.cross([0, 0, 1.0], pos)
        rho = self.rho0 * math.exp(-(r - R_E - self.h0) / self.H)
        return r, pos, v_rel, rho

    def rhs(self, t, y):
        K = y.size // 7
        Y = y.reshape(K, 7)
        q, w = Y[:, :4], Y[:, 4:]
        r, pos, v_rel, rho = self.air(t)
        C = quat_matrix(q / np.linalg.norm(q, axis=1, keepdims=True))
        Ct = np.transpose(C, (0, 2, 1))
        r_B = Ct @ (pos / r)
        I = self.I
        M = 3 * MU / r**3 * np.cross(r_B, r_B * I)
        v_B = Ct @ v_rel
        V = np.linalg.norm(v_rel)
        w_rel = w - Ct @ np.array([0, 0, OMEGA_E])
        qsl = 0.5 * rho * V * V * self.S * self.l
        c = self.c
        beta = np.arcsin(v_B[:, 1] / V)
        alpha = np.arctan2(-v_B[:, 2], v_B[:, 0])
        p_hat, q_hat, r_hat = (w_rel[:, 0], -w_rel[:, 1], w_rel[:, 2]) * np.array(self.l / (2 * V))
        M = M + qsl * np.stack([c["clbeta"] * beta + c["clp"] * p_hat + c["clr"] * r_hat,
                                -(c["cma"] * alpha + c["cmq"] * q_hat),
                                c["cnbeta"] * beta + c["cnp"] * p_hat + c["cnr"] * r_hat], -1)
        dw = (M - np.cross(w, w * I)) / I
        qw, qv = q[:, :1], q[:, 1:]
        dq = 0.5 * np.concatenate([-(qv * w).sum(1, keepdims=True), qw * w + np.cross(qv, w)], 1)
        return np.concatenate([dq, dw], 1).ravel()

    def frame(self, t, alpha, alpha_rate, dt=0.01):
        """The reference attitude (x at the flow direction turned by alpha, y = -h) and its rate
        Theta = phi_rel' + alpha' about +h, phi_rel' by a central difference over +-dt [s]."""
        def direction(s):
            v = self.air(s)[2]
            return math.atan2(v[1], v[0])
        chi = direction(t) + alpha
        theta = (direction(t + dt) - direction(t - dt)) / (2 * dt) + alpha_rate
        x = np.array([math.cos(chi), math.sin(chi), 0.0])
        yv = np.array([0, 0, -1.0])
        return np.column_stack([x, yv, np.cross(x, yv)]), theta


def rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def test_monodromy_against_finite_differences_of_an_independent_rigid_body():
    # e > 0, co-rotating air in an equatorial orbit, every lateral derivative non-zero, an
    # exponential atmosphere that the engine's two-node log-linear profile reproduces exactly.
    rho0, h0, H = 2.5e-10, 200e3, 45e3
    alt = np.array([150e3, 750e3])
    profile = dipte.orbit.DensityProfile(alt, rho0 * np.exp(-(alt - h0) / H), "linear")
    coeffs = dict(cmq=-10.0, cmadot=0.0, cma=-1.635, clbeta=-0.3, cnbeta=1.6, clp=-0.5, clr=0.2, cnp=-0.1, cnr=-8.0)
    vehicle = dipte.model.Vehicle(inertia=0.042, inertia_xx=0.0067, inertia_zz=0.040)
    spec = dipte.ModelSpec(profile=profile, vehicle=vehicle, coefficients=dipte.model.AeroCoefficients(**coeffs),
                           inclination_deg=0.0)
    model = dipte.model.make_pitch_model(spec)
    r = dipte.floquet.roll_yaw(model)
    orbit = dipte.model.spec_orbit(spec)
    T = model.period
    body = RigidBody(orbit.semi_major_axis, orbit.eccentricity, [0.0067, 0.042, 0.040], 0.01, 0.1, rho0, h0, H, coeffs)

    a0, ad0 = r.reference_alpha0, r.reference_alpha_rate0
    C0, theta0 = body.frame(0.0, a0, ad0)
    h = 1e-5  # rad; the rates' step h n (all runs in one integration: the same steps for each)
    n = 2 * math.pi / T
    starts = [np.zeros(4)]
    for k in range(4):
        for sign in (1, -1):
            x = np.zeros(4)
            x[k] = sign * h * (1 if k < 2 else n)
            starts.append(x)
    y0 = []
    for phi, psi, dphi, dpsi in starts:
        C = C0 @ rot("z", psi) @ rot("x", phi)
        w = np.array([dphi - theta0 * psi, -theta0, dpsi + theta0 * phi])
        y0.append(np.concatenate([matrix_quat(C), w]))
    sol = solve_ivp(body.rhs, (0, T), np.concatenate(y0), method="DOP853", rtol=1e-11, atol=1e-13)
    assert sol.success
    Y = sol.y[:, -1].reshape(len(starts), 7)
    Cs = quat_matrix(Y[:, :4] / np.linalg.norm(Y[:, :4], axis=1, keepdims=True))
    C_ref, w_ref = Cs[0], Y[0, 4:]
    theta_T = -w_ref[1]
    # The rigid body's own pitch returns to the engine's periodic motion after one period.
    _, pos, v_rel, _ = body.air(T)
    alpha_T = math.atan2(C_ref[:, 0] @ np.cross([0, 0, 1.0], v_rel), C_ref[:, 0] @ v_rel)  # x from the flow, about +h
    assert abs(alpha_T - a0) < 1e-6, (alpha_T, a0)
    assert abs(w_ref[0]) < 1e-12 and abs(w_ref[2]) < 1e-12  # roll and yaw stay zero on the reference

    def state(i):
        Crel = C_ref.T @ Cs[i]
        phi, psi = (Crel[2, 1] - Crel[1, 2]) / 2, (Crel[1, 0] - Crel[0, 1]) / 2
        w = Y[i, 4:]
        return np.array([phi, psi, w[0] + theta_T * psi, w[2] - theta_T * phi])

    fd = np.column_stack([(state(1 + 2 * k) - state(2 + 2 * k)) / (2 * starts[1 + 2 * k][k]) for k in range(4)])
    scale = np.diag([1, 1, n, n])  # rates in rad per 1/n: the entries dimensionless
    a = np.linalg.solve(scale, r.monodromy) @ scale
    b = np.linalg.solve(scale, fd) @ scale
    assert np.abs(a - b).max() <= 1e-6 * max(1.0, np.abs(b).max()), (a, b)
    assert r.det_error < 1e-8
    assert r.damping_integral < 0  # C_lp, C_nr < 0 damp


def test_point_output_gives_the_roll_yaw_verdict_beside_pitchs(capsys):
    assert cli.main(["floquet", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    ry = out["roll_yaw"]
    assert ry["reference"] == "periodic motion" and ry["classification"] == "neutral"
    assert ry["repeated_multiplier"] == {"value": 1, "unit": "-"} and len(ry["multipliers"]["value"]) == 4
    assert cli.main(["floquet"]) == 0
    assert "roll-yaw (linear, about the periodic motion" in capsys.readouterr().out


def test_bad_input_names_key_and_value():
    with pytest.raises(dipte.InputError, match=r"coefficients.cnbeta = nan is out of range"):
        dipte.config.parse_config("[coefficients]\ncnbeta = nan\n", "c.toml")
    with pytest.raises(dipte.InputError, match="not those of a rigid body"):
        dipte.model.make_pitch_model(dipte.ModelSpec(vehicle=dipte.model.Vehicle(inertia=0.042, inertia_xx=0.1, inertia_zz=0.042)))
    with pytest.raises(dipte.InputError, match="kepler forcing"):
        dipte.floquet.roll_yaw(dipte.model.make_pitch_model(dipte.ModelSpec(forcing="paper")))
    with pytest.raises(dipte.InputError, match="'periodic_motion' or 'alpha_zero'"):
        dipte.floquet.roll_yaw(dipte.model.make_pitch_model(dipte.ModelSpec()), reference="zero")
