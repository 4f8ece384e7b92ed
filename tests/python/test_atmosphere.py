"""Density profiles (docs/model.md): the embedded NRLMSISE-00 default, the interpolant against
scipy's PchipInterpolator, and every bad-input case with its message."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

import dipte
from dipte import DensityProfile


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
        dipte.orbit_summary(orbit, low)


def test_bad_arrays_and_options():
    with pytest.raises(dipte.InputError, match="arrays, row 1: density must be finite and > 0"):
        DensityProfile([1.0, 2.0], [1.0, -1.0])
    with pytest.raises(dipte.InputError, match="interpolation must be 'pchip' or 'linear', got 'cubic'"):
        DensityProfile([1.0, 2.0], [1.0, 1.0], interpolation="cubic")
    with pytest.raises(dipte.InputError, match="no embedded density profile 'medium'"):
        DensityProfile.embedded("medium")
