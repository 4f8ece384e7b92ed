// A vehicle given as a mesh file (`dipte aero part.obj`, dipte.aero.mesh_vehicle) on arbitrary
// bytes: the mesh parsers, then everything a mesh vehicle goes through before its curve (the
// closedness and orientation check, duplicated faces, the uniform solid's mass properties, the
// centre of mass inside the bounding box, the panels and shadowing set-up, one attitude). The
// first byte chooses the options a user may give (bit 0: open_mesh, bit 1:
// center_of_mass_outside with a centre of mass 1 m off the body, bit 2: a scale of 1e-3, as
// for a mesh in mm); the rest is the mesh, read as OBJ and as STL. Every input gives a result
// or dipte::InputError, and never a crash, a leak or an out-of-bounds read.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dipte/aero/mass.hpp"
#include "dipte/aero/mesh.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/errors.hpp"

namespace {

void vehicle_of(const dipte::aero::TriangleMesh& mesh, std::uint8_t flags) {
  dipte::aero::AeroOptions options;
  options.open_mesh = (flags & 1) != 0;
  options.center_of_mass_outside = (flags & 2) != 0;
  const auto [lo, hi] = mesh.bounds();
  if (options.open_mesh) {
    options.center_of_mass = 0.5 * (lo + hi);  // no solid: the user states the centre of mass
  } else {
    const dipte::aero::MassPart solid = dipte::aero::solid_mesh_part(mesh, 1.0);
    options.center_of_mass = dipte::aero::combine({solid}).center_of_mass;
  }
  if (options.center_of_mass_outside) options.center_of_mass.x() = hi.x() + 1.0;
  const dipte::aero::PanelAero aero(mesh, options);
  (void)aero.at(-0.2, 0.01);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t flags = data[0];
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const double scale = (flags & 4) != 0 ? 1e-3 : 1.0;
  try {
    vehicle_of(dipte::aero::parse_obj(bytes, scale, "fuzz.obj"), flags);
  } catch (const dipte::InputError&) {
  }
  try {
    vehicle_of(dipte::aero::parse_stl(bytes, scale, "fuzz.stl"), flags);
  } catch (const dipte::InputError&) {
  }
  return 0;
}
