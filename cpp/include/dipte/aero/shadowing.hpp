#pragma once
/// Shadowing by ray casting (docs/aero.md): a panel that faces the flow is shadowed when the
/// ray from its centroid towards the oncoming flow (along the vehicle's velocity in body axes)
/// meets any other triangle of the mesh. The rays are cast against a bounding-volume hierarchy
/// (binned surface-area heuristic, at most 4 triangles a leaf), built once per mesh.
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
  std::size_t node_count() const { return nodes_.size(); }
  std::size_t triangle_count() const { return v0_.size(); }
  /// The largest edge of the mesh's bounding box [m]: sets the self-intersection tolerance.
  double extent() const { return extent_; }

 private:
  struct Node {
    float lo[3], hi[3];
    std::int32_t first;  // leaf: first triangle (in build order); inner: index of the left child
    std::int32_t count;  // leaf: number of triangles; inner: 0 (the right child follows the left one)
  };
  std::vector<Node> nodes_;
  std::vector<std::int32_t> order_;  // build order -> mesh triangle index
  // Per triangle in build order: v0, v1 - v0, v2 - v0 and (v1 - v0) x (v2 - v0).
  std::vector<Eigen::Vector3d> v0_, e1_, e2_, normal_;
  double extent_ = 0;
};

/// For every triangle: 1 if it faces the flow (n . direction > 1e-12 |direction|) and the ray from its centroid
/// along `direction` (the vehicle's velocity in body axes) meets another triangle, else 0.
/// The ray starts 4e-6 of the mesh's extent off the face along its normal (self-intersection):
/// an occluder closer to the face than that is not seen.
std::vector<std::uint8_t> shadow_mask(const Bvh& bvh, const Panels& panels, const Eigen::Vector3d& direction);

}  // namespace dipte::aero
