#include "dipte/roll_yaw.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <chrono>
#include <limits>
#include <memory>
#include <vector>

#include <omp.h>

#include <Eigen/Eigenvalues>

#include "detail/cvode.hpp"
#include "detail/error_box.hpp"
#include "detail/periodic_motion_grid.hpp"
#include "detail/roll_yaw_reference.hpp"
#include "dipte/errors.hpp"
#include "dipte/parameters.hpp"

namespace dipte {

DIPTE_CHOICE_TABLE(RollYawReference, roll_yaw_reference_choices, "roll_yaw_reference", "roll-yaw reference",
                   {RollYawReference::periodic_motion, "periodic_motion", "the forced periodic pitch motion (needs the kepler forcing)"},
                   {RollYawReference::alpha_zero, "alpha_zero", "alpha = 0: a comparison only"})

RollYawReference parse_roll_yaw_reference(const std::string& name) { return roll_yaw_reference_choices().parse(name); }

std::string to_string(RollYawReference r) { return roll_yaw_reference_choices().name(r); }

std::string reference_label(RollYawReference r) {
  return r == RollYawReference::periodic_motion ? "periodic motion" : "alpha = 0";
}

DIPTE_CHOICE_TABLE(RollYawClass, roll_yaw_class_choices, "roll_yaw_class", "roll-yaw class",
                   {RollYawClass::stable, "stable", "four distinct multipliers on the unit circle"},
                   {RollYawClass::neutral, "neutral", "+1 or -1 repeated, none outside the circle"},
                   {RollYawClass::unstable, "unstable", "a multiplier outside the unit circle"},
                   {RollYawClass::asymptotically_stable, "asymptotically_stable", "every multiplier inside the unit circle"},
                   {RollYawClass::boundary, "boundary", "on the unit circle within the tolerance, undecided"})

std::string to_string(RollYawClass c) { return roll_yaw_class_choices().name(c); }

RollYawTerms roll_yaw_terms(const Vehicle& v, const AeroCoefficients& c, const ModelOptions& options) {
  try {
    validate(v);
  } catch (const InputError& e) {
    throw InputError(std::string("roll-yaw model: vehicle.inertia_kg_m2 = ") + format_value(v.inertia) +
                     ", vehicle.inertia_xx_kg_m2 = " + format_value(v.inertia_xx) +
                     ", vehicle.inertia_zz_kg_m2 = " + format_value(v.inertia_zz) + ": " + e.what());
  }
  const std::pair<const char*, double> lateral[] = {{"clbeta", c.clbeta}, {"cnbeta", c.cnbeta}, {"clp", c.clp},
                                                    {"clr", c.clr},       {"cnp", c.cnp},       {"cnr", c.cnr}};
  for (const auto& [name, value] : lateral) {
    if (!std::isfinite(value)) {
      throw InputError(std::string("roll-yaw model: coefficients.") + name + " = " + format_value(value) +
                       " is not finite (expected a finite lateral derivative)");
    }
  }
  require_positive(options.density_scale, "density scale");
  const double S = v.reference_area, l = v.reference_length, s = options.density_scale;
  const double Ixx = v.inertia_xx, Iyy = v.inertia, Izz = v.inertia_zz;
  const bool gg = options.gravity_gradient;
  // L = Q S l (C_lbeta beta + C_lp p^ + C_lr r^), Q = rho V^2 / 2, p^ = omega_x l / (2 V):
  // L / I_xx = (S l s / (2 I_xx)) C_lbeta rho V^2 beta + (S l^2 s / (4 I_xx)) rho V (C_lp omega_x + C_lr omega_z).
  const double beta_x = S * l * s / (2 * Ixx), rate_x = S * l * l * s / (4 * Ixx);
  const double beta_z = S * l * s / (2 * Izz), rate_z = S * l * l * s / (4 * Izz);
  const RollYawTerms t{(Iyy - Izz) / Ixx,
                       (Iyy - Ixx) / Izz,
                       gg ? 3 * (Izz - Iyy) / Ixx : 0.0,
                       gg ? 3 * (Iyy - Ixx) / Izz : 0.0,
                       beta_x * c.clbeta,
                       rate_x * c.clp,
                       rate_x * c.clr,
                       beta_z * c.cnbeta,
                       rate_z * c.cnp,
                       rate_z * c.cnr};
  const double all[] = {t.k_roll, t.k_yaw, t.roll_beta, t.roll_p, t.roll_r, t.yaw_beta, t.yaw_p, t.yaw_r};
  for (double x : all) {
    if (!std::isfinite(x)) {
      throw InputError("roll-yaw model: a term overflows from S_ref = " + format_value(S) + " m^2, l_ref = " +
                       format_value(l) + " m, I_xx = " + format_value(Ixx) + ", I_yy = " + format_value(Iyy) +
                       ", I_zz = " + format_value(Izz) + " kg m^2, density scale " + format_value(s) +
                       " and the lateral derivatives (I_xx or I_zz too small, or a derivative too large)");
    }
  }
  return t;
}

Eigen::Matrix4d roll_yaw_matrix(const RollYawTerms& t, const RollYawState& x) {
  using B = OrbitBasis;
  const double* f = x.basis;
  // The reference frame turns at Theta about +h: the flow direction's rate plus the pitch rate.
  const double theta = x.flow_rate + x.alpha_rate;
  const double theta_rate = -f[B::theta_kepler] + x.alpha_accel;  // phi_rel'' + alpha''
  const double theta_air = theta - x.air_turn_rate;               // relative to the turning air
  // Gravity gradient with delta = alpha - gamma_rel the body x axis below the local horizontal:
  // mu/r^3 = |(G, H)|, (mu/r^3) cos 2 delta = G cos 2 alpha + H sin 2 alpha,
  // (mu/r^3) sin 2 delta = G sin 2 alpha - H cos 2 alpha.
  const double mu_r3 = std::hypot(f[B::G], f[B::H]);
  const double c2a = std::cos(2 * x.alpha), s2a = std::sin(2 * x.alpha);
  const double mc2 = f[B::G] * c2a + f[B::H] * s2a, ms2 = f[B::G] * s2a - f[B::H] * c2a;
  // Sideslip beta = -(sin alpha phi + cos alpha psi); the aerodynamic rates relative to the air:
  // p = phi' - theta_air psi, r = psi' + theta_air phi.
  const double sa = std::sin(x.alpha), ca = std::cos(x.alpha);
  const double P = f[B::P], Q = f[B::Q];
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 2) = 1, A(1, 3) = 1;
  A(2, 0) = -t.k_roll * theta * theta + 0.5 * t.gravity_roll * (mu_r3 + mc2) - t.roll_beta * P * sa +
            t.roll_r * Q * theta_air;
  A(2, 1) = theta_rate - 0.5 * t.gravity_roll * ms2 - t.roll_beta * P * ca - t.roll_p * Q * theta_air;
  A(2, 2) = t.roll_p * Q;
  A(2, 3) = (1 - t.k_roll) * theta + t.roll_r * Q;
  A(3, 0) = -theta_rate + 0.5 * t.gravity_yaw * ms2 - t.yaw_beta * P * sa + t.yaw_r * Q * theta_air;
  A(3, 1) = -t.k_yaw * theta * theta - 0.5 * t.gravity_yaw * (mu_r3 - mc2) - t.yaw_beta * P * ca -
            t.yaw_p * Q * theta_air;
  A(3, 2) = -(1 - t.k_yaw) * theta + t.yaw_p * Q;
  A(3, 3) = t.yaw_r * Q;
  return A;
}

// The characteristic polynomial lambda^4 - c1 lambda^3 + c2 lambda^2 - c3 lambda + c4.
std::array<double, 4> roll_yaw_invariants(const Eigen::Matrix4d& M) {
  double c2 = 0, c3 = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) c2 += M(i, i) * M(j, j) - M(i, j) * M(j, i);
  }
  for (int skip = 0; skip < 4; ++skip) {
    Eigen::Matrix3d m;
    for (int i = 0, a = 0; i < 4; ++i) {
      if (i == skip) continue;
      for (int j = 0, b = 0; j < 4; ++j) {
        if (j == skip) continue;
        m(a, b++) = M(i, j);
      }
      ++a;
    }
    c3 += m.determinant();
  }
  return {M.trace(), c2, c3, M.determinant()};
}

RollYawSpectrum roll_yaw_spectrum(const Eigen::Matrix4d& M, double error_estimate, double boundary_tolerance,
                                  double invariant_error) {
  if (!M.allFinite()) throw SolverError("roll-yaw monodromy is not finite");
  require_positive(boundary_tolerance, "boundary tolerance");
  if (!(error_estimate >= 0) || !std::isfinite(error_estimate)) {
    throw InputError("roll-yaw error estimate must be finite and >= 0, got " + format_value(error_estimate));
  }
  RollYawSpectrum s;
  s.invariants = roll_yaw_invariants(M);
  const auto [c1, c2, c3, c4] = s.invariants;
  // An entry error e moves c_k by at most C(4, k) k ||M||^(k-1) (4 e) to first order (||E||_inf <= 4 e);
  // summed over k that is 16 e (1 + ||M||)^3: ten times it is the tolerance.
  const double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
  s.tolerance = std::max(boundary_tolerance, invariant_error >= 0 ? 10 * invariant_error
                                                                  : 160 * error_estimate * std::pow(1 + norm, 3));
  const double tau = s.tolerance;

  Eigen::EigenSolver<Eigen::Matrix4d> eig(M, false);
  std::array<std::complex<double>, 4> lambda;
  for (int i = 0; i < 4; ++i) lambda[i] = eig.eigenvalues()[i];
  std::sort(lambda.begin(), lambda.end(), [](const auto& a, const auto& b) {
    return std::abs(a) != std::abs(b) ? std::abs(a) > std::abs(b) : a.imag() > b.imag();
  });
  s.multipliers = lambda;
  s.spectral_radius = std::abs(lambda[0]);

  // A repeated +1 or -1: p(z) and p'(z) both vanish within tau. The remaining pair is then the
  // roots of lambda^2 - (c1 - 2 z) lambda + c4 (p divided by (lambda - z)^2).
  for (int z : {1, -1}) {
    const double p = 1 - c1 * z + c2 - c3 * z + c4;            // z^4 = z^2 = 1, z^3 = z
    const double dp = 4 * z - 3 * c1 + 2 * c2 * z - c3;        // 4 z^3 - 3 c1 z^2 + 2 c2 z - c3
    if (std::abs(p) <= tau && std::abs(dp) <= tau) {
      s.repeated = z;
      const double b = c1 - 2 * z, disc = b * b - 4 * c4;
      const double outer = disc < 0 ? std::sqrt(std::max(c4, 0.0))
                                    : 0.5 * (std::abs(b) + std::sqrt(disc));  // the larger root's modulus
      s.classification = outer > 1 + std::sqrt(tau) ? RollYawClass::unstable : RollYawClass::neutral;
      return s;
    }
  }

  // All four on the unit circle makes the polynomial self-reciprocal (each lambda's conjugate is
  // its reciprocal): c4 = 1 and c3 = c1. Then lambda + 1 / lambda = x solves x^2 - c1 x + (c2 - 2) = 0,
  // and the multipliers are on the circle iff both x are real and in [-2, 2], distinct when
  // the discriminant and 4 - x^2 are not zero.
  if (std::abs(c4 - 1) <= tau && std::abs(c3 - c1) <= tau) {
    const double a = 0.5 * (c1 + c3), disc = a * a - 4 * (c2 - 2);
    if (disc < -tau) {
      s.classification = RollYawClass::unstable;  // x complex: a quartet off the circle
      return s;
    }
    const double r = std::sqrt(std::max(disc, 0.0));
    const double x_max = 0.5 * std::max(std::abs(a + r), std::abs(a - r));
    if (x_max > 2 + tau) {
      s.classification = RollYawClass::unstable;  // a real pair lambda, 1 / lambda
    } else if (disc <= tau || x_max >= 2 - tau) {
      s.classification = RollYawClass::boundary;  // two pairs meet, or a pair at +-1
    } else {
      s.classification = RollYawClass::stable;
    }
    return s;
  }
  // Not self-reciprocal (damping, or C_lbeta's circulatory moment): by the moduli. A multiplier
  // near another is accurate only to the square root of the error there, and the invariants do
  // not locate it: the band is sqrt(tau) wide when two multipliers are within sqrt(tau) of each other.
  double band = tau;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      if (std::abs(lambda[i] - lambda[j]) <= 2 * std::sqrt(tau)) band = std::sqrt(tau);
    }
  }
  if (s.spectral_radius > 1 + band) {
    s.classification = RollYawClass::unstable;
  } else if (s.spectral_radius < 1 - band) {
    s.classification = RollYawClass::asymptotically_stable;
  } else {
    s.classification = RollYawClass::boundary;
  }
  return s;
}

namespace {

struct RollYawUser {
  const PitchModel* model;
  const MomentCurve* curve;
  RollYawTerms terms;
  bool periodic;
  int n;
  double f[kMaxBasis];
};

// y = (alpha, alpha', X (4 x 4, column-major), int tr A): the reference pitch beside the
// fundamental matrix, so that alpha_ref(t) is the nonlinear pitch's own at every step.
void roll_yaw_rhs(double t, const double* y, double* ydot, void* user) {
  auto* u = static_cast<RollYawUser*>(user);
  u->model->basis().evaluate(t, u->f);
  const Environment env = u->model->source().at(t);
  RollYawState x{u->f, env.flow_direction_rate, env.air_turn_rate, 0, 0, 0};
  if (u->periodic) {
    x.alpha = y[0], x.alpha_rate = y[1];
    x.alpha_accel = nonlinear_acceleration_from_basis(*u->model, u->curve, u->f, y[0], y[1]).total();
  }
  ydot[0] = x.alpha_rate, ydot[1] = x.alpha_accel;
  const Eigen::Matrix4d A = roll_yaw_matrix(u->terms, x);
  Eigen::Map<const Eigen::Matrix4d> X(y + 2);
  Eigen::Map<Eigen::Matrix4d> dX(ydot + 2);
  dX.noalias() = A * X;
  ydot[18] = A.trace();
}

struct Monodromy {
  Eigen::Matrix4d M;
  double trace_integral;
  IntegratorStats stats;
};

Monodromy integrate(RollYawUser& user, double alpha0, double rate0, double period, const IntegratorOptions& o) {
  detail::Cvode cvode(19, o, &roll_yaw_rhs, &user);
  double y[19] = {alpha0, rate0};
  Eigen::Map<Eigen::Matrix4d>(y + 2).setIdentity();
  y[18] = 0;
  cvode.reset(0, y);
  cvode.advance(period, y);
  return {Eigen::Map<Eigen::Matrix4d>(y + 2), y[18], cvode.stats()};
}

}  // namespace

namespace detail {

RollYawResult roll_yaw_reference(const PitchModel& model, const std::optional<MomentCurve>& curve,
                                 const RollYawOptions& o, const PeriodicMotionGrid* motion_grid) {
  RollYawResult r;
  r.reference = o.reference;
  r.period = model.period();
  r.reference_converged = true;
  r.reference_alpha0 = r.reference_alpha_rate0 = r.reference_max_abs_alpha = 0;
  if (o.reference != RollYawReference::periodic_motion) return r;
  if (model.forcing() != Forcing::kepler) {
    throw InputError("roll-yaw about the periodic motion needs the kepler forcing, got forcing '" +
                     to_string(model.forcing()) + "' (use the reference alpha_zero)");
  }
  const PeriodicMotion motion =
      motion_grid != nullptr ? periodic_motion(*motion_grid, model, curve, o.motion, false)
                             : periodic_motion(model, curve, o.motion);
  r.reference_converged = motion.converged;
  if (!motion.converged) {
    throw ConvergenceError("roll-yaw: no periodic pitch motion found near alpha = 0 (Newton residual " +
                           format_value(motion.residual) + " rad after " + std::to_string(motion.iterations) +
                           " iterations): the vehicle does not librate about the flow; the reference "
                           "alpha_zero is a comparison only");
  }
  r.reference_alpha0 = motion.alpha0, r.reference_alpha_rate0 = motion.alpha_rate0;
  r.reference_max_abs_alpha = motion.max_abs_alpha;
  return r;
}

}  // namespace detail

RollYawResult roll_yaw_floquet(const PitchModel& model, const std::optional<MomentCurve>& curve,
                               const RollYawOptions& o) {
  if (o.path == SweepPath::fast) return roll_yaw_floquet_fast(model, curve, o);
  validate(o.integrator);
  require_positive(o.boundary_tolerance, "boundary tolerance");
  RollYawUser user{&model, curve ? &*curve : nullptr,
                   roll_yaw_terms(model.vehicle(), model.coefficients(), model.options()),
                   o.reference == RollYawReference::periodic_motion, model.basis().size(), {}};
  RollYawResult r = detail::roll_yaw_reference(model, curve, o);
  r.path = SweepPath::cvode;
  const Monodromy tight = integrate(user, r.reference_alpha0, r.reference_alpha_rate0, r.period, o.integrator);
  IntegratorOptions loose = o.integrator;
  loose.rtol *= 100, loose.atol *= 100;
  const Monodromy coarse = integrate(user, r.reference_alpha0, r.reference_alpha_rate0, r.period, loose);
  r.monodromy = tight.M;
  r.stats = tight.stats;
  r.damping_integral = tight.trace_integral;
  // Rates in rad per T / (2 pi): the entries dimensionless and of one scale, so that an entry
  // error and ||M|| bound the invariants' error (a similarity: the same invariants).
  const Eigen::Vector4d unit(1, 1, 2 * pi / r.period, 2 * pi / r.period);
  auto scaled = [&](const Eigen::Matrix4d& M) {
    return Eigen::Matrix4d(unit.cwiseInverse().asDiagonal() * M * unit.asDiagonal());
  };
  const Eigen::Matrix4d Ms = scaled(tight.M);
  r.error_estimate = (Ms - scaled(coarse.M)).cwiseAbs().maxCoeff();
  r.det_error = std::abs(tight.M.determinant() / std::exp(tight.trace_integral) - 1);
  const Eigen::Matrix4d Ms_loose = scaled(coarse.M);
  const auto c = roll_yaw_invariants(Ms), c_loose = roll_yaw_invariants(Ms_loose);
  r.invariant_error = 0;
  for (int k = 0; k < 4; ++k) r.invariant_error = std::max(r.invariant_error, std::abs(c[k] - c_loose[k]));
  r.spectrum = roll_yaw_spectrum(Ms, r.error_estimate, o.boundary_tolerance, r.invariant_error);
  return r;
}

RollYawChart roll_yaw_chart(const ModelSpec& spec, const std::vector<SweepAxis>& axes,
                            const std::optional<MomentCurve>& curve, const RollYawOptions& o, const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (axes.empty()) throw InputError("roll-yaw chart: no axes");
  if (o.threads < 0) throw InputError("roll-yaw chart: threads must be >= 0 (0: all), got " + std::to_string(o.threads));
  std::vector<const Parameter*> pars;
  std::size_t cells = 1;
  for (const SweepAxis& a : axes) {
    const Parameter& p = model_parameter(a.name);
    if (a.values.empty()) throw InputError("roll-yaw chart: axis '" + a.name + "' has no values");
    for (double x : a.values) p.check(x, "roll-yaw chart axis");
    for (const Parameter* q : pars) {
      if (q == &p) throw InputError("roll-yaw chart: axis '" + a.name + "' given twice");
    }
    pars.push_back(&p);
    cells *= a.values.size();
  }
  RollYawChart chart;
  chart.axes = axes, chart.reference = o.reference, chart.path = o.path;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  chart.classes.assign(cells, -1), chart.spectral_radius.assign(cells, nan), chart.error_estimate.assign(cells, nan);
  std::vector<long> steps(cells, 0);
  const int threads = o.threads == 0 ? omp_get_max_threads() : o.threads;
  detail::ErrorBox box;
  std::atomic<std::size_t> done{0};
  bool cancelled = false;
  auto last = std::chrono::steady_clock::now();
  bool first = true;  // progress after the first cell, then about every 0.2 s
  // The cell's spec: its index on each axis, the last axis the fastest; parameters set in the
  // registry's order.
  auto spec_of = [&](std::size_t cell) {
    ModelSpec s = spec;
    std::vector<std::size_t> index(axes.size());
    std::size_t rest = cell;
    for (std::size_t k = axes.size(); k-- > 0;) index[k] = rest % axes[k].values.size(), rest /= axes[k].values.size();
    for (const Parameter& p : model_parameters()) {
      for (std::size_t k = 0; k < axes.size(); ++k) {
        if (pars[k] == &p) p.set(s, axes[k].values[index[k]]);
      }
    }
    return s;
  };
  // On the fast path, where no axis re-tabulates (the cells share the orbit and the
  // atmosphere), one step grid and one table of the functions of time for the chart, designed
  // before the cells from a density that bounds each cell's (the pitch chart's rule): the
  // orbit and atmosphere evaluations were most of a cell's cost. The same grid whatever the
  // thread count or the cell order.
  const bool shared = o.path == SweepPath::fast &&
                      std::none_of(pars.begin(), pars.end(), [](const Parameter* p) { return p->retabulates; });
  std::vector<PitchModel> models;
  std::shared_ptr<const detail::RollYawFastGrid> grid;
  if (shared) {
    models.reserve(cells);
    for (std::size_t cell = 0; cell < cells; ++cell) models.push_back(make_pitch_model(spec_of(cell)));
    grid = detail::roll_yaw_fast_grid(models, curve, o);
  }
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    const auto worker_scope = box.stop_others();
#pragma omp for schedule(dynamic, 1)
    for (long long cell = 0; cell < static_cast<long long>(cells); ++cell) {
      if (box.stop.load(std::memory_order_relaxed)) continue;
      try {
        check_interrupt("roll-yaw chart");
        try {
          const RollYawResult r = grid ? detail::roll_yaw_floquet_fast(*grid, models[cell], curve, o)
                                       : roll_yaw_floquet(make_pitch_model(spec_of(static_cast<std::size_t>(cell))), curve, o);
          chart.classes[cell] = static_cast<int>(r.spectrum.classification);
          chart.spectral_radius[cell] = r.spectrum.spectral_radius;
          chart.error_estimate[cell] = r.error_estimate;
          steps[cell] = r.steps;
        } catch (const ConvergenceError&) {
          // no periodic reference: -1 and NaN, as allocated
        }
      } catch (...) {
        box.capture();
      }
      ++done;
      if (omp_get_thread_num() == 0 && progress) {
        try {
          const auto now = std::chrono::steady_clock::now();
          if (first || now - last >= std::chrono::milliseconds(200)) {
            last = now, first = false;
            if (!progress(done.load(), cells)) cancelled = true, box.stop = true;
          }
        } catch (...) {
          box.capture();
        }
      }
    }
  }
  box.rethrow();
  if (cancelled) {
    throw Cancelled("roll-yaw chart cancelled after " + std::to_string(done.load()) + " of " + std::to_string(cells) +
                    " cells");
  }
  for (long n : steps) chart.steps_per_period = std::max(chart.steps_per_period, n);
  chart.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return chart;
}

}  // namespace dipte
