// The lateral derivatives of the panel model (docs/attitude.md, "Lateral derivatives from the
// geometry") against central differences of the panel moments at perturbed flow directions and
// body rates, and the symmetries of a box: with the centre of mass at the centroid every moment
// derivative vanishes; with it forward, the square cross-section's quarter turn about x maps a
// sideslip beta onto an angle of attack -beta, so C_nbeta = -C_ma and C_nr = C_mq.
#include <gtest/gtest.h>

#include <cmath>

#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"

using namespace dipte;
using namespace dipte::aero;

namespace {

constexpr double kDeg = pi / 180;

// The panel model's axes: the vehicle moves along (cos alpha cos beta, -sin beta, sin alpha cos beta)
// for the three-axis sideslip beta (the three-axis y is -y here).
Eigen::Vector3d direction(double alpha, double beta) {
  return {std::cos(alpha) * std::cos(beta), -std::sin(beta), std::sin(alpha) * std::cos(beta)};
}

// C_l and C_n of the three-axis convention from a panel moment: (M_x, -M_z) / (q S l).
double roll_of(const FlowPoint& p) { return p.moment.x(); }
double yaw_of(const FlowPoint& p) { return -p.moment.z(); }

TriangleMesh body_with_panels() {
  Box body;
  TriangleMesh m = box_mesh(body);
  RearPanels rp;
  for (const Plate& p : rear_panel_plates(body, rp)) m = m.merged(plate_mesh(p));
  return m;
}

}  // namespace

TEST(AeroLateral, AtFlowIsAtInThePitchPlane) {
  AeroOptions o;
  o.center_of_mass = Eigen::Vector3d(0.03, 0.004, -0.006);
  const PanelAero aero(body_with_panels(), o);
  for (double a : {0.0, 7 * kDeg, 100 * kDeg}) {
    for (double q : {0.0, 0.01}) {
      const AeroPoint p = aero.at(a, q, false);
      const FlowPoint f = aero.at_flow(direction(a, 0), Eigen::Vector3d(0, q, 0));
      EXPECT_LT((f.moment - p.moment_vector).norm(), 1e-13 * (1 + p.moment_vector.norm())) << a << " " << q;
      EXPECT_LT((f.force - p.force).norm(), 1e-13 * (1 + p.force.norm())) << a << " " << q;
    }
  }
}

// Every derivative against a central difference of the panel moments (h = 1e-5: truncation
// h^2 C''' ~ 1e-10, rounding 1e-16 / h ~ 1e-11), on a body with no symmetry left (rear panels,
// centre of mass off every axis), at alpha = 0 and 7 deg.
TEST(AeroLateral, DerivativesAgainstFiniteDifferences) {
  for (auto model : {GasSurfaceModel::sentman, GasSurfaceModel::schaaf_chambre}) {
    AeroOptions o;
    o.center_of_mass = Eigen::Vector3d(0.03, 0.004, -0.006);
    o.surface.model = model;
    o.surface.energy_accommodation = 0.85;
    o.surface.normal_accommodation = 0.7;
    o.surface.tangential_accommodation = 0.9;
    const PanelAero aero(body_with_panels(), o);
    for (double a : {0.0, 7 * kDeg}) {
      const double h = 1e-5;
      const LateralDerivatives d = aero.lateral_derivatives(a);
      const FlowPoint b_hi = aero.at_flow(direction(a, h)), b_lo = aero.at_flow(direction(a, -h));
      ASSERT_EQ(b_hi.shadowed, b_lo.shadowed) << "the shadow changes inside the step";
      const Eigen::Vector3d u = direction(a, 0);
      const FlowPoint p_hi = aero.at_flow(u, Eigen::Vector3d(h, 0, 0)), p_lo = aero.at_flow(u, Eigen::Vector3d(-h, 0, 0));
      // r^ = omega_z' l / (2V) with z' = -z: the panel model's rate (0, 0, -r^).
      const FlowPoint r_hi = aero.at_flow(u, Eigen::Vector3d(0, 0, -h)), r_lo = aero.at_flow(u, Eigen::Vector3d(0, 0, h));
      const auto check = [&](double analytic, double fd, const char* name) {
        EXPECT_NEAR(analytic, fd, 1e-7 * (1 + std::abs(fd))) << name << " at alpha " << a << ", " << to_string(model);
      };
      check(d.clbeta, (roll_of(b_hi) - roll_of(b_lo)) / (2 * h), "C_lbeta");
      check(d.cnbeta, (yaw_of(b_hi) - yaw_of(b_lo)) / (2 * h), "C_nbeta");
      check(d.clp, (roll_of(p_hi) - roll_of(p_lo)) / (2 * h), "C_lp");
      check(d.cnp, (yaw_of(p_hi) - yaw_of(p_lo)) / (2 * h), "C_np");
      check(d.clr, (roll_of(r_hi) - roll_of(r_lo)) / (2 * h), "C_lr");
      check(d.cnr, (yaw_of(r_hi) - yaw_of(r_lo)) / (2 * h), "C_nr");
      // Not all of them vanish here (else the check above could not fail).
      EXPECT_GT(std::abs(d.clbeta) + std::abs(d.clr), 1e-6);
      EXPECT_GT(std::abs(d.cnbeta), 1e-3);
    }
  }
}

TEST(AeroLateral, CentredBoxHasNoMomentDerivatives) {
  const PanelAero aero(box_mesh(Box{}), AeroOptions{});
  const LateralDerivatives d = aero.lateral_derivatives(0);
  const double scale = std::abs(aero.lateral_derivatives(0).cnr) + 1;  // a damping that does not vanish
  EXPECT_LT(std::abs(d.cnbeta), 1e-13 * scale);
  EXPECT_LT(std::abs(d.clbeta), 1e-13 * scale);
  EXPECT_LT(std::abs(d.clr), 1e-13 * scale);
  EXPECT_LT(std::abs(d.cnp), 1e-13 * scale);
  EXPECT_LT(std::abs(aero.at(0).moment_slope), 1e-13 * scale);
  EXPECT_LT(d.cnr, 0);  // the long faces' shear damps the yaw rate
  EXPECT_LT(d.clp, 0);  // and the roll rate
}

// The box's cross-section is square: turning it a quarter about x maps the flow with sideslip
// beta onto the flow at alpha = -beta and body z onto -y, so N(beta) = -C_m(-beta): C_nbeta = -C_ma;
// the yaw rate r^ maps onto the pitch rate q^ = r^ in the same way: C_nr = C_mq. The reflections
// y -> -y and z -> -z leave no roll moment from sideslip or yaw rate.
TEST(AeroLateral, ForwardCentreOfMassGivesYawStiffnessMinusCma) {
  AeroOptions o;
  o.center_of_mass = Eigen::Vector3d(0.05, 0, 0);
  const PanelAero aero(box_mesh(Box{}), o);
  const AeroPoint pitch = aero.at(0);
  const LateralDerivatives d = aero.lateral_derivatives(0);
  ASSERT_LT(pitch.moment_slope, -0.1);  // forward: statically stable in pitch
  EXPECT_NEAR(d.cnbeta, -pitch.moment_slope, 1e-12 * std::abs(pitch.moment_slope));
  EXPECT_NEAR(d.cnr, pitch.pitch_damping, 1e-12 * std::abs(pitch.pitch_damping));
  EXPECT_GT(d.cnbeta, 0);
  EXPECT_LT(std::abs(d.clbeta), 1e-13);
  EXPECT_LT(std::abs(d.clr), 1e-13);
  EXPECT_LT(std::abs(d.cnp), 1e-13);
}

TEST(AeroLateral, BadFlowDirectionIsRefused) {
  const PanelAero aero(box_mesh(Box{}), AeroOptions{});
  EXPECT_THROW(aero.at_flow(Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(aero.at_flow(Eigen::Vector3d(std::nan(""), 0, 0)), InputError);
  EXPECT_THROW(aero.at_flow(Eigen::Vector3d::UnitX(), Eigen::Vector3d(0, INFINITY, 0)), InputError);
}
