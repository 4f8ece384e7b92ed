#pragma once
/// Uncertain inputs of a probability-of-stability run (docs/uq.md): a distribution for a
/// model parameter (a registry name, parameters.hpp, or "f107", solar activity, solar.hpp),
/// checked against the parameter's valid range, and the run's sampling options. Sampling
/// itself is in the Python layer (dipte.uq); the same checks serve the configuration's
/// [uq] section and the Python API.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dipte/choice.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/parameters.hpp"
#include "dipte/roll_yaw.hpp"

namespace dipte {

enum class DistributionKind {
  uniform,           ///< on [low, high]
  normal,            ///< mean, std (support: every real number)
  lognormal,         ///< ln x normal with median exp(mu) = median, standard deviation log_std (support: x > 0)
  truncated_normal,  ///< mean, std, restricted to [low, high] (renormalised)
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<DistributionKind>& distribution_choices();
DistributionKind parse_distribution_kind(const std::string& name);
std::string to_string(DistributionKind kind);

/// One uncertain input. Fields a kind does not use are NaN.
struct Distribution {
  std::string name;  ///< the parameter: a registry name or "f107"
  DistributionKind kind = DistributionKind::uniform;
  double low = std::numeric_limits<double>::quiet_NaN();   ///< uniform, truncated_normal [parameter's unit]
  double high = std::numeric_limits<double>::quiet_NaN();  ///< uniform, truncated_normal
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< normal, truncated_normal (before truncation)
  double std_dev = std::numeric_limits<double>::quiet_NaN();  ///< "std": normal, truncated_normal (before truncation), > 0
  double median = std::numeric_limits<double>::quiet_NaN();   ///< lognormal, > 0
  double log_std = std::numeric_limits<double>::quiet_NaN();  ///< lognormal: standard deviation of ln x, > 0
};

/// Every numeric field by its configuration and Python name (low, high, mean, std, median,
/// log_std), NaN where the kind does not use it.
std::vector<std::pair<std::string, double>> distribution_fields(const Distribution& d);

/// The parameter an uncertain input of a family may name: for "dipte" a registry parameter
/// or F10.7, for "mathieu" a or q (any finite value); InputError with the nearest valid
/// name otherwise.
const Parameter& uncertain_parameter(const std::string& name, const std::string& family = "dipte");
/// Names an uncertain input of a family may take: the registry's and "f107"; "a" and "q".
std::vector<std::string> uncertain_parameter_names(const std::string& family = "dipte");

/// Throws InputError naming `where` unless the distribution's fields are those of its kind,
/// finite, ordered (low < high, std > 0, ...) and its support lies inside the parameter's
/// valid range: a normal distribution only for a parameter with no bounds, a lognormal one
/// only for a parameter valid for every x > 0 (truncate explicitly otherwise: no silent
/// clipping of samples).
void check_distribution(const Distribution& d, const std::string& where, const std::string& family = "dipte");
/// Checks each and that no parameter is named twice; at least one.
void check_distributions(const std::vector<Distribution>& inputs, const std::string& where,
                         const std::string& family = "dipte");

/// The largest |z| of a standard normal quantile a sample reaches: the sampler's unit values
/// lie in [2^-53, 1 - 2^-53] (Monte Carlo's cell centres; Sobol's are inside [2^-31, 1 - 2^-31],
/// dipte.uq.unit_samples), and the quantile at 2^-53 is -8.209536151601387.
inline constexpr double kSampledNormalTail = 8.209536151601387;

/// [lowest, highest] value a sample of `d` can take [the parameter's unit]: [low, high] for
/// uniform and truncated_normal, mean -+ kSampledNormalTail std for normal, median
/// exp(-+kSampledNormalTail log_std) for lognormal.
std::pair<double, double> sampled_range(const Distribution& d);

/// Throws InputError naming `where`, the inputs and the ends of their ranges unless every
/// sample of the box of the inputs' sampled ranges is a valid model: apogee >= perigee,
/// inertias of a rigid body, finite system weights (an overflow from J = 1e-300, say).
/// Each constraint is monotone in every input along its range (linear in the inertias and
/// altitudes, a product of monotone factors in the weights), so the box's corners decide it,
/// checked here before any sample exists. The inputs (and `fixed` parameters, held at one
/// value) are applied to `base` as a sample's are (the registry's set, in registry order);
/// inputs that are no registry parameter (f107) do not enter.
void check_support(const ModelParameters& base, const std::vector<Distribution>& inputs,
                   const std::vector<std::pair<std::string, double>>& fixed, const std::string& where);

enum class SamplingMethod {
  sobol,        ///< scrambled Sobol quasi-Monte Carlo, independent scramblings for the interval
  monte_carlo,  ///< plain (pseudo-random) Monte Carlo, the reference
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<SamplingMethod>& sampling_method_choices();
SamplingMethod parse_sampling_method(const std::string& name);
std::string to_string(SamplingMethod method);

/// How a probability run samples. samples counts the base samples (Sobol: scramblings x a
/// power of two); the Sobol indices cost (inputs + 1) more evaluations per base sample.
struct UqOptions {
  SamplingMethod method = SamplingMethod::sobol;
  long samples = 4096;            ///< base samples, >= 2
  int scramblings = 16;           ///< independent Sobol scramblings (>= 2), for the interval
  std::uint64_t seed = 20261215;  ///< of every random number of the run
  bool indices = true;            ///< first-order and total Sobol indices
  double confidence = 0.95;       ///< of every interval, in (0, 1)
  int nearest = 10;               ///< samples nearest the stability boundary kept in the summary
};
/// Throws InputError naming `where` for counts out of range or Sobol sample counts that
/// are not scramblings x a power of two.
void check_uq_options(const UqOptions& options, const std::string& where);

/// The roll-yaw verdict at a list of points of a probability run (docs/uq.md, "Roll and yaw").
struct RollYawPoints {
  /// RollYawClass as an int (stable 0, neutral 1, unstable 2, asymptotically_stable 3, boundary 4),
  /// -1 where the periodic reference does not exist (no periodic pitch near alpha = 0).
  std::vector<int> classes;
  std::vector<double> spectral_radius;  ///< max |lambda| [-] per orbit (NaN where the class is -1)
  RollYawReference reference = RollYawReference::periodic_motion;  ///< the reference used
  std::string note;                     ///< why the reference is alpha = 0 ("" otherwise)
};

/// roll_yaw_floquet (the engine's roll-yaw entry point, whatever path it takes) at each point:
/// `values` holds the points row after row (n x names.size()), each name a registry parameter
/// or "f107" (the spec's embedded profile replaced by solar_profile(f107), as a probability run's
/// pitch evaluation does); the registry's parameters are set in the registry's order. The
/// periodic reference needs the kepler forcing: with another forcing the reference is
/// alpha_zero, and `note` says so. One point after another (a CVODE run each), the interruption
/// check and `progress` before each. Throws InputError naming the point for an invalid value.
RollYawPoints roll_yaw_points(const ModelSpec& spec, const std::vector<std::string>& names,
                              const std::vector<double>& values,
                              const std::optional<MomentCurve>& curve = std::nullopt,
                              const RollYawOptions& options = {}, const Progress& progress = {});

}  // namespace dipte
