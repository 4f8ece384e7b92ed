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

#include "detail/error_box.hpp"
#include "detail/fast_grid.hpp"
#include "detail/magnus.hpp"
#include "dipte/errors.hpp"
#include "dipte/parameters.hpp"
#include "dipte/roll_yaw.hpp"
#include "dipte/solar.hpp"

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

DIPTE_CHOICE_TABLE(SweepPath, sweep_path_choices, "sweep_path", "sweep path",
                   {SweepPath::fast, "fast", "sixth-order Magnus steps on a fixed grid, with a Richardson error estimate"},
                   {SweepPath::cvode, "cvode", "CVODE's variable-step integration (the reference, at its tolerances)"})

SweepPath parse_sweep_path(const std::string& name) { return sweep_path_choices().parse(name); }

std::string to_string(SweepPath path) { return sweep_path_choices().name(path); }

std::size_t chart_bytes(std::size_t cells) {
  // phi, rotation number, spectral radius, error estimate (8 bytes each), class and
  // Lyapunov flag (1 each), plus the per-orbit cell index list built while sweeping (8).
  constexpr std::size_t per_cell = 4 * sizeof(double) + 2 + sizeof(std::size_t);
  if (cells > std::numeric_limits<std::size_t>::max() / per_cell) {
    throw InputError("a chart of " + std::to_string(cells) + " cells needs more bytes than a size_t counts");
  }
  return cells * per_cell;
}

std::size_t points_bytes(std::size_t points, std::size_t parameters) {
  const std::size_t per_point = chart_bytes(1) + parameters * sizeof(double);
  if (parameters > (std::numeric_limits<std::size_t>::max() - chart_bytes(1)) / sizeof(double) ||
      points > std::numeric_limits<std::size_t>::max() / per_point) {
    throw InputError("a list of " + std::to_string(points) + " points needs more bytes than a size_t counts");
  }
  return points * per_point;
}

namespace {

using Clock = std::chrono::steady_clock;
using detail::ErrorBox;

[[noreturn]] void refuse_memory(const std::string& what, double count, double bytes, std::size_t max_memory) {
  throw InputError(what + ": " + format_value(count) + " need " + format_value(bytes / (1 << 20)) +
                   " MiB, above the limit max_memory_bytes = " + format_value(static_cast<double>(max_memory) / (1 << 20)) +
                   " MiB");
}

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
    refuse_memory(kind + " chart", static_cast<double>(cells), static_cast<double>(bytes), max_memory);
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

void allocate(Evaluations& r, std::size_t n) {
  r.phi.assign(n, 0.0);
  r.rotation_number.assign(n, 0.0);
  r.damped_spectral_radius.assign(n, 0.0);
  r.error_estimate.assign(n, std::numeric_limits<double>::quiet_NaN());
  r.hill_class.assign(n, 0);
  r.lyapunov.assign(n, 0);
}

// Progress over the whole evaluation, on the calling thread: one clock for every group of
// points, so that many short groups (an orbit axis: one group per orbit) still report and
// can be cancelled, also between groups (their tabulation, e.g. a fit source's fits).
struct ProgressClock {
  const SweepProgress& progress;
  double interval;
  std::size_t total;
  const char* what;  // "sweep" or "evaluation of points", for the message
  Clock::time_point last = Clock::now();
  // Calls progress when the interval has passed; false: cancelled.
  bool tick(std::size_t done) {
    check_interrupt(what);
    if (!progress || Clock::now() - last < std::chrono::duration<double>(interval)) return true;
    last = Clock::now();
    return progress(done, total);
  }
  [[noreturn]] void cancel(std::size_t done) const {
    const bool chart = std::string(what) == "sweep";
    throw Cancelled(std::string(what) + " cancelled after " + std::to_string(done) + " of " + std::to_string(total) +
                    (chart ? " cells" : " points"));
  }
};

// Runs `work(first, count)` over blocks of kLanes points of `count` on `threads` threads
// (1: on this thread only, e.g. inside a region that is already parallel), with progress
// on the calling thread when a clock is given, cancellation, and exceptions carried out.
void parallel_blocks(std::size_t count, int threads, ProgressClock* clock, std::atomic<std::size_t>& done,
                     const std::function<void(std::size_t, int)>& work) {
  const std::size_t blocks = (count + detail::kLanes - 1) / detail::kLanes;
  ErrorBox box;
  bool cancelled = false;
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const auto worker_scope = box.stop_others();
#pragma omp for schedule(dynamic, 4)
    for (long long b = 0; b < static_cast<long long>(blocks); ++b) {
      if (box.stop.load(std::memory_order_relaxed)) continue;
      const std::size_t first = static_cast<std::size_t>(b) * detail::kLanes;
      const int n = static_cast<int>(std::min<std::size_t>(detail::kLanes, count - first));
      try {
        work(first, n);
      } catch (...) {
        box.capture();
      }
      done += n;
      if (clock && omp_get_thread_num() == 0) {
        try {
          if (!clock->tick(done.load())) cancelled = true, box.stop = true;
        } catch (...) {
          box.capture();
        }
      }
    }
  }
  box.rethrow();
  if (cancelled) clock->cancel(done.load());
}

int thread_count(int requested) {
  if (requested < 0) throw InputError("threads must be >= 0 (0: all), got " + std::to_string(requested));
  return requested == 0 ? omp_get_max_threads() : requested;
}

// Writes one point's figures.
void store(Evaluations& r, std::size_t point, double phi, double rotation, double estimate, double damped_radius,
           bool hill_nonnegative, double hill_integral, double period, double tolerance) {
  r.phi[point] = phi;
  r.rotation_number[point] = rotation;
  r.hill_class[point] = static_cast<std::int8_t>(hill_class(phi, tolerance));
  r.damped_spectral_radius[point] = damped_radius;
  r.error_estimate[point] = estimate;
  r.lyapunov[point] = hill_nonnegative && hill_integral > 0 && period * hill_integral <= 4;
}

std::string key_text(const std::vector<double>& key) {
  std::string out = "(";
  for (std::size_t i = 0; i < key.size(); ++i) out += (i ? ", " : "") + format_value(key[i]);
  return out + ")";
}

// value(point, slot): the value of parameter index[slot] at a point.
using PointValue = std::function<double(std::size_t, std::size_t)>;

// The one evaluation behind charts and point lists: `count` points, each setting the
// family's parameters index[slot] to value(point, slot). `reserved` bytes (the result's
// arrays) count against the memory limit with the step tables.
class Evaluator {
 public:
  Evaluator(const char* what, const SystemFamily& family, const std::vector<int>& index, std::size_t count,
            PointValue value, const SweepOptions& options, std::size_t reserved, Evaluations& r)
      : what_(what), family_(family), index_(index), count_(count), value_(std::move(value)), options_(options), r_(r),
        unset_(family.unset()), fast_(options.path == SweepPath::fast),
        budget_(std::max(0.0, static_cast<double>(options.max_memory_bytes) - static_cast<double>(reserved))) {}

  void run(const SweepProgress& progress) {
    const auto start = Clock::now();
    const int threads = thread_count(options_.threads);
    // Checked here once: the cells use hill_class, which takes the tolerance as given.
    (void)hill_spectrum(0.0, 1.0, options_.boundary_tolerance);
    if (!(options_.progress_interval >= 0) || !std::isfinite(options_.progress_interval)) {
      throw InputError("sweep: progress_interval must be finite and >= 0 [s], got " +
                       format_value(options_.progress_interval));
    }
    if (!options_.bounds_only) allocate(r_, count_);
    r_.threads = threads;
    r_.error_estimate_trusted = fast_ && options_.fast.error_estimate;

    // Points in groups of equal values of the re-tabulating parameters (e.g. the orbit's
    // altitudes): contiguous runs of `order`, sorted by those values (a stable sort: the
    // order within a group is the points' order, and the groups' order is the values').
    std::vector<std::size_t>& retab = retab_;
    for (std::size_t k = 0; k < index_.size(); ++k) if (family_.retabulates(index_[k])) retab.push_back(k);
    order_.resize(count_);
    for (std::size_t i = 0; i < count_; ++i) order_[i] = i;
    std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end) of order_
    if (retab.empty()) {
      groups.emplace_back(0, count_);
    } else {
      auto less = [this, &retab](std::size_t a, std::size_t b) {
        for (std::size_t k : retab) {
          const double x = value_(a, k), y = value_(b, k);
          if (x < y) return true;
          if (y < x) return false;
        }
        return false;
      };
      std::stable_sort(order_.begin(), order_.end(), less);
      std::size_t begin = 0;
      for (std::size_t i = 1; i <= count_; ++i) {
        if (i == count_ || less(order_[begin], order_[i])) groups.emplace_back(begin, i), begin = i;
      }
    }
    r_.tabulations = groups.size();
    r_.grid_bounds.resize(groups.size());
    for (std::size_t g = 0; g < groups.size(); ++g) r_.grid_bounds[g].key = key_of(order_[groups[g].first]);
    for (const GridBound& b : options_.grid_bounds) given_.emplace(b.key, b.bound);
    if (options_.bounds_only) {
      bounds(groups, threads);
      r_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      return;
    }

    ProgressClock clock{progress, options_.progress_interval, count_, what_};
    std::atomic<std::size_t> done{0};
    std::vector<std::size_t> small;  // indices into groups
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (groups[g].second - groups[g].first < kPointsPerParallelGroup &&
          groups.size() >= static_cast<std::size_t>(threads)) {
        small.push_back(g);
        continue;
      }
      if (!clock.tick(done.load())) clock.cancel(done.load());
      group(groups[g].first, groups[g].second, r_.grid_bounds[g], threads, &clock, done, budget_);
    }
    // Small groups one per thread, each with its share of the tables' memory.
    ErrorBox box;
    bool cancelled = false;
    const double share = budget_ / threads;
#pragma omp parallel num_threads(threads)
    {
    const auto worker_scope = box.stop_others();
#pragma omp for schedule(dynamic, 1)
    for (long long i = 0; i < static_cast<long long>(small.size()); ++i) {
      if (box.stop.load(std::memory_order_relaxed)) continue;
      try {
        const auto& g = groups[small[i]];
        group(g.first, g.second, r_.grid_bounds[small[i]], 1, nullptr, done, share);
      } catch (...) {
        box.capture();
      }
      if (omp_get_thread_num() == 0) {
        try {
          if (!clock.tick(done.load())) cancelled = true, box.stop = true;
        } catch (...) {
          box.capture();
        }
      }
    }
    }
    box.rethrow();
    if (cancelled) clock.cancel(done.load());

    r_.inputs = family_.inputs();
    r_.inputs.insert(r_.inputs.end(), {{"path", to_string(options_.path)},
                                       ChartInput::number("fast_theta", options_.fast.theta),
                                       ChartInput::integer("fast_min_steps", options_.fast.min_steps),
                                       ChartInput::boolean("fast_error_estimate", options_.fast.error_estimate),
                                       ChartInput::boolean("error_estimate_trusted", r_.error_estimate_trusted),
                                       ChartInput::number("cvode_rtol", options_.cvode.rtol),
                                       ChartInput::number("cvode_atol", options_.cvode.atol),
                                       ChartInput::number("boundary_tolerance", options_.boundary_tolerance)});
    r_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  }

 private:
  void values_of(std::size_t point, std::vector<double>& v) const {
    v = unset_;
    for (std::size_t k = 0; k < index_.size(); ++k) v[index_[k]] = value_(point, k);
  }

  // The values of the re-tabulating parameters at a point: its group's key.
  std::vector<double> key_of(std::size_t point) const {
    std::vector<double> key;
    for (std::size_t k : retab_) key.push_back(value_(point, k));
    return key;
  }

  // The basis of a point's group (b's weights need it, hill_weights).
  std::shared_ptr<const BasisFunctions> basis_of(std::size_t point) const {
    std::vector<double> v;
    values_of(point, v);
    try {
      return family_.basis(v);
    } catch (const InputError& e) {  // values valid one by one, not together (apogee below perigee)
      throw InputError("point " + std::to_string(point) + ": " + e.what());
    }
  }

  // A group's own bound.
  Weights::Row group_bound(std::size_t begin, std::size_t end, int threads) const {
    const std::size_t* points = order_.data() + begin;
    return own_bound(*basis_of(points[0]), points, end - begin, threads);
  }

  // Every group's own bound (bounds_only): the groups on `threads` threads, one each.
  void bounds(const std::vector<std::pair<std::size_t, std::size_t>>& groups, int threads) {
    if (groups.size() < static_cast<std::size_t>(threads)) {  // few large groups: each on every thread
      for (std::size_t g = 0; g < groups.size(); ++g) {
        r_.grid_bounds[g].bound = group_bound(groups[g].first, groups[g].second, threads);
      }
      return;
    }
    ErrorBox box;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (long long g = 0; g < static_cast<long long>(groups.size()); ++g) {
      if (box.stop.load(std::memory_order_relaxed)) continue;
      try {
        r_.grid_bounds[g].bound = group_bound(groups[g].first, groups[g].second, 1);
      } catch (...) {
        box.capture();
      }
    }
    box.rethrow();
  }

  // max |w_b[j]| over n points (a max: exact, whatever the order or the split of the points).
  Weights::Row own_bound(const BasisFunctions& basis, const std::size_t* points, std::size_t n, int threads) const {
    // The weights can throw (a vehicle that is no rigid body): carried out of the region.
    Weights::Row bound{};
    ErrorBox box;
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
      const auto worker_scope = box.stop_others();
      Weights::Row local{};
      std::vector<double> v;
#pragma omp for schedule(static)
      for (long long i = 0; i < static_cast<long long>(n); ++i) {
        if (box.stop.load(std::memory_order_relaxed)) continue;
        try {
          // A chart of 9 million cells spends seconds here before its first cell: checked too.
          if (i % 4096 == 0) check_interrupt("sweep");
          values_of(points[i], v);
          const Weights::Row b = hill_weights(family_.weights(v), basis);
          for (int j = 0; j < kMaxBasis; ++j) local[j] = std::max(local[j], std::abs(b[j]));
        } catch (...) {
          box.capture();
        }
      }
#pragma omp critical(dipte_sweep_bound)
      for (int j = 0; j < kMaxBasis; ++j) bound[j] = std::max(bound[j], local[j]);
    }
    box.rethrow();
    return bound;
  }

  // The points order_[begin, end) of one group on `threads` threads (1: this one); `used`
  // receives the bound its grid is designed from.
  void group(std::size_t begin, std::size_t end, GridBound& used, int threads, ProgressClock* clock,
             std::atomic<std::size_t>& done, double max_bytes) {
    const std::size_t* points = order_.data() + begin;  // a pointer, not a binding: OpenMP and lambdas use it
    const std::size_t n = end - begin;
    const std::shared_ptr<const BasisFunctions> basis = basis_of(points[0]);
    const double T = basis->period();
    // The step grid serves every point of the group: its bound over them, or the one given.
    const bool given = !given_.empty();
    if (given) {
      const auto it = given_.find(used.key);
      if (it == given_.end()) {
        throw InputError("sweep: grid_bounds has no bound for the group of point " + std::to_string(points[0]) +
                         " (re-tabulating values " + key_text(used.key) + ")");
      }
      used.bound = it->second;
    } else {
      used.bound = own_bound(*basis, points, n, threads);
    }
    const Weights::Row& bound = used.bound;
    const detail::FastGrid grid = detail::fast_grid(
        *basis, bound, fast_ ? options_.fast : FastOptions{options_.fast.theta, options_.fast.min_steps, false},
        max_bytes);
    {
      std::lock_guard<std::mutex> lock(summary_mutex_);
      r_.steps_per_period = std::max<long>(r_.steps_per_period, static_cast<long>(grid.table.h.size()));
      r_.error_estimate_trusted = r_.error_estimate_trusted && basis->smooth();
    }
    const double tolerance = options_.boundary_tolerance;
    parallel_blocks(n, threads, clock, done, [&](std::size_t first_point, int lanes) {
      Weights w[detail::kLanes];
      Weights::Row b[detail::kLanes];
      const Weights* pw[detail::kLanes] = {};
      const Weights::Row* pb[detail::kLanes] = {};
      std::vector<double> v;
      for (int k = 0; k < lanes; ++k) {
        values_of(points[first_point + k], v);
        w[k] = family_.weights(v);
        b[k] = hill_weights(w[k], *basis);
        pw[k] = &w[k], pb[k] = &b[k];
        // A given bound below a point's weight would give it too coarse a grid.
        for (int j = 0; given && j < kMaxBasis; ++j) {
          if (std::abs(b[k][j]) > bound[j]) {
            throw InputError("sweep: grid_bounds gives " + format_value(bound[j]) + " for weight " +
                             std::to_string(j) + ", below |" + format_value(b[k][j]) + "| at point " +
                             std::to_string(points[first_point + k]));
          }
        }
      }
      // The fast points also give the sign of b and int b for Lyapunov's flag on the CVODE path.
      detail::FastCell out[detail::kLanes];
      detail::fast_cells(grid, pw, pb, lanes, out);
      for (int k = 0; k < lanes; ++k) {
        const std::size_t point = points[first_point + k];
        if (fast_) {
          const double radius =
              std::exp(0.5 * out[k].damping_integral) * hill_spectral_radius(out[k].phi);
          store(r_, point, out[k].phi, out[k].rotation_number, out[k].estimate, radius, out[k].hill_nonnegative, out[k].hill_integral, T, tolerance);
        } else {
          const FloquetResult f = floquet_cvode(AffineSystem(basis, w[k]), options_.cvode, tolerance);
          store(r_, point, f.phi, f.rotation_number, std::numeric_limits<double>::quiet_NaN(), f.damped_spectral_radius,
                out[k].hill_nonnegative, out[k].hill_integral, T, tolerance);
        }
      }
    });
  }

  const char* what_;
  const SystemFamily& family_;
  const std::vector<int>& index_;
  std::size_t count_;
  PointValue value_;
  const SweepOptions& options_;
  Evaluations& r_;
  std::vector<double> unset_;
  bool fast_;
  double budget_;
  std::vector<std::size_t> order_;
  std::vector<std::size_t> retab_;                    // slots of the re-tabulating parameters
  std::map<std::vector<double>, Weights::Row> given_;  // options_.grid_bounds by key
  std::mutex summary_mutex_;
};

}  // namespace

ChartResult sweep(const SystemFamily& family, const std::vector<SweepAxis>& axes, const SweepOptions& options,
                  const SweepProgress& progress) {
  std::vector<int> index;
  const std::vector<std::size_t> shape = prepare_axes(family, axes, options.max_memory_bytes, index);
  const Indexer ix(shape);
  ChartResult r;
  r.axes = axes;
  r.shape = shape;
  Evaluator("sweep", family, index, ix.cells(),
            [&axes, &ix](std::size_t cell, std::size_t k) { return axes[k].values[ix.index(cell, k)]; }, options,
            chart_bytes(ix.cells()), r)
      .run(progress);
  return r;
}

PointsResult evaluate_points(const SystemFamily& family, const std::vector<std::string>& names,
                             const std::vector<double>& values, const SweepOptions& options,
                             const SweepProgress& progress) {
  const std::string kind = family.kind();
  if (names.empty()) throw InputError(kind + " points: no parameter names (one column of values per name)");
  std::vector<int> index;
  std::set<std::string> seen;
  for (const auto& name : names) {
    index.push_back(family.index(name));
    if (!seen.insert(name).second) throw InputError(kind + " points: parameter '" + name + "' given twice");
  }
  const std::size_t k = names.size();
  if (values.empty() || values.size() % k != 0) {
    throw InputError(kind + " points: " + std::to_string(values.size()) + " values do not make rows of " +
                     std::to_string(k) + " (one per name); expected n x " + std::to_string(k) + " values, n >= 1");
  }
  const std::size_t n = values.size() / k;
  const long double bytes = static_cast<long double>(n) * static_cast<long double>(points_bytes(1, k));
  if (bytes > static_cast<long double>(options.max_memory_bytes)) {
    refuse_memory(kind + " points", static_cast<double>(n), static_cast<double>(bytes), options.max_memory_bytes);
  }
  static const std::string quick = "points";  // no message built per value unless one is bad
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      try {
        family.check(index[j], values[i * k + j], quick);
      } catch (const InputError&) {  // again, naming the point
        family.check(index[j], values[i * k + j], "point " + std::to_string(i) + " parameter '" + names[j] + "'");
        throw;
      }
    }
  }
  PointsResult r;
  r.names = names;
  r.values = values;
  const double* data = r.values.data();
  Evaluator("evaluation of points", family, index, n, [data, k](std::size_t point, std::size_t j) { return data[point * k + j]; }, options,
            points_bytes(n, k), r)
      .run(progress);
  return r;
}

ChartResult sweep_dipte(const DipteChartSpec& spec, const SweepProgress& progress) {
  // The roll-yaw options checked before the pitch chart is computed.
  RollYawOptions roll_yaw = roll_yaw_chart_options();
  if (spec.roll_yaw) {
    roll_yaw.reference = parse_roll_yaw_reference(spec.roll_yaw_reference);
    roll_yaw.path = spec.options.path;
    roll_yaw.threads = spec.options.threads;
    roll_yaw.boundary_tolerance = spec.options.boundary_tolerance;
    for (const SweepAxis& a : spec.axes) (void)model_parameter(a.name);  // a registry parameter, or InputError
  }
  // With a geometry the geometric parameters are axes too (the registry's give the same cells).
  ChartResult r = spec.model.geometry ? sweep(GeometryFamily(spec.model), spec.axes, spec.options, progress)
                                      : sweep(DipteFamily(spec.model), spec.axes, spec.options, progress);
  if (!spec.roll_yaw) return r;
  const RollYawChart c = roll_yaw_chart(spec.model, spec.axes, std::nullopt, roll_yaw, progress);
  r.roll_yaw_class.assign(c.classes.begin(), c.classes.end());
  r.roll_yaw_spectral_radius = c.spectral_radius;
  r.roll_yaw_error_estimate = c.error_estimate;
  r.inputs.insert(r.inputs.end(), {ChartInput::boolean("roll_yaw", true),
                                   {"roll_yaw_reference", to_string(roll_yaw.reference)},
                                   ChartInput::number("roll_yaw_fast_theta", roll_yaw.fast.theta),
                                   ChartInput::integer("roll_yaw_fast_min_steps", roll_yaw.fast.min_steps),
                                   ChartInput::integer("roll_yaw_steps_per_period", c.steps_per_period)});
  r.seconds += c.seconds;
  return r;
}

ChartResult sweep_mathieu(const MathieuChartSpec& spec, const SweepProgress& progress) {
  return sweep(MathieuFamily(), spec.axes, spec.options, progress);
}

PointsResult evaluate_points_dipte(const ModelSpec& model, const std::vector<std::string>& names,
                                   const std::vector<double>& values, const SweepOptions& options,
                                   const SweepProgress& progress) {
  return evaluate_points(SolarFamily(model), names, values, options, progress);
}

PointsResult evaluate_points_mathieu(const std::vector<std::string>& names, const std::vector<double>& values,
                                     const SweepOptions& options, const SweepProgress& progress) {
  return evaluate_points(MathieuFamily(), names, values, options, progress);
}

}  // namespace dipte
