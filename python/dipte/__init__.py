"""dipte: pitch stability of satellites in low, eccentric Earth orbits.

SI units throughout (m, s, kg, rad); kilometres and degrees only where a name says so
(``Orbit.from_altitudes_km``) and in files, the command line and plots. Time t = 0 is
at apogee. See SPEC.md for every equation and convention.
"""
from __future__ import annotations

from ._core import (
    ConvergenceError,
    DensityProfile,
    Error,
    InputError,
    Orbit,
    OrbitState,
    OrbitStates,
    SolverError,
    __version__,
    earth_mu,
    earth_radius,
    solve_kepler,
)
from .summary import orbit_summary

__all__ = [
    "ConvergenceError",
    "DensityProfile",
    "Error",
    "InputError",
    "Orbit",
    "OrbitState",
    "OrbitStates",
    "SolverError",
    "__version__",
    "earth_mu",
    "earth_radius",
    "orbit_summary",
    "solve_kepler",
]
