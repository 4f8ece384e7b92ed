"""Elliptic functions and the basis fit (docs/model.md) against scipy and numpy references."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.special import ellipj as scipy_ellipj
from scipy.special import ellipk as scipy_ellipk

import dipte
from dipte import _core

from spec_reference import Reference, fourier_fit

M_VALUES = [0.0, 1e-9, 0.19404, 0.5, 0.9, 0.999, 1 - 1e-9]


@pytest.mark.parametrize("m", M_VALUES)
def test_ellipj_and_ellipk_match_scipy(m):
    """Near the origin (|u| <= 5) dipte and scipy agree to 1e-14 (scipy's dn is off by up
    to 8e-15 there against mpmath, dipte's by 1.3e-15: measured). Out to |u| = 1e3 both
    reduce u modulo 4 K(m), which costs about eps |u| each (K's own rounding times the
    number of periods), so there they agree to 2e-12; mpmath below says which is right."""
    u_small = np.linspace(-5, 5, 1001)
    u_large = np.linspace(-1e3, 1e3, 4001)
    for u, tol in ((u_small, 1e-14), (u_large, 2e-12)):
        ours = dipte.fit.ellipj(u, m)
        ref = scipy_ellipj(u, m)[:3]
        for a, b in zip(ours, ref):
            assert np.max(np.abs(a - b)) <= tol
    sn, cn, dn = dipte.fit.ellipj(u_large, m)
    np.testing.assert_allclose(sn**2 + cn**2, 1.0, atol=1e-14)
    np.testing.assert_allclose(dn**2 + m * sn**2, 1.0, atol=1e-14)
    assert dipte.fit.ellipk(m) == pytest.approx(scipy_ellipk(m), rel=2e-15)


@pytest.mark.parametrize("m", M_VALUES)
def test_ellipj_against_mpmath_at_large_arguments(m):
    """40-digit reference: error within 5e-15 + 3 eps |u| (the reduction's rounding)."""
    import mpmath
    mpmath.mp.dps = 40
    u = np.concatenate([np.linspace(-1e3, 1e3, 41), [0.1, 1.7, -3.3]])
    sn, cn, dn = dipte.fit.ellipj(u, m)
    for i, x in enumerate(u):
        tol = 5e-15 + 3 * np.finfo(float).eps * abs(x)
        for name, ours in (("sn", sn[i]), ("cn", cn[i]), ("dn", dn[i])):
            ref = float(mpmath.ellipfun(name, mpmath.mpf(float(x)), m=mpmath.mpf(m)))
            assert abs(ours - ref) <= tol, (name, x, m, ours - ref)


def test_fit_equals_numpy_lstsq_on_the_same_design_matrix(dipte_orbit):
    """Independent least-squares reference: numpy's SVD-based lstsq on the design matrix
    the engine exposes, for the log target at the best m."""
    p = dipte.orbit.DensityProfile.embedded()
    s = dipte.orbit.sample_orbit(dipte_orbit, p)
    fit = dipte.fit.fit_basis(s.time, s.density, dipte_orbit.period)
    Z = fit.series.basis_matrix(s.time)
    ref, *_ = np.linalg.lstsq(Z, np.log(s.density), rcond=None)
    np.testing.assert_allclose(fit.series.coefficients, ref, rtol=1e-10, atol=1e-12 * np.abs(ref).max())
    np.testing.assert_allclose(fit.series.values(s.time), np.exp(Z @ ref), rtol=1e-12)
    sv = np.linalg.svd(Z, compute_uv=False)
    assert fit.condition_number == pytest.approx(sv[0] / sv[-1], rel=1e-10)
    assert fit.rank == Z.shape[1] == 41


def test_golden_fourier_fit_same_as_cpp(dipte_orbit, golden):
    s = dipte.orbit.sample_orbit(dipte_orbit, dipte.orbit.DensityProfile.embedded())
    fit = dipte.fit.fit_basis(s.time, s.density, dipte_orbit.period, family="fourier", harmonics=10,
                          search_m=False, m=0.0)
    a0, tol = golden("fit_fourier10_log_a0")
    assert abs(fit.series.coefficients[0] - a0) <= tol
    sr, tol = golden("fit_fourier10_log_sum_squares")
    assert abs(fit.samples.sum_squares - sr) <= tol
    # The independent values (tools/make_golden_values.py: numpy's least squares on the
    # formulas' samples), and the same computed here from spec_reference.py.
    a0, tol = golden("fit_fourier10_log_a0_reference")
    assert abs(fit.series.coefficients[0] - a0) <= tol
    sr, tol = golden("fit_fourier10_log_sum_squares_reference")
    assert abs(fit.samples.sum_squares - sr) <= tol
    assert fourier_fit(Reference()) == pytest.approx((a0, sr), rel=1e-12)


def test_m_zero_series_is_a_fourier_series():
    """Closed form: at m = 0, sn = sin and cn = cos, with the periodic scaling 4K(0) = 2 pi."""
    T = 100.0
    a = np.array([0.5, 0.1, -0.2, 0.3, 0.05])
    s = dipte.fit.BasisSeries("sncn", "periodic", "linear", 2, 0.0, T, a)
    t = np.linspace(0, 2 * T, 77)
    w = 2 * np.pi / T
    ref = a[0] + a[1] * np.sin(w * t) + a[2] * np.cos(w * t) + a[3] * np.sin(2 * w * t) + a[4] * np.cos(2 * w * t)
    np.testing.assert_allclose(s.values(t), ref, atol=1e-14)
    d1 = w * (a[1] * np.cos(w * t) - a[2] * np.sin(w * t) + 2 * a[3] * np.cos(2 * w * t) - 2 * a[4] * np.sin(2 * w * t))
    np.testing.assert_allclose(s.derivatives(t), d1, atol=1e-13 * np.abs(d1).max())
    d2 = -w**2 * (a[1] * np.sin(w * t) + a[2] * np.cos(w * t) + 4 * a[3] * np.sin(2 * w * t) + 4 * a[4] * np.cos(2 * w * t))
    # Tolerances relative to each quantity's scale: the reference's sin(2 pi j t / T)
    # carries rounding ~ eps * (j t / T) where the engine reduces the phase first.
    np.testing.assert_allclose(s.second_derivatives(t), d2, atol=1e-13 * np.abs(d2).max())


def test_series_derivatives_against_finite_differences():
    s = dipte.fit.BasisSeries("sncn", "periodic", "log", 6, 0.6, 300.0, np.linspace(0.2, -0.3, 13))
    t = np.linspace(1, 299, 41)
    h = 1e-3
    np.testing.assert_allclose((s.values(t + h) - s.values(t - h)) / (2 * h), s.derivatives(t), rtol=1e-6)
    np.testing.assert_allclose((s.derivatives(t + h) - s.derivatives(t - h)) / (2 * h),
                               s.second_derivatives(t), rtol=1e-5, atol=1e-9)


def test_properties_of_the_comparison_table(dipte_orbit):
    rows = dipte.fit.density_fit_table(dipte_orbit, dipte.orbit.DensityProfile.embedded(), harmonics=(5, 10, 20))
    by = {(r.method, r.family, r.harmonics): r for r in rows}
    for H in (5, 10, 20):
        # The paper's sn-only basis cannot represent the even rho(t).
        assert by[("paper choice", "sn", H)].held_out_max_rel > 1
        assert by[("best m", "sn", H)].held_out_max_rel > 1
        # The default basis does, and is at least as good as Fourier at its best m.
        assert by[("best m", "sncn", H)].sum_squares <= by[("fourier", "fourier", H)].sum_squares * (1 + 1e-9)
    assert by[("best m", "sncn", 20)].held_out_max_rel < 1e-4
    assert by[("spline", "spline", 0)].held_out_max_rel < 1e-4
    text = dipte.fit.format_fit_table(rows)
    assert "paper choice" in text and "spline" in text


def test_spline_matches_scipy_periodic_cubic_spline():
    from scipy.interpolate import CubicSpline
    T = 50.0
    t = np.sort(np.random.default_rng(1).uniform(0, T, 40))
    y = np.exp(np.sin(2 * np.pi * t / T) + 0.3 * np.cos(6 * np.pi * t / T))
    ours = dipte.fit.PeriodicSpline(t, y, T, "log")
    ref = CubicSpline(np.append(t, t[0] + T), np.log(np.append(y, y[0])), bc_type="periodic")
    q = np.linspace(t[0], t[0] + T, 999)
    np.testing.assert_allclose(ours.values(q), np.exp(ref(q)), rtol=1e-12)
    np.testing.assert_allclose(ours.derivatives(q), np.exp(ref(q)) * ref(q, 1), rtol=1e-9, atol=1e-12)


def test_paper_scaling_reports_periodicity_defect(dipte_orbit):
    s = dipte.orbit.sample_orbit(dipte_orbit, dipte.orbit.DensityProfile.embedded())
    paper = dipte.fit.fit_basis(s.time, s.density, dipte_orbit.period, harmonics=10, family="sn",
                            scaling="paper", target="linear", m=0.19404, search_m=False)
    periodic = dipte.fit.fit_basis(s.time, s.density, dipte_orbit.period, harmonics=10)
    assert paper.periodicity_defect > 1e-3 * s.density.min()
    assert periodic.periodicity_defect <= 1e-13 * s.density.max()


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(m=1.0, search_m=False), "m = k^2 must be in [0, 1), got 1"),
        (dict(harmonics=0), "H must be >= 1, got 0"),
        (dict(harmonics=30), "61 unknowns (sncn, H = 30) but only 50 samples"),
        (dict(family="elliptic"), "basis family must be 'sn', 'cn', 'dn', 'sncn' or 'fourier', got 'elliptic'"),
        (dict(scaling="natural"), "argument scaling must be 'periodic' or 'paper'"),
        (dict(target="sqrt"), "fit target must be 'linear' or 'log', got 'sqrt'"),
        (dict(family="dn", m=0.0, search_m=False, harmonics=3, target="linear"), "rank-deficient: rank 1 of 4 columns"),
    ],
)
def test_bad_fit_input(kwargs, message):
    t = np.arange(50) * 2.0
    with pytest.raises(dipte.InputError) as info:
        dipte.fit.fit_basis(t, np.ones(50), 100.0, **kwargs)
    assert message in str(info.value)


def test_bad_fit_data():
    t = np.arange(50) * 2.0
    y = np.ones(50)
    y[3] = np.nan
    with pytest.raises(dipte.InputError, match="sample 3 is not finite"):
        dipte.fit.fit_basis(t, y, 100.0)
    y[3] = 0.0
    with pytest.raises(dipte.InputError, match="a log target needs data > 0, sample 3 is 0"):
        dipte.fit.fit_basis(t, y, 100.0)
    with pytest.raises(dipte.InputError, match=r"period T \[s\] must be > 0, got 0"):
        dipte.fit.fit_basis(t, np.ones(50), 0.0)


def test_fit_cli_writes_table_and_plot(tmp_path, capsys):
    from dipte import cli
    png = tmp_path / "fit.png"
    assert cli.main(["fit", "--harmonics", "5", "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "paper choice" in out and "best m" in out
    assert png.stat().st_size > 10_000
