"""The pitch model: its specification, its parts and the parameter registry (docs/model.md,
docs/parameters.md).

``ModelSpec`` is the model as a configuration describes it (orbit, atmosphere, vehicle,
aerodynamics, options); ``make_pitch_model(spec)`` builds its ``PitchModel`` (the coefficient
source over the orbit), ``spec_orbit(spec)`` its orbit. ``Vehicle`` holds the reference area,
length and inertias, ``AeroCoefficients`` the moment derivatives, ``Environment`` the
atmosphere's options; ``ExactSource`` and ``FitSource`` are the two coefficient sources
(``CoefficientSource`` their base). ``parameters()`` is the registry of every parameter a
chart, a margin or a study can vary, ``parameter(name)`` one entry, ``with_parameter`` a
model with one of them changed. From the pieces with the DiPTE defaults:
``dipte.make_model`` (dipte.pitch).
"""
from ._core import (
    AeroCoefficients, CoefficientSource, Environment, ExactSource, FitSource, ModelSpec, Parameter,
    PitchCoefficientArrays, PitchModel, Vehicle, forcing_acceleration, make_pitch_model, parameter, parameters,
    spec_orbit, with_parameter,
)

__all__ = ["ModelSpec", "make_pitch_model", "spec_orbit", "PitchModel", "Vehicle", "AeroCoefficients", "Environment",
           "CoefficientSource", "ExactSource", "FitSource", "PitchCoefficientArrays", "forcing_acceleration",
           "Parameter", "parameter", "parameters", "with_parameter"]
