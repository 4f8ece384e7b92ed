#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "dipte/aero/coupling.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/attitude.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

namespace {
// The panel model of a GeometryCoupling (None: the derivatives).
std::shared_ptr<const aero::PanelAero> panels_of(const py::object& geometry) {
  if (geometry.is_none()) return nullptr;
  return attitude_panels(geometry.cast<const aero::GeometryCoupling&>());
}
}  // namespace

void register_attitude(py::module_& m) {
  py::class_<AttitudeInitial>(m, "AttitudeInitial",
                              "Where the three-axis motion starts at apogee, against the flow frame: roll, pitch "
                              "(alpha, about +h), yaw [rad] and their rates [rad/s] (docs/attitude.md).")
      .def(py::init([](double roll, double pitch, double yaw, double roll_rate, double pitch_rate, double yaw_rate) {
             AttitudeInitial s{roll, pitch, yaw, roll_rate, pitch_rate, yaw_rate};
             validate(s);
             return s;
           }),
           "roll"_a = 0.0, "pitch"_a = 0.0, "yaw"_a = 0.0, "roll_rate"_a = 0.0, "pitch_rate"_a = 0.0,
           "yaw_rate"_a = 0.0)
      .def_readonly("roll", &AttitudeInitial::roll, "phi [rad]")
      .def_readonly("pitch", &AttitudeInitial::pitch, "alpha [rad]")
      .def_readonly("yaw", &AttitudeInitial::yaw, "psi [rad]")
      .def_readonly("roll_rate", &AttitudeInitial::roll_rate, "phi' [rad/s]")
      .def_readonly("pitch_rate", &AttitudeInitial::pitch_rate, "alpha' [rad/s]")
      .def_readonly("yaw_rate", &AttitudeInitial::yaw_rate, "psi' [rad/s]")
      .def("__repr__", [](const AttitudeInitial& s) {
        return "AttitudeInitial(roll=" + format_value(s.roll) + ", pitch=" + format_value(s.pitch) +
               ", yaw=" + format_value(s.yaw) + " rad; rates " + format_value(s.roll_rate) + ", " +
               format_value(s.pitch_rate) + ", " + format_value(s.yaw_rate) + " rad/s)";
      });

  py::class_<AttitudeHistory>(m, "AttitudeHistory",
                              "A three-axis history: time [s], quaternion body to perifocal (w, x, y, z), roll, "
                              "pitch (unwrapped), yaw against the flow frame [rad], body rates [rad/s], sideslip "
                              "[rad].")
      .def_readonly("time", &AttitudeHistory::time, "Times [s] since apogee")
      .def_readonly("quaternion", &AttitudeHistory::quaternion, "(samples, 4) body to perifocal, scalar first [-]")
      .def_readonly("roll", &AttitudeHistory::roll, "roll phi [rad], unwrapped")
      .def_readonly("pitch", &AttitudeHistory::pitch, "pitch alpha [rad], unwrapped")
      .def_readonly("yaw", &AttitudeHistory::yaw, "yaw psi [rad]")
      .def_readonly("rate", &AttitudeHistory::rate, "(samples, 3) body rates omega_x, omega_y, omega_z [rad/s]")
      .def_readonly("sideslip", &AttitudeHistory::sideslip, "beta = asin(v_y / |v_rel|) [rad]")
      .def_property_readonly("moment_model", [](const AttitudeHistory& h) { return h.panel_moment ? std::string("panels") : to_string(h.moment_model); },
                             "'panels' (the geometry's panel model at every step), 'curve' or 'small_angle' (C_m = C_ma alpha)")
      .def_readonly("stats", &AttitudeHistory::stats, "CVODE's counters for the run")
      .def("__repr__", [](const AttitudeHistory& h) {
        const Eigen::Index n = h.time.size();
        return "AttitudeHistory(" + std::to_string(n) + " samples to t = " + format_value(h.time[n - 1]) +
               " s, max |roll| " + format_value(h.roll.abs().maxCoeff() * 180 / pi) + " deg, max |pitch| " +
               format_value(h.pitch.abs().maxCoeff() * 180 / pi) + " deg, max |yaw| " +
               format_value(h.yaw.abs().maxCoeff() * 180 / pi) + " deg, " + std::to_string(h.stats.steps) +
               " CVODE steps)";
      });

  m.def("attitude_torque",
        [](const PitchModel& model, const std::optional<MomentCurve>& curve, double t, const Eigen::Matrix<double, 7, 1>& y,
           const py::object& geometry) {
          const auto panels = panels_of(geometry);
          const AttitudeTorque m = attitude_torque(model, curve ? &*curve : nullptr, t, y.data(), panels.get());
          return py::make_tuple(m.gravity, m.aero);
        },
        "model"_a, "curve"_a, "t"_a, "state"_a, "geometry"_a = py::none(),
        "(gravity, aero): the body-axis torques [N m] at t [s] for the state (q_w, q_x, q_y, q_z [-], omega_x, "
        "omega_y, omega_z [rad/s]) of simulate_attitude.");
  m.def("simulate_attitude",
        [](const PitchModel& model, const AttitudeInitial& initial, double orbits, const std::optional<MomentCurve>& curve,
           int points_per_orbit, const IntegratorOptions& options, const py::object& geometry) {
          auto panels = panels_of(geometry);
          Interruptible guard;
          return simulate_attitude(model, initial, orbits, curve, points_per_orbit, options, std::move(panels));
        },
        "model"_a, "initial"_a, "orbits"_a, "curve"_a = py::none(), "points_per_orbit"_a = 400,
        "options"_a = IntegratorOptions{}, "geometry"_a = py::none(),
        "Integrates the rigid body's attitude (quaternion, Euler's equations) with CVODE from apogee over `orbits` "
        "periods under the exact gravity gradient and the model's aerodynamic derivatives, or with geometry (a "
        "GeometryCoupling) the panel model's moment at every step (docs/attitude.md).");
}

}  // namespace dipte::bindings
