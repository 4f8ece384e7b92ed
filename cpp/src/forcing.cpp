#include "dipte/forcing.hpp"

#include <cmath>

#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"  // pi

namespace dipte {

DIPTE_CHOICE_TABLE(Forcing, forcing_choices, "forcing", "forcing",
                   {Forcing::kepler, "kepler", "the physical one: -phi_v'', phi_v the velocity direction"},
                   {Forcing::paper, "paper", "the paper's theta differentiated twice"},
                   {Forcing::none, "none", "the homogeneous equation"})

Forcing parse_forcing(const std::string& name) { return forcing_choices().parse(name); }

std::string to_string(Forcing forcing) { return forcing_choices().name(forcing); }

double flight_path_angle(double e, double nu) {
  return std::atan2(e * std::sin(nu), 1 + e * std::cos(nu));
}

double velocity_direction(double e, double nu) { return nu - flight_path_angle(e, nu) + pi / 2; }

double velocity_direction_rate(double e, double nu, double nu_rate) {
  const double c = std::cos(nu);
  return (1 + e * c) / (1 + e * e + 2 * e * c) * nu_rate;
}

double forcing_acceleration(Forcing forcing, double e, double nu, double nu1, double nu2) {
  if (forcing == Forcing::none) return 0;
  return forcing_acceleration_cs(forcing, e, std::cos(nu), std::sin(nu), nu1, nu2);
}

double forcing_acceleration_cs(Forcing forcing, double e, double c, double s, double nu1, double nu2) {
  if (forcing == Forcing::none) return 0;
  const double D = 1 + e * e + 2 * e * c;
  if (forcing == Forcing::kepler) {
    const double g = (1 + e * c) / D, g1 = e * (1 - e * e) * s / (D * D);
    return -(g * nu2 + g1 * nu1 * nu1);
  }
  const double gp = (1 + 2 * e * e + 3 * e * c) / D, gp1 = e * (e * e - 1) * s / (D * D);
  return gp * nu2 + gp1 * nu1 * nu1;
}

}  // namespace dipte
