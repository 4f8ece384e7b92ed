// Free-molecular panel aerodynamics against closed forms written out here (docs/aero.md).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "dipte/aero/mass.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"

using namespace dipte;
using namespace dipte::aero;

namespace {

using dipte::pi;
const double k_boltzmann = 1.380649e-23;   // J/K
const double avogadro = 6.02214076e23;     // 1/mol

double deg(double d) { return d * pi / 180; }

// A flow with speed ratio s for T = 1000 K and M = 0.016 kg/mol.
FlowConditions flow_with_speed_ratio(double s) {
  FlowConditions f;
  f.temperature = 1000;
  f.molar_mass = 0.016;
  const double m = f.molar_mass / avogadro;
  f.speed = s * std::sqrt(2 * k_boltzmann * f.temperature / m);
  return f;
}

// sqrt(T_r / T) of Sentman's model from the dimensional temperatures:
// T_i = m V^2 / (3 k_B), T_r = T_i + alpha_E (T_w - T_i).
double sentman_ratio(const FlowConditions& f, double alpha_e, double t_wall) {
  const double m = f.molar_mass / avogadro;
  const double t_i = m * f.speed * f.speed / (3 * k_boltzmann);
  return std::sqrt((t_i + alpha_e * (t_wall - t_i)) / f.temperature);
}

// A unit square plate (S = 1 m^2) in the x-y plane at the origin, both sides meshed.
TriangleMesh unit_plate(int divisions = 1) {
  Plate p;
  p.edge_a = Eigen::Vector3d(1, 0, 0);
  p.edge_b = Eigen::Vector3d(0, 1, 0);
  p.divisions_a = p.divisions_b = divisions;
  return plate_mesh(p);
}

AeroOptions unit_options(const FlowConditions& flow, const GasSurface& surface) {
  AeroOptions o;
  o.reference_area = 1;
  o.reference_length = 1;
  o.flow = flow;
  o.surface = surface;
  return o;
}

// Icosphere of radius 1: an icosahedron subdivided `levels` times, vertices pushed to the sphere.
TriangleMesh icosphere(int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& x : v) x.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto middle = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& tri : f) {
      const int a = middle(tri[0], tri[1]), b = middle(tri[1], tri[2]), c = middle(tri[2], tri[0]);
      g.push_back({tri[0], a, c});
      g.push_back({tri[1], b, a});
      g.push_back({tri[2], c, b});
      g.push_back({a, b, c});
    }
    f = std::move(g);
  }
  return TriangleMesh(std::move(v), std::move(f), "icosphere");
}

// The 3U body with (optionally) four rear panels; sets the mesh only.
TriangleMesh cubesat(bool panels, double hinge = deg(30), int divisions = 1) {
  Box body;
  body.divisions = divisions;
  TriangleMesh m = box_mesh(body);
  if (panels) {
    RearPanels rp;
    rp.hinge_angle = hinge;
    rp.divisions = divisions;
    for (const Plate& p : rear_panel_plates(body, rp)) m = m.merged(plate_mesh(p));
  }
  return m;
}

}  // namespace

// Bird's closed forms for a flat plate, both sides exposed, diffuse re-emission
// (Molecular Gas Dynamics, free-molecular flat plate), at incidence alpha between the flow
// and the plate and reference area the plate's (one side):
//   C_D = 2 exp(-s^2 sin^2 a) / (sqrt(pi) s) + sin a (1 + 2 s^2) erf(s sin a) / s^2 + sqrt(pi) sin^2 a tau / s
//   C_L = cos a erf(s sin a) / s^2 + sqrt(pi) sin a cos a tau / s,   tau = sqrt(T_r / T).
TEST(AeroPanels, FlatPlateSentmanClosedForm) {
  for (double alpha_e : {1.0, 0.8}) {
    for (double s : {0.5, 2.0, 8.0}) {
      GasSurface g;
      g.energy_accommodation = alpha_e;
      g.wall_temperature = 300;
      const FlowConditions flow = flow_with_speed_ratio(s);
      const double tau = sentman_ratio(flow, alpha_e, g.wall_temperature);
      const PanelAero aero(unit_plate(), unit_options(flow, g));
      for (double a_deg : {-75.0, -10.0, 0.0, 5.0, 30.0, 60.0, 90.0}) {
        const double a = deg(a_deg), sa = std::sin(a), ca = std::cos(a);
        const double cd = 2 * std::exp(-s * s * sa * sa) / (std::sqrt(pi) * s) +
                          sa * (1 + 2 * s * s) * std::erf(s * sa) / (s * s) + std::sqrt(pi) * sa * sa * tau / s;
        const double cl = ca * std::erf(s * sa) / (s * s) + std::sqrt(pi) * sa * ca * tau / s;
        const AeroPoint p = aero.at(a);
        // Both sides are the same closed forms in double precision: agreement to rounding.
        EXPECT_NEAR(p.drag, cd, 1e-13 * (1 + cd)) << "s " << s << " alpha " << a_deg << " alpha_E " << alpha_e;
        EXPECT_NEAR(p.lift, cl, 1e-13 * (1 + std::abs(cl))) << "s " << s << " alpha " << a_deg;
        // Centre of pressure at the plate's centre, the moment reference: no pitch moment.
        EXPECT_NEAR(p.moment, 0, 1e-15);
        EXPECT_EQ(p.shadowed, 0);
      }
    }
  }
}

// Schaaf and Chambre with sigma_n = sigma_t = 1 re-emits at T_w: Bird's form with tau = sqrt(T_w / T);
// its specular limit (sigma_n = sigma_t = 0) tends to the hyperthermal specular plate as s grows.
TEST(AeroPanels, SchaafChambreAndHyperthermalSpecular) {
  const FlowConditions flow = flow_with_speed_ratio(3.0);
  GasSurface sc;
  sc.model = GasSurfaceModel::schaaf_chambre;
  sc.wall_temperature = 450;
  const PanelAero diffuse(unit_plate(), unit_options(flow, sc));
  const double tau = std::sqrt(450.0 / 1000.0), s = 3.0;
  for (double a_deg : {10.0, 45.0, 80.0}) {
    const double a = deg(a_deg), sa = std::sin(a);
    const double cd = 2 * std::exp(-s * s * sa * sa) / (std::sqrt(pi) * s) +
                      sa * (1 + 2 * s * s) * std::erf(s * sa) / (s * s) + std::sqrt(pi) * sa * sa * tau / s;
    EXPECT_NEAR(diffuse.at(a).drag, cd, 1e-13 * cd);
  }

  // Hyperthermal specular: C_p = 4 sin^2 a on the windward side, no shear, nothing leeward:
  // C_D = 4 sin^3 a, C_L = 4 sin^2 a cos a.
  GasSurface spec;
  spec.model = GasSurfaceModel::specular;
  const PanelAero newton(unit_plate(3), unit_options(flow, spec));
  for (double a_deg : {-30.0, 10.0, 45.0, 90.0, 120.0}) {
    const double a = deg(a_deg), sa = std::sin(a), ca = std::cos(a);
    const AeroPoint p = newton.at(a);
    EXPECT_NEAR(p.drag, 4 * std::abs(sa * sa * sa), 1e-14);
    EXPECT_NEAR(p.lift, 4 * sa * sa * ca * (sa > 0 ? 1 : -1), 1e-14);
  }

  // Schaaf and Chambre fully specular at s = 1000: the thermal terms are O(1/s) of the
  // directed ones (the erf and exp terms of the leeward side are exponentially small).
  sc.normal_accommodation = 0;
  sc.tangential_accommodation = 0;
  const PanelAero fast(unit_plate(), unit_options(flow_with_speed_ratio(1000), sc));
  const double a = deg(40), sa = std::sin(a);
  const double limit = 4 * sa * sa * sa;
  EXPECT_NEAR(fast.at(a).drag, limit, 2e-3 * limit);
  EXPECT_GT(std::abs(fast.at(a).drag - limit), 1e-7);  // not identical: the finite-s terms are there
}

// Sphere of radius R, diffuse re-emission at T_r, reference area pi R^2 (Bird):
//   C_D = (2 s^2 + 1) exp(-s^2) / (sqrt(pi) s^3) + (4 s^4 + 4 s^2 - 1) erf(s) / (2 s^4) + 2 sqrt(pi) tau / (3 s).
// A triangulated sphere converges to it: the flat facets' error falls as the square of the
// edge length, a factor 4 a level.
TEST(AeroPanels, SphereConvergesToClosedFormDrag) {
  for (double s : {1.5, 7.6}) {
    const FlowConditions flow = flow_with_speed_ratio(s);
    GasSurface g;
    g.energy_accommodation = 0.9;
    const double tau = sentman_ratio(flow, 0.9, g.wall_temperature);
    const double cd = (2 * s * s + 1) * std::exp(-s * s) / (std::sqrt(pi) * s * s * s) +
                      (4 * s * s * s * s + 4 * s * s - 1) * std::erf(s) / (2 * s * s * s * s) +
                      2 * std::sqrt(pi) * tau / (3 * s);
    std::vector<double> error, lift;
    for (int level = 2; level <= 5; ++level) {
      AeroOptions o = unit_options(flow, g);
      o.reference_area = pi;
      const PanelAero sphere(icosphere(level), o);
      const AeroPoint p = sphere.at(deg(17));
      EXPECT_EQ(p.shadowed, 0) << "a convex body shadows nothing";
      lift.push_back(std::abs(p.lift));  // 0 for the sphere; the facets' anisotropy for the mesh
      error.push_back(std::abs(p.drag - cd) / cd);
    }
    for (std::size_t k = 1; k < error.size(); ++k) {
      EXPECT_GT(error[k - 1] / error[k], 3.5) << "s " << s << " level " << k + 2;  // second order: ~4
      EXPECT_GT(lift[k - 1] / lift[k], 3.5) << "s " << s << " level " << k + 2;
    }
    EXPECT_LT(lift.back(), 2e-6) << "s " << s;
    EXPECT_LT(error.back(), 5e-4) << "s " << s;  // 20480 triangles
  }
}

TEST(AeroPanels, SymmetricBodyHasOddMomentAndZeroAtZero) {
  AeroOptions o;
  o.center_of_mass = Eigen::Vector3d(0.03, 0, 0);
  const PanelAero aero(cubesat(true, deg(30), 2), o);
  EXPECT_NEAR(aero.at(0).moment, 0, 1e-15);
  EXPECT_NEAR(aero.at(0).lift, 0, 1e-15);
  for (double a_deg : {3.0, 20.0, 45.0, 90.0, 135.0, 170.0}) {
    const AeroPoint plus = aero.at(deg(a_deg)), minus = aero.at(deg(-a_deg));
    // Mirror images under z -> -z: equal and opposite to rounding of sums of O(1) terms.
    EXPECT_NEAR(plus.moment, -minus.moment, 1e-13) << a_deg;
    EXPECT_NEAR(plus.drag, minus.drag, 1e-13) << a_deg;
    EXPECT_EQ(plus.shadowed, minus.shadowed) << a_deg;
    EXPECT_NE(plus.moment, 0);
  }
}

TEST(AeroPanels, SameFaceTriangulatedTwoWaysGivesTheSameCoefficients) {
  // A 0.3 x 0.2 m plate, off the moment reference so that the moment is not trivially 0:
  // once as a 1 x 1 grid (two triangles a side) and once as a fan about an off-centre point
  // (four triangles a side of unequal areas).
  const Eigen::Vector3d c(-0.2, 0, 0.05);
  const Eigen::Vector3d a(0.15, 0, 0), b(0, 0.1, 0);
  Plate p;
  p.center = c;
  p.edge_a = 2 * a;
  p.edge_b = 2 * b;
  const TriangleMesh grid = plate_mesh(p);
  const Eigen::Vector3d hub = c + 0.3 * a - 0.6 * b;
  std::vector<Eigen::Vector3d> v = {c - a - b, c + a - b, c + a + b, c - a + b, hub};
  std::vector<std::array<int, 3>> t;
  for (int k = 0; k < 4; ++k) {
    t.push_back({4, k, (k + 1) % 4});
    t.push_back({4, (k + 1) % 4, k});
  }
  const TriangleMesh fan(v, t, "fan");
  AeroOptions o;
  o.center_of_mass_outside = true;  // the moment reference is off the plate on purpose (above)
  const PanelAero one(grid, o), two(fan, o);
  for (double a_deg : {-150.0, -40.0, 5.0, 60.0}) {
    const AeroPoint x = one.at(deg(a_deg)), y = two.at(deg(a_deg));
    // Each side's force is affine in position over a flat face, so only rounding differs.
    EXPECT_NEAR(x.drag, y.drag, 1e-14 * std::abs(x.drag));
    EXPECT_NEAR(x.lift, y.lift, 1e-14 * (1 + std::abs(x.lift)));
    EXPECT_NEAR(x.moment, y.moment, 1e-14 * (1 + std::abs(x.moment)));
    EXPECT_NEAR(x.pitch_damping, y.pitch_damping, 1e-13 * (1 + std::abs(x.pitch_damping)));
  }
}

// The analytic derivatives (a Jacobian per panel) against central differences of the
// coefficients themselves: in the body rate q_hat (each panel moving at V + omega x r) and in alpha.
TEST(AeroPanels, DerivativesAgainstFiniteDifferences) {
  for (auto model : {GasSurfaceModel::sentman, GasSurfaceModel::schaaf_chambre, GasSurfaceModel::specular}) {
    AeroOptions o;
    o.center_of_mass = Eigen::Vector3d(0.04, 0.0, 0.01);
    o.surface.model = model;
    o.surface.energy_accommodation = 0.85;
    o.surface.normal_accommodation = 0.7;
    o.surface.tangential_accommodation = 0.9;
    o.flow = flow_with_speed_ratio(3.0);
    const PanelAero aero(cubesat(true, deg(40), 2), o);
    for (double a_deg : {7.0, 33.0, 100.0}) {
      const double a = deg(a_deg);
      // h = 1e-5: truncation h^2 C''' ~ 1e-10, rounding 1e-16 / h ~ 1e-11.
      const double h = 1e-5;
      const AeroPoint p = aero.at(a);
      const double fd_q = (aero.at(a, h).moment - aero.at(a, -h).moment) / (2 * h);
      EXPECT_NEAR(p.pitch_damping, fd_q, 1e-7 * (1 + std::abs(fd_q))) << to_string(model) << " " << a_deg;
      const AeroPoint lo = aero.at(a - h), hi = aero.at(a + h);
      ASSERT_EQ(lo.shadowed, hi.shadowed) << "the shadow changes inside the step: pick another angle";
      const double fd_a = (hi.moment - lo.moment) / (2 * h);
      EXPECT_NEAR(p.moment_slope, fd_a, 1e-7 * (1 + std::abs(fd_a))) << to_string(model) << " " << a_deg;
    }
    EXPECT_LT(aero.at(deg(7)).pitch_damping, 0) << "rear panels damp the pitch rate";
  }
}

// A unit plate A at x = 0 facing +x, a unit plate B at x = -1 offset by 0.5 in z. At alpha the
// ray from a point (-1, y, z) of B reaches x = 0 at z + tan alpha: B's windward side is hidden
// where that lies in A, so with tan alpha = 1/4 the quarter 0 < z < 1/4 of B is in shadow.
// Hyperthermal specular: C_D = 4 cos^3 alpha (1 + 3/4) with S = 1 m^2.
TEST(AeroPanels, PlateBehindPlateShadow) {
  Plate a, b;
  a.edge_a = Eigen::Vector3d(0, 1, 0);
  a.edge_b = Eigen::Vector3d(0, 0, 1);
  a.divisions_a = a.divisions_b = 8;
  b = a;
  b.center = Eigen::Vector3d(-1, 0, 0.5);
  GasSurface spec;
  spec.model = GasSurfaceModel::specular;
  const PanelAero aero(plate_mesh(a).merged(plate_mesh(b)), unit_options(flow_with_speed_ratio(8), spec));
  const double alpha = std::atan(0.25), c = std::cos(alpha), s = std::sin(alpha);
  const AeroPoint p = aero.at(alpha);
  EXPECT_NEAR(p.drag, 4 * c * c * c * 1.75, 1e-13);
  EXPECT_NEAR(p.lift, -4 * c * c * s * 1.75, 1e-13);
  EXPECT_EQ(p.shadowed, 2 * 8 * 2);  // two of B's eight rows of squares, two triangles each
  const AeroPoint head_on = aero.at(0);
  EXPECT_NEAR(head_on.drag, 4 * 1.5, 1e-13);  // half of B behind A
  const AeroPoint below = aero.at(std::atan(0.6));  // the shadow falls beyond B's far edge
  const double cb = std::cos(std::atan(0.6));
  EXPECT_NEAR(below.drag, 4 * cb * cb * cb * 2, 1e-13);
  EXPECT_EQ(below.shadowed, 0);
}

namespace {

// `count` random triangles: centres uniform in the cube [-1, 1]^3, corners within `size` of
// the centre (`large` for every tenth triangle).
TriangleMesh random_soup(std::mt19937_64& rng, int count, double size, double large) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> t;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    const double s = k % 10 == 0 ? large : size;
    for (int j = 0; j < 3; ++j) v.push_back(c + s * Eigen::Vector3d(u(rng), u(rng), u(rng)));
    t.push_back({3 * k, 3 * k + 1, 3 * k + 2});
  }
  return TriangleMesh(v, t, "soup");
}

// Whether the ray o + t d, t > t_min, meets a triangle other than `skip`, by testing every one:
// the plane crossing, then the three edge sides (a different test from the BVH's).
bool brute_force_hit(const TriangleMesh& mesh, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min,
                     std::size_t skip) {
  for (std::size_t k = 0; k < mesh.size(); ++k) {
    if (k == skip) continue;
    const Eigen::Vector3d p0 = mesh.vertex(k, 0), p1 = mesh.vertex(k, 1), p2 = mesh.vertex(k, 2);
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    const double dn = d.dot(n);
    if (dn == 0) continue;
    const double tt = (p0 - o).dot(n) / dn;
    if (tt <= t_min) continue;
    const Eigen::Vector3d x = o + tt * d;
    if ((p1 - p0).cross(x - p0).dot(n) >= 0 && (p2 - p1).cross(x - p1).dot(n) >= 0 &&
        (p0 - p2).cross(x - p2).dot(n) >= 0) {
      return true;
    }
  }
  return false;
}

}  // namespace

// The BVH's any-hit query against testing every triangle, for random rays in a random soup.
TEST(AeroPanels, BvhMatchesBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const TriangleMesh mesh = random_soup(rng, 3000, 0.05, 0.05);
  const Bvh bvh(mesh);
  int hits = 0;
  for (int r = 0; r < 4000; ++r) {
    const Eigen::Vector3d o(u(rng), u(rng), u(rng));
    Eigen::Vector3d d(u(rng), u(rng), u(rng));
    if (r % 4 == 0) d.y() = 0;  // pitch-plane rays, as the aerodynamics casts
    const bool brute = brute_force_hit(mesh, o, d, 1e-9, mesh.size());
    EXPECT_EQ(bvh.occluded(o, d, 1e-9, -1), brute) << "ray " << r;
    hits += brute;
  }
  EXPECT_GT(hits, 400);  // both outcomes are exercised
  EXPECT_LT(hits, 3600);
}

// The shadow masks (rays of neighbouring panels traced together as beams, nodes that keep their
// plane: shadowing.hpp) against casting every panel's ray at every other triangle, O(n^2), with a
// different intersection test, in many directions (in the pitch plane, along the axes with a -0
// component, and oblique). Two meshes: a random soup of 1500 triangles, some of them large, and
// a 3U body with four rear panels (flat faces, plates of two coincident sides). Each mask is
// exact: no ray passes within rounding of a triangle's edge (random coordinates; for the body,
// angles that do not line a centroid up with a grid line), so the two agree bit for bit.
TEST(AeroPanels, ShadowMaskMatchesBruteForce) {
  std::mt19937_64 rng(11);
  for (const TriangleMesh& mesh : {random_soup(rng, 1500, 0.08, 0.5), cubesat(true, deg(40), 6)}) {
    const Panels panels = mesh.panels();
    const Bvh bvh(mesh);
    const auto [lo, hi] = mesh.bounds();
    const double offset = 4e-6 * (hi - lo).maxCoeff();  // the origin's offset off the face (shadowing.hpp)
    std::vector<Eigen::Vector3d> directions{{1, -0.0, 0}, {-1, 0, -0.0}, {-0.0, 0, 1}, {0.3, -0.5, 0.8}, {-2, 1, 0.1}};
    for (int k = 0; k < 12; ++k) directions.emplace_back(std::cos(0.5 * k + 0.1), 0, std::sin(0.5 * k + 0.1));
    int shadowed = 0, facing = 0;
    for (const Eigen::Vector3d& d : directions) {
      const std::vector<std::uint8_t> mask = shadow_mask(bvh, d);
      ASSERT_EQ(mask.size(), mesh.size());
      for (std::size_t k = 0; k < mesh.size(); ++k) {
        const auto c = static_cast<Eigen::Index>(k);
        const Eigen::Vector3d n = panels.normal.col(c);
        bool hidden = false;
        if (n.dot(d) > 1e-12 * d.norm()) {
          ++facing;
          hidden = brute_force_hit(mesh, panels.centroid.col(c) + offset * n, d, 0, k);
        }
        EXPECT_EQ(mask[k], hidden ? 1 : 0) << "triangle " << k << " direction " << d.transpose();
        shadowed += hidden;
      }
    }
    // Both outcomes are common among the facing panels.
    EXPECT_GT(shadowed, facing / 10) << mesh.source();
    EXPECT_LT(shadowed, 4 * facing / 5) << mesh.source();
  }
}

// A 3U body flown long axis first: with the centre of mass at the centroid the pressure on the
// sides acts through it and C_ma is small; moving the centre of mass forward, or adding rear
// panels, makes it negative (restoring), and more so the further forward or the wider the panels.
TEST(AeroPanels, CubesatStabilityTrend) {
  AeroOptions o;
  const auto cma = [&](const TriangleMesh& m, double x_cm) {
    o.center_of_mass = Eigen::Vector3d(x_cm, 0, 0);
    const PanelAero aero(m, o);
    const AeroCurve c = aero.curve(Eigen::VectorXd::LinSpaced(361, -pi, pi));
    for (const Trim& t : aero.trims(c)) {
      if (std::abs(t.alpha) < 1e-9) return t;
    }
    ADD_FAILURE() << "no trim at alpha = 0";
    return Trim{};
  };
  const TriangleMesh bare = cubesat(false), winged = cubesat(true, deg(30)), open = cubesat(true, deg(60));
  const Trim centred = cma(bare, 0), forward = cma(bare, 0.03), further = cma(bare, 0.06);
  EXPECT_LT(std::abs(centred.moment_slope), 0.15 * std::abs(forward.moment_slope));
  EXPECT_LT(forward.moment_slope, 0);
  EXPECT_TRUE(forward.stable);
  EXPECT_LT(further.moment_slope, forward.moment_slope);
  const Trim panels = cma(winged, 0), wider = cma(open, 0);
  EXPECT_LT(panels.moment_slope, 0);
  EXPECT_TRUE(panels.stable);
  EXPECT_LT(panels.moment_slope, centred.moment_slope);
  EXPECT_LT(wider.moment_slope, panels.moment_slope);
  EXPECT_LT(panels.pitch_damping, 0);
}

TEST(AeroPanels, CurveIsTheSameBitsForAnyThreadCount) {
  AeroOptions o;
  o.center_of_mass = Eigen::Vector3d(0.02, 0.001, -0.003);
  const PanelAero aero(cubesat(true, deg(50), 3), o);
  const Eigen::VectorXd alpha = Eigen::VectorXd::LinSpaced(73, -pi, pi);
  const AeroCurve one = aero.curve(alpha, true, 1), two = aero.curve(alpha, true, 2);
  for (Eigen::Index i = 0; i < alpha.size(); ++i) {
    EXPECT_EQ(one.moment(i), two.moment(i));
    EXPECT_EQ(one.drag(i), two.drag(i));
    EXPECT_EQ(one.pitch_damping(i), two.pitch_damping(i));
    EXPECT_EQ(one.moment(i), aero.at(alpha(i)).moment);
  }
  EXPECT_GT(one.shadowed.maxCoeff(), 0) << "the panels shadow the body at some angles";
  // Without derivatives the sums take the split form (sum of scalars times A n, A r x n):
  // the same terms summed in another order, so equal to rounding.
  const AeroCurve fast = aero.curve(alpha, false, 2);
  for (Eigen::Index i = 0; i < alpha.size(); ++i) {
    EXPECT_NEAR(fast.moment(i), one.moment(i), 1e-13 * (1 + std::abs(one.moment(i))));
    EXPECT_NEAR(fast.drag(i), one.drag(i), 1e-13 * one.drag(i));
    EXPECT_NEAR(fast.lift(i), one.lift(i), 1e-13 * (1 + std::abs(one.lift(i))));
    EXPECT_LT((fast.moment_vector.col(i) - one.moment_vector.col(i)).norm(), 1e-13 * (1 + one.moment_vector.col(i).norm()));
    EXPECT_EQ(fast.shadowed(i), one.shadowed(i));
  }
  EXPECT_THROW(aero.curve(alpha, true, -1), InputError);
}

TEST(AeroPanels, BadOptionsAreRefused) {
  AeroOptions o;
  o.reference_area = 0;
  EXPECT_THROW(PanelAero(cubesat(false), o), InputError);
  o = AeroOptions{};
  o.surface.energy_accommodation = 1.2;
  EXPECT_THROW(PanelAero(cubesat(false), o), InputError);
  o = AeroOptions{};
  o.flow.temperature = -1;
  EXPECT_THROW(PanelAero(cubesat(false), o), InputError);
  EXPECT_THROW(gas_surface_model_from_string("newton"), InputError);
  const PanelAero ok(cubesat(false), AeroOptions{});
  EXPECT_THROW(ok.at(std::nan("")), InputError);
}

// A symmetric vehicle with rear panels trims nose first (stable) and tail first (unstable);
// the full circle's two ends are one attitude, reported once.
TEST(AeroPanels, TrimsOfASymmetricVehicle) {
  AeroOptions o;
  const PanelAero aero(cubesat(true, deg(30), 2), o);
  const AeroCurve c = aero.curve(Eigen::VectorXd::LinSpaced(361, -pi, pi));
  const std::vector<Trim> trims = aero.trims(c);
  int nose = 0, tail = 0;
  for (const Trim& t : trims) {
    if (std::abs(t.alpha) < 1e-9) {
      ++nose;
      EXPECT_TRUE(t.stable);
      EXPECT_LT(t.moment_slope, 0);
    } else if (std::abs(std::abs(t.alpha) - pi) < 1e-9) {
      ++tail;
      EXPECT_FALSE(t.stable);
      EXPECT_GT(t.moment_slope, 0);
    } else {
      // Any other trim has its mirror image at -alpha (C_m is odd), of the same stability.
      bool mirrored = false;
      for (const Trim& u : trims) mirrored |= std::abs(u.alpha + t.alpha) < 1e-8 && u.stable == t.stable;
      EXPECT_TRUE(mirrored) << t.alpha;
    }
  }
  EXPECT_EQ(nose, 1);
  EXPECT_EQ(tail, 1);
}
