#pragma once
// Mesh files written by the tests: a binary STL of a mesh (50 bytes a triangle, stored normal 0).
#include <cstdint>
#include <string>

#include "dipte/aero/mesh.hpp"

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
