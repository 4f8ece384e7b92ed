#include "dipte/lyapunov.hpp"

#include <cmath>
#include <functional>
#include <limits>

#include "dipte/errors.hpp"

namespace dipte {
namespace {

// Adaptive Simpson with Richardson's correction; tolerance relative to the first estimate.
double adaptive_simpson(const std::function<double(double)>& f, double a, double b, double tol) {
  std::function<double(double, double, double, double, double, double, double, int)> step =
      [&](double a0, double b0, double fa, double fm, double fb, double whole, double eps, int depth) {
        const double m = 0.5 * (a0 + b0), lm = 0.5 * (a0 + m), rm = 0.5 * (m + b0);
        const double flm = f(lm), frm = f(rm);
        const double left = (m - a0) / 6 * (fa + 4 * flm + fm), right = (b0 - m) / 6 * (fm + 4 * frm + fb);
        const double delta = left + right - whole;
        if (depth <= 0 || std::abs(delta) <= 15 * eps) return left + right + delta / 15;
        return step(a0, m, fa, flm, fm, left, eps / 2, depth - 1) +
               step(m, b0, fm, frm, fb, right, eps / 2, depth - 1);
      };
  // Start from 64 panels so the perigee pass is seen before refinement.
  double total = 0;
  const int panels = 64;
  double scale = 0;
  for (int i = 0; i <= 4 * panels; ++i) scale = std::max(scale, std::abs(f(a + (b - a) * i / (4 * panels))));
  for (int i = 0; i < panels; ++i) {
    const double x0 = a + (b - a) * i / panels, x1 = a + (b - a) * (i + 1) / panels;
    const double f0 = f(x0), f1 = f(x1), fm = f(0.5 * (x0 + x1));
    total += step(x0, x1, f0, fm, f1, (x1 - x0) / 6 * (f0 + 4 * fm + f1), tol * scale * (x1 - x0), 40);
  }
  return total;
}

// int b = k0 + k1 C_ma + k2 w + k3 w^2 from the model's own weights at (C_ma, w) =
// (0, 0), (1, 0), (0, 1) and (0, -1), over the basis integrals `I`.
LyapunovCoefficients coefficients(const PitchModel& model, const double* I) {
  auto hill_integral = [&](double cma, double w) {
    AeroCoefficients c = model.coefficients();
    c.cma = cma;
    c.cmq = w - c.cmadot;
    const Weights::Row row = hill_weights(system_weights(model.vehicle(), c, model.options()), model.basis());
    return weighted_sum(row, I, model.basis().hill_size());
  };
  const double k0 = hill_integral(0, 0), plus = hill_integral(0, 1), minus = hill_integral(0, -1);
  const double s = model.density_scale();
  return {s * I[OrbitBasis::P], s * s * I[OrbitBasis::Q_squared], k0, hill_integral(1, 0) - k0,
          0.5 * (plus - minus), 0.5 * (plus + minus) - k0};
}

}  // namespace

LyapunovReduction lyapunov_reduction(const PitchModel& model, int samples) {
  if (samples < 4 || samples % 4 != 0) {
    throw InputError("Lyapunov reduction: samples must be a positive multiple of 4 (Boole's rule), got " +
                     std::to_string(samples));
  }
  const OrbitBasis& basis = model.basis();
  const double T = model.period();
  const int n = basis.hill_size();
  auto f = [&](double t, int j) {
    double v[kMaxBasis];
    basis.evaluate(t, v);
    return v[j];
  };

  LyapunovReduction r;
  r.samples = samples;
  r.period = T;
  const double h = T / samples;
  double trap[kMaxBasis] = {}, boo[kMaxBasis] = {}, adapt[kMaxBasis] = {};
  static const double boole[4] = {14, 32, 12, 32};  // interior weights, period 4; ends 7
  for (int i = 0; i <= samples; ++i) {
    double v[kMaxBasis];
    basis.evaluate(i * h, v);
    const double w = (i == 0 || i == samples) ? 7 : boole[i % 4];
    for (int j = 0; j < n; ++j) {
      if (i < samples) trap[j] += h * v[j];
      boo[j] += w * 2 * h / 45 * v[j];
    }
  }
  for (int j = 0; j < n; ++j) adapt[j] = adaptive_simpson([&](double t) { return f(t, j); }, 0, T, 1e-12);
  r.trapezoid = coefficients(model, trap);
  r.boole = coefficients(model, boo);
  r.adaptive = coefficients(model, adapt);

  const LyapunovCoefficients& k = r.adaptive;
  r.damping_sum = model.coefficients().damping_sum();
  r.cma = model.coefficients().cma;
  const double w = r.damping_sum;
  r.hill_integral = k.k0 + k.k1 * r.cma + k.k2 * w + k.k3 * w * w;
  r.lyapunov_number = T * r.hill_integral;
  r.min_hill = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 8 * samples; ++i) r.min_hill = std::min(r.min_hill, model.system().hill(T * i / (8.0 * samples)));
  r.hypothesis_holds = r.min_hill >= 0;
  r.admissible = r.hill_integral > 0 && r.lyapunov_number <= 4;
  r.lyapunov_stable = r.admissible && r.hypothesis_holds;
  // 0 < k0 + k1 C + k2 w + k3 w^2 <= 4 / T with k1 < 0.
  const double rest = k.k0 + k.k2 * w + k.k3 * w * w;
  r.cma_low = (4 / T - rest) / k.k1;
  r.cma_high = -rest / k.k1;
  r.discriminant = k.k2 * k.k2 - 4 * k.k3 * (k.k0 + k.k1 * r.cma - 4 / T);
  if (r.discriminant >= 0 && k.k3 != 0) {
    const double root = std::sqrt(r.discriminant);
    r.w1 = (-k.k2 + root) / (2 * k.k3);
    r.w2 = (-k.k2 - root) / (2 * k.k3);
  } else {
    r.w1 = r.w2 = std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

}  // namespace dipte
