"""Aerodynamic coefficients from the vehicle's geometry in free-molecular flow (docs/aero.md).

A vehicle is a triangle mesh in body axes (x along the flow at alpha = 0, y the pitch axis,
z completing the triad; m) with its mass properties: from a TOML description of boxes,
plates and rear panels (``load_vehicle``, e.g. data/vehicle_3u_rear_panels.toml) or from an
OBJ/STL mesh (``mesh_vehicle``). ``aero_database`` computes C_D, C_L, C_m over alpha, the
trims, C_ma = dC_m/dalpha [1/rad] and C_mq = dC_m/dq_hat (q_hat = omega_y l / (2 V)), the
pitch model's conventions (docs/model.md); C_madot = 0 in free-molecular flow. The
``AeroDatabase`` records every input beside the arrays and writes .npz and .csv atomically.
Angles in degrees appear only where a name says so (``alpha_deg``).
"""
from __future__ import annotations

import csv
import io
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ._core import InputError, Vehicle, __version__, choices
from ._core import aero as _aero
from ._export import Variable, dataframe, dataset, html_table, number, span
from ._files import NpzReader, atomic_write_bytes, write_npz

#: The engine's defaults (cpp/include/dipte/aero/gas_surface.hpp), read from it, not repeated.
DEFAULT_FLOW = {k: getattr(_aero.FlowConditions(), k) for k in ("speed", "temperature", "molar_mass")}
DEFAULT_SURFACE = {k: getattr(_aero.GasSurface(), k) for k in (
    "model", "energy_accommodation", "normal_accommodation", "tangential_accommodation", "wall_temperature")}
#: The gas-surface models, from the engine's table (dipte._core.choices()).
GAS_SURFACE_MODELS = tuple(name for name, _ in choices()["gas_surface_model"])
#: The default angle grid: -180..180 deg in 1 deg steps (361 angles).
DEFAULT_ALPHA_DEG = np.linspace(-180.0, 180.0, 361)


@dataclass
class AeroVehicle:
    """A mesh with its mass properties, reference area and length, and its flow and surface.

    The flow and surface its description carries (None: the defaults).

    Parameters
    ----------
    mesh : TriangleMesh
        The triangles in body axes [m].
    mass : MassProperties or None
        Mass [kg] and inertia [kg m^2]; None: aerodynamics only.
    center_of_mass : numpy.ndarray
        [m], body axes.
    reference_area : float
        S [m^2].
    reference_length : float
        l [m].
    flow : FlowConditions, optional
        The description's flow (None: the defaults).
    surface : GasSurface, optional
        The description's gas-surface interaction (None: the defaults).
    source : str
        The file it was read from.
    description : dict
        The description's text (e.g. vehicle_toml), for the reports.
    open_mesh : bool
        The mesh may be open (refused otherwise).
    center_of_mass_outside : bool
        The centre of mass may lie outside the mesh's bounding box (refused otherwise).
    """

    mesh: _aero.TriangleMesh
    mass: _aero.MassProperties | None
    center_of_mass: np.ndarray
    reference_area: float = 0.01
    reference_length: float = 0.1
    flow: _aero.FlowConditions | None = None
    surface: _aero.GasSurface | None = None
    source: str = ""
    description: dict = field(default_factory=dict)
    open_mesh: bool = False
    center_of_mass_outside: bool = False

    def __repr__(self) -> str:
        mass = f"mass {self.mass.mass:.6g} kg" if self.mass is not None else "no mass properties"
        return (f"AeroVehicle({self.source!r}, {len(self.mesh)} triangles, {mass}, S_ref {self.reference_area:g} m^2, "
                f"l_ref {self.reference_length:g} m{', open mesh' if self.open_mesh else ''})")

    def _repr_html_(self) -> str:
        rows = [("source", self.source), ("triangles", number(len(self.mesh))),
                ("closed", number(bool(self.mesh.closed()))), ("area", number(self.mesh.area(), "m^2")),
                ("mass", number(self.mass.mass, "kg") if self.mass is not None else "none"),
                ("centre of mass", ", ".join(f"{x:.6g}" for x in np.asarray(self.center_of_mass)) + " m"),
                ("S_ref", number(self.reference_area, "m^2")), ("l_ref", number(self.reference_length, "m"))]
        return html_table("AeroVehicle", rows)

    def pitch_vehicle(self) -> Vehicle:
        """The pitch model's Vehicle (S, l, J = I_yy, I_xx, I_zz); needs mass properties.

        Returns
        -------
        Vehicle
            For make_model(vehicle=...).
        """
        if self.mass is None:
            raise InputError(f"{self.source}: no mass properties (give a mass for the mesh, or inertias)")
        return _aero.vehicle_from(self.mass, self.reference_area, self.reference_length)


def load_vehicle(path) -> AeroVehicle:
    """A vehicle from a TOML description (boxes, plates, rear panels, point masses).

    See data/vehicle_3u_rear_panels.toml and docs/aero.md.

    Parameters
    ----------
    path : str or os.PathLike
        The TOML file.

    Returns
    -------
    AeroVehicle
        The mesh with its mass properties, reference area and length, flow and surface.

    Examples
    --------
    >>> from dipte import aero
    >>> v = aero.load_vehicle("data/vehicle_3u_rear_panels.toml")
    """
    path = str(path)
    v = _aero.load_vehicle(path)
    text = Path(path).read_text(encoding="ascii")
    return AeroVehicle(mesh=v.mesh, mass=v.mass, center_of_mass=np.asarray(v.mass.center_of_mass),
                       reference_area=v.reference_area, reference_length=v.reference_length,
                       flow=v.flow, surface=v.surface, source=path, description={"vehicle_toml": text},
                       center_of_mass_outside=v.center_of_mass_outside)


def mesh_vehicle(path, scale: float = 1.0, center_of_mass=None, mass: float | None = None,
                 inertia=None, reference_area: float = 0.01, reference_length: float = 0.1,
                 open_mesh: bool = False, center_of_mass_outside: bool = False) -> AeroVehicle:
    """A vehicle from an OBJ or STL file (file units times `scale` = m).

    The mesh must be closed and wound consistently, without duplicated triangles, and the
    centre of mass inside its bounding box (docs/aero.md, "Geometry"); open_mesh=True and
    center_of_mass_outside=True say otherwise on purpose. Mass properties: with `inertia` and
    `mass` as given, about `center_of_mass`; with `mass` alone, a uniform solid of the closed
    mesh (its inertia moved to `center_of_mass`, when given, by the parallel-axis theorem);
    without either, none (aerodynamics only). An open mesh encloses no solid: it needs
    `center_of_mass`, and for mass properties all three.

    Parameters
    ----------
    path : str or os.PathLike
        The OBJ or STL file.
    scale : float
        Metres per file unit [m].
    center_of_mass : array_like, optional
        The centre of mass [m] in body axes (default the enclosed solid's centroid).
    mass : float, optional
        The mass [kg].
    inertia : array_like, optional
        Principal I_xx, I_yy, I_zz [kg m^2] in body axes.
    reference_area : float
        S [m^2].
    reference_length : float
        l [m].
    open_mesh : bool
        The mesh may be open (refused otherwise).
    center_of_mass_outside : bool
        The centre of mass may lie outside the mesh's bounding box.

    Returns
    -------
    AeroVehicle
        The vehicle.
    """
    mesh = _aero.read_mesh(str(path), scale)
    com = None if center_of_mass is None else np.asarray(center_of_mass, dtype=float).reshape(3)
    if open_mesh and (com is None or (mass is not None and inertia is None)):
        raise InputError(f"{mesh.source}: an open mesh (open_mesh) encloses no solid, so neither a centre of "
                         "mass nor inertias follow from it: give center_of_mass [m], and for the pitch model "
                         "mass [kg] and inertia [kg m^2] too")
    props = None
    if inertia is not None:
        if mass is None or com is None:
            raise InputError("given inertias need the mass [kg] and the centre of mass [m] too")
        props = _aero.MassProperties(float(mass), com, np.diag(np.asarray(inertia, dtype=float).reshape(3)))
    elif mass is not None:
        solid = _aero.combine([_aero.solid_mesh_part(mesh, float(mass))])
        props = solid if com is None else _aero.MassProperties(
            solid.mass, com, _shift_inertia(solid, com))
    if com is None:
        com = (np.asarray(props.center_of_mass) if props is not None
               else np.asarray(_aero.solid_mesh_part(mesh, 1.0).centroid))
    return AeroVehicle(mesh=mesh, mass=props, center_of_mass=com, reference_area=reference_area,
                       reference_length=reference_length, source=str(path),
                       description={"mesh_file": str(path), "scale": scale, "open_mesh": bool(open_mesh),
                                    "center_of_mass_outside": bool(center_of_mass_outside)},
                       open_mesh=bool(open_mesh), center_of_mass_outside=bool(center_of_mass_outside))


def _shift_inertia(props, point) -> np.ndarray:
    """Inertia about `point` [m] from the one about the centre of mass (parallel axes)."""
    d = np.asarray(point) - np.asarray(props.center_of_mass)
    return np.asarray(props.inertia) + props.mass * (d @ d * np.eye(3) - np.outer(d, d))


@dataclass
class AeroDatabase:
    """C_D, C_L, C_m over alpha with derivatives, trims and every input (docs/aero.md).

    Parameters
    ----------
    alpha_deg : numpy.ndarray
        The angles [deg]; the arrays below have one value per angle.
    drag, lift, moment : numpy.ndarray
        C_D, C_L, C_m [-].
    moment_slope : numpy.ndarray
        dC_m/dalpha [1/rad].
    pitch_damping : numpy.ndarray
        C_mq [-].
    shadowed : numpy.ndarray
        Panels hidden [-].
    force : numpy.ndarray
        (n, 3) = F / (q S) [-] in body axes.
    moment_vector : numpy.ndarray
        (n, 3) = M / (q S l) [-] in body axes.
    trims : list of dict
        The trims (trim_dict).
    inputs : dict
        Every input.
    seconds : float
        Wall time [s].
    lateral : dict
        C_lbeta, C_nbeta [1/rad], C_lp, C_lr, C_np, C_nr [-] at alpha = 0 (at the perigee trim
        for a coupling's database) in the three-axis convention (docs/attitude.md); not kept by
        save_npz and save_csv (empty when loaded).
    cmadot : float
        C_madot [-]: 0, free-molecular flow keeps no memory of the angle-of-attack rate.
    """

    alpha_deg: np.ndarray
    drag: np.ndarray
    lift: np.ndarray
    moment: np.ndarray
    moment_slope: np.ndarray
    pitch_damping: np.ndarray
    shadowed: np.ndarray
    force: np.ndarray
    moment_vector: np.ndarray
    trims: list = field(default_factory=list)
    inputs: dict = field(default_factory=dict)
    seconds: float = float("nan")
    lateral: dict = field(default_factory=dict)

    #: Array names in the order files hold them.
    ARRAYS = ("alpha_deg", "drag", "lift", "moment", "moment_slope", "pitch_damping", "shadowed")

    @property
    def cma(self) -> float:
        """C_ma at alpha = 0 [1/rad] (the pitch model's small-angle coefficient).

        From the trim there if there is one, else from the curve's point at 0; NaN without
        alpha = 0.
        """
        for t in self.trims:
            if abs(t["alpha_deg"]) < 1e-9:
                return t["cma"]
        zero = np.flatnonzero(self.alpha_deg == 0)
        return float(self.moment_slope[zero[0]]) if zero.size else float("nan")

    @property
    def cmq(self) -> float:
        """C_mq at alpha = 0 [-]; NaN without alpha = 0 on the grid."""
        zero = np.flatnonzero(self.alpha_deg == 0)
        return float(self.pitch_damping[zero[0]]) if zero.size else float("nan")

    cmadot: float = 0.0  # free-molecular flow keeps no memory of the angle-of-attack rate

    def __repr__(self) -> str:
        a = np.asarray(self.alpha_deg)
        grid = f"{a.size} angles {a[0]:g}..{a[-1]:g} deg" if a.size else "no angles"
        stable = sum(1 for x in self.trims if x.get("stable"))
        return (f"AeroDatabase({grid}; C_ma {self.cma:.6g} /rad, C_mq {self.cmq:.6g} at alpha = 0; "
                f"{len(self.trims)} trims ({stable} stable))")

    def _repr_html_(self) -> str:
        rows = [("angles", span(self.alpha_deg, "deg")), ("C_ma at alpha = 0", number(self.cma, "1/rad")),
                ("C_mq at alpha = 0", number(self.cmq))]
        rows += [(f"trim at {x['alpha_deg']:.4g} deg", f"C_ma {x['cma']:.6g} /rad, "
                                                       f"{'stable' if x.get('stable') else 'unstable'}")
                 for x in self.trims[:6]]
        rows.append(("time", number(self.seconds, "s")))
        return html_table("AeroDatabase", rows)

    def _variables(self) -> tuple:
        dim = ("alpha_deg",)
        return [Variable("alpha", dim, self.alpha_deg, "deg", "angle of attack")], [
            Variable("drag", dim, self.drag, "-", "C_D"), Variable("lift", dim, self.lift, "-", "C_L"),
            Variable("moment", dim, self.moment, "-", "C_m"),
            Variable("moment_slope", dim, self.moment_slope, "1/rad", "dC_m/dalpha"),
            Variable("pitch_damping", dim, self.pitch_damping, "-", "C_mq"),
            Variable("shadowed", dim, self.shadowed, "-", "panels hidden from the flow"),
            Variable("force", dim, self.force, "-", "F / (q S) in body axes", components=("x", "y", "z"),
                     component_dim="body_axis"),
            Variable("moment_vector", dim, self.moment_vector, "-", "M / (q S l) in body axes",
                     components=("x", "y", "z"), component_dim="body_axis")]

    def _scalars(self) -> dict:
        return {**self.inputs, "cma": self.cma, "cmq": self.cmq, "cmadot": self.cmadot, "trims": self.trims,
                "lateral": self.lateral, "seconds": self.seconds}

    def to_xarray(self):
        """The database as an xarray Dataset.

        Needs xarray (pip install 'dipte[xarray]').

        Returns
        -------
        xarray.Dataset
            Dimension `alpha_deg` [deg], variables drag, lift, moment (C_D, C_L, C_m [-]),
            `moment_slope_per_rad` [1/rad], pitch_damping, shadowed, force and moment_vector over
            (alpha_deg, body_axis x, y, z); attrs: the inputs, C_ma, C_mq, C_madot, trims and
            lateral derivatives (JSON text).
        """
        coords, variables = self._variables()
        return dataset(coords, variables, self._scalars())

    def to_dataframe(self):
        """The database as a pandas DataFrame indexed by `alpha_deg` [deg].

        Needs pandas.

        Returns
        -------
        pandas.DataFrame
            The variables of to_xarray as columns (force_x ... moment_vector_z).
        """
        coords, variables = self._variables()
        return dataframe(coords, variables, self._scalars())

    def as_dict(self) -> dict:
        """Everything as plain Python (lists), for JSON.

        Returns
        -------
        dict
            The arrays, trims and inputs.
        """
        out = {k: np.asarray(getattr(self, k)).tolist() for k in self.ARRAYS}
        out.update(force=self.force.tolist(), moment_vector=self.moment_vector.tolist(), trims=self.trims,
                   cma=self.cma, cmq=self.cmq, cmadot=self.cmadot, lateral=self.lateral, inputs=self.inputs,
                   seconds=self.seconds)
        return out

    def summary(self) -> dict:
        """The figures a person reads.

        Returns
        -------
        dict
            Trims, C_ma, C_mq, the lateral derivatives, drag at alpha = 0, inputs.
        """
        zero = np.flatnonzero(self.alpha_deg == 0)
        return dict(trims=self.trims, cma=self.cma, cmq=self.cmq, cmadot=self.cmadot, lateral=self.lateral,
                    drag_at_zero=float(self.drag[zero[0]]) if zero.size else float("nan"),
                    angles=int(self.alpha_deg.size), seconds=self.seconds, inputs=self.inputs)

    def save_npz(self, path) -> Path:
        """NumPy .npz: every array, trims and inputs as JSON text; written atomically.

        Parameters
        ----------
        path : str or os.PathLike
            The file written (atomically).

        Returns
        -------
        pathlib.Path
            The path written.
        """
        arrays = {k: np.asarray(getattr(self, k)) for k in self.ARRAYS}
        arrays.update(force=self.force, moment_vector=self.moment_vector,
                      trims_json=np.array(json.dumps(self.trims)), inputs_json=np.array(json.dumps(self.inputs)))
        return write_npz(path, arrays)

    def save_csv(self, path) -> Path:
        """CSV: the header row, the inputs and trims as '# key = JSON' lines, one row per angle.

        numpy.genfromtxt(names=True) and pandas.read_csv(comment="#") read it as it is, like a
        chart's CSV.

        Parameters
        ----------
        path : str or os.PathLike
            The file written (atomically).

        Returns
        -------
        pathlib.Path
            The path written.
        """
        text = io.StringIO()
        writer = csv.writer(text, lineterminator="\n")
        writer.writerow(["alpha_deg", "C_D", "C_L", "C_m", "C_ma_per_rad", "C_mq", "shadowed_panels",
                         "C_X", "C_Y", "C_Z", "C_l", "C_m_y", "C_n"])
        for k, v in self.inputs.items():
            text.write(f"# {k} = {json.dumps(v)}\n")
        text.write(f"# trims = {json.dumps(self.trims)}\n")
        for i in range(self.alpha_deg.size):
            writer.writerow([repr(float(getattr(self, k)[i])) for k in self.ARRAYS[:6]] +
                            [int(self.shadowed[i])] + [repr(float(x)) for x in self.force[i]] +
                            [repr(float(x)) for x in self.moment_vector[i]])
        return atomic_write_bytes(path, text.getvalue().encode())

    @classmethod
    def load_npz(cls, path) -> "AeroDatabase":
        """An AeroDatabase read back from the .npz that save_npz wrote.

        The archive's decompressed size and every array header are checked before reading
        (NpzReader), then each array's dtype (float64 coefficients and angles, integer shadow
        counts), shape (one value per angle; 3 per angle for the force and moment vectors) and
        values (angles finite and strictly increasing as aero_database requires, coefficients
        finite, counts >= 0), and the trims and inputs as JSON of bounded depth.

        Parameters
        ----------
        path : str or os.PathLike or file
            A path or a binary file object.

        Returns
        -------
        AeroDatabase
            The database.

        Raises
        ------
        InputError
            For anything else, naming the file and the array.
        """
        with NpzReader(path, "aerodynamic database") as z:
            alpha = z.array("alpha_deg", "f", ndim=1, itemsize=8)
            n = alpha.shape
            if alpha.size == 0:
                raise z.error("has an empty array 'alpha_deg', expected at least one angle [deg]")
            z.finite("alpha_deg", alpha)
            steps = np.flatnonzero(np.diff(alpha) <= 0)
            if steps.size:
                k = int(steps[0])
                raise z.error(f"has array 'alpha_deg' not strictly increasing: {float(alpha[k + 1])!r} after "
                              f"{float(alpha[k])!r} at index {k + 1}")
            arrays = {}
            for k in cls.ARRAYS[1:]:
                if k == "shadowed":
                    a = z.array(k, "iu", shape=n)
                    if a.size and a.min() < 0:
                        raise z.error(f"has array 'shadowed' holding {int(a.min())}, expected panel counts >= 0")
                else:
                    a = z.array(k, "f", shape=n, itemsize=8)
                    z.finite(k, a)
                arrays[k] = a
            vectors = {}
            for k in ("force", "moment_vector"):
                vectors[k] = z.array(k, "f", shape=(n[0], 3), itemsize=8)
                z.finite(k, vectors[k])
            trims = z.json("trims_json", list)
            for i, t in enumerate(trims):
                if not (isinstance(t, dict) and set(t) == {"alpha_deg", "cma", "cmq", "stable"}
                        and all(isinstance(t[key], (int, float)) and not isinstance(t[key], bool)
                                and math.isfinite(t[key]) for key in ("alpha_deg", "cma", "cmq"))
                        and isinstance(t["stable"], bool)):
                    raise z.error(f"has array 'trims_json' whose trim {i} is {t!r}, expected "
                                  "{'alpha_deg', 'cma', 'cmq': finite numbers, 'stable': true or false}")
            return cls(alpha_deg=alpha, **arrays, **vectors, trims=trims, inputs=z.json("inputs_json"))


def make_panel_aero(vehicle: AeroVehicle, *, flow: dict | None = None, surface: dict | None = None,
                    center_of_mass=None, ray_cast_shadows: bool = True,
                    back_face_flux: bool = True) -> _aero.PanelAero:
    """The engine's PanelAero for `vehicle`.

    `flow` and `surface` entries override the vehicle's, which override the defaults.

    Parameters
    ----------
    vehicle : AeroVehicle
        The vehicle.
    flow : dict, optional
        The engine's names: speed [m/s], temperature [K], molar_mass [kg/mol].
    surface : dict, optional
        model, energy_accommodation, normal_accommodation, tangential_accommodation,
        wall_temperature [K].
    center_of_mass : array_like, optional
        The centre of mass the moments are about [m] (default the vehicle's).
    ray_cast_shadows : bool
        Shadow the panels that other triangles hide from the flow.
    back_face_flux : bool
        Panels facing away from the flow receive the thermal molecules that overtake them.

    Returns
    -------
    PanelAero
        dipte._core.aero.PanelAero.
    """
    flow_values = dict(DEFAULT_FLOW)
    if vehicle.flow is not None:
        flow_values.update(speed=vehicle.flow.speed, temperature=vehicle.flow.temperature,
                           molar_mass=vehicle.flow.molar_mass)
    surface_values = dict(DEFAULT_SURFACE)
    if vehicle.surface is not None:
        surface_values.update({k: getattr(vehicle.surface, k) for k in DEFAULT_SURFACE})
    flow_values.update({k: v for k, v in (flow or {}).items() if v is not None})
    surface_values.update({k: v for k, v in (surface or {}).items() if v is not None})
    unknown = set(flow_values) - set(DEFAULT_FLOW) | set(surface_values) - set(DEFAULT_SURFACE)
    if unknown:
        raise InputError(f"unknown flow or surface settings {sorted(unknown)}")
    com = vehicle.center_of_mass if center_of_mass is None else np.asarray(center_of_mass, dtype=float).reshape(3)
    options = _aero.AeroOptions(reference_area=vehicle.reference_area, reference_length=vehicle.reference_length,
                                center_of_mass=com, surface=_aero.GasSurface(**surface_values),
                                flow=_aero.FlowConditions(**flow_values), ray_cast_shadows=ray_cast_shadows,
                                back_face_flux=back_face_flux, open_mesh=vehicle.open_mesh,
                                center_of_mass_outside=vehicle.center_of_mass_outside)
    return _aero.PanelAero(vehicle.mesh, options)


def aero_database(vehicle: AeroVehicle, alpha_deg=None, *, flow: dict | None = None,
                  surface: dict | None = None, center_of_mass=None, ray_cast_shadows: bool = True,
                  back_face_flux: bool = True, threads: int = 0) -> AeroDatabase:
    """The aerodynamic database of `vehicle` over `alpha_deg` [deg].

    In parallel over the angles on `threads` threads.

    Parameters
    ----------
    vehicle : AeroVehicle
        The vehicle (load_vehicle, mesh_vehicle).
    alpha_deg : array_like, optional
        Strictly increasing finite angles of attack [deg] (default -180..180 in 361 steps).
    flow : dict, optional
        Entries that override the vehicle's flow (the engine's names: speed [m/s], temperature
        [K], molar_mass [kg/mol]).
    surface : dict, optional
        Entries that override the vehicle's gas-surface interaction (model,
        energy_accommodation, normal_accommodation, tangential_accommodation, wall_temperature
        [K]).
    center_of_mass : array_like, optional
        The centre of mass the moments are about [m] (default the vehicle's).
    ray_cast_shadows : bool
        Shadow the panels that other triangles hide from the flow (docs/aero.md, "Shadowing").
    back_face_flux : bool
        Panels facing away from the flow receive the thermal molecules that overtake them; false:
        nothing.
    threads : int
        Threads [-] (0: all).

    Returns
    -------
    AeroDatabase
        C_D, C_L, C_m over alpha with derivatives, trims and every input.

    Raises
    ------
    InputError
        Where alpha_deg is empty, not finite or not strictly increasing.

    Examples
    --------
    >>> from dipte import aero
    >>> v = aero.load_vehicle("data/vehicle_3u_rear_panels.toml")
    >>> db = aero.aero_database(v, flow=dict(temperature=900.0), surface=dict(energy_accommodation=0.9))
    """
    alpha_deg = DEFAULT_ALPHA_DEG if alpha_deg is None else np.asarray(alpha_deg, dtype=float).ravel()
    if alpha_deg.size == 0 or not np.all(np.isfinite(alpha_deg)):
        raise InputError("alpha_deg must be a non-empty array of finite angles [deg]")
    if np.any(np.diff(alpha_deg) <= 0):
        raise InputError("alpha_deg must be strictly increasing")
    aero = make_panel_aero(vehicle, flow=flow, surface=surface, center_of_mass=center_of_mass,
                           ray_cast_shadows=ray_cast_shadows, back_face_flux=back_face_flux)
    start = time.perf_counter()
    # Whole degrees map to radians and back exactly enough that alpha = 0 stays 0 and the
    # ends of -180..180 are pi and -pi to the last bit.
    curve = aero.curve(np.radians(alpha_deg), True, threads)
    trims = [trim_dict(t) for t in aero.trims(curve)]
    lateral = aero.lateral_derivatives(0.0).as_dict()
    seconds = time.perf_counter() - start
    return _database(curve, alpha_deg, trims, _inputs(vehicle, aero, alpha_deg, threads), seconds, lateral)


def _database(curve, alpha_deg, trims, inputs, seconds, lateral) -> AeroDatabase:
    """An AeroDatabase of an engine AeroCurve over `alpha_deg` [deg]."""
    return AeroDatabase(alpha_deg=np.asarray(alpha_deg, dtype=float), drag=np.asarray(curve.drag),
                        lift=np.asarray(curve.lift), moment=np.asarray(curve.moment),
                        moment_slope=np.asarray(curve.moment_slope), pitch_damping=np.asarray(curve.pitch_damping),
                        shadowed=np.asarray(curve.shadowed), force=np.asarray(curve.force),
                        moment_vector=np.asarray(curve.moment_vector), trims=trims, inputs=inputs, seconds=seconds,
                        lateral=lateral)


def trim_dict(trim) -> dict:
    """A trim as plain Python: alpha_deg [deg], cma [1/rad], cmq [-], stable.

    Parameters
    ----------
    trim : Trim
        The engine's trim.

    Returns
    -------
    dict
        Its fields.
    """
    return dict(alpha_deg=math.degrees(trim.alpha), cma=trim.moment_slope, cmq=trim.pitch_damping,
                stable=bool(trim.stable))


def coupling_database(coupling: _aero.GeometryCoupling) -> AeroDatabase:
    """The perigee database of a geometry coupling, with its inputs (the flow at perigee).

    A ModelSpec's ``geometry`` with aero.model = "geometry" (docs/aero.md): the curve the pitch
    model's C_ma, C_mq and the nonlinear C_m(alpha) come from.

    Parameters
    ----------
    coupling : GeometryCoupling
        The coupling.

    Returns
    -------
    AeroDatabase
        The database.
    """
    alpha_deg = np.degrees(np.asarray(coupling.curve.alpha))
    inputs = dict(dipte_version=__version__, source=coupling.source, triangles=int(coupling.triangles),
                  **_option_inputs(coupling.options, coupling.speed_ratio),
                  mass_kg=coupling.mass.mass, inertia_kg_m2=np.asarray(coupling.mass.inertia).tolist(),
                  flow_point="perigee", flow_source=coupling.flow_source, flow_origin=coupling.flow_origin,
                  angles=int(alpha_deg.size), threads=coupling.coupling.threads)
    return _database(coupling.curve, alpha_deg, [trim_dict(t) for t in coupling.trims], inputs, float("nan"),
                     coupling.lateral.as_dict())


def along_orbit(coupling: _aero.GeometryCoupling) -> list:
    """The coefficients at the coupling's points from perigee to apogee, as plain Python.

    Parameters
    ----------
    coupling : GeometryCoupling
        The coupling (a ModelSpec's ``geometry``).

    Returns
    -------
    list of dict
        time_s [s from apogee], altitude_km [km], the flow there (speed_m_s [m/s],
        temperature_k [K], molar_mass_kg_mol [kg/mol], speed_ratio [-]), the trim followed from
        perigee (alpha_deg [deg], cma [1/rad], cmq [-], stable) and drag [-], C_D at that trim.
    """
    return [dict(time_s=s.time, altitude_km=s.altitude / 1e3, speed_m_s=s.flow.speed,
                 temperature_k=s.flow.temperature, molar_mass_kg_mol=s.flow.molar_mass, speed_ratio=s.speed_ratio,
                 drag=s.drag, **trim_dict(s.trim)) for s in coupling.along_orbit]


def _inputs(vehicle: AeroVehicle, aero, alpha_deg: np.ndarray, threads: int) -> dict:
    """Every input of a database, as JSON-ready values."""
    lo, hi = vehicle.mesh.bounds()
    inputs = dict(
        dipte_version=__version__,
        source=vehicle.source,
        triangles=len(vehicle.mesh),
        mesh_bounds_m=[list(map(float, lo)), list(map(float, hi))],
        surface_area_m2=vehicle.mesh.area(),
        **_option_inputs(aero.options, aero.speed_ratio),
        alpha_deg_first=float(alpha_deg[0]),
        alpha_deg_last=float(alpha_deg[-1]),
        angles=int(alpha_deg.size),
        threads=threads,
    )
    if vehicle.mass is not None:
        inputs.update(mass_kg=vehicle.mass.mass, inertia_kg_m2=np.asarray(vehicle.mass.inertia).tolist())
    inputs.update(vehicle.description)
    return inputs


def _option_inputs(o, speed_ratio: float) -> dict:
    """The inputs an AeroOptions holds (reference, centre of mass, flow, surface, shadowing)."""
    return dict(
        reference_area_m2=o.reference_area,
        reference_length_m=o.reference_length,
        center_of_mass_m=list(map(float, o.center_of_mass)),
        speed_m_s=o.flow.speed,
        temperature_k=o.flow.temperature,
        molar_mass_kg_mol=o.flow.molar_mass,
        speed_ratio=speed_ratio,
        gas_surface_model=o.surface.model,
        energy_accommodation=o.surface.energy_accommodation,
        normal_accommodation=o.surface.normal_accommodation,
        tangential_accommodation=o.surface.tangential_accommodation,
        wall_temperature_k=o.surface.wall_temperature,
        incident_temperature="T_i = m V^2 / (3 k_B)",
        ray_cast_shadows=o.ray_cast_shadows,
        back_face_flux=o.back_face_flux,
    )
