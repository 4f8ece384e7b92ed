#include "dipte/errors.hpp"

#include "detail/utf8.hpp"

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

namespace detail {

std::size_t utf8_decode(const std::string& text, std::size_t i, std::uint32_t& code) {
  const auto b = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned c = b(i);
  auto cont = [&](std::size_t k, unsigned lo = 0x80, unsigned hi = 0xBF) { return b(k) >= lo && b(k) <= hi; };
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;
  if (c < 0x80) n = 1;
  else if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) n = 3;
  else if (c == 0xED) n = 3, hi = 0x9F;  // no surrogates
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  else if (c == 0xF4) n = 4, hi = 0x8F;
  if (n == 0) return 0;
  if (n > 1 && !cont(i + 1, lo, hi)) return 0;
  for (std::size_t k = 2; k < n; ++k) if (!cont(i + k)) return 0;
  static const unsigned mask[5] = {0, 0x7F, 0x1F, 0x0F, 0x07};
  code = c & mask[n];
  for (std::size_t k = 1; k < n; ++k) code = (code << 6) | (b(i + k) & 0x3F);
  return n;
}

}  // namespace detail

std::string printable(const std::string& text, std::size_t max_length) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max_length;) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::uint32_t code;
    const std::size_t n = detail::utf8_decode(text, i, code);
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
