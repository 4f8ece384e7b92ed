"""Floquet analysis at one design point (docs/model.md), the stability margin (the ends of the
band or instability interval holding a design value) and every stable band of a parameter in a
range, both from the lifted rotation number (docs/model.md, "Stability regions"), and the
linear roll-yaw analysis (docs/model.md, "Roll and yaw").

``analyze_point`` is the one Floquet analysis of a model or of any periodic system
(``MathieuSystem``, ``SeriesSystem``, ``TabulatedSystem``, ``AffineSystem``, a Python
subclass of ``PeriodicSystem``), on the fast path or the CVODE path; its ``FloquetResult``
holds both monodromies, the Hill class (``HillSpectrum``; ``hill_spectrum`` from phi alone)
and every check. ``lyapunov_reduction`` is Lyapunov's criterion and the paper's reduction,
``stability_margin`` and ``stable_bands`` the margins, ``roll_yaw`` and ``roll_yaw_chart``
the roll-yaw class at a point and over a grid.
"""
from __future__ import annotations

import math

import numpy as np

from ._core import (
    AffineSystem, ConvergenceError, FastOptions, FloquetResult, HillSpectrum, IntegratorOptions, LyapunovReduction,
    MathieuSystem, ModelSpec, ModelSystem, PeriodicSystem, PitchModel, RollYawMargin, RollYawResult, RollYawSpectrum,
    SeriesSystem, StabilityMargin, StableBand, StableBands, SweepOptions, TabulatedSystem, check_choice, choices,
    default_margin_span, fast_path_isa, floquet_cvode, floquet_fast, hill_spectrum, lyapunov_reduction,
    make_pitch_model, parameter as registry_parameter, roll_yaw_chart as engine_roll_yaw_chart, roll_yaw_floquet,
    roll_yaw_margin as engine_roll_yaw_margin, roll_yaw_margin_span, roll_yaw_spectrum,
    stability_margin as engine_stability_margin, stable_bands as engine_stable_bands,
)
from ._export import Variable, dataframe, dataset, html_table, number, span, unit_name
from .chart import _axis_label, _axis_unit
from .nonlinear import _to_moment_curve, curve_for

__all__ = ["analyze_point", "FloquetResult", "FastOptions", "HillSpectrum", "hill_spectrum", "fast_path_isa",
           "PeriodicSystem", "ModelSystem", "MathieuSystem", "SeriesSystem", "TabulatedSystem", "AffineSystem",
           "lyapunov_reduction", "LyapunovReduction", "stability_margin", "StabilityMargin", "stable_bands",
           "StableBand", "StableBands", "margin_span", "roll_yaw", "roll_yaw_chart", "RollYawGrid", "RollYawResult",
           "RollYawSpectrum", "roll_yaw_spectrum", "ROLL_YAW_CLASSES", "roll_yaw_margin", "roll_yaw_margins",
           "RollYawMargin"]


_SWEEP = SweepOptions()  # the chart's defaults: one point is computed as a chart's cell


def analyze_point(model: PitchModel | PeriodicSystem, path: str = _SWEEP.path, fast: FastOptions | None = None,
                  cvode: IntegratorOptions | None = None,
                  boundary_tolerance: float = _SWEEP.boundary_tolerance) -> FloquetResult:
    """The Floquet analysis of one periodic system: both monodromies and every check.

    A PitchModel is analysed through its coefficients (its forcing ignored: the homogeneous
    equation about alpha = 0), as a chart computes one cell; any other periodic system
    (MathieuSystem, SeriesSystem, TabulatedSystem, AffineSystem, a Python subclass of
    PeriodicSystem) as it is. The fast path is 6th-order Magnus on a fixed grid with a
    Richardson error estimate (UntrustedEstimateWarning when the estimate is not trusted), the
    cvode path integrates both monodromies with CVODE over one period.

    Parameters
    ----------
    model : PitchModel or PeriodicSystem
        The model (make_model) or the periodic system.
    path : str
        'fast' or 'cvode' (default the chart's, 'fast').
    fast : FastOptions, optional
        The fast path's options (default the chart's, SweepOptions().fast).
    cvode : IntegratorOptions, optional
        CVODE's options on the cvode path (default the chart's, SweepOptions().cvode: Adams,
        rtol 1e-12, atol 1e-14).
    boundary_tolerance : float
        |phi| within this of 1 is a stability boundary [-] (default 1e-8).

    Returns
    -------
    FloquetResult
        phi, the Floquet multipliers and exponents, the Hill class, the rotation number, the
        damped spectral radius and the checks (error estimate, Wronskian).

    Raises
    ------
    InputError
        Where path is neither 'fast' nor 'cvode'.

    Examples
    --------
    >>> import dipte
    >>> r = dipte.analyze_point(dipte.make_model(forcing="none"))
    >>> m = dipte.analyze_point(dipte.floquet.MathieuSystem(a=1.0, q=0.2), path="cvode")
    """
    system = model if isinstance(model, PeriodicSystem) else ModelSystem(model)
    if check_choice("sweep_path", path, "Floquet path") == "fast":
        return floquet_fast(system, fast or _SWEEP.fast, boundary_tolerance)
    return floquet_cvode(system, cvode or _SWEEP.cvode, boundary_tolerance)


# The ends of the band or instability interval holding the model's (spec's, Mathieu system's)
# value of a parameter, by the engine (dipte/margin.hpp): stability_margin(model, parameter,
# span, *, xtol=1e-12, max_rotation_step=0.05, min_samples=64, fast=FastOptions()); `below`,
# `above` and `distance` are None where no boundary lies within span, `guaranteed` says whether
# the search could have skipped a band.
stability_margin = engine_stability_margin
# Every stable band of a parameter in [lo, hi]: stable_bands(spec, parameter, lo, hi, *, ...).
stable_bands = engine_stable_bands

# The default margin search span of a parameter at a spec [the parameter's unit], one set for
# `dipte floquet --margins` and the report: the registry's (Parameter.margin_span).
margin_span = default_margin_span


# The roll-yaw classes in the order of RollYawChart.classes' codes (-1: no periodic reference).
ROLL_YAW_CLASSES = tuple(name for name, _ in choices()["roll_yaw_class"])


def _given(**options) -> dict:
    """The options that are not None: the others take the engine's defaults (RollYawOptions)."""
    return {k: v for k, v in options.items() if v is not None}


def roll_yaw(model: PitchModel, curve=None, reference: str | None = None,
             integrator: IntegratorOptions | None = None,
             boundary_tolerance: float | None = None, path: str | None = None,
             fast: FastOptions | None = None) -> RollYawResult:
    """The linear roll-yaw Floquet analysis of the model (docs/model.md, "Roll and yaw").

    The model's vehicle, lateral derivatives and orbit, on the CVODE path (or the fast path): the 4 x 4 monodromy
    of (phi, psi, phi', psi'), its multipliers, class ('stable', 'neutral', 'unstable',
    'asymptotically_stable', 'boundary'), max |lambda|, error estimate, and the reference
    pitch motion it is linearised about. An argument left None takes the engine's default.

    Parameters
    ----------
    model : PitchModel
        The model (make_model).
    curve : optional
        C_m(alpha) of the reference pitch motion (a MomentCurve or what moment_curve takes);
        None: C_m = C_ma alpha.
    reference : str, optional
        'periodic_motion' (the forced periodic pitch; the model's forcing must be kepler; the
        default) or 'alpha_zero' (a labelled comparison, result.reference_label 'alpha = 0').
    integrator : IntegratorOptions, optional
        CVODE's options (default Adams, rtol 1e-11, atol 1e-13; the error estimate from a
        second run at 100 times both).
    boundary_tolerance : float, optional
        A multiplier within this of the unit circle is a boundary [-] (default 1e-8).
    path : str, optional
        'cvode' (the default) or 'fast': sixth-order Magnus steps for the 4 x 4 system, the
        reference pitch integrated on the same grid, Richardson's error estimate from the 2h grid
        (docs/model.md, "Roll and yaw: fast path").
    fast : FastOptions, optional
        The fast path's options (default theta 0.1, min_steps 64).

    Returns
    -------
    RollYawResult
        The monodromy, multipliers, class, spectral radius [per orbit], error estimate and
        the reference motion.

    Raises
    ------
    ConvergenceError
        Where no forced periodic pitch motion is found (reference 'periodic_motion').

    Examples
    --------
    >>> import dipte
    >>> r = dipte.floquet.roll_yaw(dipte.make_model(), reference="alpha_zero")
    """
    return roll_yaw_floquet(model, curve, **_given(reference=reference, integrator=integrator,
                                                   boundary_tolerance=boundary_tolerance, path=path, fast=fast))


class RollYawGrid(dict):
    """roll_yaw_chart's answer: a dict with a short repr and the exports of a chart.

    Its keys: 'axes' {name: values}, 'classes', 'class_names', 'spectral_radius',
    'error_estimate' and 'reference' (see roll_yaw_chart).
    """

    def _shares(self) -> list:
        names, counts = np.unique(np.asarray(self["class_names"], dtype=str), return_counts=True)
        return [(str(n), 100.0 * c / max(1, self["classes"].size)) for n, c in zip(names, counts)]

    def __repr__(self) -> str:
        axes = " x ".join(f"{n} {v[0]:g}..{v[-1]:g} ({len(v)})" if len(v) else f"{n} (0)"
                          for n, v in self["axes"].items())
        shares = ", ".join(f"{n} {s:.1f} %" for n, s in self._shares())
        return f"RollYawGrid({axes}: {self['classes'].size} cells; {shares}; about {self['reference']})"

    def _repr_html_(self) -> str:
        rows = [(f"axis {n}", span(v, _axis_unit(n))) for n, v in self["axes"].items()]
        rows += [("cells", number(int(self["classes"].size))), ("reference", self["reference"])]
        rows += [(f"{n} share", f"{s:.1f} %") for n, s in self._shares()]
        return html_table("RollYawGrid", rows)

    def _variables(self) -> tuple:
        coords = [Variable(n, (unit_name(n, _axis_unit(n)),), v, _axis_unit(n), _axis_label(n), {"parameter": n})
                  for n, v in self["axes"].items()]
        dims = tuple(c.name for c in coords)
        flags = {"flag_values": np.arange(-1, len(ROLL_YAW_CLASSES)),
                 "flag_meanings": " ".join(("no_reference",) + ROLL_YAW_CLASSES)}
        return coords, [Variable("classes", dims, self["classes"], "-", "the roll-yaw class code", flags),
                        Variable("spectral_radius", dims, self["spectral_radius"], "per orbit",
                                 "max |lambda| of the roll-yaw monodromy (nan: no reference)"),
                        Variable("error_estimate", dims, self["error_estimate"], "-",
                                 "the estimate of the error of the spectral radius (nan: no reference)")]

    def to_xarray(self):
        """The chart as an xarray Dataset.

        Needs xarray (pip install 'dipte[xarray]').

        Returns
        -------
        xarray.Dataset
            One dimension per axis (named with its unit, e.g. `inertia_xx_kg_m2`), `classes`
            (codes of ROLL_YAW_CLASSES, -1: no periodic reference; CF flag attributes),
            `spectral_radius` [per orbit], `error_estimate` [-]; attrs: the reference.
        """
        coords, variables = self._variables()
        return dataset(coords, variables, {"reference": self["reference"]})

    def to_dataframe(self):
        """The chart as a pandas DataFrame, one row per cell.

        Needs pandas.

        Returns
        -------
        pandas.DataFrame
            A MultiIndex over the axes (C order); columns classes, spectral_radius [per orbit],
            error_estimate [-].
        """
        coords, variables = self._variables()
        return dataframe(coords, variables, {"reference": self["reference"]})


def roll_yaw_chart(axes, spec: ModelSpec | None = None, curve=None, reference: str | None = None,
                   integrator: IntegratorOptions | None = None,
                   boundary_tolerance: float | None = None, path: str | None = None,
                   fast: FastOptions | None = None, threads: int | None = None) -> RollYawGrid:
    """The roll-yaw class over a grid of registry axes, cell by cell as roll_yaw.

    On the fast path by default. An argument left None takes the engine's default, as for
    roll_yaw.

    Parameters
    ----------
    axes : list of SweepAxis
        The axes (dipte.axis; any registry parameter, e.g. inertia_xx and inertia_zz).
    spec : ModelSpec, optional
        The model (default ModelSpec(), the DiPTE defaults).
    curve : optional
        C_m(alpha) of the reference pitch motion, as roll_yaw takes it.
    reference : str, optional
        'periodic_motion' or 'alpha_zero', as roll_yaw takes it.
    integrator : IntegratorOptions, optional
        CVODE's options, as roll_yaw takes them.
    boundary_tolerance : float, optional
        A multiplier within this of the unit circle is a boundary [-].
    path : str, optional
        'fast' (the default) or 'cvode', as roll_yaw takes it.
    fast : FastOptions, optional
        The fast path's options, as roll_yaw takes them.
    threads : int, optional
        Threads over the cells (0 or None: all) [-].

    Returns
    -------
    RollYawGrid
        A dict: 'axes' {name: values}, 'classes' (an int array shaped by the axes, the codes
        of ROLL_YAW_CLASSES, -1 where no periodic pitch exists), 'class_names' (the same as
        strings, 'no_reference' for -1), 'spectral_radius' [-] and 'error_estimate' [-] (NaN
        where -1), 'reference'; with to_xarray and to_dataframe.

    Examples
    --------
    >>> import dipte
    >>> grid = dipte.floquet.roll_yaw_chart([dipte.axis("inertia_xx", 0.005, 0.008, 2)])
    """
    spec = spec if spec is not None else ModelSpec()
    chart = engine_roll_yaw_chart(spec, list(axes), curve, **_given(reference=reference, integrator=integrator,
                                                                    boundary_tolerance=boundary_tolerance, path=path,
                                                                    fast=fast, threads=threads))
    shape = tuple(len(a.values) for a in chart.axes)
    classes = np.asarray(chart.classes, dtype=int).reshape(shape)
    names = np.array([ROLL_YAW_CLASSES[c] if c >= 0 else "no_reference" for c in classes.ravel()],
                     dtype=object).reshape(shape)
    return RollYawGrid({"axes": {a.name: np.asarray(a.values) for a in chart.axes}, "classes": classes,
                        "class_names": names, "spectral_radius": np.asarray(chart.spectral_radius).reshape(shape),
                        "error_estimate": np.asarray(chart.error_estimate).reshape(shape),
                        "reference": chart.reference, "path": chart.path,
                        "steps_per_period": chart.steps_per_period, "seconds": chart.seconds})


def roll_yaw_point(spec: ModelSpec, moment_curve: str = "linear") -> dict:
    """The roll-yaw verdict of a design point as plain Python (the point outputs' `roll_yaw`).

    About the forced periodic pitch when the spec's forcing is kepler (C_m(alpha) as for
    nonlinear_run), else about alpha = 0 and labelled so.

    Parameters
    ----------
    spec : ModelSpec
        The configured model.
    moment_curve : str
        "linear" or "plate", as nonlinear_run takes it (the geometry's curve when the spec has
        one).

    Returns
    -------
    dict
        reference, classification, multipliers [[re, im]], spectral_radius_per_orbit,
        error_estimate, invariant_tolerance, repeated_multiplier, det_error and
        reference_max_abs_alpha_deg; where no periodic pitch exists {'reference': 'periodic
        motion', 'classification': None, 'error': why}.
    """
    model = make_pitch_model(spec)
    reference = "periodic_motion" if model.forcing == "kepler" else "alpha_zero"
    curve, _ = curve_for(spec, moment_curve)
    try:
        r = roll_yaw(model, None if curve is None else _to_moment_curve(curve), reference)
    except ConvergenceError as e:
        return {"reference": "periodic motion", "classification": None, "error": str(e)}
    return {"reference": r.reference_label, "classification": r.classification,
            "multipliers": [[m.real, m.imag] for m in r.multipliers],
            "spectral_radius_per_orbit": r.spectral_radius, "error_estimate": r.error_estimate,
            "invariant_tolerance": r.spectrum.tolerance, "repeated_multiplier": r.spectrum.repeated,
            "det_error": r.det_error, "reference_max_abs_alpha_deg": math.degrees(r.reference_max_abs_alpha)}


def format_roll_yaw(v: dict) -> str:
    """One line of text for roll_yaw_point's verdict.

    Parameters
    ----------
    v : dict
        roll_yaw_point's answer.

    Returns
    -------
    str
        The line, indented by two spaces.
    """
    if v["classification"] is None:
        return f"  roll-yaw (about the {v['reference']}): not computed: {v['error']}"
    repeated = {1: ", multiplier +1 repeated", -1: ", multiplier -1 repeated"}.get(v["repeated_multiplier"], "")
    about = "the periodic motion" if v["reference"] == "periodic motion" else v["reference"]
    return (f"  roll-yaw (linear, about {about}, max |alpha_ref| {v['reference_max_abs_alpha_deg']:.3g} deg): "
            f"{v['classification']}{repeated}, max |lambda| = {v['spectral_radius_per_orbit']:.10g} per orbit "
            f"(error estimate {v['error_estimate']:.1e})")


# --- roll-yaw margins (docs/model.md, "Roll-yaw margins") ------------------------------------

#: The parameters `dipte floquet --margins` and the report search for the roll-yaw verdict: the
#: pitch stiffness, the roll axis's inertia (k_R = (I_yy - I_zz) / I_xx changes sign through the
#: design's I_zz = I_yy) and the yaw stiffness C_nbeta.
ROLL_YAW_MARGIN_PARAMETERS = ("cma", "inertia_zz", "cnbeta")
#: The report's quick mode: coarser brackets and fewer initial samples (the same step control: a
#: larger max_invariant_step skips the narrow band of instability just above C_ma = -1.161 of the
#: default), over I_zz alone: C_ma's and C_nbeta's searches cross large changes of the invariants
#: (about 150 and 130 analyses at the defaults, against 17 for I_zz).
ROLL_YAW_QUICK = {"xtol": 1e-3, "min_samples": 2}
ROLL_YAW_QUICK_PARAMETERS = ("inertia_zz",)


def roll_yaw_margin(spec: ModelSpec, parameter: str, span: float | None = None, moment_curve: str = "linear",
                    reference: str | None = None, **options) -> RollYawMargin:
    """How far `parameter` can move from `spec`'s value before the roll-yaw verdict changes.

    The nearest value on each side whose roll-yaw class is unstable (for an unstable design: not
    unstable), each sample the engine's roll-yaw analysis (dipte._core.roll_yaw_margin; docs/model.md,
    "Roll-yaw margins"). A neutral design (the default's repeated +1, I_yy = I_zz) is a knife edge:
    its margin is the distance to the nearest unstable value on each side, 0 to xtol on a side where
    the body turns unstable at once.

    Parameters
    ----------
    spec : ModelSpec
        The model (its forcing kepler for the periodic reference; else about alpha = 0, said in
        ``about_note``).
    parameter : str
        A registry parameter (cma, inertia_xx, inertia_zz, cnbeta, ...).
    span : float, optional
        Searched within value +- span [the parameter's unit]; None: roll_yaw_margin_span.
    moment_curve : str
        C_m(alpha) of the periodic reference: "linear" or "plate" (the geometry's when it has one).
    reference : str, optional
        "periodic_motion" (default) or "alpha_zero".
    **options
        xtol [-], max_invariant_step [-], min_samples [-], integrator, boundary_tolerance.

    Returns
    -------
    RollYawMargin
        below, above, distance [the parameter's unit] (None: no boundary within span), the classes.
    """
    span = roll_yaw_margin_span(parameter, spec) if span is None else span
    curve, _ = curve_for(spec, moment_curve)
    return engine_roll_yaw_margin(spec, parameter, span, None if curve is None else _to_moment_curve(curve),
                                  **_given(reference=reference), **options)


def roll_yaw_margin_dict(m: RollYawMargin, unit: str) -> dict:
    """A roll-yaw margin as plain Python: every length a {value, unit} object.

    Parameters
    ----------
    m : RollYawMargin
        The margin.
    unit : str
        Its parameter's unit.

    Returns
    -------
    dict
        parameter, design_value, below, above, distance, the searched range, the search's step
        bound and cost (each a {value, unit}), the classes and the reference.
    """
    def quantity(x):
        return {"value": x, "unit": unit}
    return {"parameter": m.parameter, "design_value": quantity(m.value), "below": quantity(m.below),
            "above": quantity(m.above), "distance": quantity(m.distance), "span": quantity(m.span),
            "searched_below": quantity(m.searched_below), "searched_above": quantity(m.searched_above),
            "design_class": m.design_class, "class_below": m.class_below, "class_above": m.class_above,
            "reference": m.reference, "about_note": m.about_note,
            "reference_ends_below": quantity(m.reference_ends_below),
            "reference_ends_above": quantity(m.reference_ends_above),
            "unresolved_below": quantity(m.unresolved_below), "unresolved_above": quantity(m.unresolved_above),
            "guaranteed": m.guaranteed, "max_invariant_step": {"value": m.max_invariant_step, "unit": "-"},
            "evaluations": {"value": m.evaluations, "unit": "analyses"}}


def format_roll_yaw_margin(d: dict) -> str:
    """One line of text (and notes below it) for a roll-yaw margin, as `dipte floquet --margins` prints it.

    Parameters
    ----------
    d : dict
        A margin as roll_yaw_margin_dict gives it (numbers as {value, unit}).

    Returns
    -------
    str
        The text, indented for the CLI's list of margins.
    """
    unit = d["design_value"]["unit"]
    unit = "" if unit == "-" else " " + unit  # dimensionless: no unit word
    side = lambda x: "none" if x["value"] is None else f"{x['value']:.8g}"  # noqa: E731
    about = "about the periodic motion" if d["reference"] == "periodic_motion" else "about alpha = 0"
    what = "unstable" if d["design_class"] != "unstable" else "not unstable"
    head = f"  roll-yaw margin in {d['parameter']} ({about}, {d['design_class']} at {d['design_value']['value']:.8g}{unit})"
    if d["distance"]["value"] is None:
        text = f"{head}: no {what} value within +- {d['span']['value']:.4g}{unit}"
    else:
        text = (f"{head}: nearest {what} value below at {side(d['below'])}, above at {side(d['above'])} "
                f"(distance {d['distance']['value']:.4g}{unit}; searched +- {d['span']['value']:.4g})")
    text += (f" (stepped: invariants changing by <= {d['max_invariant_step']['value']:g}, "
             f"{d['evaluations']['value']} analyses)")
    for end, where in (("reference_ends_below", "below"), ("reference_ends_above", "above")):
        if d[end]["value"] is not None:
            text += f"\n    the periodic pitch is lost {where} the design value at {d[end]['value']:.8g}"
    for end, where in (("unresolved_below", "below"), ("unresolved_above", "above")):
        if d.get(end, {"value": None})["value"] is not None:
            text += (f"\n    the search {where} the design value ended unresolved at {d[end]['value']:.8g}: the "
                     f"invariants change by more than {d['max_invariant_step']['value']:g} across the smallest step")
    if d["about_note"]:
        text += f"\n    {d['about_note']}"
    return text


def roll_yaw_margins(spec: ModelSpec, moment_curve: str = "linear", parameters=ROLL_YAW_MARGIN_PARAMETERS,
                     quick: bool = False) -> dict:
    """The roll-yaw margins of a design point in each of `parameters`, as plain Python.

    Parameters
    ----------
    spec : ModelSpec
        The model, with its forcing (kepler: about the periodic motion).
    moment_curve : str
        C_m(alpha) of the periodic reference ("linear" or "plate"; the geometry's when it has one).
    parameters : sequence of str
        Registry parameters, each at its roll_yaw_margin_span.
    quick : bool
        The report's quick mode (ROLL_YAW_QUICK: coarser brackets, fewer samples).

    Returns
    -------
    dict
        parameter -> roll_yaw_margin_dict.
    """
    options = ROLL_YAW_QUICK if quick else {}
    return {p: roll_yaw_margin_dict(roll_yaw_margin(spec, p, moment_curve=moment_curve, **options),
                                    registry_parameter(p).unit) for p in parameters}
