// Meshes, shapes and mass properties of the geometry-based aerodynamics (docs/aero.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include "dipte/aero/mass.hpp"
#include "dipte/aero/mesh.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/errors.hpp"
#include "aero_helpers.hpp"

using namespace dipte;
using namespace dipte::aero;

namespace {

const char* cube_obj =
    "# unit cube, quads wound outward\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "vn 0 0 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2/1/1 3/1/1 7/1/1 6/1/1\nf -5 -1 -2 -6\nf 1 5 8 4\n";

std::string temp_file(const std::string& name, const std::string& contents) {
  const auto path = std::filesystem::temp_directory_path() / ("dipte_test_aero_" + name);
  std::ofstream(path, std::ios::binary) << contents;
  return path.string();
}

}  // namespace

TEST(AeroMesh, ObjCubeAreaVolumeAndNormals) {
  const TriangleMesh m = parse_obj(cube_obj, 2.0);  // scale 2: a cube of edge 2 m
  ASSERT_EQ(m.size(), 12u);
  EXPECT_NEAR(m.area(), 24.0, 1e-13);          // 6 faces of 4 m^2
  EXPECT_NEAR(m.enclosed_volume(), 8.0, 1e-13);  // > 0: every quad wound outward
  const Panels p = m.panels();
  const Eigen::Vector3d centre(1, 1, 1);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    // Outward: the normal points from the cube's centre towards the face.
    EXPECT_GT(p.normal.col(c).dot(p.centroid.col(c) - centre), 0.99) << "triangle " << k;
  }
}

TEST(AeroMesh, StlBinaryAndAsciiReadTheSameTriangles) {
  Box b;
  b.divisions = 2;
  const TriangleMesh box = box_mesh(b);
  const TriangleMesh bin = parse_stl(binary_stl(box));
  std::string ascii = "solid box\n";
  for (std::size_t t = 0; t < box.size(); ++t) {
    ascii += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      char line[128];
      std::snprintf(line, sizeof line, "   vertex %.17g %.17g %.17g\n", box.vertex(t, k).x(), box.vertex(t, k).y(),
                    box.vertex(t, k).z());
      ascii += line;
    }
    ascii += "  endloop\n endfacet\n";
  }
  ascii += "endsolid box\n";
  const TriangleMesh asc = parse_stl(ascii);
  ASSERT_EQ(bin.size(), box.size());
  ASSERT_EQ(asc.size(), box.size());
  for (std::size_t t = 0; t < box.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(asc.vertex(t, k), box.vertex(t, k));
      // Binary STL stores float: within half a float ulp of 0.17 m.
      EXPECT_LT((bin.vertex(t, k) - box.vertex(t, k)).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
  EXPECT_NEAR(asc.enclosed_volume(), 0.34 * 0.1 * 0.1, 1e-15);
}

TEST(AeroMesh, BadFilesGiveClearErrors) {
  Box b;
  std::string bytes = binary_stl(box_mesh(b));
  const std::string truncated = message_of([&] { parse_stl(bytes.substr(0, bytes.size() - 7), 1, "t.stl"); });
  EXPECT_NE(truncated.find("t.stl"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("declares 12 triangles"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("truncated"), std::string::npos) << truncated;

  float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&bytes[84 + 50 * 3 + 12 + 4], &nan, 4);  // triangle 4, vertex 1, y
  const std::string nan_stl = message_of([&] { parse_stl(bytes, 1, "n.stl"); });
  EXPECT_NE(nan_stl.find("triangle 4, vertex 1"), std::string::npos) << nan_stl;
  EXPECT_NE(nan_stl.find("not finite"), std::string::npos) << nan_stl;

  const std::string nan_obj = message_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n", 1, "n.obj"); });
  EXPECT_NE(nan_obj.find("n.obj, line 3"), std::string::npos) << nan_obj;
  EXPECT_NE(nan_obj.find("not finite"), std::string::npos) << nan_obj;

  const std::string degenerate = message_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 4\nf 1 2 3\n"); });
  EXPECT_NE(degenerate.find("triangle 2 (vertices 1, 2, 3) is degenerate"), std::string::npos) << degenerate;

  const std::string index = message_of([] { parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 1, "i.obj"); });
  EXPECT_NE(index.find("i.obj, line 4: face refers to vertex 4, but 3 vertices"), std::string::npos) << index;

  const std::string word = message_of([] { parse_obj("v 0 0 0\nvx 1 0 0\n", 1, "w.obj"); });
  EXPECT_NE(word.find("w.obj, line 2: unknown OBJ statement 'vx'"), std::string::npos) << word;

  const std::string ascii = message_of([] { parse_stl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"); });
  EXPECT_NE(ascii.find("without 'endloop'"), std::string::npos) << ascii;

  const std::string empty_path = temp_file("empty.stl", "");
  const std::string empty = message_of([&] { read_mesh(empty_path); });
  EXPECT_NE(empty.find("is empty"), std::string::npos) << empty;
  EXPECT_NE(empty.find(empty_path), std::string::npos) << empty;
  std::filesystem::remove(empty_path);

  const std::string ext = message_of([] { read_mesh("vehicle.ply"); });
  EXPECT_NE(ext.find("expected .obj or .stl"), std::string::npos) << ext;
  const std::string missing = message_of([] { read_mesh("/nonexistent/v.obj"); });
  EXPECT_NE(missing.find("cannot open mesh file"), std::string::npos) << missing;
  EXPECT_NE(message_of([] { parse_obj(cube_obj, 0.0); }).find("scale"), std::string::npos);
}

TEST(AeroMesh, ReadMeshFromFiles) {
  const std::string path = temp_file("cube.OBJ", cube_obj);
  const TriangleMesh m = read_mesh(path, 0.5);
  EXPECT_NEAR(m.enclosed_volume(), 0.125, 1e-15);
  std::filesystem::remove(path);
}

TEST(AeroShapes, BoxAndPlateMeshes) {
  Box b;
  b.center = Eigen::Vector3d(0.01, -0.02, 0.03);
  b.divisions = 3;
  const TriangleMesh box = box_mesh(b);
  EXPECT_EQ(box.size(), 6u * 9 * 2);
  EXPECT_NEAR(box.area(), 2 * (0.34 * 0.1 + 0.34 * 0.1 + 0.1 * 0.1), 1e-15);
  EXPECT_NEAR(box.enclosed_volume(), 0.34 * 0.1 * 0.1, 1e-15);

  Plate p;
  p.edge_a = Eigen::Vector3d(0.3, 0, 0.1);
  p.edge_b = Eigen::Vector3d(0, 0.2, 0);
  p.divisions_a = 4;
  const TriangleMesh plate = plate_mesh(p);
  EXPECT_EQ(plate.size(), 2u * 4 * 2);
  // Both sides: twice |edge_a x edge_b|.
  EXPECT_NEAR(plate.area(), 2 * std::sqrt(0.1) * 0.2, 1e-15);
  EXPECT_NEAR(plate.enclosed_volume(), 0, 1e-17);
  p.edge_b = 2 * p.edge_a;
  EXPECT_NE(message_of([&] { plate_mesh(p); }).find("not parallel"), std::string::npos);
  b.size.x() = -1;
  EXPECT_NE(message_of([&] { box_mesh(b); }).find("box size"), std::string::npos);
}

TEST(AeroShapes, RearPanelsHingedAtTheRearEdges) {
  Box body;  // 0.34 x 0.1 x 0.1 m at the origin
  RearPanels rp;
  rp.hinge_angle = 0.4;
  const auto plates = rear_panel_plates(body, rp);
  ASSERT_EQ(plates.size(), 4u);
  // Panel 0 on the +z face: hinge line at x = -0.17, z = 0.05; far edge 0.2 m away along
  // (-cos 0.4, 0, sin 0.4).
  const Eigen::Vector3d far = plates[0].center + 0.5 * plates[0].edge_a;
  EXPECT_NEAR(far.x(), -0.17 - 0.2 * std::cos(0.4), 1e-15);
  EXPECT_NEAR(far.z(), 0.05 + 0.2 * std::sin(0.4), 1e-15);
  const Eigen::Vector3d hinge = plates[0].center - 0.5 * plates[0].edge_a;
  EXPECT_NEAR(hinge.x(), -0.17, 1e-15);
  EXPECT_NEAR(hinge.z(), 0.05, 1e-15);
  EXPECT_NEAR(plates[0].edge_b.norm(), 0.1, 1e-15);
  // Panel 1 on +y, symmetric to panel 0 under the swap of y and z.
  EXPECT_NEAR(plates[1].center.y(), plates[0].center.z(), 1e-15);
  rp.count = 3;
  EXPECT_NE(message_of([&] { rear_panel_plates(body, rp); }).find("0, 2 or 4"), std::string::npos);
}

TEST(AeroMass, BoxPartsAndParallelAxes) {
  Box body;
  body.size = Eigen::Vector3d(0.3405, 0.1, 0.1);
  const MassProperties box = combine({solid_box_part(body, 4.0)});
  // The pitch model's default vehicle: J = m (a^2 + c^2) / 12, I_xx = m (b^2 + c^2) / 12.
  EXPECT_NEAR(box.inertia(1, 1), 4 * (0.1 * 0.1 + 0.3405 * 0.3405) / 12, 1e-15);
  EXPECT_NEAR(box.inertia(0, 0), 4 * (0.1 * 0.1 + 0.1 * 0.1) / 12, 1e-16);
  const Vehicle v = vehicle_from(box, 0.01, 0.1);
  EXPECT_NEAR(v.inertia, 0.04198, 1e-5);  // the pitch model's J rounds this to 0.042

  // The same box as a closed mesh, by tetrahedra: the same centroid and tensor.
  body.center = Eigen::Vector3d(0.05, -0.01, 0.02);
  body.divisions = 3;
  const MassPart from_mesh = solid_mesh_part(box_mesh(body), 4.0);
  const MassPart exact = solid_box_part(body, 4.0);
  EXPECT_LT((from_mesh.centroid - exact.centroid).norm(), 1e-15);
  EXPECT_LT((from_mesh.second_moment - exact.second_moment).cwiseAbs().maxCoeff(), 1e-15);

  // Two point masses m at (+-d, 0, 0): centre of mass at 0, I_yy = I_zz = 2 m d^2 and I_xx = 0
  // (a line of mass: the triangle inequality holds with equality).
  const MassProperties dumbbell = combine({point_part(Eigen::Vector3d(0.2, 0, 0), 1.5),
                                           point_part(Eigen::Vector3d(-0.2, 0, 0), 1.5)});
  EXPECT_NEAR(dumbbell.center_of_mass.norm(), 0, 1e-16);
  EXPECT_NEAR(dumbbell.inertia(1, 1), 2 * 1.5 * 0.04, 1e-15);
  EXPECT_NEAR(dumbbell.inertia(0, 0), 0, 1e-16);

  // A box and a point mass off its centre: parallel-axis theorem written out.
  body = Box{};
  const double m1 = 3, m2 = 1;
  const Eigen::Vector3d p(0.1, 0, 0.03);
  const MassProperties both = combine({solid_box_part(body, m1), point_part(p, m2)});
  const Eigen::Vector3d com = m2 * p / (m1 + m2);
  EXPECT_LT((both.center_of_mass - com).norm(), 1e-16);
  const double jyy = m1 * (0.34 * 0.34 + 0.1 * 0.1) / 12 + m1 * (com.x() * com.x() + com.z() * com.z()) +
                     m2 * ((p - com).x() * (p - com).x() + (p - com).z() * (p - com).z());
  EXPECT_NEAR(both.inertia(1, 1), jyy, 1e-15);
  const double ixz = -m1 * com.x() * com.z() - m2 * (p - com).x() * (p - com).z();
  EXPECT_NEAR(both.inertia(0, 2), ixz, 1e-16);

  Plate open;
  EXPECT_NE(message_of([&] { solid_mesh_part(plate_mesh(open), 1.0); }).find("closed mesh"), std::string::npos);
  EXPECT_NE(message_of([] { combine({}); }).find("no parts"), std::string::npos);
  MassProperties bad = box;
  bad.inertia(1, 1) = 10;
  EXPECT_NE(message_of([&] { validate(bad); }).find("rigid body"), std::string::npos);
}

TEST(AeroVehicleFile, ExampleVehicleAndErrors) {
  const GeometryVehicle v = load_vehicle(std::string(DIPTE_DATA_DIR) + "/vehicle_3u_rear_panels.toml");
  // Body: 6 faces of 12 x 12 squares, 2 triangles each; four two-sided panels of 12 x 12 squares.
  EXPECT_EQ(v.mesh.size(), 6u * 144 * 2 + 4u * 2 * 144 * 2);
  EXPECT_NEAR(v.mass.mass, 4.0, 1e-15);
  // The panels lie aft of the body: the centre of mass moves aft by 4 x 0.1 kg x their
  // centroid's x over 4 kg, and stays on the axis by symmetry.
  const double panel_x = -0.17 - 0.1 * std::cos(30 * 3.14159265358979323846 / 180);
  EXPECT_NEAR(v.mass.center_of_mass.x(), 4 * 0.1 * panel_x / 4.0, 1e-15);
  EXPECT_NEAR(v.mass.center_of_mass.y(), 0, 1e-16);
  EXPECT_NEAR(v.mass.center_of_mass.z(), 0, 1e-16);
  EXPECT_EQ(v.surface.model, GasSurfaceModel::sentman);
  EXPECT_EQ(v.flow.speed, 7700.0);

  const auto msg = [](const std::string& text) { return message_of([&] { parse_vehicle(text, "v.toml"); }); };
  EXPECT_NE(msg("[[box]]\nsize_m = [1, 1]\n").find("v.toml, line 2: [[box]].size_m must be an array of 3"),
            std::string::npos);
  EXPECT_NE(msg("[[box]]\nsize_m = [1, 1, 1]\nmas_kg = 1\n").find("line 3: unknown key 'mas_kg' in [[box]]"),
            std::string::npos);
  EXPECT_NE(msg("[[box]]\nsize_m = [1, 1, 1]\n").find("no mass"), std::string::npos);
  EXPECT_NE(msg("[flow]\nspeed_m_s = 1\n").find("no geometry"), std::string::npos);
  EXPECT_NE(msg("[[box]]\nsize_m = [1, 1, 1]\nmass_kg = 1\n[surface]\nmodel = \"newton\"\n").find("sentman"),
            std::string::npos);
  EXPECT_NE(msg("[[box]\n").find("malformed TOML"), std::string::npos);
  EXPECT_NE(msg("[rear_panels]\ncount = 4\n").find("needs a [[box]]"), std::string::npos);
  const GeometryVehicle given =
      parse_vehicle("[[plate]]\nedge_a_m = [0.1, 0, 0]\nedge_b_m = [0, 0.1, 0]\n[mass]\nmass_kg = 2\n"
                    "center_of_mass_m = [0.01, 0, 0]\ninertia_kg_m2 = [0.01, 0.02, 0.02]\n");
  EXPECT_EQ(given.mass.inertia(1, 1), 0.02);
  EXPECT_EQ(given.mass.center_of_mass.x(), 0.01);
}
