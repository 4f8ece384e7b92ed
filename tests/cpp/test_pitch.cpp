#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>

#include "dipte/errors.hpp"
#include "dipte/forcing.hpp"
#include "dipte/model.hpp"
#include "dipte/pitch.hpp"

using namespace dipte;

namespace {

// Closed form of alpha'' = d alpha' + k alpha + F cos(W t), alpha(0) = a0, alpha'(0) = a1,
// underdamped (d^2 + 4 k < 0): transient plus steady state.
struct ForcedOscillator {
  double d, k, F, W, a0, a1;
  std::complex<double> X() const {  // steady-state amplitude: alpha_p = Re(X e^{i W t})
    return F / std::complex<double>(-W * W - k, -W * d);
  }
  double operator()(double t) const {
    const double sigma = d / 2, omega = std::sqrt(-k - d * d / 4);
    const std::complex<double> x = X();
    const double p0 = x.real(), p1 = -W * x.imag();  // alpha_p(0), alpha_p'(0)
    const double c0 = a0 - p0, c1 = a1 - p1;
    const double homogeneous =
        std::exp(sigma * t) * (c0 * std::cos(omega * t) + (c1 - sigma * c0) / omega * std::sin(omega * t));
    return homogeneous + (x * std::exp(std::complex<double>(0, W * t))).real();
  }
};

// CVODE's global error is a multiple of its local tolerance (measured on the damped case,
// 5000 s = 3 oscillations: Adams 6e-11 and BDF 1e-9 of the amplitude at rtol 1e-12,
// 8e-9 and 4e-8 at rtol 1e-10). The tests run at rtol 1e-12 and allow 2e-9 relative.
constexpr double kTol = 2e-9;

IntegratorOptions tight(Method method) {
  IntegratorOptions o;
  o.method = method;
  o.rtol = 1e-12;
  o.atol = 1e-15;
  return o;
}

}  // namespace

TEST(Pitch, DampedOscillatorClosedForm) {
  const ForcedOscillator ref{-2e-3, -4e-4, 0.0, 0.0, 0.035, 0.0};
  const LinearCoefficients c = [&](double, double& d, double& k, double& f) { d = ref.d, k = ref.k, f = 0; };
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(501, 0, 5000);
  for (auto method : {Method::adams, Method::bdf}) {
    const PitchHistory h = simulate_linear(c, ref.a0, ref.a1, t, tight(method));
    double error = 0;
    for (Eigen::Index i = 0; i < t.size(); ++i) {
      EXPECT_NEAR(h.alpha[i], ref(t[i]), kTol * 0.035) << t[i];
      error = std::max(error, std::abs(h.alpha[i] - ref(t[i])));
    }
    EXPECT_GT(h.stats.steps, 100);
    EXPECT_GT(h.stats.rhs_evaluations, h.stats.steps);
    // Tolerance control works: the default rtol 1e-10 is less accurate, but not wildly.
    IntegratorOptions loose;
    loose.method = method;
    const PitchHistory g = simulate_linear(c, ref.a0, ref.a1, t, loose);
    double loose_error = 0;
    for (Eigen::Index i = 0; i < t.size(); ++i) loose_error = std::max(loose_error, std::abs(g.alpha[i] - ref(t[i])));
    EXPECT_GT(loose_error, error);
    EXPECT_LT(loose_error, 1e-7 * 0.035);
  }
}

TEST(Pitch, SinusoidallyForcedOscillatorClosedForm) {
  const ForcedOscillator ref{-1e-3, -3e-4, 2e-7, 2 * pi / 5615.19, 0.035, -1e-4};
  const LinearCoefficients c = [&](double t, double& d, double& k, double& f) {
    d = ref.d, k = ref.k, f = ref.F * std::cos(ref.W * t);
  };
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(1001, 0, 20000);
  const PitchHistory h = simulate_linear(c, ref.a0, ref.a1, t, tight(Method::adams));
  for (Eigen::Index i = 0; i < t.size(); ++i) EXPECT_NEAR(h.alpha[i], ref(t[i]), kTol * 0.035) << t[i];
}

// Each forcing against second differences of the angle it differentiates (nu(t) = n t
// + e-series is not needed: theta'' depends on t only through nu, nu', nu'').
TEST(Pitch, ForcingFormulasAreSecondDerivatives) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  const double e = o.eccentricity(), h = 2.0;
  auto angle_kepler = [&](double t) { return velocity_direction(e, o.state(t).true_anomaly); };
  auto angle_paper = [&](double t) {
    const double nu = o.state(t).true_anomaly;
    return nu + flight_path_angle(e, nu) - pi / 2;  // = the paper's Eq. theta mod pi
  };
  for (double t : {100.0, 1000.0, 2807.0, 4000.0}) {
    const auto s = o.state(t);
    auto second = [&](auto f) {
      return (-f(t + 2 * h) + 16 * f(t + h) - 30 * f(t) + 16 * f(t - h) - f(t - 2 * h)) / (12 * h * h);
    };
    const double kepler = forcing_acceleration(Forcing::kepler, e, s.true_anomaly, s.true_anomaly_rate, s.true_anomaly_accel);
    const double paper = forcing_acceleration(Forcing::paper, e, s.true_anomaly, s.true_anomaly_rate, s.true_anomaly_accel);
    // Rounding of the 5-point stencil: ~ 16 eps |angle| / h^2 ~ 1e-15 rad/s^2 for |angle| ~ 10.
    EXPECT_NEAR(-second(angle_kepler), kepler, 2e-14) << t;
    EXPECT_NEAR(second(angle_paper), paper, 2e-14) << t;
    EXPECT_EQ(forcing_acceleration(Forcing::none, e, s.true_anomaly, 1, 1), 0.0);
  }
}

TEST(Pitch, PaperForcingIsAboutMinusThreeTimesKepler) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  double max_k = 0, max_p = 0, dot = 0, kk = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto s = o.state(o.period() * i / 1000.0);
    const double k = forcing_acceleration(Forcing::kepler, o.eccentricity(), s.true_anomaly, s.true_anomaly_rate, s.true_anomaly_accel);
    const double p = forcing_acceleration(Forcing::paper, o.eccentricity(), s.true_anomaly, s.true_anomaly_rate, s.true_anomaly_accel);
    max_k = std::max(max_k, std::abs(k)), max_p = std::max(max_p, std::abs(p));
    dot += k * p, kk += k * k;
  }
  EXPECT_NEAR(max_p / max_k, 3.0, 0.1);  // -3 to first order in e
  EXPECT_NEAR(dot / kk, -3.0, 0.1);
}

TEST(Pitch, MomentsFollowSpecDefinitions) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  auto src = std::make_shared<ExactSource>(o, DensityProfile::embedded());
  const Vehicle v{0.01, 0.1, 0.042};
  const AeroCoefficients c{-7, -3, -1.635};
  const PitchModel model(src, v, c);
  const double t = 0.4 * o.period();
  const Environment env = src->at(t);
  const PitchCoefficients m = model.at(t);
  const double Q = 0.5 * env.density * env.speed * env.speed;
  EXPECT_NEAR(m.pitch_rate_moment / (Q * v.reference_area * 0.01 * c.cmq / (2 * v.inertia * env.speed)), 1.0, 1e-14);
  EXPECT_NEAR(m.alpha_rate_moment / (Q * v.reference_area * 0.01 * c.cmadot / (2 * v.inertia * env.speed)), 1.0, 1e-14);
  EXPECT_NEAR(m.alpha_moment / (Q * v.reference_area * v.reference_length * c.cma / v.inertia), 1.0, 1e-14);
  EXPECT_NEAR(m.damping, m.pitch_rate_moment + m.alpha_rate_moment, 1e-20);
  EXPECT_NEAR(m.hill, -m.stiffness + m.damping_rate / 2 - m.damping * m.damping / 4, 1e-22);
}

TEST(Pitch, BadInput) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  auto src = std::make_shared<ExactSource>(o, DensityProfile::embedded());
  EXPECT_THROW(PitchModel(src, Vehicle{0.01, 0.1, 0.0}), InputError);
  EXPECT_THROW(PitchModel(src, Vehicle{-1, 0.1, 0.04}), InputError);
  EXPECT_THROW(PitchModel(src, Vehicle{0.01, 0.1, 0.04}, AeroCoefficients{NAN, 0, -1}), InputError);
  const PitchModel model(src);
  Eigen::ArrayXd t(3);
  t << 0, 10, 5;
  EXPECT_THROW(simulate_pitch(model, 0.03, 0, t), InputError);
  EXPECT_THROW(orbit_time_grid(o.period(), 0), InputError);
  IntegratorOptions o2;
  o2.rtol = 0;
  EXPECT_THROW(simulate_pitch(model, 0.03, 0, orbit_time_grid(o.period(), 1), o2), InputError);
  // Too much work: a tiny step budget fails with CVODE's flag named, and no result.
  IntegratorOptions few;
  few.max_steps = 10;
  try {
    simulate_pitch(model, 0.03, 0, orbit_time_grid(o.period(), 1, 4));
    simulate_pitch(model, 0.03, 0, orbit_time_grid(o.period(), 1, 4), few);
    FAIL() << "expected a SolverError";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_steps = 10"), std::string::npos) << e.what();
  }
  // Tolerance too small for double precision.
  IntegratorOptions tight;
  tight.rtol = 1e-300;
  tight.atol = 1e-300;
  EXPECT_THROW(simulate_pitch(model, 0.03, 0, orbit_time_grid(o.period(), 1, 4), tight), SolverError);
}

TEST(Pitch, SummaryFigures) {
  // A synthetic history: |alpha| = 0.1 rad decaying to 0.001 rad; T = 10 s.
  PitchHistory h;
  h.time = Eigen::ArrayXd::LinSpaced(1001, 0, 100);
  h.alpha = (0.1 * (-h.time / 10).exp()).max(0.001);
  h.alpha_rate = Eigen::ArrayXd::Zero(1001);
  const PitchSummary s = summarize_pitch(h, 10.0, 0.02, 5);
  ASSERT_EQ(s.max_abs_alpha_per_orbit.size(), 10u);
  EXPECT_DOUBLE_EQ(s.max_abs_alpha_per_orbit[0], 0.1);
  EXPECT_DOUBLE_EQ(s.pointing_limit, 0.01);
  EXPECT_DOUBLE_EQ(s.steady_max_abs_alpha, std::max(0.1 * std::exp(-5.0), 0.001));
  EXPECT_TRUE(s.pointing_met);
  EXPECT_NEAR(s.settling_time, 10 * std::log(10.0), 0.1);  // 0.1 exp(-t/10) = 0.01
}

#include "golden.hpp"

// The DiPTE default run, asserted to the same golden values by pytest: the cross-layer
// regression values (the engine's own) and the independent *_reference values
// (tools/make_golden_values.py: the formulas by numpy/scipy, RK4).
TEST(Pitch, GoldenDefaultRuns) {
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  auto src = std::make_shared<ExactSource>(o, DensityProfile::embedded(), false);  // golden values: air at rest
  const Eigen::ArrayXd t = orbit_time_grid(o.period(), 50, 400);
  const PitchHistory forced = simulate_pitch(PitchModel(src, {}, {}, ModelOptions{Forcing::kepler, false, false}), 2 * pi / 180, 0, t);
  const auto& gf = golden("pitch_kepler_final_alpha_rad");
  EXPECT_NEAR(forced.alpha[t.size() - 1], gf.value, gf.tolerance);
  const PitchHistory free = simulate_pitch(PitchModel(src, {}, {}, ModelOptions{Forcing::none, false, false}), 2 * pi / 180, 0, t);
  const auto& gh = golden("pitch_homogeneous_final_alpha_rad");
  EXPECT_NEAR(free.alpha[t.size() - 1], gh.value, gh.tolerance);
  const auto& rf = golden("pitch_kepler_final_alpha_rad_reference");
  EXPECT_NEAR(forced.alpha[t.size() - 1], rf.value, rf.tolerance);
  const auto& rh = golden("pitch_homogeneous_final_alpha_rad_reference");
  EXPECT_NEAR(free.alpha[t.size() - 1], rh.value, rh.tolerance);
}

TEST(Pitch, HistoriesTooLargeAreRefusedBeforeAllocating) {
  try {
    orbit_time_grid(5000, 1e12, 400);
    ADD_FAILURE() << "1e12 orbits accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("above the limit of 4096 MiB"), std::string::npos) << e.what();
  }
  EXPECT_THROW(orbit_time_grid(5000, 1e300, 400), InputError);  // no cast that wraps around
  EXPECT_THROW(orbit_time_grid(5000, 10, 400, 1000), InputError);  // 4001 points x 64 B > 1000 B
  EXPECT_EQ(orbit_time_grid(5000, 10, 400, 4001 * kPitchBytesPerPoint).size(), 4001);
}
