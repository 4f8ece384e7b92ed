// Evaluation of a family at a list of points (docs/uq.md): the same numbers as a chart's
// cells, independent of the thread count and of the points' order, and bad lists refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "dipte/errors.hpp"
#include "dipte/solar.hpp"
#include "dipte/sweep.hpp"

using namespace dipte;

namespace {

// The cells of a chart as rows of points, in a shuffled order (fixed seed).
struct Listed {
  std::vector<std::string> names;
  std::vector<double> values;
  std::vector<std::size_t> cell;  // the chart cell of each point
};

Listed list_cells(const std::vector<SweepAxis>& axes, unsigned seed) {
  Listed l;
  std::size_t n = 1;
  for (const auto& a : axes) l.names.push_back(a.name), n *= a.values.size();
  l.cell.resize(n);
  std::iota(l.cell.begin(), l.cell.end(), std::size_t(0));
  std::shuffle(l.cell.begin(), l.cell.end(), std::mt19937(seed));
  for (std::size_t c : l.cell) {
    std::size_t rest = c;
    std::vector<double> row(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
      row[k] = axes[k].values[rest % axes[k].values.size()];
      rest /= axes[k].values.size();
    }
    l.values.insert(l.values.end(), row.begin(), row.end());
  }
  return l;
}

void expect_same_cells(const ChartResult& chart, const PointsResult& points, const Listed& l) {
  ASSERT_EQ(points.points(), chart.cells());
  for (std::size_t i = 0; i < points.points(); ++i) {
    const std::size_t c = l.cell[i];
    // Bit for bit (EXPECT_EQ on doubles is exact equality); NaN estimates compare by isnan.
    EXPECT_EQ(points.phi[i], chart.phi[c]) << i;
    EXPECT_EQ(points.damped_spectral_radius[i], chart.damped_spectral_radius[c]) << i;
    EXPECT_TRUE(points.error_estimate[i] == chart.error_estimate[c] ||
                (std::isnan(points.error_estimate[i]) && std::isnan(chart.error_estimate[c])))
        << i;
    EXPECT_EQ(points.hill_class[i], chart.hill_class[c]) << i;
    EXPECT_EQ(points.lyapunov[i], chart.lyapunov[c]) << i;
  }
}

}  // namespace

TEST(Points, EqualChartCellsBitForBit) {
  DipteChartSpec s;
  s.model.options.gravity_gradient = false;  // the paper's model: stable and unstable cells both in range
  s.axes = {linear_axis("cma", -6, -0.5, 7), linear_axis("damping_sum", -40, -1, 5)};
  const ChartResult chart = sweep_dipte(s);
  const Listed l = list_cells(s.axes, 1);
  const PointsResult p = evaluate_points(DipteFamily(s.model), l.names, l.values, s.options);
  expect_same_cells(chart, p, l);
  EXPECT_EQ(p.steps_per_period, chart.steps_per_period);
  EXPECT_EQ(p.tabulations, 1u);
  // Both answers occur, so the class comparison can fail.
  EXPECT_NE(std::count(chart.hill_class.begin(), chart.hill_class.end(), 0), 0);
  EXPECT_NE(std::count(chart.hill_class.begin(), chart.hill_class.end(), 0), static_cast<long>(chart.cells()));
}

TEST(Points, EqualChartCellsOverOrbitsAndOnTheCvodePath) {
  // An orbit axis: one group (tabulation) per perigee, in whatever order the points come.
  DipteChartSpec s;
  s.axes = {linear_axis("perigee_km", 190, 230, 3), linear_axis("cma", -4, -1, 3), SweepAxis{"inertia", {0.03, 0.05}}};
  for (SweepPath path : {SweepPath::fast, SweepPath::cvode}) {
    s.options.path = path;
    const ChartResult chart = sweep_dipte(s);
    const Listed l = list_cells(s.axes, 7);
    const PointsResult p = evaluate_points(DipteFamily(s.model), l.names, l.values, s.options);
    expect_same_cells(chart, p, l);
    EXPECT_EQ(p.tabulations, 3u);
  }
}

TEST(Points, AgreeWithFloquetAtEachPoint) {
  // The independent reference: CVODE at each point alone. The fast path's grid is designed
  // for every point of the list, so each point is within its own accuracy (about 1e-8 of
  // max(1, |phi|) at the default theta, docs/model.md) of CVODE (rtol 1e-12).
  const std::vector<std::string> names = {"cma", "inertia", "perigee_km"};
  const std::vector<double> values = {-1.635, 0.042, 200, -3, 0.03, 210, -0.5, 0.06, 200};
  const PointsResult p = evaluate_points(DipteFamily(ModelSpec{}), names, values);
  for (std::size_t i = 0; i < p.points(); ++i) {
    ModelSpec m;
    m.coefficients.cma = values[3 * i];
    const Parameter& J = model_parameter("inertia");
    J.set(m, values[3 * i + 1]);
    m.perigee_km = values[3 * i + 2];
    m.options.forcing = Forcing::none;
    const FloquetResult ref = floquet_cvode(make_pitch_model(m).system(), IntegratorOptions{Method::adams, 1e-12, 1e-14, 1000000});
    EXPECT_NEAR(p.phi[i], ref.phi, 2e-8 * std::max(1.0, std::abs(ref.phi))) << i;
    EXPECT_NEAR(p.damped_spectral_radius[i] / ref.damped_spectral_radius, 1.0, 2e-8) << i;
  }
}

TEST(Points, IdenticalForAnyThreadCount) {
  // Many small groups (one profile per point: group by group) and one large group (point by
  // point): 1, 2 and 3 threads give the same bits.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> cma(-5, -0.5), flux(70, 250);
  std::vector<double> solar, large;
  for (int i = 0; i < 24; ++i) solar.insert(solar.end(), {cma(rng), flux(rng)});
  for (std::size_t i = 0; i < 2 * kPointsPerParallelGroup; ++i) large.push_back(cma(rng));
  for (const auto& job : {std::make_pair(std::vector<std::string>{"cma", "f107"}, solar),
                          std::make_pair(std::vector<std::string>{"cma"}, large)}) {
    SweepOptions o;
    std::vector<PointsResult> r;
    for (int threads : {1, 2, 3}) {
      o.threads = threads;
      r.push_back(evaluate_points_dipte(ModelSpec{}, job.first, job.second, o));
      EXPECT_EQ(r.back().threads, threads);
    }
    for (std::size_t t = 1; t < r.size(); ++t) {
      EXPECT_EQ(r[t].phi, r[0].phi);
      EXPECT_EQ(r[t].damped_spectral_radius, r[0].damped_spectral_radius);
      EXPECT_EQ(r[t].error_estimate, r[0].error_estimate);
      EXPECT_EQ(r[t].hill_class, r[0].hill_class);
      EXPECT_EQ(r[t].lyapunov, r[0].lyapunov);
    }
  }
}

TEST(Points, SolarProfileInterpolatesInLogDensity) {
  const DensityProfile low = DensityProfile::embedded("low"), mean = DensityProfile::embedded("mean"),
                       high = DensityProfile::embedded("high");
  EXPECT_EQ(solar_profile(70).densities(), low.densities());  // the nodes exactly
  EXPECT_EQ(solar_profile(150).densities(), mean.densities());
  EXPECT_EQ(solar_profile(250).densities(), high.densities());
  // Half way between nodes: the geometric mean of the two tables, to rounding (a few ulp
  // from exp and log).
  const DensityProfile p110 = solar_profile(110), p200 = solar_profile(200);
  for (std::size_t i = 0; i < p110.densities().size(); i += 37) {
    EXPECT_NEAR(p110.densities()[i] / std::sqrt(low.densities()[i] * mean.densities()[i]), 1.0, 1e-14) << i;
    EXPECT_NEAR(p200.densities()[i] / std::sqrt(mean.densities()[i] * high.densities()[i]), 1.0, 1e-14) << i;
  }
  // Temperature and molar mass: the tables' own at the nodes, the arithmetic mean half way
  // (linear in F10.7; one rounding of (x + y) / 2, so 1e-15 relative).
  EXPECT_EQ(solar_profile(70).temperatures(), low.temperatures());
  EXPECT_EQ(solar_profile(250).molar_masses(), high.molar_masses());
  for (std::size_t i = 0; i < p110.temperatures().size(); i += 37) {
    EXPECT_NEAR(p110.temperatures()[i] / (0.5 * (low.temperatures()[i] + mean.temperatures()[i])), 1.0, 1e-15) << i;
    EXPECT_NEAR(p200.molar_masses()[i] / (0.5 * (mean.molar_masses()[i] + high.molar_masses()[i])), 1.0, 1e-15) << i;
  }
  // F10.7 = 70 as a point parameter gives the model with the low profile, bit for bit.
  ModelSpec with_low;
  with_low.profile = low;
  const PointsResult a = evaluate_points_dipte(with_low, {"cma"}, {-2.0});
  const PointsResult b = evaluate_points_dipte(ModelSpec{}, {"cma", "f107"}, {-2.0, 70.0});
  EXPECT_EQ(a.phi, b.phi);
  EXPECT_EQ(b.tabulations, 1u);
}

TEST(Points, BadListsAreRefused) {
  const ModelSpec m;
  auto message = [&](const std::vector<std::string>& names, const std::vector<double>& values,
                     const SweepOptions& o = {}) -> std::string {
    try {
      evaluate_points_dipte(m, names, values, o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(message({}, {1.0}).find("no parameter names"), std::string::npos);
  EXPECT_NE(message({"cma", "cma"}, {1, 2}).find("'cma' given twice"), std::string::npos);
  EXPECT_NE(message({"cmaa"}, {1}).find("did you mean 'cma'"), std::string::npos);
  EXPECT_NE(message({"cma", "inertia"}, {1, 2, 3}).find("3 values do not make rows of 2"), std::string::npos);
  EXPECT_NE(message({"cma"}, {}).find("0 values"), std::string::npos);
  EXPECT_NE(message({"cma", "inertia"}, {-1, 0.04, -1, -0.04}).find("point 1 parameter 'inertia': inertia = -0.04 is out of range"),
            std::string::npos);
  EXPECT_NE(message({"cma"}, {NAN}).find("cma = nan is out of range"), std::string::npos);
  EXPECT_NE(message({"f107"}, {300}).find("f107 = 300 is out of range"), std::string::npos);
  SweepOptions small;
  small.max_memory_bytes = 1000;
  EXPECT_NE(message({"cma"}, std::vector<double>(100, -1.0), small).find("above the limit max_memory_bytes"),
            std::string::npos);
  SweepOptions bad_threads;
  bad_threads.threads = -1;
  EXPECT_NE(message({"cma"}, {-1}, bad_threads).find("threads must be >= 0"), std::string::npos);
  // Solar activity replaces an embedded profile only.
  ModelSpec from_file = m;
  from_file.profile = DensityProfile(from_file.profile.altitudes(), from_file.profile.densities(), Interpolation::pchip, "my.txt");
  try {
    evaluate_points_dipte(from_file, {"f107"}, {100});
    ADD_FAILURE() << "f107 with a profile file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the model's profile is 'my.txt'"), std::string::npos) << e.what();
  }
  // The Mathieu family: a and q only.
  EXPECT_THROW(evaluate_points_mathieu({"cma"}, {1}), InputError);
}

TEST(Points, ProgressCanCancel) {
  SweepOptions o;
  o.progress_interval = 0;
  std::size_t calls = 0;
  const std::vector<double> values(4000, -1.0);
  EXPECT_THROW(evaluate_points_dipte(ModelSpec{}, {"cma"}, values, o, [&](std::size_t done, std::size_t total) {
                 EXPECT_EQ(total, 4000u);
                 EXPECT_LE(done, total);
                 return ++calls < 2;
               }),
               Cancelled);
  EXPECT_EQ(calls, 2u);
}

TEST(Points, MathieuPointsMatchTheClosedFormAtQZero) {
  // q = 0: phi = cos(pi sqrt(a)) exactly; the fast path is 4th order on a step grid of at
  // least 64 steps: within 1e-12 at these a, as the Mathieu chart test.
  const std::vector<double> a = {0.3, 1.7, 4.2, 9.5};
  SweepOptions o{SweepPath::fast, FastOptions{0.05, 64, true}};
  const PointsResult p = evaluate_points_mathieu({"a"}, a, o);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(p.phi[i], std::cos(M_PI * std::sqrt(a[i])), 1e-12) << a[i];
}
