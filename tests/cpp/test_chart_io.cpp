// The atomic writer of chart files (cpp/src/chart_io.cpp): it replaces only regular files,
// names the path and what failed on every error, and never leaves its temporary file.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dipte/chart_io.hpp"
#include "dipte/errors.hpp"

namespace fs = std::filesystem;
using dipte::InputError;

namespace {

// A fresh empty folder per test.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dipte_chart_io_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

std::string message_of(const std::string& path, const std::string& data) {
  try {
    dipte::write_file_atomically(path, data);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(ChartIo, ReplacesARegularFileAtomically) {
  const fs::path dir = scratch("regular");
  const std::string path = (dir / "a.csv").string();
  dipte::write_file_atomically(path, "old\n");
  dipte::write_file_atomically(path, "new\n");
  EXPECT_EQ(read(path), "new\n");
  EXPECT_EQ(entries(dir), 1u);  // no temporary file left
  fs::remove_all(dir);
}

TEST(ChartIo, RefusesAFifoAndAFolderNamingThePath) {
  const fs::path dir = scratch("fifo");
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string m = message_of(fifo.string(), "data");
  EXPECT_NE(m.find("'" + fifo.string() + "' is a FIFO (named pipe), not a regular file"), std::string::npos) << m;
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));  // still the FIFO, not replaced
  // A symbolic link to it is followed: refused the same way, the link kept.
  const fs::path link = dir / "link";
  fs::create_symlink(fifo, link);
  m = message_of(link.string(), "data");
  EXPECT_NE(m.find("is a FIFO"), std::string::npos) << m;
  EXPECT_TRUE(fs::is_symlink(link));
  fs::create_directory(dir / "folder");
  m = message_of((dir / "folder").string(), "data");
  EXPECT_NE(m.find("folder' is a directory, not a regular file"), std::string::npos) << m;
  EXPECT_EQ(entries(dir), 3u);  // nothing else written
  fs::remove_all(dir);
}

TEST(ChartIo, RefusesACharacterDevice) {
  // A null device of our own (mknod needs root), not /dev/null: a regression must not be
  // able to replace the system's device.
  if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
  const fs::path dir = scratch("device");
  const fs::path null = dir / "mynull";
  ASSERT_EQ(::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
  const std::string m = message_of(null.string(), "data");
  EXPECT_NE(m.find("output '" + null.string() + "' is a character device, not a regular file"), std::string::npos)
      << m;
  struct stat st {};
  ASSERT_EQ(::stat(null.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(ChartIo, AMissingFolderIsNamed) {
  const fs::path dir = scratch("missing");
  const std::string path = (dir / "no" / "a.csv").string();
  const std::string m = message_of(path, "data");
  EXPECT_NE(m.find("cannot write '" + path + "': cannot create a temporary file in '" + (dir / "no").string() +
                   "': No such file or directory"),
            std::string::npos)
      << m;
  fs::remove_all(dir);
}

TEST(ChartIo, PastTheFileSizeLimitTheWriteFailsNamingThePath) {
  // As dipte_sweep: SIGXFSZ ignored, so the write returns EFBIG instead of killing us.
  const fs::path dir = scratch("fsize");
  const std::string path = (dir / "big.csv").string();
  dipte::write_file_atomically(path, "earlier good output\n");
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string m = message_of(path, std::string(100000, 'x'));
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(m.find("cannot write '" + path + "': writing 100000 bytes failed after 1000: File too large"),
            std::string::npos)
      << m;
  EXPECT_EQ(read(path), "earlier good output\n");  // untouched
  EXPECT_EQ(entries(dir), 1u);                      // the temporary file removed
  fs::remove_all(dir);
}

TEST(ChartIo, SameFileByPathAndByInode) {
  const fs::path dir = scratch("same");
  const fs::path a = dir / "a.csv";
  dipte::write_file_atomically(a.string(), "x");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  EXPECT_TRUE(dipte::same_file("./a.csv", "a.csv"));
  EXPECT_TRUE(dipte::same_file(a.string(), "a.csv"));          // absolute and relative
  EXPECT_TRUE(dipte::same_file("sub/../a.csv", "a.csv"));      // through a missing folder
  EXPECT_TRUE(dipte::same_file("./new.npz", "new.npz"));       // neither exists yet
  fs::create_symlink(a, dir / "link.csv");
  EXPECT_TRUE(dipte::same_file("link.csv", "a.csv"));
  fs::create_hard_link(a, dir / "hard.csv");
  EXPECT_TRUE(dipte::same_file("hard.csv", "a.csv"));
  EXPECT_FALSE(dipte::same_file("a.csv", "b.csv"));
  fs::current_path(cwd);
  fs::remove_all(dir);
}

TEST(ChartIo, RollYawFieldsAreWrittenAfterPitchsAndRefusedWhenNotOnePerCell) {
  // A hand-made 1 x 2 chart with the roll-yaw fields: the CSV's header, legend and rows hold
  // them (read back here as text); the npz holds their arrays. Without them the files are as before.
  dipte::ChartResult r;
  r.axes = {{"cma", {-2, -1}}};
  r.shape = {2};
  r.phi = {0.5, 1.5}, r.rotation_number = {0.3, 1}, r.damped_spectral_radius = {0.9, 1.1};
  r.error_estimate = {1e-9, 2e-9}, r.hill_class = {0, 1}, r.lyapunov = {1, 0};
  const fs::path dir = scratch("roll_yaw");
  dipte::write_chart_csv(r, (dir / "plain.csv").string());
  EXPECT_EQ(read(dir / "plain.csv").find("roll_yaw"), std::string::npos);
  r.roll_yaw_class = {2, -1}, r.roll_yaw_spectral_radius = {1.25, std::nan("")}, r.roll_yaw_error_estimate = {3e-10, std::nan("")};
  dipte::write_chart_csv(r, (dir / "chart.csv").string());
  const std::string text = read(dir / "chart.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "cma,phi,rotation_number,damped_spectral_radius,error_estimate,hill_class,lyapunov,roll_yaw_class,"
            "roll_yaw_spectral_radius,roll_yaw_error_estimate");
  EXPECT_NE(text.find(std::string("# ") + dipte::roll_yaw_class_legend()), std::string::npos);
  EXPECT_NE(text.find(",0,1,2,1.25,"), std::string::npos) << text;
  EXPECT_NE(text.find(",-1,nan,nan\n"), std::string::npos) << text;
  dipte::write_chart_npz(r, (dir / "chart.npz").string());
  const std::string zip = read(dir / "chart.npz");
  for (const char* name : {"roll_yaw_class.npy", "roll_yaw_spectral_radius.npy", "roll_yaw_error_estimate.npy"}) {
    EXPECT_NE(zip.find(name), std::string::npos) << name;
  }
  r.roll_yaw_error_estimate.pop_back();
  try {
    dipte::write_chart_npz(r, (dir / "bad.npz").string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one per cell"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "bad.npz"));
  fs::remove_all(dir);
}

// The legends are made from the classes' choice tables; what chart files have always said the
// codes mean (docs/charts.md) is the check that the tables' order is the enums' values.
TEST(ChartIo, ClassLegendsComeFromTheChoiceTablesAndSayWhatTheFilesAlwaysSaid) {
  EXPECT_EQ(dipte::hill_class_legend(), "hill_class: 0 stable, 1 unstable, 2 period doubling, 3 boundary");
  EXPECT_EQ(dipte::roll_yaw_class_legend(),
            "roll_yaw_class: 0 stable, 1 neutral, 2 unstable, 3 asymptotically stable, 4 boundary, "
            "-1 no periodic reference");
}
