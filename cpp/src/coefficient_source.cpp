#include "dipte/coefficient_source.hpp"

#include <algorithm>
#include <cmath>

#include "dipte/errors.hpp"
#include "dipte/forcing.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/periodic_system.hpp"

namespace dipte {
namespace {

std::string orbit_label(const Orbit& o) {
  return "the orbit " + format_value(std::round(o.apogee_altitude()) / 1e3) + " km x " +
         format_value(std::round(o.perigee_altitude()) / 1e3) + " km";
}

}  // namespace

DIPTE_CHOICE_TABLE(Sampling, sampling_choices, "sampling", "sampling",
                   {Sampling::uniform, "uniform", "uniform in time from Kepler"},
                   {Sampling::paper, "paper", "the paper's altitude sampling"})

Sampling parse_sampling(const std::string& name) { return sampling_choices().parse(name); }

std::string to_string(Sampling sampling) { return sampling_choices().name(sampling); }

std::vector<double> altitude_crossings(const Orbit& orbit, const std::vector<double>& altitudes) {
  const double a = orbit.semi_major_axis(), e = orbit.eccentricity(), n = orbit.mean_motion(), T = orbit.period();
  const double low = orbit.perigee_altitude(), high = orbit.apogee_altitude();
  std::vector<double> times;
  for (double h : altitudes) {
    if (!(h >= low && h <= high)) continue;
    if (e == 0) {  // a circular orbit at a node's altitude: rho is constant, nothing to cross
      continue;
    }
    // A node at perigee or apogee (to rounding: 1e-12 of a, i.e. micrometres) is touched once,
    // at T/2 or 0; solving for E there would split the touch into two crossings microseconds apart.
    const double r = earth_radius + h, touch = 1e-12 * a;
    if (r - orbit.perigee_radius() <= touch) {
      times.push_back(T / 2);
      continue;
    }
    if (orbit.apogee_radius() - r <= touch) {
      times.push_back(0);
      continue;
    }
    const double E = std::acos((1 - r / a) / e);  // in (0, pi): on the way from perigee to apogee
    const double M = E - e * std::sin(E);
    // t = 0 at apogee (M = pi): the crossing before perigee at (pi - M) / n, the one after
    // perigee at T minus that.
    const double before = (pi - M) / n;
    times.push_back(before);
    times.push_back(T - before);
  }
  return checked_breakpoints(std::move(times), T, "the profile's node crossings");
}

AirFlow air_flow(const Orbit& orbit, double nu, bool co_rotating) {
  const double e = orbit.eccentricity(), p = orbit.semi_latus_rectum();
  const double k = std::sqrt(earth_mu / p), c = std::cos(nu), sn = std::sin(nu);
  const double u = 1 + e * c, es = e * sn, r = p / u;
  // The air's in-plane turn W about h and its out-of-plane speed scale omega_E sin i [rad/s].
  const double W = co_rotating ? earth_rotation_rate * orbit.cos_inclination() : 0.0;
  const double Ws = co_rotating ? earth_rotation_rate * orbit.sin_inclination() : 0.0;
  // Transverse x = r nu' - W r = k u - W p / u and radial y = r' = k e sin nu, with their
  // nu-derivatives (r = p / u, dr/dnu = r e sin nu / u).
  const double Wp_u2 = W * p / (u * u);
  const double x = k * u - W * p / u, y = k * es;
  const double x1 = -es * (k + Wp_u2), y1 = k * (u - 1);
  const double x2 = -(u - 1) * (k + Wp_u2) - 2 * Wp_u2 * es * es / u, y2 = -k * es;
  // Out of the plane: w = omega_E sin i r cos(omega_p + nu).
  const double U = orbit.argument_of_perigee() + nu;
  const double w = Ws * r * std::cos(U), w1 = Ws * (r * es / u * std::cos(U) - r * std::sin(U));
  const double D = x * x + y * y, N = x * y1 - y * x1;
  const double N1 = x * y2 - y * x2, D1 = 2 * (x * x1 + y * y1);
  AirFlow f;
  f.speed = std::sqrt(D + w * w);
  f.speed_nu = (x * x1 + y * y1 + w * w1) / f.speed;
  f.radial = y, f.transverse = x, f.crossflow = w;
  f.sideslip = std::atan2(w, std::sqrt(D));
  f.path_angle = std::atan2(y, x);
  f.path_angle_nu = N / D;
  f.path_angle_nunu = (N1 * D - N * D1) / (D * D);
  f.turn_rate = W;
  f.cos_true_anomaly = c, f.sin_true_anomaly = sn;
  return f;
}

void set_flow(Environment& env, const AirFlow& f) {
  const double g = 1 - f.path_angle_nu, n1 = env.true_anomaly_rate;
  env.flow_direction = env.true_anomaly - f.path_angle + pi / 2;
  env.flow_direction_rate = g * n1;
  env.flow_direction_accel = g * env.true_anomaly_accel - f.path_angle_nunu * n1 * n1;
  env.flow_radial = f.radial, env.flow_transverse = f.transverse, env.crossflow = f.crossflow;
  env.sideslip = f.sideslip;
  env.air_turn_rate = f.turn_rate;
}

namespace {

// In still air the flow direction is the velocity's: its rates from the still-air formulas
// (the model's own, forcing.hpp), so that co-rotation off gives the same bits as before it existed.
void set_still_air_flow(Environment& env, const Orbit& orbit) {
  const double e = orbit.eccentricity(), nu = env.true_anomaly;
  const double k = std::sqrt(earth_mu / orbit.semi_latus_rectum());
  env.flow_direction = velocity_direction(e, nu);
  env.flow_direction_rate = velocity_direction_rate(e, nu, env.true_anomaly_rate);
  env.flow_direction_accel =
      -forcing_acceleration(Forcing::kepler, e, nu, env.true_anomaly_rate, env.true_anomaly_accel);
  env.flow_radial = k * e * std::sin(nu), env.flow_transverse = k * (1 + e * std::cos(nu));
}

}  // namespace

ExactSource::ExactSource(Orbit orbit, DensityProfile profile, bool co_rotating)
    : orbit_(orbit), profile_(std::move(profile)), co_rotating_(co_rotating) {
  profile_.require_covers(orbit_.perigee_altitude(), orbit_.apogee_altitude(), orbit_label(orbit_));
  crossings_ = altitude_crossings(orbit_, profile_.altitudes());
}

Environment ExactSource::at(double t) const {
  const OrbitState s = orbit_.state(t);
  Environment env;
  double drho_dh;
  profile_.evaluate(s.altitude, env.density, drho_dh);
  env.density_rate = drho_dh * s.radius_rate;
  env.speed = s.speed;
  env.speed_rate = s.speed_rate;
  env.true_anomaly = s.true_anomaly;
  env.true_anomaly_rate = s.true_anomaly_rate;
  env.true_anomaly_accel = s.true_anomaly_accel;
  if (!co_rotating_) {
    set_still_air_flow(env, orbit_);
    return env;
  }
  const AirFlow f = air_flow(orbit_, s.true_anomaly, true);
  env.cos_true_anomaly = f.cos_true_anomaly, env.sin_true_anomaly = f.sin_true_anomaly;
  env.speed = f.speed;
  env.speed_rate = f.speed_nu * s.true_anomaly_rate;
  set_flow(env, f);
  return env;
}

Eigen::ArrayXd held_out_times(double period, int samples) {
  return (Eigen::ArrayXd::LinSpaced(samples, 0, samples - 1) + 0.5) * (period / samples);
}

OrbitSamples sample_exact(const Orbit& orbit, const DensityProfile& profile,
                          const Eigen::Ref<const Eigen::ArrayXd>& times, bool co_rotating) {
  const Eigen::Index n = times.size();
  OrbitSamples out{times, Eigen::ArrayXd(n), Eigen::ArrayXd(n), Eigen::ArrayXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i % 4096 == 0) check_interrupt("orbit sampling");  // a Kepler solve each: 1e6 take a second
    const OrbitState s = orbit.state(times[i]);
    out.density[i] = profile.density(s.altitude);
    out.speed[i] = co_rotating ? air_flow(orbit, s.true_anomaly, true).speed : s.speed;
    out.equation_of_centre[i] = s.true_anomaly - s.mean_anomaly;
  }
  return out;
}

OrbitSamples sample_orbit(const Orbit& orbit, const DensityProfile& profile, int samples,
                          Sampling sampling, bool co_rotating) {
  if (samples < 4) throw InputError("samples per orbit N must be >= 4, got " + std::to_string(samples));
  if (sampling == Sampling::paper && samples % 2 != 0) {
    throw InputError("paper sampling mirrors N/2 altitudes: N must be even, got " + std::to_string(samples));
  }
  profile.require_covers(orbit.perigee_altitude(), orbit.apogee_altitude(), orbit_label(orbit));
  const Eigen::ArrayXd times =
      Eigen::ArrayXd::LinSpaced(samples, 0, samples - 1) * (orbit.period() / samples);
  OrbitSamples out = sample_exact(orbit, profile, times, co_rotating);
  if (sampling == Sampling::uniform) return out;
  // The paper's handling: altitude linear in time from apogee to perigee and back.
  const int half = samples / 2;
  const double ha = orbit.apogee_altitude(), hp = orbit.perigee_altitude();
  const double a = orbit.semi_major_axis();
  for (int i = 0; i < samples; ++i) {
    const int k = i < half ? i : samples - 1 - i;
    const double h = ha - (ha - hp) * k / (half - 1);
    const double r = earth_radius + h;
    out.density[i] = profile.density(std::clamp(h, hp, ha));
    out.speed[i] = std::sqrt(earth_mu * (2 / r - 1 / a));
    const double nu = pi + i * (359.0 * pi / 180.0) / (samples - 1);
    if (co_rotating) {
      // The paper's r and nu are not Kepler's pair: |v_rel|^2 = v^2 - 2 W r v_theta + W^2 r^2 + w^2
      // with v_theta = sqrt(mu p) / r, W = omega_E cos i, w = omega_E sin i r cos(omega_p + nu).
      const double W = earth_rotation_rate * std::cos(orbit.inclination());
      const double w = earth_rotation_rate * std::sin(orbit.inclination()) * r * std::cos(orbit.argument_of_perigee() + nu);
      const double v = out.speed[i], vt = std::sqrt(earth_mu * orbit.semi_latus_rectum()) / r;
      out.speed[i] = std::sqrt(v * v - 2 * W * r * vt + W * W * r * r + w * w);
    }
    const double M = pi + 2 * pi * i / samples;
    out.equation_of_centre[i] = nu - M;
  }
  return out;
}

namespace {

// Fits one sampled quantity and scores it at the held-out midpoints.
FittedQuantity fit_quantity(const Eigen::ArrayXd& t, const Eigen::ArrayXd& y,
                            const Eigen::ArrayXd& t_mid, const Eigen::ArrayXd& exact_mid,
                            double period, const BasisOptions& options) {
  BasisFit fit = fit_basis(t, y, period, options);
  const Eigen::ArrayXd predicted = fit.series.values(t_mid);
  return FittedQuantity{std::move(fit), residual_stats(exact_mid, predicted)};
}

}  // namespace

FitSource::FitSource(const Orbit& orbit, const DensityProfile& profile,
                     const FitSourceOptions& options, bool co_rotating)
    : orbit_(orbit), options_(options), co_rotating_(co_rotating),
      samples_(sample_orbit(orbit, profile, options.samples, options.sampling, co_rotating)),
      held_out_(sample_exact(orbit, profile, held_out_times(orbit.period(), options.samples), co_rotating)),
      density_(fit_quantity(samples_.time, samples_.density, held_out_.time, held_out_.density,
                            orbit.period(), options.density)),
      speed_(fit_quantity(samples_.time, samples_.speed, held_out_.time, held_out_.speed,
                          orbit.period(), options.speed)),
      eoc_(fit_quantity(samples_.time, samples_.equation_of_centre, held_out_.time,
                        held_out_.equation_of_centre, orbit.period(), options.equation_of_centre)) {}

Environment FitSource::at(double t) const {
  Environment env;
  double unused;
  density_.fit.series.evaluate(t, env.density, env.density_rate, unused);
  speed_.fit.series.evaluate(t, env.speed, env.speed_rate, unused);
  double eoc, eoc_rate;
  eoc_.fit.series.evaluate(t, eoc, eoc_rate, env.true_anomaly_accel);
  const double n = orbit_.mean_motion();
  env.true_anomaly = pi + n * t + eoc;
  env.true_anomaly_rate = n + eoc_rate;
  if (co_rotating_) {
    set_flow(env, air_flow(orbit_, env.true_anomaly, true));
  } else {
    set_still_air_flow(env, orbit_);
  }
  return env;
}

}  // namespace dipte
