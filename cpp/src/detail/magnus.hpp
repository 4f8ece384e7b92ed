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

// Steps with h(t) sqrt(bound(t)) ~ theta (at most period / min_steps), placed by
// equidistributing sqrt(bound)/theta + min_steps/period over [0, period].
// At most max_steps steps (InputError naming the count otherwise), checked before the grid
// is allocated: the memory a chart may use bounds it.
std::vector<double> design_steps(double period, const std::function<double(double)>& bound,
                                 double theta, int min_steps, double max_steps = 5e7);

// The table of J basis functions, basis(t, out[J]), at the Gauss nodes of the steps h.
MagnusTable tabulate(double period, const std::vector<double>& h, int functions,
                     const std::function<void(double, double*)>& basis);

// Pairs of steps merged: the 2h grid for Richardson's error estimate.
std::vector<double> coarsen(const std::vector<double>& h);

// The error estimate of phi: the same cells propagated on the 2h and 4h grids (pairs and
// quadruples of the steps merged), tabulated once per chart.
//   e1 = phi_h - phi_2h, e2 = phi_2h - phi_4h, estimate = 2 max(|e1|, |e2| / 16) / 15.
// For 4th order, |e1| / 15 is the error and e2 = 16 e1. The |e2| / 16 term covers cells
// where the leading error term changes sign with the parameters (e1 ~ 0 by coincidence);
// the factor 2 covers the order reduction of coefficients that are only C1 (the PCHIP
// density: effective orders down to ~2.2 measured). Measured on DiPTE charts (60 x 20 and
// 200 x 3 cells) against a 4x finer grid: the estimate exceeds the error in 91 % of
// cells and the error exceeds it by at most 2.0x (with |e1| / 15 alone: 79 % and 114x);
// on smooth coefficients (Mathieu) it is 2x conservative (error / estimate 0.50-0.54).
struct ErrorGrids {
  MagnusTable coarse;   // 2h
  MagnusTable coarser;  // 4h
};
ErrorGrids error_grids(double period, const std::vector<double>& h, int functions,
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
