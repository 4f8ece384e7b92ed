// The fast path's per-ISA kernels (cpp/src/kernels/) give the same bits, so a chart does
// not depend on the CPU it ran on, only its speed does; and the kernel is accurate against
// a closed form (constant b: the exact propagator).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "detail/magnus.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"

using namespace dipte;
using namespace dipte::detail;

namespace {

// A perigee-like pulse and a smooth background: b = c0 + c1 g(t) + c2 cos(2 pi t / T).
MagnusTable pulse_table(double T, int steps) {
  const std::vector<double> h(steps, T / steps);
  return tabulate(T, h, 3, [T](double t, double* f) {
    const double x = std::cos(2 * M_PI * t / T);
    f[0] = 1.0, f[1] = std::exp(8.0 * (x - 1.0)), f[2] = x;
  });
}

}  // namespace

TEST(MagnusKernel, EveryInstructionSetGivesTheSameBits) {
  const MagnusTable table = pulse_table(100.0, 700);
  // 8 cells: stable and unstable b, negative b, and two with large |s| per step (exact
  // branch); then a partial batch of 5 cells.
  const double c[8 * 3] = {1e-3, 0.02, 1e-4,  -2e-3, 0.5,  0.0,   0.3, -0.1, 2e-3,  4.0, 1.0, 0.5,
                           1e-6, 0.0,  -1e-6, 0.01,  0.01, 0.01,  9.0, 30.0, -1.0,  0.0, 0.0, 0.0};
  for (int cells : {8, 5}) {
    double ref[8 * 4];
    bool ref_sign[8];
    double ref_zeros[16];
    propagate_with(Simd::baseline, table, 3, cells, c, ref, ref_sign, ref_zeros);
    int compared = 0;
    for (Simd simd : {Simd::avx2, Simd::avx512}) {
      if (!simd_supported(simd)) continue;
      double m[8 * 4];
      bool sign[8];
      double zeros[16];
      propagate_with(simd, table, 3, cells, c, m, sign, zeros);
      EXPECT_EQ(std::memcmp(m, ref, sizeof(double) * 4 * cells), 0) << simd_name(simd);
      EXPECT_EQ(std::memcmp(sign, ref_sign, sizeof(bool) * cells), 0) << simd_name(simd);
      EXPECT_EQ(std::memcmp(zeros, ref_zeros, sizeof(double) * 2 * cells), 0) << simd_name(simd);
      ++compared;
    }
    // This machine kind has AVX-512; a CPU without AVX2 has nothing to compare with.
    if (compared == 0) GTEST_SKIP() << "no AVX2 or AVX-512 kernel runs on this CPU";
  }
}

TEST(MagnusKernel, ConstantCoefficientMatchesTheExactPropagator) {
  // b = omega^2 constant: Magnus is exact for constant A, up to the series truncation and
  // rounding over 700 steps (about 1e-13 relative to the entries, which are O(1/omega)).
  const MagnusTable table = pulse_table(100.0, 700);
  for (double b : {0.04, -0.0004, 0.9}) {
    const double c[3] = {b, 0.0, 0.0};
    double m[4];
    bool nonnegative;
    double zeros[2];
    propagate(table, 3, 1, c, m, &nonnegative, zeros);
    const double w = std::sqrt(std::abs(b)), T = 100.0;
    // The zeros of beta in (0, T] of the exact solutions sin(w t) / w and cos(w t): the count
    // of the kernel's sign changes (none where b < 0).
    EXPECT_EQ(zeros[0], b > 0 ? std::floor(w * T / pi + 0.5) : 0.0) << b;
    EXPECT_EQ(zeros[1], b > 0 ? std::floor(w * T / pi) : 0.0) << b;
    const double e00 = b > 0 ? std::cos(w * T) : std::cosh(w * T);
    const double e01 = b > 0 ? std::sin(w * T) / w : std::sinh(w * T) / w;
    const double e10 = b > 0 ? -w * std::sin(w * T) : w * std::sinh(w * T);
    const double scale = std::max({std::abs(e00), std::abs(e01), std::abs(e10)});
    EXPECT_NEAR(m[0], e00, 1e-12 * scale) << b;
    EXPECT_NEAR(m[1], e01, 1e-12 * scale) << b;
    EXPECT_NEAR(m[2], e10, 1e-12 * scale) << b;
    EXPECT_NEAR(m[3], e00, 1e-12 * scale) << b;
    EXPECT_EQ(nonnegative, b >= 0) << b;
  }
}

TEST(MagnusKernel, TooManyFunctionsIsAnError) {
  const MagnusTable table = pulse_table(100.0, 8);
  const double c[5] = {1, 0, 0, 0, 0};
  double m[4];
  EXPECT_THROW(propagate_with(Simd::baseline, table, 5, 1, c, m, nullptr, nullptr), InputError);
  EXPECT_THROW(propagate_with(Simd::baseline, table, 0, 1, c, m, nullptr, nullptr), InputError);
}
// DIPTE_SIMD (an unknown or forced variant) is tested from Python, in fresh processes.

TEST(MagnusKernel, RichardsonEstimateOnExactPowerLaws) {
  // phi_h = phi + C h^6: |phi_h - phi_2h| / 63 is the error, the estimate is twice it, plus
  // the rounding floor given.
  const double phi = 0.3, C = 2e-3, h = 0.1;
  auto at = [&](double step) { return phi + C * std::pow(step, 6); };
  EXPECT_NEAR(richardson_estimate(at(h), at(2 * h), 0.0), 2 * C * std::pow(h, 6), 1e-18);
  EXPECT_NEAR(richardson_estimate(at(h), at(2 * h), 1e-12), 2 * C * std::pow(h, 6) + 1e-12, 1e-18);
  // The floor: steps u max |Phi_ij|.
  const double m[4] = {3.0, -40.0, 0.5, 2.0};
  EXPECT_DOUBLE_EQ(rounding_floor(1000, m), 1000 * 40.0 * std::ldexp(1.0, -53));
}

// x = exp(g), g = eps sin(w t), solves x'' + b x = 0 with b = -(g'' + g'^2): a T-periodic
// solution, so the monodromy has the eigenvalue 1 twice (det = 1) and phi = 1 exactly. The
// kernel converges to it at sixth order: halving the step divides the error by 2^6 = 64
// (between 48 and 80 allowed: the next term of the error expansion, h^8, shifts the ratio
// by a few percent at these steps, and a fourth-order scheme would give 16).
TEST(MagnusKernel, SixthOrderOnAClosedForm) {
  const double T = 10.0, w = 2 * M_PI / T, eps = 0.8;
  auto basis = [&](double t, double* f) {
    const double g1 = eps * w * std::cos(w * t), g2 = -eps * w * w * std::sin(w * t);
    f[0] = -(g2 + g1 * g1);
  };
  auto error = [&](int steps) {
    const MagnusTable table = tabulate(T, std::vector<double>(steps, T / steps), 1, basis);
    const double c = 1.0;
    double m[4];
    propagate(table, 1, 1, &c, m, nullptr, nullptr);
    return std::abs(0.5 * (m[0] + m[3]) - 1.0);
  };
  const double e1 = error(20), e2 = error(40), e3 = error(80);
  // 80 steps of 1.6 rad each of the period's phase: measured 2.3e-9.
  EXPECT_LT(e3, 1e-8) << e1 << " " << e2;
  EXPECT_GT(e1 / e2, 48);
  EXPECT_LT(e1 / e2, 80);
  EXPECT_GT(e2 / e3, 48);
  EXPECT_LT(e2 / e3, 80);
}

// A jump of b inside a step: with the moments integrated on both sides of a declared
// breakpoint the two first Magnus terms are exact, so a coarse grid that never puts a node
// at the jump still converges, and far better than sampling b at the nodes would: b = 1 on
// [0, T/2), 4 on [T/2, T) against the exact product of the two propagators.
TEST(MagnusKernel, MomentsAcrossAJump) {
  const double T = 3.0;
  auto basis = [&](double t, double* f) { f[0] = t < T / 2 ? 1.0 : 4.0; };
  const double exact = [&] {
    const double a0 = std::cos(T / 2), a1 = std::sin(T / 2), a2 = -std::sin(T / 2);
    const double b0 = std::cos(T), b1 = std::sin(T) / 2, b2 = -2 * std::sin(T);
    return 0.5 * ((b0 * a0 + b1 * a2) + (b2 * a1 + b0 * a0));
  }();
  auto phi = [&](int steps, const std::vector<double>& breakpoints) {
    const MagnusTable table = tabulate(T, std::vector<double>(steps, T / steps), 1, basis, breakpoints);
    const double c = 1.0;
    double m[4];
    propagate(table, 1, 1, &c, m, nullptr, nullptr);
    return 0.5 * (m[0] + m[3]);
  };
  // 7 steps: the jump at 1.5 falls in the middle of the fourth.
  const double declared = std::abs(phi(7, {T / 2}) - exact), sampled = std::abs(phi(7, {}) - exact);
  EXPECT_LT(declared, 1e-3) << sampled;  // measured 7.8e-4, against 8.9e-2 sampled
  EXPECT_GT(sampled, 10 * declared) << declared;
}
