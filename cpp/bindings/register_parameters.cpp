#include <pybind11/stl.h>

#include "dipte/aero/coupling.hpp"
#include "dipte/errors.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/parameters.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

void register_parameters(py::module_& m) {
  py::class_<ModelSpec>(m, "ModelSpec",
                        "Everything that defines a DiPTE model: orbit altitudes [km], profile, coefficient source, "
                        "vehicle, coefficients and the torques included. Read and change parameters by registry "
                        "name with get/set.")
      .def(py::init([](double apogee_km, double perigee_km, const DensityProfile& profile, const std::string& source,
                       const Vehicle& vehicle, const AeroCoefficients& coefficients, const std::string& forcing,
                       bool rate_coupling, bool gravity_gradient, double density_scale, int fit_samples,
                       const std::string& fit_sampling, double inclination_deg, double argument_of_perigee_deg,
                       bool co_rotating) {
             ModelSpec s;
             s.apogee_km = apogee_km, s.perigee_km = perigee_km;
             s.inclination_deg = inclination_deg, s.argument_of_perigee_deg = argument_of_perigee_deg;
             s.co_rotating = co_rotating;
             s.profile = profile, s.source = source;
             s.vehicle = vehicle, s.coefficients = coefficients;
             s.options = ModelOptions{parse_forcing(forcing), rate_coupling, gravity_gradient, density_scale};
             s.fit.samples = fit_samples;
             s.fit.sampling = parse_sampling(fit_sampling);
             validate(s);
             return s;
           }),
           "apogee_km"_a = ModelSpec{}.apogee_km, "perigee_km"_a = ModelSpec{}.perigee_km,
           "profile"_a = ModelSpec{}.profile, "source"_a = ModelSpec{}.source, "vehicle"_a = ModelSpec{}.vehicle,
           "coefficients"_a = ModelSpec{}.coefficients, "forcing"_a = to_string(ModelSpec{}.options.forcing),
           "rate_coupling"_a = ModelSpec{}.options.rate_coupling,
           "gravity_gradient"_a = ModelSpec{}.options.gravity_gradient,
           "density_scale"_a = ModelSpec{}.options.density_scale, "fit_samples"_a = ModelSpec{}.fit.samples,
           "fit_sampling"_a = to_string(ModelSpec{}.fit.sampling), "inclination_deg"_a = ModelSpec{}.inclination_deg,
           "argument_of_perigee_deg"_a = ModelSpec{}.argument_of_perigee_deg, "co_rotating"_a = ModelSpec{}.co_rotating)
      .def_readonly("apogee_km", &ModelSpec::apogee_km, "[km]")
      .def_readonly("perigee_km", &ModelSpec::perigee_km, "[km]")
      .def_readonly("inclination_deg", &ModelSpec::inclination_deg, "Orbit inclination i [deg]")
      .def_readonly("argument_of_perigee_deg", &ModelSpec::argument_of_perigee_deg, "Argument of perigee omega_p [deg]")
      .def_readonly("co_rotating", &ModelSpec::co_rotating, "Whether the air turns with the Earth (else at rest)")
      .def_readonly("profile", &ModelSpec::profile, "The density profile [kg/m^3 against altitude in m]")
      .def_readonly("source", &ModelSpec::source, source_choices().alternatives().c_str())
      .def_readonly("vehicle", &ModelSpec::vehicle, "Inertias [kg m^2], reference area [m^2] and length [m]")
      .def_readonly("coefficients", &ModelSpec::coefficients, "C_mq, C_madot, C_ma [-]")
      .def_property_readonly("forcing", [](const ModelSpec& s) { return to_string(s.options.forcing); }, forcing_choices().alternatives().c_str())
      .def_property_readonly("rate_coupling", [](const ModelSpec& s) { return s.options.rate_coupling; }, "Whether the orbit's pitch rate enters the damping moment")
      .def_property_readonly("gravity_gradient", [](const ModelSpec& s) { return s.options.gravity_gradient; }, "Whether the gravity-gradient torque is in the model")
      .def_property_readonly("density_scale", [](const ModelSpec& s) { return s.options.density_scale; }, "[-]")
      .def_property_readonly("fit_samples", [](const ModelSpec& s) { return s.fit.samples; }, "Samples per orbit for the fit source [-]")
      .def_property_readonly("fit_sampling", [](const ModelSpec& s) { return to_string(s.fit.sampling); }, "uniform (in time, Kepler) or paper (uniform in true anomaly)")
      .def_readonly("geometry", &ModelSpec::geometry,
                    "How the vehicle and coefficients came from the geometry (aero.GeometryCoupling), or None")
      .def("get", [](const ModelSpec& s, const std::string& name) { return model_parameter(name).get(s); }, "name"_a,
           "A registry parameter's value (in its unit: see parameters()).")
      .def("with_values",
           [](const ModelSpec& s, const py::kwargs& values) {
             std::vector<std::pair<std::string, double>> given;
             for (const auto& [k, v] : values) given.emplace_back(py::str(k), v.cast<double>());
             return with_values(s, given);
           },
           "A copy with registry parameters set as chart axes set them, in the registry's order "
           "(e.g. with_values(cma=-3, sigma=0)).")
      .def("with_options",
           [](const ModelSpec& s, std::optional<std::string> forcing, std::optional<bool> gravity_gradient,
              std::optional<std::string> source, std::optional<DensityProfile> profile, std::optional<std::string> fit_sampling,
              std::optional<bool> co_rotating) {
             ModelSpec out = s;
             if (co_rotating) out.co_rotating = *co_rotating;
             if (forcing) out.options.forcing = parse_forcing(*forcing);
             if (gravity_gradient) out.options.gravity_gradient = *gravity_gradient;
             if (source) out.source = source_choices().name(source_choices().parse(*source));
             if (profile) out.profile = *profile;
             if (fit_sampling) out.fit.sampling = parse_sampling(*fit_sampling);
             return out;
           },
           "forcing"_a = py::none(), "gravity_gradient"_a = py::none(), "source"_a = py::none(),
           "profile"_a = py::none(), "fit_sampling"_a = py::none(), "co_rotating"_a = py::none(),
           "A copy with the forcing ('kepler', 'paper', 'none'), the gravity gradient, the source ('exact', "
           "'fit'), the density profile, the fit's sampling ('uniform', 'paper') or the co-rotating atmosphere "
           "changed.")
      .def("__repr__", [](const ModelSpec& s) {
        // A name that ends in its unit (perigee_km) shows the bare number.
        std::string out = "ModelSpec(";
        for (const auto& p : model_parameters()) {
          const bool named = p.name.size() > p.unit.size() && p.name.compare(p.name.size() - p.unit.size(), p.unit.size(), p.unit) == 0;
          out += p.name + "=" + (named ? format_value(p.get(s)) : with_unit(p.get(s), p.unit)) + ", ";
        }
        return out + "profile=" + s.profile.source() + ", source=" + s.source + ", gravity_gradient=" +
               (s.options.gravity_gradient ? "True" : "False") + ", co_rotating=" + (s.co_rotating ? "True" : "False") +
               ", forcing=" + to_string(s.options.forcing) + ")";
      });
  m.def("make_pitch_model", &make_pitch_model, "spec"_a, py::call_guard<Interruptible>(), "The spec's PitchModel (its source built over its orbit).");
  m.def("spec_orbit", &spec_orbit, "spec"_a, "The orbit of a ModelSpec.");

  py::class_<Parameter>(m, "Parameter", "One entry of the parameter registry.")
      .def_readonly("name", &Parameter::name, "Registry name (a chart axis or config key)")
      .def_readonly("symbol", &Parameter::symbol, "Symbol as the docs write it")
      .def_readonly("unit", &Parameter::unit, "Unit ('-': dimensionless)")
      .def_readonly("description", &Parameter::description, "What the parameter is")
      .def_readonly("config_key", &Parameter::config_key, "'section.key', or '' when derived")
      .def_readonly("low", &Parameter::low, "Lower end of the valid range [the parameter's unit] (-inf: none)")
      .def_readonly("high", &Parameter::high, "Upper end of the valid range [the parameter's unit] (inf: none)")
      .def_readonly("low_open", &Parameter::low_open, "The lower end itself is not valid")
      .def_readonly("high_open", &Parameter::high_open, "The upper end itself is not valid")
      .def_readonly("retabulates", &Parameter::retabulates, "A change rebuilds the basis (orbit or profile) rather than only the weights")
      .def_property_readonly("range_text", &Parameter::range_text, "The valid range as text, as messages give it")
      .def_property_readonly("label", &Parameter::label, "'C_ma [-]' style plot label")
      .def_property_readonly("default", [](const Parameter& p) { return p.get(ModelParameters{}); }, "Default value [the parameter's unit]")
      .def_readonly("margin_span", &Parameter::margin_span,
                    "Default margin search span either side of the design value [the parameter's unit], or a fraction "
                    "[-] of it when margin_span_relative (NaN: none)")
      .def_readonly("margin_span_relative", &Parameter::margin_span_relative, "margin_span is a fraction of the value")
      .def("__repr__", [](const Parameter& p) {
        return "Parameter(" + p.name + ": " + p.label() + ", " + p.range_text() + ", default " +
               with_unit(p.get(ModelParameters{}), p.unit) + ")";
      });
  m.def("default_margin_span", [](const std::string& name, const ModelSpec& spec) { return default_margin_span(name, spec); },
        "parameter"_a, "spec"_a,
        "The default margin search span of `parameter` at `spec` [the parameter's unit] (the registry's "
        "margin_span; InputError for a parameter without one).");
  m.def("parameters", &model_parameters, py::return_value_policy::reference, "The parameter registry.");
  m.def("parameter", &model_parameter, "name"_a, py::return_value_policy::reference, "The registry entry of a parameter by name (InputError with the valid names otherwise).");
  m.def("nearest_name", &nearest_name, "word"_a, "valid"_a,
        "The nearest of `valid` to `word` (edit distance with a bonus for a common prefix), as every "
        "'did you mean' of the engine picks it.");
  m.def("parameters_markdown", &parameters_markdown, "The registry as a Markdown table (docs/parameters.md).");
}

}  // namespace dipte::bindings
