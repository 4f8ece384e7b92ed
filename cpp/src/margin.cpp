#include "dipte/margin.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "detail/fast_grid.hpp"
#include "dipte/errors.hpp"
#include "dipte/parameters.hpp"

namespace dipte {

std::optional<double> StabilityMargin::distance() const {
  std::optional<double> d;
  for (const auto& x : {below, above}) {
    if (x) d = d ? std::min(*d, std::abs(*x - value)) : std::abs(*x - value);
  }
  return d;
}

PitchModel with_parameter(const PitchModel& model, const std::string& parameter, double value) {
  const Parameter& p = model_parameter(parameter);
  if (p.retabulates) {
    throw InputError("with_parameter: " + parameter + " changes the orbit; build the model from a ModelSpec instead");
  }
  p.check(value, "with_parameter");
  ModelParameters m;
  m.vehicle = model.vehicle();
  m.coefficients = model.coefficients();
  m.options = model.options();
  p.set(m, value);
  m.options.forcing = Forcing::none;
  m.options.rate_coupling = false;
  return PitchModel(model.source_ptr(), m.vehicle, m.coefficients, m.options);
}

StabilityMargin stability_margin(const SystemFamily& family, const std::string& parameter, double span, int steps,
                                 const FastOptions& fast, double xtol) {
  const int i = family.index(parameter);
  require_positive(span, "margin span");
  require_positive(xtol, "margin xtol");
  if (steps < 1) throw InputError("margin steps must be >= 1, got " + std::to_string(steps));
  const std::vector<double> base = family.base_values();
  StabilityMargin m;
  m.parameter = parameter;
  m.span = span;
  m.value = base[i];
  auto values = [&](double x) {
    std::vector<double> v = base;
    v[i] = x;
    return v;
  };
  auto valid = [&](double x) {
    try {
      family.check(i, x, "margin");
      (void)family.weights(values(x));
      if (family.retabulates(i)) (void)family.basis(values(x));  // e.g. inside the profile's table
      return true;
    } catch (const InputError&) {
      return false;
    }
  };
  // The scan: from the design value outwards on each side, as far as the values stay valid.
  std::vector<double> scan[2];
  for (int side = 0; side < 2; ++side) {
    const double direction = side == 0 ? -1.0 : 1.0;
    for (int k = 1; k <= steps; ++k) {
      const double x = m.value + direction * span * k / steps;
      if (!valid(x)) break;
      scan[side].push_back(x);
    }
  }
  // |phi(x)| - 1. A parameter that keeps the basis shares one table for every evaluation:
  // the grid is designed for the largest weights over the scanned interval.
  std::function<double(double)> g;
  std::optional<detail::FastGrid> grid;
  if (!family.retabulates(i)) {
    Weights::Row bound{};
    auto widen = [&](double x) {
      const Weights w = family.weights(values(x));
      for (int j = 0; j < kMaxBasis; ++j) bound[j] = std::max(bound[j], std::abs(w.hill[j]));
    };
    widen(m.value);
    for (const auto& side : scan) for (double x : side) widen(x);
    grid = detail::fast_grid(*family.basis(base), bound, fast);
    g = [&](double x) {
      const Weights w = family.weights(values(x));
      const Weights* p[1] = {&w};
      detail::FastCell cell;
      detail::fast_cells(*grid, p, 1, &cell);
      return std::abs(cell.phi) - 1;
    };
  } else {
    g = [&](double x) { return std::abs(floquet_fast(family.system(values(x)), fast).phi) - 1; };
  }
  const double g0 = g(m.value);
  // Relative to the design value (absolute at 0): a small J or sigma needs a fine root,
  // since |phi| can change by 10^4 per unit of them near a boundary.
  const double tolerance = xtol * (m.value != 0 ? std::abs(m.value) : 1.0);
  for (int side = 0; side < 2; ++side) {
    double prev_x = m.value, prev_g = g0;
    for (double x : scan[side]) {
      const double gx = g(x);
      if ((gx > 0) != (prev_g > 0)) {
        double lo = prev_x, hi = x, glo = prev_g;
        while (std::abs(hi - lo) > tolerance) {
          const double mid = 0.5 * (lo + hi), gm = g(mid);
          if ((gm > 0) == (glo > 0)) {
            lo = mid, glo = gm;
          } else {
            hi = mid;
          }
        }
        const double root = 0.5 * (lo + hi);
        (side == 0 ? m.below : m.above) = root;
        (side == 0 ? m.phi_at_below : m.phi_at_above) = g(root) + 1;
        break;
      }
      prev_x = x, prev_g = gx;
    }
  }
  return m;
}

StabilityMargin stability_margin(const PitchModel& model, const std::string& parameter, double span, int steps,
                                 const FastOptions& fast, double xtol) {
  return stability_margin(DipteFamily(model), parameter, span, steps, fast, xtol);
}

}  // namespace dipte
