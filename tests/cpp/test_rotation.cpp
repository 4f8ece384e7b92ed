// The lifted rotation number (dipte/rotation.hpp) on both Floquet paths, against closed forms:
// the constant-coefficient case (Mathieu at q = 0: rho = sqrt(a)) and piecewise-constant b,
// whose zeros are counted exactly over many periods (rho = lim zeros(N T) / N), with no part
// of the engine's propagation in the reference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/LU>

#include "dipte/errors.hpp"
#include "dipte/family.hpp"
#include "dipte/floquet.hpp"
#include "dipte/margin.hpp"
#include "dipte/orbit.hpp"
#include "dipte/rotation.hpp"

using namespace dipte;

namespace {

const IntegratorOptions kTight{Method::adams, 1e-12, 1e-14, 1000000};

// b = levels[i] on the i-th of equal pieces of [0, T), d = 0; the jumps declared.
class PiecewiseConstant final : public PeriodicSystem {
 public:
  PiecewiseConstant(std::vector<double> levels, double T) : levels_(std::move(levels)), T_(T) {}
  double period() const override { return T_; }
  void at(double t, double& d, double& d1, double& k) const override {
    const double tau = t - T_ * std::floor(t / T_);
    const auto i = std::min(levels_.size() - 1, static_cast<std::size_t>(tau / T_ * levels_.size()));
    d = 0, d1 = 0, k = -levels_[i];
  }
  std::string name() const override { return "piecewise-constant b"; }
  bool smooth() const override { return true; }
  std::vector<double> breakpoints() const override {
    std::vector<double> t;
    for (std::size_t i = 0; i < levels_.size(); ++i) t.push_back(T_ * i / levels_.size());
    return t;
  }

  // Zeros of beta in (0, N T] for the solution from (beta, beta') = (1, 0), counted in closed
  // form piece by piece: b = w^2 > 0 gives beta = R sin(w t + phase); b = 0 (beta linear) and
  // b = -w^2 < 0 (a zero where tanh(w t) = -w beta / beta') give at most one. The vector is
  // renormalised (zeros do not care).
  double zeros(int periods) const {
    double beta = 1, rate = 0, count = 0;
    const double tau = T_ / levels_.size();
    for (int n = 0; n < periods; ++n) {
      for (double b : levels_) {
        const double w = std::sqrt(std::abs(b));
        double nb, nr;
        if (b > 0) {
          const double phase = std::atan2(w * beta, rate);  // beta = R sin(phase), beta' = R w cos(phase)
          count += std::floor((phase + w * tau) / pi) - std::floor(phase / pi);
          nb = beta * std::cos(w * tau) + rate / w * std::sin(w * tau);
          nr = -beta * w * std::sin(w * tau) + rate * std::cos(w * tau);
        } else if (b == 0) {
          // beta(t) = beta + rate t.
          const double root = rate != 0 ? -beta / rate : -1.0;
          if (root > 0 && root <= tau) count += 1;
          nb = beta + rate * tau, nr = rate;
        } else {
          // beta(t) = beta cosh + (rate / w) sinh: a zero in (0, tau] iff tanh(w t) = -w beta / rate
          // has a root there.
          const double target = rate != 0 ? -w * beta / rate : -1.0;
          if (target > 0 && target <= std::tanh(w * tau)) count += 1;
          nb = beta * std::cosh(w * tau) + rate / w * std::sinh(w * tau);
          nr = beta * w * std::sinh(w * tau) + rate * std::cosh(w * tau);
        }
        const double norm = std::hypot(nb, nr);
        beta = nb / norm, rate = nr / norm;
      }
    }
    return count;
  }

 private:
  std::vector<double> levels_;
  double T_;
};

}  // namespace

TEST(RotationNumber, ConstantCoefficientIsSqrtA) {
  // Mathieu at q = 0: b = a over T = pi, so the Prufer angle turns sqrt(a) half-turns per
  // period (0 for a <= 0: no zeros).
  for (double a : {-2.0, 0.0, 0.3, 1.7, 6.25, 30.5, 99.3, 400.7}) {
    const MathieuSystem m(a, 0);
    const double expected = a > 0 ? std::sqrt(a) : 0.0;
    const FloquetResult fast = floquet_fast(m), cvode = floquet_cvode(m, kTight);
    EXPECT_NEAR(fast.rotation_number, expected, 1e-8) << a;
    EXPECT_NEAR(cvode.rotation_number, expected, 1e-8) << a;
  }
}

TEST(RotationNumber, PiecewiseConstantAgainstExactZeroCount) {
  // Stable, hyperbolic and period-doubling cases, with b < 0 pieces and many half-turns.
  const std::vector<std::vector<double>> cases = {
      {4.0, 0.5}, {30.0, -3.0}, {9.0, 9.0, -20.0}, {1.0, 0.1}, {200.0, -50.0, 10.0, 0.0}, {2.3, 2.3}, {-1.0, -4.0}};
  const int periods = 100000;
  for (const auto& levels : cases) {
    const PiecewiseConstant system(levels, 2.0);
    const double reference = system.zeros(periods) / periods;  // within 1 / periods of rho
    const FloquetResult fast = floquet_fast(system), cvode = floquet_cvode(system, kTight);
    EXPECT_NEAR(fast.rotation_number, reference, 2.0 / periods) << levels[0] << ", " << levels[1];
    EXPECT_NEAR(cvode.rotation_number, reference, 2.0 / periods) << levels[0] << ", " << levels[1];
    // An integer exactly where |phi| >= 1, of phi's parity.
    for (const FloquetResult* r : {&fast, &cvode}) {
      if (std::abs(r->phi) >= 1) {
        EXPECT_EQ(r->rotation_number, std::nearbyint(r->rotation_number));
        EXPECT_EQ(std::fmod(std::abs(r->rotation_number), 2.0), r->phi > 0 ? 0.0 : 1.0);
      } else {
        EXPECT_NEAR(std::cos(pi * r->rotation_number), r->phi, 1e-12);
      }
    }
  }
}

TEST(RotationNumber, FromAMonodromyAndHalfTurns) {
  // A rotation by omega = 0.6 pi conjugated by a shear: rho = 0.6 + 2 j, j from the half-turns.
  Eigen::Matrix2d R, P;
  R << std::cos(0.6 * pi), std::sin(0.6 * pi), -std::sin(0.6 * pi), std::cos(0.6 * pi);
  P << 1, 0.3, 0, 1;
  const Eigen::Matrix2d X = P * R * P.inverse();
  const double near_two[2] = {2.5, 2.9}, first[2] = {0.1, 1.4};
  EXPECT_NEAR(rotation_number(X, near_two), 2.6, 1e-15);
  EXPECT_NEAR(rotation_number(X, first), 0.6, 1e-15);
  // The inverse rotation (Phi_H(0, 1) < 0): 2 - 0.6.
  const Eigen::Matrix2d Y = X.inverse();
  EXPECT_NEAR(rotation_number(Y, first), 1.4, 1e-15);
  // Hyperbolic: the integer of phi's parity nearest the column that is nearer one.
  Eigen::Matrix2d H;
  H << 3, 0, 0, 1.0 / 3;
  const double turns[2] = {3.95, 4.3};
  EXPECT_EQ(rotation_number(H, turns), 4.0);
  // phi < -1: odd; the second column (0.7 from 5) is nearer than the first (0.95 from 3).
  EXPECT_EQ(rotation_number(-H, turns), 5.0);
  Eigen::Matrix2d N = Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(rotation_number(N, turns)));
}

TEST(RotationNumber, Bands) {
  EXPECT_EQ(rotation_band(0.0), 0);
  EXPECT_EQ(rotation_band(0.4), 1);
  EXPECT_EQ(rotation_band(3.0), 6);
  EXPECT_EQ(rotation_band(3.9999), 7);
  EXPECT_THROW(rotation_band(std::numeric_limits<double>::quiet_NaN()), SolverError);
  EXPECT_THROW(rotation_band(1e300), SolverError);  // no integer part a double can tell
}

TEST(RotationNumber, CoexistencePointsAreOneBoundary) {
  // Mathieu at q = 0: every instability interval [b_r, a_r] shrinks to the point a = r^2,
  // where |phi| touches 1 and rounding flips the band back and forth. stable_bands reports
  // one boundary there: the bands (0, 1), (1, 4), (4, 5) with rho's floors 0, 1, 2.
  const StableBands b = stable_bands(MathieuFamily(0, 0), "a", 0.0, 5.0);
  ASSERT_EQ(b.bands.size(), 3u);
  EXPECT_TRUE(b.guaranteed);
  const double ends[3][2] = {{0, 1}, {1, 4}, {4, 5}};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(b.bands[k].rotation_floor, k);
    EXPECT_NEAR(b.bands[k].lower, ends[k][0], 1e-6);
    EXPECT_NEAR(b.bands[k].upper, ends[k][1], 1e-6);
  }
}

TEST(RotationNumber, CoexistenceWithoutTheErrorEstimate) {
  // Without the estimate a rounding-level floor decides what is undecided: still 3 bands.
  MarginOptions o;
  o.fast.error_estimate = false;
  const StableBands b = stable_bands(MathieuFamily(0, 0), "a", 0.0, 5.0, o);
  EXPECT_EQ(b.bands.size(), 3u);
}

TEST(RotationNumber, ToleranceBelowTheDoublesEnds) {
  // xtol far below an ulp: the brackets stop at a few ulps instead of bisecting for ever.
  MarginOptions o;
  o.xtol = 1e-20;
  const StabilityMargin m = stability_margin(MathieuFamily(1.5, 0.5), "a", 3.0, o);  // a_1 = 1.4668, b_2 = 3.9170
  ASSERT_TRUE(m.below && m.above);
  EXPECT_TRUE(m.guaranteed);
}
