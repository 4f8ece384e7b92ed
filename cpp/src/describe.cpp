#include "dipte/describe.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dipte/aero/coupling.hpp"
#include "dipte/aero/mass.hpp"
#include "dipte/aero/mesh.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/config.hpp"
#include "dipte/coefficient_source.hpp"
#include "dipte/continuation.hpp"
#include "dipte/errors.hpp"
#include "dipte/fit_target.hpp"
#include "dipte/floquet.hpp"
#include "dipte/integrator.hpp"
#include "dipte/lyapunov.hpp"
#include "dipte/mission.hpp"
#include "dipte/model.hpp"
#include "dipte/orbit.hpp"
#include "dipte/periodic_spline.hpp"
#include "dipte/pitch.hpp"
#include "dipte/periodic_system.hpp"
#include "dipte/roll_yaw.hpp"
#include "dipte/sweep.hpp"
#include "dipte/uncertain.hpp"

namespace dipte {
namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double deg_per_rad = 180.0 / pi;

std::string count(std::size_t n, const std::string& what) { return std::to_string(n) + " " + what; }
std::string yes_no(bool b) { return b ? "True" : "False"; }

// "cma (101) x damping_sum (101)" ("no axes" when empty).
std::string axes_shape(const std::vector<SweepAxis>& axes) {
  std::string out;
  for (const SweepAxis& a : axes) out += (out.empty() ? "" : " x ") + a.name + " (" + std::to_string(a.values.size()) + ")";
  return out.empty() ? "no axes" : out;
}

// "t 0 to 1.1e4 s" for a grid of times [s] ("no times" when empty).
template <class Times>
std::string time_span(const Times& t) {
  if (t.size() == 0) return "no times";
  return "t " + format_value(t[0]) + " to " + with_unit(t[t.size() - 1], "s");
}

// max |x| over an array (nan when empty: no value, said as such by format_value).
template <class Values>
double max_abs(const Values& x) {
  double m = x.size() == 0 ? std::nan("") : 0.0;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(x.size()); ++i) m = std::max(m, std::abs(x[i]));
  return m;
}
}  // namespace

std::string with_unit(double value, const std::string& unit) {
  return format_value(value) + (unit.empty() || unit == "-" ? "" : " " + unit);
}

std::string describe(const ResidualStats& s) {
  return "ResidualStats(S_r = " + format_value(s.sum_squares) + ", rms " + format_value(s.rms) + ", max |residual| " +
         format_value(s.max_abs) + ", max relative " + format_value(s.max_rel) + ")";
}

std::string describe(const BasisSeries& s) {
  return "BasisSeries(" + to_string(s.family()) + ", " + to_string(s.scaling()) + ", " + to_string(s.target()) + ", " +
         count(static_cast<std::size_t>(s.harmonics()), "harmonics") + ", m = " + format_value(s.m()) +
         ", T = " + with_unit(s.period(), "s") + ", " + count(static_cast<std::size_t>(s.coefficients().size()), "coefficients") + ")";
}

std::string describe(const BasisFit& f) {
  return "BasisFit(" + to_string(f.series.family()) + ", " + count(static_cast<std::size_t>(f.series.harmonics()), "harmonics") +
         ", m = " + format_value(f.series.m()) + ", S_r = " + format_value(f.samples.sum_squares) + ", rms " +
         format_value(f.samples.rms) + ", cond " + format_value(f.condition_number) + ", " +
         count(static_cast<std::size_t>(f.fits_evaluated), "fits evaluated") + ")";
}

std::string describe(const FittedQuantity& q) {
  return "FittedQuantity(" + to_string(q.fit.series.family()) + ", " +
         count(static_cast<std::size_t>(q.fit.series.harmonics()), "harmonics") + ", rms " + format_value(q.fit.samples.rms) +
         " at the samples, rms " + format_value(q.held_out.rms) + " and max relative " + format_value(q.held_out.max_rel) +
         " held out)";
}

std::string describe(const OrbitSamples& s) {
  return "OrbitSamples(" + count(static_cast<std::size_t>(s.time.size()), "samples") + ", " + time_span(s.time) +
         ", max density " + with_unit(s.density.size() ? s.density.maxCoeff() : std::nan(""), "kg/m^3") + ")";
}

std::string describe(const IntegratorStats& s) {
  return "IntegratorStats(" + std::to_string(s.steps) + " steps, " + std::to_string(s.rhs_evaluations) +
         " rhs evaluations, " + std::to_string(s.error_test_failures) + " error test failures, " +
         std::to_string(s.nonlinear_iterations) + " nonlinear iterations, " +
         std::to_string(s.nonlinear_convergence_failures) + " convergence failures)";
}

std::string describe(const OrbitState& s) {
  return "OrbitState(M = " + with_unit(s.mean_anomaly, "rad") + ", nu = " + with_unit(s.true_anomaly, "rad") +
         ", r = " + with_unit(s.radius, "m") + ", altitude " + with_unit(s.altitude / 1e3, "km") + ", v = " +
         with_unit(s.speed, "m/s") + ")";
}

std::string describe(const OrbitStates& s) {
  return "OrbitStates(" + count(static_cast<std::size_t>(s.radius.size()), "times") + ", altitude " +
         with_unit(s.altitude.size() ? s.altitude.minCoeff() / 1e3 : std::nan(""), "km") + " to " +
         with_unit(s.altitude.size() ? s.altitude.maxCoeff() / 1e3 : std::nan(""), "km") + ")";
}

std::string describe(const PitchCoefficientArrays& a) {
  return "PitchCoefficientArrays(" + count(static_cast<std::size_t>(a.hill.size()), "times") + ", max |damping| " +
         with_unit(max_abs(a.damping), "1/s") + ", max |hill| " + with_unit(max_abs(a.hill), "1/s^2") + ")";
}

std::string describe(const PitchHistory& h) {
  return "PitchHistory(" + count(static_cast<std::size_t>(h.time.size()), "points") + ", " + time_span(h.time) +
         ", max |alpha| " + with_unit(max_abs(h.alpha), "rad") + ", " + std::to_string(h.stats.steps) + " steps)";
}

std::string describe(const PitchSummary& s) {
  return "PitchSummary(" + count(s.max_abs_alpha_per_orbit.size(), "orbits") + ", steady max |alpha| " +
         with_unit(s.steady_max_abs_alpha, "rad") + ", pointing limit " + with_unit(s.pointing_limit, "rad") + " (" +
         (s.pointing_met ? "met" : "violated") + "), settling time " + with_unit(s.settling_time, "s") + ")";
}

std::string describe(const PeriodicSpline& s) {
  return "PeriodicSpline(" + count(s.nodes(), "nodes") + ", T = " + with_unit(s.period(), "s") + ", " +
         to_string(s.target()) + ")";
}

std::string describe(const ContinuationPoint& p) {
  return "ContinuationPoint(parameter " + format_value(p.parameter) + ", alpha(0) = " + with_unit(p.alpha0, "rad") +
         ", max |alpha| " + with_unit(p.max_abs_alpha, "rad") + ", " + to_string(p.floquet.hill.classification) +
         ", max |lambda_D| = " + format_value(p.floquet.damped_spectral_radius) + ")";
}

std::string describe(const Continuation& c) {
  std::string span;
  if (!c.points.empty()) {
    span = " from " + format_value(c.points.front().parameter) + " to " + format_value(c.points.back().parameter);
  }
  return "Continuation(" + c.parameter + span + ", " + count(c.points.size(), "points") + ", " +
         count(c.bifurcations.size(), "bifurcations") + ", " + printable(c.stopped, 80) + ")";
}

std::string describe(const LyapunovReduction& r) {
  return "LyapunovReduction(N = " + std::to_string(r.samples) + ", T = " + with_unit(r.period, "s") + ", w = " +
         format_value(r.damping_sum) + ", C_ma = " + with_unit(r.cma, "1/rad") + ", Lyapunov number " +
         format_value(r.lyapunov_number) + " (" + (r.lyapunov_stable ? "bounded" : "not shown bounded") + "))";
}

std::string describe(const RollYawSpectrum& s) {
  return "RollYawSpectrum(" + to_string(s.classification) + ", spectral radius " + format_value(s.spectral_radius) +
         " per period, tolerance " + format_value(s.tolerance) + ")";
}

std::string describe(const RollYawChart& c) {
  std::string shape;
  for (const SweepAxis& a : c.axes) shape += (shape.empty() ? "" : " x ") + std::to_string(a.values.size());
  const auto is = [&c](RollYawClass k) {
    return static_cast<std::size_t>(std::count(c.classes.begin(), c.classes.end(), static_cast<int>(k)));
  };
  return "RollYawChart(" + (shape.empty() ? std::string("no axes") : shape) + " cells, reference " +
         to_string(c.reference) + ", " + std::to_string(is(RollYawClass::stable) + is(RollYawClass::asymptotically_stable)) +
         " stable, " + std::to_string(is(RollYawClass::unstable)) + " unstable)";
}

std::string describe(const MissionElements& e) {
  return "MissionElements(a = " + with_unit(e.semi_major_axis / 1e3, "km") + ", e = " + format_value(e.eccentricity) +
         ", i = " + with_unit(e.inclination * deg_per_rad, "deg") + ", omega_p = " +
         with_unit(e.argument_of_perigee * deg_per_rad, "deg") + ", Omega = " + with_unit(e.raan * deg_per_rad, "deg") +
         ", t = " + with_unit(e.time, "s") + ")";
}

std::string describe(const ElementRates& r) {
  return "ElementRates(per orbit: da = " + with_unit(r.semi_major_axis, "m") + ", de = " + format_value(r.eccentricity) +
         ", di = " + with_unit(r.inclination, "rad") + ", domega_p = " + with_unit(r.argument_of_perigee, "rad") +
         ", dOmega = " + with_unit(r.raan, "rad") + ", dt = " + with_unit(r.time, "s") + ")";
}

std::string describe(const MissionResult& r) {
  return "MissionResult(ended by " + printable(r.end_reason, 20) + " after " + with_unit(r.lifetime_days, "d") + ", " +
         count(r.orbits(), "orbits") + ", end perigee " + with_unit(r.end_perigee_km, "km") + ", stable fraction " +
         format_value(r.stable_fraction) + ", " + count(r.class_changes.size(), "class changes") + ")";
}

std::string describe(const AxisConfig& a) {
  return "AxisConfig('" + printable(a.name, 40) + "', " + std::to_string(a.num) + " values from " + format_value(a.start) +
         " to " + format_value(a.stop) + ", " + printable(a.scale, 20) + ")";
}

std::string describe(const BasisOptions& o) {
  return "BasisOptions(family='" + to_string(o.family) + "', scaling='" + to_string(o.scaling) + "', target='" +
         to_string(o.target) + "', harmonics=" + std::to_string(o.harmonics) + ", m=" + format_value(o.m) +
         ", search_m=" + yes_no(o.search_m) + ", m_max=" + format_value(o.m_max) + ")";
}

std::string describe(const SweepOptions& o) {
  return "SweepOptions(path='" + to_string(o.path) + "', boundary_tolerance=" + format_value(o.boundary_tolerance) +
         ", threads=" + std::to_string(o.threads) + ", " + count(o.grid_bounds.size(), "grid bounds") +
         (o.bounds_only ? ", bounds only" : "") + ")";
}

std::string describe(const DipteChartSpec& s) {
  return "DipteChartSpec(" + axes_shape(s.axes) + ", path " + to_string(s.options.path) + ", apogee " +
         with_unit(s.model.apogee_km, "km") + ", perigee " + with_unit(s.model.perigee_km, "km") + ")";
}

std::string describe(const MathieuChartSpec& s) {
  return "MathieuChartSpec(" + axes_shape(s.axes) + ", path " + to_string(s.options.path) + ")";
}

std::string describe(const Environment& e) {
  return "Environment(rho = " + with_unit(e.density, "kg/m^3") + ", |v_rel| = " + with_unit(e.speed, "m/s") +
         ", nu = " + with_unit(e.true_anomaly, "rad") + ", sideslip " + with_unit(e.sideslip, "rad") + ")";
}

std::string describe(const LyapunovCoefficients& c) {
  return "LyapunovCoefficients(k0 = " + with_unit(c.k0, "1/s") + ", k1 = " + with_unit(c.k1, "1/s") + ", k2 = " +
         with_unit(c.k2, "1/s") + ", k3 = " + with_unit(c.k3, "1/s") + ")";
}

std::string describe(const MissionOptions& o) {
  return "MissionOptions(C_D = " + format_value(o.drag_coefficient) + ", m = " + with_unit(o.mass, "kg") +
         ", re-entry " + with_unit(o.reentry_altitude / 1e3, "km") + ", max " + with_unit(o.max_years, "years") +
         (o.f107_days.empty() ? ", F10.7 " + with_unit(o.f107, "sfu") : ", F10.7 table of " + count(o.f107_days.size(), "days")) +
         ")";
}

std::string describe(const UqOptions& o) {
  return "UqOptions(method='" + to_string(o.method) + "', samples=" + std::to_string(o.samples) + ", scramblings=" +
         std::to_string(o.scramblings) + ", seed=" + std::to_string(o.seed) + ", indices=" + yes_no(o.indices) +
         ", confidence=" + format_value(o.confidence) + ")";
}

std::string describe_fields(const PeriodicSystem& s) {
  return "(" + printable(s.name(), 80) + ", T = " + with_unit(s.period(), "s") + ", " +
         count(s.breakpoints().size(), "breakpoints") + ")";
}

std::string describe_fields(const CoefficientSource& s) {
  return "(" + s.name() + ", orbit T = " + with_unit(s.orbit().period(), "s") +
         (s.co_rotating() ? ", co-rotating atmosphere" : ", atmosphere at rest") + ")";
}

namespace aero {
namespace {
std::string vector3(const Eigen::Vector3d& v, const std::string& unit) {
  return "(" + format_value(v.x()) + ", " + format_value(v.y()) + ", " + format_value(v.z()) + ")" +
         (unit.empty() ? "" : " " + unit);
}
}  // namespace

std::string describe(const Box& b) {
  return "Box(center " + vector3(b.center, "m") + ", size " + vector3(b.size, "m") + ", divisions " +
         std::to_string(b.divisions) + ")";
}

std::string describe(const Plate& p) {
  return "Plate(center " + vector3(p.center, "m") + ", edges " + vector3(p.edge_a, "m") + " and " + vector3(p.edge_b, "m") +
         ", " + std::to_string(p.divisions_a) + " x " + std::to_string(p.divisions_b) + " facets)";
}

std::string describe(const RearPanels& r) {
  return "RearPanels(" + count(static_cast<std::size_t>(std::max(r.count, 0)), "panels") + " of " +
         with_unit(r.panel_length, "m") + " x " + with_unit(r.panel_width, "m") + ", hinge " +
         with_unit(r.hinge_angle * 180.0 / 3.14159265358979323846, "deg") + ", divisions " + std::to_string(r.divisions) + ")";
}

std::string describe(const MassPart& p) {
  return "MassPart(" + with_unit(p.mass, "kg") + ", centroid " + vector3(p.centroid, "m") + ")";
}

std::string describe(const FlowConditions& f) {
  return "FlowConditions(V = " + with_unit(f.speed, "m/s") + ", T = " + with_unit(f.temperature, "K") + ", M = " +
         with_unit(f.molar_mass, "kg/mol") + ")";
}

std::string describe(const GasSurface& g) {
  return "GasSurface(" + to_string(g.model) + ", alpha_E = " + format_value(g.energy_accommodation) + ", sigma_n = " +
         format_value(g.normal_accommodation) + ", sigma_t = " + format_value(g.tangential_accommodation) + ", T_w = " +
         with_unit(g.wall_temperature, "K") + ")";
}

std::string describe(const AeroOptions& o) {
  return "AeroOptions(S = " + with_unit(o.reference_area, "m^2") + ", l = " + with_unit(o.reference_length, "m") +
         ", centre of mass " + vector3(o.center_of_mass, "m") + ", " + to_string(o.surface.model) + ", V = " +
         with_unit(o.flow.speed, "m/s") + ", shadows " + yes_no(o.ray_cast_shadows) + ")";
}

std::string describe(const CouplingOptions& o) {
  return "CouplingOptions(ray_cast_shadows=" + yes_no(o.ray_cast_shadows) + ", back_face_flux=" + yes_no(o.back_face_flux) +
         ", orbit_samples=" + std::to_string(o.orbit_samples) + ", threads=" + std::to_string(o.threads) +
         ", co_rotating=" + yes_no(o.co_rotating) + ")";
}

std::string describe(const AeroPoint& p) {
  return "AeroPoint(alpha " + with_unit(p.alpha, "rad") + ", q_hat " + format_value(p.pitch_rate) + ", C_D = " +
         format_value(p.drag) + ", C_L = " + format_value(p.lift) + ", C_m = " + format_value(p.moment) + ", C_ma = " +
         with_unit(p.moment_slope, "1/rad") + ", " + std::to_string(p.shadowed) + " shadowed)";
}

std::string describe(const AeroCurve& c) {
  std::string span;
  if (c.alpha.size() > 0) span = ", alpha " + format_value(c.alpha.minCoeff()) + " to " + with_unit(c.alpha.maxCoeff(), "rad");
  return "AeroCurve(" + count(static_cast<std::size_t>(c.alpha.size()), "angles") + span + ", max |C_m| " +
         format_value(max_abs(c.moment)) + ")";
}

std::string describe(const FlowPoint& p) {
  return "FlowPoint(force " + vector3(p.force, "") + ", moment " + vector3(p.moment, "") + ", " +
         std::to_string(p.shadowed) + " shadowed)";
}

std::string describe(const Trim& t) {
  return "Trim(alpha " + with_unit(t.alpha, "rad") + ", C_ma = " + with_unit(t.moment_slope, "1/rad") + ", C_mq = " +
         format_value(t.pitch_damping) + ", " + (t.stable ? "stable" : "unstable") + ")";
}

std::string describe(const OrbitAeroSample& s) {
  return "OrbitAeroSample(t = " + with_unit(s.time, "s") + ", altitude " + with_unit(s.altitude / 1e3, "km") +
         ", speed ratio " + format_value(s.speed_ratio) + ", trim alpha " + with_unit(s.trim.alpha, "rad") + ", C_D = " +
         format_value(s.drag) + ")";
}

std::string describe(const TriangleMesh& m) {
  return "TriangleMesh(" + count(m.size(), "triangles") + ", " + count(m.vertices().size(), "vertices") + ", area " +
         with_unit(m.area(), "m^2") + ", from " + printable(m.source(), 60) + ")";
}

std::string describe(const MassProperties& m) {
  return "MassProperties(" + with_unit(m.mass, "kg") + ", centre of mass " + vector3(m.center_of_mass, "m") +
         ", inertia diagonal " + vector3(m.inertia.diagonal(), "kg m^2") + ")";
}

std::string describe(const PanelAero& a) {
  return "PanelAero(" + count(a.mesh().size(), "panels") + ", S = " + with_unit(a.options().reference_area, "m^2") +
         ", l = " + with_unit(a.options().reference_length, "m") + ", V = " + with_unit(a.options().flow.speed, "m/s") +
         ", speed ratio " + format_value(a.speed_ratio()) + ")";
}

std::string describe(const GeometryVehicle& v) {
  return "GeometryVehicle(" + printable(v.source, 60) + ", " + count(v.mesh.size(), "triangles") + ", " +
         with_unit(v.mass.mass, "kg") + ", S = " + with_unit(v.reference_area, "m^2") + ", l = " +
         with_unit(v.reference_length, "m") + (v.has_rear_panels ? ", rear panels " + with_unit(v.hinge_angle_deg, "deg") : "") +
         ")";
}
}  // namespace aero
}  // namespace dipte
