#pragma once
// The density profiles compiled into the library (generated from data/ by CMake).
#include <vector>

namespace dipte::detail {

struct EmbeddedProfile {
  const char* name;  // "mean", "low", "high"
  const char* file;  // the data/ file it was read from
  const char* text;  // its contents
};

const std::vector<EmbeddedProfile>& embedded_profiles();

}  // namespace dipte::detail
