#include "dipte/sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "detail/fast_grid.hpp"
#include "detail/magnus.hpp"
#include "dipte/errors.hpp"

namespace dipte {

SweepAxis linear_axis(const std::string& name, double start, double stop, int n) {
  require_finite(start, "axis '" + name + "' start");
  require_finite(stop, "axis '" + name + "' stop");
  if (n < 1) throw InputError("axis '" + name + "' needs at least 1 value, got " + std::to_string(n));
  SweepAxis a{name, std::vector<double>(n)};
  for (int i = 0; i < n; ++i) a.values[i] = n == 1 ? start : start + (stop - start) * i / (n - 1);
  if (n > 1) a.values[n - 1] = stop;
  return a;
}

SweepAxis log_axis(const std::string& name, double start, double stop, int n) {
  require_finite(start, "axis '" + name + "' start");
  require_finite(stop, "axis '" + name + "' stop");
  if (!(start * stop > 0)) {
    throw InputError("logarithmic axis '" + name + "' needs start and stop non-zero and of one sign, got " +
                     format_value(start) + " and " + format_value(stop));
  }
  const double sign = start > 0 ? 1 : -1;
  SweepAxis a = linear_axis(name, std::log(std::abs(start)), std::log(std::abs(stop)), n);
  for (double& v : a.values) v = sign * std::exp(v);
  a.values.front() = start;
  if (n > 1) a.values.back() = stop;
  return a;
}

SweepPath parse_sweep_path(const std::string& name) {
  if (name == "fast") return SweepPath::fast;
  if (name == "cvode") return SweepPath::cvode;
  throw InputError("sweep path must be 'fast' or 'cvode', got '" + name + "'");
}

std::string to_string(SweepPath path) { return path == SweepPath::fast ? "fast" : "cvode"; }

std::size_t chart_bytes(std::size_t cells) {
  // phi, spectral radius, error estimate (8 bytes each), class and Lyapunov flag (1 each),
  // plus the per-orbit cell index list built while sweeping (8).
  constexpr std::size_t per_cell = 3 * sizeof(double) + 2 + sizeof(std::size_t);
  if (cells > std::numeric_limits<std::size_t>::max() / per_cell) {
    throw InputError("a chart of " + std::to_string(cells) + " cells needs more bytes than a size_t counts");
  }
  return cells * per_cell;
}

namespace {

using Clock = std::chrono::steady_clock;

// Shape, validation and the memory check, before anything is allocated. Returns each
// axis's parameter index in the family.
std::vector<std::size_t> prepare_axes(const SystemFamily& family, const std::vector<SweepAxis>& axes,
                                      std::size_t max_memory, std::vector<int>& index) {
  const std::string kind = family.kind();
  if (axes.empty()) throw InputError(kind + " chart: no axes");
  std::set<std::string> seen;
  std::vector<std::size_t> shape;
  long double cells = 1;
  for (const auto& a : axes) {
    index.push_back(family.index(a.name));
    if (!seen.insert(a.name).second) throw InputError(kind + " chart: axis '" + a.name + "' given twice");
    if (a.values.empty()) throw InputError(kind + " chart: axis '" + a.name + "' is empty");
    shape.push_back(a.values.size());
    cells *= static_cast<long double>(a.values.size());
  }
  const long double bytes = cells * static_cast<long double>(chart_bytes(1));
  if (bytes > static_cast<long double>(max_memory)) {
    throw InputError(kind + " chart: " + format_value(static_cast<double>(cells)) + " cells need " +
                     format_value(static_cast<double>(bytes / (1 << 20))) + " MiB, above the limit max_memory_bytes = " +
                     format_value(static_cast<double>(max_memory) / (1 << 20)) + " MiB");
  }
  for (std::size_t k = 0; k < axes.size(); ++k) {
    for (std::size_t i = 0; i < axes[k].values.size(); ++i) {
      family.check(index[k], axes[k].values[i], "axis '" + axes[k].name + "' value " + std::to_string(i));
    }
  }
  return shape;
}

// Value of axis `axis` at flat cell index `cell` (C order).
struct Indexer {
  std::vector<std::size_t> shape, stride;
  explicit Indexer(const std::vector<std::size_t>& s) : shape(s), stride(s.size(), 1) {
    for (std::size_t k = s.size(); k-- > 1;) stride[k - 1] = stride[k] * s[k];
  }
  std::size_t index(std::size_t cell, std::size_t axis) const { return (cell / stride[axis]) % shape[axis]; }
  std::size_t cells() const { return shape.empty() ? 0 : stride[0] * shape[0]; }
};

ChartResult allocate(const std::vector<SweepAxis>& axes, const std::vector<std::size_t>& shape) {
  ChartResult r;
  r.axes = axes;
  r.shape = shape;
  std::size_t n = 1;
  for (auto s : shape) n *= s;
  r.phi.assign(n, 0.0);
  r.damped_spectral_radius.assign(n, 0.0);
  r.error_estimate.assign(n, std::numeric_limits<double>::quiet_NaN());
  r.hill_class.assign(n, 0);
  r.lyapunov.assign(n, 0);
  return r;
}

// Progress over the whole sweep, on the calling thread: one clock for every group of cells,
// so that many short groups (an orbit axis: one group per orbit) still report and can be
// cancelled, also between groups (their tabulation, e.g. a fit source's fits).
struct ProgressClock {
  const SweepProgress& progress;
  double interval;
  std::size_t total;
  Clock::time_point last = Clock::now();
  // Calls progress when the interval has passed; false: cancelled.
  bool tick(std::size_t done) {
    if (!progress || Clock::now() - last < std::chrono::duration<double>(interval)) return true;
    last = Clock::now();
    return progress(done, total);
  }
  [[noreturn]] void cancel(std::size_t done) const {
    throw Cancelled("sweep cancelled after " + std::to_string(done) + " of " + std::to_string(total) + " cells");
  }
};

// Runs `work(first, count)` over blocks of kLanes cells of `cells` in parallel, with
// progress on the calling thread, cancellation, and exceptions carried out of the region.
void parallel_blocks(std::size_t count, int threads, ProgressClock& clock, std::size_t& done_before,
                     const std::function<void(std::size_t, int)>& work) {
  const std::size_t blocks = (count + detail::kLanes - 1) / detail::kLanes;
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  bool cancelled = false;
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(dynamic, 4)
    for (long long b = 0; b < static_cast<long long>(blocks); ++b) {
      if (stop.load(std::memory_order_relaxed)) continue;
      const std::size_t first = static_cast<std::size_t>(b) * detail::kLanes;
      const int n = static_cast<int>(std::min<std::size_t>(detail::kLanes, count - first));
      try {
        work(first, n);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
      done += n;
      if (omp_get_thread_num() == 0) {
        try {
          if (!clock.tick(done_before + done.load())) cancelled = true, stop = true;
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
          stop = true;
        }
      }
    }
  }
  if (error) std::rethrow_exception(error);
  if (cancelled) clock.cancel(done_before + done.load());
  done_before += count;
}

int thread_count(int requested) {
  if (requested < 0) throw InputError("threads must be >= 0 (0: all), got " + std::to_string(requested));
  return requested == 0 ? omp_get_max_threads() : requested;
}

// Writes one cell's figures.
void store(ChartResult& r, std::size_t cell, double phi, double estimate, double damped_radius, double min_b,
           double hill_integral, double period, double tolerance) {
  const HillSpectrum s = hill_spectrum(phi, period, tolerance);
  r.phi[cell] = phi;
  r.hill_class[cell] = static_cast<std::int8_t>(s.classification);
  r.damped_spectral_radius[cell] = damped_radius;
  r.error_estimate[cell] = estimate;
  r.lyapunov[cell] = min_b >= 0 && hill_integral > 0 && period * hill_integral <= 4;
}

}  // namespace

ChartResult sweep(const SystemFamily& family, const std::vector<SweepAxis>& axes, const SweepOptions& options,
                  const SweepProgress& progress) {
  const auto start = Clock::now();
  std::vector<int> index;
  const std::vector<std::size_t> shape = prepare_axes(family, axes, options.max_memory_bytes, index);
  const int threads = thread_count(options.threads);
  if (!(options.progress_interval >= 0) || !std::isfinite(options.progress_interval)) {
    throw InputError("sweep: progress_interval must be finite and >= 0 [s], got " + format_value(options.progress_interval));
  }
  const Indexer ix(shape);
  const std::vector<double> unset = family.unset();
  auto values_of = [&](std::size_t cell, std::vector<double>& v) {
    v = unset;
    for (std::size_t k = 0; k < axes.size(); ++k) v[index[k]] = axes[k].values[ix.index(cell, k)];
  };
  ChartResult r = allocate(axes, shape);
  r.threads = threads;

  // Cells grouped by the values of the axes that re-tabulate (the orbit's altitudes).
  std::vector<std::size_t> retab;
  for (std::size_t k = 0; k < axes.size(); ++k) if (family.retabulates(index[k])) retab.push_back(k);
  std::map<std::vector<double>, std::vector<std::size_t>> groups;
  if (retab.empty()) {
    std::vector<std::size_t>& all = groups[{}];
    all.resize(ix.cells());
    for (std::size_t cell = 0; cell < all.size(); ++cell) all[cell] = cell;
  } else {
    std::vector<double> key(retab.size());
    for (std::size_t cell = 0; cell < ix.cells(); ++cell) {
      for (std::size_t i = 0; i < retab.size(); ++i) key[i] = axes[retab[i]].values[ix.index(cell, retab[i])];
      groups[key].push_back(cell);
    }
  }
  const bool fast = options.path == SweepPath::fast;
  r.error_estimate_trusted = fast && options.fast.error_estimate;
  std::size_t done = 0;
  ProgressClock clock{progress, options.progress_interval, ix.cells()};
  for (const auto& group : groups) {
    if (!clock.tick(done)) clock.cancel(done);
    const std::vector<std::size_t>& cells = group.second;  // a reference, not a binding: OpenMP and lambdas use it
    std::vector<double> first;
    values_of(cells.front(), first);
    const std::shared_ptr<const BasisFunctions> basis = family.basis(first);
    r.error_estimate_trusted = r.error_estimate_trusted && basis->smooth();
    const double T = basis->period();
    // The step grid serves every cell of the group: bound each b weight over them. The
    // weights can throw (a vehicle that is no rigid body): carried out of the region.
    Weights::Row bound{};
    std::exception_ptr error;
#pragma omp parallel num_threads(threads)
    {
      Weights::Row local{};
      std::vector<double> v;
#pragma omp for schedule(static)
      for (long long i = 0; i < static_cast<long long>(cells.size()); ++i) {
        try {
          values_of(cells[i], v);
          const Weights w = family.weights(v);
          for (int j = 0; j < kMaxBasis; ++j) local[j] = std::max(local[j], std::abs(w.hill[j]));
        } catch (...) {
#pragma omp critical
          if (!error) error = std::current_exception();
        }
      }
#pragma omp critical
      for (int j = 0; j < kMaxBasis; ++j) bound[j] = std::max(bound[j], local[j]);
    }
    if (error) std::rethrow_exception(error);
    // The tables share the memory limit with the chart's arrays.
    const double budget = static_cast<double>(options.max_memory_bytes) - static_cast<double>(chart_bytes(ix.cells()));
    const detail::FastGrid grid = detail::fast_grid(*basis, bound, fast ? options.fast : FastOptions{
        options.fast.theta, options.fast.min_steps, false}, std::max(0.0, budget));
    r.steps_per_period = std::max<long>(r.steps_per_period, static_cast<long>(grid.table.h.size()));

    parallel_blocks(cells.size(), threads, clock, done, [&](std::size_t first_cell, int n) {
      Weights w[detail::kLanes];
      const Weights* pw[detail::kLanes];
      std::vector<double> v;
      for (int k = 0; k < n; ++k) {
        values_of(cells[first_cell + k], v);
        w[k] = family.weights(v);
        pw[k] = &w[k];
      }
      // The fast cells also give min b and int b for Lyapunov's flag on the CVODE path.
      detail::FastCell out[detail::kLanes];
      detail::fast_cells(grid, pw, n, out);
      for (int k = 0; k < n; ++k) {
        const std::size_t cell = cells[first_cell + k];
        if (fast) {
          const double radius = std::exp(0.5 * out[k].damping_integral) *
                                hill_spectrum(out[k].phi, T, options.boundary_tolerance).spectral_radius;
          store(r, cell, out[k].phi, out[k].estimate, radius, out[k].min_hill, out[k].hill_integral, T,
                options.boundary_tolerance);
        } else {
          const FloquetResult f = floquet_cvode(AffineSystem(basis, w[k]), options.cvode, options.boundary_tolerance);
          store(r, cell, f.phi, std::numeric_limits<double>::quiet_NaN(), f.damped_spectral_radius, out[k].min_hill,
                out[k].hill_integral, T, options.boundary_tolerance);
        }
      }
    });
  }
  r.inputs = family.inputs();
  r.inputs.insert(r.inputs.end(), {{"path", to_string(options.path)},
                                   {"fast_theta", format_value(options.fast.theta)},
                                   {"fast_min_steps", std::to_string(options.fast.min_steps)},
                                   {"fast_error_estimate", options.fast.error_estimate ? "true" : "false"},
                                   {"error_estimate_trusted", r.error_estimate_trusted ? "true" : "false"},
                                   {"cvode_rtol", format_value(options.cvode.rtol)},
                                   {"cvode_atol", format_value(options.cvode.atol)},
                                   {"boundary_tolerance", format_value(options.boundary_tolerance)}});
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

ChartResult sweep_dipte(const DipteChartSpec& spec, const SweepProgress& progress) {
  return sweep(DipteFamily(spec.model), spec.axes, spec.options, progress);
}

ChartResult sweep_mathieu(const MathieuChartSpec& spec, const SweepProgress& progress) {
  return sweep(MathieuFamily(), spec.axes, spec.options, progress);
}

}  // namespace dipte
