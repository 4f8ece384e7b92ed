#include "dipte/rotation.hpp"

#include <cmath>
#include <limits>

#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"

namespace dipte {

double rotation_number(const Eigen::Matrix2d& hill_monodromy, const double half_turns[2]) {
  const double phi = 0.5 * hill_monodromy.trace();
  if (std::isnan(phi)) return std::numeric_limits<double>::quiet_NaN();
  double best = std::numeric_limits<double>::quiet_NaN(), best_distance = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 2; ++c) {
    const double turns = half_turns[c];
    if (std::isnan(turns)) continue;
    double candidate;
    if (std::abs(phi) >= 1) {
      // An integer of phi's parity: even for phi >= 1, odd for phi <= -1.
      const double parity = phi > 0 ? 0 : 1;
      candidate = parity + 2 * std::nearbyint((turns - parity) / 2);
    } else {
      // Phi_H is conjugate (orientation kept) to a rotation by omega in (0, 2 pi) with
      // cos omega = phi and sin omega of the sign of Phi_H(0, 1) (in the (beta', beta) plane,
      // where theta turns counterclockwise); rho = omega / pi modulo 2.
      double w = std::acos(phi) / pi;
      if (hill_monodromy(0, 1) < 0) w = 2 - w;
      candidate = w + 2 * std::nearbyint((turns - w) / 2);
    }
    const double distance = std::abs(turns - candidate);
    if (distance < best_distance) best = candidate, best_distance = distance;
  }
  return best;
}

long long rotation_band(double rotation_number) {
  // Beyond 2^52 half-turns a double no longer tells an integer from its neighbours.
  if (!(std::abs(rotation_number) < 0x1p52)) {
    throw SolverError("rotation number is " + format_value(rotation_number) + ": no band");
  }
  const double m = std::floor(rotation_number);
  return 2 * static_cast<long long>(m) + (rotation_number == m ? 0 : 1);
}

}  // namespace dipte
