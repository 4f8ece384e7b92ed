#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "dipte/chart_io.hpp"
#include "dipte/lyapunov.hpp"
#include "dipte/solar.hpp"
#include "dipte/sweep.hpp"
#include "properties.hpp"  // setter(): a property setter named value
#include "real_array.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {
namespace {

// Moves a vector into a NumPy array of the chart's shape without copying.
template <class T>
py::array_t<T> to_numpy(std::vector<T>&& v, const std::vector<std::size_t>& shape) {
  auto* heap = new std::vector<T>(std::move(v));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  std::vector<py::ssize_t> dims(shape.begin(), shape.end());
  return py::array_t<T>(dims, heap->data(), owner);
}

// The per-point arrays (moved, not copied) and the summary of any evaluation. A bounds-only
// run has no arrays: they come back empty, not of the chart's shape.
py::dict evaluations_dict(Evaluations&& r, const std::vector<std::size_t>& result_shape) {
  const std::vector<std::size_t> shape = r.phi.empty() ? std::vector<std::size_t>{0} : result_shape;
  const bool estimated = std::any_of(r.error_estimate.begin(), r.error_estimate.end(),
                                     [](double e) { return std::isfinite(e); });
  if (estimated && !r.error_estimate_trusted) warn_untrusted_estimate("sweep");
  py::dict out;
  out["phi"] = to_numpy(std::move(r.phi), shape);
  out["rotation_number"] = to_numpy(std::move(r.rotation_number), shape);
  out["damped_spectral_radius"] = to_numpy(std::move(r.damped_spectral_radius), shape);
  out["error_estimate"] = to_numpy(std::move(r.error_estimate), shape);
  out["hill_class"] = to_numpy(std::move(r.hill_class), shape);
  out["lyapunov"] = to_numpy(std::move(r.lyapunov), shape);
  py::dict inputs;
  for (const ChartInput& in : r.inputs) {
    py::str key(in.name);
    switch (in.type) {
      case ChartInput::Type::number: inputs[key] = py::float_(std::strtod(in.text.c_str(), nullptr)); break;
      case ChartInput::Type::integer: inputs[key] = py::int_(std::stoll(in.text)); break;
      case ChartInput::Type::boolean: inputs[key] = py::bool_(in.text == "true"); break;
      case ChartInput::Type::text: inputs[key] = in.text; break;
    }
  }
  out["inputs"] = inputs;
  out["steps_per_period"] = r.steps_per_period;
  out["error_estimate_trusted"] = r.error_estimate_trusted;
  out["tabulations"] = r.tabulations;
  out["seconds"] = r.seconds;
  out["threads"] = r.threads;
  out["grid_bounds"] = r.grid_bounds;
  return out;
}

template <class Spec, class Fn>
py::dict run(const Spec& spec, const py::object& progress, Fn sweep) {
  ChartResult r = with_progress(progress, [&](const SweepProgress& p) { return sweep(spec, p); });
  py::list axes;
  for (const auto& a : r.axes) axes.append(py::make_tuple(a.name, py::array_t<double>(a.values.size(), a.values.data())));
  const std::vector<std::size_t> shape = r.shape;
  py::dict out = evaluations_dict(std::move(r), shape);
  out["axes"] = axes;
  if (!r.roll_yaw_class.empty()) {  // the chart's own members: evaluations_dict moved the base's only
    out["roll_yaw_class"] = to_numpy(std::move(r.roll_yaw_class), shape);
    out["roll_yaw_spectral_radius"] = to_numpy(std::move(r.roll_yaw_spectral_radius), shape);
    out["roll_yaw_error_estimate"] = to_numpy(std::move(r.roll_yaw_error_estimate), shape);
  }
  return out;
}

// Points from Python: names and a C-ordered (n, k) array of values (any float array is
// converted; a 1-D array with one name is n points).
template <class Fn>
py::dict run_points(const std::vector<std::string>& names, const RealArray& real_values,
                    const py::object& progress, Fn evaluate) {
  const auto& values = real_values.array;
  if (values.ndim() > 2 || (values.ndim() == 2 && static_cast<std::size_t>(values.shape(1)) != names.size()) ||
      (values.ndim() < 2 && names.size() != 1)) {
    std::string shape;
    for (py::ssize_t d = 0; d < values.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(values.shape(d));
    throw InputError("points: values must be an array of shape (n, " + std::to_string(names.size()) +
                     ") (one column per name), got shape (" + shape + ")");
  }
  std::vector<double> flat(values.data(), values.data() + values.size());
  PointsResult r = with_progress(progress, [&](const SweepProgress& p) { return evaluate(names, flat, p); });
  const std::vector<std::size_t> shape{r.points()};
  py::list columns;
  for (const auto& n : r.names) columns.append(n);
  auto* heap = new std::vector<double>(std::move(r.values));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  py::array_t<double> table({static_cast<py::ssize_t>(shape[0]), static_cast<py::ssize_t>(names.size())}, heap->data(), owner);
  py::dict out = evaluations_dict(std::move(r), shape);
  out["names"] = columns;
  out["values"] = table;
  return out;
}

SweepOptions make_options(const std::string& path, const FastOptions& fast, const IntegratorOptions& cvode,
                          double boundary_tolerance, std::size_t max_memory_bytes, int threads, double progress_interval,
                          std::vector<GridBound> grid_bounds = {}, bool bounds_only = false) {
  return SweepOptions{parse_sweep_path(path), fast,    cvode, boundary_tolerance, max_memory_bytes, threads,
                      progress_interval,      std::move(grid_bounds), bounds_only};
}

}  // namespace

void register_sweep(py::module_& m) {
  py::class_<SweepAxis>(m, "SweepAxis", "A chart axis: parameter name and values.")
      .def(py::init([](std::string name, const RealArray& values) {
             const auto v = values.vector("axis values");
             return SweepAxis{std::move(name), std::vector<double>(v.begin(), v.end())};
           }),
           "name"_a, "values"_a)
      .def_readonly("name", &SweepAxis::name, "Registry parameter name (or a, q; scale factors for a system)")
      .def_readonly("values", &SweepAxis::values, "Values [the parameter's unit]")
      .def("__repr__", [](const SweepAxis& a) {
        std::string out = "SweepAxis('" + a.name + "', " + std::to_string(a.values.size()) + " values";
        if (!a.values.empty()) out += " from " + format_value(a.values.front()) + " to " + format_value(a.values.back());
        return out + ")";
      });
  m.def("linear_axis", &linear_axis, "name"_a, "start"_a, "stop"_a, "n"_a, "A SweepAxis of n values [the parameter's unit] evenly spaced from start to stop.");
  m.def("log_axis", &log_axis, "name"_a, "start"_a, "stop"_a, "n"_a, "A SweepAxis of n values [the parameter's unit] evenly spaced in log from start to stop (both > 0).");
  m.def("chart_bytes", &chart_bytes, "cells"_a, "Memory [bytes] a chart of `cells` cells takes (what the memory budget is checked against).");

  py::class_<GridBound>(m, "GridBound",
                        "The step grid's bound of one group of points: key (the re-tabulating parameters' values) "
                        "and bound (max |w_b[j]| over the group's points); docs/distributed.md.")
      .def(py::init([](std::vector<double> key, const Weights::Row& bound) { return GridBound{std::move(key), bound}; }),
           "key"_a, "bound"_a)
      .def_readonly("key", &GridBound::key, "Values of the re-tabulating parameters [their units]")
      .def_readonly("bound", &GridBound::bound, "max |w_b[j]| over the group's points [-]")
      .def("__repr__", [](const GridBound& b) { return "GridBound(" + std::to_string(b.key.size()) + " key values)"; });
  py::class_<SweepOptions>(m, "SweepOptions", "How charts and point lists are computed (the [sweep] options).")
      .def(py::init(&make_options), "path"_a = to_string(SweepOptions{}.path), "fast"_a = SweepOptions{}.fast, "cvode"_a = SweepOptions{}.cvode,
           "boundary_tolerance"_a = SweepOptions{}.boundary_tolerance,
           "max_memory_bytes"_a = SweepOptions{}.max_memory_bytes, "threads"_a = SweepOptions{}.threads,
           "progress_interval"_a = SweepOptions{}.progress_interval, "grid_bounds"_a = std::vector<GridBound>{},
           "bounds_only"_a = false)
      .def_property_readonly("path", [](const SweepOptions& o) { return to_string(o.path); }, sweep_path_choices().alternatives().c_str())
      .def_readonly("fast", &SweepOptions::fast, "Options of the fast path")
      .def_readonly("cvode", &SweepOptions::cvode, "CVODE options of the cvode path")
      .def_readonly("boundary_tolerance", &SweepOptions::boundary_tolerance, "||phi| - 1| below which a point is on the boundary [-]")
      .def_readonly("max_memory_bytes", &SweepOptions::max_memory_bytes, "Memory budget of a chart [bytes]")
      .def_readonly("threads", &SweepOptions::threads, "Threads [-] (0: all cores)")
      .def_readonly("progress_interval", &SweepOptions::progress_interval, "Seconds between progress calls [s]")
      .def_readonly("grid_bounds", &SweepOptions::grid_bounds, "Step-grid bounds given per group (GridBound list; empty: designed from the points)")
      .def_readonly("bounds_only", &SweepOptions::bounds_only, "Compute only the step-grid bounds, not the points");
  py::class_<DipteChartSpec>(m, "DipteChartSpec", "A DiPTE stability chart: a ModelSpec, axes and the sweep options.")
      .def(py::init([](std::vector<SweepAxis> axes, std::optional<ModelSpec> model, const std::string& path,
                       const FastOptions& fast, const IntegratorOptions& cvode, double boundary_tolerance,
                       std::size_t max_memory_bytes, int threads, double progress_interval, bool roll_yaw,
                       const std::string& roll_yaw_reference) {
             DipteChartSpec s;
             if (model) s.model = *model;
             s.axes = std::move(axes);
             s.options = make_options(path, fast, cvode, boundary_tolerance, max_memory_bytes, threads, progress_interval);
             s.roll_yaw = roll_yaw;
             s.roll_yaw_reference = roll_yaw_reference;
             return s;
           }),
           "axes"_a = DipteChartSpec{}.axes, "model"_a = py::none(), "path"_a = to_string(SweepOptions{}.path),
           "fast"_a = SweepOptions{}.fast, "cvode"_a = SweepOptions{}.cvode,
           "boundary_tolerance"_a = SweepOptions{}.boundary_tolerance,
           "max_memory_bytes"_a = SweepOptions{}.max_memory_bytes, "threads"_a = SweepOptions{}.threads,
           "progress_interval"_a = SweepOptions{}.progress_interval, "roll_yaw"_a = DipteChartSpec{}.roll_yaw,
           "roll_yaw_reference"_a = DipteChartSpec{}.roll_yaw_reference)
      .def_property("roll_yaw", getter(&DipteChartSpec::roll_yaw), setter(&DipteChartSpec::roll_yaw),
                    "The roll-yaw verdict beside pitch's at every cell (false: the pitch chart alone)")
      .def_property("roll_yaw_reference", getter(&DipteChartSpec::roll_yaw_reference),
                    setter(&DipteChartSpec::roll_yaw_reference),
                    "The roll-yaw reference: 'periodic_motion' or 'alpha_zero'")
      .def_property("axes", getter(&DipteChartSpec::axes), setter(&DipteChartSpec::axes), "The chart's axes (SweepAxis list; assigning copies)")
      .def_property("model", getter(&DipteChartSpec::model), setter(&DipteChartSpec::model), "The ModelSpec every cell starts from (assigning copies)")
      .def_property("options", getter(&DipteChartSpec::options), setter(&DipteChartSpec::options), "The SweepOptions (assigning copies)")
      .def_property_readonly("threads", [](const DipteChartSpec& s) { return s.options.threads; }, "Threads [-] (0: all cores)");
  m.def("sweep_dipte",
        [](const DipteChartSpec& spec, const py::object& progress) { return run(spec, progress, &sweep_dipte); },
        "spec"_a, "progress"_a = py::none(),
        "Floquet analysis at every cell of a DiPTE chart; progress(done, total) is called "
        "about every spec's progress_interval (0.2 s); Ctrl-C stops it. Returns a dict of NumPy arrays and inputs.");

  m.attr("mathieu_fast_options") = MathieuChartSpec{}.options.fast;  // a Mathieu chart's fast-path default
  m.attr("roll_yaw_class_legend") = roll_yaw_class_legend();  // what chart files say the roll-yaw codes mean
  using PointValues = RealArray;
  m.def("evaluate_points_dipte",
        [](const ModelSpec& model, const std::vector<std::string>& names, const PointValues& values,
           const SweepOptions& options, const py::object& progress) {
          return run_points(names, values, progress, [&](const auto& n, const auto& v, const SweepProgress& p) {
            return evaluate_points_dipte(model, n, v, options, p);
          });
        },
        "model"_a, "names"_a, "values"_a, "options"_a = SweepOptions{}, "progress"_a = py::none(),
        "Floquet analysis of a DiPTE model at a list of points: values of shape (n, len(names)) over registry "
        "parameters and 'f107' (solar activity [sfu], 70-250). Returns a dict of NumPy arrays of length n.");
  m.def("evaluate_points_mathieu",
        [](const std::vector<std::string>& names, const PointValues& values, const SweepOptions& options,
           const py::object& progress) {
          return run_points(names, values, progress, [&](const auto& n, const auto& v, const SweepProgress& p) {
            return evaluate_points_mathieu(n, v, options, p);
          });
        },
        "names"_a, "values"_a, "options"_a = MathieuChartSpec{}.options, "progress"_a = py::none(),
        "Mathieu x'' + (a - 2q cos 2t) x = 0 at a list of points over 'a' and 'q' (one left out is 0).");
  m.def("solar_profile",
        [](double f107, const std::string& interpolation) { return solar_profile(f107, parse_interpolation(interpolation)); },
        "f107"_a, "interpolation"_a = to_string(default_interpolation),
        "The density profile at F10.7 = f107 [sfu] in [70, 250]: log density interpolated linearly in F10.7 "
        "between the embedded low (70), mean (150) and high (250) profiles at their altitudes.");

  py::class_<MathieuChartSpec>(m, "MathieuChartSpec", "A chart of x'' + (a - 2q cos 2t) x = 0.")
      .def(py::init([](std::vector<SweepAxis> axes, const std::string& path, const FastOptions& fast,
                       const IntegratorOptions& cvode, double boundary_tolerance, int threads) {
             MathieuChartSpec s;
             s.axes = std::move(axes);
             s.options.path = parse_sweep_path(path);
             s.options.fast = fast, s.options.cvode = cvode, s.options.boundary_tolerance = boundary_tolerance;
             s.options.threads = threads;
             return s;
           }),
           "axes"_a = MathieuChartSpec{}.axes, "path"_a = to_string(MathieuChartSpec{}.options.path), "fast"_a = MathieuChartSpec{}.options.fast,
           "cvode"_a = SweepOptions{}.cvode, "boundary_tolerance"_a = SweepOptions{}.boundary_tolerance,
           "threads"_a = SweepOptions{}.threads);
  m.def("sweep_mathieu",
        [](const MathieuChartSpec& spec, const py::object& progress) { return run(spec, progress, &sweep_mathieu); },
        "spec"_a, "progress"_a = py::none(), "A Mathieu stability chart: a dict of NumPy arrays and inputs (progress(done, total) is called now and then).");

  struct SystemChart {
    std::shared_ptr<const PeriodicSystem> system;
    std::vector<SweepAxis> axes;
    SweepOptions options;
  };
  m.def("sweep_system",
        [](std::shared_ptr<PeriodicSystem> system, std::vector<SweepAxis> axes, const std::string& path,
           const FastOptions& fast, const IntegratorOptions& cvode, double boundary_tolerance, int threads,
           const py::object& progress) {
          const SystemChart chart{system, std::move(axes),
                                  SweepOptions{parse_sweep_path(path), fast, cvode, boundary_tolerance,
                                               SweepOptions{}.max_memory_bytes, threads}};
          return run(chart, progress, [](const SystemChart& c, const SweepProgress& p) {
            return sweep(ScaledFamily(c.system), c.axes, c.options, p);
          });
        },
        "system"_a, "axes"_a, "path"_a = to_string(SweepOptions{}.path), "fast"_a = SweepOptions{}.fast,
        "cvode"_a = SweepOptions{}.cvode, "boundary_tolerance"_a = SweepOptions{}.boundary_tolerance,
        "threads"_a = SweepOptions{}.threads, "progress"_a = py::none(),
        "A chart of any periodic system (tabulated, series, Meissner, a Python subclass) over "
        "'stiffness_scale' (k -> s_k k) and 'damping_scale' (d -> s_d d); both 1 is the system itself.");

  py::class_<LyapunovCoefficients>(m, "LyapunovCoefficients", "I1, I2, k1, k2, k3 by one quadrature.")
      .def_readonly("I1", &LyapunovCoefficients::I1, "int rho v^2 dt over one period [kg/(m s)]")
      .def_readonly("I2", &LyapunovCoefficients::I2, "int s^2 rho^2 v^2 dt [kg^2/(m^4 s)]")
      .def_readonly("k0", &LyapunovCoefficients::k0, "[1/s]: the gravity gradient's part of int b")
      .def_readonly("k1", &LyapunovCoefficients::k1, "[1/s]")
      .def_readonly("k2", &LyapunovCoefficients::k2, "[1/s] (zero for any periodic model)")
      .def_readonly("k3", &LyapunovCoefficients::k3, "[1/s]");
  py::class_<LyapunovReduction>(m, "LyapunovReduction", "Lyapunov's criterion and the paper's reduction.")
      .def_readonly("trapezoid", &LyapunovReduction::trapezoid, "Coefficients by the trapezoid rule")
      .def_readonly("boole", &LyapunovReduction::boole, "Coefficients by Boole's rule")
      .def_readonly("adaptive", &LyapunovReduction::adaptive, "Coefficients by adaptive Simpson quadrature")
      .def_readonly("samples", &LyapunovReduction::samples, "Quadrature nodes [-]")
      .def_readonly("period", &LyapunovReduction::period, "T [s]")
      .def_readonly("damping_sum", &LyapunovReduction::damping_sum, "Design w = C_mq + C_madot [-]")
      .def_readonly("cma", &LyapunovReduction::cma, "Design C_ma [-]")
      .def_readonly("hill_integral", &LyapunovReduction::hill_integral, "int_0^T b dt [1/s]")
      .def_readonly("lyapunov_number", &LyapunovReduction::lyapunov_number, "T int_0^T b dt [-]; Lyapunov needs <= 4")
      .def_readonly("min_hill", &LyapunovReduction::min_hill, "min b(t) [1/s^2]")
      .def_readonly("hypothesis_holds", &LyapunovReduction::hypothesis_holds, "b(t) >= 0 at every node (the Lemma's hypothesis)")
      .def_readonly("admissible", &LyapunovReduction::admissible, "The design C_ma lies in Lyapunov's admissible interval")
      .def_readonly("lyapunov_stable", &LyapunovReduction::lyapunov_stable, "Hypothesis holds and 0 < T int b dt <= 4")
      .def_readonly("cma_low", &LyapunovReduction::cma_low, "Lower end of the admissible C_ma interval [-]")
      .def_readonly("cma_high", &LyapunovReduction::cma_high, "Upper end (exclusive) of the admissible C_ma interval [-]")
      .def_readonly("discriminant", &LyapunovReduction::discriminant, "Delta = k2^2 - 4 k3 (k1 C_ma - 4/T) [1/s^2]")
      .def_readonly("w1", &LyapunovReduction::w1, "Lower root in w of the admissible region [-]")
      .def_readonly("w2", &LyapunovReduction::w2, "Upper root in w of the admissible region [-]");
  m.def("lyapunov_reduction", &lyapunov_reduction, "model"_a, "samples"_a = 504, "Lyapunov's criterion and the paper's reduction for a model, by quadrature on `samples` nodes [-].");
}

}  // namespace dipte::bindings
