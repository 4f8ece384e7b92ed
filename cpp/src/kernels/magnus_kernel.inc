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
#include <cstring>
#include <limits>
#if defined(__AVX512F__) || defined(__FMA__)
#include <immintrin.h>
#endif

#include "detail/magnus.hpp"

namespace dipte::detail {
namespace {

// Below this |s| the 8-term series of C and S are exact to rounding: the first omitted
// terms are s^8 / 16! < 3.2e-17 and s^8 / 17! at |s| = 0.4, against C, S >= 0.8. Step grids
// put |s| near theta^2 and below, and the error estimate's 2h grid near (2 theta)^2: 0.25 at
// the default theta 0.25. A lane with a larger |s| takes the transcendental branch, which
// costs a rerun of the batch's pass with scalar sin and cos (with 7 terms and a limit of
// 0.15, the 2h pass at the defaults took it and cost as much as the h pass).
constexpr double kSeriesLimit = 0.4;

// A batch of kLanes cells is propagated kPack native vectors at a time, in lockstep: each
// operation is issued for every vector of the pack before the next, so the out-of-order
// core sees kPack independent dependency chains. A step's chain (table -> R -> s -> C, S ->
// E -> X) is about 60 cycles deep, and with one vector the core's window holds too few
// steps to hide it: measured on AVX2 (Zen 3), 6.1 ns per cell and step with one vector,
// 4.7 with two. More than two would spill most of the step's values to the stack.
#if defined(__AVX512F__)
constexpr int kWidth = 8;
#elif defined(__AVX__)
constexpr int kWidth = 4;
#else
constexpr int kWidth = 2;
#endif
static_assert(kLanes % kWidth == 0, "kLanes must be a multiple of the vector width");
typedef double V __attribute__((vector_size(kWidth * sizeof(double))));
constexpr int kPack = kLanes / kWidth >= 2 ? 2 : 1;
constexpr int kPass = kPack * kWidth;  // cells per pass over the steps
static_assert(kLanes % kPass == 0, "kLanes must be a multiple of the pack's lanes");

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
// a < b ? a : b and a > b ? a : b per lane (the second operand when either is NaN).
inline V min_of(V a, V b) { return a < b ? a : b; }
inline V max_of(V a, V b) { return a > b ? a : b; }

// kPack vectors, every operation applied to each (scalar operands broadcast once).
struct Pack {
  V v[kPack];
  // Lane access by value (Clang binds no reference to a vector element).
  double operator[](int l) const { return v[l / kWidth][l % kWidth]; }
  void set(int l, double x) { v[l / kWidth][l % kWidth] = x; }
};
inline Pack all(double x) {
  Pack r;
  const V s = splat(x);
  for (int k = 0; k < kPack; ++k) r.v[k] = s;
  return r;
}
#define DIPTE_PACK_OP(op)                                               \
  inline Pack operator op(const Pack& a, const Pack& b) {               \
    Pack r;                                                             \
    for (int k = 0; k < kPack; ++k) r.v[k] = a.v[k] op b.v[k];          \
    return r;                                                           \
  }                                                                     \
  inline Pack operator op(const Pack& a, double b) { return a op all(b); } \
  inline Pack operator op(double a, const Pack& b) { return all(a) op b; }
DIPTE_PACK_OP(+)
DIPTE_PACK_OP(-)
DIPTE_PACK_OP(*)
#undef DIPTE_PACK_OP
inline Pack fmadd(const Pack& a, const Pack& b, const Pack& c) {
  Pack r;
  for (int k = 0; k < kPack; ++k) r.v[k] = fmadd(a.v[k], b.v[k], c.v[k]);
  return r;
}
inline Pack fmadd(const Pack& a, double b, const Pack& c) { return fmadd(a, all(b), c); }
inline Pack fmadd(const Pack& a, double b, double c) { return fmadd(a, all(b), all(c)); }
inline Pack fmadd(const Pack& a, const Pack& b, double c) { return fmadd(a, b, all(c)); }
inline Pack min_of(const Pack& a, const Pack& b) {
  Pack r;
  for (int k = 0; k < kPack; ++k) r.v[k] = min_of(a.v[k], b.v[k]);
  return r;
}
inline Pack max_of(const Pack& a, const Pack& b) {
  Pack r;
  for (int k = 0; k < kPack; ++k) r.v[k] = max_of(a.v[k], b.v[k]);
  return r;
}
// Per-lane counters, as unsigned integers of the vectors' width.
typedef unsigned long long U __attribute__((vector_size(kWidth * sizeof(double))));
struct Counts {
  U v[kPack];
};
// count + 1 in the lanes where the sign bits of `before` and `after` differ: a zero of beta
// crossed within the step (-0 counts as negative, +0 as positive: one rule for every step).
// Three integer operations a vector: the xor of the bit patterns, its sign bit, the sum.
inline void count_crossing(Counts& count, const Pack& before, const Pack& after) {
  for (int k = 0; k < kPack; ++k) count.v[k] += ((U)before.v[k] ^ (U)after.v[k]) >> 63;
}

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

// sum_j coef[j] g[j] (R_k of a step from the table's row g), as a tree rather than a chain.
template <int J>
inline Pack weighted(const Pack* coef, const double* g) {
  if constexpr (J == 1) return coef[0] * g[0];
  if constexpr (J == 2) return fmadd(coef[1], g[1], coef[0] * g[0]);
  if constexpr (J == 3) return fmadd(coef[1], g[1], coef[0] * g[0]) + coef[2] * g[2];
  if constexpr (J == 4) return fmadd(coef[1], g[1], coef[0] * g[0]) + fmadd(coef[3], g[3], coef[2] * g[2]);
}

// One pass over the steps for kPass cells with the weights coef[j]. Unguarded: always the
// series, while the range of s per lane is tracked; false is returned when it left
// [-limit, limit], and the caller reruns guarded. Guarded: a lane whose |s| exceeds the
// limit at a step takes the closed forms there. Each lane's arithmetic depends on that lane
// alone, so a cell's bits depend neither on its neighbours in the batch nor on the vector
// width. Signs (the fine pass): also track whether -h^2 b <= 0 (b >= 0) at every Gauss
// node, and count the sign changes of beta in each column of X (the solutions from
// (beta, beta') = (1, 0) and (0, 1)): the zeros of beta crossed, which the lifted rotation
// number needs (docs/model.md, "Rotation number"). A zero of a solution of Hill's equation
// is always crossed forwards (the Prufer angle's rate is 1 there), and a step turns a vector
// by less than pi, so a step changes the sign at most once and every change is one zero.
template <int J, bool Guarded, bool Signs>
bool propagate_pass(const MagnusTable& table, const Pack* coef, Pack x[4], Pack& highest, Pack zeros[2]) {
  const int stride = table.functions;
  Pack x00 = all(1.0), x01 = all(0.0), x10 = all(0.0), x11 = all(1.0);
  Pack high = all(-std::numeric_limits<double>::infinity());
  Pack s_low = all(0.0), s_high = all(0.0);
  Counts zeros0{}, zeros1{};
  const std::size_t steps = table.h.size();
  const double* g = table.g.data();
  for (std::size_t i = 0; i < steps; ++i, g += kNodes * stride) {
    // A traceless 2x2 matrix as (p, q, r) = [[p, q], [r, -p]]. Every A_n = (0, 1, -b_n) at
    // the Gauss nodes n, so alpha_1 = (0, h, r1) and alpha_2, alpha_3 = (0, 0, r2), (0, 0, r3);
    // with the commutator [(p, q, r), (p', q', r')] = (q r' - q' r, 2 (p q' - p' q), 2 (r p' - r' p))
    // the scheme's Omega (detail/magnus.hpp) reduces, in the dimensionless R_k = h r_k, to
    //   p = R2 (-1/12 + R1 / 180 + R3 / 7200),
    //   q / h = 1 - R3 / 180 + R2^2 / 3600,
    //   r h = R1 + R3 / 12 + R1 R3 / 180 + R3^2 / 3600 - R2^2 / 120 + R1 R2^2 / 3600,
    // and R_1..R_3 are linear in the weights: the table holds them per unit weight.
    const Pack R1 = weighted<J>(coef, g), R2 = weighted<J>(coef, g + stride),
               R3 = weighted<J>(coef, g + 2 * stride);
    const Pack R2sq = R2 * R2;
    const Pack p = R2 * fmadd(R3, 1.0 / 7200, fmadd(R1, 1.0 / 180, -1.0 / 12));
    const Pack qh = fmadd(R2sq, 1.0 / 3600, fmadd(R3, -1.0 / 180, 1.0));
    const Pack rh = fmadd(R3, fmadd(R3, 1.0 / 3600, fmadd(R1, 1.0 / 180, 1.0 / 12)),
                          R1 + R2sq * fmadd(R1, 1.0 / 3600, -1.0 / 120));
    const Pack s = fmadd(p, p, qh * rh);
    if (Signs) {
      // -h^2 b at the nodes: R1 + 3 R3 / 20 -+ (sqrt(15) / 10) R2 and R1 (the middle one).
      const Pack u = fmadd(R3, 0.15, R1), v = R2 * (kSqrt15 / 10);
      high = max_of(max_of(max_of(u - v, u + v), R1), high);
    }
    // Horner's scheme, one fused multiply-add per term.
    Pack C = fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, all(1.0 / 87178291200.0), 1.0 / 479001600), 1.0 / 3628800), 1.0 / 40320), 1.0 / 720), 1.0 / 24), 1.0 / 2), 1.0);
    Pack S = fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, all(1.0 / 1307674368000.0), 1.0 / 6227020800.0), 1.0 / 39916800), 1.0 / 362880), 1.0 / 5040), 1.0 / 120), 1.0 / 6), 1.0);
    if (Guarded) {
      for (int l = 0; l < kPass; ++l) {
        // Not NaN either: a NaN s stays on the series (NaN), as in the unguarded pass.
        if (!(std::fabs(s[l]) > kSeriesLimit)) continue;
        double Cl, Sl;
        exact(s[l], Cl, Sl);
        C.set(l, Cl), S.set(l, Sl);
      }
    } else {
      s_low = min_of(s, s_low), s_high = max_of(s, s_high);
    }
    // E = C I + S Omega; X <- E X.
    const Pack Sp = S * p;  // e00 = C + S p and e11 = C - S p from one product: exact negation
    const Pack e00 = C + Sp, e01 = (S * qh) * table.h[i], e10 = (S * rh) * table.inverse_h[i], e11 = C - Sp;
    const Pack y00 = fmadd(e00, x00, e01 * x10), y01 = fmadd(e00, x01, e01 * x11);
    const Pack y10 = fmadd(e10, x00, e11 * x10), y11 = fmadd(e10, x01, e11 * x11);
    if (Signs) count_crossing(zeros0, x00, y00), count_crossing(zeros1, x01, y01);
    x00 = y00, x01 = y01, x10 = y10, x11 = y11;
  }
  if (!Guarded) {
    for (int l = 0; l < kPass; ++l) {
      if (!(s_low[l] >= -kSeriesLimit && s_high[l] <= kSeriesLimit)) return false;
    }
  }
  x[0] = x00, x[1] = x01, x[2] = x10, x[3] = x11;
  highest = high;
  for (int l = 0; l < kPass; ++l) {
    zeros[0].set(l, static_cast<double>(zeros0.v[l / kWidth][l % kWidth]));
    zeros[1].set(l, static_cast<double>(zeros1.v[l / kWidth][l % kWidth]));
  }
  return true;
}

template <int J, bool Signs>
void propagate_fixed(const MagnusTable& table, int cells, const double* c, double* monodromy, bool* nonnegative,
                     double* zeros) {
  for (int first = 0; first < cells; first += kPass) {
    // Lanes past `cells` repeat the last cell; their results are discarded.
    Pack coef[J];
    for (int j = 0; j < J; ++j) {
      double lanes[kPass];
      for (int l = 0; l < kPass; ++l) lanes[l] = c[std::min(first + l, cells - 1) * J + j];
      static_assert(sizeof(Pack) == sizeof lanes, "a Pack is kPass doubles");
      std::memcpy(&coef[j], lanes, sizeof lanes);
    }
    Pack x[4], highest, z[2];
    if (!propagate_pass<J, false, Signs>(table, coef, x, highest, z)) {
      propagate_pass<J, true, Signs>(table, coef, x, highest, z);
    }
    for (int l = 0; l < kPass && first + l < cells; ++l) {
      for (int e = 0; e < 4; ++e) monodromy[4 * (first + l) + e] = x[e][l];
      if (Signs) {
        nonnegative[first + l] = highest[l] <= 0;
        zeros[2 * (first + l)] = z[0][l], zeros[2 * (first + l) + 1] = z[1][l];
      }
    }
  }
}

template <int J>
void propagate_fixed(const MagnusTable& table, int cells, const double* c, double* monodromy, bool* nonnegative,
                     double* zeros) {
  if (nonnegative != nullptr) return propagate_fixed<J, true>(table, cells, c, monodromy, nonnegative, zeros);
  propagate_fixed<J, false>(table, cells, c, monodromy, nonnegative, zeros);
}

}  // namespace

void DIPTE_KERNEL_NAME(const MagnusTable& table, int functions, int cells, const double* c,
                       double* monodromy, bool* nonnegative, double* zeros) {
  switch (functions) {
    case 1: return propagate_fixed<1>(table, cells, c, monodromy, nonnegative, zeros);
    case 2: return propagate_fixed<2>(table, cells, c, monodromy, nonnegative, zeros);
    case 3: return propagate_fixed<3>(table, cells, c, monodromy, nonnegative, zeros);
    default: return propagate_fixed<4>(table, cells, c, monodromy, nonnegative, zeros);
  }
}

}  // namespace dipte::detail
