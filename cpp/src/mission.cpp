#include "dipte/mission.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>

#include <Eigen/Dense>

#include "detail/error_box.hpp"
#include "detail/text_file.hpp"
#include "dipte/aero/coupling.hpp"
#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/model.hpp"
#include "dipte/solar.hpp"

namespace dipte {

namespace {

constexpr double two_pi = 2 * pi;

double wrap_angle(double x) {
  const double w = std::fmod(x, two_pi);
  return w < 0 ? w + two_pi : w;
}

// Perifocal -> inertial (z the Earth's axis): R3(-Omega) R1(-i) R3(-omega).
Eigen::Matrix3d perifocal_to_inertial(double raan, double inclination, double omega) {
  const double cO = std::cos(raan), sO = std::sin(raan), ci = std::cos(inclination), si = std::sin(inclination),
               cw = std::cos(omega), sw = std::sin(omega);
  Eigen::Matrix3d q;
  q << cO * cw - sO * sw * ci, -cO * sw - sO * cw * ci, sO * si,  //
      sO * cw + cO * sw * ci, -sO * sw + cO * cw * ci, -cO * si,  //
      sw * si, cw * si, ci;
  return q;
}

}  // namespace

Eigen::Vector3d drag_relative_velocity(const Eigen::Vector3d& r, const Eigen::Vector3d& v, bool co_rotating) {
  if (!co_rotating) return v;
  return v - Eigen::Vector3d(0, 0, earth_rotation_rate).cross(r);
}

ElementRates drag_rates_per_orbit(const MissionElements& x, const DensityProfile& profile, double density_scale,
                                  double ballistic, int nodes, bool co_rotating) {
  if (nodes < 4) throw InputError("mission: quadrature nodes per orbit must be >= 4, got " + std::to_string(nodes));
  const Orbit orbit = Orbit::from_elements(x.semi_major_axis, x.eccentricity);
  const double a = orbit.semi_major_axis(), e = orbit.eccentricity(), p = orbit.semi_latus_rectum(),
               n = orbit.mean_motion(), T = orbit.period();
  const double eta = std::sqrt(1 - e * e);
  const Eigen::Matrix3d q = perifocal_to_inertial(x.raan, x.inclination, x.argument_of_perigee);
  const double sin_i = std::sin(x.inclination), cos_i = std::cos(x.inclination);
  const double vp = std::sqrt(earth_mu / p);
  double sa = 0, se = 0, si = 0, sw = 0, sO = 0;
  for (int j = 0; j < nodes; ++j) {
    const OrbitState s = orbit.state(T * j / nodes);
    const double nu = s.true_anomaly, c = std::cos(nu), sn = std::sin(nu), r = s.radius;
    const Eigen::Vector3d r_vec = q * Eigen::Vector3d(r * c, r * sn, 0);
    const Eigen::Vector3d v_vec = q * Eigen::Vector3d(-vp * sn, vp * (e + c), 0);
    const Eigen::Vector3d v_rel = drag_relative_velocity(r_vec, v_vec, co_rotating);
    const double rho = density_scale * profile.density(s.altitude);
    const Eigen::Vector3d f = -0.5 * rho * ballistic * v_rel.norm() * v_rel;  // [m/s^2]
    // Radial, along-track (in the plane, ahead) and normal (along h) components.
    const Eigen::Vector3d R = r_vec / r, W = q.col(2), S = W.cross(R);
    const double fr = f.dot(R), fs = f.dot(S), fw = f.dot(W);
    const double u = x.argument_of_perigee + nu;
    sa += 2 / (n * eta) * (e * sn * fr + p / r * fs);
    se += eta / (n * a) * (sn * fr + (c + std::cos(s.eccentric_anomaly)) * fs);
    const double node_rate = sin_i > 1e-12 ? r * std::sin(u) / (n * a * a * eta * sin_i) * fw : 0.0;
    si += r * std::cos(u) / (n * a * a * eta) * fw;
    sO += node_rate;
    // omega_p is undefined on a circular orbit: its drag change is left out there.
    if (e > 1e-12) sw += eta / (n * a * e) * (-c * fr + sn * (1 + r / p) * fs) - cos_i * node_rate;
  }
  // The trapezoid rule over one period: T / N per node.
  const double w = T / nodes;
  ElementRates d;
  d.semi_major_axis = w * sa, d.eccentricity = w * se, d.inclination = w * si, d.argument_of_perigee = w * sw;
  d.raan = w * sO;
  return d;
}

ElementRates j2_rates_per_orbit(const MissionElements& x) {
  const Orbit orbit = Orbit::from_elements(x.semi_major_axis, x.eccentricity);
  const double n = orbit.mean_motion(), p = orbit.semi_latus_rectum(), T = orbit.period();
  const double k = n * kEarthJ2 * earth_radius * earth_radius / (p * p);
  const double s = std::sin(x.inclination);
  ElementRates d;
  d.argument_of_perigee = T * 3 * k * (4 - 5 * s * s) / 4;
  d.raan = -T * 3 * k * std::cos(x.inclination) / 2;
  d.time = T;
  return d;
}

void validate(const MissionOptions& o) {
  auto bad = [&o](const std::string& key, double value, const std::string& expected) {
    throw InputError(o.where + ": " + key + " = " + format_value(value) + " is out of range (" + expected + ")");
  };
  if (!(o.drag_coefficient > 0) || !std::isfinite(o.drag_coefficient)) bad("drag_coefficient", o.drag_coefficient, "C_D > 0");
  if (!(o.mass > 0) || !std::isfinite(o.mass)) bad("mass_kg", o.mass, "m > 0 kg");
  if (!(o.reentry_altitude >= 0) || !std::isfinite(o.reentry_altitude)) {
    bad("reentry_altitude_km", o.reentry_altitude / 1e3, ">= 0 km");
  }
  if (!(o.max_years > 0) || !std::isfinite(o.max_years)) bad("max_years", o.max_years, "> 0 years");
  if (!(o.f107 == 0 || (o.f107 >= kSolarFluxLow && o.f107 <= kSolarFluxHigh))) {
    bad("f107", o.f107, "0 for the model's profile, or in [70, 250] sfu");
  }
  if (!(o.rtol > 0 && o.rtol < 1)) bad("rtol", o.rtol, "in (0, 1)");
  if (o.quadrature_nodes != 0 && o.quadrature_nodes < 4) bad("quadrature_nodes", o.quadrature_nodes, "0 or >= 4");
  if (!(o.max_change_per_orbit > 0 && o.max_change_per_orbit < 1)) {
    bad("max_change_per_orbit", o.max_change_per_orbit, "in (0, 1)");
  }
  if (o.threads < 0) bad("threads", o.threads, ">= 0 (0: all)");
  for (double day : o.pitch_epochs_days) {
    if (!(day >= 0) || !std::isfinite(day)) bad("pitch_epochs_days", day, "days since deployment, >= 0");
  }
  if (!(o.pitch_orbits > 0) || !std::isfinite(o.pitch_orbits)) bad("pitch_orbits", o.pitch_orbits, "> 0 orbits");
  if (!std::isfinite(o.pitch_alpha0)) bad("pitch_alpha0_deg", o.pitch_alpha0 * 180 / pi, "finite");
  if (!std::isfinite(o.pitch_alpha_rate0)) bad("pitch_alpha_rate0_deg_s", o.pitch_alpha_rate0 * 180 / pi, "finite");
  if (o.pitch_points_per_orbit < 4) bad("pitch_points_per_orbit", o.pitch_points_per_orbit, ">= 4");
  if (o.f107_days.size() != o.f107_values.size()) {
    throw InputError(o.f107_origin + ": " + std::to_string(o.f107_days.size()) + " days but " +
                     std::to_string(o.f107_values.size()) + " F10.7 values");
  }
  std::vector<double> days, values;  // the rows again, checked one by one
  for (std::size_t i = 0; i < o.f107_days.size(); ++i) {
    const std::string row = o.f107_origin + " row " + std::to_string(i + 1);
    if (!std::isfinite(o.f107_days[i])) throw InputError(row + ": day = " + format_value(o.f107_days[i]) + " is not finite");
    append_f107_row(days, values, o.f107_days[i], o.f107_values[i], row);
  }
  if (!o.f107_days.empty() && !(o.f107_days.back() > 0)) {
    throw InputError(o.f107_origin + " row " + std::to_string(o.f107_days.size()) + ": day = " +
                     format_value(o.f107_days.back()) + " is the table's last day; it must be after deployment (> 0)");
  }
  if (!o.f107_days.empty() && o.f107_days.front() > 0) {
    throw InputError(o.f107_origin + " row 1: day = " + format_value(o.f107_days.front()) +
                     " is after deployment (the table must start at day 0 or before)");
  }
}

namespace {

using Clock = std::chrono::steady_clock;

// y = (a, e, i, omega_p, Omega, t) as an array for the Runge-Kutta pair.
using State = Eigen::Matrix<double, 6, 1>;

MissionElements elements_of(const State& y) { return {y[0], y[1], y[2], y[3], y[4], y[5]}; }

double perigee_altitude(const State& y) { return y[0] * (1 - y[1]) - earth_radius; }

// Solar activity at a time since deployment: the profile of that epoch.
class Activity {
 public:
  Activity(const ModelSpec& model, const MissionOptions& o) : model_(model), o_(o) {
    if (o.f107_days.empty() && o.f107 > 0) constant_ = std::make_shared<DensityProfile>(solar_profile(o.f107, model.profile.interpolation()));
  }
  bool table() const { return !o_.f107_days.empty(); }
  bool solar() const { return table() || o_.f107 > 0; }
  double end_day() const { return table() ? o_.f107_days.back() : std::numeric_limits<double>::infinity(); }
  double f107(double day) const {
    if (!table()) return o_.f107;
    const auto& d = o_.f107_days;
    const auto& v = o_.f107_values;
    if (d.size() == 1 || day <= d.front()) return v.front();
    const std::size_t k = std::min<std::size_t>(std::upper_bound(d.begin(), d.end(), day) - d.begin(), d.size() - 1);
    const double u = (day - d[k - 1]) / (d[k] - d[k - 1]);
    return u >= 1 ? v[k] : (1 - u) * v[k - 1] + u * v[k];
  }
  // The profile at `day` [d]; the model's own without solar activity.
  std::shared_ptr<const DensityProfile> profile(double day) const {
    if (!solar()) return std::shared_ptr<const DensityProfile>(&model_.profile, [](const DensityProfile*) {});
    if (constant_) return constant_;
    return std::make_shared<DensityProfile>(solar_profile(f107(day), model_.profile.interpolation()));
  }

 private:
  const ModelSpec& model_;
  const MissionOptions& o_;
  std::shared_ptr<const DensityProfile> constant_;
};

// The averaged equations d y / dn.
class Decay {
 public:
  Decay(const ModelSpec& model, const MissionOptions& o, const Activity& activity, double ballistic, int nodes)
      : model_(model), o_(o), activity_(activity), ballistic_(ballistic), nodes_(nodes) {}
  // false when y lies outside what the rates can be evaluated at (perigee below the profile,
  // e outside [0, 1)): the step is then shortened.
  bool admissible(const State& y, double floor) const {
    return std::isfinite(y.sum()) && y[0] > 0 && y[1] > -1e-14 && y[1] < 1 && perigee_altitude(y) >= floor;
  }
  State rates(const State& y) const {
    ++evaluations;
    MissionElements x = elements_of(y);
    // A circular orbit's e rounds to a few 1e-17 either side of 0: it is 0.
    x.eccentricity = std::max(0.0, x.eccentricity);
    const auto profile = activity_.profile(x.time / kSecondsPerDay);
    const ElementRates d = drag_rates_per_orbit(x, *profile, model_.options.density_scale, ballistic_, nodes_,
                                                model_.co_rotating);
    const ElementRates g = j2_rates_per_orbit(x);
    State r;
    r << d.semi_major_axis, d.eccentricity, d.inclination, d.argument_of_perigee + g.argument_of_perigee,
        d.raan + g.raan, g.time;
    return r;
  }
  mutable long evaluations = 0;

 private:
  const ModelSpec& model_;
  const MissionOptions& o_;
  const Activity& activity_;
  double ballistic_;
  int nodes_;
};

// One accepted step of the pair with its continuous extension (Hairer, Norsett and Wanner's
// dense output of Dormand-Prince 5(4), order 4): the cubic Hermite interpolant of the ends
// plus a correction from the stages, y(s) = y0 + s (dy + (1 - s) (b + s (c + (1 - s) d))).
struct Step {
  double n0, h;
  State y0, dy, b, c, d;
  State at(double n) const {
    const double s = (n - n0) / h, s1 = 1 - s;
    return y0 + s * (dy + s1 * (b + s * (c + s1 * d)));
  }
  State end() const { return y0 + dy; }
};

// The first n in [step.n0, step.n0 + h] where g(y(n)) >= 0 (g(y0) < 0 <= g(y1)), by bisection.
double crossing(const Step& step, const std::function<double(const State&)>& g) {
  double lo = step.n0, hi = step.n0 + step.h;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(step.at(mid)) >= 0 ? hi : lo) = mid;
  }
  return hi;
}

// The model on one frozen orbit of the mission: its own elements, the orientation included
// (with the co-rotating atmosphere the air's velocity in the orbit plane depends on i and
// omega_p, which J2 turns), and the profile of its epoch.
ModelSpec frozen_orbit(const ModelSpec& model, double apogee_km, double perigee_km, double inclination_deg,
                       double argument_of_perigee_deg, const DensityProfile& profile) {
  ModelSpec s = model;
  s.apogee_km = apogee_km, s.perigee_km = perigee_km;
  s.inclination_deg = inclination_deg, s.argument_of_perigee_deg = argument_of_perigee_deg;
  s.profile = profile;
  return s;
}

// The DiPTE verdict at one frozen orbit: the charts' fast path.
FloquetResult orbit_verdict(const ModelSpec& s, const MissionOptions& o) {
  ModelOptions homogeneous = s.options;
  homogeneous.forcing = Forcing::none;
  const AffineSystem system(std::make_shared<OrbitBasis>(make_source(s)),
                            system_weights(s.vehicle, s.coefficients, homogeneous));
  return floquet_fast(system, o.fast, o.boundary_tolerance);
}

double spectral_norm(const Eigen::Matrix2d& m) {
  return Eigen::JacobiSVD<Eigen::Matrix2d>(m).singularValues()[0];
}

}  // namespace

MissionResult run_mission(const ModelSpec& model, const MissionOptions& o, const Progress& progress) {
  const auto start = Clock::now();
  validate(o);
  (void)hill_spectrum(0.0, 1.0, o.boundary_tolerance);  // checks the tolerance
  MissionResult r;
  r.drag_coefficient = o.drag_coefficient, r.mass = o.mass;
  r.ballistic_coefficient = o.drag_coefficient * model.vehicle.reference_area / o.mass;
  const Orbit deployed = spec_orbit(model);
  const double floor = model.profile.min_altitude();
  const Activity activity(model, o);
  if (activity.solar()) {
    const std::string& source = model.profile.source();
    if (source.rfind("embedded:", 0) != 0) {
      throw InputError(o.where + ": solar activity (f107) replaces the density profile by the embedded low/mean/high "
                       "interpolation, but the model's profile is '" + source + "'; use an embedded profile");
    }
  }
  const double profile_floor = activity.solar() ? solar_profile(kSolarFluxMean).min_altitude() : floor;
  if (o.reentry_altitude < profile_floor) {
    throw InputError(o.where + ": reentry_altitude_km = " + format_value(o.reentry_altitude / 1e3) +
                     " lies below the density profile '" + model.profile.source() + "', which starts at " +
                     format_value(profile_floor / 1e3) + " km (the decay needs the density down to the re-entry "
                     "altitude)");
  }
  if (!(deployed.perigee_altitude() > o.reentry_altitude)) {
    throw InputError(o.where + ": reentry_altitude_km = " + format_value(o.reentry_altitude / 1e3) +
                     " is not below the perigee at deployment, orbit.perigee_km = " + format_value(model.perigee_km));
  }
  const int nodes = o.quadrature_nodes > 0 ? o.quadrature_nodes : model.fit.samples;
  const Decay decay(model, o, activity, r.ballistic_coefficient, nodes);

  // ---- the decay: Dormand-Prince 5(4) in n, every accepted step kept for the dense output ----
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15,
                          a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                          a54 = -212.0 / 729, a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                          a64 = 49.0 / 176, a65 = -5103.0 / 18656, b1 = 35.0 / 384, b3 = 500.0 / 1113,
                          b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  static constexpr double d1 = -12715105075.0 / 11282082432, d3 = 87487479700.0 / 32700410799,
                          d4 = -10690763975.0 / 1880347072, d5 = 701980252875.0 / 199316789632,
                          d6 = -1453857185.0 / 822651844, d7 = 69997945.0 / 29380423;
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                          e6 = 22.0 / 525, e7 = -1.0 / 40;
  (void)c2, (void)c3, (void)c4, (void)c5;  // the equations are autonomous in n
  State y;
  y << deployed.semi_major_axis(), deployed.eccentricity(), deployed.inclination(), deployed.argument_of_perigee(), 0,
      0;
  // Absolute floors of the error's scale: 1 mm, 1e-12 in e and the angles, 1 us.
  const State y0 = y;
  State floor_scale;
  floor_scale << 1e-3, 1e-12, 1e-12, 1e-12, 1e-12, 1e-6;
  const double max_time = o.max_years * kDaysPerYear * kSecondsPerDay;
  const double table_end = activity.end_day() * kSecondsPerDay;
  const double max_step = 100;  // orbits: bounds the continuous extension's error between steps
  std::vector<Step> steps;
  State f = decay.rates(y);
  double n = 0, h = 1;
  const auto change = [&decay](const State& s) { return std::abs(decay.rates(s)[0]) / s[0]; };
  if (change(y) > o.max_change_per_orbit) {
    throw InputError(o.where + ": at deployment a changes by " + format_value(100 * change(y)) +
                     " % per orbit, above the " + format_value(100 * o.max_change_per_orbit) +
                     " % the orbit-averaged decay assumes");
  }
  double n_end = 0;
  for (;;) {
    check_interrupt("mission decay");
    h = std::min(h, max_step);
    State k2, k3, k4, k5, k6, k7, y1, yi;
    bool ok = true;
    auto stage = [&](const State& s, State& k) {
      if (!ok || !decay.admissible(s, floor)) return void(ok = false);
      k = decay.rates(s);
    };
    stage(y + h * a21 * f, k2);
    if (ok) stage(y + h * (a31 * f + a32 * k2), k3);
    if (ok) stage(y + h * (a41 * f + a42 * k2 + a43 * k3), k4);
    if (ok) stage(y + h * (a51 * f + a52 * k2 + a53 * k3 + a54 * k4), k5);
    if (ok) stage(y + h * (a61 * f + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5), k6);
    if (ok) {
      y1 = y + h * (b1 * f + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
      stage(y1, k7);
    }
    if (!ok) {  // a stage below the profile (or outside e in [0, 1)): a shorter step
      ++r.rejected_steps;
      h *= 0.25;
      if (h < 1e-9) {  // perigee within a billionth of an orbit's decay of the profile's floor
        n_end = n, r.end_reason = "reentry";
        break;
      }
      continue;
    }
    const State err = h * (e1 * f + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    double norm = 0;
    for (int i = 0; i < 6; ++i) {
      const double scale = o.rtol * std::max(std::abs(y[i]), std::abs(y1[i])) + floor_scale[i];
      norm = std::max(norm, std::abs(err[i]) / scale);
    }
    if (!(norm <= 1)) {
      ++r.rejected_steps;
      h *= std::isfinite(norm) ? std::max(0.2, 0.9 * std::pow(norm, -0.2)) : 0.2;
      continue;
    }
    ++r.steps;
    {
      const State dy = y1 - y, b = h * f - dy;
      steps.push_back(Step{n, h, y, dy, b, dy - h * k7 - b, h * (d1 * f + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7)});
    }
    const Step& s = steps.back();
    // The ends, in the order they would come within the step.
    double end = std::numeric_limits<double>::infinity();
    std::string reason;
    auto consider = [&](const std::string& why, const std::function<double(const State&)>& g) {
      if (g(y1) < 0) return;
      const double at = crossing(s, g);
      if (at < end) end = at, reason = why;
    };
    consider("reentry", [&o](const State& x) { return o.reentry_altitude - perigee_altitude(x); });
    consider("averaging", [&](const State& x) { return change(x) - o.max_change_per_orbit; });
    consider("max_years", [max_time](const State& x) { return x[5] - max_time; });
    if (activity.table()) consider("f107_table", [table_end](const State& x) { return x[5] - table_end; });
    if (std::isfinite(end)) {
      n_end = end, r.end_reason = reason;
      break;
    }
    n += h, y = y1, f = k7;
    h *= norm > 0 ? std::min(5.0, 0.9 * std::pow(norm, -0.2)) : 5.0;
  }
  r.rate_evaluations = decay.evaluations;
  r.reentered = r.end_reason == "reentry" || r.end_reason == "averaging";
  r.orbits_flown = n_end;
  auto state_at = [&steps, &y](double m) -> State {
    if (steps.empty()) return y;
    auto it = std::upper_bound(steps.begin(), steps.end(), m, [](double v, const Step& s) { return v < s.n0; });
    const Step& s = *(it == steps.begin() ? it : std::prev(it));
    return s.at(std::min(m, s.n0 + s.h));
  };
  const State last = n_end == 0 ? y0 : state_at(n_end);
  r.lifetime_days = last[5] / kSecondsPerDay;
  r.end_perigee_km = perigee_altitude(last) / 1e3;
  r.end_apogee_km = (last[0] * (1 + last[1]) - earth_radius) / 1e3;
  r.decay_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  // ---- the elements at the start of every orbit that starts before the end ----
  const std::size_t count = static_cast<std::size_t>(std::ceil(n_end));
  for (auto* v : {&r.day, &r.semi_major_axis, &r.eccentricity, &r.perigee_km, &r.apogee_km, &r.inclination,
                  &r.argument_of_perigee, &r.raan, &r.period, &r.phi, &r.rotation_number, &r.damped_spectral_radius,
                  &r.log10_amplification}) {
    v->assign(count, 0.0);
  }
  if (activity.solar()) r.f107.assign(count, 0.0);
  // The orientation each orbit's verdict takes [deg]: the model's plus the change since
  // deployment, so that orbit 0 is the configured orbit bit for bit.
  std::vector<double> inclination_deg(count), argument_of_perigee_deg(count);
  r.hill_class.assign(count, 0);
  r.damped_monodromy.assign(count, {});
  for (std::size_t k = 0; k < count; ++k) {
    State x = k == 0 ? y0 : state_at(static_cast<double>(k));
    x[1] = std::max(0.0, x[1]);
    r.day[k] = x[5] / kSecondsPerDay;
    r.semi_major_axis[k] = x[0], r.eccentricity[k] = x[1];
    r.inclination[k] = x[2], r.argument_of_perigee[k] = wrap_angle(x[3]), r.raan[k] = wrap_angle(x[4]);
    r.period[k] = Orbit::from_elements(x[0], x[1]).period();
    if (k == 0) {  // the deployment orbit exactly as given
      r.perigee_km[k] = model.perigee_km, r.apogee_km[k] = model.apogee_km;
    } else {
      r.perigee_km[k] = (x[0] * (1 - x[1]) - earth_radius) / 1e3;
      r.apogee_km[k] = (x[0] * (1 + x[1]) - earth_radius) / 1e3;
    }
    if (activity.solar()) r.f107[k] = activity.f107(r.day[k]);
    // Drag's di/dn is of order 1e-9 rad per orbit: the clamp only takes off the rounding at 0 and 180.
    inclination_deg[k] = std::clamp(model.inclination_deg + (x[2] - y0[2]) * (180 / pi), 0.0, 180.0);
    double w = std::fmod(model.argument_of_perigee_deg + (x[3] - y0[3]) * (180 / pi), 360.0);
    if (w < 0) w += 360;
    argument_of_perigee_deg[k] = w < 360 ? w : 0;  // fmod's result rounded up to 360
  }

  // ---- the orbit flown at each chosen epoch of the nonlinear pitch (checked before the verdicts) ----
  for (double day : o.pitch_epochs_days) {
    if (day > r.lifetime_days || count == 0) {
      char lasts[32];  // the length to 6 digits: a message, not a value to read back
      std::snprintf(lasts, sizeof lasts, "%.6g", r.lifetime_days);
      throw InputError(o.where + ": pitch epoch day = " + format_value(day) + " lies outside the mission, which lasts " +
                       lasts + " d (from deployment at day 0 to its end: " + r.end_reason + ")");
    }
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(r.day.begin(), r.day.end(), day) - r.day.begin());
    r.pitch_epoch_days.push_back(day);
    r.pitch_epoch_orbit.push_back(k == 0 ? 0 : k - 1);
  }

  // ---- the verdict at every orbit, in parallel: blocks of orbits, interruptible ----
  const int threads = o.threads == 0 ? omp_get_max_threads() : o.threads;
  r.threads = threads;
  constexpr std::size_t block = 16;
  const std::size_t blocks = (count + block - 1) / block;
  detail::ErrorBox box;
  std::atomic<std::size_t> done{0};
  bool cancelled = false;
  auto last_progress = Clock::now();
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const auto worker_scope = box.stop_others();
#pragma omp for schedule(dynamic, 1)
    for (long long b = 0; b < static_cast<long long>(blocks); ++b) {
      if (box.stop.load(std::memory_order_relaxed)) continue;
      try {
        const std::size_t first = static_cast<std::size_t>(b) * block;
        for (std::size_t k = first; k < std::min(count, first + block); ++k) {
          // An orbit's verdict is a tabulation and a Floquet solve (5 ms; several times that on
          // a loaded machine): a check before each, not one per block of 16.
          check_interrupt("mission");
          const FloquetResult v = orbit_verdict(frozen_orbit(model, r.apogee_km[k], r.perigee_km[k], inclination_deg[k],
                                                             argument_of_perigee_deg[k], *activity.profile(r.day[k])),
                                                o);
          r.phi[k] = v.phi, r.rotation_number[k] = v.rotation_number;
          r.damped_spectral_radius[k] = v.damped_spectral_radius;
          r.hill_class[k] = static_cast<std::int8_t>(v.hill.classification);
          const Eigen::Matrix2d& m = v.damped_monodromy;
          r.damped_monodromy[k] = {m(0, 0), m(0, 1), m(1, 0), m(1, 1)};
        }
      } catch (...) {
        box.capture();
      }
      done += block;
      if (omp_get_thread_num() == 0) {
        try {
          check_interrupt("mission");
          if (progress && Clock::now() - last_progress > std::chrono::milliseconds(200)) {
            last_progress = Clock::now();
            if (!progress(std::min(done.load(), count), count)) cancelled = true, box.stop = true;
          }
        } catch (...) {
          box.capture();
        }
      }
    }
  }
  box.rethrow();
  if (cancelled) {
    throw Cancelled("mission cancelled after " + std::to_string(std::min(done.load(), count)) + " of " +
                    std::to_string(count) + " orbits");
  }

  // ---- the nonlinear pitch on the frozen orbit of each chosen epoch (a few CVODE runs: serial) ----
  for (std::size_t k : r.pitch_epoch_orbit) {
    check_interrupt("mission pitch");
    ModelSpec s = frozen_orbit(model, r.apogee_km[k], r.perigee_km[k], inclination_deg[k], argument_of_perigee_deg[k],
                               *activity.profile(r.day[k]));
    s.options.forcing = Forcing::kepler;  // the nonlinear equation is written in alpha = psi - phi_v (nonlinear_run's)
    const NonlinearPitchHistory h = simulate_nonlinear(make_pitch_model(s), o.pitch_alpha0, o.pitch_alpha_rate0,
                                                       o.pitch_orbits, o.pitch_curve, o.pitch_points_per_orbit,
                                                       o.pitch_integrator);
    r.pitch_max_abs_alpha_deg.push_back(h.max_abs_alpha * (180 / pi));
    r.pitch_motion.push_back(to_string(h.motion));
  }

  // ---- the amplification, the class changes and the stable share of the time ----
  Eigen::Matrix2d product = Eigen::Matrix2d::Identity();
  double log10_scale = 0, stable_time = 0, total_time = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const auto& d = r.damped_monodromy[k];
    Eigen::Matrix2d m;
    m << d[0], d[1], d[2], d[3];
    product = m * product;
    const double norm = product.norm();
    if (!(norm > 0) || !std::isfinite(norm)) {
      throw SolverError("mission: the amplification product is " + format_value(norm) + " at orbit " +
                        std::to_string(k) + " (a monodromy that is not finite)");
    }
    product /= norm;
    log10_scale += std::log10(norm);
    r.log10_amplification[k] = log10_scale + std::log10(spectral_norm(product));
    if (k > 0 && r.hill_class[k] != r.hill_class[k - 1]) r.class_changes.push_back(k);
    // Each orbit's share of the time: its period, the last one cut at the end.
    const double duration = std::min(r.period[k], r.lifetime_days * kSecondsPerDay - r.day[k] * kSecondsPerDay);
    total_time += duration;
    if (r.hill_class[k] == static_cast<std::int8_t>(StabilityClass::stable)) stable_time += duration;
  }
  r.amplification_matrix = product;
  r.amplification_log10_scale = log10_scale;
  r.stable_fraction = total_time > 0 ? stable_time / total_time : 0;
  const auto stable = static_cast<std::int8_t>(StabilityClass::stable);
  if (count > 0 && r.hill_class.back() == stable) {
    long k = static_cast<long>(count) - 1;
    while (k > 0 && r.hill_class[k - 1] == stable) --k;
    r.first_stably_stable_orbit = k;
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

void append_f107_row(std::vector<double>& days, std::vector<double>& values, double day, double f107,
                     const std::string& where) {
  if (!days.empty() && !(day > days.back())) {
    throw InputError(where + ": day = " + format_value(day) + " does not follow day = " + format_value(days.back()) +
                     " (days must be strictly increasing, each once)");
  }
  solar_flux_parameter().check(f107, where);
  days.push_back(day), values.push_back(f107);
}

void read_f107_file(const std::string& path, std::vector<double>& days, std::vector<double>& values) {
  // 64 MiB: a daily table over centuries is a few hundred kB.
  const std::string text = detail::read_text_file(path, std::size_t(64) << 20, "F10.7 table");
  std::istringstream in(text);
  std::string line;
  const std::string shown = "mission.f107_file '" + printable(path) + "'";
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string here = shown + ", line " + std::to_string(number);
    std::replace(line.begin(), line.end(), ',', ' ');
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::string a, b, extra;
    fields >> a >> b;
    if (b.empty() || (fields >> extra)) {
      throw InputError(here + ": expected two columns, day [d] and F10.7 [sfu], got '" + printable(line) + "'");
    }
    double v[2];
    const std::string* text_of[2] = {&a, &b};
    for (int k = 0; k < 2; ++k) {
      char* end = nullptr;
      v[k] = std::strtod(text_of[k]->c_str(), &end);
      if (end == text_of[k]->c_str() || *end != '\0' || !std::isfinite(v[k])) {
        throw InputError(here + ": " + (k ? "F10.7" : "day") + " '" + printable(*text_of[k]) + "' is not a finite number");
      }
    }
    append_f107_row(days, values, v[0], v[1], here);
  }
  if (days.empty()) throw InputError(shown + ": no rows (two columns per line: day [d] and F10.7 [sfu])");
}

MissionOptions mission_options(const Config& c, const ModelSpec& model) {
  MissionOptions o;
  o.drag_coefficient = c.mission_drag_coefficient;
  o.mass = c.mission_mass_kg;
  if (model.geometry) {  // the vehicle's own: C_D at the perigee trim, the mass model's mass
    for (const char* key : {"mission.drag_coefficient", "mission.mass_kg"}) {
      const auto it = c.given.find(key);
      if (it != c.given.end()) {
        throw InputError(std::string(key) + " is given (" + it->second + "), but aero.model = 'geometry' takes it "
                         "from the vehicle file aero.vehicle = '" + printable(c.aero_vehicle) + "'; remove the key");
      }
    }
    o.drag_coefficient = model.geometry->along_orbit.front().drag;
    o.mass = model.geometry->mass.mass;
  }
  o.reentry_altitude = c.mission_reentry_altitude_km * 1e3;
  o.max_years = c.mission_max_years;
  o.f107 = c.mission_f107;
  o.f107_days = c.mission_f107_days;
  o.f107_values = c.mission_f107_values;
  if (!c.mission_f107_origin.empty()) o.f107_origin = c.mission_f107_origin;
  if (!c.mission_f107_file.empty()) {
    if (!o.f107_days.empty()) {
      throw InputError("mission.f107_file = '" + printable(c.mission_f107_file) + "' and mission.f107_table (" +
                       c.mission_f107_origin + ") are both given; give one");
    }
    read_f107_file(c.mission_f107_file, o.f107_days, o.f107_values);
    o.f107_origin = "mission.f107_file '" + printable(c.mission_f107_file) + "'";
  }
  if (!o.f107_days.empty() && o.f107 != 0) {
    throw InputError("mission.f107 = " + format_value(o.f107) + " and the F10.7 table (" + o.f107_origin +
                     ") are both given; give one (0 leaves f107 unset)");
  }
  o.rtol = c.mission_rtol;
  o.fast = c.fast;
  o.boundary_tolerance = c.boundary_tolerance;
  o.threads = c.threads;
  // The nonlinear pitch at chosen epochs (the epochs themselves are no configuration key):
  // [pitch]'s initial state, samples and integrator, and the C_m curve dipte simulate
  // --nonlinear takes (the geometry's perigee curve, else aero.moment_curve).
  o.pitch_alpha0 = c.alpha0_deg * (pi / 180), o.pitch_alpha_rate0 = c.alpha_rate0_deg_s * (pi / 180);
  o.pitch_points_per_orbit = c.points_per_orbit;
  o.pitch_integrator = integrator_options(c);
  if (model.geometry) {
    o.pitch_curve.emplace(model.geometry->curve.alpha.array(), model.geometry->curve.moment.array());
  } else if (moment_curve_choices().parse(c.aero_moment_curve, "aero.moment_curve") == MomentCurveChoice::plate) {
    o.pitch_curve = plate_moment_curve(model.coefficients.cma);
  }
  o.where = "[mission]";
  validate(o);
  return o;
}

}  // namespace dipte
