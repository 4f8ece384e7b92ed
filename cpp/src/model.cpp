#include "dipte/model.hpp"

#include <cmath>

#include "dipte/errors.hpp"

namespace dipte {

void validate(const Vehicle& v) {
  require_positive(v.reference_area, "reference area S_ref [m^2]");
  require_positive(v.reference_length, "reference length l_ref [m]");
  require_positive(v.inertia, "pitch moment of inertia J [kg m^2]");
  require_positive(v.inertia_xx, "moment of inertia I_xx [kg m^2]");
  require_positive(v.inertia_zz, "moment of inertia I_zz [kg m^2]");
  // A rigid body's principal moments obey the triangle inequalities; allow rounding.
  const double slack = 1e-12 * (v.inertia + v.inertia_xx + v.inertia_zz);
  if (std::abs(v.inertia_zz - v.inertia_xx) > v.inertia + slack || v.inertia > v.inertia_xx + v.inertia_zz + slack) {
    throw InputError("inertias J = " + format_value(v.inertia) + ", I_xx = " + format_value(v.inertia_xx) +
                     ", I_zz = " + format_value(v.inertia_zz) +
                     " kg m^2 are not those of a rigid body (expected |I_zz - I_xx| <= J <= I_xx + I_zz)");
  }
}

OrbitBasis::OrbitBasis(std::shared_ptr<const CoefficientSource> source) : source_(std::move(source)) {
  if (!source_) throw InputError("pitch model: no coefficient source");
}

void OrbitBasis::evaluate(double t, double* f) const {
  const Environment env = source_->at(t);
  const Orbit& orbit = source_->orbit();
  const double e = orbit.eccentricity(), p = orbit.semi_latus_rectum();
  const double q = env.density * env.speed;
  f[P] = q * env.speed;
  f[Q_rate] = env.density_rate * env.speed + env.density * env.speed_rate;
  f[Q_squared] = q * q;
  // mu / r^3 with r = p / u, and 2 gamma from tan gamma = v / u (u = 1 + e cos nu,
  // v = e sin nu): cos 2 gamma = (u^2 - v^2) / D, sin 2 gamma = 2 u v / D, D = u^2 + v^2.
  // cos nu and sin nu once (the source's when it has them: the same bits either way).
  const bool given = !std::isnan(env.cos_true_anomaly);
  const double cos_nu = given ? env.cos_true_anomaly : std::cos(env.true_anomaly);
  const double sin_nu = given ? env.sin_true_anomaly : std::sin(env.true_anomaly);
  const double u = 1 + e * cos_nu, v = e * sin_nu;
  const double mu_r3 = earth_mu * (u / p) * (u / p) * (u / p);
  f[Q] = q;
  f[theta_paper] = forcing_acceleration_cs(Forcing::paper, e, cos_nu, sin_nu, env.true_anomaly_rate,
                                           env.true_anomaly_accel);
  if (!source_->co_rotating()) {  // still air: the formulas in nu, kept for their bits
    const double D = u * u + v * v;
    f[G] = mu_r3 * (u * u - v * v) / D;
    f[H] = mu_r3 * 2 * u * v / D;
    f[theta_kepler] = forcing_acceleration_cs(Forcing::kepler, e, cos_nu, sin_nu, env.true_anomaly_rate,
                                              env.true_anomaly_accel);
    f[Q_phi_rate] = q * velocity_direction_rate(e, env.true_anomaly, env.true_anomaly_rate);
    return;
  }
  // The air-relative flow: 2 gamma_rel from tan gamma_rel = y / x (the in-plane components
  // of v_rel), the forcing -phi_rel'', and the damping's rate relative to the turning air.
  const double x = env.flow_transverse, y = env.flow_radial, Dr = x * x + y * y;
  f[G] = mu_r3 * (x * x - y * y) / Dr;
  f[H] = mu_r3 * 2 * x * y / Dr;
  f[theta_kepler] = -env.flow_direction_accel;
  f[Q_phi_rate] = q * (env.flow_direction_rate - env.air_turn_rate);
}

namespace {

// The model's terms per unit basis function, from validated inputs: what ModelWeights names
// and what its system is made of.
struct Terms {
  double pitch_rate;         // M_q on Q [1/s per unit Q]
  double alpha_rate;         // M_adot on Q
  double alpha;              // M_a on P
  double gravity_stiffness;  // k_g on G
  double gravity_forcing;    // f_g on H
  double damping;            // d on Q (M_q + M_adot)
};

Terms model_terms(const Vehicle& vehicle, const AeroCoefficients& c, const ModelOptions& options) {
  validate(vehicle);
  require_finite(c.cmq, "C_mq");
  require_finite(c.cmadot, "C_madot");
  require_finite(c.cma, "C_ma");
  require_positive(options.density_scale, "density scale");
  const double l = vehicle.reference_length;
  const double as = area_factor(vehicle) * options.density_scale;
  const double sigma = options.gravity_gradient ? vehicle.sigma() : 0.0;
  const Terms t{as * c.cmq, as * c.cmadot, aero_stiffness(vehicle, options.density_scale, c.cma),
                3 * sigma,  -1.5 * sigma,  as * c.damping_sum()};
  // Inputs each in range can still overflow a weight (J = 1e-300 kg m^2 makes A infinite, and
  // b carries d^2 / 4): the message names those inputs, not a weight's index.
  if (!std::isfinite(as) || !std::isfinite(t.alpha) || !std::isfinite(t.pitch_rate) || !std::isfinite(t.alpha_rate) ||
      !std::isfinite(0.25 * t.damping * t.damping)) {
    throw InputError("the aerodynamic weights overflow: A s = S_ref l_ref^2 s / (4 J) = " + format_value(as) +
                     " 1/kg from S_ref = " + format_value(vehicle.reference_area) + " m^2, l_ref = " +
                     format_value(l) + " m, J = " + format_value(vehicle.inertia) + " kg m^2, density scale s = " +
                     format_value(options.density_scale) + ", with C_ma = " + format_value(c.cma) + ", C_mq = " +
                     format_value(c.cmq) + ", C_madot = " + format_value(c.cmadot) +
                     " (A s C_ma and (A s (C_mq + C_madot))^2 / 4 must be finite): J too small or S_ref, l_ref, s "
                     "or a coefficient too large");
  }
  if (!std::isfinite(t.gravity_stiffness)) {
    throw InputError("sigma = (I_zz - I_xx) / J = " + format_value(sigma) + " from I_zz = " +
                     format_value(vehicle.inertia_zz) + ", I_xx = " + format_value(vehicle.inertia_xx) + ", J = " +
                     format_value(vehicle.inertia) + " kg m^2 is not finite");
  }
  return t;
}

// The system's weights (a chart cell's whole need: built without ModelWeights' other rows,
// which cost a chart cell as much again).
Weights system_of(const Terms& t, const ModelOptions& options) {
  using B = OrbitBasis;
  Weights s;
  s.damping[B::Q] = t.damping;
  s.damping_rate[B::Q_rate] = t.damping;
  s.stiffness[B::P] = t.alpha;
  s.stiffness[B::G] = t.gravity_stiffness;
  if (options.forcing != Forcing::none) {
    s.forcing[options.forcing == Forcing::kepler ? B::theta_kepler : B::theta_paper] = 1;
    s.forcing[B::H] = t.gravity_forcing;
    if (options.rate_coupling) s.forcing[B::Q_phi_rate] = t.pitch_rate;
  }
  return s;
}

}  // namespace

Weights system_weights(const Vehicle& vehicle, const AeroCoefficients& c, const ModelOptions& options) {
  return system_of(model_terms(vehicle, c, options), options);
}

ModelWeights model_weights(const Vehicle& vehicle, const AeroCoefficients& c, const ModelOptions& options) {
  const Terms t = model_terms(vehicle, c, options);
  using B = OrbitBasis;
  ModelWeights m;
  m.pitch_rate_moment[B::Q] = t.pitch_rate;
  m.alpha_rate_moment[B::Q] = t.alpha_rate;
  m.alpha_moment[B::P] = t.alpha;
  m.gravity_stiffness[B::G] = t.gravity_stiffness;
  m.gravity_forcing[B::H] = t.gravity_forcing;
  m.system = system_of(t, options);
  return m;
}

PitchModel::PitchModel(std::shared_ptr<const CoefficientSource> source, Vehicle vehicle,
                       AeroCoefficients coefficients, ModelOptions options)
    : basis_(std::make_shared<OrbitBasis>(std::move(source))), vehicle_(vehicle), coefficients_(coefficients),
      options_(options), weights_(model_weights(vehicle, coefficients, options)),
      system_(std::make_shared<AffineSystem>(basis_, weights_.system)) {}

double area_factor(const Vehicle& v) {
  const double l = v.reference_length;
  return v.reference_area * l * l / (4 * v.inertia);
}

double aero_stiffness(const Vehicle& v, double density_scale, double cma) {
  return 2 * (area_factor(v) * density_scale) * cma / v.reference_length;
}

double PitchModel::area_factor() const { return dipte::area_factor(vehicle_); }

PitchCoefficients PitchModel::at(double t) const {
  double f[OrbitBasis::count];
  basis_->evaluate(t, f);
  const int n = OrbitBasis::count;
  const Weights& s = weights_.system;
  PitchCoefficients c;
  c.pitch_rate_moment = weighted_sum(weights_.pitch_rate_moment, f, n);
  c.alpha_rate_moment = weighted_sum(weights_.alpha_rate_moment, f, n);
  c.alpha_moment = weighted_sum(weights_.alpha_moment, f, n);
  c.gravity_stiffness = weighted_sum(weights_.gravity_stiffness, f, n);
  c.gravity_forcing = options_.forcing == Forcing::none ? 0.0 : weighted_sum(weights_.gravity_forcing, f, n);
  c.damping = weighted_sum(s.damping, f, n);
  c.damping_rate = weighted_sum(s.damping_rate, f, n);
  c.stiffness = weighted_sum(s.stiffness, f, n);
  c.hill = weighted_sum(system_->hill_weights(), f, basis_->hill_size());
  c.forcing = weighted_sum(s.forcing, f, n);
  return c;
}

PitchCoefficientArrays PitchModel::at_times(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  const Eigen::Index n = t.size();
  PitchCoefficientArrays a;
  Eigen::ArrayXd* arrays[] = {&a.pitch_rate_moment, &a.alpha_rate_moment, &a.alpha_moment, &a.gravity_stiffness,
                              &a.gravity_forcing,   &a.damping,           &a.damping_rate, &a.stiffness,
                              &a.hill,              &a.forcing};
  for (Eigen::ArrayXd* x : arrays) x->resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const PitchCoefficients c = at(t[i]);
    const double values[] = {c.pitch_rate_moment, c.alpha_rate_moment, c.alpha_moment, c.gravity_stiffness,
                             c.gravity_forcing,   c.damping,           c.damping_rate, c.stiffness,
                             c.hill,              c.forcing};
    for (int k = 0; k < 10; ++k) (*arrays[k])[i] = values[k];
  }
  return a;
}

}  // namespace dipte
