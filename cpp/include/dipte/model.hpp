#pragma once
/// The DiPTE pitch model (docs/model.md): aerodynamic moments and the gravity-gradient
/// torque as one affine system over functions of time tabulated from a coefficient source.
/// This header is the only place the model's physics is written: every path (Floquet at a
/// point, charts, margins, the Lyapunov reduction, pitch histories) takes its weights.
/// SI units; angles in rad.
#include <memory>

#include <Eigen/Core>

#include "dipte/coefficient_source.hpp"
#include "dipte/forcing.hpp"
#include "dipte/periodic_system.hpp"

namespace dipte {

/// The vehicle. Defaults: the DiPTE 3U CubeSat, 4 kg as a uniform 0.1 x 0.1 x 0.3405 m box
/// flown long axis first. Body axes: x along the flow at alpha = 0, y the pitch axis (orbit
/// normal), z completing the triad.
struct Vehicle {
  double reference_area = 0.01;       ///< S_ref [m^2]
  double reference_length = 0.1;      ///< l_ref [m]
  double inertia = 0.042;             ///< J = I_yy, pitch moment of inertia [kg m^2]
  double inertia_xx = 0.02 / 3;       ///< I_xx, about the flow axis [kg m^2]: 4 (0.1^2 + 0.1^2) / 12
  double inertia_zz = 0.042;          ///< I_zz [kg m^2]
  /// sigma = (I_zz - I_xx) / J [-]: > 0 (a long body flown along track) destabilises.
  double sigma() const { return (inertia_zz - inertia_xx) / inertia; }
};
/// Throws InputError unless S, l and the inertias are finite and > 0 and the inertias
/// satisfy the triangle inequalities of a rigid body (|I_zz - I_xx| <= J <= I_xx + I_zz).
void validate(const Vehicle& vehicle);

/// A = S_ref l_ref^2 / (4 J) [m^2/kg]: d = A s w rho v, the one place A is written.
double area_factor(const Vehicle& vehicle);
/// The aerodynamic stiffness per unit rho v^2, 2 A s C_ma / l_ref [m/kg] (rad^-1 folded into
/// C_ma): k's weight on P, and with C_ma = 1 the nonlinear model's scale of C_m(alpha).
double aero_stiffness(const Vehicle& vehicle, double density_scale, double cma);

/// Non-dimensional pitch coefficients [-]. Only the sum w = C_mq + C_madot enters d(t).
struct AeroCoefficients {
  double cmq = -10;      ///< C_mq, pitch damping from pitch rate
  double cmadot = 0;     ///< C_madot, pitch damping from the angle-of-attack rate
  double cma = -1.635;   ///< C_ma, pitch stiffness (< 0: statically stable)
  // Lateral (roll-yaw) derivatives in the aircraft convention of docs/model.md's three-axis
  // axes: L = Q S l (C_lbeta beta + C_lp p^ + C_lr r^), N = Q S l (C_nbeta beta + C_np p^ +
  // C_nr r^), beta the sideslip [rad], p^ = omega_x l / (2 V), r^ = omega_z l / (2 V) [-].
  // They do not enter the pitch model.
  double clbeta = 0;     ///< C_lbeta, roll moment from sideslip [1/rad]
  double cnbeta = 0;     ///< C_nbeta, yaw moment from sideslip [1/rad] (> 0 restores yaw)
  double clp = 0;        ///< C_lp, roll moment from roll rate [-]
  double clr = 0;        ///< C_lr, roll moment from yaw rate [-]
  double cnp = 0;        ///< C_np, yaw moment from roll rate [-]
  double cnr = 0;        ///< C_nr, yaw moment from yaw rate [-] (< 0 damps)
  double damping_sum() const { return cmq + cmadot; }  ///< w
};

/// What the model includes besides the vehicle.
struct ModelOptions {
  Forcing forcing = Forcing::kepler;  ///< theta'' (none: the homogeneous equation, no f_g either)
  bool rate_coupling = false;         ///< add M_q (phi_rel' - omega_E cos i) to the forcing
  bool gravity_gradient = true;       ///< the gravity-gradient torque (false: the paper's model)
  double density_scale = 1;           ///< rho -> density_scale rho [-]
};

/// The DiPTE model's functions of time over one orbit, from a coefficient source, with V the
/// speed through the air (|v_rel| with the co-rotating atmosphere, v in still air) and gamma
/// the flight-path angle relative to the air (gamma_rel; docs/model.md):
/// P = rho V^2, Q = rho V, mu / r^3 with r = p / (1 + e cos nu):
///   0 P [kg/(m s^2)], 1 Q' [kg/(m^2 s^2)], 2 Q^2 [kg^2/(m^4 s^2)], 3 G = (mu/r^3) cos 2 gamma [1/s^2]
///   (b needs these four), 4 Q [kg/(m^2 s)] (d needs it), 5 (mu/r^3) sin 2 gamma [1/s^2],
///   6 theta'' = -phi_rel'' of the kepler forcing, 7 theta'' of the paper forcing [rad/s^2],
///   8 Q (phi_rel' - omega_E cos i) (Q phi_v' in still air).
class OrbitBasis final : public BasisFunctions {
 public:
  enum Index { P, Q_rate, Q_squared, G, Q, H, theta_kepler, theta_paper, Q_phi_rate, count };
  explicit OrbitBasis(std::shared_ptr<const CoefficientSource> source);
  double period() const override { return source_->orbit().period(); }
  int size() const override { return count; }
  int hill_size() const override { return 4; }
  int floquet_size() const override { return 5; }
  void evaluate(double t, double* f) const override;
  std::string name() const override { return "DiPTE model (" + source_->name() + ")"; }
  bool smooth() const override { return source_->smooth(); }
  std::vector<double> breakpoints() const override { return source_->breakpoints(); }
  int breakpoint_continuity() const override { return source_->breakpoint_continuity(); }
  int square_index(int j) const override { return j == Q ? Q_squared : -1; }
  const CoefficientSource& source() const { return *source_; }
  std::shared_ptr<const CoefficientSource> source_ptr() const { return source_; }

 private:
  std::shared_ptr<const CoefficientSource> source_;
};

/// The model's weights over OrbitBasis: the system's (b, d, d', k, f) and the moments
/// reported beside them. With A = S l^2 / (4 J), s the density scale:
///   d = A s w Q, k = (2 A s C_ma / l) P + 3 sigma G, b = -k + d'/2 - d^2/4,
///   f = theta'' - (3 sigma / 2) H (+ A s C_mq Q phi_v' with rate coupling).
struct ModelWeights {
  Weights system;
  Weights::Row pitch_rate_moment{};   ///< M_q [1/s]
  Weights::Row alpha_rate_moment{};   ///< M_adot [1/s]
  Weights::Row alpha_moment{};        ///< M_a, the aerodynamic stiffness [1/s^2]
  Weights::Row gravity_stiffness{};   ///< k_g [1/s^2]
  Weights::Row gravity_forcing{};     ///< f_g [rad/s^2]
};
/// Throws InputError for an invalid vehicle, non-finite coefficients or a density scale <= 0.
ModelWeights model_weights(const Vehicle& vehicle, const AeroCoefficients& coefficients,
                           const ModelOptions& options);
/// model_weights(...).system alone, the same numbers, without building the other rows.
Weights system_weights(const Vehicle& vehicle, const AeroCoefficients& coefficients, const ModelOptions& options);

/// Everything the pitch equation needs at one time.
struct PitchCoefficients {
  double pitch_rate_moment;   ///< M_q = A s C_mq rho v [1/s]
  double alpha_rate_moment;   ///< M_adot = A s C_madot rho v [1/s]
  double alpha_moment;        ///< M_a = (2 A s C_ma / l) rho v^2 [1/s^2]
  double gravity_stiffness;   ///< k_g = 3 sigma (mu / r^3) cos 2 gamma [1/s^2] (0 when off)
  double gravity_forcing;     ///< f_g = -(3 sigma / 2)(mu / r^3) sin 2 gamma [rad/s^2] (0 when off)
  double damping;             ///< d = M_q + M_adot [1/s]
  double damping_rate;        ///< d' [1/s^2]
  double stiffness;           ///< k = M_a + k_g [1/s^2]
  double hill;                ///< b = -k + d'/2 - d^2/4 [1/s^2]
  double forcing;             ///< theta'' + f_g [rad/s^2] (plus M_q phi_v' with rate coupling)
};

/// The same at many times, one array per quantity.
struct PitchCoefficientArrays {
  Eigen::ArrayXd pitch_rate_moment, alpha_rate_moment, alpha_moment, gravity_stiffness, gravity_forcing,
      damping, damping_rate, stiffness, hill, forcing;
};

class PitchModel {
 public:
  /// Throws InputError for an invalid vehicle, non-finite coefficients or density scale <= 0.
  PitchModel(std::shared_ptr<const CoefficientSource> source, Vehicle vehicle = {},
             AeroCoefficients coefficients = {}, ModelOptions options = {});

  PitchCoefficients at(double t) const;
  PitchCoefficientArrays at_times(const Eigen::Ref<const Eigen::ArrayXd>& t) const;
  double period() const { return basis_->period(); }  ///< T [s]
  /// A = S l^2 / (4 J) [m^2/kg]: d = A s w rho v (dipte::area_factor).
  double area_factor() const;

  /// The pitch equation as an affine system (forcing included; Floquet ignores it).
  const AffineSystem& system() const { return *system_; }
  std::shared_ptr<const AffineSystem> system_ptr() const { return system_; }
  const ModelWeights& weights() const { return weights_; }
  const OrbitBasis& basis() const { return *basis_; }
  std::shared_ptr<const OrbitBasis> basis_ptr() const { return basis_; }
  const CoefficientSource& source() const { return basis_->source(); }
  std::shared_ptr<const CoefficientSource> source_ptr() const { return basis_->source_ptr(); }
  const Vehicle& vehicle() const { return vehicle_; }
  const AeroCoefficients& coefficients() const { return coefficients_; }
  const ModelOptions& options() const { return options_; }
  Forcing forcing() const { return options_.forcing; }
  bool rate_coupling() const { return options_.rate_coupling; }
  bool gravity_gradient() const { return options_.gravity_gradient; }
  double density_scale() const { return options_.density_scale; }

 private:
  std::shared_ptr<const OrbitBasis> basis_;
  Vehicle vehicle_;
  AeroCoefficients coefficients_;
  ModelOptions options_;
  ModelWeights weights_;
  std::shared_ptr<const AffineSystem> system_;
};

}  // namespace dipte
