#pragma once
// One-line descriptions of the engine's results and inputs, for logs and for Python's repr():
// the class name and the few numbers that identify the object, with their units, and the sizes
// of its arrays rather than their contents ("PitchHistory(401 points, t 0 to 11205.712986608496 s,
// max |alpha| 0.02 rad, 2901 steps)"), numbers as messages show them (format_value). Each is
// under about 200 characters.
#include <string>

namespace dipte {
struct AxisConfig;
struct BasisFit;
struct BasisOptions;
class CoefficientSource;
struct DipteChartSpec;
struct Environment;
struct LyapunovCoefficients;
struct MathieuChartSpec;
struct MissionOptions;
class PeriodicSystem;
struct SweepOptions;
struct UqOptions;
class BasisSeries;
struct Continuation;
struct ContinuationPoint;
struct ElementRates;
struct FittedQuantity;
struct IntegratorStats;
struct LyapunovReduction;
struct MissionElements;
struct MissionResult;
struct OrbitSamples;
struct OrbitState;
struct OrbitStates;
struct PitchCoefficientArrays;
struct PitchHistory;
struct PitchSummary;
class PeriodicSpline;
struct ResidualStats;
struct RollYawChart;
struct RollYawSpectrum;

/// "0.042 kg m^2": the value as messages show it (format_value) and its unit ("" or "-": none).
std::string with_unit(double value, const std::string& unit);

std::string describe(const AxisConfig& axis);
std::string describe(const BasisFit& fit);
std::string describe(const BasisOptions& options);
std::string describe(const DipteChartSpec& spec);
std::string describe(const Environment& environment);
std::string describe(const LyapunovCoefficients& coefficients);
std::string describe(const MathieuChartSpec& spec);
std::string describe(const MissionOptions& options);
std::string describe(const SweepOptions& options);
std::string describe(const UqOptions& options);
/// "(Mathieu a = 2.5, q = 0.75, T = 3.14159 s)": what follows the class name, which the caller
/// knows (a Python subclass's, say).
std::string describe_fields(const PeriodicSystem& system);
std::string describe_fields(const CoefficientSource& source);
std::string describe(const BasisSeries& series);
std::string describe(const Continuation& continuation);
std::string describe(const ContinuationPoint& point);
std::string describe(const ElementRates& rates);
std::string describe(const FittedQuantity& quantity);
std::string describe(const IntegratorStats& stats);
std::string describe(const LyapunovReduction& reduction);
std::string describe(const MissionElements& elements);
std::string describe(const MissionResult& result);
std::string describe(const OrbitSamples& samples);
std::string describe(const OrbitState& state);
std::string describe(const OrbitStates& states);
std::string describe(const PitchCoefficientArrays& arrays);
std::string describe(const PitchHistory& history);
std::string describe(const PitchSummary& summary);
std::string describe(const PeriodicSpline& spline);
std::string describe(const ResidualStats& stats);
std::string describe(const RollYawChart& chart);
std::string describe(const RollYawSpectrum& spectrum);

namespace aero {
struct AeroCurve;
struct AeroOptions;
struct Box;
struct CouplingOptions;
struct FlowConditions;
struct GasSurface;
struct MassPart;
struct Plate;
struct RearPanels;
struct AeroPoint;
struct FlowPoint;
struct GeometryVehicle;
struct MassProperties;
struct OrbitAeroSample;
class PanelAero;
class TriangleMesh;
struct Trim;

std::string describe(const AeroCurve& curve);
std::string describe(const AeroOptions& options);
std::string describe(const Box& box);
std::string describe(const CouplingOptions& options);
std::string describe(const FlowConditions& flow);
std::string describe(const GasSurface& surface);
std::string describe(const MassPart& part);
std::string describe(const Plate& plate);
std::string describe(const RearPanels& panels);
std::string describe(const AeroPoint& point);
std::string describe(const FlowPoint& point);
std::string describe(const GeometryVehicle& vehicle);
std::string describe(const MassProperties& mass);
std::string describe(const OrbitAeroSample& sample);
std::string describe(const PanelAero& aero);
std::string describe(const TriangleMesh& mesh);
std::string describe(const Trim& trim);
}  // namespace aero
}  // namespace dipte
