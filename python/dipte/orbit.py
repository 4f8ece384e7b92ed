"""The orbit and the atmosphere along it (docs/model.md, "Orbit" and "Atmosphere").

``Orbit`` is the Keplerian orbit (``Orbit.from_altitudes_km``; time t = 0 at apogee),
``OrbitState`` / ``OrbitStates`` its state at one or many times, ``DensityProfile`` the
density against altitude. ``sample_orbit`` and ``sample_exact`` give density, speed through
the air and anomalies along it (``OrbitSamples``), ``orbit_time_grid`` the output times of a
run over whole orbits; ``solve_kepler``, ``flight_path_angle`` and ``velocity_direction`` are
the Kepler relations, ``earth_mu`` [m^3/s^2] and ``earth_radius`` [m] the constants.
"""
from ._core import (
    DensityProfile, Orbit, OrbitSamples, OrbitState, OrbitStates, earth_mu, earth_radius, flight_path_angle,
    orbit_time_grid, sample_exact, sample_orbit, solve_kepler, velocity_direction,
)

__all__ = ["Orbit", "OrbitState", "OrbitStates", "DensityProfile", "OrbitSamples", "sample_orbit", "sample_exact",
           "orbit_time_grid", "solve_kepler", "flight_path_angle", "velocity_direction", "earth_mu", "earth_radius"]
