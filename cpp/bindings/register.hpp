#pragma once
// One registration function per public header; module.cpp calls them in order.
#include <pybind11/pybind11.h>

#include <string>

#include "dipte/errors.hpp"

namespace dipte::bindings {
/// "0.042 kg m^2" for __repr__: the value as messages show it and its unit ("-" shows none).
inline std::string with_unit(double value, const std::string& unit) {
  return format_value(value) + (unit.empty() || unit == "-" ? "" : " " + unit);
}

void register_errors(pybind11::module_& m);
void register_orbit(pybind11::module_& m);
void register_atmosphere(pybind11::module_& m);
void register_fit(pybind11::module_& m);
void register_model(pybind11::module_& m);
void register_parameters(pybind11::module_& m);
void register_floquet(pybind11::module_& m);
void register_sweep(pybind11::module_& m);
void register_uncertain(pybind11::module_& m);
void register_config(pybind11::module_& m);
void register_aero(pybind11::module_& m);
void register_nonlinear(pybind11::module_& m);
}  // namespace dipte::bindings
