#include "detail/magnus.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "dipte/errors.hpp"

namespace dipte::detail {

StepGrid design_steps(double period, int functions, const std::function<void(double, double*)>& basis,
                                 const double* bound, const StepRule& rule, double max_steps,
                                 const std::vector<double>& breakpoints) {
  require_positive(period, "period T");
  require_positive(rule.theta, "fast-path theta [rad per step]");
  if (rule.min_steps < 4) throw InputError("fast path: min_steps must be >= 4, got " + std::to_string(rule.min_steps));
  // Steps per unit time: the phase advance h sqrt(B) <= theta with B(t) = sum_j bound_j |f_j(t)|
  // >= |b(t)|, and min_steps per period. (With the fourth-order scheme this one replaced, a
  // grid that equidistributed the measured local error, h^5 |b''| / 360, was less accurate
  // for the same steps: over a period the leading local errors of a slowly varying grid
  // largely cancel. Not retried at sixth order.) The density is sampled at `samples` + 1
  // times t_i = i dt: 1024 first, then doubled (the previous samples kept) until there are
  // 16 per step on average or 8192, finely enough to see the perigee pass (where the
  // coefficients change by orders of magnitude within minutes) and to place the steps.
  // Sampling is the fixed cost of a chart: 8192 always was 0.3 ms of a 41 x 21 Mathieu
  // chart's 1.2 ms.
  const int J = functions;
  int samples = 1024;
  double dt = period / samples;
  std::vector<double> f, B, cumulative;
  auto density = [&](int i) { return std::sqrt(B[i]) / rule.theta + rule.min_steps / period; };
  auto bound_at = [&](int i) {
    double b = 0;
    for (int j = 0; j < J; ++j) b += std::abs(bound[j]) * std::abs(f[i * J + j]);
    if (!std::isfinite(b)) {
      throw InputError("fast path: the coefficients are not finite at t = " + format_value(i * dt));
    }
    return b;
  };
  for (;;) {
    const std::size_t n = static_cast<std::size_t>(samples) + 1;
    if (f.empty()) {
      f.resize(n * J);
      for (int i = 0; i < samples + 1; ++i) basis(i * dt, &f[i * J]);
    } else {  // the previous samples are the even ones now
      std::vector<double> finer(n * J);
      for (int i = 0; i < samples + 1; ++i) {
        if (i % 2 == 0) {
          std::copy_n(&f[(i / 2) * J], J, &finer[i * J]);
        } else {
          basis(i * dt, &finer[i * J]);
        }
      }
      f.swap(finer);
    }
    B.resize(n);
    for (int i = 0; i <= samples; ++i) B[i] = bound_at(i);
    cumulative.assign(n, 0.0);
    double previous = density(0);
    for (int i = 1; i <= samples; ++i) {
      const double current = density(i);
      // The maximum of the two ends: a conservative (never too few steps) quadrature.
      cumulative[i] = cumulative[i - 1] + dt * std::max(previous, current);
      previous = current;
    }
    if (samples >= 8192 || !(samples < 16 * cumulative[samples])) break;
    samples *= 2;
    dt = period / samples;
  }
  // The pieces between breakpoints (one piece, [0, T], without any), each with an even
  // number of steps: then the 2h grid of the error estimate merges pairs within pieces and
  // sees every step. (With a piece's odd last
  // step left alone, that step's error is the same on both grids and invisible to the
  // estimate: measured with the fourth-order scheme this one replaced, 9.5x underestimates
  // on the DiPTE model, where many pieces between 2-km profile nodes get one or two steps.)
  std::vector<double> ends{0.0};
  for (double t : breakpoints) {
    if (t > 0) ends.push_back(t);
  }
  ends.push_back(period);
  // The cumulative count at any time: linear between the samples, as it is inverted below.
  auto count_at = [&](double t) {
    if (t <= 0) return 0.0;
    if (t >= period) return cumulative[samples];
    const double x = std::min(t / dt, double(samples));
    const int j = std::min(static_cast<int>(x), samples - 1);
    return cumulative[j] + (x - j) * (cumulative[j + 1] - cumulative[j]);
  };
  std::vector<double> steps(ends.size() - 1);
  double wanted = 0;  // checked as a double, before any integer conversion (theta = 1e-30 asks for 1e30 steps)
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    constexpr double quantum = 2;
    steps[k] = quantum * std::max(1.0, std::ceil((count_at(ends[k + 1]) - count_at(ends[k])) / quantum));
    wanted += steps[k];
  }
  const double limit = std::min(5e7, max_steps);
  if (!(wanted <= limit)) {
    throw InputError("fast path: the step grid would need " + format_value(wanted) + " steps per period (at most " +
                     format_value(std::floor(limit)) +
                     (limit < 5e7 ? " within the memory limit" : "") + "; raise theta or lower min_steps)");
  }
  // Invert the cumulative step count within each piece: node i of a piece of n steps at
  // count(start) + i (count(end) - count(start)) / n.
  std::vector<double> nodes{0.0};
  nodes.reserve(static_cast<std::size_t>(wanted) + 1);
  StepGrid grid;
  grid.ends_piece.assign(static_cast<std::size_t>(wanted), 0);
  int j = 0;
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    const auto n = static_cast<long>(steps[k]);
    const double c0 = count_at(ends[k]), c1 = count_at(ends[k + 1]);
    for (long i = 1; i < n; ++i) {
      const double target = c0 + (c1 - c0) * static_cast<double>(i) / static_cast<double>(n);
      while (j + 1 < samples && cumulative[j + 1] < target) ++j;
      const double frac = (target - cumulative[j]) / (cumulative[j + 1] - cumulative[j]);
      nodes.push_back((j + frac) * dt);
    }
    nodes.push_back(ends[k + 1]);
    grid.ends_piece[nodes.size() - 2] = 1;
  }
  grid.h.resize(nodes.size() - 1);
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) grid.h[k] = nodes[k + 1] - nodes[k];
  return grid;
}

namespace {

// 5-point Gauss-Legendre on [-1, 1] (exact to degree 9): the moments of each piece of a step.
constexpr double kGaussX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
constexpr double kGaussW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                               0.2369268850561891};

}  // namespace

MagnusTable tabulate(double period, const std::vector<double>& h, int functions,
                     const std::function<void(double, double*)>& basis, const std::vector<double>& breakpoints) {
  if (functions < 1 || functions > 8) {
    throw InputError("fast path: 1 to 8 basis functions, got " + std::to_string(functions));
  }
  const int J = functions;
  MagnusTable table;
  table.period = period;
  table.functions = J;
  table.h = h;
  table.inverse_h.resize(h.size());
  table.g.resize(kNodes * h.size() * J);
  table.integral.assign(J, 0.0);
  std::size_t next = 0;  // the first breakpoint not before the step's start
  double t0 = 0;
  double values[8];
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double t1 = i + 1 == h.size() ? period : t0 + h[i];
    const double half = 0.5 * (t1 - t0);
    // mu_k = (1 / h) int f P_k(tau) dt, tau = (t - mid) / half (mid the step's midpoint), piece by piece.
    double mu[3][8] = {};
    while (next < breakpoints.size() && breakpoints[next] <= t0) ++next;
    double a = t0;
    for (std::size_t k = next;; ++k) {
      const double b = k < breakpoints.size() && breakpoints[k] < t1 ? breakpoints[k] : t1;
      // tau from the piece's offset within the step, not from t - mid, which would cancel
      // (t ~ T, half ~ T / steps): a piece that is the whole step gets tau = x exactly. (A
      // breakpoint that is a node may miss t1, summed from the h, by an ulp: a sliver piece
      // of a few ulps, harmless.)
      const double m = 0.5 * (a + b), r = 0.5 * (b - a);
      const double shift = 0.5 * ((a - t0) + (b - t1)) / half, scale = r / half;
      for (int q = 0; q < 5; ++q) {
        const double t = m + r * kGaussX[q], tau = shift + scale * kGaussX[q];
        const double w = kGaussW[q] * r / (t1 - t0), p2 = 1.5 * tau * tau - 0.5;
        basis(t, values);
        for (int j = 0; j < J; ++j) {
          mu[0][j] += w * values[j];
          mu[1][j] += w * tau * values[j];
          mu[2][j] += w * p2 * values[j];
        }
      }
      if (b == t1) break;
      a = b;
    }
    // The projection sum_k (2k + 1) mu_k P_k has, at the nodes tau = -+sqrt(3/5), 0, the values
    // b_1,3 = mu_0 -+ 3 sqrt(3/5) mu_1 + 2 mu_2 and b_2 = mu_0 - 5 mu_2 / 2; the scheme's
    // R_1 = -h^2 b_2, R_2 = -(sqrt(15) / 3) h^2 (b_3 - b_1), R_3 = -(10 / 3) h^2 (b_3 - 2 b_2 + b_1)
    // are then the moments times constants, without the cancellation of the differences.
    const double hh = h[i] * h[i];
    table.inverse_h[i] = 1 / h[i];
    double* g = &table.g[kNodes * i * J];
    for (int j = 0; j < J; ++j) {
      g[j] = -hh * (mu[0][j] - 2.5 * mu[2][j]);
      g[J + j] = -6 * hh * mu[1][j];
      g[2 * J + j] = -30 * hh * mu[2][j];
      table.integral[j] += h[i] * mu[0][j];
    }
    t0 = t1;
  }
  return table;
}

StepGrid coarsen(const StepGrid& grid) {
  const std::vector<double>& h = grid.h;
  StepGrid out;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (!grid.ends_piece[i] && i + 1 < h.size()) {  // a pair within one piece
      out.h.push_back(h[i] + h[i + 1]);
      ++i;
    } else {  // an odd last step of a piece (none on a grid of design_steps: even counts) stays alone
      out.h.push_back(h[i]);
    }
    out.ends_piece.push_back(grid.ends_piece[i]);
  }
  return out;
}

ErrorGrids error_grids(double period, const StepGrid& grid, int functions,
                       const std::function<void(double, double*)>& basis, const std::vector<double>& breakpoints) {
  return {tabulate(period, coarsen(grid).h, functions, basis, breakpoints)};
}

double richardson_estimate(double phi_h, double phi_2h, double rounding) {
  return 2 * std::abs(phi_h - phi_2h) / 63 + rounding;
}

double rounding_floor(std::size_t steps, const double* monodromy) {
  double largest = 0;
  for (int i = 0; i < 4; ++i) largest = std::max(largest, std::abs(monodromy[i]));
  return static_cast<double>(steps) * 0x1p-53 * largest;
}

void extrapolate(const ErrorGrids& grids, int functions, int cells, const double* c, double* monodromy,
                 std::size_t steps, double* estimate) {
  double m2[kLanes * 4];
  propagate(grids.coarse, functions, cells, c, m2, nullptr, nullptr);
  for (int k = 0; k < cells; ++k) {
    double* m = monodromy + 4 * k;
    const double* coarse = m2 + 4 * k;
    estimate[k] = richardson_estimate(0.5 * (m[0] + m[3]), 0.5 * (coarse[0] + coarse[3]), rounding_floor(steps, m));
    // An overflowed propagator (+-inf, nan) stays as it was: inf - inf would lose its sign.
    bool finite = true;
    for (int e = 0; e < 4; ++e) finite = finite && std::isfinite(m[e]) && std::isfinite(coarse[e]);
    if (!finite) continue;
    for (int e = 0; e < 4; ++e) m[e] += (m[e] - coarse[e]) / 63;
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
  if (simd == Simd::avx2) return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (simd == Simd::avx512) return __builtin_cpu_supports("avx512f");
#endif
  return simd == Simd::baseline;
}

Simd simd_in_use() {
  static const Simd chosen = choose_simd();  // thread-safe; retried if it threw
  return chosen;
}

namespace {

using Kernel = void (*)(const MagnusTable&, int, int, const double*, double*, bool*, double*);

Kernel kernel_for(Simd simd) {
#if defined(DIPTE_HAVE_X86_KERNELS)
  if (simd == Simd::avx512) return &propagate_avx512;
  if (simd == Simd::avx2) return &propagate_avx2;
#endif
  return &propagate_baseline;
}

void check_functions(const MagnusTable& table, int functions, const bool* nonnegative, const double* zeros) {
  if (functions < 1 || functions > table.functions || functions > 4) {
    throw InputError("fast path: b uses " + std::to_string(functions) + " of the table's " +
                     std::to_string(table.functions) + " functions (at most 4)");
  }
  if ((nonnegative == nullptr) != (zeros == nullptr)) {
    throw std::logic_error("fast path: the fine pass's outputs (signs and zeros) are asked for together");
  }
}

}  // namespace

void propagate_with(Simd simd, const MagnusTable& table, int functions, int cells, const double* c,
                    double* monodromy, bool* nonnegative, double* zeros) {
  check_functions(table, functions, nonnegative, zeros);
  if (!simd_supported(simd)) throw InputError(std::string("fast path: ") + simd_name(simd) + " is not supported here");
  kernel_for(simd)(table, functions, cells, c, monodromy, nonnegative, zeros);
}

void propagate(const MagnusTable& table, int functions, int cells, const double* c,
               double* monodromy, bool* nonnegative, double* zeros) {
  // The CPU check is made once per process (simd_in_use), not once per batch of cells.
  static const Kernel kernel = kernel_for(simd_in_use());
  check_functions(table, functions, nonnegative, zeros);
  kernel(table, functions, cells, c, monodromy, nonnegative, zeros);
}

}  // namespace dipte::detail
