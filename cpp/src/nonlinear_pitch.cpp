#include "dipte/nonlinear_pitch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "detail/pitch_history.hpp"
#include "detail/cvode.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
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

// The motion (alpha, alpha') and its tangent (delta, delta').
void tangent_rhs(double t, const double* y, double* ydot, void* user) {
  const Rhs& r = *static_cast<const Rhs*>(user);
  NonlinearSlopes s;
  ydot[0] = y[1];
  ydot[1] = nonlinear_acceleration(r.model, r.curve, t, y[0], y[1], &s).total();
  ydot[2] = y[3];
  ydot[3] = s.alpha * y[2] + s.rate * y[3];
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
    const double scale = aero_stiffness(model.vehicle(), model.density_scale(), 1.0);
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


NonlinearLyapunov nonlinear_lyapunov(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                     const std::optional<MomentCurve>& curve, const IntegratorOptions& options) {
  require_finite(alpha0, "initial angle of attack alpha0 [rad]");
  require_finite(alpha_rate0, "initial rate alpha_rate0 [rad/s]");
  require_positive(orbits, "number of orbits");
  validate(options);
  const double period = model.period(), n = 2 * pi / period;
  const MomentCurve* c = curve ? &*curve : nullptr;
  nonlinear_acceleration(model, c, 0, alpha0, alpha_rate0);  // the model's forcing, before CVODE starts
  Rhs rhs{model, c};
  detail::Cvode cvode(4, options, &tangent_rhs, &rhs);
  // Orbit ends, the last one at the run's end (1e-9: a whole number of orbits stays whole).
  const auto ends = static_cast<Eigen::Index>(std::ceil(orbits - 1e-9));
  NonlinearLyapunov l;
  l.orbits = orbits, l.period = period;
  l.end_orbits.resize(ends), l.log_growth.resize(ends);
  double y[4] = {alpha0, alpha_rate0, 1, 0}, log_growth = 0, t = 0;
  for (Eigen::Index j = 0; j < ends; ++j) {
    check_interrupt("Lyapunov exponent");
    cvode.reset(t, y);
    const double start = t, end_orbit = std::min(static_cast<double>(j + 1), orbits);
    t = end_orbit * period;
    // In 400 parts, as simulate_nonlinear's default output grid: max_steps is a budget between
    // two output times, and a fast tumble needs far more than 1e5 steps an orbit at rtol 1e-12.
    constexpr int kParts = 400;
    for (int k = 1; k < kParts; ++k) cvode.advance(start + (t - start) * k / kParts, y);
    cvode.advance(t, y);
    // CVodeReInit zeroes CVODE's counters: each orbit's are added up.
    const IntegratorStats orbit = cvode.stats();
    l.stats.steps += orbit.steps, l.stats.rhs_evaluations += orbit.rhs_evaluations;
    l.stats.error_test_failures += orbit.error_test_failures;
    l.stats.nonlinear_iterations += orbit.nonlinear_iterations;
    l.stats.nonlinear_convergence_failures += orbit.nonlinear_convergence_failures;
    const double norm = std::hypot(y[2], y[3] / n);
    if (!(norm > 0) || !std::isfinite(norm)) {
      throw SolverError("Lyapunov exponent: the tangent's norm is " + format_value(norm) + " at t = " +
                        format_value(t) + " s");
    }
    // Renormalised: the tangent stays O(1), far from overflow, whatever the exponent.
    log_growth += std::log(norm);
    y[2] /= norm, y[3] /= norm;
    l.end_orbits[j] = end_orbit, l.log_growth[j] = log_growth;
  }
  l.exponent_per_orbit = log_growth / orbits;
  l.exponent_per_second = l.exponent_per_orbit / period;
  return l;
}

void validate(const PredictabilityOptions& o) {
  require_positive(o.uncertainty, "predictability: uncertainty delta_0 [rad]");
  require_positive(o.threshold, "predictability: threshold Delta [rad]");
  if (!(o.uncertainty < o.threshold)) {
    throw InputError("predictability: the uncertainty " + format_value(o.uncertainty) +
                     " rad must be below the threshold " + format_value(o.threshold) + " rad");
  }
  require_finite(o.tolerance_ratio, "predictability: tolerance ratio [-]");
  if (!(o.tolerance_ratio > 1)) {
    throw InputError("predictability: the tolerance ratio must be > 1, got " + format_value(o.tolerance_ratio));
  }
  require_finite(o.regular_growth, "predictability: regular growth [-]");
  if (!(o.regular_growth > 1)) {
    throw InputError("predictability: the regular growth must be > 1, got " + format_value(o.regular_growth));
  }
}

Predictability nonlinear_predictability(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                        const std::optional<MomentCurve>& curve, int points_per_orbit,
                                        const IntegratorOptions& options, const PredictabilityOptions& o) {
  validate(o);
  Predictability p;
  p.options = o;
  p.lyapunov = nonlinear_lyapunov(model, alpha0, alpha_rate0, orbits, curve, options);
  const double lambda = p.lyapunov.exponent_per_orbit, period = p.lyapunov.period;
  p.horizon_orbits = lambda > 0 ? std::log(o.threshold / o.uncertainty) / lambda
                                : std::numeric_limits<double>::infinity();
  p.horizon_s = p.horizon_orbits * period;
  IntegratorOptions fine = options;
  fine.rtol /= o.tolerance_ratio, fine.atol /= o.tolerance_ratio;
  const NonlinearPitchHistory a = simulate_nonlinear(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, options);
  const NonlinearPitchHistory b = simulate_nonlinear(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, fine);
  const Eigen::ArrayXd gap = (a.alpha - b.alpha).abs();
  p.max_separation = gap.maxCoeff();
  p.separation_orbits = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < gap.size(); ++i) {
    if (gap[i] > o.threshold) {
      p.separation_orbits = a.time[i] / period;
      break;
    }
  }
  const bool separated = std::isfinite(p.separation_orbits);
  const double log_growth = p.lyapunov.log_growth[p.lyapunov.log_growth.size() - 1];
  p.chaotic = log_growth > std::log(o.regular_growth * std::max(orbits, 1.0)) || separated;
  p.beyond_horizon = p.horizon_orbits < orbits || separated;
  return p;
}

FiveNumberSummary five_number_summary(const Eigen::Ref<const Eigen::ArrayXd>& sample) {
  if (sample.size() == 0) throw InputError("distribution of an empty sample");
  std::vector<double> v(sample.data(), sample.data() + sample.size());
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {  // numpy's "linear": position q (n - 1)
    const double x = q * static_cast<double>(v.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(x));
    return i + 1 < v.size() ? v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]) : v[i];
  };
  return {v.front(), at(0.25), at(0.5), at(0.75), v.back()};
}

void validate(const EnsembleOptions& o) {
  if (o.perturbations < 1) {
    throw InputError("ensemble: perturbations must be >= 1, got " + std::to_string(o.perturbations));
  }
  require_finite(o.perturbation_step, "ensemble: perturbation step [rad]");
  if (o.rtols.empty()) throw InputError("ensemble: needs at least one rtol");
  for (std::size_t j = 0; j < o.rtols.size(); ++j) require_positive(o.rtols[j], "ensemble: rtol[" + std::to_string(j) + "]");
}

NonlinearEnsemble nonlinear_ensemble(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                     const std::optional<MomentCurve>& curve, int points_per_orbit,
                                     const IntegratorOptions& options, const EnsembleOptions& o) {
  validate(o);
  validate(options);
  const auto members = static_cast<Eigen::Index>(o.perturbations) * static_cast<Eigen::Index>(o.rtols.size());
  NonlinearEnsemble e;
  e.options = o;
  e.alpha0.resize(members), e.rtol.resize(members), e.full_turns.resize(members);
  e.max_abs_alpha.resize(members), e.final_alpha.resize(members);
  Eigen::Index m = 0;
  for (const double rtol : o.rtols) {
    IntegratorOptions member = options;
    member.rtol = rtol, member.atol = options.atol * rtol / options.rtol;
    for (int i = 0; i < o.perturbations; ++i, ++m) {
      const double start = alpha0 + i * o.perturbation_step;
      const NonlinearPitchHistory h =
          simulate_nonlinear(model, start, alpha_rate0, orbits, curve, points_per_orbit, member);
      e.alpha0[m] = start, e.rtol[m] = rtol;
      e.full_turns[m] = static_cast<double>(h.full_turns);
      e.max_abs_alpha[m] = h.max_abs_alpha;
      e.final_alpha[m] = h.alpha[h.alpha.size() - 1];
      e.tumbling += h.motion == PitchMotion::tumbles;
      e.steps += h.stats.steps;
    }
  }
  e.turns = five_number_summary(e.full_turns), e.max_abs = five_number_summary(e.max_abs_alpha);
  e.final = five_number_summary(e.final_alpha);
  return e;
}

NonlinearAssessment assess_nonlinear(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                     const std::optional<MomentCurve>& curve, int points_per_orbit,
                                     const IntegratorOptions& options, const PredictabilityOptions& predictability,
                                     const EnsembleOptions& ensemble, bool always_ensemble) {
  validate(ensemble);  // before the first run: bad input fails fast
  NonlinearAssessment a;
  a.predictability =
      nonlinear_predictability(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, options, predictability);
  // beyond_horizon implies chaotic (growth by Delta / delta_0 = 1e10 over the run by default).
  if (a.predictability.chaotic || a.predictability.beyond_horizon || always_ensemble) {
    a.ensemble = nonlinear_ensemble(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, options, ensemble);
  }
  return a;
}

}  // namespace dipte
