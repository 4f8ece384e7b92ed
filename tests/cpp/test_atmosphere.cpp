#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dipte/atmosphere.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"
#include "golden.hpp"

using dipte::DensityProfile;
using dipte::Interpolation;

namespace {

// Expects an InputError whose message contains `fragment`.
template <class F>
void expect_input_error(F&& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing '" << fragment << "'";
  } catch (const dipte::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Atmosphere, EmbeddedMeanProfileMatchesNrlmsise00) {
  const DensityProfile p = DensityProfile::embedded();
  EXPECT_EQ(p.altitudes().size(), 451u);
  EXPECT_DOUBLE_EQ(p.min_altitude(), 100e3);
  EXPECT_DOUBLE_EQ(p.max_altitude(), 1000e3);
  for (const char* key : {"rho_mean_200km", "rho_mean_400km", "rho_mean_700km", "rho_mean_1000km"}) {
    const std::string k(key);
    const double h = std::stod(k.substr(9, k.size() - 11)) * 1e3;
    EXPECT_NEAR(p.density(h), golden(k).value, golden(k).tolerance) << key;
  }
  EXPECT_NE(p.provenance().at(1).find("NRLMSISE-00"), std::string::npos);
  EXPECT_EQ(p.source(), "embedded:mean");
}

TEST(Atmosphere, EmbeddedLowAndHighBracketTheMean) {
  const auto low = DensityProfile::embedded("low"), mean = DensityProfile::embedded("mean"),
             high = DensityProfile::embedded("high");
  for (double h : {200e3, 450e3, 700e3}) {
    EXPECT_LT(low.density(h), mean.density(h));
    EXPECT_LT(mean.density(h), high.density(h));
  }
  expect_input_error([] { DensityProfile::embedded("medium"); }, "available: mean, low, high");
}

TEST(Atmosphere, InterpolantPassesThroughNodes) {
  for (auto interp : {Interpolation::pchip, Interpolation::linear}) {
    const auto p = DensityProfile::embedded("mean", interp);
    for (std::size_t i = 0; i < p.altitudes().size(); ++i) {
      EXPECT_NEAR(p.density(p.altitudes()[i]) / p.densities()[i], 1.0, 1e-14);
    }
  }
}

// The pchip interpolant is C1: slopes from either side of a node agree, and the analytic
// derivative matches a central difference (h = 1 m; truncation ~ h^2 / (6 H^2) ~ 1e-9
// for scale heights H >= 10 km). Points between nodes: f'' jumps at a node (C1, not C2),
// which a central difference across the node would see as an O(h) error.
TEST(Atmosphere, PchipIsC1AndDerivativeMatchesFiniteDifference) {
  const auto p = DensityProfile::embedded();
  for (double h : {151e3, 201e3, 333.3e3, 701e3, 999e3}) {
    const double step = 1.0;
    const double fd = (p.density(h + step) - p.density(h - step)) / (2 * step);
    EXPECT_NEAR(fd / p.density_derivative(h), 1.0, 1e-7) << h;
  }
  // Left and right one-sided derivatives at an interior node.
  const double node = 400e3, eps = 1e-3;
  const double left = p.density_derivative(node - eps), right = p.density_derivative(node + eps);
  EXPECT_NEAR(left / right, 1.0, 1e-6);
}

TEST(Atmosphere, LinearInLogIsExponentialBetweenNodes) {
  const DensityProfile p({100e3, 200e3}, {1e-6, 1e-10}, Interpolation::linear);
  EXPECT_NEAR(p.density(150e3) / 1e-8, 1.0, 1e-13);
  EXPECT_NEAR(p.density_derivative(150e3) / (1e-8 * std::log(1e-4) / 100e3), 1.0, 1e-13);
}

TEST(Atmosphere, PchipPreservesMonotonicity) {
  const DensityProfile p({0, 1e3, 2e3, 3e3, 4e3}, {1, 0.9, 0.1, 0.09, 0.089});
  double previous = p.density(0);
  for (int i = 1; i <= 4000; ++i) {
    const double r = p.density(i);
    EXPECT_LE(r, previous * (1 + 1e-15)) << i;
    previous = r;
  }
}

TEST(Atmosphere, FileFormatCommentsHeaderCommas) {
  const auto p = DensityProfile::from_text(
      "# model: test\n# second line\nalt,rho\n100, 1e-6\n\n200 ,1e-8\n300\t1e-10\n", "mem");
  EXPECT_EQ(p.altitudes().size(), 3u);
  EXPECT_DOUBLE_EQ(p.altitudes()[1], 200e3);
  ASSERT_EQ(p.provenance().size(), 2u);
  EXPECT_EQ(p.provenance()[0], "model: test");
}

TEST(Atmosphere, BadFilesNameFileLineAndValue) {
  expect_input_error([] { DensityProfile::from_file("/nonexistent/rho.txt"); },
                     "cannot open density profile '/nonexistent/rho.txt'");
  expect_input_error([] { DensityProfile::from_text("", "f.txt"); }, "f.txt: no data rows");
  expect_input_error([] { DensityProfile::from_text("# only\n", "f.txt"); }, "no data rows");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n", "f.txt"); },
                     "at least 2 rows, got 1");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n200 abc\n", "f.txt"); },
                     "f.txt, line 2: density 'abc' is not a number");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n2x0 1e-7\n", "f.txt"); },
                     "line 2: altitude '2x0' is not a number");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n200 nan\n", "f.txt"); },
                     "line 2: density must be finite and > 0 kg/m^3, got nan");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n200 inf\n", "f.txt"); },
                     "got inf");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\ninf 1e-7\n", "f.txt"); },
                     "altitude must be finite, got inf");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n200 0\n", "f.txt"); },
                     "line 2: density must be finite and > 0 kg/m^3, got 0");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n200 -1e-9\n", "f.txt"); },
                     "got -1e-09");
  expect_input_error([] { DensityProfile::from_text("# c\n100 1e-6\n90 1e-7\n", "f.txt"); },
                     "line 3: altitudes must be strictly increasing, got 90 km after 100 km");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n100 1e-7\n", "f.txt"); },
                     "got 100 km after 100 km");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 3\n200 1e-7\n", "f.txt"); },
                     "line 1: expected 2 columns");
  expect_input_error([] { DensityProfile({1, 2}, {1, -1}); }, "arrays, row 1: density");
  expect_input_error([] { DensityProfile({1, 2, 3}, {1, 1}); }, "3 altitudes but 2 densities");
}

TEST(Atmosphere, NoExtrapolation) {
  const auto p = DensityProfile::embedded();
  expect_input_error([&] { p.density(99.999e3); },
                     "altitude 99.999 km is outside the density table 100-1000 km");
  expect_input_error([&] { p.density_derivative(1000.5e3); }, "outside the density table");
  expect_input_error([&] { p.density(NAN); }, "altitude nan km");
}

TEST(Atmosphere, OrbitPerigeeBelowTableIsRejected) {
  const DensityProfile p({150e3, 1000e3}, {1e-9, 1e-15});
  const auto o = dipte::Orbit::from_altitudes_km(700, 120);
  expect_input_error(
      [&] { p.require_covers(o.perigee_altitude(), o.apogee_altitude(), "the orbit 700 km x 120 km"); },
      "the orbit 700 km x 120 km spans altitudes 120-700 km, outside the density table 150-1000 km");
}
