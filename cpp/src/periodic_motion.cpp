#include "dipte/periodic_motion.hpp"
#include "dipte/continuation.hpp"

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "detail/cvode.hpp"
#include "detail/magnus.hpp"
#include "detail/periodic_motion_grid.hpp"
#include "detail/quintic_hermite.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/orbit.hpp"
#include "dipte/parameters.hpp"

namespace dipte {
namespace {

// One shot over the period from (alpha, alpha') at t = 0: what Newton and the Floquet result
// need.
struct Shot {
  double end[2];           // (alpha, alpha') at T
  Eigen::Matrix2d damped;  // the variational monodromy
  double damping_integral;
  double damping0;         // d(0) [1/s]: the variational start (1, d(0) / 2) of the first column
  double zeros[2];         // zeros over (0, T] of the variational solutions from (1, d(0)/2) and (0, 1)
  double max_abs_alpha = 0;  // over the step ends (fast path)
  // d(alpha(T), alpha'(T)) / dp of the discrete map (fast path, with a parameter derivative)
  double end_p[2] = {0, 0};
};

// d alpha'' / dp (t, f, alpha, alpha') [per unit of p] for the collocation shooter's
// derivative of the map in a parameter p.
using ParameterDerivative = std::function<double(double, const double*, double, double)>;

// Samples of the motion at given times, filled by a shooter's last shot.
struct Samples {
  const Eigen::ArrayXd* times;
  Eigen::ArrayXd* alpha;
  Eigen::ArrayXd* rate;
};

// The equation's right-hand side, or with `linear` that of the equation linearised about
// alpha = 0: f(t, 0, 0) + f_alpha(t, 0, 0) alpha + f_alpha'(t, 0, 0) alpha'.
void evaluate(const PeriodicEquation& e, bool linear, double t, const double* f, double alpha, double rate,
              double* out) {
  if (!linear) return e.rhs(t, f, alpha, rate, out);
  e.rhs(t, f, 0, 0, out);
  out[0] += out[1] * alpha + out[2] * rate;
}

class Shooter {
 public:
  virtual ~Shooter() = default;
  virtual Shot shoot(double alpha, double rate, const Samples* samples = nullptr) = 0;
  bool linear = false;  // shoot the equation linearised about alpha = 0
};

// ---- The CVODE path --------------------------------------------------------------------

// The state integrated over one period: the motion (alpha, alpha'), the variational
// monodromy's columns (from (1, 0) and (0, 1)), int d, and the Prufer angles
// theta = atan2(y, y') of the variational solutions from (1, d(0) / 2) and (0, 1), whose
// zeros are those of Hill's columns (docs/model.md).
constexpr int kStates = 9;

struct CvodeUser {
  const PeriodicEquation* equation;
  std::vector<double> f;  // the basis values at the current time
  const bool* linear;
  void rhs(double t, double alpha, double rate, double* out) {
    if (equation->functions > 0) equation->basis(t, f.data());
    evaluate(*equation, *linear, t, f.data(), alpha, rate, out);
  }
};

void shooting_rhs(double t, const double* y, double* ydot, void* user) {
  CvodeUser& u = *static_cast<CvodeUser*>(user);
  double f[3];
  u.rhs(t, y[0], y[1], f);
  const double k = f[1], d = f[2];
  ydot[0] = y[1];
  ydot[1] = f[0];
  for (int col = 0; col < 2; ++col) {
    ydot[2 + 2 * col] = y[3 + 2 * col];
    ydot[3 + 2 * col] = k * y[2 + 2 * col] + d * y[3 + 2 * col];
  }
  ydot[6] = d;
  for (int i = 7; i < 9; ++i) {
    const double s = std::sin(y[i]), c = std::cos(y[i]);
    ydot[i] = c * c - d * s * c - k * s * s;
  }
}

class CvodeShooter final : public Shooter {
 public:
  CvodeShooter(const PeriodicEquation& e, const PeriodicMotionOptions& o)
      : user_{&e, std::vector<double>(std::max(e.functions, 1)), &linear}, cvode_(kStates, o.integrator, &shooting_rhs, &user_) {}

  Shot shoot(double alpha, double rate, const Samples* samples) override {
    const PeriodicEquation& e = *user_.equation;
    double f[3];
    user_.rhs(0, alpha, rate, f);
    const double theta_a = std::atan2(1.0, 0.5 * f[2]);
    double y[kStates] = {alpha, rate, 1, 0, 0, 1, 0, theta_a, 0};
    cvode_.reset(0, y);
    if (samples != nullptr) {
      (*samples->alpha)[0] = alpha, (*samples->rate)[0] = rate;
      for (Eigen::Index i = 1; i < samples->times->size(); ++i) {
        cvode_.advance((*samples->times)[i], y);
        (*samples->alpha)[i] = y[0], (*samples->rate)[i] = y[1];
      }
    }
    cvode_.advance(e.period, y);
    Shot s;
    s.end[0] = y[0], s.end[1] = y[1];
    s.damped << y[2], y[4], y[3], y[5];
    s.damping_integral = y[6];
    s.damping0 = f[2];
    // Every zero is crossed forwards (theta' = 1 at sin theta = 0): the count of multiples of
    // pi passed is exact.
    s.zeros[0] = std::floor(y[7] / pi) - std::floor(theta_a / pi);
    s.zeros[1] = std::floor(y[8] / pi);
    return s;
  }

 private:
  CvodeUser user_;
  detail::Cvode cvode_;
};

// ---- The fast path: Gauss-Legendre collocation on a fixed grid --------------------------

// The three-stage Gauss-Legendre Runge-Kutta method (order 6, the collocation method at the
// Gauss nodes c_i of the step; Hairer, Norsett and Wanner, "Solving ODEs I", II.7):
// nodes 1/2 -+ sqrt(15)/10 and 1/2, weights 5/18, 4/9, 5/18, and a_ij = int_0^{c_i} l_j.
constexpr double kS15 = detail::kSqrt15;
constexpr double kC[3] = {0.5 - kS15 / 10, 0.5, 0.5 + kS15 / 10};
constexpr double kB[3] = {5.0 / 18, 4.0 / 9, 5.0 / 18};
constexpr double kA[3][3] = {{5.0 / 36, 2.0 / 9 - kS15 / 15, 5.0 / 36 - kS15 / 30},
                             {5.0 / 36 + kS15 / 24, 2.0 / 9, 5.0 / 36 - kS15 / 24},
                             {5.0 / 36 + kS15 / 30, 2.0 / 9 + kS15 / 15, 5.0 / 36}};

bool sign_changed(double before, double after) { return std::signbit(before) != std::signbit(after); }

}  // namespace


namespace {

std::shared_ptr<const detail::CollocationTable> collocation_table(const PeriodicEquation& e, std::vector<double> h) {
  auto table = std::make_shared<detail::CollocationTable>();
  table->h = std::move(h);
  table->functions = e.functions;
  const std::size_t n = table->h.size();
  const int J = std::max(e.functions, 1);
  std::vector<double>& start = table->start;
  start.resize(n + 1);
  start[0] = 0;
  for (std::size_t i = 0; i < n; ++i) start[i + 1] = start[i] + table->h[i];
  start[n] = e.period;  // the period exactly, whatever the rounding of the sum
  table->stages.assign(3 * n * J, 0.0);
  table->ends.assign((n + 1) * J, 0.0);
  if (e.functions > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) e.basis(start[i] + kC[k] * table->h[i], &table->stages[(3 * i + k) * J]);
      e.basis(start[i], &table->ends[i * J]);
    }
    e.basis(0.0, &table->ends[n * J]);  // T is t = 0 again
  }
  return table;
}

class CollocationShooter final : public Shooter {
 public:
  CollocationShooter(const PeriodicEquation& e, std::vector<double> h)
      : CollocationShooter(e, collocation_table(e, std::move(h))) {}
  // On a table of e's basis (made for another equation of the same functions of time).
  CollocationShooter(const PeriodicEquation& e, std::shared_ptr<const detail::CollocationTable> table)
      : e_(e), table_(std::move(table)), h_(table_->h), start_(table_->start), stages_(table_->stages),
        ends_(table_->ends) {
    if (table_->functions != e.functions || table_->start.back() != e.period) {
      throw InputError("periodic motion: a collocation table of " + std::to_string(table_->functions) +
                       " functions over " + format_value(table_->start.back()) + " s for an equation of " +
                       std::to_string(e.functions) + " over " + format_value(e.period) + " s");
    }
  }

  std::size_t steps() const { return h_.size(); }
  /// With a derivative, each shot also differentiates the discrete map in p (Shot::end_p).
  void differentiate(ParameterDerivative d) { dfdp_ = std::move(d); }

  Shot shoot(double alpha, double rate, const Samples* samples) override {
    const int J = std::max(e_.functions, 1);
    const std::size_t n = h_.size();
    double out[3];
    evaluate(e_, linear, 0, &ends_[0], alpha, rate, out);
    Shot s;
    s.damping0 = out[2];
    s.max_abs_alpha = std::abs(alpha);
    std::vector<double> a, r, acc;  // the step ends, for the samples' Hermite interpolation
    if (samples != nullptr) a.assign(1, alpha), r.assign(1, rate), acc.assign(1, out[0]);
    Eigen::Vector2d y(alpha, rate);
    Eigen::Matrix2d phi = Eigen::Matrix2d::Identity();
    // The first components of the variational solutions from (1, d(0) / 2) and (0, 1).
    double col[2] = {1, 0};
    double zeros[2] = {0, 0};
    double damping_integral = 0;
    Eigen::Vector2d sens(0, 0);  // d y / dp
    Eigen::Matrix<double, 6, 1> z;
    std::vector<Eigen::Matrix<double, 6, 1>> next_guess(n);
    for (std::size_t i = 0; i < n; ++i) {
      if ((i & 1023) == 1023) check_interrupt("periodic motion");
      const double h = h_[i];
      // Predictor: the previous shot's stages at this step (Newton's shots are near each
      // other), Euler from the step's start on the first.
      if (guess_.empty()) {
        evaluate(e_, linear, start_[i], &ends_[i * J], y[0], y[1], out);
        for (int k = 0; k < 3; ++k) z.segment<2>(2 * k) = kC[k] * h * Eigen::Vector2d(y[1], out[0]);
      } else {
        z = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(&guess_[6 * i]);
      }
      Eigen::Matrix<double, 6, 6> M;
      double K[3][2], slope[3][2];
      auto stages = [&] {
        for (int k = 0; k < 3; ++k) {
          double o[3];
          evaluate(e_, linear, start_[i] + kC[k] * h, &stages_[(3 * i + k) * J], y[0] + z[2 * k], y[1] + z[2 * k + 1], o);
          K[k][0] = y[1] + z[2 * k + 1], K[k][1] = o[0], slope[k][0] = o[1], slope[k][1] = o[2];
        }
        // M = I - h (A x I) blockdiag(J_k), J_k = [[0, 1], [slope_alpha, slope_rate]].
        M.setIdentity();
        for (int k = 0; k < 3; ++k) {
          for (int j = 0; j < 3; ++j) {
            const double ha = h * kA[k][j];
            M(2 * k, 2 * j + 1) -= ha;
            M(2 * k + 1, 2 * j) -= ha * slope[j][0];
            M(2 * k + 1, 2 * j + 1) -= ha * slope[j][1];
          }
        }
      };
      // Newton on G(z) = z - h (A x I) K(z): quadratic convergence, to rounding.
      bool converged = false;
      for (int it = 0; it < 12 && !converged; ++it) {
        stages();
        Eigen::Matrix<double, 6, 1> g;
        for (int k = 0; k < 3; ++k) {
          for (int c = 0; c < 2; ++c) {
            double sum = 0;
            for (int j = 0; j < 3; ++j) sum += kA[k][j] * K[j][c];
            g[2 * k + c] = z[2 * k + c] - h * sum;
          }
        }
        const Eigen::Matrix<double, 6, 1> dz = -M.partialPivLu().solve(g);
        if (!dz.allFinite()) break;
        z += dz;
        // Each component against its own scale (angle and rate): converged at a few ulps,
        // or, from the fourth iterate on, within 1e-12 where rounding stalls the last bits.
        double worst = 0;
        for (int k = 0; k < 3; ++k) {
          for (int c = 0; c < 2; ++c) {
            const double size = std::max(std::abs(y[c]) + std::abs(z[2 * k + c]), 1e-300);
            worst = std::max(worst, std::abs(dz[2 * k + c]) / size);
          }
        }
        converged = worst <= 4 * std::numeric_limits<double>::epsilon() || (it >= 3 && worst <= 1e-12);
      }
      if (!converged || !z.allFinite()) {
        throw SolverError("periodic motion: the collocation step at t = " + format_value(start_[i]) +
                          " s did not converge (a start that tumbles?)");
      }
      stages();  // K, slopes and M at the converged stages
      next_guess[i] = z;
      Eigen::Vector2d dy(0, 0);
      for (int k = 0; k < 3; ++k) dy += h * kB[k] * Eigen::Vector2d(K[k][0], K[k][1]);
      // The step's derivative: dz/dy = M^-1 h (A x I) blockdiag(J_k) (1 x I); then
      // dy_new/dy = I + h sum_k b_k J_k (I + dz_k/dy).
      Eigen::Matrix<double, 6, 2> rhs_v;
      for (int k = 0; k < 3; ++k) {
        Eigen::Matrix<double, 1, 2> row0(0, 0), row1(0, 0);
        for (int j = 0; j < 3; ++j) {
          const double ha = h * kA[k][j];
          row0 += ha * Eigen::Matrix<double, 1, 2>(0, 1);
          row1 += ha * Eigen::Matrix<double, 1, 2>(slope[j][0], slope[j][1]);
        }
        rhs_v.row(2 * k) = row0, rhs_v.row(2 * k + 1) = row1;
      }
      const Eigen::Matrix<double, 6, 2> dz_dy = M.partialPivLu().solve(rhs_v);
      Eigen::Matrix2d step = Eigen::Matrix2d::Identity();
      for (int k = 0; k < 3; ++k) {
        Eigen::Matrix2d jk;
        jk << 0, 1, slope[k][0], slope[k][1];
        step += h * kB[k] * jk * (Eigen::Matrix2d::Identity() + dz_dy.block<2, 2>(2 * k, 0));
        damping_integral += h * kB[k] * slope[k][1];
      }
      if (dfdp_) {
        // In p the stage equations give M dz/dp = h (A x I) (0, f_p)_k, and the step
        // dy_new/dp = step dy/dp + h sum_k b_k (J_k dz_k/dp + (0, f_p)_k).
        double fp[3];
        for (int k = 0; k < 3; ++k) {
          fp[k] = dfdp_(start_[i] + kC[k] * h, &stages_[(3 * i + k) * J], y[0] + z[2 * k], y[1] + z[2 * k + 1]);
        }
        Eigen::Matrix<double, 6, 1> rhs_p = Eigen::Matrix<double, 6, 1>::Zero();
        for (int k = 0; k < 3; ++k) {
          for (int j = 0; j < 3; ++j) rhs_p[2 * k + 1] += h * kA[k][j] * fp[j];
        }
        const Eigen::Matrix<double, 6, 1> dz_dp = M.partialPivLu().solve(rhs_p);
        Eigen::Vector2d add(0, 0);
        for (int k = 0; k < 3; ++k) {
          Eigen::Matrix2d jk;
          jk << 0, 1, slope[k][0], slope[k][1];
          add += h * kB[k] * (jk * dz_dp.segment<2>(2 * k) + Eigen::Vector2d(0, fp[k]));
        }
        sens = step * sens + add;
      }
      y += dy;
      phi = step * phi;
      s.max_abs_alpha = std::max(s.max_abs_alpha, std::abs(y[0]));
      if (!y.allFinite() || !phi.allFinite()) {
        throw SolverError("periodic motion: the motion or its monodromy overflowed by t = " +
                          format_value(start_[i + 1]) + " s (a start that tumbles?)");
      }
      // Every zero is crossed forwards, so a sign change between step ends is one zero as long
      // as a step turns a solution by less than pi (theta per step at the design).
      const double c0 = phi(0, 0) + 0.5 * s.damping0 * phi(0, 1), c1 = phi(0, 1);
      zeros[0] += sign_changed(col[0], c0), zeros[1] += sign_changed(col[1], c1);
      col[0] = c0, col[1] = c1;
      if (samples != nullptr) {
        evaluate(e_, linear, start_[i + 1], &ends_[(i + 1) * J], y[0], y[1], out);
        a.push_back(y[0]), r.push_back(y[1]), acc.push_back(out[0]);
      }
    }
    guess_.resize(6 * n);
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Map<Eigen::Matrix<double, 6, 1>> stored(&guess_[6 * i]);
      stored = next_guess[i];
    }
    s.end[0] = y[0], s.end[1] = y[1];
    s.damped = phi;
    s.damping_integral = damping_integral;
    s.zeros[0] = zeros[0], s.zeros[1] = zeros[1];
    s.end_p[0] = sens[0], s.end_p[1] = sens[1];
    if (samples != nullptr) interpolate(a, r, acc, *samples);
    return s;
  }

 private:
  // Quintic Hermite interpolation of alpha from (alpha, alpha', alpha'') at the step ends
  // (error O(h^6), the method's order), alpha' from its derivative.
  void interpolate(const std::vector<double>& a, const std::vector<double>& r, const std::vector<double>& acc,
                   const Samples& out) const {
    std::size_t i = 0;
    for (Eigen::Index p = 0; p < out.times->size(); ++p) {
      const double t = (*out.times)[p];
      while (i + 1 < h_.size() && t >= start_[i + 1]) ++i;
      const double h = h_[i], u = (t - start_[i]) / h;
      const detail::HermitePoint x = detail::quintic_hermite(u, h, a[i], r[i], acc[i], a[i + 1], r[i + 1], acc[i + 1]);
      (*out.alpha)[p] = x.value, (*out.rate)[p] = x.rate;
    }
  }

  const PeriodicEquation& e_;
  std::shared_ptr<const detail::CollocationTable> table_;
  const std::vector<double>&h_, &start_;
  const std::vector<double>&stages_, &ends_;  // basis values at the Gauss nodes and the step starts
  std::vector<double> guess_;          // the last completed shot's stage increments, 6 a step
  ParameterDerivative dfdp_;
};

struct Newton {
  double x[2];
  Shot shot;
  double residual;
  int iterations;
  bool converged;
};

// Damped Newton shooting from x0 (or, with linear_start, from the linearised equation's
// periodic solution when that is nearer): F(x) = X(T; x) - x, F' = Phi_D - I (singular at a multiplier
// +1, a fold: stops there, not converged).
Newton newton(Shooter& shooter, const double x0[2], double period, const PeriodicMotionOptions& o,
              bool linear_start) {
  const double rate_scale = period / (2 * pi);
  auto mismatch = [&](const double x[2], const Shot& s) {
    return std::max(std::abs(s.end[0] - x[0]), std::abs(s.end[1] - x[1]) * rate_scale);
  };
  Newton n;
  n.x[0] = x0[0], n.x[1] = x0[1];
  n.shot = shooter.shoot(n.x[0], n.x[1]);
  n.residual = mismatch(n.x, n.shot);
  if (linear_start) {
    // The periodic solution of the equation linearised about alpha = 0, x = (I - Phi_0)^-1 X(T; 0)
    // (one linear shot from rest), when its mismatch is smaller: from rest, an unstable
    // linearisation grows the response to large angles within the period, and the first
    // Newton steps are wasted.
    shooter.linear = true;
    Shot rest;
    bool shot = true;
    try {
      rest = shooter.shoot(0, 0);
    } catch (const SolverError&) {
      shot = false;  // the linearisation overflows within the period: start from x0
    }
    shooter.linear = false;
    const Eigen::Matrix2d a = Eigen::Matrix2d::Identity() - (shot ? rest.damped : Eigen::Matrix2d::Zero());
    const double scale = a.cwiseAbs().maxCoeff();
    if (shot && std::abs(a.determinant()) > 1e-14 * scale * scale) {
      const Eigen::Vector2d x = a.lu().solve(Eigen::Vector2d(rest.end[0], rest.end[1]));
      try {
        const Shot s = shooter.shoot(x[0], x[1]);
        const double trial[2] = {x[0], x[1]};
        const double r = mismatch(trial, s);
        if (r < n.residual) n.x[0] = x[0], n.x[1] = x[1], n.shot = s, n.residual = r;
      } catch (const SolverError&) {
      }
    }
  }
  auto done = [&] { return n.residual <= o.tolerance * std::max(1.0, std::abs(n.x[0])); };
  n.converged = done();
  for (n.iterations = 0; n.iterations < o.max_iterations && !n.converged; ++n.iterations) {
    check_interrupt("periodic motion");
    const Eigen::Matrix2d jacobian = n.shot.damped - Eigen::Matrix2d::Identity();
    const double scale = jacobian.cwiseAbs().maxCoeff();
    if (!(std::abs(jacobian.determinant()) > 1e-14 * scale * scale)) break;
    const Eigen::Vector2d step =
        -jacobian.lu().solve(Eigen::Vector2d(n.shot.end[0] - n.x[0], n.shot.end[1] - n.x[1]));
    // Damped: halve the step until the mismatch falls (at most 10 times).
    bool improved = false;
    for (int half = 0; half <= 10 && !improved; ++half) {
      const double f = std::ldexp(1.0, -half);
      const double trial[2] = {n.x[0] + f * step[0], n.x[1] + f * step[1]};
      Shot s;
      try {
        s = shooter.shoot(trial[0], trial[1]);
      } catch (const SolverError&) {
        continue;  // a start the integrator cannot follow over the period (a tumbling run): a shorter step
      }
      const double r = mismatch(trial, s);
      if (r < n.residual) n.x[0] = trial[0], n.x[1] = trial[1], n.shot = s, n.residual = r, improved = true;
    }
    if (!improved) break;  // stalled
    n.converged = done();
  }
  return n;
}

FloquetResult floquet_of(const Shot& s, double period, double boundary_tolerance) {
  return floquet_from_damped(s.damped, s.damping0, s.damping_integral, s.zeros, period, boundary_tolerance);
}

// |k(t)| + d(t)^2 / 4 of the variational equation about alpha = 0: the squared phase rate
// the fast path's steps follow.
double variational_scale(const PeriodicEquation& e, double t, std::vector<double>& values) {
  values.resize(std::max(e.functions, 1));
  if (e.functions > 0) e.basis(t, values.data());
  double r[3];
  e.rhs(t, values.data(), 0, 0, r);
  return std::abs(r[1]) + 0.25 * r[2] * r[2];
}

// The fast path's step grid: the Floquet fast path's rule (h sqrt(B) <= theta, at least
// min_steps a period) for B(t) = scale(t), with a node at every breakpoint.
detail::StepGrid collocation_grid(double period, const std::function<double(double)>& scale,
                                  const std::vector<double>& breakpoints, const FastOptions& f) {
  auto density = [&](double t, double* out) { out[0] = scale(t); };
  const double bound[1] = {1};
  return detail::design_steps(period, 1, density, bound, detail::StepRule{f.theta, f.min_steps}, 5e6,
                              checked_breakpoints(breakpoints, period, "periodic motion breakpoints"));
}

}  // namespace

namespace {

// periodic_motion, on the fast path on `shared`'s tables when given (else its own grid's), and
// there without the samples when not `sampled`.
PeriodicMotion motion_of(const PeriodicEquation& e, const PeriodicMotionOptions& o,
                         const detail::PeriodicMotionGrid* shared, bool sampled = true) {
  require_positive(e.period, "periodic motion: period T [s]");
  if (!e.rhs) throw InputError("periodic motion: the equation has no right-hand side");
  if (e.functions < 0 || (e.functions > 0 && !e.basis)) {
    throw InputError("periodic motion: the equation reads " + std::to_string(e.functions) +
                     " functions of time but has no basis to evaluate them");
  }
  require_positive(o.tolerance, "periodic motion tolerance");
  if (o.max_iterations < 1) throw InputError("periodic motion: max_iterations must be >= 1, got " + std::to_string(o.max_iterations));
  if (o.points < 4) throw InputError("periodic motion: points must be >= 4, got " + std::to_string(o.points));
  require_finite(o.alpha0, "periodic motion: start alpha0 [rad]");
  require_finite(o.alpha_rate0, "periodic motion: start alpha_rate0 [rad/s]");
  const double T = e.period;
  const double start[2] = {o.alpha0, o.alpha_rate0};
  PeriodicMotion m;
  m.time = Eigen::ArrayXd::LinSpaced(o.points, 0, T * (o.points - 1) / o.points);
  m.alpha.resize(o.points), m.alpha_rate.resize(o.points);
  const Samples samples{&m.time, &m.alpha, &m.alpha_rate};
  auto keep = [&m](const Newton& n) {
    m.converged = n.converged, m.iterations = n.iterations, m.residual = n.residual;
    m.alpha0 = n.x[0], m.alpha_rate0 = n.x[1];
  };
  if (!o.fast) {
    validate(o.integrator);
    CvodeShooter shooter(e, o);
    const Newton n = newton(shooter, start, T, o, true);
    keep(n);
    const Shot shot = shooter.shoot(n.x[0], n.x[1], &samples);
    m.floquet = floquet_of(shot, T, o.boundary_tolerance);
  } else {
    std::vector<double> values;
    std::shared_ptr<const detail::CollocationTable> fine_table, coarse_table;
    std::vector<double> coarse_h;  // without a shared grid: the 2h grid's steps, tabulated when needed
    if (shared != nullptr) {
      fine_table = shared->fine, coarse_table = shared->coarse;
    } else {
      const detail::StepGrid grid = collocation_grid(
          T, [&](double t) { return variational_scale(e, t, values); }, e.breakpoints, o.fast_options);
      fine_table = collocation_table(e, grid.h);
      coarse_h = detail::coarsen(grid).h;
    }
    CollocationShooter fine(e, fine_table);
    const Newton n = newton(fine, start, T, o, true);
    keep(n);
    m.steps = static_cast<int>(fine.steps());
    Shot shot = n.shot;
    m.floquet = floquet_of(shot, T, o.boundary_tolerance);
    if (n.converged && o.fast_options.error_estimate) {
      // The same on the 2h grid from the h grid's motion (a step or two), then Richardson:
      // the h^6 terms of the periodic state, the monodromy and int d cancel.
      CollocationShooter coarse(e, coarse_table ? coarse_table : collocation_table(e, std::move(coarse_h)));
      const Newton c = newton(coarse, n.x, T, o, false);
      if (c.converged) {
        const FloquetResult f2 = floquet_of(c.shot, T, o.boundary_tolerance);
        const double rounding = detail::rounding_floor(fine.steps(), shot.damped.data());
        const double estimate = detail::richardson_estimate(m.floquet.phi, f2.phi, rounding);
        m.alpha0 += (n.x[0] - c.x[0]) / 63, m.alpha_rate0 += (n.x[1] - c.x[1]) / 63;
        shot.damped += (shot.damped - c.shot.damped) / 63;
        shot.damping_integral += (shot.damping_integral - c.shot.damping_integral) / 63;
        m.floquet = floquet_of(shot, T, o.boundary_tolerance);
        m.floquet.error_estimate = estimate;
        // Trusted where the right-hand side is smooth within every step: the steps end at
        // every breakpoint given.
        m.floquet.error_estimate_trusted = true;
      }
    }
    if (!sampled) {
      // No samples (a chart's roll-yaw reference reads the periodic state alone: one shot
      // less): max |alpha| over the step ends of Newton's last shot.
      m.time.resize(0), m.alpha.resize(0), m.alpha_rate.resize(0);
      m.max_abs_alpha = n.shot.max_abs_alpha;
      return m;
    }
    fine.shoot(m.alpha0, m.alpha_rate0, &samples);
  }
  m.max_abs_alpha = m.alpha.abs().maxCoeff();
  return m;
}

}  // namespace

PeriodicMotion periodic_motion(const PeriodicEquation& e, const PeriodicMotionOptions& o) {
  return motion_of(e, o, nullptr);
}

namespace {

// The model's nonlinear pitch equation, read through `model` (a pointer the caller may move to
// another model of the same orbit: the basis values the fast path tabulated stay valid).
PeriodicEquation model_equation(const PitchModel* const& model, const MomentCurve* curve, double forcing_scale = 1) {
  nonlinear_acceleration(*model, curve, 0, 0, 0);  // the model's forcing, before anything runs
  require_finite(forcing_scale, "periodic motion forcing_scale [-]");
  PeriodicEquation e;
  e.period = model->period();
  e.functions = model->basis().size();
  e.basis = [&model](double t, double* f) { model->basis().evaluate(t, f); };
  e.rhs = [&model, curve, forcing_scale](double, const double* f, double alpha, double rate, double* out) {
    NonlinearSlopes s;
    out[0] = nonlinear_acceleration_from_basis(*model, curve, f, alpha, rate, &s).total();
    out[1] = s.alpha, out[2] = s.rate;
    if (forcing_scale != 1) {
      // The forced terms, (1 - scale) of them taken off: -phi_v'', f_g cos 2 alpha (its slope
      // -2 f_g sin 2 alpha) and M_q phi_v' (nonlinear_pitch.cpp's expansion).
      using B = OrbitBasis;
      const ModelWeights& w = model->weights();
      const int n = model->basis().size();
      const double f_g = weighted_sum(w.gravity_forcing, f, n), off = 1 - forcing_scale;
      out[0] -= off * (f[B::theta_kepler] + f_g * std::cos(2 * alpha) + w.pitch_rate_moment[B::Q] * f[B::Q_phi_rate]);
      out[1] -= off * (-2 * f_g * std::sin(2 * alpha));
    }
  };
  e.breakpoints = model->basis().breakpoints();
  return e;
}

}  // namespace

PeriodicMotion periodic_motion(const PitchModel& model, const std::optional<MomentCurve>& curve,
                               const PeriodicMotionOptions& options) {
  const PitchModel* current = &model;
  return periodic_motion(model_equation(current, curve ? &*curve : nullptr, options.forcing_scale), options);
}

namespace detail {

std::shared_ptr<const PeriodicMotionGrid> periodic_motion_grid(const std::vector<PitchModel>& cells,
                                                               const std::optional<MomentCurve>& curve,
                                                               const PeriodicMotionOptions& o) {
  if (cells.empty()) throw InputError("periodic motion grid: no cells");
  if (!o.fast) throw InputError("periodic motion grid: the fast path's (motion.fast = true)");
  const MomentCurve* c = curve ? &*curve : nullptr;
  // Each cell's equation reads its model through a pointer of its own (model_equation).
  std::vector<const PitchModel*> models;
  models.reserve(cells.size());
  for (const PitchModel& m : cells) models.push_back(&m);
  std::vector<PeriodicEquation> equations;
  equations.reserve(cells.size());
  for (const PitchModel*& m : models) equations.push_back(model_equation(m, c, o.forcing_scale));
  const PeriodicEquation& first = equations[0];
  // The largest of the cells' |k| + d^2 / 4 about alpha = 0 (the basis values evaluated once a
  // sample): each cell's steps are then at most its own grid's.
  std::vector<double> f(std::max(first.functions, 1));
  auto scale = [&](double t) {
    if (first.functions > 0) first.basis(t, f.data());
    double largest = 0;
    for (const PeriodicEquation& e : equations) {
      double r[3];
      e.rhs(t, f.data(), 0, 0, r);
      largest = std::max(largest, std::abs(r[1]) + 0.25 * r[2] * r[2]);
    }
    return largest;
  };
  const StepGrid grid = collocation_grid(first.period, scale, first.breakpoints, o.fast_options);
  auto shared = std::make_shared<PeriodicMotionGrid>();
  shared->fine = collocation_table(first, grid.h);
  shared->coarse = collocation_table(first, coarsen(grid).h);
  return shared;
}

PeriodicMotion periodic_motion(const PeriodicMotionGrid& grid, const PitchModel& model,
                               const std::optional<MomentCurve>& curve, const PeriodicMotionOptions& options,
                               bool sampled) {
  const PitchModel* current = &model;
  return motion_of(model_equation(current, curve ? &*curve : nullptr, options.forcing_scale), options, &grid, sampled);
}

}  // namespace detail

std::string to_string(Bifurcation::Kind kind) {
  switch (kind) {
    case Bifurcation::fold: return "fold";
    case Bifurcation::branch_point: return "branch_point";
    case Bifurcation::period_doubling: return "period_doubling";
  }
  return "?";
}

namespace {

void check_continuation(double start, double stop, const ContinuationOptions& o) {
  if (!(start != stop)) throw InputError("continuation: start and stop must differ, both are " + format_value(start));
  require_positive(o.step, "continuation step");
  require_positive(o.min_step, "continuation min_step");
  require_positive(o.max_step, "continuation max_step");
  if (!(o.min_step <= o.step && o.step <= o.max_step)) {
    throw InputError("continuation: steps must satisfy min_step <= step <= max_step, got " + format_value(o.min_step) +
                     ", " + format_value(o.step) + ", " + format_value(o.max_step));
  }
  if (o.max_points < 2) throw InputError("continuation: max_points must be >= 2, got " + std::to_string(o.max_points));
  require_positive(o.max_amplitude, "continuation max_amplitude [rad]");
  if (!o.motion.fast) throw InputError("continuation runs on the periodic motion's fast path (motion.fast = true)");
}

// Pseudo-arclength continuation of the periodic motion of `e`, whose right-hand side reads the
// parameter p that `set(p)` points it at (the basis functions do not depend on p).
// d alpha'' / dp where the right-hand side is affine in p (checked at three interior values,
// at a few times and states, to 1e-9 of its size): (f(stop) - f(start)) / (stop - start), read
// with `set` and then pointed back at *now. Empty where it is not affine (e.g. in J: 1/J).
ParameterDerivative affine_derivative(const PeriodicEquation& e, const std::function<void(double)>& set, double start,
                                      double stop, const double* now) {
  std::vector<double> f(std::max(e.functions, 1));
  auto value = [&](double p, double t, double alpha, double rate) {
    set(p);
    if (e.functions > 0) e.basis(t, f.data());
    double out[3];
    e.rhs(t, f.data(), alpha, rate, out);
    return out[0];
  };
  const double T = e.period;
  for (const double t : {0.0, 0.31 * T, 0.5 * T, 0.77 * T}) {
    for (const auto& x : {std::pair<double, double>(0.1, 1e-3 / T), std::pair<double, double>(-0.7, -2e-2 / T)}) {
      const double lo = value(start, t, x.first, x.second), hi = value(stop, t, x.first, x.second);
      for (int k = 1; k < 4; ++k) {
        const double mid = value(start + (stop - start) * k / 4, t, x.first, x.second);
        const double line = lo + (hi - lo) * k / 4;
        if (!(std::abs(mid - line) <= 1e-9 * std::max(std::abs(lo), std::abs(hi)))) return {};
      }
    }
  }
  return [&e, &set, start, stop, now](double t, const double* f, double alpha, double rate) {
    double lo[3], hi[3];
    set(start);
    e.rhs(t, f, alpha, rate, lo);
    set(stop);
    e.rhs(t, f, alpha, rate, hi);
    set(*now);
    return (hi[0] - lo[0]) / (stop - start);
  };
}

Continuation continue_equation(const PeriodicEquation& e, const std::function<void(double)>& set,
                               const std::string& name, double start, double stop, const ContinuationOptions& o) {
  const double T = e.period, cr = T / (2 * pi), span = stop - start;
  // One grid for the whole branch (the discrete map must not change with p): fine enough for
  // both ends, where the stiffness, affine or monotone in these parameters, is largest.
  std::vector<double> values;
  const detail::StepGrid grid = collocation_grid(
      T,
      [&](double t) {
        set(start);
        const double a = variational_scale(e, t, values);
        set(stop);
        return std::max(a, variational_scale(e, t, values));
      },
      e.breakpoints, o.motion.fast_options);
  CollocationShooter shooter(e, grid.h);
  // Where alpha'' is affine in p (C_ma, Mathieu's a and q, ...), dG/dp comes with each shot from
  // the discrete map's derivative in p: one shot an evaluation instead of three.
  double now = start;
  const ParameterDerivative dfdp = affine_derivative(e, set, start, stop, &now);
  if (dfdp) shooter.differentiate(dfdp);
  auto shoot = [&](const Eigen::Vector3d& u) {
    now = start + u[2] * span;
    set(now);
    return shooter.shoot(u[0], u[1] / cr, nullptr);
  };
  // The scaled residual G(u) = (alpha(T) - alpha(0), (alpha'(T) - alpha'(0)) T / (2 pi)) and its
  // Jacobian [S (Phi_D - I) S^-1, dG/du_p], u = (alpha(0), alpha'(0) T / (2 pi), (p - start) / span);
  // dG/du_p by central differences at 1e-6 (the discrete map is smooth in p on a fixed grid).
  struct Eval {
    Eigen::Vector2d g;
    Eigen::Matrix<double, 2, 3> jacobian;
    Shot shot;
  };
  auto evaluate_at = [&](const Eigen::Vector3d& u) {
    Eval v;
    v.shot = shoot(u);
    v.g << v.shot.end[0] - u[0], v.shot.end[1] * cr - u[1];
    const Eigen::Matrix2d& m = v.shot.damped;
    v.jacobian(0, 0) = m(0, 0) - 1, v.jacobian(0, 1) = m(0, 1) / cr;
    v.jacobian(1, 0) = m(1, 0) * cr, v.jacobian(1, 1) = m(1, 1) - 1;
    if (dfdp) {
      v.jacobian(0, 2) = v.shot.end_p[0] * span;
      v.jacobian(1, 2) = v.shot.end_p[1] * cr * span;
      return v;
    }
    constexpr double kDelta = 1e-6;
    const Eigen::Vector3d du(0, 0, kDelta);
    const Shot plus = shoot(u + du);
    const Shot minus = shoot(u - du);
    v.jacobian(0, 2) = (plus.end[0] - minus.end[0]) / (2 * kDelta);
    v.jacobian(1, 2) = (plus.end[1] - minus.end[1]) * cr / (2 * kDelta);
    return v;
  };
  auto tangent = [](const Eigen::Matrix<double, 2, 3>& j, const Eigen::Vector3d& previous) {
    Eigen::Vector3d t = Eigen::Vector3d(j.row(0)).cross(Eigen::Vector3d(j.row(1)));
    t.normalize();
    return t.dot(previous) < 0 ? Eigen::Vector3d(-t) : t;
  };
  Continuation out;
  out.parameter = name;
  auto record = [&](const Eigen::Vector3d& u, const Shot& shot) {
    ContinuationPoint q;
    q.parameter = start + u[2] * span;
    q.alpha0 = u[0], q.alpha_rate0 = u[1] / cr;
    q.max_abs_alpha = shot.max_abs_alpha;
    q.floquet = floquet_of(shot, T, o.motion.boundary_tolerance);
    out.points.push_back(q);
  };
  // The start: Newton at p = start.
  PeriodicMotionOptions first = o.motion;
  first.fast_options.error_estimate = false;
  const double x0[2] = {first.alpha0, first.alpha_rate0};
  now = start;
  set(start);
  const Newton n0 = newton(shooter, x0, T, first, true);
  if (!n0.converged) {
    throw SolverError("continuation: no periodic motion found at " + name + " = " + format_value(start) +
                      " (Newton did not converge: the vehicle does not librate about alpha = 0 there)");
  }
  Eigen::Vector3d u(n0.x[0], n0.x[1] * cr, 0);
  Eval ev = evaluate_at(u);
  record(u, ev.shot);
  Eigen::Vector3d tau = tangent(ev.jacobian, Eigen::Vector3d(0, 0, 1));
  double ds = o.step;
  auto tests = [](const Shot& s) {
    const Eigen::Matrix2d& m = s.damped;
    return std::pair<double, double>((m - Eigen::Matrix2d::Identity()).determinant(),
                                     (m + Eigen::Matrix2d::Identity()).determinant());
  };
  auto previous_tests = tests(ev.shot);
  // Predictor along the tangent by sigma from u, corrector (Newton) on G = 0 and
  // tau . (v - u - sigma tau) = 0: the converged point or nothing.
  struct Corrected {
    Eigen::Vector3d v;
    Eval eval;
    int iterations;
  };
  auto correct = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& t, double sigma) -> std::optional<Corrected> {
    const Eigen::Vector3d predicted = from + sigma * t;
    Corrected c{predicted, {}, 0};
    try {
      for (; c.iterations < 8; ++c.iterations) {
        c.eval = evaluate_at(c.v);
        Eigen::Matrix3d a;
        a.topRows<2>() = c.eval.jacobian;
        a.row(2) = t.transpose();
        Eigen::Vector3d r;
        r << c.eval.g, t.dot(c.v - predicted);
        const Eigen::Vector3d dv = -a.partialPivLu().solve(r);
        if (!dv.allFinite()) return std::nullopt;
        c.v += dv;
        if (dv.cwiseAbs().maxCoeff() <= 1e-10 &&
            c.eval.g.cwiseAbs().maxCoeff() <= 10 * o.motion.tolerance * std::max(1.0, std::abs(c.v[0]))) {
          c.eval = evaluate_at(c.v);
          return c;
        }
      }
    } catch (const SolverError&) {
      // a predicted state the collocation cannot follow (tumbling): a shorter step
    } catch (const InputError&) {
      // a parameter outside its valid range (e.g. inertias no longer a rigid body)
    }
    return std::nullopt;
  };
  while (static_cast<int>(out.points.size()) < o.max_points) {
    check_interrupt("continuation");
    std::optional<Corrected> next = correct(u, tau, ds);
    // A step may cross a stable band at most partly: rho changes by at most a quarter
    // half-turn, so that each multiplier crossing of +-1 is seen on its own.
    if (next && std::abs(floquet_of(next->eval.shot, T, o.motion.boundary_tolerance).rotation_number -
                         out.points.back().floquet.rotation_number) > 0.25) {
      next.reset();
    }
    if (!next) {
      ds *= 0.5;
      if (ds < o.min_step) {
        out.stopped = "lost the branch after " + name + " = " + format_value(out.points.back().parameter) +
                      " (the corrector failed down to the smallest step)";
        return out;
      }
      continue;
    }
    const auto now = tests(next->eval.shot);
    const int after = static_cast<int>(out.points.size()) - 1;
    // A test function's sign change within the step: its zero by the Illinois variant of
    // regula falsi on sigma, each trial corrected onto the branch.
    auto locate = [&](double f0, double f1, Bifurcation::Kind kind, bool first) {
      if (!(std::signbit(f0) != std::signbit(f1))) return;
      double lo = 0, hi = ds, flo = f0, fhi = f1;
      Eigen::Vector3d at = next->v;
      int side = 0;
      for (int it = 0; it < 40 && hi - lo > 1e-10; ++it) {
        const double sigma = (lo * fhi - hi * flo) / (fhi - flo);
        const std::optional<Corrected> c = correct(u, tau, sigma);
        if (!c) break;
        at = c->v;
        const auto t = tests(c->eval.shot);
        const double f = first ? t.first : t.second;
        if (std::signbit(f) == std::signbit(flo)) {
          lo = sigma, flo = f;
          if (side == -1) fhi *= 0.5;
          side = -1;
        } else {
          hi = sigma, fhi = f;
          if (side == 1) flo *= 0.5;
          side = 1;
        }
      }
      out.bifurcations.push_back(Bifurcation{kind, start + at[2] * span, at[0], after});
    };
    const Eigen::Vector3d tau_next = tangent(next->eval.jacobian, tau);
    // +1: a fold where the branch turns back in p, else a branch point.
    const bool turns = std::signbit(tau[2]) != std::signbit(tau_next[2]);
    locate(previous_tests.first, now.first, turns ? Bifurcation::fold : Bifurcation::branch_point, true);
    locate(previous_tests.second, now.second, Bifurcation::period_doubling, false);
    u = next->v;
    record(u, next->eval.shot);
    previous_tests = now;
    tau = tau_next;
    if (next->iterations <= 3) ds = std::min(ds * 1.5, o.max_step);
    if (out.points.back().max_abs_alpha > o.max_amplitude) {
      out.stopped = "the motion's max |alpha| exceeds " + format_value(o.max_amplitude * 180 / pi) + " deg at " + name +
                    " = " + format_value(out.points.back().parameter) + ": no libration near alpha = 0 beyond";
      return out;
    }
    if (u[2] >= 1) {
      out.reached_stop = true;
      out.stopped = "reached the stop value";
      return out;
    }
    if (u[2] < 0) {
      out.stopped = "the branch turned back past the start value";
      return out;
    }
  }
  out.stopped = "reached max_points = " + std::to_string(o.max_points);
  return out;
}

}  // namespace

Continuation continue_periodic_motion(const ModelSpec& spec, const std::string& name, double start, double stop,
                                      const std::optional<MomentCurve>& curve, const ContinuationOptions& o) {
  const Parameter& par = model_parameter(name);
  if (par.retabulates) {
    throw InputError("continuation: parameter '" + name +
                     "' changes the orbit's functions of time; continue in a parameter that does not (" +
                     "the vehicle's, the coefficients' or the density scale)");
  }
  par.check(start, "continuation start");
  par.check(stop, "continuation stop");
  check_continuation(start, stop, o);
  const MomentCurve* c = curve ? &*curve : nullptr;
  const auto source = make_source(spec);
  auto model_at = [&](double p) {
    ModelParameters q = spec;
    par.set(q, p);
    return PitchModel(source, q.vehicle, q.coefficients, q.options);
  };
  // The models at the ends are kept (the grid's design reads both, point by point); a model
  // between them is built once for each new value, not for each shot at it.
  PitchModel at_start = model_at(start), at_stop = model_at(stop), moving = at_start;
  double moving_at = start;
  const PitchModel* current = &at_start;
  const PeriodicEquation e = model_equation(current, c);
  auto set = [&](double p) {
    if (p == start) {
      current = &at_start;
    } else if (p == stop) {
      current = &at_stop;
    } else {
      if (p != moving_at) moving = model_at(p), moving_at = p;
      current = &moving;
    }
  };
  return continue_equation(e, set, name, start, stop, o);
}

Continuation continue_periodic_motion(const SystemFamily& family, const std::string& name, double start, double stop,
                                      const ForcedOscillator& oscillator, const ContinuationOptions& o) {
  const int i = family.index(name);
  if (family.retabulates(i)) {
    throw InputError("continuation: parameter '" + name + "' changes the family's functions of time; continue in one "
                     "that does not");
  }
  family.check(i, start, "continuation start");
  family.check(i, stop, "continuation stop");
  check_continuation(start, stop, o);
  if (oscillator.nonlinearity != "sine" && oscillator.nonlinearity != "linear") {
    throw InputError("continuation: oscillator nonlinearity must be 'sine' or 'linear', got '" +
                     oscillator.nonlinearity + "'");
  }
  require_finite(oscillator.forcing, "continuation: oscillator forcing amplitude");
  if (oscillator.harmonic < 0) {
    throw InputError("continuation: oscillator harmonic must be >= 0, got " + std::to_string(oscillator.harmonic));
  }
  std::vector<double> at = family.unset();
  const std::shared_ptr<const BasisFunctions> basis = family.basis(at);
  const int n = basis->size();
  // The weights at the ends and at the current value, computed once for each new value.
  auto weights_at = [&](double p) {
    at[i] = p;
    return family.weights(at);
  };
  const Weights w_start = weights_at(start), w_stop = weights_at(stop);
  Weights w_moving = w_start;
  double moving_at = start;
  const Weights* wp = &w_start;
  auto set = [&](double p) {
    if (p == start) {
      wp = &w_start;
    } else if (p == stop) {
      wp = &w_stop;
    } else {
      if (p != moving_at) w_moving = weights_at(p), moving_at = p;
      wp = &w_moving;
    }
  };
  const bool sine = oscillator.nonlinearity == "sine";
  const double omega = 2 * pi * oscillator.harmonic / basis->period(), amplitude = oscillator.forcing;
  PeriodicEquation e;
  e.period = basis->period();
  e.functions = n;
  e.basis = [basis](double t, double* f) { basis->evaluate(t, f); };
  e.rhs = [&wp, n, sine, omega, amplitude](double t, const double* f, double alpha, double rate, double* out) {
    const Weights& w = *wp;
    const double d = weighted_sum(w.damping, f, n), k = weighted_sum(w.stiffness, f, n);
    out[0] = d * rate + k * (sine ? std::sin(alpha) : alpha) + weighted_sum(w.forcing, f, n) +
             amplitude * std::cos(omega * t);
    out[1] = k * (sine ? std::cos(alpha) : 1.0);
    out[2] = d;
  };
  e.breakpoints = basis->breakpoints();
  return continue_equation(e, set, name, start, stop, o);
}

}  // namespace dipte
