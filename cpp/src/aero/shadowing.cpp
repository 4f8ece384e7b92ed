#include "dipte/aero/shadowing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace dipte::aero {
namespace {

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void grow(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  double half_area() const {
    if (!(hi.x() >= lo.x())) return 0;
    const Eigen::Vector3d d = hi - lo;
    return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
  }
};

constexpr int bins = 12;
constexpr int leaf_size = 4;
// Deeper nodes become leaves whatever their size, which bounds the traversal stack.
constexpr int max_depth = 64;

// float bounds rounded outward, so that a box never shrinks below its triangles.
float down(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float up(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace

Bvh::Bvh(const TriangleMesh& mesh) {
  const auto n = static_cast<std::int32_t>(mesh.size());
  const auto [lo, hi] = mesh.bounds();
  extent_ = (hi - lo).maxCoeff();
  std::vector<Aabb> box(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> centre(static_cast<std::size_t>(n));
  for (std::int32_t t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t);
    for (int k = 0; k < 3; ++k) box[i].grow(mesh.vertex(i, k));
    centre[i] = 0.5 * (box[i].lo + box[i].hi);
  }
  order_.resize(static_cast<std::size_t>(n));
  for (std::int32_t t = 0; t < n; ++t) order_[static_cast<std::size_t>(t)] = t;
  nodes_.reserve(2 * static_cast<std::size_t>(n / leaf_size + 1));
  nodes_.push_back({});
  struct Task {
    std::int32_t node, first, count, depth;
  };
  // Pad: 1e-6 of the extent is more than 10 float ulps of any coordinate of the mesh, so the
  // float slab test never misses a box the exact ray meets.
  const double pad = 1e-6 * (hi - lo).maxCoeff();
  std::vector<Task> stack{{0, 0, n, 0}};
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    Aabb bounds, centres;
    for (std::int32_t k = task.first; k < task.first + task.count; ++k) {
      const auto t = static_cast<std::size_t>(order_[static_cast<std::size_t>(k)]);
      bounds.grow(box[t]);
      centres.grow(centre[t]);
    }
    Node& node = nodes_[static_cast<std::size_t>(task.node)];
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = down(bounds.lo[a] - pad);
      node.hi[a] = up(bounds.hi[a] + pad);
    }
    node.first = task.first;
    node.count = task.count;
    if (task.count <= leaf_size || task.depth >= max_depth) continue;
    // Binned SAH over the longest axis of the centroids' bounds.
    int axis = 0;
    const Eigen::Vector3d span = centres.hi - centres.lo;
    if (span.y() > span[axis]) axis = 1;
    if (span.z() > span[axis]) axis = 2;
    if (!(span[axis] > 0)) continue;  // all centroids coincide: keep as a leaf
    std::array<Aabb, bins> bin_box;
    std::array<std::int32_t, bins> bin_count{};
    const double scale = bins / span[axis];
    const auto bin_of = [&](std::size_t t) {
      return std::min(bins - 1, static_cast<int>((centre[t][axis] - centres.lo[axis]) * scale));
    };
    for (std::int32_t k = task.first; k < task.first + task.count; ++k) {
      const auto t = static_cast<std::size_t>(order_[static_cast<std::size_t>(k)]);
      const int b = bin_of(t);
      bin_box[static_cast<std::size_t>(b)].grow(box[t]);
      ++bin_count[static_cast<std::size_t>(b)];
    }
    std::array<double, bins - 1> right_cost{};
    Aabb acc;
    std::int32_t acc_count = 0;
    for (int b = bins - 1; b > 0; --b) {
      acc.grow(bin_box[static_cast<std::size_t>(b)]);
      acc_count += bin_count[static_cast<std::size_t>(b)];
      right_cost[static_cast<std::size_t>(b - 1)] = acc.half_area() * acc_count;
    }
    acc = Aabb{};
    acc_count = 0;
    double best = std::numeric_limits<double>::infinity();
    int split = -1;
    for (int b = 0; b < bins - 1; ++b) {
      acc.grow(bin_box[static_cast<std::size_t>(b)]);
      acc_count += bin_count[static_cast<std::size_t>(b)];
      const double cost = acc.half_area() * acc_count + right_cost[static_cast<std::size_t>(b)];
      if (acc_count > 0 && acc_count < task.count && cost < best) {
        best = cost;
        split = b;
      }
    }
    if (split < 0) continue;
    const auto mid = std::partition(order_.begin() + task.first, order_.begin() + task.first + task.count,
                                    [&](std::int32_t t) { return bin_of(static_cast<std::size_t>(t)) <= split; });
    const auto left_count = static_cast<std::int32_t>(mid - (order_.begin() + task.first));
    const auto left = static_cast<std::int32_t>(nodes_.size());
    nodes_[static_cast<std::size_t>(task.node)].first = left;
    nodes_[static_cast<std::size_t>(task.node)].count = 0;
    nodes_.push_back({});
    nodes_.push_back({});
    stack.push_back({left + 1, task.first + left_count, task.count - left_count, task.depth + 1});
    stack.push_back({left, task.first, left_count, task.depth + 1});
  }
  v0_.resize(static_cast<std::size_t>(n));
  e1_.resize(static_cast<std::size_t>(n));
  e2_.resize(static_cast<std::size_t>(n));
  normal_.resize(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    const auto t = static_cast<std::size_t>(order_[k]);
    v0_[k] = mesh.vertex(t, 0);
    e1_[k] = mesh.vertex(t, 1) - v0_[k];
    e2_[k] = mesh.vertex(t, 2) - v0_[k];
    normal_[k] = e1_[k].cross(e2_[k]);
  }
}

bool Bvh::occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min, int skip) const {
  float o[3], inv[3];
  for (int a = 0; a < 3; ++a) {
    o[a] = static_cast<float>(origin[a]);
    // 1/0 = inf is what the slab test needs for an axis the ray does not move along.
    inv[a] = static_cast<float>(1.0 / direction[a]);
  }
  std::int32_t stack[2 * max_depth + 4];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    // Slab test in float against boxes padded at build time by more than the rounding of the
    // origin to float. A NaN (0 * inf: the origin on a slab of an axis the ray does not move
    // along) leaves the interval as it is: std::max and std::min return their first argument.
    float t0 = 0, t1 = std::numeric_limits<float>::infinity();
    for (int a = 0; a < 3; ++a) {
      float ta = (node.lo[a] - o[a]) * inv[a], tb = (node.hi[a] - o[a]) * inv[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    const bool miss = t0 > t1;
    if (miss) continue;
    if (node.count == 0) {
      stack[top++] = node.first + 1;
      stack[top++] = node.first;
      continue;
    }
    for (std::int32_t k = node.first; k < node.first + node.count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (order_[i] == skip) continue;
      // The plane first: most triangles a ray leaving a surface meets in a leaf lie behind its
      // origin (its own face's neighbours), and two dot products reject them.
      const double facing = normal_[i].dot(direction);
      if (facing == 0 || normal_[i].dot(v0_[i] - origin) / facing <= t_min) continue;
      // Moller-Trumbore in double.
      const Eigen::Vector3d p = direction.cross(e2_[i]);
      const double det = e1_[i].dot(p);
      if (det == 0) continue;  // the ray runs in the triangle's plane
      const double inv_det = 1 / det;
      const Eigen::Vector3d s = origin - v0_[i];
      const double u = s.dot(p) * inv_det;
      if (u < 0 || u > 1) continue;
      const Eigen::Vector3d q = s.cross(e1_[i]);
      const double v = direction.dot(q) * inv_det;
      if (v < 0 || u + v > 1) continue;
      if (e2_[i].dot(q) * inv_det > t_min) return true;
    }
  }
  return false;
}

std::vector<std::uint8_t> shadow_mask(const Bvh& bvh, const Panels& panels, const Eigen::Vector3d& direction) {
  std::vector<std::uint8_t> mask(panels.size(), 0);
  // The ray starts off the face by 4e-6 of the mesh's extent, four times the boxes' padding
  // (Bvh::Bvh): outside the boxes that hold only its own face's triangles, so the traversal
  // skips them, and clear of the edge of a neighbouring face that a grazing ray runs into (a
  // box's front edge at alpha -> 0). Hits before the origin's offset are not counted.
  const double offset = 4e-6 * bvh.extent();
  const double t_min = 0;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    // Grazed to within 1e-12 rad is not facing: such a face is treated like a back face, the
    // same on both sides of a = 0, so that sin(pi) = 1.2e-16 in doubles does not shadow one of
    // a symmetric body's grazed faces and not its mirror image.
    if (panels.normal.col(c).dot(direction) <= 1e-12 * direction.norm()) continue;
    const Eigen::Vector3d origin = panels.centroid.col(c) + offset * panels.normal.col(c);
    mask[k] = bvh.occluded(origin, direction, t_min, static_cast<int>(k)) ? 1 : 0;
  }
  return mask;
}

}  // namespace dipte::aero
