#pragma once
// Array arguments of real numbers. pybind11's default conversion (NumPy's forcecast) would
// parse strings ('2e5' as 200000) and drop the imaginary part of complex input with only a
// ComplexWarning: a RealArray argument refuses those, booleans and Python objects with an
// InputError that says what was given, and takes floats and integers (arrays, sequences,
// numbers) as float64.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include <Eigen/Core>

#include "dipte/errors.hpp"

namespace dipte::bindings {

struct RealArray {
  pybind11::array_t<double, pybind11::array::c_style> array;
  /// The values as a vector: the array must have at most one dimension (`name` in the message).
  Eigen::Map<const Eigen::ArrayXd> vector(const char* name) const {
    if (array.ndim() > 1) {
      throw InputError(std::string(name) + " must be a one-dimensional array, got " + std::to_string(array.ndim()) +
                       " dimensions");
    }
    return Eigen::Map<const Eigen::ArrayXd>(array.data(), array.size());
  }
};

}  // namespace dipte::bindings

namespace pybind11::detail {

template <>
struct type_caster<dipte::bindings::RealArray> {
  PYBIND11_TYPE_CASTER(dipte::bindings::RealArray, const_name("numpy.typing.ArrayLike"));

  bool load(handle src, bool) {
    const object a = module_::import("numpy").attr("asarray")(src);
    const object dtype = a.attr("dtype");
    const std::string kind = str(dtype.attr("kind"));
    if (kind != "f" && kind != "i" && kind != "u") {
      const std::string what = kind == "U" || kind == "S" ? "text" : kind == "c" ? "complex numbers" : kind == "b" ? "booleans" : "values";
      throw dipte::InputError("expected real numbers (floats or integers), got " + what + " " +
                              dipte::printable(std::string(repr(src)), 60) + " (NumPy dtype " + std::string(str(dtype)) + ")");
    }
    value.array = array_t<double, array::c_style | array::forcecast>::ensure(a);
    return static_cast<bool>(value.array);
  }

  static handle cast(const dipte::bindings::RealArray& v, return_value_policy, handle) { return v.array.inc_ref(); }
};

}  // namespace pybind11::detail
