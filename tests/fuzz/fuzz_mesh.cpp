// The OBJ and STL parsers on arbitrary bytes: each returns a valid mesh or throws
// dipte::InputError, and never crashes, leaks or reads out of bounds. A parsed mesh is also
// given to the panel aerodynamics (ray-cast shadows included) at one attitude.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dipte/aero/mesh.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/errors.hpp"

namespace {

void exercise(const dipte::aero::TriangleMesh& mesh) {
  dipte::aero::AeroOptions options;
  const auto [lo, hi] = mesh.bounds();
  options.center_of_mass = 0.5 * (lo + hi);
  const dipte::aero::PanelAero aero(mesh, options);
  (void)aero.at(0.3, 0.01);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    exercise(dipte::aero::parse_obj(bytes, 1, "fuzz.obj"));
  } catch (const dipte::InputError&) {
  }
  try {
    exercise(dipte::aero::parse_stl(bytes, 1, "fuzz.stl"));
  } catch (const dipte::InputError&) {
  }
  return 0;
}
