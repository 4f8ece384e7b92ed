"""Elliptic-basis fits over one orbit (docs/model.md): the comparison table and its inputs.

The numbers come from the engine (dipte._core.fit_basis, PeriodicSpline); this module
only arranges them. Times in s, density in kg/m^3.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ._core import (
    BasisFit, BasisOptions, BasisSeries, DensityProfile, InputError, ModelSpec, Orbit, PeriodicSpline, ResidualStats,
    ellipj, ellipk, fit_basis, held_out_times, residual_stats, sample_exact, sample_orbit,
)

__all__ = ["fit_basis", "BasisFit", "BasisOptions", "BasisSeries", "PeriodicSpline", "ResidualStats", "residual_stats",
           "held_out_times", "ellipj", "ellipk", "density_fit_table", "format_fit_table", "FitRow", "PAPER_CHOICE"]

#: The engine's defaults: the fit's samples and their sampling (docs/model.md).
_DEFAULT = ModelSpec()

#: The paper's choice: sn basis, k = 0.4405 (m = k^2 = 0.19404), zeta_j = j omega_0 t,
#: fitted to rho itself (linear target).
PAPER_CHOICE = dict(family="sn", scaling="paper", target="linear", m=0.19404, search_m=False)


@dataclass(frozen=True)
class FitRow:
    """One row of the density-fit comparison table.

    Parameters
    ----------
    method : str
        "paper choice", "best m", "fourier", "spline".
    family : str
        sn, cn, dn, sncn, fourier, spline.
    harmonics : int
        H [-] (0 for the spline).
    scaling : str
        Argument scaling: periodic or paper.
    target : str
        What was fitted: linear (the values) or log (their logarithm).
    m : float
        Elliptic parameter m = k^2 [-] (nan where none).
    sum_squares : float
        S_r at the fitting samples [(kg/m^3)^2].
    held_out_max_rel : float
        Max relative error at the N held-out midpoints [-].
    held_out_rms : float
        [kg/m^3].
    condition_number : float
        Of the least-squares matrix [-].
    """

    method: str            # "paper choice", "best m", "fourier", "spline"
    family: str            # sn, cn, dn, sncn, fourier, spline
    harmonics: int         # H (0 for the spline)
    scaling: str
    target: str
    m: float               # elliptic parameter m = k^2 (nan where none)
    sum_squares: float     # S_r at the fitting samples [(kg/m^3)^2]
    held_out_max_rel: float  # max relative error at the N held-out midpoints
    held_out_rms: float    # [kg/m^3]
    condition_number: float

    def as_dict(self) -> dict:
        """The row as a dict.

        Returns
        -------
        dict
            Field name -> value, units as the field names say.
        """
        return asdict(self)


def _row(method, fit, mid_t, mid_rho) -> FitRow:
    s = fit.series
    held = residual_stats(mid_rho, s.values(mid_t))
    return FitRow(method, s.family, s.harmonics, s.scaling, s.target, float(s.m),
                  fit.samples.sum_squares, held.max_rel, held.rms, fit.condition_number)


def density_fit_table(orbit: Orbit, profile: DensityProfile,
                      harmonics=(5, 10, 20), samples: int = _DEFAULT.fit_samples,
                      sampling: str = _DEFAULT.fit_sampling, progress=None) -> list[FitRow]:
    """S_r and held-out errors of every basis family for each H, plus the spline.

    For each H and each elliptic family: the paper's setup (m = 0.19404, `paper` scaling,
    linear target) and the best m (`periodic` scaling, log target, m searched); the Fourier
    basis (log target); and the periodic cubic spline through the same samples. Held-out errors
    are against the exact source at the midpoints t_i + T / (2N).

    Parameters
    ----------
    orbit : Orbit
        The orbit.
    profile : DensityProfile
        The density profile.
    harmonics : sequence of int
        The numbers of harmonics H [-].
    samples : int
        Samples N over one orbit [-].
    sampling : str
        How the samples are placed.
    progress : callable, optional
        progress(label, done, total), called after every least-squares solve with the fit's
        label ("fit 3 of 27: sn, H = 5, best m") and its solves done and expected (a few
        thousand samples take milliseconds a fit; a million take minutes).

    Returns
    -------
    list of FitRow
        One row per fit.
    """
    fits = 9 * len(harmonics)
    count = 0

    def fit(name: str, family: str, H: int, **options):
        nonlocal count
        count += 1
        label = f"fit {count} of {fits}: {family}, H = {H}, {name}"
        report = None if progress is None else (lambda done, total: progress(label, done, total))
        return fit_basis(data.time, data.density, T, family=family, harmonics=H,
                         progress=report, **options)

    data = sample_orbit(orbit, profile, samples, sampling)
    mid_t = held_out_times(orbit.period, samples)
    mid_rho = sample_exact(orbit, profile, mid_t).density
    T = orbit.period
    rows: list[FitRow] = []
    paper = {k: v for k, v in PAPER_CHOICE.items() if k != "family"}  # every family in the paper's setup
    for H in harmonics:
        for family in ("sn", "cn", "dn", "sncn"):
            rows.append(_row("paper choice", fit("paper choice", family, H, **paper), mid_t, mid_rho))
            try:
                best = fit("best m", family, H, scaling="periodic", target="log", search_m=True)
                rows.append(_row("best m", best, mid_t, mid_rho))
            except InputError:  # rank-deficient for every m: nothing to report
                pass
        rows.append(_row("fourier", fit("log target", "fourier", H, target="log"), mid_t, mid_rho))
    spline = PeriodicSpline(data.time, data.density, T, "log")
    held = residual_stats(mid_rho, spline.values(mid_t))
    rows.append(FitRow("spline", "spline", 0, "-", "log", float("nan"), 0.0, held.max_rel,
                       held.rms, float("nan")))
    return rows


def format_fit_table(rows: list[FitRow]) -> str:
    """The table as aligned text.

    Parameters
    ----------
    rows : list of FitRow
        What density_fit_table returned.

    Returns
    -------
    str
        The table.
    """
    head = (f"{'method':<13}{'family':<8}{'H':>3}  {'scaling':<9}{'target':<7}{'m':>9}"
            f"{'S_r [(kg/m^3)^2]':>18}{'held-out max rel':>18}{'cond(Z)':>10}")
    lines = [head, "-" * len(head)]
    for r in rows:
        m = "-" if np.isnan(r.m) else f"{r.m:.5f}"
        cond = "-" if np.isnan(r.condition_number) else f"{r.condition_number:.1e}"
        sr = "0 (interp.)" if r.family == "spline" else f"{r.sum_squares:.3e}"
        h = "-" if r.harmonics == 0 else str(r.harmonics)
        lines.append(f"{r.method:<13}{r.family:<8}{h:>3}  {r.scaling:<9}{r.target:<7}{m:>9}"
                     f"{sr:>18}{r.held_out_max_rel:>18.3e}{cond:>10}")
    return "\n".join(lines)
