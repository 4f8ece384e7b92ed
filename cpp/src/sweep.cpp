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
  return cells * (3 * sizeof(double) + 2 + sizeof(std::size_t));
}

namespace {

using Clock = std::chrono::steady_clock;

// Shape, validation and the memory check, before anything is allocated.
std::vector<std::size_t> prepare_axes(const std::vector<SweepAxis>& axes,
                                      const std::set<std::string>& allowed,
                                      std::size_t max_memory, const std::string& kind) {
  if (axes.empty()) throw InputError(kind + " chart: no axes");
  std::set<std::string> seen;
  std::vector<std::size_t> shape;
  long double cells = 1;
  for (const auto& a : axes) {
    if (!allowed.count(a.name)) {
      std::string names;
      for (const auto& n : allowed) names += (names.empty() ? "" : ", ") + n;
      throw InputError(kind + " chart: unknown axis '" + a.name + "' (valid: " + names + ")");
    }
    if (!seen.insert(a.name).second) throw InputError(kind + " chart: axis '" + a.name + "' given twice");
    if (a.values.empty()) throw InputError(kind + " chart: axis '" + a.name + "' is empty");
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      require_finite(a.values[i], "axis '" + a.name + "' value " + std::to_string(i));
    }
    shape.push_back(a.values.size());
    cells *= static_cast<long double>(a.values.size());
  }
  const long double bytes = cells * static_cast<long double>(chart_bytes(1));
  if (bytes > static_cast<long double>(max_memory)) {
    throw InputError(kind + " chart: " + format_value(static_cast<double>(cells)) + " cells need " +
                     format_value(static_cast<double>(bytes / (1 << 20))) + " MiB, above the limit max_memory_bytes = " +
                     format_value(static_cast<double>(max_memory) / (1 << 20)) + " MiB");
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

// Runs `work(first, count)` over blocks of kLanes cells of `cells` in parallel, with
// progress on the calling thread, cancellation, and exceptions carried out of the region.
void parallel_blocks(std::size_t count, int threads, const SweepProgress& progress,
                     std::size_t& done_before, std::size_t total,
                     const std::function<void(std::size_t, int)>& work) {
  const std::size_t blocks = (count + detail::kLanes - 1) / detail::kLanes;
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto last = Clock::now();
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
      if (omp_get_thread_num() == 0 && progress && Clock::now() - last > std::chrono::milliseconds(200)) {
        last = Clock::now();
        try {
          if (!progress(done_before + done.load(), total)) cancelled = true, stop = true;
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
          stop = true;
        }
      }
    }
  }
  if (error) std::rethrow_exception(error);
  if (cancelled) throw Cancelled("sweep cancelled after " + std::to_string(done_before + done.load()) + " of " +
                                 std::to_string(total) + " cells");
  done_before += count;
}

int thread_count(int requested) {
  if (requested < 0) throw InputError("threads must be >= 0 (0: all), got " + std::to_string(requested));
  return requested == 0 ? omp_get_max_threads() : requested;
}

// The per-cell Floquet figures from a Hill monodromy phi.
// phi of a propagated monodromy (row major); an overflowed one is hugely unstable.
double fast_phi(const double* m) {
  const double phi = 0.5 * (m[0] + m[3]);
  return std::isfinite(phi) ? phi : std::numeric_limits<double>::infinity();
}

// Writes one cell of a fast-path chart; estimate is nan when not computed.
void store_fast(ChartResult& r, std::size_t cell, double phi, double estimate, double period,
                double damping_integral, double min_b, double hill_integral, double tolerance) {
  const HillSpectrum s = hill_spectrum(phi, period, tolerance);
  r.phi[cell] = phi;
  r.hill_class[cell] = static_cast<std::int8_t>(s.classification);
  r.damped_spectral_radius[cell] = std::exp(0.5 * damping_integral) * s.spectral_radius;
  r.error_estimate[cell] = estimate;
  r.lyapunov[cell] = min_b >= 0 && hill_integral > 0 && period * hill_integral <= 4;
}

// The fast path for one batch of cells: phi and, when asked, the error estimate.
void propagate_batch(const detail::MagnusTable& table, const detail::ErrorGrids* grids, int functions, int n,
                     const double* c, double* phi, double* estimate, double* min_b) {
  double m[detail::kLanes * 4];
  detail::propagate(table, functions, n, c, m, min_b);
  for (int k = 0; k < n; ++k) phi[k] = fast_phi(m + 4 * k);
  if (grids) {
    detail::estimate_errors(*grids, functions, n, c, phi, estimate);
  } else {
    std::fill(estimate, estimate + n, std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace

ChartResult sweep_dipte(const DipteChartSpec& spec, const SweepProgress& progress) {
  const auto start = Clock::now();
  const std::vector<std::size_t> shape = prepare_axes(
      spec.axes, {"cma", "damping_sum", "inertia", "density_scale", "perigee_km", "apogee_km"},
      spec.max_memory_bytes, "DiPTE");
  if (spec.source != "exact" && spec.source != "fit") {
    throw InputError("coefficient source must be 'exact' or 'fit', got '" + spec.source + "'");
  }
  const int threads = thread_count(spec.threads);
  // Validate the base model once (vehicle, coefficients) before any work.
  require_positive(spec.density_scale, "density_scale");
  const Indexer ix(shape);
  auto axis_of = [&](const std::string& name) -> int {
    for (std::size_t k = 0; k < spec.axes.size(); ++k) if (spec.axes[k].name == name) return static_cast<int>(k);
    return -1;
  };
  const int a_cma = axis_of("cma"), a_w = axis_of("damping_sum"), a_J = axis_of("inertia"),
            a_s = axis_of("density_scale"), a_pe = axis_of("perigee_km"), a_ap = axis_of("apogee_km");
  auto value = [&](int axis, std::size_t cell, double base) {
    return axis < 0 ? base : spec.axes[axis].values[ix.index(cell, axis)];
  };
  for (int a : {a_J, a_s}) {
    if (a >= 0) for (double v : spec.axes[a].values) require_positive(v, "axis '" + spec.axes[a].name + "' value");
  }
  ChartResult r = allocate(spec.axes, shape);
  r.threads = threads;

  // Cells grouped by orbit (only perigee and apogee change the tabulated functions).
  std::map<std::pair<double, double>, std::vector<std::size_t>> by_orbit;
  for (std::size_t cell = 0; cell < ix.cells(); ++cell) {
    by_orbit[{value(a_ap, cell, spec.apogee_km), value(a_pe, cell, spec.perigee_km)}].push_back(cell);
  }
  const double l = spec.vehicle.reference_length;
  std::size_t done = 0;
  for (const auto& [altitudes, cells] : by_orbit) {
    const Orbit orbit = Orbit::from_altitudes_km(altitudes.first, altitudes.second);
    std::shared_ptr<CoefficientSource> source;
    if (spec.source == "exact") source = std::make_shared<ExactSource>(orbit, spec.profile);
    else source = std::make_shared<FitSource>(orbit, spec.profile, spec.fit);
    const double T = orbit.period();
    // b = c0 P + c1 Q' + c2 Q^2 with P = rho v^2, Q = rho v; f3 = Q for int d.
    auto coefficients = [&](std::size_t cell, double* c, double& w_area) {
      const double J = value(a_J, cell, spec.vehicle.inertia);
      const double s = value(a_s, cell, spec.density_scale);
      const double cma = value(a_cma, cell, spec.coefficients.cma);
      const double w = value(a_w, cell, spec.coefficients.damping_sum());
      const double A = spec.vehicle.reference_area * l * l / (4 * J);
      c[0] = -2 * A * cma / l * s;
      c[1] = 0.5 * A * w * s;
      c[2] = -0.25 * (A * w * s) * (A * w * s);
      w_area = A * w * s;  // d = w_area Q
    };
    double cmax[3] = {0, 0, 0};
    for (std::size_t cell : cells) {
      double c[3], unused;
      coefficients(cell, c, unused);
      for (int j = 0; j < 3; ++j) cmax[j] = std::max(cmax[j], std::abs(c[j]));
    }
    auto basis = [&](double t, double* f) {
      const Environment e = source->at(t);
      const double q = e.density * e.speed;
      f[0] = q * e.speed;
      f[1] = e.density_rate * e.speed + e.density * e.speed_rate;
      f[2] = q * q;
      f[3] = q;
    };
    auto bound = [&](double t) {
      double f[4];
      basis(t, f);
      return cmax[0] * std::abs(f[0]) + cmax[1] * std::abs(f[1]) + cmax[2] * std::abs(f[2]);
    };
    const std::vector<double> h = detail::design_steps(T, bound, spec.fast.theta, spec.fast.min_steps);
    const detail::MagnusTable table = detail::tabulate(T, h, 4, basis);
    r.steps_per_period = std::max<long>(r.steps_per_period, static_cast<long>(h.size()));
    double integral[4] = {0, 0, 0, 0};  // int f_j dt by 2-point Gauss on the grid
    for (std::size_t i = 0; i < h.size(); ++i) {
      for (int j = 0; j < 4; ++j) integral[j] += 0.5 * h[i] * (table.f[(2 * i) * 4 + j] + table.f[(2 * i + 1) * 4 + j]);
    }
    const bool fast = spec.path == SweepPath::fast;
    std::optional<detail::ErrorGrids> grids;
    if (fast && spec.fast.error_estimate) grids = detail::error_grids(T, h, 4, basis);

    parallel_blocks(cells.size(), threads, progress, done, ix.cells(), [&](std::size_t first, int n) {
      double c[detail::kLanes * 3] = {}, w_area[detail::kLanes] = {};
      for (int k = 0; k < n; ++k) coefficients(cells[first + k], c + 3 * k, w_area[k]);
      double phi[detail::kLanes], estimate[detail::kLanes], min_b[detail::kLanes];
      if (fast) {
        propagate_batch(table, grids ? &*grids : nullptr, 3, n, c, phi, estimate, min_b);
      } else {  // min b for Lyapunov's hypothesis, from the same tabulated grid
        double unused[detail::kLanes * 4];
        detail::propagate(table, 3, n, c, unused, min_b);
      }
      for (int k = 0; k < n; ++k) {
        const std::size_t cell = cells[first + k];
        const double* ck = c + 3 * k;
        const double hill_integral = ck[0] * integral[0] + ck[1] * integral[1] + ck[2] * integral[2];
        if (fast) {
          store_fast(r, cell, phi[k], estimate[k], T, w_area[k] * integral[3], min_b[k], hill_integral,
                     spec.boundary_tolerance);
          continue;
        }
        // Reference path: the cell's own model through CVODE.
        const double s = value(a_s, cell, spec.density_scale);
        Vehicle v = spec.vehicle;
        v.inertia = value(a_J, cell, spec.vehicle.inertia);
        v.reference_area *= s;  // rho -> s rho scales every coefficient as S does
        AeroCoefficients ac = spec.coefficients;
        ac.cma = value(a_cma, cell, spec.coefficients.cma);
        ac.cmq = value(a_w, cell, spec.coefficients.damping_sum()) - ac.cmadot;
        const ModelSystem system(PitchModel(source, v, ac, Forcing::none));
        const FloquetResult f = floquet_cvode(system, spec.cvode, spec.boundary_tolerance);
        r.phi[cell] = f.phi;
        r.hill_class[cell] = static_cast<std::int8_t>(f.hill.classification);
        r.damped_spectral_radius[cell] = f.damped_spectral_radius;
        r.lyapunov[cell] = min_b[k] >= 0 && hill_integral > 0 && T * hill_integral <= 4;
      }
    });
  }
  r.inputs = {{"kind", "dipte"},
              {"apogee_km", format_value(spec.apogee_km)},
              {"perigee_km", format_value(spec.perigee_km)},
              {"profile", spec.profile.source()},
              {"interpolation", to_string(spec.profile.interpolation())},
              {"source", spec.source},
              {"reference_area_m2", format_value(spec.vehicle.reference_area)},
              {"reference_length_m", format_value(spec.vehicle.reference_length)},
              {"inertia_kg_m2", format_value(spec.vehicle.inertia)},
              {"cmq", format_value(spec.coefficients.cmq)},
              {"cmadot", format_value(spec.coefficients.cmadot)},
              {"cma", format_value(spec.coefficients.cma)},
              {"density_scale", format_value(spec.density_scale)},
              {"path", to_string(spec.path)},
              {"fast_theta", format_value(spec.fast.theta)},
              {"fast_min_steps", std::to_string(spec.fast.min_steps)},
              {"cvode_rtol", format_value(spec.cvode.rtol)},
              {"cvode_atol", format_value(spec.cvode.atol)},
              {"boundary_tolerance", format_value(spec.boundary_tolerance)}};
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

ChartResult sweep_mathieu(const MathieuChartSpec& spec, const SweepProgress& progress) {
  const auto start = Clock::now();
  const std::vector<std::size_t> shape = prepare_axes(spec.axes, {"a", "q"}, spec.max_memory_bytes, "Mathieu");
  if (spec.axes.size() != 2) throw InputError("Mathieu chart: needs both axes 'a' and 'q'");
  const int threads = thread_count(spec.threads);
  const Indexer ix(shape);
  const int a_axis = spec.axes[0].name == "a" ? 0 : 1, q_axis = 1 - a_axis;
  ChartResult r = allocate(spec.axes, shape);
  r.threads = threads;
  double amax = 0, qmax = 0;
  for (double v : spec.axes[a_axis].values) amax = std::max(amax, std::abs(v));
  for (double v : spec.axes[q_axis].values) qmax = std::max(qmax, std::abs(v));
  // b = a * 1 + q * (-2 cos 2t).
  auto basis = [](double t, double* f) { f[0] = 1, f[1] = -2 * std::cos(2 * t); };
  const double T = pi;
  const std::vector<double> h = detail::design_steps(
      T, [&](double t) { return amax + 2 * qmax * std::abs(std::cos(2 * t)); }, spec.fast.theta, spec.fast.min_steps);
  const detail::MagnusTable table = detail::tabulate(T, h, 2, basis);
  r.steps_per_period = static_cast<long>(h.size());
  const bool fast = spec.path == SweepPath::fast;
  std::optional<detail::ErrorGrids> grids;
  if (fast && spec.fast.error_estimate) grids = detail::error_grids(T, h, 2, basis);
  std::size_t done = 0;
  parallel_blocks(ix.cells(), threads, progress, done, ix.cells(), [&](std::size_t first, int n) {
    double c[detail::kLanes * 2] = {};
    for (int k = 0; k < n; ++k) {
      c[2 * k] = spec.axes[a_axis].values[ix.index(first + k, a_axis)];
      c[2 * k + 1] = spec.axes[q_axis].values[ix.index(first + k, q_axis)];
    }
    double phi[detail::kLanes], estimate[detail::kLanes], min_b[detail::kLanes];
    if (fast) propagate_batch(table, grids ? &*grids : nullptr, 2, n, c, phi, estimate, min_b);
    for (int k = 0; k < n; ++k) {
      const std::size_t cell = first + k;
      const double a = c[2 * k], q = c[2 * k + 1];
      // Lyapunov from the closed forms: min b = a - 2|q|, int_0^pi b dt = a pi.
      const double min_hill = a - 2 * std::abs(q), hill_integral = a * T;
      if (fast) {
        store_fast(r, cell, phi[k], estimate[k], T, 0.0, min_hill, hill_integral, spec.boundary_tolerance);
      } else {
        const FloquetResult f = floquet_cvode(MathieuSystem(a, q), spec.cvode, spec.boundary_tolerance);
        r.phi[cell] = f.phi;
        r.hill_class[cell] = static_cast<std::int8_t>(f.hill.classification);
        r.damped_spectral_radius[cell] = f.damped_spectral_radius;
        r.lyapunov[cell] = min_hill >= 0 && hill_integral > 0 && T * hill_integral <= 4;
      }
    }
  });
  r.inputs = {{"kind", "mathieu"},
              {"path", to_string(spec.path)},
              {"fast_theta", format_value(spec.fast.theta)},
              {"fast_min_steps", std::to_string(spec.fast.min_steps)},
              {"boundary_tolerance", format_value(spec.boundary_tolerance)}};
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace dipte
