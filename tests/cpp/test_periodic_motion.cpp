// The forced periodic motion (dipte/periodic_motion.hpp): Newton shooting against the closed
// form of a forced damped oscillator, and on the DiPTE model against an independent shooting
// written here (finite differences of simulate_nonlinear's flow map over one period, plain
// Newton: no variational equation, no part of periodic_motion's code).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <Eigen/LU>

#include "dipte/errors.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"
#include "dipte/periodic_motion.hpp"

using namespace dipte;

TEST(PeriodicMotion, ForcedDampedOscillatorClosedForm) {
  // alpha'' = d alpha' + k alpha + F cos(w t), T = 2 pi / w: alpha = Re(A e^{i w t}) with
  // A (-w^2 - i w d - k) = F; multipliers exp(T s) for s^2 - d s - k = 0.
  const double d = -0.03, k = -2.5, F = 0.4, w = 1.3, T = 2 * pi / w;
  PeriodicEquation e;
  e.period = T;
  e.rhs = [=](double t, const double*, double a, double r, double* out) {
    out[0] = d * r + k * a + F * std::cos(w * t), out[1] = k, out[2] = d;
  };
  for (bool fast : {true, false}) {
  SCOPED_TRACE(fast ? "fast path" : "CVODE path");
  PeriodicMotionOptions o;
  o.fast = fast;
  const PeriodicMotion m = periodic_motion(e, o);
  ASSERT_TRUE(m.converged);
  const std::complex<double> A = F / std::complex<double>(-w * w - k, -w * d);
  EXPECT_NEAR(m.alpha0, A.real(), 1e-10);
  EXPECT_NEAR(m.alpha_rate0, -w * A.imag(), 1e-10);
  EXPECT_NEAR(m.max_abs_alpha, std::abs(A), 1e-4 * std::abs(A));  // sampled at 400 points
  // A linear equation: one Newton step from rest, then the check.
  EXPECT_LE(m.iterations, 2);
  const std::complex<double> disc = std::sqrt(std::complex<double>(d * d + 4 * k));
  const std::complex<double> s1 = 0.5 * (d + disc), s2 = 0.5 * (d - disc);
  const double radius = std::max(std::abs(std::exp(T * s1)), std::abs(std::exp(T * s2)));
  EXPECT_NEAR(m.floquet.damped_spectral_radius, radius, 1e-9);
  // Hill's b = -k - d^2 / 4 constant: phi = cos(T sqrt(b)), rho = T sqrt(b) / pi.
  const double b = -k - d * d / 4;
  EXPECT_NEAR(m.floquet.phi, std::cos(T * std::sqrt(b)), 1e-9);
  EXPECT_NEAR(m.floquet.rotation_number, T * std::sqrt(b) / pi, 1e-9);
  if (fast) {
    EXPECT_TRUE(std::isfinite(m.floquet.error_estimate));
    EXPECT_LE(std::abs(m.floquet.phi - std::cos(T * std::sqrt(b))), m.floquet.error_estimate + 1e-13);
  }
  }
}

TEST(PeriodicMotion, ModelAgainstFiniteDifferenceShooting) {
  for (double cma : {-100.0, -80.0}) {
    ModelSpec s;  // the defaults: 700 x 200 km, gravity gradient on, kepler forcing
    s.coefficients.cma = cma;
    s.options.rate_coupling = true;
    const PitchModel model = make_pitch_model(s);
    for (bool fast : {true, false}) {
    SCOPED_TRACE(fast ? "fast path" : "CVODE path");
    PeriodicMotionOptions o;
    o.fast = fast;
    const PeriodicMotion m = periodic_motion(model, std::nullopt, o);
    ASSERT_TRUE(m.converged) << cma;
    // The reference: the flow map P(x) over one period from simulate_nonlinear, Newton with a
    // central-difference Jacobian.
    const IntegratorOptions tight{Method::adams, 1e-12, 1e-15, 1000000};
    auto flow = [&](const Eigen::Vector2d& x) {
      const NonlinearPitchHistory h = simulate_nonlinear(model, x[0], x[1], 1.0, std::nullopt, 4, tight);
      const Eigen::Index n = h.alpha.size() - 1;
      return Eigen::Vector2d(h.alpha[n], h.alpha_rate[n]);
    };
    const double rate_scale = model.period() / (2 * pi);
    Eigen::Vector2d x(0, 0);
    Eigen::Matrix2d jac;
    for (int it = 0; it < 20; ++it) {
      const Eigen::Vector2d F = flow(x) - x;
      // Central differences: the truncation error is O(h^2); the flow's integration error
      // (rtol 1e-12) over h sets a floor that grows as h shrinks (measured: h = 1e-7 rad gives
      // 2.5e-4 relative in the largest entry, 1e-6 gives 2.6e-5, 1e-5 below 1e-5).
      const double hs[2] = {1e-5, 1e-5 / rate_scale};
      for (int j = 0; j < 2; ++j) {
        Eigen::Vector2d dx = Eigen::Vector2d::Zero();
        dx[j] = hs[j];
        jac.col(j) = (flow(x + dx) - flow(x - dx)) / (2 * hs[j]);
      }
      if (std::max(std::abs(F[0]), std::abs(F[1]) * rate_scale) < 1e-11) break;
      x -= (jac - Eigen::Matrix2d::Identity()).lu().solve(F);
    }
    EXPECT_NEAR(m.alpha0, x[0], 1e-8) << cma;
    EXPECT_NEAR(m.alpha_rate0 * rate_scale, x[1] * rate_scale, 1e-8) << cma;
    // The monodromy about the motion: the finite-difference Jacobian of the flow map.
    const Eigen::Matrix2d& M = m.floquet.damped_monodromy;
    const double scale = M.cwiseAbs().maxCoeff();
    EXPECT_LT((M - jac).cwiseAbs().maxCoeff(), 1e-5 * scale) << cma;
    EXPECT_NEAR(m.floquet.phi, 0.5 * jac.trace() / std::sqrt(jac.determinant()), 1e-5 * std::max(1.0, std::abs(m.floquet.phi)));
    EXPECT_LT(m.floquet.damped_det_error, 1e-9);
    }
  }
}

TEST(PeriodicMotion, BadInput) {
  PeriodicEquation e;
  EXPECT_THROW(periodic_motion(e), InputError);  // no period
  e.period = 1;
  EXPECT_THROW(periodic_motion(e), InputError);  // no right-hand side
  e.rhs = [](double, const double*, double a, double, double* out) { out[0] = -a, out[1] = -1, out[2] = 0; };
  PeriodicMotionOptions o;
  o.tolerance = 0;
  EXPECT_THROW(periodic_motion(e, o), InputError);
  o = PeriodicMotionOptions{};
  o.points = 2;
  EXPECT_THROW(periodic_motion(e, o), InputError);
  o = PeriodicMotionOptions{};
  e.functions = 2;  // functions of time but no basis
  EXPECT_THROW(periodic_motion(e, o), InputError);
  e.functions = 0;
  ModelSpec s;
  s.options.forcing = Forcing::none;
  EXPECT_THROW(periodic_motion(make_pitch_model(s)), InputError);
}

TEST(PeriodicMotion, ConvergedOnItsLastIteration) {
  // The default point converges in 6 Newton steps: with max_iterations = 6 that is converged.
  const PitchModel model = make_pitch_model(ModelSpec{});
  PeriodicMotionOptions o;
  const PeriodicMotion all = periodic_motion(model, std::nullopt, o);
  ASSERT_TRUE(all.converged);
  o.max_iterations = all.iterations;
  const PeriodicMotion exact = periodic_motion(model, std::nullopt, o);
  EXPECT_TRUE(exact.converged);
  EXPECT_EQ(exact.iterations, all.iterations);
}
