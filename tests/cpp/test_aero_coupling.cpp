// The pitch model's coefficients and inertias from the geometry (aero.model = "geometry",
// docs/aero.md "Coupling into the pitch model"), checked against finite differences, closed
// forms written out here, and the configuration's one model path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dipte/aero/coupling.hpp"
#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/family.hpp"
#include "dipte/sweep.hpp"

using namespace dipte;
using namespace dipte::aero;

namespace {

const std::string kExample = std::string(DIPTE_DATA_DIR) + "/vehicle_3u_rear_panels.toml";
const Orbit kOrbit = Orbit::from_altitudes_km(700, 200);

// The message of the InputError f throws ("" if none).
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Config geometry_config(const std::string& extra = "") {
  return parse_config("[aero]\nmodel = \"geometry\"\nvehicle = \"" + kExample + "\"\n" + extra, "test.toml");
}

}  // namespace

TEST(AeroCoupling, ExampleVehicleAtPerigee) {
  const GeometryVehicle v = load_vehicle(kExample);
  CouplingOptions still;
  still.co_rotating = false;  // the reference speed is vis-viva's: the atmosphere at rest
  const GeometryCoupling g = couple_geometry(v, kOrbit, still);
  // Perigee speed by vis-viva, written out: v^2 = mu (2 / r_p - 1 / a).
  const double rp = earth_radius + 200e3, ra = earth_radius + 700e3, a = (ra + rp) / 2;
  const double vp = std::sqrt(earth_mu * (2 / rp - 1 / a));
  EXPECT_NEAR(g.options.flow.speed, vp, 1e-9 * vp);  // Kepler's equation at M = 2 pi: rounding only
  EXPECT_EQ(g.options.flow.temperature, v.flow.temperature);
  EXPECT_EQ(g.options.flow.molar_mass, v.flow.molar_mass);

  // The body and its four panels are symmetric about the x-y and x-z planes: a trim at 0, stable
  // with rear panels behind the centre of mass (docs/aero.md).
  EXPECT_EQ(g.trim.alpha, 0.0);
  EXPECT_TRUE(g.trim.stable);
  EXPECT_EQ(g.coefficients.cma, g.trim.moment_slope);
  EXPECT_EQ(g.coefficients.cmq, g.trim.pitch_damping);
  EXPECT_EQ(g.coefficients.cmadot, 0.0);
  EXPECT_LT(g.coefficients.cma, 0);
  EXPECT_LT(g.coefficients.cmq, 0);

  // C_ma and C_mq against central differences of C_m in alpha and in q_hat at the same flow.
  // Steps of 1e-4: the truncation error (h^2 / 6) C_m''' is about 1e-8 of C_ma here, and no
  // shadow edge crosses a triangle centroid within 1e-4 rad of alpha = 0 (the differences would
  // jump by a triangle's share, about 1e-3, if one did). Tolerance 1e-6 relative: 100 times the
  // truncation error, far below a shadow jump or a wrong sign or factor.
  const PanelAero direct(v.mesh, g.options);
  const double h = 1e-4;
  const double fd_alpha = (direct.at(h, 0, false).moment - direct.at(-h, 0, false).moment) / (2 * h);
  const double fd_rate = (direct.at(0, h, false).moment - direct.at(0, -h, false).moment) / (2 * h);
  EXPECT_NEAR(g.coefficients.cma, fd_alpha, 1e-6 * std::abs(fd_alpha));
  EXPECT_NEAR(g.coefficients.cmq, fd_rate, 1e-6 * std::abs(fd_rate));

  // Inertias from the parts, written out: a 3.6 kg solid box 0.34 x 0.1 x 0.1 m at the origin and
  // four 0.1 kg plates 0.2 x 0.1 m hinged at the rear edges (x = -0.17, on the faces at +-0.05)
  // and swept back 30 deg from the face: each centroid 0.1 m from its hinge along the panel.
  const double c30 = std::cos(pi / 6), s30 = std::sin(pi / 6), mp = 0.1, mb = 3.6;
  const double xp = -0.17 - 0.1 * c30, rp_out = 0.05 + 0.1 * s30;  // plate centroid: x, distance off the axis
  const double com_x = 4 * mp * xp / (mb + 4 * mp);
  EXPECT_NEAR(g.mass.center_of_mass.x(), com_x, 1e-15);
  const double dx = xp - com_x;
  // About its own centroid a thin plate with edges e_a, e_b has I = m (|e_a|^2 + |e_b|^2) / 12 I
  // - m (e_a e_a^T + e_b e_b^T) / 12. Plates on the +-z faces: e_a = 0.2 (-c30, 0, +-s30),
  // e_b = 0.1 e_y; on the +-y faces: e_a = 0.2 (-c30, +-s30, 0), e_b = 0.1 e_z.
  const double ea2 = 0.04, eb2 = 0.01;
  const double iyy_z = mp * (ea2 + eb2 - eb2) / 12, iyy_y = mp * (ea2 + eb2 - ea2 * s30 * s30) / 12;
  const double ixx_z = mp * (ea2 + eb2 - ea2 * c30 * c30) / 12;  // the same on the +-y faces
  const double box_yy = mb * (0.34 * 0.34 + 0.1 * 0.1) / 12, box_xx = mb * (0.1 * 0.1 + 0.1 * 0.1) / 12;
  const double J = box_yy + mb * com_x * com_x + 2 * (iyy_z + mp * (dx * dx + rp_out * rp_out)) +
                   2 * (iyy_y + mp * dx * dx);
  const double Ixx = box_xx + 4 * (ixx_z + mp * rp_out * rp_out);
  EXPECT_NEAR(g.vehicle.inertia, J, 1e-14);  // sums of a few terms of 1e-2: rounding only
  EXPECT_NEAR(g.vehicle.inertia_xx, Ixx, 1e-14);
  EXPECT_NEAR(g.vehicle.inertia_zz, J, 1e-14);  // the vehicle is symmetric under y <-> z
  EXPECT_EQ(g.vehicle.reference_area, 0.01);
  EXPECT_EQ(g.vehicle.reference_length, 0.1);
  EXPECT_EQ(g.curve.alpha.size(), 361);
}

TEST(AeroCoupling, CoefficientsAlongTheOrbit) {
  const GeometryVehicle v = load_vehicle(kExample);
  CouplingOptions options;
  options.orbit_samples = 5;
  options.co_rotating = false;  // the references' speeds are vis-viva's: the atmosphere at rest
  const GeometryCoupling g = couple_geometry(v, kOrbit, options);
  ASSERT_EQ(g.along_orbit.size(), 5u);
  EXPECT_NEAR(g.along_orbit.front().altitude, 200e3, 1e-6);  // perigee and apogee: rounding of a km-sized radius
  EXPECT_NEAR(g.along_orbit.back().altitude, 700e3, 1e-6);
  EXPECT_EQ(g.along_orbit.front().trim.moment_slope, g.coefficients.cma);
  double previous_speed = 1e300;
  for (const OrbitAeroSample& s : g.along_orbit) {
    // Each sample is the panel sum at that point's speed, evaluated directly here.
    AeroOptions o = g.options;
    o.flow.speed = kOrbit.state(s.time).speed;
    EXPECT_EQ(s.flow.speed, o.flow.speed);
    const AeroPoint p = PanelAero(v.mesh, o).at(s.trim.alpha);
    EXPECT_EQ(s.trim.alpha, 0.0);  // the symmetric vehicle stays trimmed at 0
    EXPECT_EQ(s.trim.moment_slope, p.moment_slope);
    EXPECT_EQ(s.trim.pitch_damping, p.pitch_damping);
    EXPECT_LT(s.flow.speed, previous_speed);  // slowing from perigee to apogee
    previous_speed = s.flow.speed;
  }
  // Only the speed ratio changes along the orbit (7.6 to 7.2): C_ma moves by well under 1 %.
  const double change = g.along_orbit.back().trim.moment_slope / g.coefficients.cma - 1;
  EXPECT_GT(std::abs(change), 0);
  EXPECT_LT(std::abs(change), 0.01);
}

// The flow from the atmosphere: V by vis-viva, T and M from the profile's columns, and the speed
// ratio s = V / sqrt(2 R T / M) written out here; each sample's coefficients are the panel sums at
// that flow. Perigee (200 km) is a table node, where the interpolant is the tabulated value; the
// orbit's altitude there carries ~1e-9 m of rounding, so T and M agree to ~1e-12 relative (the
// slope times 1e-9 m), and s, a square root of their ratio, to the same.
TEST(AeroCoupling, FlowConditionsFromTheDensityProfile) {
  const GeometryVehicle v = load_vehicle(kExample);
  const DensityProfile profile = DensityProfile::embedded("mean");
  CouplingOptions options;
  options.orbit_samples = 4;
  options.co_rotating = false;  // the references' speeds are vis-viva's: the atmosphere at rest
  const GeometryCoupling g = couple_geometry(v, kOrbit, profile, options);
  EXPECT_EQ(g.flow_source, FlowSource::profile);
  EXPECT_EQ(g.flow_origin, "the density profile 'embedded:mean'");
  const double rp = earth_radius + 200e3, ra = earth_radius + 700e3, a = (rp + ra) / 2;
  const double vp = std::sqrt(earth_mu * (2 / rp - 1 / a));
  std::size_t node = 0;
  while (profile.altitudes()[node] != 200e3) ++node;
  const double tp = profile.temperatures()[node], mp = profile.molar_masses()[node];
  EXPECT_NEAR(g.options.flow.speed / vp, 1, 1e-14);
  EXPECT_NEAR(g.options.flow.temperature / tp, 1, 1e-12);
  EXPECT_NEAR(g.options.flow.molar_mass / mp, 1, 1e-12);
  const double s_hand = vp / std::sqrt(2 * 8.31446261815324 * tp / mp);
  EXPECT_NEAR(g.speed_ratio / s_hand, 1, 1e-12);
  // The profile's 200 km gas (T = 976 K, M = 21.4 g/mol) is slower thermally than the vehicle
  // file's 1000 K atomic oxygen: s rises from 7.8 to 9.1.
  EXPECT_GT(g.speed_ratio, 8.5);
  EXPECT_LT(g.speed_ratio, 10);
  ASSERT_EQ(g.along_orbit.size(), 4u);
  for (const OrbitAeroSample& sample : g.along_orbit) {
    EXPECT_EQ(sample.flow.temperature, profile.temperature(sample.altitude));
    EXPECT_EQ(sample.flow.molar_mass, profile.molar_mass(sample.altitude));
    AeroOptions o = g.options;
    o.flow = sample.flow;
    const PanelAero direct(v.mesh, o);
    EXPECT_EQ(sample.speed_ratio, direct.speed_ratio());
    const AeroPoint p = direct.at(sample.trim.alpha);
    EXPECT_EQ(sample.trim.moment_slope, p.moment_slope);
    EXPECT_EQ(sample.trim.pitch_damping, p.pitch_damping);
    EXPECT_EQ(sample.drag, direct.at(sample.trim.alpha, 0, false).drag);  // the sum without derivatives
    EXPECT_NEAR(sample.drag, p.drag, 1e-13 * p.drag);                     // and with them, to rounding
  }
  EXPECT_EQ(g.along_orbit.front().trim.moment_slope, g.coefficients.cma);
  // Hotter, lighter gas towards apogee (1120 K, 12 g/mol at 700 km): s falls, C_D rises (more
  // thermal momentum per unit dynamic pressure).
  EXPECT_LT(g.along_orbit.back().speed_ratio, g.speed_ratio);
  EXPECT_GT(g.along_orbit.back().drag, g.along_orbit.front().drag);
  // A two-column profile gives the vehicle file's T and M: the same bits as no profile at all.
  const DensityProfile two(profile.altitudes(), profile.densities(), Interpolation::pchip, "two.txt");
  const GeometryCoupling w = couple_geometry(v, kOrbit, two, options), none = couple_geometry(v, kOrbit, options);
  EXPECT_EQ(w.flow_source, FlowSource::vehicle);
  EXPECT_NE(w.flow_origin.find("'two.txt' has no temperature and molar mass columns"), std::string::npos);
  EXPECT_EQ(w.options.flow.temperature, v.flow.temperature);
  EXPECT_EQ(w.options.flow.molar_mass, v.flow.molar_mass);
  EXPECT_EQ(w.coefficients.cma, none.coefficients.cma);
  EXPECT_EQ(w.along_orbit.back().trim.moment_slope, none.along_orbit.back().trim.moment_slope);
  // A profile that does not reach the apogee is refused before anything is computed.
  const DensityProfile short_table({100e3, 500e3}, {1e-9, 1e-12}, {500, 900}, {0.02, 0.016});
  EXPECT_NE(input_error([&] { couple_geometry(v, kOrbit, short_table, options); }).find("outside the density table"),
            std::string::npos);
}

TEST(AeroCoupling, GivenInertiasOfTheVehicleFileAreUsed) {
  const std::string text =
      "[[box]]\nsize_m = [0.34, 0.1, 0.1]\ndivisions = 4\n"
      "[rear_panels]\ncount = 4\nlength_m = 0.2\nwidth_m = 0.1\nhinge_angle_deg = 30\ndivisions = 4\n"
      "[mass]\nmass_kg = 4.0\ncenter_of_mass_m = [0.02, 0.0, 0.0]\ninertia_kg_m2 = [0.01, 0.05, 0.045]\n";
  const GeometryCoupling g = couple_geometry(parse_vehicle(text, "given.toml"), kOrbit);
  EXPECT_EQ(g.vehicle.inertia, 0.05);
  EXPECT_EQ(g.vehicle.inertia_xx, 0.01);
  EXPECT_EQ(g.vehicle.inertia_zz, 0.045);
  EXPECT_EQ(g.options.center_of_mass.x(), 0.02);
}

TEST(AeroCoupling, NoTrimNearTheFlowIsRefused) {
  // A box flown broadside (long axis along z) with the centre of mass 0.1 m up that axis: the
  // drag through the box's centre turns it until the long axis lies along the flow, so its
  // trims are at -90 deg (unstable) and +90 deg (stable) and none near alpha = 0.
  const std::string text =
      "[[box]]\nsize_m = [0.1, 0.1, 0.34]\nmass_kg = 1.0\ndivisions = 4\n"
      "[[point_mass]]\nposition_m = [0.0, 0.0, 0.15]\nmass_kg = 2.0\n";
  const std::string message = input_error([&] { couple_geometry(parse_vehicle(text, "broadside.toml"), kOrbit); });
  EXPECT_NE(message.find("broadside.toml: the trim nearest alpha = 0 at perigee is at 90 deg"), std::string::npos)
      << message;
}

TEST(AeroCoupling, OptionsAreChecked) {
  const GeometryVehicle v = load_vehicle(kExample);
  CouplingOptions o;
  o.orbit_samples = 1;
  EXPECT_NE(input_error([&] { couple_geometry(v, kOrbit, o); }).find("got 1"), std::string::npos);
  o.orbit_samples = 9, o.threads = -1;
  EXPECT_NE(input_error([&] { couple_geometry(v, kOrbit, o); }).find("threads"), std::string::npos);
  EXPECT_NE(input_error([] { nearest_trim({}, 0); }).find("no trim"), std::string::npos);
}

TEST(AeroCouplingConfig, GeometryGoesThroughTheOneModelPath) {
  const Config c = geometry_config();
  const ModelSpec m = model_from_config(c);
  ASSERT_TRUE(m.geometry);
  const GeometryCoupling g = couple_geometry(load_vehicle(kExample), spec_orbit(m), m.profile);
  EXPECT_EQ(m.geometry->flow_source, FlowSource::profile);  // the embedded profile has T and M
  EXPECT_EQ(m.coefficients.cma, g.coefficients.cma);
  EXPECT_EQ(m.coefficients.cmq, g.coefficients.cmq);
  EXPECT_EQ(m.coefficients.cmadot, 0.0);
  EXPECT_EQ(m.vehicle.inertia, g.vehicle.inertia);
  EXPECT_EQ(m.vehicle.inertia_xx, g.vehicle.inertia_xx);
  EXPECT_EQ(m.vehicle.inertia_zz, g.vehicle.inertia_zz);
  // The chart, and so every path that takes a chart spec, has the same model.
  const DipteChartSpec chart = chart_spec(c);
  EXPECT_EQ(chart.model.coefficients.cma, m.coefficients.cma);
  EXPECT_EQ(chart.model.vehicle.inertia, m.vehicle.inertia);
  // A chart file records where its design point came from.
  bool recorded = false;
  for (const auto& kv : DipteFamily(m).inputs()) recorded |= kv.name == "aero_vehicle" && kv.text == kExample;
  EXPECT_TRUE(recorded);
  // The default stays the given coefficients, without a geometry record.
  const ModelSpec plain = model_from_config(Config{});
  EXPECT_FALSE(plain.geometry);
  EXPECT_EQ(plain.coefficients.cma, AeroCoefficients{}.cma);
  // The configuration written back parses to the same model: the keys the geometry supplies
  // are comments, not values (which would be refused as given).
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("# cma: from aero.vehicle"), std::string::npos);
  const ModelSpec again = model_from_config(parse_config(text, "written.toml"));
  EXPECT_EQ(again.coefficients.cma, m.coefficients.cma);
  EXPECT_EQ(again.vehicle.inertia, m.vehicle.inertia);
}

TEST(AeroCouplingConfig, BadInputNamesTheKeyAndValue) {
  std::string e = input_error([] { parse_config("[aero]\nmodel = \"wing\"\n", "t.toml"); });
  EXPECT_NE(e.find("aero.model = 'wing' is not one of coefficients, geometry"), std::string::npos) << e;
  e = input_error([] { model_from_config(parse_config("[aero]\nmodel = \"geometry\"\n", "t.toml")); });
  EXPECT_NE(e.find("aero.model = 'geometry' needs aero.vehicle"), std::string::npos) << e;
  e = input_error([] {
    model_from_config(parse_config("[aero]\nmodel = \"geometry\"\nvehicle = \"no/such/vehicle.toml\"\n", "t.toml"));
  });
  EXPECT_NE(e.find("aero.vehicle = 'no/such/vehicle.toml': cannot open vehicle file"), std::string::npos) << e;
  e = input_error([] { check_config(geometry_config("[coefficients]\ncma = -3.0\n")); });
  EXPECT_NE(e.find("coefficients.cma is given (test.toml, line 5)"), std::string::npos) << e;
  e = input_error([] {
    Config c = geometry_config();
    apply_override(c, "vehicle.inertia_kg_m2=0.05");
    check_config(c);
  });
  EXPECT_NE(e.find("vehicle.inertia_kg_m2 is given (override 'vehicle.inertia_kg_m2=0.05')"), std::string::npos) << e;
  e = input_error([] { check_config(parse_config("[aero]\nvehicle = \"" + kExample + "\"\n", "t.toml")); });
  EXPECT_NE(e.find("aero.model = 'coefficients' does not use it"), std::string::npos) << e;
  e = input_error([] { parse_config("[aero]\norbit_samples = 1\n", "t.toml"); });
  EXPECT_NE(e.find("aero.orbit_samples = 1 is out of range"), std::string::npos) << e;
}

namespace {

// The example vehicle file with `from` replaced by `to` (once; the fragment must be there).
std::string example_with(const std::string& from, const std::string& to) {
  std::string text = load_vehicle(kExample).text;
  const auto at = text.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "no '" << from << "' in the example";
  return text.replace(at, from.size(), to);
}

// The spec model_from_config makes of a vehicle file with this text (a single-point run).
ModelSpec spec_of_vehicle(const std::string& text, const std::string& name) {
  const std::string path = testing::TempDir() + name;
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return model_from_config(parse_config("[aero]\nmodel = \"geometry\"\nvehicle = \"" + path + "\"\n", "t.toml"));
}

// The chart's Floquet phi over one axis, at each of its values.
std::vector<double> chart_phi(const ModelSpec& model, const SweepAxis& axis) {
  DipteChartSpec s;
  s.model = model;
  s.axes = {axis};
  return sweep_dipte(s).phi;
}

}  // namespace

// A geometric chart axis gives, at each of its values, the model a single run with that value in
// the vehicle file gives: the same C_ma, C_mq and inertias (the same bits: the trim at alpha = 0
// is found at the same node and evaluated by the same panel sum) and so the same Floquet phi.
TEST(AeroCouplingChart, GeometricAxesReproduceTheSinglePointModel) {
  const ModelSpec m = model_from_config(geometry_config());
  const GeometryFamily family(m);
  const int hinge = family.index("hinge_angle_deg"), alpha_e = family.index("energy_accommodation"),
            offset = family.index("com_offset_x_m");
  EXPECT_EQ(family.base_values()[static_cast<std::size_t>(hinge)], 30.0);
  EXPECT_EQ(family.base_values()[static_cast<std::size_t>(alpha_e)], 1.0);
  struct Case {
    int index;
    double value;
    std::string from, to;
  };
  const Case cases[] = {
      {hinge, 45, "hinge_angle_deg = 30", "hinge_angle_deg = 45"},
      {alpha_e, 0.9, "energy_accommodation = 1.0", "energy_accommodation = 0.9"},
  };
  for (const Case& c : cases) {
    std::vector<double> v = family.unset();
    v[static_cast<std::size_t>(c.index)] = c.value;
    const ModelParameters chart = family.parameters_at(v);
    const ModelSpec single = spec_of_vehicle(example_with(c.from, c.to), "changed.toml");
    EXPECT_EQ(chart.coefficients.cma, single.coefficients.cma) << c.to;
    EXPECT_EQ(chart.coefficients.cmq, single.coefficients.cmq) << c.to;
    EXPECT_EQ(chart.vehicle.inertia, single.vehicle.inertia) << c.to;
    EXPECT_EQ(chart.vehicle.inertia_xx, single.vehicle.inertia_xx) << c.to;
    EXPECT_EQ(chart.vehicle.inertia_zz, single.vehicle.inertia_zz) << c.to;
    const std::string name = family.parameter_names()[static_cast<std::size_t>(c.index)];
    const std::vector<double> phi = chart_phi(m, linear_axis(name, c.value, c.value, 1));
    const std::vector<double> at = chart_phi(single, linear_axis("cma", single.coefficients.cma, single.coefficients.cma, 1));
    ASSERT_EQ(phi.size(), 1u);
    EXPECT_EQ(phi[0], at[0]) << c.to;
  }
  // The hinge changes the mass model (the panels move), alpha_E does not.
  std::vector<double> v = family.unset();
  v[static_cast<std::size_t>(hinge)] = 60;
  EXPECT_NE(family.parameters_at(v).vehicle.inertia, m.vehicle.inertia);
  // The centre of mass moved along x with the inertias kept: a vehicle file giving [mass] with that
  // centre and the parts' inertias (diagonal: the vehicle is symmetric) is the single point.
  const aero::MassProperties& mass = m.geometry->mass;
  char given[400];
  std::snprintf(given, sizeof given, "\n[mass]\nmass_kg = %.17g\ncenter_of_mass_m = [%.17g, %.17g, %.17g]\n"
                "inertia_kg_m2 = [%.17g, %.17g, %.17g]\n", mass.mass, mass.center_of_mass.x() + 0.02,
                mass.center_of_mass.y(), mass.center_of_mass.z(), mass.inertia(0, 0), mass.inertia(1, 1),
                mass.inertia(2, 2));
  const ModelSpec forward = spec_of_vehicle(example_with("[flow]", std::string(given) + "\n[flow]"), "forward.toml");
  v = family.unset();
  v[static_cast<std::size_t>(offset)] = 0.02;
  const ModelParameters chart = family.parameters_at(v);
  EXPECT_EQ(chart.coefficients.cma, forward.coefficients.cma);
  EXPECT_EQ(chart.vehicle.inertia, forward.vehicle.inertia);
  // Registry values set in the same cell apply on top of the geometry's.
  const int cma = family.index("cma");
  v[static_cast<std::size_t>(cma)] = -3;
  EXPECT_EQ(family.parameters_at(v).coefficients.cma, -3);
  EXPECT_EQ(family.parameters_at(v).coefficients.cmq, forward.coefficients.cmq);
}

// The 3U's trend (as in AeroPanels.CubesatStabilityTrend): moving the centre of mass forward (+x)
// makes C_ma more negative, aft less; a chart over the offset shows it cell by cell.
TEST(AeroCouplingChart, CentreOfMassOffsetTrend) {
  const ModelSpec m = model_from_config(geometry_config());
  const GeometryFamily family(m);
  const int offset = family.index("com_offset_x_m");
  double previous = 0;
  for (double dx : {-0.04, -0.02, 0.0, 0.02, 0.04}) {
    std::vector<double> v = family.unset();
    v[static_cast<std::size_t>(offset)] = dx;
    const double cma = family.parameters_at(v).coefficients.cma;
    if (dx == 0.0) EXPECT_EQ(cma, m.coefficients.cma);  // no offset: the design point
    if (dx > -0.04) EXPECT_LT(cma, previous) << dx;
    previous = cma;
  }
  DipteChartSpec s;
  s.model = m;
  s.axes = {linear_axis("com_offset_x_m", -0.02, 0.02, 3)};
  EXPECT_EQ(sweep_dipte(s).phi.size(), 3u);
}

TEST(AeroCouplingChart, GeometricAxesAreChecked) {
  const ModelSpec m = model_from_config(geometry_config());
  const GeometryFamily family(m);
  std::string e = input_error([&] { family.check(family.index("hinge_angle_deg"), 200, "axis"); });
  EXPECT_NE(e.find("hinge_angle_deg = 200 is out of range (in [0, 180] deg)"), std::string::npos) << e;
  e = input_error([&] { family.check(family.index("energy_accommodation"), 1.5, "axis"); });
  EXPECT_NE(e.find("energy_accommodation = 1.5 is out of range (in [0, 1])"), std::string::npos) << e;
  e = input_error([] { GeometryFamily{ModelSpec{}}; });
  EXPECT_NE(e.find("need aero.model = 'geometry'"), std::string::npos) << e;
  Config c = Config{};
  c.axes = {{"hinge_angle_deg", 0, 60, 3, "linear"}};
  e = input_error([&] { chart_spec(c); });
  EXPECT_NE(e.find("'hinge_angle_deg' is a geometric parameter, which needs aero.model = 'geometry'"),
            std::string::npos) << e;
  // A trim pushed beyond 10 deg is refused naming the change: none here for the symmetric 3U, so
  // check the message path with an offset the trim survives and a hinge the parser refuses.
  std::vector<double> v = family.unset();
  v[static_cast<std::size_t>(family.index("hinge_angle_deg"))] = -5;
  e = input_error([&] { family.parameters_at(v); });
  EXPECT_NE(e.find("hinge angle"), std::string::npos) << e;
}
