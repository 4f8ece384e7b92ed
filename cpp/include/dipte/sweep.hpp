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

#include "dipte/coefficient_source.hpp"
#include "dipte/errors.hpp"
#include "dipte/family.hpp"
#include "dipte/floquet.hpp"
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
SweepPath parse_sweep_path(const std::string& name);  ///< "fast" or "cvode"
std::string to_string(SweepPath path);

/// How a chart is computed (every family).
struct SweepOptions {
  SweepPath path = SweepPath::fast;
  FastOptions fast{0.05, 1000, true};
  IntegratorOptions cvode{Method::adams, 1e-12, 1e-14, 1000000};
  double boundary_tolerance = 1e-8;        ///< | |phi| - 1 | below this: class boundary
  std::size_t max_memory_bytes = std::size_t(4) << 30;  ///< refuse larger charts before allocating
  int threads = 0;                         ///< 0: OpenMP's default
  double progress_interval = 0.2;          ///< [s] between progress calls (0: after every block of cells)
};

/// A DiPTE chart: the model with some registry parameters (parameters.hpp) on axes; the
/// rest take the model's values.
struct DipteChartSpec {
  ModelSpec model{};
  std::vector<SweepAxis> axes{linear_axis("cma", -10, 0, 101), linear_axis("damping_sum", -50, 0, 101)};
  SweepOptions options{};
};

/// Every cell of a chart, C order over the axes (last axis fastest).
struct ChartResult {
  std::vector<SweepAxis> axes;
  std::vector<std::size_t> shape;
  std::vector<double> phi;                     ///< tr(Phi_H) / 2 (+-inf if it overflowed)
  std::vector<double> damped_spectral_radius;  ///< max |lambda_D| per period
  std::vector<double> error_estimate;          ///< fast path: Richardson |delta phi|; else nan
  std::vector<std::int8_t> hill_class;         ///< StabilityClass as an integer (0 stable, 1 unstable, 2 period doubling, 3 boundary)
  std::vector<std::uint8_t> lyapunov;          ///< 1: b >= 0 at every node and 0 < T int b <= 4
  std::vector<std::pair<std::string, std::string>> inputs;  ///< every input, as text
  long steps_per_period = 0;                   ///< fast path's grid (largest over orbits)
  bool error_estimate_trusted = false;         ///< the estimate was made on smooth coefficients everywhere
  double seconds = 0;                          ///< wall time of the sweep
  int threads = 0;                             ///< threads used
  std::size_t cells() const { return phi.size(); }
};

/// Called about every SweepOptions::progress_interval (0.2 s) from the calling thread with cells done and the total;
/// returning false cancels the sweep (it then throws Cancelled).
using SweepProgress = std::function<bool(std::size_t done, std::size_t total)>;

/// Thrown when a progress callback cancels a sweep.
class Cancelled : public Error {
 public:
  using Error::Error;
};

/// Bytes a chart of `cells` cells needs (checked against max_memory_bytes first).
std::size_t chart_bytes(std::size_t cells);

/// The chart of any family over its parameters: cells grouped by the values of the
/// re-tabulating parameters (one basis, step grid and table per group), then every cell of a
/// group only a set of weights. Bit-identical for any thread count.
ChartResult sweep(const SystemFamily& family, const std::vector<SweepAxis>& axes, const SweepOptions& options = {},
                  const SweepProgress& progress = {});

ChartResult sweep_dipte(const DipteChartSpec& spec, const SweepProgress& progress = {});

/// A Mathieu chart over axes "a" and "q".
struct MathieuChartSpec {
  std::vector<SweepAxis> axes{linear_axis("a", 0, 20, 201), linear_axis("q", 0, 10, 101)};
  SweepOptions options{SweepPath::fast, FastOptions{0.05, 64, true}};
};
ChartResult sweep_mathieu(const MathieuChartSpec& spec, const SweepProgress& progress = {});

}  // namespace dipte
