#include <pybind11/stl.h>

#include <limits>

#include "dipte/errors.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/uncertain.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

void register_uncertain(py::module_& m) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  py::class_<Distribution>(m, "Distribution",
                           "One uncertain input: a parameter (registry name or 'f107') and its distribution "
                           "(uniform: low, high; normal: mean, std; lognormal: median, log_std; truncated_normal: "
                           "mean, std, low, high), in the parameter's unit. Checked against its valid range.")
      .def(py::init([](std::string name, const std::string& distribution, double low, double high, double mean,
                       double std_dev, double median, double log_std, const std::string& family) {
             Distribution d{std::move(name), parse_distribution_kind(distribution), low, high, mean, std_dev, median, log_std};
             check_distribution(d, "distribution", family);
             return d;
           }),
           "name"_a, "distribution"_a, "low"_a = nan, "high"_a = nan, "mean"_a = nan, "std"_a = nan, "median"_a = nan,
           "log_std"_a = nan, "family"_a = "dipte",
           "family 'dipte' (registry parameters and 'f107') or 'mathieu' ('a', 'q') names what may be uncertain")
      .def_readonly("name", &Distribution::name, "Registry parameter name or f107")
      .def_property_readonly("distribution", [](const Distribution& d) { return to_string(d.kind); }, distribution_choices().alternatives().c_str())
      .def_readonly("low", &Distribution::low, "Lower bound [the parameter's unit] (uniform, truncated_normal)")
      .def_readonly("high", &Distribution::high, "Upper bound [the parameter's unit] (uniform, truncated_normal)")
      .def_readonly("mean", &Distribution::mean, "Mean [the parameter's unit] (normal, truncated_normal)")
      .def_readonly("std", &Distribution::std_dev, "Standard deviation [the parameter's unit] (normal, truncated_normal)")
      .def_readonly("median", &Distribution::median, "Median [the parameter's unit] (lognormal)")
      .def_readonly("log_std", &Distribution::log_std, "Standard deviation of ln x [-] (lognormal)")
      .def("__repr__", [](const Distribution& d) {
        std::string s = "Distribution('" + d.name + "', '" + to_string(d.kind) + "'";
        for (const auto& [k, v] : distribution_fields(d)) {
          if (v == v) s += ", " + k + "=" + format_value(v);
        }
        return s + ")";
      });
  m.def("check_distributions", &check_distributions, "inputs"_a, "where"_a = "uq", "family"_a = "dipte",
        "InputError unless every distribution is valid and no parameter is named twice.");
  m.def("check_support", [](const ModelSpec& base, const std::vector<Distribution>& inputs,
                            const std::vector<std::pair<std::string, double>>& fixed, const std::string& where) {
          check_support(base, inputs, fixed, where);
        }, "base"_a, "inputs"_a, "fixed"_a = std::vector<std::pair<std::string, double>>{}, "where"_a = "uq",
        "InputError naming the inputs and their ranges' ends unless every corner of the box of the inputs' sampled "
        "ranges (fixed: (parameter, value) pairs held) gives a valid model: apogee >= perigee, a rigid body's "
        "inertias, finite weights.");
  m.def("sampled_range", [](const Distribution& d) { return sampled_range(d); }, "d"_a,
        "(lowest, highest) value a sample of d can take [the parameter's unit].");
  m.def("uncertain_parameter", &uncertain_parameter, "name"_a, "family"_a = "dipte", py::return_value_policy::reference,
        "The parameter an uncertain input may name: a registry parameter or 'f107' (F10.7 [sfu]).");
  m.def("uncertain_parameter_names", &uncertain_parameter_names, "family"_a = "dipte", "Names a probability run accepts as uncertain inputs for a family (dipte or mathieu).");

  py::class_<UqOptions>(m, "UqOptions", "How a probability run samples (see dipte.uq).")
      .def(py::init([](const std::string& method, long samples, int scramblings, std::uint64_t seed, bool indices,
                       double confidence, int nearest) {
             UqOptions o{parse_sampling_method(method), samples, scramblings, seed, indices, confidence, nearest};
             check_uq_options(o, "uq");
             return o;
           }),
           "method"_a = to_string(UqOptions{}.method), "samples"_a = UqOptions{}.samples,
           "scramblings"_a = UqOptions{}.scramblings, "seed"_a = UqOptions{}.seed, "indices"_a = UqOptions{}.indices,
           "confidence"_a = UqOptions{}.confidence, "nearest"_a = UqOptions{}.nearest)
      .def_property_readonly("method", [](const UqOptions& o) { return to_string(o.method); },
                             sampling_method_choices().list().described().c_str())
      .def_readonly("samples", &UqOptions::samples, "Samples [-] (sobol: scramblings x a power of two)")
      .def_readonly("scramblings", &UqOptions::scramblings, "Independent scramblings (or Monte Carlo batches) for the interval [-]")
      .def_readonly("seed", &UqOptions::seed, "Random seed [-]")
      .def_readonly("indices", &UqOptions::indices, "Also compute first-order and total Sobol indices")
      .def_readonly("confidence", &UqOptions::confidence, "Confidence level of the intervals [-]")
      .def_readonly("nearest", &UqOptions::nearest, "Samples nearest the boundary to report [-]");
}

}  // namespace dipte::bindings
