#pragma once
/// The TOML configuration shared by the Python package and dipte_sweep (one schema,
/// validated here): orbit, atmosphere, vehicle, coefficients, aero, model, pitch, sweep,
/// output, uq. Unknown keys are rejected with the nearest valid key suggested; every
/// message names the key, the value and what was expected.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dipte/aero/vehicle_file.hpp"
#include "dipte/choice.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/pitch.hpp"
#include "dipte/sweep.hpp"
#include "dipte/uncertain.hpp"

namespace dipte {

/// The choices of the configuration's text keys that no engine enum holds (dipte/choice.hpp):
/// aero.model, aero.moment_curve and sweep.axes.scale; the others are the engine's tables.
enum class AeroModel { coefficients, geometry };
const ChoiceTable<AeroModel>& aero_model_choices();
enum class MomentCurveChoice { linear, plate };
const ChoiceTable<MomentCurveChoice>& moment_curve_choices();
enum class AxisScale { linear, log };
const ChoiceTable<AxisScale>& axis_scale_choices();

struct AxisConfig {
  std::string name;
  double start = 0, stop = 0;
  int num = 0;
  std::string scale = "linear";  ///< a name of axis_scale_choices()
};

struct Config {
  /// Every registry parameter's value ([orbit], [vehicle], [coefficients],
  /// atmosphere.density_scale) and model.gravity_gradient.
  ModelParameters model{};
  // [aero] (docs/aero.md, "Coupling into the pitch model")
  std::string aero_model = "coefficients";  ///< a name of aero_model_choices()
  std::string aero_vehicle;                 ///< the vehicle file (TOML) of aero.model = "geometry"
  bool aero_ray_cast_shadows = true;        ///< hide panels behind other parts
  bool aero_back_face_flux = true;          ///< thermal flux on panels facing away from the flow
  int aero_orbit_samples = 9;               ///< points from perigee to apogee where the coefficients are shown
  /// The nonlinear model's C_m(alpha) without a geometry: "linear" (C_ma alpha) or "plate"
  /// (C_ma sin alpha max(cos alpha, 0)); docs/model.md, "Beyond small angles".
  std::string aero_moment_curve = "linear";
  /// Every key set by the text or an override ("section.key" -> where: "config.toml, line 12"):
  /// aero.model = "geometry" refuses the keys the geometry supplies when they are given.
  std::map<std::string, std::string> given;
  // [orbit] beyond the apsides (docs/mission.md)
  // [mission] (dipte mission; docs/mission.md)
  double mission_drag_coefficient = 2.2;    ///< C_D [-] of the drag (aero.model = "geometry": the vehicle's)
  double mission_mass_kg = 4;               ///< m [kg] (aero.model = "geometry": the vehicle's)
  double mission_reentry_altitude_km = 120; ///< the mission ends when perigee falls below this [km]
  double mission_max_years = 25;            ///< longest mission [years]
  double mission_f107 = 0;                  ///< constant F10.7 [sfu] in [70, 250]; 0: atmosphere.profile throughout
  /// F10.7 [sfu] against day [d] from mission.f107_table ([[day, f107], ...]) or mission.f107_file.
  std::vector<double> mission_f107_days, mission_f107_values;
  std::string mission_f107_origin;          ///< where the table came from ("config.toml, line 30"), for messages
  std::string mission_f107_file;            ///< a 2-column file of day [d] and F10.7 [sfu] (empty: none)
  double mission_rtol = 1e-10;              ///< the decay integration's relative tolerance
  // [atmosphere]
  std::string profile = "mean";         ///< an embedded name (mean, low, high) or a file path
  std::string interpolation = to_string(default_interpolation);  ///< a name of interpolation_choices()
  bool co_rotating = default_co_rotating;  ///< the air turns with the Earth (false: at rest)
  // [model]
  // Each default the engine struct's, as a name of its choice table.
  std::string source = source_choices().name(default_source);  ///< a name of source_choices()
  int fit_samples = FitSourceOptions{}.samples;
  std::string fit_sampling = to_string(FitSourceOptions{}.sampling);  ///< a name of sampling_choices()
  std::string forcing = to_string(ModelOptions{}.forcing);         ///< a name of forcing_choices()
  bool rate_coupling = ModelOptions{}.rate_coupling;
  // [pitch]
  double alpha0_deg = 2, alpha_rate0_deg_s = 0, orbits = 50, full_cone_deg = 2;
  int points_per_orbit = default_points_per_orbit;
  std::string method = to_string(IntegratorOptions{}.method);  ///< CVODE method: a name of method_choices()
  double rtol = IntegratorOptions{}.rtol, atol = IntegratorOptions{}.atol;
  // [sweep]
  std::vector<AxisConfig> axes{{"cma", -10, 0, 101, "linear"}, {"damping_sum", -50, 0, 101, "linear"}};
  std::string path = to_string(SweepOptions{}.path);  ///< a name of sweep_path_choices()
  FastOptions fast{};
  double cvode_rtol = SweepOptions{}.cvode.rtol, cvode_atol = SweepOptions{}.cvode.atol;
  double boundary_tolerance = SweepOptions{}.boundary_tolerance;
  double max_memory_mb = static_cast<double>(SweepOptions{}.max_memory_bytes >> 20);  ///< [MiB]
  int threads = SweepOptions{}.threads;
  bool roll_yaw = DipteChartSpec{}.roll_yaw;                       ///< the roll-yaw verdict beside pitch's
  std::string roll_yaw_reference = DipteChartSpec{}.roll_yaw_reference;  ///< a name of roll_yaw_reference_choices()
  // [output]
  std::string csv, npz;  ///< chart files (empty: not written)
  // [uq] (a probability run, dipte uq; docs/uq.md)
  std::vector<Distribution> uq_inputs;  ///< [[uq.inputs]]: the uncertain inputs (none by default)
  std::string uq_method = to_string(UqOptions{}.method);  ///< a name of sampling_method_choices()
  int uq_samples = static_cast<int>(UqOptions{}.samples);
  int uq_scramblings = UqOptions{}.scramblings;
  long long uq_seed = static_cast<long long>(UqOptions{}.seed);
  bool uq_indices = UqOptions{}.indices;
  double uq_confidence = UqOptions{}.confidence;
  int uq_nearest = UqOptions{}.nearest;
  std::string uq_npz, uq_summary;  ///< result files: every sample (.npz) and the summary (JSON); empty: none
};

/// Parses and validates TOML text; `source` names it in messages ("config.toml").
Config parse_config(const std::string& text, const std::string& source = "config");
/// Reads and parses a file. A relative atmosphere.profile file path in it names a file in
/// the configuration's folder (the result holds that path joined to the folder), so that a
/// configuration and its profile can be moved together; overrides and parse_config read
/// paths from the working folder.
Config load_config(const std::string& path);
/// Applies one override "section.key=value" (value in TOML syntax; bare words are strings).
void apply_override(Config& config, const std::string& assignment);
/// The full default configuration as commented TOML (parses back to Config{}).
std::string default_config_toml();
/// The configuration as TOML (reproduces the run when passed back).
std::string to_toml(const Config& config);
/// Every valid key, "section.key", with its help text (unit and valid range).
std::vector<std::pair<std::string, std::string>> config_keys();
/// Every key whose value is a name of a choice table, with that table's key (choice_lists()):
/// ("model.forcing", "forcing"), ...
std::vector<std::pair<std::string, std::string>> config_choices();

/// The checks that span keys, made before any computation (and by chart_spec): apogee not
/// below perigee, the profile loadable, both altitudes inside its table. Each message names
/// the keys. parse_config checks each key alone, so that overrides can follow.
void check_config(const Config& config);
/// The model the configuration describes (checks it and loads the profile): the one way a
/// configuration becomes a model, for dipte_sweep, the Python layer and the report alike.
/// With aero.model = "geometry" the vehicle (S, l, J, I_xx, I_zz) and the coefficients
/// (C_ma, C_mq, C_madot = 0) come from aero.vehicle at perigee (aero::couple_geometry), and the
/// spec's `geometry` records how.
ModelSpec model_from_config(const Config& config);
/// The configuration keys the geometry supplies with aero.model = "geometry": every registry
/// key of [vehicle] and [coefficients], and aero.moment_curve (the vehicle's own C_m curve).
std::vector<std::string> geometry_keys();
/// The vehicle file aero.vehicle names (InputError naming the key when it is empty or unreadable).
aero::GeometryVehicle config_vehicle(const Config& config);
/// The chart options of [sweep].
SweepOptions sweep_options(const Config& config);
/// The chart the configuration describes: model_from_config, the axes and sweep_options.
DipteChartSpec chart_spec(const Config& config);
/// The same over `model`, a model_from_config(config) already made (so that the geometry is
/// not evaluated again for every chart of a report).
DipteChartSpec chart_spec(const Config& config, const ModelSpec& model);
/// The density profile the configuration names.
DensityProfile config_profile(const Config& config);
/// The sampling options of [uq], checked across keys (Sobol: samples = scramblings x 2^k).
UqOptions uq_options(const Config& config);
/// The pitch integration options of [pitch].
IntegratorOptions integrator_options(const Config& config);

}  // namespace dipte
