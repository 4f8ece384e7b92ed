#include "dipte/aero/panel_aero.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <unordered_map>

#include <omp.h>

#include "detail/error_box.hpp"
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/orbit.hpp"

namespace dipte::aero {

void validate(const AeroOptions& options) {
  require_positive(options.reference_area, "reference area S [m^2]");
  require_positive(options.reference_length, "reference length l [m]");
  if (!options.center_of_mass.allFinite()) throw InputError("centre of mass [m] must be finite");
  validate(options.surface);
  validate(options.flow);
}

PanelAero::PanelAero(TriangleMesh mesh, AeroOptions options)
    : mesh_(std::move(mesh)), options_(std::move(options)), law_(options_.surface, options_.flow) {
  validate(options_);
  require_no_duplicate_triangles(mesh_);
  if (!options_.open_mesh) require_closed(mesh_);
  if (!options_.center_of_mass_outside) {
    require_center_of_mass_inside(mesh_, options_.center_of_mass, mesh_.source() + ": the centre of mass");
  }
  panels_ = mesh_.panels();
  if (options_.ray_cast_shadows) bvh_ = std::make_shared<const Bvh>(mesh_);
  speed_ratio_ = options_.flow.speed_ratio();
  const Eigen::Index n = panels_.area.size();
  area_normal_.resize(3, n);
  area_arm_.resize(3, n);
  area_arm_normal_.resize(3, n);
  // 65536 panels between interruption checks: a few milliseconds of work in each loop.
  constexpr Eigen::Index every = 65536;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k % every == 0) check_interrupt("aerodynamic set-up");
    const Eigen::Vector3d r = panels_.centroid.col(k) - options_.center_of_mass;
    area_normal_.col(k) = panels_.area(k) * panels_.normal.col(k);
    area_arm_.col(k) = panels_.area(k) * r;
    area_arm_normal_.col(k) = panels_.area(k) * r.cross(panels_.normal.col(k));
  }
  arm_moment_.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k % every == 0) check_interrupt("aerodynamic set-up");
    const Eigen::Vector3d rc = panels_.centroid.col(k) - options_.center_of_mass;
    arm_moment_.col(k).setZero();
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d r = rc + 0.5 * panels_.corner_offset.block<3, 1>(3 * i, k);
      const double a = r.z(), b = -r.x();  // e_y x r = (a, 0, b)
      arm_moment_.col(k) += Eigen::Vector3d(a * a, a * b, b * b);
    }
  }
  struct BitsHash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& b) const {
      return std::hash<std::uint64_t>()(b[0] ^ (b[1] * 0x9e3779b97f4a7c15ULL) ^ (b[2] * 0xc2b2ae3d27d4eb4fULL));
    }
  };
  std::unordered_map<std::array<std::uint64_t, 3>, std::int32_t, BitsHash> index;
  std::vector<Eigen::Index> first_panel;
  normal_id_.resize(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k % every == 0) check_interrupt("aerodynamic set-up");
    std::array<std::uint64_t, 3> bits;
    std::memcpy(bits.data(), panels_.normal.col(k).data(), sizeof bits);
    const auto [it, added] = index.emplace(bits, static_cast<std::int32_t>(first_panel.size()));
    if (added) first_panel.push_back(k);
    normal_id_[static_cast<std::size_t>(k)] = it->second;
  }
  const auto distinct = static_cast<Eigen::Index>(first_panel.size());
  distinct_normal_.resize(3, distinct);
  for (Eigen::Index j = 0; j < distinct; ++j) {
    distinct_normal_.col(j) = panels_.normal.col(first_panel[static_cast<std::size_t>(j)]);
  }
  distinct_sums_.area_normal.setZero(3, distinct);
  distinct_sums_.area_arm.setZero(3, distinct);
  distinct_sums_.area_arm_normal.setZero(3, distinct);
  distinct_sums_.area.setZero(distinct);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k % every == 0) check_interrupt("aerodynamic set-up");
    const Eigen::Index j = normal_id_[static_cast<std::size_t>(k)];
    distinct_sums_.area_normal.col(j) += area_normal_.col(k);
    distinct_sums_.area_arm.col(j) += area_arm_.col(k);
    distinct_sums_.area_arm_normal.col(j) += area_arm_normal_.col(k);
    distinct_sums_.area(j) += panels_.area(k);
  }
}

Eigen::Vector3d PanelAero::flow_direction(double alpha) const {
  return Eigen::Vector3d(std::cos(alpha), 0, std::sin(alpha));
}

std::vector<std::uint8_t> PanelAero::shadow(double alpha) const {
  require_finite(alpha, "angle of attack alpha [rad]");
  if (!bvh_) return std::vector<std::uint8_t>(panels_.size(), 0);
  return shadow_mask(*bvh_, flow_direction(alpha));
}

template <class Visit>
int PanelAero::for_visible_panels(const std::vector<std::uint8_t>& hidden, const char* what, Visit visit) const {
  int shadowed = 0;
  for (std::size_t k = 0; k < panels_.size(); ++k) {
    if (k % 65536 == 0) check_interrupt(what);  // a few milliseconds of work between checks
    if (hidden[k]) {
      ++shadowed;
      continue;
    }
    const auto c = static_cast<Eigen::Index>(k);
    visit(k, c, Eigen::Vector3d(panels_.centroid.col(c) - options_.center_of_mass), Eigen::Vector3d(panels_.normal.col(c)));
  }
  return shadowed;
}

FlowPoint PanelAero::at_flow(const Eigen::Vector3d& direction, const Eigen::Vector3d& rate) const {
  if (!direction.allFinite() || !(direction.norm() > 0)) {
    throw InputError("flow direction (" + format_value(direction.x()) + ", " + format_value(direction.y()) + ", " +
                     format_value(direction.z()) + "): expected a finite non-zero vector");
  }
  if (!rate.allFinite()) throw InputError("non-dimensional body rate omega l / (2 V) must be finite");
  const Eigen::Vector3d u = direction.normalized();
  const std::vector<std::uint8_t> hidden =
      bvh_ ? shadow_mask(*bvh_, u) : std::vector<std::uint8_t>(panels_.size(), 0);
  const double s = speed_ratio_, l = options_.reference_length;
  const double norm = 1 / (options_.reference_area * s * s), rate_scale = 2 * s / l;
  FlowPoint out;
  out.shadowed = for_visible_panels(hidden, "aerodynamic moment", [&](std::size_t, Eigen::Index c,
                                                                     const Eigen::Vector3d& rc, const Eigen::Vector3d& n) {
    const double weight = panels_.area(c) * norm / 3;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d r = rc + 0.5 * panels_.corner_offset.block<3, 1>(3 * i, c);
      const Eigen::Vector3d w = s * u + rate_scale * rate.cross(r);
      if (!options_.back_face_flux && w.dot(n) <= 0) continue;
      const Eigen::Vector3d f = weight * law_.force(w, n);
      out.force += f;
      out.moment += r.cross(f);
    }
  });
  out.moment /= l;
  return out;
}

LateralDerivatives PanelAero::lateral_derivatives(double alpha) const {
  require_finite(alpha, "angle of attack alpha [rad]");
  const Eigen::Vector3d u = flow_direction(alpha);
  const std::vector<std::uint8_t> hidden = shadow(alpha);
  const double s = speed_ratio_, l = options_.reference_length;
  const double norm = 1 / (options_.reference_area * s * s), rate_scale = 2 * s / l;
  // d w / d beta = s (0, -1, 0); d w / d p^ = (2 s / l) e_x x r; d w / d r^ = -(2 s / l) e_z x r.
  const Eigen::Vector3d w0 = s * u, dw_dbeta(0, -s, 0);
  Eigen::Vector3d d_beta = Eigen::Vector3d::Zero(), d_p = Eigen::Vector3d::Zero(), d_r = Eigen::Vector3d::Zero();
  Eigen::Matrix3d jac;
  for_visible_panels(hidden, "lateral derivatives", [&](std::size_t, Eigen::Index c, const Eigen::Vector3d& rc,
                                                        const Eigen::Vector3d& n) {
    if (!options_.back_face_flux && w0.dot(n) <= 0) return;
    law_.force(w0, n, &jac);  // without a rate the flow is uniform over the panel: one Jacobian
    const double weight = panels_.area(c) * norm / 3;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d r = rc + 0.5 * panels_.corner_offset.block<3, 1>(3 * i, c);
      d_beta += r.cross(weight * (jac * dw_dbeta));
      d_p += r.cross(weight * rate_scale * (jac * Eigen::Vector3d::UnitX().cross(r)));
      d_r -= r.cross(weight * rate_scale * (jac * Eigen::Vector3d::UnitZ().cross(r)));
    }
  });
  // C_l = M_x / (q S l), C_n = -M_z / (q S l) (the three-axis z is -z here).
  LateralDerivatives d;
  d.clbeta = d_beta.x() / l, d.cnbeta = -d_beta.z() / l;
  d.clp = d_p.x() / l, d.cnp = -d_p.z() / l;
  d.clr = d_r.x() / l, d.cnr = -d_r.z() / l;
  return d;
}

AeroPoint PanelAero::at(double alpha, double pitch_rate, bool derivatives) const {
  require_finite(alpha, "angle of attack alpha [rad]");
  require_finite(pitch_rate, "non-dimensional pitch rate q_hat");
  const Eigen::Vector3d u = flow_direction(alpha);
  const std::vector<std::uint8_t> hidden = shadow(alpha);
  const double s = speed_ratio_, l = options_.reference_length;
  const Eigen::Vector3d w0 = s * u;
  // d w / d alpha for every panel, and d w / d q_hat = (2 s / l) e_y x r.
  const Eigen::Vector3d dw_dalpha(-s * std::sin(alpha), 0, s * std::cos(alpha));
  const double rate_scale = 2 * s / l;
  const double norm = 1 / (options_.reference_area * s * s);
  AeroPoint out;
  out.alpha = alpha;
  out.pitch_rate = pitch_rate;
  Eigen::Matrix3d jac;
  // The panel's velocity through the gas varies across it with the pitch rate, and C_mq is a
  // quadratic in position over each face: both are integrated with the three-point rule at
  // centroid + offset / 2 (exact for quadratics), so that C_mq does not depend on how a face is
  // triangulated. Without a pitch rate the force is uniform over the face and one evaluation
  // at the centroid is exact.
  const bool uniform = pitch_rate == 0;
  if (uniform && !derivatives) {
    // phi_k = normal_k n_k + along_k w: F = sum normal_k A_k n_k + (sum along_k A_k) w and
    // M = sum normal_k A_k r_k x n_k + (sum along_k A_k r_k) x w. The scalars depend on the
    // normal only: the sums run over the distinct normals with each one's panel sums (in panel
    // order), less the terms of the hidden panels.
    const double tau = law_.reemission_ratio(w0.squaredNorm());
    std::vector<double> normal_speed(static_cast<std::size_t>(distinct_normal_.cols()));
    std::vector<PanelForceLaw::Split> split(normal_speed.size());
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero(), arm = Eigen::Vector3d::Zero();
    double along_area = 0;
    for (std::size_t j = 0; j < split.size(); ++j) {
      const auto c = static_cast<Eigen::Index>(j);
      normal_speed[j] = w0.dot(distinct_normal_.col(c));
      split[j] = law_.split(normal_speed[j], tau);
      if (!options_.back_face_flux && normal_speed[j] <= 0) continue;
      force += split[j].normal * distinct_sums_.area_normal.col(c);
      moment += split[j].normal * distinct_sums_.area_arm_normal.col(c);
      along_area += split[j].along * distinct_sums_.area(c);
      arm += split[j].along * distinct_sums_.area_arm.col(c);
    }
    for (std::size_t k = 0; k < panels_.size(); ++k) {
      if (k % 65536 == 0) check_interrupt("aerodynamic curve");
      if (!hidden[k]) continue;
      ++out.shadowed;
      const auto c = static_cast<Eigen::Index>(k);
      const auto j = static_cast<std::size_t>(normal_id_[k]);
      if (!options_.back_face_flux && normal_speed[j] <= 0) continue;
      const PanelForceLaw::Split f = split[j];
      force -= f.normal * area_normal_.col(c);
      moment -= f.normal * area_arm_normal_.col(c);
      along_area -= f.along * panels_.area(c);
      arm -= f.along * area_arm_.col(c);
    }
    out.force = norm * (force + along_area * w0);
    out.moment_vector = norm * (moment + arm.cross(w0));
  } else {
  // Without pitch rate: phi and d phi / d w per distinct normal.
  std::vector<Eigen::Vector3d> uniform_force, uniform_force_dalpha;
  std::vector<Eigen::Matrix3d> uniform_jac;
  if (uniform) {
    uniform_force.resize(static_cast<std::size_t>(distinct_normal_.cols()));
    uniform_force_dalpha.resize(uniform_force.size());
    uniform_jac.resize(uniform_force.size());
    for (std::size_t j = 0; j < uniform_force.size(); ++j) {
      uniform_force[j] = law_.force(w0, distinct_normal_.col(static_cast<Eigen::Index>(j)),
                                    derivatives ? &uniform_jac[j] : nullptr);
      if (derivatives) uniform_force_dalpha[j] = uniform_jac[j] * dw_dalpha;
    }
  }
  out.shadowed += for_visible_panels(hidden, "aerodynamic curve", [&](std::size_t k, Eigen::Index c,
                                                                    const Eigen::Vector3d& rc, const Eigen::Vector3d& n) {
    const double weight = panels_.area(c) * norm;
    if (uniform) {
      if (!options_.back_face_flux && w0.dot(n) <= 0) return;
      const auto j = static_cast<std::size_t>(normal_id_[k]);
      const Eigen::Vector3d f = weight * uniform_force[j];
      out.force += f;
      out.moment_vector += rc.cross(f);
      if (derivatives) {
        const Eigen::Vector3d fa = weight * uniform_force_dalpha[j];
        out.moment_slope += rc.z() * fa.x() - rc.x() * fa.z();
        // e_y . (r x J e_y x r) = (e_y x r) . J (e_y x r) = J_xx a^2 + (J_xz + J_zx) a b + J_zz b^2
        // with e_y x r = (a, 0, b), summed over the three points from the panel's moments.
        const Eigen::Matrix3d& jac_j = uniform_jac[j];
        const Eigen::Vector3d m = arm_moment_.col(c);
        out.pitch_damping += (weight * rate_scale / 3) *
                             (jac_j(0, 0) * m.x() + (jac_j(0, 2) + jac_j(2, 0)) * m.y() + jac_j(2, 2) * m.z());
      }
      return;
    }
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d r = rc + 0.5 * panels_.corner_offset.block<3, 1>(3 * i, c);
      const Eigen::Vector3d ey_r(r.z(), 0, -r.x());
      const Eigen::Vector3d w = w0 + (pitch_rate * rate_scale) * ey_r;
      if (!options_.back_face_flux && w.dot(n) <= 0) continue;
      const Eigen::Vector3d f = (weight / 3) * law_.force(w, n, derivatives ? &jac : nullptr);
      out.force += f;
      out.moment_vector += r.cross(f);
      if (derivatives) {
        const Eigen::Vector3d fa = (weight / 3) * (jac * dw_dalpha);
        out.moment_slope += r.z() * fa.x() - r.x() * fa.z();
        out.pitch_damping += (weight * rate_scale / 3) * ey_r.dot(jac * ey_r);
      }
    }
  });
  }
  out.moment_vector /= l;
  out.moment_slope /= l;
  out.pitch_damping /= l;
  out.drag = -out.force.dot(u);
  out.lift = out.force.dot(Eigen::Vector3d(u.z(), 0, -u.x()));
  out.moment = out.moment_vector.y();
  return out;
}

AeroCurve PanelAero::curve(const Eigen::VectorXd& alpha, bool derivatives, int threads) const {
  if (threads < 0) throw InputError("threads must be >= 0 (0: all), got " + std::to_string(threads));
  const int team = threads == 0 ? omp_get_max_threads() : threads;
  for (Eigen::Index i = 0; i < alpha.size(); ++i) require_finite(alpha(i), "angle of attack alpha [rad]");
  const Eigen::Index n = alpha.size();
  AeroCurve c;
  c.alpha = alpha;
  c.drag.resize(n);
  c.lift.resize(n);
  c.moment.resize(n);
  c.moment_slope.resize(n);
  c.pitch_damping.resize(n);
  c.force.resize(3, n);
  c.moment_vector.resize(3, n);
  c.shadowed.resize(n);
  detail::ErrorBox box;
#pragma omp parallel num_threads(team)
  {
    const auto worker_scope = box.stop_others();
#pragma omp for schedule(dynamic, 1)
    for (Eigen::Index i = 0; i < n; ++i) {
      if (box.stop.load(std::memory_order_relaxed)) continue;
      try {
        check_interrupt("aerodynamic curve");
        const AeroPoint p = at(alpha(i), 0, derivatives);
        c.drag(i) = p.drag;
        c.lift(i) = p.lift;
        c.moment(i) = p.moment;
        c.moment_slope(i) = p.moment_slope;
        c.pitch_damping(i) = p.pitch_damping;
        c.force.col(i) = p.force;
        c.moment_vector.col(i) = p.moment_vector;
        c.shadowed(i) = p.shadowed;
      } catch (...) {
        box.capture();
      }
    }
  }
  box.rethrow();
  return c;
}

std::vector<Trim> PanelAero::trims(const AeroCurve& curve) const {
  std::vector<Trim> out;
  const Eigen::Index n = curve.alpha.size();
  const bool full_circle = n > 1 && std::abs(curve.alpha(n - 1) - curve.alpha(0) - 2 * pi) < 1e-12;
  const auto moment = [&](double a) { return at(a, 0, false).moment; };
  const auto add = [&](double a, bool stable) {
    const AeroPoint p = at(a);
    out.push_back({a, p.moment_slope, p.pitch_damping, stable});
  };
  // C_m within 1e-12 of its largest magnitude on the curve is a zero at that angle: a symmetric
  // body's C_m(0) and C_m(pi) are rounding noise of either sign, not sign changes.
  const double zero = n > 0 ? 1e-12 * curve.moment.cwiseAbs().maxCoeff() : 0;
  const auto is_zero = [&](Eigen::Index i) { return std::abs(curve.moment(i)) <= zero; };
  for (Eigen::Index i = 0; i < n; ++i) {
    const double m = curve.moment(i);
    if (is_zero(i)) {
      if (full_circle && i == n - 1 && is_zero(0)) break;
      // Stable when C_m goes from > 0 below to < 0 above; at an end, the slope decides.
      const double below = i > 0 ? curve.moment(i - 1) : -curve.moment_slope(i);
      const double above = i + 1 < n ? curve.moment(i + 1) : curve.moment_slope(i);
      add(curve.alpha(i), below > 0 && above < 0);
      continue;
    }
    if (i + 1 >= n) break;
    const double m1 = curve.moment(i + 1);
    if (is_zero(i + 1) || (m > 0) == (m1 > 0)) continue;
    // Regula falsi with the Illinois modification: converges superlinearly and keeps the bracket.
    double a0 = curve.alpha(i), a1 = curve.alpha(i + 1), f0 = m, f1 = m1;
    int side = 0;
    double a = a0;
    for (int it = 0; it < 200 && a1 - a0 > 1e-10; ++it) {
      a = (a0 * f1 - a1 * f0) / (f1 - f0);
      if (!(a > a0 && a < a1)) a = 0.5 * (a0 + a1);
      const double f = moment(a);
      if (f == 0) {
        a0 = a1 = a;
        break;
      }
      if ((f > 0) == (f0 > 0)) {
        a0 = a, f0 = f;
        if (side == -1) f1 *= 0.5;
        side = -1;
      } else {
        a1 = a, f1 = f;
        if (side == +1) f0 *= 0.5;
        side = +1;
      }
    }
    add(std::abs(f0) < std::abs(f1) ? a0 : a1, m > 0);
  }
  return out;
}

Eigen::VectorXd PanelAero::pressure(double alpha) const {
  const std::vector<std::uint8_t> hidden = shadow(alpha);
  const double s = speed_ratio_;
  const Eigen::Vector3d w = s * flow_direction(alpha);
  Eigen::VectorXd cp = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(panels_.size()));
  for (std::size_t k = 0; k < panels_.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const Eigen::Vector3d n = panels_.normal.col(c);
    if (hidden[k] || (!options_.back_face_flux && w.dot(n) <= 0)) continue;
    cp(c) = -law_.force(w, n).dot(n) / (s * s);
  }
  return cp;
}

}  // namespace dipte::aero
