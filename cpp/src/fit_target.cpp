#include "dipte/fit_target.hpp"

#include <cmath>
#include <limits>

#include "dipte/errors.hpp"

namespace dipte {

DIPTE_CHOICE_TABLE(FitTarget, fit_target_choices, "fit_target", "fit target",
                   {FitTarget::linear, "linear", "fit the values"},
                   {FitTarget::log, "log", "fit their logarithm (positive values)"})

FitTarget parse_fit_target(const std::string& name) { return fit_target_choices().parse(name); }

std::string to_string(FitTarget target) { return fit_target_choices().name(target); }

Eigen::ArrayXd to_target(FitTarget target, const Eigen::ArrayXd& y, const std::string& what) {
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y[i])) {
      throw InputError(what + ": sample " + std::to_string(i) + " is not finite (" +
                       format_value(y[i]) + ")");
    }
    if (target == FitTarget::log && !(y[i] > 0)) {
      throw InputError(what + ": a log target needs data > 0, sample " + std::to_string(i) +
                       " is " + format_value(y[i]));
    }
  }
  return target == FitTarget::log ? Eigen::ArrayXd(y.log()) : y;
}

void from_target(FitTarget target, double g, double g1, double g2, double& f, double& f1,
                 double& f2) {
  if (target == FitTarget::linear) {
    f = g, f1 = g1, f2 = g2;
    return;
  }
  f = std::exp(g);
  f1 = f * g1;
  f2 = f * (g2 + g1 * g1);
}

ResidualStats residual_stats(const Eigen::ArrayXd& y, const Eigen::ArrayXd& f) {
  if (y.size() != f.size() || y.size() == 0) {
    throw InputError("residual_stats: need equal, non-zero sizes, got " +
                     std::to_string(y.size()) + " and " + std::to_string(f.size()));
  }
  const Eigen::ArrayXd r = (y - f).abs();
  ResidualStats s;
  s.sum_squares = r.square().sum();
  s.rms = std::sqrt(s.sum_squares / static_cast<double>(y.size()));
  s.max_abs = r.maxCoeff();
  s.max_rel = 0;
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const double rel = y[i] != 0 ? r[i] / std::abs(y[i])
                                 : (r[i] == 0 ? 0 : std::numeric_limits<double>::infinity());
    s.max_rel = std::max(s.max_rel, rel);
  }
  return s;
}

}  // namespace dipte
