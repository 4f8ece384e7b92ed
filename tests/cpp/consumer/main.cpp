// An outside program using the installed package: the DiPTE orbit's period and perigee
// density, then the Floquet result of the design point with the gravity gradient, and the
// aerodynamics-only (paper's) result with its C_ma stability margin (the README's C++ example).
#include <cstdio>
#include <memory>

#include <dipte/atmosphere.hpp>
#include <dipte/coefficient_source.hpp>
#include <dipte/floquet.hpp>
#include <dipte/margin.hpp>
#include <dipte/model_spec.hpp>
#include <dipte/orbit.hpp>

int main() {
  const dipte::Orbit orbit = dipte::Orbit::from_altitudes_km(700, 200);
  const dipte::DensityProfile profile = dipte::DensityProfile::embedded("mean");
  const dipte::OrbitState perigee = orbit.state(orbit.period() / 2);
  std::printf("period %.2f s, e %.7f, perigee density %.4e kg/m^3\n", orbit.period(),
              orbit.eccentricity(), profile.density(perigee.altitude));

  dipte::ModelSpec spec;  // the DiPTE defaults: 700 x 200 km, 3U CubeSat, gravity gradient on
  spec.options.forcing = dipte::Forcing::none;
  const dipte::FloquetResult g = dipte::floquet_fast(dipte::ModelSystem(dipte::make_pitch_model(spec)));
  std::printf("with gravity gradient: phi %.5f (%s)\n", g.phi, dipte::to_string(g.hill.classification).c_str());

  auto source = std::make_shared<dipte::ExactSource>(orbit, profile);
  const dipte::PitchModel model(source, dipte::Vehicle{}, dipte::AeroCoefficients{-10, 0, -1.635},
                                dipte::ModelOptions{dipte::Forcing::none, false, /*gravity_gradient=*/false});
  const dipte::FloquetResult r = dipte::floquet_fast(dipte::ModelSystem(model));
  const dipte::StabilityMargin m = dipte::stability_margin(model, "cma", 1.0);
  std::printf("phi %.5f, C_ma boundary below %.5f\n", r.phi, m.below ? *m.below : 0.0);
  return 0;
}
