#pragma once
// The reference pitch motion of both roll-yaw paths (roll_yaw.cpp, roll_yaw_fast.cpp).
#include <memory>
#include <optional>
#include <vector>

#include "dipte/roll_yaw.hpp"

namespace dipte::detail {

struct PeriodicMotionGrid;

// A result with the reference filled in (reference, period, reference_*): alpha = 0, or the
// periodic motion (periodic_motion with options.motion). InputError for the periodic reference
// without the kepler forcing; ConvergenceError when no periodic pitch is found.
// With `motion_grid`, the periodic motion on that shared grid (periodic_motion_grid.hpp), without
// its samples (reference_max_abs_alpha over the grid's step ends).
RollYawResult roll_yaw_reference(const PitchModel& model, const std::optional<MomentCurve>& curve,
                                 const RollYawOptions& options, const PeriodicMotionGrid* motion_grid = nullptr);

// The fast path's h and 2h step grids with the functions of time at their nodes (basis values and
// the environment's rates), for cells that share the orbit and the atmosphere.
struct RollYawFastGrid;

// One grid for all `cells` (models of one orbit and atmosphere: no parameter that re-tabulates
// differs): designed as a point's (roll_yaw_floquet_fast) from a density that bounds every
// cell's, so that each cell's steps are at most its own grid's.
std::shared_ptr<const RollYawFastGrid> roll_yaw_fast_grid(const std::vector<PitchModel>& cells,
                                                          const std::optional<MomentCurve>& curve,
                                                          const RollYawOptions& options);

// The fast path of one of those cells on the shared grid (its error estimate from that grid).
RollYawResult roll_yaw_floquet_fast(const RollYawFastGrid& grid, const PitchModel& model,
                                    const std::optional<MomentCurve>& curve, const RollYawOptions& options);

// The same from the cell's reference already found (roll_yaw_reference).
RollYawResult roll_yaw_fast_on(const RollYawFastGrid& grid, const PitchModel& model,
                               const std::optional<MomentCurve>& curve, const RollYawOptions& options,
                               RollYawResult reference);

}  // namespace dipte::detail
