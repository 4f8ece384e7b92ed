#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dipte/basis_fit.hpp"
#include "dipte/coefficient_source.hpp"
#include "dipte/errors.hpp"
#include "dipte/periodic_spline.hpp"
#include "golden.hpp"

using namespace dipte;

namespace {

const double kPeriod = 5615.19;

Eigen::ArrayXd uniform_times(int n, double T = kPeriod) {
  return Eigen::ArrayXd::LinSpaced(n, 0, n - 1) * (T / n);
}

BasisOptions fixed(BasisFamily f, ArgumentScaling s, FitTarget tg, int H, double m) {
  return BasisOptions{f, s, tg, H, m, false, 0.99};
}

}  // namespace

// A series built from known coefficients is recovered exactly by the fit (closed form).
TEST(BasisFit, RecoversAKnownSeries) {
  for (auto family : {BasisFamily::sn, BasisFamily::cn, BasisFamily::dn, BasisFamily::sncn,
                      BasisFamily::fourier}) {
    for (auto scaling : {ArgumentScaling::periodic, ArgumentScaling::paper}) {
      const int H = 4;
      const int cols = 1 + ((family == BasisFamily::sncn || family == BasisFamily::fourier) ? 2 : 1) * H;
      Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(cols, 0.5, -0.7);
      const BasisSeries truth(family, scaling, FitTarget::linear, H, 0.3, kPeriod, a);
      const Eigen::ArrayXd t = uniform_times(97);
      const BasisFit fit = fit_basis(t, truth.values(t), kPeriod,
                                     fixed(family, scaling, FitTarget::linear, H, 0.3));
      EXPECT_LT((fit.series.coefficients() - a).cwiseAbs().maxCoeff(), 1e-12)
          << to_string(family) << " " << to_string(scaling);
      EXPECT_EQ(fit.rank, cols);
    }
  }
}

// A Fourier basis is the m = 0 limit of sncn: identical columns, identical fits.
TEST(BasisFit, FourierEqualsSncnAtMZero) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const auto s = sample_orbit(o, DensityProfile::embedded());
  const auto f = fit_basis(s.time, s.density, o.period(),
                           fixed(BasisFamily::fourier, ArgumentScaling::periodic, FitTarget::log, 10, 0));
  const auto e = fit_basis(s.time, s.density, o.period(),
                           fixed(BasisFamily::sncn, ArgumentScaling::periodic, FitTarget::log, 10, 0));
  EXPECT_LT((f.series.coefficients() - e.series.coefficients()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(f.samples.sum_squares / e.samples.sum_squares, 1.0, 1e-9);
}

// Periodic scaling makes every basis function T-periodic to rounding, at every harmonic;
// the paper's scaling does not (for m > 0), and the fit reports that defect.
TEST(BasisFit, PeriodicScalingIsPeriodic) {
  for (auto family : {BasisFamily::sn, BasisFamily::cn, BasisFamily::dn, BasisFamily::sncn}) {
    const BasisSeries shape(family, ArgumentScaling::periodic, FitTarget::linear, 25, 0.9, kPeriod,
                            Eigen::VectorXd::Zero(family == BasisFamily::sncn ? 51 : 26));
    std::vector<double> a(shape.columns()), b(shape.columns()), da(shape.columns()), db(shape.columns());
    for (double t : {0.0, 123.4, 2000.0}) {
      shape.basis_row(t, a.data(), da.data());
      shape.basis_row(t + kPeriod, b.data(), db.data());
      for (int c = 0; c < shape.columns(); ++c) {
        EXPECT_NEAR(a[c], b[c], 1e-12) << to_string(family) << " column " << c;
        EXPECT_NEAR(da[c], db[c], 1e-12 * 25 * 4 * shape.quarter_period() / kPeriod);
      }
    }
  }
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const auto s = sample_orbit(o, DensityProfile::embedded());
  const auto paper = fit_basis(s.time, s.density, o.period(),
                               fixed(BasisFamily::sn, ArgumentScaling::paper, FitTarget::linear, 10, 0.19404));
  EXPECT_GT(paper.periodicity_defect, 1e-14);
  const auto periodic = fit_basis(s.time, s.density, o.period(),
                                  fixed(BasisFamily::sncn, ArgumentScaling::periodic, FitTarget::log, 10, 0.19404));
  EXPECT_LT(periodic.periodicity_defect, 1e-12 * s.density.maxCoeff());
}

// Analytic first and second derivatives against central differences of the series.
TEST(BasisFit, DerivativesMatchFiniteDifferences) {
  for (auto family : {BasisFamily::sn, BasisFamily::cn, BasisFamily::dn, BasisFamily::sncn,
                      BasisFamily::fourier}) {
    for (auto target : {FitTarget::linear, FitTarget::log}) {
      const int cols = 1 + ((family == BasisFamily::sncn || family == BasisFamily::fourier) ? 2 : 1) * 5;
      Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(cols, 0.3, -0.2);
      const BasisSeries s(family, ArgumentScaling::periodic, target, 5, 0.7, 100.0, a);
      for (double t : {0.37, 13.0, 77.7}) {
        const double h = 1e-3;
        double f, f1, f2;
        s.evaluate(t, f, f1, f2);
        const double d1 = (s.value(t + h) - s.value(t - h)) / (2 * h);
        const double d2 = (s.derivatives(Eigen::ArrayXd::Constant(1, t + h))[0] -
                           s.derivatives(Eigen::ArrayXd::Constant(1, t - h))[0]) / (2 * h);
        // h^2 |f'''| / 6 with |f'''| <~ (H 4 K / T)^3 |a| ~ 1e-1: error < 1e-7.
        EXPECT_NEAR(d1, f1, 1e-7 * (1 + std::abs(f1))) << to_string(family);
        EXPECT_NEAR(d2, f2, 1e-6 * (1 + std::abs(f2))) << to_string(family);
      }
    }
  }
}

// The paper's sn-only basis cannot represent the even rho(t): max relative error > 1.
TEST(BasisFit, SnOnlyCannotRepresentDensity) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const auto s = sample_orbit(o, DensityProfile::embedded());
  for (int H : {5, 10, 20}) {
    const auto fit = fit_basis(s.time, s.density, o.period(),
                               fixed(BasisFamily::sn, ArgumentScaling::paper, FitTarget::linear, H, 0.19404));
    EXPECT_GT(fit.samples.max_rel, 1.0) << H;
  }
  // The default (sncn, periodic, log, H = 20, m searched) is accurate at held-out points.
  const FitSource source(o, DensityProfile::embedded());
  EXPECT_LT(source.density().held_out.max_rel, 1e-4);
  EXPECT_LT(source.speed().held_out.max_rel, 1e-12);
  EXPECT_LT(source.equation_of_centre().held_out.max_abs, 1e-12);
}

TEST(BasisFit, MSearchFindsAtLeastAsGoodAsTheGrid) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const auto s = sample_orbit(o, DensityProfile::embedded());
  BasisOptions opt;  // default: sncn, periodic, log, H = 20, search
  const auto best = fit_basis(s.time, s.density, o.period(), opt);
  for (double m : {0.0, 0.1, 0.19404, 0.5, 0.9}) {
    opt.search_m = false;
    opt.m = m;
    EXPECT_LE(best.samples.sum_squares, fit_basis(s.time, s.density, o.period(), opt).samples.sum_squares * (1 + 1e-12));
  }
}

// Cross-layer golden: the same fixed fit asserted by pytest to the same tolerance, to the
// engine's regression values and to the independent *_reference values
// (tools/make_golden_values.py: numpy's least squares on the formulas' samples).
TEST(BasisFit, GoldenFourierFit) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const auto s = sample_orbit(o, DensityProfile::embedded());
  const auto fit = fit_basis(s.time, s.density, o.period(),
                             fixed(BasisFamily::fourier, ArgumentScaling::periodic, FitTarget::log, 10, 0));
  const auto& g = golden("fit_fourier10_log_a0");
  EXPECT_NEAR(fit.series.coefficients()[0], g.value, g.tolerance);
  const auto& sr = golden("fit_fourier10_log_sum_squares");
  EXPECT_NEAR(fit.samples.sum_squares, sr.value, sr.tolerance);
  const auto& ra = golden("fit_fourier10_log_a0_reference");
  EXPECT_NEAR(fit.series.coefficients()[0], ra.value, ra.tolerance);
  const auto& rs = golden("fit_fourier10_log_sum_squares_reference");
  EXPECT_NEAR(fit.samples.sum_squares, rs.value, rs.tolerance);
}

TEST(BasisFit, BadInput) {
  const Eigen::ArrayXd t = uniform_times(50), y = Eigen::ArrayXd::Constant(50, 1.0);
  auto expect = [](auto f, const std::string& fragment) {
    try {
      f();
      ADD_FAILURE() << "expected " << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect([&] { fit_basis(t, y, kPeriod, fixed(BasisFamily::sn, ArgumentScaling::periodic, FitTarget::linear, 3, 1.0)); },
         "m = k^2 must be in [0, 1), got 1");
  expect([&] { fit_basis(t, y, kPeriod, fixed(BasisFamily::sn, ArgumentScaling::periodic, FitTarget::linear, 0, 0.5)); },
         "H must be >= 1, got 0");
  expect([&] { fit_basis(t, y, kPeriod, fixed(BasisFamily::sncn, ArgumentScaling::periodic, FitTarget::linear, 30, 0.5)); },
         "61 unknowns (sncn, H = 30) but only 50 samples");
  Eigen::ArrayXd bad = y;
  bad[7] = NAN;
  expect([&] { fit_basis(t, bad, kPeriod, {}); }, "sample 7 is not finite (nan)");
  bad[7] = -1;
  expect([&] { fit_basis(t, bad, kPeriod, {}); }, "a log target needs data > 0, sample 7 is -1");
  expect([&] { fit_basis(t, y, -1.0, {}); }, "period T [s] must be > 0, got -1");
  expect([&] { fit_basis(t, y, kPeriod, fixed(BasisFamily::dn, ArgumentScaling::periodic, FitTarget::linear, 3, 0.0)); },
         "rank-deficient: rank 1 of 4 columns");
}

TEST(PeriodicSpline, ExactAtNodesPeriodicAndConvergent) {
  // y = exp(sin(2 pi t / T)): smooth and periodic; error of a cubic spline ~ h^4.
  const double T = 10.0;
  auto f = [&](double t) { return std::exp(std::sin(2 * dipte::pi * t / T)); };
  double previous_error = 0;
  for (int n : {40, 80}) {
    const Eigen::ArrayXd t = uniform_times(n, T);
    const Eigen::ArrayXd y = t.unaryExpr(f);
    const PeriodicSpline s(t, y, T, FitTarget::linear);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(s.value(t[i]), y[i], 1e-14);
    EXPECT_NEAR(s.value(0.3), s.value(0.3 + 3 * T), 1e-13);
    double error = 0;
    for (int i = 0; i < 1000; ++i) error = std::max(error, std::abs(s.value(i * T / 1000 + 0.001) - f(i * T / 1000 + 0.001)));
    if (previous_error > 0) EXPECT_NEAR(previous_error / error, 16.0, 3.0);  // fourth order
    previous_error = error;
  }
  const Eigen::ArrayXd t = uniform_times(5, T);
  EXPECT_THROW(PeriodicSpline(t, t, 0.5 * T), InputError);  // nodes span more than T
}
