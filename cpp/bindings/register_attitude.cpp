#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "dipte/aero/coupling.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/attitude.hpp"
#include "dipte/margin.hpp"
#include "dipte/uncertain.hpp"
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
        "model"_a, "initial"_a, "orbits"_a, "curve"_a = py::none(), "points_per_orbit"_a = default_points_per_orbit,
        "options"_a = IntegratorOptions{}, "geometry"_a = py::none(),
        "Integrates the rigid body's attitude (quaternion, Euler's equations) with CVODE from apogee over `orbits` "
        "periods under the exact gravity gradient and the model's aerodynamic derivatives, or with geometry (a "
        "GeometryCoupling) the panel model's moment at every step (docs/attitude.md).");
  // The roll-yaw verdict beyond one point (dipte/margin.hpp, dipte/uncertain.hpp): here, after
  // MomentCurve is registered (register_nonlinear), so that signatures name its Python type.
  {
    const RollYawMarginOptions d{};
    const RollYawOptions o{};
    m.def("roll_yaw_margin",
          [](const ModelSpec& spec, const std::string& parameter, double span, const std::optional<MomentCurve>& curve,
             const std::string& reference, const IntegratorOptions& integrator, double boundary_tolerance, double xtol,
             double max_invariant_step, int min_samples) {
            RollYawOptions ro;
            ro.reference = parse_roll_yaw_reference(reference);
            ro.integrator = integrator, ro.boundary_tolerance = boundary_tolerance;
            return roll_yaw_margin(spec, parameter, span, curve, ro,
                                   RollYawMarginOptions{xtol, max_invariant_step, min_samples});
          },
          "spec"_a, "parameter"_a, "span"_a, "curve"_a = py::none(), py::kw_only(),
          "reference"_a = to_string(o.reference), "integrator"_a = o.integrator,
          "boundary_tolerance"_a = o.boundary_tolerance, "xtol"_a = d.xtol,
          "max_invariant_step"_a = d.max_invariant_step, "min_samples"_a = d.min_samples,
          py::call_guard<Interruptible>(),
          "The roll-yaw margin of the spec's design value of a registry parameter within value +- span [its unit]: "
          "the nearest value on each side whose roll-yaw class is unstable (for an unstable design: not unstable), "
          "each sample roll_yaw_floquet of the spec (reference, integrator, boundary_tolerance as there); a stepped "
          "search (at least min_samples per side, the invariants c1, c2 changing by at most max_invariant_step "
          "between samples), boundaries bisected to xtol |value| (xtol at 0). curve: C_m(alpha) of the periodic "
          "reference (None: C_ma alpha).");
    m.def("roll_yaw_margin_span",
          [](const std::string& name, const ModelSpec& spec) { return roll_yaw_margin_span(name, spec); }, "name"_a,
          "spec"_a,
          "The default roll-yaw margin span of a parameter at a spec [its unit]: the registry's margin span, else "
          "0.3 of I_xx or I_zz, 1 for a lateral derivative.");
  }
  m.def("roll_yaw_points",
        [](const ModelSpec& spec, const std::vector<std::string>& names,
           const py::array_t<double, py::array::c_style | py::array::forcecast>& values,
           const std::optional<MomentCurve>& curve, const std::string& reference, const py::object& progress) {
          if (values.ndim() != 2 || static_cast<std::size_t>(values.shape(1)) != names.size()) {
            throw InputError("roll_yaw_points: values must be an (n, " + std::to_string(names.size()) +
                             ") array, one column per name");
          }
          const std::vector<double> v(values.data(), values.data() + values.size());
          RollYawOptions o;
          o.reference = parse_roll_yaw_reference(reference);
          const RollYawPoints r = with_progress(progress, [&](const Progress& p) {
            return roll_yaw_points(spec, names, v, curve, o, p);
          });
          py::dict out;
          out["classes"] = py::array_t<int>(static_cast<py::ssize_t>(r.classes.size()), r.classes.data());
          out["spectral_radius"] =
              py::array_t<double>(static_cast<py::ssize_t>(r.spectral_radius.size()), r.spectral_radius.data());
          out["reference"] = to_string(r.reference);
          out["note"] = r.note;
          return out;
        },
        "spec"_a, "names"_a, "values"_a, "curve"_a = py::none(), py::kw_only(),
        "reference"_a = to_string(RollYawOptions{}.reference), "progress"_a = py::none(),
        "The roll-yaw verdict (roll_yaw_floquet) at each row of values (n, len(names)) [the parameters' units; "
        "names: registry parameters and f107]: a dict of 'classes' (codes of the roll-yaw classes, -1 where no "
        "periodic reference exists), 'spectral_radius' [-] per orbit (NaN there), 'reference' and 'note' (why "
        "the reference is alpha_zero, '' otherwise). curve: C_m(alpha) of the periodic reference.");
}

}  // namespace dipte::bindings
