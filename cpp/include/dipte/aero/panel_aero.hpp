#pragma once
/// Aerodynamic coefficients of a vehicle from its panels in free-molecular flow (docs/aero.md).
/// Body axes: x along the flow at alpha = 0, y the pitch axis, z completing the triad. At angle
/// of attack alpha the vehicle moves through the gas along u_hat = (cos alpha, 0, sin alpha); the
/// wind comes from u_hat. With q = rho V^2 / 2 the free-stream dynamic pressure, S and l the
/// reference area and length, and F, M the force and the moment about the centre of mass:
///   C_D = -F . u_hat / (q S)          (along the wind),
///   C_L = F . (e_y x u_hat) / (q S)   (perpendicular to it in the pitch plane),
///   C_m = M_y / (q S l)               (pitch moment; C_ma = dC_m/dalpha < 0 restores).
/// The pitch rate enters as q_hat = omega_y l / (2 V): each panel moves through the gas at
/// V u_hat + omega x r, and C_mq = dC_m/dq_hat, the convention of the pitch model
/// (M_q = Q S l^2 C_mq / (2 J v), docs/model.md). C_madot = 0: the flow keeps no memory.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "dipte/aero/gas_surface.hpp"
#include "dipte/aero/mesh.hpp"
#include "dipte/aero/shadowing.hpp"

namespace dipte::aero {

struct AeroOptions {
  double reference_area = 0.01;    ///< S [m^2] (the pitch model's default S_ref)
  double reference_length = 0.1;   ///< l [m] (the pitch model's default l_ref)
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< moment reference [m]
  GasSurface surface;
  FlowConditions flow;
  bool ray_cast_shadows = true;    ///< hide panels behind other parts (false: none hidden)
  /// Panels facing away from the flow receive the thermal molecules that overtake them (exact
  /// free-molecular flux for an unobstructed panel; what the sphere's closed form includes).
  /// false: they receive nothing, the usual hyperthermal simplification.
  bool back_face_flux = true;
  /// The mesh may be open or inconsistently wound (refused otherwise: require_closed). Its
  /// moments are then those of the panels as given; no mass properties follow from it.
  bool open_mesh = false;
  /// The centre of mass may lie outside the mesh's bounding box (refused otherwise).
  bool center_of_mass_outside = false;
};
/// Throws InputError for S or l not finite and > 0, a non-finite centre of mass, or invalid
/// flow or surface.
void validate(const AeroOptions& options);

/// The coefficients at one attitude and pitch rate.
struct AeroPoint {
  double alpha = 0;          ///< [rad]
  double pitch_rate = 0;     ///< q_hat = omega_y l / (2 V) [-]
  double drag = 0;           ///< C_D [-]
  double lift = 0;           ///< C_L [-]
  double moment = 0;         ///< C_m [-]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();       ///< F / (q S) in body axes [-]
  Eigen::Vector3d moment_vector = Eigen::Vector3d::Zero();  ///< M / (q S l) in body axes [-]
  double moment_slope = 0;   ///< dC_m/dalpha [1/rad], the shadow mask held fixed
  double pitch_damping = 0;  ///< C_mq = dC_m/dq_hat [-], the shadow mask held fixed
  int shadowed = 0;          ///< panels hidden by ray casting
};

/// The same over many angles.
struct AeroCurve {
  Eigen::VectorXd alpha, drag, lift, moment, moment_slope, pitch_damping;  ///< see AeroPoint
  Eigen::Matrix3Xd force, moment_vector;
  Eigen::VectorXi shadowed;
};

/// Force and moment at any flow direction and body rate.
struct FlowPoint {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< F / (q S) in body axes [-]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< M / (q S l) about the centre of mass, body axes [-]
  int shadowed = 0;                                  ///< panels hidden by ray casting
};

/// The lateral derivatives in the three-axis convention (docs/attitude.md, "Axes"), whose body
/// axes are this header's turned by 180 deg about x (y' = -y, z' = -z): L = C_l q S l,
/// N = C_n q S l with C_l = M_x / (q S l), C_n = -M_z / (q S l); sideslip beta = asin(v_y' / V),
/// the flow direction (cos alpha cos beta, -sin beta, sin alpha cos beta) here; p^ = omega_x l / (2 V),
/// r^ = omega_z' l / (2 V) = -omega_z l / (2 V). All at beta = 0, zero rate, the shadow mask held fixed.
struct LateralDerivatives {
  double clbeta = 0;  ///< dC_l / dbeta [1/rad]
  double cnbeta = 0;  ///< dC_n / dbeta [1/rad] (> 0 restores yaw)
  double clp = 0;     ///< dC_l / dp^ [-]
  double clr = 0;     ///< dC_l / dr^ [-]
  double cnp = 0;     ///< dC_n / dp^ [-]
  double cnr = 0;     ///< dC_n / dr^ [-]
};

/// An equilibrium C_m(alpha) = 0.
struct Trim {
  double alpha = 0;          ///< [rad]
  double moment_slope = 0;   ///< C_ma there [1/rad]
  double pitch_damping = 0;  ///< C_mq there [-]
  bool stable = false;       ///< C_m falls through zero as alpha grows (a restoring moment)
};

class PanelAero {
 public:
  /// Throws InputError for invalid options, duplicated triangles, a mesh that is not closed
  /// (unless options.open_mesh) and a centre of mass outside the mesh's bounding box (unless
  /// options.center_of_mass_outside).
  PanelAero(TriangleMesh mesh, AeroOptions options);

  /// Coefficients at alpha [rad] and q_hat [-]. The derivatives cost a Jacobian per panel:
  /// with derivatives = false they are left at 0.
  AeroPoint at(double alpha, double pitch_rate = 0, bool derivatives = true) const;
  /// The force and moment when the vehicle moves through the gas along `direction` (any
  /// non-zero finite vector, normalised here) while turning at the non-dimensional body rate
  /// `rate` = omega l / (2 V) [-]: each panel moves at V u_hat + omega x r (the three-point rule
  /// of at()), the shadow mask that of `direction`. at(alpha, q) is at_flow((cos alpha, 0,
  /// sin alpha), (0, q, 0)). Throws InputError for a zero or non-finite direction or rate.
  FlowPoint at_flow(const Eigen::Vector3d& direction, const Eigen::Vector3d& rate = Eigen::Vector3d::Zero()) const;
  /// C_lbeta ... C_nr at angle of attack alpha [rad] (see LateralDerivatives), from the force
  /// law's Jacobian as C_ma and C_mq are.
  LateralDerivatives lateral_derivatives(double alpha) const;
  /// at() for every alpha [rad], in parallel over the angles on `threads` OpenMP threads (0: all);
  /// each angle is summed in a fixed order by one thread, so the result is the same bits for any
  /// thread count. Throws InputError for threads < 0.
  AeroCurve curve(const Eigen::VectorXd& alpha, bool derivatives = true, int threads = 0) const;
  /// Trims: angles of the curve where |C_m| <= 1e-12 max |C_m| (rounding noise: a symmetric
  /// body's C_m(0)), and sign changes between successive angles refined by regula falsi
  /// (Illinois) to 1e-10 rad. A trim at the last angle is left out when the curve
  /// spans exactly 2 pi and the first angle is one too (the same attitude).
  std::vector<Trim> trims(const AeroCurve& curve) const;
  /// Per panel at alpha [rad]: pressure coefficient C_p = -f . n / q and the shadow flag.
  Eigen::VectorXd pressure(double alpha) const;
  std::vector<std::uint8_t> shadow(double alpha) const;

  const TriangleMesh& mesh() const { return mesh_; }
  const Panels& panels() const { return panels_; }
  const AeroOptions& options() const { return options_; }
  double speed_ratio() const { return speed_ratio_; }

 private:
  Eigen::Vector3d flow_direction(double alpha) const;
  // Calls visit(k, c, r, n) in panel order for every panel k (c its Eigen index) not hidden,
  // r its centroid from the centre of mass [m], n its normal; returns how many were hidden.
  template <class Visit>
  int for_visible_panels(const std::vector<std::uint8_t>& hidden, const char* what, Visit visit) const;
  TriangleMesh mesh_;
  Panels panels_;
  AeroOptions options_;
  PanelForceLaw law_;
  std::shared_ptr<const Bvh> bvh_;
  double speed_ratio_;
  // Per panel, for the sums without pitch rate: A n, A r and A r x n, r from the centre of mass.
  Eigen::Matrix3Xd area_normal_, area_arm_, area_arm_normal_;
  // Per panel, for C_mq without pitch rate: the sums of a^2, a b and b^2 over the three points r
  // of its quadrature rule, (a, 0, b) = e_y x r.
  Eigen::Matrix3Xd arm_moment_;
  // The distinct normals (bit for bit) and per panel the index of its own: without pitch rate
  // the force law's terms depend on the normal only, so the panels of a flat face share one
  // evaluation per attitude, the same bits as one per panel.
  Eigen::Matrix3Xd distinct_normal_;
  std::vector<std::int32_t> normal_id_;
  // Per distinct normal, the sums of A n, A r, A r x n and A over its panels (in panel order).
  struct Sums {
    Eigen::Matrix3Xd area_normal, area_arm, area_arm_normal;
    Eigen::VectorXd area;
  } distinct_sums_;
};

}  // namespace dipte::aero
