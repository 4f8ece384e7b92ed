// dipte_sweep: a DiPTE stability chart from a TOML configuration, without Python.
// Exit codes: 0 done, 1 error, 2 usage (also two outputs naming one file), 130 interrupted
// (SIGINT), 143 terminated (SIGTERM); on a signal nothing is written.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dipte/chart_io.hpp"
#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/parameters.hpp"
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

// What --help prints after CLI11's option list: what the program does and every key.
std::string help_footer() {
  std::string out =
      "Computes the Floquet stability chart of the DiPTE pitch equation over the axes of\n"
      "[[sweep.axes]] (default: C_ma in [-10, 0] x w = C_mq + C_madot in [-50, 0], 101 x 101)\n"
      "and writes it as CSV and NumPy .npz (atomically). Without CONFIG the DiPTE defaults apply.\n"
      "Options take their value as the next word or after '=' (--csv=out.csv). --set and\n"
      "--threads apply after CONFIG in command-line order, then the last --csv and --npz.\n"
      "When no output is configured, dipte-chart.csv and dipte-chart.npz are written here.\n"
      "Per cell: phi, rotation_number (rho, half-turns per orbit), damped_spectral_radius,\n"
      "error_estimate, hill_class (0 stable, 1 unstable,\n"
      "2 period doubling, 3 boundary) and lyapunov (1: Lyapunov's criterion holds); docs/charts.md.\n"
      "Exit codes: 0 done, 1 error, 2 usage, 130 interrupted (SIGINT), 143 terminated (SIGTERM).\n\n"
      "configuration keys:\n";
  for (const auto& key_help : dipte::config_keys()) {
    char line[64];
    std::snprintf(line, sizeof line, "  %-28s ", key_help.first.c_str());
    out += line + key_help.second + "\n";
  }
  return out;
}

// Fails early, before any computation, if `path` cannot be written: not a directory, in a
// folder that exists and is writable. (Nothing is created or removed to find out.)
void require_writable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  dipte::check_output_path(path);  // a directory, a device, a FIFO or a socket is refused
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
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG, reported naming the file
  // with the temporary file removed, instead of the signal ending the process and leaving it.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"dipte_sweep: a DiPTE stability chart from a TOML configuration, without Python.", "dipte_sweep"};
  app.set_version_flag("--version", std::string("dipte_sweep ") + DIPTE_VERSION);
  app.footer(help_footer());
  std::string config_path;
  std::vector<std::string> set_values, csv_values, npz_values, thread_values;
  bool quiet = false, print_config = false;
  app.add_option("CONFIG", config_path, "TOML configuration (default: the embedded DiPTE defaults)");
  // Each occurrence takes exactly one value (no `--set a b`) and every occurrence is kept.
  const auto one_each = [](CLI::Option* o) {
    return o->allow_extra_args(false)->expected(1)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  };
  CLI::Option* set_opt = one_each(app.add_option(
      "--set", set_values, "override one key, SECTION.KEY=VALUE (VALUE in TOML syntax; bare words are strings)"));
  CLI::Option* csv_opt = one_each(app.add_option(
      "--csv", csv_values, "write the chart as CSV to PATH, taken as it is (same as output.csv)"));
  CLI::Option* npz_opt = one_each(app.add_option(
      "--npz", npz_values, "write the chart as .npz to PATH, taken as it is (same as output.npz)"));
  CLI::Option* threads_opt = one_each(app.add_option(
      "--threads", thread_values, "OpenMP threads, 0 for all (same as --set sweep.threads=N)"));
  set_opt->type_name("SECTION.KEY=VALUE"), csv_opt->type_name("PATH"), npz_opt->type_name("PATH");
  threads_opt->type_name("N");
  // Flags take no value: `--quiet=no` is a usage error, not a switch.
  app.add_flag("--quiet", quiet, "no progress on stderr")->disable_flag_override();
  app.add_flag("--print-config", print_config, "print the effective configuration as TOML and exit")
      ->disable_flag_override();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << app.version() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    // An unknown option gets the nearest valid one, as unknown configuration keys do.
    const std::vector<std::string> options{"--help", "--version", "--set", "--csv", "--npz", "--threads",
                                           "--quiet", "--print-config"};
    std::string hint;
    for (int i = 1; i < argc && hint.empty(); ++i) {
      const std::string word = std::string(argv[i]).substr(0, std::string(argv[i]).find('='));
      if (word.rfind("--", 0) == 0 && std::find(options.begin(), options.end(), word) == options.end()) {
        hint = "; did you mean '" + dipte::nearest_name(word, options) + "'?";
      }
    }
    std::fprintf(stderr, "dipte_sweep: %s%s (see --help)\n", e.what(), hint.c_str());
    return 2;
  }
  // --set and --threads apply in the order given (the last of `--threads 2 --set
  // sweep.threads=1` wins), then the last --csv and --npz.
  std::vector<std::string> overrides;
  {
    std::size_t n_set = 0, n_threads = 0;
    for (const CLI::Option* o : app.parse_order()) {
      if (o == set_opt) overrides.push_back(set_values.at(n_set++));
      if (o == threads_opt) overrides.push_back("sweep.threads=" + thread_values.at(n_threads++));
    }
  }
  try {
    dipte::Config config = config_path.empty() ? dipte::Config{} : dipte::load_config(config_path);
    for (const auto& o : overrides) dipte::apply_override(config, o);
    if (!csv_values.empty()) config.csv = csv_values.back();  // paths as given, not TOML
    if (!npz_values.empty()) config.npz = npz_values.back();
    if (!config.csv.empty() && !config.npz.empty() && dipte::same_file(config.csv, config.npz)) {
      // A usage error (exit 2), before any computation: one output would replace the other.
      std::fprintf(stderr, "dipte_sweep: error: %s '%s' and %s '%s' are the same file: name two different paths\n",
                   csv_values.empty() ? "output.csv" : "--csv", dipte::printable(config.csv).c_str(),
                   npz_values.empty() ? "output.npz" : "--npz", dipte::printable(config.npz).c_str());
      return 2;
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
      if (quiet || (!tty && now - last_line < std::chrono::seconds(5))) return true;
      last_line = now;
      const double fraction = total ? static_cast<double>(done) / total : 1.0;
      const std::string bar = std::string(static_cast<std::size_t>(30 * fraction), '#') +
                              std::string(30 - static_cast<std::size_t>(30 * fraction), '-');
      std::fprintf(stderr, "%sdipte_sweep [%s] %5.1f %% of %zu cells, %.1f s%s", tty ? "\r" : "", bar.c_str(),
                   100 * fraction, total, std::chrono::duration<double>(now - start).count(), tty ? " " : "\n");
      return true;
    };
    // Every long loop of the engine (the sweep, a fit source's fits) stops at its next check.
    const dipte::InterruptScope stop_on_signal([] { return interrupted == 0; });
    const dipte::ChartResult chart = dipte::sweep_dipte(spec, progress);
    if (!quiet) {
      std::fprintf(stderr, "%sdipte_sweep: %zu cells in %.2f s (%.2f us per cell, %d threads, %ld steps per orbit)\n",
                   tty ? "\r" : "", chart.cells(), chart.seconds, 1e6 * chart.seconds / chart.cells(), chart.threads,
                   chart.steps_per_period);
      if (!chart.roll_yaw_class.empty()) {  // sweep.roll_yaw = true: the verdict's share of cells
        std::size_t stable = 0, unstable = 0;
        for (auto c : chart.roll_yaw_class) stable += c == 0 || c == 3, unstable += c == 2;
        std::fprintf(stderr, "dipte_sweep: roll-yaw (about the %s): %zu stable or asymptotically stable, %zu unstable of %zu cells\n",
                     spec.roll_yaw_reference == "alpha_zero" ? "alpha = 0" : "periodic motion", stable, unstable,
                     chart.cells());
      }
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
