#pragma once
/// Lyapunov's sufficient condition and the paper's reduction of it (docs/model.md):
/// every solution of beta'' + b beta = 0 is bounded if b >= 0 on [0, T], b not
/// identically 0, and T int_0^T b dt <= 4. With b = -k + d'/2 - d^2/4 (docs/model.md),
///   int_0^T b dt = k0 + k1 C_ma + k2 w + k3 w^2,
///   k1 = -2 (A s / l) I1, k2 = (A s / 2) int (rho v)' dt, k3 = -(A s)^2 / 4 I2,
///   k0 = -3 sigma int (mu / r^3) cos 2 gamma dt (the gravity gradient; 0 without it),
///   I1 = int s rho v^2 dt, I2 = int s^2 rho^2 v^2 dt (s the density scale).
/// The integrals are those of the model's own basis functions, weighted by the model's own
/// weights. k2 = (A s / 2) [rho v]_0^T vanishes for any T-periodic model; the paper's
/// non-periodic fits make it non-zero.
#include <string>

#include "dipte/coefficient_source.hpp"
#include "dipte/model.hpp"

namespace dipte {

/// The integrals and coefficients by one quadrature rule.
struct LyapunovCoefficients {
  double I1;  ///< int s rho v^2 dt [kg/(m s)]
  double I2;  ///< int s^2 rho^2 v^2 dt [kg^2/(m^4 s)]
  double k0;  ///< [1/s]: the part of int b that C_ma and w do not move (gravity gradient)
  double k1;  ///< [1/s]: per unit C_ma
  double k2;  ///< [1/s]: per unit w
  double k3;  ///< [1/s]: per unit w^2
};

struct LyapunovReduction {
  LyapunovCoefficients trapezoid;  ///< periodic trapezoid on N uniform samples
  LyapunovCoefficients boole;      ///< composite Boole's rule on N + 1 points (N a multiple of 4)
  LyapunovCoefficients adaptive;   ///< adaptive Simpson to 1e-12 relative: the reference
  int samples;                     ///< N
  double period;                   ///< T [s]
  // At the given damping sum w and stiffness C_ma, from the adaptive coefficients:
  double damping_sum, cma;
  double hill_integral;            ///< int_0^T b dt [1/s]
  double lyapunov_number;          ///< T int_0^T b dt [-]: condition <= 4
  double min_hill;                 ///< min over a fine grid of b(t) [1/s^2]
  bool hypothesis_holds;           ///< min_hill >= 0 (the paper omits this hypothesis)
  bool admissible;                 ///< 0 < int b <= 4 / T (the paper's admissible set)
  bool lyapunov_stable;            ///< admissible and hypothesis_holds: bounded by Lyapunov
  double cma_low, cma_high;        ///< the admissible C_ma interval at this w: [cma_low, cma_high)
  double discriminant;             ///< Delta = k2^2 - 4 k3 (k1 C_ma - 4 / T)
  double w1, w2;                   ///< roots (-k2 +- sqrt(Delta)) / (2 k3) (nan if Delta < 0)
};

/// The reduction for the model's orbit, vehicle and coefficients (its w and C_ma).
/// samples: N for the trapezoid and Boole rules (a positive multiple of 4).
LyapunovReduction lyapunov_reduction(const PitchModel& model, int samples = 504);

}  // namespace dipte
