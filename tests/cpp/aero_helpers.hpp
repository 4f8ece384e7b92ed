#pragma once
// Helpers of the aerodynamics tests: a binary STL of a mesh (50 bytes a triangle, stored
// normal 0), and the message of the InputError a call throws.
#include <cstdint>
#include <functional>
#include <string>

#include "dipte/aero/mesh.hpp"
#include "dipte/errors.hpp"

inline std::string binary_stl(const dipte::aero::TriangleMesh& mesh) {
  std::string bytes(80, ' ');
  const auto n = static_cast<std::uint32_t>(mesh.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    float record[12] = {};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) record[3 + 3 * k + a] = static_cast<float>(mesh.vertex(t, k)[a]);
    bytes.append(reinterpret_cast<const char*>(record), 48);
    bytes.append(2, '\0');
  }
  return bytes;
}

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const dipte::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}
