// Over the mission (docs/mission.md): the decay against closed forms, the per-orbit verdict
// and its amplification against separately computed monodromies, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/mission.hpp"
#include "dipte/model.hpp"

namespace dipte {
namespace {

constexpr double kH = 40e3;       // scale height [m]
constexpr double kRho0 = 6e-11;   // density at kH0 [kg/m^3]
constexpr double kH0 = 250e3;     // [m]

double exponential_density(double h) { return kRho0 * std::exp(-(h - kH0) / kH); }

// An exponential atmosphere as a profile table: log rho linear in h, which PCHIP in log rho
// reproduces exactly between the nodes.
DensityProfile exponential_profile() {
  std::vector<double> h, rho;
  for (int km = 100; km <= 800; km += 5) h.push_back(km * 1e3), rho.push_back(exponential_density(km * 1e3));
  return DensityProfile(h, rho, Interpolation::pchip, "exponential");
}

ModelSpec circular_spec(double altitude_km) {
  ModelSpec s;
  s.co_rotating = false;  // the closed form's drag: the atmosphere at rest
  s.apogee_km = s.perigee_km = altitude_km;
  s.profile = exponential_profile();
  return s;
}

// The closed form (King-Hele) for a circular orbit: da/dt = -sqrt(mu a) B rho(a), so the time
// from a_1 down to a_2 is int_{a_2}^{a_1} da / (sqrt(mu a) B rho(a)), here by composite Simpson
// on a fine grid (the integrand is smooth; 20000 panels give 1e-12).
double closed_form_time(double a_from, double a_to, double ballistic) {
  const int n = 20000;
  const double step = (a_from - a_to) / n;
  auto f = [ballistic](double a) {
    return 1 / (std::sqrt(earth_mu * a) * ballistic * exponential_density(a - earth_radius));
  };
  double sum = f(a_to) + f(a_from);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(a_to + i * step);
  return sum * step / 3;
}

TEST(Mission, CircularOrbitDecaysAsTheClosedFormInAnExponentialAtmosphere) {
  const ModelSpec spec = circular_spec(250);
  MissionOptions o;
  o.mass = 0.2;  // a fast decay: some tens of orbits
  o.reentry_altitude = 140e3;
  const MissionResult r = run_mission(spec, o);
  ASSERT_EQ(r.end_reason, "reentry");
  ASSERT_GT(r.orbits(), 20u);
  const double B = r.ballistic_coefficient;
  EXPECT_DOUBLE_EQ(B, 2.2 * 0.01 / 0.2);
  const double a0 = earth_radius + 250e3;
  for (std::size_t k = 1; k < r.orbits(); ++k) {
    const double t = closed_form_time(a0, r.semi_major_axis[k], B);
    EXPECT_NEAR(r.day[k] * kSecondsPerDay, t, 1e-6 * t) << "orbit " << k;
    EXPECT_NEAR(r.eccentricity[k], 0, 1e-12);
  }
  const double lifetime = closed_form_time(a0, earth_radius + 140e3, B);
  EXPECT_NEAR(r.lifetime_days * kSecondsPerDay, lifetime, 1e-6 * lifetime);
  EXPECT_NEAR(r.end_perigee_km, 140, 1e-6);
  EXPECT_TRUE(r.reentered);
}

TEST(Mission, J2RatesAreTheTextbookFormulas) {
  for (double i_deg : {0.0, 28.5, 51.6, 63.4349, 90.0, 97.8, 180.0}) {
    MissionElements x;
    x.semi_major_axis = 6878e3, x.eccentricity = 0.03, x.inclination = i_deg * pi / 180;
    const ElementRates d = j2_rates_per_orbit(x);
    const double a = x.semi_major_axis, e = x.eccentricity, p = a * (1 - e * e), n = std::sqrt(earth_mu / (a * a * a));
    const double T = 2 * pi / n, s = std::sin(x.inclination), R = earth_radius;
    EXPECT_NEAR(d.argument_of_perigee, T * 3 * n * 1.08262668e-3 * R * R * (4 - 5 * s * s) / (4 * p * p), 1e-15);
    EXPECT_NEAR(d.raan, -T * 3 * n * 1.08262668e-3 * R * R * std::cos(x.inclination) / (2 * p * p), 1e-15);
    EXPECT_EQ(d.semi_major_axis, 0);
    EXPECT_EQ(d.eccentricity, 0);
    EXPECT_NEAR(d.time, T, 1e-9);
  }
}

TEST(Mission, CoRotatingDragOnAnEquatorialCircularOrbit) {
  // i = 0, e = 0: the air moves along track at omega_E r, so v_rel = v (1 - omega_E r / v) and
  // the drag, quadratic in it, scales da/dn by (1 - omega_E r / v)^2 exactly; i and Omega stay.
  MissionElements x;
  x.semi_major_axis = earth_radius + 300e3;
  const double r = x.semi_major_axis, v = std::sqrt(earth_mu / r), f = 1 - earth_rotation_rate * r / v;
  const ElementRates rest = drag_rates_per_orbit(x, exponential_profile(), 1, 0.0055, 64, false);
  const ElementRates air = drag_rates_per_orbit(x, exponential_profile(), 1, 0.0055, 64, true);
  EXPECT_NEAR(air.semi_major_axis / rest.semi_major_axis, f * f, 1e-12);
  EXPECT_NEAR(air.inclination, 0, 1e-18);
  // The vector formula itself: v - omega_E z x r at r = (r, 0, 0), v = (0, v, 0).
  const Eigen::Vector3d rel = drag_relative_velocity({r, 0, 0}, {0, v, 0}, true);
  EXPECT_NEAR(rel[1], v - earth_rotation_rate * r, 1e-9);
  EXPECT_EQ(rel[0], 0);
  EXPECT_EQ(drag_relative_velocity({r, 0, 0}, {0, v, 0}, false)[1], v);
}

TEST(Mission, AtRestDragChangesNeitherInclinationNorNode) {
  // The drag of an atmosphere at rest lies in the orbit plane, and by the orbit's symmetry
  // about its apsides it does not turn omega_p.
  MissionElements x;
  x.semi_major_axis = earth_radius + 450e3, x.eccentricity = 0.0366, x.inclination = 0.9, x.argument_of_perigee = 0.4;
  const ElementRates d = drag_rates_per_orbit(x, exponential_profile(), 1, 0.0055, 502, /*co_rotating=*/false);
  EXPECT_LT(d.semi_major_axis, 0);
  EXPECT_LT(d.eccentricity, 0);
  EXPECT_NEAR(d.inclination, 0, 1e-18);
  EXPECT_NEAR(d.raan, 0, 1e-18);
  EXPECT_NEAR(d.argument_of_perigee, 0, 1e-12 * std::abs(d.eccentricity));
}

// The damped monodromy of one frozen orbit, computed here from the public API, at the
// orbit's own orientation when given [rad].
Eigen::Matrix2d monodromy_at(const ModelSpec& spec, double apogee_km, double perigee_km, double inclination = -1,
                             double argument_of_perigee = 0) {
  ModelSpec s = spec;
  s.apogee_km = apogee_km, s.perigee_km = perigee_km;
  if (inclination >= 0) s.inclination_deg = inclination * 180 / pi, s.argument_of_perigee_deg = argument_of_perigee * 180 / pi;
  s.options.forcing = Forcing::none;
  const PitchModel model = make_pitch_model(s);
  return floquet_fast(ModelSystem(model), FastOptions{}, 1e-8).damped_monodromy;
}

TEST(Mission, AmplificationIsTheProductOfEveryOrbitsMonodromy) {
  ModelSpec spec;  // the DiPTE orbit, 700 x 200 km
  spec.apogee_km = 400, spec.perigee_km = 200;
  MissionOptions o;
  o.mass = 0.2;  // re-enters within some tens of orbits
  const MissionResult r = run_mission(spec, o);
  ASSERT_GT(r.orbits(), 10u);
  Eigen::Matrix2d product = Eigen::Matrix2d::Identity();
  double scale = 0;
  for (std::size_t k = 0; k < r.orbits(); ++k) {
    const Eigen::Matrix2d m =
        monodromy_at(spec, r.apogee_km[k], r.perigee_km[k], r.inclination[k], r.argument_of_perigee[k]);
    const auto& got = r.damped_monodromy[k];
    EXPECT_NEAR(got[0], m(0, 0), 1e-12 * m.norm());
    EXPECT_NEAR(got[3], m(1, 1), 1e-12 * m.norm());
    product = m * product;
    scale += std::log10(product.norm());
    product /= product.norm();
    const double expected = scale + std::log10(Eigen::JacobiSVD<Eigen::Matrix2d>(product).singularValues()[0]);
    EXPECT_NEAR(r.log10_amplification[k], expected, 1e-9) << "orbit " << k;
  }
  EXPECT_EQ(r.orbits(), static_cast<std::size_t>(std::ceil(r.orbits_flown)));
  // J2 has turned omega_p by then, and in the co-rotating air the last orbit's verdict is not
  // that of the same orbit at the deployment's orientation.
  const std::size_t last = r.orbits() - 1;
  EXPECT_GT(std::abs(r.argument_of_perigee[last] - r.argument_of_perigee[0]), 0.01);
  const Eigen::Matrix2d frozen_orientation = monodromy_at(spec, r.apogee_km[last], r.perigee_km[last]);
  EXPECT_GT(std::abs(r.damped_monodromy[last][0] - frozen_orientation(0, 0)), 1e-9 * frozen_orientation.norm());
}

TEST(Mission, WithoutDecayTheAmplificationIsTheFrozenMonodromyToThePowerN) {
  ModelSpec spec;
  spec.co_rotating = false;  // in still air J2's turn of omega_p leaves the orbit's coefficients alone
  MissionOptions o;
  o.mass = 1e30;       // no decay to double precision
  o.max_years = 0.02;  // about 112 orbits of the DiPTE orbit
  const MissionResult r = run_mission(spec, o);
  EXPECT_EQ(r.end_reason, "max_years");
  EXPECT_FALSE(r.reentered);
  const std::size_t N = r.orbits();
  ASSERT_GT(N, 100u);
  const Eigen::Matrix2d m = monodromy_at(spec, spec.apogee_km, spec.perigee_km);
  // M^N from M's eigen-decomposition (an independent route to the power).
  Eigen::EigenSolver<Eigen::Matrix2d> eig(m);
  const Eigen::Matrix2cd V = eig.eigenvectors();
  Eigen::Matrix2cd D = Eigen::Matrix2cd::Zero();
  for (int i = 0; i < 2; ++i) D(i, i) = std::pow(eig.eigenvalues()[i], static_cast<double>(N));
  const Eigen::Matrix2d power = (V * D * V.inverse()).real();
  const double expected = std::log10(Eigen::JacobiSVD<Eigen::Matrix2d>(power).singularValues()[0]);
  EXPECT_NEAR(r.log10_amplification.back(), expected, 1e-8 * std::max(1.0, std::abs(expected)));
  for (std::size_t k = 0; k < N; ++k) EXPECT_EQ(r.phi[k], r.phi[0]);
  EXPECT_EQ(r.class_changes.size(), 0u);
  EXPECT_NEAR(r.lifetime_days, 0.02 * 365.25, 1e-9);
}

TEST(Mission, FirstOrbitIsTheDeploymentOrbitsVerdict) {
  ModelSpec spec;
  MissionOptions o;
  o.max_years = 0.001;
  const MissionResult r = run_mission(spec, o);
  ModelSpec s = spec;
  s.options.forcing = Forcing::none;
  const FloquetResult f = floquet_fast(ModelSystem(make_pitch_model(s)), FastOptions{}, 1e-8);
  EXPECT_EQ(r.phi[0], f.phi);
  EXPECT_EQ(r.damped_spectral_radius[0], f.damped_spectral_radius);
  EXPECT_EQ(r.perigee_km[0], 200);
  EXPECT_EQ(r.apogee_km[0], 700);
}

TEST(Mission, StableFractionAndFirstStablyStableEpochFollowTheClasses) {
  ModelSpec spec;
  spec.apogee_km = 400, spec.perigee_km = 200;
  MissionOptions o;
  o.mass = 0.2;
  const MissionResult r = run_mission(spec, o);
  double stable = 0, total = 0;
  for (std::size_t k = 0; k < r.orbits(); ++k) {
    const double d = std::min(r.period[k], (r.lifetime_days - r.day[k]) * kSecondsPerDay);
    total += d;
    if (r.hill_class[k] == 0) stable += d;
    if (k > 0 && r.hill_class[k] != r.hill_class[k - 1]) {
      EXPECT_NE(std::find(r.class_changes.begin(), r.class_changes.end(), k), r.class_changes.end());
    }
  }
  EXPECT_NEAR(r.stable_fraction, stable / total, 1e-12);
  if (r.first_stably_stable_orbit >= 0) {
    for (std::size_t k = r.first_stably_stable_orbit; k < r.orbits(); ++k) EXPECT_EQ(r.hill_class[k], 0);
    if (r.first_stably_stable_orbit > 0) EXPECT_NE(r.hill_class[r.first_stably_stable_orbit - 1], 0);
  } else {
    EXPECT_NE(r.hill_class.back(), 0);
  }
}

TEST(Mission, F107TableInterpolatesBetweenDays) {
  ModelSpec spec;
  MissionOptions o;
  o.f107_days = {-10, 2, 4};
  o.f107_values = {100, 200, 80};
  const MissionResult r = run_mission(spec, o);
  EXPECT_EQ(r.end_reason, "f107_table");
  EXPECT_NEAR(r.lifetime_days, 4, 1e-6);
  for (std::size_t k = 0; k < r.orbits(); ++k) {
    const double d = r.day[k];
    const double expected = d <= 2 ? 100 + (d + 10) / 12 * 100 : 200 - (d - 2) / 2 * 120;
    EXPECT_NEAR(r.f107[k], expected, 1e-9);
  }
}

void expect_error(const ModelSpec& spec, const MissionOptions& o, const std::string& text) {
  try {
    (void)run_mission(spec, o);
    ADD_FAILURE() << "no error; expected one naming '" << text << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

// A consistency check of the plumbing (the pitch simulation itself is verified in
// test_nonlinear_pitch.cpp): the nonlinear pitch at a chosen epoch is simulate_nonlinear's on
// the orbit flown then, rebuilt here from the mission's reported elements.
TEST(Mission, PitchAtAnEpochIsTheNonlinearRunOnThatOrbit) {
  ModelSpec spec;
  spec.apogee_km = 400, spec.perigee_km = 200;
  MissionOptions o;
  o.mass = 0.2;  // re-enters within some tens of orbits
  o.pitch_orbits = 2;
  o.pitch_epochs_days = {0, 0.5};
  const MissionResult r = run_mission(spec, o);
  ASSERT_EQ(r.pitch_max_abs_alpha_deg.size(), 2u);
  ASSERT_GT(r.lifetime_days, 0.5);
  EXPECT_EQ(r.pitch_epoch_orbit[0], 0u);
  const std::size_t k = r.pitch_epoch_orbit[1];
  EXPECT_LE(r.day[k], 0.5);
  EXPECT_GT(r.day[k + 1], 0.5);  // the orbit flown at the epoch
  for (std::size_t j = 0; j < 2; ++j) {
    const std::size_t orbit = r.pitch_epoch_orbit[j];
    ModelSpec s = spec;
    s.apogee_km = r.apogee_km[orbit], s.perigee_km = r.perigee_km[orbit];
    s.inclination_deg = r.inclination[orbit] * 180 / pi, s.argument_of_perigee_deg = r.argument_of_perigee[orbit] * 180 / pi;
    const NonlinearPitchHistory h = simulate_nonlinear(make_pitch_model(s), 2 * pi / 180, 0, 2);
    // The orientation rebuilt from radians differs from the run's own degrees by an ulp or so.
    EXPECT_NEAR(r.pitch_max_abs_alpha_deg[j], h.max_abs_alpha * 180 / pi, 1e-9) << "epoch " << j;
    EXPECT_EQ(r.pitch_motion[j], to_string(h.motion));
  }
  // An epoch after the end names the day and the mission's length, before any verdict.
  o.pitch_epochs_days = {1e4};
  try {
    (void)run_mission(spec, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    char lasts[32];
    std::snprintf(lasts, sizeof lasts, "%.6g", r.lifetime_days);
    EXPECT_NE(what.find(std::string("pitch epoch day = 10000 lies outside the mission, which lasts ") + lasts + " d"),
              std::string::npos) << what;
  }
  o.pitch_epochs_days = {-1};
  expect_error(spec, o, "pitch_epochs_days = -1");
}

TEST(Mission, BadInputIsRefusedNamingTheValue) {
  const ModelSpec spec;
  MissionOptions o;
  ModelSpec polar = spec;
  polar.inclination_deg = 190;
  expect_error(polar, o, "inclination must be in [0, 180] deg, got 190");
  o.mass = 0;
  expect_error(spec, o, "mass_kg = 0");
  o = MissionOptions{};
  o.drag_coefficient = -1;
  expect_error(spec, o, "drag_coefficient = -1");
  o = MissionOptions{};
  o.reentry_altitude = 250e3;
  expect_error(spec, o, "reentry_altitude_km = 250 is not below the perigee");
  o = MissionOptions{};
  o.f107_days = {0, 10, 10};
  o.f107_values = {150, 150, 150};
  expect_error(spec, o, "row 3: day = 10 does not follow day = 10");
  o = MissionOptions{};
  o.f107_days = {0, 10};
  o.f107_values = {150, 300};
  expect_error(spec, o, "row 2");
  // A profile that stops above the re-entry altitude.
  ModelSpec high = spec;
  std::vector<double> h, rho;
  for (int km = 150; km <= 800; km += 10) h.push_back(km * 1e3), rho.push_back(exponential_density(km * 1e3));
  high.profile = DensityProfile(h, rho, Interpolation::pchip, "from 150 km");
  expect_error(high, MissionOptions{}, "reentry_altitude_km = 120 lies below the density profile 'from 150 km'");
}

TEST(Mission, ConfigurationKeysBecomeOptions) {
  Config c = parse_config(
      "[orbit]\ninclination_deg = 97.5\nargument_of_perigee_deg = 45\n"
      "[mission]\ndrag_coefficient = 2.5\nmass_kg = 3\nreentry_altitude_km = 130\nmax_years = 2\n"
      "f107_table = [[0, 150], [100, 120]]\n",
      "test.toml");
  const MissionOptions o = mission_options(c, model_from_config(c));
  EXPECT_EQ(model_from_config(c).argument_of_perigee_deg, 45);
  EXPECT_EQ(o.drag_coefficient, 2.5);
  EXPECT_EQ(o.mass, 3);
  EXPECT_EQ(o.reentry_altitude, 130e3);
  EXPECT_EQ(o.f107_days, (std::vector<double>{0, 100}));
  // Written back and read again: the same table.
  const Config again = parse_config(to_toml(c), "again");
  EXPECT_EQ(again.mission_f107_values, (std::vector<double>{150, 120}));
  EXPECT_EQ(again.model.inclination_deg, 97.5);
  for (const char* bad : {"[orbit]\ninclination_deg = 181\n", "[orbit]\nargument_of_perigee_deg = 360\n",
                          "[mission]\nmass_kg = 0\n", "[mission]\ndrag_coefficient = 0\n",
                          "[mission]\nf107_table = [[0, 150], [0, 120]]\n"}) {
    EXPECT_THROW((void)parse_config(bad, "bad.toml"), InputError) << bad;
  }
  try {
    (void)parse_config("[mission]\nf107_table = [[0, 150],\n [5, 120],\n [3, 100]]\n", "t.toml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.toml, line 4: mission.f107_table[2]: day = 3 does not follow day = 5"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace dipte
