#include "detail/text_file.hpp"

#include <filesystem>
#include <fstream>

#include "dipte/errors.hpp"

namespace dipte::detail {

std::string read_text_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
  const std::string shown = "'" + printable(path) + "'";
  if (path.find('\0') != std::string::npos) throw InputError(what + " path " + shown + " contains a NUL byte");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(what + " " + shown + " is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open " + what + " " + shown);
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw InputError(what + " " + shown + " is larger than " + std::to_string(max_bytes >> 20) +
                       " MiB (the most dipte reads)");
    }
  }
  if (in.bad()) throw InputError("cannot read " + what + " " + shown);
  return text;
}

}  // namespace dipte::detail
