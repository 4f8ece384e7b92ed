#pragma once
/// A triangle mesh in body axes (docs/aero.md): x along the flow at alpha = 0, y the pitch
/// axis, z completing the triad; lengths in m. Triangles are wound counter-clockwise seen
/// from outside (right-hand rule), so each one's normal points out of the body. A thin plate
/// is two triangles per facet, one for each side. Every mesh that reaches the aerodynamics
/// has been validated: finite vertices, indices in range, no degenerate triangles.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace dipte::aero {

/// Per-triangle geometry: what the panel method needs.
struct Panels {
  Eigen::Matrix3Xd centroid;  ///< [m], one column per triangle
  Eigen::Matrix3Xd normal;    ///< outward unit normals [-]
  Eigen::VectorXd area;       ///< [m^2]
  /// Corner k's offset from the centroid, rows 3k..3k+2 [m]: the three points centroid +
  /// offset / 2 with weights area / 3 integrate any quadratic over the triangle exactly.
  Eigen::Matrix<double, 9, Eigen::Dynamic> corner_offset;
  std::size_t size() const { return static_cast<std::size_t>(area.size()); }
};

class TriangleMesh {
 public:
  TriangleMesh() = default;
  /// Throws InputError (naming `source`) for a non-finite vertex, an index out of range or a
  /// triangle of area <= 1e-12 times the square of the mesh's extent (degenerate).
  TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles,
               std::string source = "mesh");

  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  std::size_t size() const { return triangles_.size(); }  ///< number of triangles
  const std::string& source() const { return source_; }
  Eigen::Vector3d vertex(std::size_t triangle, int corner) const {
    return vertices_[static_cast<std::size_t>(triangles_[triangle][static_cast<std::size_t>(corner)])];
  }
  /// Area, outward normal and centroid of every triangle.
  Panels panels() const;
  /// Total surface area [m^2].
  double area() const;
  /// Axis-aligned bounds [m]: (min, max).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
  /// The volume enclosed [m^3] by the divergence theorem: > 0 for a closed mesh wound outward.
  double enclosed_volume() const;

  /// This mesh followed by `other` (indices shifted); the source names both.
  TriangleMesh merged(const TriangleMesh& other) const;
  /// The mesh with every vertex mapped to rotation * v + translation [m].
  TriangleMesh transformed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) const;

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::string source_ = "mesh";
};

/// Most bytes a mesh file may have (1 GiB: 20 million binary STL triangles).
constexpr std::size_t max_mesh_file_bytes = std::size_t(1) << 30;
/// Most triangles a mesh may have.
constexpr std::size_t max_mesh_triangles = 20'000'000;

/// Wavefront OBJ text: `v x y z [w]` and `f i j k ...` lines (1-based or negative indices,
/// `i/t/n` forms; a polygon is fanned into triangles from its first vertex). Texture, normal,
/// group, object, smoothing, material and line statements are ignored; anything else is an
/// error naming the line. `scale` converts file units to m (0.001 for mm). `source` names the
/// text in messages.
TriangleMesh parse_obj(const std::string& text, double scale = 1, const std::string& source = "OBJ text");
/// STL, ASCII or binary (binary when the size is 84 + 50 n for the n triangles its header
/// declares; ASCII when it starts with "solid" and is not that size). Stored normals are not
/// used: the winding gives the normal (the STL rule, counter-clockwise seen from outside).
TriangleMesh parse_stl(const std::string& bytes, double scale = 1, const std::string& source = "STL data");
/// A mesh file by extension: .obj, or .stl (case-insensitive). Throws InputError otherwise.
TriangleMesh read_mesh(const std::string& path, double scale = 1);

}  // namespace dipte::aero
