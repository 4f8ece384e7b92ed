#pragma once
/// The nonlinear three-axis attitude simulation (docs/attitude.md): a rigid body with
/// principal inertias (I_xx, I_yy, I_zz) on the model's Kepler orbit, its attitude a unit
/// quaternion (no singular attitude), Euler's equations I omega' = M - omega x I omega, and the
/// torques of the pitch model in three dimensions:
/// - gravity gradient 3 mu / r^3 r_hat x I r_hat, exact (body axes);
/// - aerodynamics from the panel model of a geometry (aero.model = "geometry"): the moment of
///   aero::PanelAero::at_flow at the body-axis flow direction and body rate of every step
///   (attitude_panels), or else from the model's derivatives: pitch Q S l C_m(alpha) (C_ma alpha or a moment
///   curve) plus Q S l (l / 2V)(C_mq q^ + C_madot alpha'), roll and yaw
///   L = Q S l (C_lbeta beta + C_lp p^ + C_lr r^), N = Q S l (C_nbeta beta + C_np p^ + C_nr r^),
///   with the air-relative velocity v_rel (the co-rotating atmosphere when the source has it),
///   alpha = atan2(-v_z, v_x), beta = asin(v_y / |v_rel|) in body axes and the body rates
///   relative to the air.
/// Axes: the inertial frame is the perifocal one (X to perigee, Z = h the orbit normal); body x
/// along the flow at zero angles, y = -h, z = x cross y (nadir on a circular orbit). Angles are
/// reported against the flow frame (x_F along the in-plane air-relative velocity, y_F = -h) as
/// pitch alpha about +h (about -y), then yaw about z, then roll about x. SI units; angles in rad.
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "dipte/integrator.hpp"
#include "dipte/model.hpp"
#include "dipte/nonlinear_pitch.hpp"

namespace dipte {

namespace aero {
class PanelAero;
struct GeometryCoupling;
}  // namespace aero

/// Where the motion starts (t = 0, apogee), against the flow frame.
struct AttitudeInitial {
  double roll = 0;        ///< phi [rad]
  double pitch = 0;       ///< alpha [rad] (positive about +h)
  double yaw = 0;         ///< psi [rad]
  double roll_rate = 0;   ///< phi' [rad/s]
  double pitch_rate = 0;  ///< alpha' [rad/s] (relative to the turning flow frame)
  double yaw_rate = 0;    ///< psi' [rad/s]
};
/// Throws InputError naming the field unless every entry is finite and |yaw| < pi/2 (the
/// angle sequence's own singularity; the simulation itself has none).
void validate(const AttitudeInitial& initial);

/// A three-axis history on the uniform grid of orbit_time_grid.
struct AttitudeHistory {
  Eigen::ArrayXd time;        ///< t [s] from apogee
  Eigen::ArrayXXd quaternion; ///< (samples, 4): body to perifocal, scalar first (w, x, y, z) [-]
  Eigen::ArrayXd roll;        ///< phi [rad], unwrapped
  Eigen::ArrayXd pitch;       ///< alpha [rad], unwrapped (compare NonlinearPitchHistory::alpha)
  Eigen::ArrayXd yaw;         ///< psi [rad]
  Eigen::ArrayXXd rate;       ///< (samples, 3): body rates omega_x, omega_y, omega_z (inertial) [rad/s]
  Eigen::ArrayXd sideslip;    ///< beta = asin(v_y / |v_rel|) [rad]
  MomentModel moment_model = MomentModel::small_angle;
  /// The aerodynamic moment came from the panel model at every step (attitude_panels), not from
  /// moment_model and the derivatives.
  bool panel_moment = false;
  IntegratorStats stats;
};

/// The body-axis torque [N m] at time t [s] for the state y = (q_w, q_x, q_y, q_z, omega_x,
/// omega_y, omega_z) (quaternion body to perifocal, normalised here; body rates [rad/s]):
/// gravity gradient and aerodynamics separately, for tests and plots.
struct AttitudeTorque {
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  Eigen::Vector3d aero = Eigen::Vector3d::Zero();
};
/// Throws InputError unless the model's forcing is kepler (the physical motion; the paper's
/// forcing and none are linear-model variants only).
/// With `panels` the aerodynamic torque is the panel model's (curve must then be null).
AttitudeTorque attitude_torque(const PitchModel& model, const MomentCurve* curve, double t, const double* y,
                               const aero::PanelAero* panels = nullptr);

/// The panel model the simulation evaluates at every step for a geometry: the coupling's mesh at
/// its perigee flow (the speed ratio, temperature and surface of the perigee curve the nonlinear
/// pitch uses, docs/attitude.md "The panel moment"). The moment is
/// Q S l (C_l, -C_m, C_n)-like in the three-axis body axes: PanelAero::at_flow's M / (q S l) with
/// its y and z turned (y' = -y, z' = -z), at the flow direction of the air-relative velocity and
/// the body rate relative to the air, omega l / (2 V).
std::shared_ptr<const aero::PanelAero> attitude_panels(const aero::GeometryCoupling& coupling);

/// Integrates from t = 0 (apogee) over `orbits` periods (> 0), `points_per_orbit` (>= 4)
/// samples each. The vehicle (inertias I_xx, J = I_yy, I_zz), coefficients, density scale,
/// gravity-gradient switch and the air (still or co-rotating) come from the model; without a
/// curve the pitch moment is C_ma alpha (alpha in (-pi, pi]). With `panels` (attitude_panels) the
/// whole aerodynamic moment is the panel model's at every step, its rate terms included, in place
/// of the curve and every derivative; InputError when both a curve and panels are given.
AttitudeHistory simulate_attitude(const PitchModel& model, const AttitudeInitial& initial, double orbits,
                                  const std::optional<MomentCurve>& curve = std::nullopt,
                                  int points_per_orbit = default_points_per_orbit, const IntegratorOptions& options = {},
                                  std::shared_ptr<const aero::PanelAero> panels = nullptr);

}  // namespace dipte
