#pragma once
/// Stability regions along one parameter of a family (any registry parameter of the DiPTE
/// model: C_ma, w, J, sigma, the apogee altitude, ...; Mathieu's a and q): the stability
/// margin of a design point (the ends of the band or instability interval that holds it)
/// and every stable band in a range, found from the lifted rotation number rho
/// (dipte/rotation.hpp), not from a scan of phi (docs/model.md, "Stability regions"):
/// - rho is continuous in the parameter and its band (rho = m, or m < rho < m + 1) changes
///   exactly at a Hill boundary |phi| = 1, so two values in different bands have a boundary
///   between them, however close they are;
/// - where b is affine in the parameter and db/dp has one sign at every node of the
///   tabulation, rho is monotone in it (Sturm comparison): bisection on the band then finds
///   every boundary, with none skipped, and the result is `guaranteed`;
/// - elsewhere (w, J, the orbit, ...) the search steps so that rho changes by at most
///   `max_rotation_step` between samples and bisects each change of band it sees; a band
///   could hide between two samples only where rho is not monotone: `guaranteed` is false.
#include <optional>
#include <string>
#include <vector>

#include "dipte/family.hpp"
#include "dipte/floquet.hpp"
#include "dipte/model.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"
#include "dipte/periodic_motion.hpp"
#include "dipte/roll_yaw.hpp"

namespace dipte {

/// How a margin or a band list is searched.
struct MarginOptions {
  /// Boundaries are bracketed to xtol times the larger of |value| (or |lo|, |hi|) and 1e-300
  /// (absolute xtol at 0) [-]. The report's quick mode loosens this, never the search.
  double xtol = 1e-12;
  /// Where the search is not guaranteed: the largest change of rho between two samples
  /// [half-turns] (0.05: a band must narrow to well under a twentieth of rho's change per
  /// sample to hide).
  double max_rotation_step = 0.05;
  /// At least this many samples over the range where the search is not guaranteed [-].
  int min_samples = 64;
  FastOptions fast{};
};

struct StabilityMargin {
  std::string parameter;               ///< a parameter name of the family (its unit: parameters.hpp)
  double value = 0;                    ///< the design value
  double span = 0;                     ///< searched: value - span to value + span (as far as the values are valid)
  double searched_below = 0;           ///< the lowest value searched (value - span, or the valid range's end)
  double searched_above = 0;           ///< the highest value searched
  double rotation_number = 0;          ///< rho at the design value [half-turns per period]
  std::optional<double> below;         ///< the boundary below the design value, if one lies within span
  std::optional<double> above;         ///< the boundary above, if one lies within span
  std::optional<double> phi_at_below;  ///< |phi| at that root: 1 to the fast path's accuracy
  std::optional<double> phi_at_above;
  /// rho monotone in the parameter over the searched range (b affine in it, db/dp of one
  /// sign at every node): no band can have been skipped. False: a stepped search.
  bool guaranteed = false;
  /// The stepped search's largest change of rho between samples [half-turns] (0 when guaranteed).
  double max_rotation_step = 0;
  /// Whose multipliers: "alpha_zero" (the equation linearised about alpha = 0) or
  /// "periodic_motion" (the variational equation about the forced periodic motion, followed
  /// in the parameter; stability_margin_about_motion).
  std::string about = "alpha_zero";
  /// Why a margin about the motion fell back to alpha = 0 ("" otherwise).
  std::string about_note;
  /// The motion's max |alpha| at the design value [rad] (0 about alpha = 0).
  double motion_amplitude = 0;
  /// Where the followed motion is lost before a boundary (a fold: a multiplier through +1 and
  /// the branch turning back, or the motion growing beyond max_amplitude): no periodic motion
  /// near alpha = 0 is connected to the design's beyond it [the parameter's unit].
  std::optional<double> motion_ends_below, motion_ends_above;
  /// Distance to the nearer boundary found (none when neither side has one within span).
  std::optional<double> distance() const;
};

/// One stability interval of a parameter: |phi| < 1 and m < rho < m + 1 on (lower, upper).
struct StableBand {
  double lower = 0, upper = 0;   ///< its ends [the parameter's unit] (a range end where it is cut by one)
  long long rotation_floor = 0;  ///< m: rho's integer part in the band
  double rotation_lower = 0;     ///< rho at `lower` (m or m + 1 at a boundary; inside where the range cuts it)
  double rotation_upper = 0;     ///< rho at `upper`
};

/// Every stable band of a parameter in [lo, hi], in increasing order.
struct StableBands {
  std::string parameter;
  double lo = 0, hi = 0;             ///< the range searched (hi below the one asked for when truncated)
  /// The stepped search stopped before the hi asked for, at the last value that can be
  /// evaluated (an orbit parameter beyond what the profile holds); hi says where.
  bool truncated = false;
  double value = 0;                  ///< the family's design value of the parameter
  std::vector<StableBand> bands;
  bool guaranteed = false;           ///< as StabilityMargin::guaranteed
  double max_rotation_step = 0;      ///< as StabilityMargin::max_rotation_step
  std::size_t evaluations = 0;       ///< Floquet evaluations made (the search's cost)
  /// The stable value nearest `x` (x itself inside a band, else the nearer end of the nearest
  /// band); none when there is no band.
  std::optional<double> nearest_stable(double x) const;
};

/// The model with one registry parameter changed (not the orbit's); forcing none (Floquet
/// concerns the homogeneous equation).
PitchModel with_parameter(const PitchModel& model, const std::string& parameter, double value);

/// The margin of the family's design point in `parameter` within value +- span (as far as
/// the parameter's valid range goes). Throws InputError for an unknown parameter, a span or
/// tolerance <= 0; SolverError when rho is NaN at the design point.
StabilityMargin stability_margin(const SystemFamily& family, const std::string& parameter, double span,
                                 const MarginOptions& options = {});
/// The same for one model's parameters (its orbit fixed).
StabilityMargin stability_margin(const PitchModel& model, const std::string& parameter, double span,
                                 const MarginOptions& options = {});

/// The margin of a spec's design point about its forced periodic motion (docs/model.md,
/// "Margins about the periodic motion"): the motion is followed from the design value in the
/// parameter (each value's Newton shooting started from its neighbour's state), and the band
/// of the rotation number of the variational equation about it decides, as above. Never
/// guaranteed (the motion moves with the parameter: no Sturm comparison), a stepped search
/// with rho changing by at most max_rotation_step between samples; a side ends where the
/// motion is lost (motion_ends_below / above). Where the spec's forcing is not kepler or no
/// motion is found at the design value, the margin about alpha = 0, with `about_note` saying
/// why. `curve`: C_m(alpha) (none: C_ma alpha). `motion`: the shooting's options (fast path;
/// its error estimate is not used). `max_amplitude` [rad]: beyond, no libration near alpha = 0.
StabilityMargin stability_margin_about_motion(const ModelSpec& spec, const std::string& parameter, double span,
                                             const std::optional<MomentCurve>& curve = std::nullopt,
                                             const MarginOptions& options = {},
                                             const PeriodicMotionOptions& motion = {}, double max_amplitude = pi / 2);

/// Every stable band of `parameter` in [lo, hi] (lo < hi, both valid values; where values
/// below hi cannot be evaluated, the result is `truncated` there). Throws InputError for an
/// unknown parameter, lo >= hi, a value outside the valid range, or a tolerance <= 0.
StableBands stable_bands(const SystemFamily& family, const std::string& parameter, double lo, double hi,
                         const MarginOptions& options = {});

/// How a roll-yaw margin is searched (roll_yaw_margin). Each sample is a roll-yaw Floquet
/// analysis on the CVODE path (roll_yaw_floquet): tens of milliseconds, so the defaults are
/// coarser than the pitch margin's.
struct RollYawMarginOptions {
  /// Boundaries are bracketed to xtol times the larger of |value| and 1e-300 (absolute xtol at 0) [-].
  double xtol = 1e-6;
  /// The largest change of the monodromy's invariants c1 (trace) and c2 (sum of principal 2 x 2
  /// minors, rates in rad per T / (2 pi)) between two samples [-]: the step halves beyond it.
  /// Instability starts where the multipliers meet (x = lambda + 1/lambda, the roots of
  /// x^2 - c1 x + c2 - 2, reaching +-2 or each other), so a band of instability hides between two
  /// samples only where the invariants move by less than this across it and back.
  double max_invariant_step = 0.1;
  /// At least this many samples on each side of the design value [-].
  int min_samples = 16;
};

/// The roll-yaw margin of a design point in one registry parameter (docs/model.md, "Roll-yaw
/// margins"). The indicator is "unstable or not": for a design that is not unstable (stable,
/// neutral, asymptotically stable, boundary) each side's boundary is the nearest value whose
/// class is unstable; for an unstable design, the nearest value whose class is not. A neutral
/// design (a repeated +1 or -1: the default's drifting roll, I_yy = I_zz) is a knife edge
/// between stable and unstable: its margin is the distance to the nearest unstable value on
/// each side, which is 0 (to xtol) on the side where the body turns unstable at once.
struct RollYawMargin {
  std::string parameter;           ///< a registry name (its unit: parameters.hpp)
  double value = 0;                ///< the design value
  double span = 0;                 ///< searched: value - span to value + span (as far as the values are valid)
  double searched_below = 0;       ///< the lowest value searched (where the search ended)
  double searched_above = 0;       ///< the highest value searched
  RollYawClass design_class = RollYawClass::boundary;  ///< the class at the design value
  RollYawReference reference = RollYawReference::periodic_motion;  ///< the pitch motion linearised about
  std::string about_note;          ///< why the reference fell back to alpha = 0 ("" otherwise)
  std::optional<double> below;     ///< the boundary below the design value, if one lies within span
  std::optional<double> above;     ///< the boundary above
  /// The class just past each boundary (the bracket's far end).
  std::optional<RollYawClass> class_below, class_above;
  /// Where the periodic reference is lost before a boundary (no periodic pitch near alpha = 0
  /// beyond) [the parameter's unit].
  std::optional<double> reference_ends_below, reference_ends_above;
  /// Where a side's search ended unresolved [the parameter's unit]: the invariants changed by
  /// more than max_invariant_step across the smallest step (1/4096 of span / min_samples, at
  /// least the bracket's tolerance), or the side spent its 4096 analyses, so a band
  /// of the other class could hide beyond; no boundary past it was looked for (searched_below /
  /// above is this value).
  std::optional<double> unresolved_below, unresolved_above;
  bool guaranteed = false;         ///< always false: a stepped search (no rotation number orders the classes)
  double max_invariant_step = 0;   ///< the search's RollYawMarginOptions::max_invariant_step [-]
  std::size_t evaluations = 0;     ///< roll-yaw Floquet analyses made (the search's cost)
  /// Distance to the nearer boundary found (none when neither side has one within span).
  std::optional<double> distance() const;
};

/// The margin of a spec's roll-yaw verdict in `parameter` within value +- span (as far as the
/// parameter's valid range goes), each sample roll_yaw_floquet of the spec with that value (an
/// orbit parameter re-tabulates), the periodic reference's Newton shooting started from the
/// neighbour's state. The reference is options.reference; periodic_motion falls back to
/// alpha_zero, saying why in about_note, where the spec's forcing is not kepler or no periodic
/// motion exists at the design value. Throws InputError for an unknown parameter, a span or
/// tolerance <= 0.
RollYawMargin roll_yaw_margin(const ModelSpec& spec, const std::string& parameter, double span,
                              const std::optional<MomentCurve>& curve = std::nullopt,
                              const RollYawOptions& options = {}, const RollYawMarginOptions& margin = {});

/// The default roll-yaw margin span of a parameter at `m` [its unit]: its registry margin_span
/// where it has one (default_margin_span), else 0.3 of the value for the inertias I_xx and I_zz
/// and 1 for a lateral derivative (C_lbeta ... C_nr, default 0). InputError for another parameter
/// without a registry span.
double roll_yaw_margin_span(const std::string& parameter, const ModelParameters& m);

}  // namespace dipte
