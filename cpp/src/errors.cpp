#include "dipte/errors.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dipte {

std::string format_value(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  // 17 significant digits round-trip; try shorter forms first for readability.
  char buf[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

std::string printable(const std::string& text, std::size_t max_length) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max_length; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > max_length) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

void require_finite(double x, const std::string& what) {
  if (!std::isfinite(x)) throw InputError(what + " must be finite, got " + format_value(x));
}

void require_positive(double x, const std::string& what) {
  require_finite(x, what);
  if (!(x > 0)) throw InputError(what + " must be > 0, got " + format_value(x));
}

}  // namespace dipte
