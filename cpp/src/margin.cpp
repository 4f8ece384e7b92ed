#include "dipte/margin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "detail/fast_grid.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/parameters.hpp"
#include "dipte/rotation.hpp"

namespace dipte {

std::optional<double> StabilityMargin::distance() const {
  std::optional<double> d;
  for (const auto& x : {below, above}) {
    if (x) d = d ? std::min(*d, std::abs(*x - value)) : std::abs(*x - value);
  }
  return d;
}

std::optional<double> StableBands::nearest_stable(double x) const {
  std::optional<double> best;
  for (const StableBand& b : bands) {
    const double p = std::clamp(x, b.lower, b.upper);
    if (!best || std::abs(p - x) < std::abs(*best - x)) best = p;
  }
  return best;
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

namespace {

// rho's band at one value of the parameter; `valid` false where the value cannot be
// evaluated (an orbit the profile cannot hold) or rho is NaN (an overflowed propagator).
struct Sample {
  double x = 0, phi = 0, rho = 0;
  double noise = 0;  // the fast path's error estimate of phi
  long long band = 0;
  bool valid = false;
  // | |phi| - 1 | within ten times phi's error estimate: the band is not decided here (at a
  // coexistence point, where an instability interval shrinks to a point, rounding flips it).
  bool undecided() const { return !(std::abs(std::abs(phi) - 1) > 10 * noise); }
};

// Evaluations of one parameter of a family over [lo, hi]. A parameter that keeps the basis
// shares one step grid and table over the whole range (designed for the largest weights on
// it), kLanes values per propagation; an orbit parameter re-tabulates at every value.
class Search {
 public:
  Search(const SystemFamily& family, int i, double lo, double hi, const MarginOptions& options)
      : family_(family), i_(i), options_(options), unset_(family.unset()) {
    if (family.retabulates(i)) return;
    Weights::Row bound{};
    auto widen = [&](double x) {
      const Weights w = weights(x);
      for (int j = 0; j < kMaxBasis; ++j) bound[j] = std::max(bound[j], std::abs(w.hill[j]));
    };
    // Weights that are not affine in the parameter (w, J) peak anywhere: sampled densely.
    constexpr int kBoundSamples = 128;
    for (int k = 0; k <= kBoundSamples; ++k) widen(lo + (hi - lo) * k / kBoundSamples);
    widen(family.base_values()[i]);
    grid_ = std::make_unique<detail::FastGrid>(detail::fast_grid(*family.basis(unset_), bound, options.fast));
    monotone_ = decide_monotone(lo, hi);
  }

  // Whether rho is monotone in the parameter on [lo, hi], and which way (+1, -1).
  bool monotone() const { return monotone_ != 0; }
  std::size_t evaluations() const { return evaluations_; }

  std::vector<Sample> at(const std::vector<double>& xs) {
    check_interrupt("stability regions");
    std::vector<Sample> out(xs.size());
    evaluations_ += xs.size();
    if (grid_) {
      for (std::size_t first = 0; first < xs.size(); first += detail::kLanes) {
        const int n = static_cast<int>(std::min<std::size_t>(detail::kLanes, xs.size() - first));
        Weights w[detail::kLanes];
        const Weights* p[detail::kLanes];
        for (int k = 0; k < n; ++k) w[k] = weights(xs[first + k]), p[k] = &w[k];
        detail::FastCell cells[detail::kLanes];
        detail::fast_cells(*grid_, p, n, cells);
        for (int k = 0; k < n; ++k) {
          out[first + k] = sample(xs[first + k], cells[k].phi, cells[k].rotation_number, cells[k].estimate);
        }
      }
      return out;
    }
    for (std::size_t k = 0; k < xs.size(); ++k) {
      std::shared_ptr<const BasisFunctions> basis;
      try {
        basis = family_.basis(values(xs[k]));
      } catch (const InputError&) {
        out[k].x = xs[k];
        continue;  // invalid: the search ends before it
      }
      const FloquetResult f = floquet_fast(AffineSystem(basis, weights(xs[k])), options_.fast);
      out[k] = sample(xs[k], f.phi, f.rotation_number, f.error_estimate);
    }
    return out;
  }

  Sample at(double x) { return at(std::vector<double>{x})[0]; }

 private:
  std::vector<double> values(double x) const {
    std::vector<double> v = unset_;
    v[i_] = x;
    return v;
  }
  Weights weights(double x) const { return family_.weights(values(x)); }

  static Sample sample(double x, double phi, double rho, double estimate) {
    Sample s;
    s.x = x, s.phi = phi, s.rho = rho;
    // Without the estimate (FastOptions::error_estimate off), a rounding-level floor.
    s.noise = std::isfinite(estimate) ? estimate : 1e-13 * std::max(1.0, std::abs(phi));
    s.valid = !std::isnan(rho);
    if (s.valid) s.band = rotation_band(rho);
    return s;
  }

  // Sturm comparison: rho does not decrease where b does not. b is affine in the parameter
  // when its weights are (checked at five values to rounding), and then db/dp = sum_j c_j f_j
  // with c the weights' slope: its sign at every Gauss node comes from the fine pass's test
  // of b >= 0, on a cell whose weights are c (and one whose weights are -c).
  int decide_monotone(double lo, double hi) const {
    const Weights w_lo = weights(lo), w_hi = weights(hi);
    for (int k = 1; k < 4; ++k) {
      const Weights w = weights(lo + (hi - lo) * k / 4);
      for (int j = 0; j < kMaxBasis; ++j) {
        const double line = w_lo.hill[j] + (w_hi.hill[j] - w_lo.hill[j]) * k / 4;
        const double scale = std::max(std::abs(w_lo.hill[j]), std::abs(w_hi.hill[j]));
        if (std::abs(w.hill[j] - line) > 1e-12 * scale) return 0;
      }
    }
    Weights slope, negative;
    for (int j = 0; j < kMaxBasis; ++j) {
      slope.hill[j] = (w_hi.hill[j] - w_lo.hill[j]) / (hi - lo);
      negative.hill[j] = -slope.hill[j];
    }
    const Weights* p[2] = {&slope, &negative};
    detail::FastCell cells[2];
    detail::fast_cells(*grid_, p, 2, cells);
    if (cells[0].hill_nonnegative) return 1;
    if (cells[1].hill_nonnegative) return -1;
    return 0;
  }

  const SystemFamily& family_;
  int i_;
  MarginOptions options_;
  std::vector<double> unset_;
  std::unique_ptr<detail::FastGrid> grid_;
  int monotone_ = 0;
  std::size_t evaluations_ = 0;
};

// A boundary bracketed: a and b in different bands, |b - a| <= tol.
struct Bracket {
  Sample a, b;
};

// The changes of band between a and b (valid, different bands), each bracketed to tol:
// kLanes values inside per round, then each sub-interval whose ends differ, from a's side;
// `first_only`: the first change from a's side alone.
void refine(Search& search, const Sample& a, const Sample& b, double tol, bool first_only,
            std::vector<Bracket>& out) {
  if (!(std::abs(b.x - a.x) > tol)) {
    out.push_back({a, b});
    return;
  }
  std::vector<double> xs(detail::kLanes);
  for (int k = 0; k < detail::kLanes; ++k) xs[k] = a.x + (b.x - a.x) * (k + 1) / (detail::kLanes + 1);
  std::vector<Sample> s = search.at(xs);
  s.insert(s.begin(), a);
  s.push_back(b);
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    if (!s[k].valid || !s[k + 1].valid) {
      throw SolverError("stability regions: rho is NaN (the propagator overflowed) at " +
                        format_value(!s[k].valid ? s[k].x : s[k + 1].x) + "; search a narrower range");
    }
    if (s[k].band == s[k + 1].band) continue;
    if (!(std::abs(s[k + 1].x - s[k].x) < std::abs(b.x - a.x))) {  // no progress left in double precision
      out.push_back({s[k], s[k + 1]});
    } else {
      refine(search, s[k], s[k + 1], tol, first_only, out);
    }
    if (first_only) return;
  }
}

// The boundary inside a bracket: the zero of the secant of |phi| - 1 through its ends where
// that changes sign (second-order close to |phi| = 1 and inside the bracket), else its middle
// (a coexistence point, where |phi| touches 1).
double boundary(const Bracket& br) {
  const double ga = std::abs(br.a.phi) - 1, gb = std::abs(br.b.phi) - 1;
  const double t = ga / (ga - gb);
  return std::isfinite(t) && t >= 0 && t <= 1 ? br.a.x + (br.b.x - br.a.x) * t : 0.5 * (br.a.x + br.b.x);
}

// rho at a boundary: the integer of the unstable side (exact there), or between two stable
// bands (a coexistence point) the integer between them.
double boundary_rotation(const Bracket& br) {
  if (br.a.band % 2 == 0) return br.a.rho;
  if (br.b.band % 2 == 0) return br.b.rho;
  return static_cast<double>((br.a.band + br.b.band) / 4);
}

// Samples from `from` towards `to` (either order) so that rho changes by at most
// max_rotation_step between neighbours, at least min_samples of them; stops after the
// first sample in another band than `from`'s when `stop_at_change`, and before the first
// invalid one. Returns the samples in order, `from` first.
std::vector<Sample> march(Search& search, const Sample& from, double to, const MarginOptions& o, double tol,
                          bool stop_at_change) {
  std::vector<Sample> out{from};
  const double longest = (to - from.x) / o.min_samples;
  double h = longest;
  while (out.back().x != to) {
    const Sample prev = out.back();
    std::vector<double> xs;
    for (int k = 1; k <= detail::kLanes; ++k) {
      const double x = prev.x + h * k;
      xs.push_back((to - x) * (to - from.x) <= 0 ? to : x);
      if (xs.back() == to) break;
    }
    const std::vector<Sample> s = search.at(xs);
    bool halved = false, calm = true;
    for (const Sample& next : s) {
      if (!next.valid) return out;
      const double change = std::abs(next.rho - out.back().rho);
      if (change > o.max_rotation_step && next.band == out.back().band && std::abs(h) > tol) {
        h /= 2, halved = true;
        break;
      }
      calm = calm && change < o.max_rotation_step / 4;
      out.push_back(next);
      if (stop_at_change && next.band != from.band) return out;
    }
    if (!halved && calm && std::abs(2 * h) <= std::abs(longest)) h *= 2;
  }
  return out;
}

// Eight ulps of x: the finest bracket worth asking for.
double resolution(double x) { return 8 * std::numeric_limits<double>::epsilon() * std::max(x, 1e-300); }

void check_options(const MarginOptions& o) {
  require_positive(o.xtol, "margin xtol");
  require_positive(o.max_rotation_step, "margin max_rotation_step");
  if (o.min_samples < 1) throw InputError("margin min_samples must be >= 1, got " + std::to_string(o.min_samples));
}

}  // namespace

StabilityMargin stability_margin(const SystemFamily& family, const std::string& parameter, double span,
                                 const MarginOptions& options) {
  const int i = family.index(parameter);
  require_positive(span, "margin span");
  check_options(options);
  StabilityMargin m;
  m.parameter = parameter;
  m.span = span;
  m.value = family.base_values()[i];
  const std::vector<double> unset = family.unset();
  auto valid = [&](double x) {
    try {
      family.check(i, x, "margin");
      std::vector<double> v = unset;
      v[i] = x;
      (void)family.weights(v);
      return true;
    } catch (const InputError&) {
      return false;
    }
  };
  // Relative to the design value (absolute at 0): a small J or sigma needs a fine root,
  // since |phi| can change by 10^4 per unit of them near a boundary. Never below a few
  // ulps of the values searched, where bisection would stop making progress.
  const double tol = std::max(options.xtol * (m.value != 0 ? std::abs(m.value) : 1.0),
                              resolution(std::max(std::abs(m.value), std::abs(m.value) + span)));
  // Each side's end: value +- span, or the last valid value before it (the valid range is an
  // interval around the design value).
  double end[2];
  for (int side = 0; side < 2; ++side) {
    double good = m.value, far = m.value + (side == 0 ? -span : span);
    if (!valid(far)) {
      while (std::abs(far - good) > tol) {
        check_interrupt("stability regions");
        const double mid = 0.5 * (good + far);
        if (mid == good || mid == far) break;  // no progress left in double precision
        (valid(mid) ? good : far) = mid;
      }
      far = good;
    }
    end[side] = far;
  }
  m.searched_below = end[0], m.searched_above = end[1];
  Search search(family, i, end[0], end[1], options);
  const Sample design = search.at(m.value);
  if (!design.valid) {
    throw SolverError("margin: rho is NaN at the design value " + parameter + " = " + format_value(m.value) +
                      " (the propagator overflowed)");
  }
  m.rotation_number = design.rho;
  m.guaranteed = search.monotone();
  m.max_rotation_step = m.guaranteed ? 0.0 : options.max_rotation_step;
  for (int side = 0; side < 2; ++side) {
    if (end[side] == m.value) continue;
    // The first sample in another band: the far end (monotone rho: if it is in the design's
    // band, so is everything between), or the stepped search's first change.
    std::optional<Sample> near, far;
    if (m.guaranteed) {
      const Sample s = search.at(end[side]);
      if (!s.valid) {
        throw SolverError("margin: rho is NaN at " + parameter + " = " + format_value(end[side]) +
                          " (the propagator overflowed); search a smaller span");
      }
      if (s.band != design.band) near = design, far = s;
    } else {
      // The search ends before a value that cannot be evaluated (an orbit the profile cannot hold).
      const std::vector<Sample> s = march(search, design, end[side], options, tol, true);
      (side == 0 ? m.searched_below : m.searched_above) = s.back().x;
      if (s.size() >= 2 && s.back().band != design.band) near = s[s.size() - 2], far = s.back();
    }
    if (!far) continue;
    std::vector<Bracket> found;
    refine(search, *near, *far, tol, true, found);
    const double root = boundary(found.front());
    (side == 0 ? m.below : m.above) = root;
    (side == 0 ? m.phi_at_below : m.phi_at_above) = std::abs(search.at(root).phi);
  }
  return m;
}

StabilityMargin stability_margin(const PitchModel& model, const std::string& parameter, double span,
                                 const MarginOptions& options) {
  return stability_margin(DipteFamily(model), parameter, span, options);
}

StableBands stable_bands(const SystemFamily& family, const std::string& parameter, double lo, double hi,
                         const MarginOptions& options) {
  const int i = family.index(parameter);
  check_options(options);
  if (!(lo < hi)) {
    throw InputError("stable_bands: the range of " + parameter + " needs lo < hi, got lo = " + format_value(lo) +
                     ", hi = " + format_value(hi));
  }
  family.check(i, lo, "stable_bands lo");
  family.check(i, hi, "stable_bands hi");
  StableBands r;
  r.parameter = parameter;
  r.lo = lo, r.hi = hi;
  r.value = family.base_values()[i];
  const double tol = std::max(options.xtol * std::max(std::abs(lo), std::abs(hi)),
                              resolution(std::max(std::abs(lo), std::abs(hi))));
  Search search(family, i, lo, hi, options);
  r.guaranteed = search.monotone();
  r.max_rotation_step = r.guaranteed ? 0.0 : options.max_rotation_step;
  const Sample first = search.at(lo);
  std::vector<Sample> samples;
  if (r.guaranteed) {
    samples = {first, search.at(hi)};
  } else {
    samples = march(search, first, hi, options, tol, false);
  }
  for (const Sample& s : samples) {
    if (!s.valid) {
      throw SolverError("stable_bands: " + parameter + " = " + format_value(s.x) +
                        " cannot be evaluated (no orbit, or an overflowed propagator)");
    }
  }
  // The stepped search ends before a value that cannot be evaluated (an orbit the profile
  // cannot hold): the range searched ends there, and says so.
  if (samples.back().x != hi) r.hi = samples.back().x, r.truncated = true;
  std::vector<Bracket> found;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    if (samples[k].band != samples[k + 1].band) refine(search, samples[k], samples[k + 1], tol, false, found);
  }
  // Changes separated only by undecided values (|phi| within its error of 1) are one change:
  // at a coexistence point rounding flips the band back and forth, and those flips are not
  // bands. Undecided ends alone do not show it (a band may lie between two coexistence
  // points): the value midway between them must be undecided too. A merged change back to
  // the band it left is none.
  std::vector<Bracket> changes;
  for (const Bracket& br : found) {
    if (!changes.empty() && changes.back().b.undecided() && br.a.undecided() &&
        search.at(0.5 * (changes.back().b.x + br.a.x)).undecided()) {
      changes.back().b = br.b;
      if (changes.back().a.band == changes.back().b.band) changes.pop_back();
    } else {
      changes.push_back(br);
    }
  }
  // Walk the bands from lo: an odd band 2 m + 1 is stable (rho >= 0 for Hill's equation: a
  // zero is always crossed forwards, so the band is never negative).
  double start_x = lo, start_rho = first.rho;
  long long band = first.band;
  auto close = [&](double x, double rho) {
    if (band % 2 != 0) r.bands.push_back({start_x, x, (band - 1) / 2, start_rho, rho});
  };
  for (const Bracket& br : changes) {
    const double x = boundary(br), rho = boundary_rotation(br);
    close(x, rho);
    band = br.b.band, start_x = x, start_rho = rho;
  }
  close(r.hi, samples.back().rho);
  r.evaluations = search.evaluations();
  return r;
}

}  // namespace dipte
