#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "dipte/coefficient_source.hpp"
#include "dipte/errors.hpp"
#include "dipte/forcing.hpp"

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

// --- The co-rotating atmosphere (docs/model.md) ------------------------------------------

// |v_rel| from the 3-D vectors: r and v of the orbit rotated by i and omega_p, the air
// omega_E z x r; the in-plane components along r and h x r, the normal one along h.
TEST(CoRotation, AirFlowAgreesWithTheVectorFormula) {
  for (auto [i_deg, w_deg] : {std::pair{51.6, 0.0}, {0.0, 0.0}, {90.0, 10.0}, {120.0, 300.0}}) {
    const Orbit o = kOrbit.with_orientation(i_deg, w_deg);
    const double i = o.inclination(), w = o.argument_of_perigee(), e = o.eccentricity();
    const double k = std::sqrt(earth_mu / o.semi_latus_rectum());
    for (int n = 0; n < 40; ++n) {
      const double nu = 2 * pi * n / 40;
      const double r = o.semi_latus_rectum() / (1 + e * std::cos(nu));
      // Perifocal axes P, Q and the normal h in an inertial frame with the node on x.
      const double P[3] = {std::cos(w), std::cos(i) * std::sin(w), std::sin(i) * std::sin(w)};
      const double Q[3] = {-std::sin(w), std::cos(i) * std::cos(w), std::sin(i) * std::cos(w)};
      const double h[3] = {0, -std::sin(i), std::cos(i)};
      double pos[3], vel[3], vrel[3];
      for (int j = 0; j < 3; ++j) {
        pos[j] = r * (std::cos(nu) * P[j] + std::sin(nu) * Q[j]);
        vel[j] = k * (-std::sin(nu) * P[j] + (e + std::cos(nu)) * Q[j]);
      }
      const double air[3] = {-earth_rotation_rate * pos[1], earth_rotation_rate * pos[0], 0};
      for (int j = 0; j < 3; ++j) vrel[j] = vel[j] - air[j];
      const double speed = std::sqrt(vrel[0] * vrel[0] + vrel[1] * vrel[1] + vrel[2] * vrel[2]);
      double radial = 0, normal = 0;
      for (int j = 0; j < 3; ++j) radial += vrel[j] * pos[j] / r, normal += vrel[j] * h[j];
      const AirFlow f = air_flow(o, nu, true);
      EXPECT_NEAR(f.speed / speed, 1.0, 1e-14) << i_deg << " " << nu;
      EXPECT_NEAR(f.radial, radial, 1e-9);
      EXPECT_NEAR(f.crossflow, normal, 1e-9);
      EXPECT_NEAR(f.transverse * f.transverse + radial * radial + normal * normal, speed * speed, 1e-6);
    }
  }
}

// Equatorial prograde orbit: |v_rel|^2 = v^2 - 2 omega_E r v_theta + omega_E^2 r^2, about
// 12 % less dynamic pressure at the 200 km perigee.
TEST(CoRotation, EquatorialSpeedClosedForm) {
  const Orbit o = kOrbit.with_orientation(0, 0);
  const ExactSource src(o, DensityProfile::embedded());
  for (double t : {0.0, 700.0, 2807.6, 4000.0}) {
    const OrbitState s = o.state(t);
    const double vt = s.radius * s.true_anomaly_rate, wr = earth_rotation_rate * s.radius;
    const double ref = s.speed * s.speed - 2 * wr * vt + wr * wr;
    EXPECT_NEAR(src.at(t).speed * src.at(t).speed / ref, 1.0, 1e-14) << t;
  }
  const Environment p = src.at(o.period() / 2);
  const double ratio = std::pow(p.speed / o.state(o.period() / 2).speed, 2);
  EXPECT_NEAR(ratio, 0.8826, 1e-4);
}

// gamma_rel's nu-derivatives against central differences of gamma_rel (h = 1e-4 rad).
TEST(CoRotation, PathAngleDerivativesMatchFiniteDifferences) {
  const Orbit o = kOrbit.with_orientation(28.5, 40);
  const double h = 1e-4;
  for (double nu : {0.1, 1.0, 2.5, 3.3, 5.9}) {
    const AirFlow a = air_flow(o, nu - h, true), b = air_flow(o, nu, true), c = air_flow(o, nu + h, true);
    EXPECT_NEAR((c.path_angle - a.path_angle) / (2 * h), b.path_angle_nu, 1e-9);
    EXPECT_NEAR((c.path_angle_nu - a.path_angle_nu) / (2 * h), b.path_angle_nunu, 1e-8);
    EXPECT_NEAR((c.speed - a.speed) / (2 * h), b.speed_nu, 1e-5);
  }
}

// Off: the speed is vis-viva's and the flow direction the velocity's, bit for bit.
TEST(CoRotation, OffIsStillAir) {
  const ExactSource src(kOrbit.with_orientation(70, 200), DensityProfile::embedded(), false);
  EXPECT_FALSE(src.co_rotating());
  for (double t : {0.0, 1000.0, 2807.6}) {
    const Environment e = src.at(t);
    const OrbitState s = kOrbit.state(t);
    EXPECT_EQ(e.speed, s.speed);
    EXPECT_EQ(e.speed_rate, s.speed_rate);
    EXPECT_EQ(e.flow_direction_rate, velocity_direction_rate(kOrbit.eccentricity(), s.true_anomaly, s.true_anomaly_rate));
    EXPECT_EQ(e.crossflow, 0.0);
    EXPECT_EQ(e.air_turn_rate, 0.0);
  }
}

TEST(CoRotation, OrientationOutOfRangeIsRefused) {
  EXPECT_THROW(kOrbit.with_orientation(-0.1, 0), InputError);
  EXPECT_THROW(kOrbit.with_orientation(180.1, 0), InputError);
  EXPECT_THROW(kOrbit.with_orientation(10, 360), InputError);
  EXPECT_THROW(kOrbit.with_orientation(std::nan(""), 0), InputError);
  EXPECT_NO_THROW(kOrbit.with_orientation(180, 359.9));
}
