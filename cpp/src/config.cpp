#include "dipte/config.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>

#define TOML_HEADER_ONLY 1
#include <toml++/toml.h>

#include "detail/text_file.hpp"
#include "detail/utf8.hpp"
#include "dipte/aero/coupling.hpp"
#include "dipte/errors.hpp"
#include "dipte/mission.hpp"
#include "dipte/parameters.hpp"
#include "dipte/roll_yaw.hpp"
#include "dipte/solar.hpp"

namespace dipte {

DIPTE_CHOICE_TABLE(AeroModel, aero_model_choices, "aero_model", "aero model",
                   {AeroModel::coefficients, "coefficients", "the [vehicle] and [coefficients] keys"},
                   {AeroModel::geometry, "geometry", "the vehicle file aero.vehicle at perigee"})

DIPTE_CHOICE_TABLE(MomentCurveChoice, moment_curve_choices, "moment_curve", "moment curve",
                   {MomentCurveChoice::linear, "linear", "C_m = C_ma alpha"},
                   {MomentCurveChoice::plate, "plate", "C_m = C_ma sin alpha max(cos alpha, 0) (plate)"})

DIPTE_CHOICE_TABLE(AxisScale, axis_scale_choices, "axis_scale", "axis scale",
                   {AxisScale::linear, "linear", "equally spaced values"},
                   {AxisScale::log, "log", "equally spaced logarithms"})

namespace {

// aero.model = "geometry" (the key is checked when it is set).
bool uses_geometry(const Config& c) { return aero_model_choices().parse(c.aero_model, "aero.model") == AeroModel::geometry; }

// One scalar key of the schema.
struct Field {
  std::string section, key, help;  // help: unit and valid range, shown in --help and defaults
  enum Kind { real, integer, boolean, text } kind;
  std::function<void(Config&, const toml::node&, const std::string& where)> set;
  std::function<std::string(const Config&)> get;  // as a TOML literal
  std::string choice = {};  // key of the choice table of its values (choice_lists()), "" for none
  std::string name() const { return section + "." + key; }
};

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
  }
}

// A TOML basic string in ASCII only: quotes and backslashes escaped, control and non-ASCII
// characters as \uXXXX or \UXXXXXXXX, so that any text (a path with a newline or an
// accent) writes back as TOML that parses to itself. InputError for invalid UTF-8.
std::string quote(const std::string& s, const std::string& where = "string") {
  std::string out = "\"";
  char buffer[16];
  for (std::size_t i = 0; i < s.size();) {
    std::uint32_t code = 0;
    const std::size_t n = detail::utf8_decode(s, i, code);
    if (n == 0) throw InputError(where + ": invalid UTF-8 at byte " + std::to_string(i));
    if (code == '"' || code == '\\') {
      out += '\\';
      out += static_cast<char>(code);
    } else if (code < 0x20 || code == 0x7f || code >= 0x80) {
      std::snprintf(buffer, sizeof buffer, code > 0xFFFF ? "\\U%08x" : "\\u%04x", static_cast<unsigned>(code));
      out += buffer;
    } else {
      out += static_cast<char>(code);
    }
    i += n;
  }
  return out + "\"";
}

std::string literal(double x) {
  std::string s = format_value(x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep it a float in TOML
  return s;
}

using Check = std::function<bool(double)>;

Field real_field(const char* section, const char* key, const char* help, double& (*ref)(Config&),
                 Check ok = nullptr) {
  Field f{section, key, help, Field::real, nullptr, nullptr};
  const std::string name = f.name(), h = help;
  f.set = [ref, ok, name, h](Config& c, const toml::node& n, const std::string& where) {
    std::optional<double> v = n.value<double>();
    if (!v || n.is_boolean() || n.is_string()) {
      throw InputError(where + ": " + name + " must be a number (" + h + "), got " + type_name(n));
    }
    if (!std::isfinite(*v) || (ok && !ok(*v))) {
      throw InputError(where + ": " + name + " = " + format_value(*v) + " is out of range (" + h + ")");
    }
    ref(c) = *v;
  };
  f.get = [ref](const Config& c) { return literal(ref(const_cast<Config&>(c))); };
  return f;
}

Field int_field(const char* section, const char* key, const char* help, int& (*ref)(Config&), long lo, long hi) {
  Field f{section, key, help, Field::integer, nullptr, nullptr};
  const std::string name = f.name(), h = help;
  f.set = [ref, lo, hi, name, h](Config& c, const toml::node& n, const std::string& where) {
    if (!n.is_integer()) throw InputError(where + ": " + name + " must be an integer (" + h + "), got " + type_name(n));
    const long v = static_cast<long>(*n.value<int64_t>());
    if (v < lo || v > hi) {
      throw InputError(where + ": " + name + " = " + std::to_string(v) + " is out of range (" + h + ")");
    }
    ref(c) = static_cast<int>(v);
  };
  f.get = [ref](const Config& c) { return std::to_string(ref(const_cast<Config&>(c))); };
  return f;
}

Field bool_field(const char* section, const char* key, const char* help, bool& (*ref)(Config&)) {
  Field f{section, key, help, Field::boolean, nullptr, nullptr};
  const std::string name = f.name(), h = help;
  f.set = [ref, name, h](Config& c, const toml::node& n, const std::string& where) {
    if (!n.is_boolean()) throw InputError(where + ": " + name + " must be true or false (" + h + "), got " + type_name(n));
    ref(c) = *n.value<bool>();
  };
  f.get = [ref](const Config& c) { return ref(const_cast<Config&>(c)) ? "true" : "false"; };
  return f;
}

// "a, b, c": the allowed names in a message.
std::string names_text(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& s : names) list += (list.empty() ? "" : ", ") + s;
  return list;
}

Field text_field(const char* section, const char* key, const std::string& help, std::string& (*ref)(Config&),
                 std::vector<std::string> choices = {}) {
  Field f{section, key, help, Field::text, nullptr, nullptr};
  const std::string name = f.name(), h = help;
  f.set = [ref, choices, name, h](Config& c, const toml::node& n, const std::string& where) {
    if (!n.is_string()) throw InputError(where + ": " + name + " must be a string (" + h + "), got " + type_name(n));
    const std::string v = *n.value<std::string>();
    if (v.find('\0') != std::string::npos) {
      throw InputError(where + ": " + name + " contains a NUL character (\\u0000), which no name or path can hold");
    }
    if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
      throw InputError(where + ": " + name + " = '" + printable(v) + "' is not one of " + names_text(choices));
    }
    ref(c) = v;
  };
  f.get = [ref](const Config& c) { return quote(ref(const_cast<Config&>(c))); };
  return f;
}

// A text key that takes a name of `choices`: the allowed names from the table; the help
// `what` followed by the names and their descriptions unless `help` is given.
Field choice_field(const char* section, const char* key, const char* what, std::string& (*ref)(Config&),
                   const ChoiceList& choices, const char* help = nullptr) {
  Field f = text_field(section, key, help ? std::string(help) : std::string(what) + ": " + choices.described(), ref,
                       choices.names());
  f.choice = choices.key;
  return f;
}

// uq.seed: an integer 0..2^63-1 (TOML integers are 64-bit signed).
Field seed_field() {
  Field f{"uq", "seed", "seed of every random number of the run (recorded with the results), an integer >= 0", Field::integer,
          nullptr, nullptr};
  const std::string name = f.name(), h = f.help;
  f.set = [name, h](Config& c, const toml::node& n, const std::string& where) {
    if (!n.is_integer()) throw InputError(where + ": " + name + " must be an integer (" + h + "), got " + type_name(n));
    const int64_t v = *n.value<int64_t>();
    if (v < 0) throw InputError(where + ": " + name + " = " + std::to_string(v) + " is out of range (" + h + ")");
    c.uq_seed = v;
  };
  f.get = [](const Config& c) { return std::to_string(c.uq_seed); };
  return f;
}

bool positive(double x) { return x > 0; }
bool non_negative(double x) { return x >= 0; }

// A registry parameter's key: help, range and assignment from the registry.
Field parameter_field(const Parameter& p) {
  const auto dot = p.config_key.find('.');
  Field f{p.config_key.substr(0, dot), p.config_key.substr(dot + 1),
          p.symbol + " [" + p.unit + "], " + p.range_text() + ": " + p.description, Field::real, nullptr, nullptr};
  const std::string name = f.name();
  const Parameter* q = &p;
  f.set = [q, name](Config& c, const toml::node& n, const std::string& where) {
    std::optional<double> v = n.value<double>();
    if (!v || n.is_boolean() || n.is_string()) {
      throw InputError(where + ": " + name + " must be a number (" + q->label() + ", " + q->range_text() + "), got " +
                       type_name(n));
    }
    q->check(*v, where, name);
    q->assign(c.model, *v);
  };
  f.get = [q](const Config& c) { return literal(q->get(c.model)); };
  return f;
}

std::vector<Field> make_fields();

const std::vector<Field>& fields() {
  static const std::vector<Field> all = make_fields();
  return all;
}

std::vector<Field> make_fields() {
  const std::vector<Field> hand = {
      real_field("mission", "drag_coefficient", "drag coefficient C_D [-] of the decay, > 0 (aero.model = geometry: the vehicle's)",
                 [](Config& c) -> double& { return c.mission_drag_coefficient; }, positive),
      real_field("mission", "mass_kg", "vehicle mass m [kg] of the decay, > 0 (aero.model = geometry: the vehicle's)",
                 [](Config& c) -> double& { return c.mission_mass_kg; }, positive),
      real_field("mission", "reentry_altitude_km", "the mission ends when perigee falls below this [km], >= 0 (the profile must reach it)",
                 [](Config& c) -> double& { return c.mission_reentry_altitude_km; }, non_negative),
      real_field("mission", "max_years", "longest mission [years of 365.25 d], > 0: after it the vehicle has not re-entered",
                 [](Config& c) -> double& { return c.mission_max_years; }, positive),
      real_field("mission", "f107", "constant F10.7 [sfu] in [70, 250] over the mission (the embedded profiles interpolated); 0: atmosphere.profile throughout",
                 [](Config& c) -> double& { return c.mission_f107; }, [](double x) { return x == 0 || (x >= 70 && x <= 250); }),
      text_field("mission", "f107_file", "a file of day [d from deployment] and F10.7 [sfu] per line (# comments; days strictly increasing, the first <= 0); empty: none",
                 [](Config& c) -> std::string& { return c.mission_f107_file; }),
      real_field("mission", "rtol", "relative tolerance of the decay integration per step, in (0, 1)",
                 [](Config& c) -> double& { return c.mission_rtol; }, [](double x) { return x > 0 && x < 1; }),
      text_field("atmosphere", "profile", "density profile: embedded mean, low, high, or a file of altitude [km] and density [kg/m^3] "
                 "(optionally also temperature [K] and molar mass [kg/mol]; a relative path in a configuration file is read from that file's folder)",
                 [](Config& c) -> std::string& { return c.profile; }),
      choice_field("atmosphere", "interpolation", "log-density interpolation",
                   [](Config& c) -> std::string& { return c.interpolation; }, interpolation_choices().list()),
      bool_field("atmosphere", "co_rotating",
                 "the air turns with the Earth (omega_E = 7.2921159e-5 rad/s): the flow is v_rel = v - omega_E z x r "
                 "in the dynamic pressure, the flow direction and the damping (false: the air at rest, as the paper)",
                 [](Config& c) -> bool& { return c.co_rotating; }),
      choice_field("aero", "model",
                   "where C_ma, C_mq, C_madot, S, l and the inertias come from (docs/aero.md)",
                   [](Config& c) -> std::string& { return c.aero_model; }, aero_model_choices().list()),
      text_field("aero", "vehicle",
                 "vehicle file for aero.model = geometry (TOML: boxes, plates, rear panels, masses; e.g. "
                 "data/vehicle_3u_rear_panels.toml), a path from the working folder",
                 [](Config& c) -> std::string& { return c.aero_vehicle; }),
      bool_field("aero", "ray_cast_shadows", "geometry: hide panels behind other parts (ray casting)",
                 [](Config& c) -> bool& { return c.aero_ray_cast_shadows; }),
      bool_field("aero", "back_face_flux", "geometry: panels facing away from the flow receive their thermal flux",
                 [](Config& c) -> bool& { return c.aero_back_face_flux; }),
      choice_field("aero", "moment_curve", "", [](Config& c) -> std::string& { return c.aero_moment_curve; },
                   moment_curve_choices().list(),
                   "the nonlinear pitch model's C_m(alpha) without a geometry: linear (C_ma alpha at every angle) or "
                   "plate (C_ma sin alpha max(cos alpha, 0): a flat plate behind the centre of mass in free-molecular "
                   "flow); with aero.model = geometry the vehicle's own curve"),
      int_field("aero", "orbit_samples",
                "geometry: points equally spaced in time from perigee to apogee where the coefficients are "
                "reported, 2..10000", [](Config& c) -> int& { return c.aero_orbit_samples; }, 2, 10000),
      choice_field("model", "source", "coefficient source", [](Config& c) -> std::string& { return c.source; }, source_choices().list()),
      int_field("model", "fit_samples", "samples per orbit for the fit source, 4..1000000", [](Config& c) -> int& { return c.fit_samples; }, 4, 1000000),
      choice_field("model", "fit_sampling", "fit sampling", [](Config& c) -> std::string& { return c.fit_sampling; }, sampling_choices().list()),
      choice_field("model", "forcing", "forcing", [](Config& c) -> std::string& { return c.forcing; }, forcing_choices().list()),
      bool_field("model", "rate_coupling", "add the M_q (phi_rel' - omega_E cos i) forcing term (M_q phi_v' in still air)", [](Config& c) -> bool& { return c.rate_coupling; }),
      bool_field("model", "gravity_gradient", "include the gravity-gradient torque (false: the paper's aerodynamics-only model)",
                 [](Config& c) -> bool& { return c.model.options.gravity_gradient; }),
      real_field("pitch", "alpha0_deg", "initial angle of attack at apogee [deg]", [](Config& c) -> double& { return c.alpha0_deg; }),
      real_field("pitch", "alpha_rate0_deg_s", "initial rate [deg/s]", [](Config& c) -> double& { return c.alpha_rate0_deg_s; }),
      real_field("pitch", "orbits", "orbits to integrate, > 0", [](Config& c) -> double& { return c.orbits; }, positive),
      int_field("pitch", "points_per_orbit", "output points per orbit, 4..100000", [](Config& c) -> int& { return c.points_per_orbit; }, 4, 100000),
      real_field("pitch", "full_cone_deg", "pointing requirement, full cone [deg], > 0", [](Config& c) -> double& { return c.full_cone_deg; }, positive),
      choice_field("pitch", "method", "CVODE method", [](Config& c) -> std::string& { return c.method; }, method_choices().list()),
      real_field("pitch", "rtol", "CVODE relative tolerance, > 0", [](Config& c) -> double& { return c.rtol; }, positive),
      real_field("pitch", "atol", "CVODE absolute tolerance [rad], > 0", [](Config& c) -> double& { return c.atol; }, positive),
      choice_field("sweep", "path", "chart path", [](Config& c) -> std::string& { return c.path; }, sweep_path_choices().list()),
      real_field("sweep", "theta", "fast path: max phase advance per step [rad], > 0", [](Config& c) -> double& { return c.fast.theta; }, positive),
      int_field("sweep", "min_steps", "fast path: minimum steps per orbit, 4..10000000", [](Config& c) -> int& { return c.fast.min_steps; }, 4, 10000000),
      bool_field("sweep", "error_estimate", "fast path: the 2h pass, an error estimate and phi extrapolated from both grids (1.5x the work)", [](Config& c) -> bool& { return c.fast.error_estimate; }),
      real_field("sweep", "cvode_rtol", "cvode path: relative tolerance, > 0", [](Config& c) -> double& { return c.cvode_rtol; }, positive),
      real_field("sweep", "cvode_atol", "cvode path: absolute tolerance, > 0", [](Config& c) -> double& { return c.cvode_atol; }, positive),
      real_field("sweep", "boundary_tolerance", "| |phi| - 1 | below this is class boundary, >= 0", [](Config& c) -> double& { return c.boundary_tolerance; }, non_negative),
      real_field("sweep", "max_memory_mb", "refuse charts needing more memory [MiB], > 0", [](Config& c) -> double& { return c.max_memory_mb; }, positive),
      int_field("sweep", "threads", "OpenMP threads, 0 for all", [](Config& c) -> int& { return c.threads; }, 0, 4096),
      bool_field("sweep", "roll_yaw", "the roll-yaw verdict (4 x 4 monodromy, on the chart's path) beside pitch's at every cell; false: the pitch chart alone", [](Config& c) -> bool& { return c.roll_yaw; }),
      choice_field("sweep", "roll_yaw_reference", "the pitch motion roll-yaw is linearised about", [](Config& c) -> std::string& { return c.roll_yaw_reference; }, roll_yaw_reference_choices().list()),
      text_field("output", "csv", "chart as CSV (empty: none)", [](Config& c) -> std::string& { return c.csv; }),
      text_field("output", "npz", "chart as NumPy .npz (empty: none)", [](Config& c) -> std::string& { return c.npz; }),
      choice_field("uq", "method", "sampling", [](Config& c) -> std::string& { return c.uq_method; },
                   sampling_method_choices().list()),
      int_field("uq", "samples", "samples of the inputs, 2..1000000000 (sobol: scramblings x a power of two)",
                [](Config& c) -> int& { return c.uq_samples; }, 2, 1000000000),
      int_field("uq", "scramblings", "independent Sobol scramblings (the interval), or Monte Carlo batches (the index intervals), 2..4096",
                [](Config& c) -> int& { return c.uq_scramblings; }, 2, 4096),
      seed_field(),
      bool_field("uq", "indices", "first-order and total Sobol indices ((inputs + 1) x samples more evaluations)",
                 [](Config& c) -> bool& { return c.uq_indices; }),
      real_field("uq", "confidence", "confidence level of every interval, in (0, 1)",
                 [](Config& c) -> double& { return c.uq_confidence; }, [](double x) { return x > 0 && x < 1; }),
      int_field("uq", "nearest", "samples nearest each stability boundary in the summary, 0..100000",
                [](Config& c) -> int& { return c.uq_nearest; }, 0, 100000),
      text_field("uq", "npz", "every sample and its result as NumPy .npz (empty: none)", [](Config& c) -> std::string& { return c.uq_npz; }),
      text_field("uq", "summary", "the probabilities, intervals, indices and convergence as JSON (empty: none)",
                 [](Config& c) -> std::string& { return c.uq_summary; }),
  };
  // Section by section: the registry's keys first, then the others of that section.
  std::vector<Field> all;
  for (const char* section :
       {"orbit", "atmosphere", "vehicle", "coefficients", "aero", "model", "pitch", "sweep", "output", "uq", "mission"}) {
    for (const auto& p : model_parameters()) {
      if (p.config_key.rfind(std::string(section) + ".", 0) == 0) all.push_back(parameter_field(p));
    }
    for (const auto& f : hand) if (f.section == section) all.push_back(f);
  }
  return all;
}

const std::vector<std::string> kAxisKeys = {"name", "start", "stop", "num", "scale"};

// The parameters a chart axis may sweep: the registry's.
std::string axis_names() {
  std::string names;
  for (const auto& p : model_parameters()) names += (names.empty() ? "" : ", ") + p.name;
  return names;
}

std::string nearest(const std::string& key, const std::vector<std::string>& valid) { return nearest_name(key, valid); }

std::string where(const std::string& source, const toml::node& n) {
  const auto line = n.source().begin.line;
  return line > 0 ? source + ", line " + std::to_string(line) : source;
}

const Field* find_field(const std::string& section, const std::string& key) {
  for (const auto& f : fields()) if (f.section == section && f.key == key) return &f;
  return nullptr;
}

void parse_axes(Config& c, const toml::node& node, const std::string& source) {
  const toml::array* array = node.as_array();
  if (!array) throw InputError(where(source, node) + ": sweep.axes must be an array of tables ([[sweep.axes]])");
  if (array->empty()) throw InputError(where(source, node) + ": sweep.axes is empty (a chart needs at least one axis)");
  c.axes.clear();
  for (const toml::node& item : *array) {
    const toml::table* t = item.as_table();
    const std::string at = where(source, item);
    if (!t) throw InputError(at + ": each sweep.axes entry must be a table with name, start, stop, num, scale");
    AxisConfig a;
    bool has[5] = {false, false, false, false, false};
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      const std::string here = where(source, v);
      const auto it = std::find(kAxisKeys.begin(), kAxisKeys.end(), key);
      if (it == kAxisKeys.end()) {
        throw InputError(here + ": unknown key 'sweep.axes." + key + "'; did you mean 'sweep.axes." + nearest(key, kAxisKeys) + "'?");
      }
      has[it - kAxisKeys.begin()] = true;
      if (key == "name" || key == "scale") {
        if (!v.is_string()) throw InputError(here + ": sweep.axes." + key + " must be a string, got " + type_name(v));
        (key == "name" ? a.name : a.scale) = *v.value<std::string>();
      } else if (key == "num") {
        if (!v.is_integer() || *v.value<int64_t>() < 1 || *v.value<int64_t>() > 100000000) {
          throw InputError(here + ": sweep.axes.num must be an integer from 1 to 1e8");
        }
        a.num = static_cast<int>(*v.value<int64_t>());
      } else {
        if (!(v.is_integer() || v.is_floating_point()) || !std::isfinite(*v.value<double>())) {
          throw InputError(here + ": sweep.axes." + key + " must be a finite number, got " + type_name(v));
        }
        (key == "start" ? a.start : a.stop) = *v.value<double>();
      }
    }
    for (int i = 0; i < 4; ++i) {
      if (!has[i]) throw InputError(at + ": sweep.axes entry lacks '" + kAxisKeys[i] + "'");
    }
    const auto scales = axis_scale_choices().names();
    if (std::find(scales.begin(), scales.end(), a.scale) == scales.end()) {
      throw InputError(at + ": sweep.axes.scale = '" + printable(a.scale) + "' is not one of " + names_text(scales));
    }
    c.axes.push_back(a);
  }
}

const std::vector<std::string> kInputKeys = {"name", "distribution", "low", "high", "mean", "std", "median", "log_std"};

void parse_inputs(Config& c, const toml::node& node, const std::string& source) {
  const toml::array* array = node.as_array();
  if (!array) throw InputError(where(source, node) + ": uq.inputs must be an array of tables ([[uq.inputs]])");
  std::vector<Distribution> inputs;
  for (const toml::node& item : *array) {
    const toml::table* t = item.as_table();
    const std::string at = where(source, item);
    if (!t) throw InputError(at + ": each uq.inputs entry must be a table with name, distribution and its fields");
    Distribution d;
    std::string kind;
    const std::optional<std::string> named = (*t)["name"].value<std::string>();  // for messages on the other keys
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      const std::string here = where(source, v);
      if (std::find(kInputKeys.begin(), kInputKeys.end(), key) == kInputKeys.end()) {
        throw InputError(here + ": unknown key 'uq.inputs." + key + "'; did you mean 'uq.inputs." + nearest(key, kInputKeys) + "'?");
      }
      if (key == "name" || key == "distribution") {
        if (!v.is_string()) throw InputError(here + ": uq.inputs." + key + " must be a string, got " + type_name(v));
        (key == "name" ? d.name : kind) = *v.value<std::string>();
        continue;
      }
      if (!(v.is_integer() || v.is_floating_point())) {
        throw InputError(here + ": uq.inputs." + key + " must be a finite number, got " + type_name(v));
      }
      const double x = *v.value<double>();
      if (!std::isfinite(x)) {
        throw InputError(here + ": uq.inputs." + key + " = " + format_value(x) + " must be a finite number" +
                         (named ? " (input '" + printable(*named) + "')" : std::string()));
      }
      if (key == "low") d.low = x;
      else if (key == "high") d.high = x;
      else if (key == "mean") d.mean = x;
      else if (key == "std") d.std_dev = x;
      else if (key == "median") d.median = x;
      else d.log_std = x;
    }
    if (d.name.empty()) throw InputError(at + ": uq.inputs entry lacks 'name' (" + kSolarFluxName + " or a registry parameter)");
    if (kind.empty()) throw InputError(at + ": uq.inputs entry lacks 'distribution' (" + distribution_choices().list().alternatives() + ")");
    try {
      d.kind = parse_distribution_kind(kind);
    } catch (const InputError& e) {
      throw InputError(at + ": uq.inputs." + e.what());
    }
    check_distribution(d, at + ": uq.inputs");
    for (const auto& e : inputs) {
      if (e.name == d.name) throw InputError(at + ": uq.inputs: '" + d.name + "' has two distributions (give each parameter once)");
    }
    inputs.push_back(d);
  }
  c.uq_inputs = std::move(inputs);
}

// mission.f107_table = [[day, f107], ...]: days strictly increasing (each message names the line).
void parse_f107_table(Config& c, const toml::node& node, const std::string& source) {
  const toml::array* array = node.as_array();
  const std::string at = where(source, node);
  if (!array) throw InputError(at + ": mission.f107_table must be an array of [day, f107] pairs, got " + type_name(node));
  std::vector<double> days, values;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& item = *array->get(i);
    const std::string here = where(source, item) + ": mission.f107_table[" + std::to_string(i) + "]";
    const toml::array* pair = item.as_array();
    if (!pair || pair->size() != 2) throw InputError(here + " must be a pair [day, f107] (day [d], F10.7 [sfu])");
    double v[2];
    for (int k = 0; k < 2; ++k) {
      const toml::node& x = *pair->get(k);
      if (!(x.is_integer() || x.is_floating_point()) || !std::isfinite(*x.value<double>())) {
        throw InputError(here + ": " + (k ? "F10.7" : "day") + " must be a finite number, got " + type_name(x));
      }
      v[k] = *x.value<double>();
    }
    append_f107_row(days, values, v[0], v[1], here);
  }
  if (days.empty()) throw InputError(at + ": mission.f107_table is empty (give [day, f107] pairs, or leave it out)");
  c.mission_f107_days = std::move(days), c.mission_f107_values = std::move(values);
  c.mission_f107_origin = at + ": mission.f107_table";
}

void apply_table(Config& c, const toml::table& root, const std::string& source) {
  std::vector<std::string> sections;
  for (const auto& f : fields()) if (std::find(sections.begin(), sections.end(), f.section) == sections.end()) sections.push_back(f.section);
  for (auto&& [sk, sv] : root) {
    const std::string section(sk.str());
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
      throw InputError(where(source, sv) + ": unknown section '" + section + "'; did you mean '" + nearest(section, sections) + "'?");
    }
    const toml::table* t = sv.as_table();
    if (!t) throw InputError(where(source, sv) + ": '" + section + "' must be a table ([" + section + "])");
    for (auto&& [k, v] : *t) {
      const std::string key(k.str());
      if (section == "sweep" && key == "axes") {
        parse_axes(c, v, source);
        continue;
      }
      if (section == "uq" && key == "inputs") {
        parse_inputs(c, v, source);
        continue;
      }
      if (section == "mission" && key == "f107_table") {
        parse_f107_table(c, v, source);
        c.given["mission.f107_table"] = where(source, v);
        continue;
      }
      const Field* f = find_field(section, key);
      if (!f) {
        std::vector<std::string> keys;
        for (const auto& g : fields()) keys.push_back(g.name());
        if (section == "sweep") keys.push_back("sweep.axes");
        if (section == "uq") keys.push_back("uq.inputs");
        if (section == "mission") keys.push_back("mission.f107_table");
        throw InputError(where(source, v) + ": unknown key '" + section + "." + key + "'; did you mean '" +
                         nearest(section + "." + key, keys) + "'?");
      }
      f->set(c, v, where(source, v));
      c.given[f->name()] = where(source, v);
    }
  }
}

}  // namespace

namespace {

// toml++ 3.3 (Debian 12) reaches __builtin_unreachable in its whitespace tables for some
// non-ASCII code points (found by fuzzing: U+0180 after a value, bytes of invalid UTF-8 in a
// string, a code point after a stray quote): undefined behaviour. So toml++ only ever sees
// ASCII. This pass scans the text as TOML would (comments, basic and literal strings):
// non-ASCII characters in a comment become spaces, in a basic string \uXXXX escapes (the
// same string once parsed); anywhere else, in literal strings included, they are refused,
// as are NUL bytes and invalid UTF-8. Where this scan and toml++ disagree (a stray quote),
// toml++ still sees only ASCII and reports a syntax error.
std::string ascii_for_toml(const std::string& text, const std::string& source) {
  enum { plain, comment, basic, literal, basic3, literal3 } state = plain;
  std::string out;
  out.reserve(text.size());
  std::size_t line = 1, column = 0;
  auto fail = [&](std::size_t i, const std::string& what) {
    static const char* hex = "0123456789abcdef";
    const auto c = static_cast<unsigned char>(text[i]);
    return InputError(source + ", line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what +
                      " (byte 0x" + hex[c >> 4] + hex[c & 15] + ")");
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++column;
    if (c == '\0') throw fail(i, "a NUL byte");
    if (static_cast<unsigned char>(c) >= 0x80) {
      std::uint32_t code = 0;
      const std::size_t n = detail::utf8_decode(text, i, code);
      if (n == 0) throw fail(i, "invalid UTF-8");
      if (state == comment) {
        out.append(n, ' ');
      } else if (state == basic || state == basic3) {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, code > 0xFFFF ? "\\U%08x" : "\\u%04x", static_cast<unsigned>(code));
        out += buffer;
      } else {
        throw fail(i, state == plain ? "a non-ASCII character outside a string or comment"
                                     : "a non-ASCII character in a literal ('...') string; use a \"...\" string");
      }
      i += n - 1;
      continue;
    }
    out += c;
    if (c == '\n') {
      ++line, column = 0;
      if (state == comment || state == basic || state == literal) state = plain;  // an unclosed string: toml++ says so
      continue;
    }
    switch (state) {
      case plain:
        if (c == '#') state = comment;
        else if (text.compare(i, 3, "\"\"\"") == 0) state = basic3, out += "\"\"", i += 2, column += 2;
        else if (text.compare(i, 3, "'''") == 0) state = literal3, out += "''", i += 2, column += 2;
        else if (c == '"') state = basic;
        else if (c == '\'') state = literal;
        break;
      case comment: break;
      case basic:
      case basic3:
        if (c == '\\' && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80) {
          throw fail(i + 1, "an escape of a non-ASCII character");
        } else if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
          out += text[++i], ++column;  // an escaped character (a quote, a backslash)
        } else if (state == basic && c == '"') {
          state = plain;
        } else if (state == basic3 && text.compare(i, 3, "\"\"\"") == 0) {
          state = plain, out += "\"\"", i += 2, column += 2;
        }
        break;
      case literal:
        if (c == '\'') state = plain;
        break;
      case literal3:
        if (text.compare(i, 3, "'''") == 0) state = plain, out += "''", i += 2, column += 2;
        break;
    }
  }
  return out;
}

}  // namespace

Config parse_config(const std::string& text, const std::string& source) {
  const std::string ascii = ascii_for_toml(text, source);
  toml::table root;
  try {
    root = toml::parse(ascii, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source + ", line " + std::to_string(e.source().begin.line) + ", column " +
                     std::to_string(e.source().begin.column) + ": malformed TOML: " + std::string(e.description()));
  }
  Config c;
  apply_table(c, root, source);
  return c;
}

Config load_config(const std::string& path) {
  // 1 MiB: a configuration is a page of keys.
  Config c = parse_config(detail::read_text_file(path, std::size_t(1) << 20, "configuration"), path);
  const auto names = DensityProfile::embedded_names();
  const std::filesystem::path profile(c.profile), folder = std::filesystem::path(path).parent_path();
  if (std::find(names.begin(), names.end(), c.profile) == names.end() && profile.is_relative() && !folder.empty()) {
    c.profile = (folder / profile).string();
  }
  if (!c.mission_f107_file.empty() && std::filesystem::path(c.mission_f107_file).is_relative() && !folder.empty()) {
    c.mission_f107_file = (folder / c.mission_f107_file).string();
  }
  return c;
}

void apply_override(Config& c, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    throw InputError("override '" + printable(assignment) + "' must look like section.key=value");
  }
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const std::string section = trim(assignment.substr(0, dot)), key = trim(assignment.substr(dot + 1, eq - dot - 1));
  std::string value = trim(assignment.substr(eq + 1));
  const std::string source = "override '" + printable(assignment) + "'";
  // One value only: "x.y=1\n[z]" would parse with a table z beside it (ignored before).
  auto single = [&](const toml::table& parsed) {
    if (parsed.size() != 1 || !parsed.contains("v")) {
      throw InputError(source + ": the value must be one TOML value, with nothing after it");
    }
  };
  (void)ascii_for_toml(section + "." + key, source);  // a key is plain ASCII
  if (value.find('\0') != std::string::npos) {
    throw InputError(source + ": the value contains a NUL byte (a path or name cannot)");
  }
  toml::table t;
  bool parsed = false;
  try {
    t = toml::parse("v = " + ascii_for_toml(value, source));  // TOML as written: 2.5, "a b", [1, 2]
    parsed = true;
  } catch (const InputError&) {
  } catch (const toml::parse_error&) {
  }
  if (parsed) single(t);  // valid TOML with more after the value: refused, not quoted
  if (!parsed) {  // a bare word is a string
    const std::string quoted = "v = " + quote(value, source);
    try {
      t = toml::parse(quoted);
    } catch (const toml::parse_error& e) {  // not even as a string (invalid UTF-8)
      throw InputError(source + ": the value is neither TOML nor a plain word: " + std::string(e.description()));
    }
  }
  toml::table root;
  toml::table inner;
  inner.insert(key, *t["v"].node());
  root.insert(section, inner);
  apply_table(c, root, source);
}

std::string to_toml(const Config& c) {
  std::ostringstream out;
  std::string section;
  const std::vector<std::string> supplied = geometry_keys();
  for (const auto& f : fields()) {
    if (f.section != section) {
      section = f.section;
      out << (out.tellp() > 0 ? "\n" : "") << "[" << section << "]\n";
    }
    // With the geometry these keys come from the vehicle file: written as comments, so that
    // the text parses back to the same configuration (given, they would be refused).
    if (uses_geometry(c) && !c.given.count(f.name()) &&
        std::find(supplied.begin(), supplied.end(), f.name()) != supplied.end()) {
      out << "# " << f.key << ": from aero.vehicle (aero.model = \"geometry\")\n";
      continue;
    }
    out << f.key << " = " << f.get(c) << "  # " << f.help << "\n";
  }
  if (!c.mission_f107_days.empty() && c.mission_f107_file.empty()) {
    out << "f107_table = [";  // [mission] is the last section of the keys above
    for (std::size_t i = 0; i < c.mission_f107_days.size(); ++i) {
      out << (i ? ", " : "") << "[" << literal(c.mission_f107_days[i]) << ", " << literal(c.mission_f107_values[i]) << "]";
    }
    out << "]  # [day [d], F10.7 [sfu]] pairs\n";
  }
  for (const auto& a : c.axes) {
    out << "\n[[sweep.axes]]  # name: " << axis_names() << "\n"
        << "name = " << quote(a.name) << "\nstart = " << literal(a.start) << "\nstop = " << literal(a.stop)
        << "\nnum = " << a.num << "\nscale = " << quote(a.scale) << "  # " << axis_scale_choices().list().alternatives() << "\n";
  }
  for (const auto& d : c.uq_inputs) {
    out << "\n[[uq.inputs]]  # name: a registry parameter or " << kSolarFluxName
        << "; distribution: " << distribution_choices().list().alternatives() << "\n"
        << "name = " << quote(d.name) << "\ndistribution = " << quote(to_string(d.kind)) << "\n";
    for (const auto& kv : distribution_fields(d)) {
      if (!std::isnan(kv.second)) out << kv.first << " = " << literal(kv.second) << "\n";
    }
  }
  return out.str();
}

std::string default_config_toml() {
  return "# dipte configuration: the DiPTE defaults (docs/model.md). Units in key names or comments.\n" +
         to_toml(Config{});
}

std::vector<std::pair<std::string, std::string>> config_choices() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : fields()) {
    if (!f.choice.empty()) out.emplace_back(f.name(), f.choice);
  }
  out.emplace_back("sweep.axes.scale", axis_scale_choices().list().key);
  out.emplace_back("uq.inputs.distribution", distribution_choices().list().key);
  return out;
}

std::vector<std::pair<std::string, std::string>> config_keys() {
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& f : fields()) keys.emplace_back(f.name(), f.help);
  keys.emplace_back("sweep.axes", "array of tables: name (" + axis_names() + "), start, stop, num, scale (" +
                                      axis_scale_choices().list().alternatives() + ")");
  keys.emplace_back("mission.f107_table", "array of [day [d from deployment], F10.7 [sfu]] pairs, days strictly "
                                          "increasing, the first <= 0 (the mission ends at the last day)");
  keys.emplace_back("uq.inputs", "array of tables: name (" + axis_names() + ", " + kSolarFluxName +
                                     " [sfu]), distribution (uniform: low, high; normal: mean, std; lognormal: median, "
                                     "log_std; truncated_normal: mean, std, low, high), in the parameter's unit");
  return keys;
}

DensityProfile config_profile(const Config& c) {
  const Interpolation interpolation = parse_interpolation(c.interpolation);
  const auto names = DensityProfile::embedded_names();
  if (std::find(names.begin(), names.end(), c.profile) != names.end()) return DensityProfile::embedded(c.profile, interpolation);
  try {
    return DensityProfile::from_file(c.profile, interpolation);
  } catch (const InputError& e) {
    std::string embedded;
    for (const auto& n : names) embedded += (embedded.empty() ? "" : ", ") + n;
    throw InputError("atmosphere.profile = '" + printable(c.profile) + "' is not an embedded profile (" + embedded +
                     ") and not a readable profile file: " + e.what());
  }
}

std::vector<std::string> geometry_keys() {
  std::vector<std::string> keys;
  for (const auto& p : model_parameters()) {
    if (p.config_key.rfind("vehicle.", 0) == 0 || p.config_key.rfind("coefficients.", 0) == 0) keys.push_back(p.config_key);
  }
  keys.push_back("aero.moment_curve");  // the nonlinear model's curve: the vehicle's own
  return keys;
}

aero::GeometryVehicle config_vehicle(const Config& c) {
  const std::string shown = "aero.vehicle = '" + printable(c.aero_vehicle) + "'";
  if (c.aero_vehicle.empty()) {
    throw InputError("aero.model = 'geometry' needs aero.vehicle, a vehicle file (TOML: boxes, plates, rear panels "
                     "and their masses; e.g. data/vehicle_3u_rear_panels.toml, docs/aero.md)");
  }
  try {
    return aero::load_vehicle(c.aero_vehicle);
  } catch (const InputError& e) {
    throw InputError(shown + ": " + e.what());
  }
}

namespace {

// aero.model and the keys it decides between, before anything is computed.
void check_aero(const Config& c) {
  if (!uses_geometry(c)) {
    if (!c.aero_vehicle.empty()) {
      throw InputError("aero.vehicle = '" + printable(c.aero_vehicle) + "' is set but aero.model = '" +
                       printable(c.aero_model) + "' does not use it; set aero.model = 'geometry' to take the "
                       "coefficients from that vehicle, or remove aero.vehicle");
    }
    // The geometry's options, like aero.vehicle, do nothing without it: one set to anything but
    // its default is refused rather than ignored (a default value, as `dipte config` writes
    // them, changes nothing either way).
    const Config defaults;
    const std::pair<const char*, bool> unused[] = {
        {"aero.ray_cast_shadows", c.aero_ray_cast_shadows != defaults.aero_ray_cast_shadows},
        {"aero.back_face_flux", c.aero_back_face_flux != defaults.aero_back_face_flux},
        {"aero.orbit_samples", c.aero_orbit_samples != defaults.aero_orbit_samples}};
    for (const auto& [key, changed] : unused) {
      const auto it = c.given.find(key);
      if (!changed || it == c.given.end()) continue;
      const Field* f = nullptr;
      for (const auto& g : fields()) if (g.name() == key) f = &g;
      throw InputError(it->second + ": " + key + " = " + f->get(c) + " is set but aero.model = '" +
                       printable(c.aero_model) + "' does not use it (it applies to aero.model = 'geometry' only); "
                       "remove it, or set aero.model = 'geometry' and aero.vehicle");
    }
    return;
  }
  for (const auto& key : geometry_keys()) {
    const auto it = c.given.find(key);
    if (it == c.given.end()) continue;
    throw InputError(key + " is given (" + it->second + "), but aero.model = 'geometry' takes it from the vehicle "
                     "file aero.vehicle = '" + printable(c.aero_vehicle) + "'; remove the key (with the geometry, "
                     "given inertias go in the vehicle file's [mass] section), or set aero.model = 'coefficients'");
  }
  (void)config_vehicle(c);
}

}  // namespace

void check_config(const Config& c) {
  check_aero(c);
  if (c.model.apogee_km < c.model.perigee_km) {
    throw InputError("orbit.apogee_km = " + format_value(c.model.apogee_km) + " is below orbit.perigee_km = " +
                     format_value(c.model.perigee_km) + " (apogee altitude must be >= perigee altitude)");
  }
  try {
    validate(c.model.vehicle);
    // Inputs each in range whose product overflows a weight (J = 1e-300 kg m^2), named here
    // before any computation; a geometry's vehicle is checked once it is coupled.
    if (!uses_geometry(c)) (void)system_weights(c.model.vehicle, c.model.coefficients, c.model.options);
  } catch (const InputError& e) {
    throw InputError(std::string("[vehicle]: ") + e.what());
  }
  const DensityProfile profile = config_profile(c);
  if (!c.uq_inputs.empty()) {
    (void)uq_options(c);
    // With aero.model = "geometry" the inertias and coefficients are the vehicle's, known
    // after the coupling: probability_of_stability checks the support on that model.
    if (!uses_geometry(c)) check_support(c.model, c.uq_inputs, {}, "uq.inputs");
  }
  for (const auto& d : c.uq_inputs) {
    const auto names = DensityProfile::embedded_names();
    if (d.name == kSolarFluxName && std::find(names.begin(), names.end(), c.profile) == names.end()) {
      throw InputError("uq.inputs: " + std::string(kSolarFluxName) + " replaces the density profile by the embedded "
                       "low/mean/high interpolation, but atmosphere.profile = '" + printable(c.profile) +
                       "' is a file; use an embedded profile or leave f107 out");
    }
  }
  const double low = profile.min_altitude() / 1e3, high = profile.max_altitude() / 1e3;
  for (const auto& [key, value] : {std::pair<const char*, double>{"orbit.perigee_km", c.model.perigee_km},
                                   std::pair<const char*, double>{"orbit.apogee_km", c.model.apogee_km}}) {
    if (value < low || value > high) {
      throw InputError(std::string(key) + " = " + format_value(value) + " lies outside the density profile '" +
                       printable(c.profile) + "' (altitudes " + format_value(low) + " to " + format_value(high) + " km)");
    }
  }
}

UqOptions uq_options(const Config& c) {
  UqOptions o{parse_sampling_method(c.uq_method), c.uq_samples, c.uq_scramblings, static_cast<std::uint64_t>(c.uq_seed),
              c.uq_indices, c.uq_confidence, c.uq_nearest};
  check_uq_options(o, "[uq]");
  return o;
}

IntegratorOptions integrator_options(const Config& c) {
  IntegratorOptions o{parse_method(c.method), c.rtol, c.atol, IntegratorOptions{}.max_steps};
  validate(o);
  return o;
}

ModelSpec model_from_config(const Config& c) {
  check_config(c);
  ModelSpec m;
  static_cast<ModelParameters&>(m) = c.model;
  m.options.forcing = parse_forcing(c.forcing);
  m.options.rate_coupling = c.rate_coupling;
  m.co_rotating = c.co_rotating;
  m.profile = config_profile(c);
  m.source = c.source;
  m.fit.samples = c.fit_samples;
  m.fit.sampling = parse_sampling(c.fit_sampling);
  if (uses_geometry(c)) {
    aero::CouplingOptions options;
    options.ray_cast_shadows = c.aero_ray_cast_shadows;
    options.back_face_flux = c.aero_back_face_flux;
    options.orbit_samples = c.aero_orbit_samples;
    options.threads = c.threads;
    options.co_rotating = c.co_rotating;
    const aero::GeometryVehicle vehicle = config_vehicle(c);
    try {
      m.geometry = std::make_shared<const aero::GeometryCoupling>(aero::couple_geometry(vehicle, spec_orbit(m), m.profile, options));
    } catch (const InputError& e) {
      throw InputError("aero.vehicle = '" + printable(c.aero_vehicle) + "': " + e.what());
    }
    m.vehicle = m.geometry->vehicle;
    m.coefficients = m.geometry->coefficients;
    (void)model_weights(m.vehicle, m.coefficients, m.options);
  }
  return m;
}

SweepOptions sweep_options(const Config& c) {
  SweepOptions o;
  o.path = parse_sweep_path(c.path);
  o.fast = c.fast;
  o.cvode.rtol = c.cvode_rtol;
  o.cvode.atol = c.cvode_atol;
  o.boundary_tolerance = c.boundary_tolerance;
  // A limit beyond what size_t can count is no limit: the largest count stands for it.
  const double bytes = c.max_memory_mb * 1024.0 * 1024.0;
  o.max_memory_bytes = bytes >= 1.8e19 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(bytes);
  o.threads = c.threads;
  return o;
}

DipteChartSpec chart_spec(const Config& c) { return chart_spec(c, model_from_config(c)); }

DipteChartSpec chart_spec(const Config& c, const ModelSpec& model) {
  DipteChartSpec s;
  s.model = model;
  s.options = sweep_options(c);
  s.roll_yaw = c.roll_yaw;
  s.roll_yaw_reference = c.roll_yaw_reference;
  // The chart's size before its axes exist (two axes of 1e8 values are 1.6 GB themselves).
  long double cells = 1;
  for (const auto& a : c.axes) cells *= a.num;
  const long double bytes = cells * static_cast<long double>(chart_bytes(1));
  if (bytes > static_cast<long double>(s.options.max_memory_bytes)) {
    throw InputError("sweep.axes: " + format_value(static_cast<double>(cells)) + " cells need " +
                     format_value(static_cast<double>(bytes / (1 << 20))) + " MiB, above sweep.max_memory_mb = " +
                     format_value(c.max_memory_mb) + " MiB");
  }
  s.axes.clear();
  for (std::size_t i = 0; i < c.axes.size(); ++i) {
    const auto& a = c.axes[i];
    const auto& geometric = geometry_parameter_names();
    const bool is_geometric = std::find(geometric.begin(), geometric.end(), a.name) != geometric.end();
    if (is_geometric && !model.geometry) {
      throw InputError("sweep.axes[" + std::to_string(i) + "]: '" + a.name +
                       "' is a geometric parameter, which needs aero.model = 'geometry' (a vehicle file)");
    }
    try {
      if (!is_geometric) model_parameter(a.name);  // a name the chart knows, before any cell (as dipte config --check says)
    } catch (const InputError& e) {
      throw InputError("sweep.axes[" + std::to_string(i) + "]: " + e.what());
    }
    s.axes.push_back(axis_scale_choices().parse(a.scale) == AxisScale::log ? log_axis(a.name, a.start, a.stop, a.num) : linear_axis(a.name, a.start, a.stop, a.num));
    if (!is_geometric) {
      // Every value in the parameter's range, named by its axis and its place on it, before
      // any cell (and by dipte config --check): the chart's own check names only the value.
      const Parameter& p = model_parameter(a.name);
      const std::vector<double>& values = s.axes.back().values;
      for (std::size_t j = 0; j < values.size(); ++j) {
        p.check(values[j], "sweep.axes[" + std::to_string(i) + "] ('" + a.name + "' from " + format_value(a.start) +
                               " to " + format_value(a.stop) + ", " + a.scale + "), value " + std::to_string(j) +
                               " of " + std::to_string(values.size()));
      }
    }
  }
  return s;
}

}  // namespace dipte
