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
    double ref[8 * 4], ref_min[8];
    propagate_with(Simd::baseline, table, 3, cells, c, ref, ref_min);
    int compared = 0;
    for (Simd simd : {Simd::avx2, Simd::avx512}) {
      if (!simd_supported(simd)) continue;
      double m[8 * 4], min_b[8];
      propagate_with(simd, table, 3, cells, c, m, min_b);
      EXPECT_EQ(std::memcmp(m, ref, sizeof(double) * 4 * cells), 0) << simd_name(simd);
      EXPECT_EQ(std::memcmp(min_b, ref_min, sizeof(double) * cells), 0) << simd_name(simd);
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
    double m[4], min_b;
    propagate(table, 3, 1, c, m, &min_b);
    const double w = std::sqrt(std::abs(b)), T = 100.0;
    const double e00 = b > 0 ? std::cos(w * T) : std::cosh(w * T);
    const double e01 = b > 0 ? std::sin(w * T) / w : std::sinh(w * T) / w;
    const double e10 = b > 0 ? -w * std::sin(w * T) : w * std::sinh(w * T);
    const double scale = std::max({std::abs(e00), std::abs(e01), std::abs(e10)});
    EXPECT_NEAR(m[0], e00, 1e-12 * scale) << b;
    EXPECT_NEAR(m[1], e01, 1e-12 * scale) << b;
    EXPECT_NEAR(m[2], e10, 1e-12 * scale) << b;
    EXPECT_NEAR(m[3], e00, 1e-12 * scale) << b;
    EXPECT_DOUBLE_EQ(min_b, b);
  }
}

TEST(MagnusKernel, TooManyFunctionsIsAnError) {
  const MagnusTable table = pulse_table(100.0, 8);
  const double c[5] = {1, 0, 0, 0, 0};
  double m[4], min_b;
  EXPECT_THROW(propagate_with(Simd::baseline, table, 5, 1, c, m, &min_b), InputError);
  EXPECT_THROW(propagate_with(Simd::baseline, table, 0, 1, c, m, &min_b), InputError);
}
// DIPTE_SIMD (an unknown or forced variant) is tested from Python, in fresh processes.

TEST(MagnusKernel, RichardsonEstimateOnExactPowerLaws) {
  // phi_h = phi + C h^p. p = 4: |e1| / 15 is the error, e2 = 16 e1, the estimate is twice it.
  const double phi = 0.3, C = 2e-3, h = 0.1;
  auto at = [&](double p, double step) { return phi + C * std::pow(step, p); };
  const double err4 = C * std::pow(h, 4);
  EXPECT_NEAR(richardson_estimate(at(4, h), at(4, 2 * h), at(4, 4 * h)), 2 * err4, 1e-15);
  // p = 2 (a C1 coefficient): |e1| / 15 underestimates 5x; the factor 2 leaves 2.5x.
  const double err2 = C * h * h;
  EXPECT_NEAR(richardson_estimate(at(2, h), at(2, 2 * h), at(2, 4 * h)), 2 * 3 * err2 / 15, 1e-15);
  // e1 = 0 by coincidence (phi_h = phi_2h): the 4h grid still gives |e2| / 16 * 2 / 15.
  // (1 + 2.4e-7 is represented to 1.1e-16 absolute: 1e-17 on the estimate is rounding.)
  EXPECT_NEAR(richardson_estimate(1.0, 1.0, 1.0 + 16 * 15e-9), 2 * 15e-9 / 15, 1e-17);
}
