"""The nonlinear (large-angle) pitch equation from Python (docs/model.md, "Beyond small angles").

The engine integrates and classifies (dipte._core.simulate_nonlinear); this module only turns
a moment curve given in the usual ways into the engine's MomentCurve. Angles in rad.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._core import (
    Continuation, EnsembleOptions, FiveNumberSummary, InputError, IntegratorOptions, MathieuSystem, ModelSpec,
    MomentCurve, NonlinearAssessment, NonlinearPitchHistory, PeriodicMotion, PitchModel, PredictabilityOptions,
    StabilityMargin, aero, assess_nonlinear as engine_assess_nonlinear, check_choice, choices,
    continue_periodic_motion as engine_continue_periodic_motion, make_pitch_model, parameter as registry_parameter,
    periodic_motion as engine_periodic_motion, plate_moment_curve, simulate_nonlinear as engine_simulate_nonlinear,
    stability_margin_about_motion as engine_stability_margin_about_motion,
)
from ._core import (
    NonlinearEnsemble, NonlinearLyapunov, Predictability, five_number_summary, nonlinear_ensemble, nonlinear_lyapunov,
    nonlinear_predictability,
)
from ._export import Variable, dataframe, dataset, html_table, number, span
from .pitch import HistoryViews, _deprecated_figures

__all__ = ["simulate_nonlinear", "nonlinear_run", "NonlinearRun", "NonlinearPitchHistory", "MomentCurve", "moment_curve",
           "MOMENT_CURVES", "curve_for", "periodic_motion", "PeriodicMotion", "continue_periodic_motion", "PeriodicBranch",
           "stability_margin_about_motion", "assess_nonlinear", "NonlinearAssessment", "nonlinear_verdict",
           "NonlinearVerdict", "nonlinear_ensemble", "NonlinearEnsemble", "EnsembleOptions", "nonlinear_lyapunov",
           "NonlinearLyapunov", "nonlinear_predictability", "Predictability", "PredictabilityOptions",
           "five_number_summary", "FiveNumberSummary"]


def periodic_motion(model: PitchModel, curve=None, **options) -> PeriodicMotion:
    """The forced T-periodic motion of the model's nonlinear pitch equation by Newton shooting.

    Also the Floquet result of the variational equation about it (``.floquet``: phi, class,
    rotation number, max |lambda_D|), beside which the result about alpha = 0 is
    ``dipte.analyze_point``'s.

    Parameters
    ----------
    model : PitchModel
        The model (make_model; its forcing 'kepler').
    curve : optional
        Anything `moment_curve` takes (None: C_m = C_ma alpha).
    **options
        tolerance [rad], max_iterations, alpha0 [rad], alpha_rate0 [rad/s], points, integrator
        (dipte._core.periodic_motion).

    Returns
    -------
    PeriodicMotion
        The motion and the Floquet result about it.

    Examples
    --------
    >>> import dipte
    >>> motion = dipte.nonlinear.periodic_motion(dipte.make_model())
    """
    return engine_periodic_motion(model, None if curve is None else moment_curve(curve), **options)


def moment_curve(curve) -> MomentCurve:
    """A MomentCurve from a curve, a geometry coupling, an aerodynamic database or a pair.

    A MomentCurve, a geometry coupling (a ModelSpec's ``geometry``: its perigee curve), an
    aerodynamic database (anything with ``alpha_deg`` [deg] and ``moment`` C_m [-], e.g.
    dipte.aero.aero_database's result) or a pair (alpha [rad], C_m [-]). The angles must run
    from -180 to +180 deg.

    Parameters
    ----------
    curve : MomentCurve or GeometryCoupling or AeroDatabase or tuple
        What the curve is made from.

    Returns
    -------
    MomentCurve
        C_m(alpha) over the full circle.
    """
    if isinstance(curve, MomentCurve):
        return curve
    if isinstance(curve, aero.GeometryCoupling):  # a ModelSpec's geometry: its perigee curve
        return MomentCurve(curve.curve.alpha, curve.curve.moment)
    if hasattr(curve, "alpha_deg") and hasattr(curve, "moment"):
        alpha = np.radians(np.asarray(curve.alpha_deg, dtype=float))
        return MomentCurve(alpha, np.asarray(curve.moment, dtype=float))
    try:
        alpha, moment = curve
    except (TypeError, ValueError):
        raise InputError("moment curve must be a MomentCurve, an aerodynamic database (alpha_deg, moment) "
                         f"or a pair (alpha [rad], C_m [-]); got {type(curve).__name__}") from None
    return MomentCurve(np.asarray(alpha, dtype=float), np.asarray(moment, dtype=float))


def simulate_nonlinear(model: PitchModel, alpha0: float, alpha_rate0: float, orbits: float,
                       curve=None, points_per_orbit: int = 400,
                       options: IntegratorOptions | None = None) -> NonlinearPitchHistory:
    """Integrates J psi'' = q S l C_m(alpha) + damping + M_gg (alpha = psi - phi_v) with CVODE.

    From apogee. The model's forcing must be 'kepler'.

    Parameters
    ----------
    model : PitchModel
        The model (make_model).
    alpha0 : float
        Initial pitch angle [rad].
    alpha_rate0 : float
        Initial pitch rate [rad/s].
    orbits : float
        Orbital periods integrated [-].
    curve : optional
        C_m(alpha) over the full circle (see moment_curve); None uses C_m = C_ma alpha (the
        result's moment_model says which).
    points_per_orbit : int
        Samples per orbit [-].
    options : IntegratorOptions, optional
        CVODE's options.

    Returns
    -------
    NonlinearPitchHistory
        time [s], alpha [rad, unwrapped], alpha_rate [rad/s], motion ('librates', 'tumbles',
        'other_attitude'), full_turns, max_abs_alpha [rad], final_centre [rad] and CVODE's stats.

    Examples
    --------
    >>> import math
    >>> import dipte
    >>> history = dipte.simulate_nonlinear(dipte.make_model(), math.radians(2.0), 0.0, 2.0)
    """
    return engine_simulate_nonlinear(model, alpha0, alpha_rate0, orbits,
                                     None if curve is None else moment_curve(curve), points_per_orbit,
                                     options or IntegratorOptions())


def assess_nonlinear(model: PitchModel, alpha0: float, alpha_rate0: float, orbits: float, curve=None,
                     points_per_orbit: int = 400, options: IntegratorOptions | None = None,
                     predictability: PredictabilityOptions | None = None,
                     ensemble: EnsembleOptions | None = None,
                     always_ensemble: bool = False) -> NonlinearAssessment:
    """simulate_nonlinear's run (same arguments) judged (docs/model.md, "Chaotic motion").

    The finite-time Lyapunov exponent [1/orbit, 1/s], the predictability horizon ln(threshold /
    uncertainty) / lambda [orbits], when runs at rtol and rtol / ratio separate by more than the
    threshold, whether the run is chaotic, and for a chaotic run (or with `always_ensemble`) the
    ensemble over alpha0 + i step [rad] and the tolerances of `ensemble` with the distribution
    of net full turns, max |alpha| [rad] and final alpha [rad] (dipte._core.assess_nonlinear).

    Parameters
    ----------
    model : PitchModel
        As simulate_nonlinear takes it.
    alpha0 : float
        Initial pitch angle [rad].
    alpha_rate0 : float
        Initial pitch rate [rad/s].
    orbits : float
        Orbital periods integrated [-].
    curve : optional
        C_m(alpha), as simulate_nonlinear takes it.
    points_per_orbit : int
        Samples per orbit [-].
    options : IntegratorOptions, optional
        CVODE's options.
    predictability : PredictabilityOptions, optional
        The FTLE's and the horizon's settings.
    ensemble : EnsembleOptions, optional
        The ensemble's perturbations and tolerances.
    always_ensemble : bool
        Run the ensemble also for a regular run.

    Returns
    -------
    NonlinearAssessment
        The assessment.
    """
    return engine_assess_nonlinear(model, alpha0, alpha_rate0, orbits,
                                   None if curve is None else moment_curve(curve), points_per_orbit,
                                   options or IntegratorOptions(), predictability or PredictabilityOptions(),
                                   ensemble or EnsembleOptions(), always_ensemble)


def _summary(d: FiveNumberSummary, scale: float = 1.0) -> dict:
    return {name: scale * getattr(d, name) for name in ("min", "lower_quartile", "median", "upper_quartile", "max")}


def _finite(x: float) -> float | None:
    return x if math.isfinite(x) else None


@dataclass
class NonlinearVerdict:
    """A nonlinear run of a ModelSpec judged.

    Its predictability and, when chaotic, the ensemble whose distribution replaces the single
    run's figures (docs/model.md, "Chaotic motion").

    Parameters
    ----------
    run : NonlinearRun
        The single run (its figures are reproducible only when regular).
    assessment : NonlinearAssessment
        Its assessment (assess_nonlinear).
    """

    run: NonlinearRun
    assessment: NonlinearAssessment

    @property
    def chaotic(self) -> bool:
        """The FTLE's horizon or the two-tolerance separation falls within the run."""
        return self.assessment.predictability.chaotic

    def figures(self) -> dict:
        """Deprecated name of numbers() (it returns numbers, not figures).

        Returns
        -------
        dict
            What numbers() returns.
        """
        return _deprecated_figures(self)

    def numbers(self) -> dict:
        """The verdict for reports and JSON.

        Returns
        -------
        dict
            FTLE [1/orbit, 1/s], horizons [orbits, s] (None: infinite, never within the run), the
            ensemble's distributions (deg for angles), and the single run's figures only when the
            run is regular.
        """
        p, e = self.assessment.predictability, self.assessment.ensemble
        lyap, o = p.lyapunov, p.options
        out = {"chaotic": p.chaotic, "beyond_horizon": p.beyond_horizon, "ftle_per_orbit": lyap.exponent_per_orbit, "ftle_per_s": lyap.exponent_per_second,
               "regular_scale_per_orbit": math.log(max(lyap.orbits, 1.0)) / lyap.orbits,
               "uncertainty_rad": o.uncertainty, "threshold_rad": o.threshold, "tolerance_ratio": o.tolerance_ratio,
               "rtol": self.run.inputs["rtol"], "fine_rtol": self.run.inputs["rtol"] / o.tolerance_ratio,
               "horizon_orbits": _finite(p.horizon_orbits), "horizon_s": _finite(p.horizon_s),
               "separation_orbits": _finite(p.separation_orbits), "max_separation_deg": math.degrees(p.max_separation),
               "orbits": lyap.orbits, "ensemble": None}
        if e is not None:
            out["ensemble"] = {"runs": int(len(e.alpha0)), "tumbling": int(e.tumbling), "rtols": list(e.options.rtols),
                               "perturbations": e.options.perturbations,
                               "perturbation_step_rad": e.options.perturbation_step,
                               "full_turns": _summary(e.turns), "max_abs_alpha_deg": _summary(e.max_abs, math.degrees(1)),
                               "final_alpha_deg": _summary(e.final, math.degrees(1)), "cvode_steps": int(e.steps)}
        if not p.beyond_horizon:
            out["single_run"] = self.run.numbers()
        return out

    def describe(self) -> str:
        """What the vehicle does, in words.

        Returns
        -------
        str
            The single run's figures when the run ends within its predictability horizon, else the
            horizon and the ensemble's distribution.
        """
        f = self.numbers()
        horizon = "an infinite horizon" if f["horizon_orbits"] is None else \
            f"a horizon of {f['horizon_orbits']:.3g} orbits"
        if not f["chaotic"]:
            return f"{self.run.describe()} (regular: FTLE {f['ftle_per_orbit']:.3g} /orbit, ~0 against " \
                   f"ln(N)/N = {f['regular_scale_per_orbit']:.3g} /orbit)"
        if not f["beyond_horizon"]:
            return f"{self.run.describe()} (chaotic: FTLE {f['ftle_per_orbit']:.3g} /orbit, {horizon}; this " \
                   f"{f['orbits']:g}-orbit run ends within it, so its figures are reproducible)"
        text = f"chaotic: FTLE {f['ftle_per_orbit']:.3g} /orbit, {horizon}, shorter than the run"
        e = f["ensemble"]
        t, a = e["full_turns"], e["max_abs_alpha_deg"]
        return (f"{text}; over {e['runs']} nearby runs {e['tumbling']} tumble, net full turns median "
                f"{t['median']:g} (quartiles {t['lower_quartile']:g} to {t['upper_quartile']:g}, range {t['min']:g} "
                f"to {t['max']:g}), max |alpha| median {a['median']:.4g} deg (range {a['min']:.4g} to {a['max']:.4g} deg)")

    def __repr__(self) -> str:
        return f"NonlinearVerdict({self.run.label!r}, {self.describe()})"

    def _repr_html_(self) -> str:
        f = self.numbers()
        rows = [("run", self.run.label), ("verdict", self.describe())]
        rows += [(k, number(v)) for k, v in f.items() if not isinstance(v, (list, tuple, dict))]
        return html_table("NonlinearVerdict", rows)


@dataclass
class NonlinearRun(HistoryViews):
    """A nonlinear pitch history of a ModelSpec with the model and inputs that made it.

    alpha unwrapped: a tumble climbs 2 pi a turn.

    Parameters
    ----------
    history : NonlinearPitchHistory
        The history (simulate_nonlinear).
    model : PitchModel
        The model integrated.
    label : str
        The run's name in plots.
    inputs : dict
        What made it (for reports and exports).
    """

    history: NonlinearPitchHistory
    model: PitchModel
    label: str = ""
    inputs: dict = field(default_factory=dict)

    def describe(self) -> str:
        """What the vehicle does, in words (with the figures that say so).

        Returns
        -------
        str
            The description.
        """
        f = self.numbers()
        if f["motion"] == "tumbles":
            turns = abs(f["full_turns"])
            return f"tumbles: {turns} net full turn{'' if turns == 1 else 's'} relative to the flow, max |alpha| " \
                   f"{f['max_abs_alpha_deg']:.4g} deg"
        if f["motion"] == "other_attitude":
            return (f"settles elsewhere: the last orbit is centred at {f['final_centre_deg']:.4g} deg from the flow "
                    "(the gravity-gradient, radial attitude is at +-90 deg)")
        return f"librates about the flow: max |alpha| {f['max_abs_alpha_deg']:.4g} deg"

    def plot(self, path=None, *, linear=None, ax=None, **kwargs):
        """This run's history (dipte.plots.plot_nonlinear_history).

        Parameters
        ----------
        path : str or os.PathLike, optional
            Where the figure is written (only when given one).
        linear : PitchRun, optional
            A linear run drawn beside it.
        ax : sequence of matplotlib.axes.Axes, optional
            Two Axes drawn into.
        **kwargs
            To the nonlinear history's line.

        Returns
        -------
        numpy.ndarray of matplotlib.axes.Axes
            Its two Axes.
        """
        from .plots import plot_nonlinear_history
        return plot_nonlinear_history(self, path, linear=linear, ax=ax, **kwargs)

    def numbers(self) -> dict:
        """What the vehicle did, in degrees, for reports and JSON.

        Returns
        -------
        dict
            Name -> value, units as the names say.
        """
        h = self.history
        return {"motion": h.motion, "full_turns": int(h.full_turns),
                "max_abs_alpha_deg": math.degrees(h.max_abs_alpha),
                "final_centre_deg": math.degrees(h.final_centre), "final_alpha_deg": float(self.alpha_deg[-1]),
                "moment_model": h.moment_model, "cvode_steps": int(h.stats.steps)}

    def __repr__(self) -> str:
        f = self.numbers()
        return (f"NonlinearRun({self.label!r}, {f['motion']}, {f['full_turns']} full turns, max |alpha| "
                f"{f['max_abs_alpha_deg']:.4g} deg, C_m {f['moment_model']})")


#: The nonlinear model's moment curves without a geometry (aero.moment_curve), as labels say them.
MOMENT_CURVES = dict(choices()["moment_curve"])


def curve_for(spec: ModelSpec, moment_curve: str = "linear"):
    """The nonlinear model's moment curve and its name.

    The geometry's perigee curve when `spec` has one (aero.model = "geometry"), else
    `moment_curve`.

    Parameters
    ----------
    spec : ModelSpec
        The model.
    moment_curve : str
        "linear": None, C_m = C_ma alpha; "plate": dipte._core.plate_moment_curve at the spec's
        C_ma.

    Returns
    -------
    tuple
        (curve, name): the curve (None for "linear") and "geometry", "linear" or "plate".
    """
    if spec.geometry is not None:
        return spec.geometry, "geometry"
    check_choice("moment_curve", moment_curve)
    return (None if moment_curve == "linear" else plate_moment_curve(spec.coefficients.cma)), moment_curve


def nonlinear_run(spec: ModelSpec, alpha0_deg: float = 2.0, alpha_rate0_deg_s: float = 0.0,
                  orbits: float = 50.0, points_per_orbit: int = 400,
                  options: IntegratorOptions | None = None, moment_curve: str = "linear") -> NonlinearRun:
    """The nonlinear pitch motion of `spec` from apogee over `orbits` periods.

    Its model with the kepler forcing (the equation is written in alpha = psi - phi_v), and
    C_m(alpha) from its geometry's perigee curve when it has one (aero.model = "geometry"), else
    `moment_curve`.

    Parameters
    ----------
    spec : ModelSpec
        The configured model.
    alpha0_deg : float
        Initial pitch angle [deg].
    alpha_rate0_deg_s : float
        Initial pitch rate [deg/s].
    orbits : float
        Orbital periods integrated [-].
    points_per_orbit : int
        Samples per orbit [-].
    options : IntegratorOptions, optional
        CVODE's options.
    moment_curve : str
        aero.moment_curve: "linear", C_m = C_ma alpha, or "plate", C_m = C_ma sin alpha
        max(cos alpha, 0).

    Returns
    -------
    NonlinearRun
        The history and its numbers.

    Examples
    --------
    >>> import dipte
    >>> run = dipte.nonlinear.nonlinear_run(dipte.ModelSpec(), orbits=2, moment_curve="plate")
    """
    model = make_pitch_model(spec.with_options(forcing="kepler"))
    options = options or IntegratorOptions()
    curve, name = curve_for(spec, moment_curve)
    history = simulate_nonlinear(model, math.radians(alpha0_deg), math.radians(alpha_rate0_deg_s), orbits,
                                 curve, points_per_orbit, options)
    label = "nonlinear, C_m " + ("from the geometry" if name == "geometry" else MOMENT_CURVES[name][4:])
    inputs = dict(alpha0_deg=alpha0_deg, alpha_rate0_deg_s=alpha_rate0_deg_s, orbits=orbits,
                  points_per_orbit=points_per_orbit, method=options.method, rtol=options.rtol, atol=options.atol,
                  source=model.source.name, forcing=model.forcing, moment_model=history.moment_model,
                  moment_curve=name)
    return NonlinearRun(history, model, label, inputs)


@dataclass
class PeriodicBranch:
    """A branch of forced periodic motions continued in one model parameter.

    dipte.nonlinear.continue_periodic_motion; docs/model.md, "Continuation of the periodic motion":
    arrays along the branch, in the order continuation met them (a fold turns the parameter
    back), and the bifurcations located on it.

    Parameters
    ----------
    continuation : Continuation
        The engine's result.
    unit : str
        The parameter's unit.
    """

    continuation: Continuation
    unit: str

    @property
    def parameter(self) -> str:
        """The registry parameter continued in."""
        return self.continuation.parameter

    def _array(self, get) -> np.ndarray:
        return np.array([get(p) for p in self.continuation.points], dtype=float)

    @property
    def values(self) -> np.ndarray:
        """The parameter along the branch [its unit]."""
        return self._array(lambda p: p.parameter)

    @property
    def max_abs_alpha_deg(self) -> np.ndarray:
        """The motion's max |alpha| over one period [deg]."""
        return np.degrees(self._array(lambda p: p.max_abs_alpha))

    @property
    def alpha0_deg(self) -> np.ndarray:
        """alpha(0) at apogee on the motion [deg]."""
        return np.degrees(self._array(lambda p: p.alpha0))

    @property
    def phi(self) -> np.ndarray:
        """phi = tr(Phi_H) / 2 about the motion [-]."""
        return self._array(lambda p: p.floquet.phi)

    @property
    def rotation_number(self) -> np.ndarray:
        """The rotation number about the motion [half-turns per orbit]."""
        return self._array(lambda p: p.floquet.rotation_number)

    @property
    def bifurcations(self) -> list:
        """Where a multiplier crosses +1 or -1, between points `after` and `after` + 1.

        [{kind, parameter [unit], alpha0_deg, after}].
        """
        return [{"kind": b.kind, "parameter": b.parameter, "alpha0_deg": math.degrees(b.alpha0), "after": b.after}
                for b in self.continuation.bifurcations]

    @property
    def stopped(self) -> str:
        """Why the branch ended."""
        return self.continuation.stopped

    def to_dict(self) -> dict:
        """The branch for JSON.

        Returns
        -------
        dict
            {value, unit} objects like results.json's.
        """
        return {"parameter": self.parameter, "unit": self.unit, "stopped": self.stopped,
                "reached_stop": bool(self.continuation.reached_stop),
                "bifurcations": [dict(kind=b["kind"], parameter={"value": b["parameter"], "unit": self.unit},
                                      alpha0={"value": b["alpha0_deg"], "unit": "deg"}) for b in self.bifurcations],
                "points": {"parameter": {"value": self.values.tolist(), "unit": self.unit},
                           "max_abs_alpha": {"value": self.max_abs_alpha_deg.tolist(), "unit": "deg"},
                           "phi": {"value": self.phi.tolist(), "unit": "-"},
                           "rotation_number": {"value": self.rotation_number.tolist(),
                                               "unit": "half-turns per orbit"}}}

    def plot(self, path=None, *, ax=None):
        """plots.plot_continuation of this branch.

        Parameters
        ----------
        path : str or os.PathLike, optional
            Where the figure is written (only when given one).
        ax : sequence of matplotlib.axes.Axes, optional
            Two Axes drawn into.

        Returns
        -------
        numpy.ndarray of matplotlib.axes.Axes
            Its two Axes.
        """
        from .plots import plot_continuation
        return plot_continuation(self, path, ax=ax)

    def __repr__(self) -> str:
        kinds = ", ".join(f"{b['kind']} at {b['parameter']:.6g}" for b in self.bifurcations) or "no bifurcation"
        v = self.values
        return (f"PeriodicBranch({self.parameter} from {v[0]:.6g} to {v[-1]:.6g} {self.unit}, {v.size} points, "
                f"{kinds}; {self.stopped})")

    def _repr_html_(self) -> str:
        rows = [("parameter", f"{self.parameter} [{self.unit}]"), ("points", number(self.values.size)),
                ("values", span(self.values, self.unit)),
                ("largest max |alpha|", number(float(self.max_abs_alpha_deg.max()), "deg") if self.values.size
                 else "none")]
        rows += [(b["kind"], number(b["parameter"], self.unit)) for b in self.bifurcations]
        rows.append(("stopped", self.stopped))
        return html_table("PeriodicBranch", rows)

    def _variables(self) -> tuple:
        point = Variable("point", ("point",), np.arange(self.values.size), "-", "the point's index along the branch")
        value = Variable(self.parameter, ("point",), self.values, self.unit, f"{self.parameter} along the branch",
                         {"parameter": self.parameter})
        return [point, value], [
            Variable("max_abs_alpha", ("point",), self.max_abs_alpha_deg, "deg", "the motion's max |alpha| over a period"),
            Variable("alpha0", ("point",), self.alpha0_deg, "deg", "alpha(0) at apogee on the motion"),
            Variable("phi", ("point",), self.phi, "-", "tr(Phi_H) / 2 about the motion"),
            Variable("rotation_number", ("point",), self.rotation_number, "half-turns per orbit",
                     "the rotation number about the motion")]

    def _export_inputs(self) -> dict:
        return {"parameter": self.parameter, "unit": self.unit, "stopped": self.stopped,
                "reached_stop": bool(self.continuation.reached_stop), "bifurcations": self.bifurcations}

    def to_xarray(self):
        """The branch as an xarray Dataset.

        Needs xarray (pip install 'dipte[xarray]').

        Returns
        -------
        xarray.Dataset
            Dimension `point` (in the order continuation met them), the parameter's values beside
            it (named with its unit, e.g. `inertia_kg_m2`), variables `max_abs_alpha_deg`,
            `alpha0_deg` [deg], `phi` [-] and `rotation_number` [half-turns per orbit]; attrs:
            parameter, unit, why it stopped and the bifurcations (JSON text).
        """
        coords, variables = self._variables()
        return dataset(coords, variables, self._export_inputs())

    def to_dataframe(self):
        """The branch as a pandas DataFrame, one row per point (index `point`).

        Needs pandas.

        Returns
        -------
        pandas.DataFrame
            The parameter's values and the variables of to_xarray as columns.
        """
        (point, value), variables = self._variables()
        return dataframe([point], variables, self._export_inputs(), columns=[value])


_to_moment_curve = moment_curve  # the parameter of the same name below is the curve's name


def continue_periodic_motion(spec: ModelSpec | MathieuSystem, parameter: str, start: float,
                             stop: float, moment_curve: str = "linear", **options) -> PeriodicBranch:
    """Pseudo-arclength continuation of the forced periodic motion of `spec` in `parameter`.

    With its kepler forcing, in a registry parameter that does not change the orbit (C_ma, the
    inertias, the damping, the density scale...), with folds, branch points and period doublings
    located (dipte._core.continue_periodic_motion). C_m(alpha) as for nonlinear_run
    (`moment_curve`, or the geometry's).

    `spec` may instead be a MathieuSystem: the forced oscillator alpha'' = -(a - 2 q cos 2t)
    s(alpha) + forcing cos(2 harmonic t), continued in "a" or "q".

    Parameters
    ----------
    spec : ModelSpec or MathieuSystem
        The model, or the Mathieu oscillator.
    parameter : str
        The parameter continued in.
    start, stop : float
        From `start` to `stop` [the parameter's unit].
    moment_curve : str
        "linear" or "plate" (no part for a MathieuSystem).
    **options
        step, min_step, max_step, max_points, max_amplitude [rad], tolerance [rad], fast_options;
        for a MathieuSystem also nonlinearity "sine" (s = sin, the default) or "linear", forcing
        [rad] and harmonic [-].

    Returns
    -------
    PeriodicBranch
        The branch's points and the special points located on it.

    Examples
    --------
    >>> import dipte
    >>> branch = dipte.nonlinear.continue_periodic_motion(dipte.ModelSpec(), "cma", -1.635, -1.9)
    """
    if isinstance(spec, MathieuSystem):
        return PeriodicBranch(engine_continue_periodic_motion(spec, parameter, start, stop, **options), "-")
    spec = spec.with_options(forcing="kepler")
    curve, _ = curve_for(spec, moment_curve)
    continuation = engine_continue_periodic_motion(spec, parameter, start, stop,
                                                   None if curve is None else _to_moment_curve(curve), **options)
    return PeriodicBranch(continuation, registry_parameter(parameter).unit)


def stability_margin_about_motion(spec: ModelSpec, parameter: str, span: float, moment_curve: str = "linear",
                                  **options) -> StabilityMargin:
    """The stability margin of `spec`'s design value of `parameter` about its forced periodic motion.

    docs/model.md, "Margins about the periodic motion" (dipte._core.stability_margin_about_motion):
    the motion followed in the parameter and the band of the rotation number about it deciding.
    C_m(alpha) as for nonlinear_run (`moment_curve`, or the geometry's).

    Parameters
    ----------
    spec : ModelSpec
        The model; its value of `parameter` is the design value.
    parameter : str
        The registry parameter.
    span : float
        The search is within value +- span [the parameter's unit].
    moment_curve : str
        "linear" or "plate".
    **options
        xtol, max_rotation_step [half-turns], min_samples, tolerance [rad], fast_options,
        max_amplitude [rad].

    Returns
    -------
    StabilityMargin
        The margin. ``about`` says whose multipliers the result is about: "periodic_motion", or
        "alpha_zero" where the spec's forcing is not kepler or no motion exists at the design value
        (``about_note`` says which).

    Examples
    --------
    >>> import dipte
    >>> margin = dipte.nonlinear.stability_margin_about_motion(dipte.ModelSpec(), "cma", 0.5)
    """
    curve, _ = curve_for(spec, moment_curve)
    return engine_stability_margin_about_motion(spec, parameter, span, None if curve is None else _to_moment_curve(curve),
                                                **options)


def nonlinear_verdict(spec: ModelSpec, alpha0_deg: float = 2.0, alpha_rate0_deg_s: float = 0.0,
                      orbits: float = 50.0, points_per_orbit: int = 400,
                      options: IntegratorOptions | None = None, moment_curve: str = "linear",
                      predictability: PredictabilityOptions | None = None,
                      ensemble: EnsembleOptions | None = None,
                      always_ensemble: bool = False) -> NonlinearVerdict:
    """nonlinear_run's run (same arguments) and its assessment (assess_nonlinear).

    FTLE, predictability horizon, and for a chaotic run the ensemble statistics that replace
    the single run's turn count and maximum angle. Costs the run, its FTLE (about twice a run),
    a second run at rtol / ratio and, when chaotic, perturbations x len(rtols) more runs (12 by
    default).

    Parameters
    ----------
    spec : ModelSpec
        The configured model.
    alpha0_deg : float
        Initial pitch angle [deg].
    alpha_rate0_deg_s : float
        Initial pitch rate [deg/s].
    orbits : float
        Orbital periods integrated [-].
    points_per_orbit : int
        Samples per orbit [-].
    options : IntegratorOptions, optional
        CVODE's options.
    moment_curve : str
        "linear" or "plate", as nonlinear_run takes it.
    predictability : PredictabilityOptions, optional
        The FTLE's and the horizon's settings.
    ensemble : EnsembleOptions, optional
        The ensemble's perturbations and tolerances.
    always_ensemble : bool
        Run the ensemble also for a regular run.

    Returns
    -------
    NonlinearVerdict
        The run and its assessment.
    """
    run = nonlinear_run(spec, alpha0_deg, alpha_rate0_deg_s, orbits, points_per_orbit, options, moment_curve)
    curve, _ = curve_for(spec, moment_curve)
    assessment = assess_nonlinear(run.model, math.radians(alpha0_deg), math.radians(alpha_rate0_deg_s), orbits, curve,
                                  points_per_orbit, options, predictability, ensemble, always_ensemble)
    return NonlinearVerdict(run, assessment)
