"""Over the mission (docs/mission.md): the decay against the closed form and an independent
non-averaged propagation written here (scipy DOP853), the amplification against separately
computed monodromies, the CLI and bad input."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import _core
from dipte.cli import main

MU = 3.986004415e14   # [m^3/s^2]
RE = 6378.1363e3      # [m]
H, RHO0, H0 = 40e3, 6e-11, 250e3  # exponential atmosphere: scale height [m], density [kg/m^3] at H0 [m]


def rho_exp(h):
    return RHO0 * np.exp(-(h - H0) / H)


def exponential_profile():
    h = np.arange(100e3, 800e3 + 1, 5e3)
    return dipte.orbit.DensityProfile(h, rho_exp(h), source="exponential")


def test_circular_orbit_decays_as_the_closed_form():
    """King-Hele: da/dt = -sqrt(mu a) B rho(a); for rho = rho0 exp(-(a - R_E - h0)/H) the time
    from a0 down to a is sqrt(pi H) (erfi(sqrt(a0/H)) - erfi(sqrt(a/H))) / (sqrt(mu) B c),
    c = rho0 exp((R_E + h0)/H), written with scipy's erfi scaled (Dawson's function)."""
    from scipy.special import dawsn
    # The atmosphere at rest: King-Hele's drag.
    model = dipte.ModelSpec(apogee_km=250, perigee_km=250, profile=exponential_profile(), co_rotating=False)
    opts = dipte.timeline.MissionOptions(mass_kg=0.2, reentry_altitude_km=140)
    m = dipte.mission(model=model, options=opts)
    assert m.end_reason == "reentry"
    B = 2.2 * 0.01 / 0.2
    a0 = RE + 250e3

    def elapsed(a):
        # erfi(x) = 2/sqrt(pi) exp(x^2) D(x): the exponentials combined with c's by hand.
        def term(x):
            u = math.sqrt(x / H)
            return 2 / math.sqrt(math.pi) * dawsn(u) * math.exp(u * u - (RE + H0) / H)
        return math.sqrt(math.pi * H) * (term(a0) - term(a)) / (math.sqrt(MU) * B * RHO0)

    t = np.array([elapsed(a) for a in m.semi_major_axis])
    np.testing.assert_allclose(m.day[1:] * 86400, t[1:], rtol=1e-6)
    lifetime = elapsed(RE + 140e3)
    assert m.lifetime_days * 86400 == pytest.approx(lifetime, rel=1e-6)


def _two_body_with_drag(a0, e0, B, orbits):
    """Independent propagation: r'' = -mu r / |r|^3 - (1/2) rho(|r| - R_E) |v| v B in the orbit
    plane (an atmosphere at rest), from apogee, by DOP853; the osculating a and e at every
    apogee (r' = 0 going down)."""
    from scipy.integrate import solve_ivp
    ra = a0 * (1 + e0)
    va = math.sqrt(MU * (2 / ra - 1 / a0))

    def rhs(_t, y):
        r, v = y[:2], y[2:]
        rn, vn = math.hypot(*r), math.hypot(*v)
        acc = -MU * r / rn ** 3 - 0.5 * rho_exp(rn - RE) * vn * v * B
        return [v[0], v[1], acc[0], acc[1]]

    def apogee(_t, y):
        return y[0] * y[2] + y[1] * y[3]
    apogee.direction = -1
    T = 2 * math.pi * math.sqrt(a0 ** 3 / MU)
    sol = solve_ivp(rhs, (0, (orbits + 0.5) * T), [ra, 0, 0, va], method="DOP853", rtol=1e-12, atol=1e-6,
                    events=apogee)
    later = sol.t_events[0] > 0.5 * T  # t = 0 is an apogee too
    states = np.vstack([[ra, 0, 0, va], sol.y_events[0][later]])

    def elements(y):
        r, v = np.hypot(y[0], y[1]), np.hypot(y[2], y[3])
        a = 1 / (2 / r - v * v / MU)
        h = y[0] * y[3] - y[1] * y[2]
        e = math.sqrt(max(0.0, 1 - h * h / (MU * a)))
        return a, e
    return np.array([elements(y) for y in states[:orbits + 1]])


def test_eccentric_orbit_changes_per_orbit_as_a_non_averaged_propagation():
    """Per orbit, the changes of a and e from one apogee to the next of the two-body equations
    with drag, against the engine's averaged rates at that orbit's mid-orbit elements (the mean
    of its two apogees'): the averaging's own error is second order there."""
    a0, e0, B, orbits = RE + 420e3, 0.03, 0.0055 * 10, 40
    el = _two_body_with_drag(a0, e0, B, orbits)
    da, de = np.diff(el[:, 0]), np.diff(el[:, 1])
    assert np.all(da < 0) and np.all(de < 0)
    profile = exponential_profile()
    for k in range(orbits):
        mid = _core.MissionElements(0.5 * (el[k, 0] + el[k + 1, 0]), 0.5 * (el[k, 1] + el[k + 1, 1]))
        r = _core.drag_rates_per_orbit(mid, profile, 1.0, B, 502, False)  # the reference's still air
        assert r.semi_major_axis == pytest.approx(da[k], rel=2e-5), k
        assert r.eccentricity == pytest.approx(de[k], rel=2e-5), k
    # The engine's whole decay over those orbits: a and e at every orbit's start.
    apogee_km, perigee_km = (a0 * (1 + e0) - RE) / 1e3, (a0 * (1 - e0) - RE) / 1e3
    model = dipte.ModelSpec(apogee_km=apogee_km, perigee_km=perigee_km, profile=profile, co_rotating=False)
    m = dipte.mission(model=model, options=dipte.timeline.MissionOptions(mass_kg=0.4, max_years=orbits * 5600 / 86400 / 365.25))
    n = min(orbits, m.orbits)
    total_a, total_e = el[n - 1, 0] - el[0, 0], el[n - 1, 1] - el[0, 1]
    np.testing.assert_allclose(m.semi_major_axis[:n] - el[0, 0], el[:n, 0] - el[0, 0], atol=1e-4 * abs(total_a))
    np.testing.assert_allclose(m.eccentricity[:n] - el[0, 1], el[:n, 1] - el[0, 1], atol=1e-4 * abs(total_e))


def test_j2_rates_are_the_textbook_formulas():
    J2 = 1.08262668e-3
    for i_deg in (0.0, 28.5, 51.6, 63.43, 97.8, 180.0):
        a, e, i = RE + 500e3, 0.02, math.radians(i_deg)
        r = _core.j2_rates_per_orbit(_core.MissionElements(a, e, i))
        n, p = math.sqrt(MU / a ** 3), a * (1 - e * e)
        T = 2 * math.pi / n
        assert r.argument_of_perigee == pytest.approx(T * 3 * n * J2 * RE ** 2 * (4 - 5 * math.sin(i) ** 2) / (4 * p * p),
                                                      rel=1e-13, abs=1e-15)  # near 63.43 deg: 4 - 5 sin^2 i ~ 0
        assert r.raan == pytest.approx(-T * 3 * n * J2 * RE ** 2 * math.cos(i) / (2 * p * p), rel=1e-13, abs=1e-18)


def _damped_monodromy(apogee_km, perigee_km, inclination=math.radians(51.6), argument_of_perigee=0.0, **model):
    """The damped monodromy of one frozen orbit, from the public API, at its own orientation [rad]."""
    spec = dipte.ModelSpec(apogee_km=apogee_km, perigee_km=perigee_km, forcing="none",
                           inclination_deg=math.degrees(inclination), argument_of_perigee_deg=math.degrees(argument_of_perigee),
                           **model)
    return np.asarray(dipte.analyze_point(dipte.floquet.ModelSystem(dipte.model.make_pitch_model(spec)), "fast").damped_monodromy)


def test_amplification_is_the_product_of_separately_computed_monodromies():
    model = dipte.ModelSpec(apogee_km=400, perigee_km=200)
    m = dipte.mission(model=model, options=dipte.timeline.MissionOptions(mass_kg=0.2))
    assert m.reentered and m.orbits > 10
    product = np.eye(2)
    for k in range(m.orbits):
        product = _damped_monodromy(m.apogee_km[k], m.perigee_km[k], math.radians(m.inclination_deg[k]),
                                    math.radians(m.argument_of_perigee_deg[k])) @ product
        assert m.log10_amplification[k] == pytest.approx(math.log10(np.linalg.norm(product, 2)), abs=1e-9), k
    assert m.amplification[-1] == pytest.approx(np.linalg.norm(product, 2), rel=1e-8)
    # The per-orbit verdicts run in parallel over orbits: the same bits on one thread.
    one = dipte.mission(model=model, options=dipte.timeline.MissionOptions(mass_kg=0.2, threads=1))
    np.testing.assert_array_equal(one.damped_monodromy, m.damped_monodromy)
    np.testing.assert_array_equal(one.log10_amplification, m.log10_amplification)


def test_without_decay_the_amplification_is_the_frozen_monodromy_to_the_power_n():
    # In still air J2's turn of omega_p leaves the coefficients alone: the orbit stays frozen.
    m = dipte.mission(model=dipte.ModelSpec(co_rotating=False),
                      options=dipte.timeline.MissionOptions(mass_kg=1e30, max_years=0.01))
    assert m.end_reason == "max_years" and not m.reentered
    M = _damped_monodromy(700, 200, co_rotating=False)
    w, V = np.linalg.eig(M)
    power = (V @ np.diag(w ** m.orbits) @ np.linalg.inv(V)).real
    assert m.log10_amplification[-1] == pytest.approx(math.log10(np.linalg.norm(power, 2)), abs=1e-8)
    assert "not re-entered" in repr(m)


def test_default_mission_result_and_outputs(tmp_path):
    m = dipte.mission(config=dipte.Config().override("mission.max_years=0.02"))
    assert m.orbits == len(m.day) == len(m.phi) == m.damped_monodromy.shape[0]
    spec = dipte.ModelSpec(forcing="none")
    assert m.phi[0] == dipte.analyze_point(dipte.floquet.ModelSystem(dipte.model.make_pitch_model(spec)), "fast").phi  # the deployment orbit's
    csv_path, npz_path, png = m.save_csv(tmp_path / "m.csv"), m.save_npz(tmp_path / "m.npz"), tmp_path / "m.png"
    data = np.genfromtxt(csv_path, delimiter=",", names=True, comments="#")
    np.testing.assert_array_equal(data["phi"], m.phi)
    with np.load(npz_path) as z:
        np.testing.assert_array_equal(z["log10_amplification"], m.log10_amplification)
        assert json.loads(str(z["summary"]))["end_reason"] == "max_years"
    m.plot(png)
    assert png.stat().st_size > 1000


def test_cli_mission_writes_outputs_and_json(tmp_path, capsys):
    out = tmp_path / "t.csv"
    code = main(["mission", "--set", "mission.max_years=0.01", "--json", "--quiet", "--csv", str(out)])
    assert code == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["end_reason"] == "max_years" and summary["written"] == [str(out)]
    assert out.exists()


@pytest.mark.parametrize("override, text", [
    ("orbit.inclination_deg=190", "orbit.inclination_deg = 190"),
    ("mission.mass_kg=0", "mission.mass_kg = 0"),
    ("mission.drag_coefficient=-2", "mission.drag_coefficient = -2"),
    ("mission.reentry_altitude_km=250", "reentry_altitude_km = 250 is not below the perigee"),
    ("mission.f107_table=[[0, 150], [10, 140], [5, 120]]", "mission.f107_table[2]: day = 5 does not follow day = 10"),
    ("mission.reentry_altitude_km=90", "reentry_altitude_km = 90 lies below the density profile"),
])
def test_cli_bad_input_names_the_key_and_writes_nothing(tmp_path, capsys, override, text):
    out = tmp_path / "m.csv"
    code = main(["mission", "--set", override, "--csv", str(out)])
    assert code == 1
    assert text in capsys.readouterr().err
    assert not out.exists()


def test_f107_file_errors_name_the_line(tmp_path):
    f = tmp_path / "f107.txt"
    f.write_text("# day f107\n0 150\n30 140\n30 120\n")
    with pytest.raises(dipte.InputError, match=r"line 4: day = 30 does not follow day = 30"):
        _core.read_f107_file(str(f))
    f.write_text("0 150\n30 400\n")
    with pytest.raises(dipte.InputError, match=r"line 2"):
        _core.read_f107_file(str(f))
    f.write_text("0 150\n300 120\n")
    days, values = _core.read_f107_file(str(f))
    np.testing.assert_array_equal(days, [0, 300])
    m = dipte.mission(config=dipte.Config().override(f"mission.f107_file={json.dumps(str(f))}")
                      .override("mission.max_years=0.01"))
    np.testing.assert_allclose(m.f107, 150 - 30 * m.day / 300, rtol=1e-12)


def test_geometry_vehicle_gives_the_mission_its_mass_and_perigee_drag():
    """With aero.model = "geometry" the drag is the vehicle's C_D at the perigee trim and the mass
    its mass model's: the example file states 3.6 kg for the body and 0.1 kg for each of four
    panels (the panel model's C_D itself is checked against closed forms in test_aero.py)."""
    vehicle = json.dumps(str(Path(__file__).resolve().parents[2] / "data" / "vehicle_3u_rear_panels.toml"))
    config = dipte.Config().override("aero.model=geometry").override(f"aero.vehicle={vehicle}")
    model = dipte.config.model_from_config(config)
    options = _core.mission_options(config, model)
    assert options.mass_kg == pytest.approx(3.6 + 4 * 0.1, rel=1e-12)
    perigee = model.geometry.along_orbit[0]
    assert perigee.altitude == pytest.approx(200e3, abs=1e-6)
    assert options.drag_coefficient == perigee.drag
    # Free-molecular C_D on the projected frontal area is 2 to 2.6 (Sentman, s ~ 8); the frontal
    # area is the body's 0.01 m^2 and the panels' 4 (0.2 x 0.1 m^2) sin 30 deg, five times S_ref.
    frontal_m2 = 0.1 * 0.1 + 4 * 0.2 * 0.1 * math.sin(math.radians(30))
    assert 2.0 < options.drag_coefficient * 0.01 / frontal_m2 < 2.6
    with pytest.raises(dipte.InputError, match=r"mission.mass_kg is given \(override 'mission.mass_kg=3'\), but aero.model = 'geometry'"):
        _core.mission_options(config.override("mission.mass_kg=3"), model)


def test_pitch_at_chosen_epochs_is_the_nonlinear_run_on_that_orbit(tmp_path, capsys):
    # A consistency check of the plumbing (the nonlinear pitch simulation itself is verified in
    # test_nonlinear*.py): the run at an epoch is nonlinear_run's on the orbit flown then, its
    # model built here from the mission's reported perigee, apogee and orientation.
    model = dipte.ModelSpec(apogee_km=400, perigee_km=200)
    options = dipte.timeline.MissionOptions(mass_kg=0.2, pitch_orbits=2)
    m = dipte.mission(model=model, options=options, pitch_epochs_days=[0.5])
    assert m.reentered and m.lifetime_days > 0.5
    k = int(m.pitch_epoch_orbit[0])
    assert m.day[k] <= 0.5 < m.day[k + 1]
    spec = dipte.ModelSpec(apogee_km=m.apogee_km[k], perigee_km=m.perigee_km[k], inclination_deg=m.inclination_deg[k],
                           argument_of_perigee_deg=m.argument_of_perigee_deg[k])
    run = dipte.nonlinear.nonlinear_run(spec, alpha0_deg=2.0, orbits=2)
    assert m.pitch_max_abs_alpha_deg[0] == pytest.approx(math.degrees(run.history.max_abs_alpha), abs=1e-9)
    assert m.summary["pitch_epochs"] == [{"day": 0.5, "orbit": k, "max_abs_alpha_deg": m.pitch_max_abs_alpha_deg[0],
                                          "motion": "librates"}]
    out = tmp_path / "m.npz"
    m.save_npz(out)
    with np.load(out) as z:
        np.testing.assert_array_equal(z["pitch_max_abs_alpha_deg"], m.pitch_max_abs_alpha_deg)
    # An epoch after the end: the day and the mission's length, nothing written.
    with pytest.raises(dipte.InputError, match=r"pitch epoch day = 1000 lies outside the mission, which lasts "):
        dipte.mission(model=model, options=options, pitch_epochs_days=[1000])
    code = main(["mission", "--set", "mission.mass_kg=0.2", "--set", "orbit.apogee_km=400", "--pitch-epochs", "0,x",
                 "--npz", str(tmp_path / "bad.npz")])
    assert code == 1 and "--pitch-epochs '0,x': 'x' is not a finite number" in capsys.readouterr().err
    assert not (tmp_path / "bad.npz").exists()
