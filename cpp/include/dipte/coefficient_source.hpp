#pragma once
/// Where rho(t), v(t), nu(t) and their rates over one orbit come from (docs/model.md):
/// `exact` (Kepler plus the interpolated profile, at any t) or `fit` (elliptic-basis
/// series through samples over one orbit). Both are T-periodic; SI units.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dipte/choice.hpp"
#include "dipte/atmosphere.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/orbit.hpp"

namespace dipte {

/// The orbit-dependent functions of time that every coefficient is built from. The flow is
/// the air-relative velocity v_rel = v - omega_E z x r (docs/model.md, "The co-rotating
/// atmosphere"); in still air (co-rotation off) v_rel = v and phi_rel = phi_v.
struct Environment {
  double density;             ///< rho [kg/m^3]
  double density_rate;        ///< d rho / dt [kg/m^3/s]
  double speed;               ///< speed through the air |v_rel| [m/s] (v in still air)
  double speed_rate;          ///< d|v_rel|/dt [m/s^2]
  double true_anomaly;        ///< nu [rad] (continuous in t)
  double true_anomaly_rate;   ///< dnu/dt [rad/s]
  double true_anomaly_accel;  ///< d^2 nu / dt^2 [rad/s^2]
  double flow_direction = 0;        ///< phi_rel = nu - gamma_rel + pi/2 [rad]: the inertial direction of v_rel's in-plane part
  double flow_direction_rate = 0;   ///< phi_rel' [rad/s]
  double flow_direction_accel = 0;  ///< phi_rel'' [rad/s^2]
  double flow_radial = 0;           ///< v_rel along r / r [m/s] (= r')
  double flow_transverse = 0;       ///< v_rel along h x r / r [m/s] (= r nu' - omega_E cos i r)
  double crossflow = 0;             ///< v_rel along the orbit normal h [m/s]: omega_E r sin i cos u
  double sideslip = 0;              ///< atan2(crossflow, in-plane |v_rel|) [rad], for three-axis models
  double air_turn_rate = 0;         ///< the air's in-plane rotation omega_E cos i [rad/s] (0 in still air)
  /// cos nu and sin nu [-] when the source has them (std::cos and std::sin of true_anomaly: the
  /// same bits), nan when not: the model's functions take them instead of computing them again.
  double cos_true_anomaly = std::numeric_limits<double>::quiet_NaN();
  double sin_true_anomaly = std::numeric_limits<double>::quiet_NaN();
};

/// The air-relative flow at true anomaly nu [rad] as functions of nu (docs/model.md, "The
/// co-rotating atmosphere"): with k = sqrt(mu/p), u = 1 + e cos nu, W = omega_E cos i,
/// x = k u - W p / u (transverse), y = k e sin nu (radial), w = omega_E sin i r cos(omega_p + nu).
/// In still air W = w = 0 and gamma_rel is the flight-path angle.
struct AirFlow {
  double speed;             ///< |v_rel| = sqrt(x^2 + y^2 + w^2) [m/s]
  double speed_nu;          ///< d|v_rel|/dnu [m/s/rad]
  double radial;            ///< y [m/s]
  double transverse;        ///< x [m/s]
  double crossflow;         ///< w [m/s]
  double sideslip;          ///< atan2(w, sqrt(x^2 + y^2)) [rad]
  double path_angle;        ///< gamma_rel = atan2(y, x) [rad]
  double path_angle_nu;     ///< d gamma_rel / dnu [-]
  double path_angle_nunu;   ///< d^2 gamma_rel / dnu^2 [1/rad]
  double turn_rate;         ///< W [rad/s]
  double cos_true_anomaly;  ///< cos nu [-], as computed for the above
  double sin_true_anomaly;  ///< sin nu [-]
};
AirFlow air_flow(const Orbit& orbit, double true_anomaly, bool co_rotating);
/// The environment's flow entries from air_flow and nu' [rad/s], nu'' [rad/s^2]:
/// phi_rel = nu - gamma_rel + pi/2, phi_rel' = (1 - gamma_nu) nu',
/// phi_rel'' = (1 - gamma_nu) nu'' - gamma_nunu nu'^2. The speed entries are left alone.
void set_flow(Environment& env, const AirFlow& flow);

/// Environment at any time t [s] after apogee.
class CoefficientSource {
 public:
  virtual ~CoefficientSource() = default;
  virtual Environment at(double t) const = 0;
  virtual const Orbit& orbit() const = 0;
  virtual std::string name() const = 0;  ///< "exact" or "fit"
  /// Whether the air turns with the Earth (v_rel) or is at rest (v_rel = v).
  virtual bool co_rotating() const = 0;
  /// rho(t) and v(t) smooth between the breakpoints (see PeriodicSystem::smooth).
  virtual bool smooth() const { return true; }
  /// Times in [0, T) [s] where rho(t) or a derivative may jump (see PeriodicSystem::breakpoints).
  virtual std::vector<double> breakpoints() const { return {}; }
  /// See PeriodicSystem::breakpoint_continuity.
  virtual int breakpoint_continuity() const { return -1; }
};

/// The times in [0, T) [s] where the orbit's altitude crosses one of `altitudes` [m]: the
/// nodes of an interpolated profile, where rho(h) has a kink (linear in log rho) or a jump
/// of its second derivative (PCHIP). From r = a (1 - e cos E) in closed form: cos E =
/// (1 - r / a) / e, twice per orbit for a node strictly between perigee and apogee, once at
/// perigee (T/2) or apogee (0) for a node at either.
std::vector<double> altitude_crossings(const Orbit& orbit, const std::vector<double>& altitudes);

/// Kepler's orbit and the interpolated density: rho' = (d rho / dh) r'.
class ExactSource final : public CoefficientSource {
 public:
  /// Throws InputError unless the profile covers the orbit's altitudes. co_rotating: the
  /// air turns with the Earth (default) or is at rest.
  ExactSource(Orbit orbit, DensityProfile profile, bool co_rotating = true);
  Environment at(double t) const override;
  const Orbit& orbit() const override { return orbit_; }
  std::string name() const override { return "exact"; }
  bool co_rotating() const override { return co_rotating_; }
  /// Both interpolations are smooth between the profile's nodes, which are the breakpoints.
  bool smooth() const override { return true; }
  std::vector<double> breakpoints() const override { return crossings_; }
  /// PCHIP in log rho has a continuous first derivative at the nodes, linear in log rho not.
  int breakpoint_continuity() const override { return profile_.interpolation() == Interpolation::pchip ? 1 : 0; }
  const DensityProfile& profile() const { return profile_; }

 private:
  Orbit orbit_;
  DensityProfile profile_;
  std::vector<double> crossings_;  // altitude_crossings of the profile's nodes
  bool co_rotating_;
};

/// How samples over one orbit are taken.
enum class Sampling {
  uniform,  ///< t_i = i T / N from Kepler and the profile
  paper,    ///< the paper's: altitudes 700 -> 200 km in 2 km steps (N / 2 of them, i.e. the
            ///< span from apogee to perigee in N/2 - 1 equal steps), mirrored and laid on
            ///< uniform times; speed by vis-viva at that altitude; nu = pi + i (359 deg) / (N - 1)
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<Sampling>& sampling_choices();
Sampling parse_sampling(const std::string& name);
std::string to_string(Sampling sampling);

/// Samples over one orbit at t_i = i T / N.
struct OrbitSamples {
  Eigen::ArrayXd time;                ///< t_i [s]
  Eigen::ArrayXd density;             ///< rho [kg/m^3]
  Eigen::ArrayXd speed;               ///< speed through the air |v_rel| [m/s] (v in still air)
  Eigen::ArrayXd equation_of_centre;  ///< nu - M [rad] (periodic, unlike nu)
};
/// N >= 4 (even for `paper` sampling); the profile must cover the orbit. co_rotating: the
/// speed is |v_rel| (the air turning with the Earth) or v (air at rest).
OrbitSamples sample_orbit(const Orbit& orbit, const DensityProfile& profile, int samples = 502,
                          Sampling sampling = Sampling::uniform, bool co_rotating = true);
/// Exact (Kepler and profile) values at the given times [s].
OrbitSamples sample_exact(const Orbit& orbit, const DensityProfile& profile,
                          const Eigen::Ref<const Eigen::ArrayXd>& times, bool co_rotating = true);

/// Options of the `fit` source: one basis per fitted quantity. Density defaults to a
/// log target and H = 20; speed and the equation of centre (which changes sign) to a
/// linear target and H = 10, which already reaches rounding (measured: held-out max
/// relative error 1e-15 for v, 3e-12 for nu - M on the DiPTE orbit).
struct FitSourceOptions {
  BasisOptions density{};
  BasisOptions speed{BasisFamily::sncn, ArgumentScaling::periodic, FitTarget::linear, 10};
  BasisOptions equation_of_centre{BasisFamily::sncn, ArgumentScaling::periodic, FitTarget::linear, 10};
  int samples = 502;
  Sampling sampling = Sampling::uniform;
};

/// One fitted quantity: the fit and its residuals at the N held-out midpoints
/// t_i + T / (2N) against the exact source (for `paper` sampling this includes the
/// error of the paper's altitude-to-time mapping).
struct FittedQuantity {
  BasisFit fit;
  ResidualStats held_out;
};

/// Series fits of rho(t), |v_rel|(t) and the equation of centre nu(t) - M(t); derivatives
/// from the series, nu = M + (nu - M), nu' = n + (nu - M)', nu'' = (nu - M)''. The flow
/// direction's rates come from the fitted nu through air_flow (as the still-air forcing
/// always came from it).
class FitSource final : public CoefficientSource {
 public:
  /// co_rotating: fit |v_rel| (the air turning with the Earth, default) or v (air at rest).
  FitSource(const Orbit& orbit, const DensityProfile& profile, const FitSourceOptions& options = {},
            bool co_rotating = true);
  Environment at(double t) const override;
  const Orbit& orbit() const override { return orbit_; }
  std::string name() const override { return "fit"; }
  bool co_rotating() const override { return co_rotating_; }

  const FittedQuantity& density() const { return density_; }
  const FittedQuantity& speed() const { return speed_; }
  const FittedQuantity& equation_of_centre() const { return eoc_; }
  const FitSourceOptions& options() const { return options_; }
  const OrbitSamples& samples() const { return samples_; }    ///< what was fitted
  const OrbitSamples& held_out() const { return held_out_; }  ///< exact, at the midpoints

 private:
  Orbit orbit_;
  FitSourceOptions options_;
  bool co_rotating_;
  OrbitSamples samples_, held_out_;
  FittedQuantity density_, speed_, eoc_;
};

/// The held-out midpoints t_i + T / (2N), i = 0..N-1 [s].
Eigen::ArrayXd held_out_times(double period, int samples);

}  // namespace dipte
