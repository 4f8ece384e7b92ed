#pragma once
/// Least-squares series of Jacobi elliptic functions over one period (docs/model.md):
/// y(t) ~ a_0 + sum_j a_j z_j(zeta_j(t)), j = 1..H, fitted by column-pivoted
/// (rank-revealing) Householder QR of the design matrix Z, never by the normal equations.
#include <string>

#include <Eigen/Core>

#include "dipte/choice.hpp"
#include "dipte/fit_target.hpp"
#include "dipte/interrupt.hpp"

namespace dipte {

/// Which functions make up the basis (each with the constant a_0).
enum class BasisFamily {
  sn,       ///< sn(zeta_j | m): odd about t = 0 (the paper's choice; cannot fit an even rho)
  cn,       ///< cn(zeta_j | m)
  dn,       ///< dn(zeta_j | m) (period 2 K; all ones at m = 0)
  sncn,     ///< sn and cn for each harmonic (2 H columns): the default
  fourier,  ///< sin and cos (2 H columns): the m = 0 limit of sncn
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<BasisFamily>& basis_family_choices();
BasisFamily parse_basis_family(const std::string& name);
std::string to_string(BasisFamily family);

/// How the argument zeta_j grows with time.
enum class ArgumentScaling {
  periodic,  ///< zeta_j = j P(m) t / T, P = 4 K (sn, cn) or 2 K (dn): period T / j exactly
  paper,     ///< zeta_j = j (2 pi / T) t, T-periodic only at m = 0 (the paper's Eq. Z)
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<ArgumentScaling>& argument_scaling_choices();
ArgumentScaling parse_argument_scaling(const std::string& name);
std::string to_string(ArgumentScaling scaling);

/// Options of a basis fit; the defaults are docs/model.md's.
struct BasisOptions {
  BasisFamily family = BasisFamily::sncn;
  ArgumentScaling scaling = ArgumentScaling::periodic;
  FitTarget target = FitTarget::log;
  int harmonics = 20;       ///< H >= 1
  double m = 0.19404;       ///< elliptic parameter m = k^2, used when !search_m (paper: k = 0.4405)
  bool search_m = true;     ///< choose m in [0, m_max] minimising S_r (not for fourier)
  double m_max = 0.99;      ///< upper end of the search, in (0, 1)
};

/// A fitted series: evaluates f, f', f'' analytically at any t [s].
class BasisSeries {
 public:
  BasisSeries(BasisFamily family, ArgumentScaling scaling, FitTarget target, int harmonics,
              double m, double period, Eigen::VectorXd coefficients);

  /// f, df/dt, d^2f/dt^2 at t [s] (data space: exp of the series for a log target).
  void evaluate(double t, double& f, double& df, double& d2f) const;
  double value(double t) const;
  Eigen::ArrayXd values(const Eigen::Ref<const Eigen::ArrayXd>& t) const;
  Eigen::ArrayXd derivatives(const Eigen::Ref<const Eigen::ArrayXd>& t) const;
  Eigen::ArrayXd second_derivatives(const Eigen::Ref<const Eigen::ArrayXd>& t) const;

  /// Basis functions at t (the row of Z; column 0 is the constant) and, if non-null,
  /// their first and second time derivatives. Each span has columns() entries.
  void basis_row(double t, double* row, double* d1 = nullptr, double* d2 = nullptr) const;
  /// Number of columns of Z: 1 + H, or 1 + 2 H for sncn and fourier.
  int columns() const;

  BasisFamily family() const { return family_; }
  ArgumentScaling scaling() const { return scaling_; }
  FitTarget target() const { return target_; }
  int harmonics() const { return harmonics_; }
  double m() const { return m_; }                ///< elliptic parameter m = k^2
  double period() const { return period_; }      ///< T [s]
  double quarter_period() const { return K_; }   ///< K(m)
  const Eigen::VectorXd& coefficients() const { return coefficients_; }  ///< a_0, a_1, ...

 private:
  BasisFamily family_;
  ArgumentScaling scaling_;
  FitTarget target_;
  int harmonics_;
  double m_, period_, K_;
  Eigen::VectorXd coefficients_;
};

/// A fit and its diagnostics.
struct BasisFit {
  BasisSeries series;
  ResidualStats samples;          ///< at the fitting samples, data space (S_r as the paper)
  double target_sum_squares;      ///< the least-squares objective (log space for `log`)
  int rank;                       ///< numerical rank of Z (== columns when accepted)
  double condition_number;        ///< cond_2(Z) = sigma_max / sigma_min
  double periodicity_defect;      ///< |f(T) - f(0)| (rounding for `periodic` scaling)
  double periodicity_defect_rate; ///< |f'(T) - f'(0)|
  int fits_evaluated;             ///< least-squares solves made (the m search makes many)
};

/// Fits y(t) over one period T [s]. t and y: same length N, finite; N >= columns.
/// Throws InputError for bad input, and for a rank-deficient Z (naming rank and cond)
/// rather than returning an arbitrary least-squares solution. `progress` is called after
/// every least-squares solve with the solves made and those the m search will make.
BasisFit fit_basis(const Eigen::Ref<const Eigen::ArrayXd>& t,
                   const Eigen::Ref<const Eigen::ArrayXd>& y, double period,
                   const BasisOptions& options = {}, const Progress& progress = {});

}  // namespace dipte
