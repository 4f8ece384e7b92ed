#pragma once
/// The forced pitch equation alpha'' = d alpha' + k alpha + theta'' (docs/model.md), integrated
/// by SUNDIALS CVODE, and the figures derived from a pitch history. SI units; rad.
#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "dipte/integrator.hpp"
#include "dipte/model.hpp"

namespace dipte {

/// A pitch history on the requested time grid, with CVODE's statistics.
struct PitchHistory {
  Eigen::ArrayXd time;        ///< t [s] (as requested)
  Eigen::ArrayXd alpha;       ///< angle of attack [rad]
  Eigen::ArrayXd alpha_rate;  ///< d alpha / dt [rad/s]
  IntegratorStats stats;
};

/// d(t) [1/s], k(t) [1/s^2] and the forcing f(t) [rad/s^2] of alpha'' = d alpha' + k alpha + f.
using LinearCoefficients = std::function<void(double t, double& d, double& k, double& f)>;

/// The same integration for any coefficient functions (tests, other vehicles).
PitchHistory simulate_linear(const LinearCoefficients& coefficients, double alpha0,
                             double alpha_rate0, const Eigen::Ref<const Eigen::ArrayXd>& times,
                             const IntegratorOptions& options = {});

/// Integrates from times[0] with alpha(times[0]) = alpha0 [rad], alpha'(times[0]) =
/// alpha_rate0 [rad/s], reporting at every time (strictly increasing, finite, >= 2).
PitchHistory simulate_pitch(const PitchModel& model, double alpha0, double alpha_rate0,
                            const Eigen::Ref<const Eigen::ArrayXd>& times,
                            const IntegratorOptions& options = {});

/// Bytes a pitch run holds per output point: the time grid, the history's three arrays,
/// their three copies as NumPy arrays, and one for the figures derived from them.
inline constexpr std::size_t kPitchBytesPerPoint = 8 * sizeof(double);

/// Output points per orbit of a pitch or attitude history (the configuration's
/// pitch.points_per_orbit and every simulation's default) [-].
inline constexpr int default_points_per_orbit = 400;

/// The uniform grid of `orbits` periods from t = 0 with `points_per_orbit` intervals
/// per orbit (orbits > 0, points_per_orbit >= 4). Throws InputError, before allocating, when
/// a history on it would need more than max_memory_bytes (kPitchBytesPerPoint per point).
Eigen::ArrayXd orbit_time_grid(double period, double orbits, int points_per_orbit = default_points_per_orbit,
                               std::size_t max_memory_bytes = std::size_t(4) << 30);

/// Figures of a history: per-orbit maxima and the pointing check.
struct PitchSummary {
  std::vector<double> max_abs_alpha_per_orbit;    ///< max |alpha| in orbit k [rad]
  std::vector<double> max_abs_alpha_at_perigee;   ///< max |alpha| within the perigee window of orbit k [rad]
  double pointing_limit;        ///< half the full-cone requirement [rad]
  double steady_max_abs_alpha;  ///< max |alpha| over the last `settle_orbits` complete orbits [rad]
  double pointing_margin;       ///< pointing_limit - steady_max_abs_alpha [rad] (< 0: violated)
  bool pointing_met;            ///< pointing_margin >= 0
  double settling_time;         ///< first t after which |alpha| <= pointing_limit on the grid [s] (nan if never)
};

/// Per-orbit figures from the history's grid samples (their resolution limits them).
/// The perigee window of orbit k is |t - (k + 1/2) T| <= perigee_window T / 2.
/// full_cone: the pointing requirement as a full cone angle [rad] (DiPTE: 2 deg).
PitchSummary summarize_pitch(const PitchHistory& history, double period, double full_cone,
                             int settle_orbits = 5, double perigee_window = 0.1);

}  // namespace dipte
