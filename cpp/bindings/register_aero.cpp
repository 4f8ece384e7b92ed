#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "dipte/aero/coupling.hpp"
#include "dipte/aero/gas_surface.hpp"
#include "dipte/aero/mass.hpp"
#include "dipte/aero/mesh.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "real_array.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

using namespace dipte::aero;

void register_aero(py::module_& parent) {
  py::module_ m = parent.def_submodule("aero", "Aerodynamic coefficients from the geometry (docs/aero.md)");
  m.attr("gas_constant") = gas_constant;

  py::class_<TriangleMesh>(m, "TriangleMesh", "Triangle mesh in body axes [m], wound outward.")
      .def(py::init([](const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& vertices,
                       const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>& triangles,
                       const std::string& source) {
             std::vector<Eigen::Vector3d> v(static_cast<std::size_t>(vertices.rows()));
             for (Eigen::Index i = 0; i < vertices.rows(); ++i) v[static_cast<std::size_t>(i)] = vertices.row(i);
             std::vector<std::array<int, 3>> t(static_cast<std::size_t>(triangles.rows()));
             for (Eigen::Index i = 0; i < triangles.rows(); ++i)
               t[static_cast<std::size_t>(i)] = {triangles(i, 0), triangles(i, 1), triangles(i, 2)};
             Interruptible guard;
             return TriangleMesh(std::move(v), std::move(t), source);
           }),
           "vertices"_a, "triangles"_a, "source"_a = "mesh",
           "From an (n, 3) array of vertices [m] and an (m, 3) array of 0-based vertex indices.")
      .def_property_readonly("vertices", [](const TriangleMesh& mesh) {
        Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> v(static_cast<Eigen::Index>(mesh.vertices().size()), 3);
        for (std::size_t i = 0; i < mesh.vertices().size(); ++i) v.row(static_cast<Eigen::Index>(i)) = mesh.vertices()[i];
        return v;
      }, "(n, 3) [m]")
      .def_property_readonly("triangles", [](const TriangleMesh& mesh) {
        Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> t(static_cast<Eigen::Index>(mesh.size()), 3);
        for (std::size_t i = 0; i < mesh.size(); ++i)
          for (int k = 0; k < 3; ++k) t(static_cast<Eigen::Index>(i), k) = mesh.triangles()[i][static_cast<std::size_t>(k)];
        return t;
      }, "(m, 3) 0-based vertex indices [-]")
      .def_property_readonly("source", &TriangleMesh::source, "Where the mesh came from")
      .def("__len__", &TriangleMesh::size)
      .def("area", &TriangleMesh::area, "surface area [m^2]")
      .def("enclosed_volume", &TriangleMesh::enclosed_volume, "[m^3], > 0 for a closed mesh wound outward")
      .def("bounds", &TriangleMesh::bounds, "(min, max) corners [m]")
      .def("merged", &TriangleMesh::merged, "other"_a, py::call_guard<Interruptible>(), "This mesh and another as one")
      .def("closed", [](const TriangleMesh& mesh) { return mesh.topology().closed(); }, py::call_guard<Interruptible>(),
           "Whether every edge is traversed as often one way as the other (a closed surface wound consistently)")
      .def("panels", [](const TriangleMesh& mesh) {
        const Panels p = mesh.panels();
        return py::make_tuple(Eigen::MatrixXd(p.centroid.transpose()), Eigen::MatrixXd(p.normal.transpose()), p.area);
      }, "(centroids (m, 3) [m], outward unit normals (m, 3), areas (m,) [m^2])");

  m.def("parse_obj", &parse_obj, "text"_a, "scale"_a = 1.0, "source"_a = "OBJ text", py::call_guard<Interruptible>(),
        "Mesh from Wavefront OBJ text; scale converts file units to m.");
  m.def("parse_stl", [](const py::bytes& data, double scale, const std::string& source) {
    const std::string bytes(data);
    Interruptible guard;
    return parse_stl(bytes, scale, source);
  }, "data"_a, "scale"_a = 1.0, "source"_a = "STL data", "Mesh from ASCII or binary STL bytes.");
  m.def("read_mesh", &read_mesh, "path"_a, "scale"_a = 1.0, py::call_guard<Interruptible>(),
        "Mesh from a .obj or .stl file (a regular file of at most max_mesh_file_bytes).");
  m.def("require_center_of_mass_inside", &require_center_of_mass_inside, "mesh"_a, "point"_a, "what"_a,
        "InputError naming `what`, the point [m] and the box unless the point lies in the mesh's bounding box.");
  m.attr("max_mesh_triangles") = max_mesh_triangles;
  m.attr("max_mesh_file_bytes") = max_mesh_file_bytes;

  py::class_<Box>(m, "Box", "Solid box with edges along the body axes [m].")
      .def(py::init([](const Eigen::Vector3d& center, const Eigen::Vector3d& size, int divisions) {
             return Box{center, size, divisions};
           }),
           "center"_a = Box{}.center, "size"_a = Box{}.size, "divisions"_a = Box{}.divisions)
      .def_readonly("center", &Box::center, "[m]")
      .def_readonly("size", &Box::size, "Edge lengths [m]")
      .def_readonly("divisions", &Box::divisions, "Each face split into divisions x divisions squares [-] (2 triangles each)");
  py::class_<Plate>(m, "Plate", "Flat rectangle center + a edge_a + b edge_b, |a|, |b| <= 1/2 [m], both sides.")
      .def(py::init([](const Eigen::Vector3d& center, const Eigen::Vector3d& edge_a, const Eigen::Vector3d& edge_b,
                       int divisions_a, int divisions_b) {
             return Plate{center, edge_a, edge_b, divisions_a, divisions_b};
           }),
           "center"_a, "edge_a"_a, "edge_b"_a, "divisions_a"_a = 1, "divisions_b"_a = 1)
      .def_readonly("center", &Plate::center, "[m]")
      .def_readonly("edge_a", &Plate::edge_a, "First edge vector [m]")
      .def_readonly("edge_b", &Plate::edge_b, "Second edge vector [m]");
  py::class_<RearPanels>(m, "RearPanels", "Panels hinged at the rear edges of a box's long faces.")
      .def(py::init([](int count, double panel_length, double panel_width, double hinge_angle, int divisions) {
             return RearPanels{count, panel_length, panel_width, hinge_angle, divisions};
           }),
           "count"_a = RearPanels{}.count, "panel_length"_a = RearPanels{}.panel_length,
           "panel_width"_a = RearPanels{}.panel_width, "hinge_angle"_a = RearPanels{}.hinge_angle,
           "divisions"_a = RearPanels{}.divisions, "lengths [m], hinge_angle [rad] (0 trails aft, pi/2 across the flow)");
  m.def("box_mesh", &box_mesh, "box"_a, py::call_guard<Interruptible>(), "The triangle mesh [m] of a box, wound outward.");
  m.def("plate_mesh", &plate_mesh, "plate"_a, py::call_guard<Interruptible>(), "The triangle mesh [m] of a plate, both sides.");
  m.def("rear_panel_plates", &rear_panel_plates, "body"_a, "panels"_a, "The rear solar panels of a box body as plates [m].");

  py::class_<MassProperties>(m, "MassProperties", "Mass [kg], centre of mass [m], inertia about it [kg m^2].")
      .def(py::init([](double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia) {
             MassProperties p{mass, com, inertia};
             validate(p);
             return p;
           }),
           "mass"_a, "center_of_mass"_a, "inertia"_a)
      .def_readonly("mass", &MassProperties::mass, "[kg]")
      .def_readonly("center_of_mass", &MassProperties::center_of_mass, "[m]")
      .def_readonly("inertia", &MassProperties::inertia, "Inertia tensor about the centre of mass [kg m^2]");
  py::class_<MassPart>(m, "MassPart", "One uniform part: mass [kg], centroid [m], second central moment [m^2].")
      .def_readonly("mass", &MassPart::mass, "[kg]")
      .def_readonly("centroid", &MassPart::centroid, "[m]")
      .def_readonly("second_moment", &MassPart::second_moment, "Second central moment of the part's mass distribution per unit mass [m^2]");
  m.def("solid_box_part", &solid_box_part, "box"_a, "mass"_a, "A solid uniform box of mass [kg] as a mass part.");
  m.def("plate_part", &plate_part, "plate"_a, "mass"_a, "A thin uniform plate of mass [kg] as a mass part.");
  m.def("point_part", &point_part, "position"_a, "mass"_a, "A point mass [kg] at position [m].");
  m.def("solid_mesh_part", &solid_mesh_part, "mesh"_a, "mass"_a, py::call_guard<Interruptible>(),
        "A solid uniform body inside a closed mesh, of mass [kg], as a mass part.");
  m.def("combine", &combine, "parts"_a, "Mass properties of the parts together (parallel axes).");
  m.def("vehicle_from", &vehicle_from, "properties"_a, "reference_area"_a, "reference_length"_a,
        "The pitch model's Vehicle: J = I_yy, I_xx, I_zz from the tensor's diagonal.");

  py::class_<FlowConditions>(m, "FlowConditions", "Free-stream magnitudes.")
      .def(py::init([](double speed, double temperature, double molar_mass) {
             FlowConditions f{speed, temperature, molar_mass};
             validate(f);
             return f;
           }),
           "speed"_a = FlowConditions{}.speed, "temperature"_a = FlowConditions{}.temperature,
           "molar_mass"_a = FlowConditions{}.molar_mass,
           "speed [m/s], temperature [K], molar_mass [kg/mol]")
      .def_readonly("speed", &FlowConditions::speed, "[m/s]")
      .def_readonly("temperature", &FlowConditions::temperature, "[K]")
      .def_readonly("molar_mass", &FlowConditions::molar_mass, "[kg/mol]")
      .def_property_readonly("thermal_speed", &FlowConditions::thermal_speed, "sqrt(2 R T / M) [m/s]")
      .def_property_readonly("speed_ratio", &FlowConditions::speed_ratio, "s = V / thermal_speed [-]");
  py::class_<GasSurface>(m, "GasSurface", "Gas-surface interaction model and its coefficients.")
      .def(py::init([](const std::string& model, double energy_accommodation, double normal_accommodation,
                       double tangential_accommodation, double wall_temperature) {
             GasSurface g{gas_surface_model_from_string(model), energy_accommodation, normal_accommodation,
                          tangential_accommodation, wall_temperature};
             validate(g);
             return g;
           }),
           "model"_a = to_string(GasSurface{}.model), "energy_accommodation"_a = GasSurface{}.energy_accommodation,
           "normal_accommodation"_a = GasSurface{}.normal_accommodation,
           "tangential_accommodation"_a = GasSurface{}.tangential_accommodation,
           "wall_temperature"_a = GasSurface{}.wall_temperature,
           ("model: " + gas_surface_model_choices().alternatives() + "; wall_temperature [K]").c_str())
      .def_property_readonly("model", [](const GasSurface& g) { return to_string(g.model); }, gas_surface_model_choices().alternatives().c_str())
      .def_readonly("energy_accommodation", &GasSurface::energy_accommodation, "alpha_E [-] in [0, 1] (Sentman)")
      .def_readonly("normal_accommodation", &GasSurface::normal_accommodation, "sigma_n [-] in [0, 2] (Schaaf and Chambre)")
      .def_readonly("tangential_accommodation", &GasSurface::tangential_accommodation, "sigma_t [-] in [0, 2] (Schaaf and Chambre)")
      .def_readonly("wall_temperature", &GasSurface::wall_temperature, "[K]");

  py::class_<AeroOptions>(m, "AeroOptions", "Reference, moment centre, flow, surface and shadowing.")
      .def(py::init([](double reference_area, double reference_length, const Eigen::Vector3d& center_of_mass,
                       const GasSurface& surface, const FlowConditions& flow, bool ray_cast_shadows,
                       bool back_face_flux, bool open_mesh, bool center_of_mass_outside) {
             AeroOptions o{reference_area, reference_length, center_of_mass, surface, flow, ray_cast_shadows,
                           back_face_flux, open_mesh, center_of_mass_outside};
             validate(o);
             return o;
           }),
           "reference_area"_a = AeroOptions{}.reference_area, "reference_length"_a = AeroOptions{}.reference_length,
           "center_of_mass"_a = AeroOptions{}.center_of_mass, "surface"_a = GasSurface{},
           "flow"_a = FlowConditions{}, "ray_cast_shadows"_a = AeroOptions{}.ray_cast_shadows,
           "back_face_flux"_a = AeroOptions{}.back_face_flux, "open_mesh"_a = AeroOptions{}.open_mesh,
           "center_of_mass_outside"_a = AeroOptions{}.center_of_mass_outside)
      .def_readonly("reference_area", &AeroOptions::reference_area, "S [m^2]")
      .def_readonly("reference_length", &AeroOptions::reference_length, "l [m]")
      .def_readonly("center_of_mass", &AeroOptions::center_of_mass, "[m]")
      .def_readonly("surface", &AeroOptions::surface, "Gas-surface interaction")
      .def_readonly("flow", &AeroOptions::flow, "Free-stream conditions (speed [m/s], temperature [K], molar mass [kg/mol])")
      .def_readonly("ray_cast_shadows", &AeroOptions::ray_cast_shadows, "hide panels behind other parts (false: none hidden)")
      .def_readonly("back_face_flux", &AeroOptions::back_face_flux, "Panels facing away from the flow receive the thermal molecules that overtake them (exact free-molecular flux for an unobstructed panel; what the sphere's closed form includes). false: they receive nothing, the usual hyperthermal simplification.")
      .def_readonly("open_mesh", &AeroOptions::open_mesh, "The mesh may be open or inconsistently wound (no mass properties follow from it)")
      .def_readonly("center_of_mass_outside", &AeroOptions::center_of_mass_outside, "The centre of mass may lie outside the mesh's bounding box");

  py::class_<AeroPoint>(m, "AeroPoint", "Coefficients at one attitude (docs/aero.md).")
      .def_readonly("alpha", &AeroPoint::alpha, "[rad]")
      .def_readonly("pitch_rate", &AeroPoint::pitch_rate, "q_hat = omega_y l / (2 V) [-]")
      .def_readonly("drag", &AeroPoint::drag, "C_D [-]")
      .def_readonly("lift", &AeroPoint::lift, "C_L [-]")
      .def_readonly("moment", &AeroPoint::moment, "C_m [-]")
      .def_readonly("force", &AeroPoint::force, "F / (q S) in body axes [-]")
      .def_readonly("moment_vector", &AeroPoint::moment_vector, "M / (q S l) in body axes [-]")
      .def_readonly("moment_slope", &AeroPoint::moment_slope, "dC_m/dalpha [1/rad]")
      .def_readonly("pitch_damping", &AeroPoint::pitch_damping, "C_mq [-]")
      .def_readonly("shadowed", &AeroPoint::shadowed, "Panels hidden by ray casting [-]");
  py::class_<AeroCurve>(m, "AeroCurve", "Coefficients over many angles (arrays).")
      .def_readonly("alpha", &AeroCurve::alpha, "[rad]")
      .def_readonly("drag", &AeroCurve::drag, "C_D [-] at each angle")
      .def_readonly("lift", &AeroCurve::lift, "C_L [-] at each angle")
      .def_readonly("moment", &AeroCurve::moment, "C_m [-] at each angle")
      .def_readonly("moment_slope", &AeroCurve::moment_slope, "[1/rad]")
      .def_readonly("pitch_damping", &AeroCurve::pitch_damping, "C_mq [-] at each angle")
      .def_property_readonly("force", [](const AeroCurve& c) { return Eigen::MatrixXd(c.force.transpose()); }, "(n, 3) F / (q S) in body axes [-]")
      .def_property_readonly("moment_vector", [](const AeroCurve& c) { return Eigen::MatrixXd(c.moment_vector.transpose()); }, "(n, 3) M / (q S l) in body axes [-]")
      .def_readonly("shadowed", &AeroCurve::shadowed, "Panels hidden by ray casting at each angle [-]");
  py::class_<FlowPoint>(m, "FlowPoint", "Force and moment at any flow direction and body rate (body axes of docs/aero.md).")
      .def_readonly("force", &FlowPoint::force, "F / (q S) [-]")
      .def_readonly("moment", &FlowPoint::moment, "M / (q S l) about the centre of mass [-]")
      .def_readonly("shadowed", &FlowPoint::shadowed, "Panels hidden by ray casting [-]");
  py::class_<LateralDerivatives>(m, "LateralDerivatives",
                                 "C_lbeta, C_nbeta [1/rad], C_lp, C_lr, C_np, C_nr [-] in the three-axis convention "
                                 "(docs/attitude.md): L = q S l (C_lbeta beta + C_lp p^ + C_lr r^), N likewise.")
      .def_readonly("clbeta", &LateralDerivatives::clbeta, "dC_l/dbeta [1/rad]")
      .def_readonly("cnbeta", &LateralDerivatives::cnbeta, "dC_n/dbeta [1/rad] (> 0 restores yaw)")
      .def_readonly("clp", &LateralDerivatives::clp, "dC_l/dp^ [-]")
      .def_readonly("clr", &LateralDerivatives::clr, "dC_l/dr^ [-]")
      .def_readonly("cnp", &LateralDerivatives::cnp, "dC_n/dp^ [-]")
      .def_readonly("cnr", &LateralDerivatives::cnr, "dC_n/dr^ [-]")
      .def("as_dict", [](const LateralDerivatives& d) {
        py::dict out;
        out["clbeta"] = d.clbeta, out["cnbeta"] = d.cnbeta, out["clp"] = d.clp;
        out["clr"] = d.clr, out["cnp"] = d.cnp, out["cnr"] = d.cnr;
        return out;
      }, "The six as a dict")
      .def("__repr__", [](const LateralDerivatives& d) {
        return "LateralDerivatives(clbeta=" + format_value(d.clbeta) + ", cnbeta=" + format_value(d.cnbeta) +
               ", clp=" + format_value(d.clp) + ", clr=" + format_value(d.clr) + ", cnp=" + format_value(d.cnp) +
               ", cnr=" + format_value(d.cnr) + ")";
      });
  py::class_<Trim>(m, "Trim", "An equilibrium C_m = 0.")
      .def_readonly("alpha", &Trim::alpha, "[rad]")
      .def_readonly("moment_slope", &Trim::moment_slope, "C_ma [1/rad]")
      .def_readonly("pitch_damping", &Trim::pitch_damping, "C_mq [-]")
      .def_readonly("stable", &Trim::stable, "C_m falls through zero as alpha grows (a restoring moment)");

  py::class_<PanelAero>(m, "PanelAero", "Free-molecular panel aerodynamics of a mesh.")
      .def(py::init([](const TriangleMesh& mesh, const AeroOptions& options) {
             Interruptible guard;
             return PanelAero(mesh, options);
           }),
           "mesh"_a, "options"_a)
      .def("at", &PanelAero::at, "alpha"_a, "pitch_rate"_a = 0.0, "derivatives"_a = true,
           "at alpha [rad] and q_hat [-]")
      .def("curve",
           [](const PanelAero& a, const RealArray& alpha, bool derivatives, int threads) {
             const Eigen::VectorXd angles = alpha.vector("alpha").matrix();
             Interruptible guard;
             return a.curve(angles, derivatives, threads);
           },
           "alpha"_a, "derivatives"_a = true, "threads"_a = 0, "at() for every alpha [rad], in parallel")
      .def("at_flow", &PanelAero::at_flow, "direction"_a, "rate"_a = Eigen::Vector3d::Zero(),
           py::call_guard<Interruptible>(),
           "Force and moment moving along `direction` (normalised) at the body rate omega l / (2 V) [-]")
      .def("lateral_derivatives", &PanelAero::lateral_derivatives, "alpha"_a = 0.0, py::call_guard<Interruptible>(),
           "C_lbeta ... C_nr at alpha [rad] in the three-axis convention (docs/attitude.md)")
      .def("trims", &PanelAero::trims, "curve"_a, py::call_guard<Interruptible>(), "Equilibria C_m = 0 over alpha, each with C_ma [1/rad] and its stability")
      .def("pressure", &PanelAero::pressure, "alpha"_a, "C_p per panel at alpha [rad]")
      .def("shadow", [](const PanelAero& a, double alpha) {
        const auto s = a.shadow(alpha);
        return py::array_t<std::uint8_t>(static_cast<py::ssize_t>(s.size()), s.data());
      }, "alpha"_a, "1 per panel hidden by ray casting at alpha [rad]")
      .def_property_readonly("mesh", &PanelAero::mesh, "The mesh [m]")
      .def_property_readonly("options", &PanelAero::options, "Reference, moment centre, flow, surface and shadowing")
      .def_property_readonly("speed_ratio", &PanelAero::speed_ratio, "s = V / sqrt(2 R T / M) [-]");

  py::class_<GeometryVehicle>(m, "GeometryVehicle", "A vehicle from a TOML description.")
      .def_readonly("mesh", &GeometryVehicle::mesh, "The mesh [m]")
      .def_readonly("mass", &GeometryVehicle::mass, "Mass [kg], centre of mass [m], inertia [kg m^2]")
      .def_readonly("reference_area", &GeometryVehicle::reference_area, "S [m^2]")
      .def_readonly("reference_length", &GeometryVehicle::reference_length, "l [m]")
      .def_readonly("flow", &GeometryVehicle::flow, "Free-stream conditions")
      .def_readonly("surface", &GeometryVehicle::surface, "Gas-surface interaction")
      .def_readonly("source", &GeometryVehicle::source, "Where the description came from")
      .def_readonly("center_of_mass_outside", &GeometryVehicle::center_of_mass_outside,
                    "The file's center_of_mass_outside: the centre of mass may lie outside the mesh's bounding box");
  m.def("parse_vehicle", &parse_vehicle, "text"_a, "source"_a = "vehicle", py::call_guard<Interruptible>(),
        "Parses a vehicle TOML text; `source` names it in messages.");
  m.def("load_vehicle", &load_vehicle, "path"_a, py::call_guard<Interruptible>(), "Reads a vehicle TOML file (docs/aero.md).");

  m.attr("max_trim_angle") = max_trim_angle;
  py::class_<CouplingOptions>(m, "CouplingOptions", "Shadowing, orbit samples and threads of couple_geometry.")
      .def(py::init([](bool ray_cast_shadows, bool back_face_flux, int orbit_samples, int threads, bool co_rotating) {
             CouplingOptions o{ray_cast_shadows, back_face_flux, orbit_samples, threads, co_rotating};
             validate(o);
             return o;
           }),
           "ray_cast_shadows"_a = CouplingOptions{}.ray_cast_shadows,
           "back_face_flux"_a = CouplingOptions{}.back_face_flux, "orbit_samples"_a = CouplingOptions{}.orbit_samples,
           "threads"_a = CouplingOptions{}.threads, "co_rotating"_a = CouplingOptions{}.co_rotating)
      .def_readonly("ray_cast_shadows", &CouplingOptions::ray_cast_shadows, "Hide panels behind other parts (ray casting)")
      .def_readonly("back_face_flux", &CouplingOptions::back_face_flux, "Thermal flux on panels facing away from the flow")
      .def_readonly("orbit_samples", &CouplingOptions::orbit_samples, "Points from perigee to apogee where the coefficients are reported [-]")
      .def_readonly("threads", &CouplingOptions::threads, "OpenMP threads of the curves (0: all) [-]")
      .def_readonly("co_rotating", &CouplingOptions::co_rotating,
                    "The flow speed is the speed through the co-rotating air |v_rel| (else v)");
  py::class_<OrbitAeroSample>(m, "OrbitAeroSample", "The coefficients at one point of the orbit.")
      .def_readonly("time", &OrbitAeroSample::time, "t [s] from apogee")
      .def_readonly("altitude", &OrbitAeroSample::altitude, "[m]")
      .def_readonly("flow", &OrbitAeroSample::flow,
                    "V [m/s] through the air (|v_rel| with co-rotation); T [K] and M [kg/mol] of the density profile there, or of the vehicle")
      .def_readonly("speed_ratio", &OrbitAeroSample::speed_ratio, "s [-]")
      .def_readonly("trim", &OrbitAeroSample::trim, "the trim followed from perigee")
      .def_readonly("drag", &OrbitAeroSample::drag, "C_D [-] at that trim");
  py::class_<GeometryCoupling, std::shared_ptr<GeometryCoupling>>(
      m, "GeometryCoupling", "The pitch model's vehicle and coefficients from a geometry vehicle (docs/aero.md).")
      .def_readonly("source", &GeometryCoupling::source, "The vehicle file the geometry came from")
      .def_readonly("triangles", &GeometryCoupling::triangles, "Triangles of the vehicle mesh [-]")
      .def_readonly("mass", &GeometryCoupling::mass, "Mass properties of the vehicle (kg, m, kg m^2)")
      .def_readonly("vehicle", &GeometryCoupling::vehicle, "S, l; J = I_yy, I_xx, I_zz of the mass model")
      .def_readonly("coefficients", &GeometryCoupling::coefficients, "C_ma [1/rad], C_mq at the perigee trim; C_madot = 0")
      .def_property_readonly("lateral", [](const GeometryCoupling& g) {
        const AeroCoefficients& c = g.coefficients;
        return LateralDerivatives{c.clbeta, c.cnbeta, c.clp, c.clr, c.cnp, c.cnr};
      }, "C_lbeta ... C_nr at the perigee trim (docs/attitude.md's convention)")
      .def_readonly("trim", &GeometryCoupling::trim, "the perigee trim the linear model is taken about")
      .def_readonly("trims", &GeometryCoupling::trims, "every trim of the perigee curve")
      .def_readonly("curve", &GeometryCoupling::curve, "the perigee curve, -180..180 deg in 1 deg steps")
      .def_readonly("options", &GeometryCoupling::options, "the perigee evaluation's AeroOptions")
      .def_readonly("speed_ratio", &GeometryCoupling::speed_ratio, "s at perigee [-]")
      .def_property_readonly("flow_source", [](const GeometryCoupling& g) { return to_string(g.flow_source); },
                             "Where T and M came from: 'profile' (its columns) or 'vehicle' (the vehicle file's [flow])")
      .def_readonly("flow_origin", &GeometryCoupling::flow_origin, "The same for people: which profile or file")
      .def_readonly("along_orbit", &GeometryCoupling::along_orbit, "OrbitAeroSample list, perigee first")
      .def_readonly("coupling", &GeometryCoupling::coupling, "The CouplingOptions used")
      .def("__repr__", [](const GeometryCoupling& g) {
        return "GeometryCoupling(" + g.source + ", " + std::to_string(g.triangles) + " triangles, C_ma=" +
               with_unit(g.coefficients.cma, "1/rad") + ", C_mq=" + format_value(g.coefficients.cmq) + " at alpha=" +
               with_unit(g.trim.alpha * 180 / pi, "deg") + " (" + (g.trim.stable ? "stable" : "unstable") + "), J=" +
               with_unit(g.vehicle.inertia, "kg m^2") + ", s=" + format_value(g.speed_ratio) + " at perigee)";
      });
  m.def("couple_geometry",
        [](const GeometryVehicle& vehicle, const Orbit& orbit, const CouplingOptions& options,
           const std::optional<DensityProfile>& profile) {
          return std::make_shared<GeometryCoupling>(profile ? couple_geometry(vehicle, orbit, *profile, options)
                                                            : couple_geometry(vehicle, orbit, options));
        },
        "vehicle"_a, "orbit"_a, "options"_a = CouplingOptions{}, "profile"_a = py::none(),
        py::call_guard<py::gil_scoped_release>(),
        "The pitch model's vehicle and coefficients from `vehicle` on `orbit` (what aero.model = 'geometry' "
        "does at perigee); T [K] and M [kg/mol] from `profile` (a DensityProfile) when it has both columns, else "
        "from the vehicle's [flow].");
  m.def("nearest_trim", &nearest_trim, "trims"_a, "alpha"_a, "The trim nearest alpha [rad] (stable on a tie).");
}

}  // namespace dipte::bindings
