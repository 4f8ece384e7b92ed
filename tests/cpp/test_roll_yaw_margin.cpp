// Roll-yaw margins (docs/model.md, "Roll-yaw margins") against closed forms and against a
// bisection written here on the classes computed point by point: the circular orbit without
// aerodynamics, whose constant coefficients give the DeBra-Delp region (k_R k_Y > 0 and
// 1 + 3 k_R + k_R k_Y > 4 sqrt(k_R k_Y)); the knife edge of a neutral design (I_zz = I_yy);
// and the default eccentric vehicle in C_nbeta about its periodic motion; with bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "dipte/errors.hpp"
#include "dipte/margin.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/parameters.hpp"
#include "dipte/roll_yaw.hpp"

using namespace dipte;

namespace {

// A circular 400 km orbit in still air with every aerodynamic coefficient zero: only the
// gravity gradient, I_yy = 1 kg m^2.
ModelSpec circular(double ixx, double izz) {
  ModelSpec s;
  s.apogee_km = s.perigee_km = 400;
  s.co_rotating = false;
  s.coefficients = AeroCoefficients{0, 0, 0};
  s.vehicle.inertia = 1, s.vehicle.inertia_xx = ixx, s.vehicle.inertia_zz = izz;
  return s;
}

// DeBra-Delp's stability of the circular orbit's roll-yaw (the SPEC's closed form): > 0 stable.
double debra_delp(double ixx, double iyy, double izz) {
  const double kR = (iyy - izz) / ixx, kY = (iyy - ixx) / izz;
  if (!(kR * kY > 0)) return -1;
  return 1 + 3 * kR + kR * kY - 4 * std::sqrt(kR * kY);
}

// The root of a sign change of f between lo and hi by plain bisection (f(lo) > 0 >= f(hi) or the reverse).
double bisect(const std::function<bool(double)>& positive, double lo, double hi, double tol) {
  const bool at_lo = positive(lo);
  EXPECT_NE(at_lo, positive(hi));
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    (positive(mid) == at_lo ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

RollYawOptions about_zero() {
  RollYawOptions o;
  o.reference = RollYawReference::alpha_zero;
  return o;
}

}  // namespace

// I_yy the least inertia (k_R, k_Y < 0): the small DeBra-Delp region near k_R = 0-, k_Y = -1.
// From I_zz = 1.05 (I_xx = 2: k_R = -0.025, k_Y = -0.95, stable) upwards the roll and yaw pairs
// meet and leave the unit circle where the closed form's discriminant vanishes; below, the
// rigid-body limit I_zz >= I_xx - I_yy = 1 ends the search.
TEST(RollYawMargin, CircularOrbitBoundaryIsDeBraDelps) {
  const double ixx = 2, izz = 1.05;
  ASSERT_GT(debra_delp(ixx, 1, izz), 0);
  const double exact = bisect([&](double z) { return debra_delp(ixx, 1, z) > 0; }, izz, izz + 0.3, 1e-14);
  RollYawMarginOptions mo;
  mo.xtol = 1e-9;
  const RollYawMargin m = roll_yaw_margin(circular(ixx, izz), "inertia_zz", 0.3, std::nullopt, about_zero(), mo);
  EXPECT_EQ(m.design_class, RollYawClass::stable);
  EXPECT_EQ(m.reference, RollYawReference::alpha_zero);
  ASSERT_TRUE(m.above.has_value());
  // The class flips within the invariants' tolerance tau ~ 1e-8 of the collision, where the
  // discriminant is linear in I_zz: 1e-6 of the value holds it with room.
  EXPECT_NEAR(*m.above, exact, 1e-6) << "closed form " << exact;
  EXPECT_EQ(m.class_above, RollYawClass::unstable);
  EXPECT_FALSE(m.below.has_value());
  EXPECT_NEAR(m.searched_below, 1.0, 1e-6);  // the rigid-body limit I_zz = I_xx - I_yy
  EXPECT_FALSE(m.guaranteed);
  EXPECT_GT(m.evaluations, 16u);
}

// A neutral design is a knife edge: I_zz = I_yy (k_R = 0, roll without a restoring torque) turns
// unstable at once above (k_R < 0 < k_Y), and stays stable below (the Lagrange region k_Y > k_R > 0).
TEST(RollYawMargin, NeutralDesignIsAKnifeEdge) {
  const double ixx = 0.2, izz = 1.0;
  RollYawMarginOptions mo;
  mo.xtol = 1e-6;
  const RollYawMargin m = roll_yaw_margin(circular(ixx, izz), "inertia_zz", 0.3, std::nullopt, about_zero(), mo);
  EXPECT_EQ(m.design_class, RollYawClass::neutral);
  ASSERT_TRUE(m.above.has_value());
  EXPECT_GE(*m.above, izz);
  EXPECT_LE(*m.above - izz, 2e-6);
  ASSERT_TRUE(m.distance().has_value());
  EXPECT_LE(*m.distance(), 2e-6);
  // Below: the closed form is stable down to the rigid-body limit I_zz = I_yy - I_xx = 0.8.
  for (double z = 0.81; z < 1; z += 0.01) EXPECT_GT(debra_delp(ixx, 1, z), 0) << z;
  EXPECT_FALSE(m.below.has_value());
}

// The default vehicle (eccentric orbit, co-rotating air, about its forced periodic motion): the
// boundary nearest C_nbeta = 0 above, by a bisection written here on the classes roll_yaw_floquet
// gives point by point (a regression of the search against the classes: no closed form here).
TEST(RollYawMargin, DefaultCnbetaBoundaryByBisectionOnThePointClasses) {
  const ModelSpec spec;
  auto unstable = [&](double cnbeta) {
    ModelSpec s = spec;
    s.coefficients.cnbeta = cnbeta;
    return roll_yaw_floquet(make_pitch_model(s)).spectrum.classification == RollYawClass::unstable;
  };
  RollYawMarginOptions mo;
  mo.xtol = 1e-6;
  const RollYawMargin m = roll_yaw_margin(spec, "cnbeta", 1.0, std::nullopt, RollYawOptions{}, mo);
  EXPECT_EQ(m.design_class, RollYawClass::neutral);
  EXPECT_EQ(m.reference, RollYawReference::periodic_motion);
  EXPECT_TRUE(m.about_note.empty());
  // The first unstable value above on a grid of 20 steps, then bisection to 1e-7.
  double lo = 0, hi = 0;
  bool found = false;
  for (int k = 1; k <= 20 && !found; ++k) {
    hi = k * 0.05;
    if (unstable(hi)) found = true; else lo = hi;
  }
  if (!found) {
    EXPECT_FALSE(m.above.has_value());
    return;
  }
  const double root = bisect([&](double c) { return !unstable(c); }, lo, hi, 1e-7);
  ASSERT_TRUE(m.above.has_value());
  EXPECT_NEAR(*m.above, root, 2e-6);
}

TEST(RollYawMargin, BadInputNamesTheValue) {
  const ModelSpec spec;
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message([&] { roll_yaw_margin(spec, "cnbeta", 0.0); }).find("span"), std::string::npos);
  EXPECT_NE(message([&] { roll_yaw_margin(spec, "cnbeeta", 1.0); }).find("cnbeta"), std::string::npos);
  RollYawMarginOptions bad;
  bad.min_samples = 0;
  EXPECT_NE(message([&] { roll_yaw_margin(spec, "cnbeta", 1.0, std::nullopt, {}, bad); }).find("min_samples"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(roll_yaw_margin_span("inertia_zz", spec), 0.3 * spec.vehicle.inertia_zz);
  EXPECT_DOUBLE_EQ(roll_yaw_margin_span("cnbeta", spec), 1.0);
  EXPECT_DOUBLE_EQ(roll_yaw_margin_span("cma", spec), default_margin_span("cma", spec));
}

// With a forcing other than kepler there is no periodic motion: the margin is about alpha = 0 and says so.
TEST(RollYawMargin, WithoutKeplerForcingAboutAlphaZero) {
  ModelSpec spec = circular(0.5, 0.7);
  spec.options.forcing = Forcing::none;
  RollYawMarginOptions mo;
  mo.xtol = 1e-4, mo.min_samples = 4;
  const RollYawMargin m = roll_yaw_margin(spec, "inertia_zz", 0.1, std::nullopt, RollYawOptions{}, mo);
  EXPECT_EQ(m.reference, RollYawReference::alpha_zero);
  EXPECT_NE(m.about_note.find("forcing"), std::string::npos);
}
