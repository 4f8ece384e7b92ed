#include "dipte/aero/mass.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"

namespace dipte::aero {

void validate(const MassProperties& p) {
  require_positive(p.mass, "vehicle mass [kg]");
  if (!p.center_of_mass.allFinite()) throw InputError("centre of mass [m] must be finite");
  if (!p.inertia.allFinite()) throw InputError("inertia tensor [kg m^2] must be finite");
  const double scale = p.inertia.cwiseAbs().maxCoeff();
  if (!(scale > 0)) throw InputError("inertia tensor [kg m^2] is zero");
  // Symmetric to rounding: a tensor assembled from parts is symmetric to a few ulps.
  if ((p.inertia - p.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    throw InputError("inertia tensor [kg m^2] is not symmetric");
  }
  const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p.inertia).eigenvalues();
  // Principal moments of a rigid body satisfy I_a <= I_b + I_c; rounding allowance as above.
  const double tol = 1e-12 * scale;
  if (m.minCoeff() < -tol || m(2) > m(0) + m(1) + tol) {
    throw InputError("inertia tensor [kg m^2] has principal moments (" + format_value(m(0)) + ", " +
                     format_value(m(1)) + ", " + format_value(m(2)) +
                     "), expected >= 0 with each at most the sum of the other two (a rigid body)");
  }
}

MassPart solid_box_part(const Box& box, double mass) {
  require_positive(mass, "box mass [kg]");
  triangle_count(box);  // the checks of box_mesh, without building it
  MassPart p;
  p.mass = mass;
  p.centroid = box.center;
  p.second_moment = (box.size.array().square() / 12).matrix().asDiagonal();
  return p;
}

MassPart plate_part(const Plate& plate, double mass) {
  require_positive(mass, "plate mass [kg]");
  triangle_count(plate);  // the checks of plate_mesh, without building it
  MassPart p;
  p.mass = mass;
  p.centroid = plate.center;
  p.second_moment = (plate.edge_a * plate.edge_a.transpose() + plate.edge_b * plate.edge_b.transpose()) / 12;
  return p;
}

MassPart point_part(const Eigen::Vector3d& position, double mass) {
  require_positive(mass, "point mass [kg]");
  if (!position.allFinite()) throw InputError("point mass position [m] must be finite");
  MassPart p;
  p.mass = mass;
  p.centroid = position;
  return p;
}

MassPart solid_mesh_part(const TriangleMesh& mesh, double mass) {
  require_positive(mass, "mesh mass [kg]");
  // An open surface encloses no solid, and a face counted twice moves its centroid.
  require_no_duplicate_triangles(mesh);
  require_closed(mesh);
  // Tetrahedra (0, a, b, c): volume V = a.(b x c)/6, first moment V (a+b+c)/4 and second
  // moment (V/20) (a a^T + b b^T + c c^T + s s^T) with s = a + b + c.
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    if (t % 65536 == 0) check_interrupt("mass properties");
    const Eigen::Vector3d a = mesh.vertex(t, 0), b = mesh.vertex(t, 1), c = mesh.vertex(t, 2);
    const double v = a.dot(b.cross(c)) / 6;
    const Eigen::Vector3d s = a + b + c;
    volume += v;
    first += v * s / 4;
    second += (v / 20) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  const auto [lo, hi] = mesh.bounds();
  const double box_volume = (hi - lo).prod();
  // Against the bounding box: an open or inside-out mesh gives a volume near zero or negative.
  if (!(volume > 1e-9 * box_volume)) {
    throw InputError(mesh.source() + ": enclosed volume " + format_value(volume) +
                     " m^3 is not > 0: a uniform solid needs a closed mesh wound outward");
  }
  MassPart p;
  p.mass = mass;
  p.centroid = first / volume;
  p.second_moment = second / volume - p.centroid * p.centroid.transpose();
  return p;
}

MassProperties combine(const std::vector<MassPart>& parts) {
  if (parts.empty()) throw InputError("mass model has no parts");
  MassProperties out;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (const auto& p : parts) {
    require_positive(p.mass, "part mass [kg]");
    out.mass += p.mass;
    first += p.mass * p.centroid;
  }
  out.center_of_mass = first / out.mass;
  for (const auto& p : parts) {
    const Eigen::Vector3d d = p.centroid - out.center_of_mass;
    const Eigen::Matrix3d c = p.second_moment + d * d.transpose();
    out.inertia += p.mass * (c.trace() * Eigen::Matrix3d::Identity() - c);
  }
  validate(out);
  return out;
}

Vehicle vehicle_from(const MassProperties& properties, double reference_area, double reference_length) {
  validate(properties);
  Vehicle v;
  v.reference_area = reference_area;
  v.reference_length = reference_length;
  v.inertia = properties.inertia(1, 1);
  v.inertia_xx = properties.inertia(0, 0);
  v.inertia_zz = properties.inertia(2, 2);
  validate(v);
  return v;
}

}  // namespace dipte::aero
