#include "dipte/aero/gas_surface.hpp"

#include <cmath>

#include "dipte/atmosphere.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"

namespace dipte::aero {

DIPTE_CHOICE_TABLE(GasSurfaceModel, gas_surface_model_choices, "gas_surface_model", "gas-surface model",
                   {GasSurfaceModel::sentman, "sentman", "diffuse re-emission with energy accommodation alpha_E"},
                   {GasSurfaceModel::schaaf_chambre, "schaaf_chambre", "normal and tangential momentum accommodation"},
                   {GasSurfaceModel::specular, "specular", "hyperthermal specular reflection"})

std::string to_string(GasSurfaceModel model) { return gas_surface_model_choices().name(model); }

GasSurfaceModel gas_surface_model_from_string(const std::string& name) { return gas_surface_model_choices().parse(name); }

double FlowConditions::thermal_speed() const { return std::sqrt(2 * gas_constant * temperature / molar_mass); }

void validate(const FlowConditions& flow) {
  require_positive(flow.speed, "flow speed [m/s]");
  require_gas_temperature(flow.temperature, "atmospheric temperature");
  require_molar_mass(flow.molar_mass, "mean molar mass", "the molar mass");
}

void validate(const GasSurface& s) {
  const auto in_range = [](double x, double lo, double hi, const char* what) {
    if (!(x >= lo && x <= hi)) {
      throw InputError(std::string(what) + " must be in [" + format_value(lo) + ", " + format_value(hi) + "], got " +
                       format_value(x));
    }
  };
  in_range(s.energy_accommodation, 0, 1, "energy accommodation alpha_E");
  in_range(s.normal_accommodation, 0, 2, "normal momentum accommodation sigma_n");
  in_range(s.tangential_accommodation, 0, 2, "tangential momentum accommodation sigma_t");
  require_positive(s.wall_temperature, "wall temperature [K]");
}

PanelForceLaw::PanelForceLaw(const GasSurface& surface, const FlowConditions& flow)
    : surface_(surface), flow_(flow) {
  validate(surface_);
  validate(flow_);
  wall_ratio_ = surface_.wall_temperature / flow_.temperature;
}

double PanelForceLaw::reemission_ratio(double w_squared) const {
  if (surface_.model != GasSurfaceModel::sentman) return std::sqrt(wall_ratio_);
  // T_i / T = m |u|^2 / (3 k_B T) = (2/3) |w|^2.
  const double incident = 2 * w_squared / 3;
  return std::sqrt(incident + surface_.energy_accommodation * (wall_ratio_ - incident));
}

namespace {

// The scalars of phi at normal speed ratio a: G, 1 + erf a and P (with sqrt(T_r / T) = tau).
struct Terms {
  double g, z, p;
};
Terms terms(double a, double sigma_n, double tau) {
  static const double sqrt_pi = std::sqrt(pi);
  const double e = std::exp(-a * a);
  const double z = std::erfc(-a);  // 1 + erf(a), without cancellation when a << 0
  const double g = e + sqrt_pi * a * z;
  const double incident = a * e / sqrt_pi + (0.5 + a * a) * z;
  return {g, z, (2 - sigma_n) * incident + 0.5 * sigma_n * tau * g};
}

}  // namespace

PanelForceLaw::Split PanelForceLaw::split(double a, double tau) const {
  if (surface_.model == GasSurfaceModel::specular) return {a > 0 ? -4 * a * a : 0.0, 0.0};
  const bool sentman = surface_.model == GasSurfaceModel::sentman;
  const double sigma_n = sentman ? 1 : surface_.normal_accommodation;
  const double sigma_t = sentman ? 1 : surface_.tangential_accommodation;
  const Terms t = terms(a, sigma_n, tau);
  // -P n - (sigma_t / sqrt(pi)) G (w - a n)
  const double shear = sigma_t * t.g / std::sqrt(pi);
  return {-t.p + shear * a, -shear};
}

Eigen::Vector3d PanelForceLaw::force(const Eigen::Vector3d& w, const Eigen::Vector3d& n,
                                     Eigen::Matrix3d* jacobian) const {
  const double a = w.dot(n);
  const double tau = reemission_ratio(w.squaredNorm());
  const Split f = split(a, tau);
  if (!jacobian) return f.normal * n + f.along * w;
  if (surface_.model == GasSurfaceModel::specular) {
    *jacobian = a > 0 ? Eigen::Matrix3d(-8 * a * n * n.transpose()) : Eigen::Matrix3d::Zero();
    return f.normal * n;
  }
  const bool sentman = surface_.model == GasSurfaceModel::sentman;
  const double sigma_n = sentman ? 1 : surface_.normal_accommodation;
  const double sigma_t = sentman ? 1 : surface_.tangential_accommodation;
  static const double sqrt_pi = std::sqrt(pi);
  const Terms t = terms(a, sigma_n, tau);
  const Eigen::Vector3d wt = w - a * n;
  // dG/da = sqrt(pi) z and d(incident)/da = (2 / sqrt(pi)) G.
  const double dp_da = (2 - sigma_n) * 2 * t.g / sqrt_pi + 0.5 * sigma_n * tau * sqrt_pi * t.z;
  Eigen::Matrix3d jac = -dp_da * n * n.transpose();
  if (sentman && surface_.energy_accommodation < 1) {
    // d tau / dw = (1 - alpha_E)(2/3) w / tau.
    const Eigen::Vector3d dtau = (1 - surface_.energy_accommodation) * (2.0 / 3) * w / tau;
    jac -= 0.5 * sigma_n * t.g * n * dtau.transpose();
  }
  jac -= (sigma_t / sqrt_pi) *
         (sqrt_pi * t.z * wt * n.transpose() + t.g * (Eigen::Matrix3d::Identity() - n * n.transpose()));
  *jacobian = jac;
  return f.normal * n + f.along * w;
}

}  // namespace dipte::aero
