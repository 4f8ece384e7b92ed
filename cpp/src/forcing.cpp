#include "dipte/forcing.hpp"

#include <cmath>

#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"  // pi

namespace dipte {

Forcing parse_forcing(const std::string& name) {
  if (name == "kepler") return Forcing::kepler;
  if (name == "paper") return Forcing::paper;
  if (name == "none") return Forcing::none;
  throw InputError("forcing must be 'kepler', 'paper' or 'none', got '" + name + "'");
}

std::string to_string(Forcing forcing) {
  switch (forcing) {
    case Forcing::kepler: return "kepler";
    case Forcing::paper: return "paper";
    case Forcing::none: return "none";
  }
  return "?";
}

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
  const double c = std::cos(nu), s = std::sin(nu);
  const double D = 1 + e * e + 2 * e * c;
  if (forcing == Forcing::kepler) {
    const double g = (1 + e * c) / D, g1 = e * (1 - e * e) * s / (D * D);
    return -(g * nu2 + g1 * nu1 * nu1);
  }
  const double gp = (1 + 2 * e * e + 3 * e * c) / D, gp1 = e * (e * e - 1) * s / (D * D);
  return gp * nu2 + gp1 * nu1 * nu1;
}

}  // namespace dipte
