#include "dipte/elliptic.hpp"

#include <cmath>
#include <limits>

#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"  // pi

namespace dipte {
namespace {

void require_parameter(double m) {
  if (!(m >= 0 && m < 1)) {
    throw InputError("elliptic parameter m = k^2 must be in [0, 1), got " + format_value(m));
  }
}

// A&S 16.4: the AGM sequence a_n, c_n, then phi_N = 2^N a_N u and the descending
// recurrence phi_{n-1} = (phi_n + asin(c_n / a_n sin phi_n)) / 2.
Jacobi jacobi_reduced(double u, double m) {
  if (m == 0) return {std::sin(u), std::cos(u), 1.0};
  constexpr int max_steps = 16;  // the AGM converges quadratically: 8 steps suffice for m < 1 - 1e-15
  double a[max_steps + 1], c[max_steps + 1];
  a[0] = 1;
  c[0] = std::sqrt(m);
  double b = std::sqrt(1 - m);
  double two_n = 1;
  int n = 0;
  while (std::abs(c[n] / a[n]) > std::numeric_limits<double>::epsilon()) {
    if (n == max_steps) {
      throw ConvergenceError("Jacobi elliptic AGM did not converge for m = " + format_value(m));
    }
    const double an = a[n];
    ++n;
    c[n] = 0.5 * (an - b);
    a[n] = 0.5 * (an + b);
    b = std::sqrt(an * b);
    two_n *= 2;
  }
  double phi = two_n * a[n] * u, previous = phi;
  for (; n > 0; --n) {
    previous = phi;
    phi = 0.5 * (phi + std::asin(c[n] * std::sin(phi) / a[n]));
  }
  const double sn = std::sin(phi), cn = std::cos(phi);
  // dn = cn / cos(phi_1 - phi_0); where that ratio is ill-conditioned use
  // dn^2 = cn^2 + (1 - m) sn^2, a sum of non-negative terms (no cancellation near m = 1).
  const double denominator = std::cos(phi - previous);
  const double dn = std::abs(denominator) < 0.1 ? std::sqrt(cn * cn + (1 - m) * sn * sn)
                                                : cn / denominator;
  return {sn, cn, dn};
}

}  // namespace

double ellipk(double m) {
  require_parameter(m);
  double a = 1, b = std::sqrt(1 - m);
  for (int i = 0; i < 64 && std::abs(a - b) > 2 * std::numeric_limits<double>::epsilon() * a; ++i) {
    const double next = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = next;
  }
  return pi / (a + b);
}

Jacobi jacobi(double u, double m) {
  require_finite(u, "elliptic argument u");
  require_parameter(m);
  const double period = 4 * ellipk(m);
  return jacobi_reduced(u - period * std::round(u / period), m);
}

Jacobi jacobi_phase(double phase, double m, double quarter_period) {
  const double reduced = phase - std::round(phase);  // in [-1/2, 1/2]
  return jacobi_reduced(4 * quarter_period * reduced, m);
}

}  // namespace dipte
