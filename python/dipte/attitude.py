"""The nonlinear three-axis attitude simulation from Python (docs/attitude.md).

The engine integrates (dipte._core.simulate_attitude: a quaternion, Euler's equations, the exact
gravity gradient and the model's aerodynamic derivatives, CVODE); this module only names the
history's arrays in degrees and draws them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._core import (
    AttitudeHistory, AttitudeInitial, IntegratorOptions, ModelSpec, PitchModel, make_pitch_model,
    simulate_attitude as engine_simulate_attitude,
)

__all__ = ["attitude_run", "simulate_attitude", "AttitudeRun", "AttitudeHistory", "AttitudeInitial"]
from ._export import Variable, dataframe, dataset, html_table, number
from .nonlinear import MOMENT_CURVES, curve_for, moment_curve


@dataclass
class AttitudeRun:
    """A three-axis history (dipte._core.AttitudeHistory) with its arrays in degrees.

    Roll, pitch (alpha, unwrapped) and yaw against the flow frame (docs/attitude.md, "Axes").

    Parameters
    ----------
    history : AttitudeHistory
        The engine's history.
    period : float
        T [s].
    label : str
        The run's name in plots.
    inputs : dict
        What made it (for reports and exports).
    """

    history: AttitudeHistory
    period: float  #: T [s]
    label: str = ""
    inputs: dict = field(default_factory=dict)

    @property
    def time(self) -> np.ndarray:
        """t [s] since apogee."""
        return np.asarray(self.history.time)

    @property
    def orbits(self) -> np.ndarray:
        """t / T [orbits]."""
        return self.time / self.period

    @property
    def quaternion(self) -> np.ndarray:
        """(samples, 4) body to perifocal, scalar first (w, x, y, z) [-]."""
        return np.asarray(self.history.quaternion)

    @property
    def roll_deg(self) -> np.ndarray:
        """Roll phi about body x [deg], unwrapped."""
        return np.degrees(self.history.roll)

    @property
    def pitch_deg(self) -> np.ndarray:
        """Pitch alpha about +h [deg], unwrapped (dipte.simulate_nonlinear's alpha)."""
        return np.degrees(self.history.pitch)

    @property
    def yaw_deg(self) -> np.ndarray:
        """Yaw psi about body z [deg]."""
        return np.degrees(self.history.yaw)

    @property
    def rate_deg_s(self) -> np.ndarray:
        """(samples, 3) body rates omega_x, omega_y, omega_z (inertial) [deg/s]."""
        return np.degrees(self.history.rate)

    @property
    def sideslip_deg(self) -> np.ndarray:
        """Sideslip beta = asin(v_y / |v_rel|) [deg]."""
        return np.degrees(self.history.sideslip)

    def numbers(self) -> dict:
        """The run's extremes and end state [deg], for reports and JSON.

        Returns
        -------
        dict
            Name -> value, units as the names say.
        """
        return {"max_abs_roll_deg": float(np.max(np.abs(self.roll_deg))),
                "max_abs_pitch_deg": float(np.max(np.abs(self.pitch_deg))),
                "max_abs_yaw_deg": float(np.max(np.abs(self.yaw_deg))),
                "final_roll_deg": float(self.roll_deg[-1]), "final_pitch_deg": float(self.pitch_deg[-1]),
                "final_yaw_deg": float(self.yaw_deg[-1]), "moment_model": self.history.moment_model,
                "cvode_steps": int(self.history.stats.steps)}

    def to_dict(self) -> dict:
        """Everything as plain lists: inputs, numbers and the arrays.

        Returns
        -------
        dict
            The inputs, numbers() and the arrays: time [s], quaternion, roll/pitch/yaw and sideslip
            [deg], body rates [deg/s].
        """
        return {"label": self.label, "inputs": self.inputs, **self.numbers(),
                "time_s": self.time.tolist(), "quaternion": self.quaternion.tolist(),
                "roll_deg": self.roll_deg.tolist(), "pitch_deg": self.pitch_deg.tolist(),
                "yaw_deg": self.yaw_deg.tolist(), "sideslip_deg": self.sideslip_deg.tolist(),
                "rate_deg_s": self.rate_deg_s.tolist()}

    def _variables(self) -> tuple:
        t = ("time_s",)
        return [Variable("time", t, self.time, "s", "time since apogee"),
                Variable("orbits", t, self.orbits, "orbits", "time since apogee t / T")], [
            Variable("roll", t, self.roll_deg, "deg", "roll phi about body x, unwrapped"),
            Variable("pitch", t, self.pitch_deg, "deg", "pitch alpha about +h, unwrapped"),
            Variable("yaw", t, self.yaw_deg, "deg", "yaw psi about body z"),
            Variable("sideslip", t, self.sideslip_deg, "deg", "sideslip beta = asin(v_y / |v_rel|)"),
            Variable("rate", t, self.rate_deg_s, "deg/s", "body rates (inertial)", components=("x", "y", "z"),
                     component_dim="body_axis"),
            Variable("quaternion", t, self.quaternion, "-", "body to perifocal, scalar first",
                     components=("w", "x", "y", "z"), component_dim="quaternion_component")]

    def _scalars(self) -> dict:
        return {"label": self.label, **self.inputs, "period_s": float(self.period), **self.numbers()}

    def to_xarray(self):
        """The history as an xarray Dataset.

        Needs xarray (pip install 'dipte[xarray]').

        Returns
        -------
        xarray.Dataset
            Dimension `time_s` [s] (and `orbits` beside it), `roll_deg`, `pitch_deg`, `yaw_deg`,
            `sideslip_deg` [deg], `rate_deg_s` [deg/s] over (time_s, body_axis x, y, z) and
            `quaternion` over (time_s, quaternion_component w, x, y, z); attrs: the label, inputs,
            period_s and numbers().
        """
        coords, variables = self._variables()
        return dataset(coords, variables, self._scalars())

    def to_dataframe(self):
        """The history as a pandas DataFrame indexed by `time_s` [s].

        Needs pandas.

        Returns
        -------
        pandas.DataFrame
            Columns `orbits`, the angles [deg], `rate_x_deg_s` ... `rate_z_deg_s` and
            `quaternion_w` ... `quaternion_z`.
        """
        (time, orbits), variables = self._variables()
        return dataframe([time], variables, self._scalars(), columns=[orbits])

    def _repr_html_(self) -> str:
        rows = [("label", self.label or "none"), ("samples", number(self.time.size)),
                ("span", f"{self.orbits[-1]:.6g} orbits ({self.time[-1]:.6g} s)")]
        rows += [(k, number(v)) for k, v in self.numbers().items()]
        return html_table("AttitudeRun", rows)

    def plot(self, path=None, *, ax=None, **kwargs):
        """dipte.plots.plot_attitude_history of this run.

        Parameters
        ----------
        path : str or os.PathLike, optional
            Where the figure is also written.
        ax : sequence of matplotlib.axes.Axes, optional
            Two Axes drawn into.
        **kwargs
            To the lines.

        Returns
        -------
        numpy.ndarray of matplotlib.axes.Axes
            Its Axes.
        """
        from .plots import plot_attitude_history
        return plot_attitude_history(self, path, ax=ax, **kwargs)

    def __repr__(self) -> str:
        f = self.numbers()
        return (f"AttitudeRun({self.label!r}, {self.time.size} samples, max |roll| {f['max_abs_roll_deg']:.4g} deg, "
                f"max |pitch| {f['max_abs_pitch_deg']:.4g} deg, max |yaw| {f['max_abs_yaw_deg']:.4g} deg)")


def simulate_attitude(model: PitchModel, orbits: float, roll0: float = 0.0, pitch0: float = 0.0,
                      yaw0: float = 0.0, roll_rate0: float = 0.0, pitch_rate0: float = 0.0, yaw_rate0: float = 0.0,
                      curve=None, points_per_orbit: int = 400,
                      options: IntegratorOptions | None = None, label: str = "", geometry=None) -> AttitudeRun:
    """Integrates the three-axis attitude of `model`'s vehicle with CVODE from apogee.

    Torques: the exact gravity gradient (when the model has it) and the aerodynamic moments of
    the model's coefficients (C_ma or `curve` for pitch, see dipte.nonlinear.moment_curve; C_mq, C_madot;
    C_lbeta ... C_nr with the sideslip) in the model's air (still or co-rotating); with `geometry`
    the whole aerodynamic moment from the panel model at the flow direction and body rate of every
    step instead (docs/attitude.md, "The panel moment"). The model's forcing must be 'kepler'.

    Parameters
    ----------
    model : PitchModel
        The model (make_model).
    orbits : float
        Orbital periods integrated [-].
    roll0, pitch0, yaw0 : float
        Initial roll, pitch (alpha) and yaw against the flow frame [rad].
    roll_rate0, pitch_rate0, yaw_rate0 : float
        Their initial rates [rad/s] (pitch_rate0 is alpha', as simulate_nonlinear's alpha_rate0).
    curve : optional
        C_m(alpha) for pitch (see dipte.nonlinear.moment_curve); None: C_m = C_ma alpha.
    points_per_orbit : int
        Samples per orbit [-].
    options : IntegratorOptions, optional
        CVODE's options.
    label : str
        The run's name in plots.
    geometry : GeometryCoupling, optional
        A geometry's coupling (ModelSpec.geometry): its panel model at the perigee flow gives the
        aerodynamic moment at every step (no `curve` then).

    Returns
    -------
    AttitudeRun
        The history (arrays in deg).

    Examples
    --------
    >>> import math
    >>> import dipte
    >>> run = dipte.attitude.simulate_attitude(dipte.make_model(), 1.0, pitch0=math.radians(2.0))
    """
    initial = AttitudeInitial(roll0, pitch0, yaw0, roll_rate0, pitch_rate0, yaw_rate0)
    options = options or IntegratorOptions()
    history = engine_simulate_attitude(model, initial, orbits, None if curve is None else moment_curve(curve),
                                       points_per_orbit, options, geometry)
    inputs = dict(roll0_deg=math.degrees(roll0), pitch0_deg=math.degrees(pitch0), yaw0_deg=math.degrees(yaw0),
                  roll_rate0_deg_s=math.degrees(roll_rate0), pitch_rate0_deg_s=math.degrees(pitch_rate0),
                  yaw_rate0_deg_s=math.degrees(yaw_rate0), orbits=orbits, points_per_orbit=points_per_orbit,
                  method=options.method, rtol=options.rtol, atol=options.atol, source=model.source.name,
                  moment_model=history.moment_model)
    return AttitudeRun(history, model.period, label, inputs)


def attitude_run(spec: ModelSpec, orbits: float = 50.0, roll0_deg: float = 0.0, pitch0_deg: float = 2.0,
                 yaw0_deg: float = 0.0, pitch_rate0_deg_s: float = 0.0, points_per_orbit: int = 400,
                 options: IntegratorOptions | None = None, moment_curve: str = "linear") -> AttitudeRun:
    """`dipte simulate --axes 3`'s run of `spec` (angles in deg).

    Its model with the kepler forcing; with a geometry (aero.model = "geometry") the aerodynamic
    moment from its panel model at every step, else the derivatives with the pitch moment of
    `moment_curve`.

    Parameters
    ----------
    spec : ModelSpec
        The configured model.
    orbits : float
        Orbital periods integrated [-].
    roll0_deg, pitch0_deg, yaw0_deg : float
        Initial roll, pitch and yaw against the flow frame [deg].
    pitch_rate0_deg_s : float
        Initial pitch rate [deg/s].
    points_per_orbit : int
        Samples per orbit [-].
    options : IntegratorOptions, optional
        CVODE's options.
    moment_curve : str
        aero.moment_curve: "linear" or "plate".

    Returns
    -------
    AttitudeRun
        The history (arrays in deg).

    Examples
    --------
    >>> import dipte
    >>> run = dipte.attitude.attitude_run(dipte.ModelSpec(), orbits=1, roll0_deg=1.0)
    """
    model = make_pitch_model(spec.with_options(forcing="kepler"))
    curve, name = curve_for(spec, moment_curve)
    panels = name == "geometry"
    label = "three-axis, " + ("the panel moment at every step" if panels else "C_m " + MOMENT_CURVES[name][4:])
    run = simulate_attitude(model, orbits, math.radians(roll0_deg), math.radians(pitch0_deg), math.radians(yaw0_deg),
                            pitch_rate0=math.radians(pitch_rate0_deg_s), curve=None if panels else curve,
                            points_per_orbit=points_per_orbit, options=options, label=label,
                            geometry=spec.geometry if panels else None)
    run.inputs["moment_curve"] = "panels" if panels else name
    return run
