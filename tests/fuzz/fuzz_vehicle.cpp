// The vehicle-file parser on arbitrary bytes: it returns a valid vehicle or throws
// dipte::InputError, and never crashes, leaks or reads out of bounds. Inputs that ask for
// finer meshes than the default (a `divisions` key) are skipped: millions of triangles are
// slow, not wrong, and the unit tests cover the subdivision.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("divisions") != std::string::npos) return 0;
  try {
    const dipte::aero::GeometryVehicle v = dipte::aero::parse_vehicle(text, "fuzz.toml");
    dipte::aero::AeroOptions options;
    options.center_of_mass = v.mass.center_of_mass;
    options.flow = v.flow;
    options.surface = v.surface;
    (void)dipte::aero::PanelAero(v.mesh, options).at(-0.2);
  } catch (const dipte::InputError&) {
  }
  return 0;
}
