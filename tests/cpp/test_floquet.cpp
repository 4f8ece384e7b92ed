#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>

#include "dipte/errors.hpp"
#include "dipte/floquet.hpp"
#include "dipte/lyapunov.hpp"
#include "dipte/margin.hpp"
#include "dipte/model_spec.hpp"
#include "golden.hpp"

using namespace dipte;

namespace {

IntegratorOptions reference() {
  IntegratorOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  return o;
}

// Meissner's equation: b = b1 on [0, T/2), b2 on [T/2, T), d = 0.
class Meissner final : public PeriodicSystem {
 public:
  Meissner(double b1, double b2, double T) : b1_(b1), b2_(b2), T_(T) {}
  double period() const override { return T_; }
  void at(double t, double& d, double& d1, double& k) const override {
    const double tau = t - T_ * std::floor(t / T_);
    d = 0, d1 = 0, k = -(tau < T_ / 2 ? b1_ : b2_);
  }
  std::string name() const override { return "Meissner"; }
  // Exact propagator of x'' + b x = 0 over time tau.
  static Eigen::Matrix2d propagator(double b, double tau) {
    Eigen::Matrix2d P;
    if (b > 0) {
      const double w = std::sqrt(b);
      P << std::cos(w * tau), std::sin(w * tau) / w, -w * std::sin(w * tau), std::cos(w * tau);
    } else {
      const double w = std::sqrt(-b);
      P << std::cosh(w * tau), std::sinh(w * tau) / w, w * std::sinh(w * tau), std::cosh(w * tau);
    }
    return P;
  }
  Eigen::Matrix2d exact() const { return propagator(b2_, T_ / 2) * propagator(b1_, T_ / 2); }

 private:
  double b1_, b2_, T_;
};

}  // namespace

// q = 0: phi = cos(pi sqrt(a)) (cosh(pi sqrt(-a)) for a < 0).
TEST(Floquet, MathieuQZeroClosedForm) {
  for (double a : {-0.7, 0.3, 2.5, 7.1}) {
    const double phi = a >= 0 ? std::cos(pi * std::sqrt(a)) : std::cosh(pi * std::sqrt(-a));
    const MathieuSystem s(a, 0);
    // CVODE's global error at rtol 1e-12 is ~1e-10 here (measured); the fast path is exact
    // for constant b (one Magnus step is the exact exponential) up to rounding.
    EXPECT_NEAR(floquet_cvode(s, reference()).phi, phi, 1e-9) << a;
    EXPECT_NEAR(floquet_fast(s).phi, phi, 1e-12) << a;
  }
}

// |phi| = 1 at the characteristic values a_r(q), b_r(q) (scipy, via the golden file).
TEST(Floquet, MathieuCharacteristicValues) {
  for (const char* q : {"0.5", "1", "5"}) {
    for (const char* key : {"a_0", "a_1", "a_2", "b_1", "b_2"}) {
      const auto& g = golden(std::string("mathieu_") + key + "_q" + q);
      const MathieuSystem s(g.value, std::stod(q));
      // theta 0.003: at q = 5 the monodromy's entries reach ~1e2 while |phi| = 1, so phi
      // needs 1e-10 relative accuracy per entry (measured: 2e-8 at theta 0.003, 3e-7 at 0.01).
      const double fast = floquet_fast(s, FastOptions{0.003, 200, false}).phi;
      const double ref = floquet_cvode(s, reference()).phi;
      EXPECT_NEAR(std::abs(fast), 1.0, g.tolerance) << key << " q=" << q;
      EXPECT_NEAR(std::abs(ref), 1.0, g.tolerance) << key << " q=" << q;
    }
  }
}

TEST(Floquet, MeissnerEqualsProductOfPropagators) {
  for (auto [b1, b2] : {std::pair{4.0, 0.25}, std::pair{2.0, -0.5}, std::pair{9.0, 1.0}}) {
    const Meissner m(b1, b2, 2.0);
    const Eigen::Matrix2d exact = m.exact();
    const FloquetResult r = floquet_cvode(m, reference());
    EXPECT_LT((r.hill_monodromy - exact).cwiseAbs().maxCoeff(), 1e-8 * exact.cwiseAbs().maxCoeff());
    // The fast path's fixed grid does not align with the jump at T/2: Magnus assumes smooth
    // b, and the jump costs an O(h |b2 - b1|) error whose constant depends on where the
    // jump falls in its step (measured: first order, erratic). So: below h |b2 - b1| |Phi|
    // at h = T / 1000, and 16x the steps at least 3x more accurate. Use the CVODE path
    // for discontinuous coefficients.
    const double scale = exact.cwiseAbs().maxCoeff(), jump = std::abs(b2 - b1);
    const double e1 = (floquet_fast(m, FastOptions{0.01, 1000, false}).hill_monodromy - exact).cwiseAbs().maxCoeff();
    const double e16 = (floquet_fast(m, FastOptions{0.01, 16000, false}).hill_monodromy - exact).cwiseAbs().maxCoeff();
    EXPECT_LT(e1, 2.0 / 1000 * jump * scale);
    EXPECT_LT(e16, e1 / 3);
  }
}

// Constant d, k: multipliers exp(T s) for the roots s of s^2 - d s - k = 0.
TEST(Floquet, ConstantCoefficientMultipliers) {
  const double T = 10.0, d = -0.03, k = -0.5;
  Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(40, 0, 39) * (T / 40);
  const TabulatedSystem s(t, Eigen::ArrayXd::Constant(40, d), Eigen::ArrayXd::Constant(40, k), T);
  const std::complex<double> root = std::sqrt(std::complex<double>(d * d + 4 * k));
  const std::complex<double> s1 = (d + root) / 2.0;
  const double expected = std::abs(std::exp(T * s1));
  for (const FloquetResult& r : {floquet_cvode(s, reference()), floquet_fast(s)}) {
    EXPECT_NEAR(r.damped_spectral_radius, expected, 1e-9);
    EXPECT_NEAR(std::abs(r.damped_multipliers[0]), expected, 1e-9);
    EXPECT_NEAR(std::arg(r.damped_multipliers[0]) * std::arg(r.damped_multipliers[0]),
                std::pow(std::remainder(T * s1.imag(), 2 * pi), 2), 1e-8);
    EXPECT_NEAR(r.damping_integral, d * T, 1e-12);
  }
}

// Liouville: det Phi_H = 1, det Phi_D = exp(int d); |lambda_D| = exp(int d / 2) |rho_H|.
TEST(Floquet, LiouvilleChecksOnTheDipteModel) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  auto src = std::make_shared<ExactSource>(o, DensityProfile::embedded());
  for (double cma : {-1.635, -10.0, -0.1}) {
    const ModelSystem s(PitchModel(src, Vehicle{}, AeroCoefficients{-10, 0, cma}, ModelOptions{Forcing::none, false, false}));
    const FloquetResult r = floquet_cvode(s, reference());
    EXPECT_LT(r.hill_det_error, 1e-9);
    EXPECT_LT(r.damped_det_error, 1e-9);
    EXPECT_LT(r.damped_multiplier_error, 1e-9);
    const FloquetResult f = floquet_fast(s);
    EXPECT_LT(f.hill_det_error, 1e-12);  // symplectic steps: rounding only
    EXPECT_LT(f.damped_det_error, 1e-12);
    // The fast path against the reference (target: 1e-7).
    EXPECT_NEAR(f.phi, r.phi, 1e-7) << cma;
    EXPECT_LT(std::abs(f.phi - r.phi), 20 * f.error_estimate + 1e-9) << cma;
  }
}

TEST(Margin, RootsLieOnTheBoundaryAndBracketTheDesignPoint) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const PitchModel model(std::make_shared<ExactSource>(o, DensityProfile::embedded()), Vehicle{},
                         AeroCoefficients{-10, 0, -1.635}, ModelOptions{Forcing::none, false, false});
  const StabilityMargin m = stability_margin(model, "cma", 1.0);
  ASSERT_TRUE(m.below && m.above);
  EXPECT_TRUE(m.guaranteed);  // b is affine in C_ma, db/dC_ma = -k_a >= 0 (rho v^2 >= 0)
  EXPECT_LT(*m.below, -1.635);
  EXPECT_GT(*m.above, -1.635);
  // |phi| = 1 at the roots to the bisection tolerance times |d phi / d C_ma| (~10).
  EXPECT_NEAR(*m.phi_at_below, 1.0, 1e-9);
  EXPECT_NEAR(*m.phi_at_above, 1.0, 1e-9);
  // The CVODE reference path puts the root in the same place: its phi there is 1 to
  // the paths' difference (a few 1e-9).
  const double ref = floquet_cvode(ModelSystem(with_parameter(model, "cma", *m.below)), reference()).phi;
  EXPECT_NEAR(std::abs(ref), 1.0, 2e-8);
  EXPECT_DOUBLE_EQ(*m.distance(), std::min(-1.635 - *m.below, *m.above + 1.635));
  // No boundary in w within +- 50 here: none, not nan.
  const StabilityMargin w = stability_margin(model, "damping_sum", 50.0);
  EXPECT_FALSE(w.below || w.above || w.distance());
  EXPECT_FALSE(w.guaranteed);  // b is quadratic in w
  EXPECT_THROW(stability_margin(model, "J", 1.0), InputError);
  EXPECT_THROW(stability_margin(model, "cma", -1.0), InputError);
  MarginOptions bad;
  bad.xtol = 0;
  EXPECT_THROW(stability_margin(model, "cma", 1.0, bad), InputError);
  bad = MarginOptions{};
  bad.max_rotation_step = -1;
  EXPECT_THROW(stability_margin(model, "cma", 1.0, bad), InputError);
}

TEST(Floquet, ClassificationAndSpectrum) {
  const auto s = hill_spectrum(0.5, 2.0, 1e-8);
  EXPECT_EQ(s.classification, StabilityClass::stable);
  const auto u = hill_spectrum(1.5, 2.0, 1e-8);
  EXPECT_EQ(u.classification, StabilityClass::unstable);
  EXPECT_NEAR(std::abs(u.multipliers[0]) * std::abs(u.multipliers[1]), 1.0, 1e-15);
  EXPECT_NEAR(u.exponent, std::acosh(1.5) / 2, 1e-15);
  EXPECT_EQ(hill_spectrum(-3, 1, 1e-8).classification, StabilityClass::period_doubling);
  EXPECT_EQ(hill_spectrum(1 + 1e-10, 1, 1e-8).classification, StabilityClass::boundary);
  // Large phi: the small multiplier 1 / big has no cancellation.
  EXPECT_NEAR(std::abs(hill_spectrum(1e8, 1, 1e-8).multipliers[1]) * 2e8, 1.0, 1e-12);
}

TEST(Floquet, NonPeriodicTabulationIsRejected) {
  Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(50, 0, 49) * 0.1;
  const Eigen::ArrayXd ramp = t;  // jumps from 4.9 back to 0 at the wrap
  EXPECT_THROW(TabulatedSystem(t, ramp, Eigen::ArrayXd::Constant(50, -1.0), 5.0), InputError);
  EXPECT_NO_THROW(TabulatedSystem(t, (t * 2 * pi / 5).sin(), Eigen::ArrayXd::Constant(50, -1.0), 5.0));
}

// Regression only (the engine against itself: its quadrature rules over its own integrand and
// the interval's ends against the equation they were solved from). The independent
// references are Lyapunov.CircularOrbitClosedForms below and tests/python/test_floquet.py.
TEST(Lyapunov, RegressionReductionOfTheDipteModel) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  auto src = std::make_shared<ExactSource>(o, DensityProfile::embedded());
  const PitchModel model(src);
  const LyapunovReduction r = lyapunov_reduction(model);
  EXPECT_NEAR(r.trapezoid.I1 / r.adaptive.I1, 1.0, 1e-6);
  EXPECT_NEAR(r.boole.I1 / r.adaptive.I1, 1.0, 1e-6);
  EXPECT_NEAR(r.boole.I2 / r.adaptive.I2, 1.0, 1e-6);
  const auto& k = r.adaptive;
  const double w = -10;
  // The interval's ends solve int b = 4 / T and int b = 0 (k2 w is rounding here: see below).
  EXPECT_NEAR(k.k0 + k.k1 * r.cma_low + k.k2 * w + k.k3 * w * w, 4 / o.period(), 1e-12);
  EXPECT_NEAR(k.k0 + k.k1 * r.cma_high + k.k2 * w + k.k3 * w * w, 0, 1e-15);
  EXPECT_FALSE(r.admissible);  // T int b = 1542 at the design point: far outside
  EXPECT_GT(r.lyapunov_number, 1000);
  EXPECT_THROW(lyapunov_reduction(model, 502), InputError);
}

// A circular orbit at a profile node (400 km) in still air, aerodynamics only: rho and V are
// constants, so every integral is closed form and every quadrature rule exact. rho is the
// table's value at its node, V = sqrt(mu / a) with mu from docs/model.md; then
// I_1 = rho V^2 T, I_2 = rho^2 V^2 T, k_1 = -2 (A/l) I_1, k_3 = -(A^2/4) I_2, the admissible
// interval 0 < k_1 C_ma + k_3 w^2 <= 4/T, and b = -k - d^2/4 constant: phi = cos(sqrt(b) T).
TEST(Lyapunov, CircularOrbitClosedForms) {
  ModelSpec s;
  s.apogee_km = s.perigee_km = 400;
  s.co_rotating = false;
  s.options.gravity_gradient = false;
  s.options.forcing = Forcing::none;
  const std::vector<double>& h = s.profile.altitudes();
  const auto node = std::find(h.begin(), h.end(), 400e3);
  ASSERT_NE(node, h.end());
  const double rho = s.profile.densities()[static_cast<std::size_t>(node - h.begin())];
  const double mu = 3.986004415e14, a = 6378136.3 + 400e3, V = std::sqrt(mu / a), T = 2 * pi * std::sqrt(a * a * a / mu);
  const double S = 0.01, l = 0.1, J = 0.042, A = S * l * l / (4 * J), w = -10;
  const double I1 = rho * V * V * T, I2 = rho * rho * V * V * T, k1 = -2 * A / l * I1, k3 = -A * A / 4 * I2;
  const double low = (4 / T - k3 * w * w) / k1, high = -k3 * w * w / k1;
  for (double cma : {-1.635, 0.5 * (low + high)}) {
    SCOPED_TRACE(cma);
    s.coefficients = AeroCoefficients{w, 0, cma};
    const PitchModel m = make_pitch_model(s);
    ASSERT_NEAR(m.period() / T, 1, 1e-14);
    const LyapunovReduction r = lyapunov_reduction(m);
    for (const LyapunovCoefficients* c : {&r.adaptive, &r.trapezoid, &r.boole}) {
      EXPECT_NEAR(c->I1 / I1, 1, 1e-12);
      EXPECT_NEAR(c->I2 / I2, 1, 1e-12);
      EXPECT_NEAR(c->k1 / k1, 1, 1e-12);
      EXPECT_NEAR(c->k3 / k3, 1, 1e-12);
      EXPECT_NEAR(c->k2, 0, 1e-15 * std::abs(k3 * w));
    }
    EXPECT_NEAR(r.cma_low / low, 1, 1e-12);
    EXPECT_NEAR(r.cma_high / high, 1, 1e-12);
    const double d = A * w * rho * V, k = 2 * A * cma / l * rho * V * V, b = -k - d * d / 4;
    EXPECT_NEAR(r.hill_integral / (b * T), 1, 1e-12);
    EXPECT_NEAR(r.min_hill / b, 1, 1e-12);
    const bool inside = low <= cma && cma < high;
    EXPECT_EQ(r.admissible, inside);
    EXPECT_EQ(r.lyapunov_stable, inside && b > 0 && b * T * T <= 4);
    // Hill with constant b > 0: X(T) is a rotation by sqrt(b) T. The fast path on constant
    // coefficients is exact to rounding.
    ASSERT_GT(b, 0);
    EXPECT_NEAR(floquet_fast(ModelSystem(m)).phi, std::cos(std::sqrt(b) * T), 1e-10);
  }
}

// b's weights are derived from d, d' and k: at any time they give the transform written here
// from its definition, b = -k + d'/2 - d^2/4, with d, d', k summed from their own weights.
TEST(Floquet, HillWeightsGiveTheTransformOfDAndK) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  auto src = std::make_shared<ExactSource>(o, DensityProfile::embedded());
  const PitchModel model(src, Vehicle{}, AeroCoefficients{-10, -3, -1.635}, ModelOptions{Forcing::kepler, true, true});
  const AffineSystem& s = model.system();
  for (int i = 0; i < 64; ++i) {
    const double t = s.period() * i / 64;
    double d, d1, k;
    s.at(t, d, d1, k);
    const double b = -k + d1 / 2 - d * d / 4;
    EXPECT_NEAR(s.hill(t), b, 1e-13 * (std::abs(k) + std::abs(d1) + d * d)) << t;
  }
}

namespace {

// d on a function whose square the basis does not have.
class NoSquareBasis final : public BasisFunctions {
 public:
  double period() const override { return 1; }
  int size() const override { return 2; }
  int hill_size() const override { return 2; }
  int floquet_size() const override { return 2; }
  void evaluate(double t, double* f) const override { f[0] = 1, f[1] = std::cos(2 * M_PI * t); }
  std::string name() const override { return "no square"; }
  bool smooth() const override { return true; }
};

}  // namespace

TEST(Floquet, HillWeightsNeedTheSquareOfTheDamping) {
  Weights w;
  w.damping[1] = 0.1;
  try {
    AffineSystem(std::make_shared<NoSquareBasis>(), w);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("d weights basis function 1 of 'no square'"), std::string::npos) << e.what();
  }
  w.damping[1] = 0;
  w.stiffness[0] = -2, w.stiffness[1] = -0.5;  // Mathieu's a = 2, q = 0.25: b = -k
  const AffineSystem s(std::make_shared<NoSquareBasis>(), w);
  EXPECT_DOUBLE_EQ(s.hill(0.1), 2 + 0.5 * std::cos(2 * M_PI * 0.1));
}
