#include <pybind11/stl.h>

#include "dipte/chart_io.hpp"
#include "dipte/choice.hpp"
#include "dipte/config.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

void register_config(py::module_& m) {
  m.attr("hill_class_legend") = hill_class_legend();  // what chart files say the codes mean
  py::class_<AxisConfig>(m, "AxisConfig", "One [[sweep.axes]] entry.")
      .def_readonly("name", &AxisConfig::name, "Registry parameter name")
      .def_readonly("start", &AxisConfig::start, "First value [the parameter's unit]")
      .def_readonly("stop", &AxisConfig::stop, "Last value [the parameter's unit]")
      .def_readonly("num", &AxisConfig::num, "Number of values [-]")
      .def_readonly("scale", &AxisConfig::scale, axis_scale_choices().alternatives().c_str());
  py::class_<Config>(m, "Config", "A validated dipte configuration (the TOML schema of dipte_sweep).")
      .def(py::init<>())
      .def_property_readonly("apogee_km", [](const Config& c) { return c.model.apogee_km; }, "[km]")
      .def_property_readonly("perigee_km", [](const Config& c) { return c.model.perigee_km; }, "[km]")
      .def_readonly("aero_model", &Config::aero_model, "'coefficients' or 'geometry' (docs/aero.md)")
      .def_readonly("aero_vehicle", &Config::aero_vehicle, "The vehicle file of aero.model = 'geometry'")
      .def_readonly("aero_ray_cast_shadows", &Config::aero_ray_cast_shadows, "Ray-cast shadowing of the geometry model (aero.ray_cast_shadows)")
      .def_readonly("aero_back_face_flux", &Config::aero_back_face_flux, "Thermal flux on back faces (aero.back_face_flux)")
      .def_readonly("aero_orbit_samples", &Config::aero_orbit_samples, "Points from perigee to apogee where the coefficients are reported [-]")
      .def_readonly("aero_moment_curve", &Config::aero_moment_curve,
                    "The nonlinear model's C_m(alpha) without a geometry: 'linear' or 'plate' (aero.moment_curve)")
      .def_readonly("given", &Config::given, "Every key set by the text or an override -> where")
      .def_readonly("profile", &Config::profile, "Embedded profile name (mean, low, high) or a profile file path")
      .def_readonly("interpolation", &Config::interpolation, (interpolation_choices().alternatives() + " (log rho against altitude)").c_str())
      .def_property_readonly("density_scale", [](const Config& c) { return c.model.options.density_scale; }, "[-]")
      .def_property_readonly("vehicle", [](const Config& c) { return c.model.vehicle; }, "Inertias [kg m^2], reference area [m^2] and length [m]")
      .def_property_readonly("coefficients", [](const Config& c) { return c.model.coefficients; }, "C_mq, C_madot, C_ma [-]")
      .def_property_readonly("gravity_gradient", [](const Config& c) { return c.model.options.gravity_gradient; }, "Whether the gravity-gradient torque is in the model")
      .def_readonly("source", &Config::source, source_choices().alternatives().c_str())
      .def_readonly("fit_samples", &Config::fit_samples, "Samples per orbit for the fit source [-]")
      .def_readonly("fit_sampling", &Config::fit_sampling, sampling_choices().alternatives().c_str())
      .def_readonly("forcing", &Config::forcing, forcing_choices().alternatives().c_str())
      .def_readonly("rate_coupling", &Config::rate_coupling, "Whether the orbit's pitch rate enters the damping moment")
      .def_readonly("alpha0_deg", &Config::alpha0_deg, "Initial angle of attack [deg]")
      .def_readonly("alpha_rate0_deg_s", &Config::alpha_rate0_deg_s, "Initial pitch rate alpha' [deg/s]")
      .def_readonly("orbits", &Config::orbits, "Length of pitch runs [orbits]")
      .def_readonly("points_per_orbit", &Config::points_per_orbit, "Output points per orbit of pitch runs [-]")
      .def_readonly("full_cone_deg", &Config::full_cone_deg, "Pointing requirement, full cone [deg]")
      .def_readonly("method", &Config::method, ("CVODE method of pitch runs: " + method_choices().alternatives()).c_str())
      .def_readonly("rtol", &Config::rtol, "CVODE relative tolerance of pitch runs [-]")
      .def_readonly("atol", &Config::atol, "CVODE absolute tolerance of pitch runs [rad, rad/s]")
      .def_readonly("axes", &Config::axes, "The [[sweep.axes]] entries")
      .def_readonly("path", &Config::path, ("Floquet path of charts: " + sweep_path_choices().alternatives()).c_str())
      .def_readonly("fast", &Config::fast, "Options of the fast path")
      .def_readonly("cvode_rtol", &Config::cvode_rtol, "CVODE relative tolerance of the Floquet reference [-]")
      .def_readonly("cvode_atol", &Config::cvode_atol, "CVODE absolute tolerance of the Floquet reference [-] (monodromy columns)")
      .def_readonly("boundary_tolerance", &Config::boundary_tolerance, "||phi| - 1| below which a point is on the boundary [-]")
      .def_readonly("max_memory_mb", &Config::max_memory_mb, "Memory budget of a chart [MB]")
      .def_readonly("threads", &Config::threads, "Threads [-] (0: all cores)")
      .def_readonly("csv", &Config::csv, "Chart CSV output path (empty: none)")
      .def_readonly("npz", &Config::npz, "Chart .npz output path (empty: none)")
      .def_property_readonly("inclination_deg", [](const Config& c) { return c.model.inclination_deg; }, "Orbit inclination i [deg] (orbit.inclination_deg)")
      .def_property_readonly("argument_of_perigee_deg", [](const Config& c) { return c.model.argument_of_perigee_deg; }, "Argument of perigee omega_p [deg] (orbit.argument_of_perigee_deg)")
      .def_readonly("mission_drag_coefficient", &Config::mission_drag_coefficient, "C_D of the decay [-] (mission.drag_coefficient)")
      .def_readonly("mission_mass_kg", &Config::mission_mass_kg, "Vehicle mass of the decay [kg] (mission.mass_kg)")
      .def_readonly("mission_reentry_altitude_km", &Config::mission_reentry_altitude_km, "Re-entry altitude [km] (mission.reentry_altitude_km)")
      .def_readonly("mission_max_years", &Config::mission_max_years, "Longest mission [years] (mission.max_years)")
      .def_readonly("mission_f107", &Config::mission_f107, "Constant F10.7 [sfu]; 0: atmosphere.profile throughout (mission.f107)")
      .def_readonly("mission_f107_file", &Config::mission_f107_file, "F10.7 table file (mission.f107_file; empty: none)")
      .def_readonly("mission_rtol", &Config::mission_rtol, "Relative tolerance of the decay integration [-] (mission.rtol)")
      .def_readonly("uq_inputs", &Config::uq_inputs, "[[uq.inputs]]: the uncertain inputs (Distribution list)")
      .def_property_readonly("uq_options", &uq_options, "[uq]'s sampling options, checked (UqOptions)")
      .def_readonly("uq_npz", &Config::uq_npz, "Probability run .npz output path (empty: none)")
      .def_readonly("uq_summary", &Config::uq_summary, "Probability run JSON summary path (empty: none)")
      .def("override", [](Config c, const std::string& assignment) { apply_override(c, assignment); return c; },
           "assignment"_a, "A copy with one 'section.key=value' override applied.")
      .def("to_toml", [](const Config& c) { return to_toml(c); }, "The configuration as TOML that parses back to it")
      .def("__repr__", [](const Config& c) {
        std::string axes;
        for (const auto& a : c.axes) axes += (axes.empty() ? "" : " x ") + a.name + " (" + std::to_string(a.num) + ")";
        // With the geometry the [coefficients] and [vehicle] values are not the model's: the vehicle file is.
        const std::string design =
            c.aero_model == "geometry"
                ? "coefficients and inertias from the geometry of " + c.aero_vehicle
                : "C_ma=" + format_value(c.model.coefficients.cma) + ", w=" +
                      format_value(c.model.coefficients.damping_sum()) + ", J=" +
                      with_unit(c.model.vehicle.inertia, "kg m^2");
        return "Config(orbit " + format_value(c.model.apogee_km) + " x " + format_value(c.model.perigee_km) +
               " km, profile " + c.profile + ", source " + c.source + ", forcing " + c.forcing + ", " + design +
               ", gravity_gradient=" +
               (c.model.options.gravity_gradient ? "True" : "False") + ", axes " + axes + ", path " + c.path + ")";
      });
  m.def("parse_config", &parse_config, "text"_a, "source"_a = "config", "Parses and checks TOML text; `source` names it in messages.");
  m.def("load_config", &load_config, "path"_a, "Reads and checks a configuration file (a relative atmosphere.profile is read from the file's folder).");
  m.def("default_config_toml", &default_config_toml, "The full default configuration as commented TOML (it parses back to Config()).");
  m.def("config_keys", &config_keys, "Every configuration key with its description: [(section.key, text)].");
  m.def("check_config", &check_config, "config"_a,
        "The checks that span keys (apogee >= perigee, profile loadable, altitudes inside it).");
  m.def("chart_spec", py::overload_cast<const Config&>(&chart_spec), "config"_a,
        "The DipteChartSpec a configuration describes (model, axes, sweep options).");
  m.def("chart_spec", py::overload_cast<const Config&, const ModelSpec&>(&chart_spec), "config"_a, "model"_a,
        "The chart of the configuration over `model`, a model_from_config(config) already made.");
  m.def("geometry_keys", &geometry_keys,
        "The configuration keys aero.model = 'geometry' supplies from the vehicle file (refused when given).");
  m.def("config_vehicle", &config_vehicle, "config"_a, "The vehicle file aero.vehicle names, parsed.");
  m.def("model_from_config", &model_from_config, "config"_a,
        "The ModelSpec the configuration describes (checked, profile loaded): the one way a configuration "
        "becomes a model.");
  m.def("config_profile", &config_profile, "config"_a, "The density profile a configuration names (embedded or loaded from its file).");
  m.def("sweep_options", &sweep_options, "config"_a, "The engine options of [sweep] (SweepOptions).");
  m.def("integrator_options", &integrator_options, "config"_a, "The CVODE options of a configuration's pitch runs.");
  m.def("choices",
        [] {
          std::map<std::string, std::vector<std::pair<std::string, std::string>>> out;
          for (const auto& c : choice_lists()) out[c.key] = c.entries;
          return out;
        },
        "Every choice table of the engine (dipte/choice.hpp): {key: [(name, description), ...]} in each table's "
        "order, the one source of the names that parse, the configuration, the command line and the stubs accept.");
  m.def("config_choices",
        [] {
          std::map<std::string, std::string> out;
          for (const auto& [key, choice] : config_choices()) out[key] = choice;
          return out;
        },
        "The configuration keys whose values are names of a choice table: {'model.forcing': 'forcing', ...}.");
  m.def("check_choice", &check_choice, "key"_a, "name"_a, "where"_a = "",
        "`name` when it is a name of the choice table `key` (choices()); else InputError naming it, `where` it "
        "came from and the valid names.");
}

}  // namespace dipte::bindings
