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

namespace {

// Length of a well-formed multi-byte UTF-8 sequence at text[i] (0: not one).
std::size_t utf8_sequence(const std::string& text, std::size_t i) {
  const auto b = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned c = b(i);
  auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) { return b(k) >= lo && b(k) <= hi; };
  if (c >= 0xC2 && c <= 0xDF) return cont(i + 1) ? 2 : 0;
  if (c == 0xE0) return cont(i + 1, 0xA0) && cont(i + 2) ? 3 : 0;
  if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) return cont(i + 1) && cont(i + 2) ? 3 : 0;
  if (c == 0xED) return cont(i + 1, 0x80, 0x9F) && cont(i + 2) ? 3 : 0;
  if (c == 0xF0) return cont(i + 1, 0x90) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  if (c >= 0xF1 && c <= 0xF3) return cont(i + 1) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  if (c == 0xF4) return cont(i + 1, 0x80, 0x8F) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  return 0;
}

}  // namespace

std::string printable(const std::string& text, std::size_t max_length) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max_length;) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = c >= 0x80 ? utf8_sequence(text, i) : 1;
    if (c < 0x20 || c == 0x7f || n == 0) {  // control bytes and bytes of invalid UTF-8 (Latin-1, say)
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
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
