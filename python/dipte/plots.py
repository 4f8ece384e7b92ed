"""Figures (matplotlib Figure objects, no pyplot: importing this module leaves the user's
backend alone, and no display is needed). Every function writes its figure atomically
(temporary file, then rename) and returns the path. Axes say units."""
from __future__ import annotations

from pathlib import Path

import matplotlib.cm
import matplotlib.colors
import numpy as np
from matplotlib.figure import Figure

from . import _core
from ._files import atomic_target
from .fit import PAPER_CHOICE


def axis_label(name: str) -> str:
    """'name: symbol [unit]' from the parameter registry; other axes (Mathieu's a and q, a
    system's scale factors) by their name."""
    try:
        p = _core.parameter(name)
    except _core.InputError:
        return name
    return f"{p.name}: {p.label}"


def save_figure(fig, path) -> Path:
    """Saves `fig` to `path` atomically and closes it."""
    with atomic_target(path) as tmp:
        fig.savefig(tmp, dpi=130, bbox_inches="tight")
    return Path(path)


def _subplots(*grid, figsize, **options):
    """Figure.subplots on a new Figure (not pyplot's: no global state, no backend)."""
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(*grid, **options)


def plot_density_fit(orbit: _core.Orbit, profile: _core.DensityProfile, path,
                     harmonics: int = 20, samples: int = 502) -> Path:
    """The paper's density figure, done right: samples, periodic spline, the default
    elliptic fit (sncn, periodic, log, best m) and the paper's sn fit on a log axis,
    with relative errors at the held-out midpoints below."""
    T = orbit.period
    data = _core.sample_orbit(orbit, profile, samples)
    fine = np.linspace(0, T, 4001)
    mid_t = _core.held_out_times(T, samples)
    mid = _core.sample_exact(orbit, profile, mid_t).density
    spline = _core.PeriodicSpline(data.time, data.density, T, "log")
    best = _core.fit_basis(data.time, data.density, T, harmonics=harmonics)
    paper = _core.fit_basis(data.time, data.density, T, harmonics=harmonics, **PAPER_CHOICE)

    fig, (top, bottom) = _subplots(2, 1, figsize=(8, 7), sharex=True,
                                      gridspec_kw=dict(height_ratios=[3, 2]))
    t_min = fine / 60
    top.semilogy(data.time / 60, data.density, ".", ms=3, color="0.3", label=f"samples (N = {samples})")
    top.semilogy(t_min, spline.values(fine), "-", lw=1, label="periodic cubic spline (log rho)")
    top.semilogy(t_min, best.series.values(fine), "--", lw=1.2,
                 label=f"sncn, H = {harmonics}, m = {best.series.m:.4f} (dipte default)")
    paper_values = paper.series.values(fine)
    top.semilogy(t_min, np.where(paper_values > 0, paper_values, np.nan), ":", lw=1.2,
                 label=f"sn, H = {harmonics}, m = 0.19404, paper scaling (paper)")
    top.set_ylabel("density rho [kg/m^3]")
    top.set_title(f"Density over one orbit ({orbit.apogee_altitude / 1e3:g} km x "
                  f"{orbit.perigee_altitude / 1e3:g} km, {profile.source}); t = 0 at apogee")
    top.legend(fontsize=8, loc="upper left")
    top.grid(True, which="both", alpha=0.3)

    for label, values, style in [("spline", spline.values(mid_t), "-"),
                                 ("sncn (default)", best.series.values(mid_t), "--"),
                                 ("sn (paper)", paper.series.values(mid_t), ":")]:
        bottom.semilogy(mid_t / 60, np.abs(values - mid) / mid, style, lw=1, label=label)
    bottom.set_xlabel("time since apogee t [min]")
    bottom.set_ylabel("|relative error| at held-out midpoints")
    bottom.grid(True, which="both", alpha=0.3)
    bottom.legend(fontsize=8)
    return save_figure(fig, path)


def plot_pitch_history(runs, path, last_orbits: int = 5) -> Path:
    """Pitch angle [deg] and rate [deg/s] over the whole run (left) and the last
    `last_orbits` orbits (right), one line per run: the paper's pitch-history figures."""
    fig, axes = _subplots(2, 2, figsize=(12, 6.5), sharex="col")
    for run in runs:
        x = run.orbits
        tail = x >= x[-1] - last_orbits
        for row, y in enumerate((run.alpha_deg, run.alpha_rate_deg_s)):
            axes[row, 0].plot(x, y, lw=0.7, label=run.label)
            axes[row, 1].plot(x[tail], y[tail], lw=0.9, label=run.label)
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
    axes[0, 0].set_title(f"Pitch history over {first.orbits[-1]:g} orbits "
                         f"(dotted: pointing limit +-{limit:g} deg)")
    axes[0, 1].set_title(f"Last {last_orbits} orbits (perigee at half orbits)")
    if any(r.label for r in runs):
        axes[0, 0].legend(fontsize=8)
    return save_figure(fig, path)


def plot_phase_plane(runs, path) -> Path:
    """alpha' [deg/s] against alpha [deg]: the paper's phase-plane figure."""
    fig, ax = _subplots(figsize=(6.5, 6))
    for run in runs:
        ax.plot(run.alpha_deg, run.alpha_rate_deg_s, lw=0.5, label=run.label)
        ax.plot(run.alpha_deg[:1], run.alpha_rate_deg_s[:1], "o", ms=4)
    ax.set_xlabel("angle of attack alpha [deg]")
    ax.set_ylabel("pitch rate alpha' [deg/s]")
    ax.set_title("Phase plane (dot: initial state at apogee)")
    ax.grid(True, alpha=0.3)
    if any(r.label for r in runs):
        ax.legend(fontsize=8)
    return save_figure(fig, path)


def plot_moments(models, path, labels=None, points: int = 2001) -> Path:
    """M_q, M_adot [1/s] and M_a [1/s^2] over one orbit for each model: the paper's
    moments figure (e.g. the exact and fit coefficient sources side by side)."""
    labels = labels or [m.source.name for m in models]
    fig, axes = _subplots(3, 1, figsize=(8, 8), sharex=True)
    for model, label in zip(models, labels):
        t = np.linspace(0, model.period, points)
        c = model.at_times(t)
        for ax, y in zip(axes, (c.pitch_rate_moment, c.alpha_rate_moment, c.alpha_moment)):
            ax.plot(t / 60, y, lw=1, label=label)
    for ax, name in zip(axes, ("M_q [1/s]", "M_adot [1/s]", "M_alpha [1/s^2]")):
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
    axes[0].set_title("Aerodynamic moment derivatives over one orbit (t = 0 at apogee)")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time since apogee t [min]")
    return save_figure(fig, path)


def plot_chart(chart, path, x: str = None, y: str = None, design_point=None, title: str = None) -> Path:
    """A 2-D stability chart: log10 of the damped spectral radius max |lambda_D| per orbit
    (< 0: asymptotically stable; colour), the Hill boundary |phi| = 1 (black), Lyapunov's
    sufficient region (hatched, white outline) and the design point (star)."""
    names = list(chart.axes)
    if len(names) != 2:
        raise ValueError(f"plot_chart needs a 2-D chart, got axes {names}")
    x = x or names[0]
    y = y or names[1]
    Z = {k: getattr(chart, k) for k in ("phi", "damped_spectral_radius", "lyapunov")}
    if names.index(x) == 0:  # arrays are [y, x] for pcolormesh
        Z = {k: v.T for k, v in Z.items()}
    X, Y = chart.axes[x], chart.axes[y]
    measure = np.log10(np.maximum(Z["damped_spectral_radius"], 1e-300))
    limit = max(1e-6, float(np.nanmax(np.abs(measure[np.isfinite(measure)]), initial=0)))
    # Damping per orbit is tiny (1e-6) beside parametric growth (1e-1): a symmetric log
    # scale shows both, blue for damped and red for growing.
    norm = matplotlib.colors.SymLogNorm(linthresh=1e-8, vmin=-limit, vmax=limit, base=10)
    fig, ax = _subplots(figsize=(8, 6))
    mesh = ax.pcolormesh(X, Y, np.clip(measure, -limit, limit), cmap="RdBu_r", norm=norm, shading="nearest")
    fig.colorbar(mesh, ax=ax, label="log10 max |lambda_D| per period (< 0: damped; symmetric log scale)")
    absphi = np.abs(Z["phi"])
    if np.nanmin(absphi) < 1 < np.nanmax(absphi):
        ax.contour(X, Y, absphi, levels=[1.0], colors="k", linewidths=1.0)
    if Z["lyapunov"].any():
        ax.contourf(X, Y, Z["lyapunov"].astype(float), levels=[0.5, 1.5], colors="none", hatches=["//"])
        ax.contour(X, Y, Z["lyapunov"].astype(float), levels=[0.5], colors="w", linewidths=1.2)
    if design_point is not None:
        ax.plot(design_point[0], design_point[1], "*", ms=14, mfc="gold", mec="k", label="design point")
        ax.legend(loc="lower left", fontsize=8)
    ax.set_xlabel(axis_label(x))
    ax.set_ylabel(axis_label(y))
    ax.set_title(title or f"Stability chart ({chart.cells} cells; black: |phi| = 1, hatched: Lyapunov)")
    return save_figure(fig, path)


def plot_density_profiles(profiles, path, orbit=None) -> Path:
    """Density [kg/m^3] against altitude [km] for each profile, with the orbit's altitude
    range shaded: the atmosphere the vehicle flies through."""
    fig, ax = _subplots(figsize=(7, 5))
    for name, p in profiles.items():
        h = np.asarray(p.altitudes) / 1e3
        ax.semilogx(p.densities, h, lw=1.2, label=f"{name} ({p.source})")
    if orbit is not None:
        ax.axhspan(orbit.perigee_altitude / 1e3, orbit.apogee_altitude / 1e3, color="0.9", zorder=0,
                   label="orbit altitudes")
    ax.set_xlabel("density rho [kg/m^3]")
    ax.set_ylabel("altitude [km]")
    ax.set_title("Density profiles (NRLMSISE-00, log rho interpolated by PCHIP)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return save_figure(fig, path)


def plot_sensitivity(curves, path) -> Path:
    """phi against each parameter (one panel per curve: (label, x, phi, design x)), with
    the stability boundaries |phi| = 1."""
    fig, axes = _subplots(1, len(curves), figsize=(5 * len(curves), 4), squeeze=False)
    for ax, (label, x, phi, design) in zip(axes[0], curves):
        ax.plot(x, phi, lw=1.2)
        ax.axhline(1, color="k", ls=":", lw=0.8)
        ax.axhline(-1, color="k", ls=":", lw=0.8)
        ax.axvline(design, color="goldenrod", lw=1.0, label="design point")
        ax.set_xlabel(label)
        ax.set_ylabel("phi = tr(Phi_H)/2 (stable: |phi| < 1)")
        ax.set_ylim(max(-3, np.nanmin(phi) - 0.2), min(3, np.nanmax(phi) + 0.2))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Sensitivity of the design point")
    return save_figure(fig, path)


def plot_aero_curve(database, path, title: str = None) -> Path:
    """C_m (top), C_D and C_L (bottom) of an aerodynamic database over alpha [deg], the trims
    marked (filled: stable, open: unstable) and C_ma at alpha = 0 in the title (docs/aero.md)."""
    fig, (top, bottom) = _subplots(2, 1, figsize=(8, 7), sharex=True)
    a = database.alpha_deg
    top.plot(a, database.moment, "-", lw=1.2, color="C0", label="C_m")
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
    bottom.plot(a, database.drag, "-", lw=1.2, label="C_D")
    bottom.plot(a, database.lift, "--", lw=1.2, label="C_L")
    bottom.set_ylabel("force coefficients [-]")
    bottom.set_xlabel("angle of attack alpha [deg]")
    bottom.grid(True, alpha=0.3)
    bottom.legend(fontsize=8)
    bottom.set_xlim(a[0], a[-1])
    return save_figure(fig, path)


def plot_panel_pressure(panel_aero, alpha_deg: float, path) -> Path:
    """The vehicle's triangles coloured by the pressure coefficient C_p [-] at alpha [deg]
    (shadowed panels grey), the flow arrow drawn towards the vehicle, in body axes [m]."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    alpha = np.radians(alpha_deg)
    mesh = panel_aero.mesh
    vertices, triangles = np.asarray(mesh.vertices), np.asarray(mesh.triangles)
    cp = np.asarray(panel_aero.pressure(alpha))
    shadow = np.asarray(panel_aero.shadow(alpha)).astype(bool)
    fig = Figure(figsize=(8, 6))
    ax = fig.add_subplot(projection="3d")
    norm = matplotlib.colors.Normalize(vmin=0, vmax=max(float(cp.max()), 1e-12))
    cmap = matplotlib.colormaps["viridis"]
    colours = cmap(norm(cp))
    colours[shadow] = (0.6, 0.6, 0.6, 1.0)
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    # The two sides of a thin plate coincide: drawn 0.5 % of the size apart along their
    # normals, each side shows its own colour instead of a mosaic of both.
    _, normals, _ = mesh.panels()
    corners = vertices[triangles] + 0.01 * half * np.asarray(normals)[:, None, :]
    ax.add_collection3d(Poly3DCollection(corners, facecolors=colours, edgecolors="none"))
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
    return save_figure(fig, path)
