#include "dipte/pitch.hpp"

#include <cmath>
#include <limits>

#include "detail/cvode.hpp"
#include "detail/pitch_history.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"

namespace dipte {
namespace {

void linear_rhs(double t, const double* y, double* ydot, void* user) {
  double d, k, f;
  (*static_cast<const LinearCoefficients*>(user))(t, d, k, f);
  ydot[0] = y[1];
  ydot[1] = d * y[1] + k * y[0] + f;
}

}  // namespace

PitchHistory simulate_pitch(const PitchModel& model, double alpha0, double alpha_rate0,
                            const Eigen::Ref<const Eigen::ArrayXd>& times,
                            const IntegratorOptions& options) {
  // The model's own affine system: one evaluation of the basis per right-hand side.
  const AffineSystem& system = model.system();
  const LinearCoefficients coefficients = [&system](double t, double& d, double& k, double& f) {
    double v[kMaxBasis];
    system.basis().evaluate(t, v);
    const Weights& w = system.weights();
    const int n = system.basis().size();
    d = weighted_sum(w.damping, v, n), k = weighted_sum(w.stiffness, v, n), f = weighted_sum(w.forcing, v, n);
  };
  return simulate_linear(coefficients, alpha0, alpha_rate0, times, options);
}

PitchHistory simulate_linear(const LinearCoefficients& coefficients, double alpha0,
                             double alpha_rate0, const Eigen::Ref<const Eigen::ArrayXd>& times,
                             const IntegratorOptions& options) {
  require_finite(alpha0, "initial angle of attack alpha0 [rad]");
  require_finite(alpha_rate0, "initial rate alpha_rate0 [rad/s]");
  const Eigen::Index n = times.size();
  if (n < 2) throw InputError("pitch simulation: the time grid needs >= 2 times, got " + std::to_string(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    require_finite(times[i], "time grid t[" + std::to_string(i) + "] [s]");
    if (i > 0 && !(times[i] > times[i - 1])) {
      throw InputError("pitch simulation: the time grid must be strictly increasing, t[" +
                       std::to_string(i) + "] = " + format_value(times[i]) + " s after " +
                       format_value(times[i - 1]) + " s");
    }
  }
  return detail::integrate_history(&linear_rhs, const_cast<LinearCoefficients*>(&coefficients), alpha0,
                                   alpha_rate0, times, options);
}

PitchHistory detail::integrate_history(detail::Cvode::Rhs rhs, void* user, double alpha0, double alpha_rate0,
                                       const Eigen::Ref<const Eigen::ArrayXd>& times,
                                       const IntegratorOptions& options) {
  const Eigen::Index n = times.size();
  detail::Cvode cvode(2, options, rhs, user);
  double y[2] = {alpha0, alpha_rate0};
  cvode.reset(times[0], y);
  PitchHistory h{times, Eigen::ArrayXd(n), Eigen::ArrayXd(n), {}};
  h.alpha[0] = alpha0;
  h.alpha_rate[0] = alpha_rate0;
  for (Eigen::Index i = 1; i < n; ++i) {
    if (i % 1024 == 0) check_interrupt("integration");  // also where CVODE takes few steps per point
    cvode.advance(times[i], y);
    h.alpha[i] = y[0];
    h.alpha_rate[i] = y[1];
  }
  h.stats = cvode.stats();
  return h;
}

Eigen::ArrayXd orbit_time_grid(double period, double orbits, int points_per_orbit, std::size_t max_memory_bytes) {
  require_positive(period, "period T [s]");
  require_positive(orbits, "number of orbits");
  if (points_per_orbit < 4) {
    throw InputError("points per orbit must be >= 4, got " + std::to_string(points_per_orbit));
  }
  // Checked in floating point, before any allocation or cast (1e300 orbits must not wrap around).
  const double points = std::ceil(orbits * points_per_orbit - 1e-9) + 1;
  const double bytes = points * static_cast<double>(kPitchBytesPerPoint);
  if (bytes > static_cast<double>(max_memory_bytes)) {
    throw InputError("a pitch history of " + format_value(orbits) + " orbits at " + std::to_string(points_per_orbit) +
                     " points per orbit has " + format_value(points) + " points and needs about " +
                     format_value(std::round(bytes / (1 << 20))) + " MiB, above the limit of " +
                     format_value(std::round(static_cast<double>(max_memory_bytes) / (1 << 20))) +
                     " MiB: integrate fewer orbits or output fewer points per orbit");
  }
  const auto intervals = static_cast<Eigen::Index>(std::ceil(orbits * points_per_orbit - 1e-9));
  const Eigen::ArrayXd grid =
      Eigen::ArrayXd::LinSpaced(intervals + 1, 0, static_cast<double>(intervals)) * (period / points_per_orbit);
  return grid.min(orbits * period);  // a fractional last orbit ends exactly at orbits * T
}

PitchSummary summarize_pitch(const PitchHistory& h, double period, double full_cone,
                             int settle_orbits, double perigee_window) {
  require_positive(period, "period T [s]");
  require_positive(full_cone, "pointing requirement full cone [rad]");
  if (settle_orbits < 1) throw InputError("settle_orbits must be >= 1, got " + std::to_string(settle_orbits));
  if (!(perigee_window > 0 && perigee_window <= 1)) {
    throw InputError("perigee window must be in (0, 1] periods, got " + format_value(perigee_window));
  }
  PitchSummary s;
  s.pointing_limit = full_cone / 2;
  const double t0 = h.time[0];
  const auto orbits = static_cast<std::size_t>(std::floor((h.time[h.time.size() - 1] - t0) / period + 1e-9));
  s.max_abs_alpha_per_orbit.assign(std::max<std::size_t>(orbits, 1), 0.0);
  s.max_abs_alpha_at_perigee.assign(std::max<std::size_t>(orbits, 1), 0.0);
  s.settling_time = std::numeric_limits<double>::quiet_NaN();
  const double steady_from = t0 + (static_cast<double>(orbits) - settle_orbits) * period;
  s.steady_max_abs_alpha = 0;
  for (Eigen::Index i = 0; i < h.time.size(); ++i) {
    const double a = std::abs(h.alpha[i]);
    const double x = (h.time[i] - t0) / period;
    const auto k = std::min<std::size_t>(static_cast<std::size_t>(std::floor(x)), s.max_abs_alpha_per_orbit.size() - 1);
    s.max_abs_alpha_per_orbit[k] = std::max(s.max_abs_alpha_per_orbit[k], a);
    if (std::abs(x - (static_cast<double>(k) + 0.5)) <= perigee_window / 2) {
      s.max_abs_alpha_at_perigee[k] = std::max(s.max_abs_alpha_at_perigee[k], a);
    }
    if (h.time[i] >= steady_from - 1e-9 * period) s.steady_max_abs_alpha = std::max(s.steady_max_abs_alpha, a);
  }
  // Settling: the last grid time at which |alpha| exceeded the limit, then the next one.
  for (Eigen::Index i = h.time.size() - 1; i >= 0; --i) {
    if (std::abs(h.alpha[i]) > s.pointing_limit) {
      if (i + 1 < h.time.size()) s.settling_time = h.time[i + 1];
      break;
    }
    if (i == 0) s.settling_time = h.time[0];
  }
  s.pointing_margin = s.pointing_limit - s.steady_max_abs_alpha;
  s.pointing_met = s.pointing_margin >= 0;
  return s;
}

}  // namespace dipte
