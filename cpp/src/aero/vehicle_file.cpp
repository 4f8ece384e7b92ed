#include "dipte/aero/vehicle_file.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include <toml++/toml.h>

#include "detail/text_file.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/atmosphere.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"

namespace dipte::aero {
namespace {

// One TOML table with the keys it may have, each read once; leftovers are errors.
class Section {
 public:
  Section(const toml::table& table, std::string name, std::string source, std::set<std::string> keys)
      : table_(table), name_(std::move(name)), source_(std::move(source)) {
    for (const auto& [key, node] : table_) {
      const std::string k(key.str());
      if (!keys.count(k)) {
        std::string list;
        for (const auto& x : keys) list += (list.empty() ? "" : ", ") + x;
        throw InputError(where(node) + ": unknown key '" + printable(k) + "' in " + name_ + " (expected " + list + ")");
      }
    }
  }
  std::string where(const toml::node& n) const {
    const auto line = n.source().begin.line;
    return line > 0 ? source_ + ", line " + std::to_string(line) : source_;
  }
  bool has(const char* key) const { return table_.contains(key); }
  /// "<source>, line N: <section>.<key>" for messages about the key's value.
  std::string key_where(const char* key) const {
    const toml::node* n = table_.get(key);
    return (n ? where(*n) : source_) + ": " + name_ + "." + key;
  }
  bool flag(const char* key, bool fallback) const {
    const toml::node* n = table_.get(key);
    if (!n) return fallback;
    if (auto v = n->value_exact<bool>()) return *v;
    throw InputError(where(*n) + ": " + name_ + "." + key + " must be true or false");
  }
  double number(const char* key, double fallback) const {
    const toml::node* n = table_.get(key);
    if (!n) return fallback;
    if (auto v = n->value<double>()) {
      if (!std::isfinite(*v)) throw InputError(where(*n) + ": " + name_ + "." + key + " must be finite");
      return *v;
    }
    throw InputError(where(*n) + ": " + name_ + "." + key + " must be a number");
  }
  int integer(const char* key, int fallback) const {
    const toml::node* n = table_.get(key);
    if (!n) return fallback;
    if (auto v = n->value_exact<int64_t>()) {
      if (*v < -1000000 || *v > 1000000) throw InputError(where(*n) + ": " + name_ + "." + key + " is out of range");
      return static_cast<int>(*v);
    }
    throw InputError(where(*n) + ": " + name_ + "." + key + " must be an integer");
  }
  std::string text(const char* key, const std::string& fallback) const {
    const toml::node* n = table_.get(key);
    if (!n) return fallback;
    if (auto v = n->value<std::string>()) return *v;
    throw InputError(where(*n) + ": " + name_ + "." + key + " must be a string");
  }
  std::vector<double> numbers(const char* key, std::size_t size) const {
    const toml::node* n = table_.get(key);
    if (!n) throw InputError(source_ + ": " + name_ + " needs " + key);
    const toml::array* a = n->as_array();
    std::vector<double> out;
    if (a) {
      for (const toml::node& x : *a) {
        if (auto v = x.value<double>(); v && std::isfinite(*v)) out.push_back(*v);
        else out.clear(), a = nullptr;
        if (!a) break;
      }
    }
    if (!a || out.size() != size) {
      throw InputError(where(*n) + ": " + name_ + "." + key + " must be an array of " + std::to_string(size) +
                       " finite numbers");
    }
    return out;
  }
  Eigen::Vector3d vector(const char* key) const {
    const auto v = numbers(key, 3);
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }
  Eigen::Vector3d vector(const char* key, const Eigen::Vector3d& fallback) const {
    return has(key) ? vector(key) : fallback;
  }
  const std::string& name() const { return name_; }

 private:
  const toml::table& table_;
  std::string name_, source_;
};

std::vector<const toml::table*> tables(const toml::table& root, const char* key, const std::string& source) {
  std::vector<const toml::table*> out;
  const toml::node* n = root.get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) {
    throw InputError(source + ": '" + key + "' must be an array of tables ([[" + key + "]])");
  }
  for (const toml::node& t : *a) out.push_back(t.as_table());
  return out;
}

const toml::table* table(const toml::table& root, const char* key, const std::string& source) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  if (!n->as_table()) throw InputError(source + ": '" + key + "' must be a table ([" + key + "])");
  return n->as_table();
}

}  // namespace

GeometryVehicle parse_vehicle(const std::string& text, const std::string& source) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (static_cast<unsigned char>(text[i]) >= 0x80) {
      throw InputError(source + ": byte " + std::to_string(i + 1) + " is not ASCII (a vehicle file is ASCII TOML)");
    }
  }
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(source + ", line " + std::to_string(e.source().begin.line) + ", column " +
                     std::to_string(e.source().begin.column) + ": malformed TOML: " + std::string(e.description()));
  }
  Section top(root, "the vehicle file", source,
              {"reference", "box", "plate", "rear_panels", "point_mass", "mass", "flow", "surface", "name",
               "center_of_mass_outside"});
  GeometryVehicle v;
  v.source = source;
  v.text = text;
  v.center_of_mass_outside = top.flag("center_of_mass_outside", false);
  std::vector<MassPart> masses;
  std::vector<Box> boxes;
  std::vector<std::pair<Plate, double>> plates;  // with each one's mass [kg] (0: geometry only)
  const auto mass_of = [](const Section& s) {
    const double m = s.number("mass_kg", 0);
    if (m < 0) throw InputError(s.name() + ".mass_kg must be >= 0 (0: geometry only), got " + format_value(m));
    return m;
  };
  // Every part is read and counted before any is built: a vehicle above the mesh limit is
  // refused before gigabytes are allocated.
  for (const toml::table* t : tables(root, "box", source)) {
    Section s(*t, "[[box]]", source, {"center_m", "size_m", "mass_kg", "divisions"});
    Box b;
    b.center = s.vector("center_m", Eigen::Vector3d::Zero());
    b.size = s.vector("size_m");
    b.divisions = s.integer("divisions", 1);
    if (const double m = mass_of(s); m > 0) masses.push_back(solid_box_part(b, m));
    boxes.push_back(b);
  }
  for (const toml::table* t : tables(root, "plate", source)) {
    Section s(*t, "[[plate]]", source, {"center_m", "edge_a_m", "edge_b_m", "mass_kg", "divisions_a", "divisions_b"});
    Plate p;
    p.center = s.vector("center_m", Eigen::Vector3d::Zero());
    p.edge_a = s.vector("edge_a_m");
    p.edge_b = s.vector("edge_b_m");
    p.divisions_a = s.integer("divisions_a", 1);
    p.divisions_b = s.integer("divisions_b", 1);
    const double m = mass_of(s);
    if (m > 0) masses.push_back(plate_part(p, m));
    plates.emplace_back(p, m);
  }
  if (const toml::table* t = table(root, "rear_panels", source)) {
    Section s(*t, "[rear_panels]", source,
              {"count", "length_m", "width_m", "hinge_angle_deg", "mass_kg", "divisions", "body"});
    if (boxes.empty()) throw InputError(source + ": [rear_panels] needs a [[box]] body to hinge on");
    const int body = s.integer("body", 1);
    if (body < 1 || body > static_cast<int>(boxes.size())) {
      throw InputError(source + ": [rear_panels] body must be 1.." + std::to_string(boxes.size()) + " (a [[box]]), got " +
                       std::to_string(body));
    }
    RearPanels rp;
    rp.count = s.integer("count", rp.count);
    rp.panel_length = s.number("length_m", rp.panel_length);
    rp.panel_width = s.number("width_m", rp.panel_width);
    v.hinge_angle_deg = s.number("hinge_angle_deg", rp.hinge_angle * 180 / pi);
    v.has_rear_panels = true;
    rp.hinge_angle = v.hinge_angle_deg * pi / 180;
    rp.divisions = s.integer("divisions", rp.divisions);
    const double each = mass_of(s);
    for (const Plate& p : rear_panel_plates(boxes[static_cast<std::size_t>(body - 1)], rp)) {
      if (each > 0) masses.push_back(plate_part(p, each));
      plates.emplace_back(p, each);
    }
  }
  for (const toml::table* t : tables(root, "point_mass", source)) {
    Section s(*t, "[[point_mass]]", source, {"position_m", "mass_kg"});
    masses.push_back(point_part(s.vector("position_m"), s.number("mass_kg", 0)));
  }
  if (boxes.empty() && plates.empty()) {
    throw InputError(source + ": no geometry (expected [[box]], [[plate]] or [rear_panels])");
  }
  std::size_t triangles = 0;
  for (const Box& b : boxes) triangles += triangle_count(b);
  for (const auto& p : plates) triangles += triangle_count(p.first);
  require_mesh_size(triangles, source + ": the vehicle's " + std::to_string(boxes.size()) + " boxes and " +
                                   std::to_string(plates.size()) + " plates");
  {
    std::vector<TriangleMesh> parts;
    for (const Box& b : boxes) parts.push_back(box_mesh(b));
    for (const auto& p : plates) parts.push_back(plate_mesh(p.first));
    v.mesh = merge(parts, source);
  }

  if (const toml::table* t = table(root, "mass", source)) {
    Section s(*t, "[mass]", source, {"mass_kg", "center_of_mass_m", "inertia_kg_m2"});
    v.mass.mass = s.number("mass_kg", 0);
    v.mass.center_of_mass = s.vector("center_of_mass_m");
    const auto i = s.numbers("inertia_kg_m2", 3);
    v.mass.inertia = Eigen::Vector3d(i[0], i[1], i[2]).asDiagonal();
    validate(v.mass);
    if (!v.center_of_mass_outside) require_center_of_mass_inside(v.mesh, v.mass.center_of_mass, s.key_where("center_of_mass_m"));
  } else {
    if (masses.empty()) {
      throw InputError(source + ": no mass (give parts a mass_kg > 0, or [mass] with mass_kg, center_of_mass_m "
                                "and inertia_kg_m2)");
    }
    v.mass = combine(masses);
    if (!v.center_of_mass_outside) {
      require_center_of_mass_inside(v.mesh, v.mass.center_of_mass, source + ": the parts' centre of mass");
    }
  }
  if (const toml::table* t = table(root, "reference", source)) {
    Section s(*t, "[reference]", source, {"area_m2", "length_m"});
    v.reference_area = s.number("area_m2", v.reference_area);
    v.reference_length = s.number("length_m", v.reference_length);
  }
  require_positive(v.reference_area, "reference area [m^2]");
  require_positive(v.reference_length, "reference length [m]");
  if (const toml::table* t = table(root, "flow", source)) {
    Section s(*t, "[flow]", source, {"speed_m_s", "temperature_k", "molar_mass_kg_mol"});
    v.flow.speed = s.number("speed_m_s", v.flow.speed);
    v.flow.temperature = s.number("temperature_k", v.flow.temperature);
    v.flow.molar_mass = s.number("molar_mass_kg_mol", v.flow.molar_mass);
    require_gas_temperature(v.flow.temperature, s.key_where("temperature_k"));
    require_molar_mass(v.flow.molar_mass, s.key_where("molar_mass_kg_mol"), "the key");
  }
  validate(v.flow);
  if (const toml::table* t = table(root, "surface", source)) {
    Section s(*t, "[surface]", source,
              {"model", "energy_accommodation", "normal_accommodation", "tangential_accommodation",
               "wall_temperature_k"});
    v.surface.model = gas_surface_model_choices().parse(s.text("model", to_string(v.surface.model)), s.key_where("model"));
    v.surface.energy_accommodation = s.number("energy_accommodation", v.surface.energy_accommodation);
    v.surface.normal_accommodation = s.number("normal_accommodation", v.surface.normal_accommodation);
    v.surface.tangential_accommodation = s.number("tangential_accommodation", v.surface.tangential_accommodation);
    v.surface.wall_temperature = s.number("wall_temperature_k", v.surface.wall_temperature);
  }
  validate(v.surface);
  return v;
}

GeometryVehicle with_hinge_angle(const GeometryVehicle& vehicle, double degrees) {
  if (!vehicle.has_rear_panels || vehicle.text.empty()) {
    throw InputError(vehicle.source + ": a hinge angle needs a vehicle file with [rear_panels], and this vehicle "
                     "has none");
  }
  if (!std::isfinite(degrees)) {
    throw InputError(vehicle.source + ": hinge angle must be finite, got " + format_value(degrees) + " deg");
  }
  toml::table root = toml::parse(vehicle.text, vehicle.source);  // parsed once already: no error here
  root["rear_panels"].as_table()->insert_or_assign("hinge_angle_deg", degrees);
  std::ostringstream text;
  text << root;
  GeometryVehicle v = parse_vehicle(text.str(), vehicle.source);
  v.text = vehicle.text;  // the file's own text: the angle is the one change, recorded in hinge_angle_deg
  return v;
}

GeometryVehicle load_vehicle(const std::string& path) {
  // 1 MiB: a vehicle is a page of keys.
  return parse_vehicle(detail::read_text_file(path, std::size_t(1) << 20, "vehicle file"), printable(path, 4096));
}

}  // namespace dipte::aero
