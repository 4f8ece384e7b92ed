#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "dipte/model_spec.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/coefficient_source.hpp"
#include "dipte/elliptic.hpp"
#include "dipte/periodic_spline.hpp"
#include "real_array.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {
namespace {

// Python passes enums as their names; the engine parses them (one place, one message).
BasisOptions basis_options(const std::string& family, const std::string& scaling,
                           const std::string& target, int harmonics, double m, bool search_m,
                           double m_max) {
  return BasisOptions{parse_basis_family(family), parse_argument_scaling(scaling),
                      parse_fit_target(target), harmonics, m, search_m, m_max};
}

template <class C>
void bind_evaluation(py::class_<C>& cls) {
  // With t checked as real numbers first, then the GIL released for the evaluation.
  const auto at = [](Eigen::ArrayXd (C::*of)(const Eigen::Ref<const Eigen::ArrayXd>&) const) {
    return [of](const C& c, const RealArray& t) {
      const auto times = t.vector("t");
      Interruptible guard;
      return (c.*of)(times);
    };
  };
  cls.def("values", at(&C::values), "t"_a, "f at times t [s]")
      .def("derivatives", at(&C::derivatives), "t"_a, "df/dt at times t [s]")
      .def("second_derivatives", at(&C::second_derivatives), "t"_a, "d2f/dt2 at times t [s]")
      .def("__call__", [](const C& c, const RealArray& t) { return py::vectorize([&c](double x) { return c.value(x); })(t.array); },
           "t"_a, "f at t [s] (a number or an array)")
      .def_property_readonly("period", &C::period, "T [s]")
      .def_property_readonly("target", [](const C& c) { return to_string(c.target()); },
                             "What was fitted or interpolated: linear (the values) or log (their logarithm)");
}

}  // namespace

void register_fit(py::module_& m) {
  py::class_<Jacobi>(m, "Jacobi", "sn, cn, dn at one argument")
      .def_readonly("sn", &Jacobi::sn, "sn(u | m) [-]")
      .def_readonly("cn", &Jacobi::cn, "cn(u | m) [-]")
      .def_readonly("dn", &Jacobi::dn, "dn(u | m) [-]");
  m.def("ellipk", [](const RealArray& mm) { return py::vectorize(&ellipk)(mm.array); }, "m"_a,
        "Complete elliptic integral K(m), parameter m = k^2 in [0, 1).");
  m.def("ellipj",
        [](const RealArray& u_in, const RealArray& m_in) {
          const auto& u = u_in.array;
          const auto& mm = m_in.array;
          auto sn = py::vectorize([](double x, double p) { return jacobi(x, p).sn; })(u, mm);
          auto cn = py::vectorize([](double x, double p) { return jacobi(x, p).cn; })(u, mm);
          auto dn = py::vectorize([](double x, double p) { return jacobi(x, p).dn; })(u, mm);
          return py::make_tuple(sn, cn, dn);
        },
        "u"_a, "m"_a,
        "(sn, cn, dn) at argument u and parameter m = k^2 in [0, 1), like scipy.special.ellipj.");

  py::class_<ResidualStats>(m, "ResidualStats", "Residuals of an approximation (data space).")
      .def_readonly("sum_squares", &ResidualStats::sum_squares, "S_r = sum (y - f)^2 [(unit of y)^2]")
      .def_readonly("rms", &ResidualStats::rms, "root mean square of y - f [unit of y]")
      .def_readonly("max_abs", &ResidualStats::max_abs, "max |y - f| [unit of y]")
      .def_readonly("max_rel", &ResidualStats::max_rel, "max |y - f| / |y| [-]");
  m.def("residual_stats", [](const RealArray& y, const RealArray& f) { return residual_stats(y.vector("y"), f.vector("f")); },
        "y"_a, "f"_a, "Residuals of f against y [unit of y].");

  py::class_<BasisSeries> series(m, "BasisSeries", "A fitted elliptic or Fourier series.");
  series
      .def(py::init([](const std::string& family, const std::string& scaling,
                       const std::string& target, int harmonics, double mm, double period,
                       Eigen::VectorXd coefficients) {
             return BasisSeries(parse_basis_family(family), parse_argument_scaling(scaling),
                                parse_fit_target(target), harmonics, mm, period,
                                std::move(coefficients));
           }),
           "family"_a, "scaling"_a, "target"_a, "harmonics"_a, "m"_a, "period"_a,
           "coefficients"_a)
      .def("basis_matrix",
           [](const BasisSeries& s, const RealArray& real_t) {
             const auto t = real_t.vector("t");
             Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Z(t.size(), s.columns());
             for (Eigen::Index i = 0; i < t.size(); ++i) s.basis_row(t[i], Z.row(i).data());
             return Z;
           },
           "t"_a, "The design matrix Z at times t [s] (column 0 is the constant).")
      .def_property_readonly("family", [](const BasisSeries& s) { return to_string(s.family()); }, basis_family_choices().alternatives().c_str())
      .def_property_readonly("scaling", [](const BasisSeries& s) { return to_string(s.scaling()); },
                             ("Argument scaling: " + argument_scaling_choices().alternatives()).c_str())
      .def_property_readonly("harmonics", &BasisSeries::harmonics, "Harmonics H [-]")
      .def_property_readonly("m", &BasisSeries::m, "elliptic parameter m = k^2 [-]")
      .def_property_readonly("quarter_period", &BasisSeries::quarter_period, "K(m), the complete elliptic integral [-]")
      .def_property_readonly("columns", &BasisSeries::columns, "Number of basis functions [-]")
      .def_property_readonly("coefficients", &BasisSeries::coefficients, "Weights of the basis functions [unit of the fitted quantity; for target log, of its logarithm: -]");
  bind_evaluation(series);

  py::class_<BasisFit>(m, "BasisFit", "A basis fit and its diagnostics.")
      .def_readonly("series", &BasisFit::series, "The fitted series (evaluate it at times [s])")
      .def_readonly("samples", &BasisFit::samples, "residuals at the fitting samples")
      .def_readonly("target_sum_squares", &BasisFit::target_sum_squares, "Sum of squared residuals in the fitted target's space [(unit of the target)^2; log target: -]")
      .def_readonly("rank", &BasisFit::rank, "Numerical rank of the design matrix Z [-]")
      .def_readonly("condition_number", &BasisFit::condition_number, "cond_2(Z) of the design matrix [-]")
      .def_readonly("periodicity_defect", &BasisFit::periodicity_defect, "|f(T) - f(0)| [unit of the fitted quantity]")
      .def_readonly("periodicity_defect_rate", &BasisFit::periodicity_defect_rate, "|f'(T) - f'(0)| [unit of the fitted quantity / s]")
      .def_readonly("fits_evaluated", &BasisFit::fits_evaluated, "Least-squares fits made by the search over m [-]");

  m.def("fit_basis",
        [](const RealArray& t, const RealArray& y,
           double period, const std::string& family, const std::string& scaling,
           const std::string& target, int harmonics, double mm, bool search_m, double m_max,
           const py::object& progress) {
          const BasisOptions options = basis_options(family, scaling, target, harmonics, mm, search_m, m_max);
          const auto tv = t.vector("t"), yv = y.vector("y");
          return with_progress(progress, [&](const Progress& p) { return fit_basis(tv, yv, period, options, p); });
        },
        "t"_a, "y"_a, "period"_a, "family"_a = to_string(BasisOptions{}.family),
        "scaling"_a = to_string(BasisOptions{}.scaling), "target"_a = to_string(BasisOptions{}.target),
        "harmonics"_a = BasisOptions{}.harmonics, "m"_a = BasisOptions{}.m, "search_m"_a = BasisOptions{}.search_m,
        "m_max"_a = BasisOptions{}.m_max, "progress"_a = py::none(),
        "Least-squares elliptic-basis fit of samples y(t) over one period T [s] (docs/model.md); "
        "progress(done, total) is called after every least-squares solve (the m search makes about 45).");

  py::class_<PeriodicSpline> spline(m, "PeriodicSpline", "Periodic cubic spline (baseline).");
  spline.def(py::init([](const RealArray& t, const RealArray& y, double period,
                         const std::string& target) {
               return PeriodicSpline(t.vector("t"), y.vector("y"), period, parse_fit_target(target));
             }),
             "t"_a, "y"_a, "period"_a, "target"_a = to_string(BasisOptions{}.target));
  bind_evaluation(spline);

  py::class_<OrbitSamples>(m, "OrbitSamples", "Samples over one orbit (SI).")
      .def_readonly("time", &OrbitSamples::time, "[s]")
      .def_readonly("density", &OrbitSamples::density, "[kg/m^3]")
      .def_readonly("speed", &OrbitSamples::speed, "Speed through the air [m/s] (|v_rel|, or v in still air)")
      .def_readonly("equation_of_centre", &OrbitSamples::equation_of_centre, "nu - M [rad]");
  m.def("sample_orbit",
        [](const Orbit& o, const DensityProfile& p, int samples, const std::string& sampling, bool co_rotating) {
          return sample_orbit(o, p, samples, parse_sampling(sampling), co_rotating);
        },
        "orbit"_a, "profile"_a, "samples"_a = FitSourceOptions{}.samples,
        "sampling"_a = to_string(FitSourceOptions{}.sampling), "co_rotating"_a = default_co_rotating,
        py::call_guard<Interruptible>(),
        "`samples` [-] samples of the orbit over one period (times [s], density [kg/m^3], speed through the air "
        "[m/s]: |v_rel| with co_rotating, else v); sampling uniform or paper.");
  m.def("sample_exact",
        [](const Orbit& o, const DensityProfile& p, const RealArray& times, bool co_rotating) {
          const auto t = times.vector("times");
          Interruptible guard;
          return sample_exact(o, p, t, co_rotating);
        },
        "orbit"_a, "profile"_a, "times"_a, "co_rotating"_a = default_co_rotating,
        "Density [kg/m^3], speed through the air [m/s] (|v_rel| with co_rotating, else v) and anomalies [rad] of "
        "the orbit at times [s].");
  m.def("held_out_times", &held_out_times, "period"_a, "samples"_a, "Midpoints [s] between `samples` uniform sample times over one period [s].");
}

}  // namespace dipte::bindings
