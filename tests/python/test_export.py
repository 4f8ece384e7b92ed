"""The results as xarray Datasets and pandas DataFrames (docs/usage.md, "Exporting to xarray
and pandas"): every exported array equals the array it came from, coordinates are named with
their units and carry them, the inputs ride along as attrs; the reprs are short and the
notebook tables small; without xarray or pandas the message names the extra that installs
them."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import _core, aero, uq
from dipte.distributed import chart as distributed_chart

xr = pytest.importorskip("xarray")
pd = pytest.importorskip("pandas")

EXAMPLE = Path(__file__).resolve().parents[2] / "data" / "vehicle_3u_rear_panels.toml"


@pytest.fixture(scope="module")
def chart():
    return dipte.stability_chart([dipte.axis("cma", -3, -1, 4), dipte.axis("inertia", 0.02, 0.06, 3)])


@pytest.fixture(scope="module")
def pitch_run():
    return dipte.run_pitch(dipte.make_model(), orbits=1, points_per_orbit=50, label="exact, kepler")


@pytest.fixture(scope="module")
def nonlinear_run():
    return dipte.nonlinear.nonlinear_run(dipte.ModelSpec(), orbits=1, points_per_orbit=50)


@pytest.fixture(scope="module")
def attitude_run():
    return dipte.attitude.attitude_run(dipte.ModelSpec(), orbits=1, points_per_orbit=50)


@pytest.fixture(scope="module")
def mission():
    return dipte.mission(dipte.Config().override("mission.max_years=0.01"))


@pytest.fixture(scope="module")
def uq_run():
    """A probability run with a closed-form engine (the exports, not the engine, are tested)."""
    names = ["inertia", "f107"]
    inputs = [uq.distribution("inertia", "uniform", low=0.03, high=0.05),
              uq.distribution("f107", "uniform", low=70.0, high=250.0)]

    def evaluate(_, v):
        n = len(v)
        stable = v[:, 0] > 0.04
        return {"phi": np.where(stable, 0.5, 2.0), "rotation_number": np.where(stable, 0.5, 0.0),
                "damped_spectral_radius": v[:, 1] / 160.0, "error_estimate": np.full(n, 1e-9),
                "hill_class": np.where(stable, 0, 1).astype(np.int8), "lyapunov": np.zeros(n, np.uint8)}

    assert names == [d.name for d in inputs]
    return uq.run(inputs, _core.UqOptions(samples=256, seed=1), evaluate)


@pytest.fixture(scope="module")
def branch():
    return dipte.nonlinear.continue_periodic_motion(dipte.ModelSpec(co_rotating=False), "cma", -1.84, -1.9)


@pytest.fixture(scope="module")
def roll_yaw():
    vehicle = dipte.model.Vehicle(inertia=1.0, inertia_xx=0.8, inertia_zz=0.9)
    spec = dipte.ModelSpec(apogee_km=400, perigee_km=400, vehicle=vehicle, coefficients=dipte.model.AeroCoefficients(0, 0, 0))
    return dipte.floquet.roll_yaw_chart([dipte.chart.SweepAxis("inertia_xx", [0.7, 0.8]), dipte.chart.SweepAxis("inertia_zz", [0.9, 1.0, 1.1])],
                                spec, reference="alpha_zero")


@pytest.fixture(scope="module")
def database():
    return aero.aero_database(aero.load_vehicle(EXAMPLE), np.arange(-180.0, 181.0, 30.0))


def same(a, b) -> bool:
    return np.array_equal(np.asarray(a), np.asarray(b), equal_nan=np.asarray(a).dtype.kind == "f")


# --- charts ----------------------------------------------------------------------------------

def test_chart_to_xarray(chart):
    ds = chart.to_xarray()
    assert list(ds.sizes) == ["cma", "inertia_kg_m2"] and ds.sizes == {"cma": 4, "inertia_kg_m2": 3}
    assert same(ds["cma"], chart.axes["cma"]) and same(ds["inertia_kg_m2"], chart.axes["inertia"])
    assert ds["inertia_kg_m2"].attrs["units"] == "kg m^2" and ds["inertia_kg_m2"].attrs["parameter"] == "inertia"
    assert ds["cma"].attrs["units"] == "-"
    for k in dipte.chart.FIELDS:
        assert same(ds[k], getattr(chart, k)) and ds[k].dtype == getattr(chart, k).dtype, k
        assert ds[k].dims == ("cma", "inertia_kg_m2")
    assert ds["rotation_number"].attrs["units"] == "half-turns per period"
    assert list(ds["hill_class"].attrs["flag_values"]) == [0, 1, 2, 3]
    assert ds["hill_class"].attrs["flag_meanings"] == "stable unstable period_doubling boundary"
    # The inputs as attrs, switches as the CSV writes them.
    assert ds.attrs["apogee_km"] == chart.inputs["apogee_km"] and ds.attrs["threads"] == chart.threads
    assert ds.attrs["error_estimate_trusted"] == ("true" if chart.error_estimate_trusted else "false")
    # A cell by label is the cell by index.
    assert float(ds["phi"].sel(cma=chart.axes["cma"][2], inertia_kg_m2=chart.axes["inertia"][1])) == chart.phi[2, 1]


def test_chart_to_dataframe_is_the_csv(chart, tmp_path):
    """Row for row the cells of the chart's own CSV (written by save_csv, read by pandas)."""
    df = chart.to_dataframe()
    assert df.index.names == ["cma", "inertia_kg_m2"] and len(df) == chart.cells
    assert list(df.columns) == list(dipte.chart.FIELDS)
    assert df.attrs["units"]["inertia_kg_m2"] == "kg m^2" and df.attrs["units"]["phi"] == "-"
    csv = pd.read_csv(chart.save_csv(tmp_path / "c.csv"), comment="#")
    assert same(df.index.get_level_values("cma"), csv["cma"])
    assert same(df.index.get_level_values("inertia_kg_m2"), csv["inertia"])
    for k in dipte.chart.FIELDS:
        assert same(df[k], csv[k]), k


def test_chart_dataset_writes_to_netcdf(chart, tmp_path):
    """The attrs are of types a netCDF file holds (scipy's netCDF 3 writer)."""
    pytest.importorskip("scipy")
    path = tmp_path / "c.nc"
    chart.to_xarray().drop_vars("lyapunov").to_netcdf(path, engine="scipy")  # netCDF 3 has no uint8
    with xr.open_dataset(path, engine="scipy") as back:
        assert same(back["phi"], chart.phi) and back["inertia_kg_m2"].attrs["units"] == "kg m^2"
        assert back.attrs["apogee_km"] == chart.inputs["apogee_km"]


def test_roll_yaw_chart_exports(roll_yaw):
    assert isinstance(roll_yaw, dict) and roll_yaw["classes"].shape == (2, 3)
    ds = roll_yaw.to_xarray()
    assert ds.sizes == {"inertia_xx_kg_m2": 2, "inertia_zz_kg_m2": 3}
    assert same(ds["inertia_zz_kg_m2"], roll_yaw["axes"]["inertia_zz"])
    for k in ("classes", "spectral_radius", "error_estimate"):
        assert same(ds[k], roll_yaw[k]), k
    assert ds.attrs["reference"] == roll_yaw["reference"]
    df = roll_yaw.to_dataframe()
    assert same(df["spectral_radius"], roll_yaw["spectral_radius"].ravel())


def test_zarr_chart_exports_the_stored_chart(tmp_path):
    pytest.importorskip("zarr")
    axes = [dipte.axis("apogee_km", 300.0, 900.0, 3), dipte.axis("cma", -10.0, 0.0, 4)]
    stored = distributed_chart(dipte.Config(), axes=axes, chunk=4, zarr=tmp_path / "c.zarr")
    ds = stored.to_xarray()
    assert same(ds["apogee_km"], axes[0].values) and ds["apogee_km"].attrs["units"] == "km"
    assert same(ds["phi"], stored.load().phi)
    assert len(stored.to_dataframe()) == 12


def test_band_refinement_to_dataframe(chart):
    wide = dipte.stability_chart([dipte.axis("cma", -40, -1, 6)], co_rotating=False)
    found = wide.refine_bands("cma", dipte.ModelSpec(co_rotating=False), which="boundaries")
    df = found.to_dataframe()
    assert len(df) == len(found.bands) and list(df.index) == list(range(len(found.bands)))
    assert same(df["lower"], [b.lower for _, _, b in found.bands])
    assert df.attrs["axis"] == "cma"


# --- histories -------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["pitch_run", "nonlinear_run"])
def test_history_to_xarray(name, request):
    run = request.getfixturevalue(name)
    ds = run.to_xarray()
    assert list(ds.sizes) == ["time_s"] and ds["time_s"].attrs["units"] == "s"
    assert same(ds["time_s"], run.history.time)
    assert same(ds["alpha_deg"], np.degrees(run.history.alpha)) and ds["alpha_deg"].attrs["units"] == "deg"
    assert same(ds["alpha_rate_deg_s"], np.degrees(run.history.alpha_rate))
    assert ds["alpha_rate_deg_s"].attrs["units"] == "deg/s"
    assert same(ds["orbits"], run.history.time / run.model.period)
    assert ds.attrs["label"] == run.label and ds.attrs["rtol"] == run.inputs["rtol"]
    assert ds.attrs["period_s"] == run.model.period
    df = run.to_dataframe()
    assert df.index.name == "time_s" and list(df.columns) == ["orbits", "alpha_deg", "alpha_rate_deg_s"]
    assert same(df["alpha_deg"], np.degrees(run.history.alpha)) and df.attrs["units"]["alpha_deg"] == "deg"


def test_attitude_to_xarray(attitude_run):
    run = attitude_run
    ds = run.to_xarray()
    assert same(ds["time_s"], run.history.time)
    for k in ("roll", "pitch", "yaw", "sideslip"):
        assert same(ds[f"{k}_deg"], np.degrees(getattr(run.history, k))), k
    assert ds["rate_deg_s"].dims == ("time_s", "body_axis") and list(ds["body_axis"].values) == ["x", "y", "z"]
    assert same(ds["rate_deg_s"], np.degrees(run.history.rate))
    assert same(ds["quaternion"].sel(quaternion_component="w"), np.asarray(run.history.quaternion)[:, 0])
    df = run.to_dataframe()
    assert same(df["rate_z_deg_s"], np.degrees(np.asarray(run.history.rate)[:, 2]))
    assert same(df["quaternion_x"], np.asarray(run.history.quaternion)[:, 1])
    assert df.attrs["units"]["rate_z_deg_s"] == "deg/s"


def test_mission_to_xarray(mission):
    ds = mission.to_xarray()
    assert ds.sizes["orbit"] == mission.orbits and same(ds["day"], mission.day) and ds["day"].attrs["units"] == "d"
    # The CSV's columns, each named with its unit.
    for column, name in (("perigee_km", "perigee_km"), ("semi_major_axis", "semi_major_axis_m"), ("period", "period_s"),
                         ("phi", "phi"), ("rotation_number", "rotation_number"), ("hill_class", "hill_class")):
        assert same(ds[name], getattr(mission, column)), column
        assert ds[name].attrs["units"] == dipte.timeline.COLUMNS[column] or column == "hill_class", column
    assert same(ds["damped_monodromy"], mission.damped_monodromy)
    assert ds.attrs["lifetime_days"] == mission.lifetime_days and ds.attrs["apogee_km"] == mission.inputs["apogee_km"]
    df = mission.to_dataframe()
    assert df.index.name == "orbit" and len(df) == mission.orbits
    assert same(df["semi_major_axis_m"], mission.semi_major_axis) and df.attrs["units"]["period_s"] == "s"


def test_uq_to_xarray(uq_run):
    r = uq_run
    ds = r.to_xarray()
    assert ds.sizes["point"] == len(r.values)
    assert same(ds["inertia_kg_m2"], r.values[:, 0]) and ds["inertia_kg_m2"].attrs["units"] == "kg m^2"
    assert same(ds["f107_sfu"], r.values[:, 1]) and ds["f107_sfu"].attrs["units"] == "sfu"
    assert same(ds["block"], r.block) and same(ds["replica"], r.replica)
    assert same(ds["unit_sample"], r.unit) and list(ds["input"].values) == ["inertia", "f107"]
    for k in dipte.chart.FIELDS:
        assert same(ds[k], r.results[k]), k
    # The estimate is the mean of the indicator over the probability samples (block 0).
    hill = ds["hill_stable"].where(ds["block"] == 0, drop=True)
    assert float(hill.mean()) == pytest.approx(r.probability["hill_stable"]["estimate"], abs=1e-15)
    assert ds.attrs["probability_hill_stable"] == r.probability["hill_stable"]["estimate"]
    assert ds.attrs["method"] == "sobol" and ds.attrs["samples"] == 256
    assert same(ds["convergence_samples"], [row["samples"] for row in r.summary["convergence"]])
    assert same(ds["convergence_hill_stable"], [row["hill_stable"] for row in r.summary["convergence"]])
    df = r.to_dataframe()
    assert df.index.name == "point" and same(df["unit_sample_f107"], r.unit[:, 1])
    assert df.attrs["units"]["f107_sfu"] == "sfu"


def test_branch_to_xarray(branch):
    ds = branch.to_xarray()
    assert same(ds["cma"], branch.values) and ds["cma"].attrs["parameter"] == "cma"
    assert same(ds["max_abs_alpha_deg"], branch.max_abs_alpha_deg) and ds["max_abs_alpha_deg"].attrs["units"] == "deg"
    assert same(ds["phi"], branch.phi) and same(ds["rotation_number"], branch.rotation_number)
    assert ds.attrs["stopped"] == branch.stopped
    df = branch.to_dataframe()
    assert list(df.columns)[:2] == ["cma", "max_abs_alpha_deg"] and len(df) == branch.values.size


def test_aero_database_to_xarray(database):
    ds = database.to_xarray()
    assert same(ds["alpha_deg"], database.alpha_deg) and ds["alpha_deg"].attrs["units"] == "deg"
    assert same(ds["moment"], database.moment) and same(ds["moment_slope_per_rad"], database.moment_slope)
    assert same(ds["force"], database.force) and ds["force"].dims == ("alpha_deg", "body_axis")
    assert ds.attrs["cma"] == database.cma
    df = database.to_dataframe()
    assert df.index.name == "alpha_deg" and same(df["moment_vector_y"], database.moment_vector[:, 1])


# --- reprs -----------------------------------------------------------------------------------

def test_reprs_are_short_and_tables_small(chart, pitch_run, nonlinear_run, attitude_run, mission, uq_run, branch,
                                          roll_yaw, database):
    verdict = dipte.nonlinear.nonlinear_verdict(dipte.ModelSpec(), orbits=1, points_per_orbit=50)
    objects = [chart, chart.refine_bands("cma", dipte.ModelSpec()), pitch_run, nonlinear_run, verdict, attitude_run,
               mission, uq_run, branch, roll_yaw, database, aero.load_vehicle(EXAMPLE), dipte.report.Results({}, {}, None),
               dipte.report.Report({}, {}), dipte.summary.orbit_summary(dipte.Orbit.from_altitudes_km(700, 200),
                                                         dipte.orbit.DensityProfile.embedded())]
    for obj in objects:
        name, text, page = type(obj).__name__, repr(obj), obj._repr_html_()
        # A line or a few, never an array's values or an address.
        assert len(text) < 400 and "0x" not in text and text.count("\n") <= 3 and "array(" not in text, (name, text)
        assert text.startswith(name + "("), (name, text)
        assert page.startswith("<table") and len(page) < 4000 and "0x" not in page and name in page, (name, page)
    assert "inertia, f107" in repr(uq_run) and "P(hill stable) = " in repr(uq_run)


def test_missing_xarray_or_pandas_names_the_extra(chart, monkeypatch):
    monkeypatch.setitem(sys.modules, "xarray", None)
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(ImportError, match=r"pip install 'dipte\[xarray\]'"):
        chart.to_xarray()
    with pytest.raises(ImportError, match=r"pip install 'dipte\[xarray\]'"):
        chart.to_dataframe()


def test_unit_names():
    from dipte._export import unit_name
    assert unit_name("inertia", "kg m^2") == "inertia_kg_m2"
    assert unit_name("apogee_km", "km") == "apogee_km"
    assert unit_name("cma", "-") == "cma"
    assert unit_name("rotation_number", "half-turns per period") == "rotation_number"
