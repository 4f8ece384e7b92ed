#pragma once
/// Continuation of the forced periodic motion in a model parameter (docs/model.md,
/// "Continuation of the periodic motion"): pseudo-arclength continuation of the fixed point
/// x = X(T; x, p) of the one-period map, on the periodic motion's fast path, with folds (a
/// multiplier through +1, where the branch turns back) and period doublings (through -1)
/// located on the branch.
#include <optional>
#include <string>
#include <vector>

#include "dipte/family.hpp"
#include "dipte/floquet.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"
#include "dipte/periodic_motion.hpp"

namespace dipte {

struct ContinuationOptions {
  /// Arclength steps in scaled units (alpha [rad], alpha' T / (2 pi) [rad] and the parameter
  /// over |stop - start|): the first, the smallest before giving up, the largest.
  double step = 0.02;
  double min_step = 1e-5;
  double max_step = 0.1;
  int max_points = 400;
  /// The branch ends where the motion's max |alpha| exceeds this [rad]: beyond, it is no
  /// libration near alpha = 0 (and the moment curve C_ma alpha no model of the vehicle).
  double max_amplitude = pi / 2;
  /// Shooting: tolerance, iterations, the fast path's grid (its `fast` must be true).
  PeriodicMotionOptions motion{};
};

/// The periodic motion at one point of the branch.
struct ContinuationPoint {
  double parameter;        ///< p [the parameter's unit]
  double alpha0;           ///< alpha(0) on the motion [rad]
  double alpha_rate0;      ///< alpha'(0) [rad/s]
  double max_abs_alpha;    ///< max |alpha| over the step ends of one period [rad]
  FloquetResult floquet;   ///< about the motion (h grid, not extrapolated)
};

struct Bifurcation {
  /// fold: a multiplier through +1 where the branch turns back in p; branch_point: through +1
  /// with p going on (another branch of periodic motions crosses it, as at a pitchfork);
  /// period_doubling: through -1.
  enum Kind { fold, branch_point, period_doubling };
  Kind kind;
  double parameter;  ///< where the test function (det(Phi_D - I), det(Phi_D + I)) vanishes, interpolated [unit]
  double alpha0;     ///< alpha(0) there [rad]
  int after;         ///< between points `after` and `after` + 1
};
std::string to_string(Bifurcation::Kind kind);  ///< "fold", "branch_point" or "period_doubling"

struct Continuation {
  std::string parameter;                ///< the registry name
  std::vector<ContinuationPoint> points;
  std::vector<Bifurcation> bifurcations;
  bool reached_stop = false;  ///< the branch reached the stop value
  std::string stopped;        ///< why it ended ("reached the stop value", "lost the branch at ...", ...)
};

/// From the periodic motion at p = start (found by periodic_motion) towards p = stop.
/// `parameter` must be a registry parameter that does not re-tabulate the functions of time
/// (not an orbit parameter: InputError). The spec's forcing must be kepler.
Continuation continue_periodic_motion(const ModelSpec& spec, const std::string& parameter, double start, double stop,
                                      const std::optional<MomentCurve>& curve = std::nullopt,
                                      const ContinuationOptions& options = {});

/// A forced oscillator over any family of periodic coefficients (docs/model.md, "Continuation
/// of the periodic motion"): with d, k and f the family's damping, stiffness and forcing at
/// the parameter's value (Mathieu's: d = 0, k = -(a - 2 q cos 2t), f = 0),
///   alpha'' = d(t) alpha' + k(t) s(alpha) + f(t) + forcing cos(2 pi harmonic t / T),
/// s(alpha) = sin alpha ("sine", a pendulum) or alpha ("linear").
struct ForcedOscillator {
  std::string nonlinearity = "sine";
  double forcing = 0;  ///< amplitude [rad / (time unit)^2]
  int harmonic = 1;    ///< of the period T [-], >= 0 (0: a constant forcing)
};

/// The same continuation for a ForcedOscillator of a family, in one of its parameters that
/// keeps the basis (a and q for Mathieu's). InputError for an unknown or re-tabulating
/// parameter, an unknown nonlinearity, a forcing not finite or a negative harmonic.
Continuation continue_periodic_motion(const SystemFamily& family, const std::string& parameter, double start,
                                      double stop, const ForcedOscillator& oscillator,
                                      const ContinuationOptions& options = {});

}  // namespace dipte
