// The gravity-gradient torque (docs/model.md, "Gravity gradient") against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dipte/floquet.hpp"
#include "dipte/lyapunov.hpp"
#include "dipte/margin.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/sweep.hpp"

using namespace dipte;

namespace {

// A circular orbit (e = 0) with the aerodynamic coefficients zero: only k_g = 3 sigma n^2.
PitchModel circular(double sigma) {
  ModelSpec s;
  s.apogee_km = s.perigee_km = 400;
  s.coefficients = AeroCoefficients{0, 0, 0};
  s.options.forcing = Forcing::none;
  // I_xx and I_zz about their mean so that (I_zz - I_xx) / J = sigma.
  s.vehicle.inertia_zz = 0.5 * (s.vehicle.inertia_xx + s.vehicle.inertia_zz) + 0.5 * sigma * s.vehicle.inertia;
  s.vehicle.inertia_xx = s.vehicle.inertia_zz - sigma * s.vehicle.inertia;
  return make_pitch_model(s);
}

}  // namespace

TEST(GravityGradient, CircularOrbitClosedForms) {
  for (double sigma : {0.841269841, 0.2, -0.3, -0.841269841}) {
    const PitchModel m = circular(sigma);
    ASSERT_NEAR(m.vehicle().sigma(), sigma, 1e-12);
    const double exact = sigma > 0 ? std::cosh(2 * pi * std::sqrt(3 * sigma)) : std::cos(2 * pi * std::sqrt(-3 * sigma));
    // Relative to max(1, |phi|): the fast path's and CVODE's accuracy at these settings
    // (constant b, so the only error is the step's; measured below 1e-10 for both).
    const double scale = std::max(1.0, std::abs(exact));
    EXPECT_NEAR(floquet_fast(ModelSystem(m)).phi, exact, 1e-9 * scale) << sigma;
    EXPECT_NEAR(floquet_cvode(ModelSystem(m), IntegratorOptions{Method::adams, 1e-12, 1e-14, 1000000}).phi, exact,
                1e-8 * scale)
        << sigma;
    // int_0^T k_g dt = 3 sigma n^2 T, i.e. k0 = -3 sigma n^2 T (b's constant part).
    const double n = m.source().orbit().mean_motion(), T = m.period();
    const LyapunovReduction r = lyapunov_reduction(m);
    EXPECT_NEAR(r.adaptive.k0 / (-3 * sigma * n * n * T), 1.0, 1e-12) << sigma;
    EXPECT_NEAR(r.trapezoid.k0 / (-3 * sigma * n * n * T), 1.0, 1e-12) << sigma;
  }
}

TEST(GravityGradient, EccentricIntegralOfTheStiffness) {
  // k0 = -3 sigma int (mu / r^3) cos 2 gamma dt against the same integral from the orbit's
  // own states (r, nu; gamma = atan2(e sin nu, 1 + e cos nu) here) by a 20000-point periodic
  // trapezoid (spectrally accurate for a smooth periodic integrand).
  ModelSpec s;
  s.co_rotating = false;  // the reference's gamma is Kepler's: the atmosphere at rest
  const PitchModel m = make_pitch_model(s);
  const Orbit& o = m.source().orbit();
  const double e = o.eccentricity(), T = m.period(), sigma = m.vehicle().sigma();
  const int N = 20000;
  double sum = 0;
  for (int i = 0; i < N; ++i) {
    const OrbitState st = o.state(T * i / N);
    const double gamma = std::atan2(e * std::sin(st.true_anomaly), 1 + e * std::cos(st.true_anomaly));
    sum += earth_mu / (st.radius * st.radius * st.radius) * std::cos(2 * gamma);
  }
  const double expected = -3 * sigma * sum * T / N;
  const LyapunovReduction r = lyapunov_reduction(m);
  EXPECT_NEAR(r.adaptive.k0 / expected, 1.0, 1e-11);
  // Dropping cos 2 gamma (2 gamma ~ 2 e at most) would move it by ~e^2 = 1.3e-3: far outside.
  const double n = o.mean_motion();
  EXPECT_GT(std::abs(r.adaptive.k0 / (-3 * sigma * n * n * T * std::pow(1 - e * e, -1.5)) - 1), 1e-4);
}

TEST(GravityGradient, DependentAxesComposeInEveryCell) {
  // inertia scales I_xx and I_zz with J; sigma then moves them about their mean; inertia_xx
  // overrides I_xx. Each cell against a model built from the vehicle computed by hand.
  DipteChartSpec s;
  s.options.fast.error_estimate = false;
  s.axes = {SweepAxis{"inertia", {0.042, 0.063}}, SweepAxis{"sigma", {0.841269841269841, 0.3}}};
  const ChartResult chart = sweep_dipte(s);
  const Vehicle d{};
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      const double J = s.axes[0].values[i], sigma = s.axes[1].values[j], r = J / d.inertia;
      const double mean = 0.5 * r * (d.inertia_xx + d.inertia_zz);
      ModelSpec m;
      m.options.forcing = Forcing::none;
      m.vehicle.inertia = J;
      m.vehicle.inertia_xx = mean - 0.5 * sigma * J;
      m.vehicle.inertia_zz = mean + 0.5 * sigma * J;
      const double phi = floquet_fast(ModelSystem(make_pitch_model(m)), FastOptions{0.05, 1000, false}).phi;
      EXPECT_NEAR(chart.phi[2 * i + j], phi, 2e-8 * std::max(1.0, std::abs(phi))) << J << " " << sigma;
    }
  }
  s.axes = {SweepAxis{"inertia", {0.042, 0.084}}, SweepAxis{"inertia_xx", {Vehicle{}.inertia_xx}}};
  const ChartResult c2 = sweep_dipte(s);
  ModelSpec m;
  m.options.forcing = Forcing::none;
  m.vehicle.inertia = 0.084, m.vehicle.inertia_zz = 2 * Vehicle{}.inertia_zz;  // I_xx as given
  const double phi = floquet_fast(ModelSystem(make_pitch_model(m)), FastOptions{0.05, 1000, false}).phi;
  EXPECT_NEAR(c2.phi[1], phi, 2e-8 * std::max(1.0, std::abs(phi)));
}

TEST(GravityGradient, BadCellsAndOrbitAxes) {
  DipteChartSpec s;
  s.axes = {linear_axis("inertia_xx", 0.001, 0.2, 5), linear_axis("cma", -2, -1, 2)};
  EXPECT_THROW(sweep_dipte(s), InputError);  // I_xx = 0.2 is no rigid body with J = 0.042
  // Both altitudes on axes: valid in every cell though the perigee exceeds the design apogee.
  s.axes = {SweepAxis{"perigee_km", {200, 800}}, SweepAxis{"apogee_km", {900, 1000}}};
  const ChartResult r = sweep_dipte(s);
  EXPECT_EQ(r.cells(), 4u);
  s.axes = {SweepAxis{"perigee_km", {200, 800}}, SweepAxis{"apogee_km", {700}}};
  EXPECT_THROW(sweep_dipte(s), InputError);  // that cell: apogee below perigee
}

TEST(GravityGradient, MarginEndsForASmallDesignValue) {
  // The root lies ~10^4 design values away: the search must end (it stops at double
  // precision) and land on |phi| = 1.
  ModelSpec s;
  s.options.forcing = Forcing::none;
  s.options.gravity_gradient = false;
  s.coefficients.cma = -1e-7;
  const StabilityMargin m = stability_margin(DipteFamily(s), "cma", 3.0);
  ASSERT_TRUE(m.below.has_value());
  EXPECT_NEAR(*m.phi_at_below, 1.0, 1e-8);
}

TEST(GravityGradient, OffAndSigmaZeroAreTheSameBits) {
  DipteChartSpec off, zero;
  off.axes = zero.axes = {linear_axis("cma", -4, -0.5, 9), linear_axis("damping_sum", -30, -1, 3)};
  off.model.options.gravity_gradient = false;
  zero.model.vehicle.inertia_xx = zero.model.vehicle.inertia_zz = 0.03;  // sigma = 0, gravity gradient on
  const ChartResult a = sweep_dipte(off), b = sweep_dipte(zero);
  EXPECT_EQ(a.phi, b.phi);
  EXPECT_EQ(a.error_estimate, b.error_estimate);
  EXPECT_EQ(a.damped_spectral_radius, b.damped_spectral_radius);
  // And the pitch history (forcing f_g = 0 in both).
  ModelSpec p, q;
  p.options.gravity_gradient = false;
  q.vehicle.inertia_xx = q.vehicle.inertia_zz = 0.03;
  const PitchModel mp = make_pitch_model(p), mq = make_pitch_model(q);
  for (double t : {0.0, 100.0, 2807.0, 5000.0}) {
    EXPECT_EQ(mp.at(t).stiffness, mq.at(t).stiffness);
    EXPECT_EQ(mp.at(t).forcing, mq.at(t).forcing);
  }
}

TEST(GravityGradient, DesignPointIsFarFromStable) {
  // With the gravity gradient the default vehicle is period-doubling unstable with |phi| of
  // order 10^2; the aerodynamics-only model is stable (|phi| < 1) in an atmosphere at rest (with
  // the co-rotating one it is just past the period-doubling boundary, phi = -1.0435).
  ModelSpec s;
  s.co_rotating = false;
  s.options.forcing = Forcing::none;
  const double with = floquet_fast(ModelSystem(make_pitch_model(s))).phi;
  s.options.gravity_gradient = false;
  const double without = floquet_fast(ModelSystem(make_pitch_model(s))).phi;
  EXPECT_GT(std::abs(with), 10);
  EXPECT_LT(std::abs(without), 1);
}

TEST(GravityGradient, FastAgreesWithCvodeOnEveryAxis) {
  DipteChartSpec s;
  s.axes = {linear_axis("cma", -60, -1, 3), linear_axis("sigma", -0.8, 0.8, 3), linear_axis("apogee_km", 400, 800, 2),
            linear_axis("density_scale", 0.5, 2, 2)};
  const ChartResult fast = sweep_dipte(s);
  s.options.path = SweepPath::cvode;
  const ChartResult ref = sweep_dipte(s);
  for (std::size_t i = 0; i < fast.cells(); ++i) {
    EXPECT_NEAR(fast.phi[i], ref.phi[i], 1e-7 * std::max(1.0, std::abs(ref.phi[i]))) << i;
  }
}
