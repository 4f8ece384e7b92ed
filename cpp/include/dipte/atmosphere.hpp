#pragma once
/// Tabulated atmospheric density profiles (docs/model.md). Altitudes are in metres in the
/// API (SI); files hold kilometres. log(rho) is interpolated in altitude, so rho is
/// positive everywhere and d rho / dh exists (Hill's b(t) needs it).
#include <string>
#include <vector>

namespace dipte {

/// How log(rho) is interpolated between table nodes.
enum class Interpolation {
  pchip,   ///< C1 monotone cubic (Fritsch-Carlson weights, as scipy's PchipInterpolator)
  linear,  ///< piecewise linear in log(rho): exponential between nodes, rho' jumps at nodes
};

/// Parses "pchip" or "linear"; anything else is an InputError naming the value.
Interpolation parse_interpolation(const std::string& name);
std::string to_string(Interpolation interpolation);

/// A density profile rho(h): altitudes strictly increasing, densities finite and > 0.
class DensityProfile {
 public:
  /// From arrays: altitude [m], density [kg/m^3]; at least two rows. `source` names the
  /// data in error messages. Throws InputError (naming the row) on bad data.
  DensityProfile(std::vector<double> altitude, std::vector<double> density,
                 Interpolation interpolation = Interpolation::pchip,
                 std::string source = "arrays");

  /// From a text file: '#' comment lines (kept as provenance), an optional header row,
  /// then two whitespace- or comma-separated columns: altitude [km], density [kg/m^3].
  static DensityProfile from_file(const std::string& path,
                                  Interpolation interpolation = Interpolation::pchip);
  /// Parses the same format from a string; `source` names it in error messages.
  static DensityProfile from_text(const std::string& text, const std::string& source,
                                  Interpolation interpolation = Interpolation::pchip);
  /// An embedded NRLMSISE-00 profile, 100-1000 km in 2 km steps (data/ in the sources):
  /// "mean" (F10.7 = 150, the default), "low" (F10.7 = 70) or "high" (F10.7 = 250).
  static DensityProfile embedded(const std::string& name = "mean",
                                 Interpolation interpolation = Interpolation::pchip);
  /// Names accepted by embedded().
  static std::vector<std::string> embedded_names();

  /// rho [kg/m^3] at altitude h [m]; InputError outside [min_altitude, max_altitude].
  double density(double altitude) const;
  /// d rho / dh [kg/m^4] at altitude h [m]; InputError outside the table.
  double density_derivative(double altitude) const;
  /// Both at once (one table lookup).
  void evaluate(double altitude, double& density, double& derivative) const;

  /// Throws InputError unless [low, high] (altitudes [m]) lies inside the table;
  /// `what` says what needs the range (e.g. "the orbit 700 km x 200 km").
  void require_covers(double low, double high, const std::string& what) const;

  double min_altitude() const { return altitude_.front(); }  ///< [m]
  double max_altitude() const { return altitude_.back(); }   ///< [m]
  const std::vector<double>& altitudes() const { return altitude_; }   ///< [m]
  const std::vector<double>& densities() const { return density_; }   ///< [kg/m^3]
  Interpolation interpolation() const { return interpolation_; }
  /// Where the data came from: a path, "embedded:<name>" or "arrays".
  const std::string& source() const { return source_; }
  /// The file's '#' comment lines (without the '#'), in order: model, inputs, version.
  const std::vector<std::string>& provenance() const { return provenance_; }

 private:
  std::vector<double> altitude_, density_, log_density_, slope_;
  Interpolation interpolation_;
  std::string source_;
  std::vector<std::string> provenance_;
};

}  // namespace dipte
