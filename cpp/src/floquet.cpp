#include "dipte/floquet.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Eigenvalues>

#include "detail/cvode.hpp"
#include "detail/fast_grid.hpp"
#include "detail/magnus.hpp"
#include "dipte/family.hpp"
#include "dipte/errors.hpp"
#include "dipte/rotation.hpp"

namespace dipte {

MathieuSystem::MathieuSystem(double a, double q) : a_(a), q_(q) {
  require_finite(a, "Mathieu a");
  require_finite(q, "Mathieu q");
}

double MathieuSystem::period() const { return pi; }

void MathieuSystem::at(double t, double& d, double& d_rate, double& k) const {
  d = 0, d_rate = 0, k = -(a_ - 2 * q_ * std::cos(2 * t));
}

std::string MathieuSystem::name() const {
  return "Mathieu a = " + format_value(a_) + ", q = " + format_value(q_);
}

namespace {

void require_periodic_samples(const Eigen::ArrayXd& y, const std::string& what, double tolerance) {
  const double range = y.maxCoeff() - y.minCoeff();
  if (y.size() < 3) return;
  // The wrap-around step compared with the largest step between neighbours inside.
  double largest = 0;
  for (Eigen::Index i = 1; i < y.size(); ++i) largest = std::max(largest, std::abs(y[i] - y[i - 1]));
  const double wrap = std::abs(y[0] - y[y.size() - 1]);
  if (range > 0 && wrap > largest * (1 + 1e-12) && wrap > tolerance * range) {
    throw InputError("tabulated " + what + " is not periodic: the step from the last sample to the first (" +
                     format_value(wrap) + ") exceeds " + format_value(tolerance) +
                     " of the data's range (" + format_value(range) +
                     ") and every step between neighbours; sample one period, without repeating t = T");
  }
}

}  // namespace

TabulatedSystem::TabulatedSystem(const Eigen::Ref<const Eigen::ArrayXd>& t,
                                 const Eigen::Ref<const Eigen::ArrayXd>& damping,
                                 const Eigen::Ref<const Eigen::ArrayXd>& stiffness, double period,
                                 double periodicity_tolerance)
    : period_(period),
      d_(t, damping, period, FitTarget::linear),
      k_(t, stiffness, period, FitTarget::linear) {
  require_periodic_samples(damping, "damping d(t)", periodicity_tolerance);
  require_periodic_samples(stiffness, "stiffness k(t)", periodicity_tolerance);
}

void TabulatedSystem::at(double t, double& d, double& d_rate, double& k) const {
  double d2, k1, k2;
  d_.evaluate(t, d, d_rate, d2);
  k_.evaluate(t, k, k1, k2);
}

SeriesSystem::SeriesSystem(BasisSeries damping, BasisSeries stiffness)
    : d_(std::move(damping)), k_(std::move(stiffness)) {
  if (std::abs(d_.period() - k_.period()) > 1e-12 * d_.period()) {
    throw InputError("series system: d has period " + format_value(d_.period()) + " but k has " +
                     format_value(k_.period()));
  }
}

void SeriesSystem::at(double t, double& d, double& d_rate, double& k) const {
  double d2, k1, k2;
  d_.evaluate(t, d, d_rate, d2);
  k_.evaluate(t, k, k1, k2);
}

DIPTE_CHOICE_TABLE(StabilityClass, stability_class_choices, "stability_class", "Hill class",
                   {StabilityClass::stable, "stable", "|phi| < 1: bounded"},
                   {StabilityClass::unstable, "unstable", "phi > 1: growing"},
                   {StabilityClass::period_doubling, "period_doubling", "phi < -1: growing, multipliers negative"},
                   {StabilityClass::boundary, "boundary", "| |phi| - 1 | within the boundary tolerance"})

std::string to_string(StabilityClass c) { return stability_class_choices().name(c); }

StabilityClass hill_class(double phi, double boundary_tolerance) {
  const double a = std::abs(phi);
  if (std::abs(a - 1) <= boundary_tolerance) return StabilityClass::boundary;
  if (a < 1) return StabilityClass::stable;
  return phi > 0 ? StabilityClass::unstable : StabilityClass::period_doubling;
}

double hill_spectral_radius(double phi) {
  const double a = std::abs(phi);
  return a <= 1 ? 1.0 : a + std::sqrt((a - 1) * (a + 1));
}

HillSpectrum hill_spectrum(double phi, double period, double boundary_tolerance) {
  require_positive(period, "period T");
  if (!(boundary_tolerance >= 0)) {
    throw InputError("boundary tolerance must be >= 0, got " + format_value(boundary_tolerance));
  }
  HillSpectrum s;
  const double a = std::abs(phi);
  if (std::isnan(phi)) throw SolverError("Floquet: phi = tr(Phi_H)/2 is nan");
  s.classification = hill_class(phi, boundary_tolerance);
  if (a <= 1) {
    const double im = std::sqrt(1 - phi * phi);
    s.multipliers[0] = {phi, im};
    s.multipliers[1] = {phi, -im};
    s.spectral_radius = hill_spectral_radius(phi);
    s.exponent = 0;
  } else {
    // phi +- sqrt(phi^2 - 1) without cancellation: the small root is 1 / the large one.
    const double big = phi + std::copysign(std::sqrt((a - 1) * (a + 1)), phi);
    s.multipliers[0] = big;
    s.multipliers[1] = 1 / big;
    s.spectral_radius = hill_spectral_radius(phi);  // |big|, the same bits
    s.exponent = std::acosh(a) / period;
  }
  return s;
}

namespace {

// Fills every derived field from the two monodromies and int d.
FloquetResult assemble(const Eigen::Matrix2d& hill, const Eigen::Matrix2d& damped,
                       double damping_integral, double rotation, double period, double boundary_tolerance) {
  FloquetResult r;
  r.hill_monodromy = hill;
  r.damped_monodromy = damped;
  r.period = period;
  r.phi = 0.5 * hill.trace();
  r.rotation_number = rotation;
  r.hill = hill_spectrum(r.phi, period, boundary_tolerance);
  r.hill_det_error = std::abs(hill.determinant() - 1);
  r.damping_integral = damping_integral;
  r.damped_det_error = std::abs(damped.determinant() / std::exp(damping_integral) - 1);
  const Eigen::EigenSolver<Eigen::Matrix2d> eig(damped);
  const auto lambda = eig.eigenvalues();
  r.damped_multipliers[0] = lambda[0];
  r.damped_multipliers[1] = lambda[1];
  r.damped_spectral_radius = std::max(std::abs(lambda[0]), std::abs(lambda[1]));
  // |lambda_i| = exp(int d / 2) |rho_i| (sorted by modulus).
  const double scale = std::exp(0.5 * damping_integral);
  double l_lo = std::abs(lambda[0]), l_hi = std::abs(lambda[1]);
  if (l_lo > l_hi) std::swap(l_lo, l_hi);
  double r_lo = std::abs(r.hill.multipliers[0]), r_hi = std::abs(r.hill.multipliers[1]);
  if (r_lo > r_hi) std::swap(r_lo, r_hi);
  r.damped_multiplier_error =
      std::max(std::abs(l_lo - scale * r_lo), std::abs(l_hi - scale * r_hi)) / r.damped_spectral_radius;
  r.asymptotically_stable = r.damped_spectral_radius < 1;
  r.error_estimate = std::numeric_limits<double>::quiet_NaN();
  r.error_estimate_trusted = false;
  return r;
}

}  // namespace

FloquetResult floquet_from_damped(const Eigen::Matrix2d& damped, double damping0, double damping_integral,
                                  const double zeros[2], double period, double boundary_tolerance) {
  require_positive(period, "period T");
  Eigen::Matrix2d L, Linv;
  L << 1, 0, 0.5 * damping0, 1;
  Linv << 1, 0, -0.5 * damping0, 1;
  const Eigen::Matrix2d hill = std::exp(-0.5 * damping_integral) * (Linv * damped * L);
  const double turns[2] = {lifted_half_turns(1, 0, zeros[0], hill(0, 0), hill(1, 0)),
                           lifted_half_turns(0, 1, zeros[1], hill(0, 1), hill(1, 1))};
  return assemble(hill, damped, damping_integral, rotation_number(hill, turns), period, boundary_tolerance);
}

namespace {

struct CvodeUser {
  const PeriodicSystem* system;
};

void monodromy_rhs(double t, const double* y, double* ydot, void* user) {
  const PeriodicSystem& s = *static_cast<CvodeUser*>(user)->system;
  double d, d1, k;
  s.at(t, d, d1, k);
  const double b = hill_coefficient(d * d, d1, k);
  for (int col = 0; col < 2; ++col) {
    const double* x = y + 2 * col;  // Hill column: (x, x')
    ydot[2 * col] = x[1];
    ydot[2 * col + 1] = -b * x[0];
    const double* z = y + 4 + 2 * col;  // damped column: (z, z')
    ydot[4 + 2 * col] = z[1];
    ydot[4 + 2 * col + 1] = k * z[0] + d * z[1];
  }
  ydot[8] = d;
  // Prufer angles of the Hill columns, beta = r sin theta, beta' = r cos theta.
  for (int col = 0; col < 2; ++col) {
    const double c = std::cos(y[9 + col]), s_ = std::sin(y[9 + col]);
    ydot[9 + col] = c * c + b * s_ * s_;
  }
}

}  // namespace

FloquetResult floquet_cvode(const PeriodicSystem& system, const IntegratorOptions& options,
                            double boundary_tolerance) {
  const double T = system.period();
  require_positive(T, "period T");
  CvodeUser user{&system};
  detail::Cvode cvode(11, options, &monodromy_rhs, &user);
  // theta(0) = atan2(beta, beta'): pi / 2 for the column from (1, 0), 0 for (0, 1).
  double y[11] = {1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5 * pi, 0};
  cvode.reset(0, y);
  // Straight through the breakpoints: stopping there, with or without a restart, cost more
  // steps and gave no consistent gain in accuracy (measured on linear-in-log density with
  // ~500 jumps of b per orbit: restarts 1.5-3.4x the steps, errors 0.4-4.8x; stops alone
  // 1-1.5x the steps, errors 3-5x).
  cvode.advance(T, y);
  Eigen::Matrix2d hill, damped;
  hill << y[0], y[2], y[1], y[3];
  damped << y[4], y[6], y[5], y[7];
  const double turns[2] = {(y[9] - 0.5 * pi) / pi, y[10] / pi};
  FloquetResult r = assemble(hill, damped, y[8], rotation_number(hill, turns), T, boundary_tolerance);
  r.stats = cvode.stats();
  return r;
}

FloquetResult floquet_fast(const PeriodicSystem& system, const FastOptions& options,
                           double boundary_tolerance) {
  const auto* affine = dynamic_cast<const AffineSystem*>(&system);
  std::optional<AffineSystem> wrapped;
  if (affine == nullptr) {  // the caller keeps the system alive for the call: no ownership
    wrapped.emplace(system_basis(std::shared_ptr<const PeriodicSystem>(&system, [](const PeriodicSystem*) {})),
                    unit_system_weights());
    affine = &*wrapped;
  }
  const Weights::Row& b = affine->hill_weights();
  const detail::FastGrid grid = detail::fast_grid(affine->basis(), b, options);
  const Weights* cells[1] = {&affine->weights()};
  const Weights::Row* rows[1] = {&b};
  detail::FastCell cell;
  detail::fast_cells(grid, cells, rows, 1, &cell);
  double d0, d01, k0;
  affine->at(0, d0, d01, k0);
  Eigen::Matrix2d hill;
  hill << cell.monodromy[0], cell.monodromy[1], cell.monodromy[2], cell.monodromy[3];
  Eigen::Matrix2d L, Linv;
  L << 1, 0, 0.5 * d0, 1;
  Linv << 1, 0, -0.5 * d0, 1;
  const Eigen::Matrix2d damped = std::exp(0.5 * cell.damping_integral) * (L * hill * Linv);
  FloquetResult r =
      assemble(hill, damped, cell.damping_integral, cell.rotation_number, affine->period(), boundary_tolerance);
  r.error_estimate = cell.estimate;
  r.error_estimate_trusted = options.error_estimate && affine->smooth();
  return r;
}

std::string fast_path_isa() { return detail::simd_name(detail::simd_in_use()); }

}  // namespace dipte
