// The fast path's inner loop (see detail/magnus.hpp), written once with GCC/Clang vector
// extensions and compiled once per instruction set by the files beside it (baseline,
// AVX2, AVX-512), which define DIPTE_KERNEL_NAME before including it. Everything here has
// internal linkage, so the per-ISA copies can never be mixed up by the linker (no ODR
// clash, unlike Eigen templates compiled with different flags). The kernel files are
// built with -ffp-contract=off and use only +, -, *, fused multiply-adds (explicit, one
// rounding: the hardware's where the ISA has it, std::fma otherwise) and comparisons in
// the same order, so every variant gives bit-identical results: the choice of ISA changes
// speed, not numbers.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#if defined(__AVX512F__) || defined(__FMA__)
#include <immintrin.h>
#endif

#include "detail/magnus.hpp"

namespace dipte::detail {
namespace {

// Below this |s| the 7-term series of C and S are exact to rounding: the first omitted
// terms are s^7 / 14! < 2e-17 and s^7 / 15! at |s| = 0.15, against C, S >= 0.92. Step grids
// put |s| near theta^2 (0.0225 at the default theta) and below: a lane with a larger |s|
// takes the transcendental branch.
constexpr double kSeriesLimit = 0.15;

// The batch of kLanes cells is propagated one vector of the instruction set's native width
// at a time (kLanes / kWidth passes over the steps): every quantity of a step is one
// register, so the step's ~60 operations stay in registers rather than spilling.
#if defined(__AVX512F__)
constexpr int kWidth = 8;
#elif defined(__AVX__)
constexpr int kWidth = 4;
#else
constexpr int kWidth = 2;
#endif
static_assert(kLanes % kWidth == 0, "kLanes must be a multiple of the vector width");
typedef double V __attribute__((vector_size(kWidth * sizeof(double))));

// Every lane x (not V{} + x, which costs a scalar addition per constant: 0 + x is not x for x = -0).
inline V splat(double x) {
  V r;
  for (int l = 0; l < kWidth; ++l) r[l] = x;
  return r;
}
// a * b + c with one rounding, per lane.
inline V fmadd(V a, V b, V c) {
#if defined(__AVX512F__)
  return (V)_mm512_fmadd_pd((__m512d)a, (__m512d)b, (__m512d)c);
#elif defined(__AVX__) && defined(__FMA__)
  return (V)_mm256_fmadd_pd((__m256d)a, (__m256d)b, (__m256d)c);
#else
  V r;
  for (int l = 0; l < kWidth; ++l) r[l] = std::fma(a[l], b[l], c[l]);
  return r;
#endif
}
inline V fmadd(V a, double b, V c) { return fmadd(a, splat(b), c); }
inline V fmadd(V a, double b, double c) { return fmadd(a, splat(b), splat(c)); }
inline V fmadd(V a, V b, double c) { return fmadd(a, b, splat(c)); }
// a < b ? a : b and a > b ? a : b per lane (the second operand when either is NaN).
inline V min_of(V a, V b) { return a < b ? a : b; }
inline V max_of(V a, V b) { return a > b ? a : b; }
inline V magnitude(V a) { return a < 0 ? -a : a; }

// C(s) = cosh(sqrt s) = sum s^k / (2k)!, S(s) = sinh(sqrt s) / sqrt s = sum s^k / (2k+1)!:
// the series in the loop below, the closed forms here.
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

// One pass over the steps for kWidth cells with the weights coef[j]. Unguarded: always the
// series, while the largest |s| per lane is tracked; false is returned when that exceeded
// the limit, and the caller reruns guarded. Guarded: a lane whose |s| exceeds the limit at
// a step takes the closed forms there. Each lane's arithmetic depends on that lane alone,
// so a cell's bits depend neither on its neighbours in the batch nor on the vector width.
template <int J, bool Guarded>
bool propagate_pass(const MagnusTable& table, const V* coef, V x[4], V& lowest) {
  const int stride = table.functions;
  V x00 = splat(1.0), x01 = splat(0.0), x10 = splat(0.0), x11 = splat(1.0);
  V low = splat(std::numeric_limits<double>::infinity()), largest = splat(0.0);
  const std::size_t steps = table.h.size();
  const double* f = table.f.data();
  for (std::size_t i = 0; i < steps; ++i, f += kNodes * stride) {
    const double h = table.h[i];
    V b1 = coef[0] * f[0], b2 = coef[0] * f[stride], b3 = coef[0] * f[2 * stride];
    for (int j = 1; j < J; ++j) {
      b1 = fmadd(coef[j], f[j], b1);
      b2 = fmadd(coef[j], f[stride + j], b2);
      b3 = fmadd(coef[j], f[2 * stride + j], b3);
    }
    // A traceless 2x2 matrix as (p, q, r) = [[p, q], [r, -p]]. Every A_g = (0, 1, -b_g), so
    // alpha_1 = (0, h, r1) and alpha_2, alpha_3 = (0, 0, r2), (0, 0, r3); with the
    // commutator [(p, q, r), (p', q', r')] = (q r' - q' r, 2 (p q' - p' q), 2 (r p' - r' p))
    // the scheme's Omega (detail/magnus.hpp) reduces, in the dimensionless R_k = h r_k, to
    //   p = R2 (-1/12 + R1 / 180 + R3 / 7200),
    //   q / h = 1 - R3 / 180 + R2^2 / 3600,
    //   r h = R1 + R3 / 12 + R1 R3 / 180 + R3^2 / 3600 - R2^2 / 120 + R1 R2^2 / 3600,
    // so that only h^2 and 1 / h depend on the step.
    const double hh = h * h, inverse = 1 / h;
    const V R1 = (-hh) * b2;
    const V R2 = (hh * (-kSqrt15 / 3)) * (b3 - b1);
    const V R3 = (hh * (-10.0 / 3)) * fmadd(b2, -2.0, b3 + b1);
    const V R2sq = R2 * R2;
    const V p = R2 * fmadd(R3, 1.0 / 7200, fmadd(R1, 1.0 / 180, -1.0 / 12));
    const V qh = fmadd(R2sq, 1.0 / 3600, fmadd(R3, -1.0 / 180, 1.0));
    const V rh = fmadd(R3, fmadd(R3, 1.0 / 3600, fmadd(R1, 1.0 / 180, 1.0 / 12)), R1 + R2sq * fmadd(R1, 1.0 / 3600, -1.0 / 120));
    const V s = fmadd(p, p, qh * rh);
    low = min_of(min_of(min_of(b1, b2), b3), low);
    // Horner's scheme, one fused multiply-add per term.
    V C = fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, splat(1.0 / 479001600), 1.0 / 3628800), 1.0 / 40320), 1.0 / 720), 1.0 / 24), 1.0 / 2), 1.0);
    V S = fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, splat(1.0 / 6227020800.0), 1.0 / 39916800), 1.0 / 362880), 1.0 / 5040), 1.0 / 120), 1.0 / 6), 1.0);
    if (Guarded) {
      for (int l = 0; l < kWidth; ++l) {
        // Not NaN either: a NaN s stays on the series (NaN), as in the unguarded pass.
        if (!(std::fabs(s[l]) > kSeriesLimit)) continue;
        double Cl, Sl;
        exact(s[l], Cl, Sl);
        C[l] = Cl, S[l] = Sl;
      }
    } else {
      largest = max_of(magnitude(s), largest);
    }
    // E = C I + S Omega; X <- E X.
    const V Sp = S * p;  // e00 = C + S p and e11 = C - S p from one product: exact negation
    const V e00 = C + Sp, e01 = (S * qh) * h, e10 = (S * rh) * inverse, e11 = C - Sp;
    const V y00 = fmadd(e00, x00, e01 * x10), y01 = fmadd(e00, x01, e01 * x11);
    const V y10 = fmadd(e10, x00, e11 * x10), y11 = fmadd(e10, x01, e11 * x11);
    x00 = y00, x01 = y01, x10 = y10, x11 = y11;
  }
  if (!Guarded) {
    for (int l = 0; l < kWidth; ++l) {
      if (!(largest[l] <= kSeriesLimit)) return false;
    }
  }
  x[0] = x00, x[1] = x01, x[2] = x10, x[3] = x11;
  lowest = low;
  return true;
}

template <int J>
void propagate_fixed(const MagnusTable& table, int cells, const double* c, double* monodromy,
                     double* min_b) {
  for (int first = 0; first < cells; first += kWidth) {
    // Lanes past `cells` repeat the last cell; their results are discarded.
    V coef[J] = {};
    for (int j = 0; j < J; ++j) {
      for (int l = 0; l < kWidth; ++l) coef[j][l] = c[std::min(first + l, cells - 1) * J + j];
    }
    V x[4], lowest;
    if (!propagate_pass<J, false>(table, coef, x, lowest)) propagate_pass<J, true>(table, coef, x, lowest);
    for (int l = 0; l < kWidth && first + l < cells; ++l) {
      for (int e = 0; e < 4; ++e) monodromy[4 * (first + l) + e] = x[e][l];
      min_b[first + l] = lowest[l];
    }
  }
}

}  // namespace

void DIPTE_KERNEL_NAME(const MagnusTable& table, int functions, int cells, const double* c,
                       double* monodromy, double* min_b) {
  switch (functions) {
    case 1: return propagate_fixed<1>(table, cells, c, monodromy, min_b);
    case 2: return propagate_fixed<2>(table, cells, c, monodromy, min_b);
    case 3: return propagate_fixed<3>(table, cells, c, monodromy, min_b);
    default: return propagate_fixed<4>(table, cells, c, monodromy, min_b);
  }
}

}  // namespace dipte::detail
