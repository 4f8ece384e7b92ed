// The bad-input corpus (tests/bad_inputs/cases.txt) through the C++ API: the same files and
// message fragments as the Python layer's test (tests/python/test_bad_input_corpus.py).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dipte/aero/mesh.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/atmosphere.hpp"
#include "dipte/config.hpp"
#include "dipte/errors.hpp"

using namespace dipte;

namespace {

struct Case {
  std::string file, entries, fragment;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Case> corpus() {
  std::ifstream in(std::string(DIPTE_BAD_INPUTS_DIR) + "/cases.txt");
  std::vector<Case> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto p = line.find('|'), q = line.find('|', p + 1);
    out.push_back({trim(line.substr(0, p)), trim(line.substr(p + 1, q - p - 1)), trim(line.substr(q + 1))});
  }
  return out;
}

}  // namespace

TEST(BadInputCorpus, EveryApiCaseIsRefusedWithItsMessage) {
  const std::vector<Case> cases = corpus();
  ASSERT_GE(cases.size(), 20u) << "the corpus is read";
  int checked = 0;
  for (const Case& c : cases) {
    if ((" " + c.entries + " ").find(" api ") == std::string::npos) continue;
    const std::string path = std::string(DIPTE_BAD_INPUTS_DIR) + "/" + c.file;
    try {
      if (c.file.rfind("profile_", 0) == 0) {
        DensityProfile::from_file(path);
      } else {
        const Config config = load_config(path);
        check_config(config);
        chart_spec(config);
      }
      ADD_FAILURE() << c.file << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << c.file << ": " << e.what();
    }
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(BadInputCorpus, EveryAeroCaseIsRefusedWithItsMessage) {
  // The vehicle file or mesh read, then its panels set up about its centre of mass (a mesh's
  // bounding-box centre): every check of the geometry has run by then.
  int checked = 0;
  for (const Case& c : corpus()) {
    if ((" " + c.entries + " ").find(" aero_api ") == std::string::npos) continue;
    const std::string path = std::string(DIPTE_BAD_INPUTS_DIR) + "/" + c.file;
    try {
      if (c.file.size() > 5 && c.file.compare(c.file.size() - 5, 5, ".toml") == 0) {
        const aero::GeometryVehicle v = aero::load_vehicle(path);
        aero::AeroOptions o;
        o.center_of_mass = v.mass.center_of_mass;
        aero::PanelAero(v.mesh, o);
      } else {
        const aero::TriangleMesh mesh = aero::read_mesh(path);
        aero::AeroOptions o;
        o.center_of_mass = 0.5 * (mesh.bounds().first + mesh.bounds().second);
        aero::PanelAero(mesh, o);
      }
      ADD_FAILURE() << c.file << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << c.file << ": " << e.what();
    }
    ++checked;
  }
  EXPECT_GE(checked, 6);
}
