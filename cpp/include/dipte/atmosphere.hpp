#pragma once
/// Tabulated atmospheric density profiles (docs/model.md). Altitudes are in metres in the
/// API (SI); files hold kilometres. log(rho) is interpolated in altitude, so rho is
/// positive everywhere and d rho / dh exists (Hill's b(t) needs it). A profile may also
/// tabulate the gas's kinetic temperature T [K] and mean molar mass M [kg/mol] (the free-molecular
/// flow's speed ratio needs them); those are interpolated in the value itself, with the same
/// interpolation as log(rho): PCHIP keeps them between neighbouring nodes, so T and M stay > 0.
#include <cstddef>
#include <string>
#include <vector>

#include "dipte/choice.hpp"

namespace dipte {

/// How log(rho) is interpolated between table nodes.
enum class Interpolation {
  pchip,   ///< C1 monotone cubic (Fritsch-Carlson weights, as scipy's PchipInterpolator)
  linear,  ///< piecewise linear in log(rho): exponential between nodes, rho' jumps at nodes
};

/// Anything but a name of interpolation_choices() is an InputError naming the value.
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<Interpolation>& interpolation_choices();
Interpolation parse_interpolation(const std::string& name);
/// The profiles' interpolation unless one is named (the configuration's atmosphere.interpolation too).
inline constexpr Interpolation default_interpolation = Interpolation::pchip;
std::string to_string(Interpolation interpolation);

/// The largest mean molar mass [kg/mol] a profile may give: 1 kg/mol is 25 times argon's, so a
/// larger value is a column in g/mol (the molar_mass_kg_mol column is in kg/mol).
inline constexpr double max_molar_mass = 1.0;
/// The smallest mean molar mass [kg/mol]: atomic hydrogen's is 1.008e-3, the lightest gas; a
/// smaller value is no gas (2.1e-5 kg/mol is a unit slip, not air).
inline constexpr double min_molar_mass = 1e-3;
/// The range of a gas temperature [K]: an atmosphere is colder than 1 K nowhere (the coldest
/// mesopause is about 100 K) and hotter than 1e5 K nowhere below the solar wind's (the hottest
/// thermosphere is about 2500 K); outside it is a unit slip or a damaged column.
inline constexpr double min_gas_temperature = 1.0;
inline constexpr double max_gas_temperature = 1e5;
/// A profile's altitudes [m]: from the ground to 100,000 km (beyond the geostationary orbit),
/// at least 1 m apart. Outside, the interpolation's slopes overflow (a table spanning 1e305 km
/// gave NaN densities) and the rows are a unit slip or a damaged column.
inline constexpr double min_profile_altitude = 0;
inline constexpr double max_profile_altitude = 1e8;
inline constexpr double min_profile_spacing = 1;

/// The checks of a gas's temperature and mean molar mass wherever one is read (profile columns,
/// a vehicle file's [flow], `dipte aero`'s options, the free-molecular flow): InputError
/// "<what> must be finite and within [min_gas_temperature, max_gas_temperature] K, got X", and
/// "<what> must be finite and within [min_molar_mass, max_molar_mass) kg/mol, got X" with
/// "(<holder> is in kg/mol, not g/mol)" for a finite X >= 1.
void require_gas_temperature(double kelvin, const std::string& what);
void require_molar_mass(double kg_per_mol, const std::string& what, const std::string& holder = "the value");

/// A density profile rho(h): altitudes strictly increasing, densities finite and > 0; optionally
/// temperatures [K] and molar masses [kg/mol] within the ranges above.
class DensityProfile {
 public:
  /// From arrays: altitude [m], density [kg/m^3]; at least two rows. `source` names the
  /// data in error messages. Throws InputError (naming the row) on bad data.
  DensityProfile(std::vector<double> altitude, std::vector<double> density,
                 Interpolation interpolation = default_interpolation,
                 std::string source = "arrays");
  /// The same with temperature [K] and molar mass [kg/mol] at each altitude; either may be
  /// empty (the profile then has no such column), else it has one value per altitude.
  DensityProfile(std::vector<double> altitude, std::vector<double> density, std::vector<double> temperature,
                 std::vector<double> molar_mass, Interpolation interpolation = default_interpolation,
                 std::string source = "arrays");

  /// From a text file: '#' comment lines (kept as provenance), an optional header row,
  /// then two or four whitespace- or comma-separated columns: altitude [km], density [kg/m^3],
  /// and optionally temperature [K] and mean molar mass [kg/mol] (every row the same count).
  static DensityProfile from_file(const std::string& path,
                                  Interpolation interpolation = default_interpolation);
  /// Parses the same format from a string; `source` names it in error messages.
  static DensityProfile from_text(const std::string& text, const std::string& source,
                                  Interpolation interpolation = default_interpolation);
  /// An embedded NRLMSISE-00 profile, 100-1000 km in 2 km steps (data/ in the sources):
  /// "mean" (F10.7 = 150, the default), "low" (F10.7 = 70) or "high" (F10.7 = 250).
  static DensityProfile embedded(const std::string& name = "mean",
                                 Interpolation interpolation = default_interpolation);
  /// Names accepted by embedded().
  static std::vector<std::string> embedded_names();

  /// rho [kg/m^3] at altitude h [m]; InputError outside [min_altitude, max_altitude].
  double density(double altitude) const;
  /// d rho / dh [kg/m^4] at altitude h [m]; InputError outside the table.
  double density_derivative(double altitude) const;
  /// Both at once (one table lookup).
  void evaluate(double altitude, double& density, double& derivative) const;

  /// Whether the profile tabulates the temperature / the molar mass.
  bool has_temperature() const { return !temperature_.empty(); }
  bool has_molar_mass() const { return !molar_mass_.empty(); }
  /// T [K] at altitude h [m]; InputError outside the table or when the profile has no
  /// temperature column.
  double temperature(double altitude) const;
  /// M [kg/mol] at altitude h [m]; InputError outside the table or without a molar mass column.
  double molar_mass(double altitude) const;

  /// Throws InputError unless [low, high] (altitudes [m]) lies inside the table;
  /// `what` says what needs the range (e.g. "the orbit 700 km x 200 km").
  void require_covers(double low, double high, const std::string& what) const;

  double min_altitude() const { return altitude_.front(); }  ///< [m]
  double max_altitude() const { return altitude_.back(); }   ///< [m]
  const std::vector<double>& altitudes() const { return altitude_; }   ///< [m]
  const std::vector<double>& densities() const { return density_; }   ///< [kg/m^3]
  const std::vector<double>& temperatures() const { return temperature_; }  ///< [K]; empty without the column
  const std::vector<double>& molar_masses() const { return molar_mass_; }   ///< [kg/mol]; empty without the column
  Interpolation interpolation() const { return interpolation_; }
  /// Where the data came from: a path, "embedded:<name>" or "arrays".
  const std::string& source() const { return source_; }
  /// The file's '#' comment lines (without the '#'), in order: model, inputs, version.
  const std::vector<std::string>& provenance() const { return provenance_; }
  /// This profile with `lines` as its provenance (pickling rebuilds a profile from its columns).
  DensityProfile with_provenance(std::vector<std::string> lines) const {
    DensityProfile p = *this;
    p.provenance_ = std::move(lines);
    return p;
  }

 private:
  // Throws the InputError for an altitude outside the table (out of line: the lookup stays small).
  [[noreturn]] void outside(double altitude) const;
  // The interpolated y(h) and dy/dh of a tabulated column with its PCHIP slopes; InputError
  // outside the table.
  void interpolate(const std::vector<double>& y, const std::vector<double>& slope, double altitude, double& value,
                   double& derivative) const;
  // One optional column at h: InputError naming `name` when the profile has none.
  double column(const std::vector<double>& values, const std::vector<double>& slope, const char* name,
                double altitude) const;
  std::vector<double> altitude_, density_, log_density_, slope_;
  std::vector<double> temperature_, temperature_slope_, molar_mass_, molar_mass_slope_;
  Interpolation interpolation_;
  std::string source_;
  std::vector<std::string> provenance_;
};

}  // namespace dipte
