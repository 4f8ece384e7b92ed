"""Floquet analysis at one design point (SPEC §8) and the stability margin: the distance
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


def stability_margin(model: _core.PitchModel, parameter: str, span: float, steps: int = 200,
                     fast=None, xtol: float = 1e-12) -> _core.StabilityMargin:
    """The nearest Hill boundary |phi| = 1 below and above the model's value of `parameter`
    ("cma", "damping_sum" or "inertia" [kg m^2]) within value +- span: the engine scans in
    `steps` steps each way for a sign change of |phi| - 1 and bisects it to xtol relative,
    so |phi| = 1 at the roots to the fast path's accuracy (~1e-8). `below`, `above` and
    `distance` are None where no boundary lies within the span."""
    return _core.stability_margin(model, parameter, span, steps,
                                  fast or _core.FastOptions(error_estimate=False), xtol)
