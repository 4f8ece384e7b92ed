// An outside program using the installed package: the DiPTE orbit's period and perigee
// density, then the Floquet result and the C_ma stability margin of the design point
// (the README's C++ example).
#include <cstdio>
#include <memory>

#include <dipte/atmosphere.hpp>
#include <dipte/coefficient_source.hpp>
#include <dipte/floquet.hpp>
#include <dipte/margin.hpp>
#include <dipte/orbit.hpp>

int main() {
  const dipte::Orbit orbit = dipte::Orbit::from_altitudes_km(700, 200);
  const dipte::DensityProfile profile = dipte::DensityProfile::embedded("mean");
  const dipte::OrbitState perigee = orbit.state(orbit.period() / 2);
  std::printf("period %.2f s, e %.7f, perigee density %.4e kg/m^3\n", orbit.period(),
              orbit.eccentricity(), profile.density(perigee.altitude));

  auto source = std::make_shared<dipte::ExactSource>(orbit, profile);
  const dipte::PitchModel model(source, dipte::Vehicle{}, dipte::AeroCoefficients{-10, 0, -1.635},
                                dipte::Forcing::none);
  const dipte::FloquetResult r = dipte::floquet_fast(dipte::ModelSystem(model));
  const dipte::StabilityMargin m = dipte::stability_margin(model, "cma", 1.0, 40);
  std::printf("phi %.5f, C_ma boundary below %.5f\n", r.phi, m.below ? *m.below : 0.0);
  return 0;
}
