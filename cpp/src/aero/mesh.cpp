#include "dipte/aero/mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "detail/text_file.hpp"
#include "dipte/errors.hpp"

namespace dipte::aero {
namespace {

std::string vector_text(const Eigen::Vector3d& v) {
  return "(" + format_value(v.x()) + ", " + format_value(v.y()) + ", " + format_value(v.z()) + ")";
}

void require_scale(double scale, const std::string& source) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw InputError(source + ": scale (m per file unit) must be finite and > 0, got " + format_value(scale));
  }
}

bool parse_double(const std::string& cell, double& value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size();
}

bool parse_int(const std::string& cell, long& value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtol(cell.c_str(), &end, 10);
  return errno == 0 && end == cell.c_str() + cell.size();
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The three coordinates after the keyword in w[0], finite.
Eigen::Vector3d parse_vertex(const std::vector<std::string>& w, const std::string& where) {
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) {
    if (!parse_double(w[static_cast<std::size_t>(k) + 1], p[k])) {
      throw InputError(where + ": vertex coordinate '" + printable(w[static_cast<std::size_t>(k) + 1]) +
                       "' is not a number");
    }
  }
  if (!p.allFinite()) throw InputError(where + ": vertex " + vector_text(p) + " is not finite");
  return p;
}

std::string strip_bom(const std::string& text) {
  return text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text;
}

void check_triangle_count(std::size_t n, const std::string& source) {
  if (n > max_mesh_triangles) {
    throw InputError(source + ": more than " + std::to_string(max_mesh_triangles) +
                     " triangles (the most dipte reads)");
  }
}

}  // namespace

TriangleMesh::TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles,
                           std::string source)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)), source_(std::move(source)) {
  if (triangles_.empty()) throw InputError(source_ + ": no triangles (expected a surface mesh)");
  check_triangle_count(triangles_.size(), source_);
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    if (!vertices_[i].allFinite()) {
      throw InputError(source_ + ": vertex " + std::to_string(i + 1) + " " + vector_text(vertices_[i]) +
                       " is not finite");
    }
  }
  const auto n_vertices = static_cast<long>(vertices_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    for (int k : triangles_[t]) {
      if (k < 0 || k >= n_vertices) {
        throw InputError(source_ + ": triangle " + std::to_string(t + 1) + " refers to vertex " +
                         std::to_string(k + 1) + ", expected 1.." + std::to_string(n_vertices));
      }
    }
  }
  const auto [lo, hi] = bounds();
  const double extent = (hi - lo).norm();
  // Relative to the extent squared: a triangle this thin has no reliable normal in doubles.
  const double min_area = 1e-12 * extent * extent;
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const double a = 0.5 * (vertex(t, 1) - vertex(t, 0)).cross(vertex(t, 2) - vertex(t, 0)).norm();
    if (!(a > min_area)) {
      throw InputError(source_ + ": triangle " + std::to_string(t + 1) + " (vertices " +
                       std::to_string(triangles_[t][0] + 1) + ", " + std::to_string(triangles_[t][1] + 1) + ", " +
                       std::to_string(triangles_[t][2] + 1) + ") is degenerate: area " + format_value(a) +
                       " m^2, expected > " + format_value(min_area) + " (1e-12 of the mesh extent squared)");
    }
  }
}

Panels TriangleMesh::panels() const {
  Panels p;
  const auto n = static_cast<Eigen::Index>(triangles_.size());
  p.centroid.resize(3, n);
  p.normal.resize(3, n);
  p.area.resize(n);
  p.corner_offset.resize(9, n);
  for (Eigen::Index t = 0; t < n; ++t) {
    const auto i = static_cast<std::size_t>(t);
    const Eigen::Vector3d a = vertex(i, 0), b = vertex(i, 1), c = vertex(i, 2);
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double norm = cross.norm();
    p.area(t) = 0.5 * norm;
    p.normal.col(t) = cross / norm;
    p.centroid.col(t) = (a + b + c) / 3;
    p.corner_offset.col(t) << a - p.centroid.col(t), b - p.centroid.col(t), c - p.centroid.col(t);
  }
  return p;
}

double TriangleMesh::area() const {
  double total = 0;
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    total += 0.5 * (vertex(t, 1) - vertex(t, 0)).cross(vertex(t, 2) - vertex(t, 0)).norm();
  }
  return total;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> TriangleMesh::bounds() const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& tri : triangles_) {
    for (int k : tri) {
      lo = lo.cwiseMin(vertices_[static_cast<std::size_t>(k)]);
      hi = hi.cwiseMax(vertices_[static_cast<std::size_t>(k)]);
    }
  }
  return {lo, hi};
}

double TriangleMesh::enclosed_volume() const {
  double six_v = 0;
  for (std::size_t t = 0; t < triangles_.size(); ++t) six_v += vertex(t, 0).dot(vertex(t, 1).cross(vertex(t, 2)));
  return six_v / 6;
}

TriangleMesh TriangleMesh::merged(const TriangleMesh& other) const {
  std::vector<Eigen::Vector3d> v = vertices_;
  v.insert(v.end(), other.vertices_.begin(), other.vertices_.end());
  std::vector<std::array<int, 3>> t = triangles_;
  const int shift = static_cast<int>(vertices_.size());
  for (auto tri : other.triangles_) t.push_back({tri[0] + shift, tri[1] + shift, tri[2] + shift});
  return TriangleMesh(std::move(v), std::move(t), source_ + " + " + other.source_);
}

TriangleMesh TriangleMesh::transformed(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) const {
  std::vector<Eigen::Vector3d> v;
  v.reserve(vertices_.size());
  for (const auto& x : vertices_) v.push_back(rotation * x + translation);
  return TriangleMesh(std::move(v), triangles_, source_);
}

TriangleMesh parse_obj(const std::string& text, double scale, const std::string& source) {
  require_scale(scale, source);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::istringstream in(strip_bom(text));
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    const std::string where = source + ", line " + std::to_string(line_no);
    const std::string& key = w[0];
    if (key == "v") {
      if (w.size() != 4 && w.size() != 5) {
        throw InputError(where + ": expected 'v x y z' (3 coordinates), got " + std::to_string(w.size() - 1) +
                         " values: '" + printable(line) + "'");
      }
      vertices.push_back(scale * parse_vertex(w, where));
    } else if (key == "f") {
      if (w.size() < 4) {
        throw InputError(where + ": a face needs at least 3 vertices, got " + std::to_string(w.size() - 1) + ": '" +
                         printable(line) + "'");
      }
      std::vector<int> ids;
      for (std::size_t k = 1; k < w.size(); ++k) {
        const std::string head = w[k].substr(0, w[k].find('/'));
        long index = 0;
        if (!parse_int(head, index) || index == 0) {
          throw InputError(where + ": face vertex '" + printable(w[k]) +
                           "' is not a vertex index (expected a nonzero integer, optionally i/t/n)");
        }
        // OBJ indices are 1-based; negative ones count back from the last vertex so far.
        const long n = static_cast<long>(vertices.size());
        const long zero_based = index > 0 ? index - 1 : n + index;
        if (zero_based < 0 || zero_based >= n) {
          throw InputError(where + ": face refers to vertex " + std::to_string(index) + ", but " +
                           std::to_string(n) + " vertices are defined before it");
        }
        ids.push_back(static_cast<int>(zero_based));
      }
      for (std::size_t k = 1; k + 1 < ids.size(); ++k) triangles.push_back({ids[0], ids[k], ids[k + 1]});
      check_triangle_count(triangles.size(), source);
    } else if (key == "vt" || key == "vn" || key == "vp" || key == "g" || key == "o" || key == "s" ||
               key == "usemtl" || key == "mtllib" || key == "l" || key == "p") {
      continue;
    } else {
      throw InputError(where + ": unknown OBJ statement '" + printable(key) +
                       "' (expected v, f, or one of vt vn vp g o s usemtl mtllib l p, which are ignored)");
    }
  }
  if (triangles.empty()) {
    throw InputError(source + ": no faces in " + std::to_string(line_no) +
                     " lines (expected 'v x y z' and 'f i j k' lines)");
  }
  return TriangleMesh(std::move(vertices), std::move(triangles), source);
}

namespace {

TriangleMesh parse_stl_binary(const std::string& bytes, double scale, const std::string& source) {
  if (bytes.size() < 84) {
    throw InputError(source + ": binary STL of " + std::to_string(bytes.size()) +
                     " bytes is shorter than its 84-byte header");
  }
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);  // little-endian on every platform dipte builds for
  const std::size_t expected = 84 + 50 * static_cast<std::size_t>(count);
  if (bytes.size() != expected) {
    throw InputError(source + ": binary STL declares " + std::to_string(count) + " triangles, i.e. " +
                     std::to_string(expected) + " bytes, but has " + std::to_string(bytes.size()) +
                     (bytes.size() < expected ? " (truncated)" : ""));
  }
  if (count == 0) throw InputError(source + ": binary STL declares 0 triangles");
  check_triangle_count(count, source);
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(3 * static_cast<std::size_t>(count));
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(count);
  for (std::size_t t = 0; t < count; ++t) {
    const char* record = bytes.data() + 84 + 50 * t;
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, record + 12 + 12 * k, 12);
      const Eigen::Vector3d p(xyz[0], xyz[1], xyz[2]);
      if (!p.allFinite()) {
        throw InputError(source + ": triangle " + std::to_string(t + 1) + ", vertex " + std::to_string(k + 1) + " " +
                         vector_text(p) + " is not finite");
      }
      vertices.push_back(scale * p);
    }
    const int base = static_cast<int>(3 * t);
    triangles.push_back({base, base + 1, base + 2});
  }
  return TriangleMesh(std::move(vertices), std::move(triangles), source);
}

TriangleMesh parse_stl_ascii(const std::string& text, double scale, const std::string& source) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::istringstream in(text);
  int line_no = 0, in_loop = 0, loop_line = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const std::vector<std::string> w = words(line);
    if (w.empty()) continue;
    const std::string where = source + ", line " + std::to_string(line_no);
    std::string key = w[0];
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
    if (key == "vertex") {
      if (w.size() != 4) {
        throw InputError(where + ": expected 'vertex x y z', got '" + printable(line) + "'");
      }
      if (in_loop == 0) throw InputError(where + ": 'vertex' outside an 'outer loop'");
      vertices.push_back(scale * parse_vertex(w, where));
      ++in_loop;
    } else if (key == "outer") {
      in_loop = 1;
      loop_line = line_no;
    } else if (key == "endloop") {
      if (in_loop != 4) {
        throw InputError(source + ", line " + std::to_string(loop_line) + ": a facet needs 3 vertices, got " +
                         std::to_string(std::max(in_loop - 1, 0)));
      }
      const int base = static_cast<int>(vertices.size()) - 3;
      triangles.push_back({base, base + 1, base + 2});
      check_triangle_count(triangles.size(), source);
      in_loop = 0;
    } else if (key == "solid" || key == "facet" || key == "endfacet" || key == "endsolid") {
      continue;
    } else {
      throw InputError(where + ": unknown ASCII STL keyword '" + printable(w[0]) +
                       "' (expected solid, facet, outer loop, vertex, endloop, endfacet, endsolid)");
    }
  }
  if (in_loop != 0) {
    throw InputError(source + ", line " + std::to_string(loop_line) + ": 'outer loop' without 'endloop' (truncated?)");
  }
  if (triangles.empty()) throw InputError(source + ": ASCII STL without facets");
  return TriangleMesh(std::move(vertices), std::move(triangles), source);
}

}  // namespace

TriangleMesh parse_stl(const std::string& bytes, double scale, const std::string& source) {
  require_scale(scale, source);
  if (bytes.empty()) throw InputError(source + ": empty STL (expected an ASCII or binary STL mesh)");
  bool binary_size = false;
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    binary_size = bytes.size() == 84 + 50 * static_cast<std::size_t>(count);
  }
  const std::string text = strip_bom(bytes);
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool ascii = !binary_size && first != std::string::npos && text.compare(first, 5, "solid") == 0;
  return ascii ? parse_stl_ascii(text, scale, source) : parse_stl_binary(bytes, scale, source);
}

TriangleMesh read_mesh(const std::string& path, double scale) {
  const std::string shown = "'" + printable(path, 4096) + "'";
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != "obj" && ext != "stl") {
    throw InputError("mesh file " + shown + ": unknown extension (expected .obj or .stl)");
  }
  const std::string bytes = detail::read_text_file(path, max_mesh_file_bytes, "mesh file");
  if (bytes.empty()) throw InputError("mesh file " + shown + " is empty (expected an " + ext + " mesh)");
  return ext == "obj" ? parse_obj(bytes, scale, shown) : parse_stl(bytes, scale, shown);
}

}  // namespace dipte::aero
