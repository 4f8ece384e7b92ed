#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <string>

#include "dipte/nonlinear_pitch.hpp"
#include "real_array.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

void register_nonlinear(py::module_& m) {
  py::class_<MomentCurve>(m, "MomentCurve",
                          "C_m(alpha) over the full circle (alpha [rad] from -pi to +pi, C_m [-]), "
                          "interpolated by a periodic cubic spline (docs/model.md).")
      .def(py::init([](const RealArray& alpha, const RealArray& moment) {
             return MomentCurve(alpha.vector("alpha"), moment.vector("moment"));
           }),
           "alpha"_a, "moment"_a)
      .def("value", &MomentCurve::value, "alpha"_a, "C_m [-] at alpha [rad].")
      .def("slope", &MomentCurve::slope, "alpha"_a, "dC_m/dalpha [1/rad] at alpha [rad].")
      .def_property_readonly("alpha", &MomentCurve::alpha, "the sample angles [rad]")
      .def_property_readonly("moment", &MomentCurve::moment, "the sampled C_m [-]")
      .def("__repr__", [](const MomentCurve& c) {
        return "MomentCurve(" + std::to_string(c.alpha().size()) + " samples over -180..180 deg, C_m from " +
               format_value(c.moment().minCoeff()) + " to " + format_value(c.moment().maxCoeff()) + ")";
      });

  py::class_<NonlinearPitchHistory>(m, "NonlinearPitchHistory",
                                    "A nonlinear pitch history: time [s], alpha [rad, unwrapped], "
                                    "alpha_rate [rad/s] and what the vehicle did.")
      .def_readonly("time", &NonlinearPitchHistory::time, "Times [s] since apogee")
      .def_readonly("alpha", &NonlinearPitchHistory::alpha, "Angle of attack alpha [rad], unwrapped")
      .def_readonly("alpha_rate", &NonlinearPitchHistory::alpha_rate, "alpha' [rad/s]")
      .def_property_readonly("motion", [](const NonlinearPitchHistory& h) { return to_string(h.motion); },
                             "'librates', 'tumbles' or 'other_attitude'")
      .def_readonly("full_turns", &NonlinearPitchHistory::full_turns, "net full turns relative to the flow [-]")
      .def_readonly("max_abs_alpha", &NonlinearPitchHistory::max_abs_alpha, "max |alpha| [rad]")
      .def_readonly("final_centre", &NonlinearPitchHistory::final_centre,
                    "centre of alpha's range over the last orbit [rad]")
      .def_property_readonly("moment_model",
                             [](const NonlinearPitchHistory& h) { return to_string(h.moment_model); },
                             "'curve' or 'small_angle' (C_m = C_ma alpha)")
      .def_readonly("stats", &NonlinearPitchHistory::stats, "CVODE's counters for the run")
      .def("__repr__", [](const NonlinearPitchHistory& h) {
        constexpr double deg = 180 / 3.14159265358979323846;
        const auto g4 = [](double x) {  // 4 significant digits: a summary, not the data
          char text[32];
          std::snprintf(text, sizeof text, "%.4g", x);
          return std::string(text);
        };
        return "NonlinearPitchHistory(" + to_string(h.motion) + ", " + std::to_string(h.full_turns) +
               " full turns, max |alpha| " + g4(h.max_abs_alpha * deg) + " deg, last orbit centred at " +
               g4(h.final_centre * deg) + " deg, " + std::to_string(h.time.size()) + " samples to t = " +
               g4(h.time[h.time.size() - 1]) + " s, C_m " + to_string(h.moment_model) + ", " +
               std::to_string(h.stats.steps) + " CVODE steps)";
      });

  m.def("simulate_nonlinear",
        [](const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
           const std::optional<MomentCurve>& curve, int points_per_orbit, const IntegratorOptions& options) {
          Interruptible guard;
          return simulate_nonlinear(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, options);
        },
        "model"_a, "alpha0"_a, "alpha_rate0"_a, "orbits"_a, "curve"_a = py::none(), "points_per_orbit"_a = 400,
        "options"_a = IntegratorOptions{},
        "Integrates the nonlinear pitch equation with CVODE from apogee (alpha0 [rad], alpha_rate0 [rad/s]) "
        "over `orbits` periods; without a curve C_m = C_ma alpha.");
}

}  // namespace dipte::bindings
