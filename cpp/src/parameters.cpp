#include "dipte/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dipte/errors.hpp"

namespace dipte {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Parameter positive(std::string name, std::string symbol, std::string unit, std::string description,
                   std::string key, std::function<double(const ModelParameters&)> get,
                   std::function<void(ModelParameters&, double)> set) {
  return {std::move(name), std::move(symbol), std::move(unit), std::move(description), std::move(key), 0, kInf,
          true, true, false, std::move(get), std::move(set)};
}

Parameter any(std::string name, std::string symbol, std::string description, std::string key,
              std::function<double(const ModelParameters&)> get, std::function<void(ModelParameters&, double)> set) {
  return {std::move(name), std::move(symbol), "-", std::move(description), std::move(key), -kInf, kInf,
          true, true, false, std::move(get), std::move(set)};
}

std::vector<Parameter> make_registry() {
  std::vector<Parameter> p;
  p.push_back(any("cma", "C_ma", "pitch stiffness derivative; k = (2 A s C_ma / l) rho v^2 (< 0: statically stable)",
                  "coefficients.cma", [](const ModelParameters& m) { return m.coefficients.cma; },
                  [](ModelParameters& m, double x) { m.coefficients.cma = x; }));
  p.push_back(any("damping_sum", "w", "damping sum C_mq + C_madot; d = A s w rho v (setting it moves C_mq, C_madot kept)",
                  "", [](const ModelParameters& m) { return m.coefficients.damping_sum(); },
                  [](ModelParameters& m, double x) { m.coefficients.cmq = x - m.coefficients.cmadot; }));
  p.push_back(any("cmq", "C_mq", "pitch damping from the pitch rate; enters d through w and the rate-coupling forcing",
                  "coefficients.cmq", [](const ModelParameters& m) { return m.coefficients.cmq; },
                  [](ModelParameters& m, double x) { m.coefficients.cmq = x; }));
  p.push_back(any("cmadot", "C_madot", "pitch damping from the angle-of-attack rate; enters d through w",
                  "coefficients.cmadot", [](const ModelParameters& m) { return m.coefficients.cmadot; },
                  [](ModelParameters& m, double x) { m.coefficients.cmadot = x; }));
  // The lateral derivatives (docs/model.md, "Roll and yaw"): only the roll-yaw model reads them.
  struct Lateral {
    const char *name, *symbol, *text;
    double AeroCoefficients::*field;
  };
  const Lateral lateral[] = {
      {"clbeta", "C_lbeta", "roll moment from sideslip beta [1/rad]; L = Q S l (C_lbeta beta + C_lp p^ + C_lr r^)",
       &AeroCoefficients::clbeta},
      {"cnbeta", "C_nbeta", "yaw moment from sideslip beta [1/rad] (positive restores yaw); N = Q S l (C_nbeta beta + ...)",
       &AeroCoefficients::cnbeta},
      {"clp", "C_lp", "roll moment from the roll rate p^ = omega_x l / (2 V) (< 0 damps roll)", &AeroCoefficients::clp},
      {"clr", "C_lr", "roll moment from the yaw rate r^ = omega_z l / (2 V)", &AeroCoefficients::clr},
      {"cnp", "C_np", "yaw moment from the roll rate p^ = omega_x l / (2 V)", &AeroCoefficients::cnp},
      {"cnr", "C_nr", "yaw moment from the yaw rate r^ = omega_z l / (2 V) (< 0 damps yaw)", &AeroCoefficients::cnr},
  };
  for (const Lateral& d : lateral) {
    const auto field = d.field;
    p.push_back(any(d.name, d.symbol, std::string(d.text) + "; enters the roll-yaw model only, not pitch",
                    std::string("coefficients.") + d.name,
                    [field](const ModelParameters& m) { return m.coefficients.*field; },
                    [field](ModelParameters& m, double x) { m.coefficients.*field = x; }));
  }
  p.push_back(positive(
      "inertia", "J", "kg m^2",
      "pitch moment of inertia I_yy; A = S l^2 / (4 J). In the configuration J alone; on an axis or in a margin "
      "I_xx and I_zz scale with it (the body's shape kept, sigma fixed)",
      "vehicle.inertia_kg_m2", [](const ModelParameters& m) { return m.vehicle.inertia; },
      [](ModelParameters& m, double x) {
        const double r = x / m.vehicle.inertia;
        m.vehicle.inertia = x, m.vehicle.inertia_xx *= r, m.vehicle.inertia_zz *= r;
      }));
  // The configuration sets J, I_xx and I_zz each on its own.
  p.back().assign = [](ModelParameters& m, double x) { m.vehicle.inertia = x; };
  p.push_back(positive("inertia_xx", "I_xx", "kg m^2", "moment of inertia about the flow axis x; sigma = (I_zz - I_xx) / J",
                       "vehicle.inertia_xx_kg_m2", [](const ModelParameters& m) { return m.vehicle.inertia_xx; },
                       [](ModelParameters& m, double x) { m.vehicle.inertia_xx = x; }));
  p.push_back(positive("inertia_zz", "I_zz", "kg m^2", "moment of inertia about z; sigma = (I_zz - I_xx) / J",
                       "vehicle.inertia_zz_kg_m2", [](const ModelParameters& m) { return m.vehicle.inertia_zz; },
                       [](ModelParameters& m, double x) { m.vehicle.inertia_zz = x; }));
  p.push_back({"sigma", "sigma", "-",
               "gravity-gradient inertia ratio (I_zz - I_xx) / J; k_g = 3 sigma (mu / r^3) cos 2 gamma. Setting it moves "
               "I_xx and I_zz apart about their mean (J and I_xx + I_zz kept)",
               "", -1, 1, false, false, false, [](const ModelParameters& m) { return m.vehicle.sigma(); },
               [](ModelParameters& m, double x) {
                 const double mean = 0.5 * (m.vehicle.inertia_xx + m.vehicle.inertia_zz);
                 m.vehicle.inertia_zz = mean + 0.5 * x * m.vehicle.inertia;
                 m.vehicle.inertia_xx = mean - 0.5 * x * m.vehicle.inertia;
               }});
  p.push_back(positive("density_scale", "s", "-", "density scale factor: rho -> s rho in every coefficient",
                       "atmosphere.density_scale", [](const ModelParameters& m) { return m.options.density_scale; },
                       [](ModelParameters& m, double x) { m.options.density_scale = x; }));
  p.push_back(positive("reference_area", "S_ref", "m^2", "aerodynamic reference area; A = S l^2 / (4 J)",
                       "vehicle.reference_area_m2", [](const ModelParameters& m) { return m.vehicle.reference_area; },
                       [](ModelParameters& m, double x) { m.vehicle.reference_area = x; }));
  p.push_back(positive("reference_length", "l_ref", "m", "aerodynamic reference length; A = S l^2 / (4 J)",
                       "vehicle.reference_length_m", [](const ModelParameters& m) { return m.vehicle.reference_length; },
                       [](ModelParameters& m, double x) { m.vehicle.reference_length = x; }));
  p.push_back({"perigee_km", "h_p", "km", "perigee altitude (re-tabulates the orbit)", "orbit.perigee_km", 0, kInf,
               false, true, true, [](const ModelParameters& m) { return m.perigee_km; },
               [](ModelParameters& m, double x) { m.perigee_km = x; }});
  p.push_back({"apogee_km", "h_a", "km", "apogee altitude, >= perigee (re-tabulates the orbit)", "orbit.apogee_km", 0,
               kInf, false, true, true, [](const ModelParameters& m) { return m.apogee_km; },
               [](ModelParameters& m, double x) { m.apogee_km = x; }});
  p.push_back({"inclination_deg", "i", "deg",
               "orbit inclination; the co-rotating air turns at omega_E cos i in the orbit plane and crosses it at "
               "omega_E r sin i cos u (re-tabulates the orbit; nothing changes with the atmosphere at rest)",
               "orbit.inclination_deg", 0, 180, false, false, true,
               [](const ModelParameters& m) { return m.inclination_deg; },
               [](ModelParameters& m, double x) { m.inclination_deg = x; }});
  p.push_back({"argument_of_perigee_deg", "omega_p", "deg",
               "argument of perigee; u = omega_p + nu places the co-rotating air's crossflow (re-tabulates the "
               "orbit; nothing changes with the atmosphere at rest)",
               "orbit.argument_of_perigee_deg", 0, 360, false, true, true,
               [](const ModelParameters& m) { return m.argument_of_perigee_deg; },
               [](ModelParameters& m, double x) { m.argument_of_perigee_deg = x; }});
  for (auto& q : p) {
    if (!q.assign) q.assign = q.set;
  }
  // The default margin searches, one set for `dipte floquet --margins` and the report: sigma
  // within its range [-1, 1], the apogee above the perigee and inside the profile, the
  // inertia's a fraction of J.
  const std::pair<const char*, double> spans[] = {{"cma", 1.0}, {"damping_sum", 50.0}, {"sigma", 0.5}, {"apogee_km", 300.0}};
  for (auto& q : p) {
    for (const auto& [name, span] : spans) {
      if (q.name == name) q.margin_span = span;
    }
    if (q.name == "inertia") q.margin_span = 0.3, q.margin_span_relative = true;
  }
  return p;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_name(const std::string& word, const std::vector<std::string>& valid) {
  std::string best;
  long score = std::numeric_limits<long>::max();
  for (const auto& v : valid) {
    std::size_t prefix = 0;
    while (prefix < word.size() && prefix < v.size() && word[prefix] == v[prefix]) ++prefix;
    const long s = static_cast<long>(edit_distance(word, v)) - (prefix >= 3 ? 2 : 0);
    if (s < score) score = s, best = v;
  }
  return best;
}

std::string Parameter::range_text() const {
  const bool lo = std::isfinite(low), hi = std::isfinite(high);
  if (!lo && !hi) return "any finite value";
  if (lo && !hi) return std::string(low_open ? "> " : ">= ") + format_value(low);
  if (!lo) return std::string(high_open ? "< " : "<= ") + format_value(high);
  return std::string("in ") + (low_open ? "(" : "[") + format_value(low) + ", " + format_value(high) +
         (high_open ? ")" : "]");
}

std::string Parameter::label() const { return symbol + " [" + unit + "]"; }

void Parameter::check(double x, const std::string& where, const std::string& shown) const {
  const bool ok = std::isfinite(x) && (low_open ? x > low : x >= low) && (high_open ? x < high : x <= high);
  if (!ok) {
    throw InputError(where + ": " + (shown.empty() ? name : shown) + " = " + format_value(x) + " is out of range (" + symbol + " [" + unit +
                     "], " + range_text() + ")");
  }
}

const std::vector<Parameter>& model_parameters() {
  static const std::vector<Parameter> registry = make_registry();
  return registry;
}

const Parameter& model_parameter(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& p : model_parameters()) {
    if (p.name == name) return p;
    names.push_back(p.name);
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown model parameter '" + name + "'; did you mean '" + nearest_name(name, names) +
                   "'? (valid: " + list + ")");
}

double default_margin_span(const std::string& name, const ModelParameters& m) {
  const Parameter& p = model_parameter(name);
  if (std::isnan(p.margin_span)) {
    std::string with;
    for (const auto& q : model_parameters()) {
      if (!std::isnan(q.margin_span)) with += (with.empty() ? "" : ", ") + q.name;
    }
    throw InputError("no default margin span for parameter '" + name + "'; give one (defaults exist for " + with + ")");
  }
  return p.margin_span_relative ? p.margin_span * p.get(m) : p.margin_span;
}

std::string parameter_unit(const std::string& name) {
  for (const auto& p : model_parameters()) {
    if (p.name == name) return p.unit;
  }
  return "-";
}

std::string parameters_markdown() {
  const ModelParameters defaults;
  std::string out =
      "| name | symbol | unit | default | valid range | configuration key | re-tabulates | how it enters the model |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& p : model_parameters()) {
    out += "| `" + p.name + "` | " + p.symbol + " | " + p.unit + " | " + format_value(p.get(defaults)) + " | " +
           p.range_text() + " | " + (p.config_key.empty() ? "(derived)" : "`" + p.config_key + "`") + " | " +
           (p.retabulates ? "yes" : "no") + " | " + p.description + " |\n";
  }
  return out;
}

}  // namespace dipte
