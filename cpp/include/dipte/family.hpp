#pragma once
/// A family of affine periodic systems indexed by named parameters: what a chart sweeps and
/// a stability margin searches. The DiPTE family takes its parameters from the registry
/// (parameters.hpp); the Mathieu family has a and q; any other periodic system is charted
/// over scale factors of its damping and stiffness.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dipte/chart_input.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/periodic_system.hpp"

namespace dipte {

class SystemFamily {
 public:
  virtual ~SystemFamily() = default;
  /// The parameters, in a fixed order, and their base values (the design point).
  virtual std::vector<std::string> parameter_names() const = 0;
  virtual std::vector<double> base_values() const = 0;
  /// Throws InputError naming `where` unless `value` is valid for parameter i.
  virtual void check(int i, double value, const std::string& where) const = 0;
  /// Whether parameter i changes the basis functions (a new tabulation).
  virtual bool retabulates(int i) const = 0;
  /// The basis and the weights at these values, one per parameter: NaN keeps the design
  /// value (and whatever the values set imply, e.g. the inertias that scale with J). Values
  /// are applied in the family's parameter order, so dependent ones compose the same way
  /// in every cell. Only the re-tabulating values matter to the basis.
  virtual std::shared_ptr<const BasisFunctions> basis(const std::vector<double>& values) const = 0;
  virtual Weights weights(const std::vector<double>& values) const = 0;
  /// All NaN: the design point.
  std::vector<double> unset() const;
  /// Every input that defines the family, typed (chart metadata).
  virtual std::vector<ChartInput> inputs() const = 0;
  /// "dipte", "mathieu" or "system".
  virtual std::string kind() const = 0;
  /// Index of a parameter name; InputError listing the valid names otherwise.
  int index(const std::string& name) const;
  /// The system at these values.
  AffineSystem system(const std::vector<double>& values) const;
};

/// The DiPTE model (every registry parameter), homogeneous (forcing plays no part in Floquet).
class DipteFamily final : public SystemFamily {
 public:
  explicit DipteFamily(ModelSpec spec);
  /// The family of one model's source: orbit parameters cannot vary (InputError if asked).
  explicit DipteFamily(const PitchModel& model);
  std::vector<std::string> parameter_names() const override;
  std::vector<double> base_values() const override;
  void check(int i, double value, const std::string& where) const override;
  bool retabulates(int i) const override;
  std::shared_ptr<const BasisFunctions> basis(const std::vector<double>& values) const override;
  Weights weights(const std::vector<double>& values) const override;
  std::vector<ChartInput> inputs() const override;
  std::string kind() const override { return "dipte"; }
  /// The parameters at these values.
  ModelParameters parameters_at(const std::vector<double>& values) const;
  const ModelSpec& spec() const { return spec_; }

 private:
  ModelSpec spec_;
  std::vector<double> base_;                     // the registry's values at spec_
  std::shared_ptr<const BasisFunctions> fixed_;  // set when built from a model
};

/// The geometric parameters a chart may sweep with aero.model = "geometry" (docs/aero.md):
/// "com_offset_x_m" [m], "hinge_angle_deg" [deg], "energy_accommodation" [-].
const std::vector<std::string>& geometry_parameter_names();

/// The DiPTE family of a spec with a geometry (spec.geometry set): every registry parameter, then
/// the geometric ones. A cell that sets a geometric value recomputes C_ma, C_mq and the inertias
/// from the geometry at the perigee flow (aero::geometry_point, once per distinct geometric
/// values), then applies the registry values it sets on top, as DipteFamily does.
class GeometryFamily final : public SystemFamily {
 public:
  /// InputError unless spec.geometry is set.
  explicit GeometryFamily(ModelSpec spec);
  ~GeometryFamily() override;
  std::vector<std::string> parameter_names() const override;
  std::vector<double> base_values() const override;
  void check(int i, double value, const std::string& where) const override;
  bool retabulates(int i) const override;
  std::shared_ptr<const BasisFunctions> basis(const std::vector<double>& values) const override;
  Weights weights(const std::vector<double>& values) const override;
  std::vector<ChartInput> inputs() const override { return dipte_.inputs(); }
  std::string kind() const override { return "dipte"; }
  /// The registry's parameters at these values (the geometric ones applied first).
  ModelParameters parameters_at(const std::vector<double>& values) const;

 private:
  struct Cache;
  DipteFamily dipte_;
  int first_;  // index of the first geometric parameter
  std::unique_ptr<Cache> cache_;
};

/// x'' + (a - 2 q cos 2t) x = 0: b = a f_0 + q f_1 with f_0 = 1, f_1 = -2 cos 2t; T = pi.
class MathieuFamily final : public SystemFamily {
 public:
  MathieuFamily(double a = 0, double q = 0);
  std::vector<std::string> parameter_names() const override { return {"a", "q"}; }
  std::vector<double> base_values() const override { return {a_, q_}; }
  void check(int i, double value, const std::string& where) const override;
  bool retabulates(int) const override { return false; }
  std::shared_ptr<const BasisFunctions> basis(const std::vector<double>&) const override { return basis_; }
  Weights weights(const std::vector<double>& values) const override;
  std::vector<ChartInput> inputs() const override;
  std::string kind() const override { return "mathieu"; }

 private:
  double a_, q_;
  std::shared_ptr<const BasisFunctions> basis_;
};

/// Any periodic system with its stiffness and damping scaled: k -> s_k k, d -> s_d d, so
/// b = -s_k k + (s_d / 2) d' - (s_d^2 / 4) d^2 over the basis {k, d', d^2, d}. Parameters
/// "stiffness_scale" and "damping_scale" (base 1 and 1: the system itself).
class ScaledFamily final : public SystemFamily {
 public:
  explicit ScaledFamily(std::shared_ptr<const PeriodicSystem> system);
  std::vector<std::string> parameter_names() const override { return {"stiffness_scale", "damping_scale"}; }
  std::vector<double> base_values() const override { return {1, 1}; }
  void check(int i, double value, const std::string& where) const override;
  bool retabulates(int) const override { return false; }
  std::shared_ptr<const BasisFunctions> basis(const std::vector<double>&) const override { return basis_; }
  Weights weights(const std::vector<double>& values) const override;
  std::vector<ChartInput> inputs() const override;
  std::string kind() const override { return "system"; }

 private:
  std::shared_ptr<const BasisFunctions> basis_;
};

/// The basis {k, d', d^2, d} of any periodic system (hill_size 3, floquet_size 4), and
/// the weights that give back the system itself: the fast path's view of a system that is
/// not affine already.
std::shared_ptr<const BasisFunctions> system_basis(std::shared_ptr<const PeriodicSystem> system);
Weights unit_system_weights();

}  // namespace dipte
