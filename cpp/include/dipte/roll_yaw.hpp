#pragma once
/// The linear roll-yaw model and its Floquet verdict (docs/model.md, "Roll and yaw"): the state
/// (phi, psi, phi', psi') [rad, rad, rad/s, rad/s] about roll = yaw = 0 with a reference pitch
/// motion (the forced periodic motion of periodic_motion.hpp, or alpha = 0 as a labelled
/// comparison), x' = A(t) x over one orbit, its 4 x 4 monodromy and the roll-yaw class. The
/// model reads the pitch model's basis functions (OrbitBasis) and vehicle; the physics of the
/// roll-yaw terms is written once, in roll_yaw_matrix.
#include <array>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dipte/choice.hpp"
#include "dipte/integrator.hpp"
#include "dipte/model.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/floquet.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/periodic_motion.hpp"
#include "dipte/sweep.hpp"

namespace dipte {

/// The pitch motion the roll-yaw equations are linearised about.
enum class RollYawReference {
  periodic_motion,  ///< the forced T-periodic pitch (Newton shooting; needs the kepler forcing)
  alpha_zero,       ///< alpha = 0: a comparison only, not a motion of a forced vehicle
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<RollYawReference>& roll_yaw_reference_choices();
RollYawReference parse_roll_yaw_reference(const std::string& name);
std::string to_string(RollYawReference reference);
std::string reference_label(RollYawReference reference);               ///< "periodic motion" or "alpha = 0"

/// The roll-yaw class of a 4 x 4 monodromy (docs/model.md, "Roll and yaw: classes").
enum class RollYawClass {
  stable,                 ///< four distinct multipliers on the unit circle
  neutral,                ///< +1 or -1 repeated (a drifting roll), no multiplier outside the circle
  unstable,               ///< a multiplier outside the unit circle
  asymptotically_stable,  ///< every multiplier inside the unit circle (damping)
  boundary,               ///< on the unit circle within the tolerance, neither of the above decided
};
/// The classes' names in the order of their codes (RollYawChart::classes; dipte/choice.hpp).
const ChoiceTable<RollYawClass>& roll_yaw_class_choices();
std::string to_string(RollYawClass c);

/// The roll-yaw terms per unit basis function (from validated inputs), I_xx and I_zz divided out.
struct RollYawTerms {
  double k_roll;         ///< k_R = (I_yy - I_zz) / I_xx [-]
  double k_yaw;          ///< k_Y = (I_yy - I_xx) / I_zz [-]
  double gravity_roll;   ///< 3 (I_zz - I_yy) / I_xx [-] (0 with the gravity gradient off)
  double gravity_yaw;    ///< 3 (I_yy - I_xx) / I_zz [-] (0 with the gravity gradient off)
  double roll_beta;      ///< S l s C_lbeta / (2 I_xx) on P = rho V^2 [m^3/kg]
  double roll_p;         ///< S l^2 s C_lp / (4 I_xx) on Q = rho V [m^2/kg]
  double roll_r;         ///< S l^2 s C_lr / (4 I_xx) [m^2/kg]
  double yaw_beta;       ///< S l s C_nbeta / (2 I_zz) [m^3/kg]
  double yaw_p;          ///< S l^2 s C_np / (4 I_zz) [m^2/kg]
  double yaw_r;          ///< S l^2 s C_nr / (4 I_zz) [m^2/kg]
};
/// Throws InputError naming the key and value for an inertia set that is not a rigid body's,
/// a lateral derivative that is not finite or a term that overflows.
RollYawTerms roll_yaw_terms(const Vehicle& vehicle, const AeroCoefficients& coefficients, const ModelOptions& options);

/// What A(t) needs at one time besides the terms: the OrbitBasis values f, the flow direction's
/// rate phi_rel' [rad/s], the air's in-plane turn rate W = omega_E cos i [rad/s] (0 in still air)
/// and the reference pitch alpha [rad], alpha' [rad/s], alpha'' [rad/s^2].
struct RollYawState {
  const double* basis;
  double flow_rate;
  double air_turn_rate;
  double alpha, alpha_rate, alpha_accel;
};
/// A(t) of x' = A x, x = (phi, psi, phi', psi') (docs/model.md, "Roll and yaw").
Eigen::Matrix4d roll_yaw_matrix(const RollYawTerms& terms, const RollYawState& state);

/// A(t) of the model (its terms, basis and environment at t [s]) about a reference pitch alpha
/// [rad], alpha' [rad/s], alpha'' [rad/s^2]: what both paths integrate, for independent checks.
Eigen::Matrix4d roll_yaw_matrix_at(const PitchModel& model, double t, double alpha = 0, double alpha_rate = 0,
                                   double alpha_accel = 0);

/// (c1, c2, c3, c4) of det(lambda I - M) = lambda^4 - c1 lambda^3 + c2 lambda^2 - c3 lambda + c4:
/// the trace, the sums of the principal 2 x 2 and 3 x 3 minors, the determinant.
std::array<double, 4> roll_yaw_invariants(const Eigen::Matrix4d& M);

/// The classification of a monodromy from its invariants (docs/model.md, "Roll and yaw: classes").
struct RollYawSpectrum {
  RollYawClass classification;
  std::array<std::complex<double>, 4> multipliers;  ///< eigenvalues of the monodromy, by decreasing modulus
  double spectral_radius;                           ///< max |lambda|
  std::array<double, 4> invariants;  ///< c1 = trace, c2 = sum of principal 2 x 2 minors, c3 (3 x 3), c4 = det
  double tolerance;                  ///< tau, the invariants' tolerance used [-]
  int repeated = 0;                  ///< +1 or -1 when that multiplier is repeated within tau, else 0
};
/// `error_estimate` e bounds the monodromy's entries' error (max over entries). With
/// invariant_error >= 0 (the invariants' own error estimate, e.g. their change against a looser
/// integration) tau = max(boundary_tolerance, 10 invariant_error); else tau =
/// max(boundary_tolerance, 160 e (1 + ||M||_inf)^3), ten times the first-order bound from e.
RollYawSpectrum roll_yaw_spectrum(const Eigen::Matrix4d& monodromy, double error_estimate,
                                  double boundary_tolerance = default_boundary_tolerance, double invariant_error = -1);

struct RollYawOptions {
  RollYawReference reference = RollYawReference::periodic_motion;
  /// cvode (a point's default): CVODE, the error estimate from a 100x looser run; fast: sixth-
  /// order Magnus steps for the 4 x 4 system on a fixed grid, the reference pitch integrated on
  /// the same grid, Richardson's estimate from the 2h grid (docs/model.md, "Roll and yaw: fast path").
  SweepPath path = SweepPath::cvode;
  /// The fast path's grid: phase advance theta [rad] per step of the roll-yaw (and the
  /// reference pitch's variational) equation, at least min_steps a period; error_estimate
  /// must be true (the class needs the estimate).
  FastOptions fast{0.1, 64, true};
  int threads = 0;  ///< a chart's OpenMP threads (0: OpenMP's default); cells are independent
  /// CVODE for the monodromy; a second run at 100 rtol, 100 atol gives the error estimate.
  IntegratorOptions integrator{Method::adams, 1e-11, 1e-13, 100000};
  double boundary_tolerance = default_boundary_tolerance;  ///< tau's floor (as every Floquet result's)
  PeriodicMotionOptions motion{};    ///< how the periodic pitch is found
};

struct RollYawResult {
  Eigen::Matrix4d monodromy;
  RollYawSpectrum spectrum;
  /// max entry |M - M_loose| against the 100x looser run, with the rates in rad per T / (2 pi) [-]
  /// (M scaled by diag(1, 1, 2 pi / T, 2 pi / T): the matrix the invariants are taken of)
  double error_estimate;
  /// max_k |c_k - c_k,loose|, the invariants' change against the looser run [-]: tau is 10 times it
  double invariant_error;
  double damping_integral;   ///< int_0^T tr A dt [-] (Liouville: det M = exp of it)
  double det_error;          ///< |det M / exp(int tr A) - 1|
  RollYawReference reference;
  bool reference_converged;  ///< the periodic motion converged (true for alpha = 0)
  double reference_alpha0;   ///< alpha(0) of the reference [rad]
  double reference_alpha_rate0;  ///< alpha'(0) [rad/s]
  /// max |alpha_ref| over the periodic motion's samples [rad] (in a fast chart's cells, which do
  /// not report it: over the step ends)
  double reference_max_abs_alpha;
  double period;             ///< T [s]
  IntegratorStats stats;     ///< CVODE's, the tight run (zero on the fast path)
  SweepPath path = SweepPath::cvode;  ///< how the monodromy was computed
  long steps = 0;            ///< the fast path's steps a period (0 on the CVODE path)
};

/// The roll-yaw Floquet analysis of a pitch model (its source, vehicle, coefficients, torques).
/// Throws InputError for bad inputs (the message names the key and value), for the periodic
/// reference with a forcing other than kepler, and ConvergenceError when the periodic pitch does
/// not converge (no periodic motion near alpha = 0: the vehicle does not librate about the flow).
RollYawResult roll_yaw_floquet(const PitchModel& model, const std::optional<MomentCurve>& curve = std::nullopt,
                               const RollYawOptions& options = {});

/// The fast path of roll_yaw_floquet (whatever options.path says; roll_yaw_floquet calls it for
/// path fast): the 4 x 4 monodromy by sixth-order Magnus steps (the pitch fast path's scheme,
/// for a general linear system), extrapolated from the h and 2h grids, error_estimate
/// Richardson's 2 max |M_h - M_2h| / 63 over the scaled entries, invariant_error the same of
/// the invariants.
RollYawResult roll_yaw_floquet_fast(const PitchModel& model, const std::optional<MomentCurve>& curve = std::nullopt,
                                    const RollYawOptions& options = {});

/// The options of a roll-yaw chart by default: those of a point on the fast path.
RollYawOptions roll_yaw_chart_options();

/// The roll-yaw class over a grid of registry parameters (options.path: the fast path by
/// default, or CVODE), the first axis the slowest. Each cell's parameters are set in the
/// registry's order, as a pitch chart's are, and the cell's model built from the spec (an orbit
/// axis re-tabulates). Cells are spread over options.threads (OpenMP), each computed alone:
/// the chart is bit-identical for any thread count. Interrupts (interrupt.hpp) are checked
/// after every cell; progress (in cells) as a pitch chart's.
struct RollYawChart {
  std::vector<SweepAxis> axes;
  RollYawReference reference;
  /// RollYawClass as an int (stable 0, neutral 1, unstable 2, asymptotically_stable 3, boundary 4),
  /// or -1 where the periodic reference does not exist (no periodic pitch near alpha = 0).
  std::vector<int> classes;
  std::vector<double> spectral_radius;  ///< max |lambda| [-] (NaN where the class is -1)
  std::vector<double> error_estimate;   ///< the monodromy's (NaN where the class is -1)
  SweepPath path = SweepPath::fast;     ///< how the cells' monodromies were computed
  long steps_per_period = 0;            ///< the fast path's largest grid over the cells (0: CVODE)
  double seconds = 0;                   ///< wall time
};
RollYawChart roll_yaw_chart(const ModelSpec& spec, const std::vector<SweepAxis>& axes,
                            const std::optional<MomentCurve>& curve = std::nullopt,
                            const RollYawOptions& options = roll_yaw_chart_options(), const Progress& progress = {});

}  // namespace dipte
