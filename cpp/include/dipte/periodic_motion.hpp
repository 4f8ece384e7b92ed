#pragma once
/// The forced periodic motion of the nonlinear pitch equation and its Floquet multipliers
/// (docs/model.md, "The forced periodic motion"). The forcing (the turning flow direction and
/// the gravity-gradient term f_g) drives a T-periodic motion of a few degrees; the multipliers
/// that decide its stability are those of the variational equation about that motion, not
/// about alpha = 0. Found by Newton shooting on (alpha(0), alpha'(0)), the Jacobian from the
/// variational equation integrated beside the motion (CVODE).
#include <complex>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dipte/floquet.hpp"
#include "dipte/integrator.hpp"
#include "dipte/model.hpp"
#include "dipte/nonlinear_pitch.hpp"

namespace dipte {

/// A T-periodic equation alpha'' = f(t, alpha, alpha'), whose right-hand side may read
/// `functions` functions of time (the model's basis functions): the fast path tabulates them
/// once at its fixed nodes, so that each Newton shot costs arithmetic only.
struct PeriodicEquation {
  double period = 0;  ///< T [s]
  int functions = 0;  ///< how many values basis(t, out) writes (0: the right-hand side reads t alone)
  std::function<void(double, double*)> basis;
  /// rhs(t, f, alpha, alpha', out), f the basis values at t: out[0] = alpha'' [rad/s^2],
  /// out[1] = d alpha'' / d alpha [1/s^2], out[2] = d alpha'' / d alpha' [1/s].
  std::function<void(double, const double*, double, double, double*)> rhs;
  /// Times in [0, T) [s] where a function or a derivative may jump: the fast path's steps end
  /// there, so that every step integrates a smooth right-hand side.
  std::vector<double> breakpoints;
};

struct PeriodicMotionOptions {
  /// true: the fast path, sixth-order Gauss-Legendre collocation on a fixed step grid designed
  /// as the Floquet fast path's (phase advance theta per step at alpha = 0, at least min_steps
  /// a period), its periodic state and monodromy extrapolated from the h and 2h grids, with
  /// Richardson's estimate of phi's error when fast_options.error_estimate; false: CVODE.
  bool fast = true;
  FastOptions fast_options{0.1, 64, true};
  /// The CVODE path's. At most 1e5 steps a period: a start that tumbles fails in seconds.
  IntegratorOptions integrator{Method::adams, 1e-12, 1e-14, 100000};
  /// Newton stops when max(|delta alpha| [rad], |delta alpha'| T / (2 pi) [rad]) over one
  /// period is at most tolerance max(1, |alpha(0)|).
  double tolerance = 1e-10;
  int max_iterations = 30;
  double alpha0 = 0;       ///< the iteration's start [rad]
  double alpha_rate0 = 0;  ///< [rad/s]
  int points = 400;        ///< samples of the motion over the period (>= 4)
  double boundary_tolerance = default_boundary_tolerance;  ///< as for every Floquet result
  /// The model's equation only (not a PeriodicEquation's): its forcing terms (the kinematic
  /// -phi_v'', the gravity-gradient f_g cos 2 alpha and M_q phi_v') times this factor [-].
  /// 1 is the model; towards 0 the motion shrinks to alpha = 0 and its multipliers tend to
  /// those about alpha = 0 (docs/model.md, "The forced periodic motion").
  double forcing_scale = 1;
};

struct PeriodicMotion {
  bool converged = false;
  int iterations = 0;
  double residual = 0;      ///< the last scaled mismatch (see PeriodicMotionOptions::tolerance) [rad]
  double alpha0 = 0;        ///< the periodic state at t = 0 [rad]
  double alpha_rate0 = 0;   ///< [rad/s]
  double max_abs_alpha = 0; ///< over the samples of one period [rad]
  Eigen::ArrayXd time, alpha, alpha_rate;  ///< one period of the motion [s], [rad], [rad/s]
  /// The variational equation about the motion, y'' = (df/dalpha') y' + (df/dalpha) y: its
  /// monodromy is `floquet.damped_monodromy`, and phi, class, rho and max |lambda_D| follow
  /// as for any periodic system (Hill's Phi_H = exp(-int d / 2) L^-1 Phi_D L). On the fast
  /// path its error_estimate is Richardson's (h against 2h grid) estimate of phi's error.
  FloquetResult floquet;
  int steps = 0;  ///< the fast path's steps a period (0 on the CVODE path)
};

/// Newton shooting for any periodic equation. Not converged (converged = false, the last
/// iterate kept) when the iteration stalls or Phi_D - I is singular (a multiplier at +1: a
/// fold, no isolated periodic motion). Throws InputError for a bad period or options.
PeriodicMotion periodic_motion(const PeriodicEquation& equation, const PeriodicMotionOptions& options = {});

/// The model's nonlinear pitch equation (nonlinear_pitch.hpp: its forcing must be kepler).
PeriodicMotion periodic_motion(const PitchModel& model, const std::optional<MomentCurve>& curve = std::nullopt,
                               const PeriodicMotionOptions& options = {});

}  // namespace dipte
