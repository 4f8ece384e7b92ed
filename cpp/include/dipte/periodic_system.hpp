#pragma once
/// T-periodic coefficients of the linear pitch equation alpha'' = d alpha' + k alpha + f
/// (docs/model.md, "Hill's equation"): the interface every Floquet path and every chart
/// takes, and the one representation of a model in dipte, an affine system: every
/// coefficient a weighted sum of basis functions of time tabulated once,
///   b(t) = sum_j w_b[j] f_j(t),  d(t) = sum_j w_d[j] f_j(t),  ...
/// Parameters (C_ma, w, J, sigma, a density scale, Mathieu's a and q) only change the
/// weights; a new torque is one more basis function and its weights.
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace dipte {

/// Any T-periodic d(t) [1/s], d'(t) [1/s^2], k(t) [1/s^2] (any consistent time unit: the
/// Mathieu case is dimensionless). Subclass it (also from Python) for other vehicles.
class PeriodicSystem {
 public:
  virtual ~PeriodicSystem() = default;
  virtual double period() const = 0;
  virtual void at(double t, double& d, double& d_rate, double& k) const = 0;
  /// b(t) = -k + d'/2 - d^2/4 (hill_coefficient).
  virtual double hill(double t) const;
  /// A short description for reports ("DiPTE model (exact)", "Mathieu a=1 q=0.5", ...).
  virtual std::string name() const = 0;
  /// Whether d, d' and k are smooth (six times continuously differentiable, as the fast
  /// path's sixth-order steps and their error estimate assume) between the breakpoints.
  /// Unknown systems say no: their estimate is then reported as not to be trusted.
  virtual bool smooth() const { return false; }
  /// Times in [0, T) [time unit of the period] where d, d' or k or one of their first six
  /// derivatives may jump: a profile node crossed, a piecewise-defined coefficient. The fast
  /// path integrates its moments piece by piece between them, and puts a grid node at each
  /// unless breakpoint_continuity() >= 1. Any order; duplicates are ignored.
  virtual std::vector<double> breakpoints() const { return {}; }
  /// How smooth the coefficients stay at the breakpoints: -1 a coefficient may jump
  /// (Meissner's equation), 0 continuous with a jump of the first derivative (density linear
  /// in log rho), 1 continuous first derivative, a jump of the second or a higher one (PCHIP).
  /// Below 1 the fast path puts a grid node at every breakpoint, with an even number of steps
  /// between two, so that its 2h grid for the error estimate has the node too; at 1 the steps
  /// may straddle them (measured: the same accuracy and an estimate as good, with half the
  /// steps on the DiPTE model; README, "Floquet analysis"). Unknown systems say -1.
  virtual int breakpoint_continuity() const { return -1; }
};

/// Hill's transform b = -k + d'/2 - d^2/4 [1/s^2] from d^2 [1/s^2], d' [1/s^2] and k [1/s^2]:
/// the one place it is written. Taking d^2 (not d) lets it serve the weights too, where d^2 is
/// a basis function of its own (hill_weights).
inline double hill_coefficient(double d_squared, double d_rate, double k) { return -k + 0.5 * d_rate - 0.25 * d_squared; }

/// The breakpoints of a system of period T, sorted, without duplicates, T taken as 0;
/// InputError naming `what` for a value that is not finite or not in [0, T].
std::vector<double> checked_breakpoints(std::vector<double> times, double period, const std::string& what);

/// The largest number of basis functions of an affine system.
inline constexpr int kMaxBasis = 10;

/// T-periodic functions of time f_j(t), j < size(), evaluated together. Ordered so that
/// Hill's b(t) needs only the first hill_size() of them and d(t) only the first
/// floquet_size() (what a chart tabulates); the rest serve the forcing and diagnostics.
class BasisFunctions {
 public:
  virtual ~BasisFunctions() = default;
  virtual double period() const = 0;
  virtual int size() const = 0;          ///< <= kMaxBasis
  virtual int hill_size() const = 0;     ///< <= 4 (the fast path's kernel)
  virtual int floquet_size() const = 0;  ///< >= hill_size(), <= 8
  virtual void evaluate(double t, double* f) const = 0;  ///< f[0 .. size())
  virtual std::string name() const = 0;
  /// Every f_j smooth between the breakpoints (see PeriodicSystem::smooth).
  virtual bool smooth() const = 0;
  /// Where some f_j may be non-smooth (see PeriodicSystem::breakpoints).
  virtual std::vector<double> breakpoints() const { return {}; }
  /// See PeriodicSystem::breakpoint_continuity.
  virtual int breakpoint_continuity() const { return -1; }
  /// The index m with f_m = f_j^2, or -1 when the basis has no such function: what b's
  /// weights need for d^2 when d weights f_j (hill_weights).
  virtual int square_index(int /*j*/) const { return -1; }
};

/// The weights of each coefficient over a basis: coefficient(t) = sum_j row[j] f_j(t).
/// Hill's b is not stored: hill_weights derives it, so that it cannot disagree with d, d', k.
struct Weights {
  using Row = std::array<double, kMaxBasis>;
  Row damping{};       ///< d [1/s]
  Row damping_rate{};  ///< d' [1/s^2]
  Row stiffness{};     ///< k [1/s^2]
  Row forcing{};       ///< f [rad/s^2]
};

/// b's weights over `basis`, hill_coefficient term by term: -k + d'/2 - d^2/4 with d^2 on the
/// function square_index(j) of the one f_j that d weights. InputError when d weights more than
/// one function (d^2 would need their products) or one whose square the basis lacks.
Weights::Row hill_weights(const Weights& weights, const BasisFunctions& basis);

/// sum_{j < n} row[j] f[j], always in the order j = 0, 1, ... (the kernels' order too).
double weighted_sum(const Weights::Row& row, const double* f, int n);

/// A basis and its weights: the one model every path takes.
class AffineSystem : public PeriodicSystem {
 public:
  /// Throws InputError when a weight is not finite, or b or d weights a function beyond
  /// hill_size() or floquet_size().
  AffineSystem(std::shared_ptr<const BasisFunctions> basis, Weights weights);
  double period() const override { return basis_->period(); }
  void at(double t, double& d, double& d_rate, double& k) const override;
  double hill(double t) const override;
  /// The forcing f(t) [rad/s^2] of alpha'' = d alpha' + k alpha + f.
  double forcing(double t) const;
  std::string name() const override { return basis_->name(); }
  bool smooth() const override { return basis_->smooth(); }
  std::vector<double> breakpoints() const override { return basis_->breakpoints(); }
  int breakpoint_continuity() const override { return basis_->breakpoint_continuity(); }
  const BasisFunctions& basis() const { return *basis_; }
  std::shared_ptr<const BasisFunctions> basis_ptr() const { return basis_; }
  const Weights& weights() const { return weights_; }
  /// b's weights, hill_weights(weights(), basis()) [1/s^2].
  const Weights::Row& hill_weights() const { return hill_; }

 private:
  std::shared_ptr<const BasisFunctions> basis_;
  Weights weights_;
  Weights::Row hill_;
};

}  // namespace dipte
