#include "dipte/attitude.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "detail/cvode.hpp"
#include "dipte/aero/coupling.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"
#include "dipte/pitch.hpp"

namespace dipte {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// The flow frame at flow direction phi [rad] (perifocal columns): x_F along the in-plane
// air-relative velocity, y_F = -h, z_F = x_F cross y_F.
Matrix3d flow_frame(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Matrix3d F;
  F << c, 0, -s,  //
      s, 0, c,    //
      0, -1, 0;
  return F;
}

// Body relative to the flow frame: pitch alpha about +h (-y), then yaw about z, then roll about x.
Matrix3d relative_rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(-pitch, Vector3d::UnitY()) * Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) *
          Eigen::AngleAxisd(roll, Vector3d::UnitX()))
      .toRotationMatrix();
}

// The Earth's rotation vector in perifocal axes [rad/s]: omega_E (sin i m + cos i h), m = h x n the
// in-plane direction 90 deg past the ascending node n = (cos omega_p, -sin omega_p, 0).
Vector3d air_rotation(const CoefficientSource& source) {
  if (!source.co_rotating()) return Vector3d::Zero();
  const Orbit& o = source.orbit();
  const double i = o.inclination(), w = o.argument_of_perigee();
  return earth_rotation_rate * Vector3d(std::sin(i) * std::sin(w), std::sin(i) * std::cos(w), std::cos(i));
}

struct Rhs {
  const PitchModel& model;
  const MomentCurve* curve;
  const aero::PanelAero* panels;  // the whole aerodynamic moment from the panels, when set
  Vector3d inertia;  // I_xx, I_yy, I_zz [kg m^2]
  Vector3d air;      // the air's rotation, perifocal [rad/s]
};

struct Torques {
  Vector3d gravity, aero;
  double sideslip;
};

Torques torques(const Rhs& r, double t, const double* y) {
  const PitchModel& model = r.model;
  const Environment env = model.source().at(t);
  const Orbit& orbit = model.source().orbit();
  const double e = orbit.eccentricity(), p = orbit.semi_latus_rectum();
  const Eigen::Quaterniond q = Eigen::Quaterniond(y[0], y[1], y[2], y[3]).normalized();
  const Matrix3d C = q.toRotationMatrix();  // body to perifocal
  const Vector3d omega(y[4], y[5], y[6]);
  const double nu = env.true_anomaly, cn = std::cos(nu), sn = std::sin(nu);
  const double u = 1 + e * cn, mu_r3 = earth_mu * (u / p) * (u / p) * (u / p);
  const Vector3d r_hat(cn, sn, 0), t_hat(-sn, cn, 0);
  Torques out{Vector3d::Zero(), Vector3d::Zero(), 0};
  if (model.gravity_gradient()) {
    const Vector3d rb = C.transpose() * r_hat;
    out.gravity = 3 * mu_r3 * rb.cross(r.inertia.cwiseProduct(rb));
  }
  // The air-relative velocity and the body's rate relative to the air, in body axes.
  const Vector3d v_rel = env.flow_radial * r_hat + env.flow_transverse * t_hat + env.crossflow * Vector3d::UnitZ();
  const Vector3d vb = C.transpose() * v_rel;
  const Vector3d w_rel = omega - C.transpose() * r.air;
  const double alpha = std::atan2(-vb.z(), vb.x());
  out.sideslip = std::asin(std::clamp(vb.y() / vb.norm(), -1.0, 1.0));
  const AeroCoefficients& k = model.coefficients();
  const Vehicle& vehicle = model.vehicle();
  const double V = env.speed, l = vehicle.reference_length;
  const double qsl = 0.5 * model.density_scale() * env.density * V * V * vehicle.reference_area * l;
  const double hat = l / (2 * V);  // p^ = omega_x l / (2V) [s]
  if (r.panels != nullptr) {
    // The panel model's axes are these turned by 180 deg about x (y' = -y, z' = -z): the flow
    // direction, the rate and the moment change the signs of their y and z.
    const Vector3d flip(1, -1, -1);
    const aero::FlowPoint f = r.panels->at_flow(vb.cwiseProduct(flip), (hat * w_rel).cwiseProduct(flip));
    out.aero = qsl * f.moment.cwiseProduct(flip);
    return out;
  }
  const double cm = r.curve != nullptr ? r.curve->value(alpha) : k.cma * alpha;
  double alpha_rate_term = 0;
  if (k.cmadot != 0) {
    // alpha' from v_b' = C^T v_rel' - omega x v_b, with v_rel' = -mu r / r^3 - omega_air x v.
    const double radius = p / u, k_orbit = std::sqrt(earth_mu / p);
    const Vector3d v = k_orbit * e * sn * r_hat + k_orbit * u * t_hat;
    const Vector3d vb_rate = C.transpose() * (-mu_r3 * radius * r_hat - r.air.cross(v)) - omega.cross(vb);
    const double alpha_rate = (vb.z() * vb_rate.x() - vb.x() * vb_rate.z()) / (vb.x() * vb.x() + vb.z() * vb.z());
    alpha_rate_term = k.cmadot * hat * alpha_rate;
  }
  // The pitch moment acts about +h = -y_body; q^ = -omega_y relative to the air.
  const double pitch = qsl * (cm + k.cmq * hat * (-w_rel.y()) + alpha_rate_term);
  const double roll = qsl * (k.clbeta * out.sideslip + hat * (k.clp * w_rel.x() + k.clr * w_rel.z()));
  const double yaw = qsl * (k.cnbeta * out.sideslip + hat * (k.cnp * w_rel.x() + k.cnr * w_rel.z()));
  out.aero = Vector3d(roll, -pitch, yaw);
  return out;
}

void attitude_rhs(double t, const double* y, double* ydot, void* user) {
  const Rhs& r = *static_cast<const Rhs*>(user);
  const Torques m = torques(r, t, y);
  const Vector3d omega(y[4], y[5], y[6]);
  const Vector3d I = r.inertia;
  // q' = q (0, omega) / 2 (body rates; the norm is an invariant of this flow).
  ydot[0] = -0.5 * (y[1] * omega.x() + y[2] * omega.y() + y[3] * omega.z());
  ydot[1] = 0.5 * (y[0] * omega.x() + y[2] * omega.z() - y[3] * omega.y());
  ydot[2] = 0.5 * (y[0] * omega.y() + y[3] * omega.x() - y[1] * omega.z());
  ydot[3] = 0.5 * (y[0] * omega.z() + y[1] * omega.y() - y[2] * omega.x());
  const Vector3d rate = (m.gravity + m.aero - omega.cross(I.cwiseProduct(omega))).cwiseQuotient(I);
  ydot[4] = rate.x(), ydot[5] = rate.y(), ydot[6] = rate.z();
}

void require_kepler(const PitchModel& model) {
  if (model.forcing() != Forcing::kepler) {
    throw InputError("the attitude simulation needs the kepler forcing (the physical motion), got forcing '" +
                     to_string(model.forcing()) + "'");
  }
}

// The nearest value to x that differs from `previous` by less than pi (x given mod 2 pi).
double unwrap(double x, double previous) { return x - 2 * pi * std::round((x - previous) / (2 * pi)); }

}  // namespace

std::shared_ptr<const aero::PanelAero> attitude_panels(const aero::GeometryCoupling& coupling) {
  return std::make_shared<const aero::PanelAero>(coupling.input.mesh, coupling.options);
}

void validate(const AttitudeInitial& s) {
  require_finite(s.roll, "initial roll [rad]");
  require_finite(s.pitch, "initial pitch [rad]");
  require_finite(s.yaw, "initial yaw [rad]");
  require_finite(s.roll_rate, "initial roll rate [rad/s]");
  require_finite(s.pitch_rate, "initial pitch rate [rad/s]");
  require_finite(s.yaw_rate, "initial yaw rate [rad/s]");
  if (!(std::abs(s.yaw) < pi / 2)) {
    throw InputError("initial yaw = " + format_value(s.yaw) +
                     " rad: expected |yaw| < pi/2 (the pitch-yaw-roll angles are singular at 90 deg yaw)");
  }
}

AttitudeTorque attitude_torque(const PitchModel& model, const MomentCurve* curve, double t, const double* y,
                               const aero::PanelAero* panels) {
  require_kepler(model);
  if (curve != nullptr && panels != nullptr) {
    throw InputError("attitude torque: give a moment curve or the panel model, not both (the panels give the whole moment)");
  }
  const Vehicle& v = model.vehicle();
  const Rhs r{model, curve, panels, Vector3d(v.inertia_xx, v.inertia, v.inertia_zz), air_rotation(model.source())};
  const Torques m = torques(r, t, y);
  return AttitudeTorque{m.gravity, m.aero};
}

AttitudeHistory simulate_attitude(const PitchModel& model, const AttitudeInitial& initial, double orbits,
                                  const std::optional<MomentCurve>& curve, int points_per_orbit,
                                  const IntegratorOptions& options, std::shared_ptr<const aero::PanelAero> panels) {
  require_kepler(model);
  if (curve && panels) {
    throw InputError("simulate_attitude: give a moment curve or the panel model, not both (the panels give the whole "
                     "aerodynamic moment at every step)");
  }
  validate(initial);
  validate(options);
  const Eigen::ArrayXd times = orbit_time_grid(model.period(), orbits, points_per_orbit);
  const Vehicle& vehicle = model.vehicle();
  const MomentCurve* c = curve ? &*curve : nullptr;
  Rhs rhs{model, c, panels.get(), Vector3d(vehicle.inertia_xx, vehicle.inertia, vehicle.inertia_zz), air_rotation(model.source())};
  // The initial attitude and body rates from the angles and their rates against the flow
  // frame, which turns at phi_rel' about +h = -y_F.
  const Environment env0 = model.source().at(times[0]);
  const Matrix3d R = relative_rotation(initial.roll, initial.pitch, initial.yaw);
  const Matrix3d Rp = Eigen::AngleAxisd(-initial.pitch, Vector3d::UnitY()).toRotationMatrix();
  const Matrix3d Rpy = Rp * Eigen::AngleAxisd(initial.yaw, Vector3d::UnitZ()).toRotationMatrix();
  const Vector3d w_flow = Vector3d(0, -env0.flow_direction_rate - initial.pitch_rate, 0) +
                          Rp * Vector3d(0, 0, initial.yaw_rate) + Rpy * Vector3d(initial.roll_rate, 0, 0);
  const Vector3d omega0 = R.transpose() * w_flow;
  const Eigen::Quaterniond q0(flow_frame(env0.flow_direction) * R);
  double y[7] = {q0.w(), q0.x(), q0.y(), q0.z(), omega0.x(), omega0.y(), omega0.z()};
  detail::Cvode cvode(7, options, &attitude_rhs, &rhs);
  cvode.reset(times[0], y);
  const Eigen::Index n = times.size();
  AttitudeHistory h;
  h.time = times;
  h.quaternion.resize(n, 4), h.rate.resize(n, 3);
  h.roll.resize(n), h.pitch.resize(n), h.yaw.resize(n), h.sideslip.resize(n);
  h.moment_model = c ? MomentModel::curve : MomentModel::small_angle;
  h.panel_moment = panels != nullptr;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i > 0) cvode.advance(times[i], y);
    const Eigen::Quaterniond q = Eigen::Quaterniond(y[0], y[1], y[2], y[3]).normalized();
    h.quaternion.row(i) << q.w(), q.x(), q.y(), q.z();
    h.rate.row(i) << y[4], y[5], y[6];
    const Matrix3d Rel = flow_frame(model.source().at(times[i]).flow_direction).transpose() * q.toRotationMatrix();
    const double pitch = std::atan2(Rel(2, 0), Rel(0, 0));
    const double roll = std::atan2(-Rel(1, 2), Rel(1, 1));
    h.yaw[i] = std::asin(std::clamp(Rel(1, 0), -1.0, 1.0));
    h.pitch[i] = unwrap(pitch, i > 0 ? h.pitch[i - 1] : initial.pitch);
    h.roll[i] = unwrap(roll, i > 0 ? h.roll[i - 1] : initial.roll);
    h.sideslip[i] = torques(rhs, times[i], y).sideslip;
  }
  h.stats = cvode.stats();
  return h;
}

}  // namespace dipte
