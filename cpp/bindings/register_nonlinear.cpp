#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <string>

#include "dipte/continuation.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"
#include "dipte/periodic_motion.hpp"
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

  m.def("plate_moment_curve", &plate_moment_curve, "cma"_a,
        "C_m = C_ma sin alpha max(cos alpha, 0) over the full circle (every 0.5 deg): a flat plate behind the centre "
        "of mass in free-molecular flow; aero.moment_curve = 'plate'.");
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

  py::class_<PeriodicMotion>(m, "PeriodicMotion",
                             "The forced T-periodic motion of the nonlinear pitch equation and the Floquet result "
                             "of the variational equation about it (docs/model.md).")
      .def_readonly("converged", &PeriodicMotion::converged, "Newton shooting converged to the tolerance")
      .def_readonly("iterations", &PeriodicMotion::iterations, "Newton iterations [-]")
      .def_readonly("residual", &PeriodicMotion::residual,
                    "max(|delta alpha|, |delta alpha'| T / (2 pi)) over one period at the last iterate [rad]")
      .def_readonly("alpha0", &PeriodicMotion::alpha0, "alpha at t = 0 (apogee) on the periodic motion [rad]")
      .def_readonly("alpha_rate0", &PeriodicMotion::alpha_rate0, "alpha' at t = 0 [rad/s]")
      .def_readonly("max_abs_alpha", &PeriodicMotion::max_abs_alpha, "max |alpha| over the sampled period [rad]")
      .def_readonly("time", &PeriodicMotion::time, "One period's sample times [s]")
      .def_readonly("alpha", &PeriodicMotion::alpha, "alpha at those times [rad]")
      .def_readonly("alpha_rate", &PeriodicMotion::alpha_rate, "alpha' at those times [rad/s]")
      .def_readonly("steps", &PeriodicMotion::steps, "The fast path's collocation steps a period [-] (0 on the CVODE path)")
      .def_readonly("floquet", &PeriodicMotion::floquet,
                    "FloquetResult of the variational equation about the motion (phi, class, rho, lambda_D)")
      .def("__repr__", [](const PeriodicMotion& p) {
        return std::string("PeriodicMotion(") + (p.converged ? "converged" : "NOT converged") + " in " +
               std::to_string(p.iterations) + " iterations, max |alpha| " + format_value(p.max_abs_alpha * 180 / pi) +
               " deg, about it: " + to_string(p.floquet.hill.classification) + ", phi = " + format_value(p.floquet.phi) + ")";
      });
  m.def("periodic_motion",
        [](const PitchModel& model, const std::optional<MomentCurve>& curve, double tolerance, int max_iterations,
           double alpha0, double alpha_rate0, int points, bool fast, const FastOptions& fast_options,
           const IntegratorOptions& integrator) {
          Interruptible guard;
          PeriodicMotionOptions o;
          o.tolerance = tolerance, o.max_iterations = max_iterations, o.alpha0 = alpha0, o.alpha_rate0 = alpha_rate0;
          o.points = points, o.fast = fast, o.fast_options = fast_options, o.integrator = integrator;
          return periodic_motion(model, curve, o);
        },
        "model"_a, "curve"_a = py::none(), py::kw_only(), "tolerance"_a = PeriodicMotionOptions{}.tolerance,
        "max_iterations"_a = PeriodicMotionOptions{}.max_iterations, "alpha0"_a = PeriodicMotionOptions{}.alpha0,
        "alpha_rate0"_a = PeriodicMotionOptions{}.alpha_rate0, "points"_a = PeriodicMotionOptions{}.points,
        "fast"_a = PeriodicMotionOptions{}.fast, "fast_options"_a = PeriodicMotionOptions{}.fast_options,
        "integrator"_a = PeriodicMotionOptions{}.integrator,
        "The T-periodic motion of the model's nonlinear pitch equation (kepler forcing) by Newton shooting on "
        "(alpha(0) [rad], alpha'(0) [rad/s]) from (alpha0, alpha_rate0), to tolerance [rad] (see PeriodicMotion."
        "residual), and the Floquet result about it; without a curve C_m = C_ma alpha. fast: sixth-order "
        "Gauss-Legendre collocation on a fixed grid (fast_options: theta [rad per step], min_steps, error_estimate: "
        "Richardson from the 2h grid, in floquet.error_estimate); False: CVODE with `integrator`.");

  py::class_<ContinuationPoint>(m, "ContinuationPoint", "The periodic motion at one point of a branch.")
      .def_readonly("parameter", &ContinuationPoint::parameter, "the parameter's value [its unit]")
      .def_readonly("alpha0", &ContinuationPoint::alpha0, "alpha(0) on the motion [rad]")
      .def_readonly("alpha_rate0", &ContinuationPoint::alpha_rate0, "alpha'(0) [rad/s]")
      .def_readonly("max_abs_alpha", &ContinuationPoint::max_abs_alpha, "max |alpha| over one period [rad]")
      .def_readonly("floquet", &ContinuationPoint::floquet, "FloquetResult about the motion");
  py::class_<Bifurcation>(m, "Bifurcation", "A multiplier through +1 or -1 on a branch of periodic motions.")
      .def_property_readonly("kind", [](const Bifurcation& b) { return to_string(b.kind); },
                             "'fold' (+1, the branch turns back), 'branch_point' (+1, it goes on) or "
                             "'period_doubling' (-1)")
      .def_readonly("parameter", &Bifurcation::parameter, "where [the parameter's unit]")
      .def_readonly("alpha0", &Bifurcation::alpha0, "alpha(0) there [rad]")
      .def_readonly("after", &Bifurcation::after, "between points after and after + 1 (an index [-])")
      .def("__repr__", [](const Bifurcation& b) {
        return "Bifurcation(" + to_string(b.kind) + " at " + format_value(b.parameter) + ")";
      });
  py::class_<Continuation>(m, "Continuation", "A branch of periodic motions (docs/model.md).")
      .def_readonly("parameter", &Continuation::parameter, "the registry parameter continued in")
      .def_readonly("points", &Continuation::points, "ContinuationPoint list in the order continuation met them")
      .def_readonly("bifurcations", &Continuation::bifurcations, "Bifurcation list where a multiplier crosses +-1")
      .def_readonly("reached_stop", &Continuation::reached_stop, "Whether the branch reached the stop value")
      .def_readonly("stopped", &Continuation::stopped, "why the branch ended");
  m.def("continue_periodic_motion",
        [](const ModelSpec& spec, const std::string& parameter, double start, double stop,
           const std::optional<MomentCurve>& curve, double step, double min_step, double max_step, int max_points,
           double max_amplitude, double tolerance, const FastOptions& fast_options) {
          Interruptible guard;
          ContinuationOptions o;
          o.step = step, o.min_step = min_step, o.max_step = max_step, o.max_points = max_points;
          o.max_amplitude = max_amplitude, o.motion.tolerance = tolerance, o.motion.fast_options = fast_options;
          return continue_periodic_motion(spec, parameter, start, stop, curve, o);
        },
        "spec"_a, "parameter"_a, "start"_a, "stop"_a, "curve"_a = py::none(), py::kw_only(),
        "step"_a = ContinuationOptions{}.step, "min_step"_a = ContinuationOptions{}.min_step,
        "max_step"_a = ContinuationOptions{}.max_step, "max_points"_a = ContinuationOptions{}.max_points,
        "max_amplitude"_a = ContinuationOptions{}.max_amplitude, "tolerance"_a = PeriodicMotionOptions{}.tolerance,
        "fast_options"_a = PeriodicMotionOptions{}.fast_options,
        "Pseudo-arclength continuation of the forced periodic motion in a registry parameter that does not change "
        "the orbit, from start to stop (its unit), with folds, branch points and period doublings located; "
        "steps in scaled units (alpha [rad], alpha' T / (2 pi) [rad], parameter / |stop - start|), max_amplitude "
        "[rad] ends the branch.");
}

}  // namespace dipte::bindings
