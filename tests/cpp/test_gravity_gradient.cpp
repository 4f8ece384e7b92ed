// The gravity-gradient torque (docs/model.md, "Gravity gradient") against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dipte/floquet.hpp"
#include "dipte/lyapunov.hpp"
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

TEST(GravityGradient, EccentricMeanOfInverseCube) {
  // The mean of (a / r)^3 over the mean anomaly is (1 - e^2)^(-3/2); with cos 2 gamma =
  // 1 - O(e^2) the integral of k_g is 3 sigma n^2 T (1 - e^2)^(-3/2) to O(e^2).
  ModelSpec s;
  const PitchModel m = make_pitch_model(s);
  const double e = m.source().orbit().eccentricity(), n = m.source().orbit().mean_motion(), T = m.period();
  const double first_order = -3 * m.vehicle().sigma() * n * n * T * std::pow(1 - e * e, -1.5);
  const LyapunovReduction r = lyapunov_reduction(m);
  EXPECT_NEAR(r.adaptive.k0 / first_order, 1.0, 4 * e * e);
  EXPECT_NE(r.adaptive.k0, first_order);  // the exact gamma is kept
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
  // order 10^2; the aerodynamics-only model is stable (|phi| < 1).
  ModelSpec s;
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
