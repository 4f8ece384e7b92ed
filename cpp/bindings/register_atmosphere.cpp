#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "dipte/atmosphere.hpp"
#include "real_array.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

void dipte::bindings::register_atmosphere(py::module_& m) {
  py::class_<DensityProfile>(m, "DensityProfile",
                             "Tabulated density rho(h); log(rho) interpolated in altitude.")
      .def(py::init([](const RealArray& altitude_in, const RealArray& density_in,
                       const std::string& interpolation, std::string source,
                       const std::optional<RealArray>& temperature_in, const std::optional<RealArray>& molar_mass_in) {
             const auto h = altitude_in.vector("altitude"), rho = density_in.vector("density");
             auto column = [](const std::optional<RealArray>& a, const char* name) {
               if (!a) return std::vector<double>();
               const auto v = a->vector(name);
               return std::vector<double>(v.begin(), v.end());
             };
             return DensityProfile(std::vector<double>(h.begin(), h.end()), std::vector<double>(rho.begin(), rho.end()),
                                   column(temperature_in, "temperature"), column(molar_mass_in, "molar_mass"),
                                   parse_interpolation(interpolation), std::move(source));
           }),
           "altitude"_a, "density"_a, "interpolation"_a = to_string(default_interpolation), "source"_a = "arrays", "temperature"_a = py::none(),
           "molar_mass"_a = py::none(),
           "From arrays: altitude [m] strictly increasing, density [kg/m^3] > 0; optionally temperature [K] > 0 "
           "and molar_mass [kg/mol] in (0, 1) at each altitude (None: the profile has no such column).")
      .def_static("from_file",
                  [](const std::string& path, const std::string& interpolation) {
                    return DensityProfile::from_file(path, parse_interpolation(interpolation));
                  },
                  "path"_a, "interpolation"_a = to_string(default_interpolation),
                  "From a text file of two columns, altitude [km] and density [kg/m^3], or four: and temperature [K], "
                  "mean molar mass [kg/mol].")
      .def_static("from_text",
                  [](const std::string& text, const std::string& source,
                     const std::string& interpolation) {
                    return DensityProfile::from_text(text, source,
                                                     parse_interpolation(interpolation));
                  },
                  "text"_a, "source"_a, "interpolation"_a = to_string(default_interpolation), "A profile from text: rows of altitude [km] and density [kg/m^3] (and optionally temperature [K] and molar "
                  "mass [kg/mol]), '#' comments; `source` names it in messages.")
      .def_static("embedded",
                  [](const std::string& name, const std::string& interpolation) {
                    return DensityProfile::embedded(name, parse_interpolation(interpolation));
                  },
                  "name"_a = "mean", "interpolation"_a = to_string(default_interpolation),
                  "Embedded NRLMSISE-00 profile: 'mean' (F10.7 150), 'low' (70), 'high' (250).")
      .def_static("embedded_names", &DensityProfile::embedded_names, "Names of the embedded NRLMSISE-00 tables (mean, low, high solar activity).")
      .def("density", [](const DensityProfile& p, const RealArray& h) {
             return py::vectorize([&p](double x) { return p.density(x); })(h.array);
           }, "altitude"_a,
           "rho [kg/m^3] at altitude [m] (scalar or array); InputError outside the table.")
      .def("density_derivative", [](const DensityProfile& p, const RealArray& h) {
             return py::vectorize([&p](double x) { return p.density_derivative(x); })(h.array);
           }, "altitude"_a, "d rho/dh [kg/m^4] at altitude [m] (scalar or array).")
      .def("temperature", [](const DensityProfile& p, const RealArray& h) {
             return py::vectorize([&p](double x) { return p.temperature(x); })(h.array);
           }, "altitude"_a,
           "Kinetic temperature T [K] at altitude [m] (scalar or array); InputError outside the table or when the "
           "profile has no temperature column.")
      .def("molar_mass", [](const DensityProfile& p, const RealArray& h) {
             return py::vectorize([&p](double x) { return p.molar_mass(x); })(h.array);
           }, "altitude"_a,
           "Mean molar mass M [kg/mol] at altitude [m] (scalar or array); InputError outside the table or when the "
           "profile has no molar mass column.")
      .def_property_readonly("has_temperature", &DensityProfile::has_temperature,
                             "Whether the profile tabulates the temperature [K] (bool)")
      .def_property_readonly("has_molar_mass", &DensityProfile::has_molar_mass,
                             "Whether the profile tabulates the mean molar mass [kg/mol] (bool)")
      .def_property_readonly("temperatures", &DensityProfile::temperatures, "table temperatures [K]; empty without the column")
      .def_property_readonly("molar_masses", &DensityProfile::molar_masses,
                             "table mean molar masses [kg/mol]; empty without the column")
      .def("require_covers", &DensityProfile::require_covers, "low"_a, "high"_a, "what"_a, "InputError unless the table covers altitudes low to high [m] (`what` names the user of the range).")
      .def_property_readonly("min_altitude", &DensityProfile::min_altitude, "[m]")
      .def_property_readonly("max_altitude", &DensityProfile::max_altitude, "[m]")
      .def_property_readonly("altitudes", &DensityProfile::altitudes, "table altitudes [m]")
      .def_property_readonly("densities", &DensityProfile::densities, "table densities [kg/m^3]")
      .def_property_readonly("interpolation",
                             [](const DensityProfile& p) { return to_string(p.interpolation()); }, (interpolation_choices().alternatives() + " (in log rho against altitude)").c_str())
      .def_property_readonly("source", &DensityProfile::source, "Where the table came from: embedded:<name>, a file path or 'arrays'.")
      .def_property_readonly("provenance", &DensityProfile::provenance,
                             "the file's '#' comment lines: model, inputs, version")
      .def("__repr__", [](const DensityProfile& p) {
        return "DensityProfile(" + p.source() + ", " + format_value(p.min_altitude() / 1e3) + " to " +
               with_unit(p.max_altitude() / 1e3, "km") + ", " + std::to_string(p.altitudes().size()) +
               " points, " + to_string(p.interpolation()) + " in log rho)";
      });
  m.attr("max_molar_mass") = max_molar_mass;
  m.attr("min_molar_mass") = min_molar_mass;
  m.attr("min_gas_temperature") = min_gas_temperature;
  m.attr("max_gas_temperature") = max_gas_temperature;
  m.def("require_gas_temperature", &require_gas_temperature, "kelvin"_a, "what"_a,
        "InputError '<what> must be finite and within [min_gas_temperature, max_gas_temperature] K' unless the "
        "temperature [K] is (the density profile's check).");
  m.def("require_molar_mass", &require_molar_mass, "kg_per_mol"_a, "what"_a, "holder"_a = "the value",
        "InputError unless the mean molar mass [kg/mol] is finite and within [min_molar_mass, max_molar_mass) (the density "
        "profile's check; a value >= 1 adds '(<holder> is in kg/mol, not g/mol)').");
}
