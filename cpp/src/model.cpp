#include "dipte/model.hpp"

#include "dipte/errors.hpp"

namespace dipte {

PitchModel::PitchModel(std::shared_ptr<const CoefficientSource> source, Vehicle vehicle,
                       AeroCoefficients coefficients, Forcing forcing, bool rate_coupling)
    : source_(std::move(source)), vehicle_(vehicle), coefficients_(coefficients),
      forcing_(forcing), rate_coupling_(rate_coupling) {
  if (!source_) throw InputError("pitch model: no coefficient source");
  require_positive(vehicle_.reference_area, "reference area S_ref [m^2]");
  require_positive(vehicle_.reference_length, "reference length l_ref [m]");
  require_positive(vehicle_.inertia, "moment of inertia J [kg m^2]");
  require_finite(coefficients_.cmq, "C_mq");
  require_finite(coefficients_.cmadot, "C_madot");
  require_finite(coefficients_.cma, "C_ma");
  area_factor_ = vehicle_.reference_area * vehicle_.reference_length *
                 vehicle_.reference_length / (4 * vehicle_.inertia);
}

PitchCoefficients PitchModel::at(double t) const {
  const Environment env = source_->at(t);
  const double A = area_factor_;
  const double rho_v = env.density * env.speed;
  const double rho_v_rate = env.density_rate * env.speed + env.density * env.speed_rate;
  PitchCoefficients c;
  c.pitch_rate_moment = A * coefficients_.cmq * rho_v;
  c.alpha_rate_moment = A * coefficients_.cmadot * rho_v;
  c.damping = c.pitch_rate_moment + c.alpha_rate_moment;
  c.damping_rate = A * coefficients_.damping_sum() * rho_v_rate;
  c.stiffness = 2 * A * coefficients_.cma / vehicle_.reference_length * rho_v * env.speed;
  c.alpha_moment = c.stiffness;
  c.hill = -c.stiffness + 0.5 * c.damping_rate - 0.25 * c.damping * c.damping;
  const double e = source_->orbit().eccentricity();
  c.forcing = forcing_acceleration(forcing_, e, env.true_anomaly, env.true_anomaly_rate,
                                   env.true_anomaly_accel);
  if (rate_coupling_ && forcing_ != Forcing::none) {
    c.forcing += c.pitch_rate_moment *
                 velocity_direction_rate(e, env.true_anomaly, env.true_anomaly_rate);
  }
  return c;
}

}  // namespace dipte

namespace dipte {

PitchCoefficientArrays PitchModel::at_times(const Eigen::Ref<const Eigen::ArrayXd>& t) const {
  const Eigen::Index n = t.size();
  PitchCoefficientArrays a;
  for (Eigen::ArrayXd* x : {&a.pitch_rate_moment, &a.alpha_rate_moment, &a.alpha_moment, &a.damping,
                            &a.damping_rate, &a.stiffness, &a.hill, &a.forcing}) {
    x->resize(n);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const PitchCoefficients c = at(t[i]);
    a.pitch_rate_moment[i] = c.pitch_rate_moment;
    a.alpha_rate_moment[i] = c.alpha_rate_moment;
    a.alpha_moment[i] = c.alpha_moment;
    a.damping[i] = c.damping;
    a.damping_rate[i] = c.damping_rate;
    a.stiffness[i] = c.stiffness;
    a.hill[i] = c.hill;
    a.forcing[i] = c.forcing;
  }
  return a;
}

}  // namespace dipte
