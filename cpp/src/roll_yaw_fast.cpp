// The roll-yaw fast path (docs/model.md, "Roll and yaw: fast path"): the 4 x 4 monodromy of
// x' = A(t) x by the sixth-order Magnus scheme of the pitch fast path (detail/magnus.hpp),
// written for a general 4 x 4 A, on a fixed step grid; the reference pitch alpha(t) integrated
// on the same grid by three-stage Gauss-Legendre collocation (order 6, as the periodic motion's
// fast path) from the periodic state that periodic_motion found; Richardson's estimate from the
// 2h grid (pairs of steps merged, the reference integrated there too), and the monodromy
// extrapolated from both, as the pitch path does.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "detail/magnus.hpp"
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

// One cell's coefficient evaluation: A(t) of the scaled state (phi, psi, phi' / w, psi' / w),
// w = 2 pi / T, whose entries are dimensionless per unit w t (the matrix the invariants are
// taken of: a similarity, the same multipliers).
struct Cell {
  const PitchModel& model;
  const MomentCurve* curve;
  RollYawTerms terms;
  bool periodic;
  double w;
  double f[kMaxBasis];

  // alpha'' [rad/s^2] of the nonlinear pitch at t (the basis values f already at t).
  double pitch_acceleration(double alpha, double rate) {
    return nonlinear_acceleration_from_basis(model, curve, f, alpha, rate).total();
  }
  // A of the scaled state at t about the reference (alpha, alpha') [rad, rad/s]; basis values at t.
  Matrix4 scaled_matrix(double t, double alpha, double rate) {
    model.basis().evaluate(t, f);
    const Environment env = model.source().at(t);
    RollYawState x{f, env.flow_direction_rate, env.air_turn_rate, 0, 0, 0};
    if (periodic) x.alpha = alpha, x.alpha_rate = rate, x.alpha_accel = pitch_acceleration(alpha, rate);
    Matrix4 A = roll_yaw_matrix(terms, x);
    // D^-1 A D / w with D = diag(1, 1, w, w): the time in units of 1 / w as well.
    // The angle-rate block (1 w / w) is unchanged; the rate-angle block is over w^2, the rate-rate over w.
    A.block<2, 2>(2, 0) /= w * w;
    A.block<2, 2>(2, 2) /= w;
    return A;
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

// The scaled monodromy on the step grid h, the reference integrated on the same grid.
Propagation propagate(Cell& cell, const std::vector<double>& h, double period, double alpha0, double rate0) {
  Matrix4 X = Matrix4::Identity();
  double alpha = alpha0, rate = rate0, t0 = 0, trace = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double step = i + 1 == h.size() ? period - t0 : h[i];
    double node_alpha[3] = {0, 0, 0}, node_rate[3] = {0, 0, 0};
    if (cell.periodic) {
      // Collocation stages by fixed-point iteration on the stage accelerations: h times the
      // Lipschitz constant is about theta^2 (the grid's design), so each sweep gains about
      // that factor; to rounding (a relative 1e-15 change) within at most 50 sweeps.
      // The basis values at the nodes are kept per node: evaluated once, reused by every sweep.
      // The start: Euler from the step's start.
      double acc[3], stage_rate[3], stage_alpha[3], nodes_f[3][kMaxBasis];
      for (int k = 0; k < 3; ++k) {
        cell.model.basis().evaluate(t0 + kC[k] * step, nodes_f[k]);
        std::copy_n(nodes_f[k], kMaxBasis, cell.f);
        acc[k] = cell.pitch_acceleration(alpha + kC[k] * step * rate, rate);
      }
      for (int sweep = 0; sweep < 50; ++sweep) {
        for (int k = 0; k < 3; ++k) {
          stage_rate[k] = rate + step * (kA[k][0] * acc[0] + kA[k][1] * acc[1] + kA[k][2] * acc[2]);
        }
        for (int k = 0; k < 3; ++k) {
          stage_alpha[k] = alpha + step * (kA[k][0] * stage_rate[0] + kA[k][1] * stage_rate[1] + kA[k][2] * stage_rate[2]);
        }
        double change = 0, scale = 0;
        for (int k = 0; k < 3; ++k) {
          std::copy_n(nodes_f[k], kMaxBasis, cell.f);
          const double a = cell.pitch_acceleration(stage_alpha[k], stage_rate[k]);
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
      cell.model.basis().evaluate(t0, cell.f);
      const double acc0 = cell.pitch_acceleration(alpha, rate);
      cell.model.basis().evaluate(t0 + step, cell.f);
      const double acc1 = cell.pitch_acceleration(alpha1, rate1);
      for (int k = 0; k < 3; ++k) {
        const double u = kC[k], u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
        const double H0 = 1 - 10 * u3 + 15 * u4 - 6 * u5, H1 = u - 6 * u3 + 8 * u4 - 3 * u5,
                     H2 = 0.5 * (u2 - 3 * u3 + 3 * u4 - u5), H3 = 10 * u3 - 15 * u4 + 6 * u5,
                     H4 = -4 * u3 + 7 * u4 - 3 * u5, H5 = 0.5 * (u3 - 2 * u4 + u5);
        const double D0 = -30 * u2 + 60 * u3 - 30 * u4, D1 = 1 - 18 * u2 + 32 * u3 - 15 * u4,
                     D2 = 0.5 * (2 * u - 9 * u2 + 12 * u3 - 5 * u4), D3 = -D0,
                     D4 = -12 * u2 + 28 * u3 - 15 * u4, D5 = 0.5 * (3 * u2 - 8 * u3 + 5 * u4);
        node_alpha[k] = H0 * alpha + step * H1 * rate + step * step * H2 * acc0 + H3 * alpha1 + step * H4 * rate1 +
                        step * step * H5 * acc1;
        node_rate[k] = (D0 * alpha + D3 * alpha1) / step + D1 * rate + D4 * rate1 + step * (D2 * acc0 + D5 * acc1);
      }
      alpha = alpha1, rate = rate1;
    }
    Matrix4 A[3];
    for (int k = 0; k < 3; ++k) {
      A[k] = cell.scaled_matrix(t0 + kC[k] * step, node_alpha[k], node_rate[k]);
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

RollYawResult roll_yaw_floquet_fast(const PitchModel& model, const std::optional<MomentCurve>& curve,
                                    const RollYawOptions& o) {
  require_positive(o.boundary_tolerance, "boundary tolerance");
  require_positive(o.fast.theta, "roll-yaw fast path theta [rad per step]");
  if (!o.fast.error_estimate) {
    throw InputError("roll-yaw fast path: fast.error_estimate = false (the class is decided from the estimate: "
                     "expected true)");
  }
  const double T = model.period();
  Cell cell{model, curve ? &*curve : nullptr, roll_yaw_terms(model.vehicle(), model.coefficients(), model.options()),
            o.reference == RollYawReference::periodic_motion, 2 * pi / T, {}};
  RollYawResult r = detail::roll_yaw_reference(model, curve, o);
  r.path = SweepPath::fast;
  r.stats = IntegratorStats{};
  // The grid: the phase advance per step h sqrt(B(t)) <= theta, B the scaled A's largest
  // stiffness row sum plus its largest rate row sum squared (the roll-yaw frequencies squared, in
  // w^2), with the pitch's variational |d alpha'' / d alpha| + (d alpha'' / d alpha')^2 / 4 about
  // alpha = 0 beside it for the reference; sampled as the pitch path's design (design_steps),
  // a node at every breakpoint of the basis about the periodic motion (about alpha = 0 only
  // where a function jumps).
  auto scale = [&cell](double t, double* out) {
    const Matrix4 A = cell.scaled_matrix(t, 0, 0);
    double stiff = 0, damp = 0;
    for (int row = 2; row < 4; ++row) {
      stiff = std::max(stiff, std::abs(A(row, 0)) + std::abs(A(row, 1)));
      damp = std::max(damp, std::abs(A(row, 2)) + std::abs(A(row, 3)));
    }
    double pitch = 0;
    if (cell.periodic) {
      // d alpha'' / d alpha and d alpha'' / d alpha' by central differences about alpha = 0
      // (a design density only: its accuracy does not enter the result).
      constexpr double d = 1e-4;
      const double k = (cell.pitch_acceleration(d, 0) - cell.pitch_acceleration(-d, 0)) / (2 * d);
      const double c =
          (cell.pitch_acceleration(0, d * cell.w) - cell.pitch_acceleration(0, -d * cell.w)) / (2 * d * cell.w);
      pitch = (std::abs(k) + 0.25 * c * c) / (cell.w * cell.w);
    }
    // In units of w^2 per (w t)^2; design_steps wants a rate squared per s^2.
    out[0] = (stiff + damp * damp + pitch) * cell.w * cell.w;
  };
  // Nodes at the breakpoints about the periodic motion (the reference's collocation is of order
  // 6 only on smooth steps: measured, a kink of the profile inside a step made Richardson's
  // estimate 3 to 7 times too small), and about alpha = 0 only where a basis function itself
  // jumps (continuity < 1), as the pitch path's grid: there a node at every profile node (2 km
  // apart) would set the step count (about 1000 a period on the DiPTE orbit, against about 200
  // from theta) and the Magnus steps keep their estimate across a kink (checked against CVODE).
  const std::vector<double> breakpoints =
      cell.periodic || model.basis().breakpoint_continuity() < 1
          ? checked_breakpoints(model.basis().breakpoints(), T, "the roll-yaw basis")
          : std::vector<double>{};
  const double one = 1;
  const detail::StepGrid grid =
      detail::design_steps(T, 1, scale, &one, detail::StepRule{o.fast.theta, o.fast.min_steps}, 5e7, breakpoints);
  const detail::StepGrid coarse = detail::coarsen(grid);
  r.steps = static_cast<long>(grid.h.size());
  check_interrupt("roll-yaw fast path");
  const Propagation fine = propagate(cell, grid.h, T, r.reference_alpha0, r.reference_alpha_rate0);
  const Propagation rough = propagate(cell, coarse.h, T, r.reference_alpha0, r.reference_alpha_rate0);
  if (!fine.M.allFinite() || !rough.M.allFinite()) {
    throw SolverError("roll-yaw fast path: the monodromy overflows (max |entry| " +
                      format_value(fine.M.cwiseAbs().maxCoeff()) + "): hugely unstable, no class decided");
  }
  // Richardson: M_2h - M_h is 63 times M_h's error for a sixth-order scheme; the estimate is
  // twice that (the pitch path's margin), plus the rounding of `steps` products of matrices of
  // M's size. The reported monodromy is the extrapolation M_h + (M_h - M_2h) / 63.
  const double largest = fine.M.cwiseAbs().maxCoeff();
  const double rounding = static_cast<double>(grid.h.size()) * 0x1p-53 * 4 * std::max(1.0, largest);
  const Matrix4 Ms = fine.M + (fine.M - rough.M) / 63;
  r.error_estimate = 2 * (fine.M - rough.M).cwiseAbs().maxCoeff() / 63 + rounding;
  const auto c = roll_yaw_invariants(fine.M), c_rough = roll_yaw_invariants(rough.M);
  // The invariants' estimate the same way, with the rounding floor of the pitch path's form
  // (steps u times the largest invariant): the difference of the two grids holds their
  // rounding as well, and a first-order bound through ||M||^3 would be far above both where
  // M is large (R = 5e4: tau 1e9, every class neutral).
  double largest_invariant = 1;
  for (int k = 0; k < 4; ++k) largest_invariant = std::max(largest_invariant, std::abs(c[k]));
  r.invariant_error = static_cast<double>(grid.h.size()) * 0x1p-53 * largest_invariant;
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

}  // namespace dipte
