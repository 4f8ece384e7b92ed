#include "detail/text_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"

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

std::string read_regular_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
  const std::string shown = "'" + printable(path) + "'";
  if (path.find('\0') != std::string::npos) throw InputError(what + " path " + shown + " contains a NUL byte");
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows symbolic links
  if (!fs::exists(status)) throw InputError("cannot open " + what + " " + shown + " (no such file)");
  if (fs::is_directory(status)) throw InputError(what + " " + shown + " is a directory, not a file");
  if (!fs::is_regular_file(status)) {
    const char* kind = fs::is_character_file(status) ? "a character device"
                       : fs::is_block_file(status)   ? "a block device"
                       : fs::is_fifo(status)         ? "a FIFO"
                       : fs::is_socket(status)       ? "a socket"
                                                     : "not a regular file";
    throw InputError(what + " " + shown + " is " + kind + ", not a regular file");
  }
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError("cannot read " + what + " " + shown + ": " + ec.message());
  if (size > max_bytes) {
    throw InputError(what + " " + shown + " has " + std::to_string(size) + " bytes, more than " +
                     std::to_string(max_bytes) + " (the most dipte reads)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open " + what + " " + shown);
  std::string text(static_cast<std::size_t>(size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    check_interrupt("reading");
    const std::size_t step = std::min<std::size_t>(text.size() - done, std::size_t(1) << 20);
    in.read(&text[done], static_cast<std::streamsize>(step));
    done += static_cast<std::size_t>(in.gcount());
    if (in.gcount() == 0) break;
  }
  // A file that changed size while being read: what was read, or an error if it shrank.
  if (done != text.size() || in.bad()) throw InputError("cannot read " + what + " " + shown + " (it changed while read)");
  return text;
}

}  // namespace dipte::detail
