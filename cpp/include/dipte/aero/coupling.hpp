#pragma once
/// The pitch model's coefficients and inertias from a geometry vehicle on an orbit
/// (docs/aero.md, "Coupling into the pitch model"): the configuration's aero.model = "geometry".
/// The flow at a point of the orbit has the orbit's speed V there (vis-viva, the speed the pitch
/// model's rho v^2 uses) and the atmosphere's temperature T and mean molar mass M at its altitude
/// when the density profile tabulates both (the embedded NRLMSISE-00 profiles do), else the
/// vehicle file's [flow] T and M. The linear model is taken about the trim nearest alpha = 0
/// at perigee: C_ma = dC_m/dalpha [1/rad] and C_mq there, C_madot = 0 (free-molecular flow
/// keeps no memory); J = I_yy, I_xx and I_zz from the vehicle's mass model (parts or its given
/// [mass]). SI units; angles in rad.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "dipte/aero/mass.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/atmosphere.hpp"
#include "dipte/model.hpp"
#include "dipte/orbit.hpp"

namespace dipte::aero {

/// The largest |trim angle| [rad] the linear model may be taken about: 10 deg, where
/// sin alpha ~ alpha is off by 0.5 % (the linear pitch equation's reach).
inline constexpr double max_trim_angle = 10 * pi / 180;

struct CouplingOptions {
  bool ray_cast_shadows = true;  ///< hide panels behind other parts (AeroOptions)
  bool back_face_flux = true;    ///< thermal flux on panels facing away (AeroOptions)
  /// Points of the orbit, equally spaced in time from perigee to apogee (both included), where
  /// the coefficients are evaluated to show how they vary along the orbit; >= 2.
  int orbit_samples = 9;
  int threads = 0;  ///< OpenMP threads of the C_m curve (0: all); the result does not depend on it
  /// The flow speed is the speed through the co-rotating air |v_rel| (docs/model.md), else v.
  bool co_rotating = true;
};
/// Throws InputError for orbit_samples outside 2..10000 or threads < 0.
void validate(const CouplingOptions& options);

/// The coefficients at one point of the orbit.
struct OrbitAeroSample {
  double time = 0;         ///< t [s] from apogee
  double altitude = 0;     ///< [m]
  FlowConditions flow;     ///< V of the orbit there; T and M of the profile there, or of the vehicle
  double speed_ratio = 0;  ///< s = V / sqrt(2 R T / M) [-]
  Trim trim;               ///< the trim followed from perigee: alpha [rad], C_ma [1/rad], C_mq [-], stable
  double drag = 0;         ///< C_D [-] at that trim
};

/// Where the coupling's T and M came from.
enum class FlowSource {
  profile,  ///< the density profile's temperature and molar mass columns at each altitude
  vehicle,  ///< the vehicle file's [flow] (the profile has no such columns, or none was given)
};
std::string to_string(FlowSource source);

/// What the geometry gives the pitch model, and how it was found.
struct GeometryCoupling {
  std::string source;           ///< the vehicle's source (its file)
  std::size_t triangles = 0;    ///< of the vehicle's mesh
  MassProperties mass;          ///< mass [kg], centre of mass [m], inertia tensor [kg m^2]
  Vehicle vehicle;              ///< S, l of the vehicle; J = I_yy, I_xx, I_zz of its mass model
  /// C_ma [1/rad] and C_mq [-] at the perigee trim, C_madot = 0, and the lateral derivatives
  /// C_lbeta ... C_nr there (PanelAero::lateral_derivatives).
  AeroCoefficients coefficients;
  Trim trim;                    ///< the perigee trim the linear model is taken about
  std::vector<Trim> trims;      ///< every trim of the perigee curve
  /// The perigee curve over -180..180 deg in 1 deg steps (361 angles, derivatives included):
  /// the nonlinear pitch equation's C_m(alpha).
  AeroCurve curve;
  AeroOptions options;          ///< the perigee evaluation: S, l, centre of mass, flow, surface, shadowing
  double speed_ratio = 0;       ///< s at perigee [-]
  FlowSource flow_source = FlowSource::vehicle;  ///< where T and M came from
  /// Says where T and M came from, for people: "the density profile 'embedded:mean'" or
  /// "the vehicle file's [flow] (the density profile '...' has no temperature and molar mass columns)".
  std::string flow_origin;
  std::vector<OrbitAeroSample> along_orbit;  ///< perigee first, apogee last
  CouplingOptions coupling;
  GeometryVehicle input;        ///< the vehicle it was computed from (geometric chart axes rebuild it)
};

/// The geometric quantities a chart may vary (NaN keeps the vehicle's own): the centre of mass
/// moved along x [m] (the moment reference; the inertias about it are kept, as for a ballast
/// shift whose own inertia is negligible), the rear panels' hinge angle [deg] (mesh, centre of
/// mass and inertias rebuilt from the vehicle file) and the Sentman energy accommodation [-].
struct GeometryChange {
  double com_offset_x = 0;            ///< [m], added to the centre of mass's x
  double hinge_angle_deg = std::nan("");  ///< [deg]
  double energy_accommodation = std::nan("");  ///< alpha_E [-]
};

/// What the pitch model takes from the geometry at one GeometryChange.
struct GeometryPoint {
  Vehicle vehicle;                ///< S, l, J = I_yy, I_xx, I_zz
  AeroCoefficients coefficients;  ///< C_ma [1/rad], C_mq [-], C_madot = 0 and C_lbeta ... C_nr at the perigee trim
  Trim trim;                      ///< the perigee trim followed from the coupling's
};

/// The coupling's perigee coefficients and pitch vehicle with `change` applied, at the coupling's
/// perigee flow (the same V, T and M). The trim is followed from the coupling's (five angles
/// 0.5 deg apart, else the full circle); InputError (naming the change) when it lies beyond
/// max_trim_angle, for a hinge angle without rear panels, or alpha_E outside [0, 1].
GeometryPoint geometry_point(const GeometryCoupling& coupling, const GeometryChange& change);

/// The coupling of `vehicle` on `orbit` in the atmosphere `profile`: T and M at each point from
/// the profile when it has both columns, else from the vehicle's [flow]. Throws InputError (naming
/// the vehicle's source) for invalid options, an orbit the profile does not cover, or when no trim
/// lies within max_trim_angle of alpha = 0 at perigee (the linear model has no equilibrium to be
/// taken about; the nonlinear equation still applies).
GeometryCoupling couple_geometry(const GeometryVehicle& vehicle, const Orbit& orbit, const DensityProfile& profile,
                                 const CouplingOptions& options = {});
/// The same with the vehicle's [flow] T and M everywhere (no atmosphere given).
GeometryCoupling couple_geometry(const GeometryVehicle& vehicle, const Orbit& orbit,
                                 const CouplingOptions& options = {});

/// The trim of `trims` nearest `alpha` [rad] (a stable one on a tie); InputError when empty.
Trim nearest_trim(const std::vector<Trim>& trims, double alpha);

}  // namespace dipte::aero
