#pragma once
// The fast path for affine systems, shared by floquet_fast, the charts and the stability
// margins: one step grid and table per basis (designed from bounds on the weights), then
// any number of cells, kLanes at a time, each cell only a set of weights.
#include <optional>
#include <vector>

#include "detail/magnus.hpp"
#include "dipte/floquet.hpp"
#include "dipte/periodic_system.hpp"

namespace dipte::detail {

struct FastGrid {
  MagnusTable table;                // the first floquet_size() basis functions at the Gauss nodes
  std::optional<ErrorGrids> grids;  // the 2h grid, when the estimate is on
  int hill_size = 0;                // basis functions b needs: the last one any cell weights, + 1
};

// bound[j] >= |w_b[j]| for every cell the grid will serve: the steps follow
// sqrt(sum_j bound[j] |f_j(t)|) / theta.
// max_bytes bounds the tables (all three grids): the step count is checked against it
// before anything is allocated.
FastGrid fast_grid(const BasisFunctions& basis, const Weights::Row& bound, const FastOptions& options,
                   double max_bytes = 1e300);
// Bytes of the tables per step: h and the Gauss-node values, on the h and 2h grids.
double fast_grid_bytes_per_step(const BasisFunctions& basis, bool error_estimate);

struct FastCell {
  double phi;               // tr(Phi_H) / 2 (+inf when the propagator overflowed)
  double estimate;          // error estimate of phi (nan when off)
  double rotation_number;   // lifted rho [half-turns per period] (dipte/rotation.hpp); nan when the monodromy is
  bool hill_nonnegative;    // b >= 0 at every Gauss node (of b's projections onto quadratics)
  double damping_integral;  // int_0^T d dt
  double hill_integral;     // int_0^T b dt
  double monodromy[4];      // Phi_H, row major (extrapolated from the h and 2h grids with the estimate on)
};

// n <= kLanes cells with the given weights and hill[k] = hill_weights(*weights[k], basis).
void fast_cells(const FastGrid& grid, const Weights* const* weights, const Weights::Row* const* hill, int n,
                FastCell* out);

}  // namespace dipte::detail
