#pragma once
// A two-state pitch history (alpha [rad], alpha' [rad/s]) integrated by CVODE on a given
// time grid: the loop shared by the linear and the nonlinear pitch equations.
#include <Eigen/Core>

#include "detail/cvode.hpp"
#include "dipte/pitch.hpp"

namespace dipte::detail {

/// From (alpha0, alpha_rate0) at times[0], reporting at every time (already validated).
PitchHistory integrate_history(Cvode::Rhs rhs, void* user, double alpha0, double alpha_rate0,
                               const Eigen::Ref<const Eigen::ArrayXd>& times, const IntegratorOptions& options);

}  // namespace dipte::detail
