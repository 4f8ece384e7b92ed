#include <gtest/gtest.h>

#include <cmath>

#include "dipte/elliptic.hpp"
#include "dipte/errors.hpp"
#include "dipte/orbit.hpp"

using dipte::ellipk;
using dipte::jacobi;

// Closed forms: K(0) = pi/2; K(1/2) = Gamma(1/4)^2 / (4 sqrt(pi)).
TEST(Elliptic, CompleteIntegralClosedForms) {
  EXPECT_DOUBLE_EQ(ellipk(0), dipte::pi / 2);
  const double k_half = std::pow(std::tgamma(0.25), 2) / (4 * std::sqrt(dipte::pi));
  EXPECT_NEAR(ellipk(0.5), k_half, 4e-16 * k_half);
  // Near m = 1: K ~ ln(4 / sqrt(m1)), m1 = 1 - m (error O(m1 ln m1)). m1 is taken from the
  // double m actually passed (1 - 1e-12 rounds: m1 differs from 1e-12 by 9e-5 relative).
  const double m = 1 - 1e-12, m1 = 1 - m;
  EXPECT_NEAR(ellipk(m), std::log(4 / std::sqrt(m1)), 1e-10);
}

TEST(Elliptic, IdentitiesToRounding) {
  for (double m : {0.0, 1e-9, 0.19404, 0.5, 0.9, 0.999, 1 - 1e-9}) {
    for (int i = -500; i <= 500; ++i) {
      const double u = 2.0 * i + 0.123;  // |u| up to 1e3
      const auto J = jacobi(u, m);
      EXPECT_NEAR(J.sn * J.sn + J.cn * J.cn, 1.0, 1e-14) << "u=" << u << " m=" << m;
      EXPECT_NEAR(J.dn * J.dn + m * J.sn * J.sn, 1.0, 1e-14) << "u=" << u << " m=" << m;
    }
  }
}

// Special values: sn(K) = 1, cn(K) = 0, dn(K) = sqrt(1 - m); m = 0 gives sin, cos, 1.
TEST(Elliptic, QuarterPeriodAndCircularLimit) {
  for (double m : {1e-9, 0.19404, 0.5, 0.9, 0.999}) {
    const double K = ellipk(m);
    const auto J = jacobi(K, m);
    EXPECT_NEAR(J.sn, 1.0, 1e-14);
    EXPECT_NEAR(J.cn, 0.0, 1e-14 * K);
    EXPECT_NEAR(J.dn, std::sqrt(1 - m), 1e-14);
    const auto P = jacobi(0.3 + 4 * K, m), Q = jacobi(0.3, m);
    EXPECT_NEAR(P.sn, Q.sn, 1e-14 * K);
  }
  const auto J = jacobi(1.234, 0);
  EXPECT_DOUBLE_EQ(J.sn, std::sin(1.234));
  EXPECT_DOUBLE_EQ(J.cn, std::cos(1.234));
  EXPECT_DOUBLE_EQ(J.dn, 1.0);
}

// d sn / du = cn dn, by a central difference (h = 1e-5: error ~ h^2 ~ 1e-10).
TEST(Elliptic, DerivativeOfSnIsCnDn) {
  for (double m : {0.19404, 0.9}) {
    for (double u : {0.1, 1.0, 2.5, -7.0}) {
      const double h = 1e-5;
      const double fd = (jacobi(u + h, m).sn - jacobi(u - h, m).sn) / (2 * h);
      const auto J = jacobi(u, m);
      EXPECT_NEAR(fd, J.cn * J.dn, 1e-9);
    }
  }
}

TEST(Elliptic, ParameterOutsideRangeIsRejected) {
  EXPECT_THROW(ellipk(1.0), dipte::InputError);
  EXPECT_THROW(ellipk(-0.1), dipte::InputError);
  EXPECT_THROW(jacobi(0.5, 1.5), dipte::InputError);
  EXPECT_THROW(jacobi(NAN, 0.5), dipte::InputError);
}
