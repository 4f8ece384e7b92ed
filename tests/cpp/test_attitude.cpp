// The three-axis attitude simulation (docs/attitude.md) against the nonlinear pitch equation
// (planar motion), the torque-free closed form of an axisymmetric body and the conservation of
// angular momentum and energy, and the linear roll-yaw equations of a circular orbit
// (Hughes, "Spacecraft Attitude Dynamics", ch. 9): their characteristic equation and the
// drift of a body with I_yy = I_zz.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <Eigen/Geometry>

#include "dipte/aero/coupling.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/attitude.hpp"
#include "dipte/errors.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"

using namespace dipte;

namespace {

constexpr double deg = pi / 180;

IntegratorOptions tight() { return IntegratorOptions{Method::adams, 1e-12, 1e-14, 1000000}; }

AeroCoefficients no_aero() {
  AeroCoefficients c;
  c.cma = c.cmq = c.cmadot = 0;
  return c;
}

// A circular orbit (400 km) in still air: the flow frame is the orbit frame, turning at n.
PitchModel circular(double ixx, double iyy, double izz, AeroCoefficients c, bool gravity_gradient = true) {
  ModelSpec s;
  s.co_rotating = false;
  s.apogee_km = s.perigee_km = 400;
  s.coefficients = c;
  s.options.gravity_gradient = gravity_gradient;
  s.vehicle.inertia_xx = ixx, s.vehicle.inertia = iyy, s.vehicle.inertia_zz = izz;
  return make_pitch_model(s);
}

Eigen::Vector3d inertia_of(const PitchModel& m) {
  return {m.vehicle().inertia_xx, m.vehicle().inertia, m.vehicle().inertia_zz};
}

Eigen::Vector3d rate_at(const AttitudeHistory& h, Eigen::Index i) { return h.rate.row(i).transpose().matrix(); }

// C I omega [kg m^2/s] in perifocal axes at sample i.
Eigen::Vector3d angular_momentum(const AttitudeHistory& h, const Eigen::Vector3d& I, Eigen::Index i) {
  const Eigen::Quaterniond q(h.quaternion(i, 0), h.quaternion(i, 1), h.quaternion(i, 2), h.quaternion(i, 3));
  return q.toRotationMatrix() * I.cwiseProduct(rate_at(h, i));
}

}  // namespace

// Roll and yaw start at zero and have no torque to leave it: the pitch of the three-axis run is
// the nonlinear pitch equation's alpha, in still and in co-rotating air, with the small-angle
// C_m and with a moment curve, and with C_madot (whose alpha' the attitude run forms from v_b').
// One orbit from 2 deg: the default's forcing swings alpha to 77-210 deg there. The two are
// separate integrations (7 and 2 states) and agree to their tolerance: the difference falls
// with rtol (measured: 1e-8 at rtol 1e-12, 1e-9 at 1e-13). Without a curve the motion must stay
// below 180 deg: beyond it the pitch equation's C_ma alpha takes the unwrapped alpha, the
// attitude's the one in (-180, 180] (docs/attitude.md).
TEST(Attitude, PlanarMotionIsTheNonlinearPitch) {
  const auto difference = [](const PitchModel& model, const std::optional<MomentCurve>& curve, double rtol) {
    AttitudeInitial start;
    start.pitch = 2 * deg, start.pitch_rate = 1e-4;
    const IntegratorOptions o{Method::adams, rtol, 1e-2 * rtol, 1000000};
    const AttitudeHistory a = simulate_attitude(model, start, 1, curve, 100, o);
    const NonlinearPitchHistory p = simulate_nonlinear(model, start.pitch, start.pitch_rate, 1, curve, 100, o);
    EXPECT_EQ(a.time.size(), p.time.size());
    EXPECT_LT(a.roll.abs().maxCoeff(), 1e-12);
    EXPECT_LT(a.yaw.abs().maxCoeff(), 1e-12);
    if (!curve) EXPECT_LT(p.max_abs_alpha, pi);
    return (a.pitch - p.alpha).abs().maxCoeff();
  };
  for (bool co_rotating : {false, true}) {
    for (bool with_curve : {false, true}) {
      ModelSpec s;
      s.co_rotating = co_rotating;
      s.coefficients.cmadot = -3;
      const PitchModel model = make_pitch_model(s);
      const std::optional<MomentCurve> curve =
          with_curve ? std::optional<MomentCurve>(plate_moment_curve(-1.635)) : std::nullopt;
      const double coarse = difference(model, curve, 1e-11), fine = difference(model, curve, 1e-13);
      EXPECT_LT(fine, 5e-9) << "co_rotating " << co_rotating << ", curve " << with_curve;
      EXPECT_LT(fine, 0.2 * coarse) << "co_rotating " << co_rotating << ", curve " << with_curve;
    }
  }
}

// No torque at all: Euler's equations of an axisymmetric body (I_yy = I_zz = I_t) have the
// closed form omega_x constant and the transverse rate turning at Omega = (I_t - I_xx) omega_x / I_t:
// omega_y = omega_y0 cos Omega t + omega_z0 sin Omega t, omega_z = omega_z0 cos Omega t - omega_y0 sin Omega t.
// The angular momentum C I omega (inertial) and the energy omega . I omega / 2 are constant.
TEST(Attitude, TorqueFreeBodyHasTheClosedFormAndItsInvariants) {
  const PitchModel model = circular(0.02 / 3, 0.042, 0.042, no_aero(), false);
  AttitudeInitial start;
  start.roll = 0.3, start.pitch = -0.7, start.yaw = 0.4;
  start.roll_rate = 0.02, start.pitch_rate = 0.005, start.yaw_rate = -0.01;
  const AttitudeHistory h = simulate_attitude(model, start, 0.5, std::nullopt, 200, tight());
  const Eigen::Vector3d I = inertia_of(model);
  const Eigen::Vector3d w0 = rate_at(h, 0);
  const double Omega = (I.y() - I.x()) * w0.x() / I.y();
  const auto momentum = [&](Eigen::Index i) { return angular_momentum(h, I, i); };
  const Eigen::Vector3d H0 = momentum(0);
  const double E0 = 0.5 * w0.dot(I.cwiseProduct(w0));
  double worst_rate = 0, worst_H = 0, worst_E = 0;
  for (Eigen::Index i = 0; i < h.time.size(); ++i) {
    const double t = h.time[i], c = std::cos(Omega * t), s = std::sin(Omega * t);
    const Eigen::Vector3d exact(w0.x(), w0.y() * c + w0.z() * s, w0.z() * c - w0.y() * s);
    const Eigen::Vector3d w = rate_at(h, i);
    worst_rate = std::max(worst_rate, (w - exact).norm() / w0.norm());
    worst_H = std::max(worst_H, (momentum(i) - H0).norm() / H0.norm());
    worst_E = std::max(worst_E, std::abs(0.5 * w.dot(I.cwiseProduct(w)) - E0) / E0);
  }
  EXPECT_LT(worst_rate, 1e-9);
  EXPECT_LT(worst_H, 1e-9);
  EXPECT_LT(worst_E, 1e-9);
}

// The same invariants for a tri-axial body (no closed form needed), tumbling.
TEST(Attitude, TorqueFreeTriaxialBodyConservesMomentumAndEnergy) {
  const PitchModel model = circular(0.02, 0.042, 0.03, no_aero(), false);
  AttitudeInitial start;
  start.roll_rate = 0.03, start.pitch_rate = 0.02, start.yaw_rate = 0.01;
  const AttitudeHistory h = simulate_attitude(model, start, 0.5, std::nullopt, 200, tight());
  const Eigen::Vector3d I = inertia_of(model);
  const Eigen::Vector3d w0 = rate_at(h, 0);
  const auto momentum = [&](Eigen::Index i) { return angular_momentum(h, I, i); };
  const Eigen::Vector3d H0 = momentum(0);
  const double E0 = 0.5 * w0.dot(I.cwiseProduct(w0));
  for (Eigen::Index i = 0; i < h.time.size(); ++i) {
    const Eigen::Vector3d w = rate_at(h, i);
    ASSERT_LT((momentum(i) - H0).norm() / H0.norm(), 1e-9) << "t = " << h.time[i];
    ASSERT_LT(std::abs(0.5 * w.dot(I.cwiseProduct(w)) - E0) / E0, 1e-9) << "t = " << h.time[i];
  }
}

namespace {

// The growth rate s / n of the linear roll-yaw equations in a circular orbit:
// s^4 + (1 + 3 k_R + k_R k_Y) n^2 s^2 + 4 k_R k_Y n^4 = 0; max Re(s) / n.
double roll_yaw_growth(double ixx, double iyy, double izz) {
  const double kr = (iyy - izz) / ixx, ky = (iyy - ixx) / izz;
  const double b = 1 + 3 * kr + kr * ky, c = 4 * kr * ky;
  const std::complex<double> root = std::sqrt(std::complex<double>(b * b - 4 * c, 0));
  double growth = 0;
  for (const std::complex<double> x : {0.5 * (-b + root), 0.5 * (-b - root)}) {  // x = s^2 / n^2
    growth = std::max(growth, std::abs(std::sqrt(x).real()));  // s = +-sqrt(x)
  }
  return growth;
}

}  // namespace

// Gravity gradient alone, circular orbit: inertias inside the DeBra-Delp (Lagrange) region
// (I_yy > I_xx > I_zz) keep a small roll and yaw small; outside it (I_xx > I_yy > I_zz: k_Y < 0)
// they grow at the rate s of the characteristic equation.
TEST(Attitude, DeBraDelpStableAndUnstableInertias) {
  {
    const double ixx = 0.03, iyy = 0.042, izz = 0.02;
    ASSERT_EQ(roll_yaw_growth(ixx, iyy, izz), 0.0);
    const PitchModel model = circular(ixx, iyy, izz, no_aero());
    AttitudeInitial start;
    start.roll = start.yaw = 1e-3;
    const AttitudeHistory h = simulate_attitude(model, start, 20, std::nullopt, 100, tight());
    // Bounded: a sum of the two oscillations the initial state excites; their amplitudes are of
    // the order of the initial angles (the modes' shapes mix roll and yaw by O(1) factors).
    EXPECT_LT(h.roll.abs().maxCoeff(), 1e-2);
    EXPECT_LT(h.yaw.abs().maxCoeff(), 1e-2);
  }
  {
    const double ixx = 0.042, iyy = 0.03, izz = 0.02;
    const double s = roll_yaw_growth(ixx, iyy, izz);
    ASSERT_GT(s, 0.5);
    const PitchModel model = circular(ixx, iyy, izz, no_aero());
    const double n = 2 * pi / model.period();
    AttitudeInitial start;
    start.roll = start.yaw = 1e-10;
    const AttitudeHistory h = simulate_attitude(model, start, 5, std::nullopt, 100, tight());
    // After four orbits the growing mode leads the others by exp(4 s T) ~ 1e6: the angles grow
    // as exp(s n t), in a fixed ratio, still far below the nonlinear range (about 1e-4 rad).
    const Eigen::Index i4 = 400, i5 = 500;
    const double measured_roll = std::log(h.roll[i5] / h.roll[i4]) / (h.time[i5] - h.time[i4]);
    const double measured_yaw = std::log(h.yaw[i5] / h.yaw[i4]) / (h.time[i5] - h.time[i4]);
    EXPECT_NEAR(measured_roll / n, s, 1e-4 * s);
    EXPECT_NEAR(measured_yaw / n, s, 1e-4 * s);
  }
}

// I_yy = I_zz (as the default vehicle) in a circular orbit, gravity gradient only: roll has no
// restoring torque. The linear equations give omega_x = phi' - n psi constant and
// psi'' + n^2 psi = (1 - k_Y) n^2 psi_0, so from (phi_0, psi_0) at rest in the orbit frame roll
// drifts by -2 pi k_Y psi_0 per orbit (k_Y = (I_yy - I_xx) / I_zz; -0.3029 deg for 1 mrad at the
// default's k_Y = 0.8413). The default's I_xx < I_zz makes pitch unstable in a circular orbit
// (sigma > 0: a growth of 1e4 an orbit from the second-order pitch torque of roll times yaw), so
// the check takes I_xx = 0.06 kg m^2 (sigma < 0, k_Y = -0.4286, +0.1543 deg an orbit).
TEST(Attitude, SymmetricBodyRollDriftsAsTheLinearEquationsSay) {
  const double ixx = 0.06, iyy = 0.042, izz = 0.042;
  const PitchModel model = circular(ixx, iyy, izz, no_aero());
  AttitudeInitial start;
  start.roll = start.yaw = 1e-3;
  const AttitudeHistory h = simulate_attitude(model, start, 5, std::nullopt, 100, tight());
  const double ky = (iyy - ixx) / izz, per_orbit = -2 * pi * ky * start.yaw;
  for (int k = 1; k <= 5; ++k) {
    // Nonlinear terms enter at the relative order of the angles (up to 1.5e-2 rad by orbit 5).
    EXPECT_NEAR(h.roll[100 * k] - start.roll, k * per_orbit, 2e-2 * k * std::abs(per_orbit)) << "orbit " << k;
  }
}

TEST(Attitude, BadInputNamesTheValue) {
  const PitchModel model = make_pitch_model(ModelSpec{});
  AttitudeInitial start;
  start.yaw = 2.0;
  try {
    simulate_attitude(model, start, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("initial yaw = 2"), std::string::npos) << e.what();
  }
  start.yaw = 0, start.roll_rate = std::nan("");
  EXPECT_THROW(simulate_attitude(model, start, 1), InputError);
  EXPECT_THROW(simulate_attitude(model, AttitudeInitial{}, -1), InputError);
  ModelSpec paper;
  paper.options.forcing = Forcing::paper;
  try {
    simulate_attitude(make_pitch_model(paper), AttitudeInitial{}, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("forcing 'paper'"), std::string::npos) << e.what();
  }
}

namespace {

// A vehicle of the geometry model (aero.model = "geometry") on the default orbit in still air,
// its coefficients and inertias from the geometry, and its panel model: the 3U body with rear
// panels (data/vehicle_3u_rear_panels.toml), or a plain box with the centre of mass 2 cm forward.
// The box is symmetric about its pitch plane to rounding (a convex body: nothing shadowed, every
// face's moment that of its centroid); the 3U vehicle's ray-cast shadows are not: at alpha = 2
// deg its panels give C_l ~ 3e-5 and C_n ~ 1e-3 at zero sideslip (C_m = -1.03).
struct GeometryCase {
  ModelSpec spec;
  std::shared_ptr<const aero::PanelAero> panels;
  MomentCurve curve;
};

GeometryCase geometry_case(bool box = false) {
  ModelSpec s;
  s.co_rotating = false;
  aero::CouplingOptions o;
  o.co_rotating = false;
  const aero::GeometryVehicle v =
      box ? aero::parse_vehicle("[[box]]\nsize_m = [0.34, 0.1, 0.1]\ndivisions = 4\n[mass]\nmass_kg = 4.0\n"
                                "center_of_mass_m = [0.02, 0.0, 0.0]\ninertia_kg_m2 = [0.01, 0.05, 0.045]\n",
                                "box.toml")
          : aero::load_vehicle(std::string(DIPTE_DATA_DIR) + "/vehicle_3u_rear_panels.toml");
  auto g = std::make_shared<const aero::GeometryCoupling>(aero::couple_geometry(v, spec_orbit(s), s.profile, o));
  s.geometry = g;
  s.vehicle = g->vehicle, s.coefficients = g->coefficients;
  return {s, attitude_panels(*g), MomentCurve(g->curve.alpha.array(), g->curve.moment.array())};
}

}  // namespace

// The panel moment at one step is PanelAero::at_flow evaluated here directly: the air-relative
// velocity (still air: the orbital velocity) and the body rate in body axes, turned into the
// panel model's axes (y and z reversed), and its moment turned back, times q S l.
TEST(Attitude, PanelTorqueAtAStepIsThePanelModelDirectly) {
  const GeometryCase g = geometry_case();
  const PitchModel model = make_pitch_model(g.spec);
  const double t = 0.3 * model.period();
  const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  const double y[7] = {q.w(), q.x(), q.y(), q.z(), 2e-3, -1.1e-3, 4e-4};
  const AttitudeTorque m = attitude_torque(model, nullptr, t, y, g.panels.get());
  // The reference, from the orbit and the panel model alone.
  const Environment env = model.source().at(t);
  const double nu = env.true_anomaly;
  const Orbit& orbit = model.source().orbit();
  const double e = orbit.eccentricity(), p = orbit.semi_latus_rectum(), k = std::sqrt(earth_mu / p);
  const Eigen::Vector3d r_hat(std::cos(nu), std::sin(nu), 0), t_hat(-std::sin(nu), std::cos(nu), 0);
  const Eigen::Vector3d v = k * e * std::sin(nu) * r_hat + k * (1 + e * std::cos(nu)) * t_hat;
  const Eigen::Matrix3d C = q.toRotationMatrix();
  const Eigen::Vector3d vb = C.transpose() * v, omega(y[4], y[5], y[6]), flip(1, -1, -1);
  const Vehicle& veh = model.vehicle();
  const double V = v.norm(), l = veh.reference_length;
  EXPECT_NEAR(env.speed, V, 1e-9 * V);
  const aero::FlowPoint f = g.panels->at_flow(vb.cwiseProduct(flip), (omega * l / (2 * V)).cwiseProduct(flip));
  const Eigen::Vector3d expected = 0.5 * env.density * V * V * veh.reference_area * l * f.moment.cwiseProduct(flip);
  EXPECT_LT((m.aero - expected).norm(), 1e-12 * expected.norm()) << m.aero.transpose() << " vs " << expected.transpose();
  EXPECT_GT(expected.norm(), 0);
  EXPECT_THROW(attitude_torque(model, &g.curve, t, y, g.panels.get()), InputError);
}

// Roll and yaw start at zero on a body symmetric about its pitch plane (the box): the panel
// moment keeps the motion planar, and its pitch is the nonlinear pitch equation's with the
// geometry's perigee curve C_m(alpha) (the same panels at the same flow, sampled every degree and
// splined) and its C_mq (the panels' rate moment is linear in q^ ~ 1e-8 here). One orbit from 2 deg.
TEST(Attitude, PanelMomentInThePitchPlaneIsTheNonlinearPitchWithTheGeometryCurve) {
  const GeometryCase g = geometry_case(true);
  const PitchModel model = make_pitch_model(g.spec);
  AttitudeInitial start;
  start.pitch = 2 * deg;
  const IntegratorOptions o{Method::adams, 1e-11, 1e-13, 1000000};
  const AttitudeHistory a = simulate_attitude(model, start, 1, std::nullopt, 100, o, g.panels);
  const NonlinearPitchHistory n = simulate_nonlinear(model, start.pitch, 0, 1, g.curve, 100, o);
  EXPECT_TRUE(a.panel_moment);
  EXPECT_LT(a.roll.abs().maxCoeff(), 1e-9);
  EXPECT_LT(a.yaw.abs().maxCoeff(), 1e-9);
  const double scale = n.alpha.abs().maxCoeff();
  EXPECT_LT((a.pitch - n.alpha).abs().maxCoeff(), 1e-5 * scale) << "max |alpha| " << scale;
}

// At small angles the panel moment is the derivative model's: the geometry's derivatives
// (C_ma, C_mq and C_lbeta ... C_nr at the perigee trim) are the panel moment's first-order terms,
// so the torques differ at second order: halving every angle and rate quarters the difference
// relative to the torque (a ratio near 1/2 would be a first-order mismatch: a sign or an axis).
TEST(Attitude, SmallAnglePanelTorqueIsTheDerivativeModelsToSecondOrder) {
  const GeometryCase g = geometry_case(true);
  const PitchModel model = make_pitch_model(g.spec);
  const double t = 0.5 * model.period();  // perigee, where the derivatives are taken
  const Environment env = model.source().at(t);
  auto relative_difference = [&](double scale) {
    AttitudeInitial s;
    s.roll = 0.02 * scale, s.pitch = 0.015 * scale, s.yaw = -0.01 * scale;
    // The attitude: the flow frame turned by the angles (pitch about +h, then yaw, then roll).
    const double c = std::cos(env.flow_direction), sn = std::sin(env.flow_direction);
    Eigen::Matrix3d F;
    F << c, 0, -sn, sn, 0, c, 0, -1, 0;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(-s.pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(s.roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
    const Eigen::Quaterniond q(F * R);
    const double y[7] = {q.w(), q.x(), q.y(), q.z(), 1e-3 * scale, -1.2e-3, -8e-4 * scale};
    const AttitudeTorque panel = attitude_torque(model, nullptr, t, y, g.panels.get());
    const AttitudeTorque linear = attitude_torque(model, nullptr, t, y);
    return (panel.aero - linear.aero).norm() / linear.aero.norm();
  };
  const double coarse = relative_difference(1), fine = relative_difference(0.5);
  EXPECT_LT(coarse, 0.05);
  EXPECT_LT(fine, 0.35 * coarse) << "coarse " << coarse << ", fine " << fine;
}
