#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <string>

#include "dipte/errors.hpp"
#include "dipte/roll_yaw.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {
namespace {

RollYawOptions options(const std::string& reference, const IntegratorOptions& integrator, double boundary_tolerance,
                       const std::string& path, const FastOptions& fast, int threads) {
  RollYawOptions o;
  o.reference = parse_roll_yaw_reference(reference);
  o.integrator = integrator;
  o.boundary_tolerance = boundary_tolerance;
  o.path = parse_sweep_path(path);
  o.fast = fast;
  o.threads = threads;
  return o;
}

}  // namespace

void register_roll_yaw(py::module_& m) {
  py::class_<RollYawSpectrum>(m, "RollYawSpectrum", "The roll-yaw class of a 4 x 4 monodromy (docs/model.md).")
      .def_property_readonly("classification", [](const RollYawSpectrum& s) { return to_string(s.classification); },
                             roll_yaw_class_choices().alternatives().c_str())
      .def_readonly("multipliers", &RollYawSpectrum::multipliers, "The four multipliers, by decreasing modulus [-]")
      .def_readonly("spectral_radius", &RollYawSpectrum::spectral_radius, "max |lambda| [-]")
      .def_readonly("invariants", &RollYawSpectrum::invariants,
                    "(trace, sum of principal 2 x 2 minors, of 3 x 3 minors, det) of the monodromy [-]")
      .def_readonly("tolerance", &RollYawSpectrum::tolerance, "tau, the invariants' tolerance [-]")
      .def_readonly("repeated", &RollYawSpectrum::repeated, "+1 or -1 when that multiplier is repeated, else 0 [-]");
  m.def("roll_yaw_spectrum", &roll_yaw_spectrum, "monodromy"_a, "error_estimate"_a, "boundary_tolerance"_a = default_boundary_tolerance,
        "invariant_error"_a = -1.0,
        "The roll-yaw class of a 4 x 4 monodromy whose entries are accurate to error_estimate [-] (and whose "
        "invariants to invariant_error [-], when >= 0: tau is then 10 times it).");

  m.def("roll_yaw_matrix_at", &roll_yaw_matrix_at, "model"_a, "t"_a, "alpha"_a = 0.0, "alpha_rate"_a = 0.0,
        "alpha_accel"_a = 0.0,
        "A(t) [1/s^2, 1/s] of x' = A x, x = (phi [rad], psi [rad], phi' [rad/s], psi' [rad/s]), of the model at t [s] "
        "about the reference pitch alpha [rad], alpha' [rad/s], alpha'' [rad/s^2]: what both paths integrate.");

  py::class_<RollYawResult>(m, "RollYawResult", "The roll-yaw Floquet analysis about a reference pitch motion.")
      .def_readonly("monodromy", &RollYawResult::monodromy, "4 x 4 monodromy of (phi [rad], psi [rad], phi' [rad/s], psi' [rad/s]), in those units")
      .def_readonly("spectrum", &RollYawResult::spectrum, "RollYawSpectrum: class, multipliers, invariants")
      .def_property_readonly("classification", [](const RollYawResult& r) { return to_string(r.spectrum.classification); },
                             "the roll-yaw class")
      .def_property_readonly("multipliers", [](const RollYawResult& r) { return r.spectrum.multipliers; },
                             "the four multipliers [-]")
      .def_property_readonly("spectral_radius", [](const RollYawResult& r) { return r.spectrum.spectral_radius; },
                             "max |lambda| [-]")
      .def_readonly("error_estimate", &RollYawResult::error_estimate,
                    "max entry |M - M_loose| against a run at 100 times the tolerances [-]")
      .def_readonly("invariant_error", &RollYawResult::invariant_error,
                    "max |c_k - c_k,loose|: the invariants' change against the looser run [-]")
      .def_readonly("damping_integral", &RollYawResult::damping_integral, "int_0^T tr A dt [-]")
      .def_readonly("det_error", &RollYawResult::det_error, "|det M / exp(int tr A) - 1| (Liouville: 0) [-]")
      .def_property_readonly("reference", [](const RollYawResult& r) { return to_string(r.reference); },
                             roll_yaw_reference_choices().alternatives().c_str())
      .def_property_readonly("reference_label", [](const RollYawResult& r) { return reference_label(r.reference); },
                             "'periodic motion' or 'alpha = 0'")
      .def_readonly("reference_alpha0", &RollYawResult::reference_alpha0, "alpha_ref(0) [rad]")
      .def_readonly("reference_alpha_rate0", &RollYawResult::reference_alpha_rate0, "alpha_ref'(0) [rad/s]")
      .def_readonly("reference_max_abs_alpha", &RollYawResult::reference_max_abs_alpha, "max |alpha_ref| [rad]")
      .def_readonly("period", &RollYawResult::period, "T [s]")
      .def_readonly("stats", &RollYawResult::stats, "CVODE's counters (the tight run; zero on the fast path)")
      .def_property_readonly("path", [](const RollYawResult& r) { return to_string(r.path); },
                             "'cvode' or 'fast': how the monodromy was computed")
      .def_readonly("steps", &RollYawResult::steps, "the fast path's steps a period [-] (0 on the CVODE path)")
      .def("__repr__", [](const RollYawResult& r) {
        return "RollYawResult(" + to_string(r.spectrum.classification) + " about " + reference_label(r.reference) +
               ", max |lambda| = " + format_value(r.spectrum.spectral_radius) + ", error estimate " +
               format_value(r.error_estimate) + ")";
      });
  m.def("roll_yaw_floquet",
        [](const PitchModel& model, const std::optional<MomentCurve>& curve, const std::string& reference,
           const IntegratorOptions& integrator, double boundary_tolerance, const std::string& path,
           const FastOptions& fast) {
          Interruptible guard;
          const RollYawOptions o = options(reference, integrator, boundary_tolerance, path, fast, 0);
          return roll_yaw_floquet(model, curve, o);
        },
        "model"_a, "curve"_a = py::none(), py::kw_only(), "reference"_a = to_string(RollYawOptions{}.reference),
        "integrator"_a = RollYawOptions{}.integrator, "boundary_tolerance"_a = RollYawOptions{}.boundary_tolerance,
        "path"_a = to_string(RollYawOptions{}.path), "fast"_a = RollYawOptions{}.fast,
        "Roll-yaw Floquet analysis of the model about the reference pitch motion: 'periodic_motion' "
        "(the forced periodic pitch, kepler forcing) or 'alpha_zero' (a comparison only); path 'cvode' (the "
        "default) or 'fast' (sixth-order Magnus, Richardson's estimate).");

  py::class_<RollYawChart>(m, "RollYawChart", "The roll-yaw class over a grid of registry parameters (CVODE path).")
      .def_readonly("axes", &RollYawChart::axes, "SweepAxis list, the first the slowest")
      .def_property_readonly("reference", [](const RollYawChart& c) { return to_string(c.reference); },
                             roll_yaw_reference_choices().alternatives().c_str())
      .def_readonly("classes", &RollYawChart::classes,
                    "per cell [-]: 0 stable, 1 neutral, 2 unstable, 3 asymptotically_stable, 4 boundary, -1 no "
                    "periodic reference")
      .def_readonly("spectral_radius", &RollYawChart::spectral_radius, "per cell max |lambda| [-] (NaN where -1)")
      .def_readonly("error_estimate", &RollYawChart::error_estimate, "per cell monodromy error estimate [-]")
      .def_property_readonly("path", [](const RollYawChart& c) { return to_string(c.path); }, "'fast' or 'cvode'")
      .def_readonly("steps_per_period", &RollYawChart::steps_per_period,
                    "the fast path's largest grid over the cells [steps per period] (0 on the CVODE path)")
      .def_readonly("seconds", &RollYawChart::seconds, "wall time [s]");
  m.def("roll_yaw_chart",
        [](const ModelSpec& spec, const std::vector<SweepAxis>& axes, const std::optional<MomentCurve>& curve,
           const std::string& reference, const IntegratorOptions& integrator, double boundary_tolerance,
           const std::string& path, const FastOptions& fast, int threads) {
          Interruptible guard;
          const RollYawOptions o = options(reference, integrator, boundary_tolerance, path, fast, threads);
          return roll_yaw_chart(spec, axes, curve, o);
        },
        "spec"_a, "axes"_a, "curve"_a = py::none(), py::kw_only(), "reference"_a = to_string(RollYawOptions{}.reference),
        "integrator"_a = RollYawOptions{}.integrator, "boundary_tolerance"_a = RollYawOptions{}.boundary_tolerance,
        "path"_a = to_string(roll_yaw_chart_options().path), "fast"_a = RollYawOptions{}.fast,
        "threads"_a = RollYawOptions{}.threads,
        "The roll-yaw class at every cell of a grid over registry axes (SweepAxis list): path 'fast' (the default) "
        "or 'cvode'; threads 0: OpenMP's default.");
}

}  // namespace dipte::bindings
