#pragma once
/// The stability margin of a design point: along one parameter of a family (any registry
/// parameter of the DiPTE model: C_ma, w, J, sigma, the apogee altitude, ...), the nearest
/// Hill boundary |phi| = 1 below and above the design value, found by scanning for a sign
/// change of |phi| - 1 and bisecting it (root finding, not read off a grid).
#include <optional>
#include <string>

#include "dipte/family.hpp"
#include "dipte/floquet.hpp"
#include "dipte/model.hpp"

namespace dipte {

struct StabilityMargin {
  std::string parameter;               ///< a parameter name of the family (its unit: parameters.hpp)
  double value = 0;                    ///< the design value
  double span = 0;                     ///< searched: value - span to value + span
  std::optional<double> below;         ///< the boundary below the design value, if one lies within span
  std::optional<double> above;         ///< the boundary above, if one lies within span
  std::optional<double> phi_at_below;  ///< |phi| at that root: 1 to the fast path's accuracy
  std::optional<double> phi_at_above;
  /// Distance to the nearer boundary found (none when neither side has one within span).
  std::optional<double> distance() const;
};

/// The model with one registry parameter changed (not the orbit's); forcing none (Floquet
/// concerns the homogeneous equation).
PitchModel with_parameter(const PitchModel& model, const std::string& parameter, double value);

/// Scans the parameter over value +- span in `steps` equal steps each way (as far as its
/// valid range goes) for the first sign change of |phi| - 1 on each side, by the fast path,
/// and bisects it to xtol |value| (xtol when the value is 0). A parameter that keeps the functions of time
/// shares one step grid and table over the whole search (designed for the largest weights
/// in the span); an orbit parameter re-tabulates at every evaluation. Throws InputError
/// for a bad parameter, span or steps.
StabilityMargin stability_margin(const SystemFamily& family, const std::string& parameter, double span,
                                 int steps = 200, const FastOptions& fast = FastOptions{},
                                 double xtol = 1e-12);
/// The same for one model's parameters (its orbit fixed).
StabilityMargin stability_margin(const PitchModel& model, const std::string& parameter, double span,
                                 int steps = 200, const FastOptions& fast = FastOptions{},
                                 double xtol = 1e-12);

}  // namespace dipte
