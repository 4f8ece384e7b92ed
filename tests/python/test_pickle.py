"""Pickling: every public class of dipte, dipte._core and dipte._core.aero (each class a public
function returns or a user constructs) comes back from pickle (protocols 2 and the highest)
with every public attribute equal, bit for bit (NaN equal to NaN), nested objects and arrays
included. A class that refuses pickling is listed in UNPICKLABLE with the reason; a new public
class in neither table fails test_every_public_class_is_listed."""
from __future__ import annotations

import dataclasses
import enum
import functools
import inspect
import math
import pickle
from pathlib import Path

import numpy as np
import pytest

import dipte
import dipte.distributed
import dipte.report
from dipte import _core
from dipte._core import aero as _aero

ROOT = Path(__file__).resolve().parents[2]
VEHICLE = ROOT / "data" / "vehicle_3u_rear_panels.toml"
PROTOCOLS = sorted({2, pickle.HIGHEST_PROTOCOL})


# --- the classes ---------------------------------------------------------------------------

SUBMODULES = ("aero", "attitude", "chart", "cli", "distributed", "fit", "floquet", "nonlinear", "pitch", "plots",
              "report", "summary", "timeline", "uq")


def public_classes() -> dict:
    """Every class a user meets: defined in dipte (not private, no exception), by qualified name."""
    import importlib
    out = {}
    for module in [dipte, _core, _aero] + [importlib.import_module(f"dipte.{m}") for m in SUBMODULES]:
        for name, obj in vars(module).items():
            where = getattr(obj, "__module__", "") if inspect.isclass(obj) else ""
            if (not where.startswith("dipte") or name.startswith("_") or issubclass(obj, BaseException)
                    or any(part.startswith("_") for part in where.replace("dipte._core", "dipte").split("."))):
                continue  # not dipte's, private, an exception, or from a private module (dipte._files)
            out[f"{obj.__module__}.{obj.__qualname__}"] = obj
    return out


# Classes that refuse pickling (TypeError or an error naming why), and the reason.
UNPICKLABLE = {
    "dipte._core.PeriodicSystem": "an abstract base (a Python subclass pickles as that subclass defines)",
    "dipte._core.AffineSystem": "an abstract base of ModelSystem; the engine hands out no bare one",
    "dipte._core.CoefficientSource": "an abstract base of ExactSource and FitSource",
    "dipte._core.FitSource": "keeps its fits and samples, not the profile they came from: pickle the ModelSpec "
                             "(source = 'fit') and rebuild",
    "dipte._core.TabulatedSystem": "keeps only its splines' transformed state, not the samples given",
    "dipte._core.PeriodicSpline": "keeps only its transformed state (log values, second derivatives), not the "
                                  "samples given",
    "dipte._core.SeriesSystem": "exposes neither series it was built from",
    "dipte.distributed.ChunkStore": "holds an open Zarr store",
    "dipte.distributed.ZarrChart": "holds an open Zarr store",
    "dipte.cli.Parser": "a command-line parser, no result or input",
    "dipte.plots.SignedLogNorm": "a matplotlib colour norm, no result or input",
    "dipte.report.Report": "a rendering job holding open figures",
}


# Public classes of which no instance exists on its own.
NO_INSTANCES = {
    "dipte._core.Jacobi": "no public function returns one and it has no constructor (ellipj gives arrays); "
                          "it pickles through its fields like the other structs",
    "dipte.pitch.HistoryViews": "a mixin of PitchRun and NonlinearRun (pickled with them)",
}


# --- examples with non-default values -----------------------------------------------------

@functools.lru_cache(maxsize=None)
def spec():
    return _core.ModelSpec(apogee_km=650.0, perigee_km=230.0, inclination_deg=97.5, argument_of_perigee_deg=33.0,
                           vehicle=_core.Vehicle(0.011, 0.12, 0.043, 0.0081, 0.0461),
                           coefficients=_core.AeroCoefficients(cmq=-4.5, cmadot=-5.25, cma=-1.7, clbeta=-0.1,
                                                               cnbeta=0.3, clp=-0.2, clr=0.05, cnp=-0.01, cnr=-0.4),
                           forcing="kepler", density_scale=1.25, co_rotating=False)


@functools.lru_cache(maxsize=None)
def model():
    return _core.make_pitch_model(spec())


@functools.lru_cache(maxsize=None)
def vehicle_file():
    return _aero.load_vehicle(str(VEHICLE))


@functools.lru_cache(maxsize=None)
def coupling():
    return _aero.couple_geometry(vehicle_file(), _core.spec_orbit(_core.ModelSpec()),
                                 _aero.CouplingOptions(orbit_samples=6))


@functools.lru_cache(maxsize=None)
def panel_aero():
    return _aero.PanelAero(vehicle_file().mesh, _aero.AeroOptions(0.01, 0.1, np.array([0.02, 0.0, 0.001])))


@functools.lru_cache(maxsize=None)
def moment_curve():
    return _core.plate_moment_curve(-1.7)


@functools.lru_cache(maxsize=None)
def config():
    return _core.Config().override("orbit.apogee_km = 640").override("vehicle.inertia_kg_m2 = 0.043")


@functools.lru_cache(maxsize=None)
def fit():
    t = np.linspace(0, 10, 200, endpoint=False)
    return _core.fit_basis(t, np.exp(np.sin(2 * np.pi * t / 10) + 0.3), 10.0, harmonics=6)


@functools.lru_cache(maxsize=None)
def pitch_history():
    return _core.simulate_pitch(model(), 0.02, 0.001, np.linspace(0, 2 * model().period, 401))


@functools.lru_cache(maxsize=None)
def assessment():
    return _core.assess_nonlinear(model(), 0.02, 0.0, 2.0, always_ensemble=True,
                                  ensemble=_core.EnsembleOptions(2, 1e-3, [1e-8, 1e-9]))


@functools.lru_cache(maxsize=None)
def mission():
    return dipte.mission(model=_core.ModelSpec(perigee_km=190.0),
                         options=dipte.timeline.MissionOptions(mass_kg=0.2, max_years=0.002))


@functools.lru_cache(maxsize=None)
def roll_yaw():
    return _core.roll_yaw_floquet(model(), reference="alpha_zero")


@functools.lru_cache(maxsize=None)
def chart():
    return dipte.stability_chart([dipte.axis("cma", -3.0, -1.0, 3), dipte.axis("damping_sum", -12.0, -8.0, 2)])


@functools.lru_cache(maxsize=None)
def uq_result():
    return dipte.uq.probability_of_stability([dipte.uq.distribution("cma", "uniform", low=-3.0, high=-1.0)],
                                             options=_core.UqOptions(samples=32, scramblings=2))


def aero_module():
    import dipte.aero
    return dipte.aero


EXAMPLES = {
    # inputs
    "dipte._core.Orbit": lambda: dipte.Orbit.from_altitudes_km(412.5, 180.25).with_orientation(97.3, 123.4),
    "dipte._core.ModelSpec": spec,
    "dipte._core.Vehicle": lambda: spec().vehicle,
    "dipte._core.AeroCoefficients": lambda: spec().coefficients,
    "dipte._core.DensityProfile": lambda: _core.DensityProfile.from_file(
        str(ROOT / "data" / "density_nrlmsise00_f107_070.txt"), "linear"),
    "dipte._core.Config": config,
    "dipte._core.AxisConfig": lambda: config().axes[0],
    "dipte._core.FastOptions": lambda: _core.FastOptions(0.2, 80, False),
    "dipte._core.IntegratorOptions": lambda: _core.IntegratorOptions("bdf", 1e-9, 1e-11, 12345),
    "dipte._core.BasisOptions": lambda: _core.BasisOptions("fourier", "periodic", "linear", 7, 0.3, False, 0.9),
    "dipte._core.SweepOptions": lambda: _core.SweepOptions(path="cvode", threads=1, boundary_tolerance=1e-7),
    "dipte._core.SweepAxis": lambda: dipte.axis("cma", -3.0, -1.0, 5, "linear"),
    "dipte._core.GridBound": lambda: _core.SweepOptions(grid_bounds=[_core.GridBound([700.0], [1.5] * 10)]).grid_bounds[0],
    "dipte._core.DipteChartSpec": lambda: _core.chart_spec(config()),
    "dipte._core.MathieuChartSpec": lambda: _core.MathieuChartSpec(
        [dipte.axis("a", 0.0, 5.0, 3), dipte.axis("q", 0.0, 2.0, 2)], path="cvode", threads=1),
    "dipte._core.Distribution": lambda: dipte.uq.distribution("cma", "truncated_normal", mean=-1.6, std=0.2,
                                                             low=-2.0, high=-1.2),
    "dipte._core.UqOptions": lambda: _core.UqOptions("mc", 40, 4, 9, True, 0.9, 3),
    "dipte._core.MissionOptions": lambda: dipte.timeline.MissionOptions(mass_kg=0.3, max_years=0.5),
    "dipte._core.MissionElements": lambda: _core.MissionElements(6.8e6, 0.03, 0.9, 1.1, 0.2, 50.0),
    "dipte._core.PredictabilityOptions": lambda: _core.PredictabilityOptions(1e-5, 0.2, 20.0, 500.0),
    "dipte._core.EnsembleOptions": lambda: _core.EnsembleOptions(3, 2e-3, [1e-8, 1e-10]),
    "dipte._core.AttitudeInitial": lambda: _core.AttitudeInitial(0.01, 0.02, 0.03, 1e-4, 2e-4, 3e-4),
    "dipte._core.MomentCurve": moment_curve,
    "dipte._core.MathieuSystem": lambda: _core.MathieuSystem(2.5, 0.75),
    "dipte._core.ModelSystem": lambda: _core.ModelSystem(model()),
    "dipte._core.PitchModel": model,
    "dipte._core.ExactSource": lambda: model().source,
    "dipte._core.BasisSeries": lambda: fit().series,
    "dipte._core.Parameter": lambda: _core.parameter("inertia_xx"),
    "dipte._core.aero.TriangleMesh": lambda: vehicle_file().mesh,
    "dipte._core.aero.Box": lambda: _aero.Box(np.array([0.01, 0.0, 0.0]), np.array([0.3, 0.1, 0.1]), 3),
    "dipte._core.aero.Plate": lambda: _aero.rear_panel_plates(_aero.Box(np.zeros(3), np.array([0.3, 0.1, 0.1]), 1),
                                                              _aero.RearPanels(2, 0.2, 0.1, 0.5, 2))[0],
    "dipte._core.aero.RearPanels": lambda: _aero.RearPanels(4, 0.25, 0.09, 0.6, 3),
    "dipte._core.aero.MassProperties": lambda: vehicle_file().mass,
    "dipte._core.aero.MassPart": lambda: _aero.solid_box_part(_aero.Box(np.array([0.01, 0.0, 0.0]),
                                                                       np.array([0.3, 0.1, 0.1]), 1), 1.2),
    "dipte._core.aero.FlowConditions": lambda: _aero.FlowConditions(7600.0, 900.0, 0.021),
    "dipte._core.aero.GasSurface": lambda: _aero.GasSurface("schaaf_chambre", 0.8, 0.7, 0.6, 350.0),
    "dipte._core.aero.AeroOptions": lambda: panel_aero().options,
    "dipte._core.aero.PanelAero": panel_aero,
    "dipte._core.aero.AeroPoint": lambda: panel_aero().at(0.1, 0.01),
    "dipte._core.aero.AeroCurve": lambda: panel_aero().curve(np.array([-0.2, 0.0, 0.3])),
    "dipte._core.aero.FlowPoint": lambda: panel_aero().at_flow(np.array([-1.0, 0.1, 0.05]), np.array([0.0, 0.01, 0.0])),
    "dipte._core.aero.LateralDerivatives": lambda: panel_aero().lateral_derivatives(0.05),
    "dipte._core.aero.Trim": lambda: coupling().trim,
    "dipte._core.aero.GeometryVehicle": vehicle_file,
    "dipte._core.aero.CouplingOptions": lambda: _aero.CouplingOptions(False, True, 7, 1, False),
    "dipte._core.aero.OrbitAeroSample": lambda: coupling().along_orbit[1],
    "dipte._core.aero.GeometryCoupling": coupling,
    # results
    "dipte._core.FloquetResult": lambda: _core.floquet_cvode(_core.ModelSystem(model())),
    "dipte._core.HillSpectrum": lambda: _core.floquet_fast(_core.ModelSystem(model())).hill,
    "dipte._core.IntegratorStats": lambda: pitch_history().stats,
    "dipte._core.PitchHistory": pitch_history,
    "dipte._core.PitchSummary": lambda: _core.summarize_pitch(pitch_history(), model().period, 0.1, 1),
    "dipte._core.PitchCoefficientArrays": lambda: model().at_times(np.linspace(0, 5000, 7)),
    "dipte._core.Environment": lambda: model().source.at(1234.5),
    "dipte._core.OrbitState": lambda: _core.spec_orbit(spec()).state(321.0),
    "dipte._core.OrbitStates": lambda: _core.spec_orbit(spec()).states(np.linspace(0, 3000, 5)),
    "dipte._core.OrbitSamples": lambda: _core.sample_orbit(_core.spec_orbit(spec()), spec().profile, 40),
    "dipte._core.ResidualStats": lambda: fit().samples,
    "dipte._core.BasisFit": fit,
    "dipte._core.FittedQuantity": lambda: _core.FitSource(_core.spec_orbit(spec()), spec().profile, 202).density,
    "dipte._core.StabilityMargin": lambda: _core.stability_margin(model(), "cma", 1.0),
    # At the defaults (0.4 s): on spec() the search did not end within a minute (docs/model.md,
    # "Roll-yaw margins": its cost is not bounded yet).
    "dipte._core.RollYawMargin": lambda: _core.roll_yaw_margin(_core.ModelSpec(), "inertia_zz", 0.004,
                                                               reference="alpha_zero", min_samples=4),
    "dipte._core.StableBand": lambda: _core.stable_bands(model(), "cma", -3.0, 0.0).bands[0],
    "dipte._core.StableBands": lambda: _core.stable_bands(model(), "cma", -3.0, 0.0),
    "dipte._core.LyapunovReduction": lambda: _core.lyapunov_reduction(model(), 104),
    "dipte._core.LyapunovCoefficients": lambda: _core.lyapunov_reduction(model(), 104).boole,
    "dipte._core.MissionResult": lambda: _core.run_mission(_core.ModelSpec(perigee_km=190.0), dipte.timeline.MissionOptions(mass_kg=0.2, max_years=0.002)),
    "dipte._core.ElementRates": lambda: _core.j2_rates_per_orbit(_core.MissionElements(6.8e6, 0.03, 0.9, 1.1, 0.2, 0.0)),
    "dipte._core.NonlinearPitchHistory": lambda: _core.simulate_nonlinear(model(), 0.3, 0.0, 1.0, moment_curve(), 50),
    "dipte._core.PeriodicMotion": lambda: _core.periodic_motion(model(), points=40),
    "dipte._core.ContinuationPoint": lambda: dipte.nonlinear.continue_periodic_motion(
        _core.ModelSpec(co_rotating=False), "cma", -1.84, -1.9).continuation.points[1],
    "dipte._core.Bifurcation": lambda: dipte.nonlinear.continue_periodic_motion(
        _core.ModelSpec(co_rotating=False), "cma", -1.84, -1.9).continuation.bifurcations[0],
    "dipte._core.Continuation": lambda: dipte.nonlinear.continue_periodic_motion(
        _core.ModelSpec(co_rotating=False), "cma", -1.84, -1.9).continuation,
    "dipte._core.NonlinearLyapunov": lambda: assessment().predictability.lyapunov,
    "dipte._core.Predictability": lambda: assessment().predictability,
    "dipte._core.FiveNumberSummary": lambda: assessment().ensemble.max_abs,
    "dipte._core.NonlinearEnsemble": lambda: assessment().ensemble,
    "dipte._core.NonlinearAssessment": assessment,
    "dipte._core.AttitudeHistory": lambda: dipte.attitude.simulate_attitude(model(), 0.2, roll0=1e-3, points_per_orbit=20).history,
    "dipte._core.RollYawResult": roll_yaw,
    "dipte._core.RollYawSpectrum": lambda: roll_yaw().spectrum,
    "dipte._core.RollYawChart": lambda: _core.roll_yaw_chart(_core.ModelSpec(), [dipte.axis("cma", -2.0, -1.0, 2)],
                                                             reference="alpha_zero"),
    # the Python results
    "dipte.pitch.PitchRun": lambda: dipte.run_pitch(model(), orbits=1, points_per_orbit=40),
    "dipte.chart.Chart": chart,
    "dipte.floquet.RollYawGrid": lambda: dipte.floquet.roll_yaw_chart([dipte.axis("cma", -2.0, -1.0, 2)],
                                                              reference="alpha_zero"),
    "dipte.uq.UqResult": uq_result,
    "dipte.timeline.Mission": mission,
    "dipte.attitude.AttitudeRun": lambda: dipte.attitude.simulate_attitude(model(), 0.2, roll0=1e-3, points_per_orbit=20),
    "dipte.nonlinear.PeriodicBranch": lambda: dipte.nonlinear.continue_periodic_motion(
        _core.ModelSpec(co_rotating=False), "cma", -1.84, -1.9),
    "dipte.fit.FitRow": lambda: dipte.fit.density_fit_table(dipte.Orbit.from_altitudes_km(700, 200),
                                                        _core.DensityProfile.embedded())[0],
    "dipte.summary.OrbitSummary": lambda: dipte.summary.orbit_summary(dipte.Orbit.from_altitudes_km(700, 200),
                                                              _core.DensityProfile.embedded()),
    "dipte.nonlinear.NonlinearRun": lambda: dipte.nonlinear.nonlinear_run(_core.ModelSpec(), 3.0, 0.01, 1.0, 40),
    "dipte.nonlinear.NonlinearVerdict": lambda: dipte.nonlinear.nonlinear_verdict(
        _core.ModelSpec(), 3.0, 0.01, 1.0, 40, always_ensemble=True, ensemble=_core.EnsembleOptions(2, 1e-3, [1e-8, 1e-9])),
    "dipte.chart.BandRefinement": lambda: chart().refine_bands("cma", model=_core.ModelSpec(), which="boundaries"),
    "dipte.chart.RefinedPair": lambda: chart().refine_bands("cma", model=_core.ModelSpec(), which="boundaries").pairs[0],
    "dipte.distributed.RunStats": lambda: dipte.distributed.RunStats(3, [0, 2], 1, [(1, "checksum")]),
    "dipte.report.Figure": lambda: dipte.report.Figure("stability_chart", (chart(),), ("x",), {"dpi": 90}),
    "dipte.report.Results": lambda: dipte.report.Results({"phi": {"value": -69.2, "unit": "-"}},
                                                         {"chart": dipte.report.Figure("stability_chart", (chart(),))},
                                                         config(), True, None, str(VEHICLE)),
    "dipte.aero.AeroVehicle": lambda: aero_module().load_vehicle(VEHICLE),
    "dipte.aero.AeroDatabase": lambda: aero_module().aero_database(aero_module().load_vehicle(VEHICLE),
                                                                   alpha_deg=[-5.0, 0.0, 5.0]),
}


# --- comparison ----------------------------------------------------------------------------

def same(a, b, where: str, depth: int = 0) -> None:
    """a and b equal bit for bit, recursively through their public attributes."""
    assert type(a) is type(b), f"{where}: {type(a)} != {type(b)}"
    if a is None or isinstance(a, (bool, int, str, bytes, enum.Enum)):
        assert a == b, where
    elif isinstance(a, float):
        assert a == b or (math.isnan(a) and math.isnan(b)), f"{where}: {a!r} != {b!r}"
    elif isinstance(a, complex):
        same(a.real, b.real, where + ".real"), same(a.imag, b.imag, where + ".imag")
    elif isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape, where
        np.testing.assert_array_equal(a, b, err_msg=where)
    elif isinstance(a, np.generic):
        same(a.item(), b.item(), where)
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{where}[{i}]", depth)
    elif isinstance(a, dict):
        assert list(a) == list(b), where
        for k in a:
            same(a[k], b[k], f"{where}[{k!r}]", depth)
    elif dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            same(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}", depth + 1)
    else:
        assert depth < 8, f"{where}: nested too deep"
        names = [n for n in dir(type(a)) if not n.startswith("_") and isinstance(getattr(type(a), n), property)]
        names += [n for n in getattr(a, "__dict__", {}) if not n.startswith("_") and n not in names]
        if not names:  # a struct Python sees only through its repr: its pickled fields, then
            names = ["__getstate__()"]
            same(a.__getstate__(), b.__getstate__(), f"{where}.__getstate__()", depth + 1)
        for n in names if names != ["__getstate__()"] else []:
            same(getattr(a, n), getattr(b, n), f"{where}.{n}", depth + 1)


def test_every_public_class_is_listed():
    found, listed = set(public_classes()), set(EXAMPLES) | set(UNPICKLABLE) | set(NO_INSTANCES)
    assert len(listed) == len(EXAMPLES) + len(UNPICKLABLE) + len(NO_INSTANCES), "a class in two tables"
    assert found - listed == set(), "a new public class: add an example (or a reason it cannot pickle)"
    assert listed <= found, "a listed class is no longer public"


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_round_trip_is_bit_for_bit(name):
    obj = EXAMPLES[name]()
    assert f"{type(obj).__module__}.{type(obj).__qualname__}" == name
    for protocol in PROTOCOLS:
        copy = pickle.loads(pickle.dumps(obj, protocol=protocol))
        assert copy is not obj
        same(obj, copy, name)


def test_orbit_copy_computes_the_same_states():
    orbit = EXAMPLES["dipte._core.Orbit"]()
    copy = pickle.loads(pickle.dumps(orbit, protocol=pickle.HIGHEST_PROTOCOL))
    t = np.linspace(0.0, orbit.period, 101)
    for field in ("true_anomaly", "radius", "speed", "true_anomaly_accel"):
        np.testing.assert_array_equal(getattr(copy.states(t), field), getattr(orbit.states(t), field))
    assert repr(copy) == repr(orbit)


def test_copied_model_gives_the_same_analysis():
    """The copy is a working object, not only equal fields: the same Floquet analysis bit for bit."""
    copy = pickle.loads(pickle.dumps(model(), protocol=pickle.HIGHEST_PROTOCOL))
    a, b = (_core.floquet_fast(_core.ModelSystem(m)) for m in (model(), copy))
    same(a, b, "FloquetResult")
    assert pickle.loads(pickle.dumps(spec())).get("cma") == spec().get("cma")


def test_unpickling_bad_state_names_the_class():
    with pytest.raises(_core.InputError, match="FastOptions.*3 fields"):
        _core.FastOptions.__new__(_core.FastOptions).__setstate__((0.2,))


REFUSING = {  # instances of UNPICKLABLE classes a test can build cheaply
    "dipte._core.FitSource": lambda: _core.FitSource(_core.spec_orbit(_core.ModelSpec()), _core.DensityProfile.embedded(), 102),
    "dipte._core.TabulatedSystem": lambda: _core.TabulatedSystem(np.linspace(0, 1, 8, endpoint=False), np.zeros(8),
                                                                 np.ones(8), 1.0),
    "dipte._core.PeriodicSpline": lambda: _core.PeriodicSpline(np.linspace(0, 1, 8, endpoint=False), np.ones(8), 1.0),
    "dipte._core.SeriesSystem": lambda: _core.SeriesSystem(fit().series, fit().series),
}


@pytest.mark.parametrize("name", sorted(REFUSING))
def test_unpicklable_classes_refuse_rather_than_come_back_different(name):
    assert name in UNPICKLABLE
    with pytest.raises(TypeError):
        pickle.dumps(REFUSING[name]())
