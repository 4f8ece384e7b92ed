#pragma once
// The quintic Hermite interpolant on one step from (y, y', y'') at both ends: error O(h^6), the
// order of the three-stage Gauss-Legendre collocation whose step ends it interpolates (the
// periodic motion's samples, periodic_motion.cpp; the roll-yaw fast path's reference pitch at
// the Gauss nodes, roll_yaw_fast.cpp).

namespace dipte::detail {

struct HermitePoint {
  double value;  // y(t) [y's unit]
  double rate;   // y'(t) [y's unit / s]
};

// y and y' at t = t0 + u h, u in [0, 1], on a step of length h [s] from y0, y0' [/s], y0''
// [/s^2] at t0 and y1, y1', y1'' at t0 + h.
inline HermitePoint quintic_hermite(double u, double h, double y0, double rate0, double accel0, double y1,
                                    double rate1, double accel1) {
  // The basis polynomials on [0, 1] and their derivatives in u.
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  const double H0 = 1 - 10 * u3 + 15 * u4 - 6 * u5, H1 = u - 6 * u3 + 8 * u4 - 3 * u5,
               H2 = 0.5 * (u2 - 3 * u3 + 3 * u4 - u5), H3 = 10 * u3 - 15 * u4 + 6 * u5,
               H4 = -4 * u3 + 7 * u4 - 3 * u5, H5 = 0.5 * (u3 - 2 * u4 + u5);
  const double D0 = -30 * u2 + 60 * u3 - 30 * u4, D1 = 1 - 18 * u2 + 32 * u3 - 15 * u4,
               D2 = 0.5 * (2 * u - 9 * u2 + 12 * u3 - 5 * u4), D3 = -D0, D4 = -12 * u2 + 28 * u3 - 15 * u4,
               D5 = 0.5 * (3 * u2 - 8 * u3 + 5 * u4);
  return {H0 * y0 + h * H1 * rate0 + h * h * H2 * accel0 + H3 * y1 + h * H4 * rate1 + h * h * H5 * accel1,
          (D0 * y0 + D3 * y1) / h + D1 * rate0 + D4 * rate1 + h * (D2 * accel0 + D5 * accel1)};
}

}  // namespace dipte::detail
