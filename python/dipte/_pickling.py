"""Pickling of the engine's objects that a user passes between processes (multiprocessing,
joblib, a notebook's saved state): each is rebuilt from the values that define it, through the
engine's own constructors, so the copy is the original bit for bit.

Orbit here; every other engine class pickles through the bindings (cpp/bindings/pickle.hpp:
structs field by field, classes with private state through their public constructors), and the
Python result classes (dataclasses holding those) pickle as plain Python objects. The few that
refuse pickling, and why, are listed in tests/python/test_pickle.py."""
from __future__ import annotations

import copyreg

from ._core import Orbit


def _orbit(semi_major_axis: float, eccentricity: float, inclination_deg: float,
           argument_of_perigee_deg: float) -> Orbit:
    """The orbit of a (m), e (-), i and omega_p as given (deg): Orbit's state when pickled."""
    return Orbit.from_elements(semi_major_axis, eccentricity).with_orientation(
        inclination_deg, argument_of_perigee_deg)


def _reduce_orbit(o: Orbit):
    return _orbit, (o.semi_major_axis, o.eccentricity, o.inclination_deg, o.argument_of_perigee_deg)


copyreg.pickle(Orbit, _reduce_orbit)
