#include "dipte/atmosphere.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "detail/text_file.hpp"
#include "dipte/errors.hpp"
#include "embedded_profiles.hpp"

namespace dipte {
namespace {

// Label of data row i for messages: its line in a file, else its index in the arrays.
std::string row_label(const std::vector<int>& lines, std::size_t i) {
  return lines.empty() ? "row " + std::to_string(i) : "line " + std::to_string(lines[i]);
}

void validate(const std::vector<double>& altitude, const std::vector<double>& density,
              const std::vector<double>& temperature, const std::vector<double>& molar_mass,
              const std::string& source, const std::vector<int>& lines) {
  for (const auto& [column, values] : {std::pair<const char*, const std::vector<double>*>{"temperatures", &temperature},
                                       std::pair<const char*, const std::vector<double>*>{"molar masses", &molar_mass}}) {
    if (!values->empty() && values->size() != altitude.size()) {
      throw InputError(source + ": " + std::to_string(altitude.size()) + " altitudes but " +
                       std::to_string(values->size()) + " " + column);
    }
  }
  if (altitude.size() != density.size()) {
    throw InputError(source + ": " + std::to_string(altitude.size()) + " altitudes but " +
                     std::to_string(density.size()) + " densities");
  }
  if (altitude.size() < 2) {
    throw InputError(source + ": a density profile needs at least 2 rows, got " +
                     std::to_string(altitude.size()) +
                     (altitude.size() == 1 ? " (" + row_label(lines, 0) + ": " + format_value(altitude[0] / 1e3) +
                                                 " km, " + format_value(density[0]) + " kg/m^3)"
                                           : std::string()));
  }
  for (std::size_t i = 0; i < altitude.size(); ++i) {
    const std::string where = source + ", " + row_label(lines, i);
    if (!std::isfinite(altitude[i])) {
      throw InputError(where + ": altitude must be finite, got " + format_value(altitude[i]));
    }
    if (!(altitude[i] >= min_profile_altitude && altitude[i] <= max_profile_altitude)) {
      throw InputError(where + ": altitude must be within [" + format_value(min_profile_altitude / 1e3) + ", " +
                       format_value(max_profile_altitude / 1e3) + "] km, got " + format_value(altitude[i] / 1e3) +
                       " km");
    }
    if (!std::isfinite(density[i]) || !(density[i] > 0)) {
      throw InputError(where + ": density must be finite and > 0 kg/m^3, got " +
                       format_value(density[i]));
    }
    // Columns 3 and 4 of a profile file (altitude_km, density, temperature_k, molar_mass_kg_mol).
    if (!temperature.empty()) require_gas_temperature(temperature[i], where + ", column 3: temperature");
    if (!molar_mass.empty()) require_molar_mass(molar_mass[i], where + ", column 4: molar mass", "the column");
    if (i > 0 && !(altitude[i] > altitude[i - 1])) {
      throw InputError(where + ": altitudes must be strictly increasing, got " +
                       format_value(altitude[i] / 1e3) + " km after " +
                       format_value(altitude[i - 1] / 1e3) + " km");
    }
    if (i > 0 && !(altitude[i] - altitude[i - 1] >= min_profile_spacing)) {
      throw InputError(where + ": altitudes must be at least " + format_value(min_profile_spacing) + " m apart, got " +
                       format_value(altitude[i] / 1e3) + " km after " + format_value(altitude[i - 1] / 1e3) + " km");
    }
  }
}

// scipy.interpolate.PchipInterpolator's slopes: weighted harmonic mean inside,
// a shape-preserving three-point formula at the ends.
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> h(n - 1), delta(n - 1), d(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    delta[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) return {delta[0], delta[0]};
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (delta[k - 1] * delta[k] <= 0) continue;
    const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
    d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
  }
  auto edge = [](double h0, double h1, double m0, double m1) {
    double dd = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if (std::signbit(dd) != std::signbit(m0) || dd == 0 || m0 == 0) return 0.0;
    if (std::signbit(m0) != std::signbit(m1) && std::abs(dd) > 3 * std::abs(m0)) return 3 * m0;
    return dd;
  };
  d[0] = edge(h[0], h[1], delta[0], delta[1]);
  d[n - 1] = edge(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  return d;
}

bool parse_number(const std::string& cell, double& value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size();
}

std::vector<std::string> split_cells(const std::string& line) {
  std::string s = line;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  std::vector<std::string> cells;
  for (std::string c; in >> c;) cells.push_back(c);
  return cells;
}

}  // namespace

void require_gas_temperature(double kelvin, const std::string& what) {
  if (!std::isfinite(kelvin) || !(kelvin >= min_gas_temperature) || !(kelvin <= max_gas_temperature)) {
    throw InputError(what + " must be finite and within [" + format_value(min_gas_temperature) + ", " +
                     format_value(max_gas_temperature) + "] K, got " + format_value(kelvin));
  }
}

void require_molar_mass(double kg_per_mol, const std::string& what, const std::string& holder) {
  if (!std::isfinite(kg_per_mol) || !(kg_per_mol >= min_molar_mass) || !(kg_per_mol < max_molar_mass)) {
    throw InputError(what + " must be finite and within [" + format_value(min_molar_mass) + ", " +
                     format_value(max_molar_mass) + ") kg/mol, got " + format_value(kg_per_mol) +
                     (kg_per_mol >= max_molar_mass && std::isfinite(kg_per_mol)
                          ? " (" + holder + " is in kg/mol, not g/mol)"
                          : ""));
  }
}

DIPTE_CHOICE_TABLE(Interpolation, interpolation_choices, "interpolation", "interpolation",
                   {Interpolation::pchip, "pchip", "monotone cubic in log density (C1)"},
                   {Interpolation::linear, "linear", "linear in log density: exponential between nodes"})

Interpolation parse_interpolation(const std::string& name) { return interpolation_choices().parse(name); }

std::string to_string(Interpolation interpolation) { return interpolation_choices().name(interpolation); }

DensityProfile::DensityProfile(std::vector<double> altitude, std::vector<double> density,
                               Interpolation interpolation, std::string source)
    : DensityProfile(std::move(altitude), std::move(density), {}, {}, interpolation, std::move(source)) {}

DensityProfile::DensityProfile(std::vector<double> altitude, std::vector<double> density,
                               std::vector<double> temperature, std::vector<double> molar_mass,
                               Interpolation interpolation, std::string source)
    : altitude_(std::move(altitude)), density_(std::move(density)), temperature_(std::move(temperature)),
      molar_mass_(std::move(molar_mass)), interpolation_(interpolation), source_(std::move(source)) {
  validate(altitude_, density_, temperature_, molar_mass_, source_, {});
  log_density_.resize(density_.size());
  std::transform(density_.begin(), density_.end(), log_density_.begin(),
                 [](double r) { return std::log(r); });
  if (interpolation_ == Interpolation::pchip) {
    slope_ = pchip_slopes(altitude_, log_density_);
    if (has_temperature()) temperature_slope_ = pchip_slopes(altitude_, temperature_);
    if (has_molar_mass()) molar_mass_slope_ = pchip_slopes(altitude_, molar_mass_);
  }
}

DensityProfile DensityProfile::from_text(const std::string& text, const std::string& source,
                                         Interpolation interpolation) {
  std::vector<double> altitude, density, temperature, molar_mass;
  std::vector<int> lines;
  std::vector<std::string> provenance;
  bool header_seen = false;
  // The column count (2 or 4) and the line that set it: the header row or the first data row.
  std::size_t columns = 0;
  int columns_line = 0;
  static const char* const names[] = {"altitude", "density", "temperature", "molar mass"};
  // A UTF-8 byte-order mark before the first line is no part of the data.
  std::istringstream in(text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      std::string comment = line.substr(first + 1);
      const auto b = comment.find_first_not_of(' ');
      const auto e = comment.find_last_not_of(" \r");
      // Comments are shown to people (reports, Python strings): valid UTF-8, readable length.
      provenance.push_back(b == std::string::npos ? "" : printable(comment.substr(b, e - b + 1), 1000));
      continue;
    }
    const std::vector<std::string> cells = split_cells(line);
    const std::string where = source + ", line " + std::to_string(line_no);
    double value[4] = {0, 0, 0, 0};
    bool ok[4] = {false, false, false, false};
    for (std::size_t j = 0; j < 4 && j < cells.size(); ++j) ok[j] = parse_number(cells[j], value[j]);
    const bool two_or_four = cells.size() == 2 || cells.size() == 4;
    if (!ok[0] && !ok[1] && altitude.empty() && !header_seen && two_or_four) {
      header_seen = true;  // a header row such as "altitude_km density_kg_m3"
      columns = cells.size();
      columns_line = line_no;
      continue;
    }
    if (columns == 0 && two_or_four) {
      columns = cells.size();
      columns_line = line_no;
    }
    if (columns == 0) {
      throw InputError(where + ": expected 2 columns (altitude [km], density [kg/m^3]) or 4 (and temperature [K], "
                       "molar mass [kg/mol]), got " + std::to_string(cells.size()) + ": '" + printable(line) + "'");
    }
    if (cells.size() != columns) {
      throw InputError(where + ": expected " + std::to_string(columns) + " columns as on line " +
                       std::to_string(columns_line) +
                       (columns == 2 ? " (altitude [km], density [kg/m^3])"
                                     : " (altitude [km], density [kg/m^3], temperature [K], molar mass [kg/mol])") +
                       ", got " + std::to_string(cells.size()) + ": '" + printable(line) + "'");
    }
    for (std::size_t j = 0; j < columns; ++j) {
      if (!ok[j]) throw InputError(where + ": " + names[j] + " '" + printable(cells[j]) + "' is not a number");
    }
    altitude.push_back(value[0] * 1e3);
    density.push_back(value[1]);
    if (columns == 4) {
      temperature.push_back(value[2]);
      molar_mass.push_back(value[3]);
    }
    lines.push_back(line_no);
  }
  if (altitude.empty()) {
    throw InputError(source + ": no data rows in " + std::to_string(line_no) +
                     " lines (expected rows of altitude [km] and density [kg/m^3])");
  }
  validate(altitude, density, temperature, molar_mass, source, lines);
  DensityProfile profile(std::move(altitude), std::move(density), std::move(temperature), std::move(molar_mass),
                         interpolation, source);
  profile.provenance_ = std::move(provenance);
  return profile;
}

DensityProfile DensityProfile::from_file(const std::string& path, Interpolation interpolation) {
  // 64 MiB: a profile of a million rows at 64 bytes a row.
  return from_text(detail::read_text_file(path, std::size_t(64) << 20, "density profile"), printable(path, 4096),
                   interpolation);
}

DensityProfile DensityProfile::embedded(const std::string& name, Interpolation interpolation) {
  for (const auto& p : detail::embedded_profiles()) {
    if (name == p.name) {
      DensityProfile profile = from_text(p.text, std::string("embedded:") + p.name, interpolation);
      return profile;
    }
  }
  std::string names;
  for (const auto& n : embedded_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("no embedded density profile '" + name + "' (available: " + names + ")");
}

std::vector<std::string> DensityProfile::embedded_names() {
  std::vector<std::string> names;
  for (const auto& p : detail::embedded_profiles()) names.emplace_back(p.name);
  return names;
}

namespace {
// Altitudes computed from an orbit carry rounding (a (1 + e) - R_E at a table's top end
// came out 9e-10 m above it): within this distance of an end the end interval is used.
// A micrometre is rounding, not extrapolation.
constexpr double kAltitudeRounding = 1e-6;  // [m]
}  // namespace

void DensityProfile::outside(double h) const {
  throw InputError("altitude " + format_value(h / 1e3) + " km is outside the density table " +
                   format_value(min_altitude() / 1e3) + "-" + format_value(max_altitude() / 1e3) +
                   " km of '" + source_ + "' (no extrapolation)");
}

void DensityProfile::interpolate(const std::vector<double>& values, const std::vector<double>& slope, double h,
                                 double& y, double& dy) const {
  if (!(h >= min_altitude() - kAltitudeRounding && h <= max_altitude() + kAltitudeRounding)) outside(h);
  // Interval k with altitude_[k] <= h <= altitude_[k+1].
  const auto it = std::upper_bound(altitude_.begin(), altitude_.end(), h);
  const std::size_t k =
      std::min<std::size_t>(std::max<std::ptrdiff_t>(it - altitude_.begin() - 1, 0), altitude_.size() - 2);
  const double hk = altitude_[k + 1] - altitude_[k];
  const double s = (h - altitude_[k]) / hk;
  const double y0 = values[k], y1 = values[k + 1];
  if (interpolation_ == Interpolation::linear) {
    dy = (y1 - y0) / hk;
    y = y0 + (y1 - y0) * s;
  } else {
    // Cubic Hermite on [0, 1] in s with end slopes scaled by hk.
    const double d0 = slope[k] * hk, d1 = slope[k + 1] * hk;
    const double s2 = s * s, s3 = s2 * s;
    y = (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * d0 + (-2 * s3 + 3 * s2) * y1 +
        (s3 - s2) * d1;
    dy = ((6 * s2 - 6 * s) * y0 + (3 * s2 - 4 * s + 1) * d0 + (-6 * s2 + 6 * s) * y1 +
          (3 * s2 - 2 * s) * d1) / hk;
  }
}

void DensityProfile::evaluate(double h, double& rho, double& drho_dh) const {
  double y, dy;
  interpolate(log_density_, slope_, h, y, dy);
  rho = std::exp(y);
  drho_dh = rho * dy;
}

double DensityProfile::column(const std::vector<double>& values, const std::vector<double>& slope, const char* name,
                              double h) const {
  if (values.empty()) {
    throw InputError("the density profile '" + source_ + "' has no " + name + " column (a profile of four columns "
                     "gives it: altitude [km], density [kg/m^3], temperature [K], molar mass [kg/mol])");
  }
  double y, dy;
  interpolate(values, slope, h, y, dy);
  return y;
}

double DensityProfile::temperature(double h) const { return column(temperature_, temperature_slope_, "temperature", h); }

double DensityProfile::molar_mass(double h) const { return column(molar_mass_, molar_mass_slope_, "molar mass", h); }

double DensityProfile::density(double h) const {
  double rho, drho;
  evaluate(h, rho, drho);
  return rho;
}

double DensityProfile::density_derivative(double h) const {
  double rho, drho;
  evaluate(h, rho, drho);
  return drho;
}

void DensityProfile::require_covers(double low, double high, const std::string& what) const {
  if (!(low >= min_altitude() - kAltitudeRounding && high <= max_altitude() + kAltitudeRounding)) {
    throw InputError(what + " spans altitudes " + format_value(low / 1e3) + "-" +
                     format_value(high / 1e3) + " km, outside the density table " +
                     format_value(min_altitude() / 1e3) + "-" + format_value(max_altitude() / 1e3) +
                     " km of '" + source_ + "'");
  }
}

}  // namespace dipte
