#pragma once
/// A vehicle for the geometry-based aerodynamics, described in TOML (docs/aero.md): boxes,
/// plates, rear panels and point masses in body axes, with their masses; optionally given
/// mass properties instead; the reference area and length; the flow and the gas-surface
/// interaction. The example data/vehicle_3u_rear_panels.toml shows every key.
#include <string>

#include "dipte/aero/gas_surface.hpp"
#include "dipte/aero/mass.hpp"
#include "dipte/aero/mesh.hpp"

namespace dipte::aero {

struct GeometryVehicle {
  TriangleMesh mesh;
  MassProperties mass;
  double reference_area = 0.01;   ///< S [m^2]
  double reference_length = 0.1;  ///< l [m]
  FlowConditions flow;
  GasSurface surface;
  std::string source;             ///< where it came from, for messages and records
};

/// Throws InputError naming the line for malformed TOML, an unknown key, a value of the wrong
/// type or out of range, no geometry, or no mass (neither parts with mass_kg > 0 nor [mass]).
GeometryVehicle parse_vehicle(const std::string& text, const std::string& source = "vehicle");
/// The same from a file of at most 1 MiB.
GeometryVehicle load_vehicle(const std::string& path);

}  // namespace dipte::aero
