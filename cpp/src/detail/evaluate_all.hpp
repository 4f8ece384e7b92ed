#pragma once
// Vectorised evaluation of anything with evaluate(t, f, f', f'') (series, splines).
#include <Eigen/Core>

#include "dipte/interrupt.hpp"

namespace dipte::detail {

/// Which = 0: f, 1: f', 2: f'' at every t.
template <int Which, class F>
Eigen::ArrayXd evaluate_all(const F& fn, const Eigen::Ref<const Eigen::ArrayXd>& t) {
  Eigen::ArrayXd out(t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    if (i % 4096 == 0) check_interrupt("evaluation");  // a million held-out times take a second
    double f[3];
    fn.evaluate(t[i], f[0], f[1], f[2]);
    out[i] = f[Which];
  }
  return out;
}

}  // namespace dipte::detail
