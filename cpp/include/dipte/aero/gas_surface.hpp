#pragma once
/// Gas-surface interaction of one flat panel in free-molecular flow, in closed form
/// (docs/aero.md). Everything is written in the panel's velocity relative to the gas divided by
/// the most probable thermal speed c = sqrt(2 k_B T / m): w = u / c, so that the speed ratio
/// is s = |w| and the normal speed ratio is a = w . n (> 0 when the panel faces the flow).
/// The force on a panel of area A is (rho c^2 / 2) A phi(w, n), with
///   phi = -P(a) n - sigma_t G(a) w_t / sqrt(pi),  w_t = w - a n,
///   G(a) = exp(-a^2) + sqrt(pi) a (1 + erf a),
///   P(a) = (2 - sigma_n) [a exp(-a^2) / sqrt(pi) + (1/2 + a^2)(1 + erf a)] + (sigma_n / 2) sqrt(T_r / T) G(a),
/// where T_r is the temperature of the re-emitted molecules. Dividing by the free-stream
/// dynamic pressure rho V^2 / 2 = (rho c^2 / 2) s^2 gives the usual pressure and shear
/// coefficients.
#include <string>

#include <Eigen/Core>

#include "dipte/choice.hpp"

namespace dipte::aero {

/// Universal gas constant [J/(mol K)] (2019 SI: N_A k_B exactly).
inline constexpr double gas_constant = 8.31446261815324;

enum class GasSurfaceModel {
  sentman,         ///< diffuse re-emission, T_r = T_i + alpha_E (T_w - T_i), T_i = m V^2 / (3 k_B) (default)
  schaaf_chambre,  ///< normal and tangential momentum accommodation sigma_n, sigma_t; re-emission at T_w
  specular,        ///< hyperthermal specular reflection (s -> infinity): C_p = 4 (V.n / V)^2, no shear
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<GasSurfaceModel>& gas_surface_model_choices();
std::string to_string(GasSurfaceModel model);
/// Throws InputError naming the accepted names (gas_surface_model_choices()).
GasSurfaceModel gas_surface_model_from_string(const std::string& name);

/// The free stream in body axes is set by the attitude; these are its magnitudes.
struct FlowConditions {
  double speed = 7800;        ///< V, the vehicle's speed relative to the atmosphere [m/s]
  double temperature = 1000;  ///< T, the atmosphere's kinetic temperature [K]
  double molar_mass = 0.016;  ///< M, the mean molar mass [kg/mol] (0.016: atomic oxygen)
  /// c = sqrt(2 R T / M) [m/s], the most probable thermal speed.
  double thermal_speed() const;
  /// s = V / c [-].
  double speed_ratio() const { return speed / thermal_speed(); }
};
/// Throws InputError unless V, T and M are finite and > 0 and M < 1 kg/mol (the density
/// profile's checks: require_gas_temperature, require_molar_mass in dipte/atmosphere.hpp).
void validate(const FlowConditions& flow);

struct GasSurface {
  GasSurfaceModel model = GasSurfaceModel::sentman;
  double energy_accommodation = 1;      ///< alpha_E [-] in [0, 1] (Sentman)
  double normal_accommodation = 1;      ///< sigma_n [-] in [0, 2] (Schaaf and Chambre)
  double tangential_accommodation = 1;  ///< sigma_t [-] in [0, 2] (Schaaf and Chambre)
  double wall_temperature = 300;        ///< T_w [K]
};
/// Throws InputError for accommodation coefficients out of range or T_w not finite and > 0.
void validate(const GasSurface& surface);

/// phi(w, n) of one panel for given flow and surface, with its Jacobian d phi / d w.
class PanelForceLaw {
 public:
  /// Throws InputError for invalid flow or surface.
  PanelForceLaw(const GasSurface& surface, const FlowConditions& flow);
  /// phi [-] for w = u / c and the outward unit normal n; if jacobian is not null it receives
  /// d phi / d w (3 x 3). Valid for any a: a panel facing away from the flow (a < 0) still
  /// receives the molecules whose thermal speed overtakes it (zero in the specular limit).
  Eigen::Vector3d force(const Eigen::Vector3d& w, const Eigen::Vector3d& n, Eigen::Matrix3d* jacobian = nullptr) const;
  /// phi = normal n + along w, the same force split into two scalars [-] of the normal speed
  /// ratio a = w . n and tau = reemission_ratio(|w|^2) (the sums over many panels moving at
  /// one w need only these).
  struct Split {
    double normal = 0, along = 0;
  };
  Split split(double a, double tau) const;
  /// sqrt(T_r / T) [-] for a panel moving at |w| relative to the gas.
  double reemission_ratio(double w_squared) const;
  const GasSurface& surface() const { return surface_; }
  const FlowConditions& flow() const { return flow_; }

 private:
  GasSurface surface_;
  FlowConditions flow_;
  double wall_ratio_;  // T_w / T
};

}  // namespace dipte::aero
