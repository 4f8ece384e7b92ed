#include "dipte/chart_io.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "dipte/errors.hpp"
#include "dipte/roll_yaw.hpp"

namespace dipte {

namespace {

// "field: 0 name, 1 name, ..." in the table's order, its names with underscores read as spaces.
template <class E>
std::string class_legend(const std::string& field, const ChoiceTable<E>& table) {
  std::string out = field + ":";
  const char* separator = " ";
  for (const auto& c : table.entries()) {
    std::string name = c.name;
    std::replace(name.begin(), name.end(), '_', ' ');
    out += separator + std::to_string(static_cast<int>(c.value)) + " " + name;
    separator = ", ";
  }
  return out;
}

}  // namespace

std::string hill_class_legend() { return class_legend("hill_class", stability_class_choices()); }

std::string roll_yaw_class_legend() {
  return class_legend("roll_yaw_class", roll_yaw_class_choices()) + ", -1 no periodic reference";
}


namespace {

// What a non-regular file is, for the messages; nullptr for a regular file.
const char* non_regular_kind(mode_t mode) {
  if (S_ISREG(mode)) return nullptr;
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string errno_text(int error) {
  return std::string(std::strerror(error)) + (error == EFBIG ? " (past the file-size limit, ulimit -f?)" : "");
}

}  // namespace

void check_output_path(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // no file (or a dangling link): it is created
  if (const char* kind = non_regular_kind(st.st_mode)) {
    throw InputError("output '" + printable(path) + "' is " + kind +
                     ", not a regular file: dipte writes outputs only as regular files (it never replaces nor "
                     "writes into a device, FIFO, socket or folder); name a file");
  }
}

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ea), ea), cb = fs::weakly_canonical(fs::absolute(b, eb), eb);
  if (!ea && !eb && ca == cb) return true;
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void write_file_atomically(const std::string& path, const std::string& data) {
  check_output_path(path);
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string tmp = dir + "/." + name + ".XXXXXX";
  const std::string target = "cannot write '" + printable(path) + "': ";
  const int fd = mkstemp(tmp.data());
  if (fd < 0) {
    throw InputError(target + "cannot create a temporary file in '" + printable(dir) + "': " + errno_text(errno));
  }
  auto fail = [&](const std::string& what, int error) {
    ::close(fd);
    std::remove(tmp.c_str());
    throw InputError(target + what + errno_text(error));
  };
  ::fchmod(fd, 0644);  // mkstemp makes 0600; chart files are ordinary user files
  std::size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("writing " + std::to_string(data.size()) + " bytes failed after " + std::to_string(written) + ": ",
                     n < 0 ? errno : ENOSPC);
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("flushing it to disk failed: ", errno);
  if (::close(fd) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    throw InputError(target + "closing it failed: " + errno_text(error));
  }
  try {
    check_output_path(path);  // it may have appeared meanwhile: still never replace a device
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    throw InputError(target + "renaming its temporary file into place failed: " + errno_text(error));
  }
}

namespace {

std::uint32_t crc32(const std::string& data) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : data) c = table[(c ^ b) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void put16(std::string& s, std::uint16_t v) { s += char(v & 0xFF), s += char(v >> 8); }
void put32(std::string& s, std::uint32_t v) { for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 0xFF); }

// A .npy file (format 1.0): magic, header dict padded to a multiple of 64, raw data.
std::string npy(const std::string& descr, const std::vector<std::size_t>& shape, const void* data, std::size_t bytes) {
  std::string dims;
  for (std::size_t i = 0; i < shape.size(); ++i) dims += std::to_string(shape[i]) + (shape.size() == 1 ? "," : (i + 1 < shape.size() ? ", " : ""));
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + dims + "), }";
  const std::size_t total = 10 + header.size() + 1;
  header += std::string((64 - total % 64) % 64, ' ') + "\n";
  std::string out = "\x93NUMPY";
  out += char(1), out += char(0);
  put16(out, static_cast<std::uint16_t>(header.size()));
  out += header;
  out.append(static_cast<const char*>(data), bytes);
  return out;
}

// A NumPy unicode array ('<U n', UTF-32 little endian) of ASCII strings.
std::string npy_strings(const std::vector<std::string>& items, bool scalar) {
  std::size_t width = 1;
  for (const auto& s : items) width = std::max(width, s.size());
  std::string data;
  for (const auto& s : items) {
    for (std::size_t i = 0; i < width; ++i) put32(data, i < s.size() ? static_cast<unsigned char>(s[i]) : 0);
  }
  const std::vector<std::size_t> shape = scalar ? std::vector<std::size_t>{} : std::vector<std::size_t>{items.size()};
  return npy("<U" + std::to_string(width), shape, data.data(), data.size());
}

// An uncompressed ("stored") zip archive, as numpy.savez writes.
std::string zip(const std::vector<std::pair<std::string, std::string>>& files) {
  std::string out, directory;
  for (const auto& file : files) {
    const std::string& name = file.first;  // references, not bindings: the lambda below uses them (C++17)
    const std::string& data = file.second;
    if (data.size() >= 0xFFFFFFFFu) throw InputError("chart file entry '" + name + "' exceeds 4 GiB (no ZIP64 support)");
    const std::uint32_t crc = crc32(data), offset = static_cast<std::uint32_t>(out.size());
    auto common = [&](std::string& s) {
      put16(s, 20), put16(s, 0), put16(s, 0), put16(s, 0), put16(s, 0x21);  // version, flags, stored, time, date (1980-01-01)
      put32(s, crc), put32(s, static_cast<std::uint32_t>(data.size())), put32(s, static_cast<std::uint32_t>(data.size()));
      put16(s, static_cast<std::uint16_t>(name.size())), put16(s, 0);
    };
    put32(out, 0x04034b50);
    common(out);
    out += name + data;
    put32(directory, 0x02014b50);
    put16(directory, 20);
    common(directory);
    put16(directory, 0), put16(directory, 0), put16(directory, 0), put32(directory, 0), put32(directory, offset);
    directory += name;
  }
  const std::uint32_t start = static_cast<std::uint32_t>(out.size());
  out += directory;
  put32(out, 0x06054b50), put16(out, 0), put16(out, 0);
  put16(out, static_cast<std::uint16_t>(files.size())), put16(out, static_cast<std::uint16_t>(files.size()));
  put32(out, static_cast<std::uint32_t>(directory.size())), put32(out, start), put16(out, 0);
  return out;
}

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); out += b; }
    else out += c;
  }
  return out;
}

}  // namespace

bool has_roll_yaw(const ChartResult& r) {
  if (r.roll_yaw_class.empty()) return false;
  if (r.roll_yaw_class.size() != r.phi.size() || r.roll_yaw_spectral_radius.size() != r.phi.size() ||
      r.roll_yaw_error_estimate.size() != r.phi.size()) {
    throw InputError("chart file: the roll-yaw fields hold " + std::to_string(r.roll_yaw_class.size()) + ", " +
                     std::to_string(r.roll_yaw_spectral_radius.size()) + " and " +
                     std::to_string(r.roll_yaw_error_estimate.size()) + " values for " + std::to_string(r.phi.size()) +
                     " cells (expected one per cell each)");
  }
  return true;
}

void write_chart_npz(const ChartResult& r, const std::string& path) {
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("phi.npy", npy("<f8", r.shape, r.phi.data(), r.phi.size() * 8));
  files.emplace_back("rotation_number.npy", npy("<f8", r.shape, r.rotation_number.data(), r.phi.size() * 8));
  files.emplace_back("damped_spectral_radius.npy", npy("<f8", r.shape, r.damped_spectral_radius.data(), r.phi.size() * 8));
  files.emplace_back("error_estimate.npy", npy("<f8", r.shape, r.error_estimate.data(), r.phi.size() * 8));
  files.emplace_back("hill_class.npy", npy("|i1", r.shape, r.hill_class.data(), r.phi.size()));
  files.emplace_back("lyapunov.npy", npy("|u1", r.shape, r.lyapunov.data(), r.phi.size()));
  if (has_roll_yaw(r)) {
    files.emplace_back("roll_yaw_class.npy", npy("|i1", r.shape, r.roll_yaw_class.data(), r.phi.size()));
    files.emplace_back("roll_yaw_spectral_radius.npy",
                       npy("<f8", r.shape, r.roll_yaw_spectral_radius.data(), r.phi.size() * 8));
    files.emplace_back("roll_yaw_error_estimate.npy",
                       npy("<f8", r.shape, r.roll_yaw_error_estimate.data(), r.phi.size() * 8));
  }
  std::vector<std::string> names;
  for (const auto& a : r.axes) {
    files.emplace_back("axis_" + a.name + ".npy", npy("<f8", {a.values.size()}, a.values.data(), a.values.size() * 8));
    names.push_back(a.name);
  }
  files.emplace_back("axis_names.npy", npy_strings(names, false));
  // Numbers and booleans as JSON numbers and literals (null for a non-finite number: JSON has
  // no NaN), everything else as a string.
  std::string json = "{";
  for (std::size_t i = 0; i < r.inputs.size(); ++i) {
    const ChartInput& in = r.inputs[i];
    std::string value = "\"" + json_escape(in.text) + "\"";
    if (in.type == ChartInput::Type::boolean || in.type == ChartInput::Type::integer) value = in.text;
    if (in.type == ChartInput::Type::number) {
      // "-2" reads back as an integer in Python: a real number keeps its point ("-2.0"), as
      // Python's json writes it.
      const bool integral = in.text.find_first_of(".eE") == std::string::npos;
      value = std::isfinite(std::strtod(in.text.c_str(), nullptr)) ? in.text + (integral ? ".0" : "") : "null";
    }
    json += (i ? ", \"" : "\"") + json_escape(in.name) + "\": " + value;
  }
  files.emplace_back("inputs_json.npy", npy_strings({json + "}"}, true));
  write_file_atomically(path, zip(files));
}

void write_chart_csv(const ChartResult& r, const std::string& path) {
  // The header row first, then the inputs as '#' comments: numpy.genfromtxt(names=True) takes
  // its names from the first line, and skips comments after it (as pandas with comment='#').
  std::ostringstream out;
  for (const auto& a : r.axes) out << a.name << ",";
  const bool roll_yaw = has_roll_yaw(r);
  out << "phi,rotation_number,damped_spectral_radius,error_estimate,hill_class,lyapunov"
      << (roll_yaw ? ",roll_yaw_class,roll_yaw_spectral_radius,roll_yaw_error_estimate" : "") << "\n";
  out << "# " << hill_class_legend() << "\n";
  if (roll_yaw) out << "# " << roll_yaw_class_legend() << "\n";
  for (const auto& in : r.inputs) out << "# " << in.name << " = " << in.text << "\n";
  std::vector<std::size_t> stride(r.shape.size(), 1);
  for (std::size_t k = r.shape.size(); k-- > 1;) stride[k - 1] = stride[k] * r.shape[k];
  char buf[32];
  auto num = [&](double x) {
    if (std::isnan(x)) return std::string("nan");
    if (std::isinf(x)) return std::string(x > 0 ? "inf" : "-inf");
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return std::string(buf);
  };
  for (std::size_t cell = 0; cell < r.phi.size(); ++cell) {
    for (std::size_t k = 0; k < r.axes.size(); ++k) out << num(r.axes[k].values[(cell / stride[k]) % r.shape[k]]) << ",";
    out << num(r.phi[cell]) << "," << num(r.rotation_number[cell]) << "," << num(r.damped_spectral_radius[cell]) << "," << num(r.error_estimate[cell]) << ","
        << int(r.hill_class[cell]) << "," << int(r.lyapunov[cell]);
    if (roll_yaw) {
      out << "," << int(r.roll_yaw_class[cell]) << "," << num(r.roll_yaw_spectral_radius[cell]) << ","
          << num(r.roll_yaw_error_estimate[cell]);
    }
    out << "\n";
  }
  write_file_atomically(path, out.str());
}

}  // namespace dipte
