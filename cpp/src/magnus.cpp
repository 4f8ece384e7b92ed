#include "detail/magnus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "dipte/errors.hpp"

namespace dipte::detail {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;
constexpr double kNode1 = 0.5 - kSqrt3 / 6, kNode2 = 0.5 + kSqrt3 / 6;
// Below this |s| the 6-term series of C and S are exact to rounding: the first omitted
// terms are s^6 / 12! < 3e-21 and s^6 / 13! at |s| = 0.1. Step grids put s near theta^2
// (0.0025 at the default theta): a batch with a larger s takes the transcendental branch.
constexpr double kSeriesLimit = 0.1;

// C(s) = cosh(sqrt s) = sum s^k / (2k)!, S(s) = sinh(sqrt s) / sqrt s = sum s^k / (2k+1)!:
// the series in propagate_fixed below, the closed forms here.
inline void exact(double s, double& C, double& S) {
  if (s > 0) {
    const double r = std::sqrt(s);
    C = std::cosh(r), S = std::sinh(r) / r;
  } else if (s < 0) {
    const double r = std::sqrt(-s);
    C = std::cos(r), S = std::sin(r) / r;
  } else {
    C = 1, S = 1;
  }
}

}  // namespace

std::vector<double> design_steps(double period, const std::function<double(double)>& bound,
                                 double theta, int min_steps) {
  require_positive(period, "period T");
  require_positive(theta, "fast-path theta [rad per step]");
  if (min_steps < 4) throw InputError("fast path: min_steps must be >= 4, got " + std::to_string(min_steps));
  // Step density rho(t) = sqrt(bound(t)) / theta + min_steps / T, sampled finely enough to
  // see the perigee pass (where bound changes by orders of magnitude within minutes).
  constexpr int samples = 8192;
  std::vector<double> cumulative(samples + 1, 0.0);
  auto density = [&](double t) {
    const double b = bound(t);
    if (!std::isfinite(b) || b < 0) {
      throw InputError("fast path: the bound on |b(t)| is not finite and >= 0 at t = " + format_value(t));
    }
    return std::sqrt(b) / theta + min_steps / period;
  };
  double previous = density(0);
  const double dt = period / samples;
  for (int i = 1; i <= samples; ++i) {
    const double current = density(i * dt);
    // The maximum of the two ends: a conservative (never too few steps) quadrature.
    cumulative[i] = cumulative[i - 1] + dt * std::max(previous, current);
    previous = current;
  }
  const auto n = static_cast<long>(std::ceil(cumulative[samples]));
  if (n > 50'000'000) throw InputError("fast path: the step grid would need " + std::to_string(n) + " steps per period");
  // Invert the cumulative step count: node k at cumulative = k * total / n.
  std::vector<double> nodes(n + 1);
  nodes[0] = 0;
  nodes[n] = period;
  int j = 0;
  for (long k = 1; k < n; ++k) {
    const double target = cumulative[samples] * static_cast<double>(k) / static_cast<double>(n);
    while (cumulative[j + 1] < target) ++j;
    const double frac = (target - cumulative[j]) / (cumulative[j + 1] - cumulative[j]);
    nodes[k] = (j + frac) * dt;
  }
  std::vector<double> h(n);
  for (long k = 0; k < n; ++k) h[k] = nodes[k + 1] - nodes[k];
  return h;
}

MagnusTable tabulate(double period, const std::vector<double>& h, int functions,
                     const std::function<void(double, double*)>& basis) {
  if (functions < 1 || functions > 8) {
    throw InputError("fast path: 1 to 8 basis functions, got " + std::to_string(functions));
  }
  MagnusTable table;
  table.period = period;
  table.functions = functions;
  table.h = h;
  table.f.resize(2 * h.size() * functions);
  double t = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    basis(t + kNode1 * h[i], &table.f[(2 * i) * functions]);
    basis(t + kNode2 * h[i], &table.f[(2 * i + 1) * functions]);
    t += h[i];
  }
  return table;
}

std::vector<double> coarsen(const std::vector<double>& h) {
  std::vector<double> out;
  out.reserve(h.size() / 2 + 1);
  for (std::size_t i = 0; i < h.size(); i += 2) out.push_back(h[i] + (i + 1 < h.size() ? h[i + 1] : 0.0));
  return out;
}

namespace {

// The kernel for J basis functions (a compile-time constant). Lanes are Eigen fixed-size
// arrays, so every operation below is explicit SIMD (SSE2, AVX or AVX-512 per the build).
template <int J>
void propagate_fixed(const MagnusTable& table, int cells, const double* c, double* monodromy,
                     double* min_b) {
  constexpr int L = kLanes;
  using V = Eigen::Array<double, L, 1>;
  const int stride = table.functions;
  // Lanes past `cells` repeat the last cell; their results are discarded.
  V coef[J];
  for (int j = 0; j < J; ++j) {
    for (int l = 0; l < L; ++l) coef[j][l] = c[std::min(l, cells - 1) * J + j];
  }
  V x00 = V::Ones(), x01 = V::Zero(), x10 = V::Zero(), x11 = V::Ones();
  V lowest = V::Constant(std::numeric_limits<double>::infinity());
  const std::size_t steps = table.h.size();
  const double* f = table.f.data();
  V C, S;
  for (std::size_t i = 0; i < steps; ++i, f += 2 * stride) {
    const double h = table.h[i], kappa = kSqrt3 / 12 * h * h;
    V b1 = coef[0] * f[0], b2 = coef[0] * f[stride];
    for (int j = 1; j < J; ++j) {
      b1 += coef[j] * f[j];
      b2 += coef[j] * f[stride + j];
    }
    // Omega = [[p, h], [r, -p]], Omega^2 = (p^2 + h r) I.
    const V p = kappa * (b2 - b1);
    const V r = (-0.5 * h) * (b1 + b2);
    const V s = p * p + h * r;
    lowest = lowest.min(b1.min(b2));
    if (s.abs().maxCoeff() <= kSeriesLimit) {
      C = 1 + s * (1.0 / 2 + s * (1.0 / 24 + s * (1.0 / 720 + s * (1.0 / 40320 + s * (1.0 / 3628800)))));
      S = 1 + s * (1.0 / 6 + s * (1.0 / 120 + s * (1.0 / 5040 + s * (1.0 / 362880 + s * (1.0 / 39916800)))));
    } else {
      for (int l = 0; l < L; ++l) exact(s[l], C[l], S[l]);
    }
    // E = C I + S Omega; X <- E X.
    const V e00 = C + S * p, e01 = S * h, e10 = S * r, e11 = C - S * p;
    const V y00 = e00 * x00 + e01 * x10, y01 = e00 * x01 + e01 * x11;
    const V y10 = e10 * x00 + e11 * x10, y11 = e10 * x01 + e11 * x11;
    x00 = y00, x01 = y01, x10 = y10, x11 = y11;
  }
  for (int l = 0; l < cells; ++l) {
    monodromy[4 * l + 0] = x00[l];
    monodromy[4 * l + 1] = x01[l];
    monodromy[4 * l + 2] = x10[l];
    monodromy[4 * l + 3] = x11[l];
    min_b[l] = lowest[l];
  }
}

}  // namespace

void propagate(const MagnusTable& table, int functions, int cells, const double* c,
               double* monodromy, double* min_b) {
  if (functions < 1 || functions > table.functions) {
    throw InputError("fast path: b uses " + std::to_string(functions) + " of the table's " +
                     std::to_string(table.functions) + " functions");
  }
  switch (functions) {
    case 1: return propagate_fixed<1>(table, cells, c, monodromy, min_b);
    case 2: return propagate_fixed<2>(table, cells, c, monodromy, min_b);
    case 3: return propagate_fixed<3>(table, cells, c, monodromy, min_b);
    default: return propagate_fixed<4>(table, cells, c, monodromy, min_b);
  }
}

}  // namespace dipte::detail
