"""dipte: pitch stability of satellites in low, eccentric Earth orbits.

SI units throughout (m, s, kg, rad); kilometres and degrees only where a name says so
(``Orbit.from_altitudes_km``) and in files, the command line and plots. Time t = 0 is
at apogee. See SPEC.md for every equation and convention.
"""
from __future__ import annotations

from ._core import (
    BasisFit,
    BasisSeries,
    ConvergenceError,
    DensityProfile,
    Error,
    InputError,
    Orbit,
    OrbitState,
    OrbitSamples,
    OrbitStates,
    PeriodicSpline,
    ResidualStats,
    SolverError,
    __version__,
    earth_mu,
    earth_radius,
    ellipj,
    ellipk,
    fit_basis,
    held_out_times,
    residual_stats,
    sample_exact,
    sample_orbit,
    solve_kepler,
)
from .fit import density_fit_table, format_fit_table
from .summary import orbit_summary

__all__ = [
    "BasisFit",
    "BasisSeries",
    "ConvergenceError",
    "DensityProfile",
    "Error",
    "InputError",
    "Orbit",
    "OrbitState",
    "OrbitSamples",
    "OrbitStates",
    "PeriodicSpline",
    "ResidualStats",
    "SolverError",
    "__version__",
    "density_fit_table",
    "earth_mu",
    "earth_radius",
    "ellipj",
    "ellipk",
    "fit_basis",
    "format_fit_table",
    "held_out_times",
    "orbit_summary",
    "residual_stats",
    "sample_exact",
    "sample_orbit",
    "solve_kepler",
]
