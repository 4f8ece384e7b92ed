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
  std::string text;               ///< the TOML text it was parsed from ("" when built otherwise)
  double hinge_angle_deg = 0;     ///< of its [rear_panels] [deg] (0 without them)
  bool has_rear_panels = false;   ///< whether it has [rear_panels]
  /// The file's center_of_mass_outside: the centre of mass may lie outside the mesh's bounding
  /// box (refused otherwise: a moment reference off the body is rarely meant).
  bool center_of_mass_outside = false;
};

/// Throws InputError naming the line for malformed TOML, an unknown key, a value of the wrong
/// type or out of range, no geometry, no mass (neither parts with mass_kg > 0 nor [mass]),
/// parts of more than max_mesh_triangles triangles in all (counted before any is built), or a
/// centre of mass outside the mesh's bounding box without center_of_mass_outside = true.
GeometryVehicle parse_vehicle(const std::string& text, const std::string& source = "vehicle");
/// The same from a file of at most 1 MiB.
GeometryVehicle load_vehicle(const std::string& path);
/// The vehicle parsed again with its [rear_panels] hinge_angle_deg set to `degrees` (mesh and
/// mass model follow); InputError when it has no [rear_panels] or no text, or for a bad angle.
GeometryVehicle with_hinge_angle(const GeometryVehicle& vehicle, double degrees);

}  // namespace dipte::aero
