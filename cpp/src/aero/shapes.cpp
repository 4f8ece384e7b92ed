#include "dipte/aero/shapes.hpp"

#include <cmath>

#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/orbit.hpp"

namespace dipte::aero {
namespace {

void require_divisions(int n, const char* what) {
  // 1000 x 1000 squares on each of a box's six faces is 12 million triangles (about 0.5 GB),
  // within the mesh limit; more would be allocated before the limit could refuse it.
  if (n < 1 || n > 1000) throw InputError(std::string(what) + " must be in 1..1000, got " + std::to_string(n));
}

void require_finite_vector(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) {
    throw InputError(std::string(what) + " must be finite, got (" + format_value(v.x()) + ", " +
                     format_value(v.y()) + ", " + format_value(v.z()) + ")");
  }
}

// A grid of na x nb quads over center + a edge_a + b edge_b, wound so that the normal is
// +-(edge_a x edge_b) (sign = +1 or -1), appended to vertices and triangles.
void add_grid(const Eigen::Vector3d& center, const Eigen::Vector3d& edge_a, const Eigen::Vector3d& edge_b, int na,
              int nb, int sign, std::vector<Eigen::Vector3d>& vertices, std::vector<std::array<int, 3>>& triangles) {
  const int base = static_cast<int>(vertices.size());
  for (int j = 0; j <= nb; ++j) {
    for (int i = 0; i <= na; ++i) {
      vertices.push_back(center + (double(i) / na - 0.5) * edge_a + (double(j) / nb - 0.5) * edge_b);
    }
  }
  const auto id = [&](int i, int j) { return base + j * (na + 1) + i; };
  for (int j = 0; j < nb; ++j) {
    check_interrupt("mesh building");  // at most 1000 squares a row
    for (int i = 0; i < na; ++i) {
      const int p00 = id(i, j), p10 = id(i + 1, j), p11 = id(i + 1, j + 1), p01 = id(i, j + 1);
      if (sign > 0) {
        triangles.push_back({p00, p10, p11});
        triangles.push_back({p00, p11, p01});
      } else {
        triangles.push_back({p00, p11, p10});
        triangles.push_back({p00, p01, p11});
      }
    }
  }
}

}  // namespace

std::size_t triangle_count(const Box& box) {
  require_finite_vector(box.center, "box center [m]");
  require_finite_vector(box.size, "box size [m]");
  for (int k = 0; k < 3; ++k) require_positive(box.size[k], "box size [m]");
  require_divisions(box.divisions, "box divisions");
  const auto n = static_cast<std::size_t>(box.divisions);
  return 12 * n * n;
}

std::size_t triangle_count(const Plate& plate) {
  require_finite_vector(plate.center, "plate center [m]");
  require_finite_vector(plate.edge_a, "plate edge_a [m]");
  require_finite_vector(plate.edge_b, "plate edge_b [m]");
  require_divisions(plate.divisions_a, "plate divisions_a");
  require_divisions(plate.divisions_b, "plate divisions_b");
  const double area = plate.edge_a.cross(plate.edge_b).norm();
  // Relative to the edge lengths: edges closer to parallel than this give no usable normal.
  if (!(area > 1e-9 * plate.edge_a.norm() * plate.edge_b.norm()) || !(area > 0)) {
    throw InputError("plate edges must be nonzero and not parallel, got |edge_a x edge_b| = " + format_value(area) +
                     " m^2");
  }
  return 4 * static_cast<std::size_t>(plate.divisions_a) * static_cast<std::size_t>(plate.divisions_b);
}

TriangleMesh box_mesh(const Box& box) {
  triangle_count(box);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  const int n = box.divisions;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // e_a x e_b = e_axis
    const Eigen::Vector3d edge_a = box.size[a] * Eigen::Vector3d::Unit(a);
    const Eigen::Vector3d edge_b = box.size[b] * Eigen::Vector3d::Unit(b);
    for (int side : {+1, -1}) {
      const Eigen::Vector3d c = box.center + side * 0.5 * box.size[axis] * Eigen::Vector3d::Unit(axis);
      add_grid(c, edge_a, edge_b, n, n, side, vertices, triangles);
    }
  }
  return TriangleMesh(std::move(vertices), std::move(triangles), "box");
}

TriangleMesh plate_mesh(const Plate& plate) {
  triangle_count(plate);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  add_grid(plate.center, plate.edge_a, plate.edge_b, plate.divisions_a, plate.divisions_b, +1, vertices, triangles);
  add_grid(plate.center, plate.edge_a, plate.edge_b, plate.divisions_a, plate.divisions_b, -1, vertices, triangles);
  return TriangleMesh(std::move(vertices), std::move(triangles), "plate");
}

std::vector<Plate> rear_panel_plates(const Box& body, const RearPanels& panels) {
  if (panels.count != 0 && panels.count != 2 && panels.count != 4) {
    throw InputError("rear panel count must be 0, 2 or 4, got " + std::to_string(panels.count));
  }
  require_positive(panels.panel_length, "rear panel length [m]");
  require_positive(panels.panel_width, "rear panel width [m]");
  require_finite(panels.hinge_angle, "rear panel hinge angle [rad]");
  if (panels.hinge_angle < 0 || panels.hinge_angle > pi) {
    throw InputError("rear panel hinge angle must be in [0, pi] rad (0 trails aft, pi/2 stands across the flow), got " +
                     format_value(panels.hinge_angle));
  }
  require_divisions(panels.divisions, "rear panel divisions");
  std::vector<Plate> plates;
  // Face normals in panel order: +z, +y, -z, -y (two panels: +z, -z).
  const Eigen::Vector3d outward4[4] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(),
                                       -Eigen::Vector3d::UnitY()};
  const double rear = body.center.x() - 0.5 * body.size.x();
  for (int k = 0; k < panels.count; ++k) {
    const Eigen::Vector3d out = panels.count == 2 ? outward4[2 * k] : outward4[k];
    const int axis = std::abs(out.y()) > 0.5 ? 1 : 2;
    const double half_depth = 0.5 * body.size[axis];
    const Eigen::Vector3d hinge = Eigen::Vector3d(rear, body.center.y(), body.center.z()) + half_depth * out;
    // Along the panel from its hinge: aft (-x) turned outward by the hinge angle.
    const Eigen::Vector3d along = -std::cos(panels.hinge_angle) * Eigen::Vector3d::UnitX() + std::sin(panels.hinge_angle) * out;
    const Eigen::Vector3d across = out.cross(Eigen::Vector3d::UnitX());  // along the hinge line
    Plate p;
    p.center = hinge + 0.5 * panels.panel_length * along;
    p.edge_a = panels.panel_length * along;
    p.edge_b = panels.panel_width * across;
    p.divisions_a = panels.divisions;
    p.divisions_b = panels.divisions;
    plates.push_back(p);
  }
  return plates;
}

}  // namespace dipte::aero
