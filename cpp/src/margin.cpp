#include "dipte/margin.hpp"

#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include <Eigen/Core>

#include "detail/fast_grid.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/parameters.hpp"
#include "dipte/rotation.hpp"

namespace dipte {

namespace {

// The distance from `value` to the nearer of two optional boundaries (none when neither is set).
std::optional<double> nearer(double value, const std::optional<double>& below, const std::optional<double>& above) {
  std::optional<double> d;
  for (const auto& x : {below, above}) {
    if (x) d = d ? std::min(*d, std::abs(*x - value)) : std::abs(*x - value);
  }
  return d;
}

}  // namespace

std::optional<double> StabilityMargin::distance() const { return nearer(value, below, above); }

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
    basis_ = family.basis(unset_);
    Weights::Row bound{};
    auto widen = [&](double x) {
      const Weights::Row b = hill(weights(x));
      for (int j = 0; j < kMaxBasis; ++j) bound[j] = std::max(bound[j], std::abs(b[j]));
    };
    // Weights that are not affine in the parameter (w, J) peak anywhere: sampled densely.
    constexpr int kBoundSamples = 128;
    for (int k = 0; k <= kBoundSamples; ++k) widen(lo + (hi - lo) * k / kBoundSamples);
    widen(family.base_values()[i]);
    grid_ = std::make_unique<detail::FastGrid>(detail::fast_grid(*basis_, bound, options.fast));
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
        Weights::Row b[detail::kLanes];
        const Weights* p[detail::kLanes];
        const Weights::Row* pb[detail::kLanes];
        for (int k = 0; k < n; ++k) {
          w[k] = weights(xs[first + k]), b[k] = hill(w[k]);
          p[k] = &w[k], pb[k] = &b[k];
        }
        detail::FastCell cells[detail::kLanes];
        detail::fast_cells(*grid_, p, pb, n, cells);
        for (int k = 0; k < n; ++k) {
          out[first + k] = sample(xs[first + k], cells[k].phi, cells[k].rotation_number, cells[k].estimate);
        }
      }
      return out;
    }
    for (std::size_t k = 0; k < xs.size(); ++k) {
      // An orbit parameter re-tabulates at every value (a few tenths of a second each under
      // load): asked before each one, not once per round of kLanes values.
      if (k > 0) check_interrupt("stability regions");
      std::shared_ptr<const BasisFunctions> basis;
      try {
        basis = family_.basis(values(xs[k]));
      } catch (const InputError&) {
        out[k].x = xs[k];
        continue;  // invalid: the search ends before it
      }
      check_interrupt("stability regions");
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
  Weights::Row hill(const Weights& w) const { return hill_weights(w, *basis_); }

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
    const Weights::Row b_lo = hill(weights(lo)), b_hi = hill(weights(hi));
    for (int k = 1; k < 4; ++k) {
      const Weights::Row b = hill(weights(lo + (hi - lo) * k / 4));
      for (int j = 0; j < kMaxBasis; ++j) {
        const double line = b_lo[j] + (b_hi[j] - b_lo[j]) * k / 4;
        const double scale = std::max(std::abs(b_lo[j]), std::abs(b_hi[j]));
        if (std::abs(b[j] - line) > 1e-12 * scale) return 0;
      }
    }
    Weights::Row slope, negative;
    for (int j = 0; j < kMaxBasis; ++j) {
      slope[j] = (b_hi[j] - b_lo[j]) / (hi - lo);
      negative[j] = -slope[j];
    }
    const Weights none;  // the cells' d: unused, only the sign of b is read
    const Weights* p[2] = {&none, &none};
    const Weights::Row* pb[2] = {&slope, &negative};
    detail::FastCell cells[2];
    detail::fast_cells(*grid_, p, pb, 2, cells);
    if (cells[0].hill_nonnegative) return 1;
    if (cells[1].hill_nonnegative) return -1;
    return 0;
  }

  const SystemFamily& family_;
  int i_;
  MarginOptions options_;
  std::vector<double> unset_;
  std::shared_ptr<const BasisFunctions> basis_;  // the shared grid's (when grid_ is set)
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

// Each side's end of a margin's search: value +- span, or the last valid value before it (the
// valid range is an interval around the design value), to tol.
void searched_ends(const std::function<bool(double)>& valid, double value, double span, double tol, double end[2]) {
  for (int side = 0; side < 2; ++side) {
    double good = value, far = value + (side == 0 ? -span : span);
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
}

// Relative to the design value (absolute at 0): a small J or sigma needs a fine root,
// since |phi| can change by 10^4 per unit of them near a boundary. Never below a few
// ulps of the values searched, where bisection would stop making progress.
double margin_tolerance(const MarginOptions& o, double value, double span) {
  return std::max(o.xtol * (value != 0 ? std::abs(value) : 1.0),
                  resolution(std::max(std::abs(value), std::abs(value) + span)));
}

// A margin's start: its parameter, design value and searched range (value +- span within the
// valid values), and the bracketing tolerance.
struct MarginStart {
  StabilityMargin margin;
  double tol;
  double end[2];
};

MarginStart margin_start(const SystemFamily& family, int i, const std::string& parameter, double span,
                         const MarginOptions& options) {
  require_positive(span, "margin span");
  check_options(options);
  MarginStart start;
  StabilityMargin& m = start.margin;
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
  start.tol = margin_tolerance(options, m.value, span);
  searched_ends(valid, m.value, span, start.tol, start.end);
  m.searched_below = start.end[0], m.searched_above = start.end[1];
  return start;
}

}  // namespace

StabilityMargin stability_margin(const SystemFamily& family, const std::string& parameter, double span,
                                 const MarginOptions& options) {
  const int i = family.index(parameter);
  MarginStart start = margin_start(family, i, parameter, span, options);
  StabilityMargin& m = start.margin;
  const double tol = start.tol;
  const double* end = start.end;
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


namespace {

// The forced periodic motion at one value of a spec's parameter (docs/model.md, "Margins about
// the periodic motion"), its Newton shooting started from a neighbour's periodic state.
struct MotionSample {
  Sample s;
  double alpha0 = 0, rate0 = 0, amplitude = 0;
  double period = 0;  // [s]
  // The periodic state in the shooting's scaled units (alpha [rad], alpha' T / (2 pi) [rad]).
  Eigen::Vector2d state() const { return Eigen::Vector2d(alpha0, rate0 * period / (2 * pi)); }
};

// Whether `next` continues the motion of prev2 -> prev (the secant's prediction at next's value
// holds to a tenth of the step's change, or 1e-9 rad): not another motion that Newton reached
// from prev's state (past a fold, the nearest periodic motion is another branch's).
bool continues(const MotionSample* prev2, const MotionSample& prev, const MotionSample& next) {
  if (prev2 == nullptr || prev2->s.x == prev.s.x) return true;
  const double f = (next.s.x - prev.s.x) / (prev.s.x - prev2->s.x);
  const Eigen::Vector2d predicted = prev.state() + f * (prev.state() - prev2->state());
  const double change = (next.state() - prev.state()).cwiseAbs().maxCoeff();
  return (next.state() - predicted).cwiseAbs().maxCoeff() <= 0.1 * change + 1e-9;
}

class MotionSearch {
 public:
  MotionSearch(const ModelSpec& spec, const Parameter& par, const std::optional<MomentCurve>& curve,
               const PeriodicMotionOptions& motion, double max_amplitude)
      : spec_(spec), par_(par), curve_(curve), motion_(motion), max_amplitude_(max_amplitude) {
    spec_.options.forcing = Forcing::kepler;
    motion_.fast_options.error_estimate = false;  // the band decides, not phi's last digits
  }

  // None where no motion is found from `from` (Newton does not converge, the collocation
  // cannot follow it, or it is no libration near alpha = 0).
  std::optional<MotionSample> at(double x, const MotionSample* from) {
    check_interrupt("margin about the periodic motion");
    ModelSpec s = spec_;
    par_.set(s, x);
    PeriodicMotionOptions o = motion_;
    if (from != nullptr) o.alpha0 = from->alpha0, o.alpha_rate0 = from->rate0;
    PeriodicMotion m;
    double period = 0;
    try {
      const PitchModel model = make_pitch_model(s);
      period = model.period();
      m = periodic_motion(model, curve_, o);
    } catch (const SolverError&) {
      return std::nullopt;
    }
    ++evaluations;
    if (!m.converged || !(m.max_abs_alpha <= max_amplitude_) || std::isnan(m.floquet.rotation_number)) {
      return std::nullopt;
    }
    MotionSample r;
    r.s.x = x, r.s.phi = m.floquet.phi, r.s.rho = m.floquet.rotation_number, r.s.valid = true;
    r.s.band = rotation_band(r.s.rho);
    r.alpha0 = m.alpha0, r.rate0 = m.alpha_rate0, r.amplitude = m.max_abs_alpha, r.period = period;
    return r;
  }

  std::size_t evaluations = 0;

 private:
  ModelSpec spec_;
  const Parameter& par_;
  std::optional<MomentCurve> curve_;
  PeriodicMotionOptions motion_;
  double max_amplitude_;
};

}  // namespace

StabilityMargin stability_margin_about_motion(const ModelSpec& spec, const std::string& parameter, double span,
                                             const std::optional<MomentCurve>& curve, const MarginOptions& options,
                                             const PeriodicMotionOptions& motion, double max_amplitude) {
  require_positive(max_amplitude, "margin max_amplitude [rad]");
  const DipteFamily family(spec);
  auto about_zero = [&](const std::string& why) {
    StabilityMargin m = stability_margin(family, parameter, span, options);
    m.about_note = why;
    return m;
  };
  if (spec.options.forcing != Forcing::kepler) {
    return about_zero("forcing " + to_string(spec.options.forcing) +
                      ": no forced periodic motion (the nonlinear equation is written for the kepler forcing)");
  }
  const int i = family.index(parameter);
  const Parameter& par = model_parameter(parameter);
  MarginStart start = margin_start(family, i, parameter, span, options);
  StabilityMargin& m = start.margin;
  const double tol = start.tol;
  const double* end = start.end;
  m.about = "periodic_motion";
  MotionSearch search(spec, par, curve, motion, max_amplitude);
  const std::optional<MotionSample> design = search.at(m.value, nullptr);
  if (!design) {
    return about_zero("no periodic motion found at the design value " + parameter + " = " + format_value(m.value) +
                      " (Newton shooting did not converge, or the motion is no libration near alpha = 0)");
  }
  m.rotation_number = design->s.rho;
  m.motion_amplitude = design->amplitude;
  m.guaranteed = false;
  m.max_rotation_step = options.max_rotation_step;
  for (int side = 0; side < 2; ++side) {
    const double to = end[side];
    if (to == m.value) continue;
    const double longest = (to - m.value) / options.min_samples;
    double h = longest;
    MotionSample prev = *design;
    std::optional<MotionSample> prev2;
    while (prev.s.x != to) {
      double x = prev.s.x + h;
      if ((to - x) * (to - m.value) <= 0) x = to;
      std::optional<MotionSample> next = search.at(x, &prev);
      if (next && !continues(prev2 ? &*prev2 : nullptr, prev, *next)) next.reset();
      const bool small = !(std::abs(x - prev.s.x) > tol);
      const bool jumped =
          next && next->s.band == prev.s.band && std::abs(next->s.rho - prev.s.rho) > options.max_rotation_step;
      if (!next || (jumped && !small)) {
        if (!next && small) {  // lost within tol: a fold, or the motion growing beyond max_amplitude
          (side == 0 ? m.motion_ends_below : m.motion_ends_above) = prev.s.x;
          break;
        }
        h /= 2;
        continue;
      }
      if (next->s.band != prev.s.band) {
        // Bisection on the band, each value shot from the nearer side's state.
        MotionSample a = prev, b = *next;
        while (std::abs(b.s.x - a.s.x) > tol) {
          const double mid = 0.5 * (a.s.x + b.s.x);
          if (mid == a.s.x || mid == b.s.x) break;  // no progress left in double precision
          const std::optional<MotionSample> c = search.at(mid, &a);
          // Lost between two found motions, or another motion (beyond both ends' states): the
          // bracket so far.
          if (!c || (c->state() - a.state()).cwiseAbs().maxCoeff() >
                        2 * (b.state() - a.state()).cwiseAbs().maxCoeff() + 1e-9) {
            break;
          }
          (c->s.band == a.s.band ? a : b) = *c;
        }
        const double root = boundary(Bracket{a.s, b.s});
        (side == 0 ? m.below : m.above) = root;
        const std::optional<MotionSample> at_root = search.at(root, &a);
        if (at_root) (side == 0 ? m.phi_at_below : m.phi_at_above) = std::abs(at_root->s.phi);
        prev = b;
        break;
      }
      if (std::abs(next->s.rho - prev.s.rho) < options.max_rotation_step / 4 && std::abs(2 * h) <= std::abs(longest)) {
        h *= 2;
      }
      prev2 = prev;
      prev = *next;
    }
    (side == 0 ? m.searched_below : m.searched_above) = prev.s.x;
  }
  return m;
}

std::optional<double> RollYawMargin::distance() const { return nearer(value, below, above); }

double roll_yaw_margin_span(const std::string& parameter, const ModelParameters& m) {
  const Parameter& p = model_parameter(parameter);
  if (!std::isnan(p.margin_span)) return default_margin_span(parameter, m);
  if (parameter == "inertia_xx" || parameter == "inertia_zz") return 0.3 * p.get(m);
  for (const char* lateral : {"clbeta", "cnbeta", "clp", "clr", "cnp", "cnr"}) {
    if (parameter == lateral) return 1.0;
  }
  return default_margin_span(parameter, m);  // throws, naming the parameters that have a span
}

namespace {

// The roll-yaw verdict at one value of a parameter.
struct RollYawSample {
  enum Status { ok, lost, invalid };
  Status status = invalid;  // lost: no periodic reference (ConvergenceError); invalid: an InputError
  double x = 0;
  RollYawClass c = RollYawClass::boundary;
  double c1 = 0, c2 = 0;                // the invariants of the scaled monodromy [-]
  double alpha0 = 0, rate0 = 0;         // the periodic reference's state [rad], [rad/s]
  bool unstable() const { return c == RollYawClass::unstable; }
  // The largest change of c1, c2 to `o` [-].
  double change(const RollYawSample& o) const { return std::max(std::abs(c1 - o.c1), std::abs(c2 - o.c2)); }
};

class RollYawSearch {
 public:
  RollYawSearch(const ModelSpec& spec, const Parameter& par, const std::optional<MomentCurve>& curve,
                const RollYawOptions& options)
      : spec_(spec), par_(par), curve_(curve), options_(options) {}

  // Through roll_yaw_floquet, the engine's entry point (whatever path it takes), the periodic
  // reference's shooting started from `from`'s state.
  RollYawSample at(double x, const RollYawSample* from) {
    check_interrupt("roll-yaw margin");
    RollYawSample out;
    out.x = x;
    ModelSpec s = spec_;
    RollYawOptions o = options_;
    if (from != nullptr && o.reference == RollYawReference::periodic_motion) {
      o.motion.alpha0 = from->alpha0, o.motion.alpha_rate0 = from->rate0;
    }
    ++evaluations;
    try {
      par_.set(s, x);
      const RollYawResult r = roll_yaw_floquet(make_pitch_model(s), curve_, o);
      out.status = RollYawSample::ok;
      out.c = r.spectrum.classification;
      out.c1 = r.spectrum.invariants[0], out.c2 = r.spectrum.invariants[1];
      out.alpha0 = r.reference_alpha0, out.rate0 = r.reference_alpha_rate0;
    } catch (const ConvergenceError&) {
      out.status = RollYawSample::lost;
    } catch (const InputError&) {
      out.status = RollYawSample::invalid;
    }
    return out;
  }

  std::size_t evaluations = 0;

 private:
  ModelSpec spec_;
  const Parameter& par_;
  std::optional<MomentCurve> curve_;
  RollYawOptions options_;
};

}  // namespace

RollYawMargin roll_yaw_margin(const ModelSpec& spec, const std::string& parameter, double span,
                              const std::optional<MomentCurve>& curve, const RollYawOptions& options,
                              const RollYawMarginOptions& mo) {
  require_positive(mo.xtol, "roll-yaw margin xtol");
  require_positive(mo.max_invariant_step, "roll-yaw margin max_invariant_step");
  if (mo.min_samples < 1) {
    throw InputError("roll-yaw margin min_samples must be >= 1, got " + std::to_string(mo.min_samples));
  }
  const DipteFamily family(spec);
  const int i = family.index(parameter);
  const Parameter& par = model_parameter(parameter);
  MarginOptions range_options;
  range_options.xtol = mo.xtol;
  MarginStart start = margin_start(family, i, parameter, span, range_options);
  RollYawMargin m;
  m.parameter = parameter, m.value = start.margin.value, m.span = span;
  m.searched_below = start.end[0], m.searched_above = start.end[1];
  m.max_invariant_step = mo.max_invariant_step;
  const double tol = start.tol;
  RollYawOptions o = options;
  if (o.reference == RollYawReference::periodic_motion && spec.options.forcing != Forcing::kepler) {
    o.reference = RollYawReference::alpha_zero;
    m.about_note = "forcing " + to_string(spec.options.forcing) +
                   ": no forced periodic motion (the nonlinear equation is written for the kepler forcing)";
  }
  std::optional<RollYawSearch> search(std::in_place, spec, par, curve, o);
  RollYawSample design = search->at(m.value, nullptr);
  if (design.status == RollYawSample::lost) {
    o.reference = RollYawReference::alpha_zero;
    m.about_note = "no periodic pitch motion found at the design value " + parameter + " = " + format_value(m.value) +
                   " (the vehicle does not librate about the flow)";
    const std::size_t spent = search->evaluations;
    search.emplace(spec, par, curve, o);
    search->evaluations = spent;
    design = search->at(m.value, nullptr);
  }
  if (design.status != RollYawSample::ok) {
    throw SolverError("roll-yaw margin: no verdict at the design value " + parameter + " = " + format_value(m.value));
  }
  m.reference = o.reference;
  m.design_class = design.c;
  for (int side = 0; side < 2; ++side) {
    const double to = start.end[side];
    if (to == m.value) continue;
    const double longest = (to - m.value) / mo.min_samples;
    // The step's floor: twelve halvings of the longest step (the span's scale), at least the
    // bracket's tolerance. Where the invariants still change by more than max_invariant_step
    // across it without a change of the indicator, the side's search ends there
    // (unresolved_below / above): below it the steps would crawl at the tolerance across the
    // span (span / tol, 1e5 analyses, for a damped vehicle's I_zz search).
    const double floor = std::max(tol, std::abs(longest) / 4096);
    // And a budget: 4096 analyses a side (steps accepted just above the floor could still crawl
    // across the span), the side ending unresolved where it is spent.
    const std::size_t budget = search->evaluations + 4096;
    double h = longest;
    RollYawSample prev = design;
    while (prev.x != to) {
      if (search->evaluations >= budget) {
        (side == 0 ? m.unresolved_below : m.unresolved_above) = prev.x;
        break;
      }
      double x = prev.x + h;
      if ((to - x) * (to - m.value) <= 0) x = to;
      const RollYawSample next = search->at(x, &prev);
      const bool small = !(std::abs(x - prev.x) > tol);
      if (next.status == RollYawSample::invalid) break;  // the search ends before it
      if (next.status == RollYawSample::lost) {
        if (small) {  // lost within tol: no periodic pitch beyond
          (side == 0 ? m.reference_ends_below : m.reference_ends_above) = prev.x;
          break;
        }
        h /= 2;
        continue;
      }
      // The step bound holds whatever the indicator does: a change of it seen across a larger
      // change of the invariants could be a farther one, with a nearer band skipped.
      const double change = next.change(prev);
      if (change > mo.max_invariant_step && !small) {
        // The step itself against the floor (x - prev.x rounds: at h = floor it can exceed it).
        if (std::abs(h) > floor) {
          h = std::copysign(std::max(std::abs(h) / 2, floor), h);
          continue;
        }
        // At the floor: a change of the indicator across the step is bisected as any; none
        // ends the side unresolved.
        if (next.unstable() == design.unstable()) {
          (side == 0 ? m.unresolved_below : m.unresolved_above) = prev.x;
          break;
        }
      }
      if (next.unstable() != design.unstable()) {
        // Bisection on the indicator, each value's reference shot from the nearer side's state.
        RollYawSample a = prev, b = next;
        while (std::abs(b.x - a.x) > tol) {
          const double mid = 0.5 * (a.x + b.x);
          if (mid == a.x || mid == b.x) break;  // no progress left in double precision
          const RollYawSample c = search->at(mid, &a);
          if (c.status != RollYawSample::ok) break;  // the reference lost between them: the bracket so far
          (c.unstable() == a.unstable() ? a : b) = c;
        }
        (side == 0 ? m.below : m.above) = 0.5 * (a.x + b.x);
        (side == 0 ? m.class_below : m.class_above) = b.c;
        prev = b;
        break;
      }
      if (change < mo.max_invariant_step / 4 && std::abs(2 * h) <= std::abs(longest)) h *= 2;
      prev = next;
    }
    (side == 0 ? m.searched_below : m.searched_above) = prev.x;
  }
  m.evaluations = search->evaluations;
  return m;
}

}  // namespace dipte
