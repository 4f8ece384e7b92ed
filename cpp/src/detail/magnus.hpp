#pragma once
// The fast path's kernel: sixth-order Magnus steps for the Hill system
// X' = [[0, 1], [-b(t), 0]] X over one period, on a fixed step grid shared by every cell
// of a chart, with b(t) = sum_j c_j f_j(t) a linear combination of basis functions.
// Each step uses three values of b, b_1..b_3 at the Gauss-Legendre nodes of the step, and
// the sixth-order Gauss scheme of Blanes, Casas and Ros (see docs/model.md, "Fast path"):
//   alpha_1 = h A_2, alpha_2 = (sqrt(15) h / 3)(A_3 - A_1), alpha_3 = (10 h / 3)(A_3 - 2 A_2 + A_1),
//   C_1 = [alpha_1, alpha_2], C_2 = -[alpha_1, 2 alpha_3 + C_1] / 60,
//   Omega = alpha_1 + alpha_3 / 12 + [-20 alpha_1 - alpha_3 + C_1, alpha_2 + C_2] / 240,
// X <- exp(Omega) X; exp of the traceless 2x2 Omega is C(s) I + S(s) Omega with
// s = -det(Omega): C = cosh(sqrt s), S = sinh(sqrt s)/sqrt s, evaluated by their (entire)
// Taylor series when |s| is small, so the inner loop is polynomial and vectorises across
// cells. det exp = 1 exactly: the propagator is symplectic, like the true flow.
//
// The table does not hold the f_j sampled at the nodes but, per step, the scheme's
// dimensionless R_k (see the kernel) per unit weight of each f_j, from the moments of f_j's
// projection onto quadratics over the step, integrated piece by piece between the
// breakpoints (where some f_j or a derivative jumps). The scheme depends on b only through
// those moments, so with exact moments the first two Magnus terms are exact whatever b does
// inside the step (for this Hill structure the second term is linear in b), and a kink or a
// jump inside a step costs only higher-order terms.
#include <functional>
#include <vector>

namespace dipte::detail {

// The three Gauss-Legendre nodes of a step, as fractions of it: 1/2 -+ sqrt(15)/10 and 1/2.
inline constexpr int kNodes = 3;
inline constexpr double kSqrt15 = 3.872983346207417;

// A step grid over one period: step sizes h (summing to the period) and, per step,
// whether it ends a piece (at a breakpoint or at the period's end).
struct StepGrid {
  std::vector<double> h;
  std::vector<char> ends_piece;
};

struct MagnusTable {
  double period = 0;
  int functions = 0;             // J
  std::vector<double> h;         // step sizes, summing to the period [s]
  std::vector<double> inverse_h; // 1 / h [1/s]
  // g[(3 i + k) J + j]: R_{k+1} of step i for b = f_j (dimensionless). With mu_0..mu_2 the
  // Legendre moments of f_j over the step, (1 / h) int f_j P_k(tau) dt:
  // R_1 = -h^2 (mu_0 - 5 mu_2 / 2), R_2 = -6 h^2 mu_1, R_3 = -30 h^2 mu_2.
  std::vector<double> g;
  std::vector<double> integral;  // int_0^T f_j dt: the steps' zeroth moments summed
};

// What the steps must satisfy (FastOptions' fields of the same names).
struct StepRule {
  double theta;   // max phase advance per step [rad]
  int min_steps;  // at least this many steps per period
};

// Steps (sizes summing to the period) for b = sum_j w_j f_j with |w_j| <= bound[j], from the
// J basis functions basis(t, f[J]) sampled over the period: h sqrt(B(t)) <= theta with
// B = sum_j bound_j |f_j|, and at most T / min_steps; placed by equidistributing the density
// these imply, with a node at every breakpoint given (sorted, in [0, period):
// checked_breakpoints) and an even number of steps between two of them (and over the period
// without any), so that the 2h grid merges every step.
// At most max_steps steps (InputError naming the count otherwise), checked before the grid
// is allocated: the memory a chart may use bounds it.
StepGrid design_steps(double period, int functions, const std::function<void(double, double*)>& basis,
                                 const double* bound, const StepRule& rule, double max_steps = 5e7,
                                 const std::vector<double>& breakpoints = {});

// The table of J basis functions, basis(t, out[J]), on the steps h (Legendre moments by
// 5-point Gauss-Legendre on each piece of the step between the breakpoints).
MagnusTable tabulate(double period, const std::vector<double>& h, int functions,
                     const std::function<void(double, double*)>& basis,
                     const std::vector<double>& breakpoints = {});

// Pairs of steps within a piece merged: the 2h grid of Richardson's error estimate, with a
// node at every breakpoint that is a node of the h grid still.
StepGrid coarsen(const StepGrid& grid);

// The error estimate of phi: the same cells propagated on the 2h grid (pairs of steps
// merged), tabulated once per chart. For a sixth-order scheme phi_2h - phi_h is 63 times
// the error of phi_h; the estimate is twice that, 2 |phi_h - phi_2h| / 63 (the factor 2 a
// margin, measured in the README's "Floquet analysis").
struct ErrorGrids {
  MagnusTable coarse;  // 2h
};
ErrorGrids error_grids(double period, const StepGrid& grid, int functions,
                       const std::function<void(double, double*)>& basis,
                       const std::vector<double>& breakpoints = {});
// Given the `cells` cells' monodromies Phi_h on the h grid of `steps` steps, writes
// estimate[k], the estimate of phi_h's error, and replaces each monodromy by Richardson's
// extrapolation Phi_h + (Phi_h - Phi_2h) / 63, whose h^6 error term cancels: local
// extrapolation, as embedded Runge-Kutta pairs propagate their higher-order solution while
// estimating the lower-order one's error. The estimate then bounds the reported phi's error
// with room to spare (measured in the README), and the extrapolated Phi_H is symplectic
// only to about that accuracy (det Phi_H = 1 + O(|Phi_h - Phi_2h| / 63)).
void extrapolate(const ErrorGrids& grids, int functions, int cells, const double* c, double* monodromy,
                 std::size_t steps, double* estimate);
// 2 |phi_h - phi_2h| / 63 + rounding.
double richardson_estimate(double phi_h, double phi_2h, double rounding);
// A bound on the rounding error of phi after `steps` steps: steps u max |Phi_ij| (u = 2^-53),
// the error of one product of 2x2 matrices of the propagator's size, once per step. Below
// it the difference of two grids is noise, not discretisation error.
double rounding_floor(std::size_t steps, const double* monodromy);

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
// the monodromy (4 values, row major) and, unless `nonnegative` is null (the fine pass),
// whether b's projections are >= 0 at every Gauss node (for Lyapunov's b >= 0: like the
// node samples they replaced, a test at the nodes, not a bound on b between them) and in
// zeros[2 cell + c] the number of zeros of beta crossed by column c of X (the count the
// lifted rotation number needs: lifted_half_turns). `zeros` is null exactly when
// `nonnegative` is. A cell whose propagator overflows double range gets +-inf or nan in
// its monodromy.
void propagate(const MagnusTable& table, int functions, int cells, const double* c,
               double* monodromy, bool* nonnegative, double* zeros);
// The same with a given variant (which must be supported): for the tests of bit identity.
void propagate_with(Simd simd, const MagnusTable& table, int functions, int cells, const double* c,
                    double* monodromy, bool* nonnegative, double* zeros);

// The per-ISA kernels (internal; functions <= 4, already checked).
void propagate_baseline(const MagnusTable&, int, int, const double*, double*, bool*, double*);
void propagate_avx2(const MagnusTable&, int, int, const double*, double*, bool*, double*);
void propagate_avx512(const MagnusTable&, int, int, const double*, double*, bool*, double*);

}  // namespace dipte::detail
