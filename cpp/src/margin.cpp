#include "dipte/margin.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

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
  const std::vector<double> unset = family.unset();
  auto values = [&](double x) {
    std::vector<double> v = unset;
    v[i] = x;
    return v;
  };
  // Valid values: in range and giving a valid model (an orbit parameter's basis, e.g. an
  // apogee above the perigee and inside the profile, is checked where it is built).
  auto valid = [&](double x) {
    try {
      family.check(i, x, "margin");
      (void)family.weights(values(x));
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
  // g(x) = |phi(x)| - 1 for several x at once. A parameter that keeps the basis shares one
  // table for every evaluation, kLanes values per propagation; the grid is designed for the
  // largest weights over the scanned interval. An orbit parameter re-tabulates each time.
  std::function<std::vector<double>(const std::vector<double>&)> g;
  std::optional<detail::FastGrid> grid;
  if (!family.retabulates(i)) {
    Weights::Row bound{};
    auto widen = [&](double x) {
      const Weights w = family.weights(values(x));
      for (int j = 0; j < kMaxBasis; ++j) bound[j] = std::max(bound[j], std::abs(w.hill[j]));
    };
    widen(m.value);
    for (const auto& side : scan) for (double x : side) widen(x);
    grid = detail::fast_grid(*family.basis(unset), bound, fast);
    g = [&](const std::vector<double>& xs) {
      std::vector<double> out(xs.size());
      for (std::size_t first = 0; first < xs.size(); first += detail::kLanes) {
        const int n = static_cast<int>(std::min<std::size_t>(detail::kLanes, xs.size() - first));
        Weights w[detail::kLanes];
        const Weights* p[detail::kLanes];
        for (int k = 0; k < n; ++k) w[k] = family.weights(values(xs[first + k])), p[k] = &w[k];
        detail::FastCell cells[detail::kLanes];
        detail::fast_cells(*grid, p, n, cells);
        for (int k = 0; k < n; ++k) out[first + k] = std::abs(cells[k].phi) - 1;
      }
      return out;
    };
  } else {
    // NaN marks a value whose orbit cannot be built (the scan ends there).
    g = [&](const std::vector<double>& xs) {
      std::vector<double> out;
      for (double x : xs) {
        std::shared_ptr<const BasisFunctions> basis;
        try {
          basis = family.basis(values(x));
        } catch (const InputError&) {
          out.push_back(std::numeric_limits<double>::quiet_NaN());
          continue;
        }
        out.push_back(std::abs(floquet_fast(AffineSystem(basis, family.weights(values(x))), fast).phi) - 1);
      }
      return out;
    };
  }
  const double g0 = g({m.value})[0];
  // Relative to the design value (absolute at 0): a small J or sigma needs a fine root,
  // since |phi| can change by 10^4 per unit of them near a boundary.
  const double tolerance = xtol * (m.value != 0 ? std::abs(m.value) : 1.0);
  for (int side = 0; side < 2; ++side) {
    // The scan in chunks of kLanes values, outwards, up to the first sign change.
    double near = m.value, g_near = g0, g_far = 0;
    std::optional<double> far;
    for (std::size_t first = 0; first < scan[side].size() && !far; first += detail::kLanes) {
      const std::vector<double> xs(scan[side].begin() + first,
                                   scan[side].begin() + std::min(scan[side].size(), first + detail::kLanes));
      const std::vector<double> gs = g(xs);
      bool end = false;
      for (std::size_t k = 0; k < xs.size() && !end; ++k) {
        if (std::isnan(gs[k])) {
          end = true;  // beyond what the orbit allows
          break;
        }
        if ((gs[k] > 0) != (g_near > 0)) {
          far = xs[k], g_far = gs[k];
          break;
        }
        near = xs[k], g_near = gs[k];
      }
      if (end) break;
    }
    if (!far) continue;
    // Shrink [near, far] by kLanes + 1 per round: kLanes interior values in one propagation,
    // keeping the first sign change from the design value's side.
    double a = near, b = *far, ga = g_near, gb = g_far;
    while (std::abs(b - a) > tolerance) {
      std::vector<double> xs(detail::kLanes);
      for (int k = 0; k < detail::kLanes; ++k) xs[k] = a + (b - a) * (k + 1) / (detail::kLanes + 1);
      const std::vector<double> gs = g(xs);
      double next_a = a, next_ga = ga, next_b = b, next_gb = gb;
      for (int k = 0; k < detail::kLanes; ++k) {
        if ((gs[k] > 0) != (next_ga > 0)) {
          next_b = xs[k], next_gb = gs[k];
          break;
        }
        next_a = xs[k], next_ga = gs[k];
      }
      if (next_a == a && next_b == b) break;  // no progress left in double precision
      a = next_a, ga = next_ga, b = next_b, gb = next_gb;
    }
    // The zero of the secant through the bracket's ends: |phi| - 1 is smooth there, so this
    // is second-order close to the boundary (|phi| = 1 to ~1e-12) while staying inside it.
    const double t = ga / (ga - gb);
    const double root = std::isfinite(t) && t >= 0 && t <= 1 ? a + (b - a) * t : 0.5 * (a + b);
    (side == 0 ? m.below : m.above) = root;
    (side == 0 ? m.phi_at_below : m.phi_at_above) = g({root})[0] + 1;
  }
  return m;
}

StabilityMargin stability_margin(const PitchModel& model, const std::string& parameter, double span, int steps,
                                 const FastOptions& fast, double xtol) {
  return stability_margin(DipteFamily(model), parameter, span, steps, fast, xtol);
}

}  // namespace dipte
