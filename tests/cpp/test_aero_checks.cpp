// The geometry checks (docs/aero.md, "Geometry"): closed and consistently wound meshes, no
// duplicated triangles, the centre of mass in the body's box, the mesh limit for files and for
// built vehicles, the flow's ranges; and the interruption checks of mesh reading, building and
// the panel set-up, tested by the check they stop at (never by wall time).
#include <gtest/gtest.h>

#include <climits>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "dipte/aero/gas_surface.hpp"
#include "dipte/aero/mass.hpp"
#include "dipte/aero/mesh.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "aero_helpers.hpp"

using namespace dipte;
using namespace dipte::aero;

namespace {

// A unit cube, two triangles a face, each face wound outward; `faces` picks the faces (0..5).
TriangleMesh cube(const std::vector<int>& faces = {0, 1, 2, 3, 4, 5}, bool flip_last = false) {
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}};
  std::vector<std::array<int, 3>> t;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const int* q = quads[faces[k]];
    if (flip_last && k + 1 == faces.size()) {
      t.push_back({q[0], q[2], q[1]});
      t.push_back({q[0], q[3], q[2]});
    } else {
      t.push_back({q[0], q[1], q[2]});
      t.push_back({q[0], q[2], q[3]});
    }
  }
  return TriangleMesh(v, t, "cube");
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The checks `work` makes, counted by a scope asked at every one (interval 0) that never stops.
std::size_t checks_of(const std::function<void()>& work) {
  std::size_t asked = 0;
  const InterruptScope scope([&] { return ++asked, true; }, 0.0);
  work();
  return asked;
}

// Whether `work` stops with Cancelled("<what> interrupted") when the scope says stop at its
// n-th check (the other checks say go on).
std::string stopped_at(std::size_t n, const std::function<void()>& work) {
  std::size_t asked = 0;
  const InterruptScope scope([&] { return ++asked < n; }, 0.0);
  try {
    work();
  } catch (const Cancelled& e) {
    return e.what();
  }
  return "(finished)";
}

}  // namespace

TEST(AeroChecks, ClosedOpenAndMisorientedEdgesAreCounted) {
  EXPECT_TRUE(cube().topology().closed());
  // One face missing: its four rim edges belong to one triangle each; the diagonal of the
  // face that is gone is gone with it.
  const MeshTopology open = cube({0, 1, 2, 3, 4}).topology();
  EXPECT_EQ(open.open_edges, 4u);
  EXPECT_EQ(open.misoriented_edges, 0u);
  EXPECT_TRUE(has(open.open_example, "of triangle")) << open.open_example;
  // One face wound inward: its four rim edges are traversed twice the same way, its diagonal
  // still once each way.
  const MeshTopology flipped = cube({0, 1, 2, 3, 4, 5}, true).topology();
  EXPECT_EQ(flipped.open_edges, 0u);
  EXPECT_EQ(flipped.misoriented_edges, 4u);
  const std::string m = message_of([&] { require_closed(cube({0, 1, 2, 3, 4})); });
  EXPECT_TRUE(has(m, "cube: the mesh is not a closed surface wound consistently: 4 open edges")) << m;
  EXPECT_TRUE(has(m, "open_mesh = true")) << m;
}

TEST(AeroChecks, PartsAreMatchedByPosition) {
  // Every face of a box has its own vertices, and a binary STL repeats every corner: the
  // edges are matched by position. A two-sided plate is closed (each rim edge once each way),
  // and so is the example vehicle (a box with hinged plates touching its edges).
  Box box;
  box.divisions = 7;
  EXPECT_TRUE(box_mesh(box).topology().closed());
  Plate plate;
  plate.divisions_a = 3;
  plate.divisions_b = 5;
  const TriangleMesh p = plate_mesh(plate);
  EXPECT_TRUE(p.topology().closed());
  EXPECT_TRUE(p.topology().duplicate.empty()) << "a plate's two sides are wound oppositely: not duplicates";
  const GeometryVehicle v = load_vehicle(std::string(DIPTE_DATA_DIR) + "/vehicle_3u_rear_panels.toml");
  EXPECT_TRUE(v.mesh.topology().closed());
  // The same cube with every triangle on its own three vertices (as in a binary STL).
  const TriangleMesh c = cube();
  std::vector<Eigen::Vector3d> corners;
  std::vector<std::array<int, 3>> soup;
  for (std::size_t t = 0; t < c.size(); ++t) {
    for (int k = 0; k < 3; ++k) corners.push_back(c.vertex(t, k));
    const int b = static_cast<int>(3 * t);
    soup.push_back({b, b + 1, b + 2});
  }
  EXPECT_TRUE(TriangleMesh(corners, soup, "soup").topology().closed());
}

TEST(AeroChecks, DuplicatedTrianglesAreNamed) {
  const TriangleMesh c = cube();
  std::vector<std::array<int, 3>> t = c.triangles();
  t.push_back({t[3][1], t[3][2], t[3][0]});  // triangle 4 again, from another corner
  const TriangleMesh twice(c.vertices(), t, "cube");
  const std::string m = message_of([&] { require_no_duplicate_triangles(twice); });
  EXPECT_TRUE(has(m, "cube: duplicated triangles: triangles 4 and 13 at ")) << m;
  EXPECT_EQ(message_of([&] { PanelAero(twice, AeroOptions{}); }), m);
  EXPECT_EQ(message_of([&] { solid_mesh_part(twice, 1.0); }), m);
  // Two copies of a whole plate: each edge once each way twice over, closed, but a duplicate.
  const TriangleMesh p = plate_mesh(Plate{});
  EXPECT_TRUE(has(message_of([&] { PanelAero(merge({p, p}, "plates"), AeroOptions{}); }),
                  "plates: duplicated triangles: triangles 1 and 5"));
}

TEST(AeroChecks, AnOpenMeshIsRefusedUnlessStated) {
  const TriangleMesh open = cube({0, 1, 2, 3, 4});
  AeroOptions o;
  o.center_of_mass = Eigen::Vector3d(0.5, 0.5, 0.5);
  EXPECT_TRUE(has(message_of([&] { PanelAero(open, o); }), "4 open edges"));
  EXPECT_TRUE(has(message_of([&] { solid_mesh_part(open, 1.0); }), "4 open edges"));
  o.open_mesh = true;
  const PanelAero a(open, o);  // the panels as given: an open box, say a shroud
  EXPECT_EQ(a.panels().size(), 10u);
}

TEST(AeroChecks, TheCentreOfMassMustLieInTheBodysBox) {
  AeroOptions o;
  o.center_of_mass = Eigen::Vector3d(100, 0.5, 0.5);
  const std::string m = message_of([&] { PanelAero(cube(), o); });
  EXPECT_TRUE(has(m, "cube: the centre of mass (100, 0.5, 0.5) m lies outside the bounding box of the mesh "
                     "(x [0, 1], y [0, 1], z [0, 1] m)"))
      << m;
  EXPECT_TRUE(has(m, "center_of_mass_outside = true")) << m;
  o.center_of_mass = Eigen::Vector3d(1, 0, 0.5);  // on the box: inside
  EXPECT_NO_THROW(PanelAero(cube(), o));
  o.center_of_mass = Eigen::Vector3d(100, 0.5, 0.5);
  o.center_of_mass_outside = true;
  EXPECT_NO_THROW(PanelAero(cube(), o));

  const std::string file =
      "[[box]]\nsize_m = [0.34, 0.1, 0.1]\n[mass]\nmass_kg = 3.6\ncenter_of_mass_m = [100.0, 0.0, 0.0]\n"
      "inertia_kg_m2 = [0.006, 0.036, 0.036]\n";
  const std::string v = message_of([&] { parse_vehicle(file, "v.toml"); });
  EXPECT_TRUE(has(v, "v.toml, line 5: [mass].center_of_mass_m (100, 0, 0) m lies outside the bounding box of the "
                     "mesh (x [-0.17, 0.17], y [-0.05, 0.05], z [-0.05, 0.05] m)"))
      << v;
  EXPECT_TRUE(parse_vehicle("center_of_mass_outside = true\n" + file, "v.toml").center_of_mass_outside);
  // Parts: a point mass far aft moves the parts' centre of mass off the body.
  const std::string parts = "[[box]]\nsize_m = [0.34, 0.1, 0.1]\nmass_kg = 1.0\n[[point_mass]]\n"
                            "position_m = [-50.0, 0.0, 0.0]\nmass_kg = 1.0\n";
  EXPECT_TRUE(has(message_of([&] { parse_vehicle(parts, "p.toml"); }),
                  "p.toml: the parts' centre of mass (-25, 0, 0) m lies outside"));
}

TEST(AeroChecks, TheFlowHasTheDensityProfilesRanges) {
  FlowConditions f;
  f.molar_mass = 16;
  EXPECT_EQ(message_of([&] { validate(f); }),
            "mean molar mass must be finite and within [0.001, 1) kg/mol, got 16 (the molar mass is in kg/mol, not g/mol)");
  f.molar_mass = 0.016;
  f.temperature = -1;
  EXPECT_EQ(message_of([&] { validate(f); }), "atmospheric temperature must be finite and within [1, 100000] K, got -1");
  const std::string v =
      message_of([&] { parse_vehicle("[[box]]\nmass_kg = 1.0\nsize_m = [1.0, 1.0, 1.0]\n[flow]\nmolar_mass_kg_mol = 16\n", "v.toml"); });
  EXPECT_EQ(v, "v.toml, line 5: [flow].molar_mass_kg_mol must be finite and within [0.001, 1) kg/mol, got 16 (the key is in "
               "kg/mol, not g/mol)");
  EXPECT_TRUE(has(message_of([&] {
                    parse_vehicle("[[box]]\nmass_kg = 1.0\nsize_m = [1.0, 1.0, 1.0]\n[flow]\ntemperature_k = 0.0\n", "v.toml");
                  }),
                  "v.toml, line 5: [flow].temperature_k must be finite and within [1, 100000] K, got 0"));
}

TEST(AeroChecks, ABuiltVehicleHasTheMeshLimitBeforeItIsBuilt) {
  std::string m;
  // Nothing is built: no mesh-building check is made before the refusal.
  const std::size_t checks = checks_of([&] {
    m = message_of([&] { load_vehicle(std::string(DIPTE_BAD_INPUTS_DIR) + "/vehicle_too_many_triangles.toml"); });
  });
  EXPECT_TRUE(has(m, "vehicle_too_many_triangles.toml: the vehicle's 2 boxes and 1 plates: 28000000 triangles (about "))
      << m;
  EXPECT_TRUE(has(m, "GiB to build and evaluate), above the limit of 20000000 triangles")) << m;
  EXPECT_EQ(checks, 0u);
}

TEST(AeroChecks, AMeshFileMustBeARegularFileOfBoundedSize) {
  EXPECT_EQ(max_mesh_file_bytes, 84 + 50 * max_mesh_triangles);
  const auto link = std::filesystem::temp_directory_path() / "dipte_test_zero.stl";
  std::filesystem::remove(link);
  std::filesystem::create_symlink("/dev/zero", link);
  std::string m;
  const std::size_t checks = checks_of([&] { m = message_of([&] { read_mesh(link.string()); }); });
  EXPECT_EQ(m, "mesh file '" + link.string() + "' is a character device, not a regular file");
  EXPECT_EQ(checks, 0u) << "refused before reading";
  std::filesystem::remove(link);
}

TEST(AeroChecks, ReadingBuildingAndTheSetUpCheckForAnInterruption) {
  // A 24 x 24 box (6912 triangles) in a binary STL: 20736 corners to match.
  Box box;
  box.divisions = 24;
  const std::string stl = binary_stl(box_mesh(box));
  const auto path = (std::filesystem::temp_directory_path() / "dipte_test_checks.stl").string();
  std::ofstream(path, std::ios::binary) << stl;
  // Each phase checks at least once (at its start), then every 65536 items at most: the
  // first checks of reading, parsing and validating; of building a box; of the panel set-up.
  EXPECT_EQ(stopped_at(1, [&] { read_mesh(path); }), "reading interrupted");
  EXPECT_EQ(stopped_at(2, [&] { read_mesh(path); }), "mesh reading interrupted");
  EXPECT_EQ(stopped_at(3, [&] { read_mesh(path); }), "mesh check interrupted");
  EXPECT_EQ(stopped_at(1, [&] { box_mesh(box); }), "mesh building interrupted");
  const TriangleMesh read = read_mesh(path);
  EXPECT_EQ(stopped_at(1, [&] { PanelAero(read, AeroOptions{}); }), "mesh check interrupted");
  // The closedness check was stopped: it runs again in full the next time it is asked.
  EXPECT_TRUE(read.topology().closed());
  // Every check after the first in a phase of 6912 triangles and 20736 corners comes from a
  // loop's start: at most 65536 items between two checks (the set-up's loops each check once).
  const std::size_t reading = checks_of([&] { read_mesh(path); });
  const std::size_t setup = checks_of([&] { PanelAero(read, AeroOptions{}); });
  EXPECT_GE(reading, 3u);
  EXPECT_GE(setup, 10u);
  // A mesh of 300000 triangles: every loop over them checks at least 4 times.
  Box big;
  big.divisions = 160;  // 307200 triangles
  const TriangleMesh large = box_mesh(big);
  const std::size_t large_setup = checks_of([&] { PanelAero(large, AeroOptions{}); });
  EXPECT_GE(large_setup, setup + 4 * 8) << "more work, proportionally more checks";
  std::filesystem::remove(path);
}

namespace {
volatile std::sig_atomic_t received = 0;
void on_usr1(int) { received = 1; }
}  // namespace

TEST(AeroChecks, TheTestHookRaisesItsSignalAtTheNthCheck) {
  received = 0;
  const auto previous = std::signal(SIGUSR1, on_usr1);
  {
    // A scope that asks only once an hour: the hook's check asks it at once.
    const InterruptScope scope([] { return received == 0; }, 3600.0);
    dipte::test_hook::signal_at_check(5, SIGUSR1);
    for (int i = 0; i < 4; ++i) EXPECT_NO_THROW(check_interrupt("work"));
    EXPECT_EQ(received, 0);
    EXPECT_THROW(check_interrupt("work"), Cancelled);
    EXPECT_EQ(received, 1);
    EXPECT_EQ(dipte::test_hook::signal_at_check(0, 0), 5);
  }
  dipte::test_hook::signal_at_check(LONG_MAX, SIGUSR1);  // counting only
  for (int i = 0; i < 7; ++i) check_interrupt("work");
  EXPECT_EQ(dipte::test_hook::signal_at_check(0, 0), 7);
  check_interrupt("work");
  EXPECT_EQ(dipte::test_hook::signal_at_check(0, 0), 0) << "disarmed: nothing counted";
  std::signal(SIGUSR1, previous);
}
