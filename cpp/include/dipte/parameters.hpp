#pragma once
/// The parameter registry: every model parameter once, with its unit, default, valid range,
/// how it enters the model and whether changing it re-tabulates the functions of time.
/// Configuration keys, chart axes, margin parameters, plot labels, chart metadata and the
/// reference documentation (docs/parameters.md) are generated from it.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "dipte/model_spec.hpp"

namespace dipte {

struct Parameter {
  std::string name;         ///< axis and margin name ("cma", "inertia", ...)
  std::string symbol;       ///< for labels ("C_ma", "J")
  std::string unit;         ///< SI unit or "-" ("km" for the altitudes, as their names say)
  std::string description;  ///< what it is and how it enters the model
  std::string config_key;   ///< "section.key" of the configuration, "" when derived from other keys
  double low, high;         ///< valid range
  bool low_open, high_open;  ///< whether the range excludes low / high
  bool retabulates;         ///< changing it re-tabulates the functions of time (orbit axes)
  std::function<double(const ModelParameters&)> get;
  std::function<void(ModelParameters&, double)> set;     ///< on an axis or in a margin
  std::function<void(ModelParameters&, double)> assign = nullptr;  ///< from its configuration key (set unless stated)
  /// The default margin search span either side of the design value [the unit] (NaN: none; a
  /// margin then needs one given), or with margin_span_relative a fraction of that value.
  double margin_span = std::numeric_limits<double>::quiet_NaN();
  bool margin_span_relative = false;

  /// "> 0", "in [-1, 1]", "any finite value": for help texts and messages.
  std::string range_text() const;
  /// "C_ma [-]" style label.
  std::string label() const;
  /// Throws InputError "<where>: <shown> = <x> is out of range (...)" unless x is valid;
  /// shown defaults to the name (a configuration key shows itself).
  void check(double x, const std::string& where, const std::string& shown = "") const;
};

/// Every parameter, in documentation order.
const std::vector<Parameter>& model_parameters();
/// The parameter of that name; InputError with the nearest valid name otherwise.
const Parameter& model_parameter(const std::string& name);
/// The default margin search span of a parameter at `m` [its unit]: its margin_span, times its
/// value when relative; InputError naming the parameters that have one otherwise.
double default_margin_span(const std::string& name, const ModelParameters& m);
/// The unit of a registry parameter; "-" for any other name (Mathieu's a and q, scale factors).
std::string parameter_unit(const std::string& name);
/// The nearest of `valid` to `word` (edit distance with a bonus for a common prefix).
std::string nearest_name(const std::string& word, const std::vector<std::string>& valid);
/// The registry as a Markdown table (docs/parameters.md is this text).
std::string parameters_markdown();

}  // namespace dipte
