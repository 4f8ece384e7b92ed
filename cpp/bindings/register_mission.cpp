#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "dipte/config.hpp"
#include "dipte/mission.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

namespace {

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

}  // namespace

void register_mission(py::module_& m) {
  py::class_<MissionElements>(m, "MissionElements", "Keplerian elements of one frozen orbit of a mission (SI, rad).")
      .def(py::init([](double a, double e, double i, double omega, double raan, double t) {
             return MissionElements{a, e, i, omega, raan, t};
           }),
           "semi_major_axis"_a, "eccentricity"_a, "inclination"_a = 0.0, "argument_of_perigee"_a = 0.0, "raan"_a = 0.0,
           "time"_a = 0.0)
      .def_readonly("semi_major_axis", &MissionElements::semi_major_axis, "a [m]")
      .def_readonly("eccentricity", &MissionElements::eccentricity, "e [-]")
      .def_readonly("inclination", &MissionElements::inclination, "i [rad]")
      .def_readonly("argument_of_perigee", &MissionElements::argument_of_perigee, "omega_p [rad]")
      .def_readonly("raan", &MissionElements::raan, "Omega [rad]")
      .def_readonly("time", &MissionElements::time, "t since deployment [s]");
  py::class_<ElementRates>(m, "ElementRates", "Changes of the elements per orbit (d/dn).")
      .def_readonly("semi_major_axis", &ElementRates::semi_major_axis, "da/dn [m per orbit]")
      .def_readonly("eccentricity", &ElementRates::eccentricity, "de/dn [per orbit]")
      .def_readonly("inclination", &ElementRates::inclination, "di/dn [rad per orbit]")
      .def_readonly("argument_of_perigee", &ElementRates::argument_of_perigee, "d omega_p/dn [rad per orbit]")
      .def_readonly("raan", &ElementRates::raan, "d Omega/dn [rad per orbit]")
      .def_readonly("time", &ElementRates::time, "dt/dn = T [s per orbit]");
  m.def("drag_rates_per_orbit", &drag_rates_per_orbit, "elements"_a, "profile"_a, "density_scale"_a,
        "ballistic_coefficient"_a, "nodes"_a, "co_rotating"_a,
        "Gauss's equations for the drag a_D = -(1/2) rho |v_rel| v_rel B (B = C_D S / m [m^2/kg]; v_rel = v - "
        "omega_E z x r when co_rotating, else v) integrated over one frozen orbit by the trapezoid rule at N uniform "
        "times from apogee: the change per orbit of each element.");
  m.def("j2_rates_per_orbit", &j2_rates_per_orbit, "elements"_a,
        "J2's secular changes per orbit of omega_p and Omega (and dt/dn = T).");
  m.attr("earth_j2") = kEarthJ2;

  py::class_<MissionOptions>(m, "MissionOptions", "What a mission run takes beside the model (docs/mission.md).")
      .def(py::init([](double cd, double mass, double reentry_km,
                       double max_years, double f107, std::vector<double> days, std::vector<double> values,
                       double rtol, int nodes, double max_change, const FastOptions& fast, double tolerance,
                       int threads, std::vector<double> pitch_days, double pitch_orbits, double alpha0_deg,
                       double alpha_rate0_deg_s, int pitch_points, const IntegratorOptions& pitch_integrator,
                       std::optional<MomentCurve> pitch_curve) {
             MissionOptions o;
             o.drag_coefficient = cd, o.mass = mass;
             o.reentry_altitude = reentry_km * 1e3, o.max_years = max_years, o.f107 = f107;
             o.f107_days = std::move(days), o.f107_values = std::move(values);
             o.f107_origin = "f107_days/f107_values";
             o.rtol = rtol, o.quadrature_nodes = nodes, o.max_change_per_orbit = max_change;
             o.fast = fast, o.boundary_tolerance = tolerance, o.threads = threads;
             o.pitch_epochs_days = std::move(pitch_days), o.pitch_orbits = pitch_orbits;
             o.pitch_alpha0 = alpha0_deg * (pi / 180), o.pitch_alpha_rate0 = alpha_rate0_deg_s * (pi / 180);
             o.pitch_points_per_orbit = pitch_points, o.pitch_integrator = pitch_integrator;
             o.pitch_curve = std::move(pitch_curve);
             o.where = "mission";
             validate(o);
             return o;
           }),
           "drag_coefficient"_a = MissionOptions{}.drag_coefficient, "mass_kg"_a = MissionOptions{}.mass,
           "reentry_altitude_km"_a = MissionOptions{}.reentry_altitude / 1e3, "max_years"_a = MissionOptions{}.max_years,
           "f107"_a = MissionOptions{}.f107, "f107_days"_a = MissionOptions{}.f107_days,
           "f107_values"_a = MissionOptions{}.f107_values, "rtol"_a = MissionOptions{}.rtol,
           "quadrature_nodes"_a = MissionOptions{}.quadrature_nodes,
           "max_change_per_orbit"_a = MissionOptions{}.max_change_per_orbit, "fast"_a = MissionOptions{}.fast,
           "boundary_tolerance"_a = MissionOptions{}.boundary_tolerance, "threads"_a = MissionOptions{}.threads,
           "pitch_epochs_days"_a = MissionOptions{}.pitch_epochs_days, "pitch_orbits"_a = MissionOptions{}.pitch_orbits,
           "pitch_alpha0_deg"_a = MissionOptions{}.pitch_alpha0 * (180 / pi),
           "pitch_alpha_rate0_deg_s"_a = MissionOptions{}.pitch_alpha_rate0 * (180 / pi),
           "pitch_points_per_orbit"_a = MissionOptions{}.pitch_points_per_orbit,
           "pitch_integrator"_a = MissionOptions{}.pitch_integrator, "pitch_curve"_a = py::none())
      .def_readonly("drag_coefficient", &MissionOptions::drag_coefficient, "C_D [-]")
      .def_readonly("mass_kg", &MissionOptions::mass, "m [kg]")
      .def_property_readonly("reentry_altitude_km", [](const MissionOptions& o) { return o.reentry_altitude / 1e3; }, "[km]")
      .def_readonly("max_years", &MissionOptions::max_years, "[years]")
      .def_readonly("f107", &MissionOptions::f107, "Constant F10.7 [sfu]; 0: the model's profile")
      .def_readonly("f107_days", &MissionOptions::f107_days, "F10.7 table: days [d]")
      .def_readonly("f107_values", &MissionOptions::f107_values, "F10.7 table: values [sfu]")
      .def_readonly("rtol", &MissionOptions::rtol, "Decay relative tolerance [-]")
      .def_readonly("threads", &MissionOptions::threads, "OpenMP threads [-] (0: all)")
      .def_readonly("pitch_epochs_days", &MissionOptions::pitch_epochs_days,
                    "Epochs [d since deployment] of the nonlinear pitch runs")
      .def_readonly("pitch_orbits", &MissionOptions::pitch_orbits, "Orbits of each nonlinear pitch run [-]")
      .def_property_readonly("pitch_alpha0_deg", [](const MissionOptions& o) { return o.pitch_alpha0 * (180 / pi); },
                             "alpha(0) of each run [deg]")
      .def_property_readonly("pitch_alpha_rate0_deg_s",
                             [](const MissionOptions& o) { return o.pitch_alpha_rate0 * (180 / pi); },
                             "alpha'(0) of each run [deg/s]")
      .def_readonly("pitch_points_per_orbit", &MissionOptions::pitch_points_per_orbit, "Samples per orbit of each run [-]")
      .def_readonly("pitch_curve", &MissionOptions::pitch_curve, "C_m(alpha) of the runs (None: C_ma alpha)")
      .def(
          "with_pitch_epochs",
          [](const MissionOptions& o, std::vector<double> days, std::optional<double> orbits) {
            MissionOptions out = o;
            out.pitch_epochs_days = std::move(days);
            if (orbits) out.pitch_orbits = *orbits;
            validate(out);
            return out;
          },
          "days"_a, "orbits"_a = py::none(),
          "The same options with the nonlinear pitch at these epochs [d since deployment] (and, when given, "
          "this many orbits per run).");

  py::class_<MissionResult>(m, "MissionResult", "The engine's mission timeline (see dipte.mission).")
      .def_property_readonly("day", [](const MissionResult& r) { return array_of(r.day); }, "Start of each orbit [d]")
      .def_property_readonly("semi_major_axis", [](const MissionResult& r) { return array_of(r.semi_major_axis); }, "a [m]")
      .def_property_readonly("eccentricity", [](const MissionResult& r) { return array_of(r.eccentricity); }, "e [-]")
      .def_property_readonly("perigee_km", [](const MissionResult& r) { return array_of(r.perigee_km); }, "[km]")
      .def_property_readonly("apogee_km", [](const MissionResult& r) { return array_of(r.apogee_km); }, "[km]")
      .def_property_readonly("inclination", [](const MissionResult& r) { return array_of(r.inclination); }, "i [rad]")
      .def_property_readonly("argument_of_perigee", [](const MissionResult& r) { return array_of(r.argument_of_perigee); }, "omega_p [rad]")
      .def_property_readonly("raan", [](const MissionResult& r) { return array_of(r.raan); }, "Omega [rad]")
      .def_property_readonly("period", [](const MissionResult& r) { return array_of(r.period); }, "T [s]")
      .def_property_readonly("f107", [](const MissionResult& r) { return array_of(r.f107); }, "F10.7 [sfu] (empty: the model's profile)")
      .def_property_readonly("phi", [](const MissionResult& r) { return array_of(r.phi); }, "tr(Phi_H)/2 [-]")
      .def_property_readonly("rotation_number", [](const MissionResult& r) { return array_of(r.rotation_number); }, "rho [half-turns per orbit]")
      .def_property_readonly("damped_spectral_radius", [](const MissionResult& r) { return array_of(r.damped_spectral_radius); }, "max |lambda_D| [-] per orbit")
      .def_property_readonly("hill_class", [](const MissionResult& r) { return array_of(r.hill_class); }, "Hill class [-]: 0 stable, 1 unstable, 2 period doubling, 3 boundary")
      .def_property_readonly("damped_monodromy", [](const MissionResult& r) {
             py::array_t<double> a({static_cast<py::ssize_t>(r.damped_monodromy.size()), py::ssize_t(2), py::ssize_t(2)});
             double* out = a.mutable_data();
             for (const auto& d : r.damped_monodromy) out = std::copy(d.begin(), d.end(), out);
             return a;
           }, "Phi_D of each orbit [-], shape (orbits, 2, 2)")
      .def_property_readonly("log10_amplification", [](const MissionResult& r) { return array_of(r.log10_amplification); },
                             "log10 [-] of the spectral norm of the product of the damped monodromies so far")
      .def_readonly("amplification_matrix", &MissionResult::amplification_matrix, "The product, scaled to Frobenius norm 1 [-]")
      .def_readonly("amplification_log10_scale", &MissionResult::amplification_log10_scale, "log10 of the product's scale [-]")
      .def_property_readonly("pitch_epoch_days", [](const MissionResult& r) { return array_of(r.pitch_epoch_days); },
                             "Epochs of the nonlinear pitch runs [d since deployment], as asked")
      .def_property_readonly("pitch_epoch_orbit", [](const MissionResult& r) { return array_of(r.pitch_epoch_orbit); },
                             "The orbit [-] whose frozen elements each run took (the last starting at or before the epoch)")
      .def_property_readonly("pitch_max_abs_alpha_deg",
                             [](const MissionResult& r) { return array_of(r.pitch_max_abs_alpha_deg); },
                             "max |alpha| [deg] of each nonlinear pitch run")
      .def_readonly("pitch_motion", &MissionResult::pitch_motion, "Each run's motion: librates, tumbles or other_attitude")
      .def_readonly("lifetime_days", &MissionResult::lifetime_days, "[d]")
      .def_readonly("orbits_flown", &MissionResult::orbits_flown, "n at the end [-]")
      .def_readonly("end_reason", &MissionResult::end_reason, "reentry, averaging, max_years or f107_table")
      .def_readonly("reentered", &MissionResult::reentered, "Whether the vehicle re-entered")
      .def_readonly("end_perigee_km", &MissionResult::end_perigee_km, "[km]")
      .def_readonly("end_apogee_km", &MissionResult::end_apogee_km, "[km]")
      .def_readonly("class_changes", &MissionResult::class_changes, "Orbits [-] whose class differs from the previous one's")
      .def_readonly("stable_fraction", &MissionResult::stable_fraction, "Share of the mission's time in stable orbits [-]")
      .def_readonly("first_stably_stable_orbit", &MissionResult::first_stably_stable_orbit, "The first orbit [-] from which every orbit is stable; -1: the last orbit is not stable")
      .def_readonly("drag_coefficient", &MissionResult::drag_coefficient, "C_D [-]")
      .def_readonly("mass_kg", &MissionResult::mass, "m [kg]")
      .def_readonly("ballistic_coefficient", &MissionResult::ballistic_coefficient, "B = C_D S / m [m^2/kg]")
      .def_readonly("steps", &MissionResult::steps, "Accepted decay steps [-]")
      .def_readonly("rejected_steps", &MissionResult::rejected_steps, "Rejected decay steps [-]")
      .def_readonly("rate_evaluations", &MissionResult::rate_evaluations, "Averaged-rate evaluations [-]")
      .def_readonly("seconds", &MissionResult::seconds, "Wall time [s]")
      .def_readonly("decay_seconds", &MissionResult::decay_seconds, "Wall time of the decay alone [s]")
      .def_readonly("threads", &MissionResult::threads, "Threads used [-]");

  m.def(
      "run_mission",
      [](const ModelSpec& model, const MissionOptions& options, const py::object& progress) {
        return with_progress(progress, [&](const Progress& p) { return run_mission(model, options, p); });
      },
      "model"_a, "options"_a = MissionOptions{}, "progress"_a = py::none(),
      "The decay from deployment to re-entry and the Floquet verdict at every orbit (docs/mission.md).");
  m.def("mission_options", &mission_options, "config"_a, "model"_a,
        "The MissionOptions of a configuration's [mission] and [orbit] keys (the geometry's C_D and mass with "
        "aero.model = 'geometry').");
  m.def("read_f107_file", [](const std::string& path) {
        std::vector<double> d, v;
        read_f107_file(path, d, v);
        return py::make_tuple(array_of(d), array_of(v));
      }, "path"_a, "A table of F10.7 [sfu] against day [d] from a two-column text file: (days, values).");
}

}  // namespace dipte::bindings
