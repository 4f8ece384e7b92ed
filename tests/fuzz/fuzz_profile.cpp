// The density-profile parser on arbitrary bytes: it returns a valid profile or throws
// dipte::InputError, and never crashes, leaks or reads out of bounds. A parsed profile is
// also evaluated inside its table (interpolation on whatever nodes were accepted).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dipte/atmosphere.hpp"
#include "dipte/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (auto interpolation : {dipte::Interpolation::pchip, dipte::Interpolation::linear}) {
    try {
      const dipte::DensityProfile p = dipte::DensityProfile::from_text(text, "fuzz", interpolation);
      const double lo = p.min_altitude(), hi = p.max_altitude();
      for (int i = 0; i <= 8; ++i) {
        const double h = lo + (hi - lo) * i / 8;
        (void)p.density(h);
        // The optional columns, when present, interpolated too (and refused when absent).
        if (p.has_temperature()) (void)p.temperature(h);
        if (p.has_molar_mass()) (void)p.molar_mass(h);
      }
    } catch (const dipte::InputError&) {
    }
  }
  return 0;
}
