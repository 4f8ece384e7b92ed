#pragma once
/// The pitch model (SPEC §5-8): aerodynamic moments, the damping d(t) and stiffness k(t)
/// of alpha'' = d alpha' + k alpha + theta'', Hill's b(t) and the forcing, from any
/// coefficient source. SI units; angles in rad.
#include <memory>

#include <Eigen/Core>

#include "dipte/coefficient_source.hpp"
#include "dipte/forcing.hpp"

namespace dipte {

/// The vehicle. Defaults: the DiPTE 3U CubeSat (SPEC §10-11).
struct Vehicle {
  double reference_area = 0.01;   ///< S_ref [m^2]
  double reference_length = 0.1;  ///< l_ref [m]
  double inertia = 0.042;         ///< J, transverse moment of inertia [kg m^2]
};

/// Non-dimensional pitch coefficients [-]. Only the sum w = C_mq + C_madot enters d(t).
struct AeroCoefficients {
  double cmq = -10;      ///< C_mq, pitch damping from pitch rate
  double cmadot = 0;     ///< C_madot, pitch damping from the angle-of-attack rate
  double cma = -1.635;   ///< C_ma, pitch stiffness (< 0: statically stable)
  double damping_sum() const { return cmq + cmadot; }  ///< w
};

/// Everything the pitch equation needs at one time.
struct PitchCoefficients {
  double pitch_rate_moment;   ///< M_q = A C_mq rho v [1/s]
  double alpha_rate_moment;   ///< M_adot = A C_madot rho v [1/s]
  double alpha_moment;        ///< M_a = k [1/s^2]
  double damping;             ///< d = M_q + M_adot = A w rho v [1/s]
  double damping_rate;        ///< d' = A w (rho' v + rho v') [1/s^2]
  double stiffness;           ///< k = (2 A C_ma / l) rho v^2 [1/s^2]
  double hill;                ///< b = -k + d'/2 - d^2/4 [1/s^2]
  double forcing;             ///< theta'' [rad/s^2] (plus M_q phi_v' with rate coupling)
};

/// The same at many times, one array per quantity.
struct PitchCoefficientArrays {
  Eigen::ArrayXd pitch_rate_moment, alpha_rate_moment, alpha_moment, damping, damping_rate,
      stiffness, hill, forcing;
};

class PitchModel {
 public:
  /// Throws InputError for non-finite values or S, l, J <= 0.
  PitchModel(std::shared_ptr<const CoefficientSource> source, Vehicle vehicle = {},
             AeroCoefficients coefficients = {}, Forcing forcing = Forcing::kepler,
             bool rate_coupling = false);

  PitchCoefficients at(double t) const;
  PitchCoefficientArrays at_times(const Eigen::Ref<const Eigen::ArrayXd>& t) const;
  double period() const { return source_->orbit().period(); }  ///< T [s]
  /// A = S l^2 / (4 J) [m^2/kg]: d = A w rho v.
  double area_factor() const { return area_factor_; }

  const CoefficientSource& source() const { return *source_; }
  std::shared_ptr<const CoefficientSource> source_ptr() const { return source_; }
  const Vehicle& vehicle() const { return vehicle_; }
  const AeroCoefficients& coefficients() const { return coefficients_; }
  Forcing forcing() const { return forcing_; }
  bool rate_coupling() const { return rate_coupling_; }

 private:
  std::shared_ptr<const CoefficientSource> source_;
  Vehicle vehicle_;
  AeroCoefficients coefficients_;
  Forcing forcing_;
  bool rate_coupling_;
  double area_factor_;
};

}  // namespace dipte
