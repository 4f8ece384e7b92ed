#pragma once
/// Periodic cubic spline through samples over one period (docs/model.md's comparison baseline):
/// C2, exact at its nodes, period T. Fits y or log y, like the basis fit.
#include <Eigen/Core>

#include "dipte/fit_target.hpp"

namespace dipte {

class PeriodicSpline {
 public:
  /// Nodes t [s] strictly increasing with t.back() - t.front() < T; y finite (and > 0
  /// for a log target); at least 3 nodes. The node t.front() + T carries y.front().
  PeriodicSpline(const Eigen::Ref<const Eigen::ArrayXd>& t, const Eigen::Ref<const Eigen::ArrayXd>& y,
                 double period, FitTarget target = FitTarget::log);

  /// f, df/dt, d^2f/dt^2 at any t [s] (reduced into the period first).
  void evaluate(double t, double& f, double& df, double& d2f) const;
  double value(double t) const;
  Eigen::ArrayXd values(const Eigen::Ref<const Eigen::ArrayXd>& t) const;
  Eigen::ArrayXd derivatives(const Eigen::Ref<const Eigen::ArrayXd>& t) const;
  Eigen::ArrayXd second_derivatives(const Eigen::Ref<const Eigen::ArrayXd>& t) const;

  double period() const { return period_; }
  std::size_t nodes() const { return static_cast<std::size_t>(t_.size()) - 1; }  ///< the samples given
  FitTarget target() const { return target_; }

 private:
  Eigen::ArrayXd t_, g_, second_;  // nodes (with the wrap-around node appended), values, g''
  double period_;
  FitTarget target_;
};

}  // namespace dipte
