// The 4-column density profile (altitude_km, density, temperature_k, molar_mass_kg_mol) on
// arbitrary numbers: the input is read as rows of four doubles, written as the text of a
// profile file (17 significant digits, so the parser sees exactly those values), and parsed.
// The byte-level target (fuzz_profile) mutates the text; this one reaches every double (tiny,
// huge, subnormal, NaN, infinite, negative zero) in each column. A profile either is refused
// with dipte::InputError or holds only values in the documented ranges, and then its
// interpolated temperature and molar mass stay inside them too (both interpolations).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "dipte/atmosphere.hpp"
#include "dipte/errors.hpp"

namespace {

void require(bool ok, const char* what, double value) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_profile_columns: %s, got %.17g\n", what, value);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::size_t rows = size / (4 * sizeof(double));
  if (rows == 0 || rows > 64) return 0;
  std::string text;
  char cell[40];
  for (std::size_t r = 0; r < rows; ++r) {
    for (int c = 0; c < 4; ++c) {
      double x;
      std::memcpy(&x, data + (4 * r + c) * sizeof(double), sizeof x);
      std::snprintf(cell, sizeof cell, c < 3 ? "%.17g " : "%.17g\n", x);
      text += cell;
    }
  }
  for (auto interpolation : {dipte::Interpolation::pchip, dipte::Interpolation::linear}) {
    try {
      const dipte::DensityProfile p = dipte::DensityProfile::from_text(text, "fuzz", interpolation);
      for (std::size_t i = 0; i < p.altitudes().size(); ++i) {
        require(p.temperatures()[i] >= dipte::min_gas_temperature && p.temperatures()[i] <= dipte::max_gas_temperature,
                "an accepted temperature outside the range", p.temperatures()[i]);
        require(p.molar_masses()[i] >= dipte::min_molar_mass && p.molar_masses()[i] < dipte::max_molar_mass,
                "an accepted molar mass outside the range", p.molar_masses()[i]);
      }
      const double lo = p.min_altitude(), hi = p.max_altitude();
      for (int i = 0; i <= 8; ++i) {
        const double h = lo + (hi - lo) * i / 8;
        const double t = p.temperature(h), m = p.molar_mass(h);
        require(std::isfinite(p.density(h)) && p.density(h) > 0, "a density not finite and > 0", p.density(h));
        // Both interpolations stay between their nodes' values (PCHIP preserves monotony), up to
        // the rounding of the Hermite form: 1e-12 relative.
        require(t >= dipte::min_gas_temperature * (1 - 1e-12) && t <= dipte::max_gas_temperature * (1 + 1e-12),
                "an interpolated temperature outside the range", t);
        require(m >= dipte::min_molar_mass * (1 - 1e-12) && m <= dipte::max_molar_mass * (1 + 1e-12),
                "an interpolated molar mass outside the range", m);
      }
    } catch (const dipte::InputError&) {
    }
  }
  return 0;
}
