"""`dipte analyze`: the DiPTE stability report — the paper's analysis reproduced,
corrected and extended, from one configuration (one model: _core.model_from_config). Every number in report.html comes from
results.json (value and unit), which this module fills from the engine's results."""
from __future__ import annotations

import base64
import contextlib
import html
import json
import math
import os
import re
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from ._core import (
    BasisOptions, Config, DensityProfile, FitSource, PitchModel, SolverError, SweepAxis,
    __version__, chart_spec, check_config, earth_mu, fast_path_isa, fit_basis, forcing_acceleration, held_out_times,
    integrator_options, linear_axis, load_config, log_axis, lyapunov_reduction, make_pitch_model, model_from_config,
    parameter, sample_orbit, spec_orbit, stability_margin, stable_bands, sweep_dipte, sweep_options,
)
from ._export import html_table
from ._files import check_output, finite_or_none, os_reason
from .aero import along_orbit, coupling_database
from .attitude import attitude_run
from .chart import run_sweep
from .distributed import active_client, chart as distributed_chart
from .fit import PAPER_CHOICE, density_fit_table
from .floquet import (ROLL_YAW_MARGIN_PARAMETERS, ROLL_YAW_QUICK_PARAMETERS, analyze_point, margin_span, roll_yaw_chart, roll_yaw_margins,
                      roll_yaw_point)
from .nonlinear import (_to_moment_curve, continue_periodic_motion, curve_for, nonlinear_verdict, periodic_motion,
                        stability_margin_about_motion)
from .pitch import SMALL_ANGLE_DEG, run_pitch
from .summary import orbit_summary
from .timeline import mission


def q(value, unit: str, note: str = "") -> dict:
    """A number with its unit (and what it is), as results.json holds every number.

    Parameters
    ----------
    value : float or int or str or None
        The number.
    unit : str
        Its unit.
    note : str
        What it is.

    Returns
    -------
    dict
        value (None where it is NaN), unit (and note).
    """
    out = {"value": None if value is None or (isinstance(value, float) and math.isnan(value)) else value,
           "unit": unit}
    if note:
        out["note"] = note
    return out


@dataclass
class Figure:
    """A figure to draw: plots.<function>(*before, path, *after, **options) writes it.

    Parameters
    ----------
    function : str
        The dipte.plots function's name.
    before : tuple
        The arguments before the path.
    after : tuple
        The arguments after it.
    options : dict
        Its keyword arguments.
    """

    function: str
    before: tuple
    after: tuple = ()
    options: dict = field(default_factory=dict)


def _figure(function: str, first, *after, **options) -> Figure:
    return Figure(function, (first,), after, options)


@dataclass
class Results:
    """What the analysis computed, everything the report shows.

    The numbers (value + unit, as results.json holds them), the figures as data to draw, and
    the configuration.

    Parameters
    ----------
    numbers : dict
        results.json's content.
    figures : dict
        name -> Figure.
    config : Config
        The configuration.
    quick : bool
        Reduced resolution.
    profile_file : str, optional
        The configuration's profile file as an absolute path (None for an embedded profile):
        render copies it beside inputs.toml.
    vehicle_file : str, optional
        The vehicle file of aero.model = "geometry" as an absolute path (None without one):
        render copies it beside inputs.toml too.
    """

    numbers: dict
    figures: dict  # name -> Figure
    config: object
    quick: bool = False
    #: The configuration's profile file as an absolute path (None for an embedded profile):
    #: render copies it beside inputs.toml.
    profile_file: str = None
    #: The vehicle file of aero.model = "geometry" as an absolute path (None without one):
    #: render copies it beside inputs.toml too.
    vehicle_file: str = None

    def __repr__(self) -> str:
        return f"Results({_headline(self.numbers)}; {len(self.figures)} figures to draw)"

    def _repr_html_(self) -> str:
        return html_table("Results", _headline_rows(self.numbers) + [("figures to draw", len(self.figures))])


@dataclass
class Report:
    """What `analyze` made: the results (value + unit), figure files and the report.

    Parameters
    ----------
    results : dict
        The numbers, as results.json holds them.
    figure_files : dict
        Figure name -> PNG path.
    outdir : pathlib.Path
        The report's folder.
    html : pathlib.Path
        report.html.
    seconds : float
        Wall time of the run [s].
    """

    results: dict
    figure_files: dict = field(default_factory=dict)   # name -> PNG path
    outdir: Path = None
    html: Path = None
    seconds: float = 0.0

    @property
    def figures(self) -> dict:
        """Deprecated name of figure_files (name -> PNG path: files, not figures)."""
        import warnings
        warnings.warn("Report.figures is deprecated: it holds the figures' PNG paths; use Report.figure_files",
                      DeprecationWarning, stacklevel=2)
        return self.figure_files

    def __repr__(self) -> str:
        where = f"{self.html}, " if self.html else ""
        return f"Report({where}{_headline(self.results)}; {len(self.figure_files)} figures, {self.seconds:.1f} s)"

    def _repr_html_(self) -> str:
        rows = [("report", str(self.html) if self.html else "not written")] + _headline_rows(self.results)
        return html_table("Report", rows + [("figures", len(self.figure_files)), ("time", f"{self.seconds:.1f} s")])

    def value(self, *keys):
        """results[k1][k2]...['value'].

        Parameters
        ----------
        *keys : str
            The keys from the top of results.

        Returns
        -------
        object
            The value.
        """
        node = self.results
        for k in keys:
            node = node[k]
        return node["value"]


def _headline(numbers: dict) -> str:
    """The design point's class, phi and damped spectral radius, for the reprs."""
    f = numbers.get("floquet")
    if not f:
        return "no Floquet result"
    return (f"{f['hill_class']}, phi = {f['phi']['value']:.7g}, max |lambda_D| = "
            f"{f['damped_spectral_radius']['value']:.7g} per orbit")


def _headline_rows(numbers: dict) -> list:
    """The headline of the reprs as (quantity, value) rows."""
    f = numbers.get("floquet")
    if not f:
        return [("Floquet", "no result")]
    return [("Hill class", f["hill_class"]), ("phi", f"{f['phi']['value']:.7g}"),
            ("max |lambda_D|", f"{f['damped_spectral_radius']['value']:.7g} per orbit")]


class _Stages:
    def __init__(self, quiet: bool, total: int):
        self.quiet, self.total, self.n, self.start = quiet, total, 0, time.perf_counter()

    def __call__(self, what: str) -> None:
        self.n += 1
        if not self.quiet:
            print(f"[{self.n}/{self.total}] {what} ({time.perf_counter() - self.start:.1f} s)", file=sys.stderr)


def _chart(config, axes, quiet, label, model, configured=True):
    """A chart of `model` (a ModelSpec: the configured one, made once, so that a geometry is
    not evaluated again per chart; configured=False for another) over other axes, with the
    configuration's [sweep] options; on the Dask cluster of `dipte analyze --scheduler` when
    `model` is the configured one (the workers make it again from the configuration)."""
    client = active_client() if configured else None
    if client is not None:
        # Without the roll-yaw fields, which the report does not read from these charts and a
        # chart in chunks cannot carry yet (distributed.chart refuses sweep.roll_yaw = true).
        return distributed_chart(config.override("sweep.roll_yaw=false"), axes, client=client, quiet=quiet,
                                 label=label)
    spec = chart_spec(config, model)
    spec.axes = axes
    return run_sweep(sweep_dipte, spec, label, quiet)


def _axis(a, num: int):
    """The SweepAxis of a configured [[sweep.axes]] entry, with `num` values."""
    return (log_axis if a.scale == "log" else linear_axis)(a.name, a.start, a.stop, num)


def _first_stable_band(spec, start: float = -1e-6, span: float = 3.0) -> float:
    """The lower end of the stable C_ma interval adjacent to C_ma = 0 from below (the
    engine's margin search from `start`); nan when `start` itself is not stable."""
    point = spec.with_values(cma=start)
    if abs(analyze_point(make_pitch_model(point)).phi) >= 1:
        return float("nan")
    below = stability_margin(point, "cma", span).below
    return float("nan") if below is None else below


def analyze(config=None, outdir="dipte-report", quick: bool = False, quiet: bool = True) -> Report:
    """Runs the whole analysis and writes OUTDIR/report.html, the figures, results and inputs.

    The figures as PNG, results.json and inputs.toml. Files appear only when everything
    succeeded; an interrupted run leaves none. Two stages: compute (every number and figure's
    data) and render (files from them alone).

    Parameters
    ----------
    config : Config or str or os.PathLike, optional
        The configuration, or a path to its TOML file (None: the defaults).
    outdir : str or os.PathLike
        The report's folder (made if missing).
    quick : bool
        Reduced resolution (seconds, for tests).
    quiet : bool
        No progress on stderr.

    Returns
    -------
    Report
        The results (value + unit), figure files and the report.

    Raises
    ------
    OSError
        Where the folder cannot be written, or another dipte analyze is writing to it.

    Examples
    --------
    >>> import dipte
    >>> report = dipte.analyze(outdir="out", quick=True)
    """
    config = config if config is not None else Config()
    if isinstance(config, (str, os.PathLike)):
        config = load_config(str(config))
    check_config(config)  # errors that span keys, before any file or computation
    outdir = Path(outdir)
    created = False  # a folder this run made is removed again if the run fails and leaves it empty
    try:
        try:
            outdir.mkdir(parents=True)
            created = True
        except FileExistsError:
            pass
        lock = _lock_folder(outdir)
        _remove_stale_partials(outdir)
        staging = Path(tempfile.mkdtemp(prefix=".dipte-partial-", dir=outdir))
    except OSError as exc:
        if created:
            shutil.rmtree(outdir, ignore_errors=True)
        raise OSError(f"cannot write the report to '{outdir}': {os_reason(exc)}") from None
    t_start = time.perf_counter()
    try:
        results = compute(config, quick, quiet)
        try:
            report = render(results, staging, inputs_folder=outdir.resolve())
            # Publish: every file moved into place by rename, the page last; none if any
            # target is a device, FIFO or folder (only regular files are replaced).
            files = sorted(staging.iterdir(), key=lambda p: p.name == "report.html")
            for f in files:
                check_output(outdir / f.name)
            for f in files:
                os.replace(f, outdir / f.name)
        except OSError as exc:  # no space, a read-only folder: the message names the folder and the file
            where = f" (writing '{exc.filename}')" if exc.filename else ""
            raise OSError(f"cannot write the report to '{outdir}': {os_reason(exc)}{where}") from None
        report.figure_files = {k: outdir / Path(v).name for k, v in report.figure_files.items()}
        report.outdir, report.html = outdir, outdir / "report.html"
        report.seconds = time.perf_counter() - t_start
        return report
    finally:
        shutil.rmtree(staging, ignore_errors=True)
        # Removed while still held: a run that opened it meanwhile fails its non-blocking lock.
        with contextlib.suppress(OSError):
            os.unlink(outdir / ".dipte-lock")
        lock.close()
        if created:
            try:
                outdir.rmdir()  # only if empty: a published report stays
            except OSError:
                pass


def _remove_stale_partials(outdir: Path) -> None:
    """Removes the staging folders (.dipte-partial-*) that a killed run (SIGKILL, a power cut)
    left in OUTDIR. Safe under the lock: only a run holding it stages here, so these belong to
    no live run. Only folders are removed, and a symbolic link is unlinked, never followed."""
    for p in outdir.glob(".dipte-partial-*"):
        if p.is_symlink() or not p.is_dir():
            continue
        shutil.rmtree(p, ignore_errors=True)


def _lock_folder(outdir: Path):
    """An exclusive lock on OUTDIR/.dipte-lock for the run: a second `dipte analyze` into the
    same folder fails at once instead of replacing the first one's files as they appear."""
    import fcntl
    handle = open(outdir / ".dipte-lock", "a")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.close()
        raise OSError(f"another dipte analyze is writing to '{outdir}' (it holds {outdir / '.dipte-lock'})") from None
    return handle


@dataclass(frozen=True)
class _Case:
    """What every stage of compute reads: the configuration, the one model made from it
    (`spec`: every point, chart, margin and pitch run is built from it; with aero.model =
    "geometry" its vehicle and coefficients come from the vehicle file) and its variants."""

    config: object
    spec: object
    quick: bool
    quiet: bool

    @cached_property
    def physical(self):
        """The Floquet analysis's model: homogeneous (no forcing)."""
        return self.spec.with_options(forcing="none")

    @cached_property
    def aero_only(self):
        """The paper's model: homogeneous, without the gravity-gradient torque."""
        return self.spec.with_options(forcing="none", gravity_gradient=False)

    @cached_property
    def orbit(self):
        """The model's orbit."""
        return spec_orbit(self.spec)

    @property
    def xtol(self) -> float:
        """The margins' and bands' root tolerance: quick mode brackets the boundaries less
        tightly, with the same search, so it finds the same boundaries to its tolerance."""
        return 1e-8 if self.quick else 1e-12

    @property
    def stiff_cma_factor(self) -> float:
        """How far "What Hill stability needs" searches C_ma on the stiffer side, in units of
        max(1, |C_ma|): 100 (full), 10 (quick). The bands' count, and so the search's cost, grows
        as the square root of the stiffness: 100 x the default C_ma took 6 s of the quick
        report's 14 s of computing, and 33 s with the 3U geometry's C_ma (-25 /rad), measured."""
        return 10.0 if self.quick else 100.0


def compute(config, quick: bool = False, quiet: bool = True) -> Results:
    """The analysis: every number of the report and the data of every figure, nothing written.

    Each stage fills its entries of results.json (R) and the figures it draws (figs).

    Parameters
    ----------
    config : Config
        The configuration (dipte.Config(), dipte.load_config(path)).
    quick : bool
        Reduced resolution (seconds, for tests).
    quiet : bool
        No progress on stderr.

    Returns
    -------
    Results
        The numbers (value + unit), the figures as data and the configuration, for render.

    Examples
    --------
    >>> import dipte
    >>> from dipte import report
    >>> results = report.compute(dipte.Config(), quick=True)
    >>> files = report.render(results, "out")
    """
    stage = _Stages(quiet, 11)
    case = _Case(config, model_from_config(config), quick, quiet)
    spec = case.spec
    # The configured chart (its axes' names, values and size) checked before any stage, as
    # `dipte config --check` does: a bad axis fails at once, not after the stages before the charts.
    chart_spec(config, spec)
    R: dict = {"meta": {"dipte_version": __version__, "quick": quick, "fast_path_isa": fast_path_isa()},
               "design_point": _design_point(case)}
    figs: dict = {}
    if spec.geometry is not None:
        R["geometry"], figs["aero_curve"] = _geometry_results(spec.geometry)
    R["design_point"].update(_design_point_physics(spec))

    stage("orbit and atmosphere")  # 1.
    R["orbit"], R["atmosphere"], figs["density_profiles"] = _orbit_results(case)

    stage("elliptic-basis fits")  # 2.
    R["fit_table"], rows, figs["density_fit"] = _fit_results(case)

    stage("aerodynamic moments")  # 3. from both sources
    R["moments"], exact, figs["moments"] = _moment_results(case)

    stage("pitch histories (CVODE)")  # 4.
    orbits = min(config.orbits, 5.0) if quick else config.orbits
    options = integrator_options(config)
    runs = _pitch_runs(case, exact, orbits, options)
    R["pitch"], pitch_figures = _pitch_results(case, runs, orbits)
    figs.update(pitch_figures)
    # Beside them, what the vehicle does beyond small angles (same stage: CVODE again).
    R["nonlinear"], figs["nonlinear_pitch"] = _nonlinear_results(spec, config, runs, orbits, options)

    stage("Floquet analysis and stability margins")  # 5. Floquet at the design point, margins by root finding
    points = _floquet_points(case)
    spans = {p: margin_span(p, case.physical) for p in ("cma", "damping_sum", "inertia", "sigma", "apogee_km")}
    margins = _margins(case.physical, config, spans, case.xtol)
    motion, curve_name = _design_motion(case)
    needs, design = _needs(case)
    R["continuation"], figure = _continuation_results(case.physical, config, spec.coefficients.cma, spans["cma"],
                                                      needs["cma"], quick)
    if figure is not None:  # none without the kepler forcing or a motion at the design value
        figs["continuation"] = figure
    R["floquet"] = _floquet_numbers(spec, points, margins, spans, motion, curve_name, needs, design)

    # Lyapunov's sufficient condition against the exact first stable band of C_ma below 0.
    R["lyapunov"], lyap, band = _lyapunov_results(case)

    stage("three axes: roll and yaw")  # 5b. (docs/model.md, "Roll and yaw"; docs/attitude.md)
    R["three_axes"], three_axes_figures = _three_axes_results(case, R["floquet"], orbits, options)
    figs.update(three_axes_figures)

    stage("stability charts")  # 6.
    R["charts"], chart_figures = _chart_results(case, band, lyap)
    figs.update(chart_figures)

    stage("sensitivity")  # 7.
    R["sensitivity"], figs["sensitivity"] = _sensitivity_results(case, margins, motion, points["fast"])

    stage("over the mission")  # 8. (docs/mission.md): the decay and the verdict at every orbit
    R["mission"], figs["mission_timeline"] = _mission_results(config, spec, quick, quiet)

    stage("paper vs dipte")  # 9. (docs/model.md), every number computed here
    R["paper_vs_dipte"] = _paper_vs_dipte(spec, case.orbit, spec.profile, exact, points["hom"], points["fast"], runs,
                                          rows, lyap, band, points["fast_aero"])

    stage("results complete")
    custom = config.profile not in DensityProfile.embedded_names()
    return Results(R, figs, config, quick, os.path.abspath(config.profile) if custom else None,
                   os.path.abspath(config.aero_vehicle) if spec.geometry is not None else None)


def _design_point(case: _Case) -> dict:
    """results.json's "design_point": the configured coefficients and vehicle."""
    spec = case.spec
    return {"cma": q(spec.coefficients.cma, "-"),
            "damping_sum": q(spec.coefficients.damping_sum, "-", "w = C_mq + C_madot"),
            "inertia": q(spec.vehicle.inertia, "kg m^2"),
            "reference_area": q(spec.vehicle.reference_area, "m^2"),
            "reference_length": q(spec.vehicle.reference_length, "m"),
            "aero_model": case.config.aero_model}


def _design_point_physics(spec) -> dict:
    """The rest of "design_point" (after "geometry" in results.json): the inertias and the
    model's switches."""
    vehicle = spec.vehicle
    return {"inertia_xx": q(vehicle.inertia_xx, "kg m^2"), "inertia_zz": q(vehicle.inertia_zz, "kg m^2"),
            "sigma": q(vehicle.sigma, "-", "(I_zz - I_xx) / J"),
            "density_scale": q(spec.density_scale, "-"),
            "gravity_gradient": bool(spec.gravity_gradient)}


def _orbit_results(case: _Case) -> tuple:
    """Stage 1: results.json's "orbit" and "atmosphere" and the density profiles' figure."""
    spec, orbit, profile = case.spec, case.orbit, case.spec.profile
    s = orbit_summary(orbit, profile)
    out = {
        "apogee_altitude": q(s.apogee_altitude_km, "km"), "perigee_altitude": q(s.perigee_altitude_km, "km"),
        "semi_major_axis": q(s.semi_major_axis_km, "km"), "eccentricity": q(s.eccentricity, "-"),
        "period": q(s.period_s, "s"), "apogee_speed": q(s.apogee_speed_m_s, "m/s"),
        "perigee_speed": q(s.perigee_speed_m_s, "m/s"), "apogee_density": q(s.apogee_density_kg_m3, "kg/m^3"),
        "perigee_density": q(s.perigee_density_kg_m3, "kg/m^3"),
        "density_ratio": q(s.density_ratio_perigee_apogee, "-", "perigee / apogee"),
        "inclination": q(spec.inclination_deg, "deg", "the paper states none"),
        "argument_of_perigee": q(spec.argument_of_perigee_deg, "deg", "the paper states none"),
    }
    atmosphere = {"source": profile.source, "provenance": list(profile.provenance),
                  "interpolation": profile.interpolation, "co_rotating": bool(spec.co_rotating),
                  "altitude": "r - R_E above a spherical Earth (the oblate Earth's geodetic altitude, up to "
                              "about 13 km higher at 51.6 deg latitude, is left out)"}
    profiles = {n: DensityProfile.embedded(n) for n in DensityProfile.embedded_names()}
    if profile.source not in {p.source for p in profiles.values()}:
        profiles["configured"] = profile
    return out, atmosphere, _figure("plot_density_profiles", profiles, orbit)


def _fit_results(case: _Case) -> tuple:
    """Stage 2: results.json's "fit_table", its rows (FitRow) and the fit's figure."""
    spec, orbit, profile = case.spec, case.orbit, case.spec.profile
    harmonics = (5, 10) if case.quick else (5, 10, 20)
    rows = density_fit_table(orbit, profile, harmonics=harmonics, samples=spec.fit_samples,
                             sampling=spec.fit_sampling)
    table = [{"method": r.method, "family": r.family, "harmonics": r.harmonics, "scaling": r.scaling,
              "target": r.target, "m": q(r.m, "-", "elliptic parameter m = k^2"),
              "sum_squares": q(r.sum_squares, "(kg/m^3)^2"),
              "held_out_max_rel": q(r.held_out_max_rel, "-")} for r in rows]
    figure = Figure("plot_density_fit", (orbit, profile), (), {"harmonics": max(harmonics), "samples": spec.fit_samples})
    return table, rows, figure


def _moment_results(case: _Case) -> tuple:
    """Stage 3: results.json's "moments" from the exact and the fitted source, the exact
    model (the pitch runs and the paper comparison use it) and the moments' figure."""
    spec = case.spec
    exact = make_pitch_model(spec.with_options(source="exact"))
    fit = make_pitch_model(spec.with_options(source="fit"))
    t = np.linspace(0, case.orbit.period, 4001)
    ce, cf = exact.at_times(t), fit.at_times(t)
    out = {
        "max_abs_alpha_moment": q(float(np.max(np.abs(ce.alpha_moment))), "1/s^2", "max |M_alpha| (at perigee)"),
        "max_abs_pitch_rate_moment": q(float(np.max(np.abs(ce.pitch_rate_moment))), "1/s"),
        "fit_vs_exact_max_rel_alpha_moment": q(_relative(np.max(np.abs(cf.alpha_moment - ce.alpha_moment)),
                                                         np.max(np.abs(ce.alpha_moment))), "-",
                                               "none when M_alpha is zero (C_ma = 0)"),
        "area_factor": q(exact.area_factor, "m^2/kg", "A = S l^2 / (4 J)"),
    }
    return out, exact, _figure("plot_moments", [exact, fit], labels=["exact", "fit"])


def _pitch_runs(case: _Case, exact, orbits: float, options) -> dict:
    """Stage 4's runs: the pitch histories of both sources and the three forcings (CVODE)."""
    config, spec = case.config, case.spec
    runs = {}
    for key, source, forcing, label in [("exact_kepler", "exact", config.forcing, f"exact, {config.forcing} forcing"),
                                        ("fit_kepler", "fit", config.forcing, f"fit, {config.forcing} forcing"),
                                        ("exact_paper", "exact", "paper", "exact, paper forcing"),
                                        ("exact_none", "exact", "none", "exact, homogeneous")]:
        model = exact if (source, forcing) == ("exact", config.forcing) else make_pitch_model(
            spec.with_options(source=source, forcing=forcing))
        runs[key] = run_pitch(model, config.alpha0_deg, config.alpha_rate0_deg_s, orbits,
                              config.points_per_orbit, options, config.full_cone_deg, label=label)
    return runs


def _pitch_results(case: _Case, runs: dict, orbits: float) -> tuple:
    """Stage 4's numbers: results.json's "pitch" and the three pitch figures."""
    out = {}
    for key, r in runs.items():
        f = r.numbers()
        out[key] = {
            "label": r.label, "orbits": q(orbits, "orbits"),
            "final_alpha": q(f["final_alpha_deg"], "deg"),
            "steady_max_abs_alpha": q(f["steady_max_abs_alpha_deg"], "deg", "over the last 5 orbits"),
            "pointing_limit": q(f["pointing_limit_deg"], "deg"),
            "pointing_margin": q(f["pointing_margin_deg"], "deg"),
            "pointing_met": f["pointing_met"],
            "max_abs_alpha_first_orbit": q(f["max_abs_alpha_per_orbit_deg"][0], "deg"),
            "cvode_steps": q(f["cvode_steps"], "steps"),
        }
    # The pitch equation is linear in alpha (small angles): beyond about 10 deg its solutions
    # are not the vehicle's motion, only evidence that the requirement fails and why.
    out["full_cone"] = q(case.config.full_cone_deg, "deg", "pointing requirement, full cone")
    out["small_angle_limit"] = q(SMALL_ANGLE_DEG, "deg", "validity of the linear pitch equation")
    out["beyond_small_angles"] = [k for k, r in runs.items() if float(np.max(np.abs(r.alpha_deg))) > SMALL_ANGLE_DEG]
    out["exact_vs_fit_max_abs_difference"] = q(
        float(np.max(np.abs(runs["exact_kepler"].alpha_deg - runs["fit_kepler"].alpha_deg))), "deg")
    figures = {"pitch_sources": _figure("plot_pitch_history", [runs["exact_kepler"], runs["fit_kepler"]]),
               "pitch_forcing": _figure("plot_pitch_history",
                                        [runs["exact_kepler"], runs["exact_paper"], runs["exact_none"]]),
               "phase_plane": _figure("plot_phase_plane", [runs["exact_kepler"], runs["exact_none"]])}
    return out, figures


def _floquet_points(case: _Case) -> dict:
    """Stage 5's Floquet results at the design point: the homogeneous model `hom`, its fast
    path `fast` and CVODE reference `ref`, and the fast path of the paper's model `fast_aero`."""
    config = case.config
    hom = make_pitch_model(case.physical)
    return {"hom": hom, "fast": analyze_point(hom, "fast", config.fast),
            "ref": analyze_point(hom, "cvode", cvode=sweep_options(config).cvode),
            "fast_aero": analyze_point(make_pitch_model(case.aero_only), "fast", config.fast)}


def _design_motion(case: _Case) -> tuple:
    """The design point's forced periodic motion (docs/model.md, "The forced periodic motion")
    and the name of its moment curve: the multipliers of the variational equation about it,
    beside those about alpha = 0. Only with the kepler forcing, the one the nonlinear equation
    is written for (without forcing the motion is alpha = 0; the paper's forcing is a
    linear-model variant); None where none is computed or CVODE could not follow it."""
    physical = case.physical
    curve, curve_name = curve_for(physical, case.config.aero_moment_curve)
    if case.config.forcing != "kepler":
        return None, curve_name
    try:
        return periodic_motion(make_pitch_model(physical.with_options(forcing="kepler", source="exact")),
                               curve), curve_name
    except SolverError:  # CVODE could not follow a start over the period (a tumbling motion)
        return None, curve_name


def _needs(case: _Case) -> tuple:
    """What Hill stability needs: every stable band of C_ma, sigma, J and the apogee in a range
    (C_ma: stiffer values only, over a wide span; the others around the design value), and the
    design values. ({parameter: StableBands}, {parameter: design value})."""
    physical = case.physical
    cma0, sigma0, J0 = physical.coefficients.cma, physical.vehicle.sigma, physical.vehicle.inertia
    apogee0 = physical.apogee_km
    ranges = {"cma": (cma0 - case.stiff_cma_factor * max(1.0, abs(cma0)), cma0), "sigma": (-1.0, 1.0),
              "inertia": (0.5 * J0, 2.0 * J0),
              "apogee_km": (max(physical.perigee_km + 50.0, apogee0 - 300.0), apogee0 + 300.0)}
    design = {"cma": cma0, "sigma": sigma0, "inertia": J0, "apogee_km": apogee0}
    return {p: stable_bands(physical, p, lo, hi, xtol=case.xtol) for p, (lo, hi) in ranges.items()}, design


def _floquet_numbers(spec, points: dict, margins: dict, spans: dict, motion, curve_name: str, needs: dict,
                     design: dict) -> dict:
    """results.json's "floquet": the design point's multipliers and checks, its margins, the
    result about its periodic motion, what Hill stability needs and the paper's model."""
    fast, ref, fast_aero = points["fast"], points["ref"], points["fast_aero"]
    units = {p: parameter(p).unit for p in spans}
    stiff = needs["cma"]
    cma0 = spec.coefficients.cma
    return {
        "phi": q(fast.phi, "-", "tr(Phi_H)/2, fast path"), "phi_cvode": q(ref.phi, "-", "CVODE reference"),
        "phi_difference": q(abs(fast.phi - ref.phi), "-"), "error_estimate": q(fast.error_estimate, "-"),
        "error_estimate_trusted": fast.error_estimate_trusted,
        "hill_class": fast.hill.classification,
        "hill_multipliers": [[m.real, m.imag] for m in fast.hill.multipliers],
        "rotation_number": q(fast.rotation_number, "half-turns per orbit",
                             "lifted: an integer in an instability interval, m < rho < m + 1 in a stable band"),
        "exponent": q(fast.hill.exponent, "1/s"),
        "damped_multipliers": [[m.real, m.imag] for m in fast.damped_multipliers],
        "damped_spectral_radius": q(fast.damped_spectral_radius, "per orbit"),
        "asymptotically_stable": fast.asymptotically_stable,
        "damping_integral": q(fast.damping_integral, "-", "int_0^T d dt"),
        "hill_det_error": q(ref.hill_det_error, "-", "|det Phi_H - 1|, CVODE"),
        "damped_det_error": q(ref.damped_det_error, "-", "|det Phi_D / exp(int d) - 1|, CVODE"),
        "margins": {p: _margin_numbers(m, spans[p], units[p]) for p, m in margins.items()},
        "model": "aerodynamics and gravity gradient" if spec.gravity_gradient else "aerodynamics only",
        "about_periodic_motion": _motion_numbers(motion, curve_name),
        "cma_for_hill_stability": q(stiff.nearest_stable(cma0), "-",
                                    "the least |C_ma| at or beyond the design value with |phi| < 1, the nearest end of "
                                    f"the stable bands in C_ma [{stiff.lo:g}, {stiff.hi:g}] (none: no band there)"),
        "needs": {p: _needs_numbers(b, design[p], units[p]) for p, b in needs.items()},
        "aerodynamics_only": {"phi": q(fast_aero.phi, "-", "the paper's model: no gravity-gradient torque"),
                              "hill_class": fast_aero.hill.classification,
                              "damped_spectral_radius": q(fast_aero.damped_spectral_radius, "per orbit")},
    }


def _margin_numbers(m, span: float, unit: str) -> dict:
    """results.json's record of one margin (a StabilityMargin searched over +- span)."""
    return {"below": q(m.below, unit), "above": q(m.above, unit),
            "distance": q(m.distance, unit),
            "searched_span": q(span, unit, "searched value +- span"),
            "searched_below": q(m.searched_below, unit, "lowest value searched"),
            "searched_above": q(m.searched_above, unit,
                                "highest value searched (the valid range's end, or where a stepped "
                                "search stopped)"),
            "phi_at_below": q(m.phi_at_below, "-"), "phi_at_above": q(m.phi_at_above, "-"),
            "rotation_number": q(m.rotation_number, "half-turns per orbit", "at the design value"),
            "guaranteed": m.guaranteed,
            "max_rotation_step": q(m.max_rotation_step, "half-turns",
                                   "stepped search: largest change of rho between samples (0: guaranteed)"),
            **_margin_about(m, unit)}


def _motion_numbers(motion, curve_name: str):
    """results.json's "about_periodic_motion": the multipliers about the forced periodic motion
    (None where none converged)."""
    if motion is None or not motion.converged:
        return None
    return {"converged": motion.converged, "iterations": motion.iterations,
            "max_abs_alpha": q(math.degrees(motion.max_abs_alpha), "deg", "amplitude of the forced periodic motion"),
            "phi": q(motion.floquet.phi, "-", "tr(Phi_H)/2 of the variational equation about the motion"),
            "hill_class": motion.floquet.hill.classification,
            "rotation_number": q(motion.floquet.rotation_number, "half-turns per orbit"),
            "damped_spectral_radius": q(motion.floquet.damped_spectral_radius, "per orbit"),
            "moment_curve": curve_name,
            "note": "the multipliers that decide the stability of the forced motion; phi above is about alpha = 0"}


def _needs_numbers(bands, design_value: float, unit: str) -> dict:
    """results.json's record of one parameter's stable bands around its design value."""
    return {"nearest_stable": q(bands.nearest_stable(design_value), unit,
                                "the stable value nearest the design value (None: no band in the range)"),
            "design_value": q(design_value, unit),
            "range": [q(bands.lo, unit), q(bands.hi, unit)], "bands": len(bands),
            "truncated": bands.truncated,
            "guaranteed": bands.guaranteed,
            "band_ends": [[x.lower, x.upper] for x in bands.bands]}


def _lyapunov_results(case: _Case) -> tuple:
    """Lyapunov's sufficient condition (at the design point's w) against the exact first stable
    band of C_ma below 0 (scanned and bisected on |phi| = 1), on the paper's model
    (aerodynamics only: with the gravity gradient b < 0 between perigee passes and the
    hypothesis b >= 0 fails everywhere). (results.json's "lyapunov", the reduction, the band's
    lower end)."""
    aero_only = case.aero_only
    lyap = lyapunov_reduction(make_pitch_model(aero_only.with_options(source="exact")))
    band = _first_stable_band(aero_only)
    out = {
        "model": "aerodynamics only (the paper's)",
        "I1": q(lyap.adaptive.I1, "kg/(m s)", "int rho v^2 dt, adaptive Simpson"),
        "I2": q(lyap.adaptive.I2, "kg^2/(m^4 s)", "int rho^2 v^2 dt"),
        "k1": q(lyap.adaptive.k1, "1/s"), "k2": q(lyap.adaptive.k2, "1/s"), "k3": q(lyap.adaptive.k3, "1/s"),
        "k1_trapezoid_rel_error": q(abs(lyap.trapezoid.k1 / lyap.adaptive.k1 - 1), "-"),
        "k1_boole_rel_error": q(abs(lyap.boole.k1 / lyap.adaptive.k1 - 1), "-"),
        "lyapunov_number": q(lyap.lyapunov_number, "-", "T int b dt at the design point; Lyapunov needs <= 4"),
        "min_hill": q(lyap.min_hill, "1/s^2", "min b(t); Lyapunov needs b >= 0"),
        "hypothesis_holds": bool(lyap.hypothesis_holds), "lyapunov_stable": bool(lyap.lyapunov_stable),
        "cma_low": q(lyap.cma_low, "-", "Lyapunov's admissible C_ma interval at the design w: lower end"),
        "cma_high": q(lyap.cma_high, "-", "upper end (exclusive)"),
        "discriminant": q(lyap.discriminant, "1/s^2", "Delta = k2^2 - 4 k3 (k1 C_ma - 4/T)"),
        "w1": q(lyap.w1, "-"), "w2": q(lyap.w2, "-"),
        "first_stable_band_low": q(band, "-", "exact (Floquet) first stable band of C_ma below 0: lower end"),
    }
    return out, lyap, band


def _charts(case: _Case, band: float, lyap) -> dict:
    """Stage 6's charts: the configured axes (quick: at most n values each), C_ma x J, where
    aerodynamic stiffness beats the gravity gradient (C_ma over a wide range against the apogee
    altitude and against sigma), and near C_ma = 0 on the paper's model."""
    config, spec, quiet = case.config, case.spec, case.quiet
    cma0, J0 = spec.coefficients.cma, spec.vehicle.inertia
    n = 41 if case.quick else 201
    configured = [SweepAxis(a.name, list(_axis(a, min(a.num, n) if case.quick else a.num).values))
                  for a in config.axes]
    charts = {"configured": configured,
              "w": _chart(config, configured, quiet, "chart (configured axes)", model=spec)}
    ax_cma = next((a for a in config.axes if a.name == "cma"), None)
    cma_axis = linear_axis("cma", ax_cma.start, ax_cma.stop, n) if ax_cma else linear_axis("cma", -10, 0, n)
    charts["J"] = _chart(config, [cma_axis, log_axis("inertia", 0.25 * J0, 4 * J0, n)], quiet, "chart C_ma x J",
                         model=spec)
    wide = linear_axis("cma", -100.0 * max(1.0, abs(cma0)) / 2, 0.0, n)
    top = spec.profile.max_altitude / 1e3  # [m] -> [km]
    charts["apogee"] = _chart(config, [wide, linear_axis("apogee_km", spec.perigee_km,
                                                         min(top, spec.perigee_km + 1000.0), n)],
                              quiet, "chart C_ma x apogee", model=spec)
    charts["sigma"] = _chart(config, [wide, linear_axis("sigma", -1.0, 1.0, n)], quiet, "chart C_ma x sigma",
                             model=spec)
    zoom = 2 * min(x for x in (band, lyap.cma_low, -0.005) if np.isfinite(x))  # twice the wider of the two
    lyap_axes = [linear_axis("cma", zoom, 0.0, n), linear_axis("damping_sum", -50, 0, n)]
    charts["lyapunov"] = _chart(config, lyap_axes, quiet, "chart near C_ma = 0", model=case.aero_only,
                                configured=False)
    return charts


def _chart_results(case: _Case, band: float, lyap) -> tuple:
    """Stage 6: results.json's "charts" and the chart figures."""
    spec = case.spec
    cma0, J0, sigma0 = spec.coefficients.cma, spec.vehicle.inertia, spec.vehicle.sigma
    charts = _charts(case, band, lyap)
    chart_w, chart_J, chart_ap, chart_sg, chart_l = (charts[k] for k in ("w", "J", "apogee", "sigma", "lyapunov"))
    names = [a.name for a in charts["configured"]]
    figs = {}
    if len(names) == 2:
        point = tuple(spec.get(nm) for nm in names)
        figs["chart_cma_w"] = _figure("plot_chart", chart_w, design_point=point,
                                      title=f"Stability over {names[0]} x {names[1]} (black: |phi| = 1; hatched: "
                                            "Lyapunov)")
    figs["chart_cma_J"] = _figure("plot_chart", chart_J, design_point=(cma0, J0), title="Stability over C_ma x J")
    figs["chart_cma_apogee"] = _figure("plot_chart", chart_ap, design_point=(cma0, spec.apogee_km),
                                       title="C_ma x apogee altitude, with the gravity gradient")
    figs["chart_cma_sigma"] = _figure("plot_chart", chart_sg, design_point=(cma0, sigma0),
                                      title="C_ma x sigma = (I_zz - I_xx)/J, with the gravity gradient")
    figs["chart_lyapunov"] = _figure("plot_chart", chart_l,
                                     title="Near C_ma = 0: Lyapunov's region (hatched) inside the stable band")
    out = {
        "configured_axes": names,
        "cma_apogee": {"stable_fraction": q(chart_ap.fraction("stable"), "-")},
        "cma_sigma": {"stable_fraction": q(chart_sg.fraction("stable"), "-")},
        "cma_w": {"cells": q(chart_w.cells, "cells"), "seconds": q(chart_w.seconds, "s"),
                  "stable_fraction": q(chart_w.fraction("stable"), "-"),
                  "lyapunov_fraction": q(float(chart_w.lyapunov.mean()), "-"),
                  "max_error_estimate": q(float(np.nanmax(chart_w.error_estimate)), "-"),
                  "error_estimate_trusted": chart_w.error_estimate_trusted},
        "cma_J": {"cells": q(chart_J.cells, "cells"), "seconds": q(chart_J.seconds, "s"),
                  "stable_fraction": q(chart_J.fraction("stable"), "-")},
        "near_zero": {"lyapunov_fraction": q(float(chart_l.lyapunov.mean()), "-"),
                      "stable_fraction": q(chart_l.fraction("stable"), "-")},
    }
    return out, figs


def _sensitivity_results(case: _Case, margins: dict, motion, fast) -> tuple:
    """Stage 7: phi over J +- 30 % and the density scale 0.5..2 at the design C_ma, phi at low,
    mean and high solar activity, and the verdict: results.json's "sensitivity" and its figure."""
    config, spec = case.config, case.spec
    cma0, J0 = spec.coefficients.cma, spec.vehicle.inertia
    m = 31 if case.quick else 121
    sens_J = _chart(config, [SweepAxis("cma", [cma0]), linear_axis("inertia", 0.7 * J0, 1.3 * J0, m)],
                    True, "J", model=spec)
    sens_s = _chart(config, [SweepAxis("cma", [cma0]), log_axis("density_scale", 0.5, 2.0, m)],
                    True, "scale", model=spec)
    solar = {}
    for name in ("low", "mean", "high"):
        p = DensityProfile.embedded(name, spec.profile.interpolation)
        solar[name] = analyze_point(make_pitch_model(case.physical.with_options(profile=p)))
    figure = _figure("plot_sensitivity",
                     [(f"inertia: {parameter('inertia').label}", sens_J.axes["inertia"], sens_J.phi[0], J0),
                      (f"density_scale: {parameter('density_scale').label}", sens_s.axes["density_scale"],
                       sens_s.phi[0], 1.0)])
    stable_J = float(np.mean(np.abs(sens_J.phi[0]) < 1))
    stable_s = float(np.mean(np.abs(sens_s.phi[0]) < 1))
    solar_stable = all(abs(r.phi) < 1 for r in solar.values())
    # Relative to the design value (C_ma = 0 has no relative distance: left out).
    relative = [d / abs(scale) for d, scale in ((margins["cma"].distance, cma0), (margins["inertia"].distance, J0))
                if d is not None and scale != 0]
    nearest = min(relative) if relative else None
    out = {
        "stable_fraction_inertia_pm30": q(stable_J, "-"), "stable_fraction_density_scale": q(stable_s, "-"),
        "inertia_range": [q(float(sens_J.axes["inertia"][0]), "kg m^2"), q(float(sens_J.axes["inertia"][-1]), "kg m^2")],
        "density_scale_range": [q(float(sens_s.axes["density_scale"][0]), "-"),
                                q(float(sens_s.axes["density_scale"][-1]), "-")],
        "phi_solar": {k: q(r.phi, "-", f"{k} solar activity") for k, r in solar.items()},
        "class_solar": {k: r.hill.classification for k, r in solar.items()},
        "nearest_boundary_relative": q(nearest, "-"),
        "verdict": _design_verdict(config, margins, motion, fast, stable_J, stable_s, solar_stable, nearest),
    }
    return out, figure


def _design_verdict(config, margins: dict, motion, fast, stable_J: float, stable_s: float, solar_stable: bool,
                    nearest) -> str:
    """The verdict in words. The design point's own stability is that of its forced periodic
    motion where one was found (its class and phi); the margins and scans are about alpha = 0
    and say so."""
    how = "; ".join(f"{name}: {'guaranteed' if margins[p].guaranteed else 'stepped search, not guaranteed'}"
                    for p, name in (("cma", "C_ma"), ("inertia", "J")))
    if motion is not None and motion.converged:
        basis = (f"class and phi about the forced periodic motion (max |alpha| "
                 f"{math.degrees(motion.max_abs_alpha):.3g} deg), margins {_margins_basis(margins)}, "
                 "scans about alpha = 0")
        return basis + ": " + _verdict(motion.floquet, stable_J, stable_s, solar_stable, nearest, how)
    return ("about alpha = 0 (" + ("no periodic motion found" if config.forcing == "kepler" else
                                   f"forcing {config.forcing}: no forced periodic motion computed") + "): "
            + _verdict(fast, stable_J, stable_s, solar_stable, nearest, how))


def _geometry_results(g) -> tuple:
    """The vehicle's coefficients from its geometry (aero.model = "geometry", docs/aero.md):
    results.json's "geometry" entry and the perigee C_m(alpha) figure."""
    o, v = g.options, g.vehicle
    inertia = np.asarray(g.mass.inertia)
    samples, db = along_orbit(g), coupling_database(g)
    cma0, cmq0 = g.coefficients.cma, g.coefficients.cmq
    out = {
        "vehicle_file": g.source, "triangles": q(int(g.triangles), "triangles"),
        "flow_point": "perigee",
        "perigee_speed": q(o.flow.speed, "m/s", "the speed through the air at perigee (|v_rel| with the co-rotating "
                                                "atmosphere, else vis-viva)"),
        "flow_source": g.flow_source, "flow_origin": g.flow_origin,
        "temperature": q(o.flow.temperature, "K", f"at perigee, from {g.flow_origin}"),
        "molar_mass": q(o.flow.molar_mass, "kg/mol", f"at perigee, from {g.flow_origin}"),
        "speed_ratio": q(g.speed_ratio, "-", "s = V / sqrt(2 R T / M) at perigee"),
        "gas_surface_model": o.surface.model,
        "energy_accommodation": q(o.surface.energy_accommodation, "-"),
        "wall_temperature": q(o.surface.wall_temperature, "K"),
        "ray_cast_shadows": bool(o.ray_cast_shadows), "back_face_flux": bool(o.back_face_flux),
        "cma": q(cma0, "1/rad", "dC_m/dalpha at the trim, at perigee"),
        "cmq": q(cmq0, "-", "dC_m/dq_hat, q_hat = omega_y l / (2 V), at the trim"),
        "cmadot": q(g.coefficients.cmadot, "-", "0: free-molecular flow keeps no memory"),
        "damping_sum": q(g.coefficients.damping_sum, "-", "w = C_mq + C_madot"),
        "trim_alpha": q(math.degrees(g.trim.alpha), "deg", "the trim nearest alpha = 0, the linear model's"),
        "trim_stable": bool(g.trim.stable),
        "trims": [{"alpha": q(t["alpha_deg"], "deg"), "cma": q(t["cma"], "1/rad"), "cmq": q(t["cmq"], "-"),
                   "stable": t["stable"]} for t in db.trims],
        "reference_area": q(v.reference_area, "m^2"), "reference_length": q(v.reference_length, "m"),
        "mass": q(g.mass.mass, "kg"),
        "center_of_mass": [q(float(x), "m") for x in np.asarray(g.mass.center_of_mass)],
        "inertia": q(v.inertia, "kg m^2", "J = I_yy of the mass model"),
        "inertia_xx": q(v.inertia_xx, "kg m^2"), "inertia_zz": q(v.inertia_zz, "kg m^2"),
        "sigma": q(v.sigma, "-", "(I_zz - I_xx) / J"),
        "products_of_inertia": [q(float(inertia[i, j]), "kg m^2", n) for i, j, n in
                                ((0, 1, "I_xy"), (0, 2, "I_xz"), (1, 2, "I_yz"))],
        "along_orbit": [{"altitude": q(r["altitude_km"], "km"), "time": q(r["time_s"], "s", "from apogee"),
                         "speed": q(r["speed_m_s"], "m/s"), "temperature": q(r["temperature_k"], "K"),
                         "molar_mass": q(r["molar_mass_kg_mol"], "kg/mol"), "speed_ratio": q(r["speed_ratio"], "-"),
                         "trim_alpha": q(r["alpha_deg"], "deg"), "cma": q(r["cma"], "1/rad"),
                         "cmq": q(r["cmq"], "-"), "cd": q(r["drag"], "-", "C_D at the trim")} for r in samples],
        "cma_variation": q(max(abs(r["cma"] / cma0 - 1) for r in samples) if cma0 else None, "-",
                           "largest relative change of C_ma from its perigee value along the orbit"),
        "cmq_variation": q(max(abs(r["cmq"] / cmq0 - 1) for r in samples) if cmq0 else None, "-",
                           "largest relative change of C_mq from its perigee value along the orbit"),
        "cd_variation": q(max(abs(r["drag"] / samples[0]["drag"] - 1) for r in samples) if samples[0]["drag"] else None,
                          "-", "largest relative change of C_D at the trim from its perigee value along the orbit"),
    }
    figure = _figure("plot_aero_curve", db,
                     title=f"{Path(g.source).name} at perigee: s = {g.speed_ratio:.3f}, {o.surface.model}; "
                           f"C_ma = {cma0:.5g} /rad at alpha = {math.degrees(g.trim.alpha):.3g} deg "
                           "(dots: trims, filled = stable)")
    return out, figure


def _margins(physical, config, spans: dict, xtol: float) -> dict:
    """The design point's stability margins (docs/model.md, "Margins about the periodic motion"):
    about its forced periodic motion, followed in each parameter, where one exists (the kepler
    forcing and a motion found at the design value), else about alpha = 0; each margin's
    ``about`` says which."""
    return {p: stability_margin_about_motion(physical, p, span, config.aero_moment_curve, xtol=xtol)
            for p, span in spans.items()}


def _margin_about(m, unit: str) -> dict:
    """results.json's record of whose multipliers a margin uses, and where the followed motion
    was lost."""
    return {"about": m.about, "about_note": m.about_note,
            "motion_max_abs_alpha": q(math.degrees(m.motion_amplitude), "deg",
                                      "the periodic motion's amplitude at the design value (0: about alpha = 0)"),
            "motion_ends_below": q(m.motion_ends_below, unit,
                                   "the followed motion is lost here below the design value (a fold; none: not lost)"),
            "motion_ends_above": q(m.motion_ends_above, unit, "the same above the design value")}


def _margins_basis(margins: dict) -> str:
    """How the verdict names the margins' linearisation."""
    about = {m.about for m in margins.values()}
    if about == {"periodic_motion"}:
        return "about the periodic motion"
    if about == {"alpha_zero"}:
        return "about alpha = 0"
    return "about the periodic motion (" + ", ".join(p for p, m in margins.items() if m.about == "alpha_zero") + \
        ": about alpha = 0)"


def _continuation_results(physical, config, cma0: float, span: float, stiff, quick: bool) -> tuple:
    """The forced periodic motion continued in C_ma from the design value to the stiffer side,
    to the stable value Hill stability needs when that lies beyond the margin span (docs/model.md,
    "Continuation of the periodic motion"): results.json's "continuation" entry (with a note when
    the small motion folds before the needed value: the motion near alpha = 0 does not reach
    it) and the figure of its amplitude and phi about it (None without the kepler forcing or a
    motion at the design value)."""
    needed = stiff.nearest_stable(cma0)
    stop = cma0 - span if needed is None else min(cma0 - span, needed)
    out = {"parameter": "cma", "start": q(cma0, "-"), "stop": q(stop, "-"), "needed": q(needed, "-"),
           "found": False, "note": None}
    if config.forcing != "kepler":
        out["note"] = f"forcing {config.forcing}: the forced periodic motion is not continued"
        return out, None
    try:
        branch = continue_periodic_motion(physical, "cma", cma0, stop, config.aero_moment_curve,
                                          max_points=150 if quick else 400)
    except SolverError as err:  # no motion at the design value
        out["note"] = str(err)
        return out, None
    folds = [b for b in branch.bifurcations if b["kind"] == "fold"]
    out.update({"found": True, "points": q(int(branch.values.size), "points"), "stopped": branch.stopped,
                "reached_stop": bool(branch.continuation.reached_stop),
                "bifurcations": [{"kind": b["kind"], "parameter": q(b["parameter"], "-"),
                                  "alpha0": q(b["alpha0_deg"], "deg")} for b in branch.bifurcations],
                "max_abs_alpha_largest": q(float(branch.max_abs_alpha_deg.max()), "deg")})
    if needed is not None and needed < cma0 and (folds or not branch.continuation.reached_stop):
        at = ", ".join(f"{b['parameter']:.6g}" for b in folds)
        where = f"folds at C_ma = {at}" if folds else f"is lost ({branch.stopped})"
        out["note"] = (f"Continued from the design value towards C_ma = {needed:.6g}, the small forced periodic "
                       f"motion {where} before reaching it: no periodic motion near alpha = 0 connects the design "
                       "point to the value Hill stability needs, which is about alpha = 0.")
    return out, _figure("plot_continuation", branch)


def _continuation_html(R: dict, figs: dict) -> str:
    """The continuation's paragraph and figure (empty without one)."""
    c = R.get("continuation")
    if not c or not c["found"]:
        return ""
    kinds = "; ".join(f"{b['kind'].replace('_', ' ')} at C_ma = {_fmt(b['parameter'], unit=False, digits=8)}"
                      for b in c["bifurcations"]) or "no multiplier crosses +1 or -1"
    return (f"<h3>The forced periodic motion continued in C_ma</h3><p>From the design value to C_ma = "
            f"{_fmt(c['stop'], unit=False)} ({html.escape(c['stopped'])}): {html.escape(kinds)}.</p>"
            + _img(figs["continuation"], "Amplitude of the forced periodic motion and phi about it along C_ma"))


def _needs_note(R: dict) -> str:
    """The note before the value Hill stability needs, when the small motion folds before it."""
    note = (R.get("continuation") or {}).get("note")
    return f"<p><b>Note:</b> {html.escape(note)}</p>" if note else ""


def _nonlinear_results(spec, config, runs, orbits, options) -> tuple:
    """The nonlinear pitch motion (docs/model.md, "Beyond small angles") from the configured
    initial state beside the linear history of the kepler forcing, judged by its finite-time
    Lyapunov exponent and predictability horizon ("Chaotic motion"): results.json's "nonlinear"
    entry and its figure. A run that ends within its horizon has its own figures reported; one
    beyond it has them replaced by the distribution over an ensemble of nearby runs."""
    verdict = nonlinear_verdict(spec.with_options(source="exact"), config.alpha0_deg, config.alpha_rate0_deg_s,
                                orbits, config.points_per_orbit, options, moment_curve=config.aero_moment_curve)
    run = verdict.run
    linear = runs["exact_kepler"] if config.forcing == "kepler" else run_pitch(
        make_pitch_model(spec.with_options(source="exact", forcing="kepler")), config.alpha0_deg,
        config.alpha_rate0_deg_s, orbits, config.points_per_orbit, options, config.full_cone_deg,
        label="exact, kepler forcing")
    v = verdict.numbers()
    out = {
        "label": run.label, "motion": "chaotic" if v["beyond_horizon"] else run.history.motion,
        "summary": verdict.describe(), "chaotic": v["chaotic"], "beyond_horizon": v["beyond_horizon"],
        "moment_model": run.history.moment_model,
        "moment_curve": run.inputs["moment_curve"],
        "ftle": q(v["ftle_per_orbit"], "1/orbit", "finite-time Lyapunov exponent over the run"),
        "ftle_per_s": q(v["ftle_per_s"], "1/s"),
        "regular_scale": q(v["regular_scale_per_orbit"], "1/orbit", "ln(N) / N: a regular motion's FTLE decays so"),
        "uncertainty": q(v["uncertainty_rad"], "rad", "initial uncertainty delta_0"),
        "threshold": q(v["threshold_rad"], "rad", "separation at which the prediction is lost"),
        "horizon": q(v["horizon_orbits"], "orbits", "ln(threshold / delta_0) / FTLE (none: FTLE <= 0)"),
        "horizon_s": q(v["horizon_s"], "s"),
        "separation": q(v["separation_orbits"], "orbits",
                        f"runs at rtol {v['rtol']:g} and {v['fine_rtol']:g} first differ by more than the threshold "
                        "(none: never within the run)"),
        "max_separation": q(v["max_separation_deg"], "deg", "largest difference of those two runs"),
        "orbits": q(orbits, "orbits"), "cvode_steps": q(int(run.history.stats.steps), "steps"),
        "linear_label": linear.label,
        "linear_max_abs_alpha": q(float(np.max(np.abs(linear.alpha_deg))), "deg",
                                  "the linear model from the same state"),
    }
    if not v["beyond_horizon"]:
        f = v["single_run"]
        out.update({"full_turns": q(f["full_turns"], "turns", "net full turns relative to the flow (signed)"),
                    "max_abs_alpha": q(f["max_abs_alpha_deg"], "deg"),
                    "final_alpha": q(f["final_alpha_deg"], "deg", "unwrapped"),
                    "final_centre": q(f["final_centre_deg"], "deg", "centre of alpha's range over the last orbit")})
    e = v["ensemble"]
    if e is not None:
        five = ("min", "lower_quartile", "median", "upper_quartile", "max")
        out["ensemble"] = {
            "runs": q(e["runs"], "runs"), "tumbling": q(e["tumbling"], "runs", "members that tumble"),
            "rtols": e["rtols"], "perturbations": q(e["perturbations"], "runs", "initial angles per rtol"),
            "perturbation_step": q(e["perturbation_step_rad"], "rad", "alpha0 + i * step"),
            "full_turns": {k: q(e["full_turns"][k], "turns") for k in five},
            "max_abs_alpha": {k: q(e["max_abs_alpha_deg"][k], "deg") for k in five},
            "final_alpha": {k: q(e["final_alpha_deg"][k], "deg") for k in five},
            "cvode_steps": q(e["cvode_steps"], "steps"),
        }
    return out, Figure("plot_nonlinear_history", (run,), (), {"linear": linear})


#: The report's three-axis run starts at the configured alpha0 and alpha'0 with this roll and yaw
#: [deg] (and no roll or yaw rate): enough to show whether roll and yaw stay bounded.
ATTITUDE_ROLL0_DEG = 1.0
ATTITUDE_YAW0_DEG = 1.0
#: Quick mode's three-axis run of a geometry (the panel moment at every step) [orbits].
ATTITUDE_QUICK_PANEL_ORBITS = 0.25


def _roll_yaw_chart_axes(vehicle, n: int) -> list:
    """The report's roll-yaw chart axes: I_xx over 0.5..1.5 of the design's and I_zz over
    0.85..1.15 of its, each cut to the rigid bodies (I_xx + I_zz >= I_yy, |I_xx - I_zz| <= I_yy)
    of every I_xx on its axis, n values each [kg m^2]."""
    J, ixx, izz = vehicle.inertia, vehicle.inertia_xx, vehicle.inertia_zz
    xx = np.linspace(0.5 * ixx, 1.5 * ixx, n)
    inside = 1 + 1e-6  # strictly inside the triangle inequalities
    lo = max(0.85 * izz, (J - xx[0]) * inside, (xx[-1] - J) * inside)
    hi = min(1.15 * izz, (J + xx[0]) / inside)
    return [SweepAxis("inertia_xx", list(xx)), SweepAxis("inertia_zz", list(np.linspace(lo, hi, n)))]


def _three_axes_results(case: _Case, floquet: dict, orbits: float, options) -> tuple:
    """Stage 5b: the verdict for all three axes with their margins (pitch's from the Floquet
    stage, roll-yaw's searched here: floquet.roll_yaw_margins), the roll-yaw chart over the
    inertia ratios (k_R, k_Y) with the design point, and the nonlinear three-axis run
    (attitude_run: the panel moment at every step with a geometry) beside the linear pitch
    and roll-yaw results: results.json's "three_axes" and two figures."""
    config, spec = case.config, case.spec
    v = spec.vehicle
    J, ixx, izz = v.inertia, v.inertia_xx, v.inertia_zz
    verdict = roll_yaw_point(spec, config.aero_moment_curve)
    margins = roll_yaw_margins(spec, config.aero_moment_curve,
                               ROLL_YAW_QUICK_PARAMETERS if case.quick else ROLL_YAW_MARGIN_PARAMETERS, quick=case.quick)
    n = 4 if case.quick else 15
    grid = roll_yaw_chart(_roll_yaw_chart_axes(v, n), spec, _roll_yaw_curve(spec, config.aero_moment_curve),
                          reference="periodic_motion" if spec.forcing == "kepler" else "alpha_zero")
    k_roll, k_yaw = (J - izz) / ixx, (J - ixx) / izz
    shares = {name: q(share, "%", "share of the chart's cells") for name, share in grid._shares()}
    # With a geometry the panel moment is evaluated at every step (ray-cast shadows each time: about
    # 16 s of CPU an orbit for the 3U example against 5 ms with the derivatives): quick mode runs a quarter orbit.
    orbits = min(orbits, ATTITUDE_QUICK_PANEL_ORBITS) if case.quick and spec.geometry is not None else orbits
    run = attitude_run(spec.with_options(source="exact"), orbits, roll0_deg=ATTITUDE_ROLL0_DEG,
                       pitch0_deg=config.alpha0_deg, yaw0_deg=ATTITUDE_YAW0_DEG,
                       pitch_rate0_deg_s=config.alpha_rate0_deg_s, points_per_orbit=config.points_per_orbit,
                       options=options, moment_curve=config.aero_moment_curve)
    f = run.numbers()
    roll_yaw = {"reference": verdict["reference"], "classification": verdict["classification"]}
    if verdict["classification"] is None:
        roll_yaw["error"] = verdict["error"]
    else:
        roll_yaw.update({
            "spectral_radius": q(verdict["spectral_radius_per_orbit"], "per orbit", "max |lambda| of the 4 x 4 monodromy"),
            "error_estimate": q(verdict["error_estimate"], "-", "the monodromy's against a 100x looser run"),
            "invariant_tolerance": q(verdict["invariant_tolerance"], "-", "tau: the invariants' tolerance"),
            "repeated_multiplier": verdict["repeated_multiplier"],
            "multipliers": verdict["multipliers"],
            "reference_max_abs_alpha": q(verdict["reference_max_abs_alpha_deg"], "deg",
                                         "the reference pitch motion's amplitude")})
    out = {
        "pitch": {"hill_class": floquet["hill_class"], "asymptotically_stable": floquet["asymptotically_stable"],
                  "phi": floquet["phi"], "damped_spectral_radius": floquet["damped_spectral_radius"],
                  "margins": {p: {k: floquet["margins"][p][k] for k in ("below", "above", "distance", "about")}
                              for p in floquet["margins"]}},
        "roll_yaw": roll_yaw,
        "roll_yaw_margins": margins,
        "roll_yaw_margin_meaning": (
            "the nearest value on each side whose roll-yaw class is unstable (for an unstable design: not unstable); "
            "a neutral design (a repeated +1, I_yy = I_zz) is a knife edge: 0 (to the bracket) on the side where the "
            "body turns unstable at once"),
        "inertia_ratios": {"k_roll": q(k_roll, "-", "k_R = (I_yy - I_zz) / I_xx"),
                           "k_yaw": q(k_yaw, "-", "k_Y = (I_yy - I_xx) / I_zz")},
        "roll_yaw_chart": {"inertia_xx": [q(float(x), "kg m^2") for x in (grid["axes"]["inertia_xx"][[0, -1]])],
                           "inertia_zz": [q(float(x), "kg m^2") for x in (grid["axes"]["inertia_zz"][[0, -1]])],
                           "cells": q(int(grid["classes"].size), "cells"), "reference": grid["reference"],
                           "shares": shares},
        "attitude": {
            "label": run.label, "moment_model": f["moment_model"], "orbits": q(orbits, "orbits"),
            "roll0": q(ATTITUDE_ROLL0_DEG, "deg"), "pitch0": q(config.alpha0_deg, "deg"),
            "yaw0": q(ATTITUDE_YAW0_DEG, "deg"),
            "max_abs_roll": q(f["max_abs_roll_deg"], "deg"), "max_abs_pitch": q(f["max_abs_pitch_deg"], "deg"),
            "max_abs_yaw": q(f["max_abs_yaw_deg"], "deg"), "final_roll": q(f["final_roll_deg"], "deg"),
            "final_pitch": q(f["final_pitch_deg"], "deg"), "final_yaw": q(f["final_yaw_deg"], "deg"),
            "max_abs_sideslip": q(float(np.max(np.abs(run.sideslip_deg))), "deg"),
            "cvode_steps": q(f["cvode_steps"], "steps")},
    }
    figures = {"roll_yaw_chart": Figure("plot_roll_yaw_chart", (grid,), (),
                                        {"inertia": J, "design": (k_roll, k_yaw)}),
               "attitude_history": Figure("plot_attitude_history", (run,), (), {})}
    return out, figures


def _roll_yaw_curve(spec, moment_curve: str):
    """The engine's C_m(alpha) of the roll-yaw periodic reference (None: C_ma alpha)."""
    curve, _ = curve_for(spec, moment_curve)
    return None if curve is None else _to_moment_curve(curve)


def _three_axes_html(R: dict, figs: dict) -> str:
    """The section on all three axes: the verdicts with their margins, the (k_R, k_Y) chart and
    the nonlinear three-axis run beside the linear results."""
    e, t = html.escape, R["three_axes"]
    ry, p, a = t["roll_yaw"], t["pitch"], t["attitude"]
    rows = [("pitch (Hill)", e(p["hill_class"]) + (", asymptotically stable" if p["asymptotically_stable"] else ""),
             "; ".join(f"{e(k)}: {_fmt(m['distance'])} (below {_fmt(m['below'])}, above {_fmt(m['above'])})"
                       for k, m in p["margins"].items() if k in ("cma", "inertia")))]
    about = "about the periodic motion" if ry["reference"] == "periodic motion" else "about " + ry["reference"]
    margins = "; ".join(
        f"{e(k)}: {_fmt(m['distance']) if m['distance']['value'] is not None else 'none within +- ' + _fmt(m['span'])}"
        f" (below {_fmt(m['below'])}, above {_fmt(m['above'])}; {e(m['design_class'])} about "
        f"{e(m['reference'].replace('_', ' '))}{': ' + e(m['about_note']) if m['about_note'] else ''})"
        for k, m in t["roll_yaw_margins"].items())
    if ry["classification"] is None:
        rows.append(("roll-yaw", "not computed: " + e(ry["error"]), margins))
    else:
        repeated = {1: ", multiplier +1 repeated", -1: ", multiplier -1 repeated"}.get(ry["repeated_multiplier"], "")
        rows.append((f"roll-yaw ({e(about)})", f"<b>{e(ry['classification'])}</b>{repeated}, max |lambda| = "
                     f"{_fmt(ry['spectral_radius'], near_one=True)}", margins))
    att = [("moment", e(a["label"])), ("orbits, CVODE steps", f"{_fmt(a['orbits'])}, {_fmt(a['cvode_steps'])}"),
           ("initial roll, pitch, yaw", f"{_fmt(a['roll0'])}, {_fmt(a['pitch0'])}, {_fmt(a['yaw0'])}"),
           ("max |roll|, |pitch|, |yaw|", f"{_fmt(a['max_abs_roll'])}, {_fmt(a['max_abs_pitch'])}, {_fmt(a['max_abs_yaw'])}"),
           ("max |sideslip|", _fmt(a["max_abs_sideslip"])),
           (f"max |alpha|, nonlinear pitch alone (over {_fmt(R['nonlinear']['orbits'])})",
            _fmt(R["nonlinear"]["max_abs_alpha"]) if "max_abs_alpha" in R["nonlinear"] else "chaotic: see the ensemble"),
           (f"max |alpha|, linear pitch (over {_fmt(R['nonlinear']['orbits'])})",
            _fmt(R["nonlinear"]["linear_max_abs_alpha"]))]
    k = t["inertia_ratios"]
    shares = ", ".join(f"{e(n)} {_fmt(s)}" for n, s in t["roll_yaw_chart"]["shares"].items())
    return f"""<section id="three_axes"><h2>Three axes: pitch, roll and yaw</h2>
<p>Pitch alone decouples from roll and yaw only to first order. The roll-yaw state (phi, psi, phi', psi') has its own
4 x 4 monodromy (docs/model.md, "Roll and yaw"): its verdict beside pitch's, each with its margins. A roll-yaw margin is
{e(t['roll_yaw_margin_meaning'])}.</p>
{_table(rows, ['axes', 'verdict', 'margins (distance to the nearest change)'])}
<h3>Roll-yaw class over the inertia ratios</h3>
<p>The design point: k_R = {_fmt(k['k_roll'])}, k_Y = {_fmt(k['k_yaw'])} ({_fmt(t['roll_yaw_chart']['cells'])} over I_xx and
I_zz, about {e(t['roll_yaw_chart']['reference'].replace('_', ' '))}; {shares}).</p>
{_img(figs['roll_yaw_chart'], 'Roll-yaw class over the inertia ratios with the design point')}
<h3>The nonlinear three-axis run beside the linear ones</h3>
{_table(att, ['quantity', 'value'])}
{_img(figs['attitude_history'], 'Three-axis attitude history')}</section>"""


def _mission_results(config, spec, quick: bool, quiet: bool) -> tuple:
    """The mission (docs/mission.md) of the configuration: results.json's "mission" entry and
    the timeline figure. Quick reports fly at most 0.05 years."""
    if quick:
        config = config.override(f"mission.max_years={min(config.mission_max_years, 0.05)!r}")
    m = mission(config, quiet=quiet, model=spec)
    first = m.first_stably_stable_day
    out = {
        "lifetime": q(m.lifetime_days, "d"), "orbits": q(m.orbits, "orbits"), "end_reason": m.end_reason,
        "reentered": bool(m.reentered), "quick_limit": quick,
        "stable_fraction": q(m.stable_fraction, "-", "share of the mission's time in Hill-stable orbits"),
        "class_changes": q(len(m.class_changes), "changes"),
        "class_change_days": [q(float(d), "d") for d in m.class_change_days[:50]],
        "first_stably_stable": q(first, "d", "from this epoch every orbit is stable (null: the last orbit is not)"),
        "final_log10_amplification": q(m.summary["final_log10_amplification"], "-"),
        "max_log10_amplification": q(m.summary["max_log10_amplification"], "-"),
        "end_perigee": q(m.end_perigee_km, "km"), "end_apogee": q(m.end_apogee_km, "km"),
        "drag_coefficient": q(m.drag_coefficient, "-"), "mass": q(m.mass_kg, "kg"),
        "ballistic_coefficient": q(m.ballistic_coefficient, "m^2/kg", "C_D S_ref / m"),
        "inclination": q(config.inclination_deg, "deg"), "argument_of_perigee": q(config.argument_of_perigee_deg, "deg"),
        "seconds": q(m.seconds, "s"),
    }
    return out, Figure("plot_mission", (m,))


def _mission_html(R: dict, figs: dict) -> str:
    """The section "Over the mission": the timeline figure and its table."""
    e, m = html.escape, R["mission"]
    ended = {"reentry": "perigee fell below the re-entry altitude", "averaging":
             "a changed by more than 1 % in one orbit (re-entry imminent)", "max_years":
             "the maximum mission length passed: the vehicle has not re-entered", "f107_table":
             "the F10.7 table ended"}.get(m["end_reason"], m["end_reason"])
    first = m["first_stably_stable"]
    days = ", ".join(_fmt(d, unit=False) for d in m["class_change_days"][:10]) + (" ..." if len(m["class_change_days"]) > 10 else "")
    first_text = _fmt(first, unit=False) if first["value"] is not None else "none: the last orbit is not stable"
    rows = [("lifetime", _fmt(m["lifetime"], unit=False), "d"),
            ("orbits flown", _fmt(m["orbits"], unit=False), "orbits"),
            ("end", e(ended) + (" (quick report: at most 0.05 years)" if m["quick_limit"] else ""), "-"),
            ("stable fraction (of the time)", _fmt(m["stable_fraction"], unit=False), "-"),
            ("class changes", _fmt(m["class_changes"], unit=False), "changes"),
            ("first class changes at", days or "none", "d"),
            ("first epoch from which it stays stable", first_text, "d"),
            ("log10 of the amplification from deployment at the end",
             _fmt(m["final_log10_amplification"], unit=False), "-"),
            ("log10 of the largest amplification", _fmt(m["max_log10_amplification"], unit=False), "-"),
            ("perigee at the end", _fmt(m["end_perigee"], unit=False), "km"),
            ("apogee at the end", _fmt(m["end_apogee"], unit=False), "km"),
            ("drag coefficient C_D", _fmt(m["drag_coefficient"], unit=False), "-"),
            ("mass m", _fmt(m["mass"], unit=False), "kg"),
            ("ballistic coefficient B = C_D S / m", _fmt(m["ballistic_coefficient"], unit=False), "m^2/kg"),
            ("inclination i (the paper states none)", _fmt(m["inclination"], unit=False), "deg"),
            ("argument of perigee omega_p (the paper states none)", _fmt(m["argument_of_perigee"], unit=False), "deg")]
    return f"""<section id="mission"><h2>Over the mission</h2>
<p>The orbit decays by drag (Gauss's equations averaged over each orbit, J2's secular rates; an atmosphere at rest,
a spherical Earth) from deployment until it re-enters, and the Floquet verdict is evaluated at every orbit, each from
its own elements (docs/mission.md).</p>
{_table(rows, ['quantity', 'value', 'unit'])}
{_img(figs['mission_timeline'], 'Perigee and apogee against days coloured by the Hill class; phi; the amplification from deployment')}</section>"""


def _geometry_html(R: dict, figs: dict) -> str:
    """The section on the vehicle's geometry-derived coefficients (aero.model = "geometry")."""
    e, g, f = html.escape, R["geometry"], R["floquet"]
    com = ", ".join(f"{c['value']:.6g}" for c in g["center_of_mass"])
    rows = [("C_ma (dC_m/dalpha at the trim)", _fmt(g["cma"])), ("C_mq", _fmt(g["cmq"])),
            ("C_madot", _fmt(g["cmadot"]) + " (free-molecular)"), ("w = C_mq + C_madot", _fmt(g["damping_sum"])),
            ("trim angle", f"{_fmt(g['trim_alpha'])}, {'stable' if g['trim_stable'] else 'unstable'}"),
            ("J = I_yy", _fmt(g["inertia"])), ("I_xx", _fmt(g["inertia_xx"])), ("I_zz", _fmt(g["inertia_zz"])),
            ("sigma = (I_zz - I_xx) / J", _fmt(g["sigma"])), ("mass", _fmt(g["mass"])),
            ("centre of mass", f"({com}) m"),
            ("products of inertia I_xy, I_xz, I_yz", ", ".join(_fmt(x) for x in g["products_of_inertia"])),
            ("S, l", f"{_fmt(g['reference_area'])}, {_fmt(g['reference_length'])}"),
            ("flow at perigee", f"V = {_fmt(g['perigee_speed'])}, T = {_fmt(g['temperature'])}, "
                                f"M = {_fmt(g['molar_mass'])}, s = {_fmt(g['speed_ratio'])} "
                                f"(V from the orbit, T and M from {e(g['flow_origin'])})"),
            ("surface", f"{e(g['gas_surface_model'])}, alpha_E = {_fmt(g['energy_accommodation'])}, "
                        f"T_w = {_fmt(g['wall_temperature'])}"),
            ("mesh", f"{_fmt(g['triangles'])}; shadows {'ray cast' if g['ray_cast_shadows'] else 'off'}")]
    trims = [(_fmt(t["alpha"]), _fmt(t["cma"]), _fmt(t["cmq"]), "stable" if t["stable"] else "unstable")
             for t in g["trims"]]
    orbit = [(_fmt(r["altitude"]), _fmt(r["speed"]), _fmt(r["temperature"]), _fmt(r["molar_mass"]),
              _fmt(r["speed_ratio"]), _fmt(r["trim_alpha"]), _fmt(r["cma"]), _fmt(r["cmq"]), _fmt(r["cd"]))
             for r in g["along_orbit"]]
    varying = ("the speed V, and the temperature T and molar mass M of the density profile there"
               if g["flow_source"] == "profile" else "only the speed V (the speed ratio): T and M are the vehicle file's")
    return f"""<section id="geometry"><h2>The vehicle from its geometry</h2>
<p>aero.model = "geometry": C_ma, C_mq (C_madot = 0), S, l and the inertias come from the vehicle file
{e(g['vehicle_file'])} (free-molecular panel method, docs/aero.md) at the perigee flow, and every result of
this report (Floquet, margins, charts, pitch histories) uses them.</p>
{_table(rows, ['quantity', 'value'])}
<h3>Trims at perigee</h3>{_table(trims, ['alpha', 'C_ma', 'C_mq', 'stability'])}
<h3>Along the orbit</h3>
<p>The coefficients at points from perigee to apogee, where the flow changes with {e(varying)} (T and M from
{e(g['flow_origin'])}). Largest change from perigee: C_ma {_fmt(g['cma_variation'])}, C_mq
{_fmt(g['cmq_variation'])}, C_D {_fmt(g['cd_variation'])} (relative); the model uses the perigee values, where the
aerodynamic moments are largest.</p>
{_table(orbit, ['altitude', 'V', 'T', 'M', 's', 'trim', 'C_ma', 'C_mq', 'C_D'])}
<h3>Linear verdict</h3>
<p>Hill class <b>{e(f['hill_class'])}</b>, phi = {_fmt(f['phi'])}, max |lambda_D| = {_fmt(f['damped_spectral_radius'])}
({'asymptotically stable' if f['asymptotically_stable'] else 'not asymptotically stable'}). Verdict:
{e(R['sensitivity']['verdict'])}. Beyond small angles: the vehicle {e(R['nonlinear']['summary'])}
(see "Beyond small angles").</p>
{_img(figs['aero_curve'], 'C_m, C_D and C_L of the vehicle at perigee')}</section>"""


def _nonlinear_html(R: dict, figs: dict) -> str:
    """The section on the nonlinear pitch motion beside the linear history: its FTLE and
    predictability horizon, then the single run's figures (a run within its horizon) and, for a chaotic run, the
    ensemble's distribution."""
    e, n = html.escape, R["nonlinear"]
    rows = [("motion", e(n["summary"])),
            ("finite-time Lyapunov exponent", f"{_fmt(n['ftle'])} = {_fmt(n['ftle_per_s'])} "
                                              f"(ln(N)/N = {_fmt(n['regular_scale'])})"),
            (f"predictability horizon, ln({_fmt(n['threshold'])} / {_fmt(n['uncertainty'])}) / FTLE",
             f"{_fmt(n['horizon'])} = {_fmt(n['horizon_s'])}"),
            (e(n["separation"]["note"]), _fmt(n["separation"]) if n["separation"]["value"] is not None
             else f"never (largest difference {_fmt(n['max_separation'])})")]
    if not n["beyond_horizon"]:
        rows += [("full turns", _fmt(n["full_turns"])), ("max |alpha|, nonlinear", _fmt(n["max_abs_alpha"])),
                 ("final alpha (unwrapped)", _fmt(n["final_alpha"])),
                 ("last orbit centred at", _fmt(n["final_centre"]))]
    rows += [(f"max |alpha|, linear ({e(n['linear_label'])})", _fmt(n["linear_max_abs_alpha"])),
             ("C_m (aero.moment_curve)", {"geometry": "from the geometry's perigee curve",
                                          "linear": "C_ma alpha at every angle (linear)",
                                          "plate": "C_ma sin alpha max(cos alpha, 0) (plate)"}[n["moment_curve"]]),
             ("orbits, CVODE steps", f"{_fmt(n['orbits'])}, {_fmt(n['cvode_steps'])}")]
    if not n["chaotic"]:
        verdict = ("<p>The motion is <b>regular</b> (FTLE ~ 0: no faster than a regular motion's ln(N)/N, and runs at "
                   "two tolerances stay together): the single run's figures are reproducible.</p>")
    elif not n["beyond_horizon"]:
        verdict = ("<p>The motion is <b>chaotic</b> (FTLE clearly positive), but the run ends within its "
                   "predictability horizon: its figures are reproducible; a longer run's would not be.</p>")
    else:
        verdict = ("<p>The motion is <b>chaotic</b> and the run is longer than its predictability horizon: one "
                   "run's turn count, maximum angle and final angle are not results. The figure shows one run of "
                   "many.</p>")
    m = n.get("ensemble")
    if m is not None:
        verdict += (f"<p>The distribution over {_fmt(m['runs'], unit=False)} nearby runs (alpha0 + i &times; "
                    f"{_fmt(m['perturbation_step'])}, i &lt; {_fmt(m['perturbations'], unit=False)}, at rtol "
                    f"{e(', '.join(f'{x:g}' for x in m['rtols']))}); {_fmt(m['tumbling'], unit=False)} of them "
                    "tumble.</p>")
        labels = {"full_turns": "net full turns", "max_abs_alpha": "max |alpha|", "final_alpha": "final alpha"}
        verdict += _table([(labels[k], *(_fmt(m[k][c]) for c in
                                         ("min", "lower_quartile", "median", "upper_quartile", "max")))
                           for k in labels], ["ensemble", "min", "lower quartile", "median", "upper quartile", "max"])
    return f"""<section id="nonlinear"><h2>Beyond small angles: the nonlinear pitch motion</h2>
<p>J psi'' = q S l C_m(alpha) + damping + the exact gravity-gradient moment (docs/model.md), from the same initial
state as the linear histories: what the vehicle does when the linear equation's alpha leaves its reach.</p>
{_table(rows, ['quantity', 'value'])}
{verdict}
{_img(figs['nonlinear_pitch'], 'Nonlinear pitch history beside the linear one')}</section>"""


def render(results: Results, out, inputs_folder=None) -> Report:
    """The report's files in folder `out` from `results` alone.

    The figures as PNG, inputs.toml, results.json and report.html (self-contained). A profile
    file of the configuration is copied beside inputs.toml, which names that copy by its file
    name (a configuration file's relative paths are read from its own folder), so that
    inputs.toml reproduces the run from any working folder, wherever the report folder is moved.

    Parameters
    ----------
    results : Results
        What compute returned.
    out : str or os.PathLike
        The folder written.
    inputs_folder : str or os.PathLike, optional
        Where the files end up (default `out`): the command in inputs.toml's first lines names it.

    Returns
    -------
    Report
        The results (value + unit), figure files and the report.

    Examples
    --------
    >>> import dipte
    >>> from dipte import report
    >>> results = report.compute(dipte.Config(), quick=True)
    >>> files = report.render(results, "out")
    """
    # matplotlib only when the report is drawn (compute needs none of it).
    from .plots import (plot_aero_curve, plot_attitude_history, plot_chart, plot_continuation, plot_density_fit,
                        plot_density_profiles, plot_mission, plot_moments, plot_nonlinear_history, plot_phase_plane,
                        plot_pitch_history, plot_roll_yaw_chart, plot_sensitivity)
    draw = {f.__name__: f for f in (plot_aero_curve, plot_attitude_history, plot_chart, plot_continuation,
                                    plot_density_fit, plot_density_profiles, plot_mission, plot_moments,
                                    plot_nonlinear_history, plot_phase_plane, plot_pitch_history, plot_roll_yaw_chart,
                                    plot_sensitivity)}

    out = Path(out)
    paths = {}
    for name, f in results.figures.items():
        paths[name] = out / f"{name}.png"
        draw[f.function](*f.before, paths[name], *f.after, **f.options)
    (out / "inputs.toml").write_text(_inputs_toml(results, out, Path(inputs_folder or out).resolve()))
    (out / "results.json").write_text(json.dumps(finite_or_none(results.numbers), indent=2, default=float, allow_nan=False))
    (out / "report.html").write_text(_html(results.numbers, paths))
    return Report(results.numbers, paths)


def _inputs_toml(results: Results, out: Path, folder: Path) -> str:
    """inputs.toml: the configuration, with a profile file replaced by its copy in `out` (named
    relative to inputs.toml's folder, where dipte looks for it), and the command that
    reproduces the run (made in `folder`)."""
    config, notes = results.config, []
    if results.profile_file:
        copy = f"profile-{Path(results.profile_file).name}"
        shutil.copyfile(results.profile_file, out / copy)
        config = config.override(f"atmosphere.profile={json.dumps(copy)}")
        notes.append(f"# atmosphere.profile: a copy of {results.profile_file}, made by this run, beside this file "
                     "(a relative path here is read from this file's folder).")
    if results.vehicle_file:
        copy = f"vehicle-{Path(results.vehicle_file).name}"
        shutil.copyfile(results.vehicle_file, out / copy)
        config = config.override(f"aero.vehicle={json.dumps(str(folder / copy))}")
        notes.append(f"# aero.vehicle: a copy of {results.vehicle_file}, made by this run.")
    command = f"dipte analyze{' --quick' if results.quick else ''} {folder / 'inputs.toml'}"
    quick = " (made with --quick: reduced resolution)" if results.quick else ""
    return "\n".join([f"# The exact inputs of this run{quick}.", f"# `{command}` reproduces it.", *notes, ""]) \
        + config.to_toml()


def _air_text(R: dict) -> str:
    """The atmosphere's motion, the orbit's orientation and what is left out, in one sentence."""
    o = R["orbit"]
    moving = ("The atmosphere co-rotates with the Earth (the flow is v - omega_E z x r in the dynamic "
              "pressure, the flow direction and the damping)" if R["atmosphere"]["co_rotating"]
              else "The atmosphere is at rest (co-rotation off)")
    return (f"{moving}; inclination {o['inclination']['value']:g} deg and argument of perigee "
            f"{o['argument_of_perigee']['value']:g} deg (the paper states neither). Altitude is "
            f"{R['atmosphere']['altitude']}.")


def _relative(difference, scale):
    """difference / scale, or None when the scale is zero (nothing to be relative to)."""
    return float(difference / scale) if scale != 0 else None


def _verdict(point, stable_J: float, stable_s: float, solar_stable: bool, nearest, how: str = "") -> str:
    """One line on the design point: unstable, undamped, robust or fragile, with the numbers
    behind it (fractions of the J +-30 % and density x0.5-2 scans, the nearest boundary and
    `how` its margins were found)."""
    where = (f"the nearest stability boundary is {100 * nearest:.3g} % away (relative to C_ma or J; {how})"
             if nearest is not None else "no stability boundary within the searched C_ma and J spans")
    scans = (f"stable for {100 * stable_J:.0f} % of J in +-30 % and {100 * stable_s:.0f} % of density "
             f"scales 0.5-2; {'all' if solar_stable else 'not all'} solar-activity profiles stable")
    if point.hill.classification == "boundary":
        return f"on the stability boundary (phi = {point.phi:.6g}): {scans}"
    if point.hill.classification != "stable":
        return f"unstable at the design point ({point.hill.classification}, phi = {point.phi:.6g}): {where}; {scans}"
    if not point.asymptotically_stable:
        return (f"bounded but not damped (max |lambda_D| = {point.damped_spectral_radius:.7g} per orbit): "
                f"{where}; {scans}")
    if stable_J == 1 and stable_s == 1 and solar_stable:
        return "robust: stable over J +-30 %, density x0.5-2 and low to high solar activity"
    return f"fragile: {where}; {scans}"


def _paper_vs_dipte(spec, orbit, profile, exact, hom, fast, runs, rows, lyap, band, fast_aero) -> list:
    e = orbit.eccentricity
    T = orbit.period
    t = np.linspace(0, T, 4001)
    st = orbit.states(t)
    nu, n1, n2 = st.true_anomaly, st.true_anomaly_rate, st.true_anomaly_accel
    D = 1 + e * e + 2 * e * np.cos(nu)
    gp = (1 + 2 * e * e + 3 * e * np.cos(nu)) / D
    printed = gp * n2 + e * (e * e - 1) * np.sin(nu) / (1 + e + 2 * e * np.cos(nu)) ** 2 * n1**2
    correct = forcing_acceleration("paper", e, nu, n1, n2)
    kepler = forcing_acceleration("kepler", e, nu, n1, n2)
    p_speed = np.sqrt(earth_mu / st.radius * (1 + e * e) / (1 + e * np.cos(nu)))
    rate = gp * n1
    by = {(r.method, r.family, r.harmonics): r for r in rows}
    H = max(r.harmonics for r in rows)
    sn_paper, default = by[("paper choice", "sn", H)], by[("best m", "sncn", H)]
    # k2 from the paper's (non-periodic) sn fit of density.
    samples = sample_orbit(orbit, profile)
    sn_fit = fit_basis(samples.time, samples.density, T, harmonics=H, **PAPER_CHOICE)
    sn_periodic = fit_basis(samples.time, samples.density, T, harmonics=H,
                            **{**PAPER_CHOICE, "scaling": "periodic"})
    # Its k2 = (A s / 2) [rho v]_0^T by the engine's Lyapunov reduction of a model on that fit
    # (in the paper's still air, as its fit was made).
    paper_source = FitSource(orbit, profile, density=BasisOptions(harmonics=H, **PAPER_CHOICE),
                             co_rotating=False)
    k2_paper = lyapunov_reduction(PitchModel(
        paper_source, spec.vehicle, spec.coefficients, forcing="none", gravity_gradient=False,
        density_scale=spec.density_scale)).adaptive.k2
    paper_s = sample_orbit(orbit, profile, 502, "paper")
    kepler_s = sample_orbit(orbit, profile, 502, "uniform")
    fit_paper = analyze_point(make_pitch_model(spec.with_options(source="fit", forcing="none",
                                                                 fit_sampling="paper")))
    nu_direct = fit_basis(kepler_s.time, kepler_s.equation_of_centre + np.pi + 2 * np.pi * kepler_s.time / T,
                          T, harmonics=10, target="linear")
    mid = held_out_times(T, 502)
    nu_mid = orbit.states(mid).true_anomaly
    nu_direct_err = float(np.max(np.abs(nu_direct.series.values(mid) - nu_mid)))
    eoc_fit = FitSource(orbit, profile).equation_of_centre.held_out.max_abs
    w = hom.coefficients.damping_sum
    rho_H = fast.hill.spectral_radius
    steady = {k: runs[k].numbers()["steady_max_abs_alpha_deg"] for k in ("exact_paper", "exact_kepler")}
    # (item, the paper, dipte, the number it changes, the numbers it is compared with)
    rows_out = [
        ("theta' equation", "spurious arctan around the rate", "theta' = g_p nu'",
         q(float(np.max(np.abs(np.arctan(-rate) + rate) / np.abs(rate))), "-",
           "max relative change the arctan makes to theta' (negligible: nu' is small)"), {}),
        ("theta'' (Eq. ddots)", "denominator (1 + e + 2e cos nu)^2", "(1 + e^2 + 2e cos nu)^2",
         q(float(np.max(np.abs(printed - correct)) / np.max(np.abs(correct))), "-",
           "max |printed - exact derivative| / max |theta''|"), {}),
        ("speed (Eq. sp)", "(1 + e^2)/(1 + e cos nu)", "vis-viva",
         q(float(np.max(np.abs(p_speed - st.speed) / st.speed)), "-", "max relative speed error of the printed formula"),
         {}),
        ("Eq. trans", "exponent sign", "alpha = beta exp(+1/2 int d)",
         q(float(math.exp(-0.5 * fast.damping_integral) * rho_H), "per orbit", "max |lambda_D| with the printed sign"),
         {"correct sign": q(fast.damped_spectral_radius, "per orbit")}),
        ("Eq. K, 'K = T/4'", "quarter period K(m) mixed with seconds", "periodic argument scaling",
         q(float(sn_fit.periodicity_defect / np.max(samples.density)), "-",
           "periodicity defect |f(T) - f(0)| / max rho of the paper-scaled sn fit"),
         {"periodic scaling (sn, same fit)": q(float(sn_periodic.periodicity_defect / np.max(samples.density)), "-",
                                                "the same sn fit with periodic argument scaling")}),
        ("sn-only basis", "odd about apogee; rho(t) is even", "sncn default",
         q(sn_paper.held_out_max_rel, "-", f"held-out max relative density error, sn (paper's choice), H = {H}"),
         {"sncn, best m": q(default.held_out_max_rel, "-")}),
        ("theta(nu) (Eq. theta)", "nu + gamma - pi/2, not the velocity direction", "kepler forcing",
         q(float(np.max(np.abs(correct)) / np.max(np.abs(kepler))), "-", "forcing amplitude paper / kepler"),
         {"steady max |alpha|, paper forcing": q(steady["exact_paper"], "deg"),
          "steady max |alpha|, kepler forcing": q(steady["exact_kepler"], "deg")}),
        ("k_2", "zero for any periodic model", "computed and reported",
         q(float(k2_paper), "1/s", "k_2 from the paper's sn density fit"),
         {"exact model": q(lyap.adaptive.k2, "1/s")}),
        ("Lyapunov Lemma", "missing b >= 0", "hypothesis checked",
         q(float(lyap.min_hill), "1/s^2",
           f"min b(t) at the design point (hypothesis {'holds' if lyap.hypothesis_holds else 'fails'})"), {}),
        ("Lyapunov interval vs exact", "sufficient condition only", "Floquet charts",
         q(float(lyap.cma_low), "-", f"lower end of Lyapunov's C_ma interval at w = {w:g}"),
         {"Lyapunov upper end": q(lyap.cma_high, "-"), "exact first stable band, lower end": q(band, "-"),
          "exact first stable band, scanned down from": q(-1e-6, "-", "the band's upper end is at or above it")}),
        ("density data on uniform anomaly", "not Kepler's mapping", "exact source default",
         q(float(np.max(np.abs(paper_s.density - kepler_s.density) / kepler_s.density)), "-",
           "max relative density difference at the same times"),
         {"phi, paper's sampling": q(fit_paper.phi, "-"), "phi, dipte": q(fast.phi, "-")}),
        ("nu(t) by a periodic series", "nu grows 2 pi per orbit", "fit nu - M",
         q(nu_direct_err, "rad", "held-out max error fitting nu itself (sncn, H = 10)"),
         {"fitting nu - M": q(eoc_fit, "rad")}),
        ("3-D surfaces in C_mq, C_madot", "only the sum enters", "charts over w",
         q(None, "-", "none: the model takes C_mq and C_madot only through w = C_mq + C_madot (docs/model.md), so "
           "a surface over both is a chart over w drawn twice"), {}),
        ("the whole model", "no gravity-gradient torque, the largest torque away from perigee",
         "gravity gradient on by default",
         q(fast.phi, "-", f"phi with the gravity gradient ({fast.hill.classification})"),
         {"phi, aerodynamics only": q(fast_aero.phi, "-"),
          "class, aerodynamics only": q(fast_aero.hill.classification, "-"),
          "max |lambda_D|, with": q(fast.damped_spectral_radius, "per orbit"),
          "max |lambda_D|, aerodynamics only": q(fast_aero.damped_spectral_radius, "per orbit")}),
    ]
    return [{"item": a, "paper": b, "dipte": c, "number": d, "compared_with": e} for a, b, c, d, e in rows_out]


#: Significant digits shown on the page (results.json keeps every digit): the inputs are known
#: to a few digits, and the engine's numbers are checked to about 1e-8 relative.
DIGITS = 4


def _number(v: float, digits: int = DIGITS) -> str:
    """`v` to `digits` significant digits: plain between 1e-3 and 1e6 (no trailing exponent
    for a period or an altitude), else in e-notation."""
    if v == 0 or not math.isfinite(v):
        return f"{v:g}"
    if 1e-3 <= abs(v) < 1e6:
        decimals = max(0, digits - 1 - math.floor(math.log10(abs(v))))
        return _strip_zeros(f"{v:.{decimals}f}")
    mantissa, exponent = f"{v:.{digits - 1}e}".split("e")
    return f"{_strip_zeros(mantissa)}e{int(exponent)}"


def _strip_zeros(text: str) -> str:
    """'700.0' -> '700', '0.1940' -> '0.194': trailing zeros of a rounded number say nothing."""
    return text.rstrip("0").rstrip(".") if "." in text else text


#: Numbers whose meaning is their distance from 1 (|phi| = 1 is the Hill boundary, |lambda_D| = 1
#: the asymptotic one): shown with the digits that tell them apart from 1.
NEAR_ONE = ("phi", "phi_cvode", "damped_spectral_radius")


def _fmt(node, unit: bool = True, digits: int = DIGITS, near_one: bool = False) -> str:
    """A results.json number as page text, with its unit unless `unit` is False (a table
    whose column or unit column says it). Counts in full, 'none' for no
    value (no boundary found, nothing to compare). near_one: a multiplier or phi, shown
    apart from +-1 (0.9999947 is not 1)."""
    v, u = node["value"], node["unit"]
    if v is None:
        return "none"
    if isinstance(v, (bool, str)):
        return html.escape(str(v))
    if near_one and isinstance(v, float):
        digits = max(digits, _digits_to_resolve(node, {"value": abs(abs(v) - 1.0)}))
    text = f"{v:,}" if isinstance(v, int) else _number(v, digits)
    return text + ("" if not unit or u in ("-", "") else f" {html.escape(u)}")


def _unit(node) -> str:
    """The unit of a results.json number for a header or a unit column ('-': dimensionless)."""
    return html.escape(node.get("unit") or "-") if isinstance(node, dict) else ""


def _margin_about_cell(v: dict) -> str:
    """A margin's linearisation for its table row, with where the followed motion was lost."""
    if v["about"] != "periodic_motion":
        return "alpha = 0" + (f" ({html.escape(v['about_note'])})" if v["about_note"] else "")
    lost = [f"lost at {_fmt(v[k], unit=False)}" for k in ("motion_ends_below", "motion_ends_above")
            if v[k]["value"] is not None]
    return f"periodic motion (max |alpha| {_fmt(v['motion_max_abs_alpha'])})" + (f"; {', '.join(lost)}" if lost else "")


def _motion_item(m) -> str:
    """The headline's line on the forced periodic motion (None: not found or not computed)."""
    if m is None:
        return "<li>No forced periodic motion was found (or the forcing is not kepler): the figures are about alpha = 0.</li>"
    return (f"<li>About the forced periodic motion (max |alpha| {_fmt(m['max_abs_alpha'])}, C_m "
            f"{html.escape(m['moment_curve'])}): Hill class <b>{html.escape(m['hill_class'])}</b>, phi = "
            f"{_fmt(m['phi'], near_one=True)}, rho = {_fmt(m['rotation_number'])}, max |lambda_D| = "
            f"{_fmt(m['damped_spectral_radius'], near_one=True)} (the figures above are about alpha = 0).</li>")


def _digits_to_resolve(value, distance) -> int:
    """Significant digits that show `value` apart from a point `distance` away (a stability
    boundary beside its design point): two digits of the distance, at least DIGITS."""
    v, d = value["value"], distance["value"]
    if not isinstance(v, float) or not isinstance(d, (int, float)) or d == 0 or v == 0:
        return DIGITS
    return max(DIGITS, math.floor(math.log10(abs(v))) - math.floor(math.log10(abs(d))) + 2)


def _complex(pairs) -> str:
    """[[re, im], ...] as 're +- im i' text."""
    return ", ".join(f"{_number(re)} {'+' if im >= 0 else '-'} {_number(abs(im))}i" for re, im in pairs)


def _quantity_rows(numbers: dict) -> list:
    """(quantity, value, unit) rows for the numbers of one results.json section."""
    return [(html.escape(k.replace("_", " ")), _fmt(v, unit=False, near_one=k in NEAR_ONE), _unit(v))
            for k, v in numbers.items() if isinstance(v, dict) and "unit" in v]


def _contents(sections) -> str:
    """The table of contents: a link to every section's anchor, from the sections themselves
    (each '<section id=...><h2>title</h2>')."""
    items = []
    for text in sections:
        m = re.match(r'<section id="([^"]+)"><h2>(.*?)</h2>', text)
        if m:
            items.append(f'<li><a href="#{m.group(1)}">{m.group(2)}</a></li>')
    return f'<nav id="contents"><h2>Contents</h2><ol>{"".join(items)}</ol></nav>'


def _img(path: Path, alt: str) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode()
    return f'<figure><img alt="{html.escape(alt)}" src="data:image/png;base64,{data}"><figcaption>{html.escape(alt)}</figcaption></figure>'


def _table(rows, head) -> str:
    out = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>")
    return "".join(out) + "</table>"


def _html(R: dict, figs: dict) -> str:
    e = html.escape
    o, f, p = R["orbit"], R["floquet"], R["pitch"]
    mg = f["margins"]
    sections = []
    sections.append(f"""<section id="read"><h2>How to read this</h2>
<p>The pitch angle of attack alpha obeys alpha'' = d(t) alpha' + k(t) alpha + theta''(t), with aerodynamic damping d
and stiffness k strong at perigee and nearly absent at apogee. Its stability is a Floquet question:
<b>Hill class</b> stable means |phi| &lt; 1 for phi = tr(Phi_H)/2 of Hill's equation beta'' + b beta = 0 (bounded
motion); the <b>damped multipliers</b> lambda_D decide asymptotic stability (max |lambda_D| &lt; 1 per orbit).
Units: SI, angles in degrees where marked, "per orbit" for multipliers, "-" for a dimensionless number;
every table gives them in its headers or a unit column, and shows 4 significant digits (more where a boundary
must be told apart from the design point). The inputs that matter most are the pitch
stiffness C_ma, the moment of inertia J and the density; the damping sum w = C_mq + C_madot barely moves the
boundaries. Every number here is in results.json with its unit; inputs.toml reproduces the run.</p></section>""")
    verdict = R["sensitivity"]["verdict"]
    sections.append(f"""<section id="headline"><h2>Headline</h2><ul>
<li>Design point: C_ma = {_fmt(R['design_point']['cma'])}, w = {_fmt(R['design_point']['damping_sum'])},
J = {_fmt(R['design_point']['inertia'])}; Hill class <b>{e(f['hill_class'])}</b>, phi = {_fmt(f['phi'], near_one=True)}
(CVODE {_fmt(f['phi_cvode'], near_one=True)}), max |lambda_D| = {_fmt(f['damped_spectral_radius'], near_one=True)}.</li>
<li>Stability margin: C_ma boundary {_fmt(mg['cma']['below'])} / {_fmt(mg['cma']['above'])} (distance {_fmt(mg['cma']['distance'])});
J boundary {_fmt(mg['inertia']['below'])} / {_fmt(mg['inertia']['above'])} (distance {_fmt(mg['inertia']['distance'])});
w: {_fmt(mg['damping_sum']['distance']) if mg['damping_sum']['distance']['value'] is not None
     else 'no boundary within w +- ' + _fmt(mg['damping_sum']['searched_span'])}.</li>
<li>Pointing (|alpha| &lt;= {_fmt(p['exact_kepler']['pointing_limit'])}, a {_fmt(p['full_cone'])} full cone): {'met' if p['exact_kepler']['pointing_met'] else 'NOT met'},
steady max |alpha| {_fmt(p['exact_kepler']['steady_max_abs_alpha'])} (margin {_fmt(p['exact_kepler']['pointing_margin'])}).</li>
{_motion_item(f['about_periodic_motion'])}
<li>Model: {e(f['model'])}. Without the gravity-gradient torque (the paper's model) the design point would be
{e(f['aerodynamics_only']['hill_class'])}, phi = {_fmt(f['aerodynamics_only']['phi'], near_one=True)}, max |lambda_D| =
{_fmt(f['aerodynamics_only']['damped_spectral_radius'], near_one=True)}. {_needs_note(R)}Least |C_ma| giving Hill
stability at this orbit: {_fmt(f['cma_for_hill_stability'])}.</li>
<li>Verdict ({e(f['model'])}): {e(verdict)}</li></ul></section>""")
    if "geometry" in R:
        sections.append(_geometry_html(R, figs))
    orbit_rows = _quantity_rows(o)
    prov = "<br>".join(e(x) for x in R["atmosphere"]["provenance"] if x)
    sections.append(f"""<section id="orbit"><h2>Orbit and atmosphere</h2>{_table(orbit_rows, ['quantity', 'value', 'unit'])}
<p>Density profile: {e(R['atmosphere']['source'])} ({e(R['atmosphere']['interpolation'])} in log rho).<br>{prov}</p>
<p>{e(_air_text(R))}</p>
{_img(figs['density_profiles'], 'Density profiles and the orbit altitudes')}</section>""")
    fit_rows = [(e(r["method"]), e(r["family"]), r["harmonics"] or "-", e(r["scaling"]), e(r["target"]),
                 _fmt(r["m"], unit=False), _fmt(r["sum_squares"], unit=False, digits=3),
                 _fmt(r["held_out_max_rel"], unit=False, digits=3)) for r in R["fit_table"]]
    first = R["fit_table"][0]
    sections.append(f"""<section id="fit"><h2>Fit quality</h2>
{_table(fit_rows, ['method', 'family', 'harmonics H [-]', 'scaling', 'target', f'm [{_unit(first["m"])}]',
                   f'S_r [{_unit(first["sum_squares"])}]',
                   f'held-out max rel. error [{_unit(first["held_out_max_rel"])}]'])}
{_img(figs['density_fit'], 'Density samples, spline and elliptic fits with held-out errors')}</section>""")
    mom = R["moments"]
    sections.append(f"""<section id="moments"><h2>Aerodynamic moments</h2>
<p>max |M_alpha| = {_fmt(mom['max_abs_alpha_moment'])}, max |M_q| = {_fmt(mom['max_abs_pitch_rate_moment'])};
fit vs exact: {_fmt(mom['fit_vs_exact_max_rel_alpha_moment'])} (max relative).</p>
{_img(figs['moments'], 'Moment derivatives over one orbit, exact and fit sources')}</section>""")
    runs = [v for v in p.values() if isinstance(v, dict) and "label" in v]
    pitch_rows = [(e(v["label"]), _fmt(v["final_alpha"], unit=False), _fmt(v["steady_max_abs_alpha"], unit=False),
                   _fmt(v["pointing_margin"], unit=False), "met" if v["pointing_met"] else "not met",
                   _fmt(v["cvode_steps"], unit=False)) for v in runs]
    beyond = [p[k]["label"] for k in p["beyond_small_angles"]]
    warning = (f"<p><b>Beyond small angles:</b> {e(', '.join(beyond))} exceed {_fmt(p['small_angle_limit'])}. The "
               "pitch equation is linear in alpha, so these amplitudes are not the vehicle's motion; they show that "
               "the pointing requirement fails and why (the response to the orbital forcing).</p>") if beyond else ""
    sections.append(f"""<section id="pitch"><h2>Pitch histories</h2>
{_table(pitch_rows, ['run', f"final alpha [{_unit(runs[0]['final_alpha'])}]",
                     f"steady max |alpha| [{_unit(runs[0]['steady_max_abs_alpha'])}]",
                     f"pointing margin [{_unit(runs[0]['pointing_margin'])}]", 'pointing',
                     f"CVODE [{_unit(runs[0]['cvode_steps'])}]"])}
<p>exact vs fit, largest difference: {_fmt(p['exact_vs_fit_max_abs_difference'])}.</p>
{warning}
{_img(figs['pitch_sources'], 'Pitch history: exact against fit coefficient source')}
{_img(figs['pitch_forcing'], 'Pitch history: kepler against paper forcing and the homogeneous case')}
{_img(figs['phase_plane'], 'Phase plane')}</section>""")
    sections.append(_nonlinear_html(R, figs))
    fl_rows = _quantity_rows(f)
    mg_rows = [(e(k), _unit(v["below"]),
                _fmt(v["below"], unit=False, digits=_digits_to_resolve(v["below"], v["distance"])),
                _fmt(v["above"], unit=False, digits=_digits_to_resolve(v["above"], v["distance"])),
                _fmt(v["distance"], unit=False), _fmt(v["phi_at_below"], unit=False),
                _fmt(v["phi_at_above"], unit=False),
                "yes" if v["guaranteed"] else f"no (rho steps <= {_fmt(v['max_rotation_step'], unit=False)})",
                _margin_about_cell(v))
               for k, v in mg.items()]
    nd_rows = [(e(k), _unit(v["design_value"]), _fmt(v["design_value"], unit=False),
                _fmt(v["nearest_stable"], unit=False), f"{_fmt(v['range'][0], unit=False)} to {_fmt(v['range'][1], unit=False)}",
                str(v["bands"]), "yes" if v["guaranteed"] else "no (stepped)") for k, v in f["needs"].items()]
    ly_rows = [(e(k), _fmt(v, unit=False) if isinstance(v, dict) else e(str(v)), _unit(v),
                e(v.get("note", "")) if isinstance(v, dict) else "") for k, v in R["lyapunov"].items()]
    sections.append(f"""<section id="floquet"><h2>Floquet result at the design point</h2>
<p>Hill class {e(f['hill_class'])}; Hill multipliers {_complex(f['hill_multipliers'])}; damped multipliers
{_complex(f['damped_multipliers'])} (per orbit); asymptotically stable: {f['asymptotically_stable']}.</p>
{_table(fl_rows, ['quantity', 'value', 'unit'])}
<h3>Stability margins (bisection on the rotation number's band)</h3>
<p>The ends of the band or instability interval holding the design value. Guaranteed: rho is monotone in the
parameter over the range (b affine in it, db/dp of one sign at every node), so no stable band was skipped;
otherwise the search stepped so that rho changed by at most the stated amount between samples.</p>
{_table(mg_rows, ['parameter', 'unit', 'boundary below', 'boundary above', 'distance',
                   '|phi| at the boundary below [-]', '|phi| at the boundary above [-]', 'guaranteed', 'about'])}
{_continuation_html(R, figs)}
<h3>What Hill stability needs</h3>
{_needs_note(R)}
<p>The stable value nearest the design value of each parameter (the others at their design values), from every
stable band in the range searched (stable_bands; C_ma on the stiffer side only, to 100 max(1, |C_ma|) from the
design value, 10 in a quick report).</p>
{_table(nd_rows, ['parameter', 'unit', 'design value', 'nearest stable value', 'range searched', 'stable bands in it',
                   'guaranteed'])}
<h3>Lyapunov's sufficient condition (the paper's criterion)</h3>
{_table(ly_rows, ['quantity', 'value', 'unit', 'what it is'])}</section>""")
    ch = R["charts"]
    sections.append(_three_axes_html(R, figs))
    sections.append(f"""<section id="charts"><h2>Stability charts</h2>
<p>C_ma x w: {_fmt(ch['cma_w']['cells'])} in {_fmt(ch['cma_w']['seconds'])}; stable fraction {_fmt(ch['cma_w']['stable_fraction'])};
Lyapunov region {_fmt(ch['cma_w']['lyapunov_fraction'])} of the chart (at w = {_fmt(R['design_point']['damping_sum'])}
it is C_ma in [{_fmt(R['lyapunov']['cma_low'])}, {_fmt(R['lyapunov']['cma_high'])}), inside the exact first stable band
[{_fmt(R['lyapunov']['first_stable_band_low'])}, 0): see the zoom);
max error estimate {_fmt(ch['cma_w']['max_error_estimate'])}.</p>
{_img(figs['chart_cma_w'], 'Stability chart over the configured axes with the Lyapunov region and the design point') if 'chart_cma_w' in figs else ''}
{_img(figs['chart_cma_apogee'], 'C_ma against the apogee altitude with the gravity gradient: where aerodynamic stiffness beats it')}
{_img(figs['chart_cma_sigma'], 'C_ma against sigma = (I_zz - I_xx)/J with the gravity gradient')}
{_img(figs['chart_cma_J'], 'Stability chart over C_ma and J')}
{_img(figs['chart_lyapunov'], 'Zoom near C_ma = 0: Lyapunov region inside the first stable band')}</section>""")
    se = R["sensitivity"]
    solar = ", ".join(f"{k}: phi {_fmt(v)} ({e(se['class_solar'][k])})" for k, v in se["phi_solar"].items())
    sections.append(f"""<section id="sensitivity"><h2>Sensitivity</h2>
<p>Stable for {_fmt(se['stable_fraction_inertia_pm30'])} of J within +-30 %, {_fmt(se['stable_fraction_density_scale'])}
of density scale factors 0.5-2. Solar activity: {solar}.</p><p><b>Verdict:</b> {e(se['verdict'])}</p>
{_img(figs['sensitivity'], 'phi against J and against a density scale factor')}</section>""")
    sections.append(_mission_html(R, figs))
    pv = [(e(r["item"]), e(r["paper"]), e(r["dipte"]), _fmt(r["number"], unit=False), _unit(r["number"]),
           e(r["number"].get("note", "")),
           "<br>".join(f"{e(k)}: {_fmt(v)}" for k, v in r["compared_with"].items()))
          for r in R["paper_vs_dipte"]]
    sections.append(f"""<section id="paper"><h2>Paper vs dipte</h2>
{_table(pv, ['item', 'paper', 'dipte', 'number', 'unit', 'what the number is', 'compared with'])}</section>""")
    style = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}
th{background:#eee}figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}figcaption{font-size:0.85em;color:#555}
section{margin-bottom:2em}nav#contents ol{columns:2}"""
    # The probe records what rendered (image sizes, resource loads) for the browser test.
    # The probe records what rendered (image sizes, whether each decoded, resource loads) and
    # every link with whether it resolves (an in-page anchor naming an element), for the
    # browser test.
    probe = """<script>window.addEventListener('load',function(){var s=[];document.querySelectorAll('img').forEach(
function(i){s.push((i.complete?'ok':'no')+':'+i.naturalWidth+'x'+i.naturalHeight+':'+i.width+'x'+i.height)});
document.body.setAttribute('data-images',s.join(' '));var l=[];document.querySelectorAll('a[href]').forEach(
function(a){var h=a.getAttribute('href');var ok=h.charAt(0)==='#'&&document.getElementById(h.slice(1))!==null;
l.push((ok?'ok':'broken')+':'+h)});document.body.setAttribute('data-links',l.join(' '));
document.body.setAttribute('data-resources',String(performance.getEntriesByType(
'resource').filter(function(r){return !r.name.startsWith('data:')}).length));});</script>"""
    return (f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>dipte stability report</title>"
            f"<style>{style}</style></head><body><h1>dipte stability report: DiPTE pitch stability</h1>"
            f"<p>dipte {e(str(R['meta']['dipte_version']))}{' (quick, reduced resolution)' if R['meta']['quick'] else ''}"
            f"; fast-path kernel {e(R['meta']['fast_path_isa'])}</p>"
            + _contents(sections) + "".join(sections) + probe + "</body></html>")
