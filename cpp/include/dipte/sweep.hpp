#pragma once
/// Stability charts (docs/model.md): Floquet analysis at every cell of a parameter grid, in
/// parallel (OpenMP), by the fast path (fixed-grid Magnus, vectorised across cells) or
/// the CVODE reference path. Results are identical for any thread count.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "dipte/choice.hpp"
#include "dipte/coefficient_source.hpp"
#include "dipte/errors.hpp"
#include "dipte/family.hpp"
#include "dipte/floquet.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/model_spec.hpp"

namespace dipte {

/// One axis of a chart: a parameter name and its values (any order, finite). DiPTE charts
/// take any registry parameter (parameters.hpp: cma, damping_sum, inertia, sigma,
/// density_scale, perigee_km, apogee_km, ...); Mathieu charts "a" and "q"; other systems
/// "stiffness_scale" and "damping_scale".
struct SweepAxis {
  std::string name;
  std::vector<double> values;
};
/// n values from start to stop, evenly spaced (linear) or evenly in log|x| (log: start and
/// stop non-zero and of the same sign). n >= 1.
SweepAxis linear_axis(const std::string& name, double start, double stop, int n);
SweepAxis log_axis(const std::string& name, double start, double stop, int n);

/// How each cell is computed.
enum class SweepPath { fast, cvode };
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<SweepPath>& sweep_path_choices();
SweepPath parse_sweep_path(const std::string& name);
std::string to_string(SweepPath path);

/// The step grid's bound for one group of points (those sharing the values of the
/// re-tabulating parameters, e.g. one orbit): bound[j] = max |w_b[j]| over the group. A
/// point's result depends on its grid, so on this bound: a run split into chunks gets the
/// whole run's bounds (docs/distributed.md) to give every point the bits of the whole run.
struct GridBound {
  std::vector<double> key;  ///< the re-tabulating parameters' values, in axis (or name) order; empty: none
  Weights::Row bound{};     ///< max |w_b[j]| over the group's points (dimensionless weights)
};

/// How a chart is computed (every family).
struct SweepOptions {
  SweepPath path = SweepPath::fast;
  FastOptions fast{};
  IntegratorOptions cvode{Method::adams, 1e-12, 1e-14, 1000000};
  double boundary_tolerance = default_boundary_tolerance;        ///< | |phi| - 1 | below this: class boundary
  std::size_t max_memory_bytes = std::size_t(4) << 30;  ///< refuse larger charts before allocating
  int threads = 0;                         ///< 0: OpenMP's default
  double progress_interval = 0.2;          ///< [s] between progress calls (0: after every block of cells)
  /// Non-empty: each group's step grid from the bound given for its key (an InputError if
  /// none is given, or a point's weight exceeds it) instead of from the group's own points.
  std::vector<GridBound> grid_bounds{};
  /// true: only the groups' bounds (Evaluations::grid_bounds), no point evaluated (empty arrays).
  bool bounds_only = false;
};

/// A DiPTE chart: the model with some registry parameters (parameters.hpp) on axes; the
/// rest take the model's values.
struct DipteChartSpec {
  ModelSpec model{};
  std::vector<SweepAxis> axes{linear_axis("cma", -10, 0, 101), linear_axis("damping_sum", -50, 0, 101)};
  SweepOptions options{};
  /// true: the roll-yaw verdict beside pitch's at every cell (roll_yaw.hpp, roll_yaw_chart: the
  /// axes must be registry parameters), on options.path with options.threads; false (the
  /// default): the pitch chart alone, at its cost.
  bool roll_yaw = false;
  /// The roll-yaw reference: "periodic_motion" (needs the kepler forcing) or "alpha_zero".
  std::string roll_yaw_reference = "periodic_motion";
};

/// The Floquet analysis at each evaluated point: a chart's cells or a list of points.
struct Evaluations {
  std::vector<double> phi;                     ///< tr(Phi_H) / 2 (+-inf if it overflowed)
  /// The lifted rotation number rho [half-turns per period] (dipte/rotation.hpp), from the
  /// same propagation as phi: cells whose integer parts differ have a band boundary between them.
  std::vector<double> rotation_number;
  std::vector<double> damped_spectral_radius;  ///< max |lambda_D| per period
  std::vector<double> error_estimate;          ///< fast path: Richardson |delta phi|; else nan
  std::vector<std::int8_t> hill_class;         ///< StabilityClass as an integer (0 stable, 1 unstable, 2 period doubling, 3 boundary)
  std::vector<std::uint8_t> lyapunov;          ///< 1: b >= 0 at every node and 0 < T int b <= 4
  std::vector<ChartInput> inputs;  ///< every input, typed, with its text
  long steps_per_period = 0;                   ///< fast path's grid (largest over orbits)
  bool error_estimate_trusted = false;         ///< the estimate was made on smooth coefficients everywhere
  std::size_t tabulations = 0;                 ///< bases built: distinct values of the re-tabulating parameters
  double seconds = 0;                          ///< wall time
  int threads = 0;                             ///< threads used
  std::vector<GridBound> grid_bounds;          ///< the bound each group's grid was designed from, in group order
};

/// Every cell of a chart, C order over the axes (last axis fastest).
struct ChartResult : Evaluations {
  std::vector<SweepAxis> axes;
  std::vector<std::size_t> shape;
  /// With DipteChartSpec::roll_yaw, per cell (else empty): the roll-yaw class (RollYawClass as
  /// an integer: 0 stable, 1 neutral, 2 unstable, 3 asymptotically stable, 4 boundary; -1 no
  /// periodic reference), max |lambda| of the 4 x 4 monodromy [-] and its error estimate [-]
  /// (NaN where -1).
  std::vector<std::int8_t> roll_yaw_class;
  std::vector<double> roll_yaw_spectral_radius;
  std::vector<double> roll_yaw_error_estimate;
  std::size_t cells() const { return phi.size(); }
};

/// Every point of a list, in the order given.
struct PointsResult : Evaluations {
  std::vector<std::string> names;  ///< the parameters, one column each
  std::vector<double> values;      ///< points() x names.size(), row major (as given)
  std::size_t points() const { return phi.size(); }
};

/// A chart's or a list's Progress (interrupt.hpp) in cells or points, called about every
/// SweepOptions::progress_interval (0.2 s).
using SweepProgress = Progress;

/// Bytes a chart of `cells` cells needs (checked against max_memory_bytes first).
std::size_t chart_bytes(std::size_t cells);
/// Bytes a list of `points` points over `parameters` parameters needs (the same per-point
/// arrays as a chart plus the points' values).
std::size_t points_bytes(std::size_t points, std::size_t parameters);

/// The chart of any family over its parameters: the cells of the grid evaluated as points
/// (evaluate_points). Bit-identical for any thread count.
ChartResult sweep(const SystemFamily& family, const std::vector<SweepAxis>& axes, const SweepOptions& options = {},
                  const SweepProgress& progress = {});

/// Any family at a list of points: `values` holds n x k numbers, row major, one row per point
/// and one column per name of `names` (parameters of the family, each once; the others keep
/// the family's values). Points are grouped by the values of the re-tabulating parameters
/// (one basis, step grid and table per group, designed for every point of the group), then
/// every point of a group is only a set of weights. Groups of at least
/// kPointsPerParallelGroup points (or all, when there are fewer groups than threads) are
/// spread over the threads point by point, smaller groups (e.g. one tabulation per point)
/// group by group, each then with a share 1 / threads of the tables' memory limit. A point's result depends only on the points of
/// its group: bit-identical for any thread count and any order of the points, and equal
/// bit for bit to a chart's cell when the group holds the same points as the chart's.
PointsResult evaluate_points(const SystemFamily& family, const std::vector<std::string>& names,
                             const std::vector<double>& values, const SweepOptions& options = {},
                             const SweepProgress& progress = {});
/// Groups this size or larger are evaluated with every thread on their points.
inline constexpr std::size_t kPointsPerParallelGroup = 256;

ChartResult sweep_dipte(const DipteChartSpec& spec, const SweepProgress& progress = {});

/// DiPTE points over the registry's parameters and "f107", solar activity (SolarFamily,
/// solar.hpp), the others at the model's values.
PointsResult evaluate_points_dipte(const ModelSpec& model, const std::vector<std::string>& names,
                                   const std::vector<double>& values, const SweepOptions& options = {},
                                   const SweepProgress& progress = {});
/// Mathieu points over "a" and "q" (a name left out is 0).
PointsResult evaluate_points_mathieu(const std::vector<std::string>& names, const std::vector<double>& values,
                                     const SweepOptions& options = {}, const SweepProgress& progress = {});

/// A Mathieu chart over axes "a" and "q".
struct MathieuChartSpec {
  std::vector<SweepAxis> axes{linear_axis("a", 0, 20, 201), linear_axis("q", 0, 10, 101)};
  // Measured on a 41 x 21 grid over a in [0, 20] x q in [0, 10]: max |delta phi| 7.9e-10
  // with phi extrapolated from the h and 2h grids (README, "Floquet analysis").
  SweepOptions options{SweepPath::fast, FastOptions{0.2, 16, true}};
};
ChartResult sweep_mathieu(const MathieuChartSpec& spec, const SweepProgress& progress = {});

}  // namespace dipte
