#pragma once
/// Floquet analysis of the periodic pitch equation (docs/model.md).
/// Hill form beta'' + b(t) beta = 0, b = -k + d'/2 - d^2/4; the damped form
/// alpha'' = d alpha' + k alpha. Periodic coefficients from the DiPTE model or from
/// anything else T-periodic (tabulated samples, series, the Mathieu equation).
#include <complex>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "dipte/basis_fit.hpp"
#include "dipte/choice.hpp"
#include "dipte/integrator.hpp"
#include "dipte/model.hpp"
#include "dipte/periodic_spline.hpp"
#include "dipte/periodic_system.hpp"

namespace dipte {

/// The DiPTE pitch model's homogeneous equation as a periodic system (its affine form).
class ModelSystem final : public AffineSystem {
 public:
  explicit ModelSystem(const PitchModel& model) : AffineSystem(model.system()), model_(model) {}
  const PitchModel& model() const { return model_; }

 private:
  PitchModel model_;
};

/// x'' + (a - 2 q cos 2t) x = 0: b = a - 2 q cos 2t, d = 0, T = pi.
class MathieuSystem final : public PeriodicSystem {
 public:
  MathieuSystem(double a, double q);
  double period() const override;
  void at(double t, double& d, double& d_rate, double& k) const override;
  std::string name() const override;
  bool smooth() const override { return true; }
  double a() const { return a_; }
  double q() const { return q_; }

 private:
  double a_, q_;
};

/// Coefficients tabulated over one period: t_i = i T / N (or any increasing nodes in
/// [0, T)), interpolated by periodic cubic splines; d' from d's spline.
class TabulatedSystem final : public PeriodicSystem {
 public:
  /// damping d(t_i) [1/s] and stiffness k(t_i) [1/s^2]. The samples must describe a
  /// periodic function: a jump between the last sample and the first larger than
  /// `periodicity_tolerance` times the data's range is rejected (InputError).
  TabulatedSystem(const Eigen::Ref<const Eigen::ArrayXd>& t, const Eigen::Ref<const Eigen::ArrayXd>& damping,
                  const Eigen::Ref<const Eigen::ArrayXd>& stiffness, double period,
                  double periodicity_tolerance = 0.5);
  double period() const override { return period_; }
  void at(double t, double& d, double& d_rate, double& k) const override;
  std::string name() const override { return "tabulated coefficients"; }
  bool smooth() const override { return true; }  ///< periodic cubic splines: C2

 private:
  double period_;
  PeriodicSpline d_, k_;
};

/// d(t) and k(t) given as fitted series (docs/model.md).
class SeriesSystem final : public PeriodicSystem {
 public:
  SeriesSystem(BasisSeries damping, BasisSeries stiffness);
  double period() const override { return d_.period(); }
  void at(double t, double& d, double& d_rate, double& k) const override;
  std::string name() const override { return "series coefficients"; }
  bool smooth() const override { return true; }

 private:
  BasisSeries d_, k_;
};

/// Hill class of the monodromy (docs/model.md).
enum class StabilityClass {
  stable,           ///< |phi| < 1: elliptic, bounded
  unstable,         ///< phi > 1: hyperbolic
  period_doubling,  ///< phi < -1: unstable, multipliers negative
  boundary,         ///< | |phi| - 1 | <= boundary tolerance
};
/// The classes' names in the order of their codes (chart files' hill_class; dipte/choice.hpp).
const ChoiceTable<StabilityClass>& stability_class_choices();
std::string to_string(StabilityClass c);

/// Classification and derived figures of phi = tr(Phi_H) / 2.
struct HillSpectrum {
  StabilityClass classification;
  std::complex<double> multipliers[2];  ///< rho_1,2 = phi +- sqrt(phi^2 - 1)
  double spectral_radius;               ///< max |rho| (1 when |phi| <= 1)
  double exponent;                      ///< arccosh(|phi|) / T [1/time unit] (unstable; else 0)
};
HillSpectrum hill_spectrum(double phi, double period, double boundary_tolerance);
/// hill_spectrum's classification alone (no checks of its arguments): what a chart cell needs.
StabilityClass hill_class(double phi, double boundary_tolerance);
/// hill_spectrum's spectral radius alone: 1 for |phi| <= 1, |phi| + sqrt(phi^2 - 1) above.
double hill_spectral_radius(double phi);

/// A Floquet analysis: both monodromies and every check.
struct FloquetResult {
  Eigen::Matrix2d hill_monodromy;     ///< Phi_H
  Eigen::Matrix2d damped_monodromy;   ///< Phi_D
  double phi;                         ///< tr(Phi_H) / 2
  /// The lifted rotation number rho [half-turns per period] (dipte/rotation.hpp): an integer
  /// where |phi| >= 1, phi = cos(pi rho) where |phi| < 1; its integer part names the band.
  double rotation_number;
  HillSpectrum hill;
  double hill_det_error;              ///< |det Phi_H - 1| (Liouville: 0)
  double damping_integral;            ///< int_0^T d dt [-]
  double damped_det_error;            ///< |det Phi_D / exp(int d) - 1|
  std::complex<double> damped_multipliers[2];  ///< eigenvalues of Phi_D
  double damped_spectral_radius;      ///< max |lambda_D|
  double damped_multiplier_error;     ///< max_i | |lambda_i| - exp(int d / 2) |rho_i| | / max|lambda|
  bool asymptotically_stable;         ///< max |lambda_D| < 1
  double period;                      ///< T
  IntegratorStats stats;              ///< CVODE's (reference path); zeros for the fast path
  double error_estimate;              ///< fast path: Richardson estimate of |delta phi|; CVODE: nan
  bool error_estimate_trusted;        ///< fast path: the system is smooth (PeriodicSystem::smooth); else false
};

/// |phi| within this of 1 (a multiplier within it of the unit circle): the class 'boundary' [-].
/// Every Floquet result's default: points, charts, margins, roll-yaw, the mission.
inline constexpr double default_boundary_tolerance = 1e-8;

/// Reference path: CVODE integrates Phi_H' = [[0,1],[-b,0]] Phi_H, Phi_D' = [[0,1],[k,d]] Phi_D,
/// int d and the Prufer angles theta' = cos^2 theta + b sin^2 theta of Phi_H's two columns
/// (for the rotation number) over one period from the identity (one 11-state system).
FloquetResult floquet_cvode(const PeriodicSystem& system, const IntegratorOptions& options = {},
                            double boundary_tolerance = default_boundary_tolerance);

/// The Floquet result of alpha'' = d alpha' + k alpha from its damped monodromy Phi_D over one
/// period T, d(0) [1/s], int_0^T d dt [-] and the zeros of alpha crossed over the period by the
/// solutions from (alpha, alpha') = (1, d(0) / 2) and (0, 1): those of Phi_H's columns, since
/// alpha = beta exp((1/2) int d) and Phi_H = exp(-int d / 2) L^-1 Phi_D L, L = [[1, 0], [d(0) / 2, 1]].
/// For a monodromy integrated by other means (the variational equation about a periodic motion).
FloquetResult floquet_from_damped(const Eigen::Matrix2d& damped, double damping0, double damping_integral,
                                  const double zeros[2], double period, double boundary_tolerance = default_boundary_tolerance);

/// Fast path options: a fixed step grid for 6th-order Magnus steps (docs/model.md's engine
/// for charts), with local step h chosen so that h sqrt(|b(t)|) <= theta, and never
/// more than T / min_steps.
struct FastOptions {
  double theta = 0.25;       ///< max phase advance per step [rad] (accuracy knob)
  int min_steps = 64;        ///< at least this many steps per period (bounds the step where b is small)
  /// Also propagate on the 2h grid: Richardson's estimate of phi_h's error, and phi (and
  /// Phi_H) extrapolated from both grids, far more accurate than phi_h alone.
  bool error_estimate = true;
};

/// Fast path for one system: an affine system's basis functions tabulated at the Gauss
/// nodes of the step grid (any other system through the basis {k, d', d^2, d}), the steps
/// following sqrt(sum_j |w_b[j] f_j(t)|) / theta, as a chart cell's do.
/// Phi_D follows from Phi_H exactly: Phi_D = exp(int d / 2) L Phi_H L^-1, L = [[1,0],[d(0)/2,1]].
FloquetResult floquet_fast(const PeriodicSystem& system, const FastOptions& options = {},
                           double boundary_tolerance = default_boundary_tolerance);

/// The instruction set the fast path runs on: "avx512", "avx2" or "baseline", the fastest
/// this CPU supports unless the environment variable DIPTE_SIMD names another. Every
/// variant gives bit-identical results; only the speed differs.
std::string fast_path_isa();

}  // namespace dipte
