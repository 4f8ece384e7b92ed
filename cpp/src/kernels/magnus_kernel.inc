// The fast path's inner loop (see detail/magnus.hpp), written once with GCC/Clang vector
// extensions and compiled once per instruction set by the files beside it (baseline,
// AVX2, AVX-512), which define DIPTE_KERNEL_NAME before including it. Everything here has
// internal linkage, so the per-ISA copies can never be mixed up by the linker (no ODR
// clash, unlike Eigen templates compiled with different flags). The kernel files are
// built with -ffp-contract=off and use only +, -, *, fused multiply-adds (explicit, one
// rounding: the hardware's where the ISA has it, std::fma otherwise) and comparisons in
// the same order, so every variant gives bit-identical results: the choice of ISA changes
// speed, not numbers.
#include <cmath>
#include <cstddef>
#include <limits>
#if defined(__AVX512F__) || defined(__FMA__)
#include <immintrin.h>
#endif

#include "detail/magnus.hpp"

namespace dipte::detail {
namespace {

// Below this |s| the 6-term series of C and S are exact to rounding: the first omitted
// terms are s^6 / 12! < 3e-21 and s^6 / 13! at |s| = 0.1. Step grids put s near theta^2
// (0.0025 at the default theta): a batch with a larger s takes the transcendental branch.
constexpr double kSeriesLimit = 0.1;

// kLanes doubles as kLanes / kWidth vectors of the instruction set's native width, so that
// every operation, comparisons and selections included, maps to whole vector instructions
// (GCC scalarises a selection on a vector wider than the hardware's).
#if defined(__AVX512F__)
constexpr int kWidth = 8;
#elif defined(__AVX__)
constexpr int kWidth = 4;
#else
constexpr int kWidth = 2;
#endif
static_assert(kLanes % kWidth == 0, "kLanes must be a multiple of the vector width");
constexpr int kParts = kLanes / kWidth;
typedef double Native __attribute__((vector_size(kWidth * sizeof(double))));

struct Lanes {
  Native v[kParts];
  double operator[](int l) const { return v[l / kWidth][l % kWidth]; }
  void set(int l, double x) { v[l / kWidth][l % kWidth] = x; }
};

inline Lanes splat(double x) {
  Lanes r;
  for (int k = 0; k < kParts; ++k) r.v[k] = Native{} + x;
  return r;
}
// Elementwise a op b, for Lanes and scalars (broadcast), always in the operands' order.
#define DIPTE_LANES_OP(op)                                                       \
  inline Lanes operator op(const Lanes& a, const Lanes& b) {                     \
    Lanes r;                                                                     \
    for (int k = 0; k < kParts; ++k) r.v[k] = a.v[k] op b.v[k];                  \
    return r;                                                                    \
  }                                                                              \
  inline Lanes operator op(double a, const Lanes& b) { return splat(a) op b; }   \
  inline Lanes operator op(const Lanes& a, double b) { return a op splat(b); }
DIPTE_LANES_OP(+)
DIPTE_LANES_OP(-)
DIPTE_LANES_OP(*)
#undef DIPTE_LANES_OP
inline Lanes& operator+=(Lanes& a, const Lanes& b) { return a = a + b; }
// a * b + c with one rounding, per lane.
inline Lanes fmadd(const Lanes& a, const Lanes& b, const Lanes& c) {
  Lanes r;
  for (int k = 0; k < kParts; ++k) {
#if defined(__AVX512F__)
    r.v[k] = (Native)_mm512_fmadd_pd((__m512d)a.v[k], (__m512d)b.v[k], (__m512d)c.v[k]);
#elif defined(__AVX__) && defined(__FMA__)
    r.v[k] = (Native)_mm256_fmadd_pd((__m256d)a.v[k], (__m256d)b.v[k], (__m256d)c.v[k]);
#else
    for (int l = 0; l < kWidth; ++l) r.v[k][l] = std::fma(a.v[k][l], b.v[k][l], c.v[k][l]);
#endif
  }
  return r;
}
inline Lanes fmadd(const Lanes& a, double b, const Lanes& c) { return fmadd(a, splat(b), c); }
inline Lanes fmadd(const Lanes& a, const Lanes& b, double c) { return fmadd(a, b, splat(c)); }
// a < b ? a : b and a > b ? a : b per lane (the second operand when either is NaN).
inline Lanes min_of(const Lanes& a, const Lanes& b) {
  Lanes r;
  for (int k = 0; k < kParts; ++k) r.v[k] = a.v[k] < b.v[k] ? a.v[k] : b.v[k];
  return r;
}
inline Lanes max_of(const Lanes& a, const Lanes& b) {
  Lanes r;
  for (int k = 0; k < kParts; ++k) r.v[k] = a.v[k] > b.v[k] ? a.v[k] : b.v[k];
  return r;
}
inline Lanes magnitude(const Lanes& a) {
  Lanes r;
  for (int k = 0; k < kParts; ++k) r.v[k] = a.v[k] < 0 ? -a.v[k] : a.v[k];
  return r;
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

// One pass over the steps. Guarded: a step where any lane has |s| > kSeriesLimit uses the
// closed forms for every lane (a per-step horizontal test). Unguarded: always the series,
// while the largest |s| per lane is tracked with vector operations only; false is
// returned when that exceeded the limit, and the caller reruns guarded. Both give the
// same bits whenever the unguarded pass succeeds, since then the guarded pass would
// have taken the series at every step too.
template <int J, bool Guarded>
bool propagate_pass(const MagnusTable& table, int cells, const double* c, double* monodromy,
                    double* min_b) {
  const int stride = table.functions;
  // Lanes past `cells` repeat the last cell; their results are discarded.
  Lanes coef[J];
  for (int j = 0; j < J; ++j) {
    for (int l = 0; l < kLanes; ++l) coef[j].set(l, c[(l < cells ? l : cells - 1) * J + j]);
  }
  const Lanes zero = splat(0.0), one = splat(1.0);
  Lanes x00 = one, x01 = zero, x10 = zero, x11 = one;
  Lanes lowest = splat(std::numeric_limits<double>::infinity());
  Lanes largest = zero;
  const std::size_t steps = table.h.size();
  const double* f = table.f.data();
  for (std::size_t i = 0; i < steps; ++i, f += 2 * stride) {
    const double h = table.h[i], kappa = kSqrt3 / 12 * h * h;
    Lanes b1 = coef[0] * f[0], b2 = coef[0] * f[stride];
    for (int j = 1; j < J; ++j) {
      b1 = fmadd(coef[j], f[j], b1);
      b2 = fmadd(coef[j], f[stride + j], b2);
    }
    // Omega = [[p, h], [r, -p]], Omega^2 = (p^2 + h r) I.
    const Lanes p = kappa * (b2 - b1);
    const Lanes r = (-0.5 * h) * (b1 + b2);
    const Lanes s = fmadd(p, p, h * r);
    lowest = min_of(min_of(b1, b2), lowest);
    bool series = true;
    if (Guarded) {
      double worst = 0;
      for (int l = 0; l < kLanes; ++l) worst = std::fmax(worst, std::fabs(s[l]));
      series = worst <= kSeriesLimit;
    } else {
      largest = max_of(magnitude(s), largest);
    }
    Lanes C, S;
    if (series) {
      // Horner's scheme, one fused multiply-add per term.
      C = fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, splat(1.0 / 3628800), 1.0 / 40320), 1.0 / 720), 1.0 / 24), 1.0 / 2), 1.0);
      S = fmadd(s, fmadd(s, fmadd(s, fmadd(s, fmadd(s, splat(1.0 / 39916800), 1.0 / 362880), 1.0 / 5040), 1.0 / 120), 1.0 / 6), 1.0);
    } else {
      for (int l = 0; l < kLanes; ++l) {
        double Cl, Sl;
        exact(s[l], Cl, Sl);
        C.set(l, Cl), S.set(l, Sl);
      }
    }
    // E = C I + S Omega; X <- E X.
    const Lanes Sp = S * p;  // e00 = C + S p and e11 = C - S p from one product: exact negation
    const Lanes e00 = C + Sp, e01 = S * h, e10 = S * r, e11 = C - Sp;
    const Lanes y00 = fmadd(e00, x00, e01 * x10), y01 = fmadd(e00, x01, e01 * x11);
    const Lanes y10 = fmadd(e10, x00, e11 * x10), y11 = fmadd(e10, x01, e11 * x11);
    x00 = y00, x01 = y01, x10 = y10, x11 = y11;
  }
  if (!Guarded) {
    for (int l = 0; l < kLanes; ++l) {
      if (!(largest[l] <= kSeriesLimit)) return false;
    }
  }
  for (int l = 0; l < cells; ++l) {
    monodromy[4 * l + 0] = x00[l];
    monodromy[4 * l + 1] = x01[l];
    monodromy[4 * l + 2] = x10[l];
    monodromy[4 * l + 3] = x11[l];
    min_b[l] = lowest[l];
  }
  return true;
}

template <int J>
void propagate_fixed(const MagnusTable& table, int cells, const double* c, double* monodromy,
                     double* min_b) {
  if (!propagate_pass<J, false>(table, cells, c, monodromy, min_b)) {
    propagate_pass<J, true>(table, cells, c, monodromy, min_b);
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
