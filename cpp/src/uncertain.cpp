#include "dipte/uncertain.hpp"

#include <cmath>
#include <limits>
#include <set>

#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/model.hpp"
#include "dipte/solar.hpp"

namespace dipte {

DIPTE_CHOICE_TABLE(DistributionKind, distribution_choices, "distribution", "distribution",
                   {DistributionKind::uniform, "uniform", "on [low, high]"},
                   {DistributionKind::normal, "normal", "mean, std"},
                   {DistributionKind::lognormal, "lognormal", "ln x normal: median, log_std"},
                   {DistributionKind::truncated_normal, "truncated_normal", "mean, std, restricted to [low, high]"})

DistributionKind parse_distribution_kind(const std::string& name) { return distribution_choices().parse(name); }

std::string to_string(DistributionKind kind) { return distribution_choices().name(kind); }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<Parameter>& mathieu_parameters() {
  static const std::vector<Parameter> p = {
      {"a", "a", "-", "Mathieu's a: b = a - 2 q cos 2t", "", -kInf, kInf, true, true, false, nullptr, nullptr},
      {"q", "q", "-", "Mathieu's q: b = a - 2 q cos 2t", "", -kInf, kInf, true, true, false, nullptr, nullptr}};
  return p;
}

void check_family(const std::string& family) {
  if (family != "dipte" && family != "mathieu") {
    throw InputError("uncertain inputs: family must be 'dipte' or 'mathieu', got '" + printable(family) + "'");
  }
}

}  // namespace

std::vector<std::string> uncertain_parameter_names(const std::string& family) {
  check_family(family);
  std::vector<std::string> names;
  if (family == "mathieu") {
    for (const auto& p : mathieu_parameters()) names.push_back(p.name);
    return names;
  }
  for (const auto& p : model_parameters()) names.push_back(p.name);
  names.emplace_back(kSolarFluxName);
  return names;
}

const Parameter& uncertain_parameter(const std::string& name, const std::string& family) {
  check_family(family);
  if (family == "dipte" && name == kSolarFluxName) return solar_flux_parameter();
  for (const auto& p : family == "mathieu" ? mathieu_parameters() : model_parameters()) {
    if (p.name == name) return p;
  }
  const std::vector<std::string> names = uncertain_parameter_names(family);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError("unknown uncertain parameter '" + printable(name) + "' of the " + family + " model; did you mean '" +
                   nearest_name(name, names) + "'? (valid: " + list + ")");
}

namespace {

std::vector<std::pair<std::string, double>> fields(const Distribution& d) { return distribution_fields(d); }

std::set<std::string> used(DistributionKind kind) {
  switch (kind) {
    case DistributionKind::uniform: return {"low", "high"};
    case DistributionKind::normal: return {"mean", "std"};
    case DistributionKind::lognormal: return {"median", "log_std"};
    case DistributionKind::truncated_normal: return {"mean", "std", "low", "high"};
  }
  return {};
}

std::string used_text(DistributionKind kind) {
  std::string t;
  for (const auto& f : fields(Distribution{})) {
    if (used(kind).count(f.first)) t += (t.empty() ? "" : ", ") + f.first;
  }
  return t;
}

}  // namespace

std::vector<std::pair<std::string, double>> distribution_fields(const Distribution& d) {
  return {{"low", d.low}, {"high", d.high}, {"mean", d.mean}, {"std", d.std_dev}, {"median", d.median}, {"log_std", d.log_std}};
}

void check_distribution(const Distribution& d, const std::string& where, const std::string& family) {
  const Parameter& p = uncertain_parameter(d.name, family);
  const std::string kind = to_string(d.kind);
  const std::string at = where + ": " + kind + " distribution of '" + d.name + "'";
  const std::set<std::string> needs = used(d.kind);
  for (const auto& f : fields(d)) {
    const bool wanted = needs.count(f.first) != 0;
    if (wanted && !std::isfinite(f.second)) {
      throw InputError(at + " needs " + f.first + " (a finite number), got " + format_value(f.second) +
                       " (a " + kind + " distribution takes " + used_text(d.kind) + ")");
    }
    if (!wanted && !std::isnan(f.second)) {
      throw InputError(at + " takes no " + f.first + " (a " + kind + " distribution takes " + used_text(d.kind) + ")");
    }
  }
  const std::string range = "the valid range of " + d.name + " (" + p.label() + ", " + p.range_text() + ")";
  auto inside = [&p](double x) {
    return (p.low_open ? x > p.low : x >= p.low) && (p.high_open ? x < p.high : x <= p.high);
  };
  if (d.kind == DistributionKind::uniform || d.kind == DistributionKind::truncated_normal) {
    if (!(d.low < d.high)) {
      throw InputError(at + ": low = " + format_value(d.low) + " must be below high = " + format_value(d.high));
    }
    for (double x : {d.low, d.high}) {
      if (!inside(x)) {
        throw InputError(at + ": its support [" + format_value(d.low) + ", " + format_value(d.high) + "] leaves " +
                         range + " at " + format_value(x));
      }
    }
  }
  if (d.kind == DistributionKind::normal || d.kind == DistributionKind::truncated_normal) {
    if (!(d.std_dev > 0)) throw InputError(at + ": std = " + format_value(d.std_dev) + " must be > 0");
  }
  if (d.kind == DistributionKind::normal && (std::isfinite(p.low) || std::isfinite(p.high))) {
    throw InputError(at + ": a normal distribution takes every real value, which leaves " + range +
                     "; use truncated_normal with low and high inside it" +
                     (std::isfinite(p.low) && !std::isfinite(p.high) && p.low <= 0 ? " or lognormal" : ""));
  }
  if (d.kind == DistributionKind::lognormal) {
    if (!(d.median > 0)) throw InputError(at + ": median = " + format_value(d.median) + " must be > 0");
    if (!(d.log_std > 0)) throw InputError(at + ": log_std = " + format_value(d.log_std) + " must be > 0");
    if (std::isfinite(p.high) || p.low > 0) {
      throw InputError(at + ": a lognormal distribution takes every value > 0, which leaves " + range +
                       "; use truncated_normal or uniform inside it");
    }
  }
}

void check_distributions(const std::vector<Distribution>& inputs, const std::string& where, const std::string& family) {
  if (inputs.empty()) throw InputError(where + ": no uncertain inputs (give at least one distribution)");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    check_distribution(inputs[i], where + " input " + std::to_string(i), family);
    if (!seen.insert(inputs[i].name).second) {
      throw InputError(where + ": '" + inputs[i].name + "' has two distributions (give each parameter once)");
    }
  }
}

std::pair<double, double> sampled_range(const Distribution& d) {
  switch (d.kind) {
    case DistributionKind::uniform:
    case DistributionKind::truncated_normal: return {d.low, d.high};
    case DistributionKind::normal:
      return {d.mean - kSampledNormalTail * d.std_dev, d.mean + kSampledNormalTail * d.std_dev};
    case DistributionKind::lognormal:
      return {d.median * std::exp(-kSampledNormalTail * d.log_std), d.median * std::exp(kSampledNormalTail * d.log_std)};
  }
  return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
}

void check_support(const ModelParameters& base, const std::vector<Distribution>& inputs,
                   const std::vector<std::pair<std::string, double>>& fixed, const std::string& where) {
  const auto& registry = model_parameters();
  auto index = [&registry](const std::string& name) {
    for (std::size_t i = 0; i < registry.size(); ++i) {
      if (registry[i].name == name) return static_cast<int>(i);
    }
    return -1;
  };
  struct Range {
    int parameter;
    std::size_t input;
    double ends[2];
  };
  std::vector<Range> ranges;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const int i = index(inputs[k].name);
    if (i < 0) continue;  // f107: the density profile, no model parameter
    const auto r = sampled_range(inputs[k]);
    ranges.push_back({i, k, {r.first, r.second}});
  }
  std::vector<double> held(registry.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto& [name, value] : fixed) {
    const int i = index(name);
    if (i >= 0) held[static_cast<std::size_t>(i)] = value;
  }
  if (ranges.empty()) return;
  const std::size_t corners = std::size_t{1} << ranges.size();  // at most 2^13: the registry's size
  for (std::size_t corner = 0; corner < corners; ++corner) {
    std::vector<double> values = held;
    for (std::size_t j = 0; j < ranges.size(); ++j) {
      values[static_cast<std::size_t>(ranges[j].parameter)] = ranges[j].ends[(corner >> j) & 1];
    }
    ModelParameters s = base;
    for (std::size_t i = 0; i < registry.size(); ++i) {
      if (!std::isnan(values[i])) registry[i].set(s, values[i]);
    }
    std::string why;
    if (s.apogee_km < s.perigee_km) {
      why = "apogee_km = " + format_value(s.apogee_km) + " is below perigee_km = " + format_value(s.perigee_km) +
            " (apogee altitude must be >= perigee altitude)";
    } else {
      try {
        (void)system_weights(s.vehicle, s.coefficients, s.options);
      } catch (const InputError& e) {
        why = e.what();
      }
    }
    if (why.empty()) continue;
    std::string at;
    for (std::size_t j = 0; j < ranges.size(); ++j) {
      const Distribution& d = inputs[ranges[j].input];
      const auto r = sampled_range(d);
      const bool high = (corner >> j) & 1;
      at += (at.empty() ? "" : ", ") + d.name + " = " + format_value(ranges[j].ends[high]) + " (the " +
            (high ? "high" : "low") + " end of its " + to_string(d.kind) + " range [" + format_value(r.first) + ", " +
            format_value(r.second) + "])";
    }
    throw InputError(where + ": the uncertain inputs' samples reach " + at + ", where " + why +
                     "; narrow the distributions so that every sample is a valid model");
  }
}

DIPTE_CHOICE_TABLE(SamplingMethod, sampling_method_choices, "sampling_method", "sampling method",
                   {SamplingMethod::sobol, "sobol", "scrambled Sobol QMC"},
                   {SamplingMethod::monte_carlo, "mc", "plain Monte Carlo"})

SamplingMethod parse_sampling_method(const std::string& name) { return sampling_method_choices().parse(name); }

std::string to_string(SamplingMethod method) { return sampling_method_choices().name(method); }

void check_uq_options(const UqOptions& o, const std::string& where) {
  if (o.samples < 2) throw InputError(where + ": samples = " + std::to_string(o.samples) + " must be >= 2");
  if (o.method == SamplingMethod::sobol) {
    if (o.scramblings < 2) {
      throw InputError(where + ": scramblings = " + std::to_string(o.scramblings) +
                       " must be >= 2 (the interval comes from their spread)");
    }
    const long per = o.samples / o.scramblings;
    if (o.samples % o.scramblings != 0 || per < 1 || (per & (per - 1)) != 0) {
      throw InputError(where + ": samples = " + std::to_string(o.samples) + " must be scramblings (" +
                       std::to_string(o.scramblings) + ") x a power of two for Sobol sampling (balanced nets), e.g. " +
                       std::to_string(static_cast<long>(o.scramblings) * 256));
    }
  } else if (o.scramblings < 2 || o.scramblings > o.samples) {
    // Monte Carlo's convergence record splits the samples into this many batches.
    throw InputError(where + ": scramblings = " + std::to_string(o.scramblings) +
                     " must be >= 2 and at most samples = " + std::to_string(o.samples) +
                     " (Monte Carlo's convergence record has that many batches)");
  }
  if (!(o.confidence > 0 && o.confidence < 1)) {
    throw InputError(where + ": confidence = " + format_value(o.confidence) + " must be in (0, 1)");
  }
  if (o.nearest < 0) throw InputError(where + ": nearest = " + std::to_string(o.nearest) + " must be >= 0");
}

RollYawPoints roll_yaw_points(const ModelSpec& spec, const std::vector<std::string>& names,
                              const std::vector<double>& values, const std::optional<MomentCurve>& curve,
                              const RollYawOptions& options, const Progress& progress) {
  const std::size_t k = names.size();
  if (k == 0) throw InputError("roll-yaw points: no parameter names");
  if (values.size() % k != 0) {
    throw InputError("roll-yaw points: " + std::to_string(values.size()) + " values are not rows of " +
                     std::to_string(k) + " (one per name)");
  }
  const SolarFamily family(spec);
  std::vector<int> index(k);
  for (std::size_t j = 0; j < k; ++j) {
    index[j] = family.index(names[j]);
    for (std::size_t i = 0; i < j; ++i) {
      if (names[i] == names[j]) throw InputError("roll-yaw points: '" + names[j] + "' given twice");
    }
  }
  const auto& registry = model_parameters();
  RollYawPoints out;
  RollYawOptions o = options;
  if (o.reference == RollYawReference::periodic_motion && spec.options.forcing != Forcing::kepler) {
    o.reference = RollYawReference::alpha_zero;
    out.note = "forcing " + to_string(spec.options.forcing) +
               ": no forced periodic motion (the nonlinear equation is written for the kepler forcing); about alpha = 0";
  }
  out.reference = o.reference;
  const std::size_t n = values.size() / k;
  out.classes.reserve(n), out.spectral_radius.reserve(n);
  for (std::size_t p = 0; p < n; ++p) {
    check_interrupt("roll-yaw points");
    if (progress && !progress(p, n)) throw Cancelled("roll-yaw points");
    ModelSpec s = spec;
    const std::string where = "roll-yaw point " + std::to_string(p);
    for (std::size_t j = 0; j < k; ++j) family.check(index[j], values[p * k + j], where + " " + names[j]);
    for (const Parameter& par : registry) {  // the registry's order, as a chart cell's
      for (std::size_t j = 0; j < k; ++j) {
        if (names[j] == par.name) par.set(s, values[p * k + j]);
      }
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (names[j] == kSolarFluxName) s.profile = solar_profile(values[p * k + j], s.profile.interpolation());
    }
    try {
      const RollYawResult r = roll_yaw_floquet(make_pitch_model(s), curve, o);
      out.classes.push_back(static_cast<int>(r.spectrum.classification));
      out.spectral_radius.push_back(r.spectrum.spectral_radius);
    } catch (const ConvergenceError&) {
      out.classes.push_back(-1), out.spectral_radius.push_back(std::numeric_limits<double>::quiet_NaN());
    }
  }
  if (progress) progress(n, n);
  return out;
}

}  // namespace dipte
