#pragma once
/// The lifted rotation number of Hill's equation beta'' + b(t) beta = 0 (docs/model.md,
/// "Rotation number"): rho = lim theta(N T) / (N pi), in half-turns per period, of the
/// Prufer angle theta = atan2(beta, beta'). It is continuous in every parameter, an integer
/// m where |phi| > 1 (even for phi > 1, odd for phi < -1), and phi = cos(pi rho) where
/// |phi| < 1. Its integer part tells one stable band (m < rho < m + 1) from the next, which
/// phi alone cannot.
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "dipte/orbit.hpp"

namespace dipte {

/// The lifted angle a solution turns through over one period, in half-turns (pi rad), from
/// its start (beta0, rate0) = (beta(0), beta'(0)), its end (beta, rate) and the number of
/// zeros of beta it crossed on the way (every zero is crossed forwards: theta' = 1 there).
/// NaN when the end is NaN. Inline: with a constant start (a chart cell's columns) the
/// start's angle is folded at compile time, and a cell pays one atan2 per column.
inline double lifted_half_turns(double beta0, double rate0, double zeros, double beta, double rate) {
  if (std::isnan(beta) || std::isnan(rate) || std::isnan(zeros)) return std::numeric_limits<double>::quiet_NaN();
  // theta = atan2(beta, beta'): the start in [0, pi) for beta0 >= 0 lies in half-turn 0 (a
  // start below the axis in half-turn -1), and each zero crossed moves one half-turn on.
  const double theta0 = std::atan2(beta0, rate0);
  const double half = std::floor(theta0 / pi) + zeros;
  // The end's angle is theta_p + 2 pi j; the half-turn's middle picks j (robust to an end
  // that sits exactly on the axis).
  const double theta_p = std::atan2(beta, rate);
  const double j = std::nearbyint(((half + 0.5) * pi - theta_p) / (2 * pi));
  return (theta_p + 2 * pi * j - theta0) / pi;
}

/// rho [half-turns per period] from the Hill monodromy Phi_H and the lifted half-turns of
/// its two columns (the solutions from (beta, beta') = (1, 0) and (0, 1)). phi and the sign
/// of Phi_H(0, 1) fix rho modulo 2 (an integer of phi's parity where |phi| >= 1); either
/// column's half-turns lie within 1 of rho (a circle map's lift moves every point by less
/// than one period more or less than its rotation number), which fixes the rest; the column
/// nearer its candidate is used, so a column that ends near a half-turn's edge does not
/// decide. NaN when phi is NaN.
double rotation_number(const Eigen::Matrix2d& hill_monodromy, const double half_turns[2]);

/// The band of the rotation number: 2 m for rho = m (an instability interval, |phi| >= 1),
/// 2 m + 1 for m < rho < m + 1 (a stability band). Two parameter values in different bands
/// have a band boundary between them. Throws SolverError for a NaN rho or one of 2^52 or more.
long long rotation_band(double rotation_number);

}  // namespace dipte
