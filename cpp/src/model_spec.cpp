#include "dipte/model_spec.hpp"

#include "dipte/errors.hpp"

namespace dipte {

Orbit spec_orbit(const ModelSpec& spec) {
  return Orbit::from_altitudes_km(spec.apogee_km, spec.perigee_km)
      .with_orientation(spec.inclination_deg, spec.argument_of_perigee_deg);
}

std::shared_ptr<const CoefficientSource> make_source(const ModelSpec& spec) {
  if (spec.source == "exact") return std::make_shared<ExactSource>(spec_orbit(spec), spec.profile, spec.co_rotating);
  if (spec.source == "fit") return std::make_shared<FitSource>(spec_orbit(spec), spec.profile, spec.fit, spec.co_rotating);
  throw InputError("coefficient source must be 'exact' or 'fit', got '" + spec.source + "'");
}

PitchModel make_pitch_model(const ModelSpec& spec) {
  return PitchModel(make_source(spec), spec.vehicle, spec.coefficients, spec.options);
}

}  // namespace dipte
