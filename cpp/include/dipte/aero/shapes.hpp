#pragma once
/// Meshes built from boxes and flat plates, in body axes (docs/aero.md) [m]. A box is a
/// closed surface wound outward; a plate has no thickness and is meshed on both sides (two
/// triangles of opposite normals per facet), since the flow can reach either side.
#include <vector>

#include <Eigen/Core>

#include "dipte/aero/mesh.hpp"

namespace dipte::aero {

/// A solid rectangular box with edges along the body axes.
struct Box {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d size = Eigen::Vector3d(0.34, 0.1, 0.1);  ///< edge lengths along x, y, z [m]
  int divisions = 1;  ///< each face split into divisions x divisions squares (2 triangles each)
};

/// A flat rectangle: the points center + a edge_a + b edge_b for a, b in [-1/2, 1/2].
/// The first side's normal is edge_a x edge_b normalised; the second side's is its opposite.
struct Plate {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d edge_a = Eigen::Vector3d(0.1, 0, 0);  ///< [m]
  Eigen::Vector3d edge_b = Eigen::Vector3d(0, 0.1, 0);  ///< [m]
  int divisions_a = 1;  ///< facets along edge_a
  int divisions_b = 1;  ///< facets along edge_b
};

/// Throws InputError for a non-finite or non-positive size, divisions < 1 or > 1000, or
/// (for a plate) parallel or zero edges.
TriangleMesh box_mesh(const Box& box);
TriangleMesh plate_mesh(const Plate& plate);
/// The triangles box_mesh / plate_mesh would build (12 n^2 for a box, 4 n_a n_b for a plate),
/// after the same checks, without building them.
std::size_t triangle_count(const Box& box);
std::size_t triangle_count(const Plate& plate);

/// A box body with `count` (0, 2 or 4) rectangular panels hinged at the rear edges (x =
/// x_center - length/2) of its long faces: panel k is hinged on the face whose outward normal is
/// +z, +y, -z, -y (k = 0..3; two panels: +z and -z), runs `panel_length` [m] from the hinge,
/// `panel_width` [m] wide (along the hinge), swept back from the face by `hinge_angle` [rad]:
/// 0 trails straight aft in the plane of the face, pi/2 stands perpendicular to the body axis.
struct RearPanels {
  int count = 4;
  double panel_length = 0.2;     ///< [m]
  double panel_width = 0.1;      ///< [m]
  double hinge_angle = 0.5235987755982988;  ///< [rad] (30 deg)
  int divisions = 1;             ///< facets along each panel edge
};
/// The rear panels of `body` as plates, in panel order (the body itself is not included).
std::vector<Plate> rear_panel_plates(const Box& body, const RearPanels& panels);

}  // namespace dipte::aero
