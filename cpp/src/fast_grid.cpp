#include "detail/fast_grid.hpp"

#include <cmath>
#include <limits>

#include "dipte/errors.hpp"
#include "dipte/rotation.hpp"

namespace dipte::detail {

double fast_grid_bytes_per_step(const BasisFunctions& basis, bool error_estimate) {
  const double per_grid = sizeof(double) * (1.0 + kNodes * basis.floquet_size());
  return per_grid * (error_estimate ? 1.5 : 1.0) + 2 * sizeof(double);  // + the design's nodes
}

FastGrid fast_grid(const BasisFunctions& basis, const Weights::Row& bound, const FastOptions& options,
                   double max_bytes) {
  const double T = basis.period();
  require_positive(T, "period T");
  const int nb = basis.hill_size(), nf = basis.floquet_size();
  auto tabulated = [&basis, nf](double t, double* f) {
    double all[kMaxBasis];
    basis.evaluate(t, all);
    for (int j = 0; j < nf; ++j) f[j] = all[j];
  };
  auto hill_part = [&basis, nb](double t, double* f) {
    double all[kMaxBasis];
    basis.evaluate(t, all);
    for (int j = 0; j < nb; ++j) f[j] = all[j];
  };
  const std::vector<double> breakpoints =
      checked_breakpoints(basis.breakpoints(), T, "basis '" + basis.name() + "'");
  const StepGrid steps =
      design_steps(T, nb, hill_part, bound.data(), StepRule{options.theta, options.min_steps},
                   max_bytes / fast_grid_bytes_per_step(basis, options.error_estimate),
                   basis.breakpoint_continuity() < 1 ? breakpoints : std::vector<double>{});
  FastGrid g;
  // Functions no cell weights (the gravity gradient's G when it is off or sigma = 0) are
  // left out of the kernel's sum: the same bits (x + 0 f = x), less work.
  g.hill_size = 1;
  for (int j = 0; j < nb; ++j) if (bound[j] != 0) g.hill_size = j + 1;
  const std::vector<double>& h = steps.h;
  g.table = tabulate(T, h, nf, tabulated, breakpoints);
  if (options.error_estimate) g.grids = error_grids(T, steps, nf, tabulated, breakpoints);
  return g;
}

void fast_cells(const FastGrid& g, const Weights* const* weights, const Weights::Row* const* hill, int n,
                FastCell* out) {
  const int nb = g.hill_size, nf = g.table.functions;
  double c[kLanes * 4] = {};  // lanes past n are propagated too (whole vectors): zeros, not garbage
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < nb; ++j) c[k * nb + j] = (*hill[k])[j];
  }
  double m[kLanes * 4];
  bool nonnegative[kLanes];
  double zeros[2 * kLanes];
  propagate(g.table, nb, n, c, m, nonnegative, zeros);
  double phi[kLanes], estimate[kLanes];
  if (g.grids) {
    extrapolate(*g.grids, nb, n, c, m, g.table.h.size(), estimate);
  } else {
    for (int k = 0; k < n; ++k) estimate[k] = std::numeric_limits<double>::quiet_NaN();
  }
  for (int k = 0; k < n; ++k) {
    // An overflowed propagator: +-inf keeps its sign (period doubling stays period
    // doubling); inf - inf gives nan, reported as +inf (hugely unstable, sign unknown).
    const double p = 0.5 * (m[4 * k] + m[4 * k + 3]);
    phi[k] = std::isnan(p) ? std::numeric_limits<double>::infinity() : p;
  }
  for (int k = 0; k < n; ++k) {
    FastCell& cell = out[k];
    cell.phi = phi[k];
    cell.estimate = estimate[k];
    cell.hill_nonnegative = nonnegative[k];
    cell.damping_integral = weighted_sum(weights[k]->damping, g.table.integral.data(), nf);
    cell.hill_integral = weighted_sum(*hill[k], g.table.integral.data(), nb);
    for (int i = 0; i < 4; ++i) cell.monodromy[i] = m[4 * k + i];
    // The zeros counted on the h grid, the end from the reported (extrapolated) monodromy:
    // the two agree to far better than the half-turn the count resolves.
    const double* x = &m[4 * k];
    const double turns[2] = {lifted_half_turns(1, 0, zeros[2 * k], x[0], x[2]),
                             lifted_half_turns(0, 1, zeros[2 * k + 1], x[1], x[3])};
    Eigen::Matrix2d hill;
    hill << x[0], x[1], x[2], x[3];
    cell.rotation_number = rotation_number(hill, turns);
  }
}

}  // namespace dipte::detail
