// Piecewise-smooth coefficients: breakpoints as grid nodes of the fast path and restarts of
// CVODE, and the fast path's error estimate checked against tight references on random cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "dipte/errors.hpp"
#include "dipte/floquet.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/sweep.hpp"

using namespace dipte;

namespace {

// Meissner's equation: b = b1 on [0, T/2), b2 on [T/2, T), d = 0; its breakpoints declared or not.
class Meissner final : public PeriodicSystem {
 public:
  Meissner(double b1, double b2, double T, bool declared) : b1_(b1), b2_(b2), T_(T), declared_(declared) {}
  double period() const override { return T_; }
  void at(double t, double& d, double& d1, double& k) const override {
    const double tau = t - T_ * std::floor(t / T_);
    d = 0, d1 = 0, k = -(tau < T_ / 2 ? b1_ : b2_);
  }
  std::string name() const override { return "Meissner"; }
  bool smooth() const override { return declared_; }
  std::vector<double> breakpoints() const override {
    return declared_ ? std::vector<double>{T_ / 2, 0.0} : std::vector<double>{};
  }
  // phi of the exact monodromy: the product of the two constant-coefficient propagators.
  double exact_phi() const {
    auto prop = [](double b, double tau, double m[4]) {
      const double w = std::sqrt(std::abs(b));
      if (b > 0) {
        m[0] = std::cos(w * tau), m[1] = std::sin(w * tau) / w, m[2] = -w * std::sin(w * tau), m[3] = m[0];
      } else {
        m[0] = std::cosh(w * tau), m[1] = std::sinh(w * tau) / w, m[2] = w * std::sinh(w * tau), m[3] = m[0];
      }
    };
    double a[4], b[4];
    prop(b1_, T_ / 2, a);
    prop(b2_, T_ / 2, b);
    return 0.5 * ((b[0] * a[0] + b[1] * a[2]) + (b[2] * a[1] + b[3] * a[3]));
  }

 private:
  double b1_, b2_, T_;
  bool declared_;
};

// The same system with its breakpoints hidden (and so not known to be smooth).
class Hidden final : public PeriodicSystem {
 public:
  explicit Hidden(const PeriodicSystem& s) : s_(s) {}
  double period() const override { return s_.period(); }
  void at(double t, double& d, double& d1, double& k) const override { s_.at(t, d, d1, k); }
  std::string name() const override { return s_.name() + " (breakpoints hidden)"; }

 private:
  const PeriodicSystem& s_;
};

ModelSystem dipte_cell(Interpolation interpolation, double cma, double w) {
  ModelSpec s;
  s.profile = DensityProfile::embedded("mean", interpolation);
  s.coefficients.cma = cma;
  s.coefficients.cmq = w;  // C_madot = 0: the damping sum w is C_mq
  return ModelSystem(make_pitch_model(s));
}

IntegratorOptions tight() {
  IntegratorOptions o;
  o.rtol = 1e-13;
  o.atol = 1e-15;
  o.max_steps = 10000000;
  return o;
}

}  // namespace

// Every crossing of a profile node, from the closed form, is where Kepler's equation solved
// numerically (Orbit::state) puts the satellite at that node's altitude; two per node inside
// (perigee, apogee).
TEST(Breakpoints, NodeCrossingsAreWhereTheAltitudeIsANode) {
  const Orbit orbit = Orbit::from_altitudes_km(700, 200);
  const DensityProfile p = DensityProfile::embedded("mean");
  const std::vector<double> t = altitude_crossings(orbit, p.altitudes());
  int inside = 0, at_ends = 0;
  for (double h : p.altitudes()) {
    const bool touched = std::abs(h - orbit.perigee_altitude()) < 1e-3 || std::abs(h - orbit.apogee_altitude()) < 1e-3;
    at_ends += touched;
    inside += !touched && h > orbit.perigee_altitude() && h < orbit.apogee_altitude();
  }
  EXPECT_EQ(static_cast<int>(t.size()), 2 * inside + at_ends);
  ASSERT_GT(inside, 200);  // the embedded profile has a node every 2 km
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
  EXPECT_GE(t.front(), 0);
  EXPECT_LT(t.back(), orbit.period());
  const std::vector<double>& nodes = p.altitudes();
  for (double ti : t) {
    const double h = orbit.state(ti).altitude;
    const double nearest = *std::min_element(nodes.begin(), nodes.end(), [h](double a, double b) {
      return std::abs(a - h) < std::abs(b - h);
    });
    // 1 mm: the closed form and Kepler's solver agree to ~1e-9 of the radius (measured
    // < 1e-6 m); the nodes are 2000 m apart, so a wrong node could not pass.
    EXPECT_NEAR(h, nearest, 1e-3) << "t = " << ti;
  }
  // A circular orbit crosses nothing; a profile node outside the orbit is not crossed.
  EXPECT_TRUE(altitude_crossings(Orbit::from_altitudes_km(400, 400), {300e3, 500e3}).empty());
  EXPECT_EQ(altitude_crossings(orbit, {100e3, 800e3}).size(), 0u);
}

TEST(Breakpoints, BadBreakpointsAreRefused) {
  EXPECT_THROW(checked_breakpoints({0.5, 2.5}, 2.0, "test"), InputError);
  EXPECT_EQ(checked_breakpoints({0.5, 2.0}, 2.0, "test"), (std::vector<double>{0.0, 0.5}));  // T is 0
  EXPECT_THROW(checked_breakpoints({-1e-9}, 2.0, "test"), InputError);
  EXPECT_THROW(checked_breakpoints({std::nan("")}, 2.0, "test"), InputError);
  EXPECT_EQ(checked_breakpoints({1.5, 0.5, 1.5, 0.0}, 2.0, "test"), (std::vector<double>{0.0, 0.5, 1.5}));
}

// With its jump a grid node, each Magnus step of Meissner's equation integrates a constant b,
// where one step is the exact exponential: the fast path is exact to rounding and its
// estimate trusted. Hidden, the same jump falls inside a step (first-order error, erratic)
// and the estimate says it cannot be trusted.
TEST(Breakpoints, MeissnerIsExactWithItsJumpAsANode) {
  for (auto [b1, b2] : {std::pair{4.0, 0.25}, std::pair{2.0, -0.5}, std::pair{9.0, 1.0}}) {
    const Meissner m(b1, b2, 2.0, true);
    const double exact = m.exact_phi();
    const FloquetResult f = floquet_fast(m);
    // Rounding over ~1000 steps of a monodromy with entries up to ~10: 1e-12 relative.
    EXPECT_NEAR(f.phi, exact, 1e-12 * std::max(1.0, std::abs(exact))) << b1 << " " << b2;
    EXPECT_TRUE(f.error_estimate_trusted);
    EXPECT_LE(std::abs(f.phi - exact), f.error_estimate + 1e-13);  // the estimate is of discretisation, not rounding
    // CVODE steps across the jump (stopping there did not pay on the DiPTE model): its error
    // control catches it, to 1.9e-9 measured at rtol 1e-13.
    EXPECT_NEAR(floquet_cvode(m, tight()).phi, exact, 1e-8 * std::max(1.0, std::abs(exact)));
    const Hidden hidden(m);
    const FloquetResult g = floquet_fast(hidden);
    EXPECT_FALSE(g.error_estimate_trusted);
    EXPECT_GT(std::abs(g.phi - exact), 1e-9);  // what the breakpoint fixes: the jump mid-step
  }
}

// The error estimate against the truth on random cells of the default chart's range, for
// both interpolations (and the gravity gradient on, the default), at the defaults and at a
// finer grid: |error| <= estimate in at least 99 % of the cells and <= 2 estimate in every
// one. The truth: the fast path at theta / 8 and 8 x min_steps (a sixth-order method: ~2e5x
// smaller discretisation errors), itself checked against CVODE at rtol 1e-13 (an independent
// integrator) on a few cells; its own estimate, which holds its rounding floor, is added to
// the allowance. The estimate is phi_h's and the result is phi extrapolated from the h and
// 2h grids, whose error is far smaller. Measured over 100 other cells: error / estimate at
// most 0.38 (PCHIP) and 0.10 (linear) at the defaults, 0.12 and 0.01 at theta 0.2; coarser
// than the defaults it fails (1.8 in 1 of 100 PCHIP cells at theta 0.3, README).
TEST(Breakpoints, ErrorEstimateBoundsTheErrorOnRandomCells) {
  for (Interpolation interpolation : {Interpolation::pchip, Interpolation::linear}) {
    for (const FastOptions& options : {FastOptions{}, FastOptions{0.2, 64, true}}) {
      std::mt19937_64 rng(7);
      std::uniform_real_distribution<double> cma(-10, 0), w(-50, 0);
      int exceeded = 0, cells = 60;
      for (int i = 0; i < cells; ++i) {
        const double c = cma(rng), d = w(rng);  // in this order (function arguments have none)
        const ModelSystem s = dipte_cell(interpolation, c, d);
        const FloquetResult f = floquet_fast(s, options);
        const FloquetResult truth = floquet_fast(s, FastOptions{options.theta / 8, 8 * options.min_steps, true});
        ASSERT_TRUE(f.error_estimate_trusted);
        const double error = std::abs(f.phi - truth.phi);
        exceeded += error > f.error_estimate + truth.error_estimate;
        EXPECT_LE(error, 2 * f.error_estimate + truth.error_estimate)
            << "cell " << i << ": cma " << c << ", w " << d << ", phi " << truth.phi << ", theta " << options.theta;
        if (i < 2 && options.theta == FastOptions{}.theta) {
          // CVODE's own error at rtol 1e-13: ~1e-10 relative (measured up to 2.1e-10).
          EXPECT_NEAR(floquet_cvode(s, tight()).phi, truth.phi, 2e-9 * std::max(1.0, std::abs(truth.phi)));
        }
      }
      EXPECT_LE(exceeded, cells / 100) << to_string(interpolation) << ", theta " << options.theta;
    }
  }
}

// The accuracy the defaults promise (README, "Floquet analysis"): every random cell within
// 1e-8 of max(1, |phi|) for both interpolations (measured over 100 cells: 1.2e-9 PCHIP,
// 1.2e-10 linear in log rho, whose kinks are grid nodes).
TEST(Breakpoints, TheDefaultsReachTheTargetAccuracy) {
  for (Interpolation interpolation : {Interpolation::pchip, Interpolation::linear}) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> cma(-10, 0), w(-50, 0);
    for (int i = 0; i < 12; ++i) {
      const double c = cma(rng), d = w(rng);
      const ModelSystem s = dipte_cell(interpolation, c, d);
      const double phi = floquet_fast(s).phi;
      const double truth = floquet_fast(s, FastOptions{FastOptions{}.theta / 8, 8 * FastOptions{}.min_steps, false}).phi;
      EXPECT_NEAR(phi, truth, 1e-8 * std::max(1.0, std::abs(truth))) << "cell " << i << ", " << to_string(interpolation);
    }
  }
}

// Mathieu's equation on the chart a in [0, 20] x q in [0, 10] (41 x 21, the README's) at
// the Mathieu chart's defaults: the estimate bounds the error as above, and every cell is
// within 5e-9 (measured: 7.9e-10; error / estimate at most 1.12, above 1 in 1 of the 861
// cells, where both are below 1e-9). The truth: the same chart at
// theta / 8 and 8 x min_steps, within 3.7e-12 of DOP853 at rtol 1e-13 (measured with scipy).
TEST(Breakpoints, MathieuEstimateBoundsTheError) {
  MathieuChartSpec s;
  s.axes = {linear_axis("a", 0, 20, 41), linear_axis("q", 0, 10, 21)};
  const ChartResult r = sweep_mathieu(s);
  const FastOptions defaults = s.options.fast;
  s.options.fast = FastOptions{defaults.theta / 8, 8 * defaults.min_steps, true};
  const ChartResult truth = sweep_mathieu(s);
  int exceeded = 0;
  for (std::size_t i = 0; i < r.cells(); ++i) {
    const double error = std::abs(r.phi[i] - truth.phi[i]);
    EXPECT_LE(error, 5e-9) << "cell " << i;
    exceeded += error > r.error_estimate[i] + truth.error_estimate[i];
    EXPECT_LE(error, 2 * r.error_estimate[i] + truth.error_estimate[i]) << "cell " << i;
  }
  EXPECT_LE(exceeded, static_cast<int>(r.cells()) / 100);
}
