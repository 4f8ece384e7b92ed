"""dipte.plots: every function draws into the caller's Axes (ax=) or a new Figure, returns
the Axes it drew into (an array for several panels), passes artist keywords on, and writes a
file only when given a path."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

import dipte
from dipte import aero, plots, uq


@pytest.fixture(scope="module")
def inputs():
    orbit = dipte.Orbit.from_altitudes_km(700, 200)
    profile = dipte.orbit.DensityProfile.embedded("mean")
    model = dipte.make_model(orbit, profile)
    run = dipte.run_pitch(model, orbits=1, points_per_orbit=50, label="exact")
    chart = dipte.stability_chart([dipte.axis("cma", -3, -1, 4), dipte.axis("damping_sum", -20, -1, 3)])
    curve = ("C_ma [-]", np.linspace(-2, -1, 5), np.linspace(-1.5, 0.5, 5), -1.635)
    homogeneous = dipte.run_pitch(dipte.make_model(orbit, profile, forcing="none"), orbits=1, points_per_orbit=50,
                                  label="homogeneous")
    uq_result = uq.probability_of_stability(
        [uq.distribution("a", "uniform", family="mathieu", low=0.0, high=4.0),
         uq.distribution("q", "uniform", family="mathieu", low=0.0, high=2.0)],
        family="mathieu", samples=16 * 16, seed=3, indices=False)
    vehicle = aero.load_vehicle(Path(__file__).resolve().parents[2] / "data" / "vehicle_3u_rear_panels.toml")
    # name -> (function, arguments, options, number of panels); the content tests' inputs
    return {
        "runs": [run, homogeneous], "uq": uq_result,
        "aero": aero.aero_database(vehicle, np.arange(-180.0, 181.0, 20.0)),
        "panel": aero.make_panel_aero(vehicle),
        "plot_density_fit": (plots.plot_density_fit, (orbit, profile), dict(harmonics=5, samples=101), 2),
        "plot_pitch_history": (plots.plot_pitch_history, ([run],), dict(last_orbits=1), 4),
        "plot_phase_plane": (plots.plot_phase_plane, ([run],), {}, 1),
        "plot_moments": (plots.plot_moments, ([model],), dict(points=101), 3),
        "plot_chart": (plots.plot_chart, (chart,), dict(design_point=(-1.635, -10)), 1),
        "plot_density_profiles": (plots.plot_density_profiles, ({"mean": profile},), dict(orbit=orbit), 1),
        "plot_sensitivity": (plots.plot_sensitivity, ([curve, curve],), {}, 2),
    }


def _figure(drawn):
    """The Figure of what a plot function returned (one Axes or an array of them)."""
    return np.asarray(drawn, dtype=object).flat[0].figure


NAMES = ["plot_density_fit", "plot_pitch_history", "plot_phase_plane", "plot_moments", "plot_chart",
         "plot_density_profiles", "plot_sensitivity"]


@pytest.mark.parametrize("name", NAMES)
def test_draws_into_the_callers_axes_and_returns_them(inputs, name, tmp_path):
    function, args, options, panels = inputs[name]
    fig = Figure()
    axes = fig.subplots(1, panels, squeeze=False).ravel()
    before = len(fig.axes)
    returned = function(*args, ax=axes if panels > 1 else axes[0], **options)
    if panels == 1:
        assert returned is axes[0]
    else:
        assert isinstance(returned, np.ndarray) and list(returned.ravel()) == list(axes)
    # Every given Axes holds something drawn (lines, meshes or patches) or says why not (an
    # identically zero moment derivative), and nothing was written.
    for ax in axes:
        assert ax.has_data() or ax.texts, (name, ax)
    assert len(fig.axes) - before in ((1,) if name == "plot_chart" else (0,))  # the chart adds its colour bar
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", NAMES)
def test_new_figure_and_file(inputs, name, tmp_path):
    function, args, options, panels = inputs[name]
    fig = _figure(function(*args, **options))
    assert isinstance(fig, Figure)
    colour_bars = 1 if name == "plot_chart" else 0
    assert sum(ax.has_data() or bool(ax.texts) for ax in fig.axes) == panels + colour_bars
    path = tmp_path / f"{name}.png"
    assert _figure(function(*args, path, **options)) is not fig  # a new figure per call
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temporary file left


def test_wrong_axes_are_refused(inputs):
    function, args, options, _ = inputs["plot_moments"]
    fig = Figure()
    with pytest.raises(dipte.InputError, match=r"plot_moments: ax= must be 3 matplotlib Axes .* got 2"):
        function(*args, ax=fig.subplots(1, 2), **options)
    with pytest.raises(dipte.InputError, match="must be 1 matplotlib Axes"):
        plots.plot_phase_plane(*inputs["plot_phase_plane"][1], ax="not an axes")
    other = Figure().subplots()
    with pytest.raises(dipte.InputError, match="must belong to one figure, they belong to 2"):
        function(*args, ax=[*Figure().subplots(1, 2), other], **options)


# --- Content: what each figure shows, read back from the returned Figure ------------------

UNIT = re.compile(r"\[[^\]]+\]")


def _legends_off_the_data(fig):
    """No legend overlaps any Axes' frame (drawn once so that the extents are known)."""
    fig.draw_without_rendering()
    frames = [a.get_window_extent() for a in fig.axes]
    legends = [a.get_legend() for a in fig.axes if a.get_legend() is not None]
    for legend in legends:
        box = legend.get_window_extent()
        for frame in frames:
            assert not box.overlaps(frame), (legend.get_texts()[0].get_text(), box, frame)
    return len(legends)


def _drawn(function, *args, panels: int, **options):
    """(Figure, its Axes) from a plot function, which made `panels` Axes."""
    fig = _figure(function(*args, **options))
    assert len(fig.axes) == panels, (function.__name__, fig.axes)
    return fig, fig.axes


def _lines(ax, with_label=True):
    return [l for l in ax.get_lines() if not with_label or not l.get_label().startswith("_")]


def test_content_density_fit(inputs):
    orbit, profile = inputs["plot_density_fit"][1]
    fig, (top, bottom) = _drawn(plots.plot_density_fit, orbit, profile, harmonics=5, samples=101, panels=2)
    assert "[kg/m^3]" in top.get_ylabel() and "[min]" in bottom.get_xlabel() and UNIT.search(bottom.get_ylabel())
    samples = dipte.orbit.sample_orbit(orbit, profile, 101)
    dots = _lines(top)[0]
    np.testing.assert_array_equal(dots.get_xdata(), samples.time / 60)
    np.testing.assert_array_equal(dots.get_ydata(), samples.density)
    # The density range is the profile's between the orbit's altitudes (perigee at T/2).
    rho = profile.density(np.array([orbit.perigee_altitude, orbit.apogee_altitude]))
    assert np.nanmax(dots.get_ydata()) == pytest.approx(rho[0], rel=1e-12)
    assert np.nanmin(dots.get_ydata()) == pytest.approx(rho[1], rel=1e-12)
    assert _lines(top)[1].get_xdata()[-1] == pytest.approx(orbit.period / 60, rel=1e-12)
    assert len(_lines(bottom)) == 3 and all(np.all(l.get_ydata() > 0) for l in _lines(bottom))
    assert _legends_off_the_data(fig) == 2


def test_content_pitch_history(inputs):
    run = inputs["runs"]
    fig = _figure(plots.plot_pitch_history(run, last_orbits=1))
    assert len(fig.axes) == 4
    axes = np.array(fig.axes).reshape(2, 2)
    for col in (0, 1):
        assert "[deg]" in axes[0, col].get_ylabel() and "[deg/s]" in axes[1, col].get_ylabel()
        assert "[orbits]" in axes[1, col].get_xlabel()
    for r, whole, tail in zip(run, _lines(axes[0, 0]), _lines(axes[0, 1])):
        np.testing.assert_array_equal(whole.get_xdata(), r.orbits)
        np.testing.assert_array_equal(whole.get_ydata(), r.alpha_deg)
        assert tail.get_xdata().min() >= r.orbits[-1] - 1 and tail.get_xdata().max() == r.orbits[-1]
    for r, rate in zip(run, _lines(axes[1, 0])):
        np.testing.assert_array_equal(rate.get_ydata(), r.alpha_rate_deg_s)
    # Curves that coincide stay visible: each later one narrower, broken and above the first.
    first, second = _lines(axes[0, 1])
    assert second.get_zorder() > first.get_zorder() and second.get_linewidth() < first.get_linewidth()
    assert second.get_linestyle() != first.get_linestyle()
    assert _legends_off_the_data(fig) == 1


def test_content_phase_plane(inputs):
    run = inputs["runs"]
    fig = _figure(plots.plot_phase_plane(run))
    (ax,) = fig.axes
    assert "[deg]" in ax.get_xlabel() and "[deg/s]" in ax.get_ylabel()
    curves = [l for l in _lines(ax) if len(l.get_xdata()) > 1]
    assert len(curves) == 2 and curves[0].get_marker() != curves[1].get_marker()
    for r, line in zip(run, curves):
        np.testing.assert_array_equal(line.get_xdata(), r.alpha_deg)
        np.testing.assert_array_equal(line.get_ydata(), r.alpha_rate_deg_s)
    # One initial-state star: both runs start from the same state, at the top of the drawing order.
    star = [l for l in _lines(ax) if l.get_marker() == "*"]
    assert len(star) == 1 and star[0].get_zorder() > max(c.get_zorder() for c in curves)
    assert (star[0].get_xdata()[0], star[0].get_ydata()[0]) == (run[0].alpha_deg[0], run[0].alpha_rate_deg_s[0])
    assert _legends_off_the_data(fig) == 1


def test_content_moments(inputs):
    model = inputs["plot_moments"][1][0][0]
    damped = dipte.make_model(coefficients=dipte.model.AeroCoefficients(cmq=-8.0, cmadot=-2.0))
    t = np.linspace(0, model.period, 101)
    fig = _figure(plots.plot_moments([model], points=101))
    assert [a.get_ylabel() for a in fig.axes] == ["M_q [1/s]", "M_adot [1/s]", "M_alpha [1/s^2]"]
    assert "[min]" in fig.axes[-1].get_xlabel()
    c = model.at_times(t)
    np.testing.assert_array_equal(_lines(fig.axes[0])[0].get_ydata(), c.pitch_rate_moment)
    np.testing.assert_array_equal(_lines(fig.axes[2])[0].get_ydata(), c.alpha_moment)
    np.testing.assert_allclose(_lines(fig.axes[0])[0].get_xdata(), t / 60, rtol=1e-15)
    # C_madot = 0: the M_adot panel says so instead of drawing a flat line as data.
    assert not fig.axes[1].get_lines() and not np.any(c.alpha_rate_moment)
    assert "M_adot = 0" in " ".join(x.get_text() for x in fig.axes[1].texts)
    # With C_madot != 0 it draws both models' curves; its data are the engine's.
    fig = _figure(plots.plot_moments([model, damped], points=101, labels=["C_madot = 0", "C_madot = -2"]))
    zero, nonzero = _lines(fig.axes[1])
    assert not fig.axes[1].texts and not np.any(zero.get_ydata())
    np.testing.assert_array_equal(nonzero.get_ydata(), damped.at_times(t).alpha_rate_moment)
    assert np.min(nonzero.get_ydata()) < 0  # M_adot = A s C_madot rho v < 0 for C_madot < 0
    assert _legends_off_the_data(fig) == 1


def test_content_chart(inputs):
    chart = inputs["plot_chart"][1][0]
    fig = _figure(plots.plot_chart(chart, design_point=(-1.635, -10)))
    ax, bar = fig.axes
    assert ax.get_xlabel() == "cma: C_ma [-]" and ax.get_ylabel() == "damping_sum: w [-]"
    assert bar.get_ylabel().startswith("max |lambda_D| - 1 [-]")
    mesh = ax.collections[0]
    change = chart.damped_spectral_radius - 1
    np.testing.assert_array_equal(np.asarray(mesh.get_array()).reshape(change.T.shape), change.T)  # [y, x]
    # The bar spans the chart's values, and its ticks are values of the quantity: the bar's
    # colour at a tick is the colour a cell of that value gets.
    norm = mesh.norm
    low, high = bar.get_ylim()
    assert low == pytest.approx(min(change.min(), -1e-8), rel=1e-9)
    assert high == pytest.approx(max(change.max(), 1e-8), rel=1e-9)
    ticks = [t for t in bar.get_yticks() if low <= t <= high]
    assert 0.0 in ticks and len(ticks) >= 3
    labels = [t.get_text() for t in bar.get_yticklabels()]
    for tick in ticks:
        if tick:
            assert f"10^{{{round(np.log10(abs(tick)))}}}" in " ".join(labels)
            assert float(norm.inverse(norm(tick))) == pytest.approx(tick, rel=1e-9)
    assert float(norm(0.0)) == 0.5  # white: neither damped nor growing
    for x in (1e-9, 1e-6, 0.3, 50.0):  # the same |value| gets the same depth of colour either side
        assert float(norm(-x)) == pytest.approx(1 - float(norm(x)), abs=1e-12)
    assert float(norm(1e-6)) < float(norm(1e-3)) < float(norm(1.0))
    star = [l for l in ax.get_lines() if l.get_marker() == "*"][0]
    assert (star.get_xdata()[0], star.get_ydata()[0]) == (-1.635, -10)
    # Every adjacent pair of cells with a stable band between them (from rho: here C_ma's
    # narrow bands between unstable cells) has its shared cell edge drawn, in magenta.
    hidden = chart.hidden_bands("cma")
    assert len(hidden) > 0 and len(chart.hidden_bands("damping_sum")) == 0
    (edges,) = [c for c in ax.collections if c.get_label().startswith("stable band between two cells")]
    x, w = chart.axes["cma"], chart.axes["damping_sum"]
    segments = sorted(tuple(map(tuple, s)) for s in edges.get_segments())
    assert len(segments) == len(hidden)
    for (i, j), ((x0, y0), (x1, y1)) in zip(sorted(map(tuple, hidden), key=lambda c: (c[0], c[1])), segments):
        assert x0 == x1 == pytest.approx(0.5 * (x[i] + x[i + 1]), rel=1e-12) and y0 < w[j] < y1
    assert "magenta: stable band between cells" in ax.get_title()
    assert _legends_off_the_data(fig) == 1


def test_content_density_profiles(inputs):
    profiles, orbit = inputs["plot_density_profiles"][1][0], inputs["plot_density_profiles"][2]["orbit"]
    fig = _figure(plots.plot_density_profiles(profiles, orbit=orbit))
    (ax,) = fig.axes
    assert ax.get_xlabel() == "density rho [kg/m^3]" and ax.get_ylabel() == "altitude [km]"
    (line,) = _lines(ax)
    p = profiles["mean"]
    np.testing.assert_array_equal(line.get_xdata(), p.densities)
    np.testing.assert_array_equal(line.get_ydata(), np.asarray(p.altitudes) / 1e3)
    span = ax.patches[0]  # a Rectangle (matplotlib >= 3.9) or a Polygon, y in data units
    y = ([span.get_y(), span.get_y() + span.get_height()] if hasattr(span, "get_height")
         else np.asarray(span.get_xy())[:, 1])
    assert min(y) == pytest.approx(200.0, rel=1e-12) and max(y) == pytest.approx(700.0, rel=1e-12)
    assert _legends_off_the_data(fig) == 1


def test_content_sensitivity(inputs):
    curves = [("C_ma [-]", np.linspace(-2, -1, 5), np.linspace(-1.5, 0.5, 5), -1.635),
              ("J [kg m^2]", np.linspace(0.03, 0.05, 4), np.array([0.2, 0.9, 1.4, 2.0]), 0.042)]
    fig = _figure(plots.plot_sensitivity(curves))
    assert len(fig.axes) == 2
    for ax, (label, x, phi, design) in zip(fig.axes, curves):
        assert ax.get_xlabel() == label and "[-]" in ax.get_ylabel()
        line = _lines(ax, with_label=False)[0]
        np.testing.assert_array_equal(line.get_xdata(), x)
        np.testing.assert_array_equal(line.get_ydata(), phi)
        marks = [l for l in ax.get_lines() if l.get_label() == "design point"]
        assert marks[0].get_xdata()[0] == design
        assert ax.get_ylim()[0] <= phi.min() and ax.get_ylim()[1] >= phi.max()
    assert _legends_off_the_data(fig) == 1


def test_content_uq_convergence(inputs):
    result = inputs["uq"]
    fig, (top, bottom) = _drawn(plots.plot_uq_convergence, result, panels=2)
    assert "[-]" in top.get_ylabel() and "[-]" in bottom.get_xlabel() and "[-]" in bottom.get_ylabel()
    rows = result.summary["convergence"]
    n = [r["samples"] for r in rows]
    estimates = _lines(top)
    assert len(estimates) == 2
    np.testing.assert_array_equal(estimates[0].get_xdata(), n)
    np.testing.assert_array_equal(estimates[0].get_ydata(), [r["hill_stable"][0] for r in rows])
    np.testing.assert_array_equal(estimates[1].get_ydata(), [r["asymptotically_stable"][0] for r in rows])
    assert n[-1] == len(result.samples)
    assert _legends_off_the_data(fig) == 2


def test_content_uq_inputs(inputs):
    result = inputs["uq"]
    fig = _figure(plots.plot_uq_inputs(result, bins=4))
    visible = [a for a in fig.axes if a.get_visible()]
    assert len(visible) == len(result.names) == 2
    for j, (ax, name) in enumerate(zip(visible, result.names)):
        assert ax.get_xlabel() == plots.uq_label(name) and ax.get_ylabel() == "probability [-]"
        x = result.samples[:, j]
        for container in ax.containers:
            centres, shares = container.lines[0].get_xdata(), container.lines[0].get_ydata()
            assert len(centres) == 4 and x.min() <= centres.min() and centres.max() <= x.max()
            assert np.all((0 <= shares) & (shares <= 1))
        # The bins' shares, weighted by their sample counts, give the overall probability.
        hill = ax.containers[0].lines[0].get_ydata()
        edges = np.unique(np.quantile(x, np.linspace(0, 1, 5)))
        counts = np.histogram(x, edges)[0]
        assert np.sum(hill * counts) / counts.sum() == pytest.approx(result.probability["hill_stable"]["estimate"],
                                                                   abs=1e-12)
    assert _legends_off_the_data(fig) == 1


def test_content_aero_curve(inputs):
    db = inputs["aero"]
    fig, (top, bottom) = _drawn(plots.plot_aero_curve, db, panels=2)
    assert "[-]" in top.get_ylabel() and "[-]" in bottom.get_ylabel() and "[deg]" in bottom.get_xlabel()
    cm = _lines(top)[0]
    np.testing.assert_array_equal(cm.get_xdata(), db.alpha_deg)
    np.testing.assert_array_equal(cm.get_ydata(), db.moment)
    drag, lift = _lines(bottom)
    np.testing.assert_array_equal(drag.get_ydata(), db.drag)
    np.testing.assert_array_equal(lift.get_ydata(), db.lift)
    assert bottom.get_xlim() == (db.alpha_deg[0], db.alpha_deg[-1])
    trims = [l for l in top.get_lines() if l.get_marker() == "o"]
    assert sorted(float(l.get_xdata()[0]) for l in trims) == sorted(t["alpha_deg"] for t in db.trims)
    assert _legends_off_the_data(fig) == 1


def test_content_panel_pressure(inputs):
    panel = inputs["panel"]
    fig = _figure(plots.plot_panel_pressure(panel, 20.0))
    ax, bar = fig.axes
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()) == ("x [m]", "y [m]", "z [m]")
    assert bar.get_ylabel().startswith("pressure coefficient C_p [-]")
    faces = ax.collections[0]
    triangles = np.asarray(panel.mesh.triangles)
    assert len(faces.get_facecolor()) == len(triangles)
    cp = np.asarray(panel.pressure(np.radians(20.0)))
    assert bar.get_ylim() == pytest.approx((0.0, cp.max()), rel=1e-12)
    vertices = np.asarray(panel.mesh.vertices)
    for k, limits in enumerate((ax.get_xlim(), ax.get_ylim(), ax.get_zlim())):
        # (1e-12 m: the limits are centre +- half size, rounded)
        assert limits[0] <= vertices[:, k].min() + 1e-12 and vertices[:, k].max() <= limits[1] + 1e-12


def test_content_nonlinear_history(inputs):
    run = inputs["runs"][0]
    nonlinear = dipte.nonlinear.nonlinear_run(dipte._core.ModelSpec(), orbits=1, points_per_orbit=50)
    fig = _figure(plots.plot_nonlinear_history(nonlinear, linear=run))
    top, bottom = fig.axes
    for a in (top, bottom):
        assert a.get_ylabel() == "angle of attack alpha [deg]"
        first, second = _lines(a)[:2]
        np.testing.assert_array_equal(first.get_xdata(), nonlinear.orbits)
        np.testing.assert_array_equal(first.get_ydata(), nonlinear.alpha_deg)
        # the linear history is drawn until |alpha| passes 180 deg, where it means nothing
        assert np.all(np.abs(second.get_ydata()[:-1]) <= 180)
        np.testing.assert_array_equal(second.get_ydata(), run.alpha_deg[:len(second.get_ydata())])
    assert bottom.get_xlabel() == "time since apogee [orbits]" and bottom.get_ylim() == (-20, 20)
    low, high = top.get_ylim()
    assert low <= nonlinear.alpha_deg.min() and nonlinear.alpha_deg.max() <= high
    assert _legends_off_the_data(fig) == 1


def test_content_attitude_history():
    model = dipte._core.make_pitch_model(dipte._core.ModelSpec())
    run = dipte.attitude.simulate_attitude(model, 0.5, roll0=1e-3, yaw0=2e-3, points_per_orbit=40, label="default")
    fig, (top, bottom) = _drawn(plots.plot_attitude_history, run, panels=2)
    roll, pitch, yaw = _lines(top)
    for line, values in ((roll, run.roll_deg), (pitch, run.pitch_deg), (yaw, run.yaw_deg)):
        np.testing.assert_array_equal(line.get_xdata(), run.orbits)
        np.testing.assert_array_equal(line.get_ydata(), values)
    for k, line in enumerate(_lines(bottom)):
        np.testing.assert_array_equal(line.get_ydata(), run.rate_deg_s[:, k])
    assert [l.get_label() for l in _lines(bottom)] == ["omega_x", "omega_y", "omega_z"]
    assert bottom.get_xlabel() == "time since apogee [orbits]" and "default" in top.get_title()
    assert _legends_off_the_data(fig) == 2


def test_content_roll_yaw_chart():
    spec = dipte.ModelSpec()
    J = spec.vehicle.inertia
    grid = dipte.floquet.roll_yaw_chart([dipte.axis("inertia_zz", 0.040, 0.044, 3),
                                         dipte.axis("inertia_xx", 0.006, 0.008, 2)], spec, reference="alpha_zero")
    design = ((J - spec.vehicle.inertia_zz) / spec.vehicle.inertia_xx, (J - spec.vehicle.inertia_xx) / spec.vehicle.inertia_zz)
    fig, (ax,) = _drawn(plots.plot_roll_yaw_chart, grid, panels=1, inertia=J, design=design)
    # The cells in the (k_R, k_Y) plane, one per chart cell, coloured by its class (inertia_xx first).
    mesh = ax.collections[0]
    np.testing.assert_array_equal(np.asarray(mesh.get_array()).ravel(), np.asarray(grid["classes"]).T.ravel())
    ixx, izz = 0.0065, 0.042  # a point inside the chart: its k_R, k_Y inside the axes' limits
    lo, hi = ax.get_xlim()
    assert lo <= (J - izz) / ixx <= hi
    star = [l for l in ax.get_lines() if l.get_marker() == "*"][0]
    assert (star.get_xdata()[0], star.get_ydata()[0]) == design
    assert ax.get_xlabel().startswith("k_R") and ax.get_ylabel().startswith("k_Y")
    assert _legends_off_the_data(fig) == 1


def test_content_continuation():
    branch = dipte.nonlinear.continue_periodic_motion(dipte.ModelSpec(co_rotating=False), "cma", -1.84, -1.9)
    fig, (top, bottom) = _drawn(plots.plot_continuation, branch, panels=2)
    curve = top.get_lines()[0]
    np.testing.assert_array_equal(curve.get_xdata(), branch.values)
    np.testing.assert_array_equal(curve.get_ydata(), branch.max_abs_alpha_deg)
    np.testing.assert_array_equal(bottom.get_lines()[0].get_ydata(), branch.phi)
    assert "[deg]" in top.get_ylabel() and "[-]" in bottom.get_ylabel() and bottom.get_yscale() == "symlog"
    assert bottom.get_xlabel() == plots.axis_label("cma")
    # One marker per bifurcation, at its parameter, labelled by its kind.
    marks = {l.get_label(): list(l.get_xdata()) for l in _lines(top)}  # the curve has no label
    assert marks == {b["kind"].replace("_", " "): [b["parameter"]] for b in branch.bifurcations}
    assert _legends_off_the_data(fig) == 2


def test_content_mission():
    m = dipte.mission(model=dipte.ModelSpec(apogee_km=400, perigee_km=200), options=dipte.timeline.MissionOptions(mass_kg=0.2))
    fig, (alt, phi, amp) = _drawn(plots.plot_mission, m, panels=3)
    assert "[km]" in alt.get_ylabel() and "[-]" in phi.get_ylabel() and "[-]" in amp.get_ylabel()
    assert amp.get_xlabel() == "time since deployment [days]"
    # Every orbit's perigee and apogee once, in the colour of its class.
    points = np.vstack([c.get_offsets() for c in alt.collections])
    assert len(points) == 2 * m.orbits
    assert sorted(points[:, 1]) == sorted(np.concatenate([m.perigee_km, m.apogee_km]))
    line = amp.get_lines()[0]
    np.testing.assert_array_equal(line.get_xdata(), m.day)
    expected = m.amplification if amp.get_yscale() == "log" else m.log10_amplification
    np.testing.assert_array_equal(line.get_ydata(), expected)
    assert _legends_off_the_data(fig) == 1


def test_every_plot_function_has_a_content_test():
    public = {n for n in dir(plots) if n.startswith("plot_") and callable(getattr(plots, n))}
    tested = {n.replace("test_content_", "plot_") for n in globals() if n.startswith("test_content_")}
    assert public == tested, sorted(public ^ tested)


# --- matplotlib style: the caller's grid, artist keywords, the objects' plot() methods --------

def _overlap(a, b) -> bool:
    """Two display boxes overlap by more than a pixel (touching edges are not an overlap)."""
    return min(a.x1, b.x1) - max(a.x0, b.x0) > 1 and min(a.y1, b.y1) - max(a.y0, b.y0) > 1


def test_plots_share_a_users_grid_without_overlap(inputs):
    """Five figures in one user's 2 x 3 subplots grid (constrained layout): each draws in its own
    Axes only, adds no title to the user's figure, and no frame, colour bar or legend overlaps
    another Axes."""
    fig = Figure(figsize=(18, 10), layout="constrained")
    grid = fig.subplots(2, 3)
    run = inputs["runs"][0]
    curve = inputs["plot_sensitivity"][1][0][0]
    assert plots.plot_chart(inputs["plot_chart"][1][0], ax=grid[0, 0]) is grid[0, 0]
    assert plots.plot_phase_plane(run, ax=grid[0, 1]) is grid[0, 1]
    assert plots.plot_density_profiles(*inputs["plot_density_profiles"][1], ax=grid[0, 2]) is grid[0, 2]
    assert plots.plot_sensitivity([curve], ax=grid[1, 0]) is grid[1, 0]
    returned = plots.plot_uq_convergence(inputs["uq"], ax=grid[1, 1:])
    assert list(returned) == list(grid[1, 1:])
    assert fig.get_suptitle() == ""
    fig.draw_without_rendering()
    frames = [a.get_window_extent() for a in fig.axes]
    assert len(frames) == 7  # six Axes and the chart's colour bar
    for i, a in enumerate(frames):
        for b in frames[i + 1:]:
            assert not _overlap(a, b), (a, b)
    for ax in fig.axes:
        legend = ax.get_legend()
        if legend is None:
            continue
        box = legend.get_window_extent()
        for other in fig.axes:
            assert not _overlap(box, other.get_window_extent()), (legend.get_texts()[0].get_text(), other)


def test_artist_keywords_reach_the_artists(inputs):
    import matplotlib.colors
    chart = inputs["plot_chart"][1][0]
    ax = plots.plot_chart(chart, cmap="viridis", vmin=-0.5, vmax=2.0, alpha=0.7)
    mesh = ax.collections[0]
    assert mesh.get_cmap().name == "viridis" and mesh.get_alpha() == 0.7
    assert (mesh.norm.vmin, mesh.norm.vmax) == (-0.5, 2.0)
    norm = matplotlib.colors.Normalize(0.0, 3.0)
    ax = plots.plot_chart(chart, norm=norm, colorbar=False)
    assert ax.collections[0].norm is norm and len(ax.figure.axes) == 1
    run = inputs["runs"][0]
    axes = plots.plot_pitch_history(run, color="k", lw=0.5)
    assert axes.shape == (2, 2)
    for line in _lines(axes[0, 1]):
        assert line.get_color() == "k" and line.get_linewidth() == 0.5
    (line,) = [l for l in _lines(plots.plot_phase_plane(run, color="m")) if len(l.get_xdata()) > 1]
    assert line.get_color() == "m"
    (line,) = _lines(plots.plot_density_profiles(*inputs["plot_density_profiles"][1], ls="--"))
    assert line.get_linestyle() == "--"


def test_nothing_is_written_unless_asked(inputs, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    plots.plot_pitch_history(inputs["runs"][0])
    inputs["runs"][0].plot()
    assert list(tmp_path.iterdir()) == []


def test_the_linear_history_beyond_its_range_is_drawn_on_a_symlog_axis():
    # The DiPTE default: the forced linear response runs to 1e120 deg in 50 orbits.
    run = dipte.run_pitch(dipte.make_model(), orbits=50, points_per_orbit=100)
    assert np.max(np.abs(run.alpha_deg)) > 1e100
    axes = run.plot()
    for col in (0, 1):
        assert axes[0, col].get_yscale() == "symlog"
        assert axes[0, col].yaxis.get_transform().linthresh == plots.SMALL_ANGLE_DEG
    assert "beyond the linear model's range" in axes[0, 0].get_title()
    assert f"{np.max(np.abs(run.alpha_deg)):.4g} deg" in axes[0, 0].get_title()
    # Within its range (the paper's homogeneous model in still air: Hill stable, phi = 0.987):
    # linear axes, no such words.
    small = dipte.run_pitch(dipte.make_model(forcing="none", gravity_gradient=False, co_rotating=False), orbits=1,
                            points_per_orbit=50)
    assert np.max(np.abs(small.alpha_deg)) < plots.SMALL_ANGLE_DEG
    axes = small.plot()
    assert axes[0, 0].get_yscale() == "linear" and "beyond" not in axes[0, 0].get_title()


def test_the_history_simulate_nonlinear_returns_is_plotted():
    model = dipte.make_model()
    h = dipte.simulate_nonlinear(model, np.radians(2.0), 0.0, orbits=1, points_per_orbit=50)
    top, bottom = plots.plot_nonlinear_history(h, period=model.period)
    line = _lines(top, with_label=False)[0]
    np.testing.assert_array_equal(line.get_xdata(), h.time / model.period)
    np.testing.assert_array_equal(line.get_ydata(), np.degrees(h.alpha))
    assert bottom.get_xlabel() == "time since apogee [orbits]"
    top, bottom = plots.plot_nonlinear_history(h, color="k")  # no period: against time [s]
    line = _lines(top, with_label=False)[0]
    np.testing.assert_array_equal(line.get_xdata(), h.time)
    assert line.get_color() == "k" and bottom.get_xlabel() == "time since apogee t [s]"


def test_plot_methods_and_the_deprecated_names(inputs):
    run = inputs["runs"][0]
    nonlinear = dipte.nonlinear.nonlinear_run(dipte.ModelSpec(), orbits=1, points_per_orbit=50)
    top, bottom = nonlinear.plot(linear=run)
    np.testing.assert_array_equal(_lines(top)[0].get_ydata(), nonlinear.alpha_deg)
    assert nonlinear.numbers()["motion"] == nonlinear.history.motion
    with pytest.warns(DeprecationWarning, match=r"NonlinearRun.figures\(\) is deprecated"):
        assert nonlinear.figures() == nonlinear.numbers()
    fig = Figure()
    grid = fig.subplots(2, 2)
    assert run.plot(ax=grid) is not None and all(a.has_data() for a in grid.ravel())


def test_panel_pressure_into_a_users_3d_axes(inputs):
    fig = Figure()
    ax = fig.add_subplot(projection="3d")
    assert plots.plot_panel_pressure(inputs["panel"], 20.0, ax=ax, cmap="plasma") is ax
    assert ax.collections[0].get_cmap().name == "plasma"
    with pytest.raises(dipte.InputError, match="ax= must be a 3-D matplotlib Axes"):
        plots.plot_panel_pressure(inputs["panel"], 20.0, ax=Figure().subplots())
