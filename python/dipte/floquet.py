"""Floquet analysis at one design point (docs/model.md) and the stability margin: the distance
in C_ma, in w and in J to the nearest Hill boundary |phi| = 1, by root finding."""
from __future__ import annotations

from . import _core


def analyze_point(model: _core.PitchModel, path: str = "fast", fast=None, cvode=None,
                  boundary_tolerance: float = 1e-8) -> _core.FloquetResult:
    """Both monodromies and every check for the model's coefficients (forcing ignored)."""
    system = _core.ModelSystem(model)
    if path == "fast":
        return _core.floquet_fast(system, fast or _core.FastOptions(), boundary_tolerance)
    if path == "cvode":
        return _core.floquet_cvode(system, cvode or _core.IntegratorOptions("adams", 1e-12, 1e-14),
                                   boundary_tolerance)
    raise _core.InputError(f"Floquet path must be 'fast' or 'cvode', got {path!r}")


# The nearest Hill boundary |phi| = 1 below and above the model's value of a parameter
# ("cma", "damping_sum" or "inertia" [kg m^2]), by the engine (dipte/margin.hpp):
# stability_margin(model, parameter, span, steps=200, fast=FastOptions(),
# xtol=1e-12); `below`, `above` and `distance` are None where no boundary lies within span.
stability_margin = _core.stability_margin
