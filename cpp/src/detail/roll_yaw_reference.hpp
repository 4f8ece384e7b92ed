#pragma once
// The reference pitch motion of both roll-yaw paths (roll_yaw.cpp, roll_yaw_fast.cpp).
#include <optional>

#include "dipte/roll_yaw.hpp"

namespace dipte::detail {

// A result with the reference filled in (reference, period, reference_*): alpha = 0, or the
// periodic motion (periodic_motion with options.motion). InputError for the periodic reference
// without the kepler forcing; ConvergenceError when no periodic pitch is found.
RollYawResult roll_yaw_reference(const PitchModel& model, const std::optional<MomentCurve>& curve,
                                 const RollYawOptions& options);

}  // namespace dipte::detail
