#pragma once
/// The nonlinear (large-angle) pitch equation (docs/model.md, "Beyond small angles"):
///   J psi'' = q S l C_m(alpha) + J M_q psi' + J M_adot alpha' + M_gg,   alpha = psi - phi_v,
/// q = rho v^2 / 2, M_gg = (3 mu / (2 r^3)) (I_zz - I_xx) sin(2 (alpha - gamma)), the damping
/// moments M_q, M_adot those of the linear model. Integrated by SUNDIALS CVODE like the linear
/// pitch history, with the motion classified (libration about the flow, tumbling, another
/// attitude). SI units; angles in rad.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dipte/integrator.hpp"
#include "dipte/model.hpp"
#include "dipte/periodic_spline.hpp"
#include "dipte/pitch.hpp"

namespace dipte {

/// A pitch-moment curve C_m(alpha) over the full circle, interpolated periodically (a C2
/// periodic cubic spline through the samples, exact at them).
class MomentCurve {
 public:
  /// alpha [rad] strictly increasing from -pi to +pi (both ends, within 1e-9 rad: the aero
  /// database's [-180, 180] deg grid), at least 4 samples; C_m [-] finite, equal at the two
  /// ends (same attitude) within 1e-9 of max |C_m|. Throws InputError otherwise.
  MomentCurve(const Eigen::Ref<const Eigen::ArrayXd>& alpha, const Eigen::Ref<const Eigen::ArrayXd>& moment);
  double value(double alpha) const;  ///< C_m [-] at any alpha [rad]
  double slope(double alpha) const;  ///< dC_m / dalpha [1/rad]
  const Eigen::ArrayXd& alpha() const { return alpha_; }
  const Eigen::ArrayXd& moment() const { return moment_; }

 private:
  Eigen::ArrayXd alpha_, moment_;
  PeriodicSpline spline_;
};

/// C_m = C_ma sin alpha max(cos alpha, 0) over the full circle, sampled every 0.5 deg: a flat
/// plate behind the centre of mass in free-molecular flow (its moment is C_ma alpha at small
/// alpha, and nothing once the plate is in the wake, |alpha| > 90 deg). C_ma [-] finite.
MomentCurve plate_moment_curve(double cma);

/// Which aerodynamic moment the nonlinear equation used.
enum class MomentModel {
  curve,        ///< C_m(alpha) from a MomentCurve
  small_angle,  ///< C_m = C_ma alpha (no curve given)
};
std::string to_string(MomentModel model);  ///< "curve" or "small_angle"

/// What the vehicle did.
enum class PitchMotion {
  librates,        ///< |alpha| < pi throughout, the last orbit's motion centred within pi/4 of the flow
  tumbles,         ///< alpha passed +-pi (a full turn relative to the flow) at least once
  other_attitude,  ///< |alpha| < pi throughout, the last orbit centred >= pi/4 from the flow (e.g. radial)
};
std::string to_string(PitchMotion motion);  ///< "librates", "tumbles" or "other_attitude"

/// A nonlinear pitch history on the uniform grid of orbit_time_grid and its classification.
struct NonlinearPitchHistory {
  Eigen::ArrayXd time;        ///< t [s] from apogee
  Eigen::ArrayXd alpha;       ///< angle of attack [rad], continuous (unwrapped)
  Eigen::ArrayXd alpha_rate;  ///< d alpha / dt [rad/s]
  PitchMotion motion = PitchMotion::librates;
  /// Net full turns relative to the flow: round(alpha_end / 2 pi) - round(alpha_0 / 2 pi) [-]
  /// (signed; the net number of passes through odd multiples of pi).
  long full_turns = 0;
  double max_abs_alpha = 0;   ///< max |alpha| over the grid [rad]
  double final_centre = 0;    ///< (max + min) / 2 of alpha over the last orbit's samples [rad]
  MomentModel moment_model = MomentModel::small_angle;
  IntegratorStats stats;
};

/// Right-hand side of the nonlinear equation, split by moment, at time t [s] for alpha [rad] and
/// alpha' [rad/s]; every term divided by J [rad/s^2]. alpha'' = aero + damping + gravity + kinematic.
struct NonlinearAcceleration {
  double aero;       ///< q S l C_m(alpha) / J
  double damping;    ///< M_q psi' + M_adot alpha', psi' = alpha' + phi_v'
  double gravity;    ///< M_gg / J = (k_g / 2) sin 2 alpha + f_g cos 2 alpha (0 when the model has it off)
  double kinematic;  ///< -phi_v'' (the kepler forcing)
  double total() const { return aero + damping + gravity + kinematic; }
};
/// The partial derivatives of alpha'' = total(): the variational equation's coefficients.
struct NonlinearSlopes {
  double alpha;  ///< d alpha'' / d alpha [1/s^2]: aerodynamic and gravity-gradient stiffness at alpha
  double rate;   ///< d alpha'' / d alpha' [1/s]: the damping d(t) of the linear model
};
/// Throws InputError unless the model's forcing is kepler (alpha = psi - phi_v defines the
/// equation; the paper's forcing and none are linear-model variants only). With `slopes`, also
/// its partial derivatives at the same point, from the same basis values.
NonlinearAcceleration nonlinear_acceleration(const PitchModel& model, const MomentCurve* curve, double t,
                                             double alpha, double alpha_rate, NonlinearSlopes* slopes = nullptr);
/// The same from the model's basis values at t (model.basis().evaluate(t, basis_values)),
/// for callers that tabulate them once (the periodic motion's fast path).
NonlinearAcceleration nonlinear_acceleration_from_basis(const PitchModel& model, const MomentCurve* curve,
                                                        const double* basis_values, double alpha, double alpha_rate,
                                                        NonlinearSlopes* slopes = nullptr);

/// Integrates from t = 0 (apogee) with alpha(0) = alpha0 [rad], alpha'(0) = alpha_rate0 [rad/s]
/// over `orbits` periods (> 0), `points_per_orbit` (>= 4) samples per orbit. Without a curve,
/// C_m = C_ma alpha. The damping is always M_q psi' (the linear model with rate_coupling);
/// the model's forcing must be kepler. The vehicle, coefficients, density scale and the
/// gravity-gradient switch come from the model.
NonlinearPitchHistory simulate_nonlinear(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                         const std::optional<MomentCurve>& curve = std::nullopt,
                                         int points_per_orbit = default_points_per_orbit, const IntegratorOptions& options = {});

/// The finite-time Lyapunov exponent (FTLE) of a nonlinear run (docs/model.md, "Chaotic
/// motion"): the variational equation delta'' = (d alpha''/d alpha) delta + (d alpha''/d alpha')
/// delta' integrated beside the motion, from delta(0) = (1 rad, 0), its norm
/// |delta| = sqrt(delta_alpha^2 + (delta_alpha' / n)^2) (n = 2 pi / T: a rate weighed as the
/// angle it turns in 1/n) renormalised to 1 at every orbit's end.
struct NonlinearLyapunov {
  double exponent_per_orbit = 0;   ///< lambda = ln(|delta(t_end)| / |delta(0)|) / (t_end / T) [1/orbit]
  double exponent_per_second = 0;  ///< lambda / T [1/s]
  double orbits = 0;               ///< run length t_end / T [orbits]
  double period = 0;               ///< T [s]
  Eigen::ArrayXd end_orbits;       ///< t_j / T at each orbit's end (the last one may be a fraction) [orbits]
  Eigen::ArrayXd log_growth;       ///< ln(|delta(t_j)| / |delta(0)|) at those times [-]
  IntegratorStats stats;
};

/// The FTLE of the run simulate_nonlinear makes from the same arguments (the motion integrated
/// with its tangent, in one CVODE error control: the same motion to within the tolerance).
NonlinearLyapunov nonlinear_lyapunov(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                     const std::optional<MomentCurve>& curve = std::nullopt,
                                     const IntegratorOptions& options = {});

/// How the predictability of a nonlinear run is judged.
struct PredictabilityOptions {
  double uncertainty = 1e-10;     ///< delta_0 [rad]: the initial uncertainty (the default rtol on a 1 rad angle)
  double threshold = 1.0;         ///< Delta [rad]: the separation at which a run has lost its prediction
  double tolerance_ratio = 100;   ///< the second run integrates at rtol / ratio and atol / ratio (> 1)
  /// A regular motion's tangent grows at most linearly, |delta(t)| <= C t / T: growth beyond
  /// regular_growth * t / T (> 1) [-] is taken as a clearly positive exponent.
  double regular_growth = 1e3;
};
/// Throws InputError unless uncertainty and threshold are > 0 and finite, uncertainty < threshold,
/// ratio > 1 and regular_growth > 1.
void validate(const PredictabilityOptions& options);

/// The FTLE, the predictability horizon it implies and the horizon measured by two runs.
struct Predictability {
  NonlinearLyapunov lyapunov;
  PredictabilityOptions options;
  /// ln(Delta / delta_0) / lambda [orbits]: when an uncertainty delta_0 has grown to Delta;
  /// +infinity when lambda <= 0.
  double horizon_orbits = 0;
  double horizon_s = 0;  ///< the same [s]
  /// First output time where the runs at rtol and rtol / ratio differ in alpha by more than
  /// Delta [orbits]; +infinity when they never do within the run.
  double separation_orbits = 0;
  double max_separation = 0;  ///< max |alpha_1 - alpha_2| over the run [rad]
  /// The exponent is clearly positive, ln|delta(t_end)| > ln(regular_growth * max(t_end / T, 1))
  /// (a regular motion's lambda decays like ln(t) / t), or the two runs separate within the run.
  bool chaotic = false;
  /// horizon_orbits < orbits or separation_orbits finite: the run's own figures (turns, max
  /// |alpha|, final alpha) are not reproducible and are replaced by the ensemble's.
  bool beyond_horizon = false;
};

/// The FTLE of the run (nonlinear_lyapunov), its horizon, and the runs of simulate_nonlinear at
/// options and at rtol / ratio, atol / ratio compared on the output grid.
Predictability nonlinear_predictability(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                        const std::optional<MomentCurve>& curve = std::nullopt,
                                        int points_per_orbit = default_points_per_orbit, const IntegratorOptions& options = {},
                                        const PredictabilityOptions& predictability = {});

/// The five-number summary of a sample (quartiles interpolated linearly between order
/// statistics, as numpy.quantile's default).
struct FiveNumberSummary {
  double min = 0, lower_quartile = 0, median = 0, upper_quartile = 0, max = 0;
};
/// Throws InputError on an empty sample.
FiveNumberSummary five_number_summary(const Eigen::Ref<const Eigen::ArrayXd>& sample);

/// Which runs form the ensemble: alpha0 + i * step for i = 0..perturbations-1, each at every
/// rtol (atol scaled with it: atol_j = options.atol rtol_j / options.rtol).
struct EnsembleOptions {
  int perturbations = 3;                            ///< initial angles per tolerance (>= 1)
  double perturbation_step = 1e-9;                  ///< [rad] (finite)
  std::vector<double> rtols = {1e-9, 1e-10, 1e-11, 1e-12};  ///< (each > 0)
};
void validate(const EnsembleOptions& options);  ///< throws InputError

/// The runs of an ensemble and the distribution of their figures.
struct NonlinearEnsemble {
  EnsembleOptions options;       ///< the members' definition
  Eigen::ArrayXd alpha0;         ///< each member's alpha(0) [rad]
  Eigen::ArrayXd rtol;           ///< each member's rtol [-]
  Eigen::ArrayXd full_turns;     ///< net full turns relative to the flow (signed) [-]
  Eigen::ArrayXd max_abs_alpha;  ///< [rad]
  Eigen::ArrayXd final_alpha;    ///< alpha at the run's end, unwrapped [rad]
  long tumbling = 0;             ///< members whose motion is tumbles
  FiveNumberSummary turns, max_abs, final;  ///< of full_turns [-], max_abs_alpha [rad], final_alpha [rad]
  long steps = 0;                ///< CVODE steps over all members
};

/// simulate_nonlinear for every member (serially: one run's cost times the member count).
NonlinearEnsemble nonlinear_ensemble(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                     const std::optional<MomentCurve>& curve = std::nullopt,
                                     int points_per_orbit = default_points_per_orbit, const IntegratorOptions& options = {},
                                     const EnsembleOptions& ensemble = {});

/// A nonlinear run judged: its predictability, and for a chaotic one the ensemble whose
/// distribution replaces the single run's figures.
struct NonlinearAssessment {
  Predictability predictability;
  std::optional<NonlinearEnsemble> ensemble;  ///< only when chaotic (or with always_ensemble)
};
/// The run of simulate_nonlinear with these arguments, judged. `always_ensemble`: the ensemble
/// also for a regular run.
NonlinearAssessment assess_nonlinear(const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
                                     const std::optional<MomentCurve>& curve = std::nullopt,
                                     int points_per_orbit = default_points_per_orbit, const IntegratorOptions& options = {},
                                     const PredictabilityOptions& predictability = {},
                                     const EnsembleOptions& ensemble = {}, bool always_ensemble = false);

}  // namespace dipte
