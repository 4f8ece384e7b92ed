#pragma once
/// The forcing theta''(t) of the pitch equation (docs/model.md), as functions of the
/// eccentricity and the true anomaly nu with its rates. Angles in rad, rates in rad/s.
#include <string>

#include "dipte/choice.hpp"

namespace dipte {

enum class Forcing {
  kepler,  ///< physical: -phi_v'', phi_v = nu - gamma + pi/2 the velocity direction (default)
  paper,   ///< the paper's Eq. theta differentiated twice: +theta'', theta = nu + gamma - pi/2
  none,    ///< homogeneous equation
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<Forcing>& forcing_choices();
Forcing parse_forcing(const std::string& name);
std::string to_string(Forcing forcing);

/// Flight-path angle gamma = atan2(e sin nu, 1 + e cos nu) [rad].
double flight_path_angle(double eccentricity, double true_anomaly);

/// Inertial direction of the velocity phi_v = nu - gamma + pi/2 [rad] and its rate
/// d phi_v / dt = g nu', g = (1 + e cos nu) / (1 + e^2 + 2 e cos nu) [rad/s].
double velocity_direction(double eccentricity, double true_anomaly);
double velocity_direction_rate(double eccentricity, double true_anomaly, double true_anomaly_rate);

/// theta''(t) [rad/s^2] of the chosen forcing: kepler -(g nu'' + g' nu'^2),
/// g' = e (1 - e^2) sin nu / D^2; paper g_p nu'' + g_p' nu'^2, g_p = (1 + 2 e^2 + 3 e cos nu) / D,
/// g_p' = e (e^2 - 1) sin nu / D^2; none 0. D = 1 + e^2 + 2 e cos nu.
double forcing_acceleration(Forcing forcing, double eccentricity, double true_anomaly,
                            double true_anomaly_rate, double true_anomaly_accel);
/// The same from cos nu and sin nu [-] (std::cos and std::sin of nu: the same bits), for a
/// caller that has them already.
double forcing_acceleration_cs(Forcing forcing, double eccentricity, double cos_true_anomaly,
                               double sin_true_anomaly, double true_anomaly_rate, double true_anomaly_accel);

}  // namespace dipte
