#pragma once
/// Where rho(t), v(t), nu(t) and their rates over one orbit come from (docs/model.md):
/// `exact` (Kepler plus the interpolated profile, at any t) or `fit` (elliptic-basis
/// series through samples over one orbit). Both are T-periodic; SI units.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dipte/atmosphere.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/orbit.hpp"

namespace dipte {

/// The orbit-dependent functions of time that every coefficient is built from.
struct Environment {
  double density;             ///< rho [kg/m^3]
  double density_rate;        ///< d rho / dt [kg/m^3/s]
  double speed;               ///< v [m/s]
  double speed_rate;          ///< dv/dt [m/s^2]
  double true_anomaly;        ///< nu [rad] (continuous in t)
  double true_anomaly_rate;   ///< dnu/dt [rad/s]
  double true_anomaly_accel;  ///< d^2 nu / dt^2 [rad/s^2]
};

/// Environment at any time t [s] after apogee.
class CoefficientSource {
 public:
  virtual ~CoefficientSource() = default;
  virtual Environment at(double t) const = 0;
  virtual const Orbit& orbit() const = 0;
  virtual std::string name() const = 0;  ///< "exact" or "fit"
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
  /// Throws InputError unless the profile covers the orbit's altitudes.
  ExactSource(Orbit orbit, DensityProfile profile);
  Environment at(double t) const override;
  const Orbit& orbit() const override { return orbit_; }
  std::string name() const override { return "exact"; }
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
};

/// How samples over one orbit are taken.
enum class Sampling {
  uniform,  ///< t_i = i T / N from Kepler and the profile
  paper,    ///< the paper's: altitudes 700 -> 200 km in 2 km steps (N / 2 of them, i.e. the
            ///< span from apogee to perigee in N/2 - 1 equal steps), mirrored and laid on
            ///< uniform times; speed by vis-viva at that altitude; nu = pi + i (359 deg) / (N - 1)
};
Sampling parse_sampling(const std::string& name);
std::string to_string(Sampling sampling);

/// Samples over one orbit at t_i = i T / N.
struct OrbitSamples {
  Eigen::ArrayXd time;                ///< t_i [s]
  Eigen::ArrayXd density;             ///< rho [kg/m^3]
  Eigen::ArrayXd speed;               ///< v [m/s]
  Eigen::ArrayXd equation_of_centre;  ///< nu - M [rad] (periodic, unlike nu)
};
/// N >= 4 (even for `paper` sampling); the profile must cover the orbit.
OrbitSamples sample_orbit(const Orbit& orbit, const DensityProfile& profile, int samples = 502,
                          Sampling sampling = Sampling::uniform);
/// Exact (Kepler and profile) values at the given times [s].
OrbitSamples sample_exact(const Orbit& orbit, const DensityProfile& profile,
                          const Eigen::Ref<const Eigen::ArrayXd>& times);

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

/// Series fits of rho(t), v(t) and the equation of centre nu(t) - M(t); derivatives
/// from the series, nu = M + (nu - M), nu' = n + (nu - M)', nu'' = (nu - M)''.
class FitSource final : public CoefficientSource {
 public:
  FitSource(const Orbit& orbit, const DensityProfile& profile, const FitSourceOptions& options = {});
  Environment at(double t) const override;
  const Orbit& orbit() const override { return orbit_; }
  std::string name() const override { return "fit"; }

  const FittedQuantity& density() const { return density_; }
  const FittedQuantity& speed() const { return speed_; }
  const FittedQuantity& equation_of_centre() const { return eoc_; }
  const FitSourceOptions& options() const { return options_; }
  const OrbitSamples& samples() const { return samples_; }    ///< what was fitted
  const OrbitSamples& held_out() const { return held_out_; }  ///< exact, at the midpoints

 private:
  Orbit orbit_;
  FitSourceOptions options_;
  OrbitSamples samples_, held_out_;
  FittedQuantity density_, speed_, eoc_;
};

/// The held-out midpoints t_i + T / (2N), i = 0..N-1 [s].
Eigen::ArrayXd held_out_times(double period, int samples);

}  // namespace dipte
