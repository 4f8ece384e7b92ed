#include <gtest/gtest.h>
#include <algorithm>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "dipte/chart_io.hpp"
#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/lyapunov.hpp"
#include "dipte/sweep.hpp"

using namespace dipte;

namespace {

DipteChartSpec small_chart(int n = 12) {
  DipteChartSpec s;
  s.axes = {linear_axis("cma", -6, -0.5, n), linear_axis("damping_sum", -40, -1, n / 2 + 1)};
  return s;
}

}  // namespace

TEST(Sweep, IdenticalForOneAndTwoThreads) {
  DipteChartSpec s = small_chart(20);
  s.options.threads = 1;
  const ChartResult a = sweep_dipte(s);
  s.options.threads = 2;
  const ChartResult b = sweep_dipte(s);
  EXPECT_EQ(a.phi, b.phi);  // bit for bit
  EXPECT_EQ(a.damped_spectral_radius, b.damped_spectral_radius);
  EXPECT_EQ(a.hill_class, b.hill_class);
  EXPECT_EQ(b.threads, 2);
}

// A block of a chart given the whole chart's grid bounds is the whole chart's block, bit for
// bit (docs/distributed.md); without them its grid is its own and its bits differ.
TEST(Sweep, ABlockWithTheChartsGridBoundsIsTheChartsBlock) {
  DipteChartSpec s;
  s.axes = {linear_axis("apogee_km", 400, 800, 3), linear_axis("cma", -8, -0.5, 10)};
  const ChartResult whole = sweep_dipte(s);
  ASSERT_EQ(whole.grid_bounds.size(), 3u);  // one group per orbit
  DipteChartSpec block = s;
  block.axes[1].values.assign(s.axes[1].values.begin() + 6, s.axes[1].values.end());  // small |C_ma| only
  const ChartResult alone = sweep_dipte(block);
  block.options.bounds_only = true;
  const ChartResult own = sweep_dipte(block);
  EXPECT_TRUE(own.phi.empty());
  ASSERT_EQ(own.grid_bounds.size(), 3u);
  EXPECT_EQ(own.grid_bounds[1].key, std::vector<double>{600.0});
  for (int j = 0; j < kMaxBasis; ++j) EXPECT_LE(own.grid_bounds[0].bound[j], whole.grid_bounds[0].bound[j]);
  block.options.bounds_only = false;
  block.options.grid_bounds = whole.grid_bounds;
  const ChartResult given = sweep_dipte(block);
  bool differs = false;
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t c = 0; c < 4; ++c) {
      EXPECT_EQ(given.phi[a * 4 + c], whole.phi[a * 10 + 6 + c]);
      EXPECT_EQ(given.damped_spectral_radius[a * 4 + c], whole.damped_spectral_radius[a * 10 + 6 + c]);
      differs = differs || alone.phi[a * 4 + c] != whole.phi[a * 10 + 6 + c];
    }
  }
  EXPECT_TRUE(differs);  // the bounds matter: the check above can fail
  block.options.grid_bounds[0].bound[0] = 0;  // below every point's weight
  EXPECT_THROW(sweep_dipte(block), InputError);
}

TEST(Sweep, FastPathAgreesWithCvodePath) {
  DipteChartSpec s;
  s.axes = {linear_axis("cma", -8, -0.2, 4), linear_axis("damping_sum", -30, -5, 2), linear_axis("inertia", 0.02, 0.06, 2)};
  const ChartResult fast = sweep_dipte(s);
  s.options.path = SweepPath::cvode;
  const ChartResult ref = sweep_dipte(s);
  for (std::size_t i = 0; i < fast.cells(); ++i) {
    EXPECT_NEAR(fast.phi[i], ref.phi[i], 1e-7 * std::max(1.0, std::abs(ref.phi[i]))) << i;
    EXPECT_NEAR(fast.damped_spectral_radius[i] / ref.damped_spectral_radius[i], 1.0, 1e-7) << i;
  }
}

TEST(Sweep, LyapunovFlagMatchesTheReduction) {
  // The chart's flag (min b over the Gauss nodes, int b by Gauss on the step grid) against
  // lyapunov_reduction (b on a fine uniform grid, adaptive Simpson), on the aerodynamics-only
  // model near C_ma = 0 where Lyapunov's interval at w = -10 is about [-0.00424, 0).
  DipteChartSpec s;
  s.model.options.gravity_gradient = false;
  s.axes = {SweepAxis{"cma", {-0.5, -0.006, -0.004, -0.002, -0.0005}}, SweepAxis{"damping_sum", {-10}}};
  const ChartResult chart = sweep_dipte(s);
  int inside = 0;
  for (std::size_t i = 0; i < chart.cells(); ++i) {
    ModelSpec m = s.model;
    m.coefficients.cma = s.axes[0].values[i];
    const LyapunovReduction r = lyapunov_reduction(make_pitch_model(m));
    EXPECT_EQ(chart.lyapunov[i] != 0, r.lyapunov_stable) << s.axes[0].values[i];
    inside += r.lyapunov_stable;
  }
  EXPECT_EQ(inside, 3);  // both answers occur: the comparison can fail
}

TEST(Sweep, ChartCellEqualsSingleFloquet) {
  DipteChartSpec s = small_chart(4);
  const ChartResult chart = sweep_dipte(s);
  const Orbit o = Orbit::from_altitudes_km(700, 200);
  auto src = std::make_shared<ExactSource>(o, DensityProfile::embedded());
  const std::size_t cell = 5;  // cma index 1, w index 2 (shape 4 x 3)
  const double cma = s.axes[0].values[1], w = s.axes[1].values[2];
  const FloquetResult one = floquet_fast(ModelSystem(PitchModel(src, Vehicle{}, AeroCoefficients{w, 0, cma}, ModelOptions{Forcing::none})));
  // Different grids (the chart's is designed for its whole range): each within ~1e-8 of
  // CVODE relative to max(1, |phi|), so within 2e-8 of each other on that scale.
  EXPECT_NEAR(chart.phi[cell], one.phi, 2e-8 * std::max(1.0, std::abs(one.phi)));
}

TEST(Sweep, MathieuChartMatchesClosedForm) {
  MathieuChartSpec s;
  s.axes = {linear_axis("a", 0.1, 9, 7), linear_axis("q", 0, 0, 1)};
  const ChartResult r = sweep_mathieu(s);
  for (std::size_t i = 0; i < r.cells(); ++i) {
    EXPECT_NEAR(r.phi[i], std::cos(pi * std::sqrt(s.axes[0].values[i])), 1e-12);
  }
}

TEST(Sweep, BadChartsFailBeforeAllocating) {
  DipteChartSpec s = small_chart();
  s.axes[0].values.clear();
  EXPECT_THROW(sweep_dipte(s), InputError);
  EXPECT_THROW(linear_axis("cma", NAN, 0, 3), InputError);
  EXPECT_THROW(log_axis("inertia", -1, 1, 3), InputError);
  s = small_chart();
  s.axes[1].name = "cmx";
  try {
    sweep_dipte(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'cmx'; did you mean 'cma'?"), std::string::npos) << e.what();
  }
  s = small_chart();
  s.axes = {linear_axis("cma", -5, 0, 100000), linear_axis("damping_sum", -5, 0, 100000)};
  try {
    sweep_dipte(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("above the limit max_memory_bytes"), std::string::npos) << e.what();
  }
}

TEST(Sweep, ProgressCanCancel) {
  DipteChartSpec s = small_chart(120);
  s.options.progress_interval = 0;  // a call after every block of cells: no wall time involved
  std::size_t calls = 0, last_done = 0, total = 0;
  EXPECT_THROW(sweep_dipte(s, [&](std::size_t done, std::size_t all) {
                 last_done = done, total = all;
                 return ++calls < 2;
               }),
               Cancelled);
  EXPECT_EQ(calls, 2u);
  EXPECT_LT(last_done, total);  // stopped before the end
}

TEST(Config, DefaultsRoundTripAndOverrides) {
  const Config d = parse_config(default_config_toml());
  EXPECT_EQ(to_toml(d), to_toml(Config{}));
  Config c = d;
  apply_override(c, "coefficients.cma=-2.5");
  apply_override(c, "atmosphere.profile=low");
  apply_override(c, "sweep.threads = 2");
  EXPECT_EQ(c.model.coefficients.cma, -2.5);
  EXPECT_EQ(c.profile, "low");
  EXPECT_EQ(c.threads, 2);
  const DipteChartSpec spec = chart_spec(parse_config(
      "[sweep]\npath = \"cvode\"\n[[sweep.axes]]\nname = \"inertia\"\nstart = 0.01\nstop = 1.0\nnum = 3\nscale = \"log\"\n"));
  ASSERT_EQ(spec.axes.size(), 1u);
  EXPECT_NEAR(spec.axes[0].values[1], 0.1, 1e-15);
  EXPECT_EQ(spec.options.path, SweepPath::cvode);
}

TEST(Config, ErrorsNameKeyLineAndSuggestion) {
  auto message = [](const std::string& text) {
    try {
      parse_config(text, "c.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("[orbit]\napogee = 1.0\n"), "c.toml, line 2: unknown key 'orbit.apogee'; did you mean 'orbit.apogee_km'?");
  EXPECT_NE(message("[vehicel]\ninertia_kg_m2 = 1.0\n").find("unknown section 'vehicel'; did you mean 'vehicle'?"), std::string::npos);
  EXPECT_NE(message("[vehicle]\ninertia_kg_m2 = -1.0\n").find("line 2: vehicle.inertia_kg_m2 = -1 is out of range"), std::string::npos);
  EXPECT_NE(message("[sweep]\nthreads = \"two\"\n").find("sweep.threads must be an integer"), std::string::npos);
  EXPECT_NE(message("[orbit\n").find("c.toml, line 1, column"), std::string::npos);
  EXPECT_NE(message("[model]\nsource = \"spline\"\n").find("model.source = 'spline' is not one of exact, fit"), std::string::npos);
  EXPECT_NE(message("[[sweep.axes]]\nname = \"cma\"\nstart = 0\nstop = 1\nnumber = 3\n").find("did you mean 'sweep.axes.num'?"), std::string::npos);
}

TEST(Config, ChecksThatSpanKeys) {
  auto message = [](const std::string& text) {
    try {
      check_config(parse_config(text, "c.toml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("[orbit]\napogee_km = 150.0\n"),
            "orbit.apogee_km = 150 is below orbit.perigee_km = 200 (apogee altitude must be >= perigee altitude)");
  EXPECT_EQ(message("[orbit]\nperigee_km = 50.0\n"),
            "orbit.perigee_km = 50 lies outside the density profile 'mean' (altitudes 100 to 1000 km)");
  EXPECT_EQ(message("[atmosphere]\nprofile = \"nope.txt\"\n").rfind("atmosphere.profile = 'nope.txt' is not an embedded "
                                                                   "profile (mean, low, high)", 0), 0u);
  EXPECT_EQ(message(""), "no error");
  // dipte_sweep's path: chart_spec makes the same checks before any computation.
  Config c;
  apply_override(c, "orbit.apogee_km=150");
  EXPECT_THROW(chart_spec(c), InputError);
}

TEST(ChartIo, NpzAndCsvAreWrittenAtomically) {
  DipteChartSpec s = small_chart(4);
  const ChartResult r = sweep_dipte(s);
  const std::string dir = ::testing::TempDir();
  write_chart_npz(r, dir + "/chart.npz");
  write_chart_csv(r, dir + "/chart.csv");
  std::ifstream npz(dir + "/chart.npz", std::ios::binary);
  std::string head(4, '\0');
  npz.read(head.data(), 4);
  EXPECT_EQ(head, std::string("PK\x03\x04", 4));
  std::ifstream csv(dir + "/chart.csv");
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) rows += !line.empty() && line[0] != '#';
  EXPECT_EQ(rows, 1 + 12);  // header + 4 x 3 cells
  EXPECT_THROW(write_chart_csv(r, "/nonexistent-dir/chart.csv"), InputError);
}

TEST(Config, OnlyAsciiReachesTheTomlParser) {
  // toml++ 3.3 reaches undefined behaviour on some non-ASCII input (found by fuzzing): such
  // text is refused with its position, and non-ASCII characters written back are escaped.
  auto message = [](auto&& fn) {
    try {
      fn();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([] { parse_config("[orbit]\napogee_km = 700.0\xc6\x80\n", "c.toml"); }),
            "c.toml, line 2, column 18: a non-ASCII character outside a string or comment (byte 0xc6)");
  // In comments and basic strings non-ASCII text is fine (toml++ sees spaces and escapes).
  EXPECT_EQ(parse_config("# H\xc3\xb6he 700 km\n[atmosphere]\nprofile = \"/data/caf\xc3\xa9.txt\"\n").profile,
            "/data/caf\xc3\xa9.txt");
  EXPECT_NE(message([] { parse_config("[atmosphere]\nprofile = '/data/caf\xc3\xa9.txt'\n"); }).find("literal"),
            std::string::npos);
  EXPECT_NE(message([] { parse_config("[atmosphere]\nprofile = \"x\\u0000y\"\n"); }).find("NUL character"),
            std::string::npos);
  EXPECT_NE(message([] { parse_config("[sweep]\naxes = []\n"); }).find("sweep.axes is empty"), std::string::npos);
  EXPECT_NE(message([] { parse_config(std::string("[orbit]\n\0", 9), "c.toml"); }).find("line 2, column 1: a NUL byte"),
            std::string::npos);
  Config q;  // a quoted override with non-ASCII text keeps no quotes
  apply_override(q, "atmosphere.profile=\"/data/caf\xc3\xa9.txt\"");
  EXPECT_EQ(q.profile, "/data/caf\xc3\xa9.txt");
  Config c;
  EXPECT_NE(message([&] { apply_override(c, std::string("atmosphere.profile=a\0b", 22)); }).find("NUL byte"),
            std::string::npos);
  EXPECT_NE(message([&] { apply_override(c, "atmosphere.profile=\xff"); }).find("invalid UTF-8"), std::string::npos);
  // A path with an accent and a newline: escaped in TOML, the same string parsed back.
  apply_override(c, "atmosphere.profile=/tmp/caf\xc3\xa9\nx.txt");
  EXPECT_EQ(c.profile, "/tmp/caf\xc3\xa9\nx.txt");
  const std::string toml = to_toml(c);
  EXPECT_NE(toml.find("\"/tmp/caf\\u00e9\\u000ax.txt\""), std::string::npos);
  EXPECT_EQ(parse_config(toml).profile, c.profile);
}

TEST(Config, RelativeProfilePathsAreReadFromTheConfigurationsFolder) {
  // A configuration moved with its profile still finds it; an embedded name or an absolute
  // path is left as it is.
  const std::string dir = ::testing::TempDir() + "/relative-profile";
  std::filesystem::create_directories(dir);
  auto profile_of = [&](const std::string& value) {
    std::ofstream(dir + "/run.toml") << "[atmosphere]\nprofile = \"" << value << "\"\n";
    return load_config(dir + "/run.toml").profile;
  };
  EXPECT_EQ(profile_of("profile-x.txt"), dir + "/profile-x.txt");
  EXPECT_EQ(profile_of("sub/p.txt"), dir + "/sub/p.txt");
  EXPECT_EQ(profile_of("/abs/p.txt"), "/abs/p.txt");
  EXPECT_EQ(profile_of("high"), "high");
  EXPECT_EQ(parse_config("[atmosphere]\nprofile = \"p.txt\"\n", "text").profile, "p.txt");  // no folder: as given
}

TEST(ChartIo, NpzInputsAreTypedJson) {
  // Numbers as JSON numbers, switches as literals, names as strings.
  DipteChartSpec s = small_chart(2);
  const ChartResult r = sweep_dipte(s);
  const std::string path = ::testing::TempDir() + "/typed.npz";
  write_chart_npz(r, path);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // inputs_json is a NumPy unicode string (UTF-32): its ASCII text with NULs between.
  bytes.erase(std::remove(bytes.begin(), bytes.end(), '\0'), bytes.end());
  EXPECT_NE(bytes.find("\"cma\": -1.635,"), std::string::npos);
  EXPECT_NE(bytes.find("\"damping_sum\": -10.0,"), std::string::npos);  // a real number keeps its point
  EXPECT_NE(bytes.find("\"gravity_gradient\": true"), std::string::npos);
  EXPECT_NE(bytes.find("\"fast_min_steps\": "), std::string::npos);
  EXPECT_NE(bytes.find("\"kind\": \"dipte\""), std::string::npos);
  EXPECT_EQ(bytes.find("\"cma\": \""), std::string::npos);
}

TEST(Config, FilesThatAreNotConfigurationsAreRefused) {
  // A directory read by an ifstream is an empty file: it ran the defaults. A NUL in a path
  // opened the part before it. /dev/zero grew without bound.
  auto message = [](const std::string& path) {
    try {
      load_config(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("/tmp"), "configuration '/tmp' is a directory, not a file");
  EXPECT_EQ(message(std::string("/etc/hostname\0.toml", 19)), "configuration path '/etc/hostname\\x00.toml' contains a NUL byte");
  EXPECT_EQ(message("/dev/zero"), "configuration '/dev/zero' is larger than 1 MiB (the most dipte reads)");
  EXPECT_THROW(DensityProfile::from_file("/tmp"), InputError);
}

TEST(Sweep, ProgressCancelsAChartOverOrbits) {
  // One group per orbit, each shorter than a progress interval: the clock is the sweep's, not
  // the group's, and is read between groups too (the old sweep never called back here).
  DipteChartSpec s;
  s.options.progress_interval = 0;
  s.axes = {linear_axis("apogee_km", 400, 900, 40), linear_axis("cma", -3, -1, 2)};
  std::size_t calls = 0;
  EXPECT_THROW(sweep_dipte(s, [&](std::size_t, std::size_t) { return ++calls < 3; }), Cancelled);
  EXPECT_EQ(calls, 3u);
}
