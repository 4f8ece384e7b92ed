#pragma once
/// Solar activity as a model input (docs/uq.md): the density profile at a 10.7 cm solar
/// radio flux F10.7 [sfu] in [70, 250], interpolated in log density, linearly in F10.7,
/// between the embedded NRLMSISE-00 profiles at 70 (low), 150 (mean) and 250 sfu (high) at
/// their common altitudes, and the DiPTE family with F10.7 as one more, re-tabulating,
/// parameter. (Between 70 and 250 alone, the interpolation misses the 150 sfu profile by a
/// factor 0.49-1.03 over 200-700 km: the middle node is needed.)
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dipte/atmosphere.hpp"
#include "dipte/family.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/parameters.hpp"

namespace dipte {

inline constexpr double kSolarFluxLow = 70;    ///< [sfu] the embedded "low" profile's F10.7
inline constexpr double kSolarFluxMean = 150;  ///< [sfu] the embedded "mean" profile's F10.7
inline constexpr double kSolarFluxHigh = 250;  ///< [sfu] the embedded "high" profile's F10.7
/// The parameter's name in point lists and uncertain inputs.
inline constexpr const char* kSolarFluxName = "f107";
/// F10.7 as a parameter (name, symbol, unit, range [70, 250]) for checks and labels; it is
/// no registry parameter (it chooses the profile, which ModelParameters does not hold), so
/// get and set are empty.
const Parameter& solar_flux_parameter();

/// The profile at F10.7 = f107 [sfu] in [70, 250]: between the nodes F_a < f107 <= F_b
/// (70, 150, 250), log rho(h_i) = (1 - u) log rho_a(h_i) + u log rho_b(h_i) with
/// u = (f107 - F_a) / (F_b - F_a) at every altitude h_i of the embedded tables, then
/// interpolated in altitude as any profile. f107 = 70, 150 and 250 give the embedded
/// profiles' densities exactly. InputError outside [70, 250] (no extrapolation).
DensityProfile solar_profile(double f107, Interpolation interpolation = default_interpolation);

/// The DiPTE family (every registry parameter) and "f107" [sfu] last: NaN keeps the spec's
/// profile; a value replaces it by solar_profile(f107) with the spec's interpolation and
/// re-tabulates the orbit's functions of time (a few ms per distinct value). A spec whose
/// profile is not an embedded one is refused when f107 is set (the interpolation is between
/// the embedded tables only).
class SolarFamily final : public SystemFamily {
 public:
  explicit SolarFamily(ModelSpec spec);
  std::vector<std::string> parameter_names() const override;
  std::vector<double> base_values() const override;
  void check(int i, double value, const std::string& where) const override;
  bool retabulates(int i) const override;
  std::shared_ptr<const BasisFunctions> basis(const std::vector<double>& values) const override;
  Weights weights(const std::vector<double>& values) const override;
  std::vector<ChartInput> inputs() const override;
  std::string kind() const override { return "dipte"; }

 private:
  DipteFamily dipte_;
  int solar_;  // index of f107: the registry's size
};

}  // namespace dipte
