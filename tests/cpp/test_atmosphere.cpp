#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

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
  // The fuzzer's find: a table up to 8.8e304 km was accepted and interpolated to NaN.
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n8.778e304 1e-7\n", "f.txt"); },
                     "f.txt, line 2: altitude must be within [0, 100000] km, got 8.778e+304 km");
  expect_input_error([] { DensityProfile::from_text("-1 1e-6\n100 1e-7\n", "f.txt"); },
                     "line 1: altitude must be within [0, 100000] km, got -1 km");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n100.0000001 1e-7\n", "f.txt"); },
                     "line 2: altitudes must be at least 1 m apart");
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

// A hand-written four-column profile: the parser keeps density exactly as a two-column file of the
// same first two columns does, and reads temperature [K] and molar mass [kg/mol] at the nodes.
TEST(Atmosphere, FourColumnFileGivesTemperatureAndMolarMass) {
  const std::string four =
      "# hand-written\naltitude_km density_kg_m3 temperature_K molar_mass_kg_mol\n"
      "200 2.5e-10 800 0.022\n300, 2.0e-11, 900, 0.019\n400 3.0e-12 950 0.017\n500 5.0e-13 1000 0.016\n";
  const std::string two = "altitude_km density_kg_m3\n200 2.5e-10\n300 2.0e-11\n400 3.0e-12\n500 5.0e-13\n";
  for (auto interp : {Interpolation::pchip, Interpolation::linear}) {
    const auto p = DensityProfile::from_text(four, "four.txt", interp);
    const auto q = DensityProfile::from_text(two, "two.txt", interp);
    ASSERT_TRUE(p.has_temperature() && p.has_molar_mass());
    EXPECT_FALSE(q.has_temperature() || q.has_molar_mass());
    EXPECT_EQ(p.densities(), q.densities());
    for (double h : {200e3, 250e3, 333e3, 499e3}) EXPECT_EQ(p.density(h), q.density(h)) << h;
    EXPECT_EQ(p.temperatures(), (std::vector<double>{800, 900, 950, 1000}));
    EXPECT_EQ(p.molar_masses(), (std::vector<double>{0.022, 0.019, 0.017, 0.016}));
    // Through the nodes exactly (Hermite basis at s = 0 and 1: 1 and 0, exact in floating point).
    EXPECT_EQ(p.temperature(300e3), 900);
    EXPECT_EQ(p.molar_mass(400e3), 0.017);
    // Between nodes: monotone data stays between its neighbours (PCHIP) or is the chord (linear).
    for (double h = 200e3; h <= 500e3; h += 7e3) {
      const double t = p.temperature(h), m = p.molar_mass(h);
      EXPECT_GE(t, 800);
      EXPECT_LE(t, 1000);
      EXPECT_GE(m, 0.016);
      EXPECT_LE(m, 0.022);
    }
  }
  // Linear: the chord, 850 K halfway between 800 and 900 K (one rounding).
  const auto lin = DensityProfile::from_text(four, "four.txt", Interpolation::linear);
  EXPECT_NEAR(lin.temperature(250e3), 850, 1e-12);
  EXPECT_NEAR(lin.molar_mass(450e3), 0.0165, 1e-16);
  // From arrays the same.
  const DensityProfile a({200e3, 300e3}, {2.5e-10, 2e-11}, {800, 900}, std::vector<double>{}, Interpolation::linear);
  EXPECT_TRUE(a.has_temperature());
  EXPECT_FALSE(a.has_molar_mass());
  EXPECT_NEAR(a.temperature(225e3), 825, 1e-12);
}

TEST(Atmosphere, MissingOrBadFlowColumnsAreRefused) {
  const auto two = DensityProfile::from_text("100 1e-6\n200 1e-8\n", "two.txt");
  expect_input_error([&] { two.temperature(150e3); }, "'two.txt' has no temperature column");
  expect_input_error([&] { two.molar_mass(150e3); }, "'two.txt' has no molar mass column");
  const auto four = DensityProfile::from_text("100 1e-6 200 0.028\n200 1e-8 700 0.02\n", "f.txt");
  expect_input_error([&] { four.temperature(250e3); }, "outside the density table");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 0.028\n200 1e-8\n", "f.txt"); },
                     "f.txt, line 2: expected 4 columns as on line 1");
  expect_input_error([] { DensityProfile::from_text("100 1e-6\n200 1e-8 700 0.02\n", "f.txt"); },
                     "f.txt, line 2: expected 2 columns as on line 1");
  expect_input_error([] { DensityProfile::from_text("a b c d\n100 1e-6\n", "f.txt"); },
                     "f.txt, line 2: expected 4 columns as on line 1");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 0.028 1\n200 1e-8 700 0.02 1\n", "f.txt"); },
                     "f.txt, line 1: expected 2 columns (altitude [km], density [kg/m^3]) or 4");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 0.028\n200 1e-8 0 0.02\n", "f.txt"); },
                     "f.txt, line 2, column 3: temperature must be finite and within [1, 100000] K, got 0");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 -5 0.028\n200 1e-8 700 0.02\n", "f.txt"); },
                     "f.txt, line 1, column 3: temperature must be finite and within [1, 100000] K, got -5");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 0.028\n200 1e-8 nan 0.02\n", "f.txt"); },
                     "line 2, column 3: temperature must be finite and within [1, 100000] K, got nan");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 0.028\n200 1e-8 700 inf\n", "f.txt"); },
                     "line 2, column 4: molar mass must be finite and within [0.001, 1) kg/mol, got inf");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 0.028\n200 1e-8 700 -0.02\n", "f.txt"); },
                     "line 2, column 4: molar mass must be finite and within [0.001, 1) kg/mol, got -0.02");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 28\n200 1e-8 700 20\n", "f.txt"); },
                     "line 1, column 4: molar mass must be finite and within [0.001, 1) kg/mol, got 28 (the column is in kg/mol, not g/mol)");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 0.028\n200 1e-8 hot 0.02\n", "f.txt"); },
                     "line 2: temperature 'hot' is not a number");
  expect_input_error([] { DensityProfile::from_text("100 1e-6 200 0.028\n200 1e-8 700 x\n", "f.txt"); },
                     "line 2: molar mass 'x' is not a number");
  expect_input_error([] { DensityProfile({1, 2}, {1, 1}, {300}, {}); }, "2 altitudes but 1 temperatures");
  expect_input_error([] { DensityProfile({1, 2}, {1, 1}, std::vector<double>{}, {0.02, 0}); }, "arrays, row 1, column 4: molar mass");
}

// The embedded NRLMSISE-00 tables carry T and M: physically, T rises from about 190 K at 100 km
// to the exospheric temperature (roughly 700-1400 K for F10.7 = 70-250) and is flat above ~400 km;
// M falls from near air's 28.96 g/mol at 100 km through atomic oxygen's 16 towards helium's 4.
TEST(Atmosphere, EmbeddedProfilesCarryPhysicalTemperatureAndMolarMass) {
  double exosphere[3];
  int i = 0;
  for (const char* name : {"low", "mean", "high"}) {
    const auto p = DensityProfile::embedded(name);
    ASSERT_TRUE(p.has_temperature() && p.has_molar_mass()) << name;
    EXPECT_GT(p.temperature(100e3), 150);
    EXPECT_LT(p.temperature(100e3), 230);
    exosphere[i] = p.temperature(1000e3);
    EXPECT_GT(exosphere[i], 600) << name;
    EXPECT_LT(exosphere[i], 1600) << name;
    EXPECT_NEAR(p.temperature(600e3) / exosphere[i], 1, 0.01) << name;  // isothermal above ~400 km
    EXPECT_GT(p.molar_mass(100e3), 0.027);
    EXPECT_LT(p.molar_mass(100e3), 0.0295);
    for (std::size_t k = 1; k < p.molar_masses().size(); ++k) {
      EXPECT_GT(p.temperatures()[k], 150) << name << " " << k;
      EXPECT_LT(p.molar_masses()[k], p.molar_masses()[k - 1] * (1 + 1e-6)) << name << " " << k;  // lighter with height
      EXPECT_GT(p.molar_masses()[k], 0.001) << name << " " << k;  // no lighter than hydrogen
    }
    ++i;
  }
  EXPECT_LT(exosphere[0], exosphere[1]);  // hotter with solar activity
  EXPECT_LT(exosphere[1], exosphere[2]);
}
