"""Pickling: an Orbit comes back bit for bit (its defining values and everything derived from
them), so it can go to another process; objects without pickling refuse it."""
from __future__ import annotations

import pickle

import numpy as np
import pytest

import dipte

PROPERTIES = ("semi_major_axis", "eccentricity", "semi_latus_rectum", "mean_motion", "period", "apogee_radius",
              "perigee_radius", "apogee_altitude", "perigee_altitude", "inclination", "argument_of_perigee",
              "inclination_deg", "argument_of_perigee_deg")


@pytest.mark.parametrize("orbit", [dipte.Orbit.from_altitudes_km(700, 200),
                                   dipte.Orbit.from_altitudes_km(412.5, 180.25).with_orientation(97.3, 123.4),
                                   dipte.Orbit.from_elements(7.0e6, 0.0)])
def test_orbit_round_trip_is_bit_for_bit(orbit):
    copy = pickle.loads(pickle.dumps(orbit, protocol=pickle.HIGHEST_PROTOCOL))
    assert type(copy) is dipte.Orbit and copy is not orbit
    for name in PROPERTIES:
        assert getattr(copy, name) == getattr(orbit, name), name
    t = np.linspace(0.0, orbit.period, 101)
    for field in ("true_anomaly", "radius", "speed", "true_anomaly_accel"):
        np.testing.assert_array_equal(getattr(copy.states(t), field), getattr(orbit.states(t), field))
    assert repr(copy) == repr(orbit)


def test_objects_without_pickling_refuse_it():
    with pytest.raises(TypeError):
        pickle.dumps(dipte.ModelSpec())
