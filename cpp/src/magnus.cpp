#include "detail/magnus.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "dipte/errors.hpp"

namespace dipte::detail {
namespace {

constexpr double kNode1 = 0.5 - kSqrt3 / 6, kNode2 = 0.5 + kSqrt3 / 6;

}  // namespace

std::vector<double> design_steps(double period, const std::function<double(double)>& bound,
                                 double theta, int min_steps, double max_steps) {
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
  // Checked as a double, before any integer conversion (theta = 1e-30 asks for 1e30 steps).
  const double wanted = std::ceil(cumulative[samples]);
  const double limit = std::min(5e7, max_steps);
  if (!(wanted <= limit)) {
    throw InputError("fast path: the step grid would need " + format_value(wanted) + " steps per period (at most " +
                     format_value(std::floor(limit)) +
                     (limit < 5e7 ? " within the memory limit" : "") + "; raise theta or lower min_steps)");
  }
  const auto n = static_cast<long>(wanted);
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

ErrorGrids error_grids(double period, const std::vector<double>& h, int functions,
                       const std::function<void(double, double*)>& basis) {
  const std::vector<double> h2 = coarsen(h);
  return {tabulate(period, h2, functions, basis), tabulate(period, coarsen(h2), functions, basis)};
}

double richardson_estimate(double phi_h, double phi_2h, double phi_4h) {
  return 2 * std::max(std::abs(phi_h - phi_2h), std::abs(phi_2h - phi_4h) / 16) / 15;
}

void estimate_errors(const ErrorGrids& grids, int functions, int cells, const double* c, const double* phi,
                     double* estimate) {
  double m2[kLanes * 4], m4[kLanes * 4], unused[kLanes];
  propagate(grids.coarse, functions, cells, c, m2, unused);
  propagate(grids.coarser, functions, cells, c, m4, unused);
  for (int k = 0; k < cells; ++k) {
    estimate[k] = richardson_estimate(phi[k], 0.5 * (m2[4 * k] + m2[4 * k + 3]), 0.5 * (m4[4 * k] + m4[4 * k + 3]));
  }
}

namespace {

Simd choose_simd() {
  const char* forced = std::getenv("DIPTE_SIMD");
  if (forced != nullptr && *forced != '\0') {
    for (Simd s : {Simd::baseline, Simd::avx2, Simd::avx512}) {
      if (std::strcmp(forced, simd_name(s)) != 0) continue;
      if (!simd_supported(s)) {
        throw InputError(std::string("DIPTE_SIMD=") + forced + ": not supported by this CPU or build");
      }
      return s;
    }
    throw InputError(std::string("DIPTE_SIMD=") + forced + ": expected baseline, avx2 or avx512");
  }
  for (Simd s : {Simd::avx512, Simd::avx2}) {
    if (simd_supported(s)) return s;
  }
  return Simd::baseline;
}

}  // namespace

const char* simd_name(Simd simd) {
  switch (simd) {
    case Simd::avx2: return "avx2";
    case Simd::avx512: return "avx512";
    default: return "baseline";
  }
}

bool simd_supported(Simd simd) {
#if defined(DIPTE_HAVE_X86_KERNELS)
  __builtin_cpu_init();
  if (simd == Simd::avx2) return __builtin_cpu_supports("avx2");
  if (simd == Simd::avx512) return __builtin_cpu_supports("avx512f");
#endif
  return simd == Simd::baseline;
}

Simd simd_in_use() {
  static const Simd chosen = choose_simd();  // thread-safe; retried if it threw
  return chosen;
}

namespace {

using Kernel = void (*)(const MagnusTable&, int, int, const double*, double*, double*);

Kernel kernel_for(Simd simd) {
#if defined(DIPTE_HAVE_X86_KERNELS)
  if (simd == Simd::avx512) return &propagate_avx512;
  if (simd == Simd::avx2) return &propagate_avx2;
#endif
  return &propagate_baseline;
}

void check_functions(const MagnusTable& table, int functions) {
  if (functions < 1 || functions > table.functions || functions > 4) {
    throw InputError("fast path: b uses " + std::to_string(functions) + " of the table's " +
                     std::to_string(table.functions) + " functions (at most 4)");
  }
}

}  // namespace

void propagate_with(Simd simd, const MagnusTable& table, int functions, int cells, const double* c,
                    double* monodromy, double* min_b) {
  check_functions(table, functions);
  if (!simd_supported(simd)) throw InputError(std::string("fast path: ") + simd_name(simd) + " is not supported here");
  kernel_for(simd)(table, functions, cells, c, monodromy, min_b);
}

void propagate(const MagnusTable& table, int functions, int cells, const double* c,
               double* monodromy, double* min_b) {
  // The CPU check is made once per process (simd_in_use), not once per batch of cells.
  static const Kernel kernel = kernel_for(simd_in_use());
  check_functions(table, functions);
  kernel(table, functions, cells, c, monodromy, min_b);
}

}  // namespace dipte::detail
