#pragma once
// UTF-8 well-formedness, in one place for every reader of outside text (messages, the
// configuration's ASCII pass, TOML string escapes).
#include <cstddef>
#include <cstdint>
#include <string>

namespace dipte::detail {

// Length of the well-formed UTF-8 sequence at text[i] (1 for ASCII) and its code point;
// 0 for a byte that starts no such sequence (overlongs, surrogates, > U+10FFFF, truncated).
std::size_t utf8_decode(const std::string& text, std::size_t i, std::uint32_t& code);

}  // namespace dipte::detail
