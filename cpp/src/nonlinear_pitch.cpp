#include "dipte/nonlinear_pitch.hpp"

#include <algorithm>
#include <cmath>

#include "detail/pitch_history.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"
#include "dipte/pitch.hpp"

namespace dipte {
namespace {

// The curve's samples without the +pi end, which the periodic spline carries itself.
PeriodicSpline make_curve_spline(const Eigen::Ref<const Eigen::ArrayXd>& alpha,
                                 const Eigen::Ref<const Eigen::ArrayXd>& moment) {
  const Eigen::Index n = alpha.size();
  if (moment.size() != n) {
    throw InputError("moment curve: " + std::to_string(n) + " angles but " + std::to_string(moment.size()) +
                     " C_m values");
  }
  if (n < 4) throw InputError("moment curve: needs >= 4 samples over [-180, 180] deg, got " + std::to_string(n));
  double largest = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    require_finite(alpha[i], "moment curve alpha[" + std::to_string(i) + "] [rad]");
    require_finite(moment[i], "moment curve C_m[" + std::to_string(i) + "] [-]");
    if (i > 0 && !(alpha[i] > alpha[i - 1])) {
      throw InputError("moment curve: alpha must be strictly increasing, alpha[" + std::to_string(i) +
                       "] = " + format_value(alpha[i]) + " rad after " + format_value(alpha[i - 1]) + " rad");
    }
    largest = std::max(largest, std::abs(moment[i]));
  }
  // 1e-9 rad: a degree grid converted to rad hits +-pi to rounding; anything else leaves a gap.
  if (std::abs(alpha[0] + pi) > 1e-9 || std::abs(alpha[n - 1] - pi) > 1e-9) {
    throw InputError("moment curve must cover the full circle, alpha from -pi to +pi rad ([-180, 180] deg); got [" +
                     format_value(alpha[0]) + ", " + format_value(alpha[n - 1]) + "] rad");
  }
  // -pi and +pi are the same attitude: the curve must close (to rounding of the database).
  if (std::abs(moment[n - 1] - moment[0]) > 1e-9 * std::max(largest, 1e-300)) {
    throw InputError("moment curve: C_m(-180 deg) = " + format_value(moment[0]) + " and C_m(+180 deg) = " +
                     format_value(moment[n - 1]) + " differ; they are the same attitude");
  }
  return PeriodicSpline(alpha.head(n - 1), moment.head(n - 1), 2 * pi, FitTarget::linear);
}

// Basis values and weights at t, turned into the moments of the nonlinear equation.
struct Rhs {
  const PitchModel& model;
  const MomentCurve* curve;
};

void nonlinear_rhs(double t, const double* y, double* ydot, void* user) {
  const Rhs& r = *static_cast<const Rhs*>(user);
  ydot[0] = y[1];
  ydot[1] = nonlinear_acceleration(r.model, r.curve, t, y[0], y[1]).total();
}

}  // namespace

MomentCurve::MomentCurve(const Eigen::Ref<const Eigen::ArrayXd>& alpha, const Eigen::Ref<const Eigen::ArrayXd>& moment)
    : alpha_(alpha), moment_(moment), spline_(make_curve_spline(alpha, moment)) {}

double MomentCurve::value(double alpha) const { return spline_.value(alpha); }

double MomentCurve::slope(double alpha) const {
  double f, df, d2f;
  spline_.evaluate(alpha, f, df, d2f);
  return df;
}

MomentCurve plate_moment_curve(double cma) {
  require_finite(cma, "plate moment curve C_ma [-]");
  constexpr int kSamples = 721;  // -180 to 180 deg every 0.5 deg
  const Eigen::ArrayXd alpha = Eigen::ArrayXd::LinSpaced(kSamples, -pi, pi);
  const Eigen::ArrayXd moment = cma * alpha.sin() * alpha.cos().max(0.0);
  return MomentCurve(alpha, moment);
}

std::string to_string(MomentModel model) { return model == MomentModel::curve ? "curve" : "small_angle"; }

std::string to_string(PitchMotion motion) {
  switch (motion) {
    case PitchMotion::librates: return "librates";
    case PitchMotion::tumbles: return "tumbles";
    case PitchMotion::other_attitude: return "other_attitude";
  }
  return "?";
}

NonlinearAcceleration nonlinear_acceleration(const PitchModel& model, const MomentCurve* curve, double t,
                                             double alpha, double alpha_rate, NonlinearSlopes* slopes) {
  double v[kMaxBasis];
  model.basis().evaluate(t, v);
  return nonlinear_acceleration_from_basis(model, curve, v, alpha, alpha_rate, slopes);
}

NonlinearAcceleration nonlinear_acceleration_from_basis(const PitchModel& model, const MomentCurve* curve,
                                                        const double* v, double alpha, double alpha_rate,
                                                        NonlinearSlopes* slopes) {
  if (model.forcing() != Forcing::kepler) {
    throw InputError("nonlinear pitch needs the kepler forcing (alpha = psi - phi_v), got forcing '" +
                     to_string(model.forcing()) + "'");
  }
  using B = OrbitBasis;
  const ModelWeights& w = model.weights();
  const int n = model.basis().size();
  NonlinearAcceleration a{};
  double aero_slope;
  if (curve != nullptr) {
    // q S l / J = (2 A s / l) rho v^2: the linear model's M_a without its C_ma.
    const double scale = 2 * model.area_factor() * model.density_scale() / model.vehicle().reference_length;
    a.aero = scale * v[B::P] * curve->value(alpha);
    aero_slope = slopes != nullptr ? scale * v[B::P] * curve->slope(alpha) : 0.0;
  } else {
    aero_slope = weighted_sum(w.alpha_moment, v, n);
    a.aero = aero_slope * alpha;
  }
  // M_q psi' with psi' = alpha' + phi_v'; Q phi_v' is a basis function of its own.
  const double damping = weighted_sum(w.pitch_rate_moment, v, n) + weighted_sum(w.alpha_rate_moment, v, n);
  a.damping = damping * alpha_rate + w.pitch_rate_moment[B::Q] * v[B::Q_phi_rate];
  // (3 sigma / 2)(mu / r^3) sin(2 alpha - 2 gamma) expanded over G = (mu/r^3) cos 2 gamma and
  // H = (mu/r^3) sin 2 gamma, whose weights are k_g = 3 sigma G and f_g = -(3 sigma / 2) H.
  const double k_g = weighted_sum(w.gravity_stiffness, v, n), f_g = weighted_sum(w.gravity_forcing, v, n);
  const double s2 = std::sin(2 * alpha), c2 = std::cos(2 * alpha);
  a.gravity = 0.5 * k_g * s2 + f_g * c2;
  a.kinematic = v[B::theta_kepler];
  if (slopes != nullptr) slopes->alpha = aero_slope + k_g * c2 - 2 * f_g * s2, slopes->rate = damping;
  return a;
}

NonlinearPitchHistory simulate_nonlinear(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                         const std::optional<MomentCurve>& curve, int points_per_orbit,
                                         const IntegratorOptions& options) {
  require_finite(alpha0, "initial angle of attack alpha0 [rad]");
  require_finite(alpha_rate0, "initial rate alpha_rate0 [rad/s]");
  validate(options);
  const double period = model.period();
  const Eigen::ArrayXd times = orbit_time_grid(period, orbits, points_per_orbit);
  const MomentCurve* c = curve ? &*curve : nullptr;
  nonlinear_acceleration(model, c, times[0], alpha0, alpha_rate0);  // the model's forcing, before CVODE starts
  Rhs rhs{model, c};
  const PitchHistory history = detail::integrate_history(&nonlinear_rhs, &rhs, alpha0, alpha_rate0, times, options);
  const Eigen::Index n = times.size();
  NonlinearPitchHistory h;
  h.time = history.time;
  h.alpha = history.alpha;
  h.alpha_rate = history.alpha_rate;
  h.stats = history.stats;
  h.moment_model = c ? MomentModel::curve : MomentModel::small_angle;
  h.max_abs_alpha = h.alpha.abs().maxCoeff();
  h.full_turns = std::lround(h.alpha[n - 1] / (2 * pi)) - std::lround(alpha0 / (2 * pi));
  // The last orbit's samples (all of them when the run is shorter than one orbit).
  const double from = times[n - 1] - period * (1 - 1e-9);
  double lo = h.alpha[n - 1], hi = h.alpha[n - 1];
  for (Eigen::Index i = n - 1; i >= 0 && times[i] >= from; --i) lo = std::min(lo, h.alpha[i]), hi = std::max(hi, h.alpha[i]);
  h.final_centre = 0.5 * (lo + hi);
  if (h.max_abs_alpha >= pi) {
    h.motion = PitchMotion::tumbles;
  } else {
    h.motion = std::abs(h.final_centre) < pi / 4 ? PitchMotion::librates : PitchMotion::other_attitude;
  }
  return h;
}

}  // namespace dipte
