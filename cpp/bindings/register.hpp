#pragma once
// One registration function per public header; module.cpp calls them in order.
#include <pybind11/pybind11.h>

namespace dipte::bindings {
void register_errors(pybind11::module_& m);
void register_orbit(pybind11::module_& m);
void register_atmosphere(pybind11::module_& m);
void register_fit(pybind11::module_& m);
void register_model(pybind11::module_& m);
void register_parameters(pybind11::module_& m);
void register_floquet(pybind11::module_& m);
void register_sweep(pybind11::module_& m);
void register_config(pybind11::module_& m);
void register_aero(pybind11::module_& m);
}  // namespace dipte::bindings
