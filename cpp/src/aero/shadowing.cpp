#include "dipte/aero/shadowing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dipte/interrupt.hpp"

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
// Rays of neighbouring panels traced together (Bvh::shadow_mask): larger beams share more of the
// descent but reach more leaves that each of their rays misses.
constexpr int group_size = 32;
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

// A ray's direction as the slab test needs it: 1/direction in float per axis (1/0 = inf for an
// axis the ray does not move along) and which axes it runs down.
struct Slopes {
  float inv[3];
  bool down[3];
  explicit Slopes(const Eigen::Vector3d& direction) {
    for (int a = 0; a < 3; ++a) {
      inv[a] = static_cast<float>(1.0 / direction[a]);
      down[a] = std::signbit(inv[a]);
    }
  }
};

// Slab test in float of the box [o_lo, o_hi] swept along the direction (t >= 0) against a node's
// box, which the build padded by more than the rounding of an origin to float; o_lo = o_hi is
// one ray. Float subtraction and multiplication round monotonically, so a beam meets every box
// that any of its rays meets. A NaN (0 * inf: an origin on a slab of an axis the ray does not
// move along) leaves the interval as it is: std::max and std::min return their first argument.
// t_enter receives where the box is entered [|direction|].
template <class Node>
inline __attribute__((always_inline)) bool reaches(const Node& node, const float* o_lo, const float* o_hi, const Slopes& d, float& t_enter) {
  float t0 = 0, t1 = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    const bool down = d.down[a];
    const float ta = ((down ? node.hi[a] : node.lo[a]) - (down ? o_lo[a] : o_hi[a])) * d.inv[a];
    const float tb = ((down ? node.lo[a] : node.hi[a]) - (down ? o_hi[a] : o_lo[a])) * d.inv[a];
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  t_enter = t0;
  return t0 <= t1;
}

// Whether every ray from the `count` origins along the direction stays off the slab
// |normal . x - offset| <= half_thickness for t >= 0: each starts beyond the slab on one side
// and moves away from it or along it.
template <class Plane>
bool clear_of(const Plane& p, const Eigen::Vector3d* origin, int count, const Eigen::Vector3d& direction) {
  const double rise = p.normal.dot(direction);
  double h_min = std::numeric_limits<double>::infinity(), h_max = -h_min;
  for (int r = 0; r < count; ++r) {
    const double h = p.normal.dot(origin[r]) - p.offset;
    h_min = std::min(h_min, h);
    h_max = std::max(h_max, h);
  }
  return (h_min > p.half_thickness && rise >= 0) || (h_max < -p.half_thickness && rise <= 0);
}

}  // namespace

Bvh::Bvh(const TriangleMesh& mesh) {
  const auto n = static_cast<std::int32_t>(mesh.size());
  // Triangles between interruption checks: well under 0.1 s of work in every loop here.
  constexpr std::int32_t every = 65536;
  const auto [lo, hi] = mesh.bounds();
  extent_ = (hi - lo).maxCoeff();
  std::vector<Aabb> box(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> centre(static_cast<std::size_t>(n));
  for (std::int32_t t = 0; t < n; ++t) {
    if (t % every == 0) check_interrupt("shadowing set-up");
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
    bool grouped;         // within a beam's subtree already
    std::int32_t plane;   // the parent's plane (it holds this node's triangles too), or -1
  };
  // Pad: 1e-6 of the extent is more than 10 float ulps of any coordinate of the mesh, so the
  // float slab test never misses a box the exact ray meets.
  const double pad = 1e-6 * (hi - lo).maxCoeff();
  // A node is planar when its vertices lie within 1e-6 of the extent of one triangle's plane, far
  // inside the rays' 4e-6 offset off their face. The slab is widened by 1e-9 of the coordinates'
  // size, far more than the rounding of the Moller-Trumbore test and of a ray's height over the
  // plane, so that a ray judged clear of the slab never meets one of the node's triangles.
  const double coplanar = 1e-6 * extent_;
  const double margin = 1e-9 * (extent_ + std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()));
  std::int64_t work = 0;  // triangles visited since the last interruption check
  const auto visit = [&] {
    if (++work >= every) check_interrupt("shadowing set-up"), work = 0;
  };
  const auto plane_of = [&](std::int32_t first, std::int32_t count) {
    const auto t0 = static_cast<std::size_t>(order_[static_cast<std::size_t>(first)]);
    Plane p;
    p.normal = (mesh.vertex(t0, 1) - mesh.vertex(t0, 0)).cross(mesh.vertex(t0, 2) - mesh.vertex(t0, 0)).normalized();
    p.offset = p.normal.dot(mesh.vertex(t0, 0));
    double thickness = 0;
    for (std::int32_t k = first; k < first + count && thickness <= coplanar; ++k) {
      visit();
      const auto t = static_cast<std::size_t>(order_[static_cast<std::size_t>(k)]);
      for (int c = 0; c < 3; ++c) thickness = std::max(thickness, std::abs(p.normal.dot(mesh.vertex(t, c)) - p.offset));
    }
    if (thickness > coplanar) return std::int32_t{-1};
    p.half_thickness = thickness + margin;
    planes_.push_back(p);
    return static_cast<std::int32_t>(planes_.size() - 1);
  };
  plane_of_.reserve(nodes_.capacity());
  plane_of_.push_back(-1);
  std::vector<Task> stack{{0, 0, n, 0, false, -1}};
  while (!stack.empty()) {
    Task task = stack.back();
    stack.pop_back();
    if (!task.grouped && task.count <= group_size) {
      groups_.push_back({task.first, task.count, 0, 0, false, Eigen::Vector3d::Zero()});
      task.grouped = true;
    }
    Aabb bounds, centres;
    for (std::int32_t k = task.first; k < task.first + task.count; ++k) {
      visit();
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
    task.plane = plane_of_[static_cast<std::size_t>(task.node)] = task.plane >= 0 ? task.plane : plane_of(task.first, task.count);
    // A leaf of more than group_size triangles (at max_depth, or of coincident centroids) is
    // split into several beams.
    const auto leaf = [&] {
      for (std::int32_t k = 0; !task.grouped && k < task.count; k += group_size) {
        groups_.push_back({task.first + k, std::min(group_size, task.count - k), 0, 0, false, Eigen::Vector3d::Zero()});
      }
    };
    if (task.count <= leaf_size || task.depth >= max_depth) {
      leaf();
      continue;
    }
    // Binned SAH over the longest axis of the centroids' bounds.
    int axis = 0;
    const Eigen::Vector3d span = centres.hi - centres.lo;
    if (span.y() > span[axis]) axis = 1;
    if (span.z() > span[axis]) axis = 2;
    if (!(span[axis] > 0)) {  // all centroids coincide: keep as a leaf
      leaf();
      continue;
    }
    std::array<Aabb, bins> bin_box;
    std::array<std::int32_t, bins> bin_count{};
    const double scale = bins / span[axis];
    const auto bin_of = [&](std::size_t t) {
      return std::min(bins - 1, static_cast<int>((centre[t][axis] - centres.lo[axis]) * scale));
    };
    for (std::int32_t k = task.first; k < task.first + task.count; ++k) {
      visit();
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
    if (split < 0) {
      leaf();
      continue;
    }
    // std::partition's two-ended scan (the order libstdc++ gives), written out so that the
    // root's pass over millions of triangles checks for an interruption too.
    const auto in_left = [&](std::int32_t t) { return bin_of(static_cast<std::size_t>(t)) <= split; };
    std::int32_t* first = order_.data() + task.first;
    std::int32_t* last = first + task.count;
    for (;;) {
      while (first != last && in_left(*first)) ++first, visit();
      if (first == last) break;
      --last;
      while (first != last && !in_left(*last)) --last, visit();
      if (first == last) break;
      std::iter_swap(first, last);
      ++first, visit();
    }
    const auto left_count = static_cast<std::int32_t>(first - (order_.data() + task.first));
    const auto left = static_cast<std::int32_t>(nodes_.size());
    nodes_[static_cast<std::size_t>(task.node)].first = left;
    nodes_[static_cast<std::size_t>(task.node)].count = 0;
    nodes_.push_back({});
    nodes_.push_back({});
    plane_of_.push_back(-1);
    plane_of_.push_back(-1);
    stack.push_back({left + 1, task.first + left_count, task.count - left_count, task.depth + 1, task.grouped, task.plane});
    stack.push_back({left, task.first, left_count, task.depth + 1, task.grouped, task.plane});
  }
  triangles_.resize(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    if (k % every == 0) check_interrupt("shadowing set-up");
    const auto t = static_cast<std::size_t>(order_[k]);
    Triangle& tri = triangles_[k];
    tri.v0 = mesh.vertex(t, 0);
    tri.e1 = mesh.vertex(t, 1) - tri.v0;
    tri.e2 = mesh.vertex(t, 2) - tri.v0;
    tri.normal = tri.e1.cross(tri.e2);
  }
  // The ray starts off the face by 4e-6 of the mesh's extent, four times the boxes' padding:
  // outside the boxes that hold only its own face's triangles, so the traversal skips them, and
  // clear of the edge of a neighbouring face that a grazing ray runs into (a box's front edge at
  // alpha -> 0).
  const double offset = 4e-6 * extent_;
  const Panels panels = mesh.panels();
  unit_normal_.resize(3, n);
  origin_.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k % every == 0) check_interrupt("shadowing set-up");
    const auto c = static_cast<Eigen::Index>(order_[static_cast<std::size_t>(k)]);
    unit_normal_.col(k) = panels.normal.col(c);
    origin_.col(k) = panels.centroid.col(c) + offset * panels.normal.col(c);
  }
  origin_float_ = origin_.cast<float>();
  for (Group& g : groups_) {
    visit();
    g.normal = unit_normal_.col(g.first);
    g.sided = true;
    for (std::int32_t k = g.first; k < g.first + g.count && g.sided; ++k) {
      const Eigen::Vector3d nk = unit_normal_.col(k);
      g.sided = (nk - (nk.dot(g.normal) >= 0 ? 1.0 : -1.0) * g.normal).cwiseAbs().maxCoeff() <= 5e-13;
    }
    if (!g.sided) continue;
    g.begin = static_cast<std::int32_t>(members_.size());
    for (int side : {1, -1}) {
      for (std::int32_t k = g.first; k < g.first + g.count; ++k) {
        if ((unit_normal_.col(k).dot(g.normal) >= 0) == (side > 0)) members_.push_back(k);
      }
      if (side > 0) g.plus = static_cast<std::int32_t>(members_.size()) - g.begin;
    }
  }
}

bool Bvh::hits(std::size_t i, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min) const {
  // The plane first: most triangles a ray leaving a surface meets in a leaf lie behind its
  // origin (its own face's neighbours), and two dot products reject them.
  const Triangle& tri = triangles_[i];
  const double facing = tri.normal.dot(direction);
  if (facing == 0 || tri.normal.dot(tri.v0 - origin) / facing <= t_min) return false;
  // Moller-Trumbore in double.
  const Eigen::Vector3d p = direction.cross(tri.e2);
  const double det = tri.e1.dot(p);
  if (det == 0) return false;  // the ray runs in the triangle's plane
  const double inv_det = 1 / det;
  const Eigen::Vector3d s = origin - tri.v0;
  const double u = s.dot(p) * inv_det;
  if (u < 0 || u > 1) return false;
  const Eigen::Vector3d q = s.cross(tri.e1);
  const double v = direction.dot(q) * inv_det;
  if (v < 0 || u + v > 1) return false;
  return tri.e2.dot(q) * inv_det > t_min;
}

bool Bvh::occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min, int skip) const {
  const Slopes slopes(direction);
  float o[3];
  for (int a = 0; a < 3; ++a) o[a] = static_cast<float>(origin[a]);
  std::int32_t stack[2 * max_depth + 4];
  int top = 0;
  stack[top++] = 0;
  float t_enter = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!reaches(node, o, o, slopes, t_enter)) continue;
    if (node.count == 0) {
      stack[top++] = node.first + 1;
      stack[top++] = node.first;
      continue;
    }
    for (std::int32_t k = node.first; k < node.first + node.count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (order_[i] != skip && hits(i, origin, direction, t_min)) return true;
    }
  }
  return false;
}

std::vector<std::uint8_t> Bvh::shadow_mask(const Eigen::Vector3d& direction) const {
  std::vector<std::uint8_t> mask(order_.size(), 0);
  const double t_min = 0;  // hits before the origin's offset off the face (Bvh::Bvh) are not counted
  // Grazed to within 1e-12 rad is not facing: such a face is treated like a back face, the
  // same on both sides of a = 0, so that sin(pi) = 1.2e-16 in doubles does not shadow one of
  // a symmetric body's grazed faces and not its mirror image.
  const double direction_norm = direction.norm(), facing_min = 1e-12 * direction_norm;
  const Slopes slopes(direction);
  // One beam's rays still unresolved: origin (double and float), triangle (build order).
  std::array<Eigen::Vector3d, group_size> origin;
  std::array<std::array<float, 3>, group_size> o;
  std::array<std::int32_t, group_size> ray_triangle;
  std::int32_t stack[2 * max_depth + 4];
  // Whether the current beam's rays are clear of plane p (many nodes share a plane): known when
  // plane_beam[p] is the beam's index. A beam that drops its occluded rays can only become clear
  // of more planes, so a remembered "not clear" errs on the safe side.
  std::vector<std::int32_t> plane_beam(planes_.size(), -1);
  std::vector<std::uint8_t> plane_clear(planes_.size(), 0);
  for (std::size_t beam = 0; beam < groups_.size(); ++beam) {
    // 2048 beams (up to 65536 rays) between interruption checks: a mask of millions of panels
    // takes seconds.
    if (beam % 2048 == 0) check_interrupt("shadowing");
    const auto& group = groups_[beam];
    int live = 0;
    float lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::numeric_limits<float>::infinity();
      hi[a] = -std::numeric_limits<float>::infinity();
    }
    const auto add = [&](std::int32_t k) {
      const auto c = static_cast<Eigen::Index>(k);
      const auto r = static_cast<std::size_t>(live++);
      origin[r] = origin_.col(c);
      ray_triangle[r] = k;
      for (int a = 0; a < 3; ++a) {
        o[r][a] = origin_float_(a, c);
        lo[a] = std::min(lo[a], o[r][a]);
        hi[a] = std::max(hi[a], o[r][a]);
      }
    };
    // A sided beam whose normal is more than 2e-12 rad from grazing: each member's n . direction
    // is that of +-normal to within 1e-12 |direction| (and the rounding of a dot product, 1e-15),
    // so its side alone tells whether it faces the flow, without reading its normal.
    const double facing = group.sided ? group.normal.dot(direction) : 0;
    if (group.sided && std::abs(facing) > facing_min + 2e-12 * direction_norm) {
      const std::int32_t from = group.begin + (facing > 0 ? 0 : group.plus);
      const std::int32_t to = facing > 0 ? group.begin + group.plus : group.begin + group.count;
      for (std::int32_t m = from; m < to; ++m) add(members_[static_cast<std::size_t>(m)]);
    } else {
      for (std::int32_t k = group.first; k < group.first + group.count; ++k) {
        if (unit_normal_.col(static_cast<Eigen::Index>(k)).dot(direction) > facing_min) add(k);
      }
    }
    if (live == 0) continue;
    int top = 0;
    float t_near = 0, t_far = 0;
    // Whether the beam may meet node i's triangles.
    const auto open = [&](std::int32_t i, float& t) {
      const auto u = static_cast<std::size_t>(i);
      if (!reaches(nodes_[u], lo, hi, slopes, t)) return false;
      if (plane_of_[u] < 0) return true;
      const auto p = static_cast<std::size_t>(plane_of_[u]);
      if (plane_beam[p] != static_cast<std::int32_t>(beam)) {
        plane_beam[p] = static_cast<std::int32_t>(beam);
        plane_clear[p] = clear_of(planes_[p], origin.data(), live, direction);
      }
      return !plane_clear[p];
    };
    if (open(0, t_near)) stack[top++] = 0;
    while (top > 0 && live > 0) {
      const auto at = static_cast<std::size_t>(stack[--top]);
      const Node& node = nodes_[at];
      if (node.count == 0) {
        // Both children tested here; the nearer one is visited first (an occluder is found sooner).
        const std::int32_t left = node.first, right = node.first + 1;
        const bool l = open(left, t_near);
        const bool rr = open(right, t_far);
        if (l && rr) {
          stack[top++] = t_near <= t_far ? right : left;
          stack[top++] = t_near <= t_far ? left : right;
        } else if (l) {
          stack[top++] = left;
        } else if (rr) {
          stack[top++] = right;
        }
        continue;
      }
      for (int r = 0; r < live; ++r) {
        const auto ri = static_cast<std::size_t>(r);
        if (!reaches(node, o[ri].data(), o[ri].data(), slopes, t_near)) continue;
        if (plane_of_[at] >= 0 && clear_of(planes_[static_cast<std::size_t>(plane_of_[at])], &origin[ri], 1, direction)) {
          continue;
        }
        for (std::int32_t k = node.first; k < node.first + node.count; ++k) {
          if (k == ray_triangle[ri] || !hits(static_cast<std::size_t>(k), origin[ri], direction, t_min)) continue;
          // Occluded: recorded, and its slot taken by the last unresolved ray.
          mask[static_cast<std::size_t>(order_[static_cast<std::size_t>(ray_triangle[ri])])] = 1;
          const auto last = static_cast<std::size_t>(--live);
          origin[ri] = origin[last];
          o[ri] = o[last];
          ray_triangle[ri] = ray_triangle[last];
          --r;
          break;
        }
      }
    }
  }
  return mask;
}

std::vector<std::uint8_t> shadow_mask(const Bvh& bvh, const Eigen::Vector3d& direction) {
  return bvh.shadow_mask(direction);
}

}  // namespace dipte::aero
