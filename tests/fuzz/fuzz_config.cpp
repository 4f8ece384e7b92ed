// The configuration parser on arbitrary bytes, then an override built from the same bytes:
// a valid Config or dipte::InputError, never a crash. A parsed configuration is written back
// as TOML and must parse again to the same text (the round trip the report relies on).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "dipte/config.hpp"
#include "dipte/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dipte::Config c;
  try {
    c = dipte::parse_config(text, "fuzz.toml");
  } catch (const dipte::InputError&) {
    c = dipte::Config{};  // refused: the round trip below runs on the defaults
  }
  // What to_toml writes must parse back to the same configuration: any error here is a bug.
  const std::string again = dipte::to_toml(c);
  try {
    if (dipte::to_toml(dipte::parse_config(again, "round trip")) != again) std::abort();
  } catch (const dipte::InputError&) {
    std::abort();
  }
  try {
    dipte::Config c;
    dipte::apply_override(c, text);
  } catch (const dipte::InputError&) {
  }
  return 0;
}
