#pragma once
/// Shadowing by ray casting (docs/aero.md): a panel that faces the flow is shadowed when the
/// ray from its centroid towards the oncoming flow (along the vehicle's velocity in body axes)
/// meets any other triangle of the mesh. The rays are cast against a bounding-volume hierarchy
/// (binned surface-area heuristic, at most 4 triangles a leaf), built once per mesh. All rays of
/// one attitude are parallel: those of neighbouring panels (a subtree of at most 32 triangles)
/// descend the hierarchy together, as one beam (their origins' box swept along the direction),
/// and are tested one by one only against the leaves the beam reaches. A node whose triangles
/// all lie in one plane (a flat face, a plate's two sides) also keeps that plane: a ray that starts
/// off it and moves away, as every ray leaving that face does, skips the node whatever its box.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "dipte/aero/mesh.hpp"

namespace dipte::aero {

class Bvh {
 public:
  explicit Bvh(const TriangleMesh& mesh);
  /// Whether the ray origin + t direction, t in (t_min, infinity), meets a triangle other than
  /// `skip` (the triangle the ray starts on). `direction` need not be normalised; t_min is
  /// in units of |direction|.
  bool occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min, int skip) const;
  /// shadow_mask() below.
  std::vector<std::uint8_t> shadow_mask(const Eigen::Vector3d& direction) const;
  std::size_t node_count() const { return nodes_.size(); }
  std::size_t triangle_count() const { return triangles_.size(); }
  /// The largest edge of the mesh's bounding box [m]: sets the self-intersection tolerance.
  double extent() const { return extent_; }

 private:
  struct Node {
    float lo[3], hi[3];
    std::int32_t first;  // leaf: first triangle (in build order); inner: index of the left child
    std::int32_t count;  // leaf: number of triangles; inner: 0 (the right child follows the left one)
  };
  /// Whether the ray meets triangle i (build order) beyond t_min (Moller-Trumbore in double).
  bool hits(std::size_t i, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min) const;
  /// The points x with |normal . x - offset| <= half_thickness [m] hold a node's triangles.
  struct Plane {
    Eigen::Vector3d normal;  // unit
    double offset, half_thickness;
  };
  std::vector<Node> nodes_;
  std::vector<std::int32_t> plane_of_;  // per node: index into planes_, or -1 (triangles not coplanar)
  std::vector<Plane> planes_;
  std::vector<std::int32_t> order_;  // build order -> mesh triangle index
  // A beam: a range of build order, a subtree of at most 32 triangles. When every unit normal
  // in it lies within 1e-12 of +normal or -normal (a flat face, a plate's two sides), sided is
  // set and members_[begin, begin + count) lists the range's triangles, the `plus` on the
  // + side first: the sign of normal . direction tells which of them face the flow.
  struct Group {
    std::int32_t first, count, begin = 0, plus = 0;
    bool sided = false;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  };
  std::vector<Group> groups_;
  std::vector<std::int32_t> members_;
  // Per triangle in build order, together (a ray's test reads them all): v0, v1 - v0, v2 - v0
  // and (v1 - v0) x (v2 - v0).
  struct Triangle {
    Eigen::Vector3d v0, e1, e2, normal;
  };
  std::vector<Triangle> triangles_;
  // Per triangle in build order: unit normal and ray origin (centroid + 4e-6 extent normal)
  // from TriangleMesh::panels(), the origin also rounded to float.
  Eigen::Matrix3Xd unit_normal_, origin_;
  Eigen::Matrix3Xf origin_float_;
  double extent_ = 0;
};

/// For every triangle of the mesh the hierarchy was built on (mesh order): 1 if it faces the flow
/// (n . direction > 1e-12 |direction|, n its unit normal from TriangleMesh::panels()) and the ray
/// from its centroid along `direction` (the vehicle's velocity in body axes) meets another
/// triangle, else 0. The ray starts 4e-6 of the mesh's extent off the face along its normal
/// (self-intersection): an occluder closer to the face than that is not seen.
std::vector<std::uint8_t> shadow_mask(const Bvh& bvh, const Eigen::Vector3d& direction);

}  // namespace dipte::aero
