#include "dipte/periodic_system.hpp"

#include <algorithm>
#include <cmath>

#include "dipte/errors.hpp"

namespace dipte {

double PeriodicSystem::hill(double t) const {
  double d, d1, k;
  at(t, d, d1, k);
  return hill_coefficient(d * d, d1, k);
}

std::vector<double> checked_breakpoints(std::vector<double> times, double period, const std::string& what) {
  for (double& t : times) {
    if (!(std::isfinite(t) && t >= 0 && t <= period)) {
      throw InputError(what + ": breakpoint " + format_value(t) + " is not in [0, T] with T = " + format_value(period));
    }
    if (t == period) t = 0;  // the same node: the period's start and end
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

Weights::Row hill_weights(const Weights& w, const BasisFunctions& basis) {
  Weights::Row squared{};  // d^2's weights
  int damped = -1;
  for (int j = 0; j < kMaxBasis; ++j) {
    if (w.damping[j] == 0) continue;
    const int m = j < basis.size() ? basis.square_index(j) : -1;
    if (damped >= 0 || m < 0 || m >= basis.size()) {
      throw InputError("affine system: d weights basis function " + std::to_string(j) + " of '" + basis.name() + "'" +
                       (damped >= 0 ? " besides function " + std::to_string(damped)
                                    : std::string(", whose square is not one of its functions")) +
                       " (Hill's b needs d^2 as one basis function)");
    }
    damped = j;
    squared[m] = w.damping[j] * w.damping[j];
  }
  Weights::Row b{};
  for (int j = 0; j < kMaxBasis; ++j) b[j] = hill_coefficient(squared[j], w.damping_rate[j], w.stiffness[j]);
  return b;
}

double weighted_sum(const Weights::Row& row, const double* f, int n) {
  double s = 0;
  for (int j = 0; j < n; ++j) s += row[j] * f[j];
  return s;
}

AffineSystem::AffineSystem(std::shared_ptr<const BasisFunctions> basis, Weights weights)
    : basis_(std::move(basis)), weights_(weights) {
  if (!basis_) throw InputError("affine system: no basis functions");
  const int n = basis_->size(), nb = basis_->hill_size(), nf = basis_->floquet_size();
  if (n < 1 || n > kMaxBasis || nb < 1 || nb > 4 || nf < nb || nf > 8 || nf > n) {
    throw InputError("affine system: basis '" + basis_->name() + "' has " + std::to_string(n) + " functions, the first " +
                     std::to_string(nb) + " for b and the first " + std::to_string(nf) +
                     " for b and d (expected 1 to 4 for b, that many up to 8 for b and d, and at most " +
                     std::to_string(kMaxBasis) + " in all)");
  }
  hill_ = dipte::hill_weights(weights_, *basis_);
  const struct {
    const Weights::Row* row;
    const char* what;
    int used;
  } rows[] = {{&weights_.damping, "d", nf}, {&weights_.damping_rate, "d'", nf}, {&weights_.stiffness, "k", n},
              {&weights_.forcing, "forcing", n}, {&hill_, "b", nb}};
  for (const auto& r : rows) {
    for (int j = 0; j < kMaxBasis; ++j) {
      const double w = (*r.row)[j];
      if (!std::isfinite(w)) {
        throw InputError(std::string("affine system: weight ") + std::to_string(j) + " of " + r.what + " is " +
                         format_value(w) + " (expected finite)");
      }
      if (j >= r.used && w != 0) {
        throw InputError(std::string("affine system: ") + r.what + " weights basis function " + std::to_string(j) +
                         " of '" + basis_->name() + "', which only functions below " + std::to_string(r.used) +
                         " may carry");
      }
    }
  }
}

void AffineSystem::at(double t, double& d, double& d_rate, double& k) const {
  double f[kMaxBasis];
  basis_->evaluate(t, f);
  const int n = basis_->size();
  d = weighted_sum(weights_.damping, f, n);
  d_rate = weighted_sum(weights_.damping_rate, f, n);
  k = weighted_sum(weights_.stiffness, f, n);
}

double AffineSystem::hill(double t) const {
  double f[kMaxBasis];
  basis_->evaluate(t, f);
  return weighted_sum(hill_, f, basis_->hill_size());
}

double AffineSystem::forcing(double t) const {
  double f[kMaxBasis];
  basis_->evaluate(t, f);
  return weighted_sum(weights_.forcing, f, basis_->size());
}

}  // namespace dipte
