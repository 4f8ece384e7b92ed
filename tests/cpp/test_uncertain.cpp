// Uncertain inputs (docs/uq.md): distributions checked against the parameters' valid ranges,
// and the configuration's [uq] section, with messages that name the key and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/solar.hpp"
#include "dipte/uncertain.hpp"

using namespace dipte;

namespace {

std::string message_of(const Distribution& d) {
  try {
    check_distribution(d, "test");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

Distribution uniform(const std::string& name, double low, double high) {
  Distribution d{name, DistributionKind::uniform};
  d.low = low, d.high = high;
  return d;
}

}  // namespace

TEST(Uncertain, SupportMustLieInsideTheValidRange) {
  EXPECT_EQ(message_of(uniform("cma", -3, -1)), "(no error)");
  EXPECT_EQ(message_of(uniform("f107", 70, 250)), "(no error)");  // the closed ends of [70, 250]
  EXPECT_NE(message_of(uniform("inertia", 0, 0.05)).find("leaves the valid range of inertia (J [kg m^2], > 0) at 0"),
            std::string::npos);
  EXPECT_NE(message_of(uniform("f107", 70, 251)).find("at 251"), std::string::npos);
  Distribution normal{"sigma", DistributionKind::normal};
  normal.mean = 0, normal.std_dev = 0.1;
  EXPECT_NE(message_of(normal).find("use truncated_normal"), std::string::npos);
  normal.name = "cma";
  EXPECT_EQ(message_of(normal), "(no error)");
  Distribution lognormal{"density_scale", DistributionKind::lognormal};
  lognormal.median = 1, lognormal.log_std = 0.5;
  EXPECT_EQ(message_of(lognormal), "(no error)");
  lognormal.name = "perigee_km";  // >= 0: every x > 0 is valid
  EXPECT_EQ(message_of(lognormal), "(no error)");
  lognormal.name = "f107";
  EXPECT_NE(message_of(lognormal).find("lognormal distribution takes every value > 0"), std::string::npos);
  Distribution t{"inertia", DistributionKind::truncated_normal};
  t.mean = 0.042, t.std_dev = 0.01, t.low = 0.02, t.high = 0.06;
  EXPECT_EQ(message_of(t), "(no error)");
  t.std_dev = 0;
  EXPECT_NE(message_of(t).find("std = 0 must be > 0"), std::string::npos);
}

TEST(Uncertain, FieldsMustBeThoseOfTheKind) {
  Distribution d = uniform("cma", -3, -1);
  d.mean = 0;
  EXPECT_NE(message_of(d).find("takes no mean (a uniform distribution takes low, high)"), std::string::npos);
  d = uniform("cma", -3, NAN);
  EXPECT_NE(message_of(d).find("needs high"), std::string::npos);
  EXPECT_NE(message_of(uniform("cma", -1, -3)).find("low = -1 must be below high = -3"), std::string::npos);
  EXPECT_THROW(parse_distribution_kind("gaussian"), InputError);
  EXPECT_THROW(check_distributions({uniform("cma", -3, -1), uniform("cma", -2, -1)}, "test"), InputError);
  EXPECT_THROW(check_distributions({}, "test"), InputError);
  EXPECT_THROW(uncertain_parameter("J"), InputError);
  EXPECT_EQ(uncertain_parameter("a", "mathieu").name, "a");
  EXPECT_THROW(uncertain_parameter("cma", "mathieu"), InputError);
}

TEST(Uncertain, SamplingOptions) {
  UqOptions o;
  EXPECT_NO_THROW(check_uq_options(o, "test"));  // 4096 = 16 x 256
  o.samples = 4000;
  EXPECT_THROW(check_uq_options(o, "test"), InputError);
  o.method = SamplingMethod::monte_carlo;  // any count for plain Monte Carlo
  EXPECT_NO_THROW(check_uq_options(o, "test"));
  o.confidence = 1;
  EXPECT_THROW(check_uq_options(o, "test"), InputError);
}

TEST(Config, UqSectionParsesRoundTripsAndNamesLines) {
  const std::string text =
      "[uq]\nmethod = \"mc\"\nsamples = 1000\nseed = 9\n"
      "[[uq.inputs]]\nname = \"f107\"\ndistribution = \"uniform\"\nlow = 70\nhigh = 250\n"
      "[[uq.inputs]]\nname = \"inertia\"\ndistribution = \"truncated_normal\"\nmean = 0.042\nstd = 0.004\nlow = 0.03\nhigh = 0.055\n";
  const Config c = parse_config(text, "uq.toml");
  ASSERT_EQ(c.uq_inputs.size(), 2u);
  EXPECT_EQ(c.uq_inputs[1].std_dev, 0.004);
  const UqOptions o = uq_options(c);
  EXPECT_EQ(o.method, SamplingMethod::monte_carlo);
  EXPECT_EQ(o.samples, 1000);
  EXPECT_EQ(o.seed, 9u);
  const Config back = parse_config(to_toml(c), "again");
  ASSERT_EQ(back.uq_inputs.size(), 2u);
  EXPECT_EQ(back.uq_inputs[1].high, 0.055);
  EXPECT_TRUE(std::isnan(back.uq_inputs[0].mean));
  try {
    parse_config("[[uq.inputs]]\nname = \"cma\"\ndistribution = \"uniform\"\nlow = -1\nhigh = -3\n", "bad.toml");
    ADD_FAILURE() << "accepted low > high";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml, line 1: uq.inputs: uniform distribution of 'cma': low = -1"),
              std::string::npos)
        << e.what();
  }
  Config over;
  apply_override(over, "uq.inputs=[{name=\"cma\", distribution=\"normal\", mean=-1.6, std=0.2}]");
  ASSERT_EQ(over.uq_inputs.size(), 1u);
  EXPECT_EQ(over.uq_inputs[0].kind, DistributionKind::normal);
  EXPECT_THROW(apply_override(over, "uq.seed=-1"), InputError);
}

// roll_yaw_points sets each row's parameters as a spec's and gives roll_yaw_floquet's class at
// it (a regression: the same entry point), -1 nowhere here; f107 replaces the profile; a row
// of the wrong width or an invalid value is refused naming it.
TEST(Uncertain, RollYawPointsAreTheEntryPointsClasses) {
  const ModelSpec spec;
  const double J = spec.vehicle.inertia;
  const std::vector<std::string> names = {"inertia_zz", "f107"};
  const std::vector<double> values = {0.85 * J, 150, 0.875 * J, 70, J, 250};
  const RollYawPoints r = roll_yaw_points(spec, names, values);
  ASSERT_EQ(r.classes.size(), 3u);
  EXPECT_EQ(r.reference, RollYawReference::periodic_motion);
  for (std::size_t p = 0; p < 3; ++p) {
    ModelSpec s = spec;
    s.vehicle.inertia_zz = values[2 * p];
    s.profile = solar_profile(values[2 * p + 1], s.profile.interpolation());
    const RollYawResult direct = roll_yaw_floquet(make_pitch_model(s));
    EXPECT_EQ(r.classes[p], static_cast<int>(direct.spectrum.classification)) << p;
    EXPECT_EQ(r.spectral_radius[p], direct.spectrum.spectral_radius) << p;
  }
  EXPECT_THROW(roll_yaw_points(spec, names, {1.0, 2.0, 3.0}), InputError);
  try {
    roll_yaw_points(spec, {"inertia_zz"}, {-1.0});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("roll-yaw point 0"), std::string::npos) << e.what();
  }
}
