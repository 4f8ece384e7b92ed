#pragma once
/// One input of a chart or a list of evaluated points (chart metadata): its name, its value
/// as text (the CSV comment lines show it so; numbers in the shortest text that reads back
/// to the same double) and its type, so that JSON files (the .npz's inputs_json) and Python
/// hold numbers as numbers and switches as booleans.
#include <string>
#include <utility>

#include "dipte/errors.hpp"

namespace dipte {

struct ChartInput {
  enum class Type { text, number, integer, boolean };
  std::string name;
  std::string text;
  Type type = Type::text;

  ChartInput(std::string n, std::string t, Type ty = Type::text) : name(std::move(n)), text(std::move(t)), type(ty) {}
  /// A real number (its unit is the parameter registry's, or the option's documented one).
  static ChartInput number(std::string n, double x) { return {std::move(n), format_value(x), Type::number}; }
  static ChartInput integer(std::string n, long long x) { return {std::move(n), std::to_string(x), Type::integer}; }
  static ChartInput boolean(std::string n, bool x) { return {std::move(n), x ? "true" : "false", Type::boolean}; }
};

}  // namespace dipte
