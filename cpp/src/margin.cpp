#include "dipte/margin.hpp"

#include <algorithm>
#include <cmath>

#include "dipte/errors.hpp"

namespace dipte {

std::optional<double> StabilityMargin::distance() const {
  std::optional<double> d;
  for (const auto& x : {below, above}) {
    if (x) d = d ? std::min(*d, std::abs(*x - value)) : std::abs(*x - value);
  }
  return d;
}

namespace {

[[noreturn]] void bad_parameter(const std::string& parameter) {
  throw InputError("margin parameter must be cma, damping_sum or inertia, got '" + parameter + "'");
}

// The model's value of the parameter (validates the name).
double parameter_value(const PitchModel& model, const std::string& parameter) {
  if (parameter == "cma") return model.coefficients().cma;
  if (parameter == "damping_sum") return model.coefficients().damping_sum();
  if (parameter == "inertia") return model.vehicle().inertia;
  bad_parameter(parameter);
}

}  // namespace

PitchModel with_parameter(const PitchModel& model, const std::string& parameter, double value) {
  Vehicle v = model.vehicle();
  AeroCoefficients c = model.coefficients();
  if (parameter == "cma") {
    c.cma = value;
  } else if (parameter == "damping_sum") {
    c.cmq = value - c.cmadot;
  } else if (parameter == "inertia") {
    v.inertia = value;
  } else {
    bad_parameter(parameter);
  }
  return PitchModel(model.source_ptr(), v, c, Forcing::none, false);
}

StabilityMargin stability_margin(const PitchModel& model, const std::string& parameter, double span,
                                 int steps, const FastOptions& fast, double xtol) {
  const double value = parameter_value(model, parameter);
  require_positive(span, "margin span");
  require_positive(xtol, "margin xtol");
  if (steps < 1) throw InputError("margin steps must be >= 1, got " + std::to_string(steps));
  StabilityMargin m;
  m.parameter = parameter;
  m.span = span;
  m.value = value;
  auto abs_phi = [&](double x) { return std::abs(floquet_fast(ModelSystem(with_parameter(model, parameter, x)), fast).phi); };
  const double g0 = abs_phi(m.value) - 1;
  const double tolerance = xtol * std::max(1.0, std::abs(m.value));
  for (const double direction : {-1.0, 1.0}) {
    double prev_x = m.value, prev_g = g0;
    for (int i = 1; i <= steps; ++i) {
      const double x = m.value + direction * span * i / steps;
      if (parameter == "inertia" && x <= 0) break;
      const double g = abs_phi(x) - 1;
      if ((g > 0) != (prev_g > 0)) {
        double lo = prev_x, hi = x, glo = prev_g;
        while (std::abs(hi - lo) > tolerance) {
          const double mid = 0.5 * (lo + hi), gm = abs_phi(mid) - 1;
          if ((gm > 0) == (glo > 0)) {
            lo = mid, glo = gm;
          } else {
            hi = mid;
          }
        }
        const double root = 0.5 * (lo + hi);
        (direction < 0 ? m.below : m.above) = root;
        (direction < 0 ? m.phi_at_below : m.phi_at_above) = abs_phi(root);
        break;
      }
      prev_x = x, prev_g = g;
    }
  }
  return m;
}

}  // namespace dipte
