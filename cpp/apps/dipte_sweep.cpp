// dipte_sweep: a DiPTE stability chart from a TOML configuration, without Python.
// Exit codes: 0 done, 1 error, 2 usage, 130 interrupted (SIGINT), 143 terminated (SIGTERM);
// on a signal nothing is written.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "dipte/chart_io.hpp"
#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/sweep.hpp"

namespace {

volatile std::sig_atomic_t interrupted = 0;  // the signal number
// The first signal asks the sweep to stop (it checks between blocks of cells); a second one
// ends the process at once, as without a handler.
void on_signal(int signal) {
  if (interrupted != 0) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
  interrupted = signal;
}

void usage(std::FILE* out) {
  std::fprintf(out,
      "usage: dipte_sweep [CONFIG.toml] [--set SECTION.KEY=VALUE]... [--csv PATH] [--npz PATH]\n"
      "                   [--threads N] [--quiet] [--print-config] [--help]\n\n"
      "Computes the Floquet stability chart of the DiPTE pitch equation over the axes of\n"
      "[[sweep.axes]] (default: C_ma in [-10, 0] x w = C_mq + C_madot in [-50, 0], 101 x 101)\n"
      "and writes it as CSV and NumPy .npz (atomically). Without CONFIG the DiPTE defaults apply.\n\n"
      "options:\n"
      "  --set K=V        override one key (V in TOML syntax; bare words are strings)\n"
      "  --csv PATH       write the chart as CSV (same as --set output.csv=PATH)\n"
      "  --npz PATH       write the chart as .npz (same as --set output.npz=PATH)\n"
      "  --threads N      OpenMP threads, 0 for all (same as --set sweep.threads=N)\n"
      "  --quiet          no progress on stderr\n"
      "  --print-config   print the effective configuration as TOML and exit\n"
      "  --help           this text\n\n"
      "When no output is configured, dipte-chart.csv and dipte-chart.npz are written here.\n\n"
      "configuration keys:\n");
  for (const auto& [key, help] : dipte::config_keys()) std::fprintf(out, "  %-28s %s\n", key.c_str(), help.c_str());
}

// Fails early, before any computation, if `path` cannot be written: not a directory, in a
// folder that exists and is writable. (Nothing is created or removed to find out.)
void require_writable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw dipte::InputError("output '" + dipte::printable(path) + "' is a directory");
  const fs::path parent = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  if (!fs::is_directory(parent, ec) || ::access(parent.c_str(), W_OK | X_OK) != 0) {
    throw dipte::InputError("cannot write output '" + dipte::printable(path) + "': folder '" +
                            dipte::printable(parent.string()) + "' does not exist or is not writable");
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_signal);  // before any work: a signal during set-up counts too
  std::signal(SIGTERM, on_signal);
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string config_path, csv_path, npz_path;  // --csv / --npz: paths as given, not TOML
  std::vector<std::string> overrides;
  bool quiet = false, print_config = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "dipte_sweep: %s needs a value\n", name);
        std::exit(2);
      }
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (a == "--set") {
      overrides.push_back(value("--set"));
    } else if (a == "--csv") {
      csv_path = value("--csv");
    } else if (a == "--npz") {
      npz_path = value("--npz");
    } else if (a == "--threads") {
      overrides.push_back("sweep.threads=" + value("--threads"));
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a == "--print-config") {
      print_config = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "dipte_sweep: unknown option '%s' (see --help)\n", a.c_str());
      return 2;
    } else if (config_path.empty()) {
      config_path = a;
    } else {
      std::fprintf(stderr, "dipte_sweep: more than one configuration file ('%s', '%s')\n", config_path.c_str(), a.c_str());
      return 2;
    }
  }
  try {
    dipte::Config config = config_path.empty() ? dipte::Config{} : dipte::load_config(config_path);
    for (const auto& o : overrides) dipte::apply_override(config, o);
    if (!csv_path.empty()) config.csv = csv_path;
    if (!npz_path.empty()) config.npz = npz_path;
    if (!config.csv.empty() && !config.npz.empty() &&
        std::filesystem::weakly_canonical(config.csv) == std::filesystem::weakly_canonical(config.npz)) {
      throw dipte::InputError("the CSV and the .npz output are the same file '" + dipte::printable(config.csv) + "'");
    }
    if (print_config) {
      std::cout << dipte::to_toml(config);
      return 0;
    }
    if (config.csv.empty() && config.npz.empty()) config.csv = "dipte-chart.csv", config.npz = "dipte-chart.npz";
    const dipte::DipteChartSpec spec = dipte::chart_spec(config);
    for (const auto& p : {config.csv, config.npz}) if (!p.empty()) require_writable(p);
    // As the Python layer: a bar redrawn in place on a terminal, a line every 5 s in a log.
    const bool tty = ::isatty(::fileno(stderr)) != 0;
    const auto start = std::chrono::steady_clock::now();
    auto last_line = start;
    const dipte::SweepProgress progress = [&](std::size_t done, std::size_t total) {
      const auto now = std::chrono::steady_clock::now();
      if (quiet || (!tty && now - last_line < std::chrono::seconds(5))) return interrupted == 0;
      last_line = now;
      const double fraction = total ? static_cast<double>(done) / total : 1.0;
      const std::string bar = std::string(static_cast<std::size_t>(30 * fraction), '#') +
                              std::string(30 - static_cast<std::size_t>(30 * fraction), '-');
      std::fprintf(stderr, "%sdipte_sweep [%s] %5.1f %% of %zu cells, %.1f s%s", tty ? "\r" : "", bar.c_str(),
                   100 * fraction, total, std::chrono::duration<double>(now - start).count(), tty ? " " : "\n");
      return interrupted == 0;
    };
    const dipte::ChartResult chart = dipte::sweep_dipte(spec, progress);
    if (!quiet) {
      std::fprintf(stderr, "%sdipte_sweep: %zu cells in %.2f s (%.2f us per cell, %d threads, %ld steps per orbit)\n",
                   tty ? "\r" : "", chart.cells(), chart.seconds, 1e6 * chart.seconds / chart.cells(), chart.threads,
                   chart.steps_per_period);
    }
    if (interrupted != 0) throw dipte::Cancelled("signal after the sweep");  // nothing written
    if (!config.csv.empty()) dipte::write_chart_csv(chart, config.csv);
    if (!config.npz.empty()) dipte::write_chart_npz(chart, config.npz);
    if (!quiet) {
      for (const auto& p : {config.csv, config.npz}) if (!p.empty()) std::fprintf(stderr, "dipte_sweep: wrote %s\n", p.c_str());
    }
    return 0;
  } catch (const dipte::Cancelled&) {
    const bool term = interrupted == SIGTERM;
    std::fprintf(stderr, "\ndipte_sweep: %s; no output written\n", term ? "terminated" : "interrupted");
    return term ? 143 : 130;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dipte_sweep: error: %s\n", e.what());
    return 1;
  }
}
