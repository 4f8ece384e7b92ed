#include "dipte/aero/coupling.hpp"

#include <cmath>

#include "dipte/coefficient_source.hpp"
#include "dipte/errors.hpp"

namespace dipte::aero {
namespace {

constexpr double kDegree = pi / 180;

// -180..180 deg in 1 deg steps, each angle deg * (pi / 180): the bits numpy.radians gives
// the Python layer's default grid (dipte.aero.DEFAULT_ALPHA_DEG), so both find the same trims.
Eigen::VectorXd full_circle() {
  Eigen::VectorXd alpha(361);
  for (int i = 0; i < 361; ++i) alpha(i) = static_cast<double>(i - 180) * kDegree;
  return alpha;
}

AeroOptions options_for(const GeometryVehicle& vehicle, const CouplingOptions& coupling, const FlowConditions& flow) {
  AeroOptions o;
  o.reference_area = vehicle.reference_area;
  o.reference_length = vehicle.reference_length;
  o.center_of_mass = vehicle.mass.center_of_mass;
  o.surface = vehicle.surface;
  o.flow = flow;
  o.ray_cast_shadows = coupling.ray_cast_shadows;
  o.back_face_flux = coupling.back_face_flux;
  o.center_of_mass_outside = vehicle.center_of_mass_outside;
  return o;
}

// The trim nearest `alpha` [rad] at these flow conditions: from a curve of five angles 0.5 deg
// apart about it (the flow along the orbit moves a trim by far less), else from the full circle.
Trim follow_trim(const PanelAero& aero, double alpha, int threads) {
  Eigen::VectorXd local(5);
  for (int j = 0; j < 5; ++j) local(j) = alpha + (j - 2) * 0.5 * kDegree;
  std::vector<Trim> found = aero.trims(aero.curve(local, false, threads));
  if (found.empty()) found = aero.trims(aero.curve(full_circle(), false, threads));
  return nearest_trim(found, alpha);
}

// The flow at an orbit state: its speed through the air (|v_rel| when the air co-rotates); T and M
// of `profile` at its altitude when it is given (it has both columns), else the vehicle's.
FlowConditions flow_at(const GeometryVehicle& vehicle, const DensityProfile* profile, const Orbit& orbit,
                       const OrbitState& state, bool co_rotating) {
  const double speed = co_rotating ? air_flow(orbit, state.true_anomaly, true).speed : state.speed;
  if (!profile) return FlowConditions{speed, vehicle.flow.temperature, vehicle.flow.molar_mass};
  return FlowConditions{speed, profile->temperature(state.altitude), profile->molar_mass(state.altitude)};
}

GeometryCoupling couple(const GeometryVehicle& vehicle, const Orbit& orbit, const DensityProfile* profile,
                        const CouplingOptions& options);

}  // namespace

std::string to_string(FlowSource source) { return source == FlowSource::profile ? "profile" : "vehicle"; }

GeometryCoupling couple_geometry(const GeometryVehicle& vehicle, const Orbit& orbit, const DensityProfile& profile,
                                 const CouplingOptions& options) {
  const bool both = profile.has_temperature() && profile.has_molar_mass();
  GeometryCoupling g = couple(vehicle, orbit, both ? &profile : nullptr, options);
  g.flow_source = both ? FlowSource::profile : FlowSource::vehicle;
  g.flow_origin = both ? "the density profile '" + profile.source() + "'"
                       : "the vehicle file's [flow] (the density profile '" + profile.source() +
                             "' has no temperature and molar mass columns)";
  return g;
}

GeometryCoupling couple_geometry(const GeometryVehicle& vehicle, const Orbit& orbit, const CouplingOptions& options) {
  GeometryCoupling g = couple(vehicle, orbit, nullptr, options);
  g.flow_source = FlowSource::vehicle;
  g.flow_origin = "the vehicle file's [flow] (no density profile given)";
  return g;
}

void validate(const CouplingOptions& options) {
  if (options.orbit_samples < 2 || options.orbit_samples > 10000) {
    throw InputError("orbit samples of the coefficients must be 2..10000 (perigee and apogee at least), got " +
                     std::to_string(options.orbit_samples));
  }
  if (options.threads < 0) throw InputError("threads must be >= 0 (0: all), got " + std::to_string(options.threads));
}

Trim nearest_trim(const std::vector<Trim>& trims, double alpha) {
  if (trims.empty()) throw InputError("no trim (C_m = 0) on the curve");
  const Trim* best = &trims.front();
  for (const Trim& t : trims) {
    const double d = std::abs(t.alpha - alpha), b = std::abs(best->alpha - alpha);
    if (d < b || (d == b && t.stable && !best->stable)) best = &t;
  }
  return *best;
}

namespace {

// The lateral derivatives at the trim (the roll-yaw model's, about the same attitude as C_ma).
void set_lateral(AeroCoefficients& c, const LateralDerivatives& d) {
  c.clbeta = d.clbeta, c.cnbeta = d.cnbeta, c.clp = d.clp, c.clr = d.clr, c.cnp = d.cnp, c.cnr = d.cnr;
}

GeometryCoupling couple(const GeometryVehicle& vehicle, const Orbit& orbit, const DensityProfile* profile,
                        const CouplingOptions& options) {
  validate(options);
  if (profile) {
    profile->require_covers(orbit.perigee_radius() - earth_radius, orbit.apogee_radius() - earth_radius,
                            vehicle.source + ": the flow along the orbit");
  }
  GeometryCoupling g;
  g.source = vehicle.source;
  g.triangles = vehicle.mesh.size();
  g.mass = vehicle.mass;
  g.vehicle = vehicle_from(vehicle.mass, vehicle.reference_area, vehicle.reference_length);
  g.coupling = options;
  g.input = vehicle;
  const double half = orbit.period() / 2;  // t = 0 at apogee: perigee at T / 2
  g.options = options_for(vehicle, options, flow_at(vehicle, profile, orbit, orbit.state(half), options.co_rotating));
  const PanelAero perigee(vehicle.mesh, g.options);
  g.speed_ratio = perigee.speed_ratio();
  g.curve = perigee.curve(full_circle(), true, options.threads);
  g.trims = perigee.trims(g.curve);
  if (g.trims.empty()) {
    throw InputError(vehicle.source + ": C_m has no zero over -180..180 deg at perigee (V = " +
                     format_value(g.options.flow.speed) + " m/s), so there is no trim to take the linear model about");
  }
  g.trim = nearest_trim(g.trims, 0);
  if (std::abs(g.trim.alpha) > max_trim_angle) {
    throw InputError(vehicle.source + ": the trim nearest alpha = 0 at perigee is at " +
                     format_value(g.trim.alpha / kDegree) + " deg (C_m(0) = " +
                     format_value(perigee.at(0, 0, false).moment) + "); the linear pitch model needs one within " +
                     format_value(max_trim_angle / kDegree) + " deg of the flow (see `dipte aero` for the C_m curve)");
  }
  g.coefficients.cma = g.trim.moment_slope;
  g.coefficients.cmq = g.trim.pitch_damping;
  g.coefficients.cmadot = 0;
  set_lateral(g.coefficients, perigee.lateral_derivatives(g.trim.alpha));
  const int n = options.orbit_samples;
  double alpha = g.trim.alpha;
  for (int k = 0; k < n; ++k) {
    const double t = half + half * k / (n - 1);
    const OrbitState s = orbit.state(t);
    OrbitAeroSample sample;
    sample.time = t;
    sample.altitude = s.altitude;
    if (k == 0) {
      sample.flow = g.options.flow;
      sample.speed_ratio = g.speed_ratio;
      sample.trim = g.trim;
      sample.drag = perigee.at(g.trim.alpha, 0, false).drag;
    } else {
      const PanelAero aero(vehicle.mesh, options_for(vehicle, options, flow_at(vehicle, profile, orbit, s, options.co_rotating)));
      sample.flow = aero.options().flow;
      sample.speed_ratio = aero.speed_ratio();
      sample.trim = follow_trim(aero, alpha, options.threads);
      sample.drag = aero.at(sample.trim.alpha, 0, false).drag;
    }
    alpha = sample.trim.alpha;
    g.along_orbit.push_back(sample);
  }
  return g;
}

}  // namespace

GeometryPoint geometry_point(const GeometryCoupling& g, const GeometryChange& change) {
  const std::string what = g.source + " with the centre of mass moved " + format_value(change.com_offset_x) +
                           " m along x" +
                           (std::isnan(change.hinge_angle_deg) ? std::string()
                                                               : ", hinge angle " + format_value(change.hinge_angle_deg) + " deg") +
                           (std::isnan(change.energy_accommodation)
                                ? std::string()
                                : ", alpha_E = " + format_value(change.energy_accommodation));
  if (!std::isfinite(change.com_offset_x)) {
    throw InputError(what + ": the centre-of-mass offset must be finite");
  }
  const GeometryVehicle vehicle =
      std::isnan(change.hinge_angle_deg) ? g.input : with_hinge_angle(g.input, change.hinge_angle_deg);
  AeroOptions o = options_for(vehicle, g.coupling, g.options.flow);
  o.center_of_mass.x() += change.com_offset_x;
  if (!std::isnan(change.energy_accommodation)) o.surface.energy_accommodation = change.energy_accommodation;
  GeometryPoint p;
  try {
    const PanelAero aero(vehicle.mesh, o);
    p.trim = follow_trim(aero, g.trim.alpha, g.coupling.threads);
    set_lateral(p.coefficients, aero.lateral_derivatives(p.trim.alpha));
  } catch (const InputError& e) {
    throw InputError(what + ": " + e.what());
  }
  if (std::abs(p.trim.alpha) > max_trim_angle) {
    throw InputError(what + ": the trim nearest alpha = 0 at perigee is at " + format_value(p.trim.alpha / kDegree) +
                     " deg; the linear pitch model needs one within " + format_value(max_trim_angle / kDegree) +
                     " deg of the flow");
  }
  MassProperties mass = vehicle.mass;
  mass.center_of_mass.x() += change.com_offset_x;
  p.vehicle = vehicle_from(mass, vehicle.reference_area, vehicle.reference_length);
  p.coefficients.cma = p.trim.moment_slope;
  p.coefficients.cmq = p.trim.pitch_damping;
  p.coefficients.cmadot = 0;
  return p;
}

}  // namespace dipte::aero
