#pragma once
// The fast path's kernel: fourth-order Magnus steps for the Hill system
// X' = [[0, 1], [-b(t), 0]] X over one period, on a fixed step grid shared by every cell
// of a chart, with b(t) = sum_j c_j f_j(t) a linear combination of basis functions
// tabulated once at the two Gauss nodes of every step. Each step is
//   Omega = (h/2)(A1 + A2) + (sqrt(3)/12) h^2 [A2, A1],   X <- exp(Omega) X,
// and exp of the traceless 2x2 Omega is C(s) I + S(s) Omega with s = -det(Omega):
// C = cosh(sqrt s), S = sinh(sqrt s)/sqrt s, evaluated by their (entire) Taylor series when
// |s| is small, so the inner loop is polynomial and vectorises across cells. det exp = 1
// exactly: the propagator is symplectic, like the true flow.
#include <functional>
#include <vector>

namespace dipte::detail {

inline constexpr double kSqrt3 = 1.7320508075688772;  // Gauss nodes and the Magnus commutator

struct MagnusTable {
  double period = 0;
  int functions = 0;        // J
  std::vector<double> h;    // step sizes, summing to the period
  std::vector<double> f;    // f[(2 i + g) J + j]: basis j at Gauss node g of step i
};

// A step grid over one period: step sizes h (summing to the period) and, per step,
// whether it ends a piece (at a breakpoint or at the period's end).
struct StepGrid {
  std::vector<double> h;
  std::vector<char> ends_piece;
};

// What the steps must satisfy (FastOptions' fields of the same names).
struct StepRule {
  double theta;   // max phase advance per step [rad]
  int min_steps;  // at least this many steps per period
};

// Steps for b = sum_j w_j f_j with |w_j| <= bound[j], from the J basis functions
// basis(t, f[J]) sampled over the period: h sqrt(B(t)) <= theta with B = sum_j bound_j |f_j|,
// and at most T / min_steps; placed by equidistributing the density these imply, with a node at every
// breakpoint (sorted, in [0, period): checked_breakpoints) and a multiple of 4 steps
// between two of them (so that the 2h and 4h grids have every breakpoint as a node too).
// At most max_steps steps (InputError naming the count otherwise), checked before the grid
// is allocated: the memory a chart may use bounds it.
StepGrid design_steps(double period, int functions, const std::function<void(double, double*)>& basis,
                      const double* bound, const StepRule& rule, double max_steps = 5e7,
                      const std::vector<double>& breakpoints = {});

// The table of J basis functions, basis(t, out[J]), at the Gauss nodes of the steps h.
MagnusTable tabulate(double period, const std::vector<double>& h, int functions,
                     const std::function<void(double, double*)>& basis);

// Pairs of steps within a piece merged (a piece's odd last step stays alone): the 2h grid
// for Richardson's error estimate, with a node at every breakpoint still.
StepGrid coarsen(const StepGrid& grid);

// The error estimate of phi: the same cells propagated on the 2h and 4h grids (pairs and
// quadruples of the steps merged), tabulated once per chart.
//   e1 = phi_h - phi_2h, e2 = phi_2h - phi_4h, estimate = 2 max(|e1|, |e2| / 16) / 15.
// For 4th order, |e1| / 15 is the error and e2 = 16 e1. The |e2| / 16 term covers cells
// where the leading error term changes sign with the parameters (e1 ~ 0 by coincidence);
// the factor 2 is a margin. With breakpoints as nodes of all three grids, measured on 100
// random DiPTE cells (PCHIP and linear-in-log density, gravity gradient on) against a grid
// 8x finer: error / estimate at most 0.57 (README, "Floquet analysis").
struct ErrorGrids {
  MagnusTable coarse;   // 2h
  MagnusTable coarser;  // 4h
};
ErrorGrids error_grids(double period, const StepGrid& grid, int functions,
                       const std::function<void(double, double*)>& basis);
// Writes estimate[k] for the `cells` cells of c (as propagate), given phi on the h grid.
void estimate_errors(const ErrorGrids& grids, int functions, int cells, const double* c, const double* phi,
                     double* estimate);
double richardson_estimate(double phi_h, double phi_2h, double phi_4h);

// Cells per batch: the lanes of the vectorised loop. Results never depend on a cell's
// batch (every lane runs the same IEEE operations), so charts are bit-identical for
// any thread count and any batching.
inline constexpr int kLanes = 8;

// The instruction sets the kernel is compiled for (cpp/src/kernels/). Every variant gives
// bit-identical results; the fastest one this CPU supports is used, unless the environment
// variable DIPTE_SIMD (baseline, avx2 or avx512) names another, e.g. to measure the gain.
enum class Simd { baseline, avx2, avx512 };
const char* simd_name(Simd simd);
bool simd_supported(Simd simd);  // compiled in and supported by this CPU
Simd simd_in_use();              // throws when DIPTE_SIMD is unknown or unsupported

// Propagates `cells` <= kLanes cells with b = sum_{j < functions} c[cell functions + j] f_j
// (the table may hold more functions than b uses, e.g. for quadratures). Writes per cell
// the monodromy (4 values, row major) and min over the Gauss nodes of b (for Lyapunov's
// b >= 0). A cell whose propagator overflows double range gets +-inf or nan in its monodromy.
void propagate(const MagnusTable& table, int functions, int cells, const double* c,
               double* monodromy, double* min_b);
// The same with a given variant (which must be supported): for the tests of bit identity.
void propagate_with(Simd simd, const MagnusTable& table, int functions, int cells, const double* c,
                    double* monodromy, double* min_b);

// The per-ISA kernels (internal; functions <= 4, already checked).
void propagate_baseline(const MagnusTable&, int, int, const double*, double*, double*);
void propagate_avx2(const MagnusTable&, int, int, const double*, double*, double*);
void propagate_avx512(const MagnusTable&, int, int, const double*, double*, double*);

}  // namespace dipte::detail
