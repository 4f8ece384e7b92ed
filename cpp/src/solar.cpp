#include "dipte/solar.hpp"

#include <cmath>

#include "dipte/errors.hpp"
#include "dipte/parameters.hpp"

namespace dipte {

const Parameter& solar_flux_parameter() {
  static const Parameter p{kSolarFluxName, "F10.7", "sfu",
                           "10.7 cm solar radio flux: the density profile interpolated in log density between the "
                           "embedded low (70), mean (150) and high (250) profiles (re-tabulates the orbit)",
                           "", kSolarFluxLow, kSolarFluxHigh, false, false, true, nullptr, nullptr};
  return p;
}

DensityProfile solar_profile(double f107, Interpolation interpolation) {
  solar_flux_parameter().check(f107, "solar profile");
  // Parsed once: the tables are the embedded data, the same for every call.
  static const DensityProfile low = DensityProfile::embedded("low"), mean = DensityProfile::embedded("mean"),
                              high = DensityProfile::embedded("high");
  if (low.altitudes() != mean.altitudes() || low.altitudes() != high.altitudes()) {
    throw InputError("solar profile: the embedded profiles have different altitudes");
  }
  const bool upper = f107 > kSolarFluxMean;
  const DensityProfile& a = upper ? mean : low;
  const DensityProfile& b = upper ? high : mean;
  const double u = upper ? (f107 - kSolarFluxMean) / (kSolarFluxHigh - kSolarFluxMean)
                         : (f107 - kSolarFluxLow) / (kSolarFluxMean - kSolarFluxLow);
  std::vector<double> rho(a.densities().size());
  for (std::size_t i = 0; i < rho.size(); ++i) {
    const double x = a.densities()[i], y = b.densities()[i];
    // The nodes exactly: exp(log x) need not give x back.
    rho[i] = u == 0 ? x : u == 1 ? y : std::exp((1 - u) * std::log(x) + u * std::log(y));
  }
  // Temperature and molar mass, when both tables give them: linear in F10.7 between the two
  // (they vary far less than rho, over a factor of about 1.5 from low to high activity).
  auto between = [u](const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> v;
    if (x.empty() || y.empty()) return v;
    v.resize(x.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = u == 0 ? x[i] : u == 1 ? y[i] : (1 - u) * x[i] + u * y[i];
    return v;
  };
  return DensityProfile(a.altitudes(), std::move(rho), between(a.temperatures(), b.temperatures()),
                        between(a.molar_masses(), b.molar_masses()), interpolation,
                        "solar:f107=" + format_value(f107));
}

SolarFamily::SolarFamily(ModelSpec spec)
    : dipte_(std::move(spec)), solar_(static_cast<int>(model_parameters().size())) {}

std::vector<std::string> SolarFamily::parameter_names() const {
  std::vector<std::string> names = dipte_.parameter_names();
  names.emplace_back(kSolarFluxName);
  return names;
}

std::vector<double> SolarFamily::base_values() const {
  std::vector<double> v = dipte_.base_values();
  v.push_back(std::nan(""));  // the spec's own profile
  return v;
}

void SolarFamily::check(int i, double value, const std::string& where) const {
  if (i != solar_) return dipte_.check(i, value, where);
  solar_flux_parameter().check(value, where);
  const std::string& source = dipte_.spec().profile.source();
  if (source.rfind("embedded:", 0) != 0) {
    throw InputError(where + ": " + kSolarFluxName + " replaces the density profile by the embedded low/high "
                     "interpolation, but the model's profile is '" + source +
                     "'; use an embedded profile (mean, low or high) or leave f107 out");
  }
}

bool SolarFamily::retabulates(int i) const { return i == solar_ || dipte_.retabulates(i); }

std::shared_ptr<const BasisFunctions> SolarFamily::basis(const std::vector<double>& values) const {
  const std::vector<double> registry(values.begin(), values.begin() + solar_);
  const double f107 = values[solar_];
  if (std::isnan(f107)) return dipte_.basis(registry);
  ModelSpec spec = dipte_.spec();
  spec.profile = solar_profile(f107, spec.profile.interpolation());
  return DipteFamily(std::move(spec)).basis(registry);
}

Weights SolarFamily::weights(const std::vector<double>& values) const {
  return dipte_.weights(std::vector<double>(values.begin(), values.begin() + solar_));
}

std::vector<ChartInput> SolarFamily::inputs() const { return dipte_.inputs(); }

}  // namespace dipte
