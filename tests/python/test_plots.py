"""dipte.plots: every function draws into the caller's Axes (ax=) or a new Figure, returns
the Figure, and writes a file only when given a path."""
from __future__ import annotations

import numpy as np
import pytest
from matplotlib.figure import Figure

import dipte
from dipte import plots


@pytest.fixture(scope="module")
def inputs():
    orbit = dipte.Orbit.from_altitudes_km(700, 200)
    profile = dipte.DensityProfile.embedded("mean")
    model = dipte.make_model(orbit, profile)
    run = dipte.run_pitch(model, orbits=1, points_per_orbit=50, label="exact")
    chart = dipte.stability_chart([dipte.axis("cma", -3, -1, 4), dipte.axis("damping_sum", -20, -1, 3)])
    curve = ("C_ma [-]", np.linspace(-2, -1, 5), np.linspace(-1.5, 0.5, 5), -1.635)
    # name -> (function, arguments, number of panels)
    return {
        "plot_density_fit": (plots.plot_density_fit, (orbit, profile), dict(harmonics=5, samples=101), 2),
        "plot_pitch_history": (plots.plot_pitch_history, ([run],), dict(last_orbits=1), 4),
        "plot_phase_plane": (plots.plot_phase_plane, ([run],), {}, 1),
        "plot_moments": (plots.plot_moments, ([model],), dict(points=101), 3),
        "plot_chart": (plots.plot_chart, (chart,), dict(design_point=(-1.635, -10)), 1),
        "plot_density_profiles": (plots.plot_density_profiles, ({"mean": profile},), dict(orbit=orbit), 1),
        "plot_sensitivity": (plots.plot_sensitivity, ([curve, curve],), {}, 2),
    }


NAMES = ["plot_density_fit", "plot_pitch_history", "plot_phase_plane", "plot_moments", "plot_chart",
         "plot_density_profiles", "plot_sensitivity"]


@pytest.mark.parametrize("name", NAMES)
def test_draws_into_the_callers_axes_and_returns_their_figure(inputs, name, tmp_path):
    function, args, options, panels = inputs[name]
    fig = Figure()
    axes = fig.subplots(1, panels, squeeze=False).ravel()
    before = len(fig.axes)
    returned = function(*args, ax=axes if panels > 1 else axes[0], **options)
    assert returned is fig
    # Every given Axes holds something drawn (lines, meshes or patches), and nothing was written.
    for ax in axes:
        assert ax.has_data(), (name, ax)
    assert len(fig.axes) - before in ((1,) if name == "plot_chart" else (0,))  # the chart adds its colour bar
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", NAMES)
def test_new_figure_and_file(inputs, name, tmp_path):
    function, args, options, panels = inputs[name]
    fig = function(*args, **options)
    assert isinstance(fig, Figure)
    colour_bars = 1 if name == "plot_chart" else 0
    assert sum(ax.has_data() for ax in fig.axes) == panels + colour_bars
    path = tmp_path / f"{name}.png"
    assert function(*args, path, **options) is not fig  # a new figure per call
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
