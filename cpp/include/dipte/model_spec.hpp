#pragma once
/// Everything that defines a DiPTE model: orbit, atmosphere, coefficient source, vehicle,
/// coefficients and the torques included. The configuration becomes one of these
/// (model_from_config in config.hpp); charts, margins, reports and dipte_sweep build their
/// models from it, so they cannot disagree.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dipte/atmosphere.hpp"
#include "dipte/choice.hpp"
#include "dipte/coefficient_source.hpp"
#include "dipte/model.hpp"

namespace dipte {
namespace aero {
struct GeometryCoupling;  // dipte/aero/coupling.hpp
}

/// The coefficient sources a spec names (ModelSpec::source holds the name).
enum class SourceKind { exact, fit };
/// The names and descriptions of the sources (dipte/choice.hpp).
const ChoiceTable<SourceKind>& source_choices();
/// The defaults of ModelSpec's source and co_rotating (the configuration's too).
inline constexpr SourceKind default_source = SourceKind::exact;
inline constexpr bool default_co_rotating = true;

/// The values the parameter registry reads and writes (cheap to copy: no profile).
struct ModelParameters {
  double apogee_km = 700;    ///< apogee altitude [km]
  double perigee_km = 200;   ///< perigee altitude [km]
  double inclination_deg = default_inclination_deg;                  ///< i [deg], in [0, 180]
  double argument_of_perigee_deg = default_argument_of_perigee_deg;  ///< omega_p [deg], in [0, 360)
  Vehicle vehicle{};
  AeroCoefficients coefficients{};
  ModelOptions options{};
};

struct ModelSpec : ModelParameters {
  DensityProfile profile = DensityProfile::embedded();
  std::string source = source_choices().name(default_source);  ///< coefficient source: a name of source_choices()
  FitSourceOptions fit{};        ///< used when source == "fit"
  bool co_rotating = default_co_rotating;  ///< the air turns with the Earth (false: at rest)
  /// How the vehicle and coefficients came from the geometry (aero.model = "geometry"), or null
  /// when they were given (aero.model = "coefficients"). A record: the model reads only the
  /// values above, so charts and margins may still move them.
  std::shared_ptr<const aero::GeometryCoupling> geometry;
};

/// Throws InputError "<where>: ..." naming the value unless the orbit's altitudes and orientation
/// lie in their registry ranges, the source and the fit's sampling are names of their tables
/// and the vehicle, coefficients and options give finite weights (model_weights).
void validate(const ModelSpec& spec, const std::string& where = "ModelSpec");
/// A copy with registry parameters set as chart axes set them: each (name, value) checked
/// against its range first (InputError naming `where`), then set in the registry's order, and
/// the result's weights checked.
ModelSpec with_values(const ModelSpec& spec, const std::vector<std::pair<std::string, double>>& values,
                      const std::string& where = "ModelSpec.with_values");

/// The orbit of the spec's altitudes and orientation.
Orbit spec_orbit(const ModelSpec& spec);
/// The coefficient source named `source` (a name of source_choices(); InputError naming `where`
/// otherwise) over `orbit` and `profile`; `fit` is used by "fit" only.
std::shared_ptr<const CoefficientSource> make_source(const Orbit& orbit, const DensityProfile& profile,
                                                     const std::string& source, const FitSourceOptions& fit = {},
                                                     bool co_rotating = default_co_rotating,
                                                     const std::string& where = "coefficient source");
/// The coefficient source the spec names over its orbit (InputError for an unknown name).
std::shared_ptr<const CoefficientSource> make_source(const ModelSpec& spec);
/// The spec's pitch model (with its forcing); make_source and the spec's parameters.
PitchModel make_pitch_model(const ModelSpec& spec);

}  // namespace dipte
