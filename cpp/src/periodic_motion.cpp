#include "dipte/periodic_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "detail/cvode.hpp"
#include "detail/magnus.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/orbit.hpp"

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
};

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

class CollocationShooter final : public Shooter {
 public:
  CollocationShooter(const PeriodicEquation& e, std::vector<double> h) : e_(e), h_(std::move(h)) {
    const std::size_t n = h_.size();
    const int J = std::max(e.functions, 1);
    start_.resize(n + 1);
    start_[0] = 0;
    for (std::size_t i = 0; i < n; ++i) start_[i + 1] = start_[i] + h_[i];
    start_[n] = e.period;  // the period exactly, whatever the rounding of the sum
    stages_.assign(3 * n * J, 0.0);
    ends_.assign((n + 1) * J, 0.0);
    if (e.functions > 0) {
      for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) e.basis(start_[i] + kC[k] * h_[i], &stages_[(3 * i + k) * J]);
        e.basis(start_[i], &ends_[i * J]);
      }
      e.basis(0.0, &ends_[n * J]);  // T is t = 0 again
    }
  }

  std::size_t steps() const { return h_.size(); }

  Shot shoot(double alpha, double rate, const Samples* samples) override {
    const int J = std::max(e_.functions, 1);
    const std::size_t n = h_.size();
    double out[3];
    evaluate(e_, linear, 0, &ends_[0], alpha, rate, out);
    Shot s;
    s.damping0 = out[2];
    std::vector<double> a, r, acc;  // the step ends, for the samples' Hermite interpolation
    if (samples != nullptr) a.assign(1, alpha), r.assign(1, rate), acc.assign(1, out[0]);
    Eigen::Vector2d y(alpha, rate);
    Eigen::Matrix2d phi = Eigen::Matrix2d::Identity();
    // The first components of the variational solutions from (1, d(0) / 2) and (0, 1).
    double col[2] = {1, 0};
    double zeros[2] = {0, 0};
    double damping_integral = 0;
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
      y += dy;
      phi = step * phi;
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
      // Basis polynomials of the quintic Hermite interpolant on [0, 1] and their derivatives.
      const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
      const double H0 = 1 - 10 * u3 + 15 * u4 - 6 * u5, H1 = u - 6 * u3 + 8 * u4 - 3 * u5,
                   H2 = 0.5 * (u2 - 3 * u3 + 3 * u4 - u5), H3 = 10 * u3 - 15 * u4 + 6 * u5,
                   H4 = -4 * u3 + 7 * u4 - 3 * u5, H5 = 0.5 * (u3 - 2 * u4 + u5);
      const double D0 = -30 * u2 + 60 * u3 - 30 * u4, D1 = 1 - 18 * u2 + 32 * u3 - 15 * u4,
                   D2 = 0.5 * (2 * u - 9 * u2 + 12 * u3 - 5 * u4), D3 = -D0,
                   D4 = -12 * u2 + 28 * u3 - 15 * u4, D5 = 0.5 * (3 * u2 - 8 * u3 + 5 * u4);
      (*out.alpha)[p] = H0 * a[i] + h * H1 * r[i] + h * h * H2 * acc[i] + H3 * a[i + 1] + h * H4 * r[i + 1] +
                        h * h * H5 * acc[i + 1];
      (*out.rate)[p] = (D0 * a[i] + D3 * a[i + 1]) / h + D1 * r[i] + D4 * r[i + 1] + h * (D2 * acc[i] + D5 * acc[i + 1]);
    }
  }

  const PeriodicEquation& e_;
  std::vector<double> h_, start_;
  std::vector<double> stages_, ends_;  // basis values at the Gauss nodes and the step starts
  std::vector<double> guess_;          // the last completed shot's stage increments, 6 a step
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

// The fast path's step grid: the Floquet fast path's rule (h sqrt(B) <= theta, at least
// min_steps a period) for B(t) = |k(t)| + d(t)^2 / 4 of the variational equation about
// alpha = 0, with a node at every breakpoint.
detail::StepGrid collocation_grid(const PeriodicEquation& e, const FastOptions& f) {
  const int J = std::max(e.functions, 1);
  std::vector<double> values(J);
  auto scale = [&](double t, double* out) {
    if (e.functions > 0) e.basis(t, values.data());
    double r[3];
    e.rhs(t, values.data(), 0, 0, r);
    out[0] = std::abs(r[1]) + 0.25 * r[2] * r[2];
  };
  const double bound[1] = {1};
  return detail::design_steps(e.period, 1, scale, bound, detail::StepRule{f.theta, f.min_steps}, 5e6,
                              checked_breakpoints(e.breakpoints, e.period, "periodic motion breakpoints"));
}

}  // namespace

PeriodicMotion periodic_motion(const PeriodicEquation& e, const PeriodicMotionOptions& o) {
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
    const detail::StepGrid grid = collocation_grid(e, o.fast_options);
    CollocationShooter fine(e, grid.h);
    const Newton n = newton(fine, start, T, o, true);
    keep(n);
    m.steps = static_cast<int>(fine.steps());
    Shot shot = n.shot;
    m.floquet = floquet_of(shot, T, o.boundary_tolerance);
    if (n.converged && o.fast_options.error_estimate) {
      // The same on the 2h grid from the h grid's motion (a step or two), then Richardson:
      // the h^6 terms of the periodic state, the monodromy and int d cancel.
      CollocationShooter coarse(e, detail::coarsen(grid).h);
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
    fine.shoot(m.alpha0, m.alpha_rate0, &samples);
  }
  m.max_abs_alpha = m.alpha.abs().maxCoeff();
  return m;
}

PeriodicMotion periodic_motion(const PitchModel& model, const std::optional<MomentCurve>& curve,
                               const PeriodicMotionOptions& options) {
  const MomentCurve* c = curve ? &*curve : nullptr;
  nonlinear_acceleration(model, c, 0, 0, 0);  // the model's forcing, before anything runs
  PeriodicEquation e;
  e.period = model.period();
  e.functions = model.basis().size();
  e.basis = [&model](double t, double* f) { model.basis().evaluate(t, f); };
  e.rhs = [&model, c](double, const double* f, double alpha, double rate, double* out) {
    NonlinearSlopes s;
    out[0] = nonlinear_acceleration_from_basis(model, c, f, alpha, rate, &s).total();
    out[1] = s.alpha, out[2] = s.rate;
  };
  e.breakpoints = model.basis().breakpoints();
  return periodic_motion(e, options);
}

}  // namespace dipte
