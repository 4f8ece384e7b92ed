#pragma once
// A read-write property whose setter names its argument `value` (def_readwrite's is `arg0`,
// which the stubs and inspect.signature would show): .def_property("x", getter(&C::x),
// setter(&C::x), "doc") does what .def_readwrite("x", &C::x, "doc") does otherwise.
#include <pybind11/pybind11.h>

namespace dipte::bindings {
template <class C, class D>
auto getter(D C::*member) {
  return [member](const C& c) -> const D& { return c.*member; };
}

template <class C, class D>
pybind11::cpp_function setter(D C::*member) {
  return pybind11::cpp_function([member](C& c, const D& value) { c.*member = value; },
                                pybind11::is_method(pybind11::type::of<C>()), pybind11::arg("value"));
}
}  // namespace dipte::bindings
