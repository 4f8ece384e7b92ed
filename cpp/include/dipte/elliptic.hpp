#pragma once
/// Jacobi elliptic functions and the complete elliptic integral of the first kind.
/// Convention: the PARAMETER m = k^2 (as scipy.special.ellipj / ellipk, GSL, mpmath and
/// MATLAB), not the modulus k (as Boost.Math). The paper's k = 0.4405 is m = 0.19404.
namespace dipte {

/// sn(u|m), cn(u|m), dn(u|m).
struct Jacobi {
  double sn, cn, dn;
};

/// Complete elliptic integral of the first kind K(m) for 0 <= m < 1, by the
/// arithmetic-geometric mean: K = pi / (2 AGM(1, sqrt(1 - m))).
double ellipk(double m);

/// Jacobi elliptic functions at argument u (any finite real) and parameter 0 <= m < 1.
/// u is first reduced modulo the real period 4 K(m); then the descending Landen (AGM)
/// method (Abramowitz & Stegun 16.4) gives sn, cn, dn to a few ulps of the reduced
/// argument. The reduction's own rounding is about eps |u|: the inherent conditioning.
Jacobi jacobi(double u, double m);

/// The same at u = 4 K(m) phase, for a phase in turns (periods): exactly periodic in the
/// phase (phase + 1 gives the same values), which keeps a periodic basis periodic to
/// rounding at any harmonic. `quarter_period` must be ellipk(m).
Jacobi jacobi_phase(double phase, double m, double quarter_period);

}  // namespace dipte
