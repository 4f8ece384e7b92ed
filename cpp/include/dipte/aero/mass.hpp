#pragma once
/// Mass properties in body axes (docs/aero.md): mass [kg], centre of mass [m] and the inertia
/// tensor about the centre of mass [kg m^2], from uniform-density parts or given directly.
#include <vector>

#include <Eigen/Core>

#include "dipte/aero/mesh.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/model.hpp"

namespace dipte::aero {

struct MassProperties {
  double mass = 0;                                           ///< [kg]
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         ///< about the centre of mass [kg m^2]
};
/// Throws InputError unless the mass is > 0, everything is finite and the tensor is symmetric
/// (to 1e-12 of its largest entry) with principal moments >= 0 that satisfy the triangle
/// inequalities of a rigid body.
void validate(const MassProperties& properties);

/// One part: its mass [kg], centroid [m] and second central moment per unit mass
/// C = E[(x - c)(x - c)^T] [m^2]; its inertia about its centroid is mass (tr C I - C).
struct MassPart {
  double mass = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
};
/// A uniform solid box: C = diag(size^2) / 12.
MassPart solid_box_part(const Box& box, double mass);
/// A uniform thin plate: C = (edge_a edge_a^T + edge_b edge_b^T) / 12.
MassPart plate_part(const Plate& plate, double mass);
/// A point mass (C = 0), e.g. a payload or a ballast mass.
MassPart point_part(const Eigen::Vector3d& position, double mass);
/// The uniform solid a closed, outward-wound mesh encloses (tetrahedra from the origin).
/// Throws InputError for a mesh that is not closed (require_closed), duplicated triangles, or an
/// enclosed volume not > 0 (an inward-wound mesh).
MassPart solid_mesh_part(const TriangleMesh& mesh, double mass);

/// The whole vehicle from its parts (parallel-axis theorem). Throws InputError for no parts or
/// a part of mass <= 0.
MassProperties combine(const std::vector<MassPart>& parts);

/// The pitch model's vehicle: S and l as given, J = I_yy, I_xx and I_zz the diagonal of the
/// inertia tensor in body axes (the pitch model takes the body axes as principal; the products
/// of inertia are reported beside it by the callers that show them).
Vehicle vehicle_from(const MassProperties& properties, double reference_area, double reference_length);

}  // namespace dipte::aero
