#pragma once
/// What an approximation fits: the data y itself (`linear`, as the paper) or log y
/// (`log`: density spans four orders of magnitude over the orbit, and exp of the fit
/// stays positive).
#include <string>

#include <Eigen/Core>

#include "dipte/choice.hpp"

namespace dipte {

enum class FitTarget { linear, log };

/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<FitTarget>& fit_target_choices();
FitTarget parse_fit_target(const std::string& name);
std::string to_string(FitTarget target);

/// Data y -> the fitted quantity g (y or log y); InputError naming `what` and the
/// first offending sample if y is not finite (or not > 0 for `log`).
Eigen::ArrayXd to_target(FitTarget target, const Eigen::ArrayXd& y, const std::string& what);

/// g, g', g'' (target space) -> f, f', f'' (data space), by the chain rule for `log`.
void from_target(FitTarget target, double g, double g1, double g2, double& f, double& f1,
                 double& f2);

/// Residual statistics of an approximation f of data y (in data space).
struct ResidualStats {
  double sum_squares;   ///< S_r = sum (y_i - f_i)^2, the paper's figure of merit
  double rms;           ///< sqrt(S_r / N)
  double max_abs;       ///< max |y_i - f_i|
  double max_rel;       ///< max |y_i - f_i| / |y_i| (inf where y_i = 0 and f_i != 0)
};
ResidualStats residual_stats(const Eigen::ArrayXd& y, const Eigen::ArrayXd& f);

}  // namespace dipte
