// Chaotic nonlinear pitch motion (docs/model.md, "Chaotic motion"): the finite-time Lyapunov
// exponent against the closed form at the gravity-gradient saddle, its ln(t)/t decay on a
// regular libration, the predictability horizon of the default run at two tolerances, the
// ensemble and its five-number summary, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dipte/errors.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"

using namespace dipte;

namespace {

constexpr double deg = pi / 180;

IntegratorOptions tight() { return IntegratorOptions{Method::adams, 1e-12, 1e-15, 1000000}; }

// A circular orbit without aerodynamics: alpha'' = (3 sigma n^2 / 2) sin 2 alpha exactly.
PitchModel gravity_only(double sigma) {
  ModelSpec s;
  s.apogee_km = s.perigee_km = 400;
  s.coefficients = AeroCoefficients{0, 0, 0};
  s.vehicle.inertia_zz = 0.5 * (s.vehicle.inertia_xx + s.vehicle.inertia_zz) + 0.5 * sigma * s.vehicle.inertia;
  s.vehicle.inertia_xx = s.vehicle.inertia_zz - sigma * s.vehicle.inertia;
  return make_pitch_model(s);
}

}  // namespace

// At the saddle alpha = 0 of alpha'' = (k_g / 2) sin 2 alpha (sigma > 0) the motion stays put and
// the tangent from (1, 0) is (cosh w t, w sinh w t), w = sqrt(k_g) = sqrt(3 sigma) n: its norm
// sqrt(cosh^2 + (w / n)^2 sinh^2) in closed form, and the exponent tends to w T per orbit.
TEST(NonlinearChaos, LyapunovExponentAtTheSaddleIsSqrtK) {
  const double sigma = 0.841269841;
  const PitchModel m = gravity_only(sigma);
  const double n = m.source().orbit().mean_motion(), w = std::sqrt(3 * sigma) * n;
  const NonlinearLyapunov l = nonlinear_lyapunov(m, 0, 0, 6, std::nullopt, tight());
  ASSERT_EQ(l.log_growth.size(), 6);
  for (Eigen::Index j = 0; j < 6; ++j) {
    const double t = l.end_orbits[j] * m.period();
    const double c = std::cosh(w * t), s = std::sinh(w * t);
    const double exact = 0.5 * std::log(c * c + (w / n) * (w / n) * s * s);
    // Relative 1e-12 per step of a linear equation: the log of the growth to about 1e-10 absolute.
    EXPECT_NEAR(l.log_growth[j], exact, 1e-8) << j;
  }
  // cosh ~ sinh ~ e^(w t) / 2 (to e^(-2 w t) = e^(-120)): the exponent over 6 orbits is
  // w T + (ln(1 + (w / n)^2) / 2 - ln 2) / 6, within 0.2 % of w T here.
  std::printf("saddle: FTLE %.6f /orbit, sqrt(k) T = %.6f /orbit\n", l.exponent_per_orbit, w * m.period());
  EXPECT_NEAR(l.exponent_per_orbit, w * m.period() + (0.5 * std::log(1 + (w / n) * (w / n)) - std::log(2.0)) / 6, 1e-8);
  EXPECT_NEAR(l.exponent_per_second, l.exponent_per_orbit / m.period(), 1e-15);
  // Every orbit's steps counted (CVODE's own counters restart at each renormalisation).
  const NonlinearLyapunov one = nonlinear_lyapunov(m, 0, 0, 1, std::nullopt, tight());
  EXPECT_GT(l.stats.steps, 4 * one.stats.steps);
}

// A regular libration (about the radial attitude, amplitude 20 deg, a pendulum with shear:
// nearby librations drift apart in phase linearly in t) has |delta| growing at most linearly,
// so ln|delta(t)| <= ln(t / t_1) + c and the exponent decays like ln(t) / t to 0.
TEST(NonlinearChaos, RegularLibrationExponentDecaysLikeLogTOverT) {
  const PitchModel m = gravity_only(0.841269841);
  const NonlinearLyapunov l = nonlinear_lyapunov(m, pi / 2 + 20 * deg, 0, 40, std::nullopt, tight());
  double c = 0;  // the growth's constant, from the first 4 orbits
  for (Eigen::Index j = 0; j < 4; ++j) c = std::max(c, l.log_growth[j] - std::log(l.end_orbits[j]));
  for (Eigen::Index j = 4; j < l.log_growth.size(); ++j) {
    // 0.05: the phase of the libration at orbit ends moves the norm within its oscillation.
    EXPECT_LE(l.log_growth[j], std::log(l.end_orbits[j]) + c + 0.05) << j;
  }
  std::printf("regular: FTLE over 40 orbits %.4f /orbit, (ln 40 + %.3f) / 40 = %.4f\n", l.exponent_per_orbit, c,
              (std::log(40.0) + c) / 40);
  EXPECT_LE(l.exponent_per_orbit, (std::log(40.0) + c + 0.05) / 40);
  EXPECT_LT(l.exponent_per_orbit, 0.2);  // against the saddle's 10 per orbit
  const Predictability p = nonlinear_predictability(m, pi / 2 + 20 * deg, 0, 40, std::nullopt, 50, tight());
  EXPECT_FALSE(p.chaotic);
  EXPECT_GT(p.horizon_orbits, 40);
  EXPECT_TRUE(std::isinf(p.separation_orbits));
  EXPECT_LT(p.max_separation, 1e-6);
  const NonlinearAssessment a = assess_nonlinear(m, pi / 2 + 20 * deg, 0, 4, std::nullopt, 50, tight());
  EXPECT_FALSE(a.ensemble.has_value());  // regular: the single run's figures stand
}

// The default run (alpha0 = 2 deg at apogee, gravity gradient on) is chaotic: its exponent over
// 8 orbits, and with it the horizon ln(1 / 1e-10) / lambda, is the same at rtol 1e-10 and 1e-12
// to 10 %, while the runs at two tolerances separate within the run.
TEST(NonlinearChaos, DefaultRunHorizonIsReproducibleAcrossTolerances) {
  // The atmosphere at rest, the case measured in docs/model.md. (Co-rotating, the exponent over
  // these 8 orbits is 1.09 per orbit: a growth of e^8.7, short of the chaotic test's 1e3 x 8.)
  ModelSpec spec;
  spec.co_rotating = false;
  const PitchModel m = make_pitch_model(spec);
  const double orbits = 8;
  const Predictability coarse = nonlinear_predictability(m, 2 * deg, 0, orbits, std::nullopt, 100);
  const Predictability fine =
      nonlinear_predictability(m, 2 * deg, 0, orbits, std::nullopt, 100, IntegratorOptions{Method::adams, 1e-12, 1e-14});
  std::printf("default: FTLE %.4f / %.4f per orbit, horizon %.3f / %.3f orbits, separation %.3f / %.3f orbits\n",
              coarse.lyapunov.exponent_per_orbit, fine.lyapunov.exponent_per_orbit, coarse.horizon_orbits,
              fine.horizon_orbits, coarse.separation_orbits, fine.separation_orbits);
  EXPECT_TRUE(coarse.chaotic && fine.chaotic);
  EXPECT_NEAR(coarse.horizon_orbits, fine.horizon_orbits, 0.1 * fine.horizon_orbits);
  EXPECT_GT(coarse.lyapunov.exponent_per_orbit, 0.5);
}

// numpy.quantile's default (linear): position q (n - 1) between order statistics.
TEST(NonlinearChaos, DistributionIsTheFiveNumberSummary) {
  const FiveNumberSummary d = five_number_summary((Eigen::ArrayXd(4) << 4, 1, 3, 2).finished());
  EXPECT_DOUBLE_EQ(d.min, 1);
  EXPECT_DOUBLE_EQ(d.lower_quartile, 1.75);
  EXPECT_DOUBLE_EQ(d.median, 2.5);
  EXPECT_DOUBLE_EQ(d.upper_quartile, 3.25);
  EXPECT_DOUBLE_EQ(d.max, 4);
  const FiveNumberSummary one = five_number_summary(Eigen::ArrayXd::Constant(1, 7.0));
  EXPECT_DOUBLE_EQ(one.min, 7);
  EXPECT_DOUBLE_EQ(one.median, 7);
  EXPECT_DOUBLE_EQ(one.max, 7);
  EXPECT_THROW(five_number_summary(Eigen::ArrayXd()), InputError);
}

// Regression (the engine against itself): each member is simulate_nonlinear's run at its start
// and tolerance, and the summaries are those of the members' figures.
TEST(NonlinearChaos, EnsembleMembersAreSimulateNonlinearRuns) {
  const PitchModel m = make_pitch_model(ModelSpec{});
  EnsembleOptions o;
  o.perturbations = 2, o.perturbation_step = 1e-9, o.rtols = {1e-9, 1e-11};
  const IntegratorOptions base{Method::adams, 1e-10, 1e-12};
  const NonlinearEnsemble e = nonlinear_ensemble(m, 2 * deg, 0, 1.5, std::nullopt, 50, base, o);
  ASSERT_EQ(e.alpha0.size(), 4);
  for (Eigen::Index i = 0; i < 4; ++i) {
    const double rtol = i < 2 ? 1e-9 : 1e-11;
    EXPECT_EQ(e.rtol[i], rtol);
    EXPECT_EQ(e.alpha0[i], 2 * deg + static_cast<double>(i % 2) * 1e-9);
    const NonlinearPitchHistory h = simulate_nonlinear(m, e.alpha0[i], 0, 1.5, std::nullopt, 50,
                                                       IntegratorOptions{Method::adams, rtol, 1e-12 * rtol / 1e-10});
    EXPECT_EQ(e.max_abs_alpha[i], h.max_abs_alpha);
    EXPECT_EQ(e.full_turns[i], static_cast<double>(h.full_turns));
    EXPECT_EQ(e.final_alpha[i], h.alpha[h.alpha.size() - 1]);
  }
  EXPECT_EQ(e.max_abs.max, e.max_abs_alpha.maxCoeff());
  EXPECT_EQ(e.turns.min, e.full_turns.minCoeff());
  EXPECT_EQ(e.options.rtols.size(), 2u);
}

TEST(NonlinearChaos, BadInputs) {
  const PitchModel m = make_pitch_model(ModelSpec{});
  EXPECT_THROW(nonlinear_lyapunov(m, 0.01, 0, 0), InputError);
  EXPECT_THROW(nonlinear_lyapunov(m, std::nan(""), 0, 1), InputError);
  PredictabilityOptions p;
  p.uncertainty = 2;  // above the threshold
  EXPECT_THROW(nonlinear_predictability(m, 0.01, 0, 1, std::nullopt, 50, {}, p), InputError);
  p = {};
  p.tolerance_ratio = 1;
  EXPECT_THROW(validate(p), InputError);
  EnsembleOptions e;
  e.perturbations = 0;
  EXPECT_THROW(nonlinear_ensemble(m, 0.01, 0, 1, std::nullopt, 50, {}, e), InputError);
  e = {};
  e.rtols = {1e-10, -1};
  try {
    assess_nonlinear(m, 0.01, 0, 1, std::nullopt, 50, {}, {}, e);
    ADD_FAILURE() << "a negative rtol was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("rtol[1]"), std::string::npos) << error.what();
  }
}
