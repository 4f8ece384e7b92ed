#include "dipte/orbit.hpp"

#include <cmath>
#include <limits>

#include "dipte/errors.hpp"

namespace dipte {
namespace {

constexpr double two_pi = 2 * pi;

// E - sin E without cancellation for small |E| (Taylor series), where Kepler's
// equation at high eccentricity would otherwise lose digits near perigee.
double e_minus_sin(double E) {
  if (std::abs(E) >= 0.5) return E - std::sin(E);
  const double E2 = E * E;
  double term = E * E2 / 6, sum = 0;
  for (int k = 1; k < 30 && std::abs(term) > 1e-18 * std::abs(sum + term); ++k) {
    sum += term;
    term *= -E2 / ((2 * k + 2) * (2 * k + 3));
  }
  return sum + term;
}

// Kepler's equation for M in [0, pi]: the root lies in [M, min(M + e, pi)].
// Newton's method safeguarded by bisection on that bracket.
double solve_kepler_reduced(double M, double e) {
  double lo = M, hi = std::min(M + e, pi);
  double E = (e < 0.8) ? M + e * std::sin(M) : std::min(M + e, pi);
  if (E < lo || E > hi) E = 0.5 * (lo + hi);
  for (int iter = 0; iter < 100; ++iter) {
    // f(E) = (1 - e) E + e (E - sin E) - M, written to avoid cancellation.
    const double f = (1 - e) * E + e * e_minus_sin(E) - M;
    if (f == 0) return E;
    if (f > 0) hi = E; else lo = E;
    const double df = 1 - e * std::cos(E);
    double next = E - f / df;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - E) <= 2 * std::numeric_limits<double>::epsilon() * std::max(1.0, E) ||
        hi - lo <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, E)) {
      return next;
    }
    E = next;
  }
  throw ConvergenceError("Kepler's equation did not converge for M = " + format_value(M) +
                         " rad, e = " + format_value(e));
}

}  // namespace

double solve_kepler(double mean_anomaly, double eccentricity) {
  require_finite(mean_anomaly, "mean anomaly [rad]");
  if (!(eccentricity >= 0 && eccentricity < 1)) {
    throw InputError("eccentricity must be in [0, 1), got " + format_value(eccentricity));
  }
  const double turns = std::round(mean_anomaly / two_pi);
  const double reduced = mean_anomaly - two_pi * turns;  // in [-pi, pi]
  const double E = std::copysign(solve_kepler_reduced(std::abs(reduced), eccentricity), reduced);
  return E + two_pi * turns;
}

Orbit::Orbit(double a, double e)
    : a_(a), e_(e), p_(a * (1 - e * e)), n_(std::sqrt(earth_mu / (a * a * a))),
      period_(two_pi / n_), sqrt_1pe_(std::sqrt(1 + e)), sqrt_1me_(std::sqrt(1 - e)),
      sqrt_mu_p_(std::sqrt(earth_mu / p_)), eta3_(std::pow(1 - e * e, 1.5)), cos_i_(std::cos(inclination_)),
      sin_i_(std::sin(inclination_)) {}

Orbit Orbit::from_altitudes_km(double apogee_km, double perigee_km) {
  require_finite(apogee_km, "apogee altitude [km]");
  require_finite(perigee_km, "perigee altitude [km]");
  if (perigee_km < 0) {
    throw InputError("perigee altitude must be >= 0 km, got " + format_value(perigee_km) + " km");
  }
  if (apogee_km < perigee_km) {
    throw InputError("apogee altitude " + format_value(apogee_km) +
                     " km is below the perigee altitude " + format_value(perigee_km) + " km");
  }
  const double ra = earth_radius + apogee_km * 1e3, rp = earth_radius + perigee_km * 1e3;
  const double e = (ra - rp) / (ra + rp), a = 0.5 * (ra + rp);
  // An apogee so far out that e rounds to 1 (or a overflows) is no bound orbit.
  if (!(e < 1) || !std::isfinite(a) || !std::isfinite(std::sqrt(earth_mu / (a * a * a)))) {
    throw InputError("apogee altitude " + format_value(apogee_km) + " km with perigee " + format_value(perigee_km) +
                     " km gives eccentricity " + format_value(e) + " (a bound orbit needs e < 1 in double precision)");
  }
  return Orbit(a, e);
}

Orbit Orbit::from_elements(double semi_major_axis, double eccentricity) {
  require_positive(semi_major_axis, "semi-major axis [m]");
  if (!(eccentricity >= 0 && eccentricity < 1)) {
    throw InputError("eccentricity must be in [0, 1), got " + format_value(eccentricity));
  }
  return Orbit(semi_major_axis, eccentricity);
}

Orbit Orbit::with_orientation(double inclination_deg, double argument_of_perigee_deg) const {
  if (!(inclination_deg >= 0 && inclination_deg <= 180)) {
    throw InputError("inclination must be in [0, 180] deg, got " + format_value(inclination_deg) + " deg");
  }
  if (!(argument_of_perigee_deg >= 0 && argument_of_perigee_deg < 360)) {
    throw InputError("argument of perigee must be in [0, 360) deg, got " + format_value(argument_of_perigee_deg) +
                     " deg");
  }
  Orbit o = *this;
  o.inclination_deg_ = inclination_deg, o.argument_of_perigee_deg_ = argument_of_perigee_deg;
  o.inclination_ = inclination_deg * (pi / 180), o.argument_of_perigee_ = argument_of_perigee_deg * (pi / 180);
  o.cos_i_ = std::cos(o.inclination_), o.sin_i_ = std::sin(o.inclination_);
  return o;
}

OrbitState Orbit::state(double t) const {
  require_finite(t, "time t [s]");
  OrbitState s;
  // Reduce t to one period first so that M keeps its digits over many orbits.
  const double turns = std::floor(t / period_);
  const double tau = t - turns * period_;
  const double M_reduced = pi + n_ * tau;  // in [pi, 3 pi)
  const double E_reduced = solve_kepler(M_reduced, e_);
  s.mean_anomaly = M_reduced + two_pi * turns;
  s.eccentric_anomaly = E_reduced + two_pi * turns;
  // nu from E on the branch that keeps nu - M in (-pi, pi).
  const double half = 0.5 * (E_reduced - two_pi);  // in [-pi/2, pi/2)
  const double nu_branch =
      2 * std::atan2(sqrt_1pe_ * std::sin(half), sqrt_1me_ * std::cos(half));
  s.true_anomaly = nu_branch + two_pi * (turns + 1);
  const double cos_E = std::cos(E_reduced);
  const double cos_nu = std::cos(nu_branch), sin_nu = std::sin(nu_branch);
  s.radius = a_ * (1 - e_ * cos_E);
  s.altitude = s.radius - earth_radius;
  s.speed = std::sqrt(earth_mu * (2 / s.radius - 1 / a_));
  s.radius_rate = sqrt_mu_p_ * e_ * sin_nu;
  s.speed_rate = -earth_mu * s.radius_rate / (s.radius * s.radius * s.speed);
  const double one_e_cos = 1 + e_ * cos_nu;
  s.true_anomaly_rate = n_ * one_e_cos * one_e_cos / eta3_;
  s.true_anomaly_accel =
      -2 * e_ * sin_nu * s.true_anomaly_rate * s.true_anomaly_rate / one_e_cos;
  return s;
}

OrbitStates Orbit::states(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  const Eigen::Index n = t.size();
  OrbitStates out;
  for (Eigen::ArrayXd* a : {&out.mean_anomaly, &out.eccentric_anomaly, &out.true_anomaly,
                            &out.radius, &out.altitude, &out.speed, &out.radius_rate,
                            &out.speed_rate, &out.true_anomaly_rate, &out.true_anomaly_accel}) {
    a->resize(n);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const OrbitState s = state(t[i]);
    out.mean_anomaly[i] = s.mean_anomaly;
    out.eccentric_anomaly[i] = s.eccentric_anomaly;
    out.true_anomaly[i] = s.true_anomaly;
    out.radius[i] = s.radius;
    out.altitude[i] = s.altitude;
    out.speed[i] = s.speed;
    out.radius_rate[i] = s.radius_rate;
    out.speed_rate[i] = s.speed_rate;
    out.true_anomaly_rate[i] = s.true_anomaly_rate;
    out.true_anomaly_accel[i] = s.true_anomaly_accel;
  }
  return out;
}

}  // namespace dipte
