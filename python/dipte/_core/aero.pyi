"""
Aerodynamic coefficients from the geometry (docs/aero.md)
"""
from __future__ import annotations
import collections.abc
import dipte._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['AeroCurve', 'AeroOptions', 'AeroPoint', 'Box', 'CouplingOptions', 'FlowConditions', 'FlowPoint', 'GasSurface', 'GeometryCoupling', 'GeometryVehicle', 'LateralDerivatives', 'MassPart', 'MassProperties', 'OrbitAeroSample', 'PanelAero', 'Plate', 'RearPanels', 'TriangleMesh', 'Trim', 'box_mesh', 'combine', 'couple_geometry', 'gas_constant', 'load_vehicle', 'max_mesh_file_bytes', 'max_mesh_triangles', 'max_trim_angle', 'nearest_trim', 'parse_obj', 'parse_stl', 'parse_vehicle', 'plate_mesh', 'plate_part', 'point_part', 'read_mesh', 'rear_panel_plates', 'require_center_of_mass_inside', 'solid_box_part', 'solid_mesh_part', 'vehicle_from']
class TriangleMesh:
    """
    Triangle mesh in body axes [m], wound outward.
    """
    def __getstate__(self) -> tuple[list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]], list[typing.Annotated[list[int], "FixedSize(3)"]], str]:
        ...
    def __init__(self, vertices: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 3]"], triangles: typing.Annotated[numpy.typing.ArrayLike, numpy.int32, "[m, 3]"], source: str = 'mesh') -> None:
        """
        From an (n, 3) array of vertices [m] and an (m, 3) array of 0-based vertex indices.
        """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def area(self) -> float:
        """
        surface area [m^2]
        """
    def bounds(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        """
        (min, max) corners [m]
        """
    def closed(self) -> bool:
        """
        Whether every edge is traversed as often one way as the other (a closed surface wound consistently)
        """
    def enclosed_volume(self) -> float:
        """
        [m^3], > 0 for a closed mesh wound outward
        """
    def merged(self, other: TriangleMesh) -> TriangleMesh:
        """
        This mesh and another as one
        """
    def panels(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        (centroids (m, 3) [m], outward unit normals (m, 3), areas (m,) [m^2])
        """
    @property
    def source(self) -> str:
        """
        Where the mesh came from
        """
    @property
    def triangles(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 3]"]:
        """
        (m, 3) 0-based vertex indices [-]
        """
    @property
    def vertices(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        (n, 3) [m]
        """
class Box:
    """
    Solid box with edges along the body axes [m].
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., size: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., divisions: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def divisions(self) -> int:
        """
        Each face split into divisions x divisions squares [-] (2 triangles each)
        """
    @property
    def size(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Edge lengths [m]
        """
class Plate:
    """
    Flat rectangle center + a edge_a + b edge_b, |a|, |b| <= 1/2 [m], both sides.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], edge_a: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], edge_b: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], divisions_a: typing.SupportsInt | typing.SupportsIndex = 1, divisions_b: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def edge_a(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        First edge vector [m]
        """
    @property
    def edge_b(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Second edge vector [m]
        """
class RearPanels:
    """
    Panels hinged at the rear edges of a box's long faces.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, count: typing.SupportsInt | typing.SupportsIndex = 4, panel_length: typing.SupportsFloat | typing.SupportsIndex = 0.2, panel_width: typing.SupportsFloat | typing.SupportsIndex = 0.1, hinge_angle: typing.SupportsFloat | typing.SupportsIndex = 0.5235987755982988, divisions: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        lengths [m], hinge_angle [rad] (0 trails aft, pi/2 across the flow)
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
class MassProperties:
    """
    Mass [kg], centre of mass [m], inertia about it [kg m^2].
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, mass: typing.SupportsFloat | typing.SupportsIndex, center_of_mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], inertia: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def center_of_mass(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        Inertia tensor about the centre of mass [kg m^2]
        """
    @property
    def mass(self) -> float:
        """
        [kg]
        """
class MassPart:
    """
    One uniform part: mass [kg], centroid [m], second central moment [m^2].
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def centroid(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def mass(self) -> float:
        """
        [kg]
        """
    @property
    def second_moment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        Second central moment of the part's mass distribution per unit mass [m^2]
        """
class FlowConditions:
    """
    Free-stream magnitudes.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, speed: typing.SupportsFloat | typing.SupportsIndex = 7800.0, temperature: typing.SupportsFloat | typing.SupportsIndex = 1000.0, molar_mass: typing.SupportsFloat | typing.SupportsIndex = 0.016) -> None:
        """
        speed [m/s], temperature [K], molar_mass [kg/mol]
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def molar_mass(self) -> float:
        """
        [kg/mol]
        """
    @property
    def speed(self) -> float:
        """
        [m/s]
        """
    @property
    def speed_ratio(self) -> float:
        """
        s = V / thermal_speed [-]
        """
    @property
    def temperature(self) -> float:
        """
        [K]
        """
    @property
    def thermal_speed(self) -> float:
        """
        sqrt(2 R T / M) [m/s]
        """
class GasSurface:
    """
    Gas-surface interaction model and its coefficients.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, model: typing.Literal['sentman', 'schaaf_chambre', 'specular'] = 'sentman', energy_accommodation: typing.SupportsFloat | typing.SupportsIndex = 1.0, normal_accommodation: typing.SupportsFloat | typing.SupportsIndex = 1.0, tangential_accommodation: typing.SupportsFloat | typing.SupportsIndex = 1.0, wall_temperature: typing.SupportsFloat | typing.SupportsIndex = 300.0) -> None:
        """
        model: 'sentman', 'schaaf_chambre' or 'specular'; wall_temperature [K]
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def energy_accommodation(self) -> float:
        """
        alpha_E [-] in [0, 1] (Sentman)
        """
    @property
    def model(self) -> str:
        """
        'sentman', 'schaaf_chambre' or 'specular'
        """
    @property
    def normal_accommodation(self) -> float:
        """
        sigma_n [-] in [0, 2] (Schaaf and Chambre)
        """
    @property
    def tangential_accommodation(self) -> float:
        """
        sigma_t [-] in [0, 2] (Schaaf and Chambre)
        """
    @property
    def wall_temperature(self) -> float:
        """
        [K]
        """
class AeroOptions:
    """
    Reference, moment centre, flow, surface and shadowing.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, reference_area: typing.SupportsFloat | typing.SupportsIndex = 0.01, reference_length: typing.SupportsFloat | typing.SupportsIndex = 0.1, center_of_mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., surface: GasSurface = ..., flow: FlowConditions = ..., ray_cast_shadows: bool = True, back_face_flux: bool = True, open_mesh: bool = False, center_of_mass_outside: bool = False) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def back_face_flux(self) -> bool:
        """
        Panels facing away from the flow receive the thermal molecules that overtake them (exact free-molecular flux for an unobstructed panel; what the sphere's closed form includes). false: they receive nothing, the usual hyperthermal simplification.
        """
    @property
    def center_of_mass(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [m]
        """
    @property
    def center_of_mass_outside(self) -> bool:
        """
        The centre of mass may lie outside the mesh's bounding box
        """
    @property
    def flow(self) -> FlowConditions:
        """
        Free-stream conditions (speed [m/s], temperature [K], molar mass [kg/mol])
        """
    @property
    def open_mesh(self) -> bool:
        """
        The mesh may be open or inconsistently wound (no mass properties follow from it)
        """
    @property
    def ray_cast_shadows(self) -> bool:
        """
        hide panels behind other parts (false: none hidden)
        """
    @property
    def reference_area(self) -> float:
        """
        S [m^2]
        """
    @property
    def reference_length(self) -> float:
        """
        l [m]
        """
    @property
    def surface(self) -> GasSurface:
        """
        Gas-surface interaction
        """
class AeroPoint:
    """
    Coefficients at one attitude (docs/aero.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        [rad]
        """
    @property
    def drag(self) -> float:
        """
        C_D [-]
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        F / (q S) in body axes [-]
        """
    @property
    def lift(self) -> float:
        """
        C_L [-]
        """
    @property
    def moment(self) -> float:
        """
        C_m [-]
        """
    @property
    def moment_slope(self) -> float:
        """
        dC_m/dalpha [1/rad]
        """
    @property
    def moment_vector(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        M / (q S l) in body axes [-]
        """
    @property
    def pitch_damping(self) -> float:
        """
        C_mq [-]
        """
    @property
    def pitch_rate(self) -> float:
        """
        q_hat = omega_y l / (2 V) [-]
        """
    @property
    def shadowed(self) -> int:
        """
        Panels hidden by ray casting [-]
        """
class AeroCurve:
    """
    Coefficients over many angles (arrays).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        [rad]
        """
    @property
    def drag(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        C_D [-] at each angle
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n, 3) F / (q S) in body axes [-]
        """
    @property
    def lift(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        C_L [-] at each angle
        """
    @property
    def moment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        C_m [-] at each angle
        """
    @property
    def moment_slope(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        [1/rad]
        """
    @property
    def moment_vector(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n, 3) M / (q S l) in body axes [-]
        """
    @property
    def pitch_damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        C_mq [-] at each angle
        """
    @property
    def shadowed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        Panels hidden by ray casting at each angle [-]
        """
class FlowPoint:
    """
    Force and moment at any flow direction and body rate (body axes of docs/aero.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        F / (q S) [-]
        """
    @property
    def moment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        M / (q S l) about the centre of mass [-]
        """
    @property
    def shadowed(self) -> int:
        """
        Panels hidden by ray casting [-]
        """
class LateralDerivatives:
    """
    C_lbeta, C_nbeta [1/rad], C_lp, C_lr, C_np, C_nr [-] in the three-axis convention (docs/attitude.md): L = q S l (C_lbeta beta + C_lp p^ + C_lr r^), N likewise.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def as_dict(self) -> dict:
        """
        The six as a dict
        """
    @property
    def clbeta(self) -> float:
        """
        dC_l/dbeta [1/rad]
        """
    @property
    def clp(self) -> float:
        """
        dC_l/dp^ [-]
        """
    @property
    def clr(self) -> float:
        """
        dC_l/dr^ [-]
        """
    @property
    def cnbeta(self) -> float:
        """
        dC_n/dbeta [1/rad] (> 0 restores yaw)
        """
    @property
    def cnp(self) -> float:
        """
        dC_n/dp^ [-]
        """
    @property
    def cnr(self) -> float:
        """
        dC_n/dr^ [-]
        """
class Trim:
    """
    An equilibrium C_m = 0.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha(self) -> float:
        """
        [rad]
        """
    @property
    def moment_slope(self) -> float:
        """
        C_ma [1/rad]
        """
    @property
    def pitch_damping(self) -> float:
        """
        C_mq [-]
        """
    @property
    def stable(self) -> bool:
        """
        C_m falls through zero as alpha grows (a restoring moment)
        """
class PanelAero:
    """
    Free-molecular panel aerodynamics of a mesh.
    """
    def __getstate__(self) -> tuple[TriangleMesh, AeroOptions]:
        ...
    def __init__(self, mesh: TriangleMesh, options: AeroOptions) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def at(self, alpha: typing.SupportsFloat | typing.SupportsIndex, pitch_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, derivatives: bool = True) -> AeroPoint:
        """
        at alpha [rad] and q_hat [-]
        """
    def at_flow(self, direction: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], rate: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> FlowPoint:
        """
        Force and moment moving along `direction` (normalised) at the body rate omega l / (2 V) [-]
        """
    def curve(self, alpha: numpy.typing.ArrayLike, derivatives: bool = True, threads: typing.SupportsInt | typing.SupportsIndex = 0) -> AeroCurve:
        """
        at() for every alpha [rad], in parallel
        """
    def lateral_derivatives(self, alpha: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> LateralDerivatives:
        """
        C_lbeta ... C_nr at alpha [rad] in the three-axis convention (docs/attitude.md)
        """
    def pressure(self, alpha: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        C_p per panel at alpha [rad]
        """
    def shadow(self, alpha: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.uint8]:
        """
        1 per panel hidden by ray casting at alpha [rad]
        """
    def trims(self, curve: AeroCurve) -> list[Trim]:
        """
        Equilibria C_m = 0 over alpha, each with C_ma [1/rad] and its stability
        """
    @property
    def mesh(self) -> TriangleMesh:
        """
        The mesh [m]
        """
    @property
    def options(self) -> AeroOptions:
        """
        Reference, moment centre, flow, surface and shadowing
        """
    @property
    def speed_ratio(self) -> float:
        """
        s = V / sqrt(2 R T / M) [-]
        """
class GeometryVehicle:
    """
    A vehicle from a TOML description.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def center_of_mass_outside(self) -> bool:
        """
        The file's center_of_mass_outside: the centre of mass may lie outside the mesh's bounding box
        """
    @property
    def flow(self) -> FlowConditions:
        """
        Free-stream conditions
        """
    @property
    def mass(self) -> MassProperties:
        """
        Mass [kg], centre of mass [m], inertia [kg m^2]
        """
    @property
    def mesh(self) -> TriangleMesh:
        """
        The mesh [m]
        """
    @property
    def reference_area(self) -> float:
        """
        S [m^2]
        """
    @property
    def reference_length(self) -> float:
        """
        l [m]
        """
    @property
    def source(self) -> str:
        """
        Where the description came from
        """
    @property
    def surface(self) -> GasSurface:
        """
        Gas-surface interaction
        """
class CouplingOptions:
    """
    Shadowing, orbit samples and threads of couple_geometry.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, ray_cast_shadows: bool = True, back_face_flux: bool = True, orbit_samples: typing.SupportsInt | typing.SupportsIndex = 9, threads: typing.SupportsInt | typing.SupportsIndex = 0, co_rotating: bool = True) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def back_face_flux(self) -> bool:
        """
        Thermal flux on panels facing away from the flow
        """
    @property
    def co_rotating(self) -> bool:
        """
        The flow speed is the speed through the co-rotating air |v_rel| (else v)
        """
    @property
    def orbit_samples(self) -> int:
        """
        Points from perigee to apogee where the coefficients are reported [-]
        """
    @property
    def ray_cast_shadows(self) -> bool:
        """
        Hide panels behind other parts (ray casting)
        """
    @property
    def threads(self) -> int:
        """
        OpenMP threads of the curves (0: all) [-]
        """
class OrbitAeroSample:
    """
    The coefficients at one point of the orbit.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def altitude(self) -> float:
        """
        [m]
        """
    @property
    def drag(self) -> float:
        """
        C_D [-] at that trim
        """
    @property
    def flow(self) -> FlowConditions:
        """
        V [m/s] through the air (|v_rel| with co-rotation); T [K] and M [kg/mol] of the density profile there, or of the vehicle
        """
    @property
    def speed_ratio(self) -> float:
        """
        s [-]
        """
    @property
    def time(self) -> float:
        """
        t [s] from apogee
        """
    @property
    def trim(self) -> Trim:
        """
        the trim followed from perigee
        """
class GeometryCoupling:
    """
    The pitch model's vehicle and coefficients from a geometry vehicle (docs/aero.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def along_orbit(self) -> list[OrbitAeroSample]:
        """
        OrbitAeroSample list, perigee first
        """
    @property
    def coefficients(self) -> dipte._core.AeroCoefficients:
        """
        C_ma [1/rad], C_mq at the perigee trim; C_madot = 0
        """
    @property
    def coupling(self) -> CouplingOptions:
        """
        The CouplingOptions used
        """
    @property
    def curve(self) -> AeroCurve:
        """
        the perigee curve, -180..180 deg in 1 deg steps
        """
    @property
    def flow_origin(self) -> str:
        """
        The same for people: which profile or file
        """
    @property
    def flow_source(self) -> str:
        """
        Where T and M came from: 'profile' (its columns) or 'vehicle' (the vehicle file's [flow])
        """
    @property
    def lateral(self) -> LateralDerivatives:
        """
        C_lbeta ... C_nr at the perigee trim (docs/attitude.md's convention)
        """
    @property
    def mass(self) -> MassProperties:
        """
        Mass properties of the vehicle (kg, m, kg m^2)
        """
    @property
    def options(self) -> AeroOptions:
        """
        the perigee evaluation's AeroOptions
        """
    @property
    def source(self) -> str:
        """
        The vehicle file the geometry came from
        """
    @property
    def speed_ratio(self) -> float:
        """
        s at perigee [-]
        """
    @property
    def triangles(self) -> int:
        """
        Triangles of the vehicle mesh [-]
        """
    @property
    def trim(self) -> Trim:
        """
        the perigee trim the linear model is taken about
        """
    @property
    def trims(self) -> list[Trim]:
        """
        every trim of the perigee curve
        """
    @property
    def vehicle(self) -> dipte._core.Vehicle:
        """
        S, l; J = I_yy, I_xx, I_zz of the mass model
        """
def box_mesh(box: Box) -> TriangleMesh:
    """
    The triangle mesh [m] of a box, wound outward.
    """
def combine(parts: collections.abc.Sequence[MassPart]) -> MassProperties:
    """
    Mass properties of the parts together (parallel axes).
    """
def couple_geometry(vehicle: GeometryVehicle, orbit: dipte._core.Orbit, options: CouplingOptions = ..., profile: dipte._core.DensityProfile | None = None) -> GeometryCoupling:
    """
    The pitch model's vehicle and coefficients from `vehicle` on `orbit` (what aero.model = 'geometry' does at perigee); T [K] and M [kg/mol] from `profile` (a DensityProfile) when it has both columns, else from the vehicle's [flow].
    """
def load_vehicle(path: str) -> GeometryVehicle:
    """
    Reads a vehicle TOML file (docs/aero.md).
    """
def nearest_trim(trims: collections.abc.Sequence[Trim], alpha: typing.SupportsFloat | typing.SupportsIndex) -> Trim:
    """
    The trim nearest alpha [rad] (stable on a tie).
    """
def parse_obj(text: str, scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, source: str = 'OBJ text') -> TriangleMesh:
    """
    Mesh from Wavefront OBJ text; scale converts file units to m.
    """
def parse_stl(data: bytes, scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, source: str = 'STL data') -> TriangleMesh:
    """
    Mesh from ASCII or binary STL bytes.
    """
def parse_vehicle(text: str, source: str = 'vehicle') -> GeometryVehicle:
    """
    Parses a vehicle TOML text; `source` names it in messages.
    """
def plate_mesh(plate: Plate) -> TriangleMesh:
    """
    The triangle mesh [m] of a plate, both sides.
    """
def plate_part(plate: Plate, mass: typing.SupportsFloat | typing.SupportsIndex) -> MassPart:
    """
    A thin uniform plate of mass [kg] as a mass part.
    """
def point_part(position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], mass: typing.SupportsFloat | typing.SupportsIndex) -> MassPart:
    """
    A point mass [kg] at position [m].
    """
def read_mesh(path: str, scale: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> TriangleMesh:
    """
    Mesh from a .obj or .stl file (a regular file of at most max_mesh_file_bytes).
    """
def rear_panel_plates(body: Box, panels: RearPanels) -> list[Plate]:
    """
    The rear solar panels of a box body as plates [m].
    """
def require_center_of_mass_inside(mesh: TriangleMesh, point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], what: str) -> None:
    """
    InputError naming `what`, the point [m] and the box unless the point lies in the mesh's bounding box.
    """
def solid_box_part(box: Box, mass: typing.SupportsFloat | typing.SupportsIndex) -> MassPart:
    """
    A solid uniform box of mass [kg] as a mass part.
    """
def solid_mesh_part(mesh: TriangleMesh, mass: typing.SupportsFloat | typing.SupportsIndex) -> MassPart:
    """
    A solid uniform body inside a closed mesh, of mass [kg], as a mass part.
    """
def vehicle_from(properties: MassProperties, reference_area: typing.SupportsFloat | typing.SupportsIndex, reference_length: typing.SupportsFloat | typing.SupportsIndex) -> dipte._core.Vehicle:
    """
    The pitch model's Vehicle: J = I_yy, I_xx, I_zz from the tensor's diagonal.
    """
gas_constant: float = 8.31446261815324
max_mesh_file_bytes: int = 1000000084
max_mesh_triangles: int = 20000000
max_trim_angle: float = 0.17453292519943295
