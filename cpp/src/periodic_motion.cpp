#include "dipte/periodic_motion.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "detail/cvode.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/orbit.hpp"

namespace dipte {
namespace {

// The state integrated over one period: the motion (alpha, alpha'), the variational
// monodromy's columns (from (1, 0) and (0, 1)), int d, and the Prufer angles
// theta = atan2(y, y') of the variational solutions from (1, d(0) / 2) and (0, 1), whose
// zeros are those of Hill's columns (docs/model.md).
constexpr int kStates = 9;

void shooting_rhs(double t, const double* y, double* ydot, void* user) {
  const PeriodicEquation& e = *static_cast<const PeriodicEquation*>(user);
  double f[3];
  e.rhs(t, y[0], y[1], f);
  const double k = f[1], d = f[2];
  ydot[0] = y[1];
  ydot[1] = f[0];
  for (int col = 0; col < 2; ++col) {
    ydot[2 + 2 * col] = y[3 + 2 * col];
    ydot[3 + 2 * col] = k * y[2 + 2 * col] + d * y[3 + 2 * col];
  }
  ydot[6] = d;
  for (int i = 7; i < 9; ++i) {
    const double s = std::sin(y[i]), c = std::cos(y[i]);
    ydot[i] = c * c - d * s * c - k * s * s;
  }
}

struct Shot {
  double end[2];          // (alpha, alpha') at T
  Eigen::Matrix2d damped; // the variational monodromy
  double damping_integral;
  double damping0;        // d(0) [1/s]: the variational start (1, d(0) / 2) of the first Prufer angle
  double zeros[2];
};

class Shooter {
 public:
  Shooter(const PeriodicEquation& e, const PeriodicMotionOptions& o)
      : e_(e), cvode_(kStates, o.integrator, &shooting_rhs, const_cast<PeriodicEquation*>(&e)) {}

  // From (alpha, alpha') at t = 0; with `samples`, the motion at `times` too.
  Shot shoot(double alpha, double rate, const Eigen::ArrayXd* times = nullptr, Eigen::ArrayXd* a = nullptr,
             Eigen::ArrayXd* r = nullptr) {
    double f[3];
    e_.rhs(0, alpha, rate, f);
    const double theta_a = std::atan2(1.0, 0.5 * f[2]);
    double y[kStates] = {alpha, rate, 1, 0, 0, 1, 0, theta_a, 0};
    cvode_.reset(0, y);
    if (times != nullptr) {
      (*a)[0] = alpha, (*r)[0] = rate;
      for (Eigen::Index i = 1; i < times->size(); ++i) {
        cvode_.advance((*times)[i], y);
        (*a)[i] = y[0], (*r)[i] = y[1];
      }
    }
    cvode_.advance(e_.period, y);
    Shot s;
    s.end[0] = y[0], s.end[1] = y[1];
    s.damped << y[2], y[4], y[3], y[5];
    s.damping_integral = y[6];
    s.damping0 = f[2];
    // Every zero is crossed forwards (theta' = 1 at sin theta = 0): the count of multiples of
    // pi passed is exact.
    s.zeros[0] = std::floor(y[7] / pi) - std::floor(theta_a / pi);
    s.zeros[1] = std::floor(y[8] / pi);
    return s;
  }

 private:
  const PeriodicEquation& e_;
  detail::Cvode cvode_;
};

}  // namespace

PeriodicMotion periodic_motion(const PeriodicEquation& e, const PeriodicMotionOptions& o) {
  require_positive(e.period, "periodic motion: period T [s]");
  if (!e.rhs) throw InputError("periodic motion: the equation has no right-hand side");
  require_positive(o.tolerance, "periodic motion tolerance");
  if (o.max_iterations < 1) throw InputError("periodic motion: max_iterations must be >= 1, got " + std::to_string(o.max_iterations));
  if (o.points < 4) throw InputError("periodic motion: points must be >= 4, got " + std::to_string(o.points));
  require_finite(o.alpha0, "periodic motion: start alpha0 [rad]");
  require_finite(o.alpha_rate0, "periodic motion: start alpha_rate0 [rad/s]");
  validate(o.integrator);
  const double T = e.period, rate_scale = T / (2 * pi);
  auto mismatch = [&](const double x[2], const Shot& s) {
    return std::max(std::abs(s.end[0] - x[0]), std::abs(s.end[1] - x[1]) * rate_scale);
  };
  Shooter shooter(e, o);
  PeriodicMotion m;
  double x[2] = {o.alpha0, o.alpha_rate0};
  Shot shot = shooter.shoot(x[0], x[1]);
  m.residual = mismatch(x, shot);
  auto done = [&] { return m.residual <= o.tolerance * std::max(1.0, std::abs(x[0])); };
  m.converged = done();
  for (m.iterations = 0; m.iterations < o.max_iterations && !m.converged; ++m.iterations) {
    check_interrupt("periodic motion");
    // F(x) = X(T; x) - x, F' = Phi_D - I; singular at a multiplier +1 (a fold).
    const Eigen::Matrix2d jacobian = shot.damped - Eigen::Matrix2d::Identity();
    const double scale = jacobian.cwiseAbs().maxCoeff();
    if (!(std::abs(jacobian.determinant()) > 1e-14 * scale * scale)) break;
    const Eigen::Vector2d step = -jacobian.lu().solve(Eigen::Vector2d(shot.end[0] - x[0], shot.end[1] - x[1]));
    // Damped: halve the step until the mismatch falls (at most 10 times).
    bool improved = false;
    for (int half = 0; half <= 10 && !improved; ++half) {
      const double f = std::ldexp(1.0, -half);
      const double trial[2] = {x[0] + f * step[0], x[1] + f * step[1]};
      Shot s;
      try {
        s = shooter.shoot(trial[0], trial[1]);
      } catch (const SolverError&) {
        continue;  // a start CVODE cannot integrate over the period (a tumbling run): a shorter step
      }
      const double r = mismatch(trial, s);
      if (r < m.residual) x[0] = trial[0], x[1] = trial[1], shot = s, m.residual = r, improved = true;
    }
    if (!improved) break;  // stalled
    m.converged = done();
  }
  m.alpha0 = x[0], m.alpha_rate0 = x[1];
  m.time = Eigen::ArrayXd::LinSpaced(o.points, 0, T * (o.points - 1) / o.points);
  m.alpha.resize(o.points), m.alpha_rate.resize(o.points);
  shot = shooter.shoot(x[0], x[1], &m.time, &m.alpha, &m.alpha_rate);
  m.max_abs_alpha = m.alpha.abs().maxCoeff();
  m.floquet = floquet_from_damped(shot.damped, shot.damping0, shot.damping_integral, shot.zeros, T,
                                  o.boundary_tolerance);
  return m;
}

PeriodicMotion periodic_motion(const PitchModel& model, const std::optional<MomentCurve>& curve,
                               const PeriodicMotionOptions& options) {
  const MomentCurve* c = curve ? &*curve : nullptr;
  nonlinear_acceleration(model, c, 0, 0, 0);  // the model's forcing, before anything runs
  PeriodicEquation e;
  e.period = model.period();
  e.rhs = [&model, c](double t, double alpha, double rate, double* out) {
    NonlinearSlopes s;
    out[0] = nonlinear_acceleration(model, c, t, alpha, rate, &s).total();
    out[1] = s.alpha, out[2] = s.rate;
  };
  return periodic_motion(e, options);
}

}  // namespace dipte
