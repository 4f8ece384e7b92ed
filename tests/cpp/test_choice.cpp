// The choice tables (dipte/choice.hpp): every name parses to its value and back, a bad name is
// refused naming it, where it came from and the valid names, and the configuration's choice
// keys take exactly the tables' names.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>

#include "dipte/choice.hpp"
#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/forcing.hpp"
#include "dipte/sweep.hpp"
#include "dipte/uncertain.hpp"

using namespace dipte;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Choice, EveryNameParsesToItsValueAndBack) {
  for (const auto& c : forcing_choices().entries()) {
    EXPECT_EQ(parse_forcing(c.name), c.value);
    EXPECT_EQ(to_string(c.value), c.name);
  }
  EXPECT_EQ(parse_sampling_method("mc"), SamplingMethod::monte_carlo);  // a name unlike its enumerator
  EXPECT_EQ(to_string(SamplingMethod::monte_carlo), "mc");
}

TEST(Choice, BadNameIsRefusedWithTheNamesAndASuggestion) {
  EXPECT_EQ(message_of([] { parse_forcing("keplr"); }),
            "forcing must be 'kepler', 'paper' or 'none', got 'keplr'; did you mean 'kepler'?");
  EXPECT_EQ(message_of([] { sweep_path_choices().parse("cvod", "sweep.path"); }),
            "sweep.path: sweep path must be 'fast' or 'cvode', got 'cvod'; did you mean 'cvode'?");
  EXPECT_EQ(message_of([] { check_choice("forcing", "x", "here"); }).rfind("here: forcing must be", 0), 0u);
  EXPECT_EQ(check_choice("sweep_path", "fast"), "fast");
  EXPECT_NE(message_of([] { choice_list("forcin"); }).find("did you mean 'forcing'?"), std::string::npos);
}

TEST(Choice, KeysAreUniqueAndEveryTableHasDescriptions) {
  std::set<std::string> keys;
  for (const auto& c : choice_lists()) {
    EXPECT_TRUE(keys.insert(c.key).second) << c.key;
    EXPECT_GE(c.entries.size(), 2u) << c.key;
    for (const auto& [name, description] : c.entries) EXPECT_FALSE(description.empty()) << c.key << " " << name;
  }
}

TEST(Choice, ConfigurationKeysTakeTheTablesNames) {
  for (const auto& [key, table] : config_choices()) {
    if (key.rfind("sweep.axes.", 0) == 0 || key.rfind("uq.inputs.", 0) == 0) continue;  // array-of-table keys
    const auto dot = key.find('.');
    for (const auto& name : choice_list(table).names()) {
      Config c;
      EXPECT_NO_THROW(apply_override(c, key + "=" + name)) << key << " " << name;
    }
    Config c;
    const std::string override = key + "=nonsense";  // (a lambda may not capture a structured binding in C++17)
    const std::string e = message_of([&] { apply_override(c, override); });
    EXPECT_NE(e.find(key.substr(0, dot) + "." + key.substr(dot + 1) + " = 'nonsense' is not one of"), std::string::npos) << e;
  }
}
