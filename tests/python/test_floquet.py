"""Floquet analysis (docs/model.md) against scipy's Mathieu characteristic values, closed
forms and the CVODE reference; the Lyapunov reduction; the stability margins."""
from __future__ import annotations

import math

import itertools

import numpy as np
import pytest
from scipy.special import mathieu_a, mathieu_b, roots_legendre

import dipte

from spec_reference import Reference, read_profile

REF = dipte.pitch.IntegratorOptions("adams", 1e-12, 1e-14)


@pytest.mark.parametrize("q", [0.5, 1.0, 5.0])
def test_mathieu_boundaries_at_scipy_characteristic_values(q, golden):
    """|phi| = 1 within 1e-7 at a_r(q), b_r(q) (scipy, computed here and in the golden file)."""
    for r, a in [(0, mathieu_a(0, q)), (1, mathieu_a(1, q)), (2, mathieu_a(2, q)),
                 (1, mathieu_b(1, q)), (2, mathieu_b(2, q))]:
        s = dipte.floquet.MathieuSystem(float(a), q)
        assert abs(abs(dipte.analyze_point(s, "cvode", cvode=REF).phi) - 1) < 1e-7
        assert abs(abs(dipte.analyze_point(s, "fast", fast=dipte.floquet.FastOptions(0.003, 200, False)).phi) - 1) < 1e-7
    value, _ = golden(f"mathieu_a_1_q{q:g}")
    assert value == pytest.approx(float(mathieu_a(1, q)), abs=1e-12)


@pytest.mark.parametrize("a", [-0.7, 0.3, 2.5, 7.1])
def test_mathieu_q_zero(a):
    phi = math.cos(math.pi * math.sqrt(a)) if a >= 0 else math.cosh(math.pi * math.sqrt(-a))
    s = dipte.floquet.MathieuSystem(a, 0.0)
    assert dipte.analyze_point(s, "fast").phi == pytest.approx(phi, abs=1e-12)
    assert dipte.analyze_point(s, "cvode", cvode=REF).phi == pytest.approx(phi, abs=1e-9)


def test_constant_coefficients_give_exponential_multipliers():
    T, d, k = 10.0, -0.03, -0.5
    t = np.arange(40) * T / 40
    s = dipte.floquet.TabulatedSystem(t, np.full(40, d), np.full(40, k), T)
    roots = np.roots([1, -d, -k])
    expected = np.sort(np.abs(np.exp(T * roots)))
    for r in (dipte.analyze_point(s, "fast"), dipte.analyze_point(s, "cvode", cvode=REF)):
        np.testing.assert_allclose(np.sort(np.abs(r.damped_multipliers)), expected, rtol=1e-9)
        assert r.damping_integral == pytest.approx(d * T, rel=1e-12)


def test_liouville_and_paths_agree_on_the_dipte_model():
    for cma, gg in itertools.product((-1.635, -10.0, -0.1), (False, True)):
        model = dipte.make_model(coefficients=dipte.model.AeroCoefficients(cma=cma), forcing="none", gravity_gradient=gg)
        ref = dipte.analyze_point(model, "cvode")
        fast = dipte.analyze_point(model, "fast")
        assert ref.hill_det_error < 1e-9 and ref.damped_det_error < 1e-9
        # Magnus steps have det 1 exactly; what is left is the rounding of a d - b c, which
        # grows with the square of the entries (|phi| reaches 10^2 with the gravity gradient).
        assert fast.hill_det_error < 1e-12 * max(1.0, np.abs(fast.hill_monodromy).max()) ** 2
        assert ref.damped_multiplier_error < 1e-9
        assert abs(fast.phi - ref.phi) < 1e-7 * max(1.0, abs(ref.phi))
        np.testing.assert_allclose(fast.damped_spectral_radius, ref.damped_spectral_radius, rtol=1e-7)


def test_exact_and_fit_sources_give_close_floquet_results():
    # The aerodynamics-only model (stable: phi near 1, where the comparison is sharpest).
    # Stable only with the atmosphere at rest (co-rotating, phi = -1.0435).
    exact = dipte.analyze_point(dipte.make_model(source="exact", forcing="none", gravity_gradient=False, co_rotating=False))
    fit = dipte.analyze_point(dipte.make_model(source="fit", forcing="none", gravity_gradient=False, co_rotating=False))
    # Density fit error 4e-5 relative (held out) moves phi by ~1e-5.
    assert abs(exact.phi - fit.phi) < 1e-4
    assert exact.hill.classification == fit.hill.classification == "stable"


def test_series_and_tabulated_systems_reproduce_the_model():
    """Any periodic coefficients (docs/model.md): the DiPTE model's d, k tabulated on 4096 points
    give the same phi as the model itself, to the spline's accuracy."""
    model = dipte.make_model(forcing="none")
    T = model.period
    t = np.arange(4096) * T / 4096
    c = model.at_times(t)
    tab = dipte.floquet.TabulatedSystem(t, c.damping, c.stiffness, T)
    assert abs(dipte.analyze_point(tab, "fast").phi - dipte.analyze_point(model).phi) < 1e-4
    with pytest.raises(dipte.InputError, match="is not periodic"):
        dipte.floquet.TabulatedSystem(t[:2048], c.damping[:2048], c.stiffness[:2048], T / 2 + 1.0)


def test_lyapunov_reduction_against_the_formulas():
    """The paper's reduction of the aerodynamics-only model (co-rotating air) against
    spec_reference.py: I_1 = int rho V^2 dt and I_2 = int rho^2 V^2 dt over the
    reference's rho(t), V(t); k_1 = -2 (A/l) I_1, k_3 = -(A^2/4) I_2; the
    admissible C_ma interval's ends in closed form, 0 < k_1 C_ma + k_3 w^2 <= 4/T; and
    int_0^T b dt from the reference's b(t) itself (its d'/2 term integrates to zero:
    the reduction's k_2 = 0). The integrals by 16-point Gauss-Legendre between the orbit's
    crossings of the profile's nodes, and on halves of those (agreeing to 1e-13); 1e-9 leaves room
    for the engine's adaptive Simpson (measured 6e-13 apart) and catches any wrong factor; the
    fixed rules on 504 nodes are 3e-8 apart at most (Boole's I_1), hence 1e-6 for them."""
    model = dipte.make_model(gravity_gradient=False)
    r = dipte.floquet.lyapunov_reduction(model)
    ref = Reference(gravity_gradient=False)
    T, A, l, w, cma = ref.period, ref.area_factor, ref.length_m, -10.0, -1.635
    x, g = roots_legendre(16)
    # The integrands are smooth between the times the orbit crosses a profile node (the PCHIP
    # is C1 only there): Kepler inverted in closed form, r = a (1 - e cos E), E in [pi, 2 pi]
    # from apogee down to perigee, mirrored for the way up.
    nodes = read_profile()[0] * 1e3 + 6378.1363e3
    radii = nodes[(nodes > ref.a * (1 - ref.e)) & (nodes < ref.a * (1 + ref.e))]
    E = 2 * np.pi - np.arccos((1 - radii / ref.a) / ref.e)
    down = (E - ref.e * np.sin(E) - np.pi) / ref.n
    edges0 = np.unique(np.concatenate([[0.0, T / 2, T], down, T - down]))

    def gauss(f, split):
        edges = np.unique(np.concatenate([edges0[:-1] + (edges0[1:] - edges0[:-1]) * k / split for k in range(split)] + [[T]]))
        mid, half = (edges[1:] + edges[:-1]) / 2, (edges[1:] - edges[:-1]) / 2
        t = (mid[:, None] + half[:, None] * x[None, :]).ravel()
        return float(np.sum(f(ref.coefficients(t)).reshape(mid.size, 16) * g * half[:, None]))

    def integral(f):
        coarse, fine = gauss(f, 1), gauss(f, 2)
        assert abs(fine - coarse) <= 1e-13 * abs(fine)  # converged
        return fine
    I1 = integral(lambda c: c["density"] * c["speed"] ** 2)
    I2 = integral(lambda c: (c["density"] * c["speed"]) ** 2)
    k1, k3 = -2 * A / l * I1, -A * A / 4 * I2
    for rule, tol in ((r.adaptive, 1e-9), (r.boole, 1e-6), (r.trapezoid, 1e-6)):
        assert rule.I1 == pytest.approx(I1, rel=tol) and rule.I2 == pytest.approx(I2, rel=tol)
        assert rule.k1 == pytest.approx(k1, rel=tol) and rule.k3 == pytest.approx(k3, rel=tol)
    assert r.adaptive.k0 == 0.0
    assert abs(r.adaptive.k2 * w) < 1e-9 * abs(k3 * w * w)  # k2 = 0 for a periodic model
    assert r.cma_low == pytest.approx((4 / T - k3 * w * w) / k1, rel=1e-9)
    assert r.cma_high == pytest.approx(-k3 * w * w / k1, rel=1e-9)
    hill = integral(lambda c: c["hill"])
    assert hill == pytest.approx(k1 * cma + k3 * w * w, rel=1e-9)
    assert r.hill_integral == pytest.approx(hill, rel=1e-9)
    assert r.lyapunov_number == pytest.approx(T * hill, rel=1e-9) and r.lyapunov_number > 1000
    t = np.linspace(0, T, 20001)
    assert r.hypothesis_holds == bool(np.all(ref.coefficients(t)["hill"] >= 0))
    assert r.min_hill == pytest.approx(np.min(ref.coefficients(t)["hill"]), rel=1e-6)
    assert not r.admissible and r.cma_low < r.cma_high < 0
    # Inside the interval Lyapunov's lemma says bounded: the independent monodromy agrees.
    mid = 0.5 * (r.cma_low + r.cma_high)
    inside = dipte.floquet.lyapunov_reduction(dipte.make_model(coefficients=dipte.model.AeroCoefficients(cma=mid), gravity_gradient=False))
    assert inside.admissible and inside.lyapunov_stable
    X, err = Reference(gravity_gradient=False, cma=mid).hill_monodromy(1 << 12)
    assert abs(np.trace(X) / 2) + err < 1


def test_k2_of_a_non_periodic_fit_is_the_jump_of_rho_v():
    """The paper's sn fit with its own argument scaling is not T-periodic: k2 = (A/2) int
    (rho v)' dt, computed by quadrature of the fitted derivative, equals (A/2)[rho v]_0^T
    from the fitted values themselves."""
    orbit = dipte.Orbit.from_altitudes_km(700, 200)
    paper = dipte.fit.BasisOptions(family="sn", scaling="paper", target="linear", harmonics=20, search_m=False)
    source = dipte.model.FitSource(orbit, dipte.orbit.DensityProfile.embedded(), density=paper)
    model = dipte.model.PitchModel(source, forcing="none", gravity_gradient=False)
    r = dipte.floquet.lyapunov_reduction(model, samples=4096)
    e0, eT = source.at(0.0), source.at(orbit.period)
    jump = 0.5 * model.area_factor * (eT.density * eT.speed - e0.density * e0.speed)
    assert abs(jump) > 1e-12  # not zero: the fit is not periodic
    assert r.adaptive.k2 == pytest.approx(jump, rel=1e-8)
    # The fixed rules converge to it as well (smooth integrand, 4096 samples).
    assert r.boole.k2 == pytest.approx(jump, rel=1e-6)


def test_stability_margin_roots_are_on_the_boundary():
    model = dipte.make_model(forcing="none", gravity_gradient=False, co_rotating=False)  # stable at rest only
    m = dipte.stability_margin(model, "cma", 1.0)
    assert m.guaranteed and m.max_rotation_step == 0  # b affine in C_ma, db/dC_ma >= 0
    assert m.below < -1.635 < m.above
    assert abs(m.phi_at_below - 1) < 1e-9 and abs(m.phi_at_above - 1) < 1e-9
    assert m.distance == pytest.approx(min(abs(m.below + 1.635), abs(m.above + 1.635)))
    # An independent root finder (scipy's brentq on the CVODE path's |phi| - 1) agrees to the
    # two paths' difference (~5e-9 in phi, over d|phi|/dC_ma ~ 10: ~1e-9 in C_ma) plus xtol.
    from scipy.optimize import brentq
    def g(cma):
        return abs(dipte.analyze_point(dipte.model.with_parameter(model, "cma", cma), "cvode").phi) - 1
    assert brentq(g, m.below - 1e-4, m.below + 1e-4, xtol=1e-13) == pytest.approx(m.below, abs=1e-8)
    # J: the nearest side; w: no boundary within +- 50 at this design point (None, not nan).
    j = dipte.stability_margin(model, "inertia", 0.3 * 0.042)
    assert not j.guaranteed and j.max_rotation_step == 0.05  # b is affine in 1 / J, not in J
    assert j.below == pytest.approx(0.0419778, abs=1e-7) and j.distance == pytest.approx(0.042 - j.below)
    w = dipte.stability_margin(model, "damping_sum", 50.0)
    assert w.below is None and w.above is None and w.distance is None and w.phi_at_below is None
    with pytest.raises(dipte.InputError, match="unknown parameter 'J'; did you mean 'inertia'"):
        dipte.stability_margin(model, "J", 1.0)
    with pytest.raises(dipte.InputError, match="margin span"):
        dipte.stability_margin(model, "cma", 0.0)


def test_bad_floquet_input():
    with pytest.raises(dipte.InputError, match="Floquet path: sweep path must be 'fast' or 'cvode', got 'rk4'"):
        dipte.analyze_point(dipte.make_model(), "rk4")
    with pytest.raises(dipte.InputError, match="Mathieu a must be finite"):
        dipte.floquet.MathieuSystem(float("nan"), 1.0)
    with pytest.raises(dipte.InputError, match="theta"):
        dipte.analyze_point(dipte.floquet.MathieuSystem(1.0, 1.0), "fast", fast=dipte.floquet.FastOptions(theta=0.0))


def test_python_subclass_of_periodic_system_runs_on_every_path():
    """A PeriodicSystem written in Python (a pybind11 trampoline): the Mathieu equation by
    hand gives the built-in MathieuSystem's phi on both paths and through sweep_system."""
    class Mathieu(dipte.floquet.PeriodicSystem):
        def __init__(self, a, q):
            super().__init__()
            self.a, self.q = a, q

        @property
        def period(self):
            return np.pi

        def at(self, t):
            return 0.0, 0.0, -(self.a - 2 * self.q * np.cos(2 * t))

        @property
        def name(self):
            return "Mathieu in Python"

    mine, builtin = Mathieu(1.0, 0.5), dipte.floquet.MathieuSystem(1.0, 0.5)
    ref = dipte.analyze_point(builtin, "cvode", cvode=REF).phi
    assert dipte.analyze_point(mine, "cvode", cvode=REF).phi == pytest.approx(ref, abs=1e-9)
    # The fast path sees a general system through the basis {k, d', d^2, d}: same grid rule.
    # Not declared smooth: its estimates come with a warning.
    with pytest.warns(dipte.errors.UntrustedEstimateWarning):
        alone = dipte.analyze_point(mine, "fast")
    assert alone.phi == pytest.approx(dipte.analyze_point(builtin, "fast").phi, abs=1e-6)
    with pytest.warns(dipte.errors.UntrustedEstimateWarning, match="sweep: the error estimate is not trusted"):
        chart = dipte.chart.sweep_system(mine, [dipte.chart.SweepAxis("stiffness_scale", [1.0]),
                                          dipte.chart.SweepAxis("damping_scale", [1.0])])
    assert chart["phi"][0, 0] == alone.phi and not chart["error_estimate_trusted"]


def test_error_estimate_says_when_it_cannot_be_trusted():
    """Smooth coefficients (Mathieu, splines) and piecewise-smooth ones whose breakpoints are
    grid nodes (the density interpolated by PCHIP or linearly in log: the profile's node
    crossings): trusted. A system that does not declare itself smooth: not."""
    assert dipte.analyze_point(dipte.make_model(forcing="none")).error_estimate_trusted
    assert dipte.analyze_point(dipte.floquet.MathieuSystem(1.0, 0.5), "fast").error_estimate_trusted
    linear = dipte.make_model(profile=dipte.orbit.DensityProfile.embedded("mean", "linear"), forcing="none")
    assert len(dipte.floquet.ModelSystem(linear).breakpoints) > 400  # two crossings per 2-km node
    assert dipte.analyze_point(linear).error_estimate_trusted
    assert not dipte.analyze_point(linear, "cvode").error_estimate_trusted  # CVODE makes no estimate

    class Meissner(dipte.floquet.PeriodicSystem):
        """b = 1 on [0, 1), 3 on [1, 2): exact monodromy the product of two rotations."""
        period = property(lambda self: 2.0)
        name = property(lambda self: "Meissner")

        def at(self, t):
            return 0.0, 0.0, -(1.0 if (t % 2.0) < 1.0 else 3.0)

    class DeclaredMeissner(Meissner):
        smooth = property(lambda self: True)
        breakpoints = property(lambda self: [1.0])

    def rotation(b, tau):
        w = np.sqrt(b)
        return np.array([[np.cos(w * tau), np.sin(w * tau) / w], [-w * np.sin(w * tau), np.cos(w * tau)]])

    exact = 0.5 * np.trace(rotation(3.0, 1.0) @ rotation(1.0, 1.0))
    # The undeclared jump: an estimate far below the error, and a warning saying so.
    with pytest.warns(dipte.errors.UntrustedEstimateWarning, match="floquet_fast: the error estimate is not trusted"):
        hidden = dipte.analyze_point(Meissner(), "fast")
    assert not Meissner().smooth and not hidden.error_estimate_trusted
    assert hidden.error_estimate < abs(hidden.phi - exact)
    # No estimate, nothing to warn about (filterwarnings = error would raise here).
    assert not dipte.analyze_point(Meissner(), "fast", fast=dipte.floquet.FastOptions(error_estimate=False)).error_estimate_trusted
    declared = dipte.analyze_point(DeclaredMeissner(), "fast")
    assert declared.error_estimate_trusted and DeclaredMeissner().breakpoints == [1.0]
    # With the jump a node, each step has a constant b (one step is the exact exponential):
    # rounding only. Without, the jump falls inside a step: a first-order error.
    assert declared.phi == pytest.approx(exact, abs=1e-12)
    assert abs(hidden.phi - exact) > 1e-9
    chart = dipte.stability_chart([dipte.chart.SweepAxis("cma", [-1.0])], profile=dipte.orbit.DensityProfile.embedded("mean", "linear"))
    assert chart.error_estimate_trusted
    assert dipte.stability_chart([dipte.chart.SweepAxis("cma", [-1.0])]).error_estimate_trusted
