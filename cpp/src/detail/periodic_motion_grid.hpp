#pragma once
// The periodic motion's fast path on step grids and basis tables shared by many models of one
// orbit and atmosphere (a chart's cells: periodic_motion.cpp, roll_yaw.cpp).
#include <memory>
#include <optional>
#include <vector>

#include "dipte/periodic_motion.hpp"

namespace dipte::detail {

// A collocation grid with the basis values at its Gauss nodes and step starts: what a shooter
// reads of the functions of time.
struct CollocationTable {
  std::vector<double> h, start;      // steps and step starts [s] (start.back() = T exactly)
  std::vector<double> stages, ends;  // basis values at the Gauss nodes and the step starts
  int functions = 0;
};

// The h and 2h grids of the fast path (options.fast_options' rule) with their tables.
struct PeriodicMotionGrid {
  std::shared_ptr<const CollocationTable> fine, coarse;
};

// One grid for the models' periodic motions (no parameter that re-tabulates differs between
// them): designed from the largest of their densities, |k| + d^2 / 4 about alpha = 0, at each
// sample, so that each model's steps are at most its own grid's.
std::shared_ptr<const PeriodicMotionGrid> periodic_motion_grid(const std::vector<PitchModel>& cells,
                                                               const std::optional<MomentCurve>& curve,
                                                               const PeriodicMotionOptions& options);

// periodic_motion(model, curve, options) on the shared grid (options.fast). Not `sampled`: no
// samples of the motion (time, alpha, alpha_rate empty; max_abs_alpha over the step ends of
// the h grid's last shot), one shot less.
PeriodicMotion periodic_motion(const PeriodicMotionGrid& grid, const PitchModel& model,
                               const std::optional<MomentCurve>& curve, const PeriodicMotionOptions& options,
                               bool sampled = true);

}  // namespace dipte::detail
