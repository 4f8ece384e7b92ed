"""Figures (matplotlib, Agg backend: no display needed). Every function writes its
figure atomically (temporary file, then rename) and returns the path. Axes say units."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import _core  # noqa: E402
from .fit import PAPER_CHOICE  # noqa: E402


def save_figure(fig, path) -> Path:
    """Saves `fig` to `path` atomically and closes it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=130, bbox_inches="tight")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    finally:
        plt.close(fig)
    return path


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

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True,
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
