// The nonlinear pitch equation (docs/model.md, "Beyond small angles") against the linear
// model at small amplitudes, pendulum closed forms (complete elliptic integral K) and the
// closed form of the gravity-gradient torque.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dipte/elliptic.hpp"
#include "dipte/errors.hpp"
#include "dipte/forcing.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"
#include "dipte/pitch.hpp"

using namespace dipte;

namespace {

constexpr double deg = pi / 180;

IntegratorOptions tight() { return IntegratorOptions{Method::adams, 1e-12, 1e-15, 1000000}; }

// I_xx and I_zz about their mean so that (I_zz - I_xx) / J = sigma.
void set_sigma(Vehicle& v, double sigma) {
  v.inertia_zz = 0.5 * (v.inertia_xx + v.inertia_zz) + 0.5 * sigma * v.inertia;
  v.inertia_xx = v.inertia_zz - sigma * v.inertia;
}

// Rate coupling on: the nonlinear equation damps psi' = alpha' + phi_v', and phi_v' = n here.
PitchModel circular(double sigma, AeroCoefficients c, bool gravity_gradient = true) {
  ModelSpec s;
  s.co_rotating = false;  // phi_v' = n and psi' = alpha' + n hold for the atmosphere at rest
  s.apogee_km = s.perigee_km = 400;
  s.coefficients = c;
  s.options.gravity_gradient = gravity_gradient;
  s.options.rate_coupling = true;
  set_sigma(s.vehicle, sigma);
  return make_pitch_model(s);
}

// Times of the upward zero crossings of x, linearly interpolated between samples (at a
// crossing of a libration the curvature vanishes, so the interpolation error is third order).
std::vector<double> upward_crossings(const Eigen::ArrayXd& t, const Eigen::ArrayXd& x) {
  std::vector<double> out;
  for (Eigen::Index i = 1; i < t.size(); ++i) {
    if (x[i - 1] < 0 && x[i] >= 0) out.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]));
  }
  return out;
}

double mean_period(const std::vector<double>& crossings) {
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

}  // namespace

// (d) M_gg = (3 mu / (2 r^3)) (I_zz - I_xx) sin(2 (alpha - gamma)) from the orbit directly, and its
// linearisation about alpha = 0 equals the linear model's k_g alpha + f_g.
TEST(NonlinearPitch, GravityGradientClosedFormAndLinearisation) {
  ModelSpec s;  // the default eccentric orbit and vehicle
  s.co_rotating = false;  // the reference's gamma is Kepler's: the atmosphere at rest
  const PitchModel m = make_pitch_model(s);
  const Orbit& orbit = m.source().orbit();
  const double sigma = m.vehicle().sigma();
  for (double t : {0.0, 0.13, 0.31, 0.5, 0.77}) {
    t *= m.period();
    const Environment env = m.source().at(t);
    const double e = orbit.eccentricity();
    const double r = orbit.semi_latus_rectum() / (1 + e * std::cos(env.true_anomaly));
    const double gamma = flight_path_angle(e, env.true_anomaly);
    for (double alpha : {-2.5, -0.3, 0.0, 0.2, 1.4, 3.0}) {
      const double exact = 1.5 * earth_mu / (r * r * r) * sigma * std::sin(2 * (alpha - gamma));
      // Rounding only: the expansion over cos 2 gamma and sin 2 gamma is exact.
      EXPECT_NEAR(nonlinear_acceleration(m, nullptr, t, alpha, 0).gravity, exact,
                  1e-13 * 1.5 * earth_mu / (r * r * r))
          << t << " " << alpha;
    }
    const PitchCoefficients c = m.at(t);
    const double g0 = nonlinear_acceleration(m, nullptr, t, 0, 0).gravity;
    EXPECT_NEAR(g0, c.gravity_forcing, 1e-15 * std::abs(c.gravity_stiffness));
    // Central difference, step 1e-5 rad: truncation (2/3) h^2 |g'''| ~ 1e-10 relative, rounding 1e-11.
    const double h = 1e-5;
    const double slope = (nonlinear_acceleration(m, nullptr, t, h, 0).gravity -
                          nonlinear_acceleration(m, nullptr, t, -h, 0).gravity) / (2 * h);
    EXPECT_NEAR(slope, c.gravity_stiffness, 1e-9 * std::abs(c.gravity_stiffness)) << t;
  }
}

// (a) Without the gravity gradient and with C_m = C_ma alpha the nonlinear equation is the
// linear one with rate coupling: the eccentric default orbit, kepler forcing, damping in psi'.
TEST(NonlinearPitch, SmallAngleModelIsTheLinearModelWithoutGravityGradient) {
  ModelSpec s;
  s.options.gravity_gradient = false;
  s.options.rate_coupling = true;  // M_q psi' = M_q (alpha' + phi_v'), as the nonlinear equation has it
  const PitchModel m = make_pitch_model(s);
  const NonlinearPitchHistory nl = simulate_nonlinear(m, 2 * deg, 0, 3, std::nullopt, 400, tight());
  const PitchHistory lin = simulate_pitch(m, 2 * deg, 0, nl.time, tight());
  EXPECT_EQ(nl.moment_model, MomentModel::small_angle);
  const double scale = lin.alpha.abs().maxCoeff();
  // Two CVODE runs at rtol 1e-12 of the same equation (terms summed in another order): they
  // differ by 2.3e-10 of the amplitude (measured, 33 deg over 3 orbits); the pitch tests' 2e-9.
  EXPECT_LT((nl.alpha - lin.alpha).abs().maxCoeff(), 2e-9 * scale);
  EXPECT_LT((nl.alpha_rate - lin.alpha_rate).abs().maxCoeff(), 2e-9 * lin.alpha_rate.abs().maxCoeff());
}

// (a) With the gravity gradient the difference from the linear model comes from the cubic
// term of sin 2 alpha: the absolute difference scales like amplitude^3 (relative: amplitude^2).
// A flat vehicle (sigma = -0.3) on a circular orbit librates stably about the flow.
TEST(NonlinearPitch, SmallAmplitudesAgreeWithTheLinearModelToThirdOrder) {
  const PitchModel m = circular(-0.3, AeroCoefficients{});
  std::vector<double> diff;
  for (double amplitude : {2 * deg, 1 * deg, 0.5 * deg}) {
    const NonlinearPitchHistory nl = simulate_nonlinear(m, amplitude, 0, 2, std::nullopt, 400, tight());
    const PitchHistory lin = simulate_pitch(m, amplitude, 0, nl.time, tight());
    EXPECT_EQ(nl.motion, PitchMotion::librates);
    diff.push_back((nl.alpha - lin.alpha).abs().maxCoeff());
    std::printf("amplitude %.1f deg: max |alpha_nonlinear - alpha_linear| = %.4g rad (%.4g of the amplitude)\n",
                amplitude / deg, diff.back(), diff.back() / amplitude);
    // Relative difference: (2/3) alpha^2 in the stiffness, times ~ the phase accumulated over 2 orbits.
    EXPECT_LT(diff.back() / amplitude, 20 * amplitude * amplitude);
  }
  for (std::size_t i = 1; i < diff.size(); ++i) {
    // Halving the amplitude divides the difference by 2^3 (the next order, amplitude^5, is
    // 3e-4 of it at 2 deg; measured 7.999 and 7.9995); log2 within 0.01 of 3.
    EXPECT_NEAR(std::log2(diff[i - 1] / diff[i]), 3.0, 0.01) << diff[i - 1] << " " << diff[i];
  }
}

// (b) No aerodynamics, circular orbit: libration about the radial attitude alpha = pi/2, a
// pendulum in 2 (alpha - pi/2) with omega_0^2 = 3 sigma n^2: period 4 K(sin^2 A) / omega_0.
TEST(NonlinearPitch, GravityGradientLibrationPeriod) {
  const double sigma = 0.841269841;
  const PitchModel m = circular(sigma, AeroCoefficients{0, 0, 0});
  const double n = m.source().orbit().mean_motion();
  const double omega0 = n * std::sqrt(3 * sigma);
  // Up to 60 deg, where the period (0.87 orbits) still fits into the last orbit that final_centre spans.
  for (double amplitude : {1 * deg, 30 * deg, 60 * deg}) {
    const NonlinearPitchHistory h = simulate_nonlinear(m, pi / 2 + amplitude, 0, 7, std::nullopt, 4000, tight());
    EXPECT_EQ(h.motion, PitchMotion::other_attitude);
    EXPECT_NEAR(h.final_centre, pi / 2, 1e-3 * amplitude);  // the samples miss the extremes by O(dt^2)
    EXPECT_EQ(h.full_turns, 0);
    const std::vector<double> up = upward_crossings(h.time, h.alpha - pi / 2);
    ASSERT_GE(up.size(), 5u);
    const double expected = 4 * ellipk(std::pow(std::sin(amplitude), 2)) / omega0;
    // CVODE at rtol 1e-12 and third-order crossing interpolation: 6e-11 measured; 1e-9 allowed.
    std::printf("libration %.0f deg: period error %.2g relative\n", amplitude / deg, mean_period(up) / expected - 1);
    EXPECT_NEAR(mean_period(up), expected, 1e-9 * expected) << amplitude;
    if (amplitude < 2 * deg) {  // the small-amplitude period, K(m) = pi/2 (1 + m/4 + ...)
      EXPECT_NEAR(mean_period(up), 2 * pi / omega0, 1e-4 * expected);
    }
  }
}

// (c) Tumbling: a large initial rate through the gravity-gradient potential. Energy
// E = alpha'^2 / 2 + (k_g / 4) cos 2 alpha is conserved; one turn (2 pi) takes
// 4 K(m) / sqrt(R^2 + k_g), m = k_g / (R^2 + k_g), from alpha = 0 at rate R.
TEST(NonlinearPitch, TumblingCountsTurns) {
  const double sigma = 0.841269841;
  const PitchModel m = circular(sigma, AeroCoefficients{0, 0, 0});
  const double n = m.source().orbit().mean_motion();
  const double kg = 3 * sigma * n * n;
  for (double rate : {6 * n, -6 * n}) {
    const double R2 = rate * rate;
    const double turn = 4 * ellipk(kg / (R2 + kg)) / std::sqrt(R2 + kg);
    const int turns = 7;
    const double orbits = (turns + 0.3) * turn / m.period();
    const NonlinearPitchHistory h = simulate_nonlinear(m, 0, rate, orbits, std::nullopt, 4000, tight());
    EXPECT_EQ(h.motion, PitchMotion::tumbles);
    EXPECT_EQ(h.full_turns, rate > 0 ? turns : -turns);
    EXPECT_GT(h.max_abs_alpha, 2 * pi * turns);
    const Eigen::ArrayXd energy = 0.5 * h.alpha_rate.square() + 0.25 * kg * (2 * h.alpha).cos();
    // Conservation to CVODE's tolerance (rtol 1e-12 over 7 turns: 4e-11 of E measured).
    EXPECT_LT((energy - energy[0]).abs().maxCoeff(), 1e-9 * energy[0]);
    // alpha passes 2 pi k at k turn periods (crossing times interpolated linearly in alpha, which
    // is nearly linear in t: the error is the sample spacing squared times alpha''/alpha'; 1e-12
    // of a turn measured, 1e-9 allowed).
    const Eigen::ArrayXd a = rate > 0 ? Eigen::ArrayXd(h.alpha) : Eigen::ArrayXd(-h.alpha);
    const std::vector<double> up = upward_crossings(h.time, a - 2 * pi * turns);
    ASSERT_EQ(up.size(), 1u);
    std::printf("tumbling: %ld turns, crossing-time error %.2g of a turn, energy drift %.2g\n", h.full_turns,
                up[0] / (turns * turn) - 1, (energy - energy[0]).abs().maxCoeff() / energy[0]);
    EXPECT_NEAR(up[0], turns * turn, 1e-9 * turn);
  }
}

// The curve path: C_m = C_ma sin alpha from 1-degree samples, no gravity gradient, no damping:
// on a circular orbit q is constant and the motion is a pendulum with omega_0^2 = -M_a.
TEST(NonlinearPitch, MomentCurvePendulumPeriod) {
  const PitchModel m = circular(0.5, AeroCoefficients{0, 0, -1.635}, false);
  const double ma = m.at(0).alpha_moment;
  ASSERT_NEAR(m.at(0.37 * m.period()).alpha_moment, ma, 1e-9 * std::abs(ma));  // circular: q constant
  const Eigen::ArrayXd alpha = Eigen::ArrayXd::LinSpaced(361, -pi, pi);
  const MomentCurve curve(alpha, -1.635 * alpha.sin());
  const double omega0 = std::sqrt(-ma);
  for (double amplitude : {20 * deg, 120 * deg}) {
    const NonlinearPitchHistory h = simulate_nonlinear(m, amplitude, 0, 4, curve, 4000, tight());
    EXPECT_EQ(h.moment_model, MomentModel::curve);
    EXPECT_EQ(h.motion, PitchMotion::librates);
    const std::vector<double> up = upward_crossings(h.time, h.alpha);
    ASSERT_GE(up.size(), 3u);
    const double expected = 4 * ellipk(std::pow(std::sin(amplitude / 2), 2)) / omega0;
    // The spline's error at 1-degree spacing is ~h^4/384 = 2e-10 of C_ma; CVODE's ~1e-10
    // (5e-11 measured); 1e-9 allowed.
    std::printf("curve pendulum %.0f deg: period error %.2g relative\n", amplitude / deg, mean_period(up) / expected - 1);
    EXPECT_NEAR(mean_period(up), expected, 1e-9 * expected) << amplitude;
  }
}

TEST(NonlinearPitch, BadInputs) {
  const Eigen::ArrayXd alpha = Eigen::ArrayXd::LinSpaced(361, -pi, pi);
  const Eigen::ArrayXd cm = -alpha.sin();
  EXPECT_THROW(MomentCurve(Eigen::ArrayXd::LinSpaced(341, -170 * deg, 170 * deg), cm.head(341)), InputError);
  Eigen::ArrayXd bad = cm;
  bad[10] = std::nan("");
  EXPECT_THROW(MomentCurve(alpha, bad), InputError);
  bad = cm;
  bad[360] = 0.1;  // C_m(+180) != C_m(-180)
  EXPECT_THROW(MomentCurve(alpha, bad), InputError);
  EXPECT_THROW(MomentCurve(alpha, cm.head(100)), InputError);
  Eigen::ArrayXd unsorted = alpha;
  std::swap(unsorted[5], unsorted[6]);
  EXPECT_THROW(MomentCurve(unsorted, cm), InputError);

  ModelSpec s;
  const PitchModel m = make_pitch_model(s);
  EXPECT_THROW(simulate_nonlinear(m, 0.01, 0, 0), InputError);
  EXPECT_THROW(simulate_nonlinear(m, 0.01, 0, -1), InputError);
  EXPECT_THROW(simulate_nonlinear(m, std::nan(""), 0, 1), InputError);
  EXPECT_THROW(simulate_nonlinear(m, 0.01, 0, 1, std::nullopt, 2), InputError);
  s.options.forcing = Forcing::paper;
  EXPECT_THROW(simulate_nonlinear(make_pitch_model(s), 0.01, 0, 1), InputError);
  try {
    MomentCurve(Eigen::ArrayXd::LinSpaced(341, -170 * deg, 170 * deg), cm.head(341));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("full circle"), std::string::npos) << e.what();
  }
}
