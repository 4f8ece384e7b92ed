#include <gtest/gtest.h>

#include <string>

#include "dipte/aero/panel_aero.hpp"
#include "dipte/describe.hpp"
#include "dipte/integrator.hpp"
#include "dipte/mission.hpp"
#include "dipte/orbit.hpp"
#include "dipte/periodic_spline.hpp"
#include "dipte/pitch.hpp"

// The one-line descriptions C++ users share with Python's repr() (docs/contributing.md,
// "Signatures and reprs"): fixed inputs give the exact text, numbers as format_value shows them.

TEST(Describe, SmallStructsExactly) {
  dipte::IntegratorStats stats;
  stats.steps = 12;
  stats.rhs_evaluations = 30;
  EXPECT_EQ(dipte::describe(stats),
            "IntegratorStats(12 steps, 30 rhs evaluations, 0 error test failures, 0 nonlinear iterations, "
            "0 convergence failures)");
  dipte::aero::Trim trim;
  trim.alpha = 0.25;
  trim.moment_slope = -1.5;
  trim.pitch_damping = -8;
  trim.stable = true;
  EXPECT_EQ(dipte::aero::describe(trim), "Trim(alpha 0.25 rad, C_ma = -1.5 1/rad, C_mq = -8, stable)");
  EXPECT_EQ(dipte::with_unit(0.042, "kg m^2"), "0.042 kg m^2");
  EXPECT_EQ(dipte::with_unit(3, "-"), "3");
}

TEST(Describe, ArraysBySizeNotContents) {
  dipte::PitchHistory h;
  h.time = Eigen::ArrayXd::LinSpaced(401, 0, 100);
  h.alpha = Eigen::ArrayXd::Zero(401);
  h.alpha[7] = -0.5;  // max |alpha| is the magnitude of the most negative value
  h.alpha_rate = Eigen::ArrayXd::Zero(401);
  h.stats.steps = 9;
  EXPECT_EQ(dipte::describe(h), "PitchHistory(401 points, t 0 to 100 s, max |alpha| 0.5 rad, 9 steps)");
  const dipte::PeriodicSpline spline(Eigen::ArrayXd::LinSpaced(8, 0, 7), Eigen::ArrayXd::Ones(8), 8.0);
  EXPECT_EQ(dipte::describe(spline), "PeriodicSpline(8 nodes, T = 8 s, log)");
  EXPECT_EQ(dipte::describe(dipte::PitchHistory{}), "PitchHistory(0 points, no times, max |alpha| nan rad, 0 steps)");
}

TEST(Describe, MissionElementsInKmAndDegrees) {
  dipte::MissionElements e;
  e.semi_major_axis = 6.8e6;
  e.eccentricity = 0.03;
  e.inclination = 0.5 * 3.14159265358979323846;
  EXPECT_EQ(dipte::describe(e),
            "MissionElements(a = 6800 km, e = 0.03, i = 90 deg, omega_p = 0 deg, Omega = 0 deg, t = 0 s)");
}
