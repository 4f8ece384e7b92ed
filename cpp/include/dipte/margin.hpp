#pragma once
/// The stability margin of a design point: along one parameter (C_ma, w or J), the
/// nearest Hill boundary |phi| = 1 below and above the design value, found by scanning
/// for a sign change of |phi| - 1 and bisecting it (root finding, not read off a grid).
#include <optional>
#include <string>

#include "dipte/floquet.hpp"
#include "dipte/model.hpp"

namespace dipte {

struct StabilityMargin {
  std::string parameter;               ///< "cma" [-], "damping_sum" (w) [-] or "inertia" (J) [kg m^2]
  double value = 0;                    ///< the design value
  double span = 0;                     ///< searched: value - span to value + span
  std::optional<double> below;         ///< the boundary below the design value, if one lies within span
  std::optional<double> above;         ///< the boundary above, if one lies within span
  std::optional<double> phi_at_below;  ///< |phi| at that root: 1 to the fast path's accuracy
  std::optional<double> phi_at_above;
  /// Distance to the nearer boundary found (none when neither side has one within span).
  std::optional<double> distance() const;
};

/// The model with one parameter changed: "cma", "damping_sum" (C_mq moves, C_madot kept)
/// or "inertia"; forcing none (Floquet concerns the homogeneous equation).
PitchModel with_parameter(const PitchModel& model, const std::string& parameter, double value);

/// Scans the parameter over value +- span in `steps` equal steps each way (J stays > 0)
/// for the first sign change of |phi| - 1 on each side, by the fast path, and bisects it
/// to xtol max(1, |value|). Throws InputError for a bad parameter, span or steps.
StabilityMargin stability_margin(const PitchModel& model, const std::string& parameter, double span,
                                 int steps = 200, const FastOptions& fast = FastOptions{0.05, 1000, false},
                                 double xtol = 1e-12);

}  // namespace dipte
