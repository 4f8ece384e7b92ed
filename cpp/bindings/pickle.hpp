#pragma once
// Pickling of the engine's structs through their fields: one line per class,
//   pickle_fields<FastOptions, &FastOptions::theta, &FastOptions::min_steps, &FastOptions::error_estimate>();
// gives the class __getstate__ (a tuple of the fields, in that order) and __setstate__ (a
// default-constructed struct with each field assigned back), so a copy is the original bit for
// bit (doubles go through Python floats, arrays through NumPy float64). A field of a bound class
// is pickled by that class's own pickling; enums go as their integer value, shared pointers as
// None or their value, vectors element by element; a struct that is no Python class (ModelOptions
// inside ModelSpec) gets a Codec specialization through Fields. Classes with private state use
// pickle_with and their public constructors instead.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dipte/errors.hpp"

namespace dipte::bindings {

// How one field goes into the pickled state and back: the default is pybind11's own conversion
// (numbers, strings, bound classes, Eigen, STL containers of those).
template <class X, class = void>
struct Codec {
  static pybind11::object encode(const X& x) { return pybind11::cast(x); }
  static X decode(pybind11::handle h) { return h.cast<X>(); }
};

template <class X, std::size_t N>
struct Codec<X[N]> {  // a C array (FloquetResult's multipliers): a list
  static pybind11::object encode(const X (&x)[N]) {
    pybind11::list out;
    for (const X& e : x) out.append(Codec<X>::encode(e));
    return out;
  }
  static void decode_into(pybind11::handle h, X (&x)[N]) {
    if (pybind11::len(h) != N) throw InputError("unpickling: expected " + std::to_string(N) + " values");
    for (std::size_t i = 0; i < N; ++i) x[i] = Codec<X>::decode(h[pybind11::int_(i)]);
  }
};

// Assigns the decoded h to x (arrays element by element).
template <class X>
void decode_into(pybind11::handle h, X& x) {
  if constexpr (std::is_array_v<X>) {
    Codec<X>::decode_into(h, x);
  } else {
    x = Codec<X>::decode(h);
  }
}

template <class X>
struct Codec<X, std::enable_if_t<std::is_enum_v<X>>> {
  using U = std::underlying_type_t<X>;
  static pybind11::object encode(X x) { return pybind11::int_(static_cast<U>(x)); }
  static X decode(pybind11::handle h) { return static_cast<X>(h.cast<U>()); }
};

template <class X>
struct Codec<std::shared_ptr<const X>> {
  static pybind11::object encode(const std::shared_ptr<const X>& p) {
    return p ? Codec<X>::encode(*p) : pybind11::none();
  }
  static std::shared_ptr<const X> decode(pybind11::handle h) {
    if (h.is_none()) return nullptr;
    return std::make_shared<const X>(Codec<X>::decode(h));
  }
};

template <class X>
struct Codec<std::optional<X>> {
  static pybind11::object encode(const std::optional<X>& o) { return o ? Codec<X>::encode(*o) : pybind11::none(); }
  static std::optional<X> decode(pybind11::handle h) {
    if (h.is_none()) return std::nullopt;
    return Codec<X>::decode(h);
  }
};

template <class X>
struct Codec<std::vector<X>, std::enable_if_t<!std::is_arithmetic_v<X>>> {
  static pybind11::object encode(const std::vector<X>& v) {
    pybind11::list out;
    for (const X& x : v) out.append(Codec<X>::encode(x));
    return out;
  }
  static std::vector<X> decode(pybind11::handle h) {
    std::vector<X> v;
    for (const pybind11::handle x : h) v.push_back(Codec<X>::decode(x));
    return v;
  }
};

// The state of a T as the tuple of its fields M... (member pointers, of T or of a base of T).
template <class T, auto... M>
struct Fields {
  template <auto P>
  using Field = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<T&>().*P)>>;

  static pybind11::tuple encode(const T& t) { return pybind11::make_tuple(Codec<Field<M>>::encode(t.*M)...); }
  static T decode(pybind11::handle state) {
    const auto s = pybind11::reinterpret_borrow<pybind11::tuple>(state);
    if (!pybind11::isinstance<pybind11::tuple>(state) || s.size() != sizeof...(M)) {
      throw InputError("unpickling: expected the state of " + std::string(pybind11::str(pybind11::type::of<T>().attr("__name__"))) +
                       " as a tuple of " + std::to_string(sizeof...(M)) + " fields, got " +
                       printable(std::string(pybind11::repr(state)), 80));
    }
    if constexpr (std::is_default_constructible_v<T>) {
      T t{};
      std::size_t i = 0;
      (decode_into(s[i++], t.*M), ...);
      return t;
    } else {  // an aggregate with a member that has no default (BasisFit's series): M... in declaration order
      return build(s, std::index_sequence_for<decltype(M)...>{});
    }
  }

 private:
  template <std::size_t... I>
  static T build(const pybind11::tuple& s, std::index_sequence<I...>) {
    return T{Codec<Field<M>>::decode(s[I])...};
  }
};

// __getstate__ / __setstate__ of the bound class T from get(const T&) -> tuple and set(tuple) -> T.
template <class T, class Get, class Set>
void pickle_with(Get get, Set set) {
  auto cls = pybind11::reinterpret_borrow<pybind11::class_<T>>(pybind11::type::of<T>());
  cls.def(pybind11::pickle(get, set), pybind11::arg("state"));  // __setstate__(self, state)
}

// Pickling of the bound struct T through its fields M... (see the top of this file).
template <class T, auto... M>
void pickle_fields() {
  pickle_with<T>([](const T& t) { return Fields<T, M...>::encode(t); },
                 [](const pybind11::tuple& s) { return Fields<T, M...>::decode(s); });
}

}  // namespace dipte::bindings
