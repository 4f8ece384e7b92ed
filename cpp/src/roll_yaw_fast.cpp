// The roll-yaw fast path (docs/model.md, "Roll and yaw: fast path"): the 4 x 4 monodromy of
// x' = A(t) x by the sixth-order Magnus scheme of the pitch fast path (detail/magnus.hpp),
// written for a general 4 x 4 A, on a fixed step grid; the reference pitch alpha(t) integrated
// on the same grid by three-stage Gauss-Legendre collocation (order 6, as the periodic motion's
// fast path) from the periodic state that periodic_motion found; Richardson's estimate from the
// 2h grid (pairs of steps merged, the reference integrated there too), and the monodromy
// extrapolated from both, as the pitch path does.
#include <algorithm>
#include <functional>
#include <memory>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "detail/magnus.hpp"
#include "detail/periodic_motion_grid.hpp"
#include "detail/quintic_hermite.hpp"
#include "detail/roll_yaw_reference.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/parameters.hpp"
#include "dipte/periodic_system.hpp"
#include "dipte/roll_yaw.hpp"

namespace dipte {
namespace {

using detail::kSqrt15;
using Matrix4 = Eigen::Matrix4d;

// Gauss-Legendre: nodes c, weights b and the collocation matrix a (Hairer, Norsett and Wanner,
// "Solving ODEs I", II.7).
constexpr double kC[3] = {0.5 - kSqrt15 / 10, 0.5, 0.5 + kSqrt15 / 10};
constexpr double kB[3] = {5.0 / 18, 4.0 / 9, 5.0 / 18};
constexpr double kA[3][3] = {{5.0 / 36, 2.0 / 9 - kSqrt15 / 15, 5.0 / 36 - kSqrt15 / 30},
                             {5.0 / 36 + kSqrt15 / 24, 2.0 / 9, 5.0 / 36 - kSqrt15 / 24},
                             {5.0 / 36 + kSqrt15 / 30, 2.0 / 9 + kSqrt15 / 15, 5.0 / 36}};

// The functions of time a roll-yaw step reads at one time: the basis values and the
// environment's two rates [rad/s]. Tabulated once per grid (the orbit and the atmosphere are
// most of a cell's cost: a chart's cells that share them share the table).
struct Node {
  double f[kMaxBasis];
  double flow_rate, air_rate;
};

Node node_at(const PitchModel& model, double t) {
  Node n{};
  model.basis().evaluate(t, n.f);
  const Environment env = model.source().at(t);
  n.flow_rate = env.flow_direction_rate, n.air_rate = env.air_turn_rate;
  return n;
}

// A step grid with its table: the Gauss nodes of every step, and (about the periodic motion)
// the step ends, at the times propagate() reaches them (t0 the running sum of the steps, the
// last step ending at the period exactly).
struct Table {
  std::vector<double> h;
  std::vector<Node> nodes;  // 3 a step
  std::vector<Node> ends;   // steps + 1 (empty about alpha = 0)
};

Table tabulate(const PitchModel& model, const std::vector<double>& h, double period, bool ends) {
  Table table{h, {}, {}};
  table.nodes.reserve(3 * h.size());
  if (ends) table.ends.reserve(h.size() + 1);
  double t0 = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double step = i + 1 == h.size() ? period - t0 : h[i];
    for (int k = 0; k < 3; ++k) table.nodes.push_back(node_at(model, t0 + kC[k] * step));
    if (ends) table.ends.push_back(node_at(model, t0));
    if (ends && i + 1 == h.size()) table.ends.push_back(node_at(model, t0 + step));
    t0 += step;
  }
  return table;
}

// D^-1 A D / w with D = diag(1, 1, w, w): the time in units of 1 / w as well. The angle-rate
// block (1 w / w) is unchanged; the rate-angle block is over w^2, the rate-rate over w.
Matrix4 scaled(Matrix4 A, double w) {
  A.block<2, 2>(2, 0) /= w * w;
  A.block<2, 2>(2, 2) /= w;
  return A;
}

// One cell's coefficient evaluation: A(t) of the scaled state (phi, psi, phi' / w, psi' / w),
// w = 2 pi / T, whose entries are dimensionless per unit w t (the matrix the invariants are
// taken of: a similarity, the same multipliers).
struct Cell {
  const PitchModel& model;
  const MomentCurve* curve;
  RollYawTerms terms;
  bool periodic;
  double w;

  // alpha'' [rad/s^2] of the nonlinear pitch at a node.
  double pitch_acceleration(const Node& n, double alpha, double rate) const {
    return nonlinear_acceleration_from_basis(model, curve, n.f, alpha, rate).total();
  }
  // A of the scaled state at a node about the reference (alpha, alpha') [rad, rad/s].
  Matrix4 scaled_matrix(const Node& n, double alpha, double rate) const {
    RollYawState x{n.f, n.flow_rate, n.air_rate, 0, 0, 0};
    if (periodic) x.alpha = alpha, x.alpha_rate = rate, x.alpha_accel = pitch_acceleration(n, alpha, rate);
    return scaled(roll_yaw_matrix(terms, x), w);
  }
};

// exp(Omega) by its Taylor series, after halving Omega until ||Omega||_1 <= 1/2 (then
// squaring back): the terms are summed until the next is below 2^-60 of 1 (degree <= 18 at 1/2).
Matrix4 expm(const Matrix4& omega) {
  double norm = omega.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  Matrix4 x = omega;
  while (norm > 0.5) x *= 0.5, norm *= 0.5, ++squarings;
  Matrix4 result = Matrix4::Identity(), term = Matrix4::Identity();
  double bound = 1;
  for (int k = 1; k <= 30; ++k) {
    term = (term * x) / k;
    result += term;
    bound *= norm / k;
    if (bound < 0x1p-60) break;
  }
  for (int i = 0; i < squarings; ++i) result = result * result;
  return result;
}

Matrix4 commutator(const Matrix4& a, const Matrix4& b) { return a * b - b * a; }

// One sixth-order Magnus step from A at the three Gauss nodes (dimensionless step hw = h w).
Matrix4 magnus_step(const Matrix4 (&A)[3], double hw) {
  const Matrix4 a1 = hw * A[1], a2 = (kSqrt15 * hw / 3) * (A[2] - A[0]), a3 = (10 * hw / 3) * (A[2] - 2 * A[1] + A[0]);
  const Matrix4 c1 = commutator(a1, a2);
  const Matrix4 c2 = commutator(a1, 2 * a3 + c1) / -60.0;
  const Matrix4 omega = a1 + a3 / 12 + commutator(-20 * a1 - a3 + c1, a2 + c2) / 240;
  return expm(omega);
}

struct Propagation {
  Matrix4 M;             // the scaled monodromy
  double trace_integral; // int_0^T tr A dt [-] (tr of the unscaled A: the similarity keeps it up to the w factor)
};

// The scaled monodromy on a tabulated grid, the reference integrated on the same grid.
Propagation propagate(const Cell& cell, const Table& table, double alpha0, double rate0) {
  const std::vector<double>& h = table.h;
  Matrix4 X = Matrix4::Identity();
  double alpha = alpha0, rate = rate0, trace = 0;
  // The same running sum as tabulate(): the last step ends at the period.
  double t0 = 0;
  const double period = cell.model.period();
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double step = i + 1 == h.size() ? period - t0 : h[i];
    const Node* nodes = &table.nodes[3 * i];
    double node_alpha[3] = {0, 0, 0}, node_rate[3] = {0, 0, 0};
    if (cell.periodic) {
      // Collocation stages by fixed-point iteration on the stage accelerations: h times the
      // Lipschitz constant is about theta^2 (the grid's design), so each sweep gains about
      // that factor; to rounding (a relative 1e-15 change) within at most 50 sweeps.
      // The start: Euler from the step's start.
      double acc[3], stage_rate[3], stage_alpha[3];
      for (int k = 0; k < 3; ++k) acc[k] = cell.pitch_acceleration(nodes[k], alpha + kC[k] * step * rate, rate);
      for (int sweep = 0; sweep < 50; ++sweep) {
        for (int k = 0; k < 3; ++k) {
          stage_rate[k] = rate + step * (kA[k][0] * acc[0] + kA[k][1] * acc[1] + kA[k][2] * acc[2]);
        }
        for (int k = 0; k < 3; ++k) {
          stage_alpha[k] = alpha + step * (kA[k][0] * stage_rate[0] + kA[k][1] * stage_rate[1] + kA[k][2] * stage_rate[2]);
        }
        double change = 0, scale = 0;
        for (int k = 0; k < 3; ++k) {
          const double a = cell.pitch_acceleration(nodes[k], stage_alpha[k], stage_rate[k]);
          change = std::max(change, std::abs(a - acc[k]));
          scale = std::max(scale, std::abs(a));
          acc[k] = a;
        }
        if (!std::isfinite(change)) {
          throw SolverError("roll-yaw fast path: the reference pitch is not finite at t = " + format_value(t0) + " s");
        }
        if (change <= 1e-15 * scale) break;
      }
      for (int k = 0; k < 3; ++k) {
        stage_rate[k] = rate + step * (kA[k][0] * acc[0] + kA[k][1] * acc[1] + kA[k][2] * acc[2]);
      }
      for (int k = 0; k < 3; ++k) {
        stage_alpha[k] = alpha + step * (kA[k][0] * stage_rate[0] + kA[k][1] * stage_rate[1] + kA[k][2] * stage_rate[2]);
      }
      const double alpha1 = alpha + step * (kB[0] * stage_rate[0] + kB[1] * stage_rate[1] + kB[2] * stage_rate[2]);
      const double rate1 = rate + step * (kB[0] * acc[0] + kB[1] * acc[1] + kB[2] * acc[2]);
      // The stages are accurate to O(h^4) only (stage order 3); the step ends to O(h^7) locally.
      // The values at the nodes from the quintic Hermite interpolant of (alpha, alpha', alpha'')
      // at the ends: O(h^6), the scheme's order.
      const double acc0 = cell.pitch_acceleration(table.ends[i], alpha, rate);
      const double acc1 = cell.pitch_acceleration(table.ends[i + 1], alpha1, rate1);
      for (int k = 0; k < 3; ++k) {
        const detail::HermitePoint x = detail::quintic_hermite(kC[k], step, alpha, rate, acc0, alpha1, rate1, acc1);
        node_alpha[k] = x.value, node_rate[k] = x.rate;
      }
      alpha = alpha1, rate = rate1;
    }
    Matrix4 A[3];
    for (int k = 0; k < 3; ++k) {
      A[k] = cell.scaled_matrix(nodes[k], node_alpha[k], node_rate[k]);
      trace += step * kB[k] * A[k].trace() * cell.w;  // tr of D^-1 A D / w is tr A / w
    }
    X = magnus_step(A, step * cell.w) * X;
    t0 += step;
  }
  return {X, trace};
}

}  // namespace

Eigen::Matrix4d roll_yaw_matrix_at(const PitchModel& model, double t, double alpha, double alpha_rate,
                                   double alpha_accel) {
  require_finite(t, "roll-yaw matrix time t [s]");
  double f[kMaxBasis];
  model.basis().evaluate(t, f);
  const Environment env = model.source().at(t);
  const RollYawState x{f, env.flow_direction_rate, env.air_turn_rate, alpha, alpha_rate, alpha_accel};
  return roll_yaw_matrix(roll_yaw_terms(model.vehicle(), model.coefficients(), model.options()), x);
}

RollYawOptions roll_yaw_chart_options() {
  RollYawOptions o;
  o.path = SweepPath::fast;
  return o;
}

namespace {

void check_fast(const RollYawOptions& o) {
  require_positive(o.boundary_tolerance, "boundary tolerance");
  require_positive(o.fast.theta, "roll-yaw fast path theta [rad per step]");
  if (!o.fast.error_estimate) {
    throw InputError("roll-yaw fast path: fast.error_estimate = false (the class is decided from the estimate: "
                     "expected true)");
  }
}

Cell make_cell(const PitchModel& model, const std::optional<MomentCurve>& curve, const RollYawOptions& o) {
  return Cell{model, curve ? &*curve : nullptr, roll_yaw_terms(model.vehicle(), model.coefficients(), model.options()),
              o.reference == RollYawReference::periodic_motion, 2 * pi / model.period()};
}

// The grid's density [rad^2/s^2] from a scaled A at alpha = 0 and the pitch's variational
// |d alpha'' / d alpha| + (d alpha'' / d alpha')^2 / 4 there [in w^2] (0 about alpha = 0):
// the scaled A's largest stiffness row sum plus its largest rate row sum squared (the
// roll-yaw frequencies squared, in w^2), and the pitch's beside it for the reference.
double density(const Matrix4& A, double pitch, double w) {
  double stiff = 0, damp = 0;
  for (int row = 2; row < 4; ++row) {
    stiff = std::max(stiff, std::abs(A(row, 0)) + std::abs(A(row, 1)));
    damp = std::max(damp, std::abs(A(row, 2)) + std::abs(A(row, 3)));
  }
  // In units of w^2 per (w t)^2; design_steps wants a rate squared per s^2.
  return (stiff + damp * damp + pitch) * w * w;
}

// The grid of `density` (the phase advance per step h sqrt(B(t)) <= theta, sampled as the pitch
// path's design, design_steps) and its tables on the h and 2h grids.
// Nodes at the breakpoints about the periodic motion (the reference's collocation is of order
// 6 only on smooth steps: measured, a kink of the profile inside a step made Richardson's
// estimate 3 to 7 times too small), and about alpha = 0 only where a basis function itself
// jumps (continuity < 1), as the pitch path's grid: there a node at every profile node (2 km
// apart) would set the step count (about 1000 a period on the DiPTE orbit, against about 200
// from theta) and the Magnus steps keep their estimate across a kink (checked against CVODE).
std::pair<Table, Table> design(const PitchModel& model, bool periodic, const RollYawOptions& o,
                               const std::function<double(const Node&)>& density_at) {
  const double T = model.period();
  const std::vector<double> breakpoints =
      periodic || model.basis().breakpoint_continuity() < 1
          ? checked_breakpoints(model.basis().breakpoints(), T, "the roll-yaw basis")
          : std::vector<double>{};
  auto scale = [&](double t, double* out) { out[0] = density_at(node_at(model, t)); };
  const double one = 1;
  const detail::StepGrid grid =
      detail::design_steps(T, 1, scale, &one, detail::StepRule{o.fast.theta, o.fast.min_steps}, 5e7, breakpoints);
  check_interrupt("roll-yaw fast path");
  return {tabulate(model, grid.h, T, periodic), tabulate(model, detail::coarsen(grid).h, T, periodic)};
}

}  // namespace

namespace detail {

struct RollYawFastGrid {
  Table fine, coarse;
  std::shared_ptr<const PeriodicMotionGrid> motion;  // the periodic reference's (fast motion only)
};

std::shared_ptr<const RollYawFastGrid> roll_yaw_fast_grid(const std::vector<PitchModel>& cells,
                                                          const std::optional<MomentCurve>& curve,
                                                          const RollYawOptions& o) {
  check_fast(o);
  if (cells.empty()) throw InputError("roll-yaw fast grid: no cells");
  const bool periodic = o.reference == RollYawReference::periodic_motion;
  // The reference's refusal (the periodic motion without the kepler forcing) before any design.
  if (periodic && cells[0].forcing() != Forcing::kepler) (void)roll_yaw_reference(cells[0], curve, o);
  const double w = 2 * pi / cells[0].period();
  // A is affine in the terms at a fixed reference (roll_yaw_matrix): A = A(0) + sum_j T_j G_j,
  // G_j = A(e_j) - A(0), so |A_rc| <= |A(0)_rc| + sum_j max over the cells |T_j| |G_j,rc| bounds
  // every cell's entries (the pitch chart's bound on the weights), at 11 evaluations a sample
  // whatever the cell count.
  constexpr double RollYawTerms::*kTerms[] = {&RollYawTerms::k_roll,   &RollYawTerms::k_yaw,
                                              &RollYawTerms::gravity_roll, &RollYawTerms::gravity_yaw,
                                              &RollYawTerms::roll_beta, &RollYawTerms::roll_p,
                                              &RollYawTerms::roll_r,   &RollYawTerms::yaw_beta,
                                              &RollYawTerms::yaw_p,    &RollYawTerms::yaw_r};
  RollYawTerms largest{};
  std::vector<Cell> each;
  each.reserve(cells.size());
  for (const PitchModel& m : cells) {
    each.push_back(make_cell(m, curve, o));
    for (auto term : kTerms) largest.*term = std::max(largest.*term, std::abs(each.back().terms.*term));
  }
  auto bound = [&](const Node& n) {
    const RollYawState x{n.f, n.flow_rate, n.air_rate, 0, 0, 0};
    const Matrix4 zero = scaled(roll_yaw_matrix(RollYawTerms{}, x), w);
    Matrix4 A = zero.cwiseAbs();
    for (auto term : kTerms) {
      RollYawTerms unit{};
      unit.*term = 1;
      A += largest.*term * (scaled(roll_yaw_matrix(unit, x), w) - zero).cwiseAbs();
    }
    // About the periodic motion the pitch's, the largest over the cells (one evaluation a cell
    // with its slopes), and alpha''(0, 0) in A's theta' entries (2, 1) and (3, 0): A is affine
    // in it as well.
    double pitch = 0, accel = 0;
    if (periodic) {
      for (const Cell& c : each) {
        NonlinearSlopes slopes;
        accel = std::max(accel, std::abs(nonlinear_acceleration_from_basis(c.model, c.curve, n.f, 0, 0, &slopes).total()));
        pitch = std::max(pitch, std::abs(slopes.alpha) + 0.25 * slopes.rate * slopes.rate);
      }
      A(2, 1) += accel / (w * w), A(3, 0) += accel / (w * w);
    }
    return density(A, pitch / (w * w), w);
  };
  auto [fine, coarse] = design(cells[0], periodic, o, bound);
  // The periodic reference's Newton shooting on one grid and basis table too (its design and
  // tabulation were a quarter of its cost).
  std::shared_ptr<const PeriodicMotionGrid> motion;
  if (periodic && o.motion.fast) {
    motion = periodic_motion_grid(cells, curve, o.motion);
  }
  return std::make_shared<const RollYawFastGrid>(RollYawFastGrid{std::move(fine), std::move(coarse), std::move(motion)});
}

RollYawResult roll_yaw_floquet_fast(const RollYawFastGrid& grid, const PitchModel& model,
                                    const std::optional<MomentCurve>& curve, const RollYawOptions& o) {
  check_fast(o);
  return roll_yaw_fast_on(grid, model, curve, o, roll_yaw_reference(model, curve, o, grid.motion.get()));
}

RollYawResult roll_yaw_fast_on(const RollYawFastGrid& grid, const PitchModel& model,
                               const std::optional<MomentCurve>& curve, const RollYawOptions& o, RollYawResult r) {
  const Cell cell = make_cell(model, curve, o);
  r.path = SweepPath::fast;
  r.stats = IntegratorStats{};
  r.steps = static_cast<long>(grid.fine.h.size());
  const Propagation fine = propagate(cell, grid.fine, r.reference_alpha0, r.reference_alpha_rate0);
  const Propagation rough = propagate(cell, grid.coarse, r.reference_alpha0, r.reference_alpha_rate0);
  const std::size_t steps = grid.fine.h.size();
  if (!fine.M.allFinite() || !rough.M.allFinite()) {
    throw SolverError("roll-yaw fast path: the monodromy overflows (max |entry| " +
                      format_value(fine.M.cwiseAbs().maxCoeff()) + "): hugely unstable, no class decided");
  }
  // Richardson: M_2h - M_h is 63 times M_h's error for a sixth-order scheme; the estimate is
  // twice that (the pitch path's margin), plus the rounding of `steps` products of matrices of
  // M's size. The reported monodromy is the extrapolation M_h + (M_h - M_2h) / 63.
  const double largest = fine.M.cwiseAbs().maxCoeff();
  const double rounding = static_cast<double>(steps) * 0x1p-53 * 4 * std::max(1.0, largest);
  const Matrix4 Ms = fine.M + (fine.M - rough.M) / 63;
  r.error_estimate = 2 * (fine.M - rough.M).cwiseAbs().maxCoeff() / 63 + rounding;
  const auto c = roll_yaw_invariants(fine.M), c_rough = roll_yaw_invariants(rough.M);
  // The invariants' estimate the same way, with the rounding floor of the pitch path's form
  // (steps u times the largest invariant): the difference of the two grids holds their
  // rounding as well, and a first-order bound through ||M||^3 would be far above both where
  // M is large (R = 5e4: tau 1e9, every class neutral).
  double largest_invariant = 1;
  for (int k = 0; k < 4; ++k) largest_invariant = std::max(largest_invariant, std::abs(c[k]));
  r.invariant_error = static_cast<double>(steps) * 0x1p-53 * largest_invariant;
  double change = 0;
  for (int k = 0; k < 4; ++k) change = std::max(change, 2 * std::abs(c[k] - c_rough[k]) / 63);
  r.invariant_error += change;
  // Back to (phi, psi, phi', psi') in rad and rad/s: M = D Ms D^-1, D = diag(1, 1, w, w).
  const Eigen::Vector4d unit(1, 1, cell.w, cell.w);
  r.monodromy = unit.asDiagonal() * Ms * unit.cwiseInverse().asDiagonal();
  r.damping_integral = fine.trace_integral;
  r.det_error = std::abs(Ms.determinant() / std::exp(fine.trace_integral) - 1);
  r.spectrum = roll_yaw_spectrum(Ms, r.error_estimate, o.boundary_tolerance, r.invariant_error);
  return r;
}

}  // namespace detail

RollYawResult roll_yaw_floquet_fast(const PitchModel& model, const std::optional<MomentCurve>& curve,
                                    const RollYawOptions& o) {
  check_fast(o);
  const Cell cell = make_cell(model, curve, o);
  RollYawResult reference = detail::roll_yaw_reference(model, curve, o);
  // The point's own grid: its density (the pitch's slopes by central differences about
  // alpha = 0: a design density only, its accuracy does not enter the result).
  auto own = [&cell](const Node& n) {
    double pitch = 0;
    if (cell.periodic) {
      constexpr double d = 1e-4;
      const double k = (cell.pitch_acceleration(n, d, 0) - cell.pitch_acceleration(n, -d, 0)) / (2 * d);
      const double c = (cell.pitch_acceleration(n, 0, d * cell.w) - cell.pitch_acceleration(n, 0, -d * cell.w)) /
                       (2 * d * cell.w);
      pitch = (std::abs(k) + 0.25 * c * c) / (cell.w * cell.w);
    }
    return density(cell.scaled_matrix(n, 0, 0), pitch, cell.w);
  };
  auto [fine, coarse] = design(model, cell.periodic, o, own);
  return detail::roll_yaw_fast_on(detail::RollYawFastGrid{std::move(fine), std::move(coarse), nullptr}, model, curve, o,
                                  std::move(reference));
}

}  // namespace dipte
