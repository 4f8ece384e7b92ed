"""Bad input gets a dipte error that names the value, never a silent wrong result, a
traceback from deeper down or a wrapped-around number."""
from __future__ import annotations

import pytest

import dipte


def test_unbound_orbit_is_refused():
    with pytest.raises(dipte.InputError, match="bound orbit needs e < 1"):
        dipte.Orbit.from_altitudes_km(1e30, 200)


def test_hill_spectrum_needs_a_positive_period():
    with pytest.raises(dipte.InputError, match="period T must be > 0, got -1"):
        dipte.hill_spectrum(2.0, period=-1)


def test_chart_bytes_does_not_wrap_around():
    with pytest.raises(dipte.InputError, match="more bytes than a size_t counts"):
        dipte._core.chart_bytes(2**62)


def test_progress_must_be_callable():
    with pytest.raises(dipte.InputError, match="progress must be a callable"):
        dipte._core.sweep_mathieu(dipte.MathieuChartSpec(axes=[dipte.SweepAxis("a", [1.0]),
                                                               dipte.SweepAxis("q", [0.0])]), progress=3)


def test_absurd_step_counts_are_refused_before_any_allocation():
    with pytest.raises(dipte.InputError, match="steps per period"):
        dipte.floquet_fast(dipte.MathieuSystem(1.0, 0.5), dipte.FastOptions(theta=1e-30))


@pytest.mark.parametrize("path, message", [("/tmp", "is a directory, not a file"),
                                           ("/dev/zero", "is larger than 1 MiB")])
def test_configuration_files(path, message):
    with pytest.raises(dipte.InputError, match=message):
        dipte.load_config(path)


def test_nul_bytes_in_paths_and_overrides():
    with pytest.raises(dipte.InputError, match=r"contains a NUL byte"):
        dipte.load_config("/etc/hostname\0.toml")
    with pytest.raises(dipte.InputError, match=r"NUL byte"):
        dipte.Config().override("atmosphere.profile=a\0b")
    with pytest.raises(dipte.InputError, match=r"contains a NUL byte"):
        dipte.DensityProfile.from_file("/etc/hostname\0x")
