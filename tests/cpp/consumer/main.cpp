// Prints the DiPTE orbit's period and perigee density through the installed package.
#include <cstdio>

#include <dipte/atmosphere.hpp>
#include <dipte/orbit.hpp>

int main() {
  const dipte::Orbit orbit = dipte::Orbit::from_altitudes_km(700, 200);
  const dipte::DensityProfile profile = dipte::DensityProfile::embedded("mean");
  const dipte::OrbitState perigee = orbit.state(orbit.period() / 2);
  std::printf("period %.2f s, e %.7f, perigee density %.4e kg/m^3\n", orbit.period(),
              orbit.eccentricity(), profile.density(perigee.altitude));
  return 0;
}
