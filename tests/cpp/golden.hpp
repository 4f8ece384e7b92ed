#pragma once
// Reads tests/golden/values.txt, the golden values shared with pytest.
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

struct Golden {
  double value, tolerance;
};

inline const Golden& golden(const std::string& name) {
  static const std::map<std::string, Golden> table = [] {
    std::map<std::string, Golden> t;
    std::ifstream in(DIPTE_GOLDEN_DIR "/values.txt");
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      std::string key;
      Golden g{};
      if (fields >> key >> g.value >> g.tolerance) t[key] = g;
    }
    return t;
  }();
  const auto it = table.find(name);
  if (it == table.end()) throw std::runtime_error("no golden value " + name);
  return it->second;
}
