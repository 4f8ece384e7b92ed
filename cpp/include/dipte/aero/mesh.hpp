#pragma once
/// A triangle mesh in body axes (docs/aero.md): x along the flow at alpha = 0, y the pitch
/// axis, z completing the triad; lengths in m. Triangles are wound counter-clockwise seen
/// from outside (right-hand rule), so each one's normal points out of the body. A thin plate
/// is two triangles per facet, one for each side. Every mesh that reaches the aerodynamics
/// has been validated: finite vertices, indices in range, no degenerate triangles.
#include <array>
#include <cstddef>
#include <memory>
#include <mutex>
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

/// What the closedness check found (docs/aero.md, "Geometry"). Vertices are matched by
/// position (exactly: a binary STL repeats each shared corner, a mesh built from parts has its
/// own vertices per face), edges are unordered pairs of positions. A closed surface wound
/// consistently traverses every edge as often in one direction as in the other (twice in all on
/// a manifold, four times where a two-sided plate meets another part).
struct MeshTopology {
  std::size_t open_edges = 0;         ///< edges of one triangle only (the rim of a hole)
  std::size_t misoriented_edges = 0;  ///< edges of several triangles, not as often one way as the other
  std::string open_example;           ///< "(x, y, z)-(x, y, z) m, of triangle k" ("" without one)
  std::string misoriented_example;
  /// Two triangles on the same three positions wound the same way, "triangles i and j at ..."
  /// ("" without); a pair wound oppositely is the two sides of a thin plate, not a duplicate.
  std::string duplicate;
  bool closed() const { return open_edges == 0 && misoriented_edges == 0; }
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
  /// Open, inconsistently oriented and duplicated triangles: computed once per mesh (copies
  /// share it), in time and memory linear in the triangles; interruptible.
  const MeshTopology& topology() const;

  /// This mesh followed by `other` (indices shifted); the source names both.
  TriangleMesh merged(const TriangleMesh& other) const;
  /// The mesh with every vertex mapped to rotation * v + translation [m].
  TriangleMesh transformed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) const;

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::string source_ = "mesh";
  struct TopologyCache {
    std::once_flag once;
    MeshTopology value;
  };
  std::shared_ptr<TopologyCache> topology_;
};

/// The parts as one mesh (indices shifted, in order), validated once; `source` names it.
TriangleMesh merge(const std::vector<TriangleMesh>& parts, const std::string& source);

/// Throws InputError unless the mesh is closed and consistently wound (MeshTopology::closed),
/// naming the counts and an example of each: mass properties by the divergence theorem and the
/// shadowing of a body's inside need it. `open_mesh = true` (AeroOptions) is the way to say a
/// surface is open on purpose.
void require_closed(const TriangleMesh& mesh);
/// Throws InputError naming two triangles on the same positions wound the same way (they would
/// count the same face twice: C_D and C_mq doubled there).
void require_no_duplicate_triangles(const TriangleMesh& mesh);
/// Throws InputError unless `point` [m] lies in the mesh's bounding box (to 1e-9 of its
/// diagonal), naming `what` (where the point came from), the point and the box.
void require_center_of_mass_inside(const TriangleMesh& mesh, const Eigen::Vector3d& point, const std::string& what);

/// Most triangles a mesh may have, read from a file or built from parts.
constexpr std::size_t max_mesh_triangles = 20'000'000;
/// Most bytes a mesh file may have: a binary STL of max_mesh_triangles triangles (50 bytes
/// each, the most compact form dipte reads one in), about 954 MiB.
constexpr std::size_t max_mesh_file_bytes = 84 + 50 * max_mesh_triangles;
/// Memory [bytes] a mesh costs per triangle, read or built and evaluated (`dipte aero`: the mesh,
/// its panels, the shadowing hierarchy, the aerodynamic sums and the closedness check): the peak
/// of `dipte aero` on a 4.49 million triangle box was 566 bytes a triangle (docs/aero.md).
constexpr std::size_t mesh_bytes_per_triangle = 600;
/// Throws InputError when `triangles` is above max_mesh_triangles, naming `what`, the count and
/// the memory it would take (mesh_bytes_per_triangle).
void require_mesh_size(std::size_t triangles, const std::string& what);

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
/// A mesh file by extension: .obj, or .stl (case-insensitive). Throws InputError otherwise, and
/// for anything but a regular file (a device, a FIFO) or one over max_mesh_file_bytes, before
/// reading it.
TriangleMesh read_mesh(const std::string& path, double scale = 1);

}  // namespace dipte::aero
