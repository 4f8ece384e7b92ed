#include "dipte/aero/mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <unordered_map>

#include "detail/text_file.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"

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

// Work between two interruption checks in the per-triangle and per-vertex loops: 65536
// triangles take well under 0.1 s in every one of them.
constexpr std::size_t kCheckEvery = 65536;

// Sorts 64-bit keys, 16 bits a pass (the passes over bits every key shares are skipped),
// with an interruption check every kCheckEvery keys.
void radix_sort(std::vector<std::uint64_t>& keys, const char* what) {
  std::uint64_t any = 0, all = ~std::uint64_t(0);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i % kCheckEvery == 0) check_interrupt(what);
    any |= keys[i], all &= keys[i];
  }
  std::vector<std::uint64_t> buffer(keys.size());
  std::vector<std::size_t> start(65537);
  for (int shift = 0; shift < 64; shift += 16) {
    if ((((any ^ all) >> shift) & 0xFFFF) == 0) continue;
    std::fill(start.begin(), start.end(), 0);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (i % kCheckEvery == 0) check_interrupt(what);
      ++start[((keys[i] >> shift) & 0xFFFF) + 1];
    }
    for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (i % kCheckEvery == 0) check_interrupt(what);
      buffer[start[(keys[i] >> shift) & 0xFFFF]++] = keys[i];
    }
    keys.swap(buffer);
  }
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Per vertex, the first vertex at the same position (exact coordinates; -0 is 0), by open
// addressing on the coordinates' bits.
std::vector<std::uint32_t> weld(const std::vector<Eigen::Vector3d>& vertices) {
  std::size_t capacity = 1;
  while (capacity < 2 * vertices.size()) capacity <<= 1;
  constexpr std::uint32_t empty = 0xFFFFFFFFu;
  std::vector<std::uint32_t> table(capacity, empty), same(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (i % kCheckEvery == 0) check_interrupt("mesh check");
    const Eigen::Vector3d p = vertices[i] + Eigen::Vector3d::Zero();  // -0 + 0 = +0
    std::uint64_t bits[3];
    std::memcpy(bits, p.data(), sizeof bits);
    std::size_t slot = mix(bits[0] ^ mix(bits[1] ^ mix(bits[2]))) & (capacity - 1);
    while (true) {
      const std::uint32_t j = table[slot];
      if (j == empty) {
        table[slot] = static_cast<std::uint32_t>(i);
        same[i] = static_cast<std::uint32_t>(i);
        break;
      }
      if (vertices[j] == p) {
        same[i] = j;
        break;
      }
      slot = (slot + 1) & (capacity - 1);
    }
  }
  return same;
}

MeshTopology compute_topology(const std::vector<Eigen::Vector3d>& vertices,
                              const std::vector<std::array<int, 3>>& triangles) {
  const std::vector<std::uint32_t> same = weld(vertices);
  const auto corner = [&](std::size_t t, int k) {
    return static_cast<std::uint64_t>(same[static_cast<std::size_t>(triangles[t][static_cast<std::size_t>(k)])]);
  };
  // An edge a -> b as (min << 33 | max << 1 | (a > b)): sorted, the traversals of one edge are
  // adjacent, each direction counted by the low bit. Vertex indices are below 2^31.
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (t % kCheckEvery == 0) check_interrupt("mesh check");
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = corner(t, k), b = corner(t, (k + 1) % 3);
      edges.push_back(std::min(a, b) << 33 | std::max(a, b) << 1 | (a > b ? 1 : 0));
    }
  }
  radix_sort(edges, "mesh check");
  MeshTopology out;
  std::uint64_t open_edge = 0, misoriented_edge = 0;
  bool repeated = false;  // an edge traversed twice the same way: a duplicate is possible
  for (std::size_t i = 0; i < edges.size();) {
    if (i % kCheckEvery == 0) check_interrupt("mesh check");
    std::size_t j = i, forward = 0;
    while (j < edges.size() && edges[j] >> 1 == edges[i] >> 1) forward += (edges[j++] & 1) == 0;
    const std::size_t backward = j - i - forward;
    if (j - i == 1) {
      if (out.open_edges++ == 0) open_edge = edges[i] >> 1;
    } else if (forward != backward) {
      if (out.misoriented_edges++ == 0) misoriented_edge = edges[i] >> 1;
    }
    repeated = repeated || forward > 1 || backward > 1;
    i = j;
  }
  const auto point = [&](std::uint64_t v) { return vector_text(vertices[static_cast<std::size_t>(v)]); };
  const auto example = [&](std::uint64_t edge) {
    const std::uint64_t lo = edge >> 32, hi = edge & 0xFFFFFFFFu;
    std::size_t first = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      bool a = false, b = false;
      for (int k = 0; k < 3; ++k) a = a || corner(t, k) == lo, b = b || corner(t, k) == hi;
      if (a && b) {
        first = t;
        break;
      }
    }
    return point(lo) + "-" + point(hi) + " m, of triangle " + std::to_string(first + 1);
  };
  if (out.open_edges > 0) out.open_example = example(open_edge);
  if (out.misoriented_edges > 0) out.misoriented_example = example(misoriented_edge);
  if (!repeated) return out;
  // A duplicate wound the same way has all three edges repeated: only then are the triangles
  // compared, by a hash of their corners from the lowest (the winding kept), then exactly.
  const auto canonical = [&](std::size_t t) {
    std::array<std::uint64_t, 3> c{corner(t, 0), corner(t, 1), corner(t, 2)};
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    return c;
  };
  const auto hash = [&](std::size_t t) {
    const auto c = canonical(t);
    return mix(c[0] ^ mix(c[1] ^ mix(c[2] + 0x9e3779b97f4a7c15ULL)));
  };
  std::vector<std::uint64_t> hashes(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (t % kCheckEvery == 0) check_interrupt("mesh check");
    hashes[t] = hash(t);
  }
  std::vector<std::uint64_t> sorted = hashes, repeated_hashes;
  radix_sort(sorted, "mesh check");
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i] == sorted[i - 1] && (repeated_hashes.empty() || repeated_hashes.back() != sorted[i])) {
      repeated_hashes.push_back(sorted[i]);
    }
  }
  // The first duplicate in mesh order: the triangle j and the earlier i it repeats.
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> seen;
  for (std::size_t t = 0; t < triangles.size() && out.duplicate.empty(); ++t) {
    if (t % kCheckEvery == 0) check_interrupt("mesh check");
    if (!std::binary_search(repeated_hashes.begin(), repeated_hashes.end(), hashes[t])) continue;
    std::vector<std::size_t>& earlier = seen[hashes[t]];
    for (std::size_t i : earlier) {
      if (canonical(i) != canonical(t)) continue;  // a collision of the hash
      out.duplicate = "triangles " + std::to_string(i + 1) + " and " + std::to_string(t + 1) + " at " +
                      point(corner(i, 0)) + ", " + point(corner(i, 1)) + ", " + point(corner(i, 2)) + " m";
      break;
    }
    earlier.push_back(t);
  }
  return out;
}

}  // namespace

const MeshTopology& TriangleMesh::topology() const {
  static const MeshTopology none;
  if (!topology_) return none;
  std::call_once(topology_->once, [&] { topology_->value = compute_topology(vertices_, triangles_); });
  return topology_->value;
}

void require_closed(const TriangleMesh& mesh) {
  const MeshTopology& t = mesh.topology();
  if (t.closed()) return;
  std::string found;
  if (t.open_edges > 0) {
    found = std::to_string(t.open_edges) + " open edge" + (t.open_edges == 1 ? "" : "s") +
            " (of one triangle only, e.g. " + t.open_example + ")";
  }
  if (t.misoriented_edges > 0) {
    found += (found.empty() ? "" : " and ") + std::to_string(t.misoriented_edges) + " inconsistently oriented edge" +
             (t.misoriented_edges == 1 ? "" : "s") + " (traversed more often one way than the other, e.g. " +
             t.misoriented_example + ")";
  }
  throw InputError(mesh.source() + ": the mesh is not a closed surface wound consistently: " + found +
                   "; its mass properties and moments would be wrong (say open_mesh = true if the surface is open "
                   "on purpose, and give its mass, centre of mass and inertias)");
}

void require_no_duplicate_triangles(const TriangleMesh& mesh) {
  const MeshTopology& t = mesh.topology();
  if (t.duplicate.empty()) return;
  throw InputError(mesh.source() + ": duplicated triangles: " + t.duplicate +
                   ", wound the same way (the face would count twice; a thin plate's two sides are wound "
                   "oppositely)");
}

void require_center_of_mass_inside(const TriangleMesh& mesh, const Eigen::Vector3d& point, const std::string& what) {
  const auto [lo, hi] = mesh.bounds();
  const double slack = 1e-9 * (hi - lo).norm();  // a point on a face of the box, to rounding
  if (((point.array() >= lo.array() - slack) && (point.array() <= hi.array() + slack)).all()) return;
  std::string box;
  for (int k = 0; k < 3; ++k) {
    box += std::string(k ? ", " : "") + "xyz"[k] + " [" + format_value(lo[k]) + ", " + format_value(hi[k]) + "]";
  }
  throw InputError(what + " " + vector_text(point) + " m lies outside the bounding box of the mesh (" + box +
                   " m): C_ma and C_mq about a point off the body are rarely meant (say center_of_mass_outside = "
                   "true if it is)");
}

void require_mesh_size(std::size_t triangles, const std::string& what) {
  if (triangles <= max_mesh_triangles) return;
  const double gib = static_cast<double>(triangles) * mesh_bytes_per_triangle / double(1 << 30);
  throw InputError(what + ": " + std::to_string(triangles) + " triangles (about " + format_value(std::round(gib * 10) / 10) +
                   " GiB to build and evaluate), above the limit of " + std::to_string(max_mesh_triangles) +
                   " triangles");
}

TriangleMesh merge(const std::vector<TriangleMesh>& parts, const std::string& source) {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> t;
  std::size_t vertices = 0, triangles = 0;
  for (const TriangleMesh& part : parts) vertices += part.vertices().size(), triangles += part.size();
  v.reserve(vertices);
  t.reserve(triangles);
  for (const TriangleMesh& part : parts) {
    check_interrupt("mesh building");
    const int shift = static_cast<int>(v.size());
    v.insert(v.end(), part.vertices().begin(), part.vertices().end());
    for (std::size_t k = 0; k < part.size(); ++k) {
      if (k % kCheckEvery == 0) check_interrupt("mesh building");
      const auto& tri = part.triangles()[k];
      t.push_back({tri[0] + shift, tri[1] + shift, tri[2] + shift});
    }
  }
  return TriangleMesh(std::move(v), std::move(t), source);
}

TriangleMesh::TriangleMesh(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles,
                           std::string source)
    : vertices_(std::move(vertices)),
      triangles_(std::move(triangles)),
      source_(std::move(source)),
      topology_(std::make_shared<TopologyCache>()) {
  if (triangles_.empty()) throw InputError(source_ + ": no triangles (expected a surface mesh)");
  check_triangle_count(triangles_.size(), source_);
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    if (i % kCheckEvery == 0) check_interrupt("mesh check");
    if (!vertices_[i].allFinite()) {
      throw InputError(source_ + ": vertex " + std::to_string(i + 1) + " " + vector_text(vertices_[i]) +
                       " is not finite");
    }
  }
  const auto n_vertices = static_cast<long>(vertices_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    if (t % kCheckEvery == 0) check_interrupt("mesh check");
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
    if (t % kCheckEvery == 0) check_interrupt("mesh check");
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
    if (t % static_cast<Eigen::Index>(kCheckEvery) == 0) check_interrupt("mesh check");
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
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    if (t % kCheckEvery == 0) check_interrupt("mesh check");
    for (int k : triangles_[t]) {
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
    if (++line_no % kCheckEvery == 0) check_interrupt("mesh reading");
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
    if (t % kCheckEvery == 0) check_interrupt("mesh reading");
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
    if (++line_no % kCheckEvery == 0) check_interrupt("mesh reading");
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
  const std::string bytes = detail::read_regular_file(path, max_mesh_file_bytes, "mesh file");
  if (bytes.empty()) throw InputError("mesh file " + shown + " is empty (expected an " + ext + " mesh)");
  return ext == "obj" ? parse_obj(bytes, scale, shown) : parse_stl(bytes, scale, shown);
}

}  // namespace dipte::aero
