#include "dipte/basis_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "dipte/elliptic.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "detail/evaluate_all.hpp"
#include "dipte/orbit.hpp"  // pi

namespace dipte {

DIPTE_CHOICE_TABLE(BasisFamily, basis_family_choices, "basis_family", "basis family",
                   {BasisFamily::sn, "sn", "sn(zeta_j | m): odd about t = 0 (the paper's choice)"},
                   {BasisFamily::cn, "cn", "cn(zeta_j | m)"},
                   {BasisFamily::dn, "dn", "dn(zeta_j | m) (period 2 K)"},
                   {BasisFamily::sncn, "sncn", "sn and cn for each harmonic (2 H columns)"},
                   {BasisFamily::fourier, "fourier", "sin and cos (2 H columns): the m = 0 limit of sncn"})

BasisFamily parse_basis_family(const std::string& name) { return basis_family_choices().parse(name); }

std::string to_string(BasisFamily family) { return basis_family_choices().name(family); }

DIPTE_CHOICE_TABLE(ArgumentScaling, argument_scaling_choices, "argument_scaling", "argument scaling",
                   {ArgumentScaling::periodic, "periodic", "zeta_j = j P(m) t / T: period T / j exactly"},
                   {ArgumentScaling::paper, "paper", "zeta_j = j (2 pi / T) t, T-periodic only at m = 0 (the paper's)"})

ArgumentScaling parse_argument_scaling(const std::string& name) { return argument_scaling_choices().parse(name); }

std::string to_string(ArgumentScaling scaling) { return argument_scaling_choices().name(scaling); }

namespace {

void validate_series(int harmonics, double m, double period) {
  if (harmonics < 1) {
    throw InputError("number of harmonics H must be >= 1, got " + std::to_string(harmonics));
  }
  if (!(m >= 0 && m < 1)) {
    throw InputError("elliptic parameter m = k^2 must be in [0, 1), got " + format_value(m));
  }
  require_positive(period, "period T [s]");
}

bool two_per_harmonic(BasisFamily f) {
  return f == BasisFamily::sncn || f == BasisFamily::fourier;
}

}  // namespace

BasisSeries::BasisSeries(BasisFamily family, ArgumentScaling scaling, FitTarget target,
                         int harmonics, double m, double period, Eigen::VectorXd coefficients)
    : family_(family), scaling_(scaling), target_(target), harmonics_(harmonics), m_(m),
      period_(period), K_(0), coefficients_(std::move(coefficients)) {
  validate_series(harmonics, m, period);
  K_ = ellipk(m);
  if (coefficients_.size() != columns()) {
    throw InputError("a " + to_string(family) + " series with H = " + std::to_string(harmonics) +
                     " has " + std::to_string(columns()) + " coefficients, got " +
                     std::to_string(coefficients_.size()));
  }
}

int BasisSeries::columns() const {
  return 1 + (two_per_harmonic(family_) ? 2 : 1) * harmonics_;
}

void BasisSeries::basis_row(double t, double* row, double* d1, double* d2) const {
  row[0] = 1;
  if (d1) d1[0] = 0;
  if (d2) d2[0] = 0;
  const double turns = t / period_;
  int c = 1;
  for (int j = 1; j <= harmonics_; ++j) {
    // Argument zeta_j(t) as a Jacobi evaluation, and its rate s = dzeta_j / dt.
    Jacobi J;
    double s;
    const double phase = j * turns;
    if (family_ == BasisFamily::fourier) {
      const double angle = 2 * pi * (phase - std::round(phase));
      J = {std::sin(angle), std::cos(angle), 1.0};
      s = 2 * pi * j / period_;
    } else if (scaling_ == ArgumentScaling::periodic) {
      if (family_ == BasisFamily::dn) {
        // P = 2 K: zeta = 2 K frac(phase) = 4 K (frac(phase) / 2).
        J = jacobi_phase(0.5 * (phase - std::floor(phase)), m_, K_);
        s = 2 * K_ * j / period_;
      } else {
        J = jacobi_phase(phase, m_, K_);
        s = 4 * K_ * j / period_;
      }
    } else {
      s = 2 * pi * j / period_;
      J = jacobi(s * t, m_);
    }
    const double sn = J.sn, cn = J.cn, dn = J.dn, s2 = s * s;
    auto put = [&](double f, double f1, double f2) {
      row[c] = f;
      if (d1) d1[c] = s * f1;
      if (d2) d2[c] = s2 * f2;
      ++c;
    };
    switch (family_) {
      case BasisFamily::sn: put(sn, cn * dn, sn * (2 * m_ * sn * sn - 1 - m_)); break;
      case BasisFamily::cn: put(cn, -sn * dn, cn * (2 * m_ * sn * sn - 1)); break;
      case BasisFamily::dn: put(dn, -m_ * sn * cn, m_ * dn * (2 * sn * sn - 1)); break;
      case BasisFamily::sncn:
        put(sn, cn * dn, sn * (2 * m_ * sn * sn - 1 - m_));
        put(cn, -sn * dn, cn * (2 * m_ * sn * sn - 1));
        break;
      case BasisFamily::fourier:
        put(sn, cn, -sn);
        put(cn, -sn, -cn);
        break;
    }
  }
}

void BasisSeries::evaluate(double t, double& f, double& df, double& d2f) const {
  require_finite(t, "time t [s]");
  const int n = columns();
  // Small stack buffers: H is at most a few hundred in practice; fall back to the heap.
  constexpr int stack_cols = 256;
  double row_s[stack_cols], d1_s[stack_cols], d2_s[stack_cols];
  Eigen::VectorXd heap;
  double *row = row_s, *d1 = d1_s, *d2 = d2_s;
  if (n > stack_cols) {
    heap.resize(3 * n);
    row = heap.data(), d1 = row + n, d2 = d1 + n;
  }
  basis_row(t, row, d1, d2);
  double g = 0, g1 = 0, g2 = 0;
  for (int c = 0; c < n; ++c) {
    g += coefficients_[c] * row[c];
    g1 += coefficients_[c] * d1[c];
    g2 += coefficients_[c] * d2[c];
  }
  from_target(target_, g, g1, g2, f, df, d2f);
}

double BasisSeries::value(double t) const {
  double f, f1, f2;
  evaluate(t, f, f1, f2);
  return f;
}


Eigen::ArrayXd BasisSeries::values(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  return detail::evaluate_all<0>(*this, t);
}
Eigen::ArrayXd BasisSeries::derivatives(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  return detail::evaluate_all<1>(*this, t);
}
Eigen::ArrayXd BasisSeries::second_derivatives(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  return detail::evaluate_all<2>(*this, t);
}

namespace {

// One least-squares solve at a fixed m.
struct Solve {
  Eigen::VectorXd coefficients;
  Eigen::MatrixXd R;  // the triangular factor, for cond(Z)
  int rank;
  double target_sum_squares;
  ResidualStats samples;
};

// Integer lattice indices k_i with t_i = k_i T / N, if the sample times are such a
// lattice (as sample_orbit's are); empty otherwise. On a lattice every periodic basis
// function of harmonic j takes its value at phase ((j k_i) mod N) / N, so one table of
// N Jacobi evaluations per m serves every harmonic.
std::vector<long> lattice_indices(const Eigen::ArrayXd& t, double period) {
  const double n = static_cast<double>(t.size());
  std::vector<long> k(t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const double x = t[i] * n / period;
    const double r = std::round(x);
    if (std::abs(x - r) > 1e-9 * std::max(1.0, std::abs(x))) return {};
    k[i] = static_cast<long>(r);
  }
  return k;
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMatrix design_matrix(const BasisSeries& shape, const Eigen::ArrayXd& t,
                        const std::vector<long>& lattice) {
  const Eigen::Index n = t.size();
  RowMatrix Z(n, shape.columns());
  const bool use_lattice = !lattice.empty() && shape.scaling() == ArgumentScaling::periodic &&
                           shape.family() != BasisFamily::fourier;
  if (!use_lattice) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (i % 4096 == 0) check_interrupt("fit");
      shape.basis_row(t[i], Z.row(i).data());
    }
    return Z;
  }
  const double m = shape.m(), K = shape.quarter_period();
  const bool dn = shape.family() == BasisFamily::dn;
  std::vector<Jacobi> table(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k % 4096 == 0) check_interrupt("fit");
    const double phase = static_cast<double>(k) / static_cast<double>(n);
    table[k] = jacobi_phase(dn ? 0.5 * phase : phase, m, K);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (i % 4096 == 0) check_interrupt("fit");
    const long ki = ((lattice[i] % n) + n) % n;
    Z(i, 0) = 1;
    Eigen::Index c = 1;
    for (int j = 1; j <= shape.harmonics(); ++j) {
      const Jacobi& J = table[(j * ki) % n];
      switch (shape.family()) {
        case BasisFamily::sn: Z(i, c++) = J.sn; break;
        case BasisFamily::cn: Z(i, c++) = J.cn; break;
        case BasisFamily::dn: Z(i, c++) = J.dn; break;
        default: Z(i, c++) = J.sn; Z(i, c++) = J.cn; break;  // sncn
      }
    }
  }
  return Z;
}

Solve solve_at(const Eigen::ArrayXd& t, const Eigen::ArrayXd& y, const Eigen::ArrayXd& g,
               const std::vector<long>& lattice, double period, const BasisOptions& o, double m) {
  const BasisSeries shape(o.family, o.scaling, o.target, o.harmonics, m, period,
                          Eigen::VectorXd::Zero(1 + (two_per_harmonic(o.family) ? 2 : 1) * o.harmonics));
  const int n = shape.columns();
  const RowMatrix Z = design_matrix(shape, t, lattice);
  // Householder QR by blocks of rows: each block's QR folds the block into the factor R
  // and Q^T g carried so far. The cache holds a block (about 4x faster than one QR of the
  // whole tall Z at 1e6 samples) and an interruption is seen between blocks. A final
  // column-pivoted QR of R gives the rank and the solution that one of Z would: R has Z's
  // singular values.
  constexpr Eigen::Index kRowsPerBlock = 2048;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd qtg = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd stack(n + kRowsPerBlock, n);
  Eigen::VectorXd rhs(n + kRowsPerBlock);
  for (Eigen::Index first = 0; first < Z.rows(); first += kRowsPerBlock) {
    check_interrupt("fit");
    const Eigen::Index rows = std::min(kRowsPerBlock, Z.rows() - first);
    stack.topRows(n) = R;
    stack.middleRows(n, rows) = Z.middleRows(first, rows);
    rhs.head(n) = qtg;
    rhs.segment(n, rows) = g.matrix().segment(first, rows);
    const Eigen::HouseholderQR<Eigen::MatrixXd> block(stack.topRows(n + rows));
    const Eigen::VectorXd rotated = block.householderQ().adjoint() * rhs.head(n + rows);
    R = block.matrixQR().topRows(n).triangularView<Eigen::Upper>();
    qtg = rotated.head(n);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(R);
  Solve s;
  s.rank = static_cast<int>(qr.rank());
  s.coefficients = qr.solve(qtg);
  const Eigen::ArrayXd fitted_g = (Z * s.coefficients).array();
  s.target_sum_squares = (g - fitted_g).square().sum();
  const Eigen::ArrayXd fitted = o.target == FitTarget::log ? Eigen::ArrayXd(fitted_g.exp()) : fitted_g;
  s.samples = residual_stats(y, fitted);
  s.R = std::move(R);
  return s;
}

}  // namespace

BasisFit fit_basis(const Eigen::Ref<const Eigen::ArrayXd>& t_in,
                   const Eigen::Ref<const Eigen::ArrayXd>& y_in, double period,
                   const BasisOptions& o, const Progress& progress) {
  validate_series(o.harmonics, o.search_m ? 0.0 : o.m, period);
  if (o.search_m && !(o.m_max > 0 && o.m_max < 1)) {
    throw InputError("m_max, the upper end of the m search, must be in (0, 1), got " +
                     format_value(o.m_max));
  }
  const Eigen::ArrayXd t = t_in, y = y_in;
  if (t.size() != y.size()) {
    throw InputError("fit: " + std::to_string(t.size()) + " times but " +
                     std::to_string(y.size()) + " samples");
  }
  const int columns = 1 + (two_per_harmonic(o.family) ? 2 : 1) * o.harmonics;
  if (t.size() < columns) {
    throw InputError("fit: " + std::to_string(columns) + " unknowns (" + to_string(o.family) +
                     ", H = " + std::to_string(o.harmonics) + ") but only " +
                     std::to_string(t.size()) + " samples");
  }
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) {
      throw InputError("fit: time " + std::to_string(i) + " is not finite (" + format_value(t[i]) + ")");
    }
  }
  const Eigen::ArrayXd g = to_target(o.target, y, "fit data");

  const std::vector<long> lattice = lattice_indices(t, period);
  // The m search: a coarse scan of kGrid + 1 points, then golden-section steps from a
  // bracket of two grid intervals (one at an end of [0, m_max]) down to kMTolerance.
  constexpr int kGrid = 16;
  constexpr double kMTolerance = 1e-6;
  const double golden = 0.5 * (std::sqrt(5.0) - 1);
  const bool search = o.search_m && o.family != BasisFamily::fourier;
  const int expected =
      search ? kGrid + 1 + 2 + static_cast<int>(std::ceil(std::log(kMTolerance / (2 * o.m_max / kGrid)) / std::log(golden))) + 1
             : 1;
  int fits = 0;
  auto objective = [&](double m, std::optional<Solve>* keep) {
    Solve s = solve_at(t, y, g, lattice, period, o, m);
    ++fits;
    if (progress && !progress(static_cast<std::size_t>(fits), static_cast<std::size_t>(std::max(fits, expected)))) {
      throw Cancelled("fit cancelled after " + std::to_string(fits) + " least-squares solves");
    }
    const double value = s.rank < columns ? std::numeric_limits<double>::infinity()
                                          : s.samples.sum_squares;
    if (keep) *keep = std::move(s);
    return value;
  };

  // A Fourier basis does not depend on m: no search, m reported as 0.
  double m = o.family == BasisFamily::fourier ? 0.0 : o.m;
  if (search) {
    // Coarse scan (S_r(m) need not be unimodal), then golden-section refinement
    // on the bracket around the best grid point, to |dm| < 1e-6 (S_r is flat there).
    constexpr int grid = kGrid;
    int best = 0;
    double best_value = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= grid; ++i) {
      const double v = objective(o.m_max * i / grid, nullptr);
      if (v < best_value) best_value = v, best = i;
    }
    if (!std::isfinite(best_value)) {
      throw InputError("fit: the design matrix is rank-deficient for every m in [0, " +
                       format_value(o.m_max) + "] (" + to_string(o.family) + ", H = " +
                       std::to_string(o.harmonics) + ")");
    }
    double lo = o.m_max * std::max(best - 1, 0) / grid, hi = o.m_max * std::min(best + 1, grid) / grid;
    const double ratio = golden;
    double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
    double f1 = objective(x1, nullptr), f2 = objective(x2, nullptr);
    while (hi - lo > kMTolerance) {
      if (f1 <= f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - ratio * (hi - lo);
        f1 = objective(x1, nullptr);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + ratio * (hi - lo);
        f2 = objective(x2, nullptr);
      }
    }
    m = f1 <= f2 ? x1 : x2;
    if (std::min(f1, f2) > best_value) m = o.m_max * best / grid;
  }

  std::optional<Solve> s;
  objective(m, &s);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(s->R);
  const auto& sv = svd.singularValues();
  const double cond = sv[sv.size() - 1] > 0 ? sv[0] / sv[sv.size() - 1]
                                            : std::numeric_limits<double>::infinity();
  if (s->rank < columns) {
    throw InputError("fit: the design matrix Z is rank-deficient: rank " + std::to_string(s->rank) +
                     " of " + std::to_string(columns) + " columns, cond(Z) = " + format_value(cond) +
                     " (" + to_string(o.family) + ", H = " + std::to_string(o.harmonics) +
                     ", m = " + format_value(m) + "); use fewer harmonics or another family or m");
  }
  BasisSeries series(o.family, o.scaling, o.target, o.harmonics, m, period, s->coefficients);
  double f0, d0, dd0, fT, dT, ddT;
  series.evaluate(0, f0, d0, dd0);
  series.evaluate(period, fT, dT, ddT);
  return BasisFit{std::move(series), s->samples, s->target_sum_squares, s->rank, cond,
                  std::abs(fT - f0), std::abs(dT - d0), fits};
}

}  // namespace dipte
