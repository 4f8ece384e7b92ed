#include "dipte/periodic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "dipte/errors.hpp"
#include "detail/evaluate_all.hpp"

namespace dipte {

PeriodicSpline::PeriodicSpline(const Eigen::Ref<const Eigen::ArrayXd>& t,
                               const Eigen::Ref<const Eigen::ArrayXd>& y, double period,
                               FitTarget target)
    : period_(period), target_(target) {
  require_positive(period, "period T [s]");
  const Eigen::Index n = t.size();
  if (n != y.size()) {
    throw InputError("periodic spline: " + std::to_string(n) + " times but " +
                     std::to_string(y.size()) + " samples");
  }
  if (n < 3) throw InputError("periodic spline: needs at least 3 nodes, got " + std::to_string(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    require_finite(t[i], "periodic spline: node time t[" + std::to_string(i) + "] [s]");
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw InputError("periodic spline: node times must be strictly increasing, t[" +
                       std::to_string(i) + "] = " + format_value(t[i]) + " s after " +
                       format_value(t[i - 1]) + " s");
    }
  }
  if (!(t[n - 1] - t[0] < period)) {
    throw InputError("periodic spline: nodes span " + format_value(t[n - 1] - t[0]) +
                     " s, which must be less than the period " + format_value(period) + " s");
  }
  const Eigen::ArrayXd g = to_target(target, y, "periodic spline data");
  t_.resize(n + 1);
  g_.resize(n + 1);
  t_.head(n) = t;
  g_.head(n) = g;
  t_[n] = t[0] + period;
  g_[n] = g[0];

  // Cyclic tridiagonal system for the second derivatives M_0..M_{n-1} (M_n = M_0):
  // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (delta_i - delta_{i-1}).
  std::vector<double> h(n), delta(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    h[i] = t_[i + 1] - t_[i];
    delta[i] = (g_[i + 1] - g_[i]) / h[i];
  }
  std::vector<double> sub(n), diag(n), sup(n), rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index prev = (i + n - 1) % n;
    sub[i] = h[prev];
    diag[i] = 2 * (h[prev] + h[i]);
    sup[i] = h[i];
    rhs[i] = 6 * (delta[i] - delta[prev]);
  }
  // Sherman-Morrison: A = T + u v^T with T tridiagonal, corners folded into u v^T.
  const double gamma = -diag[0];
  const double alpha = sub[0];          // A(0, n-1)
  const double beta = sup[n - 1];       // A(n-1, 0)
  std::vector<double> d = diag;
  d[0] -= gamma;
  d[n - 1] -= alpha * beta / gamma;
  auto thomas = [&](std::vector<double> r) {
    std::vector<double> c(n), x(n);
    c[0] = sup[0] / d[0];
    r[0] /= d[0];
    for (Eigen::Index i = 1; i < n; ++i) {
      const double den = d[i] - sub[i] * c[i - 1];
      c[i] = sup[i] / den;
      r[i] = (r[i] - sub[i] * r[i - 1]) / den;
    }
    x[n - 1] = r[n - 1];
    for (Eigen::Index i = n - 2; i >= 0; --i) x[i] = r[i] - c[i] * x[i + 1];
    return x;
  };
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = beta;
  const std::vector<double> x = thomas(rhs), z = thomas(u);
  const double factor = (x[0] + alpha * x[n - 1] / gamma) / (1 + z[0] + alpha * z[n - 1] / gamma);
  second_.resize(n + 1);
  for (Eigen::Index i = 0; i < n; ++i) second_[i] = x[i] - factor * z[i];
  second_[n] = second_[0];
}

void PeriodicSpline::evaluate(double t, double& f, double& df, double& d2f) const {
  require_finite(t, "time t [s]");
  const double t0 = t_[0];
  double tr = t0 + (t - t0) - period_ * std::floor((t - t0) / period_);
  if (tr >= t_[t_.size() - 1]) tr = t0;  // rounding at the wrap-around
  const auto begin = t_.data(), end = t_.data() + t_.size();
  Eigen::Index i = std::upper_bound(begin, end, tr) - begin - 1;
  i = std::clamp<Eigen::Index>(i, 0, t_.size() - 2);
  const double h = t_[i + 1] - t_[i], a = t_[i + 1] - tr, b = tr - t_[i];
  const double Mi = second_[i], Mj = second_[i + 1];
  const double ci = g_[i] / h - Mi * h / 6, cj = g_[i + 1] / h - Mj * h / 6;
  const double g = Mi * a * a * a / (6 * h) + Mj * b * b * b / (6 * h) + ci * a + cj * b;
  const double g1 = -Mi * a * a / (2 * h) + Mj * b * b / (2 * h) - ci + cj;
  const double g2 = Mi * a / h + Mj * b / h;
  from_target(target_, g, g1, g2, f, df, d2f);
}

double PeriodicSpline::value(double t) const {
  double f, f1, f2;
  evaluate(t, f, f1, f2);
  return f;
}


Eigen::ArrayXd PeriodicSpline::values(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  return detail::evaluate_all<0>(*this, t);
}
Eigen::ArrayXd PeriodicSpline::derivatives(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  return detail::evaluate_all<1>(*this, t);
}
Eigen::ArrayXd PeriodicSpline::second_derivatives(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  return detail::evaluate_all<2>(*this, t);
}

}  // namespace dipte
