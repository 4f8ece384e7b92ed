"""Figures in matplotlib's style (no pyplot: importing this module leaves the user's backend
alone, and no display is needed). Axes say units.

Every function draws into the caller's Axes when given `ax=` (one Axes, or as many as the
figure has panels, in reading order, e.g. a row of a user's `subplots` grid) or else into a
new matplotlib Figure, and returns what it drew into: the Axes, or for a figure of several
panels a NumPy array of them (shaped as `subplots(..., squeeze=True)` returns them; the
Figure is `.figure` of any). Keyword arguments beyond a function's own go to the artist that
draws the data (`plot`'s lines, the chart's `pcolormesh`: `cmap`, `norm`, `vmin`, `vmax`).
Nothing is written unless a path is given; then the figure is also written there atomically
(temporary file, then rename).
Legends sit beside the Axes, off the data (a saved figure is cropped to include them; in
your own figure, leave room on the right); curves that may coincide are drawn wide-solid
under narrow-dashed (curve_style)."""
from __future__ import annotations

import math
from pathlib import Path

import matplotlib.cm
import matplotlib.colors
import matplotlib.ticker
import numpy as np
from matplotlib.figure import Figure

from ._core import (
    DensityProfile, InputError, ModelSpec, Orbit, PeriodicSpline, PitchModel, fit_basis, held_out_times,
    parameter, sample_exact, sample_orbit, uncertain_parameter,
)
from ._files import atomic_target
from .chart import CLASS_NAMES
from .fit import PAPER_CHOICE
from .pitch import SMALL_ANGLE_DEG, HistoryViews
from .uq import wilson_interval


class _HistoryOnly(HistoryViews):
    """The views of a bare history (dipte.simulate_nonlinear's), against orbits when its orbit's
    period [s] is known, else against time [s]."""

    def __init__(self, history, period=None):
        self.history, self.period, self.label = history, period, "nonlinear"

    @property
    def orbits(self) -> np.ndarray:
        """Time since apogee in orbits [orbits], or in s without a period."""
        return self.history.time / (self.period or 1.0)

    @property
    def time_label(self) -> str:
        return "time since apogee [orbits]" if self.period else "time since apogee t [s]"

    def numbers(self) -> dict:
        h = self.history
        return {"motion": h.motion, "full_turns": int(h.full_turns), "max_abs_alpha_deg": math.degrees(h.max_abs_alpha),
                "moment_model": h.moment_model}


def axis_label(name: str) -> str:
    """'name: symbol [unit]' from the parameter registry.

    Other axes (Mathieu's a and q, a system's scale factors) by their name.

    Parameters
    ----------
    name : str
        The axis's parameter.

    Returns
    -------
    str
        The label.
    """
    try:
        p = parameter(name)
    except InputError:
        return name
    return f"{p.name}: {p.label}"


def save_figure(fig, path) -> Path:
    """Saves `fig` to `path` atomically (the format from the extension, 130 dpi).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or os.PathLike
        Where it is written.

    Returns
    -------
    pathlib.Path
        The path written.
    """
    with atomic_target(path) as tmp:
        fig.savefig(tmp, dpi=130, bbox_inches="tight", format=Path(path).suffix[1:] or "png")
    return Path(path)


def _finish(fig, path, axes=None):
    """The Axes drawn into (one, or an array squeezed as subplots squeezes it), after the
    figure is written to `path` when one is given. (Without `axes`: the figure, for a plot
    function not yet converted to returning its Axes.)"""
    if path is not None:
        save_figure(fig, path)
    if axes is None:
        return fig
    axes = np.asarray(axes, dtype=object)
    if axes.size == 1:
        return axes.flat[0]
    return axes.ravel() if 1 in axes.shape else axes


def _style(i: int, kwargs: dict) -> dict:
    """curve_style(i) with the caller's artist keywords over it."""
    return {**curve_style(i), **kwargs}


def _extent_note(ax, values, limit: float, what: str) -> bool:
    """A symlog axis (linear within +-limit) when `values` leave +-limit or overflow: the
    linear model's response then spans decades that a linear axis would flatten to a line
    at 0. Returns whether it did so."""
    v = np.asarray(values, dtype=float)
    finite = v[np.isfinite(v)]
    if finite.size == v.size and (finite.size == 0 or np.max(np.abs(finite)) <= limit):
        return False
    ax.set_yscale("symlog", linthresh=limit)
    ax.axhspan(-limit, limit, color="0.92", zorder=0, lw=0, label=what)
    return True


def _axes(ax, function: str, grid=(1, 1), figsize=(8, 6), **options):
    """(figure, Axes as an array of shape `grid`): the caller's `ax` (one Axes or a sequence of
    as many as the grid has, in reading order, all on one figure), or a new Figure's subplots
    (not pyplot's: no global state, no backend)."""
    if ax is None:
        fig = Figure(figsize=figsize)
        return fig, np.asarray(fig.subplots(*grid, squeeze=False, **options))
    axes = np.asarray(ax, dtype=object).ravel()
    n = grid[0] * grid[1]
    if axes.size != n or not all(hasattr(a, "figure") for a in axes):
        raise InputError(f"{function}: ax= must be {n} matplotlib Axes for this figure's panels "
                         f"({grid[0]} x {grid[1]}), got {axes.size} object(s) of type "
                         f"{sorted({type(a).__name__ for a in axes})}")
    figures = {id(a.figure) for a in axes}
    if len(figures) != 1:
        raise InputError(f"{function}: the {n} Axes given as ax= must belong to one figure, "
                         f"they belong to {len(figures)}")
    return axes[0].figure, axes.reshape(grid)



# Line styles for curves that may coincide (exact and fit, forced and homogeneous): the first
# wide and solid, each later one narrower, broken and drawn above it, so that every curve
# shows where they lie on each other.
_CURVE_STYLES = (dict(ls="-", lw=2.4), dict(ls="--", lw=1.4), dict(ls=":", lw=1.6), dict(ls="-.", lw=1.0))


def curve_style(i: int) -> dict:
    """Line style, width and drawing order of the i-th of several curves that may coincide.

    Parameters
    ----------
    i : int
        The curve's index [-].

    Returns
    -------
    dict
        Keywords for matplotlib's plot.
    """
    return {**_CURVE_STYLES[i % len(_CURVE_STYLES)], "zorder": 2 + i}


def legend_outside(ax, **options):
    """The Axes' legend to the right of its frame, off the data.

    Saved figures are cropped to their content, legend included.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The Axes.
    **options
        To matplotlib's legend (fontsize default 8).

    Returns
    -------
    matplotlib.legend.Legend
        The legend.
    """
    return ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                     fontsize=options.pop("fontsize", 8), **options)


class SignedLogNorm(matplotlib.colors.Normalize):
    """Colours for a quantity of either sign spanning many decades.

    0 white (the colour map's middle), +-`linthresh` to +-`limit` on a logarithmic scale each
    side, linear in between, and the same colour for the same |value| above and below 0
    whatever vmin and vmax are (so that a chart with no damped cell shows no blue).

    Parameters
    ----------
    linthresh : float
        Where the logarithmic scale starts [the quantity's unit].
    limit : float
        Where it ends [the quantity's unit].
    vmin, vmax : float
        Bound the colour bar.
    """

    def __init__(self, linthresh: float, limit: float, vmin: float, vmax: float):
        super().__init__(vmin=vmin, vmax=vmax)
        self.linthresh, self.limit = float(linthresh), float(limit)

    def _u(self, x):
        x = np.asarray(x, dtype=float)
        a = np.abs(x) / self.linthresh
        return np.sign(x) * np.where(a <= 1, a, 1 + np.log10(np.maximum(a, 1)))

    def __call__(self, value, clip=None):
        top = float(self._u(self.limit))
        u = np.clip(self._u(np.ma.getdata(value)), -top, top)
        return np.ma.masked_invalid(0.5 + 0.5 * u / top)

    def inverse(self, value):
        """The values of the quantity whose colours are `value` (matplotlib's Normalize.inverse).

        Parameters
        ----------
        value : array_like
            Normalized colours, 0 to 1.

        Returns
        -------
        numpy.ndarray
            The quantity's values.
        """
        top = float(self._u(self.limit))
        u = (2 * np.asarray(value, dtype=float) - 1) * top
        a = np.abs(u)
        return np.sign(u) * self.linthresh * np.where(a <= 1, a, 10 ** (a - 1))


def _signed_decade_ticks(vmin: float, vmax: float, linthresh: float, most: int = 6) -> list:
    """0 and +-10^k between linthresh and the range's ends (every other decade when there
    are many), within [vmin, vmax]."""
    def side(end):
        if end <= linthresh:
            return []
        k = np.arange(math.ceil(math.log10(linthresh)), math.floor(math.log10(end)) + 1)
        step = max(1, math.ceil(len(k) / most))
        return [10.0 ** j for j in k[::-1][::step][::-1]]
    ticks = [-t for t in side(-vmin)][::-1] + ([0.0] if vmin <= 0 <= vmax else []) + side(vmax)
    return ticks


def _power_label(x, _pos=None) -> str:
    if x == 0:
        return "0"
    return f"${'-' if x < 0 else ''}10^{{{int(round(math.log10(abs(x))))}}}$"


def plot_density_fit(orbit: Orbit, profile: DensityProfile, path=None,
                     harmonics: int = 20, samples: int = ModelSpec().fit_samples, *, ax=None, **kwargs):
    """The paper's density figure, done right, on a log axis.

    Samples, periodic spline, the default elliptic fit (sncn, periodic, log, best m) and the
    paper's sn fit, with relative errors at the held-out midpoints below.

    Parameters
    ----------
    orbit : Orbit
        The orbit.
    profile : DensityProfile
        The density profile.
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    harmonics : int
        Harmonics of the fits [-].
    samples : int
        Samples over one orbit [-].
    ax : sequence of matplotlib.axes.Axes, optional
        The two Axes, top and bottom drawn into, in reading order (default: a new Figure's).
    **kwargs
        To every line (matplotlib's plot).

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> orbit = dipte.Orbit.from_altitudes_km(700, 200)
    >>> profile = dipte.orbit.DensityProfile.embedded("mean")
    >>> top, bottom = plots.plot_density_fit(orbit, profile)
    """
    T = orbit.period
    data = sample_orbit(orbit, profile, samples)
    fine = np.linspace(0, T, 4001)
    mid_t = held_out_times(T, samples)
    mid = sample_exact(orbit, profile, mid_t).density
    spline = PeriodicSpline(data.time, data.density, T, "log")
    best = fit_basis(data.time, data.density, T, harmonics=harmonics)
    paper = fit_basis(data.time, data.density, T, harmonics=harmonics, **PAPER_CHOICE)

    fig, axes = _axes(ax, "plot_density_fit", (2, 1), figsize=(8, 7), sharex=True,
                      gridspec_kw=dict(height_ratios=[3, 2]))
    top, bottom = axes[:, 0]
    t_min = fine / 60
    top.semilogy(data.time / 60, data.density, ".", ms=3, color="0.3", label=f"samples (N = {samples})")
    top.semilogy(t_min, spline.values(fine), **_style(0, kwargs), label="periodic cubic spline (log rho)")
    top.semilogy(t_min, best.series.values(fine), **_style(1, kwargs),
                 label=f"sncn, H = {harmonics}, m = {best.series.m:.4f} (dipte default)")
    paper_values = paper.series.values(fine)
    top.semilogy(t_min, np.where(paper_values > 0, paper_values, np.nan), **_style(2, kwargs),
                 label=f"sn, H = {harmonics}, m = 0.19404, paper scaling (paper)")
    top.set_ylabel("density rho [kg/m^3]")
    top.set_title(f"Density over one orbit ({orbit.apogee_altitude / 1e3:g} km x "
                  f"{orbit.perigee_altitude / 1e3:g} km, {profile.source}); t = 0 at apogee")
    legend_outside(top)
    top.grid(True, which="both", alpha=0.3)

    for i, (label, values) in enumerate([("spline", spline.values(mid_t)),
                                         ("sncn (default)", best.series.values(mid_t)),
                                         ("sn (paper)", paper.series.values(mid_t))]):
        bottom.semilogy(mid_t / 60, np.abs(values - mid) / mid, **_style(i, kwargs), label=label)
    bottom.set_xlabel("time since apogee t [min]")
    bottom.set_ylabel("|relative error| at held-out midpoints [-]")
    bottom.grid(True, which="both", alpha=0.3)
    legend_outside(bottom)
    return _finish(fig, path, axes)


def plot_pitch_history(runs, path=None, last_orbits: int = 5, *, ax=None, **kwargs):
    """Pitch angle [deg] and rate [deg/s], whole run and tail: the paper's pitch-history figures.

    Over the whole run (left) and the last `last_orbits` orbits (right), one line per run.
    Where an angle leaves the linear model's range (|alpha| > 10 deg, SMALL_ANGLE_DEG) or
    overflows, its row is drawn on a symlog axis (linear within +-10 deg, that range shaded) and
    the title says so.

    Parameters
    ----------
    runs : PitchRun or list of PitchRun
        The runs drawn.
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    last_orbits : int
        Orbits in the right-hand column [-].
    ax : sequence of matplotlib.axes.Axes, optional
        The four Axes (angle and rate rows, whole-run and tail columns) drawn into, in
        reading order (default: a new Figure's).
    **kwargs
        To every line (matplotlib's plot).

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> run = dipte.run_pitch(dipte.make_model(), orbits=5, points_per_orbit=50)
    >>> axes = plots.plot_pitch_history(run, last_orbits=2)
    """
    if isinstance(runs, HistoryViews):
        runs = [runs]
    fig, axes = _axes(ax, "plot_pitch_history", (2, 2), figsize=(12, 6.5), sharex="col")
    for i, run in enumerate(runs):
        x = run.orbits
        tail = x >= x[-1] - last_orbits
        style = _style(i, kwargs)
        for row, y in enumerate((run.alpha_deg, run.alpha_rate_deg_s)):
            axes[row, 0].plot(x, y, **{**style, "lw": 0.6 * style["lw"]}, label=run.label)
            axes[row, 1].plot(x[tail], y[tail], **style, label=run.label)
    beyond = False
    for col in (0, 1):
        beyond |= _extent_note(axes[0, col], np.concatenate([r.alpha_deg for r in runs]), SMALL_ANGLE_DEG,
                               f"the linear model's range (+-{SMALL_ANGLE_DEG:g} deg)")
        rates = np.concatenate([r.alpha_rate_deg_s for r in runs])
        small = np.concatenate([np.abs(r.alpha_deg) <= SMALL_ANGLE_DEG for r in runs])
        if beyond and np.any(small):
            # The rate's linear range: what it reaches while the angle is within the linear model's.
            limit = float(np.max(np.abs(rates[small]), initial=0.0)) or 1.0
            if not np.all(np.abs(rates[np.isfinite(rates)]) <= limit):
                axes[1, col].set_yscale("symlog", linthresh=limit)
    first = runs[0]
    limit = np.degrees(first.summary.pointing_limit)
    for col in (0, 1):
        axes[0, col].axhline(limit, color="k", ls=":", lw=0.8)
        axes[0, col].axhline(-limit, color="k", ls=":", lw=0.8)
        axes[0, col].set_ylabel("angle of attack alpha [deg]")
        axes[1, col].set_ylabel("pitch rate alpha' [deg/s]")
        axes[1, col].set_xlabel("time since apogee [orbits]")
        for row in (0, 1):
            axes[row, col].grid(True, alpha=0.3)
    peak = max(float(np.max(np.abs(r.alpha_deg))) for r in runs)
    out = (f"; beyond the linear model's range: max |alpha| {peak:.4g} deg, symlog axis" if beyond else "")
    axes[0, 0].set_title(f"Pitch history over {first.orbits[-1]:g} orbits "
                         f"(dotted: pointing limit +-{limit:g} deg{out})", fontsize=9 if beyond else None)
    axes[0, 1].set_title(f"Last {last_orbits} orbits (perigee at half orbits)")
    if any(r.label for r in runs):
        legend_outside(axes[0, 1])
    return _finish(fig, path, axes)


def plot_phase_plane(runs, path=None, *, ax=None, **kwargs):
    """alpha' [deg/s] against alpha [deg]: the paper's phase-plane figure.

    Parameters
    ----------
    runs : PitchRun or list of PitchRun
        The runs drawn.
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    ax : matplotlib.axes.Axes, optional
        The Axes drawn into (default: a new Figure's).
    **kwargs
        To every run's line.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes drawn into (the Figure is its `.figure`).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> run = dipte.run_pitch(dipte.make_model(), orbits=5, points_per_orbit=50)
    >>> ax = plots.plot_phase_plane([run])
    """
    if isinstance(runs, HistoryViews):
        runs = [runs]
    fig, axes = _axes(ax, "plot_phase_plane", figsize=(6.5, 6))
    ax = axes[0, 0]
    starts = []
    for i, run in enumerate(runs):
        style = _style(i, kwargs)
        # Markers along each curve (a different one per run) tell the curves apart where
        # they lie on each other.
        ax.plot(run.alpha_deg, run.alpha_rate_deg_s, **{**style, "lw": 0.5 * style["lw"]},
                marker="osD^v"[i % 5], ms=3.5 - 0.5 * (i % 3), markevery=max(1, len(run.alpha_deg) // 40),
                mfc="none", label=run.label)
        start = (float(run.alpha_deg[0]), float(run.alpha_rate_deg_s[0]))
        if start not in starts:
            starts.append(start)
    for a0, r0 in starts:
        ax.plot(a0, r0, "*", ms=12, mfc="gold", mec="k", zorder=10,
                label="initial state (apogee)" if (a0, r0) == starts[0] else None)
    ax.set_xlabel("angle of attack alpha [deg]")
    ax.set_ylabel("pitch rate alpha' [deg/s]")
    ax.set_title("Phase plane (star: initial state at apogee)")
    ax.grid(True, alpha=0.3)
    legend_outside(ax)
    return _finish(fig, path, axes)


def plot_moments(models, path=None, labels=None, points: int = 2001, *, ax=None, **kwargs):
    """M_q, M_adot [1/s] and M_a [1/s^2] over one orbit for each model: the paper's moments figure.

    E.g. the exact and fit coefficient sources side by side.

    Parameters
    ----------
    models : list of PitchModel
        The models drawn.
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    labels : list of str, optional
        One legend entry per model.
    points : int
        Samples over the orbit [-].
    ax : sequence of matplotlib.axes.Axes, optional
        The three Axes drawn into, in reading order (default: a new Figure's).
    **kwargs
        To every line.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> axes = plots.plot_moments([dipte.make_model(), dipte.make_model(source="fit")], labels=["exact", "fit"])
    """
    if isinstance(models, PitchModel):
        models = [models]
    labels = labels or [m.source.name for m in models]
    fig, axes = _axes(ax, "plot_moments", (3, 1), figsize=(8, 8), sharex=True)
    grid, axes = axes, axes[:, 0]
    curves = []  # (time [min], (M_q, M_adot, M_alpha)) per model
    for model in models:
        t = np.linspace(0, model.period, points)
        c = model.at_times(t)
        curves.append((t / 60, (c.pitch_rate_moment, c.alpha_rate_moment, c.alpha_moment)))
    names = ("M_q [1/s]", "M_adot [1/s]", "M_alpha [1/s^2]")
    for k, (ax, name) in enumerate(zip(axes, names)):
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
        if all(not np.any(values[k]) for _, values in curves):
            # An identically zero derivative is said, not drawn as if it carried data.
            ax.text(0.5, 0.5, f"{name.split()[0]} = 0 over the whole orbit for every model shown\n"
                    "(C_madot = 0, as in free-molecular flow: M_adot = A s C_madot rho v)",
                    transform=ax.transAxes, ha="center", va="center", fontsize=9)
            ax.set_yticks([])
            ax.set_xlim(0, max(t[-1] for t, _ in curves))
            continue
        for i, ((t, values), label) in enumerate(zip(curves, labels)):
            ax.plot(t, values[k], **_style(i, kwargs), label=label)
    axes[0].set_title("Aerodynamic moment derivatives over one orbit (t = 0 at apogee)")
    legend_outside(axes[0])
    axes[-1].set_xlabel("time since apogee t [min]")
    return _finish(fig, path, grid)


def plot_chart(chart, path=None, x: str = None, y: str = None, design_point=None, title: str = None,
               *, ax=None, cmap="RdBu_r", norm=None, vmin=None, vmax=None, colorbar: bool = True, **kwargs):
    """A 2-D stability chart: the relative amplitude change per orbit, max |lambda_D| - 1 [-].

    (< 0: asymptotically stable, blue; > 0: growing, red; colour bar ticks are values of it),
    the Hill boundary |phi| = 1 (black), Lyapunov's sufficient region (hatched, white outline),
    the design point (star, its legend beside the chart) and, from the rotation number rho, the
    bands narrower than a cell: the shared edge of two adjacent cells with a stable band between
    them (magenta: e.g. both unstable with different integers rho) or only an instability
    interval (orange, dashed), which |phi| = 1 between cells cannot show.

    Parameters
    ----------
    chart : Chart
        A chart of two axes.
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    x, y : str, optional
        The axes drawn across and up (default the chart's first and second).
    design_point : tuple of float, optional
        (x, y) of the star [the axes' units].
    title : str, optional
        The title.
    ax : matplotlib.axes.Axes, optional
        The Axes drawn into (default: a new Figure's).
    cmap, norm, vmin, vmax
        To the colour mesh (matplotlib's pcolormesh); by default the colours are logarithmic each
        side of 0 (SignedLogNorm) over the chart's range, which vmin and vmax narrow or widen.
    colorbar : bool
        False leaves the colour bar out (e.g. to share one between several charts: the mesh is
        `ax.collections[0]`).
    **kwargs
        To the colour mesh.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes drawn into (the Figure is its `.figure`).

    Raises
    ------
    ValueError
        Where the chart has not two axes.

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> chart = dipte.stability_chart([dipte.axis("cma", -3, -1, 21), dipte.axis("damping_sum", -20, -1, 11)])
    >>> ax = plots.plot_chart(chart, design_point=(-1.635, -10), path="chart.png")
    """
    names = list(chart.axes)
    if len(names) != 2:
        raise ValueError(f"plot_chart needs a 2-D chart, got axes {names}")
    x = x or names[0]
    y = y or names[1]
    Z = {k: getattr(chart, k) for k in ("phi", "damped_spectral_radius", "lyapunov")}
    if names.index(x) == 0:  # arrays are [y, x] for pcolormesh
        Z = {k: v.T for k, v in Z.items()}
    X, Y = chart.axes[x], chart.axes[y]
    change = Z["damped_spectral_radius"] - 1.0  # [-] per orbit, >= -1
    finite = change[np.isfinite(change)]
    # Damping per orbit is tiny (1e-6) beside parametric growth (1e+2): logarithmic each side
    # of 0 shows both, blue for damped and red for growing; within +-1e-8 (the engine's
    # accuracy on |lambda_D|) the scale is linear.
    linthresh = 1e-8
    low = min(-linthresh, float(finite.min(initial=0.0)))
    high = max(linthresh, float(finite.max(initial=0.0)))
    own_norm = norm is None
    if own_norm:
        low = low if vmin is None else float(vmin)
        high = high if vmax is None else float(vmax)
        norm = SignedLogNorm(linthresh, max(-low, high), vmin=low, vmax=high)
        vmin = vmax = None  # in the norm (matplotlib refuses both)
    fig, axes = _axes(ax, "plot_chart", figsize=(8, 6))
    ax = axes[0, 0]
    mesh = ax.pcolormesh(X, Y, change, **{"shading": "nearest", **kwargs}, cmap=cmap, norm=norm, vmin=vmin, vmax=vmax)
    label = "max |lambda_D| - 1 [-]: amplitude change per orbit"
    if colorbar and own_norm:
        # The bar spans the chart's values only (the norm's colours stay symmetric about 0).
        edges = norm.inverse(np.linspace(float(norm(low)), float(norm(high)), 257))
        bar = fig.colorbar(mesh, ax=ax, boundaries=edges, label=f"{label} (< 0: damped; log scale each side of 0)")
        bar.set_ticks(_signed_decade_ticks(low, high, linthresh))
        bar.ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(_power_label))
        bar.ax.yaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    elif colorbar:
        fig.colorbar(mesh, ax=ax, label=label)
    absphi = np.abs(Z["phi"])
    if np.nanmin(absphi) < 1 < np.nanmax(absphi):
        ax.contour(X, Y, absphi, levels=[1.0], colors="k", linewidths=1.0)
    if Z["lyapunov"].any():
        ax.contourf(X, Y, Z["lyapunov"].astype(float), levels=[0.5, 1.5], colors="none", hatches=["//"])
        ax.contour(X, Y, Z["lyapunov"].astype(float), levels=[0.5], colors="w", linewidths=1.2)
    hidden = _hidden_band_edges(ax, chart, x, y)
    if design_point is not None:
        # Above the band edges, which may cover whole columns where the bands are narrower than a cell.
        ax.plot(design_point[0], design_point[1], "*", ms=14, mfc="gold", mec="k", label="design point", zorder=10)
    entries = len(hidden) + (design_point is not None)
    if entries:  # below the axis label, one entry a row, clear of the title and the colour bar
        ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.12), borderaxespad=0.0, fontsize=8, ncols=1)
    ax.set_xlabel(axis_label(x))
    ax.set_ylabel(axis_label(y))
    ax.set_title(title or f"Stability chart ({chart.cells} cells; black: |phi| = 1, hatched: Lyapunov"
                 + ("; magenta: stable band between cells" if "stable" in hidden else "") + ")",
                 pad=6.0)
    return _finish(fig, path, axes)


def _cell_edges(values) -> np.ndarray:
    """The edges of cells centred on `values` (as pcolormesh's nearest shading draws them)."""
    v = np.asarray(values, dtype=float)
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


def _hidden_band_edges(ax, chart, x: str, y: str) -> list:
    """Segments on the shared edge of every adjacent pair of cells whose rho bands differ by
    more than one (docs/charts.md, "Bands between cells"): |phi| = 1 drawn between them shows
    one boundary at most. Magenta: a stable band lies between the cells (e.g. both unstable
    with different integers rho); orange, dashed: only an instability interval does (both
    stable, in bands two apart). Returns which kinds were drawn ('stable', 'unstable')."""
    from matplotlib.collections import LineCollection
    X, Y = np.asarray(chart.axes[x], dtype=float), np.asarray(chart.axes[y], dtype=float)
    ex, ey = _cell_edges(X), _cell_edges(Y)
    kinds = {"stable": [], "unstable": []}
    for name in (x, y):
        k = chart.axis_index(name)
        _, first, second = chart._pair_bands(k)
        counts = chart.hidden_band_counts(k)
        wide = (np.abs(first - second) > 1) & (first >= 0) & (second >= 0)
        for kind, mask in (("stable", counts > 0), ("unstable", wide & (counts == 0))):
            for cell in np.argwhere(mask):
                i, j = (cell[0], cell[1]) if list(chart.axes).index(x) == 0 else (cell[1], cell[0])  # x, y indices
                if name == x:
                    kinds[kind].append([(0.5 * (X[i] + X[i + 1]), ey[j]), (0.5 * (X[i] + X[i + 1]), ey[j + 1])])
                else:
                    kinds[kind].append([(ex[i], 0.5 * (Y[j] + Y[j + 1])), (ex[i + 1], 0.5 * (Y[j] + Y[j + 1]))])
    # Thin: where the bands are narrower than a cell the edges fill whole regions, and the
    # colours below must still show.
    styles = {"stable": dict(colors="m", linewidths=0.8, label="stable band between two cells (rho's integer changes)"),
              "unstable": dict(colors="darkorange", linewidths=0.6, linestyles="--",
                               label="instability interval between two stable cells")}
    for kind, segments in kinds.items():
        if segments:
            ax.add_collection(LineCollection(segments, zorder=4, **styles[kind]))
    return [kind for kind, segments in kinds.items() if segments]


def plot_density_profiles(profiles, path=None, orbit=None, *, ax=None, **kwargs):
    """Density [kg/m^3] against altitude [km] for each profile.

    With the orbit's altitude range shaded: the atmosphere the vehicle flies through.

    Parameters
    ----------
    profiles : dict
        name -> DensityProfile.
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    orbit : Orbit, optional
        The orbit whose altitude range is shaded.
    ax : matplotlib.axes.Axes, optional
        The Axes drawn into (default: a new Figure's).
    **kwargs
        To every profile's line.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes drawn into (the Figure is its `.figure`).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> orbit = dipte.Orbit.from_altitudes_km(700, 200)
    >>> profile = dipte.orbit.DensityProfile.embedded("mean")
    >>> profiles = {name: dipte.orbit.DensityProfile.embedded(name) for name in ("low", "mean", "high")}
    >>> ax = plots.plot_density_profiles(profiles, orbit=orbit)
    """
    fig, axes = _axes(ax, "plot_density_profiles", figsize=(7, 5))
    ax = axes[0, 0]
    for name, p in profiles.items():
        h = np.asarray(p.altitudes) / 1e3
        ax.semilogx(p.densities, h, **{"lw": 1.2, **kwargs}, label=f"{name} ({p.source})")
    if orbit is not None:
        ax.axhspan(orbit.perigee_altitude / 1e3, orbit.apogee_altitude / 1e3, color="0.9", zorder=0,
                   label="orbit altitudes")
    ax.set_xlabel("density rho [kg/m^3]")
    ax.set_ylabel("altitude [km]")
    ax.set_title("Density profiles (NRLMSISE-00, log rho interpolated by PCHIP)")
    ax.grid(True, which="both", alpha=0.3)
    legend_outside(ax)
    return _finish(fig, path, axes)


def plot_sensitivity(curves, path=None, *, ax=None, **kwargs):
    """phi against each parameter, with the stability boundaries |phi| = 1.

    One panel per curve.

    Parameters
    ----------
    curves : list of tuple
        (label, x, phi, design x) per panel.
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    ax : sequence of matplotlib.axes.Axes, optional
        The one Axes per curve drawn into, in reading order (default: a new Figure's).
    **kwargs
        To each curve's line.

    Returns
    -------
    matplotlib.axes.Axes or numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into: one for one curve (the Figure is `.figure` of any).

    Examples
    --------
    >>> import numpy as np
    >>> from dipte import plots
    >>> curve = ("C_ma [-]", np.linspace(-2, -1, 5), np.linspace(-1.5, 0.5, 5), -1.635)
    >>> ax = plots.plot_sensitivity([curve])
    """
    own = ax is None
    fig, axes = _axes(ax, "plot_sensitivity", (1, len(curves)), figsize=(5 * len(curves), 4))
    for ax, (label, x, phi, design) in zip(axes[0], curves):
        x, phi = np.asarray(x, dtype=float), np.asarray(phi, dtype=float)
        ax.plot(x, phi, **{"lw": 1.2, **kwargs})
        ax.axhline(1, color="k", ls=":", lw=0.8)
        ax.axhline(-1, color="k", ls=":", lw=0.8)
        ax.axvline(design, color="goldenrod", lw=1.0, label="design point")
        ax.set_xlabel(label)
        ax.set_ylabel("phi = tr(Phi_H)/2 [-] (stable: |phi| < 1)")
        ax.set_ylim(max(-3, np.nanmin(phi) - 0.2), min(3, np.nanmax(phi) + 0.2))
        ax.grid(True, alpha=0.3)
    legend_outside(axes[0][-1])
    if own:  # the caller's figure keeps its own title
        fig.suptitle("Sensitivity of the design point")
    return _finish(fig, path, axes)


def uq_label(name: str) -> str:
    """'name: symbol [unit]' of an uncertain input (a registry parameter or f107).

    Parameters
    ----------
    name : str
        The input's name.

    Returns
    -------
    str
        The label.
    """
    for family in ("dipte", "mathieu"):
        try:
            p = uncertain_parameter(name, family)
        except InputError:
            continue
        return f"{p.name}: {p.label}"
    return name


# Colour, label and line style (dashed for the second: the two often coincide).
_OUTCOME_STYLE = {"hill_stable": ("C0", "P(Hill stable)", "-"),
                  "asymptotically_stable": ("C3", "P(asymptotically stable)", "--")}


def plot_uq_convergence(result, path=None, *, ax=None, **kwargs):
    """A probability run's convergence record.

    Each probability with its interval against the number of samples (top), and the
    interval's width with an N^-1/2 line (bottom).

    Parameters
    ----------
    result : UqResult
        The probability run (dipte.uq.probability_of_stability).
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    ax : sequence of matplotlib.axes.Axes, optional
        The two Axes, top and bottom drawn into, in reading order (default: a new Figure's).
    **kwargs
        To the estimates' and the widths' lines.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> from dipte import plots, uq
    >>> result = uq.probability_of_stability(
    ...     [uq.distribution("a", "uniform", family="mathieu", low=0.0, high=4.0),
    ...      uq.distribution("q", "uniform", family="mathieu", low=0.0, high=2.0)],
    ...     family="mathieu", samples=256, seed=3, indices=False)
    >>> top, bottom = plots.plot_uq_convergence(result)
    """
    summary = result.summary if hasattr(result, "summary") else result
    rows = summary["convergence"]
    n = np.array([r["samples"] for r in rows], dtype=float)
    fig, axes = _axes(ax, "plot_uq_convergence", (2, 1), figsize=(7, 7), sharex=True)
    top, bottom = axes[0, 0], axes[1, 0]
    for key, (color, label, style) in _OUTCOME_STYLE.items():
        est, lo, hi = (np.array([r[key][i] for r in rows], dtype=float) for i in range(3))
        top.semilogx(n, est, "o" + style, **{"color": color, "ms": 3, **kwargs}, label=label)
        top.fill_between(n, lo, hi, color=color, alpha=0.2, lw=0)
        width = hi - lo
        ok = width > 0
        if ok.any():
            bottom.loglog(n[ok], width[ok], "o" + style, **{"color": color, "ms": 3, **kwargs},
                          label=f"{label}: interval width")
    widths = [r["hill_stable"][2] - r["hill_stable"][1] for r in rows]
    if widths[0] > 0:
        bottom.loglog(n, widths[0] * np.sqrt(n[0] / n), ":", color="0.4", label="N^-1/2 (Monte Carlo rate)")
    top.set_ylabel(f"probability [-], {100 * summary['confidence']:g} % interval")
    top.set_title(f"{summary['method']} sampling, seed {summary['seed']}")
    legend_outside(top)
    bottom.set_xlabel("samples N [-]")
    bottom.set_ylabel("interval width [-]")
    legend_outside(bottom)
    return _finish(fig, path, axes)


def plot_uq_inputs(result, path=None, bins: int = 12, *, ax=None, **kwargs):
    """P(Hill stable) and P(asymptotically stable) against each uncertain input.

    The probability samples binned by that input's quantiles, each bin's share with its Wilson
    interval (the other inputs averaged over their distributions).

    Parameters
    ----------
    result : UqResult
        The probability run (dipte.uq.probability_of_stability).
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    bins : int
        Bins per input [-].
    ax : sequence of matplotlib.axes.Axes, optional
        The one Axes per panel (up to 3 per row) drawn into, in reading order (default: a
        new Figure's).
    **kwargs
        To every errorbar.

    Returns
    -------
    matplotlib.axes.Axes or numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> from dipte import plots, uq
    >>> result = uq.probability_of_stability(
    ...     [uq.distribution("a", "uniform", family="mathieu", low=0.0, high=4.0),
    ...      uq.distribution("q", "uniform", family="mathieu", low=0.0, high=2.0)],
    ...     family="mathieu", samples=256, seed=3, indices=False)
    >>> axes = plots.plot_uq_inputs(result, bins=8)
    """
    samples = result.samples
    confidence = result.summary["confidence"]
    d = len(result.names)
    cols = min(d, 3)
    rows = (d + cols - 1) // cols
    own = ax is None
    fig, axes = _axes(ax, "plot_uq_inputs", (rows, cols), figsize=(4.2 * cols, 3.4 * rows))
    for j, name in enumerate(result.names):
        ax = axes[j // cols][j % cols]
        x = samples[:, j]
        edges = np.unique(np.quantile(x, np.linspace(0, 1, bins + 1)))
        which = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, len(edges) - 2)
        centres = 0.5 * (edges[:-1] + edges[1:])
        for key, (color, label, style) in _OUTCOME_STYLE.items():
            y = result.outcome(key)
            est, lo, hi = [], [], []
            for b in range(len(edges) - 1):
                inside = which == b
                k, m = int(y[inside].sum()), int(inside.sum())
                if m == 0:
                    est.append(np.nan), lo.append(np.nan), hi.append(np.nan)
                    continue
                low, high = wilson_interval(k, m, confidence)
                # Wilson's bounds hold the share k/m between them; at k = 0 or k = m they
                # meet it up to rounding (3e-18), which errorbar refuses as a negative length.
                est.append(k / m), lo.append(max(0.0, k / m - low)), hi.append(max(0.0, high - k / m))
            ax.errorbar(centres, est, yerr=[lo, hi], fmt="o" + style, **{"ms": 3, "color": color, "capsize": 2,
                                                                         **kwargs}, label=label)
        ax.set_xlabel(uq_label(name))
        ax.set_ylabel("probability [-]")
        ax.set_ylim(-0.03, 1.03)
    for j in range(d, rows * cols):
        axes[j // cols][j % cols].set_visible(False)
    legend_outside(axes[0][cols - 1], fontsize=7)
    if own:  # the caller's figure keeps its own title
        fig.suptitle(f"probability against each input ({len(samples)} samples, {bins} quantile bins)")
    return _finish(fig, path, axes)


def plot_aero_curve(database, path=None, title: str = None, *, ax=None, **kwargs):
    """C_m (top), C_D and C_L (bottom) of an aerodynamic database over alpha [deg].

    The trims marked (filled: stable, open: unstable) and C_ma at alpha = 0 in the title (docs/aero.md).

    Parameters
    ----------
    database : AeroDatabase
        The database (dipte.aero.aero_database).
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    title : str, optional
        The title.
    ax : sequence of matplotlib.axes.Axes, optional
        The two Axes, top and bottom drawn into, in reading order (default: a new Figure's).
    **kwargs
        To the C_m, C_D and C_L lines.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> from dipte import aero, plots
    >>> db = aero.aero_database(aero.load_vehicle("data/vehicle_3u_rear_panels.toml"))
    >>> top, bottom = plots.plot_aero_curve(db)
    """
    fig, axes = _axes(ax, "plot_aero_curve", (2, 1), figsize=(8, 7), sharex=True)
    top, bottom = axes[0, 0], axes[1, 0]
    a = database.alpha_deg
    top.plot(a, database.moment, "-", **{"lw": 1.2, "color": "C0", **kwargs}, label="C_m")
    top.axhline(0, color="0.5", lw=0.6)
    for t in database.trims:
        top.plot(t["alpha_deg"], 0, "o", ms=7, mec="k", mfc="k" if t["stable"] else "w",
                 label=None)
    top.set_ylabel("pitch moment C_m [-]")
    top.grid(True, alpha=0.3)
    cma = database.cma
    inputs = database.inputs
    top.set_title(title or (f"Free-molecular coefficients, s = {inputs.get('speed_ratio', float('nan')):.2f}, "
                            f"{inputs.get('gas_surface_model', '')}; C_ma(0) = {cma:.4g} /rad "
                            "(dots: trims, filled = stable)"), fontsize=9)
    bottom.plot(a, database.drag, "-", **{"lw": 1.2, **kwargs}, label="C_D")
    bottom.plot(a, database.lift, "--", **{"lw": 1.2, **kwargs}, label="C_L")
    bottom.set_ylabel("force coefficients [-]")
    bottom.set_xlabel("angle of attack alpha [deg]")
    bottom.grid(True, alpha=0.3)
    legend_outside(bottom)
    bottom.set_xlim(a[0], a[-1])
    return _finish(fig, path, axes)


def plot_panel_pressure(panel_aero, alpha_deg: float, path=None, *, ax=None, cmap="viridis", norm=None,
                        vmin=None, vmax=None, **kwargs):
    """The vehicle's triangles coloured by the pressure coefficient C_p [-] at alpha [deg].

    Shadowed panels grey, the flow arrow drawn towards the vehicle, in body axes [m]. A 3-D
    view.

    Parameters
    ----------
    panel_aero : PanelAero
        The vehicle's panels (dipte.aero.make_panel_aero).
    alpha_deg : float
        The angle of attack [deg].
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D, optional
        A 3-D Axes (`subplots(subplot_kw=dict(projection="3d"))`; default: a new Figure's).
    cmap, norm, vmin, vmax
        To the panels' Poly3DCollection; norm by default 0 to max C_p, which vmin and vmax change.
    **kwargs
        To the panels' Poly3DCollection.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes drawn into (the Figure is its `.figure`).

    Examples
    --------
    >>> from dipte import aero, plots
    >>> vehicle = aero.load_vehicle("data/vehicle_3u_rear_panels.toml")
    >>> ax = plots.plot_panel_pressure(aero.make_panel_aero(vehicle), 20.0)
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    alpha = np.radians(alpha_deg)
    mesh = panel_aero.mesh
    vertices, triangles = np.asarray(mesh.vertices), np.asarray(mesh.triangles)
    cp = np.asarray(panel_aero.pressure(alpha))
    shadow = np.asarray(panel_aero.shadow(alpha)).astype(bool)
    if ax is None:
        fig = Figure(figsize=(8, 6))
        ax = fig.add_subplot(projection="3d")
    elif not hasattr(ax, "add_collection3d"):
        raise InputError(f"plot_panel_pressure: ax= must be a 3-D matplotlib Axes (projection='3d'), "
                         f"got {type(ax).__name__}")
    fig = ax.figure
    if norm is None:
        norm = matplotlib.colors.Normalize(vmin=0.0 if vmin is None else vmin,
                                           vmax=max(float(cp.max()), 1e-12) if vmax is None else vmax)
    cmap = matplotlib.colormaps[cmap] if isinstance(cmap, str) else cmap
    colours = cmap(norm(cp))
    colours[shadow] = (0.6, 0.6, 0.6, 1.0)
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    # The two sides of a thin plate coincide: drawn 0.5 % of the size apart along their
    # normals, each side shows its own colour instead of a mosaic of both.
    _, normals, _ = mesh.panels()
    corners = vertices[triangles] + 0.01 * half * np.asarray(normals)[:, None, :]
    panels = Poly3DCollection(corners, **{"edgecolors": "none", **kwargs}, facecolors=colours)
    panels.set_cmap(cmap)  # (the colours are set: cmap and norm say what they mean, as the bar does)
    panels.set_norm(norm)
    ax.add_collection3d(panels)
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - half, c + half)
    wind = -np.array([np.cos(alpha), 0.0, np.sin(alpha)]) * half
    start = centre - 1.8 * wind
    ax.quiver(*start, *wind, color="r", arrow_length_ratio=0.2)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    mappable = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(mappable, ax=ax, shrink=0.7, label="pressure coefficient C_p [-] (grey: shadowed)")
    ax.set_title(f"Panel pressure at alpha = {alpha_deg:g} deg (red: the wind)", fontsize=9)
    return _finish(fig, path, ax)


def plot_nonlinear_history(nonlinear, path=None, *, linear=None, period=None, ax=None, **kwargs):
    """The nonlinear pitch history's angle of attack [deg] against time [orbits].

    Unwrapped: a tumble climbs by 360 deg a turn; with the linear model's history from the
    same state beside it: what the vehicle does against what the small-angle equation says.

    Parameters
    ----------
    nonlinear : NonlinearRun or NonlinearPitchHistory
        A NonlinearRun (dipte.nonlinear.nonlinear_run) or the history dipte.simulate_nonlinear returns.
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    linear : PitchRun, optional
        The linear model's run from the same state.
    period : float, optional
        The orbit's period [s], for a bare history to be drawn against time [orbits] (else
        against time [s]).
    ax : sequence of matplotlib.axes.Axes, optional
        The two Axes, the whole run and the linear model's +-small-angle range drawn into,
        in reading order (default: a new Figure's).
    **kwargs
        To the nonlinear history's line.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> nonlinear = dipte.nonlinear.nonlinear_run(dipte.ModelSpec(), orbits=5)
    >>> linear = dipte.run_pitch(dipte.make_model(), orbits=5)
    >>> axes = plots.plot_nonlinear_history(nonlinear, linear=linear)
    """
    if not isinstance(nonlinear, HistoryViews):
        nonlinear = _HistoryOnly(nonlinear, period)
    fig, axes = _axes(ax, "plot_nonlinear_history", (2, 1), figsize=(10, 6.5), sharex=True)
    top, bottom = axes[0, 0], axes[1, 0]
    f = nonlinear.numbers()
    # The linear history means nothing once |alpha| passes 180 deg (it can run on to 1e68 deg):
    # drawn up to there, the end marked.
    end = None
    if linear is not None:
        beyond = np.flatnonzero(np.abs(linear.alpha_deg) > 180)
        stop = beyond[0] + 1 if beyond.size else linear.alpha_deg.size
        end = linear.orbits[stop - 1] if beyond.size else None
    for a in (top, bottom):
        a.plot(nonlinear.orbits, nonlinear.alpha_deg, **{"lw": 0.8, "color": "C3", **kwargs}, label=nonlinear.label)
        if linear is not None:
            a.plot(linear.orbits[:stop], linear.alpha_deg[:stop], lw=0.7, color="C0", alpha=0.8,
                   label=f"linear ({linear.label})" if linear.label else "linear")
            if end is not None:
                a.axvline(end, color="C0", ls="--", lw=0.7)
        a.grid(True, alpha=0.3)
        a.set_ylabel("angle of attack alpha [deg]")
    low, high = np.min(nonlinear.alpha_deg), np.max(nonlinear.alpha_deg)
    pad = 0.05 * max(high - low, 40.0)
    top.set_ylim(min(low, -200.0) - pad, max(high, 200.0) + pad)
    turns = np.arange(np.ceil((low - 180) / 360), np.floor((high - 180) / 360) + 1)
    if turns.size <= 12:  # +-180 deg (+ 360 k): a pass through the wind's tail, while few enough to read
        for turn in turns:
            top.axhline(180 + 360 * turn, color="k", ls=":", lw=0.6)
    cut = f"; dashed: the linear |alpha| passes 180 deg at {end:.3g} orbits" if end is not None else ""
    top.set_title(f"Nonlinear pitch: {f['motion'].replace('_', ' ')}, {f['full_turns']} net turns, max |alpha| "
                  f"{f['max_abs_alpha_deg']:.4g} deg, C_m {f['moment_model'].replace('_', ' ')} (dotted: "
                  f"+-180 deg{cut})", fontsize=9)
    legend_outside(top)
    bottom.set_ylim(-20, 20)
    bottom.set_title("The same within +-20 deg (the linear equation holds to about 10 deg)", fontsize=9)
    bottom.set_xlabel(nonlinear.time_label)
    return _finish(fig, path, axes)


def plot_continuation(branch, path=None, *, ax=None, **kwargs):
    """A branch of forced periodic motions against its parameter.

    The motion's max |alpha| [deg] (top) and phi about it (bottom, symlog: the stable band
    |phi| <= 1 shaded), with the folds, branch points and period doublings marked.

    Parameters
    ----------
    branch : PeriodicBranch
        The branch (dipte.nonlinear.continue_periodic_motion).
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    ax : sequence of matplotlib.axes.Axes, optional
        The two Axes drawn into, in reading order (default: a new Figure's).
    **kwargs
        To the two curves' lines.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> branch = dipte.nonlinear.continue_periodic_motion(dipte.ModelSpec(), "cma", -1.635, -1.9)
    >>> top, bottom = plots.plot_continuation(branch)
    """
    fig, axes = _axes(ax, "plot_continuation", (2, 1), figsize=(8, 6.5), sharex=True)
    top, bottom = axes[0, 0], axes[1, 0]
    x = branch.values
    top.plot(x, branch.max_abs_alpha_deg, **{"color": "C0", "lw": 1.2, **kwargs})
    top.set_ylabel("max |alpha| on the motion [deg]")
    bottom.plot(x, branch.phi, **{"color": "C3", "lw": 1.2, **kwargs})
    bottom.set_yscale("symlog", linthresh=1.0)
    bottom.axhspan(-1, 1, color="C2", alpha=0.15, lw=0, label="|phi| <= 1 (stable)")
    bottom.set_ylabel("phi about the motion [-]")
    bottom.set_xlabel(axis_label(branch.parameter))
    marks = {"fold": ("v", "k"), "branch_point": ("s", "C1"), "period_doubling": ("o", "C4")}
    for kind, (marker, color) in marks.items():
        found = [b for b in branch.bifurcations if b["kind"] == kind]
        at = [b["parameter"] for b in found]
        if at:
            # Between the two branch points around it (a fold turns the parameter back).
            amplitude = branch.max_abs_alpha_deg
            y = [0.5 * (amplitude[b["after"]] + amplitude[b["after"] + 1]) for b in found]
            top.plot(at, y, ls="none", marker=marker, color=color, label=kind.replace("_", " "))
            for a in at:
                bottom.axvline(a, color=color, ls=":", lw=0.8)
    for a in (top, bottom):
        a.grid(True, alpha=0.3)
    top.set_title(f"The forced periodic motion continued in {branch.parameter} ({branch.stopped})", fontsize=9)
    legend_outside(top)
    legend_outside(bottom)
    return _finish(fig, path, axes)


# The verdict's colours on a mission timeline, by Hill class code (0 stable, 1 unstable,
# 2 period doubling, 3 boundary).
_CLASS_COLOURS = ("C2", "C3", "C1", "k")


def plot_mission(mission, path=None, *, ax=None, **kwargs):
    """A mission's timeline (dipte.mission) against days.

    Perigee and apogee altitude [km], each orbit's point coloured by its Hill class; phi; and
    the linear amplification from deployment (the spectral norm of the product of the damped
    monodromies) on a log axis.

    Parameters
    ----------
    mission : Mission
        The mission (dipte.mission).
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    ax : sequence of matplotlib.axes.Axes, optional
        The three Axes drawn into, in reading order (default: a new Figure's).
    **kwargs
        To the orbits' scatter points.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> axes = plots.plot_mission(dipte.mission())
    """
    fig, axes = _axes(ax, "plot_mission", (3, 1), figsize=(10, 9), sharex=True)
    alt, phi_ax, amp = axes[0, 0], axes[1, 0], axes[2, 0]
    day, cls = mission.day, np.asarray(mission.hill_class)
    for code, name in enumerate(CLASS_NAMES):
        mask = cls == code
        if not mask.any():
            continue
        colour = _CLASS_COLOURS[code]
        style = {"s": 2, "color": colour, "rasterized": True, **kwargs}
        alt.scatter(day[mask], mission.apogee_km[mask], **style, label=f"{name.replace('_', ' ')}")
        alt.scatter(day[mask], mission.perigee_km[mask], **style)
        phi_ax.scatter(day[mask], mission.phi[mask], **style)
    alt.plot(day, mission.apogee_km, lw=0.4, color="0.6", zorder=0)
    alt.plot(day, mission.perigee_km, lw=0.4, color="0.6", zorder=0)
    alt.set_ylabel("altitude [km] (upper: apogee, lower: perigee)")
    alt.grid(True, alpha=0.3)
    first = mission.first_stably_stable_day
    stays = "never stays stable" if first is None else f"stable from day {first:.4g}"
    alt.set_title(f"Over the mission: {mission.lifetime_days:.4g} days ({mission.end_reason.replace('_', ' ')}), "
                  f"stable {100 * mission.stable_fraction:.1f} % of the time, {stays}", fontsize=9)
    legend_outside(alt, markerscale=4)
    for level in (-1.0, 1.0):
        phi_ax.axhline(level, color="k", ls=":", lw=0.7)
    phi_ax.set_ylabel("phi = tr(Phi_H)/2 [-]")
    if np.nanmax(np.abs(mission.phi), initial=0.0) > 10:
        phi_ax.set_yscale("symlog", linthresh=1.0)
    phi_ax.grid(True, alpha=0.3)
    if np.max(np.abs(mission.log10_amplification), initial=0.0) < 100:
        amp.plot(day, mission.amplification, lw=0.9, color="C0")
        amp.set_yscale("log")
        amp.set_ylabel("amplification from deployment [-]")
    else:  # too many decades for a log axis (its ticks overflow): the exponent
        amp.plot(day, mission.log10_amplification, lw=0.9, color="C0")
        amp.set_ylabel("log10 of the amplification from deployment [-]")
    amp.set_xlabel("time since deployment [days]")
    amp.grid(True, which="both", alpha=0.3)
    return _finish(fig, path, axes)


def plot_attitude_history(run, path=None, *, ax=None, **kwargs):
    """A three-axis run's roll, pitch and yaw [deg] and body rates [deg/s] against time [orbits].

    The angles against the flow frame.

    Parameters
    ----------
    run : AttitudeRun
        The run (dipte.attitude.attitude_run, dipte.attitude.simulate_attitude).
    path : str or os.PathLike, optional
        Where the figure is also written, atomically (the format from the extension).
    ax : sequence of matplotlib.axes.Axes, optional
        The two Axes drawn into, in reading order (default: a new Figure's).
    **kwargs
        To every line.

    Returns
    -------
    numpy.ndarray of matplotlib.axes.Axes
        The Axes drawn into (the Figure is `.figure` of any).

    Examples
    --------
    >>> import dipte
    >>> from dipte import plots
    >>> run = dipte.attitude.attitude_run(dipte.ModelSpec(), orbits=2, roll0_deg=1.0)
    >>> angles, rates = plots.plot_attitude_history(run)
    """
    fig, axes = _axes(ax, "plot_attitude_history", (2, 1), figsize=(10, 6.5), sharex=True)
    top, bottom = axes[0, 0], axes[1, 0]
    for values, name, color in ((run.roll_deg, "roll phi", "C0"), (run.pitch_deg, "pitch alpha", "C3"),
                                (run.yaw_deg, "yaw psi", "C2")):
        top.plot(run.orbits, values, **{"lw": 0.8, "color": color, "label": name, **kwargs})
    top.set_ylabel("angle against the flow frame [deg]")
    top.set_title(f"Three-axis attitude{': ' + run.label if run.label else ''}", fontsize=9)
    rates = run.rate_deg_s
    for k, (name, color) in enumerate((("omega_x", "C0"), ("omega_y", "C3"), ("omega_z", "C2"))):
        bottom.plot(run.orbits, rates[:, k], **{"lw": 0.8, "color": color, "label": name, **kwargs})
    bottom.set_ylabel("body rate [deg/s]")
    bottom.set_xlabel("time since apogee [orbits]")
    for a in (top, bottom):
        a.grid(True, alpha=0.3)
        legend_outside(a)
    return _finish(fig, path, axes)


#: The roll-yaw chart's colours by class code (-1: no periodic reference, then ROLL_YAW_CLASSES).
ROLL_YAW_COLOURS = ("#bdbdbd", "#4daf4a", "#377eb8", "#e41a1c", "#984ea3", "#ff7f00")


def plot_roll_yaw_chart(grid, path=None, *, inertia: float, design=None, ax=None, **kwargs):
    """A roll-yaw chart over I_xx and I_zz drawn in the plane of the inertia ratios (k_R, k_Y).

    k_R = (I_yy - I_zz) / I_xx and k_Y = (I_yy - I_xx) / I_zz (docs/model.md, "Roll and yaw"),
    each cell of the chart mapped there (its corners midway between the cells' values), coloured
    by its roll-yaw class.

    Parameters
    ----------
    grid : RollYawGrid
        dipte.floquet.roll_yaw_chart over the axes inertia_xx and inertia_zz (either order).
    path : str or os.PathLike, optional
        Where the figure is also written, atomically.
    inertia : float
        I_yy = J of the chart [kg m^2].
    design : tuple of float, optional
        The design point's (k_R, k_Y), marked.
    ax : matplotlib.axes.Axes, optional
        The Axes drawn into (default: a new Figure's).
    **kwargs
        To pcolormesh.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes drawn into.
    """
    axes = grid["axes"]
    if set(axes) != {"inertia_xx", "inertia_zz"}:
        raise InputError(f"plot_roll_yaw_chart: the chart's axes must be inertia_xx and inertia_zz, got {list(axes)}")
    names = list(axes)
    classes = np.asarray(grid["classes"])
    if names[0] != "inertia_xx":
        classes = classes.T

    def corners(v):
        v = np.asarray(v, dtype=float)
        if v.size == 1:
            return np.array([v[0] * 0.99, v[0] * 1.01])
        mid = 0.5 * (v[1:] + v[:-1])
        return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])

    ixx, izz = np.meshgrid(corners(axes["inertia_xx"]), corners(axes["inertia_zz"]), indexing="ij")
    k_roll, k_yaw = (inertia - izz) / ixx, (inertia - ixx) / izz
    fig, a = _axes(ax, "plot_roll_yaw_chart", figsize=(7.5, 6))
    a = a[0, 0]
    cmap = matplotlib.colors.ListedColormap(ROLL_YAW_COLOURS)
    norm = matplotlib.colors.BoundaryNorm(np.arange(-1.5, len(ROLL_YAW_COLOURS) - 1), cmap.N)
    a.pcolormesh(k_roll, k_yaw, classes, **{"cmap": cmap, "norm": norm, "shading": "flat", **kwargs})
    from matplotlib.patches import Patch
    labels = ("no periodic reference", "stable", "neutral", "unstable", "asymptotically stable", "boundary")
    present = set(np.unique(classes).tolist())
    handles = [Patch(color=c, label=label) for code, (c, label) in enumerate(zip(ROLL_YAW_COLOURS, labels), -1)
               if code in present]
    if design is not None:
        handles.append(a.plot(*design, marker="*", ms=14, color="k", mfc="gold", ls="none",
                              label=f"design point (k_R {design[0]:.3g}, k_Y {design[1]:.3g})")[0])
    a.axhline(0, color="k", lw=0.5), a.axvline(0, color="k", lw=0.5)
    a.set_xlim(k_roll.min(), k_roll.max()), a.set_ylim(k_yaw.min(), k_yaw.max())  # the cells, not the lines at 0
    a.set_xlabel("k_R = (I_yy - I_zz) / I_xx [-]")
    a.set_ylabel("k_Y = (I_yy - I_xx) / I_zz [-]")
    a.set_title(f"Roll-yaw class (linear, about {grid['reference'].replace('_', ' ')}), "
                f"I_yy = {inertia:.4g} kg m^2", fontsize=9)
    a.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=8)
    return _finish(fig, path, a)
