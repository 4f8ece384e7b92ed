#include <gtest/gtest.h>

#include <cmath>

#include "dipte/coefficient_source.hpp"
#include "dipte/errors.hpp"

using namespace dipte;

namespace {
const Orbit kOrbit = Orbit::from_altitudes_km(700, 200);
}

// rho' = (d rho / dh) r' and the other rates against fourth-order central differences
// (h = 1 s; the density varies on a time scale of ~100 s near perigee: error ~ 1e-8).
TEST(CoefficientSource, ExactRatesMatchFiniteDifferences) {
  const ExactSource src(kOrbit, DensityProfile::embedded());
  const double h = 1.0;
  for (double t : {101.3, 1500.0, 2700.1, 2900.7, 4100.0}) {
    auto d = [&](auto f) {
      return (-f(src.at(t + 2 * h)) + 8 * f(src.at(t + h)) - 8 * f(src.at(t - h)) +
              f(src.at(t - 2 * h))) / (12 * h);
    };
    const Environment e = src.at(t);
    EXPECT_NEAR(d([](const Environment& x) { return x.density; }) / e.density_rate, 1.0, 1e-6) << t;
    EXPECT_NEAR(d([](const Environment& x) { return x.speed; }), e.speed_rate, 1e-9);
    EXPECT_NEAR(d([](const Environment& x) { return x.true_anomaly; }), e.true_anomaly_rate, 1e-12);
  }
}

// The fit source reproduces the exact one: density to the fit's held-out accuracy
// (1e-4 relative), speed and anomaly to ~1e-12, everywhere on the orbit.
TEST(CoefficientSource, FitAgreesWithExact) {
  const auto profile = DensityProfile::embedded();
  const ExactSource exact(kOrbit, profile);
  const FitSource fit(kOrbit, profile);
  for (int i = 0; i < 997; ++i) {
    const double t = kOrbit.period() * i / 997.0;
    const Environment a = exact.at(t), b = fit.at(t);
    EXPECT_NEAR(b.density / a.density, 1.0, 1e-4) << t;
    EXPECT_NEAR(b.speed / a.speed, 1.0, 1e-12);
    EXPECT_NEAR(b.true_anomaly, a.true_anomaly, 1e-11);
    EXPECT_NEAR(b.true_anomaly_rate / a.true_anomaly_rate, 1.0, 1e-9);
    EXPECT_NEAR(b.true_anomaly_accel, a.true_anomaly_accel, 1e-12 * kOrbit.mean_motion() * kOrbit.mean_motion());
  }
}

// The paper's sampling: altitude linear in time, apogee at i = 0, perigee at N/2 - 1 and N/2.
TEST(CoefficientSource, PaperSamplingMirrorsAltitudes) {
  const auto profile = DensityProfile::embedded();
  const auto s = sample_orbit(kOrbit, profile, 502, Sampling::paper);
  EXPECT_NEAR(s.density[0] / profile.density(700e3), 1.0, 1e-12);
  EXPECT_NEAR(s.density[250] / profile.density(200e3), 1.0, 1e-12);
  EXPECT_NEAR(s.density[251] / profile.density(200e3), 1.0, 1e-12);
  EXPECT_NEAR(s.density[1] / profile.density(698e3), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.density[10], s.density[501 - 10]);
  EXPECT_THROW(sample_orbit(kOrbit, profile, 501, Sampling::paper), InputError);
}

TEST(CoefficientSource, OrbitOutsideProfileIsRejected) {
  const DensityProfile narrow({250e3, 1000e3}, {1e-10, 1e-15});
  EXPECT_THROW(ExactSource(kOrbit, narrow), InputError);
  EXPECT_THROW(FitSource(kOrbit, narrow), InputError);
}
