"""Density profiles (docs/model.md): the embedded NRLMSISE-00 default, the interpolant against
scipy's PchipInterpolator, and every bad-input case with its message."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

import dipte
from dipte.orbit import DensityProfile


@pytest.mark.parametrize("key", ["rho_mean_200km", "rho_mean_400km", "rho_mean_700km", "rho_mean_1000km"])
def test_embedded_default_matches_nrlmsise00(golden, key):
    value, tol = golden(key)
    h_km = float(key.split("_")[2][:-2])
    assert abs(DensityProfile.embedded().density(h_km * 1e3) - value) <= tol


def test_embedded_profiles_provenance():
    assert DensityProfile.embedded_names() == ["mean", "low", "high"]
    p = DensityProfile.embedded("low")
    text = "\n".join(p.provenance)
    assert "NRLMSISE-00" in text and "F10.7 = 70 sfu" in text and "Ap = 4" in text
    assert "pymsis" in text and p.source == "embedded:low"
    assert len(p.altitudes) == 451 and p.min_altitude == 100e3 and p.max_altitude == 1000e3


def test_pchip_of_log_density_matches_scipy():
    """Same slopes as scipy's PchipInterpolator on (h, log rho): agreement to rounding."""
    p = DensityProfile.embedded()
    h = np.asarray(p.altitudes)
    ref = PchipInterpolator(h, np.log(p.densities))
    q = np.linspace(h[0], h[-1], 7919)
    np.testing.assert_allclose(p.density(q), np.exp(ref(q)), rtol=1e-13)
    np.testing.assert_allclose(p.density_derivative(q), np.exp(ref(q)) * ref(q, 1), rtol=1e-11)


def test_pchip_on_irregular_nonmonotone_data_matches_scipy():
    h = np.array([0.0, 1e3, 1.5e3, 4e3, 4.2e3, 9e3])
    rho = np.array([1.0, 0.5, 0.6, 0.01, 0.02, 0.001])
    p = DensityProfile(h, rho)
    ref = PchipInterpolator(h, np.log(rho))
    q = np.linspace(0, 9e3, 1001)
    np.testing.assert_allclose(p.density(q), np.exp(ref(q)), rtol=1e-13)
    np.testing.assert_allclose(p.density_derivative(q), np.exp(ref(q)) * ref(q, 1), rtol=1e-10, atol=1e-18)


def test_linear_in_log():
    p = DensityProfile([100e3, 200e3], [1e-6, 1e-10], interpolation="linear")
    assert p.interpolation == "linear"
    assert p.density(150e3) == pytest.approx(1e-8, rel=1e-13)


def test_file_roundtrip(tmp_path):
    f = tmp_path / "rho.csv"
    f.write_text("# my model\naltitude,density\n100,1e-6\n200,1e-8\n300,1e-10\n")
    p = DensityProfile.from_file(str(f))
    assert p.provenance == ["my model"] and p.source == str(f)
    assert p.density(200e3) == pytest.approx(1e-8, rel=1e-14)


@pytest.mark.parametrize(
    "text, message",
    [
        ("", "no data rows"),
        ("100 1e-6\n", "at least 2 rows, got 1"),
        ("100 1e-6\n200 abc\n", "line 2: density 'abc' is not a number"),
        ("100 1e-6\n200 nan\n", "line 2: density must be finite and > 0 kg/m^3, got nan"),
        ("100 1e-6\n200 inf\n", "density must be finite and > 0 kg/m^3, got inf"),
        ("100 1e-6\n200 0\n", "line 2: density must be finite and > 0 kg/m^3, got 0"),
        ("100 1e-6\n90 1e-7\n", "line 2: altitudes must be strictly increasing, got 90 km after 100 km"),
        ("100 1e-6\n100 1e-7\n", "got 100 km after 100 km"),
    ],
)
def test_bad_profile_files(tmp_path, text, message):
    f = tmp_path / "bad.txt"
    f.write_text(text)
    with pytest.raises(dipte.InputError) as info:
        DensityProfile.from_file(str(f))
    assert message in str(info.value) and str(f) in str(info.value)


def test_missing_file():
    with pytest.raises(dipte.InputError, match="cannot open density profile '/no/such/file.txt'"):
        DensityProfile.from_file("/no/such/file.txt")


def test_no_extrapolation_and_orbit_coverage():
    p = DensityProfile.embedded()
    with pytest.raises(dipte.InputError, match="altitude 99.9 km is outside the density table 100-1000 km"):
        p.density(99.9e3)
    with pytest.raises(dipte.InputError, match="outside the density table"):
        p.density(np.array([500e3, 1001e3]))
    low = DensityProfile([150e3, 1000e3], [1e-9, 1e-15])
    orbit = dipte.Orbit.from_altitudes_km(700, 120)
    with pytest.raises(dipte.InputError, match="spans altitudes 120-700 km, outside the density table 150-1000 km"):
        dipte.summary.orbit_summary(orbit, low)


def test_bad_arrays_and_options():
    with pytest.raises(dipte.InputError, match="arrays, row 1: density must be finite and > 0"):
        DensityProfile([1.0, 2.0], [1.0, -1.0])
    with pytest.raises(dipte.InputError, match="interpolation must be 'pchip' or 'linear', got 'cubic'"):
        DensityProfile([1.0, 2.0], [1.0, 1.0], interpolation="cubic")
    with pytest.raises(dipte.InputError, match="no embedded density profile 'medium'"):
        DensityProfile.embedded("medium")


def test_four_column_file_temperature_and_molar_mass_match_scipy(tmp_path):
    """A hand-written four-column file: density as from its first two columns alone; T and M
    interpolated in the value by the same PCHIP as scipy's (agreement to rounding)."""
    rows = [(200, 2.5e-10, 800.0, 0.022), (300, 2.0e-11, 900.0, 0.019), (450, 3.0e-12, 950.0, 0.017),
            (500, 5.0e-13, 1000.0, 0.016)]
    four, two = tmp_path / "four.txt", tmp_path / "two.txt"
    four.write_text("altitude_km density_kg_m3 temperature_K molar_mass_kg_mol\n"
                    + "".join(f"{h} {r} {t} {m}\n" for h, r, t, m in rows))
    two.write_text("".join(f"{h} {r}\n" for h, r, _, _ in rows))
    p, q = DensityProfile.from_file(str(four)), DensityProfile.from_file(str(two))
    assert p.has_temperature and p.has_molar_mass and not q.has_temperature and not q.has_molar_mass
    h = np.linspace(200e3, 500e3, 301)
    np.testing.assert_array_equal(p.density(h), q.density(h))
    nodes = np.array([r[0] for r in rows]) * 1e3
    np.testing.assert_allclose(p.temperature(h), PchipInterpolator(nodes, [r[2] for r in rows])(h), rtol=1e-14)
    np.testing.assert_allclose(p.molar_mass(h), PchipInterpolator(nodes, [r[3] for r in rows])(h), rtol=1e-14)
    lin = DensityProfile.from_file(str(four), interpolation="linear")
    np.testing.assert_allclose(lin.temperature(h), np.interp(h, nodes, [r[2] for r in rows]), rtol=1e-14)
    with pytest.raises(dipte.InputError, match="has no temperature column"):
        q.temperature(300e3)
    with pytest.raises(dipte.InputError, match="has no molar mass column"):
        q.molar_mass(300e3)
    a = DensityProfile([200e3, 300e3], [1e-10, 1e-11], temperature=[800, 900], molar_mass=[0.02, 0.018])
    assert a.temperature(250e3) == pytest.approx(850, rel=1e-14) and a.temperatures == [800, 900]
    with pytest.raises(dipte.InputError, match=r"row 1, column 3: temperature must be finite and within \[1, 100000\] K"):
        DensityProfile([200e3, 300e3], [1e-10, 1e-11], temperature=[800, -1])


def test_embedded_molar_mass_is_the_species_mean():
    """The embedded M against NRLMSISE-00's species recomputed here: sum n_i m_i / sum n_i with the
    model's own masses (integer mass numbers times 1.66e-27 kg), and T its neutral temperature.
    pymsis is in the test environment (requirements-dev.txt). Tolerance: the file's 7-8 digits and
    pymsis's float32 (about 1e-7 relative), with margin."""
    import pymsis
    masses = {"N2": 28, "O2": 32, "O": 16, "HE": 4, "H": 1, "AR": 40, "N": 14, "ANOMALOUS_O": 16}
    for name, f107 in (("low", 70.0), ("mean", 150.0), ("high", 250.0)):
        p = DensityProfile.embedded(name)
        h_km = np.asarray(p.altitudes) / 1e3
        out = np.asarray(pymsis.calculate(np.datetime64("2010-06-21T12:00"), 0.0, 0.0, h_km, f107s=[f107],
                                          f107as=[f107], aps=[[4.0] * 7], version=0), float).reshape(h_km.size, -1)
        n = np.stack([out[:, getattr(pymsis.Variable, k)] for k in masses], axis=1)
        species = n @ (np.array(list(masses.values())) * 1.66e-27 * 6.02214076e23) / n.sum(axis=1)
        np.testing.assert_allclose(p.molar_masses, species, rtol=1e-6)
        np.testing.assert_allclose(p.temperatures, out[:, pymsis.Variable.TEMPERATURE], rtol=1e-6)
        np.testing.assert_array_equal(p.densities, [float(f"{r:.7e}") for r in out[:, pymsis.Variable.MASS_DENSITY]])


def test_embedded_temperature_and_molar_mass_physical():
    """Independent of pymsis: T from about 175 K at 100 km (mesopause region) to an exospheric
    700-1500 K that grows with solar activity; M from air's 28.96 g/mol down past atomic oxygen."""
    tops = []
    for name in ("low", "mean", "high"):
        p = DensityProfile.embedded(name)
        t, m = np.asarray(p.temperatures), np.asarray(p.molar_masses)
        assert 150 < t[0] < 230 and 600 < t[-1] < 1600 and np.all(t > 150)
        assert 0.027 < m[0] < 0.0295 and np.all(np.diff(m) < 0) and m[-1] > 0.001
        assert 0.016 < p.molar_mass(200e3) < 0.024  # O and N2 mixed at 200 km
        tops.append(t[-1])
    assert tops == sorted(tops)
