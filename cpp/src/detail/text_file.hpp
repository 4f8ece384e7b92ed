#pragma once
// Reading outside text files with the checks every reader needs: a path with a NUL byte or
// naming a directory is refused (an ifstream would read the part before the NUL, or read a
// directory as an empty file), and at most max_bytes are read (a /dev/zero or a huge file
// stops at the limit instead of growing without bound). Messages name `what` and the path.
#include <cstddef>
#include <string>

namespace dipte::detail {

std::string read_text_file(const std::string& path, std::size_t max_bytes, const std::string& what);

// The same for inputs that can be large (meshes): the path must name a regular file (after
// symbolic links: not a device such as /dev/zero, not a FIFO) of at most max_bytes, both
// checked before a byte is read; the reading checks for an interruption every MiB.
std::string read_regular_file(const std::string& path, std::size_t max_bytes, const std::string& what);

}  // namespace dipte::detail
