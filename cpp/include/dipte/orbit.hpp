#pragma once
/// Two-body Kepler orbit (docs/model.md). SI units throughout: m, s, rad.
/// Time origin t = 0 at apogee: mean anomaly M(t) = pi + n t.
#include <Eigen/Core>

namespace dipte {

/// Equatorial Earth radius [m] and Earth's gravitational parameter [m^3/s^2].
inline constexpr double earth_radius = 6378.1363e3;
inline constexpr double earth_mu = 3.986004415e14;
inline constexpr double pi = 3.14159265358979323846;
/// The Earth's rotation rate about its axis z [rad/s] (the air co-rotates with it).
inline constexpr double earth_rotation_rate = 7.2921159e-5;
/// Default orbit orientation: inclination 51.6 deg (the ISS's, from which CubeSats such as
/// DiPTE are deployed) and argument of perigee 0 [deg]. The paper states neither.
inline constexpr double default_inclination_deg = 51.6;
inline constexpr double default_argument_of_perigee_deg = 0;

/// Solves Kepler's equation E - e sin E = M for the eccentric anomaly E [rad], to full
/// double precision, for any M [rad] and 0 <= e < 1. The result lies within pi of M
/// (E - M has the sign of sin M), so E is continuous in M across orbits.
double solve_kepler(double mean_anomaly, double eccentricity);

/// The orbit's state at one time. Angles are continuous in t (not reduced mod 2 pi):
/// true_anomaly - mean_anomaly is the equation of centre, in (-pi, pi).
struct OrbitState {
  double mean_anomaly;       ///< M [rad]
  double eccentric_anomaly;  ///< E [rad]
  double true_anomaly;       ///< nu [rad]
  double radius;             ///< r [m]
  double altitude;           ///< r - earth_radius [m] (spherical Earth)
  double speed;              ///< v [m/s], vis-viva
  double radius_rate;        ///< dr/dt [m/s]
  double speed_rate;         ///< dv/dt [m/s^2]
  double true_anomaly_rate;  ///< dnu/dt [rad/s]
  double true_anomaly_accel; ///< d^2nu/dt^2 [rad/s^2]
};

/// The same quantities for many times, one array per quantity (struct of arrays).
struct OrbitStates {
  Eigen::ArrayXd mean_anomaly, eccentric_anomaly, true_anomaly, radius, altitude, speed,
      radius_rate, speed_rate, true_anomaly_rate, true_anomaly_accel;
};

/// A Keplerian orbit about a point-mass Earth.
class Orbit {
 public:
  /// From apogee and perigee altitudes above the equatorial radius [km].
  /// Requires 0 <= perigee_km <= apogee_km, both finite. The orientation is the default
  /// (see with_orientation).
  static Orbit from_altitudes_km(double apogee_km, double perigee_km);
  /// From semi-major axis [m] (> 0) and eccentricity (0 <= e < 1), default orientation.
  static Orbit from_elements(double semi_major_axis, double eccentricity);
  /// The same orbit with inclination i [deg] in [0, 180] and argument of perigee omega_p
  /// [deg] in [0, 360) (InputError otherwise). They place the orbit plane and the perigee
  /// against the Earth's axis: only the co-rotating atmosphere sees them (docs/model.md).
  Orbit with_orientation(double inclination_deg, double argument_of_perigee_deg) const;

  double semi_major_axis() const { return a_; }      ///< a [m]
  double eccentricity() const { return e_; }         ///< e [-]
  double semi_latus_rectum() const { return p_; }    ///< p = a (1 - e^2) [m]
  double mean_motion() const { return n_; }          ///< n = sqrt(mu / a^3) [rad/s]
  double period() const { return period_; }          ///< T = 2 pi / n [s]
  double apogee_radius() const { return a_ * (1 + e_); }   ///< [m]
  double perigee_radius() const { return a_ * (1 - e_); }  ///< [m]
  double apogee_altitude() const { return apogee_radius() - earth_radius; }    ///< [m]
  double perigee_altitude() const { return perigee_radius() - earth_radius; }  ///< [m]
  double inclination() const { return inclination_; }                    ///< i [rad]
  double argument_of_perigee() const { return argument_of_perigee_; }    ///< omega_p [rad]
  double cos_inclination() const { return cos_i_; }  ///< cos i [-], kept: the air flow takes it at every evaluation
  double sin_inclination() const { return sin_i_; }  ///< sin i [-]
  double inclination_deg() const { return inclination_deg_; }            ///< i [deg], as given
  double argument_of_perigee_deg() const { return argument_of_perigee_deg_; }  ///< omega_p [deg], as given

  /// State at time t [s] after apogee; t must be finite.
  OrbitState state(double t) const;
  /// States at many times [s]; every t must be finite.
  OrbitStates states(const Eigen::Ref<const Eigen::ArrayXd>& t) const;

 private:
  Orbit(double a, double e);
  double a_, e_, p_, n_, period_;
  // Constants of state(t), computed once (the same expressions, the same bits as per call).
  double sqrt_1pe_, sqrt_1me_, sqrt_mu_p_, eta3_;  // sqrt(1 + e), sqrt(1 - e), sqrt(mu / p), (1 - e^2)^1.5
  double inclination_deg_ = default_inclination_deg, argument_of_perigee_deg_ = default_argument_of_perigee_deg;
  double inclination_ = default_inclination_deg * pi / 180, argument_of_perigee_ = 0;
  double cos_i_, sin_i_;  // of inclination_
};

}  // namespace dipte
