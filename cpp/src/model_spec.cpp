#include "dipte/model_spec.hpp"

#include "dipte/errors.hpp"
#include "dipte/parameters.hpp"

namespace dipte {

Orbit spec_orbit(const ModelSpec& spec) {
  return Orbit::from_altitudes_km(spec.apogee_km, spec.perigee_km)
      .with_orientation(spec.inclination_deg, spec.argument_of_perigee_deg);
}

DIPTE_CHOICE_TABLE(SourceKind, source_choices, "source", "coefficient source",
                   {SourceKind::exact, "exact", "Kepler's orbit and the interpolated profile"},
                   {SourceKind::fit, "fit", "elliptic-basis series fitted to samples of them"})

std::shared_ptr<const CoefficientSource> make_source(const Orbit& orbit, const DensityProfile& profile,
                                                     const std::string& source, const FitSourceOptions& fit,
                                                     bool co_rotating, const std::string& where) {
  if (source_choices().parse(source, where) == SourceKind::exact) {
    return std::make_shared<ExactSource>(orbit, profile, co_rotating);
  }
  return std::make_shared<FitSource>(orbit, profile, fit, co_rotating);
}

std::shared_ptr<const CoefficientSource> make_source(const ModelSpec& spec) {
  return make_source(spec_orbit(spec), spec.profile, spec.source, spec.fit, spec.co_rotating, "");
}

void validate(const ModelSpec& spec, const std::string& where) {
  for (const char* name : {"apogee_km", "perigee_km", "inclination_deg", "argument_of_perigee_deg"}) {
    const Parameter& p = model_parameter(name);
    p.check(p.get(spec), where);
  }
  (void)source_choices().parse(spec.source, where);
  (void)model_weights(spec.vehicle, spec.coefficients, spec.options);
}

ModelSpec with_values(const ModelSpec& spec, const std::vector<std::pair<std::string, double>>& values,
                      const std::string& where) {
  for (const auto& [name, value] : values) model_parameter(name).check(value, where);
  ModelSpec out = spec;
  for (const auto& p : model_parameters()) {
    for (const auto& [name, value] : values) {
      if (name == p.name) p.set(out, value);
    }
  }
  (void)model_weights(out.vehicle, out.coefficients, out.options);
  return out;
}

PitchModel make_pitch_model(const ModelSpec& spec) {
  return PitchModel(make_source(spec), spec.vehicle, spec.coefficients, spec.options);
}

}  // namespace dipte
