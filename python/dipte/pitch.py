"""Pitch histories (docs/model.md) from Python: build the model, run CVODE, summarise.

Angles cross the API in rad; the helpers ending in _deg convert for people. The engine
does the work (dipte._core.simulate_pitch, summarize_pitch); this module arranges it.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from ._core import (
    AeroCoefficients, DensityProfile, IntegratorOptions, IntegratorStats, ModelSpec, Orbit, PitchHistory, PitchModel,
    PitchSummary, Vehicle, make_source, orbit_time_grid, simulate_linear, simulate_pitch, spec_orbit, summarize_pitch,
)

__all__ = ["run_pitch", "PitchRun", "make_model", "make_source", "PitchHistory", "PitchSummary", "summarize_pitch",
           "IntegratorOptions", "IntegratorStats", "simulate_linear", "HistoryViews", "SMALL_ANGLE_DEG"]
from ._export import Variable, dataframe, dataset, html_table, number

#: [deg] where sin(alpha) ~ alpha is off by 0.5 %: the linear model's reach. Beyond it the
#: CLI and the report say that the linear response has left its range.
SMALL_ANGLE_DEG = 10.0

#: The engine's defaults (docs/model.md), from which make_model's come.
_DEFAULT = ModelSpec()


def _deprecated_figures(obj) -> dict:
    """The old name of numbers(): it returned numbers, not figures."""
    warnings.warn(f"{type(obj).__name__}.figures() is deprecated: it returns numbers; use .numbers() "
                  "(and .plot() for a figure)", DeprecationWarning, stacklevel=3)
    return obj.numbers()


def make_model(orbit=None, profile=None, source: str = _DEFAULT.source, vehicle=None, coefficients=None,
               forcing: str = _DEFAULT.forcing, rate_coupling: bool = _DEFAULT.rate_coupling,
               samples: int = _DEFAULT.fit_samples, sampling: str = _DEFAULT.fit_sampling,
               gravity_gradient: bool = _DEFAULT.gravity_gradient, density_scale: float = _DEFAULT.density_scale,
               co_rotating: bool = _DEFAULT.co_rotating) -> PitchModel:
    """A PitchModel with the DiPTE defaults for anything not given (docs/model.md).

    Aerodynamics and, unless gravity_gradient=False (the paper's model), the gravity-gradient
    torque.

    Parameters
    ----------
    orbit : Orbit, optional
        The orbit (default 700 km x 200 km, Orbit.from_altitudes_km(700, 200)).
    profile : DensityProfile, optional
        The density profile (default DensityProfile.embedded()).
    source : str
        The coefficient source: 'exact' (Kepler + profile) or 'fit' (elliptic-basis series).
    vehicle : Vehicle, optional
        The vehicle's reference area, length and inertias (default Vehicle(), the DiPTE vehicle).
    coefficients : AeroCoefficients, optional
        C_ma, C_mq, C_madot [-] and the lateral derivatives (default AeroCoefficients(), the
        DiPTE values).
    forcing : str
        The orbital forcing of the pitch equation ('kepler', 'none', ...).
    rate_coupling : bool
        Keep the coupling of the damping to the orbital rate.
    samples : int
        Samples of the density fit [-].
    sampling : str
        How the fit's samples are placed ('uniform', ...).
    gravity_gradient : bool
        Include the gravity-gradient torque.
    density_scale : float
        Multiplies the profile's density [-].
    co_rotating : bool
        False puts the atmosphere at rest (the orbit's inclination and argument of perigee,
        Orbit.with_orientation, matter only with it on).

    Returns
    -------
    PitchModel
        The model, for run_pitch, analyze_point, simulate_nonlinear and periodic_motion.

    Examples
    --------
    >>> import dipte
    >>> model = dipte.make_model()
    >>> paper = dipte.make_model(gravity_gradient=False, forcing="none")
    """
    orbit = orbit or spec_orbit(_DEFAULT)
    profile = profile or _DEFAULT.profile
    return PitchModel(make_source(orbit, profile, source, samples, sampling, co_rotating),
                      vehicle or _DEFAULT.vehicle, coefficients or _DEFAULT.coefficients,
                      forcing, rate_coupling, gravity_gradient, density_scale)


class HistoryViews:
    """The views of a run's `history` over its `model`'s period.

    time [s], alpha [rad], alpha_rate [rad/s]; shared by the linear and the nonlinear runs.
    """

    @property
    def time(self) -> np.ndarray:
        """t [s] since apogee."""
        return self.history.time

    @property
    def alpha(self) -> np.ndarray:
        """Angle of attack [rad]."""
        return self.history.alpha

    @property
    def alpha_deg(self) -> np.ndarray:
        """Angle of attack alpha [deg] at each output time."""
        return np.degrees(self.history.alpha)

    @property
    def alpha_rate_deg_s(self) -> np.ndarray:
        """Pitch rate alpha' [deg/s] at each output time."""
        return np.degrees(self.history.alpha_rate)

    @property
    def orbits(self) -> np.ndarray:
        """Time since apogee in orbits, t / T [orbits]."""
        return self.history.time / self.model.period

    #: The label of the time axis the plots draw `orbits` on.
    time_label = "time since apogee [orbits]"

    def figures(self) -> dict:
        """Deprecated name of numbers() (it returns numbers, not figures).

        Returns
        -------
        dict
            What numbers() returns.
        """
        return _deprecated_figures(self)

    # --- exports (docs/usage.md, "Exporting to xarray and pandas") ---------------------------

    def _scalars(self) -> dict:
        """The run's label, inputs, period and the scalar entries of numbers(): the exports' attrs."""
        numbers = {k: v for k, v in self.numbers().items() if not isinstance(v, (list, tuple, dict))}
        return {"label": self.label, **self.inputs, "period_s": float(self.model.period), **numbers}

    def _variables(self) -> tuple:
        time = Variable("time", ("time_s",), self.time, "s", "time since apogee")
        orbits = Variable("orbits", ("time_s",), self.orbits, "orbits", "time since apogee t / T")
        return [time, orbits], [Variable("alpha", ("time_s",), self.alpha_deg, "deg", "angle of attack"),
                                Variable("alpha_rate", ("time_s",), self.alpha_rate_deg_s, "deg/s", "pitch rate")]

    def to_xarray(self):
        """The history as an xarray Dataset.

        Needs xarray (pip install 'dipte[xarray]').

        Returns
        -------
        xarray.Dataset
            Dimension `time_s` [s] (and `orbits`, t / T, beside it), variables `alpha_deg` [deg]
            and `alpha_rate_deg_s` [deg/s] (attrs: units), attrs: the label, inputs, period_s and the
            scalar numbers().
        """
        coords, variables = self._variables()
        return dataset(coords, variables, self._scalars())

    def to_dataframe(self):
        """The history as a pandas DataFrame indexed by `time_s` [s].

        Needs pandas.

        Returns
        -------
        pandas.DataFrame
            Columns `orbits`, `alpha_deg`, `alpha_rate_deg_s`; attrs as to_xarray's and "units".
        """
        (time, orbits), variables = self._variables()
        return dataframe([time], variables, self._scalars(), columns=[orbits])

    def _repr_html_(self) -> str:
        rows = [("label", self.label or "none"), ("samples", number(self.time.size)),
                ("span", f"{self.orbits[-1]:.6g} orbits ({self.time[-1]:.6g} s)")]
        rows += [(k, number(v)) for k, v in self.numbers().items() if not isinstance(v, (list, tuple, dict))]
        return html_table(type(self).__name__, rows)


@dataclass
class PitchRun(HistoryViews):
    """A pitch history with its summary and the model and inputs that made it.

    Parameters
    ----------
    history : PitchHistory
        The engine's history.
    summary : PitchSummary
        Its summary (pointing, settling).
    model : PitchModel
        The model integrated.
    label : str
        The run's name in plots.
    inputs : dict
        What made it (for reports and exports).
    """

    history: PitchHistory
    summary: PitchSummary
    model: PitchModel
    label: str = ""
    inputs: dict = field(default_factory=dict)

    def __repr__(self) -> str:
        f = self.numbers()
        label = f"{self.label!r}, " if self.label else ""
        return (f"PitchRun({label}{self.orbits[-1]:g} orbits, final alpha {f['final_alpha_deg']:.4g} deg, max |alpha| "
                f"{f['steady_max_abs_alpha_deg']:.4g} deg over the last orbits, pointing "
                f"{'met' if f['pointing_met'] else 'NOT met'}, {f['cvode_steps']} CVODE steps)")

    def plot(self, path=None, *, ax=None, **kwargs):
        """This run's pitch history (dipte.plots.plot_pitch_history).

        Parameters
        ----------
        path : str or os.PathLike, optional
            Where the figure is written (only when given one).
        ax : sequence of matplotlib.axes.Axes, optional
            Four Axes drawn into.
        **kwargs
            To every line.

        Returns
        -------
        numpy.ndarray of matplotlib.axes.Axes
            Its Axes (an array of four).
        """
        from .plots import plot_pitch_history
        return plot_pitch_history([self], path, ax=ax, **kwargs)

    def numbers(self) -> dict:
        """The derived numbers in degrees, for reports and JSON.

        Returns
        -------
        dict
            Steady max |alpha|, pointing, settling time, CVODE counts; units as the names say.
        """
        s = self.summary
        return {
            "steady_max_abs_alpha_deg": float(np.degrees(s.steady_max_abs_alpha)),
            "pointing_limit_deg": float(np.degrees(s.pointing_limit)),
            "pointing_margin_deg": float(np.degrees(s.pointing_margin)),
            "pointing_met": bool(s.pointing_met),
            "settling_time_s": float(s.settling_time),
            "max_abs_alpha_per_orbit_deg": np.degrees(s.max_abs_alpha_per_orbit).tolist(),
            "max_abs_alpha_at_perigee_deg": np.degrees(s.max_abs_alpha_at_perigee).tolist(),
            "final_alpha_deg": float(self.alpha_deg[-1]),
            "cvode_steps": int(self.history.stats.steps),
            "cvode_rhs_evaluations": int(self.history.stats.rhs_evaluations),
            "cvode_error_test_failures": int(self.history.stats.error_test_failures),
        }


def run_pitch(model: PitchModel, alpha0_deg: float = 2.0, alpha_rate0_deg_s: float = 0.0,
              orbits: float = 50.0, points_per_orbit: int = 400, options=None,
              full_cone_deg: float = 2.0, settle_orbits: int = 5, label: str = "") -> PitchRun:
    """Integrates the pitch equation from apogee (t = 0) over `orbits` periods.

    Parameters
    ----------
    model : PitchModel
        The model (make_model).
    alpha0_deg : float
        Initial pitch angle [deg] (DiPTE: 2 deg).
    alpha_rate0_deg_s : float
        Initial pitch rate [deg/s] (DiPTE: 0).
    orbits : float
        Orbital periods integrated [-].
    points_per_orbit : int
        Samples per orbit [-].
    options : IntegratorOptions, optional
        CVODE's options.
    full_cone_deg : float
        Pointing requirement as a full cone [deg] (DiPTE: 2 deg, i.e. |alpha| <= 1 deg), checked
        over the last `settle_orbits` orbits.
    settle_orbits : int
        Orbits at the end over which the requirement is checked [-].
    label : str
        The run's name in plots and reports.

    Returns
    -------
    PitchRun
        The history and its numbers.

    Examples
    --------
    >>> import dipte
    >>> run = dipte.run_pitch(dipte.make_model(), orbits=1, points_per_orbit=50)
    """
    options = options or IntegratorOptions()
    times = orbit_time_grid(model.period, orbits, points_per_orbit)
    history = simulate_pitch(model, np.radians(alpha0_deg), np.radians(alpha_rate0_deg_s),
                             times, options)
    summary = summarize_pitch(history, model.period, np.radians(full_cone_deg), settle_orbits)
    inputs = dict(alpha0_deg=alpha0_deg, alpha_rate0_deg_s=alpha_rate0_deg_s, orbits=orbits,
                  points_per_orbit=points_per_orbit, method=options.method, rtol=options.rtol,
                  atol=options.atol, full_cone_deg=full_cone_deg, settle_orbits=settle_orbits,
                  source=model.source.name, forcing=model.forcing)
    return PitchRun(history, summary, model, label, inputs)
