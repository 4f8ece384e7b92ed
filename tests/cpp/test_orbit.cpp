#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"
#include "golden.hpp"

using dipte::Orbit;

namespace {

// Independent reference for Kepler's equation: plain bisection on [M - 1, M + 1]
// (|E - M| <= e < 1) down to adjacent doubles.
double kepler_bisect(double M, double e) {
  double lo = M - 1, hi = M + 1;
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (mid - e * std::sin(mid) - M > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST(Orbit, DipteEccentricityAndPeriod) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  EXPECT_NEAR(o.eccentricity(), golden("dipte_eccentricity").value,
              golden("dipte_eccentricity").tolerance);
  EXPECT_NEAR(o.period(), golden("dipte_period_s").value, golden("dipte_period_s").tolerance);
  EXPECT_NEAR(o.apogee_altitude(), 700e3, 1e-6);
  EXPECT_NEAR(o.perigee_altitude(), 200e3, 1e-6);
}

TEST(Orbit, KeplerMatchesBisectionForAllEccentricities) {
  for (double e : {0.0, 1e-12, 0.0366, 0.5, 0.9, 0.99}) {
    for (int i = -200; i <= 200; ++i) {
      const double M = 0.0731 * i * 3.7;  // about +-54 rad: many periods
      const double E = dipte::solve_kepler(M, e);
      const double ref = kepler_bisect(M, e);
      // Full double precision: a few ulps of E plus the rounding of M (half an ulp of
      // |M|) amplified by the condition number dE/dM = 1 / (1 - e cos E).
      const double cond = 1 / (1 - e * std::cos(E));
      EXPECT_NEAR(E, ref, 8e-16 * std::max(1.0, std::abs(E)) + 4e-16 * std::abs(M) * cond)
          << "M=" << M << " e=" << e;
      EXPECT_NEAR(E - e * std::sin(E), M, 4e-15 * std::max(1.0, std::abs(M)));
    }
  }
}

TEST(Orbit, ApogeeAtTimeZeroPerigeeAtHalfPeriod) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const auto a = o.state(0), p = o.state(o.period() / 2);
  EXPECT_NEAR(a.true_anomaly, dipte::pi, 1e-14);
  EXPECT_NEAR(a.altitude, 700e3, 1e-6);
  EXPECT_NEAR(p.true_anomaly, 2 * dipte::pi, 1e-12);
  EXPECT_NEAR(p.altitude, 200e3, 1e-6);
}

// Energy and angular momentum along the orbit, with the velocity taken from the
// kinematic components (r', r nu') rather than from vis-viva.
TEST(Orbit, EnergyAndAngularMomentumConserved) {
  for (double e : {0.0, 0.0366132, 0.5, 0.9}) {
    const Orbit o = Orbit::from_elements(7e6, e);
    const double h_ref = std::sqrt(dipte::earth_mu * o.semi_latus_rectum());
    const double energy_ref = -dipte::earth_mu / (2 * o.semi_major_axis());
    for (int i = 0; i < 1000; ++i) {
      const double t = o.period() * (i * 0.0173);  // about 17 periods
      const auto s = o.state(t);
      const double v2 = s.radius_rate * s.radius_rate +
                        std::pow(s.radius * s.true_anomaly_rate, 2);
      const double energy = 0.5 * v2 - dipte::earth_mu / s.radius;
      EXPECT_NEAR(energy / energy_ref, 1.0, 1e-12) << "e=" << e << " t=" << t;
      EXPECT_NEAR(s.radius * s.radius * s.true_anomaly_rate / h_ref, 1.0, 1e-12);
      EXPECT_NEAR(s.speed * s.speed / v2, 1.0, 1e-12);
    }
  }
}

// Rates against a fourth-order central difference: truncation (n h)^4 ~ 1e-13 and
// rounding eps |f| / h ~ 1e-14 relative at h = 1 s, so 1e-9 of the rate's scale is safe.
TEST(Orbit, RatesMatchFiniteDifferences) {
  for (double e : {0.0366132, 0.5}) {
    const Orbit o = Orbit::from_elements(6828136.3, e);
    const double h = 1.0;
    for (int i = 0; i < 50; ++i) {
      const double t = o.period() * (0.013 + i * 0.0217);
      auto d = [&](auto f) {
        return (-f(o.state(t + 2 * h)) + 8 * f(o.state(t + h)) - 8 * f(o.state(t - h)) +
                f(o.state(t - 2 * h))) / (12 * h);
      };
      const auto s = o.state(t);
      const double n = o.mean_motion();
      EXPECT_NEAR(d([](auto x) { return x.true_anomaly; }), s.true_anomaly_rate, 1e-9 * n);
      EXPECT_NEAR(d([](auto x) { return x.true_anomaly_rate; }), s.true_anomaly_accel, 1e-9 * n * n);
      EXPECT_NEAR(d([](auto x) { return x.radius; }), s.radius_rate, 1e-9 * n * 7e6);
      EXPECT_NEAR(d([](auto x) { return x.speed; }), s.speed_rate, 1e-9 * n * 8e3);
    }
  }
}

TEST(Orbit, ManyPeriodsArePeriodic) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const auto s0 = o.state(1234.5), s1 = o.state(1234.5 + 100 * o.period());
  EXPECT_NEAR(s1.true_anomaly - s0.true_anomaly, 200 * dipte::pi, 1e-9);
  EXPECT_NEAR(s1.radius, s0.radius, 1e-6);
}

TEST(Orbit, VectorisedEqualsScalar) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(101, -o.period(), 3 * o.period());
  const auto s = o.states(t);
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    EXPECT_EQ(s.true_anomaly[i], o.state(t[i]).true_anomaly);
    EXPECT_EQ(s.speed_rate[i], o.state(t[i]).speed_rate);
  }
}

TEST(Orbit, BadInputIsRejectedWithMessage) {
  EXPECT_THROW(Orbit::from_altitudes_km(200, 700), dipte::InputError);
  EXPECT_THROW(Orbit::from_altitudes_km(700, -1), dipte::InputError);
  EXPECT_THROW(Orbit::from_altitudes_km(NAN, 200), dipte::InputError);
  EXPECT_THROW(Orbit::from_elements(7e6, 1.0), dipte::InputError);
  EXPECT_THROW(Orbit::from_elements(-7e6, 0.1), dipte::InputError);
  EXPECT_THROW(dipte::solve_kepler(1.0, -0.1), dipte::InputError);
  EXPECT_THROW(Orbit::from_altitudes_km(700, 200).state(INFINITY), dipte::InputError);
  try {
    Orbit::from_altitudes_km(200, 700);
    FAIL();
  } catch (const dipte::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("apogee altitude 200 km is below the perigee altitude 700 km"),
              std::string::npos) << e.what();
  }
}
