#include "dipte/family.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

#include "dipte/aero/coupling.hpp"
#include "dipte/errors.hpp"
#include "dipte/parameters.hpp"

namespace dipte {

int SystemFamily::index(const std::string& name) const {
  const std::vector<std::string> names = parameter_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  std::string list, suggestion = nearest_name(name, names);
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  for (const auto& p : model_parameters()) {  // a symbol ("J", "C_ma") names its parameter
    if (p.symbol == name && std::find(names.begin(), names.end(), p.name) != names.end()) suggestion = p.name;
  }
  throw InputError(kind() + " model: unknown parameter '" + name + "'; did you mean '" + suggestion +
                   "'? (valid: " + list + ")");
}

std::vector<double> SystemFamily::unset() const {
  return std::vector<double>(parameter_names().size(), std::numeric_limits<double>::quiet_NaN());
}

AffineSystem SystemFamily::system(const std::vector<double>& values) const {
  return AffineSystem(basis(values), weights(values));
}

// --- DiPTE -------------------------------------------------------------------------------

namespace {

std::vector<double> registry_values(const ModelParameters& m) {
  std::vector<double> v;
  for (const auto& p : model_parameters()) v.push_back(p.get(m));
  return v;
}

}  // namespace

DipteFamily::DipteFamily(ModelSpec spec) : spec_(std::move(spec)), base_(registry_values(spec_)) {
  (void)model_weights(spec_.vehicle, spec_.coefficients, spec_.options);  // validates the base point
}

DipteFamily::DipteFamily(const PitchModel& model) : fixed_(model.basis_ptr()) {
  spec_.apogee_km = model.source().orbit().apogee_altitude() / 1e3;
  spec_.perigee_km = model.source().orbit().perigee_altitude() / 1e3;
  spec_.inclination_deg = model.source().orbit().inclination_deg();
  spec_.argument_of_perigee_deg = model.source().orbit().argument_of_perigee_deg();
  spec_.co_rotating = model.source().co_rotating();
  spec_.source = model.source().name();
  spec_.vehicle = model.vehicle();
  spec_.coefficients = model.coefficients();
  spec_.options = model.options();
  base_ = registry_values(spec_);
}

std::vector<std::string> DipteFamily::parameter_names() const {
  std::vector<std::string> names;
  for (const auto& p : model_parameters()) names.push_back(p.name);
  return names;
}

std::vector<double> DipteFamily::base_values() const { return base_; }

void DipteFamily::check(int i, double value, const std::string& where) const {
  const Parameter& p = model_parameters().at(i);
  p.check(value, where);
  if (fixed_ && p.retabulates) {
    throw InputError(where + ": " + p.name + " changes the orbit, which a family built from one model's "
                     "coefficient source cannot; build it from a ModelSpec");
  }
}

bool DipteFamily::retabulates(int i) const { return model_parameters().at(i).retabulates; }

ModelParameters DipteFamily::parameters_at(const std::vector<double>& values) const {
  ModelParameters s = spec_;
  const auto& registry = model_parameters();
  for (std::size_t i = 0; i < registry.size(); ++i) {
    if (!std::isnan(values[i])) registry[i].set(s, values[i]);
  }
  return s;
}

std::shared_ptr<const BasisFunctions> DipteFamily::basis(const std::vector<double>& values) const {
  if (fixed_) return fixed_;
  ModelSpec s = spec_;
  static_cast<ModelParameters&>(s) = parameters_at(values);
  if (s.apogee_km < s.perigee_km) {
    throw InputError("apogee_km = " + format_value(s.apogee_km) + " is below perigee_km = " +
                     format_value(s.perigee_km) + " (apogee altitude must be >= perigee altitude)");
  }
  return std::make_shared<OrbitBasis>(make_source(s));
}

Weights DipteFamily::weights(const std::vector<double>& values) const {
  const ModelParameters s = parameters_at(values);
  ModelOptions homogeneous = s.options;
  homogeneous.forcing = Forcing::none;
  return system_weights(s.vehicle, s.coefficients, homogeneous);
}

std::vector<ChartInput> DipteFamily::inputs() const {
  std::vector<ChartInput> in = {{"kind", "dipte"}};
  for (const auto& p : model_parameters()) in.push_back(ChartInput::number(p.name, p.get(spec_)));
  in.emplace_back("profile", fixed_ ? std::string("(the model's source)") : spec_.profile.source());
  if (!fixed_) in.emplace_back("interpolation", to_string(spec_.profile.interpolation()));
  in.emplace_back("source", spec_.source);
  if (spec_.source == "fit") {
    in.push_back(ChartInput::integer("fit_samples", spec_.fit.samples));
    in.emplace_back("fit_sampling", to_string(spec_.fit.sampling));
  }
  in.push_back(ChartInput::boolean("gravity_gradient", spec_.options.gravity_gradient));
  in.push_back(ChartInput::boolean("co_rotating", spec_.co_rotating));
  if (spec_.geometry) {  // where the design point's coefficients and inertias came from
    in.emplace_back("aero_model", "geometry");
    in.emplace_back("aero_vehicle", spec_.geometry->source);
    in.push_back(ChartInput::number("aero_perigee_speed_ratio", spec_.geometry->speed_ratio));
  }
  return in;
}

// --- DiPTE with geometric parameters -----------------------------------------------------

const std::vector<std::string>& geometry_parameter_names() {
  static const std::vector<std::string> names = {"com_offset_x_m", "hinge_angle_deg", "energy_accommodation"};
  return names;
}

// The geometry's values per distinct geometric triple (a chart repeats each along its other axes).
struct GeometryFamily::Cache {
  std::mutex mutex;
  std::map<std::array<double, 3>, aero::GeometryPoint> points;
};

GeometryFamily::GeometryFamily(ModelSpec spec)
    : dipte_(std::move(spec)), first_(static_cast<int>(model_parameters().size())), cache_(std::make_unique<Cache>()) {
  if (!dipte_.spec().geometry) {
    throw InputError("geometric parameters (" + geometry_parameter_names()[0] + ", " + geometry_parameter_names()[1] +
                     ", " + geometry_parameter_names()[2] + ") need aero.model = 'geometry'");
  }
}

GeometryFamily::~GeometryFamily() = default;

std::vector<std::string> GeometryFamily::parameter_names() const {
  std::vector<std::string> names = dipte_.parameter_names();
  names.insert(names.end(), geometry_parameter_names().begin(), geometry_parameter_names().end());
  return names;
}

std::vector<double> GeometryFamily::base_values() const {
  const aero::GeometryCoupling& g = *dipte_.spec().geometry;
  std::vector<double> v = dipte_.base_values();
  v.push_back(0);
  v.push_back(g.input.has_rear_panels ? g.input.hinge_angle_deg : std::nan(""));
  v.push_back(g.options.surface.energy_accommodation);
  return v;
}

void GeometryFamily::check(int i, double value, const std::string& where) const {
  if (i < first_) return dipte_.check(i, value, where);
  const std::string& name = geometry_parameter_names().at(static_cast<std::size_t>(i - first_));
  const aero::GeometryCoupling& g = *dipte_.spec().geometry;
  require_finite(value, where + ": " + name);
  if (i == first_ + 1) {
    if (!g.input.has_rear_panels) {
      throw InputError(where + ": " + name + " needs a vehicle with [rear_panels], and " + g.source + " has none");
    }
    if (value < 0 || value > 180) {
      throw InputError(where + ": " + name + " = " + format_value(value) + " is out of range (in [0, 180] deg)");
    }
  }
  if (i == first_ + 2 && (value < 0 || value > 1)) {
    throw InputError(where + ": " + name + " = " + format_value(value) + " is out of range (in [0, 1])");
  }
}

bool GeometryFamily::retabulates(int i) const { return i < first_ && dipte_.retabulates(i); }

std::shared_ptr<const BasisFunctions> GeometryFamily::basis(const std::vector<double>& values) const {
  return dipte_.basis(std::vector<double>(values.begin(), values.begin() + first_));
}

ModelParameters GeometryFamily::parameters_at(const std::vector<double>& values) const {
  const std::vector<double> registry(values.begin(), values.begin() + first_);
  const std::array<double, 3> key = {values[first_], values[first_ + 1], values[first_ + 2]};
  if (std::isnan(key[0]) && std::isnan(key[1]) && std::isnan(key[2])) return dipte_.parameters_at(registry);
  aero::GeometryPoint point;
  {
    // One evaluation per distinct triple; NaN keys compare unequal, so they are stored as given
    // after mapping NaN to the design's own values.
    aero::GeometryChange change;
    change.com_offset_x = std::isnan(key[0]) ? 0.0 : key[0];
    change.hinge_angle_deg = key[1];
    change.energy_accommodation = key[2];
    const std::array<double, 3> stored = {change.com_offset_x, std::isnan(key[1]) ? -1.0 : key[1],
                                          std::isnan(key[2]) ? -1.0 : key[2]};
    std::lock_guard<std::mutex> lock(cache_->mutex);
    const auto it = cache_->points.find(stored);
    if (it != cache_->points.end()) {
      point = it->second;
    } else {
      point = aero::geometry_point(*dipte_.spec().geometry, change);
      cache_->points.emplace(stored, point);
    }
  }
  ModelSpec s = dipte_.spec();
  s.vehicle = point.vehicle;
  s.coefficients = point.coefficients;
  return DipteFamily(std::move(s)).parameters_at(registry);
}

Weights GeometryFamily::weights(const std::vector<double>& values) const {
  const ModelParameters s = parameters_at(values);
  ModelOptions homogeneous = s.options;
  homogeneous.forcing = Forcing::none;
  return system_weights(s.vehicle, s.coefficients, homogeneous);
}

// --- Mathieu ------------------------------------------------------------------------------

namespace {

class MathieuBasis final : public BasisFunctions {
 public:
  double period() const override { return 3.14159265358979323846; }
  int size() const override { return 2; }
  int hill_size() const override { return 2; }
  int floquet_size() const override { return 2; }
  void evaluate(double t, double* f) const override { f[0] = 1, f[1] = -2 * std::cos(2 * t); }
  std::string name() const override { return "Mathieu"; }
  bool smooth() const override { return true; }
};

class SystemBasis final : public BasisFunctions {
 public:
  explicit SystemBasis(std::shared_ptr<const PeriodicSystem> s) : system_(std::move(s)) {
    if (!system_) throw InputError("periodic system: none given");
  }
  double period() const override { return system_->period(); }
  int size() const override { return 4; }
  int hill_size() const override { return 3; }
  int floquet_size() const override { return 4; }
  void evaluate(double t, double* f) const override {
    double d, d1, k;
    system_->at(t, d, d1, k);
    f[0] = k, f[1] = d1, f[2] = d * d, f[3] = d;
  }
  std::string name() const override { return system_->name(); }
  bool smooth() const override { return system_->smooth(); }
  std::vector<double> breakpoints() const override { return system_->breakpoints(); }
  int breakpoint_continuity() const override { return system_->breakpoint_continuity(); }
  int square_index(int j) const override { return j == 3 ? 2 : -1; }  // f_3 = d, f_2 = d^2

 private:
  std::shared_ptr<const PeriodicSystem> system_;
};

Weights scaled_weights(double sk, double sd) {
  Weights w;
  w.stiffness[0] = sk;
  w.damping_rate[1] = sd;
  w.damping[3] = sd;
  return w;
}

}  // namespace

MathieuFamily::MathieuFamily(double a, double q) : a_(a), q_(q), basis_(std::make_shared<MathieuBasis>()) {
  check(0, a, "Mathieu");
  check(1, q, "Mathieu");
}

void MathieuFamily::check(int i, double value, const std::string& where) const {
  require_finite(value, where + ": Mathieu " + (i == 0 ? "a" : "q"));
}

Weights MathieuFamily::weights(const std::vector<double>& v) const {
  const double a = std::isnan(v[0]) ? a_ : v[0], q = std::isnan(v[1]) ? q_ : v[1];
  Weights w;
  w.stiffness[0] = -a, w.stiffness[1] = -q;
  return w;
}

std::vector<ChartInput> MathieuFamily::inputs() const {
  return {{"kind", "mathieu"}, ChartInput::number("a", a_), ChartInput::number("q", q_)};
}

std::shared_ptr<const BasisFunctions> system_basis(std::shared_ptr<const PeriodicSystem> system) {
  return std::make_shared<SystemBasis>(std::move(system));
}

Weights unit_system_weights() { return scaled_weights(1, 1); }

ScaledFamily::ScaledFamily(std::shared_ptr<const PeriodicSystem> system) : basis_(system_basis(std::move(system))) {}

void ScaledFamily::check(int i, double value, const std::string& where) const {
  require_finite(value, where + ": " + parameter_names()[i]);
}

Weights ScaledFamily::weights(const std::vector<double>& v) const {
  return scaled_weights(std::isnan(v[0]) ? 1.0 : v[0], std::isnan(v[1]) ? 1.0 : v[1]);
}

std::vector<ChartInput> ScaledFamily::inputs() const {
  return {{"kind", "system"}, {"system", basis_->name()}};
}

}  // namespace dipte
